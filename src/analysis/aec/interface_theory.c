/* interface_theory.c: the analysis `interface_theory` -- seed 000's
 * approximate theory (Eqs. 13-21) for a deck's AE-C parameters.
 *
 * Writes theory_curves.csv (delta of Eq. 18, the exact root of Eq. 15,
 * delta_s = delta + delta_r, the signed time constant, the flexible
 * precession frequency m1 + Im p1, the m2 branch and criteria, optionally
 * the frozen-stiffness eigenvalue of the full model) against cone angle,
 * theory.png/svg (log cone-angle axis, like Fig. 7), fig5.png/svg (the
 * roots of Eq. 17b against M-tilde with the line of Eq. 17a/21, Fig. 5),
 * and results: theta_T, m1*, M-tilde*, theta_1, theta_E, peak rate, the
 * rigid time constant that suppresses the instability with the damper
 * that achieves it; the (c, rho-bar) root search for the AE-C targets
 * theta_T = 0.05 deg, theta_E = 0.75 deg and the d_m/D that puts rho in
 * the published bearing range 0.06-0.078 (000 Discussion of Results). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_math.h>

#include "coning/aec.h"
#include "coning/aec_theory.h"
#include "coning/analysis.h"
#include "coning/deck.h"
#include "coning/output.h"
#include "coning/plot.h"

#define DEG (M_PI / 180.0)

typedef struct {
  double theta_min, theta_max;     /* curve range, rad */
  int n;                           /* curve points */
  int ngrid;                       /* search scan points */
  int eq16;                        /* CONING_AEC_EQ16_* */
  int motor_torque;                /* Eq. (20) perfect motor control */
  double M_scale;                  /* interface stiffness multiplier */
  int fit;                         /* root search for the AE-C targets */
  double fit_theta_T, fit_theta_E; /* rad */
  double rho_pub_min, rho_pub_max; /* published bearing Coulomb range */
  int damper_sizing;
  int frozen; /* frozen-stiffness eigenvalues of Eqs. 11 */
  int plots;
  double tc_max; /* time-constant plot clip, s */
} it_settings;

static const coning_param settings[] = {
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, it_settings, theta_min, "theta_min",
                      "rad", 0.005 * DEG, 0, M_PI / 4, CONING_F_GT_MIN,
                      "smallest cone angle of the curves and searches"),
    CONING_PARAM_REAL(
        CONING_SEC_SETTINGS, it_settings, theta_max, "theta_max", "rad",
        10.0 * DEG, 0, 1.0, CONING_F_GT_MIN,
        "largest cone angle of the curves and searches (first-order "
        "theory: at most 1 rad)"),
    CONING_PARAM_INT(CONING_SEC_SETTINGS, it_settings, n, "n", 241, 8, 100000,
                     "curve points (log-spaced in cone angle)"),
    CONING_PARAM_INT(
        CONING_SEC_SETTINGS, it_settings, ngrid, "ngrid", 240, 8, 100000,
        "scan points bracketing theta_1, theta_E and the peak rate"),
    CONING_PARAM_ENUM(
        CONING_SEC_SETTINGS, it_settings, eq16, "eq16",
        "m1|lambda|platform|rotor", 0,
        "cone angle from M(phi): Eq. (16) with m1 (paper) or lambda, or the "
        "mode shape of the platform or rotor axis"),
    CONING_PARAM_BOOL(
        CONING_SEC_SETTINGS, it_settings, motor_torque, "motor_torque", 0,
        "include the perfect-control motor torque of Eq. (20) (needs D, d_m, "
        "alpha)"),
    CONING_PARAM_REAL(
        CONING_SEC_SETTINGS, it_settings, M_scale, "stiffness_scale", "1", 1.0,
        0, 1e6, CONING_F_GT_MIN,
        "multiplier on M(phi): 0.5 softer, 2 stiffer interface (Figs. 9-10)"),
    CONING_PARAM_BOOL(
        CONING_SEC_SETTINGS, it_settings, fit, "fit", 1,
        "root search for (c, rho-bar) giving fit_theta_T and fit_theta_E"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, it_settings, fit_theta_T,
                      "fit_theta_T", "rad", 0.05 * DEG, 0, M_PI / 4,
                      CONING_F_GT_MIN,
                      "target threshold cone angle (AE-C: 0.05 deg)"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, it_settings, fit_theta_E,
                      "fit_theta_E", "rad", 0.75 * DEG, 0, M_PI / 4,
                      CONING_F_GT_MIN,
                      "target equilibrium cone angle (AE-C: 0.75 deg)"),
    CONING_PARAM_REAL(
        CONING_SEC_SETTINGS, it_settings, rho_pub_min, "rho_published_min", "1",
        0.06, 0, 1, CONING_F_GT_MIN,
        "published bearing Coulomb coefficient, low end (000 Discussion)"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, it_settings, rho_pub_max,
                      "rho_published_max", "1", 0.078, 0, 1, CONING_F_GT_MIN,
                      "published bearing Coulomb coefficient, high end"),
    CONING_PARAM_BOOL(CONING_SEC_SETTINGS, it_settings, damper_sizing,
                      "damper_sizing", 1,
                      "size the ring damper that suppresses the instability"),
    CONING_PARAM_BOOL(
        CONING_SEC_SETTINGS, it_settings, frozen, "frozen", 1,
        "also the frozen-stiffness eigenvalue of the full Eqs. (11a)-(11c)"),
    CONING_PARAM_BOOL(CONING_SEC_SETTINGS, it_settings, plots, "plots", 1,
                      "write PNG and SVG plots"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, it_settings, tc_max, "tc_plot_max",
                      "s", 3600.0, 0, 1e9, CONING_F_GT_MIN,
                      "clip of the signed time-constant plot"),
};

enum {
  C_THETA,
  C_PHI,
  C_M,
  C_MT,
  C_M2,
  C_M1,
  C_M3,
  C_CRIT1,
  C_DELTA,
  C_DEXACT,
  C_DS,
  C_DSEXACT,
  C_TAU,
  C_FREQ,
  C_FEXACT,
  C_TPF,
  C_TRT,
  C_CRIT2,
  C_DELTA2,
  C_DFROZEN,
  C_FFROZEN,
  C_TAUFROZEN,
  NCOL
};
static const char *const col_names[NCOL] = {
    "theta",       "phi",         "M",          "M_tilde",
    "m2",          "m1",          "m3",         "crit1",
    "delta",       "delta_exact", "delta_s",    "delta_s_exact",
    "tau_s",       "freq",        "freq_exact", "theta_platform",
    "theta_rotor", "crit2",       "delta2",     "delta_s_frozen",
    "freq_frozen", "tau_s_frozen"};
static const char *const col_units[NCOL] = {
    "deg", "mrad",  "N m", "1/s^2", "rad/s", "rad/s", "rad/s", "1/s^2",
    "1/s", "1/s",   "1/s", "1/s",   "min",   "rad/s", "rad/s", "deg",
    "deg", "1/s^2", "1/s", "1/s",   "rad/s", "min"};

typedef struct {
  double *v[NCOL];
  int n;
} curves;

static void curves_free(curves *cv)
{
  free(cv->v[0]);
}

static int curves_compute(const coning_aec_theory *th, const it_settings *s,
                          int frozen, curves *cv, coning_err *err)
{
  cv->n = s->n;
  cv->v[0] = malloc((size_t)NCOL * s->n * sizeof(double));
  if (!cv->v[0]) return coning_errf(err, CONING_ENOMEM, "out of memory");
  for (int j = 1; j < NCOL; j++)
    cv->v[j] = cv->v[0] + (size_t)j * s->n;
  const double c = th->c_til * th->It;
  for (int k = 0; k < s->n; k++) {
    double th_k = exp(log(s->theta_min) +
                      (log(s->theta_max) - log(s->theta_min)) * k / (s->n - 1));
    coning_aec_theory_state st;
    coning_aec_theory_rates rt;
    int rc = coning_aec_theory_state_theta(th, 1, th_k, &st, err);
    if (rc) return rc;
    coning_aec_theory_rates_at(th, &st, &rt);
    double re[3], im[3];
    if ((rc = coning_aec_theory_exact(th, st.Mt, rt.tau_m, re, im, err)))
      return rc;
    double **v = cv->v;
    v[C_THETA][k] = st.theta / DEG;
    v[C_PHI][k] = st.phi * 1e3;
    v[C_M][k] = st.M;
    v[C_MT][k] = st.Mt;
    v[C_M2][k] = st.m[0];
    v[C_M1][k] = st.m[1];
    v[C_M3][k] = st.m[2];
    v[C_CRIT1][k] = rt.crit1;
    v[C_DELTA][k] = rt.delta;
    v[C_DEXACT][k] = re[1];
    v[C_DS][k] = rt.delta_s;
    v[C_DSEXACT][k] = re[1] + th->delta_r;
    v[C_TAU][k] = 1.0 / rt.delta_s / 60.0; /* signed: + growth, - decay */
    v[C_FREQ][k] = rt.freq;
    v[C_FEXACT][k] = im[1];
    v[C_TPF][k] = st.theta_pf / DEG;
    v[C_TRT][k] = st.theta_rt / DEG;
    v[C_CRIT2][k] = rt.crit2;
    v[C_DELTA2][k] = rt.delta2;
    v[C_DFROZEN][k] = v[C_FFROZEN][k] = v[C_TAUFROZEN][k] = NAN;
    if (frozen) {
      double d, f;
      if ((rc = coning_aec_theory_frozen(th->p, c, th->rho_bar, st.Mt, rt.freq,
                                         &d, &f, err)))
        return rc;
      v[C_DFROZEN][k] = d;
      v[C_FFROZEN][k] = f;
      v[C_TAUFROZEN][k] = 1.0 / d / 60.0;
    }
  }
  return CONING_OK;
}

static int curves_write(const curves *cv, coning_outdir *o, const char *name,
                        coning_err *err)
{
  coning_csv *csv;
  int rc = coning_csv_open(o, name, NCOL, col_names, col_units, &csv, err);
  if (rc) return rc;
  double row[NCOL];
  for (int k = 0; k < cv->n && !rc; k++) {
    for (int j = 0; j < NCOL; j++)
      row[j] = cv->v[j][k];
    rc = coning_csv_row(csv, row, err);
  }
  return coning_csv_end(csv, rc, err);
}

/* lambda and delta_r as flat lines for the plots. The time-constant panel
 * (cf. Fig. 7) draws each run of one sign of delta_s as its own series
 * (plot.h joins the finite points of a series, so one series would bridge
 * the growth range) and leaves out |1/delta_s| beyond the clip, where it
 * goes through infinity at theta_1 and theta_E. Axis ranges leave the top
 * fifth free for the legend (plot.h puts it top right). */
enum { TC_MAXRUN = 4 };
static int curves_plot(const coning_aec_theory *th, const it_settings *s,
                       const curves *cv, coning_outdir *o, const char *base,
                       const char *title, coning_err *err)
{
  const int n = cv->n;
  double *buf = malloc((6 + TC_MAXRUN) * (size_t)n * sizeof *buf);
  if (!buf) return coning_errf(err, CONING_ENOMEM, "out of memory");
  double *dpm = buf, *dspm = buf + n, *dxpm = buf + 2 * n, *drl = buf + 3 * n,
         *lam = buf + 4 * n, *tr = buf + 5 * n, *run = buf + 6 * n;
  const double clip = s->tc_max / 60.0;
  for (int k = 0; k < n; k++) {
    dpm[k] = cv->v[C_DELTA][k] * 60.0; /* per minute for reading */
    dspm[k] = cv->v[C_DS][k] * 60.0;
    dxpm[k] = cv->v[C_DFROZEN][k] * 60.0;
    drl[k] = th->delta_r * 60.0;
    lam[k] = th->lambda;
    tr[k] = th->delta_r < 0.0 ? 1.0 / th->delta_r / 60.0 : NAN;
  }
  /* runs of one sign of delta_s */
  int nrun = 0, rsign[TC_MAXRUN];
  for (int k = 0; k < n; k++) {
    double t = cv->v[C_TAU][k];
    int sg = cv->v[C_DS][k] > 0.0;
    if (k == 0 || sg != rsign[nrun - 1]) {
      if (nrun == TC_MAXRUN) break; /* more sign changes: not drawn */
      rsign[nrun++] = sg;
      for (int q = 0; q < n; q++)
        run[(size_t)(nrun - 1) * n + q] = NAN;
    }
    run[(size_t)(nrun - 1) * n + k] = fabs(t) <= clip ? t : NAN;
  }
  coning_figure fig;
  memset(&fig, 0, sizeof fig);
  fig.title = title;
  fig.npanels = 3;
  fig.height = 1000;
  const double *x = cv->v[C_THETA];
  coning_panel *p = &fig.panel[0];
  p->title = "coning rate: Eq. (18) delta, delta_s = delta + delta_r";
  p->xlabel = "cone angle (deg)";
  p->ylabel = "rate (1/min, > 0 grows)";
  p->logx = 1;
  p->series[0] = (coning_series){x, dpm, (size_t)n, "delta (Eq. 18)", 0};
  p->series[1] = (coning_series){x, dspm, (size_t)n, "delta_s", 0};
  p->series[2] = (coning_series){x, drl, (size_t)n, "delta_r (rigid)", 2};
  p->nseries = 3;
  {
    /* show the zero crossings: the small-angle decay is off the scale */
    double top = 0.0;
    for (int k = 0; k < n; k++)
      if (dpm[k] > top) top = dpm[k];
    p->ymin = -3.0 * fabs(drl[0]) - 0.5 * top;
    p->ymax = 1.3 * top + 0.5 * fabs(drl[0]);
    p->ymax += 0.3 * (p->ymax - p->ymin); /* legend */
    if (!(p->ymax > p->ymin)) p->ymin = p->ymax = 0.0;
  }
  if (isfinite(dxpm[0]))
    p->series[p->nseries++] =
        (coning_series){x, dxpm, (size_t)n, "frozen-stiffness Eqs. 11", 2};
  p = &fig.panel[1];
  p->title = "coning time constant 1/delta_s (+ growth, - decay), cf. Fig. 7";
  p->xlabel = "cone angle (deg)";
  p->ylabel = "time constant (min)";
  p->logx = 1;
  for (int r = 0; r < nrun; r++) {
    const char *lab = rsign[r] ? "growth" : "decay";
    if (!rsign[r] && r > 0) lab = "decay above theta_E";
    p->series[p->nseries++] =
        (coning_series){x, run + (size_t)r * n, (size_t)n, lab, 0};
  }
  if (isfinite(tr[0]))
    p->series[p->nseries++] =
        (coning_series){x, tr, (size_t)n, "rigid spacecraft -tau_r", 2};
  p->ymin = -clip;
  p->ymax = clip * 1.6; /* legend */
  p = &fig.panel[2];
  p->title = "flexible precession frequency m1 + Im p1";
  p->xlabel = "cone angle (deg)";
  p->ylabel = "frequency (rad/s)";
  p->logx = 1;
  p->series[0] = (coning_series){x, cv->v[C_FREQ], (size_t)n, "m1 + Im p1", 0};
  p->series[1] = (coning_series){x, cv->v[C_M1], (size_t)n, "m1", 2};
  p->series[2] = (coning_series){x, lam, (size_t)n, "lambda", 2};
  p->nseries = 3;
  {
    double lo = th->lambda;
    for (int k = 0; k < n; k++)
      lo = fmin(lo, fmin(cv->v[C_FREQ][k], cv->v[C_M1][k]));
    p->ymin = lo - 0.05 * (th->lambda - lo);
    p->ymax = p->ymin + (th->lambda - p->ymin) / 0.7; /* legend */
  }
  int rc = coning_plot_write(&fig, o, base, err);
  free(buf);
  return rc;
}

/* Fig. 5: the three roots of Eq. (17b) against M-tilde and the line of
 * Eq. (17a) m = rho M~/c~ (or Eq. 21 with the motor). */
static int fig5_plot(const coning_aec_theory *th, const curves *cv,
                     coning_outdir *o, coning_err *err)
{
  const int n = cv->n;
  double *line = malloc((size_t)n * sizeof *line);
  if (!line) return coning_errf(err, CONING_ENOMEM, "out of memory");
  for (int k = 0; k < n; k++) {
    double g = th->rho_bar * cv->v[C_MT][k];
    if (th->motor) g -= th->rho_bar * th->kappa * cv->v[C_M][k] / th->It;
    line[k] = th->c_til > 0 ? g / th->c_til : NAN;
  }
  coning_figure fig;
  memset(&fig, 0, sizeof fig);
  fig.npanels = 2;
  for (int q = 0; q < 2; q++) {
    coning_panel *p = &fig.panel[q];
    p->title = q ? "near m1, linear M-tilde axis as in Fig. 5 (the lower "
                   "intersection gives m1*, M-tilde*)"
                 : "roots of Eq. (17b) and the line of Eq. (17a), cf. Fig. 5";
    p->xlabel = "M-tilde (1/s^2)";
    p->ylabel = "m (rad/s)";
    p->logx = !q;
    p->series[0] =
        (coning_series){cv->v[C_MT], cv->v[C_M1], (size_t)n, "m1", 0};
    p->series[1] =
        (coning_series){cv->v[C_MT], cv->v[C_M2], (size_t)n, "m2", 0};
    p->series[2] =
        (coning_series){cv->v[C_MT], cv->v[C_M3], (size_t)n, "m3", 0};
    p->series[3] =
        (coning_series){cv->v[C_MT], line, (size_t)n, "c~ m = rho M~", 2};
    p->nseries = 4;
    /* the top third is the legend's (plot.h: top right) */
    double ymax = q ? 4.0 * th->lambda : 1.1 * cv->v[C_M3][n - 1];
    p->ymin = q ? -ymax : -0.7 * ymax;
    p->ymax = p->ymin + (ymax - p->ymin) / 0.66;
    p->xmin = cv->v[C_MT][0];
    p->xmax = cv->v[C_MT][n - 1];
    if (q) {
      /* linear axis to 3x the intersection, where the line is straight */
      double xs = NAN;
      for (int k = 1; k < n && isnan(xs); k++)
        if ((line[k] > cv->v[C_M1][k]) != (line[k - 1] > cv->v[C_M1][k - 1]))
          xs = cv->v[C_MT][k];
      p->xmin = 0.0;
      if (isfinite(xs) && 3.0 * xs < p->xmax) p->xmax = 3.0 * xs;
      /* m3 (the rotor's fast wobble, ~(1-s)lambda/(r-s)) is usually far
       * above this window: say so rather than list an invisible curve */
      int vis = 0;
      for (int k = 0; k < n && !vis; k++)
        vis = cv->v[C_MT][k] <= p->xmax && cv->v[C_M3][k] >= p->ymin &&
              cv->v[C_M3][k] <= p->ymax;
      if (!vis) p->series[2].label = "m3 (off scale)";
    }
  }
  int rc = coning_plot_write(&fig, o, "fig5", err);
  free(line);
  return rc;
}

/* theta_E of the frozen-stiffness eigenvalue: last downward zero on the
 * curve grid, refined by bisection (each step one 9x9 eigenproblem). */
static int frozen_theta_E(const coning_aec_theory *th, const curves *cv,
                          double *theta_E, coning_err *err)
{
  *theta_E = NAN;
  int kE = -1;
  for (int k = 1; k < cv->n; k++)
    if (cv->v[C_DFROZEN][k - 1] > 0 && cv->v[C_DFROZEN][k] <= 0) kE = k;
  if (kE < 0) return CONING_OK;
  double a = log(cv->v[C_THETA][kE - 1] * DEG),
         b = log(cv->v[C_THETA][kE] * DEG);
  const double c = th->c_til * th->It;
  for (int it = 0; it < 50 && b - a > 1e-12; it++) {
    double x = 0.5 * (a + b), d, f;
    coning_aec_theory_state st;
    coning_aec_theory_rates rt;
    int rc = coning_aec_theory_state_theta(th, 1, exp(x), &st, err);
    if (rc) return rc;
    coning_aec_theory_rates_at(th, &st, &rt);
    if ((rc = coning_aec_theory_frozen(th->p, c, th->rho_bar, st.Mt, rt.freq,
                                       &d, &f, err)))
      return rc;
    if (d > 0)
      a = x;
    else
      b = x;
  }
  *theta_E = exp(0.5 * (a + b));
  return CONING_OK;
}

/* The frozen-stiffness counterpart of tau_suppress: the damper scale x
 * (beta, gamma -> x beta, x gamma) at which the largest frozen-stiffness
 * growth rate over the curve's cone angles is zero, by bisection in ln x;
 * reported as the rigid time constant of that damper. */
typedef struct {
  const coning_aec_theory *th;
  const curves *cv;
  coning_aec_params *q;
} fz_ctx;

static int fz_max(fz_ctx *z, double x, double *fmax, double *tau_r,
                  coning_err *err)
{
  const coning_aec_params *p = z->th->p;
  *z->q = *p;
  z->q->beta = p->beta * x;
  z->q->gamma = p->gamma * x;
  int rc = coning_aec_derive(z->q, err);
  *tau_r = z->q->tau_r;
  if (rc) return rc;
  const double c = z->th->c_til * z->th->It;
  *fmax = -INFINITY;
  for (int k = 0; k < z->cv->n; k += 2) {
    double d, f;
    rc = coning_aec_theory_frozen(z->q, c, z->th->rho_bar, z->cv->v[C_MT][k],
                                  z->cv->v[C_FREQ][k], &d, &f, err);
    if (rc) return rc;
    if (d > *fmax) *fmax = d;
  }
  return CONING_OK;
}

static int frozen_suppress(const coning_aec_theory *th, const curves *cv,
                           double *tau, double *scale, coning_err *err)
{
  *tau = *scale = NAN;
  coning_aec_params *q = malloc(sizeof *q);
  if (!q) return coning_errf(err, CONING_ENOMEM, "out of memory");
  fz_ctx z = {th, cv, q};
  /* keep the damper small against the spacecraft (beta-bar <= 0.3): the
   * ring-damper model of Eqs. (11b)-(11c) stops making sense beyond */
  double xmax = fmin(100.0, 0.3 * th->p->Ib22 / th->p->beta);
  double a = log(0.01), b = log(xmax), fa, fb, ta, tb;
  int rc = fz_max(&z, exp(a), &fa, &ta, err);
  if (!rc) rc = fz_max(&z, exp(b), &fb, &tb, err);
  if (!rc && fa > 0 && fb < 0) {
    for (int it = 0; it < 40 && !rc; it++) {
      double x = 0.5 * (a + b), f, t;
      rc = fz_max(&z, exp(x), &f, &t, err);
      if (rc) break;
      if (f > 0)
        a = x;
      else
        b = x;
    }
    if (!rc) {
      double f;
      *scale = exp(0.5 * (a + b));
      rc = fz_max(&z, *scale, &f, tau, err);
    }
  }
  free(q);
  return rc;
}

/* A result named prefix + key. */
static void put(coning_summary *sm, const char *prefix, const char *key,
                double val, const char *unit, const char *doc)
{
  char nm[96];
  snprintf(nm, sizeof nm, "%s%s", prefix, key);
  coning_summary_result(sm, nm, val, unit, doc);
}
/* in put_result and put_damper: their summary and prefix */
#define PUT(key, val, unit, doc) put(sm, prefix, key, val, unit, doc)

static void put_result(coning_summary *sm, const char *prefix,
                       const coning_aec_theory_result *r, int motor)
{
  PUT("theta_T", r->theta_T / DEG, "deg",
      "threshold cone angle, Eqs. (16)-(17): marginal stability");
  PUT("m1_star", r->m1_star, "rad/s",
      "marginally stable flexible precession frequency m1*");
  PUT("M_tilde_star", r->Mt_star, "1/s^2", "marginal interface torque M~*");
  PUT("phi_star", r->phi_star * 1e3, "mrad", "interface deflection at theta_T");
  PUT("M_star", r->M_star, "N m", "bearing moment at theta_T");
  PUT("theta_1", r->theta_1 / DEG, "deg",
      "growth onset with the damper: lowest zero of delta_s");
  PUT("theta_E", r->theta_E / DEG, "deg",
      "equilibrium cone angle: downward zero of delta_s = delta + delta_r");
  PUT("delta_max", r->delta_max, "1/s", "peak interface rate, Eq. (18)");
  PUT("theta_at_delta_max", r->theta_max / DEG, "deg", "where it peaks");
  PUT("tau_suppress", r->tau_suppress / 60.0, "min",
      "rigid-spacecraft coning time constant below which the interface "
      "instability is suppressed (1/delta_max)");
  PUT("stable", (double)r->stable, "1",
      "1: delta_s < 0 at every cone angle in range");
  PUT("theta_T_platform", r->theta_T_pf / DEG, "deg",
      "threshold state as the platform-axis cone angle (mode shape; the "
      "aec_bearing output cone)");
  PUT("theta_T_rotor", r->theta_T_rt / DEG, "deg",
      "threshold state as the rotor-axis cone angle (mode shape)");
  PUT("theta_E_platform", r->theta_E_pf / DEG, "deg",
      "equilibrium state as the platform-axis cone angle");
  PUT("theta_E_rotor", r->theta_E_rt / DEG, "deg",
      "equilibrium state as the rotor-axis cone angle");
  /* the m2-branch marginal angle exists only with the motor torque of
   * Eq. (20) (without it c~ m2 - rho M~ < 0 always, Eq. 18 on m2): no
   * always-null results in decks without it */
  if (motor) {
    PUT("theta_T2", r->theta_T2 / DEG, "deg",
        "motor torque: second marginal cone angle (m2 branch, Eq. 21)");
    PUT("phi_T2", r->phi_T2 * 1e3, "mrad", "its interface deflection");
  }
}

static void put_damper(coning_summary *sm, const char *prefix,
                       const coning_aec_damper_sizing *d)
{
  PUT("damper_tau_needed", d->tau_needed / 60.0, "min",
      "rigid coning time constant needed (root of delta_r = -delta_max)");
  PUT("damper_scale", d->beta_scale, "1",
      "factor on beta and gamma together that achieves it");
  PUT("damper_beta", d->beta, "kg m^2", "scaled damper fluid inertia");
  PUT("damper_gamma", d->gamma, "N m s/rad", "scaled damper viscous coeff.");
  PUT("damper_gamma_at_beta", d->gamma_fixed_beta, "N m s/rad",
      "gamma at the deck's beta that achieves it (nan: unreachable)");
  PUT("damper_gamma_optimal", d->gamma_best, "N m s/rad",
      "gamma giving the fastest rigid decay at the deck's beta");
  PUT("damper_tau_optimal", d->tau_best / 60.0, "min", "that fastest decay");
#undef PUT
}

/* The analysis with aw, the model workspace of p (the table spline). */
static int it_run_ws(coning_job *job, const void *aw, coning_err *err)
{
  const coning_case *c = job->c;
  const it_settings *s = c->s;
  const coning_aec_params *p = c->p;
  coning_summary *sm = job->summary;
  coning_aec_theory th;
  int rc = coning_aec_theory_init(&th, p, aw, err);
  if (rc) return rc;
  th.M_scale = s->M_scale;
  th.eq16 = s->eq16;
  th.motor = s->motor_torque;
  coning_aec_theory_search srch;
  coning_aec_theory_search_default(&srch);
  srch.theta_min = s->theta_min;
  srch.theta_max = s->theta_max;
  srch.ngrid = s->ngrid;

  coning_summary_result(
      sm, "lambda", th.lambda, "rad/s",
      "axisymmetric precession frequency (lambda1+lambda2)/2");
  coning_summary_result(sm, "r", th.r, "1", "(r1 + r2)/2");
  coning_summary_result(sm, "s", th.s, "1", "(s1 + s2)/2");
  coning_summary_result(sm, "I_tilde_t", th.It, "kg m^2",
                        "(I-tilde_11 + I-tilde_22)/2");
  coning_summary_result(sm, "c_tilde", th.c_til, "1/s", "c / I-tilde_t");
  coning_summary_result(sm, "rho_bar", th.rho_bar, "1",
                        "sgn(sigma0) rho-bar of the deck (Eq. 6)");
  coning_summary_result(sm, "delta_r", th.delta_r, "1/s",
                        "rigid spacecraft + ring damper coning rate");
  coning_summary_result(sm, "tau_r", -1.0 / th.delta_r / 60.0, "min",
                        "rigid coning decay time constant (paper: 12 min)");
  if (job->progress) job->progress(job->progress_ctx, 0.05, "theory");

  /* 1) the deck's own c, rho */
  coning_aec_theory_result res;
  if ((rc = coning_aec_theory_solve(&th, &srch, &res, err))) return rc;
  put_result(sm, "", &res, th.motor);
  if (th.motor) {
    /* crit2 = c~ m2 + rho M~ (kappa phi - 1) with m2 < 0: the m2 branch
     * can go marginal only where kappa phi > 1 */
    coning_summary_result(sm, "phi_T2_lower_bound", 1e3 / th.kappa, "mrad",
                          "1/kappa: the m2 branch is stable for smaller "
                          "deflections (Eq. 21 with Eq. 20)");
    coning_summary_result(
        sm, "theta_T2_in_range",
        isfinite(res.theta_T2) && res.theta_T2 <= s->theta_max ? 1.0 : 0.0, "1",
        "1 if the second marginal angle lies within "
        "run.theta_max (else a formal root outside the "
        "small-deflection model)");
  }
  if (s->damper_sizing && res.delta_max > 0) {
    coning_aec_damper_sizing ds;
    if ((rc = coning_aec_theory_damper(p, res.delta_max, &ds, err))) return rc;
    put_damper(sm, "", &ds);
  }
  curves cv = {{0}, 0}, cf = {{0}, 0};
  const int frozen = s->frozen && !s->motor_torque && s->M_scale == 1.0;
  if (job->out || frozen) {
    if ((rc = curves_compute(&th, s, frozen, &cv, err))) goto done;
    if (frozen) {
      double tE;
      if ((rc = frozen_theta_E(&th, &cv, &tE, err))) goto done;
      coning_summary_result(sm, "theta_E_frozen", tE / DEG, "deg",
                            "equilibrium from the frozen-stiffness eigenvalue "
                            "of the full Eqs. (11) (check on delta + delta_r)");
      double fmax = -INFINITY;
      for (int k = 0; k < cv.n; k++)
        if (cv.v[C_DFROZEN][k] > fmax) fmax = cv.v[C_DFROZEN][k];
      coning_summary_result(sm, "delta_s_frozen_max", fmax, "1/s",
                            "largest frozen-stiffness coning rate on the "
                            "curve grid (> 0: growth somewhere)");
      double tz, xz;
      if ((rc = frozen_suppress(&th, &cv, &tz, &xz, err))) goto done;
      coning_summary_result(sm, "tau_suppress_frozen", tz / 60.0, "min",
                            "rigid time constant of the (scaled) damper that "
                            "suppresses the frozen-stiffness growth");
      coning_summary_result(sm, "damper_scale_frozen", xz, "1",
                            "its factor on beta and gamma");
    }
  }
  if (job->out) {
    if ((rc = curves_write(&cv, job->out, "theory_curves.csv", err))) goto done;
    if (s->plots &&
        ((rc = curves_plot(&th, s, &cv, job->out, "theory",
                           "AE-C interface theory, deck c and rho", err)) ||
         (rc = fig5_plot(&th, &cv, job->out, err))))
      goto done;
  }
  if (job->progress) job->progress(job->progress_ctx, 0.3, "theory fit");

  /* 2) root search for the AE-C targets */
  if (s->fit) {
    double cfit, rbfit;
    coning_err ferr;
    coning_err_clear(&ferr);
    rc = coning_aec_theory_fit(&th, &srch, s->fit_theta_T, s->fit_theta_E,
                               &cfit, &rbfit, &ferr);
    if (rc == CONING_ENUMERIC) {
      /* no (c, rho) gives the targets (e.g. no damper: no equilibrium):
       * a finding, not a failure of the run */
      coning_summary_result_text(sm, "fit_note", ferr.msg);
      rc = CONING_OK;
      goto finish;
    }
    if (rc) {
      *err = ferr;
      goto done;
    }
    coning_summary_result(sm, "fit_c", cfit, "N m s/rad",
                          "viscous c giving fit_theta_T and fit_theta_E");
    coning_summary_result(sm, "fit_rho_bar", rbfit, "1",
                          "rho-bar giving fit_theta_T and fit_theta_E");
    coning_summary_result(sm, "fit_dm_over_D_for_rho_min",
                          s->rho_pub_min / rbfit, "1",
                          "d_m/D = rho/rho-bar putting rho at the published "
                          "low end");
    coning_summary_result(sm, "fit_dm_over_D_for_rho_max",
                          s->rho_pub_max / rbfit, "1",
                          "d_m/D putting rho at the published high end");
    if (p->D > 0 && p->d_m > 0) {
      double rho = rbfit * p->d_m / p->D;
      coning_summary_result(sm, "fit_rho", rho, "1",
                            "rho = rho-bar d_m/D with the deck's D, d_m");
      coning_summary_result(
          sm, "fit_rho_in_published_range",
          rho >= s->rho_pub_min && rho <= s->rho_pub_max ? 1.0 : 0.0, "1",
          "1 if within rho_published_min..max");
    }
    coning_aec_theory tf = th;
    coning_aec_theory_set_cr(&tf, cfit, rbfit);
    coning_aec_theory_result rf;
    if ((rc = coning_aec_theory_solve(&tf, &srch, &rf, err))) goto done;
    put_result(sm, "fit_", &rf, th.motor);
    if (s->damper_sizing && rf.delta_max > 0) {
      coning_aec_damper_sizing ds;
      if ((rc = coning_aec_theory_damper(p, rf.delta_max, &ds, err))) goto done;
      put_damper(sm, "fit_", &ds);
    }
    if (job->out || frozen) {
      if ((rc = curves_compute(&tf, s, frozen, &cf, err))) goto done;
      if (frozen) {
        double tE;
        if ((rc = frozen_theta_E(&tf, &cf, &tE, err))) goto done;
        coning_summary_result(sm, "fit_theta_E_frozen", tE / DEG, "deg",
                              "frozen-stiffness equilibrium at the fit point");
        double tz, xz;
        if ((rc = frozen_suppress(&tf, &cf, &tz, &xz, err))) goto done;
        coning_summary_result(sm, "fit_tau_suppress_frozen", tz / 60.0, "min",
                              "frozen-stiffness suppressing time constant");
        coning_summary_result(sm, "fit_damper_scale_frozen", xz, "1",
                              "its factor on beta and gamma");
      }
    }
    if (job->out) {
      if ((rc = curves_write(&cf, job->out, "theory_curves_fit.csv", err)))
        goto done;
      if (s->plots &&
          (rc = curves_plot(&tf, s, &cf, job->out, "theory_fit",
                            "AE-C interface theory at the fitted c, rho", err)))
        goto done;
    }
  }
finish:
  if (job->progress) job->progress(job->progress_ctx, 1.0, "theory");
done:
  curves_free(&cv);
  curves_free(&cf);
  return rc;
}

static int it_run(coning_job *job, coning_err *err)
{
  void *aw = NULL;
  int rc = coning_model_ws_alloc(job->c->model, job->c->p, &aw, err);
  if (!rc) rc = it_run_ws(job, aw, err);
  coning_model_ws_free(job->c->model, aw);
  return rc;
}

static int it_check(const coning_case *c, coning_err *err)
{
  const it_settings *s = c->s;
  if (!(s->theta_max > s->theta_min))
    return coning_errk(err, CONING_EINPUT, "run.theta_max",
                       "expected a cone angle above "
                       "run.theta_min (%g deg), got %g deg",
                       s->theta_min / DEG, s->theta_max / DEG);
  if (s->fit && !(s->fit_theta_E > s->fit_theta_T))
    return coning_errk(err, CONING_EINPUT, "run.fit_theta_E",
                       "expected an equilibrium above "
                       "run.fit_theta_T (%g deg), got %g deg",
                       s->fit_theta_T / DEG, s->fit_theta_E / DEG);
  if (!(s->rho_pub_max >= s->rho_pub_min))
    return coning_errk(err, CONING_EINPUT, "run.rho_published_max",
                       "expected at least "
                       "run.rho_published_min (%g), got %g",
                       s->rho_pub_min, s->rho_pub_max);
  const coning_aec_params *p = c->p;
  if (s->motor_torque && !(isfinite(p->kappa) && p->kappa > 0))
    return coning_errk(err, CONING_EINPUT, "run.motor_torque",
                       "Eq. (20) needs the bearing "
                       "geometry: set parameters.D, d_m (m) and alpha (rad)");
  coning_aec_theory th;
  return coning_aec_theory_init(&th, p, NULL, err); /* its checks */
}

const coning_analysis coning_analysis_interface_theory = {
    .name = "interface_theory",
    .cite = "000 Eqs. (13)-(21)",
    .doc = "approximate theory: threshold and equilibrium cone angles, "
           "decay rate vs cone angle, (c, rho) fit, damper sizing",
    .settings = settings,
    .nsettings = CONING_COUNT(settings),
    .settings_size = sizeof(it_settings),
    .models = "aec_bearing",
    .check = it_check,
    .run = it_run,
};
