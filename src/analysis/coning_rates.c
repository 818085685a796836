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
    {"sigma_min", "1", CONING_REAL, CONING_SEC_SETTINGS,
     offsetof(rates_settings, sigma_min), -20.0, -INFINITY, INFINITY, 0, NULL,
     0, 0, "sweep: smallest pitch/yaw ratio sigma"},
    {"sigma_max", "1", CONING_REAL, CONING_SEC_SETTINGS,
     offsetof(rates_settings, sigma_max), 40.0, -INFINITY, INFINITY, 0, NULL, 0,
     0, "sweep: largest sigma"},
    {"nsigma", "1", CONING_INT, CONING_SEC_SETTINGS,
     offsetof(rates_settings, nsigma), 121, 2, 100000, 0, NULL, 0, 0,
     "sweep: formula points"},
    {"nsim", "1", CONING_INT, CONING_SEC_SETTINGS,
     offsetof(rates_settings, nsim), 7, 0, 1000, 0, NULL, 0, 0,
     "sweep: points checked by integrating both modes (0: none)"},
    {"plots", "1", CONING_BOOL, CONING_SEC_SETTINGS,
     offsetof(rates_settings, plots), 1, 0, 1, 0, NULL, 0, 0,
     "write PNG and SVG plots"},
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
  if ((rc = m->derive(&q, err)) || (rc = m->init(&q, y0, err))) return rc;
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
    return coning_errf(err, CONING_EINPUT,
                       "%s: analysis coning_rates needs model coning_moments, "
                       "got %s",
                       coning_deck_file(c->deck), c->model->name);
  if (!(s->sigma_max > s->sigma_min))
    return coning_errf(err, CONING_EINPUT,
                       "%s: run.sigma_max: expected more than sigma_min = %g, "
                       "got %g",
                       coning_deck_file(c->deck), s->sigma_min, s->sigma_max);
  if (!(s->run.dt_out > 0))
    return coning_errf(err, CONING_EINPUT,
                       "%s: run.dt_out: expected a positive sample interval "
                       "(s) for the rate fits",
                       coning_deck_file(c->deck));
  return CONING_OK;
}

static void res(coning_summary *s, const char *name, double v, const char *unit,
                const char *doc)
{
  coning_summary_result(s, name, v, unit, doc);
}

static int run(coning_job *job, coning_err *err)
{
  const coning_case *c = job->c;
  const MP *p = c->p;
  const rates_settings *s = c->s;
  coning_summary *S = job->summary;
  coning_integ_opts o;
  coning_run_settings_opts(&s->run, &o);
  int rc = CONING_OK;

  /* formulas */
  res(S, "psidot1_eq17", p->paper.psidot1, "rad/s", "fast coning rate (17)");
  res(S, "psidot2_eq17", p->paper.psidot2, "rad/s", "slow coning rate (17)");
  res(S, "lambda1_eq19", p->paper.lambda1, "1/s", "fast exponent (19)");
  res(S, "lambda2_eq19", p->paper.lambda2, "1/s", "slow exponent (19)");
  res(S, "tau1_eq19", 1.0 / fabs(p->paper.lambda1), "s", "1/|lambda1| (19)");
  res(S, "lambda_pure_yaw_eq21", p->kappa / p->mu_p, "1/s",
      "exponent with sigma = 0, Eq. (21)");
  res(S, "lambda_ratio", p->paper.lambda1 / (p->kappa / p->mu_p), "1",
      "lambda1(19) / (kappa/(mu p)): the pitch moment's effect");
  res(S, "psidot1_exact", p->exact.psidot1, "rad/s", "exact small-angle root");
  res(S, "psidot2_exact", p->exact.psidot2, "rad/s", "exact small-angle root");
  res(S, "lambda1_exact", p->exact.lambda1, "1/s", "exact small-angle root");
  res(S, "lambda2_exact", p->exact.lambda2, "1/s", "exact small-angle root");

  /* both modes integrated */
  hist h[3]; /* fast, slow, sweep scratch */
  memset(h, 0, sizeof h);
  size_t cap; /* checked: a huge t_end/dt_out overflowed size_t (issue 16) */
  if (coning_sample_count(c, "run.dt_out", "run.t_end", s->run.t_end,
                          s->run.dt_out, 3, &cap, err))
    return err->code;
  double *buf = malloc(9 * cap * sizeof *buf);
  double *sw = NULL;
  if (!buf) return coning_errf(err, CONING_ENOMEM, "out of memory");
  for (int k = 0; k < 3; k++) {
    h[k].cap = cap;
    h[k].t = buf + 3 * k * cap, h[k].th = h[k].t + cap,
    h[k].psi = h[k].th + cap;
  }
  double lam[2], rate[2];
  for (int k = 0; k < 2 && !rc; k++) {
    rc = sim_mode(p, k, p->sigma, &o, &h[k], &lam[k], &rate[k], err);
    if (job->progress) job->progress(job->progress_ctx, 0.2 * (k + 1), "modes");
  }
  if (rc) goto out;
  res(S, "psidot1_sim", rate[0], "rad/s", "fast rate, nonlinear integration");
  res(S, "psidot2_sim", rate[1], "rad/s", "slow rate, nonlinear integration");
  res(S, "lambda1_sim", lam[0], "1/s", "fast exponent, nonlinear integration");
  res(S, "lambda2_sim", lam[1], "1/s", "slow exponent, nonlinear integration");
  res(S, "tau1_sim", 1.0 / fabs(lam[0]), "s", "1/|lambda1|, integration");
  res(S, "tau2_sim", 1.0 / fabs(lam[1]), "s", "1/|lambda2|, integration");

  /* sigma sweep */
  const size_t ns = (size_t)s->nsigma, nm = (size_t)s->nsim;
  if (!(sw = malloc((9 * ns + 5 * (nm + 1)) * sizeof *sw))) {
    rc = coning_errf(err, CONING_ENOMEM, "out of memory");
    goto out;
  }
  double *sg = sw, *pl1 = sg + ns, *pl2 = pl1 + ns, *xl1 = pl2 + ns,
         *xl2 = xl1 + ns, *pp1 = xl2 + ns, *pp2 = pp1 + ns, *xp1 = pp2 + ns,
         *xp2 = xp1 + ns;
  double *ms = xp2 + ns, *ml1 = ms + nm + 1, *ml2 = ml1 + nm + 1,
         *mp1 = ml2 + nm + 1, *mp2 = mp1 + nm + 1;
  for (size_t i = 0; i < ns; i++) {
    coning_sc_modes a, b;
    sg[i] = s->sigma_min + (s->sigma_max - s->sigma_min) * i / (ns - 1);
    coning_sc_modes_paper(p->mu_p, p->kappa, sg[i], &a);
    coning_sc_modes_exact(p->mu_p, p->kappa, sg[i], &b);
    pl1[i] = a.lambda1, pl2[i] = a.lambda2, xl1[i] = b.lambda1;
    xl2[i] = b.lambda2, pp1[i] = a.psidot1, pp2[i] = a.psidot2;
    xp1[i] = b.psidot1, xp2[i] = b.psidot2;
  }
  size_t nmk = 0;
  hist hs = h[2];
  for (size_t j = 0; j < nm && !rc && job->out; j++) { /* plots only */
    const double sj =
        nm > 1 ? s->sigma_min + (s->sigma_max - s->sigma_min) * j / (nm - 1)
               : p->sigma;
    double l1, l2, r1, r2, a, b;
    coning_err e2;
    if (coning_sc_mode_rates(p->mu_p, p->kappa, sj, p->theta0, 0, &a, &b, &e2))
      continue; /* no quasi-steady modes at this sigma */
    rc = sim_mode(p, 0, sj, &o, &hs, &l1, &r1, err);
    if (!rc) rc = sim_mode(p, 1, sj, &o, &hs, &l2, &r2, err);
    if (!rc) {
      ms[nmk] = sj, ml1[nmk] = l1, ml2[nmk] = l2, mp1[nmk] = r1;
      mp2[nmk] = r2, nmk++;
    }
    if (job->progress)
      job->progress(job->progress_ctx, 0.4 + 0.6 * (j + 1) / nm, "sweep");
  }
  if (rc) goto out;
  if (!job->out) goto out;

  /* files */
  {
    static const char *const names[] = {"t", "theta_fast", "theta_slow",
                                        "theta_fast_eq20", "theta_slow_eq20"};
    static const char *const units[] = {"s", "deg", "deg", "deg", "deg"};
    coning_csv *csv;
    if ((rc = coning_csv_open(job->out, "modes.csv", 5, names, units, &csv,
                              err)))
      goto out;
    const size_t n = h[0].n < h[1].n ? h[0].n : h[1].n;
    for (size_t i = 0; i < n && !rc; i++) {
      const double t = h[0].t[i], d = 180.0 / M_PI;
      double row[5] = {t, h[0].th[i] * d, h[1].th[i] * d,
                       p->theta0 * exp(p->paper.lambda1 * t) * d,
                       p->theta0 * exp(p->paper.lambda2 * t) * d};
      rc = coning_csv_row(csv, row, err);
    }
    if (!rc)
      rc = coning_csv_commit(csv, err);
    else
      coning_csv_discard(csv);
  }
  if (rc) goto out;
  {
    static const char *const names[] = {
        "sigma",         "lambda1_eq19",  "lambda2_eq19",
        "lambda1_exact", "lambda2_exact", "psidot1_eq17",
        "psidot2_eq17",  "psidot1_exact", "psidot2_exact"};
    static const char *const units[] = {
        "1", "1/s", "1/s", "1/s", "1/s", "rad/s", "rad/s", "rad/s", "rad/s"};
    coning_csv *csv;
    if ((rc = coning_csv_open(job->out, "exponents.csv", 9, names, units, &csv,
                              err)))
      goto out;
    for (size_t i = 0; i < ns && !rc; i++) {
      double row[9] = {sg[i],  pl1[i], pl2[i], xl1[i], xl2[i],
                       pp1[i], pp2[i], xp1[i], xp2[i]};
      rc = coning_csv_row(csv, row, err);
    }
    if (!rc)
      rc = coning_csv_commit(csv, err);
    else
      coning_csv_discard(csv);
  }
  if (!rc && nmk) {
    static const char *const names[] = {"sigma", "lambda1_sim", "lambda2_sim",
                                        "psidot1_sim", "psidot2_sim"};
    static const char *const units[] = {"1", "1/s", "1/s", "rad/s", "rad/s"};
    coning_csv *csv;
    if ((rc = coning_csv_open(job->out, "exponents_sim.csv", 5, names, units,
                              &csv, err)))
      goto out;
    for (size_t i = 0; i < nmk && !rc; i++) {
      double row[5] = {ms[i], ml1[i], ml2[i], mp1[i], mp2[i]};
      rc = coning_csv_row(csv, row, err);
    }
    if (!rc)
      rc = coning_csv_commit(csv, err);
    else
      coning_csv_discard(csv);
  }
  if (rc || !s->plots) goto out;
  {
    /* theta histories in degrees, and Eq. (20); the integrated histories
     * as points (about 30 per run) so that the Eq. (20) lines under them
     * stay visible */
    const size_t n = h[0].n < h[1].n ? h[0].n : h[1].n;
    const size_t stride = n > 30 ? n / 30 : 1, nk = (n + stride - 1) / stride;
    double *d = malloc((4 * n + 3 * nk) * sizeof *d);
    if (!d) {
      rc = coning_errf(err, CONING_ENOMEM, "out of memory");
      goto out;
    }
    double *tk = d + 4 * n, *fk = tk + nk, *sk = fk + nk;
    for (size_t i = 0; i < n; i++) {
      const double t = h[0].t[i], k = 180.0 / M_PI;
      d[i] = h[0].th[i] * k, d[n + i] = h[1].th[i] * k;
      d[2 * n + i] = p->theta0 * exp(p->paper.lambda1 * t) * k;
      d[3 * n + i] = p->theta0 * exp(p->paper.lambda2 * t) * k;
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
             p->mu_p, p->kappa, p->sigma, 1.0 / fabs(p->paper.lambda1));
    q->title = ttl;
    q->xlabel = "t (s)", q->ylabel = "theta (deg)", q->logy = 1;
    q->series[0] = (coning_series){h[0].t, d + 2 * n, n,
                                   "fast mode psidot1, Eq. (20) with (19)", 0};
    q->series[1] = (coning_series){h[0].t, d + 3 * n, n,
                                   "slow mode psidot2, Eq. (20) with (19)", 0};
    q->series[2] =
        (coning_series){tk, fk, nk, "fast, full nonlinear integration", 1};
    q->series[3] =
        (coning_series){tk, sk, nk, "slow, full nonlinear integration", 1};
    q->nseries = 4;
    coning_plot_fit_legends(&f);
    rc = coning_plot_write(&f, job->out, "coning_modes", err);
    free(d);
    if (rc) goto out;

    /* one panel per quantity: Eq. (17)/(19) line, exact root dashed,
     * integrated points, and the paper's example marked */
    const coning_sc_modes pe = p->paper;
    double sg0[1] = {p->sigma},
           ex[4][1] = {{pe.lambda1}, {pe.lambda2}, {pe.psidot1}, {pe.psidot2}};
    const double *lines[4] = {pl1, pl2, pp1, pp2};
    const double *dash[4] = {xl1, xl2, xp1, xp2};
    const double *pts[4] = {ml1, ml2, mp1, mp2};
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
    for (size_t i = 0; i < ns; i++)
      pl1[i] *= 1e3, pl2[i] *= 1e3, xl1[i] *= 1e3, xl2[i] *= 1e3;
    for (size_t i = 0; i < nmk; i++)
      ml1[i] *= 1e3, ml2[i] *= 1e3;
    ex[0][0] *= 1e3, ex[1][0] *= 1e3;
    memset(&f, 0, sizeof f);
    f.title = "003 Eqs. (17), (19): coning modes vs pitch/yaw moment ratio";
    f.npanels = 4;
    f.width = 1600, f.height = 900;
    for (int k = 0; k < 4; k++) {
      q = &f.panel[k];
      q->title = ttls[k];
      q->xlabel = "sigma (pitch/yaw moment ratio)";
      q->series[0] = (coning_series){sg, lines[k], ns, llab[k], 0};
      q->series[1] =
          (coning_series){sg, dash[k], ns, "exact small-angle root", 2};
      q->nseries = 2;
      if (nmk)
        q->series[q->nseries++] =
            (coning_series){ms, pts[k], nmk, "full nonlinear integration", 1};
      q->series[q->nseries++] =
          (coning_series){sg0, ex[k], 1, "deck case (Eq. 17/19)", 1};
    }
    coning_plot_fit_legends(&f);
    rc = coning_plot_write(&f, job->out, "exponents", err);
  }
out:
  free(sw);
  free(buf);
  return rc;
}

const coning_analysis coning_analysis_coning_rates = {
    .name = "coning_rates",
    .cite = "003 Eqs. (17)-(21)",
    .doc = "two coning modes: rates and exponents from Eqs. (17), (19), the "
           "exact roots and the full nonlinear integration; sigma sweep",
    .settings = settings,
    .nsettings = sizeof settings / sizeof settings[0],
    .settings_size = sizeof(rates_settings),
    .models = "coning_moments",
    .check = check,
    .run = run,
};
