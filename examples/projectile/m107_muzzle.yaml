# The 155 mm M107 HE shell at the muzzle: McCoy's linear theory with drag
# (docs/projectile.md sec. 4-7) at 684 m/s (charge 8 of FT 155-AM-2) from a
# 39-calibre tube with 1 turn in 20 calibres (1386.4 rad/s), ISA sea level.
#
# Sources (docs/projectile.md sec. 12, "The M107 data"):
#   mass properties  M. Khalil, H. Abdalla, O. Kamal, "Dispersion Analysis
#                    for Spinning Artillery Projectile", ASAT-13 (Cairo 2009),
#                    paper ASAT-13-FM-03, sec. 4.3;
#   aerodynamics     the same paper's Table 1 (SPINNER-98, computed), as
#                    converted in m107_aero.csv (rates per qd/V; the table's
#                    own convention is not stated: taken as qd/2V, see the
#                    header of m107_aero.csv and docs/projectile.md);
#   twist, velocity  FT 155-AM-2 via W. Y. Lim, NPS thesis 2016, Table 12.
# Not stated anywhere, assumed here: the initial yaw rate (1 rad/s, nose up,
# a typical muzzle disturbance); theta = 45 deg for the yaw of repose.
# The table ends at Mach 2.00 and 684 m/s is Mach 2.0100 at sea level: the
# Mach-2.00 row is held explicitly up to Mach 2.05 (mach_hold_above).
title: M107 at the muzzle, 684 m/s, 1/20 twist
model: projectile_linear
parameters:
  m: "43.0 kg"
  d: "0.155 m"
  I_x: "0.144 kg m^2"
  I_y: "1.216 kg m^2"
  V: "684 m/s"
  twist: 20                  # calibres per turn, right-hand
  aero: m107_aero.csv
  rate_convention: qd/V      # of m107_aero.csv (converted from the source)
  mach_hold_above: 2.05
  altitude: "0 m"            # ISA sea level
  theta: "45 deg"
initial:
  pitch_rate: "1 rad/s"
analysis: projectile_stability
