/* coning/linalg.h -- the small dense eigenproblems every stability analysis
 * needs, through LAPACKE (dgeev, dsygv) with OpenBLAS held to one thread.
 *
 * Thread safety: reentrant (LAPACKE with OpenBLAS held to one thread);
 * coning_linalg_single_thread is process-wide. */
#ifndef CONING_LINALG_H
#define CONING_LINALG_H

#include <stddef.h>
#include "coning/err.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Eigenvalues (wr + i wi) and optionally right eigenvectors (vr, n x n,
 * row-major, LAPACK's real packing for complex pairs) of the row-major
 * n x n matrix a (destroyed). vr may be NULL. */
int coning_eig(size_t n, double *a, double *wr, double *wi, double *vr,
               coning_err *err);

/* As coning_eig, with left eigenvectors too (vl: u^H a = lambda u^H, same
 * packing; either of vl, vr may be NULL). */
int coning_eig_lr(size_t n, double *a, double *wr, double *wi, double *vl,
                  double *vr, coning_err *err);

/* Generalised symmetric-definite K x = w^2 M x (row-major, both destroyed;
 * on return k holds the M-normalised eigenvectors as columns, w2 ascending). */
int coning_eig_sym_gen(size_t n, double *k, double *m, double *w2,
                       coning_err *err);

/* Eigenvalues of M^-1 A for first-order systems M y' = A y (M invertible);
 * a and m row-major, destroyed. */
int coning_eig_mass(size_t n, double *a, double *m, double *wr, double *wi,
                    double *vr, coning_err *err);

/* Keep OpenBLAS single-threaded inside (sweeps parallelise over cases). */
void coning_linalg_single_thread(void);

/* What coning_init() does: OpenBLAS to one thread, unless the environment
 * names a count (OPENBLAS_NUM_THREADS or GOTO_NUM_THREADS), which stands.
 * Measured (issue 15, 2-core machine): LAPACKE_dgeev with vectors on
 * n = 50..1005 is no faster on 2 threads (0.77-0.94x below n = 1005,
 * 1.07x wall at 1.6x the CPU at n = 1005: Hessenberg reduction and QR are
 * mostly level-2 and serial), while the idle worker threads of a default
 * start cost a single run 0.3-0.6x of its CPU time. So one thread at every
 * size; the only state touched is OpenBLAS's own thread count, which is
 * process-wide in OpenBLAS itself. */
void coning_linalg_default_threads(void);
/* OpenBLAS's thread count in effect. */
int coning_linalg_threads(void);

#ifdef __cplusplus
}
#endif
#endif
