/* coning/sweep.h -- parameter sweeps (the run layer, src/run/): the plans
 * a `sweep:` section describes, the case decks, and the generic `sweep`
 * analysis that resolves and runs each (coning/run.h). The case-parallel
 * map it runs them on is core (coning/sweep_map.h).
 *
 * A sweep deck is an ordinary deck with `analysis: sweep` and a `sweep:`
 * section, which names the analysis run for every case (`analysis:`,
 * default simulate) and holds that analysis's settings (`run:`, what its
 * own deck would have at the top). The deck has no top-level `run:` (the
 * sweep's settings are all in `sweep:`). docs/sweep.md has the full syntax:
 *
 *   analysis: sweep
 *   sweep:
 *     analysis: simulate              # per-case analysis
 *     run: { t_end: "120 s" }         # its settings
 *     grid:                           # Cartesian product, first slowest
 *       parameters.c: { from: 0.1, to: 10, n: 5, scale: log }
 *     list:
 *       initial.cone: ["0.1 deg", "0.3 deg"]
 *     cases:                          # explicit points, several paths
 *       - { parameters.beta: 1.75, parameters.gamma: 0.32 }
 *     random:                         # Monte Carlo, `samples` draws
 *       parameters.rho: { dist: normal, mean: 0.07, sd: 0.004 }
 *     samples: 100
 *     seed: 20261212
 *     threads: 0                      # 0: all cores (OMP_NUM_THREADS)
 *     results: [coning_rate_end, cone_final] # optional: columns, in order
 *
 * Case k of a plan with P product points and S samples is product point
 * k / S (row-major over the grid/list/cases axes in deck order, the first
 * axis slowest) and Monte Carlo sample k % S. Draws come from one gsl_rng
 * (mt19937, seeded with `seed`) drawn in sample order when the plan is
 * built, so case k's values never depend on threads, ranks or resumption;
 * sample s uses the same draws at every product point (common random
 * numbers).
 *
 * Thread safety: a plan and a case template are read-only once made and may
 * be shared by the threads running cases; coning_sweep_case_record and
 * coning_sweep_run_deck are thread-safe for distinct cases; the journal
 * functions are reentrant. */
#ifndef CONING_SWEEP_H
#define CONING_SWEEP_H

#include <stddef.h>
#include "coning/analysis.h"
#include "coning/sweep_map.h"
#include "coning/deck.h"
#include "coning/err.h"
#include "coning/output.h"
#include "coning/run.h"
#include "coning/units.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- plans: the cases a `sweep:` section describes ---------------------- */
typedef struct coning_sweep_plan coning_sweep_plan;

/* Parse the `sweep:` section of d (units convert grid end points and
 * distribution parameters given in different units). Errors name
 * file:line:col and the key. */
int coning_sweep_plan_parse(coning_sweep_plan **out, const coning_deck *d,
                            const coning_units *u, coning_err *err);
void coning_sweep_plan_free(coning_sweep_plan *p);

size_t coning_sweep_plan_ncases(const coning_sweep_plan *p);
/* The plan's shape: the points of each grid/list/cases axis in deck order
 * (the first slowest), then the Monte Carlo samples if any; their product
 * is ncases. Writes up to max dimensions into dims and returns how many
 * there are. */
size_t coning_sweep_plan_shape(const coning_sweep_plan *p, size_t *dims,
                               size_t max);
/* Swept paths (one CSV column each), in column order. */
size_t coning_sweep_plan_npaths(const coning_sweep_plan *p);
const char *coning_sweep_plan_path(const coning_sweep_plan *p, size_t i);
/* Unit of path i's numeric column ("" if none or not numeric). */
const char *coning_sweep_plan_unit(const coning_sweep_plan *p, size_t i);
/* Is path i's column numeric (else the value texts are written)? */
int coning_sweep_plan_numeric(const coning_sweep_plan *p, size_t i);
/* The product axes (grid and list entries, and a cases: section, in deck
 * order; case k's product point k / S is row-major over them, the first
 * slowest) and the S Monte Carlo samples (1 without random:). An axis has
 * npaths paths from *path0 on (more than one only for cases:). */
size_t coning_sweep_plan_naxes(const coning_sweep_plan *p);
size_t coning_sweep_plan_axis_size(const coning_sweep_plan *p, size_t a);
size_t coning_sweep_plan_axis_npaths(const coning_sweep_plan *p, size_t a,
                                     size_t *path0);
int coning_sweep_plan_axis_is_cases(const coning_sweep_plan *p, size_t a);
size_t coning_sweep_plan_samples(const coning_sweep_plan *p);
/* Name of the per-case analysis ("simulate"). */
const char *coning_sweep_plan_analysis(const coning_sweep_plan *p);
/* Worker threads the deck asks for (0: all). */
int coning_sweep_plan_threads(const coning_sweep_plan *p);
/* Result names the deck asks for (NULL-terminated), or NULL for all. */
const char *const *coning_sweep_plan_results(const coning_sweep_plan *p);
/* Case k, path i: the text set into the case deck (into buf) and its number
 * in the column unit (NAN if not numeric). */
const char *coning_sweep_plan_value(const coning_sweep_plan *p, size_t k,
                                    size_t i, char *buf, size_t len,
                                    double *num);
/* 64-bit fingerprint of the deck and every case's values: a journal is
 * resumed only by the sweep that wrote it. */
unsigned long long coning_sweep_plan_hash(const coning_sweep_plan *p,
                                          const coning_deck *d);

/* The deck every case starts from: d without its `sweep:` section, with
 * `analysis:` set to the per-case analysis and `run:` taken from
 * `sweep.run:`. It is parsed from YAML text re-emitted from d (the deck
 * API has no way to delete a section), named `name` in messages; *text (if
 * text != NULL) receives that YAML, malloc'ed, which the sweep writes to
 * DIR/sweep_case.yaml so that positions in case errors resolve. */
int coning_sweep_template(const coning_sweep_plan *p, const coning_deck *d,
                          const char *name, coning_deck **out, char **text,
                          coning_err *err);

/* The same for any analysis that drives cases (the design analyses,
 * coning/design.h): d without its `section:` (and without any `sweep:`,
 * `solve:`, `sensitivity:` or `statistics:` section), `analysis:` set to
 * analysis and `run:` taken from `section.run:`. */
int coning_case_template(const coning_deck *d, const char *section,
                         const char *analysis, const char *name,
                         coning_deck **out, char **text, coning_err *err);

/* Case k as a full deck: a clone of the template with each swept path set
 * to its value (coning_deck_set_path). */
int coning_sweep_case_deck(const coning_sweep_plan *p, const coning_deck *tmpl,
                           size_t k, coning_deck **out, coning_err *err);

/* Resolve and run one deck (coning_case_setup + the analysis, job->out =
 * NULL); results land in s. Thread-safe: the case setup, which parses units
 * (udunits2 is not reentrant), is serialised. */
int coning_sweep_run_deck(const coning_deck *d, const coning_units *u,
                          coning_summary *s, coning_err *err);

/* ---- cases run by the caller (bindings: any executor) -------------------
 * A sweep whose cases another scheduler runs (Python's concurrent.futures
 * executors, Dask): each worker resolves and runs case k and returns its
 * journal record; the caller collects the records and asks for the table.
 * results.csv made so is byte for byte the one `coning run` writes, since
 * both are made by the same code from the same records. */

/* Run case k (coning_sweep_case_deck + coning_sweep_run_deck) and return
 * its journal record as one line of JSON text (*record, malloc'ed: free it
 * with coning_free), numbers exact; a failed case is a record too (its
 * code and message), so the return is CONING_OK unless memory ran out.
 * series (may be NULL) receives the case's time series. *status (may be
 * NULL): the case's own status. Thread-safe for distinct k. */
int coning_sweep_case_record(const coning_sweep_plan *p,
                             const coning_deck *tmpl, const coning_units *u,
                             size_t k, struct coning_timeseries *series,
                             int *status, char **record, coning_err *err);
/* results.csv (as `coning run` writes it) from the records of the n cases
 * in case order (record texts; NULL: missing), into *csv (malloc'ed; free
 * with coning_free). CONING_EINPUT for a malformed record. */
int coning_sweep_results_csv(const coning_sweep_plan *p,
                             const char *const *records, size_t n, char **csv,
                             coning_err *err);

/* ---- the `sweep` analysis --------------------------------------------- */
/* File names in the output directory. */
#define CONING_SWEEP_RESULTS "results.csv"
#define CONING_SWEEP_JOURNAL "sweep_journal.jsonl"

/* DIR/results.nc (sweep_nc.c): the results with the sweep's shape -- one
 * dimension per axis for grids and lists without Monte Carlo, else one
 * dimension case. rec[0..n-1] the case records; the ncols result columns
 * with their units and whether each is text. */
int coning_sweep_nc_write(coning_outdir *o, const coning_sweep_plan *p,
                          size_t n, struct cJSON *const *rec, size_t ncols,
                          const char *const names[], const char *const units[],
                          const int text[], coning_err *err);

/* ---- the journal (sweep_journal.c) --------------------------------------
 * Line 1: {"coning_sweep": version, "hash": 16 hex digits, "ncases": n};
 * then one record per finished case: {"case": k, "ok": true, "r": [[name,
 * unit, number or null], ...], "t": [[name, text], ...]} or {"case": k,
 * "ok": false, "code": name, "error": message}. Numbers read back exactly
 * (coning_format_exact). */
struct cJSON *coning_sweep_journal_header(unsigned long long hash,
                                          size_t ncases);
/* One line (no newline) of a record or header, numbers exact; cJSON_free
 * it. NULL: out of memory. */
char *coning_sweep_journal_text(const struct cJSON *rec);
/* NULL if rec is a well-formed record of a sweep of ncases, else why. */
const char *coning_sweep_record_problem(const struct cJSON *rec, size_t ncases);
/* Read journal text (path for messages): the header must carry hash (16
 * hex digits), ncases and this version; records go into rec[case] (ncases
 * slots; the first record of a case wins; the caller frees them). A last
 * line without a newline (torn by a kill) is left out of *good_end, the
 * byte offset after the last whole line. CONING_EINPUT for a foreign or
 * corrupt journal, with its line. */
int coning_sweep_journal_parse(const char *text, size_t len, const char *path,
                               const char *hash, size_t ncases,
                               struct cJSON **rec, size_t *good_end,
                               coning_err *err);

#ifdef __cplusplus
}
#endif
#endif
