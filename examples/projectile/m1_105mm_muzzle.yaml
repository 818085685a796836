# McCoy's 105 mm HE M1 (Modern Exterior Ballistics ch. 9 App. B; Table 9.3
# m 14.97 kg, d 104.8 mm, Ix 0.02326, Iy 0.23118 kg m^2) at the muzzle of
# charge 7, 493 m/s, 1 turn in 18 calibres, ICAO sea level. The book gives
# the muzzle S_g as 3.1 (1/18) and 1.6 (1/25). The zero-yaw tables of
# m1_105_mccoy.csv (merged on one Mach grid by linear interpolation, so
# linear interpolation returns the book's piecewise-linear values) lack the
# Magnus moment, which is not transcribed: C_Mpa = 0 here (S_g does not
# depend on it; S_d and the damping rates do, and are not published).
title: McCoy's 105 mm M1, charge 7 at the muzzle, 1/18 twist
model: projectile_linear
parameters:
  m: "14.97 kg"
  d: "0.1048 m"
  I_x: "0.02326 kg m^2"
  I_y: "0.23118 kg m^2"
  V: "493 m/s"
  twist: 18
  aero: m1_105_mccoy.csv
  aero_columns: "C_La=CLa0, C_Ma=CMa0"
  interp: linear
  rate_convention: qd/V
  C_Mpa: 0                  # not transcribed (see above)
  theta: "70 deg"
initial:
  pitch_rate: "1.5 rad/s"
analysis: projectile_stability
