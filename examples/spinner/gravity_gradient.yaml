# A spinning axisymmetric satellite in a circular orbit with its spin axis
# along the orbit normal, under gravity gradient (Thomson 1962; Hughes,
# spin stabilisation in orbit; the linear chart in docs/spinner.md):
# I_a/I_t = sigma = 1.5, inertial spin s = w3/w_o. Here s = 0.5, inside
# Thomson's unstable region (c < 0: growth 0.3415 w_o), so a 0.01-deg tilt
# grows; at s = 2 it stays bounded (--set 'initial.w=[0, 0, 0.002]').
# Without dissipation the energy is not kept (the field turns with the
# orbit) but the Jacobi integral T + V + Vgg - w_o n.H_N is (output
# "jacobi").
#   coning run examples/spinner/gravity_gradient.yaml --out out/gg
title: Spinning satellite under gravity gradient, spin axis on the orbit normal
model: spinner
parameters:
  J11: "100 kg m^2"
  J22: "100 kg m^2"
  J33: "150 kg m^2"
  torques:
    - {type: gravity_gradient, orbit_rate: "0.001 rad/s", normal: [0, 0, 1],
       radial: [1, 0, 0]}
  cone_axis: [0, 0, 1]
initial:
  w: ["2.6e-7 rad/s", 0, "0.0005 rad/s"]   # s = 0.5; a 0.01 deg tilt rate
analysis: simulate
run:
  t_end: "25000 s"
  dt_out: "10 s"
  rtol: 1e-11
  atol: 1e-16
