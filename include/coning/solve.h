/* coning/solve.h -- the numerical core of design problems (core,
 * src/core/solve.c): roots of one function in a bracket (GSL Brent), roots
 * of n functions of n unknowns (gsl_multiroot, hybridsj with a
 * finite-difference Jacobian), a minimum within bounds (gsl_multimin,
 * Nelder-Mead on bounded variables) and a central-difference derivative
 * with its step checked against a second one. The `solve` and
 * `sensitivity` analyses (coning/design.h) drive them with deck cases; an
 * analysis or a model with an inverse question of its own (pam_slag's slag
 * rate) calls them directly.
 *
 * Functions are evaluated in batches (coning_solve_batch_fn): npts points
 * at once, which the design layer runs on the sweep engine's threads (the
 * Jacobian's columns, the derivative's four points).
 *
 * Thread safety: reentrant -- state in the caller's arguments; the batch
 * callback must be thread-safe if it evaluates its points in parallel. */
#ifndef CONING_SOLVE_H
#define CONING_SOLVE_H

#include <stddef.h>
#include "coning/err.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- one unknown, bracketed (Brent) -------------------------------------
 * f as GSL takes it (a failure is a non-finite value, its reason kept by
 * the caller in ctx). f(lo) and f(hi), if already known, are given (NAN:
 * evaluate them) so that no point is computed twice. */
typedef struct {
  double lo, hi;   /* bracket: f(lo), f(hi) of opposite signs (or one 0) */
  double flo, fhi; /* known values or NAN */
  double epsabs, epsrel; /* gsl_root_test_interval on the bracket */
  double ftol;           /* also stop when |f(root)| <= ftol (0: never) */
  int max_iter;          /* Brent iterations (0: 100) */
} coning_root1_opts;

typedef struct {
  double root;    /* best estimate (GSL's) */
  double f;       /* f there if evaluated (NAN otherwise) */
  double lo, hi;  /* final bracket */
  int iterations; /* Brent iterations */
  int nevals;     /* evaluations of f made here (not the given ends) */
} coning_root1_result;

/* CONING_OK: converged. CONING_EINPUT: f(lo), f(hi) of one sign (no root in
 * the bracket; both values in the message). CONING_ENUMERIC: f was not
 * finite (the caller's error in ctx is the better message) or no
 * convergence in max_iter (r holds the last bracket). */
int coning_solve_root1(double (*f)(double x, void *ctx), void *ctx,
                       const coning_root1_opts *o, coning_root1_result *r,
                       coning_err *err);

/* ---- batches -------------------------------------------------------------
 * Evaluate npts points x[k*nx .. k*nx+nx-1] into f[k*nf .. k*nf+nf-1].
 * Return CONING_OK, or an error (err filled) that ends the search. */
typedef int (*coning_solve_batch_fn)(void *ctx, size_t npts, const double *x,
                                     double *f, coning_err *err);

/* ---- n equations in n unknowns (gsl_multiroot hybridsj) ----------------
 * Unknowns live in [lo, hi] (points proposed outside are evaluated at the
 * nearest bound, so a root outside shows as a stalled search at a bound).
 * The Jacobian is by forward differences, step h_rel * max(|x|, xscale),
 * its n points evaluated as one batch; the point evaluated last is cached,
 * so the hybrid method's f and df calls at one x cost one evaluation. A
 * batch is therefore a new point alone (f), a new point followed by its n
 * perturbed points (f and J), or the n perturbed points of the point
 * evaluated last (J there): npts 1, n + 1 or n. */
enum {
  CONING_ROOTS_HYBRIDSJ = 0, /* Powell's hybrid, trust region (default) */
  CONING_ROOTS_GNEWTON = 1   /* Newton with a line search on |f|^2 */
};

typedef struct {
  size_t n;
  const double *lo, *hi; /* n bounds */
  const double *ftol;    /* n: converged when |f_i| <= ftol_i for all i
                            (0: no residual test for that i) ... */
  double xtol;           /* ... or when the step |dx_i| <= xtol |x_i|
                            (gsl_multiroot_test_delta) off the bounds */
  double h_rel;          /* forward-difference step (0: 1e-4) ... */
  const double *h_abs;   /* ... or n absolute steps (NULL: h_rel) */
  double xscale;         /* smallest |x| for the step (0: 1) */
  int max_iter;          /* solver iterations (0: 50) */
  int method;            /* CONING_ROOTS_* */
} coning_roots_opts;

typedef struct {
  int iterations, nevals;
  int at_bound; /* the last point was clamped to a bound */
} coning_roots_result;

/* x: n starting values in, the solution out (the last iterate on failure,
 * f then its residuals). CONING_ENUMERIC: no convergence (iterations
 * exhausted, or the solver stalled: GSL's status in the message). */
int coning_solve_roots(coning_solve_batch_fn fn, void *ctx,
                       const coning_roots_opts *o, double *x, double *f,
                       coning_roots_result *r, coning_err *err);

/* ---- a minimum within bounds (gsl_multimin nmsimplex2) ------------------
 * Minimises f[0] over the box [lo, hi] through x = lo + (hi - lo) (1 + sin
 * u)/2 (unconstrained in u, so the simplex never leaves the box). Stops
 * when the simplex size in u is below size_tol (0: 1e-6). */
typedef struct {
  size_t n;
  const double *lo, *hi;
  double size_tol;
  double step;  /* initial simplex step in u (0: 0.3) */
  int max_iter; /* 0: 500 */
} coning_min_opts;

int coning_solve_min(coning_solve_batch_fn fn, void *ctx,
                     const coning_min_opts *o, double *x, double *fbest,
                     int *iterations, coning_err *err);

/* ---- derivative by central differences, step checked -------------------
 * From f(x0 +- h) and f(x0 +- h/2) (four values): D1 = (f(+h) - f(-h))/2h,
 * D2 = (f(+h/2) - f(-h/2))/h and the Richardson value D = (4 D2 - D1)/3;
 * err_est = |D2 - D1| (the error of D1 is about 4/3 of it, that of D far
 * less for a smooth f). */
typedef struct {
  double d, d_h, d_h2; /* Richardson value, step h, step h/2 */
  double err_est;
} coning_deriv;

void coning_deriv_central(double h, double fph, double fmh, double fph2,
                          double fmh2, coning_deriv *d);

#ifdef __cplusplus
}
#endif
#endif
