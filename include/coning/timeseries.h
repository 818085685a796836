/* coning/timeseries.h -- a run's time series in memory: the columns (name,
 * SI unit, meaning) and the rows, appended sample by sample as the run
 * goes. It is how a binding (the Python package) gets the series without
 * an output directory: give a job one (coning_job.series, or
 * coning_runner_keep_series) and read it after the run -- after a
 * numerical failure too: it then holds every sample up to the failure.
 *
 * Values are SI (the model's output table: coning_quantity.unit), not the
 * display units of the CSV files; the rows are one contiguous row-major
 * block, readable as a numpy array without a copy.
 *
 * Thread safety: one series is filled by one run (one thread); distinct
 * series are independent. Reading while a run appends is not safe. */
#ifndef CONING_TIMESERIES_H
#define CONING_TIMESERIES_H

#include <stddef.h>
#include "coning/err.h"
#include "coning/model.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct coning_timeseries coning_timeseries;

coning_timeseries *coning_timeseries_alloc(void);
void coning_timeseries_free(coning_timeseries *ts); /* accepts NULL */

/* ---- filled by an analysis ------------------------------------------------
 * Start (or restart, dropping any rows) with ncols columns; the texts are
 * copied. docs may be NULL. */
int coning_timeseries_begin(coning_timeseries *ts, size_t ncols,
                            const char *const names[],
                            const char *const units[], const char *const docs[],
                            coning_err *err);
/* The columns t (s) and the model's outputs for derived parameters p (a
 * configurable model's rows: coning_model_outputs) in their SI units, with
 * their display units and scales. */
int coning_timeseries_begin_model(coning_timeseries *ts, const coning_model *m,
                                  const void *p, coning_err *err);
/* Column j's display unit (what the CSV files and summaries show) and
 * display = SI * scale; by default the SI unit and 1. */
int coning_timeseries_set_display(coning_timeseries *ts, size_t j,
                                  const char *unit, double scale,
                                  coning_err *err);
/* One row of ncols values (SI). Amortised O(1); CONING_ENOMEM on failure. */
int coning_timeseries_append(coning_timeseries *ts, const double row[],
                             coning_err *err);
/* The same with the first column t and then n values (n + 1 = ncols). */
int coning_timeseries_append_t(coning_timeseries *ts, double t,
                               const double v[], size_t n, coning_err *err);

/* ---- read by the caller ---------------------------------------------------
 */
size_t coning_timeseries_ncols(const coning_timeseries *ts);
size_t coning_timeseries_nrows(const coning_timeseries *ts);
const char *coning_timeseries_name(const coning_timeseries *ts, size_t j);
const char *coning_timeseries_unit(const coning_timeseries *ts, size_t j);
const char *coning_timeseries_doc(const coning_timeseries *ts, size_t j);
const char *coning_timeseries_display_unit(const coning_timeseries *ts,
                                           size_t j);
double coning_timeseries_display_scale(const coning_timeseries *ts, size_t j);
/* nrows * ncols values, row-major (row i, column j at i * ncols + j); NULL
 * when empty. Valid until the next append, begin or free. */
const double *coning_timeseries_data(const coning_timeseries *ts);

#ifdef __cplusplus
}
#endif
#endif
