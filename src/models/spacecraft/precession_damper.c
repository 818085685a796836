/* precession_damper.c: spinning axisymmetric spacecraft with a pendulum (or
 * fluid-slug) mass m free to turn about the symmetry axis at radius R in a
 * plane a distance h from the body centre of mass, with viscous drag.
 * Seed 003 (Platus), Eq. (22) and Fig. 2, modelled as the coupled two-body
 * system, not only the formula (docs/coning-spacecraft.md):
 *   r(alpha) = (h, R cos alpha, R sin alpha) body frame (x = symmetry axis),
 *   generalised velocities v = (omega, alphadot), T = v' A(alpha) v / 2,
 *   A = [[J_B + m_r K, m_r K x], [x' m_r K, m_r R^2]], K = |r|^2 1 - r r',
 *   m_r = m M/(m + M) (two-body reduced mass: the system centre of mass moves
 *   with the damper), momenta (H_b, p_alpha) = A v;
 *   dH_b/dt = H_b x omega            (torque-free system, body components)
 *   dp_alpha/dt = dT/dalpha|_v + Q,  Q = -c (alphadot - omega_d)
 *   dW/dt = Q alphadot               (work of the damper torque: T - T0 = W)
 * omega_d = 0 is the passive damper; the driven unbalanced rotor of the
 * paper (Ref. 7) is a speed loop with the same gain c driving the rotor at
 * omega_d, by default -2 phidot, so the drag it feels in the precessing
 * frame is reversed (Phi < 0 with phidot > 0: it damps a prolate body).
 * Eq. (22), M_zeta = m psidot^2 R h sin(Phi), with the yaw equation (11)
 * gives, for the damper locked in the precessing frame (c |Q| below
 * m psidot^2 h R theta), d(theta^2)/dt = 2 c ((1 - mu) p + omega_d)/(mu p I);
 * with the damper dragged along by the body (large c), a small-oscillation
 * energy sink gives an exponential rate (derived in docs). */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>
#include "coning/coning_sc.h"

typedef coning_sc_damper_params P;

static const coning_param params[] = {
    CONING_PARAM_REAL(CONING_SEC_PARAM, P, Ix, "I_x", "kg m^2", NAN, 0,
                      INFINITY, CONING_F_GT_MIN,
                      "body roll inertia I_x about its centre of mass"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P, It, "I", "kg m^2", NAN, 0, INFINITY,
                      CONING_F_GT_MIN, "body transverse inertia I"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P, M_body, "M_body", "kg", 0.0, 0, INFINITY, 0,
        "body mass, for the reduced mass m M/(m + M) (0: M >> m)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P, m, "m", "kg", NAN, 0, INFINITY,
                      CONING_F_GT_MIN,
                      "damper (pendulum or fluid slug) mass m (003 Eq. 22)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P, R, "R", "m", NAN, 0, INFINITY,
                      CONING_F_GT_MIN, "damper radius R (Fig. 2)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P, h, "h", "m", NAN, -INFINITY,
                      INFINITY, CONING_F_NONZERO,
                      "axial distance h of the damper plane from the centre of "
                      "mass (Fig. 2)"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P, c, "c", "N m s/rad", NAN, 0, INFINITY, 0,
        "viscous drag coefficient (driven: speed-loop gain) on the damper"),
    CONING_PARAM_ENUM(
        CONING_SEC_PARAM, P, drive, "drive", "passive|driven", 0,
        "passive damper, or actively driven unbalanced rotor (003, Ref. 7)"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P, omega_d, "omega_d", "rad/s", NAN, -INFINITY,
        INFINITY, CONING_F_DERIVED_OK,
        "driven rotor rate relative to the body (default -2 (1 - mu) p)"),
    CONING_PARAM_REAL(
        CONING_SEC_INITIAL, P, theta0, "theta", "rad", NAN, 0, M_PI / 2,
        CONING_F_GT_MIN,
        "initial coning angle of the body axis from the angular momentum"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, P, p0, "p", "rad/s", NAN, -INFINITY,
                      INFINITY, CONING_F_NONZERO, "initial body roll rate p"),
    CONING_PARAM_REAL(
        CONING_SEC_INITIAL, P, Phi0, "Phi", "rad", 0.0, -INFINITY, INFINITY, 0,
        "initial damper angle Phi from -zeta toward eta (Fig. 2)"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, P, alphadot0, "alphadot", "rad/s",
                      NAN, -INFINITY, INFINITY, CONING_F_DERIVED_OK,
                      "initial damper rate relative to the body (default -(1 - "
                      "mu) p: at rest "
                      "in the precessing frame)"),
};

static const coning_quantity derived[] = {
    CONING_DERIVED(P, mu, "mu", "1", "I_x/I"),
    CONING_DERIVED(P, m_r, "m_r", "kg", "reduced damper mass"),
    CONING_DERIVED(P, omega_d, "omega_d", "rad/s",
                   "rotor rate command relative to the body (0: passive)"),
    CONING_DERIVED(P, rate_locked, "rate_locked", "rad^2/s",
                   "d(theta^2)/dt with the damper locked in the precessing "
                   "frame (Eq. 22)"),
    CONING_DERIVED(P, lambda_dragged, "lambda_dragged", "1/s",
                   "theta exponent, passive damper dragged with the body"),
    CONING_DERIVED_DISP(
        P, tilt, "tilt", "rad", "deg", 180.0 / M_PI,
        "principal-axis tilt from the damper mass (residual cone)"),
    CONING_DERIVED_DISP(
        P, theta_unlock, "theta_unlock", "rad", "deg", 180.0 / M_PI,
        "cone angle below which the damper slips (locked damping ends)"),
};

enum {
  O_THETA,
  O_P,
  O_PHI,
  O_ALPHADOT,
  O_MZETA,
  O_ENERGY,
  O_WORK,
  O_OMY,
  O_PSIDOT,
  O_DP,
  NOUT
};

static const coning_quantity outputs[] = {
    CONING_OUTPUT_DISP("theta", "rad", "deg", 180.0 / M_PI,
                       "coning angle of the body axis about H"),
    CONING_OUTPUT("p", "rad/s", "body roll rate"),
    CONING_OUTPUT_DISP("Phi", "rad", "deg", 180.0 / M_PI,
                       "damper angle from -zeta toward eta (Fig. 2)"),
    CONING_OUTPUT("alphadot", "rad/s", "damper rate relative to the body"),
    CONING_OUTPUT("M_zeta", "N m",
                  "yaw moment m psidot^2 R h sin(Phi), Eq. (22)"),
    CONING_OUTPUT("T", "J", "kinetic energy"),
    CONING_OUTPUT("W", "J", "work of the damper torque (T - T0 = W)"),
    CONING_OUTPUT("omega_y", "rad/s", "body transverse rate omega_y"),
    CONING_OUTPUT("psidot", "rad/s", "precession rate |H|/I"),
    CONING_OUTPUT_DISP(
        "dp", "rad/s", "mrad/s", 1000.0,
        "roll-rate change p - p0 (the drag's roll torque, after Eq. 22)"),
};

/* the roll-rate change, not p: p moves by 1e-3 of itself and its tick
 * labels (6.305 ...) would run into the axis label */
static const int plot_outputs[] = {O_THETA, O_DP, O_PHI, O_MZETA, -1};

/* A(alpha), 4x4 row-major (see the file comment). */
static void inertia(const P *p, double alpha, double A[16])
{
  const double h = p->h, R = p->R, ca = cos(alpha), sa = sin(alpha);
  const double r[3] = {h, R * ca, R * sa}, r2 = h * h + R * R, mr = p->m_r;
  const double J[3] = {p->Ix, p->It, p->It};
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      A[4 * i + j] =
          mr * ((i == j ? r2 : 0.0) - r[i] * r[j]) + (i == j ? J[i] : 0.0);
  const double kx[3] = {R * R, -h * R * ca, -h * R * sa}; /* K x */
  for (int i = 0; i < 3; i++)
    A[4 * i + 3] = A[12 + i] = mr * kx[i];
  A[15] = mr * R * R;
}

/* Solve the 4x4 system A x = b in place (partial pivoting; A is symmetric
 * positive definite in the RHS, general in init). 0 if singular. */
static int solve4(double A[16], double b[4])
{
  for (int k = 0; k < 4; k++) {
    int piv = k;
    for (int i = k + 1; i < 4; i++)
      if (fabs(A[4 * i + k]) > fabs(A[4 * piv + k])) piv = i;
    if (!(fabs(A[4 * piv + k]) > 0.0)) return 0;
    if (piv != k) {
      for (int j = 0; j < 4; j++) {
        double t = A[4 * k + j];
        A[4 * k + j] = A[4 * piv + j], A[4 * piv + j] = t;
      }
      double t = b[k];
      b[k] = b[piv], b[piv] = t;
    }
    for (int i = k + 1; i < 4; i++) {
      const double f = A[4 * i + k] / A[4 * k + k];
      for (int j = k; j < 4; j++)
        A[4 * i + j] -= f * A[4 * k + j];
      b[i] -= f * b[k];
    }
  }
  for (int k = 3; k >= 0; k--) {
    double s = b[k];
    for (int j = k + 1; j < 4; j++)
      s -= A[4 * k + j] * b[j];
    b[k] = s / A[4 * k + k];
  }
  return 1;
}

void coning_sc_damper_velocity(const P *p, const double y[], double v[4])
{
  double A[16];
  inertia(p, y[CONING_SC_ALPHA], A);
  v[0] = y[CONING_SC_HX], v[1] = y[CONING_SC_HY], v[2] = y[CONING_SC_HZ];
  v[3] = y[CONING_SC_PALPHA];
  if (!solve4(A, v)) v[0] = v[1] = v[2] = v[3] = NAN;
}

double coning_sc_damper_energy(const P *p, const double y[])
{
  double v[4];
  coning_sc_damper_velocity(p, y, v);
  return 0.5 * (v[0] * y[CONING_SC_HX] + v[1] * y[CONING_SC_HY] +
                v[2] * y[CONING_SC_HZ] + v[3] * y[CONING_SC_PALPHA]);
}

static int derive(void *vp, const coning_derive_ctx *ctx, coning_err *err)
{
  (void)ctx; /* reads no files */
  P *p = vp;
  if (p->Ix > 2.0 * p->It)
    return coning_errk(err, CONING_EINPUT, "parameters.I_x",
                       "%g kg m^2 exceeds 2 I = %g kg m^2 "
                       "(triangle inequality of a rigid axisymmetric body)",
                       p->Ix, 2.0 * p->It);
  if (!(p->theta0 < M_PI / 2))
    return coning_errk(err, CONING_EINPUT, "initial.theta",
                       "expected an angle below 90 deg, got %g "
                       "rad",
                       p->theta0);
  p->mu = p->Ix / p->It;
  p->m_r = p->M_body > 0 ? p->m * p->M_body / (p->m + p->M_body) : p->m;
  if (p->drive == CONING_SC_DAMPER_PASSIVE) {
    if (!isnan(p->omega_d) && p->omega_d != 0.0)
      return coning_errk(err, CONING_EINPUT, "parameters.omega_d",
                         "a rotor rate command needs "
                         "drive: driven (got omega_d = %g rad/s with a passive "
                         "damper)",
                         p->omega_d);
    p->omega_d = 0.0;
  } else if (isnan(p->omega_d)) {
    p->omega_d = -2.0 * (1.0 - p->mu) * p->p0;
  }
  const double mu = p->mu, pr = p->p0, phid = (1.0 - mu) * pr;
  p->rate_locked = 2.0 * p->c * (phid + p->omega_d) / (mu * pr * p->It);
  const double mr = p->m_r, j = mr * p->R * p->R;
  p->lambda_dragged =
      p->drive == CONING_SC_DAMPER_PASSIVE && mu != 1.0
          ? -p->c * mr * mr * mu * mu * mu * pr * pr * p->h * p->h * p->R *
                p->R /
                (2.0 * p->It * (mu - 1.0) * (j * j * phid * phid + p->c * p->c))
          : NAN;
  p->tilt = mu != 1.0 ? mr * fabs(p->h) * p->R / fabs(p->Ix - p->It) : NAN;
  const double hold = mr * mu * mu * pr * pr * fabs(p->h) * p->R;
  const double need = p->c * fabs(phid + p->omega_d) / hold;
  p->theta_unlock = need < 1.0 ? asin(need) : M_PI / 2;
  return CONING_OK;
}

/* At t = 0 the body axes are the precessing axes: H_b along
 * (cos theta0, 0, sin theta0), damper at Phi0 (alpha = Phi0 - pi/2), roll
 * rate p0, damper rate alphadot0. Unknowns omega_y, omega_z, |H|, p_alpha
 * from A (p0, omega_y, omega_z, alphadot0) = (|H| u, p_alpha): linear. */
static int init(const void *vp, double y[], coning_err *err)
{
  const P *p = vp;
  const double a0 = p->Phi0 - M_PI / 2;
  const double ad0 =
      isnan(p->alphadot0) ? -(1.0 - p->mu) * p->p0 : p->alphadot0;
  const double u[3] = {cos(p->theta0), 0.0, sin(p->theta0)};
  double A[16], S[16], b[4];
  inertia(p, a0, A);
  for (int i = 0; i < 4; i++) {
    S[4 * i + 0] = A[4 * i + 1];
    S[4 * i + 1] = A[4 * i + 2];
    S[4 * i + 2] = i < 3 ? -u[i] : 0.0;
    S[4 * i + 3] = i < 3 ? 0.0 : -1.0;
    b[i] = -A[4 * i + 0] * p->p0 - A[4 * i + 3] * ad0;
  }
  if (!solve4(S, b))
    return coning_errk(err, CONING_EINPUT, "initial",
                       "cannot place the angular momentum at theta = "
                       "%g rad with these inertias",
                       p->theta0);
  for (int i = 0; i < 3; i++)
    y[CONING_SC_HX + i] = b[2] * u[i];
  y[CONING_SC_ALPHA] = a0;
  y[CONING_SC_PALPHA] = b[3];
  y[CONING_SC_WORK] = 0.0;
  return CONING_OK;
}

static int rhs(double t, const double y[], double dydt[], const void *vp,
               void *ws)
{
  (void)ws;
  const P *p = vp;
  double v[4];
  (void)t; /* autonomous */
  coning_sc_damper_velocity(p, y, v);
  const double *H = y + CONING_SC_HX, a = y[CONING_SC_ALPHA];
  const double *w = v, ad = v[3];
  /* dH_b/dt = H_b x omega */
  dydt[CONING_SC_HX] = H[1] * w[2] - H[2] * w[1];
  dydt[CONING_SC_HY] = H[2] * w[0] - H[0] * w[2];
  dydt[CONING_SC_HZ] = H[0] * w[1] - H[1] * w[0];
  /* dT/dalpha at fixed v: m_r (Omega x r).(Omega x r'), Omega = w + ad x */
  const double R = p->R, ca = cos(a), sa = sin(a);
  const double r[3] = {p->h, R * ca, R * sa}, rp[3] = {0.0, -R * sa, R * ca};
  const double Om[3] = {w[0] + ad, w[1], w[2]};
  const double u1[3] = {Om[1] * r[2] - Om[2] * r[1],
                        Om[2] * r[0] - Om[0] * r[2],
                        Om[0] * r[1] - Om[1] * r[0]};
  const double u2[3] = {Om[1] * rp[2] - Om[2] * rp[1],
                        Om[2] * rp[0] - Om[0] * rp[2],
                        Om[0] * rp[1] - Om[1] * rp[0]};
  const double dTda = p->m_r * (u1[0] * u2[0] + u1[1] * u2[1] + u1[2] * u2[2]);
  const double Q = -p->c * (ad - p->omega_d);
  dydt[CONING_SC_ALPHA] = ad;
  dydt[CONING_SC_PALPHA] = dTda + Q;
  dydt[CONING_SC_WORK] = Q * ad;
  return coning_rhs_status(dydt, CONING_SC_NDAMPER);
}

static void output(double t, const double y[], const void *vp, void *ws,
                   double out[])
{
  (void)ws;
  const P *p = vp;
  double v[4];
  (void)t;
  coning_sc_damper_velocity(p, y, v);
  const double *H = y + CONING_SC_HX;
  const double Hm = sqrt(H[0] * H[0] + H[1] * H[1] + H[2] * H[2]);
  const double ct = H[0] / Hm, th = acos(ct > 1 ? 1 : (ct < -1 ? -1 : ct));
  const double st = sin(th), a = y[CONING_SC_ALPHA];
  double Phi = 0.0;
  if (st > 0) {
    /* zeta = (H/|H| - cos th x)/sin th, eta = zeta x xi (body components) */
    const double z[3] = {0.0, H[1] / Hm / st, H[2] / Hm / st};
    const double e[3] = {0.0, z[2], -z[1]};
    const double rho[3] = {0.0, p->R * cos(a), p->R * sin(a)};
    Phi =
        atan2(rho[1] * e[1] + rho[2] * e[2], -(rho[1] * z[1] + rho[2] * z[2]));
  }
  const double psid = Hm / p->It;
  out[O_THETA] = th;
  out[O_P] = v[0];
  out[O_PHI] = Phi;
  out[O_ALPHADOT] = v[3];
  out[O_MZETA] = p->m_r * psid * psid * p->R * p->h * sin(Phi);
  out[O_ENERGY] = 0.5 * (v[0] * H[0] + v[1] * H[1] + v[2] * H[2] +
                         v[3] * y[CONING_SC_PALPHA]);
  out[O_WORK] = y[CONING_SC_WORK];
  out[O_OMY] = v[1];
  out[O_PSIDOT] = psid;
  out[O_DP] = v[0] - p->p0;
}

/* ---- steady motion (linear_stability) --------------------------------------
 * Passive damper at rest in the body (alphadot = 0) at its initial angle,
 * the body spinning about the principal axis of the whole (body + damper,
 * A's 3 x 3 block) nearest its symmetry axis -- tilted by the damper's
 * product of inertia (derived `tilt`) -- with roll rate p0: then H x omega
 * = 0 and dT/dalpha = m_r (omega x r).(omega x r') = 0 (omega, r and the
 * symmetry axis are coplanar). Kept: H_b, alpha, p_alpha (W only
 * accumulates: cyclic). Zero roots: |H| (conserved) and the symmetry, the
 * damper and H_b turned together about the symmetry axis (right direction
 * (x x H, 1, 0)). Natural sizes: H_b by |H| (a radian of cone), the damper
 * angle by a radian; shares weighted by kinetic energy. Energy sink: the model's lambda_dragged (docs, seed 003
 * Eq. 22 in the dragged regime; references.md R11.3), at the body-frame
 * nutation lambda = (mu - 1) p; mode splitting with the damper's
 * generalised mass j = m_r R^2, no spring, zeta omega_d = c/(2 j) and
 * Omega_c^2 = m_r h^2 (mu p)^2 / I (R6: forcing m R h H/I_t per unit
 * transverse rate). The driven rotor turns relative to the body: its
 * steady motion is periodic in body axes and is not given. */
static int steady(const void *vp, void *ws, coning_steady *s, coning_err *err)
{
  const P *p = vp;
  (void)ws;
  if (p->drive != CONING_SC_DAMPER_PASSIVE)
    return coning_errk(err, CONING_EINPUT, "parameters.drive",
                       "linear_stability needs a passive damper (a driven "
                       "rotor turns relative to the body: no steady motion "
                       "in body axes)");
  const double a0 = p->Phi0 - M_PI / 2;
  double A[16], J[9], ev[3], V[9];
  inertia(p, a0, A);
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      J[3 * i + j] = A[4 * i + j];
  {
    double Jc[9];
    memcpy(Jc, J, sizeof Jc);
    gsl_matrix_view Jm = gsl_matrix_view_array(Jc, 3, 3);
    gsl_vector_view L = gsl_vector_view_array(ev, 3);
    gsl_matrix_view Vm = gsl_matrix_view_array(V, 3, 3);
    gsl_eigen_symmv_workspace *w = gsl_eigen_symmv_alloc(3);
    if (!w) return coning_errf(err, CONING_ENOMEM, "out of memory");
    const int st = gsl_eigen_symmv(&Jm.matrix, &L.vector, &Vm.matrix, w);
    gsl_eigen_symmv_free(w);
    if (st)
      return coning_errf(err, CONING_ENUMERIC,
                         "precession_damper: principal axes failed");
  }
  int b = 0;
  for (int k = 1; k < 3; k++)
    if (fabs(V[k]) > fabs(V[b])) b = k;
  const double om[3] = {p->p0, p->p0 * V[3 + b] / V[b],
                        p->p0 * V[6 + b] / V[b]};
  double *y = s->y;
  for (int i = 0; i < 3; i++)
    y[CONING_SC_HX + i] =
        J[3 * i] * om[0] + J[3 * i + 1] * om[1] + J[3 * i + 2] * om[2];
  y[CONING_SC_ALPHA] = a0;
  y[CONING_SC_PALPHA] = A[12] * om[0] + A[13] * om[1] + A[14] * om[2];
  y[CONING_SC_WORK] = 0.0;
  const double *H = y + CONING_SC_HX;
  const double Hm = sqrt(H[0] * H[0] + H[1] * H[1] + H[2] * H[2]);
  const double lam = (p->mu - 1.0) * p->p0, j = p->m_r * p->R * p->R;
  coning_steady_keep(s, CONING_SC_HX, CONING_COORD_SPIN, Hm, -1);
  coning_steady_keep(s, CONING_SC_HY, CONING_COORD_NUTATION, Hm, -1);
  coning_steady_keep(s, CONING_SC_HZ, CONING_COORD_NUTATION, Hm, -1);
  /* the damper's share by energy: a unit cone of nutation has H^2/(2 I),
   * a unit swing of the damper j lambda^2 / 2 */
  const double wa = j * lam * lam * p->It / (Hm * Hm);
  const size_t ia =
      coning_steady_keep(s, CONING_SC_ALPHA, CONING_COORD_DAMPER, 1.0, 0);
  const size_t ip = coning_steady_keep(s, CONING_SC_PALPHA, CONING_COORD_DAMPER,
                                       j * fabs(lam), 0);
  s->weight[ia] = s->weight[ip] = wa;
  double *g = coning_steady_cons(s, "|H|^2");
  for (int i = 0; i < 3; i++)
    g[i] = 2.0 * H[i];
  double *r = coning_steady_null(s, "damper and H turned about the axis");
  r[1] = -H[2], r[2] = H[1], r[3] = 1.0;
  s->nutation = fabs(lam);
  if (isfinite(p->lambda_dragged) && lam != 0) {
    coning_sink *k = coning_steady_sink(s, "precession damper");
    k->lambda = lam;
    k->sigma = -p->lambda_dragged;
    k->D = k->sigma * lam * p->It * p->It / (p->Ix * fabs(p->p0));
    const double mp = p->mu * p->p0, zw = p->c / (2.0 * j);
    k->r = (p->m_r * p->h * p->h * mp * mp / p->It) / (lam * lam + zw * zw);
  }
  snprintf(s->note, sizeof s->note,
           "body frame, damper at rest at alpha = %g rad; spin axis tilted "
           "%.3g rad by the damper's product of inertia",
           a0, atan2(hypot(om[1], om[2]), om[0]));
  return CONING_OK;
}

static const char *state_name(const void *p, size_t i)
{
  static const char *const n[] = {"H_x", "H_y", "H_z", "alpha", "p_alpha", "W"};
  (void)p;
  return i < CONING_SC_NDAMPER ? n[i] : NULL;
}

const coning_model coning_model_precession_damper = {
    .name = "precession_damper",
    .cite = "003 Eq. (22), Fig. 2",
    .doc = "spinner with a viscous pendulum/slug damper or a driven "
           "unbalanced rotor (coupled two-body model)",
    .params = params,
    .nparams = CONING_COUNT(params),
    .derived = derived,
    .nderived = CONING_COUNT(derived),
    .outputs = outputs,
    .noutputs = NOUT,
    .params_size = sizeof(P),
    .nstate = CONING_SC_NDAMPER,
    .derive = derive,
    .init = init,
    .rhs = rhs,
    .jac = NULL,
    .output = output,
    .state_name = state_name,
    .steady = steady,
    .next_event = NULL,
    .apply_event = NULL,
    .cone_output = O_THETA,
    .phase_output = O_OMY,
    .plot_outputs = plot_outputs,
};
