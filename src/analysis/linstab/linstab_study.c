/* src/analysis/linstab/linstab_study.c -- one linear-stability evaluation
 * at changed deck values, for linear_stability's scans and maps.
 *
 * A copy of the parameters as the deck binds them (before derive) gets the
 * swept values, is range-checked as the deck reader would, and derived:
 * exactly the case a deck with those values would give, without parsing
 * one (a map of 40 000 cases re-derives 40 000 structs, not decks). A
 * model that loads files in derive() loads them into a store of the
 * evaluation's own, freed after it. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "coning/deck.h"
#include "linstab_impl.h"

int coning_linstab_ref_find(const coning_model *m, const char *path,
                            const char *what, coning_linstab_ref *r,
                            coning_err *err)
{
  memset(r, 0, sizeof *r);
  snprintf(r->path, sizeof r->path, "%s", path);
  char rk[80]; /* the setting's deck key, for the message's position */
  snprintf(rk, sizeof rk, "run.%s", what);
  char key[96];
  int sec = -1;
  const char *k = path;
  if (!strncmp(path, "parameters.", 11))
    sec = CONING_SEC_PARAM, k = path + 11;
  else if (!strncmp(path, "initial.", 8))
    sec = CONING_SEC_INITIAL, k = path + 8;
  snprintf(key, sizeof key, "%s", k);
  char *br = strchr(key, '[');
  long elem = -1;
  if (br) {
    char *end;
    elem = strtol(br + 1, &end, 10);
    if (end == br + 1 || *end != ']' || end[1] || elem < 0)
      return coning_errk(err, CONING_EINPUT, rk,
                         "\"%s\": expected KEY or KEY[i] with i >= 0", path);
    *br = '\0';
  }
  const coning_param *q = NULL;
  if (sec >= 0)
    q = coning_param_find(m->params, m->nparams, sec, key);
  else if (!(q = coning_param_find(m->params, m->nparams, CONING_SEC_PARAM,
                                   key)))
    q = coning_param_find(m->params, m->nparams, CONING_SEC_INITIAL, key);
  if (!q)
    return coning_errk(err, CONING_EINPUT, rk,
                       "\"%s\" is not a parameter or initial value of model "
                       "%s",
                       path, m->name);
  if (q->type == CONING_REAL && elem < 0) {
    r->par = q;
  } else if (q->type == CONING_VEC && elem >= 0 && (size_t)elem < q->maxlen) {
    r->par = q;
    r->elem = (size_t)elem;
  } else {
    return coning_errk(
        err, CONING_EINPUT, rk, "\"%s\": expected a real value of model %s%s",
        path, m->name,
        q->type == CONING_VEC ? " (a vector: name its element, KEY[i])" : "");
  }
  snprintf(r->label, sizeof r->label, "%s (%s)", k,
           strcmp(q->unit, "1") ? q->unit : "-");
  return CONING_OK;
}

void *coning_linstab_bound(const coning_case *c, coning_err *err)
{
  const coning_model *m = c->model;
  void *q = calloc(1, m->params_size);
  if (!q) {
    coning_errf(err, CONING_ENOMEM, "linear stability: out of memory");
    return NULL;
  }
  const coning_node *root = coning_deck_root(c->deck);
  coning_params_defaults(m->params, m->nparams, q);
  if (coning_deck_bind(c->deck, coning_node_get(root, "parameters"),
                       "parameters", m->params, m->nparams, CONING_SEC_PARAM,
                       c->units, q, err) ||
      coning_deck_bind(c->deck, coning_node_get(root, "initial"), "initial",
                       m->params, m->nparams, CONING_SEC_INITIAL, c->units, q,
                       err)) {
    free(q);
    return NULL;
  }
  return q;
}

/* The deck reader's range test of a real value. */
static int in_range(const coning_param *q, double v)
{
  if (q->flags & CONING_F_NONZERO && v == 0.0) return 0;
  if (q->flags & CONING_F_GT_MIN ? !(v > q->min) : !(v >= q->min)) return 0;
  return v <= q->max;
}

int coning_linstab_at(coning_linstab *w, const coning_case *c,
                      const void *bound, void *q,
                      const coning_linstab_ref *refs, const double *vals,
                      size_t nv, const coning_linstab_result **res,
                      coning_err *err)
{
  const coning_model *m = c->model;
  *res = NULL;
  memcpy(q, bound, m->params_size);
  for (size_t k = 0; k < nv; k++) {
    const coning_param *par = refs[k].par;
    if (!in_range(par, vals[k]))
      return coning_errf(
          err, CONING_EINPUT, "%s = %g %s: outside the range of %s [%g, %g]",
          refs[k].path, vals[k], par->unit, par->key, par->min, par->max);
    char *base = (char *)q + par->offset;
    if (par->type == CONING_REAL) {
      *(double *)base = vals[k];
    } else {
      const size_t cnt = *(size_t *)((char *)q + par->count_offset);
      if (refs[k].elem >= cnt)
        return coning_errf(err, CONING_EINPUT,
                           "%s: the deck gives %zu values of %s, not element "
                           "%zu",
                           refs[k].path, cnt, par->key, refs[k].elem);
      ((double *)base)[refs[k].elem] = vals[k];
    }
  }
  int rc = CONING_OK;
  if (m->derive) {
    coning_store *st = coning_store_alloc();
    if (!st) return coning_errf(err, CONING_ENOMEM, "out of memory");
    const coning_derive_ctx ctx = {c->units, st};
    rc = m->derive(q, &ctx, err);
    if (!rc) rc = coning_linstab_eval(w, q, res, err);
    coning_store_free(st);
    /* the result refers to nothing in the store: modes, J and the steady
     * arrays are the workspace's */
    return rc;
  }
  return coning_linstab_eval(w, q, res, err);
}
