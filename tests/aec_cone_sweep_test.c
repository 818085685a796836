/* tests/aec_cone_sweep_test.c -- the AE-C coning rate by simulation
 * (src/analysis/aec/aec_sim.c, cone_sweep.c, seed 000 Fig. 7): the rate
 * estimator against eigenvalues, theta_T/theta_E against the theory and
 * against long runs, thread invariance, the (c, rho-bar) root search, robustness to the
 * starting interface state, and the analysis's input checks. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cjson/cJSON.h>

#include "check.h"
#include "coning/aec_theory.h"
#include "coning/coning.h"
#include "coning/aec_sim.h"
#include "coning/sweep.h"

#define DEG (3.14159265358979323846 / 180.0)

static coning_aec_params base(double c, double rho_bar)
{
  coning_aec_params p0, p;
  coning_err e;
  if (coning_aec_table1(&p0, &e) ||
      coning_aec_sim_with_cr(&p0, c, rho_bar, &p, &e)) {
    fprintf(stderr, "setup: %s\n", e.msg);
    exit(1); /* a test program: nothing can be checked without the case */
  }
  return p;
}

/* Eigenvalue of the linear system nearest the coning mode, from the model's
 * own right-hand side: for a linear interface (and the motor loop off) the
 * RHS is linear in y, so central differences give its matrix to rounding. */
static int coning_eigenvalue(coning_aec_params *p, double *re, double *im)
{
  enum { N = CONING_AEC_NSTATE };
  double A[N * N], y[N] = {0}, f1[N], f2[N], wr[N], wi[N];
  coning_err e;
  for (int j = 0; j < N; j++) {
    const double h = 1e-6;
    y[j] = h;
    coning_model_aec_bearing.rhs(0, y, f1, p, NULL); /* linear: no spline */
    y[j] = -h;
    coning_model_aec_bearing.rhs(0, y, f2, p, NULL);
    y[j] = 0;
    for (int i = 0; i < N; i++)
      A[i * N + j] = (f1[i] - f2[i]) / (2 * h);
  }
  if (coning_eig(N, A, wr, wi, NULL, &e)) return 1;
  /* the coning mode: the oscillatory pair with the frequency nearest the
   * rigid precession lambda (the interface mode is far faster) */
  double best = INFINITY;
  for (int i = 0; i < N; i++)
    if (wi[i] > 0 && fabs(wi[i] - p->lambda_rigid) < best)
      best = fabs(wi[i] - p->lambda_rigid), *re = wr[i], *im = wi[i];
  return !isfinite(best);
}

static void test_estimator(void)
{
  coning_aec_sim_opts o;
  coning_aec_sim_opts_default(&o);
  coning_aec_sim_point pt;
  coning_err e;
  coning_err_clear(&e);

  /* 1. rigid spacecraft with the ring damper: the rate is the damped
   * eigenvalue delta_r of aec.h (12.5 min, the Table 1 reading). The fit
   * over whole cycles removes the 2x ripple of I11 != I22; what remains is
   * the rate's drift over 9 cycles from nonlinearity in cone (none: the
   * equations are linear), so 1e-3 is generous. */
  coning_aec_params p = base(0, 0);
  p.rigid = 1;
  CHECK_OK(coning_aec_derive(&p, &e), &e);
  CHECK_OK(coning_aec_sim_rate(&p, 0.3 * DEG, &o, &pt, &e), &e);
  CHECK_REL(pt.rate, p.delta_r, 1e-3);
  /* the period: the damped mode's frequency (the damper's fluid inertia
   * lowers it below lambda_rigid) */
  double dr, fr;
  CHECK_OK(coning_aec_rigid_eig(&p, &dr, &fr, &e), &e);
  CHECK_REL(pt.period, 2 * 3.14159265358979 / fr, 2e-3);

  /* 2. flexible linear interface with viscous and Coulomb friction, damper
   * off: the rate equals Re of the coning eigenvalue of the full linear
   * system (a second, independent method). The interface mode's start-up
   * transient decays at c/(2 A-bar) ~ 4/s, gone after the 3 settle
   * cycles; 2e-3 covers the fit's sampling (dt_out 0.1 s). */
  p = base(10.0, 0.05);
  p.stiffness = CONING_AEC_LINEAR;
  p.k1 = 2000.0; /* N m/rad: interface mode ~ 26 rad/s */
  p.damper = 0;
  CHECK_OK(coning_aec_derive(&p, &e), &e);
  double re = NAN, im = NAN;
  CHECK(coning_eigenvalue(&p, &re, &im) == 0, "eigenvalues");
  CHECK_OK(coning_aec_sim_rate(&p, 0.3 * DEG, &o, &pt, &e), &e);
  CHECK(re > 0, "Coulomb friction destabilises the linear interface: %g", re);
  CHECK_REL(pt.rate, re, 2e-3);
  CHECK_REL(2 * 3.14159265358979 / pt.period, im, 2e-3);
  /* the same with the damper on: it adds its own mode, still linear */
  p.damper = 1;
  CHECK_OK(coning_aec_derive(&p, &e), &e);
  CHECK(coning_eigenvalue(&p, &re, &im) == 0, "eigenvalues (damper)");
  CHECK_OK(coning_aec_sim_rate(&p, 0.3 * DEG, &o, &pt, &e), &e);
  CHECK_REL(pt.rate, re, 2e-3);

  /* 3. bad input */
  int rc = coning_aec_sim_rate(&p, -1.0, &o, &pt, &e);
  CHECK(rc == CONING_EINPUT && isnan(pt.rate), "negative cone accepted");
}

static void test_thresholds(void)
{
  /* the theory's fit to 0.05/0.75 deg (interface_theory, Eqs. 17-18) */
  coning_aec_params p = base(20.5, 0.0379);
  coning_aec_sim_opts o;
  coning_aec_sim_opts_default(&o);
  coning_err e;
  coning_err_clear(&e);
  coning_aec_sim_result r1, r2;
  double th[24];
  coning_aec_sim_point p1[24], p2[24];
  CHECK_OK(coning_aec_sim_thresholds(&p, 0.02 * DEG, 5 * DEG, 24, &o, 1, &r1,
                                     th, p1, &e),
           &e);
  CHECK_OK(coning_aec_sim_thresholds(&p, 0.02 * DEG, 5 * DEG, 24, &o, 2, &r2,
                                     NULL, p2, &e),
           &e);
  /* each case independent of the thread running it: bit-identical */
  CHECK(r1.theta_T == r2.theta_T && r1.theta_E == r2.theta_E &&
            memcmp(p1, p2, sizeof p1) == 0,
        "1 and 2 threads differ");
  /* regression values (docs/aec-cone-sweep.md): platform 0.0912 / 0.887
   * deg; tolerance 5e-3 covers rtol_theta and platform/compiler rounding */
  CHECK_REL(r1.theta_T, 0.0912 * DEG, 5e-3);
  CHECK_REL(r1.theta_E, 0.887 * DEG, 5e-3);
  CHECK(r1.theta_T_rotor < r1.theta_T && r1.theta_E_rotor < r1.theta_E,
        "the rotor axis cones less than the platform (deflection adds)");
  /* Fig. 7's shape: decay below theta_T, growth between, decay above
   * theta_E approaching the rigid rate at large cone angles (the last
   * point, 5 deg, within 40 % of delta_r and still converging) */
  CHECK(p1[0].rate < 0 && p1[23].rate < 0 && r1.rate_max > 0, "shape");
  CHECK(p1[23].rate < 0.4 * p.delta_r && p1[23].rate > 1.0 * p.delta_r,
        "large-cone rate %g vs delta_r %g", p1[23].rate, p.delta_r);

  /* second method: long runs. From 3 theta_E down and from just above
   * theta_T up, two hours each; they approach theta_E from both sides, so
   * the final cycle means bracket it. */
  coning_aec_sim_opts ol = o;
  ol.settle_cycles = 1200; /* ~2 h of cycles; the fit window at the end */
  ol.fit_cycles = 6;
  coning_aec_sim_point a, b;
  CHECK_OK(coning_aec_sim_rate(&p, 3 * r1.theta0_E, &ol, &a, &e), &e);
  CHECK_OK(coning_aec_sim_rate(&p, 1.2 * r1.theta0_T, &ol, &b, &e), &e);
  CHECK(a.cone_mid > r1.theta_E && b.cone_mid < r1.theta_E,
        "long runs end at %g and %g deg, theta_E %g deg", a.cone_mid / DEG,
        b.cone_mid / DEG, r1.theta_E / DEG);
  CHECK_REL(a.cone_mid, r1.theta_E, 0.03);
  CHECK_REL(b.cone_mid, r1.theta_E, 0.05);

  /* the approximate theory (issue 3a, Eq. 17) at this point gives
   * theta_T = 0.050 deg for the interface alone: the simulation without
   * the damper must cross zero there (rotor cone, Eq. 16's theta). The
   * theory averages I11, I22 (1.5 % apart) and takes M-tilde as a cycle
   * average; measured agreement 1.8 %, bar 4 %. */
  coning_aec_theory_result tr;
  CHECK_OK(coning_aec_theory_thresholds(&p, &tr, &e), &e);
  coning_aec_params q = p;
  q.damper = 0;
  CHECK_OK(coning_aec_derive(&q, &e), &e);
  double t0;
  coning_aec_sim_point at;
  CHECK_OK(coning_aec_sim_root(&q, 0, tr.theta_T, &o, &t0, &at, NULL, &e), &e);
  CHECK_REL(at.cone_mid_rotor, tr.theta_T, 0.04);
  /* with the damper, the growth onset is the theory's theta_1 (delta_s =
   * 0), within 15 % (measured 10 %); and the paper's "falls short in the
   * prediction of equilibrium cone angle": theory theta_E below the
   * simulation's by 5-25 % (measured 12.6 % on the rotor cone) */
  CHECK_REL(r1.theta_T_rotor, tr.theta_1, 0.15);
  CHECK(tr.theta_E < 0.95 * r1.theta_E_rotor &&
            tr.theta_E > 0.75 * r1.theta_E_rotor,
        "theory theta_E %g vs simulation %g deg", tr.theta_E / DEG,
        r1.theta_E_rotor / DEG);

  /* robustness: the starting interface state does not matter (000
   * Discussion): deflected and moving starts, rel. 1e-3 */
  coning_aec_params v = p;
  v.phi1_0 = 3e-4, v.dphi2_0 = 2e-3;
  coning_aec_sim_result rv;
  CHECK_OK(coning_aec_sim_thresholds(&v, 0.02 * DEG, 5 * DEG, 24, &o, 2, &rv,
                                     NULL, NULL, &e),
           &e);
  CHECK_REL(rv.theta_T, r1.theta_T, 1e-3);
  CHECK_REL(rv.theta_E, r1.theta_E, 1e-3);
}

static void test_fit(void)
{
  /* the root search for (c, rho-bar) giving theta_T = 0.05, theta_E = 0.75
   * deg by simulation, from the theory's solution: the thresholds at the
   * answer must be the targets to 2 rtol_theta (its stopping rule), and
   * the answer the documented one (c 11.87, rho-bar 0.03258) to 1 % */
  coning_aec_params p = base(0, 0);
  coning_aec_sim_opts o;
  coning_aec_sim_opts_default(&o);
  coning_err e;
  coning_err_clear(&e);
  double c, rb;
  coning_aec_sim_result r;
  CHECK_OK(coning_aec_sim_fit(&p, 0.05 * DEG, 0.75 * DEG, 20.5, 0.0379, &o, 2,
                              &c, &rb, &r, &e),
           &e);
  CHECK_REL(r.theta_T, 0.05 * DEG, 3e-4);
  CHECK_REL(r.theta_E, 0.75 * DEG, 3e-4);
  CHECK_REL(c, 11.87, 0.01);
  CHECK_REL(rb, 0.03258, 0.01);
  /* bad start */
  int rc = coning_aec_sim_fit(&p, 0.05 * DEG, 0.01 * DEG, 20, 0.04, &o, 2, &c,
                              &rb, &r, &e);
  CHECK(rc == CONING_EINPUT, "theta_E < theta_T accepted");
}

static void test_analysis_checks(void)
{
  coning_err e;
  coning_units *u = coning_units_alloc(&e);
  /* each message exact: place (file "cs", line:col of the key's value, or
   * of the run section for a default), key, what was expected, what came */
  static const char *const bad[][2] = {
      {"  cone_min: \"1 deg\"\n  cone_max: \"0.5 deg\"\n",
       "cs:20:13: run.cone_max: expected a cone angle above run.cone_min (1 "
       "deg), got 0.5 deg"},
      {"  target_theta_T: \"1 deg\"\n",
       "cs:19:3: run.target_theta_E: expected an equilibrium above "
       "run.target_theta_T (1 deg), got 0.75 deg"},
      {"  n_cones: 2\n",
       "cs:19:12: run.n_cones: expected a value in [3, 100000], got 2"},
      {"  anchor_lo: \"0.5 mrad\"\n  anchor_hi: \"0.2 mrad\"\n",
       "cs:20:14: run.anchor_hi: expected a deflection above run.anchor_lo "
       "(0.5 mrad), got 0.2 mrad"},
      {"  cone_max: \"90 deg\"\n",
       "cs:19:13: run.cone_max: expected a value in (0, 1] rad, got 1.5708 "
       "rad"},
  };
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    char text[2048];
    snprintf(text, sizeof text,
             "model: aec_bearing\nparameters:\n  m: 751.97\n  m_rotor: "
             "13.32\n  b: 0.442\n  b_rotor: 0.096\n  I11: 117.12\n  I22: "
             "118.88\n  I33: 136.63\n  A: 1.8\n  C: 3.59\n  beta: 1.75\n  "
             "gamma: 0.32\n  sigma0: 37.7\n  c: 20\n  rho_bar: 0.04\n"
             "analysis: cone_sweep\nrun:\n%s",
             bad[i][0]);
    coning_deck *d = NULL;
    coning_case c;
    coning_err_clear(&e);
    int rc = coning_deck_parse(&d, "cs", text, strlen(text), &e);
    if (!rc) rc = coning_case_setup(&c, d, u, &e);
    CHECK(rc == CONING_EINPUT && !strcmp(e.msg, bad[i][1]),
          "bad cone_sweep deck %zu: '%s'", i, e.msg);
    if (!rc) coning_case_release(&c);
    coning_deck_free(d);
  }
  coning_units_free(u);
}

/* ---- the analysis end to end (no files), as `coning run` runs it -------- */

#define AEC_DECK                                                               \
  "model: aec_bearing\nparameters:\n  m: 751.97\n  m_rotor: 13.32\n"           \
  "  b: 0.442\n  b_rotor: 0.096\n  I11: 117.12\n  I22: 118.88\n"               \
  "  I33: 136.63\n  A: 1.8\n  C: 3.59\n  beta: 1.75\n  gamma: 0.32\n"          \
  "  sigma0: 37.7\n  stiffness: cubic\n  k3: 1.0445e10\n"

static double result(coning_summary *s, const char *name)
{
  cJSON *r = cJSON_GetObjectItemCaseSensitive(coning_summary_results(s), name);
  cJSON *v = r ? cJSON_GetObjectItemCaseSensitive(r, "value") : NULL;
  return cJSON_IsNumber(v) ? v->valuedouble : NAN;
}

static coning_summary *run_analysis(coning_units *u, const char *text,
                                    coning_err *e)
{
  coning_deck *d = NULL;
  coning_case c;
  coning_summary *s = coning_summary_alloc();
  int rc = coning_deck_parse(&d, "cs", text, strlen(text), e);
  if (!rc) rc = coning_case_setup(&c, d, u, e);
  if (!rc) {
    coning_job job;
    memset(&job, 0, sizeof job);
    job.c = &c;
    job.summary = s;
    job.nthreads = 2;
    rc = coning_job_run(&job, e);
    coning_case_release(&c);
  }
  coning_deck_free(d);
  if (rc) {
    coning_summary_free(s);
    return NULL;
  }
  return s;
}

static void test_analysis_fit_robustness(void)
{
  coning_err e;
  coning_err_clear(&e);
  coning_units *u = coning_units_alloc(&e);
  /* fit (both methods, each at the other's point) and robustness at the
   * simulation's fit point: examples/aec/cone_sweep.yaml with a coarser
   * scan and no long runs */
  coning_summary *s = run_analysis(
      u,
      AEC_DECK "  c: 20.5\n  rho_bar: 0.0379\nanalysis: cone_sweep\nrun:\n"
               "  n_cones: 24\n  envelope: false\n  fit: true\n"
               "  robustness: true\n",
      &e);
  CHECK(s != NULL, "cone_sweep fit/robustness: %s", e.msg);
  if (s) {
    /* the simulation's root search hits the observed 0.05/0.75 deg (its
     * stopping rule: 2 rtol_theta in ln theta) */
    CHECK_REL(result(s, "fit_sim_theta_T"), 0.05, 3e-4);
    CHECK_REL(result(s, "fit_sim_theta_E"), 0.75, 3e-4);
    /* the theory's (c, rho-bar) must be its own solution: the theory at
     * the theory's point reproduces the targets (3a's tolerance 1e-4) */
    coning_aec_params q =
        base(result(s, "fit_theory_c"), result(s, "fit_theory_rho_bar"));
    coning_aec_theory_result tr;
    CHECK_OK(coning_aec_theory_thresholds(&q, &tr, &e), &e);
    CHECK_REL(tr.theta_T, 0.05 * DEG, 1e-3);
    CHECK_REL(tr.theta_E, 0.75 * DEG, 1e-3);
    /* cross-comparison, each method at the other's point. The paper: the
     * approximation "accurately predict[s] threshold cone angle, and ...
     * fall[s] short in the prediction of equilibrium cone angle". At the
     * simulation's point the theory's equilibrium is short of the
     * simulated one (rotor cone, Eq. 16's theta) by 5-25 % (measured
     * 12.5 %); at the theory's point the simulation's is beyond 0.75 deg. */
    const double tE = result(s, "theory_theta_E_at_sim_fit");
    const double sE = result(s, "fit_sim_theta_E_rotor");
    CHECK(tE < 0.95 * sE && tE > 0.75 * sE,
          "theory theta_E %g vs simulated %g deg at the simulation's point", tE,
          sE);
    CHECK(result(s, "sim_theta_E_rotor_at_theory_fit") > 0.75 * 1.05,
          "simulated theta_E at the theory's point %g deg",
          result(s, "sim_theta_E_rotor_at_theory_fit"));
    /* rho = rho-bar d_m/D in the published 0.06-0.078 needs d_m/D =
     * 0.06/rho-bar .. 0.078/rho-bar: arithmetic, but it pins the reported
     * numbers to the fitted rho-bar */
    CHECK_REL(result(s, "fit_dm_over_D_min") * result(s, "fit_sim_rho_bar"),
              0.06, 1e-12);
    CHECK_REL(result(s, "fit_dm_over_D_max") * result(s, "fit_sim_rho_bar"),
              0.078, 1e-12);
    /* robustness (000 Discussion of Results): starting interface
     * deflections and rates change theta_T, theta_E by < 1e-3 (measured
     * 3e-5: the start transient decays in the settle cycles); the motor
     * loop of Eqs. (9) by < 1 % (measured 0.05 % / 0.14 %: its transverse
     * torque T_M1 phi is kappa phi ~ 1 % of the Coulomb torque, Eq. 20) */
    const double T0 = result(s, "robust0_theta_T"),
                 E0 = result(s, "robust0_theta_E");
    CHECK_REL(T0, 0.05, 3e-4);
    for (int i = 1; i <= 3; i++) {
      char nt[32], ne[32];
      snprintf(nt, sizeof nt, "robust%d_theta_T", i);
      snprintf(ne, sizeof ne, "robust%d_theta_E", i);
      CHECK_REL(result(s, nt), T0, 1e-3);
      CHECK_REL(result(s, ne), E0, 1e-3);
    }
    CHECK_REL(result(s, "robust6_theta_T"), T0, 0.01);
    CHECK_REL(result(s, "robust6_theta_E"), E0, 0.01);
    CHECK(fabs(result(s, "robust6_theta_E") / E0 - 1) > 1e-6,
          "the motor loop changed nothing at all: is it on?");
    /* other M(phi) forms matched at 0.1/0.6 mrad: the essential behaviour
     * (threshold, growth band, equilibrium) survives */
    for (int i = 4; i <= 5; i++) {
      char nt[32], ne[32];
      snprintf(nt, sizeof nt, "robust%d_theta_T", i);
      snprintf(ne, sizeof ne, "robust%d_theta_E", i);
      CHECK(result(s, nt) > 0 && result(s, ne) > 2 * result(s, nt),
            "form %d: theta_T %g, theta_E %g deg", i, result(s, nt),
            result(s, ne));
    }
    coning_summary_free(s);
  }
  /* M(phi) forms matched to the cubic's torque at the deflections of the
   * equilibrium coning (0.21, 0.56 mrad): Eq. (16)-(18) fix theta_E by the
   * secant stiffness M(phi)/phi there, which the matched forms share, so
   * theta_E must stay within 2 % (measured < 1 %), whatever the form does
   * at small deflections. At the simulation's fit point. */
  s = run_analysis(u,
                   AEC_DECK
                   "  c: 11.8735\n  rho_bar: 0.0325842\nanalysis: cone_sweep\n"
                   "run:\n  n_cones: 24\n  envelope: false\n  theory: false\n"
                   "  robustness: true\n  anchor_lo: \"0.21 mrad\"\n"
                   "  anchor_hi: \"0.56 mrad\"\n",
                   &e);
  CHECK(s != NULL, "cone_sweep robustness (anchors): %s", e.msg);
  if (s) {
    const double E0 = result(s, "robust0_theta_E");
    CHECK_REL(E0, 0.75, 1e-3);
    CHECK_REL(result(s, "robust4_theta_E"), E0, 0.02);
    CHECK_REL(result(s, "robust5_theta_E"), E0, 0.02);
    coning_summary_free(s);
  }
  coning_units_free(u);
}

int main(void)
{
  coning_init();
  test_estimator();
  test_thresholds();
  test_fit();
  test_analysis_checks();
  test_analysis_fit_robustness();
  return check_report("aec_cone_sweep");
}
