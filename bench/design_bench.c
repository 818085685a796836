/* bench/design_bench.c -- Monte Carlo throughput of the `statistics`
 * analysis against the plain `sweep` engine on the same cases (issue 17:
 * no statistics overhead above 2 %). The deck: AE-C (seed 000 Table 1),
 * N simulate cases of 60 s from 0.3 deg with c and rho-bar drawn, run
 *   sweep       analysis: sweep, results [cone_final, coning_rate_end]
 *   stats       analysis: statistics, one batch (no stopping rule): mean,
 *               sd, 3 quantiles and an exceedance for both results
 *   stats+stop  the same with a stopping rule that is never met, checked
 *               every 50 cases (so all N run, in N/50 batches)
 * with no files (job->out = NULL), repetitions interleaved so that load
 * from other processes on a shared machine hits all three alike. Prints
 * min/median/max of wall and CPU seconds per variant and the median ratios
 * to the sweep.
 *   design_bench [samples [reps [threads [variant]]]]  (defaults 400, 5, 2)
 * variant 0, 1 or 2 runs that one only, for an instruction count:
 *   valgrind --tool=callgrind build/design_bench 100 1 1 0   (and 1, 2) */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <cjson/cJSON.h>
#include <omp.h>
#include "coning/coning.h"

#define HEAD                                                                   \
  "model: aec_bearing\n"                                                       \
  "parameters:\n"                                                              \
  "  m: 751.97\n  m_rotor: 13.32\n  b: 0.442\n  b_rotor: 0.096\n"              \
  "  I11: 117.12\n  I22: 118.88\n  I33: 136.63\n  A: 1.8\n  C: 3.59\n"         \
  "  beta: 1.75\n  gamma: 0.32\n  sigma0: 37.7\n  k3: 1.0445e10\n  c: 20\n"    \
  "  rho_bar: 0.04\n"                                                          \
  "initial: { cone: \"0.3 deg\" }\n"

#define SWEEP                                                                  \
  "sweep:\n"                                                                   \
  "  run: {t_end: \"60 s\", dt_out: \"0.05 s\", rtol: 1e-10, atol: 1e-12, "    \
  "plots: false}\n"                                                            \
  "  random:\n"                                                                \
  "    parameters.c: { dist: normal, mean: 20, sd: 2, min: 10 }\n"             \
  "    parameters.rho_bar: { dist: uniform, min: 0.036, max: 0.044 }\n"        \
  "  samples: %d\n"                                                            \
  "  seed: 20261218\n"

#define STATS                                                                  \
  "statistics:\n"                                                              \
  "  results: [cone_final, coning_rate_end]\n"                                 \
  "  quantiles: [0.05, 0.5, 0.95]\n"                                           \
  "  exceed: { cone_final: \"0.318 deg\", coning_rate_end: 0.0008 }\n"

static double cpu_s(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

int main(int argc, char **argv)
{
  coning_init();
  const int n = argc > 1 ? atoi(argv[1]) : 400;
  const int reps = argc > 2 ? atoi(argv[2]) : 5;
  const int nt = argc > 3 ? atoi(argv[3]) : 2;
  const int only = argc > 4 ? atoi(argv[4]) : -1;
  if (n < 1 || reps < 1 || reps > 100 || nt < 1) {
    fprintf(stderr, "usage: design_bench [samples [reps [threads]]]\n");
    return 64;
  }
  static char text[3][4096];
  snprintf(text[0], sizeof text[0],
           HEAD "analysis: sweep\n" SWEEP
                "  results: [cone_final, coning_rate_end]\n",
           n);
  snprintf(text[1], sizeof text[1], HEAD "analysis: statistics\n" SWEEP STATS,
           n);
  snprintf(text[2], sizeof text[2],
           HEAD "analysis: statistics\n" SWEEP STATS
                "  stop: { cone_final.mean: 1e-30 }\n  batch: 50\n",
           n);
  const char *name[3] = {"sweep", "stats", "stats+stop"};
  coning_err e;
  coning_units *u = coning_units_alloc(&e);
  if (!u) {
    fprintf(stderr, "design_bench: %s\n", e.msg);
    return 1;
  }
  coning_deck *d[3];
  coning_case c[3];
  for (int v = 0; v < 3; v++)
    if (coning_deck_parse(&d[v], name[v], text[v], strlen(text[v]), &e) ||
        coning_case_setup(&c[v], d[v], u, &e)) {
      fprintf(stderr, "design_bench: %s: %s\n", name[v], e.msg);
      return 1;
    }
  double wall[3][100], cpu[3][100], tstat[100];
  for (int r = 0; r < reps; r++)
    for (int v = 0; v < 3; v++) {
      if (only >= 0 && v != only) {
        wall[v][r] = cpu[v][r] = tstat[r] = 0;
        continue;
      }
      coning_summary *s = coning_summary_alloc();
      coning_job job;
      memset(&job, 0, sizeof job);
      job.c = &c[v];
      job.summary = s;
      job.nthreads = nt;
      double t0 = omp_get_wtime(), c0 = cpu_s();
      int rc = coning_job_run(&job, &e);
      wall[v][r] = omp_get_wtime() - t0;
      cpu[v][r] = cpu_s() - c0;
      /* the never-met stopping rule ends in "not reached" (exit 3) after
       * all cases: that is the run measured */
      if (rc && !(v == 2 && rc == CONING_ENUMERIC)) {
        fprintf(stderr, "design_bench: %s: %s\n", name[v], e.msg);
        return 1;
      }
      if (v == 1) {
        const cJSON *it = cJSON_GetObjectItemCaseSensitive(
            coning_summary_results(s), "wall_statistics");
        tstat[r] = cJSON_GetObjectItemCaseSensitive(it, "value")->valuedouble;
      }
      coning_summary_free(s);
    }
  printf("design_bench: %d AE-C simulate cases (60 s each), %d threads, %d "
         "interleaved repetitions\n",
         n, nt, reps);
  double medw[3], medc[3];
  for (int v = 0; v < 3; v++) {
    qsort(wall[v], (size_t)reps, sizeof(double), cmp);
    qsort(cpu[v], (size_t)reps, sizeof(double), cmp);
    medw[v] = wall[v][reps / 2], medc[v] = cpu[v][reps / 2];
    printf("design_bench: %-10s wall min/median/max %.3f/%.3f/%.3f s, cpu "
           "%.3f/%.3f/%.3f s\n",
           name[v], wall[v][0], medw[v], wall[v][reps - 1], cpu[v][0], medc[v],
           cpu[v][reps - 1]);
  }
  qsort(tstat, (size_t)reps, sizeof(double), cmp);
  printf("design_bench: statistics computed in %.2g/%.2g/%.2g s "
         "(min/median/max)\n",
         tstat[0], tstat[reps / 2], tstat[reps - 1]);
  for (int v = 1; v < 3; v++)
    printf("design_bench: %s / sweep: wall %+.1f %%, cpu %+.1f %% "
           "(medians)\n",
           name[v], 100 * (medw[v] / medw[0] - 1),
           100 * (medc[v] / medc[0] - 1));
  for (int v = 0; v < 3; v++) {
    coning_case_release(&c[v]);
    coning_deck_free(d[v]);
  }
  coning_units_free(u);
  return 0;
}
