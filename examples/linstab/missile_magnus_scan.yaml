# Seed 003's spin-stabilised shell (missile_magnus.yaml) scanned over the
# Magnus moment coefficient: the + (fast) coning mode loses its damping at
# the neutral C_npa, found here by bisection on the verdict of the linear
# system: 0.718121, the zero of the exact root s_+ (missile_stability's
# quadratic) to 1e-9 (tests/linear_stability_test.c); the paper's Eq. (45),
# first order in the damping (no C_mq* C_La*), puts it at 0.718082
# (C_npa_neutral_plus), 5e-5 lower.
title: Spinning shell, Magnus scan (seed 003 Eqs. 32-48)
model: missile_linear
parameters:
  m: "43 kg"
  I: "1.73 kg m^2"
  I_x: "0.144 kg m^2"
  u: "560 m/s"
  p: "1135.03 rad/s"
  rho: "1.225 kg/m^3"
  d: "0.155 m"
  C_malpha: 3.9
  C_Lalpha: 2.3
  C_mq: -9.0
  C_madot: -3.0
  C_npa: 1.0
analysis: linear_stability
run:
  scan: C_npa
  scan_from: 0
  scan_to: 2
  scan_n: 41
