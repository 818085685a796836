# Rate coefficients without their normalisation (qd/V or qd/2V).
model: projectile_linear
parameters:
  m: "43.0 kg"
  d: "0.155 m"
  I_x: "0.144 kg m^2"
  I_y: "1.216 kg m^2"
  V: "684 m/s"
  twist: 20
  C_D0: 0.294
  C_La: 2.453
  C_Ma: 3.013
  C_Mq_Mad: -7.65
  C_Mpa: 0.194
analysis: projectile_stability
