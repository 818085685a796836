# The wheel-stabilised gyrostat of wheel_scan.yaml as a stability map over
# the wheel spin and the inertia J11 (200 x 200 cases, run case-parallel):
# the unstable wedge between the two branches of Hughes' condition,
# H = I3 w0 (wheel spin -30 rad/s, independent of J11) and H = J11 w0
# (wheel spin J11 - 100 rad/s). Undamped: the stable side is marginal
# (white); J11 above J22 + J33 = 170 kg m^2 is no rigid body (grey).
title: Wheel-stabilised gyrostat, stability map (Hughes ch. 9)
model: gyrostat
parameters:
  J11: "120 kg m^2"
  J22: "100 kg m^2"
  J33: "70 kg m^2"
  rotor_axes: [0, 1, 0]
  rotor_C: ["0.5 kg m^2"]
  cone_axis: [0, 1, 0]
initial:
  w: [0, "0.5 rad/s", 0]
  rotor_spin: ["22 rad/s"]
analysis: linear_stability
run:
  map_x: "initial.rotor_spin[0]"
  map_x_from: "-80 rad/s"
  map_x_to: "80 rad/s"
  map_x_n: 200
  map_y: J11
  map_y_from: "101 kg m^2"
  map_y_to: "180 kg m^2"
  map_y_n: 200
