/* bench/spinner_bench.c -- the spinner as a user runs it: a deck
 * (default examples/spinner/dual_spin_dampers.yaml: a dual-spin vehicle
 * with a damper on each body, 1 h, rtol 1e-10, 1-s output grid) integrated
 * with every output sample computed into memory (the model's output
 * function, as `simulate` does before it formats CSV), repeated; prints the
 * wall time min/median/max, steps, RHS evaluations, and the final cone for
 * the agreement with bench/spinner_scipy.py (bench/run_spinner.sh); then
 * the process CPU time min/median/max of the same runs (on a shared
 * machine the wall time carries other users' load; the CPU time less so).
 *
 * Also, for the mass-matrix solve in every RHS: the model's own Cholesky
 * against GSL's gsl_linalg_cholesky_decomp1 + _solve on the same matrix
 * (ns per solve), and a count of allocations and mutex locks over RHS
 * evaluations (malloc, calloc, realloc, free and pthread_mutex_lock are
 * interposed here and counted while `counting` is set).
 *   spinner_bench [runs] [deck] */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <gsl/gsl_linalg.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "coning/clock.h"
#include "coning/coning.h"
#include "coning/spinner.h"
#include "../src/models/spinner/spinner_impl.h" /* the solve, measured */

/* ---- counting allocations and locks ---- */
static int counting = 0;
static unsigned long n_alloc = 0, n_lock = 0;
extern void *__libc_malloc(size_t);
extern void *__libc_calloc(size_t, size_t);
extern void *__libc_realloc(void *, size_t);
extern void __libc_free(void *);
void *malloc(size_t n)
{
  if (counting) n_alloc++;
  return __libc_malloc(n);
}
void *calloc(size_t a, size_t b)
{
  if (counting) n_alloc++;
  return __libc_calloc(a, b);
}
void *realloc(void *p, size_t n)
{
  if (counting) n_alloc++;
  return __libc_realloc(p, n);
}
void free(void *p)
{
  if (counting && p) n_alloc++;
  __libc_free(p);
}
int pthread_mutex_lock(pthread_mutex_t *m)
{
  static int (*real)(pthread_mutex_t *) = NULL;
  if (!real) *(void **)&real = dlsym(RTLD_NEXT, "pthread_mutex_lock");
  if (counting) n_lock++;
  return real(m);
}

typedef struct {
  const coning_model *m;
  const void *p;
  void *ws;
  double *out; /* samples x noutputs */
  size_t n, cap;
} sink;

static int keep(double t, const double y[], size_t dim, void *vs)
{
  sink *s = vs;
  (void)dim;
  if (s->n < s->cap)
    s->m->output(t, y, s->p, s->ws, s->out + s->n * s->m->noutputs);
  s->n++;
  return 0;
}

static double cpu_now(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp(const void *a, const void *b)
{
  const double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

int main(int argc, char **argv)
{
  const int runs = argc > 1 ? atoi(argv[1]) : 10;
  const char *path =
      argc > 2 ? argv[2] : "examples/spinner/dual_spin_dampers.yaml";
  coning_init();
  coning_err err;
  coning_units *u = coning_units_alloc(&err);
  coning_deck *d = NULL;
  coning_case c;
  if (!u || coning_deck_load(&d, path, &err) ||
      coning_case_setup(&c, d, u, &err)) {
    fprintf(stderr, "%s\n", err.msg);
    return 1;
  }
  const coning_model *m = c.model;
  const coning_spinner_params *p = c.p;
  /* the deck's run settings: t_end, dt_out, rtol, atol (simulate's) */
  const coning_run_settings *rs = c.s;
  coning_integ_opts o;
  coning_run_settings_opts(rs, &o);
  const size_t dim = coning_model_dim(m, p);
  double *y0 = calloc(dim, sizeof *y0), *y1 = calloc(dim, sizeof *y1);
  m->init(p, y0, &err);
  coning_integ *w = coning_integ_alloc(m, p, &o, &err);
  if (!w) {
    fprintf(stderr, "%s\n", err.msg);
    return 1;
  }
  sink s = {m, p, coning_integ_ws(w), NULL, 0, 0};
  s.cap = (size_t)(o.t_end / o.dt_out) + 8;
  s.out = malloc(s.cap * m->noutputs * sizeof *s.out);
  double *t = malloc((size_t)runs * sizeof *t),
         *tc = malloc((size_t)runs * sizeof *tc);
  coning_integ_stats st;
  for (int r = 0; r < runs; r++) {
    s.n = 0;
    const double t0 = coning_clock(), c0 = cpu_now();
    if (coning_integ_run(w, y0, keep, &s, y1, &st, &err)) {
      fprintf(stderr, "%s\n", err.msg);
      return 1;
    }
    t[r] = coning_clock() - t0;
    tc[r] = cpu_now() - c0;
  }
  qsort(t, (size_t)runs, sizeof *t, cmp);
  qsort(tc, (size_t)runs, sizeof *tc, cmp);
  size_t icone = 0;
  for (size_t i = 0; i < m->noutputs; i++)
    if (!strcmp(m->outputs[i].name, "cone")) icone = i;
  const double cone_end =
      s.out[(s.n - 1) * m->noutputs + icone] * 180.0 / 3.141592653589793;
  printf("coning wall min %.4f median %.4f max %.4f s  steps %lu  rhs %lu  "
         "samples %zu  cone_end %.9f deg  (%d runs, %s)\n",
         t[0], t[runs / 2], t[runs - 1], st.steps, st.nfev, s.n, cone_end, runs,
         o.method);
  printf("coning cpu  min %.4f median %.4f max %.4f s\n", tc[0], tc[runs / 2],
         tc[runs - 1]);

  /* the rhs alone: ns per evaluation, allocations and locks */
  void *ws = NULL;
  coning_model_ws_alloc(m, p, &ws, &err);
  double *f = calloc(dim, sizeof *f);
  const int N = 200000;
  counting = 1;
  const double r0 = coning_clock();
  for (int i = 0; i < N; i++)
    m->rhs(0.0, y0, f, p, ws);
  const double rt = coning_clock() - r0;
  counting = 0;
  printf("rhs    %.0f ns per evaluation (nM = %zu, state %zu)  allocations "
         "%lu  mutex locks %lu over %d calls\n",
         1e9 * rt / N, p->nM, dim, n_alloc, n_lock, N);

  /* the mass-matrix solve: the model's Cholesky against GSL's */
  const size_t n = p->nM;
  coning_spinner_ws *sw = ws;
  coning_spinner_system(p, sw, 0.0, y0, NULL, NULL);
  double *A = malloc(n * n * sizeof *A), *bv = malloc(n * sizeof *bv),
         *x = malloc(n * sizeof *x);
  memcpy(bv, sw->f, n * sizeof *bv);
  const double *M0 = sw->M;
  const int K = 200000;
  n_alloc = n_lock = 0;
  counting = 1;
  double c0 = coning_clock();
  for (int i = 0; i < K; i++) {
    memcpy(A, M0, n * n * sizeof *A);
    gsl_matrix_view Av = gsl_matrix_view_array(A, n, n);
    gsl_vector_view bw = gsl_vector_view_array(bv, n),
                    xw = gsl_vector_view_array(x, n);
    gsl_linalg_cholesky_decomp1(&Av.matrix);
    gsl_linalg_cholesky_solve(&Av.matrix, &bw.vector, &xw.vector);
  }
  const double tg = coning_clock() - c0;
  counting = 0;
  const unsigned long ga = n_alloc, gl = n_lock;
  c0 = coning_clock();
  for (int i = 0; i < K; i++)
    coning_spinner_solve(sw);
  const double tm = coning_clock() - c0;
  double dx = 0;
  for (size_t i = 0; i < n; i++)
    dx = fmax(dx, fabs(x[i] - sw->ud[i]) / (fabs(x[i]) + 1e-300));
  printf("solve  n = %zu: model Cholesky %.0f ns, GSL cholesky_decomp1 + "
         "solve %.0f ns (%lu allocations, %lu mutex locks per solve); "
         "solutions agree to %.1e\n",
         n, 1e9 * tm / K, 1e9 * tg / K, ga / (unsigned long)K,
         gl / (unsigned long)K, dx);
  free(A), free(bv), free(x), free(f), free(t), free(tc), free(s.out), free(y0),
      free(y1);
  coning_model_ws_free(m, ws);
  coning_integ_free(w);
  coning_case_release(&c);
  coning_deck_free(d);
  coning_units_free(u);
  return 0;
}
