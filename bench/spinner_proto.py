# bench/spinner_proto.py: a copy of the theory note's prototype
# (/work/notes/spinner/scratch/proto.py, written independently of the C
# model from equations.md), kept unchanged as the scipy side of
# bench/spinner_scipy.py.
"""Independent scratch prototype of the configurable spinner equations
(Kane's method, barycentric correction), written from equations.md.
Used only to check the derivation (energy/|H| invariants, power balance)
and to compute reference numbers. Not project code.

Generalised speeds u = [w(3), Omega_i (rotors), damper speeds...].
State y = [q(4) scalar-first body->inertial, phi_i (rotors), damper coords, u].
"""
import numpy as np

E3 = np.eye(3)


def skew(v):
    return np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])


def rot(a, phi):
    a = np.asarray(a, float)
    K = skew(a)
    return E3 + np.sin(phi) * K + (1 - np.cos(phi)) * K @ K


def frame_with_z(a):
    """rotation matrix whose third column is a (rotor frame -> b at phi=0)"""
    a = np.asarray(a, float) / np.linalg.norm(a)
    t = np.array([1.0, 0, 0]) if abs(a[0]) < 0.9 else np.array([0, 1.0, 0])
    x = np.cross(t, a)
    x /= np.linalg.norm(x)
    y = np.cross(a, x)
    return np.column_stack([x, y, a])


def qmul(p, q):
    p0, pv = p[0], p[1:]
    q0, qv = q[0], q[1:]
    return np.concatenate([[p0 * q0 - pv @ qv], p0 * qv + q0 * pv + np.cross(pv, qv)])


def qrot(q):
    """body->inertial rotation matrix from scalar-first quaternion"""
    q = q / np.linalg.norm(q)
    w, x, y, z = q
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


class Spinner:
    """platform: dict(m, r (c.m. from O), I (3x3 about own c.m.))
    rotors: list of dict(a, c, m, J (3x3 rotor frame, z = axis), fric, motor)
        motor: None | ('const', g) | ('pi', Om_cmd, kp, ki)  (ki uses an extra state)
    dampers: list of dict(type, carrier (-1 platform or rotor index), ...)
      spring : p, n, m, k, c
      pend   : h, e_h, e0, l, m, k, c      (ball: same with k=0, c = c_b*l^2)
      ring   : p, n, beta, A, gamma        (viscous ring / viscous wheel)
      slug   : p, m, J, nu
    torque: constant body torque on the platform (3,)
    gg: None | dict(wo, n_orbit (inertial), o0 (inertial radial at t=0))
    """

    def __init__(self, platform, rotors=(), dampers=(), torque=None, gg=None,
                 torque_inertial=None):
        self.pl = platform
        self.rot = list(rotors)
        self.dmp = list(dampers)
        self.torque = np.zeros(3) if torque is None else np.asarray(torque, float)
        self.torque_in = None if torque_inertial is None else np.asarray(torque_inertial, float)
        self.gg = gg
        N = len(self.rot)
        self.N = N
        for r in self.rot:
            r['a'] = np.asarray(r['a'], float) / np.linalg.norm(r['a'])
            r['R0'] = frame_with_z(r['a'])
            r['c'] = np.asarray(r['c'], float)
        # speeds / coords layout
        nu = 3 + N
        nq = 0
        for d in self.dmp:
            t = d['type']
            if t in ('spring', 'pend', 'path'):
                d['iu'] = nu; d['iq'] = nq; nu += 1; nq += 1
            elif t == 'ring':
                d['iu'] = nu; d['iq'] = None; nu += 1
            elif t == 'slug':
                d['iu'] = nu; d['iq'] = None; nu += 3
            elif t == 'cluster':
                # particles p: mass m_p, carrier-frame position Q + r_p + Psi_p eta - 0.5 (eta D_p eta) e_p
                Nm = d['Psi'].shape[2]; d['Nm'] = Nm
                d['iu'] = nu; d['iq'] = nq; nu += Nm; nq += Nm
                d['Q'] = np.asarray(d['Q'], float)
            elif t == 'flexL':
                Nm = d['P'].shape[1]; d['Nm'] = Nm
                d['iu'] = nu; d['iq'] = nq; nu += Nm; nq += Nm
                d['C'] = np.asarray(d.get('C', np.eye(3)), float); d['Q'] = np.asarray(d['Q'], float)
            for key in ('p', 'n', 'h', 'e_h', 'e0'):
                if key in d:
                    d[key] = np.asarray(d[key], float)
            if t == 'pend':
                d['e_h'] = d['e_h'] / np.linalg.norm(d['e_h'])
                d['e0'] = d['e0'] / np.linalg.norm(d['e0'])
                d['e1'] = np.cross(d['e_h'], d['e0'])
            if 'n' in d:
                d['n'] = d['n'] / np.linalg.norm(d['n'])
        self.nu = nu
        self.nq = nq
        # integrator states for PI motor loops
        self.nz = 0
        for r in self.rot:
            m = r.get('motor')
            if m is not None and m[0] == 'pi':
                r['iz'] = self.nz; self.nz += 1
        self.Mtot = platform['m'] + sum(r['m'] for r in self.rot) + \
            sum(d.get('m', 0.0) * len(d.get('mirror', (1,))) for d in self.dmp) + \
            sum(np.sum(d['mp']) for d in self.dmp if d['type'] == 'cluster')
        self.ny = 4 + N + nq + nu + self.nz

    # ---- state access -------------------------------------------------
    def split(self, y):
        N, nq, nu = self.N, self.nq, self.nu
        q = y[0:4]
        phi = y[4:4 + N]
        qd = y[4 + N:4 + N + nq]
        u = y[4 + N + nq:4 + N + nq + nu]
        z = y[4 + N + nq + nu:]
        return q, phi, qd, u, z

    def carrier(self, K, phi, u):
        w = u[0:3]
        n = self.nu
        W = np.zeros((3, n), dtype=u.dtype); W[:, 0:3] = E3
        if K < 0:
            return dict(R=E3, c=np.zeros(3), wK=w.copy(), W=W, al0=np.zeros(3), K=K)
        r = self.rot[K]
        a = r['a']; Om = u[3 + K]
        R = rot(a, phi[K]) @ r['R0']
        W[:, 3 + K] = a
        return dict(R=R, c=r['c'], wK=w + Om * a, W=W, al0=Om * np.cross(w, a), K=K)

    def point(self, car, d, u):
        """V (3xn) and a0 for carrier-fixed point at r = c + d"""
        w = u[0:3]
        r = car['c'] + d
        V = np.zeros((3, self.nu), dtype=u.dtype); V[:, 0:3] = -skew(r)
        wK = car['wK']
        a0 = np.cross(wK, np.cross(wK, d))
        if car['K'] >= 0:
            rr = self.rot[car['K']]
            a = rr['a']; Om = u[3 + car['K']]
            V[:, 3 + car['K']] = np.cross(a, d)
            c = car['c']
            a0 = a0 + np.cross(w, np.cross(w, c)) + Om * np.cross(np.cross(w, a), d)
        return r, V, a0

    def elements(self, y, t=0.0):
        q, phi, qd, u, z = self.split(y)
        w = u[0:3]
        n = self.nu
        els = []  # (m, r, V, a0, I, W, al0, omega)
        pl = self.pl
        Vp = np.zeros((3, n), dtype=u.dtype); Vp[:, 0:3] = -skew(pl['r'])
        Wp = np.zeros((3, n), dtype=u.dtype); Wp[:, 0:3] = E3
        els.append((pl['m'], np.asarray(pl['r'], float), Vp,
                    np.cross(w, np.cross(w, pl['r'])), np.asarray(pl['I'], float),
                    Wp, np.zeros(3), w))
        cars = {-1: self.carrier(-1, phi, u)}
        for i, r in enumerate(self.rot):
            car = self.carrier(i, phi, u)
            cars[i] = car
            # rotor c.m. is a platform point
            rr, V, a0 = self.point(cars[-1], r['c'], u)
            I = car['R'] @ r['J'] @ car['R'].T
            els.append((r['m'], rr, V, a0, I, car['W'], car['al0'], car['wK']))
        for d in self.dmp:
            car = cars[d['carrier']]
            R = car['R']; wK = car['wK']
            t_ = d['type']
            if t_ == 'spring':
                x = qd[d['iq']]; xd = u[d['iu']]
                rho = d['p'] + x * d['n']; drho = d['n']
                rr, V, a0 = self.point(car, R @ rho, u)
                V[:, d['iu']] = R @ drho
                a0 = a0 + 2 * np.cross(wK, R @ drho * xd)
                els.append((d['m'], rr, V, a0, np.zeros((3, 3)), np.zeros((3, n), dtype=u.dtype),
                            np.zeros(3), wK))
            elif t_ == 'pend':
                th = qd[d['iq']]; thd = u[d['iu']]
                l = d['l']
                er = np.cos(th) * d['e0'] + np.sin(th) * d['e1']
                et = -np.sin(th) * d['e0'] + np.cos(th) * d['e1']
                rho = d['h'] + l * er
                rr, V, a0 = self.point(car, R @ rho, u)
                V[:, d['iu']] = R @ (l * et)
                a0 = a0 + 2 * np.cross(wK, R @ (l * et) * thd) + R @ (-l * er) * thd ** 2
                els.append((d['m'], rr, V, a0, np.zeros((3, 3)), np.zeros((3, n), dtype=u.dtype),
                            np.zeros(3), wK))
            elif t_ == 'path':
                sq = qd[d['iq']]; sd = u[d['iu']]
                rho_, d1, d2 = d['path'](sq)
                for sg in d.get('mirror', (1.0,)):
                    rho = d['p'] + sg * rho_
                    rr, V, a0 = self.point(car, R @ rho, u)
                    V[:, d['iu']] = sg * (R @ d1)
                    a0 = a0 + 2 * np.cross(wK, sg * (R @ d1) * sd) + sg * (R @ d2) * sd ** 2
                    els.append((d['m'], rr, V, a0, np.zeros((3, 3)), np.zeros((3, n), dtype=u.dtype),
                                np.zeros(3), wK))
            elif t_ == 'cluster':
                Nm = d['Nm']; e = qd[d['iq']:d['iq'] + Nm]; ed = u[d['iu']:d['iu'] + Nm]
                for p in range(len(d['mp'])):
                    Psi = d['Psi'][p]                       # 3 x Nm
                    Dp = d['D'][p] if d.get('D') is not None else None
                    rho = d['Q'] + d['r'][p] + Psi @ e
                    dr = Psi.copy()
                    acc = np.zeros(3, dtype=u.dtype)
                    if Dp is not None:
                        ep = d['eax'][p]
                        rho = rho - 0.5 * (e @ Dp @ e) * ep
                        dr = dr - np.outer(ep, Dp @ e)
                        acc = acc - (ed @ Dp @ ed) * ep
                    rr, V, a0 = self.point(car, R @ rho, u)
                    V[:, d['iu']:d['iu'] + Nm] = R @ dr
                    a0 = a0 + 2 * np.cross(wK, R @ (dr @ ed)) + R @ acc
                    els.append((d['mp'][p], rr, V, a0, np.zeros((3, 3)), np.zeros((3, n), dtype=u.dtype),
                                np.zeros(3), wK))
            elif t_ == 'ring':
                wf = u[d['iu']]
                nb = R @ d['n']
                rr, V, a0 = self.point(car, R @ d['p'], u)
                W = car['W'].copy(); W[:, d['iu']] = nb
                al0 = car['al0'] + wf * np.cross(wK, nb)
                I = d['A'] * (E3 - np.outer(nb, nb)) + d['beta'] * np.outer(nb, nb)
                els.append((d.get('m', 0.0), rr, V, a0, I, W, al0, wK + wf * nb))
            elif t_ == 'slug':
                us = u[d['iu']:d['iu'] + 3]
                rr, V, a0 = self.point(car, R @ d['p'], u)
                W = np.zeros((3, n), dtype=u.dtype); W[:, d['iu']:d['iu'] + 3] = E3
                els.append((d['m'], rr, V, a0, d['J'] * E3, W, np.cross(w, us), us))
        return els, cars

    # ---- dynamics -----------------------------------------------------
    def mass_rhs(self, y, t=0.0):
        q, phi, qd, u, z = self.split(y)
        w = u[0:3]
        n = self.nu
        els, cars = self.elements(y, t)
        M = np.zeros((n, n), dtype=u.dtype); Rm = np.zeros(n, dtype=u.dtype)
        P = np.zeros((3, n), dtype=u.dtype); A0 = np.zeros(3, dtype=u.dtype)
        for (m, r, V, a0, I, W, al0, om) in els:
            M += m * V.T @ V + W.T @ I @ W
            Rm += m * V.T @ a0 + W.T @ (I @ al0 + np.cross(om, I @ om))
            P += m * V; A0 += m * a0
        for d in self.dmp:
            if d['type'] != 'flexL':
                continue
            car = cars[d['carrier']]; Nm = d['Nm']; iu = d['iu']
            RK = car['R'] @ d['C']; Pb = RK @ d['P']; Hb = RK @ d['H']
            rQ, VQ, aQ0 = self.point(car, car['R'] @ d['Q'], u)
            WK = car['W']; wK = car['wK']; alK0 = car['al0']
            vQ = VQ @ u; ed = u[iu:iu + Nm]
            cpl = Pb.T @ VQ + Hb.T @ WK          # Nm x n (zero in the eta columns)
            M[iu:iu + Nm, :] += cpl; M[:, iu:iu + Nm] += cpl.T
            M[iu:iu + Nm, iu:iu + Nm] += np.eye(Nm)
            Rm += VQ.T @ np.cross(wK, Pb @ ed) + WK.T @ (np.cross(wK, Hb @ ed) + np.cross(vQ, Pb @ ed))
            Rm[iu:iu + Nm] += Pb.T @ (aQ0 - np.cross(wK, vQ)) + Hb.T @ alK0
            P[:, iu:iu + Nm] += Pb
            A0 += np.cross(wK, Pb @ ed)
        M -= P.T @ P / self.Mtot
        Rm -= P.T @ A0 / self.Mtot
        F = self.gen_forces(y, t, els, cars)
        return M, F - Rm, els, cars

    def motor(self, i, t, y):
        q, phi, qd, u, z = self.split(y)
        r = self.rot[i]
        m = r.get('motor')
        if m is None:
            return 0.0
        if m[0] == 'const':
            return m[1]
        if m[0] == 'pi':
            Om = u[3 + i]
            return m[2] * (m[1] - Om) + m[3] * z[r['iz']]
        raise ValueError

    def gen_forces(self, y, t, els, cars):
        q, phi, qd, u, z = self.split(y)
        w = u[0:3]
        F = np.zeros(self.nu, dtype=u.dtype)
        F[0:3] += self.torque
        if self.torque_in is not None:
            C = qrot(q)
            F[0:3] += C.T @ self.torque_in
        for i, r in enumerate(self.rot):
            F[3 + i] += self.motor(i, t, y) - r.get('fric', 0.0) * u[3 + i]
        for d in self.dmp:
            t_ = d['type']
            if t_ in ('spring', 'pend', 'path'):
                F[d['iu']] += -d.get('k', 0.0) * qd[d['iq']] - d.get('c', 0.0) * u[d['iu']]
            elif t_ == 'ring':
                F[d['iu']] += -d['gamma'] * u[d['iu']]
            elif t_ in ('flexL', 'cluster'):
                Nm = d['Nm']; e = qd[d['iq']:d['iq'] + Nm]; ed = u[d['iu']:d['iu'] + Nm]
                F[d['iu']:d['iu'] + Nm] += -d['K'] @ e - d['Cd'] @ ed if t_ == 'cluster' else -d['sigma'] ** 2 * e - 2 * d['delta'] * d['sigma'] * ed
            elif t_ == 'slug':
                car = cars[d['carrier']]
                us = u[d['iu']:d['iu'] + 3]
                tau = -d['nu'] * (us - car['wK'])  # on slug
                F[d['iu']:d['iu'] + 3] += tau
                F += -car['W'].T @ tau           # reaction on carrier
        if self.gg is not None:
            F += self.gg_forces(y, t, els)
        return F

    def ohat_body(self, y, t):
        g = self.gg
        q = y[0:4]
        C = qrot(q)
        nrm = np.asarray(g['n'], float); o0 = np.asarray(g['o0'], float)
        o_in = rot(nrm, g['wo'] * t) @ o0
        return C.T @ o_in

    def cm(self, els):
        return sum(e[0] * e[1] for e in els) / self.Mtot

    def gg_forces(self, y, t, els):
        wo = self.gg['wo']
        o = self.ohat_body(y, t)
        rc = self.cm(els)
        G = wo ** 2 * (3 * np.outer(o, o) - E3)
        F = np.zeros(self.nu, dtype=y.dtype)
        for (m, r, V, a0, I, W, al0, om) in els:
            F += V.T @ (m * G @ (r - rc)) + W.T @ (3 * wo ** 2 * np.cross(o, I @ o))
        return F

    def gg_potential(self, y, t, els):
        wo = self.gg['wo']
        o = self.ohat_body(y, t)
        rc = self.cm(els)
        Vg = 0.0
        for (m, r, V, a0, I, W, al0, om) in els:
            rr = r - rc
            # -(1/2) wo^2 (3 (o.r)^2 - r.r) for particles, -(3/2) wo^2 o.I o + tr terms
            Vg += -0.5 * wo ** 2 * m * (3 * (o @ rr) ** 2 - rr @ rr)
            Vg += 0.5 * wo ** 2 * (3 * o @ I @ o - np.trace(I))
        return Vg

    def rhs(self, t, y):
        q, phi, qd, u, z = self.split(y)
        M, f, els, cars = self.mass_rhs(y, t)
        ud = np.linalg.solve(M, f)
        w = u[0:3]
        dq = 0.5 * qmul(q, np.concatenate([[0.0], w]))
        dphi = u[3:3 + self.N]
        dqd = np.zeros(self.nq, dtype=y.dtype)
        for d in self.dmp:
            if d['type'] in ('flexL', 'cluster'):
                dqd[d['iq']:d['iq'] + d['Nm']] = u[d['iu']:d['iu'] + d['Nm']]
            elif d['iq'] is not None:
                dqd[d['iq']] = u[d['iu']]
        dz = np.zeros(self.nz, dtype=y.dtype)
        for i, r in enumerate(self.rot):
            m = r.get('motor')
            if m is not None and m[0] == 'pi':
                dz[r['iz']] = m[1] - u[3 + i]
        return np.concatenate([dq, dphi, dqd, ud, dz])

    # ---- invariants -----------------------------------------------------
    def energy(self, y, t=0.0):
        q, phi, qd, u, z = self.split(y)
        M, f, els, cars = self.mass_rhs(y, t)
        T = 0.5 * u @ M @ u
        V = 0.0
        for d in self.dmp:
            if d['type'] in ('spring', 'pend', 'path'):
                V += 0.5 * d.get('k', 0.0) * qd[d['iq']] ** 2
            elif d['type'] == 'flexL':
                e = qd[d['iq']:d['iq'] + d['Nm']]; V += 0.5 * np.sum(d['sigma'] ** 2 * e ** 2)
            elif d['type'] == 'cluster':
                e = qd[d['iq']:d['iq'] + d['Nm']]; V += 0.5 * e @ d['K'] @ e
        return T, V

    def momentum(self, y, t=0.0):
        """H about the system c.m., body components"""
        q, phi, qd, u, z = self.split(y)
        els, cars = self.elements(y, t)
        rc = self.cm(els)
        vc = sum(e[0] * (e[2] @ u) for e in els) / self.Mtot
        H = np.zeros(3)
        for (m, r, V, a0, I, W, al0, om) in els:
            H += m * np.cross(r - rc, V @ u - vc) + I @ om
        for d in self.dmp:
            if d['type'] == 'flexL':
                car = cars[d['carrier']]; RK = car['R'] @ d['C']
                ed = u[d['iu']:d['iu'] + d['Nm']]
                rQ = car['c'] + car['R'] @ d['Q']
                H += np.cross(rQ - rc, RK @ d['P'] @ ed) + RK @ d['H'] @ ed
        return H

    def dissipation(self, y, t=0.0):
        q, phi, qd, u, z = self.split(y)
        D = 0.0
        els, cars = self.elements(y, t)
        for i, r in enumerate(self.rot):
            D += r.get('fric', 0.0) * u[3 + i] ** 2
        for d in self.dmp:
            if d['type'] in ('spring', 'pend', 'path'):
                D += d.get('c', 0.0) * u[d['iu']] ** 2
            elif d['type'] == 'ring':
                D += d['gamma'] * u[d['iu']] ** 2
            elif d['type'] == 'flexL':
                ed = u[d['iu']:d['iu'] + d['Nm']]; D += np.sum(2 * d['delta'] * d['sigma'] * ed ** 2)
            elif d['type'] == 'cluster':
                ed = u[d['iu']:d['iu'] + d['Nm']]; D += ed @ d['Cd'] @ ed
            elif d['type'] == 'slug':
                us = u[d['iu']:d['iu'] + 3]
                rel = us - cars[d['carrier']]['wK']
                D += d['nu'] * rel @ rel
        return D

    def motor_power(self, y, t=0.0):
        q, phi, qd, u, z = self.split(y)
        return sum(self.motor(i, t, y) * u[3 + i] for i in range(self.N))

    def state(self, w, Om=(), qd=None, ud=None, q=(1, 0, 0, 0), phi=None):
        y = np.zeros(self.ny)
        y[0:4] = q
        if phi is not None:
            y[4:4 + self.N] = phi
        if qd is not None:
            y[4 + self.N:4 + self.N + self.nq] = qd
        o = 4 + self.N + self.nq
        y[o:o + 3] = w
        y[o + 3:o + 3 + self.N] = Om
        if ud is not None:
            y[o + 3 + self.N:o + self.nu] = ud
        return y
