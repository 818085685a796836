/* tests/flex_calibrated_test.c -- the calibrated representative appendage
 * `builtin:calibrated` of seed 002 (Gale & Likins), docs/flexible.md "The
 * calibrated appendage".
 *
 * Three free parameters (mast length, reflector axial inertia, its split
 * between the transverse axes) are fitted to three printed numbers, the
 * spinning appendage frequencies of Table 3 (2.67, 3.01, 19.42 Hz). The
 * test repeats the fit with GSL multiroot from a distant start and checks
 * it lands on the constants compiled into the builtin; every other printed
 * number is then a prediction, checked against the paper with the
 * tolerance argued at each check. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_multiroots.h>
#include <gsl/gsl_poly.h>
#include <gsl/gsl_vector.h>
#include "check.h"
#include "flex_deck.h"
#include "coning/analysis.h"
#include "coning/flex.h"

static coning_units *U;

#define SLUGFT2 1.3558179483314004
#define HZ      (2.0 * M_PI)
#define ARCSEC  (180.0 / M_PI * 3600.0)

static int setup(coning_case *c, const char *extra, coning_err *err)
{
  return flex_case(c, U, "flex_calibrated_test", err,
                   FLEX_T1_DAMPER
                   "  appendage: \"builtin:calibrated\"\n"
                   "%sanalysis: stability\nrun:\n  plots: false\n",
                   extra);
}

static void teardown(coning_case *c)
{
  flex_case_close(c);
}

/* The appendage modes of p above 1 Hz (bending pair, torsion), ascending:
 * frequency (Hz) and damping ratio. Returns how many were found. */
static size_t app_modes(const coning_flex_params *p, double f[3], double z[3],
                        coning_err *err)
{
  coning_flex_mode m[128];
  size_t nm = 0, nz = 0, k = 0;
  double mr;
  if (tflex_modes(p, m, &nm, &nz, &mr, err)) return 0;
  for (size_t i = 0; i < nm && k < 3; i++)
    if (m[i].freq > HZ && m[i].kind == CONING_FLEX_MODE_APPENDAGE) {
      f[k] = m[i].freq / HZ;
      z[k] = m[i].zeta;
      k++;
    }
  return k;
}

/* ---- the calibration ------------------------------------------------------
 * x = (length m, J_axial slug ft^2, s); residuals f/f_paper - 1 of the
 * three Table 3 frequencies. */
static const double F3[3] = {2.67, 3.01, 19.42}; /* Table 3, theta_ps = 0 */

/* I33 - Gr = 400 slug ft^2 less the mast's own axial inertia 6.9 slug x
 * (0.5 ft)^2 */
#define JAX_MAX (400.0 - 6.9 * 0.25)

typedef struct {
  coning_flex_params *p;
  coning_store *store; /* the case's: keeps each trial appendage */
  coning_err *err;
} fitctx;

/* A new appendage 1 for p: immutable data, so it joins the case's store
 * (the one p's other appendages live in) rather than replacing one. */
static int use_app(coning_flex_params *p, coning_store *store,
                   coning_appendage *a, coning_err *err)
{
  if (coning_store_add(store, a, (void (*)(void *))coning_appendage_free, err))
    return err->code;
  p->app[0] = a;
  return coning_flex_rederive(p, err);
}

static int set_app(coning_flex_params *p, coning_store *store,
                   const double x[3], coning_err *err)
{
  coning_cantilever cc;
  coning_cantilever_calibrated_set(&cc, x[0], x[1] * SLUGFT2, x[2]);
  coning_appendage *a = NULL;
  if (coning_appendage_cantilever(&a, &cc, err)) return err->code;
  return use_app(p, store, a, err);
}

static int fit_f(const gsl_vector *xv, void *vp, gsl_vector *r)
{
  fitctx *c = vp;
  /* x[1] = ln of the despun axial inertia left outside the appendage (the
   * rigid platform's), so that J_axial < I33 - Gr - the mast's 1.725 slug
   * ft^2 on every trial step */
  const double x[3] = {gsl_vector_get(xv, 0),
                       JAX_MAX - exp(gsl_vector_get(xv, 1)),
                       gsl_vector_get(xv, 2)};
  if (!(x[0] > 0.5 && x[0] < 5 && x[1] > 1 && x[2] > 0 && x[2] < 1))
    return GSL_EDOM;
  if (set_app(c->p, c->store, x, c->err)) {
    printf("set_app(%g, %g, %g): %s\n", x[0], x[1], x[2], c->err->msg);
    return GSL_EDOM;
  }
  double f[3], z[3];
  if (app_modes(c->p, f, z, c->err) != 3) {
    printf("modes(%g, %g, %g): %s\n", x[0], x[1], x[2], c->err->msg);
    return GSL_EDOM;
  }
  for (int i = 0; i < 3; i++)
    gsl_vector_set(r, (size_t)i, f[i] / F3[i] - 1.0);
  return GSL_SUCCESS;
}

static void test_fit(void)
{
  coning_err err = {0};
  coning_case c;
  if (setup(&c, "", &err)) {
    CHECK(0, "setup: %s", err.msg);
    return;
  }
  coning_flex_params *p = c.p;
  /* the compiled-in constants reproduce the three fitted numbers: rounded
   * to 8 digits, they move the roots by at most 1.5e-7 relative */
  double f[3], z[3];
  CHECK(app_modes(p, f, z, &err) == 3, "modes: %s", err.msg);
  for (int i = 0; i < 3; i++)
    CHECK_REL(f[i], F3[i], 1e-6);
  /* the fit again, from the baseline's geometry (L 2.048 m, 380 slug ft^2,
   * axisymmetric s = 0.5 would leave the Jacobian singular in s: start
   * at 0.6) */
  fitctx fc = {p, c.store, &err};
  gsl_multiroot_function F = {fit_f, 3, &fc};
  gsl_vector *x = gsl_vector_alloc(3);
  gsl_vector_set(x, 0, 2.0476);
  gsl_vector_set(x, 1, log(18.3)); /* the baseline's residual */
  gsl_vector_set(x, 2, 0.6);
  gsl_multiroot_fsolver *s =
      gsl_multiroot_fsolver_alloc(gsl_multiroot_fsolver_hybrids, 3);
  int st = gsl_multiroot_fsolver_set(s, &F, x);
  int it = 0;
  while (st == GSL_SUCCESS && it++ < 100) {
    st = gsl_multiroot_fsolver_iterate(s);
    if (st) break;
    st = gsl_multiroot_test_residual(s->f, 1e-10);
    if (st == GSL_SUCCESS) break;
    if (st == GSL_CONTINUE) st = GSL_SUCCESS;
  }
  CHECK(st == GSL_SUCCESS, "multiroot: %s after %d iterations",
        gsl_strerror(st), it);
  const double L = gsl_vector_get(s->x, 0),
               Jax = JAX_MAX - exp(gsl_vector_get(s->x, 1)),
               sh = gsl_vector_get(s->x, 2);
  printf(
      "fit: L = %.9f m, J_axial = %.7f slug ft^2, s = %.8f (%d iterations)\n",
      L, Jax, sh, it);
  /* the builtin's constants are this root rounded (docs/flexible.md) */
  coning_cantilever cc;
  coning_cantilever_calibrated(&cc);
  CHECK_REL(cc.length, L, 1e-6);
  CHECK_REL(cc.tip_J_axial / SLUGFT2, Jax, 1e-6);
  CHECK_REL(cc.tip_J_trans2 / cc.tip_J_axial, sh, 1e-6);
  gsl_multiroot_fsolver_free(s);
  gsl_vector_free(x);
  teardown(&c);
}

/* Frequency (rad/s) and damping ratio of the root dominated by eta_k. */
static int eta_mode(const coning_flex_params *p, size_t k, double *w, double *z,
                    coning_err *err)
{
  coning_flex_mode m[128];
  size_t nm = 0, nz = 0;
  double mr;
  if (tflex_modes(p, m, &nm, &nz, &mr, err)) return err->code;
  for (size_t i = 0; i < nm; i++)
    if (m[i].kind == CONING_FLEX_MODE_APPENDAGE &&
        m[i].coord == (int)(p->i_eta + k)) {
      *w = m[i].freq;
      *z = m[i].zeta;
      return CONING_OK;
    }
  return coning_errf(err, CONING_ENUMERIC, "no root dominated by eta%zu",
                     k + 1);
}

/* Roots V = w/sigma of the two-plane gyrostat: the simplified model of
 * 002 Eqs. (15)-(22) with unequal modal inertias in the two planes,
 * x (1 - x/ja)(1 - x/jb) = p^2 (1 - x)^2, x = V^2 (it reduces to Eq. 22
 * for ja = jb). Descending. */
static void two_plane(double pp, double ja, double jb, double V[3])
{
  const double P = ja * jb, S = ja + jb;
  double x[3];
  int nr = gsl_poly_solve_cubic(-(S + pp * pp * P), P * (1 + 2 * pp * pp),
                                -pp * pp * P, &x[0], &x[1], &x[2]);
  for (int i = 0; i < 3; i++)
    V[i] = i < nr ? sqrt(x[2 - i]) : NAN;
}

static void test_predictions(void)
{
  coning_err err = {0};
  coning_case c;
  if (setup(&c, "", &err)) {
    CHECK(0, "setup: %s", err.msg);
    return;
  }
  coning_flex_params *p = c.p;
  const coning_appendage *a = p->app[0];
  const size_t N = p->nmodes;
  /* the appendage: 26 sub-bodies, 26.9 slug, fixed-base 2.0/2.0/2.1 Hz,
   * delta 0.01 (Table 1, by construction) */
  CHECK(a->n == 26 && a->nmodes == 3, "n %zu N %zu", a->n, a->nmodes);
  CHECK_REL(a->mass_total, 26.9 * 14.593902937206364, 1e-12);
  CHECK_REL(a->sigma[0], 2.0 * HZ, 1e-9);
  CHECK_REL(a->sigma[1], 2.0 * HZ, 1e-9);
  CHECK_REL(a->sigma[2], 2.1 * HZ, 1e-9);
  CHECK(!strcmp(coning_appendage_label(a, 0), "bend_1") &&
            !strcmp(coning_appendage_label(a, 2), "torsion"),
        "labels %s %s", coning_appendage_label(a, 0),
        coning_appendage_label(a, 2));
  /* the reflector is a physical flat plate: J1 + J2 = J3 */
  coning_cantilever cc;
  coning_cantilever_calibrated(&cc);
  CHECK_REL(cc.tip_J_trans + cc.tip_J_trans2, cc.tip_J_axial, 1e-15);

  double w[3], z[3];
  for (size_t k = 0; k < 3; k++)
    CHECK_OK(eta_mode(p, k, &w[k], &z[k], &err), &err);
  /* mode 1 (vibration in direction 1) is the 3.01-Hz root, as Table 3 and
   * Table 2's V1 = 1.501 > V2 = 1.333 order them (fitted) */
  CHECK_REL(w[0] / HZ, 3.01, 2e-5);
  CHECK_REL(w[1] / HZ, 2.67, 2e-5);

  /* PREDICTION 1, Table 3 damping ratios. Second method: one-mode
   * effective-mass reduction, zeta_spin = delta f_spin/f_fixed (the
   * dissipation 2 delta sigma is unchanged, the effective mass falls by
   * (f_fixed/f_spin)^2); gyroscopic and damper coupling move it < 2 %. */
  for (size_t k = 0; k < 3; k++)
    CHECK_REL(z[k], 0.01 * w[k] / a->sigma[k], 0.02);
  /* against the print (0.015, 0.013, 0.096, two digits): mode 1 within its
   * rounding (+-0.0005); mode 2 0.0136 is 0.0001 past the rounding of 0.013
   * (Table 2's 1.333 vs Table 3's 2.67/2 = 1.335 differ by the same
   * 0.15 %); torsion 0.0929 is 3.3 % low: the printed 0.096 (and 0.046 at
   * 9.27 Hz) imply zeta/delta = f_spin/2.02 Hz, a torsion root mixed with
   * the 2.0-Hz modes, which this uncoupled appendage cannot give
   * (docs/flexible.md) */
  CHECK_ABS(z[0], 0.015, 0.0005);
  CHECK_ABS(z[1], 0.013, 0.0006);
  CHECK_REL(z[2], 0.096, 0.04);

  /* PREDICTION 2, Table 2 complex column. V1, V2 are Table 3's frequencies
   * over 2.0 Hz (1.505, 1.335; printed 1.501, 1.333: the tables differ by
   * 0.3 % between themselves). Second method: the two-plane cubic with
   * the modal inertias C_2k^2 (bend_1 turns about b2) and C_1k^2 (bend_2
   * about b1) of the three modes; the damper, the despin loop and the
   * truncation to these modes make up the rest (< 1 %). */
  const double I = p->I11, pp = p->Gr * p->Omega / (I * a->sigma[0]);
  coning_flex_sys *sy = coning_flex_sys_alloc(p, &err);
  CHECK(sy != NULL, "system: %s", err.msg);
  if (!sy) return;
  const double c1 = sy->C[1 * N + 0], c2 = sy->C[0 * N + 1];
  coning_flex_sys_free(sy);
  const double ja = I / (I - c1 * c1), jb = I / (I - c2 * c2);
  double V[3];
  two_plane(pp, ja, jb, V);
  printf("two-plane: ja %.4f jb %.4f V %.4f %.4f %.4f; full %.4f %.4f\n", ja,
         jb, V[0], V[1], V[2], w[0] / a->sigma[0], w[1] / a->sigma[0]);
  CHECK_REL(w[0] / a->sigma[0], V[0], 0.01);
  CHECK_REL(w[1] / a->sigma[0], V[1], 0.01);
  /* the asymmetry the fit found is what Table 2's pair needs: solving the
   * two-plane cubic for 1.501, 1.333 gives ja = 2.191, jb = 1.809 (docs);
   * ours from the 3.01/2.67 of Table 3: within 2 % */
  CHECK_REL(ja, 2.191, 0.02);
  CHECK_REL(jb, 1.809, 0.02);
  /* V3: the coning root. The printed 0.1003 exceeds p = 0.09997, which no
   * nutation root of an undamped gyrostat with an appendage can (docs);
   * ours is below p, and 2 % below the print */
  coning_flex_mode m[128];
  size_t nm, nz;
  double mr;
  CHECK_OK(tflex_modes(p, m, &nm, &nz, &mr, &err), &err);
  double V3 = NAN;
  for (size_t i = 0; i < nm; i++)
    if (m[i].kind == CONING_FLEX_MODE_NUTATION) V3 = m[i].freq / a->sigma[0];
  CHECK(V3 < pp, "V3 %g must lie below p %g", V3, pp);
  CHECK_REL(V3, 0.1003, 0.025);
  /* stable, four zero roots, as with builtin:baseline */
  CHECK(mr < 0 && nz == 4, "max Re %g, zero roots %zu", mr, nz);

  /* PREDICTION 3, the p = 1 case: sigma1 = sigma2 = Gr Omega/I (0.2 Hz).
   * Paper complex: 2.0, 1.26, 0.76. Ours follows the two-plane cubic
   * (second method, 2 %: at p = 1 the damper, tuned to 1.26 rad/s, sits on
   * the roots) and misses the print's largest root by 25 %: no two-plane
   * cubic with Table 2's ja, jb gives 2.0 (docs) */
  const double wr = p->Gr * p->Omega / I;
  p->sigma_set[0] = p->sigma_set[1] = wr;
  CHECK_OK(coning_flex_rederive(p, &err), &err);
  double V1[3];
  two_plane(1.0, ja, jb, V1);
  CHECK_OK(tflex_modes(p, m, &nm, &nz, &mr, &err), &err);
  double hi = 0, mid = NAN, lo = INFINITY;
  for (size_t i = 0; i < nm; i++) {
    const double v = m[i].freq / wr;
    if (m[i].kind == CONING_FLEX_MODE_NUTATION) hi = v;
    if (m[i].kind == CONING_FLEX_MODE_APPENDAGE && m[i].freq < 2 * wr) {
      if (v < lo) lo = v;
      if (v > 1.05) mid = v;
    }
  }
  printf("p = 1: full %.4f %.4f %.4f, two-plane %.4f %.4f %.4f\n", hi, mid, lo,
         V1[0], V1[1], V1[2]);
  CHECK_REL(hi, V1[0], 0.02);
  CHECK_REL(mid, V1[1], 0.02);
  CHECK_REL(lo, V1[2], 0.02);
  CHECK_REL(mid, 1.26, 0.08);
  CHECK_REL(lo, 0.76, 0.10);
  CHECK(hi > 2.3,
        "p = 1 forward root %g: expected the ~2.5 of the two-plane "
        "cubic, not the printed 2.0",
        hi);
  p->sigma_set[0] = p->sigma_set[1] = NAN;
  CHECK_OK(coning_flex_rederive(p, &err), &err);
  teardown(&c);
}

/* Omega/sigma1 at which spinning bending mode k (eta_k) equals Omega, with
 * sigma1 = sigma2 varied and Omega fixed (002 Figs. 3-4: "the values of
 * the abscissa where the bending frequencies in the system coincide with
 * the spin rates are 1.32 and 1.56"). Bisection on [lo, hi]. */
static double crossing(coning_flex_params *p, size_t k, double lo, double hi,
                       coning_err *err)
{
  double glo = NAN;
  for (int it = 0; it < 60; it++) {
    const double r = it == 0 ? lo : 0.5 * (lo + hi);
    p->sigma_set[0] = p->sigma_set[1] = p->Omega / r;
    double w, z;
    if (coning_flex_rederive(p, err) || eta_mode(p, k, &w, &z, err)) return NAN;
    const double g = w / p->Omega - 1.0;
    if (it == 0) {
      glo = g;
      continue;
    }
    if ((g > 0) == (glo > 0))
      lo = r;
    else
      hi = r;
  }
  return 0.5 * (lo + hi);
}

static void test_resonances(void)
{
  coning_err err = {0};
  coning_case c;
  if (setup(&c, "", &err)) {
    CHECK(0, "setup: %s", err.msg);
    return;
  }
  coning_flex_params *p = c.p;
  const double r1 = crossing(p, 0, 1.0, 2.5, &err);
  const double r2 = crossing(p, 1, 1.0, 2.5, &err);
  printf("resonances: Omega/sigma1 = %.4f (bend_1), %.4f (bend_2)\n", r1, r2);
  /* PREDICTION 4: the print's 1.32 and 1.56 (3 digits). Ours: 1.294 (2 %
   * low) and 1.653 (6 % high); builtin:baseline puts its resonances near
   * 2.2. Tolerances: the measured misses rounded up, so that a drift of
   * the physics shows */
  double lo = fmin(r1, r2), hi = fmax(r1, r2);
  CHECK_REL(lo, 1.32, 0.025);
  CHECK_REL(hi, 1.56, 0.07);
  p->sigma_set[0] = p->sigma_set[1] = NAN;
  CHECK_OK(coning_flex_rederive(p, &err), &err);
  teardown(&c);
}

/* Evidence that Table 3's theta_ps = 0.07 column cannot be met together
 * with its theta_ps = 0 torsion shift in our reading of the tilt (a
 * product of inertia I13 = -(I11 - I33) sin(2 theta_ps)/2 = -72.6 slug
 * ft^2 of the whole vehicle): the mass matrix stays positive definite only
 * if the axial inertia left outside the modes exceeds I13^2 / (I11 - the
 * modal inertia about b1), while 19.42 Hz leaves only ~4.6 slug ft^2. */
static void test_tilt_inconsistent(void)
{
  coning_err err = {0};
  coning_case c;
  if (setup(&c, "  theta_ps: \"0.07 rad\"\n", &err) == CONING_OK) {
    CHECK(0, "theta_ps 0.07 with builtin:calibrated: expected A to be "
             "indefinite");
    teardown(&c);
    return;
  }
  CHECK(strstr(err.msg, "not positive definite") != NULL, "error: %s", err.msg);
  if (setup(&c, "", &err)) {
    CHECK(0, "setup: %s", err.msg);
    return;
  }
  const coning_flex_params *p = c.p;
  const size_t N = p->nmodes;
  double c11 = 0, c33 = 0, c22 = 0;
  coning_flex_sys *sy = coning_flex_sys_alloc(p, &err);
  CHECK(sy != NULL, "system: %s", err.msg);
  for (size_t k = 0; sy && k < N; k++) {
    c11 += sy->C[k] * sy->C[k];
    c22 += sy->C[N + k] * sy->C[N + k];
    c33 += sy->C[2 * N + k] * sy->C[2 * N + k];
  }
  coning_flex_sys_free(sy);
  const double I13 = 0.5 * (p->I11 - p->I33) * sin(0.14);
  const double left = p->I33 - p->Gr - c33, need = I13 * I13 / (p->I11 - c11);
  printf("axial inertia outside the modes %.3f slug ft^2, the tilt needs > "
         "%.3f (modal inertia about b1 %.1f, b2 %.1f)\n",
         left / SLUGFT2, need / SLUGFT2, c11 / SLUGFT2, c22 / SLUGFT2);
  /* the one-mode estimate of what 19.42 Hz leaves, (2.1/19.42)^2 400 =
   * 4.68 slug ft^2, within 5 % of what the fit left */
  CHECK_REL(left / SLUGFT2, 400.0 * pow(2.1 / 19.42, 2), 0.05);
  CHECK(left < need, "left %g need %g", left, need);
  teardown(&c);
}

/* Evidence for point 1 of docs/flexible.md "What no appendage of this class
 * can give": couple bending and torsion by offsetting the mast's elastic
 * axis from its mass axis (ea_offset, along b1: bend_2 couples with
 * torsion). The unbalance response gains theta3, but the torsion root falls
 * away from Table 3's 19.42 Hz as the coupling grows, and gamma stays below
 * theta3 (the reflector, which carries the axial inertia, twists against
 * the platform), whereas the paper prints gamma/theta3 = 4.9. */
static void test_coupling(void)
{
  coning_err err = {0};
  coning_case c;
  if (setup(&c, "  unbalance: \"0.021 slug ft^2\"\n", &err)) {
    CHECK(0, "setup: %s", err.msg);
    return;
  }
  coning_flex_params *p = c.p;
  const double ea[4] = {0.0, 0.02, 0.04, 0.06};
  double fprev = INFINITY, th3prev = -1;
  for (int i = 0; i < 4; i++) {
    coning_cantilever cc;
    coning_cantilever_calibrated(&cc);
    cc.ea_offset = ea[i];
    coning_appendage *a = NULL;
    CHECK_OK(coning_appendage_cantilever(&a, &cc, &err), &err);
    if (!a) break;
    /* still the Table 1 appendage: 2.0/2.0/2.1 Hz after the iterated tune */
    for (int k = 0; k < 3; k++)
      CHECK_REL(a->sigma[k], (k < 2 ? 2.0 : 2.1) * HZ, 1e-9);
    CHECK_OK(use_app(p, c.store, a, &err), &err);
    double f[3], z[3];
    CHECK(app_modes(p, f, z, &err) == 3, "modes: %s", err.msg);
    double yr[64], yi[64];
    CHECK(p->nlin <= 64, "nlin %zu", p->nlin);
    CHECK_OK(tflex_unbalance(p, yr, yi, &err), &err);
    const double th3 = hypot(yr[3], yi[3]) * ARCSEC;
    const double gam =
        hypot(coning_flex_gamma(p, yr), coning_flex_gamma(p, yi)) * ARCSEC;
    printf("ea_offset %.2f m: torsion %.3f Hz, bending %.3f %.3f Hz; "
           "unbalance theta3 %.3g gamma %.3g arcsec\n",
           ea[i], f[2], f[1], f[0], th3, gam);
    if (i == 0) {
      CHECK_REL(f[2], 19.42, 2e-5);
      CHECK(th3 < 1e-9 && gam < 1e-9, "symmetric: theta3 %g gamma %g", th3,
            gam);
    } else {
      CHECK(f[2] < fprev, "torsion %g Hz not below %g at ea_offset %g", f[2],
            fprev, ea[i]);
      CHECK(th3 > th3prev, "theta3 %g not above %g", th3, th3prev);
      CHECK(gam < th3, "gamma %g >= theta3 %g (paper: 4.9 times)", gam, th3);
    }
    fprev = f[2];
    th3prev = th3;
  }
  teardown(&c);
}

int main(void)
{
  coning_err err = {0};
  coning_init();
  U = coning_units_alloc(&err);
  if (!U) {
    fprintf(stderr, "units: %s\n", err.msg);
    return 1;
  }
  test_fit();
  test_predictions();
  test_resonances();
  test_tilt_inconsistent();
  test_coupling();
  coning_units_free(U);
  return check_report("flex_calibrated");
}
