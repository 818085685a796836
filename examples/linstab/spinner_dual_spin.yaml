# The dual-spin vehicle of examples/spinner/dual_spin_dampers.yaml (seed
# 002's Table 1 vehicle in SI: despun platform with a spring-mass damper,
# a viscous ring across the 60-rpm rotor's axis) on linear_stability. The
# ring turns with the rotor, so in platform coordinates the linearisation
# is periodic (1 s): Floquet multipliers over one rotor turn. Iorillo/
# Likins: the platform damper (lambda_p > 0) stabilises, the prolate
# rotor's (lambda_r < 0) destabilises; the platform's wins, the nutation
# decays in 2.3 h (energy sink within 1.1 %).
title: Dual spin, a damper on each body (Floquet over a rotor turn)
model: spinner
parameters:
  mass: "53.7 slug"
  J11: "1800 slug ft^2"
  J22: "1800 slug ft^2"
  J33: "760 slug ft^2"
  rotors:
    - {name: rotor, axis: [0, 0, 1], C: "360 slug ft^2", spin: "60 rpm"}
  dampers:
    - {type: spring_mass, on: platform, at: [0, 0, "13.5 ft"], axis: [1, 0, 0],
       mass: "0.1 slug", k: "13.13 N/m", c: "0.876 N s/m"}
    - {type: ring, on: rotor, at: [0, 0, "-2 ft"], axis: [1, 0, 0],
       beta: "0.2 kg m^2", gamma: "0.3 N m s/rad"}
initial:
  w: [0, 0, 0]
analysis: linear_stability
