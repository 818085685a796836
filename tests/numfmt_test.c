/* tests/numfmt_test.c -- coning_fmt_g against glibc's printf("%.*g"): the
 * same characters for every value tried (the CSV files must not change
 * with the formatter). Values: random bit patterns over all exponents,
 * decimal grids like the output times, values at and next to rounding
 * ties, powers of ten and their neighbours, subnormals, extremes, signed
 * zeros and non-finite values. Seeded (GSL's mt19937). */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <string.h>
#include <gsl/gsl_rng.h>
#include "check.h"
#include "core/numfmt.h"

static unsigned long ntried, nbad;

static void one(double v, int prec)
{
  char a[CONING_FMT_G_MAX], b[64];
  size_t n = coning_fmt_g(a, v, prec);
  snprintf(b, sizeof b, "%.*g", prec, v);
  ntried++;
  if (strcmp(a, b) || n != strlen(b)) {
    if (nbad++ < 20)
      fprintf(stderr, "mismatch for %a (prec %d): got \"%s\" (%zu), printf "
                      "\"%s\"\n",
              v, prec, a, n, b);
  }
}

static void all_prec(double v)
{
  for (int p = 1; p <= 17; p++)
    one(v, p);
}

int main(void)
{
  gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(r, 2385);
  /* random bit patterns: every exponent, sign and fraction */
  for (int i = 0; i < 400000; i++) {
    uint64_t u = ((uint64_t)gsl_rng_get(r) << 32) ^ gsl_rng_get(r);
    double v;
    memcpy(&v, &u, sizeof v);
    one(v, 10);
    if (i % 8 == 0) one(v, 1 + (int)gsl_rng_uniform_int(r, 15));
  }
  /* values of the size CSV columns carry, uniformly in log */
  for (int i = 0; i < 400000; i++) {
    double v = pow(10.0, 12 * gsl_rng_uniform(r) - 8) *
               (gsl_rng_uniform(r) < 0.5 ? -1 : 1);
    one(v, 10);
  }
  /* output-time grids: k * dt as the integrator forms them */
  static const double dts[] = {0.02, 0.005, 0.05, 0.5, 0.01, 0.1, 1e-3};
  for (size_t j = 0; j < sizeof dts / sizeof *dts; j++)
    for (int k = 0; k < 20000; k++)
      one(k * dts[j], 10);
  /* at and next to ties of the 10th digit: (d + 1/2) 10^e and neighbours */
  for (int i = 0; i < 100000; i++) {
    double d = 1e9 + (double)gsl_rng_uniform_int(r, 4000000000u) * 2.25;
    int e = (int)gsl_rng_uniform_int(r, 40) - 20;
    double v = (floor(d) + 0.5) * pow(10.0, e - 9);
    one(v, 10);
    one(nextafter(v, INFINITY), 10);
    one(nextafter(v, -INFINITY), 10);
  }
  /* decimal ties that are exact in binary */
  for (int k = 0; k < 4096; k++) {
    all_prec(k + 0.5);
    all_prec((k + 0.5) / 1024.0);
    all_prec(k * 0.125 + 0.0625);
  }
  /* powers of ten, their neighbours, and the 9.99..95 carries */
  for (int e = -320; e <= 308; e++) {
    double v = pow(10.0, e);
    all_prec(v);
    all_prec(nextafter(v, 0));
    all_prec(nextafter(v, INFINITY));
    all_prec(9.9999999995 * v);
    all_prec(9.99999999949 * v);
    all_prec(-9.999999999951 * v);
  }
  /* extremes, subnormals, zeros, non-finite */
  static const double ex[] = {DBL_MAX, -DBL_MAX, DBL_MIN, -DBL_MIN, 4.9e-324,
                              2.2250738585072009e-308, 1.0, -1.0, 0.0, -0.0,
                              1e-5, 9.99999999995e-5, 1e-4, 123456789012.0,
                              0.1, 0.2, 0.3, 1.0 / 3.0, 2.0 / 3.0, M_PI};
  for (size_t i = 0; i < sizeof ex / sizeof *ex; i++)
    all_prec(ex[i]);
  all_prec(NAN), all_prec(-NAN), all_prec(INFINITY), all_prec(-INFINITY);
  gsl_rng_free(r);
  printf("numfmt: %lu values compared, %lu differ\n", ntried, nbad);
  /* the formatter's whole promise is identity with printf: no tolerance */
  CHECK(nbad == 0, "%lu of %lu values formatted differently from printf",
        nbad, ntried);
  return check_report("numfmt");
}
