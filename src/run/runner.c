/* src/run/runner.c -- a deck run in-process behind an opaque handle
 * (coning/run.h): what `coning run` does without the command line -- the
 * case resolved, the output limit and the inputs guarded, the directory
 * taken only once all input is checked, the summary with its status --
 * plus the summary as text and the time series in memory for bindings.
 * No layout of coning_case or coning_job reaches the caller. */
#include <stdlib.h>
#include <string.h>
#include <cjson/cJSON.h>
#include "coning/clock.h"
#include "coning/limits.h"
#include "coning/report.h"
#include "coning/run.h"
#include "coning/timeseries.h"

struct coning_runner {
  coning_case c;
  int nthreads;
  coning_progress_fn progress;
  void *progress_ctx;
  const volatile int *cancel;
  unsigned long long limit;
  coning_timeseries *series; /* NULL unless kept */
  char *summary;             /* JSON text of the last run */
};

int coning_runner_alloc(coning_runner **out, const coning_deck *d,
                        const coning_units *u, coning_err *err)
{
  *out = NULL;
  coning_runner *r = calloc(1, sizeof *r);
  if (!r) return coning_errf(err, CONING_ENOMEM, "out of memory");
  int rc = coning_case_setup(&r->c, d, u, err);
  if (rc) {
    free(r);
    return rc;
  }
  r->limit = CONING_OUTPUT_LIMIT_DEFAULT;
  *out = r;
  return CONING_OK;
}

void coning_runner_free(coning_runner *r)
{
  if (!r) return;
  coning_case_release(&r->c);
  coning_timeseries_free(r->series);
  free(r->summary);
  free(r);
}

const char *coning_runner_model(const coning_runner *r)
{
  return r->c.model->name;
}

const char *coning_runner_analysis(const coning_runner *r)
{
  return r->c.analysis->name;
}

void coning_runner_set_threads(coning_runner *r, int nthreads)
{
  r->nthreads = nthreads;
}

void coning_runner_set_progress(coning_runner *r, coning_progress_fn fn,
                                void *ctx)
{
  r->progress = fn;
  r->progress_ctx = ctx;
}

void coning_runner_set_cancel(coning_runner *r, const volatile int *flag)
{
  r->cancel = flag;
}

void coning_runner_set_limit(coning_runner *r, unsigned long long bytes)
{
  r->limit = bytes;
}

int coning_runner_keep_series(coning_runner *r, int keep, coning_err *err)
{
  if (!keep) {
    coning_timeseries_free(r->series);
    r->series = NULL;
    return CONING_OK;
  }
  if (!r->series && !(r->series = coning_timeseries_alloc()))
    return coning_errf(err, CONING_ENOMEM, "out of memory");
  return CONING_OK;
}

int coning_case_protect_inputs(coning_outdir *o, const coning_case *c,
                               coning_err *err)
{
  int rc = coning_outdir_protect(o, coning_deck_file(c->deck), err);
  const coning_param *tabs[2] = {c->model->params, c->analysis->settings};
  const size_t ns[2] = {c->model->nparams, c->analysis->nsettings};
  const void *base[2] = {c->p, c->s};
  for (int t = 0; t < 2 && !rc; t++)
    for (size_t i = 0; i < ns[t] && !rc; i++) {
      const coning_param *q = &tabs[t][i];
      if (q->type != CONING_STR || !(q->flags & CONING_F_PATH)) continue;
      rc = coning_outdir_protect(o, (const char *)base[t] + q->offset, err);
    }
  return rc;
}

/* The output estimate against the limit, before anything is touched. */
static int check_limit(const coning_runner *r, coning_err *err)
{
  char how[200], b1[32], b2[32], at[600];
  const double est = coning_case_output_estimate(&r->c, how, sizeof how);
  if (!r->limit || est <= (double)r->limit) return CONING_OK;
  return coning_errf(
      err, CONING_EINPUT,
      "%s: run.dt_out: the run would write about %s (%s), more than the "
      "output limit %s: raise the limit (the CLI's --max-output), or write "
      "fewer samples",
      coning_deck_where_path(r->c.deck, "run.dt_out", at, sizeof at),
      coning_format_bytes(est, b1, sizeof b1), how,
      coning_format_bytes((double)r->limit, b2, sizeof b2));
}

int coning_runner_run(coning_runner *r, const char *outdir, coning_err *err)
{
  free(r->summary);
  r->summary = NULL;
  if (r->series) coning_timeseries_begin(r->series, 0, NULL, NULL, NULL, NULL);
  coning_outdir *out = NULL;
  coning_summary *sum = coning_summary_alloc();
  int rc = sum ? CONING_OK : coning_errf(err, CONING_ENOMEM, "out of memory");
  if (!rc && outdir) {
    if (!(rc = check_limit(r, err)) &&
        (out = coning_outdir_alloc(outdir, err))) {
      coning_outdir_set_limit(out, r->limit);
      /* the same files as `coning run`: columns.json beside every CSV */
      coning_outdir_set_units(out, r->c.units);
      if (!(rc = coning_case_protect_inputs(out, &r->c, err)))
        rc = coning_outdir_begin(out, err); /* all input checked */
    } else if (!rc) {
      rc = err->code;
    }
  }
  if (rc) goto done;
  coning_summary_case(sum, &r->c);
  coning_job job = {.c = &r->c,
                    .out = out,
                    .summary = sum,
                    .progress = r->progress,
                    .progress_ctx = r->progress_ctx,
                    .nthreads = r->nthreads,
                    .cancel = r->cancel,
                    .series = r->series};
  const double t0 = coning_clock();
  rc = coning_job_run(&job, err);
  if (rc == CONING_EINPUT) {
    /* an input error the analysis found: the directory as it was */
    if (out) coning_outdir_abandon(out);
    goto done;
  }
  cJSON *js = coning_summary_json(sum);
  cJSON_AddNumberToObject(js, "wall_s", coning_clock() - t0);
  cJSON_AddStringToObject(js, "status", rc ? coning_err_name(rc) : "ok");
  if (rc) cJSON_AddStringToObject(js, "error", err->msg);
  if (out) {
    coning_err werr;
    coning_err_clear(&werr);
    int wrc =
        coning_report_write(out, &r->c, js, NULL, coning_clock() - t0, &werr);
    if (!wrc) wrc = coning_summary_write(sum, out, "summary.json", &werr);
    if (!wrc)
      wrc = coning_outdir_finish(out, rc ? coning_err_name(rc) : "ok", &werr);
    else
      coning_outdir_finish(out, rc ? coning_err_name(rc) : "io", NULL);
    if (wrc && !rc) {
      *err = werr;
      rc = werr.code;
    }
  }
  r->summary = coning_summary_text(sum);
  if (!r->summary && !rc) rc = coning_errf(err, CONING_ENOMEM, "out of memory");
done:
  coning_summary_free(sum);
  coning_outdir_free(out);
  return rc;
}

const char *coning_runner_summary(const coning_runner *r)
{
  return r->summary;
}

const coning_timeseries *coning_runner_series(const coning_runner *r)
{
  return r->series && coning_timeseries_ncols(r->series) ? r->series : NULL;
}
