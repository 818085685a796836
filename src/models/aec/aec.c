/* src/models/aec/aec.c -- what the two AE-C models share (seed 000):
 * the parameter table, derived quantities (Table 1 nomenclature, rebuilt
 * from Eqs. 4a/4b and 11a; see include/coning/aec.h), the bearing moment
 * M(phi) of Eqs. (5), (22) and the rigid spacecraft's damped coning
 * eigenvalue. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_interp.h>
#include "coning/aec.h"
#include "coning/linalg.h"
#include "aec_impl.h"

#define P coning_aec_params

const coning_param coning_aec_param_table[] = {
    CONING_PARAM_REAL(CONING_SEC_PARAM, P, m, "m", "kg", NAN, 0, INFINITY,
                      CONING_F_GT_MIN, "platform mass m (000 Table 1)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P, m_r, "m_rotor", "kg", NAN, 0,
                      INFINITY, CONING_F_GT_MIN, "rotor mass m' (000 Table 1)"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P, b, "b", "m", NAN, 0, INFINITY, 0,
        "|b|, platform mass centre O to connection point Q (000 Fig. 1)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P, b_r, "b_rotor", "m", NAN, 0,
                      INFINITY, 0,
                      "|b'|, Q to rotor mass centre O' (000 Fig. 1)"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P, I11, "I11", "kg m^2", NAN, 0, INFINITY,
        CONING_F_GT_MIN,
        "transverse inertia about x1 (Table 1; I-bar_11 unless inertia_reading "
        "= platform)"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P, I22, "I22", "kg m^2", NAN, 0, INFINITY,
        CONING_F_GT_MIN,
        "transverse inertia about x2 (Table 1; I-bar_22 unless inertia_reading "
        "= platform)"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P, I33, "I33", "kg m^2", NAN, 0, INFINITY,
        CONING_F_GT_MIN,
        "spin-axis inertia (Table 1; I-bar_33 unless inertia_reading = "
        "platform)"),
    CONING_PARAM_ENUM(
        CONING_SEC_PARAM, P, inertia_reading, "inertia_reading",
        "system|platform", 0,
        "how to read I11..I33: system inertias I-bar (default) or platform I"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P, A, "A", "kg m^2", NAN, 0, INFINITY,
                      CONING_F_GT_MIN,
                      "rotor transverse inertia A (000 Table 1)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P, C, "C", "kg m^2", NAN, 0, INFINITY,
                      CONING_F_GT_MIN,
                      "rotor spin-axis inertia C (000 Table 1)"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P, sigma0, "sigma0", "rad/s", NAN, -INFINITY,
        INFINITY, CONING_F_NONZERO,
        "nominal rotor spin relative to the platform sigma_0 (000 Table 1)"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P, u30, "u30", "rad/s", 0.0, -INFINITY, INFINITY, 0,
        "nominal platform spin u_30 (aec_spinning only; 000 Eqs. 4a-4b)"),
    CONING_PARAM_BOOL(CONING_SEC_PARAM, P, damper, "damper", 1,
                      "ring nutation damper on (000 Eqs. 11b-11c)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P, beta, "beta", "kg m^2", 0.0, 0,
                      INFINITY, 0,
                      "ring damper symmetry-axis inertia beta (000 Table 1)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P, gamma, "gamma", "N m s/rad", 0.0, 0,
                      INFINITY, 0,
                      "ring damper viscous coefficient gamma (000 Table 1)"),
    CONING_PARAM_ENUM(
        CONING_SEC_PARAM, P, stiffness, "stiffness",
        "cubic|linear|piecewise|quintic|table", 0,
        "bearing torque-deflection form M(phi) (000 Eq. 22, Fig. 6)"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P, k1, "k1", "N m/rad", 0.0, 0, INFINITY, 0,
        "linear stiffness (linear, quintic; piecewise below the knee)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P, k2, "k2", "N m/rad", 0.0, 0,
                      INFINITY, 0, "piecewise stiffness above the knee"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P, k3, "k3", "N m/rad^3", 1.0445e10, 0, INFINITY, 0,
        "cubic coefficient (000 Eq. 22: 1.0445e10 N m for phi in rad)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P, k5, "k5", "N m/rad^5", 0.0, 0,
                      INFINITY, 0, "fifth-order coefficient"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P, phi_knee, "phi_knee", "rad", 0.0, 0,
                      INFINITY, 0, "piecewise knee"),
    CONING_PARAM_VEC(
        CONING_SEC_PARAM, P, tab_phi, ntab_phi, "table_phi", "rad", 0, INFINITY,
        0, "tabulated deflections, ascending from 0 (stiffness: table)"),
    CONING_PARAM_VEC(CONING_SEC_PARAM, P, tab_M, ntab_M, "table_M", "N m", 0,
                     INFINITY, 0,
                     "tabulated bearing moments at table_phi (Fig. 6 data)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P, c, "c", "N m s/rad", 0.0, 0,
                      INFINITY, 0,
                      "interface viscous coefficient c (000 Eq. 7b)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P, rho, "rho", "1", 0.0, 0, 1, 0,
                      "bearing Coulomb friction coefficient rho (000 Eq. 6)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P, D, "D", "m", NAN, 0, INFINITY,
                      CONING_F_GT_MIN | CONING_F_DERIVED_OK,
                      "bearing ball diameter D (000 Eq. 6)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P, d_m, "d_m", "m", NAN, 0, INFINITY,
                      CONING_F_GT_MIN | CONING_F_DERIVED_OK,
                      "bearing pitch diameter d_m (000 Eq. 6)"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P, alpha, "alpha", "rad", NAN, 0, M_PI / 2,
        CONING_F_GT_MIN | CONING_F_DERIVED_OK,
        "bearing contact angle alpha (000 Eq. 5; needed with the motor loop)"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P, rho_bar_in, "rho_bar", "1", NAN, -1, 1,
        CONING_F_DERIVED_OK,
        "rho-bar = sgn(sigma0) D rho/d_m given directly (instead of rho, D, "
        "d_m)"),
    CONING_PARAM_BOOL(CONING_SEC_PARAM, P, rigid, "rigid", 0,
                      "rigid interface: phi = 0 (rigid spacecraft + damper)"),
    CONING_PARAM_BOOL(CONING_SEC_PARAM, P, motor, "motor", 0,
                      "tachometer motor loop on (000 Eqs. 9a-9b)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P, k_b, "k_b", "1", 1.0, -INFINITY,
                      INFINITY, 0, "motor loop gain k_b (000 Eq. 9b, Fig. 4)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P, k_t, "k_t", "N m s/rad", 0.05,
                      -INFINITY, INFINITY, 0,
                      "motor loop gain k_t (000 Eq. 9b)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P, k_f, "k_f", "1", 1.0, -INFINITY,
                      INFINITY, 0, "motor loop gain k_f (000 Eq. 9b)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P, k_a, "k_a", "1", 10.0, -INFINITY,
                      INFINITY, 0, "motor loop gain k_a (000 Eq. 9b)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P, tau_f, "tau_f", "s", 0.1, 0,
                      INFINITY, CONING_F_GT_MIN,
                      "motor loop time constant tau_f (000 Eq. 9b)"),
    CONING_PARAM_REAL(
        CONING_SEC_INITIAL, P, cone0, "cone", "rad", 0.3 * M_PI / 180, 0, 1.0,
        0,
        "initial half-cone angle of x3 about H (first-order model: at "
        "most 1 rad)"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, P, phase0, "phase", "rad", 0.0,
                      -INFINITY, INFINITY, 0,
                      "azimuth of the initial transverse angular momentum"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, P, phi1_0, "phi1", "rad", 0.0, -0.1,
                      0.1, 0, "initial deflection phi1"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, P, phi2_0, "phi2", "rad", 0.0, -0.1,
                      0.1, 0, "initial deflection phi2"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, P, dphi1_0, "dphi1", "rad/s", 0.0,
                      -INFINITY, INFINITY, 0, "initial phi1-dot"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, P, dphi2_0, "dphi2", "rad/s", 0.0,
                      -INFINITY, INFINITY, 0, "initial phi2-dot"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, P, w0, "w", "rad/s", 0.0, -INFINITY,
                      INFINITY, 0, "initial damper fluid rate omega"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, P, sig1_0, "sigma1", "rad/s", 0.0,
                      -INFINITY, INFINITY, 0,
                      "initial relative-spin perturbation sigma1"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, P, tm1_0, "T_M1", "N m", 0.0,
                      -INFINITY, INFINITY, 0,
                      "initial motor torque perturbation T_M1"),
};
_Static_assert(
    CONING_COUNT(coning_aec_param_table) == CONING_AEC_NPARAMS,
    "coning_aec_param_table: one row per entry of CONING_AEC_NPARAMS");

const coning_quantity coning_aec_derived_table[] = {
    CONING_DERIVED(P, mu, "mu", "kg", "reduced mass m m'/(m+m')"),
    CONING_DERIVED(P, A_bar, "A_bar", "kg m^2", "A + mu b'(b+b')"),
    CONING_DERIVED(P, Ip11, "I11_platform", "kg m^2", "platform I_11"),
    CONING_DERIVED(P, Ip22, "I22_platform", "kg m^2", "platform I_22"),
    CONING_DERIVED(P, Ip33, "I33_platform", "kg m^2", "platform I_33"),
    CONING_DERIVED(P, Ib11, "I11_bar", "kg m^2", "I_11 + A + mu (b+b')^2"),
    CONING_DERIVED(P, Ib22, "I22_bar", "kg m^2", "I_22 + A + mu (b+b')^2"),
    CONING_DERIVED(P, Ib33, "I33_bar", "kg m^2", "I_33 + C"),
    CONING_DERIVED(P, It11, "I11_tilde", "kg m^2", "I_11 + mu b (b+b')"),
    CONING_DERIVED(P, It22, "I22_tilde", "kg m^2", "I_22 + mu b (b+b')"),
    CONING_DERIVED(P, lambda1, "lambda1", "rad/s", "C sigma0 / I-bar_11"),
    CONING_DERIVED(P, lambda2, "lambda2", "rad/s", "C sigma0 / I-bar_22"),
    CONING_DERIVED(P, r1, "r1", "1", "A-bar / I-bar_11"),
    CONING_DERIVED(P, r2, "r2", "1", "A-bar / I-bar_22"),
    CONING_DERIVED(P, s1, "s1", "1", "mu b b' / I-tilde_11"),
    CONING_DERIVED(P, s2, "s2", "1", "mu b b' / I-tilde_22"),
    CONING_DERIVED(P, beta_bar, "beta_bar", "1", "beta / I-bar_22"),
    CONING_DERIVED(P, gamma_til, "gamma_tilde", "1/s", "gamma / I-tilde_22"),
    CONING_DERIVED(P, Iscript, "I_script", "kg m^2",
                   "I_33 C / I-bar_33 (Eq. 9a)"),
    CONING_DERIVED(P, rho_bar, "rho_bar", "1",
                   "sgn(sigma0) D rho / d_m (Eq. 6)"),
    CONING_DERIVED(P, kappa, "kappa", "1",
                   "(d_m + D cos alpha)/(D sin alpha) (Eq. 6)"),
    CONING_DERIVED(P, H3, "H3", "N m s", "C sigma0, rotor spin momentum"),
    CONING_DERIVED(
        P, Hz, "H_axial", "N m s",
        "axial momentum I-bar_33 u30 + C sigma0 (cone angle reference)"),
    CONING_DERIVED(P, lambda_rigid, "lambda_rigid", "rad/s",
                   "rigid nutation frequency C sigma0 / sqrt(I-bar_11 "
                   "I-bar_22) (with u30: "
                   "sqrt of the product of (H_axial - I-bar_jj u30)/I-bar_ii)"),
    CONING_DERIVED(
        P, delta_r, "delta_r", "1/s",
        "rigid spacecraft + ring damper coning rate (Re of eigenvalue)"),
    CONING_DERIVED(P, tau_r, "tau_r", "s",
                   "rigid coning decay time constant -1/delta_r"),
    CONING_DERIVED(P, dM0, "dM0", "N m/rad",
                   "bearing stiffness at zero deflection M'(0)"),
};
_Static_assert(
    CONING_COUNT(coning_aec_derived_table) == CONING_AEC_NDERIVED,
    "coning_aec_derived_table: one row per entry of CONING_AEC_NDERIVED");

struct coning_aec_ws {
  gsl_interp *interp; /* the table form's Steffen spline, or NULL */
};

void *coning_aec_ws_alloc(const void *vp, coning_err *err)
{
  const coning_aec_params *p = vp;
  coning_aec_ws *w = calloc(1, sizeof *w);
  if (!w) goto nomem;
  if (p->stiffness == CONING_AEC_TABLE) {
    /* Steffen's spline keeps monotone data monotone: no spurious negative
     * stiffness between data points */
    const size_t n = p->ntab_phi;
    if (!(w->interp = gsl_interp_alloc(gsl_interp_steffen, n))) goto nomem;
    if (gsl_interp_init(w->interp, p->tab_phi, p->tab_M, n)) {
      coning_aec_ws_free(w);
      coning_errk(err, CONING_EINPUT, "parameters.table_phi",
                  "the table cannot be splined (deflections must increase)");
      return NULL;
    }
  }
  return w;
nomem:
  coning_aec_ws_free(w);
  coning_errf(err, CONING_ENOMEM, "aec: out of memory for the table spline");
  return NULL;
}

void coning_aec_ws_free(void *vw)
{
  coning_aec_ws *w = vw;
  if (!w) return;
  if (w->interp) gsl_interp_free(w->interp);
  free(w);
}

int coning_aec_ws_integ(const coning_aec_ws *w, const double *x,
                        const double *y, double top, double *v)
{
  if (!w || !w->interp) return GSL_EINVAL;
  return gsl_interp_eval_integ_e(w->interp, x, y, 0.0, top, NULL, v);
}

double coning_aec_moment(const coning_aec_params *p, const coning_aec_ws *w,
                         double phi)
{
  switch (p->stiffness) {
  case CONING_AEC_CUBIC:
    return p->k3 * phi * phi * phi;
  case CONING_AEC_LINEAR:
    return p->k1 * phi;
  case CONING_AEC_PIECEWISE:
    return phi <= p->phi_knee
               ? p->k1 * phi
               : p->k1 * p->phi_knee + p->k2 * (phi - p->phi_knee);
  case CONING_AEC_QUINTIC: {
    const double f2 = phi * phi;
    return phi * (p->k1 + f2 * (p->k3 + f2 * p->k5));
  }
  case CONING_AEC_TABLE: {
    const size_t n = p->ntab_phi;
    const double *x = p->tab_phi, *y = p->tab_M;
    if (phi >= x[n - 1]) /* beyond the data: the last chord's slope */
      return y[n - 1] +
             (phi - x[n - 1]) * (y[n - 1] - y[n - 2]) / (x[n - 1] - x[n - 2]);
    double v;
    if (!w || !w->interp || gsl_interp_eval_e(w->interp, x, y, phi, NULL, &v))
      return NAN;
    return v;
  }
  }
  return NAN;
}

double coning_aec_moment_slope(const coning_aec_params *p,
                               const coning_aec_ws *w, double phi)
{
  switch (p->stiffness) {
  case CONING_AEC_CUBIC:
    return 3.0 * p->k3 * phi * phi;
  case CONING_AEC_LINEAR:
    return p->k1;
  case CONING_AEC_PIECEWISE:
    return phi <= p->phi_knee ? p->k1 : p->k2;
  case CONING_AEC_QUINTIC: {
    const double f2 = phi * phi;
    return p->k1 + f2 * (3.0 * p->k3 + 5.0 * f2 * p->k5);
  }
  case CONING_AEC_TABLE: {
    const size_t n = p->ntab_phi;
    if (phi >= p->tab_phi[n - 1])
      return (p->tab_M[n - 1] - p->tab_M[n - 2]) /
             (p->tab_phi[n - 1] - p->tab_phi[n - 2]);
    double v;
    if (!w || !w->interp ||
        gsl_interp_eval_deriv_e(w->interp, p->tab_phi, p->tab_M, phi, NULL, &v))
      return NAN;
    return v;
  }
  }
  return NAN;
}

int coning_aec_rigid_eig(const coning_aec_params *p, double *delta_r,
                         double *freq, coning_err *err)
{
  /* Eqs. (11a)-(11c) with phi = 0, states (u1, u2, omega):
   *   u1' = -lambda1 u2
   *   u2' - lambda2 u1 + beta-bar omega' = 0
   *   beta (omega' + u2') + gamma omega = 0     -> M y' = K y            */
  const double bb = p->damper ? p->beta_bar : 0.0;
  const double beta = p->damper ? p->beta : 1.0;
  const double gam = p->damper ? p->gamma : 0.0;
  /* with a spinning platform (Eqs. 4a, phi = 0; aec_spinning) lambda_i
   * becomes (Hz - I-bar_jj u30)/I-bar_ii and the fluid's momentum adds
   * u30 beta omega / I-bar_11 to u1' (aec_spinning.c); at u30 = 0 this is
   * exactly Eqs. (11a)-(11c) */
  const double l1 = (p->Hz - p->Ib22 * p->u30) / p->Ib11;
  const double l2 = (p->Hz - p->Ib11 * p->u30) / p->Ib22;
  const double gw = p->damper ? p->u30 * p->beta / p->Ib11 : 0.0;
  double M[9] = {1, 0, 0, 0, 1, bb, 0, beta, beta};
  double K[9] = {0, -l1, gw, l2, 0, 0, 0, 0, -gam};
  double wr[3], wi[3];
  if (coning_eig_mass(3, K, M, wr, wi, NULL, err)) return err->code;
  double dr = NAN, f = NAN;
  for (int i = 0; i < 3; i++)
    if (wi[i] > 0) dr = wr[i], f = wi[i];
  if (isnan(f))
    return coning_errf(err, CONING_ENUMERIC,
                       "rigid spacecraft has no oscillatory coning mode");
  if (delta_r) *delta_r = dr;
  if (freq) *freq = f;
  return CONING_OK;
}

int coning_aec_derive(coning_aec_params *p, coning_err *err)
{
  const double bb = p->b + p->b_r;
  p->mu = p->m * p->m_r / (p->m + p->m_r);
  p->A_bar = p->A + p->mu * p->b_r * bb;
  const double shift = p->A + p->mu * bb * bb; /* I-bar_ii - I_ii */
  if (p->inertia_reading == 0) {
    p->Ib11 = p->I11, p->Ib22 = p->I22, p->Ib33 = p->I33;
    p->Ip11 = p->I11 - shift, p->Ip22 = p->I22 - shift, p->Ip33 = p->I33 - p->C;
  } else {
    p->Ip11 = p->I11, p->Ip22 = p->I22, p->Ip33 = p->I33;
    p->Ib11 = p->I11 + shift, p->Ib22 = p->I22 + shift, p->Ib33 = p->I33 + p->C;
  }
  /* the error names the offending key, so the CLI points at its line */
  if (!(p->Ip11 > 0 && p->Ip22 > 0 && p->Ip33 > 0))
    return coning_errk(err, CONING_EINPUT,
                       !(p->Ip11 > 0)   ? "parameters.I11"
                       : !(p->Ip22 > 0) ? "parameters.I22"
                                        : "parameters.I33",
                       "platform inertias I_ii = I-bar_ii - A - mu(b+b')^2 "
                       "(and I_33 = I-bar_33 - C) must be positive; got %g, "
                       "%g, %g kg m^2",
                       p->Ip11, p->Ip22, p->Ip33);
  /* triangle inequality for the system (principal) inertias */
  const double a = p->Ib11, b = p->Ib22, c = p->Ib33;
  if (a + b < c || b + c < a || a + c < b)
    return coning_errk(err, CONING_EINPUT,
                       a + b < c   ? "parameters.I33"
                       : b + c < a ? "parameters.I11"
                                   : "parameters.I22",
                       "inertias %g, %g, %g kg m^2 violate the triangle "
                       "inequality (each must not exceed the sum of the other "
                       "two)",
                       a, b, c);
  p->It11 = p->Ip11 + p->mu * p->b * bb;
  p->It22 = p->Ip22 + p->mu * p->b * bb;
  p->H3 = p->C * p->sigma0;
  /* with a spinning platform (aec_spinning) the axial momentum has the
   * platform's share, and the deflection enters H_t with the coefficient
   * that makes H-dot + u x H = 0 reproduce Eqs. (4a): a = C(u30 + sigma0) -
   * A-bar u30 fits both the phi-dot term, a - A-bar u30 = C(u30 + sigma0)
   * - 2 A-bar u30, and the phi term, a u30 = [(C - A-bar) u30 + C sigma0]
   * u30. At u30 = 0 both reduce to C sigma0 (Eqs. 11a). */
  p->Hz = p->Ib33 * p->u30 + p->H3;
  p->Hphi = p->H3 + (p->C - p->A_bar) * p->u30;
  p->lambda1 = p->H3 / p->Ib11;
  p->lambda2 = p->H3 / p->Ib22;
  p->r1 = p->A_bar / p->Ib11;
  p->r2 = p->A_bar / p->Ib22;
  p->s1 = p->mu * p->b * p->b_r / p->It11;
  p->s2 = p->mu * p->b * p->b_r / p->It22;
  {
    /* body-frame rigid nutation frequency; C sigma0/sqrt(I-bar_11 I-bar_22)
     * when despun (the gyrostat's value with u30, Hughes ch. 9) */
    const double l1 = (p->Hz - p->Ib22 * p->u30) / p->Ib11;
    const double l2 = (p->Hz - p->Ib11 * p->u30) / p->Ib22;
    p->lambda_rigid = l1 * l2 > 0 ? copysign(sqrt(l1 * l2), l1) : NAN;
  }
  p->beta_bar = p->damper ? p->beta / p->Ib22 : 0.0;
  p->gamma_til = p->damper ? p->gamma / p->It22 : 0.0;
  p->g_damp = p->damper && p->beta > 0 ? p->gamma / p->beta : 0.0;
  if (p->damper && p->beta <= 0 && p->gamma > 0)
    return coning_errk(err, CONING_EINPUT, "parameters.beta",
                       "a damper with gamma > 0 needs a "
                       "positive fluid inertia beta");
  p->Iscript = p->Ip33 * p->C / p->Ib33;
  if (!(p->r1 - p->s1 > 0 && p->r2 - p->s2 > 0))
    return coning_errk(err, CONING_EINPUT, "parameters.A",
                       "need r - s > 0 (A-bar/I-bar > mu b b'/"
                       "I-tilde) for a flexible interface; got r1 - s1 = %g",
                       p->r1 - p->s1);
  p->det2 = (1.0 - p->beta_bar) * p->s2 - p->r2;

  /* Coulomb friction: rho-bar directly, or from rho, D, d_m (Eq. 6) */
  const double sgn = p->sigma0 > 0 ? 1.0 : -1.0;
  int have_geom = !isnan(p->D) && !isnan(p->d_m);
  if (!isnan(p->rho_bar_in)) {
    if (p->rho != 0.0)
      return coning_errk(err, CONING_EINPUT, "parameters.rho_bar",
                         "give either rho_bar or rho (with "
                         "D and d_m), not both");
    /* rho-bar carries sgn(sigma0) and rho >= 0 (Eq. 6): a rho-bar of the
     * other sign would be a friction that drives the relative spin, and
     * the theory (which uses sgn(sigma0) rho-bar) would silently flip it */
    if (p->rho_bar_in * p->sigma0 < 0.0)
      return coning_errk(err, CONING_EINPUT, "parameters.rho_bar",
                         "expected the sign of sigma0 "
                         "(rho-bar = sgn(sigma0) D rho/d_m with rho >= 0, "
                         "Eq. 6), got %g with sigma0 = %g rad/s",
                         p->rho_bar_in, p->sigma0);
    p->rho_bar = p->rho_bar_in;
  } else if (p->rho != 0.0) {
    if (!have_geom)
      return coning_errk(err, CONING_EINPUT, "parameters.rho",
                         "Coulomb friction rho needs the ball "
                         "diameter D and pitch diameter d_m (in m), or give "
                         "rho_bar directly");
    p->rho_bar = sgn * p->D * p->rho / p->d_m;
  } else {
    p->rho_bar = 0.0;
  }
  p->kappa = NAN;
  if (have_geom && !isnan(p->alpha))
    p->kappa = (p->d_m + p->D * cos(p->alpha)) / (p->D * sin(p->alpha));
  if (p->motor && isnan(p->kappa) && p->rho_bar != 0.0)
    return coning_errk(err, CONING_EINPUT, "parameters.motor",
                       "the motor loop with Coulomb friction "
                       "needs D, d_m and alpha (Eq. 9a uses the axial Coulomb "
                       "torque of Eq. 6)");

  switch (p->stiffness) {
  case CONING_AEC_CUBIC:
    if (!(p->k3 > 0))
      return coning_errk(err, CONING_EINPUT, "parameters.k3",
                         "the cubic interface needs k3 > 0 "
                         "(N m/rad^3)");
    break;
  case CONING_AEC_LINEAR:
    if (!(p->k1 > 0))
      return coning_errk(err, CONING_EINPUT, "parameters.k1",
                         "the linear interface needs k1 > 0 "
                         "(N m/rad)");
    break;
  case CONING_AEC_PIECEWISE:
    if (!(p->k1 > 0 && p->k2 > 0 && p->phi_knee > 0))
      return coning_errk(err, CONING_EINPUT, "parameters.k2",
                         "the piecewise interface needs k1, k2 "
                         "(N m/rad) and phi_knee (rad) all positive");
    break;
  case CONING_AEC_QUINTIC:
    if (!(p->k1 > 0 || p->k3 > 0 || p->k5 > 0))
      return coning_errk(err, CONING_EINPUT, "parameters.k5",
                         "the fifth-order interface needs some "
                         "positive k1, k3, k5");
    break;
  case CONING_AEC_TABLE: {
    size_t n = p->ntab_phi;
    if (n < 3 || p->ntab_M != n)
      return coning_errk(err, CONING_EINPUT, "parameters.table_M",
                         "the table interface needs "
                         "table_phi and table_M of equal length >= 3 (got %zu "
                         "and %zu)",
                         n, p->ntab_M);
    if (p->tab_phi[0] != 0.0 || p->tab_M[0] != 0.0)
      return coning_errk(err, CONING_EINPUT, "parameters.table_phi",
                         "the table must start at "
                         "(0 rad, 0 N m)");
    for (size_t i = 1; i < n; i++)
      if (!(p->tab_phi[i] > p->tab_phi[i - 1]) || p->tab_M[i] < p->tab_M[i - 1])
        return coning_errk(err, CONING_EINPUT, "parameters.table_phi",
                           "deflections must increase "
                           "and moments not decrease (entry %zu)",
                           i);
    break;
  }
  }
  /* M'(0): for the table, from its spline (built here for the purpose) */
  coning_aec_ws *w = coning_aec_ws_alloc(p, err);
  if (!w) return err->code;
  p->dM0 = coning_aec_moment_slope(p, w, 0.0);
  coning_aec_ws_free(w);
  if (coning_aec_rigid_eig(p, &p->delta_r, NULL, err)) return err->code;
  p->tau_r = p->delta_r < 0 ? -1.0 / p->delta_r : INFINITY;
  return CONING_OK;
}

/* Transverse angular momentum of the system in platform axes, to first
 * order (the time integrals of Eqs. 11a; with u30, of Eqs. 4a in the
 * frame spinning at u30: H-dot + u x H = 0 with H3 = Hz; see derive()). */
void coning_aec_momentum(const coning_aec_params *p, const double y[],
                         double *H1, double *H2)
{
  const double phi1 = p->rigid ? 0 : y[CONING_AEC_PHI1];
  const double phi2 = p->rigid ? 0 : y[CONING_AEC_PHI2];
  const double dp1 = p->rigid ? 0 : y[CONING_AEC_DPHI1];
  const double dp2 = p->rigid ? 0 : y[CONING_AEC_DPHI2];
  *H1 = p->Ib11 * y[CONING_AEC_U1] + p->A_bar * dp1 + p->Hphi * phi2;
  *H2 = p->Ib22 * y[CONING_AEC_U2] + p->A_bar * dp2 - p->Hphi * phi1 +
        (p->damper ? p->beta * y[CONING_AEC_W] : 0.0);
}

int coning_aec_init(const void *vp, double y[], coning_err *err)
{
  const coning_aec_params *p = vp;
  (void)err;
  memset(y, 0, CONING_AEC_NSTATE * sizeof *y);
  const double Ht = fabs(p->Hz) * tan(p->cone0);
  const double H1 = Ht * cos(p->phase0), H2 = Ht * sin(p->phase0);
  if (!p->rigid) {
    y[CONING_AEC_PHI1] = p->phi1_0;
    y[CONING_AEC_PHI2] = p->phi2_0;
    y[CONING_AEC_DPHI1] = p->dphi1_0;
    y[CONING_AEC_DPHI2] = p->dphi2_0;
  }
  y[CONING_AEC_W] = p->damper ? p->w0 : 0.0;
  y[CONING_AEC_SIG1] = p->sig1_0;
  y[CONING_AEC_TM1] = p->tm1_0;
  /* invert the momentum expressions for u1, u2 */
  double h1, h2;
  coning_aec_momentum(p, y, &h1, &h2);
  y[CONING_AEC_U1] = (H1 - h1) / p->Ib11;
  y[CONING_AEC_U2] = (H2 - h2) / p->Ib22;
  return CONING_OK;
}

const char *coning_aec_state_name(const void *p, size_t i)
{
  static const char *const names[CONING_AEC_NSTATE] = {
      "u1", "u2", "phi1", "phi2", "dphi1", "dphi2", "w", "sigma1", "T_M1"};
  (void)p;
  return i < CONING_AEC_NSTATE ? names[i] : NULL;
}

int coning_aec_table1(coning_aec_params *p, coning_err *err)
{
  memset(p, 0, sizeof *p);
  coning_params_defaults(coning_aec_param_table, CONING_AEC_NPARAMS, p);
  p->m = 751.97, p->m_r = 13.32, p->b = 0.442, p->b_r = 0.096;
  p->I11 = 117.12, p->I22 = 118.88, p->I33 = 136.63;
  p->A = 1.80, p->C = 3.59, p->beta = 1.75, p->gamma = 0.32, p->sigma0 = 37.70;
  return coning_aec_derive(p, err);
}

/* ---- the outputs both models share (aec_bearing.c documents them) ---- */

const coning_quantity coning_aec_outputs_table[] = {
    CONING_OUTPUT_DISP("cone", "rad", "deg", 180.0 / M_PI,
                       "half-cone angle of the platform spin axis x3 about H"),
    CONING_OUTPUT_DISP("cone_rotor", "rad", "deg", 180.0 / M_PI,
                       "half-cone angle of the rotor axis x3' about H"),
    CONING_OUTPUT_DISP("phi", "rad", "mrad", 1e3, "interface deflection |phi|"),
    CONING_OUTPUT("u1", "rad/s", "platform rate u1"),
    CONING_OUTPUT("u2", "rad/s", "platform rate u2"),
    CONING_OUTPUT_DISP("phi1", "rad", "mrad", 1e3, "interface deflection phi1"),
    CONING_OUTPUT_DISP("phi2", "rad", "mrad", 1e3, "interface deflection phi2"),
    CONING_OUTPUT("M", "N m", "bearing moment M(phi)"),
    CONING_OUTPUT("w", "rad/s", "damper fluid rate omega"),
    CONING_OUTPUT("H1", "N m s", "transverse angular momentum H1 (platform)"),
    CONING_OUTPUT("H2", "N m s", "transverse angular momentum H2 (platform)"),
    CONING_OUTPUT(
        "energy", "J",
        "second-order energy (invariant when c = rho = 0, no damper, u30 = "
        "0)"),
    CONING_OUTPUT("sigma1", "rad/s", "relative spin perturbation sigma1"),
    CONING_OUTPUT("T_M1", "N m", "motor torque perturbation T_M1"),
};
_Static_assert(CONING_COUNT(coning_aec_outputs_table) == NOUT,
               "coning_aec_outputs_table: one row per entry of NOUT");

/* V(phi) = int_0^phi M(s) ds: closed forms; the table's spline integrated
 * exactly (gsl_interp_eval_integ), plus the linear extension beyond it. */
static double potential(const P *p, const coning_aec_ws *w, double phi)
{
  const double f2 = phi * phi;
  switch (p->stiffness) {
  case CONING_AEC_CUBIC:
    return p->k3 * f2 * f2 / 4.0;
  case CONING_AEC_LINEAR:
    return p->k1 * f2 / 2.0;
  case CONING_AEC_QUINTIC:
    return f2 * (p->k1 / 2.0 + f2 * (p->k3 / 4.0 + f2 * p->k5 / 6.0));
  case CONING_AEC_PIECEWISE:
    if (phi <= p->phi_knee) return p->k1 * f2 / 2.0;
    return p->k1 * p->phi_knee * p->phi_knee / 2.0 +
           p->k1 * p->phi_knee * (phi - p->phi_knee) +
           p->k2 * (phi - p->phi_knee) * (phi - p->phi_knee) / 2.0;
  default: {
    const size_t n = p->ntab_phi;
    const double xe = p->tab_phi[n - 1], top = fmin(phi, xe);
    double v;
    if (coning_aec_ws_integ(w, p->tab_phi, p->tab_M, top, &v)) return NAN;
    if (phi > xe) { /* trapezoid of the linear extension */
      v += 0.5 * (p->tab_M[n - 1] + coning_aec_moment(p, w, phi)) * (phi - xe);
    }
    return v;
  }
  }
}

void coning_aec_outputs(double t, const double y[], const void *vp, void *ws,
                        double out[])
{
  const P *p = vp;
  (void)t;
  double H1, H2;
  coning_aec_momentum(p, y, &H1, &H2);
  const double H3 = fabs(p->Hz); /* = |C sigma0| when despun */
  const double f1 = p->rigid ? 0 : y[CONING_AEC_PHI1];
  const double f2 = p->rigid ? 0 : y[CONING_AEC_PHI2];
  const double dp1 = p->rigid ? 0 : y[CONING_AEC_DPHI1];
  const double dp2 = p->rigid ? 0 : y[CONING_AEC_DPHI2];
  const double phi = hypot(f1, f2);
  out[O_CONE] = atan2(hypot(H1, H2), H3);
  /* rotor axis n3' = (phi2, -phi1, 1) against H = (H1, H2, |H3|) */
  const double sg = p->Hz >= 0 ? 1.0 : -1.0;
  const double dot = sg * (f2 * H1 - f1 * H2) + H3;
  const double cr1 = -f1 * H3 - sg * H2, cr2 = H1 - sg * f2 * H3,
               cr3 = sg * (f2 * H2 + f1 * H1);
  out[O_CONE_ROTOR] = atan2(sqrt(cr1 * cr1 + cr2 * cr2 + cr3 * cr3), dot);
  out[O_PHI] = phi;
  out[O_U1] = y[CONING_AEC_U1];
  out[O_U2] = y[CONING_AEC_U2];
  out[O_PHI1] = f1;
  out[O_PHI2] = f2;
  out[O_M] = coning_aec_moment(p, ws, phi);
  out[O_W] = y[CONING_AEC_W];
  out[O_H1] = H1;
  out[O_H2] = H2;
  const double Jr = p->A_bar - p->mu * p->b * p->b_r; /* A + mu b'^2 */
  const double u1 = y[CONING_AEC_U1], u2 = y[CONING_AEC_U2];
  out[O_ENERGY] =
      0.5 * (p->Ib11 * u1 * u1 + 2 * p->A_bar * u1 * dp1 + Jr * dp1 * dp1 +
             p->Ib22 * u2 * u2 + 2 * p->A_bar * u2 * dp2 + Jr * dp2 * dp2) +
      potential(p, ws, phi);
  out[O_SIG1] = y[CONING_AEC_SIG1];
  out[O_TM1] = y[CONING_AEC_TM1];
}

const int coning_aec_plot_outputs[] = {O_CONE, O_PHI, O_M, O_W, -1};
