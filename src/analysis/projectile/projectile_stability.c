/* src/analysis/projectile/projectile_stability.c -- the linear theory of a spinning
 * projectile at one flight condition (McCoy, Modern Exterior Ballistics
 * ch. 10; docs/projectile.md sec. 4-7), on projectile_linear.
 *
 * Results: the groups P, M, H, T, G, E; S_g, S_d, the S_g required, the
 * margin and the verdict; the exact roots of the characteristic equation
 * (damping rates and arm frequencies, per calibre and per second) beside
 * McCoy's closed forms, their differences and the leading-order
 * prediction of those differences (third order in lambda, second in
 * phi'); the LAPACK eigenvalues of the real 4 x 4 system as a second
 * method; the yaw of repose. Boundaries by sweep (exact roots on a grid,
 * the sign change of the larger growth rate refined by Brent) against the
 * criterion 1/S_g = S_d(2 - S_d) solved in closed form: the neutral spin
 * (and twist) at the deck's S_d, the gyroscopic limit S_g = 1 (the sweep
 * at S_d = 1, where the roots cross exactly there), and the two neutral
 * Magnus moments at the deck's spin. Then the equation is integrated from
 * the deck's initial yaw and rates and compared with the closed-form
 * epicycle. Files: spin_sweep.csv, magnus_sweep.csv, timeseries.csv;
 * plots stability (the diagram with the stable region shaded, the deck's
 * point, the two sweeps and their exact crossings), growth, epicycle and
 * yaw. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>
#include "coning/analysis.h"
#include "coning/linalg.h"
#include "coning/plot.h"
#include "coning/projectile.h"
#include "coning/timeseries.h"

typedef struct {
  coning_run_settings run;
  int plots, n_sweep, simulate;
} pstab_settings;

static const coning_param settings[] = {
    CONING_PARAM_ENUM(CONING_SEC_SETTINGS, pstab_settings, run.method, "method",
                      CONING_INTEG_CHOICES, 0,
                      "integration method (GSL odeiv2)"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, pstab_settings, run.rtol, "rtol",
                      "1", 1e-10, 0, 1, CONING_F_GT_MIN, "relative tolerance"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, pstab_settings, run.atol, "atol",
                      "1", 1e-14, 0, 1e300, 0,
                      "absolute tolerance (rad, rad/s)"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, pstab_settings, run.h0, "h0", "s", 0,
                      0, 1e300, 0, "first step (0: automatic)"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, pstab_settings, run.hmax, "h_max",
                      "s", 0, 0, 1e300, 0, "largest step (0: none)"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, pstab_settings, run.hmin, "h_min",
                      "s", 0, 0, 1e300, 0,
                      "step below which integration fails (0: auto)"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, pstab_settings, run.t_end, "t_end",
                      "s", NAN, 0, 1e300, CONING_F_GT_MIN | CONING_F_DERIVED_OK,
                      "end time (default: 100 fast-arm cycles)"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, pstab_settings, run.dt_out, "dt_out",
                      "s", NAN, 0, 1e300, CONING_F_DERIVED_OK,
                      "output interval (default: 1/40 of a fast-arm cycle)"),
    CONING_PARAM_BOOL(CONING_SEC_SETTINGS, pstab_settings, plots, "plots", 1,
                      "write PNG and SVG plots"),
    CONING_PARAM_INT(CONING_SEC_SETTINGS, pstab_settings, n_sweep, "n_sweep",
                     401, 11, 1000000, "points in each sweep"),
    CONING_PARAM_BOOL(CONING_SEC_SETTINGS, pstab_settings, simulate, "simulate",
                      1,
                      "integrate the equation from the deck's initial state"),
};

/* ---- the larger growth rate as a function of one group ---- */
typedef struct {
  double P, M, H, T, E;
  int var; /* 0: P, 1: T */
} gfun;

static double growth(double x, void *vp)
{
  const gfun *g = vp;
  double re[2], im[2];
  coning_bal_roots(g->var == 0 ? x : g->P, g->M, g->H, g->var == 1 ? x : g->T,
                   g->E, re, im);
  return fmax(re[0], re[1]);
}

static double brent(gfun *g, double lo, double hi)
{
  gsl_function F = {growth, g};
  gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  if (!s) return NAN;
  double r = NAN;
  if (gsl_root_fsolver_set(s, &F, lo, hi) == GSL_SUCCESS)
    for (int it = 0; it < 200; it++) {
      if (gsl_root_fsolver_iterate(s)) break;
      r = gsl_root_fsolver_root(s);
      if (gsl_root_test_interval(gsl_root_fsolver_x_lower(s),
                                 gsl_root_fsolver_x_upper(s), 0.0,
                                 1e-14) == GSL_SUCCESS)
        break;
    }
  gsl_root_fsolver_free(s);
  return r;
}

/* sign changes of growth on the grid x[0..n-1], refined; up to 2 */
static int crossings(gfun *g, const double *x, size_t n, double out[2])
{
  int k = 0;
  double prev = growth(x[0], g);
  for (size_t i = 1; i < n && k < 2; i++) {
    const double f = growth(x[i], g);
    if ((prev > 0.0) != (f > 0.0)) out[k++] = brent(g, x[i - 1], x[i]);
    prev = f;
  }
  return k;
}

typedef struct {
  const coning_projectile_params *p;
  void *ws; /* the integrator's model workspace */
  coning_csv *csv;
  coning_err *err;
  double out[7], row[8];
  double max_err, max_yaw, t_max_yaw;
  double *buf; /* t, right, up, yaw, right_cf, up_cf, envelope */
  size_t n, cap, stride, count;
  int failed;
  coning_timeseries *series; /* job->series: t and every output, SI */
} sim_ctx;

enum { NB = 7 };

static int sample(double t, const double y[], size_t dim, void *vc)
{
  sim_ctx *x = vc;
  const coning_projectile_params *p = x->p;
  const coning_model *m = &coning_model_projectile_linear;
  (void)dim;
  m->output(t, y, p, x->ws, x->out);
  x->max_err = fmax(x->max_err, x->out[5]);
  if (x->out[2] > x->max_yaw) x->max_yaw = x->out[2], x->t_max_yaw = t;
  if (x->series &&
      coning_timeseries_append_t(x->series, t, x->out, m->noutputs, x->err)) {
    x->failed = 1;
    return -1;
  }
  if (x->csv) {
    x->row[0] = t;
    for (size_t i = 0; i < m->noutputs; i++)
      x->row[1 + i] = x->out[i] * m->outputs[i].scale;
    if (coning_csv_row(x->csv, x->row, x->err)) {
      x->failed = 1;
      return -1;
    }
  }
  if (x->buf && x->count++ % x->stride == 0 && x->n < x->cap) {
    const coning_bal_epicycle *e = &p->epi;
    const double s = t * p->vd, d = 180.0 / M_PI;
    /* |xi - xi_R| <= |K_F| e^{lambda_F s} + |K_S| e^{lambda_S s} */
    const double env = hypot(e->KF_re, e->KF_im) * exp(e->sF_re * s) +
                       hypot(e->KS_re, e->KS_im) * exp(e->sS_re * s);
    double *r = x->buf + NB * x->n++;
    r[0] = t, r[1] = x->out[0] * d, r[2] = x->out[1] * d;
    r[3] = x->out[2] * d, r[4] = x->out[3] * d, r[5] = x->out[4] * d;
    r[6] = (env + hypot(e->R_re, e->R_im)) * d;
  }
  return 0;
}

static int simulate(coning_job *job, const pstab_settings *s, coning_err *err)
{
  const coning_case *c = job->c;
  const coning_model *m = c->model;
  const coning_projectile_params *p = c->p;
  coning_summary *S = job->summary;
  coning_integ_opts o;
  coning_run_settings_opts(&s->run, &o);
  const double Tf = 2.0 * M_PI / fabs(p->omF_s);
  if (isnan(s->run.t_end)) o.t_end = 100.0 * Tf;
  if (isnan(s->run.dt_out)) o.dt_out = Tf / 40.0;
  sim_ctx x;
  memset(&x, 0, sizeof x);
  x.p = p, x.err = err;
  int rc = CONING_OK;
  coning_integ *w = coning_integ_alloc(m, p, &o, err);
  if (!w) return err->code;
  x.ws = coning_integ_ws(w);
  if (job->out) {
    const char *names[8], *units[8];
    names[0] = "t", units[0] = "s";
    for (size_t i = 0; i < m->noutputs; i++) {
      names[1 + i] = m->outputs[i].name;
      units[1 + i] =
          *m->outputs[i].disp ? m->outputs[i].disp : m->outputs[i].unit;
    }
    if ((rc = coning_csv_open(job->out, "timeseries.csv", 1 + m->noutputs,
                              names, units, &x.csv, err)) ||
        (rc = coning_model_csv_describe(x.csv, m->outputs, m->noutputs, err)))
      goto out;
    if (s->plots) {
      const double ns = o.dt_out > 0 ? o.t_end / o.dt_out + 2 : 1e6;
      x.cap = 40000;
      x.stride = ns > x.cap ? (size_t)ceil(ns / x.cap) : 1;
      if (!(x.buf = malloc(NB * x.cap * sizeof *x.buf))) {
        rc = coning_errf(err, CONING_ENOMEM, "out of memory");
        goto out;
      }
    }
  }
  if (job->series &&
      (rc = coning_timeseries_begin_model(job->series, m, p, err)))
    goto out;
  x.series = job->series;
  double y0[CONING_PL_NSTATE], y1[CONING_PL_NSTATE];
  if ((rc = m->init(p, y0, err))) goto out;
  coning_integ_stats st;
  coning_err ierr;
  coning_err_clear(&ierr);
  int irc = coning_integ_run(w, y0, sample, &x, y1, &st, &ierr);
  if (x.failed) irc = err->code, ierr = *err;
  const double d = 180.0 / M_PI;
  coning_summary_result(S, "epicycle_error", x.max_err * d, "deg",
                        "max |xi(integrated) - xi(closed form, exact roots)|");
  coning_summary_result(
      S, "epicycle_error_rel", x.max_err / x.max_yaw, "1",
      "the same relative to the largest yaw: the integration's precision");
  coning_summary_result(S, "yaw_max", x.max_yaw * d, "deg",
                        "largest total yaw in the run");
  coning_summary_result(S, "yaw_max_time", x.t_max_yaw, "s", NULL);
  coning_summary_result(S, "t_reached", st.t, "s", NULL);
  coning_summary_result(S, "integration_steps", (double)st.steps, "1", NULL);
  if (x.csv) {
    rc = coning_csv_commit(x.csv, err);
    x.csv = NULL;
  }
  if (!rc && x.buf && x.n > 1) {
    const size_t n = x.n;
    double *col = malloc(NB * n * sizeof *col);
    if (!col) {
      rc = coning_errf(err, CONING_ENOMEM, "out of memory");
      goto out;
    }
    for (size_t j = 0; j < NB; j++)
      for (size_t k = 0; k < n; k++)
        col[j * n + k] = x.buf[k * NB + j];
    double *T = col, *R = col + n, *U = col + 2 * n, *Y = col + 3 * n,
           *RC = col + 4 * n, *UC = col + 5 * n, *EN = col + 6 * n;
    double rx = p->rep_right * d, ry = -p->rep_down * d;
    coning_figure f;
    memset(&f, 0, sizeof f);
    char title[600];
    coning_plot_title(c->model->name, "epicycle at a frozen flight condition",
                      coning_deck_file(c->deck), title, sizeof title);
    f.title = title;
    f.npanels = 1, f.width = 900, f.height = 860;
    /* one slow-arm cycle: the rosette; the decay is in yaw.png */
    const double Ts = 2.0 * M_PI / fabs(p->omS_s);
    size_t ne = 0;
    while (ne < n && T[ne] <= Ts)
      ne++;
    char pt[160];
    snprintf(pt, sizeof pt,
             "yaw up against yaw right, the first slow-arm cycle (%.3g s), "
             "equal scales",
             Ts);
    f.panel[0] = (coning_panel){.title = pt,
                                .xlabel = "yaw right (deg)",
                                .ylabel = "yaw up (deg)",
                                .equal = 1};
    f.panel[0].series[0] =
        (coning_series){R, U, ne, "integrated", CONING_PLOT_COLOR(2)};
    f.panel[0].series[1] = (coning_series){
        RC, UC, ne, "closed form (exact roots)", 2 | CONING_PLOT_COLOR(3)};
    f.panel[0].series[2] =
        (coning_series){&rx, &ry, 1, "yaw of repose", 1 | CONING_PLOT_COLOR(1)};
    f.panel[0].nseries = 3;
    coning_plot_fit_legends(&f);
    rc = coning_plot_write(&f, job->out, "epicycle", err);
    if (!rc) {
      memset(&f, 0, sizeof f);
      coning_plot_title(c->model->name, "total yaw", coning_deck_file(c->deck),
                        title, sizeof title);
      f.title = title;
      f.npanels = 1;
      f.height = 420;
      f.panel[0] = (coning_panel){.title = "total yaw |xi| and its envelope",
                                  .xlabel = "t (s)",
                                  .ylabel = "yaw (deg)"};
      f.panel[0].series[0] =
          (coning_series){T, Y, n, "integrated", CONING_PLOT_COLOR(2)};
      f.panel[0].series[1] = (coning_series){T, EN, n,
                                             "|K_F| e^(lambda_F s) + |K_S| "
                                             "e^(lambda_S s) + |xi_R|",
                                             2 | CONING_PLOT_COLOR(3)};
      f.panel[0].nseries = 2;
      coning_plot_fit_legends(&f);
      rc = coning_plot_write(&f, job->out, "yaw", err);
    }
    free(col);
  }
  if (irc) {
    *err = ierr;
    rc = irc;
  }
out:
  coning_csv_discard(x.csv);
  free(x.buf);
  coning_integ_free(w);
  return rc;
}

/* ---- the boundaries by sweep ---- */
typedef struct {
  double p_neutral, p_required, p_gyro_exact, p_gyro;
  double T_exact[2], T_crit[2];
  int nT;
} bounds;

static int sweeps(coning_job *job, const pstab_settings *s,
                  const coning_projectile_params *p, bounds *b, coning_err *err)
{
  const coning_bal_groups *g = &p->gr;
  const size_t n = (size_t)s->n_sweep;
  const double Me = g->M + g->E, vd = p->vd;
  const double PtoP = (p->I_y / p->I_x) * vd; /* P -> p in rad/s */
  const double kT = g->kx2 * g->k;            /* T per unit C_Mpa */
  coning_summary *S = job->summary;
  int rc = CONING_OK;
  double *v = malloc(16 * n * sizeof *v);
  if (!v) return coning_errf(err, CONING_ENOMEM, "out of memory");
  double *PP = v, *GF = v + n, *GS = v + 2 * n, *MF = v + 3 * n,
         *MS = v + 4 * n, *TT = v + 5 * n, *HF = v + 6 * n, *HS = v + 7 * n,
         *NF = v + 8 * n, *NS = v + 9 * n, *X = v + 10 * n, *PR = v + 11 * n;
  b->p_neutral = b->p_required = b->p_gyro_exact = b->p_gyro = NAN;
  b->nT = 0;
  b->T_exact[0] = b->T_exact[1] = b->T_crit[0] = b->T_crit[1] = NAN;

  /* spin: criterion P^2 = 4 (M + E) S_g,req, exact: the crossing */
  const double P_req =
      Me > 0 && isfinite(p->Sg_req) ? sqrt(4.0 * Me * p->Sg_req) : NAN;
  const double Ptop = 3.0 * fmax(fabs(g->P), isfinite(P_req) ? P_req : 0.0);
  for (size_t i = 0; i < n; i++) {
    PP[i] = Ptop * (i + 1.0) / n;
    double re[2], im[2], phi[2], lam[2];
    coning_bal_roots(PP[i], g->M, g->H, g->T, g->E, re, im);
    coning_bal_mccoy(PP[i], g->M, g->H, g->T, phi, lam);
    GF[i] = re[0] * vd, GS[i] = re[1] * vd;
    MF[i] = lam[0] * vd, MS[i] = lam[1] * vd;
  }
  gfun gp = {g->P, g->M, g->H, g->T, g->E, 0};
  double cr[2];
  int nc = crossings(&gp, PP, n, cr);
  if (nc > 0) b->p_neutral = cr[nc - 1] * PtoP;
  b->p_required = P_req * PtoP;
  coning_summary_result(S, "p_required", b->p_required, "rad/s",
                        "spin for dynamic stability by the criterion: "
                        "P^2 = 4 (M + E)/(S_d(2 - S_d))");
  coning_summary_result(S, "p_neutral_exact", b->p_neutral, "rad/s",
                        "spin where the exact roots cross zero (sweep + "
                        "Brent)");
  coning_summary_result(S, "p_boundary_rel_diff",
                        b->p_neutral / b->p_required - 1.0, "1",
                        "exact crossing / criterion - 1");
  coning_summary_result(S, "twist_required",
                        2.0 * M_PI * p->V / (b->p_required * p->d_tw), "1",
                        "calibres per turn giving p_required at V");
  /* gyroscopic limit: S_g = 1 by the criterion; the roots at S_d = 1 */
  if (Me > 0) {
    b->p_gyro = sqrt(4.0 * Me) * PtoP;
    gfun g1 = {g->P, g->M, g->H, 0.5 * g->H, g->E, 0};
    const double P1 = sqrt(4.0 * Me);
    double x[64];
    for (int i = 0; i < 64; i++)
      x[i] = P1 * (0.5 + i / 63.0);
    double c1[2];
    if (g->H > 0 && crossings(&g1, x, 64, c1) > 0)
      b->p_gyro_exact = c1[0] * PtoP;
  }
  coning_summary_result(S, "p_gyro", b->p_gyro, "rad/s",
                        "gyroscopic limit S_g = 1: P^2 = 4 (M + E)");
  coning_summary_result(S, "p_gyro_exact", b->p_gyro_exact, "rad/s",
                        "crossing of the exact roots swept at S_d = 1");
  coning_summary_result(S, "p_gyro_rel_diff", b->p_gyro_exact / b->p_gyro - 1,
                        "1", NULL);
  /* Magnus: 1/S_g = S_d(2 - S_d) at the deck's spin: S_d = 1 -+ (1 -
   * 1/S_g)^1/2, T = S_d H/2 */
  const double Sge = p->Sg_eff;
  if (Sge > 1 && g->H > 0) {
    const double r = sqrt(1.0 - 1.0 / Sge);
    b->T_crit[0] = 0.5 * (1 - r) * g->H;
    b->T_crit[1] = 0.5 * (1 + r) * g->H;
    const double lo = b->T_crit[0] - 0.5 * g->H, hi = b->T_crit[1] + 0.5 * g->H;
    for (size_t i = 0; i < n; i++)
      TT[i] = lo + (hi - lo) * i / (n - 1.0);
    gfun gt = {g->P, g->M, g->H, g->T, g->E, 1};
    b->nT = crossings(&gt, TT, n, b->T_exact);
  } else {
    const double span = fmax(fabs(g->T), g->H > 0 ? g->H : fabs(g->T));
    for (size_t i = 0; i < n; i++)
      TT[i] = g->T - 2 * span + 4 * span * i / (n - 1.0);
  }
  for (size_t i = 0; i < n; i++) {
    double re[2], im[2], phi[2], lam[2];
    coning_bal_roots(g->P, g->M, g->H, TT[i], g->E, re, im);
    coning_bal_mccoy(g->P, g->M, g->H, TT[i], phi, lam);
    HF[i] = re[0] * vd, HS[i] = re[1] * vd;
    NF[i] = lam[0] * vd, NS[i] = lam[1] * vd;
    X[i] = (TT[i] - g->CLa_s) / kT; /* C_Mpa per pd/V */
  }
  const char *arm[2] = {"slow", "fast"};
  for (int j = 0; j < 2; j++) {
    char nm[64], doc[160];
    snprintf(nm, sizeof nm, "C_Mpa_neutral_%s", arm[j]);
    snprintf(doc, sizeof doc,
             "Magnus moment (per pd/V) where the %s arm is neutral: "
             "criterion",
             arm[j]);
    coning_summary_result(S, nm, (b->T_crit[j] - g->CLa_s) / kT, "1", doc);
    snprintf(nm, sizeof nm, "C_Mpa_neutral_%s_exact", arm[j]);
    coning_summary_result(S, nm,
                          j < b->nT ? (b->T_exact[j] - g->CLa_s) / kT : NAN,
                          "1", "the same from the exact roots (sweep)");
    snprintf(nm, sizeof nm, "T_boundary_rel_diff_%s", arm[j]);
    coning_summary_result(
        S, nm, j < b->nT ? b->T_exact[j] / b->T_crit[j] - 1.0 : NAN, "1", NULL);
  }

  if (job->out) {
    static const char *const n1[] = {
        "p",        "twist",          "S_g",           "margin", "growth_F",
        "growth_S", "growth_F_mccoy", "growth_S_mccoy"};
    static const char *const u1[] = {"rad/s", "1",   "1",   "1",
                                     "1/s",   "1/s", "1/s", "1/s"};
    static const char *const d1[] = {
        "spin rate p of the sweep point",
        "twist of the rifling that gives this spin at the velocity V "
        "(calibers per turn)",
        "gyroscopic stability factor S_g at this spin",
        "stability margin S_d (2 - S_d) - 1/S_g (> 0: stable)",
        "growth rate of the fast (nutation) arm, exact roots of the "
        "linear theory (> 0 grows)",
        "growth rate of the slow (precession) arm, exact roots",
        "growth rate of the fast arm by McCoy's formula",
        "growth rate of the slow arm by McCoy's formula"};
    coning_csv *csv;
    if ((rc =
             coning_csv_open(job->out, "spin_sweep.csv", 8, n1, u1, &csv, err)))
      goto out;
    if ((rc = coning_csv_describe(csv, d1, err))) {
      coning_csv_discard(csv);
      goto out;
    }
    for (size_t i = 0; i < n && !rc; i++) {
      const double pr = PP[i] * PtoP, sg = coning_bal_sg(PP[i], Me);
      double row[8] = {pr,    2.0 * M_PI * p->V / (pr * p->d_tw),
                       sg,    coning_bal_margin(sg, p->Sd),
                       GF[i], GS[i],
                       MF[i], MS[i]};
      rc = coning_csv_row(csv, row, err);
    }
    if (!rc)
      rc = coning_csv_commit(csv, err);
    else
      coning_csv_discard(csv);
    static const char *const n2[] = {"C_Mpa",          "S_d",
                                     "growth_F",       "growth_S",
                                     "growth_F_mccoy", "growth_S_mccoy"};
    static const char *const u2[] = {"1", "1", "1/s", "1/s", "1/s", "1/s"};
    static const char *const d2[] = {
        "Magnus moment coefficient C_Mpa of the sweep point (per pd/V)",
        "dynamic stability factor S_d at this C_Mpa",
        "growth rate of the fast (nutation) arm, exact roots (> 0 grows)",
        "growth rate of the slow (precession) arm, exact roots",
        "growth rate of the fast arm by McCoy's formula",
        "growth rate of the slow arm by McCoy's formula"};
    if (!rc &&
        !(rc = coning_csv_open(job->out, "magnus_sweep.csv", 6, n2, u2, &csv,
                               err)) &&
        (rc = coning_csv_describe(csv, d2, err)))
      coning_csv_discard(csv);
    else if (!rc) {
      for (size_t i = 0; i < n && !rc; i++) {
        double row[6] = {X[i], coning_bal_sd(g->H, TT[i]), HF[i], HS[i], NF[i],
                         NS[i]};
        rc = coning_csv_row(csv, row, err);
      }
      if (!rc)
        rc = coning_csv_commit(csv, err);
      else
        coning_csv_discard(csv);
    }
    if (!rc && s->plots) {
      /* exact - McCoy along the spin sweep and its predicted leading term */
      double *DL = v + 12 * n, *DLp = v + 13 * n, *DF = v + 14 * n,
             *DFp = v + 15 * n;
      for (size_t i = 0; i < n; i++) {
        PR[i] = PP[i] * PtoP;
        double re[2], im[2], ph[2], la[2], pp, pl;
        coning_bal_roots(PP[i], g->M, g->H, g->T, 0.0, re, im);
        coning_bal_mccoy(PP[i], g->M, g->H, g->T, ph, la);
        coning_bal_mccoy_error(PP[i], g->M, g->H, g->T, &pp, &pl);
        DL[i] = fabs(re[0] - la[0]) * vd, DLp[i] = fabs(pl) * vd;
        DF[i] = fabs(im[0] - ph[0]) * vd, DFp[i] = fabs(pp) * vd;
      }
      /* below the gyroscopic limit the exact rates are the static
       * divergence and the closed forms do not exist: from 0.9 p_gyro */
      const double x0 = isfinite(b->p_gyro) ? 0.9 * b->p_gyro : 0.0;
      double lo = INFINITY, hi = -INFINITY;
      for (size_t i = 0; i < n; i++) {
        if (isfinite(b->p_gyro) && !(PR[i] >= 1.02 * b->p_gyro)) continue;
        const double w[4] = {GF[i], GS[i], MF[i], MS[i]};
        for (int j = 0; j < 4; j++)
          if (isfinite(w[j])) lo = fmin(lo, w[j]), hi = fmax(hi, w[j]);
      }
      hi = fmax(hi, 0.0) + 0.15 * fabs(lo), lo -= 0.08 * fabs(lo);
      double zx[2], zy[2] = {0.0, 0.0};
      zx[0] = x0, zx[1] = PR[n - 1];
      double bp[1] = {b->p_neutral}, bz[1] = {0.0};
      coning_figure f;
      memset(&f, 0, sizeof f);
      char title[600];
      coning_plot_title(job->c->model->name,
                        "growth rates of the arms (> 0: the arm grows)",
                        coning_deck_file(job->c->deck), title, sizeof title);
      f.title = title;
      f.npanels = 3;
      f.height = 1000;
      f.panel[0] = (coning_panel){.title = "against spin (the deck's Magnus)",
                                  .xlabel = "p (rad/s)",
                                  .ylabel = "lambda (1/s)",
                                  .xmin = x0,
                                  .xmax = PR[n - 1],
                                  .ymin = lo,
                                  .ymax = hi};
      f.panel[0].series[0] = (coning_series){PR, GF, n, "fast arm, exact", 0};
      f.panel[0].series[1] = (coning_series){PR, GS, n, "slow arm, exact", 0};
      f.panel[0].series[2] = (coning_series){PR, MF, n, "fast arm, McCoy",
                                             2 | CONING_PLOT_COLOR(4)};
      f.panel[0].series[3] = (coning_series){PR, MS, n, "slow arm, McCoy",
                                             2 | CONING_PLOT_COLOR(5)};
      double dp[1] = {p->p0}, dg[1] = {fmax(p->lamF_s, p->lamS_s)};
      f.panel[0].series[4] =
          (coning_series){dp, dg, 1, "the deck", 1 | CONING_PLOT_COLOR(1)};
      f.panel[0].series[5] = (coning_series){bp, bz, 1, "neutral (exact roots)",
                                             1 | CONING_PLOT_COLOR(6)};
      f.panel[0].series[6] =
          (coning_series){zx, zy, 2, NULL, 2 | CONING_PLOT_COLOR(9)};
      f.panel[0].nseries = 7;
      f.panel[1] = (coning_panel){.title = "against the Magnus moment "
                                           "(the deck's spin)",
                                  .xlabel = "C_Mpa (per pd/V)",
                                  .ylabel = "lambda (1/s)"};
      f.panel[1].series[0] = (coning_series){X, HF, n, "fast arm, exact", 0};
      f.panel[1].series[1] = (coning_series){X, HS, n, "slow arm, exact", 0};
      f.panel[1].series[2] = (coning_series){X, NF, n, "fast arm, McCoy",
                                             2 | CONING_PLOT_COLOR(4)};
      f.panel[1].series[3] = (coning_series){X, NS, n, "slow arm, McCoy",
                                             2 | CONING_PLOT_COLOR(5)};
      double dc[1] = {p->c[CONING_AERO_CMPA]};
      f.panel[1].series[4] =
          (coning_series){dc, dg, 1, "the deck", 1 | CONING_PLOT_COLOR(1)};
      double bc[2], bcz[2] = {0.0, 0.0};
      for (int j = 0; j < b->nT; j++)
        bc[j] = (b->T_exact[j] - g->CLa_s) / kT;
      f.panel[1].series[5] =
          (coning_series){bc, bcz, (size_t)b->nT, "neutral (exact roots)",
                          1 | CONING_PLOT_COLOR(6)};
      f.panel[1].nseries = 6;
      f.panel[2] = (coning_panel){
          .title = "exact - McCoy: third order in lambda, second in phi'",
          .xlabel = "p (rad/s)",
          .ylabel = "|difference| (1/s, rad/s)",
          .logy = 1,
          .xmin = x0,
          .xmax = PR[n - 1]};
      f.panel[2].series[0] =
          (coning_series){PR, DF, n, "fast-arm frequency", 0};
      f.panel[2].series[1] = (coning_series){PR, DL, n, "fast-arm damping", 0};
      f.panel[2].series[2] = (coning_series){
          PR, DFp, n, "leading term, frequency", 2 | CONING_PLOT_COLOR(4)};
      f.panel[2].series[3] = (coning_series){
          PR, DLp, n, "leading term, damping", 2 | CONING_PLOT_COLOR(5)};
      f.panel[2].nseries = 4;
      coning_plot_fit_legends(&f);
      rc = coning_plot_write(&f, job->out, "growth", err);
    }
  }
out:
  free(v);
  return rc;
}

static int diagram(coning_job *job, const coning_projectile_params *p,
                   const bounds *b, coning_err *err)
{
  enum { NP = 201, NS = 64 };
  double px[NP], py[NP], sx[NS], sy[NS], mx[NS], my[NS];
  for (int i = 0; i < NP; i++) {
    px[i] = 2.0 * i / (NP - 1.0);
    py[i] = px[i] * (2.0 - px[i]);
  }
  const double isg = 1.0 / p->Sg_eff;
  const double ymax = fmax(1.15, 1.1 * isg);
  /* the spin sweep: S_d fixed, 1/S_g from 0 to the top; the Magnus sweep:
   * 1/S_g fixed, S_d across */
  double xlo = fmin(-0.25, p->Sd - 0.3), xhi = fmax(2.25, p->Sd + 0.3);
  for (int i = 0; i < NS; i++) {
    sx[i] = p->Sd, sy[i] = ymax * i / (NS - 1.0);
    mx[i] = xlo + (xhi - xlo) * i / (NS - 1.0), my[i] = isg;
  }
  double bx[3], by[3];
  int nb = 0;
  if (isfinite(b->p_neutral)) {
    const double P = b->p_neutral / ((p->I_y / p->I_x) * p->vd);
    bx[nb] = p->Sd, by[nb++] = 4.0 * (p->gr.M + p->gr.E) / (P * P);
  }
  for (int j = 0; j < b->nT; j++)
    bx[nb] = 2.0 * b->T_exact[j] / p->gr.H, by[nb++] = isg;
  double dx = p->Sd, dy = isg;
  coning_figure f;
  memset(&f, 0, sizeof f);
  char title[600];
  coning_plot_title(job->c->model->name, "stability diagram",
                    coning_deck_file(job->c->deck), title, sizeof title);
  f.title = title;
  f.npanels = 1, f.width = 1000, f.height = 760;
  f.panel[0] = (coning_panel){
      .title =
          "stable below the parabola, with H > 0; above it the slow (S_d < 1) "
          "or fast arm grows",
      .xlabel = "dynamic stability factor S_d",
      .ylabel = "1/S_g (gyroscopic)",
      .xmin = xlo,
      .xmax = xhi,
      .ymin = fmin(-0.05, 1.1 * isg),
      .ymax = ymax};
  f.panel[0].series[0] =
      (coning_series){px, py, NP, "stable region", CONING_PLOT_FILL};
  f.panel[0].series[1] =
      (coning_series){px, py, NP, "1/S_g = S_d(2 - S_d)", CONING_PLOT_COLOR(1)};
  f.panel[0].series[2] =
      (coning_series){sx, sy, NS, "spin sweep", 2 | CONING_PLOT_COLOR(2)};
  f.panel[0].series[3] =
      (coning_series){mx, my, NS, "Magnus sweep", 2 | CONING_PLOT_COLOR(5)};
  f.panel[0].series[4] = (coning_series){
      bx, by, (size_t)nb, "neutral, exact roots", 1 | CONING_PLOT_COLOR(6)};
  f.panel[0].series[5] =
      (coning_series){&dx, &dy, 1, "the deck", 1 | CONING_PLOT_COLOR(3)};
  f.panel[0].nseries = 6;
  return coning_plot_write(&f, job->out, "stability", err);
}

static int pstab_run(coning_job *job, coning_err *err)
{
  const coning_case *c = job->c;
  const pstab_settings *s = c->s;
  const coning_projectile_params *p = c->p;
  const coning_bal_groups *g = &p->gr;
  coning_summary *S = job->summary;
  int rc;
  const double vd = p->vd;

  /* ---- the groups and the factors ---- */
  coning_summary_result(S, "mach", p->mach, "1", NULL);
  coning_summary_result(S, "p", p->p0, "rad/s", "spin");
  coning_summary_result(S, "pdV", g->pdV, "1", "p d/V");
  coning_summary_result(S, "P", g->P, "1", "(I_x/I_y) p d/V, per calibre");
  coning_summary_result(S, "M", g->M, "1", "k_t^-2 C_Ma*");
  coning_summary_result(S, "H", g->H, "1",
                        "C_La* - C_D* - k_t^-2 (C_Mq* + C_Mad*)");
  coning_summary_result(S, "T", g->T, "1", "C_La* + k_a^-2 C_Mpa*");
  coning_summary_result(S, "G", g->G, "1", "g d cos(theta)/V^2");
  coning_summary_result(S, "E", g->E, "1", "second-order stiffness");
  coning_summary_result(S, "CD_star", g->CD_s, "1", "drag in H: -C_D*");
  coning_summary_result(S, "S_g", p->Sg, "1", "P^2/(4M)");
  coning_summary_result(S, "S_g_eff", p->Sg_eff, "1", "P^2/(4(M + E))");
  coning_summary_result(S, "S_d", p->Sd, "1", "2T/H");
  coning_summary_result(S, "S_g_required", p->Sg_req, "1", "1/(S_d(2 - S_d))");
  coning_summary_result(S, "margin", p->margin, "1",
                        "S_d(2 - S_d) - 1/S_g_eff");
  coning_summary_result(S, "spin_decay", g->spin_decay * vd, "1/s",
                        "p-dot/p = k_a^-2 C_lp* V/d");
  coning_summary_result(S, "speed_decay", g->speed_decay * vd, "1/s",
                        "V-dot/V = -C_D* V/d (flat fire)");

  /* ---- exact roots and McCoy's closed forms ---- */
  coning_summary_result(S, "lambda_F", p->sF_re, "1",
                        "fast arm, exact, per calibre");
  coning_summary_result(S, "lambda_S", p->sS_re, "1", "slow arm, exact");
  coning_summary_result(S, "phi_F", p->sF_im, "1", "rad/calibre, exact");
  coning_summary_result(S, "phi_S", p->sS_im, "1", "rad/calibre, exact");
  coning_summary_result(S, "lambda_F_mccoy", p->mF_lam, "1",
                        "McCoy's first-order closed form");
  coning_summary_result(S, "lambda_S_mccoy", p->mS_lam, "1", NULL);
  coning_summary_result(S, "phi_F_mccoy", p->mF_phi, "1", NULL);
  coning_summary_result(S, "phi_S_mccoy", p->mS_phi, "1", NULL);
  coning_summary_result(S, "lambda_F_per_s", p->lamF_s, "1/s", "exact");
  coning_summary_result(S, "lambda_S_per_s", p->lamS_s, "1/s", "exact");
  coning_summary_result(S, "omega_F", p->omF_s, "rad/s", "exact");
  coning_summary_result(S, "omega_S", p->omS_s, "rad/s", "exact");
  coning_summary_result(S, "lambda_F_mccoy_per_s", p->mF_lam * vd, "1/s", NULL);
  coning_summary_result(S, "lambda_S_mccoy_per_s", p->mS_lam * vd, "1/s", NULL);
  coning_summary_result(S, "omega_F_mccoy", p->mF_phi * vd, "rad/s", NULL);
  coning_summary_result(S, "omega_S_mccoy", p->mS_phi * vd, "rad/s", NULL);
  const double dl = p->sF_re - p->mF_lam, dp = p->sF_im - p->mF_phi;
  coning_summary_result(S, "lambda_F_exact_minus_mccoy", dl, "1",
                        "= -(lambda_S difference); third order in H, T");
  coning_summary_result(S, "phi_F_exact_minus_mccoy", dp, "1",
                        "= -(phi_S difference); second order in H, T");
  coning_summary_result(S, "lambda_F_diff_predicted", p->d_lam, "1",
                        "P X H^2/(4D^3) - P^3 X^3/(4D^5), X = 2T - H");
  coning_summary_result(S, "phi_F_diff_predicted", p->d_phi, "1",
                        "-H^2/(4D) + P^2 X^2/(4D^3)");
  coning_summary_result(S, "lambda_sum_check",
                        (p->sF_re + p->sS_re + g->H) / g->H, "1",
                        "(lambda_F + lambda_S + H)/H: exact 0");
  /* ---- second method: LAPACK eigenvalues of the real 4 x 4 system ---- */
  {
    double a[16], wr[4], wi[4];
    coning_bal_matrix(g, a);
    if ((rc = coning_eig(4, a, wr, wi, NULL, err))) return rc;
    const double rr[2] = {p->sF_re, p->sS_re}, ri[2] = {p->sF_im, p->sS_im};
    double worst = 0;
    for (int j = 0; j < 2; j++) {
      double best = INFINITY;
      for (int k = 0; k < 4; k++)
        best = fmin(best, hypot(wr[k] - rr[j], wi[k] - ri[j]));
      worst = fmax(worst, best / hypot(rr[j], ri[j]));
    }
    coning_summary_result(S, "eig_vs_roots", worst, "1",
                          "max |LAPACK eigenvalue - root|/|root|");
  }
  /* ---- the yaw of repose ---- */
  const double d = 180.0 / M_PI;
  coning_summary_result(S, "repose_right", p->rep_right * d, "deg",
                        "particular solution, right of the trajectory");
  coning_summary_result(S, "repose_up", -p->rep_down * d, "deg",
                        "above the trajectory");
  coning_summary_result(S, "repose_classical", p->rep_classic * d, "deg",
                        "P G/M = 2 I_x p g cos(theta)/(rho S d V^3 C_Ma)");
  /* first maximum yaw of a muzzle yaw rate: 2 |xi'_0|/(P (1 - 1/S_g)^1/2) */
  const double dxi = hypot(p->dxi0_re, p->dxi0_im);
  coning_summary_result(
      S, "first_max_yaw_estimate",
      p->Sg_eff > 1 ? 2.0 * dxi / (g->P * sqrt(1.0 - 1.0 / p->Sg_eff)) * d
                    : NAN,
      "deg", "2 |xi'_0|/(phi'_F - phi'_S) (McCoy)");

  /* ---- verdict ---- */
  char v[512];
  if (p->Sg_eff > 0 && p->Sg_eff <= 1.0)
    snprintf(v, sizeof v,
             "gyroscopically unstable: S_g = %.4g <= 1 (spin %.4g rad/s, "
             "needs %.4g rad/s); exact growth %.4g 1/s",
             p->Sg_eff, p->p0, sqrt(4 * (g->M + g->E)) * p->I_y / p->I_x * vd,
             fmax(p->lamF_s, p->lamS_s));
  else if (p->stable)
    snprintf(v, sizeof v,
             "stable: S_g = %.4g, S_d = %.4g, 1/S_g = %.4g < S_d(2 - S_d) = "
             "%.4g; both arms damped (%.4g, %.4g 1/s)",
             p->Sg, p->Sd, 1 / p->Sg_eff, p->Sd * (2 - p->Sd), p->lamF_s,
             p->lamS_s);
  else
    snprintf(v, sizeof v,
             "dynamically unstable: the %s arm grows at %.4g 1/s; S_g = %.4g, "
             "S_d = %.4g%s",
             p->lamF_s > p->lamS_s ? "fast" : "slow",
             fmax(p->lamF_s, p->lamS_s), p->Sg, p->Sd,
             p->Sd <= 0 || p->Sd >= 2 ? " (outside 0 < S_d < 2: no spin "
                                        "stabilises it)"
             : g->H <= 0              ? " (H <= 0)"
                                      : "");
  coning_summary_result_text(S, "verdict", v);
  coning_summary_result(S, "stable", p->stable ? 1.0 : 0.0, "1",
                        "1: both exact roots damped");

  bounds b;
  if ((rc = sweeps(job, s, p, &b, err))) return rc;
  if (job->out && s->plots && (rc = diagram(job, p, &b, err))) return rc;
  if (s->simulate && (rc = simulate(job, s, err))) return rc;
  return CONING_OK;
}

const coning_analysis coning_analysis_projectile_stability = {
    .name = "projectile_stability",
    .cite = "McCoy, Modern Exterior Ballistics ch. 10",
    .doc = "linear theory of a spinning projectile: S_g, S_d, exact arms "
           "beside McCoy's, boundaries by sweep, yaw of repose, epicycle",
    .settings = settings,
    .nsettings = CONING_COUNT(settings),
    .settings_size = sizeof(pstab_settings),
    .models = "projectile_linear",
    .check = NULL,
    .run = pstab_run,
};
