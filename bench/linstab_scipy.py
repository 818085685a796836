#!/usr/bin/env python3
"""The comparison for bench/linstab_bench.c's map: the 200 x 200 stability
map of the rigid AE-C (seed 000 Eqs. 11a-11c with phi = 0: platform rates
u1, u2 and the ring's fluid rate w) over rotor spin sigma0 (5..80 rad/s)
and ring damping gamma (0.01..10 N m s/rad, log), written the way a numpy
user would: the right-hand side, a central-difference Jacobian with the
same step, numpy.linalg.eig (LAPACK dgeev) with vectors, the largest real
part. One process, one thread (OPENBLAS_NUM_THREADS=1 set below).
Prints min / median / max over the repetitions and the stable count.
  /usr/bin/python3 bench/linstab_scipy.py [reps]"""
import os, sys, time
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
import numpy as np

I11b, I22b, beta = 117.12, 118.88, 1.75
C = 3.59
bb = beta / I22b


def rhs(y, s0, gamma):
    u1, u2, w = y
    l1, l2 = C * s0 / I11b, C * s0 / I22b
    g = gamma / beta
    du1 = -l1 * u2
    du2 = (l2 * u1 + bb * g * w) / (1.0 - bb)
    return np.array([du1, du2, -g * w - du2])


def max_re(s0, gamma, h=6.0554544523933395e-06):
    x = np.zeros(3)
    J = np.empty((3, 3))
    for j in range(3):
        e = np.zeros(3)
        e[j] = h
        J[:, j] = (rhs(x + e, s0, gamma) - rhs(x - e, s0, gamma)) / (2 * h)
    ev, _ = np.linalg.eig(J)
    return ev.real.max()


def one():
    s0s = np.linspace(5.0, 80.0, 200)
    gs = np.logspace(-2, 1, 200)
    t0 = time.perf_counter()
    nst = 0
    for g in gs:
        for s0 in s0s:
            nst += max_re(s0, g) < 0
    return time.perf_counter() - t0, nst


reps = int(sys.argv[1]) if len(sys.argv) > 1 else 3
ts = []
for _ in range(reps):
    t, nst = one()
    ts.append(t)
ts.sort()
print("linstab_scipy: 200 x 200 map, numpy FD Jacobian + eig, 1 thread: "
      "min %.3f  median %.3f  max %.3f s  (%d stable)"
      % (ts[0], ts[len(ts) // 2], ts[-1], nst))
