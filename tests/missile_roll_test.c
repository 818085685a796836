/* missile_roll_test.c -- seed 003 Eqs. (49)-(50): the amplification and
 * phase formulas against the steady state of the integrated forced linear
 * system at fixed roll rate; lock-in from sub- and supercritical roll rates
 * against the quasi-steady prediction; the reference without CG offset;
 * input errors; the roll_resonance analysis without an output directory. */
#include <math.h>
#include <string.h>
#include <cjson/cJSON.h>
#include <gsl/gsl_math.h>
#include "check.h"
#include "coning/analysis.h"
#include "coning/run.h"
#include "coning/integrate.h"
#include "coning/missile.h"

/* The finned rocket of examples/coning/missile_lockin_sub.yaml. */
static void rocket(coning_missile_params *p)
{
  const coning_model *m = &coning_model_missile_roll;
  memset(p, 0, sizeof *p);
  coning_params_defaults(m->params, m->nparams, p);
  p->m = 100.0, p->I = 60.0, p->I_x = 0.9, p->u = 600.0;
  p->rho = 0.5, p->d = 0.25, p->x_s = 0.375, p->C_Lalpha = 10.0;
  p->C_mq = -500.0, p->C_madot = -100.0, p->C_npa = 0.0, p->C_lp = -2.0;
  p->y_cg = 0.005, p->theta_T = 0.5 * M_PI / 180.0;
  p->p = 8.3714, p->p_ss = 25.114;
}

static double run(coning_missile_params *p, double t_end, double out[8])
{
  const coning_model *m = &coning_model_missile_roll;
  coning_err err;
  coning_integ_opts o;
  coning_integ_opts_default(&o);
  o.rtol = 1e-11, o.atol = 1e-13, o.t_end = t_end, o.dt_out = 0.0;
  coning_integ *w = coning_integ_alloc(m, p, &o, &err);
  CHECK(w != NULL, "integ_alloc: %s", err.msg);
  if (!w) return NAN;
  double y0[CONING_MSR_NSTATE], y1[CONING_MSR_NSTATE];
  m->init(p, y0, &err);
  coning_integ_stats st;
  CHECK_OK(coning_integ_run(w, y0, NULL, NULL, y1, &st, &err), &err);
  coning_integ_free(w);
  m->output(t_end, y1, p, NULL, out);
  return out[4];
}

static void test_formula(void)
{
  double A, ph;
  coning_missile_resonance(1.0, 0.0917, &A, &ph);
  CHECK_REL(A, 1.0 / (2.0 * 0.0917), 1e-15); /* 1/(2 zeta) at resonance */
  CHECK_REL(ph, M_PI / 2, 1e-15);
  coning_missile_resonance(0.0, 0.0917, &A, &ph);
  CHECK_REL(A, 1.0, 1e-15);
  CHECK_ABS(ph, 0.0, 1e-15);
  /* Eq. (50)'s principal value is phi - pi above resonance */
  coning_missile_resonance(1.7, 0.0917, &A, &ph);
  CHECK_REL(ph - M_PI, atan(2 * 0.0917 * 1.7 / (1 - 1.7 * 1.7)), 1e-14);
}

static void test_forced(int magnus)
{
  /* p held: after the transient (decay nu/2 = 1.5/s, 25 s gives e^-37) the
   * response is the exact steady state of the forced linear system, so
   * Theta/Theta_T and phi must equal Eqs. (49)-(50) to the integration
   * tolerance (1e-9 allows rtol 1e-11 over ~70 cycles). */
  static const double lams[] = {0.35, 0.9, 1.0, 1.04, 1.6, 2.7};
  for (size_t k = 0; k < sizeof lams / sizeof lams[0]; k++) {
    coning_missile_params p;
    coning_err err;
    rocket(&p);
    p.roll_free = 0;
    if (magnus) p.C_npa = 20.0;
    CHECK_OK(coning_model_derive(&coning_model_missile_roll, &p, &err), &err);
    p.p = lams[k] * p.p_crit;
    double out[8], A, ph;
    run(&p, 25.0, out);
    coning_missile_resonance(lams[k], p.zeta, &A, &ph);
    CHECK_REL(out[5], A, 1e-9);
    CHECK_ABS(out[6], ph, 1e-9);
    if (magnus) {
      /* the Magnus term changes zeta from the paper's (nu - mu C_La*) form:
       * the simulated amplitude follows the model's zeta, not zeta_paper */
      double Ap;
      coning_missile_resonance(lams[k], p.zeta_paper, &Ap, NULL);
      CHECK(fabs(p.zeta - p.zeta_paper) > 0.01 * p.zeta,
            "Magnus should move zeta: %g vs %g", p.zeta, p.zeta_paper);
      if (fabs(lams[k] - 1.0) < 0.05)
        CHECK(fabs(out[5] - Ap) > 1e-3 * A, "paper zeta fits too: %g %g",
              out[5], Ap);
    }
  }
}

static void test_lockin(void)
{
  coning_err err;
  coning_missile_params p, r;
  double out[8], pf;
  /* from subcritical: the drive alone would reach 1.5 p_crit */
  rocket(&p);
  CHECK_OK(coning_model_derive(&coning_model_missile_roll, &p, &err), &err);
  CHECK_REL(p.p_crit, 16.7428003109759, 1e-12); /* omega/(1-mu)^1/2 */
  double lf = run(&p, 40.0, out);
  CHECK_OK(coning_missile_roll_final(&p, p.p, &pf, &err), &err);
  /* the locked state is an equilibrium of the quasi-steady equation, so
   * both must agree once the transient has died (1e-8: observed 1e-13) */
  CHECK_REL(lf, pf / p.p_crit, 1e-8);
  double A;
  coning_missile_resonance(lf, p.zeta, &A, NULL);
  CHECK(A > M_SQRT1_2 / (2 * p.zeta), "sub: lambda %g not locked", lf);
  CHECK(lf > 1.0, "sub: captured just above resonance (phi > 90): %g", lf);
  /* reference without offset: passes resonance to p_ss */
  r = p;
  r.y_cg = 0.0, r.Ky = 0.0;
  CHECK_REL(run(&r, 40.0, out) * r.p_crit, r.p_ss, 1e-6);

  /* from supercritical: the drive alone would spin it down to 0.6 p_crit */
  rocket(&p);
  p.p = 30.137, p.p_ss = 10.046;
  CHECK_OK(coning_model_derive(&coning_model_missile_roll, &p, &err), &err);
  lf = run(&p, 40.0, out);
  CHECK_OK(coning_missile_roll_final(&p, p.p, &pf, &err), &err);
  CHECK_REL(lf, pf / p.p_crit, 1e-8);
  /* Theta at lock-in is the Eq. (49) amplification at that lambda */
  coning_missile_resonance(lf, p.zeta, &A, NULL);
  CHECK(A > M_SQRT1_2 / (2 * p.zeta) && lf < 1.0, "super: lambda %g", lf);
  CHECK_REL(out[5], A, 1e-7);

  /* reversed offset: the torque opposes the approach, no lock-in at 1 */
  rocket(&p);
  p.y_cg = -0.005;
  CHECK_OK(coning_model_derive(&coning_model_missile_roll, &p, &err), &err);
  lf = run(&p, 40.0, out);
  /* it stalls below p_crit outside the half-power band (Theta below
   * 1/sqrt(2) of 1/(2 zeta)): the analysis' "held off resonance" */
  coning_missile_resonance(lf, p.zeta, &A, NULL);
  CHECK(lf < 1.0 && A < M_SQRT1_2 / (2 * p.zeta),
        "reversed y: lambda %g, Theta/Theta_T %g should stall below", lf, A);
}

static void test_errors(void)
{
  coning_err err;
  coning_missile_params p;
  rocket(&p);
  p.x_s = -0.1;
  CHECK(coning_model_derive(&coning_model_missile_roll, &p, &err) ==
                CONING_EINPUT &&
            strstr(err.msg, "statically stable"),
        "unstable roll model: %s", err.msg);
  rocket(&p);
  p.C_lp = NAN;
  CHECK(coning_model_derive(&coning_model_missile_roll, &p, &err) ==
                CONING_EINPUT &&
            strstr(err.msg, "roll damping: missing"),
        "no C_lp: %s", err.msg);
  rocket(&p);
  p.L_p = -0.3;
  CHECK(coning_model_derive(&coning_model_missile_roll, &p, &err) ==
                CONING_EINPUT &&
            strstr(err.msg, "not both"),
        "C_lp and L_p: %s", err.msg);
  rocket(&p);
  p.p_ss = NAN;
  CHECK(coning_model_derive(&coning_model_missile_roll, &p, &err) ==
                CONING_EINPUT &&
            strstr(err.msg, "p_ss: missing"),
        "no p_ss: %s", err.msg);
  rocket(&p);
  p.C_lp = 0.5;
  CHECK(coning_model_derive(&coning_model_missile_roll, &p, &err) ==
                CONING_EINPUT &&
            strstr(err.msg, "must be negative"),
        "C_lp > 0: %s", err.msg);
}

static const char deck[] =
    "model: missile_roll\n"
    "parameters:\n"
    "  m: 100\n  I: 60\n  I_x: 0.9\n  u: 600\n  p: \"30.137 rad/s\"\n"
    "  rho: 0.5\n  d: \"250 mm\"\n  x_s: 0.375\n  C_Lalpha: 10\n"
    "  C_mq: -500\n  C_madot: -100\n  C_npa: 0\n  C_lp: -2\n"
    "  y: \"5 mm\"\n  theta_T: \"0.5 deg\"\n  p_ss: 10.046\n"
    "analysis: roll_resonance\n"
    "run:\n  t_end: 30\n  dt_out: 0.01\n  reference: false\n"
    "  boundary: true\n";

static double result(coning_summary *s, const char *name)
{
  cJSON *r = cJSON_GetObjectItem(coning_summary_results(s), name);
  cJSON *v = r ? cJSON_GetObjectItem(r, "value") : NULL;
  return v && cJSON_IsNumber(v) ? v->valuedouble : NAN;
}

static void test_analysis(void)
{
  /* the analysis must run with no output directory (the sweep engine's
   * way) and report lock-in; its numbers are those checked above */
  coning_err err;
  coning_units *u = coning_units_alloc(&err);
  CHECK(u != NULL, "units: %s", err.msg);
  coning_deck *d = NULL;
  CHECK_OK(coning_deck_parse(&d, "mem.yaml", deck, sizeof deck - 1, &err),
           &err);
  coning_case c;
  int rc = coning_case_setup(&c, d, u, &err);
  CHECK_OK(rc, &err);
  if (!rc) {
    coning_summary *s = coning_summary_alloc();
    coning_job job;
    memset(&job, 0, sizeof job);
    job.c = &c, job.summary = s;
    CHECK_OK(coning_job_run(&job, &err), &err);
    CHECK(result(s, "locked_in") == 1.0, "locked_in = %g",
          result(s, "locked_in"));
    CHECK_REL(result(s, "lambda_final"), result(s, "lambda_final_quasi_steady"),
              1e-6);
    /* lock-in boundary (spin-down from 1.8 p_crit): the quasi-steady
     * equation ignores the lag of Theta while p sweeps through resonance;
     * measured 3.4 % on p_ss and 0.1 % on y; 5 % allowed */
    const double pl = result(s, "p_ss_limit"), yl = result(s, "y_min");
    CHECK_REL(result(s, "p_ss_limit_quasi_steady"), pl, 5e-2);
    CHECK_REL(result(s, "y_min_quasi_steady"), yl, 5e-2);
    /* the bisected limits separate locking from escaping runs: 2 % either
     * side (the bisection's width is 1e-5) */
    coning_missile_params q = *(coning_missile_params *)c.p;
    double out[8];
    q.p_ss = 1.02 * pl * q.p_crit;
    CHECK(coning_missile_locked(&q, run(&q, 30.0, out)), "locks above limit");
    q.p_ss = 0.98 * pl * q.p_crit;
    CHECK(!coning_missile_locked(&q, run(&q, 30.0, out)),
          "escapes below limit");
    q = *(coning_missile_params *)c.p;
    q.y_cg = 0.98 * yl, q.Ky = q.La * q.y_cg / q.I_x;
    CHECK(!coning_missile_locked(&q, run(&q, 30.0, out)), "escapes below y");
    q.y_cg = 1.02 * yl, q.Ky = q.La * q.y_cg / q.I_x;
    CHECK(coning_missile_locked(&q, run(&q, 30.0, out)), "locks above y");
    coning_summary_free(s);
    coning_case_release(&c);
  }
  coning_deck_free(d);
  coning_units_free(u);
}

int main(void)
{
  coning_init();
  test_formula();
  test_forced(0);
  test_forced(1);
  test_lockin();
  test_errors();
  test_analysis();
  return check_report("missile_roll");
}
