# The despin torque that just avoids the resonance trap (seed 001, Sec. VI
# and Eq. 45). Eq. (45) gives a torque sufficient for any platform phase,
# T = |eps mu H x1max P_alpha max/(2C)| = 7.65 ft lbf here
# (examples/despin/avoid.yaml). The solve finds, by integration, the
# smallest factor f of it at which none of 8 initial platform phases is
# trapped: Brent (here bisecting, the count being a step function of f) on
# the avoid mode's trapped count at f_trap x Eq. (45), between 0.15
# (6 of 8 trapped) and 1.0 (Eq. 45 itself: none). f < 1 says Eq. (45) is
# sufficient with margin for these phases; docs/design.md.
#   coning run examples/design/despin_trap_threshold.yaml --out out/despin_f
title: Despin torque that just avoids the trap, by solve (seed 001)
model: despin_exact
parameters:
  A: "300 slug ft^2"
  B: "250 slug ft^2"
  C: "275 slug ft^2"
  B1: "50 slug ft^2"
  P: "19.125 slug ft^2"
  H: "1800 slug ft^2/s"
  T_alpha: "-1 ft-lb"
initial:
  start: angles
  theta0: "2 deg"
  Omega0: "-0.8 rad/s"
analysis: solve
solve:
  analysis: despin
  run:
    mode: avoid
    t_end: "200 s"
    dt_out: "0.05 s"
    Hx1max: "550 slug ft^2/s"
    Palpha_max: "200 slug ft^2/s"
    f_pass: 1.25
    nphase: 8
    plots: false
  vary:
    run.f_trap: { min: 0.15, max: 1.0 }
  target:
    n_trapped_low_torque: 0.5     # between 1 trapped phase and none
  xtol: 2e-3
