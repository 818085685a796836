# The Iorillo/Likins dual-spin criterion as a map: a dual spinner (I_t =
# 100 kg m^2 with the dampers frozen; a prolate rotor, C = 54 kg m^2 on
# the bearing axis) with a slug on the platform (J 1 kg m^2, nu 0.5) and
# one on the rotor (J 0.3, nu 5), over the platform's inertial rate w_p
# and the rotor's spin relative to it. Each body sees the nutation at
# lambda_j = h_a/I_t - w_j; the rotor's is negative, so its slug pumps the
# cone up, while the platform's slug takes it down: stable (blue) where
# D_p/lambda_p + D_r/lambda_r > 0 (references.md R4.2);
# tests/spinner_linstab_test.c checks 360 such cases against the criterion.
title: Iorillo/Likins dual-spin criterion, slugs on both bodies
model: spinner
parameters:
  J11: "100 kg m^2"
  J22: "100 kg m^2"
  J33: "71.3 kg m^2"           # I_p 16 + C 54 + the slugs' 1.3
  rotors:
    - {name: rotor, axis: [0, 0, 1], C: "54 kg m^2", A: "60 kg m^2",
       spin: "5.7 rad/s"}
  dampers:
    - {type: slug, J: "1 kg m^2", nu: "0.5 N m s/rad"}
    - {type: slug, on: rotor, J: "0.3 kg m^2", nu: "5 N m s/rad"}
initial:
  w: [0, 0, "0.3 rad/s"]
analysis: linear_stability
run:
  map_x: "initial.w[2]"
  map_x_from: "-1 rad/s"
  map_x_to: "2 rad/s"
  map_x_n: 100
  map_y: "parameters.rotors[0].spin"
  map_y_from: "1 rad/s"
  map_y_to: "12 rad/s"
  map_y_n: 100
