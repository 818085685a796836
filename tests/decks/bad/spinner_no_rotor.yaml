# A damper on a rotor that does not exist: refused, with the nearest name.
model: spinner
parameters:
  mass: "120 kg"
  J11: "30 kg m^2"
  J22: "30 kg m^2"
  J33: "45 kg m^2"
  rotors:
    - {name: wheel, axis: [0, 0, 1], C: "0.5 kg m^2", spin: "150 rad/s"}
  dampers:
    - {type: ring, on: wheell, at: [0.1, 0, 0], axis: [1, 0, 0], beta: 0.2, gamma: 0.05}
initial:
  w: [0.01, 0, 0.3]
