# Form 2 with a modal mass fraction of 3333 (P_11^2 / mass; Bessel bounds it by 1)
# coning appendage modal data (docs/appendage-format.md), SI
# written from: builtin:baseline (modal integrals only)
format: coning-appendage-1
name: "mass_fraction_3333"
integrals:
  mass: 392.57598901085117
  first_moment: [0, 0, 700.72853322345247]
  inertia_Q: [1623.1924242764574, 1623.1924242764574, 517.54960632680377, 0, 0, 0]
  point_r: [0, 0, 2.0470389997917806]
  P:
    - [1143.86, 0, 0]
    - [0, 14.974301207940194, 0]
    - [0, 0, 0]
  H:
    - [0, -39.225781374155588, 0]
    - [39.225781374155588, 0, 0]
    - [0, 0, 22.732927154203718]
  point_u:
    - [0.045585726017349809, 0, 0]
    - [0, 0.045585726017349809, 0]
    - [0, 0, 0]
  point_beta:
    - [0, -0.036610742810206209, 0]
    - [0.036610742810206209, 0, 0]
    - [0, 0, 0.044021630740472065]
modes:
  - sigma: 12.566370614444637  # 2 Hz
    delta: 0.01
    label: bend_1
  - sigma: 12.566370614444637  # 2 Hz
    delta: 0.01
    label: bend_2
  - sigma: 13.194689145077128  # 2.1 Hz
    delta: 0.01
    label: torsion
