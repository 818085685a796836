/* design.c: what the design analyses share (design_impl.h): their
 * section, the unknowns and results, and the evaluator -- each point a
 * deck case made from the template the sweep engine makes
 * (coning_case_template), its paths set to plain SI numbers, run by the
 * sweep's case runner (coning_sweep_run_deck) on coning_sweep_map's
 * threads. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cjson/cJSON.h>

#include "design_impl.h"

int design_err(const design *D, coning_err *err, const coning_node *n, int code,
               const char *key, const char *fmt, ...)
{
  char msg[CONING_ERR_MSG - 300], at[600];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  if (!n) n = coning_deck_get(D->deck, D->section);
  if (n) {
    coning_node_where(D->deck, n, at, sizeof at);
    coning_errf(err, code, "%s: %s: %s", at, key, msg);
    coning_err_set_where(err, coning_deck_file(D->deck), coning_node_line(n),
                         coning_node_col(n));
  } else {
    coning_errf(err, code, "%s: %s: %s", coning_deck_file(D->deck), key, msg);
    coning_err_set_where(err, coning_deck_file(D->deck), 0, 0);
  }
  coning_err_set_key(err, key);
  return code;
}

static int in_keys(const char *k, const char *const *keys)
{
  for (size_t i = 0; keys[i]; i++)
    if (!strcmp(k, keys[i])) return 1;
  return 0;
}

int design_open(design *D, const coning_case *c, const coning_job *job,
                const char *section, const char *const *keys, coning_err *err)
{
  memset(D, 0, sizeof *D);
  D->job = job;
  D->deck = c->deck;
  D->units = c->units;
  D->section = section;
  snprintf(D->analysis, sizeof D->analysis, "simulate");
  const coning_node *sec = coning_deck_get(D->deck, section);
  if (!sec || coning_node_kind_of(sec) != CONING_NODE_MAP)
    return coning_errf(err, CONING_EINPUT,
                       "%s: %s: missing section (expected a map; "
                       "docs/design.md)",
                       coning_deck_file(D->deck), section);
  char key[300];
  for (size_t i = 0; i < coning_node_size(sec); i++) {
    const char *k = coning_node_key(sec, i);
    if (in_keys(k, keys)) continue;
    const char *near = coning_nearest(k, (const char **)keys);
    snprintf(key, sizeof key, "%s.%s", section, k);
    return design_err(D, err, coning_node_keynode(sec, i), CONING_EINPUT, key,
                      "unknown key%s%s%s", near ? " (did you mean \"" : "",
                      near ? near : "", near ? "\"?)" : "");
  }
  const coning_node *n;
  if ((n = coning_node_get(sec, "analysis"))) {
    const char *t = coning_node_text(n);
    const coning_analysis *a = t ? coning_analysis_find(t) : NULL;
    snprintf(key, sizeof key, "%s.analysis", section);
    if (!a || a->sections)
      return design_err(D, err, n, CONING_EINPUT, key,
                        "expected a registered analysis that runs one case "
                        "(not sweep, solve, sensitivity or statistics; see "
                        "`coning analyses`)");
    snprintf(D->analysis, sizeof D->analysis, "%s", t);
  }
  if ((n = coning_node_get(sec, "run")) &&
      coning_node_kind_of(n) != CONING_NODE_MAP) {
    snprintf(key, sizeof key, "%s.run", section);
    return design_err(D, err, n, CONING_EINPUT, key,
                      "expected a map: the settings of the per-case analysis");
  }
  if ((n = coning_node_get(sec, "threads"))) {
    const char *t = coning_node_text(n);
    char *end = NULL;
    long v = t ? strtol(t, &end, 10) : -1;
    snprintf(key, sizeof key, "%s.threads", section);
    if (!t || end == t || *end || v < 0 || v > 4096)
      return design_err(D, err, n, CONING_EINPUT, key,
                        "expected a whole number in [0, 4096] (0: all cores)");
    D->threads = (int)v;
  }
  char name[600];
  snprintf(name, sizeof name, "%s (%s case)", coning_deck_file(D->deck),
           section);
  return coning_case_template(D->deck, section, D->analysis, name, &D->tmpl,
                              NULL, err);
}

void design_close(design *D)
{
  coning_deck_free(D->tmpl);
  free(D->v);
  free(D->r);
  memset(D, 0, sizeof *D);
}

int design_number(const design *D, const coning_node *n, const char *key,
                  const char *unit, double *v, coning_err *err)
{
  return coning_node_real(D->deck, n, key, D->units, unit, v, err);
}

/* ---- unknowns --------------------------------------------------------- */

static int value_of(design *D, dvar *x, coning_err *err)
{
  if (x->field) {
    /* a record's field has no fixed offset: its value as the deck gives
     * it (NAN if the deck leaves it to its default) */
    const coning_node *n = coning_deck_get(D->tmpl, x->path);
    x->x0 = NAN;
    return n ? coning_node_real(D->tmpl, n, x->path, D->units, x->q->unit,
                                &x->x0, err)
             : CONING_OK;
  }
  /* the template case resolved once: the deck's value in SI, after
   * derive() (a NAN "derive it" default comes back filled in) */
  coning_case c;
  memset(&c, 0, sizeof c);
  int rc = coning_case_setup(&c, D->tmpl, D->units, err);
  if (rc) return rc;
  const void *base = x->q->section == CONING_SEC_SETTINGS ? c.s : c.p;
  x->x0 = *(const double *)((const char *)base + x->q->offset);
  coning_case_release(&c);
  return CONING_OK;
}

int design_add_var(design *D, const char *path, const coning_node *at,
                   coning_err *err)
{
  const coning_param *tab = NULL;
  size_t n = 0;
  int sec = -1;
  const char *k = NULL, *what = NULL;
  char whatbuf[200];
  if (!strncmp(path, "parameters.", 11) || !strncmp(path, "initial.", 8)) {
    const char *mname = coning_node_text(coning_deck_get(D->tmpl, "model"));
    const coning_model *m = mname ? coning_model_find(mname) : NULL;
    if (!m)
      return coning_errf(err, CONING_EINPUT, "%s: model: unknown model",
                         coning_deck_file(D->deck));
    tab = m->params, n = m->nparams;
    sec = path[0] == 'p' ? CONING_SEC_PARAM : CONING_SEC_INITIAL;
    k = strchr(path, '.') + 1;
    snprintf(whatbuf, sizeof whatbuf, "model %s", m->name);
  } else if (!strncmp(path, "run.", 4)) {
    const coning_analysis *a = coning_analysis_find(D->analysis);
    tab = a->settings, n = a->nsettings;
    sec = CONING_SEC_SETTINGS;
    k = path + 4;
    snprintf(whatbuf, sizeof whatbuf, "analysis %s", a->name);
  } else {
    return design_err(D, err, at, CONING_EINPUT, path,
                      "expected a deck path parameters.NAME, initial.NAME or "
                      "run.NAME");
  }
  what = whatbuf;
  const coning_param *q = coning_param_find(tab, n, sec, k);
  int field = 0;
  if (!q && strpbrk(k, ".[")) { /* a field of a record: rotors[0].C */
    q = coning_deck_param_at(D->tmpl, path, tab, n, sec);
    field = q != NULL;
  }
  if (!q) {
    const char **names = calloc(n + 1, sizeof *names);
    size_t m = 0;
    if (names)
      for (size_t i = 0; i < n; i++)
        if (tab[i].section == sec && tab[i].type == CONING_REAL)
          names[m++] = tab[i].key;
    const char *near = names ? coning_nearest(k, names) : NULL;
    int rc = design_err(
        D, err, at, CONING_EINPUT, path, "not a parameter of %s%s%s%s", what,
        near ? " (did you mean \"" : "", near ? near : "", near ? "\"?)" : "");
    free(names);
    return rc;
  }
  if (q->type != CONING_REAL)
    return design_err(D, err, at, CONING_EINPUT, path,
                      "expected a real-valued parameter (this one is an "
                      "integer, a choice, a file or a list)");
  for (size_t i = 0; i < D->nv; i++)
    if (!strcmp(D->v[i].path, path))
      return design_err(D, err, at, CONING_EINPUT, path, "given twice");
  dvar *nv = realloc(D->v, (D->nv + 1) * sizeof *nv);
  if (!nv) return coning_errf(err, CONING_ENOMEM, "out of memory");
  D->v = nv;
  dvar *x = &D->v[D->nv++];
  memset(x, 0, sizeof *x);
  snprintf(x->path, sizeof x->path, "%s", path);
  x->q = q;
  x->at = at;
  x->lo = -INFINITY, x->hi = INFINITY;
  x->field = field;
  return value_of(D, x, err);
}

int design_add_result(design *D, const char *name, const coning_node *at,
                      coning_err *err)
{
  for (size_t i = 0; i < D->nr; i++)
    if (!strcmp(D->r[i].name, name))
      return design_err(D, err, at, CONING_EINPUT, name, "given twice");
  dres *nr = realloc(D->r, (D->nr + 1) * sizeof *nr);
  if (!nr) return coning_errf(err, CONING_ENOMEM, "out of memory");
  D->r = nr;
  dres *r = &D->r[D->nr++];
  memset(r, 0, sizeof *r);
  snprintf(r->name, sizeof r->name, "%s", name);
  r->at = at;
  return CONING_OK;
}

/* ---- the evaluator ------------------------------------------------------ */

const char *design_result_names(const coning_summary *s, char *buf, size_t len)
{
  size_t k = 0;
  buf[0] = '\0';
  cJSON *res = coning_summary_results((coning_summary *)s), *it;
  cJSON_ArrayForEach(it, res)
  {
    const cJSON *v = cJSON_IsObject(it)
                         ? cJSON_GetObjectItemCaseSensitive(it, "value")
                         : NULL;
    if (!v || !it->string) continue;
    int m = snprintf(buf + k, len - k, "%s%s", k ? ", " : "", it->string);
    if (m < 0 || (size_t)m >= len - k) break;
    k += (size_t)m;
  }
  return buf;
}

typedef struct {
  design *D;
  const double *x;
  double *y;
  int *status;
  coning_err *errs;
  /* the first result a case lacks or reports as text: m, case */
  int bad_m, bad_kind;
  char *names; /* that case's numeric results, for the message */
  char (*unit)[64];
} eval_ctx;

static int eval_case(void *vctx, size_t j, coning_err *err)
{
  eval_ctx *e = vctx;
  design *D = e->D;
  coning_deck *cd = NULL;
  coning_summary *s = NULL;
  double *y = e->y + j * D->nr;
  for (size_t m = 0; m < D->nr; m++)
    y[m] = NAN;
  int rc = coning_deck_clone(&cd, D->tmpl, err);
  char buf[64];
  for (size_t i = 0; !rc && i < D->nv; i++) {
    const double v = e->x[j * D->nv + i];
    /* a plain number is SI; exact, so the case is at x bit for bit */
    if ((rc = coning_deck_set_path(
             cd, D->v[i].path, coning_format_exact(v, buf, sizeof buf), err)))
      coning_err_prefix(err, "%s = %s: ", D->v[i].path, buf);
  }
  if (!rc && !(s = coning_summary_alloc()))
    rc = coning_errf(err, CONING_ENOMEM, "out of memory");
  if (!rc) rc = coning_sweep_run_deck(cd, D->units, s, err);
  if (!rc) {
    cJSON *res = coning_summary_results(s);
    for (size_t m = 0; m < D->nr; m++) {
      const cJSON *it = cJSON_GetObjectItemCaseSensitive(res, D->r[m].name);
      const cJSON *v = cJSON_IsObject(it)
                           ? cJSON_GetObjectItemCaseSensitive(it, "value")
                           : NULL;
      const cJSON *un = v ? cJSON_GetObjectItemCaseSensitive(it, "unit") : NULL;
      if (v && (cJSON_IsNumber(v) || cJSON_IsNull(v))) {
        y[m] = cJSON_IsNumber(v) ? v->valuedouble : NAN;
        snprintf(e->unit[j * D->nr + m], 64, "%s",
                 cJSON_IsString(un) ? un->valuestring : "");
        continue;
      }
      /* not there, or text / an array: the design cannot use it */
#pragma omp critical(design_bad)
      if (e->bad_m < 0) {
        e->bad_m = (int)m;
        e->bad_kind = it ? 1 : 0;
        design_result_names(s, e->names, 2048);
      }
      rc = coning_errf(err, CONING_EINPUT, "result '%s' %s", D->r[m].name,
                       it ? "is not a number" : "not reported");
    }
  }
  e->status[j] = rc;
  if (e->errs) e->errs[j] = *err;
  coning_summary_free(s);
  coning_deck_free(cd);
  return rc;
}

int design_eval(design *D, size_t npts, const double *x, double *y, int *status,
                coning_err *err_j, coning_err *err)
{
  eval_ctx e = {D, x, y, status, err_j, -1, 0, NULL, NULL};
  e.names = calloc(2048, 1);
  e.unit = calloc(npts * (D->nr ? D->nr : 1), sizeof *e.unit);
  if (!e.names || !e.unit) {
    free(e.names);
    free(e.unit);
    return coning_errf(err, CONING_ENOMEM, "out of memory");
  }
  coning_sweep_opts o;
  memset(&o, 0, sizeof o);
  o.nthreads = coning_sweep_threads(
      D->job && D->job->nthreads > 0 ? D->job->nthreads : D->threads);
  o.cancel = D->job ? D->job->cancel : NULL;
  int rc = coning_sweep_map(npts, eval_case, &e, &o, status, err);
  D->nruns += npts;
  if (!rc && e.bad_m >= 0) {
    const dres *r = &D->r[e.bad_m];
    char key[300];
    snprintf(key, sizeof key, "%s", r->name);
    rc = design_err(D, err, r->at, CONING_EINPUT, key,
                    e.bad_kind ? "analysis %s reports this result as text or "
                                 "a list, not a number (its numbers: %s)"
                               : "analysis %s has no such result (its "
                                 "numbers: %s)",
                    D->analysis, e.names[0] ? e.names : "none");
  }
  /* units from the first case that reported them */
  for (size_t j = 0; !rc && j < npts; j++)
    for (size_t m = 0; status[j] == CONING_OK && m < D->nr; m++)
      if (!D->r[m].known) {
        snprintf(D->r[m].unit, sizeof D->r[m].unit, "%s",
                 e.unit[j * D->nr + m]);
        D->r[m].known = 1;
      }
  free(e.names);
  free(e.unit);
  return rc;
}
