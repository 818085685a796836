/* tests/util.h -- build a case from deck text, integrate it, collect
 * samples. Shared by the model tests. */
#ifndef CONING_TEST_UTIL_H
#define CONING_TEST_UTIL_H
#include <stdlib.h>
#include <string.h>
#include "coning/coning.h"

#define TUNUSED __attribute__((unused))

typedef struct {
  coning_units *u;
  coning_deck *d;
  coning_case c;
  coning_err err;
} tcase;

/* 0 on success; on failure err holds the message. */
TUNUSED static int tcase_open(tcase *t, const char *text)
{
  memset(t, 0, sizeof *t);
  if (!(t->u = coning_units_alloc(&t->err))) return -1;
  if (coning_deck_parse(&t->d, "test.yaml", text, strlen(text), &t->err))
    return -1;
  return coning_case_setup(&t->c, t->d, t->u, &t->err) ? -1 : 0;
}

TUNUSED static void tcase_close(tcase *t)
{
  coning_case_release(&t->c);
  coning_deck_free(t->d);
  coning_units_free(t->u);
}

/* Samples of the model's outputs: rows of (t, out...). */
typedef struct {
  const coning_model *m;
  const void *p;
  void *ws; /* the integrator's model workspace */
  double *v;
  size_t n, cap, w;
} tseries;

TUNUSED static int tseries_cb(double t, const double y[], size_t dim, void *vs)
{
  tseries *s = vs;
  (void)dim;
  if (s->n == s->cap) {
    s->cap = s->cap ? 2 * s->cap : 1024;
    s->v = realloc(s->v, s->cap * s->w * sizeof *s->v);
  }
  double *r = s->v + s->n * s->w;
  r[0] = t;
  s->m->output(t, y, s->p, s->ws, r + 1);
  s->n++;
  return 0;
}

/* Integrate the case's model from its initial state; fills s. */
TUNUSED static int tcase_integrate(tcase *t, const coning_integ_opts *o,
                                   tseries *s, double *y_end,
                                   coning_integ_stats *st)
{
  const coning_model *m = t->c.model;
  size_t dim = coning_model_dim(m, t->c.p);
  double *y0 = calloc(dim, sizeof *y0);
  memset(s, 0, sizeof *s);
  s->m = m, s->p = t->c.p, s->w = 1 + m->noutputs;
  int rc = m->init(t->c.p, y0, &t->err);
  coning_integ *w = rc ? NULL : coning_integ_alloc(m, t->c.p, o, &t->err);
  if (!rc && !w) rc = t->err.code;
  if (w) s->ws = coning_integ_ws(w);
  if (!rc) rc = coning_integ_run(w, y0, tseries_cb, s, y_end, st, &t->err);
  coning_integ_free(w);
  free(y0);
  return rc;
}

/* Column index of an output by name (+1 for the time column). */
TUNUSED static size_t tcol(const coning_model *m, const char *name)
{
  for (size_t i = 0; i < m->noutputs; i++)
    if (!strcmp(m->outputs[i].name, name)) return i + 1;
  return 0;
}

/* Mean period from upward zero crossings of column c (linear
 * interpolation), skipping the first crossing. */
TUNUSED static double tperiod(const tseries *s, size_t c, size_t *ncross)
{
  double first = NAN, last = NAN;
  size_t n = 0;
  for (size_t i = 1; i < s->n; i++) {
    double a = s->v[(i - 1) * s->w + c], b = s->v[i * s->w + c];
    if (a < 0 && b >= 0) {
      double ta = s->v[(i - 1) * s->w], tb = s->v[i * s->w];
      double tc = ta + (tb - ta) * (-a) / (b - a);
      if (n == 0) first = tc;
      last = tc;
      n++;
    }
  }
  if (ncross) *ncross = n;
  return n > 1 ? (last - first) / (double)(n - 1) : NAN;
}
#endif
