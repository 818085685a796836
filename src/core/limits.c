/* src/core/limits.c -- strides, physical bounds and byte sizes computed
 * once, checked (coning/limits.h); the checks that read a case are
 * src/analysis/case_limits.c. */
#include <ctype.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "coning/limits.h"

size_t coning_sample_stride(double ns, size_t cap)
{
  if (cap == 0) cap = 1;
  if (!(ns <= (double)(SIZE_MAX / 2))) return SIZE_MAX / 2;
  const double s = ceil(ns / (double)cap);
  return s >= 1.0 ? (size_t)s : 1;
}

int coning_triangle_violation(double a, double b, double c)
{
  const double s = fabs(a) + fabs(b) + fabs(c), tol = 1e-12 * s;
  if (!isfinite(s)) return 0;
  if (a > b + c + tol) return 0;
  if (b > a + c + tol) return 1;
  if (c > a + b + tol) return 2;
  return -1;
}

double coning_modal_share_excess(const double *x, size_t n, size_t stride,
                                 double total)
{
  double s = 0;
  for (size_t k = 0; k < n; k++)
    s += x[k * stride] * x[k * stride];
  const double share = total > 0 ? s / total : (s > 0 ? INFINITY : 0);
  return share > 1.0 + 1e-3 || !(share == share) ? share : 0;
}

const char *coning_format_bytes(double b, char *buf, size_t len)
{
  if (b >= 1024.0 * 1024 * 1024)
    snprintf(buf, len, "%.3g GiB", b / (1024.0 * 1024 * 1024));
  else if (b >= 1024.0 * 1024)
    snprintf(buf, len, "%.3g MiB", b / (1024.0 * 1024));
  else if (b >= 1024.0)
    snprintf(buf, len, "%.3g KiB", b / 1024.0);
  else
    snprintf(buf, len, "%.0f bytes", b);
  return buf;
}

int coning_parse_bytes(const char *s, unsigned long long *bytes)
{
  if (!strcmp(s, "none") || !strcmp(s, "unlimited")) {
    *bytes = 0;
    return 0;
  }
  char *end;
  if (!isdigit((unsigned char)s[0]) && s[0] != '.') return -1;
  double v = strtod(s, &end);
  double m = 1;
  switch (*end) {
  case 'K':
  case 'k':
    m = 1024.0, end++;
    break;
  case 'M':
    m = 1024.0 * 1024, end++;
    break;
  case 'G':
    m = 1024.0 * 1024 * 1024, end++;
    break;
  case 'T':
    m = 1024.0 * 1024 * 1024 * 1024, end++;
    break;
  default:
    break;
  }
  if (*end == 'i' && m > 1) end++;
  if (*end == 'B' || (*end == 'b' && m == 1)) end++;
  if (*end || !(v * m >= 1) || !(v * m < 1.8e19)) return -1;
  *bytes = (unsigned long long)(v * m);
  return 0;
}
