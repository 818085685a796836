# Sensitivity of the normalised coning frequency of Gale & Likins' simplified
# dual-spin vehicle (seed 002, Eq. 22: V^3 - p j V^2 - j V + p j = 0, j =
# I/(I - mu r3^2)) to the appendage's mu r3^2, the rotor spin Omega and the
# appendage frequency sigma0, from the model's derived roots (`derive`: no
# integration). The closed form by implicit differentiation of Eq. 22 is
# checked in tests/design_test.c.
#   coning run examples/design/sensitivity_v3.yaml --out out/sens_v3
title: Sensitivity of the Eq. 22 roots to mu r3^2 (seed 002)
model: flex_appendage_simplified
parameters:
  I: "1800 slug ft^2"
  g: "360 slug ft^2"
  Omega: "6.283185307179586 rad/s"
  sigma0: "12.57 rad/s"
  mu_r3sq: "1197.2052931399185 slug ft^2"
analysis: sensitivity
sensitivity:
  analysis: derive
  parameters: [parameters.mu_r3sq, parameters.Omega, parameters.sigma0]
  results: [V_coning, V_plus, V_minus]
  step: 1e-3
