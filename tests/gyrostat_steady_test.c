/* tests/gyrostat_steady_test.c -- the gyrostat's analytic Jacobian and its
 * steady spins (src/models/gyrostat_steady.c). */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "check.h"
#include "util.h"
#include "coning/gyrostat.h"
#include "coning/linstab.h"

/* A body with products of inertia and two rotors on skew axes, at a
 * generic state: the analytic Jacobian against central differences of the
 * right-hand side with Richardson's extrapolation (error ~h^4 of the
 * entries' scale: 1e-9 relative bound for h = 1e-3 of each state's size;
 * measured ~1e-12). */
static void test_jacobian(void)
{
  tcase t;
  CHECK(tcase_open(&t, "model: gyrostat\n"
                       "parameters: {J11: 12.385, J22: 9.17, J33: 7.21, "
                       "J12: 0.31, J13: -0.27, J23: 0.19,\n"
                       "  rotor_axes: [0.3, 0.1, 1, 1, -0.4, 0.2], "
                       "rotor_C: [0.41, 0.23]}\n"
                       "initial: {w: [0.13, -0.27, 1.9], rotor_spin: [31.4, "
                       "-12.6], q: [0.9, 0.1, -0.3, 0.2]}\n") == 0,
        "deck: %s", t.err.msg);
  const coning_model *m = &coning_model_gyrostat;
  const size_t d = coning_model_dim(m, t.c.p);
  double y[16], J[256], dfdt[16], yp[16], fp[16], fm[16], fp2[16], fm2[16];
  CHECK_OK(m->init(t.c.p, y, &t.err), &t.err);
  CHECK_OK(m->jac(0.0, y, J, dfdt, t.c.p, NULL), &t.err);
  double worst = 0, big = 0;
  for (size_t i = 0; i < d * d; i++)
    big = fmax(big, fabs(J[i]));
  for (size_t j = 0; j < d; j++) {
    const double h = 1e-3 * fmax(fabs(y[j]), 1.0);
    memcpy(yp, y, sizeof yp);
    yp[j] = y[j] + h, m->rhs(0, yp, fp, t.c.p, NULL);
    yp[j] = y[j] - h, m->rhs(0, yp, fm, t.c.p, NULL);
    yp[j] = y[j] + 0.5 * h, m->rhs(0, yp, fp2, t.c.p, NULL);
    yp[j] = y[j] - 0.5 * h, m->rhs(0, yp, fm2, t.c.p, NULL);
    for (size_t i = 0; i < d; i++) {
      const double a = (fp[i] - fm[i]) / (2 * h), b = (fp2[i] - fm2[i]) / h;
      worst = fmax(worst, fabs((4 * b - a) / 3 - J[i * d + j]));
    }
  }
  printf("gyrostat Jacobian vs differences: %.3g of max |J| %.3g\n",
         worst / big, big);
  CHECK(worst <= 1e-9 * big, "Jacobian off by %g (max |J| %g)", worst, big);
  for (size_t i = 0; i < d; i++)
    CHECK(dfdt[i] == 0.0, "autonomous: dfdt[%zu] = %g", i, dfdt[i]);
  tcase_close(&t);
}

/* Steady spins: a rotor off the cone axis tilts the steady spin (w x H = 0
 * with w = (k - J)^-1 h_rel on the family); the solve meets its own
 * condition to rounding and keeps e.w = w0. A motor torque is refused. */
static void test_steady(void)
{
  tcase t;
  CHECK(tcase_open(&t, "model: gyrostat\n"
                       "parameters: {J11: 12.385, J22: 9.17, J33: 7.21, "
                       "J12: 0.31, rotor_axes: [0.2, 0.1, 1], rotor_C: "
                       "[0.41]}\n"
                       "initial: {w: [0, 0, 1.9], rotor_spin: [31.4]}\n") == 0,
        "deck: %s", t.err.msg);
  coning_err err;
  coning_linstab *w = coning_linstab_alloc(&coning_model_gyrostat, NULL, &err);
  const coning_linstab_result *r = NULL;
  CHECK_OK(coning_linstab_eval(w, t.c.p, &r, &t.err), &t.err);
  if (r) {
    const double *y = r->steady->y;
    double H[3], c[3];
    coning_gyro_momentum(t.c.p, y, H);
    c[0] = y[1] * H[2] - y[2] * H[1], c[1] = y[2] * H[0] - y[0] * H[2];
    c[2] = y[0] * H[1] - y[1] * H[0];
    const double Hn = sqrt(H[0] * H[0] + H[1] * H[1] + H[2] * H[2]);
    const double wn = sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2]);
    CHECK(sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]) <= 1e-14 * Hn * wn,
          "w x H = (%g, %g, %g)", c[0], c[1], c[2]);
    CHECK_REL(y[2], 1.9, 1e-14);
    CHECK(fabs(y[0]) > 1e-4, "the steady spin is tilted by the rotor: w1 %g",
          y[0]);
    /* |H| and the rotor momentum: two zero roots */
    CHECK(r->nzero == 2, "%zu zero roots", r->nzero);
    CHECK(r->residual < 1e-12, "residual %g", r->residual);
  }
  tcase_close(&t);
  CHECK(tcase_open(&t,
                   "model: gyrostat\nparameters: {J11: 3, J22: 3, J33: 4, "
                   "rotor_axes: [0, 0, 1], rotor_C: [0.4], rotor_torque: "
                   "[0.01]}\ninitial: {w: [0, 0, 1], rotor_spin: [10]}\n") == 0,
        "deck: %s", t.err.msg);
  CHECK(coning_linstab_eval(w, t.c.p, &r, &t.err) == CONING_EINPUT &&
            !strcmp(t.err.key, "parameters.rotor_torque"),
        "motor torque: %s", t.err.msg);
  tcase_close(&t);
  coning_linstab_free(w);
}

int main(void)
{
  coning_init();
  test_jacobian();
  test_steady();
  return check_report("gyrostat_steady_test");
}
