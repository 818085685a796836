/* tests/plot_decim_test.c -- the plot decimator (first/min/max/last per bin):
 * bounded output whatever the input's length, every point an input point,
 * x order, every extreme kept (globally and per bin), bins widening past
 * the announced range, non-finite values skipped; and a figure written
 * from a long series through the in-plot decimation. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include "check.h"
#include "coning/coning.h"
#include "coning/plot.h"

/* a signal with a fast oscillation, a slow trend and rare spikes */
static double sig(double t, int k)
{
  double v = sin(37.3 * t + k) + 0.1 * t;
  if (fmod(t, 97.13) < 1e-3) v += 50.0 * (k + 1); /* spikes */
  return v;
}

static void test_decim(void)
{
  enum { NS = 3, NB = 512 };
  const double t0 = 2.385, t1 = 600.0;
  const size_t N = 1000000;
  coning_plot_decim *d = coning_plot_decim_alloc(NS, NB, t0, t1);
  CHECK(d != NULL, "alloc");
  double ymax[NS], ymin[NS];
  for (int k = 0; k < NS; k++)
    ymax[k] = -INFINITY, ymin[k] = INFINITY;
  for (size_t i = 0; i < N; i++) {
    const double t = t0 + (t1 - t0) * (double)i / (double)(N - 1);
    double y[NS];
    for (int k = 0; k < NS; k++)
      y[k] = sig(t, k);
    if (i % 1000 == 7) y[1] = NAN; /* skipped, not drawn */
    for (int k = 0; k < NS; k++)
      if (isfinite(y[k]))
        ymax[k] = fmax(ymax[k], y[k]), ymin[k] = fmin(ymin[k], y[k]);
    coning_plot_decim_add(d, t, y);
  }
  const size_t cap = coning_plot_decim_cap(d);
  CHECK(cap == 4 * NB, "cap %zu", cap);
  double *x = malloc(cap * sizeof *x), *y = malloc(cap * sizeof *y);
  for (int k = 0; k < NS; k++) {
    const size_t n = coning_plot_decim_get(d, (size_t)k, x, y);
    double mx = -INFINITY, mn = INFINITY;
    int ordered = 1, on_signal = 1;
    for (size_t i = 0; i < n; i++) {
      mx = fmax(mx, y[i]), mn = fmin(mn, y[i]);
      if (i && x[i] < x[i - 1]) ordered = 0;
      /* every output point is an input point (exactly) */
      if (y[i] != sig(x[i], k)) on_signal = 0;
    }
    CHECK(n > NB && n <= cap, "series %d: %zu points", k, n);
    CHECK(ordered && on_signal, "series %d: order %d, input points %d", k,
          ordered, on_signal);
    /* the extremes, spikes included, survive exactly */
    CHECK(mx == ymax[k] && mn == ymin[k],
          "series %d: extremes %.17g %.17g, want %.17g %.17g", k, mn, mx,
          ymin[k], ymax[k]);
  }
  /* past the announced end: bins widen, extremes still kept */
  double ylate[NS] = {1e3, -1e3, 7.0};
  coning_plot_decim_add(d, 3 * t1, ylate);
  for (int k = 0; k < NS; k++) {
    const size_t n = coning_plot_decim_get(d, (size_t)k, x, y);
    double mx = -INFINITY, mn = INFINITY, xl = -INFINITY;
    for (size_t i = 0; i < n; i++)
      mx = fmax(mx, y[i]), mn = fmin(mn, y[i]), xl = fmax(xl, x[i]);
    CHECK(n <= cap, "widened: %zu points", n);
    CHECK(mx == fmax(ymax[k], ylate[k]) && mn == fmin(ymin[k], ylate[k]) &&
              xl == 3 * t1,
          "widened series %d: extremes %g %g, last x %g", k, mn, mx, xl);
  }
  free(x);
  free(y);
  coning_plot_decim_free(d);
  coning_plot_decim_free(NULL);
  CHECK(coning_plot_decim_alloc(0, NB, 0, 1) == NULL, "0 series accepted");
}

/* Per bin: the max of the output inside any bin equals the input's. */
static void test_bins(void)
{
  enum { NB = 64 };
  gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(r, 2385);
  const size_t N = 20000;
  double *tx = malloc(N * sizeof *tx), *ty = malloc(N * sizeof *ty);
  coning_plot_decim *d = coning_plot_decim_alloc(1, NB, 0.0, 1.0);
  for (size_t i = 0; i < N; i++) {
    tx[i] = (double)i / (double)N;
    ty[i] = gsl_ran_gaussian_ziggurat(r, 1.0);
    coning_plot_decim_add(d, tx[i], &ty[i]);
  }
  double x[4 * NB], y[4 * NB];
  const size_t n = coning_plot_decim_get(d, 0, x, y);
  int ok = 1;
  for (int b = 0; b < NB && ok; b++) {
    const double lo = (double)b / NB, hi = (double)(b + 1) / NB;
    double mi = -INFINITY, mo = -INFINITY, ni = INFINITY, no = INFINITY;
    for (size_t i = 0; i < N; i++)
      if (tx[i] >= lo && tx[i] < hi) mi = fmax(mi, ty[i]), ni = fmin(ni, ty[i]);
    for (size_t i = 0; i < n; i++)
      if (x[i] >= lo && x[i] < hi) mo = fmax(mo, y[i]), no = fmin(no, y[i]);
    ok = mi == mo && ni == no;
    CHECK(ok, "bin %d: output range %g..%g, input %g..%g", b, no, mo, ni, mi);
  }
  coning_plot_decim_free(d);
  free(tx);
  free(ty);
  gsl_rng_free(r);
}

/* A figure from a 200 000-point history: drawn decimated, both files
 * written. */
static void test_write(void)
{
  char dir[] = "/tmp/coning_plot_test_XXXXXX";
  CHECK(mkdtemp(dir) != NULL, "mkdtemp");
  coning_err err;
  coning_outdir *o = coning_outdir_alloc(dir, &err);
  const size_t N = 200000;
  double *x = malloc(2 * N * sizeof *x), *y = x + N;
  for (size_t i = 0; i < N; i++)
    x[i] = 0.01 * (double)i, y[i] = sig(x[i], 0);
  coning_figure f;
  memset(&f, 0, sizeof f);
  f.npanels = 1;
  f.panel[0].series[0] = (coning_series){x, y, N, NULL, 0};
  f.panel[0].nseries = 1;
  CHECK_OK(coning_plot_write(&f, o, "long", &err), &err);
  char p[600];
  for (int k = 0; k < 2; k++) {
    snprintf(p, sizeof p, "%s/long.%s", dir, k ? "svg" : "png");
    CHECK(access(p, R_OK) == 0, "%s not written", p);
    unlink(p);
  }
  coning_outdir_free(o);
  rmdir(dir);
  free(x);
}

int main(void)
{
  coning_init();
  test_decim();
  test_bins();
  test_write();
  return check_report("plot_decim");
}
