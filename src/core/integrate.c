/* src/core/integrate.c -- adaptive integration (dop853, or GSL odeiv2)
 * with samples at a fixed interval that do not constrain the step.
 *
 * dop853 (src/core/dop853.c) fills samples from its continuous extension.
 * For GSL's methods the loop drives gsl_odeiv2_evolve_apply itself (the driver
 * objects are allocated through gsl_odeiv2_driver_alloc_standard_new, which
 * also wires the multistep methods to their driver). A sample time ts inside an
 * accepted step [t0, t1] is filled by one extra explicit step of the same
 * method from (t0, y0) with h = ts - t0 -- the method's own local accuracy,
 * since h is smaller than an accepted step. Implicit and multistep methods
 * (whose steps on stiff problems are far longer than any sample interval,
 * where no cheap interpolant is accurate) step to each sample time
 * instead; cubic Hermite interpolation with f(t0), f(t1) remains as the
 * fallback for a sample inside a step. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include "coning/dop853.h"
#include "coning/integrate.h"
#include "coning/clock.h"

/* dop853's tolerances are the deck's divided by this (see _alloc) */
#define DOP853_TOL_SCALE 16.0

struct coning_integ {
  const coning_model *m;
  const void *p;
  void *ws; /* the model's workspace (NULL: none) */
  coning_integ_opts o;
  size_t dim;
  gsl_odeiv2_system sys;
  gsl_odeiv2_driver *drv;
  gsl_odeiv2_step *s_out; /* explicit methods: the sample stepper */
  coning_dop853 *dp;      /* dop853: stepper with its own dense output */
  int explicit_rk;
  unsigned long nfev, njev;
  double *y, *y0, *ys, *yerr, *f0, *f1, *fd; /* scratch, dim each */
};

typedef struct {
  const char *name;
  const gsl_odeiv2_step_type *const *type; /* NULL: dop853 (ours) */
  int stiff, explicit_rk;
} method;

/* auto first (resolved in _alloc), dop853, then GSL's: the order of
 * CONING_INTEG_CHOICES, whose index a deck's enum row stores */
#define METHOD_ROW(n, stiff, rk) {#n, &gsl_odeiv2_step_##n, stiff, rk},
static const method methods[] = {{"auto", NULL, 0, 1},
                                 {"dop853", NULL, 0, 1},
                                 CONING_INTEG_GSL_METHODS(METHOD_ROW)};
#undef METHOD_ROW
enum { NMETHODS = CONING_COUNT(methods) };

static const method *method_find(const char *name)
{
  for (size_t i = 0; i < NMETHODS; i++)
    if (!strcmp(methods[i].name, name)) return &methods[i];
  return NULL;
}

int coning_integ_method_known(const char *name)
{
  return method_find(name) != NULL;
}

int coning_integ_method_stiff(const char *name)
{
  const method *m = method_find(name);
  return m && m->stiff;
}

const char *coning_integ_methods(void)
{
  return CONING_INTEG_CHOICES;
}

const char *coning_integ_method_name(int k)
{
  return k >= 0 && k < (int)NMETHODS ? methods[k].name : NULL;
}

void coning_integ_opts_default(coning_integ_opts *o)
{
  memset(o, 0, sizeof *o);
  o->method = "auto";
  o->rtol = 1e-10;
  o->atol = 1e-12;
}

static int rhs_wrap(double t, const double y[], double f[], void *vw)
{
  coning_integ *w = vw;
  w->nfev++;
  return w->m->rhs(t, y, f, w->p, w->ws);
}

/* Forward differences for the stiff methods when the model has no jac:
 * step sqrt(eps) scaled by |y_j|, the usual choice balancing truncation
 * against round-off. */
static int jac_wrap(double t, const double y[], double *dfdy, double dfdt[],
                    void *vw)
{
  coning_integ *w = vw;
  w->njev++;
  if (w->m->jac) return w->m->jac(t, y, dfdy, dfdt, w->p, w->ws);
  const size_t n = w->dim;
  const double sq = 1.4901161193847656e-08; /* sqrt(DBL_EPSILON) */
  int st = w->m->rhs(t, y, w->f0, w->p, w->ws);
  w->nfev++;
  if (st) return st;
  memcpy(w->fd, y, n * sizeof *y);
  for (size_t j = 0; j < n; j++) {
    double hj = sq * fmax(fabs(y[j]), 1.0);
    w->fd[j] = y[j] + hj;
    st = w->m->rhs(t, w->fd, w->f1, w->p, w->ws);
    w->nfev++;
    w->fd[j] = y[j];
    if (st) return st;
    for (size_t i = 0; i < n; i++)
      dfdy[i * n + j] = (w->f1[i] - w->f0[i]) / hj;
  }
  double ht = sq * fmax(fabs(t), 1.0);
  st = w->m->rhs(t + ht, y, w->f1, w->p, w->ws);
  w->nfev++;
  if (st) return st;
  for (size_t i = 0; i < n; i++)
    dfdt[i] = (w->f1[i] - w->f0[i]) / ht;
  return GSL_SUCCESS;
}

void coning_integ_free(coning_integ *w)
{
  if (!w) return;
  coning_model_ws_free(w->m, w->ws);
  if (w->drv) gsl_odeiv2_driver_free(w->drv);
  if (w->s_out) gsl_odeiv2_step_free(w->s_out);
  coning_dop853_free(w->dp);
  free(w->y);
  free(w);
}

/* The stepper of method me for w (w->o, w->dim, w->sys set). */
static int stepper_alloc(coning_integ *w, const method *me, double h0,
                         coning_err *err)
{
  const coning_integ_opts *o = &w->o;
  if (!me->type) {
    coning_dop853_opts dopts;
    coning_dop853_opts_default(&dopts);
    /* GSL's rk8pd control holds the embedded 7th-order solution's error
     * below rtol/atol while the 8th-order one is kept, so a deck's
     * tolerance bought more accuracy than DOP853's estimate (that of the
     * 8th-order step) does. DOP853 runs at the deck's tolerances /
     * DOP853_TOL_SCALE: its final states are then at least as accurate as
     * rk8pd's at the deck's own rtol/atol on 36 of the 38 example decks
     * that use it (bench/accuracy.sh), and the continuous extension's
     * interpolation error stays below the deck's tolerance but at 12 of
     * 29 000 samples measured (bench/integ_bench --dense-check;
     * docs/integration.md). Floored at 20 epsilon: tighter is round-off. */
    dopts.rtol = fmax(o->rtol / DOP853_TOL_SCALE, 20 * DBL_EPSILON);
    dopts.atol = o->atol / DOP853_TOL_SCALE;
    dopts.hmax = o->hmax > 0 && isfinite(o->hmax) ? o->hmax : 0.0;
    return (w->dp = coning_dop853_alloc(w->dim, &dopts, err)) ? CONING_OK
                                                              : err->code;
  }
  w->drv = gsl_odeiv2_driver_alloc_standard_new(&w->sys, *me->type, h0, o->atol,
                                                o->rtol, 1.0, 0.0);
  if (w->drv && w->explicit_rk)
    w->s_out = gsl_odeiv2_step_alloc(*me->type, w->dim);
  if (!w->drv || (w->explicit_rk && !w->s_out))
    return coning_errf(err, CONING_ENOMEM, "integration: out of memory");
  return CONING_OK;
}

coning_integ *coning_integ_alloc(const coning_model *m, const void *p,
                                 const coning_integ_opts *o, coning_err *err)
{
  /* auto: the model's own choice, else dop853 (samples from its
   * continuous extension: on the example decks with their output grids
   * 3-4x fewer rhs evaluations than rk8pd's extra step per sample) */
  const char *name = o->method && strcmp(o->method, "auto") ? o->method
                     : m->integ_method                      ? m->integ_method
                                                            : "dop853";
  const method *me = method_find(name);
  if (!me) {
    coning_errf(err, CONING_EINPUT,
                "unknown integration method \"%s\" (expected %s)", name,
                coning_integ_methods());
    return NULL;
  }
  if (!(o->rtol > 0) || !(o->atol >= 0) || !(o->t_end > o->t0) ||
      !(o->dt_out >= 0) || !(o->hmax >= 0)) {
    coning_errf(err, CONING_EINPUT,
                "integration: need rtol > 0, atol >= 0, t_end > t0, dt_out >= "
                "0, h_max >= 0 (got rtol %g, atol %g, t0 %g, t_end %g, dt_out "
                "%g, h_max %g)",
                o->rtol, o->atol, o->t0, o->t_end, o->dt_out, o->hmax);
    return NULL;
  }
  /* a largest step the clock cannot resolve: t + h_max == t at t_end would
   * "advance" time by nothing at every step, and the run never ends */
  const double tmag = fmax(fabs(o->t0), fabs(o->t_end));
  if (o->hmax > 0 && (tmag + o->hmax == tmag ||
                      (o->t_end - o->t0) / o->hmax > CONING_INTEG_MAX_STEPS)) {
    coning_errf(err, CONING_EINPUT,
                "integration: h_max %g s is too small for t_end %g s (%s; "
                "at most %.0e steps)",
                o->hmax, o->t_end,
                tmag + o->hmax == tmag ? "t + h_max == t in double precision"
                                       : "too many steps",
                CONING_INTEG_MAX_STEPS);
    return NULL;
  }
  coning_integ *w = calloc(1, sizeof *w);
  if (!w) goto nomem;
  w->m = m;
  w->p = p;
  if (m->ws_alloc && !(w->ws = m->ws_alloc(p, err))) {
    coning_integ_free(w);
    return NULL;
  }
  w->o = *o;
  w->o.method = me->name;
  w->dim = coning_model_dim(m, p);
  w->explicit_rk = me->explicit_rk;
  w->sys.function = rhs_wrap;
  w->sys.jacobian = jac_wrap;
  w->sys.dimension = w->dim;
  w->sys.params = w;
  w->y = calloc(7 * (w->dim ? w->dim : 1), sizeof(double));
  if (!w->y) goto nomem;
  w->y0 = w->y + w->dim;
  w->ys = w->y0 + w->dim;
  w->yerr = w->ys + w->dim;
  w->f0 = w->yerr + w->dim;
  w->f1 = w->f0 + w->dim;
  w->fd = w->f1 + w->dim;
  double span = o->t_end - o->t0;
  double h0 = o->h0 > 0 ? o->h0 : fmin(1e-3, 1e-6 * span);
  if (o->hmax > 0 && h0 > o->hmax) h0 = o->hmax;
  if (stepper_alloc(w, me, h0, err)) {
    coning_integ_free(w);
    return NULL;
  }
  return w;
nomem:
  coning_integ_free(w);
  coning_errf(err, CONING_ENOMEM, "integration: out of memory");
  return NULL;
}

int coning_integ_set_params(coning_integ *w, const void *p, coning_err *err)
{
  if (coning_model_dim(w->m, p) != w->dim)
    return coning_errf(err, CONING_EINPUT,
                       "integration: new parameters change the state "
                       "dimension (%zu to %zu): allocate a new integrator",
                       w->dim, coning_model_dim(w->m, p));
  void *ws = NULL;
  if (w->m->ws_alloc && !(ws = w->m->ws_alloc(p, err)))
    return err && err->code ? err->code : CONING_ENOMEM;
  coning_model_ws_free(w->m, w->ws);
  w->ws = ws;
  w->p = p;
  return CONING_OK;
}

void *coning_integ_ws(const coning_integ *w)
{
  return w->ws;
}

static int all_finite(const double *y, size_t n)
{
  for (size_t i = 0; i < n; i++)
    if (!isfinite(y[i])) return 0;
  return 1;
}

static int fail(coning_integ *w, double t, double h, const double *y,
                const char *why, coning_err *err)
{
  char buf[CONING_ERR_MSG];
  int o = snprintf(buf, sizeof buf,
                   "numerical failure at t = %.9g s (step %.3g s): %s; state "
                   "reached:",
                   t, h, why);
  for (size_t i = 0; i < w->dim && o > 0 && (size_t)o < sizeof buf - 40; i++) {
    const char *nm = w->m->state_name ? w->m->state_name(w->p, i) : NULL;
    char tmp[32];
    if (!nm) {
      snprintf(tmp, sizeof tmp, "y[%zu]", i);
      nm = tmp;
    }
    o += snprintf(buf + o, sizeof buf - (size_t)o, " %s=%.6g", nm, y[i]);
  }
  if ((size_t)o >= sizeof buf - 40) snprintf(buf + sizeof buf - 8, 8, " ...");
  return coning_errf(err, CONING_ENUMERIC, "%s", buf);
}

/* State at ts in [t0, t1] of the step just taken, into w->ys. */
static int sample_inside(coning_integ *w, double t0, const double *y0,
                         double t1, const double *y1, double ts)
{
  const size_t n = w->dim;
  if (ts >= t1) {
    memcpy(w->ys, y1, n * sizeof *y1);
    return GSL_SUCCESS;
  }
  if (ts <= t0) {
    memcpy(w->ys, y0, n * sizeof *y0);
    return GSL_SUCCESS;
  }
  if (w->dp) /* the continuous extension of the step just taken */
    return coning_dop853_dense(w->dp, rhs_wrap, w, ts, w->ys);
  if (w->explicit_rk) {
    memcpy(w->ys, y0, n * sizeof *y0);
    gsl_odeiv2_step_reset(w->s_out);
    return gsl_odeiv2_step_apply(w->s_out, t0, ts - t0, w->ys, w->yerr, NULL,
                                 NULL, &w->sys);
  }
  int st = rhs_wrap(t0, y0, w->f0, w);
  if (!st) st = rhs_wrap(t1, y1, w->f1, w);
  if (st) return st;
  const double h = t1 - t0, s = (ts - t0) / h, s2 = s * s, s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s,
               h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
  for (size_t i = 0; i < n; i++)
    w->ys[i] =
        h00 * y0[i] + h10 * h * w->f0[i] + h01 * y1[i] + h11 * h * w->f1[i];
  return GSL_SUCCESS;
}

/* Forget the stepper's history (a new run, or y changed by an event). */
static void stepper_reset(coning_integ *w)
{
  if (w->dp)
    coning_dop853_reset(w->dp);
  else
    gsl_odeiv2_driver_reset(w->drv);
}

/* One accepted step from (*t, y) towards target; *rejected counts the
 * trial steps thrown away. On failure t and y are the last good step's. */
static int step_once(coning_integ *w, double *t, double target, double *h,
                     double *y, unsigned long *rejected)
{
  if (w->dp) {
    unsigned long r0, r1;
    coning_dop853_counts(w->dp, NULL, NULL, &r0);
    int s = coning_dop853_apply(w->dp, rhs_wrap, w, t, target, h, y);
    coning_dop853_counts(w->dp, NULL, NULL, &r1);
    *rejected += r1 - r0;
    return s;
  }
  gsl_odeiv2_driver *d = w->drv;
  unsigned long fails0 = d->e->failed_steps;
  int s = gsl_odeiv2_evolve_apply(d->e, d->c, d->s, &w->sys, t, target, h, y);
  *rejected += d->e->failed_steps - fails0;
  return s;
}

int coning_integ_run(coning_integ *w, const double y0[], coning_sample_fn cb,
                     void *ctx, double y_end[], coning_integ_stats *st,
                     coning_err *err)
{
  coning_integ_stats local;
  if (!st) st = &local;
  memset(st, 0, sizeof *st);
  const double wall0 = coning_clock();
  const coning_integ_opts *o = &w->o;
  const size_t n = w->dim;
  double *y = w->y;
  memcpy(y, y0, n * sizeof *y);
  w->nfev = w->njev = 0;
  stepper_reset(w);
  /* the run-time state of the model (held controller outputs, filters)
   * starts afresh at t0 of every run */
  coning_model_ws_reset(w->m, w->p, w->ws, o->t0);
  /* dop853 picks its own first step (Hairer's algorithm) when h0 is 0 */
  double t = o->t0, h = o->h0 > 0 ? o->h0
                        : w->dp   ? 0.0
                                  : fmin(1e-3, 1e-6 * (o->t_end - o->t0));
  if (o->hmax > 0 && h > o->hmax) h = o->hmax;
  const double hmin = o->hmin > 0 ? o->hmin : 0.0;
  int rc = CONING_OK;

  if (!all_finite(y, n)) {
    rc = fail(w, t, h, y, "non-finite initial state", err);
    goto done;
  }
  if (cb) {
    int s = cb(t, y, n, ctx);
    st->nsamples++;
    if (s) goto done;
  }
  unsigned long k = 1;
  double next_s = o->dt_out > 0 ? o->t0 + o->dt_out : INFINITY;
  double next_ev =
      w->m->next_event ? w->m->next_event(w->p, w->ws, t) : INFINITY;
  /* Two sample times closer than this are the same (round-off of k*dt). */
  const double tie = 1e-12 * fmax(fabs(o->t_end), 1.0);

  while (t < o->t_end) {
    /* implicit and multistep methods take steps far longer than the sample
     * interval, where no cheap interpolant is accurate: for them samples
     * are stepped to exactly (the one case where samples bound the step) */
    double target = fmin(o->t_end, next_ev);
    if (!w->explicit_rk && cb && o->dt_out > 0) target = fmin(target, next_s);
    const double t_prev = t;
    memcpy(w->y0, y, n * sizeof *y);
    if (o->hmax > 0 && h > o->hmax) h = o->hmax;
    int s = step_once(w, &t, target, &h, y, &st->rejected);
    if (s != GSL_SUCCESS) {
      /* the evolve object restores y and t on failure */
      const char *why = s == GSL_EBADFUNC  ? "the right-hand side is not finite"
                        : s == GSL_FAILURE ? "step size underflow"
                                           : gsl_strerror(s);
      rc = fail(w, t, h, y, why, err);
      goto done;
    }
    st->steps++;
    if (!(t > t_prev)) { /* an accepted step that did not move the clock */
      rc = fail(w, t, h, y, "step size underflow (t + h == t)", err);
      goto done;
    }
    if (!all_finite(y, n)) {
      rc = fail(w, t, h, y, "non-finite state", err);
      goto done;
    }
    if (hmin > 0 && t < o->t_end && t - t_prev < hmin && t < target) {
      rc = fail(w, t, t - t_prev, y, "step smaller than h_min", err);
      goto done;
    }
    if (o->max_steps && st->steps >= o->max_steps && t < o->t_end) {
      rc = fail(w, t, h, y, "maximum number of steps reached", err);
      goto done;
    }
    if (cb && o->dt_out == 0) {
      int cs = cb(t, y, n, ctx);
      st->nsamples++;
      if (cs) goto done;
    }
    while (cb && next_s <= t + tie && next_s <= o->t_end + tie) {
      s = sample_inside(w, t_prev, w->y0, t, y, next_s);
      if (s != GSL_SUCCESS) {
        rc = fail(w, next_s, h, w->y0, "sample step failed", err);
        goto done;
      }
      int cs = cb(next_s, w->ys, n, ctx);
      st->nsamples++;
      if (cs) goto done;
      next_s = o->t0 + (double)(++k) * o->dt_out;
    }
    if (t >= next_ev) {
      if (w->m->apply_event && (rc = w->m->apply_event(w->p, w->ws, t, y, err)))
        goto done;
      st->nevents++;
      stepper_reset(w);
      next_ev = w->m->next_event(w->p, w->ws, t);
    }
  }
  /* t_end itself, if the grid did not land there */
  if (cb && o->dt_out > 0 &&
      o->t0 + (double)(k - 1) * o->dt_out < o->t_end - tie) {
    cb(o->t_end, y, n, ctx);
    st->nsamples++;
  }
done:
  st->t = t;
  st->h = h;
  st->nfev = w->nfev;
  st->njev = w->njev;
  st->wall_s = coning_clock() - wall0;
  st->method = o->method;
  if (y_end) memcpy(y_end, y, n * sizeof *y);
  return rc;
}
