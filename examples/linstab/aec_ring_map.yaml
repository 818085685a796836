# The rigid AE-C with its ring damper over rotor spin and ring damping
# (200 x 200; bench/linstab_bench.c times this map): every case stable --
# a despun platform's damper always stabilises (Iorillo/Likins, lambda_p =
# H/I_t > 0) -- with the decay rate largest where the ring's time constant
# beta/gamma matches the nutation period (gamma = beta lambda).
title: AE-C rigid with ring damper, stability map (seed 000)
model: aec_bearing
parameters:
  m: "751.97 kg"
  m_rotor: "13.32 kg"
  b: "44.2 cm"
  b_rotor: "9.6 cm"
  I11: "117.12 kg m^2"
  I22: "118.88 kg m^2"
  I33: "136.63 kg m^2"
  A: "1.80 kg m^2"
  C: "3.59 kg m^2"
  beta: "1.75 kg m^2"
  gamma: "0.32 N m s/rad"
  sigma0: "37.70 rad/s"
  rigid: true
analysis: linear_stability
run:
  map_x: sigma0
  map_x_from: "5 rad/s"
  map_x_to: "80 rad/s"
  map_x_n: 200
  map_y: gamma
  map_y_from: "0.01 N m s/rad"
  map_y_to: "10 N m s/rad"
  map_y_n: 200
  map_y_scale: log
