# The interface viscosity c at which AE-C neither cones up nor down at a
# 0.3 deg cone angle (seed 000): the coning rate fitted over the last
# nutation cycles of a 120 s simulation is driven to zero by Brent on ln c
# in [5, 40] N m s/rad -- the one-parameter solve on an AE-C simulation of
# issue 17's speed item (<= 12 model runs; the two bracket ends run in
# parallel).
#   coning run examples/design/aec_neutral_c.yaml --out out/aec_neutral_c
title: AE-C neutral interface viscosity at 0.3 deg, by solve (seed 000)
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
  stiffness: cubic
  k3: "1.0445e10 N m/rad^3"
  c: "20 N m s/rad"
  rho_bar: 0.04
initial:
  cone: "0.3 deg"
analysis: solve
solve:
  analysis: simulate
  run:
    t_end: "120 s"
    dt_out: "0.05 s"
    rtol: 1e-10
    atol: 1e-12
    plots: false
  vary:
    parameters.c: { min: "5 N m s/rad", max: "40 N m s/rad", scale: log }
  target:
    coning_rate_end: 0
  xtol: 1e-4
