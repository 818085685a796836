/* despin_exact.c: dual-spin spacecraft with a triaxial rotor and a
 * dynamically unbalanced axisymmetric platform, exact equations of motion in
 * the variables of seed 001 Sec. III: H (rotor-frame system angular
 * momentum), alpha, P_alpha. Inertia Eq. (1), L Eq. (9), h_alpha Eq. (10),
 * omega = L^-1 (H - h_alpha) Eq. (8) with L inverted exactly (GSL Cholesky,
 * not the first-order Eq. 18), H-dot = H x omega Eqs. (11)-(13), alpha-dot
 * Eq. (7), P_alpha-dot Eq. (16), energy Eq. (17). The precession angle psi of
 * the 1-2-1 Euler set about H (Fig. 2) is integrated alongside, so that the
 * full attitude is known; theta and phi follow from H by Eq. (25). The
 * tables, torque law and helpers are the family's (despin.c). */
#include <math.h>
#include <stddef.h>
#include <gsl/gsl_errno.h>
#include "coning/despin.h"
#include "despin_impl.h"

static int rhs(double t, const double y[], double dydt[], const void *vp,
               void *ws)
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
  dydt[CONING_DESPIN_PALPHA] = -p->P * (w[0] + Om) * (w[1] * c + w[2] * s) +
                               coning_despin_torque(p, ws, t);
  dydt[CONING_DESPIN_PSI] = coning_despin_psidot(p, y, w);
  return coning_rhs_status(dydt, CONING_DESPIN_NSTATE);
}

const coning_model coning_model_despin_exact = {
    .name = "despin_exact",
    .cite = "001 Eqs. (1)-(17)",
    .doc = "dual-spin despin, triaxial rotor + unbalanced platform, exact "
           "H/alpha/P_alpha equations with psi",
    CONING_DESPIN_MODEL_COMMON,
    .outputs = coning_despin_out_tab,
    .noutputs = CONING_DESPIN_NOUT,
    .nstate = CONING_DESPIN_NSTATE,
    .init = coning_despin_init_hook,
    .rhs = rhs,
    .output = coning_despin_output_hook,
    .state_name = coning_despin_state_name,
    .apply_event = coning_despin_apply_event,
    .cone_output = CONING_DESPIN_O_THETA,
    .phase_output = CONING_DESPIN_O_H2,
    .plot_outputs = coning_despin_plot_outputs,
};
