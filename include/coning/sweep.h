/* coning/sweep.h -- parameter sweeps: the generic `sweep` analysis and the
 * case-parallel runner that other analyses (cone_sweep, cr_map
 * verification) use directly.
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
 * numbers). */
#ifndef CONING_SWEEP_H
#define CONING_SWEEP_H

#include <stddef.h>
#include "coning/aec.h"
#include "coning/analysis.h"
#include "coning/deck.h"
#include "coning/integrate.h"
#include "coning/err.h"
#include "coning/output.h"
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
/* Swept paths (one CSV column each), in column order. */
size_t coning_sweep_plan_npaths(const coning_sweep_plan *p);
const char *coning_sweep_plan_path(const coning_sweep_plan *p, size_t i);
/* Unit of path i's numeric column ("" if none or not numeric). */
const char *coning_sweep_plan_unit(const coning_sweep_plan *p, size_t i);
/* Is path i's column numeric (else the value texts are written)? */
int coning_sweep_plan_numeric(const coning_sweep_plan *p, size_t i);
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

/* Case k as a full deck: a clone of the template with each swept path set
 * to its value (coning_deck_set_path). */
int coning_sweep_case_deck(const coning_sweep_plan *p, const coning_deck *tmpl,
                           size_t k, coning_deck **out, coning_err *err);

/* Resolve and run one deck (coning_case_setup + the analysis, job->out =
 * NULL); results land in s. Thread-safe: the case setup, which parses units
 * (udunits2 is not reentrant), is serialised. */
int coning_sweep_run_deck(const coning_deck *d, const coning_units *u,
                          coning_summary *s, coning_err *err);

/* ---- the case-parallel runner ----------------------------------------- */
/* One case: compute case k into the caller's storage (ctx); return
 * CONING_OK or an error code with err filled. Must be thread-safe for
 * distinct k. */
typedef int (*coning_sweep_case_fn)(void *ctx, size_t k, coning_err *err);
/* Called in a critical section (one at a time) as each case finishes, in
 * completion order, with the case's status and error; a non-zero return
 * (with err filled) stops the remaining cases. */
typedef int (*coning_sweep_done_fn)(void *ctx, size_t k, int status,
                                    const coning_err *case_err,
                                    coning_err *err);

typedef struct {
  int nthreads;                /* 0: omp_get_max_threads() */
  const unsigned char *skip;   /* n flags (may be NULL): already done */
  coning_sweep_done_fn done;   /* may be NULL */
  coning_progress_fn progress; /* may be NULL; called in the critical
                                  section with "12/40 cases, ETA 3 s" */
  void *progress_ctx;
  const char *label; /* progress prefix ("sweep"); may be NULL */
  /* may be NULL; non-zero: start no further case, return CONING_EINTR once
   * the running ones end */
  const volatile int *cancel;
} coning_sweep_opts;

/* Run fn for every k in [0, n) not skipped, OpenMP-parallel over cases
 * (dynamic schedule, OpenBLAS held to one thread). status (n ints, may be
 * NULL) receives each case's return (-1 for skipped ones). Returns CONING_OK
 * once every case has run, whatever their statuses, or the done callback's
 * non-zero return. */
int coning_sweep_map(size_t n, coning_sweep_case_fn fn, void *ctx,
                     const coning_sweep_opts *o, int *status, coning_err *err);

/* Threads coning_sweep_map would use for nthreads (0: all). */
int coning_sweep_threads(int nthreads);

/* ---- the `sweep` analysis --------------------------------------------- */
extern const coning_analysis coning_analysis_sweep;

/* File names in the output directory. */
#define CONING_SWEEP_RESULTS "results.csv"
#define CONING_SWEEP_JOURNAL "sweep_journal.jsonl"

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

/* ---- AE-C coning rate versus cone angle by simulation (seed 000) ------
 * The Fig. 7 curve: integrate Eqs. (11a)-(11c) (model aec_bearing) from an
 * initial cone angle, discard `settle` whole nutation cycles (the interface
 * transient of the start), and fit ln(cycle-mean cone) over the next `fit`
 * cycles (coning/rate.h): the local growth (> 0) or decay (< 0) rate at the
 * cycle-mean cone angle of the window. theta_T and theta_E are the initial
 * cone angles where that rate changes sign (upward, downward), refined by a
 * bracketed root (Illinois regula falsi in ln theta). src/analysis/
 * aec_cone_sweep.c; docs/aec-cone-sweep.md. */
typedef struct {
  int settle_cycles;       /* whole cycles discarded first (default 3) */
  int fit_cycles;          /* cycles in the fit window (default 6) */
  coning_integ_opts integ; /* method, tolerances, dt_out (t0, t_end set) */
  double rtol_theta;       /* relative tolerance of theta_T, theta_E (1e-4) */
  int rotor_cone;          /* coning_aec_sim_fit targets: 0 platform cone
                              angles (default), 1 rotor cone angles */
} coning_aec_sim_opts;
void coning_aec_sim_opts_default(coning_aec_sim_opts *o);

/* One local rate measurement. */
typedef struct {
  double rate;           /* 1/s, > 0 grows */
  double cone_mid;       /* cycle-mean platform cone angle of the window, rad */
  double cone_mid_rotor; /* the same for the rotor axis (Eq. 16's theta), rad */
  double period;         /* mean nutation (coning) period, s */
} coning_aec_sim_point;

/* The local coning rate starting from cone angle theta0 (rad) with p's
 * other initial conditions. p is read only (a private copy carries
 * theta0). On failure pt is all NAN. */
int coning_aec_sim_rate(const coning_aec_params *p, double theta0,
                        const coning_aec_sim_opts *o, coning_aec_sim_point *pt,
                        coning_err *err);

/* Rates at n initial cone angles, in parallel (nthreads, 0: all); case
 * errors in status[i] (CONING_OK or a code; pt[i] NAN), never fatal. */
int coning_aec_sim_curve(const coning_aec_params *p, const double *theta0,
                         size_t n, const coning_aec_sim_opts *o, int nthreads,
                         coning_aec_sim_point *pt, int *status,
                         coning_err *err);

typedef struct {
  /* the sign changes as cycle-mean platform cone angles at the root (the
   * model's `cone` output), rad, NAN if absent */
  double theta_T; /* threshold: rate - to + with cone angle */
  double theta_E; /* equilibrium: rate + to - */
  double theta_T_rotor, theta_E_rotor; /* the same as rotor cone angles */
  double theta0_T, theta0_E; /* the initial cone angles of those runs */
  double rate_max;           /* largest rate on the scan, 1/s */
  double theta_max;          /* where, rad */
  unsigned long nsim;        /* rate evaluations (simulations) used */
  size_t nskipped;           /* scan points without a measurable coning cycle */
} coning_aec_sim_result;

/* Scan ngrid log-spaced initial cone angles in [theta_lo, theta_hi] (in
 * parallel), then refine the first upward and the last downward sign change.
 * theta0 and pt (ngrid each, may be NULL) receive the scan; points with
 * no measurable coning cycle are NAN (r->nskipped). */
int coning_aec_sim_thresholds(const coning_aec_params *p, double theta_lo,
                              double theta_hi, size_t ngrid,
                              const coning_aec_sim_opts *o, int nthreads,
                              coning_aec_sim_result *r, double *theta0,
                              coning_aec_sim_point *pt, coning_err *err);

/* The sign change of the rate nearest the initial cone angle theta_guess
 * (kind 0: theta_T, rate rising; 1: theta_E, rate falling), bracketed by
 * stepping out by factors of 1.3, then refined: *theta0 the initial angle,
 * *at the measurement there (theta0 NAN, CONING_OK: none within a factor
 * of 30). at may be NULL. */
int coning_aec_sim_root(const coning_aec_params *p, int kind,
                        double theta_guess, const coning_aec_sim_opts *o,
                        double *theta0, coning_aec_sim_point *at,
                        unsigned long *nsim, coning_err *err);

/* Copy of p with the interface dissipation c (N m s/rad) and rho-bar set
 * (rho_bar is |rho-bar|; it is given the sign of sigma0, Eq. 6), derived;
 * release with
 * coning_model_aec_bearing.release(out). */
int coning_aec_sim_with_cr(const coning_aec_params *p, double c, double rho_bar,
                           coning_aec_params *out, coning_err *err);

/* Root search (Newton on ln c, ln rho-bar with a parallel finite-difference
 * Jacobian) for the c and rho-bar whose simulated theta_T and theta_E are
 * the targets (rad), starting from (c0, rho_bar0), e.g. the theory's fit.
 * r receives the thresholds at the solution. */
int coning_aec_sim_fit(const coning_aec_params *p, double theta_T,
                       double theta_E, double c0, double rho_bar0,
                       const coning_aec_sim_opts *o, int nthreads, double *c,
                       double *rho_bar, coning_aec_sim_result *r,
                       coning_err *err);

extern const coning_analysis coning_analysis_cone_sweep;

#ifdef __cplusplus
}
#endif
#endif
