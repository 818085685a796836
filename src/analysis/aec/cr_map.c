/* cr_map.c: the analysis `cr_map` -- seed 000 Figs. 8-10: in the
 * (rho, c) plane, by the approximate theory (Eqs. 16-19), the stability
 * boundary (max over cone angle of delta_s = 0: above it every cone angle
 * decays), the family of constant-threshold lines (Eq. 17a is homogeneous
 * in c, rho: c = K(theta_T) rho-bar), and the theta_E = 0.75 deg curve,
 * for the nominal (Eq. 22), softer (0.5x) and stiffer (2x torque at any
 * deflection, hence at 0.46 mrad) interfaces. Per interface:
 *   cr_map_<name>.csv     the nc x nrho grid: stable, theta_T, theta_1,
 *                         theta_E, peak rate, suppressing time constant
 *   cr_curves_<name>.csv  boundary, theta_E and theta_T curves vs rho
 *   cr_map_<name>.png/svg the Fig. 8/9/10 analogue
 * and cr_verify.csv: points (c, rho-bar, stiffness scale) with the theory's
 * predictions and, with `verify: true`, the simulated ones beside them:
 * per point the cone_sweep root search of sweep.h (coning_aec_sim_root,
 * Eqs. 11a-c integrated) for the growth onset and the equilibrium with the
 * damper and the interface's own marginal angle without it, all points'
 * roots run in parallel on the sweep engine (coning_sweep_map;
 * coning_aec_cr_point_params builds each point's model parameters). The
 * paper's axes read
 * "rho"; the default axis is rho-bar (the theory's parameter; rho = rho-bar
 * d_m/D needs the bearing geometry, rho_axis: rho). */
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
#include "coning/aec_sim.h"
#include "coning/sweep_map.h"
#include "coning/clock.h"

#define DEG (M_PI / 180.0)

typedef struct {
  coning_aec_cr_map_settings m;
  int eq16, motor_torque, plots;
  int verify;                  /* simulate the cr_verify points */
  double design_c, design_rho; /* damper sizing point (NAN: the fit) */
  double fit_theta_T;          /* the intersection reported (0.05 deg) */
} crm_settings;

static const coning_param settings[] = {
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, crm_settings, m.c_min, "c_min",
                      "N m s/rad", 0.0, 0, 1e9, 0, "map: smallest c"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, crm_settings, m.c_max, "c_max",
                      "N m s/rad", 60.0, 0, 1e9, CONING_F_GT_MIN,
                      "map: largest c"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, crm_settings, m.rho_min, "rho_min",
                      "1", 0.0, 0, 10, 0,
                      "map: smallest rho (rho-bar or rho, see rho_axis)"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, crm_settings, m.rho_max, "rho_max",
                      "1", 0.1, 0, 10, CONING_F_GT_MIN, "map: largest rho"),
    CONING_PARAM_INT(CONING_SEC_SETTINGS, crm_settings, m.nc, "nc", 200, 2,
                     100000, "map points along c"),
    CONING_PARAM_INT(CONING_SEC_SETTINGS, crm_settings, m.nrho, "nrho", 200, 2,
                     100000, "map points along rho"),
    CONING_PARAM_BOOL(CONING_SEC_SETTINGS, crm_settings, m.log_axes, "log_axes",
                      0, "log-spaced map axes (needs positive minima)"),
    CONING_PARAM_ENUM(
        CONING_SEC_SETTINGS, crm_settings, m.rho_axis, "rho_axis",
        "rho_bar|rho", 0,
        "rho axis: rho-bar (Eq. 6) or rho = rho-bar d_m/D (needs D, d_m)"),
    CONING_PARAM_VEC(
        CONING_SEC_SETTINGS, crm_settings, m.theta_T, m.ntheta_T, "theta_T",
        "rad", 0, INFINITY, 0,
        "the constant-threshold family (default 0.01 0.02 0.05 0.1 0.2 deg)"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, crm_settings, m.theta_E, "theta_E",
                      "rad", 0.75 * DEG, 0, M_PI / 4, CONING_F_GT_MIN,
                      "the equilibrium-cone-angle curve (AE-C: 0.75 deg)"),
    CONING_PARAM_VEC(CONING_SEC_SETTINGS, crm_settings, m.M_scale,
                     m.ninterfaces, "stiffness_scales", "1", 0, INFINITY, 0,
                     "interfaces as multipliers on M(phi) (default 1 0.5 2)"),
    CONING_PARAM_INT(CONING_SEC_SETTINGS, crm_settings, m.ncurve, "ncurve", 100,
                     2, 100000, "points per curve"),
    CONING_PARAM_VEC(CONING_SEC_SETTINGS, crm_settings, m.verify_c, m.nverify_c,
                     "verify_c", "N m s/rad", 0, INFINITY, 0,
                     "points to verify by simulation: c"),
    CONING_PARAM_VEC(CONING_SEC_SETTINGS, crm_settings, m.verify_rho,
                     m.nverify_rho, "verify_rho", "1", 0, INFINITY, 0,
                     "points to verify by simulation: rho"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, crm_settings, m.search.theta_min,
                      "theta_min", "rad", 1e-3 * DEG, 0, M_PI / 4,
                      CONING_F_GT_MIN, "cone-angle scan: smallest"),
    CONING_PARAM_REAL(
        CONING_SEC_SETTINGS, crm_settings, m.search.theta_max, "theta_max",
        "rad", 20.0 * DEG, 0, 1.0, CONING_F_GT_MIN,
        "cone-angle scan: largest (first-order theory: at most 1 rad)"),
    CONING_PARAM_INT(CONING_SEC_SETTINGS, crm_settings, m.search.ngrid, "ngrid",
                     160, 8, 100000, "cone-angle scan points"),
    CONING_PARAM_ENUM(CONING_SEC_SETTINGS, crm_settings, eq16, "eq16",
                      "m1|lambda|platform|rotor", 0,
                      "cone angle from M(phi) (see "
                      "interface_theory)"),
    CONING_PARAM_BOOL(CONING_SEC_SETTINGS, crm_settings, motor_torque,
                      "motor_torque", 0,
                      "include Eq. (20) (needs D, d_m, alpha)"),
    CONING_PARAM_BOOL(CONING_SEC_SETTINGS, crm_settings, plots, "plots", 1,
                      "write PNG and SVG plots"),
    CONING_PARAM_BOOL(
        CONING_SEC_SETTINGS, crm_settings, verify, "verify", 0,
        "simulate the verification points (verify_c/verify_rho, default the "
        "theta_T/theta_E intersection and c halved and doubled there): "
        "Eqs. (11a)-(11c) on the sweep engine, theta_T and theta_E beside the "
        "theory's in cr_verify.csv"),
    CONING_PARAM_REAL(
        CONING_SEC_SETTINGS, crm_settings, design_c, "design_c", "N m s/rad",
        NAN, 0, 1e9, CONING_F_DERIVED_OK,
        "damper sizing point c (default: the theta_T/theta_E intersection)"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, crm_settings, design_rho,
                      "design_rho", "1", NAN, 0, 10, CONING_F_DERIVED_OK,
                      "damper sizing point rho (rho axis units)"),
    CONING_PARAM_REAL(
        CONING_SEC_SETTINGS, crm_settings, fit_theta_T, "fit_theta_T", "rad",
        0.05 * DEG, 0, M_PI / 4, CONING_F_GT_MIN,
        "threshold line whose intersection with the theta_E curve is "
        "reported (AE-C: 0.05 deg)"),
};

static void fill_defaults(coning_aec_cr_map_settings *m)
{
  coning_aec_cr_map_settings d;
  coning_aec_cr_map_settings_default(&d);
  if (m->ntheta_T == 0) {
    memcpy(m->theta_T, d.theta_T, sizeof d.theta_T);
    m->ntheta_T = d.ntheta_T;
  }
  if (m->ninterfaces == 0) {
    memcpy(m->M_scale, d.M_scale, sizeof d.M_scale);
    m->ninterfaces = d.ninterfaces;
  }
  m->search.rtol = d.search.rtol;
}

static const char *iface_name(double scale, char *buf, size_t len)
{
  if (scale == 1.0) return "nominal";
  if (scale == 0.5) return "softer";
  if (scale == 2.0) return "stiffer";
  snprintf(buf, len, "x%g", scale);
  return buf;
}

static double axis_at(double lo, double hi, int n, int i, int logax)
{
  if (n <= 1) return lo;
  double t = (double)i / (n - 1);
  return logax ? exp(log(lo) + (log(hi) - log(lo)) * t) : lo + (hi - lo) * t;
}

static int write_grid(coning_outdir *o, const char *name,
                      const coning_aec_cr_map_settings *m, double fac,
                      const coning_aec_cr_cell *cells, coning_err *err)
{
  static const char *const names[] = {"c",       "rho",       "rho_bar",
                                      "stable",  "theta_T",   "theta_1",
                                      "theta_E", "delta_max", "tau_suppress"};
  static const char *const units[] = {"N m s/rad", "1",   "1",   "1",  "deg",
                                      "deg",       "deg", "1/s", "min"};
  coning_csv *csv;
  int rc = coning_csv_open(o, name, 9, names, units, &csv, err);
  if (rc) return rc;
  for (size_t k = 0; k < (size_t)m->nc * m->nrho && !rc; k++) {
    const coning_aec_cr_cell *q = &cells[k];
    double row[9] = {q->c,
                     q->rho_bar / fac,
                     q->rho_bar,
                     q->stable,
                     q->theta_T / DEG,
                     q->theta_1 / DEG,
                     q->theta_E / DEG,
                     q->delta_max,
                     q->tau_suppress / 60};
    rc = coning_csv_row(csv, row, err);
  }
  return coning_csv_end(csv, rc, err);
}

typedef struct {
  int n, nT;
  double *rho, *cb, *cE, *cT; /* cT[i * n + k] for theta_T i */
} crv;

static int curves_compute(const coning_aec_cr_ws *w,
                          const coning_aec_theory *th,
                          const coning_aec_cr_map_settings *m, double fac,
                          crv *cv, coning_err *err)
{
  cv->n = m->ncurve;
  cv->nT = (int)m->ntheta_T;
  cv->rho = malloc((size_t)(3 + cv->nT) * cv->n * sizeof(double));
  if (!cv->rho) return coning_errf(err, CONING_ENOMEM, "out of memory");
  cv->cb = cv->rho + cv->n;
  cv->cE = cv->cb + cv->n;
  cv->cT = cv->cE + cv->n;
  double K[CONING_AEC_MAP_MAX_THETA];
  for (int i = 0; i < cv->nT; i++) {
    int rc = coning_aec_cr_theta_T_slope(th, m->theta_T[i], &K[i], err);
    if (rc) return rc;
  }
  const double cap = 1e3 * m->c_max; /* curves may leave the plot */
  for (int k = 0; k < cv->n; k++) {
    double r = axis_at(m->rho_min, m->rho_max, cv->n, k, m->log_axes);
    double rb = r * fac;
    cv->rho[k] = r;
    int rc = coning_aec_cr_boundary_c(w, rb, cap, &cv->cb[k], err);
    if (!rc)
      rc = coning_aec_cr_theta_E_c(w, rb, m->theta_E, cap, &cv->cE[k], err);
    if (rc) return rc;
    for (int i = 0; i < cv->nT; i++)
      cv->cT[i * cv->n + k] = K[i] * rb;
  }
  return CONING_OK;
}

static int write_curves(coning_outdir *o, const char *name, const crv *cv,
                        const coning_aec_cr_map_settings *m, coning_err *err)
{
  const char *names[3 + CONING_AEC_MAP_MAX_THETA];
  const char *units[3 + CONING_AEC_MAP_MAX_THETA];
  char lab[CONING_AEC_MAP_MAX_THETA][48];
  /* the x column is the map's axis: rho-bar unless rho_axis (Eq. 6) */
  names[0] = m->rho_axis ? "rho" : "rho_bar", units[0] = "1";
  names[1] = "c_boundary", units[1] = "N m s/rad";
  names[2] = "c_theta_E", units[2] = "N m s/rad";
  for (int i = 0; i < cv->nT; i++) {
    snprintf(lab[i], sizeof lab[i], "c_theta_T_%.4gdeg", m->theta_T[i] / DEG);
    names[3 + i] = lab[i];
    units[3 + i] = "N m s/rad";
  }
  coning_csv *csv;
  int rc =
      coning_csv_open(o, name, (size_t)(3 + cv->nT), names, units, &csv, err);
  if (rc) return rc;
  double row[3 + CONING_AEC_MAP_MAX_THETA];
  for (int k = 0; k < cv->n && !rc; k++) {
    row[0] = cv->rho[k];
    row[1] = cv->cb[k];
    row[2] = cv->cE[k];
    for (int i = 0; i < cv->nT; i++)
      row[3 + i] = cv->cT[i * cv->n + k];
    rc = coning_csv_row(csv, row, err);
  }
  return coning_csv_end(csv, rc, err);
}

/* ---- simulation of the verification points (on the sweep engine) ---- */
enum { V_ONSET, V_EQUIL, V_NODAMP, V_NKIND };
typedef struct {
  double scale, c, rho_bar; /* interface scale; rho-bar for sigma0 > 0 */
  coning_aec_cr_cell cell;  /* the theory at the point */
  /* per kind: the simulated sign change as the initial cone angle and as
   * the cycle-mean platform / rotor cone angles there (rad, NAN: none) */
  double theta0[V_NKIND], cone[V_NKIND], cone_rotor[V_NKIND];
  unsigned long nsim[V_NKIND];
} vpoint;

typedef struct {
  const coning_aec_params *p;
  vpoint *pt;
  coning_aec_sim_opts o;
} vctx;

/* Case k: point k / V_NKIND, kind k % V_NKIND -- the growth onset (rate
 * turning positive, with the damper; the theory's theta_1), the
 * equilibrium (turning negative; theta_E) and, damper off, the interface's
 * own marginal angle (the theory's theta_T, Eq. 17). The theory's angle
 * seeds coning_aec_sim_root's bracket (it steps out by 1.3 up to 30x). */
static int verify_case(void *vp, size_t k, coning_err *err)
{
  vctx *v = vp;
  vpoint *q = &v->pt[k / V_NKIND];
  const int kind = (int)(k % V_NKIND);
  q->theta0[kind] = q->cone[kind] = q->cone_rotor[kind] = NAN;
  q->nsim[kind] = 0;
  const double guess = kind == V_ONSET   ? q->cell.theta_1
                       : kind == V_EQUIL ? q->cell.theta_E
                                         : q->cell.theta_T;
  if (!isfinite(guess)) return CONING_OK;      /* theory: no such angle */
  coning_aec_params *b = calloc(2, sizeof *b); /* ~4 kB each: heap */
  if (!b)
    return coning_errf(err, CONING_ENOMEM, "cr_map verify: out of memory");
  b[0] = *v->p;
  if (kind == V_NODAMP) b[0].damper = 0;
  int rc =
      coning_aec_cr_point_params(&b[0], q->c, q->rho_bar, q->scale, &b[1], err);
  if (!rc) {
    coning_aec_sim_point at;
    rc = coning_aec_sim_root(&b[1], kind == V_EQUIL, guess, &v->o,
                             &q->theta0[kind], &at, &q->nsim[kind], err);
    if (!rc && isfinite(q->theta0[kind])) {
      q->cone[kind] = at.cone_mid;
      q->cone_rotor[kind] = at.cone_mid_rotor;
    }
  }
  free(b);
  return rc;
}

/* The verification is the last 70 % of the run's progress (the maps the
 * first 30 %); the sweep engine's own text (cases, its ETA) would repeat
 * the CLI's elapsed/ETA, so only the stage is named. */
typedef struct {
  coning_progress_fn fn;
  void *ctx;
} vprog;

static void verify_progress(void *vp, double frac, const char *what)
{
  const vprog *q = vp;
  (void)what;
  q->fn(q->ctx, 0.3 + 0.7 * frac, "cr_map verify");
}

static int verify_run(const coning_aec_params *p, vpoint *pt, size_t np,
                      int nthreads, coning_job *job, int *status,
                      coning_err *err)
{
  vprog vq = {job->progress, job->progress_ctx};
  vctx v;
  v.p = p;
  v.pt = pt;
  coning_aec_sim_opts_default(&v.o);
  coning_sweep_opts so;
  memset(&so, 0, sizeof so);
  so.nthreads = nthreads;
  so.progress = job->progress ? verify_progress : NULL;
  so.progress_ctx = &vq;
  so.label = "cr_map verify";
  return coning_sweep_map(np * V_NKIND, verify_case, &v, &so, status, err);
}

/* The Fig. 8-10 analogue. The constant-theta_T lines are drawn where they
 * mean what the paper says ("values of c and rho on a member curve ...
 * produce unstable behavior characterized by the label threshold"): on
 * the unstable side of the boundary. The rho axis runs 45 % past the map
 * so that the legend (top right, plot.h) sits beside the curves, not on
 * them. Points: the verification points (or the intersection). */
static int plot_map(coning_outdir *o, const char *base, const char *iface,
                    const crv *cv, const coning_aec_cr_map_settings *m,
                    const double *px, const double *py, size_t npts,
                    const char *pts_label, coning_err *err)
{
  coning_figure fig;
  memset(&fig, 0, sizeof fig);
  char title[160], lab[CONING_PLOT_MAX_SERIES][48];
  snprintf(title, sizeof title,
           "c-rho map, %s interface (cf. Figs. 8-10): stable above the "
           "boundary",
           iface);
  const size_t n = (size_t)cv->n;
  double *cT = malloc((size_t)cv->nT * n * sizeof *cT);
  if (!cT) return coning_errf(err, CONING_ENOMEM, "cr_map: out of memory");
  for (int i = 0; i < cv->nT; i++)
    for (size_t k = 0; k < n; k++) {
      double v = cv->cT[(size_t)i * n + k], b = cv->cb[k];
      /* b NAN: the boundary lies above the curve cap, all of it unstable;
       * >= drops the origin (on the boundary), which plot.h would join
       * to the first unstable point along the line itself */
      cT[(size_t)i * n + k] = isfinite(b) && v >= b ? NAN : v;
    }
  fig.npanels = 1;
  fig.width = 1100;
  fig.height = 760;
  coning_panel *p = &fig.panel[0];
  p->title = title;
  p->xlabel = m->rho_axis ? "rho (Coulomb coefficient)"
                          : "rho-bar = D rho / d_m (Coulomb, Eq. 6)";
  p->ylabel = "c (viscous, N m s/rad)";
  p->logx = p->logy = m->log_axes;
  p->xmin = m->rho_min;
  p->xmax = m->log_axes ? m->rho_max * pow(m->rho_max / m->rho_min, 0.45)
                        : m->rho_max + 0.45 * (m->rho_max - m->rho_min);
  p->ymin = m->c_min;
  p->ymax = m->c_max;
  p->series[p->nseries++] =
      (coning_series){cv->rho, cv->cb, n, "stability boundary", 0};
  snprintf(lab[0], sizeof lab[0], "theta_E = %.3g deg", m->theta_E / DEG);
  p->series[p->nseries++] = (coning_series){cv->rho, cv->cE, n, lab[0], 0};
  /* a theta_T line with no unstable segment inside the c range draws
   * nothing (on the nominal map theta_T = 0.2 deg is unstable only above
   * c = 60): leave it out of the legend and name it in the page title */
  char hidden[120] = "";
  for (int i = 0; i < cv->nT && p->nseries < CONING_PLOT_MAX_SERIES - 1; i++) {
    int shown = 0;
    for (size_t k = 0; k < n && !shown; k++) {
      const double v = cT[(size_t)i * n + k];
      shown = isfinite(v) && v <= m->c_max && v >= m->c_min;
    }
    if (!shown) {
      size_t l = strlen(hidden);
      snprintf(hidden + l, sizeof hidden - l, "%s%.3g", l ? ", " : "",
               m->theta_T[i] / DEG);
      continue;
    }
    snprintf(lab[1 + i], sizeof lab[1 + i], "theta_T = %.3g deg",
             m->theta_T[i] / DEG);
    p->series[p->nseries++] =
        (coning_series){cv->rho, cT + (size_t)i * n, n, lab[1 + i], 2};
  }
  /* points outside the axes (e.g. 2c on the stiffer map) are counted */
  size_t nout = 0;
  for (size_t k = 0; k < npts; k++)
    nout += !(py[k] >= m->c_min && py[k] <= m->c_max && px[k] >= m->rho_min &&
              px[k] <= m->rho_max);
  char note[240] = "";
  if (hidden[0])
    snprintf(note, sizeof note,
             "theta_T = %s deg: not drawn (no unstable part)", hidden);
  if (nout) {
    size_t l = strlen(note);
    snprintf(note + l, sizeof note - l, "%s%zu of %zu %s off map",
             l ? "; " : "", nout, npts, pts_label);
  }
  if (note[0]) {
    /* the map's title goes up to the page title, the note under it */
    fig.title = title;
    p->title = note;
  }
  if (npts > 0)
    p->series[p->nseries++] = (coning_series){px, py, npts, pts_label, 1};
  int rc = coning_plot_write(&fig, o, base, err);
  free(cT);
  return rc;
}

static int write_verify(coning_outdir *o, const vpoint *vp, size_t np,
                        double fac, coning_err *err)
{
  static const char *const vn[] = {"stiffness_scale",
                                   "c",
                                   "rho",
                                   "rho_bar",
                                   "theta_T",
                                   "theta_1",
                                   "theta_E",
                                   "stable",
                                   "tau_suppress",
                                   "sim_theta_onset_rotor",
                                   "sim_theta_E_rotor",
                                   "sim_theta_T_nodamper_rotor",
                                   "sim_theta_onset",
                                   "sim_theta_E",
                                   "sim_theta_T_nodamper",
                                   "nsim"};
  static const char *const vu[] = {
      "1",   "N m s/rad", "1",   "1",   "deg", "deg", "deg", "1",
      "min", "deg",       "deg", "deg", "deg", "deg", "deg", "1"};
  enum { NV = CONING_COUNT(vn) };
  coning_csv *csv;
  int rc = coning_csv_open(o, "cr_verify.csv", NV, vn, vu, &csv, err);
  if (rc) return rc;
  for (size_t q = 0; q < np && !rc; q++) {
    const vpoint *v = &vp[q];
    double row[NV] = {v->scale,
                      v->c,
                      v->rho_bar / fac,
                      v->rho_bar,
                      v->cell.theta_T / DEG,
                      v->cell.theta_1 / DEG,
                      v->cell.theta_E / DEG,
                      v->cell.stable,
                      v->cell.tau_suppress / 60,
                      v->cone_rotor[V_ONSET] / DEG,
                      v->cone_rotor[V_EQUIL] / DEG,
                      v->cone_rotor[V_NODAMP] / DEG,
                      v->cone[V_ONSET] / DEG,
                      v->cone[V_EQUIL] / DEG,
                      v->cone[V_NODAMP] / DEG,
                      (double)(v->nsim[0] + v->nsim[1] + v->nsim[2])};
    rc = coning_csv_row(csv, row, err);
  }
  return coning_csv_end(csv, rc, err);
}

/* Theory over simulation at the verification points: the range of the
 * ratio for one pair of angles (rotor axis: Eq. 16 reads as the rotor's
 * cone angle, docs/aec-theory.md). */
static void verify_ratio(coning_summary *sm, const vpoint *vp, size_t np,
                         int kind, const char *name, const char *doc)
{
  double lo = INFINITY, hi = -INFINITY;
  for (size_t q = 0; q < np; q++) {
    double t = kind == V_ONSET   ? vp[q].cell.theta_1
               : kind == V_EQUIL ? vp[q].cell.theta_E
                                 : vp[q].cell.theta_T;
    double r = t / vp[q].cone_rotor[kind];
    if (!isfinite(r)) continue;
    lo = fmin(lo, r);
    hi = fmax(hi, r);
  }
  char key[96];
  snprintf(key, sizeof key, "verify_%s_ratio_min", name);
  coning_summary_result(sm, key, isfinite(lo) ? lo : NAN, "1", doc);
  snprintf(key, sizeof key, "verify_%s_ratio_max", name);
  coning_summary_result(sm, key, isfinite(hi) ? hi : NAN, "1", doc);
}

/* ---- run, phase by phase: each reads what the earlier ones left here ---- */
typedef struct {
  coning_job *job;
  coning_summary *sum; /* job->summary */
  const coning_aec_params *p;
  crm_settings S;                /* the settings, defaults filled */
  coning_aec_cr_map_settings *m; /* &S.m */
  double fac;                    /* rho-bar per rho (the map's axis units) */
  void *aw;                      /* the model workspace of p (table spline) */
  coning_aec_theory th0;         /* the theory for the nominal interface */
  coning_aec_cr_cell *cells;     /* one interface's map */
  vpoint *vp;                    /* verification points, all interfaces */
  int *vst;                      /* their simulations' statuses */
  size_t nvp;
  double design_delta; /* delta_max at the design point */
} crm_rs;

/* One interface's map results: stable share, the theta_T / theta_E
 * intersection, the theta_E curve's rho range. */
static void iface_results(crm_rs *rs, const char *nm, const crv *cv,
                          double t_map, double fc, double frb)
{
  char key[96];
  size_t nst = 0;
  for (size_t q = 0; q < (size_t)rs->m->nc * rs->m->nrho; q++)
    nst += rs->cells[q].stable;
  snprintf(key, sizeof key, "%s_map_time", nm);
  coning_summary_result(rs->sum, key, t_map, "s",
                        "wall time of the nc x nrho theory map");
  snprintf(key, sizeof key, "%s_stable_fraction", nm);
  coning_summary_result(rs->sum, key, (double)nst / (rs->m->nc * rs->m->nrho),
                        "1",
                        "fraction of map cells stable at every cone angle");
  snprintf(key, sizeof key, "%s_fit_c", nm);
  coning_summary_result(rs->sum, key, fc, "N m s/rad",
                        "c at the theta_T line / theta_E curve "
                        "intersection");
  snprintf(key, sizeof key, "%s_fit_rho", nm);
  coning_summary_result(rs->sum, key, frb / rs->fac, "1",
                        "rho (axis units) at the intersection");
  /* the rho range of the theta_E curve: from c = 0 to the boundary */
  double rlo = NAN, rhi = NAN;
  for (int q = 0; q < cv->n; q++)
    if (isfinite(cv->cE[q])) {
      if (isnan(rlo)) rlo = cv->rho[q];
      rhi = cv->rho[q];
    }
  snprintf(key, sizeof key, "%s_theta_E_curve_rho_min", nm);
  coning_summary_result(rs->sum, key, rlo, "1",
                        "theta_E curve: smallest rho on the curve grid");
  snprintf(key, sizeof key, "%s_theta_E_curve_rho_max", nm);
  coning_summary_result(rs->sum, key, rhi, "1",
                        "theta_E curve: largest rho (meets the boundary)");
  double rb0 = NAN; /* below this rho-bar: stable for every c >= 0 */
  for (int q = 0; q < cv->n; q++)
    if (cv->cb[q] == 0.0) rb0 = cv->rho[q];
  snprintf(key, sizeof key, "%s_rho_stable_any_c", nm);
  coning_summary_result(rs->sum, key, rb0, "1",
                        "largest rho on the curve grid stable for all c");
}

/* Verification points: the deck's list, else the intersection and c at
 * 0.5x, 2x there; the theory at each. */
static int iface_points(crm_rs *rs, coning_aec_cr_ws *w, double scale,
                        double fc, double frb, coning_err *err)
{
  const size_t v0 = rs->nvp;
  int rc = CONING_OK;
  size_t np = rs->m->nverify_c < rs->m->nverify_rho ? rs->m->nverify_c
                                                    : rs->m->nverify_rho;
  for (size_t q = 0; q < np; q++) {
    rs->vp[rs->nvp].c = rs->m->verify_c[q];
    rs->vp[rs->nvp++].rho_bar = rs->m->verify_rho[q] * rs->fac;
  }
  if (np == 0 && isfinite(fc))
    for (int q = 0; q < 3; q++) {
      rs->vp[rs->nvp].c = fc * (q == 0 ? 1.0 : (q == 1 ? 0.5 : 2.0));
      rs->vp[rs->nvp++].rho_bar = frb;
    }
  for (size_t q = v0; q < rs->nvp && !rc; q++) {
    rs->vp[q].scale = scale;
    rc = coning_aec_cr_cell_eval(w, rs->vp[q].c, rs->vp[q].rho_bar,
                                 &rs->vp[q].cell, err);
  }
  return rc;
}

/* One interface's map and curves (CSV), and its plot. */
static int iface_files(crm_rs *rs, const char *nm, const crv *cv, size_t v0,
                       double fc, double frb, coning_err *err)
{
  char file[96];
  int rc;
  snprintf(file, sizeof file, "cr_map_%s.csv", nm);
  rc = write_grid(rs->job->out, file, rs->m, rs->fac, rs->cells, err);
  snprintf(file, sizeof file, "cr_curves_%s.csv", nm);
  if (!rc) rc = write_curves(rs->job->out, file, cv, rs->m, err);
  snprintf(file, sizeof file, "cr_map_%s", nm);
  if (!rc && rs->S.plots) {
    double px[CONING_AEC_MAP_MAX_VERIFY], py[CONING_AEC_MAP_MAX_VERIFY];
    size_t npt = 0;
    const char *pl = "intersection";
    if (rs->S.verify) {
      for (size_t q = v0; q < rs->nvp; q++) {
        px[npt] = rs->vp[q].rho_bar / rs->fac;
        py[npt++] = rs->vp[q].c;
      }
      pl = "simulated points";
    } else if (isfinite(fc)) {
      px[npt] = frb / rs->fac;
      py[npt++] = fc;
    }
    rc = plot_map(rs->job->out, file, nm, cv, rs->m, px, py, npt, pl, err);
  }
  return rc;
}

/* Damper sizing at the design point (nominal interface). */
static int iface_design(crm_rs *rs, coning_aec_cr_ws *w, double fc, double frb,
                        coning_err *err)
{
  int rc = CONING_OK;
  double dc = isfinite(rs->S.design_c) ? rs->S.design_c : fc;
  double dr = isfinite(rs->S.design_rho) ? rs->S.design_rho * rs->fac : frb;
  if (isfinite(dc) && isfinite(dr)) {
    coning_aec_cr_cell cell;
    rc = coning_aec_cr_cell_eval(w, dc, dr, &cell, err);
    rs->design_delta = cell.delta_max;
    coning_summary_result(rs->sum, "design_c", dc, "N m s/rad",
                          "damper sizing point");
    coning_summary_result(rs->sum, "design_rho", dr / rs->fac, "1",
                          "damper sizing point");
  }
  return rc;
}

/* One interface (M_scale[k]): the theory map and its curves, the
 * intersection, the verification points, files, and the damper sizing at
 * the design point for the nominal one. */
static int iface(crm_rs *rs, size_t k, coning_err *err)
{
  char nb[32];
  int rc;
  const char *nm = iface_name(rs->m->M_scale[k], nb, sizeof nb);
  coning_aec_theory th = rs->th0;
  th.M_scale = rs->m->M_scale[k];
  coning_aec_cr_ws *w = coning_aec_cr_ws_alloc(&th, &rs->m->search, err);
  if (!w) return err->code;
  double t0 = coning_clock();
  rc = coning_aec_cr_map_grid(w, rs->m, rs->fac, rs->cells, err);
  double t_map = coning_clock() - t0;
  crv cv = {0, 0, NULL, NULL, NULL, NULL};
  if (!rc) rc = curves_compute(w, &th, rs->m, rs->fac, &cv, err);
  /* the theta_T / theta_E intersection ("ranges within which c and rho
   * must lie", Discussion) */
  double fc = NAN, frb = NAN;
  if (!rc) {
    coning_err e2;
    coning_err_clear(&e2);
    if (coning_aec_theory_fit(&th, &rs->m->search, rs->S.fit_theta_T,
                              rs->m->theta_E, &fc, &frb, &e2) != CONING_OK)
      fc = frb = NAN;
  }
  if (!rc) iface_results(rs, nm, &cv, t_map, fc, frb);
  const size_t v0 = rs->nvp;
  if (!rc) rc = iface_points(rs, w, rs->m->M_scale[k], fc, frb, err);
  if (!rc && rs->job->out) rc = iface_files(rs, nm, &cv, v0, fc, frb, err);
  if (!rc && rs->m->M_scale[k] == 1.0) rc = iface_design(rs, w, fc, frb, err);
  free(cv.rho);
  coning_aec_cr_ws_free(w);
  if (rc) return rc;
  if (rs->job->progress)
    rs->job->progress(
        rs->job->progress_ctx,
        (rs->S.verify ? 0.3 : 1.0) * (k + 1.0) / rs->m->ninterfaces, "cr_map");
  return CONING_OK;
}

/* Damper sizing at the design point's delta_max (Eq. 18). */
static int damper(crm_rs *rs, coning_err *err)
{
  int rc;
  coning_aec_damper_sizing ds;
  if ((rc = coning_aec_theory_damper(rs->p, rs->design_delta, &ds, err)))
    return rc;
  coning_summary_result(rs->sum, "damper_tau_needed", ds.tau_needed / 60.0,
                        "min",
                        "rigid coning time constant below which the "
                        "interface instability is suppressed (paper: < 7.5 "
                        "min at its Fig. 7 point)");
  coning_summary_result(rs->sum, "damper_scale", ds.beta_scale, "1",
                        "factor on beta and gamma that achieves it");
  coning_summary_result(rs->sum, "damper_beta", ds.beta, "kg m^2", NULL);
  coning_summary_result(rs->sum, "damper_gamma", ds.gamma, "N m s/rad", NULL);
  coning_summary_result(rs->sum, "damper_gamma_at_beta", ds.gamma_fixed_beta,
                        "N m s/rad", "gamma at the deck's beta achieving it");
  return CONING_OK;
}

/* The verification points simulated (verify: true). */
static int verify(crm_rs *rs, coning_err *err)
{
  int rc;
  for (size_t q = 0; q < rs->nvp; q++)
    for (int kk = 0; kk < V_NKIND; kk++)
      rs->vp[q].theta0[kk] = rs->vp[q].cone[kk] = rs->vp[q].cone_rotor[kk] =
          NAN;
  if (rs->S.verify && rs->nvp > 0) {
    if ((rc = verify_run(rs->p, rs->vp, rs->nvp, rs->job->nthreads, rs->job,
                         rs->vst, err)))
      return rc;
    size_t nfail = 0;
    unsigned long nsim = 0;
    for (size_t q = 0; q < rs->nvp * V_NKIND; q++)
      nfail += rs->vst[q] != CONING_OK;
    for (size_t q = 0; q < rs->nvp; q++)
      nsim += rs->vp[q].nsim[0] + rs->vp[q].nsim[1] + rs->vp[q].nsim[2];
    coning_summary_result(rs->sum, "verify_points", (double)rs->nvp, "1",
                          "map points simulated (cr_verify.csv)");
    coning_summary_result(rs->sum, "verify_nsim", (double)nsim, "1",
                          "simulations run for them");
    coning_summary_result(rs->sum, "verify_failed", (double)nfail, "1",
                          "root searches that failed (of 3 per point)");
    verify_ratio(rs->sum, rs->vp, rs->nvp, V_NODAMP, "theta_T",
                 "theory theta_T (Eq. 17) / simulated marginal angle "
                 "without the damper, rotor axis");
    verify_ratio(rs->sum, rs->vp, rs->nvp, V_ONSET, "theta_1",
                 "theory growth onset / simulated onset with the damper, "
                 "rotor axis");
    verify_ratio(rs->sum, rs->vp, rs->nvp, V_EQUIL, "theta_E",
                 "theory theta_E / simulated equilibrium, rotor axis");
  }
  return CONING_OK;
}

static int crm_run(coning_job *job, coning_err *err)
{
  const coning_case *c = job->c;
  crm_rs rs;
  memset(&rs, 0, sizeof rs);
  rs.job = job;
  rs.sum = job->summary;
  rs.p = c->p;
  rs.S = *(const crm_settings *)c->s;
  rs.m = &rs.S.m;
  fill_defaults(rs.m);
  const coning_aec_cr_map_settings *m = rs.m;
  int rc = coning_aec_cr_rho_factor(rs.p, m, &rs.fac, err);
  if (rc) return rc;
  if ((rc = coning_model_ws_alloc(c->model, rs.p, &rs.aw, err))) return rc;
  if ((rc = coning_aec_theory_init(&rs.th0, rs.p, rs.aw, err))) {
    coning_model_ws_free(c->model, rs.aw);
    return rc;
  }
  rs.th0.eq16 = rs.S.eq16;
  rs.th0.motor = rs.S.motor_torque;
  rs.cells = malloc((size_t)m->nc * m->nrho * sizeof *rs.cells);
  rs.vp = calloc(m->ninterfaces * CONING_AEC_MAP_MAX_VERIFY, sizeof *rs.vp);
  rs.vst = calloc(m->ninterfaces * CONING_AEC_MAP_MAX_VERIFY * V_NKIND,
                  sizeof *rs.vst);
  rs.design_delta = NAN;
  if (!rs.cells || !rs.vp || !rs.vst)
    rc = coning_errf(err, CONING_ENOMEM, "cr_map: out of memory");
  for (size_t k = 0; k < m->ninterfaces && !rc; k++)
    rc = iface(&rs, k, err);
  if (!rc && isfinite(rs.design_delta) && rs.design_delta > 0)
    rc = damper(&rs, err);
  if (!rc) rc = verify(&rs, err);
  if (!rc && job->out) rc = write_verify(job->out, rs.vp, rs.nvp, rs.fac, err);
  free(rs.cells);
  free(rs.vp);
  free(rs.vst);
  coning_model_ws_free(c->model, rs.aw);
  return rc;
}

static int crm_check(const coning_case *c, coning_err *err)
{
  const crm_settings *s = c->s;
  if (!(s->m.c_max > s->m.c_min))
    return coning_errk(err, CONING_EINPUT, "run.c_max",
                       "expected a value above run.c_min (%g N "
                       "m s/rad), got %g N m s/rad",
                       s->m.c_min, s->m.c_max);
  if (!(s->m.rho_max > s->m.rho_min))
    return coning_errk(err, CONING_EINPUT, "run.rho_max",
                       "expected a value above run.rho_min "
                       "(%g), got %g",
                       s->m.rho_min, s->m.rho_max);
  if (s->m.log_axes && !(s->m.c_min > 0 && s->m.rho_min > 0))
    return coning_errk(err, CONING_EINPUT, "run.log_axes",
                       "expected c_min > 0 and rho_min > 0 "
                       "for log axes, got %g N m s/rad and %g",
                       s->m.c_min, s->m.rho_min);
  if (!(s->m.search.theta_max > s->m.search.theta_min))
    return coning_errk(err, CONING_EINPUT, "run.theta_max",
                       "expected a cone angle above "
                       "run.theta_min (%g deg), got %g deg",
                       s->m.search.theta_min / DEG,
                       s->m.search.theta_max / DEG);
  if (s->m.nverify_c != s->m.nverify_rho)
    return coning_errk(err, CONING_EINPUT, "run.verify_rho",
                       "expected as many entries as "
                       "run.verify_c (%zu), got %zu",
                       s->m.nverify_c, s->m.nverify_rho);
  for (size_t k = 0; k < s->m.ninterfaces; k++)
    if (!(s->m.M_scale[k] > 0))
      return coning_errk(err, CONING_EINPUT, "run.stiffness_scales",
                         "expected positive "
                         "multipliers of M(phi), got %g",
                         s->m.M_scale[k]);
  double fac;
  const coning_aec_params *p = c->p;
  int rc = coning_aec_cr_rho_factor(p, &s->m, &fac, err);
  if (rc) return rc; /* about run.rho_axis: the set-up says where */
  if (s->motor_torque && !(isfinite(p->kappa) && p->kappa > 0))
    return coning_errk(err, CONING_EINPUT, "run.motor_torque",
                       "Eq. (20) needs parameters.D, "
                       "d_m (m) and alpha (rad)");
  coning_aec_theory th; /* the checks of the theory (M(phi) not needed) */
  return coning_aec_theory_init(&th, p, NULL, err);
}

const coning_analysis coning_analysis_cr_map = {
    .name = "cr_map",
    .cite = "000 Figs. 8-10, Eqs. (16)-(19)",
    .doc = "c-rho design maps by the theory: stability boundary, constant "
           "theta_T family, theta_E curve, damper sizing",
    .settings = settings,
    .nsettings = CONING_COUNT(settings),
    .settings_size = sizeof(crm_settings),
    .models = "aec_bearing",
    .check = crm_check,
    .run = crm_run,
};
