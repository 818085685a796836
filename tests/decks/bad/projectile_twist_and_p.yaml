# The spin given twice: a twist and a spin rate.
model: projectile_6dof
parameters:
  m: "43.0 kg"
  d: "0.155 m"
  I_x: "0.144 kg m^2"
  I_y: "1.216 kg m^2"
  V0: "684 m/s"
  QE: "45 deg"
  twist: 20
  p: "1386 rad/s"
  aero: ../../../examples/projectile/m107_aero.csv
  rate_convention: qd/V
  mach_hold_above: 2.05
analysis: trajectory
