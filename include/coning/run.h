/* coning/run.h -- the run layer (src/run/), above models and analyses:
 * resolving a deck into a case (the model and analysis registries), running
 * its analysis, and the summary's standard sections. The CLI, the sweep
 * (coning/sweep.h) and the bindings start here; bindings through the
 * opaque coning_runner and the catalogue as JSON text, which need no
 * struct layout and no cJSON (issue 13).
 *
 * Thread safety: the registries and the catalogue are const (any thread).
 * coning_case_setup may run in several threads at once (the units system
 * serialises udunits2 itself). One runner is used by one thread at a time;
 * distinct runners run in parallel (the sweep's cases do), except that an
 * output directory is taken by one run at a time (its lock). */
#ifndef CONING_RUN_H
#define CONING_RUN_H

#include "coning/analysis.h"
#include "coning/deck.h"
#include "coning/err.h"
#include "coning/output.h"
#include "coning/sweep_map.h"
#include "coning/units.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Resolve a deck: model name, parameters, initial conditions, derive(),
 * analysis name and settings, then the analysis's own check(). Nothing is
 * written anywhere. On failure *c is released and err names the deck
 * position (file, line, col) and key where it can. */
int coning_case_setup(coning_case *c, const coning_deck *d,
                      const coning_units *u, coning_err *err);
void coning_case_release(coning_case *c);

/* The analysis registry (src/run/registry.c; the models' is
 * coning_models() in coning/model.h). */
const coning_analysis *const *coning_analyses(void); /* NULL-terminated */
const coning_analysis *coning_analysis_find(const char *name);

/* Run a case's analysis (calls job->c->analysis->run). */
int coning_job_run(coning_job *job, coning_err *err);

/* Write the standard summary sections (tool version, model, analysis,
 * parameters in SI, derived quantities) into s; the CLI does before the
 * run. */
void coning_summary_case(coning_summary *s, const coning_case *c);

/* Protect the files a case reads (its deck, every file-name parameter)
 * from being overwritten by the run's outputs (coning_outdir_protect). */
int coning_case_protect_inputs(coning_outdir *o, const coning_case *c,
                               coning_err *err);

/* ---- the catalogue as data --------------------------------------------
 * Every model (name, cite, doc, parameters with section, type, SI unit,
 * default, range, choices, doc; derived quantities and output columns with
 * SI and display units) or analysis (name, doc, the models it applies to,
 * its `run:` settings) as a JSON array, pretty-printed; malloc'ed (free
 * with coning_free). NULL: out of memory. `coning models --json`. */
char *coning_models_json(void);
char *coning_analyses_json(void);

/* ---- a deck run in-process, behind an opaque handle -------------------- */
typedef struct coning_runner coning_runner;
struct coning_timeseries;

/* Resolve deck d (coning_case_setup: every input error here, with
 * file:line:col and key in err). d and u are borrowed: keep them alive and
 * unchanged while the runner lives. */
int coning_runner_alloc(coning_runner **out, const coning_deck *d,
                        const coning_units *u, coning_err *err);
void coning_runner_free(coning_runner *r); /* accepts NULL */
const char *coning_runner_model(const coning_runner *r);
const char *coning_runner_analysis(const coning_runner *r);
/* Sweeps and maps: worker threads (0: all cores). */
void coning_runner_set_threads(coning_runner *r, int nthreads);
/* Progress reports from the run (fn may be NULL). */
void coning_runner_set_progress(coning_runner *r, coning_progress_fn fn,
                                void *ctx);
/* Non-zero (set from another thread): stop soon (sweeps: CONING_EINTR). */
void coning_runner_set_cancel(coning_runner *r, const volatile int *flag);
/* Output limit in bytes when writing files (default
 * CONING_OUTPUT_LIMIT_DEFAULT; 0: none). */
void coning_runner_set_limit(coning_runner *r, unsigned long long bytes);
/* Keep the run's main time series in memory (coning/timeseries.h). */
int coning_runner_keep_series(coning_runner *r, int keep, coning_err *err);

/* Run. outdir NULL: nothing is written anywhere (results in the summary,
 * the series in memory). Else as `coning run DECK --out outdir`: the
 * output limit checked and the inputs protected before the directory is
 * touched, the files replaced whole (manifest.json), summary.json with
 * "status" and "error"; an input error the analysis finds leaves the
 * directory as it was. The summary (and series) of a failed run --
 * CONING_ENUMERIC: up to the failure -- are kept; after an input error
 * there is no summary. May be called again (a new summary). */
int coning_runner_run(coning_runner *r, const char *outdir, coning_err *err);
/* The last run's summary as JSON text, as in summary.json (NULL before a
 * run or after an input error). Owned by the runner. */
const char *coning_runner_summary(const coning_runner *r);
/* The last run's time series, or NULL (not kept, or the analysis has
 * none). Owned by the runner. */
const struct coning_timeseries *coning_runner_series(const coning_runner *r);

#ifdef __cplusplus
}
#endif
#endif
