/* src/analysis/projectile/trajectory.c -- a spinning projectile's flight from the
 * muzzle to impact (or to a given range) with projectile_6dof, and the
 * linear theory along it (McCoy, Modern Exterior Ballistics ch. 9-10;
 * docs/projectile.md sec. 11).
 *
 * Streams DIR/trajectory.csv (t and every output of the model in display
 * units: range, drift, altitude, speed, Mach, total yaw and its components,
 * spin, the local S_g, S_d, stability margin, arm damping and frequencies,
 * yaw of repose). The end is found exactly: when a sample lies past the
 * ground (descending) or the range, the state of the sample before is
 * integrated again to the crossing by Newton's method on z(t) or x(t)
 * (each iterate a short run of the same integrator; converged to 1e-12 s).
 * Results: time of flight, range, drift, impact speed, angle and spin, the
 * summit, the largest yaw, the muzzle and least S_g, S_d, margin and the
 * verdict along the flight, the yaw of repose at the summit against the
 * 6-DOF's yaw there, integration counts. Plots: the stability diagram
 * (S_d against 1/S_g, the stable region below the parabola 1/S_g =
 * S_d(2 - S_d) shaded, the flight's path on it), S_g and S_d against time,
 * the epicycle, total yaw against time with the yaw of repose, and the
 * trajectory. A flight leaving the aerodynamic table or the atmosphere
 * stops with an input error (exit 2) naming the Mach or altitude reached;
 * what was computed up to there is kept. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "coning/analysis.h"
#include "coning/plot.h"
#include "coning/projectile.h"
#include "coning/timeseries.h"

typedef struct {
  coning_run_settings run;
  double range_max; /* m; NAN: to impact */
  int plots;
} traj_settings;

static const coning_param settings[] = {
    CONING_PARAM_ENUM(CONING_SEC_SETTINGS, traj_settings, run.method, "method",
                      CONING_INTEG_CHOICES, 0,
                      "integration method (GSL odeiv2)"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, traj_settings, run.rtol, "rtol", "1",
                      1e-8, 0, 1, CONING_F_GT_MIN, "relative tolerance"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, traj_settings, run.atol, "atol", "1",
                      1e-9, 0, 1e300, 0, "absolute tolerance (state units)"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, traj_settings, run.h0, "h0", "s", 0,
                      0, 1e300, 0, "first step (0: automatic)"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, traj_settings, run.hmax, "h_max",
                      "s", 0, 0, 1e300, 0, "largest step (0: none)"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, traj_settings, run.hmin, "h_min",
                      "s", 0, 0, 1e300, 0,
                      "step below which integration fails (0: auto)"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, traj_settings, run.t_end, "t_end",
                      "s", 300.0, 0, 1e300, CONING_F_GT_MIN,
                      "longest flight (the run ends at impact)"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, traj_settings, run.dt_out, "dt_out",
                      "s", 0.005, 0, 1e300, 0,
                      "output interval (0: every step); the fast arm of a "
                      "shell turns at 20-30 Hz"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, traj_settings, range_max,
                      "range_max", "m", NAN, 0, INFINITY,
                      CONING_F_GT_MIN | CONING_F_DERIVED_OK,
                      "stop at this downrange distance (default: impact)"),
    CONING_PARAM_BOOL(CONING_SEC_SETTINGS, traj_settings, plots, "plots", 1,
                      "write PNG and SVG plots"),
};

/* plot columns kept per sample */
enum {
  B_T = 0,
  B_RANGE,
  B_DRIFT,
  B_ALT,
  B_YAW,
  B_YR,
  B_YU,
  B_SG,
  B_SD,
  B_ISG,
  B_RR,
  B_RU,
  B_RC,
  B_MARGIN,
  NB
};
enum { PLOT_CAP = 1 << 17 };

typedef struct {
  const coning_projectile_params *p;
  coning_projectile_ws *ws; /* the integrator's model workspace */
  const traj_settings *s;
  coning_csv *csv;
  coning_timeseries *series; /* job->series: the rows of trajectory.csv, SI */
  coning_err *err;
  double out[CONING_P6_NOUT];
  double row[1 + CONING_P6_NOUT];
  int failed;
  /* the end: crossing detected between the previous sample and this one */
  double t_prev, y_prev[CONING_P6_NSTATE];
  int have_prev, cross; /* cross: 1 ground, 2 range */
  int ascended;         /* the flight has risen above the ground level */
  /* extremes */
  double summit_z, summit_t, summit_x;
  double yaw_max, yaw_max_t, yaw_summit, yr_summit, rr_summit, rc_summit;
  double sg_min, sg_min_t, margin_min, margin_min_t, mach_max, mach_min;
  double sd_min, sd_max;
  int unstable;      /* a sample with margin < 0 or H <= 0 */
  double t_unstable; /* first such sample */
  double muzzle[CONING_P6_NOUT];
  size_t nsamp;
  /* plot buffer */
  double *pb;
  size_t pn, pstride, pcount;
} traj_ctx;

static void keep(traj_ctx *x, double t)
{
  const double *o = x->out;
  const double d = 180.0 / M_PI;
  if (o[CONING_P6_O_ALT] > x->summit_z)
    x->summit_z = o[CONING_P6_O_ALT], x->summit_t = t,
    x->summit_x = o[CONING_P6_O_RANGE], x->yaw_summit = o[CONING_P6_O_YAW],
    x->yr_summit = o[CONING_P6_O_YAW_RIGHT],
    x->rr_summit = o[CONING_P6_O_REP_RIGHT],
    x->rc_summit = o[CONING_P6_O_REP_CLASSIC];
  if (o[CONING_P6_O_YAW] > x->yaw_max)
    x->yaw_max = o[CONING_P6_O_YAW], x->yaw_max_t = t;
  if (o[CONING_P6_O_SG] < x->sg_min)
    x->sg_min = o[CONING_P6_O_SG], x->sg_min_t = t;
  if (o[CONING_P6_O_MARGIN] < x->margin_min)
    x->margin_min = o[CONING_P6_O_MARGIN], x->margin_min_t = t;
  x->sd_min = fmin(x->sd_min, o[CONING_P6_O_SD]);
  x->sd_max = fmax(x->sd_max, o[CONING_P6_O_SD]);
  x->mach_max = fmax(x->mach_max, o[CONING_P6_O_MACH]);
  x->mach_min = fmin(x->mach_min, o[CONING_P6_O_MACH]);
  /* stable: H > 0 (both arms damped on average) and inside the parabola;
   * the margin alone misses H <= 0, whose sign is that of lambda_F +
   * lambda_S = -H V/d */
  const int st = o[CONING_P6_O_MARGIN] > 0 &&
                 o[CONING_P6_O_LAMF] + o[CONING_P6_O_LAMS] < 0;
  if (!st && !x->unstable) x->unstable = 1, x->t_unstable = t;
  if (x->nsamp == 0) memcpy(x->muzzle, o, sizeof x->muzzle);
  x->nsamp++;
  if (!x->pb) return;
  if (x->pcount++ % x->pstride) return;
  if (x->pn == PLOT_CAP) { /* thin to every other sample */
    for (size_t k = 0; k < PLOT_CAP / 2; k++)
      memcpy(x->pb + k * NB, x->pb + 2 * k * NB, NB * sizeof *x->pb);
    x->pn = PLOT_CAP / 2;
    x->pstride *= 2;
  }
  double *r = x->pb + NB * x->pn++;
  r[B_T] = t;
  r[B_RANGE] = o[CONING_P6_O_RANGE] / 1000.0;
  r[B_DRIFT] = o[CONING_P6_O_DRIFT];
  r[B_ALT] = o[CONING_P6_O_ALT] / 1000.0;
  r[B_YAW] = o[CONING_P6_O_YAW] * d;
  r[B_YR] = o[CONING_P6_O_YAW_RIGHT] * d;
  r[B_YU] = o[CONING_P6_O_YAW_UP] * d;
  r[B_SG] = o[CONING_P6_O_SG];
  r[B_SD] = o[CONING_P6_O_SD];
  r[B_ISG] = 1.0 / o[CONING_P6_O_SG];
  r[B_RR] = o[CONING_P6_O_REP_RIGHT] * d;
  r[B_RU] = o[CONING_P6_O_REP_UP] * d;
  r[B_RC] = o[CONING_P6_O_REP_CLASSIC] * d;
  r[B_MARGIN] = o[CONING_P6_O_MARGIN];
}

static int write_row(traj_ctx *x, double t)
{
  if (x->series && coning_timeseries_append_t(x->series, t, x->out,
                                              CONING_P6_NOUT, x->err)) {
    x->failed = 1;
    return -1;
  }
  if (!x->csv) return 0;
  const coning_model *m = &coning_model_projectile_6dof;
  x->row[0] = t;
  for (size_t i = 0; i < CONING_P6_NOUT; i++)
    x->row[1 + i] = x->out[i] * m->outputs[i].scale;
  if (coning_csv_row(x->csv, x->row, x->err)) {
    x->failed = 1;
    return -1;
  }
  return 0;
}

static int sample(double t, const double y[], size_t dim, void *vc)
{
  traj_ctx *x = vc;
  const coning_projectile_params *p = x->p;
  (void)dim;
  /* past the end? then stop before recording this sample: the end state
   * is found from the previous one */
  if (x->have_prev) {
    const double zg = p->z_ground;
    if (y[CONING_P6_Z] > zg) x->ascended = 1;
    if (!isnan(x->s->range_max) && y[CONING_P6_X] >= x->s->range_max) {
      x->cross = 2;
      return CONING_STOP;
    }
    if (y[CONING_P6_Z] < zg && y[CONING_P6_VZ] < 0 &&
        (x->ascended || y[CONING_P6_Z] < x->y_prev[CONING_P6_Z])) {
      x->cross = 1;
      return CONING_STOP;
    }
  }
  coning_model_projectile_6dof.output(t, y, p, x->ws, x->out);
  keep(x, t);
  if (write_row(x, t)) return -1;
  x->t_prev = t;
  memcpy(x->y_prev, y, sizeof x->y_prev);
  x->have_prev = 1;
  return 0;
}

/* Integrate from (t0, y0) for tau, into y. */
static int advance(const coning_case *c, const traj_settings *s, double t0,
                   const double y0[], double tau, double y[],
                   unsigned long *nfev, coning_err *err)
{
  coning_integ_opts o;
  coning_run_settings_opts(&s->run, &o);
  o.t0 = t0;
  o.t_end = t0 + tau;
  o.dt_out = 0;
  o.h0 = fmin(tau, 1e-3);
  coning_integ *w = coning_integ_alloc(c->model, c->p, &o, err);
  if (!w) return err->code;
  coning_integ_stats st;
  int rc = coning_integ_run(w, y0, NULL, NULL, y, &st, err);
  *nfev += st.nfev;
  coning_integ_free(w);
  return rc;
}

/* The crossing of the ground (k = Z, rate VZ) or range (X, VX) after the
 * previous sample, by Newton on tau with the integrated state. */
static int find_end(const coning_case *c, const traj_settings *s, traj_ctx *x,
                    double dt, double *t_end, double y[], unsigned long *nfev,
                    coning_err *err)
{
  const int k = x->cross == 1 ? CONING_P6_Z : CONING_P6_X;
  const int kv = x->cross == 1 ? CONING_P6_VZ : CONING_P6_VX;
  const double target = x->cross == 1 ? x->p->z_ground : x->s->range_max;
  /* first guess: straight line at the previous sample's rate */
  double tau = (target - x->y_prev[k]) / x->y_prev[kv];
  if (!(tau > 0.0) || !(tau < 4.0 * dt)) tau = 0.5 * dt;
  int rc = CONING_OK;
  for (int it = 0; it < 30; it++) {
    if ((rc = advance(c, s, x->t_prev, x->y_prev, tau, y, nfev, err)))
      return rc;
    const double dtau = (y[k] - target) / y[kv];
    tau -= dtau;
    if (fabs(dtau) < 1e-12 * fmax(1.0, x->t_prev)) break;
  }
  if ((rc = advance(c, s, x->t_prev, x->y_prev, tau, y, nfev, err))) return rc;
  *t_end = x->t_prev + tau;
  return CONING_OK;
}

static void results(coning_summary *S, const traj_ctx *x, const double *oi,
                    double t_end, int ended, const coning_projectile_params *p)
{
  const double d = 180.0 / M_PI;
  const double *m = x->muzzle;
  coning_summary_result(S, "time_of_flight", ended ? t_end : NAN, "s",
                        ended == 1 ? "to impact" : "to range_max");
  coning_summary_result(S, "t_reached", t_end, "s", NULL);
  coning_summary_result(S, "range", oi[CONING_P6_O_RANGE], "m",
                        "downrange distance at the end");
  coning_summary_result(S, "drift", oi[CONING_P6_O_DRIFT], "m",
                        "right of the line of fire at the end");
  coning_summary_result(S, "impact_speed", oi[CONING_P6_O_SPEED], "m/s", NULL);
  coning_summary_result(S, "impact_mach", oi[CONING_P6_O_MACH], "1", NULL);
  coning_summary_result(S, "impact_angle", -oi[CONING_P6_O_THETA] * d, "deg",
                        "angle of fall below the horizontal");
  coning_summary_result(S, "impact_spin", oi[CONING_P6_O_SPIN], "rad/s", NULL);
  coning_summary_result(S, "impact_spin_ratio", oi[CONING_P6_O_SPIN] / p->p0,
                        "1", "spin at the end / muzzle spin");
  coning_summary_result(S, "impact_yaw", oi[CONING_P6_O_YAW] * d, "deg", NULL);
  coning_summary_result(S, "summit_altitude", x->summit_z, "m", NULL);
  coning_summary_result(S, "summit_time", x->summit_t, "s", NULL);
  coning_summary_result(S, "summit_range", x->summit_x, "m", NULL);
  coning_summary_result(S, "yaw_max", x->yaw_max * d, "deg",
                        "largest total yaw in the flight");
  coning_summary_result(S, "yaw_max_time", x->yaw_max_t, "s", NULL);
  coning_summary_result(S, "yaw_summit", x->yaw_summit * d, "deg",
                        "total yaw at the summit");
  coning_summary_result(S, "yaw_right_summit", x->yr_summit * d, "deg",
                        "6-DOF yaw right of the trajectory at the summit");
  coning_summary_result(S, "repose_right_summit", x->rr_summit * d, "deg",
                        "linear yaw of repose there, P G/(M + iPT) (right)");
  coning_summary_result(S, "repose_classical_summit", x->rc_summit * d, "deg",
                        "2 I_x p g cos(theta)/(rho S d v^3 C_Ma) there");
  coning_summary_result(S, "mach_muzzle", m[CONING_P6_O_MACH], "1", NULL);
  coning_summary_result(S, "mach_max", x->mach_max, "1", NULL);
  coning_summary_result(S, "mach_min", x->mach_min, "1", NULL);
  coning_summary_result(S, "S_g_muzzle", m[CONING_P6_O_SG], "1", NULL);
  coning_summary_result(S, "S_d_muzzle", m[CONING_P6_O_SD], "1", NULL);
  coning_summary_result(S, "margin_muzzle", m[CONING_P6_O_MARGIN], "1",
                        "S_d(2 - S_d) - 1/S_g at the muzzle");
  coning_summary_result(S, "lambda_F_muzzle", m[CONING_P6_O_LAMF], "1/s", NULL);
  coning_summary_result(S, "lambda_S_muzzle", m[CONING_P6_O_LAMS], "1/s", NULL);
  coning_summary_result(S, "omega_F_muzzle", m[CONING_P6_O_OMF], "rad/s", NULL);
  coning_summary_result(S, "omega_S_muzzle", m[CONING_P6_O_OMS], "rad/s", NULL);
  coning_summary_result(S, "repose_muzzle", m[CONING_P6_O_REP_CLASSIC] * d,
                        "deg", "classical yaw of repose at the muzzle");
  coning_summary_result(S, "decel_muzzle", m[CONING_P6_O_DECEL] / 9.80665, "1",
                        "deceleration along the path at the muzzle, in g");
  coning_summary_result(S, "S_g_min", x->sg_min, "1", NULL);
  coning_summary_result(S, "S_g_min_time", x->sg_min_t, "s", NULL);
  coning_summary_result(S, "S_d_min", x->sd_min, "1", NULL);
  coning_summary_result(S, "S_d_max", x->sd_max, "1", NULL);
  coning_summary_result(S, "margin_min", x->margin_min, "1", NULL);
  coning_summary_result(S, "margin_min_time", x->margin_min_t, "s", NULL);
  coning_summary_result(S, "stable_throughout", x->unstable ? 0.0 : 1.0, "1",
                        "1: H > 0 and 1/S_g < S_d(2 - S_d) at every sample");
  char v[400];
  if (!x->unstable)
    snprintf(v, sizeof v,
             "gyroscopically and dynamically stable along the whole flight "
             "(least S_g %.4g at %.4g s, least margin %.4g at %.4g s)",
             x->sg_min, x->sg_min_t, x->margin_min, x->margin_min_t);
  else
    snprintf(v, sizeof v,
             "linear theory unstable from t = %.4g s (least S_g %.4g, least "
             "margin S_d(2 - S_d) - 1/S_g %.4g at %.4g s)",
             x->t_unstable, x->sg_min, x->margin_min, x->margin_min_t);
  coning_summary_result_text(S, "verdict", v);
}

/* The first t_epi seconds again, sampled at 1/40 of the fast arm's period
 * (the deck's dt_out may alias it): yaw right, up and the repose, deg. */
typedef struct {
  const coning_projectile_params *p;
  void *ws;
  double *v; /* 4 per sample */
  size_t n, cap;
} early_ctx;

static int early_sample(double t, const double y[], size_t dim, void *vc)
{
  early_ctx *e = vc;
  double out[CONING_P6_NOUT];
  const double d = 180.0 / M_PI;
  (void)dim;
  if (e->n == e->cap) return CONING_STOP;
  coning_model_projectile_6dof.output(t, y, e->p, e->ws, out);
  double *r = e->v + 4 * e->n++;
  r[0] = out[CONING_P6_O_YAW_RIGHT] * d, r[1] = out[CONING_P6_O_YAW_UP] * d;
  r[2] = out[CONING_P6_O_REP_RIGHT] * d, r[3] = out[CONING_P6_O_REP_UP] * d;
  return 0;
}

static int early_epicycle(const coning_job *job, double t_epi, double dt,
                          early_ctx *e, coning_err *err)
{
  const coning_case *c = job->c;
  const traj_settings *s = c->s;
  coning_integ_opts o;
  coning_run_settings_opts(&s->run, &o);
  o.t_end = t_epi;
  o.dt_out = dt;
  e->p = c->p;
  e->cap = (size_t)(t_epi / dt) + 2;
  if (!(e->v = malloc(4 * e->cap * sizeof *e->v)))
    return coning_errf(err, CONING_ENOMEM, "out of memory");
  coning_integ *w = coning_integ_alloc(c->model, c->p, &o, err);
  if (!w) return err->code;
  e->ws = coning_integ_ws(w);
  double y0[CONING_P6_NSTATE];
  int rc = c->model->init(c->p, y0, err);
  if (!rc) rc = coning_integ_run(w, y0, early_sample, e, NULL, NULL, err);
  coning_integ_free(w);
  return rc;
}

static int plots(coning_job *job, const traj_ctx *x, coning_err *err)
{
  const size_t n = x->pn;
  if (n < 2) return CONING_OK;
  double *col = malloc(NB * n * sizeof *col);
  if (!col) return coning_errf(err, CONING_ENOMEM, "out of memory");
  for (size_t j = 0; j < NB; j++)
    for (size_t k = 0; k < n; k++)
      col[j * n + k] = x->pb[k * NB + j];
#define C(j) (col + (size_t)(j)*n)
  /* the smooth curves (stability factors, repose, trajectory) at most
   * every k-th sample, k to keep about 2000; the yaw keeps every sample */
  const size_t k = n > 2000 ? n / 2000 : 1;
  const size_t nd = (n - 1) / k + 1 + ((n - 1) % k != 0);
  double *dcol = malloc(NB * nd * sizeof *dcol);
  if (!dcol) {
    free(col);
    return coning_errf(err, CONING_ENOMEM, "out of memory");
  }
  for (size_t j = 0; j < NB; j++) {
    size_t m = 0;
    for (size_t i = 0; i < n; i += k)
      dcol[j * nd + m++] = C(j)[i];
    if (m < nd) dcol[j * nd + m++] = C(j)[n - 1];
  }
#define D(j) (dcol + (size_t)(j)*nd)
  int rc;
  coning_figure f;
  const char *who = job->c->deck ? coning_deck_file(job->c->deck) : "";
  char title[600];

  /* ---- the stability diagram ---- */
  enum { NP = 201 };
  double px[NP + 2], py[NP + 2], lx[NP], ly[NP];
  for (int i = 0; i < NP; i++) {
    const double sd = 2.0 * i / (NP - 1.0);
    lx[i] = px[i] = sd;
    ly[i] = py[i] = sd * (2.0 - sd);
  }
  double xmin = -0.25, xmax = 2.25, ymax = 1.15;
  for (size_t k = 0; k < n; k++) {
    if (isfinite(C(B_SD)[k])) {
      xmin = fmin(xmin, C(B_SD)[k] - 0.1);
      xmax = fmax(xmax, C(B_SD)[k] + 0.1);
    }
    if (isfinite(C(B_ISG)[k])) ymax = fmax(ymax, 1.08 * C(B_ISG)[k]);
  }
  double mx = C(B_SD)[0], my = C(B_ISG)[0];
  double ex = C(B_SD)[n - 1], ey = C(B_ISG)[n - 1];
  memset(&f, 0, sizeof f);
  coning_plot_title(job->c->model->name, "stability diagram", who, title,
                    sizeof title);
  f.title = title;
  f.npanels = 1, f.width = 1000, f.height = 760;
  f.panel[0] = (coning_panel){
      .title =
          "stable below the parabola, with H > 0; above it the slow (S_d < 1) "
          "or fast arm grows",
      .xlabel = "dynamic stability factor S_d",
      .ylabel = "1/S_g (gyroscopic)",
      .xmin = xmin,
      .xmax = xmax,
      .ymin = -0.05,
      .ymax = ymax};
  f.panel[0].series[0] =
      (coning_series){px, py, NP, "stable region", CONING_PLOT_FILL};
  f.panel[0].series[1] =
      (coning_series){lx, ly, NP, "1/S_g = S_d(2 - S_d)", CONING_PLOT_COLOR(1)};
  f.panel[0].series[2] = (coning_series){D(B_SD), D(B_ISG), nd, "the flight",
                                         CONING_PLOT_COLOR(2)};
  f.panel[0].series[3] =
      (coning_series){&mx, &my, 1, "muzzle", 1 | CONING_PLOT_COLOR(3)};
  f.panel[0].series[4] = (coning_series){
      &ex, &ey, 1, x->cross == 2 ? "range_max" : "end of flight",
      1 | CONING_PLOT_COLOR(6)};
  f.panel[0].nseries = 5;
  f.panel[0].legend = CONING_LEGEND_TOP_RIGHT;
  if ((rc = coning_plot_write(&f, job->out, "stability", err))) goto out;

  /* ---- S_g, S_d against time ---- */
  memset(&f, 0, sizeof f);
  coning_plot_title(job->c->model->name, "stability factors along the flight",
                    who, title, sizeof title);
  f.title = title;
  f.npanels = 3;
  f.panel[0] = (coning_panel){.title = "gyroscopic stability factor",
                              .xlabel = "t (s)",
                              .ylabel = "S_g"};
  f.panel[0].series[0] = (coning_series){D(B_T), D(B_SG), nd, "S_g", 0};
  f.panel[0].nseries = 1;
  f.panel[1] = (coning_panel){
      .title = "dynamic stability factor", .xlabel = "t (s)", .ylabel = "S_d"};
  f.panel[1].series[0] = (coning_series){D(B_T), D(B_SD), nd, "S_d", 0};
  f.panel[1].nseries = 1;
  f.panel[2] = (coning_panel){.title = "stability margin S_d(2 - S_d) - 1/S_g "
                                       "(> 0: stable)",
                              .xlabel = "t (s)",
                              .ylabel = "margin"};
  f.panel[2].series[0] = (coning_series){D(B_T), D(B_MARGIN), nd, "margin", 0};
  f.panel[2].nseries = 1;
  if ((rc = coning_plot_write(&f, job->out, "stability_factors", err)))
    goto out;

  /* ---- epicycle: the start at equal scales, then the whole flight ---- */
  const double lmin = fmin(fabs(x->muzzle[CONING_P6_O_LAMF]),
                           fabs(x->muzzle[CONING_P6_O_LAMS]));
  const double t_epi = fmin(C(B_T)[n - 1], fmax(0.5, 3.0 / lmin));
  const double Tf = 2.0 * M_PI / fmax(fabs(x->muzzle[CONING_P6_O_OMF]), 1e-3);
  early_ctx e;
  memset(&e, 0, sizeof e);
  rc = early_epicycle(job, t_epi, fmin(Tf / 40.0, t_epi / 200.0), &e, err);
  if (rc) {
    free(e.v);
    goto out;
  }
  double *er = e.v; /* columns from the rows: right, up, repose right, up */
  double *ec = malloc(4 * e.n * sizeof *ec);
  if (!ec) {
    free(e.v);
    rc = coning_errf(err, CONING_ENOMEM, "out of memory");
    goto out;
  }
  for (size_t i = 0; i < e.n; i++)
    for (int j = 0; j < 4; j++)
      ec[j * e.n + i] = er[4 * i + j];
  memset(&f, 0, sizeof f);
  coning_plot_title(job->c->model->name, "epicycle", who, title, sizeof title);
  f.title = title;
  f.npanels = 2, f.width = 900, f.height = 1300;
  char t0[160];
  snprintf(t0, sizeof t0,
           "axis about the velocity, the first %.3g s (3 e-foldings of the "
           "slower arm), equal scales",
           t_epi);
  f.panel[0] = (coning_panel){.title = t0,
                              .xlabel = "yaw right (deg)",
                              .ylabel = "yaw up (deg)",
                              .equal = 1};
  f.panel[0].series[0] =
      (coning_series){ec, ec + e.n, e.n, "6-DOF", CONING_PLOT_COLOR(2)};
  f.panel[0].series[1] =
      (coning_series){ec + 2 * e.n, ec + 3 * e.n, e.n, "yaw of repose (linear)",
                      2 | CONING_PLOT_COLOR(3)};
  f.panel[0].nseries = 2;
  /* the rest of the flight, where the axis follows the yaw of repose */
  size_t ne = 0;
  while (ne + 1 < n && C(B_T)[ne] < t_epi)
    ne++;
  size_t nde = 0;
  while (nde + 1 < nd && D(B_T)[nde] < t_epi)
    nde++;
  char t1[160];
  snprintf(t1, sizeof t1,
           "from %.3g s to the end: the axis follows the yaw of repose",
           C(B_T)[ne]);
  f.panel[1] = (coning_panel){
      .title = t1, .xlabel = "yaw right (deg)", .ylabel = "yaw up (deg)"};
  f.panel[1].series[0] = (coning_series){C(B_YR) + ne, C(B_YU) + ne, n - ne,
                                         "6-DOF", CONING_PLOT_COLOR(2)};
  f.panel[1].series[1] =
      (coning_series){D(B_RR) + nde, D(B_RU) + nde, nd - nde,
                      "yaw of repose (linear)", 2 | CONING_PLOT_COLOR(3)};
  f.panel[1].nseries = 2;
  coning_plot_fit_legends(&f);
  rc = coning_plot_write(&f, job->out, "epicycle", err);
  free(ec);
  free(e.v);
  if (rc) goto out;

  /* ---- total yaw ---- */
  memset(&f, 0, sizeof f);
  coning_plot_title(job->c->model->name, "total yaw", who, title, sizeof title);
  f.title = title;
  f.npanels = 2;
  f.panel[0] = (coning_panel){.title = "total yaw and the yaw of repose",
                              .xlabel = "t (s)",
                              .ylabel = "yaw (deg)"};
  f.panel[0].series[0] =
      (coning_series){C(B_T), C(B_YAW), n, "total yaw (6-DOF)", 0};
  f.panel[0].series[1] =
      (coning_series){D(B_T), D(B_RC), nd, "yaw of repose (classical)", 2};
  f.panel[0].nseries = 2;
  f.panel[1] = (coning_panel){
      .title = "components", .xlabel = "t (s)", .ylabel = "yaw (deg)"};
  f.panel[1].series[0] = (coning_series){C(B_T), C(B_YR), n, "right", 0};
  f.panel[1].series[1] = (coning_series){C(B_T), C(B_YU), n, "up", 0};
  f.panel[1].nseries = 2;
  coning_plot_fit_legends(&f);
  if ((rc = coning_plot_write(&f, job->out, "yaw", err))) goto out;

  /* ---- trajectory ---- */
  memset(&f, 0, sizeof f);
  coning_plot_title(job->c->model->name, "trajectory", who, title,
                    sizeof title);
  f.title = title;
  f.npanels = 2;
  f.panel[0] = (coning_panel){
      .title = "altitude", .xlabel = "range (km)", .ylabel = "altitude (km)"};
  f.panel[0].series[0] = (coning_series){D(B_RANGE), D(B_ALT), nd, NULL, 0};
  f.panel[0].nseries = 1;
  f.panel[1] = (coning_panel){.title = "drift (right of the line of fire)",
                              .xlabel = "range (km)",
                              .ylabel = "drift (m)"};
  f.panel[1].series[0] = (coning_series){D(B_RANGE), D(B_DRIFT), nd, NULL, 0};
  f.panel[1].nseries = 1;
  rc = coning_plot_write(&f, job->out, "trajectory", err);
#undef C
#undef D
out:
  free(dcol);
  free(col);
  return rc;
}

static int traj_run(coning_job *job, coning_err *err)
{
  const coning_case *c = job->c;
  const traj_settings *s = c->s;
  const coning_projectile_params *p = c->p;
  const coning_model *m = c->model;
  coning_summary *S = job->summary;
  traj_ctx x;
  memset(&x, 0, sizeof x);
  x.p = p, x.s = s, x.err = err;
  x.summit_z = x.yaw_max = x.mach_max = x.sd_max = -INFINITY;
  x.sg_min = x.margin_min = x.mach_min = x.sd_min = INFINITY;
  x.pstride = 1;
  int rc = CONING_OK;
  coning_integ_opts o;
  coning_run_settings_opts(&s->run, &o);
  coning_integ *w = coning_integ_alloc(m, p, &o, err);
  if (!w) return err->code;
  x.ws = coning_integ_ws(w);
  if (job->out) {
    const char *names[1 + CONING_P6_NOUT], *units[1 + CONING_P6_NOUT];
    names[0] = "t", units[0] = "s";
    for (size_t i = 0; i < m->noutputs; i++) {
      names[1 + i] = m->outputs[i].name;
      units[1 + i] =
          *m->outputs[i].disp ? m->outputs[i].disp : m->outputs[i].unit;
    }
    if ((rc = coning_csv_open(job->out, "trajectory.csv", 1 + m->noutputs,
                              names, units, &x.csv, err)) ||
        (rc = coning_model_csv_describe(x.csv, m->outputs, m->noutputs, err)))
      goto out;
    if (s->plots && !(x.pb = malloc(NB * PLOT_CAP * sizeof *x.pb))) {
      rc = coning_errf(err, CONING_ENOMEM, "out of memory");
      goto out;
    }
  }
  if (job->series &&
      (rc = coning_timeseries_begin_model(job->series, m, p, err)))
    goto out;
  x.series = job->series;
  double y0[CONING_P6_NSTATE], y1[CONING_P6_NSTATE], ye[CONING_P6_NSTATE];
  if ((rc = m->init(p, y0, err))) goto out;
  coning_integ_stats st;
  coning_err ierr;
  coning_err_clear(&ierr);
  int irc = coning_integ_run(w, y0, sample, &x, y1, &st, &ierr);
  if (x.failed) irc = err->code, ierr = *err;
  unsigned long nfev = st.nfev;
  double t_end = st.t;
  int ended = 0;
  memcpy(ye, y1, sizeof ye);
  if (!irc && x.cross) {
    /* the end between the last recorded sample and the next */
    const double dt = s->run.dt_out > 0 ? s->run.dt_out : st.h;
    irc = find_end(c, s, &x, dt, &t_end, ye, &nfev, &ierr);
    if (!irc) {
      coning_model_projectile_6dof.output(t_end, ye, p, x.ws, x.out);
      keep(&x, t_end);
      write_row(&x, t_end);
      ended = x.cross;
    }
  } else if (!irc) {
    coning_model_projectile_6dof.output(t_end, ye, p, x.ws, x.out);
    coning_summary_result_text(
        S, "end_note",
        "t_end reached before the impact (or range_max): raise run.t_end");
  }
  if (irc && x.ws->oor) {
    /* the flight left a table mid-run: the deck's key named as for an input
     * error, but found only at run time, so it ends the run like a numerical
     * failure (exit 3): what was computed is kept, with the Mach (or
     * altitude) and the time reached */
    char where[700], buf[800];
    const int file = p->aero_file[0] && strcmp(p->aero_file, "none");
    coning_deck_where_path(c->deck,
                           x.ws->oor == 2 ? "parameters.atmosphere"
                           : file         ? "parameters.aero"
                                          : "parameters.mach",
                           where, sizeof where);
    coning_projectile_range_msg(p, x.ws->oor, x.ws->oor_value, st.t, buf,
                                sizeof buf);
    coning_errf(&ierr, CONING_ENUMERIC,
                "%s: %s: %s (trajectory kept to t = %.6g s)", where,
                x.ws->oor == 2 ? "parameters.atmosphere"
                : file         ? "parameters.aero"
                               : "parameters.mach",
                buf, st.t);
    irc = CONING_ENUMERIC;
  }
  if (irc && x.have_prev) {
    coning_model_projectile_6dof.output(x.t_prev, x.y_prev, p, x.ws, x.out);
    t_end = x.t_prev;
  }
  results(S, &x, x.out, t_end, ended, p);
  coning_summary_result(S, "integration_steps", (double)st.steps, "1", NULL);
  coning_summary_result(S, "rhs_evaluations", (double)nfev, "1",
                        "including the end-point iterations");
  if (x.csv) {
    int crc = coning_csv_commit(x.csv, err);
    x.csv = NULL;
    if (crc && !irc) {
      rc = crc;
      goto out;
    }
  }
  if (x.pb && job->out && (rc = plots(job, &x, err))) goto out;
  if (irc) {
    *err = ierr;
    rc = irc;
  }
out:
  coning_csv_discard(x.csv);
  free(x.pb);
  coning_integ_free(w);
  return rc;
}

const coning_analysis coning_analysis_trajectory = {
    .name = "trajectory",
    .cite = "McCoy, Modern Exterior Ballistics ch. 9-10",
    .doc = "flight of a spinning projectile to impact: range, drift, yaw, "
           "S_g, S_d and the yaw of repose along it; stability diagram",
    .settings = settings,
    .nsettings = CONING_COUNT(settings),
    .settings_size = sizeof(traj_settings),
    .models = "projectile_6dof",
    .check = NULL,
    .run = traj_run,
};
