# A second YAML document after the deck was silently dropped (issue 16).
title: Rigid AE-C as a gyrostat (tests/hostile)
model: gyrostat
parameters:
  J11: "117.12 kg m^2"
  J22: "118.88 kg m^2"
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
---
run: {t_end: "600 s"}
