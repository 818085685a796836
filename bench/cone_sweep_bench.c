/* bench/cone_sweep_bench.c -- the Fig. 7 curve of seed 000 by simulation:
 * n (default 48) log-spaced initial cone angles 0.02-5 deg, each a run of
 * Eqs. (11a)-(11c) through settle + fit nutation cycles (rk8pd, rtol 1e-10),
 * then theta_T and theta_E refined by root search. Target (issue 3): under
 * 2 s on 2 cores with >= 40 cone angles.
 *   cone_sweep_bench [threads [n]] */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <omp.h>
#include "coning/coning.h"
#include "coning/aec_sim.h"
#include "coning/sweep.h"

int main(int argc, char **argv)
{
  coning_init();
  int nt = argc > 1 ? atoi(argv[1]) : 2;
  size_t n = argc > 2 ? (size_t)atoi(argv[2]) : 48;
  const double deg = 3.14159265358979323846 / 180.0;
  coning_err e;
  coning_aec_params p0, p;
  /* the example deck's point: the theory's fit to 0.05/0.75 deg */
  if (coning_aec_table1(&p0, &e) ||
      coning_aec_sim_with_cr(&p0, 20.5, 0.0379, &p, &e)) {
    fprintf(stderr, "%s\n", e.msg);
    return 1;
  }
  coning_aec_sim_opts o;
  coning_aec_sim_opts_default(&o);
  coning_aec_sim_result r;
  double best = INFINITY;
  for (int rep = 0; rep < 3; rep++) {
    double t0 = omp_get_wtime();
    if (coning_aec_sim_thresholds(&p, 0.02 * deg, 5 * deg, n, &o, nt, &r, NULL,
                                  NULL, &e)) {
      fprintf(stderr, "%s\n", e.msg);
      return 1;
    }
    double t = omp_get_wtime() - t0;
    if (t < best) best = t;
  }
  printf("cone_sweep_bench: %zu cone angles + roots (%lu simulations), %d "
         "threads: %.3f s (best of 3); theta_T %.4f deg, theta_E %.4f deg; "
         "target < 2 s: %s\n",
         n, r.nsim, nt, best, r.theta_T / deg, r.theta_E / deg,
         best < 2.0 ? "met" : "MISSED");
  return best < 2.0 ? 0 : 1;
}
