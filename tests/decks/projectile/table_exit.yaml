# A table that does not cover the flight: the ASAT-13 M107 trajectory
# (examples/projectile/m107_asat13.yaml) with the aerodynamic table cut at
# Mach 0.90; the shell slows below that near its summit. Expected: exit 2,
# the Mach and the time reached in the message, the trajectory up to there
# kept (tests/cli/projectile_decks.sh).
model: projectile_6dof
parameters:
  m: "43.0 kg"
  d: "0.155 m"
  I_x: "0.144 kg m^2"
  I_y: "1.216 kg m^2"
  V0: "684.3 m/s"
  p: "1102.57 rad/s"
  QE: "44 deg"
  aero: m107_aero_from_0.9.csv
  rate_convention: qd/V
  mach_hold_above: 2.05
analysis: trajectory
