/* aec_theory.c: approximate theory of the AE-C interface instability, seed
 * 000 Eqs. (13)-(21), and the analysis `interface_theory`.
 *
 * Reading adopted for the damaged OCR (derivation in docs/aec-theory.md):
 *  - Eq. (13), first line: u' - j lambda u + r phi'' - j lambda phi' = 0
 *    (the OCR drops the dot on phi; Eq. 11a combined with u12 = u1 + j u2
 *    gives phi-dot, and Eq. 14 agrees only with phi-dot).
 *  - Eq. (13), second line: u' + s phi'' = c~ phi' + M~ (1 - j rho) phi
 *    (the OCR's "j c-bar" is spurious: Eq. 12 has c phi-dot, and Eq. 15's
 *    factor (c~ p - j rho M~) confirms it).
 *  - Eq. (15): Q(p) - (p - j lambda)(c~ p - j rho M~)/(r - s) = 0 ("O(p) -"
 *    is Q(p) -), with Q(p) = -p^3 - j d2 p^2 + d1 p + j d0 as printed.
 *  - Motor (Eq. 20): tau_M1 = rho M(phi) kappa / I~ enters as + j tau phi,
 *    i.e. rho M~ -> g = rho M~ - tau_M1 everywhere (Eqs. 21 and the m2
 *    criterion).
 *  - Eq. (16): M(phi) = C sigma0 m theta, m = the branch root (m1* at the
 *    threshold, as the paper says; m1(M~) along the delta curve, so that
 *    the curve passes through theta_T exactly). eq16 = lambda is offered.
 */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_poly.h>
#include <gsl/gsl_roots.h>

#include "coning/aec_theory.h"
#include "coning/analysis.h"
#include "coning/linalg.h"
#include "coning/output.h"
#include "coning/plot.h"

/* ---- setup ---------------------------------------------------------- */

int coning_aec_theory_init(coning_aec_theory *th, const coning_aec_params *p,
                           const coning_aec_ws *w, coning_err *err)
{
  memset(th, 0, sizeof *th);
  th->p = p;
  th->w = w;
  const double sgn = p->sigma0 >= 0.0 ? 1.0 : -1.0;
  /* Axisymmetric averages (000 "Approximation": I11 = I22). */
  th->lambda = fabs(0.5 * (p->lambda1 + p->lambda2));
  th->r = 0.5 * (p->r1 + p->r2);
  th->s = 0.5 * (p->s1 + p->s2);
  th->It = 0.5 * (p->It11 + p->It22);
  th->H = fabs(p->C * p->sigma0);
  th->M_scale = 1.0;
  th->eq16 = CONING_AEC_EQ16_M1;
  th->motor = 0;
  th->kappa = p->kappa;
  if (!(th->lambda > 0.0) || !isfinite(th->lambda))
    return coning_errf(err, CONING_EINPUT,
                       "interface_theory: parameters.sigma0: the theory "
                       "needs a spinning rotor (lambda = C sigma0/I-bar_t "
                       "= %g rad/s)",
                       th->lambda);
  if (!(th->It > 0.0))
    return coning_errf(err, CONING_EINPUT,
                       "interface_theory: I-tilde_t = %g kg m^2 is not "
                       "positive (check parameters.I11, I22, m, b)",
                       th->It);
  if (!(th->r > th->s && th->r < 1.0 && th->s >= 0.0))
    return coning_errf(err, CONING_EINPUT,
                       "interface_theory: the theory needs 0 <= s < r < 1 "
                       "(got r = %g, s = %g; check parameters.A, b, b_r)",
                       th->r, th->s);
  coning_aec_theory_set_cr(th, p->c, sgn * p->rho_bar);
  if (!p->damper) {
    th->delta_r = 0.0;
    th->freq_r = th->lambda;
  } else if (isfinite(p->delta_r) && p->delta_r != 0.0) {
    th->delta_r = p->delta_r;
    th->freq_r = p->lambda_rigid;
  } else {
    int rc = coning_aec_rigid_eig(p, &th->delta_r, &th->freq_r, err);
    if (rc) return rc;
  }
  return CONING_OK;
}

void coning_aec_theory_set_cr(coning_aec_theory *th, double c, double rho_bar)
{
  th->c_til = c / th->It;
  th->rho_bar = rho_bar;
}

void coning_aec_theory_search_default(coning_aec_theory_search *s)
{
  s->theta_min = 1e-4 * M_PI / 180.0;
  s->theta_max = 20.0 * M_PI / 180.0;
  s->ngrid = 240;
  s->rtol = 1e-10;
}

/* ---- Eq. (15)/(17b) ----------------------------------------------------- */

void coning_aec_theory_d(const coning_aec_theory *th, double Mt, double d[3])
{
  const double e = th->r - th->s;
  d[2] = -th->lambda * (1.0 - th->s) / e; /* 000 Eq. (15) */
  d[1] = -Mt / e;
  d[0] = th->lambda * Mt / e;
}

int coning_aec_theory_q_roots(const coning_aec_theory *th, double Mt,
                              double m[3], double *max_imag, coning_err *err)
{
  double d[3], a[4], z[6];
  coning_aec_theory_d(th, Mt, d);
  a[0] = d[0];
  a[1] = d[1];
  a[2] = d[2];
  a[3] = 1.0;
  gsl_poly_complex_workspace *w = gsl_poly_complex_workspace_alloc(4);
  if (!w) return coning_errf(err, CONING_ENOMEM, "aec_theory: poly workspace");
  int st = gsl_poly_complex_solve(a, 4, w, z);
  gsl_poly_complex_workspace_free(w);
  if (st)
    return coning_errf(err, CONING_ENUMERIC,
                       "aec_theory: gsl_poly_complex_solve on Eq. (17b) "
                       "failed at M-tilde = %g: %s",
                       Mt, gsl_strerror(st));
  double mi = 0.0;
  for (int k = 0; k < 3; k++) {
    m[k] = z[2 * k];
    if (fabs(z[2 * k + 1]) > mi) mi = fabs(z[2 * k + 1]);
  }
  for (int i = 1; i < 3; i++) /* insertion sort, ascending */
    for (int k = i; k > 0 && m[k] < m[k - 1]; k--) {
      double t = m[k];
      m[k] = m[k - 1];
      m[k - 1] = t;
    }
  if (max_imag) *max_imag = mi;
  return CONING_OK;
}

static double aec_theory_moment(const coning_aec_theory *th, double phi)
{
  return th->M_scale * coning_aec_moment(th->p, th->w, phi);
}

int coning_aec_theory_state_phi(const coning_aec_theory *th, double phi,
                                coning_aec_theory_state *st, coning_err *err)
{
  if (!(phi > 0.0) || !isfinite(phi))
    return coning_errf(err, CONING_EINPUT,
                       "aec_theory: deflection amplitude must be positive, "
                       "got %g rad",
                       phi);
  st->phi = phi;
  st->M = aec_theory_moment(th, phi);
  /* M~ = M(phi)/(I~ phi): for circular coning |phi12| is constant, so the
   * cycle average of 000 Eq. (15) is exact. */
  st->Mt = st->M / (th->It * phi);
  {
    double d[3];
    coning_aec_theory_d(th, st->Mt, d);
    st->d0 = d[0];
    st->d1 = d[1];
    st->d2 = d[2];
  }
  int n = gsl_poly_solve_cubic(st->d2, st->d1, st->d0, &st->m[0], &st->m[1],
                               &st->m[2]);
  if (n != 3 || !(st->Mt > 0.0)) {
    /* M~ <= 0 (no stiffness) or a double root: not a coning state */
    return coning_errf(err, CONING_ENUMERIC,
                       "aec_theory: Eq. (17b) has %d real roots at phi = %g "
                       "rad (M-tilde = %g 1/s^2); the interface must be "
                       "stiff (M(phi) > 0)",
                       n, phi, st->Mt);
  }
  const double *m = st->m;
  st->Qp1 = 3.0 * m[1] * m[1] + 2.0 * st->d2 * m[1] + st->d1; /* Q'(j m1) */
  st->Qp2 = 3.0 * m[0] * m[0] + 2.0 * st->d2 * m[0] + st->d1;
  /* Mode shape of p = j m (Eq. 14 with A-bar = r I-bar, H = lambda I-bar):
   * H12 = j I-bar lambda (r m - lambda)/(lambda - m) Phi, so the platform
   * axis cones about H at theta = (lambda - r m)/(lambda - m) phi and the
   * rotor axis (n3' = -j phi12 transverse) at m (1 - r)/(lambda - m) phi. */
  const double L = th->lambda, r = th->r;
  st->theta_pf = (L - r * m[1]) / (L - m[1]) * phi;
  st->theta_rt = m[1] * (1.0 - r) / (L - m[1]) * phi;
  switch (th->eq16) {
  case CONING_AEC_EQ16_LAMBDA:
    st->theta = st->M / (th->H * L);
    st->theta2 = st->theta;
    break;
  case CONING_AEC_EQ16_PLATFORM:
    st->theta = st->theta_pf;
    st->theta2 = (L - r * m[0]) / (L - m[0]) * phi;
    break;
  case CONING_AEC_EQ16_ROTOR:
    st->theta = st->theta_rt;
    st->theta2 = -m[0] * (1.0 - r) / (L - m[0]) * phi;
    break;
  default:
    st->theta = st->M / (th->H * m[1]); /* 000 Eq. (16), m1* for lambda */
    st->theta2 = st->M / (th->H * -m[0]);
  }
  return CONING_OK;
}

/* p = j m + p1 with Q(j m) = 0, to first order (000 Eq. 18 and above). */
static void branch_rate(const coning_aec_theory *th, double m, double Qp,
                        double g, double *crit, double *delta, double *freq)
{
  const double e = th->r - th->s;
  const double y = th->c_til * m - g;                      /* Eq. (17a) */
  const double X = th->c_til * (2.0 * m - th->lambda) - g; /* Im factor */
  const double B = Qp * e;
  const double Dl = B * B + X * X; /* Delta */
  *crit = y;
  *delta = (th->lambda - m) * y * B / Dl;    /* Eq. (18) */
  *freq = m + (th->lambda - m) * y * X / Dl; /* m1 + Im p1 */
}

static double aec_theory_tau_m(const coning_aec_theory *th,
                               const coning_aec_theory_state *st)
{
  /* 000 Eq. (20): perfect motor control reacts the axial Coulomb torque */
  return th->motor ? th->rho_bar * st->M * th->kappa / th->It : 0.0;
}

void coning_aec_theory_rates_at(const coning_aec_theory *th,
                                const coning_aec_theory_state *st,
                                coning_aec_theory_rates *rt)
{
  rt->tau_m = aec_theory_tau_m(th, st);
  rt->g = th->rho_bar * st->Mt - rt->tau_m;
  branch_rate(th, st->m[1], st->Qp1, rt->g, &rt->crit1, &rt->delta, &rt->freq);
  branch_rate(th, st->m[0], st->Qp2, rt->g, &rt->crit2, &rt->delta2,
              &rt->freq2);
  rt->delta_s = rt->delta + th->delta_r;
}

/* ---- 1-D roots (GSL Brent) --------------------------------------------- */

static int aec_theory_root(double (*f)(double, void *), void *ctx, double a,
                           double b, double xtol_rel, double *x,
                           coning_err *err)
{
  gsl_function F = {f, ctx};
  gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  if (!s) return coning_errf(err, CONING_ENOMEM, "aec_theory: root solver");
  int st = gsl_root_fsolver_set(s, &F, a, b);
  for (int it = 0; st == GSL_SUCCESS && it < 200; it++) {
    st = gsl_root_fsolver_iterate(s);
    if (st) break;
    double lo = gsl_root_fsolver_x_lower(s), hi = gsl_root_fsolver_x_upper(s);
    st = gsl_root_test_interval(lo, hi, 1e-300, xtol_rel);
    if (st == GSL_SUCCESS) break;
    if (st != GSL_CONTINUE) break;
    st = GSL_SUCCESS;
    if (it == 199) st = GSL_EMAXITER;
  }
  *x = gsl_root_fsolver_root(s);
  gsl_root_fsolver_free(s);
  if (st != GSL_SUCCESS || !isfinite(*x))
    return coning_errf(err, CONING_ENUMERIC,
                       "aec_theory: Brent root on [%g, %g] failed: %s", a, b,
                       gsl_strerror(st));
  return CONING_OK;
}

/* f(ln phi) with failure flagged through ctx (state errors are rare:
 * M(phi) <= 0 only for a non-stiff interface, caught before). */
typedef struct {
  const coning_aec_theory *th;
  int branch; /* 1, 2 */
  double target;
  int kind; /* 0: ln theta - ln target; 1: crit; 2: delta_s */
  int bad;
} lnphi_ctx;

static double lnphi_fn(double x, void *vp)
{
  lnphi_ctx *c = vp;
  coning_aec_theory_state st;
  coning_aec_theory_rates rt;
  if (coning_aec_theory_state_phi(c->th, exp(x), &st, NULL)) {
    c->bad = 1;
    return NAN;
  }
  switch (c->kind) {
  case 0:
    return log(c->branch == 2 ? st.theta2 : st.theta) - c->target;
  case 1:
    coning_aec_theory_rates_at(c->th, &st, &rt);
    return c->branch == 2 ? rt.crit2 : rt.crit1;
  default:
    coning_aec_theory_rates_at(c->th, &st, &rt);
    return rt.delta_s;
  }
}

int coning_aec_theory_state_theta(const coning_aec_theory *th, int branch,
                                  double theta, coning_aec_theory_state *st,
                                  coning_err *err)
{
  if (!(theta > 0.0) || !isfinite(theta))
    return coning_errf(err, CONING_EINPUT,
                       "aec_theory: cone angle must be positive, got %g rad",
                       theta);
  lnphi_ctx c = {th, branch, log(theta), 0, 0};
  /* theta(phi) is increasing (d ln theta/d ln phi = 2 for small cubic
   * deflections); bracket by decades from a rigid-precession guess. */
  double a = log(1e-7), b = log(1e-2);
  double fa = lnphi_fn(a, &c), fb = lnphi_fn(b, &c);
  for (int k = 0; k < 60 && !c.bad && fa > 0.0; k++)
    fa = lnphi_fn(a -= log(10.0), &c);
  for (int k = 0; k < 60 && !c.bad && fb < 0.0; k++)
    fb = lnphi_fn(b += log(10.0), &c);
  if (c.bad || !(fa <= 0.0 && fb >= 0.0))
    return coning_errf(err, CONING_ENUMERIC,
                       "aec_theory: no interface deflection gives cone angle "
                       "%g deg by Eq. (16) (M(phi) must grow without bound)",
                       theta * 180.0 / M_PI);
  double x;
  int rc = aec_theory_root(lnphi_fn, &c, a, b, 1e-14, &x, err);
  if (rc) return rc;
  return coning_aec_theory_state_phi(th, exp(x), st, err);
}

int coning_aec_theory_marginal(const coning_aec_theory *th, int branch,
                               double phi_lo, double phi_hi,
                               coning_aec_theory_state *st, coning_err *err)
{
  lnphi_ctx c = {th, branch, 0.0, 1, 0};
  const int n = 64;
  double a = log(phi_lo), b = log(phi_hi);
  double xa = a, fa = lnphi_fn(a, &c);
  for (int k = 1; k <= n && !c.bad; k++) {
    double xb = a + (b - a) * k / n, fb = lnphi_fn(xb, &c);
    if (isfinite(fa) && isfinite(fb) && (fa > 0.0) != (fb > 0.0)) {
      double x;
      int rc = aec_theory_root(lnphi_fn, &c, xa, xb, 1e-14, &x, err);
      if (rc) return rc;
      return coning_aec_theory_state_phi(th, exp(x), st, err);
    }
    xa = xb;
    fa = fb;
  }
  return coning_errf(err, CONING_ENUMERIC,
                     "aec_theory: no marginally stable deflection on the "
                     "m%d branch for %g < phi < %g rad (Eq. %s)",
                     branch, phi_lo, phi_hi, th->motor ? "21" : "17a");
}

/* ---- golden-section maximum of delta(ln phi) ------------------------- */

static double delta_of(const coning_aec_theory *th, double x)
{
  coning_aec_theory_state st;
  coning_aec_theory_rates rt;
  if (coning_aec_theory_state_phi(th, exp(x), &st, NULL)) return NAN;
  coning_aec_theory_rates_at(th, &st, &rt);
  return rt.delta;
}

static double aec_theory_golden_max(const coning_aec_theory *th, double a,
                                    double b, double *xmax)
{
  const double gr = 0.5 * (sqrt(5.0) - 1.0);
  double x1 = b - gr * (b - a), x2 = a + gr * (b - a);
  double f1 = delta_of(th, x1), f2 = delta_of(th, x2);
  for (int it = 0; it < 80 && (b - a) > 1e-9; it++) {
    if (f1 > f2) {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - gr * (b - a);
      f1 = delta_of(th, x1);
    } else {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + gr * (b - a);
      f2 = delta_of(th, x2);
    }
  }
  *xmax = f1 > f2 ? x1 : x2;
  return f1 > f2 ? f1 : f2;
}

static int cell_eval_full(const coning_aec_cr_ws *w, double c, double rho_bar,
                          coning_aec_cr_cell *cell,
                          coning_aec_theory_result *res, coning_err *err);

/* ---- solve ------------------------------------------------------------ */

static void result_nan(coning_aec_theory_result *r)
{
  r->theta_T = r->m1_star = r->Mt_star = r->phi_star = r->M_star = NAN;
  r->theta_1 = r->theta_E = r->delta_max = r->theta_max = NAN;
  r->tau_suppress = NAN;
  r->stable = 0;
  r->theta_T2 = r->phi_T2 = NAN;
  r->theta_T_pf = r->theta_T_rt = r->theta_E_pf = r->theta_E_rt = NAN;
}

int coning_aec_theory_solve(const coning_aec_theory *th,
                            const coning_aec_theory_search *s,
                            coning_aec_theory_result *res, coning_err *err)
{
  result_nan(res);
  coning_aec_cr_ws *w = coning_aec_cr_ws_alloc(th, s, err);
  if (!w) return err ? err->code : CONING_ENOMEM;
  coning_aec_cr_cell cell;
  int rc = cell_eval_full(w, th->c_til * th->It, th->rho_bar, &cell, res, err);
  coning_aec_cr_ws_free(w);
  return rc;
}

int coning_aec_theory_thresholds(const coning_aec_params *p,
                                 coning_aec_theory_result *res, coning_err *err)
{
  coning_aec_theory th;
  coning_aec_theory_search s;
  result_nan(res);
  void *w = NULL;
  int rc = coning_model_ws_alloc(&coning_model_aec_bearing, p, &w, err);
  if (!rc) rc = coning_aec_theory_init(&th, p, w, err);
  if (!rc) {
    coning_aec_theory_search_default(&s);
    rc = coning_aec_theory_solve(&th, &s, res, err);
  }
  coning_model_ws_free(&coning_model_aec_bearing, w);
  return rc;
}

/* ---- exact roots of the linearised Eq. (13) system ------------------- */

typedef struct {
  double re, im;
} cplx;

static cplx cmul(cplx a, cplx b)
{
  cplx r = {a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re};
  return r;
}

/* monic cubic p^3 + b2 p^2 + b1 p + b0 at z, and its derivative */
static void cubic_eval(const cplx bc[3], cplx z, cplx *f, cplx *df)
{
  cplx v = {1.0, 0.0}, dv = {0.0, 0.0};
  for (int k = 2; k >= 0; k--) {
    dv = cmul(dv, z);
    dv.re += v.re;
    dv.im += v.im;
    v = cmul(v, z);
    v.re += bc[k].re;
    v.im += bc[k].im;
  }
  *f = v;
  *df = dv;
}

int coning_aec_theory_exact(const coning_aec_theory *th, double Mt,
                            double tau_m, double re[3], double im[3],
                            coning_err *err)
{
  double d[3];
  coning_aec_theory_d(th, Mt, d);
  const double e = th->r - th->s, lam = th->lambda, ct = th->c_til;
  const double g = th->rho_bar * Mt - tau_m;
  /* -F(p) = p^3 + b2 p^2 + b1 p + b0 with F of 000 Eq. (15):
   * F = Q(p) - (c~ p^2 - j (g + lambda c~) p - lambda g)/(r - s). */
  cplx bc[3];
  bc[2].re = ct / e;
  bc[2].im = d[2];
  bc[1].re = -d[1];
  bc[1].im = -(g + lam * ct) / e;
  bc[0].re = -lam * g / e;
  bc[0].im = -d[0];
  /* real sextic P(p) = F(p) conj(F(conj p)): its roots are those of F and
   * their conjugates. */
  cplx A[4] = {bc[0], bc[1], bc[2], {1.0, 0.0}};
  double a[7], z[12];
  for (int n = 0; n <= 6; n++) {
    double sum = 0.0;
    for (int k = 0; k <= 3; k++) {
      int l = n - k;
      if (l < 0 || l > 3) continue;
      cplx cb = {A[l].re, -A[l].im};
      sum += cmul(A[k], cb).re;
    }
    a[n] = sum;
  }
  gsl_poly_complex_workspace *w = gsl_poly_complex_workspace_alloc(7);
  if (!w) return coning_errf(err, CONING_ENOMEM, "aec_theory: poly workspace");
  int st = gsl_poly_complex_solve(a, 7, w, z);
  gsl_poly_complex_workspace_free(w);
  if (st)
    return coning_errf(err, CONING_ENUMERIC,
                       "aec_theory: gsl_poly_complex_solve on the sextic "
                       "failed at M-tilde = %g: %s",
                       Mt, gsl_strerror(st));
  /* keep the three roots where |F| is smaller than |conj F(conj .)| */
  double fr[6];
  int idx[6];
  for (int k = 0; k < 6; k++) {
    cplx zz = {z[2 * k], z[2 * k + 1]}, f, df, fc, dfc;
    cplx zc = {zz.re, -zz.im};
    cubic_eval(bc, zz, &f, &df);
    cubic_eval(bc, zc, &fc, &dfc); /* conj F(conj z) = conj(F(zc)) */
    fr[k] = hypot(f.re, f.im) - hypot(fc.re, fc.im);
    idx[k] = k;
  }
  for (int i = 1; i < 6; i++)
    for (int k = i; k > 0 && fr[idx[k]] < fr[idx[k - 1]]; k--) {
      int t = idx[k];
      idx[k] = idx[k - 1];
      idx[k - 1] = t;
    }
  for (int k = 0; k < 3; k++) {
    cplx zz = {z[2 * idx[k]], z[2 * idx[k] + 1]};
    for (int it = 0; it < 8; it++) { /* Newton polish on F itself */
      cplx f, df;
      cubic_eval(bc, zz, &f, &df);
      double den = df.re * df.re + df.im * df.im;
      if (!(den > 0.0)) break;
      cplx q = {(f.re * df.re + f.im * df.im) / den,
                (f.im * df.re - f.re * df.im) / den};
      zz.re -= q.re;
      zz.im -= q.im;
    }
    re[k] = zz.re;
    im[k] = zz.im;
  }
  for (int i = 1; i < 3; i++)
    for (int k = i; k > 0 && im[k] < im[k - 1]; k--) {
      double t = im[k];
      im[k] = im[k - 1];
      im[k - 1] = t;
      t = re[k];
      re[k] = re[k - 1];
      re[k - 1] = t;
    }
  return CONING_OK;
}

/* ---- frozen-stiffness eigenvalue of the full model -------------------- */

int coning_aec_theory_frozen(const coning_aec_params *p, double c,
                             double rho_bar, double Mt, double freq_guess,
                             double *delta, double *freq, coning_err *err)
{
  enum { N = CONING_AEC_NSTATE };
  *delta = *freq = NAN;
  coning_aec_params *q = malloc(sizeof *q);
  double *a = malloc((N * N + 5 * N) * sizeof *a);
  int rc = CONING_OK;
  if (!q || !a) {
    rc = coning_errf(err, CONING_ENOMEM, "aec_theory: frozen eigenvalues");
    goto done;
  }
  *q = *p;
  q->stiffness = CONING_AEC_LINEAR; /* M(phi)/phi frozen at M~ I~_t */
  q->k1 = Mt * 0.5 * (p->It11 + p->It22);
  q->c = c;
  q->rho = 0.0;
  q->rho_bar_in = (p->sigma0 >= 0.0 ? 1.0 : -1.0) * rho_bar;
  q->rigid = 0;
  if ((rc = coning_aec_derive(q, err))) goto done;
  /* the rhs is linear in y now: central differences are exact to
   * rounding; h well inside the scale of every state. The linear form
   * needs no workspace (no table spline). */
  double *y = a + N * N, *fp = y + N, *fm = fp + N, *wr = fm + N, *wi = wr + N;
  const double h = 1e-6;
  memset(y, 0, N * sizeof *y);
  for (int j = 0; j < N; j++) {
    y[j] = h;
    int s1 = coning_model_aec_bearing.rhs(0.0, y, fp, q, NULL);
    y[j] = -h;
    int s2 = coning_model_aec_bearing.rhs(0.0, y, fm, q, NULL);
    y[j] = 0.0;
    if (s1 || s2) {
      rc = coning_errf(err, CONING_ENUMERIC,
                       "aec_theory: model rhs failed at M-tilde = %g", Mt);
      goto done;
    }
    for (int i = 0; i < N; i++)
      a[i * N + j] = (fp[i] - fm[i]) / (2.0 * h);
  }
  if ((rc = coning_eig(N, a, wr, wi, NULL, err))) goto done;
  double best = INFINITY;
  for (int k = 0; k < N; k++) {
    double d = fabs(fabs(wi[k]) - fabs(freq_guess));
    if (wi[k] > 0.0 && d < best) {
      best = d;
      *delta = wr[k];
      *freq = wi[k];
    }
  }
done:
  free(q);
  free(a);
  return rc;
}

/* ---- fit (c, rho) to theta_T and theta_E ------------------------------ */

int coning_aec_cr_theta_T_slope(const coning_aec_theory *th, double theta_T,
                                double *K, coning_err *err)
{
  coning_aec_theory_state st;
  int rc = coning_aec_theory_state_theta(th, 1, theta_T, &st, err);
  if (rc) return rc;
  /* Eq. (17a)/(21) at m1*: c~ m1* = rho (M~* - kappa M* / I~ [motor]) */
  double gper = st.Mt - (th->motor ? th->kappa * st.M / th->It : 0.0);
  *K = th->It * gper / st.m[1];
  return CONING_OK;
}

typedef struct {
  coning_aec_theory th;
  const coning_aec_theory_search *s;
  double K, target;
  int bad;
  coning_err err;
} fit_ctx;

/* ln theta_E - ln target along c = K rho (NAN when stable) */
static double fit_fn(double lrho, void *vp)
{
  fit_ctx *f = vp;
  coning_aec_theory_result res;
  double rho = exp(lrho);
  coning_aec_theory_set_cr(&f->th, f->K * rho, rho);
  if (coning_aec_theory_solve(&f->th, f->s, &res, &f->err)) {
    f->bad = 1;
    return NAN;
  }
  return isfinite(res.theta_E) ? log(res.theta_E) - f->target : NAN;
}

int coning_aec_theory_fit(const coning_aec_theory *th,
                          const coning_aec_theory_search *s, double theta_T,
                          double theta_E, double *c, double *rho_bar,
                          coning_err *err)
{
  *c = *rho_bar = NAN;
  fit_ctx f;
  f.th = *th;
  f.s = s;
  f.bad = 0;
  f.target = log(theta_E);
  int rc = coning_aec_cr_theta_T_slope(th, theta_T, &f.K, err);
  if (rc) return rc;
  if (!(f.K > 0.0))
    return coning_errf(err, CONING_ENUMERIC,
                       "interface_theory: theta_T = %g deg needs c/rho <= 0",
                       theta_T * 180.0 / M_PI);
  /* theta_E grows with rho along the line: march up by factors of 1.5
   * from a stable rho until theta_E passes the target. */
  double lo = log(1e-6), x = lo, fx = fit_fn(x, &f), xprev = x, fprev = fx;
  int found = 0;
  for (int k = 0; k < 80 && !f.bad; k++) {
    xprev = x;
    fprev = fx;
    x += log(1.5);
    fx = fit_fn(x, &f);
    if (isfinite(fx) && fx >= 0.0) {
      found = 1;
      break;
    }
  }
  if (f.bad) {
    if (err) *err = f.err;
    return f.err.code ? f.err.code : CONING_ENUMERIC;
  }
  if (!found)
    return coning_errf(err, CONING_ENUMERIC,
                       "interface_theory: no rho-bar up to %g gives theta_E "
                       "= %g deg on the theta_T = %g deg line",
                       exp(x), theta_E * 180.0 / M_PI, theta_T * 180.0 / M_PI);
  /* previous point stable (NAN): bisect until finite and below target */
  for (int k = 0; k < 100 && !isfinite(fprev); k++) {
    double xm = 0.5 * (xprev + x), fm = fit_fn(xm, &f);
    if (isfinite(fm) && fm < 0.0) {
      xprev = xm;
      fprev = fm;
    } else if (isfinite(fm)) {
      x = xm;
      fx = fm;
    } else {
      xprev = xm;
    }
    if (x - xprev < 1e-13) break;
  }
  if (!isfinite(fprev))
    return coning_errf(err, CONING_ENUMERIC,
                       "interface_theory: on the theta_T = %g deg line the "
                       "smallest equilibrium (at the stability boundary, "
                       "rho-bar = %g) already exceeds %g deg",
                       theta_T * 180.0 / M_PI, exp(x), theta_E * 180.0 / M_PI);
  double xr;
  rc = aec_theory_root(fit_fn, &f, xprev, x, 1e-12, &xr, err);
  if (rc) return rc;
  *rho_bar = exp(xr);
  *c = f.K * *rho_bar;
  return CONING_OK;
}

/* ---- damper sizing ---------------------------------------------------- */

typedef struct {
  coning_aec_params q;
  const coning_aec_params *p;
  double target; /* required delta_r (< 0) */
  int mode;      /* 0: scale beta and gamma; 1: gamma at fixed beta */
  int bad;
  coning_err err;
} damp_ctx;

static double damp_rate(damp_ctx *d, double x)
{
  d->q = *d->p;
  if (d->mode == 0) {
    d->q.beta = d->p->beta * x;
    d->q.gamma = d->p->gamma * x;
  } else {
    d->q.gamma = x;
  }
  d->q.damper = 1;
  double dr, fr;
  int rc = coning_aec_derive(&d->q, &d->err) ||
           coning_aec_rigid_eig(&d->q, &dr, &fr, &d->err);
  if (rc) {
    d->bad = 1;
    return NAN;
  }
  return dr;
}

static double damp_fn(double lx, void *vp)
{
  damp_ctx *d = vp;
  return damp_rate(d, exp(lx)) - d->target;
}

int coning_aec_theory_damper(const coning_aec_params *p, double delta_max,
                             coning_aec_damper_sizing *out, coning_err *err)
{
  out->tau_needed = delta_max > 0.0 ? 1.0 / delta_max : INFINITY;
  out->beta_scale = out->beta = out->gamma = NAN;
  out->gamma_fixed_beta = out->gamma_best = out->tau_best = NAN;
  if (!(delta_max > 0.0)) return CONING_OK; /* nothing to suppress */
  if (!(p->beta > 0.0 && p->gamma > 0.0))
    return coning_errf(err, CONING_EINPUT,
                       "damper sizing: parameters.beta and parameters.gamma "
                       "must be positive (got %g kg m^2, %g N m s/rad)",
                       p->beta, p->gamma);
  damp_ctx *d = malloc(sizeof *d); /* ~4 kB of params: not on the stack */
  if (!d) return coning_errf(err, CONING_ENOMEM, "damper sizing");
  d->p = p;
  d->target = -delta_max;
  d->bad = 0;
  d->err.code = 0;
  d->err.msg[0] = 0;
  int rc = CONING_OK;
  /* 1) scale the damper (beta, gamma together) */
  d->mode = 0;
  double a = log(1e-3), b = 0.0, fb = damp_fn(b, d);
  for (int k = 0; k < 40 && !d->bad && fb > 0.0; k++)
    fb = damp_fn(b += 0.5, d);
  double fa = damp_fn(a, d);
  if (d->bad) {
    rc = coning_errf(err, d->err.code ? d->err.code : CONING_ENUMERIC,
                     "damper sizing: %s", d->err.msg);
    goto done;
  }
  if (fa > 0.0 && fb <= 0.0) {
    double x;
    rc = aec_theory_root(damp_fn, d, a, b, 1e-12, &x, err);
    if (rc) goto done;
    out->beta_scale = exp(x);
    out->beta = p->beta * out->beta_scale;
    out->gamma = p->gamma * out->beta_scale;
  }
  /* 2) gamma at fixed beta: scan for the optimum, then the root on the
   * Table-1 side of it */
  d->mode = 1;
  {
    const int n = 120;
    double lg0 = log(p->gamma) - log(1e3), lg1 = log(p->gamma) + log(1e3);
    double best = INFINITY, lbest = lg0;
    for (int k = 0; k <= n; k++) {
      double lg = lg0 + (lg1 - lg0) * k / n, r = damp_rate(d, exp(lg));
      if (d->bad) break;
      if (r < best) {
        best = r;
        lbest = lg;
      }
    }
    if (d->bad) {
      rc = coning_errf(err, CONING_ENUMERIC, "damper sizing: %s", d->err.msg);
      goto done;
    }
    out->gamma_best = exp(lbest);
    out->tau_best = best < 0.0 ? -1.0 / best : INFINITY;
    if (best < d->target) {
      double x, l0 = log(p->gamma), f0 = damp_fn(l0, d);
      if (f0 > 0.0) {
        rc = aec_theory_root(damp_fn, d, fmin(l0, lbest), fmax(l0, lbest),
                             1e-12, &x, err);
        if (rc) goto done;
        out->gamma_fixed_beta = exp(x);
      } else {
        out->gamma_fixed_beta = p->gamma; /* Table 1 already suffices */
      }
    }
  }
done:
  free(d);
  return rc;
}

/* ---- c-rho map workspace: the c,rho-independent scan ------------------- */

struct coning_aec_cr_ws {
  coning_aec_theory th;
  coning_aec_theory_search s;
  int n;
  double phi_lo, phi_hi;
  /* per grid point k (log-spaced in phi): */
  double *lphi, *theta, *m1, *lm, *B, *w2, *Mt, *Mk;
};

void coning_aec_cr_ws_free(coning_aec_cr_ws *w)
{
  if (!w) return;
  free(w->lphi);
  free(w);
}

coning_aec_cr_ws *coning_aec_cr_ws_alloc(const coning_aec_theory *th,
                                         const coning_aec_theory_search *s,
                                         coning_err *err)
{
  if (!(s->ngrid >= 8 && s->theta_min > 0.0 && s->theta_max > s->theta_min)) {
    coning_errf(err, CONING_EINPUT,
                "aec_theory: cone-angle scan needs 0 < theta_min < theta_max "
                "and at least 8 points (got %g..%g deg, %d)",
                s->theta_min * 180.0 / M_PI, s->theta_max * 180.0 / M_PI,
                s->ngrid);
    return NULL;
  }
  if (th->motor && !(isfinite(th->kappa) && th->kappa > 0.0)) {
    coning_errf(err, CONING_EINPUT,
                "aec_theory: the motor torque of Eq. (20) needs kappa = (d_m "
                "+ D cos alpha)/(D sin alpha): set parameters.D, d_m and "
                "alpha");
    return NULL;
  }
  coning_aec_cr_ws *w = calloc(1, sizeof *w);
  if (!w) {
    coning_errf(err, CONING_ENOMEM, "aec_theory: workspace");
    return NULL;
  }
  w->th = *th;
  w->s = *s;
  w->n = s->ngrid;
  w->lphi = malloc(8 * (size_t)w->n * sizeof(double));
  if (!w->lphi) {
    coning_aec_cr_ws_free(w);
    coning_errf(err, CONING_ENOMEM, "aec_theory: workspace");
    return NULL;
  }
  w->theta = w->lphi + w->n;
  w->m1 = w->theta + w->n;
  w->lm = w->m1 + w->n;
  w->B = w->lm + w->n;
  w->w2 = w->B + w->n;
  w->Mt = w->w2 + w->n;
  w->Mk = w->Mt + w->n;
  coning_aec_theory_state a, b;
  if (coning_aec_theory_state_theta(th, 1, s->theta_min, &a, err) ||
      coning_aec_theory_state_theta(th, 1, s->theta_max, &b, err)) {
    coning_aec_cr_ws_free(w);
    return NULL;
  }
  w->phi_lo = a.phi;
  w->phi_hi = b.phi;
  const double e = th->r - th->s;
  for (int k = 0; k < w->n; k++) {
    double lp = log(a.phi) + (log(b.phi) - log(a.phi)) * k / (w->n - 1);
    coning_aec_theory_state st;
    if (coning_aec_theory_state_phi(th, exp(lp), &st, err)) {
      coning_aec_cr_ws_free(w);
      return NULL;
    }
    w->lphi[k] = lp;
    w->theta[k] = st.theta;
    w->m1[k] = st.m[1];
    w->lm[k] = th->lambda - st.m[1];
    w->B[k] = st.Qp1 * e;
    w->w2[k] = 2.0 * st.m[1] - th->lambda;
    w->Mt[k] = st.Mt;
    w->Mk[k] = th->motor ? th->kappa * st.M / th->It : 0.0;
  }
  return w;
}

/* delta of Eq. (18) at grid point k (same algebra as branch_rate) */
static double grid_delta(const coning_aec_cr_ws *w, int k, double ct,
                         double rho, double *crit)
{
  const double g = rho * (w->Mt[k] - w->Mk[k]);
  const double y = ct * w->m1[k] - g, X = ct * w->w2[k] - g, B = w->B[k];
  *crit = y;
  return w->lm[k] * y * B / (B * B + X * X);
}

static int refine_theta(const coning_aec_theory *th, int kind, double a,
                        double b, double tol, coning_aec_theory_state *st,
                        coning_err *err)
{
  lnphi_ctx c = {th, 1, 0.0, kind, 0};
  double x;
  int rc = aec_theory_root(lnphi_fn, &c, a, b, tol, &x, err);
  if (rc) return rc;
  return coning_aec_theory_state_phi(th, exp(x), st, err);
}

static int cell_eval_full(const coning_aec_cr_ws *w, double c, double rho_bar,
                          coning_aec_cr_cell *cell,
                          coning_aec_theory_result *res, coning_err *err)
{
  coning_aec_theory th = w->th;
  coning_aec_theory_set_cr(&th, c, rho_bar);
  const double ct = th.c_til, dr = th.delta_r;
  /* refinement tolerance in ln phi: map cells need plot accuracy only */
  const double tol = res ? w->s.rtol : 1e-8;
  cell->c = c;
  cell->rho_bar = rho_bar;
  cell->theta_T = cell->theta_1 = cell->theta_E = NAN;
  cell->delta_max = cell->tau_suppress = NAN;
  cell->stable = 0;
  int kT = -1, k1 = -1, kE = -1, kmax = 0;
  double dmax = -INFINITY, crit_prev = 0.0, ds_prev = 0.0;
  for (int k = 0; k < w->n; k++) {
    double crit, d = grid_delta(w, k, ct, rho_bar, &crit), ds = d + dr;
    if (k > 0) {
      if (kT < 0 && (crit > 0.0) != (crit_prev > 0.0)) kT = k;
      if (k1 < 0 && ds_prev <= 0.0 && ds > 0.0) k1 = k;
      if (ds_prev > 0.0 && ds <= 0.0) kE = k;
    }
    if (d > dmax) {
      dmax = d;
      kmax = k;
    }
    crit_prev = crit;
    ds_prev = ds;
  }
  /* peak: golden section (full) or a parabola through the grid (map) */
  {
    int k = kmax < 1 ? 1 : (kmax > w->n - 2 ? w->n - 2 : kmax);
    if (res) {
      double xm;
      dmax = aec_theory_golden_max(&th, w->lphi[k - 1], w->lphi[k + 1], &xm);
      coning_aec_theory_state st;
      int rc = coning_aec_theory_state_phi(&th, exp(xm), &st, err);
      if (rc) return rc;
      res->theta_max = st.theta;
    } else if (kmax > 0 && kmax < w->n - 1) {
      double cr, f0 = grid_delta(w, k - 1, ct, rho_bar, &cr),
                 f1 = grid_delta(w, k, ct, rho_bar, &cr),
                 f2 = grid_delta(w, k + 1, ct, rho_bar, &cr);
      double den = f0 - 2.0 * f1 + f2;
      if (den < 0.0) dmax = f1 - 0.125 * (f2 - f0) * (f2 - f0) / den;
    }
  }
  cell->delta_max = dmax;
  cell->tau_suppress = dmax > 0.0 ? 1.0 / dmax : INFINITY;
  cell->stable = dmax + dr < 0.0;
  coning_aec_theory_state st;
  if (kT > 0) {
    int rc = refine_theta(&th, 1, w->lphi[kT - 1], w->lphi[kT], tol, &st, err);
    if (rc) return rc;
    cell->theta_T = st.theta;
  } else if (res) {
    /* threshold outside the scanned cone range: search wider */
    coning_err e2;
    if (coning_aec_theory_marginal(&th, 1, w->phi_lo * 1e-6, 1.0, &st, &e2) ==
        CONING_OK)
      cell->theta_T = st.theta;
  }
  if (res && isfinite(cell->theta_T)) {
    res->theta_T = st.theta;
    res->m1_star = st.m[1];
    res->Mt_star = st.Mt;
    res->phi_star = st.phi;
    res->M_star = st.M;
    res->theta_T_pf = st.theta_pf;
    res->theta_T_rt = st.theta_rt;
  }
  if (!cell->stable && k1 > 0) {
    int rc = refine_theta(&th, 2, w->lphi[k1 - 1], w->lphi[k1], tol, &st, err);
    if (rc) return rc;
    cell->theta_1 = st.theta;
  }
  if (!cell->stable && kE > 0) {
    int rc = refine_theta(&th, 2, w->lphi[kE - 1], w->lphi[kE], tol, &st, err);
    if (rc) return rc;
    cell->theta_E = st.theta;
    if (res) {
      res->theta_E_pf = st.theta_pf;
      res->theta_E_rt = st.theta_rt;
    }
  }
  if (res) {
    res->theta_1 = cell->theta_1;
    res->theta_E = cell->theta_E;
    res->delta_max = cell->delta_max;
    res->tau_suppress = cell->tau_suppress;
    res->stable = cell->stable;
    if (th.motor) {
      coning_err e2;
      if (coning_aec_theory_marginal(&th, 2, w->phi_lo, 1.0, &st, &e2) ==
          CONING_OK) {
        res->theta_T2 = st.theta2;
        res->phi_T2 = st.phi;
      }
    }
  }
  return CONING_OK;
}

int coning_aec_cr_cell_eval(const coning_aec_cr_ws *w, double c, double rho_bar,
                            coning_aec_cr_cell *cell, coning_err *err)
{
  return cell_eval_full(w, c, rho_bar, cell, NULL, err);
}

static double axis_value(double lo, double hi, int n, int i, int logax)
{
  if (n <= 1) return lo;
  double t = (double)i / (n - 1);
  return logax ? exp(log(lo) + (log(hi) - log(lo)) * t) : lo + (hi - lo) * t;
}

int coning_aec_cr_map_grid(const coning_aec_cr_ws *w,
                           const coning_aec_cr_map_settings *ms,
                           double rho_factor, coning_aec_cr_cell *cells,
                           coning_err *err)
{
  for (int i = 0; i < ms->nc; i++) {
    double c = axis_value(ms->c_min, ms->c_max, ms->nc, i, ms->log_axes);
    for (int j = 0; j < ms->nrho; j++) {
      double rho =
          axis_value(ms->rho_min, ms->rho_max, ms->nrho, j, ms->log_axes);
      int rc = coning_aec_cr_cell_eval(w, c, rho * rho_factor,
                                       &cells[(size_t)i * ms->nrho + j], err);
      if (rc) return rc;
    }
  }
  return CONING_OK;
}

int coning_aec_cr_rho_factor(const coning_aec_params *p,
                             const coning_aec_cr_map_settings *ms,
                             double *factor, coning_err *err)
{
  if (ms->rho_axis == 0) {
    *factor = 1.0;
    return CONING_OK;
  }
  if (!(p->D > 0.0 && p->d_m > 0.0 && isfinite(p->D) && isfinite(p->d_m)))
    return coning_errk(err, CONING_EINPUT, "run.rho_axis",
                       "rho needs parameters.D and "
                       "parameters.d_m (ball and pitch diameters, m) for "
                       "rho-bar = D rho/d_m (Eq. 6)");
  *factor = p->D / p->d_m; /* rho-bar = D rho / d_m (Eq. 6) */
  return CONING_OK;
}

/* max over the scan of delta_s for (c, rho) (accurate: golden section) */
typedef struct {
  const coning_aec_cr_ws *w;
  double rho, theta_E;
  int bad;
  coning_err err;
} curve_ctx;

static double boundary_fn(double c, void *vp)
{
  curve_ctx *q = vp;
  coning_aec_theory th = q->w->th;
  coning_aec_theory_set_cr(&th, c, q->rho);
  double dmax = -INFINITY;
  int kmax = 0;
  for (int k = 0; k < q->w->n; k++) {
    double cr, d = grid_delta(q->w, k, th.c_til, q->rho, &cr);
    if (d > dmax) {
      dmax = d;
      kmax = k;
    }
  }
  int k = kmax < 1 ? 1 : (kmax > q->w->n - 2 ? q->w->n - 2 : kmax);
  double xm;
  dmax = aec_theory_golden_max(&th, q->w->lphi[k - 1], q->w->lphi[k + 1], &xm);
  return dmax + th.delta_r;
}

int coning_aec_cr_boundary_c(const coning_aec_cr_ws *w, double rho_bar,
                             double c_max, double *c, coning_err *err)
{
  curve_ctx q = {w, rho_bar, 0.0, 0, {0}};
  double f0 = boundary_fn(0.0, &q), f1 = boundary_fn(c_max, &q);
  *c = NAN;
  if (f0 < 0.0) {
    *c = 0.0; /* stable for every c >= 0 at this rho */
    return CONING_OK;
  }
  if (f1 > 0.0) return CONING_OK; /* boundary above c_max */
  return aec_theory_root(boundary_fn, &q, 0.0, c_max, 1e-10, c, err);
}

int coning_aec_cr_theta_E_c(const coning_aec_cr_ws *w, double rho_bar,
                            double theta_E, double c_max, double *c,
                            coning_err *err)
{
  *c = NAN;
  coning_aec_theory th = w->th;
  coning_aec_theory_state st;
  int rc = coning_aec_theory_state_theta(&th, 1, theta_E, &st, err);
  if (rc) return rc;
  /* delta_s(theta_E; c) = 0 is a quadratic in c~ (Eq. 18 with Delta):
   *   dr [(2m-l)^2 c^2 - 2(2m-l) g c + g^2 + B^2] + a (m c - g) = 0,
   * a = (lambda - m1) B, B = Q'(j m1)(r - s). */
  const double m = st.m[1], B = st.Qp1 * (th.r - th.s);
  const double a = (th.lambda - m) * B, dr = th.delta_r;
  const double q = 2.0 * m - th.lambda;
  const double g = rho_bar * (st.Mt - (th.motor ? th.kappa * st.M / th.It : 0));
  const double A2 = dr * q * q, A1 = -2.0 * dr * q * g + a * m,
               A0 = dr * (g * g + B * B) - a * g;
  double r0, r1;
  int n = gsl_poly_solve_quadratic(A2, A1, A0, &r0, &r1);
  double roots[2] = {r0, r1};
  for (int k = 0; k < n; k++) {
    double cc = roots[k] * th.It;
    if (!(cc >= 0.0 && cc <= c_max)) continue;
    /* keep the root where theta_E is the downward zero of delta_s */
    coning_aec_theory_set_cr(&th, cc, rho_bar);
    coning_aec_theory_state s1, s2;
    coning_aec_theory_rates r1_, r2_;
    if (coning_aec_theory_state_phi(&th, st.phi * 0.999, &s1, err) ||
        coning_aec_theory_state_phi(&th, st.phi * 1.001, &s2, err))
      return err ? err->code : CONING_ENUMERIC;
    coning_aec_theory_rates_at(&th, &s1, &r1_);
    coning_aec_theory_rates_at(&th, &s2, &r2_);
    if (r1_.delta_s > 0.0 && r2_.delta_s < 0.0) {
      *c = cc;
      return CONING_OK;
    }
  }
  return CONING_OK;
}

int coning_aec_cr_point_params(const coning_aec_params *base, double c,
                               double rho_bar, double M_scale,
                               coning_aec_params *out, coning_err *err)
{
  if (!(M_scale > 0.0))
    return coning_errf(err, CONING_EINPUT,
                       "cr_map: interface stiffness scale must be positive, "
                       "got %g",
                       M_scale);
  *out = *base;
  out->c = c;
  out->rho = 0.0; /* rho-bar is given directly */
  out->rho_bar_in = (base->sigma0 >= 0.0 ? 1.0 : -1.0) * rho_bar;
  out->k1 *= M_scale;
  out->k2 *= M_scale;
  out->k3 *= M_scale;
  out->k5 *= M_scale;
  for (size_t i = 0; i < out->ntab_M; i++)
    out->tab_M[i] *= M_scale;
  return coning_aec_derive(out, err);
}

void coning_aec_cr_map_settings_default(coning_aec_cr_map_settings *ms)
{
  memset(ms, 0, sizeof *ms);
  ms->c_min = 0.0;
  ms->c_max = 60.0;
  ms->rho_min = 0.0;
  ms->rho_max = 0.1;
  ms->nc = ms->nrho = 200;
  ms->log_axes = 0;
  ms->rho_axis = 0;
  const double deg = M_PI / 180.0;
  const double tT[] = {0.01, 0.02, 0.05, 0.1, 0.2};
  for (size_t k = 0; k < 5; k++)
    ms->theta_T[k] = tT[k] * deg;
  ms->ntheta_T = 5;
  ms->theta_E = 0.75 * deg;
  ms->M_scale[0] = 1.0;
  ms->M_scale[1] = 0.5;
  ms->M_scale[2] = 2.0;
  ms->ninterfaces = 3;
  ms->ncurve = 100;
  coning_aec_theory_search_default(&ms->search);
}
