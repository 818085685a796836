/* src/core/plot.c -- the plot API of the core library without PLplot:
 * the legend placement and page titles (plain geometry), and
 * coning_plot_write(), which opens libconing_plot (src/plot/plot.c, the
 * one file that calls PLplot) on the first plot, so that a process that
 * never plots maps no PLplot (issue 13: `import coning`; issue 15: the
 * CLI's start-up). */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "coning/plot.h"
#include "core/plot_impl.h"
#include "core/plugin.h"

/* PLplot labels log axes at decades only: a log axis spanning less than
 * one decade would carry no numbers, so draw it linear. */
int coning_plot_span_decades(const coning_panel *p, int y)
{
  double lo = INFINITY, hi = -INFINITY;
  for (size_t s = 0; s < p->nseries; s++)
    for (size_t i = 0; i < p->series[s].n; i++) {
      double v = y ? p->series[s].y[i] : p->series[s].x[i];
      if (v > 0 && isfinite(v)) lo = fmin(lo, v), hi = fmax(hi, v);
    }
  return hi > lo && log10(hi / lo) >= 1.0;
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
