# Seed 003's Magnus-unstable shell (examples/coning/missile_magnus.yaml,
# missile_linear, Eqs. 32-48) entered as a projectile_linear deck: the
# seed's theory is McCoy's with no drag (C_D0 = 0), no gravity (g = 0) and
# its rate coefficients per q d/2u (rate_convention qd/2V, halved on
# input); C_mq and C_madot are given apart, so the second-order stiffness
# E = C_La* k_t^-2 C_Mq* that the seed's equations contain is kept. The
# exact roots per second equal missile_linear's growth_plus/minus_exact and
# freq_plus/minus_exact, and McCoy's closed forms equal the seed's Eqs.
# (36) and (45) (tests/cli/projectile_decks.sh, to 1e-12). Sign of the
# static moment: the seed's C_malpha and McCoy's C_Ma are the same number
# (> 0 overturning); the seed's Magnus C_npa turns the nose in the spin
# direction, as C_Mpa.
title: seed 003 Magnus shell as a projectile (no drag, no gravity)
model: projectile_linear
parameters:
  m: "43 kg"
  I_y: "1.73 kg m^2"
  I_x: "0.144 kg m^2"
  V: "560 m/s"
  p: "1135.03 rad/s"
  rho: "1.225 kg/m^3"
  d: "0.155 m"
  C_Ma: 3.9
  C_La: 2.3
  C_Mq: -9.0
  C_Mad: -3.0
  C_Mpa: 1.0
  C_D0: 0
  rate_convention: qd/2V
  g: 0
initial:
  alpha: "0.5 deg"
analysis: projectile_stability
