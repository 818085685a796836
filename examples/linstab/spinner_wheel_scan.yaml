# An intermediate-axis spin (I1 > I2 > I3 = 120, 100, 70 kg m^2, 0.5 rad/s
# about b2) held by a wheel on b2 (examples/spinner/wheel_intermediate.yaml
# without its slug): Hughes' / Wie's condition (H - I1 w0)(H - I3 w0) > 0,
# H = I2 w0 + C Omega, gives the critical wheel spin (I1 - I2) w0/C = 20
# rad/s; the scan's bisected boundary is 20 rad/s to 3e-16
# (tests/spinner_linstab_test.c). Undamped: marginal above, unstable
# below (the flip).
title: Wheel-stabilised intermediate-axis spin, critical wheel spin
model: spinner
parameters:
  J11: "120 kg m^2"
  J22: "100 kg m^2"
  J33: "70 kg m^2"
  rotors:
    - {name: wheel, axis: [0, 1, 0], C: "0.5 kg m^2", spin: "30 rad/s"}
  cone_axis: [0, 1, 0]
initial:
  w: [0, "0.5 rad/s", 0]
analysis: linear_stability
run:
  scan: "parameters.rotors[0].spin"
  scan_from: "0 rad/s"
  scan_to: "40 rad/s"
  scan_n: 41
