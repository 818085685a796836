# The Mach column of the table is not strictly increasing.
model: projectile_linear
parameters:
  m: "43.0 kg"
  d: "0.155 m"
  I_x: "0.144 kg m^2"
  I_y: "1.216 kg m^2"
  V: "300 m/s"
  twist: 20
  aero: projectile_mach_order.csv
  rate_convention: qd/V
analysis: projectile_stability
