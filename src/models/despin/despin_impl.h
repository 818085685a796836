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
int coning_despin_finite(const double *v, size_t n);
/* The checks of the inertias every despin model makes (001 Eqs. 1, 9, 18):
 * L of Eq. (9) positive definite, A, B, C a triangle, B1 realisable. */
int coning_despin_check_inertias(double A, double B, double C, double B1,
                                 double P, coning_err *err);

#endif
