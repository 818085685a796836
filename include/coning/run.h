/* coning/run.h -- the run layer (src/run/), above models and analyses:
 * resolving a deck into a case (the model and analysis registries), running
 * its analysis, and the summary's standard sections. The CLI, the sweep
 * (coning/sweep.h) and the bindings start here. */
#ifndef CONING_RUN_H
#define CONING_RUN_H

#include "coning/analysis.h"
#include "coning/deck.h"
#include "coning/err.h"
#include "coning/output.h"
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

#ifdef __cplusplus
}
#endif
#endif
