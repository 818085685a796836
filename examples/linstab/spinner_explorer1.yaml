# Explorer 1 (1958) on linear_stability: a minor-axis spinner (I_s/I_t =
# 0.009) whose four whip antennas, hinged rods flapping at their
# centrifugal frequency 10 % above the body-frame nutation, dissipate
# energy -- so the spin about the long axis is unstable (the major-axis
# rule). Representative data (references.md R1; examples/spinner/
# explorer1.yaml): growth time constant 10.69 min from the eigenvalue,
# 10.60 min from the energy sink (the whips driven by the rigid nutation);
# Explorer 1 was found tumbling after about one orbit (115 min).
title: Explorer 1, minor-axis spin with hinged whips (linear stability)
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
  w: [0, 0, "750 rpm"]
analysis: linear_stability
