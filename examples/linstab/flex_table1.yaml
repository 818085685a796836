# Seed 002 Table 1 (Gale & Likins): the dual spinner with the baseline
# appendage, nutation damper and third-order despin law, through the
# generic analysis: the same roots as `stability` (identical to rounding),
# its four zero roots (rotor angle with its rate, the direction of H), and
# beside the nutation root the damper's energy-sink estimate, 3.17e-2 1/s
# against the eigenvalue's 3.82e-2: flagged unreliable, the damper is tuned
# to the nutation (mode splitting parameter r = 1.0; references.md R11).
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
  K_c: "1.5 ft lbf"          # per rad (Table 1)
  omega_p: "2.5 rad/s"
  delta_p: 0.35
  omega_z: "0.14 rad/s"
  delta_z: 1.06
analysis: linear_stability
