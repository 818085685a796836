/* despin_normal.c: the normal-form equations (26a)-(26d) of seed 001 in
 * a = sin(theta), phi, p_alpha = P_alpha/H, alpha, with tau = (H/A) t,
 * eps = P/B1, mu = (B - C)/B, Lambda_phi and Lambda_alpha as printed under
 * Eqs. (26b) and (26d). They are Eqs. (20b), (20c), (21a), (21b) rewritten
 * through H2 = H a sin(phi), H3 = H a cos(phi), H1 = H sqrt(1 - a^2)
 * (Eqs. 24-25): no further approximation, so this model must agree with
 * despin_first_order to integration tolerance (tested), and with
 * despin_exact to O(eps^2).
 *
 * Integrated in t (seconds), d/dt = (H/A) d/dtau, like every model here.
 *
 * Reading adopted: the OCR prints Eq. (26a) as
 *   a' = + mu [A/(2C)] a sqrt(1 - a^2) sin(2 phi) + ...
 * Rewriting Eqs. (20b)-(20c) gives a a' = (A/H^2)(H2 H2-dot + H3 H3-dot)/H
 * with H2 H2-dot + H3 H3-dot = (1/B - 1/C) H1 H2 H3 + O(eps), and
 * 1/B - 1/C = -mu/C, so the term is -mu [A/(2C)] a sqrt(1-a^2) sin(2 phi);
 * the minus sign is used (the printed + would not conserve |H|-consistent
 * energy: the despin_first_order cross-check fails with it). All other
 * terms of Eqs. (26a)-(26d) were re-derived and agree with the print. */
#include <math.h>
#include <stddef.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>
#include "coning/despin.h"
#include "despin_impl.h"

enum { NA = CONING_DESPIN_N_A, NPHI = CONING_DESPIN_N_PHI };
enum { NP = CONING_DESPIN_N_P, NAL = CONING_DESPIN_N_ALPHA };

static int init(const void *vp, double y0[], coning_err *err)
{
  double y[CONING_DESPIN_NSTATE];
  int rc = coning_despin_initial(vp, y, err);
  if (rc) return rc;
  if (!(hypot(y[1], y[2]) > 0.0))
    return coning_errk(err, CONING_EINPUT, "initial.theta0",
                       "the normal form (001 Eq. 26b) is "
                       "singular at theta = 0; give theta0 > 0");
  coning_despin_to_normal(vp, y, y0);
  return CONING_OK;
}

static int rhs(double t, const double y[], double dydt[], const void *vp,
               void *ws)
{
  const coning_despin_params *p = vp;
  const double A = p->A, e = p->eps, mu = p->mu, k = A / (2.0 * p->C);
  const double a = y[NA], ph = y[NPHI], pa = y[NP], al = y[NAL];
  if (!(a > 0.0 && a < 1.0)) return GSL_EBADFUNC;
  const double c = sqrt(1.0 - a * a);
  const double sp = sin(ph + al), cp = cos(ph + al);
  const double sm = sin(ph - al), cm = cos(ph - al);
  const double Lphi = coning_despin_Lambda_phi(A, p->B, p->C, c, pa);
  const double Lal = coning_despin_Lambda_alpha(A, p->B1, c, pa);
  const double sc = p->H / A; /* d/dt = (H/A) d/dtau */
  /* Eq. (26a), sign of the first term re-derived (header comment) */
  dydt[NA] = sc * (-mu * k * a * c * sin(2.0 * ph) +
                   e * (2.0 - mu) * k * pa * c * sp + e * mu * k * pa * c * sm);
  /* Eq. (26b) */
  dydt[NPHI] = sc * (-Lphi - mu * k * c * cos(2.0 * ph) +
                     e * (2.0 - mu) * k * (pa / a) * c * cp +
                     e * mu * k * (pa / a) * c * cm);
  /* Eq. (26c): A T/H^2 in tau is T/H in t */
  dydt[NP] =
      sc * (-e * (2.0 - mu) * k * pa * a * sp + e * mu * k * pa * a * sm) +
      coning_despin_torque(p, ws, t) / p->H;
  /* Eq. (26d) */
  dydt[NAL] = sc * (-Lal - e * (2.0 - mu) * k * a * cp - e * mu * k * a * cm);
  return coning_rhs_status(dydt, CONING_DESPIN_N_NSTATE);
}

static const coning_quantity normal_out[] = {
    CONING_OUTPUT_DISP("theta", "rad", "deg", 180.0 / M_PI,
                       "coning angle asin(a)"),
    CONING_OUTPUT("a", "1", "a = sin(theta)"),
    CONING_OUTPUT_DISP("phi", "rad", "deg", 180.0 / M_PI, "Euler angle phi"),
    CONING_OUTPUT("p_alpha", "1", "p_alpha = P_alpha/H"),
    CONING_OUTPUT_DISP("alpha", "rad", "deg", 180.0 / M_PI,
                       "platform angle alpha"),
    CONING_OUTPUT_DISP("y1", "rad", "deg", 180.0 / M_PI,
                       "phi - alpha, wrapped"),
    CONING_OUTPUT("tau", "1", "tau = (H/A) t"),
    CONING_OUTPUT("Lambda_phi", "1", "Lambda_phi (Eq. 26b)"),
    CONING_OUTPUT("Lambda_alpha", "1", "Lambda_alpha (Eq. 26d)"),
    CONING_OUTPUT("omega1", "rad/s", "omega1 = (H1 - P_alpha)/A (Eq. 19a)"),
    CONING_OUTPUT_DISP("T_alpha", "N m", "ft lbf", 1.0 / CONING_FT_LBF,
                       "motor torque"),
};

static void output(double t, const double y[], const void *vp, void *ws,
                   double out[])
{
  const coning_despin_params *p = vp;
  const double a = y[NA], c = sqrt(fmax(0.0, 1.0 - a * a));
  out[0] = asin(fmin(1.0, a));
  out[1] = a;
  out[2] = y[NPHI];
  out[3] = y[NP];
  out[4] = y[NAL];
  out[5] = remainder(y[NPHI] - y[NAL], 2.0 * M_PI);
  out[6] = p->H / p->A * t;
  out[7] = coning_despin_Lambda_phi(p->A, p->B, p->C, c, y[NP]);
  out[8] = coning_despin_Lambda_alpha(p->A, p->B1, c, y[NP]);
  out[9] = p->H * (c - y[NP]) / p->A;
  out[10] = coning_despin_torque(p, ws, t);
}

static const char *state_name(const void *p, size_t i)
{
  static const char *const names[] = {"a", "phi", "p_alpha", "alpha"};
  (void)p;
  return i < CONING_DESPIN_N_NSTATE ? names[i] : NULL;
}

static int apply_event(const void *p, void *ws, double t, double yn[],
                       coning_err *err)
{
  double y[CONING_DESPIN_NSTATE];
  (void)err;
  coning_despin_from_normal(p, yn, y);
  coning_despin_switch(p, ws, t, y);
  return CONING_OK;
}

static const int plot_out[] = {0, 3, 5, 9, -1};

const coning_model coning_model_despin_normal = {
    .name = "despin_normal",
    .cite = "001 Eq. (26)",
    .doc = "despin spacecraft, normal form in a = sin(theta), phi, p_alpha, "
           "alpha (first order in eps)",
    CONING_DESPIN_MODEL_COMMON,
    .outputs = normal_out,
    .noutputs = CONING_COUNT(normal_out),
    .nstate = CONING_DESPIN_N_NSTATE,
    .init = init,
    .rhs = rhs,
    .output = output,
    .state_name = state_name,
    .apply_event = apply_event,
    .cone_output = 0,
    .phase_output = -1,
    .plot_outputs = plot_out,
};
