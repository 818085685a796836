/* coning/analysis.h -- a case (model + parameters + analysis + settings,
 * resolved from a deck) and the analyses that run on it.
 *
 * An analysis is a const table like a model: its settings (deck section
 * `run:`) are a parameter table over its own settings struct. Every analysis
 * must work with job->out == NULL (results into the summary only, no files):
 * that is how the sweep engine runs it as one case of many. */
#ifndef CONING_ANALYSIS_H
#define CONING_ANALYSIS_H

#include <stddef.h>
#include "coning/deck.h"
#include "coning/err.h"
#include "coning/integrate.h"
#include "coning/model.h"
#include "coning/output.h"
#include "coning/units.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct coning_analysis coning_analysis;

/* Integrator settings most analyses share; embed in a settings struct and
 * list CONING_RUN_PARAMS(type, field) in its table. */
typedef struct {
  int method; /* index into coning_integ_methods() */
  double rtol, atol, h0, hmax, hmin, t_end, dt_out;
} coning_run_settings;

#define CONING_RUN_METHODS                                                     \
  "auto|dop853|rk8pd|rkf45|rkck|rk4|rk2|msadams|rk4imp|rk2imp|rk1imp|bsimp|"   \
  "msbdf"

#define CONING_RUN_PARAMS(type, f)                                              \
  {"method",                                                                    \
   "1",                                                                         \
   CONING_ENUM,                                                                 \
   CONING_SEC_SETTINGS,                                                         \
   offsetof(type, f.method),                                                    \
   0,                                                                           \
   0,                                                                           \
   0,                                                                           \
   0,                                                                           \
   CONING_RUN_METHODS,                                                          \
   0,                                                                           \
   0,                                                                           \
   "integration method: auto (the model's choice, else dop853), dop853 "        \
   "(dense output), or GSL odeiv2's; bsimp, msbdf, rk*imp are implicit"},       \
      {"rtol",                                                                  \
       "1",                                                                     \
       CONING_REAL,                                                             \
       CONING_SEC_SETTINGS,                                                     \
       offsetof(type, f.rtol),                                                  \
       1e-10,                                                                   \
       0,                                                                       \
       1,                                                                       \
       CONING_F_GT_MIN,                                                         \
       NULL,                                                                    \
       0,                                                                       \
       0,                                                                       \
       "relative tolerance"},                                                   \
      {"atol",                                                                  \
       "1",                                                                     \
       CONING_REAL,                                                             \
       CONING_SEC_SETTINGS,                                                     \
       offsetof(type, f.atol),                                                  \
       1e-12,                                                                   \
       0,                                                                       \
       1e300,                                                                   \
       0,                                                                       \
       NULL,                                                                    \
       0,                                                                       \
       0,                                                                       \
       "absolute tolerance (state units)"},                                     \
      {"h0",                                                                    \
       "s",                                                                     \
       CONING_REAL,                                                             \
       CONING_SEC_SETTINGS,                                                     \
       offsetof(type, f.h0),                                                    \
       0,                                                                       \
       0,                                                                       \
       1e300,                                                                   \
       0,                                                                       \
       NULL,                                                                    \
       0,                                                                       \
       0,                                                                       \
       "first step (0: automatic)"},                                            \
      {"h_max",                                                                 \
       "s",                                                                     \
       CONING_REAL,                                                             \
       CONING_SEC_SETTINGS,                                                     \
       offsetof(type, f.hmax),                                                  \
       0,                                                                       \
       0,                                                                       \
       1e300,                                                                   \
       0,                                                                       \
       NULL,                                                                    \
       0,                                                                       \
       0,                                                                       \
       "largest step (0: none)"},                                               \
      {"h_min",                                                                 \
       "s",                                                                     \
       CONING_REAL,                                                             \
       CONING_SEC_SETTINGS,                                                     \
       offsetof(type, f.hmin),                                                  \
       0,                                                                       \
       0,                                                                       \
       1e300,                                                                   \
       0,                                                                       \
       NULL,                                                                    \
       0,                                                                       \
       0,                                                                       \
       "step below which integration fails (0: auto)"},                         \
      {"t_end", "s", CONING_REAL, CONING_SEC_SETTINGS, offsetof(type, f.t_end), \
       600.0,   0,   1e300,       CONING_F_GT_MIN,     NULL,                    \
       0,       0,   "end time"},                                               \
  {                                                                             \
    "dt_out", "s", CONING_REAL, CONING_SEC_SETTINGS, offsetof(type, f.dt_out),  \
        0.1, 0, 1e300, 0, NULL, 0, 0, "output interval (0: every step)"         \
  }

/* Fill integrator options from run settings (t0 = 0). */
void coning_run_settings_opts(const coning_run_settings *s,
                              coning_integ_opts *o);

/* A resolved case. Owns p and s; borrows deck. */
typedef struct {
  const coning_model *model;
  void *p; /* model params struct, derived */
  const coning_analysis *analysis;
  void *s; /* analysis settings struct */
  const coning_deck *deck;
  const coning_units *units;
} coning_case;

/* Resolve a deck: model name, parameters, initial conditions, derive(),
 * analysis name and settings, then the analysis's own check(). Nothing is
 * written anywhere. On failure *c is released. */
int coning_case_setup(coning_case *c, const coning_deck *d,
                      const coning_units *u, coning_err *err);
void coning_case_release(coning_case *c);

/* Progress report: fraction done in [0,1] and a short label. */
typedef void (*coning_progress_fn)(void *ctx, double frac, const char *what);

typedef struct {
  const coning_case *c;
  coning_outdir *out;          /* NULL: results only, no files */
  coning_summary *summary;     /* results go here; never NULL */
  coning_progress_fn progress; /* may be NULL */
  void *progress_ctx;
  int nthreads; /* sweeps: 0 = all cores */
  int resume;   /* sweeps: continue a killed run */
  int mpi;      /* sweeps: split cases across MPI ranks */
  /* May be NULL. Non-zero (set from another thread, e.g. on SIGINT): stop
   * soon. Sweeps start no further case and return CONING_EINTR with what
   * finished journaled; other analyses run on (the CLI ends them). */
  const volatile int *cancel;
} coning_job;

struct coning_analysis {
  const char *name; /* "simulate" */
  const char *cite;
  const char *doc;
  const coning_param *settings;
  size_t nsettings;
  size_t settings_size;
  /* Models it applies to, "a|b" (NULL: any model with a rhs). */
  const char *models;
  /* Extra checks across deck, model and settings before anything is
   * written (may be NULL). */
  int (*check)(const coning_case *c, coning_err *err);
  int (*run)(coning_job *job, coning_err *err);
  /* Extra top-level deck sections it reads ("sweep|cases"), or NULL; any
   * other unknown top-level key is an error. */
  const char *sections;
};

const coning_analysis *const *coning_analyses(void); /* NULL-terminated */
const coning_analysis *coning_analysis_find(const char *name);

/* Run a case's analysis (calls job->c->analysis->run). */
int coning_job_run(coning_job *job, coning_err *err);

/* Write the standard summary sections (tool version, model, analysis,
 * parameters in SI, derived quantities) into s. */
void coning_summary_case(coning_summary *s, const coning_case *c);

#ifdef __cplusplus
}
#endif
#endif
