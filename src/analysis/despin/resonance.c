/* src/analysis/despin/resonance.c -- the resonance condition of seed 001,
 * Eqs. (27)-(30), and the physical-realisability region of Fig. 4.
 *
 * Exact resonance Lambda_phi = Lambda_alpha (Eqs. 26b, 26d) gives Eq. (27),
 *   cos(theta_r) = 2 [(A/B1 + 2)/(4 - A/B - A/C)] p_alpha_r.
 * With cos(theta) H = H1 = A omega1 + P_alpha (Eq. 19a) and
 * P_alpha = B1 (omega1 + Omega) (Eq. 28b), i.e. Eq. (28a) read
 * cos(theta_r) = [(A + B1) omega1r + B1 Omega_r]/H (the OCR prints
 * "- B1 Omega_r", which would put cos(theta) above 1 at the paper's own
 * resonance point), Eqs. (27)-(28) give the resonance line (29)
 * omega1r = -gamma Omega_r with gamma of Eq. (30). gamma < 1 (resonance-free
 * despin) iff A > 4BC/(B+C).
 *
 * Fig. 4 (mu = (B-C)/B, A/B plane, r = 2(B2+D)/B): realisability
 * A1 < A2 + A3 is A/B < (2 - mu) - r; gamma < 1 is A/B > 4(1-mu)/(2-mu);
 * A > B is A/B > 1; A = (B+C)/2 is A/B = 1 - mu/2. The admissible region
 * (mu > 0) starts where (2 - mu - r)(2 - mu) = 4(1 - mu), i.e.
 * u^2 - (4 + r) u + 4 = 0 with u = 2 - mu.
 *
 * Outputs: resonance_line.csv/.png (Omega vs omega1: resonance line,
 * despun line omega1 = -Omega, theta = 0 despin path), fig4_region.csv/.png,
 * results gamma, Omega_r, omega1_r, c_r, p_alpha_r, A_free, mu bounds. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_math.h>
#include "coning/analysis.h"
#include "coning/despin.h"
#include "coning/plot.h"

typedef struct {
  double omega1_r;       /* omega1 at which resonance is observed, rad/s */
  double r_B2D;          /* 2 (B2 + D)/B for Fig. 4 */
  double mu_min, mu_max; /* Fig. 4 abscissa range */
  int npts;
  int plots;
} res_settings;

static const coning_param settings[] = {
    CONING_PARAM_REAL(
        CONING_SEC_SETTINGS, res_settings, omega1_r, "omega1_r", "rad/s", 5.3,
        -INFINITY, INFINITY, CONING_F_NONZERO,
        "omega1 at the observed resonance (001: 5.3 rad/s from Ref. 4)"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, res_settings, r_B2D, "r_B2D", "1",
                      0.2, 0, 2, 0,
                      "2 (B2 + D)/B for the Fig. 4 region (001 uses 0.2)"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, res_settings, mu_min, "mu_min", "1",
                      -0.2, -1, 1, 0, "Fig. 4: smallest mu = (B - C)/B"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, res_settings, mu_max, "mu_max", "1",
                      1.0, -1, 1, 0, "Fig. 4: largest mu"),
    CONING_PARAM_INT(CONING_SEC_SETTINGS, res_settings, npts, "npts", 201, 11,
                     100001, "points per curve"),
    CONING_PARAM_BOOL(CONING_SEC_SETTINGS, res_settings, plots, "plots", 1,
                      "write PNG and SVG plots"),
};

/* Smallest mu > 0 of the Fig. 4 region for r = 2(B2+D)/B (NAN if none). */
double coning_despin_fig4_mu_min(double r)
{
  const double b = 4.0 + r, disc = b * b - 16.0;
  if (disc < 0) return NAN;
  const double u = 0.5 * (b - sqrt(disc)); /* the root with u < 2 */
  const double mu = 2.0 - u;
  return mu > 0 ? mu : NAN;
}

static int res_check(const coning_case *c, coning_err *err)
{
  const res_settings *s = c->s;
  if (strncmp(c->model->name, "despin_", 7) != 0)
    return coning_errk(err, CONING_EINPUT, "model",
                       "analysis resonance needs a despin_* model, got "
                       "\"%s\"",
                       c->model->name);
  if (!(s->mu_max > s->mu_min))
    return coning_errk(err, CONING_EINPUT, "run.mu_max",
                       "%g must exceed run.mu_min = %g", s->mu_max, s->mu_min);
  return CONING_OK;
}

static int write_line(coning_job *job, const coning_despin_params *p,
                      const res_settings *s, double Om_r, coning_err *err)
{
  const size_t n = (size_t)s->npts;
  double *b = malloc(6 * n * sizeof *b);
  if (!b) return coning_errf(err, CONING_ENOMEM, "out of memory");
  double *mO = b, *wr = b + n, *wd = b + 2 * n, *wp = b + 3 * n;
  double *px = b + 4 * n, *py = b + 5 * n;
  /* -Omega from 0 to 1.2 x the despun state's |Omega| = H/A */
  const double xmax = 1.2 * p->H / p->A;
  static const char *const names[] = {"minus_Omega", "omega1_res",
                                      "omega1_despun", "omega1_path"};
  static const char *const units[] = {"rad/s", "rad/s", "rad/s", "rad/s"};
  coning_csv *csv = NULL;
  int rc = coning_csv_open(job->out, "resonance_line.csv", 4, names, units,
                           &csv, err);
  for (size_t i = 0; i < n && !rc; i++) {
    const double x = xmax * (double)i / (double)(n - 1); /* -Omega */
    mO[i] = x;
    wr[i] = p->gamma * x; /* Eq. (29): omega1 = -gamma Omega */
    wd[i] = x;            /* despun: omega1 + Omega = 0 */
    /* theta = 0 despin path: H = (A + B1) omega1 + B1 Omega (Eq. 28a) */
    wp[i] = (p->H + p->B1 * x) / (p->A + p->B1);
    double row[4] = {mO[i], wr[i], wd[i], wp[i]};
    rc = coning_csv_row(csv, row, err);
  }
  rc = coning_csv_end(csv, rc, err);
  if (!rc && s->plots) {
    px[0] = -Om_r;
    py[0] = s->omega1_r;
    px[1] = -p->Omega_r;
    py[1] = p->omega1_r;
    coning_figure fig;
    memset(&fig, 0, sizeof fig);
    fig.npanels = 1;
    fig.height = 600;
    coning_panel *q = &fig.panel[0];
    q->title = "resonance line omega1 = -gamma Omega (001 Eqs. 29-30, Fig. 3)";
    q->xlabel = "-Omega (rad/s)";
    q->ylabel = "omega1 (rad/s)";
    q->series[0] = (coning_series){mO, wr, n, "resonance line", 0};
    q->series[1] = (coning_series){mO, wd, n, "despun line", 2};
    q->series[2] = (coning_series){mO, wp, n, "despin path, theta = 0", 0};
    q->series[3] = (coning_series){px, py, 2, "resonance points", 1};
    q->nseries = 4;
    q->xmin = 0;
    q->xmax = xmax;
    q->ymin = 0;
    q->ymax = 1.5 * p->H / p->A;
    rc = coning_plot_write(&fig, job->out, "resonance_line", err);
  }
  free(b);
  return rc;
}

static int write_fig4(coning_job *job, const coning_despin_params *p,
                      const res_settings *s, coning_err *err)
{
  const size_t n = (size_t)s->npts, ng = 60;
  double *b = malloc((5 * n + 2 * ng * ng + 2) * sizeof *b);
  if (!b) return coning_errf(err, CONING_ENOMEM, "out of memory");
  double *mu = b, *yr = b + n, *yg = b + 2 * n, *y1 = b + 3 * n;
  double *yh = b + 4 * n, *gx = b + 5 * n, *gy = gx + ng * ng;
  double *dp = gy + ng * ng;
  const double r = s->r_B2D;
  static const char *const names[] = {"mu", "AB_realisable", "AB_gamma1",
                                      "AB_one", "AB_half_BC"};
  static const char *const units[] = {"1", "1", "1", "1", "1"};
  coning_csv *csv = NULL;
  int rc =
      coning_csv_open(job->out, "fig4_region.csv", 5, names, units, &csv, err);
  for (size_t i = 0; i < n && !rc; i++) {
    const double m = s->mu_min + (s->mu_max - s->mu_min) * i / (double)(n - 1);
    mu[i] = m;
    yr[i] = 2.0 - m - r;                 /* A1 = A2 + A3 */
    yg[i] = 4.0 * (1.0 - m) / (2.0 - m); /* gamma = 1 */
    y1[i] = 1.0;                         /* A = B */
    yh[i] = 1.0 - 0.5 * m;               /* A = (B + C)/2 */
    double row[5] = {mu[i], yr[i], yg[i], y1[i], yh[i]};
    rc = coning_csv_row(csv, row, err);
  }
  rc = coning_csv_end(csv, rc, err);
  /* shading: grid points inside the admissible region */
  size_t ns = 0;
  for (size_t i = 0; i < ng; i++)
    for (size_t j = 0; j < ng; j++) {
      const double m = s->mu_min + (s->mu_max - s->mu_min) * (i + 0.5) / ng;
      const double ab = 0.8 + 1.4 * (j + 0.5) / ng;
      if (m > 0 && ab > 1.0 && ab > 4.0 * (1.0 - m) / (2.0 - m) &&
          ab < 2.0 - m - r)
        gx[ns] = m, gy[ns] = ab, ns++;
    }
  dp[0] = p->mu;
  dp[1] = p->A / p->B;
  if (!rc && s->plots) {
    coning_figure fig;
    memset(&fig, 0, sizeof fig);
    fig.npanels = 1;
    fig.height = 650;
    coning_panel *q = &fig.panel[0];
    q->title = "A > 4BC/(B+C) and realisability (001 Fig. 4)";
    q->xlabel = "mu = (B - C)/B";
    q->ylabel = "A/B";
    q->series[0] = (coning_series){mu, yr, n, "A1 = A2 + A3", 0};
    q->series[1] = (coning_series){mu, yg, n, "gamma = 1", 0};
    q->series[2] = (coning_series){mu, y1, n, "A = B", 2};
    q->series[3] = (coning_series){mu, yh, n, "A = (B+C)/2", 2};
    q->series[4] = (coning_series){gx, gy, ns, "admissible, gamma < 1", 1};
    q->series[5] = (coning_series){dp, dp + 1, 1, "this design", 1};
    q->nseries = 6;
    q->xmin = s->mu_min;
    q->xmax = s->mu_max;
    q->ymin = 0.8;
    q->ymax = 2.2;
    rc = coning_plot_write(&fig, job->out, "fig4_region", err);
  }
  free(b);
  return rc;
}

static int res_run(coning_job *job, coning_err *err)
{
  const coning_case *c = job->c;
  const coning_despin_params *p = c->p;
  const res_settings *s = c->s;
  coning_summary *S = job->summary;
  const double g = coning_despin_gamma(p->A, p->B, p->C, p->B1);
  const double Om_r = -s->omega1_r / g; /* Eq. (29) */
  /* the resonance point (Eqs. 28a, 28b with the sign read +) */
  const double Pa_r = p->B1 * (s->omega1_r + Om_r);
  const double c_r = ((p->A + p->B1) * s->omega1_r + p->B1 * Om_r) / p->H;
  const double p_r = Pa_r / p->H;
  /* independent check: Eq. (27) at c_r must give the same p_alpha */
  const double p_27 = coning_despin_p_res(p->A, p->B, p->C, p->B1, c_r);
  const double Afree = coning_despin_A_free(p->B, p->C);
  coning_summary_result(S, "gamma", g, "1", "Eq. (30)");
  coning_summary_result(S, "Omega_r", Om_r, "rad/s",
                        "Omega at resonance for run.omega1_r (Eq. 29)");
  coning_summary_result(S, "P_alpha_r", Pa_r / CONING_SLUG_FT2, "slug ft^2/s",
                        "B1 (omega1r + Omega_r) (Eq. 28b)");
  coning_summary_result(S, "x2_r", p_r, "1",
                        "p_alpha = P_alpha_r / H (x2 of Sec. VI)");
  coning_summary_result(S, "cos_theta_r", c_r, "1",
                        "[(A+B1) omega1r + B1 Omega_r]/H (Eq. 28a, + read)");
  coning_summary_result(S, "theta_r", acos(fmin(1.0, c_r)) * 180.0 / M_PI,
                        "deg", "coning angle at the resonance point");
  coning_summary_result(S, "x2_r_eq27", p_27, "1",
                        "Eq. (27) at cos_theta_r (equals x2_r)");
  coning_summary_result(S, "Omega_r_theta0", p->Omega_r, "rad/s",
                        "resonance on the theta = 0 despin path");
  coning_summary_result(S, "omega1_r_theta0", p->omega1_r, "rad/s", NULL);
  coning_summary_result(S, "A_free", Afree / CONING_SLUG_FT2, "slug ft^2",
                        "4BC/(B+C): no despin resonance if A exceeds it");
  coning_summary_result_text(S, "resonance_free",
                             p->A > Afree ? "yes (gamma < 1)"
                                          : "no: despin crosses the "
                                            "resonance line");
  coning_summary_result(S, "mu", p->mu, "1", "(B - C)/B");
  coning_summary_result(S, "fig4_mu_min", coning_despin_fig4_mu_min(s->r_B2D),
                        "1", "smallest mu of the Fig. 4 admissible region");
  coning_summary_result(S, "fig4_AB_at_mu_min",
                        2.0 - coning_despin_fig4_mu_min(s->r_B2D) - s->r_B2D,
                        "1", "A/B at that corner");
  if (!job->out) return CONING_OK;
  int rc = write_line(job, p, s, Om_r, err);
  if (!rc) rc = write_fig4(job, p, s, err);
  return rc;
}

const coning_analysis coning_analysis_resonance = {
    .name = "resonance",
    .cite = "001 Eqs. (27)-(30), Figs. 3-4",
    .doc = "resonance line gamma, resonance point, A > 4BC/(B+C) criterion, "
           "Fig. 4 realisability region",
    .settings = settings,
    .nsettings = CONING_COUNT(settings),
    .settings_size = sizeof(res_settings),
    .models = "despin_exact|despin_body|despin_first_order|despin_normal",
    .check = res_check,
    .run = res_run,
};
