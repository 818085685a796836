/* missile_linear.c: linearised pitch/yaw motion of a spinning, nominally
 * axisymmetric missile at constant roll rate. Seed 003, "Missile Equations
 * of Motion" and "Yaw Moment Undamping", Eqs. (32)-(48), with the
 * nomenclature's starred coefficients.
 *
 * The paper states the quasi-steady results (36), (41), (45) without the
 * equations they come from (its Refs. 30-32). We integrate the small-angle
 * rigid-body equations they linearise, in the non-rolling aeroballistic
 * frame, with complex angles z = (beta component) + i (alpha component):
 *   Phi   axis direction, Gamma flight-path direction, xi = Phi - Gamma
 *   Gamma-dot = C_La* xi                                   (lift turns V)
 *   Phi-dd - i mu p Phi-d = -omega^2 xi - C_mq* Phi-d - C_ma.* xi-d
 *                           + i p C_npa* xi                 (moments / I)
 *   Y-dot = u Gamma                              (lateral CG displacement)
 * The first two follow from h = I_x p e + I e x e-dot for the axis e (the
 * transverse angular momentum is I_x p Phi + i I Phi-dot) and Eq. (34).
 * Eliminating Phi gives, exactly,
 *   xi-dd + (nu - i mu p) xi-d + (omega^2 + C_mq* C_La* - i nu_m p) xi = 0
 * with nu, nu_m of (42), (43); its roots s_+- are the exact exponents, and
 * the first-order expansion s = i psi-dot + delta of them reproduces (35),
 * (36), the yaw equation (41) and the exponents (45)-(46) term by term
 * (docs/coning-missile.md). The product C_mq* C_La* (second order in the
 * damping) is what the paper's theory drops beside omega^2. */
#include <complex.h>
/* complex.h defines I; the params struct has a field I (inertia) */
#undef I
#define CI _Complex_I
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>
#include "coning/missile.h"

/* ---- the model table ---- */

static const coning_param params[] = {
    CONING_MISSILE_PARAMS,
    CONING_PARAM_REAL(CONING_SEC_INITIAL, coning_missile_params, alpha0,
                      "alpha", "rad", 0.0, -M_PI / 4, M_PI / 4, 0,
                      "initial angle of attack alpha = Im xi (small angles)"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, coning_missile_params, beta0, "beta",
                      "rad", 0.0, -M_PI / 4, M_PI / 4, 0,
                      "initial sideslip beta = Re xi"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, coning_missile_params, dalpha0,
                      "alpha_rate", "rad/s", 0.0, -INFINITY, INFINITY, 0,
                      "initial alpha-dot (mode: given)"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, coning_missile_params, dbeta0,
                      "beta_rate", "rad/s", 0.0, -INFINITY, INFINITY, 0,
                      "initial beta-dot (mode: given)"),
    CONING_PARAM_ENUM(
        CONING_SEC_INITIAL, coning_missile_params, mode, "mode",
        "given|plus|minus", 0,
        "given rates, or a pure + / - coning mode through (beta, alpha)"),
};

static const coning_quantity derived[] = {
    CONING_DERIVED(coning_missile_params, mu, "mu", "1", "I_x / I"),
    CONING_DERIVED(
        coning_missile_params, q_eff, "q_used", "Pa",
        "dynamic pressure used (q_inf, or rho u^2/2; nan: derivative inputs)"),
    CONING_DERIVED(coning_missile_params, S_eff, "S_used", "m^2",
                   "reference area used (S, or pi d^2/4)"),
    CONING_DERIVED(coning_missile_params, La, "L_theta", "N",
                   "lift derivative per rad"),
    CONING_DERIVED(coning_missile_params, xs, "x_s", "m", "static margin"),
    CONING_DERIVED(
        coning_missile_params, omega2, "omega2", "1/s^2",
        "omega^2 = L_theta x_s / I (Eq. 34; < 0 statically unstable)"),
    CONING_DERIVED(coning_missile_params, omega, "omega", "rad/s",
                   "natural pitch frequency (Eq. 34)"),
    CONING_DERIVED(coning_missile_params, p_r, "p_r", "rad/s", "mu p/2"),
    CONING_DERIVED(coning_missile_params, Omega, "Omega", "rad/s",
                   "(p_r^2 + omega^2)^1/2"),
    CONING_DERIVED(
        coning_missile_params, Sg, "S_g", "1",
        "gyroscopic stability factor p_r^2/(-omega^2) (inf if omega^2 > 0)"),
    CONING_DERIVED(coning_missile_params, psi_p, "psi_dot_plus", "rad/s",
                   "+ mode precession rate p_r + Omega (Eq. 36)"),
    CONING_DERIVED(coning_missile_params, psi_m, "psi_dot_minus", "rad/s",
                   "- mode precession rate p_r - Omega (Eq. 36)"),
    CONING_DERIVED(coning_missile_params, CLa_s, "CLa_star", "1/s",
                   "C_La q S/(m u)"),
    CONING_DERIVED(coning_missile_params, Cmq_s, "Cmq_star", "1/s",
                   "-C_mq q S d^2/(2 I u)"),
    CONING_DERIVED(coning_missile_params, Cmad_s, "Cmadot_star", "1/s",
                   "-C_ma. q S d^2/(2 I u)"),
    CONING_DERIVED(coning_missile_params, Cnpa_s, "Cnpa_star", "1/s",
                   "C_npa q S d^2/(2 I u)"),
    CONING_DERIVED(coning_missile_params, nu, "nu", "1/s",
                   "damping parameter (Eq. 42)"),
    CONING_DERIVED(coning_missile_params, nu_m, "nu_m", "1/s",
                   "yaw moment parameter (Eq. 43)"),
    CONING_DERIVED(coning_missile_params, sigma, "sigma", "1/s^2",
                   "nu p_r - nu_m p (Eq. 46)"),
    CONING_DERIVED(coning_missile_params, lambda_p, "lambda_plus", "1/s",
                   "+ mode damping exponent (Eq. 45; > 0 damps)"),
    CONING_DERIVED(coning_missile_params, lambda_m, "lambda_minus", "1/s",
                   "- mode damping exponent (Eq. 45; > 0 damps)"),
    CONING_DERIVED(coning_missile_params, ell, "ell", "m",
                   "precession-centre distance k^2/x_s (Eq. 38)"),
    CONING_DERIVED(coning_missile_params, p_crit, "p_crit", "rad/s",
                   "critical roll rate omega/(1-mu)^1/2 (Eq. 49)"),
    CONING_DERIVED(
        coning_missile_params, zeta, "zeta", "1",
        "roll-resonance damping ratio (nu - nu_m)/(2 omega (1-mu)^1/2)"),
};

static const coning_quantity outputs[] = {
    CONING_OUTPUT_DISP("alpha", "rad", "deg", 180.0 / M_PI,
                       "angle of attack alpha = Im xi"),
    CONING_OUTPUT_DISP("beta", "rad", "deg", 180.0 / M_PI,
                       "sideslip beta = Re xi"),
    CONING_OUTPUT_DISP("Theta", "rad", "deg", 180.0 / M_PI,
                       "total angle of attack |xi|"),
    CONING_OUTPUT_DISP("theta", "rad", "deg", 180.0 / M_PI,
                       "coning angle of the axis about the mean flight path"),
    CONING_OUTPUT("r_cg", "m", "CG coning radius about the mean flight line"),
    CONING_OUTPUT_DISP("alpha_cf", "rad", "deg", 180.0 / M_PI,
                       "alpha of the closed-form epicycle (exact roots)"),
    CONING_OUTPUT_DISP("beta_cf", "rad", "deg", 180.0 / M_PI,
                       "beta of the closed-form epicycle (exact roots)"),
};

static const int plot_outputs[] = {0, 1, 2, 3, -1};

static int derive(void *vp, const coning_derive_ctx *ctx, coning_err *err)
{
  (void)ctx; /* reads no files */
  return coning_missile_derive(vp, err);
}

static int init(const void *vp, double y0[], coning_err *err)
{
  const coning_missile_params *p = vp;
  (void)err;
  memset(y0, 0, CONING_MSL_NSTATE * sizeof *y0);
  /* Gamma(0) = 0, Y(0) = 0: the initial flight line is the reference */
  y0[CONING_MSL_PHI_B] = p->xi0_b;
  y0[CONING_MSL_PHI_A] = p->xi0_a;
  y0[CONING_MSL_DPHI_B] = p->dxi0_b + p->CLa_s * p->xi0_b;
  y0[CONING_MSL_DPHI_A] = p->dxi0_a + p->CLa_s * p->xi0_a;
  return CONING_OK;
}

static int rhs(double t, const double y[], double dydt[], const void *vp,
               void *ws)
{
  (void)ws;
  const coning_missile_params *p = vp;
  (void)t; /* autonomous */
  const double xb = y[CONING_MSL_PHI_B] - y[CONING_MSL_GAM_B];
  const double xa = y[CONING_MSL_PHI_A] - y[CONING_MSL_GAM_A];
  const double db = y[CONING_MSL_DPHI_B], da = y[CONING_MSL_DPHI_A];
  const double gb = p->CLa_s * xb, ga = p->CLa_s * xa; /* Gamma-dot */
  const double xdb = db - gb, xda = da - ga;           /* xi-dot */
  const double mp = p->mu * p->p, pn = p->p * p->Cnpa_s;
  dydt[CONING_MSL_PHI_B] = db;
  dydt[CONING_MSL_PHI_A] = da;
  /* i z = (-z_a, z_b) */
  dydt[CONING_MSL_DPHI_B] =
      -mp * da - p->omega2 * xb - p->Cmq_s * db - p->Cmad_s * xdb - pn * xa;
  dydt[CONING_MSL_DPHI_A] =
      mp * db - p->omega2 * xa - p->Cmq_s * da - p->Cmad_s * xda + pn * xb;
  dydt[CONING_MSL_GAM_B] = gb;
  dydt[CONING_MSL_GAM_A] = ga;
  dydt[CONING_MSL_Y_B] = p->u * y[CONING_MSL_GAM_B];
  dydt[CONING_MSL_Y_A] = p->u * y[CONING_MSL_GAM_A];
  return coning_rhs_status(dydt, CONING_MSL_NSTATE);
}

static int jac(double t, const double y[], double *dfdy, double dfdt[],
               const void *vp, void *ws)
{
  (void)ws;
  (void)t, (void)y;
  coning_missile_matrix(vp, dfdy);
  for (int i = 0; i < CONING_MSL_NSTATE; i++)
    dfdt[i] = 0.0;
  return GSL_SUCCESS;
}

static void output(double t, const double y[], const void *vp, void *ws,
                   double out[])
{
  (void)ws;
  const coning_missile_params *p = vp;
  const double xb = y[CONING_MSL_PHI_B] - y[CONING_MSL_GAM_B];
  const double xa = y[CONING_MSL_PHI_A] - y[CONING_MSL_GAM_A];
  out[0] = xa;
  out[1] = xb;
  out[2] = hypot(xb, xa);
  out[3] = hypot(y[CONING_MSL_PHI_B] - p->Gm_b, y[CONING_MSL_PHI_A] - p->Gm_a);
  out[4] = hypot(y[CONING_MSL_Y_B] - p->Ym0_b - p->u * p->Gm_b * t,
                 y[CONING_MSL_Y_A] - p->Ym0_a - p->u * p->Gm_a * t);
  coning_missile_epicycle(p, 1, t, &out[6], &out[5]);
}

/* Steady motion for linear_stability: straight flight, xi = 0 (the state
 * is the perturbation). The lateral displacement Y is cyclic (Y' = u
 * Gamma, nothing depends on Y) and dropped; the moments depend on Phi -
 * Gamma only, so a common tilt of axis and flight path, (Phi, Gamma) +=
 * (d, d), is a steady motion too: two zero roots (beta and alpha
 * components). The other four are the exact roots s_+-, s_+-* of the
 * linear system (derive()'s s_re, s_im: the coning modes of Eq. 48). */
static int steady(const void *vp, void *ws, coning_steady *s, coning_err *err)
{
  const coning_missile_params *p = vp;
  (void)ws, (void)err;
  const double wref = fmax(fmax(fabs(p->s_im[0]), fabs(p->s_im[1])), 1e-3);
  coning_steady_keep(s, CONING_MSL_PHI_B, CONING_COORD_NUTATION, 1.0, 0);
  coning_steady_keep(s, CONING_MSL_PHI_A, CONING_COORD_NUTATION, 1.0, 1);
  coning_steady_keep(s, CONING_MSL_DPHI_B, CONING_COORD_NUTATION, wref, 0);
  coning_steady_keep(s, CONING_MSL_DPHI_A, CONING_COORD_NUTATION, wref, 1);
  coning_steady_keep(s, CONING_MSL_GAM_B, CONING_COORD_PATH, 1.0, 2);
  coning_steady_keep(s, CONING_MSL_GAM_A, CONING_COORD_PATH, 1.0, 3);
  double *b = coning_steady_null(s, "axis and path tilted together (beta)");
  b[0] = b[4] = 1.0;
  double *a = coning_steady_null(s, "axis and path tilted together (alpha)");
  a[1] = a[5] = 1.0;
  snprintf(s->note, sizeof s->note,
           "non-rolling aeroballistic frame, perturbations of straight "
           "flight at p = %g rad/s; lateral displacement Y dropped (cyclic)",
           p->p);
  return CONING_OK;
}

static const char *state_name(const void *p, size_t i)
{
  static const char *const names[] = {
      "Phi_beta",   "Phi_alpha",   "Phi_beta_dot", "Phi_alpha_dot",
      "Gamma_beta", "Gamma_alpha", "Y_beta",       "Y_alpha"};
  (void)p;
  return i < CONING_MSL_NSTATE ? names[i] : "?";
}

const coning_model coning_model_missile_linear = {
    .name = "missile_linear",
    .cite = "003 Eqs. (32)-(48)",
    .doc = "spinning missile, linear pitch/yaw + lateral CG motion at "
           "constant roll rate (epicycle, Magnus)",
    .params = params,
    .nparams = CONING_COUNT(params),
    .derived = derived,
    .nderived = CONING_COUNT(derived),
    .outputs = outputs,
    .noutputs = CONING_COUNT(outputs),
    .params_size = sizeof(coning_missile_params),
    .nstate = CONING_MSL_NSTATE,
    .derive = derive,
    .init = init,
    .rhs = rhs,
    .jac = jac,
    .output = output,
    .state_name = state_name,
    .next_event = NULL,
    .apply_event = NULL,
    .steady = steady,
    .cone_output = 2,
    .phase_output = 1,
    .plot_outputs = plot_outputs,
    /* the linear theory (Eqs. 32-48) needs sin(alpha) ~ alpha */
    .cone_valid_max = 30.0 * M_PI / 180.0,
};
