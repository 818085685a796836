# A field that the damper kind does not have (a spring-mass has no gamma).
model: spinner
parameters:
  mass: 100
  J11: 30
  J22: 30
  J33: 45
  dampers:
    - {type: spring_mass, at: [1, 0, 0], axis: [0, 0, 1], mass: 0.5, k: 2.0, gamma: 0.1}
initial:
  w: [0.01, 0, 0.3]
