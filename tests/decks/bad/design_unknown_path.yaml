# solve on a parameter the model does not have (kapa for kappa)
model: coning_moments
parameters: { mu: 0.4, p: "7.853981634 rad/s", kappa: "0.02 1/s^2", sigma: 10 }
initial: { mode: fast, theta: "0.1 deg" }
analysis: solve
solve:
  analysis: derive
  vary:
    parameters.kapa: { min: 0.01, max: 0.05 }
  target:
    tau1_eq19: 100
