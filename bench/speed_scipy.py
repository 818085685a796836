#!/usr/bin/env python3
"""The scipy side of bench/run_speed.sh: one example deck's equations written
the way a user of scipy would (scalar Python right-hand sides; numpy for the
linear flexible model), integrated by solve_ivp(method="DOP853") with the
deck's tolerances and its output grid as t_eval (every sample in memory, as
the coning side keeps them).

Input: the JSON case `integ_bench DECK --export FILE` writes (grid,
tolerances, initial state, the model's derived constants). The equations are
those of the model files' rhs (src/models/gyrostat.c, despin_exact.c,
missile_6dof.c, flex_dualspin.c; AE-C as bench/aec_scipy.py, seed 000 Eqs.
11a-11c, 12, 22 with Table 1).

Usage: speed_scipy.py CASE.json [reps]
Prints steps, rhs evaluations per step and per sample, wall time
min/median/max over the repetitions, and the final state. reps 0: set up
only (imports, case, equations), for instruction counts by difference."""
import json
import math
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp
from scipy.integrate._ivp.rk import DOP853


class CountedDOP853(DOP853):
    """DOP853 counting its accepted steps (solve_ivp reports only nfev)."""
    steps = 0

    def _step_impl(self):
        ok, msg = super()._step_impl()
        CountedDOP853.steps += 1
        return ok, msg


def gyrostat(p):
    nr = p["nrot"]
    J, Ji, a, g, T = p["Jw"], p["Jwinv"], p["a"], p["g"], p["T"]

    def f(t, y):
        w1, w2, w3 = y[0], y[1], y[2]
        H1 = J[0] * w1 + J[1] * w2 + J[2] * w3
        H2 = J[3] * w1 + J[4] * w2 + J[5] * w3
        H3 = J[6] * w1 + J[7] * w2 + J[8] * w3
        for i in range(nr):
            H1 += y[3 + i] * a[3 * i]
            H2 += y[3 + i] * a[3 * i + 1]
            H3 += y[3 + i] * a[3 * i + 2]
        b1 = T[0] - (w2 * H3 - w3 * H2)
        b2 = T[1] - (w3 * H1 - w1 * H3)
        b3 = T[2] - (w1 * H2 - w2 * H1)
        for i in range(nr):
            b1 -= g[i] * a[3 * i]
            b2 -= g[i] * a[3 * i + 1]
            b3 -= g[i] * a[3 * i + 2]
        q0, q1, q2, q3 = y[3 + nr:7 + nr]
        return ([Ji[0] * b1 + Ji[1] * b2 + Ji[2] * b3,
                 Ji[3] * b1 + Ji[4] * b2 + Ji[5] * b3,
                 Ji[6] * b1 + Ji[7] * b2 + Ji[8] * b3] + list(g[:nr]) +
                [0.5 * (-q1 * w1 - q2 * w2 - q3 * w3),
                 0.5 * (q0 * w1 + q2 * w3 - q3 * w2),
                 0.5 * (q0 * w2 + q3 * w1 - q1 * w3),
                 0.5 * (q0 * w3 + q1 * w2 - q2 * w1)])
    return f


def despin_exact(p):
    A, B, C, B1, P, e = p["A"], p["B"], p["C"], p["B1"], p["P"], p["eps"]
    k = P * P / B1

    def f(t, y):
        h1, h2, h3, al, Pa, _ = y
        s, c = math.sin(al), math.cos(al)
        # omega from L omega = H - h_alpha (001 Eqs. 10-12), L symmetric
        r0, r1, r2 = h1 - Pa, h2 + Pa * e * s, h3 - Pa * e * c
        l11, l12, l22 = B - k * s * s, k * s * c, C - k * c * c
        det = l11 * l22 - l12 * l12
        w0 = r0 / A
        w1 = (l22 * r1 - l12 * r2) / det
        w2 = (l11 * r2 - l12 * r1) / det
        Om = Pa / B1 - w0 - e * (-w1 * s + w2 * c)           # Eq. (7)
        rr = h2 * h2 + h3 * h3
        Hm = math.sqrt(h1 * h1 + rr)
        psid = (0.5 * Hm * (1 / B + 1 / C) if rr <= 1e-24 * Hm * Hm
                else (w1 * h2 + w2 * h3) * Hm / rr)
        return [h2 * w2 - h3 * w1, h3 * w0 - h1 * w2, h1 * w1 - h2 * w0,  # (13)
                Om, -P * (w0 + Om) * (w1 * c + w2 * s), psid]          # (16)
    return f


def missile_6dof(p):
    m, I, Ix, La, xs, ycg = p["m"], p["I"], p["I_x"], p["La"], p["xs"], p["y_cg"]
    Cmq, Cmad, Cnpa = p["Cmq_s"], p["Cmad_s"], p["Cnpa_s"]
    om2, thT, Clp, pss, free = (p["omega2"], p["theta_T"], p["Clp_s"],
                                p["p_ss"], p["roll_free"])

    def f(t, y):
        vx, vy, vz, wx, wy, wz, Q0, Q1, Q2, Q3 = y
        n = math.sqrt(Q0 * Q0 + Q1 * Q1 + Q2 * Q2 + Q3 * Q3)
        w, x, yq, z = Q0 / n, -Q1 / n, -Q2 / n, -Q3 / n   # conjugate: R^T
        vb0 = ((1 - 2 * (yq * yq + z * z)) * vx + 2 * (x * yq - w * z) * vy +
               2 * (x * z + w * yq) * vz)
        vb1 = (2 * (x * yq + w * z) * vx + (1 - 2 * (x * x + z * z)) * vy +
               2 * (yq * z - w * x) * vz)
        vb2 = (2 * (x * z - w * yq) * vx + 2 * (yq * z + w * x) * vy +
               (1 - 2 * (x * x + yq * yq)) * vz)
        V = math.sqrt(vb0 * vb0 + vb1 * vb1 + vb2 * vb2)
        h0, h1, h2 = vb0 / V, vb1 / V, vb2 / V
        F0, F1, F2 = La * (1 - h0 * h0), -La * h0 * h1, -La * h0 * h2
        # M = r x F, r = (-xs, 0, -y_cg)
        M0 = 0.0 * F2 - (-ycg) * F1
        M1 = (-ycg) * F0 - (-xs) * F2
        M2 = (-xs) * F1 - 0.0 * F0
        M1 -= I * Cmq * wy
        M2 -= I * Cmq * wz
        # xi-dot = w x e - F/(m V), e = x-axis; moment -I C e x xi-dot
        xd1, xd2 = wz - F1 / (m * V), -wy - F2 / (m * V)
        M1 -= I * Cmad * (-xd2)
        M2 -= I * Cmad * xd1
        M1 += I * wx * Cnpa * h1
        M2 += I * wx * Cnpa * h2
        M2 += I * om2 * thT
        M0 = M0 + Ix * Clp * (wx - pss) if free else 0.0
        w, x, yq, z = Q0 / n, Q1 / n, Q2 / n, Q3 / n
        Fi0 = ((1 - 2 * (yq * yq + z * z)) * F0 + 2 * (x * yq - w * z) * F1 +
               2 * (x * z + w * yq) * F2)
        Fi1 = (2 * (x * yq + w * z) * F0 + (1 - 2 * (x * x + z * z)) * F1 +
               2 * (yq * z - w * x) * F2)
        Fi2 = (2 * (x * z - w * yq) * F0 + 2 * (yq * z + w * x) * F1 +
               (1 - 2 * (x * x + yq * yq)) * F2)
        return [Fi0 / m, Fi1 / m, Fi2 / m, M0 / Ix,
                (M1 - (Ix - I) * wz * wx) / I, (M2 - (I - Ix) * wx * wy) / I,
                0.5 * (-Q1 * wx - Q2 * wy - Q3 * wz),
                0.5 * (Q0 * wx + Q2 * wz - Q3 * wy),
                0.5 * (Q0 * wy + Q3 * wx - Q1 * wz),
                0.5 * (Q0 * wz + Q1 * wy - Q2 * wx)]
    return f


def flexible_dualspin(p):
    n, nq, th = p["n"], p["nq"], p["th"]
    S = np.array(p["S"]).reshape(n, n)
    aff = np.array(p["aff"])
    cols = np.array(p["Ainv"]).reshape(nq, nq)[:, th:th + 2]
    Om, ph, tu = p["Omega"], p["unbalance_phase"], p["unbalance"] * p["Omega"] ** 2

    def f(t, y):
        d = S @ y + aff                         # 002 Eqs. 6-14, linear part
        psi = Om * t + ph                       # rotor unbalance torque
        d[nq:2 * nq] += cols @ np.array([tu * math.sin(psi),
                                          -tu * math.cos(psi)])
        return d
    return f


def aec_bearing(p):
    # seed 000 Table 1 and Eqs. 11a-11c, 12, 22 (bench/aec_scipy.py)
    m, mr, b, br = 751.97, 13.32, 0.442, 0.096
    I11b, I22b = 117.12, 118.88
    A, C, beta, gamma, s0 = 1.80, 3.59, 1.75, 0.32, 37.70
    k3, c, rb = p["k3"], p["c"], p["rho_bar"]
    mu = m * mr / (m + mr)
    Ab = A + mu * br * (b + br)
    sh = A + mu * (b + br) ** 2
    It1 = I11b - sh + mu * b * (b + br)
    It2 = I22b - sh + mu * b * (b + br)
    l1, l2 = C * s0 / I11b, C * s0 / I22b
    r1, r2 = Ab / I11b, Ab / I22b
    s1, s2 = mu * b * br / It1, mu * b * br / It2
    bb, gt, g = beta / I22b, gamma / It2, gamma / beta
    det = (1 - bb) * s2 - r2

    def f(t, y):
        u1, u2, f1, f2, d1, d2, w = y
        phi = math.hypot(f1, f2)
        k = k3 * phi * phi
        T1 = c * d1 + k * (f1 + rb * f2)
        T2 = c * d2 + k * (f2 - rb * f1)
        t1, t2 = T1 / It1, T2 / It2
        a1 = -(l1 * (u2 + d2) + t1) / (r1 - s1)
        R2 = l2 * (u1 + d1) + bb * g * w
        R4 = t2 + gt * w
        du2 = (R2 * s2 - r2 * R4) / det
        a2 = ((1 - bb) * R4 - R2) / det
        return [t1 - s1 * a1, du2, d1, d2, a1, a2, -g * w - du2]
    p["y0_own"] = [C * s0 * math.tan(p["cone0"]) / I11b, 0, 0, 0, 0, 0, 0]
    return f


def main():
    case = json.load(open(sys.argv[1]))
    reps = int(sys.argv[2]) if len(sys.argv) > 2 else 3
    p = case["p"]
    f = globals()[case["model"]](p)
    y0 = p.get("y0_own", case["y0"])
    T, dt = case["t_end"], case["dt_out"]
    grid = dt * np.arange(int(math.floor(T / dt + 1e-9)) + 1)
    if grid[-1] < T - 1e-12 * max(T, 1):
        grid = np.append(grid, T)
    if reps == 0:
        f(0.0, y0)
        return
    walls = []
    for _ in range(reps):
        CountedDOP853.steps = 0
        t0 = time.perf_counter()
        sol = solve_ivp(f, (0.0, T), y0, method=CountedDOP853,
                        rtol=case["rtol"], atol=case["atol"], t_eval=grid)
        walls.append(time.perf_counter() - t0)
        if sol.status != 0:
            sys.exit("scipy failed: " + sol.message)
    walls.sort()
    steps, ns = CountedDOP853.steps, sol.y.shape[1]
    name = case["deck"].split("/")[-1]
    print("scipy  %-26s DOP853  samples   dim %d steps %d rejected - nfev %d "
          "samples %d rhs/step %.2f rhs/sample %.2f wall min %.6f med %.6f "
          "max %.6f" % (name, len(y0), steps, sol.nfev, ns, sol.nfev / steps,
                        sol.nfev / ns, walls[0], walls[len(walls) // 2],
                        walls[-1]))
    print("final " + " ".join("%.17g" % v for v in sol.y[:, -1]))


if __name__ == "__main__":
    main()
