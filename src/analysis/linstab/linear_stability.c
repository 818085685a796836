/* src/analysis/linstab/linear_stability.c -- the analysis
 * `linear_stability`: linear stability about the steady motion of any model
 * that declares one (coning/linstab.h; docs/linear-stability.md).
 *
 * For the deck's case: the steady state and its residual, the Jacobian
 * (analytic or differences, with its error estimate), the roots with zero
 * roots identified and excluded, labelled modes, the verdict, frequencies
 * and time constants, Floquet multipliers for a periodic steady motion, and
 * the model's energy-sink estimates beside the nutation root with their
 * reliability flags. Files: modes.csv, jacobian.csv, eigenvalues.png/svg
 * (roots in the complex plane).
 *
 * Parameter studies on the same deck: `scan` (one value over a range: root
 * locus, largest real part, nutation time constant against it, boundary by
 * bisection; scan.csv, locus.csv, scan.png) and `map_x`/`map_y` (two values
 * over a grid, run case-parallel on the sweep engine's map,
 * coning_sweep_map: map.csv and the stability map map.png). The generic
 * `sweep` analysis also runs this one per case (results only). */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cjson/cJSON.h>
#include "coning/analysis.h"
#include "coning/clock.h"
#include "coning/linstab.h"
#include "coning/plot.h"
#include "coning/sweep_map.h"
#include "coning/units.h"
#include "linstab_impl.h"

typedef struct {
  char path[96], from[64], to[64];
  int n, log;
} axis_settings;

typedef struct {
  int jacobian;
  double step;
  int check;
  double zero_tol, verdict_tol, rtol;
  axis_settings scan, mx, my;
  int threads;
  int plots;
} ls_settings;

#define S ls_settings
#define AXIS(f, name, what, ndef)                                              \
  CONING_PARAM_STR(CONING_SEC_SETTINGS, S, f.path, name, 0, NULL,              \
                   what ": a real parameter or initial value (KEY, "           \
                        "parameters.KEY, initial.KEY[i]); empty: none"),       \
      CONING_PARAM_STR(CONING_SEC_SETTINGS, S, f.from, name "_from", 0, NULL,  \
                       what ": first value, with unit (\"0.5 rad/s\")"),       \
      CONING_PARAM_STR(CONING_SEC_SETTINGS, S, f.to, name "_to", 0, NULL,      \
                       what ": last value, with unit"),                        \
      CONING_PARAM_INT(CONING_SEC_SETTINGS, S, f.n, name "_n", ndef, 2,        \
                       1000000, what ": number of values"),                    \
      CONING_PARAM_ENUM(CONING_SEC_SETTINGS, S, f.log, name "_scale",          \
                        "lin|log", 0, what ": spacing")

static const coning_param settings[] = {
    CONING_PARAM_ENUM(CONING_SEC_SETTINGS, S, jacobian, "jacobian",
                      "auto|analytic|numerical", 0,
                      "analytic Jacobian if the model has one (auto), or "
                      "central differences"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, S, step, "step", "1", 0, 0, 0.1, 0,
                      "relative difference step (0: eps^(1/3) = 6.1e-6)"),
    CONING_PARAM_BOOL(CONING_SEC_SETTINGS, S, check, "check", 1,
                      "check the Jacobian: differences at half the step "
                      "(error estimate), an analytic one against differences"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, S, zero_tol, "zero_tol", "1", 1e-6,
                      0, 0.1, CONING_F_GT_MIN,
                      "zero root: |s| below this share of the spectral "
                      "radius (multipliers: |mu - 1| below it)"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, S, verdict_tol, "verdict_tol", "1",
                      1e-9, 0, 0.1, 0,
                      "marginal: |max Re| below this share of the radius"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, S, rtol, "floquet_rtol", "1", 1e-12,
                      0, 1e-3, CONING_F_GT_MIN,
                      "integration tolerance of the monodromy (periodic "
                      "steady motion)"),
    AXIS(scan, "scan", "1-D study", 41),
    AXIS(mx, "map_x", "stability map, x axis", 41),
    AXIS(my, "map_y", "stability map, y axis", 41),
    CONING_PARAM_INT(CONING_SEC_SETTINGS, S, threads, "threads", 0, 0, 4096,
                     "map and scan threads (0: all cores)"),
    CONING_PARAM_BOOL(CONING_SEC_SETTINGS, S, plots, "plots", 1,
                      "write PNG and SVG plots"),
};
#undef S

static void opts_of(const ls_settings *st, coning_linstab_opts *o)
{
  coning_linstab_opts_default(o);
  o->jacobian = st->jacobian;
  o->step = st->step;
  o->check = st->check;
  o->zero_tol = st->zero_tol;
  o->verdict_tol = st->verdict_tol;
  o->rtol = st->rtol;
}

/* ---- an axis of a study ---------------------------------------------------- */

typedef struct {
  coning_linstab_ref ref;
  double v0, v1;
  size_t n;
  int log;
} axis;

static int axis_setup(const coning_case *c, const axis_settings *a,
                      const char *name, axis *ax, coning_err *err)
{
  memset(ax, 0, sizeof *ax);
  int rc =
      coning_linstab_ref_find(c->model, c->deck, a->path, name, &ax->ref, err);
  if (rc) return rc;
  char key[64];
  snprintf(key, sizeof key, "run.%s", name);
  if (!a->from[0] || !a->to[0])
    return coning_errk(err, CONING_EINPUT, key,
                       "%s_from and %s_to are required with %s (values with "
                       "units, e.g. \"0.5 rad/s\")",
                       name, name, name);
  const char *u = ax->ref.par->unit;
  if ((rc = coning_units_parse(c->units, a->from, u, &ax->v0, err))) {
    snprintf(key, sizeof key, "run.%s_from", name);
    return coning_errk(err, rc, key, "%s", err->msg);
  }
  if ((rc = coning_units_parse(c->units, a->to, u, &ax->v1, err))) {
    snprintf(key, sizeof key, "run.%s_to", name);
    return coning_errk(err, rc, key, "%s", err->msg);
  }
  if (a->log && !(ax->v0 > 0 && ax->v1 > 0)) {
    snprintf(key, sizeof key, "run.%s_scale", name);
    return coning_errk(err, CONING_EINPUT, key,
                       "log needs positive end points, got %g and %g %s",
                       ax->v0, ax->v1, u);
  }
  ax->n = (size_t)a->n;
  ax->log = a->log;
  return CONING_OK;
}

static double axis_value(const axis *a, size_t k)
{
  if (a->n < 2) return a->v0;
  if (k == a->n - 1) return a->v1; /* end points exactly */
  const double u = (double)k / (double)(a->n - 1);
  return a->log ? a->v0 * pow(a->v1 / a->v0, u) : a->v0 + (a->v1 - a->v0) * u;
}

/* ---- the case's report ----------------------------------------------------- */

static void summary_sink(coning_summary *s, const coning_linstab_result *r)
{
  const coning_steady *st = r->steady;
  if (!st->nsink) return;
  for (size_t j = 0; j < st->nsink; j++) {
    char nm[96], tag[40];
    size_t t = 0;
    for (const char *c = st->sink[j].name; *c && t + 1 < sizeof tag; c++)
      tag[t++] =
          (*c >= 'a' && *c <= 'z') || (*c >= '0' && *c <= '9') ? *c : '_';
    tag[t] = '\0';
    snprintf(nm, sizeof nm, "sink_%s_sigma", tag);
    coning_summary_result(s, nm, st->sink[j].sigma, "1/s",
                          "energy-sink decay rate of the nutation (> 0 "
                          "decays) from this damper");
    snprintf(nm, sizeof nm, "sink_%s_lambda", tag);
    coning_summary_result(s, nm, st->sink[j].lambda, "rad/s",
                          "nutation frequency seen in its carrier");
    snprintf(nm, sizeof nm, "sink_%s_r", tag);
    coning_summary_result(s, nm, st->sink[j].r, "1",
                          "mode-splitting parameter (> 0.05: unreliable)");
  }
  const coning_linstab_sink *k = &r->sink;
  if (!k->have) return;
  coning_summary_result(s, "sink_sigma", k->sigma, "1/s",
                        "energy-sink estimate: sum of the dampers' rates");
  coning_summary_result(s, "sink_ratio", k->ratio, "1",
                        "-Re(nutation root) / energy-sink rate");
  coning_summary_result(s, "sink_sign_agrees", k->sign_agrees, "1",
                        "1 if the energy sink and the eigenvalue agree on "
                        "stability");
  char why[200] = "";
  if (k->unreliable)
    snprintf(why + strlen(why), sizeof why - strlen(why),
             "%sdamper near resonance with the nutation (r = %.3g > 0.05)",
             why[0] ? "; " : "", k->r_max);
  if (k->cancelling)
    snprintf(why + strlen(why), sizeof why - strlen(why),
             "%sdampers' terms nearly cancel", why[0] ? "; " : "");
  if (k->carrier_resonant)
    snprintf(why + strlen(why), sizeof why - strlen(why),
             "%sa carrier turns at the inertial nutation rate",
             why[0] ? "; " : "");
  if (k->asymmetric)
    snprintf(why + strlen(why), sizeof why - strlen(why),
             "%sthe vehicle is not axisymmetric (elliptical nutation)",
             why[0] ? "; " : "");
  coning_summary_result_text(s, "sink_flag", why[0] ? why : "reliable");
}

static void summary_modes(coning_summary *s, const coning_linstab *w,
                          const coning_linstab_result *r)
{
  cJSON *res = coning_summary_results(s);
  cJSON *arr = cJSON_AddArrayToObject(res, "modes");
  for (size_t i = 0; i < r->nmodes; i++) {
    const coning_linstab_mode *m = &r->modes[i];
    cJSON *o = cJSON_CreateObject();
    char nb[32];
    cJSON_AddStringToObject(o, "label", m->label);
    if (m->coord >= 0)
      cJSON_AddStringToObject(
          o, "coordinate",
          coning_linstab_coord_name(w, (size_t)m->coord, nb, sizeof nb));
    cJSON_AddNumberToObject(o, "re", m->re);
    cJSON_AddNumberToObject(o, "im", m->im);
    cJSON_AddNumberToObject(o, "freq_Hz", m->freq / (2 * M_PI));
    cJSON_AddNumberToObject(o, "zeta", m->zeta);
    if (isfinite(m->tau)) cJSON_AddNumberToObject(o, "tau_s", m->tau);
    if (r->period > 0) {
      cJSON_AddNumberToObject(o, "mu_re", m->mu_re);
      cJSON_AddNumberToObject(o, "mu_im", m->mu_im);
    }
    cJSON_AddNumberToObject(o, "share", m->share);
    cJSON_AddBoolToObject(o, "zero", m->zero);
    cJSON_AddItemToArray(arr, o);
  }
}

static void summary_case(coning_summary *s, const coning_linstab *w,
                         const coning_linstab_result *r)
{
  const coning_steady *st = r->steady;
  coning_summary_result_text(s, "verdict",
                             coning_linstab_verdict_name(r->verdict));
  coning_summary_result(s, "stable", r->verdict == CONING_LINSTAB_STABLE, "1",
                        "1 if every non-zero root has Re < 0");
  coning_summary_result(s, "max_re", r->max_re, "1/s",
                        "largest real part, zero roots excluded (Floquet: "
                        "ln|mu|/T)");
  coning_summary_result(s, "radius", r->radius, "1/s", "spectral radius");
  coning_summary_result(s, "zero_roots", (double)r->nzero, "1",
                        "identified zero roots (cyclic coordinates, "
                        "conserved quantities)");
  coning_summary_result(s, "zero_declared", (double)r->nzero_declared, "1",
                        "declared zero-root directions");
  coning_summary_result(s, "states", (double)r->n, "1",
                        "coordinates of the linearisation");
  coning_summary_result(s, "residual", r->residual, "1",
                        "steady residual max|f_i|/scale_i per unit of the "
                        "radius (periodic: orbit closure / scale)");
  coning_summary_result_text(s, "jacobian",
                             r->analytic ? "analytic" : "numerical");
  coning_summary_result(s, "jacobian_error", r->jac_err, "1",
                        "estimated relative error of the Jacobian (analytic: "
                        "distance from differences)");
  coning_summary_result(s, "rhs_evals", (double)r->nrhs, "1", NULL);
  if (r->period > 0)
    coning_summary_result(s, "period", r->period, "s",
                          "of the periodic steady motion (Floquet)");
  if (st->note[0]) coning_summary_result_text(s, "frame", st->note);
  if (r->nutation >= 0) {
    const coning_linstab_mode *m = &r->modes[r->nutation];
    coning_summary_result(s, "nutation_re", m->re, "1/s",
                          "real part of the nutation root (< 0 decays)");
    coning_summary_result(s, "nutation_freq", m->freq, "rad/s",
                          "nutation frequency in the model's coordinates");
    coning_summary_result(s, "nutation_zeta", m->zeta, "1", NULL);
    coning_summary_result(s, "nutation_tau", m->re < 0 ? m->tau : -m->tau, "s",
                          "time constant 1/|Re| (negative: growth)");
  }
  summary_sink(s, r);
  summary_modes(s, w, r);
}

static int write_modes(coning_outdir *o, const coning_linstab *w,
                       const coning_linstab_result *r, coning_err *err)
{
  static const char *const names[] = {"re",   "im",    "freq",  "zeta",
                                      "tau",  "mu_re", "mu_im", "zero",
                                      "kind", "share"};
  static const char *const units[] = {"1/s", "rad/s", "Hz", "", "s",
                                      "",    "",      "",   "", ""};
  coning_csv *csv = NULL;
  int rc = coning_csv_open_text(o, "modes.csv", 10, names, units, "label", &csv,
                                err);
  for (size_t i = 0; i < r->nmodes && !rc; i++) {
    const coning_linstab_mode *m = &r->modes[i];
    const double row[10] = {m->re,    m->im,   m->freq / (2 * M_PI),
                            m->zeta,  m->tau,  m->mu_re,
                            m->mu_im, m->zero, m->kind,
                            m->share};
    char lab[128], nb[32];
    snprintf(lab, sizeof lab, "%s [%s]", m->label,
             m->coord >= 0
                 ? coning_linstab_coord_name(w, (size_t)m->coord, nb, sizeof nb)
                 : "-");
    rc = coning_csv_row_text(csv, row, lab, err);
  }
  if (!rc) return coning_csv_commit(csv, err);
  coning_csv_discard(csv);
  return rc;
}

/* jacobian.csv: row i = d(x_i')/dx_j (the monodromy when periodic), the
 * coordinate names as the first column's text. */
static int write_jacobian(coning_outdir *o, const coning_linstab *w,
                          const coning_linstab_result *r, coning_err *err)
{
  const size_t n = r->n;
  coning_outfile *f = NULL;
  int rc = coning_outfile_open(o, "jacobian.csv", &f, err);
  if (rc) return rc;
  FILE *fp = coning_outfile_stream(f);
  char nb[32];
  fputs(r->period > 0 ? "monodromy" : "d/dt \\ d", fp);
  for (size_t j = 0; j < n; j++)
    fprintf(fp, ",%s", coning_linstab_coord_name(w, j, nb, sizeof nb));
  fputc('\n', fp);
  for (size_t i = 0; i < n; i++) {
    fputs(coning_linstab_coord_name(w, i, nb, sizeof nb), fp);
    for (size_t j = 0; j < n; j++)
      fprintf(fp, ",%.17g", r->J[i * n + j]);
    fputc('\n', fp);
  }
  if (ferror(fp)) {
    coning_outfile_discard(f);
    return coning_errf(err, CONING_EIO, "writing jacobian.csv failed");
  }
  return coning_outfile_commit(f, err);
}

/* Roots in the complex plane by kind, with the imaginary axis dashed; a
 * second panel near the axis (out to 5 times the slowest decay or growth)
 * when the roots spread over more than a factor 20 in real part (the slow
 * nutation beside fast damper modes). */
static int plot_roots(coning_job *job, const coning_linstab_result *r,
                      coning_err *err)
{
  const size_t nm = r->nmodes;
  double *buf =
      malloc((4 * (nm + 1) * (CONING_COORD_NKIND + 1) + 8) * sizeof *buf);
  if (!buf) return coning_errf(err, CONING_ENOMEM, "out of memory");
  coning_figure fig;
  memset(&fig, 0, sizeof fig);
  char title[256];
  fig.title =
      coning_plot_title(job->c->model->name,
                        r->period > 0 ? "Floquet exponents ln(mu)/T"
                                      : "roots of the linearisation",
                        coning_deck_file(job->c->deck), title, sizeof title);
  fig.panel[0] = (coning_panel){.title = "roots s (both of each pair); "
                                         "dashed: the imaginary axis",
                                .xlabel = "Re s (1/s)",
                                .ylabel = "Im s (rad/s)"};
  fig.panel[1] = (coning_panel){.title = "near the imaginary axis",
                                .xlabel = "Re s (1/s)",
                                .ylabel = "Im s (rad/s)"};
  char labels[CONING_COORD_NKIND + 1][40];
  double lo = 0, hi = 0, immax = 0, slow = INFINITY, remax = 0;
  for (size_t i = 0; i < nm; i++) {
    const coning_linstab_mode *m = &r->modes[i];
    if (!isfinite(m->re)) continue;
    lo = fmin(lo, m->re), hi = fmax(hi, m->re), immax = fmax(immax, m->freq);
    if (!m->zero && m->re != 0) {
      slow = fmin(slow, fabs(m->re));
      remax = fmax(remax, fabs(m->re));
    }
  }
  if (!(immax > 0)) immax = fmax(hi - lo, 1.0);
  /* 8 % of the real parts' span; a tenth of the frequencies when they all
   * sit on the axis */
  const double pad = hi - lo > 0 ? 0.08 * (hi - lo) : 0.1 * immax;
  fig.panel[0].xmin = lo - pad, fig.panel[0].xmax = hi + pad;
  fig.panel[0].ymin = -1.12 * immax, fig.panel[0].ymax = 1.12 * immax;
  const int zoom = isfinite(slow) && remax > 20.0 * slow;
  double xr = 5.0 * slow, fz = 0;
  if (zoom) {
    for (size_t i = 0; i < nm; i++)
      if (fabs(r->modes[i].re) <= xr) fz = fmax(fz, r->modes[i].freq);
    if (!(fz > 0)) fz = immax;
    fig.panel[1].xmin = -xr, fig.panel[1].xmax = xr;
    fig.panel[1].ymin = -1.15 * fz, fig.panel[1].ymax = 1.15 * fz;
  }
  fig.npanels = zoom ? 2 : 1;
  /* the imaginary axis first (no label: series 0 of no legend row) */
  double *ax = buf, *ay = buf + 2;
  ax[0] = ax[1] = 0.0;
  ay[0] = -2.0 * immax, ay[1] = 2.0 * immax;
  size_t off = 4;
  for (size_t p = 0; p < fig.npanels; p++)
    fig.panel[p].series[fig.panel[p].nseries++] =
        (coning_series){ax, ay, 2, NULL, 2};
  for (int kind = -1; kind < CONING_COORD_NKIND; kind++) {
    size_t cnt = 0;
    double *x = buf + off, *y = buf + off + 2 * nm;
    for (size_t i = 0; i < nm; i++) {
      const coning_linstab_mode *m = &r->modes[i];
      if (kind < 0 ? !m->zero : (m->zero || m->kind != kind)) continue;
      if (!isfinite(m->re)) continue;
      x[cnt] = m->re, y[cnt++] = m->im;
      if (m->pair) x[cnt] = m->re, y[cnt++] = -m->im;
    }
    if (!cnt) continue;
    snprintf(labels[kind + 1], sizeof labels[0], "%s",
             kind < 0 ? "zero roots" : coning_linstab_kind_name(kind));
    const coning_series se = {x, y, cnt, labels[kind + 1], 1};
    for (size_t p = 0; p < fig.npanels; p++)
      if (fig.panel[p].nseries < CONING_PLOT_MAX_SERIES)
        fig.panel[p].series[fig.panel[p].nseries++] = se;
    off += 4 * nm;
  }
  fig.height = fig.npanels == 2 ? 820 : 460;
  coning_plot_fit_legends(&fig);
  int rc = coning_plot_write(&fig, job->out, "eigenvalues", err);
  free(buf);
  return rc;
}

/* ---- scan ------------------------------------------------------------------- */

typedef struct {
  const coning_case *c;
  const coning_linstab_opts *o;
  const void *bound;
  const axis *ax; /* 1 (scan) or 2 (map: x then y) */
  size_t nax, nx; /* map: cases k = iy * nx + ix */
  /* per case */
  double *max_re, *nut_re, *nut_freq, *sink, *ratio;
  int *verdict, *nzero;
  /* scan: every root of every case (n per case) */
  size_t nroot;
  double *root_re, *root_im;
  int *root_kind;
  size_t *root_n;
  char (*fail)[160];
} study;

static int study_case(void *vctx, size_t k, coning_err *err)
{
  study *st = vctx;
  const coning_case *c = st->c;
  double vals[2];
  if (st->nax == 1) {
    vals[0] = axis_value(&st->ax[0], k);
  } else {
    vals[0] = axis_value(&st->ax[0], k % st->nx);
    vals[1] = axis_value(&st->ax[1], k / st->nx);
  }
  const coning_linstab_ref refs[2] = {
      st->ax[0].ref, st->nax > 1 ? st->ax[1].ref : st->ax[0].ref};
  st->max_re[k] = st->nut_re[k] = st->nut_freq[k] = NAN;
  st->sink[k] = st->ratio[k] = NAN;
  st->verdict[k] = -1;
  st->nzero[k] = -1;
  if (st->root_n) st->root_n[k] = 0;
  coning_linstab *w = coning_linstab_alloc(c->model, st->o, err);
  void *q = malloc(c->model->params_size);
  int rc =
      w && q ? CONING_OK : coning_errf(err, CONING_ENOMEM, "out of memory");
  const coning_linstab_result *r = NULL;
  if (!rc)
    rc = coning_linstab_at(w, c, st->bound, q, refs, vals, st->nax, &r, err);
  if (!rc) {
    st->max_re[k] = r->max_re;
    st->verdict[k] = r->verdict;
    st->nzero[k] = (int)r->nzero;
    if (r->nutation >= 0) {
      st->nut_re[k] = r->modes[r->nutation].re;
      st->nut_freq[k] = r->modes[r->nutation].freq;
    }
    st->sink[k] = r->sink.sigma;
    st->ratio[k] = r->sink.ratio;
    if (st->root_n) {
      size_t m = 0;
      for (size_t i = 0; i < r->nmodes && m < st->nroot; i++) {
        if (r->modes[i].zero) continue;
        st->root_re[k * st->nroot + m] = r->modes[i].re;
        st->root_im[k * st->nroot + m] = r->modes[i].im;
        st->root_kind[k * st->nroot + m] = r->modes[i].kind;
        m++;
      }
      st->root_n[k] = m;
    }
  } else if (st->fail) {
    snprintf(st->fail[k], sizeof st->fail[0], "%.150s", err->msg);
  }
  free(q);
  coning_linstab_free(w);
  return rc;
}

static int study_alloc(study *st, size_t n, size_t nroot)
{
  st->max_re = malloc(n * sizeof *st->max_re);
  st->nut_re = malloc(n * sizeof *st->nut_re);
  st->nut_freq = malloc(n * sizeof *st->nut_freq);
  st->sink = malloc(n * sizeof *st->sink);
  st->ratio = malloc(n * sizeof *st->ratio);
  st->verdict = malloc(n * sizeof *st->verdict);
  st->nzero = malloc(n * sizeof *st->nzero);
  st->fail = calloc(n, sizeof *st->fail);
  st->nroot = nroot;
  if (nroot) {
    st->root_re = malloc(n * nroot * sizeof *st->root_re);
    st->root_im = malloc(n * nroot * sizeof *st->root_im);
    st->root_kind = malloc(n * nroot * sizeof *st->root_kind);
    st->root_n = malloc(n * sizeof *st->root_n);
  }
  return st->max_re && st->nut_re && st->nut_freq && st->sink && st->ratio &&
         st->verdict && st->nzero && st->fail &&
         (!nroot ||
          (st->root_re && st->root_im && st->root_kind && st->root_n));
}

static void study_free(study *st)
{
  free(st->max_re), free(st->nut_re), free(st->nut_freq), free(st->sink);
  free(st->ratio), free(st->verdict), free(st->nzero), free(st->fail);
  free(st->root_re), free(st->root_im), free(st->root_kind), free(st->root_n);
}

static void progress_fwd(void *vctx, double frac, const char *what)
{
  coning_job *job = vctx;
  if (job->progress) job->progress(job->progress_ctx, frac, what);
}

static int run_study(coning_job *job, study *st, size_t n, const char *label,
                     int threads, size_t *nfail, coning_err *err)
{
  coning_sweep_opts so;
  memset(&so, 0, sizeof so);
  so.nthreads = job->nthreads > 0 ? job->nthreads : threads;
  so.progress = job->progress ? progress_fwd : NULL;
  so.progress_ctx = job;
  so.label = label;
  int *status = malloc(n * sizeof *status);
  if (!status) return coning_errf(err, CONING_ENOMEM, "out of memory");
  int rc = coning_sweep_map(n, study_case, st, &so, status, err);
  *nfail = 0;
  for (size_t k = 0; k < n && !rc; k++)
    if (status[k]) (*nfail)++;
  free(status);
  return rc;
}

/* Bisection between two scan values: on the sign of max Re where one side
 * is stable (a damped system), on "unstable" (a root with Re above the
 * marginal band) where the other side is marginal (a conservative one:
 * roots leave the imaginary axis). */
static int boundary(const coning_case *c, const coning_linstab_opts *o,
                    const void *bound, const axis *ax, double a, int ua,
                    double b, int damped, double *at, coning_err *err)
{
  coning_linstab *w = coning_linstab_alloc(c->model, o, err);
  void *q = malloc(c->model->params_size);
  int rc =
      w && q ? CONING_OK : coning_errf(err, CONING_ENOMEM, "out of memory");
  /* 100 halvings reach the double resolution of any bracket */
  for (int it = 0; it < 100 && !rc && fabs(b - a) > 4 * DBL_EPSILON * fabs(b);
       it++) {
    const double mid = ax->log ? sqrt(a * b) : 0.5 * (a + b);
    const coning_linstab_result *r;
    if ((rc = coning_linstab_at(w, c, bound, q, &ax->ref, &mid, 1, &r, err)))
      break;
    /* damped (a stable side): the sign of max Re, not the marginal band's
     * edge (1e-9 of the radius away); conservative: the verdict */
    const int un =
        damped ? r->max_re > 0 : r->verdict == CONING_LINSTAB_UNSTABLE;
    if (un == ua)
      a = mid;
    else
      b = mid;
  }
  *at = 0.5 * (a + b);
  free(q);
  coning_linstab_free(w);
  return rc;
}

static int scan(coning_job *job, const ls_settings *ss,
                const coning_linstab_opts *o, const void *bound, size_t n0,
                coning_err *err)
{
  const coning_case *c = job->c;
  axis ax;
  int rc = axis_setup(c, &ss->scan, "scan", &ax, err);
  if (rc) return rc;
  const size_t n = ax.n;
  study st;
  memset(&st, 0, sizeof st);
  st.c = c, st.o = o, st.bound = bound, st.ax = &ax, st.nax = 1, st.nx = n;
  double *vals = malloc(n * sizeof *vals), *tau = malloc(2 * n * sizeof *tau);
  if (!vals || !tau || !study_alloc(&st, n, n0)) {
    rc = coning_errf(err, CONING_ENOMEM, "out of memory");
    goto out;
  }
  size_t nfail = 0;
  if ((rc = run_study(job, &st, n, "scan", ss->threads, &nfail, err))) goto out;
  for (size_t k = 0; k < n; k++)
    vals[k] = axis_value(&ax, k);
  if (nfail == n) {
    rc = coning_errf(err, CONING_EINPUT,
                     "run: scan: every case failed; %s = "
                     "%g: %s",
                     ax.ref.path, vals[0], st.fail[0]);
    goto out;
  }
  coning_summary *s = job->summary;
  coning_summary_result(s, "scan_cases", (double)n, "1", NULL);
  coning_summary_result(s, "scan_failed", (double)nfail, "1",
                        "cases without a steady motion or whose derive "
                        "failed (scan.csv says why)");
  coning_summary_result_array(s, "scan_values", vals, n, ax.ref.par->unit);
  coning_summary_result_array(s, "scan_max_re", st.max_re, n, "1/s");
  coning_summary_result_array(s, "scan_nutation_re", st.nut_re, n, "1/s");
  /* the first change between unstable and not, refined */
  size_t kb = n;
  for (size_t k = 1; k < n && kb == n; k++)
    if (st.verdict[k - 1] >= 0 && st.verdict[k] >= 0 &&
        (st.verdict[k - 1] == CONING_LINSTAB_UNSTABLE) !=
            (st.verdict[k] == CONING_LINSTAB_UNSTABLE))
      kb = k;
  const int u0 = st.verdict[kb < n ? kb - 1 : 0] == CONING_LINSTAB_UNSTABLE;
  double bnd = NAN;
  if (kb < n) {
    double at;
    const int damped = st.verdict[kb - 1] == CONING_LINSTAB_STABLE ||
                       st.verdict[kb] == CONING_LINSTAB_STABLE;
    if ((rc = boundary(c, o, bound, &ax, vals[kb - 1], u0, vals[kb], damped,
                       &at, err)))
      goto out;
    bnd = at;
    coning_summary_result(s, "scan_boundary", at, ax.ref.par->unit,
                          u0 ? "unstable below, not above (first change)"
                             : "not unstable below, unstable above (first "
                               "change)");
  } else {
    coning_summary_result_text(s, "scan_boundary_text",
                               u0 ? "unstable over the range"
                                  : "not unstable over the range");
  }
  if (!job->out) goto out;
  /* scan.csv and locus.csv */
  {
    static const char *const names[] = {
        "value",         "max_re",     "verdict",    "nutation_re",
        "nutation_freq", "zero_roots", "sink_sigma", "sink_ratio"};
    const char *units[] = {ax.ref.par->unit, "1/s", "",    "1/s",
                           "rad/s",          "",    "1/s", ""};
    coning_csv *csv = NULL;
    if ((rc = coning_csv_open_text(job->out, "scan.csv", 8, names, units,
                                   "error", &csv, err)))
      goto out;
    for (size_t k = 0; k < n && !rc; k++) {
      const double row[8] = {vals[k],      st.max_re[k],   st.verdict[k],
                             st.nut_re[k], st.nut_freq[k], st.nzero[k],
                             st.sink[k],   st.ratio[k]};
      rc = coning_csv_row_text(csv, row, st.fail[k], err);
    }
    if (!rc)
      rc = coning_csv_commit(csv, err);
    else
      coning_csv_discard(csv);
    if (rc) goto out;
    static const char *const ln[] = {"value", "re", "im", "kind"};
    const char *lu[] = {ax.ref.par->unit, "1/s", "rad/s", ""};
    if ((rc = coning_csv_open_text(job->out, "locus.csv", 4, ln, lu, "label",
                                   &csv, err)))
      goto out;
    for (size_t k = 0; k < n && !rc; k++)
      for (size_t i = 0; i < st.root_n[k] && !rc; i++) {
        const size_t q = k * st.nroot + i;
        const double row[4] = {vals[k], st.root_re[q], st.root_im[q],
                               st.root_kind[q]};
        rc = coning_csv_row_text(
            csv, row, coning_linstab_kind_name(st.root_kind[q]), err);
      }
    if (!rc)
      rc = coning_csv_commit(csv, err);
    else
      coning_csv_discard(csv);
    if (rc) goto out;
  }
  if (ss->plots) {
    /* root locus by kind; max Re and the nutation time constant against
     * the value */
    size_t tot = 0;
    for (size_t k = 0; k < n; k++)
      tot += st.root_n[k];
    double *lx = malloc((2 * tot + 1) * 2 * sizeof *lx);
    if (!lx) {
      rc = coning_errf(err, CONING_ENOMEM, "out of memory");
      goto out;
    }
    coning_figure fig;
    memset(&fig, 0, sizeof fig);
    char title[256], xl[128], t0l[320], t1[200];
    snprintf(t0l, sizeof t0l, "root locus, %s from %s to %s", ax.ref.path,
             ss->scan.from, ss->scan.to);
    fig.title =
        coning_plot_title(c->model->name, "linear stability scan",
                          coning_deck_file(c->deck), title, sizeof title);
    snprintf(xl, sizeof xl, "%s", ax.ref.label);
    fig.npanels = 3;
    fig.panel[0] = (coning_panel){
        .title = t0l, .xlabel = "Re s (1/s)", .ylabel = "Im s (rad/s)"};
    static char kl[CONING_COORD_NKIND][24];
    size_t off = 0;
    for (int kind = 0; kind < CONING_COORD_NKIND; kind++) {
      size_t cnt = 0;
      double *x = lx + off, *y = lx + off + 2 * tot;
      for (size_t k = 0; k < n; k++)
        for (size_t i = 0; i < st.root_n[k]; i++) {
          const size_t q = k * st.nroot + i;
          if (st.root_kind[q] != kind) continue;
          x[cnt] = st.root_re[q], y[cnt++] = st.root_im[q];
        }
      if (!cnt || fig.panel[0].nseries == CONING_PLOT_MAX_SERIES) continue;
      snprintf(kl[kind], sizeof kl[0], "%s", coning_linstab_kind_name(kind));
      fig.panel[0].series[fig.panel[0].nseries++] =
          (coning_series){x, y, cnt, kl[kind], 1};
      off += cnt;
    }
    fig.panel[1] = (coning_panel){.title = "largest real part (zero roots "
                                           "excluded; > 0 unstable)",
                                  .xlabel = xl,
                                  .ylabel = "max Re (1/s)"};
    fig.panel[1].logx = ax.log && ax.v1 / ax.v0 > 50.0;
    fig.panel[1].series[0] = (coning_series){vals, st.max_re, n, NULL, 0};
    fig.panel[1].nseries = 1;
    double bx[2] = {bnd, bnd}, by[2] = {INFINITY, -INFINITY};
    for (size_t k = 0; k < n; k++)
      if (isfinite(st.max_re[k]))
        by[0] = fmin(by[0], st.max_re[k]), by[1] = fmax(by[1], st.max_re[k]);
    if (isfinite(bnd) && by[1] >= by[0]) {
      /* the boundary, dashed */
      fig.panel[1].series[1] = (coning_series){bx, by, 2, NULL, 2};
      fig.panel[1].nseries = 2;
      snprintf(t1, sizeof t1,
               "largest real part (zero roots excluded); dashed: boundary "
               "%.10g %s",
               bnd, ax.ref.par->unit);
      fig.panel[1].title = t1;
    }
    /* time constant 1/|Re| of the nutation root, decaying and growing */
    double *td = tau, *tg = tau + n;
    for (size_t k = 0; k < n; k++) {
      const double re = st.nut_re[k];
      td[k] = re < 0 ? -1.0 / re : NAN;
      tg[k] = re > 0 ? 1.0 / re : NAN;
    }
    fig.panel[2] = (coning_panel){.title = "nutation time constant 1/|Re| "
                                           "(solid: decays, dashed: grows)",
                                  .xlabel = xl,
                                  .ylabel = "time constant (s)",
                                  .logy = 1};
    fig.panel[2].logx = fig.panel[1].logx;
    size_t nd = 0, ng = 0;
    for (size_t k = 0; k < n; k++)
      nd += isfinite(td[k]), ng += isfinite(tg[k]);
    if (nd)
      fig.panel[2].series[fig.panel[2].nseries++] =
          (coning_series){vals, td, n, NULL, 0};
    if (ng)
      fig.panel[2].series[fig.panel[2].nseries++] =
          (coning_series){vals, tg, n, NULL, 2};
    /* every panel against the value spans the whole scan */
    for (int p = 1; p < 3; p++)
      fig.panel[p].xmin = fmin(ax.v0, ax.v1),
      fig.panel[p].xmax = fmax(ax.v0, ax.v1);
    if (!(nd + ng)) fig.npanels = 2;
    fig.height = 1150;
    coning_plot_fit_legends(&fig);
    rc = coning_plot_write(&fig, job->out, "scan", err);
    free(lx);
  }
out:
  study_free(&st);
  free(vals);
  free(tau);
  return rc;
}

/* ---- map -------------------------------------------------------------------- */

static int cmpd(const void *a, const void *b)
{
  const double x = *(const double *)a, y = *(const double *)b;
  return x < y ? -1 : x > y;
}

static int map(coning_job *job, const ls_settings *ss,
               const coning_linstab_opts *o, const void *bound, coning_err *err)
{
  const coning_case *c = job->c;
  axis ax[2];
  int rc = axis_setup(c, &ss->mx, "map_x", &ax[0], err);
  if (!rc) rc = axis_setup(c, &ss->my, "map_y", &ax[1], err);
  if (rc) return rc;
  const size_t nx = ax[0].n, ny = ax[1].n, n = nx * ny;
  study st;
  memset(&st, 0, sizeof st);
  st.c = c, st.o = o, st.bound = bound, st.ax = ax, st.nax = 2, st.nx = nx;
  double *z = malloc(n * sizeof *z);
  if (!z || !study_alloc(&st, n, 0)) {
    rc = coning_errf(err, CONING_ENOMEM, "out of memory");
    goto out;
  }
  size_t nfail = 0;
  const double t0 = coning_clock();
  if ((rc = run_study(job, &st, n, "map", ss->threads, &nfail, err))) goto out;
  const double wall = coning_clock() - t0;
  if (nfail == n) {
    rc = coning_errf(err, CONING_EINPUT,
                     "run: map: every case failed; case "
                     "0: %s",
                     st.fail[0]);
    goto out;
  }
  size_t nst = 0, nun = 0, nmar = 0;
  for (size_t k = 0; k < n; k++) {
    nst += st.verdict[k] == CONING_LINSTAB_STABLE;
    nun += st.verdict[k] == CONING_LINSTAB_UNSTABLE;
    nmar += st.verdict[k] == CONING_LINSTAB_MARGINAL;
  }
  coning_summary *s = job->summary;
  coning_summary_result(s, "map_cases", (double)n, "1", NULL);
  coning_summary_result(s, "map_failed", (double)nfail, "1", NULL);
  coning_summary_result(s, "map_stable", (double)nst, "1", "stable cells");
  coning_summary_result(s, "map_unstable", (double)nun, "1", NULL);
  coning_summary_result(s, "map_marginal", (double)nmar, "1", NULL);
  /* named as the golden record's timing keys (golden.py: *_map_time) */
  coning_summary_result(s, "stability_map_time", wall, "s",
                        "wall time of the map");
  if (!job->out) goto out;
  {
    static const char *const names[] = {"x",           "y",
                                        "max_re",      "verdict",
                                        "nutation_re", "nutation_freq",
                                        "zero_roots",  "sink_sigma"};
    const char *units[] = {ax[0].ref.par->unit,
                           ax[1].ref.par->unit,
                           "1/s",
                           "",
                           "1/s",
                           "rad/s",
                           "",
                           "1/s"};
    coning_csv *csv = NULL;
    if ((rc = coning_csv_open_text(job->out, "map.csv", 8, names, units,
                                   "error", &csv, err)))
      goto out;
    for (size_t k = 0; k < n && !rc; k++) {
      const double row[8] = {axis_value(&ax[0], k % nx),
                             axis_value(&ax[1], k / nx),
                             st.max_re[k],
                             st.verdict[k],
                             st.nut_re[k],
                             st.nut_freq[k],
                             st.nzero[k],
                             st.sink[k]};
      rc = coning_csv_row_text(csv, row, st.fail[k], err);
    }
    if (!rc)
      rc = coning_csv_commit(csv, err);
    else
      coning_csv_discard(csv);
    if (rc) goto out;
  }
  if (ss->plots) {
    /* signed largest real part on a compressed scale: z = asinh(max_re /
     * ref), ref a tenth of the median |max_re|, so that both the boundary
     * region and the far field show */
    double *tmp = malloc(n * sizeof *tmp);
    size_t m = 0;
    for (size_t k = 0; tmp && k < n; k++)
      if (isfinite(st.max_re[k]) && st.verdict[k] != CONING_LINSTAB_MARGINAL)
        tmp[m++] = fabs(st.max_re[k]);
    double ref = 1.0;
    if (m) {
      qsort(tmp, m, sizeof *tmp, cmpd);
      ref = 0.1 * tmp[m / 2];
    }
    free(tmp);
    for (size_t k = 0; k < n; k++)
      z[k] = st.verdict[k] == CONING_LINSTAB_MARGINAL
                 ? 0.0
                 : (isfinite(st.max_re[k]) ? asinh(st.max_re[k] / ref) : NAN);
    coning_image im = {.z = z,
                       .nx = nx,
                       .ny = ny,
                       .x0 = ax[0].v0,
                       .x1 = ax[0].v1,
                       .y0 = ax[1].v0,
                       .y1 = ax[1].v1,
                       .zmax = 0,
                       .zlabel = "asinh(max Re / ref): blue stable, red "
                                 "unstable"};
    coning_figure fig;
    memset(&fig, 0, sizeof fig);
    char title[256], pt[256], zl[96];
    fig.title =
        coning_plot_title(c->model->name, "stability map",
                          coning_deck_file(c->deck), title, sizeof title);
    /* the counts, those present only: the title stays clear of PLplot's
     * axis-exponent label at the top left */
    pt[0] = '\0';
    const size_t cnt[4] = {nst, nun, nmar, nfail};
    static const char *const what[4] = {"stable (blue)", "unstable (red)",
                                        "marginal (white)",
                                        "without a result (grey)"};
    for (int q = 0; q < 4; q++)
      if (cnt[q])
        snprintf(pt + strlen(pt), sizeof pt - strlen(pt), "%s%zu %s",
                 pt[0] ? ", " : "", cnt[q], what[q]);
    snprintf(zl, sizeof zl,
             "asinh(max Re / %.3g 1/s), max Re of the non-zero roots", ref);
    im.zlabel = zl;
    fig.npanels = 1;
    fig.panel[0] = (coning_panel){.title = pt,
                                  .xlabel = ax[0].ref.label,
                                  .ylabel = ax[1].ref.label,
                                  .image = &im,
                                  .logx = ax[0].log,
                                  .logy = ax[1].log};
    /* the stability boundary: a point between every two neighbouring cells
     * of which one is unstable and the other not */
    double *bx = malloc(4 * n * sizeof *bx);
    size_t nb = 0;
    for (size_t iy = 0; bx && iy < ny; iy++)
      for (size_t ix = 0; ix < nx; ix++) {
        const size_t k = iy * nx + ix;
        const int u0 = st.verdict[k] == CONING_LINSTAB_UNSTABLE;
        if (st.verdict[k] < 0) continue;
        const double x0 = axis_value(&ax[0], ix), y0 = axis_value(&ax[1], iy);
        if (ix + 1 < nx && st.verdict[k + 1] >= 0 &&
            (st.verdict[k + 1] == CONING_LINSTAB_UNSTABLE) != u0) {
          const double x1 = axis_value(&ax[0], ix + 1);
          bx[nb] = ax[0].log ? sqrt(x0 * x1) : 0.5 * (x0 + x1);
          bx[2 * n + nb++] = y0;
        }
        if (iy + 1 < ny && st.verdict[k + nx] >= 0 &&
            (st.verdict[k + nx] == CONING_LINSTAB_UNSTABLE) != u0) {
          const double y1 = axis_value(&ax[1], iy + 1);
          bx[nb] = x0;
          bx[2 * n + nb++] = ax[1].log ? sqrt(y0 * y1) : 0.5 * (y0 + y1);
        }
      }
    if (bx && nb) {
      fig.panel[0].series[0] = (coning_series){bx, bx + 2 * n, nb, NULL, 1};
      fig.panel[0].nseries = 1;
    }
    fig.width = 1000;
    fig.height = 820;
    rc = coning_plot_write(&fig, job->out, "map", err);
    free(bx);
  }
out:
  study_free(&st);
  free(z);
  return rc;
}

/* ---- the analysis ----------------------------------------------------------- */

static int ls_run(coning_job *job, coning_err *err)
{
  const coning_case *c = job->c;
  const ls_settings *ss = c->s;
  coning_linstab_opts o;
  opts_of(ss, &o);
  coning_linstab *w = coning_linstab_alloc(c->model, &o, err);
  if (!w) return err->code;
  const coning_linstab_result *r = NULL;
  int rc = coning_linstab_eval(w, c->p, &r, err);
  void *bound = NULL;
  if (rc) goto out;
  summary_case(job->summary, w, r);
  if (job->out) {
    if ((rc = write_modes(job->out, w, r, err)) ||
        (rc = write_jacobian(job->out, w, r, err)))
      goto out;
    if (ss->plots && (rc = plot_roots(job, r, err))) goto out;
  }
  if (ss->scan.path[0] || ss->mx.path[0]) {
    if (!(bound = coning_linstab_bound(c, err))) {
      rc = err->code;
      goto out;
    }
  }
  if (ss->scan.path[0] && (rc = scan(job, ss, &o, bound, r->n, err))) goto out;
  if (ss->mx.path[0] && (rc = map(job, ss, &o, bound, err))) goto out;
out:
  free(bound);
  coning_linstab_free(w);
  return rc;
}

static int ls_check(const coning_case *c, coning_err *err)
{
  const ls_settings *ss = c->s;
  if (!c->model->steady)
    return coning_errk(err, CONING_EINPUT, "analysis",
                       "model %s declares no steady motion, so "
                       "linear_stability does not apply to it",
                       c->model->name);
  axis a;
  int rc;
  if (ss->scan.path[0] && (rc = axis_setup(c, &ss->scan, "scan", &a, err)))
    return rc;
  if (!!ss->mx.path[0] != !!ss->my.path[0])
    return coning_errk(err, CONING_EINPUT,
                       ss->mx.path[0] ? "run.map_x" : "run.map_y",
                       "map_x and map_y go together (a map has two axes)");
  if (ss->mx.path[0] && ((rc = axis_setup(c, &ss->mx, "map_x", &a, err)) ||
                         (rc = axis_setup(c, &ss->my, "map_y", &a, err))))
    return rc;
  return CONING_OK;
}

const coning_analysis coning_analysis_linear_stability = {
    .name = "linear_stability",
    .cite = "linear stability about steady motion (Likins; Hughes ch. 9; "
            "docs/linear-stability.md)",
    .doc = "eigenvalues (or Floquet multipliers) about the model's steady "
           "motion: zero roots, labelled modes, verdict, energy sink; scans "
           "and 2-parameter stability maps",
    .settings = settings,
    .nsettings = CONING_COUNT(settings),
    .settings_size = sizeof(ls_settings),
    .models = NULL,
    .check = ls_check,
    .run = ls_run,
};
