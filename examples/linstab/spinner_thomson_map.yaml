# Thomson's spin-stability chart (J. Astronaut. Sci. 9, 1962; references.md
# R5): an axisymmetric satellite in a circular orbit (w_o = 1e-3 rad/s),
# spin axis on the orbit normal, under the gravity gradient, linearised in
# the orbiting frame (the spinner's chart), mapped over the inertia ratio
# sigma = I_a/I_t (J33 / 100 kg m^2, to 2: a rigid body has I_a <= 2 I_t)
# and the spin ratio s = w3/w_o (initial w[2] / 1e-3 rad/s). Undamped:
# white (marginal) where Thomson's conditions b > 0, c > 0, b^2 > 4c hold,
# red where they fail: the divergence wedge between s = 1/sigma and
# s = (4 - 3 sigma)/sigma, and the flutter tongues (b^2 < 4c) for sigma < 1.
# Every cell's verdict agrees with the quartic (tests/spinner_linstab_test.c
# at 60 x 60).
title: Thomson's gravity-gradient spin-stability chart
model: spinner
parameters:
  J11: "100 kg m^2"
  J22: "100 kg m^2"
  J33: "150 kg m^2"
  torques:
    - {type: gravity_gradient, orbit_rate: "0.001 rad/s", normal: [0, 0, 1],
       radial: [1, 0, 0]}
  cone_axis: [0, 0, 1]
initial:
  w: [0, 0, "0.0005 rad/s"]
analysis: linear_stability
run:
  map_x: J33
  map_x_from: "20 kg m^2"
  map_x_to: "200 kg m^2"
  map_x_n: 200
  map_y: "initial.w[2]"
  map_y_from: "-0.006 rad/s"
  map_y_to: "0.006 rad/s"
  map_y_n: 200
