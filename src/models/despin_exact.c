/* despin_exact.c: dual-spin spacecraft with a triaxial rotor and a
 * dynamically unbalanced axisymmetric platform, exact equations of motion in
 * the variables of seed 001 Sec. III: H (rotor-frame system angular
 * momentum), alpha, P_alpha. Inertia Eq. (1), L Eq. (9), h_alpha Eq. (10),
 * omega = L^-1 (H - h_alpha) Eq. (8) with L inverted exactly (GSL Cholesky,
 * not the first-order Eq. 18), H-dot = H x omega Eqs. (11)-(13), alpha-dot
 * Eq. (7), P_alpha-dot Eq. (16), energy Eq. (17). The precession angle psi of
 * the 1-2-1 Euler set about H (Fig. 2) is integrated alongside, so that the
 * full attitude is known; theta and phi follow from H by Eq. (25).
 *
 * Derivation checks done for this file (docs/despin.md): with
 * b = (B1, -P s(alpha), P c(alpha)), H = I omega + b Omega and
 * P_alpha = b.omega + B1 Omega (Eq. 6), so L = I - b b^T / B1 and
 * h_alpha = P_alpha b / B1, which reproduces Eqs. (9) and (10); Eq. (16) is
 * the x1 row of the platform's Euler equation (B2 = B3 cancels the
 * transverse terms). The shared helpers of include/coning/despin.h live
 * here too. */
#include <float.h>
#include <math.h>
#include <stddef.h>
#include <string.h>
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_matrix.h>
#include "coning/despin.h"
#include "coning/despin_avg.h"
#include "despin_impl.h"

/* ---- the parameter table every despin model shares ---------------------- */
#define P_ coning_despin_params
const coning_param coning_despin_param_tab[CONING_DESPIN_NPARAM] = {
    {"A", "kg m^2", CONING_REAL, CONING_SEC_PARAM, offsetof(P_, A), NAN, 0,
     INFINITY, CONING_F_GT_MIN, NULL, 0, 0,
     "A = A1, rotor inertia about the bearing axis x1 (001 Eq. 18)"},
    {"B", "kg m^2", CONING_REAL, CONING_SEC_PARAM, offsetof(P_, B), NAN, 0,
     INFINITY, CONING_F_GT_MIN, NULL, 0, 0,
     "B = A2 + B3 + D, system inertia about x2 (001 Eq. 18)"},
    {"C", "kg m^2", CONING_REAL, CONING_SEC_PARAM, offsetof(P_, C), NAN, 0,
     INFINITY, CONING_F_GT_MIN, NULL, 0, 0,
     "C = A3 + B3 + D, system inertia about x3 (001 Eq. 18)"},
    {"B1", "kg m^2", CONING_REAL, CONING_SEC_PARAM, offsetof(P_, B1), NAN, 0,
     INFINITY, CONING_F_GT_MIN, NULL, 0, 0,
     "platform inertia about its symmetry (bearing) axis (001 Eq. 4)"},
    {"P", "kg m^2", CONING_REAL, CONING_SEC_PARAM, offsetof(P_, P), NAN,
     -INFINITY, INFINITY, 0, NULL, 0, 0,
     "platform product of inertia is -P in the x1 y3 plane (001 Eq. 4)"},
    {"B2", "kg m^2", CONING_REAL, CONING_SEC_PARAM, offsetof(P_, B2), NAN, 0,
     INFINITY, CONING_F_DERIVED_OK, NULL, 0, 0,
     "optional platform transverse inertia B2 = B3 (checks realisability)"},
    {"D", "kg m^2", CONING_REAL, CONING_SEC_PARAM, offsetof(P_, D), 0.0, 0,
     INFINITY, 0, NULL, 0, 0,
     "mass-offset inertia r^2 mA mB/(mA+mB) (001 Eq. 1; with B2)"},
    {"H", "kg m^2/s", CONING_REAL, CONING_SEC_PARAM, offsetof(P_, H), NAN, 0,
     INFINITY, CONING_F_GT_MIN, NULL, 0, 0,
     "magnitude of the system angular momentum |H| (001 Eq. 23)"},
    {"torque", "1", CONING_ENUM, CONING_SEC_PARAM, offsetof(P_, torque), 0, 0,
     0, 0, "none|constant|table|escape", 0, 0,
     "despin motor torque law T_alpha(t) (001 Eq. 16)"},
    {"T_alpha", "N m", CONING_REAL, CONING_SEC_PARAM, offsetof(P_, T_alpha),
     0.0, -INFINITY, INFINITY, 0, NULL, 0, 0,
     "motor torque level, rotor on platform about x1 (< 0 despins)"},
    {"t_on", "s", CONING_REAL, CONING_SEC_PARAM, offsetof(P_, t_on), 0.0, 0,
     INFINITY, 0, NULL, 0, 0, "constant/escape law: torque switched on"},
    {"t_off", "s", CONING_REAL, CONING_SEC_PARAM, offsetof(P_, t_off), INFINITY,
     0, INFINITY, 0, NULL, 0, 0,
     "constant/escape law: torque switched off (inf: never)"},
    {"table_t", "s", CONING_VEC, CONING_SEC_PARAM, offsetof(P_, tab_t), 0, 0,
     INFINITY, 0, NULL, CONING_DESPIN_TABLE_MAX, offsetof(P_, ntab_t),
     "table law: times t_i, ascending"},
    {"table_T", "N m", CONING_VEC, CONING_SEC_PARAM, offsetof(P_, tab_T), 0,
     -INFINITY, INFINITY, 0, NULL, CONING_DESPIN_TABLE_MAX,
     offsetof(P_, ntab_T), "table law: torques T_i"},
    {"table_linear", "1", CONING_BOOL, CONING_SEC_PARAM,
     offsetof(P_, tab_linear), 0, 0, 1, 0, NULL, 0, 0,
     "table law: interpolate linearly (false: hold T_i until t_i+1)"},
    {"switch_fn", "1", CONING_ENUM, CONING_SEC_PARAM, offsetof(P_, sw_fn), 0, 0,
     0, 0, "ydot|ydot_neg|cone|y1rate|ydot_avg", 0, 0,
     "escape law: on while dy1/dtau > 0 (Eq. 32c at the state), < 0, theta "
     "< its mean, measured d(phi - alpha)/dtau > 0 (low-passed), or Eq. "
     "(32c) > 0 at the averaged state (Eq. 33 inverted)"},
    {"switch_dt", "s", CONING_REAL, CONING_SEC_PARAM, offsetof(P_, sw_dt), 0.05,
     0, INFINITY, CONING_F_GT_MIN, NULL, 0, 0,
     "escape law: sample interval of the switching function (hold)"},
    {"switch_t0", "s", CONING_REAL, CONING_SEC_PARAM, offsetof(P_, sw_t0), 0.0,
     0, INFINITY, 0, NULL, 0, 0,
     "escape law: switching active from this time (constant before)"},
    {"switch_reverse", "s", CONING_REAL, CONING_SEC_PARAM, offsetof(P_, sw_rev),
     0.0, 0, INFINITY, 0, NULL, 0, 0,
     "escape law: reversed torque for this long after switch_t0"},
    {"switch_tau", "s", CONING_REAL, CONING_SEC_PARAM, offsetof(P_, sw_tau),
     2.0, 0, INFINITY, CONING_F_GT_MIN, NULL, 0, 0,
     "escape law: low-pass time constant of the switching signal"},
    {"switch_tau_mean", "s", CONING_REAL, CONING_SEC_PARAM,
     offsetof(P_, sw_tau_mean), 25.0, 0, INFINITY, CONING_F_GT_MIN, NULL, 0, 0,
     "escape law (cone): slow-mean time constant, ~ the long period"},
    {"switch_stop", "1", CONING_BOOL, CONING_SEC_PARAM, offsetof(P_, sw_stop),
     0, 0, 1, 0, NULL, 0, 0,
     "constant/escape law: torque off for good once the low-passed "
     "(switch_tau, two stages) P_alpha reaches 0 (platform despun)"},
    {"start", "1", CONING_ENUM, CONING_SEC_INITIAL, offsetof(P_, start), 0, 0,
     0, 0, "spun_up|angles", 0, 0,
     "spun_up: Omega = 0 about the major axis; angles: theta0 phi0 ..."},
    {"theta0", "rad", CONING_REAL, CONING_SEC_INITIAL, offsetof(P_, theta0),
     0.0, 0, M_PI / 2, 0, NULL, 0, 0, "initial coning angle theta (Fig. 2)"},
    {"phi0", "rad", CONING_REAL, CONING_SEC_INITIAL, offsetof(P_, phi0), 0.0,
     -INFINITY, INFINITY, 0, NULL, 0, 0, "initial rotor angle phi (Fig. 2)"},
    {"psi0", "rad", CONING_REAL, CONING_SEC_INITIAL, offsetof(P_, psi0), 0.0,
     -INFINITY, INFINITY, 0, NULL, 0, 0, "initial precession angle psi"},
    {"alpha0", "rad", CONING_REAL, CONING_SEC_INITIAL, offsetof(P_, alpha0),
     0.0, -INFINITY, INFINITY, 0, NULL, 0, 0,
     "initial platform angle alpha relative to the rotor"},
    {"Omega0", "rad/s", CONING_REAL, CONING_SEC_INITIAL, offsetof(P_, Omega0),
     0.0, -INFINITY, INFINITY, 0, NULL, 0, 0,
     "initial relative rate Omega = alpha-dot (angles start)"},
    {"P_alpha0", "kg m^2/s", CONING_REAL, CONING_SEC_INITIAL,
     offsetof(P_, P_alpha0), NAN, -INFINITY, INFINITY, CONING_F_DERIVED_OK,
     NULL, 0, 0, "initial P_alpha (overrides Omega0; angles start)"},
};
const size_t coning_despin_nparam =
    sizeof coning_despin_param_tab / sizeof coning_despin_param_tab[0];

const coning_quantity coning_despin_derived_tab[CONING_DESPIN_NDERIVED] = {
    {"eps", "1", "", 1.0, offsetof(P_, eps), "epsilon = P/B1 (001 Sec. IV)"},
    {"mu", "1", "", 1.0, offsetof(P_, mu), "mu = (B - C)/B (001 Eq. 26)"},
    {"gamma", "1", "", 1.0, offsetof(P_, gamma),
     "resonance line omega1r = -gamma Omega_r (001 Eq. 30)"},
    {"A_free", "kg m^2", "slug ft^2", 1.0 / CONING_SLUG_FT2,
     offsetof(P_, A_free), "4BC/(B+C): no resonance in despin if A > this"},
    {"omega1_spun", "rad/s", "", 1.0, offsetof(P_, omega1_spun),
     "omega1 of the spun-up state, H/(A+B1) at theta = 0"},
    {"omega1_despun", "rad/s", "", 1.0, offsetof(P_, omega1_despun),
     "omega1 of the despun state, H/A at theta = 0"},
    {"Omega_r", "rad/s", "", 1.0, offsetof(P_, Omega_r),
     "resonance Omega on the theta = 0 despin path (Eqs. 28-29)"},
    {"omega1_r", "rad/s", "", 1.0, offsetof(P_, omega1_r),
     "resonance omega1 on the theta = 0 despin path (Eq. 29)"},
    {"T_avoid_unit", "N m", "ft lbf", 1.0 / CONING_FT_LBF,
     offsetof(P_, T_avoid_unit),
     "|eps mu| H^2/(2C): Eq. (45) torque per unit x1max x2max"},
};
const size_t coning_despin_nderived =
    sizeof coning_despin_derived_tab / sizeof coning_despin_derived_tab[0];
#undef P_

/* ---- closed forms -------------------------------------------------------- */
double coning_despin_gamma(double A, double B, double C, double B1)
{
  /* 001 Eq. (30) */
  return (2.0 * B * C + B1 * (B + C)) / ((A + B1) * (B + C) - 2.0 * B * C);
}

double coning_despin_A_free(double B, double C)
{
  return 4.0 * B * C / (B + C);
}

double coning_despin_Lambda_phi(double A, double B, double C, double c,
                                double p)
{
  return 0.5 * (A / C + A / B - 2.0) * c + p; /* 001 Eq. (26b) */
}

double coning_despin_Lambda_alpha(double A, double B1, double c, double p)
{
  return -((A + B1) / B1) * p + c; /* 001 Eq. (26d) */
}

double coning_despin_p_res(double A, double B, double C, double B1, double c)
{
  /* 001 Eq. (27): c = 2 [(A/B1 + 2)/(4 - A/B - A/C)] p */
  return c * (4.0 - A / B - A / C) / (2.0 * (A / B1 + 2.0));
}

double coning_despin_T_avoid(double eps, double mu, double C, double Hx1max,
                             double Palpha_max)
{
  return fabs(eps * mu * Hx1max * Palpha_max / (2.0 * C)); /* Eq. (45) */
}

/* ---- torque law -----------------------------------------------------------
 */
double coning_despin_torque(const coning_despin_params *p, double t)
{
  switch (p->torque) {
  case CONING_DESPIN_T_CONSTANT:
    return (t >= p->t_on && t < p->t_off && !p->sw_done) ? p->T_alpha : 0.0;
  case CONING_DESPIN_T_TABLE: {
    const size_t n = p->ntab_t;
    if (n == 0 || t < p->tab_t[0]) return 0.0;
    if (t >= p->tab_t[n - 1]) return p->tab_T[n - 1];
    size_t i = 0;
    while (i + 1 < n && t >= p->tab_t[i + 1])
      i++;
    if (!p->tab_linear) return p->tab_T[i];
    const double f = (t - p->tab_t[i]) / (p->tab_t[i + 1] - p->tab_t[i]);
    return p->tab_T[i] + f * (p->tab_T[i + 1] - p->tab_T[i]);
  }
  case CONING_DESPIN_T_ESCAPE:
    if (t < p->sw_t0) return (t >= p->t_on && t < p->t_off) ? p->T_alpha : 0.0;
    if (t >= p->t_off) return 0.0;
    if (t < p->sw_t0 + p->sw_rev) return -p->T_alpha;
    return p->sw_on && !p->sw_done ? p->T_alpha : 0.0;
  default:
    return 0.0;
  }
}

double coning_despin_next_event(const coning_despin_params *p, double t)
{
  switch (p->torque) {
  case CONING_DESPIN_T_CONSTANT: {
    double e = t < p->t_on ? p->t_on : t < p->t_off ? p->t_off : INFINITY;
    if (p->sw_stop && t < p->t_off) { /* despun test sampled every sw_dt */
      double ts = (floor(t / p->sw_dt) + 1.0) * p->sw_dt;
      if (ts <= t + 1e-9 * p->sw_dt) ts += p->sw_dt;
      if (ts < e) e = ts;
    }
    return e;
  }
  case CONING_DESPIN_T_TABLE:
    for (size_t i = 0; i < p->ntab_t; i++)
      if (p->tab_t[i] > t) return p->tab_t[i];
    return INFINITY;
  case CONING_DESPIN_T_ESCAPE: {
    double e = INFINITY;
    if (t < p->t_on) e = p->t_on;
    if (t < p->t_off && p->t_off < e) e = p->t_off;
    if (t < p->sw_t0 + p->sw_rev && p->sw_t0 + p->sw_rev < e)
      e = p->sw_t0 + p->sw_rev;
    /* switching samples at sw_t0 + k sw_dt, k >= 0; the guard against
     * landing on t itself (rounding) is half a sample */
    double k = ceil((t - p->sw_t0) / p->sw_dt);
    if (k < 0) k = 0;
    double ts = p->sw_t0 + k * p->sw_dt;
    if (ts <= t + 1e-9 * p->sw_dt) ts += p->sw_dt;
    return ts < e ? ts : e;
  }
  default:
    return INFINITY;
  }
}

int coning_despin_switch(coning_despin_params *p, double t, const double y[])
{
  if (p->torque == CONING_DESPIN_T_CONSTANT && p->sw_stop) {
    /* constant law with switch_stop: only the despun latch */
    const double k =
        p->sw_started ? 1.0 - exp(-(t - p->sw_t_last) / p->sw_tau) : 1.0;
    const double Pa = y[CONING_DESPIN_PALPHA];
    p->sw_p1 += k * (Pa - p->sw_p1);
    p->sw_p2 += p->sw_started ? k * (p->sw_p1 - p->sw_p2) : Pa - p->sw_p2;
    p->sw_started = 1;
    p->sw_t_last = t;
    if (t >= p->t_on && p->sw_p2 * (p->T_alpha < 0 ? 1.0 : -1.0) <= 0.0)
      p->sw_done = 1;
    return 0;
  }
  if (p->torque != CONING_DESPIN_T_ESCAPE || t < p->sw_t0 - 1e-9 * p->sw_dt)
    return 0;
  /* first-order low-pass filters, advanced by the elapsed sample time */
  double sig =
      p->sw_fn == CONING_DESPIN_SW_CONE       ? coning_despin_theta(y)
      : p->sw_fn == CONING_DESPIN_SW_Y1RATE   ? coning_despin_y1rate(p, y)
      : p->sw_fn == CONING_DESPIN_SW_YDOT_AVG ? coning_despin_ydot_avg(p, y)
                                              : coning_despin_ydot(p, y);
  /* theta = 0 (phi undefined) or (33) not invertible: hold the filter */
  if (!isfinite(sig)) sig = p->sw_started ? p->sw_g : 0.0;
  const double Pa = y[CONING_DESPIN_PALPHA];
  if (!p->sw_started) {
    p->sw_p1 = p->sw_p2 = Pa;
    p->sw_f = p->sw_g = sig;
    p->sw_m = sig;
    p->sw_started = 1;
  } else {
    const double dt = t - p->sw_t_last, k = 1.0 - exp(-dt / p->sw_tau);
    p->sw_p1 += k * (Pa - p->sw_p1);
    p->sw_p2 += k * (p->sw_p1 - p->sw_p2);
    if (p->sw_fn == CONING_DESPIN_SW_Y1RATE) {
      /* two first-order stages: the fast-mode ripple of the measured rate
       * (amplitude ~ eps b5 (Lambda_phi + Lambda_alpha), Eq. 33c-d) is ~10
       * times its slow part at eps = 0.4; one stage leaves too much */
      p->sw_g += k * (sig - p->sw_g);
      p->sw_f += k * (p->sw_g - p->sw_f);
    } else {
      p->sw_f += k * (sig - p->sw_f);
      p->sw_g = p->sw_f;
    }
    p->sw_m += (1.0 - exp(-dt / p->sw_tau_mean)) * (p->sw_f - p->sw_m);
  }
  p->sw_t_last = t;
  /* despun: the x1 momentum of the platform (Eq. 6), ripple filtered, has
   * reached zero (T_alpha < 0 drives it down) */
  if (p->sw_stop && t >= p->sw_t0 + p->sw_rev &&
      p->sw_p2 * (p->T_alpha < 0 ? 1.0 : -1.0) <= 0.0)
    p->sw_done = 1;
  switch (p->sw_fn) {
  case CONING_DESPIN_SW_YDOT:
  case CONING_DESPIN_SW_Y1RATE:
  case CONING_DESPIN_SW_YDOT_AVG:
    p->sw_on = p->sw_f > 0.0;
    break;
  case CONING_DESPIN_SW_YDOT_NEG:
    p->sw_on = p->sw_f < 0.0;
    break;
  default:
    p->sw_on = p->sw_f < p->sw_m;
  }
  return 0;
}

void coning_despin_reset_switch(coning_despin_params *p)
{
  p->sw_on = 1;
  p->sw_started = 0;
  p->sw_f = p->sw_m = p->sw_g = 0.0;
  p->sw_p1 = p->sw_p2 = 0.0;
  p->sw_done = 0;
  p->sw_t_last = 0.0;
}

/* ---- exact-state helpers --------------------------------------------------
 */

/* L of Eq. (9): L = I - b b^T/B1, into l[9] (row-major). */
static void form_L(const coning_despin_params *p, double alpha, double l[9])
{
  const double s = sin(alpha), c = cos(alpha), k = p->P * p->P / p->B1;
  l[0] = p->A;
  l[1] = 0.0;
  l[2] = 0.0;
  l[3] = 0.0;
  l[4] = p->B - k * s * s;
  l[5] = k * s * c;
  l[6] = 0.0;
  l[7] = k * s * c;
  l[8] = p->C - k * c * c;
}

int coning_despin_omega_chk(const coning_despin_params *p, const double y[],
                            double w[3])
{
  double l[9], r[3];
  const double s = sin(y[CONING_DESPIN_ALPHA]), c = cos(y[CONING_DESPIN_ALPHA]);
  const double Pa = y[CONING_DESPIN_PALPHA], e = p->eps;
  form_L(p, y[CONING_DESPIN_ALPHA], l);
  /* H - h_alpha, h_alpha = P_alpha (1, -eps s, eps c) (Eq. 10) */
  r[0] = y[CONING_DESPIN_H1] - Pa;
  r[1] = y[CONING_DESPIN_H2] + Pa * e * s;
  r[2] = y[CONING_DESPIN_H3] - Pa * e * c;
  /* L is symmetric positive definite (derive() checks P^2/B1 < min(B,C))
   * and block-diagonal, A and a 2x2 block: solved in closed form (no BLAS
   * in the right-hand side: a library solve took a buffer and a lock per
   * call, half the rhs's time; issue 15). det = (B - k s^2)(C - k c^2) -
   * (k s c)^2 = BC - k (B c^2 + C s^2) > 0 with k < min(B, C). */
  const double det = l[4] * l[8] - l[5] * l[7];
  if (!(l[0] > 0 && l[4] > 0 && det > 0)) return GSL_EDOM;
  w[0] = r[0] / l[0];
  w[1] = (l[8] * r[1] - l[5] * r[2]) / det;
  w[2] = (l[4] * r[2] - l[7] * r[1]) / det;
  return GSL_SUCCESS;
}

void coning_despin_omega(const coning_despin_params *p, const double y[],
                         double w[3])
{
  if (coning_despin_omega_chk(p, y, w) != GSL_SUCCESS) w[0] = w[1] = w[2] = NAN;
}

double coning_despin_Omega(const coning_despin_params *p, const double y[])
{
  double w[3];
  const double al = y[CONING_DESPIN_ALPHA];
  coning_despin_omega(p, y, w);
  /* Eq. (7) */
  return y[CONING_DESPIN_PALPHA] / p->B1 - w[0] -
         p->eps * (-w[1] * sin(al) + w[2] * cos(al));
}

double coning_despin_energy(const coning_despin_params *p, const double y[])
{
  /* Eq. (17): (H - h)^T L^-1 (H - h)/2 + P_alpha^2/(2 B1), and
   * L^-1 (H - h) = omega */
  double w[3];
  const double s = sin(y[CONING_DESPIN_ALPHA]), c = cos(y[CONING_DESPIN_ALPHA]);
  const double Pa = y[CONING_DESPIN_PALPHA], e = p->eps;
  coning_despin_omega(p, y, w);
  const double r0 = y[CONING_DESPIN_H1] - Pa;
  const double r1 = y[CONING_DESPIN_H2] + Pa * e * s;
  const double r2 = y[CONING_DESPIN_H3] - Pa * e * c;
  return 0.5 * (r0 * w[0] + r1 * w[1] + r2 * w[2]) + 0.5 * Pa * Pa / p->B1;
}

double coning_despin_theta(const double y[])
{
  const double h1 = y[CONING_DESPIN_H1];
  const double ht = hypot(y[CONING_DESPIN_H2], y[CONING_DESPIN_H3]);
  return atan2(ht, h1); /* = acos(H1/|H|), accurate at small theta */
}

double coning_despin_phi(const double y[])
{
  return atan2(y[CONING_DESPIN_H2], y[CONING_DESPIN_H3]); /* Eq. (25) */
}

double coning_despin_ydot(const coning_despin_params *p, const double y[])
{
  /* Eq. (32c) at the instantaneous x1 = a, x2 = p_alpha, y1 = phi - alpha:
   * -(Lambda_phi - Lambda_alpha)
   *   + eps mu (A/2C) [(x2/x1) sqrt(1 - x1^2) + x1] cos y1 */
  const double Hm = sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2]);
  const double th = coning_despin_theta(y);
  const double a = sin(th), c = cos(th);
  const double pa = y[CONING_DESPIN_PALPHA] / Hm;
  const double y1 = coning_despin_phi(y) - y[CONING_DESPIN_ALPHA];
  const double k = p->eps * p->mu * p->A / (2.0 * p->C);
  const double lp = coning_despin_Lambda_phi(p->A, p->B, p->C, c, pa);
  const double la = coning_despin_Lambda_alpha(p->A, p->B1, c, pa);
  const double x1 = a > DBL_EPSILON ? a : DBL_EPSILON;
  return -(lp - la) + k * ((pa / x1) * c + x1) * cos(y1);
}

static int avg_params(const coning_despin_params *p,
                      coning_despin_avg_params *q)
{
  coning_err e;
  memset(q, 0, sizeof *q);
  q->A = p->A, q->B = p->B, q->C = p->C, q->B1 = p->B1, q->P = p->P;
  q->H = p->H;
  q->order = CONING_DESPIN_AVG_PAPER; /* Eq. (32) as printed */
  q->t_on = 0.0, q->t_off = INFINITY;
  q->L1_0 = 0.5, q->x2_0 = 0.0; /* only for the checks of derive() */
  return coning_despin_avg_derive(q, &e);
}

int coning_despin_to_averaged(const coning_despin_params *p, const double y[],
                              double yb[4])
{
  coning_despin_avg_params q;
  double yn[4];
  coning_err e;
  int rc = avg_params(p, &q);
  if (rc) return rc;
  coning_despin_to_normal(p, y, yn);
  return coning_despin_avg_from_normal(&q, yn, yb, &e);
}

double coning_despin_ydot_avg(const coning_despin_params *p, const double y[])
{
  coning_despin_avg_params q;
  double yb[4], r[4];
  if (avg_params(p, &q) || coning_despin_to_averaged(p, y, yb)) return NAN;
  coning_despin_avg_rates(&q, yb, r);
  return r[CONING_DESPIN_AVG_Y1];
}

double coning_despin_y1rate(const coning_despin_params *p, const double y[])
{
  double w[3];
  const double h1 = y[0], h2 = y[1], h3 = y[2], r2 = h2 * h2 + h3 * h3;
  const double Hm = sqrt(h1 * h1 + r2);
  if (!(r2 > 1e-24 * Hm * Hm)) return NAN; /* phi undefined at theta = 0 */
  coning_despin_omega(p, y, w);
  /* H-dot = H x omega (Eq. 13); phi = atan2(H2, H3) (Eq. 25) */
  const double h2d = h3 * w[0] - h1 * w[2], h3d = h1 * w[1] - h2 * w[0];
  const double phid = (h3 * h2d - h2 * h3d) / r2;
  const double al = y[CONING_DESPIN_ALPHA];
  const double Om = y[CONING_DESPIN_PALPHA] / p->B1 - w[0] -
                    p->eps * (-w[1] * sin(al) + w[2] * cos(al)); /* Eq. 7 */
  return (p->A / Hm) * (phid - Om);
}

/* System inertia of Eq. (1) at alpha (row-major). */
static void form_I(const coning_despin_params *p, double alpha, double m[9])
{
  const double s = sin(alpha), c = cos(alpha);
  m[0] = p->A + p->B1;
  m[1] = -p->P * s;
  m[2] = p->P * c;
  m[3] = -p->P * s;
  m[4] = p->B;
  m[5] = 0.0;
  m[6] = p->P * c;
  m[7] = 0.0;
  m[8] = p->C;
}

int coning_despin_initial(const coning_despin_params *p, double y[],
                          coning_err *err)
{
  const double H = p->H, al = p->alpha0;
  double hb[3], Pa;
  if (p->start == CONING_DESPIN_START_SPUN_UP) {
    /* Locked system (Omega = 0): minimum energy for given |H| is rotation
     * about the major principal axis of I(alpha0) (Eq. 1), H along it. */
    double m[9], ev[3], vec[9];
    form_I(p, al, m);
    gsl_matrix_view M = gsl_matrix_view_array(m, 3, 3);
    gsl_vector_view E = gsl_vector_view_array(ev, 3);
    gsl_matrix_view V = gsl_matrix_view_array(vec, 3, 3);
    gsl_eigen_symmv_workspace *ws = gsl_eigen_symmv_alloc(3);
    if (!ws) return coning_errf(err, CONING_ENOMEM, "despin: eigen workspace");
    int st = gsl_eigen_symmv(&M.matrix, &E.vector, &V.matrix, ws);
    gsl_eigen_symmv_free(ws);
    if (st != GSL_SUCCESS)
      return coning_errf(err, CONING_EINTERNAL,
                         "despin: spun-up state: eigen failed (%s)",
                         gsl_strerror(st));
    size_t j = 0;
    for (size_t i = 1; i < 3; i++)
      if (ev[i] > ev[j]) j = i;
    double e1 = vec[0 * 3 + j], e2 = vec[1 * 3 + j], e3 = vec[2 * 3 + j];
    if (e1 < 0) e1 = -e1, e2 = -e2, e3 = -e3; /* H1 > 0 (001 Eq. 24) */
    hb[0] = H * e1;
    hb[1] = H * e2;
    hb[2] = H * e3;
    /* omega = H/lambda_max along e; P_alpha = b . omega (Eq. 6, Omega=0) */
    const double wm = H / ev[j];
    Pa = wm * (p->B1 * e1 - p->P * sin(al) * e2 + p->P * cos(al) * e3);
  } else {
    const double st = sin(p->theta0);
    hb[0] = H * cos(p->theta0); /* Eq. (25) */
    hb[1] = H * st * sin(p->phi0);
    hb[2] = H * st * cos(p->phi0);
    if (isfinite(p->P_alpha0)) {
      Pa = p->P_alpha0;
    } else {
      /* P_alpha = b.omega + B1 Omega with omega = L^-1 (H - P_alpha bh),
       * bh = b/B1 = (1, -eps s, eps c): linear in P_alpha. */
      double w0[3], w1[3], yt[6] = {hb[0], hb[1], hb[2], al, 0.0, 0.0};
      coning_despin_omega(p, yt, w0); /* L^-1 H */
      yt[0] = yt[1] = yt[2] = 0.0;
      yt[CONING_DESPIN_PALPHA] = -1.0;
      coning_despin_omega(p, yt, w1); /* L^-1 bh */
      const double b0 = p->B1, b1 = -p->P * sin(al), b2 = p->P * cos(al);
      const double bw0 = b0 * w0[0] + b1 * w0[1] + b2 * w0[2];
      const double bw1 = b0 * w1[0] + b1 * w1[1] + b2 * w1[2];
      Pa = (bw0 + p->B1 * p->Omega0) / (1.0 + bw1);
    }
  }
  y[CONING_DESPIN_H1] = hb[0];
  y[CONING_DESPIN_H2] = hb[1];
  y[CONING_DESPIN_H3] = hb[2];
  y[CONING_DESPIN_ALPHA] = al;
  y[CONING_DESPIN_PALPHA] = Pa;
  y[CONING_DESPIN_PSI] = p->psi0;
  for (int i = 0; i < CONING_DESPIN_NSTATE; i++)
    if (!isfinite(y[i]))
      return coning_errf(err, CONING_ENUMERIC,
                         "despin: initial state y[%d] is not finite", i);
  return CONING_OK;
}

/* psi-dot of the 1-2-1 set: omega2 = psi' s(th) s(phi) + th' c(phi),
 * omega3 = psi' s(th) c(phi) - th' s(phi), so
 * psi' = (omega2 H2 + omega3 H3) |H| / (H2^2 + H3^2). At theta = 0 the set
 * is singular; there the mean transverse rate of L^-1 is used. */
double coning_despin_psidot(const coning_despin_params *p, const double y[],
                            const double w[3])
{
  const double h2 = y[CONING_DESPIN_H2], h3 = y[CONING_DESPIN_H3];
  const double r2 = h2 * h2 + h3 * h3;
  const double Hm = sqrt(y[0] * y[0] + r2);
  if (r2 <= 1e-24 * Hm * Hm) return 0.5 * Hm * (1.0 / p->B + 1.0 / p->C);
  return (w[1] * h2 + w[2] * h3) * Hm / r2;
}

void coning_despin_to_normal(const coning_despin_params *p, const double y[],
                             double yn[4])
{
  const double Hm = sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2]);
  (void)p;
  yn[CONING_DESPIN_N_A] = sin(coning_despin_theta(y));
  yn[CONING_DESPIN_N_PHI] = coning_despin_phi(y);
  yn[CONING_DESPIN_N_P] = y[CONING_DESPIN_PALPHA] / Hm;
  yn[CONING_DESPIN_N_ALPHA] = y[CONING_DESPIN_ALPHA];
}

void coning_despin_from_normal(const coning_despin_params *p,
                               const double yn[4], double y[6])
{
  const double a = yn[CONING_DESPIN_N_A], ph = yn[CONING_DESPIN_N_PHI];
  y[CONING_DESPIN_H1] = p->H * sqrt(1.0 - a * a); /* Eq. (24), H1 > 0 */
  y[CONING_DESPIN_H2] = p->H * a * sin(ph);
  y[CONING_DESPIN_H3] = p->H * a * cos(ph);
  y[CONING_DESPIN_ALPHA] = yn[CONING_DESPIN_N_ALPHA];
  y[CONING_DESPIN_PALPHA] = p->H * yn[CONING_DESPIN_N_P];
  y[CONING_DESPIN_PSI] = 0.0;
}

/* ---- derive -------------------------------------------------------------- */
int coning_despin_derive(coning_despin_params *p, coning_err *err)
{
  const double k = p->P * p->P / p->B1;
  const double tmin = fmin(p->B, p->C);
  if (!(k < tmin))
    return coning_errf(err, CONING_EINPUT,
                       "parameters.P: P^2/B1 = %g kg m^2 must be below "
                       "min(B, C) = %g kg m^2 (L of Eq. 9 must stay positive "
                       "definite)",
                       k, tmin);
  if (!(p->A < p->B + p->C && p->B < p->A + p->C && p->C < p->A + p->B))
    return coning_errf(err, CONING_EINPUT,
                       "parameters.A: A, B, C = %g, %g, %g kg m^2 violate the "
                       "triangle inequality",
                       p->A, p->B, p->C);
  /* the platform's triangle inequality B1 <= B2 + B3 = 2 B3, with B3 <
   * min(B, C) (Eq. 18: B = A2 + B3 + D, A2 > 0), and the rotor's A1 < A2 +
   * A3 = B + C - 2 (B3 + D) <= B + C - B1: necessary even when B2 and D
   * are not given */
  if (!(p->B1 < 2.0 * fmin(p->B, p->C) && p->A + p->B1 < p->B + p->C))
    return coning_errf(err, CONING_EINPUT,
                       "parameters.B1: B1 = %g kg m^2 is not physical with "
                       "A, B, C = %g, %g, %g kg m^2: the bodies exist only if "
                       "B1 < 2 min(B, C) = %g and A + B1 < B + C = %g kg m^2 "
                       "(platform B1 <= 2 B3, rotor A1 < A2 + A3; 001 Eqs. "
                       "1, 18)",
                       p->B1, p->A, p->B, p->C, 2.0 * fmin(p->B, p->C),
                       p->B + p->C);
  if (isfinite(p->B2)) {
    const double A2 = p->B - p->B2 - p->D, A3 = p->C - p->B2 - p->D;
    if (!(p->P * p->P < p->B1 * p->B2))
      return coning_errf(err, CONING_EINPUT,
                         "parameters.P: the platform inertia is not positive "
                         "definite: P^2 = %g must be below B1 B2 = %g "
                         "(kg m^2)^2",
                         p->P * p->P, p->B1 * p->B2);
    if (!(p->B1 <= 2.0 * p->B2))
      return coning_errf(err, CONING_EINPUT,
                         "parameters.B1: the platform's axial inertia B1 = %g "
                         "kg m^2 exceeds B2 + B3 = 2 B2 = %g kg m^2 (triangle "
                         "inequality)",
                         p->B1, 2.0 * p->B2);
    if (!(A2 > 0 && A3 > 0))
      return coning_errf(err, CONING_EINPUT,
                         "parameters.B2: rotor inertias A2 = B - B2 - D = %g, "
                         "A3 = C - B2 - D = %g kg m^2 must be positive",
                         A2, A3);
    if (!(p->A < A2 + A3 && A2 < p->A + A3 && A3 < p->A + A2))
      return coning_errf(err, CONING_EINPUT,
                         "parameters.A: rotor inertias A1 = %g, A2 = %g, "
                         "A3 = %g kg m^2 violate the triangle inequality "
                         "(001 Sec. IV, Fig. 4)",
                         p->A, A2, A3);
  }
  if (p->torque == CONING_DESPIN_T_TABLE) {
    if (p->ntab_t == 0 || p->ntab_t != p->ntab_T)
      return coning_errf(err, CONING_EINPUT,
                         "parameters.table_T: torque table needs table_t and "
                         "table_T of equal, non-zero length (got %zu and %zu)",
                         p->ntab_t, p->ntab_T);
    for (size_t i = 1; i < p->ntab_t; i++)
      if (!(p->tab_t[i] > p->tab_t[i - 1]))
        return coning_errf(err, CONING_EINPUT,
                           "parameters.table_t: times must increase "
                           "(entry %zu: %g s after %g s)",
                           i, p->tab_t[i], p->tab_t[i - 1]);
  }
  if (!(p->t_off >= p->t_on))
    return coning_errf(err, CONING_EINPUT,
                       "parameters.t_off: %g s is before t_on = %g s", p->t_off,
                       p->t_on);
  if (p->start == CONING_DESPIN_START_ANGLES && isfinite(p->P_alpha0) &&
      !(fabs(p->P_alpha0) < p->H))
    return coning_errf(err, CONING_EINPUT,
                       "initial.P_alpha0: |P_alpha0| = %g must be below |H| = "
                       "%g kg m^2/s",
                       fabs(p->P_alpha0), p->H);
  p->eps = p->P / p->B1;
  p->mu = (p->B - p->C) / p->B;
  p->gamma = coning_despin_gamma(p->A, p->B, p->C, p->B1);
  p->A_free = coning_despin_A_free(p->B, p->C);
  p->omega1_spun = p->H / (p->A + p->B1);
  p->omega1_despun = p->H / p->A;
  /* theta = 0 path: H = (A + B1) omega1 + B1 Omega (Eq. 28a with the sign
   * read +) and omega1 = -gamma Omega (Eq. 29) */
  p->Omega_r = p->H / (p->B1 - (p->A + p->B1) * p->gamma);
  p->omega1_r = -p->gamma * p->Omega_r;
  p->T_avoid_unit = fabs(p->eps * p->mu) * p->H * p->H / (2.0 * p->C);
  coning_despin_reset_switch(p);
  return CONING_OK;
}

int coning_despin_ref4(coning_despin_params *p, double eps, coning_err *err)
{
  coning_params_defaults(coning_despin_param_tab, coning_despin_nparam, p);
  p->A = 300.0 * CONING_SLUG_FT2;
  p->B = 250.0 * CONING_SLUG_FT2;
  p->C = 275.0 * CONING_SLUG_FT2;
  p->B1 = 50.0 * CONING_SLUG_FT2;
  p->P = eps * p->B1;
  p->H = 1800.0 * CONING_SLUG_FT2;
  return coning_despin_derive(p, err);
}

/* ---- the model ------------------------------------------------------------
 */
static size_t dim(const void *p)
{
  (void)p;
  return CONING_DESPIN_NSTATE;
}

static int derive(void *p, coning_err *err)
{
  return coning_despin_derive(p, err);
}

static int init(const void *vp, double y0[], coning_err *err)
{
  return coning_despin_initial(vp, y0, err);
}

static int rhs(double t, const double y[], double dydt[], void *vp)
{
  const coning_despin_params *p = vp;
  double w[3];
  if (coning_despin_omega_chk(p, y, w) != GSL_SUCCESS) return GSL_EBADFUNC;
  const double h1 = y[0], h2 = y[1], h3 = y[2];
  const double al = y[CONING_DESPIN_ALPHA], s = sin(al), c = cos(al);
  const double Pa = y[CONING_DESPIN_PALPHA];
  /* Eq. (13): H-dot = H x omega */
  dydt[0] = h2 * w[2] - h3 * w[1];
  dydt[1] = h3 * w[0] - h1 * w[2];
  dydt[2] = h1 * w[1] - h2 * w[0];
  /* Eq. (7) */
  const double Om = Pa / p->B1 - w[0] - p->eps * (-w[1] * s + w[2] * c);
  dydt[CONING_DESPIN_ALPHA] = Om;
  /* Eq. (16) */
  dydt[CONING_DESPIN_PALPHA] =
      -p->P * (w[0] + Om) * (w[1] * c + w[2] * s) + coning_despin_torque(p, t);
  dydt[CONING_DESPIN_PSI] = coning_despin_psidot(p, y, w);
  return coning_despin_finite(dydt, CONING_DESPIN_NSTATE) ? GSL_SUCCESS
                                                          : GSL_EBADFUNC;
}

int coning_despin_finite(const double *v, size_t n)
{
  for (size_t i = 0; i < n; i++)
    if (!isfinite(v[i])) return 0;
  return 1;
}

/* Output columns shared by the H-variable models (exact, first order). */
const coning_quantity coning_despin_out_tab[CONING_DESPIN_NOUT] = {
    {"theta", "rad", "deg", 180.0 / M_PI, 0, "coning angle theta (Eq. 25)"},
    {"omega1", "rad/s", "", 1.0, 0, "rotor rate omega1 about x1"},
    {"Omega", "rad/s", "", 1.0, 0, "platform relative rate alpha-dot"},
    {"P_alpha", "kg m^2/s", "slug ft^2/s", 1.0 / CONING_SLUG_FT2, 0,
     "conjugate momentum P_alpha (Eq. 6)"},
    {"H1", "kg m^2/s", "slug ft^2/s", 1.0 / CONING_SLUG_FT2, 0, "H1"},
    {"H2", "kg m^2/s", "slug ft^2/s", 1.0 / CONING_SLUG_FT2, 0, "H2"},
    {"H3", "kg m^2/s", "slug ft^2/s", 1.0 / CONING_SLUG_FT2, 0, "H3"},
    {"Hmag", "kg m^2/s", "slug ft^2/s", 1.0 / CONING_SLUG_FT2, 0, "|H|"},
    {"energy", "J", "ft lbf", 1.0 / CONING_FT_LBF, 0,
     "rotational kinetic energy (Eq. 17)"},
    {"omega2", "rad/s", "", 1.0, 0, "omega2"},
    {"omega3", "rad/s", "", 1.0, 0, "omega3"},
    {"phi", "rad", "deg", 180.0 / M_PI, 0, "Euler angle phi (Eq. 25)"},
    {"psi", "rad", "deg", 180.0 / M_PI, 0, "Euler angle psi (Fig. 2)"},
    {"alpha", "rad", "deg", 180.0 / M_PI, 0, "platform angle alpha"},
    {"p_alpha", "1", "", 1.0, 0, "p_alpha = P_alpha/H"},
    {"y1", "rad", "deg", 180.0 / M_PI, 0, "phi - alpha, wrapped to (-pi, pi]"},
    {"ydot", "1", "", 1.0, 0, "d y1-bar/d tau, Eq. (32c) at the state"},
    {"T_alpha", "N m", "ft lbf", 1.0 / CONING_FT_LBF, 0, "motor torque"},
    {"plat_rate", "rad/s", "", 1.0, 0, "platform inertial spin omega1+Omega"},
};
const size_t coning_despin_nout =
    sizeof coning_despin_out_tab / sizeof coning_despin_out_tab[0];

void coning_despin_output_exact(const coning_despin_params *p, double t,
                                const double y[], double out[])
{
  double w[3];
  coning_despin_omega(p, y, w);
  const double Hm = sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2]);
  const double al = y[CONING_DESPIN_ALPHA];
  const double Om = y[CONING_DESPIN_PALPHA] / p->B1 - w[0] -
                    p->eps * (-w[1] * sin(al) + w[2] * cos(al));
  out[CONING_DESPIN_O_THETA] = coning_despin_theta(y);
  out[CONING_DESPIN_O_OMEGA1] = w[0];
  out[CONING_DESPIN_O_OMEGA] = Om;
  out[CONING_DESPIN_O_PALPHA] = y[CONING_DESPIN_PALPHA];
  out[CONING_DESPIN_O_H1] = y[0];
  out[CONING_DESPIN_O_H2] = y[1];
  out[CONING_DESPIN_O_H3] = y[2];
  out[CONING_DESPIN_O_HMAG] = Hm;
  out[CONING_DESPIN_O_ENERGY] = coning_despin_energy(p, y);
  out[CONING_DESPIN_O_OMEGA2] = w[1];
  out[CONING_DESPIN_O_OMEGA3] = w[2];
  out[CONING_DESPIN_O_PHI] = coning_despin_phi(y);
  out[CONING_DESPIN_O_PSI] = y[CONING_DESPIN_PSI];
  out[CONING_DESPIN_O_ALPHA] = al;
  out[CONING_DESPIN_O_PA] = y[CONING_DESPIN_PALPHA] / Hm;
  out[CONING_DESPIN_O_Y1] = remainder(coning_despin_phi(y) - al, 2.0 * M_PI);
  out[CONING_DESPIN_O_YDOT] = coning_despin_ydot(p, y);
  out[CONING_DESPIN_O_TALPHA] = coning_despin_torque(p, t);
  out[CONING_DESPIN_O_PLAT] = w[0] + Om;
}

static void output(double t, const double y[], const void *p, double out[])
{
  coning_despin_output_exact(p, t, y, out);
}

static const char *state_name(const void *p, size_t i)
{
  static const char *const names[] = {"H1",    "H2",      "H3",
                                      "alpha", "P_alpha", "psi"};
  (void)p;
  return i < CONING_DESPIN_NSTATE ? names[i] : NULL;
}

static double next_event(const void *p, double t)
{
  return coning_despin_next_event(p, t);
}

static int apply_event(void *p, double t, double y[], coning_err *err)
{
  (void)err;
  return coning_despin_switch(p, t, y);
}

const int coning_despin_plot_outputs[] = {
    CONING_DESPIN_O_THETA, CONING_DESPIN_O_OMEGA1, CONING_DESPIN_O_OMEGA,
    CONING_DESPIN_O_PALPHA, -1};

const coning_model coning_model_despin_exact = {
    .name = "despin_exact",
    .cite = "001 Eqs. (1)-(17)",
    .doc = "dual-spin despin, triaxial rotor + unbalanced platform, exact "
           "H/alpha/P_alpha equations with psi",
    .params = coning_despin_param_tab,
    .nparams = CONING_DESPIN_NPARAM,
    .derived = coning_despin_derived_tab,
    .nderived = CONING_DESPIN_NDERIVED,
    .outputs = coning_despin_out_tab,
    .noutputs = CONING_DESPIN_NOUT,
    .params_size = sizeof(coning_despin_params),
    .dim = dim,
    .derive = derive,
    .release = NULL,
    .init = init,
    .rhs = rhs,
    .jac = NULL,
    .output = output,
    .state_name = state_name,
    .next_event = next_event,
    .apply_event = apply_event,
    .cone_output = CONING_DESPIN_O_THETA,
    .phase_output = CONING_DESPIN_O_H2,
    .plot_outputs = coning_despin_plot_outputs,
};
