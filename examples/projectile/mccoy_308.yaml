# McCoy's worked example of the linear theory: R. L. McCoy, "Modern
# Exterior Ballistics" (Schiffer 1999), sec. 10.11, a .308 in 168 gr Sierra
# International bullet at the muzzle. The book prints every intermediate
# (transcribed in github fbastin/BallisticsGuide, validation_mccoy_1011.jl):
#   k_a^-2 9.224, k_t^-2 1.238, rho S d/2m 0.000021158, (pd/V)_0 0.16127,
#   C_D0 0.331, C_La 2.75, C_Ma 2.63, C_Mq + C_Mad -8.2, C_Mpa -0.22
#   (cycle-averaged) -> P 0.021645, M 0.000068889, H 0.00026597,
#   T 0.000015249, S_g 1.70, S_d 0.1147, S_g required > 4.6,
#   phi'_F 0.017768, phi'_S 0.003877, lambda_F -0.00031645,
#   lambda_S +0.00005048 per calibre: the slow arm grows.
# The physical inputs below reproduce those groups: 168 gr and 0.308 in
# with I_x = m d^2/9.224, I_y = m d^2/1.238 and rho = 1.2250065 kg/m^3 (from
# rho S d/2m); the muzzle speed is not in the transcription: 2600 ft/s is
# assumed (it sets only the per-second values, not the per-calibre ones).
title: McCoy sec. 10.11, .308 168 gr at the muzzle
model: projectile_linear
parameters:
  m: "168 grain"
  d: "0.308 in"
  I_x: "7.2231487e-8 kg m^2" # m d^2/9.224
  I_y: "5.3817709e-7 kg m^2" # m d^2/1.238
  V: "2600 ft/s"
  p: "16336.442 rad/s"       # (pd/V) V/d = 0.16127 x 792.48/0.0078232
  rho: "1.2250065 kg/m^3"    # rho S d/2m = 0.000021158
  a: "340.294 m/s"           # for the Mach number only (constants here)
  C_D0: 0.331
  C_La: 2.75
  C_Ma: 2.63
  C_Mq_Mad: -8.2
  C_Mpa: -0.22
  rate_convention: qd/V
  g: 0                       # the example has no gravity term
initial:
  pitch_rate: "5 rad/s"
analysis: projectile_stability
