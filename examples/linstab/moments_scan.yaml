# Seed 003's coning under body moments (spacecraft_moments.yaml): the spin
# about X is steady, but the Euler angles are singular there, so the model
# linearises in the inertial components of its axis (a chart of its own).
# The two roots are coning_rates' exact small-angle modes; the scan over
# the pitch/yaw ratio sigma shows the fast mode's growth and the slow
# mode's decay exchanging nothing: the yaw moment kappa destabilises one
# mode at every sigma (Eq. 19), so the verdict stays unstable.
title: Coning under body moments, scan of sigma (seed 003 Eqs. 17-21)
model: coning_moments
parameters:
  mu: 0.4
  p: "7.853981634 rad/s"
  kappa: "0.02 1/s^2"
  sigma: 10
analysis: linear_stability
run:
  scan: sigma
  scan_from: -20
  scan_to: 40
  scan_n: 61
