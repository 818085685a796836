# the appendage_mass_fraction.yaml data through the appendage_modes analysis
model: flex_appendage
parameters:
  appendage: "appendage_mass_fraction.yaml"
analysis: appendage_modes
