# Seed 002's Table 1 dual-spin vehicle without its appendage (Gale &
# Likins 1970): the spring-mass nutation damper on the bearing axis and
# the third-order despin law (Eqs. 11-13, Table 1 gains) holding the
# platform's pointing, in exact nonlinear equations -- flexible_dualspin
# with appendage: none linearises these (docs/spinner.md: agreement to
# 3e-8 at small angles, the difference third order). The damper is tuned
# to the nutation (1.26 rad/s): the coning decays in a minute.
#   coning run examples/spinner/seed002_rigid.yaml --out out/seed002
title: Seed 002 rigid dual spinner, spring-mass damper, third-order despin loop
model: spinner
parameters:
  mass: "53.7 slug"
  J11: "1800 slug ft^2"
  J22: "1800 slug ft^2"
  J33: "760 slug ft^2"
  rotors:
    - name: rotor
      axis: [0, 0, 1]
      C: "360 slug ft^2"
      spin: "6.283185307179586 rad/s"
      motor: {law: despin, control: third_order, K_c: "1.5 ft lbf",
              omega_p: "2.5 rad/s", delta_p: 0.35, omega_z: "0.14 rad/s",
              delta_z: 1.06}
  dampers:
    - {type: spring_mass, on: platform, at: [0, 0, "13.5 ft"], axis: [1, 0, 0],
       mass: "0.1 slug", k: "2.3169 N/m", c: "0.36777 N s/m"}
initial:
  w: ["0.01 rad/s", 0, 0]
analysis: simulate
run:
  t_end: "120 s"
  dt_out: "0.05 s"
  rtol: 1e-11
  atol: 1e-14
