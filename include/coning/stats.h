/* coning/stats.h -- statistics of a Monte Carlo sample with confidence
 * intervals (core, src/core/stats.c), as the `statistics` analysis
 * (coning/design.h) reports them for every result of a sweep's cases:
 *
 *   mean  sample mean, CI mean +- t_{n-1} s/sqrt(n) (Student: exact for a
 *         normal result, asymptotic otherwise);
 *   sd    sample standard deviation (n - 1), CI from chi-square with n - 1
 *         degrees of freedom (exact for a normal result only: it is
 *         sensitive to the tails, docs/design.md);
 *   q_p   sample quantile (linear interpolation between order statistics,
 *         Hyndman-Fan type 7, gsl_stats_quantile_from_sorted_data), CI
 *         between two order statistics X_(l) <= xi_p <= X_(u) chosen from
 *         the binomial distribution of the count below xi_p: distribution
 *         free, coverage >= the level (NAN where no order statistic is far
 *         enough out: too few samples for that quantile and level);
 *   P(x > limit)  k/n with the Wilson score interval (coverage close to
 *         the level) or the Clopper-Pearson interval (exact binomial
 *         tails, coverage >= the level).
 *
 * Non-finite values (failed cases) are not in the sample; n counts the
 * finite ones.
 *
 * Thread safety: reentrant (pure functions of the caller's sample). */
#ifndef CONING_STATS_H
#define CONING_STATS_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
  double value, lo, hi; /* estimate and confidence interval */
} coning_ci;

enum { CONING_CI_WILSON = 0, CONING_CI_CLOPPER_PEARSON = 1 };

/* Mean and sd with their CIs at level conf (0 < conf < 1) of x[0..n-1]
 * (NAN for n < 2). */
void coning_stats_mean_sd(const double *x, size_t n, double conf,
                          coning_ci *mean, coning_ci *sd);

/* Quantile p of sorted[0..n-1] (ascending) with its order-statistics CI. */
void coning_stats_quantile(const double *sorted, size_t n, double p,
                           double conf, coning_ci *q);

/* Ranks (1-based) l, u of the order statistics bounding quantile p at
 * level conf: P(X_(l) <= xi_p <= X_(u)) >= conf; 0 or n + 1 where none. */
void coning_stats_quantile_ranks(size_t n, double p, double conf, size_t *l,
                                 size_t *u);

/* Proportion k/n and its CI (method CONING_CI_*). */
void coning_stats_proportion(size_t k, size_t n, double conf, int method,
                             coning_ci *p);

#ifdef __cplusplus
}
#endif
#endif
