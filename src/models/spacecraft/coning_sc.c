/* coning_sc.c: the precessing Euler-angle moment equations and the coning
 * mode formulas shared by coning_moments, jet_damping and pam_slag.
 * Seed 003 (Platus), Eqs. (8)-(14) reconstructed (the OCR lacks Eqs. 1-16;
 * derivation in docs/coning-spacecraft.md), Eqs. (17) and (19). */
#include <complex.h>
#include <math.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>
#include "coning/coning_sc.h"

/* Eqs. (9)-(12) solved for the highest derivatives:
 *   pdot   = (M_xi - dIx p) / I_x                                     (9)
 *   thdd   = (M_eta - dI thd - psid sin th (I_x p - I psid cos th))/I (10)
 *   psidd  = (M_zeta - dI psid sin th - (2 I psid cos th - I_x p) thd)
 *            / (I sin th)                                             (11)
 *   phidot = p - psid cos th                                          (12) */
int coning_sc_euler_deriv(const double y[], double Ix, double It, double dIx,
                          double dI, const double M[3], double dydt[])
{
  const double th = y[CONING_SC_THETA], thd = y[CONING_SC_DTHETA];
  const double psid = y[CONING_SC_DPSI], p = y[CONING_SC_P];
  const double s = sin(th), c = cos(th);
  if (!(fabs(s) > CONING_SC_SIN_MIN)) return GSL_EBADFUNC;
  dydt[CONING_SC_THETA] = thd;
  dydt[CONING_SC_DTHETA] =
      (M[1] - dI * thd - psid * s * (Ix * p - It * psid * c)) / It;
  dydt[CONING_SC_PSI] = psid;
  dydt[CONING_SC_DPSI] =
      (M[2] - dI * psid * s - (2.0 * It * psid * c - Ix * p) * thd) / (It * s);
  dydt[CONING_SC_PHI] = p - psid * c;
  dydt[CONING_SC_P] = (M[0] - dIx * p) / Ix;
  return coning_rhs_status(dydt, CONING_SC_NEULER);
}

/* Eq. (17): psidot_{1,2} = mu p - sigma kappa/(mu p), sigma kappa/(mu p);
 * Eq. (19): lambda_{1,2} = kappa/(2 psidot - mu p)
 *                        = +- kappa (mu p - 2 sigma kappa/(mu p))^-1. */
void coning_sc_modes_paper(double mu_p, double kappa, double sigma,
                           coning_sc_modes *m)
{
  const double d = sigma * kappa / mu_p;
  m->psidot1 = mu_p - d;
  m->psidot2 = d;
  m->lambda1 = kappa / (2.0 * m->psidot1 - mu_p);
  m->lambda2 = kappa / (2.0 * m->psidot2 - mu_p);
}

/* z = theta e^{i psi}: Eqs. (10)-(11) linearised read
 * z'' - i mu p z' = (M_eta + i M_zeta)/I e^{i psi} = kappa (sigma + i) z,
 * so z ~ e^{s t}, s^2 - i mu p s - kappa (sigma + i) = 0. */
void coning_sc_modes_exact(double mu_p, double kappa, double sigma,
                           coning_sc_modes *m)
{
  const double complex b = -I * mu_p, c = -kappa * (sigma + I);
  const double complex d = csqrt(b * b - 4.0 * c);
  /* the larger root by magnitude from the stable form, the other from the
   * product of the roots (c), so neither suffers cancellation */
  const double complex q = -0.5 * (b + (creal(conj(b) * d) >= 0 ? d : -d));
  const double complex s1 = q, s2 = cabs(q) > 0 ? c / q : 0.0;
  const int first = fabs(cimag(s1)) >= fabs(cimag(s2));
  const double complex f = first ? s1 : s2, sl = first ? s2 : s1;
  m->psidot1 = cimag(f), m->lambda1 = creal(f);
  m->psidot2 = cimag(sl), m->lambda2 = creal(sl);
}

/* Quasi-steady nonlinear mode at angle theta: Eq. (10) with thdd = 0 and
 * M_eta/I = sigma kappa sin th gives g = psid^2 cos th - mu p psid +
 * sigma kappa = 0, so psid follows theta adiabatically with
 * dpsid/dth = -g_th/g_psid = psid^2 sin th/D, D = 2 psid cos th - mu p;
 * Eq. (11) with psidd = (dpsid/dth) thd then gives
 *   thd = kappa sin th / (D + psid^2 sin^2 th / D).
 * (Dropping psidd, as Eq. 19 may at small theta, is 13 % off at 20 deg.)
 * Reduces to Eqs. (17)-(19) for small theta. */
int coning_sc_mode_rates(double mu_p, double kappa, double sigma, double theta,
                         int mode, double *dpsi, double *dtheta,
                         coning_err *err)
{
  const double c = cos(theta), disc = mu_p * mu_p - 4.0 * sigma * kappa * c;
  if (!(disc >= 0.0))
    return coning_errk(err, CONING_EINPUT, "parameters",
                       "sigma*kappa*cos(theta0) = %g 1/s^2 exceeds "
                       "(mu p)^2/4 = %g 1/s^2: the pitch moment overcomes the "
                       "gyroscopic stiffness and there is no quasi-steady "
                       "coning mode (use mode: custom)",
                       sigma * kappa * c, 0.25 * mu_p * mu_p);
  const double q = 0.5 * (mu_p + copysign(sqrt(disc), mu_p));
  const double fast = q / c, slow = sigma * kappa / q; /* roots' product */
  const double w = mode == CONING_SC_MODE_SLOW ? slow : fast;
  const double D = 2.0 * w * c - mu_p, st = sin(theta);
  *dpsi = w;
  *dtheta = kappa * st / (D + w * w * st * st / D);
  return CONING_OK;
}
