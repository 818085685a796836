# a stopping rule on a statistic that is not computed (median is q0.5)
model: coning_moments
parameters: { mu: 0.4, p: "7.853981634 rad/s", kappa: "0.02 1/s^2", sigma: 10 }
initial: { mode: fast, theta: "0.1 deg" }
analysis: statistics
sweep:
  analysis: derive
  random: { parameters.p: { dist: normal, mean: 7.85, sd: 0.5 } }
  samples: 100
statistics:
  results: [mu_p]
  stop: { mu_p.median: 0.01 }
