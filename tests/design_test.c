/* tests/design_test.c -- the design analyses (src/run/design*.c) from
 * decks, against independent expectations:
 *   sensitivity: d tau/d kappa of seed 003's Eq. 19 (closed form) and d V/d
 *     (mu r3^2) of the roots of seed 002's cubic Eq. 22 (implicit
 *     differentiation), to 1e-6 relative;
 *   solve: the PAM slag mass for 10 deg at burnout against the pam_slag
 *     analysis's own root search (seed 003, Fig. 4 deck), the AE-C neutral
 *     viscosity by simulation in at most 12 runs with the coning rate zero
 *     there, a minimum of a closed form;
 *   statistics: a linear result of a normal parameter (mean and sd equal to
 *     those of the drawn values transformed; the truth within the CIs) and
 *     an exceedance probability known in closed form, the stop at a
 *     requested CI width at exactly the batch the plain sweep's values
 *     say;
 *   bad input: a path not in the deck, an unknown or text result, a target
 *     out of reach within the bounds, no convergence -- each code and
 *     message.
 * (CI coverage over many seeds: tests/stats_test.c, on the same code.) */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cjson/cJSON.h>
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_errno.h>

#include "check.h"
#include "coning/coning.h"
#include "coning/stats.h"

static coning_units *U;

/* Run deck text with no output directory; s receives the summary. */
static int run_text(const char *text, coning_summary **s, coning_err *e)
{
  coning_deck *d = NULL;
  *s = coning_summary_alloc();
  int rc = coning_deck_parse(&d, "design.yaml", text, strlen(text), e);
  coning_case c;
  memset(&c, 0, sizeof c);
  if (!rc) rc = coning_case_setup(&c, d, U, e);
  if (!rc) {
    coning_job job;
    memset(&job, 0, sizeof job);
    job.c = &c;
    job.summary = *s;
    job.nthreads = 2;
    rc = coning_job_run(&job, e);
  }
  coning_case_release(&c);
  coning_deck_free(d);
  return rc;
}

static double res(coning_summary *s, const char *name)
{
  const cJSON *it =
      cJSON_GetObjectItemCaseSensitive(coning_summary_results(s), name);
  const cJSON *v = it ? cJSON_GetObjectItemCaseSensitive(it, "value") : NULL;
  return cJSON_IsNumber(v) ? v->valuedouble : NAN;
}

static const double *arr(coning_summary *s, const char *name, size_t *n)
{
  static double buf[4096];
  const cJSON *a = cJSON_GetObjectItemCaseSensitive(coning_summary_results(s),
                                                    name),
              *it;
  if (cJSON_IsObject(a)) a = cJSON_GetObjectItemCaseSensitive(a, "value");
  *n = 0;
  cJSON_ArrayForEach(it, a) if (*n < 4096) buf[(*n)++] =
      cJSON_IsNumber(it) ? it->valuedouble : NAN;
  return buf;
}

#define MOMENTS                                                                \
  "model: coning_moments\n"                                                    \
  "parameters: { mu: 0.4, p: \"7.853981634 rad/s\", kappa: \"0.02 1/s^2\", "   \
  "sigma: 10 }\n"                                                              \
  "initial: { mode: fast, theta: \"0.1 deg\" }\n"

static void test_sensitivity(void)
{
  coning_err e;
  coning_summary *s;
  CHECK_OK(run_text(MOMENTS "analysis: sensitivity\n"
                            "sensitivity:\n"
                            "  analysis: derive\n"
                            "  parameters: [parameters.kappa, parameters.p]\n"
                            "  results: [tau1_eq19]\n",
                    &s, &e),
           &e);
  /* tau = (a - 2 sigma kappa/a)/kappa with a = mu p (Eq. 19, tau1 > 0
   * here): d tau/d kappa = -a/kappa^2, d tau/d p = mu (1/kappa + 2
   * sigma/a^2) */
  const double a = 0.4 * 7.853981634, k = 0.02, sg = 10;
  CHECK_REL(res(s, "d.tau1_eq19.parameters.kappa"), -a / (k * k), 1e-6);
  CHECK_REL(res(s, "d.tau1_eq19.parameters.p"),
            0.4 * (1 / k + 2 * sg / (a * a)), 1e-6);
  CHECK_REL(res(s, "elasticity.tau1_eq19.parameters.kappa"),
            -a / (k * k) * k / res(s, "value.tau1_eq19"), 1e-6);
  CHECK(res(s, "unchecked") == 0, "both steps agree");
  CHECK(res(s, "model_runs") == 9, "1 + 4 x 2 runs");
  coning_summary_free(s);

  CHECK_OK(run_text("model: flex_appendage_simplified\n"
                    "parameters:\n"
                    "  I: \"1800 slug ft^2\"\n  g: \"360 slug ft^2\"\n"
                    "  Omega: \"6.283185307179586 rad/s\"\n"
                    "  sigma0: \"12.57 rad/s\"\n"
                    "  mu_r3sq: \"1197.2052931399185 slug ft^2\"\n"
                    "analysis: sensitivity\n"
                    "sensitivity:\n"
                    "  analysis: derive\n"
                    "  parameters: [parameters.mu_r3sq]\n"
                    "  results: [V_coning, V_plus, V_minus, p, j]\n",
                    &s, &e),
           &e);
  /* F(V, j) = V^3 - p j V^2 - j V + p j = 0 (Eq. 22), j = I/(I - c):
   * dV/dc = -(dF/dj)(dj/dc)/(dF/dV) = (p V^2 + V - p) I/(I - c)^2 /
   * (3 V^2 - 2 p j V - j) */
  const double SLUG_FT2 = 1.3558179483314004;
  const double I = 1800 * SLUG_FT2, c = 1197.2052931399185 * SLUG_FT2;
  const double p = res(s, "value.p"), j = res(s, "value.j");
  CHECK_REL(j, I / (I - c), 1e-12);
  const char *nm[3] = {"V_coning", "V_plus", "V_minus"};
  for (int r = 0; r < 3; r++) {
    char b[100];
    snprintf(b, sizeof b, "value.%s", nm[r]);
    const double V = res(s, b);
    const double want = (p * V * V + V - p) * I / ((I - c) * (I - c)) /
                        (3 * V * V - 2 * p * j * V - j);
    snprintf(b, sizeof b, "d.%s.parameters.mu_r3sq", nm[r]);
    CHECK_REL(res(s, b), want, 1e-6);
  }
  coning_summary_free(s);
}

/* A field of a record as the parameter (the spinner's rotors[0].C): H0 =
 * |J w + h| with the rotor's h = C Omega along z and J11 w1 along x, so
 * dH0/dC = C Omega^2/H0; the dampers' masses add to the vehicle's inertia
 * (about 2e-4 of H0 here), hence 1e-3. */
static void test_record_field(void)
{
  coning_err e;
  coning_summary *s;
  CHECK_OK(
      run_text("model: spinner\n"
               "parameters:\n"
               "  mass: \"53.7 slug\"\n"
               "  J11: \"1800 slug ft^2\"\n  J22: \"1800 slug ft^2\"\n"
               "  J33: \"760 slug ft^2\"\n"
               "  rotors:\n"
               "    - {name: rotor, axis: [0, 0, 1], C: \"360 slug ft^2\", "
               "spin: \"60 rpm\"}\n"
               "initial: { w: [\"0.02 rad/s\", 0, 0] }\n"
               "analysis: sensitivity\n"
               "sensitivity:\n"
               "  analysis: derive\n"
               "  parameters: [\"parameters.rotors[0].C\"]\n"
               "  results: [H0]\n",
               &s, &e),
      &e);
  const double C = 360 * 1.3558179483314004, W = 2 * M_PI;
  const double H0 = res(s, "value.H0");
  CHECK_REL(res(s, "d.H0.parameters.rotors[0].C"), C * W * W / H0, 1e-3);
  coning_summary_free(s);
}

#define PAM                                                                    \
  "model: pam_slag\n"                                                          \
  "parameters:\n"                                                              \
  "  M0: \"3266 kg\"\n  Mdot: \"-23.6 kg/s\"\n  t_burn: \"85 s\"\n"            \
  "  k: \"0.914 m\"\n  mu: 0.4\n  jd_fraction: 0.4\n  roll: constant\n"        \
  "  T: \"57827 N\"\n  mdot: \"0.0267 kg/s\"\n  r: \"0.457 m\"\n"              \
  "initial: { theta: \"0.5 deg\", p: \"300 deg/s\" }\n"

static void test_solve(void)
{
  coning_err e;
  coning_summary *s, *t;
  /* the pam_slag analysis's own search (Fig. 4 deck, 40 %) */
  CHECK_OK(run_text(PAM "analysis: pam_slag\n"
                        "run: { fractions: [0.4], theta_target: \"10 deg\", "
                        "dt_out: \"0.1 s\", plots: false }\n",
                    &t, &e),
           &e);
  const double m_own = res(t, "slag_mass_jd40");
  CHECK(m_own > 0.9 && m_own < 1.1, "slag mass %g kg (Fig. 4: ~1 kg)", m_own);
  coning_summary_free(t);
  CHECK_OK(run_text(PAM "analysis: solve\n"
                        "solve:\n"
                        "  analysis: pam_slag\n"
                        "  run: { fractions: [0.4], dt_out: \"0.1 s\", "
                        "plots: false }\n"
                        "  vary: { parameters.mdot: { min: 0, max: 0.05 } }\n"
                        "  target: { theta_end_jd40: \"10 deg\" }\n"
                        "  xtol: 1e-9\n",
                    &s, &e),
           &e);
  /* both Brent on the same integrations: theirs stops at a bracket of
   * relative width 10 rtol = 1e-9, ours at xtol = 1e-9 */
  CHECK_REL(res(s, "parameters.mdot") * 85.0, m_own, 3e-9);
  CHECK_ABS(res(s, "result.theta_end_jd40"), 10.0, 1e-7);
  CHECK(res(s, "converged") == 1, "converged");
  coning_summary_free(s);

  /* the speed item: one parameter on an AE-C simulation in <= 12 runs */
  CHECK_OK(run_text("model: aec_bearing\n"
                    "parameters:\n"
                    "  m: \"751.97 kg\"\n  m_rotor: \"13.32 kg\"\n"
                    "  b: \"44.2 cm\"\n  b_rotor: \"9.6 cm\"\n"
                    "  I11: \"117.12 kg m^2\"\n  I22: \"118.88 kg m^2\"\n"
                    "  I33: \"136.63 kg m^2\"\n  A: \"1.80 kg m^2\"\n"
                    "  C: \"3.59 kg m^2\"\n  beta: \"1.75 kg m^2\"\n"
                    "  gamma: \"0.32 N m s/rad\"\n  sigma0: \"37.70 rad/s\"\n"
                    "  k3: \"1.0445e10 N m/rad^3\"\n  c: \"20 N m s/rad\"\n"
                    "  rho_bar: 0.04\n"
                    "initial: { cone: \"0.3 deg\" }\n"
                    "analysis: solve\n"
                    "solve:\n"
                    "  analysis: simulate\n"
                    "  run: { t_end: \"120 s\", dt_out: \"0.05 s\", rtol: "
                    "1e-10, atol: 1e-12, plots: false }\n"
                    "  vary: { parameters.c: { min: 5, max: 40, scale: log } "
                    "}\n"
                    "  target: { coning_rate_end: 0 }\n"
                    "  xtol: 1e-4\n",
                    &s, &e),
           &e);
  CHECK(res(s, "model_runs") <= 12, "%g runs", res(s, "model_runs"));
  /* the rate at the root against its size at the bracket ends (1e-3,
   * 1e-4 1/s): zero to far below the rate fit's noise */
  CHECK_ABS(res(s, "result.coning_rate_end"), 0.0, 1e-9);
  CHECK(res(s, "parameters.c") > 5 && res(s, "parameters.c") < 40, "in bounds");
  coning_summary_free(s);

  /* minimum of tau1 over kappa: tau = a/kappa - 2 sigma/a decreases in
   * kappa, so the least within [0.01, 0.05] is at the upper bound */
  CHECK_OK(run_text(MOMENTS "analysis: solve\n"
                            "solve:\n"
                            "  analysis: derive\n"
                            "  vary: { parameters.kappa: { min: 0.01, max: "
                            "0.05 } }\n"
                            "  minimize: tau1_eq19\n"
                            "  xtol: 1e-6\n",
                    &s, &e),
           &e);
  CHECK_ABS(res(s, "parameters.kappa"), 0.05, 1e-9);
  coning_summary_free(s);
}

/* p ~ N(7.85, 0.5): mu_p = 0.4 p is normal N(3.14, 0.2) exactly. */
#define MC_SWEEP                                                               \
  "sweep:\n"                                                                   \
  "  analysis: derive\n"                                                       \
  "  random: { parameters.p: { dist: normal, mean: 7.85, sd: 0.5 } }\n"        \
  "  samples: 2000\n"                                                          \
  "  seed: 17\n"

static void test_statistics(void)
{
  coning_err e;
  coning_summary *s, *w;
  /* the plain sweep: its draws and results, for comparison */
  CHECK_OK(run_text(MOMENTS "analysis: sweep\n" MC_SWEEP "  results: [mu_p]\n",
                    &w, &e),
           &e);
  size_t n;
  const double *mp = arr(w, "case.mu_p", &n);
  double *y = malloc(n * sizeof *y);
  memcpy(y, mp, n * sizeof *y);
  CHECK(n == 2000, "2000 cases, got %zu", n);
  coning_summary_free(w);

  CHECK_OK(run_text(MOMENTS "analysis: statistics\n" MC_SWEEP "statistics:\n"
                            "  results: [mu_p]\n"
                            "  quantiles: [0.05, 0.5, 0.95]\n"
                            "  exceed: { mu_p: \"3.4 rad/s\" }\n",
                    &s, &e),
           &e);
  coning_ci m, sd, pe;
  coning_stats_mean_sd(y, n, 0.95, &m, &sd);
  size_t k = 0;
  for (size_t i = 0; i < n; i++)
    k += y[i] > 3.4;
  coning_stats_proportion(k, n, 0.95, CONING_CI_WILSON, &pe);
  /* the same values in the same order: bit for bit */
  CHECK(res(s, "mu_p.mean") == m.value, "mean %.17g vs %.17g",
        res(s, "mu_p.mean"), m.value);
  CHECK(res(s, "mu_p.sd") == sd.value, "sd");
  CHECK(res(s, "mu_p.P_exceed") == pe.value, "P exceed");
  /* against the truth: mean 0.4 * 7.85, sd 0.2; within 4 standard errors
   * (sd/sqrt(n) = 0.0045; sd's own 0.2/sqrt(2(n-1)) = 0.0032) */
  CHECK_ABS(res(s, "mu_p.mean"), 3.14, 4 * 0.2 / sqrt(2000.0));
  CHECK_ABS(res(s, "mu_p.sd"), 0.2, 4 * 0.2 / sqrt(2.0 * 1999));
  CHECK_ABS(res(s, "mu_p.q0.95"), 3.14 + 0.2 * gsl_cdf_ugaussian_Pinv(0.95),
            0.02);
  /* P(mu_p > 3.4) = Q((3.4 - 3.14)/0.2) = Q(1.3) = 0.0968, within 4 sd of
   * a proportion of 2000 (0.0066) */
  const double P = gsl_cdf_ugaussian_Q(1.3);
  CHECK_ABS(res(s, "mu_p.P_exceed"), P, 4 * sqrt(P * (1 - P) / 2000));
  CHECK(res(s, "mu_p.P_exceed_lo") < res(s, "mu_p.P_exceed") &&
            res(s, "mu_p.P_exceed") < res(s, "mu_p.P_exceed_hi"),
        "P inside its CI");
  CHECK(res(s, "ncases") == 2000 && res(s, "nfailed") == 0, "all cases");
  coning_summary_free(s);

  /* stop when the exceedance CI is 0.06 wide, checking every 50 cases:
   * the first batch boundary at which the Wilson interval of the sweep's
   * own first values is that narrow */
  CHECK_OK(run_text(MOMENTS "analysis: statistics\n" MC_SWEEP "statistics:\n"
                            "  results: [mu_p]\n"
                            "  exceed: { mu_p: \"3.4 rad/s\" }\n"
                            "  stop: { mu_p.exceed: 0.06 }\n"
                            "  batch: 50\n",
                    &s, &e),
           &e);
  size_t want = 0;
  for (size_t b = 50; b <= n && !want; b += 50) {
    size_t kk = 0;
    for (size_t i = 0; i < b; i++)
      kk += y[i] > 3.4;
    coning_ci c;
    coning_stats_proportion(kk, b, 0.95, CONING_CI_WILSON, &c);
    if (c.hi - c.lo <= 0.06) want = b;
  }
  CHECK(want > 0 && res(s, "ncases") == (double)want,
        "stopped after %g cases, want %zu", res(s, "ncases"), want);
  CHECK(res(s, "width_reached") == 1, "width reached");
  CHECK(res(s, "mu_p.P_exceed_hi") - res(s, "mu_p.P_exceed_lo") <= 0.06,
        "width");
  coning_summary_free(s);
  free(y);
}

/* The analysis end to end over many seeds: its mean and exceedance
 * intervals cover the truth at their level. R = 150 runs of 40 cases: a
 * coverage of 0.95 is seen with sd sqrt(0.95 0.05/150) = 0.018; we allow 4
 * sd. (The same code over 4000 seeds, tighter: tests/stats_test.c.) */
static void test_statistics_coverage(void)
{
  enum { RUNS = 150 };
  const double P = gsl_cdf_ugaussian_Q(1.3);
  int cm = 0, cp = 0, n = 0;
  for (int r = 0; r < RUNS; r++) {
    char text[2048];
    snprintf(text, sizeof text,
             MOMENTS "analysis: statistics\n"
                     "sweep:\n"
                     "  analysis: derive\n"
                     "  random: { parameters.p: { dist: normal, mean: 7.85, "
                     "sd: 0.5 } }\n"
                     "  samples: 40\n"
                     "  seed: %d\n"
                     "statistics:\n"
                     "  results: [mu_p]\n"
                     "  exceed: { mu_p: 3.4 }\n",
             1000 + r);
    coning_err e;
    coning_summary *s;
    if (run_text(text, &s, &e) == CONING_OK) {
      n++;
      cm += res(s, "mu_p.mean_lo") <= 3.14 && 3.14 <= res(s, "mu_p.mean_hi");
      cp += res(s, "mu_p.P_exceed_lo") <= P && P <= res(s, "mu_p.P_exceed_hi");
    }
    coning_summary_free(s);
  }
  CHECK(n == RUNS, "%d of %d runs", n, RUNS);
  const double tol = 4 * sqrt(0.95 * 0.05 / RUNS);
  CHECK_ABS((double)cm / RUNS, 0.95, tol);
  /* Wilson at n = 40, p = 0.097: its coverage there is 0.94-0.96 */
  CHECK_ABS((double)cp / RUNS, 0.95, 0.01 + tol);
}

static void expect_fail(const char *text, int code, const char *what,
                        const char *what2)
{
  coning_err e;
  coning_err_clear(&e);
  coning_summary *s;
  int rc = run_text(text, &s, &e);
  CHECK(rc == code && strstr(e.msg, what) && (!what2 || strstr(e.msg, what2)),
        "want code %d with '%s': got %d: %s", code, what, rc, e.msg);
  coning_summary_free(s);
}

static void test_errors(void)
{
  /* a path not in the model: file:line:col and the nearest name */
  expect_fail(MOMENTS "analysis: sensitivity\n"
                      "sensitivity:\n"
                      "  analysis: derive\n"
                      "  parameters: [parameters.kapa]\n"
                      "  results: [tau1_eq19]\n",
              CONING_EINPUT, "design.yaml:7:16: parameters.kapa",
              "did you mean \"kappa\"");
  /* a result the case does not report */
  expect_fail(MOMENTS "analysis: solve\n"
                      "solve:\n"
                      "  analysis: derive\n"
                      "  vary: { parameters.kappa: { min: 0.01, max: 0.05 } "
                      "}\n"
                      "  target: { tau_nope: 100 }\n",
              CONING_EINPUT, "tau_nope: analysis derive has no such result",
              "tau1_eq19");
  /* out of reach: tau in [0.01, 0.05] is 60 .. 310 s */
  expect_fail(MOMENTS "analysis: solve\n"
                      "solve:\n"
                      "  analysis: derive\n"
                      "  vary: { parameters.kappa: { min: 0.01, max: 0.05 } "
                      "}\n"
                      "  target: { tau1_eq19: \"2 h\" }\n",
              CONING_EINPUT, "does not reach its target 2 h", "widen");
  /* a text result named as target (despin's outcome) */
  expect_fail("model: despin_exact\n"
              "parameters: { A: \"300 slug ft^2\", B: \"250 slug ft^2\", C: "
              "\"275 slug ft^2\", B1: \"50 slug ft^2\", P: \"19.125 slug "
              "ft^2\", H: \"1800 slug ft^2/s\", torque: constant, T_alpha: "
              "\"-4 ft-lb\" }\n"
              "initial: { start: angles, theta0: \"2 deg\", Omega0: \"-0.8 "
              "rad/s\" }\n"
              "analysis: solve\n"
              "solve:\n"
              "  analysis: despin\n"
              "  run: { mode: run, t_end: \"5 s\", t_win: \"1 s\", dt_out: "
              "\"0.05 s\", plots: "
              "false }\n"
              "  vary: { parameters.T_alpha: { min: \"-5 ft-lb\", max: \"-3 "
              "ft-lb\" } }\n"
              "  target: { outcome: 1 }\n",
              CONING_EINPUT,
              "outcome: analysis despin reports this result as "
              "text",
              NULL);
  /* no convergence: two Brent iterations are not enough (exit 3) */
  expect_fail(MOMENTS "analysis: solve\n"
                      "solve:\n"
                      "  analysis: derive\n"
                      "  vary: { parameters.kappa: { min: 0.01, max: 0.05 } "
                      "}\n"
                      "  target: { tau1_eq19: 100 }\n"
                      "  xtol: 1e-12\n"
                      "  max_iter: 2\n",
              CONING_ENUMERIC, "did not converge in 2 iterations", NULL);
  /* the deck: as many targets as unknowns; stop statistic names */
  expect_fail(MOMENTS "analysis: solve\n"
                      "solve:\n"
                      "  vary: { parameters.kappa: { min: 0.01, max: 0.05 }, "
                      "parameters.sigma: { min: 1, max: 20 } }\n"
                      "  target: { tau1_eq19: 100 }\n",
              CONING_EINPUT, "1 targets for 2 unknowns", NULL);
  expect_fail(MOMENTS "analysis: statistics\n" MC_SWEEP "statistics:\n"
                      "  results: [mu_p]\n"
                      "  stop: { mu_p.median: 0.1 }\n",
              CONING_EINPUT, "statistics.stop.mu_p.median",
              "expected the "
              "statistic");
  expect_fail(MOMENTS "analysis: solve\n"
                      "solve:\n"
                      "  vary: { parameters.kappa: { min: 0.05, max: 0.01 } "
                      "}\n"
                      "  target: { tau1_eq19: 100 }\n",
              CONING_EINPUT, "expected max > min", NULL);
}

int main(void)
{
  coning_init();
  coning_err e;
  U = coning_units_alloc(&e);
  if (!U) {
    fprintf(stderr, "units: %s\n", e.msg);
    return 1;
  }
  test_sensitivity();
  test_record_field();
  test_solve();
  test_statistics();
  test_statistics_coverage();
  test_errors();
  coning_units_free(U);
  return check_report("design_test");
}
