/* despin.c: what the despin family (seed 001) shares: the parameter,
 * derived-quantity and output tables every despin model lists, the closed
 * forms of include/coning/despin.h, the torque law and its switch (the
 * models' next_event, apply_event and workspace hooks), the exact-state
 * helpers and conversions between the state sets, the initial state, and
 * derive. The models are despin_exact.c, despin_body.c,
 * despin_first_order.c, despin_normal.c and despin_averaged.c; their
 * private header is despin_impl.h.
 *
 * Derivation checks done for the exact equations (docs/despin.md): with
 * b = (B1, -P s(alpha), P c(alpha)), H = I omega + b Omega and
 * P_alpha = b.omega + B1 Omega (Eq. 6), so L = I - b b^T / B1 and
 * h_alpha = P_alpha b / B1, which reproduces Eqs. (9) and (10); Eq. (16) is
 * the x1 row of the platform's Euler equation (B2 = B3 cancels the
 * transverse terms). */
#include <float.h>
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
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
const coning_param coning_despin_param_tab[] = {
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P_, A, "A", "kg m^2", NAN, 0, INFINITY,
        CONING_F_GT_MIN,
        "A = A1, rotor inertia about the bearing axis x1 (001 Eq. 18)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P_, B, "B", "kg m^2", NAN, 0, INFINITY,
                      CONING_F_GT_MIN,
                      "B = A2 + B3 + D, system inertia about x2 (001 Eq. 18)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P_, C, "C", "kg m^2", NAN, 0, INFINITY,
                      CONING_F_GT_MIN,
                      "C = A3 + B3 + D, system inertia about x3 (001 Eq. 18)"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P_, B1, "B1", "kg m^2", NAN, 0, INFINITY,
        CONING_F_GT_MIN,
        "platform inertia about its symmetry (bearing) axis (001 Eq. 4)"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P_, P, "P", "kg m^2", NAN, -INFINITY, INFINITY, 0,
        "platform product of inertia is -P in the x1 y3 plane (001 Eq. 4)"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P_, B2, "B2", "kg m^2", NAN, 0, INFINITY,
        CONING_F_DERIVED_OK,
        "optional platform transverse inertia B2 = B3 (checks realisability)"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P_, D, "D", "kg m^2", 0.0, 0, INFINITY, 0,
        "mass-offset inertia r^2 mA mB/(mA+mB) (001 Eq. 1; with B2)"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P_, H, "H", "kg m^2/s", NAN, 0, INFINITY,
        CONING_F_GT_MIN,
        "magnitude of the system angular momentum |H| (001 Eq. 23)"),
    CONING_PARAM_ENUM(CONING_SEC_PARAM, P_, torque, "torque",
                      "none|constant|table|escape", 0,
                      "despin motor torque law T_alpha(t) (001 Eq. 16)"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P_, T_alpha, "T_alpha", "N m", 0.0, -INFINITY,
        INFINITY, 0,
        "motor torque level, rotor on platform about x1 (< 0 despins)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P_, t_on, "t_on", "s", 0.0, 0, INFINITY,
                      0, "constant/escape law: torque switched on"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P_, t_off, "t_off", "s", INFINITY, 0,
                      INFINITY, 0,
                      "constant/escape law: torque switched off (inf: never)"),
    CONING_PARAM_VEC(CONING_SEC_PARAM, P_, tab_t, ntab_t, "table_t", "s", 0,
                     INFINITY, 0, "table law: times t_i, ascending"),
    CONING_PARAM_VEC(CONING_SEC_PARAM, P_, tab_T, ntab_T, "table_T", "N m",
                     -INFINITY, INFINITY, 0, "table law: torques T_i"),
    CONING_PARAM_BOOL(
        CONING_SEC_PARAM, P_, tab_linear, "table_linear", 0,
        "table law: interpolate linearly (false: hold T_i until t_i+1)"),
    CONING_PARAM_ENUM(
        CONING_SEC_PARAM, P_, sw_fn, "switch_fn",
        "ydot|ydot_neg|cone|y1rate|ydot_avg", 0,
        "escape law: on while dy1/dtau > 0 (Eq. 32c at the state), < 0, theta "
        "< its mean, measured d(phi - alpha)/dtau > 0 (low-passed), or Eq. "
        "(32c) > 0 at the averaged state (Eq. 33 inverted)"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P_, sw_dt, "switch_dt", "s", 0.05, 0, INFINITY,
        CONING_F_GT_MIN,
        "escape law: sample interval of the switching function (hold)"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P_, sw_t0, "switch_t0", "s", 0.0, 0, INFINITY, 0,
        "escape law: switching active from this time (constant before)"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P_, sw_rev, "switch_reverse", "s", 0.0, 0, INFINITY,
        0, "escape law: reversed torque for this long after switch_t0"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P_, sw_tau, "switch_tau", "s", 2.0, 0, INFINITY,
        CONING_F_GT_MIN,
        "escape law: low-pass time constant of the switching signal"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P_, sw_tau_mean, "switch_tau_mean", "s", 25.0, 0,
        INFINITY, CONING_F_GT_MIN,
        "escape law (cone): slow-mean time constant, ~ the long period"),
    CONING_PARAM_BOOL(
        CONING_SEC_PARAM, P_, sw_stop, "switch_stop", 0,
        "constant/escape law: torque off for good once the low-passed "
        "(switch_tau, two stages) P_alpha reaches 0 (platform despun)"),
    CONING_PARAM_ENUM(
        CONING_SEC_INITIAL, P_, start, "start", "spun_up|angles", 0,
        "spun_up: Omega = 0 about the major axis; angles: theta0 phi0 ..."),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, P_, theta0, "theta0", "rad", 0.0, 0,
                      M_PI / 2, 0, "initial coning angle theta (Fig. 2)"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, P_, phi0, "phi0", "rad", 0.0,
                      -INFINITY, INFINITY, 0,
                      "initial rotor angle phi (Fig. 2)"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, P_, psi0, "psi0", "rad", 0.0,
                      -INFINITY, INFINITY, 0, "initial precession angle psi"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, P_, alpha0, "alpha0", "rad", 0.0,
                      -INFINITY, INFINITY, 0,
                      "initial platform angle alpha relative to the rotor"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, P_, Omega0, "Omega0", "rad/s", 0.0,
                      -INFINITY, INFINITY, 0,
                      "initial relative rate Omega = alpha-dot (angles start)"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, P_, P_alpha0, "P_alpha0", "kg m^2/s",
                      NAN, -INFINITY, INFINITY, CONING_F_DERIVED_OK,
                      "initial P_alpha (overrides Omega0; angles start)"),
};
_Static_assert(
    CONING_COUNT(coning_despin_param_tab) == CONING_DESPIN_NPARAM,
    "coning_despin_param_tab: one row per entry of CONING_DESPIN_NPARAM");
const size_t coning_despin_nparam = CONING_COUNT(coning_despin_param_tab);

const coning_quantity coning_despin_derived_tab[] = {
    CONING_DERIVED(P_, eps, "eps", "1", "epsilon = P/B1 (001 Sec. IV)"),
    CONING_DERIVED(P_, mu, "mu", "1", "mu = (B - C)/B (001 Eq. 26)"),
    CONING_DERIVED(P_, gamma, "gamma", "1",
                   "resonance line omega1r = -gamma Omega_r (001 Eq. 30)"),
    CONING_DERIVED_DISP(P_, A_free, "A_free", "kg m^2", "slug ft^2",
                        1.0 / CONING_SLUG_FT2,
                        "4BC/(B+C): no resonance in despin if A > this"),
    CONING_DERIVED(P_, omega1_spun, "omega1_spun", "rad/s",
                   "omega1 of the spun-up state, H/(A+B1) at theta = 0"),
    CONING_DERIVED(P_, omega1_despun, "omega1_despun", "rad/s",
                   "omega1 of the despun state, H/A at theta = 0"),
    CONING_DERIVED(P_, Omega_r, "Omega_r", "rad/s",
                   "resonance Omega on the theta = 0 despin path (Eqs. 28-29)"),
    CONING_DERIVED(P_, omega1_r, "omega1_r", "rad/s",
                   "resonance omega1 on the theta = 0 despin path (Eq. 29)"),
    CONING_DERIVED_DISP(
        P_, T_avoid_unit, "T_avoid_unit", "N m", "ft lbf", 1.0 / CONING_FT_LBF,
        "|eps mu| H^2/(2C): Eq. (45) torque per unit x1max x2max"),
};
_Static_assert(
    CONING_COUNT(coning_despin_derived_tab) == CONING_DESPIN_NDERIVED,
    "coning_despin_derived_tab: one row per entry of CONING_DESPIN_NDERIVED");
const size_t coning_despin_nderived = CONING_COUNT(coning_despin_derived_tab);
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
double coning_despin_torque(const coning_despin_params *p,
                            const coning_despin_sw *sw, double t)
{
  const int on = sw ? sw->on : 1, done = sw ? sw->done : 0;
  switch (p->torque) {
  case CONING_DESPIN_T_CONSTANT:
    return (t >= p->t_on && t < p->t_off && !done) ? p->T_alpha : 0.0;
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
    return on && !done ? p->T_alpha : 0.0;
  default:
    return 0.0;
  }
}

double coning_despin_next_event(const void *vp, const void *ws, double t)
{
  const coning_despin_params *p = vp;
  (void)ws; /* the sample times are fixed */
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

void coning_despin_switch(const coning_despin_params *p, coning_despin_sw *sw,
                          double t, const double y[])
{
  if (p->torque == CONING_DESPIN_T_CONSTANT && p->sw_stop) {
    /* constant law with switch_stop: only the despun latch */
    const double k =
        sw->started ? 1.0 - exp(-(t - sw->t_last) / p->sw_tau) : 1.0;
    const double Pa = y[CONING_DESPIN_PALPHA];
    sw->p1 += k * (Pa - sw->p1);
    sw->p2 += sw->started ? k * (sw->p1 - sw->p2) : Pa - sw->p2;
    sw->started = 1;
    sw->t_last = t;
    if (t >= p->t_on && sw->p2 * (p->T_alpha < 0 ? 1.0 : -1.0) <= 0.0)
      sw->done = 1;
    return;
  }
  if (p->torque != CONING_DESPIN_T_ESCAPE || t < p->sw_t0 - 1e-9 * p->sw_dt)
    return;
  /* first-order low-pass filters, advanced by the elapsed sample time */
  double sig =
      p->sw_fn == CONING_DESPIN_SW_CONE       ? coning_despin_theta(y)
      : p->sw_fn == CONING_DESPIN_SW_Y1RATE   ? coning_despin_y1rate(p, y)
      : p->sw_fn == CONING_DESPIN_SW_YDOT_AVG ? coning_despin_ydot_avg(p, y)
                                              : coning_despin_ydot(p, y);
  /* theta = 0 (phi undefined) or (33) not invertible: hold the filter */
  if (!isfinite(sig)) sig = sw->started ? sw->g : 0.0;
  const double Pa = y[CONING_DESPIN_PALPHA];
  if (!sw->started) {
    sw->p1 = sw->p2 = Pa;
    sw->f = sw->g = sig;
    sw->m = sig;
    sw->started = 1;
  } else {
    const double dt = t - sw->t_last, k = 1.0 - exp(-dt / p->sw_tau);
    sw->p1 += k * (Pa - sw->p1);
    sw->p2 += k * (sw->p1 - sw->p2);
    if (p->sw_fn == CONING_DESPIN_SW_Y1RATE) {
      /* two first-order stages: the fast-mode ripple of the measured rate
       * (amplitude ~ eps b5 (Lambda_phi + Lambda_alpha), Eq. 33c-d) is ~10
       * times its slow part at eps = 0.4; one stage leaves too much */
      sw->g += k * (sig - sw->g);
      sw->f += k * (sw->g - sw->f);
    } else {
      sw->f += k * (sig - sw->f);
      sw->g = sw->f;
    }
    sw->m += (1.0 - exp(-dt / p->sw_tau_mean)) * (sw->f - sw->m);
  }
  sw->t_last = t;
  /* despun: the x1 momentum of the platform (Eq. 6), ripple filtered, has
   * reached zero (T_alpha < 0 drives it down) */
  if (p->sw_stop && t >= p->sw_t0 + p->sw_rev &&
      sw->p2 * (p->T_alpha < 0 ? 1.0 : -1.0) <= 0.0)
    sw->done = 1;
  switch (p->sw_fn) {
  case CONING_DESPIN_SW_YDOT:
  case CONING_DESPIN_SW_Y1RATE:
  case CONING_DESPIN_SW_YDOT_AVG:
    sw->on = sw->f > 0.0;
    break;
  case CONING_DESPIN_SW_YDOT_NEG:
    sw->on = sw->f < 0.0;
    break;
  default:
    sw->on = sw->f < sw->m;
  }
}

void coning_despin_sw_reset(coning_despin_sw *sw)
{
  memset(sw, 0, sizeof *sw);
  sw->on = 1;
}

void *coning_despin_ws_alloc(const void *p, coning_err *err)
{
  (void)p;
  coning_despin_sw *sw = malloc(sizeof *sw);
  if (!sw) {
    coning_errf(err, CONING_ENOMEM, "despin: out of memory");
    return NULL;
  }
  coning_despin_sw_reset(sw);
  return sw;
}

void coning_despin_ws_free(void *ws)
{
  free(ws);
}

void coning_despin_ws_reset(const void *p, void *ws, double t0)
{
  (void)p, (void)t0;
  coning_despin_sw_reset(ws);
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
int coning_despin_check_inertias(double A, double B, double C, double B1,
                                 double P, coning_err *err)
{
  const double k = P * P / B1, tmin = fmin(B, C);
  if (!(k < tmin))
    return coning_errk(err, CONING_EINPUT, "parameters.P",
                       "P^2/B1 = %g kg m^2 must be below min(B, C) = %g "
                       "kg m^2 (L of Eq. 9 must stay positive definite)",
                       k, tmin);
  if (!(A < B + C && B < A + C && C < A + B))
    return coning_errk(err, CONING_EINPUT, "parameters.A",
                       "A, B, C = %g, %g, %g kg m^2 violate the triangle "
                       "inequality",
                       A, B, C);
  /* the platform's triangle inequality B1 <= B2 + B3 = 2 B3, with B3 <
   * min(B, C) (Eq. 18: B = A2 + B3 + D, A2 > 0), and the rotor's A1 < A2 +
   * A3 = B + C - 2 (B3 + D) <= B + C - B1: necessary even when B2 and D
   * are not given */
  if (!(B1 < 2.0 * tmin && A + B1 < B + C))
    return coning_errk(err, CONING_EINPUT, "parameters.B1",
                       "B1 = %g kg m^2 is not physical with A, B, C = %g, %g, "
                       "%g kg m^2: the bodies exist only if B1 < 2 min(B, C) "
                       "= %g and A + B1 < B + C = %g kg m^2 (platform B1 <= "
                       "2 B3, rotor A1 < A2 + A3; 001 Eqs. 1, 18)",
                       B1, A, B, C, 2.0 * tmin, B + C);
  return CONING_OK;
}

int coning_despin_derive(coning_despin_params *p, coning_err *err)
{
  if (coning_despin_check_inertias(p->A, p->B, p->C, p->B1, p->P, err))
    return err->code;
  if (isfinite(p->B2)) {
    const double A2 = p->B - p->B2 - p->D, A3 = p->C - p->B2 - p->D;
    if (!(p->P * p->P < p->B1 * p->B2))
      return coning_errk(err, CONING_EINPUT, "parameters.P",
                         "the platform inertia is not positive "
                         "definite: P^2 = %g must be below B1 B2 = %g "
                         "(kg m^2)^2",
                         p->P * p->P, p->B1 * p->B2);
    if (!(p->B1 <= 2.0 * p->B2))
      return coning_errk(err, CONING_EINPUT, "parameters.B1",
                         "the platform's axial inertia B1 = %g "
                         "kg m^2 exceeds B2 + B3 = 2 B2 = %g kg m^2 (triangle "
                         "inequality)",
                         p->B1, 2.0 * p->B2);
    if (!(A2 > 0 && A3 > 0))
      return coning_errk(err, CONING_EINPUT, "parameters.B2",
                         "rotor inertias A2 = B - B2 - D = %g, "
                         "A3 = C - B2 - D = %g kg m^2 must be positive",
                         A2, A3);
    if (!(p->A < A2 + A3 && A2 < p->A + A3 && A3 < p->A + A2))
      return coning_errk(err, CONING_EINPUT, "parameters.A",
                         "rotor inertias A1 = %g, A2 = %g, "
                         "A3 = %g kg m^2 violate the triangle inequality "
                         "(001 Sec. IV, Fig. 4)",
                         p->A, A2, A3);
  }
  if (p->torque == CONING_DESPIN_T_TABLE) {
    if (p->ntab_t == 0 || p->ntab_t != p->ntab_T)
      return coning_errk(err, CONING_EINPUT, "parameters.table_T",
                         "torque table needs table_t and "
                         "table_T of equal, non-zero length (got %zu and %zu)",
                         p->ntab_t, p->ntab_T);
    for (size_t i = 1; i < p->ntab_t; i++)
      if (!(p->tab_t[i] > p->tab_t[i - 1]))
        return coning_errk(err, CONING_EINPUT, "parameters.table_t",
                           "times must increase "
                           "(entry %zu: %g s after %g s)",
                           i, p->tab_t[i], p->tab_t[i - 1]);
  }
  if (!(p->t_off >= p->t_on))
    return coning_errk(err, CONING_EINPUT, "parameters.t_off",
                       "%g s is before t_on = %g s", p->t_off, p->t_on);
  if (p->start == CONING_DESPIN_START_ANGLES && isfinite(p->P_alpha0) &&
      !(fabs(p->P_alpha0) < p->H))
    return coning_errk(err, CONING_EINPUT, "initial.P_alpha0",
                       "|P_alpha0| = %g must be below |H| = "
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

/* Output columns shared by the H-variable models (exact, first order). */
const coning_quantity coning_despin_out_tab[] = {
    CONING_OUTPUT_DISP("theta", "rad", "deg", 180.0 / M_PI,
                       "coning angle theta (Eq. 25)"),
    CONING_OUTPUT("omega1", "rad/s", "rotor rate omega1 about x1"),
    CONING_OUTPUT("Omega", "rad/s", "platform relative rate alpha-dot"),
    CONING_OUTPUT_DISP("P_alpha", "kg m^2/s", "slug ft^2/s",
                       1.0 / CONING_SLUG_FT2,
                       "conjugate momentum P_alpha (Eq. 6)"),
    CONING_OUTPUT_DISP("H1", "kg m^2/s", "slug ft^2/s", 1.0 / CONING_SLUG_FT2,
                       "H1"),
    CONING_OUTPUT_DISP("H2", "kg m^2/s", "slug ft^2/s", 1.0 / CONING_SLUG_FT2,
                       "H2"),
    CONING_OUTPUT_DISP("H3", "kg m^2/s", "slug ft^2/s", 1.0 / CONING_SLUG_FT2,
                       "H3"),
    CONING_OUTPUT_DISP("Hmag", "kg m^2/s", "slug ft^2/s", 1.0 / CONING_SLUG_FT2,
                       "|H|"),
    CONING_OUTPUT_DISP("energy", "J", "ft lbf", 1.0 / CONING_FT_LBF,
                       "rotational kinetic energy (Eq. 17)"),
    CONING_OUTPUT("omega2", "rad/s", "omega2"),
    CONING_OUTPUT("omega3", "rad/s", "omega3"),
    CONING_OUTPUT_DISP("phi", "rad", "deg", 180.0 / M_PI,
                       "Euler angle phi (Eq. 25)"),
    CONING_OUTPUT_DISP("psi", "rad", "deg", 180.0 / M_PI,
                       "Euler angle psi (Fig. 2)"),
    CONING_OUTPUT_DISP("alpha", "rad", "deg", 180.0 / M_PI,
                       "platform angle alpha"),
    CONING_OUTPUT("p_alpha", "1", "p_alpha = P_alpha/H"),
    CONING_OUTPUT_DISP("y1", "rad", "deg", 180.0 / M_PI,
                       "phi - alpha, wrapped to (-pi, pi]"),
    CONING_OUTPUT("ydot", "1", "d y1-bar/d tau, Eq. (32c) at the state"),
    CONING_OUTPUT_DISP("T_alpha", "N m", "ft lbf", 1.0 / CONING_FT_LBF,
                       "motor torque"),
    CONING_OUTPUT("plat_rate", "rad/s", "platform inertial spin omega1+Omega"),
};
_Static_assert(
    CONING_COUNT(coning_despin_out_tab) == CONING_DESPIN_NOUT,
    "coning_despin_out_tab: one row per entry of CONING_DESPIN_NOUT");
const size_t coning_despin_nout = CONING_COUNT(coning_despin_out_tab);

void coning_despin_output_exact(const coning_despin_params *p,
                                const coning_despin_sw *sw, double t,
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
  out[CONING_DESPIN_O_TALPHA] = coning_despin_torque(p, sw, t);
  out[CONING_DESPIN_O_PLAT] = w[0] + Om;
}

const int coning_despin_plot_outputs[] = {
    CONING_DESPIN_O_THETA, CONING_DESPIN_O_OMEGA1, CONING_DESPIN_O_OMEGA,
    CONING_DESPIN_O_PALPHA, -1};

/* ---- the hooks the models share ------------------------------------------ */
int coning_despin_derive_hook(void *p, const coning_derive_ctx *ctx,
                              coning_err *err)
{
  (void)ctx; /* reads no files */
  return coning_despin_derive(p, err);
}

int coning_despin_init_hook(const void *p, double y0[], coning_err *err)
{
  return coning_despin_initial(p, y0, err);
}

void coning_despin_output_hook(double t, const double y[], const void *p,
                               void *ws, double out[])
{
  coning_despin_output_exact(p, ws, t, y, out);
}

const char *coning_despin_state_name(const void *p, size_t i)
{
  static const char *const names[] = {"H1",    "H2",      "H3",
                                      "alpha", "P_alpha", "psi"};
  (void)p;
  return i < CONING_DESPIN_NSTATE ? names[i] : NULL;
}

int coning_despin_apply_event(const void *p, void *ws, double t, double y[],
                              coning_err *err)
{
  (void)err;
  coning_despin_switch(p, ws, t, y);
  return CONING_OK;
}
