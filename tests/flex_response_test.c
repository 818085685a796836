/* tests/flex_response_test.c -- the `flex_response` analysis (seed 002
 * "Simulation Studies", Figs. 3-4, Table 4): rotor-unbalance steady state
 * (rigid value 3.0 arcsec, frequency response against a time history),
 * jet pulsing (precession from the impulse, continuous vs sampled sensing,
 * theta_ps effect), and the coning dip at Omega/sigma1 = 1 of Fig. 4. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cjson/cJSON.h>
#include <gsl/gsl_math.h>
#include "check.h"
#include "flex_deck.h"
#include "coning/analysis.h"
#include "coning/flex.h"
#include "coning/integrate.h"
#include "coning/output.h"

static coning_units *U;
#define ARCSEC  (180.0 * 3600.0 / M_PI)
#define SLUGFT2 1.3558179483314004

static int setup(coning_case *c, const char *extra, const char *run,
                 coning_err *err)
{
  return flex_case(c, U, "flex_response_test", err,
                   "%sanalysis: flex_response\nrun:\n  plots: false\n%s", extra,
                   run);
}

static void teardown(coning_case *c)
{
  flex_case_close(c);
}

static coning_summary *run_case(const char *extra, const char *run)
{
  coning_err err;
  coning_case c;
  memset(&c, 0, sizeof c);
  if (setup(&c, extra, run, &err)) {
    CHECK(0, "setup: %s", err.msg);
    return NULL;
  }
  coning_summary *s = coning_summary_alloc();
  coning_job job;
  memset(&job, 0, sizeof job);
  job.c = &c;
  job.summary = s;
  int rc = coning_job_run(&job, &err);
  CHECK(rc == 0, "run: %s", err.msg);
  teardown(&c);
  return s;
}

static cJSON *item(coning_summary *s, const char *name)
{
  cJSON *r = cJSON_GetObjectItemCaseSensitive(coning_summary_results(s), name);
  return r ? cJSON_GetObjectItemCaseSensitive(r, "value") : NULL;
}

static double result(coning_summary *s, const char *name)
{
  cJSON *v = item(s, name);
  return cJSON_IsNumber(v) ? v->valuedouble : NAN;
}

static void test_unbalance_rigid(void)
{
  /* rigid symmetric vehicle, no damper: the rotating torque J W^2 gives
   * |theta| = J/(I - Gr) exactly; paper: "3.0 arcsec" (rigid antenna) */
  coning_summary *s = run_case("  appendage: none\n  unbalance: \"0.021 slug "
                               "ft^2\"\n",
                               "  history: false\n");
  if (!s) return;
  const double want = 0.021 / (1800.0 - 360.0) * ARCSEC;
  CHECK_REL(result(s, "unbalance_theta2"), want, 1e-9);
  CHECK_REL(result(s, "unbalance_theta1"), want, 1e-9);
  CHECK_ABS(result(s, "unbalance_theta2"), 3.0, 0.05); /* printed 2 digits */
  /* a balanced platform: no theta3 error from the unbalance (002) */
  CHECK_ABS(result(s, "unbalance_theta3"), 0.0, 1e-9);
  coning_summary_free(s);
  /* flexible baseline: coning slightly below the rigid value (002: 2.8
   * against 3.0); ours 2.40 with the representative appendage */
  char ex[512];
  snprintf(ex, sizeof ex, "%s  unbalance: \"0.021 slug ft^2\"\n",
           FLEX_T1_DAMPER);
  s = run_case(ex, "  history: false\n");
  if (!s) return;
  const double r = result(s, "unbalance_theta2") / want;
  CHECK(r > 0.7 && r < 1.0, "flexible/rigid coning %g, want in (0.7, 1)", r);
  coning_summary_free(s);
}

/* Second method: start the time integration on the frequency-response
 * solution; the history must then be periodic and equal to it. */
static void test_unbalance_history(void)
{
  coning_err err;
  coning_case c;
  memset(&c, 0, sizeof c);
  char ex[512];
  snprintf(ex, sizeof ex,
           "%s  R1: \"0.1 m\"\n  unbalance: \"0.021 slug ft^2\"\n",
           FLEX_T1_DAMPER);
  if (setup(&c, ex, "  history: false\n", &err)) {
    CHECK(0, "setup: %s", err.msg);
    return;
  }
  coning_flex_params *p = c.p;
  const size_t n = p->nlin;
  double *yre = calloc(2 * n + 2 * p->nsim, sizeof *yre), *yim = yre + n;
  double *y0 = yim + n, *y1 = y0 + p->nsim;
  CHECK_OK(tflex_unbalance(p, yre, yim, &err), &err);
  memcpy(y0, yre, n * sizeof *y0);
  coning_integ_opts o;
  coning_integ_opts_default(&o);
  const double T = 2 * M_PI / p->Omega;
  o.t_end = 2.37 * T;
  o.rtol = 1e-12;
  o.atol = 1e-16;
  coning_integ *w = coning_integ_alloc(c.model, p, &o, &err);
  CHECK(w != NULL, "integ: %s", err.msg);
  if (w) {
    coning_integ_stats st;
    CHECK_OK(coning_integ_run(w, y0, NULL, NULL, y1, &st, &err), &err);
    const double t = o.t_end, W = p->Omega;
    double worst = 0, amp = 0;
    for (size_t i = 1; i <= 3; i++) { /* theta1..3 */
      const double want = yre[i] * cos(W * t) - yim[i] * sin(W * t);
      worst = fmax(worst, fabs(y1[i] - want));
      amp = fmax(amp, hypot(yre[i], yim[i]));
    }
    /* rtol 1e-12 over ~500 steps; the theta3 part is 30x smaller than
     * theta1,2 but still resolved: 1e-7 of the largest amplitude */
    CHECK(worst < 1e-7 * amp, "history vs frequency response: %g of %g", worst,
          amp);
    const double g3 = hypot(yre[3], yim[3]);
    CHECK(g3 > 1e-3 * amp, "theta3 amplitude %g: no coupling from R1", g3);
    CHECK_ABS(y1[3], yre[3] * cos(W * t) - yim[3] * sin(W * t), 1e-6 * g3);
    coning_integ_free(w);
  }
  free(yre);
  teardown(&c);
}

/* Table 4: the platform tilt theta_ps raises gamma under unbalance "mostly
 * due to rigid body motion". Rigid vehicle, tilt 0.07 rad: at the spin
 * frequency the despin loop is negligible (|K_c H(i Omega)| ~ 100 N m/rad
 * against (I33 - Gr) Omega^2 ~ 2e4), the rotor keeps its inertial rate,
 * and the theta3 row (I33 - Gr) theta3'' + I13 theta1'' = 0 gives
 * |theta3|/|theta1| = |I13|/(I33 - Gr) = 72.6/400 (0.5% from the loop:
 * bar 2%). The paper's increment 1.47 - 0.97 = 0.50 arcsec is this
 * ratio times the 3 arcsec coning: 0.55 rigid. */
static void test_tilt_rigid(void)
{
  coning_err err;
  coning_case c;
  memset(&c, 0, sizeof c);
  if (setup(&c,
            "  appendage: none\n  theta_ps: \"0.07 rad\"\n"
            "  unbalance: \"0.021 slug ft^2\"\n",
            "  history: false\n", &err)) {
    CHECK(0, "setup: %s", err.msg);
    return;
  }
  const coning_flex_params *p = c.p;
  double yr[64], yi[64];
  CHECK(p->nlin <= 64, "nlin %zu", p->nlin);
  CHECK_OK(tflex_unbalance(p, yr, yi, &err), &err);
  const double ratio = hypot(yr[3], yi[3]) / hypot(yr[1], yi[1]);
  CHECK_REL(-p->Itot[2] / SLUGFT2, 0.5 * (1800 - 760) * sin(0.14), 1e-12);
  CHECK_REL(ratio, fabs(p->Itot[2]) / (p->I33 - p->Gr), 0.02);
  /* the rigid tilt contribution against the printed increment */
  CHECK_ABS(hypot(yr[3], yi[3]) * ARCSEC, 0.50, 0.07);
  teardown(&c);
}

static const char *JETS =
    "  jet_force: \"5 lbf\"\n  jet_arm: \"4 ft\"\n  jet_axis: 2\n"
    "  jet_width: \"0.111 s\"\n  jet_interval: \"1 s\"\n  jet_count: 20\n"
    "  jet_couple: true\n";

static void test_jets(void)
{
  char ex[1024];
  snprintf(ex, sizeof ex, "%s%s  R1: \"0.1 m\"\n  sampled: true\n",
           FLEX_T1_DAMPER, JETS);
  coning_summary *s = run_case(ex, "  t_end: \"20 s\"\n  dt_out: \"0.01 s\"\n"
                                   "  theta_ps_compare: \"0.07 rad\"\n");
  if (!s) return;
  /* 20 impulses of 2.22 ft lbf s about b2 precess H = Gr Omega about b1:
   * drift 20 x 2.22/2262 rad = 4047 arcsec; the peak adds the nutation
   * swing (one pulse ~ 200 arcsec), so within 10% */
  const double H = 360 * SLUGFT2 * 2 * M_PI;
  const double drift = 20 * 5 * 4.4482216152605 * 4 * 0.3048 * 0.111 / H;
  CHECK_REL(result(s, "peak_theta1"), drift * ARCSEC, 0.10);
  /* "For values of dt near 1 sec the simulation results were essentially
   * equivalent for continuous sensing and sampled data": coning within 2% */
  CHECK_REL(result(s, "peak_theta2"), result(s, "continuous_theta2"), 0.02);
  /* the offset appendage couples the transverse pulses into theta3 and the
   * torsion into gamma */
  CHECK(result(s, "peak_theta3") > 0.5, "theta3 peak %g arcsec",
        result(s, "peak_theta3"));
  /* Table 4: the platform tilt multiplies the jet-induced gamma (002: 41 ->
   * 166 arcsec); coning theta2 unchanged (160 -> 160) */
  CHECK(result(s, "tilt_peak_gamma") > 3 * result(s, "peak_gamma"),
        "tilt gamma %g vs %g", result(s, "tilt_peak_gamma"),
        result(s, "peak_gamma"));
  CHECK_REL(result(s, "tilt_peak_theta2"), result(s, "peak_theta2"), 0.05);
  /* Table 4 "coning angle theta2" under pulsing: 160 arcsec (both tilts).
   * It is the half-amplitude of theta2 (peak 338 = 2 x 172 here): the mean
   * torque 2.22 ft lbf gives the rigid cone T I/H^2 = 161 arcsec, the pulse
   * train 163.6 (test_jet_cone_rigid), and the representative appendage's
   * bending ripple adds ~5%: within 10% of the printed value */
  CHECK_REL(result(s, "peak_cone_theta2"), 160.0, 0.10);
  CHECK_REL(result(s, "tilt_peak_cone_theta2"), 160.0, 0.10);
  coning_summary_free(s);
}

/* Second method for the jet coning angle: a rigid symmetric gyrostat (no
 * appendage, no damper, theta3 decoupled) under a train of torque pulses T
 * about b2 has, from I w' - i H w = i T(t) (w = theta1' + i theta2',
 * lambda = H/I), the closed form
 *   theta2(t) = T/(H lambda) sum_k [cos lambda (t - min(t, t_k + w))
 *                                   - cos lambda (t - t_k)],  t >= t_k,
 * whose half-amplitude over 0..20 s the history must reproduce. */
static void test_jet_cone_rigid(void)
{
  char ex[1024];
  snprintf(ex, sizeof ex, "%s  appendage: none\n", JETS);
  coning_summary *s = run_case(ex, "  t_end: \"20 s\"\n  dt_out: \"0.001 s\"\n"
                                   "  compare_sensing: false\n");
  if (!s) return;
  const double H = 360 * SLUGFT2 * 2 * M_PI, I = 1800 * SLUGFT2;
  const double T = 5 * 4.4482216152605 * 4 * 0.3048, lam = H / I, w = 0.111;
  double lo = INFINITY, hi = -INFINITY;
  for (int i = 0; i <= 200000; i++) {
    const double t = 1e-4 * i;
    double th2 = 0;
    for (int k = 0; k < 20 && k <= t; k++) {
      const double te = fmin(t, k + w);
      th2 += cos(lam * (t - te)) - cos(lam * (t - k));
    }
    th2 *= T / (H * lam);
    lo = fmin(lo, th2), hi = fmax(hi, th2);
  }
  const double want = 0.5 * (hi - lo) * ARCSEC;
  /* sampled at 1 ms against a 5-s nutation period, extremes resolved to
   * (lambda dt)^2/8 ~ 2e-7; integrator rtol well below 1e-4 */
  CHECK_REL(result(s, "peak_cone_theta2"), want, 1e-4);
  /* the mean-torque estimate T w I/H^2 = 161 arcsec, 2% below the train */
  CHECK_REL(want, T * w * I / (H * H) * ARCSEC, 0.03);
  coning_summary_free(s);
}

/* Fig. 4: "the coning angle decreases in the vicinity where the fixed base
 * frequency equals the spin rate (Omega/sigma1 = 1)". */
static void test_fig4_dip(void)
{
  char ex[512];
  snprintf(ex, sizeof ex,
           "%s  R1: \"0.1 m\"\n  unbalance: \"0.021 slug ft^2\"\n",
           FLEX_T1_DAMPER);
  coning_summary *s = run_case(ex, "  history: false\n  ratio_from: 0.5\n"
                                   "  ratio_to: 1.3\n  ratio_n: 81\n");
  if (!s) return;
  cJSON *x = item(s, "fig34_ratio"), *y = item(s, "fig34_theta2");
  CHECK(cJSON_GetArraySize(x) == 81 && cJSON_GetArraySize(y) == 81,
        "fig34 arrays missing");
  double ymin = INFINITY, xmin = NAN, y0 = NAN;
  for (int i = 0; i < cJSON_GetArraySize(x); i++) {
    const double xv = cJSON_GetArrayItem(x, i)->valuedouble;
    const double yv = cJSON_GetArrayItem(y, i)->valuedouble;
    if (i == 0) y0 = yv;
    if (yv < ymin) ymin = yv, xmin = xv;
  }
  /* the dip: an antiresonance of the coning response where Omega meets the
   * fixed-base bending frequency; grid step 1% of the ratio */
  CHECK_ABS(xmin, 1.0, 0.03);
  CHECK(ymin < 0.2 * y0, "coning at the dip %g vs %g at 0.5", ymin, y0);
  coning_summary_free(s);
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
  test_unbalance_rigid();
  test_unbalance_history();
  test_tilt_rigid();
  test_jets();
  test_jet_cone_rigid();
  test_fig4_dip();
  coning_units_free(U);
  return check_report("flex_response");
}
