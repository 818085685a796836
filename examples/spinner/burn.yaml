# A solid-motor burn on a spinning upper stage: the vehicle's mass halves
# in 60 s with I = M k^2 diag(1, 1, mu) (k = 0.8 m, mu = 1.3), the nozzle
# exit 1.2 m aft of the mass centre, exit radius 0.4 m and swirl factor
# 1/2 (seed 003 Eqs. 23-24, jet damping). The transverse momentum obeys
# d|H_t|/dt = Mdot l^2 |w_t| exactly, so the cone follows
#   tan theta = tan theta0 (M/M0)^(l^2/k^2 - R_n^2 F/(mu k^2)):
# 5 deg -> 1.1262 deg here (the factor 0.22471274: docs/spinner.md R13).
#   coning run examples/spinner/burn.yaml --out out/burn
title: Burn with jet damping, mass properties linear in time
model: spinner
parameters:
  mass: "2000 kg"
  J11: "1280 kg m^2"
  J22: "1280 kg m^2"
  J33: "1664 kg m^2"
  burn: {t_start: "0 s", t_end: "60 s", mass_end: "1000 kg",
         J_end: [640, 640, 832, 0, 0, 0], nozzle: [0, 0, "-1.2 m"],
         exit_radius: "0.4 m", swirl: 0.5}
initial:
  w: ["0.34119223 rad/s", 0, "3 rad/s"]   # 5 deg: I_t w1 = I_s w3 tan 5 deg
analysis: simulate
run:
  t_end: "80 s"
  dt_out: "0.05 s"
  rtol: 1e-11
  atol: 1e-13
