/* missile_roll.c: roll resonance lock-in of a nominally axisymmetric
 * missile with a CG offset y from the aerodynamic axis and an orthogonal
 * trim asymmetry tau (zero-roll trim angle Theta_T). Seed 003, "Roll
 * Resonance Lock-In", Eqs. (49)-(50), Fig. 8.
 *
 * The paper quotes the quasi-steady result (its Ref. 32) without the
 * equations. We integrate, in the non-rolling frame (xi = beta + i alpha),
 *   xi-dd + (nu - i mu p) xi-d + (omega^2 - i nu_m p) xi
 *         = omega^2 Theta_T e^{i phi_r}          (body-fixed trim moment)
 *   phi_r-dot = p
 *   p-dot = C_lp* (p - p_ss) + (L_theta y / I_x) Re(xi e^{-i phi_r})
 * The first is the standard aeroballistic angle-of-attack equation of
 * missile_linear.c without the second-order product C_mq* C_La* (the
 * paper's theory); the trim moment omega^2 Theta_T rolls with the body.
 * The roll torque is the lift L_theta Theta acting on the moment arm
 * y cos(phi), phi the lag of xi behind the trim direction (Fig. 8b). The
 * constant torque y tau of the trim force itself, and the roll drive (fin
 * cant), are in p_ss: the roll rate the vehicle would settle at without the
 * asymmetries. With p held constant, xi = Theta_T e^{i p t} /
 * (1 - lambda^2 + 2 i zeta lambda) is the exact steady state, i.e.
 * Eqs. (49)-(50) with lambda = p/p_crit, p_crit = omega/(1-mu)^1/2 and
 * 2 zeta = (nu - nu_m)/(omega (1-mu)^1/2); the paper's 2 zeta = (nu -
 * mu C_La*)/(omega (1-mu)^1/2) is this with no Magnus moment (C_npa = 0).
 * p-dot xi terms of the gyroscopic moment (third order) are dropped. */
#include <math.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_roots.h>
#include "coning/missile.h"
/* ---- the model table ---- */

static const coning_param params[] = {
    CONING_MISSILE_PARAMS,
    CONING_PARAM_REAL(CONING_SEC_PARAM, coning_missile_params, C_lp, "C_lp",
                      "1", NAN, -INFINITY, INFINITY, CONING_F_DERIVED_OK,
                      "roll damping C_lp (< 0 damps)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, coning_missile_params, L_p, "L_p",
                      "N m s", NAN, -INFINITY, INFINITY, CONING_F_DERIVED_OK,
                      "roll damping L_p, N m s/rad"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, coning_missile_params, y_cg, "y", "m", 0.0, -INFINITY,
        INFINITY, 0,
        "CG offset y from the aerodynamic axis (Fig. 8a; > 0 locks in)"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, coning_missile_params, theta_T, "theta_T", "rad", NAN,
        0, M_PI / 4, 0,
        "trim asymmetry tau as its zero-roll trim angle Theta_T (Eq. 49)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, coning_missile_params, p_ss, "p_ss",
                      "rad/s", NAN, -INFINITY, INFINITY, CONING_F_DERIVED_OK,
                      "steady roll rate of the roll drive without asymmetry"),
    CONING_PARAM_BOOL(
        CONING_SEC_PARAM, coning_missile_params, roll_free, "roll_free", 1,
        "integrate the roll equation (false: p held at its initial value)"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, coning_missile_params, alpha0,
                      "alpha", "rad", 0.0, -M_PI / 4, M_PI / 4, 0,
                      "initial angle of attack alpha = Im xi"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, coning_missile_params, beta0, "beta",
                      "rad", 0.0, -M_PI / 4, M_PI / 4, 0,
                      "initial sideslip beta = Re xi"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, coning_missile_params, dalpha0,
                      "alpha_rate", "rad/s", 0.0, -INFINITY, INFINITY, 0,
                      "initial alpha-dot"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, coning_missile_params, dbeta0,
                      "beta_rate", "rad/s", 0.0, -INFINITY, INFINITY, 0,
                      "initial beta-dot"),
    CONING_PARAM_REAL(
        CONING_SEC_INITIAL, coning_missile_params, roll0, "roll", "rad", 0.0,
        -INFINITY, INFINITY, 0,
        "initial roll angle of the trim direction from the beta axis"),
};

static const coning_quantity derived[] = {
    CONING_DERIVED(coning_missile_params, mu, "mu", "1", "I_x / I"),
    CONING_DERIVED(coning_missile_params, omega, "omega", "rad/s",
                   "natural pitch frequency (Eq. 34)"),
    CONING_DERIVED(coning_missile_params, nu, "nu", "1/s",
                   "damping parameter (Eq. 42)"),
    CONING_DERIVED(coning_missile_params, nu_m, "nu_m", "1/s",
                   "yaw moment parameter (Eq. 43)"),
    CONING_DERIVED(coning_missile_params, p_crit, "p_crit", "rad/s",
                   "critical roll rate omega/(1-mu)^1/2 (Eq. 49)"),
    CONING_DERIVED(coning_missile_params, zeta, "zeta", "1",
                   "damping ratio (nu - nu_m)/(2 omega (1-mu)^1/2)"),
    CONING_DERIVED(coning_missile_params, zeta_paper, "zeta_paper", "1",
                   "Eq. (49)'s (nu - mu C_La*)/(2 omega (1-mu)^1/2)"),
    CONING_DERIVED(coning_missile_params, Clp_s, "Clp_star", "1/s",
                   "roll damping rate C_lp q S d^2/(2 I_x u)"),
    CONING_DERIVED(coning_missile_params, Ky, "K_y", "1/s^2",
                   "L_theta y / I_x"),
};

static const coning_quantity outputs[] = {
    CONING_OUTPUT_DISP("alpha", "rad", "deg", 180.0 / M_PI,
                       "angle of attack alpha = Im xi"),
    CONING_OUTPUT_DISP("beta", "rad", "deg", 180.0 / M_PI,
                       "sideslip beta = Re xi"),
    CONING_OUTPUT_DISP("Theta", "rad", "deg", 180.0 / M_PI,
                       "total angle of attack |xi|"),
    CONING_OUTPUT("p", "rad/s", "roll rate"),
    CONING_OUTPUT("lambda", "1", "p / p_crit"),
    CONING_OUTPUT("Theta_ratio", "1", "Theta / Theta_T"),
    CONING_OUTPUT_DISP("phi", "rad", "deg", 180.0 / M_PI,
                       "lag of xi behind the body-fixed trim direction"),
    CONING_OUTPUT("roll_accel_asym", "1/s^2",
                  "asymmetry roll acceleration L y Theta cos(phi) / I_x"),
};

static const int plot_outputs[] = {4, 5, 6, 2, -1};

static int derive(void *vp, const coning_derive_ctx *ctx, coning_err *err)
{
  (void)ctx; /* reads no files */
  coning_missile_params *p = vp;
  int rc;
  p->mode = CONING_MSL_GIVEN;
  if ((rc = coning_missile_derive(p, err))) return rc;
  if (!(p->omega2 > 0.0) || !(p->mu < 1.0))
    return coning_errk(err, CONING_EINPUT, "parameters",
                       "roll resonance (Eq. 49) needs a statically "
                       "stable missile (x_s > 0: got %g m) with I_x < I (mu = "
                       "%g)",
                       p->xs, p->mu);
  if ((rc = coning_missile_roll_inputs(p, err))) return rc;
  if (p->roll_free && !(p->Clp_s < 0.0))
    return coning_errk(err, CONING_EINPUT,
                       !isnan(p->C_lp) ? "parameters.C_lp" : "parameters.L_p",
                       "roll damping must be negative (damping) for "
                       "roll_free, got C_lp* = %g 1/s",
                       p->Clp_s);
  return CONING_OK;
}

static int init(const void *vp, double y0[], coning_err *err)
{
  const coning_missile_params *p = vp;
  (void)err;
  y0[CONING_MSR_XI_B] = p->beta0;
  y0[CONING_MSR_XI_A] = p->alpha0;
  y0[CONING_MSR_DXI_B] = p->dbeta0;
  y0[CONING_MSR_DXI_A] = p->dalpha0;
  y0[CONING_MSR_ROLL] = p->roll0;
  y0[CONING_MSR_P] = p->p;
  return CONING_OK;
}

static int rhs(double t, const double y[], double dydt[], const void *vp,
               void *ws)
{
  (void)ws;
  const coning_missile_params *p = vp;
  (void)t; /* autonomous */
  const double xb = y[CONING_MSR_XI_B], xa = y[CONING_MSR_XI_A];
  const double db = y[CONING_MSR_DXI_B], da = y[CONING_MSR_DXI_A];
  const double pr = y[CONING_MSR_P];
  const double c = cos(y[CONING_MSR_ROLL]), s = sin(y[CONING_MSR_ROLL]);
  const double mp = p->mu * pr, np = p->nu_m * pr, wt = p->omega2 * p->theta_T;
  dydt[CONING_MSR_XI_B] = db;
  dydt[CONING_MSR_XI_A] = da;
  dydt[CONING_MSR_DXI_B] =
      -p->nu * db - mp * da - p->omega2 * xb - np * xa + wt * c;
  dydt[CONING_MSR_DXI_A] =
      -p->nu * da + mp * db - p->omega2 * xa + np * xb + wt * s;
  dydt[CONING_MSR_ROLL] = pr;
  dydt[CONING_MSR_P] =
      p->roll_free ? p->Clp_s * (pr - p->p_ss) + p->Ky * (xb * c + xa * s)
                   : 0.0;
  return coning_rhs_status(dydt, CONING_MSR_NSTATE);
}

static void output(double t, const double y[], const void *vp, void *ws,
                   double out[])
{
  (void)ws;
  const coning_missile_params *p = vp;
  (void)t;
  const double xb = y[CONING_MSR_XI_B], xa = y[CONING_MSR_XI_A];
  const double c = cos(y[CONING_MSR_ROLL]), s = sin(y[CONING_MSR_ROLL]);
  /* xi in body axes: xi e^{-i phi_r} */
  const double bb = xb * c + xa * s, ba = xa * c - xb * s;
  const double Th = hypot(xb, xa);
  out[0] = xa;
  out[1] = xb;
  out[2] = Th;
  out[3] = y[CONING_MSR_P];
  out[4] = y[CONING_MSR_P] / p->p_crit;
  out[5] = p->theta_T > 0.0 ? Th / p->theta_T : NAN;
  out[6] = 0.0 - atan2(ba, bb); /* 0.0 - : no "-0" at xi = 0 */
  out[7] = p->Ky * bb;
}

static const char *state_name(const void *p, size_t i)
{
  static const char *const names[] = {"beta",      "alpha", "beta_dot",
                                      "alpha_dot", "roll",  "p"};
  (void)p;
  return i < CONING_MSR_NSTATE ? names[i] : "?";
}

const coning_model coning_model_missile_roll = {
    .name = "missile_roll",
    .cite = "003 Eqs. (49)-(50), Fig. 8",
    .doc = "roll resonance lock-in: angle of attack and roll rate with CG "
           "offset and trim asymmetry",
    .params = params,
    .nparams = CONING_COUNT(params),
    .derived = derived,
    .nderived = CONING_COUNT(derived),
    .outputs = outputs,
    .noutputs = CONING_COUNT(outputs),
    .params_size = sizeof(coning_missile_params),
    .nstate = CONING_MSR_NSTATE,
    .derive = derive,
    .init = init,
    .rhs = rhs,
    .jac = NULL,
    .output = output,
    .state_name = state_name,
    .next_event = NULL,
    .apply_event = NULL,
    .cone_output = -1,
    .phase_output = -1,
    .plot_outputs = plot_outputs,
};
