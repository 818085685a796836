# M107 fired at charge 8 (684 m/s) from a 39-calibre tube, 1 turn in 20
# calibres (1386.4 rad/s: "about 1400 rad/s"), QE 45 deg, with a muzzle
# pitch rate of 2 rad/s so that the epicycle is visible: the case of the
# speed benchmark (bench/projectile_bench.c, 67.7 s of flight). Sources as
# m107_muzzle.yaml; the muzzle yaw rate is an assumed disturbance.
title: M107, charge 8, QE 45 deg, 1/20 twist, 2 rad/s muzzle pitch rate
model: projectile_6dof
parameters:
  m: "43.0 kg"
  d: "0.155 m"
  I_x: "0.144 kg m^2"
  I_y: "1.216 kg m^2"
  V0: "684 m/s"
  twist: 20
  QE: "45 deg"
  aero: m107_aero.csv
  rate_convention: qd/V
  mach_hold_above: 2.05
initial:
  pitch_rate: "2 rad/s"
analysis: trajectory
