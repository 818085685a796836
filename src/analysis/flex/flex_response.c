/* src/analysis/flex/flex_response.c -- pointing-error and load responses of the
 * flexible dual-spin model (seed 002, "Simulation Studies"; Figs. 3-5,
 * Table 4).
 *
 *  - History: the case integrated as configured (rotor unbalance, jet
 *    pulses, external torque/force) with the model's events (jet edges,
 *    the sampled-data hold of Eq. 14); peaks of theta2 (coning), theta3
 *    (platform pointing), gamma (antenna pointing, torsion included) and
 *    the appendage root loads, and the coning angle as Table 4 reports it,
 *    the half-amplitude of theta2 (`*_cone_theta2`). With compare_sensing the
 * other sensing (continuous vs sampled) is run too and both peaks are reported.
 *  - Unbalance steady state: the rotating rotor product of inertia J drives
 *    the vehicle with J Omega^2 at Omega, so the continuous linear system's
 *    periodic response is exact from one complex solve
 *    (i Omega E - Slin) Y = B T^ (GSL complex LU); amplitudes of theta2,
 *    theta3, gamma and root loads. Rigid check: |theta| = J/(I - Gr), the
 *    paper's 3.0 arcsec.
 *  - Figs. 3-4: those amplitudes against Omega/sigma1, sigma1 = sigma2
 *    varied at fixed Omega and sigma3, normalised by the case's values.
 *  - Fig. 5: peak gamma of the jet-pulse history against pulse frequency /
 *    sigma1 (sigma1 = sigma2 varied), one curve per sigma3/sigma1.
 *  - Table 4: the unbalance and jet peaks again with theta_ps. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_complex.h>
#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_math.h>
#include "coning/analysis.h"
#include "coning/flex.h"
#include "coning/plot.h"
#include "coning/timeseries.h"

#define ARCSEC (180.0 * 3600.0 / M_PI)

typedef struct {
  coning_run_settings run;
  int compare;         /* also run the other sensing */
  double r_from, r_to; /* Omega/sigma1 range of Figs. 3-4 */
  int r_n;
  double f5_ratio[8]; /* sigma3/sigma1 curves of Fig. 5 */
  size_t f5_nratio;
  double f5_from, f5_to; /* pulse frequency / sigma1 */
  int f5_n;
  double tilt; /* theta_ps of the Table 4 comparison */
  int plots;
  int history; /* integrate the case as configured */
} resp_settings;

static const coning_param settings[] = {
    CONING_RUN_PARAMS(resp_settings, run),
    CONING_PARAM_BOOL(
        CONING_SEC_SETTINGS, resp_settings, compare, "compare_sensing", 1,
        "also integrate with the other sensing (continuous vs sampled)"),
    CONING_PARAM_BOOL(
        CONING_SEC_SETTINGS, resp_settings, history, "history", 1,
        "integrate the case as configured and write its histories"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, resp_settings, r_from, "ratio_from",
                      "1", 0.5, 0, INFINITY, CONING_F_GT_MIN,
                      "Figs. 3-4: first Omega/sigma1"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, resp_settings, r_to, "ratio_to", "1",
                      2.0, 0, INFINITY, CONING_F_GT_MIN,
                      "Figs. 3-4: last Omega/sigma1"),
    CONING_PARAM_INT(CONING_SEC_SETTINGS, resp_settings, r_n, "ratio_n", 0, 0,
                     1e6, "Figs. 3-4: points (0: skip)"),
    CONING_PARAM_VEC(CONING_SEC_SETTINGS, resp_settings, f5_ratio, f5_nratio,
                     "fig5_sigma3_ratios", "1", 0, INFINITY, 0,
                     "Fig. 5: sigma3/sigma1 of each curve (empty: skip)"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, resp_settings, f5_from, "fig5_from",
                      "1", 0.25, 0, INFINITY, CONING_F_GT_MIN,
                      "Fig. 5: first pulse frequency / sigma1"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, resp_settings, f5_to, "fig5_to", "1",
                      1.5, 0, INFINITY, CONING_F_GT_MIN,
                      "Fig. 5: last pulse frequency / sigma1"),
    CONING_PARAM_INT(CONING_SEC_SETTINGS, resp_settings, f5_n, "fig5_n", 11, 2,
                     1e5, "Fig. 5: points per curve"),
    CONING_PARAM_REAL(
        CONING_SEC_SETTINGS, resp_settings, tilt, "theta_ps_compare", "rad", 0,
        -0.5, 0.5, 0,
        "Table 4: repeat the peaks with this platform tilt (0: skip)"),
    CONING_PARAM_BOOL(CONING_SEC_SETTINGS, resp_settings, plots, "plots", 1,
                      "write PNG and SVG plots"),
};

/* ---- unbalance steady state -----------------------------------------------
 */

/* Amplitudes (rad, N, N m) of the periodic response to the rotor
 * unbalance of p: amp[0..2] theta1..3, amp[3] gamma, amp[4..5] |F| and |M|
 * transverse at the root of appendage 1 (peak of the rotating vector, as
 * the root-sum-square of the two component amplitudes). */
enum { U_TH1, U_TH2, U_TH3, U_GAMMA, U_F, U_M, U_N };

int coning_flex_unbalance_response(const coning_flex_params *p,
                                   const coning_flex_sys *sy, double *yre,
                                   double *yim, coning_err *err)
{
  const size_t n = p->nlin, nq = p->nq;
  const double W = p->Omega;
  gsl_matrix_complex *M = gsl_matrix_complex_alloc(n, n);
  gsl_vector_complex *b = gsl_vector_complex_alloc(n);
  gsl_vector_complex *x = gsl_vector_complex_alloc(n);
  gsl_permutation *perm = gsl_permutation_alloc(n);
  int rc = CONING_OK;
  if (!M || !b || !x || !perm) {
    rc = coning_errf(err, CONING_ENOMEM, "out of memory");
    goto out;
  }
  for (size_t i = 0; i < n; i++)
    for (size_t j = 0; j < n; j++)
      gsl_matrix_complex_set(
          M, i, j, gsl_complex_rect(-sy->Slin[i * n + j], i == j ? W : 0.0));
  /* T^ = J W^2 e^{i psi0} (-i, -1, 0): T1 = J W^2 sin psi, T2 = -J W^2 cos psi
   */
  const double tu = p->unbalance * W * W;
  const gsl_complex e0 = gsl_complex_polar(tu, p->unbalance_phase);
  const gsl_complex T1 = gsl_complex_mul(e0, gsl_complex_rect(0, -1));
  const gsl_complex T2 = gsl_complex_mul_real(e0, -1.0);
  gsl_vector_complex_set_zero(b);
  for (size_t i = 0; i < nq; i++) {
    const double a1 = sy->Ainv[i * nq + 1], a2 = sy->Ainv[i * nq + 2];
    gsl_vector_complex_set(b, nq + i,
                           gsl_complex_add(gsl_complex_mul_real(T1, a1),
                                           gsl_complex_mul_real(T2, a2)));
  }
  int sg;
  int gs = gsl_linalg_complex_LU_decomp(M, perm, &sg);
  if (!gs) gs = gsl_linalg_complex_LU_solve(M, perm, b, x);
  if (gs) {
    rc = coning_errf(err, CONING_ENUMERIC,
                     "unbalance response: i Omega - S is singular (Omega %g "
                     "rad/s is a root of the system): %s",
                     W, gsl_strerror(gs));
    goto out;
  }
  for (size_t i = 0; i < n; i++) {
    const gsl_complex v = gsl_vector_complex_get(x, i);
    yre[i] = GSL_REAL(v);
    yim[i] = GSL_IMAG(v);
  }
out:
  gsl_matrix_complex_free(M);
  gsl_vector_complex_free(b);
  gsl_vector_complex_free(x);
  gsl_permutation_free(perm);
  return rc;
}

/* The amplitudes for derived p (its system assembled here). */
static int unbalance_amp(const coning_flex_params *p, double amp[U_N],
                         coning_err *err)
{
  const size_t n = p->nlin, nq = p->nq;
  const double W = p->Omega;
  for (int i = 0; i < U_N; i++)
    amp[i] = 0.0;
  double *buf = calloc(2 * n + 2 * p->nsim + nq, sizeof *buf);
  coning_flex_sys *sy = buf ? coning_flex_sys_alloc(p, err) : NULL;
  if (!sy) {
    free(buf);
    return buf ? err->code : coning_errf(err, CONING_ENOMEM, "out of memory");
  }
  double *xr = buf, *xi = buf + n, *yr = xi + n;
  int rc = coning_flex_unbalance_response(p, sy, xr, xi, err);
  if (rc) goto out;
  for (int a = 0; a < 3; a++)
    amp[U_TH1 + a] = hypot(xr[1 + a], xi[1 + a]);
  /* gamma and root loads are linear in the state: evaluate them on the real
   * and imaginary parts */
  double F[2][3], Mo[2][3], g[2];
  for (int part = 0; part < 2; part++) {
    double *y = yr, *acc = yr + p->nsim;
    memset(y, 0, p->nsim * sizeof *y);
    for (size_t i = 0; i < n; i++)
      y[i] = part ? xi[i] : xr[i];
    /* x'' = i W x': real part -W Im x', imaginary part W Re x' */
    for (size_t i = 0; i < nq; i++)
      acc[i] = part ? W * xr[nq + i] : -W * xi[nq + i];
    g[part] = coning_flex_gamma(p, y);
    coning_flex_base_loads(p, sy, 0, y, acc, F[part], Mo[part]);
  }
  amp[U_GAMMA] = hypot(g[0], g[1]);
  amp[U_F] = sqrt(F[0][0] * F[0][0] + F[1][0] * F[1][0] + F[0][1] * F[0][1] +
                  F[1][1] * F[1][1]);
  amp[U_M] = sqrt(Mo[0][0] * Mo[0][0] + Mo[1][0] * Mo[1][0] +
                  Mo[0][1] * Mo[0][1] + Mo[1][1] * Mo[1][1]);
out:
  coning_flex_sys_free(sy);
  free(buf);
  return rc;
}

/* ---- time histories ---------------------------------------------------------
 */
/* H_CONE: the coning angle as the paper reports it (Table 4 "coning angle
 * theta2"): the half-amplitude (max - min)/2 of theta2, i.e. the half-angle
 * of the cone the bearing axis sweeps about its mean direction. Under a
 * one-sided pulse train theta2 swings between 0 and twice the cone angle
 * (steady offset T I/H^2 plus a nutation of the same amplitude), so its
 * peak is twice the coning angle; for the unbalance (zero mean) the two
 * coincide. */
enum { H_TH1, H_TH2, H_TH3, H_GAMMA, H_F, H_M, H_CONE, H_N };

typedef struct {
  const coning_flex_params *p;
  void *ws; /* the integrator's model workspace */
  double peak[H_N];
  double th2_min, th2_max; /* extremes of theta2, rad */
  double *out;             /* model outputs */
  coning_csv *csv;
  coning_timeseries *series; /* the job's in-memory series, or NULL */
  double *row;
  coning_err *err;
  int failed;
  coning_plot_decim *pd; /* theta2, theta3, gamma (arcsec) for the plot */
  size_t pn;
} hist_ctx;

static int hsample(double t, const double y[], size_t dim, void *vc)
{
  (void)dim;
  hist_ctx *h = vc;
  const coning_model *m = &coning_model_flexible_dualspin;
  m->output(t, y, h->p, h->ws, h->out);
  /* output order: theta1, theta2, theta3, gamma, cone, xi, phi_dot, tau,
   * F1..F3, M1..M3 (flexible_dualspin.c) */
  const double v[H_N] = {fabs(h->out[0]),
                         fabs(h->out[1]),
                         fabs(h->out[2]),
                         fabs(h->out[3]),
                         hypot(h->out[8], h->out[9]),
                         hypot(h->out[11], h->out[12])};
  for (int i = 0; i < H_CONE; i++)
    if (v[i] > h->peak[i]) h->peak[i] = v[i];
  h->th2_min = fmin(h->th2_min, h->out[1]);
  h->th2_max = fmax(h->th2_max, h->out[1]);
  h->peak[H_CONE] = 0.5 * (h->th2_max - h->th2_min);
  if (h->series &&
      coning_timeseries_append_t(h->series, t, h->out, m->noutputs, h->err))
    return h->failed = 1, -1;
  if (h->csv &&
      coning_model_csv_row(h->csv, m, m->noutputs, t, h->out, h->row, h->err))
    return h->failed = 1, -1;
  if (h->pd) {
    const double pv[3] = {h->out[1] * ARCSEC, h->out[2] * ARCSEC,
                          h->out[3] * ARCSEC};
    coning_plot_decim_add(h->pd, t, pv);
    h->pn++;
  }
  return 0;
}

/* Integrate p with the run settings; peaks into peak[H_N]. With out, write
 * DIR/name.csv and a plot; with series, fill it (SI, the model's display
 * units) with the same rows. */
static int history(const coning_flex_params *p, const resp_settings *s,
                   coning_outdir *out, const char *name,
                   coning_timeseries *series, double peak[H_N], coning_err *err)
{
  const coning_model *m = &coning_model_flexible_dualspin;
  coning_integ_opts o;
  coning_run_settings_opts(&s->run, &o);
  hist_ctx h;
  memset(&h, 0, sizeof h);
  h.p = p, h.err = err;
  h.th2_min = INFINITY, h.th2_max = -INFINITY;
  int rc = CONING_OK;
  const size_t dim = p->nsim;
  double *buf = calloc(2 * dim + 2 * (m->noutputs + 1), sizeof *buf);
  coning_integ *w = NULL;
  if (!buf) return coning_errf(err, CONING_ENOMEM, "out of memory");
  double *y0 = buf, *y1 = buf + dim;
  h.out = y1 + dim;
  h.row = h.out + m->noutputs + 1;
  if (series && (rc = coning_timeseries_begin_model(series, m, p, err)))
    goto done;
  h.series = series;
  if (out) {
    char fn[96];
    snprintf(fn, sizeof fn, "%s.csv", name);
    if ((rc = coning_model_csv_open(out, fn, m, m->noutputs, &h.csv, err)))
      goto done;
    if (s->plots && !(h.pd = coning_plot_decim_alloc(3, CONING_PLOT_DECIM_BINS,
                                                     o.t0, o.t_end))) {
      rc = coning_errf(err, CONING_ENOMEM, "out of memory");
      goto done;
    }
  }
  if ((rc = m->init(p, y0, err))) goto done;
  if (!(w = coning_integ_alloc(m, p, &o, err))) {
    rc = err->code;
    goto done;
  }
  h.ws = coning_integ_ws(w);
  coning_integ_stats st;
  rc = coning_integ_run(w, y0, hsample, &h, y1, &st, err);
  if (h.csv) {
    rc = coning_csv_end(h.csv, rc, err);
    h.csv = NULL;
  }
  if (!rc && h.pd && h.pn > 1) {
    coning_figure fig;
    memset(&fig, 0, sizeof fig);
    static const char *const tl[] = {"theta2 (coning)",
                                     "theta3 (platform pointing)",
                                     "gamma (antenna pointing)"};
    const size_t cap = coning_plot_decim_cap(h.pd);
    double *xy = malloc(6 * cap * sizeof *xy);
    if (!xy) rc = coning_errf(err, CONING_ENOMEM, "out of memory");
    for (int i = 0; i < 3 && xy; i++) {
      double *xs = xy + 2 * (size_t)i * cap, *ys = xs + cap;
      const size_t n = coning_plot_decim_get(h.pd, (size_t)i, xs, ys);
      fig.panel[i] =
          (coning_panel){.title = tl[i], .xlabel = "t (s)", .ylabel = "arcsec"};
      fig.panel[i].series[0] = (coning_series){xs, ys, n, NULL, 0};
      fig.panel[i].nseries = 1;
    }
    fig.npanels = 3;
    if (xy) rc = coning_plot_write(&fig, out, name, err);
    free(xy);
  }
  memcpy(peak, h.peak, sizeof h.peak);
done:
  coning_csv_discard(h.csv);
  coning_integ_free(w);
  coning_plot_decim_free(h.pd);
  free(buf);
  return rc;
}

/* A derived copy of p with one REAL field changed (off), or two. */
static int variant2(coning_flex_params *q, const coning_flex_params *p,
                    size_t off1, double v1, size_t off2, double v2,
                    coning_err *err)
{
  *q = *p;
  *(double *)((char *)q + off1) = v1;
  if (off2 != (size_t)-1) *(double *)((char *)q + off2) = v2;
  return coning_flex_rederive(q, err);
}

#define OFF(f) offsetof(coning_flex_params, f)

static void res_peaks(coning_summary *s, const char *pre, const double pk[H_N])
{
  static const char *const nm[] = {"theta1",     "theta2",     "theta3",
                                   "gamma",      "root_force", "root_moment",
                                   "cone_theta2"};
  static const char *const un[] = {"arcsec", "arcsec", "arcsec", "arcsec",
                                   "N",      "N m",    "arcsec"};
  static const char *const doc[] = {
      NULL,
      NULL,
      NULL,
      NULL,
      NULL,
      NULL,
      "coning angle: half-amplitude (max - min)/2 of theta2 (002 Table 4: "
      "160 arcsec under the jet pulses)"};
  for (int i = 0; i < H_N; i++) {
    char k[96];
    snprintf(k, sizeof k, "%s_%s", pre, nm[i]);
    const int ang = i < 4 || i == H_CONE;
    coning_summary_result(s, k, ang ? pk[i] * ARCSEC : pk[i], un[i], doc[i]);
  }
}

static int figs34(coning_job *job, const coning_flex_params *p,
                  const resp_settings *s, coning_err *err)
{
  const size_t n = (size_t)s->r_n;
  double base[U_N];
  int rc = unbalance_amp(p, base, err);
  if (rc) return rc;
  double *v = calloc(n * (U_N + 1), sizeof *v);
  if (!v) return coning_errf(err, CONING_ENOMEM, "out of memory");
  coning_csv *csv = NULL;
  if (job->out) {
    static const char *const names[] = {"Omega_over_sigma1",
                                        "theta1",
                                        "theta2",
                                        "theta3",
                                        "gamma",
                                        "root_force",
                                        "root_moment",
                                        "theta2_norm",
                                        "theta3_norm",
                                        "gamma_norm"};
    static const char *const units[] = {
        "", "arcsec", "arcsec", "arcsec", "arcsec", "N", "N m", "", "", ""};
    if ((rc = coning_csv_open(job->out, "unbalance_sweep.csv", 10, names, units,
                              &csv, err)))
      goto out;
  }
  for (size_t k = 0; k < n && !rc; k++) {
    const double u = n > 1 ? (double)k / (double)(n - 1) : 0.0;
    const double r = s->r_from * pow(s->r_to / s->r_from, u);
    const double sig = fabs(p->Omega) / r; /* sigma1 = sigma2 = Omega/r */
    coning_flex_params q;
    double a[U_N];
    rc = variant2(&q, p, OFF(sigma_set[0]), sig, OFF(sigma_set[1]), sig, err);
    if (!rc) rc = unbalance_amp(&q, a, err);
    if (rc) {
      coning_err_prefix(err, "Omega/sigma1 = %g: ", r);
      break;
    }
    v[k] = r;
    for (int i = 0; i < U_N; i++)
      v[(size_t)(1 + i) * n + k] = a[i];
    if (csv) {
      const double row[10] = {r,
                              a[0] * ARCSEC,
                              a[1] * ARCSEC,
                              a[2] * ARCSEC,
                              a[3] * ARCSEC,
                              a[4],
                              a[5],
                              a[1] / base[1],
                              base[2] > 0 ? a[2] / base[2] : NAN,
                              base[3] > 0 ? a[3] / base[3] : NAN};
      rc = coning_csv_row(csv, row, err);
    }
  }
  if (csv) {
    rc = coning_csv_end(csv, rc, err);
  }
  if (!rc) {
    coning_summary_result_array(job->summary, "fig34_ratio", v, n, "1");
    static const char *const an[] = {"fig34_theta1",     "fig34_theta2",
                                     "fig34_theta3",     "fig34_gamma",
                                     "fig34_root_force", "fig34_root_moment"};
    for (int i = 0; i < U_N; i++) {
      double *col = v + (size_t)(1 + i) * n;
      for (size_t k = 0; k < n && i < 4; k++)
        col[k] *= ARCSEC;
      coning_summary_result_array(job->summary, an[i], col, n,
                                  i < 4    ? "arcsec"
                                  : i == 4 ? "N"
                                           : "N m");
      for (size_t k = 0; k < n && i < 4; k++)
        col[k] /= ARCSEC;
    }
  }
  if (!rc && job->out && s->plots) {
    double *nv = malloc(5 * n * sizeof *nv);
    if (!nv) {
      rc = coning_errf(err, CONING_ENOMEM, "out of memory");
      goto out;
    }
    for (size_t k = 0; k < n; k++) {
      nv[k] = v[(1 + U_TH3) * n + k] / base[U_TH3];
      nv[n + k] = v[(1 + U_GAMMA) * n + k] / base[U_GAMMA];
      nv[2 * n + k] = v[(1 + U_TH2) * n + k] / base[U_TH2];
      nv[3 * n + k] = v[(1 + U_F) * n + k] / base[U_F];
      nv[4 * n + k] = v[(1 + U_M) * n + k] / base[U_M];
    }
    coning_figure fig;
    memset(&fig, 0, sizeof fig);
    fig.npanels = 3;
    fig.panel[0] = (coning_panel){.title = "Fig. 3: peak theta3 and gamma "
                                           "(normalised by the baseline)",
                                  .xlabel = "Omega/sigma1",
                                  .ylabel = "ratio",
                                  .logy = 1};
    fig.panel[0].series[0] = (coning_series){v, nv, n, "theta3", 0};
    fig.panel[0].series[1] = (coning_series){v, nv + n, n, "gamma", 2};
    fig.panel[0].nseries = 2;
    fig.panel[1] = (coning_panel){.title = "Fig. 4: coning theta2 "
                                           "(normalised by the baseline)",
                                  .xlabel = "Omega/sigma1",
                                  .ylabel = "ratio",
                                  .logy = 1};
    fig.panel[1].series[0] = (coning_series){v, nv + 2 * n, n, "theta2", 0};
    fig.panel[1].nseries = 1;
    /* linear axis: over this range (0.2 .. 15 for the baseline) a log
     * axis carried a single tick label */
    fig.panel[2] = (coning_panel){.title = "peak transverse root force and "
                                           "moment (normalised by the "
                                           "baseline)",
                                  .xlabel = "Omega/sigma1",
                                  .ylabel = "ratio"};
    fig.panel[2].series[0] = (coning_series){v, nv + 3 * n, n, "force", 0};
    fig.panel[2].series[1] = (coning_series){v, nv + 4 * n, n, "moment", 2};
    fig.panel[2].nseries = 2;
    rc = coning_plot_write(&fig, job->out, "fig3_fig4", err);
    free(nv);
  }
out:
  free(v);
  return rc;
}

static int fig5(coning_job *job, const coning_flex_params *p,
                const resp_settings *s, coning_err *err)
{
  const size_t nr = s->f5_nratio, n = (size_t)s->f5_n;
  const double fp = 1.0 / p->jet_interval; /* pulse frequency, Hz */
  double *x = malloc(n * sizeof *x), *g = malloc(nr * n * sizeof *g);
  int rc = CONING_OK;
  coning_csv *csv = NULL;
  if (!x || !g) {
    rc = coning_errf(err, CONING_ENOMEM, "out of memory");
    goto out;
  }
  if (job->out) {
    static const char *const names[] = {"sigma3_over_sigma1",
                                        "pulse_freq_over_sigma1", "gamma_max",
                                        "theta3_max"};
    static const char *const units[] = {"", "", "arcsec", "arcsec"};
    if ((rc =
             coning_csv_open(job->out, "fig5.csv", 4, names, units, &csv, err)))
      goto out;
  }
  resp_settings s2 = *s;
  for (size_t c = 0; c < nr && !rc; c++)
    for (size_t k = 0; k < n && !rc; k++) {
      const double u = n > 1 ? (double)k / (double)(n - 1) : 0.0;
      x[k] = s->f5_from + (s->f5_to - s->f5_from) * u;
      const double sig = 2 * M_PI * fp / x[k]; /* rad/s */
      coning_flex_params q;
      rc = variant2(&q, p, OFF(sigma_set[0]), sig, OFF(sigma_set[1]), sig, err);
      if (!rc) {
        q.sigma_set[2] = s->f5_ratio[c] * sig;
        rc = coning_flex_rederive(&q, err);
      }
      double pk[H_N];
      if (!rc) rc = history(&q, &s2, NULL, "fig5", NULL, pk, err);
      if (rc) break;
      g[c * n + k] = pk[H_GAMMA] * ARCSEC;
      if (csv) {
        const double row[4] = {s->f5_ratio[c], x[k], pk[H_GAMMA] * ARCSEC,
                               pk[H_TH3] * ARCSEC};
        rc = coning_csv_row(csv, row, err);
      }
      if (job->progress)
        job->progress(job->progress_ctx, (c * n + k + 1.0) / (nr * n), "fig5");
    }
  if (csv) {
    rc = coning_csv_end(csv, rc, err);
  }
  if (!rc && job->out && s->plots) {
    coning_figure fig;
    memset(&fig, 0, sizeof fig);
    fig.npanels = 1;
    fig.height = 450;
    fig.panel[0] =
        (coning_panel){.title = "Fig. 5: peak antenna pointing error "
                                "under jet pulsing",
                       .xlabel = "pulse frequency / sigma1",
                       .ylabel = "gamma max (arcsec)"};
    /* headroom above the curves for the legend (drawn top right) */
    double gmax = 0.0;
    for (size_t i = 0; i < nr * n; i++)
      gmax = fmax(gmax, g[i]);
    fig.panel[0].xmin = x[0], fig.panel[0].xmax = x[n - 1];
    fig.panel[0].ymin = 0.0, fig.panel[0].ymax = 1.6 * gmax;
    char lab[8][32];
    for (size_t c = 0; c < nr && c < CONING_PLOT_MAX_SERIES; c++) {
      snprintf(lab[c], sizeof lab[c], "sigma3/sigma1 = %.3g", s->f5_ratio[c]);
      fig.panel[0].series[c] = (coning_series){x, g + c * n, n, lab[c], 0};
      fig.panel[0].nseries++;
    }
    rc = coning_plot_write(&fig, job->out, "fig5", err);
  }
out:
  free(x);
  free(g);
  return rc;
}

static int resp_run(coning_job *job, coning_err *err)
{
  const coning_case *c = job->c;
  const coning_flex_params *p = c->p;
  const resp_settings *s = c->s;
  coning_summary *sm = job->summary;
  int rc = CONING_OK;
  if (p->unbalance > 0.0) {
    double a[U_N];
    if ((rc = unbalance_amp(p, a, err))) return rc;
    coning_summary_result(sm, "unbalance_theta1", a[U_TH1] * ARCSEC, "arcsec",
                          "steady theta1 amplitude");
    coning_summary_result(sm, "unbalance_theta2", a[U_TH2] * ARCSEC, "arcsec",
                          "steady coning amplitude (002: 2.8 flexible, 3.0 "
                          "rigid)");
    coning_summary_result(sm, "unbalance_theta3", a[U_TH3] * ARCSEC, "arcsec",
                          "steady platform pointing error (002: 0.2)");
    coning_summary_result(sm, "unbalance_gamma", a[U_GAMMA] * ARCSEC, "arcsec",
                          "steady antenna pointing error (002: 0.97)");
    coning_summary_result(sm, "unbalance_root_force", a[U_F], "N", NULL);
    coning_summary_result(sm, "unbalance_root_moment", a[U_M], "N m", NULL);
    coning_summary_result(sm, "unbalance_rigid_theta",
                          p->unbalance / (sqrt(p->I11 * p->I22) - p->Gr) *
                              ARCSEC,
                          "arcsec", "J/(I - Gr), rigid symmetric vehicle");
    if (s->tilt != 0.0) {
      coning_flex_params t;
      if (!(rc = variant2(&t, p, OFF(theta_ps), s->tilt, (size_t)-1, 0, err)))
        rc = unbalance_amp(&t, a, err);
      if (rc) return rc;
      coning_summary_result(sm, "tilt_unbalance_theta2", a[U_TH2] * ARCSEC,
                            "arcsec", "Table 4 (002: 2.8)");
      coning_summary_result(sm, "tilt_unbalance_gamma", a[U_GAMMA] * ARCSEC,
                            "arcsec", "Table 4 (002: 1.47)");
    }
  }
  if (s->history) {
    double pk[H_N];
    const char *mine = p->sampled ? "sampled" : "continuous";
    if ((rc = history(p, s, job->out, "history", job->series, pk, err)))
      return rc;
    res_peaks(sm, "peak", pk);
    coning_summary_result_text(sm, "sensing", mine);
    if (s->compare && p->control != CONING_FLEX_NOCTRL) {
      coning_flex_params o = *p;
      o.sampled = !p->sampled;
      int r2 = coning_flex_rederive(&o, err);
      double pk2[H_N];
      if (!r2) r2 = history(&o, s, job->out, "history_other", NULL, pk2, err);
      if ((rc = r2)) return rc;
      res_peaks(sm, p->sampled ? "continuous" : "sampled", pk2);
    }
    if (s->tilt != 0.0) {
      coning_flex_params t;
      double pk3[H_N];
      if (!(rc = variant2(&t, p, OFF(theta_ps), s->tilt, (size_t)-1, 0, err)))
        rc = history(&t, s, NULL, "tilt", NULL, pk3, err);
      if (rc) return rc;
      res_peaks(sm, "tilt_peak", pk3);
    }
  }
  if (s->r_n > 0 && (rc = figs34(job, p, s, err))) return rc;
  if (s->f5_nratio > 0 && (rc = fig5(job, p, s, err))) return rc;
  return rc;
}

static int resp_check(const coning_case *c, coning_err *err)
{
  const coning_flex_params *p = c->p;
  const resp_settings *s = c->s;
  if ((s->r_n > 0 || s->f5_nratio > 0) && p->napp == 0)
    return coning_errk(err, CONING_EINPUT,
                       s->r_n > 0 ? "run.ratio_n" : "run.fig5_sigma3_ratios",
                       "ratio_n / fig5_sigma3_ratios need an appendage "
                       "(parameters.appendage is none)");
  if (s->f5_nratio > 0 && !(p->jet_force > 0.0 && p->jet_count > 0))
    return coning_errk(err, CONING_EINPUT, "run.fig5_sigma3_ratios",
                       "needs jet pulsing (parameters.jet_force, jet_count, "
                       "jet_width)");
  if (s->r_n > 0 && !(p->unbalance > 0.0))
    return coning_errk(err, CONING_EINPUT, "run.ratio_n",
                       "needs a rotor unbalance (parameters.unbalance in kg "
                       "m^2, 002: 0.021 slug ft^2)");
  return CONING_OK;
}

const coning_analysis coning_analysis_flex_response = {
    .name = "flex_response",
    .cite = "002 Figs. 3-5, Table 4",
    .doc = "pointing errors and root loads of the flexible dual-spin model: "
           "unbalance steady state, jet-pulse histories, Figs. 3-5 studies",
    .settings = settings,
    .nsettings = CONING_COUNT(settings),
    .settings_size = sizeof(resp_settings),
    .models = "flexible_dualspin",
    .check = resp_check,
    .run = resp_run,
};
