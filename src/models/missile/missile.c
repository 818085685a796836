/* missile.c: what the missile family (seed 003, Eqs. 32-50) shares: the
 * parameter checks and flight-condition conversions (coning_missile_derive),
 * the exponents and epicycle of the linear theory, its state matrix, the
 * roll-resonance helpers of Eqs. (49)-(50) and the roll inputs
 * missile_roll and missile_6dof share. The models are missile_linear.c,
 * missile_roll.c and missile_6dof.c; the equations are derived in their
 * headers and in docs/coning-missile.md. */
#include <complex.h>
/* complex.h defines I; the params struct has a field I (inertia) */
#undef I
#define CI _Complex_I
#include <float.h>
#include <math.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_roots.h>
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

/* ---- roll resonance, 003 Eqs. (49)-(50) ---- */

void coning_missile_resonance(double lambda, double zeta, double *ampl,
                              double *phi)
{
  const double a = 1.0 - lambda * lambda, b = 2.0 * zeta * lambda;
  if (ampl) *ampl = 1.0 / sqrt(a * a + b * b); /* Eq. (49) */
  if (phi) *phi = atan2(b, a);                 /* Eq. (50), in [0, pi] */
}

double coning_missile_roll_accel(const coning_missile_params *p, double pr)
{
  const double lam = pr / p->p_crit;
  const double a = 1.0 - lam * lam, b = 2.0 * p->zeta * lam;
  /* Theta cos(phi) = Theta_T (1 - lambda^2) / D */
  double acc = p->Ky * p->theta_T * a / (a * a + b * b);
  if (p->roll_free) acc += p->Clp_s * (pr - p->p_ss);
  return acc;
}

static double accel_fn(double x, void *vp)
{
  return coning_missile_roll_accel(vp, x);
}

int coning_missile_roll_final(const coning_missile_params *p, double p0,
                              double *p_final, coning_err *err)
{
  *p_final = NAN;
  double g0 = coning_missile_roll_accel(p, p0);
  if (g0 == 0.0) {
    *p_final = p0;
    return CONING_OK;
  }
  /* march in the direction of motion until p-dot changes sign; the step
   * resolves the resonance band (width ~ 2 zeta p_crit) 50 times over */
  const double dir = g0 > 0.0 ? 1.0 : -1.0;
  double h = 0.02 * fmax(fabs(p->zeta), 1e-4) * p->p_crit;
  const double span = 10.0 * (fabs(p0) + fabs(p->p_ss) + p->p_crit);
  double a = p0, b = p0;
  int found = 0;
  for (size_t k = 0; fabs(b - p0) < span; k++) {
    a = b;
    b = a + dir * h;
    if (coning_missile_roll_accel(p, b) * dir <= 0.0) {
      found = 1;
      break;
    }
  }
  if (!found)
    return coning_errf(err, CONING_ENUMERIC,
                       "roll_resonance: the quasi-steady roll rate from p = %g "
                       "rad/s does not settle within %g rad/s",
                       p0, span);
  gsl_function F = {accel_fn, (void *)p};
  gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  if (!s) return coning_errf(err, CONING_ENOMEM, "out of memory");
  double lo = fmin(a, b), hi = fmax(a, b);
  int st = gsl_root_fsolver_set(s, &F, lo, hi);
  for (int it = 0; st == GSL_SUCCESS && it < 200; it++) {
    st = gsl_root_fsolver_iterate(s);
    if (st) break;
    lo = gsl_root_fsolver_x_lower(s), hi = gsl_root_fsolver_x_upper(s);
    st = gsl_root_test_interval(lo, hi, 0.0, 1e-13);
    if (st != GSL_CONTINUE) break;
    st = GSL_SUCCESS;
  }
  double r = gsl_root_fsolver_root(s);
  gsl_root_fsolver_free(s);
  if (st != GSL_SUCCESS)
    return coning_errf(err, CONING_ENUMERIC,
                       "roll_resonance: Brent root of the quasi-steady roll "
                       "equation failed in [%g, %g] rad/s: %s",
                       lo, hi, gsl_strerror(st));
  *p_final = r;
  return CONING_OK;
}

int coning_missile_locked(const coning_missile_params *p, double lambda_f)
{
  double A;
  coning_missile_resonance(lambda_f, p->zeta, &A, NULL);
  if (A >= M_SQRT1_2 / (2.0 * p->zeta)) return 1;
  const double lss = p->p_ss / p->p_crit, dir = lss >= 1.0 ? 1.0 : -1.0;
  return p->roll_free && dir * (lambda_f - 1.0) >= 0.0 &&
         fabs(lambda_f - 1.0) < 0.5 * fabs(lss - 1.0);
}

/* Roll damping (C_lp with q, S, d, or L_p), the steady roll rate and the
 * CG-offset coupling of Eq. (49): the inputs missile_roll and missile_6dof
 * share. */
int coning_missile_roll_inputs(coning_missile_params *p, coning_err *err)
{
  const int has_c = !isnan(p->C_lp), has_d = !isnan(p->L_p);
  if (has_c && has_d)
    return coning_errk(err, CONING_EINPUT, "parameters",
                       "roll damping: give either C_lp (a "
                       "coefficient) or L_p (N m s/rad), not both");
  if (p->roll_free && !has_c && !has_d)
    return coning_errk(err, CONING_EINPUT, "parameters",
                       "roll damping: missing; roll_free needs "
                       "C_lp (a coefficient, with q_inf or rho, and d) or L_p "
                       "(N m s/rad)");
  if (has_c && !(p->q_eff > 0.0 && p->d > 0.0 && p->S_eff > 0.0))
    return coning_errk(err, CONING_EINPUT, "parameters",
                       "C_lp is a coefficient: it needs q_inf (Pa) "
                       "or rho (kg/m^3), and d (m) > 0");
  p->Clp_s = has_d   ? p->L_p / p->I_x
             : has_c ? p->C_lp * p->q_eff * p->S_eff * p->d * p->d /
                           (2.0 * p->I_x * p->u)
                     : 0.0;
  if (p->roll_free && isnan(p->p_ss))
    return coning_errk(err, CONING_EINPUT, "parameters.p_ss",
                       "missing; roll_free needs the steady "
                       "roll rate of the roll drive (rad/s)");
  if (!p->roll_free) p->p_ss = p->p;
  p->Ky = p->La * p->y_cg / p->I_x;
  return CONING_OK;
}
