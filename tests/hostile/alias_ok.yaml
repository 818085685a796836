# An aliased value is still fine: anchors for shared values.
title: Rigid AE-C as a gyrostat (tests/hostile)
model: gyrostat
parameters:
  J11: &j "117.12 kg m^2"
  J22: *j
  J33: "136.63 kg m^2"
  rotor_axes: [0, 0, 1]
  rotor_C: ["3.59 kg m^2"]
initial:
  w: ["0.002 rad/s", 0, 0]
  rotor_spin: ["37.7 rad/s"]
analysis: simulate
run:
  t_end: "6 s"
  dt_out: "0.05 s"
