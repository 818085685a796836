/* coning/design.h -- design and uncertainty on any analysis (the run
 * layer, src/run/design*.c): three analyses that drive deck cases through
 * the sweep engine's case runner (coning/sweep.h) the way a sweep does,
 * each with its own top-level section beside the case's deck. docs/design.md
 * has the full syntax and the statistics' definitions.
 *
 *   analysis: solve           # parameters that make results reach targets
 *   solve:
 *     analysis: simulate      # per-case analysis (default simulate)
 *     run: { t_end: "600 s" } # its settings
 *     vary:                   # unknowns: deck paths with bounds (SI or units)
 *       parameters.c: { min: 1, max: 100, scale: log, start: 20 }
 *     target:                 # result: value, or { value, tol, scale: log }
 *       coning_rate_end: 0
 *     # or  minimize: NAME  /  maximize: NAME  (gsl_multimin in the bounds)
 *     xtol: 1e-6              # relative tolerance on the unknowns
 *     max_iter: 50
 *     step: 1e-4              # Jacobian step, relative (on ln x absolute)
 *
 *   analysis: sensitivity     # derivatives at the deck's point
 *   sensitivity:
 *     analysis: derive        # any analysis; derive = derived quantities
 *     parameters: [parameters.kappa, parameters.sigma]
 *     results: [tau1_eq19]
 *     step: 1e-3              # relative step h (checked against h/2)
 *
 *   analysis: statistics      # Monte Carlo statistics of a random: sweep
 *   sweep: { analysis: simulate, random: {...}, samples: 4000, seed: 1 }
 *   statistics:
 *     results: [cone_final]
 *     confidence: 0.95
 *     quantiles: [0.05, 0.5, 0.95]
 *     exceed: { cone_final: "1 deg" }   # P(result > limit)
 *     interval: wilson        # or clopper_pearson
 *     stop: { cone_final.exceed: 0.02 } # full CI widths; batch: cases/check
 *
 * One unknown: Brent in [min, max] (the two ends run in parallel); n
 * unknowns and n targets: gsl_multiroot hybridsj with a forward-difference
 * Jacobian whose n columns run in parallel; minimize/maximize:
 * Nelder-Mead (coning/solve.h). Every model run is a row of DIR/solve.csv,
 * written also when the search fails (exit 3). Statistics: coning/stats.h.
 *
 * Thread safety: the analyses run their cases on the sweep engine's
 * threads (coning_sweep_map); the tables are const; no static state. */
#ifndef CONING_DESIGN_H
#define CONING_DESIGN_H

#include "coning/analysis.h"

#ifdef __cplusplus
extern "C" {
#endif

extern const coning_analysis coning_analysis_solve;
extern const coning_analysis coning_analysis_sensitivity;
extern const coning_analysis coning_analysis_statistics;
extern const coning_analysis coning_analysis_derive;

#ifdef __cplusplus
}
#endif
#endif
