/* coning_sc_moments_test.c: seed 003 Eqs. (9)-(21), model coning_moments.
 * (a) the paper's example (mu p = pi rad/s, kappa = 0.02, sigma = 10):
 *     fast mode 0.98 pi rad/s, slow mode 0.2/pi rad/s, |lambda| up ~4 %,
 *     time constant 151 s, from Eqs. (17), (19);
 * (b) the exact small-angle roots against the formulas (O(kappa^2));
 * (c) the full nonlinear equations integrated for each pure mode: fitted
 *     coning rate and exponent against the exact roots;
 * (d) the reconstructed Euler-angle equations against an independent
 *     vector form (axis e, edot) with the same moments;
 * (e) torque-free motion against the lead's rigid gyrostat (quaternion
 *     attitude, body-frame Euler equations): same theta, psi, phi, p;
 *     and the same under a constant body-axis torque (roll torque
 *     included), resolved into M_xi, M_eta, M_zeta;
 * (f) error paths;
 * (g) the steady hook's chart (linear_stability) against the Euler form. */
#include <math.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_fit.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_odeiv2.h>

#include "check.h"
#include "coning/coning_sc.h"
#include "coning/err.h"
#include "coning/gyrostat.h"
#include "coning/integrate.h"

static const double DEG = M_PI / 180.0;

typedef coning_sc_moments_params MP;

static void example(MP *p, int mode, double theta0)
{
  memset(p, 0, sizeof *p);
  p->mu = 0.4;        /* open in the paper; only mu p enters theta, psi */
  p->p0 = M_PI / 0.4; /* mu p = pi rad/s */
  p->kappa = 0.02;
  p->sigma = 10.0;
  p->mode = mode;
  p->theta0 = theta0;
  p->psi0 = 0.3, p->phi0 = 0.1;
  p->dtheta0 = p->dpsi0 = NAN;
}

/* samples of a run, for least-squares fits */
enum { NS = 4000 };
typedef struct {
  size_t n;
  double t[NS], th[NS], psi[NS], phi[NS], p[NS];
} hist;

static int keep(double t, const double y[], size_t dim, void *vh)
{
  hist *h = vh;
  (void)dim;
  if (h->n < NS) {
    h->t[h->n] = t, h->th[h->n] = y[CONING_SC_THETA];
    h->psi[h->n] = y[CONING_SC_PSI], h->phi[h->n] = y[CONING_SC_PHI];
    h->p[h->n] = y[CONING_SC_P];
    h->n++;
  }
  return 0;
}

static int run_model(const coning_model *m, void *p, double t_end, double dt,
                     hist *h, coning_err *err)
{
  coning_integ_opts o;
  coning_integ_opts_default(&o);
  o.rtol = 1e-11, o.atol = 1e-13, o.t_end = t_end, o.dt_out = dt;
  double y0[32];
  if (m->init(p, y0, err)) return err->code;
  coning_integ *w = coning_integ_alloc(m, p, &o, err);
  if (!w) return err->code;
  coning_integ_stats st;
  h->n = 0;
  int rc = coning_integ_run(w, y0, keep, h, NULL, &st, err);
  coning_integ_free(w);
  return rc;
}

/* ---- (d) vector form: e the symmetry axis (inertial), per unit I:
 * H = mu p e + e x edot; dH/dt = M = kappa [(X - (X.e) e) + sigma X x e]
 * (M_zeta zeta sin th + M_eta eta sin th, zeta sin th = X - cos th xi,
 * eta sin th = X x xi); roll mu pdot = M.e = 0;
 * eddot = -|edot|^2 e + (M - mu p edot) x e. */
static int vec_rhs(double t, const double y[], double f[], void *vp)
{
  const MP *p = vp;
  (void)t;
  const double *e = y, *ed = y + 3;
  const double X[3] = {1, 0, 0}, xe = e[0];
  const double Xxe[3] = {X[1] * e[2] - X[2] * e[1], X[2] * e[0] - X[0] * e[2],
                         X[0] * e[1] - X[1] * e[0]};
  double M[3], g[3];
  for (int k = 0; k < 3; k++)
    M[k] = p->kappa * ((X[k] - xe * e[k]) + p->sigma * Xxe[k]);
  const double mp = p->mu * y[6];
  for (int k = 0; k < 3; k++)
    g[k] = M[k] - mp * ed[k];
  const double ed2 = ed[0] * ed[0] + ed[1] * ed[1] + ed[2] * ed[2];
  const double gxe[3] = {g[1] * e[2] - g[2] * e[1], g[2] * e[0] - g[0] * e[2],
                         g[0] * e[1] - g[1] * e[0]};
  for (int k = 0; k < 3; k++)
    f[k] = ed[k], f[3 + k] = -ed2 * e[k] + gxe[k];
  f[6] = 0.0;
  return GSL_SUCCESS;
}

static void test_paper_numbers(void)
{
  MP p;
  coning_err err;
  example(&p, CONING_SC_MODE_FAST, 0.5 * DEG);
  CHECK_OK(coning_model_derive(&coning_model_coning_moments, &p, &err), &err);
  /* printed to two digits: "0.98 pi rad/s" */
  CHECK_ABS(p.paper.psidot1 / M_PI, 0.98, 0.005);
  /* "0.2/pi rad/s": sigma kappa/(mu p) exactly */
  CHECK_REL(p.paper.psidot2, 0.2 / M_PI, 1e-14);
  /* "reduce the fast coning frequency ... by only about 2%" */
  CHECK_ABS(1.0 - p.paper.psidot1 / p.mu_p, 0.02, 0.005);
  /* "increase the magnitude of the exponent by about 4%": relative to the
   * pure-yaw exponent kappa/(mu p) of Eq. (21) */
  const double lam0 = p.kappa / p.mu_p;
  CHECK_ABS(p.paper.lambda1 / lam0 - 1.0, 0.04, 0.005);
  /* "time constant tau = 1/lambda_1 of 151 s" (150.71 s unrounded) */
  CHECK_ABS(p.tau1, 151.0, 0.5);
  /* "the slow mode decays with the same time constant" */
  CHECK_REL(p.paper.lambda2, -p.paper.lambda1, 1e-14);
  /* Eq. (21): sigma = 0, growth kappa/(mu p), rate unchanged (Eq. 13) */
  coning_sc_modes m0;
  coning_sc_modes_paper(M_PI, 0.02, 0.0, &m0);
  CHECK_REL(m0.lambda1, 0.02 / M_PI, 1e-14);
  CHECK_REL(m0.psidot1, M_PI, 1e-14);

  /* (b) exact roots satisfy s^2 - i mu p s - kappa(sigma + i) = 0 and agree
   * with Eqs. (17), (19) to O(kappa^2/(mu p)^4) ~ 4e-5 relative (rates
   * measured 4.3e-4 for psidot1, 9e-4 for lambda: bound 2e-3 and 5e-2 on
   * the small slow rate, whose relative correction is larger) */
  const coning_sc_modes *x = &p.exact;
  for (int k = 0; k < 2; k++) {
    const double sr = k ? x->lambda2 : x->lambda1;
    const double si = k ? x->psidot2 : x->psidot1;
    /* real and imaginary parts of the residual */
    const double rr = sr * sr - si * si + p.mu_p * si - p.kappa * p.sigma;
    const double ri = 2 * sr * si - p.mu_p * sr - p.kappa;
    CHECK_ABS(rr, 0.0, 1e-14);
    CHECK_ABS(ri, 0.0, 1e-14);
  }
  CHECK_REL(x->psidot1, p.paper.psidot1, 2e-3);
  CHECK_REL(x->lambda1, p.paper.lambda1, 2e-3);
  CHECK_REL(x->lambda2, p.paper.lambda2, 2e-3);
  CHECK_REL(x->psidot2, p.paper.psidot2, 5e-2);
  printf("paper: psidot1 = %.5f pi, psidot2 = %.5f rad/s, tau = %.2f s, "
         "lambda ratio %.4f\n",
         p.paper.psidot1 / M_PI, p.paper.psidot2, p.tau1,
         p.paper.lambda1 / lam0);
  printf("exact: psidot1 = %.5f pi, psidot2 = %.5f rad/s, tau = %.2f s\n",
         x->psidot1 / M_PI, x->psidot2, 1 / x->lambda1);
}

static void fit(const hist *h, const double *v, int logv, double *slope)
{
  static double tmp[NS];
  double c0, c1, c00, c01, c11, ss;
  for (size_t i = 0; i < h->n; i++)
    tmp[i] = logv ? log(v[i]) : v[i];
  gsl_fit_linear(h->t, 1, tmp, 1, h->n, &c0, &c1, &c00, &c01, &c11, &ss);
  *slope = c1;
}

static void test_nonlinear_modes(void)
{
  /* theta0 = 0.1 deg: the largest angle reached (0.27 deg fast mode) keeps
   * the cos/sin corrections of the nonlinear equations below 1e-5 */
  static hist h;
  for (int mode = 0; mode < 2; mode++) {
    MP p;
    coning_err err;
    example(&p, mode, 0.1 * DEG);
    CHECK_OK(coning_model_derive(&coning_model_coning_moments, &p, &err), &err);
    CHECK_OK(run_model(&coning_model_coning_moments, &p, 150.0, 0.05, &h, &err),
             &err);
    double lam, rate;
    fit(&h, h.th, 1, &lam);
    fit(&h, h.psi, 0, &rate);
    const double lx = mode ? p.exact.lambda2 : p.exact.lambda1;
    const double rx = mode ? p.exact.psidot2 : p.exact.psidot1;
    /* the quasi-steady start differs from the exact mode at O(kappa^2), so
     * a residual of the other mode (relative amplitude ~1e-4) ripples the
     * fit; measured differences 1e-6..1e-5: bound 2e-4 */
    CHECK_REL(lam, lx, 2e-4);
    CHECK_REL(rate, rx, 2e-4);
    printf("mode %d: integrated lambda = %.7f 1/s (tau %.2f s), psidot = "
           "%.6f rad/s; exact %.7f, %.6f; Eq. 19 %.7f\n",
           mode, lam, 1 / fabs(lam), rate, lx, rx,
           mode ? p.paper.lambda2 : p.paper.lambda1);
  }
}

/* At a large angle the pure mode follows the nonlinear quasi-steady rates
 * (Eq. 10 with thetadd = 0, Eq. 11 with psidd = 0) evaluated at the
 * current theta, which Eqs. (17), (19) approximate to first order. */
static void test_large_angle_mode(void)
{
  static hist h;
  MP p;
  coning_err err;
  example(&p, CONING_SC_MODE_FAST, 20.0 * DEG);
  CHECK_OK(coning_model_derive(&coning_model_coning_moments, &p, &err), &err);
  CHECK_OK(run_model(&coning_model_coning_moments, &p, 60.0, 0.5, &h, &err),
           &err);
  double dmax = 0, lmax = 0;
  for (size_t i = 0; i < h.n; i++) {
    double dpsi, dth;
    CHECK_OK(coning_sc_mode_rates(p.mu_p, p.kappa, p.sigma, h.th[i], 0, &dpsi,
                                  &dth, &err),
             &err);
    /* rates of the integrated history by central differences */
    if (i > 0 && i + 1 < h.n) {
      const double ps =
          (h.psi[i + 1] - h.psi[i - 1]) / (h.t[i + 1] - h.t[i - 1]);
      const double td = (h.th[i + 1] - h.th[i - 1]) / (h.t[i + 1] - h.t[i - 1]);
      dmax = fmax(dmax, fabs(ps / dpsi - 1));
      lmax = fmax(lmax, fabs(td / dth - 1));
    }
  }
  /* central differences over 1 s (error ~ (psidot dt)^2 theta-ripple and
   * (lambda dt)^2/6 ~ 1e-5) and O(kappa^2/(mu p)^4) dynamics: measured
   * psidot 2e-5, thetadot 3e-3 (the neglected thetadd, psidd terms at
   * 20-30 deg); bounds 1e-4 and 1e-2 */
  CHECK_ABS(dmax, 0.0, 1e-4);
  CHECK_ABS(lmax, 0.0, 1e-2);
  printf("20 deg fast mode vs nonlinear quasi-steady rates: |dpsidot| %.2g, "
         "|dthetadot| %.2g (relative); theta %.2f -> %.2f deg\n",
         dmax, lmax, h.th[0] / DEG, h.th[h.n - 1] / DEG);
}

static void test_vector_form(void)
{
  /* a non-modal start (custom rates) so every term of Eqs. (10)-(11)
   * matters; compare theta, psi at 40 s */
  MP p;
  coning_err err;
  example(&p, CONING_SC_MODE_CUSTOM, 20.0 * DEG);
  p.sigma = -3.7; /* restoring pitch moment: bounded nutation */
  p.dtheta0 = 0.21, p.dpsi0 = 2.385;
  CHECK_OK(coning_model_derive(&coning_model_coning_moments, &p, &err), &err);
  static hist h;
  CHECK_OK(run_model(&coning_model_coning_moments, &p, 40.0, 0.5, &h, &err),
           &err);
  const double th = p.theta0, ps = p.psi0, td = p.dtheta0, pd = p.dpsi0;
  double y[7] = {cos(th),
                 sin(th) * sin(ps),
                 -sin(th) * cos(ps),
                 -sin(th) * td,
                 cos(th) * sin(ps) * td + sin(th) * cos(ps) * pd,
                 -cos(th) * cos(ps) * td + sin(th) * sin(ps) * pd,
                 p.p0};
  gsl_odeiv2_system sys = {vec_rhs, NULL, 7, &p};
  gsl_odeiv2_driver *d = gsl_odeiv2_driver_alloc_y_new(
      &sys, gsl_odeiv2_step_rk8pd, 1e-3, 1e-13, 1e-12);
  double t = 0.0, maxd = 0.0, psi_prev = ps, turns = 0.0;
  for (size_t i = 1; i < h.n; i++) {
    CHECK(gsl_odeiv2_driver_apply(d, &t, h.t[i], y) == GSL_SUCCESS,
          "vector form failed at t = %g", t);
    const double n = sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2]);
    const double thv = acos(y[0] / n);
    double psv = atan2(y[1], -y[2]) + turns;
    while (psv - psi_prev > M_PI)
      psv -= 2 * M_PI, turns -= 2 * M_PI;
    while (psv - psi_prev < -M_PI)
      psv += 2 * M_PI, turns += 2 * M_PI;
    psi_prev = psv;
    maxd = fmax(maxd, fabs(thv - h.th[i]));
    maxd = fmax(maxd, fabs(psv - h.psi[i]) * sin(thv));
  }
  gsl_odeiv2_driver_free(d);
  /* two integrations at rtol ~1e-12 of the same motion; measured 1e-10 */
  CHECK_ABS(maxd, 0.0, 1e-8);
  printf("vector form vs Euler angles: max difference %.3g rad\n", maxd);
}

/* (g) the chart of the steady hook (linear_stability; the body axis's
 * inertial components, non-singular on the spin about X) against rhs() at
 * a state where the Euler angles are regular: the axis acceleration from
 * theta'', psi'' by differentiating xi = (cos th, sin th sin psi, -sin th
 * cos psi) twice. Same physics in two charts: equal to rounding (1e-12 of
 * the largest term). */
static void test_chart(void)
{
  MP p;
  coning_err err;
  example(&p, CONING_SC_MODE_CUSTOM, 20.0 * DEG);
  p.sigma = -3.7;
  CHECK_OK(coning_model_derive(&coning_model_coning_moments, &p, &err), &err);
  double yb[8], x[8], sc[8], wt[8], nul[12 * 8], cons[12 * 8];
  size_t idx[8];
  int kind[8], grp[8];
  coning_steady st;
  memset(&st, 0, sizeof st);
  st.dim = CONING_SC_NEULER, st.y = yb, st.x = x, st.idx = idx, st.scale = sc;
  st.weight = wt, st.kind = kind, st.group = grp, st.null = nul, st.cons = cons;
  memset(yb, 0, sizeof yb);
  CHECK_OK(coning_model_coning_moments.steady(&p, NULL, &st, &err), &err);
  CHECK(st.f != NULL && st.n == 5, "chart of 5 coordinates");
  const double th = 0.37, td = 0.21, ps = 1.1, pd = 2.385, pr = p.p0;
  const double y[6] = {th, td, ps, pd, 0.4, pr};
  double f[6];
  CHECK_OK(coning_model_coning_moments.rhs(0, y, f, &p, NULL), &err);
  const double tdd = f[CONING_SC_DTHETA], pdd = f[CONING_SC_DPSI];
  const double s = sin(th), c = cos(th), sp = sin(ps), cp = cos(ps);
  const double a = -s * td * td + c * tdd; /* (sin th)'' */
  const double xY = s * sp, xZ = -s * cp;
  const double dY = c * td * sp + s * pd * cp, dZ = -c * td * cp + s * pd * sp;
  const double aY =
      a * sp + 2 * c * td * pd * cp + s * (pdd * cp - pd * pd * sp);
  const double aZ =
      -(a * cp - 2 * c * td * pd * sp - s * (pdd * sp + pd * pd * cp));
  const double xc[5] = {xY, xZ, dY, dZ, pr};
  double g[5];
  CHECK_OK(st.f(0, xc, g, &p, NULL), &err);
  const double big = fmax(fabs(aY), fabs(aZ));
  CHECK(fabs(g[0] - dY) + fabs(g[1] - dZ) <= 1e-14, "chart rates");
  CHECK(fabs(g[2] - aY) <= 1e-12 * big && fabs(g[3] - aZ) <= 1e-12 * big,
        "chart acceleration (%.15g, %.15g) vs Euler (%.15g, %.15g)", g[2], g[3],
        aY, aZ);
  CHECK(g[4] == 0.0, "p' = %g", g[4]);
}

/* quaternion (scalar first) of a rotation by angle a about unit axis k */
static void qaxis(int k, double a, double q[4])
{
  q[0] = cos(a / 2), q[1] = q[2] = q[3] = 0.0;
  q[1 + k] = sin(a / 2);
}
static void qmul(const double a[4], const double b[4], double o[4])
{
  o[0] = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3];
  o[1] = a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2];
  o[2] = a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1];
  o[3] = a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0];
}
/* rotate v (body) to inertial with q */
static void qrot(const double q[4], const double v[3], double o[3])
{
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  const double R[9] = {1 - 2 * (y * y + z * z), 2 * (x * y - w * z),
                       2 * (x * z + w * y),     2 * (x * y + w * z),
                       1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
                       2 * (x * z - w * y),     2 * (y * z + w * x),
                       1 - 2 * (x * x + y * y)};
  for (int i = 0; i < 3; i++)
    o[i] = R[3 * i] * v[0] + R[3 * i + 1] * v[1] + R[3 * i + 2] * v[2];
}

typedef struct {
  size_t n;
  double t[NS], q[NS][4], w1[NS];
} ghist;

static int gkeep(double t, const double y[], size_t dim, void *vh)
{
  ghist *h = vh;
  (void)dim;
  if (h->n < NS) {
    h->t[h->n] = t;
    for (int k = 0; k < 4; k++)
      h->q[h->n][k] = y[3 + k];
    h->w1[h->n] = y[0];
    h->n++;
  }
  return 0;
}

static void test_gyrostat(void)
{
  /* torque-free (kappa = 0), a start off the torque-free cone so theta
   * nutates about X: the Euler angles of Eqs. (9)-(12) against the body
   * attitude of the gyrostat (1-2-1 sequence psi about X, theta about eta,
   * phi about xi: body = R_X(psi) R_Y(theta) R_X(phi)) */
  MP p;
  coning_err err;
  example(&p, CONING_SC_MODE_CUSTOM, 15.0 * DEG);
  p.mu = 1.37, p.p0 = 2.385, p.kappa = 0.0, p.sigma = 0.0;
  p.dtheta0 = 0.137, p.dpsi0 = 1.9;
  CHECK_OK(coning_model_derive(&coning_model_coning_moments, &p, &err), &err);
  static hist h;
  CHECK_OK(run_model(&coning_model_coning_moments, &p, 30.0, 0.25, &h, &err),
           &err);

  coning_gyro_params g;
  memset(&g, 0, sizeof g);
  const double It = 2.385;
  g.J[0] = p.mu * It, g.J[4] = It, g.J[8] = It;
  g.e[0] = 1, g.ne = 3;
  const double th = p.theta0, td = p.dtheta0, pd = p.dpsi0, ph = p.phi0;
  /* body rates: (p, thd cos phi + psid sin th sin phi,
   *             -thd sin phi + psid sin th cos phi) */
  g.w0[0] = p.p0;
  g.w0[1] = td * cos(ph) + pd * sin(th) * sin(ph);
  g.w0[2] = -td * sin(ph) + pd * sin(th) * cos(ph);
  g.nw0 = 3;
  double q1[4], q2[4], q3[4], q12[4];
  qaxis(0, p.psi0, q1), qaxis(1, th, q2), qaxis(0, ph, q3);
  qmul(q1, q2, q12), qmul(q12, q3, g.q0);
  g.nq0 = 4;
  CHECK_OK(coning_model_derive(&coning_model_gyrostat, &g, &err), &err);
  static ghist gh;
  gh.n = 0;
  coning_integ_opts o;
  coning_integ_opts_default(&o);
  o.rtol = 1e-11, o.atol = 1e-13, o.t_end = 30.0, o.dt_out = 0.25;
  double y0[16];
  CHECK_OK(coning_model_gyrostat.init(&g, y0, &err), &err);
  coning_integ *w = coning_integ_alloc(&coning_model_gyrostat, &g, &o, &err);
  coning_integ_stats st;
  CHECK(w != NULL, "gyrostat alloc: %s", err.msg);
  if (!w) return;
  CHECK_OK(coning_integ_run(w, y0, gkeep, &gh, NULL, &st, &err), &err);
  coning_integ_free(w);
  CHECK(gh.n == h.n, "sample counts %zu vs %zu", gh.n, h.n);
  double dth = 0, dpsi = 0, dphi = 0, dp = 0, thmin = 9, thmax = 0;
  for (size_t i = 0; i < h.n && i < gh.n; i++) {
    const double ex[3] = {1, 0, 0}, ey[3] = {0, 1, 0};
    double xi[3], yb[3];
    qrot(gh.q[i], ex, xi), qrot(gh.q[i], ey, yb);
    const double thg = acos(xi[0]);
    const double psg = atan2(xi[1], -xi[2]);
    /* eta = (0, cos psi, sin psi), zeta = (sin th, -cos th sin psi,
     * cos th cos psi); body y = cos phi eta + sin phi zeta */
    const double eta[3] = {0, cos(psg), sin(psg)};
    const double zet[3] = {sin(thg), -cos(thg) * sin(psg), cos(thg) * cos(psg)};
    const double phg = atan2(yb[0] * zet[0] + yb[1] * zet[1] + yb[2] * zet[2],
                             yb[0] * eta[0] + yb[1] * eta[1] + yb[2] * eta[2]);
    dth = fmax(dth, fabs(thg - h.th[i]));
    dpsi = fmax(dpsi, fabs(remainder(psg - h.psi[i], 2 * M_PI)));
    dphi = fmax(dphi, fabs(remainder(phg - h.phi[i], 2 * M_PI)));
    dp = fmax(dp, fabs(gh.w1[i] - h.p[i]));
    thmin = fmin(thmin, h.th[i]), thmax = fmax(thmax, h.th[i]);
  }
  /* the same motion from two formulations at rtol 1e-11: measured ~1e-10 */
  CHECK_ABS(dth, 0.0, 1e-8);
  CHECK_ABS(dpsi, 0.0, 1e-8);
  CHECK_ABS(dphi, 0.0, 1e-8);
  CHECK_ABS(dp, 0.0, 1e-10);
  /* and it is a real nutation, not a trivial steady cone */
  CHECK(thmax - thmin > 5.0 * DEG, "theta range %g deg", (thmax - thmin) / DEG);
  printf("gyrostat vs Euler angles: |dtheta| %.2g, |dpsi| %.2g, |dphi| %.2g "
         "rad, |dp| %.2g rad/s; theta in [%.2f, %.2f] deg\n",
         dth, dpsi, dphi, dp, thmin / DEG, thmax / DEG);

  /* torque-free steady cone: psidot = mu p/cos theta (13), phidot =
   * (1 - mu) p (14) hold exactly at the start of a torque-free mode */
  example(&p, CONING_SC_MODE_FAST, 25.0 * DEG);
  p.kappa = 0.0, p.sigma = 0.0, p.mu = 0.6, p.p0 = 2.385;
  CHECK_OK(coning_model_derive(&coning_model_coning_moments, &p, &err), &err);
  double y[6], f[6];
  CHECK_OK(coning_model_coning_moments.init(&p, y, &err), &err);
  CHECK_REL(y[CONING_SC_DPSI], 0.6 * 2.385 / cos(25 * DEG), 1e-14);
  coning_model_coning_moments.rhs(0, y, f, &p, NULL);
  CHECK_ABS(f[CONING_SC_DTHETA], 0.0, 1e-14);
  CHECK_ABS(f[CONING_SC_DPSI], 0.0, 1e-14);
  CHECK_REL(f[CONING_SC_PHI], 0.4 * 2.385, 1e-14);
}

/* ---- (e2) forced: a constant body-axis torque T = (T1, T2, T3) on the
 * gyrostat is, in the precessing frame (body y = cos phi eta + sin phi
 * zeta, z = -sin phi eta + cos phi zeta), M_xi = T1, M_eta = T2 cos phi -
 * T3 sin phi, M_zeta = T2 sin phi + T3 cos phi: Eqs. (9)-(11) with these
 * moments must give the gyrostat's motion, the roll torque included. */
typedef struct {
  double Ix, It, T[3];
} forced_ctx;

static int forced_rhs(double t, const double y[], double f[], void *vp)
{
  const forced_ctx *c = vp;
  const double ph = y[CONING_SC_PHI];
  const double M[3] = {c->T[0], c->T[1] * cos(ph) - c->T[2] * sin(ph),
                       c->T[1] * sin(ph) + c->T[2] * cos(ph)};
  (void)t;
  return coning_sc_euler_deriv(y, c->Ix, c->It, 0.0, 0.0, M, f);
}

static void test_gyrostat_forced(void)
{
  const double It = 2.385, mu = 0.63, th = 12.0 * DEG, ps = 0.3, ph = 0.1;
  const double p0 = 2.7, td = 0.05, pd = mu * p0 / cos(th) + 0.11;
  forced_ctx c = {mu * It, It, {0.0371, 0.0523, -0.0297}};
  coning_gyro_params g;
  coning_err err;
  memset(&g, 0, sizeof g);
  g.J[0] = mu * It, g.J[4] = It, g.J[8] = It;
  g.e[0] = 1, g.ne = 3;
  g.T[0] = c.T[0], g.T[1] = c.T[1], g.T[2] = c.T[2], g.nT = 3;
  g.w0[0] = p0;
  g.w0[1] = td * cos(ph) + pd * sin(th) * sin(ph);
  g.w0[2] = -td * sin(ph) + pd * sin(th) * cos(ph);
  g.nw0 = 3;
  double q1[4], q2[4], q3[4], q12[4];
  qaxis(0, ps, q1), qaxis(1, th, q2), qaxis(0, ph, q3);
  qmul(q1, q2, q12), qmul(q12, q3, g.q0);
  g.nq0 = 4;
  CHECK_OK(coning_model_derive(&coning_model_gyrostat, &g, &err), &err);
  static ghist gh;
  gh.n = 0;
  coning_integ_opts o;
  coning_integ_opts_default(&o);
  o.rtol = 1e-11, o.atol = 1e-13, o.t_end = 20.0, o.dt_out = 0.25;
  double y0[16];
  CHECK_OK(coning_model_gyrostat.init(&g, y0, &err), &err);
  coning_integ *w = coning_integ_alloc(&coning_model_gyrostat, &g, &o, &err);
  CHECK(w != NULL, "gyrostat alloc: %s", err.msg);
  if (!w) return;
  coning_integ_stats st;
  CHECK_OK(coning_integ_run(w, y0, gkeep, &gh, NULL, &st, &err), &err);
  coning_integ_free(w);

  double y[CONING_SC_NEULER] = {th, td, ps, pd, ph, p0};
  gsl_odeiv2_system sys = {forced_rhs, NULL, CONING_SC_NEULER, &c};
  gsl_odeiv2_driver *d = gsl_odeiv2_driver_alloc_y_new(
      &sys, gsl_odeiv2_step_rk8pd, 1e-3, 1e-13, 1e-12);
  double t = 0.0, dth = 0, dpsi = 0, dphi = 0, dp = 0;
  for (size_t i = 0; i < gh.n; i++) {
    if (gh.t[i] > t)
      CHECK(gsl_odeiv2_driver_apply(d, &t, gh.t[i], y) == GSL_SUCCESS,
            "Euler-angle integration failed at t = %g", t);
    const double ex[3] = {1, 0, 0}, ey[3] = {0, 1, 0};
    double xi[3], yb[3];
    qrot(gh.q[i], ex, xi), qrot(gh.q[i], ey, yb);
    const double thg = acos(xi[0]);
    const double psg = atan2(xi[1], -xi[2]);
    const double eta[3] = {0, cos(psg), sin(psg)};
    const double zet[3] = {sin(thg), -cos(thg) * sin(psg), cos(thg) * cos(psg)};
    const double phg = atan2(yb[0] * zet[0] + yb[1] * zet[1] + yb[2] * zet[2],
                             yb[0] * eta[0] + yb[1] * eta[1] + yb[2] * eta[2]);
    dth = fmax(dth, fabs(thg - y[CONING_SC_THETA]));
    dpsi = fmax(dpsi, fabs(remainder(psg - y[CONING_SC_PSI], 2 * M_PI)));
    dphi = fmax(dphi, fabs(remainder(phg - y[CONING_SC_PHI], 2 * M_PI)));
    dp = fmax(dp, fabs(gh.w1[i] - y[CONING_SC_P]));
  }
  gsl_odeiv2_driver_free(d);
  /* the roll torque T1 spins the body up by T1 t/I_x = 0.25 rad/s over the
   * run: a wrong Eq. (9) or a wrong resolution of the transverse torque
   * would show at that size; two integrations at rtol 1e-11..1e-12 of the
   * same motion agree to ~2e-12 (measured when the test was added) */
  CHECK(fabs(y[CONING_SC_P] - p0) > 0.2, "roll torque too weak: p %g",
        y[CONING_SC_P]);
  CHECK_ABS(dth, 0.0, 1e-8);
  CHECK_ABS(dpsi, 0.0, 1e-8);
  CHECK_ABS(dphi, 0.0, 1e-8);
  CHECK_ABS(dp, 0.0, 1e-9);
  printf("forced gyrostat vs Eqs. (9)-(11): |dtheta| %.2g, |dpsi| %.2g, "
         "|dphi| %.2g rad, |dp| %.2g rad/s; p %.4f -> %.4f rad/s, theta(20 s) "
         "%.3f deg\n",
         dth, dpsi, dphi, dp, p0, y[CONING_SC_P], y[CONING_SC_THETA] / DEG);
}

static void test_errors(void)
{
  MP p;
  coning_err err;
  example(&p, CONING_SC_MODE_FAST, 10 * DEG);
  p.sigma = 200.0; /* sigma kappa = 4 > (mu p)^2/4 = 2.47 */
  CHECK(coning_model_derive(&coning_model_coning_moments, &p, &err) ==
            CONING_EINPUT,
        "no modes");
  CHECK(strstr(err.msg, "no quasi-steady coning mode") != NULL, "%s", err.msg);
  p.mode = CONING_SC_MODE_CUSTOM;
  CHECK_OK(coning_model_derive(&coning_model_coning_moments, &p, &err), &err);
  example(&p, CONING_SC_MODE_FAST, M_PI / 2);
  CHECK(coning_model_derive(&coning_model_coning_moments, &p, &err) ==
            CONING_EINPUT,
        "theta = 90 deg");
  CHECK(strstr(err.msg, "initial.theta") != NULL, "%s", err.msg);
  /* the singular axis: the RHS refuses theta = 0 */
  double y[6] = {0, 0.1, 0, 1, 0, 1}, f[6];
  example(&p, CONING_SC_MODE_FAST, 10 * DEG);
  CHECK_OK(coning_model_derive(&coning_model_coning_moments, &p, &err), &err);
  CHECK(coning_model_coning_moments.rhs(0, y, f, &p, NULL) == GSL_EBADFUNC,
        "theta = 0 must be refused");
}

int main(void)
{
  coning_init();
  test_paper_numbers();
  test_nonlinear_modes();
  test_large_angle_mode();
  test_vector_form();
  test_chart();
  test_gyrostat();
  test_gyrostat_forced();
  test_errors();
  return check_report("coning_sc_moments");
}
