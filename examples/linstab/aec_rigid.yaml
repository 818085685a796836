# AE-C, rigid interface, with its ring damper (seed 000 Table 1, Eqs.
# 11a-11c with phi = 0): the coning root -1.33260934928e-3 +- 1.15533148258
# i 1/s, time constant 12.5068 min (the paper prints "12 min"; the exact
# rigid cubic, references.md R7.2, gives the same to 1e-12), beside the
# ring's energy-sink estimate (R7.1): 12.604 min, ratio 1.0077 -- the ring
# is 1.5 % of the transverse inertia, not small.
title: AE-C rigid with ring damper, linear stability (seed 000)
model: aec_bearing
parameters:
  m: "751.97 kg"
  m_rotor: "13.32 kg"
  b: "44.2 cm"
  b_rotor: "9.6 cm"
  I11: "117.12 kg m^2"
  I22: "118.88 kg m^2"
  I33: "136.63 kg m^2"
  A: "1.80 kg m^2"
  C: "3.59 kg m^2"
  beta: "1.75 kg m^2"
  gamma: "0.32 N m s/rad"
  sigma0: "37.70 rad/s"
  rigid: true
analysis: linear_stability
