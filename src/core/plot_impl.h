/* src/core/plot_impl.h -- between the core's plot API (src/core/plot.c)
 * and libconing_plot (src/plot/plot.c, the one file that calls PLplot).
 * Not installed. */
#ifndef CONING_PLOT_IMPL_H
#define CONING_PLOT_IMPL_H
#include <stddef.h>
#include "coning/err.h"
#include "coning/plot.h"

/* The plot library coning_plot_write() opens on the first plot (beside
 * libconing, else on the loader's path). */
#define CONING_PLOT_LIBRARY "libconing_plot.so.0"

/* libconing_plot's entry point: what coning_plot_write() does. */
int coning_plot_backend_write(const coning_figure *fig, coning_outdir *o,
                              const char *base, coning_err *err);

/* Does the panel's x (y = 0) or y axis span at least a decade of positive
 * values? (A log axis over less carries no PLplot labels: drawn linear.) */
int coning_plot_span_decades(const coning_panel *p, int y);

/* A long line series with x non-decreasing (a time history), decimated
 * into bx, by (4 CONING_PLOT_DECIM_BINS points each, y through log10 if
 * logy); 0 if it does not qualify or memory is short (then it is drawn
 * whole). */
size_t coning_plot_decimate_series(const coning_series *se, int logy,
                                   double *bx, double *by);

/* Run draw(ctx), which calls PLplot, so that PLplot can neither exit the
 * process nor print: a fatal PLplot error returns CONING_EINTERNAL with
 * its message (the stream ended), a PLplot warning likewise after draw.
 * Not reentrant across threads (PLplot is process-wide). In
 * libconing_plot. */
int coning_plot_guarded(void (*draw)(void *), void *ctx, coning_err *err);

#endif
