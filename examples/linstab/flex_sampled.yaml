# Seed 002 Table 1 with the sampled-data hold of Eq. (14) (one sample per
# rotor revolution): the steady motion is periodic with the hold interval,
# and linear_stability integrates the variational equations over it, the
# hold's reset applied at the sampling instant: Floquet multipliers, whose
# largest ln|mu|/T agrees with `stability`'s sampled_max_re (R e^{S dt}) to
# 2e-10; exponents' imaginary parts are modulo 2 pi/T.
model: flexible_dualspin
parameters:
  Mtot: "53.7 slug"
  I11: "1800 slug ft^2"
  I22: "1800 slug ft^2"
  I33: "760 slug ft^2"
  Gr: "360 slug ft^2"
  Omega: "6.283185307179586 rad/s"
  m_d: "0.1 slug"
  omega_d: "1.26 rad/s"
  zeta_d: 0.1
  b_d: "13.5 ft"
  appendage: "builtin:baseline"
  control: third_order
  sampled: true
  K_c: "1.5 ft lbf"          # per rad (Table 1)
  omega_p: "2.5 rad/s"
  delta_p: 0.35
  omega_z: "0.14 rad/s"
  delta_z: 1.06
analysis: linear_stability
