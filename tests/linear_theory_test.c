/* linear_theory_test.c -- McCoy's linear theory with drag
 * (src/models/projectile/linear_theory.c) against published worked numbers
 * and second methods:
 *   McCoy, Modern Exterior Ballistics sec. 10.11 (.308 168 gr, every
 *     printed intermediate; docs/projectile.md sec. 11);
 *   McCoy, BRL-MR-3476 Table 5 (5.56 mm SS109/M855, S_g, S_d, lambda per
 *     round from the Table 3 coefficients; R12);
 *   BRL MR-1582 (155 mm M107 dynamically unstable subsonic at 1/25; R14);
 *   McCoy's 105 mm M1 muzzle S_g (ch. 9 App. B; R13);
 *   seed 003: the roots of missile_linear (independent code) equal these
 *     with C_D = G = 0 and the q d/2u -> q d/V conversion (R10);
 *   the order of McCoy's closed forms (R4), LAPACK eigenvalues of the real
 *   system (R1), the exactness of the criterion by Brent on the roots
 *   (R9), the yaw of repose and the epicycle as solutions of the equation. */
#include "coning/missile.h" /* before complex.h: its field I */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>
#include "check.h"
#include "coning/atmosphere.h"
#include "coning/ballistics.h"
#include "coning/linalg.h"

/* complex.h's I would shadow the seed params' field I */
#undef I
#define CI _Complex_I

/* coefficients in coning_aero_eval's order */
static void coefs(double c[CONING_AERO_NCOEF], double CD0, double CLa,
                  double CMa, double CMqad, double CMpa)
{
  memset(c, 0, CONING_AERO_NCOEF * sizeof *c);
  c[CONING_AERO_CD0] = CD0, c[CONING_AERO_CLA] = CLa;
  c[CONING_AERO_CMA] = CMa, c[CONING_AERO_CMQ_MAD] = CMqad;
  c[CONING_AERO_CMPA] = CMpa;
}

/* ---- McCoy sec. 10.11: all intermediates printed ---- */
static void test_mccoy_1011(void)
{
  /* the book gives the groups k_a^-2 = 9.224, k_t^-2 = 1.238, rho S d/2m
   * = 0.000021158 and pd/V = 0.16127: a body with m = d = rho = V = 1
   * reproduces them exactly */
  const coning_bal_body b = {1.0, 1.0, 2 * 0.000021158, 1 / 9.224, 1 / 1.238};
  const coning_bal_flight f = {1.0, 1.0, 0.16127, 0.0, 0.0};
  double c[CONING_AERO_NCOEF];
  coefs(c, 0.331, 2.75, 2.63, -8.2, -0.22);
  coning_bal_groups g;
  coning_bal_groups_eval(&b, c, 0, &f, &g);
  /* bar: half a unit of the last printed digit */
  CHECK_ABS(g.P, 0.021645, 0.5e-6);
  CHECK_ABS(g.M, 0.000068889, 0.5e-9);
  CHECK_ABS(g.H, 0.00026597, 0.5e-8);
  CHECK_ABS(g.T, 0.000015249, 0.5e-9);
  const double Sg = coning_bal_sg(g.P, g.M), Sd = coning_bal_sd(g.H, g.T);
  CHECK_ABS(Sg, 1.70, 0.005);
  CHECK_ABS(Sd, 0.1147, 0.5e-4);
  CHECK(coning_bal_sg_required(Sd) > 4.6 && coning_bal_sg_required(Sd) < 4.65,
        "S_g required %g (printed > 4.6)", coning_bal_sg_required(Sd));
  CHECK(!coning_bal_stable(Sg, Sd, g.H), "slow arm undamped");
  double phi[2], lam[2];
  coning_bal_mccoy(g.P, g.M, g.H, g.T, phi, lam);
  CHECK_ABS(phi[0], 0.017768, 0.5e-6);
  CHECK_ABS(phi[1], 0.003877, 0.5e-6);
  CHECK_ABS(lam[0], -0.00031645, 0.5e-8);
  CHECK_ABS(lam[1], 0.00005048, 0.5e-8);
  /* the zero-yaw Magnus -0.33 instead of the cycle average: S_d = -0.047 */
  coefs(c, 0.331, 2.75, 2.63, -8.2, -0.33);
  coning_bal_groups_eval(&b, c, 0, &f, &g);
  CHECK_ABS(coning_bal_sd(g.H, g.T), -0.047, 0.0005);
}

/* M107 at the muzzle: ASAT-13 mass properties, 684 m/s, 1 turn in 20
 * calibres, ISA sea level, the Mach-2.00 row of m107_aero.csv (held to
 * Mach 2.010). */
static void m107_groups(coning_bal_groups *g, double theta)
{
  const double d = 0.155;
  const coning_bal_body b = {43.0, d, M_PI * d * d / 4, 0.144, 1.216};
  coning_air air;
  coning_isa(0.0, &air);
  const coning_bal_flight f = {
      air.rho, 684.0, coning_twist_spin_cal(684.0, 20.0, d), 9.80665, theta};
  double c[CONING_AERO_NCOEF];
  coefs(c, 0.294, 2.453, 3.013, -7.65, 0.194);
  coning_bal_groups_eval(&b, c, 0, &f, g);
}

static void test_m107(void)
{
  coning_bal_groups g;
  m107_groups(&g, M_PI / 4);
  /* R1/R5: a python (numpy) evaluation of the same formulas made for the
   * issue, 7 digits printed;
   * the same formulas in double: bar 1e-6 on the printed rounding */
  CHECK_REL(g.P, 3.720307e-02, 1e-6);
  CHECK_REL(g.M, 1.066400e-04, 1e-6);
  CHECK_REL(g.H, 3.607033e-04, 1e-6);
  CHECK_REL(g.T, 1.601748e-04, 1e-6);
  CHECK_ABS(coning_bal_sg(g.P, g.M), 3.2447, 0.5e-4);
  CHECK_ABS(coning_bal_sd(g.H, g.T), 0.8881, 0.5e-4);
  double re[2], im[2];
  coning_bal_roots(g.P, g.M, g.H, g.T, g.E, re, im);
  CHECK_REL(re[0], -2.046115e-4, 1e-6);
  CHECK_REL(im[0], 3.407232e-2, 1e-6);
  CHECK_REL(re[1], -1.560918e-4, 1e-6);
  CHECK_REL(im[1], 3.130750e-3, 1e-6);
  /* per second (x V/d, R5: McCoy's closed forms): 150.36 and 13.81
   * rad/s, -0.903 and -0.689 1/s */
  const double vd = 684.0 / 0.155;
  double mphi[2], mlam[2];
  coning_bal_mccoy(g.P, g.M, g.H, g.T, mphi, mlam);
  CHECK_ABS(mphi[0] * vd, 150.36, 0.005);
  CHECK_ABS(mphi[1] * vd, 13.81, 0.005);
  CHECK_ABS(mlam[0] * vd, -0.903, 0.0005);
  CHECK_ABS(mlam[1] * vd, -0.689, 0.0005);
  /* yaw of repose at theta = 45 deg: 0.0459 deg; the classical form is
   * 2 I_x p g cos(theta)/(rho S d V^3 C_Ma), algebraically P G/M */
  const double d = 0.155, S = M_PI * d * d / 4;
  const double p = 2 * M_PI * 684.0 / (20 * d);
  coning_air air;
  coning_isa(0.0, &air);
  CHECK_ABS(coning_bal_repose_classical(&g) * 180 / M_PI, 0.0459, 0.5e-4);
  CHECK_REL(coning_bal_repose_classical(&g),
            2 * 0.144 * p * 9.80665 * cos(M_PI / 4) /
                (air.rho * S * d * pow(684.0, 3) * 3.013),
            1e-13);
  double rr, rd;
  coning_bal_repose(&g, &rr, &rd);
  /* right of the trajectory and slightly up (docs/projectile.md):
   * xi_R = PG/(M + iPT): Re = PG M/(M^2 + P^2T^2), Im = -PG PT/(...) */
  const double den = g.M * g.M + g.P * g.P * g.T * g.T;
  CHECK_REL(rr, g.P * g.G * g.M / den, 1e-14);
  CHECK_REL(rd, -g.P * g.G * g.P * g.T / den, 1e-14);
  CHECK(rr > 0 && rd < 0, "right and up");
  /* the drag term: without -C_D* in H the fast arm is 6.2 % more damped
   * (docs/projectile.md sec. 11, the "7 % off") */
  double re0[2], im0[2];
  coning_bal_roots(g.P, g.M, g.H + g.CD_s, g.T, 0.0, re0, im0);
  double lam[2], phi[2], lam0[2];
  coning_bal_mccoy(g.P, g.M, g.H, g.T, phi, lam);
  coning_bal_mccoy(g.P, g.M, g.H + g.CD_s, g.T, phi, lam0);
  CHECK_ABS(100 * (lam[0] / lam0[0] - 1), -6.2, 0.05);
  CHECK(re0[0] < re[0], "drag reduces the fast-arm damping");
  /* spin decay with C_lp = -0.0105: -3.14e-6 per calibre */
  coning_bal_body b = {43.0, d, S, 0.144, 1.216};
  CHECK_REL(coning_spin_decay_rate(&b, 1.225, 684.0, -0.0105) * d / 684.0,
            b.m * d * d / b.I_x * (1.225 * S * d / (2 * b.m)) * -0.0105, 1e-14);
  CHECK_ABS(b.m * d * d / b.I_x * (1.225 * S * d / (2 * b.m)) * -0.0105,
            -3.14e-6, 0.005e-6);
}

static void test_order(void)
{
  coning_bal_groups g;
  m107_groups(&g, 0.0);
  double dl[3], dp[3];
  for (int j = 0; j < 3; j++) {
    const double e = ldexp(1.0, -j); /* H, T scaled by 1, 1/2, 1/4 */
    double re[2], im[2], phi[2], lam[2], pphi, plam;
    coning_bal_roots(g.P, g.M, e * g.H, e * g.T, 0.0, re, im);
    coning_bal_mccoy(g.P, g.M, e * g.H, e * g.T, phi, lam);
    coning_bal_mccoy_error(g.P, g.M, e * g.H, e * g.T, &pphi, &plam);
    dl[j] = re[0] - lam[0];
    dp[j] = im[0] - phi[0];
    /* the leading terms predict exact - McCoy to the next order,
     * O((H/D)^2) ~ 1e-4 here: bar 1e-3 */
    CHECK_REL(dl[j], plam, 1e-3);
    CHECK_REL(dp[j], pphi, 1e-3);
    CHECK_REL(re[1] - lam[1], -dl[j], 1e-6);
    CHECK_REL(im[1] - phi[1], -dp[j], 1e-6);
    /* sums are exact in both: lambda_F + lambda_S = -H, phi'_F + phi'_S = P
     * (bar: rounding of terms 100x larger than the sums' parts) */
    CHECK_REL(re[0] + re[1], -e * g.H, 1e-12);
    CHECK_REL(lam[0] + lam[1], -e * g.H, 1e-14);
    CHECK_REL(im[0] + im[1], g.P, 1e-14);
    CHECK_REL(phi[0] + phi[1], g.P, 1e-14);
  }
  /* third order in lambda, second in phi': ratios 8 and 4 */
  CHECK_ABS(dl[0] / dl[1], 8.0, 0.05);
  CHECK_ABS(dl[1] / dl[2], 8.0, 0.05);
  CHECK_ABS(dp[0] / dp[1], 4.0, 0.03);
  CHECK_ABS(dp[1] / dp[2], 4.0, 0.03);
  CHECK_REL(dl[0], -1.6185e-9, 1e-4); /* docs/projectile.md sec. 11 */
  CHECK_REL(dp[0], -1.0322e-6, 1e-4);
}

static void test_eig(void)
{
  coning_err err;
  coning_bal_groups g;
  m107_groups(&g, 0.0);
  g.E = 0.013 * g.M; /* any E: the matrix carries it */
  double a[16], wr[4], wi[4], re[2], im[2];
  coning_bal_matrix(&g, a);
  CHECK_OK(coning_eig(4, a, wr, wi, NULL, &err), &err);
  coning_bal_roots(g.P, g.M, g.H, g.T, g.E, re, im);
  /* each root (and its conjugate) among the eigenvalues; bar 1e-12 of
   * |sigma| (backward-stable dgeev on a matrix of norm ~P) */
  for (int j = 0; j < 2; j++)
    for (int c = -1; c <= 1; c += 2) {
      double best = INFINITY;
      for (int k = 0; k < 4; k++)
        best = fmin(best, hypot(wr[k] - re[j], wi[k] - c * im[j]));
      CHECK(best < 1e-12 * hypot(re[j], im[j]), "root %d (%+d): %.3g", j, c,
            best);
    }
}

/* ---- R9: the criterion is the exact boundary of the roots ---- */
typedef struct {
  double P, M, H, T, E;
  int var; /* 0: vary P, 1: vary T */
} bnd;

static double growth(double x, void *vp)
{
  bnd *b = vp;
  double re[2], im[2];
  coning_bal_roots(b->var == 0 ? x : b->P, b->M, b->H, b->var == 1 ? x : b->T,
                   b->E, re, im);
  return fmax(re[0], re[1]);
}

static double brent(bnd *b, double lo, double hi)
{
  gsl_function F = {growth, b};
  gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  double r = NAN;
  if (gsl_root_fsolver_set(s, &F, lo, hi) == GSL_SUCCESS)
    for (int it = 0; it < 200; it++) {
      gsl_root_fsolver_iterate(s);
      r = gsl_root_fsolver_root(s);
      if (gsl_root_test_interval(gsl_root_fsolver_x_lower(s),
                                 gsl_root_fsolver_x_upper(s), 0,
                                 1e-14) == GSL_SUCCESS)
        break;
    }
  gsl_root_fsolver_free(s);
  return r;
}

static void test_boundaries(void)
{
  coning_bal_groups g;
  m107_groups(&g, 0.0);
  /* spin sweep at three S_d: the neutral P where 1/S_g = S_d (2 - S_d)
   * (bar 1e-10: Brent to 1e-14, the roots to rounding) */
  const double Ts[] = {g.T, 0.25 * g.H, 0.9 * g.H};
  for (int j = 0; j < 3; j++) {
    bnd b = {g.P, g.M, g.H, Ts[j], 0.0, 0};
    const double Sd = coning_bal_sd(g.H, Ts[j]);
    const double Pc = sqrt(4 * g.M * coning_bal_sg_required(Sd));
    CHECK_REL(brent(&b, 0.5 * Pc, 2 * Pc), Pc, 1e-10);
  }
  /* the value from the groups rounded to 7 digits: bar 1e-6 */
  CHECK_REL(sqrt(4 * g.M * coning_bal_sg_required(coning_bal_sd(g.H, g.T))),
            2.078380389692e-02, 1e-6);
  /* the gyroscopic boundary: with S_d = 1 the roots cross exactly at
   * S_g = 1 */
  bnd b1 = {g.P, g.M, g.H, 0.5 * g.H, 0.0, 0};
  CHECK_REL(brent(&b1, 0.5 * sqrt(4 * g.M), 1.5 * sqrt(4 * g.M)), sqrt(4 * g.M),
            1e-10);
  /* Magnus sweep at the muzzle spin: the two S_d of the parabola */
  const double Sg = coning_bal_sg(g.P, g.M);
  for (int sgn = -1; sgn <= 1; sgn += 2) {
    const double Sdb = 1 + sgn * sqrt(1 - 1 / Sg), Tb = Sdb * g.H / 2;
    bnd b = {g.P, g.M, g.H, g.T, 0.0, 1};
    CHECK_REL(brent(&b, Tb - 0.2 * g.H, Tb + 0.2 * g.H), Tb, 1e-10);
  }
  /* with E the boundary moves to M + E; with M alone it would be 5e-3 off */
  bnd be = {g.P, g.M, g.H, g.T, 0.01 * g.M, 0};
  const double Sd = coning_bal_sd(g.H, g.T);
  const double Pe = sqrt(4 * (g.M + be.E) * coning_bal_sg_required(Sd));
  const double Px = brent(&be, 0.5 * Pe, 2 * Pe);
  CHECK_REL(Px, Pe, 1e-10);
  CHECK(fabs(Px / sqrt(4 * g.M * coning_bal_sg_required(Sd)) - 1) > 4e-3,
        "E moves the boundary");
  /* McCoy's first-order lambda is zero on the same boundary */
  double phi[2], lam[2];
  const double Pc = sqrt(4 * g.M * coning_bal_sg_required(Sd));
  coning_bal_mccoy(Pc, g.M, g.H, g.T, phi, lam);
  CHECK(fabs(fmax(lam[0], lam[1])) < 1e-14 * g.H, "first-order lambda %g",
        fmax(lam[0], lam[1]));
  CHECK(!coning_bal_stable(2.0, 1.0, -1e-9), "H <= 0 is unstable");
  CHECK(coning_bal_sg_required(2.0) == INFINITY &&
            coning_bal_sg_required(-0.1) == INFINITY,
        "S_d outside (0, 2): no spin helps");
}

static void test_epicycle(void)
{
  coning_err err;
  coning_bal_groups g;
  m107_groups(&g, 0.7);
  g.E = 0.01 * g.M, g.F_im = 0.3 * g.F_re; /* exercise every term */
  coning_bal_epicycle e;
  const double x0r = 0.003, x0i = -0.002, d0r = 1.1e-4, d0i = -2.7e-4;
  CHECK_OK(coning_bal_epicycle_init(&g, x0r, x0i, d0r, d0i, &e, &err), &err);
  /* it satisfies the equation: xi'' from the closed form (analytic,
   * sum K sigma^2 e^{sigma s}) against the right-hand side; and the
   * initial values. Bar 1e-12 of the terms' size. */
  const double complex sF = e.sF_re + CI * e.sF_im, sS = e.sS_re + CI * e.sS_im;
  const double complex KF = e.KF_re + CI * e.KF_im, KS = e.KS_re + CI * e.KS_im;
  for (double s = 0; s < 3000; s += 291.3) {
    double xr, xi;
    coning_bal_epicycle_eval(&e, s, &xr, &xi);
    const double complex x = xr + CI * xi;
    const double complex d1 = KF * sF * cexp(sF * s) + KS * sS * cexp(sS * s);
    const double complex d2 =
        KF * sF * sF * cexp(sF * s) + KS * sS * sS * cexp(sS * s);
    const double complex res = d2 + (g.H - CI * g.P) * d1 -
                               (g.M + CI * g.P * g.T + g.E) * x -
                               (g.F_re + CI * g.F_im);
    const double scale = cabs(d2) + g.P * cabs(d1) + g.M * cabs(x);
    CHECK(cabs(res) < 1e-12 * scale, "residual %.3g at s = %g", cabs(res), s);
    if (s == 0) {
      CHECK_ABS(xr, x0r, 1e-17);
      CHECK_ABS(xi, x0i, 1e-17);
      CHECK_ABS(creal(d1), d0r, 1e-18);
      CHECK_ABS(cimag(d1), d0i, 1e-18);
    }
  }
}

/* ---- R12: BRL-MR-3476 Table 5 from Table 3 ---- */
static void test_brl3476(void)
{
  /* per round: Mach, C_D, C_Ma, C_La, C_Mpa, C_Mq + C_Mad (Table 3) and
   * published S_g, S_d, lambda_F, lambda_S (Table 5, 1e-3 per calibre) */
  static const struct {
    const char *bullet;
    int round;
    double CD, CMa, CLa, CMpa, CMq, Sg, Sd, lF, lS;
  } r[] = {
      {"M855", 16222, .3039, 2.40, 2.61, .10, -5.52, 2.49, .81, -.118, -.072},
      {"M855", 16229, .3851, 2.64, 2.59, .06, -4.99, 2.29, .77, -.115, -.062},
      {"M855", 16238, .4826, 2.85, 2.14, -.59, 1.27, 2.19, -11.60, -.109, .096},
      {"M855", 16243, .2918, 2.67, 1.85, -.47, .00, 2.18, -2.87, -.113, .076},
      {"SS109", 16220, .2857, 2.55, 2.82, -.03, -6.42, 2.56, .51, -.179, -.044},
      {"SS109", 16230, .3730, 2.77, 2.67, .04, -5.02, 2.36, .73, -.125, -.060},
      {"SS109", 16238, .4614, 2.97, 2.15, -.31, -3.15, 2.24, -.26, -.167, .040},
      {"SS109", 16246, .2204, 3.05, 1.61, -.16, -.22, 2.06, .19, -.036, .001},
  };
  /* Table 1 (SI): m, I_x, I_y; d = 5.69 mm; range air 1.225 kg/m^3
   * (assumed: not in the transcription) */
  const double d = 5.69e-3, S = M_PI * d * d / 4;
  const coning_bal_body m855 = {4.05e-3, d, S, 0.1426e-7, 1.150e-7};
  const coning_bal_body ss109 = {4.03e-3, d, S, 0.1425e-7, 1.112e-7};
  double pdV[2] = {NAN, NAN};
  for (size_t i = 0; i < sizeof r / sizeof *r; i++) {
    const int k = r[i].bullet[0] == 'S';
    const coning_bal_body *b = k ? &ss109 : &m855;
    double c[CONING_AERO_NCOEF];
    coefs(c, r[i].CD, r[i].CLa, r[i].CMa, r[i].CMq, r[i].CMpa);
    /* the twist is not transcribed: p d/V from the first round's S_g
     * (7.15 in/turn M855, 6.95 SS109: the 1:7 barrel) */
    coning_bal_flight f = {1.225, 1.0, 1.0, 0.0, 0.0};
    coning_bal_groups g;
    if (isnan(pdV[k])) {
      f.p = 1.0 / d;
      coning_bal_groups_eval(b, c, 0, &f, &g);
      pdV[k] = sqrt(4 * g.M * r[i].Sg) / g.P;
    }
    f.p = pdV[k] / d;
    coning_bal_groups_eval(b, c, 0, &f, &g);
    const double Sg = coning_bal_sg(g.P, g.M), Sd = coning_bal_sd(g.H, g.T);
    double phi[2], lam[2];
    coning_bal_mccoy(g.P, g.M, g.H, g.T, phi, lam);
    /* bars (R12): S_g 5 % (the first round fixes the twist, the others test
     * C_Ma); lambda 8 % or 0.005e-3 (3 printed digits, the assumed rho,
     * lambda ~ rho); S_d 0.05, except where a small H makes 2T/H
     * ill-conditioned (M855 16238 and 16243, where C_Mq + C_Mad = 1.27 and
     * 0.00: H is 3 % and 18 % of round 16222's). For those two the
     * published table is itself inconsistent at that level: its S_d from
     * its own lambdas is -10.6 and -2.76 against the printed -11.6 and
     * -2.87; there: the sign, |S_d| > 1 and 12 % */
    CHECK_REL(Sg, r[i].Sg, 0.05);
    for (int j = 0; j < 2; j++) {
      const double want = (j ? r[i].lS : r[i].lF) * 1e-3;
      CHECK(fabs(lam[j] - want) <= fmax(0.08 * fabs(want), 0.005e-3),
            "%s %d lambda_%c %.4g, published %.4g", r[i].bullet, r[i].round,
            j ? 'S' : 'F', lam[j], want);
    }
    if ((r[i].round == 16238 || r[i].round == 16243) && !k) {
      CHECK(Sd < -1 && (r[i].round == 16243 ? fabs(Sd / r[i].Sd - 1) < 0.12
                                            : Sd < -10),
            "M855 %d S_d %g (published %g)", r[i].round, Sd, r[i].Sd);
    } else
      CHECK_ABS(Sd, r[i].Sd, 0.05);
    CHECK(coning_bal_stable(Sg, Sd, g.H) == (r[i].lS < 0), "%s %d verdict",
          r[i].bullet, r[i].round);
  }
  CHECK_ABS(2 * M_PI / pdV[0] * d / 0.0254, 7.15, 0.005);
  CHECK_ABS(2 * M_PI / pdV[1] * d / 0.0254, 6.95, 0.005);
}

/* ---- R14: BRL MR-1582, three full-scale M107 rounds at Mach 0.79 ---- */
static void test_brl1582(void)
{
  /* Table I mass properties (95.8 lb, k_a^-2 = 7.10, k_t^-2 = 0.81), twist
   * 1 in 25 (the report's guns), rho 1.225 (assumed); C_La = C_Na - C_D */
  const double d = 0.155, m = 95.8 * 0.45359237;
  const coning_bal_body b = {m, d, M_PI * d * d / 4, m * d * d / 7.10,
                             m * d * d / 0.81};
  static const struct {
    int round;
    double CD, CMa, CNa, CMq, CMpa[2], Sg, Sd[2];
  } r[] = {
      {4818, .1477, 3.51, 1.62, -9.7, {-.36, -.56}, 1.754, {-.236, -.545}},
      {4819, .1413, 3.74, 1.57, -9.9, {-.38, -.58}, 1.646, {-.273, -.578}}};
  for (int i = 0; i < 2; i++)
    for (int j = 0; j < 2; j++) { /* both readings of the C_Mpa digits */
      double c[CONING_AERO_NCOEF];
      coefs(c, r[i].CD, r[i].CNa - r[i].CD, r[i].CMa, r[i].CMq, r[i].CMpa[j]);
      const coning_bal_flight f = {1.225, 1.0, 2 * M_PI / 25 / d, 0, 0};
      coning_bal_groups g;
      coning_bal_groups_eval(&b, c, 0, &f, &g);
      const double Sg = coning_bal_sg(g.P, g.M), Sd = coning_bal_sd(g.H, g.T);
      double re[2], im[2];
      coning_bal_roots(g.P, g.M, g.H, g.T, g.E, re, im);
      /* a python check's values to their 3 printed decimals */
      CHECK_ABS(Sg, r[i].Sg, 0.0005);
      CHECK_ABS(Sd, r[i].Sd[j], 0.0005);
      /* the report: "dynamically unstable in the subsonic region at 1/25":
       * the slow arm grows */
      CHECK(!coning_bal_stable(Sg, Sd, g.H) && re[1] > 0 && re[0] < 0,
            "round %d: slow arm unstable", r[i].round);
    }
}

/* ---- R13: McCoy's 105 mm M1, muzzle S_g 3.1 (1/18) and 1.6 (1/25) ---- */
static void test_m1(void)
{
  coning_err err;
  coning_table *t = malloc(sizeof *t);
  CHECK_OK(
      coning_table_read(
          t, CONING_SOURCE_DIR "/examples/projectile/m1_105_mccoy.csv", &err),
      &err);
  const int kc = coning_table_find(t, "CMa0");
  const double *y[1] = {t->v[kc]};
  /* the merged table is the book's piecewise-linear data on a finer grid:
   * linear interpolation returns the book's values */
  coning_interp *w =
      coning_interp_alloc(t->nrows, t->v[0], 1, y, CONING_INTERP_LINEAR, &err);
  const double d = 0.1048;
  const coning_bal_body b = {14.97, d, M_PI * d * d / 4, 0.02326, 0.23118};
  coning_air air;
  coning_isa(0, &air);
  const double twist[] = {18, 18, 25, 25}, V[] = {205, 493, 205, 493},
               pub[] = {3.1, 3.1, 1.6, 1.6};
  for (int i = 0; i < 4; i++) {
    double CMa;
    coning_interp_eval(w, V[i] / air.a, &CMa);
    double c[CONING_AERO_NCOEF];
    coefs(c, 0.124, 1.6, CMa, -3.15, 0.0);
    const coning_bal_flight f = {
        air.rho, V[i], coning_twist_spin_cal(V[i], twist[i], d), 0, 0};
    coning_bal_groups g;
    coning_bal_groups_eval(&b, c, 0, &f, &g);
    /* printed to 2 digits: bar 0.05 */
    CHECK_ABS(coning_bal_sg(g.P, g.M), pub[i], 0.05);
  }
  coning_interp_free(w);
  free(t);
}

/* ---- R10: seed 003's missile_linear is the case C_D = G = 0 ---- */
static void seed_case(coning_missile_params *p, int finned)
{
  const coning_model *m = &coning_model_missile_linear;
  memset(p, 0, sizeof *p);
  coning_params_defaults(m->params, m->nparams, p);
  if (finned) { /* examples/coning/missile_finned.yaml */
    p->m = 100, p->I = 60, p->I_x = 0.9, p->u = 600, p->p = 2 * M_PI * 3;
    p->rho = 0.5, p->d = 0.25, p->x_s = 0.375, p->C_Lalpha = 10;
    p->C_mq = -500, p->C_madot = -100, p->C_npa = 20;
  } else { /* examples/coning/missile_magnus.yaml */
    p->m = 43, p->I = 1.73, p->I_x = 0.144, p->u = 560, p->p = 1135.03;
    p->rho = 1.225, p->d = 0.155, p->C_malpha = 3.9, p->C_Lalpha = 2.3;
    p->C_mq = -9, p->C_madot = -3, p->C_npa = 1;
  }
}

static void test_seed(void)
{
  coning_err err;
  for (int finned = 0; finned < 2; finned++) {
    coning_missile_params sp;
    seed_case(&sp, finned);
    CHECK_OK(coning_missile_derive(&sp, &err), &err);
    const double d = sp.d, u = sp.u;
    const coning_bal_body b = {sp.m, d, M_PI * d * d / 4, sp.I_x, sp.I};
    const coning_bal_flight f = {sp.rho, u, sp.p, 0.0, 0.0};
    double c[CONING_AERO_NCOEF];
    /* the seed's C_malpha (< 0 stable) has the BRL sign of C_Ma; x_s gives
     * C_Ma = -x_s C_La/d; rates per q d/2u halve */
    const double CMa = finned ? -sp.x_s * sp.C_Lalpha / d : sp.C_malpha;
    coefs(c, 0.0, sp.C_Lalpha, CMa, 0.5 * (sp.C_mq + sp.C_madot),
          0.5 * sp.C_npa);
    c[CONING_AERO_CMQ] = 0.5 * sp.C_mq;
    c[CONING_AERO_CMAD] = 0.5 * sp.C_madot;
    coning_bal_groups g;
    coning_bal_groups_eval(&b, c, 1, &f, &g);
    double re[2], im[2];
    coning_bal_roots(g.P, g.M, g.H, g.T, g.E, re, im);
    /* exact roots x u/d = the seed's exact roots (bar 1e-13: a handful of
     * roundings in the conversion; a python check measured 2e-16) */
    for (int j = 0; j < 2; j++) {
      const double complex a = (re[j] + CI * im[j]) * u / d;
      const double complex s = sp.s_re[j] + CI * sp.s_im[j];
      CHECK(cabs(a - s) <= 1e-13 * cabs(s),
            "%s root %d: %.15g%+.15gi vs "
            "%.15g%+.15gi",
            finned ? "finned" : "magnus", j, creal(a), cimag(a), creal(s),
            cimag(s));
    }
    /* McCoy's closed forms (E dropped) x u/d are the seed's Eqs. (36) and
     * (45): psi-dot = phi' u/d, lambda(seed, > 0 damps) = -lambda u/d */
    double phi[2], lam[2];
    coning_bal_mccoy(g.P, g.M, g.H, g.T, phi, lam);
    if (finned) {
      /* statically stable: both arms real; the seed's - mode precesses
       * backwards (psi_m < 0), McCoy's slow arm likewise */
      CHECK(coning_bal_sg(g.P, g.M) < 0, "finned: S_g < 0");
    }
    CHECK_REL(phi[0] * u / d, sp.psi_p, 1e-13);
    CHECK_REL(phi[1] * u / d, sp.psi_m, 1e-13);
    CHECK_REL(-lam[0] * u / d, sp.lambda_p, 1e-13);
    CHECK_REL(-lam[1] * u / d, sp.lambda_m, 1e-13);
    if (!finned) {
      CHECK_ABS(coning_bal_sg(g.P, g.M), 1.76198, 0.5e-5);
      CHECK_ABS(coning_bal_sd(g.H, g.T), 2.00141, 0.5e-5);
      CHECK(coning_bal_sg_required(coning_bal_sd(g.H, g.T)) == INFINITY,
            "S_d > 2: no spin stabilises it");
    } else {
      CHECK_ABS(coning_bal_sd(g.H, g.T), 3.85185, 0.5e-5);
    }
  }
}

int main(void)
{
  gsl_set_error_handler_off();
  test_mccoy_1011();
  test_m107();
  test_order();
  test_eig();
  test_boundaries();
  test_epicycle();
  test_brl3476();
  test_brl1582();
  test_m1();
  test_seed();
  return check_report("linear_theory_test");
}
