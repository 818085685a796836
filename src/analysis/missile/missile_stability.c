/* src/analysis/missile/missile_stability.c -- dynamic stability of a spinning
 * missile from seed 003's linear theory, Eqs. (35)-(48).
 *
 * For the deck's vehicle: precession rates (36) and (37), precession-centre
 * distance (38), total angle of attack (40), nu, nu_m, sigma (42)-(46), the
 * damping exponents lambda_+- (45) beside the exact roots of the linear
 * system and the LAPACK eigenvalues of its matrix, and the verdict (both
 * growth exponents -lambda negative). Thresholds: the Magnus rate C_npa*
 * that makes each mode neutral at the deck's roll rate (closed form from
 * Eq. 45, which is linear in C_npa*), the roll rate above which the motion
 * is unstable (first zero of min lambda(p), Brent, for Eq. 45 and for the
 * exact roots), and the gyroscopic limit S_g = 1 of a statically unstable
 * shell. Files: exponents.csv/.png (exponents against roll rate and against
 * the Magnus rate), timeseries.csv from integrating missile_linear with the
 * deck's initial state, epicycle.png (alpha against beta: integration and
 * the paper's Eq. 48) and histories.png (Theta and the Eq. 47 envelopes). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_roots.h>
#include "coning/analysis.h"
#include "coning/history.h"
#include "coning/coning_sc.h"
#include "coning/linalg.h"
#include "coning/missile.h"
#include "coning/plot.h"
#include "coning/limits.h"
#include "coning/timeseries.h"

typedef struct {
  coning_run_settings run;
  int plots;
  double p_min, p_max; /* roll-rate sweep, rad/s (p_max NAN: automatic) */
  int n_sweep;
  int simulate;
} stab_settings;

static const coning_param settings[] = {
    CONING_RUN_PARAMS(stab_settings, run),
    CONING_PARAM_BOOL(CONING_SEC_SETTINGS, stab_settings, plots, "plots", 1,
                      "write PNG and SVG plots"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, stab_settings, p_min, "p_min",
                      "rad/s", 0.0, -INFINITY, INFINITY, 0,
                      "roll-rate sweep start"),
    CONING_PARAM_REAL(
        CONING_SEC_SETTINGS, stab_settings, p_max, "p_max", "rad/s", NAN,
        -INFINITY, INFINITY, CONING_F_DERIVED_OK,
        "roll-rate sweep end (default: 3 x the larger of p, the Magnus "
        "threshold and omega)"),
    CONING_PARAM_INT(CONING_SEC_SETTINGS, stab_settings, n_sweep, "n_sweep",
                     401, 3, 1000000, "points in each sweep"),
    CONING_PARAM_BOOL(CONING_SEC_SETTINGS, stab_settings, simulate, "simulate",
                      1,
                      "integrate the epicycle from the deck's initial state"),
};

/* min(lambda_+, lambda_-) at roll rate pr: Eq. (45) (exact = 0) or
 * -max Re s (exact = 1). NAN where Omega^2 <= 0 for Eq. (45). */
typedef struct {
  const coning_missile_params *p;
  int exact;
} lam_ctx;

static double lam_min(double pr, void *vc)
{
  const lam_ctx *c = vc;
  double lp, lm, sr[2];
  coning_missile_exponents(c->p, pr, c->p->Cnpa_s, &lp, &lm, sr, NULL);
  if (c->exact) return -fmax(sr[0], sr[1]);
  return fmin(lp, lm);
}

/* First sign change of min lambda on the grid, refined by Brent. */
static double threshold(const coning_missile_params *p, int exact,
                        const double *grid, size_t n)
{
  lam_ctx c = {p, exact};
  double prev = NAN, xprev = NAN;
  for (size_t i = 0; i < n; i++) {
    double f = lam_min(grid[i], &c);
    if (isfinite(prev) && isfinite(f) && (prev > 0.0) != (f > 0.0)) {
      gsl_function F = {lam_min, &c};
      gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
      if (!s) return NAN;
      double lo = fmin(xprev, grid[i]), hi = fmax(xprev, grid[i]), r = NAN;
      int st = gsl_root_fsolver_set(s, &F, lo, hi);
      for (int it = 0; st == GSL_SUCCESS && it < 200; it++) {
        if ((st = gsl_root_fsolver_iterate(s))) break;
        lo = gsl_root_fsolver_x_lower(s), hi = gsl_root_fsolver_x_upper(s);
        st = gsl_root_test_interval(lo, hi, 0.0, 1e-12);
        if (st == GSL_SUCCESS) {
          r = gsl_root_fsolver_root(s);
          break;
        }
        st = GSL_SUCCESS;
      }
      gsl_root_fsolver_free(s);
      return r;
    }
    prev = f, xprev = grid[i];
  }
  return NAN;
}

typedef struct {
  const coning_missile_params *p;
  coning_csv *csv;
  coning_err *err;
  double out[7], row[10];
  coning_history *h; /* t, alpha, beta, Theta, alpha48, beta48, envelope */
  double err_exact, err_48, theta_max;
  int failed;
  void *ws;                  /* the integrator's model workspace */
  coning_timeseries *series; /* job->series: t and every output, SI */
} sim_ctx;

enum { NB = 7 };
/* timeseries.csv: t and the model's first 7 outputs */
#define NCSV(m) ((m)->noutputs < 7 ? (m)->noutputs : 7)

static int sample(double t, const double y[], size_t dim, void *vc)
{
  sim_ctx *x = vc;
  (void)dim;
  const coning_missile_params *p = x->p;
  coning_model_missile_linear.output(t, y, p, x->ws, x->out);
  double b48, a48;
  coning_missile_epicycle(p, 0, t, &b48, &a48);
  double e = hypot(x->out[0] - x->out[5], x->out[1] - x->out[6]);
  if (e > x->err_exact) x->err_exact = e;
  e = hypot(x->out[0] - a48, x->out[1] - b48);
  if (isfinite(e) && e > x->err_48) x->err_48 = e;
  if (x->out[2] > x->theta_max) x->theta_max = x->out[2];
  /* Eq. (47): |K_+| e^{-lambda_+ t} + |K_-| e^{-lambda_- t} bounds Theta */
  const double env = hypot(p->Kp_re[0], p->Kp_im[0]) * exp(-p->lambda_p * t) +
                     hypot(p->Kp_re[1], p->Kp_im[1]) * exp(-p->lambda_m * t);
  if (x->series &&
      coning_timeseries_append_t(
          x->series, t, x->out, coning_model_missile_linear.noutputs, x->err)) {
    x->failed = 1;
    return -1;
  }
  if (x->csv) {
    const coning_model *m = &coning_model_missile_linear;
    if (coning_model_csv_row(x->csv, m, NCSV(m), t, x->out, x->row, x->err)) {
      x->failed = 1;
      return -1;
    }
  }
  if (x->h) {
    const double d = 180.0 / M_PI;
    const double r[NB] = {t,       x->out[0] * d, x->out[1] * d, x->out[2] * d,
                          a48 * d, b48 * d,       env * d};
    coning_history_add(x->h, r);
  }
  return 0;
}

static int simulate(coning_job *job, const stab_settings *s, coning_err *err)
{
  const coning_case *c = job->c;
  const coning_model *m = c->model;
  coning_missile_params *p = c->p;
  coning_integ_opts o;
  coning_run_settings_opts(&s->run, &o);
  sim_ctx x;
  memset(&x, 0, sizeof x);
  x.p = p, x.err = err;
  int rc = CONING_OK;
  coning_integ *w = coning_integ_alloc(m, p, &o, err);
  if (!w) return err->code;
  x.ws = coning_integ_ws(w);
  if (job->out) {
    if ((rc = coning_model_csv_open(job->out, "timeseries.csv", m, NCSV(m),
                                    &x.csv, err)))
      goto out;
    if (s->plots) {
      double ns = s->run.dt_out > 0 ? s->run.t_end / s->run.dt_out + 2 : 1e6;
      if (!(x.h = coning_history_alloc(NB, 20000, ns))) {
        rc = coning_errf(err, CONING_ENOMEM, "out of memory");
        goto out;
      }
    }
  }
  if (job->series && (rc = coning_timeseries_begin_model(
                          job->series, &coning_model_missile_linear, p, err)))
    goto out;
  x.series = job->series;
  double y0[CONING_MSL_NSTATE], y1[CONING_MSL_NSTATE];
  if ((rc = m->init(p, y0, err))) goto out;
  coning_integ_stats st;
  coning_err ierr;
  coning_err_clear(&ierr);
  int irc = coning_integ_run(w, y0, sample, &x, y1, &st, &ierr);
  if (x.failed) irc = err->code, ierr = *err;
  coning_summary *S = job->summary;
  coning_summary_result(S, "epicycle_error_exact", x.err_exact * 180 / M_PI,
                        "deg",
                        "max |xi(integrated) - xi(closed form, exact roots)|");
  coning_summary_result(S, "epicycle_error_eq48", x.err_48 * 180 / M_PI, "deg",
                        "max |xi(integrated) - xi(Eq. 48 with Eqs. 36, 45)|");
  coning_summary_result(S, "Theta_max", x.theta_max * 180 / M_PI, "deg",
                        "largest total angle of attack in the run");
  coning_summary_result(S, "t_reached", st.t, "s", NULL);
  if (x.csv) {
    rc = coning_csv_end(x.csv, rc, err);
    x.csv = NULL;
  }
  if (!rc && x.h && coning_history_n(x.h) > 1) {
    double *cols = coning_history_columns(x.h, NULL);
    if (!cols) {
      rc = coning_errf(err, CONING_ENOMEM, "out of memory");
      goto out;
    }
    const size_t n = coning_history_n(x.h);
    double *T = cols, *A = cols + n, *B = cols + 2 * n, *TH = cols + 3 * n,
           *A48 = cols + 4 * n, *B48 = cols + 5 * n, *ENV = cols + 6 * n;
    coning_figure f;
    memset(&f, 0, sizeof f);
    f.title = "epicycle in the complex angle of attack xi = beta + i alpha";
    f.npanels = 1, f.width = 900, f.height = 900;
    f.panel[0] = (coning_panel){.title = "alpha against beta",
                                .xlabel = "beta (deg)",
                                .ylabel = "alpha (deg)"};
    f.panel[0].series[0] =
        (coning_series){B, A, n, "integrated (missile_linear)", 0};
    int n48 = isfinite(p->lambda_p);
    if (n48)
      f.panel[0].series[1] =
          (coning_series){B48, A48, n, "Eq. (48) with (36), (45)", 2};
    f.panel[0].nseries = 1 + n48;
    coning_plot_fit_legends(&f);
    rc = coning_plot_write(&f, job->out, "epicycle", err);
    if (!rc) {
      memset(&f, 0, sizeof f);
      f.title = "angle-of-attack history: integration and Eq. (47)";
      f.npanels = 2;
      f.panel[0] = (coning_panel){.title = "total angle of attack",
                                  .xlabel = "t (s)",
                                  .ylabel = "Theta (deg)"};
      f.panel[0].series[0] = (coning_series){T, TH, n, "integrated", 0};
      if (n48)
        f.panel[0].series[1] =
            (coning_series){T, ENV, n, "Eq. (47): sum |K| exp(-lambda t)", 2};
      f.panel[0].nseries = 1 + n48;
      f.panel[1] = (coning_panel){.title = "alpha and beta",
                                  .xlabel = "t (s)",
                                  .ylabel = "angle (deg)"};
      f.panel[1].series[0] = (coning_series){T, A, n, "alpha", 0};
      f.panel[1].series[1] = (coning_series){T, B, n, "beta", 2};
      f.panel[1].nseries = 2;
      coning_plot_fit_legends(&f);
      rc = coning_plot_write(&f, job->out, "histories", err);
    }
    free(cols);
  }
  if (irc) {
    *err = ierr;
    rc = irc;
  }
out:
  coning_csv_discard(x.csv);
  coning_history_free(x.h);
  coning_integ_free(w);
  return rc;
}

static int sweeps(coning_job *job, const stab_settings *s,
                  const coning_missile_params *p, coning_err *err)
{
  const size_t n = (size_t)s->n_sweep;
  coning_summary *S = job->summary;
  int rc = CONING_OK;
  double *v = malloc(14 * n * sizeof *v);
  if (!v) return coning_errf(err, CONING_ENOMEM, "out of memory");
  double *P = v, *LP = v + n, *LM = v + 2 * n, *GP = v + 3 * n, *GM = v + 4 * n,
         *XP = v + 5 * n, *XM = v + 6 * n;
  double *CN = v + 7 * n, *MLP = v + 8 * n, *MLM = v + 9 * n, *MXP = v + 10 * n,
         *MXM = v + 11 * n, *grid = v + 12 * n;

  /* ---- thresholds ---- */
  const double pr = p->p;
  double cn_p = NAN, cn_m = NAN;
  if (isfinite(p->Omega) && pr != 0.0) {
    /* Eq. (45) with sigma = nu p_r - (mu C_La* + C_npa*) p, linear in
     * C_npa*: lambda_+ = 0 and lambda_- = 0 */
    const double base = p->nu * p->p_r - p->mu * p->CLa_s * pr;
    cn_p = (p->nu * p->Omega + base) / pr;
    cn_m = (base - p->nu * p->Omega) / pr;
  }
  coning_summary_result(S, "Cnpa_star_neutral_plus", cn_p, "1/s",
                        "C_npa* making the + mode neutral at p (Eq. 45)");
  coning_summary_result(S, "Cnpa_star_neutral_minus", cn_m, "1/s",
                        "C_npa* making the - mode neutral at p (Eq. 45)");
  if (!isnan(p->C_npa)) {
    const double kd = p->q_eff * p->S_eff * p->d * p->d / (2.0 * p->I * p->u);
    coning_summary_result(S, "C_npa_neutral_plus", cn_p / kd, "1",
                          "Magnus coefficient making the + mode neutral");
    coning_summary_result(S, "C_npa_neutral_minus", cn_m / kd, "1",
                          "Magnus coefficient making the - mode neutral");
  } else { /* derivative input: C_npa* = M_pa / I */
    coning_summary_result(S, "M_pa_neutral_plus", cn_p * p->I, "N m s",
                          "Magnus derivative making the + mode neutral");
    coning_summary_result(S, "M_pa_neutral_minus", cn_m * p->I, "N m s",
                          "Magnus derivative making the - mode neutral");
  }
  double p_gyro = p->omega2 < 0.0 ? 2.0 * sqrt(-p->omega2) / p->mu : 0.0;
  coning_summary_result(S, "p_gyro", p->omega2 < 0.0 ? p_gyro : NAN, "rad/s",
                        "gyroscopic-stability limit S_g = 1 (omega^2 < 0)");
  double pmin = s->p_min, pmax = s->p_max;
  if (isnan(pmax)) {
    /* scan wide once for the threshold, then size the plot */
    double top =
        50.0 * fmax(fabs(pr), fmax(isfinite(p->omega) ? p->omega : 0, p_gyro));
    for (size_t i = 0; i < n; i++)
      grid[i] = pmin + (top - pmin) * i / (n - 1.0);
    double th = threshold(p, 0, grid, n);
    pmax = 3.0 * fmax(fabs(pr), isfinite(th) ? th : 0.0);
    if (isfinite(p->omega)) pmax = fmax(pmax, 3.0 * p->omega);
    if (p_gyro > 0) pmax = fmax(pmax, 3.0 * p_gyro);
  }
  if (!(pmax > pmin)) {
    free(v);
    return coning_errf(err, CONING_EINPUT,
                       "run: p_max: expected a roll rate above p_min = %g "
                       "rad/s, got %g",
                       pmin, pmax);
  }
  for (size_t i = 0; i < n; i++)
    P[i] = pmin + (pmax - pmin) * i / (n - 1.0);
  double pm45 = threshold(p, 0, P, n), pmx = threshold(p, 1, P, n);
  coning_summary_result(S, "p_unstable_eq45", pm45, "rad/s",
                        "roll rate where min lambda_+- of Eq. (45) crosses 0");
  coning_summary_result(S, "p_unstable_exact", pmx, "rad/s",
                        "roll rate where the exact exponents cross 0");
  if (isnan(pmx)) {
    lam_ctx lc = {p, 1};
    double l0 = lam_min(P[0], &lc), l1 = lam_min(P[n - 1], &lc);
    coning_summary_result_text(
        S, "p_unstable_note",
        l0 > 0.0 && l1 > 0.0     ? "stable over the whole roll-rate sweep"
        : l0 <= 0.0 && l1 <= 0.0 ? "unstable over the whole roll-rate sweep"
                                 : "no sign change found on the sweep grid");
  }

  for (size_t i = 0; i < n; i++) {
    double sr[2], si[2];
    coning_missile_exponents(p, P[i], p->Cnpa_s, &LP[i], &LM[i], sr, si);
    GP[i] = -LP[i], GM[i] = -LM[i]; /* growth exponents of Eqs. 47-48 */
    XP[i] = sr[0], XM[i] = sr[1];
  }
  /* the Magnus-rate sweep at the deck's roll rate */
  double cmax = fmax(fabs(p->Cnpa_s), fmax(fabs(cn_p), fabs(cn_m)));
  if (!isfinite(cmax) || cmax == 0.0) cmax = fmax(fabs(p->Cnpa_s), 1.0);
  cmax *= 1.5;
  for (size_t i = 0; i < n; i++) {
    CN[i] = -cmax + 2.0 * cmax * i / (n - 1.0);
    double sr[2], lp, lm;
    coning_missile_exponents(p, pr, CN[i], &lp, &lm, sr, NULL);
    MLP[i] = -lp, MLM[i] = -lm, MXP[i] = sr[0], MXM[i] = sr[1];
  }
  if (job->out) {
    static const char *const names[] = {"p",
                                        "growth_plus_eq45",
                                        "growth_minus_eq45",
                                        "growth_plus_exact",
                                        "growth_minus_exact",
                                        "lambda_plus",
                                        "lambda_minus"};
    static const char *const units[] = {"rad/s", "1/s", "1/s", "1/s",
                                        "1/s",   "1/s", "1/s"};
    coning_csv *csv;
    if ((rc = coning_csv_open(job->out, "exponents.csv", 7, names, units, &csv,
                              err)))
      goto out;
    for (size_t i = 0; i < n && !rc; i++) {
      double row[7] = {P[i], GP[i], GM[i], XP[i], XM[i], LP[i], LM[i]};
      rc = coning_csv_row(csv, row, err);
    }
    rc = coning_csv_end(csv, rc, err);
    static const char *const n2[] = {"Cnpa_star", "growth_plus_eq45",
                                     "growth_minus_eq45", "growth_plus_exact",
                                     "growth_minus_exact"};
    static const char *const u2[] = {"1/s", "1/s", "1/s", "1/s", "1/s"};
    if (!rc && !(rc = coning_csv_open(job->out, "exponents_magnus.csv", 5, n2,
                                      u2, &csv, err))) {
      for (size_t i = 0; i < n && !rc; i++) {
        double row[5] = {CN[i], MLP[i], MLM[i], MXP[i], MXM[i]};
        rc = coning_csv_row(csv, row, err);
      }
      rc = coning_csv_end(csv, rc, err);
    }
    if (!rc && s->plots) {
      coning_figure f;
      memset(&f, 0, sizeof f);
      f.title = "growth exponents -lambda (Eqs. 45, 47): < 0 damped";
      f.npanels = 2;
      f.panel[0] = (coning_panel){.title = "against roll rate (deck Magnus)",
                                  .xlabel = "p (rad/s)",
                                  .ylabel = "growth exponent (1/s)"};
      f.panel[0].series[0] = (coning_series){P, GP, n, "+ mode, Eq. (45)", 0};
      f.panel[0].series[1] = (coning_series){P, GM, n, "- mode, Eq. (45)", 0};
      f.panel[0].series[2] = (coning_series){P, XP, n, "+ mode, exact", 2};
      f.panel[0].series[3] = (coning_series){P, XM, n, "- mode, exact", 2};
      f.panel[0].nseries = 4;
      f.panel[1] =
          (coning_panel){.title = "against Magnus rate C_npa* (deck p)",
                         .xlabel = "C_npa* (1/s)",
                         .ylabel = "growth exponent (1/s)"};
      f.panel[1].series[0] = (coning_series){CN, MLP, n, "+ mode, Eq. (45)", 0};
      f.panel[1].series[1] = (coning_series){CN, MLM, n, "- mode, Eq. (45)", 0};
      f.panel[1].series[2] = (coning_series){CN, MXP, n, "+ mode, exact", 2};
      f.panel[1].series[3] = (coning_series){CN, MXM, n, "- mode, exact", 2};
      f.panel[1].nseries = 4;
      /* the deck's case on both panels */
      double dk_p[2] = {pr, pr}, dk_c[2] = {p->Cnpa_s, p->Cnpa_s};
      double dk_g[2] = {p->s_re[0], p->s_re[1]};
      f.panel[0].series[4] =
          (coning_series){dk_p, dk_g, 2, "deck case (exact)", 1};
      f.panel[1].series[4] =
          (coning_series){dk_c, dk_g, 2, "deck case (exact)", 1};
      f.panel[0].nseries = f.panel[1].nseries = 5;
      /* a statically unstable shell: below the gyroscopic limit the exact
       * exponents are the static divergence (tens of 1/s) and Eq. (45)
       * does not exist; scale the roll-rate panel to the curves above
       * 1.2 p_gyro (the rest is clipped), where the Magnus question is */
      if (p_gyro > 0.0) {
        double lo = INFINITY, hi = -INFINITY;
        for (size_t i = 0; i < n; i++) {
          if (!(P[i] >= 1.2 * p_gyro)) continue;
          const double v[4] = {GP[i], GM[i], XP[i], XM[i]};
          for (int j = 0; j < 4; j++)
            if (isfinite(v[j])) lo = fmin(lo, v[j]), hi = fmax(hi, v[j]);
        }
        if (hi > lo) {
          const double m = 0.08 * (hi - lo);
          f.panel[0].ymin = lo - m, f.panel[0].ymax = hi + m;
          f.panel[0].title = "against roll rate (deck Magnus; static "
                             "divergence below the gyroscopic limit clipped)";
        }
      }
      coning_plot_fit_legends(&f);
      rc = coning_plot_write(&f, job->out, "exponents", err);
    }
  }
out:
  free(v);
  return rc;
}

static int stab_run(coning_job *job, coning_err *err)
{
  const coning_case *c = job->c;
  const stab_settings *s = c->s;
  const coning_missile_params *p = c->p;
  coning_summary *S = job->summary;
  int rc;

  /* ---- Eqs. (35)-(46) at the deck's roll rate ---- */
  coning_summary_result(S, "omega", p->omega, "rad/s",
                        "natural pitch frequency (Eq. 34; NAN if x_s < 0)");
  coning_summary_result(S, "omega2", p->omega2, "1/s^2", "L_theta x_s / I");
  coning_summary_result(S, "mu", p->mu, "1", "I_x / I");
  coning_summary_result(S, "p_r", p->p_r, "rad/s", "mu p / 2");
  coning_summary_result(S, "Omega", p->Omega, "rad/s", "(p_r^2 + omega^2)^1/2");
  coning_summary_result(S, "S_g", p->Sg, "1",
                        "gyroscopic stability factor p_r^2/(-omega^2) (null "
                        "in JSON = inf: statically stable)");
  coning_summary_result(S, "psi_dot_plus", p->psi_p, "rad/s",
                        "Eq. (36) p_r + Omega");
  coning_summary_result(S, "psi_dot_minus", p->psi_m, "rad/s",
                        "Eq. (36) p_r - Omega");
  coning_summary_result(S, "psi_dot_plus_eq37", p->psi_p37, "rad/s",
                        "Eq. (37) slender approximation +omega");
  coning_summary_result(S, "psi_dot_minus_eq37", p->psi_m37, "rad/s",
                        "Eq. (37) -omega");
  coning_summary_result(S, "ell", p->ell, "m",
                        "Eq. (38) k^2/x_s (NAN if omega^2 < 0)");
  coning_summary_result(S, "ell_plus_exact", p->ell_x[0], "m",
                        "CG coning radius / coning angle, pure + mode");
  coning_summary_result(S, "ell_minus_exact", p->ell_x[1], "m",
                        "CG coning radius / coning angle, pure - mode");
  coning_summary_result(S, "omega_ell_over_u", p->wl_u, "1",
                        "Eq. (39) v/u/theta");
  coning_summary_result(S, "Theta_over_theta_eq40", p->Theta_theta_40, "1",
                        "Eq. (40) as printed");
  coning_summary_result(S, "Theta_over_theta_plus", p->Theta_theta_x[0], "1",
                        "linear system, pure + mode");
  coning_summary_result(S, "Theta_over_theta_minus", p->Theta_theta_x[1], "1",
                        "linear system, pure - mode");
  coning_summary_result(S, "CLa_star", p->CLa_s, "1/s", "C_La q S/(m u)");
  coning_summary_result(S, "Cmq_star", p->Cmq_s, "1/s", "-C_mq q S d^2/(2Iu)");
  coning_summary_result(S, "Cmadot_star", p->Cmad_s, "1/s",
                        "-C_ma. q S d^2/(2Iu)");
  coning_summary_result(S, "Cnpa_star", p->Cnpa_s, "1/s",
                        "C_npa q S d^2/(2Iu)");
  coning_summary_result(S, "nu", p->nu, "1/s", "Eq. (42)");
  coning_summary_result(S, "nu_m", p->nu_m, "1/s", "Eq. (43)");
  coning_summary_result(S, "sigma", p->sigma, "1/s^2", "Eq. (46)");
  coning_summary_result(S, "sigma_over_Omega", p->sigma / p->Omega, "1/s",
                        "compare with nu: |sigma/Omega| > nu is unstable");
  coning_summary_result(S, "lambda_plus", p->lambda_p, "1/s",
                        "Eq. (45) damping exponent, + mode (> 0 damps)");
  coning_summary_result(S, "lambda_minus", p->lambda_m, "1/s",
                        "Eq. (45) damping exponent, - mode (> 0 damps)");
  coning_summary_result(S, "growth_plus_exact", p->s_re[0], "1/s",
                        "Re s_+ of the linear system (< 0 damps)");
  coning_summary_result(S, "growth_minus_exact", p->s_re[1], "1/s", "Re s_-");
  coning_summary_result(S, "freq_plus_exact", p->s_im[0], "rad/s", "Im s_+");
  coning_summary_result(S, "freq_minus_exact", p->s_im[1], "rad/s", "Im s_-");

  /* ---- LAPACK eigenvalues of the 8 x 8 system ---- */
  double a[CONING_MSL_NSTATE * CONING_MSL_NSTATE], wr[CONING_MSL_NSTATE],
      wi[CONING_MSL_NSTATE];
  coning_missile_matrix(p, a);
  if ((rc = coning_eig(CONING_MSL_NSTATE, a, wr, wi, NULL, err))) return rc;
  double emax = -INFINITY;
  for (size_t i = 0; i < CONING_MSL_NSTATE; i++)
    if (hypot(wr[i], wi[i]) > 1e-9 * (fabs(p->s_im[0]) + 1.0))
      emax = fmax(emax, wr[i]);
  coning_summary_result_array(S, "eig_re", wr, CONING_MSL_NSTATE, "1/s");
  coning_summary_result_array(S, "eig_im", wi, CONING_MSL_NSTATE, "rad/s");
  coning_summary_result(S, "eig_growth_max", emax, "1/s",
                        "largest real part of the non-zero eigenvalues");

  /* ---- verdict ---- */
  char verdict[512];
  if (!(p->Omega2 > 0.0))
    snprintf(verdict, sizeof verdict,
             "gyroscopically unstable: S_g = %.4g < 1, Omega^2 = %.4g 1/s^2; "
             "Eqs. (36)-(45) do not apply; exact growth %.4g 1/s",
             p->Sg, p->Omega2, fmax(p->s_re[0], p->s_re[1]));
  else if (p->stable)
    snprintf(verdict, sizeof verdict,
             "dynamically stable: both growth exponents negative (exact %.4g, "
             "%.4g 1/s; Eq. 45: lambda = %.4g, %.4g 1/s)",
             p->s_re[0], p->s_re[1], p->lambda_p, p->lambda_m);
  else
    snprintf(verdict, sizeof verdict,
             "dynamically unstable: %s mode grows at %.4g 1/s (time constant "
             "%.4g s); |sigma/Omega| = %.4g %s nu = %.4g 1/s%s",
             p->s_re[0] > p->s_re[1] ? "+" : "-", fmax(p->s_re[0], p->s_re[1]),
             1.0 / fmax(p->s_re[0], p->s_re[1]), fabs(p->sigma / p->Omega),
             fabs(p->sigma / p->Omega) > p->nu ? ">" : "<=", p->nu,
             fabs(p->sigma / p->Omega) > p->nu
                 ? " (Magnus-type yaw-moment undamping)"
                 : "");
  coning_summary_result_text(S, "verdict", verdict);
  coning_summary_result(S, "dynamically_stable", p->stable ? 1.0 : 0.0, "1",
                        "1: both exponents negative");

  if ((rc = sweeps(job, s, p, err))) return rc;
  if (s->simulate && (rc = simulate(job, s, err))) return rc;
  return CONING_OK;
}

const coning_analysis coning_analysis_missile_stability = {
    .name = "missile_stability",
    .cite = "003 Eqs. (35)-(48)",
    .doc = "precession rates, damping exponents, Magnus threshold, verdict "
           "and epicycle of a spinning missile",
    .settings = settings,
    .nsettings = CONING_COUNT(settings),
    .settings_size = sizeof(stab_settings),
    .models = "missile_linear",
    .check = NULL,
    .run = stab_run,
};
