/* tests/linstab_test.c -- the linear-stability engine (coning/linstab.h)
 * against closed forms: the rigid gyrostat spun about its intermediate
 * axis and stabilised by a wheel (Hughes ch. 9, Wie ch. 6; references.md
 * R2), its zero roots, the Jacobian check, and the Floquet monodromy of
 * seed 002's sampled hold against `stability`'s R e^{S dt}. */
#include <math.h>
#include <stdio.h>
#include "check.h"
#include "util.h"
#include "flex_deck.h"
#include "coning/flex.h"
#include "coning/gyrostat.h"
#include "coning/linstab.h"

/* R2: I1, I2, I3 = 120, 100, 70 kg m^2, spin w0 = 0.5 rad/s about b2 (the
 * intermediate axis), wheel C = 0.5 kg m^2 on b2 with relative momentum
 * h = C Omega. Stable (undamped) iff (H - I1 w0)(H - I3 w0) > 0, H = I2 w0
 * + h: h > (I1 - I2) w0 = 10 or h < -(I2 - I3) w0 = -15 N m s. */
#define WHEEL_DECK                                                             \
  "model: gyrostat\n"                                                          \
  "parameters: {J11: 120, J22: 100, J33: 70, rotor_axes: [0, 1, 0],\n"         \
  "             rotor_C: [0.5], cone_axis: [0, 1, 0]}\n"                       \
  "initial: {w: [0, 0.5, 0], rotor_spin: [%.17g]}\n"

static int wheel_eval(coning_linstab *w, tcase *t, double h,
                      const coning_linstab_result **r)
{
  char deck[512];
  snprintf(deck, sizeof deck, WHEEL_DECK, h / 0.5);
  if (tcase_open(t, deck)) return -1;
  return coning_linstab_eval(w, t->c.p, r, &t->err);
}

static void test_wheel(void)
{
  coning_err err;
  coning_linstab *w = coning_linstab_alloc(&coning_model_gyrostat, NULL, &err);
  CHECK(w != NULL, "alloc: %s", err.msg);
  const double I1 = 120, I2 = 100, I3 = 70, w0 = 0.5;
  /* the R2 table: growth sqrt(-k2) below, nutation sqrt(k2) above, with
   * k2 = (H - I1 w0)(H - I3 w0)/(I1 I3); the analytic Jacobian is exact,
   * dgeev's rounding of these 4 x 4 roots is ~1e-15 of the radius */
  const double hs[5] = {9, 11, 20, -14, -16};
  for (int k = 0; k < 5; k++) {
    tcase t;
    const coning_linstab_result *r;
    CHECK_OK(wheel_eval(w, &t, hs[k], &r), &t.err);
    if (!r) {
      tcase_close(&t);
      continue;
    }
    const double H = I2 * w0 + hs[k];
    const double k2 = (H - I1 * w0) * (H - I3 * w0) / (I1 * I3);
    CHECK(r->analytic, "gyrostat Jacobian not analytic");
    CHECK(r->nzero == 2, "h = %g: %zu zero roots, want 2 (|H|, h)", hs[k],
          r->nzero);
    if (k2 < 0) {
      CHECK(r->verdict == CONING_LINSTAB_UNSTABLE, "h = %g: not unstable",
            hs[k]);
      CHECK_REL(r->max_re, sqrt(-k2), 1e-12);
    } else {
      CHECK(r->verdict == CONING_LINSTAB_MARGINAL, "h = %g: verdict %d", hs[k],
            r->verdict);
      CHECK(r->nutation >= 0, "h = %g: no nutation root", hs[k]);
      if (r->nutation >= 0)
        CHECK_REL(r->modes[r->nutation].freq, sqrt(k2), 1e-12);
    }
    /* the analytic Jacobian against central differences: both exact to
     * rounding for this quadratic right-hand side (~1e-15) */
    CHECK(r->jac_err < 1e-10, "h = %g: Jacobian check %g", hs[k], r->jac_err);
    tcase_close(&t);
  }
  /* the critical wheel momentum by bisection on the verdict: 100 halvings
   * of [9, 11]; Hughes' condition gives (I1 - I2) w0 = 10 exactly, and
   * the analytic Jacobian resolves it to ~1e-15 (issue 11 asks 1e-9) */
  double a = 9, b = 11;
  for (int it = 0; it < 100 && b - a > 1e-15 * b; it++) {
    const double m = 0.5 * (a + b);
    tcase t;
    const coning_linstab_result *r;
    if (wheel_eval(w, &t, m, &r)) {
      CHECK(0, "bisection at %g: %s", m, t.err.msg);
      tcase_close(&t);
      break;
    }
    if (r->verdict == CONING_LINSTAB_UNSTABLE)
      a = m;
    else
      b = m;
    tcase_close(&t);
  }
  printf("critical wheel momentum %.17g (Hughes: 10), rel %.2g\n",
         0.5 * (a + b), fabs(0.5 * (a + b) - 10) / 10);
  CHECK_REL(0.5 * (a + b), (I1 - I2) * w0, 1e-9);
  /* the lower branch, h_c- = -(I2 - I3) w0 = -15 */
  a = -16, b = -14;
  for (int it = 0; it < 100 && b - a > 1e-15 * fabs(b); it++) {
    const double m = 0.5 * (a + b);
    tcase t;
    const coning_linstab_result *r;
    if (wheel_eval(w, &t, m, &r)) {
      tcase_close(&t);
      break;
    }
    if (r->verdict == CONING_LINSTAB_UNSTABLE)
      b = m;
    else
      a = m;
    tcase_close(&t);
  }
  CHECK_REL(0.5 * (a + b), -(I2 - I3) * w0, 1e-9);
  coning_linstab_free(w);
}

/* Differences alone (jacobian: numerical): the step eps^(1/3) and the
 * half-step check; the roots agree with the analytic ones to the
 * differences' accuracy, ~eps^(2/3) = 4e-11 of the entries (1e-8 bound) */
static void test_numerical(void)
{
  coning_err err;
  coning_linstab_opts o;
  coning_linstab_opts_default(&o);
  o.jacobian = CONING_LINSTAB_JAC_NUMERICAL;
  coning_linstab *w = coning_linstab_alloc(&coning_model_gyrostat, &o, &err);
  tcase t;
  const coning_linstab_result *r;
  CHECK_OK(wheel_eval(w, &t, 20.0, &r), &t.err);
  if (r) {
    CHECK(!r->analytic, "numerical Jacobian asked for");
    CHECK(r->jac_err < 1e-8, "difference error estimate %g", r->jac_err);
    /* k2 = (60 - 60 ... ): H = 70, (70 - 60)(70 - 35)/8400 */
    CHECK_REL(r->modes[r->nutation].freq, sqrt(10.0 * 35.0 / 8400.0), 1e-8);
    CHECK(r->nrhs == 1 + 4 * r->n, "%zu rhs calls for n = %zu", r->nrhs, r->n);
  }
  tcase_close(&t);
  coning_linstab_free(w);
}

/* A body spun about a principal axis with no rotors: one zero root (|H|),
 * and the major/minor-axis spins marginal (no damping), the intermediate
 * unstable at sqrt((I1 - I2)(I2 - I3)/(I1 I3)) w0. A constant torque has no
 * steady motion: an input error naming the key. */
static void test_rigid(void)
{
  coning_err err;
  coning_linstab *w = coning_linstab_alloc(&coning_model_gyrostat, NULL, &err);
  static const char *axes[3] = {"[1, 0, 0]", "[0, 1, 0]", "[0, 0, 1]"};
  const double J[3] = {2.385, 3.17, 4.21}, w0 = 1.7;
  for (int k = 0; k < 3; k++) {
    char deck[400];
    snprintf(deck, sizeof deck,
             "model: gyrostat\nparameters: {J11: 2.385, J22: 3.17, J33: 4.21, "
             "cone_axis: %s}\ninitial: {w: [%g, %g, %g]}\n",
             axes[k], k == 0 ? w0 : 0, k == 1 ? w0 : 0, k == 2 ? w0 : 0);
    tcase t;
    const coning_linstab_result *r = NULL;
    CHECK(tcase_open(&t, deck) == 0, "deck: %s", t.err.msg);
    CHECK_OK(coning_linstab_eval(w, t.c.p, &r, &t.err), &t.err);
    if (r) {
      CHECK(r->nzero == 1, "axis %d: %zu zero roots", k, r->nzero);
      if (k == 1) {
        CHECK(r->verdict == CONING_LINSTAB_UNSTABLE, "intermediate axis");
        CHECK_REL(r->max_re,
                  w0 * sqrt((J[2] - J[1]) * (J[1] - J[0]) / (J[0] * J[2])),
                  1e-12);
      } else {
        const int a = (k + 1) % 3, b = (k + 2) % 3;
        CHECK(r->verdict == CONING_LINSTAB_MARGINAL, "axis %d", k);
        CHECK_REL(r->modes[r->nutation].freq,
                  w0 * sqrt((J[k] - J[a]) * (J[k] - J[b]) / (J[a] * J[b])),
                  1e-12);
      }
    }
    tcase_close(&t);
  }
  tcase t;
  const coning_linstab_result *r;
  CHECK(tcase_open(&t, "model: gyrostat\nparameters: {J11: 2, J22: 3, J33: 4,"
                       " torque: [0, 0, 0.1]}\ninitial: {w: [0, 0, 1]}\n") == 0,
        "deck: %s", t.err.msg);
  CHECK(coning_linstab_eval(w, t.c.p, &r, &t.err) == CONING_EINPUT &&
            !strcmp(t.err.key, "parameters.torque"),
        "torque: %s", t.err.msg);
  tcase_close(&t);
  coning_linstab_free(w);
  /* a model without a steady motion */
  CHECK(coning_linstab_alloc(coning_model_find("despin_exact"), NULL, &err) ==
                NULL &&
            err.code == CONING_EINPUT,
        "despin_exact: %s", err.msg);
}

/* Seed 002 with the sampled hold (Eq. 14): Floquet exponents from the
 * integrated variational equations and resets against `stability`'s
 * monodromy R e^{S dt} (matrix exponential): the same multipliers to the
 * integration tolerance (rtol 1e-12 over one hold; 1e-7 relative bound on
 * the largest ln|mu|/dt), the same four mu = 1 roots. */
static void test_floquet(void)
{
  coning_units *u = coning_units_alloc(NULL);
  coning_err err;
  coning_case c;
  CHECK_OK(flex_case(&c, u, "floquet.yaml", &err,
                     "%s  appendage: builtin:baseline\n  sampled: true\n",
                     FLEX_T1_DAMPER),
           &err);
  const coning_flex_params *p = c.p;
  coning_flex_sys *sy = coning_flex_sys_alloc(p, &err);
  double mre = NAN;
  size_t nunit = 0;
  CHECK_OK(coning_flex_sampled_stability(p, sy, p->dt_hold, &mre, &nunit, &err),
           &err);
  coning_flex_sys_free(sy);
  coning_linstab *w =
      coning_linstab_alloc(&coning_model_flexible_dualspin, NULL, &err);
  const coning_linstab_result *r = NULL;
  CHECK_OK(coning_linstab_eval(w, p, &r, &err), &err);
  if (r) {
    printf("sampled hold: Floquet max Re %.15g, stability %.15g\n", r->max_re,
           mre);
    CHECK(r->period == p->dt_hold, "period %g", r->period);
    CHECK_REL(r->max_re, mre, 1e-7);
    CHECK(r->nzero == nunit, "zero roots %zu, stability's unit roots %zu",
          r->nzero, nunit);
    CHECK(r->residual < 1e-9, "orbit closure %g", r->residual);
  }
  coning_linstab_free(w);
  flex_case_close(&c);
  coning_units_free(u);
}

int main(void)
{
  coning_init();
  test_wheel();
  test_numerical();
  test_rigid();
  test_floquet();
  return check_report("linstab_test");
}
