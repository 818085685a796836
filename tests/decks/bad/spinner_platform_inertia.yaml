# The elements carry more inertia than the vehicle has: the platform
# remainder J - (rotor) is not positive semi-definite.
model: spinner
parameters:
  J11: "30 kg m^2"
  J22: "30 kg m^2"
  J33: "45 kg m^2"
  rotors:
    - {name: wheel, axis: [0, 0, 1], C: "50 kg m^2", spin: "15 rad/s"}
initial:
  w: [0.01, 0, 0.3]
