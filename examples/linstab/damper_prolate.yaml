# The minor-axis half of the major-axis rule (damper_oblate.yaml): the
# same damper on a prolate spinner (I_x = 60 < I = 100 kg m^2). The
# dissipation that damps the oblate body's nutation now feeds it: the
# nutation grows at 5.225e-5 1/s (time constant 5.3 h), the energy sink
# (lambda_dragged) predicts 5.222e-5, ratio 1.0006; the damper's own mode
# still decays.
title: Precession damper, prolate spinner (major-axis rule)
model: precession_damper
parameters:
  I_x: "60 kg m^2"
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
