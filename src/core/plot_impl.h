/* src/core/plot_impl.h -- the PLplot guard of plot.c, for its test. Not
 * installed. */
#ifndef CONING_PLOT_IMPL_H
#define CONING_PLOT_IMPL_H
#include "coning/err.h"

/* Run draw(ctx), which calls PLplot, so that PLplot can neither exit the
 * process nor print: a fatal PLplot error returns CONING_EINTERNAL with
 * its message (the stream ended), a PLplot warning likewise after draw.
 * Not reentrant across threads (PLplot is process-wide). */
int coning_plot_guarded(void (*draw)(void *), void *ctx, coning_err *err);

#endif
