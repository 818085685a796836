# The M107 table ends at Mach 2.00; the ASAT-13 muzzle is at Mach 2.0109
# and no hold is given (mach_hold_above: 2.05 would allow it).
model: projectile_6dof
parameters:
  m: "43.0 kg"
  d: "0.155 m"
  I_x: "0.144 kg m^2"
  I_y: "1.216 kg m^2"
  V0: "684.3 m/s"
  QE: "44 deg"
  p: "1102.57 rad/s"
  aero: ../../../examples/projectile/m107_aero.csv
  rate_convention: qd/V
analysis: trajectory
