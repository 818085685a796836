/* bench/linstab_bench.c -- speed of linear_stability (issue 11 targets):
 *   jac   Jacobian (central differences with the half-step check, as the
 *         analysis runs by default) + eigenvalues and vectors of a ~40-state
 *         model: seed 002's vehicle with four baseline appendages (37
 *         coordinates), and the configurable spinner with 40 (four free
 *         rotors, four whips of two modes from modal data, four pendulums,
 *         two slugs, a ring and a spring-mass on the platform; its steady
 *         state's Newton solve and the family tangents included): target
 *         < 10 ms;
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

/* 3 + 4 + 4 x 2 x 2 + 4 x 2 + 2 x 3 + 1 + 2 = 40 coordinates */
static const char *spinner_fmt =
    "model: spinner\n"
    "parameters:\n"
    "  mass: 120\n  J11: 100\n  J22: 100\n  J33: 150\n"
    "  rotors:\n"
    "    - {name: r1, axis: [0, 0, 1], C: 1, spin: 30}\n"
    "    - {name: r2, axis: [0, 0, 1], C: 1, spin: -20}\n"
    "    - {name: r3, axis: [0, 0, 1], C: 2, spin: 10}\n"
    "    - {name: r4, axis: [0, 0, 1], C: 0.5, spin: 50}\n"
    "  appendages:\n"
    "    - {file: %s/examples/spinner/whip.yaml}\n"
    "    - {file: %s/examples/spinner/whip.yaml, frame: [0, -1, 0, 1, 0, 0, "
    "0, 0, 1]}\n"
    "    - {file: %s/examples/spinner/whip.yaml, frame: [-1, 0, 0, 0, -1, 0, "
    "0, 0, 1]}\n"
    "    - {file: %s/examples/spinner/whip.yaml, frame: [0, 1, 0, -1, 0, 0, "
    "0, 0, 1]}\n"
    "  dampers:\n"
    "    - {type: pendulum, hinge: [0.8, 0, 0.5], axis: [0, 0, 1], arm: [1, "
    "0, 0], length: 0.2, mass: 0.1, c: 0.01}\n"
    "    - {type: pendulum, hinge: [0, 0.8, 0.5], axis: [0, 0, 1], arm: [0, "
    "1, 0], length: 0.2, mass: 0.1, c: 0.01}\n"
    "    - {type: pendulum, hinge: [-0.8, 0, 0.5], axis: [0, 0, 1], arm: [-1, "
    "0, 0], length: 0.2, mass: 0.1, c: 0.01}\n"
    "    - {type: pendulum, hinge: [0, -0.8, 0.5], axis: [0, 0, 1], arm: [0, "
    "-1, 0], length: 0.2, mass: 0.1, c: 0.01}\n"
    "    - {type: slug, at: [0, 0, 0.5], mass: 1, J: 0.5, nu: 0.2}\n"
    "    - {type: slug, at: [0, 0, -0.5], mass: 1, J: 0.5, nu: 0.4}\n"
    "    - {type: ring, at: [0.5, 0, 0], axis: [1, 0, 0], beta: 0.2, gamma: "
    "0.1}\n"
    "    - {type: spring_mass, at: [1, 0, 0], axis: [0, 0, 1], mass: 0.1, k: "
    "0.05, c: 0.01}\n"
    "initial:\n  w: [0, 0, 1.8849555921538759]\n"
    "analysis: linear_stability\n";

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

/* this thread's CPU time: on a shared machine (load above the cores) the
 * wall time includes the waits for a core; the CPU time does not */
static double cpu_now(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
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
  double *t = malloc((size_t)(reps > 0 ? reps : 1) * 100 * sizeof *t);
  char what[160], spinner_deck[4000];
  snprintf(spinner_deck, sizeof spinner_deck, spinner_fmt,
           CONING_BENCH_SOURCE_DIR, CONING_BENCH_SOURCE_DIR,
           CONING_BENCH_SOURCE_DIR, CONING_BENCH_SOURCE_DIR);
  const char *jdecks[2] = {jac_deck, spinner_deck};
  for (int q = 0; q < 2; q++) {
    if (!u || open_case(jdecks[q], u, &d, &c, &e)) {
      fprintf(stderr, "linstab_bench: %s\n", e.msg);
      return 1;
    }
    /* Jacobian + roots of the ~40-state case: the engine alone */
    coning_linstab_opts o;
    coning_linstab_opts_default(&o);
    o.jacobian = CONING_LINSTAB_JAC_NUMERICAL;
    coning_linstab *w = coning_linstab_alloc(c.model, &o, &e);
    const coning_linstab_result *r = NULL;
    const int inner = 50;
    double *tc = t + reps * inner;
    for (int k = 0; k < reps * inner; k++) {
      const double t0 = now(), c0 = cpu_now();
      if (coning_linstab_eval(w, c.p, &r, &e)) {
        fprintf(stderr, "linstab_bench: %s\n", e.msg);
        return 1;
      }
      t[k] = now() - t0;
      tc[k] = cpu_now() - c0;
    }
    snprintf(what, sizeof what, "jac+eig, %s, n = %zu (%zu rhs)", c.model->name,
             r->n, r->nrhs);
    report(what, t, reps * inner, 10e-3);
    snprintf(what, sizeof what, "  the same, thread CPU time");
    report(what, tc, reps * inner, 10e-3);
    coning_linstab_free(w);
    coning_case_release(&c);
    coning_deck_free(d);
  }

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
