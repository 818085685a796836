/* coning/linstab.h -- linear stability about a model's steady motion (the
 * engine of the `linear_stability` analysis, src/analysis/linstab/).
 *
 * For any model with a `steady` hook (coning/model.h): the steady state and
 * its residual, the Jacobian of the reduced right-hand side (the model's
 * analytic one where it has it, else central differences with the step
 * chosen per coordinate and checked against half the step), eigenvalues
 * and left and right eigenvectors (LAPACK dgeev), zero roots identified by
 * eigenvector (right vector in the span of the declared cyclic directions,
 * or left vector in the span of the conserved quantities' gradients),
 * labelled modes, verdict, frequencies and time constants; for a periodic
 * steady motion the monodromy matrix (variational equations integrated
 * with the model's events) and its Floquet multipliers. Beside the
 * nutation eigenvalue, the model's energy-sink estimates with the flags of
 * linear_stability.md 5.4. docs/linear-stability.md.
 *
 * Thread safety: reentrant -- the functions read const parameters and write
 * only the caller's results and workspaces (one per thread). */
#ifndef CONING_LINSTAB_H
#define CONING_LINSTAB_H

#include <stddef.h>
#include "coning/err.h"
#include "coning/model.h"

#ifdef __cplusplus
extern "C" {
#endif

enum {
  CONING_LINSTAB_JAC_AUTO = 0, /* analytic if the model has one */
  CONING_LINSTAB_JAC_ANALYTIC, /* analytic, error if none */
  CONING_LINSTAB_JAC_NUMERICAL /* central differences */
};

enum {
  CONING_LINSTAB_STABLE = 0, /* every non-zero root Re < -tol */
  CONING_LINSTAB_MARGINAL,   /* largest Re within tol of zero */
  CONING_LINSTAB_UNSTABLE
};

typedef struct {
  int jacobian;       /* CONING_LINSTAB_JAC_* */
  double step;        /* relative difference step (0: eps^(1/3)) */
  int check;          /* 1: difference Jacobian checked with half the step
                         (Richardson; error estimate), an analytic one
                         compared with differences */
  double zero_tol;    /* a zero root: |s| <= zero_tol * spectral radius
                         (multiplier: |mu - 1| <= zero_tol) */
  double null_share;  /* and this share of its eigenvector in the declared
                         directions (0.99) */
  double verdict_tol; /* marginal band: |max Re| <= verdict_tol * radius */
  double rtol;        /* Floquet: integration tolerance (1e-12) */
  int vectors;        /* 0: eigenvalues only (no labels, no zero-root
                         identification by vector: maps that need only
                         the verdict of a model without zero roots) */
} coning_linstab_opts;

void coning_linstab_opts_default(coning_linstab_opts *o);

typedef struct {
  double re, im;       /* root s (im >= 0: one entry per conjugate pair),
                          1/s, rad/s; Floquet: ln(mu)/T, principal branch */
  double freq;         /* |im|, rad/s */
  double zeta;         /* -re/|s| */
  double tau;          /* time constant 1/|re|, s (INFINITY if re == 0) */
  double mu_re, mu_im; /* Floquet multiplier (period > 0), else NAN */
  int zero;            /* 1: an identified zero root */
  int pair;            /* 1: a complex pair (counts twice) */
  int kind;            /* coning_coord_kind of the dominant coordinate */
  int coord;           /* dominant coordinate (index into the n) */
  double share;        /* its group's share of the scaled eigenvector */
  char label[64];      /* "nutation", "damper (w)", "zero: |H|" ... */
} coning_linstab_mode;

/* The energy sink beside the nutation root. */
typedef struct {
  int have;             /* the model gave estimates and a nutation root
                           was found */
  double sigma;         /* sum of the dampers' rates, 1/s (> 0 decays) */
  double eig_rate;      /* -Re of the nutation root, 1/s */
  double ratio;         /* eig_rate / sigma */
  double r_max;         /* largest mode-splitting parameter */
  int unreliable;       /* r_max > 0.05 (resonant damper) */
  int cancelling;       /* |sum| < 0.1 sum |sigma_j| (signs compete) */
  int carrier_resonant; /* a carrier turns near the inertial nutation
                           rate (|lambda_K| small): 0/0 in sigma_j */
  int asymmetric;       /* the vehicle's transverse inertias differ by more
                           than 5 %: the nutation is elliptical */
  int sign_agrees;      /* sign of sigma == sign of eig_rate */
} coning_linstab_sink;

typedef struct {
  size_t n;                   /* coordinates */
  size_t nmodes;              /* entries of modes */
  coning_linstab_mode *modes; /* sorted: zero roots first, then by
                                 frequency, then real part */
  size_t nzero;               /* identified zero roots (pairs count 2) */
  size_t nzero_declared;      /* declared directions (cyclic + conserved +
                                 detected cyclic columns) */
  double max_re;              /* largest real part of a non-zero root */
  double radius;              /* spectral radius, 1/s */
  int verdict;                /* CONING_LINSTAB_* */
  double residual;            /* steady residual max |f_i|/scale_i over
                                 the radius (periodic: orbit closure) */
  int analytic;               /* the Jacobian used was analytic */
  double jac_err;             /* estimated relative error of the Jacobian
                                 used (differences: |J(h/2) - J(h)|/3;
                                 analytic: |J - J_fd| / max|J|); NAN if not
                                 checked */
  size_t jac_worst;           /* the coordinate of that error */
  size_t nrhs;                /* right-hand-side evaluations */
  double period;              /* of the steady motion, s (0: none) */
  int nutation;               /* index into modes of the nutation root,
                                 -1: none */
  coning_linstab_sink sink;
  const double *J; /* n x n row-major: the Jacobian (or the
                      monodromy matrix when periodic) */
  const coning_steady *steady;
} coning_linstab_result;

typedef struct coning_linstab coning_linstab;

/* A workspace for model m (any derived parameters of it; arrays grow with
 * the dimension). One per thread. */
coning_linstab *coning_linstab_alloc(const coning_model *m,
                                     const coning_linstab_opts *o,
                                     coning_err *err);
void coning_linstab_free(coning_linstab *w); /* accepts NULL */

/* The linear stability of derived parameters p: steady motion, Jacobian,
 * roots, modes, verdict. The result stays valid until the next call. */
int coning_linstab_eval(coning_linstab *w, const void *p,
                        const coning_linstab_result **res, coning_err *err);

/* Name of coordinate i of the last evaluation ("w1", "h1"; buf if made). */
const char *coning_linstab_coord_name(const coning_linstab *w, size_t i,
                                      char *buf, size_t len);

/* "stable", "marginal", "unstable". */
const char *coning_linstab_verdict_name(int verdict);
/* "nutation", "damper", ... for a coning_coord_kind. */
const char *coning_linstab_kind_name(int kind);

#ifdef __cplusplus
}
#endif
#endif
