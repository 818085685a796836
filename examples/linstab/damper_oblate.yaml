# The major-axis rule on seed 003's passive precession damper (Platus Eq.
# 22, Fig. 2): an oblate spinner (I_x = 140 > I = 100 kg m^2) with a 50 g
# ball in a ring, dragged by the body: every non-zero root decays; the
# nutation's rate -6.603e-4 1/s against the model's energy sink
# (lambda_dragged) 6.634e-4, ratio 0.9954 -> 1 as the damper shrinks
# (tests/linear_stability_test.c). damper_prolate.yaml is the minor axis.
title: Precession damper, oblate spinner (major-axis rule)
model: precession_damper
parameters:
  I_x: "140 kg m^2"
  I: "100 kg m^2"
  m: "0.05 kg"
  R: "0.4 m"
  h: "0.5 m"
  c: "0.002 N m s/rad"
  drive: passive
initial:
  theta: "5 deg"
  p: "60 rpm"
analysis: linear_stability
