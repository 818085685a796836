# An intermediate-axis spin stabilised by a wheel (Hughes, Spacecraft
# Attitude Dynamics ch. 9; Wie, Space Vehicle Dynamics and Control ch. 6;
# /work/notes/spinner/references.md R2): the rigid gyrostat with
# I1, I2, I3 = 120, 100, 70 kg m^2 spun at 0.5 rad/s about b2 (the
# intermediate axis) and a wheel C = 0.5 kg m^2 on b2. Stable (undamped:
# marginally) iff (H - I1 w0)(H - I3 w0) > 0, H = I2 w0 + C Omega: the
# critical wheel spin is (I1 - I2) w0 / C = 20 rad/s (h = 10 N m s).
# The scan finds it by bisection on the verdict with the gyrostat's
# analytic Jacobian: scan_boundary 20 rad/s to 4e-16.
#   coning run examples/linstab/wheel_scan.yaml --out out/wheel
title: Wheel-stabilised intermediate-axis spin (Hughes ch. 9)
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
  rotor_spin: ["22 rad/s"]      # h = 11 N m s: just above critical
analysis: linear_stability
run:
  scan: "initial.rotor_spin[0]"
  scan_from: "0 rad/s"
  scan_to: "60 rad/s"
  scan_n: 61
