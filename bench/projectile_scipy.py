#!/usr/bin/env python3
"""The spinning-shell 6-DOF of projectile_6dof (src/models/projectile/projectile_6dof.c)
written the way a user would with scipy: solve_ivp(method="DOP853") on the
same equations -- McCoy's non-rolling vector form, state (X, V, h, e, path),
ISA (ISO 2533) with geopotential altitude, the M107 table of
examples/projectile/m107_aero.csv interpolated with Steffen's monotone
cubic exactly as GSL's gsl_interp_steffen does (interior slopes Steffen
1990, end slopes the end intervals'), the Mach-2.00 row held to 2.05.
Case: the M107 at charge 8 (684 m/s), 1 turn in 20 calibres (1386.4 rad/s),
QE 45 deg, muzzle pitch rate 2 rad/s, to impact, rtol 1e-8, atol 1e-9.
Usage: projectile_scipy.py [repeats]. Prints wall time min/median/max over
the repeats, steps, right-hand-side evaluations, time of flight, range and
drift (for bench/run_projectile.sh, beside bench/projectile_bench.c)."""
import math, os, sys, time
import numpy as np
from scipy.integrate import solve_ivp

HERE = os.path.dirname(os.path.abspath(__file__))
TABLE = os.path.join(HERE, '..', 'examples', 'projectile', 'm107_aero.csv')

# ---- ISA (coning/atmosphere.h) ----
G0, R, GAM, T0, P0, R0 = 9.80665, 287.05287, 1.4, 288.15, 101325.0, 6356766.0
LAYERS = [(0.0, -0.0065), (11000.0, 0.0), (20000.0, 0.001)]

def isa(z):
    H = R0 * z / (R0 + z)
    if not (-5000.0 <= H <= 32000.0):
        raise ValueError('ISA: %g m outside' % H)
    Tb, pb = T0, P0
    for k, (Hb, L) in enumerate(LAYERS):
        last = k == len(LAYERS) - 1 or H < LAYERS[k + 1][0]
        top = H if last else LAYERS[k + 1][0]
        if L == 0.0:
            T = Tb; p = pb * math.exp(-G0 * (top - Hb) / (R * Tb))
        else:
            T = Tb + L * (top - Hb); p = pb * (T / Tb) ** (-G0 / (R * L))
        if last:
            break
        Tb, pb = T, p
    return p / (R * T), math.sqrt(GAM * R * T)

# ---- Steffen interpolation as GSL computes it ----
class Steffen:
    def __init__(self, x, y):
        self.x, self.y = np.asarray(x, float), np.asarray(y, float)
        h = np.diff(self.x); s = np.diff(self.y) / h
        d = np.empty_like(self.y)
        d[0], d[-1] = s[0], s[-1]
        for i in range(1, len(self.x) - 1):
            p = (s[i - 1] * h[i] + s[i] * h[i - 1]) / (h[i - 1] + h[i])
            d[i] = (np.sign(s[i - 1]) + np.sign(s[i])) * min(
                abs(s[i - 1]), abs(s[i]), 0.5 * abs(p))
        self.h, self.s, self.d = h, s, d

    def __call__(self, x):
        i = min(max(np.searchsorted(self.x, x) - 1, 0), len(self.x) - 2)
        h, t = self.h[i], x - self.x[i]
        a = self.y[i]; b = self.d[i]
        c = (3 * self.s[i] - 2 * self.d[i] - self.d[i + 1]) / h
        e = (self.d[i] + self.d[i + 1] - 2 * self.s[i]) / (h * h)
        return a + t * (b + t * (c + t * e))

rows = [l.strip() for l in open(TABLE) if not l.startswith('#') and l.strip()]
names = rows[0].split(',')
data = np.array([[float(v) for v in r.split(',')] for r in rows[1:]])
MACH = data[:, 0]
COEF = {n: Steffen(MACH, data[:, j]) for j, n in enumerate(names) if j}
HOLD = 2.05

def aero(M):
    if not (MACH[0] <= M <= HOLD):
        raise ValueError('Mach %g outside the table' % M)
    M = min(M, MACH[-1])
    return {n: f(M) for n, f in COEF.items()}

m, d, Ix, Iy, g = 43.0, 0.155, 0.144, 1.216, 9.80665
S = math.pi * d * d / 4

nfev = [0]
def rhs(t, y):
    nfev[0] += 1
    X, V, h, e = y[0:3], y[3:6], y[6:9], y[9:12]
    e = e / math.sqrt(e @ e)
    v = math.sqrt(V @ V); vh = V / v
    rho, a = isa(X[2])
    c = aero(v / a)
    qS = 0.5 * rho * v * v * S; qSd = qS * d
    spin = (h @ e) / Ix; pdv = spin * d / v
    ca = vh @ e
    vx = np.cross(vh, e)
    CD = c['CD0'] + c['CDd2'] * (vx @ vx)
    F = (-qS * CD * vh + qS * c['CLa'] * (e - ca * vh)
         + qS * pdv * c['CNpa'] * vx)
    F[2] -= m * g
    wt = (h - Ix * spin * e) / Iy
    Mo = qSd * (c['CMa'] * vx + (d / v) * c['CMq_CMad'] * wt
                + pdv * c['CMpa'] * (vh - ca * e) + pdv * c['Clp'] * e)
    return np.concatenate([V, F / m, Mo, np.cross(wt, e), [v]])

def ground(t, y):
    return y[2] if t > 1.0 else 1.0
ground.terminal = True
ground.direction = -1

def y0():
    V0, qe, wq = 684.0, math.radians(45.0), 2.0
    p0 = 2 * math.pi * V0 / (20 * d)
    vh = np.array([math.cos(qe), 0.0, math.sin(qe)])
    right = np.array([0.0, -1.0, 0.0])
    e = vh.copy(); w = wq * right
    h = Ix * p0 * e + Iy * w
    return np.concatenate([[0.0, 0.0, 0.0], V0 * vh, h, e, [0.0]])

def main():
    reps = int(sys.argv[1]) if len(sys.argv) > 1 else 3
    walls = []
    for _ in range(reps):
        nfev[0] = 0
        t0 = time.perf_counter()
        sol = solve_ivp(rhs, (0, 150), y0(), method='DOP853', rtol=1e-8,
                        atol=1e-9, events=ground)
        walls.append(time.perf_counter() - t0)
    te, ye = sol.t_events[0][0], sol.y_events[0][0]
    w = sorted(walls)
    print('scipy   wall min %.4f median %.4f max %.4f s (%d runs)  steps %d  '
          'rhs %d  tof %.6f s  range %.3f m  drift %.4f m  us/rhs %.2f'
          % (w[0], w[len(w) // 2], w[-1], reps, len(sol.t) - 1, nfev[0], te,
             ye[0], -ye[1], 1e6 * w[0] / nfev[0]))

if __name__ == '__main__':
    main()
