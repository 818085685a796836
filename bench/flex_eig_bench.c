/* bench/flex_eig_bench.c -- eigen-analysis of a 1000-state hybrid-coordinate
 * model (issue 5: "eigenvalues of a 1000-state model in under 2 s").
 *
 * Eight lumped-mass cantilever appendages (coning_appendage_cantilever,
 * 22 sub-bodies each, 62 modes kept) on the Table 1 baseline vehicle with
 * damper and third-order control: nq = 5 + 496 = 501 coordinates,
 * 2 nq + 3 = 1005 first-order states. Times the set-up: the case
 * (derive(): appendage loading, the check that A is positive definite) and
 * the model workspace (assembly, A^-1, the first-order matrices), the
 * bare eigenvalues (LAPACKE dgeev, no vectors), and
 * coning_flex_modes (dgeev with right eigenvectors + energy labelling of
 * every root), each the best of `reps` runs on one thread, as wall and as
 * process CPU time (the budget is checked on CPU time: on a shared machine
 * the wall clock includes other jobs).
 *
 * Usage: flex_eig_bench [reps]   (exit 1 if coning_flex_modes > 2 s cpu) */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "coning/analysis.h"
#include "coning/run.h"
#include "coning/appendage.h"
#include "coning/flex.h"
#include "coning/linalg.h"

static double now(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* CPU time of this process: on a shared machine the wall time includes
 * other jobs' share of the cores */
static double cpu(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

int main(int argc, char **argv)
{
  const int reps = argc > 1 ? atoi(argv[1]) : 3;
  coning_init();
  coning_linalg_single_thread();
  coning_err err;
  coning_units *u = coning_units_alloc(&err);
  if (!u) return fprintf(stderr, "units: %s\n", err.msg), 2;
  char deck[8192], path[8][128];
  int len =
      snprintf(deck, sizeof deck,
               "model: flexible_dualspin\nparameters:\n"
               "  Mtot: \"53.7 slug\"\n  I11: \"1e5 slug ft^2\"\n"
               "  I22: \"1e5 slug ft^2\"\n  I33: \"5e4 slug ft^2\"\n"
               "  Gr: \"360 slug ft^2\"\n  Omega: \"6.2832 rad/s\"\n"
               "  m_d: \"0.1 slug\"\n  omega_d: \"1.26 rad/s\"\n"
               "  zeta_d: 0.1\n  b_d: \"13.5 ft\"\n  K_c: \"1.5 ft lbf\"\n"
               "  omega_p: \"2.5 rad/s\"\n  omega_z: \"0.02 rad/s\"\n");
  for (int a = 0; a < 8; a++) {
    coning_cantilever c;
    coning_cantilever_defaults(&c);
    c.n = 22;
    c.nmodes = 62;
    c.axis = 1 + a % 3;
    c.length = 3.0 + 0.37 * a;
    c.mass = 20.0 + a;
    c.EI_y = 2.0e4 * (1 + 0.1 * a);
    c.EI_z = 2.6e4 * (1 + 0.1 * a);
    c.GJ = 1.5e4;
    c.rho_a = 0.1;
    c.delta = 0.01;
    c.r0[(c.axis) % 3] = 0.5 * (a % 2 ? 1 : -1);
    coning_appendage *ap = NULL;
    if (coning_appendage_cantilever(&ap, &c, &err))
      return fprintf(stderr, "cantilever %d: %s\n", a, err.msg), 2;
    snprintf(path[a], sizeof path[a], "/tmp/flex_eig_bench_app%d.yaml", a);
    FILE *f = fopen(path[a], "w");
    if (!f || coning_appendage_write(ap, f, &err))
      return fprintf(stderr, "write %s: %s\n", path[a], err.msg), 2;
    fclose(f);
    coning_appendage_free(ap);
    len += snprintf(deck + len, sizeof deck - len, "  appendage%s: \"%s\"\n",
                    a ? (char[2]){(char)('1' + a), 0} : "", path[a]);
  }
  len += snprintf(deck + len, sizeof deck - len, "analysis: stability\n");
  coning_deck *d = NULL;
  if (coning_deck_parse(&d, "bench", deck, (size_t)len, &err))
    return fprintf(stderr, "deck: %s\n", err.msg), 2;
  coning_case cs;
  memset(&cs, 0, sizeof cs);
  double t0 = now();
  if (coning_case_setup(&cs, d, u, &err))
    return fprintf(stderr, "setup: %s\n", err.msg), 2;
  const double t_case = now() - t0;
  const coning_flex_params *p = cs.p;
  t0 = now();
  coning_flex_sys *sy = coning_flex_sys_alloc(p, &err);
  if (!sy) return fprintf(stderr, "assembly: %s\n", err.msg), 2;
  const double t_asm = now() - t0;
  const size_t n = p->nlin;
  double *a = malloc(n * n * sizeof *a), *wr = malloc(2 * n * sizeof *wr);
  coning_flex_mode *m = malloc(n * sizeof *m);
  double best_eig = INFINITY, best_modes = INFINITY, cpu_eig = INFINITY,
         cpu_modes = INFINITY;
  size_t nm = 0, nz = 0;
  double mr = 0;
  for (int r = 0; r < reps; r++) {
    memcpy(a, sy->Slin, n * n * sizeof *a);
    t0 = now();
    double c0 = cpu();
    if (coning_eig(n, a, wr, wr + n, NULL, &err))
      return fprintf(stderr, "eig: %s\n", err.msg), 2;
    best_eig = fmin(best_eig, now() - t0);
    cpu_eig = fmin(cpu_eig, cpu() - c0);
    t0 = now();
    c0 = cpu();
    if (coning_flex_modes(p, sy, m, &nm, &nz, &mr, &err))
      return fprintf(stderr, "modes: %s\n", err.msg), 2;
    best_modes = fmin(best_modes, now() - t0);
    cpu_modes = fmin(cpu_modes, cpu() - c0);
  }
  printf("flex_eig_bench: %zu states (nq %zu, %zu appendage modes)\n", n, p->nq,
         p->nmodes);
  printf("  set-up %.3f s: case (8 appendage files, check of A) %.3f s, "
         "workspace (assembly, A^-1, S) %.3f s\n",
         t_case + t_asm, t_case, t_asm);
  printf("  eigenvalues only (dgeev):                       %.3f s wall, "
         "%.3f s cpu\n",
         best_eig, cpu_eig);
  printf("  labelled modes (dgeev + vectors + energies):    %.3f s wall, "
         "%.3f s cpu\n",
         best_modes, cpu_modes);
  printf("  roots %zu, zero roots %zu, max Re %.3g 1/s\n", nm, nz, mr);
  for (size_t i = 0; i < nm; i++) /* the least-damped non-zero roots */
    if (m[i].kind != CONING_FLEX_MODE_ZERO && m[i].re >= mr - 1e-9)
      printf("  slowest: %s, %.4g %+.4gi 1/s\n", m[i].label, m[i].re, m[i].im);
  coning_flex_sys_free(sy);
  coning_case_release(&cs);
  coning_deck_free(d);
  coning_units_free(u);
  free(a), free(wr), free(m);
  for (int k = 0; k < 8; k++)
    remove(path[k]);
  return cpu_modes < 2.0 ? 0 : 1;
}
