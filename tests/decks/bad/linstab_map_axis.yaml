# A stability map needs two axes: map_x alone is refused at its line.
model: gyrostat
parameters:
  J11: "120 kg m^2"
  J22: "100 kg m^2"
  J33: "70 kg m^2"
initial:
  w: [0, 0, "0.5 rad/s"]
analysis: linear_stability
run:
  map_x: J11
  map_x_from: "100 kg m^2"
  map_x_to: "140 kg m^2"
