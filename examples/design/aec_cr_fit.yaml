# The (c, rho-bar) of AE-C's bearing interface that give its observed
# behaviour -- coning growth between theta_T = 0.05 deg and theta_E = 0.75
# deg -- by simulation (seed 000, Discussion of Results). The cone_sweep
# analysis has this search written in (run.fit: true; examples/aec/
# cone_sweep.yaml: fit_sim_c = 11.8735 N m s/rad, fit_sim_rho_bar =
# 0.032584); here the generic solve does it on the cone_sweep analysis's
# theta_T and theta_E results with no analysis-specific code: two unknowns
# in ln, two targets in ln, hybridsj with a 2 % forward-difference Jacobian
# (as the built-in fit), started like it from the theory's solution (the
# deck's c, rho_bar). Agreement: docs/design.md.
#   coning run examples/design/aec_cr_fit.yaml --out out/aec_cr_fit
title: AE-C (c, rho-bar) by simulation, by solve (seed 000)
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
  c: "20.5 N m s/rad"
  rho_bar: 0.0379
analysis: solve
solve:
  analysis: cone_sweep
  run:
    cone_min: "0.025 deg"     # the curve only where the roots are
    cone_max: "1.5 deg"
    n_cones: 10
    settle_cycles: 3
    fit_cycles: 6
    rtol: 1e-10
    dt_out: "0.1 s"
    theory: false
  vary:
    parameters.c: { min: 5, max: 40, scale: log }
    parameters.rho_bar: { min: 0.02, max: 0.05, scale: log }
  target:
    theta_T: { value: "0.05 deg", tol: 2e-4, scale: log }
    theta_E: { value: "0.75 deg", tol: 2e-4, scale: log }
  step: 0.02
