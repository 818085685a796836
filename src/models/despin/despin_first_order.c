/* despin_first_order.c: the seed 001 despin spacecraft through first order
 * in epsilon = P/B1, Eqs. (19)-(21): L^-1 replaced by diag(1/A, 1/B, 1/C)
 * (Eq. 18; P enters L only as P^2/B1, second order), omega by Eqs.
 * (19a)-(19c), H-dot by Eqs. (20a)-(20c), alpha-dot and P_alpha-dot by Eqs.
 * (21a)-(21b). The precession angle psi is carried as in despin_exact.
 * Reading adopted: Eq. (19c) "omega3 = H3 C - ..." is read H3/C (the only
 * dimensionally consistent form, and the one that yields Eqs. 20a, 20b).
 * Error against despin_exact: O(eps^2) (tests/despin_models_test.c). */
#include <math.h>
#include <stddef.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>
#include "coning/despin.h"
#include "despin_impl.h"

static int rhs(double t, const double y[], double dydt[], const void *vp,
               void *ws)
{
  const coning_despin_params *p = vp;
  const double A = p->A, B = p->B, C = p->C, e = p->eps;
  const double H1 = y[0], H2 = y[1], H3 = y[2];
  const double al = y[CONING_DESPIN_ALPHA], s = sin(al), c = cos(al);
  const double Pa = y[CONING_DESPIN_PALPHA];
  /* Eq. (19) */
  const double w[3] = {(H1 - Pa) / A, H2 / B + e * (Pa / B) * s,
                       H3 / C - e * (Pa / C) * c};
  /* Eq. (20a)-(20c) */
  dydt[0] = ((B - C) / (B * C)) * H2 * H3 -
            e * Pa * (C * H3 * s + B * H2 * c) / (B * C);
  dydt[1] = ((C - A) / (A * C)) * H1 * H3 - H3 * Pa / A + e * H1 * (Pa / C) * c;
  dydt[2] = ((A - B) / (A * B)) * H1 * H2 + H2 * Pa / A + e * H1 * (Pa / B) * s;
  /* Eq. (21a)-(21b) */
  dydt[CONING_DESPIN_ALPHA] = (1.0 / p->B1 + 1.0 / A) * Pa - H1 / A +
                              e * (C * H2 * s - B * H3 * c) / (B * C);
  dydt[CONING_DESPIN_PALPHA] = -e * Pa * (C * H2 * c + B * H3 * s) / (B * C) +
                               coning_despin_torque(p, ws, t);
  dydt[CONING_DESPIN_PSI] = coning_despin_psidot(p, y, w);
  return coning_rhs_status(dydt, CONING_DESPIN_NSTATE);
}

const coning_model coning_model_despin_first_order = {
    .name = "despin_first_order",
    .cite = "001 Eqs. (18)-(21)",
    .doc = "despin spacecraft, equations through first order in eps = P/B1",
    CONING_DESPIN_MODEL_COMMON,
    .outputs = coning_despin_out_tab,
    .noutputs = CONING_DESPIN_NOUT,
    .nstate = CONING_DESPIN_NSTATE,
    .init = coning_despin_init_hook,
    .rhs = rhs,
    /* outputs by the exact relations (Eqs. 7, 8, 17) at the state, so that
     * they compare directly with despin_exact's */
    .output = coning_despin_output_hook,
    .state_name = coning_despin_state_name,
    .apply_event = coning_despin_apply_event,
    .cone_output = CONING_DESPIN_O_THETA,
    .phase_output = CONING_DESPIN_O_H2,
    .plot_outputs = coning_despin_plot_outputs,
};
