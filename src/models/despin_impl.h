/* src/models/despin_impl.h -- internals shared by the despin models
 * (despin_exact.c, despin_body.c, despin_first_order.c, despin_normal.c)
 * and the despin analyses. Not installed. */
#ifndef CONING_DESPIN_IMPL_H
#define CONING_DESPIN_IMPL_H

#include <stddef.h>
#include "coning/despin.h"

/* The parameter, derived-quantity and output tables every despin model
 * shares (defined in despin_exact.c). */
#define CONING_DESPIN_NPARAM   29
#define CONING_DESPIN_NDERIVED 9
extern const coning_param coning_despin_param_tab[CONING_DESPIN_NPARAM];
extern const size_t coning_despin_nparam;
extern const coning_quantity coning_despin_derived_tab[CONING_DESPIN_NDERIVED];
extern const size_t coning_despin_nderived;
extern const int coning_despin_plot_outputs[];

/* Output columns of coning_despin_out_tab, in order. */
enum {
  CONING_DESPIN_O_THETA = 0,
  CONING_DESPIN_O_OMEGA1,
  CONING_DESPIN_O_OMEGA,
  CONING_DESPIN_O_PALPHA,
  CONING_DESPIN_O_H1,
  CONING_DESPIN_O_H2,
  CONING_DESPIN_O_H3,
  CONING_DESPIN_O_HMAG,
  CONING_DESPIN_O_ENERGY,
  CONING_DESPIN_O_OMEGA2,
  CONING_DESPIN_O_OMEGA3,
  CONING_DESPIN_O_PHI,
  CONING_DESPIN_O_PSI,
  CONING_DESPIN_O_ALPHA,
  CONING_DESPIN_O_PA,
  CONING_DESPIN_O_Y1,
  CONING_DESPIN_O_YDOT,
  CONING_DESPIN_O_TALPHA,
  CONING_DESPIN_O_PLAT,
  CONING_DESPIN_NOUT
};
extern const coning_quantity coning_despin_out_tab[CONING_DESPIN_NOUT];
extern const size_t coning_despin_nout;

/* omega = L^-1 (H - h) with the GSL status (non-zero: L not SPD). */
int coning_despin_omega_chk(const coning_despin_params *p, const double y[],
                            double w[3]);
/* psi-dot of the 1-2-1 set from an exact state and its omega. */
double coning_despin_psidot(const coning_despin_params *p, const double y[],
                            const double w[3]);
/* All outputs (exact formulas) from an exact state. */
void coning_despin_output_exact(const coning_despin_params *p,
                                const coning_despin_sw *sw, double t,
                                const double y[], double out[]);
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
