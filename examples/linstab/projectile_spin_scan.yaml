# McCoy's .308 168 grain match bullet at the muzzle (Modern Exterior
# Ballistics sec. 10.11; examples/projectile/mccoy_308.yaml) on
# linear_stability: the two arms about the yaw of repose (30 deg up),
# and a scan over the spin for the neutral spin. At the deck's
# 16336 rad/s the slow arm grows (S_d = 0.115: S_g = 1.70 is below the
# 4.63 its S_d requires); the scan's boundary is McCoy's
# 1/S_g = S_d (2 - S_d), 26946 rad/s (tests/linear_stability_test.c).
title: .308 168 gr, neutral spin by linear_stability (McCoy 10.11)
model: projectile_linear
parameters:
  m: "168 grain"
  d: "0.308 in"
  I_x: "7.2231487e-8 kg m^2"
  I_y: "5.3817709e-7 kg m^2"
  V: "2600 ft/s"
  p: "16336.442 rad/s"
  rho: "1.2250065 kg/m^3"
  a: "340.294 m/s"
  C_D0: 0.331
  C_La: 2.75
  C_Ma: 2.63
  C_Mq_Mad: -8.2
  C_Mpa: -0.22
  rate_convention: qd/V
  theta: "30 deg"
analysis: linear_stability
run:
  scan: p
  scan_from: "2000 rad/s"
  scan_to: "40000 rad/s"
  scan_n: 39
