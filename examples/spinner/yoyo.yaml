# Yo-yo despin (Fedor 1961; references in docs/spinner.md): two 1.5-kg
# masses on cords wound on a 0.6-m radius, let go at t = 0.5 s from a
# vehicle spinning at 60 rpm (body axial inertia 80 kg m^2 without the
# masses). Tangential release at full length: the final spin is
#   w = w0 (c - (l/R)^2)/(c + (l/R)^2),  c = J/(m R^2),  J = I + m R^2,
# 2.2103 rad/s for l = 3.6 m (derived yoyo_spin_final_tangential; the
# small coning changes it by 5e-6); the cord for complete despin,
# sqrt(J/m) = 5.1987 m (derived yoyo_l_full_tangential; 1.38 turns, so it
# needs max_wrap raised: a longer cord is accepted and reverses the spin).
# release: radial swings the hinged cords out first (complete despin at
# sqrt(J/m) - R).
#   coning run examples/spinner/yoyo.yaml --out out/yoyo
#   coning run examples/spinner/yoyo.yaml --out out/yoyo_r --set parameters.yoyo.release=radial
title: Yo-yo despin, tangential release
model: spinner
parameters:
  mass: "503 kg"
  J11: "120 kg m^2"           # the held masses on b1 at +-R included
  J22: "121.08 kg m^2"
  J33: "81.08 kg m^2"
  yoyo: {mass: "3 kg", radius: "0.6 m", length: "3.6 m", t_release: "0.5 s",
         release: tangential}
initial:
  w: ["0.0314 rad/s", 0, "60 rpm"]   # a small transverse rate: 0.5 % of the spin
analysis: simulate
run:
  t_end: "3 s"
  dt_out: "0.005 s"
  rtol: 1e-12
  atol: 1e-13
