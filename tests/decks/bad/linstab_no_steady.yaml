# linear_stability on a model with no steady motion (symmetric_top has no
# steady hook): refused at set-up, naming the analysis line.
model: symmetric_top
parameters:
  A: "2.385 kg m^2"
  C: "3.17 kg m^2"
  w3: "1.5 rad/s"
analysis: linear_stability
