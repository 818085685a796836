# The M107 at the muzzle (m107_muzzle.yaml) for twists from 1 turn in 15
# to 1 in 45 calibres: where does the shell stop being stable? The
# criterion 1/S_g = S_d (2 - S_d) puts the boundary at 35.80 calibres per
# turn (projectile_stability's twist_required); the sweep's verdicts flip
# between the grid points around it (tests/cli/projectile_decks.sh).
title: M107 at the muzzle, twist sweep
model: projectile_linear
parameters:
  m: "43.0 kg"
  d: "0.155 m"
  I_x: "0.144 kg m^2"
  I_y: "1.216 kg m^2"
  V: "684 m/s"
  twist: 20
  aero: m107_aero.csv
  rate_convention: qd/V
  mach_hold_above: 2.05
  theta: "45 deg"
initial:
  pitch_rate: "1 rad/s"
analysis: sweep
sweep:
  analysis: projectile_stability
  run:
    simulate: false
    plots: false
  grid:
    parameters.twist: { from: 15, to: 45, n: 31 }
  results: [S_g, S_d, margin, stable, lambda_F_per_s, lambda_S_per_s,
            twist_required]
