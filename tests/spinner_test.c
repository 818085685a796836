/* tests/spinner_test.c -- the configurable spinner (src/models/spinner/):
 * the gyrostat's cases give the gyrostat's trajectories and its analytic
 * results; invariants without dissipation (E, |H|, inertial H to 1e-10
 * over 1 h with every element kind, equations.md 10); with dissipation |H|
 * kept, E non-increasing and the power balance (10.1) closed; the Jacobi
 * integral with gravity gradient (10.2); the major-axis rule by simulation
 * for every damper kind and the flip's end state (R1, R14); an
 * intermediate-axis spin held by a wheel above the critical momentum and
 * lost below it, a flip well below (R2); the Iorillo/Likins criterion with
 * dampers on the platform, the rotor or both (R4); the speed loop's closed
 * form. */
#include <gsl/gsl_sf_elljac.h>
#include "check.h"
#include "spinner_util.h"

static coning_integ_opts opts(double rtol, double t_end, double dt)
{
  coning_integ_opts o;
  coning_integ_opts_default(&o);
  o.rtol = rtol, o.atol = rtol * 1e-2, o.t_end = t_end, o.dt_out = dt;
  return o;
}

static int run(const char *deck, const coning_integ_opts *o, tcase *t,
               tseries *s)
{
  if (tcase_open(t, deck)) {
    CHECK(0, "deck: %s\n%s", t->err.msg, deck);
    return -1;
  }
  const int rc = tcase_integrate(t, o, s, NULL, NULL);
  CHECK(rc == 0, "run: %s", t->err.msg);
  return rc;
}

/* The gyrostat's test decks as spinner decks: the same trajectories.
 * Both integrate the same equations in different variables (absolute rotor
 * momenta there, relative rates here) at rtol 1e-12: the body rates agree
 * to the integrators' global error, ~1e-10 of |w| over these runs. */
static void test_gyrostat_equivalence(void)
{
  static const struct {
    const char *g, *s;
    double t_end, dt;
  } cases[] = {
      {"model: gyrostat\nparameters: {J11: 2.385, J22: 3.17, J33: 4.21}\n"
       "initial: {w: [0.3, 0, 1.1]}\n",
       "model: spinner\nparameters: {J11: 2.385, J22: 3.17, J33: 4.21}\n"
       "initial: {w: [0.3, 0, 1.1]}\n",
       200, 0.37},
      {"model: gyrostat\nparameters:\n  J11: 122.7\n  J22: 124.5\n  J33: "
       "140.2\n  J12: 0.83\n  J13: -0.41\n  rotor_axes: [0, 0, 1, 0.6, 0, "
       "0.8]\n  rotor_C: [3.59, 0.21]\n  rotor_torque: [0.01, -0.002]\n"
       "  torque: [0.003, 0, -0.001]\n"
       "initial:\n  w: [0.011, -0.007, 0.031]\n  rotor_spin: [37.7, 12.5]\n",
       "model: spinner\nparameters:\n  J11: 122.7\n  J22: 124.5\n  J33: "
       "140.2\n  J12: 0.83\n  J13: -0.41\n  rotors:\n    - {axis: [0, 0, 1], "
       "C: 3.59, spin: 37.7, motor: {law: constant, torque: 0.01}}\n    - "
       "{axis: [0.6, 0, 0.8], C: 0.21, spin: 12.5, motor: {law: constant, "
       "torque: -0.002}}\n  torques: [{type: constant, value: [0.003, 0, "
       "-0.001]}]\ninitial:\n  w: [0.011, -0.007, 0.031]\n",
       600, 1.0},
      {"model: gyrostat\nparameters:\n  J11: 117.12\n  J22: 118.88\n  J33: "
       "136.63\n  rotor_axes: [0, 0, 1]\n  rotor_C: [3.59]\ninitial:\n  w: "
       "[1e-3, 0, 0.0123]\n  rotor_spin: [37.7]\n",
       "model: spinner\nparameters:\n  J11: 117.12\n  J22: 118.88\n  J33: "
       "136.63\n  rotors: [{axis: [0, 0, 1], C: 3.59, spin: 37.7}]\n"
       "initial:\n  w: [1e-3, 0, 0.0123]\n",
       200, 0.01},
  };
  for (size_t i = 0; i < CONING_COUNT(cases); i++) {
    const coning_integ_opts o = opts(1e-12, cases[i].t_end, cases[i].dt);
    tcase tg, ts;
    tseries sg, ss;
    if (run(cases[i].g, &o, &tg, &sg) || run(cases[i].s, &o, &ts, &ss)) {
      tcase_close(&tg), tcase_close(&ts);
      continue;
    }
    CHECK(sg.n == ss.n, "case %zu: %zu and %zu samples", i, sg.n, ss.n);
    double worst = 0, scale = 0;
    for (size_t k = 0; k < sg.n && k < ss.n; k++)
      for (int c = 1; c <= 3; c++) {
        worst = fmax(worst, fabs(SP_AT(sg, k, c) - SP_AT(ss, k, c)));
        scale = fmax(scale, fabs(SP_AT(sg, k, c)));
      }
    CHECK(worst <= 1e-9 * scale,
          "case %zu: |w_spinner - w_gyrostat| %.3g of "
          "%.3g rad/s",
          i, worst, scale);
    /* |H| agrees too (the models' own outputs) */
    const size_t hg = tcol(tg.c.model, "H"), hs = tcol(ts.c.model, "H");
    CHECK_REL(SP_AT(ss, ss.n - 1, hs), SP_AT(sg, sg.n - 1, hg), 1e-10);
    free(sg.v), free(ss.v);
    tcase_close(&tg), tcase_close(&ts);
  }
}

/* The torque-free asymmetric body against the Jacobi elliptic solution
 * (gyrostat_test.c's case; Landau & Lifshitz sec. 37), on the spinner. */
static void test_elliptic(void)
{
  const double I1 = 2.385, I2 = 3.17, I3 = 4.21, a = 0.3, c = 1.1;
  const double E2 = I1 * a * a + I3 * c * c,
               H2 = I1 * I1 * a * a + I3 * I3 * c * c;
  const double rate = sqrt((I3 - I2) * (H2 - E2 * I1) / (I1 * I2 * I3));
  const double m = (I2 - I1) * (E2 * I3 - H2) / ((I3 - I2) * (H2 - E2 * I1));
  const double b = sqrt((E2 * I3 - H2) / (I2 * (I3 - I2)));
  const coning_integ_opts o = opts(1e-12, 200, 0.37);
  tcase t;
  tseries s;
  if (!run("model: spinner\nparameters: {J11: 2.385, J22: 3.17, J33: 4.21}\n"
           "initial: {w: [0.3, 0, 1.1]}\n",
           &o, &t, &s)) {
    double worst = 0;
    for (size_t i = 0; i < s.n; i++) {
      double sn, cn, dn;
      gsl_sf_elljac_e(rate * SP_AT(s, i, 0), m, &sn, &cn, &dn);
      worst = fmax(worst, fabs(SP_AT(s, i, 1) - a * cn));
      worst = fmax(worst, fabs(SP_AT(s, i, 2) - b * sn));
      worst = fmax(worst, fabs(SP_AT(s, i, 3) - c * dn));
    }
    /* as gyrostat_test.c: rtol 1e-12 over ~70 periods */
    CHECK(worst < 1e-8, "elliptic: worst |w - w_exact| = %.3g rad/s", worst);
    free(s.v);
  }
  tcase_close(&t);
}

/* A dual-spin vehicle carrying every element kind, both bodies: an
 * asymmetric, unbalanced rotor carrying a pendulum, a ring and a slug; a
 * second rotor with a spring-mass; on the platform a spring-mass, a ring,
 * a slug, a ball in a tube and a viscous wheel. `dmp` scales every damping
 * coefficient (0: conservative); `drive` adds motors and external
 * couples. */
static void vehicle_deck(char *deck, size_t len, double dmp, int drive,
                         double t_end)
{
  snprintf(
      deck, len,
      "model: spinner\nparameters:\n  mass: 63.0\n  J11: 30.0\n  J22: 34.0\n"
      "  J33: 40.0\n  J12: 0.8\n  J13: -0.5\n  J23: 0.3\n"
      "  rotors:\n"
      "    - {name: r1, axis: [0.1, 0.2, 1.0], at: [0.01, 0.0, 0.2], C: 0.8, "
      "A: 0.45, products: [0.02, 0.01, -0.03], mass: 5.0, spin: 6.0, angle: "
      "0.3, friction: %g%s}\n"
      "    - {name: r2, axis: [1.0, 0, 0.3], at: [0.0, 0.1, -0.1], C: 0.15, A: "
      "0.1, mass: 2.0, spin: 3.0, angle: 1.0%s}\n"
      "  dampers:\n"
      "    - {type: spring_mass, at: [0.5, 0.1, 0.3], axis: [0, 0.3, 1], mass: "
      "0.3, k: 40.0, c: %g, x0: 0.02, v0: 0.1}\n"
      "    - {type: pendulum, on: r1, hinge: [0.3, 0.0, 0.1], axis: [0, 0, 1], "
      "arm: [1, 0, 0], length: 0.2, mass: 0.2, k: 0.3, c: %g, theta0: 0.1, "
      "rate: 0.2}\n"
      "    - {type: ring, at: [0.2, 0.3, 0.0], axis: [0, 1, 0.2], beta: 0.3, "
      "A: "
      "0.15, gamma: %g, mass: 1.0, rate: 2.1}\n"
      "    - {type: ring, on: r1, at: [0.1, 0.1, 0.0], axis: [1, 0, 0], beta: "
      "0.05, A: 0.03, gamma: %g, mass: 0.4, rate: 1.9}\n"
      "    - {type: slug, on: r1, at: [0.2, -0.1, 0.1], mass: 3.0, J: 0.1, nu: "
      "%g, rate: [0.1, 0.0, 0.2]}\n"
      "    - {type: slug, at: [-0.2, -0.1, 0.1], mass: 2.0, J: 0.07, nu: %g}\n"
      "    - {type: spring_mass, on: r2, at: [0.1, 0.0, 0.05], axis: [1, 0, "
      "0], mass: 0.1, k: 30.0, c: %g, x0: -0.01}\n"
      "    - {type: ball_in_tube, center: [0, 0, 0.4], axis: [0, 0, 1], "
      "radius: "
      "0.3, mass: 0.15, c: %g, theta0: 0.2, rate: 0.5}\n"
      "%s"
      "initial:\n  w: [0.3, -0.2, 2.0]\n"
      "analysis: simulate\nrun: {t_end: %g}\n",
      0.02 * dmp, drive ? ", motor: {law: constant, torque: 0.05}" : "",
      drive ? ", motor: {law: speed, cmd: 3.0, kp: 0.5, ki: 0.2, k_lag: 0.3, "
              "tau_lag: 0.7}"
            : "",
      0.05 * dmp, 0.05 * dmp, 0.1 * dmp, 0.05 * dmp, 0.3 * dmp, 0.2 * dmp,
      0.2 * dmp, 0.05 * dmp,
      drive ? "  torques:\n    - {type: constant, frame: body, value: [0.01, "
              "-0.02, 0.005]}\n    - {type: constant, frame: inertial, value: "
              "[0.003, 0.01, -0.004]}\n    - {type: table, t: [0, 10, 30, "
              "50], x: [0, 0.01, -0.01, 0], y: [0, 0, 0.02, 0.01], z: [0.01, "
              "0, 0, 0.01]}\n"
            : "",
      t_end);
}

/* Without dissipation, motors or couples E, |H| and the inertial H are
 * constant (equations.md 10). Issue 10's bar: 1e-10 relative over 1 h;
 * at rtol 1e-12 the drift measured 1.2e-12 (E) and 8e-13 (|H|) when this
 * test was written (287 k steps). A ball in a full tube and eight dampers
 * on both bodies: every element's kinematics must be consistent. */
static void test_conservation(void)
{
  char deck[8192];
  vehicle_deck(deck, sizeof deck, 0.0, 0, 3600);
  const coning_integ_opts o = opts(1e-12, 3600, 10);
  tcase t;
  tseries s;
  if (!run(deck, &o, &t, &s)) {
    const coning_model *m = t.c.model;
    const size_t cE = tcol(m, "E"), cH = tcol(m, "H"), cN = tcol(m, "HN1");
    double dE = 0, dH = 0, dN = 0;
    const double E0 = SP_AT(s, 0, cE), H0 = SP_AT(s, 0, cH);
    for (size_t i = 0; i < s.n; i++) {
      dE = fmax(dE, fabs(SP_AT(s, i, cE) - E0) / E0);
      dH = fmax(dH, fabs(SP_AT(s, i, cH) - H0) / H0);
      for (int c = 0; c < 3; c++)
        dN = fmax(dN, fabs(SP_AT(s, i, cN + c) - SP_AT(s, 0, cN + c)) / H0);
    }
    CHECK(dE < 1e-10, "energy drift %.3g over 1 h", dE);
    CHECK(dH < 1e-10, "|H| drift %.3g over 1 h", dH);
    CHECK(dN < 1e-10, "inertial H drift %.3g over 1 h", dN);
    CHECK_ABS(SP_AT(s, s.n - 1, 0), 3600.0, 1e-9);
    free(s.v);
  }
  tcase_close(&t);
}

/* With dissipation in every element (and bearing friction): |H| constant
 * to the same bar, E non-increasing between samples (rounding allowance
 * 1e-12 E0), and the power balance (10.1) E - E0 + int D = 0 to 1e-10 E0 --
 * it fails if any element's force and dissipation disagree. Then with the
 * motors (constant, speed loop with its lag) and body, inertial and
 * tabulated couples: E - E0 + int D - int P_m - int P_x = 0 (measured
 * 4e-15 E0). */
static void test_dissipation(void)
{
  for (int drive = 0; drive < 2; drive++) {
    char deck[8192];
    vehicle_deck(deck, sizeof deck, 1.0, drive, 600);
    const coning_integ_opts o = opts(1e-12, 600, 0.5);
    tcase t;
    tseries s;
    if (run(deck, &o, &t, &s)) {
      tcase_close(&t);
      continue;
    }
    const coning_model *m = t.c.model;
    const size_t cE = tcol(m, "E"), cH = tcol(m, "H"), cB = tcol(m, "balance"),
                 cD = tcol(m, "E_diss");
    const double E0 = SP_AT(s, 0, cE), H0 = SP_AT(s, 0, cH);
    double dH = 0, rise = 0, bal = 0;
    for (size_t i = 0; i < s.n; i++) {
      dH = fmax(dH, fabs(SP_AT(s, i, cH) - H0) / H0);
      if (i) rise = fmax(rise, SP_AT(s, i, cE) - SP_AT(s, i - 1, cE));
      bal = fmax(bal, fabs(SP_AT(s, i, cB)) / E0);
    }
    CHECK(bal < 1e-10, "drive %d: power balance residual %.3g E0", drive, bal);
    CHECK(SP_AT(s, s.n - 1, cD) > 1e-3 * E0, "drive %d: nothing dissipated",
          drive);
    if (!drive) {
      CHECK(dH < 1e-10, "|H| drift %.3g with dampers", dH);
      CHECK(rise <= 1e-12 * E0, "energy rose by %.3g J between samples", rise);
      CHECK(SP_AT(s, s.n - 1, cE) < 0.9 * E0,
            "energy %.6g of %.6g J: hardly "
            "dissipated",
            SP_AT(s, s.n - 1, cE), E0);
    }
    free(s.v);
    tcase_close(&t);
  }
}

/* Gravity gradient of a circular orbit (orbit rate exaggerated to 0.05
 * rad/s so the field acts within the run): E and |H| change, the Jacobi
 * integral T + V + Vgg - w_o n.H_N does not (10.2; the prototype held it
 * to 1.7e-14 over 100 s; bar 1e-10). */
static void test_gravity_gradient(void)
{
  char deck[8192];
  vehicle_deck(deck, sizeof deck, 0.0, 0, 100);
  char *at = strstr(deck, "  dampers:");
  char tail[8192];
  snprintf(tail, sizeof tail, "%s", at);
  snprintf(at, sizeof deck - (size_t)(at - deck),
           "  torques: [{type: gravity_gradient, orbit_rate: 0.05, normal: "
           "[0.1, 0, 1], radial: [1, 0, -0.1]}]\n%s",
           tail);
  const coning_integ_opts o = opts(1e-12, 100, 0.5);
  tcase t;
  tseries s;
  if (!run(deck, &o, &t, &s)) {
    const coning_model *m = t.c.model;
    const size_t cJ = tcol(m, "jacobi"), cE = tcol(m, "E"), cH = tcol(m, "H");
    const double J0 = SP_AT(s, 0, cJ), E0 = SP_AT(s, 0, cE);
    double dJ = 0, dE = 0, dH = 0;
    for (size_t i = 0; i < s.n; i++) {
      dJ = fmax(dJ, fabs(SP_AT(s, i, cJ) - J0) / fabs(J0));
      dE = fmax(dE, fabs(SP_AT(s, i, cE) - E0) / E0);
      dH = fmax(dH, fabs(SP_AT(s, i, cH) / SP_AT(s, 0, cH) - 1));
    }
    CHECK(dJ < 1e-10, "Jacobi integral drift %.3g", dJ);
    CHECK(dE > 1e-7 && dH > 1e-6,
          "gravity gradient did nothing (E %.3g, |H| %.3g)", dE, dH);
    free(s.v);
  }
  tcase_close(&t);
}

/* A spinning axisymmetric satellite in a circular orbit, its axis on the
 * orbit normal, under gravity gradient (Thomson 1962; Kane & Barba 1966;
 * Hughes, spin stabilisation in orbit; references.md R5): small tilts obey
 * p^4 + b p^2 + c = 0 in units of w_o, b = sigma^2 s^2 - 2 sigma s +
 * 3 sigma - 1, c = (sigma s - 1)(sigma s + 3 sigma - 4), sigma = I_a/I_t,
 * s = w3/w_o inertial. At sigma = 1.5, s = 0.5: c < 0, a real root
 * p = 0.34153 (R5: 0.3415): the tilt grows at 0.34153 w_o. Fit of ln(cone)
 * once the growing mode dominates (cone between 1e3 and 1e5 times its
 * start: the oscillating modes' share has fallen below 1e-3), bar 1 %; at
 * s = 2 (b, c, b^2 - 4c > 0) the tilt stays within a few times its start. */
static void test_thomson(void)
{
  const double sg = 1.5, wo = 1e-3;
  for (int stable = 0; stable < 2; stable++) {
    const double sv = stable ? 2.0 : 0.5, x = sg * sv;
    const double b = x * x - 2 * x + 3 * sg - 1, c = (x - 1) * (x + 3 * sg - 4);
    const double p2 = 0.5 * (-b + sqrt(b * b - 4 * c));
    char deck[1024];
    snprintf(deck, sizeof deck,
             "model: spinner\nparameters:\n  J11: 100\n  J22: 100\n  J33: "
             "150\n  torques: [{type: gravity_gradient, orbit_rate: %g, "
             "normal: [0, 0, 1], radial: [1, 0, 0]}]\ninitial: {w: [1e-12, 0, "
             "%.17g]}\n",
             wo, sv * wo);
    const coning_integ_opts o = opts(1e-12, stable ? 30000 : 45000, 20);
    tcase t;
    tseries s;
    if (run(deck, &o, &t, &s)) {
      tcase_close(&t);
      continue;
    }
    const size_t cc = tcol(t.c.model, "cone");
    const double c0 = SP_AT(s, 1, cc);
    double mx = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, n = 0;
    for (size_t i = 1; i < s.n; i++) {
      const double cn = SP_AT(s, i, cc), tt = SP_AT(s, i, 0);
      mx = fmax(mx, cn);
      if (cn < 1e3 * c0 || cn > 1e5 * c0) continue;
      sx += tt, sy += log(cn), sxx += tt * tt, sxy += tt * log(cn), n++;
    }
    if (stable) {
      CHECK(p2 < 0 && mx < 10 * c0, "s = 2: tilt grew %.3g x (p^2 %g)", mx / c0,
            p2);
    } else {
      const double fit = (n * sxy - sx * sy) / (n * sxx - sx * sx);
      CHECK_ABS(sqrt(p2), 0.3415, 5e-5); /* R5 prints 4 digits */
      CHECK(n > 50 && fabs(fit / wo - sqrt(p2)) < 0.01 * sqrt(p2),
            "s = 0.5: growth %.5f w_o, Thomson's quartic %.5f", fit / wo,
            sqrt(p2));
    }
    free(s.v);
    tcase_close(&t);
  }
}

/* One damper of every kind on a single spinner (I_t = 100, I_s = 150 or
 * 60 kg m^2 with the damper frozen, 0.6 pi rad/s, a 3 deg cone): the
 * major-axis rule by simulation (R1) -- about the major axis the cone
 * decays, about the minor one it grows; E falls, |H| stays. */
static void test_major_axis(void)
{
  static const char *const dmp[] = {
      "{type: spring_mass, at: [1, 0, 0], axis: [0, 0, 1], mass: 1, k: 0.5, "
      "c: 0.3}",
      /* hinge at R = 0.16, arm 1: nu sqrt(R/l) = 0.4 nu, near |lambda| of
       * both bodies (0.5 nu, 0.4 nu: R10's tuning) */
      "{type: pendulum, hinge: [0.16, 0, 0.5], axis: [0, 0, 1], arm: [1, 0, "
      "0], length: 1, mass: 1, c: 0.5}",
      "{type: ball_in_tube, center: [0, 0, 0.6], axis: [0, 0, 1], radius: "
      "0.8, mass: 1, c: 0.3}",
      "{type: ring, at: [0.5, 0, 0], axis: [1, 0, 0], beta: 1, gamma: 0.5}",
      "{type: viscous_wheel, at: [0, 0.3, 0], axis: [0, 1, 0], C: 1, "
      "friction: 0.5}",
      "{type: slug, at: [0, 0, 0.5], mass: 1, J: 1, nu: 0.5}",
  };
  static const char *const name[] = {"spring_mass",   "pendulum",
                                     "ball_in_tube",  "ring",
                                     "viscous_wheel", "slug"};
  for (size_t k = 0; k < CONING_COUNT(dmp); k++)
    for (int prolate = 0; prolate < 2; prolate++) {
      const double Is = prolate ? 60 : 150, nu = 0.6 * M_PI;
      const double It = 100, th = 3 * M_PI / 180;
      /* w1 for a 3 deg cone of the frozen body: tan th = It w1/(Is nu) */
      char deck[2048];
      snprintf(deck, sizeof deck,
               "model: spinner\nparameters:\n  mass: 101\n  J11: %g\n  J22: "
               "%g\n  J33: %g\n  dampers: [%s]\ninitial: {w: [%.17g, 0, "
               "%.17g]}\n",
               It, It, Is, dmp[k], Is * nu * tan(th) / It, nu);
      const coning_integ_opts o = opts(1e-10, 1200, 2);
      tcase t;
      tseries s;
      if (run(deck, &o, &t, &s)) {
        tcase_close(&t);
        continue;
      }
      const coning_model *m = t.c.model;
      const size_t cc = tcol(m, "cone"), cE = tcol(m, "E"), cH = tcol(m, "H");
      /* the cone at the start and end, averaged over the last 60 s (the
       * nutation ripple) */
      double c_end = 0, n_end = 0, rise = 0, dH = 0;
      for (size_t i = 0; i < s.n; i++) {
        if (SP_AT(s, i, 0) > 1140) c_end += SP_AT(s, i, cc), n_end++;
        if (i) rise = fmax(rise, SP_AT(s, i, cE) - SP_AT(s, i - 1, cE));
        dH = fmax(dH, fabs(SP_AT(s, i, cH) / SP_AT(s, 0, cH) - 1));
      }
      c_end /= n_end;
      const double c0 = SP_AT(s, 0, cc), E0 = SP_AT(s, 0, cE);
      if (prolate)
        CHECK(c_end > 2 * c0,
              "%s, minor axis: cone %.3f -> %.3f deg, did not "
              "grow",
              name[k], c0 * 180 / M_PI, c_end * 180 / M_PI);
      else
        CHECK(c_end < 0.5 * c0,
              "%s, major axis: cone %.3f -> %.3f deg, did "
              "not decay",
              name[k], c0 * 180 / M_PI, c_end * 180 / M_PI);
      /* rtol 1e-10 over 1200 s: |H| to ~1e-9; energy never rises beyond
       * the integration error */
      CHECK(dH < 1e-8, "%s: |H| drift %.3g", name[k], dH);
      CHECK(rise < 1e-9 * E0, "%s: energy rose by %.3g J", name[k], rise);
      CHECK(SP_AT(s, s.n - 1, cE) < E0, "%s: no energy lost", name[k]);
      free(s.v);
      tcase_close(&t);
    }
}

/* The minor-axis spinner's flip with a slug (R14, references.md flip.py):
 * I = 100, 100, 60 kg m^2, J_s = 2, nu_s = 2, spin 1 rad/s, 1 mrad cone:
 * |H| constant, the cone goes to 90 deg and the energy to H^2/(2 I_t) =
 * 18.000 J (the slug spinning with the body at the end). Final cone within
 * 0.5 deg of 90 and E within 1e-3 relative of the end state after 4000 s
 * (the prototype: 89.96 deg, 18.000 J). */
static void test_flip(void)
{
  const char *deck = "model: spinner\nparameters:\n  J11: 100\n  J22: 100\n"
                     "  J33: 60\n  dampers: [{type: slug, J: 2, nu: 2}]\n"
                     "initial: {w: [6e-4, 0, 1]}\n";
  const coning_integ_opts o = opts(1e-11, 4000, 10);
  tcase t;
  tseries s;
  if (!run(deck, &o, &t, &s)) {
    const coning_model *m = t.c.model;
    const size_t cc = tcol(m, "cone"), cE = tcol(m, "E"), cH = tcol(m, "H");
    const double H0 = SP_AT(s, 0, cH), Hend = SP_AT(s, s.n - 1, cH);
    CHECK_REL(Hend, H0, 1e-9);
    CHECK_ABS(SP_AT(s, s.n - 1, cc) * 180 / M_PI, 90.0, 0.5);
    CHECK_REL(SP_AT(s, s.n - 1, cE), H0 * H0 / (2 * 100), 1e-3);
    free(s.v);
  }
  tcase_close(&t);
}

/* Intermediate-axis spin held by a wheel (R2; Hughes, Wie ch. 6): I1, I2,
 * I3 = 120, 100, 70 kg m^2 (wheel frozen), spin w0 = 0.5 rad/s about b2,
 * wheel C = 0.5 on b2 with relative momentum h = C Omega. The transverse
 * equations give s^2 + (H - I1 w0)(H - I3 w0)/(I1 I3) = 0, H = I2 w0 + h:
 * stable iff h > (I1 - I2) w0 = 10 N m s (or below -(I2 - I3) w0).
 * At h = 11 the cone stays on the linear nutation ellipse, axis ratio
 * sqrt(I3 (H - I1 w0)/(I1 (H - I3 w0))) = 0.150: a 0.1 deg tilt about the
 * minor direction grows to 0.1/0.150 deg at most (bar 1.05 x). At h = 9,
 * started on the unstable eigenvector (w1 = (H - I3 w0)/(I1 s) w3), the
 * cone grows at s = sqrt(-(...)/(I1 I3)) = 0.053452248 1/s (fit below
 * 3 deg, 1 %) and the spin is lost along the separatrix of the unstable
 * spin: its largest cone, from |H| and T of the equilibrium (a closed
 * form, scanned below), is 33.335 deg -- not a tumble beyond 45 deg as the
 * theory note guessed, a 33 deg excursion that returns (bar 0.1 deg: the
 * start is 0.1 deg off the separatrix). Well below, at h = 2 (growth
 * sqrt(136/8400) = 0.127241802 1/s), the same closed form gives 119.566 deg:
 * the spin axis turns over -- the flip -- and the simulation follows it
 * (bar 0.1 deg). */
static double separatrix_cone(double I1, double I2, double I3, double C,
                              double w0, double h)
{
  /* absolute wheel momentum ha = C (w0 + Omega), I2' = I2 - C: |H|^2 =
   * I1^2 w1^2 + (I2' w2 + ha)^2 + I3^2 w3^2 and 2T = I1 w1^2 + I2' w2^2 +
   * I3 w3^2 (+ ha^2/C) as at (0, w0, 0); for each w2 these are linear in
   * w1^2, w3^2; the cone is atan2(|H_perp|, H_2) (beyond 90 deg: the spin
   * axis turned over) */
  const double I2p = I2 - C, ha = C * w0 + h, H2 = pow(I2p * w0 + ha, 2),
               T2 = I2p * w0 * w0, det = I1 * I1 * I3 - I3 * I3 * I1;
  double best = 0;
  for (int k = 0; k <= 400000; k++) {
    const double w2 = -2.0 + 4.0 * k / 400000;
    const double r1 = H2 - pow(I2p * w2 + ha, 2), r2 = T2 - I2p * w2 * w2;
    const double a = (r1 * I3 - I3 * I3 * r2) / det,
                 b = (I1 * I1 * r2 - I1 * r1) / det;
    if (a < -1e-15 || b < -1e-15) continue;
    best = fmax(best,
                atan2(sqrt(fmax(0, I1 * I1 * a + I3 * I3 * b)), I2p * w2 + ha));
  }
  return best;
}

static void test_wheel(void)
{
  const double I1 = 120, I2 = 100, I3 = 70, w0 = 0.5, C = 0.5;
  for (int kase = 0; kase < 3; kase++) {
    const int above = kase == 1;
    const double h = kase == 0 ? 9.0 : kase == 1 ? 11.0 : 2.0, H = I2 * w0 + h;
    const double q = (H - I1 * w0) * (H - I3 * w0) / (I1 * I3);
    /* a 0.1 deg tilt of H about b1 in the body: H3 = -H sin(0.1 deg);
     * below critical w1 on the growing mode */
    const double th = 0.1 * M_PI / 180, w3 = -H * sin(th) / I3;
    const double w1 = above ? 0.0 : (H - I3 * w0) / (I1 * sqrt(-q)) * w3;
    char deck[1024];
    snprintf(deck, sizeof deck,
             "model: spinner\nparameters:\n  J11: %g\n  J22: %g\n  J33: %g\n"
             "  rotors: [{axis: [0, 1, 0], C: %g, A: 0.25, spin: %.17g}]\n"
             "  cone_axis: [0, 1, 0]\ninitial: {w: [%.17g, %g, %.17g]}\n",
             I1, I2, I3, C, h / C, w1, w0, w3);
    const coning_integ_opts o = opts(1e-11, above ? 400 : 200, 0.05);
    tcase t;
    tseries s;
    if (run(deck, &o, &t, &s)) {
      tcase_close(&t);
      continue;
    }
    const size_t cc = tcol(t.c.model, "cone");
    double cmax = 0;
    for (size_t i = 0; i < s.n; i++)
      cmax = fmax(cmax, SP_AT(s, i, cc));
    if (above) {
      const double ratio = sqrt(I3 * (H - I1 * w0) / (I1 * (H - I3 * w0)));
      CHECK(fabs(ratio - 0.150) < 5e-4, "ellipse ratio %.4f", ratio);
      CHECK(cmax <= 1.05 * th / ratio, "h = 11: cone %.4f deg beyond %.4f",
            cmax * 180 / M_PI, th / ratio * 180 / M_PI);
    } else {
      const double rate = sqrt(-q);
      CHECK_REL(rate, h == 9 ? 0.053452248 : 0.127241802, 1e-8);
      /* least squares of ln(cone) on t over the linear phase, cone < 3 deg */
      double sx = 0, sy = 0, sxx = 0, sxy = 0, n = 0;
      for (size_t i = 0; i < s.n; i++) {
        const double c = SP_AT(s, i, cc);
        if (c > 3 * M_PI / 180 || SP_AT(s, i, 0) > 60) continue;
        const double x = SP_AT(s, i, 0), y = log(c);
        sx += x, sy += y, sxx += x * x, sxy += x * y, n++;
      }
      const double fit = (n * sxy - sx * sy) / (n * sxx - sx * sx);
      CHECK(n > 100 && fabs(fit - rate) / rate < 0.01,
            "h = %g: growth %.6g 1/s, closed form %.6g", h, fit, rate);
      const double sep = separatrix_cone(I1, I2, I3, C, w0, h);
      CHECK_ABS(sep * 180 / M_PI, h == 9 ? 33.335 : 119.566, 1e-3);
      if (getenv("CONING_TEST_VERBOSE"))
        printf("wheel h = %g: largest cone %.4f deg, separatrix %.4f deg\n", h,
               cmax * 180 / M_PI, sep * 180 / M_PI);
      CHECK(fabs(cmax - sep) < 0.1 * M_PI / 180,
            "h = %g: largest cone %.4f deg, separatrix %.4f deg", h,
            cmax * 180 / M_PI, sep * 180 / M_PI);
    }
    free(s.v);
    tcase_close(&t);
  }
}

/* A proportional speed loop with bearing friction on a held platform (1e9
 * kg m^2): C Omega' = kp (cmd - Omega) - c Omega, so
 * Omega(t) = Omega_ss + (Omega_0 - Omega_ss) e^{-t (kp + c)/C},
 * Omega_ss = kp cmd/(kp + c); with the integral gain the error vanishes. */
static void test_speed_loop(void)
{
  const double C = 0.4, c = 0.03, kp = 0.2, cmd = 10.0, Om0 = 2.0;
  for (int integral = 0; integral < 2; integral++) {
    char deck[1024];
    snprintf(deck, sizeof deck,
             "model: spinner\nparameters:\n  J11: 1e9\n  J22: 1e9\n  J33: 1e9"
             "\n  rotors: [{axis: [0, 0, 1], C: %g, friction: %g, spin: %g, "
             "motor: {law: speed, cmd: %g, kp: %g, ki: %g}}]\n"
             "initial: {w: [0, 0, 0]}\n",
             C, c, Om0, cmd, kp, integral ? 0.05 : 0.0);
    const coning_integ_opts o = opts(1e-11, integral ? 400 : 10, 0.1);
    tcase t;
    tseries s;
    if (run(deck, &o, &t, &s)) {
      tcase_close(&t);
      continue;
    }
    const size_t cr = tcol(t.c.model, "rotor1_spin");
    if (!integral) {
      const double ss = kp * cmd / (kp + c), r = (kp + c) / C;
      double worst = 0;
      for (size_t i = 0; i < s.n; i++)
        worst = fmax(worst, fabs(SP_AT(s, i, cr) -
                                 (ss + (Om0 - ss) * exp(-r * SP_AT(s, i, 0)))));
      /* the held platform turns by ~C Omega/1e9 rad/s: 1e-8 of Omega */
      CHECK(worst < 1e-7 * cmd, "speed loop: worst error %.3g rad/s", worst);
    } else {
      CHECK_ABS(SP_AT(s, s.n - 1, cr), cmd, 1e-6 * cmd);
    }
    free(s.v);
    tcase_close(&t);
  }
}

/* The Iorillo/Likins energy-sink criterion for a dual spinner (R4; Likins,
 * J. Spacecraft Rockets 4 (1967) 1638; Hughes 1986; Kaplan 1976), the
 * comparison the issue asks a damper on the *spinning* rotor for: body j
 * (platform p, rotor r) sees the nutation at lambda_j = H/I_t - w_j
 * (inertial axial rates), its dampers dissipate D_j = S_j w_t^2
 * (coning_spinner_sink: the damper driven by the rigid nutation), and the
 * cone goes as e^{-sigma t}, sigma = H sum_j (S_j/lambda_j)/I_t^2 (R4.2).
 * A despun platform's damper always stabilises (lambda_p = H/I_t > 0); a
 * damper on a prolate rotor (C < I_t: lambda_r < 0) destabilises, on an
 * oblate one it stabilises. Vehicle: I_t = 100 kg m^2, platform axial 20,
 * rotor C = 60 (prolate) or 130 (oblate), A = C/2 + 5, at 6 rad/s
 * inertial; isotropic slugs (J =
 * 0.1 kg m^2 = 1e-3 I_t, nu = 0.3 N m s ~ J |lambda|, near the slug's most
 * dissipative tuning) so the damper's reaction is first order in 1e-3:
 * the fitted ln(cone) slope over 60..1000 s (a 1 deg start; the slugs
 * settle in J/nu = 0.3 s) against sigma within 1 % (the estimate's error
 * is O(J/I_t) = 1e-3 times geometry factors of order one -- R4's grid:
 * ratios 0.9999-1.0003 at 1e-5; measured here 0.9986-1.0009). */
static void test_likins(void)
{
  static const struct {
    double C, wp, Jp, Jr;
    const char *what;
  } cases[] = {
      {60, 0, 0.1, 0, "prolate rotor, despun platform damper"},
      {60, 0, 0, 0.1, "prolate rotor, rotor damper"},
      {130, 0, 0, 0.1, "oblate rotor, rotor damper"},
      {60, 0.5, 0.1, 0.1, "prolate rotor, both, platform at 0.5 rad/s"},
  };
  for (size_t k = 0; k < CONING_COUNT(cases); k++) {
    const double C = cases[k].C, wp = cases[k].wp, Om = 6.0 - wp;
    char dmp[256] = "", deck[1024];
    if (cases[k].Jp > 0)
      snprintf(dmp, sizeof dmp, "{type: slug, on: platform, J: %g, nu: 0.3}",
               cases[k].Jp);
    if (cases[k].Jr > 0)
      snprintf(dmp + strlen(dmp), sizeof dmp - strlen(dmp),
               "%s{type: slug, on: wheel, J: %g, nu: 0.3}", dmp[0] ? ", " : "",
               cases[k].Jr);
    /* 1 deg: w1 = tan(1 deg) H/I_t, H ~ (20 + C) wp + C Om */
    const double H0 = (20 + C) * wp + C * Om;
    snprintf(deck, sizeof deck,
             "model: spinner\nparameters:\n  J11: 100\n  J22: 100\n  J33: %g\n"
             "  rotors: [{name: wheel, axis: [0, 0, 1], C: %g, A: %g, spin: "
             "%.17g}]\n  dampers: [%s]\ninitial: {w: [%.17g, 0, %g]}\n",
             20 + C, C, C / 2 + 5, Om, dmp, tan(M_PI / 180) * H0 / 100, wp);
    const coning_integ_opts o = opts(1e-10, 1000, 1);
    tcase t;
    tseries s;
    if (run(deck, &o, &t, &s)) {
      tcase_close(&t);
      continue;
    }
    const coning_spinner_params *p = t.c.p;
    double J[9];
    coning_spinner_frozen_inertia(p, J);
    const size_t cc = tcol(t.c.model, "cone"), cH = tcol(t.c.model, "H");
    const double It = J[0], H = SP_AT(s, 0, cH);
    double sum = 0;
    for (size_t d = 0; d < p->ndamp; d++) {
      const int on_rotor = p->damper[d].carrier >= 0;
      const double w = on_rotor ? wp + Om : wp, lam = H / It - w;
      sum += coning_spinner_sink(p, d, lam, w) / lam;
    }
    const double sigma = H * sum / (It * It);
    double sx = 0, sy = 0, sxx = 0, sxy = 0, n = 0;
    for (size_t i = 0; i < s.n; i++) {
      const double x = SP_AT(s, i, 0), y = log(SP_AT(s, i, cc));
      if (x < 60) continue;
      sx += x, sy += y, sxx += x * x, sxy += x * y, n++;
    }
    const double fit = -(n * sxy - sx * sy) / (n * sxx - sx * sx);
    if (getenv("CONING_TEST_VERBOSE"))
      printf("likins %-45s sigma %.6e fit %.6e ratio %.5f\n", cases[k].what,
             sigma, fit, fit / sigma);
    CHECK(fabs(fit / sigma - 1) < 0.01,
          "%s: decay rate %.5g 1/s, energy sink (R4.2) %.5g", cases[k].what,
          fit, sigma);
    free(s.v);
    tcase_close(&t);
  }
}

int main(void)
{
  coning_init();
  test_gyrostat_equivalence();
  test_elliptic();
  test_dissipation();
  test_gravity_gradient();
  test_thomson();
  test_speed_loop();
  test_wheel();
  test_flip();
  test_likins();
  test_major_axis();
  test_conservation();
  return check_report("spinner_test");
}
