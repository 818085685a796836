/* src/analysis/missile/roll_resonance.c -- roll resonance lock-in, seed 003
 * Eqs. (49)-(50) and Fig. 8.
 *
 * The resonance curve Theta/Theta_T and phase phi against lambda = p/p_crit
 * for the deck's p_crit and zeta (resonance.csv/.png; phi in [0, 180] deg
 * and Eq. 50's principal value), the quasi-steady prediction of where the
 * roll rate settles (first zero of the roll equation with Eq. 49's
 * response, coning_missile_roll_final), and the integration of missile_roll
 * from the deck's initial roll rate (timeseries.csv) beside a reference run
 * with the CG offset removed (reference.csv), which passes through
 * resonance to p_ss. lockin.png: roll rate, Theta and phi histories; the
 * run's (lambda, Theta/Theta_T) path is drawn over the resonance curve. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_math.h>
#include "coning/analysis.h"
#include "coning/history.h"
#include "coning/coning_sc.h"
#include "coning/missile.h"
#include "coning/plot.h"
#include "coning/limits.h"
#include "coning/timeseries.h"

typedef struct {
  coning_run_settings run;
  int plots;
  double lambda_max;
  int n_curve;
  int reference;
  int boundary;
} rr_settings;

static const coning_param settings[] = {
    CONING_RUN_PARAMS(rr_settings, run),
    CONING_PARAM_BOOL(CONING_SEC_SETTINGS, rr_settings, plots, "plots", 1,
                      "write PNG and SVG plots"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, rr_settings, lambda_max,
                      "lambda_max", "1", 3.0, 0, 1e6, CONING_F_GT_MIN,
                      "resonance curve from lambda = 0 to this p/p_crit"),
    CONING_PARAM_INT(CONING_SEC_SETTINGS, rr_settings, n_curve, "n_curve", 1201,
                     3, 10000000, "points on the resonance curve"),
    CONING_PARAM_BOOL(CONING_SEC_SETTINGS, rr_settings, reference, "reference",
                      1, "also integrate the case without CG offset (y = 0)"),
    CONING_PARAM_BOOL(
        CONING_SEC_SETTINGS, rr_settings, boundary, "boundary", 0,
        "bisect (by integration) the largest drive rate p_ss and the smallest "
        "CG offset y that still lock in"),
};

enum { NB = 6 }; /* t, lambda, Theta deg, Theta/Theta_T, phi deg, p */

typedef struct {
  const coning_missile_params *p;
  coning_csv *csv;
  coning_timeseries *series; /* the job's in-memory series, or NULL */
  coning_err *err;
  double out[8], row[9];
  coning_history *h; /* for plots: t, lambda, Theta, Theta/T, phi, p */
  double last[8];
  int failed;
  void *ws; /* the integrator's model workspace */
} run_ctx;

static int sample(double t, const double y[], size_t dim, void *vc)
{
  run_ctx *x = vc;
  (void)dim;
  const coning_model *m = &coning_model_missile_roll;
  m->output(t, y, x->p, x->ws, x->out);
  memcpy(x->last, x->out, sizeof x->last);
  if (x->series &&
      coning_timeseries_append_t(x->series, t, x->out, m->noutputs, x->err)) {
    x->failed = 1;
    return -1;
  }
  if (x->csv) {
    if (coning_model_csv_row(x->csv, m, m->noutputs, t, x->out, x->row,
                             x->err)) {
      x->failed = 1;
      return -1;
    }
  }
  if (x->h) {
    const double r[NB] = {t,
                          x->out[4],
                          x->out[2] * 180.0 / M_PI,
                          x->out[5],
                          x->out[6] * 180.0 / M_PI,
                          x->out[3]};
    coning_history_add(x->h, r);
  }
  return 0;
}

/* Integrate missile_roll for parameters p; histories into x. series: the
 * job's in-memory series to fill (the case that writes timeseries.csv), or
 * NULL (the reference run). */
static int run_case(coning_job *job, const rr_settings *s,
                    const coning_missile_params *p, const char *csvname,
                    coning_timeseries *series, run_ctx *x, coning_err *err)
{
  const coning_model *m = &coning_model_missile_roll;
  coning_integ_opts o;
  coning_run_settings_opts(&s->run, &o);
  memset(x, 0, sizeof *x);
  x->p = p, x->err = err;
  int rc = CONING_OK;
  coning_integ *w = coning_integ_alloc(m, p, &o, err);
  if (!w) return err->code;
  x->ws = coning_integ_ws(w);
  if (series && (rc = coning_timeseries_begin_model(series, m, p, err)))
    goto out;
  x->series = series;
  if (job->out) {
    if ((rc = coning_model_csv_open(job->out, csvname, m, m->noutputs, &x->csv,
                                    err)))
      goto out;
    if (s->plots) {
      double ns = s->run.dt_out > 0 ? s->run.t_end / s->run.dt_out + 2 : 1e6;
      if (!(x->h = coning_history_alloc(NB, 20000, ns))) {
        rc = coning_errf(err, CONING_ENOMEM, "out of memory");
        goto out;
      }
    }
  }
  double y0[CONING_MSR_NSTATE], y1[CONING_MSR_NSTATE];
  if ((rc = m->init(p, y0, err))) goto out;
  coning_integ_stats st;
  coning_err ierr;
  coning_err_clear(&ierr);
  int irc = coning_integ_run(w, y0, sample, x, y1, &st, &ierr);
  if (x->failed) irc = err->code, ierr = *err;
  if (x->csv) {
    rc = coning_csv_end(x->csv, rc, err);
    x->csv = NULL;
  }
  if (irc) {
    *err = ierr;
    rc = irc;
  }
out:
  coning_csv_discard(x->csv);
  x->csv = NULL;
  coning_integ_free(w);
  return rc;
}

/* Does the roll rate lock in from p->p? By integration to t_end (sim) or
 * by the quasi-steady roll equation (coning_missile_roll_final). */
static int locks(const coning_missile_params *p, const coning_integ_opts *o,
                 int sim, int *res, coning_err *err)
{
  double lf;
  if (sim) {
    const coning_model *m = &coning_model_missile_roll;
    coning_integ *w = coning_integ_alloc(m, p, o, err);
    if (!w) return err->code;
    double y0[CONING_MSR_NSTATE], y1[CONING_MSR_NSTATE];
    int rc = m->init(p, y0, err);
    coning_integ_stats st;
    if (!rc) rc = coning_integ_run(w, y0, NULL, NULL, y1, &st, err);
    coning_integ_free(w);
    if (rc) return rc;
    lf = y1[CONING_MSR_P] / p->p_crit;
  } else {
    double pf;
    int rc = coning_missile_roll_final(p, p->p, &pf, err);
    if (rc) return rc;
    lf = pf / p->p_crit;
  }
  *res = coning_missile_locked(p, lf);
  return CONING_OK;
}

static void set_x(coning_missile_params *q, int which, double x)
{
  if (which) {
    q->y_cg = x;
    q->Ky = q->La * x / q->I_x;
  } else {
    q->p_ss = x;
  }
}

/* Bisect p_ss (which = 0) or y (1) between a locking value lo and an
 * escaping value hi to relative width 1e-5. */
static int bisect(coning_missile_params q, int which, int sim, double lo,
                  double hi, const coning_integ_opts *o, double *x,
                  coning_err *err)
{
  for (int it = 0; it < 60 && fabs(hi - lo) > 1e-5 * fabs(hi); it++) {
    const double mid = 0.5 * (lo + hi);
    set_x(&q, which, mid);
    int res, rc = locks(&q, o, sim, &res, err);
    if (rc) return rc;
    if (res)
      lo = mid;
    else
      hi = mid;
  }
  *x = 0.5 * (lo + hi);
  return CONING_OK;
}

/* Expand from x0 away from `base` (factor 2 per step) until the lock state
 * is `want`; NAN if not within 40 steps. */
static int bracket(coning_missile_params q, int which, int sim, double base,
                   double x0, int want, const coning_integ_opts *o, double *x,
                   coning_err *err)
{
  double v = x0;
  for (int k = 0; k < 40; k++) {
    set_x(&q, which, v);
    int res, rc = locks(&q, o, sim, &res, err);
    if (rc) return rc;
    if (res == want) {
      *x = v;
      return CONING_OK;
    }
    if (!which && v < base && v <= 0.0) break; /* p_ss = 0 tried last */
    v = base + 2.0 * (v - base);
    if (!which && v < base && v < 0.0) v = 0.0;
  }
  *x = NAN;
  return CONING_OK;
}

/* The lock-in boundary: the extreme drive rate p_ss and the smallest CG
 * offset y that still lock in from the deck's initial roll rate, by the
 * quasi-steady equation and by integration (same criterion). */
static int boundary(coning_job *job, const rr_settings *s,
                    const coning_missile_params *p, coning_err *err)
{
  coning_summary *S = job->summary;
  coning_integ_opts o;
  coning_run_settings_opts(&s->run, &o);
  o.dt_out = 0.0;
  const double pc = p->p_crit, dir = p->p_ss >= pc ? 1.0 : -1.0;
  static const char *const tag[2] = {"_quasi_steady", ""};
  for (int sim = 0; sim < 2; sim++) {
    char name[64];
    int rc;
    /* p_ss: locks just beyond resonance; escaping further out */
    double lo = pc * (1.0 + dir * p->zeta), hi = NAN, x = NAN;
    if ((rc = bracket(*p, 0, sim, pc, pc * (1.0 + dir * 2.0 * p->zeta), 0, &o,
                      &hi, err)))
      return rc;
    if (isfinite(hi) && (rc = bisect(*p, 0, sim, lo, hi, &o, &x, err)))
      return rc;
    snprintf(name, sizeof name, "p_ss_limit%s", tag[sim]);
    coning_summary_result(S, name, x / pc, "1",
                          sim ? "extreme drive rate p_ss/p_crit that still "
                                "locks in (bisection by integration)"
                              : "the same by the quasi-steady roll equation");
    /* y: escaping at 0, locking at some y > 0 */
    coning_missile_params q = *p;
    set_x(&q, 1, 0.0);
    int res;
    if ((rc = locks(&q, &o, sim, &res, err))) return rc;
    double y = NAN, yh = NAN;
    if (!res) {
      double y0 = p->y_cg > 0.0 ? p->y_cg : 1e-4;
      if ((rc = bracket(*p, 1, sim, 0.0, y0, 1, &o, &yh, err))) return rc;
      if (isfinite(yh) && (rc = bisect(*p, 1, sim, yh, 0.0, &o, &y, err)))
        return rc;
    }
    snprintf(name, sizeof name, "y_min%s", tag[sim]);
    coning_summary_result(S, name, y, "m",
                          sim ? "smallest CG offset that locks in at the "
                                "deck's p_ss (bisection by integration)"
                              : "the same by the quasi-steady roll equation");
  }
  return CONING_OK;
}

static int rr_run(coning_job *job, coning_err *err)
{
  const coning_case *c = job->c;
  const rr_settings *s = c->s;
  const coning_missile_params *p = c->p;
  coning_summary *S = job->summary;
  int rc = CONING_OK;
  run_ctx x, xr;
  memset(&x, 0, sizeof x);
  memset(&xr, 0, sizeof xr);
  double *curve = NULL;

  /* ---- Eqs. (49)-(50) constants ---- */
  const double z = p->zeta;
  coning_summary_result(S, "p_crit", p->p_crit, "rad/s",
                        "omega/(1 - mu)^1/2 (Eq. 49)");
  coning_summary_result(S, "p_crit_hz", p->p_crit / (2 * M_PI), "Hz", NULL);
  coning_summary_result(S, "zeta", z, "1",
                        "(nu - nu_m)/(2 omega (1-mu)^1/2): the model's");
  coning_summary_result(S, "zeta_paper", p->zeta_paper, "1",
                        "(nu - mu C_La*)/(2 omega (1-mu)^1/2): Eq. 49's, "
                        "equal without Magnus");
  coning_summary_result(S, "amplification_at_resonance", 1.0 / (2.0 * z), "1",
                        "Theta/Theta_T at lambda = 1: 1/(2 zeta)");
  if (z < M_SQRT1_2) {
    coning_summary_result(S, "lambda_peak", sqrt(1.0 - 2.0 * z * z), "1",
                          "lambda of the largest amplification");
    coning_summary_result(S, "amplification_peak",
                          1.0 / (2.0 * z * sqrt(1.0 - z * z)), "1", NULL);
  }
  coning_summary_result(S, "lambda_initial", p->p / p->p_crit, "1", NULL);
  coning_summary_result(S, "lambda_ss", p->p_ss / p->p_crit, "1",
                        "roll drive's steady p_ss / p_crit");

  /* ---- quasi-steady prediction ---- */
  double pf = NAN;
  if (p->roll_free) {
    if ((rc = coning_missile_roll_final(p, p->p, &pf, err))) return rc;
    coning_summary_result(S, "lambda_final_quasi_steady", pf / p->p_crit, "1",
                          "first zero of the quasi-steady roll equation");
  }

  /* ---- integration: the case and the reference without CG offset ---- */
  if ((rc = run_case(job, s, p, "timeseries.csv", job->series, &x, err)))
    goto out;
  const double lf = x.last[4];
  coning_summary_result(S, "lambda_final", lf, "1", "p/p_crit at t_end");
  coning_summary_result(S, "Theta_ratio_final", x.last[5], "1",
                        "Theta/Theta_T at t_end");
  coning_summary_result(S, "phi_final", x.last[6] * 180 / M_PI, "deg",
                        "lag of xi behind the trim at t_end");
  coning_summary_result(S, "Theta_final", x.last[2] * 180 / M_PI, "deg", NULL);
  const double lss = p->p_ss / p->p_crit;
  /* resonant: within the half-power band, Theta above 1/sqrt(2) of the
   * resonance amplification 1/(2 zeta) (|lambda - 1| < ~zeta); captured:
   * held off the drive's own steady rate by the asymmetry torque */
  double Af;
  coning_missile_resonance(lf, z, &Af, NULL);
  const int resonant = Af >= M_SQRT1_2 / (2.0 * z);
  const int captured =
      p->roll_free && fabs(lf - lss) > 1e-2 * fmax(1.0, fabs(lss));
  const int locked = captured && coning_missile_locked(p, lf);
  coning_summary_result(S, "Theta_ratio_eq49_final", Af, "1",
                        "Eq. (49) at lambda_final");
  char verdict[400];
  if (!p->roll_free)
    snprintf(verdict, sizeof verdict,
             "roll rate held at lambda = %.4g: Theta/Theta_T = %.4g (Eq. 49: "
             "%.4g)",
             p->p / p->p_crit, x.last[5], Af);
  else if (locked)
    snprintf(verdict, sizeof verdict,
             "roll resonance lock-in: p settles at %.4g p_crit (drive alone: "
             "%.4g p_crit), Theta amplified to %.3g Theta_T%s",
             lf, lss, x.last[5],
             resonant ? "" : " (on the shoulder of the resonance curve)");
  else if (resonant)
    snprintf(verdict, sizeof verdict,
             "steady at resonance: the drive's own roll rate %.4g p_crit is "
             "resonant",
             lss);
  else if (captured)
    snprintf(verdict, sizeof verdict,
             "held off resonance: the asymmetry torque stalls p at %.4g p_crit "
             "(drive alone: %.4g p_crit); Theta = %.3g Theta_T",
             lf, lss, x.last[5]);
  else
    snprintf(verdict, sizeof verdict,
             "no lock-in: p settles at %.4g p_crit, the drive's own rate", lf);
  coning_summary_result_text(S, "verdict", verdict);
  coning_summary_result(S, "locked_in", locked ? 1.0 : 0.0, "1",
                        "1: roll rate captured by resonance");
  coning_missile_params pr = *p;
  if (s->reference) {
    pr.y_cg = 0.0, pr.Ky = 0.0;
    if ((rc = run_case(job, s, &pr, "reference.csv", NULL, &xr, err))) goto out;
    coning_summary_result(S, "lambda_final_reference", xr.last[4], "1",
                          "p/p_crit at t_end without CG offset");
  }

  if (s->boundary && p->roll_free && p->theta_T > 0.0 &&
      (rc = boundary(job, s, p, err)))
    goto out;

  /* ---- the resonance curve ---- */
  const size_t n = (size_t)s->n_curve;
  if (!(curve = malloc(4 * n * sizeof *curve))) {
    rc = coning_errf(err, CONING_ENOMEM, "out of memory");
    goto out;
  }
  double *L = curve, *A = curve + n, *F = curve + 2 * n, *F50 = curve + 3 * n;
  for (size_t i = 0; i < n; i++) {
    double ph;
    L[i] = s->lambda_max * i / (n - 1.0);
    coning_missile_resonance(L[i], z, &A[i], &ph);
    F[i] = ph * 180.0 / M_PI;
    F50[i] = atan((2.0 * z * L[i]) / (1.0 - L[i] * L[i])) * 180.0 / M_PI;
  }
  if (job->out) {
    static const char *const names[] = {"lambda", "Theta_over_Theta_T", "phi",
                                        "phi_eq50_principal"};
    static const char *const units[] = {"1", "1", "deg", "deg"};
    coning_csv *csv;
    if ((rc = coning_csv_open(job->out, "resonance.csv", 4, names, units, &csv,
                              err)))
      goto out;
    for (size_t i = 0; i < n && !rc; i++) {
      double row[4] = {L[i], A[i], F[i], F50[i]};
      rc = coning_csv_row(csv, row, err);
    }
    rc = coning_csv_end(csv, rc, err);
  }
  const size_t hn = x.h ? coning_history_n(x.h) : 0;
  const size_t hrn = xr.h ? coning_history_n(xr.h) : 0;
  if (!rc && job->out && s->plots && hn > 1) {
    double *cx = coning_history_columns(x.h, NULL);
    double *cr = hrn ? coning_history_columns(xr.h, NULL) : NULL;
    if (!cx || (hrn && !cr)) {
      free(cx), free(cr);
      rc = coning_errf(err, CONING_ENOMEM, "out of memory");
      goto out;
    }
    coning_figure f;
    memset(&f, 0, sizeof f);
    f.title = "roll resonance, Eqs. (49)-(50)";
    f.npanels = 2;
    f.panel[0] = (coning_panel){.title = "amplification Theta/Theta_T",
                                .xlabel = "lambda = p/p_crit",
                                .ylabel = "Theta/Theta_T",
                                .xmin = 0,
                                .xmax = s->lambda_max,
                                .ymin = 0,
                                .ymax = 1.25 / (2.0 * z)};
    f.panel[0].series[0] = (coning_series){L, A, n, "Eq. (49)", 0};
    f.panel[0].series[1] =
        (coning_series){cx + hn, cx + 3 * hn, hn, "this run", 1};
    f.panel[0].nseries = 2;
    f.panel[1] = (coning_panel){.title = "phase of xi behind the trim",
                                .xlabel = "lambda = p/p_crit",
                                .ylabel = "phi (deg)"};
    f.panel[1].series[0] = (coning_series){L, F, n, "atan2 (0-180 deg)", 0};
    f.panel[1].series[1] =
        (coning_series){L, F50, n, "Eq. (50) principal value", 2};
    f.panel[1].series[2] =
        (coning_series){cx + hn, cx + 4 * hn, hn, "this run", 1};
    f.panel[1].nseries = 3;
    coning_plot_fit_legends(&f);
    rc = coning_plot_write(&f, job->out, "resonance", err);
    if (!rc) {
      memset(&f, 0, sizeof f);
      f.title = "roll rate and angle of attack through resonance";
      f.npanels = 3;
      f.panel[0] = (coning_panel){
          .title = "roll rate", .xlabel = "t (s)", .ylabel = "p / p_crit"};
      f.panel[0].series[0] =
          (coning_series){cx, cx + hn, hn, "with CG offset y", 0};
      if (hrn > 1)
        f.panel[0].series[1] =
            (coning_series){cr, cr + hrn, hrn, "y = 0 (reference)", 2};
      f.panel[0].nseries = hrn > 1 ? 2 : 1;
      f.panel[1] = (coning_panel){.title = "total angle of attack",
                                  .xlabel = "t (s)",
                                  .ylabel = "Theta (deg)"};
      f.panel[1].series[0] =
          (coning_series){cx, cx + 2 * hn, hn, "with CG offset y", 0};
      if (hrn > 1)
        f.panel[1].series[1] =
            (coning_series){cr, cr + 2 * hrn, hrn, "y = 0 (reference)", 2};
      f.panel[1].nseries = hrn > 1 ? 2 : 1;
      f.panel[2] = (coning_panel){.title = "phase lag of xi behind the trim",
                                  .xlabel = "t (s)",
                                  .ylabel = "phi (deg)"};
      f.panel[2].series[0] = (coning_series){cx, cx + 4 * hn, hn, NULL, 0};
      f.panel[2].nseries = 1;
      coning_plot_fit_legends(&f);
      rc = coning_plot_write(&f, job->out, "lockin", err);
    }
    free(cx), free(cr);
  }
out:
  free(curve);
  coning_history_free(x.h);
  coning_history_free(xr.h);
  return rc;
}

const coning_analysis coning_analysis_roll_resonance = {
    .name = "roll_resonance",
    .cite = "003 Eqs. (49)-(50), Fig. 8",
    .doc = "resonance amplification and phase vs p/p_crit; roll rate and "
           "angle of attack through lock-in",
    .settings = settings,
    .nsettings = CONING_COUNT(settings),
    .settings_size = sizeof(rr_settings),
    .models = "missile_roll",
    .check = NULL,
    .run = rr_run,
};
