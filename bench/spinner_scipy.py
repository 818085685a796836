#!/usr/bin/env python3
"""The spinner's equations in numpy with scipy's solve_ivp(method="DOP853"):
the comparison for bench/spinner_bench.c. The equations are the independent
prototype the theory note was checked with (bench/spinner_proto.py, the
Kane assembly of docs/spinner.md written in numpy element by element, as a
user writing a general model in Python would), on the vehicle of
examples/spinner/dual_spin_dampers.yaml: seed 002's Table 1 dual spinner in
SI, a spring-mass damper on the platform and a viscous ring on the rotor,
1 h from a 0.9 deg cone, rtol 1e-10, atol 1e-12, the deck's 1-s output grid
(DOP853's dense output). Prints wall time min/median/max over N runs, RHS
evaluations and the final state's cone and |H| for the agreement check;
then the process CPU time min/median/max of the same runs.
Usage: spinner_scipy.py [runs] [t_end]"""
import math, statistics, sys, time
import numpy as np
from scipy.integrate import solve_ivp
from spinner_proto import Spinner

slug, ft = 14.59390293720636, 0.3048
sft2 = slug * ft * ft
M = 53.7 * slug
J = np.diag([1800.0, 1800.0, 760.0]) * sft2
C = 360 * sft2
A = 0.5 * C                       # the spinner's default: a thin disc
md, b = 0.1 * slug, 13.5 * ft     # spring-mass on the bearing axis
k, c = 13.13, 0.876
beta, Aw, gam = 0.2, 0.1, 0.3     # ring on the rotor (A default beta/2)
zr = -2 * ft

# the platform remainder, as the spinner derives it (docs/spinner.md 5.1)
rs = np.array([0, 0, b])
def point(m, r):
    return m * (r @ r * np.eye(3) - np.outer(r, r))
mB = M - md
rB = -md * rs / mB
IB = J - np.diag([A, A, C]) - np.diag([beta, Aw, Aw]) - point(md, rs) - point(mB, rB)

pl = dict(m=mB, r=rB, I=IB)
rotors = [dict(a=[0, 0, 1.0], c=[0, 0, 0.0], m=0.0, J=np.diag([A, A, C]), fric=0.0)]
# the prototype's rotor frame has x = -b2, y = b1: the ring axis b1 is (0, 1, 0)
dampers = [dict(type='spring', carrier=-1, p=[0, 0, b], n=[1.0, 0, 0], m=md, k=k, c=c),
           dict(type='ring', carrier=0, p=[0, 0, zr], n=[0, 1.0, 0], beta=beta, A=Aw,
                gamma=gam, m=0.0)]
S = Spinner(pl, rotors, dampers)

def cone_H(y):
    H = S.momentum(y)
    return math.degrees(math.atan2(math.hypot(H[0], H[1]), H[2])), np.linalg.norm(H)

def main():
    runs = int(sys.argv[1]) if len(sys.argv) > 1 else 3
    t_end = float(sys.argv[2]) if len(sys.argv) > 2 else 3600.0
    y0 = S.state(w=[0.02, 0, 0], Om=[2 * math.pi])
    c0, H0 = cone_H(y0)
    times, cpu = [], []
    for _ in range(runs):
        t0, c0 = time.perf_counter(), time.process_time()
        sol = solve_ivp(S.rhs, (0, t_end), y0, method='DOP853', rtol=1e-10,
                        atol=1e-12, t_eval=np.arange(0, t_end + 0.5, 1.0))
        times.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    y1 = sol.y[:, -1]
    c1, H1 = cone_H(y1)
    print('scipy  wall min %.4f median %.4f max %.4f s  rhs %d  samples %d  '
          'cone0 %.9f cone_end %.9f deg  dH %.2e' %
          (min(times), statistics.median(times), max(times), sol.nfev, len(sol.t),
           c0, c1, (H1 - H0) / H0))
    print('scipy  cpu  min %.4f median %.4f max %.4f s' %
          (min(cpu), statistics.median(cpu), max(cpu)))

if __name__ == '__main__':
    main()
