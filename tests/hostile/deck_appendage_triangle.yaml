# the appendage_triangle.yaml data through the appendage_modes analysis
model: flex_appendage
parameters:
  appendage: "appendage_triangle.yaml"
analysis: appendage_modes
