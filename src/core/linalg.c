/* src/core/linalg.c -- dense eigenproblems through LAPACKE. */
#include <stdlib.h>
#include <string.h>
#include <lapacke.h>
#include "coning/linalg.h"

/* OpenBLAS exports this; declared here to avoid depending on cblas.h's
 * flavour. Sweeps parallelise over cases, so BLAS stays on one thread. */
extern void openblas_set_num_threads(int);

void coning_linalg_single_thread(void)
{
  openblas_set_num_threads(1);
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
