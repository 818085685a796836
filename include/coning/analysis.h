/* coning/analysis.h -- the analysis contract (the layer src/analysis/):
 * a case (model + parameters + analysis + settings, resolved from a deck
 * by coning_case_setup, coning/run.h) and the analyses that run on it.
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
#include "coning/sweep_map.h"
#include "coning/units.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct coning_analysis coning_analysis;

/* Integrator settings most analyses share; embed in a settings struct and
 * list CONING_RUN_PARAMS(type, field) in its table. */
typedef struct {
  int method; /* index into CONING_INTEG_CHOICES (coning_integ_method_name) */
  double rtol, atol, h0, hmax, hmin, t_end, dt_out;
} coning_run_settings;

#define CONING_RUN_PARAMS(S, f)                                                \
  CONING_PARAM_ENUM(CONING_SEC_SETTINGS, S, f.method, "method",                \
                    CONING_INTEG_CHOICES, 0,                                   \
                    "integration method (GSL odeiv2); bsimp, msbdf, rk*imp "   \
                    "are implicit"),                                           \
      CONING_PARAM_REAL(CONING_SEC_SETTINGS, S, f.rtol, "rtol", "1", 1e-10, 0, \
                        1, CONING_F_GT_MIN, "relative tolerance"),             \
      CONING_PARAM_REAL(CONING_SEC_SETTINGS, S, f.atol, "atol", "1", 1e-12, 0, \
                        1e300, 0, "absolute tolerance (state units)"),         \
      CONING_PARAM_REAL(CONING_SEC_SETTINGS, S, f.h0, "h0", "s", 0, 0, 1e300,  \
                        0, "first step (0: automatic)"),                       \
      CONING_PARAM_REAL(CONING_SEC_SETTINGS, S, f.hmax, "h_max", "s", 0, 0,    \
                        1e300, 0, "largest step (0: none)"),                   \
      CONING_PARAM_REAL(CONING_SEC_SETTINGS, S, f.hmin, "h_min", "s", 0, 0,    \
                        1e300, 0,                                              \
                        "step below which integration fails (0: auto)"),       \
      CONING_PARAM_REAL(CONING_SEC_SETTINGS, S, f.t_end, "t_end", "s", 600.0,  \
                        0, 1e300, CONING_F_GT_MIN, "end time"),                \
      CONING_PARAM_REAL(CONING_SEC_SETTINGS, S, f.dt_out, "dt_out", "s", 0.1,  \
                        0, 1e300, 0, "output interval (0: every step)")

/* Fill integrator options from run settings (t0 = 0). */
void coning_run_settings_opts(const coning_run_settings *s,
                              coning_integ_opts *o);

/* A resolved case (coning_case_setup, coning/run.h). Owns p, s and the
 * store; borrows deck and units. An analysis reads it only. */
typedef struct {
  const coning_model *model;
  void *p; /* model params struct, derived */
  const coning_analysis *analysis;
  void *s; /* analysis settings struct */
  const coning_deck *deck;
  const coning_units *units;
  coning_store *store; /* immutable data derive() loaded (appendages) */
} coning_case;

typedef struct {
  const coning_case *c;
  coning_outdir *out;          /* NULL: results only, no files */
  coning_summary *summary;     /* results go here; never NULL */
  coning_progress_fn progress; /* may be NULL */
  void *progress_ctx;
  int nthreads; /* sweeps: 0 = all cores */
  int resume;   /* sweeps: continue a killed run */
  int mpi;      /* sweeps: split cases across MPI ranks */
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

#ifdef __cplusplus
}
#endif
#endif
