/* coning_rates.c: the two coning modes of an axisymmetric spinner under
 * pitch and yaw moments fixed in the precessing frame. Seed 003 Eqs.
 * (17)-(21): the coning rates psidot_{1,2} (17) and exponents lambda_{1,2}
 * (19) from the paper's formulas, from the exact small-angle roots, and
 * from integrating the full nonlinear Euler-angle equations (9)-(12) of the
 * coning_moments model started on each quasi-steady mode (least-squares
 * slopes of ln theta and psi over the run). A sweep of sigma gives the
 * exponents and rates versus the pitch/yaw ratio, with simulated points.
 * Files: modes.csv (theta histories vs Eq. 20), exponents.csv, plots
 * coning_modes and exponents. Results only when job->out is NULL. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_fit.h>
#include <gsl/gsl_math.h>
#include "coning/analysis.h"
#include "coning/coning_sc.h"
#include "coning/plot.h"
#include "coning/limits.h"

typedef struct {
  coning_run_settings run;
  double sigma_min, sigma_max; /* sweep range */
  int nsigma, nsim;            /* sweep points, simulated sweep points */
  int plots;
} rates_settings;

static const coning_param settings[] = {
    CONING_RUN_PARAMS(rates_settings, run),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, rates_settings, sigma_min,
                      "sigma_min", "1", -20.0, -INFINITY, INFINITY, 0,
                      "sweep: smallest pitch/yaw ratio sigma"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, rates_settings, sigma_max,
                      "sigma_max", "1", 40.0, -INFINITY, INFINITY, 0,
                      "sweep: largest sigma"),
    CONING_PARAM_INT(CONING_SEC_SETTINGS, rates_settings, nsigma, "nsigma", 121,
                     2, 100000, "sweep: formula points"),
    CONING_PARAM_INT(
        CONING_SEC_SETTINGS, rates_settings, nsim, "nsim", 7, 0, 1000,
        "sweep: points checked by integrating both modes (0: none)"),
    CONING_PARAM_BOOL(CONING_SEC_SETTINGS, rates_settings, plots, "plots", 1,
                      "write PNG and SVG plots"),
};

typedef coning_sc_moments_params MP;

typedef struct {
  size_t n, cap;
  double *t, *th, *psi;
} hist;

static int keep(double t, const double y[], size_t dim, void *vh)
{
  hist *h = vh;
  (void)dim;
  if (h->n == h->cap) return CONING_STOP; /* sized from t_end/dt_out */
  h->t[h->n] = t, h->th[h->n] = y[CONING_SC_THETA];
  h->psi[h->n] = y[CONING_SC_PSI];
  h->n++;
  return 0;
}

/* Integrate mode `mode` of q (copied) and fit lambda = d ln(theta)/dt and
 * psidot = d psi/dt by least squares over the run. */
static int sim_mode(const MP *p0, int mode, double sigma,
                    const coning_integ_opts *o, hist *h, double *lam,
                    double *rate, coning_err *err)
{
  MP q = *p0;
  q.mode = mode, q.sigma = sigma, q.dtheta0 = q.dpsi0 = NAN;
  const coning_model *m = &coning_model_coning_moments;
  double y0[CONING_SC_NEULER];
  int rc;
  if ((rc = coning_model_derive(m, &q, err)) || (rc = m->init(&q, y0, err)))
    return rc;
  coning_integ *w = coning_integ_alloc(m, &q, o, err);
  if (!w) return err->code;
  coning_integ_stats st;
  h->n = 0;
  rc = coning_integ_run(w, y0, keep, h, NULL, &st, err);
  coning_integ_free(w);
  if (rc < 0 || rc > CONING_STOP) return rc;
  if (h->n < 3)
    return coning_errf(err, CONING_EINPUT,
                       "run: too few samples (%zu) for a rate fit; reduce "
                       "dt_out",
                       h->n);
  double c0, c00, c01, c11, ss;
  double *lt = malloc(h->n * sizeof *lt);
  if (!lt) return coning_errf(err, CONING_ENOMEM, "out of memory");
  for (size_t i = 0; i < h->n; i++)
    lt[i] = log(h->th[i]);
  gsl_fit_linear(h->t, 1, lt, 1, h->n, &c0, lam, &c00, &c01, &c11, &ss);
  gsl_fit_linear(h->t, 1, h->psi, 1, h->n, &c0, rate, &c00, &c01, &c11, &ss);
  free(lt);
  return CONING_OK;
}

static int check(const coning_case *c, coning_err *err)
{
  const rates_settings *s = c->s;
  if (c->model != &coning_model_coning_moments)
    return coning_errk(err, CONING_EINPUT, "model",
                       "analysis coning_rates needs model coning_moments, "
                       "got %s",
                       c->model->name);
  if (!(s->sigma_max > s->sigma_min))
    return coning_errk(err, CONING_EINPUT, "run.sigma_max",
                       "expected more than sigma_min = %g, got %g",
                       s->sigma_min, s->sigma_max);
  if (!(s->run.dt_out > 0))
    return coning_errk(err, CONING_EINPUT, "run.dt_out",
                       "expected a positive sample interval (s) for the rate "
                       "fits");
  return CONING_OK;
}

static void res(coning_summary *s, const char *name, double v, const char *unit,
                const char *doc)
{
  coning_summary_result(s, name, v, unit, doc);
}

/* ---- run, phase by phase: each reads what the earlier ones left here ---- */
typedef struct {
  coning_job *job;
  coning_summary *sum; /* job->summary */
  const MP *p;
  const rates_settings *s;
  coning_integ_opts o;
  hist h[3];          /* fast, slow, sweep scratch */
  double *buf;        /* the histories' storage */
  size_t ns, nm, nmk; /* sweep points: formulas, simulations, simulated */
  double *sw;         /* the sweep's storage, carved into: */
  double *sg, *pl1, *pl2, *xl1, *xl2, *pp1, *pp2, *xp1, *xp2; /* formulas */
  double *ms, *ml1, *ml2, *mp1, *mp2;                         /* simulated */
} cr_run;

/* Eqs. (17), (19), (21) and the exact small-angle roots. */
static void formulas(cr_run *rs)
{
  res(rs->sum, "psidot1_eq17", rs->p->paper.psidot1, "rad/s",
      "fast coning rate (17)");
  res(rs->sum, "psidot2_eq17", rs->p->paper.psidot2, "rad/s",
      "slow coning rate (17)");
  res(rs->sum, "lambda1_eq19", rs->p->paper.lambda1, "1/s",
      "fast exponent (19)");
  res(rs->sum, "lambda2_eq19", rs->p->paper.lambda2, "1/s",
      "slow exponent (19)");
  res(rs->sum, "tau1_eq19", 1.0 / fabs(rs->p->paper.lambda1), "s",
      "1/|lambda1| (19)");
  res(rs->sum, "lambda_pure_yaw_eq21", rs->p->kappa / rs->p->mu_p, "1/s",
      "exponent with sigma = 0, Eq. (21)");
  res(rs->sum, "lambda_ratio",
      rs->p->paper.lambda1 / (rs->p->kappa / rs->p->mu_p), "1",
      "lambda1(19) / (kappa/(mu p)): the pitch moment's effect");
  res(rs->sum, "psidot1_exact", rs->p->exact.psidot1, "rad/s",
      "exact small-angle root");
  res(rs->sum, "psidot2_exact", rs->p->exact.psidot2, "rad/s",
      "exact small-angle root");
  res(rs->sum, "lambda1_exact", rs->p->exact.lambda1, "1/s",
      "exact small-angle root");
  res(rs->sum, "lambda2_exact", rs->p->exact.lambda2, "1/s",
      "exact small-angle root");
}

/* Both modes integrated (the full nonlinear equations). */
static int modes(cr_run *rs, coning_err *err)
{
  int rc = CONING_OK;
  double lam[2], rate[2];
  for (int k = 0; k < 2 && !rc; k++) {
    rc = sim_mode(rs->p, k, rs->p->sigma, &rs->o, &rs->h[k], &lam[k], &rate[k],
                  err);
    if (rs->job->progress)
      rs->job->progress(rs->job->progress_ctx, 0.2 * (k + 1), "modes");
  }
  if (rc) return rc;
  res(rs->sum, "psidot1_sim", rate[0], "rad/s",
      "fast rate, nonlinear integration");
  res(rs->sum, "psidot2_sim", rate[1], "rad/s",
      "slow rate, nonlinear integration");
  res(rs->sum, "lambda1_sim", lam[0], "1/s",
      "fast exponent, nonlinear integration");
  res(rs->sum, "lambda2_sim", lam[1], "1/s",
      "slow exponent, nonlinear integration");
  res(rs->sum, "tau1_sim", 1.0 / fabs(lam[0]), "s", "1/|lambda1|, integration");
  res(rs->sum, "tau2_sim", 1.0 / fabs(lam[1]), "s", "1/|lambda2|, integration");
  return rc;
}

/* The sigma sweep: Eqs. (17), (19) and the exact roots on ns points; with
 * files, integrations on nm of them (plots only). */
static int sigma_sweep(cr_run *rs, coning_err *err)
{
  int rc = CONING_OK;
  for (size_t i = 0; i < rs->ns; i++) {
    coning_sc_modes a, b;
    rs->sg[i] = rs->s->sigma_min +
                (rs->s->sigma_max - rs->s->sigma_min) * i / (rs->ns - 1);
    coning_sc_modes_paper(rs->p->mu_p, rs->p->kappa, rs->sg[i], &a);
    coning_sc_modes_exact(rs->p->mu_p, rs->p->kappa, rs->sg[i], &b);
    rs->pl1[i] = a.lambda1, rs->pl2[i] = a.lambda2, rs->xl1[i] = b.lambda1;
    rs->xl2[i] = b.lambda2, rs->pp1[i] = a.psidot1, rs->pp2[i] = a.psidot2;
    rs->xp1[i] = b.psidot1, rs->xp2[i] = b.psidot2;
  }
  rs->nmk = 0;
  hist hs = rs->h[2];
  for (size_t j = 0; j < rs->nm && !rc && rs->job->out; j++) { /* plots only */
    const double sj =
        rs->nm > 1 ? rs->s->sigma_min + (rs->s->sigma_max - rs->s->sigma_min) *
                                            j / (rs->nm - 1)
                   : rs->p->sigma;
    double l1, l2, r1, r2, a, b;
    coning_err e2;
    if (coning_sc_mode_rates(rs->p->mu_p, rs->p->kappa, sj, rs->p->theta0, 0,
                             &a, &b, &e2))
      continue; /* no quasi-steady modes at this sigma */
    rc = sim_mode(rs->p, 0, sj, &rs->o, &hs, &l1, &r1, err);
    if (!rc) rc = sim_mode(rs->p, 1, sj, &rs->o, &hs, &l2, &r2, err);
    if (!rc) {
      rs->ms[rs->nmk] = sj, rs->ml1[rs->nmk] = l1, rs->ml2[rs->nmk] = l2,
      rs->mp1[rs->nmk] = r1;
      rs->mp2[rs->nmk] = r2, rs->nmk++;
    }
    if (rs->job->progress)
      rs->job->progress(rs->job->progress_ctx, 0.4 + 0.6 * (j + 1) / rs->nm,
                        "sweep");
  }
  return rc;
}

/* modes.csv: both theta histories against Eq. (20). */
static int write_modes(cr_run *rs, coning_err *err)
{
  int rc = CONING_OK;
  static const char *const names[] = {"t", "theta_fast", "theta_slow",
                                      "theta_fast_eq20", "theta_slow_eq20"};
  static const char *const units[] = {"s", "deg", "deg", "deg", "deg"};
  coning_csv *csv;
  if ((rc = coning_csv_open(rs->job->out, "modes.csv", 5, names, units, &csv,
                            err)))
    return rc;
  const size_t n = rs->h[0].n < rs->h[1].n ? rs->h[0].n : rs->h[1].n;
  for (size_t i = 0; i < n && !rc; i++) {
    const double t = rs->h[0].t[i], d = 180.0 / M_PI;
    double row[5] = {t, rs->h[0].th[i] * d, rs->h[1].th[i] * d,
                     rs->p->theta0 * exp(rs->p->paper.lambda1 * t) * d,
                     rs->p->theta0 * exp(rs->p->paper.lambda2 * t) * d};
    rc = coning_csv_row(csv, row, err);
  }
  rc = coning_csv_end(csv, rc, err);
  return rc;
}

/* exponents.csv: Eqs. (17), (19) and the exact roots against sigma. */
static int write_exponents(cr_run *rs, coning_err *err)
{
  int rc = CONING_OK;
  static const char *const names[] = {
      "sigma",         "lambda1_eq19",  "lambda2_eq19",
      "lambda1_exact", "lambda2_exact", "psidot1_eq17",
      "psidot2_eq17",  "psidot1_exact", "psidot2_exact"};
  static const char *const units[] = {"1",     "1/s",   "1/s",   "1/s",  "1/s",
                                      "rad/s", "rad/s", "rad/s", "rad/s"};
  coning_csv *csv;
  if ((rc = coning_csv_open(rs->job->out, "exponents.csv", 9, names, units,
                            &csv, err)))
    return rc;
  for (size_t i = 0; i < rs->ns && !rc; i++) {
    double row[9] = {rs->sg[i],  rs->pl1[i], rs->pl2[i], rs->xl1[i], rs->xl2[i],
                     rs->pp1[i], rs->pp2[i], rs->xp1[i], rs->xp2[i]};
    rc = coning_csv_row(csv, row, err);
  }
  rc = coning_csv_end(csv, rc, err);
  return rc;
}

/* exponents_sim.csv: the integrated points of the sweep. */
static int write_exponents_sim(cr_run *rs, coning_err *err)
{
  int rc = CONING_OK;
  static const char *const names[] = {"sigma", "lambda1_sim", "lambda2_sim",
                                      "psidot1_sim", "psidot2_sim"};
  static const char *const units[] = {"1", "1/s", "1/s", "rad/s", "rad/s"};
  coning_csv *csv;
  if ((rc = coning_csv_open(rs->job->out, "exponents_sim.csv", 5, names, units,
                            &csv, err)))
    return rc;
  for (size_t i = 0; i < rs->nmk && !rc; i++) {
    double row[5] = {rs->ms[i], rs->ml1[i], rs->ml2[i], rs->mp1[i], rs->mp2[i]};
    rc = coning_csv_row(csv, row, err);
  }
  rc = coning_csv_end(csv, rc, err);
  return rc;
}

/* coning_modes plot: both theta histories and Eq. (20). */
static int plot_modes(cr_run *rs, coning_err *err)
{
  int rc = CONING_OK;
  /* theta histories in degrees, and Eq. (20); the integrated histories
   * as points (about 30 per run) so that the Eq. (20) lines under them
   * stay visible */
  const size_t n = rs->h[0].n < rs->h[1].n ? rs->h[0].n : rs->h[1].n;
  const size_t stride = n > 30 ? n / 30 : 1, nk = (n + stride - 1) / stride;
  double *d = malloc((4 * n + 3 * nk) * sizeof *d);
  if (!d) {
    rc = coning_errf(err, CONING_ENOMEM, "out of memory");
    return rc;
  }
  double *tk = d + 4 * n, *fk = tk + nk, *sk = fk + nk;
  for (size_t i = 0; i < n; i++) {
    const double t = rs->h[0].t[i], k = 180.0 / M_PI;
    d[i] = rs->h[0].th[i] * k, d[n + i] = rs->h[1].th[i] * k;
    d[2 * n + i] = rs->p->theta0 * exp(rs->p->paper.lambda1 * t) * k;
    d[3 * n + i] = rs->p->theta0 * exp(rs->p->paper.lambda2 * t) * k;
    if (i % stride == 0)
      tk[i / stride] = t, fk[i / stride] = d[i], sk[i / stride] = d[n + i];
  }
  coning_figure f;
  memset(&f, 0, sizeof f);
  f.title = "003 Eqs. (17)-(20): coning under pitch and yaw moments";
  f.npanels = 1;
  f.height = 420;
  coning_panel *q = &f.panel[0];
  char ttl[200];
  snprintf(ttl, sizeof ttl,
           "coning angle, mu p = %.4g rad/s, kappa = %.3g 1/s^2, sigma = "
           "%.3g: tau = 1/lambda1 = %.1f s (Eq. 19)",
           rs->p->mu_p, rs->p->kappa, rs->p->sigma,
           1.0 / fabs(rs->p->paper.lambda1));
  q->title = ttl;
  q->xlabel = "t (s)", q->ylabel = "theta (deg)", q->logy = 1;
  q->series[0] = (coning_series){rs->h[0].t, d + 2 * n, n,
                                 "fast mode psidot1, Eq. (20) with (19)", 0};
  q->series[1] = (coning_series){rs->h[0].t, d + 3 * n, n,
                                 "slow mode psidot2, Eq. (20) with (19)", 0};
  q->series[2] =
      (coning_series){tk, fk, nk, "fast, full nonlinear integration", 1};
  q->series[3] =
      (coning_series){tk, sk, nk, "slow, full nonlinear integration", 1};
  q->nseries = 4;
  coning_plot_fit_legends(&f);
  rc = coning_plot_write(&f, rs->job->out, "coning_modes", err);
  free(d);
  return rc;
}

/* exponents plot: the modes against the pitch/yaw moment ratio sigma. */
static int plot_exponents(cr_run *rs, coning_err *err)
{
  int rc = CONING_OK;
  coning_figure f;
  coning_panel *q;
  /* one panel per quantity: Eq. (17)/(19) line, exact root dashed,
   * integrated points, and the paper's example marked */
  const coning_sc_modes pe = rs->p->paper;
  double sg0[1] = {rs->p->sigma},
         ex[4][1] = {{pe.lambda1}, {pe.lambda2}, {pe.psidot1}, {pe.psidot2}};
  const double *lines[4] = {rs->pl1, rs->pl2, rs->pp1, rs->pp2};
  const double *dash[4] = {rs->xl1, rs->xl2, rs->xp1, rs->xp2};
  const double *pts[4] = {rs->ml1, rs->ml2, rs->mp1, rs->mp2};
  /* the unit goes in the title: in a grid panel PLplot's y label is
   * clipped by the page edge */
  static const char *const ttls[4] = {
      "fast-mode exponent lambda1, 1e-3/s (> 0 grows)",
      "slow-mode exponent lambda2, 1e-3/s (< 0 decays)",
      "fast coning rate psidot1, rad/s", "slow coning rate psidot2, rad/s"};
  static const char *const llab[4] = {"Eq. (19)", "Eq. (19)", "Eq. (17)",
                                      "Eq. (17)"};
  /* exponents in 1e-3/s: PLplot's "x10^-3" axis note and the y label
   * would not fit beside the tick labels of a grid panel */
  for (size_t i = 0; i < rs->ns; i++)
    rs->pl1[i] *= 1e3, rs->pl2[i] *= 1e3, rs->xl1[i] *= 1e3, rs->xl2[i] *= 1e3;
  for (size_t i = 0; i < rs->nmk; i++)
    rs->ml1[i] *= 1e3, rs->ml2[i] *= 1e3;
  ex[0][0] *= 1e3, ex[1][0] *= 1e3;
  memset(&f, 0, sizeof f);
  f.title = "003 Eqs. (17), (19): coning modes vs pitch/yaw moment ratio";
  f.npanels = 4;
  f.width = 1600, f.height = 900;
  for (int k = 0; k < 4; k++) {
    q = &f.panel[k];
    q->title = ttls[k];
    q->xlabel = "sigma (pitch/yaw moment ratio)";
    q->series[0] = (coning_series){rs->sg, lines[k], rs->ns, llab[k], 0};
    q->series[1] =
        (coning_series){rs->sg, dash[k], rs->ns, "exact small-angle root", 2};
    q->nseries = 2;
    if (rs->nmk)
      q->series[q->nseries++] = (coning_series){
          rs->ms, pts[k], rs->nmk, "full nonlinear integration", 1};
    q->series[q->nseries++] =
        (coning_series){sg0, ex[k], 1, "deck case (Eq. 17/19)", 1};
  }
  coning_plot_fit_legends(&f);
  rc = coning_plot_write(&f, rs->job->out, "exponents", err);
  return rc;
}

static int run(coning_job *job, coning_err *err)
{
  const rates_settings *s = job->c->s;
  cr_run rs;
  memset(&rs, 0, sizeof rs);
  rs.job = job;
  rs.sum = job->summary;
  rs.p = job->c->p;
  rs.s = s;
  coning_run_settings_opts(&s->run, &rs.o);
  int rc = CONING_OK;
  formulas(&rs);
  size_t cap; /* checked: a huge t_end/dt_out overflowed size_t (issue 16) */
  if (coning_sample_count(job->c, "run.dt_out", "run.t_end", s->run.t_end,
                          s->run.dt_out, 3, &cap, err))
    return err->code;
  if (!(rs.buf = malloc(9 * cap * sizeof *rs.buf)))
    return coning_errf(err, CONING_ENOMEM, "out of memory");
  for (int k = 0; k < 3; k++) {
    rs.h[k].cap = cap;
    rs.h[k].t = rs.buf + 3 * k * cap, rs.h[k].th = rs.h[k].t + cap,
    rs.h[k].psi = rs.h[k].th + cap;
  }
  rc = modes(&rs, err);
  const size_t ns = rs.ns = (size_t)s->nsigma, nm = rs.nm = (size_t)s->nsim;
  if (!rc && !(rs.sw = malloc((9 * ns + 5 * (nm + 1)) * sizeof *rs.sw)))
    rc = coning_errf(err, CONING_ENOMEM, "out of memory");
  if (!rc) {
    rs.sg = rs.sw, rs.pl1 = rs.sg + ns, rs.pl2 = rs.pl1 + ns;
    rs.xl1 = rs.pl2 + ns, rs.xl2 = rs.xl1 + ns, rs.pp1 = rs.xl2 + ns;
    rs.pp2 = rs.pp1 + ns, rs.xp1 = rs.pp2 + ns, rs.xp2 = rs.xp1 + ns;
    rs.ms = rs.xp2 + ns, rs.ml1 = rs.ms + nm + 1, rs.ml2 = rs.ml1 + nm + 1;
    rs.mp1 = rs.ml2 + nm + 1, rs.mp2 = rs.mp1 + nm + 1;
    rc = sigma_sweep(&rs, err);
  }
  /* files */
  if (!rc && job->out) rc = write_modes(&rs, err);
  if (!rc && job->out) rc = write_exponents(&rs, err);
  if (!rc && job->out && rs.nmk) rc = write_exponents_sim(&rs, err);
  if (!rc && job->out && s->plots) rc = plot_modes(&rs, err);
  if (!rc && job->out && s->plots) rc = plot_exponents(&rs, err);
  free(rs.sw);
  free(rs.buf);
  return rc;
}

const coning_analysis coning_analysis_coning_rates = {
    .name = "coning_rates",
    .cite = "003 Eqs. (17)-(21)",
    .doc = "two coning modes: rates and exponents from Eqs. (17), (19), the "
           "exact roots and the full nonlinear integration; sigma sweep",
    .settings = settings,
    .nsettings = CONING_COUNT(settings),
    .settings_size = sizeof(rates_settings),
    .models = "coning_moments",
    .check = check,
    .run = run,
};
