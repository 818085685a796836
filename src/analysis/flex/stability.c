/* src/analysis/flex/stability.c -- eigen-stability of the hybrid-coordinate
 * dual-spin model (seed 002, "Stability Determination by Eigenvalue
 * Analysis"; Tables 2-3).
 *
 * The continuous linear system y' = Slin y of flexible_dualspin (Eqs. 6-9
 * with Eq. 10 or Eqs. 12-13, continuous sensing) is solved by LAPACKE dgeev
 * with right eigenvectors. Each root (one per real root or conjugate pair)
 * is labelled by the coordinate that holds the largest share of its energy
 *   e_i = |lambda|^2 Re(conj(q_i) (A q)_i) + Re(conj(q_i) (K q)_i)
 * (kinetic energy split by momentum participation, plus passive potential
 * energy; the shares sum to the mode's energy). The momentum split gives a
 * platform coordinate that only counter-rotates against an appendage mode
 * (the 19-Hz torsion of Table 3) almost no share, so such a mode is
 * labelled by its modal coordinate.
 *
 * Zero roots are identified by eigenvector: |lambda| small and the vector
 * lying in the span of the structurally null directions (rotor angle phi,
 * the momentum-direction offsets theta1, theta2, and theta3 when there is
 * no control). They are excluded from the verdict, which is "stable" only
 * when every other root has a negative real part. Our realisation has four
 * zero roots with the third-order law (theta1, theta2, and the Jordan pair
 * phi, phi-dot); the paper counts five because its reduction of Eq. (12)
 * to second order carries a constant of integration (a constant torque);
 * with the three controller states realised directly, a constant tau is
 * not a closed-loop solution (it accelerates theta3). docs/flexible.md.
 *
 * Parameter study: `sweep_param` over [sweep_from, sweep_to] gives a root
 * locus (CSV + plot), the largest real part against the parameter, and the
 * stability boundary by bisection where that changes sign. The generic
 * `sweep` analysis can run this one per case too (results only). */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cjson/cJSON.h>
#include <gsl/gsl_blas.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_math.h>
#include "coning/analysis.h"
#include "coning/flex.h"
#include "coning/linalg.h"
#include "coning/plot.h"
/* last: complex.h defines the macro I, which the headers use as a name */
#include <complex.h>
#undef I

/* ---- labelled modes --------------------------------------------------------
 */

static int cmp_mode(const void *a, const void *b)
{
  const coning_flex_mode *x = a, *y = b;
  if (x->kind == CONING_FLEX_MODE_ZERO && y->kind != CONING_FLEX_MODE_ZERO)
    return -1;
  if (y->kind == CONING_FLEX_MODE_ZERO && x->kind != CONING_FLEX_MODE_ZERO)
    return 1;
  if (x->freq != y->freq) return x->freq < y->freq ? -1 : 1;
  return x->re < y->re ? -1 : x->re > y->re;
}

int coning_flex_modes(const coning_flex_params *p, const coning_flex_sys *sy,
                      coning_flex_mode *modes, size_t *nmodes, size_t *nzero,
                      double *max_re, coning_err *err)
{
  const size_t n = p->nlin, nq = p->nq;
  *nmodes = *nzero = 0;
  *max_re = -INFINITY;
  double *buf = malloc((n * n * 2 + 2 * n + 2 * nq * n) * sizeof *buf);
  double complex *q = malloc(2 * nq * sizeof *q);
  if (!buf || !q) {
    free(buf), free(q);
    return coning_errf(err, CONING_ENOMEM, "stability: out of memory (n %zu)",
                       n);
  }
  double *a = buf, *vr = buf + n * n, *wr = vr + n * n, *wi = wr + n;
  double *AV = wi + n, *KV = AV + nq * n;
  memcpy(a, sy->Slin, n * n * sizeof *a);
  int rc = coning_eig(n, a, wr, wi, vr, err);
  if (rc) goto out;
  /* A and K times the position rows of every eigenvector at once (BLAS
   * dgemm): the energy shares below then cost O(n nq) */
  {
    gsl_matrix_const_view Am = gsl_matrix_const_view_array(sy->A, nq, nq);
    gsl_matrix_const_view Km = gsl_matrix_const_view_array(sy->K, nq, nq);
    gsl_matrix_const_view Vp =
        gsl_matrix_const_view_array_with_tda(vr, nq, n, n);
    gsl_matrix_view AVm = gsl_matrix_view_array(AV, nq, n);
    gsl_matrix_view KVm = gsl_matrix_view_array(KV, nq, n);
    if (gsl_blas_dgemm(CblasNoTrans, CblasNoTrans, 1.0, &Am.matrix, &Vp.matrix,
                       0.0, &AVm.matrix) ||
        gsl_blas_dgemm(CblasNoTrans, CblasNoTrans, 1.0, &Km.matrix, &Vp.matrix,
                       0.0, &KVm.matrix)) {
      rc = coning_errf(err, CONING_EINTERNAL, "stability: dgemm failed");
      goto out;
    }
  }
  /* spectral scale for the zero test: dgeev resolves a defective zero pair
   * (phi, phi-dot Jordan block) only to ~sqrt(eps) of the scale */
  double scale = 0.0;
  for (size_t i = 0; i < n; i++)
    scale = fmax(scale, hypot(wr[i], wi[i]));
  const double ztol = 1e-6 * fmax(scale, 1.0);
  const int th3_null = p->control == CONING_FLEX_NOCTRL;
  for (size_t j = 0; j < n; j++) {
    if (wi[j] < 0.0) continue; /* the conjugate of j - 1 */
    const int pair = wi[j] > 0.0;
    double complex *Aq = q + nq;
    double tot = 0.0, nul = 0.0;
    for (size_t i = 0; i < n; i++) {
      const double complex v =
          pair ? vr[i * n + j] + _Complex_I * vr[i * n + j + 1] : vr[i * n + j];
      const double v2 = creal(v * conj(v));
      tot += v2;
      if (i < nq) {
        q[i] = v;
        if (i == 0 || i == 1 || i == 2 || (th3_null && i == 3)) nul += v2;
      }
    }
    const double lam2 = wr[j] * wr[j] + wi[j] * wi[j];
    coning_flex_mode *md = &modes[*nmodes];
    memset(md, 0, sizeof *md);
    md->re = wr[j];
    md->im = wi[j];
    md->freq = fabs(wi[j]);
    md->zeta = lam2 > 0 ? -wr[j] / sqrt(lam2) : 0.0;
    md->tau = wr[j] < 0 ? -1.0 / wr[j] : INFINITY;
    /* energy shares: |lambda|^2 A q + K q */
    for (size_t i = 0; i < nq; i++) {
      const double complex s =
          pair ? AV[i * n + j] + _Complex_I * AV[i * n + j + 1] : AV[i * n + j];
      const double complex k =
          pair ? KV[i * n + j] + _Complex_I * KV[i * n + j + 1] : KV[i * n + j];
      Aq[i] = lam2 * s + k;
    }
    double etot = 0.0, emax = -INFINITY;
    int imax = 0;
    for (size_t i = 0; i < nq; i++) {
      const double e = creal(conj(q[i]) * Aq[i]);
      etot += fabs(e);
      if (e > emax) emax = e, imax = (int)i;
    }
    md->coord = imax;
    md->share = etot > 0 ? emax / etot : 0.0;
    if (sqrt(lam2) <= ztol && tot > 0 && nul / tot > 0.99) {
      md->kind = CONING_FLEX_MODE_ZERO;
      /* name the null direction it lies along */
      double best = -1;
      int ib = 0;
      for (size_t i = 0; i < 4; i++) {
        const double v2 = creal(q[i] * conj(q[i]));
        if (v2 > best) best = v2, ib = (int)i;
      }
      snprintf(md->label, sizeof md->label, "%s",
               ib == 0   ? "zero: rotor angle (cyclic)"
               : ib == 3 ? "zero: theta3 (no control)"
                         : "zero: momentum direction");
      md->coord = ib;
      *nzero += pair ? 2 : 1;
    } else {
      if (md->re > *max_re) *max_re = md->re;
      if (imax == 0 || imax == 3) {
        md->kind = CONING_FLEX_MODE_CONTROL;
        snprintf(md->label, sizeof md->label, "%s",
                 p->control == CONING_FLEX_NOCTRL ? "rotor/theta3" : "control");
      } else if (imax == 1 || imax == 2) {
        md->kind = CONING_FLEX_MODE_NUTATION;
        snprintf(md->label, sizeof md->label, "nutation");
      } else if (imax == p->i_xi) {
        md->kind = CONING_FLEX_MODE_DAMPER;
        snprintf(md->label, sizeof md->label, "damper");
      } else {
        md->kind = CONING_FLEX_MODE_APPENDAGE;
        const size_t e = (size_t)imax - p->i_eta;
        size_t ap = 0;
        while (ap + 1 < p->napp && e >= p->app_off[ap + 1])
          ap++;
        snprintf(md->label, sizeof md->label, "%s (app %zu)",
                 coning_appendage_label(p->app[ap], e - p->app_off[ap]),
                 ap + 1);
      }
    }
    (*nmodes)++;
  }
  qsort(modes, *nmodes, sizeof *modes, cmp_mode);
out:
  free(buf);
  free(q);
  return rc;
}

int coning_flex_sampled_stability(const coning_flex_params *p,
                                  const coning_flex_sys *sy, double dt,
                                  double *max_re_eq, size_t *nunit,
                                  coning_err *err)
{
  *max_re_eq = NAN;
  *nunit = 0;
  if (!p->sampled || p->nh == 0)
    return coning_errf(err, CONING_EINPUT,
                       "sampled stability: the case has no sampled control "
                       "(parameters.sampled, control)");
  const size_t m = p->nlin + p->nh, ns = p->nsim, nq = p->nq;
  gsl_matrix *S = gsl_matrix_alloc(m, m), *E = gsl_matrix_alloc(m, m);
  double *M = malloc(m * m * 3 * sizeof *M);
  double *vr = malloc(m * m * sizeof *vr);
  int rc = CONING_OK;
  if (!S || !E || !M || !vr) {
    rc = coning_errf(err, CONING_ENOMEM, "out of memory");
    goto out;
  }
  for (size_t i = 0; i < m; i++)
    for (size_t j = 0; j < m; j++)
      gsl_matrix_set(S, i, j, sy->S[i * ns + j] * dt);
  if (gsl_linalg_exponential_ss(S, E, GSL_PREC_DOUBLE)) {
    rc = coning_errf(err, CONING_ENUMERIC,
                     "sampled stability: matrix exponential failed (dt %g s)",
                     dt);
    goto out;
  }
  /* monodromy = R e^{S dt}: the held values take theta3 (and theta3') at
   * the sampling instant */
  for (size_t i = 0; i < m; i++) {
    size_t src = i;
    if (i == p->i_hold) src = 3;
    if (p->nh == 2 && i == p->i_hold + 1) src = nq + 3;
    for (size_t j = 0; j < m; j++)
      M[i * m + j] = gsl_matrix_get(E, src, j);
  }
  double *wr = M + m * m, *wi = wr + m;
  rc = coning_eig(m, M, wr, wi, vr, err);
  double mx = -INFINITY;
  for (size_t j = 0; j < m && !rc; j++) {
    const double mod = hypot(wr[j], wi[j]);
    double tot = 0, nul = 0;
    for (size_t i = 0; i < m; i++) {
      const double v = vr[i * m + j];
      tot += v * v;
      if (i <= 2) nul += v * v;
    }
    /* mu = 1 along phi, theta1, theta2 (the continuous zero roots); the
     * defective phi pair is resolved to ~sqrt(eps) */
    if (hypot(wr[j] - 1.0, wi[j]) < 1e-6 && tot > 0 && nul / tot > 0.99) {
      (*nunit)++;
      continue;
    }
    if (mod > 0) mx = fmax(mx, log(mod) / dt);
  }
  if (!rc) *max_re_eq = mx;
out:
  gsl_matrix_free(S);
  gsl_matrix_free(E);
  free(M);
  free(vr);
  return rc;
}

/* ---- settings -------------------------------------------------------------
 */
typedef struct {
  char sweep_param[64];
  char sweep_from[64], sweep_to[64];
  int sweep_n;
  int sweep_log;
  double tilt; /* theta_ps for the Table 3 comparison, rad */
  int plots;
} stab_settings;

static const coning_param settings[] = {
    CONING_PARAM_STR(CONING_SEC_SETTINGS, stab_settings, sweep_param,
                     "sweep_param", 0, NULL,
                     "model parameter for a root-locus study (empty: none)"),
    CONING_PARAM_STR(CONING_SEC_SETTINGS, stab_settings, sweep_from,
                     "sweep_from", 0, NULL,
                     "first value, with unit (\"0.14 rad/s\")"),
    CONING_PARAM_STR(CONING_SEC_SETTINGS, stab_settings, sweep_to, "sweep_to",
                     0, NULL, "last value, with unit"),
    CONING_PARAM_INT(CONING_SEC_SETTINGS, stab_settings, sweep_n, "sweep_n", 41,
                     2, 100000, "points of the study"),
    CONING_PARAM_ENUM(CONING_SEC_SETTINGS, stab_settings, sweep_log,
                      "sweep_scale", "lin|log", 0, "spacing of the points"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, stab_settings, tilt,
                      "theta_ps_compare", "rad", 0.07, -0.5, 0.5, 0,
                      "platform tilt of the Table 3 comparison (0: skip)"),
    CONING_PARAM_BOOL(CONING_SEC_SETTINGS, stab_settings, plots, "plots", 1,
                      "write PNG and SVG plots"),
};

/* The modes of derived p, its system assembled for the purpose. */
static int modes_of(const coning_flex_params *p, coning_flex_mode *modes,
                    size_t *nm, size_t *nz, double *max_re, coning_err *err)
{
  coning_flex_sys *sy = coning_flex_sys_alloc(p, err);
  if (!sy) return err->code;
  const int rc = coning_flex_modes(p, sy, modes, nm, nz, max_re, err);
  coning_flex_sys_free(sy);
  return rc;
}

/* The modes of a copy of base with the REAL parameter at `off` set to v. */
static int eval_max_re(const coning_flex_params *base, size_t off, double v,
                       coning_flex_mode *modes, size_t *nm, double *max_re,
                       coning_err *err)
{
  coning_flex_params q = *base;
  size_t nz;
  *(double *)((char *)&q + off) = v;
  int rc = coning_flex_rederive(&q, err);
  if (!rc) rc = modes_of(&q, modes, nm, &nz, max_re, err);
  return rc;
}

static const char *verdict(double max_re, double scale)
{
  const double tol = 1e-9 * fmax(scale, 1.0);
  return max_re < -tol ? "stable" : max_re <= tol ? "marginal" : "unstable";
}

static double mode_scale(const coning_flex_mode *m, size_t n)
{
  double s = 0;
  for (size_t i = 0; i < n; i++)
    s = fmax(s, hypot(m[i].re, m[i].im));
  return s;
}

/* The nutation (coning) root: the nutation-labelled mode with the largest
 * share; NULL if none. */
static const coning_flex_mode *coning_mode(const coning_flex_mode *m, size_t n)
{
  const coning_flex_mode *b = NULL;
  for (size_t i = 0; i < n; i++)
    if (m[i].kind == CONING_FLEX_MODE_NUTATION && (!b || m[i].share > b->share))
      b = &m[i];
  return b;
}

/* Appendage mode of coordinate e with the largest share. */
static const coning_flex_mode *app_mode(const coning_flex_mode *m, size_t n,
                                        int e)
{
  const coning_flex_mode *b = NULL;
  for (size_t i = 0; i < n; i++)
    if (m[i].kind == CONING_FLEX_MODE_APPENDAGE && m[i].coord == e &&
        (!b || m[i].share > b->share))
      b = &m[i];
  return b;
}

static int write_modes(coning_outdir *o, const coning_flex_params *p,
                       const coning_flex_mode *m, size_t n, coning_err *err)
{
  static const char *const names[] = {"re",  "im",   "freq",  "zeta",
                                      "tau", "kind", "coord", "share"};
  static const char *const units[] = {"1/s", "rad/s", "Hz", "",
                                      "s",   "",      "",   ""};
  coning_csv *csv;
  int rc =
      coning_csv_open_text(o, "modes.csv", 8, names, units, "label", &csv, err);
  if (rc) return rc;
  for (size_t i = 0; i < n && !rc; i++) {
    const double row[8] = {m[i].re,    m[i].im,   m[i].freq / (2 * M_PI),
                           m[i].zeta,  m[i].tau,  m[i].kind,
                           m[i].coord, m[i].share};
    char lab[96], cn[16];
    snprintf(lab, sizeof lab, "%s [%s]", m[i].label,
             coning_flex_coord_name(p, (size_t)m[i].coord, cn, sizeof cn));
    rc = coning_csv_row_text(csv, row, lab, err);
  }
  return coning_csv_end(csv, rc, err);
}

static void summary_modes(coning_summary *s, const coning_flex_params *p,
                          const coning_flex_mode *m, size_t n)
{
  cJSON *r = coning_summary_results(s);
  cJSON *arr = cJSON_AddArrayToObject(r, "modes");
  for (size_t i = 0; i < n; i++) {
    cJSON *o = cJSON_CreateObject();
    char cn[16];
    cJSON_AddStringToObject(o, "label", m[i].label);
    cJSON_AddStringToObject(
        o, "coordinate",
        coning_flex_coord_name(p, (size_t)m[i].coord, cn, sizeof cn));
    cJSON_AddNumberToObject(o, "re", m[i].re);
    cJSON_AddNumberToObject(o, "im", m[i].im);
    cJSON_AddNumberToObject(o, "freq_Hz", m[i].freq / (2 * M_PI));
    cJSON_AddNumberToObject(o, "zeta", m[i].zeta);
    if (isfinite(m[i].tau)) cJSON_AddNumberToObject(o, "tau_s", m[i].tau);
    cJSON_AddNumberToObject(o, "share", m[i].share);
    cJSON_AddItemToArray(arr, o);
  }
}

/* Table 3: fixed-base vs spinning frequency and damping of every appendage
 * mode, at the case's theta_ps, at 0 and at the comparison tilt. */
static int table3(coning_job *job, const coning_flex_params *p,
                  const stab_settings *st, coning_err *err)
{
  const size_t N = p->nmodes;
  if (N == 0) return CONING_OK;
  coning_flex_mode *m = malloc(2 * p->nlin * sizeof *m);
  if (!m) return coning_errf(err, CONING_ENOMEM, "out of memory");
  double *f = calloc(N * 4, sizeof *f);
  if (!f) {
    free(m);
    return coning_errf(err, CONING_ENOMEM, "out of memory");
  }
  int rc = CONING_OK;
  const double tilts[2] = {0.0, st->tilt};
  const int ncol = st->tilt != 0.0 ? 2 : 1;
  int tilt_ok = 1;
  for (int c = 0; c < ncol && !rc; c++) {
    size_t nm = 0;
    double mr;
    rc = eval_max_re(p, offsetof(coning_flex_params, theta_ps), tilts[c], m,
                     &nm, &mr, err);
    if (rc == CONING_EINPUT && c == 1) {
      /* The tilt's product of inertia I13 cannot be carried by what is left
       * of I once the appendage is taken out (A not positive definite):
       * e.g. builtin:calibrated leaves 4.07 slug ft^2 of axial inertia,
       * and |I13| = 72.6 needs more (docs/flexible.md). No column, no
       * failure. */
      tilt_ok = 0;
      rc = CONING_OK;
      err->code = 0;
      err->msg[0] = '\0';
      for (size_t k = 0; k < N; k++)
        f[k * 4 + 2] = f[k * 4 + 3] = NAN;
      continue;
    }
    for (size_t k = 0; k < N && !rc; k++) {
      const coning_flex_mode *am = app_mode(m, nm, (int)(p->i_eta + k));
      f[k * 4 + 2 * c] = am ? am->freq / (2 * M_PI) : NAN;
      f[k * 4 + 2 * c + 1] = am ? am->zeta : NAN;
    }
  }
  if (ncol > 1)
    coning_summary_result(job->summary, "table3_tilt_physical", tilt_ok, "1",
                          "1 if theta_ps_compare leaves A positive definite");
  coning_csv *csv = NULL;
  if (!rc && job->out) {
    static const char *const names[] = {"mode",      "fixed_freq", "fixed_zeta",
                                        "spin_freq", "spin_zeta",  "tilt_freq",
                                        "tilt_zeta"};
    static const char *const units[] = {"", "Hz", "", "Hz", "", "Hz", ""};
    rc = coning_csv_open_text(job->out, "table3.csv", 7, names, units, "label",
                              &csv, err);
  }
  for (size_t k = 0; k < N && !rc; k++) {
    size_t ap = 0;
    while (ap + 1 < p->napp && k >= p->app_off[ap + 1])
      ap++;
    const coning_appendage *a = p->app[ap];
    const size_t ka = k - p->app_off[ap];
    const double row[7] = {(double)(k + 1),
                           coning_flex_sigma(p, ap, ka) / (2 * M_PI),
                           coning_flex_delta(p, ap, ka),
                           f[k * 4],
                           f[k * 4 + 1],
                           f[k * 4 + 2],
                           f[k * 4 + 3]};
    if (csv)
      rc = coning_csv_row_text(csv, row, coning_appendage_label(a, ka), err);
    char nm[64];
    snprintf(nm, sizeof nm, "table3_mode%zu_freq_spin", k + 1);
    coning_summary_result(job->summary, nm, f[k * 4], "Hz",
                          "appendage mode in the spinning system, theta_ps 0");
    snprintf(nm, sizeof nm, "table3_mode%zu_zeta_spin", k + 1);
    coning_summary_result(job->summary, nm, f[k * 4 + 1], "1", NULL);
    if (ncol > 1) {
      snprintf(nm, sizeof nm, "table3_mode%zu_freq_tilt", k + 1);
      coning_summary_result(job->summary, nm, f[k * 4 + 2], "Hz",
                            "with theta_ps = theta_ps_compare");
      snprintf(nm, sizeof nm, "table3_mode%zu_zeta_tilt", k + 1);
      coning_summary_result(job->summary, nm, f[k * 4 + 3], "1", NULL);
    }
  }
  if (csv) {
    rc = coning_csv_end(csv, rc, err);
  }
  free(f);
  free(m);
  return rc;
}

/* Root locus over the swept parameter. */
static int locus(coning_job *job, const coning_flex_params *p,
                 const stab_settings *st, coning_err *err)
{
  const coning_case *c = job->c;
  const coning_param *par = coning_param_find(
      c->model->params, c->model->nparams, CONING_SEC_PARAM, st->sweep_param);
  double v0, v1;
  int rc;
  if ((rc = coning_units_parse(c->units, st->sweep_from, par->unit, &v0, err)))
    return coning_err_prefix(err, "run: sweep_from: ");
  if ((rc = coning_units_parse(c->units, st->sweep_to, par->unit, &v1, err)))
    return coning_err_prefix(err, "run: sweep_to: ");
  if (st->sweep_log && !(v0 > 0 && v1 > 0))
    return coning_errf(err, CONING_EINPUT,
                       "run: sweep_scale: log needs positive end points, got "
                       "%g and %g %s",
                       v0, v1, par->unit);
  const size_t np = (size_t)st->sweep_n, n = p->nlin;
  coning_flex_mode *m = malloc(n * sizeof *m);
  double *vals = malloc(np * sizeof *vals), *mre = malloc(np * sizeof *mre);
  double *lx = malloc(np * n * sizeof *lx), *ly = malloc(np * n * sizeof *ly);
  int *lk = malloc(np * n * sizeof *lk);
  size_t nl = 0;
  coning_csv *csv = NULL;
  if (!m || !vals || !mre || !lx || !ly || !lk) {
    rc = coning_errf(err, CONING_ENOMEM, "out of memory");
    goto out;
  }
  if (job->out) {
    static const char *const names[] = {"value", "re",   "im",
                                        "freq",  "zeta", "kind"};
    const char *units[] = {par->unit, "1/s", "rad/s", "Hz", "", ""};
    if ((rc = coning_csv_open_text(job->out, "locus.csv", 6, names, units,
                                   "label", &csv, err)))
      goto out;
  }
  size_t bound_k = np;
  for (size_t k = 0; k < np; k++) {
    const double u = np > 1 ? (double)k / (double)(np - 1) : 0.0;
    vals[k] = st->sweep_log ? v0 * pow(v1 / v0, u) : v0 + (v1 - v0) * u;
    size_t nm;
    if ((rc = eval_max_re(p, par->offset, vals[k], m, &nm, &mre[k], err))) {
      coning_err_prefix(err, "run: sweep %s = %g %s: ", st->sweep_param,
                        vals[k], par->unit);
      goto out;
    }
    for (size_t i = 0; i < nm; i++) {
      if (m[i].kind == CONING_FLEX_MODE_ZERO) continue;
      lx[nl] = m[i].re, ly[nl] = m[i].im, lk[nl] = m[i].kind, nl++;
      if (csv) {
        const double row[6] = {vals[k],   m[i].re,
                               m[i].im,   m[i].freq / (2 * M_PI),
                               m[i].zeta, m[i].kind};
        if ((rc = coning_csv_row_text(csv, row, m[i].label, err))) goto out;
      }
    }
    if (k > 0 && bound_k == np && (mre[k - 1] < 0) != (mre[k] < 0)) bound_k = k;
    if (job->progress)
      job->progress(job->progress_ctx, (k + 1.0) / np, "locus");
  }
  if (csv) {
    rc = coning_csv_commit(csv, err);
    csv = NULL;
    if (rc) goto out;
  }
  coning_summary_result_array(job->summary, "sweep_values", vals, np,
                              par->unit);
  coning_summary_result_array(job->summary, "sweep_max_re", mre, np, "1/s");
  if (bound_k < np) {
    /* bisection on the sign of the largest real part: 60 halvings reach
     * the double resolution of the bracket */
    double a = vals[bound_k - 1], b = vals[bound_k], fa = mre[bound_k - 1];
    for (int it = 0; it < 60 && fabs(b - a) > 1e-12 * fabs(b); it++) {
      const double mid = st->sweep_log ? sqrt(a * b) : 0.5 * (a + b);
      size_t nm;
      double fm;
      if ((rc = eval_max_re(p, par->offset, mid, m, &nm, &fm, err))) goto out;
      if ((fm < 0) == (fa < 0))
        a = mid, fa = fm;
      else
        b = mid;
    }
    char nm[96];
    snprintf(nm, sizeof nm, "boundary_%s", st->sweep_param);
    coning_summary_result(job->summary, nm, 0.5 * (a + b), par->unit,
                          fa < 0 ? "stable below, unstable above"
                                 : "unstable below, stable above");
  } else {
    coning_summary_result_text(job->summary, "boundary",
                               mre[0] < 0 ? "stable over the whole range"
                                          : "unstable over the whole range");
  }
  if (job->out && st->plots) {
    /* root locus by kind, and max Re against the parameter */
    static const char *const kn[] = {"zero", "nutation", "damper", "control",
                                     "appendage"};
    double *bx = malloc(nl * 2 * sizeof *bx);
    if (!bx) {
      rc = coning_errf(err, CONING_ENOMEM, "out of memory");
      goto out;
    }
    coning_figure fig;
    memset(&fig, 0, sizeof fig);
    fig.npanels = 3;
    char t0[256], xl[96];
    snprintf(t0, sizeof t0, "root locus over %s = %s .. %s", st->sweep_param,
             st->sweep_from, st->sweep_to);
    snprintf(xl, sizeof xl, "%s (%s)", st->sweep_param, par->unit);
    fig.panel[0] = (coning_panel){
        .title = t0, .xlabel = "Re (1/s)", .ylabel = "Im (rad/s)"};
    fig.panel[1] = (coning_panel){.title = "low-frequency roots",
                                  .xlabel = "Re (1/s)",
                                  .ylabel = "Im (rad/s)",
                                  .ymin = 0,
                                  .ymax = 3.0};
    size_t off = 0;
    for (int kind = 1; kind <= 4; kind++) {
      size_t cnt = 0;
      for (size_t i = 0; i < nl; i++)
        if (lk[i] == kind)
          bx[off + cnt] = lx[i], bx[nl + off + cnt] = ly[i], cnt++;
      if (!cnt) continue;
      coning_series s = {bx + off, bx + nl + off, cnt, kn[kind], 1};
      fig.panel[0].series[fig.panel[0].nseries++] = s;
      fig.panel[1].series[fig.panel[1].nseries++] = s;
      off += cnt;
    }
    double xmin = 0, xmax = 0;
    for (size_t i = 0; i < nl; i++)
      if (ly[i] <= 3.0) xmin = fmin(xmin, lx[i]), xmax = fmax(xmax, lx[i]);
    fig.panel[1].xmin = xmin * 1.05, fig.panel[1].xmax = xmax * 1.05 + 1e-3;
    fig.panel[2] = (coning_panel){.title = "largest real part (zero roots "
                                           "excluded)",
                                  .xlabel = xl,
                                  .ylabel = "max Re (1/s)"};
    /* a log axis only over more than a factor 50 (as the sweep engine's
     * plots): below that PLplot labels a single decade tick */
    fig.panel[2].logx =
        st->sweep_log && np > 1 && vals[0] > 0 && vals[np - 1] / vals[0] > 50.0;
    fig.panel[2].series[0] = (coning_series){vals, mre, np, NULL, 0};
    fig.panel[2].nseries = 1;
    fig.height = 1100;
    rc = coning_plot_write(&fig, job->out, "root_locus", err);
    free(bx);
  }
out:
  coning_csv_discard(csv);
  free(m), free(vals), free(mre), free(lx), free(ly), free(lk);
  return rc;
}

static int stab_run(coning_job *job, coning_err *err)
{
  const coning_case *c = job->c;
  const coning_flex_params *p = c->p;
  const stab_settings *st = c->s;
  coning_flex_mode *m = malloc(p->nlin * sizeof *m);
  if (!m) return coning_errf(err, CONING_ENOMEM, "out of memory");
  size_t nm, nz;
  double mr;
  coning_flex_sys *sy = coning_flex_sys_alloc(p, err);
  int rc = sy ? coning_flex_modes(p, sy, m, &nm, &nz, &mr, err) : err->code;
  if (rc) goto out;
  const double scale = mode_scale(m, nm);
  const char *v = verdict(mr, scale);
  coning_summary *s = job->summary;
  coning_summary_result_text(s, "verdict", v);
  coning_summary_result(s, "stable", strcmp(v, "stable") == 0, "1",
                        "1 if every non-zero root has Re < 0");
  coning_summary_result(s, "max_re", mr, "1/s",
                        "largest real part, zero roots excluded");
  coning_summary_result(s, "zero_roots", (double)nz, "1",
                        "paper: 5 (see docs/flexible.md for ours)");
  coning_summary_result(s, "states", (double)p->nlin, "1", NULL);
  const coning_flex_mode *cm = coning_mode(m, nm);
  const double s0 = p->napp ? coning_flex_sigma(p, 0, 0) : NAN;
  if (cm) {
    coning_summary_result(s, "coning_freq", cm->freq, "rad/s",
                          "nutation (coning) root");
    coning_summary_result(s, "coning_zeta", cm->zeta, "1", NULL);
    coning_summary_result(s, "coning_tau", cm->tau, "s",
                          "nutation time constant");
    coning_summary_result(s, "V3", cm->freq / s0, "1",
                          "coning frequency / sigma_1 (Table 2: 0.1003)");
  }
  for (size_t k = 0; k < p->nmodes && k < 3; k++) {
    const coning_flex_mode *am = app_mode(m, nm, (int)(p->i_eta + k));
    char nmk[16];
    snprintf(nmk, sizeof nmk, "V_mode%zu", k + 1);
    coning_summary_result(s, nmk, am ? am->freq / s0 : NAN, "1",
                          "appendage root / sigma_1 (Table 2: 1.501, 1.333)");
  }
  if (p->sampled && p->nh > 0) {
    double sre;
    size_t nu;
    if ((rc = coning_flex_sampled_stability(p, sy, p->dt_hold, &sre, &nu, err)))
      goto out;
    coning_summary_result(s, "sampled_max_re", sre, "1/s",
                          "max ln|mu|/dt of the sampled-data monodromy "
                          "(Eq. 14), unit roots excluded");
    coning_summary_result_text(s, "sampled_verdict",
                               sre < 0 ? "stable" : "unstable");
    coning_summary_result(s, "sampled_unit_roots", (double)nu, "1", NULL);
  }
  summary_modes(s, p, m, nm);
  if (job->out && (rc = write_modes(job->out, p, m, nm, err))) goto out;
  if ((rc = table3(job, p, st, err))) goto out;
  if (st->sweep_param[0]) rc = locus(job, p, st, err);
out:
  coning_flex_sys_free(sy);
  free(m);
  return rc;
}

static int stab_check(const coning_case *c, coning_err *err)
{
  const stab_settings *st = c->s;
  if (!st->sweep_param[0]) return CONING_OK;
  const coning_param *par = coning_param_find(
      c->model->params, c->model->nparams, CONING_SEC_PARAM, st->sweep_param);
  if (!par || par->type != CONING_REAL)
    return coning_errk(err, CONING_EINPUT, "run.sweep_param",
                       "\"%s\" is not a real parameter of model %s",
                       st->sweep_param, c->model->name);
  if (!st->sweep_from[0] || !st->sweep_to[0])
    return coning_errk(err, CONING_EINPUT, "run.sweep_param",
                       "sweep_from and sweep_to are required with "
                       "sweep_param (values with unit, e.g. \"0.14 rad/s\")");
  return CONING_OK;
}

const coning_analysis coning_analysis_flex_stability = {
    .name = "stability",
    .cite = "002 Eqs. (6)-(13), Tables 1-3",
    .doc = "eigenvalues of the linear hybrid-coordinate model, labelled "
           "modes, zero roots, verdict, root locus, Table 3 shifts",
    .settings = settings,
    .nsettings = CONING_COUNT(settings),
    .settings_size = sizeof(stab_settings),
    .models = "flexible_dualspin",
    .check = stab_check,
    .run = stab_run,
};
