/* solve.c: GSL's root finders and minimiser behind the design problems
 * (coning/solve.h): Brent in a bracket, hybridsj with a batched
 * forward-difference Jacobian, Nelder-Mead on box-bounded variables, and
 * the checked central difference. GSL's own error handler is off (the
 * callers' main()s); every status is checked here. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_multimin.h>
#include <gsl/gsl_multiroots.h>
#include <gsl/gsl_roots.h>

#include "coning/solve.h"

/* ---- Brent ---------------------------------------------------------------
 */

typedef struct {
  double (*f)(double, void *);
  void *ctx;
  double lo, hi, flo, fhi; /* the given ends: gsl_root_fsolver_set asks
                              for them again */
  int nevals, bad;
  double last_x, last_f;
} r1_ctx;

static double r1_eval(double x, void *vctx)
{
  r1_ctx *c = vctx;
  double v;
  if (x == c->lo && isfinite(c->flo))
    v = c->flo;
  else if (x == c->hi && isfinite(c->fhi))
    v = c->fhi;
  else {
    v = c->f(x, c->ctx);
    c->nevals++;
  }
  if (!isfinite(v)) c->bad = 1;
  c->last_x = x, c->last_f = v;
  return v;
}

int coning_solve_root1(double (*f)(double x, void *ctx), void *ctx,
                       const coning_root1_opts *o, coning_root1_result *r,
                       coning_err *err)
{
  memset(r, 0, sizeof *r);
  r->root = r->f = NAN;
  r->lo = o->lo, r->hi = o->hi;
  if (!(o->lo < o->hi))
    return coning_errf(err, CONING_EINPUT,
                       "root search: expected a bracket lo < hi, got [%g, %g]",
                       o->lo, o->hi);
  r1_ctx c = {f, ctx, o->lo, o->hi, o->flo, o->fhi, 0, 0, NAN, NAN};
  c.flo = r1_eval(o->lo, &c);
  c.fhi = r1_eval(o->hi, &c);
  r->nevals = c.nevals;
  if (c.bad)
    return coning_errf(err, CONING_ENUMERIC,
                       "root search: the function is not finite at a bracket "
                       "end (f(%g) = %g, f(%g) = %g)",
                       o->lo, c.flo, o->hi, c.fhi);
  /* an end that is a root already */
  if (c.flo == 0.0 ||
      (o->ftol > 0 && fabs(c.flo) <= o->ftol && fabs(c.flo) <= fabs(c.fhi))) {
    r->root = o->lo, r->f = c.flo;
    return CONING_OK;
  }
  if (c.fhi == 0.0 || (o->ftol > 0 && fabs(c.fhi) <= o->ftol)) {
    r->root = o->hi, r->f = c.fhi;
    return CONING_OK;
  }
  if ((c.flo < 0) == (c.fhi < 0))
    return coning_errf(err, CONING_EINPUT,
                       "root search: no sign change in [%.10g, %.10g] (f = "
                       "%.6g and %.6g): the target is not reached within the "
                       "bounds",
                       o->lo, o->hi, c.flo, c.fhi);
  gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  if (!s) return coning_errf(err, CONING_ENOMEM, "root search: out of memory");
  gsl_function fn = {r1_eval, &c};
  int rc = CONING_OK;
  if (gsl_root_fsolver_set(s, &fn, o->lo, o->hi) != GSL_SUCCESS || c.bad) {
    gsl_root_fsolver_free(s);
    return coning_errf(err, CONING_EINTERNAL, "root search: bad bracket");
  }
  const int max_iter = o->max_iter > 0 ? o->max_iter : 100;
  int status = GSL_CONTINUE, it;
  for (it = 0; it < max_iter && status == GSL_CONTINUE; it++) {
    if ((status = gsl_root_fsolver_iterate(s)) != GSL_SUCCESS) break;
    if (c.bad) break;
    r->lo = gsl_root_fsolver_x_lower(s), r->hi = gsl_root_fsolver_x_upper(s);
    r->root = gsl_root_fsolver_root(s);
    r->f = c.last_x == r->root ? c.last_f : NAN;
    status = gsl_root_test_interval(r->lo, r->hi, o->epsabs, o->epsrel);
    if (status == GSL_CONTINUE && o->ftol > 0 && isfinite(r->f) &&
        fabs(r->f) <= o->ftol)
      status = GSL_SUCCESS;
  }
  r->iterations = it;
  r->nevals = c.nevals;
  if (c.bad)
    rc = coning_errf(err, CONING_ENUMERIC,
                     "root search: the function is not finite at x = %.10g "
                     "(iteration %d)",
                     c.last_x, it);
  else if (status != GSL_SUCCESS)
    rc = coning_errf(err, CONING_ENUMERIC,
                     "root search: Brent did not converge in %d iterations "
                     "(%s; last bracket [%.10g, %.10g])",
                     it, gsl_strerror(status), r->lo, r->hi);
  else
    r->root = gsl_root_fsolver_root(s);
  gsl_root_fsolver_free(s);
  return rc;
}

/* ---- hybridsj ------------------------------------------------------------
 */

typedef struct {
  coning_solve_batch_fn fn;
  void *ctx;
  const coning_roots_opts *o;
  double *pts, *vals; /* (n + 1) points and values */
  double *cx, *cf;    /* cached last point */
  int have_cache, rc, nevals, at_bound;
  coning_err *err;
} mr_ctx;

static void clamp(const mr_ctx *c, const gsl_vector *x, double *out, int *hit)
{
  for (size_t i = 0; i < c->o->n; i++) {
    double v = gsl_vector_get(x, i);
    if (v < c->o->lo[i]) v = c->o->lo[i], *hit = 1;
    if (v > c->o->hi[i]) v = c->o->hi[i], *hit = 1;
    out[i] = v;
  }
}

/* f at x (and, if J, the Jacobian) in one batch; the cache spares the
 * point at x when it was the last one evaluated */
static int mr_eval(mr_ctx *c, const gsl_vector *x, gsl_vector *f, gsl_matrix *J)
{
  const size_t n = c->o->n;
  if (c->rc) return GSL_EBADFUNC;
  int hit = 0;
  clamp(c, x, c->pts, &hit);
  int cached = c->have_cache && !memcmp(c->pts, c->cx, n * sizeof *c->cx);
  size_t np = 0;
  double *first = c->pts;
  if (cached)
    first = c->pts + n; /* only the perturbed points */
  else
    np = 1;
  const double h_rel = c->o->h_rel > 0 ? c->o->h_rel : 1e-4;
  const double xs = c->o->xscale > 0 ? c->o->xscale : 1.0;
  double hstep[64];
  if (J) {
    for (size_t j = 0; j < n; j++) {
      double *p = c->pts + (j + 1) * n;
      memcpy(p, c->pts, n * sizeof *p);
      double h =
          c->o->h_abs ? c->o->h_abs[j] : h_rel * fmax(fabs(c->pts[j]), xs);
      /* step inward at the upper bound */
      if (p[j] + h > c->o->hi[j]) h = -h;
      p[j] += h;
      hstep[j] = p[j] - c->pts[j];
    }
    np += n;
  }
  if (np) {
    int rc = c->fn(c->ctx, np, first, c->vals + (cached ? n : 0), c->err);
    c->nevals += (int)np;
    if (rc) {
      c->rc = rc;
      return GSL_EBADFUNC;
    }
  }
  if (cached)
    memcpy(c->vals, c->cf, n * sizeof *c->vals);
  else {
    memcpy(c->cx, c->pts, n * sizeof *c->cx);
    memcpy(c->cf, c->vals, n * sizeof *c->cf);
    c->have_cache = 1;
  }
  c->at_bound = hit;
  for (size_t i = 0; i < n; i++) {
    if (!isfinite(c->vals[i])) {
      c->rc = coning_errf(c->err, CONING_ENUMERIC,
                          "root search: a residual is not finite");
      return GSL_EBADFUNC;
    }
    if (f) gsl_vector_set(f, i, c->vals[i]);
  }
  if (J)
    for (size_t j = 0; j < n; j++)
      for (size_t i = 0; i < n; i++)
        gsl_matrix_set(J, i, j,
                       (c->vals[(j + 1) * n + i] - c->vals[i]) / hstep[j]);
  return GSL_SUCCESS;
}

static int mr_f(const gsl_vector *x, void *p, gsl_vector *f)
{
  return mr_eval(p, x, f, NULL);
}

static int mr_df(const gsl_vector *x, void *p, gsl_matrix *J)
{
  return mr_eval(p, x, NULL, J);
}

static int mr_fdf(const gsl_vector *x, void *p, gsl_vector *f, gsl_matrix *J)
{
  return mr_eval(p, x, f, J);
}

int coning_solve_roots(coning_solve_batch_fn fn, void *ctx,
                       const coning_roots_opts *o, double *x, double *f,
                       coning_roots_result *r, coning_err *err)
{
  memset(r, 0, sizeof *r);
  const size_t n = o->n;
  if (n == 0 || n > 64)
    return coning_errf(err, CONING_EINPUT,
                       "root search: expected 1 to 64 unknowns, got %zu", n);
  mr_ctx c;
  memset(&c, 0, sizeof c);
  c.fn = fn, c.ctx = ctx, c.o = o, c.err = err;
  c.pts = malloc((n + 1) * n * sizeof *c.pts);
  c.vals = malloc((n + 1) * n * sizeof *c.vals);
  c.cx = malloc(n * sizeof *c.cx);
  c.cf = malloc(n * sizeof *c.cf);
  gsl_vector *xv = gsl_vector_alloc(n);
  gsl_multiroot_fdfsolver *s = gsl_multiroot_fdfsolver_alloc(
      o->method == CONING_ROOTS_GNEWTON ? gsl_multiroot_fdfsolver_gnewton
                                        : gsl_multiroot_fdfsolver_hybridsj,
      n);
  int rc = CONING_OK;
  if (!c.pts || !c.vals || !c.cx || !c.cf || !xv || !s) {
    rc = coning_errf(err, CONING_ENOMEM, "root search: out of memory");
    goto out;
  }
  for (size_t i = 0; i < n; i++)
    gsl_vector_set(xv, i, fmin(fmax(x[i], o->lo[i]), o->hi[i]));
  gsl_multiroot_function_fdf F = {mr_f, mr_df, mr_fdf, n, &c};
  int status = gsl_multiroot_fdfsolver_set(s, &F, xv);
  const int max_iter = o->max_iter > 0 ? o->max_iter : 50;
  int it = 0;
  if (status == GSL_SUCCESS) {
    status = GSL_CONTINUE;
    for (;;) {
      int conv = 1, any = 0;
      for (size_t i = 0; i < n; i++) {
        if (!(o->ftol[i] > 0)) continue;
        any = 1;
        if (!(fabs(gsl_vector_get(s->f, i)) <= o->ftol[i])) conv = 0;
      }
      if (!any) conv = 0;
      if (!conv && it > 0 && o->xtol > 0 && !c.at_bound &&
          gsl_multiroot_test_delta(s->dx, s->x, 0.0, o->xtol) == GSL_SUCCESS)
        conv = 1;
      if (conv) {
        status = GSL_SUCCESS;
        break;
      }
      if (it >= max_iter) break;
      it++;
      if ((status = gsl_multiroot_fdfsolver_iterate(s)) != GSL_SUCCESS) break;
      status = GSL_CONTINUE;
    }
  }
  r->iterations = it;
  r->nevals = c.nevals;
  int hit = 0;
  clamp(&c, s->x, x, &hit);
  r->at_bound = hit;
  for (size_t i = 0; i < n; i++)
    f[i] = gsl_vector_get(s->f, i);
  if (c.rc)
    rc = c.rc;
  else if (status != GSL_SUCCESS)
    rc = coning_errf(
        err, CONING_ENUMERIC,
        "root search: no convergence after %d iterations (%s)%s", it,
        status == GSL_CONTINUE ? "iteration limit" : gsl_strerror(status),
        hit ? "; the last point is on a bound: the targets are "
              "probably not reachable within the bounds"
            : "");
out:
  gsl_multiroot_fdfsolver_free(s);
  gsl_vector_free(xv);
  free(c.pts);
  free(c.vals);
  free(c.cx);
  free(c.cf);
  return rc;
}

/* ---- Nelder-Mead in a box ------------------------------------------------
 */

typedef struct {
  coning_solve_batch_fn fn;
  void *ctx;
  const coning_min_opts *o;
  double *x;
  int rc;
  coning_err *err;
} mm_ctx;

static void to_x(const coning_min_opts *o, const gsl_vector *u, double *x)
{
  for (size_t i = 0; i < o->n; i++)
    x[i] = o->lo[i] +
           (o->hi[i] - o->lo[i]) * 0.5 * (1 + sin(gsl_vector_get(u, i)));
}

static double mm_f(const gsl_vector *u, void *p)
{
  mm_ctx *c = p;
  if (c->rc) return GSL_NAN;
  to_x(c->o, u, c->x);
  double v = NAN;
  if ((c->rc = c->fn(c->ctx, 1, c->x, &v, c->err))) return GSL_NAN;
  if (!isfinite(v)) {
    c->rc = coning_errf(c->err, CONING_ENUMERIC,
                        "minimum search: the objective is not finite");
    return GSL_NAN;
  }
  return v;
}

int coning_solve_min(coning_solve_batch_fn fn, void *ctx,
                     const coning_min_opts *o, double *x, double *fbest,
                     int *iterations, coning_err *err)
{
  const size_t n = o->n;
  *iterations = 0;
  *fbest = NAN;
  mm_ctx c = {fn, ctx, o, malloc(n * sizeof(double)), 0, err};
  gsl_vector *u = gsl_vector_alloc(n), *st = gsl_vector_alloc(n);
  gsl_multimin_fminimizer *s =
      gsl_multimin_fminimizer_alloc(gsl_multimin_fminimizer_nmsimplex2, n);
  int rc = CONING_OK;
  if (!c.x || !u || !st || !s) {
    rc = coning_errf(err, CONING_ENOMEM, "minimum search: out of memory");
    goto out;
  }
  for (size_t i = 0; i < n; i++) {
    if (!(o->hi[i] > o->lo[i])) {
      rc = coning_errf(err, CONING_EINPUT,
                       "minimum search: expected lo < hi for unknown %zu", i);
      goto out;
    }
    double t = 2 * (x[i] - o->lo[i]) / (o->hi[i] - o->lo[i]) - 1;
    gsl_vector_set(u, i, asin(fmin(fmax(t, -1.0), 1.0)));
  }
  gsl_vector_set_all(st, o->step > 0 ? o->step : 0.3);
  gsl_multimin_function F = {mm_f, n, &c};
  int status = gsl_multimin_fminimizer_set(s, &F, u, st);
  const int max_iter = o->max_iter > 0 ? o->max_iter : 500;
  const double tol = o->size_tol > 0 ? o->size_tol : 1e-6;
  int it = 0;
  if (status == GSL_SUCCESS && !c.rc) {
    status = GSL_CONTINUE;
    while (status == GSL_CONTINUE && it < max_iter) {
      it++;
      if ((status = gsl_multimin_fminimizer_iterate(s)) != GSL_SUCCESS) break;
      if (c.rc) break;
      status = gsl_multimin_test_size(gsl_multimin_fminimizer_size(s), tol);
    }
  }
  *iterations = it;
  to_x(o, gsl_multimin_fminimizer_x(s), x);
  *fbest = gsl_multimin_fminimizer_minimum(s);
  if (c.rc)
    rc = c.rc;
  else if (status != GSL_SUCCESS)
    rc = coning_errf(
        err, CONING_ENUMERIC,
        "minimum search: no convergence after %d iterations (%s)", it,
        status == GSL_CONTINUE ? "iteration limit" : gsl_strerror(status));
out:
  gsl_multimin_fminimizer_free(s);
  gsl_vector_free(u);
  gsl_vector_free(st);
  free(c.x);
  return rc;
}

/* ---- central differences -------------------------------------------------
 */

void coning_deriv_central(double h, double fph, double fmh, double fph2,
                          double fmh2, coning_deriv *d)
{
  d->d_h = (fph - fmh) / (2 * h);
  d->d_h2 = (fph2 - fmh2) / h;
  /* both are D + c h^2 + ...; the h/2 one has a quarter of the h^2 term */
  d->d = (4 * d->d_h2 - d->d_h) / 3;
  d->err_est = fabs(d->d_h2 - d->d_h);
}
