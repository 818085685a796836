/* coning/dop853.h -- the Dormand-Prince 8(5,3) explicit Runge-Kutta pair
 * with its 7th-order continuous extension (Hairer, Norsett & Wanner, Solving
 * Ordinary Differential Equations I, 2nd ed., Springer 1993, Sect. II.5
 * (Table 5.4 family, "DOP853") and II.6 (dense output)).
 *
 * A stepper object on the pattern of gsl_odeiv2_step + control + evolve in
 * one: coning_dop853_apply takes one accepted step (retrying rejected ones
 * with a smaller step), and the continuous extension then gives the state
 * anywhere inside that step for 3 more right-hand-side evaluations, paid
 * once per step however many samples fall in it. The right-hand side has
 * GSL's signature. No allocation after _alloc; no global state.
 *
 * Thread safety: one stepper per thread; distinct steppers are
 * independent. */
#ifndef CONING_DOP853_H
#define CONING_DOP853_H

#include <stddef.h>
#include "coning/err.h"

#ifdef __cplusplus
extern "C" {
#endif

/* GSL odeiv2's system function: 0 (GSL_SUCCESS) or an error status. */
typedef int (*coning_ode_fn)(double t, const double y[], double dydt[],
                             void *ctx);

/* Error norm over the components of the weighted local error
 * e_i / (atol + rtol max(|y0_i|, |y1_i|)). */
enum {
  CONING_DOP853_NORM_MAX = 0, /* largest component (GSL's control) */
  CONING_DOP853_NORM_RMS = 1  /* root mean square (Hairer's DOP853) */
};

typedef struct {
  double rtol, atol; /* local error tolerances (rtol > 0, atol >= 0) */
  double hmax;       /* largest step, > 0 (0: none) */
  double safe;       /* safety factor on the predicted step (0: 0.9) */
  double fac_min;    /* smallest h_new/h (0: 1/3) */
  double fac_max;    /* largest h_new/h (0: 6) */
  double beta;       /* PI (Lund-stabilised) controller's beta; 0: I only.
                        Set CONING_DOP853_BETA_DEFAULT for the default */
  int norm;          /* CONING_DOP853_NORM_* */
} coning_dop853_opts;

/* The beta the library uses when opts come from coning_dop853_opts_default
 * (chosen by measurement on the example decks: see dop853.c). */
#define CONING_DOP853_BETA_DEFAULT 0.04

/* rtol 1e-10, atol 1e-12, max norm, safe 0.9, fac 1/3..6, beta default. */
void coning_dop853_opts_default(coning_dop853_opts *o);

typedef struct coning_dop853 coning_dop853;

coning_dop853 *coning_dop853_alloc(size_t dim, const coning_dop853_opts *o,
                                   coning_err *err);
void coning_dop853_free(coning_dop853 *s); /* accepts NULL */

/* Forget f(t, y) of the last step and the controller's history: call before
 * a new run and whenever y or the system changed between steps (events). */
void coning_dop853_reset(coning_dop853 *s);

/* One accepted step from (*t, y) towards t1 > *t, never past t1 (landing
 * on it exactly when it is reached). *h is the step to try (0: chosen by
 * Hairer's starting-step algorithm, II.4); on return the step proposed for
 * next time. On success *t and y are advanced and GSL_SUCCESS returned.
 * A right-hand side returning GSL_EBADFUNC stops at once; any other
 * non-zero status rejects the trial step and retries with half of it.
 * GSL_FAILURE: the step fell below round-off of t (underflow). On failure
 * *t and y are those of the last accepted step. */
int coning_dop853_apply(coning_dop853 *s, coning_ode_fn f, void *ctx, double *t,
                        double t1, double *h, double y[]);

/* The continuous extension over the last accepted step [t_old, t_new]:
 * 7th order, C1. The 3 extra stages are computed on the first call after a
 * step (an error status of f is returned); later calls in the same step
 * cost only the polynomial. t outside the step is extrapolated. */
int coning_dop853_dense(coning_dop853 *s, coning_ode_fn f, void *ctx, double t,
                        double y[]);

/* The last accepted step, [t_old, t_new]. */
void coning_dop853_last_step(const coning_dop853 *s, double *t_old,
                             double *t_new);

/* Counters since _alloc: rhs evaluations, accepted and rejected steps. */
void coning_dop853_counts(const coning_dop853 *s, unsigned long *nfev,
                          unsigned long *accepted, unsigned long *rejected);

#ifdef __cplusplus
}
#endif
#endif
