/* cr_map_bench.c: the 200 x 200 c-rho map of seed 000 Fig. 8 by the
 * theory (issue 3 target: < 1 s), one thread. Reports the best and the
 * median of 7 repetitions for the workspace (the c,rho-independent cone
 * angle scan), the grid, the boundary and theta_E curves (120 points),
 * and the whole three-interface set of Figs. 8-10.
 * Usage: cr_map_bench [nc [nrho]] */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include <gsl/gsl_math.h>

#include "coning/aec.h"
#include "coning/aec_theory.h"
#include "coning/err.h"

static double now_s(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

static int cmp(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

enum { NREP = 7 };

int main(int argc, char **argv)
{
  coning_init();
  coning_err err = {0};
  coning_aec_params p;
  if (coning_aec_table1(&p, &err)) {
    fprintf(stderr, "table1: %s\n", err.msg);
    return 1;
  }
  coning_aec_theory th;
  if (coning_aec_theory_init(&th, &p, NULL, &err)) { /* cubic: no spline */
    fprintf(stderr, "theory: %s\n", err.msg);
    return 1;
  }
  coning_aec_cr_map_settings ms;
  coning_aec_cr_map_settings_default(&ms);
  if (argc > 1) ms.nc = atoi(argv[1]);
  if (argc > 2) ms.nrho = atoi(argv[2]);
  ms.c_min = 0.0;
  ms.c_max = 60.0;
  ms.rho_min = 0.0;
  ms.rho_max = 0.1;
  coning_aec_cr_cell *cells = malloc((size_t)ms.nc * ms.nrho * sizeof *cells);
  double t_ws[NREP], t_grid[NREP], t_curves[NREP], t_all[NREP];
  size_t nstable = 0;
  for (int r = 0; r < NREP; r++) {
    double t0 = now_s();
    coning_aec_cr_ws *w = coning_aec_cr_ws_alloc(&th, &ms.search, &err);
    double t1 = now_s();
    if (!w || coning_aec_cr_map_grid(w, &ms, 1.0, cells, &err)) {
      fprintf(stderr, "map: %s\n", err.msg);
      return 1;
    }
    double t2 = now_s();
    for (int k = 0; k < 120; k++) {
      double rb = 0.1 * k / 119.0, cb, cE;
      if (coning_aec_cr_boundary_c(w, rb, 6e4, &cb, &err) ||
          coning_aec_cr_theta_E_c(w, rb, 0.75 * M_PI / 180, 6e4, &cE, &err)) {
        fprintf(stderr, "curves: %s\n", err.msg);
        return 1;
      }
    }
    double t3 = now_s();
    coning_aec_cr_ws_free(w);
    t_ws[r] = t1 - t0;
    t_grid[r] = t2 - t1;
    t_curves[r] = t3 - t2;
    /* the three interfaces of Figs. 8-10: workspace + grid + curves each */
    double t4 = now_s();
    for (size_t k = 0; k < ms.ninterfaces; k++) {
      coning_aec_theory tk = th;
      tk.M_scale = ms.M_scale[k];
      coning_aec_cr_ws *wk = coning_aec_cr_ws_alloc(&tk, &ms.search, &err);
      if (!wk || coning_aec_cr_map_grid(wk, &ms, 1.0, cells, &err)) return 1;
      for (int q = 0; q < 120; q++) {
        double rb = 0.1 * q / 119.0, cb, cE;
        if (coning_aec_cr_boundary_c(wk, rb, 6e4, &cb, &err) ||
            coning_aec_cr_theta_E_c(wk, rb, 0.75 * M_PI / 180, 6e4, &cE, &err))
          return 1;
      }
      coning_aec_cr_ws_free(wk);
    }
    t_all[r] = now_s() - t4;
  }
  for (size_t k = 0; k < (size_t)ms.nc * ms.nrho; k++)
    nstable += cells[k].stable;
  qsort(t_ws, NREP, sizeof(double), cmp);
  qsort(t_grid, NREP, sizeof(double), cmp);
  qsort(t_curves, NREP, sizeof(double), cmp);
  qsort(t_all, NREP, sizeof(double), cmp);
  printf("cr_map_bench: %d x %d map, %d-point cone-angle scan, 1 thread\n",
         ms.nc, ms.nrho, ms.search.ngrid);
  printf("  workspace          best %8.4f ms median %8.4f ms\n", 1e3 * t_ws[0],
         1e3 * t_ws[NREP / 2]);
  printf("  map grid           best %8.4f s  median %8.4f s  (%.1f us/cell)\n",
         t_grid[0], t_grid[NREP / 2],
         1e6 * t_grid[NREP / 2] / ((double)ms.nc * ms.nrho));
  printf("  120-pt curves      best %8.4f s  median %8.4f s\n", t_curves[0],
         t_curves[NREP / 2]);
  printf("  Figs. 8-10 (x3)    best %8.4f s  median %8.4f s\n", t_all[0],
         t_all[NREP / 2]);
  printf("  stable cells (last interface) %zu of %d\n", nstable,
         ms.nc * ms.nrho);
  int ok = t_ws[NREP / 2] + t_grid[NREP / 2] < 1.0;
  printf("  target: 200 x 200 map by theory < 1 s: %s\n",
         ok ? "met" : "MISSED");
  free(cells);
  return ok ? 0 : 1;
}
