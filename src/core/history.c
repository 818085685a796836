/* src/core/history.c -- a bounded, evenly thinned sample history (plots). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "coning/history.h"
#include "coning/limits.h"

struct coning_history {
  size_t width, cap, n;
  size_t stride, count; /* keep offered row count % stride == 0 */
  double *v;            /* cap x width */
};

coning_history *coning_history_alloc(size_t width, size_t cap, double expected)
{
  if (width == 0 || cap < 2) return NULL;
  coning_history *h = calloc(1, sizeof *h);
  if (!h) return NULL;
  h->width = width, h->cap = cap;
  /* never 0 and never an overflowed size_t, whatever expected is (a
   * typo of t_end = 3e18 s, issue 16) */
  h->stride = coning_sample_stride(expected, cap);
  if (!(h->v = malloc(cap * width * sizeof *h->v))) {
    free(h);
    return NULL;
  }
  return h;
}

void coning_history_free(coning_history *h)
{
  if (!h) return;
  free(h->v);
  free(h);
}

void coning_history_add(coning_history *h, const double row[])
{
  if (h->count++ % h->stride) return;
  if (h->n == h->cap) { /* thin to every other row */
    for (size_t k = 0; k < h->cap / 2; k++)
      memcpy(h->v + k * h->width, h->v + 2 * k * h->width,
             h->width * sizeof *h->v);
    h->n = h->cap / 2;
    h->stride *= 2;
    /* this row is kept only if it falls on the doubled stride */
    if ((h->count - 1) % h->stride) return;
  }
  memcpy(h->v + h->n++ * h->width, row, h->width * sizeof *row);
}

size_t coning_history_n(const coning_history *h)
{
  return h->n;
}

const double *coning_history_row(const coning_history *h, size_t i)
{
  return h->v + i * h->width;
}

double *coning_history_columns(const coning_history *h, const double *scale)
{
  const size_t n = h->n, w = h->width;
  double *c = malloc((n ? n : 1) * w * sizeof *c);
  if (!c) return NULL;
  for (size_t j = 0; j < w; j++)
    for (size_t k = 0; k < n; k++)
      c[j * n + k] = h->v[k * w + j] * (scale ? scale[j] : 1.0);
  return c;
}
