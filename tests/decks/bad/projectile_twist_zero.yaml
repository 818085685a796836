# A twist of zero calibres per turn.
model: projectile_6dof
parameters:
  m: "43.0 kg"
  d: "0.155 m"
  I_x: "0.144 kg m^2"
  I_y: "1.216 kg m^2"
  V0: "684 m/s"
  QE: "45 deg"
  twist: 0
  aero: ../../../examples/projectile/m107_aero.csv
  rate_convention: qd/V
  mach_hold_above: 2.05
analysis: trajectory
