# Explorer 1 with its four whip antennas as flexible appendages from a
# modal-data file (whip.yaml: a cantilever, two bending modes at 2 Hz
# fixed-base), the particle-cluster kinematics with foreshortening
# (docs/spinner.md 5.7). Spun at 750 rpm the clamped whips are stiffened
# centrifugally far above their 2 Hz -- flapwise near 93 rad/s (Southwell,
# hub/length 0.136), against the nutation's 78 rad/s seen in the body --
# and their modal damping drains the nutation energy of the minor-axis
# spin: the cone grows, more slowly than with explorer1.yaml's hinged rods,
# whose centrifugal flap frequency (86 rad/s) sits nearer the nutation.
# Only the first 20 s here (representative mass properties: explorer1.yaml).
#   coning run examples/spinner/explorer1_flexible.yaml --out out/explorer1_flex
title: Explorer 1, whip antennas as flexible appendages (modal data)
model: spinner
parameters:
  mass: "13.99 kg"
  J11: "4.8191013 kg m^2"
  J22: "4.8191013 kg m^2"
  J33: "0.0433739 kg m^2"
  appendages:
    - {file: whip.yaml}
    - {file: whip.yaml, frame: [0, -1, 0, 1, 0, 0, 0, 0, 1]}
    - {file: whip.yaml, frame: [-1, 0, 0, 0, -1, 0, 0, 0, 1]}
    - {file: whip.yaml, frame: [0, 1, 0, -1, 0, 0, 0, 0, 1]}
initial:
  w: ["0.0123388 rad/s", 0, "750 rpm"]
analysis: simulate
run:
  t_end: "20 s"
  dt_out: "0.01 s"
  rtol: 1e-9
  atol: 1e-12
