/* tests/spinner_sink_test.c -- each damper kind of the spinner against its
 * closed form (references.md R6-R11): the exact linear characteristic
 * polynomials of the ring (seed 000's rigid cubic, R7.2), the viscous wheel
 * (the same equations, R8), the slug (R9.2) and the spring-mass (R11.2);
 * the pendulum's natural frequencies with the spin held (R10); the
 * energy-sink formulas (coning_spinner_sink, the generic R6.2) against the
 * specialised closed forms R7.1, R9.1, R10.1, R10.2, R11.1, R11.3, and
 * against the eigenvalues in the small-damper limit for every kind (R1's
 * table, first-order convergence). Eigenvalues come from the central-
 * difference Jacobian of the model's right-hand side (spinner_util.h,
 * ~9 digits). */
#include <complex.h>
#include <gsl/gsl_poly.h>
#include "check.h"
#include "spinner_util.h"

/* Roots of the real polynomial c[0] + c[1] s + ... (degree n). */
static void roots(const double *c, size_t n, double complex *r)
{
  double z[2 * 8];
  gsl_poly_complex_workspace *w = gsl_poly_complex_workspace_alloc(n + 1);
  gsl_poly_complex_solve(c, n + 1, w, z);
  gsl_poly_complex_workspace_free(w);
  for (size_t i = 0; i < n; i++)
    r[i] = z[2 * i] + I * z[2 * i + 1];
}

static int open_deck(tcase *t, const char *text)
{
  const int rc = tcase_open(t, text);
  CHECK(rc == 0, "deck: %s\n%s", t->err.msg, text);
  return rc;
}

/* The linearisation's eigenvalues of a deck. */
static size_t eigs_of(const char *deck, double *re, double *im)
{
  tcase t;
  size_t n = 0;
  if (!open_deck(&t, deck)) {
    double *y = sp_y0(&t);
    n = sp_eigs(t.c.model, t.c.p, y, re, im);
    free(y);
  }
  tcase_close(&t);
  return n;
}

/* AE-C, seed 000 Table 1 read as system inertias (docs/aec.md): platform
 * despun, rotor C = 3.59 kg m^2 at 37.70 rad/s on b3, ring on b2 (beta 1.75
 * kg m^2, gamma 0.32 N m s/rad). R7.2, the rigid cubic of Eqs. (11a) with
 * phi = 0, (11b), (11c):
 *   I1 (I2 - beta) beta s^3 + gamma I1 I2 s^2 + beta h^2 s + gamma h^2 = 0.
 * The same with a viscous wheel of the same inertia and friction (R8). */
static void test_ring_wheel(void)
{
  const double I1 = 117.12, I2 = 118.88, beta = 1.75, gam = 0.32;
  const double h = 3.59 * 37.70;
  const double c[4] = {gam * h * h, beta * h * h, gam * I1 * I2,
                       I1 * (I2 - beta) * beta};
  double complex r[3];
  roots(c, 3, r);
  double complex nut = 0;
  for (int i = 0; i < 3; i++)
    if (cimag(r[i]) > 0) nut = r[i];
  /* the cubic's own root against the theory note's digits (R7) */
  CHECK_REL(creal(nut), -1.33260934928e-3, 1e-10);
  CHECK_REL(cimag(nut), 1.15533148258, 1e-11);
  static const char *kinds[2] = {
      "{type: ring, at: [0.3, 0.2, 0.1], axis: [0, 1, 0], beta: 1.75, gamma: "
      "0.32, mass: 1.0}",
      "{type: viscous_wheel, at: [0.3, 0.2, 0.1], axis: [0, 1, 0], C: 1.75, "
      "A: 0.9, friction: 0.32, mass: 1.0}"};
  for (int k = 0; k < 2; k++) {
    char deck[1024];
    /* a damper mass off the mass centre changes nothing at first order:
     * J is the frozen vehicle's, the ring's share in it */
    snprintf(deck, sizeof deck,
             "model: spinner\nparameters:\n  mass: 765\n  J11: 117.12\n  J22: "
             "118.88\n  J33: 136.63\n  rotors: [{axis: [0, 0, 1], C: 3.59, "
             "spin: 37.70, mass: 13.32}]\n  dampers: [%s]\ninitial: {w: [0, "
             "0, 0]}\n",
             kinds[k]);
    double re[32], im[32];
    const size_t n = eigs_of(deck, re, im);
    double complex got = 0;
    /* the cubic's coefficients are exact for the rigid model: the
     * eigenvalue carries the finite differences' ~1e-9 */
    CHECK(n > 0 && sp_nearest(re, im, n, nut, &got) < 1e-9,
          "%s: nutation root %.12g%+.12gi, cubic %.12g%+.12gi",
          k ? "viscous wheel" : "ring", creal(got), cimag(got), creal(nut),
          cimag(nut));
    /* the paper prints "12 min" (000, discussion of the rigid vehicle):
     * 12.5068 min, 4.2 % from it -- the documented Table 1 reading */
    const double tau_min = -1.0 / creal(got) / 60.0;
    CHECK(fabs(tau_min - 12.0) / 12.0 < 0.05, "AE-C rigid tau %.6f min",
          tau_min);
    CHECK_REL(tau_min, 12.506791, 1e-6);
  }
}

/* A slug on the axis of an axisymmetric spinner (R9.2): with W = w1 + i w2,
 * I_t' = I_t - J, I_s' = I_s - J (carrier without the slug),
 *   [I_t' p - i (I_s' - I_t') nu + nus] [J p + i nu J + nus]
 *     - nus (i nu J + nus) = 0,
 * and the conjugates. I_t = 100, I_s = 150, J = 2, nus = 0.8, nu = 1.9. */
static void test_slug(void)
{
  const double It = 100, Is = 150, J = 2, v = 0.8, nu = 1.9;
  const double Itp = It - J, Isp = Is - J;
  const double complex a2 = Itp * J,
                       a1 = Itp * (I * nu * J + v) +
                            J * (-I * (Isp - Itp) * nu + v),
                       a0 = (-I * (Isp - Itp) * nu + v) * (I * nu * J + v) -
                            v * (I * nu * J + v);
  const double complex sq = csqrt(a1 * a1 - 4 * a2 * a0);
  const double complex r[4] = {(-a1 + sq) / (2 * a2), (-a1 - sq) / (2 * a2),
                               conj((-a1 + sq) / (2 * a2)),
                               conj((-a1 - sq) / (2 * a2))};
  const char *deck =
      "model: spinner\nparameters:\n  J11: 100\n  J22: 100\n  J33: 150\n"
      "  dampers: [{type: slug, J: 2, nu: 0.8}]\n"
      "initial: {w: [0, 0, 1.9]}\n";
  double re[16], im[16];
  const size_t n = eigs_of(deck, re, im);
  for (int i = 0; i < 4; i++) {
    double complex got = 0;
    const double d = sp_nearest(re, im, n, r[i], &got);
    CHECK(n > 0 && d < 1e-8, "slug root %.10g%+.10gi: model %.10g%+.10gi",
          creal(r[i]), cimag(r[i]), creal(got), cimag(got));
  }
  /* the theory note's digits of the two modes (R9) */
  CHECK(sp_nearest(re, im, n, -0.40545905 + 1.89961783 * I, NULL) < 1e-8 &&
            sp_nearest(re, im, n, -0.00270422 + 0.96900558 * I, NULL) < 1e-7,
        "slug printed roots");
}

/* Polynomial product: c = a b (ascending coefficients). */
static size_t pmul(const double *a, size_t na, const double *b, size_t nb,
                   double *c)
{
  memset(c, 0, (na + nb - 1) * sizeof *c);
  for (size_t i = 0; i < na; i++)
    for (size_t j = 0; j < nb; j++)
      c[i + j] += a[i] * b[j];
  return na + nb - 1;
}

/* Spring-mass parallel to the spin axis at radius b in the spin plane
 * (Hughes' damper geometry, R11.2): frozen principal inertias I1, I2, I3
 * about the mass centre, reduced mass mu = m M_B/M,
 *   det [[I1 s, (I3 - I2) nu, 0],
 *        [-(I3 - I1) nu, I2 s, -mu b (s^2 + nu^2)],
 *        [mu b nu, -mu b s, mu s^2 + c s + k]] = 0. */
static void test_spring(void)
{
  const double It = 100, Is = 150, nu = 1.9, MB = 100, m = 0.5, b = 1.2,
               k = 0.4, c = 0.05;
  const double mu = m * MB / (MB + m);
  const double I1 = It, I2 = It, I3 = Is;
  /* expand along the first row: I1 s (A22 A33 - A23 A32) -
   * A12 (A21 A33 - A23 A31) */
  const double A22[2] = {0, I2}, A33[3] = {k, c, mu},
               A23[3] = {-mu * b * nu * nu, 0, -mu * b}, A32[2] = {0, -mu * b},
               A21 = -(I3 - I1) * nu, A31 = mu * b * nu, A12 = (I3 - I2) * nu;
  double t1[4], t2[4], p[5] = {0};
  size_t n1 = pmul(A22, 2, A33, 3, t1);
  size_t n2 = pmul(A23, 3, A32, 2, t2);
  double m1[4] = {0};
  for (size_t i = 0; i < 4; i++)
    m1[i] = (i < n1 ? t1[i] : 0) - (i < n2 ? t2[i] : 0);
  for (size_t i = 0; i < 4; i++)
    p[i + 1] += I1 * m1[i];
  for (size_t i = 0; i < 3; i++)
    p[i] -= A12 * (A21 * A33[i] - A23[i] * A31);
  double complex r[4];
  roots(p, 4, r);
  char deck[1024];
  snprintf(deck, sizeof deck,
           "model: spinner\nparameters:\n  mass: %.17g\n  J11: 100\n  J22: "
           "100\n  J33: 150\n  dampers: [{type: spring_mass, at: [%.17g, 0, "
           "0], axis: [0, 0, 1], mass: 0.5, k: 0.4, c: 0.05}]\n"
           "initial: {w: [0, 0, 1.9]}\n",
           MB + m, b * MB / (MB + m));
  double re[16], im[16];
  const size_t n = eigs_of(deck, re, im);
  for (int i = 0; i < 4; i++) {
    double complex got = 0;
    const double d = sp_nearest(re, im, n, r[i], &got);
    CHECK(n > 0 && d < 1e-8,
          "spring-mass root %.10g%+.10gi: model %.10g%+.10gi (rel %.2g)",
          creal(r[i]), cimag(r[i]), creal(got), cimag(got), d);
  }
}

/* Pendulum natural frequency with the spin held (a vehicle of 1e10
 * kg m^2 and 1e13 kg: its rotation and the mass-centre shift m/M are below
 * the differences' rounding; with 1e6 kg the reduced mass moved the
 * frequency by 1.5e-7, = m/2M), R10:
 *   in-plane (hinge || spin axis at radius R, arm radial):
 *     w_n^2 = (k + m l R nu^2)/(m l^2);
 *   flapping (hinge tangential at radius R, arm radial):
 *     w_n^2 = nu^2 (R + l)/l + k/(m l^2). */
static void test_pendulum_frequency(void)
{
  const double R = 0.8, l = 0.2, m = 0.3, k = 0.012, nu = 1.88496;
  static const struct {
    const char *axis, *name;
    int flap;
  } cases[] = {{"[0, 0, 1]", "in-plane", 0}, {"[0, 1, 0]", "flapping", 1}};
  for (int i = 0; i < 2; i++) {
    char deck[1024];
    snprintf(deck, sizeof deck,
             "model: spinner\nparameters:\n  mass: 1e13\n  J11: 1e10\n  J22: "
             "1e10\n  J33: 1.5e10\n  dampers: [{type: pendulum, hinge: [%g, "
             "0, 0], axis: %s, arm: [1, 0, 0], length: %g, mass: %g, k: %g, "
             "c: 0}]\ninitial: {w: [0, 0, %.17g]}\n",
             R, cases[i].axis, l, m, k, nu);
    const double wn2 = cases[i].flap ? nu * nu * (R + l) / l + k / (m * l * l)
                                     : (k + m * l * R * nu * nu) / (m * l * l);
    double re[16], im[16];
    const size_t n = eigs_of(deck, re, im);
    double complex got = 0;
    const double d = sp_nearest(re, im, n, I * sqrt(wn2), &got);
    CHECK(n > 0 && d < 1e-8, "%s pendulum: w_n %.12g, model %.12g (rel %.2g)",
          cases[i].name, sqrt(wn2), cimag(got), d);
  }
}

/* A single spinner (I_t = 100, I_s = 150 oblate or 60 prolate, system
 * inertias with the damper frozen) with one damper of size eps (masses,
 * inertias and damping scale with eps), the geometry of references.md R1,
 * at nu = 0.6 pi rad/s. */
static void r1_deck(char *deck, size_t len, int kind, double eps, double Is)
{
  const double s = eps;
  char d[512];
  switch (kind) {
  case 0: /* spring-mass parallel to the spin axis at radius 1 m */
    snprintf(d, sizeof d,
             "{type: spring_mass, at: [1, 0, 0], axis: [0, 0, 1], mass: %.17g, "
             "k: %.17g, c: %.17g}",
             100 * s, 100 * s * 0.5, 100 * s * 0.1);
    break;
  case 1: /* pendulum, hinge parallel to the spin axis */
    snprintf(d, sizeof d,
             "{type: pendulum, hinge: [0.8, 0, 0.5], axis: [0, 0, 1], arm: [1, "
             "0, 0], length: 0.2, mass: %.17g, c: %.17g}",
             100 * s, 100 * s * 0.04 * 0.1);
    break;
  case 2: /* ball in a ring about the spin axis (seed 003's damper) */
    snprintf(d, sizeof d,
             "{type: ball_in_tube, center: [0, 0, 0.6], axis: [0, 0, 1], "
             "radius: 0.8, mass: %.17g, c: %.17g}",
             100 * s, 100 * s * 0.3);
    break;
  case 3: /* viscous ring, axis transverse */
    snprintf(d, sizeof d,
             "{type: ring, at: [0.5, 0, 0], axis: [1, 0, 0], beta: %.17g, A: "
             "%.17g, gamma: %.17g}",
             100 * s, 50 * s, 100 * s * 0.5);
    break;
  case 4: /* spherical slug, off the mass centre on the axis */
    snprintf(d, sizeof d,
             "{type: slug, at: [0, 0, 0.5], mass: %.17g, J: %.17g, nu: %.17g}",
             100 * s, 100 * s, 100 * s * 0.5);
    break;
  }
  snprintf(deck, len,
           "model: spinner\nparameters:\n  mass: %.17g\n  J11: 100\n  J22: "
           "100\n  J33: %.17g\n  dampers: [%s]\ninitial: {w: [0, 0, "
           "1.8849555921538759]}\n",
           100 + 100 * s, Is, d);
}

static const char *const kind_name[5] = {"spring_mass", "pendulum",
                                         "ball_in_tube", "ring", "slug"};

/* -Re(nutation eigenvalue) / sigma_sink (R1.2: sigma = D H/(lambda I_t^2
 * w_t^2), lambda = (I_s/I_t - 1) nu, H = I_s nu) for one damper. */
static double sink_ratio(int kind, double eps, double Is, double *sigma)
{
  char deck[2048];
  r1_deck(deck, sizeof deck, kind, eps, Is);
  tcase t;
  double ratio = NAN;
  if (!open_deck(&t, deck)) {
    const coning_spinner_params *p = t.c.p;
    double J[9];
    coning_spinner_frozen_inertia(p, J);
    const double It = J[0], Isys = J[8], nu = 0.6 * M_PI;
    const double lam = (Isys / It - 1) * nu, H = Isys * nu;
    const double D = coning_spinner_sink(p, 0, lam, nu);
    *sigma = D * H / (lam * It * It);
    double *y = sp_y0(&t), re[32], im[32], f = 0;
    const size_t n = sp_eigs(t.c.model, t.c.p, y, re, im);
    const double r = n ? sp_mode_near(re, im, n, fabs(lam), &f) : NAN;
    ratio = -r / *sigma;
    free(y);
  }
  tcase_close(&t);
  return ratio;
}

/* The energy sink against the eigenvalue: first order in the damper size
 * (R1's table: at eps = 1e-4 the largest measured |ratio - 1| is 5.7e-3,
 * the oblate spring-mass; 1e-2 is the bar) with first-order convergence
 * (|ratio(1e-3) - 1| / |ratio(1e-4) - 1| measured 9.6-12.5, bar 5), and
 * the sign -- the major-axis rule -- at every size. The prolate
 * spring-mass is near-resonant (detuning 6 %): tested at 1e-6 (R1: 5e-4
 * measured, bar 2e-3). */
static void test_sink_limit(void)
{
  for (int k = 0; k < 5; k++) {
    double s3, s4;
    const double r3 = sink_ratio(k, 1e-3, 150, &s3);
    const double r4 = sink_ratio(k, 1e-4, 150, &s4);
    CHECK(fabs(r4 - 1) < 1e-2, "%s oblate eps 1e-4: eig/sink %.6f",
          kind_name[k], r4);
    CHECK(fabs(r3 - 1) / fabs(r4 - 1) > 5,
          "%s oblate: first order (ratios %.6f, %.6f)", kind_name[k], r3, r4);
    CHECK(s3 > 0 && s4 > 0, "%s oblate: the sink predicts decay", kind_name[k]);
    double sp;
    const double rp = sink_ratio(k, k == 0 ? 1e-6 : 1e-4, 60, &sp);
    if (getenv("CONING_TEST_VERBOSE"))
      printf("%-13s oblate eig/sink 1e-3 %.6f 1e-4 %.6f (sink %.5e/s); "
             "prolate %.6f\n",
             kind_name[k], r3, r4, s4, rp);
    CHECK(sp < 0 && fabs(rp - 1) < (k == 0 ? 2e-3 : 1e-2),
          "%s prolate: eig/sink %.6f, sink rate %.3g (growth)", kind_name[k],
          rp, sp);
  }
}

/* coning_spinner_sink (the generic R6.2 for particle dampers) against the
 * specialised closed forms, same arithmetic up to rounding: 1e-12. */
static void test_sink_closed_forms(void)
{
  const double lam = 0.7539822368615503, nu = 1.8849555921538759;
  const double lv[2] = {lam, -0.7 * nu};
  for (int sgn = 0; sgn < 2; sgn++) {
    const double L = lv[sgn];
    char deck[2048];
    /* pendulum R10.1 (hinge || spin at radius R, axial offset z) */
    const double R = 0.8, z = 0.5, l = 0.2, m = 0.7, kt = 0.05, ct = 0.013;
    snprintf(deck, sizeof deck,
             "model: spinner\nparameters:\n  mass: 100.7\n  J11: 100\n  "
             "J22: 100\n  J33: 150\n  dampers:\n"
             "    - {type: pendulum, hinge: [%g, 0, %g], axis: [0, 0, 1], arm: "
             "[1, 0, 0], length: %g, mass: %g, k: %g, c: %g}\n"
             "    - {type: pendulum, hinge: [%g, 0, 0], axis: [0, 1, 0], arm: "
             "[1, 0, 0], length: %g, mass: %g, k: %g, c: %g}\n"
             "    - {type: spring_mass, at: [%g, 0, 0], axis: [0, 0, 1], mass: "
             "%g, k: %g, c: %g}\n"
             "    - {type: ball_in_tube, center: [0, 0, %g], axis: [0, 0, 1], "
             "radius: %g, mass: %g, c: %g}\n"
             "    - {type: ring, at: [0.5, 0, 0], axis: [0.6, 0, 0.8], beta: "
             "0.9, gamma: 0.4}\n"
             "    - {type: slug, at: [0, 0, 0.3], J: 0.7, nu: 0.45}\n"
             "initial: {w: [0, 0, %.17g]}\n",
             R, z, l, m, kt, ct, R, l, m, kt, ct, R, m, 0.35, 0.08, z, R, m,
             0.3, nu);
    tcase t;
    if (open_deck(&t, deck)) {
      tcase_close(&t);
      continue;
    }
    const coning_spinner_params *p = t.c.p;
    const double l2 = L * L;
    const double Dp1 =
        0.5 * ct * l2 * m * m * l * l * z * z * (L + nu) * (L + nu) /
        (pow(kt + m * l * R * nu * nu - m * l * l * l2, 2) + ct * ct * l2);
    const double Dp2 =
        0.5 * ct * l2 * m * m * l * l * (R + l) * (R + l) * (nu - L) *
        (nu - L) /
        (pow(kt + m * nu * nu * l * (R + l) - m * l * l * l2, 2) +
         ct * ct * l2);
    const double Ds = 0.5 * 0.08 * l2 * m * m * R * R * (nu - L) * (nu - L) /
                      (pow(0.35 - m * l2, 2) + 0.08 * 0.08 * l2);
    const double cb = 0.3 * R * R; /* c_tau = c_b R_t^2 */
    const double Db = 0.5 * cb * m * m * z * z * R * R * (L + nu) * (L + nu) /
                      (m * m * R * R * R * R * l2 + cb * cb);
    const double n12 = 0.36; /* ring axis components transverse, squared */
    const double Dr = 0.5 * 0.4 * 0.81 * l2 * n12 / (0.81 * l2 + 0.16);
    const double Dsl =
        0.45 * 0.49 * l2 / (0.45 * 0.45 + 0.49 * (L + nu) * (L + nu));
    const double want[6] = {Dp1, Dp2, Ds, Db, Dr, Dsl};
    static const char *const what[6] = {"pendulum R10.1",    "pendulum R10.2",
                                        "spring-mass R11.1", "ball R11.3",
                                        "ring R7.1",         "slug R9.1"};
    for (int k = 0; k < 6; k++) {
      const double got = coning_spinner_sink(p, (size_t)k, L, nu);
      CHECK(fabs(got - want[k]) <= 1e-12 * fabs(want[k]),
            "%s (lambda %g): sink %.15g, closed form %.15g", what[k], L, got,
            want[k]);
    }
    tcase_close(&t);
  }
}

int main(void)
{
  coning_init();
  test_ring_wheel();
  test_slug();
  test_spring();
  test_pendulum_frequency();
  test_sink_closed_forms();
  test_sink_limit();
  return check_report("spinner_sink_test");
}
