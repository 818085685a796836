/* tests/linear_stability_test.c -- the `linear_stability` analysis on every
 * model that declares a steady motion, against each model's own stability
 * analysis or closed form (issue 11: 1e-6), its energy-sink estimates,
 * scans, maps and the sweep engine, and its input errors. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <cjson/cJSON.h>
#include <gsl/gsl_poly.h>
#include "check.h"
#include "util.h"
#include "flex_deck.h"
#include "coning/aec.h"
#include "coning/aec_theory.h"
#include "coning/appendage.h"
#include "coning/coning_sc.h"
#include "coning/flex.h"
#include "coning/linstab.h"
#include "coning/missile.h"
#include "coning/projectile.h"

/* Run the case's analysis with no output directory; the summary results. */
static coning_summary *run_case(tcase *t)
{
  if (!t->c.model) return NULL; /* the deck did not open */
  coning_summary *s = coning_summary_alloc();
  coning_job job;
  memset(&job, 0, sizeof job);
  job.c = &t->c;
  job.summary = s;
  job.nthreads = 2;
  if (coning_job_run(&job, &t->err)) {
    coning_summary_free(s);
    return NULL;
  }
  return s;
}

static double res_num(coning_summary *s, const char *name)
{
  const cJSON *r =
      cJSON_GetObjectItemCaseSensitive(coning_summary_results(s), name);
  const cJSON *v =
      cJSON_IsObject(r) ? cJSON_GetObjectItemCaseSensitive(r, "value") : r;
  return cJSON_IsNumber(v) ? v->valuedouble : NAN;
}

static const char *res_text(coning_summary *s, const char *name)
{
  const cJSON *r =
      cJSON_GetObjectItemCaseSensitive(coning_summary_results(s), name);
  const cJSON *v =
      cJSON_IsObject(r) ? cJSON_GetObjectItemCaseSensitive(r, "text") : r;
  return cJSON_IsString(v) ? v->valuestring : "";
}

/* The non-zero roots (re, im >= 0) of the summary's modes. */
static size_t res_roots(coning_summary *s, double *re, double *im, size_t cap)
{
  const cJSON *m =
      cJSON_GetObjectItemCaseSensitive(coning_summary_results(s), "modes");
  size_t n = 0;
  const cJSON *it;
  cJSON_ArrayForEach(it, m)
  {
    if (cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(it, "zero"))) continue;
    if (n == cap) break;
    re[n] = cJSON_GetObjectItemCaseSensitive(it, "re")->valuedouble;
    im[n] = cJSON_GetObjectItemCaseSensitive(it, "im")->valuedouble;
    n++;
  }
  return n;
}

/* The root of (re, im) nearest (r0, i0) relative to |(r0, i0)|. */
static double nearest(const double *re, const double *im, size_t n, double r0,
                      double i0)
{
  double best = INFINITY;
  for (size_t k = 0; k < n; k++)
    best = fmin(best, hypot(re[k] - r0, fabs(im[k]) - fabs(i0)));
  return best / hypot(r0, i0);
}

#define AEC_T1                                                                 \
  "model: aec_bearing\n"                                                       \
  "parameters: {m: 751.97, m_rotor: 13.32, b: 0.442, b_rotor: 0.096,\n"        \
  "  I11: 117.12, I22: 118.88, I33: 136.63, A: 1.8, C: 3.59, beta: 1.75,\n"    \
  "  gamma: 0.32, sigma0: 37.7, c: 20, rho_bar: 0.04, %s}\n"                   \
  "analysis: linear_stability\n"

/* AE-C (seed 000). Rigid: the nutation root against the model's own
 * coning_aec_rigid_eig (M y' = K y assembled by hand) and the exact rigid
 * cubic (references.md R7.2), I1 (I2 - beta) beta s^3 + gamma I1 I2 s^2 +
 * beta h^2 s + gamma h^2 = 0 (gsl_poly_complex_solve; 1e-9: differences of
 * a linear rhs are exact to rounding); the energy sink (R7.1) from its
 * formula to 1e-12 (same arithmetic) and the printed 12.604 min to 1e-4.
 * Flexible interface: interface_theory's frozen-stiffness eigenvalue at
 * M-tilde (the `linear` form, k1 = M-tilde I-tilde_t) to 1e-6. */
static void test_aec(void)
{
  char deck[1024];
  tcase t;
  snprintf(deck, sizeof deck, AEC_T1, "rigid: true");
  CHECK(tcase_open(&t, deck) == 0, "deck: %s", t.err.msg);
  coning_summary *s = run_case(&t);
  CHECK(s != NULL, "run: %s", t.err.msg);
  if (s) {
    const coning_aec_params *p = t.c.p;
    double dr, fr;
    CHECK_OK(coning_aec_rigid_eig(p, &dr, &fr, &t.err), &t.err);
    CHECK_REL(res_num(s, "nutation_re"), dr, 1e-6);
    CHECK_REL(res_num(s, "nutation_freq"), fr, 1e-6);
    const double I1 = p->Ib11, I2 = p->Ib22, be = p->beta, g = p->gamma;
    const double h = p->C * p->sigma0;
    double a[4] = {g * h * h, be * h * h, g * I1 * I2, I1 * (I2 - be) * be},
           z[6];
    gsl_poly_complex_workspace *ws = gsl_poly_complex_workspace_alloc(4);
    gsl_poly_complex_solve(a, 4, ws, z);
    gsl_poly_complex_workspace_free(ws);
    double cre = NAN, cim = NAN;
    for (int k = 0; k < 3; k++)
      if (z[2 * k + 1] > 0) cre = z[2 * k], cim = z[2 * k + 1];
    printf("AE-C rigid: root %.12g %+.12g i (cubic %.12g %+.12g i), tau "
           "%.6f min\n",
           res_num(s, "nutation_re"), res_num(s, "nutation_freq"), cre, cim,
           -1.0 / res_num(s, "nutation_re") / 60.0);
    CHECK_REL(res_num(s, "nutation_re"), cre, 1e-9);
    CHECK_REL(res_num(s, "nutation_freq"), cim, 1e-9);
    const double lam = h / sqrt(I1 * I2);
    const double D =
        0.5 * g * be * be * lam * lam / (be * be * lam * lam + g * g);
    CHECK_REL(res_num(s, "sink_sigma"), D * h / (lam * I1 * I2), 1e-12);
    CHECK_REL(1.0 / res_num(s, "sink_sigma") / 60.0, 12.604, 1e-4);
    CHECK(!strcmp(res_text(s, "sink_flag"), "reliable"), "flag %s",
          res_text(s, "sink_flag"));
    coning_summary_free(s);
  }
  tcase_close(&t);
  /* the frozen-stiffness eigenvalue of interface_theory */
  const double Mt = 1.7e3; /* 1/s^2: k1 of ~2e5 N m/rad */
  coning_aec_params q;
  coning_err err;
  CHECK_OK(coning_aec_table1(&q, &err), &err);
  const double k1 = Mt * 0.5 * (q.It11 + q.It22);
  double fd, ff;
  q.c = 20;
  CHECK_OK(coning_aec_derive(&q, &err), &err);
  CHECK_OK(coning_aec_theory_frozen(&q, 20.0, 0.04, Mt, q.lambda_rigid, &fd,
                                    &ff, &err),
           &err);
  char extra[128];
  snprintf(extra, sizeof extra, "stiffness: linear, k1: %.17g", k1);
  snprintf(deck, sizeof deck, AEC_T1, extra);
  CHECK(tcase_open(&t, deck) == 0, "deck: %s", t.err.msg);
  s = run_case(&t);
  CHECK(s != NULL, "run: %s", t.err.msg);
  if (s) {
    double re[16], im[16];
    const size_t n = res_roots(s, re, im, 16);
    printf("AE-C frozen M~ = %g: theory %.12g %+.12g i, nearest root off by "
           "%.2g\n",
           Mt, fd, ff, nearest(re, im, n, fd, ff));
    CHECK(nearest(re, im, n, fd, ff) < 1e-6, "frozen eigenvalue not found");
    coning_summary_free(s);
  }
  tcase_close(&t);
}

/* Seed 002 (flexible_dualspin, Table 1 with the baseline appendage and the
 * damper): every non-zero root of `stability` (1e-6; the same linear
 * system, differences unused: the model's analytic Jacobian), the same
 * four zero roots and verdict; the damper's energy sink (R11: 3.170e-2 1/s
 * printed to 4 digits) flagged unreliable (tuned damper, r ~ 1). */
static void test_flex(void)
{
  coning_units *u = coning_units_alloc(NULL);
  coning_err err;
  coning_case c;
  CHECK_OK(flex_case(&c, u, "flex.yaml", &err,
                     "%s  appendage: builtin:baseline\nanalysis: stability\n",
                     FLEX_T1_DAMPER),
           &err);
  coning_flex_mode m[64];
  size_t nm = 0, nz = 0;
  double mr;
  CHECK_OK(tflex_modes(c.p, m, &nm, &nz, &mr, &err), &err);
  flex_case_close(&c);
  tcase t;
  char deck[4096];
  snprintf(deck, sizeof deck,
           "%s%s  appendage: builtin:baseline\nanalysis: linear_stability\n",
           FLEX_T1_HEAD, FLEX_T1_DAMPER);
  CHECK(tcase_open(&t, deck) == 0, "deck: %s", t.err.msg);
  coning_summary *s = run_case(&t);
  CHECK(s != NULL, "run: %s", t.err.msg);
  if (s) {
    double re[64], im[64], worst = 0;
    const size_t n = res_roots(s, re, im, 64);
    size_t nnz = 0;
    for (size_t k = 0; k < nm; k++) {
      if (m[k].kind == CONING_FLEX_MODE_ZERO) continue;
      nnz++;
      worst = fmax(worst, nearest(re, im, n, m[k].re, m[k].im));
    }
    printf("flexible_dualspin: %zu roots, largest difference from stability "
           "%.2g\n",
           n, worst);
    CHECK(n == nnz, "%zu non-zero roots, stability %zu", n, nnz);
    CHECK(worst < 1e-6, "roots differ by %g", worst);
    CHECK(res_num(s, "zero_roots") == (double)nz, "zero roots %g vs %zu",
          res_num(s, "zero_roots"), nz);
    CHECK_REL(res_num(s, "max_re"), mr, 1e-6);
    CHECK_REL(res_num(s, "sink_sigma"), 3.170e-2, 5e-4);
    CHECK(strstr(res_text(s, "sink_flag"), "resonance") != NULL, "flag %s",
          res_text(s, "sink_flag"));
    coning_summary_free(s);
  }
  tcase_close(&t);
  coning_units_free(u);
}

/* Seed 003: missile_linear against missile_stability's exact roots s_+-
 * (derived s_re, s_im); coning_moments (a chart on the body axis) against
 * coning_rates' exact small-angle modes (derived); 1e-6 each (measured
 * ~1e-13). */
static void test_seed003(void)
{
  tcase t;
  CHECK(tcase_open(&t, "model: missile_linear\nparameters: {m: 43, I: 1.73, "
                       "I_x: 0.144, u: 560, p: 1135.03, rho: 1.225, d: 0.155,\n"
                       "  C_malpha: 3.9, C_Lalpha: 2.3, C_mq: -9.0, C_madot: "
                       "-3.0, C_npa: 1.0}\nanalysis: linear_stability\n") == 0,
        "deck: %s", t.err.msg);
  coning_summary *s = run_case(&t);
  CHECK(s != NULL, "run: %s", t.err.msg);
  if (s) {
    const coning_missile_params *p = t.c.p;
    double re[8], im[8];
    const size_t n = res_roots(s, re, im, 8);
    CHECK(n == 2, "%zu roots", n);
    for (int k = 0; k < 2; k++)
      CHECK(nearest(re, im, n, p->s_re[k], p->s_im[k]) < 1e-6,
            "missile root %d (%g, %g) not found", k, p->s_re[k], p->s_im[k]);
    CHECK(res_num(s, "zero_roots") == 2, "zero roots %g",
          res_num(s, "zero_roots"));
    CHECK(!strcmp(res_text(s, "verdict"), "unstable"), "Magnus case: %s",
          res_text(s, "verdict"));
    coning_summary_free(s);
  }
  tcase_close(&t);
  /* the Magnus boundary: a scan of C_npa bisected on the verdict against
   * the zero of Re s_+ of missile_stability's exact quadratic
   * (coning_missile_exponents), bisected here: 1e-9 */
  CHECK(tcase_open(&t, "model: missile_linear\nparameters: {m: 43, I: 1.73, "
                       "I_x: 0.144, u: 560, p: 1135.03, rho: 1.225, d: 0.155,\n"
                       "  C_malpha: 3.9, C_Lalpha: 2.3, C_mq: -9.0, C_madot: "
                       "-3.0, C_npa: 1.0}\nanalysis: linear_stability\n"
                       "run: {scan: C_npa, scan_from: 0, scan_to: 2, scan_n: "
                       "9}\n") == 0,
        "deck: %s", t.err.msg);
  s = run_case(&t);
  CHECK(s != NULL, "run: %s", t.err.msg);
  if (s) {
    const coning_missile_params *p = t.c.p;
    const double k = p->Cnpa_s / p->C_npa; /* C_npa* per unit C_npa */
    double a = 0, b = 2;
    for (int it = 0; it < 200 && b - a > 1e-15; it++) {
      const double m = 0.5 * (a + b);
      double sr[2], si[2];
      coning_missile_exponents(p, p->p, k * m, NULL, NULL, sr, si);
      if (fmax(sr[0], sr[1]) > 0)
        b = m;
      else
        a = m;
    }
    printf("Magnus boundary: scan %.12g, exact roots %.12g\n",
           res_num(s, "scan_boundary"), 0.5 * (a + b));
    CHECK_REL(res_num(s, "scan_boundary"), 0.5 * (a + b), 1e-9);
    coning_summary_free(s);
  }
  tcase_close(&t);
  CHECK(tcase_open(&t, "model: coning_moments\nparameters: {mu: 0.4, p: "
                       "7.853981634, kappa: 0.02, sigma: 10}\n"
                       "analysis: linear_stability\n") == 0,
        "deck: %s", t.err.msg);
  s = run_case(&t);
  CHECK(s != NULL, "run: %s", t.err.msg);
  if (s) {
    const coning_sc_moments_params *p = t.c.p;
    double re[8], im[8];
    const size_t n = res_roots(s, re, im, 8);
    CHECK(nearest(re, im, n, p->exact.lambda1, p->exact.psidot1) < 1e-6,
          "fast mode");
    CHECK(nearest(re, im, n, p->exact.lambda2, p->exact.psidot2) < 1e-6,
          "slow mode");
    CHECK(res_num(s, "zero_roots") == 1, "p: one zero root");
    coning_summary_free(s);
  }
  tcase_close(&t);
}

/* McCoy's .308 (mccoy_308.yaml) with gravity, on projectile_linear: the
 * roots about the yaw of repose against projectile_stability's exact arms
 * (derived lambda_F/S_per_s, omega_F/S: the roots of the characteristic
 * quadratic, times V/d), 1e-6 (measured ~1e-15: the model's analytic
 * Jacobian); no zero roots. The scan over the spin, bisected on the
 * verdict, against McCoy's exact criterion 1/S_g = S_d (2 - S_d) solved
 * for p with the groups here (P is proportional to p, M, H, T are not):
 * 1e-9 (100 halvings; the criterion is exact for the quadratic). The
 * deck's 16336 rad/s is below it: McCoy's example has S_d = 0.115, the slow
 * arm grows (projectile_stability says so too). */
#define PRJ_308                                                                \
  "model: projectile_linear\n"                                                 \
  "parameters: {m: 168 grain, d: 0.308 in, I_x: 7.2231487e-8 kg m^2,\n"        \
  "  I_y: 5.3817709e-7 kg m^2, V: 2600 ft/s, p: 16336.442 rad/s,\n"            \
  "  rho: 1.2250065 kg/m^3, a: 340.294 m/s, C_D0: 0.331, C_La: 2.75,\n"        \
  "  C_Ma: 2.63, C_Mq_Mad: -8.2, C_Mpa: -0.22, rate_convention: qd/V,\n"       \
  "  theta: 30 deg}\n"                                                         \
  "analysis: linear_stability\n"
static void test_projectile(void)
{
  tcase t;
  CHECK(tcase_open(&t, PRJ_308) == 0, "deck: %s", t.err.msg);
  coning_summary *s = run_case(&t);
  CHECK(s != NULL, "run: %s", t.err.msg);
  if (s) {
    const coning_projectile_params *p = t.c.p;
    double re[8], im[8];
    const size_t n = res_roots(s, re, im, 8);
    CHECK(n == 2, "%zu roots", n);
    CHECK(nearest(re, im, n, p->lamF_s, p->omF_s) < 1e-6, "fast arm");
    CHECK(nearest(re, im, n, p->lamS_s, p->omS_s) < 1e-6, "slow arm");
    printf("projectile fast arm: linear_stability off by %.2g, slow %.2g\n",
           nearest(re, im, n, p->lamF_s, p->omF_s),
           nearest(re, im, n, p->lamS_s, p->omS_s));
    CHECK(res_num(s, "zero_roots") == 0, "zero roots %g",
          res_num(s, "zero_roots"));
    CHECK(p->rep_right != 0, "a yaw of repose (gravity on)");
    CHECK(!strcmp(res_text(s, "verdict"), p->stable ? "stable" : "unstable"),
          "verdict %s, projectile_stability %d", res_text(s, "verdict"),
          p->stable);
    coning_summary_free(s);
  }
  tcase_close(&t);
  CHECK(tcase_open(&t, PRJ_308 "run: {scan: p, scan_from: 2000 rad/s, "
                               "scan_to: 40000 rad/s, scan_n: 10}\n") == 0,
        "deck: %s", t.err.msg);
  s = run_case(&t);
  CHECK(s != NULL, "run: %s", t.err.msg);
  if (s) {
    const coning_projectile_params *p = t.c.p;
    const coning_bal_groups *g = &p->gr;
    const double Sd = 2 * g->T / g->H;
    const double Preq = sqrt(4 * g->M / (Sd * (2 - Sd)));
    const double preq = Preq / g->P * p->p0; /* P is linear in p */
    printf("projectile neutral spin: scan %.12g, criterion %.12g rad/s\n",
           res_num(s, "scan_boundary"), preq);
    CHECK_REL(res_num(s, "scan_boundary"), preq, 1e-9);
    coning_summary_free(s);
  }
  tcase_close(&t);
}

/* Seed 002's simplified gyrostat: s = i V sigma0 for the three roots of the
 * cubic (22) (derived V), to 1e-9 (analytic Jacobian of a linear model). */
static void test_simplified(void)
{
  tcase t;
  CHECK(tcase_open(&t, "model: flex_appendage_simplified\nparameters: {I: "
                       "\"1800 slug ft^2\", g: \"360 slug ft^2\", Omega: "
                       "6.283185307179586, sigma0: 12.57}\n"
                       "analysis: linear_stability\n") == 0,
        "deck: %s", t.err.msg);
  coning_summary *s = run_case(&t);
  CHECK(s != NULL, "run: %s", t.err.msg);
  if (s) {
    const coning_flex_simple_params *p = t.c.p;
    double re[8], im[8];
    const size_t n = res_roots(s, re, im, 8);
    CHECK(n == 3, "%zu roots", n);
    for (int k = 0; k < 3; k++)
      CHECK(nearest(re, im, n, 0.0, p->V[k] * p->sigma0) < 1e-9, "V = %g",
            p->V[k]);
    CHECK(!strcmp(res_text(s, "verdict"), "marginal"), "undamped: %s",
          res_text(s, "verdict"));
    coning_summary_free(s);
  }
  tcase_close(&t);
}

/* The major-axis rule on seed 003's precession damper (passive, dragged):
 * oblate (I_x > I) stable, prolate unstable; the eigenvalue against the
 * model's energy sink (lambda_dragged) as the damper mass shrinks: the
 * ratio tends to 1 (linear_stability.md 5.3). Measured |ratio - 1|: 4.6e-3
 * (oblate) and 5.9e-4 (prolate) at m = 0.05 kg, 6.3e-6 and 2.1e-6 at
 * 0.005 kg; below that it stays at ~3e-6, the precision of a nutation
 * rate 1e-8 of the damper's c/j in the difference Jacobian. Bounds: 1e-2
 * and 1e-4. */
static void test_major_axis(void)
{
  const char *fmt =
      "model: precession_damper\nparameters: {I_x: %g, I: 100, "
      "m: %g, R: 0.4, h: 0.5, c: 0.002}\ninitial: {p: "
      "6.283185307179586, theta: 0.01}\nanalysis: linear_stability\n";
  for (int ob = 0; ob < 2; ob++) {
    double dev[2];
    const double ms[2] = {0.05, 0.005};
    for (int k = 0; k < 2; k++) {
      char deck[512];
      snprintf(deck, sizeof deck, fmt, ob ? 140.0 : 60.0, ms[k]);
      tcase t;
      CHECK(tcase_open(&t, deck) == 0, "deck: %s", t.err.msg);
      coning_summary *s = run_case(&t);
      CHECK(s != NULL, "run: %s", t.err.msg);
      dev[k] = NAN;
      if (s) {
        CHECK(!strcmp(res_text(s, "verdict"), ob ? "stable" : "unstable"),
              "%s spinner, m = %g: %s", ob ? "oblate" : "prolate", ms[k],
              res_text(s, "verdict"));
        CHECK(res_num(s, "sink_sign_agrees") == 1, "sign");
        dev[k] = fabs(res_num(s, "sink_ratio") - 1.0);
        coning_summary_free(s);
      }
      tcase_close(&t);
    }
    printf("precession damper (%s): |ratio - 1| = %.3g, %.3g at m = 0.05, "
           "0.005 kg\n",
           ob ? "oblate" : "prolate", dev[0], dev[1]);
    CHECK(dev[0] < 1e-2, "m = 0.05 kg: %g", dev[0]);
    CHECK(dev[1] < 1e-4, "small-damper limit %g", dev[1]);
  }
}

#define WHEEL                                                                  \
  "model: gyrostat\n"                                                          \
  "parameters: {J11: 120, J22: 100, J33: 70, rotor_axes: [0, 1, 0],\n"         \
  "             rotor_C: [0.5], cone_axis: [0, 1, 0]}\n"                       \
  "initial: {w: [0, 0.5, 0], rotor_spin: [22]}\n"

/* Studies on the wheel gyrostat (R2). The scan's boundary in rotor_spin is
 * the critical momentum 10 N m s / C = 20 rad/s (1e-9). The map over
 * (rotor_spin, J11): each cell's verdict against Hughes' condition
 * (H - J11 w0)(H - J33 w0) > 0 computed here (no cell on the boundary).
 * The sweep engine runs the analysis per case and
 * returns its max_re. */
static void test_studies(void)
{
  tcase t;
  CHECK(tcase_open(&t, WHEEL
                   "analysis: linear_stability\n"
                   "run: {scan: \"initial.rotor_spin[0]\", scan_from: "
                   "\"0 rad/s\", scan_to: \"60 rad/s\", scan_n: 13}\n") == 0,
        "deck: %s", t.err.msg);
  coning_summary *s = run_case(&t);
  CHECK(s != NULL, "run: %s", t.err.msg);
  if (s) {
    CHECK_REL(res_num(s, "scan_boundary"), 20.0, 1e-9);
    coning_summary_free(s);
  }
  tcase_close(&t);
  const size_t nx = 9, ny = 7;
  CHECK(tcase_open(&t,
                   WHEEL "analysis: linear_stability\n"
                         "run: {map_x: \"initial.rotor_spin[0]\", map_x_from: "
                         "-71, map_x_to: 69, map_x_n: 9,\n"
                         "      map_y: J11, map_y_from: 105, map_y_to: 165, "
                         "map_y_n: 7}\n") == 0,
        "deck: %s", t.err.msg);
  s = run_case(&t);
  CHECK(s != NULL, "run: %s", t.err.msg);
  if (s) {
    size_t un = 0;
    for (size_t iy = 0; iy < ny; iy++)
      for (size_t ix = 0; ix < nx; ix++) {
        const double Om = -71 + 140.0 * (double)ix / (double)(nx - 1);
        const double J1 = 105 + 60.0 * (double)iy / (double)(ny - 1);
        const double H = 100 * 0.5 + 0.5 * Om;
        const double k2 = (H - J1 * 0.5) * (H - 70 * 0.5);
        un += k2 < 0;
      }
    CHECK(res_num(s, "map_cases") == (double)(nx * ny), "cases");
    CHECK(res_num(s, "map_unstable") == (double)un,
          "map: %g unstable, Hughes "
          "%zu",
          res_num(s, "map_unstable"), un);
    CHECK(res_num(s, "map_failed") == 0, "failed cells");
    coning_summary_free(s);
  }
  tcase_close(&t);
  /* the sweep engine, per case */
  CHECK(tcase_open(&t, WHEEL "analysis: sweep\nsweep:\n"
                             "  analysis: linear_stability\n"
                             "  list: {parameters.J11: [130, 110]}\n") == 0,
        "deck: %s", t.err.msg);
  s = run_case(&t);
  CHECK(s != NULL, "run: %s", t.err.msg);
  if (s) {
    const cJSON *a = cJSON_GetObjectItemCaseSensitive(coning_summary_results(s),
                                                      "case.max_re");
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(a, "value");
    /* h = 11 N m s, H = 61: J11 = 130 unstable, 110 above critical */
    const double H = 61, g = sqrt(-(H - 65) * (H - 35) / (130.0 * 70.0));
    CHECK(cJSON_GetArraySize(v) == 2, "sweep rows");
    if (cJSON_GetArraySize(v) == 2) {
      CHECK_REL(cJSON_GetArrayItem(v, 0)->valuedouble, g, 1e-12);
      CHECK(cJSON_GetArrayItem(v, 1)->valuedouble == 0.0, "marginal: %g",
            cJSON_GetArrayItem(v, 1)->valuedouble);
    }
    coning_summary_free(s);
  }
  tcase_close(&t);
}

/* Input errors: a model without a steady motion, a map with one axis, a
 * scan of something that is not a real value. */
static void test_errors(void)
{
  tcase t;
  CHECK(tcase_open(&t, "model: symmetric_top\nparameters: {A: 2, C: 3, w3: "
                       "1}\nanalysis: linear_stability\n") != 0 &&
            strstr(t.err.msg, "declares no steady motion") != NULL,
        "symmetric_top: %s", t.err.msg);
  tcase_close(&t);
  CHECK(tcase_open(&t, WHEEL "analysis: linear_stability\n"
                             "run: {map_x: J11, map_x_from: 100, map_x_to: "
                             "110}\n") != 0 &&
            strstr(t.err.msg, "map_x and map_y go together") != NULL,
        "one axis: %s", t.err.msg);
  tcase_close(&t);
  CHECK(tcase_open(&t, WHEEL "analysis: linear_stability\n"
                             "run: {scan: rotor_axes, scan_from: 0, scan_to: "
                             "1}\n") != 0 &&
            strstr(t.err.msg, "name its element") != NULL,
        "vector: %s", t.err.msg);
  tcase_close(&t);
  CHECK(tcase_open(&t,
                   WHEEL "analysis: linear_stability\n"
                         "run: {scan: J44, scan_from: 0, scan_to: 1}\n") != 0 &&
            strstr(t.err.msg, "not a parameter") != NULL,
        "unknown: %s", t.err.msg);
  tcase_close(&t);
}

int main(void)
{
  coning_init();
  test_aec();
  test_flex();
  test_seed003();
  test_projectile();
  test_simplified();
  test_major_axis();
  test_studies();
  test_errors();
  return check_report("linear_stability_test");
}
