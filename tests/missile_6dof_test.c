/* missile_6dof_test.c -- the nonlinear rigid-body missile against seed 003's
 * linear theory: |V| invariant, the angle-of-attack history of
 * missile_linear (closed-form epicycle) at small angles with the error of
 * second order in the angle, and roll-resonance lock-in against
 * missile_roll and Eq. (49). */
#include <math.h>
#include <string.h>
#include <gsl/gsl_math.h>
#include "check.h"
#include "coning/integrate.h"
#include "coning/missile.h"

static void base(coning_missile_params *p, const coning_model *m)
{
  memset(p, 0, sizeof *p);
  coning_params_defaults(m->params, m->nparams, p);
  p->m = 100.0, p->I = 60.0, p->I_x = 0.9, p->u = 600.0;
  p->p = 18.8496, p->rho = 0.5, p->d = 0.25, p->x_s = 0.375;
  p->C_Lalpha = 10.0, p->C_mq = -500.0, p->C_madot = -100.0, p->C_npa = 20.0;
}

static void shell(coning_missile_params *p, const coning_model *m)
{
  memset(p, 0, sizeof *p);
  coning_params_defaults(m->params, m->nparams, p);
  p->m = 43.0, p->I = 1.73, p->I_x = 0.144, p->u = 560.0;
  p->p = 1135.0270232324413, p->rho = 1.225, p->d = 0.155;
  p->C_malpha = 3.9, p->C_Lalpha = 2.3, p->C_mq = -9.0, p->C_madot = -3.0;
  p->C_npa = 1.0;
}

typedef struct {
  const coning_missile_params *lin; /* derived missile_linear twin */
  const coning_missile_params *p;
  double maxdiff, maxxi, v0, maxdv;
  double last[8];
} ctx6;

static int sample(double t, const double y[], size_t dim, void *vc)
{
  ctx6 *c = vc;
  (void)dim;
  coning_model_missile_6dof.output(t, y, c->p, NULL, c->last);
  if (c->v0 == 0.0) c->v0 = c->last[7];
  c->maxdv = fmax(c->maxdv, fabs(c->last[7] - c->v0));
  if (c->lin) {
    double b, a;
    coning_missile_epicycle(c->lin, 1, t, &b, &a);
    c->maxdiff = fmax(c->maxdiff, hypot(c->last[0] - a, c->last[1] - b));
    c->maxxi = fmax(c->maxxi, hypot(a, b));
  }
  return 0;
}

static void run6(coning_missile_params *p, const coning_missile_params *lin,
                 double t_end, ctx6 *c)
{
  const coning_model *m = &coning_model_missile_6dof;
  coning_err err;
  coning_integ_opts o;
  coning_integ_opts_default(&o);
  o.rtol = 1e-12, o.atol = 1e-14, o.t_end = t_end, o.dt_out = 1e-3;
  memset(c, 0, sizeof *c);
  c->p = p, c->lin = lin;
  coning_integ *w = coning_integ_alloc(m, p, &o, &err);
  CHECK(w != NULL, "alloc: %s", err.msg);
  if (!w) return;
  double y0[10], y1[10];
  CHECK_OK(m->init(p, y0, &err), &err);
  coning_integ_stats st;
  CHECK_OK(coning_integ_run(w, y0, sample, c, y1, &st, &err), &err);
  coning_integ_free(w);
}

/* Relative difference 6-DOF vs linear closed form at initial angle a0. */
static double compare(int vehicle, double a0, double t_end)
{
  coning_missile_params p6, pl;
  coning_err err;
  if (vehicle) {
    shell(&p6, &coning_model_missile_6dof);
    shell(&pl, &coning_model_missile_linear);
  } else {
    base(&p6, &coning_model_missile_6dof);
    base(&pl, &coning_model_missile_linear);
  }
  p6.alpha0 = pl.alpha0 = a0, p6.beta0 = pl.beta0 = -0.6 * a0;
  p6.dalpha0 = pl.dalpha0 = 3.1 * a0;
  CHECK_OK(coning_model_derive(&coning_model_missile_6dof, &p6, &err), &err);
  CHECK_OK(coning_missile_derive(&pl, &err), &err);
  ctx6 c;
  run6(&p6, &pl, t_end, &c);
  /* lift is normal to V: |V| constant to the integration tolerance */
  CHECK(c.maxdv < 1e-9 * p6.u, "speed drift %g m/s", c.maxdv);
  return c.maxdiff / c.maxxi;
}

static void test_linear_limit(void)
{
  /* At 0.5 deg the 6-DOF and the linear epicycle agree to 1e-3 relative
   * (measured 6.7e-5 finned, 1.16e-3 shell over its growing mode; bar 2e-3);
   * the difference is the neglected O(angle^2): halving the angle must
   * divide it by 4 (3.5-4.5 allows the O(angle^4) remainder). */
  for (int v = 0; v < 2; v++) {
    const double T = v ? 1.0 : 2.0;
    double d1 = compare(v, 0.5 * M_PI / 180, T);
    double d2 = compare(v, 0.25 * M_PI / 180, T);
    printf("6-DOF vs linear, %s: %.3g at 0.5 deg, %.3g at 0.25 deg\n",
           v ? "shell" : "finned", d1, d2);
    CHECK(d1 < 2e-3, "%s: 6-DOF vs linear at 0.5 deg: %g relative",
          v ? "shell" : "finned", d1);
    CHECK(d1 / d2 > 3.5 && d1 / d2 < 4.5,
          "%s: error ratio %g for half the angle, want ~4 (second order)",
          v ? "shell" : "finned", d1 / d2);
  }
}

static void test_lockin(void)
{
  /* The lock-in deck (examples/coning/missile_lockin_sub.yaml) as a rigid
   * body: the roll rate must be captured as in missile_roll. They differ by
   * what missile_roll drops (C_mq* C_La* beside omega^2, p-dot xi): 0.5 %
   * in omega^2, so 1 % on lambda; Theta/Theta_T within 3 % (the response
   * is steep there: d ln A / d lambda ~ 3). */
  const coning_model *m6 = &coning_model_missile_6dof;
  coning_missile_params p6, pr;
  coning_err err;
  base(&p6, m6);
  p6.C_npa = 0.0, p6.C_lp = -2.0, p6.y_cg = 0.005;
  p6.theta_T = 0.5 * M_PI / 180, p6.roll_free = 1;
  p6.p = 8.3714, p6.p_ss = 25.114;
  CHECK_OK(coning_model_derive(m6, &p6, &err), &err);
  memset(&pr, 0, sizeof pr);
  coning_params_defaults(coning_model_missile_roll.params,
                         coning_model_missile_roll.nparams, &pr);
  pr.m = 100.0, pr.I = 60.0, pr.I_x = 0.9, pr.u = 600.0, pr.rho = 0.5;
  pr.d = 0.25, pr.x_s = 0.375, pr.C_Lalpha = 10.0, pr.C_mq = -500.0;
  pr.C_madot = -100.0, pr.C_npa = 0.0, pr.C_lp = -2.0, pr.y_cg = 0.005;
  pr.theta_T = 0.5 * M_PI / 180, pr.p = 8.3714, pr.p_ss = 25.114;
  CHECK_OK(coning_model_derive(&coning_model_missile_roll, &pr, &err), &err);
  double pf;
  CHECK_OK(coning_missile_roll_final(&pr, pr.p, &pf, &err), &err);
  ctx6 c;
  run6(&p6, NULL, 40.0, &c);
  CHECK_REL(c.last[4], pf / pr.p_crit, 1e-2);
  double A;
  coning_missile_resonance(pf / pr.p_crit, pr.zeta, &A, NULL);
  CHECK_REL(c.last[5], A, 3e-2);
  CHECK(c.last[4] < 1.2, "6-DOF not locked in: lambda %g", c.last[4]);
  /* the y = 0 reference spins through to p_ss */
  p6.y_cg = 0.0;
  CHECK_OK(coning_model_derive(m6, &p6, &err), &err);
  run6(&p6, NULL, 40.0, &c);
  CHECK_REL(c.last[3], p6.p_ss, 1e-4);
}

/* Steady forced amplitude of the rigid body at held lambda, trim t_deg,
 * relative to the linearisation's omega^2 / |omega^2 + C_mq* C_La* -
 * (1 - mu) p^2 + i p (nu - nu_m)| (Eq. 49 with the stiffness missile_roll
 * drops). 25 s leaves e^-37 of the transient. */
static double forced_err(double lam, double t_deg)
{
  const coning_model *m6 = &coning_model_missile_6dof;
  coning_missile_params p;
  coning_err err;
  base(&p, m6);
  p.C_npa = 0.0, p.theta_T = t_deg * M_PI / 180, p.roll_free = 0;
  CHECK_OK(coning_model_derive(m6, &p, &err), &err);
  p.p = lam * p.p_crit;
  ctx6 c;
  run6(&p, NULL, 25.0, &c);
  const double a = p.omega2 + p.Cmq_s * p.CLa_s - (1 - p.mu) * p.p * p.p;
  const double b = p.p * (p.nu - p.nu_m);
  const double A = p.omega2 / hypot(a, b);
  return (c.last[5] - A) / A;
}

static void test_forced(void)
{
  /* The remaining difference is the O(Theta^2) nonlinearity, amplified
   * near resonance (4e-3 at lambda = 0.93, Theta = 2.3 deg): halving
   * Theta_T must divide it by 4 (3-5), and at 0.25 deg it is below 1.5e-3. */
  static const double lams[] = {0.5, 0.93, 1.6};
  for (size_t k = 0; k < 3; k++) {
    double e1 = forced_err(lams[k], 0.5), e2 = forced_err(lams[k], 0.25);
    CHECK(fabs(e2) < 1.5e-3, "lambda %g: forced amplitude error %g", lams[k],
          e2);
    if (fabs(e1) > 1e-6)
      CHECK(e1 / e2 > 3.0 && e1 / e2 < 5.0,
            "lambda %g: error ratio %g for half the trim, want ~4", lams[k],
            e1 / e2);
  }
}

int main(void)
{
  coning_init();
  test_linear_limit();
  test_lockin();
  test_forced();
  return check_report("missile_6dof");
}
