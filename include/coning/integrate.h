/* coning/integrate.h -- ODE integration: dop853 (coning/dop853.h) or GSL
 * odeiv2's methods.
 *
 * Adaptive stepping to t_end with the output sampled every dt_out without
 * constraining the step: a sample falling inside an accepted step comes
 * from dop853's continuous extension (3 evaluations per step with
 * samples), or for GSL's explicit Runge-Kutta methods from one extra step
 * of the same method from the step's start; implicit and multistep
 * methods step to the sample times. Events the model declares
 * (next_event) are stepped to exactly. The integrator and the model's
 * workspace are allocated once and reused across runs (cone sweeps).
 *
 * Thread safety: one coning_integ per thread (it owns the model's workspace
 * and the stepper); any number of integrators may share one const
 * parameter struct. */
#ifndef CONING_INTEGRATE_H
#define CONING_INTEGRATE_H

#include <stddef.h>
#include "coning/err.h"
#include "coning/model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The integration methods: the one list (name, stiff, explicit
 * Runge-Kutta), from which integrate.c builds its table and
 * CONING_INTEG_CHOICES the "auto|dop853|rk8pd|..." choices of deck tables.
 * The first, auto, is the default: the model's integ_method, else dop853
 * (ours, coning/dop853.h); the rest are GSL odeiv2's
 * (gsl_odeiv2_step_<name>). */
/* clang-format off */
#define CONING_INTEG_GSL_METHODS(NEXT)                                         \
  NEXT(rk8pd, 0, 1)                                                            \
  NEXT(rkf45, 0, 1)                                                            \
  NEXT(rkck, 0, 1)                                                             \
  NEXT(rk4, 0, 1)                                                              \
  NEXT(rk2, 0, 1)                                                              \
  NEXT(msadams, 0, 0)                                                          \
  NEXT(rk4imp, 1, 0)                                                           \
  NEXT(rk2imp, 1, 0)                                                           \
  NEXT(rk1imp, 1, 0)                                                           \
  NEXT(bsimp, 1, 0)                                                            \
  NEXT(msbdf, 1, 0)
/* clang-format on */
#define CONING_INTEG_NEXT_(name, stiff, rk) "|" #name
#define CONING_INTEG_CHOICES                                                   \
  "auto|dop853" CONING_INTEG_GSL_METHODS(CONING_INTEG_NEXT_)

typedef struct {
  const char *method;      /* auto (default: the model's integ_method, else
                              dop853), dop853, or GSL's rk8pd, rkf45, rkck,
                              rk4, rk2, msadams, rk4imp, rk2imp, rk1imp,
                              bsimp, msbdf (stiff) */
  double rtol, atol;       /* GSL standard control on y */
  double h0;               /* first step, s (0: auto) */
  double hmax;             /* largest step, s (0 or inf: none) */
  double hmin;             /* smallest step before "underflow", s (0: auto) */
  double t0, t_end;        /* s */
  double dt_out;           /* sample interval, s (0: every step) */
  unsigned long max_steps; /* 0: unlimited */
} coning_integ_opts;

/* Largest (t_end - t0) / h_max accepted: 1e12 steps is days of work for
 * the cheapest model; beyond it h_max is a typo, not a choice. */
#define CONING_INTEG_MAX_STEPS 1e12

/* Defaults: auto, rtol 1e-10, atol 1e-12, t0 0, t_end 0, dt_out 0. */
void coning_integ_opts_default(coning_integ_opts *o);

typedef struct {
  unsigned long steps;    /* accepted steps */
  unsigned long rejected; /* failed trial steps */
  unsigned long nfev;     /* right-hand-side evaluations */
  unsigned long njev;     /* Jacobian evaluations */
  unsigned long nsamples; /* samples delivered */
  unsigned long nevents;  /* model events applied */
  double t;               /* time reached */
  double h;               /* last step size */
  double wall_s;          /* wall time of the run */
  const char *method;     /* the method used (auto resolved) */
} coning_integ_stats;

/* Called at t0 and every dt_out (and at t_end). Non-zero return stops the
 * run early with that status passed back (not an error when positive:
 * CONING_STOP). */
typedef int (*coning_sample_fn)(double t, const double y[], size_t dim,
                                void *ctx);
enum { CONING_STOP = 1 };

typedef struct coning_integ coning_integ;

/* An integrator for model m with derived parameters p (borrowed: p must
 * stay valid and unchanged while w is used). It owns the model's workspace
 * for its runs (m->ws_alloc), reset at t0 of every run. */
coning_integ *coning_integ_alloc(const coning_model *m, const void *p,
                                 const coning_integ_opts *o, coning_err *err);
void coning_integ_free(coning_integ *w);
/* Run on other (derived) parameters from now on -- or the same struct after
 * changing and re-deriving it: the workspace is rebuilt from p. On failure
 * w keeps its old parameters and workspace. */
int coning_integ_set_params(coning_integ *w, const void *p, coning_err *err);
/* The model workspace of the runs (NULL for a model with none): a sample
 * callback passes it to m->output with the state it is given. */
void *coning_integ_ws(const coning_integ *w);

/* Integrate from y0 (dim values). On success y_end (may be NULL) holds the
 * final state. A numerical failure returns CONING_ENUMERIC with the time and
 * state reached in the message (also left in y_end and stats). */
int coning_integ_run(coning_integ *w, const double y0[], coning_sample_fn cb,
                     void *ctx, double y_end[], coning_integ_stats *st,
                     coning_err *err);

/* Is `name` a method we know? Is it one that needs a Jacobian? */
int coning_integ_method_known(const char *name);
int coning_integ_method_stiff(const char *name);
/* CONING_INTEG_CHOICES, for messages. */
const char *coning_integ_methods(void);
/* Name of method k of CONING_INTEG_CHOICES (the index an enum row of that
 * choices stores), or NULL if out of range. */
const char *coning_integ_method_name(int k);

#ifdef __cplusplus
}
#endif
#endif
