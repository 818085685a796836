/* coning/history.h -- a sample history for plots: the rows an analysis
 * keeps of a run (time and a few values) in bounded memory, however long
 * the run.
 *
 * Thread safety: one history per thread (appending changes it); distinct
 * histories are independent. */
#ifndef CONING_HISTORY_H
#define CONING_HISTORY_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Rows of `width` values, at most cap (>= 2) of them: every stride-th row
 * offered is kept, stride starting at ceil(expected/cap) (1 for expected
 * <= cap, e.g. 0 when the length of the run is not known); when the
 * history is full, every other row is dropped and the stride doubles, so
 * a run of any length fits and stays evenly thinned. */
typedef struct coning_history coning_history;
coning_history *coning_history_alloc(size_t width, size_t cap, double expected);
void coning_history_free(coning_history *h); /* accepts NULL */
/* Offer a row (width values); allocates nothing. */
void coning_history_add(coning_history *h, const double row[]);
size_t coning_history_n(const coning_history *h);
/* Row i (width values). */
const double *coning_history_row(const coning_history *h, size_t i);
/* The rows column by column, cols[j * n + k] = value j of row k, times
 * scale[j] (NULL: 1): a new array of width * n (free() it), NULL if out of
 * memory. */
double *coning_history_columns(const coning_history *h, const double *scale);

#ifdef __cplusplus
}
#endif
#endif
