/* aec_sim.c: the AE-C coning rate versus cone angle by simulation, seed 000
 * Fig. 7 (coning/aec_sim.h): one local rate (integrate aec_bearing from an
 * initial cone angle, discard `settle` whole nutation cycles, fit
 * ln(cycle-mean cone) over `fit` cycles, coning/rate.h), curves of them in
 * parallel (coning/sweep_map.h), the sign changes theta_T and theta_E
 * (Illinois regula falsi in ln theta) and the Newton search for the
 * interface dissipation (c, rho-bar) that puts them at given angles (on
 * coning_solve_roots, coning/solve.h). The
 * analyses cone_sweep and cr_map use it. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "coning/aec_sim.h"
#include "coning/rate.h"
#include "coning/solve.h"
#include "coning/sweep_map.h"

#define PI  3.14159265358979323846
#define DEG (PI / 180.0)

/* ---- one local rate ---------------------------------------------------- */

void coning_aec_sim_opts_default(coning_aec_sim_opts *o)
{
  memset(o, 0, sizeof *o);
  o->settle_cycles = 3;
  o->fit_cycles = 6;
  coning_integ_opts_default(&o->integ);
  o->integ.dt_out = 0.1;
  o->rtol_theta = 1e-4;
}

static void point_nan(coning_aec_sim_point *pt)
{
  pt->rate = pt->cone_mid = pt->cone_mid_rotor = pt->period = NAN;
}

typedef struct {
  const coning_model *m;
  const coning_aec_params *p;
  void *ws;            /* the integrator's model workspace */
  coning_rate *r, *rr; /* platform cone, rotor cone (same phase signal) */
  size_t need;
  int rotor_out, bad;
  double out[32];
} rate_ctx;

static int on_sample(double t, const double y[], size_t dim, void *vctx)
{
  rate_ctx *x = vctx;
  (void)dim;
  x->m->output(t, y, x->p, x->ws, x->out);
  const double ph = x->out[x->m->phase_output];
  if (coning_rate_add(x->r, t, x->out[x->m->cone_output], ph) != CONING_OK ||
      coning_rate_add(x->rr, t, x->out[x->rotor_out], ph) != CONING_OK) {
    x->bad = 1;
    return CONING_STOP;
  }
  return coning_rate_ncycles(x->r) >= x->need ? CONING_STOP : 0;
}

static int output_index(const coning_model *m, const char *name)
{
  for (size_t i = 0; i < m->noutputs; i++)
    if (strcmp(m->outputs[i].name, name) == 0) return (int)i;
  return -1;
}

int coning_aec_sim_rate(const coning_aec_params *p, double theta0,
                        const coning_aec_sim_opts *o, coning_aec_sim_point *pt,
                        coning_err *err)
{
  point_nan(pt);
  const coning_model *m = &coning_model_aec_bearing;
  if (!(theta0 > 0 && theta0 < 1.0))
    return coning_errf(err, CONING_EINPUT,
                       "cone_sweep: initial cone angle %g deg out of (0, 57) "
                       "deg",
                       theta0 / DEG);
  const int ro = output_index(m, "cone_rotor");
  if (m->noutputs > 32 || m->cone_output < 0 || m->phase_output < 0 || ro < 0)
    return coning_errf(err, CONING_EINTERNAL, "cone_sweep: model outputs");
  if (o->settle_cycles < 0 || o->fit_cycles < 2)
    return coning_errf(err, CONING_EINPUT,
                       "cone_sweep: need settle_cycles >= 0, fit_cycles >= 2");
  /* a private copy carries theta0; derived values do not depend on it */
  coning_aec_params q = *p;
  q.cone0 = theta0;
  const double T = 2.0 * PI / fabs(p->lambda_rigid);
  rate_ctx x = {m,  &q, NULL, coning_rate_alloc(), coning_rate_alloc(), 0,
                ro, 0,  {0}};
  x.need = (size_t)(o->settle_cycles + o->fit_cycles);
  coning_integ_opts io = o->integ;
  io.t0 = 0.0;
  /* at small cone angles the soft interface slows the coning mode well
   * below the rigid frequency (the flexible precession frequency m1 of
   * Eq. 17b: period 8 s at 0.03 deg against 5.5 s rigid); the sample
   * callback stops the run once the cycles are in */
  io.t_end = 12.0 * (double)(x.need + 2) * T;
  if (io.dt_out <= 0 || io.dt_out > T / 16) io.dt_out = T / 64;
  double y0[CONING_AEC_NSTATE];
  int rc = CONING_OK;
  coning_integ *w = NULL;
  if (!x.r || !x.rr) {
    rc = coning_errf(err, CONING_ENOMEM, "cone_sweep: out of memory");
    goto done;
  }
  if ((rc = m->init(&q, y0, err))) goto done;
  if (!(w = coning_integ_alloc(m, &q, &io, err))) {
    rc = err && err->code ? err->code : CONING_ENOMEM;
    goto done;
  }
  x.ws = coning_integ_ws(w);
  coning_integ_stats st;
  rc = coning_integ_run(w, y0, on_sample, &x, NULL, &st, err);
  if (rc == CONING_STOP) rc = CONING_OK;
  if (rc) {
    coning_err_prefix(err, "cone_sweep at %.6g deg: ", theta0 / DEG);
    goto done;
  }
  if (x.bad) {
    rc = coning_errf(err, CONING_ENOMEM, "cone_sweep: out of memory");
    goto done;
  }
  if (coning_rate_ncycles(x.r) < x.need) {
    pt->period = INFINITY; /* marks "no coning oscillation" for scans */
    rc = coning_errf(err, CONING_ENUMERIC,
                     "cone_sweep at %.6g deg: only %zu whole nutation cycles "
                     "in %g s (need %zu): no coning oscillation?",
                     theta0 / DEG, coning_rate_ncycles(x.r), io.t_end, x.need);
    goto done;
  }
  double rr, cm, cmr;
  const size_t k0 = (size_t)o->settle_cycles;
  if (coning_rate_fit(x.r, k0, x.need, &rr, &cm) ||
      coning_rate_fit(x.rr, k0,
                      coning_rate_ncycles(x.rr) < x.need
                          ? coning_rate_ncycles(x.rr)
                          : x.need,
                      NULL, &cmr)) {
    rc = coning_errf(err, CONING_ENUMERIC, "cone_sweep: rate fit failed");
    goto done;
  }
  pt->rate = rr;
  pt->cone_mid = cm;
  pt->cone_mid_rotor = cmr;
  pt->period = coning_rate_period(x.r);
done:
  coning_integ_free(w);
  coning_rate_free(x.r);
  coning_rate_free(x.rr);
  return rc;
}

/* ---- curves, in parallel ----------------------------------------------- */

typedef struct {
  const coning_aec_params *p;
  const double *theta0;
  const coning_aec_sim_opts *o;
  coning_aec_sim_point *pt;
} curve_ctx;

static int curve_case(void *vctx, size_t k, coning_err *err)
{
  curve_ctx *x = vctx;
  return coning_aec_sim_rate(x->p, x->theta0[k], x->o, &x->pt[k], err);
}

int coning_aec_sim_curve(const coning_aec_params *p, const double *theta0,
                         size_t n, const coning_aec_sim_opts *o, int nthreads,
                         coning_aec_sim_point *pt, int *status, coning_err *err)
{
  curve_ctx x = {p, theta0, o, pt};
  coning_sweep_opts so;
  memset(&so, 0, sizeof so);
  so.nthreads = nthreads;
  return coning_sweep_map(n, curve_case, &x, &so, status, err);
}

/* ---- roots --------------------------------------------------------------- */

/* Illinois regula falsi on f(ln theta0) = rate inside a bracket; the
 * measurement at the last point tried is left in *at. */
static int refine(const coning_aec_params *p, const coning_aec_sim_opts *o,
                  double xa, double fa, double xb, double fb, double *theta0,
                  coning_aec_sim_point *at, unsigned long *nsim,
                  coning_err *err)
{
  int side = 0;
  coning_aec_sim_point pm;
  point_nan(&pm);
  double xm = 0.5 * (xa + xb);
  for (int it = 0; it < 60; it++) {
    xm = (xa * fb - xb * fa) / (fb - fa);
    if (!isfinite(xm) || xm <= fmin(xa, xb) || xm >= fmax(xa, xb))
      xm = 0.5 * (xa + xb);
    int rc = coning_aec_sim_rate(p, exp(xm), o, &pm, err);
    if (nsim) (*nsim)++;
    if (rc) return rc;
    const double fm = pm.rate;
    if (fm == 0.0) break;
    if ((fm > 0) == (fb > 0)) {
      xb = xm, fb = fm;
      if (side == -1) fa /= 2; /* Illinois: halve the stale end's value */
      side = -1;
    } else {
      xa = xm, fa = fm;
      if (side == 1) fb /= 2;
      side = 1;
    }
    if (fabs(xb - xa) < o->rtol_theta) break;
  }
  /* the last evaluation is inside a bracket narrower than rtol_theta (or
   * exactly on the root): report that run */
  *theta0 = exp(xm);
  if (at) *at = pm;
  return CONING_OK;
}

int coning_aec_sim_root(const coning_aec_params *p, int kind,
                        double theta_guess, const coning_aec_sim_opts *o,
                        double *theta0, coning_aec_sim_point *at,
                        unsigned long *nsim, coning_err *err)
{
  *theta0 = NAN;
  if (at) point_nan(at);
  const double step = log(1.3);
  coning_aec_sim_point pt;
  int rc = coning_aec_sim_rate(p, theta_guess, o, &pt, err);
  if (nsim) (*nsim)++;
  if (rc) return rc;
  /* theta_T: rate rises through 0, so a negative rate means "go up";
   * theta_E: rate falls through 0, so a positive rate means "go up" */
  const int up = kind == 0 ? pt.rate < 0 : pt.rate > 0;
  double x = log(theta_guess), f = pt.rate;
  for (int k = 0; k < 13; k++) { /* 1.3^13 = 30 */
    double xn = x + (up ? step : -step);
    if (exp(xn) >= 1.0) break;
    rc = coning_aec_sim_rate(p, exp(xn), o, &pt, err);
    if (nsim) (*nsim)++;
    if (rc) return rc;
    const double fn = pt.rate;
    if ((fn > 0) != (f > 0)) {
      double lo = up ? x : xn, hi = up ? xn : x;
      double flo = up ? f : fn, fhi = up ? fn : f;
      /* the sign change must be the one asked for */
      if ((kind == 0 && flo < 0 && fhi > 0) ||
          (kind == 1 && flo > 0 && fhi < 0))
        return refine(p, o, lo, flo, hi, fhi, theta0, at, nsim, err);
      return CONING_OK;
    }
    x = xn, f = fn;
  }
  return CONING_OK;
}

typedef struct {
  const coning_aec_params *p;
  const coning_aec_sim_opts *o;
  double xa[2], fa[2], xb[2], fb[2], theta0[2];
  coning_aec_sim_point at[2];
  int have[2];
  unsigned long nsim[2];
} refine_ctx;

static int refine_case(void *vctx, size_t k, coning_err *err)
{
  refine_ctx *x = vctx;
  if (!x->have[k]) return CONING_OK;
  return refine(x->p, x->o, x->xa[k], x->fa[k], x->xb[k], x->fb[k],
                &x->theta0[k], &x->at[k], &x->nsim[k], err);
}

static void result_nan(coning_aec_sim_result *r)
{
  r->theta_T = r->theta_E = r->theta_T_rotor = r->theta_E_rotor = NAN;
  r->theta0_T = r->theta0_E = r->rate_max = r->theta_max = NAN;
  r->nsim = 0;
  r->nskipped = 0;
}

int coning_aec_sim_thresholds(const coning_aec_params *p, double theta_lo,
                              double theta_hi, size_t ngrid,
                              const coning_aec_sim_opts *o, int nthreads,
                              coning_aec_sim_result *r, double *theta0,
                              coning_aec_sim_point *pts, coning_err *err)
{
  result_nan(r);
  if (!(theta_lo > 0 && theta_hi > theta_lo) || ngrid < 3)
    return coning_errf(err, CONING_EINPUT,
                       "cone_sweep: need 0 < cone_min < cone_max and >= 3 "
                       "cone angles");
  double *th = calloc(ngrid, sizeof *th);
  coning_aec_sim_point *pt = malloc(ngrid * sizeof *pt);
  int *st = malloc(ngrid * sizeof *st);
  int rc = CONING_OK;
  if (!th || !pt || !st) {
    rc = coning_errf(err, CONING_ENOMEM, "cone_sweep: out of memory");
    goto done;
  }
  for (size_t i = 0; i < ngrid; i++)
    th[i] = exp(log(theta_lo) + (log(theta_hi) - log(theta_lo)) * (double)i /
                                    (double)(ngrid - 1));
  if ((rc = coning_aec_sim_curve(p, th, ngrid, o, nthreads, pt, st, err)))
    goto done;
  r->nsim += ngrid;
  /* a point without a measurable coning cycle (the soft cubic interface at
   * very small cone angles decouples the rotor: no gyroscopic coning mode
   * left in the time allowed) stays NAN and is skipped; only an
   * integration failure is an error */
  size_t ngood = 0;
  for (size_t i = 0; i < ngrid; i++) {
    if (st[i] == CONING_OK) {
      ngood++;
      continue;
    }
    if (st[i] != CONING_ENUMERIC || pt[i].period != INFINITY) {
      coning_aec_sim_point dummy;
      rc = coning_aec_sim_rate(p, th[i], o, &dummy, err);
      if (!rc)
        rc = coning_errf(err, st[i], "cone_sweep: at %.4g deg: failed",
                         th[i] / DEG);
      goto done;
    }
  }
  r->nskipped = ngrid - ngood;
  if (ngood < 2) {
    rc = coning_errf(err, CONING_ENUMERIC,
                     "cone_sweep: fewer than 2 of %zu cone angles in [%g, %g] "
                     "deg show a coning oscillation",
                     ngrid, theta_lo / DEG, theta_hi / DEG);
    goto done;
  }
  refine_ctx x;
  memset(&x, 0, sizeof x);
  x.p = p;
  x.o = o;
  /* sign changes between neighbouring measured points (NAN ones fail
   * both comparisons and so never bracket) */
  size_t iT = ngrid, iE = ngrid;
  for (size_t i = 0; i + 1 < ngrid; i++)
    if (pt[i].rate < 0 && pt[i + 1].rate > 0) {
      iT = i;
      break;
    }
  for (size_t i = ngrid - 1; i-- > 0;)
    if (pt[i].rate > 0 && pt[i + 1].rate < 0 && (iT == ngrid || i > iT)) {
      iE = i;
      break;
    }
  for (size_t i = 0; i < ngrid; i++)
    if (!(pt[i].rate <= r->rate_max))
      r->rate_max = pt[i].rate, r->theta_max = pt[i].cone_mid;
  size_t ib[2] = {iT, iE};
  for (int k = 0; k < 2; k++) {
    x.theta0[k] = NAN;
    point_nan(&x.at[k]);
    if (ib[k] == ngrid) continue;
    x.have[k] = 1;
    x.xa[k] = log(th[ib[k]]), x.fa[k] = pt[ib[k]].rate;
    x.xb[k] = log(th[ib[k] + 1]), x.fb[k] = pt[ib[k] + 1].rate;
  }
  int rs[2];
  coning_sweep_opts so;
  memset(&so, 0, sizeof so);
  so.nthreads = nthreads;
  if ((rc = coning_sweep_map(2, refine_case, &x, &so, rs, err))) goto done;
  for (int k = 0; k < 2; k++)
    if (rs[k] != CONING_OK) {
      rc = coning_errf(err, rs[k], "cone_sweep: refining theta_%c failed",
                       k ? 'E' : 'T');
      goto done;
    }
  r->theta0_T = x.theta0[0], r->theta0_E = x.theta0[1];
  r->theta_T = x.at[0].cone_mid, r->theta_E = x.at[1].cone_mid;
  r->theta_T_rotor = x.at[0].cone_mid_rotor;
  r->theta_E_rotor = x.at[1].cone_mid_rotor;
  r->nsim += x.nsim[0] + x.nsim[1];
  if (theta0) memcpy(theta0, th, ngrid * sizeof *th);
  if (pts) memcpy(pts, pt, ngrid * sizeof *pt);
done:
  free(th);
  free(pt);
  free(st);
  return rc;
}

/* ---- the (c, rho-bar) root search ---------------------------------------- */

int coning_aec_sim_with_cr(const coning_aec_params *p, double c, double rho_bar,
                           coning_aec_params *out, coning_err *err)
{
  *out = *p;
  out->c = c;
  out->rho = 0.0;
  /* rho_bar is |rho-bar| = D rho/d_m (the fit searches its logarithm):
   * give it the sign of sigma0, Eq. (6), as aec_theory.c does */
  out->rho_bar_in = (p->sigma0 >= 0.0 ? 1.0 : -1.0) * rho_bar;
  return coning_aec_derive(out, err);
}

/* The search is coning_solve_roots (GSL's globally convergent Newton,
 * gnewton) on F = ln(theta/target) over (ln c, ln rho-bar), its forward-
 * difference Jacobian at a step of 0.02 in both (2 %: the roots are good to
 * rtol_theta = 1e-4, so the Jacobian to ~1 %, plenty for Newton). What
 * stays here is what only this search knows: each point is two threshold
 * searches by simulation, run in parallel, and each starts from a guess,
 * the last base point's roots shifted by the change the last Jacobian
 * predicts. */
typedef struct {
  const coning_aec_params *p;
  const coning_aec_sim_opts *o;
  int nthreads;
  double target[2];
  double guess[2];     /* initial-angle guesses for theta_T, theta_E */
  double lc[3], lr[3]; /* this batch's points */
  double theta0[3][2];
  coning_aec_sim_point at[3][2];
  unsigned long nsim[6], nsim_total;
  /* the last point evaluated on its own (not a Jacobian column) */
  double bx[2], btheta0[2], bF[2], J[2][2];
  coning_aec_sim_point bat[2];
  int have_base, have_J;
} fit_ctx;

static int fit_case(void *vctx, size_t k, coning_err *err)
{
  fit_ctx *x = vctx;
  size_t pt = k / 2, kind = k % 2;
  coning_aec_params q;
  int rc =
      coning_aec_sim_with_cr(x->p, exp(x->lc[pt]), exp(x->lr[pt]), &q, err);
  if (!rc)
    rc = coning_aec_sim_root(&q, (int)kind, x->guess[kind], x->o,
                             &x->theta0[pt][kind], &x->at[pt][kind],
                             &x->nsim[k], err);
  return rc;
}

static int fit_batch(void *vctx, size_t npts, const double *u, double *f,
                     coning_err *err)
{
  fit_ctx *x = vctx;
  /* npts 2: the Jacobian's columns at the base (same guesses as it); else
   * a new base first: guesses from the last one */
  const int base = npts != 2;
  if (base && x->have_base && x->have_J)
    for (int k = 0; k < 2; k++)
      x->guess[k] = x->btheta0[k] * exp(x->J[k][0] * (u[0] - x->bx[0]) +
                                        x->J[k][1] * (u[1] - x->bx[1]));
  for (size_t pt = 0; pt < npts; pt++)
    x->lc[pt] = u[2 * pt], x->lr[pt] = u[2 * pt + 1];
  int st[6];
  coning_sweep_opts so;
  memset(&so, 0, sizeof so);
  so.nthreads = x->nthreads;
  memset(x->nsim, 0, sizeof x->nsim);
  int rc = coning_sweep_map(2 * npts, fit_case, x, &so, st, err);
  if (rc) return rc;
  for (size_t k = 0; k < 2 * npts; k++) {
    x->nsim_total += x->nsim[k];
    if (st[k] != CONING_OK)
      return coning_errf(err, st[k],
                         "cone_sweep fit: a threshold search failed at c = %g, "
                         "rho-bar = %g",
                         exp(x->lc[k / 2]), exp(x->lr[k / 2]));
  }
  for (size_t pt = 0; pt < npts; pt++)
    for (int kind = 0; kind < 2; kind++) {
      const coning_aec_sim_point *a = &x->at[pt][kind];
      double v = x->o->rotor_cone ? a->cone_mid_rotor : a->cone_mid;
      double F = log(v / x->target[kind]);
      if (!isfinite(F))
        return coning_errf(err, CONING_ENUMERIC,
                           "cone_sweep fit: at c = %g N m s/rad, rho-bar = %g "
                           "the simulation shows no threshold/equilibrium "
                           "pair near %g/%g deg; start nearer (fit_c0, "
                           "fit_rho_bar0)",
                           exp(x->lc[pt]), exp(x->lr[pt]), x->target[0] / DEG,
                           x->target[1] / DEG);
      f[2 * pt + kind] = F;
    }
  const size_t c0 = base ? 1 : 0; /* first Jacobian column in the batch */
  if (base) {
    x->bx[0] = u[0], x->bx[1] = u[1];
    for (int k = 0; k < 2; k++) {
      x->btheta0[k] = x->theta0[0][k];
      x->bat[k] = x->at[0][k];
      x->bF[k] = f[k];
    }
    x->have_base = 1;
  }
  if (npts >= 2) {
    for (int j = 0; j < 2; j++) {
      const double *uj = u + 2 * (c0 + (size_t)j);
      const double h = uj[j] - x->bx[j];
      for (int k = 0; k < 2; k++)
        x->J[k][j] = (f[2 * (c0 + (size_t)j) + (size_t)k] - x->bF[k]) / h;
    }
    x->have_J = 1;
  }
  return CONING_OK;
}

int coning_aec_sim_fit(const coning_aec_params *p, double theta_T,
                       double theta_E, double c0, double rho_bar0,
                       const coning_aec_sim_opts *o, int nthreads, double *c,
                       double *rho_bar, coning_aec_sim_result *r,
                       coning_err *err)
{
  *c = *rho_bar = NAN;
  result_nan(r);
  if (!(c0 > 0 && rho_bar0 > 0 && theta_T > 0 && theta_E > theta_T))
    return coning_errf(err, CONING_EINPUT,
                       "cone_sweep fit: need c0, rho_bar0 > 0 and 0 < theta_T "
                       "< theta_E");
  fit_ctx x;
  memset(&x, 0, sizeof x);
  x.p = p;
  x.o = o;
  x.nthreads = nthreads;
  x.target[0] = theta_T, x.target[1] = theta_E;
  x.guess[0] = theta_T, x.guess[1] = theta_E;
  double u[2] = {log(c0), log(rho_bar0)}, f[2];
  /* on |ln theta - ln target| */
  const double ftol[2] = {2.0 * o->rtol_theta, 2.0 * o->rtol_theta};
  const double h[2] = {0.02, 0.02}, lo[2] = {-700, -700}, hi[2] = {700, 700};
  coning_roots_opts ro;
  memset(&ro, 0, sizeof ro);
  ro.n = 2, ro.lo = lo, ro.hi = hi, ro.ftol = ftol, ro.h_abs = h;
  ro.max_iter = 20, ro.method = CONING_ROOTS_GNEWTON;
  coning_roots_result rr;
  int rc = coning_solve_roots(fit_batch, &x, &ro, u, f, &rr, err);
  if (rc == CONING_ENUMERIC && strncmp(err->msg, "cone_sweep fit", 14) != 0)
    return coning_errf(err, CONING_ENUMERIC,
                       "cone_sweep fit: no convergence in %d Newton steps "
                       "(last c = %g, rho-bar = %g; %s)",
                       rr.iterations, exp(u[0]), exp(u[1]), err->msg);
  if (rc) return rc;
  /* the solution is the last base point (GSL's x, at which f was last
   * evaluated on its own) */
  *c = exp(u[0]), *rho_bar = exp(u[1]);
  r->theta0_T = x.btheta0[0], r->theta0_E = x.btheta0[1];
  r->theta_T = x.bat[0].cone_mid, r->theta_E = x.bat[1].cone_mid;
  r->theta_T_rotor = x.bat[0].cone_mid_rotor;
  r->theta_E_rotor = x.bat[1].cone_mid_rotor;
  r->nsim = x.nsim_total;
  return CONING_OK;
}
