/* src/core/numfmt.c -- "%.Pg" for doubles without printf.
 *
 * printf's %g (C11 7.21.6.1): round v to P significant digits; with X the
 * decimal exponent of the result, use %f-style with P-1-X decimals if
 * -4 <= X < P, else %e-style with P-1; then drop trailing zeros of the
 * fraction and a point left alone. glibc rounds the exact binary value
 * (in the current rounding mode, round-to-nearest here), so the digits are
 * those of round(|v| 10^(P-1-X)).
 *
 * Fast path: m = |v| 10^(P-1-X) with X estimated from the binary exponent.
 * For P <= 12 and |P-1-X| <= 22 in double: 10^k is exact, so m carries one
 * rounding (|error| < 10^P 2^-53, 1.1e-6 at P = 10). Otherwise in long
 * double (x87 extended: 64-bit significand; 10^k exact for |k| <= 27, else
 * up to 13 roundings): |error| < 10^P 2^-60. If m's fraction lies within a
 * band of one half wider than that error, the rounding direction is not
 * certain and snprintf decides; so does everything on platforms whose long
 * double is not wider than double, outside the double path. */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include "core/numfmt.h"

static const double p10d[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

static const long double p10[28] = {
    1e0L,  1e1L,  1e2L,  1e3L,  1e4L,  1e5L,  1e6L,  1e7L,  1e8L,  1e9L,
    1e10L, 1e11L, 1e12L, 1e13L, 1e14L, 1e15L, 1e16L, 1e17L, 1e18L, 1e19L,
    1e20L, 1e21L, 1e22L, 1e23L, 1e24L, 1e25L, 1e26L, 1e27L};

/* a * 10^k in long double: |k| <= 27 one rounding (2^-64), else up to 13 */
static long double scale10l(long double a, int k)
{
  if (k >= 0) {
    while (k > 27)
      a *= p10[27], k -= 27;
    return a * p10[k];
  }
  k = -k;
  while (k > 27)
    a /= p10[27], k -= 27;
  return a / p10[k];
}

static size_t fallback(char *buf, double v, int prec)
{
  int n = snprintf(buf, CONING_FMT_G_MAX, "%.*g", prec, v);
  return n > 0 ? (size_t)n : 0;
}

/* The prec-digit integer d = round(a 10^(prec-1-x)) and x, the decimal
 * exponent of the rounded value; 0 if undecided (then snprintf). */
static int digits(double a, int prec, int64_t *d_out, int *x_out)
{
  uint64_t bits;
  memcpy(&bits, &a, sizeof bits);
  const int e2 = (int)((bits >> 52) & 0x7ff) - 1023;
  /* floor(log10 a) or one less: floor(e2 log10 2) (78913 / 2^18) */
  int x = e2 * 78913 >> 18;
  if (e2 == -1023) x = (int)floor(log10(a)); /* subnormal */
  for (int tries = 0; tries < 3; tries++) {
    const int k = prec - 1 - x;
    double m, lo = p10d[prec - 1], hi = p10d[prec], band;
    if (prec <= 12 && k >= -22 && k <= 22) {
      /* one rounding of 2^-53: |error| < 10^P 2^-53; 16 of those */
      m = k >= 0 ? a * p10d[k] : a / p10d[-k];
      band = hi * 0x1p-49;
    } else {
#if LDBL_MANT_DIG >= 64
      const long double ml = scale10l(a, k);
      if (ml < lo) {
        x--;
        continue;
      }
      if (ml >= hi) {
        x++;
        continue;
      }
      const long double fl = floorl(ml), fr = ml - fl;
      /* error < 10^P 2^-60 (8.7e-4 at P = 15); band 2e-3 */
      if (fabsl(fr - 0.5L) < 2e-3L) return 0;
      *d_out = (int64_t)fl + (fr > 0.5L);
      *x_out = x;
      return 1;
#else
      return 0;
#endif
    }
    if (m < lo) {
      x--;
      continue;
    }
    if (m >= hi) {
      x++;
      continue;
    }
    const int64_t di = (int64_t)m; /* m > 0, < 2^53: truncation is floor */
    const double fr = m - (double)di;
    if (fabs(fr - 0.5) < band) return 0;
    *d_out = di + (fr > 0.5);
    *x_out = x;
    return 1;
  }
  return 0;
}

size_t coning_fmt_g(char *buf, double v, int prec)
{
  if (prec < 1 || prec > 15 || !isfinite(v)) return fallback(buf, v, prec);
  char *o = buf;
  if (signbit(v)) *o++ = '-';
  const double a = fabs(v);
  if (a == 0) {
    *o++ = '0';
    *o = 0;
    return (size_t)(o - buf);
  }
  int64_t d;
  int x;
  if (!digits((double)a, prec, &d, &x)) return fallback(buf, v, prec);
  if (d >= (int64_t)p10d[prec]) d /= 10, x++; /* 9.99..5 rounded up */
  /* the prec digits of d, most significant first */
  static const char pairs[] =
      "00010203040506070809101112131415161718192021222324"
      "25262728293031323334353637383940414243444546474849"
      "50515253545556575859606162636465666768697071727374"
      "75767778798081828384858687888990919293949596979899";
  char dig[16];
  int i = prec - 1;
  uint64_t u = (uint64_t)d;
  /* four digits per division of the dependent chain, two pairs each */
  for (; i >= 3; i -= 4) {
    const uint64_t q = u / 10000, r = u - q * 10000, r1 = r / 100;
    const uint64_t r0 = r - r1 * 100;
    u = q;
    memcpy(dig + i - 1, pairs + 2 * r0, 2);
    memcpy(dig + i - 3, pairs + 2 * r1, 2);
  }
  for (; i > 0; i -= 2, u /= 100)
    memcpy(dig + i - 1, pairs + 2 * (u % 100), 2);
  if (i == 0) dig[0] = (char)('0' + u % 10);
  int nd = prec; /* significant digits once trailing zeros are dropped */
  while (nd > 1 && dig[nd - 1] == '0')
    nd--;
  if (x >= -4 && x < prec) {
    if (x < 0) { /* 0.000ddd */
      *o++ = '0', *o++ = '.';
      for (int i = 0; i < -x - 1; i++)
        *o++ = '0';
      memcpy(o, dig, (size_t)nd), o += nd;
    } else {
      const int ni = x + 1; /* digits before the point */
      memcpy(o, dig, (size_t)ni), o += ni;
      if (nd > ni) {
        *o++ = '.';
        memcpy(o, dig + ni, (size_t)(nd - ni)), o += nd - ni;
      }
    }
  } else {
    *o++ = dig[0];
    if (nd > 1) {
      *o++ = '.';
      memcpy(o, dig + 1, (size_t)(nd - 1)), o += nd - 1;
    }
    *o++ = 'e';
    *o++ = x < 0 ? '-' : '+';
    int ex = x < 0 ? -x : x;
    if (ex >= 100) *o++ = (char)('0' + ex / 100);
    *o++ = (char)('0' + ex / 10 % 10);
    *o++ = (char)('0' + ex % 10);
  }
  *o = 0;
  return (size_t)(o - buf);
}
