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
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>
#include "coning/missile.h"

static int given(double v)
{
  return !isnan(v);
}

/* Exactly one of a (key ka) and b (key kb) for the term `what`. */
static int one_of(double a, double b, const char *ka, const char *kb,
                  const char *what, coning_err *err)
{
  char key[64];
  snprintf(key, sizeof key, "parameters.%s", kb);
  if (given(a) && given(b))
    return coning_errk(err, CONING_EINPUT, key,
                       "%s: give either %s (a coefficient) or %s (a "
                       "dimensional derivative), not both",
                       what, ka, kb);
  if (!given(a) && !given(b))
    return coning_errk(err, CONING_EINPUT, "parameters",
                       "%s: missing; give %s (a coefficient, with q_inf or "
                       "rho, and d) or %s (a dimensional derivative)",
                       what, ka, kb);
  return CONING_OK;
}

/* Coefficient mode needs q_inf (or rho) and d; S defaults to pi d^2/4. */
static int need_flight(const coning_missile_params *p, const char *key,
                       coning_err *err)
{
  char k[64];
  snprintf(k, sizeof k, "parameters.%s", key);
  if (!(p->q_eff > 0.0) || !(p->d > 0.0) || !(p->S_eff > 0.0)) {
    coning_errk(err, CONING_EINPUT, "parameters",
                "%s is a coefficient: it needs q_inf (Pa) or rho "
                "(kg/m^3), and d (m) > 0%s",
                key, given(p->S) ? ", and S (m^2) > 0" : "");
    coning_err_set_key(err, k);
    return CONING_EINPUT;
  }
  return CONING_OK;
}

static void roots(const coning_missile_params *p, double pr, double cnpa_s,
                  double complex s[2])
{
  const double nu_m = p->mu * p->CLa_s + cnpa_s;
  const double complex a = p->nu - CI * p->mu * pr;
  const double complex b = p->omega2 + p->Cmq_s * p->CLa_s - CI * nu_m * pr;
  const double complex r = csqrt(a * a - 4.0 * b);
  double complex s1 = 0.5 * (-a + r), s2 = 0.5 * (-a - r);
  /* the + mode precesses at p_r + Omega > p_r - Omega: larger Im */
  if (cimag(s1) >= cimag(s2))
    s[0] = s1, s[1] = s2;
  else
    s[0] = s2, s[1] = s1;
}

int coning_missile_exponents(const coning_missile_params *p, double pr,
                             double cnpa_s, double *lambda_p, double *lambda_m,
                             double s_re[2], double s_im[2])
{
  double complex s[2];
  roots(p, pr, cnpa_s, s);
  if (s_re) s_re[0] = creal(s[0]), s_re[1] = creal(s[1]);
  if (s_im) s_im[0] = cimag(s[0]), s_im[1] = cimag(s[1]);
  const double p_r = 0.5 * p->mu * pr;
  const double Om2 = p_r * p_r + p->omega2; /* Eq. (36) */
  const double nu_m = p->mu * p->CLa_s + cnpa_s;
  if (!(Om2 > 0.0)) {
    if (lambda_p) *lambda_p = NAN;
    if (lambda_m) *lambda_m = NAN;
    return CONING_EINPUT;
  }
  const double Om = sqrt(Om2);
  const double sigma = p->nu * p_r - nu_m * pr;         /* Eq. (46) */
  if (lambda_p) *lambda_p = 0.5 * (p->nu + sigma / Om); /* Eq. (45) */
  if (lambda_m) *lambda_m = 0.5 * (p->nu - sigma / Om);
  return CONING_OK;
}

int coning_missile_derive(coning_missile_params *p, coning_err *err)
{
  int rc;
  p->mu = p->I_x / p->I;
  /* a rigid axisymmetric body obeys the triangle inequality I_x <= 2 I
   * (mu <= 2; a thin disc is the limit) */
  if (!(p->I_x <= 2.0 * p->I))
    return coning_errk(err, CONING_EINPUT, "parameters.I_x",
                       "%g kg m^2 exceeds 2 I = %g kg m^2 "
                       "(triangle inequality of a rigid axisymmetric body)",
                       p->I_x, 2.0 * p->I);
  /* ---- flight condition for coefficient inputs ---- */
  if (given(p->q_inf) && given(p->rho))
    return coning_errk(err, CONING_EINPUT, "parameters",
                       "give either q_inf (Pa) or rho (kg/m^3), "
                       "not both");
  if (given(p->q_inf) && !(p->q_inf > 0.0))
    return coning_errk(err, CONING_EINPUT, "parameters.q_inf",
                       "expected a positive dynamic "
                       "pressure in Pa, got %g",
                       p->q_inf);
  if (given(p->rho) && !(p->rho > 0.0))
    return coning_errk(err, CONING_EINPUT, "parameters.rho",
                       "expected a positive density in "
                       "kg/m^3, got %g",
                       p->rho);
  if (given(p->d) && !(p->d > 0.0))
    return coning_errk(err, CONING_EINPUT, "parameters.d",
                       "expected a positive diameter in m, "
                       "got %g",
                       p->d);
  if (given(p->S) && !(p->S > 0.0))
    return coning_errk(err, CONING_EINPUT, "parameters.S",
                       "expected a positive area in m^2, got %g", p->S);
  p->q_eff = given(p->q_inf) ? p->q_inf
             : given(p->rho) ? 0.5 * p->rho * p->u * p->u
                             : NAN;
  p->S_eff = given(p->S) ? p->S : given(p->d) ? 0.25 * M_PI * p->d * p->d : NAN;
  const double qS = p->q_eff * p->S_eff;
  const double kd = qS * p->d * p->d / (2.0 * p->I * p->u); /* starred */

  /* ---- lift ---- */
  if ((rc =
           one_of(p->C_Lalpha, p->L_alpha, "C_Lalpha", "L_alpha", "lift", err)))
    return rc;
  if (given(p->C_Lalpha) && (rc = need_flight(p, "C_Lalpha", err))) return rc;
  p->La = given(p->L_alpha) ? p->L_alpha : p->C_Lalpha * qS;
  if (!(p->La > 0.0))
    return coning_errk(
        err, CONING_EINPUT,
        given(p->L_alpha) ? "parameters.L_alpha" : "parameters.C_Lalpha",
        "expected a positive lift slope, got L_theta = %g N/rad", p->La);

  /* ---- static stability: one of x_s, C_malpha, M_alpha ---- */
  int nstat = given(p->x_s) + given(p->C_malpha) + given(p->M_alpha);
  if (nstat != 1)
    return coning_errk(err, CONING_EINPUT, "parameters",
                       "static stability: give exactly one of "
                       "x_s (static margin, m), C_malpha (coefficient) or "
                       "M_alpha (N m/rad); got %d",
                       nstat);
  if (given(p->C_malpha) && (rc = need_flight(p, "C_malpha", err))) return rc;
  const double Ma = given(p->M_alpha)    ? p->M_alpha
                    : given(p->C_malpha) ? p->C_malpha * qS * p->d
                                         : -p->La * p->x_s;
  p->xs = -Ma / p->La;
  p->omega2 = -Ma / p->I; /* Eq. (34): omega^2 = L_theta x_s / I */
  if (!(fabs(p->xs) > 0.0))
    return coning_errk(err, CONING_EINPUT, "parameters",
                       "static margin is zero (neutral static "
                       "stability): Eqs. (34)-(40) need x_s != 0");
  p->omega = p->omega2 > 0.0 ? sqrt(p->omega2) : NAN;

  /* ---- damping and Magnus ---- */
  if ((rc = one_of(p->C_mq, p->M_q, "C_mq", "M_q", "pitch damping", err)))
    return rc;
  if ((rc = one_of(p->C_madot, p->M_adot, "C_madot", "M_adot",
                   "alpha-dot damping", err)))
    return rc;
  if ((rc = one_of(p->C_npa, p->M_pa, "C_npa", "M_pa", "Magnus moment", err)))
    return rc;
  if (given(p->C_mq) && (rc = need_flight(p, "C_mq", err))) return rc;
  if (given(p->C_madot) && (rc = need_flight(p, "C_madot", err))) return rc;
  if (given(p->C_npa) && (rc = need_flight(p, "C_npa", err))) return rc;
  p->CLa_s = p->La / (p->m * p->u);
  p->Cmq_s = given(p->M_q) ? -p->M_q / p->I : -p->C_mq * kd;
  p->Cmad_s = given(p->M_adot) ? -p->M_adot / p->I : -p->C_madot * kd;
  p->Cnpa_s = given(p->M_pa) ? p->M_pa / p->I : p->C_npa * kd;

  /* ---- Eqs. (35)-(46) ---- */
  p->k = sqrt(p->I / p->m);
  p->nu = p->Cmq_s + p->Cmad_s + p->CLa_s; /* (42), reading in missile.h */
  p->nu_m = p->mu * p->CLa_s + p->Cnpa_s;  /* (43) */
  p->p_r = 0.5 * p->mu * p->p;
  p->Omega2 = p->p_r * p->p_r + p->omega2;
  p->Omega = p->Omega2 > 0.0 ? sqrt(p->Omega2) : NAN;
  p->Sg = p->omega2 < 0.0 ? p->p_r * p->p_r / -p->omega2 : INFINITY;
  p->psi_p = p->p_r + p->Omega; /* (36) */
  p->psi_m = p->p_r - p->Omega;
  p->psi_p37 = p->omega; /* (37) */
  p->psi_m37 = -p->omega;
  p->sigma = p->nu * p->p_r - p->nu_m * p->p; /* (46) */
  coning_missile_exponents(p, p->p, p->Cnpa_s, &p->lambda_p, &p->lambda_m,
                           p->s_re, p->s_im);
  /* (38) follows from (32)-(33) with psi-dot = omega (37): no meaning for
   * a statically unstable shell (omega^2 < 0), reported NAN as (37)-(40) */
  p->ell = p->omega2 > 0.0 ? p->k * p->k / p->xs : NAN;
  p->wl_u = p->omega * p->ell / p->u;                /* (39) */
  p->Theta_theta_40 = 1.0 + 0.5 * p->wl_u * p->wl_u; /* (40) */

  double complex s[2] = {p->s_re[0] + CI * p->s_im[0],
                         p->s_re[1] + CI * p->s_im[1]};
  if (!(cabs(s[0] - s[1]) > 1e3 * DBL_EPSILON * (cabs(s[0]) + cabs(s[1]))) ||
      !(cabs(s[0]) > 0.0) || !(cabs(s[1]) > 0.0))
    return coning_errk(err, CONING_EINPUT, "parameters",
                       "the two coning modes coincide or a root is "
                       "zero (s+ = %g%+gi, s- = %g%+gi): no epicyclic solution",
                       creal(s[0]), cimag(s[0]), creal(s[1]), cimag(s[1]));
  for (int j = 0; j < 2; j++) {
    /* a pure mode xi = K e^{st}: Phi - Gamma_mean = xi (1 + C_La* / s),
     * CG offset Y_c = u C_La* xi / s^2 */
    p->ell_x[j] = p->u * p->CLa_s / (cabs(s[j]) * cabs(s[j] + p->CLa_s));
    p->Theta_theta_x[j] = cabs(s[j]) / cabs(s[j] + p->CLa_s);
  }

  /* ---- initial conditions and Eq. (48)'s constants ---- */
  const double complex xi0 = p->beta0 + CI * p->alpha0;
  double complex dxi0 = p->dbeta0 + CI * p->dalpha0;
  if (p->mode == CONING_MSL_PLUS) dxi0 = s[0] * xi0;
  if (p->mode == CONING_MSL_MINUS) dxi0 = s[1] * xi0;
  p->xi0_b = creal(xi0), p->xi0_a = cimag(xi0);
  p->dxi0_b = creal(dxi0), p->dxi0_a = cimag(dxi0);
  double complex K0 = (dxi0 - s[1] * xi0) / (s[0] - s[1]);
  double complex K[2] = {K0, xi0 - K0};
  for (int j = 0; j < 2; j++)
    p->K_re[j] = creal(K[j]), p->K_im[j] = cimag(K[j]);
  if (isfinite(p->Omega)) {
    double complex sp[2] = {-p->lambda_p + CI * p->psi_p,
                            -p->lambda_m + CI * p->psi_m};
    double complex Kp0 = (dxi0 - sp[1] * xi0) / (sp[0] - sp[1]);
    p->Kp_re[0] = creal(Kp0), p->Kp_im[0] = cimag(Kp0);
    p->Kp_re[1] = creal(xi0 - Kp0), p->Kp_im[1] = cimag(xi0 - Kp0);
  } else {
    p->Kp_re[0] = p->Kp_im[0] = p->Kp_re[1] = p->Kp_im[1] = NAN;
  }
  /* Gamma(t) = C_La* sum K (e^{st} - 1)/s: mean direction and mean line */
  double complex Gm = -p->CLa_s * (K[0] / s[0] + K[1] / s[1]);
  double complex Ym0 =
      -p->u * p->CLa_s * (K[0] / (s[0] * s[0]) + K[1] / (s[1] * s[1]));
  p->Gm_b = creal(Gm), p->Gm_a = cimag(Gm);
  p->Ym0_b = creal(Ym0), p->Ym0_a = cimag(Ym0);

  /* ---- roll resonance constants (Eqs. 49-50) ---- */
  if (p->omega2 > 0.0 && p->mu < 1.0) {
    const double w1 = p->omega * sqrt(1.0 - p->mu);
    p->p_crit = p->omega / sqrt(1.0 - p->mu);
    p->zeta = (p->nu - p->nu_m) / (2.0 * w1);
    p->zeta_paper = (p->nu - p->mu * p->CLa_s) / (2.0 * w1);
  } else {
    p->p_crit = p->zeta = p->zeta_paper = NAN;
  }
  p->stable = p->s_re[0] < 0.0 && p->s_re[1] < 0.0;
  return CONING_OK;
}

void coning_missile_epicycle(const coning_missile_params *p, int exact,
                             double t, double *beta, double *alpha)
{
  double complex xi = 0.0;
  for (int j = 0; j < 2; j++) {
    double complex s, K;
    if (exact) {
      s = p->s_re[j] + CI * p->s_im[j];
      K = p->K_re[j] + CI * p->K_im[j];
    } else { /* Eq. (48) with (36), (45): exponent -lambda (see missile.h) */
      s = (j ? -p->lambda_m + CI * p->psi_m : -p->lambda_p + CI * p->psi_p);
      K = p->Kp_re[j] + CI * p->Kp_im[j];
    }
    xi += K * cexp(s * t);
  }
  *beta = creal(xi);
  *alpha = cimag(xi);
}

void coning_missile_matrix(const coning_missile_params *p, double *a)
{
  enum { N = CONING_MSL_NSTATE };
  memset(a, 0, N * N * sizeof *a);
  const double C = p->CLa_s, w2 = p->omega2, Cq = p->Cmq_s, Cd = p->Cmad_s;
  const double mp = p->mu * p->p, pn = p->p * p->Cnpa_s;
#define A(i, j) a[(i)*N + (j)]
  /* xi = Phi - Gamma; xi-dot = Phi-dot - C xi */
  A(CONING_MSL_PHI_B, CONING_MSL_DPHI_B) = 1.0;
  A(CONING_MSL_PHI_A, CONING_MSL_DPHI_A) = 1.0;
  /* Phi-dd = i mu p Phi-d - (Cq + Cd) Phi-d + (-w2 + Cd C) xi + i p Cn xi */
  const double kx = -w2 + Cd * C;
  A(CONING_MSL_DPHI_B, CONING_MSL_PHI_B) = kx;
  A(CONING_MSL_DPHI_B, CONING_MSL_GAM_B) = -kx;
  A(CONING_MSL_DPHI_B, CONING_MSL_PHI_A) = -pn;
  A(CONING_MSL_DPHI_B, CONING_MSL_GAM_A) = pn;
  A(CONING_MSL_DPHI_B, CONING_MSL_DPHI_B) = -(Cq + Cd);
  A(CONING_MSL_DPHI_B, CONING_MSL_DPHI_A) = -mp;
  A(CONING_MSL_DPHI_A, CONING_MSL_PHI_A) = kx;
  A(CONING_MSL_DPHI_A, CONING_MSL_GAM_A) = -kx;
  A(CONING_MSL_DPHI_A, CONING_MSL_PHI_B) = pn;
  A(CONING_MSL_DPHI_A, CONING_MSL_GAM_B) = -pn;
  A(CONING_MSL_DPHI_A, CONING_MSL_DPHI_A) = -(Cq + Cd);
  A(CONING_MSL_DPHI_A, CONING_MSL_DPHI_B) = mp;
  /* Gamma-dot = C xi */
  A(CONING_MSL_GAM_B, CONING_MSL_PHI_B) = C;
  A(CONING_MSL_GAM_B, CONING_MSL_GAM_B) = -C;
  A(CONING_MSL_GAM_A, CONING_MSL_PHI_A) = C;
  A(CONING_MSL_GAM_A, CONING_MSL_GAM_A) = -C;
  /* Y-dot = u Gamma */
  A(CONING_MSL_Y_B, CONING_MSL_GAM_B) = p->u;
  A(CONING_MSL_Y_A, CONING_MSL_GAM_A) = p->u;
#undef A
}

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

static size_t dim(const void *p)
{
  (void)p;
  return CONING_MSL_NSTATE;
}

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
  for (int i = 0; i < CONING_MSL_NSTATE; i++)
    if (!isfinite(dydt[i])) return GSL_EBADFUNC;
  return GSL_SUCCESS;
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
    .dim = dim,
    .derive = derive,
    .init = init,
    .rhs = rhs,
    .jac = jac,
    .output = output,
    .state_name = state_name,
    .next_event = NULL,
    .apply_event = NULL,
    .cone_output = 2,
    .phase_output = 1,
    .plot_outputs = plot_outputs,
    /* the linear theory (Eqs. 32-48) needs sin(alpha) ~ alpha */
    .cone_valid_max = 30.0 * M_PI / 180.0,
};
