# Modal integrals only (form 2) cannot drive the nonlinear spinner.
model: spinner
parameters:
  mass: "1000 kg"
  J11: "2500 kg m^2"
  J22: "2500 kg m^2"
  J33: "1200 kg m^2"
  appendages:
    - {file: ../../../examples/flexible/appendage_baseline_integrals.yaml, at: [0, 0, 1]}
initial:
  w: [0, 0, 0.5]
