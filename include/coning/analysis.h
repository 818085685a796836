/* coning/analysis.h -- the analysis contract (the layer src/analysis/):
 * a case (model + parameters + analysis + settings, resolved from a deck
 * by coning_case_setup, coning/run.h) and the analyses that run on it.
 *
 * An analysis is a const table like a model: its settings (deck section
 * `run:`) are a parameter table over its own settings struct. Every analysis
 * must work with job->out == NULL (results into the summary only, no files):
 * that is how the sweep engine runs it as one case of many.
 *
 * Thread safety: analyses are const tables; a case is read-only once set up
 * and may be shared; a job belongs to one thread (sweeps spawn their own
 * workers). */
#ifndef CONING_ANALYSIS_H
#define CONING_ANALYSIS_H

#include <stddef.h>
#include "coning/deck.h"
#include "coning/err.h"
#include "coning/integrate.h"
#include "coning/limits.h"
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
                    "integration method: auto (the model's choice, else "      \
                    "dop853), dop853 (dense output), or GSL odeiv2's; bsimp, " \
                    "msbdf, rk*imp are implicit"),                             \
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

/* Several processes sharing one sweep (MPI ranks: the CLI under mpirun):
 * the collective operations the sweep needs, supplied by the caller (the
 * CLI's libconing_mpi, src/mpi/), so that libconing links no MPI. Every
 * rank calls each operation the same number of times, in the same order. */
typedef struct {
  int rank, size;
  void *ctx;
  /* the largest v over the ranks, on every rank */
  int (*max)(void *ctx, int v);
  /* rank 0's v, on every rank */
  int (*bcast)(void *ctx, int v);
  /* rank 0 receives every rank's text concatenated in rank order (*all
   * malloc'ed and NUL-terminated, *alllen its length); the other ranks
   * NULL. CONING_OK or an error code (the same on every rank). */
  int (*gather)(void *ctx, const char *text, size_t len, char **all,
                size_t *alllen);
} coning_ranks;

/* The time series an analysis delivers in memory (coning/timeseries.h). */
typedef struct coning_timeseries coning_timeseries;

typedef struct {
  const coning_case *c;
  coning_outdir *out;          /* NULL: results only, no files */
  coning_summary *summary;     /* results go here; never NULL */
  coning_progress_fn progress; /* may be NULL */
  void *progress_ctx;
  int nthreads; /* sweeps: 0 = all cores */
  int resume;   /* sweeps: continue a killed run */
  /* sweeps: split cases across processes (NULL: this process alone) */
  const coning_ranks *ranks;
  /* sweeps, --shard I/N: run only the cases k with k mod nshards == shard
   * and journal them (no results.csv); nshards 0: all cases */
  int shard, nshards;
  /* sweeps, `coning merge`: the output directories of the shards, whose
   * journals together hold every case: results as one run would write */
  const char *const *merge;
  size_t nmerge;
  /* May be NULL. Non-zero (set from another thread, e.g. on SIGINT): stop
   * soon. Sweeps start no further case and return CONING_EINTR with what
   * finished journaled; other analyses run on (the CLI ends them). */
  const volatile int *cancel;
  /* May be NULL. The run's main time series (simulate's timeseries.csv:
   * t and the model's outputs), in SI, sample by sample, files or not. */
  coning_timeseries *series;
} coning_job;

/* ---- sizes checked before they are used (issue 16; coning/limits.h) ---- */
/* Samples of a series over span at interval dt: floor(span / dt) + extra,
 * into *n. CONING_EINPUT (message "file:line:col: key: ...", key the dotted
 * deck path of dt, e.g. "run.dt_out", span_key that of span) unless span
 * >= 0 and dt > 0 are finite and span / dt <= CONING_SAMPLES_MAX. c may be
 * NULL (no deck place in the message). */
int coning_sample_count(const coning_case *c, const char *key,
                        const char *span_key, double span, double dt,
                        size_t extra, size_t *n, coning_err *err);

/* The checks every case with the shared run settings (CONING_RUN_PARAMS)
 * gets after its deck is bound: run.t_end / run.dt_out samples at most
 * CONING_SAMPLES_MAX; run.h_max resolvable at run.t_end (t + h_max > t)
 * and at most CONING_INTEG_MAX_STEPS steps. Called by coning_case_setup. */
int coning_case_check_run(const coning_case *c, coning_err *err);

/* Bytes the case's main series will write (rows t_end / dt_out, or t_end /
 * h_max when every step is written, times 1 + the model's outputs columns
 * of at most 17 characters), or 0 if it has no such series; how (may be
 * NULL) receives the reasoning for a message. A lower bound for analyses
 * that write several series: the output limit is also enforced as files
 * grow. */
double coning_case_output_estimate(const coning_case *c, char *how, size_t len);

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
