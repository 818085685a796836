# The 15 points of firing table FT 155-AM-2 (M107 HE from the M185/M199
# 39-calibre tubes, 1 turn in 20 calibres, charges 4-8), each a trajectory:
# range, time of flight and drift against the table (m107_ft155am2.csv;
# via W. Y. Lim, NPS M.S. thesis 2016, DTIC AD1029824, Tables 15-19).
# Firing tables come from a modified point-mass model fitted to firings;
# these aerodynamics are computed (SPINNER-98), not fitted, so agreement is
# to about 1 % in range and time of flight, and the drift is 5-25 % high
# (the computed normal force is 11 % above the measured one subsonically:
# docs/projectile.md sec. 12). Standard atmosphere taken as ISA.
title: M107, FT 155-AM-2 (15 points)
model: projectile_6dof
parameters:
  m: "43.0 kg"
  d: "0.155 m"
  I_x: "0.144 kg m^2"
  I_y: "1.216 kg m^2"
  V0: "684 m/s"
  twist: 20
  QE: "29.54813 deg"         # 525.3 mil (6400 mil to the circle)
  aero: m107_aero.csv
  rate_convention: qd/V
  mach_hold_above: 2.05
analysis: sweep
sweep:
  analysis: trajectory
  run:
    dt_out: "0.1 s"          # the end is found exactly whatever the interval
  cases:                     # charges 4..8: mv, QE (6400 mil = 360 deg)
    - { parameters.V0: "337 m/s", parameters.QE: "5.46750 deg" }  # 97.2 mil
    - { parameters.V0: "337 m/s", parameters.QE: "8.55000 deg" }  # 152.0 mil
    - { parameters.V0: "337 m/s", parameters.QE: "11.90250 deg" }  # 211.6 mil
    - { parameters.V0: "397 m/s", parameters.QE: "6.64313 deg" }  # 118.1 mil
    - { parameters.V0: "397 m/s", parameters.QE: "15.77250 deg" }  # 280.4 mil
    - { parameters.V0: "397 m/s", parameters.QE: "23.65875 deg" }  # 420.6 mil
    - { parameters.V0: "474 m/s", parameters.QE: "14.53500 deg" }  # 258.4 mil
    - { parameters.V0: "474 m/s", parameters.QE: "21.29625 deg" }  # 378.6 mil
    - { parameters.V0: "474 m/s", parameters.QE: "30.36938 deg" }  # 539.9 mil
    - { parameters.V0: "568 m/s", parameters.QE: "9.99000 deg" }  # 177.6 mil
    - { parameters.V0: "568 m/s", parameters.QE: "17.98875 deg" }  # 319.8 mil
    - { parameters.V0: "568 m/s", parameters.QE: "29.28938 deg" }  # 520.7 mil
    - { parameters.V0: "684 m/s", parameters.QE: "7.96500 deg" }  # 141.6 mil
    - { parameters.V0: "684 m/s", parameters.QE: "13.97250 deg" }  # 248.4 mil
    - { parameters.V0: "684 m/s", parameters.QE: "29.54812 deg" }  # 525.3 mil
  results: [time_of_flight, range, drift, summit_altitude, yaw_max,
            S_g_min, margin_min, stable_throughout]
