# The ASAT-13 M107 trajectory: M. Khalil, H. Abdalla, O. Kamal, "Dispersion
# Analysis for Spinning Artillery Projectile", 13th Int. Conf. Aerospace
# Sciences & Aviation Technology (ASAT-13), Cairo 2009, paper ASAT-13-FM-03
# (DOI 10.21608/asat.2009.23740), sec. 4.1-4.3: QE 44 deg, V0 684.3 m/s,
# spin 175.48 rev/s, 43.0 kg, Ix 0.144, Iy 1.216 kg m^2, Table 1 aero.
# Published: time of flight 66.67 s, initial axial deceleration 4.45 g,
# summit "nearly 31 s", maximum total angle of attack about 1.3 deg near
# 32 s (figure). Not stated in the paper and assumed here: the atmosphere
# (ISA), no Earth rotation (the paper's latitude is not transcribed), zero
# initial yaw and yaw rate, the table's rate convention (qd/2V, as in
# m107_aero.csv), the 0-deg Magnus column. The spin implies 25.16 calibres
# per turn, not the 20 of the 39-calibre tubes that fire this charge.
title: M107, ASAT-13 trajectory (QE 44 deg, 684.3 m/s)
model: projectile_6dof
parameters:
  m: "43.0 kg"
  d: "0.155 m"
  I_x: "0.144 kg m^2"
  I_y: "1.216 kg m^2"
  V0: "684.3 m/s"
  p: "1102.57 rad/s"         # 175.48 rev/s
  QE: "44 deg"
  aero: m107_aero.csv
  rate_convention: qd/V
  mach_hold_above: 2.05      # the table ends at Mach 2.00; muzzle 2.0109
analysis: trajectory
