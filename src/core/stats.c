/* stats.c: sample statistics with confidence intervals (coning/stats.h):
 * Student and chi-square intervals for mean and sd, order-statistics
 * intervals for quantiles (binomial ranks), Wilson and Clopper-Pearson for
 * proportions. Distributions from GSL (gsl_cdf_*). */
#include <math.h>
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_statistics_double.h>

#include "coning/stats.h"

static void ci_nan(coning_ci *c)
{
  c->value = c->lo = c->hi = NAN;
}

void coning_stats_mean_sd(const double *x, size_t n, double conf,
                          coning_ci *mean, coning_ci *sd)
{
  ci_nan(mean);
  ci_nan(sd);
  if (n == 0) return;
  /* two passes (GSL's), not the running sum: a result near 1e5 with
   * spread 1e-3 keeps its digits */
  mean->value = gsl_stats_mean(x, 1, n);
  if (n < 2) return;
  const double s = gsl_stats_sd_m(x, 1, n, mean->value);
  const double a = 1 - conf, nu = (double)(n - 1);
  const double t = gsl_cdf_tdist_Pinv(1 - a / 2, nu);
  mean->lo = mean->value - t * s / sqrt((double)n);
  mean->hi = mean->value + t * s / sqrt((double)n);
  sd->value = s;
  sd->lo = s * sqrt(nu / gsl_cdf_chisq_Pinv(1 - a / 2, nu));
  sd->hi = s * sqrt(nu / gsl_cdf_chisq_Pinv(a / 2, nu));
}

void coning_stats_quantile_ranks(size_t n, double p, double conf, size_t *l,
                                 size_t *u)
{
  /* B = #{X_i < xi_p} ~ Bin(n, p); X_(l) <= xi_p < X_(u) iff l <= B < u.
   * l: the largest with P(B <= l - 1) <= a/2; u: the smallest with
   * P(B >= u) <= a/2, so each tail misses with at most a/2. */
  const double a = 1 - conf;
  /* both tails are monotone in r: bisect (O(log n) binomial CDFs) */
  size_t lo = 0, hi = n; /* P(B <= lo - 1) <= a/2 holds at lo (0: vacuous) */
  while (lo < hi) {
    size_t r = lo + (hi - lo + 1) / 2;
    if (gsl_cdf_binomial_P((unsigned)(r - 1), p, (unsigned)n) <= a / 2)
      lo = r;
    else
      hi = r - 1;
  }
  *l = lo;
  lo = 1, hi = n + 1; /* P(B >= hi) <= a/2 holds at hi (n + 1: vacuous) */
  while (lo < hi) {
    size_t r = lo + (hi - lo) / 2;
    if (gsl_cdf_binomial_Q((unsigned)(r - 1), p, (unsigned)n) <= a / 2)
      hi = r;
    else
      lo = r + 1;
  }
  *u = hi;
}

void coning_stats_quantile(const double *sorted, size_t n, double p,
                           double conf, coning_ci *q)
{
  ci_nan(q);
  if (n == 0) return;
  q->value = gsl_stats_quantile_from_sorted_data(sorted, 1, n, p);
  size_t l, u;
  coning_stats_quantile_ranks(n, p, conf, &l, &u);
  if (l >= 1) q->lo = sorted[l - 1];
  if (u <= n) q->hi = sorted[u - 1];
}

void coning_stats_proportion(size_t k, size_t n, double conf, int method,
                             coning_ci *p)
{
  ci_nan(p);
  if (n == 0) return;
  const double a = 1 - conf, nn = (double)n, ph = (double)k / nn;
  p->value = ph;
  if (method == CONING_CI_CLOPPER_PEARSON) {
    p->lo = k == 0 ? 0.0 : gsl_cdf_beta_Pinv(a / 2, (double)k, nn - k + 1);
    p->hi = k == n ? 1.0 : gsl_cdf_beta_Pinv(1 - a / 2, (double)k + 1, nn - k);
    return;
  }
  const double z = gsl_cdf_ugaussian_Pinv(1 - a / 2), z2 = z * z;
  const double c = (ph + z2 / (2 * nn)) / (1 + z2 / nn);
  const double h =
      z / (1 + z2 / nn) * sqrt(ph * (1 - ph) / nn + z2 / (4 * nn * nn));
  p->lo = fmax(0.0, c - h);
  p->hi = fmin(1.0, c + h);
}
