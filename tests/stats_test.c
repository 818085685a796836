/* tests/stats_test.c -- src/core/stats.c: the confidence intervals the
 * `statistics` analysis reports, against closed forms and by their
 * coverage over many independent samples (seeds) of known distributions.
 *
 * Coverage tolerances: over R = 4000 repetitions the observed coverage of
 * an interval with true coverage c has sd sqrt(c (1 - c)/R) = 0.0034 at
 * c = 0.95; we allow 4 sd (0.014), a false alarm once in ~16 000 runs, and
 * every stream is seeded, so a run is repeatable. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include "check.h"
#include "coning/stats.h"

enum { R = 4000 };
static const double TOL = 4 * 0.00345; /* 4 sd of a coverage at 0.95 */

static int cmp(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* A linear result y = a + b x of a normal x: the sample mean and sd of y
 * are a + b mean(x) and |b| sd(x) to rounding; the Student and chi-square
 * intervals of a normal sample cover at their level exactly. */
static void test_normal(void)
{
  gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
  const size_t n = 40;
  const double mu = 0.4 * 7.85, sig = 0.4 * 0.5; /* y = 0.4 p */
  double x[40], y[40];
  size_t cm = 0, cs = 0, cq[3] = {0, 0, 0};
  const double ps[3] = {0.1, 0.5, 0.9};
  for (int rep = 0; rep < R; rep++) {
    gsl_rng_set(r, 1000 + (unsigned long)rep);
    for (size_t i = 0; i < n; i++) {
      x[i] = 7.85 + gsl_ran_gaussian(r, 0.5);
      y[i] = 0.4 * x[i];
    }
    coning_ci m, s, mx, sx;
    coning_stats_mean_sd(y, n, 0.95, &m, &s);
    coning_stats_mean_sd(x, n, 0.95, &mx, &sx);
    if (rep == 0) {
      /* linear: exact to a few ulps of the sums (n = 40 terms) */
      CHECK_REL(m.value, 0.4 * mx.value, 1e-14);
      CHECK_REL(s.value, 0.4 * sx.value, 1e-13);
      CHECK(m.lo < m.value && m.value < m.hi, "mean inside its CI");
    }
    cm += m.lo <= mu && mu <= m.hi;
    cs += s.lo <= sig && sig <= s.hi;
    qsort(y, n, sizeof *y, cmp);
    for (int q = 0; q < 3; q++) {
      coning_ci c;
      coning_stats_quantile(y, n, ps[q], 0.95, &c);
      const double truth = mu + sig * gsl_cdf_ugaussian_Pinv(ps[q]);
      cq[q] += c.lo <= truth && truth <= c.hi;
    }
  }
  CHECK_ABS((double)cm / R, 0.95, TOL);
  CHECK_ABS((double)cs / R, 0.95, TOL);
  /* order-statistics intervals are conservative (coverage >= 0.95, and
   * by less than the binomial's granularity: at n = 40 the exact coverage
   * of the chosen ranks, computed below, is what they must show) */
  for (int q = 0; q < 3; q++) {
    size_t l, u;
    coning_stats_quantile_ranks(n, ps[q], 0.95, &l, &u);
    /* P(l <= B < u), B ~ Bin(n, p) */
    double exact = gsl_cdf_binomial_P((unsigned)(u - 1), ps[q], n) -
                   (l ? gsl_cdf_binomial_P((unsigned)(l - 1), ps[q], n) : 0);
    CHECK(exact >= 0.95, "quantile %g: ranks [%zu, %zu] cover %g < 0.95", ps[q],
          l, u, exact);
    const double sd = sqrt(exact * (1 - exact) / R);
    CHECK_ABS((double)cq[q] / R, exact, 4 * sd + 1e-12);
  }
  gsl_rng_free(r);
}

/* The ranks against a direct sum of binomial probabilities. */
static void test_ranks(void)
{
  const size_t ns[] = {10, 57, 400};
  const double ps[] = {0.05, 0.5, 0.95};
  for (int a = 0; a < 3; a++)
    for (int b = 0; b < 3; b++) {
      const size_t n = ns[a];
      const double p = ps[b];
      size_t l, u;
      coning_stats_quantile_ranks(n, p, 0.9, &l, &u);
      /* lower: largest l with P(B <= l - 1) <= 0.05 */
      double cdf = 0;
      size_t want_l = 0;
      for (size_t r = 1; r <= n; r++) {
        cdf += gsl_ran_binomial_pdf((unsigned)(r - 1), p, (unsigned)n);
        if (cdf <= 0.05 * (1 + 1e-12))
          want_l = r;
        else
          break;
      }
      double tail = 0;
      size_t want_u = n + 1;
      for (size_t r = n; r >= 1; r--) {
        tail += gsl_ran_binomial_pdf((unsigned)r, p, (unsigned)n);
        if (tail <= 0.05 * (1 + 1e-12))
          want_u = r;
        else
          break;
      }
      CHECK(l == want_l && u == want_u,
            "n %zu p %g: ranks [%zu, %zu], want [%zu, %zu]", n, p, l, u, want_l,
            want_u);
    }
}

/* Exceedance P(x > L) of a normal x: a closed form (1 - Phi); Wilson close
 * to its level, Clopper-Pearson at least at it. */
static void test_exceed(void)
{
  gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
  const size_t n = 150;
  const double L = 1.3; /* x ~ N(0, 1): P = 1 - Phi(1.3) = 0.0968 */
  const double P = gsl_cdf_ugaussian_Q(L);
  size_t cw = 0, cc = 0;
  for (int rep = 0; rep < R; rep++) {
    gsl_rng_set(r, 50000 + (unsigned long)rep);
    size_t k = 0;
    for (size_t i = 0; i < n; i++)
      k += gsl_ran_gaussian(r, 1.0) > L;
    coning_ci w, c;
    coning_stats_proportion(k, n, 0.95, CONING_CI_WILSON, &w);
    coning_stats_proportion(k, n, 0.95, CONING_CI_CLOPPER_PEARSON, &c);
    cw += w.lo <= P && P <= w.hi;
    cc += c.lo <= P && P <= c.hi;
  }
  /* Wilson's coverage oscillates around the level with n p (here within
   * about 0.01 of it, Brown, Cai & DasGupta 2001, Fig. 4): 0.95 +- (0.01 +
   * 4 sd) */
  CHECK_ABS((double)cw / R, 0.95, 0.01 + TOL);
  CHECK((double)cc / R >= 0.95 - TOL, "Clopper-Pearson covers %g",
        (double)cc / R);
  /* closed forms: k = 0 has the CP upper end 1 - (a/2)^(1/n) and Wilson
   * [0, z^2/(n + z^2)] */
  coning_ci c0, w0;
  coning_stats_proportion(0, 20, 0.95, CONING_CI_CLOPPER_PEARSON, &c0);
  CHECK_REL(c0.hi, 1 - pow(0.025, 1.0 / 20), 1e-10);
  CHECK(c0.lo == 0 && c0.value == 0, "k = 0: lower end 0");
  coning_stats_proportion(0, 20, 0.95, CONING_CI_WILSON, &w0);
  const double z = gsl_cdf_ugaussian_Pinv(0.975);
  CHECK_REL(w0.hi, z * z / (20 + z * z), 1e-12);
  gsl_rng_free(r);
}

static void test_small(void)
{
  coning_ci m, s, q;
  double one = 3.0;
  coning_stats_mean_sd(&one, 1, 0.95, &m, &s);
  CHECK(m.value == 3 && isnan(m.lo) && isnan(s.value), "n = 1: mean only");
  coning_stats_mean_sd(NULL, 0, 0.95, &m, &s);
  CHECK(isnan(m.value), "n = 0: nothing");
  /* too few samples for a 95 % interval on the 0.99 quantile: open */
  double v[10] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  coning_stats_quantile(v, 10, 0.99, 0.95, &q);
  CHECK(isnan(q.hi) && q.value > 9, "q0.99 of 10: no upper end, got %g", q.hi);
  coning_stats_quantile(v, 10, 0.5, 0.95, &q);
  CHECK(q.value == 5.5 && q.lo == 2 && q.hi == 9,
        "median of 1..10: 5.5 in [X(2), X(9)], got %g [%g, %g]", q.value, q.lo,
        q.hi);
}

int main(void)
{
  gsl_set_error_handler_off();
  test_small();
  test_ranks();
  test_normal();
  test_exceed();
  return check_report("stats_test");
}
