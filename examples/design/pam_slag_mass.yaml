# The slag mass that gives 10 deg of coning at burnout, 40 % jet damping
# (seed 003 Fig. 4; examples/coning/pam_fig4.yaml finds it with its own
# root search, slag_mass_jd40 = 1.0122 kg): here the generic solve on the
# pam_slag analysis with no analysis-specific code -- vary the slag rate
# mdot within bounds until the burnout angle reaches the target.
#   coning run examples/design/pam_slag_mass.yaml --out out/pam_slag_mass
title: PAM slag mass for 10 deg at burnout, by solve (seed 003)
model: pam_slag
parameters:
  M0: "3266 kg"
  Mdot: "-23.6 kg/s"
  t_burn: "85 s"
  k: "0.914 m"
  mu: 0.4
  jd_fraction: 0.4
  roll: constant
  T: "57827 N"
  mdot: "0.0267 kg/s"
  r: "0.457 m"
initial:
  theta: "0.5 deg"
  p: "300 deg/s"
analysis: solve
solve:
  analysis: pam_slag
  run:
    fractions: [0.4]
    dt_out: "0.1 s"
    plots: false
  vary:
    parameters.mdot: { min: "0 kg/s", max: "0.05 kg/s" }
  target:
    theta_end_jd40: "10 deg"
  xtol: 1e-9
