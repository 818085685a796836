# Atmosphere Explorer-C as a rigid dual spinner (seed 000 Table 1, the
# system inertias of docs/aec.md): despun platform, rotor C = 3.59 kg m^2
# at 37.70 rad/s, the ring nutation damper (beta 1.75 kg m^2, gamma 0.32
# N m s/rad) on b2 -- the vehicle of aec_bearing with rigid: true, in
# exact nonlinear equations. The coning decays with the rigid cubic's time
# constant 12.507 min (seed 000 prints "12 min"); from this 10-deg cone the
# exact equations decay faster than the linearised ones (the large-angle
# difference: docs/spinner.md).
#   coning run examples/spinner/aec_rigid_ring.yaml --out out/aec_spinner
title: AE-C rigid platform + rotor + ring damper (seed 000), exact equations
model: spinner
parameters:
  J11: "117.12 kg m^2"
  J22: "118.88 kg m^2"
  J33: "136.63 kg m^2"
  rotors:
    - {name: rotor, axis: [0, 0, 1], C: "3.59 kg m^2", A: "1.80 kg m^2",
       spin: "37.70 rad/s"}
  dampers:
    - {type: ring, on: platform, axis: [0, 1, 0], beta: "1.75 kg m^2",
       gamma: "0.32 N m s/rad"}
initial:
  w: ["0.20377 rad/s", 0, 0]   # a 10 deg cone: I11 w1 = C sigma0 tan(10 deg)
analysis: simulate
run:
  t_end: "60 min"
  dt_out: "1 s"
  rtol: 1e-10
  atol: 1e-12
