# An intermediate-axis spin held by a wheel (Hughes, Spacecraft Attitude
# Dynamics, gyrostat stability; Wie ch. 6): inertias 120, 100, 70 kg m^2
# with the wheel frozen, spin 0.5 rad/s about b2, the intermediate axis. A
# wheel on b2 with relative momentum h stabilises it when
# (H - I1 w0)(H - I3 w0) > 0, H = I2 w0 + h: h > (I1 - I2) w0 = 10 N m s
# (docs/spinner.md). Here h = 15 N m s, and a small slug damper on the
# platform makes the spin asymptotically stable (only the branch h > 10 is;
# below -15 N m s a platform damper destabilises). Set the wheel to
# 18 rad/s (h = 9) to see the spin lost along the separatrix (a 33 deg
# excursion that returns):
#   coning run examples/spinner/wheel_intermediate.yaml --out out/wheel
#   ... --set 'parameters.rotors[0].spin=18'
title: Intermediate-axis spin stabilised by a wheel, slug damper on the platform
model: spinner
parameters:
  J11: "120 kg m^2"
  J22: "100 kg m^2"
  J33: "70 kg m^2"
  rotors:
    - {name: wheel, axis: [0, 1, 0], C: "0.5 kg m^2", spin: "30 rad/s"}
  dampers:
    - {type: slug, on: platform, J: "0.5 kg m^2", nu: "0.3 N m s/rad"}
  cone_axis: [0, 1, 0]
initial:
  w: ["0.005 rad/s", "0.5 rad/s", 0]
analysis: simulate
run:
  t_end: "60 min"
  dt_out: "1 s"
  rtol: 1e-10
  atol: 1e-13
