/* tests/spinner_truth_test.c -- the spinner as nonlinear truth model for
 * the paper-specific models where it can represent their vehicle (issue
 * 10): AE-C's rigid platform + rotor + ring damper (aec_bearing with
 * rigid: true, seed 000 Eqs. 11a with phi = 0, 11b, 11c) and seed 002's
 * rigid dual-spin vehicle with its spring-mass damper and third-order
 * despin loop (flexible_dualspin with appendage: none, Eqs. 6, 8-13).
 * Both are linearised about the nominal spin; the spinner is exact. In the
 * small-angle limit the histories agree to the neglected second order;
 * the large-angle difference is measured and, with
 * CONING_TEST_VERBOSE=1, printed (docs/spinner.md reports it). */
#include "check.h"
#include "spinner_util.h"

static int verbose(void)
{
  return getenv("CONING_TEST_VERBOSE") != NULL;
}

static int integrate(const char *deck, double t_end, double dt, tcase *t,
                     tseries *s)
{
  if (tcase_open(t, deck)) {
    CHECK(0, "deck: %s\n%s", t->err.msg, deck);
    return -1;
  }
  coning_integ_opts o;
  coning_integ_opts_default(&o);
  o.rtol = 1e-11, o.atol = 1e-16, o.t_end = t_end, o.dt_out = dt;
  const int rc = tcase_integrate(t, &o, s, NULL, NULL);
  CHECK(rc == 0, "run: %s", t->err.msg);
  return rc;
}

/* AE-C at a cone cone0 (deg): max over 20 min of |cone_spinner -
 * cone_aec| / max cone_aec, and the two cones at the end. */
static double aec_diff(double cone0, double *c_s, double *c_a)
{
  char da[2048], ds[2048];
  snprintf(da, sizeof da,
           "model: aec_bearing\nparameters:\n  m: 751.97\n  m_rotor: 13.32\n"
           "  b: 0.442\n  b_rotor: 0.096\n  I11: 117.12\n  I22: 118.88\n  "
           "I33: 136.63\n  A: 1.80\n  C: 3.59\n  beta: 1.75\n  gamma: 0.32\n"
           "  sigma0: 37.70\n  k3: 1.0445e10\n  rigid: true\n"
           "initial: {cone: \"%.17g deg\"}\n",
           cone0);
  /* the system inertias of Table 1 (read as I-bar, docs/aec.md) with the
   * ring locked; rotor on b3 at sigma0, ring on b2; the platform despun
   * and the transverse momentum H3 tan(cone) along b1, as aec's init */
  const double H3 = 3.59 * 37.70;
  snprintf(ds, sizeof ds,
           "model: spinner\nparameters:\n  J11: 117.12\n  J22: 118.88\n  J33: "
           "136.63\n  rotors: [{axis: [0, 0, 1], C: 3.59, A: 1.80, spin: "
           "37.70}]\n  dampers: [{type: ring, axis: [0, 1, 0], beta: 1.75, "
           "gamma: 0.32}]\ninitial: {w: [%.17g, 0, 0]}\n",
           H3 * tan(cone0 * M_PI / 180) / 117.12);
  tcase ta, ts;
  tseries sa, ss;
  double worst = NAN;
  if (!integrate(da, 1200, 1.0, &ta, &sa) &&
      !integrate(ds, 1200, 1.0, &ts, &ss) && sa.n == ss.n) {
    const size_t ca = tcol(ta.c.model, "cone"), cs = tcol(ts.c.model, "cone");
    double mx = 0, d = 0;
    for (size_t i = 0; i < sa.n; i++) {
      mx = fmax(mx, SP_AT(sa, i, ca));
      d = fmax(d, fabs(SP_AT(ss, i, cs) - SP_AT(sa, i, ca)));
    }
    worst = d / mx;
    *c_s = SP_AT(ss, ss.n - 1, cs), *c_a = SP_AT(sa, sa.n - 1, ca);
  }
  free(sa.v), free(ss.v);
  tcase_close(&ta), tcase_close(&ts);
  return worst;
}

/* At 0.1 deg the models agree to the neglected terms, second order in the
 * cone (~(0.1 deg)^2 = 3e-6) and in the rotor-rate change the linear
 * model holds fixed: bar 1e-4 of the cone (measured 8.2e-7). The relative
 * difference grows as cone^2 (at 10 deg against 5 deg a ratio near 4,
 * measured 3.95; bar 3..5). */
static void test_aec(void)
{
  double cs, ca;
  const double d0 = aec_diff(0.1, &cs, &ca);
  CHECK(d0 < 1e-4, "AE-C at 0.1 deg: relative difference %.3g", d0);
  const double d5 = aec_diff(5.0, &cs, &ca);
  const double d10 = aec_diff(10.0, &cs, &ca);
  CHECK(d10 / d5 > 3 && d10 / d5 < 5,
        "AE-C: difference not second order (5 deg %.3g, 10 deg %.3g)", d5, d10);
  if (verbose()) {
    printf("AE-C rigid + ring, max |cone_spinner - cone_aec|/max cone over "
           "20 min: 0.1 deg %.3g\n",
           d0);
    const double cones[] = {5, 10, 20, 30};
    for (int i = 0; i < 4; i++) {
      const double d = aec_diff(cones[i], &cs, &ca);
      printf("  %4.0f deg: %.4f (cone at 20 min: spinner %.4f, aec %.4f deg)\n",
             cones[i], d, cs * 180 / M_PI, ca * 180 / M_PI);
    }
  }
}

/* Seed 002 Table 1 without the appendage: 53.7 slug, 1800/1800/760 slug
 * ft^2, rotor 360 slug ft^2 at 2 pi rad/s, spring-mass damper 0.1 slug at
 * 13.5 ft on the bearing axis moving along b1 (1.26 rad/s, zeta 0.1),
 * third-order despin law (Table 1 gains). Started with a transverse rate
 * w1 (rad/s): max |theta_spinner - theta_002| over 120 s relative to the
 * largest |theta| for the tilts theta1, theta2 (the spinner's attitude
 * angles 2 q_v, equal to seed 002's 1-2-3 set to first order), the
 * pointing error theta3 and the damper stroke xi. */
static void s002_diff(double w1, double d[4])
{
  static const char *common =
      "  K_c: \"1.5 ft lbf\"\n  omega_p: 2.5\n  delta_p: 0.35\n"
      "  omega_z: 0.14\n  delta_z: 1.06\n";
  char df[2048], ds[2048];
  snprintf(df, sizeof df,
           "model: flexible_dualspin\nparameters:\n  Mtot: \"53.7 slug\"\n  "
           "I11: \"1800 slug ft^2\"\n  I22: \"1800 slug ft^2\"\n  I33: \"760 "
           "slug ft^2\"\n  Gr: \"360 slug ft^2\"\n  Omega: %.17g\n  m_d: "
           "\"0.1 slug\"\n  omega_d: 1.26\n  zeta_d: 0.1\n  b_d: \"13.5 ft\"\n"
           "  appendage: none\n  control: third_order\n%s"
           "initial: {omega1: %.17g}\n",
           2 * M_PI, common, w1);
  snprintf(ds, sizeof ds,
           "model: spinner\nparameters:\n  mass: \"53.7 slug\"\n  J11: \"1800 "
           "slug ft^2\"\n  J22: \"1800 slug ft^2\"\n  J33: \"760 slug ft^2\"\n"
           "  rotors:\n    - {axis: [0, 0, 1], C: \"360 slug ft^2\", spin: "
           "%.17g, motor: {law: despin, control: third_order, K_c: \"1.5 ft "
           "lbf\", omega_p: 2.5, delta_p: 0.35, omega_z: 0.14, delta_z: "
           "1.06}}\n  dampers:\n    - {type: spring_mass, at: [0, 0, \"13.5 "
           "ft\"], axis: [1, 0, 0], mass: \"0.1 slug\", k: %.17g, c: %.17g}\n"
           "initial: {w: [%.17g, 0, 0]}\n",
           2 * M_PI, 0.1 * 14.59390293720636 * 1.26 * 1.26,
           2 * 0.1 * 0.1 * 14.59390293720636 * 1.26, w1);
  tcase tf, ts;
  tseries sf, ss;
  for (int k = 0; k < 4; k++)
    d[k] = NAN;
  if (!integrate(df, 120, 0.05, &tf, &sf) &&
      !integrate(ds, 120, 0.05, &ts, &ss) && sf.n == ss.n) {
    const coning_model *mf = tf.c.model, *ms = ts.c.model;
    const size_t f[4] = {tcol(mf, "theta1"), tcol(mf, "theta2"),
                         tcol(mf, "theta3"), tcol(mf, "xi")};
    const size_t q1 = tcol(ms, "q1"), x = tcol(ms, "damper1");
    double tilt = 0;
    for (int k = 0; k < 4; k++) {
      double mx = 0, dd = 0;
      for (size_t i = 0; i < sf.n; i++) {
        const double a = SP_AT(sf, i, f[k]);
        const double b = k < 3 ? 2 * SP_AT(ss, i, q1 + k) : SP_AT(ss, i, x);
        mx = fmax(mx, fabs(a));
        dd = fmax(dd, fabs(a - b));
      }
      if (k == 0) tilt = mx;
      /* theta3 is not excited at first order (it stays 0 in seed 002's
       * equations): its difference relative to the tilt */
      d[k] = dd / (k == 2 ? tilt : mx);
    }
  }
  free(sf.v), free(ss.v);
  tcase_close(&tf), tcase_close(&ts);
}

/* At w1 = 1e-4 rad/s (tilts ~1e-4 rad) the linear model's neglected terms
 * are ~1e-4 of the motion or less: bar 1e-3 (measured 3e-8 to 8e-8: the
 * second-order terms cancel in this axisymmetric vehicle, so the relative
 * difference grows as w1^2: 1e4 x at 100 x the rate, bar 3e3..3e4). */
static void test_seed002(void)
{
  double a[4], b[4];
  s002_diff(1e-4, a);
  static const char *const nm[4] = {"theta1", "theta2", "theta3", "xi"};
  for (int k = 0; k < 4; k++)
    CHECK(a[k] < 1e-3, "seed 002, w1 = 1e-4 rad/s: %s differs by %.3g", nm[k],
          a[k]);
  s002_diff(1e-2, b);
  CHECK(b[1] / a[1] > 3e3 && b[1] / a[1] < 3e4,
        "seed 002: difference not of third order (%.3g at 1e-4, %.3g at "
        "1e-2)",
        a[1], b[1]);
  if (verbose()) {
    const double w[] = {1e-4, 1e-3, 1e-2, 3e-2, 1e-1};
    for (int i = 0; i < 5; i++) {
      double d[4];
      s002_diff(w[i], d);
      /* the tilt of H: w1 I11 / (Gr Omega) */
      printf("seed 002 rigid + damper + despin loop, w1 = %g rad/s (cone ~ "
             "%.2f deg): max rel difference theta1 %.3g theta2 %.3g theta3 "
             "%.3g xi %.3g\n",
             w[i], atan(w[i] * 1800 / (360 * 2 * M_PI)) * 180 / M_PI, d[0],
             d[1], d[2], d[3]);
    }
  }
}

int main(void)
{
  coning_init();
  test_aec();
  test_seed002();
  return check_report("spinner_truth_test");
}
