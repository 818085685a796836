/* tests/solve_test.c -- src/core/solve.c against closed forms: Brent's
 * root of cos x = x (the Dottie number), a circle meeting a line by
 * hybridsj, a box-bounded minimum by Nelder-Mead (inside and on a bound),
 * the checked central difference of exp; and the failures: no sign change
 * (input error), a root outside the bounds (no convergence, at a bound),
 * a function that fails. */
#include <math.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "check.h"
#include "coning/solve.h"

static int ncalls;

static double dottie(double x, void *ctx)
{
  (void)ctx;
  ncalls++;
  return cos(x) - x;
}

static double broken(double x, void *ctx)
{
  (void)ctx;
  return x > 0.5 ? NAN : x - 0.7;
}

static void test_root1(void)
{
  coning_err e;
  coning_err_clear(&e);
  coning_root1_opts o = {0.0, 1.0, NAN, NAN, 1e-14, 0, 0, 0};
  coning_root1_result r;
  ncalls = 0;
  CHECK_OK(coning_solve_root1(dottie, NULL, &o, &r, &e), &e);
  /* the Dottie number to the interval test 1e-14 */
  CHECK_ABS(r.root, 0.7390851332151607, 2e-14);
  CHECK(r.nevals == ncalls, "evaluations counted: %d vs %d", r.nevals, ncalls);
  /* given ends are not evaluated again */
  o.flo = cos(0.0) - 0.0, o.fhi = cos(1.0) - 1.0;
  ncalls = 0;
  CHECK_OK(coning_solve_root1(dottie, NULL, &o, &r, &e), &e);
  /* (an iterate that lands on an end reuses its value: <=) */
  CHECK(ncalls == r.nevals && ncalls <= r.iterations,
        "%d calls for %d iterations (ends given)", ncalls, r.iterations);
  /* a residual test stops early */
  coning_root1_opts of = {0.0, 1.0, NAN, NAN, 0, 0, 1e-3, 0};
  CHECK_OK(coning_solve_root1(dottie, NULL, &of, &r, &e), &e);
  CHECK(fabs(dottie(r.root, NULL)) <= 1e-3, "ftol met");
  /* no sign change: an input error that names the bracket */
  coning_root1_opts bad = {1.0, 2.0, NAN, NAN, 1e-12, 0, 0, 0};
  int rc = coning_solve_root1(dottie, NULL, &bad, &r, &e);
  CHECK(rc == CONING_EINPUT && strstr(e.msg, "no sign change"),
        "no root in [1, 2]: %d %s", rc, e.msg);
  /* iteration limit: no convergence */
  coning_root1_opts few = {0.0, 1.0, NAN, NAN, 1e-15, 0, 0, 2};
  rc = coning_solve_root1(dottie, NULL, &few, &r, &e);
  CHECK(rc == CONING_ENUMERIC && r.iterations == 2, "2 iterations: %d %s", rc,
        e.msg);
  /* a failing function */
  coning_root1_opts br = {0.0, 0.6, NAN, NAN, 1e-12, 0, 0, 0};
  rc = coning_solve_root1(broken, NULL, &br, &r, &e);
  CHECK(rc == CONING_ENUMERIC, "not finite at an end: %d %s", rc, e.msg);
}

/* x^2 + y^2 = 4, x = y: (sqrt 2, sqrt 2) from (1, 0.5). */
static int circle(void *ctx, size_t npts, const double *x, double *f,
                  coning_err *err)
{
  int *n = ctx;
  (void)err;
  for (size_t k = 0; k < npts; k++) {
    const double *p = x + 2 * k;
    f[2 * k] = p[0] * p[0] + p[1] * p[1] - 4;
    f[2 * k + 1] = p[0] - p[1];
  }
  *n += (int)npts;
  return CONING_OK;
}

static void test_roots(void)
{
  coning_err e;
  coning_err_clear(&e);
  double lo[2] = {0, 0}, hi[2] = {3, 3}, ftol[2] = {1e-12, 1e-12};
  coning_roots_opts o = {
      .n = 2, .lo = lo, .hi = hi, .ftol = ftol, .h_rel = 1e-7};
  double x[2] = {1, 0.5}, f[2];
  coning_roots_result r;
  int n = 0;
  CHECK_OK(coning_solve_roots(circle, &n, &o, x, f, &r, &e), &e);
  /* residual 1e-12 on x^2 + y^2 - 4: x to ~1e-12/(2 * 2.8) */
  CHECK_ABS(x[0], sqrt(2.0), 1e-11);
  CHECK_ABS(x[1], sqrt(2.0), 1e-11);
  CHECK(r.nevals == n, "evaluations counted: %d vs %d", r.nevals, n);
  /* the root outside the box [0, 1]^2: stalls on the bound, ENUMERIC */
  double hi1[2] = {1, 1};
  coning_roots_opts ob = {
      .n = 2, .lo = lo, .hi = hi1, .ftol = ftol, .h_rel = 1e-7, .max_iter = 30};
  double xb[2] = {0.5, 0.2};
  int rc = coning_solve_roots(circle, &n, &ob, xb, f, &r, &e);
  CHECK(rc == CONING_ENUMERIC, "root outside the bounds: %d %s", rc, e.msg);
  CHECK(xb[0] <= 1 && xb[1] <= 1, "last point within the bounds");
}

/* (x - 1)^2 + (y + 0.5)^2 + 3 */
static int bowl(void *ctx, size_t npts, const double *x, double *f,
                coning_err *err)
{
  (void)ctx;
  (void)err;
  for (size_t k = 0; k < npts; k++)
    f[k] = pow(x[2 * k] - 1, 2) + pow(x[2 * k + 1] + 0.5, 2) + 3;
  return CONING_OK;
}

static void test_min(void)
{
  coning_err e;
  coning_err_clear(&e);
  double lo[2] = {-2, -2}, hi[2] = {2, 2}, x[2] = {0, 0}, fm;
  int it;
  /* a simplex size of 1e-7 in u (x = 2 sin u near the minimum: x to
   * ~1e-7); much below sqrt(eps) the values at its vertices are equal to
   * rounding and it cannot shrink further (docs/design.md) */
  coning_min_opts o = {
      .n = 2, .lo = lo, .hi = hi, .size_tol = 1e-7, .max_iter = 2000};
  CHECK_OK(coning_solve_min(bowl, NULL, &o, x, &fm, &it, &e), &e);
  CHECK_ABS(x[0], 1.0, 1e-6);
  CHECK_ABS(x[1], -0.5, 1e-6);
  CHECK_ABS(fm, 3.0, 1e-12);
  /* the minimum on a bound: y >= 0 gives (1, 0), f = 3.25 */
  double lo2[2] = {-2, 0}, x2[2] = {0, 1};
  coning_min_opts o2 = {
      .n = 2, .lo = lo2, .hi = hi, .size_tol = 1e-7, .max_iter = 4000};
  CHECK_OK(coning_solve_min(bowl, NULL, &o2, x2, &fm, &it, &e), &e);
  CHECK_ABS(x2[0], 1.0, 1e-6);
  /* at the bound the sin map is flat (x - lo ~ (hi - lo) du^2/4): the
   * search ends there to du^2 */
  CHECK_ABS(x2[1], 0.0, 1e-9);
  CHECK_ABS(fm, 3.25, 1e-10);
}

static void test_deriv(void)
{
  const double x0 = 1.0, h = 1e-3;
  coning_deriv d;
  coning_deriv_central(h, exp(x0 + h), exp(x0 - h), exp(x0 + h / 2),
                       exp(x0 - h / 2), &d);
  /* D(h) = e (1 + h^2/6 + ...): Richardson removes h^2, leaving
   * h^4/480 e ~ 6e-15 and rounding eps e/h ~ 3e-13 */
  CHECK_REL(d.d, exp(1.0), 1e-12);
  CHECK_REL(d.d_h, exp(1.0) * (1 + h * h / 6), 1e-9);
  /* the step check sees the h^2 term: |D(h) - D(h/2)| = e h^2/8 */
  CHECK_REL(d.err_est, exp(1.0) * h * h / 8, 1e-3);
}

int main(void)
{
  gsl_set_error_handler_off();
  test_root1();
  test_roots();
  test_min();
  test_deriv();
  return check_report("solve_test");
}
