# A damper kind that does not exist (a misspelling).
model: spinner
parameters:
  J11: 30
  J22: 30
  J33: 45
  dampers:
    - {type: pendulm, hinge: [0.5, 0, 0.2], axis: [0, 0, 1], arm: [1, 0, 0], length: 0.1, mass: 0.2, c: 0.01}
initial:
  w: [0.01, 0, 0.3]
