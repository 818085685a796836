/* src/models/despin/despin_impl.h -- internals the despin family shares
 * (despin.c defines them for despin_exact.c, despin_body.c,
 * despin_first_order.c, despin_normal.c, despin_averaged.c). Private to
 * src/models/despin/ (and white-box tests); analyses use
 * include/coning/despin.h. Not installed. */
#ifndef CONING_DESPIN_IMPL_H
#define CONING_DESPIN_IMPL_H

#include <stddef.h>
#include "coning/despin.h"

/* The parameter, derived-quantity and output tables every despin model
 * shares (defined in despin.c). */
#define CONING_DESPIN_NPARAM   29
#define CONING_DESPIN_NDERIVED 9
extern const coning_param coning_despin_param_tab[CONING_DESPIN_NPARAM];
extern const size_t coning_despin_nparam;
extern const coning_quantity coning_despin_derived_tab[CONING_DESPIN_NDERIVED];
extern const size_t coning_despin_nderived;
extern const int coning_despin_plot_outputs[];
/* Output columns of despin_exact and despin_first_order (the
 * CONING_DESPIN_O_* enum of despin.h). */
extern const coning_quantity coning_despin_out_tab[CONING_DESPIN_NOUT];
extern const size_t coning_despin_nout;

/* omega = L^-1 (H - h) with the GSL status (non-zero: L not SPD). */
int coning_despin_omega_chk(const coning_despin_params *p, const double y[],
                            double w[3]);
/* psi-dot of the 1-2-1 set from an exact state and its omega. */
double coning_despin_psidot(const coning_despin_params *p, const double y[],
                            const double w[3]);
/* Torque-law discontinuities (the models' next_event). */
double coning_despin_next_event(const void *p, const void *ws, double t);
/* The models' workspace hooks: a coning_despin_sw. */
void *coning_despin_ws_alloc(const void *p, coning_err *err);
void coning_despin_ws_free(void *ws);
void coning_despin_ws_reset(const void *p, void *ws, double t0);
/* The hooks the despin models share (coning_model members): derive (no
 * files), and for the H-variable models (exact, first order) the initial
 * state, the exact outputs, the state names and the torque-law switch. */
int coning_despin_derive_hook(void *p, const coning_derive_ctx *ctx,
                              coning_err *err);
int coning_despin_init_hook(const void *p, double y0[], coning_err *err);
void coning_despin_output_hook(double t, const double y[], const void *p,
                               void *ws, double out[]);
const char *coning_despin_state_name(const void *p, size_t i);
int coning_despin_apply_event(const void *p, void *ws, double t, double y[],
                              coning_err *err);
/* The descriptor members every despin model but the averaged one shares:
 * the parameter and derived tables, the switching law's workspace and
 * events, derive. */
#define CONING_DESPIN_MODEL_COMMON                                             \
  .params = coning_despin_param_tab, .nparams = CONING_DESPIN_NPARAM,          \
  .derived = coning_despin_derived_tab, .nderived = CONING_DESPIN_NDERIVED,    \
  .params_size = sizeof(coning_despin_params),                                 \
  .derive = coning_despin_derive_hook, .ws_alloc = coning_despin_ws_alloc,     \
  .ws_free = coning_despin_ws_free, .reset = coning_despin_ws_reset,           \
  .next_event = coning_despin_next_event
/* The checks of the inertias every despin model makes (001 Eqs. 1, 9, 18):
 * L of Eq. (9) positive definite, A, B, C a triangle, B1 realisable. */
int coning_despin_check_inertias(double A, double B, double C, double B1,
                                 double P, coning_err *err);

#endif
