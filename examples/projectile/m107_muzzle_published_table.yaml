# The M107 at the muzzle of m107_muzzle.yaml, with the aerodynamic table
# read AS PUBLISHED (Khalil et al. 2009, Table 1: body axes CA, CA2, CNa;
# rate coefficients taken as per qd/2V, the PRODAS/SPINNER convention; the
# Magnus force CYpa printed as a magnitude and given the BRL sign C_Npa < 0
# by the map "-CYpa"; the zero-yaw Magnus moment column Cnpa_0). coning
# converts on input (docs/projectile.md sec. 2): every result equals
# m107_muzzle.yaml's to rounding (tests/cli/projectile_decks.sh).
title: M107 at the muzzle, published table converted on input
model: projectile_linear
parameters:
  m: "43.0 kg"
  d: "0.155 m"
  I_x: "0.144 kg m^2"
  I_y: "1.216 kg m^2"
  V: "684 m/s"
  twist: 20
  aero: m107_aero_khalil2009.csv
  aero_columns: "C_Mq_Mad=Cmq, C_Mpa=Cnpa_0, C_Npa=-CYpa"
  rate_convention: qd/2V     # ASSUMED for this table (not stated in it)
  mach_hold_above: 2.05
  theta: "45 deg"
initial:
  pitch_rate: "1 rad/s"
analysis: projectile_stability
