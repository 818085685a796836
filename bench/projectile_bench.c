/* bench/projectile_bench.c -- the spinning-shell trajectory of issue 12:
 * the M107 at charge 8 (684 m/s), 1 turn in 20 calibres (1386.4 rad/s at
 * the muzzle), QE 45 deg, muzzle pitch rate 2 rad/s, 67.7 s to impact,
 * rtol 1e-8 (examples/projectile/m107_charge8.yaml, read as a user's deck).
 *
 * Two timings, each min/median/max over the repeats:
 *   integration  projectile_6dof alone from the muzzle to impact (rk8pd,
 *                samples only at the steps, the impact bracketed there):
 *                the figure to set beside scipy's DOP853 on the same
 *                equations (bench/projectile_scipy.py);
 *   analysis     the trajectory analysis without files (5 ms samples with
 *                the linear theory at each, the impact found by Newton,
 *                the summary): what `coning run` spends before writing.
 * Usage: projectile_bench [repeats] [deck]. For bench/run_projectile.sh. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <cjson/cJSON.h>
#include "coning/coning.h"
#include "coning/projectile.h"

static double now_s(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp(const void *a, const void *b)
{
  const double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* stop at the first step end below ground after the start */
static int ground(double t, const double y[], size_t n, void *c)
{
  (void)n;
  if (t > 1.0 && y[CONING_P6_Z] < 0.0) {
    memcpy(c, y, CONING_P6_NSTATE * sizeof *y);
    return CONING_STOP;
  }
  return 0;
}

int main(int argc, char **argv)
{
  const int reps = argc > 1 ? atoi(argv[1]) : 20;
  const char *deck = argc > 2 ? argv[2]
                              : CONING_BENCH_SOURCE_DIR
                         "/examples/projectile/m107_charge8.yaml";
  coning_init();
  coning_err err;
  coning_units *u = coning_units_alloc(&err);
  coning_deck *d = NULL;
  coning_case c;
  if (!u || coning_deck_load(&d, deck, &err) ||
      coning_case_setup(&c, d, u, &err)) {
    fprintf(stderr, "%s\n", err.msg);
    return 1;
  }
  const coning_projectile_params *p = c.p;
  coning_integ_opts o;
  coning_integ_opts_default(&o);
  o.rtol = 1e-8, o.atol = 1e-9, o.t_end = 150.0, o.dt_out = 0.0;
  coning_integ *w = coning_integ_alloc(c.model, p, &o, &err);
  double y0[CONING_P6_NSTATE], y1[CONING_P6_NSTATE], ye[CONING_P6_NSTATE];
  c.model->init(p, y0, &err);
  double *t_int = malloc(2 * reps * sizeof *t_int), *t_job = t_int + reps;
  coning_integ_stats st;
  for (int r = 0; r < reps; r++) {
    const double t0 = now_s();
    coning_integ_run(w, y0, ground, ye, y1, &st, &err);
    t_int[r] = now_s() - t0;
  }
  double tof = 0, range = 0, drift = 0, nfev = 0;
  for (int r = 0; r < reps; r++) {
    coning_summary *S = coning_summary_alloc();
    coning_job job;
    memset(&job, 0, sizeof job);
    job.c = &c, job.summary = S, job.nthreads = 1;
    const double t0 = now_s();
    if (coning_job_run(&job, &err)) {
      fprintf(stderr, "%s\n", err.msg);
      return 1;
    }
    t_job[r] = now_s() - t0;
    cJSON *res = coning_summary_results(S);
#define RV(k)                                                                  \
  cJSON_GetObjectItem(cJSON_GetObjectItem(res, k), "value")->valuedouble
    tof = RV("time_of_flight"), range = RV("range"), drift = RV("drift");
    nfev = RV("rhs_evaluations");
#undef RV
    coning_summary_free(S);
  }
  qsort(t_int, reps, sizeof *t_int, cmp);
  qsort(t_job, reps, sizeof *t_job, cmp);
  printf("coning  wall min %.4f median %.4f max %.4f s (%d runs)  steps %lu  "
         "rhs %lu  tof<%.3f s (step end past ground)  us/rhs %.3f\n",
         t_int[0], t_int[reps / 2], t_int[reps - 1], reps, st.steps, st.nfev,
         st.t, 1e6 * t_int[0] / (double)st.nfev);
  printf("analysis wall min %.4f median %.4f max %.4f s (%d runs)  rhs %.0f  "
         "tof %.6f s  range %.3f m  drift %.4f m\n",
         t_job[0], t_job[reps / 2], t_job[reps - 1], reps, nfev, tof, range,
         drift);
  free(t_int);
  coning_integ_free(w);
  coning_case_release(&c);
  coning_deck_free(d);
  coning_units_free(u);
  return 0;
}
