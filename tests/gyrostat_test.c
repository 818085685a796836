/* tests/gyrostat_test.c -- the rigid gyrostat against analytic results. */
#include <math.h>
#include <gsl/gsl_sf_elljac.h>
#include "check.h"
#include "util.h"
#include "coning/gyrostat.h"

/* Torque-free asymmetric body (no rotors) against the Jacobi elliptic
 * solution (Landau & Lifshitz, Mechanics, section 37): for I1 < I2 < I3 and
 * H^2 > 2 E I2, with w(0) = (a, 0, c),
 *   w1 = a cn(tau), w2 = b sn(tau), w3 = c dn(tau),
 *   tau = t sqrt((I3 - I2)(H^2 - 2E I1)/(I1 I2 I3)),
 *   m = k^2 = (I2 - I1)(2E I3 - H^2)/((I3 - I2)(H^2 - 2E I1)),
 *   b = sqrt((2E I3 - H^2)/(I2 (I3 - I2))).
 * The sign of w2 follows from I2 w2' = (I3 - I1) w3 w1 > 0 at t = 0. */
static void test_elliptic(void)
{
  static const char *deck = "model: gyrostat\n"
                            "parameters: {J11: 2.385, J22: 3.17, J33: 4.21}\n"
                            "initial: {w: [0.3, 0, 1.1]}\n";
  tcase t;
  CHECK(tcase_open(&t, deck) == 0, "deck: %s", t.err.msg);
  const double I1 = 2.385, I2 = 3.17, I3 = 4.21, a = 0.3, c = 1.1;
  const double E2 = I1 * a * a + I3 * c * c; /* 2E */
  const double H2 = I1 * I1 * a * a + I3 * I3 * c * c;
  const double rate = sqrt((I3 - I2) * (H2 - E2 * I1) / (I1 * I2 * I3));
  const double m = (I2 - I1) * (E2 * I3 - H2) / ((I3 - I2) * (H2 - E2 * I1));
  const double b = sqrt((E2 * I3 - H2) / (I2 * (I3 - I2)));
  coning_integ_opts o;
  coning_integ_opts_default(&o);
  o.rtol = 1e-12, o.atol = 1e-14, o.t_end = 200.0, o.dt_out = 0.37;
  tseries s;
  CHECK_OK(tcase_integrate(&t, &o, &s, NULL, NULL), &t.err);
  double worst = 0;
  for (size_t i = 0; i < s.n; i++) {
    double sn, cn, dn, *r = s.v + i * s.w;
    gsl_sf_elljac_e(rate * r[0], m, &sn, &cn, &dn);
    worst = fmax(worst, fabs(r[1] - a * cn));
    worst = fmax(worst, fabs(r[2] - b * sn));
    worst = fmax(worst, fabs(r[3] - c * dn));
  }
  /* rtol 1e-12 over ~70 periods: global error ~1e-10 of |w| ~ 1 rad/s */
  CHECK(worst < 1e-8, "elliptic solution: worst |w - w_exact| = %.3g rad/s",
        worst);
  free(s.v);
  tcase_close(&t);
}

/* |H| and T conserved with no torques, two rotors on skewed axes, 1 hour.
 * Bar 1e-10 is the foundation issue's; rk8pd at rtol 1e-12 drifted ~1e-12
 * when this test was written. */
static void test_invariants(void)
{
  static const char *deck =
      "model: gyrostat\n"
      "parameters:\n"
      "  J11: 122.7\n  J22: 124.5\n  J33: 140.2\n  J12: 0.83\n  J13: -0.41\n"
      "  rotor_axes: [0, 0, 1, 0.6, 0, 0.8]\n"
      "  rotor_C: [3.59, 0.21]\n"
      "initial:\n  w: [0.011, -0.007, 0.031]\n  rotor_spin: [37.7, 12.5]\n";
  tcase t;
  CHECK(tcase_open(&t, deck) == 0, "deck: %s", t.err.msg);
  coning_integ_opts o;
  coning_integ_opts_default(&o);
  o.rtol = 1e-12, o.atol = 1e-15, o.t_end = 3600.0, o.dt_out = 10.0;
  tseries s;
  coning_integ_stats st;
  CHECK_OK(tcase_integrate(&t, &o, &s, NULL, &st), &t.err);
  size_t cH = tcol(t.c.model, "H"), cT = tcol(t.c.model, "T");
  double dH = 0, dT = 0, H0 = s.v[cH], T0 = s.v[cT];
  for (size_t i = 0; i < s.n; i++) {
    dH = fmax(dH, fabs(s.v[i * s.w + cH] - H0) / H0);
    dT = fmax(dT, fabs(s.v[i * s.w + cT] - T0) / T0);
  }
  CHECK(dH < 1e-10, "|H| drift %.3g over 1 h", dH);
  CHECK(dT < 1e-10, "energy drift %.3g over 1 h", dT);
  CHECK_ABS(s.v[(s.n - 1) * s.w], 3600.0, 1e-9);
  /* the quaternion stays a unit quaternion to integration accuracy */
  double *r = s.v + (s.n - 1) * s.w;
  size_t cq = tcol(t.c.model, "q0");
  double qn = sqrt(r[cq] * r[cq] + r[cq + 1] * r[cq + 1] +
                   r[cq + 2] * r[cq + 2] + r[cq + 3] * r[cq + 3]);
  CHECK_ABS(qn, 1.0, 1e-9);
  free(s.v);
  tcase_close(&t);
}

/* Small-coning nutation frequency of a dual-spin gyrostat (despun body,
 * w3 = 0, rotor momentum h along z): body-frame nutation frequency
 * lambda = sqrt((H3 - Ja w3)(H3 - Jb w3)/(Ja Jb)) (Hughes, ch. 9). At a
 * transverse rate of 1e-5 rad/s the amplitude correction is ~1e-10. */
static void test_nutation(void)
{
  static const char *deck =
      "model: gyrostat\n"
      "parameters:\n"
      "  J11: 117.12\n  J22: 118.88\n  J33: 136.63\n"
      "  rotor_axes: [0, 0, 1]\n  rotor_C: [3.59]\n"
      "initial:\n  w: [1e-5, 0, 0.0123]\n  rotor_spin: [37.7]\n";
  tcase t;
  CHECK(tcase_open(&t, deck) == 0, "deck: %s", t.err.msg);
  const coning_gyro_params *p = t.c.p;
  const double h = 3.59 * (0.0123 + 37.7), w3 = 0.0123;
  const double H3 = (136.63 - 3.59) * w3 + h;
  const double lam =
      sqrt((H3 - 117.12 * w3) * (H3 - 118.88 * w3) / (117.12 * 118.88));
  CHECK_REL(p->nut, lam, 1e-14);
  coning_integ_opts o;
  coning_integ_opts_default(&o);
  o.rtol = 1e-12, o.atol = 1e-16, o.t_end = 200.0, o.dt_out = 0.01;
  tseries s;
  CHECK_OK(tcase_integrate(&t, &o, &s, NULL, NULL), &t.err);
  size_t n;
  double T = tperiod(&s, tcol(t.c.model, "w1"), &n);
  CHECK(n > 30, "only %zu crossings", n);
  /* zero crossings interpolated linearly at 0.01 s in a 5.5 s period:
   * timing error ~(dt w)^2/8 relative ~ 1e-5 per crossing, averaging down
   * over n crossings to well under 1e-6 */
  CHECK_REL(2 * M_PI / T, lam, 1e-6);
  free(s.v);
  tcase_close(&t);
}

/* The nutation frequency about any principal axis, and an unstable spin
 * reported as such (issue 9: the frequency was NaN unless e = z, and an
 * intermediate-axis spin reported its divergence rate as a "frequency").
 * Torque-free rigid body spinning at w about principal axis e with
 * transverse principal inertias Ja, Jb (Euler; Landau & Lifshitz sec. 37):
 * small deviations obey q'' = -w^2 (J - Ja)(J - Jb)/(Ja Jb) q, an
 * oscillation when J is the largest or smallest inertia, an exponential
 * divergence at rate w sqrt((J - Ja)(Jb - J)/(Ja Jb)) when it lies between. */
static void test_nutation_axes(void)
{
  static const struct {
    const char *deck;
    double J, Ja, Jb, w; /* spin inertia, transverse ones, rate */
    int col;             /* output column of a transverse rate */
  } cases[] = {
      /* major axis x of a diagonal body */
      {"model: gyrostat\nparameters: {J11: 4.21, J22: 3.17, J33: 2.385, "
       "cone_axis: [1, 0, 0]}\ninitial: {w: [1.1, 1e-6, 0]}\n",
       4.21, 3.17, 2.385, 1.1, 2},
      /* minor axis y */
      {"model: gyrostat\nparameters: {J11: 4.21, J22: 2.385, J33: 3.17, "
       "cone_axis: [0, 1, 0]}\ninitial: {w: [0, 0.7, 1e-6]}\n",
       2.385, 4.21, 3.17, 0.7, 1},
      /* a principal axis off the body axes: J12 = 0.6 turns the x-y pair
       * into (1, 1, 0)/sqrt 2 with 3.8 and (1, -1, 0)/sqrt 2 with 2.6 */
      {"model: gyrostat\nparameters: {J11: 3.2, J22: 3.2, J33: 2.1, J12: 0.6, "
       "cone_axis: [1, 1, 0]}\ninitial: {w: [0.9, 0.9, 1e-6]}\n",
       3.8, 2.6, 2.1, 0.9 * M_SQRT2, 3},
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    tcase t;
    CHECK(tcase_open(&t, cases[i].deck) == 0, "deck %zu: %s", i, t.err.msg);
    if (!t.c.p) continue;
    const coning_gyro_params *p = t.c.p;
    const double J = cases[i].J, Ja = cases[i].Ja, Jb = cases[i].Jb;
    const double lam = cases[i].w * sqrt((J - Ja) * (J - Jb) / (Ja * Jb));
    /* the 1e-6 rad/s transverse start changes w along e by ~1e-12 */
    CHECK_REL(p->nut, lam, 1e-10);
    CHECK(p->nut_growth == 0.0, "case %zu: growth %g for a stable spin", i,
          p->nut_growth);
    coning_integ_opts o;
    coning_integ_opts_default(&o);
    o.rtol = 1e-12, o.atol = 1e-16;
    o.t_end = 14 * 2 * M_PI / lam, o.dt_out = 2 * M_PI / lam / 2000;
    tseries s;
    CHECK_OK(tcase_integrate(&t, &o, &s, NULL, NULL), &t.err);
    size_t n;
    const double T = tperiod(&s, cases[i].col, &n);
    /* crossings of a body rate, as in test_nutation, at 2000 samples a
     * period: ~(2 pi/2000)^2/8 ~ 1e-6 each */
    CHECK(n > 10, "case %zu: only %zu crossings", i, n);
    CHECK_REL(2 * M_PI / T, lam, 1e-5);
    free(s.v);
    tcase_close(&t);
  }
  /* intermediate axis y: no frequency, the divergence rate instead */
  tcase t;
  CHECK(tcase_open(&t, "model: gyrostat\nparameters: {J11: 2.385, J22: 3.17, "
                       "J33: 4.21, cone_axis: [0, 1, 0]}\n"
                       "initial: {w: [1e-9, 1.3, 1e-9]}\n") == 0,
        "deck: %s", t.err.msg);
  if (t.c.p) {
    const coning_gyro_params *p = t.c.p;
    const double rate =
        1.3 * sqrt((3.17 - 2.385) * (4.21 - 3.17) / (2.385 * 4.21));
    CHECK(isnan(p->nut), "unstable spin: nutation_freq %g, want NaN", p->nut);
    CHECK_REL(p->nut_growth, rate, 1e-12);
    /* the simulated deviation grows as e^(rate t): |w1| over 4/rate s,
     * while it stays below 1e-4 of the spin (linear regime) */
    coning_integ_opts o;
    coning_integ_opts_default(&o);
    o.rtol = 1e-12, o.atol = 1e-20, o.t_end = 16.0 / rate, o.dt_out = 0.0;
    tseries s;
    CHECK_OK(tcase_integrate(&t, &o, &s, NULL, NULL), &t.err);
    double t1 = NAN, a1 = NAN, t2 = NAN, a2 = NAN;
    for (size_t k = 0; k < s.n; k++) {
      const double *r = s.v + k * s.w;
      const double a = hypot(r[1], r[3]); /* transverse |w| */
      if (r[0] <= 8.0 / rate) t1 = r[0], a1 = a;
      if (r[0] <= 12.0 / rate) t2 = r[0], a2 = a;
    }
    /* after 8 e-folds the decaying mode is gone and the transverse rate
     * keeps the growing eigenvector's shape; it is still < 2e-4 of the
     * spin, so the nonlinear terms are ~1e-8 of the linear ones */
    CHECK_REL(log(a2 / a1) / (t2 - t1), rate, 1e-4);
    free(s.v);
  }
  tcase_close(&t);
}

/* Bad inertias are rejected with the key named. */
static void test_errors(void)
{
  tcase t;
  CHECK(tcase_open(&t, "model: gyrostat\nparameters: {J11: 1, J22: 1, J33: "
                       "2.5}\ninitial: {w: [0, 0, 1]}\n") != 0,
        "triangle inequality accepted");
  CHECK(strstr(t.err.msg, "triangle inequality") != NULL, "msg: %s", t.err.msg);
  tcase_close(&t);
  CHECK(tcase_open(&t, "model: gyrostat\nparameters: {J11: 1, J22: 1, J33: "
                       "1.5, rotor_axes: [0,0,1], rotor_C: [1.6]}\ninitial: "
                       "{w: [0, 0, 1]}\n") != 0,
        "rotor bigger than body accepted");
  CHECK(strstr(t.err.msg, "rotor_C") != NULL, "msg: %s", t.err.msg);
  tcase_close(&t);
  CHECK(tcase_open(&t, "model: gyrostat\nparameters: {J11: -1, J22: 1, J33: "
                       "1}\ninitial: {w: [0, 0, 1]}\n") != 0,
        "negative inertia accepted");
  CHECK(strstr(t.err.msg, "test.yaml:2:") && strstr(t.err.msg, "J11"),
        "msg: %s", t.err.msg);
  tcase_close(&t);
  /* exact messages: the offending key (and so its line) is named */
  static const char *const bad[][2] = {
      /* a diagonal J names its largest element, here J22 */
      {"model: gyrostat\nparameters:\n  J11: 1.2\n  J22: 3.9\n  J33: 2.1\n"
       "initial: {w: [0, 0, 1]}\n",
       "test.yaml:4:8: parameters.J22: principal inertias 1.2, 2.1, 3.9 kg "
       "m^2 violate the triangle inequality (the largest must not exceed the "
       "sum of the other two)"},
      /* no spin, no rotor momentum, no torque: H = 0, cone undefined */
      {"model: gyrostat\nparameters: {J11: 2.385, J22: 3.17, J33: 4.21}\n"
       "initial:\n  w: [0, 0, 0]\n",
       "test.yaml:4:6: initial.w: expected a spinning body (non-zero angular "
       "momentum from w or rotor_spin); with w = 0, no rotor momentum and no "
       "external torque H = 0 and the cone angle about H is undefined"},
      /* one relative spin per rotor */
      {"model: gyrostat\nparameters: {J11: 2.385, J22: 3.17, J33: 4.21, "
       "rotor_axes: [0, 0, 1], rotor_C: [0.5]}\ninitial:\n  w: [0.3, 0, "
       "1.1]\n  rotor_spin: [20, 3]\n",
       "test.yaml:5:15: initial.rotor_spin: expected one entry per rotor (1, "
       "as in parameters.rotor_C), got 2"},
  };
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    CHECK(tcase_open(&t, bad[i][0]) != 0, "bad deck %zu accepted", i);
    CHECK(t.err.code == CONING_EINPUT && !strcmp(t.err.msg, bad[i][1]),
          "bad deck %zu: %s", i, t.err.msg);
    tcase_close(&t);
  }
  /* a body at rest whose rotor spins has H != 0: accepted */
  CHECK(tcase_open(&t, "model: gyrostat\nparameters: {J11: 2.385, J22: 3.17, "
                       "J33: 4.21, rotor_axes: [0, 0, 1], rotor_C: [0.5]}\n"
                       "initial:\n  w: [0, 0, 0]\n  rotor_spin: [20]\n") == 0,
        "rotor-only spin refused: %s", t.err.msg);
  tcase_close(&t);
}

int main(void)
{
  coning_init();
  test_elliptic();
  test_invariants();
  test_nutation();
  test_nutation_axes();
  test_errors();
  return check_report("gyrostat_test");
}
