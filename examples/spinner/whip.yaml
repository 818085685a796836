# A whip antenna as appendage modal data (docs/appendage-format.md, form 3):
# a 0.56-m, 5-g wire cantilevered at the body surface (0.076 m from the
# spin axis along b1), its first bending pair tuned to 2 Hz fixed-base,
# modal damping 0.05. Used by examples/spinner/explorer1_flexible.yaml,
# which turns it to the four whip positions with `frame`.
format: coning-appendage-1
name: whip
cantilever:
  n: 6
  modes: 2
  axis: 1
  root: ["0.076 m", 0, 0]
  length: "0.56 m"
  mass: "0.005 kg"
  rho_a: "0.5 mm"
  GJ: "0.01 N m^2"
  tune_y: "2 Hz"
  tune_z: "2 Hz"
  delta: 0.05
