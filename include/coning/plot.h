/* coning/plot.h -- line plots through PLplot, written as PNG (pngcairo) and
 * SVG (svgcairo) beside the run's other outputs.
 *
 * A plot has a few thousand pixels across, so lines are drawn decimated to
 * that resolution: per pixel column the first, lowest, highest and last
 * point (the "M4" envelope, which rasterises as the full line does and
 * keeps every peak). coning_plot_write does it for any line series whose x
 * is non-decreasing; coning_plot_decim does it while a run streams its
 * samples, in memory independent of the run's length.
 *
 * PLplot keeps process-wide stream state, so plots are drawn from one
 * thread (the CLI's), never inside sweep workers.
 *
 * Thread safety: coning_plot_write from one thread at a time (PLplot's
 * stream state is process-wide: plots are drawn from the calling thread,
 * never in sweep workers); the first call opens libconing_plot under a lock;
 * fit_legends and title are reentrant. */
#ifndef CONING_PLOT_H
#define CONING_PLOT_H

#include <stddef.h>
#include "coning/err.h"
#include "coning/output.h"

#ifdef __cplusplus
extern "C" {
#endif

enum { CONING_PLOT_MAX_SERIES = 8, CONING_PLOT_MAX_PANELS = 6 };

typedef struct {
  const double *x, *y; /* n points */
  size_t n;
  const char *label; /* legend text, or NULL */
  int style;         /* 0 line, 1 points, 2 dashed line, CONING_PLOT_FILL*; plus
                        CONING_PLOT_COLOR(k) to choose the colour */
} coning_series;

/* series styles beyond 0 line, 1 points, 2 dashed: a closed polygon filled
 * with a light tint (green, or orange for _WARN), drawn in series order,
 * so list it first to keep the lines above it */
enum { CONING_PLOT_FILL = 3, CONING_PLOT_FILL_WARN = 4 };
/* a series' colour other than the one of its index (k: 1 black, 2 blue,
 * 3 red, 4 green, 5 orange, 6 purple, 7 brown, 8 pink, 9 grey, 10 olive),
 * added to the style: 2 | CONING_PLOT_COLOR(3) is a red dashed line */
#define CONING_PLOT_COLOR(k) ((k) << 4)

/* corner of a panel's legend (the default, 0, is top right) */
enum {
  CONING_LEGEND_TOP_RIGHT = 0,
  CONING_LEGEND_TOP_LEFT,
  CONING_LEGEND_BOTTOM_RIGHT,
  CONING_LEGEND_BOTTOM_LEFT
};

/* A map drawn under a panel's series: nx x ny cells (z[iy * nx + ix]; NAN
 * light grey) whose centres run evenly from (x0, y0) to (x1, y1) -- in log10
 * when the panel's axis is log -- coloured on a diverging scale (blue
 * below zero, white at zero, red above; |z| clipped at zmax), with a
 * colour bar labelled zlabel on the right; the panel's series are drawn
 * over it in black. */
typedef struct {
  const double *z;
  size_t nx, ny;
  double x0, x1, y0, y1; /* data coordinates of the first and last centres */
  double zmax;           /* colour-scale limit (0: max |z|) */
  const char *zlabel;    /* colour-bar label, or NULL */
} coning_image;

typedef struct {
  const char *title, *xlabel, *ylabel;
  const coning_image *image; /* a map under the series, or NULL */
  int logx, logy;            /* log10 axes (non-positive values dropped) */
  coning_series series[CONING_PLOT_MAX_SERIES];
  size_t nseries;
  double xmin, xmax, ymin, ymax; /* all zero: from the data */
  int legend;                    /* CONING_LEGEND_* corner */
  int equal; /* 1: equal scales on x and y (the ranges widened to fit) */
} coning_panel;

typedef struct {
  const char *title; /* page title, or NULL */
  coning_panel panel[CONING_PLOT_MAX_PANELS];
  size_t npanels;    /* stacked vertically (or a grid if > 3) */
  int width, height; /* pixels; 0: 1000 x 300 per panel */
} coning_figure;

/* ---- streaming decimation ------------------------------------------------
 * nseries series sharing x, added point by point with x non-decreasing,
 * kept as nbins bins of first/min/max/last over [x0, x1). A point beyond
 * the range merges the bins pairwise (doubling their width), so any run
 * fits; memory is O(nbins nseries). Non-finite y values are skipped. */
typedef struct coning_plot_decim coning_plot_decim;

/* CONING_PLOT_DECIM_BINS: more than the pixels of a panel's width. */
enum { CONING_PLOT_DECIM_BINS = 1024 };

coning_plot_decim *coning_plot_decim_alloc(size_t nseries, size_t nbins,
                                           double x0, double x1);
void coning_plot_decim_free(coning_plot_decim *d); /* accepts NULL */
void coning_plot_decim_add(coning_plot_decim *d, double x, const double y[]);
/* Upper bound on the points of one series (4 per bin). */
size_t coning_plot_decim_cap(const coning_plot_decim *d);
/* Series k's points in x order into x[], y[] (coning_plot_decim_cap each);
 * returns their number. */
size_t coning_plot_decim_get(const coning_plot_decim *d, size_t k, double *x,
                             double *y);

/* Write DIR/base.png and DIR/base.svg. */
/* For each panel with a legend, choose the top corner (left or right)
 * where the data leave the most room and widen the y range just enough that
 * no data point lies under the legend text (row k of the legend is series
 * k's label). Call when the figure is complete, before coning_plot_write. */
void coning_plot_fit_legends(coning_figure *f);

int coning_plot_write(const coning_figure *fig, coning_outdir *o,
                      const char *base, coning_err *err);

/* A page title that says what the plot shows on its own: "MODEL: WHAT,
 * DECK" (the deck file's base name; deck may be NULL). Returns buf. */
const char *coning_plot_title(const char *model, const char *what,
                              const char *deck, char *buf, size_t len);

#ifdef __cplusplus
}
#endif
#endif
