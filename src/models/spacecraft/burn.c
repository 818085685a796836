/* burn.c: what the burning-stage models jet_damping and pam_slag share
 * (seed 003, Eqs. 8-12 and 23-31): the parameter rows
 * (CONING_SC_BURN_PARAMS, coning_sc.h), mass and inertia during the burn,
 * derive, the closed forms of Eqs. (29) and (31), and the model hooks
 * (dim, init, rhs, output, state names, the burnout event). The models
 * themselves are jet_damping.c and pam_slag.c. */
#include <math.h>
#include <stddef.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>
#include "coning/coning_sc.h"

typedef coning_sc_burn_params P;

/* Mass and its rate at t: linear during the burn, constant after it. */
static void mass(const P *p, double t, double *M, double *dM)
{
  const int burning = t < p->t_burn;
  *M = p->M0 + p->Mdot * (burning ? (t > 0 ? t : 0.0) : p->t_burn);
  *dM = burning ? p->Mdot : 0.0;
}

int coning_sc_burn_derive(P *p, coning_err *err)
{
  const int have_ell = !isnan(p->ell_in), have_f = !isnan(p->jd_in);
  if (have_ell == have_f)
    return coning_errk(err, CONING_EINPUT, "parameters",
                       "give exactly one of ell (m) and "
                       "jd_fraction (1 - k^2/ell^2), got %s",
                       have_ell ? "both" : "neither");
  if (have_ell) {
    p->ell = p->ell_in;
    p->l2k2 = p->ell * p->ell / (p->k * p->k);
    p->jd_fraction = 1.0 - 1.0 / p->l2k2;
  } else {
    if (!(p->jd_in < 1.0))
      return coning_errk(err, CONING_EINPUT, "parameters.jd_fraction",
                         "expected a share below 1 "
                         "(1 - k^2/ell^2; 1 would need an infinite arm), got "
                         "%g",
                         p->jd_in);
    p->jd_fraction = p->jd_in;
    p->l2k2 = 1.0 / (1.0 - p->jd_fraction);
    p->ell = p->k * sqrt(p->l2k2);
  }
  p->n_exp = p->l2k2 - 1.0;
  p->M_end = p->M0 + p->Mdot * p->t_burn;
  if (!(p->M_end > 0.0))
    return coning_errk(err, CONING_EINPUT, "parameters.Mdot",
                       "Mdot*t_burn = %g kg exhausts M0 = %g "
                       "kg; expected a positive burnout mass",
                       p->Mdot * p->t_burn, p->M0);
  if (!(p->theta0 < M_PI / 2))
    return coning_errk(err, CONING_EINPUT, "initial.theta",
                       "expected an angle below 90 deg, got %g "
                       "rad",
                       p->theta0);
  if (p->roll == CONING_SC_ROLL_JET) {
    p->a_roll = p->R_e * p->R_e * p->F / (p->mu * p->k * p->k);
  } else {
    p->a_roll = 1.0;
  }
  p->p_exp = p->a_roll - 1.0;
  p->m_slag = p->mdot_s * p->t_burn;
  p->theta_end_paper = coning_sc_burn_theta(p, p->t_burn, 0);
  p->theta_end_tan = coning_sc_burn_theta(p, p->t_burn, 1);
  return CONING_OK;
}

/* int_1^x x'^g dx' without cancellation near x = 1 */
static double pow_int(double g, double x)
{
  const double l = log(x);
  if (fabs(g + 1.0) < 1e-12) return l;
  return expm1((g + 1.0) * l) / (g + 1.0);
}

/* J(beta) = int_0^t tau (M(tau)/M0)^beta dtau
 *         = (M0/Mdot)^2 int_1^x (x' - 1) x'^beta dx',  x = M/M0 */
static double jint(const P *p, double beta, double t)
{
  if (p->Mdot == 0.0) return 0.5 * t * t;
  const double x = 1.0 + p->Mdot * t / p->M0, r = p->M0 / p->Mdot;
  return r * r * (pow_int(beta + 1.0, x) - pow_int(beta, x));
}

/* u = tan(theta) (form 1) or theta (form 0, the paper's Eq. 31 with its
 * constant p) obeys u' = e (Mdot/M) u + T mdot t r/(mu k^2 p(t) M^2):
 * u = x^e [u0 + C J(beta)], C = T mdot r/(mu k^2 p0 M0^2),
 * beta = -(ell^2/k^2 + 1) for either roll model (p ~ x^(a - 1)). */
double coning_sc_burn_theta(const P *p, double t, int form)
{
  if (t > p->t_burn) t = p->t_burn;
  if (t < 0) t = 0;
  const double x = 1.0 + p->Mdot * t / p->M0;
  const double a = form ? p->a_roll : 1.0, e = p->l2k2 - a;
  const double C =
      p->T * p->mdot_s * p->r_s / (p->mu * p->k * p->k * p->p0 * p->M0 * p->M0);
  const double u0 = form ? tan(p->theta0) : p->theta0;
  const double u = pow(x, e) * (u0 + C * jint(p, -(p->l2k2 + 1.0), t));
  return form ? atan(u) : u;
}

double coning_sc_burn_roll(const P *p, double t)
{
  if (t > p->t_burn) t = p->t_burn;
  if (t < 0) t = 0;
  return p->p0 * pow(1.0 + p->Mdot * t / p->M0, p->p_exp);
}

int coning_sc_burn_init(const void *vp, double y[], coning_err *err)
{
  const P *p = vp;
  (void)err;
  const double th = p->theta0, e = p->l2k2 - p->a_roll;
  y[CONING_SC_THETA] = th;
  /* quasi-steady d(tan theta)/dt at t = 0 (no slag moment yet) */
  y[CONING_SC_DTHETA] =
      isnan(p->dtheta0) ? e * p->Mdot / p->M0 * sin(th) * cos(th) : p->dtheta0;
  y[CONING_SC_PSI] = p->psi0;
  y[CONING_SC_DPSI] =
      isnan(p->dpsi0) ? p->mu * p->p0 / cos(th) : p->dpsi0; /* Eq. (13) */
  y[CONING_SC_PHI] = p->phi0;
  y[CONING_SC_P] = p->p0;
  return CONING_OK;
}

int coning_sc_burn_rhs(double t, const double y[], double dydt[],
                       const void *vp, void *ws)
{
  (void)ws;
  const P *p = vp;
  double M, dM;
  mass(p, t, &M, &dM);
  const double k2 = p->k * p->k, It = M * k2, dI = dM * k2;
  const double Ix = p->mu * It, dIx = p->mu * dI;
  const double l2 = p->ell * p->ell, s = sin(y[CONING_SC_THETA]);
  const double pr = y[CONING_SC_P];
  const double burning = t < p->t_burn ? 1.0 : 0.0;
  const double m_s = p->mdot_s * (burning > 0 ? (t > 0 ? t : 0.0) : p->t_burn);
  double Mm[3];
  /* Eq. (24), or the roll moment that holds p (d(I_x p)/dt = 0 => M = dIx p) */
  Mm[0] = p->roll == CONING_SC_ROLL_JET ? dM * p->R_e * p->R_e * p->F * pr
                                        : dIx * pr;
  Mm[1] = dM * l2 * y[CONING_SC_DTHETA];       /* Eq. (23), pitch */
  Mm[2] = dM * l2 * y[CONING_SC_DPSI] * s      /* Eq. (23) */
          + burning * p->T * m_s * p->r_s / M; /* Eq. (30) */
  return coning_sc_euler_deriv(y, Ix, It, dIx, dI, Mm, dydt);
}

void coning_sc_burn_output(double t, const double y[], const void *vp, void *ws,
                           double out[])
{
  (void)ws;
  const P *p = vp;
  double M, dM;
  mass(p, t, &M, &dM);
  const double th = y[CONING_SC_THETA], psi = y[CONING_SC_PSI];
  out[CONING_SC_BO_THETA] = th;
  out[CONING_SC_BO_EQ29] = coning_sc_burn_theta(p, t, 0);
  out[CONING_SC_BO_TAN] = coning_sc_burn_theta(p, t, 1);
  out[CONING_SC_BO_P] = y[CONING_SC_P];
  out[CONING_SC_BO_PCLOSED] = coning_sc_burn_roll(p, t);
  out[CONING_SC_BO_PSIDOT] = y[CONING_SC_DPSI];
  out[CONING_SC_BO_MASS] = M;
  out[CONING_SC_BO_AY] = sin(th) * sin(psi); /* xi along inertial Y */
}

const coning_quantity coning_sc_burn_outputs[] = {
    CONING_OUTPUT_DISP("theta", "rad", "deg", 180.0 / M_PI,
                       "coning angle theta (full nonlinear integration)"),
    CONING_OUTPUT_DISP("theta_eq29", "rad", "deg", 180.0 / M_PI,
                       "theta from the paper's closed form, Eq. (29) / (31)"),
    CONING_OUTPUT_DISP("theta_tan", "rad", "deg", 180.0 / M_PI,
                       "theta, nonlinear quasi-steady closed form (tan theta)"),
    CONING_OUTPUT_DISP("p", "rad/s", "deg/s", 180.0 / M_PI, "roll rate p"),
    CONING_OUTPUT_DISP("p_eq25", "rad/s", "deg/s", 180.0 / M_PI,
                       "roll rate, Eq. (25)"),
    CONING_OUTPUT("psidot", "rad/s", "precession (coning) rate"),
    CONING_OUTPUT("M", "kg", "vehicle mass"),
    CONING_OUTPUT("axis_Y", "1",
                  "sin(theta) sin(psi): axis xi along inertial Y"),
};
_Static_assert(CONING_COUNT(coning_sc_burn_outputs) == CONING_SC_BO_N,
               "coning_sc_burn_outputs: one row per entry of CONING_SC_BO_N");

double coning_sc_burn_next_event(const void *vp, const void *ws, double t)
{
  (void)ws;
  const P *p = vp;
  return t < p->t_burn ? p->t_burn : INFINITY; /* burnout: Mdot steps to 0 */
}

const char *coning_sc_euler_state_name(const void *p, size_t i)
{
  static const char *const n[] = {"theta",  "thetadot", "psi",
                                  "psidot", "phi",      "p"};
  (void)p;
  return i < CONING_SC_NEULER ? n[i] : NULL;
}

const int coning_sc_burn_plots[] = {CONING_SC_BO_THETA, CONING_SC_BO_P,
                                    CONING_SC_BO_PSIDOT, CONING_SC_BO_MASS, -1};
