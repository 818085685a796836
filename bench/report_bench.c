/* bench/report_bench.c -- time of report.html (issue 14: "a report for a
 * run with 6 plots in under 0.5 s"). Runs DECK into a temporary output
 * directory as the CLI does (begun, so the report reads the staged plots),
 * adds plots until the run has 6 (each a copy of the run's figure
 * style: 4 panels of 20000-point series, about as large as the examples'
 * largest), then writes report.html REPS times and prints min, median and
 * max of the report alone.
 *   report_bench DECK [REPS]        (bench/outputs_bench.sh runs it) */
#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <cjson/cJSON.h>
#include "coning/coning.h"
#include "coning/clock.h"

static int cmp(const void *a, const void *b)
{
  const double x = *(const double *)a, y = *(const double *)b;
  return x < y ? -1 : x > y;
}

int main(int argc, char **argv)
{
  coning_init();
  gsl_set_error_handler_off();
  if (argc < 2) {
    fprintf(stderr, "usage: report_bench DECK [REPS]\n");
    return 64;
  }
  const int reps = argc > 2 ? atoi(argv[2]) : 7;
  coning_err err;
  coning_err_clear(&err);
  coning_units *u = coning_units_alloc(&err);
  coning_deck *d = NULL;
  coning_case c;
  memset(&c, 0, sizeof c);
  char dir[] = "/tmp/coning-report-bench-XXXXXX";
  if (!u || coning_deck_load(&d, argv[1], &err) ||
      coning_case_setup(&c, d, u, &err) || !mkdtemp(dir)) {
    fprintf(stderr, "report_bench: %s\n", err.msg);
    return 2;
  }
  coning_outdir *o = coning_outdir_alloc(dir, &err);
  coning_outdir_set_units(o, u);
  coning_summary *s = coning_summary_alloc();
  coning_summary_case(s, &c);
  if (coning_outdir_begin(o, &err)) return 4;
  coning_job job = {.c = &c, .out = o, .summary = s, .nthreads = 1};
  const double t0 = coning_clock();
  if (coning_job_run(&job, &err)) {
    fprintf(stderr, "report_bench: %s\n", err.msg);
    return 3;
  }
  const double trun = coning_clock() - t0;
  int nsvg = 0;
  for (size_t i = 0; coning_outdir_staged(o, i); i++)
    nsvg += strstr(coning_outdir_staged(o, i), ".svg") != NULL;
  enum { NP = 20000 };
  static double x[NP], y[4][NP];
  for (int i = 0; i < NP; i++) {
    x[i] = 0.01 * i;
    for (int k = 0; k < 4; k++)
      y[k][i] = sin((k + 1) * x[i]) * exp(-0.001 * x[i]);
  }
  for (int extra = 0; nsvg < 6; extra++, nsvg++) {
    coning_figure fig;
    memset(&fig, 0, sizeof fig);
    fig.title = "report bench: a 4-panel figure";
    fig.npanels = 4;
    for (int k = 0; k < 4; k++) {
      fig.panel[k] = (coning_panel){
          .title = "series", .xlabel = "t (s)", .ylabel = "y (1)"};
      fig.panel[k].series[0] = (coning_series){x, y[k], NP, NULL, 0};
      fig.panel[k].nseries = 1;
    }
    char name[32];
    snprintf(name, sizeof name, "bench%d", extra);
    if (coning_plot_write(&fig, o, name, &err)) return 4;
  }
  cJSON *js = coning_summary_json(s);
  cJSON_AddStringToObject(js, "status", "ok");
  double t[64];
  const int n = reps < 64 ? reps : 64;
  long bytes = 0;
  for (int r = 0; r < n; r++) {
    const double a = coning_clock();
    if (coning_report_write(o, &c, js, "report_bench", trun, &err)) {
      fprintf(stderr, "report_bench: %s\n", err.msg);
      return 4;
    }
    t[r] = coning_clock() - a;
    char p[4096];
    if (coning_outdir_committed(o, "report.html", p, sizeof p)) {
      FILE *f = fopen(p, "rb");
      if (f) fseek(f, 0, SEEK_END), bytes = ftell(f), fclose(f);
    }
  }
  qsort(t, (size_t)n, sizeof *t, cmp);
  printf("report.html of %s: %d plots, %.1f MB: min %.3f s, median %.3f s, "
         "max %.3f s over %d writes (the run itself %.2f s)\n",
         argv[1], nsvg, bytes / 1e6, t[0], t[n / 2], t[n - 1], n, trun);
  coning_outdir_abandon(o);
  coning_outdir_free(o);
  rmdir(dir);
  coning_summary_free(s);
  coning_case_release(&c);
  coning_deck_free(d);
  coning_units_free(u);
  return 0;
}
