/* tests/flex_stability_test.c -- the `stability` analysis of
 * flexible_dualspin (seed 002 "Stability Determination by Eigenvalue
 * Analysis", Tables 1-3, Conclusions 1 and 3). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <cjson/cJSON.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_poly.h>
#include <gsl/gsl_rng.h>
#include "check.h"
#include "flex_deck.h"
#include "coning/analysis.h"
#include "coning/flex.h"
#include "coning/integrate.h"
#include "coning/linalg.h"
#include "coning/output.h"

static coning_units *U;

#define SLUGFT2 1.3558179483314004

static int setup(coning_case *c, const char *extra, const char *run,
                 coning_err *err)
{
  return flex_case(c, U, "flex_stability_test", err,
                   FLEX_T1_DAMPER "%sanalysis: stability\nrun:\n%s", extra,
                   run ? run : "  plots: false\n");
}

static void teardown(coning_case *c)
{
  flex_case_close(c);
}

/* Run the analysis with no output directory; return the summary. */
static coning_summary *run(coning_case *c, coning_err *err)
{
  coning_summary *s = coning_summary_alloc();
  coning_job job;
  memset(&job, 0, sizeof job);
  job.c = c;
  job.summary = s;
  int rc = coning_job_run(&job, err);
  CHECK(rc == 0, "run: %s", err->msg);
  return s;
}

static double result(coning_summary *s, const char *name)
{
  cJSON *r = cJSON_GetObjectItemCaseSensitive(coning_summary_results(s), name);
  cJSON *v = r ? cJSON_GetObjectItemCaseSensitive(r, "value") : NULL;
  return cJSON_IsNumber(v) ? v->valuedouble : NAN;
}

static int modes_of(const char *extra, coning_flex_mode *m, size_t *nm,
                    size_t *nz, double *mr)
{
  coning_err err;
  coning_case c;
  memset(&c, 0, sizeof c);
  int rc = setup(&c, extra, NULL, &err);
  CHECK(rc == 0, "setup [%s]: %s", extra, err.msg);
  if (rc) return rc;
  rc = tflex_modes(c.p, m, nm, nz, mr, &err);
  CHECK(rc == 0, "modes: %s", err.msg);
  teardown(&c);
  return rc;
}

static void test_baseline(void)
{
  coning_flex_mode m[128];
  size_t nm, nz;
  double mr;
  if (modes_of("", m, &nm, &nz, &mr)) return;
  /* our realisation: theta1, theta2 offsets and the (phi, phi') Jordan
   * pair; the paper's fifth (constant torque) is absent (docs/flexible.md) */
  CHECK(nz == 4, "zero roots %zu, want 4", nz);
  CHECK(mr < 0, "baseline max Re %g, want < 0 (stable)", mr);
  int seen[5] = {0};
  for (size_t i = 0; i < nm; i++)
    seen[m[i].kind]++;
  CHECK(seen[CONING_FLEX_MODE_NUTATION] == 1, "nutation modes %d",
        seen[CONING_FLEX_MODE_NUTATION]);
  CHECK(seen[CONING_FLEX_MODE_DAMPER] == 1, "damper modes %d",
        seen[CONING_FLEX_MODE_DAMPER]);
  CHECK(seen[CONING_FLEX_MODE_APPENDAGE] == 3, "appendage modes %d",
        seen[CONING_FLEX_MODE_APPENDAGE]);
  /* third-order law: 3 controller poles + the theta3/phi pair -> 3 roots
   * entries (one real, two pairs) */
  CHECK(seen[CONING_FLEX_MODE_CONTROL] == 3, "control modes %d",
        seen[CONING_FLEX_MODE_CONTROL]);
  /* the nutation/damper pair sits at the rigid coning frequency
   * Gr Omega/I = 1.2566 rad/s (damper tuned to 1.26): within 5% */
  for (size_t i = 0; i < nm; i++)
    if (m[i].kind == CONING_FLEX_MODE_NUTATION ||
        m[i].kind == CONING_FLEX_MODE_DAMPER)
      CHECK_REL(m[i].freq, 360.0 * 2 * M_PI / 1800.0, 0.05);
  /* every appendage mode stiffens in the gyrostat (Table 3: 2.0 -> 3.01,
   * 2.67 Hz; 2.1 -> 19.42 Hz) */
  for (size_t i = 0; i < nm; i++)
    if (m[i].kind == CONING_FLEX_MODE_APPENDAGE)
      CHECK(m[i].freq > 1.2 * 2 * M_PI * 2.0, "%s at %g Hz not raised",
            m[i].label, m[i].freq / (2 * M_PI));
}

/* Conclusion 1's proviso, "as long as the appendages have at least a
 * minimal amount of structural damping": undamped, the torsion mode is
 * pushed unstable by the despin loop (Re +0.0033 1/s); at the paper's
 * lowest value, 0.25% of critical, everything is stable. */
static void test_minimal_damping(void)
{
  coning_flex_mode m[128];
  size_t nm, nz;
  double mr;
  if (modes_of("  delta: 0\n", m, &nm, &nz, &mr)) return;
  const coning_flex_mode *u = NULL;
  for (size_t i = 0; i < nm; i++)
    if (m[i].kind != CONING_FLEX_MODE_ZERO && m[i].re == mr) u = &m[i];
  CHECK(mr > 0, "undamped appendage: max Re %g, want > 0", mr);
  CHECK(u && strstr(u->label, "torsion"), "unstable root %s",
        u ? u->label : "(none)");
  if (modes_of("  delta: 0.0025\n", m, &nm, &nz, &mr)) return;
  CHECK(mr < 0, "delta 0.25%%: max Re %g, want < 0", mr);
}

static void test_printed_sign(void)
{
  coning_flex_mode m[128];
  size_t nm, nz;
  double mr;
  /* Eqs. (12)-(13) as printed (eps = theta_c - theta3) feed back with the
   * sign opposite to Eq. (10): a real root goes unstable */
  if (modes_of("  eps_sign: printed\n", m, &nm, &nz, &mr)) return;
  CHECK(mr > 0.01, "printed sign: max Re %g, want clearly > 0", mr);
}

/* Second method: with no control the quadratic eigenproblem
 * (lambda^2 A + lambda (D + G) + K) x = 0 as the generalised first-order
 * pencil [E 0; 0 A] y' = [0 E; -K -(D+G)] y (coning_eig_mass). */
static void test_second_method(void)
{
  coning_err err;
  coning_case c;
  memset(&c, 0, sizeof c);
  if (setup(&c, "  control: none\n  R1: \"0.1 m\"\n", NULL, &err)) {
    CHECK(0, "setup: %s", err.msg);
    return;
  }
  const coning_flex_params *p = c.p;
  const size_t nq = p->nq, n = 2 * nq;
  coning_flex_sys *sy = coning_flex_sys_alloc(p, &err);
  CHECK(sy != NULL, "system: %s", err.msg);
  if (!sy) return;
  double *a = calloc(2 * n * n + 6 * n, sizeof *a);
  double *mm = a + n * n, *wr = mm + n * n, *wi = wr + n, *wr2 = wi + n,
         *wi2 = wr2 + n;
  for (size_t i = 0; i < nq; i++) {
    a[i * n + nq + i] = 1.0;
    mm[i * n + i] = 1.0;
    for (size_t j = 0; j < nq; j++) {
      a[(nq + i) * n + j] = -sy->K[i * nq + j];
      a[(nq + i) * n + nq + j] = -(sy->D[i * nq + j] + sy->G[i * nq + j]);
      mm[(nq + i) * n + nq + j] = sy->A[i * nq + j];
    }
  }
  CHECK_OK(coning_eig_mass(n, a, mm, wr, wi, NULL, &err), &err);
  memcpy(a, sy->Slin, n * n * sizeof *a);
  CHECK_OK(coning_eig(n, a, wr2, wi2, NULL, &err), &err);
  /* match every root of one set to the nearest of the other */
  double worst = 0;
  for (size_t i = 0; i < n; i++) {
    const double s = hypot(wr[i], wi[i]);
    if (s < 1e-4) continue; /* zero roots: defective, ~1e-8 accuracy */
    double best = INFINITY;
    for (size_t j = 0; j < n; j++)
      best = fmin(best, hypot(wr[i] - wr2[j], wi[i] - wi2[j]));
    worst = fmax(worst, best / s);
  }
  /* two LAPACK paths on a 20-state system: agree to ~1e-12 */
  CHECK(worst < 1e-9, "eigenvalue mismatch %g", worst);
  free(a);
  coning_flex_sys_free(sy);
  teardown(&c);
}

/* Largest real root of the rigid theta3 loop with the third-order law,
 * closed through -tau on the despun inertia J (Eqs. 8, 11-13 with the
 * consistent error sign): J s^3 D(s) + K_c N(s) = 0, D = s^2/wp^2 +
 * 2 dp s/wp + 1, N = s^2/wz^2 + 2 dz s/wz + 1 (GSL poly solver). */
static double rigid_loop_max_re(double J, double Kc, double wp, double dp,
                                double wz, double dz)
{
  const double a[6] = {Kc, 2 * dz * Kc / wz, Kc / (wz * wz),
                       J,  2 * dp * J / wp,  J / (wp * wp)};
  double z[10];
  gsl_poly_complex_workspace *w = gsl_poly_complex_workspace_alloc(6);
  const int rc = gsl_poly_complex_solve(a, 6, w, z);
  gsl_poly_complex_workspace_free(w);
  double mr = -INFINITY;
  for (int i = 0; i < 5 && rc == GSL_SUCCESS; i++)
    mr = fmax(mr, z[2 * i]);
  return rc == GSL_SUCCESS ? mr : NAN;
}

/* Conclusion: "the theta3 loop went unstable at a lead frequency of about
 * 0.15 of coning frequency", negligibly affected by flexibility. */
static void test_lead_boundary(void)
{
  const char *runs =
      "  plots: false\n  sweep_param: omega_z\n"
      "  sweep_from: \"0.14 rad/s\"\n  sweep_to: \"1.39 rad/s\"\n"
      "  sweep_n: 12\n  sweep_scale: log\n"
      "  theta_ps_compare: 0\n";
  double wz[2] = {NAN, NAN}, nu = NAN;
  const char *app[2] = {"", "  appendage: none\n"};
  for (int k = 0; k < 2; k++) {
    coning_err err;
    coning_case c;
    memset(&c, 0, sizeof c);
    if (setup(&c, app[k], runs, &err)) {
      CHECK(0, "setup: %s", err.msg);
      return;
    }
    coning_summary *s = run(&c, &err);
    wz[k] = result(s, "boundary_omega_z");
    if (k == 0) nu = result(s, "coning_freq");
    coning_summary_free(s);
    teardown(&c);
  }
  const double ratio = wz[0] / nu;
  /* paper: "about 0.15"; ours 0.152 (printed to two digits: +-0.01) */
  CHECK(ratio > 0.14 && ratio < 0.16,
        "omega_z boundary / coning frequency "
        "%g (boundary %g rad/s, coning %g rad/s)",
        ratio, wz[0], nu);
  /* flexibility: negligible influence (within 2%) */
  CHECK_REL(wz[0], wz[1], 0.02);
  /* second method for the rigid boundary: bisection on the closed-loop
   * polynomial (J = I33 - Gr = 400 slug ft^2, K_c = 1.5 ft lbf/rad); the
   * rigid model's theta3 loop decouples (no products of inertia), so the
   * two agree to the bisection tolerances (1e-6 relative here) */
  const double J = 400 * 1.3558179483314004, Kc = 1.5 * 1.3558179483314004;
  double lo = 0.14, hi = 1.39;
  CHECK(rigid_loop_max_re(J, Kc, 2.5, 0.35, lo, 1.06) < 0 &&
            rigid_loop_max_re(J, Kc, 2.5, 0.35, hi, 1.06) > 0,
        "rigid loop polynomial: no sign change over omega_z 0.14..1.39");
  for (int i = 0; i < 40; i++) {
    const double mid = 0.5 * (lo + hi);
    if (rigid_loop_max_re(J, Kc, 2.5, 0.35, mid, 1.06) < 0)
      lo = mid;
    else
      hi = mid;
  }
  CHECK_REL(wz[1], 0.5 * (lo + hi), 1e-6);
  /* and against the printed ratio with the rigid coning frequency Gr
   * Omega/I = 1.2566 rad/s: 0.1528 */
  CHECK_ABS(wz[1] / (360.0 * 2 * M_PI / 1800.0), 0.15, 0.01);
}

/* Sampled-data hold (Eq. 14): the monodromy eigenvalues against (a) the
 * continuous roots as dt -> 0 and (b) the growth rate of a time history of
 * the sampled system (second method: the integrator with the hold events). */
typedef struct {
  double t0, t1, peak0, peak1;
} grow_ctx;

static int grow_cb(double t, const double y[], size_t dim, void *vc)
{
  (void)dim;
  grow_ctx *g = vc;
  const double v = fabs(y[3]);
  if (t >= g->t0 && t < g->t1) g->peak0 = fmax(g->peak0, v);
  if (t >= g->t1) g->peak1 = fmax(g->peak1, v);
  return 0;
}

static void test_sampled(void)
{
  coning_err err;
  double re[3];
  const char *ex[3] = {"  omega_z: \"0.25 rad/s\"\n",
                       ("  omega_z: \"0.25 rad/s\"\n  sampled: true\n"
                        "  dt_sample: \"0.01 s\"\n"),
                       "  omega_z: \"0.25 rad/s\"\n  sampled: true\n"};
  /* BASE has omega_z: a second deck without it */
  for (int k = 0; k < 3; k++) {
    char text[4096];
    snprintf(text, sizeof text,
             "model: flexible_dualspin\nparameters:\n  Mtot: \"53.7 slug\"\n"
             "  I11: \"1800 slug ft^2\"\n  I22: \"1800 slug ft^2\"\n"
             "  I33: \"760 slug ft^2\"\n  Gr: \"360 slug ft^2\"\n"
             "  Omega: \"6.283185307179586 rad/s\"\n  m_d: \"0.1 slug\"\n"
             "  omega_d: \"1.26 rad/s\"\n  zeta_d: 0.1\n  b_d: \"13.5 ft\"\n"
             "  K_c: \"1.5 ft lbf\"\n  omega_p: \"2.5 rad/s\"\n"
             "  delta_p: 0.35\n  delta_z: 1.06\n%s"
             "initial:\n  omega3: \"1e-5 rad/s\"\nanalysis: stability\n",
             ex[k]);
    coning_deck *d = NULL;
    coning_case c;
    memset(&c, 0, sizeof c);
    int rc = coning_deck_parse(&d, "sampled", text, strlen(text), &err);
    if (!rc) rc = coning_case_setup(&c, d, U, &err);
    CHECK(rc == 0, "sampled %d: %s", k, err.msg);
    if (rc) {
      coning_deck_free(d);
      return;
    }
    coning_flex_params *p = c.p;
    if (k == 0) {
      coning_flex_mode m[128];
      size_t nm, nz;
      CHECK_OK(tflex_modes(p, m, &nm, &nz, &re[0], &err), &err);
    } else {
      size_t nu;
      CHECK_OK(tflex_sampled(p, p->dt_hold, &re[k], &nu, &err), &err);
      CHECK(nu == 4, "unit roots %zu, want 4 (the continuous zero roots)", nu);
    }
    if (k == 2) { /* time history of the 1-s sampled loop */
      coning_integ_opts o;
      coning_integ_opts_default(&o);
      o.t_end = 420.0;
      o.dt_out = 0.05;
      o.rtol = 1e-9;
      o.atol = 1e-15;
      double *y = calloc(p->nsim, sizeof *y);
      CHECK_OK(c.model->init(p, y, &err), &err);
      coning_integ *w = coning_integ_alloc(c.model, p, &o, &err);
      grow_ctx g = {220.0, 320.0, 0, 0};
      coning_integ_stats st;
      if (w)
        CHECK_OK(coning_integ_run(w, y, grow_cb, &g, NULL, &st, &err), &err);
      /* peaks one 100-s window apart (the unstable loop mode oscillates at
       * ~0.2 rad/s, so each window holds > 3 cycles): rate to ~2% */
      const double rate = log(g.peak1 / g.peak0) / 100.0;
      CHECK_REL(rate, re[2], 0.02);
      coning_integ_free(w);
      free(y);
    }
    teardown(&c);
  }
  CHECK(re[0] > 0, "omega_z 0.25: continuous max Re %g, want unstable", re[0]);
  /* hold of 0.01 s: a delay of dt/2 on a loop at ~0.2 rad/s: within 1% */
  CHECK_REL(re[1], re[0], 0.01);
  /* 1-s hold (the rotor period) adds phase lag: faster growth */
  CHECK(re[2] > re[0], "1-s hold %g vs continuous %g", re[2], re[0]);
}

/* "the lag frequency (denominator) of the third-order system could be
 * varied over a wide range with no unstable regions": omega_p over Table
 * 1's 1.13..19.6 rad/s. */
static void test_lag_range(void)
{
  coning_err err;
  coning_case c;
  memset(&c, 0, sizeof c);
  if (setup(&c, "",
            "  plots: false\n  sweep_param: omega_p\n"
            "  sweep_from: \"1.13 rad/s\"\n  sweep_to: \"19.6 rad/s\"\n"
            "  sweep_n: 25\n  sweep_scale: log\n  theta_ps_compare: 0\n",
            &err)) {
    CHECK(0, "setup: %s", err.msg);
    return;
  }
  coning_summary *s = run(&c, &err);
  cJSON *r = cJSON_GetObjectItemCaseSensitive(coning_summary_results(s),
                                              "sweep_max_re");
  cJSON *a = r ? cJSON_GetObjectItemCaseSensitive(r, "value") : NULL;
  CHECK(cJSON_GetArraySize(a) == 25, "sweep_max_re missing");
  double worst = -INFINITY;
  for (int i = 0; i < cJSON_GetArraySize(a); i++)
    worst = fmax(worst, cJSON_GetArrayItem(a, i)->valuedouble);
  CHECK(worst < 0, "omega_p range: max Re %g, want < 0 throughout", worst);
  coning_summary_free(s);
  teardown(&c);
}

/* Conclusions 1 and 3: no instability due to flexibility for damped
 * appendages over the Table 1 ranges. Seeded random points of the ranges;
 * at each, if the rigid vehicle (appendage none) is stable the flexible one
 * must be too (instability of the control law itself is not the claim).
 * Pass `ctl` 0: no despin control (the passive gyrostat: dissipation on the
 * despun platform can only help); 1: the third-order law with sigma3 in
 * 2.1..4 Hz. With sigma3 lower the gyroscopically raised torsion mode can
 * meet the lag network (omega_p) and the loop does go unstable: see
 * test_torsion_interaction and docs/flexible.md. */
static int range_point(gsl_rng *r, int ctl, int k, int *checked)
{
#define UU(a, b) ((a) + ((b) - (a)) * gsl_rng_uniform(r))
  const double s1 = UU(0.2, 2.5), s2 = UU(0.2, 2.5);
  const double s3 = ctl ? UU(2.1, 4.0) : UU(0.2, 4.0);
  const double del = UU(0.0025, 0.05), md = UU(0.085, 0.2), wd = UU(0.9, 42.0);
  const double zd = UU(0.02, 0.3), bd = UU(0.0, 13.5), I33 = UU(760, 1120);
  /* Gr within Table 1's 360..720 but below I33 - 400: the appendage's own
   * axial inertia (381.7 slug ft^2) is part of I33 - Gr */
  const double Gr = UU(360, fmin(720, I33 - 400)), W = UU(3.4, 102);
  const double wp = UU(1.13, 19.6);
  const double I11 = UU(1775, 1800), I22 = UU(1800, 1825), I13 = UU(-60, 0);
#undef UU
  char extra[1024], sig[256], flex[1400], rigid[1200], text[4096];
  /* frequencies written in rad/s (exact; "Hz" would read as cycles) */
  snprintf(sig, sizeof sig,
           "  sigma1: \"%.6g rad/s\"\n  sigma2: \"%.6g rad/s\"\n"
           "  sigma3: \"%.6g rad/s\"\n  delta: %.6g\n",
           2 * M_PI * s1, 2 * M_PI * s2, 2 * M_PI * s3, del);
  snprintf(extra, sizeof extra,
           "  m_d: \"%.6g slug\"\n  omega_d: \"%.6g rad/s\"\n  zeta_d: %.6g\n"
           "  b_d: \"%.6g ft\"\n  I33: \"%.6g slug ft^2\"\n  Gr: \"%.6g slug "
           "ft^2\"\n  Omega: \"%.6g rad/s\"\n  omega_p: \"%.6g rad/s\"\n"
           "  I11: \"%.6g slug ft^2\"\n  I22: \"%.6g slug ft^2\"\n"
           "  I13: \"%.6g slug ft^2\"\n  control: %s\n",
           md, wd, zd, bd, I33, Gr, W, wp, I11, I22, I13,
           ctl ? "third_order" : "none");
  snprintf(flex, sizeof flex, "%s%s", extra, sig);
  snprintf(rigid, sizeof rigid, "%s  appendage: none\n", extra);
  double mr[2] = {NAN, NAN};
  coning_flex_mode m[128];
  for (int pass = 0; pass < 2; pass++) {
    snprintf(text, sizeof text,
             "model: flexible_dualspin\nparameters:\n  Mtot: \"53.7 slug\"\n"
             "  K_c: \"1.5 ft lbf\"\n  omega_z: \"0.14 rad/s\"\n"
             "  delta_p: 0.35\n  delta_z: 1.06\n%s"
             "analysis: stability\nrun:\n  plots: false\n",
             pass ? rigid : flex);
    coning_err err;
    coning_case c;
    memset(&c, 0, sizeof c);
    coning_deck *d = NULL;
    size_t nm, nz;
    int rc = coning_deck_parse(&d, "ranges", text, strlen(text), &err);
    if (!rc) rc = coning_case_setup(&c, d, U, &err);
    CHECK(rc == 0, "setup %d: %s", k, err.msg);
    if (!rc) {
      rc = tflex_modes(c.p, m, &nm, &nz, &mr[pass], &err);
      CHECK(rc == 0, "modes: %s", err.msg);
      coning_case_release(&c);
    }
    coning_deck_free(d);
    if (rc) return rc;
  }
  /* "marginal" rigid points (|Re| < 1e-6) tell nothing either way */
  if (mr[1] < -1e-6) {
    (*checked)++;
    CHECK(mr[0] < 0,
          "ctl %d point %d: rigid stable (max Re %g) but flexible "
          "max Re %g:\n%s",
          ctl, k, mr[1], mr[0], flex);
  }
  return 0;
}

static void test_table1_ranges(void)
{
  gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(r, 20261212);
  for (int ctl = 0; ctl < 2; ctl++) {
    int checked = 0;
    for (int k = 0; k < 50; k++)
      if (range_point(r, ctl, k, &checked)) break;
    /* the sample must exercise the claim, not skip it */
    CHECK(checked >= 25,
          "ctl %d: only %d of 50 points had a stable rigid "
          "vehicle",
          ctl, checked);
    printf("table1 ranges, control %s: %d points checked\n",
           ctl ? "third_order" : "none", checked);
  }
  gsl_rng_free(r);
}

/* The same claim on the sweep engine, from the example deck
 * examples/flexible/table1_ranges.yaml: 48 random draws of the Table 1
 * ranges, each flexible (cases 0..47) and with rigid appendages (48..95,
 * the same draws: common random numbers). Where the rigid design is stable
 * the flexible vehicle must be. First the rigid switch itself: with
 * rigid_appendages the roots are those of `appendage: none` exactly (same
 * matrices), whatever sigma overrides the deck carries. */
static void test_table1_sweep(void)
{
  coning_flex_mode m1[64], m2[64];
  size_t n1 = 0, n2 = 0, z1, z2;
  double r1 = NAN, r2 = NAN;
  if (!modes_of("  rigid_appendages: true\n  sigma1: \"0.5 Hz\"\n", m1, &n1,
                &z1, &r1) &&
      !modes_of("  appendage: none\n", m2, &n2, &z2, &r2)) {
    CHECK(n1 == n2 && z1 == z2, "rigid switch: %zu/%zu roots, %zu/%zu zero", n1,
          n2, z1, z2);
    CHECK(r1 == r2, "rigid switch: max Re %.17g vs %.17g", r1, r2);
  }
  if (chdir(CONING_SOURCE_DIR) != 0) {
    CHECK(0, "chdir %s", CONING_SOURCE_DIR);
    return;
  }
  coning_err err;
  coning_deck *d = NULL;
  coning_case c;
  memset(&c, 0, sizeof c);
  int rc = coning_deck_load(&d, "examples/flexible/table1_ranges.yaml", &err);
  if (!rc) rc = coning_case_setup(&c, d, U, &err);
  CHECK(rc == 0, "table1_ranges.yaml: %s", err.msg);
  if (rc) {
    coning_deck_free(d);
    return;
  }
  coning_summary *s = run(&c, &err);
  cJSON *r = coning_summary_results(s);
  cJSON *mr = cJSON_GetObjectItem(r, "case.max_re");
  cJSON *a = mr ? cJSON_GetObjectItem(mr, "value") : NULL;
  const int n = cJSON_GetArraySize(a) / 2;
  CHECK(n == 48, "case.max_re has %d pairs, want 48", n);
  int checked = 0;
  for (int k = 0; k < n; k++) {
    const double flex = cJSON_GetArrayItem(a, k)->valuedouble;
    const double rig = cJSON_GetArrayItem(a, k + n)->valuedouble;
    if (!(rig < -1e-6)) continue; /* rigid unstable or marginal: no claim */
    checked++;
    CHECK(flex < 0, "table1 draw %d: rigid stable (%g) but flexible %g", k, rig,
          flex);
  }
  /* the draws must exercise the claim (47 of 48 do with this seed) */
  CHECK(checked >= 40, "only %d of %d draws had a stable rigid design", checked,
        n);
  coning_summary_free(s);
  coning_case_release(&c);
  coning_deck_free(d);
}

/* A counterexample inside the Table 1 ranges (docs/flexible.md): sigma3 =
 * 0.25 Hz, raised by the gyrostat to 1.29 Hz (8.1 rad/s), sits at the lag
 * frequency omega_p = 7.5 rad/s and the despin loop destabilises it; the
 * same vehicle without control, or rigid with control, is stable. */
static void test_torsion_interaction(void)
{
  const char *pt =
      "  m_d: \"0.199776 slug\"\n  omega_d: \"8.01465 rad/s\"\n"
      "  zeta_d: 0.286549\n  b_d: \"10.7289 ft\"\n"
      "  I33: \"879.781 slug ft^2\"\n  Gr: \"472.358 slug ft^2\"\n"
      "  Omega: \"22.534 rad/s\"\n  omega_p: \"7.51899 rad/s\"\n"
      "  I11: \"1792.13 slug ft^2\"\n  I22: \"1810.29 slug ft^2\"\n"
      "  I13: \"-8.70983 slug ft^2\"\n"
      "  sigma1: \"1.42007 rad/s\"\n  sigma2: \"1.7458 rad/s\"\n"
      "  sigma3: \"1.56571 rad/s\"\n  delta: 0.0139416\n";
  const char *ctl[3] = {"  control: third_order\n", "  control: none\n",
                        "  control: third_order\n  appendage: none\n"};
  double mr[3];
  coning_flex_mode m[128], keep, *unst = NULL;
  for (int k = 0; k < 3; k++) {
    char text[4096];
    snprintf(text, sizeof text,
             "model: flexible_dualspin\nparameters:\n  Mtot: \"53.7 slug\"\n"
             "  K_c: \"1.5 ft lbf\"\n  omega_z: \"0.14 rad/s\"\n"
             "  delta_p: 0.35\n  delta_z: 1.06\n%s%sanalysis: stability\n",
             pt, ctl[k]);
    if (k == 2) { /* rigid: the same vehicle without the sigma keys */
      char rig[1024];
      snprintf(rig, sizeof rig, "%.*s", (int)(strstr(pt, "  sigma1") - pt), pt);
      snprintf(text, sizeof text,
               "model: flexible_dualspin\nparameters:\n  Mtot: \"53.7 slug\"\n"
               "  K_c: \"1.5 ft lbf\"\n  omega_z: \"0.14 rad/s\"\n"
               "  delta_p: 0.35\n  delta_z: 1.06\n%s%sanalysis: stability\n",
               rig, ctl[k]);
    }
    coning_err err;
    coning_case c;
    memset(&c, 0, sizeof c);
    coning_deck *d = NULL;
    size_t nm, nz;
    int rc = coning_deck_parse(&d, "torsion", text, strlen(text), &err);
    if (!rc) rc = coning_case_setup(&c, d, U, &err);
    if (!rc) rc = tflex_modes(c.p, m, &nm, &nz, &mr[k], &err);
    CHECK(rc == 0, "torsion case: %s", err.msg);
    if (!rc && k == 0)
      for (size_t i = 0; i < nm; i++)
        if (m[i].re > 0) keep = m[i], unst = &keep;
    if (!rc) coning_case_release(&c);
    coning_deck_free(d);
    if (rc) return;
  }
  CHECK(mr[0] > 0.05, "with control: max Re %g, want unstable", mr[0]);
  CHECK(unst && unst->kind == CONING_FLEX_MODE_APPENDAGE,
        "unstable root is %s at %g rad/s, share %g",
        unst ? unst->label : "(none)", unst ? unst->freq : 0.0,
        unst ? unst->share : 0.0);
  CHECK(mr[1] < 0, "without control: max Re %g, want stable", mr[1]);
  CHECK(mr[2] < 0, "rigid with control: max Re %g, want stable", mr[2]);
}

/* Table 3 structure: the spinning damping ratio of an appendage mode grows
 * with its frequency, zeta_spin/zeta_fixed ~ f_spin/f_fixed, as for one
 * mode whose effective modal mass is reduced by the platform's motion
 * (the paper's 0.01 -> 0.015 at 2 -> 3.01 Hz, 0.096 at 19.42 Hz). */
static void test_table3(void)
{
  coning_err err;
  coning_case c;
  memset(&c, 0, sizeof c);
  if (setup(&c, "", "  plots: false\n  theta_ps_compare: \"0.07 rad\"\n",
            &err)) {
    CHECK(0, "setup: %s", err.msg);
    return;
  }
  coning_summary *s = run(&c, &err);
  const coning_flex_params *p = c.p;
  for (int k = 1; k <= 3; k++) {
    char nf[64], nz[64];
    snprintf(nf, sizeof nf, "table3_mode%d_freq_spin", k);
    snprintf(nz, sizeof nz, "table3_mode%d_zeta_spin", k);
    const double f = result(s, nf), z = result(s, nz);
    const double f0 = coning_flex_sigma(p, 0, (size_t)k - 1) / (2 * M_PI);
    const double z0 = coning_flex_delta(p, 0, (size_t)k - 1);
    /* single-mode law; gyroscopic and damper coupling perturb it by a few
     * per cent (bending) */
    CHECK_REL(z / z0, f / f0, 0.1);
    snprintf(nf, sizeof nf, "table3_mode%d_freq_tilt", k);
    CHECK(isfinite(result(s, nf)), "tilt column missing for mode %d", k);
  }
  coning_summary_free(s);
  teardown(&c);
}

/* Every example deck resolves (model, parameters, analysis settings), and
 * the solar-panel variant ("the few cases investigated indicate no
 * instabilities") is stable with three appendages. Decks name appendage
 * files relative to the repository root. */
static void test_examples(void)
{
  static const char *const decks[] = {
      "baseline",      "lead_locus",   "lag_locus", "sigma1_locus",
      "proportional",  "jets",         "unbalance", "fig5",
      "sweep_damping", "solar_panels", NULL};
  if (chdir(CONING_SOURCE_DIR) != 0) {
    CHECK(0, "chdir %s", CONING_SOURCE_DIR);
    return;
  }
  for (size_t i = 0; decks[i]; i++) {
    char path[256];
    snprintf(path, sizeof path, "examples/flexible/%s.yaml", decks[i]);
    coning_err err;
    coning_deck *d = NULL;
    coning_case c;
    memset(&c, 0, sizeof c);
    int rc = coning_deck_load(&d, path, &err);
    if (!rc) rc = coning_case_setup(&c, d, U, &err);
    CHECK(rc == 0, "%s: %s", path, err.msg);
    if (!rc && strcmp(decks[i], "solar_panels") == 0) {
      const coning_flex_params *p = c.p;
      coning_flex_mode m[128];
      size_t nm, nz;
      double mr;
      CHECK(p->napp == 3 && p->nmodes == 9, "panels: %zu appendages, %zu modes",
            p->napp, p->nmodes);
      CHECK_OK(tflex_modes(p, m, &nm, &nz, &mr, &err), &err);
      CHECK(mr < 0, "solar panels: max Re %g, want stable", mr);
      CHECK(nz == 4, "solar panels: %zu zero roots", nz);
    }
    if (!rc) coning_case_release(&c);
    coning_deck_free(d);
  }
}

int main(void)
{
  coning_init();
  coning_err err;
  U = coning_units_alloc(&err);
  if (!U) {
    fprintf(stderr, "units: %s\n", err.msg);
    return 1;
  }
  test_baseline();
  test_printed_sign();
  test_minimal_damping();
  test_second_method();
  test_lead_boundary();
  test_lag_range();
  test_sampled();
  test_table1_ranges();
  test_table1_sweep();
  test_torsion_interaction();
  test_table3();
  test_examples();
  coning_units_free(U);
  return check_report("flex_stability");
}
