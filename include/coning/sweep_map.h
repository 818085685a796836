/* coning/sweep_map.h -- the case-parallel map (core, src/core/sweep_map.c):
 * run a function for every case index on OpenMP threads, with completion
 * callbacks and progress serialised. The sweep (coning/sweep.h) and the
 * analyses that scan many cases (cone_sweep, cr_map) run on it.
 *
 * Thread safety: coning_sweep_map runs fn on its own threads (fn must be
 * thread-safe for distinct k); done and progress are called one at a time. */
#ifndef CONING_SWEEP_MAP_H
#define CONING_SWEEP_MAP_H

#include <stddef.h>
#include "coning/err.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Progress report: fraction done in [0,1] and a short label. */
typedef void (*coning_progress_fn)(void *ctx, double frac, const char *what);

/* One case: compute case k into the caller's storage (ctx); return
 * CONING_OK or an error code with err filled. Must be thread-safe for
 * distinct k. */
typedef int (*coning_sweep_case_fn)(void *ctx, size_t k, coning_err *err);
/* Called in a critical section (one at a time) as each case finishes, in
 * completion order, with the case's status and error; a non-zero return
 * (with err filled) stops the remaining cases. */
typedef int (*coning_sweep_done_fn)(void *ctx, size_t k, int status,
                                    const coning_err *case_err,
                                    coning_err *err);

typedef struct {
  int nthreads;                /* 0: omp_get_max_threads() */
  const unsigned char *skip;   /* n flags (may be NULL): already done */
  coning_sweep_done_fn done;   /* may be NULL */
  coning_progress_fn progress; /* may be NULL; called in the critical
                                  section with "12/40 cases, ETA 3 s" */
  void *progress_ctx;
  const char *label; /* progress prefix ("sweep"); may be NULL */
  /* may be NULL; non-zero: start no further case, return CONING_EINTR once
   * the running ones end */
  const volatile int *cancel;
} coning_sweep_opts;

/* Run fn for every k in [0, n) not skipped, OpenMP-parallel over cases
 * (dynamic schedule, OpenBLAS held to one thread). status (n ints, may be
 * NULL) receives each case's return (-1 for skipped ones). Returns CONING_OK
 * once every case has run, whatever their statuses, or the done callback's
 * non-zero return. */
int coning_sweep_map(size_t n, coning_sweep_case_fn fn, void *ctx,
                     const coning_sweep_opts *o, int *status, coning_err *err);

/* Threads coning_sweep_map would use for nthreads (0: all). */
int coning_sweep_threads(int nthreads);

#ifdef __cplusplus
}
#endif
#endif
