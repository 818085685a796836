# A dual-spin spacecraft with a damper on each body (the Iorillo/Likins
# energy-sink case, references in docs/spinner.md): seed 002's Table 1
# vehicle in SI -- despun platform, rotor at 60 rpm -- with the platform's
# spring-mass nutation damper on the bearing axis and a viscous ring on the
# spinning rotor. The rotor is prolate (lambda_r = h/I_t - w_r < 0), so its
# damper pumps the coning up while the platform damper (lambda_p > 0) takes
# it down; here the platform damper wins and the cone decays with a time
# constant of 2.3 h. |H| stays, the energy falls, the power balance closes
# (output "balance"). A motor with a speed loop, for instance:
#   --set 'parameters.rotors[0].motor={law: speed, kp: 200, ki: 20}' 
#   coning run examples/spinner/dual_spin_dampers.yaml --out out/dual
# This is also the speed benchmark's deck (bench/spinner_bench.c).
title: Dual-spin vehicle, spring-mass damper on the platform, ring on the rotor
model: spinner
parameters:
  mass: "53.7 slug"
  J11: "1800 slug ft^2"       # the whole vehicle about its mass centre
  J22: "1800 slug ft^2"
  J33: "760 slug ft^2"
  rotors:
    - name: rotor
      axis: [0, 0, 1]
      C: "360 slug ft^2"
      spin: "60 rpm"            # a free rotor: no motor, no bearing friction
  dampers:
    - {type: spring_mass, on: platform, at: [0, 0, "13.5 ft"], axis: [1, 0, 0],
       mass: "0.1 slug", k: "13.13 N/m", c: "0.876 N s/m"}
    - {type: ring, on: rotor, at: [0, 0, "-2 ft"], axis: [1, 0, 0],
       beta: "0.2 kg m^2", gamma: "0.3 N m s/rad"}
initial:
  w: ["0.02 rad/s", 0, 0]     # a 0.9 deg cone
analysis: simulate
run:
  t_end: "1 h"
  dt_out: "1 s"
  rtol: 1e-10
  atol: 1e-12
