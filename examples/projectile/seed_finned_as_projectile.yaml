# Seed 003's finned rocket (examples/coning/missile_finned.yaml) as a
# projectile_linear deck: statically stable (C_Ma = -x_s C_La/d = -15 per
# rad, so S_g < 0), no drag, no gravity, rates per q d/2u, C_mq and C_madot
# apart (E kept). Its exact roots equal missile_linear's; see
# seed_magnus_as_projectile.yaml.
title: seed 003 finned rocket as a projectile (no drag, no gravity)
model: projectile_linear
parameters:
  m: "100 kg"
  I_y: "60 kg m^2"
  I_x: "0.9 kg m^2"
  V: "600 m/s"
  p: "18.8496 rad/s"
  rho: "0.5 kg/m^3"
  d: "0.25 m"
  C_Ma: -15.0               # -x_s C_La/d with x_s = 0.375 m
  C_La: 10.0
  C_Mq: -500.0
  C_Mad: -100.0
  C_Mpa: 20.0
  C_D0: 0
  rate_convention: qd/2V
  g: 0
initial:
  alpha: "1.2 deg"
  beta: "-0.7 deg"
  pitch_rate: "10 deg/s"
analysis: projectile_stability
