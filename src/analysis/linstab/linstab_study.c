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

/* The record levels of a path inside records: "rotors[0].motor.kp" ->
 * rows rotors (index 0), motor (index 0), each level's fields those of
 * the kind the deck's record has (its tag). */
static int record_path(const coning_model *m, const coning_deck *d,
                       const char *path, int sec, const char *rk,
                       coning_linstab_ref *r, coning_err *err)
{
  char full[160];
  snprintf(full, sizeof full, "%s%s",
           strncmp(path, "parameters.", 11) && strncmp(path, "initial.", 8)
               ? "parameters."
               : "",
           path);
  const coning_param *tab = m->params;
  size_t ntab = m->nparams;
  int section = sec >= 0 ? sec : CONING_SEC_PARAM;
  const char *p = strchr(full, '.') + 1;
  r->nrec = 0;
  for (;;) {
    const size_t l = strcspn(p, ".[");
    char name[96];
    if (l == 0 || l >= sizeof name) break;
    memcpy(name, p, l);
    name[l] = '\0';
    const coning_param *q = coning_param_find(tab, ntab, section, name);
    if (!q) break;
    const char *end = p + l;
    long idx = 0;
    if (*end == '[') {
      char *e2;
      idx = strtol(end + 1, &e2, 10);
      if (e2 == end + 1 || *e2 != ']' || idx < 0) break;
      end = e2 + 1;
    }
    if (*end != '.') break; /* the field itself: below */
    if ((q->type != CONING_RECORD && q->type != CONING_RECORDS) ||
        r->nrec == 3 || (q->type == CONING_RECORD && idx != 0))
      break;
    r->rec[r->nrec] = q, r->rec_i[r->nrec++] = (size_t)idx;
    /* the next level's table: the kind the deck gives this record */
    const coning_record_kind *k = q->nkinds ? &q->kinds[0] : NULL;
    if (q->tag) {
      char at[160];
      snprintf(at, sizeof at, "%.*s", (int)(end - full), full);
      const char *tv =
          coning_node_text(coning_node_get(coning_deck_get(d, at), q->tag));
      k = tv ? coning_record_kind_find(q, tv) : NULL;
    }
    if (!k) break;
    tab = k->fields, ntab = k->nfields, section = CONING_SEC_FIELD;
    p = end + 1;
  }
  if (r->nrec == 0)
    return coning_errk(err, CONING_EINPUT, rk,
                       "\"%s\": not a field of a record of model %s (or "
                       "the deck has no such record)",
                       path, m->name);
  return CONING_OK;
}

int coning_linstab_ref_find(const coning_model *m, const coning_deck *d,
                            const char *path, const char *what,
                            coning_linstab_ref *r, coning_err *err)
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
  const char *k_all = k; /* the label's: the whole path below the section */
  const char *fld = strstr(k, "].");
  const coning_param *tab = m->params;
  size_t ntab = m->nparams;
  if (fld || (strchr(k, '.') && d)) {
    int rc = record_path(m, d, path, sec, rk, r, err);
    if (rc) return rc;
    /* the field: what follows the last record level */
    const char *last = k;
    for (size_t lv = 0; lv < r->nrec; lv++)
      last = strchr(last, '.') + 1;
    k = last;
    const coning_param *q = r->rec[r->nrec - 1];
    const coning_record_kind *kd = q->nkinds ? &q->kinds[0] : NULL;
    if (q->tag) {
      char full[160];
      snprintf(full, sizeof full, "%s%.*s", sec < 0 ? "parameters." : "",
               (int)(k - 1 - path), path);
      const char *tv =
          coning_node_text(coning_node_get(coning_deck_get(d, full), q->tag));
      kd = tv ? coning_record_kind_find(q, tv) : NULL;
    }
    if (!kd)
      return coning_errk(err, CONING_EINPUT, rk, "\"%s\": unknown record kind",
                         path);
    tab = kd->fields, ntab = kd->nfields, sec = CONING_SEC_FIELD;
  }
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
    q = coning_param_find(tab, ntab, sec, key);
  else if (!(q = coning_param_find(tab, ntab, CONING_SEC_PARAM, key)))
    q = coning_param_find(tab, ntab, CONING_SEC_INITIAL, key);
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
  snprintf(r->label, sizeof r->label, "%s (%s)", k_all,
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
    char *rb = q; /* the struct holding the field: q or a record in it */
    for (size_t lv = 0; lv < refs[k].nrec; lv++) {
      rb = (char *)coning_record_at(refs[k].rec[lv], rb, refs[k].rec_i[lv]);
      if (!rb)
        return coning_errf(
            err, CONING_EINPUT, "%s: the deck gives no record %zu of %s",
            refs[k].path, refs[k].rec_i[lv], refs[k].rec[lv]->key);
    }
    char *base = rb + par->offset;
    if (par->type == CONING_REAL) {
      *(double *)base = vals[k];
    } else {
      const size_t cnt = *(size_t *)(rb + par->count_offset);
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
