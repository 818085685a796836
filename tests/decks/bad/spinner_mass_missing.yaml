# Elements with mass need the vehicle's total mass.
model: spinner
parameters:
  J11: 30
  J22: 30
  J33: 45
  dampers:
    - {type: spring_mass, at: [1, 0, 0], axis: [0, 0, 1], mass: 0.5, k: 2.0, c: 0.1}
initial:
  w: [0.01, 0, 0.3]
