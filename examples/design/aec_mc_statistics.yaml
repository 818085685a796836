# Monte Carlo statistics of AE-C's coning (seed 000) under tolerances on
# the bearing interface: the viscosity c normal around 20 N m s/rad, the
# Coulomb coefficient rho-bar uniform in [0.036, 0.044], each case a 60 s
# simulation from 0.3 deg. Mean, sd and the 5/50/95 % quantiles of the
# coning rate and final cone angle with 95 % confidence intervals, the
# probability that the cone grows past 0.318 deg with its Wilson interval,
# stopping once that interval is 0.08 wide (checked every 50 cases; at most
# 2000). cases.csv has every case's drawn c and rho-bar beside its results;
# stats_cone_final.png the histogram and empirical CDF. docs/design.md.
#   coning run examples/design/aec_mc_statistics.yaml --out out/aec_mc
title: AE-C coning under interface tolerances, Monte Carlo (seed 000)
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
analysis: statistics
sweep:
  analysis: simulate
  run:
    t_end: "60 s"
    dt_out: "0.05 s"
    rtol: 1e-10
    atol: 1e-12
    plots: false
  random:
    parameters.c: { dist: normal, mean: "20 N m s/rad", sd: "2 N m s/rad",
                    min: "10 N m s/rad" }
    parameters.rho_bar: { dist: uniform, min: 0.036, max: 0.044 }
  samples: 2000
  seed: 20261218
statistics:
  results: [cone_final, coning_rate_end]
  confidence: 0.95
  quantiles: [0.05, 0.5, 0.95]
  exceed: { cone_final: "0.318 deg" }
  interval: wilson
  stop: { cone_final.exceed: 0.08 }
  batch: 50
