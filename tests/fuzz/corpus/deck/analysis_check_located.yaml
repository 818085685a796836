# An analysis's own check (coning_rates: sigma_max above sigma_min) names
# the deck position of the key it is about, as the table checks do.
model: coning_moments
parameters:
  mu: 0.5
  p: 6.28
  kappa: 0.01
  sigma: 10
analysis: coning_rates
run:
  sigma_min: 5
  sigma_max: 1
