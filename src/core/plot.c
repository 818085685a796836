/* src/core/plot.c -- the plot API of the core library without PLplot:
 * the decimation of long series, the legend placement and page titles
 * (plain geometry), and coning_plot_write(), which opens libconing_plot
 * (src/plot/plot.c, the one file that calls PLplot) on the first plot, so
 * that a process that never plots maps no PLplot (issue 13: `import
 * coning`; issue 15: the CLI's start-up). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "coning/plot.h"
#include "core/plot_impl.h"
#include "core/plugin.h"

/* ---- decimation: first/min/max/last per bin -----------------------------
 * A record per (bin, series): the first, lowest, highest and last point
 * that fell in the bin (xf = NAN: none). Drawn in x order, these four per
 * pixel column rasterise as the whole line does (the "M4" aggregation of
 * Jugel et al., VLDB 2014) and every extreme is kept. */
typedef struct {
  double xf, yf, xl, yl, xn, yn, xx, yx;
} drec;

struct coning_plot_decim {
  size_t ns, nb;
  double x0, w; /* bin b covers [x0 + b w, x0 + (b+1) w) */
  drec *r;      /* nb x ns */
};

static void drec_clear(drec *r)
{
  r->xf = NAN;
}

static drec drec_merge(const drec *a, const drec *b)
{
  if (isnan(a->xf)) return *b;
  if (isnan(b->xf)) return *a;
  drec m = *a;
  m.xl = b->xl, m.yl = b->yl;
  if (b->yn < m.yn) m.xn = b->xn, m.yn = b->yn;
  if (b->yx > m.yx) m.xx = b->xx, m.yx = b->yx;
  return m;
}

coning_plot_decim *coning_plot_decim_alloc(size_t nseries, size_t nbins,
                                           double x0, double x1)
{
  if (nseries == 0 || nbins < 2) return NULL;
  coning_plot_decim *d = calloc(1, sizeof *d);
  if (!d) return NULL;
  d->nb = nbins + (nbins & 1); /* even: bins merge pairwise */
  d->ns = nseries;
  d->x0 = isfinite(x0) ? x0 : 0.0;
  d->w = x1 > x0 && isfinite(x1) ? (x1 - x0) / (double)d->nb : 1.0;
  if (!(d->r = malloc(d->nb * d->ns * sizeof *d->r))) {
    free(d);
    return NULL;
  }
  for (size_t i = 0; i < d->nb * d->ns; i++)
    drec_clear(&d->r[i]);
  return d;
}

void coning_plot_decim_free(coning_plot_decim *d)
{
  if (!d) return;
  free(d->r);
  free(d);
}

size_t coning_plot_decim_cap(const coning_plot_decim *d)
{
  return 4 * d->nb;
}

/* Double the bin width: bins 2j, 2j+1 become bin j. */
static void decim_widen(coning_plot_decim *d)
{
  const size_t ns = d->ns, h = d->nb / 2;
  for (size_t j = 0; j < h; j++)
    for (size_t k = 0; k < ns; k++) {
      drec m = drec_merge(&d->r[2 * j * ns + k], &d->r[(2 * j + 1) * ns + k]);
      d->r[j * ns + k] = m;
    }
  for (size_t i = h * ns; i < d->nb * ns; i++)
    drec_clear(&d->r[i]);
  d->w *= 2;
}

void coning_plot_decim_add(coning_plot_decim *d, double x, const double y[])
{
  if (!isfinite(x)) return;
  double fb = (x - d->x0) / d->w;
  while (fb >= (double)d->nb) {
    decim_widen(d);
    fb = (x - d->x0) / d->w;
  }
  const size_t b = fb > 0 ? (size_t)fb : 0;
  drec *r = d->r + b * d->ns;
  for (size_t k = 0; k < d->ns; k++, r++) {
    const double v = y[k];
    if (!isfinite(v)) continue;
    if (isnan(r->xf)) {
      *r = (drec){x, v, x, v, x, v, x, v};
      continue;
    }
    r->xl = x, r->yl = v;
    if (v < r->yn) r->xn = x, r->yn = v;
    if (v > r->yx) r->xx = x, r->yx = v;
  }
}

size_t coning_plot_decim_get(const coning_plot_decim *d, size_t k, double *x,
                             double *y)
{
  size_t m = 0;
  for (size_t b = 0; b < d->nb; b++) {
    const drec *r = &d->r[b * d->ns + k];
    if (isnan(r->xf)) continue;
    double px[4] = {r->xf, r->xn, r->xx, r->xl},
           py[4] = {r->yf, r->yn, r->yx, r->yl};
    /* x order (first <= min, max <= last already; min and max either way) */
    if (px[2] < px[1]) {
      double tx = px[1], ty = py[1];
      px[1] = px[2], py[1] = py[2], px[2] = tx, py[2] = ty;
    }
    for (int i = 0; i < 4; i++) {
      if (m && x[m - 1] == px[i] && y[m - 1] == py[i]) continue;
      x[m] = px[i], y[m] = py[i], m++;
    }
  }
  return m;
}

static double tr(double v, int log)
{
  if (!log) return v;
  return v > 0 ? log10(v) : NAN;
}

/* PLplot labels log axes at decades only: a log axis spanning less than
 * one decade would carry no numbers, so draw it linear. */
int coning_plot_span_decades(const coning_panel *p, int y)
{
  double lo = INFINITY, hi = -INFINITY;
  if (p->image) { /* a map's extent counts as data */
    const double a = y ? p->image->y0 : p->image->x0;
    const double b = y ? p->image->y1 : p->image->x1;
    if (a > 0 && b > 0) lo = fmin(a, b), hi = fmax(a, b);
  }
  for (size_t s = 0; s < p->nseries; s++)
    for (size_t i = 0; i < p->series[s].n; i++) {
      double v = y ? p->series[s].y[i] : p->series[s].x[i];
      if (v > 0 && isfinite(v)) lo = fmin(lo, v), hi = fmax(hi, v);
    }
  return hi > lo && log10(hi / lo) >= 1.0;
}

/* A long line series with x non-decreasing (a time history), decimated
 * into bx, by (4 CONING_PLOT_DECIM_BINS each); 0 if it does not qualify or
 * memory is short (then it is drawn whole). */
size_t coning_plot_decimate_series(const coning_series *se, int logy,
                                   double *bx, double *by)
{
  if (se->n <= 4 * (size_t)CONING_PLOT_DECIM_BINS) return 0;
  double x0 = INFINITY, x1 = -INFINITY, prev = -INFINITY;
  for (size_t i = 0; i < se->n; i++) {
    const double x = se->x[i];
    if (!isfinite(x)) continue;
    if (x < prev) return 0; /* not a history: a locus or a scatter */
    prev = x;
    x0 = fmin(x0, x), x1 = fmax(x1, x);
  }
  if (!(x1 > x0)) return 0;
  coning_plot_decim *d =
      coning_plot_decim_alloc(1, CONING_PLOT_DECIM_BINS, x0, x1);
  if (!d) return 0;
  /* the last point must fall inside the range: widen by a hair */
  d->w *= 1.0 + 1e-12;
  for (size_t i = 0; i < se->n; i++) {
    const double y = tr(se->y[i], logy);
    coning_plot_decim_add(d, se->x[i], &y);
  }
  const size_t m = coning_plot_decim_get(d, 0, bx, by);
  coning_plot_decim_free(d);
  return m;
}

/* ---- legend placement ----------------------------------------------------
 * The plot core writes a panel's legend as text rows in a corner
 * (coning_panel.legend), 7 % of the panel height apart, at the row of the
 * series index. coning_plot_fit_legends() picks, for each panel, the top
 * corner where the data leave the most room and widens the y range on that side
 * just enough that no data point lies under the legend text. Widths are
 * estimated from the label lengths and the page layout of plot.c (panels
 * stacked, or a two-column grid above three panels). */

static double ax(double v, int lg)
{
  return lg ? (v > 0 ? log10(v) : NAN) : v;
}

static void fit_panel(coning_panel *q, double wfrac)
{
  const int lx = q->logx && coning_plot_span_decades(q, 0),
            ly = q->logy && coning_plot_span_decades(q, 1);
  size_t nrow = 0, maxlen = 0;
  for (size_t s = 0; s < q->nseries; s++)
    if (q->series[s].label) {
      nrow = s + 1;
      const size_t len = strlen(q->series[s].label);
      if (len > maxlen) maxlen = len;
    }
  if (q->nseries < 2 || nrow == 0) return;
  /* current limits, as the core computes them */
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (size_t s = 0; s < q->nseries; s++)
    for (size_t i = 0; i < q->series[s].n; i++) {
      const double x = ax(q->series[s].x[i], lx), y = ax(q->series[s].y[i], ly);
      if (!isfinite(x) || !isfinite(y)) continue;
      x0 = fmin(x0, x), x1 = fmax(x1, x), y0 = fmin(y0, y), y1 = fmax(y1, y);
    }
  if (!(x1 >= x0) || !(y1 >= y0)) return;
  if (q->xmin != 0 || q->xmax != 0) x0 = ax(q->xmin, lx), x1 = ax(q->xmax, lx);
  const int fixed = q->ymin != 0 || q->ymax != 0;
  if (fixed) {
    y0 = ax(q->ymin, ly), y1 = ax(q->ymax, ly);
  } else if (y1 - y0 <= 1e-12 * fabs(y1)) {
    const double m = y0 != 0 ? 0.05 * fabs(y0) : 1.0;
    y0 -= m, y1 += m;
  } else {
    const double m = 0.04 * (y1 - y0);
    y0 -= m, y1 += m;
  }
  if (!(x1 > x0) || !(y1 > y0)) return;
  /* legend box in normalised panel coordinates: rows from the corner, half
   * a row of text height beyond the last; width from the longest label */
  const double need = 0.07 * (double)nrow + 0.06;
  const double wl = fmin(0.95, 0.03 + wfrac * (double)maxlen);
  /* for the right and left corners, the highest normalised data point
   * under the legend's width */
  double hi[2] = {-INFINITY, -INFINITY};
  for (size_t s = 0; s < q->nseries; s++)
    for (size_t i = 0; i < q->series[s].n; i++) {
      const double x = (ax(q->series[s].x[i], lx) - x0) / (x1 - x0);
      const double y = (ax(q->series[s].y[i], ly) - y0) / (y1 - y0);
      if (!isfinite(x) || !isfinite(y) || y < 0 || y > 1 || x < 0 || x > 1)
        continue; /* clipped by the plot window */
      if (x >= 1.0 - wl) hi[0] = fmax(hi[0], y);
      if (x <= wl) hi[1] = fmax(hi[1], y);
    }
  /* the widening of the y range each corner needs (1: none). Top corners
   * only: the core sets a bottom legend's last row 3 % above the axis,
   * where the text touches the axis line. */
  double cost[2];
  for (int k = 0; k < 2; k++)
    cost[k] = !(hi[k] > 1.0 - need) ? 1.0 : hi[k] / (1.0 - need);
  const int best = cost[1] < cost[0] - 1e-9 ? 1 : 0;
  q->legend = best ? CONING_LEGEND_TOP_LEFT : CONING_LEGEND_TOP_RIGHT;
  if (cost[best] <= 1.0 && !ly) return; /* nothing to widen */
  y1 = y0 + (y1 - y0) * cost[best];
  if (ly) { /* whole decades, at least two, so that ticks carry labels */
    y0 = floor(y0 + 1e-9), y1 = ceil(y1 - 1e-9);
    if (y1 - y0 < 2) y1 = y0 + 2;
    q->ymin = pow(10.0, y0), q->ymax = pow(10.0, y1);
  } else {
    q->ymin = y0, q->ymax = y1;
  }
}

void coning_plot_fit_legends(coning_figure *f)
{
  const size_t np = f->npanels ? f->npanels : 1;
  const size_t ncol = np > 3 ? 2 : 1, nrow = (np + ncol - 1) / ncol;
  const double w = f->width ? f->width : (ncol == 1 ? 1000 : 1400);
  const double cs = 1.0 / sqrt((double)nrow);
  /* panel width in px (plot.c's viewport: 0.1 or 0.14 to 0.95 of a cell)
   * and a character's width, about 0.0095 of the page width at scale 1
   * (measured on the PNGs: 0.0083 single column, 0.0094 in the grid) */
  const double pw = w / (double)ncol * (ncol > 1 ? 0.81 : 0.85);
  const double wfrac = 0.0095 * w * cs / pw;
  for (size_t i = 0; i < np; i++)
    fit_panel(&f->panel[i], wfrac);
}

typedef int (*write_fn)(const coning_figure *, coning_outdir *, const char *,
                        coning_err *);

int coning_plot_write(const coning_figure *fig, coning_outdir *o,
                      const char *base, coning_err *err)
{
  void *fn = NULL;
  int rc = coning_plugin_symbol(CONING_PLOT_LIBRARY,
                                "coning_plot_backend_write", &fn, err);
  if (rc) return rc;
  return ((write_fn)fn)(fig, o, base, err);
}

const char *coning_plot_title(const char *model, const char *what,
                              const char *deck, char *buf, size_t len)
{
  const char *b = deck ? strrchr(deck, '/') : NULL;
  snprintf(buf, len, "%s: %s%s%s", model, what, deck ? ", " : "",
           deck ? (b ? b + 1 : deck) : "");
  return buf;
}
