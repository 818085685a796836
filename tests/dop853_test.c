/* tests/dop853_test.c -- the DOP853 stepper on problems with closed-form
 * solutions: order of the step (8) and of the continuous extension (7, so
 * local error h^8), adaptive accuracy at step points and at samples, the
 * evaluation count, and every error path. */
#include <float.h>
#include <math.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "check.h"
#include "coning/dop853.h"

/* ---- Kepler's problem, eccentricity ECC, mu = a = 1 (period 2 pi) ---------
 * Exact state from Kepler's equation M = E - e sin E solved by Newton to
 * round-off: the nonlinear 4-dimensional test of Hairer et al. (II.10). */
static const double ECC = 0.2;

static void kepler_exact(double t, double y[4])
{
  double E = t;
  for (int i = 0; i < 50; i++) {
    const double dE = (E - ECC * sin(E) - t) / (1 - ECC * cos(E));
    E -= dE;
    if (fabs(dE) < 1e-17 * fmax(1.0, fabs(E))) break;
  }
  const double b = sqrt(1 - ECC * ECC), r = 1 - ECC * cos(E);
  y[0] = cos(E) - ECC;
  y[1] = b * sin(E);
  y[2] = -sin(E) / r;
  y[3] = b * cos(E) / r;
}

typedef struct {
  unsigned long calls;
  unsigned long fail_at; /* return GSL_EDOM on this call (0: never) */
  double t_wall;         /* GSL_EDOM for t beyond this */
  double t_bad;          /* GSL_EBADFUNC for t beyond this */
} kctx;

static int kepler(double t, const double y[], double f[], void *vc)
{
  kctx *c = vc;
  c->calls++;
  if (c->fail_at && c->calls == c->fail_at) return GSL_EDOM;
  if (t > c->t_wall) return GSL_EDOM;
  if (t > c->t_bad) return GSL_EBADFUNC;
  const double r2 = y[0] * y[0] + y[1] * y[1], r3 = r2 * sqrt(r2);
  f[0] = y[2];
  f[1] = y[3];
  f[2] = -y[0] / r3;
  f[3] = -y[1] / r3;
  return GSL_SUCCESS;
}

static kctx plain(void)
{
  return (kctx){0, 0, INFINITY, INFINITY};
}

/* ---- y' = y cos t + sin t - ... : a non-autonomous 2-system -------------
 * u' = v cos t, v' = -u cos t: u = sin(sin t), v = cos(sin t). Exercises
 * the nodes c_i (time enters every stage). */
static int rot(double t, const double y[], double f[], void *vc)
{
  (void)vc;
  f[0] = y[1] * cos(t);
  f[1] = -y[0] * cos(t);
  return GSL_SUCCESS;
}

static double maxdiff(const double *a, const double *b, size_t n)
{
  double d = 0;
  for (size_t i = 0; i < n; i++)
    d = fmax(d, fabs(a[i] - b[i]));
  return d;
}

/* Fixed steps: a tolerance so loose that every trial is accepted and the
 * controller then always proposes hmax. */
static coning_dop853 *fixed_stepper(size_t dim, double h)
{
  coning_dop853_opts o;
  coning_dop853_opts_default(&o);
  o.rtol = 1e3, o.atol = 1e3, o.hmax = h;
  coning_err err;
  return coning_dop853_alloc(dim, &o, &err);
}

/* Global error at t_end of N fixed steps of the Kepler problem. */
static double kepler_fixed(int N, double t_end)
{
  const double h = t_end / N;
  coning_dop853 *s = fixed_stepper(4, h);
  kctx c = plain();
  double t = 0, y[4], ye[4], hh = h;
  kepler_exact(0, y);
  int steps = 0;
  while (t < t_end && steps < 10 * N) {
    if (coning_dop853_apply(s, kepler, &c, &t, t_end, &hh, y)) break;
    steps++;
  }
  CHECK(t == t_end && steps == N, "fixed steps: t %.17g after %d steps of %d",
        t, steps, N);
  coning_dop853_free(s);
  kepler_exact(t_end, ye);
  return maxdiff(y, ye, 4);
}

static void test_step_order(void)
{
  /* one orbit; N = 30..120 steps: errors 5e-9..1e-13, above the round-off
   * floor (2e-14 at N = 240, measured) and nearly asymptotic */
  const double T = 2 * M_PI;
  double e1 = kepler_fixed(30, T), e2 = kepler_fixed(60, T),
         e3 = kepler_fixed(120, T);
  double p1 = log2(e1 / e2), p2 = log2(e2 / e3);
  printf("step order (Kepler e=0.2): errors %.3g %.3g %.3g, orders %.2f "
         "%.2f\n",
         e1, e2, e3, p1, p2);
  /* order 8: measured slopes 7.6 then 7.96 as the steps shrink; a
   * coefficient off in any digit that matters breaks an order condition
   * and drops the slope to 7 or below */
  CHECK(p2 > 7.5 && p2 < 8.5, "step order %.2f, want 8", p2);
  CHECK(p1 > 7.2 && p1 < 8.8, "step order %.2f (coarse), want about 8", p1);

  /* the non-autonomous system: the nodes enter every stage */
  double err[3];
  for (int k = 0; k < 3; k++) {
    const int N = 8 << k;
    const double t_end = 4.0;
    coning_dop853 *s = fixed_stepper(2, t_end / N);
    double t = 0, y[2] = {0, 1}, hh = t_end / N;
    while (t < t_end)
      if (coning_dop853_apply(s, rot, NULL, &t, t_end, &hh, y)) break;
    const double ex[2] = {sin(sin(t_end)), cos(sin(t_end))};
    err[k] = maxdiff(y, ex, 2);
    coning_dop853_free(s);
  }
  const double q = log2(err[1] / err[2]);
  printf("step order (u' = v cos t): errors %.3g %.3g %.3g, order %.2f\n",
         err[0], err[1], err[2], q);
  CHECK(q > 7.4 && q < 8.6, "non-autonomous step order %.2f, want 8", q);
}

/* Local error of the continuous extension: one step of size h from the
 * exact state at t0, the dense value at theta against the exact solution.
 * Order 7 means a local error ~ h^8. */
static double dense_local(double h, double theta, double *end_err)
{
  coning_dop853 *s = fixed_stepper(4, h);
  kctx c = plain();
  const double t0 = 0.7; /* off the pericentre: all components non-trivial */
  double t = t0, y[4], ye[4], yd[4], hh = h;
  kepler_exact(t0, y);
  int rc = coning_dop853_apply(s, kepler, &c, &t, t0 + 10 * h, &hh, y);
  CHECK(rc == GSL_SUCCESS && fabs(t - (t0 + h)) < 1e-15, "one step: rc %d", rc);
  kepler_exact(t, ye);
  *end_err = maxdiff(y, ye, 4);
  rc = coning_dop853_dense(s, kepler, &c, t0 + theta * h, yd);
  CHECK(rc == GSL_SUCCESS, "dense rc %d", rc);
  kepler_exact(t0 + theta * h, ye);
  coning_dop853_free(s);
  return maxdiff(yd, ye, 4);
}

static void test_dense_order(void)
{
  static const double thetas[] = {0.13, 0.5, 0.81};
  for (size_t k = 0; k < 3; k++) {
    double ee[3], ed[3];
    for (int j = 0; j < 3; j++)
      ed[j] = dense_local(0.3 / (1 << j), thetas[k], &ee[j]);
    const double pd = log2(ed[1] / ed[2]), pe = log2(ee[1] / ee[2]);
    printf("theta %.2f: dense local errors %.3g %.3g %.3g (slope %.2f), step "
           "end %.3g %.3g %.3g (slope %.2f)\n",
           thetas[k], ed[0], ed[1], ed[2], pd, ee[0], ee[1], ee[2], pe);
    /* local error of an order-p formula ~ h^(p+1): 8 for the 7th-order
     * extension (measured 7.8-8.0 at h = 0.075..0.3) */
    CHECK(pd > 7.5 && pd < 8.5, "dense local slope %.2f at theta %.2f, want 8",
          pd, thetas[k]);
    (void)pe; /* the step's own 9 is swamped by round-off at h = 0.075 */
  }
}

/* ---- adaptive: accuracy at samples against the steps' own -------------
 * Every sample is checked twice: against the exact solution (no worse than
 * the step points around it), and against the value the method reaches by
 * stepping from the same step start exactly to the sample time -- the
 * interpolation error, which must stay below the local tolerance. */
/* |y - ye| in units of atol + rtol |.|, |.| the largest of ye and the two
 * ends of the step around it (the controller weighs by the step's ends) */
static double weighted(const double *y, const double *ye, const double *ya,
                       const double *yb, double rtol, double atol)
{
  double w = 0;
  for (int i = 0; i < 4; i++) {
    const double sc = fmax(fabs(ye[i]), fmax(fabs(ya[i]), fabs(yb[i])));
    w = fmax(w, fabs(y[i] - ye[i]) / (atol + rtol * sc));
  }
  return w;
}

static void test_adaptive(void)
{
  static const double rtols[] = {1e-6, 1e-9, 1e-12};
  const double t_end = 6 * M_PI, dt = t_end / 999;
  for (int r = 0; r < 3; r++) {
    const double rtol = rtols[r], atol = 1e-2 * rtol;
    coning_dop853_opts o;
    coning_dop853_opts_default(&o);
    /* as coning_integ runs it: the stepper at the tolerance / 16 */
    o.rtol = rtol / 16, o.atol = atol / 16;
    coning_err err;
    coning_dop853 *s = coning_dop853_alloc(4, &o, &err);
    coning_dop853 *q = fixed_stepper(4, 0.0);
    kctx c = plain();
    double t = 0, y[4], ys0[4], ye[4], yd[4], yq[4], h = 0;
    double worst_step = 0, worst_sample = 0, worst_local = 0;
    unsigned long k = 1, steps = 0, nsamp = 0;
    kepler_exact(0, y);
    while (t < t_end) {
      const double t_start = t;
      memcpy(ys0, y, sizeof y);
      int rc = coning_dop853_apply(s, kepler, &c, &t, t_end, &h, y);
      CHECK(rc == GSL_SUCCESS, "adaptive step rc %d", rc);
      if (rc) break;
      steps++;
      kepler_exact(t, ye);
      worst_step = fmax(worst_step, weighted(y, ye, ys0, y, rtol, atol));
      for (; k * dt <= t && k < 1000; k++, nsamp++) {
        const double ts = k * dt;
        rc = coning_dop853_dense(s, kepler, &c, ts, yd);
        CHECK(rc == GSL_SUCCESS, "dense rc %d", rc);
        kepler_exact(ts, ye);
        worst_sample = fmax(worst_sample, weighted(yd, ye, ys0, y, rtol, atol));
        /* one step of the method from the step start to ts */
        double tq = t_start, hq = ts - t_start;
        memcpy(yq, ys0, sizeof yq);
        coning_dop853_reset(q);
        if (hq > 0) coning_dop853_apply(q, kepler, &c, &tq, ts, &hq, yq);
        worst_local = fmax(worst_local, weighted(yd, yq, ys0, y, rtol, atol));
      }
    }
    unsigned long nfev;
    coning_dop853_counts(s, &nfev, NULL, NULL);
    printf("rtol %.0e: %lu steps, %lu rhs; worst global error at steps %.3g x "
           "tol, at %lu samples %.3g x tol; dense vs stepped-to-sample %.3g x "
           "tol\n",
           rtol, steps, nfev, worst_step, nsamp, worst_sample, worst_local);
    CHECK(nsamp == 999, "samples %lu", nsamp);
    /* interpolation error below the local tolerance (measured 0.48-0.56 x
     * tol with the stepper at tol / 16, as coning_integ runs it) */
    CHECK(worst_local < 1.0, "interpolation error %.3g x tol", worst_local);
    /* the global error at samples is that of the steps around them (over
     * 3 orbits it grows to 7-11 x the local tolerance, measured; samples
     * 0.99-1.0 x the steps' worst); 1.5 for samples lying where the error
     * has grown past the last step point */
    CHECK(worst_sample <= 1.5 * worst_step,
          "dense samples %.3g x tol worse than steps %.3g x tol", worst_sample,
          worst_step);
    coning_dop853_free(q);
    coning_dop853_free(s);
  }
}

/* Counting: 1 for f(t0), 1 for the starting step, 11 per rejected trial,
 * 12 per accepted step (the FSAL evaluation of its end), 3 per step whose
 * extension is used. */
static void test_counts(void)
{
  coning_dop853_opts o;
  coning_dop853_opts_default(&o);
  o.rtol = 1e-9, o.atol = 1e-11;
  coning_err err;
  coning_dop853 *s = coning_dop853_alloc(4, &o, &err);
  kctx c = plain();
  double t = 0, y[4], yd[4], h = 0;
  kepler_exact(0, y);
  unsigned long i = 0, nd = 0;
  while (t < 2 * M_PI) {
    double t0 = t;
    if (coning_dop853_apply(s, kepler, &c, &t, 2 * M_PI, &h, y)) break;
    /* two samples in every third step: the extension is paid once */
    if (i++ % 3 == 0) {
      coning_dop853_dense(s, kepler, &c, t0 + 0.3 * (t - t0), yd);
      coning_dop853_dense(s, kepler, &c, t0 + 0.6 * (t - t0), yd);
      nd++;
    }
  }
  unsigned long nfev, nacc, nrej;
  coning_dop853_counts(s, &nfev, &nacc, &nrej);
  CHECK(nfev == 2 + 12 * nacc + 11 * nrej + 3 * nd,
        "nfev %lu != 2 + 12*%lu + 11*%lu + 3*%lu", nfev, nacc, nrej, nd);
  CHECK(c.calls == nfev, "counted %lu calls, stepper says %lu", c.calls, nfev);
  coning_dop853_free(s);
}

static void test_errors(void)
{
  coning_err err;
  coning_dop853_opts o;
  coning_dop853_opts_default(&o);
  o.rtol = 0;
  CHECK(coning_dop853_alloc(4, &o, &err) == NULL && err.code == CONING_EINPUT,
        "rtol 0 accepted");
  CHECK(strstr(err.msg, "rtol > 0") != NULL, "message: %s", err.msg);
  coning_dop853_opts_default(&o);
  o.beta = 0.3;
  CHECK(coning_dop853_alloc(4, &o, &err) == NULL && err.code == CONING_EINPUT,
        "beta 0.3 accepted");
  coning_dop853_opts_default(&o);
  o.norm = 7;
  CHECK(coning_dop853_alloc(4, &o, &err) == NULL, "norm 7 accepted");
  coning_dop853_free(NULL);

  coning_dop853_opts_default(&o);
  coning_dop853 *s = coning_dop853_alloc(4, &o, &err);
  double y[4], y0[4], t, h;
  kctx c = plain();
  CHECK(coning_dop853_dense(s, kepler, &c, 0.1, y) == GSL_EINVAL,
        "dense before any step");

  /* a recoverable failure (GSL_EDOM on one call) halves the step and goes
   * on; the result is as accurate as without it */
  kepler_exact(0, y);
  t = 0, h = 0, c = plain(), c.fail_at = 40;
  int rc = GSL_SUCCESS;
  while (t < M_PI && !rc)
    rc = coning_dop853_apply(s, kepler, &c, &t, M_PI, &h, y);
  unsigned long nrej;
  coning_dop853_counts(s, NULL, NULL, &nrej);
  double ye[4];
  kepler_exact(M_PI, ye);
  CHECK(rc == GSL_SUCCESS && t == M_PI, "recoverable failure: rc %d t %g", rc,
        t);
  CHECK(nrej >= 1, "the failed evaluation was not a rejection");
  CHECK(weighted(y, ye, ye, ye, 1e-10, 1e-12) < 100,
        "after a retried step: error %.3g x tol",
        weighted(y, ye, ye, ye, 1e-10, 1e-12));

  /* GSL_EBADFUNC stops at once, leaving the last accepted step */
  coning_dop853_reset(s);
  kepler_exact(0, y);
  t = 0, h = 0, c = plain(), c.t_bad = 1.0;
  rc = GSL_SUCCESS;
  double t_prev = 0;
  while (t < M_PI && !rc) {
    t_prev = t;
    memcpy(y0, y, sizeof y);
    rc = coning_dop853_apply(s, kepler, &c, &t, M_PI, &h, y);
  }
  CHECK(rc == GSL_EBADFUNC, "EBADFUNC: rc %d", rc);
  CHECK(t == t_prev && t <= 1.0 && !memcmp(y, y0, sizeof y),
        "EBADFUNC left t %g (last accepted %g) and a changed y", t, t_prev);

  /* a wall the step can never cross: halving until underflow, GSL_FAILURE
   * with the last accepted state */
  coning_dop853_reset(s);
  kepler_exact(0, y);
  t = 0, h = 0, c = plain(), c.t_wall = 1.0;
  rc = GSL_SUCCESS;
  while (t < M_PI && !rc) {
    t_prev = t;
    memcpy(y0, y, sizeof y);
    rc = coning_dop853_apply(s, kepler, &c, &t, M_PI, &h, y);
  }
  CHECK(rc == GSL_FAILURE, "underflow: rc %d", rc);
  CHECK(t == t_prev && t <= 1.0 && t > 1.0 - 1e-12 && !memcmp(y, y0, sizeof y),
        "underflow left t %.17g (last accepted %.17g)", t, t_prev);

  /* GSL_EBADFUNC on the very first evaluation */
  coning_dop853_reset(s);
  kepler_exact(0, y);
  t = 2.0, h = 0, c = plain(), c.t_bad = 1.0;
  rc = coning_dop853_apply(s, kepler, &c, &t, M_PI, &h, y);
  CHECK(rc == GSL_EBADFUNC && t == 2.0, "first evaluation: rc %d", rc);
  coning_dop853_free(s);
}

/* hmax bounds every step; landing exactly on t1. */
static void test_hmax(void)
{
  coning_dop853_opts o;
  coning_dop853_opts_default(&o);
  o.hmax = 0.0123;
  coning_err err;
  coning_dop853 *s = coning_dop853_alloc(4, &o, &err);
  kctx c = plain();
  double t = 0, y[4], h = 0, t0, t1, worst = 0;
  kepler_exact(0, y);
  while (t < 1.0) {
    if (coning_dop853_apply(s, kepler, &c, &t, 1.0, &h, y)) break;
    coning_dop853_last_step(s, &t0, &t1);
    worst = fmax(worst, t1 - t0);
  }
  CHECK(t == 1.0, "landed at %.17g", t);
  CHECK(worst <= 0.0123 * (1 + 1e-13), "step %.17g > hmax", worst);
  /* (t1 - t0 carries the round-off of t) */
  coning_dop853_free(s);
}

int main(void)
{
  gsl_set_error_handler_off();
  test_step_order();
  test_dense_order();
  test_adaptive();
  test_counts();
  test_errors();
  test_hmax();
  return check_report("dop853");
}
