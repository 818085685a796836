/* src/core/timeseries.c -- a run's time series in memory
 * (coning/timeseries.h): one growing row-major block (capacity doubled, so
 * an append is amortised O(1) and a numpy view needs no copy). */
#include <stdlib.h>
#include <string.h>
#include "coning/timeseries.h"

struct coning_timeseries {
  size_t ncols, nrows, cap; /* cap: rows allocated */
  char **name, **unit, **doc, **disp;
  double *scale; /* display = SI * scale */
  double *v;
};

coning_timeseries *coning_timeseries_alloc(void)
{
  return calloc(1, sizeof(coning_timeseries));
}

static void drop_columns(coning_timeseries *ts)
{
  for (size_t j = 0; j < ts->ncols; j++) {
    free(ts->name[j]);
    free(ts->unit[j]);
    free(ts->doc[j]);
    free(ts->disp[j]);
  }
  free(ts->name);
  free(ts->unit);
  free(ts->doc);
  free(ts->disp);
  free(ts->scale);
  ts->name = ts->unit = ts->doc = ts->disp = NULL;
  ts->scale = NULL;
  ts->ncols = ts->nrows = 0;
}

void coning_timeseries_free(coning_timeseries *ts)
{
  if (!ts) return;
  drop_columns(ts);
  free(ts->v);
  free(ts);
}

static char *dup_or_empty(const char *s)
{
  return strdup(s ? s : "");
}

int coning_timeseries_begin(coning_timeseries *ts, size_t ncols,
                            const char *const names[],
                            const char *const units[], const char *const docs[],
                            coning_err *err)
{
  drop_columns(ts);
  ts->name = calloc(ncols ? ncols : 1, sizeof *ts->name);
  ts->unit = calloc(ncols ? ncols : 1, sizeof *ts->unit);
  ts->doc = calloc(ncols ? ncols : 1, sizeof *ts->doc);
  ts->disp = calloc(ncols ? ncols : 1, sizeof *ts->disp);
  ts->scale = calloc(ncols ? ncols : 1, sizeof *ts->scale);
  if (!ts->name || !ts->unit || !ts->doc || !ts->disp || !ts->scale) goto nomem;
  ts->ncols = ncols;
  for (size_t j = 0; j < ncols; j++) {
    ts->name[j] = dup_or_empty(names[j]);
    ts->unit[j] = dup_or_empty(units[j]);
    ts->doc[j] = dup_or_empty(docs ? docs[j] : NULL);
    ts->disp[j] = dup_or_empty(units[j]);
    ts->scale[j] = 1.0;
    if (!ts->name[j] || !ts->unit[j] || !ts->doc[j] || !ts->disp[j]) goto nomem;
  }
  /* rows of the old width are dropped with their block */
  ts->cap = 0;
  free(ts->v);
  ts->v = NULL;
  return CONING_OK;
nomem:
  drop_columns(ts);
  return coning_errf(err, CONING_ENOMEM, "time series: out of memory");
}

int coning_timeseries_begin_model(coning_timeseries *ts, const coning_model *m,
                                  const void *p, coning_err *err)
{
  const size_t n = 1 + m->noutputs;
  const char **nm = malloc(3 * n * sizeof *nm);
  coning_quantity *rows =
      m->outputs_for ? calloc(m->noutputs, sizeof *rows) : NULL;
  if (!nm || (m->outputs_for && !rows)) {
    free(nm);
    free(rows);
    return coning_errf(err, CONING_ENOMEM, "time series: out of memory");
  }
  const coning_quantity *q = coning_model_outputs(m, p, rows);
  const char **un = nm + n, **dc = un + n;
  nm[0] = "t", un[0] = "s", dc[0] = "time";
  for (size_t i = 0; i < m->noutputs; i++) {
    nm[1 + i] = q[i].name;
    un[1 + i] = q[i].unit;
    dc[1 + i] = q[i].doc;
  }
  int rc = coning_timeseries_begin(ts, n, nm, un, dc, err);
  for (size_t i = 0; i < m->noutputs && !rc; i++)
    rc = coning_timeseries_set_display(ts, 1 + i, coning_quantity_unit(&q[i]),
                                       q[i].scale, err);
  free(nm);
  free(rows);
  return rc;
}

int coning_timeseries_set_display(coning_timeseries *ts, size_t j,
                                  const char *unit, double scale,
                                  coning_err *err)
{
  if (j >= ts->ncols)
    return coning_errf(err, CONING_EINTERNAL, "time series: no column %zu", j);
  char *d = dup_or_empty(unit);
  if (!d) return coning_errf(err, CONING_ENOMEM, "time series: out of memory");
  free(ts->disp[j]);
  ts->disp[j] = d;
  ts->scale[j] = scale;
  return CONING_OK;
}

static int grow(coning_timeseries *ts, coning_err *err)
{
  size_t cap = ts->cap ? 2 * ts->cap : 1024;
  double *v = realloc(ts->v, cap * (ts->ncols ? ts->ncols : 1) * sizeof *v);
  if (!v) return coning_errf(err, CONING_ENOMEM, "time series: out of memory");
  ts->v = v;
  ts->cap = cap;
  return CONING_OK;
}

int coning_timeseries_append(coning_timeseries *ts, const double row[],
                             coning_err *err)
{
  if (ts->nrows == ts->cap && grow(ts, err)) return err->code;
  memcpy(ts->v + ts->nrows * ts->ncols, row, ts->ncols * sizeof *row);
  ts->nrows++;
  return CONING_OK;
}

int coning_timeseries_append_t(coning_timeseries *ts, double t,
                               const double v[], size_t n, coning_err *err)
{
  if (n + 1 != ts->ncols)
    return coning_errf(err, CONING_EINTERNAL,
                       "time series: %zu values for %zu columns", n + 1,
                       ts->ncols);
  if (ts->nrows == ts->cap && grow(ts, err)) return err->code;
  double *r = ts->v + ts->nrows * ts->ncols;
  r[0] = t;
  memcpy(r + 1, v, n * sizeof *v);
  ts->nrows++;
  return CONING_OK;
}

size_t coning_timeseries_ncols(const coning_timeseries *ts)
{
  return ts->ncols;
}

size_t coning_timeseries_nrows(const coning_timeseries *ts)
{
  return ts->nrows;
}

const char *coning_timeseries_name(const coning_timeseries *ts, size_t j)
{
  return j < ts->ncols ? ts->name[j] : NULL;
}

const char *coning_timeseries_unit(const coning_timeseries *ts, size_t j)
{
  return j < ts->ncols ? ts->unit[j] : NULL;
}

const char *coning_timeseries_doc(const coning_timeseries *ts, size_t j)
{
  return j < ts->ncols ? ts->doc[j] : NULL;
}

const char *coning_timeseries_display_unit(const coning_timeseries *ts,
                                           size_t j)
{
  return j < ts->ncols ? ts->disp[j] : NULL;
}

double coning_timeseries_display_scale(const coning_timeseries *ts, size_t j)
{
  return j < ts->ncols ? ts->scale[j] : 0.0;
}

const double *coning_timeseries_data(const coning_timeseries *ts)
{
  return ts->nrows ? ts->v : NULL;
}
