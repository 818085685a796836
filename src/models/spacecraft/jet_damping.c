/* jet_damping.c: coning of a spinning rocket stage with variable mass and
 * jet damping. Seed 003 (Platus), Eqs. (23)-(29), integrated as the full
 * nonlinear Euler-angle equations (8)-(12) with variable inertia
 * (reconstructed, coning_sc.h):
 *   M(t) = M0 + Mdot t (linear, 003 before Fig. 4), I = M k^2 with k
 *   constant (Eq. 28), I_x = mu I (mu constant);
 *   jet damping of the transverse rate, Eq. (23) in vector form:
 *     M_eta = Mdot ell^2 thetadot, M_zeta = Mdot ell^2 psidot sin(theta)
 *   (the paper writes the yaw part for the lateral rate psidot theta; the
 *   pitch part is the same jet force acting on the other transverse rate);
 *   spin jet damping, Eq. (24): M_xi = Mdot R^2 F p (roll: jet), or p held
 *   constant as Eqs. (26)-(29) assume (roll: constant).
 * The closed form Eq. (29), theta = theta0 (M/M0)^(ell^2/k^2 - 1), is the
 * small-angle quasi-steady solution with p constant; with Eq. (25) acting
 * the exponent becomes ell^2/k^2 - R^2 F/(mu k^2) (tan(theta) = H_t/H_a,
 * derived in docs/coning-spacecraft.md). The code pam_slag shares is
 * burn.c (the slag terms of Eqs. 30-31 are zero here). */
#include <math.h>
#include <stddef.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>
#include "coning/coning_sc.h"

typedef coning_sc_burn_params P;

static const coning_param params[] = {
    CONING_SC_BURN_PARAMS(P),
};

static const coning_quantity derived[] = {
    CONING_DERIVED(P, ell, "ell", "m", "jet-damping arm"),
    CONING_DERIVED(P, jd_fraction, "jd_fraction", "1",
                   "net share of 1-D jet damping"),
    CONING_DERIVED(P, l2k2, "l2k2", "1", "ell^2/k^2"),
    CONING_DERIVED(P, n_exp, "n_exp", "1",
                   "ell^2/k^2 - 1, exponent of Eq. (29)"),
    CONING_DERIVED(P, p_exp, "p_exp", "1",
                   "p = p0 (M/M0)^p_exp (Eq. 25 integrated)"),
    CONING_DERIVED(P, M_end, "M_end", "kg", "mass at burnout"),
    CONING_DERIVED_DISP(P, theta_end_paper, "theta_end_eq29", "rad", "deg",
                        180.0 / M_PI,
                        "theta at burnout, Eq. (29) (Eq. 31 with slag)"),
    CONING_DERIVED_DISP(P, theta_end_tan, "theta_end_tan", "rad", "deg",
                        180.0 / M_PI,
                        "theta at burnout, nonlinear quasi-steady closed form"),
};

static int derive(void *vp, const coning_derive_ctx *ctx, coning_err *err)
{
  (void)ctx; /* reads no files */
  P *p = vp;
  p->T = p->mdot_s = p->r_s = 0.0; /* no slag in this model */
  return coning_sc_burn_derive(p, err);
}

const coning_model coning_model_jet_damping = {
    .name = "jet_damping",
    .cite = "003 Eqs. (23)-(29)",
    .doc = "spinning stage with variable mass and jet damping (Euler angles)",
    .params = params,
    .nparams = CONING_COUNT(params),
    .derived = derived,
    .nderived = CONING_COUNT(derived),
    .derive = derive,
    CONING_SC_BURN_MODEL_COMMON,
};
