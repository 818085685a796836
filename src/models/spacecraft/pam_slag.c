/* pam_slag.c: PAM-type spinning upper stage with variable mass, jet damping
 * and a slag mass building up in the aft motor. Seed 003 (Platus), Eqs.
 * (30)-(31), Table 1, Fig. 4: the jet_damping equations (burn.c,
 * Eqs. 8-12 and 23-25) plus the yaw moment of the thrust acceleration T/M
 * acting on the slag mass m = mdot t held at eta = r in the precessing frame,
 *   M_zeta = T m r / M                                            (30)
 * during the burn. The paper's closed form integrates Eq. (31),
 *   thetadot - (ell^2/k^2 - 1)(Mdot/M) theta = T mdot t r/(mu p k^2 M^2),
 * (the OCR prints "Tmtr"; with m = mdot t the numerator is T mdot t r, the
 * only reading consistent with Eq. 30 and the yaw balance mu p thetadot =
 * M_zeta/I). Like the paper we neglect the slag's own inertia and the
 * centre-of-mass shift it causes. The slag build-up rate that gives a
 * target burnout coning angle is found by a Brent root search on full
 * integrations (coning_sc_pam_slag_rate, on coning_solve_root1). */
#include <math.h>
#include <stddef.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>
#include "coning/coning_sc.h"
#include "coning/integrate.h"
#include "coning/solve.h"

typedef coning_sc_burn_params P;

static const coning_param params[] = {
    CONING_SC_BURN_PARAMS(P),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P, T, "T", "N", NAN, 0, INFINITY, 0,
                      "thrust T (003 Table 1: 57,827 N)"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P, mdot_s, "mdot", "kg/s", NAN, 0, INFINITY, 0,
        "slag build-up rate mdot (Table 1: 5 lb/85 s = 0.0267 kg/s)"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P, r_s, "r", "m", NAN, -INFINITY, INFINITY, 0,
        "slag radial position r at eta = r (Table 1: 0.457 m; < 0 damps)"),
};

static const coning_quantity derived[] = {
    CONING_DERIVED(P, ell, "ell", "m", "jet-damping arm"),
    CONING_DERIVED(P, jd_fraction, "jd_fraction", "1",
                   "net share of 1-D jet damping"),
    CONING_DERIVED(P, n_exp, "n_exp", "1", "ell^2/k^2 - 1 (Eq. 31)"),
    CONING_DERIVED(P, p_exp, "p_exp", "1", "roll-rate exponent"),
    CONING_DERIVED(P, M_end, "M_end", "kg", "mass at burnout"),
    CONING_DERIVED(P, m_slag, "m_slag", "kg", "slag mass at burnout"),
    CONING_DERIVED_DISP(P, theta_end_paper, "theta_end_eq31", "rad", "deg",
                        180.0 / M_PI, "theta at burnout, Eq. (31) closed form"),
    CONING_DERIVED_DISP(P, theta_end_tan, "theta_end_tan", "rad", "deg",
                        180.0 / M_PI,
                        "theta at burnout, nonlinear quasi-steady closed form"),
};

static int derive(void *vp, const coning_derive_ctx *ctx, coning_err *err)
{
  (void)ctx; /* reads no files */
  return coning_sc_burn_derive(vp, err);
}

const coning_model coning_model_pam_slag = {
    .name = "pam_slag",
    .cite = "003 Eqs. (23)-(31), Table 1",
    .doc = "PAM-type stage: jet damping, variable inertia and a slag mass "
           "yaw moment (Euler angles)",
    .params = params,
    .nparams = CONING_COUNT(params),
    .derived = derived,
    .nderived = CONING_COUNT(derived),
    .derive = derive,
    CONING_SC_BURN_MODEL_COMMON,
};

/* theta at burnout is affine in mdot_s in the closed forms (tan theta for
 * form 1): evaluate at mdot_s = 0 and 1 and solve. */
double coning_sc_pam_slag_rate_closed(const P *p, double theta_target, int form)
{
  P q = *p;
  q.mdot_s = 0.0;
  const double f0 = coning_sc_burn_theta(&q, q.t_burn, form);
  q.mdot_s = 1.0;
  const double f1 = coning_sc_burn_theta(&q, q.t_burn, form);
  if (form) return (tan(theta_target) - tan(f0)) / (tan(f1) - tan(f0));
  return (theta_target - f0) / (f1 - f0);
}

typedef struct {
  P q;
  coning_integ *w;
  double target;
  coning_err *err;
  int rc;
} slag_ctx;

static double burnout_miss(double mdot, void *vc)
{
  slag_ctx *x = vc;
  double y0[CONING_SC_NEULER], y1[CONING_SC_NEULER];
  coning_integ_stats st;
  if (x->rc) return NAN;
  x->q.mdot_s = mdot;
  if ((x->rc = coning_sc_burn_derive(&x->q, x->err)) ||
      (x->rc = coning_integ_set_params(x->w, &x->q, x->err)) ||
      (x->rc = coning_sc_burn_init(&x->q, y0, x->err)) ||
      (x->rc = coning_integ_run(x->w, y0, NULL, NULL, y1, &st, x->err)))
    return NAN;
  return y1[CONING_SC_THETA] - x->target;
}

int coning_sc_pam_slag_rate(const P *p, double theta_target, double rtol,
                            double *mdot_s, int *iterations, coning_err *err)
{
  *mdot_s = NAN;
  if (iterations) *iterations = 0;
  if (!(theta_target > 0.0 && theta_target < M_PI / 2))
    return coning_errf(err, CONING_EINPUT,
                       "theta_target: expected an angle in (0, 90) deg, got "
                       "%g rad",
                       theta_target);
  slag_ctx x;
  memset(&x, 0, sizeof x);
  x.q = *p, x.target = theta_target, x.err = err;
  coning_integ_opts o;
  coning_integ_opts_default(&o);
  o.rtol = rtol, o.atol = 1e-3 * rtol, o.t_end = p->t_burn, o.dt_out = 0;
  if (!(x.w = coning_integ_alloc(&coning_model_pam_slag, &x.q, &o, err)))
    return err->code;
  int rc = CONING_OK;
  double lo = 0.0, flo = burnout_miss(lo, &x);
  if (x.rc) goto out;
  if (flo >= 0.0) {
    rc = coning_errf(err, CONING_EINPUT,
                     "theta_target: %g deg is reached without slag (burnout "
                     "angle %g deg); expected a larger target",
                     theta_target * 180 / M_PI,
                     (flo + theta_target) * 180 / M_PI);
    goto out;
  }
  /* bracket from the closed-form estimate, doubling until theta overshoots */
  double hi = coning_sc_pam_slag_rate_closed(p, theta_target, 1);
  if (!(hi > 0.0) || !isfinite(hi)) hi = 1e-3;
  hi *= 1.25;
  double fhi = burnout_miss(hi, &x);
  for (int k = 0; k < 60 && !x.rc && fhi < 0.0; k++)
    lo = hi, flo = fhi, hi *= 2.0, fhi = burnout_miss(hi, &x);
  if (x.rc) goto out;
  if (!(fhi >= 0.0)) {
    rc = coning_errf(err, CONING_ENUMERIC,
                     "slag root search: no slag rate up to %g kg/s reaches "
                     "%g deg",
                     hi, theta_target * 180 / M_PI);
    goto out;
  }
  /* the miss is smooth and nearly linear in mdot: 1e2 iterations is ample;
   * stop at a relative width a few times the integrator tolerance. The
   * bracket's values are passed on, so no end is integrated twice. */
  coning_root1_opts ro = {lo, hi, flo, fhi, 0.0, 10.0 * rtol, 0.0, 100};
  coning_root1_result rr;
  rc = coning_solve_root1(burnout_miss, &x, &ro, &rr, err);
  if (x.rc) {
    rc = x.rc;
  } else if (rc) {
    coning_err_prefix(err, "slag root search: ");
  } else {
    *mdot_s = rr.root;
    if (iterations) *iterations = rr.iterations;
  }
out:
  if (!rc && x.rc) rc = x.rc;
  coning_integ_free(x.w);
  return rc;
}
