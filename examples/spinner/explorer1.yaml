# Explorer 1 (1958): a slender body spun about its long -- minor -- axis
# with four flexible whip antennas, found tumbling about a transverse axis
# within about one orbit (Bracewell & Garriott 1958; Likins JPL TR 32-860):
# the major-axis rule. REPRESENTATIVE mass properties (references in
# docs/spinner.md; no published inertias or whip data were found): a
# uniform cylinder 13.97 kg, 2.03 m x 0.152 m, spun at 750 rpm, and four
# 0.56-m, 5-g whips, each a hinged rod flapping about the tangential axis
# at the body surface (pendulum dampers, rod: true -> 3/4 of the mass at
# 2/3 of the length), structural damping ratio 0.05 of the centrifugal
# flap mode. The cone grows from 1 deg with a time constant of about 11 min
# (eigenvalue 10.69 min, energy sink 10.60 min: docs/spinner.md) and the
# body ends spinning about a transverse axis: E -> H^2/(2 I_t), |H| kept.
#   coning run examples/spinner/explorer1.yaml --out out/explorer1
title: Explorer 1, minor-axis spinner with four whip antennas
model: spinner
parameters:
  mass: "13.99 kg"
  J11: "4.8191013 kg m^2"     # body + whips frozen, about the mass centre
  J22: "4.8191013 kg m^2"
  J33: "0.0433739 kg m^2"
  dampers:
    - {type: pendulum, hinge: [0.076, 0, 0], axis: [0, 1, 0], arm: [1, 0, 0],
       length: 0.56, mass: 0.005, rod: true, c: "0.0045035 N m s/rad"}
    - {type: pendulum, hinge: [0, 0.076, 0], axis: [-1, 0, 0], arm: [0, 1, 0],
       length: 0.56, mass: 0.005, rod: true, c: "0.0045035 N m s/rad"}
    - {type: pendulum, hinge: [-0.076, 0, 0], axis: [0, -1, 0], arm: [-1, 0, 0],
       length: 0.56, mass: 0.005, rod: true, c: "0.0045035 N m s/rad"}
    - {type: pendulum, hinge: [0, -0.076, 0], axis: [1, 0, 0], arm: [0, -1, 0],
       length: 0.56, mass: 0.005, rod: true, c: "0.0045035 N m s/rad"}
initial:
  w: ["0.0123388 rad/s", 0, "750 rpm"]   # a 1 deg cone
analysis: simulate
run:
  t_end: "55 min"
  dt_out: "1 s"
  rtol: 1e-9
  atol: 1e-12
