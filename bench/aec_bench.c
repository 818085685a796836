/* bench/aec_bench.c -- the AE-C simulation of the foundation issue: 600 s
 * from a 0.3 deg cone angle, rtol 1e-10, rk8pd, no output sampling beyond
 * 1 s. Prints wall time (best of N), steps, rhs evaluations and rates, in
 * the same format as bench/aec_scipy.py, for bench/run_aec.sh. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "coning/aec.h"
#include "coning/integrate.h"

static double now_s(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int count(double t, const double y[], size_t n, void *c)
{
  (void)t, (void)y, (void)n;
  ++*(size_t *)c;
  return 0;
}

int main(int argc, char **argv)
{
  int reps = argc > 1 ? atoi(argv[1]) : 20;
  coning_init();
  coning_aec_params p;
  coning_err err;
  if (coning_aec_table1(&p, &err)) {
    fprintf(stderr, "%s\n", err.msg);
    return 1;
  }
  p.c = 20.0, p.rho_bar_in = 0.04, p.cone0 = 0.3 * 3.14159265358979 / 180;
  if (coning_aec_derive(&p, &err)) {
    fprintf(stderr, "%s\n", err.msg);
    return 1;
  }
  coning_integ_opts o;
  coning_integ_opts_default(&o);
  o.rtol = 1e-10, o.atol = 1e-12, o.t_end = 600, o.dt_out = 1.0;
  coning_integ *w = coning_integ_alloc(&coning_model_aec_bearing, &p, &o, &err);
  double y0[CONING_AEC_NSTATE], y1[CONING_AEC_NSTATE];
  coning_model_aec_bearing.init(&p, y0, &err);
  double best = 1e300;
  coning_integ_stats st;
  size_t ns = 0;
  for (int r = 0; r < reps; r++) {
    double t0 = now_s();
    ns = 0;
    if (coning_integ_run(w, y0, count, &ns, y1, &st, &err)) {
      fprintf(stderr, "%s\n", err.msg);
      return 1;
    }
    double dt = now_s() - t0;
    if (dt < best) best = dt;
  }
  printf("coning  wall %.6f s  steps %lu  rhs %lu  steps/s %.3g  rhs/s %.3g  "
         "final u1 %.12g\n",
         best, st.steps, st.nfev, st.steps / best, st.nfev / best, y1[0]);
  coning_integ_free(w);
  return 0;
}
