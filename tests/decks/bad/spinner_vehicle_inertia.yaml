# A vehicle inertia that is not positive definite (a product of inertia
# larger than the moments allow).
model: spinner
parameters:
  J11: "30 kg m^2"
  J22: "30 kg m^2"
  J33: "45 kg m^2"
  J12: "35 kg m^2"
initial:
  w: [0.01, 0, 0.3]
