/* tests/flex_appendage_modes_test.c -- the model `flex_appendage` (seed
 * 002 Eq. 7 on a fixed base) and the analysis `appendage_modes` from decks:
 * the free vibration against the analytic damped oscillator, the three
 * modal-data forms of the baseline giving one report, Bessel's bound on
 * the modal mass and inertia (and its equality for the simplified model's
 * particle), the written data reloading, and bad input. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <cjson/cJSON.h>
#include "check.h"
#include "util.h"
#include "coning/coning.h"
#include "coning/appendage.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static double res(cJSON *r, const char *name)
{
  cJSON *it = cJSON_GetObjectItemCaseSensitive(r, name);
  cJSON *v = it ? cJSON_GetObjectItemCaseSensitive(it, "value") : NULL;
  return cJSON_IsNumber(v) ? v->valuedouble : NAN;
}

static double res_at(cJSON *r, const char *name, int k)
{
  cJSON *it = cJSON_GetObjectItemCaseSensitive(r, name);
  cJSON *v = it ? cJSON_GetObjectItemCaseSensitive(it, "value") : NULL;
  cJSON *e = cJSON_IsArray(v) ? cJSON_GetArrayItem(v, k) : NULL;
  return cJSON_IsNumber(e) ? e->valuedouble : NAN;
}

typedef struct {
  const coning_appendage_fixed_params *p;
  double d, worst;
} fv_ctx;

static int fv_sample(double t, const double y[], size_t dim, void *vp)
{
  fv_ctx *c = vp;
  (void)dim;
  for (int k = 0; k < 3; k += 2) {
    const double s = c->p->app->sigma[k], d = c->d, wd = s * sqrt(1 - d * d);
    const double ex =
        exp(-d * s * t) * (cos(wd * t) + d * s / wd * sin(wd * t));
    c->worst = fmax(c->worst, fabs(y[k] - ex));
  }
  return 0;
}

/* Free vibration: eta_k(t) = e^{-d s t} (cos w t + d s/w sin w t) from
 * eta_k(0) = 1, w = s sqrt(1 - d^2) (002 Eq. 7 with theta = 0). */
static void test_free_vibration(void)
{
  tcase t;
  int rc = tcase_open(&t, "model: flex_appendage\n"
                          "parameters: {appendage: \"builtin:baseline\", "
                          "delta: 0.0237}\n"
                          "initial: {eta: [1.0, 0, 1.0]}\n"
                          "analysis: simulate\n");
  CHECK(rc == 0, "deck: %s", t.err.msg);
  if (rc) {
    tcase_close(&t);
    return;
  }
  const coning_model *m = t.c.model;
  const coning_appendage_fixed_params *p = t.c.p;
  CHECK(coning_model_dim(m, p) == 6, "dim %zu", coning_model_dim(m, p));
  coning_integ_opts o;
  coning_integ_opts_default(&o);
  o.rtol = 1e-11, o.atol = 1e-13, o.t_end = 7.9, o.dt_out = 0.731;
  coning_integ *w = coning_integ_alloc(m, t.c.p, &o, &t.err);
  CHECK(w != NULL, "integ: %s", t.err.msg);
  double y0[6], y1[6];
  m->init(p, y0, &t.err);
  coning_integ_stats st;
  fv_ctx cx = {p, 0.0237, 0};
  if (w)
    CHECK_OK(coning_integ_run(w, y0, fv_sample, &cx, y1, &st, &t.err), &t.err);
  const double worst = cx.worst;
  /* rtol 1e-11 over ~16 cycles: 1e-8 leaves room for the global error */
  CHECK(worst < 1e-8, "free vibration vs analytic: %g", worst);
  /* outputs: the pointing rows of Phi times eta (tip of the baseline:
   * u1 = point_u[0][0] eta_1, beta3 = point_beta[2][2] eta_3) */
  double out[10];
  m->output(0, y0, p, NULL, out); /* no workspace: none declared */
  CHECK_REL(out[0], p->app->point_u[0], 1e-15);
  CHECK_REL(out[5], p->app->point_beta[2 * 3 + 2], 1e-15);
  CHECK_REL(out[6], p->E0, 1e-15);
  coning_integ_free(w);
  tcase_close(&t);

  /* more initial values than modes */
  rc = tcase_open(&t, "model: flex_appendage\n"
                      "initial: {eta: [1, 2, 3, 4]}\nanalysis: simulate\n");
  CHECK(rc != 0 && strstr(t.err.msg, "initial.eta: expected at most N = 3 "
                                     "values (the appendage's modes), got 4"),
        "too many eta: %s", t.err.msg);
  tcase_close(&t);
  rc = tcase_open(&t, "model: flex_appendage\n"
                      "parameters: {appendage: /nonexistent/a.yaml}\n"
                      "analysis: appendage_modes\n");
  CHECK(rc != 0 && strstr(t.err.msg, "parameters.appendage: ") &&
            strstr(t.err.msg, "/nonexistent/a.yaml"),
        "missing file: %s", t.err.msg);
  tcase_close(&t);
}

/* Run appendage_modes on a deck (from the source tree), results into r
 * (caller frees s), files into dir when non-NULL. */
static coning_summary *report(const char *app, const char *dir)
{
  char deck[1024];
  snprintf(deck, sizeof deck,
           "model: flex_appendage\nparameters: {appendage: \"%s\"}\n"
           "analysis: appendage_modes\n",
           app);
  tcase t;
  coning_summary *s = coning_summary_alloc();
  int rc = tcase_open(&t, deck);
  CHECK(rc == 0, "%s: %s", app, t.err.msg);
  if (!rc) {
    coning_outdir *o = dir ? coning_outdir_alloc(dir, &t.err) : NULL;
    coning_job job = {.c = &t.c, .out = o, .summary = s};
    CHECK_OK(coning_job_run(&job, &t.err), &t.err);
    coning_outdir_free(o);
  }
  tcase_close(&t);
  return s;
}

static void test_report(void)
{
  const char *src[3] = {
      CONING_SOURCE_DIR "/examples/flexible/appendage_baseline.yaml",
      CONING_SOURCE_DIR "/examples/flexible/appendage_baseline_modal.yaml",
      CONING_SOURCE_DIR "/examples/flexible/appendage_baseline_integrals.yaml"};
  char dir[] = "/tmp/coning_am_XXXXXX";
  CHECK(mkdtemp(dir) != NULL, "mkdtemp");
  coning_summary *s[3];
  for (int f = 0; f < 3; f++)
    s[f] = report(src[f], f == 0 ? dir : NULL);
  cJSON *r0 = coning_summary_results(s[0]);
  /* 002 Table 1: 26.9 slug, 26 sub-bodies, 2.0/2.0/2.1 Hz; the transverse
   * inertia about Q is the Table 2 reconstruction mu r3^2 (by design) */
  CHECK_REL(res(r0, "mass_slug"), 26.9, 1e-12);
  CHECK(res(r0, "n") == 26 && res(r0, "nmodes") == 3, "n, N");
  CHECK_REL(res_at(r0, "f_Hz", 0), 2.0, 1e-9); /* tuning: 7e-12 measured */
  CHECK_REL(res_at(r0, "f_Hz", 2), 2.1, 1e-9);
  CHECK_REL(res_at(r0, "inertia_Q_slug_ft2", 0), CONING_FLEX_MU_R3SQ_SLUGFT2,
            1e-12);
  /* Bessel: the modes carry at most the whole mass and inertia */
  for (int d = 0; d < 3; d++) {
    CHECK(res_at(r0, "modal_mass_fraction", d) <= 1 + 1e-12, "mass frac");
    CHECK(res_at(r0, "modal_inertia_fraction", d) <= 1 + 1e-12, "J frac");
  }
  /* the three forms of the same data give one report. The modal and
   * integrals files were written (%.17g) from builtin:baseline; the
   * cantilever form is regenerated here, and its tuned shapes and
   * frequencies depend on the BLAS threading inside dsygv: 2.4e-10
   * (inertia) and 1.5e-12 (frequency) measured under ctest's
   * OPENBLAS_NUM_THREADS=1, 0 with the default threads. Bars 1e-8, 1e-10:
   * a wrong modal integral or a mis-read unit is off by far more. */
  static const char *const keys[] = {"mass", "modal_inertia_transverse"};
  for (int f = 1; f < 3; f++) {
    cJSON *r = coning_summary_results(s[f]);
    for (int q = 0; q < 2; q++)
      CHECK_REL(res(r, keys[q]), res(r0, keys[q]), 1e-8);
    for (int d = 0; d < 3; d++) {
      CHECK_REL(res_at(r, "inertia_Q", d), res_at(r0, "inertia_Q", d), 1e-12);
      CHECK_REL(res_at(r, "modal_inertia_fraction", d),
                res_at(r0, "modal_inertia_fraction", d), 1e-8);
      CHECK_REL(res_at(r, "f_Hz", d), res_at(r0, "f_Hz", d), 1e-10);
    }
  }
  /* files, and the written data reload to the same appendage */
  char path[512];
  const char *files[] = {"modes.csv", "shapes.csv", "shapes.png", "shapes.svg",
                         "appendage_modal.yaml"};
  for (int k = 0; k < 5; k++) {
    snprintf(path, sizeof path, "%s/%s", dir, files[k]);
    CHECK(access(path, R_OK) == 0, "%s written", files[k]);
  }
  snprintf(path, sizeof path, "%s/appendage_modal.yaml", dir);
  coning_summary *sw = report(path, NULL);
  CHECK_REL(res(coning_summary_results(sw), "modal_inertia_transverse"),
            res(r0, "modal_inertia_transverse"), 1e-12);
  coning_summary_free(sw);
  for (int k = 0; k < 5; k++) {
    snprintf(path, sizeof path, "%s/%s", dir, files[k]);
    unlink(path);
  }
  rmdir(dir);
  for (int f = 0; f < 3; f++)
    coning_summary_free(s[f]);

  /* the simplified model's particle (002 Eqs. 15-18): its two modes carry
   * all of its transverse mass and inertia, exactly (H_1 = -sqrt(mu) r3,
   * H_1^2 = mu r3^2); axial: none (u3 truncated, assumption 3) */
  coning_summary *sp = report("builtin:particle:2.385:3.17:12.57", NULL);
  cJSON *r = coning_summary_results(sp);
  CHECK_REL(res_at(r, "modal_mass_fraction", 0), 1.0, 1e-15);
  CHECK_REL(res_at(r, "modal_mass_fraction", 1), 1.0, 1e-15);
  CHECK_ABS(res_at(r, "modal_mass_fraction", 2), 0.0, 1e-15);
  CHECK_REL(res_at(r, "modal_inertia_fraction", 0), 1.0, 1e-14);
  CHECK_REL(res_at(r, "modal_inertia_fraction", 1), 1.0, 1e-14);
  CHECK_REL(res(r, "modal_inertia_transverse") * CONING_SLUG_FT2,
            2.385 * 3.17 * 3.17, 1e-14);
  coning_summary_free(sp);
}

int main(void)
{
  coning_init();
  test_free_vibration();
  test_report();
  return check_report("flex_appendage_modes");
}
