/* sweep_map.c: the case-parallel runner. OpenMP over cases with a dynamic
 * schedule (case costs differ by orders of magnitude across a cone-angle
 * axis), OpenBLAS held to one thread inside, completion callbacks and
 * progress serialised in one critical section. Results never depend on the
 * thread count: each case writes only its own slot. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <omp.h>

#include "coning/linalg.h"
#include "coning/sweep_map.h"

int coning_sweep_threads(int nthreads)
{
  if (nthreads > 0) return nthreads;
  int n = omp_get_max_threads();
  return n > 0 ? n : 1;
}

static void fmt_time(double s, char *buf, size_t len)
{
  if (!isfinite(s) || s < 0)
    snprintf(buf, len, "?");
  else if (s < 100)
    snprintf(buf, len, "%.1f s", s);
  else if (s < 6000)
    snprintf(buf, len, "%.1f min", s / 60);
  else
    snprintf(buf, len, "%.1f h", s / 3600);
}

int coning_sweep_map(size_t n, coning_sweep_case_fn fn, void *ctx,
                     const coning_sweep_opts *o, int *status, coning_err *err)
{
  static const coning_sweep_opts none = {0, NULL, NULL, NULL, NULL, NULL, NULL};
  if (!o) o = &none;
  size_t ntodo = 0;
  for (size_t k = 0; k < n; k++) {
    int skip = o->skip && o->skip[k];
    if (status) status[k] = -1;
    if (!skip) ntodo++;
  }
  if (ntodo == 0) return CONING_OK;
  size_t *todo = malloc(ntodo * sizeof *todo);
  if (!todo) return coning_errf(err, CONING_ENOMEM, "sweep: out of memory");
  ntodo = 0;
  for (size_t k = 0; k < n; k++)
    if (!(o->skip && o->skip[k])) todo[ntodo++] = k;

  coning_linalg_single_thread();
  int nt = coning_sweep_threads(o->nthreads);
  if ((size_t)nt > ntodo) nt = (int)ntodo;
  const char *label = o->label ? o->label : "sweep";
  const double t0 = omp_get_wtime();
  size_t ndone = 0, nfail = 0;
  int stop = 0, stop_rc = CONING_OK;
  coning_err stop_err;
  coning_err_clear(&stop_err);

#pragma omp parallel for schedule(dynamic, 1) num_threads(nt)
  for (long ii = 0; ii < (long)ntodo; ii++) {
    int halted;
#pragma omp atomic read
    halted = stop;
    if (halted) continue;
    /* a signal: start nothing new; cases already running finish and are
     * journaled (stop is for a failed done callback) */
    if (o->cancel && __atomic_load_n(o->cancel, __ATOMIC_RELAXED)) continue;
    const size_t k = todo[ii];
    coning_err e;
    coning_err_clear(&e);
    int rc = fn(ctx, k, &e);
    if (rc != CONING_OK && e.code == 0) e.code = rc;
    if (status) status[k] = rc;
#pragma omp critical(coning_sweep_done)
    {
      ndone++;
      if (rc != CONING_OK) nfail++;
      if (o->done && !stop) {
        coning_err de;
        coning_err_clear(&de);
        int r = o->done(ctx, k, rc, &e, &de);
        if (r != CONING_OK) {
          stop_rc = r;
          stop_err = de;
#pragma omp atomic write
          stop = 1;
        }
      }
      if (o->progress) {
        double el = omp_get_wtime() - t0;
        double eta = el / (double)ndone * (double)(ntodo - ndone);
        char te[32], tl[32], what[160];
        fmt_time(el, tl, sizeof tl);
        fmt_time(eta, te, sizeof te);
        if (nfail)
          snprintf(what, sizeof what,
                   "%s: %zu/%zu cases (%zu failed), %s, ETA %s", label, ndone,
                   ntodo, nfail, tl, te);
        else
          snprintf(what, sizeof what, "%s: %zu/%zu cases, %s, ETA %s", label,
                   ndone, ntodo, tl, te);
        o->progress(o->progress_ctx, (double)ndone / (double)ntodo, what);
      }
    }
  }
  free(todo);
  if (stop_rc == CONING_OK && o->cancel &&
      __atomic_load_n(o->cancel, __ATOMIC_RELAXED) && ndone < ntodo)
    return coning_errf(err, CONING_EINTR,
                       "%s: interrupted after %zu of %zu cases", label, ndone,
                       ntodo);
  if (stop_rc != CONING_OK) {
    if (err) *err = stop_err;
    if (err && err->code == 0) err->code = stop_rc;
    return stop_rc;
  }
  return CONING_OK;
}
