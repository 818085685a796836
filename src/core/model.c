/* src/core/model.c -- parameter-table helpers shared by every model, the
 * case's store of immutable data, workspaces outside an integrator and the
 * steady-motion helpers. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "coning/model.h"

const coning_param *coning_param_find(const coning_param *tab, size_t n,
                                      int section, const char *key)
{
  for (size_t i = 0; i < n; i++)
    if (tab[i].section == section && strcmp(tab[i].key, key) == 0)
      return &tab[i];
  return NULL;
}

void coning_params_defaults(const coning_param *tab, size_t n, void *dst)
{
  char *base = dst;
  for (size_t i = 0; i < n; i++) {
    const coning_param *q = &tab[i];
    switch (q->type) {
    case CONING_REAL:
      *(double *)(base + q->offset) = q->def;
      break;
    case CONING_INT:
    case CONING_BOOL:
    case CONING_ENUM:
      *(int *)(base + q->offset) = isnan(q->def) ? 0 : (int)q->def;
      break;
    case CONING_VEC:
    case CONING_RECORD:
    case CONING_RECORDS: /* no records: each bound one gets its defaults */
      *(size_t *)(base + q->count_offset) = 0;
      break;
    case CONING_STR:
      *(base + q->offset) = '\0';
      break;
    }
  }
}

const coning_record_kind *coning_record_kind_find(const coning_param *q,
                                                  const char *name)
{
  for (size_t k = 0; k < q->nkinds; k++)
    if (q->kinds[k].name && !strcmp(q->kinds[k].name, name))
      return &q->kinds[k];
  return NULL;
}

const coning_record_kind *coning_record_kind_of(const coning_param *q,
                                                const void *r)
{
  const int k = *(const int *)((const char *)r + q->kind_offset);
  return k >= 0 && (size_t)k < q->nkinds ? &q->kinds[k] : NULL;
}

const void *coning_record_at(const coning_param *q, const void *base, size_t i)
{
  const char *b = base;
  if (i >= *(const size_t *)(b + q->count_offset)) return NULL;
  return b + q->offset + i * q->rec_size;
}

/* ---- the case's store of immutable data ---------------------------------- */

typedef struct {
  void *obj;
  void (*free_fn)(void *);
} held;

struct coning_store {
  held *v;
  size_t n, cap;
};

coning_store *coning_store_alloc(void)
{
  return calloc(1, sizeof(coning_store));
}

void coning_store_free(coning_store *s)
{
  if (!s) return;
  for (size_t i = s->n; i-- > 0;) /* last in, first out */
    s->v[i].free_fn(s->v[i].obj);
  free(s->v);
  free(s);
}

int coning_store_add(coning_store *s, void *obj, void (*free_fn)(void *),
                     coning_err *err)
{
  if (s && s->n == s->cap) {
    const size_t cap = s->cap ? 2 * s->cap : 8;
    held *v = realloc(s->v, cap * sizeof *v);
    if (v) s->v = v, s->cap = cap;
  }
  if (!s || s->n == s->cap) {
    free_fn(obj);
    return coning_errf(err, CONING_ENOMEM,
                       s ? "out of memory keeping loaded data"
                         : "no store to keep loaded data in (derive() needs a "
                           "context with a store)");
  }
  s->v[s->n++] = (held){obj, free_fn};
  return CONING_OK;
}

const coning_quantity *coning_model_outputs(const coning_model *m,
                                            const void *p, coning_quantity *buf)
{
  if (!m->outputs_for || !buf) return m->outputs;
  memcpy(buf, m->outputs, m->noutputs * sizeof *buf);
  m->outputs_for(p, buf);
  return buf;
}

size_t coning_model_plots(const coning_model *m, const void *p, int *buf,
                          size_t n)
{
  static const int first4[] = {0, 1, 2, 3, -1};
  size_t k = 0;
  if (n == 0) return 0;
  if (m->plots_for) {
    for (size_t i = 0; i < n; i++)
      buf[i] = -1;
    m->plots_for(p, buf, n);
    buf[n - 1] = -1;
    while (buf[k] >= 0 && (size_t)buf[k] < m->noutputs)
      k++;
    buf[k] = -1;
    return k;
  }
  const int *pl = m->plot_outputs ? m->plot_outputs : first4;
  for (; pl[k] >= 0 && k + 1 < n; k++)
    buf[k] = pl[k];
  buf[k] = -1;
  return k;
}

/* ---- workspaces outside an integrator ------------------------------------ */

int coning_model_ws_alloc(const coning_model *m, const void *p, void **ws,
                          coning_err *err)
{
  *ws = NULL;
  if (!m->ws_alloc) return CONING_OK;
  if (!(*ws = m->ws_alloc(p, err)))
    return err && err->code ? err->code : CONING_ENOMEM;
  coning_model_ws_reset(m, p, *ws, 0.0);
  return CONING_OK;
}

void coning_model_ws_free(const coning_model *m, void *ws)
{
  if (ws && m->ws_free) m->ws_free(ws);
}

void coning_model_ws_reset(const coning_model *m, const void *p, void *ws,
                           double t0)
{
  if (m->reset) m->reset(p, ws, t0);
}

int coning_model_derive(const coning_model *m, void *p, coning_err *err)
{
  const coning_derive_ctx ctx = {NULL, NULL};
  return m->derive ? m->derive(p, &ctx, err) : CONING_OK;
}

size_t coning_model_dim(const coning_model *m, const void *p)
{
  return m->dim ? m->dim(p) : m->nstate;
}

int coning_rhs_status(const double f[], size_t n)
{
  for (size_t i = 0; i < n; i++)
    if (!isfinite(f[i])) return GSL_EBADFUNC;
  return GSL_SUCCESS;
}

const char *coning_quantity_unit(const coning_quantity *q)
{
  return q->disp && *q->disp ? q->disp : q->unit;
}

int coning_model_csv_open(coning_outdir *o, const char *name,
                          const coning_model *m, size_t n, coning_csv **csv,
                          coning_err *err)
{
  const char **names = malloc((n + 1) * sizeof *names);
  const char **units = malloc((n + 1) * sizeof *units);
  int rc = CONING_OK;
  if (!names || !units || n > m->noutputs)
    rc = n > m->noutputs
             ? coning_errf(err, CONING_EINPUT,
                           "%s: %zu output columns asked for, it has %zu",
                           m->name, n, m->noutputs)
             : coning_errf(err, CONING_ENOMEM, "out of memory");
  if (!rc) {
    names[0] = "t", units[0] = "s";
    for (size_t i = 0; i < n; i++) {
      names[1 + i] = m->outputs[i].name;
      units[1 + i] = coning_quantity_unit(&m->outputs[i]);
    }
    rc = coning_csv_open(o, name, n + 1, names, units, csv, err);
  }
  free(names);
  free(units);
  return rc;
}

int coning_model_csv_row(coning_csv *csv, const coning_model *m, size_t n,
                         double t, const double out[], double row[],
                         coning_err *err)
{
  row[0] = t;
  for (size_t i = 0; i < n; i++)
    row[1 + i] = out[i] * m->outputs[i].scale;
  return coning_csv_row(csv, row, err);
}

/* ---- steady-motion helpers ------------------------------------------------ */

size_t coning_steady_keep(coning_steady *s, size_t i, int kind, double scale,
                          int group)
{
  const size_t k = s->n++;
  s->idx[k] = i;
  s->kind[k] = kind;
  s->scale[k] = scale;
  s->weight[k] = 1.0;
  s->group[k] = group;
  return k;
}

static double *zero_row(double *rows, size_t *nrow, const char **names,
                        const char *name, size_t dim)
{
  if (*nrow >= CONING_STEADY_MAX_NULL) return NULL;
  double *r = rows + *nrow * dim;
  memset(r, 0, dim * sizeof *r);
  names[(*nrow)++] = name;
  return r;
}

double *coning_steady_null(coning_steady *s, const char *name)
{
  return zero_row(s->null, &s->nnull, s->null_name, name, s->dim);
}

double *coning_steady_cons(coning_steady *s, const char *name)
{
  return zero_row(s->cons, &s->ncons, s->cons_name, name, s->dim);
}

coning_sink *coning_steady_sink(coning_steady *s, const char *name)
{
  if (s->nsink >= CONING_STEADY_MAX_SINK) return NULL;
  coning_sink *k = &s->sink[s->nsink++];
  memset(k, 0, sizeof *k);
  snprintf(k->name, sizeof k->name, "%s", name);
  k->r = NAN;
  return k;
}
