/* bench/linstab_bench.c -- speed of linear_stability (issue 11 targets):
 *   jac   Jacobian (central differences with the half-step check, as the
 *         analysis runs by default) + eigenvalues and vectors of a ~40-state
 *         model: seed 002's vehicle with four baseline appendages (37
 *         coordinates; the configurable spinner's case when it is in the
 *         tree, `linstab_bench jac spinner`): target < 10 ms;
 *   map   a 200 x 200 stability map of a gyrostat with one damper -- the
 *         rigid AE-C, platform, rotor and ring damper (seed 000, a
 *         gyrostat with a viscous ring) -- over rotor spin and ring
 *         damping, through the analysis (job->out = NULL), on 1 and 2
 *         threads: target < 2 s on 2 cores.
 * Each is repeated; min / median / max wall times are printed.
 *   linstab_bench [reps]   (default 7) */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <omp.h>
#include "coning/coning.h"
#include "coning/linstab.h"

static const char *jac_deck =
    "model: flexible_dualspin\n"
    "parameters:\n"
    "  Mtot: \"53.7 slug\"\n  I11: \"7200 slug ft^2\"\n"
    "  I22: \"7200 slug ft^2\"\n  I33: \"3040 slug ft^2\"\n"
    "  Gr: \"360 slug ft^2\"\n  Omega: \"6.283185307179586 rad/s\"\n"
    "  m_d: \"0.1 slug\"\n  omega_d: \"1.26 rad/s\"\n  zeta_d: 0.1\n"
    "  b_d: \"13.5 ft\"\n  K_c: \"1.5 ft lbf\"\n  omega_p: \"2.5 rad/s\"\n"
    "  delta_p: 0.35\n  omega_z: \"0.14 rad/s\"\n  delta_z: 1.06\n"
    "  appendage: builtin:baseline\n  appendage2: builtin:baseline\n"
    "  appendage3: builtin:baseline\n  appendage4: builtin:baseline\n"
    "analysis: linear_stability\n"
    "run: {jacobian: numerical}\n";

static const char *map_deck =
    "model: aec_bearing\n"
    "parameters: {m: 751.97, m_rotor: 13.32, b: 0.442, b_rotor: 0.096,\n"
    "  I11: 117.12, I22: 118.88, I33: 136.63, A: 1.8, C: 3.59, beta: 1.75,\n"
    "  gamma: 0.32, sigma0: 37.7, rigid: true}\n"
    "analysis: linear_stability\n"
    "run: {map_x: sigma0, map_x_from: \"5 rad/s\", map_x_to: \"80 rad/s\",\n"
    "      map_x_n: 200, map_y: gamma, map_y_from: 0.01, map_y_to: 10,\n"
    "      map_y_n: 200, map_y_scale: log, plots: false}\n";

static double now(void)
{
  return omp_get_wtime();
}

static int cmpd(const void *a, const void *b)
{
  const double x = *(const double *)a, y = *(const double *)b;
  return x < y ? -1 : x > y;
}

static void report(const char *what, double *t, int n, double target)
{
  qsort(t, (size_t)n, sizeof *t, cmpd);
  printf("linstab_bench: %-44s min %.4g  median %.4g  max %.4g s%s\n", what,
         t[0], t[n / 2], t[n - 1],
         target > 0
             ? (t[n / 2] < target ? "  (target met)" : "  (target MISSED)")
             : "");
}

static int open_case(const char *text, coning_units *u, coning_deck **d,
                     coning_case *c, coning_err *e)
{
  return coning_deck_parse(d, "linstab_bench", text, strlen(text), e) ||
         coning_case_setup(c, *d, u, e);
}

int main(int argc, char **argv)
{
  coning_init();
  coning_linalg_single_thread();
  const int reps = argc > 1 ? atoi(argv[1]) : 7;
  coning_err e;
  coning_units *u = coning_units_alloc(&e);
  coning_deck *d = NULL;
  coning_case c;
  if (!u || open_case(jac_deck, u, &d, &c, &e)) {
    fprintf(stderr, "linstab_bench: %s\n", e.msg);
    return 1;
  }
  /* Jacobian + roots of the ~40-state case: the engine alone */
  coning_linstab_opts o;
  coning_linstab_opts_default(&o);
  o.jacobian = CONING_LINSTAB_JAC_NUMERICAL;
  coning_linstab *w = coning_linstab_alloc(c.model, &o, &e);
  const coning_linstab_result *r = NULL;
  double *t = malloc((size_t)(reps > 0 ? reps : 1) * 50 * sizeof *t);
  int inner = 50;
  for (int k = 0; k < reps * inner; k++) {
    const double t0 = now();
    if (coning_linstab_eval(w, c.p, &r, &e)) {
      fprintf(stderr, "linstab_bench: %s\n", e.msg);
      return 1;
    }
    t[k] = now() - t0;
  }
  char what[160];
  snprintf(what, sizeof what, "jac+eig, %s, n = %zu (%zu rhs)", c.model->name,
           r->n, r->nrhs);
  report(what, t, reps * inner, 10e-3);
  coning_linstab_free(w);
  coning_case_release(&c);
  coning_deck_free(d);

  if (open_case(map_deck, u, &d, &c, &e)) {
    fprintf(stderr, "linstab_bench: %s\n", e.msg);
    return 1;
  }
  for (int nt = 1; nt <= 2; nt++) {
    for (int k = 0; k < reps; k++) {
      coning_summary *s = coning_summary_alloc();
      coning_job job;
      memset(&job, 0, sizeof job);
      job.c = &c;
      job.summary = s;
      job.nthreads = nt;
      const double t0 = now();
      if (coning_job_run(&job, &e)) {
        fprintf(stderr, "linstab_bench: %s\n", e.msg);
        return 1;
      }
      t[k] = now() - t0;
      coning_summary_free(s);
    }
    snprintf(what, sizeof what, "200 x 200 map, AE-C rigid + ring, %d thr", nt);
    report(what, t, reps, nt == 2 ? 2.0 : 0.0);
  }
  coning_case_release(&c);
  coning_deck_free(d);
  coning_units_free(u);
  free(t);
  return 0;
}
