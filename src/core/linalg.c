/* src/core/linalg.c -- dense eigenproblems through LAPACKE. */
#include <stdlib.h>
#include <string.h>
#include <lapacke.h>
#include "coning/linalg.h"

/* OpenBLAS exports this; declared here to avoid depending on cblas.h's
 * flavour. Sweeps parallelise over cases, so BLAS stays on one thread. */
extern void openblas_set_num_threads(int);
extern int openblas_get_num_threads(void);
/* OpenBLAS's pthread build exports this (its fork handler): it stops and
 * joins the worker threads, which it starts at load time and which spin
 * before they sleep. Weak: other BLAS builds need not have it. */
extern int blas_thread_shutdown_(void) __attribute__((weak));

void coning_linalg_single_thread(void)
{
  openblas_set_num_threads(1);
}

int coning_linalg_threads(void)
{
  return openblas_get_num_threads();
}

void coning_linalg_default_threads(void)
{
  /* the user's explicit choice stands (OpenBLAS reads these two itself) */
  if (getenv("OPENBLAS_NUM_THREADS") || getenv("GOTO_NUM_THREADS")) return;
  openblas_set_num_threads(1);
  /* the workers started at load are not needed at one thread: stop them
   * (at one thread OpenBLAS never restarts them) */
  if (blas_thread_shutdown_) blas_thread_shutdown_();
}

int coning_eig(size_t n, double *a, double *wr, double *wi, double *vr,
               coning_err *err)
{
  if (n == 0) return CONING_OK;
  lapack_int nn = (lapack_int)n;
  lapack_int info = LAPACKE_dgeev(LAPACK_ROW_MAJOR, 'N', vr ? 'V' : 'N', nn, a,
                                  nn, wr, wi, NULL, nn, vr, nn);
  if (info != 0)
    return coning_errf(err, CONING_ENUMERIC,
                       "eigenvalues: LAPACKE_dgeev failed (info %d, n %zu)",
                       (int)info, n);
  return CONING_OK;
}

int coning_eig_lr(size_t n, double *a, double *wr, double *wi, double *vl,
                  double *vr, coning_err *err)
{
  if (n == 0) return CONING_OK;
  lapack_int nn = (lapack_int)n;
  lapack_int info =
      LAPACKE_dgeev(LAPACK_ROW_MAJOR, vl ? 'V' : 'N', vr ? 'V' : 'N', nn, a, nn,
                    wr, wi, vl, nn, vr, nn);
  if (info != 0)
    return coning_errf(err, CONING_ENUMERIC,
                       "eigenvalues: LAPACKE_dgeev failed (info %d, n %zu)",
                       (int)info, n);
  return CONING_OK;
}

int coning_eig_sym_gen(size_t n, double *k, double *m, double *w2,
                       coning_err *err)
{
  if (n == 0) return CONING_OK;
  lapack_int nn = (lapack_int)n;
  lapack_int info =
      LAPACKE_dsygv(LAPACK_ROW_MAJOR, 1, 'V', 'U', nn, k, nn, m, nn, w2);
  if (info != 0)
    return coning_errf(err, CONING_ENUMERIC,
                       "generalised eigenproblem: LAPACKE_dsygv failed (info "
                       "%d, n %zu%s)",
                       (int)info, n,
                       info > nn ? ": mass matrix not positive definite" : "");
  return CONING_OK;
}

int coning_eig_mass(size_t n, double *a, double *m, double *wr, double *wi,
                    double *vr, coning_err *err)
{
  if (n == 0) return CONING_OK;
  lapack_int nn = (lapack_int)n;
  lapack_int *ipiv = malloc(n * sizeof *ipiv);
  if (!ipiv)
    return coning_errf(err, CONING_ENOMEM, "eigenvalues: out of memory");
  /* M^-1 A by an LU solve, then the standard problem. */
  lapack_int info = LAPACKE_dgesv(LAPACK_ROW_MAJOR, nn, nn, m, nn, ipiv, a, nn);
  free(ipiv);
  if (info != 0)
    return coning_errf(err, CONING_ENUMERIC,
                       "eigenvalues: mass matrix is singular (LAPACKE_dgesv "
                       "info %d)",
                       (int)info);
  return coning_eig(n, a, wr, wi, vr, err);
}
