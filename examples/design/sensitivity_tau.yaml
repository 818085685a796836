# Sensitivities of the coning time constant of seed 003's example (Eqs.
# 17-20: tau = 1/|lambda1|, lambda1 = kappa/(mu p - 2 sigma kappa/(mu p)))
# to the yaw-moment coefficient kappa, the moment ratio sigma and the roll
# rate p, at the deck's point, from the model's derived quantities (the
# `derive` analysis: no integration). Closed form for the first:
# d tau/d kappa = -mu p/kappa^2 = -7853.98 s^3 (tests/design_test.c).
#   coning run examples/design/sensitivity_tau.yaml --out out/sens_tau
title: Sensitivities of the Eq. 19 time constant (seed 003)
model: coning_moments
parameters:
  mu: 0.4
  p: "7.853981634 rad/s"
  kappa: "0.02 1/s^2"
  sigma: 10
initial:
  mode: fast
  theta: "0.1 deg"
analysis: sensitivity
sensitivity:
  analysis: derive
  parameters: [parameters.kappa, parameters.sigma, parameters.p, parameters.mu]
  results: [tau1_eq19, lambda1_exact]
  step: 1e-3
