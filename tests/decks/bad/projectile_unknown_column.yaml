# The published M107 table has columns coning does not know by name
# (CYpa, Cmq, Cnpa_0, ...): without aero_columns they are refused.
model: projectile_linear
parameters:
  m: "43.0 kg"
  d: "0.155 m"
  I_x: "0.144 kg m^2"
  I_y: "1.216 kg m^2"
  V: "684 m/s"
  twist: 20
  aero: ../../../examples/projectile/m107_aero_khalil2009.csv
  rate_convention: qd/2V
  mach_hold_above: 2.05
analysis: projectile_stability
