/* cone_sweep.c: the analysis `cone_sweep`, the AE-C coning time constant
 * versus cone angle by simulation -- seed 000 Fig. 7 ("Discussion of
 * Results"): Eqs. (11a) with (11b) and (11c), interface torques Eq. (12),
 * M(phi) Eq. (22), Table 1.
 *
 * The local rate at a cone angle is measured, not assumed: from an initial
 * cone angle theta0 the model (aec_bearing) is integrated for `settle`
 * whole nutation cycles, which the interface's start-up transient needs to
 * die out, then ln(cycle-mean cone angle) is fitted over `fit` cycles
 * (coning/rate.h). The time constant is 1/|rate|; the rigid-spacecraft
 * asymptote is the damped rigid eigenvalue delta_r (aec.h). theta_T and
 * theta_E are the initial cone angles where the rate changes sign (upward
 * at the threshold, downward at the equilibrium), refined by Illinois
 * regula falsi in ln theta. The envelope of long runs gives the same curve
 * a second way: sliding fits along runs that cross the whole range.
 *
 * With `fit: true` a Newton root search on (ln c, ln rho-bar) finds the
 * interface dissipation giving the observed AE-C behaviour (coning growth
 * between 0.05 and 0.75 deg, Discussion of Results) by simulation, started
 * from the approximate theory's solution (aec_theory.h, Eqs. 17-18), and
 * both methods are evaluated at each other's point. `robustness: true`
 * repeats theta_T/theta_E with other starting interface states, other
 * M(phi) forms matched to the cubic's torque at two anchor deflections,
 * and the motor loop of Eqs. (9) on (the paper's claims). The simulation
 * library (rates, curves, roots, the fit) is aec_sim.c. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "coning/aec_theory.h"
#include "coning/deck.h"
#include "coning/plot.h"
#include "coning/rate.h"
#include "coning/aec_sim.h"
#include "coning/analysis.h"
#include "coning/sweep_map.h"

#define PI  3.14159265358979323846
#define DEG (PI / 180.0)

/* ---- damper sizing by simulation ----------------------------------------- */

/* Largest coning rate over cone angles near theta_c: 9 log-spaced initial
 * angles over a factor 9 (parallel), refined by a parabola in ln theta
 * through the best three. */
static int max_rate(const coning_aec_params *p, double theta_c,
                    const coning_aec_sim_opts *o, int nthreads, double *rmax,
                    double *tmax, coning_err *err)
{
  enum { K = 9 };
  double th[K];
  coning_aec_sim_point pt[K];
  int st[K];
  for (int i = 0; i < K; i++)
    th[i] = theta_c * exp(log(9.0) * ((double)i / (K - 1) - 0.5));
  int rc = coning_aec_sim_curve(p, th, K, o, nthreads, pt, st, err);
  if (rc) return rc;
  int ib = -1;
  for (int i = 0; i < K; i++)
    if (st[i] == CONING_OK && (ib < 0 || pt[i].rate > pt[ib].rate)) ib = i;
  if (ib < 0)
    return coning_errf(err, CONING_ENUMERIC,
                       "cone_sweep damper sizing: no rate near %g deg",
                       theta_c / DEG);
  *rmax = pt[ib].rate, *tmax = th[ib];
  if (ib > 0 && ib < K - 1 && st[ib - 1] == CONING_OK &&
      st[ib + 1] == CONING_OK) {
    const double ym = pt[ib - 1].rate, y0 = pt[ib].rate, yp = pt[ib + 1].rate;
    const double den = ym - 2 * y0 + yp, h = log(th[ib + 1] / th[ib]);
    if (den < 0) {
      const double u = 0.5 * (ym - yp) / den; /* vertex, in steps */
      *rmax = y0 - 0.25 * (ym - yp) * u;
      *tmax = th[ib] * exp(u * h);
    }
  }
  return CONING_OK;
}

typedef struct {
  const coning_aec_params *p;
  const coning_aec_sim_opts *o;
  int nthreads;
  double theta; /* where the last maximum was */
} damp_sim;

/* max rate with beta, gamma scaled by exp(x) */
static int damp_eval(damp_sim *d, double x, double *f, coning_err *err)
{
  coning_aec_params q = *d->p;
  q.beta = d->p->beta * exp(x), q.gamma = d->p->gamma * exp(x);
  int rc = coning_aec_derive(&q, err);
  if (!rc) rc = max_rate(&q, d->theta, d->o, d->nthreads, f, &d->theta, err);
  return rc;
}

/* The ring damper, beta and gamma scaled together (same fluid time constant
 * beta/gamma), whose rigid decay just suppresses the interface instability:
 * the largest simulated coning rate over cone angle is 0 (Illinois on ln
 * scale). *tau_r is that damper's rigid time constant. */
static int sim_damper(const coning_aec_params *p, double theta_c,
                      const coning_aec_sim_opts *o, int nthreads, double *scale,
                      double *tau_r, double *theta_at, coning_err *err)
{
  *scale = *tau_r = *theta_at = NAN;
  damp_sim d = {p, o, nthreads, theta_c};
  double xa = 0.0, fa, xb = 0.0, fb;
  int rc = damp_eval(&d, xa, &fa, err);
  if (rc) return rc;
  if (!(fa > 0)) {
    *scale = 1.0, *tau_r = p->tau_r, *theta_at = d.theta;
    return CONING_OK; /* already stable */
  }
  fb = fa;
  for (int k = 0; k < 30 && fb > 0; k++) { /* grow by 1.5x steps */
    xa = xb, fa = fb;
    xb += log(1.5);
    if ((rc = damp_eval(&d, xb, &fb, err))) return rc;
  }
  if (!(fb <= 0))
    return coning_errf(err, CONING_ENUMERIC,
                       "cone_sweep damper sizing: no damper up to %g x Table 1 "
                       "suppresses the growth",
                       exp(xb));
  int side = 0;
  double xm = xb;
  for (int it = 0; it < 40 && fabs(xb - xa) > 1e-4; it++) {
    xm = (xa * fb - xb * fa) / (fb - fa);
    if (!(xm > fmin(xa, xb) && xm < fmax(xa, xb))) xm = 0.5 * (xa + xb);
    double fm;
    if ((rc = damp_eval(&d, xm, &fm, err))) return rc;
    if (fm > 0) {
      xa = xm, fa = fm;
      if (side == 1) fb /= 2;
      side = 1;
    } else {
      xb = xm, fb = fm;
      if (side == -1) fa /= 2;
      side = -1;
    }
  }
  *scale = exp(xm);
  coning_aec_params q = *p;
  q.beta = p->beta * *scale, q.gamma = p->gamma * *scale;
  if ((rc = coning_aec_derive(&q, err))) return rc;
  *tau_r = q.tau_r;
  *theta_at = d.theta;
  return CONING_OK;
}

/* ---- the analysis ----------------------------------------------------------
 */

enum { START_DECK = 0 };

typedef struct {
  coning_run_settings run;
  double cone_min, cone_max; /* rad */
  int n_cones;
  int settle_cycles, fit_cycles;
  double rtol_theta;
  int envelope;
  double t_envelope; /* s */
  int theory;
  int fit;
  int cone_measure;          /* 0 platform, 1 rotor: the fit's targets */
  double target_T, target_E; /* rad */
  double fit_c0, fit_rho_bar0;
  int robustness;
  int damper_sizing;
  double anchor_lo, anchor_hi; /* rad */
  double motor_D, motor_d_m, motor_alpha;
  double rho_pub_lo, rho_pub_hi;
} cs_settings;

static const coning_param settings[] = {
    CONING_RUN_PARAMS(cs_settings, run),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, cs_settings, cone_min, "cone_min",
                      "rad", 0.02 * DEG, 0, 1.0, CONING_F_GT_MIN,
                      "smallest initial cone angle of the scan (log axis)"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, cs_settings, cone_max, "cone_max",
                      "rad", 5.0 * DEG, 0, 1.0, CONING_F_GT_MIN,
                      "largest initial cone angle of the scan"),
    CONING_PARAM_INT(CONING_SEC_SETTINGS, cs_settings, n_cones, "n_cones", 48,
                     3, 100000, "cone angles in the scan"),
    CONING_PARAM_INT(
        CONING_SEC_SETTINGS, cs_settings, settle_cycles, "settle_cycles", 3, 0,
        1000,
        "nutation cycles discarded before each rate fit (start transient)"),
    CONING_PARAM_INT(CONING_SEC_SETTINGS, cs_settings, fit_cycles, "fit_cycles",
                     6, 2, 1000, "nutation cycles in each rate fit"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, cs_settings, rtol_theta,
                      "rtol_theta", "1", 1e-4, 1e-12, 0.1, 0,
                      "relative tolerance of theta_T and theta_E"),
    CONING_PARAM_BOOL(
        CONING_SEC_SETTINGS, cs_settings, envelope, "envelope", 1,
        "also the rate from the envelope of long runs (second method)"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, cs_settings, t_envelope,
                      "t_envelope", "s", 3.0 * 3600.0, 0, 1e9, CONING_F_GT_MIN,
                      "length of each long run"),
    CONING_PARAM_BOOL(
        CONING_SEC_SETTINGS, cs_settings, theory, "theory", 1,
        "compare with the approximate theory (Eqs. 17-18, interface_theory)"),
    CONING_PARAM_BOOL(
        CONING_SEC_SETTINGS, cs_settings, fit, "fit", 0,
        "root search for c, rho-bar giving target_theta_T/E, by simulation "
        "and by the theory"),
    CONING_PARAM_ENUM(
        CONING_SEC_SETTINGS, cs_settings, cone_measure, "fit_cone",
        "platform|rotor", 0,
        "which axis's cone angle the fit's targets are (platform: the model's "
        "cone output; rotor: Eq. 16's theta)"),
    CONING_PARAM_REAL(
        CONING_SEC_SETTINGS, cs_settings, target_T, "target_theta_T", "rad",
        0.05 * DEG, 0, 1, CONING_F_GT_MIN,
        "observed AE-C threshold (Discussion of Results: 0.05 deg)"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, cs_settings, target_E,
                      "target_theta_E", "rad", 0.75 * DEG, 0, 1,
                      CONING_F_GT_MIN, "observed AE-C equilibrium (0.75 deg)"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, cs_settings, fit_c0, "fit_c0",
                      "N m s/rad", 0.0, 0, INFINITY, 0,
                      "start of the simulation fit (0: the theory's solution)"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, cs_settings, fit_rho_bar0,
                      "fit_rho_bar0", "1", 0.0, 0, 10, 0,
                      "start of the simulation fit (0: the theory's solution)"),
    CONING_PARAM_BOOL(
        CONING_SEC_SETTINGS, cs_settings, robustness, "robustness", 0,
        "theta_T, theta_E with other starts, M(phi) forms, motor loop"),
    CONING_PARAM_BOOL(
        CONING_SEC_SETTINGS, cs_settings, damper_sizing, "damper_sizing", 0,
        "ring damper (beta, gamma scaled together) that suppresses the "
        "growth, by simulation and by the theory (000 Conclusion: < 7.5 min)"),
    CONING_PARAM_REAL(
        CONING_SEC_SETTINGS, cs_settings, anchor_lo, "anchor_lo", "rad", 0.1e-3,
        0, 0.1, CONING_F_GT_MIN,
        "deflection where the other M(phi) forms match the cubic's torque"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, cs_settings, anchor_hi, "anchor_hi",
                      "rad", 0.6e-3, 0, 0.1, CONING_F_GT_MIN,
                      "second matching deflection"),
    CONING_PARAM_REAL(
        CONING_SEC_SETTINGS, cs_settings, motor_D, "motor_D", "m", 0.0127, 0, 1,
        CONING_F_GT_MIN,
        "ball diameter for the motor-loop check when the deck gives none"),
    CONING_PARAM_REAL(
        CONING_SEC_SETTINGS, cs_settings, motor_d_m, "motor_d_m", "m", 0.2, 0,
        10, CONING_F_GT_MIN,
        "pitch diameter for the motor-loop check when the deck gives none"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, cs_settings, motor_alpha,
                      "motor_alpha", "rad", 40.0 * DEG, 0, PI / 2,
                      CONING_F_GT_MIN,
                      "contact angle for the motor-loop check"),
    CONING_PARAM_REAL(
        CONING_SEC_SETTINGS, cs_settings, rho_pub_lo, "rho_published_min", "1",
        0.06, 0, 1, 0,
        "published bearing Coulomb coefficients: lower end (000: 0.06)"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, cs_settings, rho_pub_hi,
                      "rho_published_max", "1", 0.078, 0, 1, 0,
                      "upper end (000: 0.078)"),
};

static int check(const coning_case *c, coning_err *err)
{
  const cs_settings *s = c->s;
  const coning_aec_params *p = c->p;
  if (!(s->cone_max > s->cone_min))
    return coning_errk(err, CONING_EINPUT, "run.cone_max",
                       "expected a cone angle above "
                       "run.cone_min (%g deg), got %g deg",
                       s->cone_min / DEG, s->cone_max / DEG);
  if (!(s->target_E > s->target_T))
    return coning_errk(err, CONING_EINPUT, "run.target_theta_E",
                       "expected an equilibrium above "
                       "run.target_theta_T (%g deg), got %g deg",
                       s->target_T / DEG, s->target_E / DEG);
  if (!(s->anchor_hi > s->anchor_lo))
    return coning_errk(err, CONING_EINPUT, "run.anchor_hi",
                       "expected a deflection above "
                       "run.anchor_lo (%g mrad), got %g mrad",
                       s->anchor_lo * 1e3, s->anchor_hi * 1e3);
  /* run.t_end comes with the integrator settings but each run here lasts
   * settle_cycles + fit_cycles nutation cycles: a t_end would be ignored */
  if (coning_deck_get(c->deck, "run.t_end"))
    return coning_errk(err, CONING_EINPUT, "run.t_end",
                       "expected none for cone_sweep (each run "
                       "lasts settle_cycles + fit_cycles nutation cycles; "
                       "long runs: run.t_envelope), got %g s",
                       s->run.t_end);
  if (p->rigid)
    return coning_errk(err, CONING_EINPUT, "parameters.rigid",
                       "expected the flexible interface "
                       "(rigid: false): cone_sweep measures the interface "
                       "instability");
  /* theta_E is where the interface growth meets the damper's decay (000
   * Approximation): with no damping there is none to fit or size */
  if ((s->fit || s->damper_sizing) && !(p->damper && p->delta_r < 0)) {
    /* the message is about the damper; it points at gamma when the damper
     * is on (gamma = 0 is what is missing) */
    coning_errk(err, CONING_EINPUT, "parameters.damper",
                "expected the ring damper on with beta, gamma > 0 for run.%s "
                "(without it no equilibrium cone angle exists)",
                s->fit ? "fit" : "damper_sizing");
    coning_err_set_key(err,
                       p->damper ? "parameters.gamma" : "parameters.damper");
    return CONING_EINPUT;
  }
  return CONING_OK;
}

static void sim_opts_from(const cs_settings *s, coning_aec_sim_opts *o)
{
  coning_aec_sim_opts_default(o);
  coning_run_settings_opts(&s->run, &o->integ);
  o->settle_cycles = s->settle_cycles;
  o->fit_cycles = s->fit_cycles;
  o->rtol_theta = s->rtol_theta;
}

/* Envelope of a long run: sliding fits of fit_cycles, one per cycle. */
typedef struct {
  const coning_aec_params *p;
  const coning_aec_sim_opts *o;
  double t_end, theta0[3];
  coning_rate *r[3];
} env_ctx;

typedef struct {
  const coning_model *m;
  const coning_aec_params *p;
  void *ws; /* the integrator's model workspace */
  coning_rate *r;
  int bad;
  double out[32];
} env_run;

static int env_sample(double t, const double y[], size_t dim, void *vctx)
{
  env_run *x = vctx;
  (void)dim;
  x->m->output(t, y, x->p, x->ws, x->out);
  if (coning_rate_add(x->r, t, x->out[x->m->cone_output],
                      x->out[x->m->phase_output])) {
    x->bad = 1;
    return CONING_STOP;
  }
  return 0;
}

static int env_case(void *vctx, size_t k, coning_err *err)
{
  env_ctx *x = vctx;
  const coning_model *m = &coning_model_aec_bearing;
  coning_aec_params q = *x->p;
  q.cone0 = x->theta0[k];
  env_run er = {m, &q, NULL, x->r[k], 0, {0}};
  coning_integ_opts io = x->o->integ;
  io.t0 = 0, io.t_end = x->t_end;
  double y0[CONING_AEC_NSTATE];
  int rc = m->init(&q, y0, err);
  if (rc) return rc;
  coning_integ *w = coning_integ_alloc(m, &q, &io, err);
  if (!w) return err && err->code ? err->code : CONING_ENOMEM;
  er.ws = coning_integ_ws(w);
  coning_integ_stats st;
  rc = coning_integ_run(w, y0, env_sample, &er, NULL, &st, err);
  coning_integ_free(w);
  if (rc == CONING_STOP) rc = CONING_OK;
  if (!rc && er.bad)
    rc = coning_errf(err, CONING_ENOMEM, "cone_sweep: out of memory");
  return rc;
}

/* Matched M(phi) forms: torque equal to the cubic's at anchor_lo and
 * anchor_hi (document: docs/aec-cone-sweep.md). */
static void match_form(coning_aec_params *q, int form, double k3, double a,
                       double b)
{
  const double Ma = k3 * a * a * a, Mb = k3 * b * b * b;
  q->stiffness = form;
  q->k1 = q->k2 = q->k3 = q->k5 = q->phi_knee = 0.0;
  if (form == CONING_AEC_PIECEWISE) {
    /* through (0, 0), (a, Ma), (b, Mb); slope k2 continues beyond b */
    q->k1 = Ma / a;
    q->k2 = (Mb - Ma) / (b - a);
    q->phi_knee = a;
  } else if (form == CONING_AEC_QUINTIC) {
    /* M = k1 phi + k5 phi^5 with M(a) = Ma, M(b) = Mb:
     * k1 + k5 a^4 = k3 a^2, k1 + k5 b^4 = k3 b^2 */
    q->k5 = k3 / (a * a + b * b);
    q->k1 = k3 * a * a * b * b / (a * a + b * b);
  } else {
    q->k3 = k3;
  }
}

typedef struct {
  const char *name;
  coning_aec_params q;
  coning_aec_sim_result r;
  int ok;
  coning_err err;
} variant;

typedef struct {
  variant *v;
  size_t n;
  const coning_aec_sim_opts *o;
  double lo, hi;
  size_t ngrid;
} var_ctx;

static int var_case(void *vctx, size_t k, coning_err *err)
{
  var_ctx *x = vctx;
  variant *v = &x->v[k];
  /* one thread per variant: the scan inside runs serially */
  int rc = coning_aec_sim_thresholds(&v->q, x->lo, x->hi, x->ngrid, x->o, 1,
                                     &v->r, NULL, NULL, err);
  v->ok = rc == CONING_OK;
  if (rc) v->err = *err;
  return rc;
}

static double theory_delta_s(const coning_aec_theory *th, double theta)
{
  coning_aec_theory_state st;
  coning_aec_theory_rates rt;
  if (coning_aec_theory_state_theta(th, 1, theta, &st, NULL)) return NAN;
  coning_aec_theory_rates_at(th, &st, &rt);
  return rt.delta_s;
}

static void progress(coning_job *job, double f, const char *what)
{
  if (job->progress) job->progress(job->progress_ctx, f, what);
}

/* ---- the run, phase by phase ---------------------------------------------
 * The phases are numbered as the results appear in summary.json; each
 * reads what the earlier ones left in cs_run. */
static const double to_min = 60.0; /* s per min: results are per minute */

typedef struct {
  coning_job *job;
  coning_summary *sum; /* job->summary */
  int nt;              /* job->nthreads */
  const cs_settings *s;
  const coning_aec_params *p;
  size_t n;              /* scan points */
  coning_aec_sim_opts o; /* from the settings; fit() sets rotor_cone */
  void *aw;              /* the model workspace of p, for the theory's M(phi) */
  double *th, *ds;       /* scan: initial angles, theory delta_s */
  coning_aec_sim_point *pt;      /* scan: the measurements */
  coning_aec_sim_result res;     /* 1 */
  coning_aec_theory thy;         /* 2 */
  coning_aec_theory_result tres; /* 2 */
  int have_theory;               /* 2 */
  env_ctx env;                   /* 3 */
  coning_aec_params qfit;        /* 4: the simulation fit's parameters */
  int have_qfit;                 /* 4 */
  variant *var;                  /* 5 */
  size_t nvar;                   /* 5 */
} cs_run;

/* 1. the scan (Fig. 7 by simulation) */
static int scan(cs_run *cx, coning_err *err)
{
  int rc = CONING_OK;
  progress(cx->job, 0.0, "cone_sweep: scan");
  if ((rc = coning_aec_sim_thresholds(cx->p, cx->s->cone_min, cx->s->cone_max,
                                      cx->n, &cx->o, cx->nt, &cx->res, cx->th,
                                      cx->pt, err)))
    return rc;
  coning_summary_result(cx->sum, "theta_T", cx->res.theta_T / DEG, "deg",
                        "threshold by simulation: cycle-mean platform cone "
                        "angle where the rate turns positive");
  coning_summary_result(cx->sum, "theta_E", cx->res.theta_E / DEG, "deg",
                        "equilibrium by simulation: platform cone angle where "
                        "the rate turns negative");
  coning_summary_result(cx->sum, "theta_T_rotor", cx->res.theta_T_rotor / DEG,
                        "deg",
                        "threshold as the rotor axis's cone angle (Eq. 16's "
                        "theta)");
  coning_summary_result(cx->sum, "theta_E_rotor", cx->res.theta_E_rotor / DEG,
                        "deg", "equilibrium as the rotor axis's cone angle");
  coning_summary_result(cx->sum, "rate_max", cx->res.rate_max * to_min, "1/min",
                        "largest coning growth rate on the scan");
  coning_summary_result(cx->sum, "theta_rate_max", cx->res.theta_max / DEG,
                        "deg", "cone angle of the largest growth rate");
  coning_summary_result(cx->sum, "tau_growth_min",
                        1.0 / cx->res.rate_max / to_min, "min",
                        "shortest growth time constant on the scan");
  /* if damper and interface rates add (delta_s = delta + delta_r, 000
   * Approximation), a damper cancels the largest growth when its rigid rate
   * is delta_r - rate_max: the 000 Conclusion's "< 7.5 min" read off Fig. 7
   * this way (the damper_sizing option simulates it instead) */
  coning_summary_result(cx->sum, "tau_rigid_suppress_additive",
                        1.0 / (cx->res.rate_max - cx->p->delta_r) / to_min,
                        "min",
                        "rigid decay time constant cancelling the largest "
                        "growth if rates add (000 Conclusion: < 7.5 min)");
  coning_summary_result(cx->sum, "tau_rigid", cx->p->tau_r / to_min, "min",
                        "rigid spacecraft + ring damper decay time constant "
                        "(the large-cone asymptote)");
  coning_summary_result(cx->sum, "rate_at_cone_max",
                        cx->pt[cx->n - 1].rate * to_min, "1/min",
                        "rate at the largest cone angle (-> delta_r)");
  coning_summary_result(cx->sum, "rigid_rate", cx->p->delta_r * to_min, "1/min",
                        "delta_r, rigid + damper coning rate");
  coning_summary_result(cx->sum, "nsim", (double)cx->res.nsim, "1",
                        "simulations run for the scan and roots");
  coning_summary_result(cx->sum, "n_no_cycle", (double)cx->res.nskipped, "1",
                        "scan points without a measurable coning cycle (the "
                        "soft cubic interface at tiny cone angles; NAN rows)");
  progress(cx->job, 0.3, "cone_sweep: scan done");
  return rc;
}

/* 2. the theory at the same c, rho-bar; and the simulation without the
 * damper, whose sign change is the interface's own marginal point, the
 * theory's theta_T (Eq. 17) */
static void theory(cs_run *cx)
{
  if (cx->s->theory) {
    coning_err e;
    coning_err_clear(&e);
    if (coning_aec_theory_init(&cx->thy, cx->p, cx->aw, &e) == CONING_OK &&
        coning_aec_theory_thresholds(cx->p, &cx->tres, &e) == CONING_OK) {
      cx->have_theory = 1;
      coning_summary_result(cx->sum, "theory_theta_T", cx->tres.theta_T / DEG,
                            "deg",
                            "threshold by the approximate theory (Eq. 17: "
                            "interface marginal stability)");
      coning_summary_result(cx->sum, "theory_theta_1", cx->tres.theta_1 / DEG,
                            "deg",
                            "theory's growth onset delta + delta_r = 0 (with "
                            "the damper)");
      coning_summary_result(cx->sum, "theory_theta_E", cx->tres.theta_E / DEG,
                            "deg",
                            "equilibrium by the theory (Eq. 18 + delta_r)");
      coning_summary_result(cx->sum, "theta_T_theory_over_sim",
                            cx->tres.theta_T / cx->res.theta_T, "1",
                            "theory theta_T / simulated threshold (platform)");
      coning_summary_result(cx->sum, "theta_E_theory_over_sim",
                            cx->tres.theta_E / cx->res.theta_E, "1",
                            "theory / simulated equilibrium (platform)");
      coning_summary_result(cx->sum, "theta_T_theory_over_sim_rotor",
                            cx->tres.theta_T / cx->res.theta_T_rotor, "1",
                            "theory theta_T / simulated threshold (rotor)");
      coning_summary_result(cx->sum, "theta_1_theory_over_sim_rotor",
                            cx->tres.theta_1 / cx->res.theta_T_rotor, "1",
                            "theory onset / simulated threshold (rotor)");
      coning_summary_result(cx->sum, "theta_E_theory_over_sim_rotor",
                            cx->tres.theta_E / cx->res.theta_E_rotor, "1",
                            "theory / simulated equilibrium (rotor)");
      /* the damper-free simulation near the theory's theta_T */
      coning_aec_params qn = *cx->p;
      qn.damper = 0;
      double t0n = NAN;
      coning_aec_sim_point atn;
      unsigned long nn = 0;
      if (isfinite(cx->tres.theta_T) &&
          coning_aec_derive(&qn, &e) == CONING_OK &&
          coning_aec_sim_root(&qn, 0, cx->tres.theta_T, &cx->o, &t0n, &atn, &nn,
                              &e) == CONING_OK) {
        coning_summary_result(cx->sum, "theta_T_nodamper_rotor",
                              atn.cone_mid_rotor / DEG, "deg",
                              "simulated interface marginal point without "
                              "the damper (rotor cone; cf. theory_theta_T)");
        coning_summary_result(cx->sum, "theta_T_nodamper", atn.cone_mid / DEG,
                              "deg", "the same as a platform cone angle");
      }
    } else {
      coning_summary_result_text(cx->sum, "theory_note", e.msg);
    }
  }
  for (size_t i = 0; i < cx->n; i++)
    cx->ds[i] = cx->have_theory
                    ? theory_delta_s(&cx->thy, cx->pt[i].cone_mid_rotor)
                    : NAN;
}

/* 3. envelopes of long runs: below theta_T (decays), between (grows to
 * theta_E) and above theta_E (decays to it) */
static int envelope(cs_run *cx, coning_err *err)
{
  int rc = CONING_OK;
  progress(cx->job, 0.35, "cone_sweep: long runs");
  cx->env.p = cx->p;
  cx->env.o = &cx->o;
  cx->env.t_end = cx->s->t_envelope;
  double tT =
      isfinite(cx->res.theta0_T) ? cx->res.theta0_T : cx->s->cone_min * 3;
  double tE =
      isfinite(cx->res.theta0_E) ? cx->res.theta0_E : cx->s->cone_max / 3;
  cx->env.theta0[0] = fmax(tT / 1.5, cx->s->cone_min);
  cx->env.theta0[1] = tT * 1.15;
  cx->env.theta0[2] = fmin(tE * 3.0, cx->s->cone_max);
  for (int k = 0; k < 3; k++)
    if (!(cx->env.r[k] = coning_rate_alloc())) {
      rc = coning_errf(err, CONING_ENOMEM, "cone_sweep: out of memory");
      return rc;
    }
  int st[3];
  coning_sweep_opts so;
  memset(&so, 0, sizeof so);
  so.nthreads = cx->nt;
  if ((rc = coning_sweep_map(3, env_case, &cx->env, &so, st, err))) return rc;
  for (int k = 0; k < 3; k++)
    if (st[k]) {
      rc = coning_errf(err, st[k], "cone_sweep: long run %d failed", k);
      return rc;
    }
  /* theta_E from the envelope: where run 1 ends up (cycle mean over the
   * last fit window), and rates along the runs */
  size_t nc1 = coning_rate_ncycles(cx->env.r[1]);
  size_t nc2 = coning_rate_ncycles(cx->env.r[2]);
  double e1 = NAN, e2 = NAN, rr;
  if (nc1 > (size_t)cx->o.fit_cycles)
    coning_rate_fit(cx->env.r[1], nc1 - (size_t)cx->o.fit_cycles, nc1, &rr,
                    &e1);
  if (nc2 > (size_t)cx->o.fit_cycles)
    coning_rate_fit(cx->env.r[2], nc2 - (size_t)cx->o.fit_cycles, nc2, &rr,
                    &e2);
  coning_summary_result(cx->sum, "envelope_final_from_below", e1 / DEG, "deg",
                        "cone angle a long run from above theta_T reaches "
                        "(-> theta_E)");
  coning_summary_result(cx->sum, "envelope_final_from_above", e2 / DEG, "deg",
                        "cone angle a long run from above theta_E reaches "
                        "(-> theta_E)");
  return rc;
}

/* 4. the (c, rho-bar) root search, by the theory and by simulation */
static int fit(cs_run *cx, coning_err *err)
{
  int rc = CONING_OK;
  progress(cx->job, 0.5, "cone_sweep: fit");
  double ct = NAN, rbt = NAN;
  coning_aec_theory th0;
  coning_aec_theory_search se;
  coning_aec_theory_search_default(&se);
  if ((rc = coning_aec_theory_init(&th0, cx->p, cx->aw, err)) ||
      (rc = coning_aec_theory_fit(&th0, &se, cx->s->target_T, cx->s->target_E,
                                  &ct, &rbt, err)))
    return rc;
  double c0 = cx->s->fit_c0 > 0 ? cx->s->fit_c0 : ct;
  double r0 = cx->s->fit_rho_bar0 > 0 ? cx->s->fit_rho_bar0 : rbt;
  double cs = NAN, rbs = NAN;
  coning_aec_sim_result fr;
  cx->o.rotor_cone = cx->s->cone_measure == 1;
  if ((rc = coning_aec_sim_fit(cx->p, cx->s->target_T, cx->s->target_E, c0, r0,
                               &cx->o, cx->nt, &cs, &rbs, &fr, err)))
    return rc;
  /* each method at the other's point */
  coning_aec_params qt;
  coning_aec_sim_result rt_sim;
  cx->o.rotor_cone = 0;
  double lo = fmin(cx->s->cone_min, cx->s->target_T / 4),
         hi = fmax(cx->s->cone_max, cx->s->target_E * 4);
  if ((rc = coning_aec_sim_with_cr(cx->p, ct, rbt, &qt, err))) return rc;
  rc = coning_aec_sim_thresholds(&qt, lo, hi, cx->n, &cx->o, cx->nt, &rt_sim,
                                 NULL, NULL, err);
  if (rc) return rc;
  if ((rc = coning_aec_sim_with_cr(cx->p, cs, rbs, &cx->qfit, err))) return rc;
  cx->have_qfit = 1;
  coning_aec_theory_result tr_s;
  if ((rc = coning_aec_theory_thresholds(&cx->qfit, &tr_s, err))) return rc;
  coning_summary_result(cx->sum, "fit_theory_c", ct, "N m s/rad",
                        "c giving the targets by the theory");
  coning_summary_result(cx->sum, "fit_theory_rho_bar", rbt, "1",
                        "rho-bar giving the targets by the theory");
  coning_summary_result(cx->sum, "fit_sim_c", cs, "N m s/rad",
                        "c giving the targets by simulation");
  coning_summary_result(cx->sum, "fit_sim_rho_bar", rbs, "1",
                        "rho-bar giving the targets by simulation");
  coning_summary_result(cx->sum, "fit_sim_theta_T", fr.theta_T / DEG, "deg",
                        "simulated threshold at the simulation fit");
  coning_summary_result(cx->sum, "fit_sim_theta_E", fr.theta_E / DEG, "deg",
                        "simulated equilibrium at the simulation fit");
  coning_summary_result(cx->sum, "fit_sim_theta_T_rotor",
                        fr.theta_T_rotor / DEG, "deg",
                        "simulated threshold (rotor cone) at the "
                        "simulation fit");
  coning_summary_result(cx->sum, "fit_sim_theta_E_rotor",
                        fr.theta_E_rotor / DEG, "deg",
                        "simulated equilibrium (rotor cone) at the "
                        "simulation fit");
  coning_summary_result(cx->sum, "sim_theta_T_at_theory_fit",
                        rt_sim.theta_T / DEG, "deg",
                        "simulated threshold at the theory's (c, rho-bar)");
  coning_summary_result(cx->sum, "sim_theta_E_at_theory_fit",
                        rt_sim.theta_E / DEG, "deg",
                        "simulated equilibrium at the theory's (c, rho-bar)");
  coning_summary_result(cx->sum, "theory_theta_T_at_sim_fit",
                        tr_s.theta_T / DEG, "deg",
                        "theory threshold at the simulation's (c, rho-bar)");
  coning_summary_result(cx->sum, "sim_theta_T_rotor_at_theory_fit",
                        rt_sim.theta_T_rotor / DEG, "deg",
                        "simulated threshold (rotor cone) at the theory's "
                        "point");
  coning_summary_result(cx->sum, "sim_theta_E_rotor_at_theory_fit",
                        rt_sim.theta_E_rotor / DEG, "deg",
                        "simulated equilibrium (rotor cone) at the theory's "
                        "point");
  coning_summary_result(cx->sum, "theory_theta_E_at_sim_fit",
                        tr_s.theta_E / DEG, "deg",
                        "theory equilibrium at the simulation's (c, rho-bar)");
  coning_summary_result(cx->sum, "fit_c_theory_over_sim", ct / cs, "1",
                        "c ratio theory/simulation");
  coning_summary_result(cx->sum, "fit_rho_bar_theory_over_sim", rbt / rbs, "1",
                        "rho-bar ratio theory/simulation");
  coning_summary_result(cx->sum, "fit_dm_over_D_min", cx->s->rho_pub_lo / rbs,
                        "1",
                        "d_m/D putting rho = rho-bar d_m/D at the low end of "
                        "the published range");
  coning_summary_result(cx->sum, "fit_dm_over_D_max", cx->s->rho_pub_hi / rbs,
                        "1", "d_m/D for the high end");
  if (!isnan(cx->p->D) && !isnan(cx->p->d_m))
    coning_summary_result(cx->sum, "fit_sim_rho", rbs * cx->p->d_m / cx->p->D,
                          "1", "rho = rho-bar d_m/D with the deck's bearing");
  coning_summary_result(cx->sum, "fit_nsim", (double)fr.nsim, "1",
                        "simulations used by the simulation fit");
  return rc;
}

/* 5. robustness: starting states, M(phi) forms, motor loop */
static int robustness(cs_run *cx, coning_err *err)
{
  int rc = CONING_OK;
  progress(cx->job, 0.7, "cone_sweep: robustness");
  const coning_aec_params *b = cx->have_qfit ? &cx->qfit : cx->p;
  cx->nvar = 7;
  cx->var = calloc(cx->nvar, sizeof *cx->var);
  if (!cx->var) {
    rc = coning_errf(err, CONING_ENOMEM, "cone_sweep: out of memory");
    return rc;
  }
  const double k3 = b->stiffness == CONING_AEC_CUBIC ? b->k3 : 1.0445e10;
  /* quasi-static deflection of a 0.3 deg cone (Eq. 16, M = H lambda
   * theta), for the starting-state variants */
  const double phq = cbrt(fabs(b->H3 * b->lambda_rigid) * 0.3 * DEG / k3);
  for (size_t i = 0; i < cx->nvar; i++) {
    cx->var[i].q = *b;
    cx->var[i].q.phi1_0 = cx->var[i].q.phi2_0 = 0;
    cx->var[i].q.dphi1_0 = cx->var[i].q.dphi2_0 = 0;
  }
  cx->var[0].name = "reference (rest)";
  cx->var[1].name = "start deflected phi1 = +phi_qs";
  cx->var[1].q.phi1_0 = phq;
  cx->var[2].name = "start deflected phi2 = -phi_qs";
  cx->var[2].q.phi2_0 = -phq;
  cx->var[3].name = "start with rates dphi = 5 lambda phi_qs";
  cx->var[3].q.dphi1_0 = 5 * b->lambda_rigid * phq;
  cx->var[3].q.dphi2_0 = -5 * b->lambda_rigid * phq;
  cx->var[4].name = "piecewise-linear M(phi)";
  match_form(&cx->var[4].q, CONING_AEC_PIECEWISE, k3, cx->s->anchor_lo,
             cx->s->anchor_hi);
  cx->var[5].name = "fifth-order M(phi)";
  match_form(&cx->var[5].q, CONING_AEC_QUINTIC, k3, cx->s->anchor_lo,
             cx->s->anchor_hi);
  cx->var[6].name = "motor loop on (Eqs. 9)";
  cx->var[6].q.motor = 1;
  if (isnan(cx->var[6].q.kappa)) {
    /* the motor loop needs the bearing geometry for the axial Coulomb
     * torque of Eq. (6): keep rho-bar, supply D, d_m, alpha */
    cx->var[6].q.D = cx->s->motor_D;
    cx->var[6].q.d_m = cx->s->motor_d_m;
    cx->var[6].q.alpha = cx->s->motor_alpha;
  }
  coning_err e;
  for (size_t i = 0; i < cx->nvar; i++) {
    coning_err_clear(&e);
    if (coning_aec_derive(&cx->var[i].q, &e)) {
      rc = coning_errf(err, e.code, "cone_sweep robustness (%s): %s",
                       cx->var[i].name, e.msg);
      return rc;
    }
  }
  var_ctx vx = {cx->var,
                cx->nvar,
                &cx->o,
                fmin(cx->s->cone_min, cx->s->target_T / 4),
                fmax(cx->s->cone_max, cx->s->target_E * 4),
                cx->n};
  int st[16];
  coning_sweep_opts so;
  memset(&so, 0, sizeof so);
  so.nthreads = cx->nt;
  if ((rc = coning_sweep_map(cx->nvar, var_case, &vx, &so, st, err))) return rc;
  for (size_t i = 0; i < cx->nvar; i++) {
    char nm[64];
    if (!cx->var[i].ok) {
      snprintf(nm, sizeof nm, "robust%zu_error", i);
      coning_summary_result_text(cx->sum, nm, cx->var[i].err.msg);
      continue;
    }
    snprintf(nm, sizeof nm, "robust%zu_theta_T", i);
    coning_summary_result(cx->sum, nm, cx->var[i].r.theta_T / DEG, "deg",
                          cx->var[i].name);
    snprintf(nm, sizeof nm, "robust%zu_theta_E", i);
    coning_summary_result(cx->sum, nm, cx->var[i].r.theta_E / DEG, "deg",
                          cx->var[i].name);
  }
  return rc;
}

/* 6. damper sizing: by simulation and by the theory (Eq. 18 delta_max) */
static int damper_sizing(cs_run *cx, coning_err *err)
{
  int rc = CONING_OK;
  progress(cx->job, 0.85, "cone_sweep: damper sizing");
  const coning_aec_params *b = cx->have_qfit ? &cx->qfit : cx->p;
  double scale, tau, tat;
  const double tc = cx->have_qfit ? 0.2 * DEG : cx->res.theta_max;
  if ((rc = sim_damper(b, isfinite(tc) ? tc : 0.2 * DEG, &cx->o, cx->nt, &scale,
                       &tau, &tat, err)))
    return rc;
  coning_summary_result(cx->sum, "damper_scale_sim", scale, "1",
                        "beta, gamma multiplier suppressing the growth "
                        "(simulation)");
  coning_summary_result(cx->sum, "damper_tau_sim", tau / to_min, "min",
                        "rigid decay time constant of that damper "
                        "(simulation; 000 Conclusion: < 7.5 min)");
  coning_summary_result(cx->sum, "damper_theta_sim", tat / DEG, "deg",
                        "cone angle where the last growth vanishes");
  coning_aec_theory_result tb;
  coning_aec_damper_sizing dz;
  coning_err e2;
  coning_err_clear(&e2);
  if (coning_aec_theory_thresholds(b, &tb, &e2) == CONING_OK &&
      coning_aec_theory_damper(b, tb.delta_max, &dz, &e2) == CONING_OK) {
    coning_summary_result(cx->sum, "damper_scale_theory", dz.beta_scale, "1",
                          "the same by the theory (Eq. 18)");
    coning_summary_result(cx->sum, "damper_tau_theory", dz.tau_needed / to_min,
                          "min", "theory: 1/delta_max");
  }
  return rc;
}

/* 7. files: the scan (cone_sweep.csv), the envelopes, the robustness table
 * and the plot. */
static int write_scan(cs_run *cx, coning_err *err)
{
  int rc = CONING_OK;
  static const char *const names[] = {
      "theta0",        "cone_mid", "cone_mid_rotor", "rate",      "rate",
      "time_constant", "growth",   "theory_delta_s", "rigid_rate"};
  static const char *const units[] = {"deg", "deg", "deg", "1/s", "1/min",
                                      "min", "",    "1/s", "1/s"};
  coning_csv *csv;
  if ((rc = coning_csv_open(cx->job->out, "cone_sweep.csv", 9, names, units,
                            &csv, err)))
    return rc;
  for (size_t i = 0; i < cx->n && !rc; i++) {
    const double r = cx->pt[i].rate;
    double row[9] = {cx->th[i] / DEG,
                     cx->pt[i].cone_mid / DEG,
                     cx->pt[i].cone_mid_rotor / DEG,
                     r,
                     r * to_min,
                     1.0 / fabs(r) / to_min,
                     r > 0,
                     cx->ds[i],
                     cx->p->delta_r};
    rc = coning_csv_row(csv, row, err);
  }
  rc = coning_csv_end(csv, rc, err);
  return rc;
}

/* The envelopes of the long runs: sliding fits along each (envelope.csv),
 * kept in ec for the plot (the caller frees ec->x, ec->y). */
typedef struct {
  double *x, *y;    /* cycle-mean cone (deg), rate (1/min) */
  size_t ne_run[4]; /* run k: [ne_run[k], ne_run[k+1]) */
} env_curve;

static int write_envelope(cs_run *cx, env_curve *ec, coning_err *err)
{
  coning_csv *csv;
  int rc = CONING_OK;
  size_t ne = 0;
  static const char *const en[] = {"run", "t", "cone", "rate"};
  static const char *const eu[] = {"", "s", "deg", "1/s"};
  if ((rc =
           coning_csv_open(cx->job->out, "envelope.csv", 4, en, eu, &csv, err)))
    return rc;
  size_t cap = 0;
  for (int k = 0; k < 3; k++)
    cap += coning_rate_ncycles(cx->env.r[k]);
  ec->x = malloc((cap + 1) * sizeof *ec->x);
  ec->y = malloc((cap + 1) * sizeof *ec->y);
  const size_t win = (size_t)cx->o.fit_cycles;
  for (int k = 0; k < 3 && ec->x && ec->y && !rc; k++) {
    size_t nc = coning_rate_ncycles(cx->env.r[k]);
    for (size_t j = 0; j + win <= nc && !rc; j++) {
      double r1, c1, t0, t1;
      if (coning_rate_fit(cx->env.r[k], j, j + win, &r1, &c1)) continue;
      coning_rate_cycle(cx->env.r[k], j, &t0, NULL, NULL);
      coning_rate_cycle(cx->env.r[k], j + win - 1, &t1, NULL, NULL);
      double row[4] = {(double)k, 0.5 * (t0 + t1), c1 / DEG, r1};
      rc = coning_csv_row(csv, row, err);
      ec->x[ne] = c1 / DEG, ec->y[ne] = r1 * to_min, ne++;
    }
    ec->ne_run[k + 1] = ne;
  }
  rc = coning_csv_end(csv, rc, err);
  return rc;
}

static int write_robustness(cs_run *cx, coning_err *err)
{
  coning_csv *csv;
  int rc;
  static const char *const rn[] = {"variant", "theta_T", "theta_E", "rate_max"};
  static const char *const ru[] = {"", "deg", "deg", "1/min"};
  if (!(rc = coning_csv_open_text(cx->job->out, "robustness.csv", 4, rn, ru,
                                  "name", &csv, err))) {
    for (size_t i = 0; i < cx->nvar && !rc; i++) {
      double row[4] = {(double)i, cx->var[i].r.theta_T / DEG,
                       cx->var[i].r.theta_E / DEG,
                       cx->var[i].r.rate_max * to_min};
      rc = coning_csv_row_text(csv, row, cx->var[i].name, err);
    }
    rc = coning_csv_end(csv, rc, err);
  }
  return rc;
}

/* The plot: rate and time constant against cone angle (log axis). */
static int plot(cs_run *cx, const env_curve *ec, coning_err *err)
{
  int rc = CONING_OK;
  double *x = malloc(cx->n * sizeof *x), *yr = malloc(cx->n * sizeof *yr);
  double *yt = malloc(cx->n * sizeof *yt), *yd = malloc(cx->n * sizeof *yd);
  double *gx = malloc(cx->n * sizeof *gx), *gy = malloc(cx->n * sizeof *gy);
  double *dx = malloc(cx->n * sizeof *dx), *dy = malloc(cx->n * sizeof *dy);
  double *ty = malloc(cx->n * sizeof *ty), *ry = malloc(cx->n * sizeof *ry);
  if (x && yr && yt && yd && gx && gy && dx && dy && ty && ry) {
    size_t ng = 0, nd = 0;
    for (size_t i = 0; i < cx->n; i++) {
      x[i] = cx->pt[i].cone_mid / DEG;
      yr[i] = cx->pt[i].rate * to_min;
      yd[i] = cx->ds[i] * to_min;
      ry[i] = cx->p->delta_r * to_min;
      ty[i] = cx->p->tau_r / to_min;
      if (cx->pt[i].rate > 0)
        gx[ng] = x[i], gy[ng++] = 1.0 / cx->pt[i].rate / to_min;
      else
        dx[nd] = x[i], dy[nd++] = -1.0 / cx->pt[i].rate / to_min;
    }
    coning_figure fig;
    memset(&fig, 0, sizeof fig);
    fig.title = "AE-C coning rate vs cone angle (000 Fig. 7), simulation";
    fig.width = 1000, fig.height = 900; /* room for the legend */
    char ta[160], tb[160], el[3][80];
    snprintf(ta, sizeof ta,
             "coning rate (> 0 grows); simulated theta_T %.3g deg, theta_E "
             "%.3g deg",
             cx->res.theta_T / DEG, cx->res.theta_E / DEG);
    snprintf(tb, sizeof tb,
             "coning time constant 1/|rate| (rigid spacecraft + damper: "
             "%.3g min)",
             cx->p->tau_r / to_min);
    static const char *const what[3] = {"decays", "grows to theta_E",
                                        "decays to theta_E"};
    for (int k = 0; k < 3; k++)
      snprintf(el[k], sizeof el[k], "long run from %.3g deg (%s)",
               cx->env.theta0[k] / DEG, what[k]);
    coning_panel *a = &fig.panel[0];
    a->title = ta;
    a->xlabel = "cycle-mean platform cone angle (deg)";
    a->ylabel = "rate (1/min)";
    a->logx = 1;
    a->series[a->nseries++] =
        (coning_series){x, yr, cx->n, "simulation: scan of initial angles", 1};
    for (int k = 0; k < 3; k++) /* one line per long run */
      if (ec->ne_run[k + 1] > ec->ne_run[k] + 1)
        a->series[a->nseries++] =
            (coning_series){ec->x + ec->ne_run[k], ec->y + ec->ne_run[k],
                            ec->ne_run[k + 1] - ec->ne_run[k], el[k], 0};
    if (cx->have_theory)
      a->series[a->nseries++] =
          (coning_series){x, yd, cx->n, "theory delta_s (Eqs. 17-18)", 2};
    a->series[a->nseries++] =
        (coning_series){x, ry, cx->n, "rigid spacecraft delta_r", 2};
    /* the interesting band: decay of the rigid spacecraft to the largest
     * growth (small-cone interface damping is far stronger, off scale).
     * The legend is stacked text at the top right, 0.07 of the panel
     * height per series (core plot.c): the top is raised until the
     * legend's lowest line clears the data in the right third of the
     * log axis, where its right-aligned text lies. */
    a->ymin = 3.0 * cx->p->delta_r * to_min;
    double xl = INFINITY, xh = -INFINITY, yR = -INFINITY;
    for (size_t s2 = 0; s2 < a->nseries; s2++)
      for (size_t i = 0; i < a->series[s2].n; i++)
        if (a->series[s2].x[i] > 0 && isfinite(a->series[s2].y[i]))
          xl = fmin(xl, a->series[s2].x[i]), xh = fmax(xh, a->series[s2].x[i]);
    const double xcut = xh * pow(xl / xh, 0.4);
    for (size_t s2 = 0; s2 < a->nseries; s2++)
      for (size_t i = 0; i < a->series[s2].n; i++)
        if (a->series[s2].x[i] >= xcut && isfinite(a->series[s2].y[i]))
          yR = fmax(yR, a->series[s2].y[i]);
    const double ytop = isfinite(cx->res.rate_max) && cx->res.rate_max > 0
                            ? 1.15 * cx->res.rate_max * to_min
                            : -0.5 * cx->p->delta_r * to_min;
    const double fl = 0.07 * (double)a->nseries + 0.06; /* legend depth */
    a->ymax = fmax(ytop, isfinite(yR) ? (yR - fl * a->ymin) / (1 - fl) : ytop);
    coning_panel *b = &fig.panel[1];
    b->title = tb;
    b->xlabel = "cycle-mean platform cone angle (deg)";
    b->ylabel = "time constant (min)";
    b->logx = 1;
    b->logy = 1;
    if (ng)
      b->series[b->nseries++] =
          (coning_series){gx, gy, ng, "growth (theta_T < cone < theta_E)", 1};
    if (nd) b->series[b->nseries++] = (coning_series){dx, dy, nd, "decay", 1};
    b->series[b->nseries++] =
        (coning_series){x, ty, cx->n, "rigid spacecraft + ring damper", 2};
    /* the same headroom on the log axis; time constants diverge where
     * the rate changes sign, so the top is capped at 100 tau_r (points
     * beyond are off scale: no growth or decay to speak of) */
    {
      const double cap = 100.0 * cx->p->tau_r / to_min;
      double lo = INFINITY, yb = -INFINITY;
      for (size_t s2 = 0; s2 < b->nseries; s2++)
        for (size_t i = 0; i < b->series[s2].n; i++) {
          const double yv = b->series[s2].y[i], xv = b->series[s2].x[i];
          if (!(yv > 0) || !isfinite(yv)) continue;
          lo = fmin(lo, yv);
          if (xv >= xcut) yb = fmax(yb, fmin(yv, cap));
        }
      if (isfinite(lo) && isfinite(yb)) {
        const double fb = 0.07 * (double)b->nseries + 0.06;
        b->ymin = 0.7 * lo;
        b->ymax = pow(10.0, (log10(yb) - fb * log10(b->ymin)) / (1 - fb));
      }
    }
    fig.npanels = 2;
    rc = coning_plot_write(&fig, cx->job->out, "cone_sweep", err);
  } else {
    rc = coning_errf(err, CONING_ENOMEM, "cone_sweep: out of memory");
  }
  free(x), free(yr), free(yt), free(yd), free(gx), free(gy);
  free(dx), free(dy), free(ty), free(ry);
  return rc;
}

static int write_files(cs_run *cx, coning_err *err)
{
  progress(cx->job, 0.9, "cone_sweep: writing");
  env_curve ec;
  memset(&ec, 0, sizeof ec);
  int rc = write_scan(cx, err);
  if (!rc && cx->s->envelope) rc = write_envelope(cx, &ec, err);
  if (!rc && cx->var) rc = write_robustness(cx, err);
  if (!rc) rc = plot(cx, &ec, err);
  free(ec.x);
  free(ec.y);
  return rc;
}

static int run(coning_job *job, coning_err *err)
{
  const coning_case *c = job->c;
  cs_run cx;
  memset(&cx, 0, sizeof cx);
  cx.job = job;
  cx.sum = job->summary;
  cx.nt = job->nthreads;
  cx.s = c->s;
  cx.p = c->p;
  cx.n = (size_t)cx.s->n_cones;
  sim_opts_from(cx.s, &cx.o);
  int rc = CONING_OK;
  cx.th = calloc(cx.n, sizeof *cx.th);
  cx.ds = calloc(cx.n, sizeof *cx.ds);
  cx.pt = calloc(cx.n, sizeof *cx.pt);
  if (!cx.th || !cx.pt || !cx.ds)
    rc = coning_errf(err, CONING_ENOMEM, "cone_sweep: out of memory");
  if (!rc) rc = coning_model_ws_alloc(c->model, cx.p, &cx.aw, err);
  if (!rc) rc = scan(&cx, err);
  if (!rc) theory(&cx);
  if (!rc && cx.s->envelope) rc = envelope(&cx, err);
  if (!rc && cx.s->fit) rc = fit(&cx, err);
  if (!rc && cx.s->robustness) rc = robustness(&cx, err);
  if (!rc && cx.s->damper_sizing) rc = damper_sizing(&cx, err);
  if (!rc && job->out) rc = write_files(&cx, err);
  if (!rc) progress(job, 1.0, "cone_sweep: done");
  for (int k = 0; k < 3; k++)
    coning_rate_free(cx.env.r[k]);
  free(cx.var);
  free(cx.th), free(cx.pt), free(cx.ds);
  coning_model_ws_free(c->model, cx.aw);
  return rc;
}

const coning_analysis coning_analysis_cone_sweep = {
    "cone_sweep",
    "000 Fig. 7, Eqs. (11a)-(11c), (12), (22); Discussion of Results",
    "AE-C coning rate/time constant vs cone angle by simulation; theta_T, "
    "theta_E; (c, rho-bar) root search vs the theory; robustness checks",
    settings,
    CONING_COUNT(settings),
    sizeof(cs_settings),
    "aec_bearing",
    check,
    run,
    NULL,
};
