/* src/run/case.c -- resolve a deck into a case, run its analysis; the
 * standard summary sections. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cjson/cJSON.h>
#include "coning/run.h"

static const char *const top_keys[] = {"model",       "parameters", "initial",
                                       "analysis",    "run",        "title",
                                       "description", NULL};

static int in_list(const char *list, const char *s)
{
  if (!list) return 0;
  size_t l = strlen(s);
  for (const char *c = list; *c;) {
    const char *bar = strchr(c, '|');
    size_t n = bar ? (size_t)(bar - c) : strlen(c);
    if (n == l && !strncmp(c, s, n)) return 1;
    if (!bar) break;
    c = bar + 1;
  }
  return 0;
}

static int scalar_key(const coning_deck *d, const char *key, const char *what,
                      const char **out, coning_err *err)
{
  const coning_node *n = coning_node_get(coning_deck_root(d), key);
  char at[600];
  if (!n)
    return coning_errf(err, CONING_EINPUT, "%s:1:1: %s: missing (expected %s)",
                       coning_deck_file(d), key, what);
  if (!coning_node_text(n))
    return coning_errf(err, CONING_EINPUT, "%s: %s: expected %s",
                       coning_node_where(d, n, at, sizeof at), key, what);
  *out = coning_node_text(n);
  return CONING_OK;
}

void coning_case_release(coning_case *c)
{
  if (!c) return;
  free(c->p);
  free(c->s);
  coning_store_free(c->store);
  memset(c, 0, sizeof *c);
}

/* Put where err->key is in the deck in front of a message that derive()
 * or an analysis check raised about that key (or, if the deck does not
 * give it, where its section is, else the file), and into the fields. */
static void locate(const coning_deck *d, coning_err *err)
{
  char at[600];
  const coning_node *n = err->key[0] ? coning_deck_get(d, err->key) : NULL;
  if (!n && err->key[0]) {
    char sec[CONING_ERR_FIELD];
    snprintf(sec, sizeof sec, "%.*s", (int)strcspn(err->key, ".["), err->key);
    n = coning_deck_get(d, sec);
  }
  if (n) {
    coning_err_prefix(err, "%s: ", coning_node_where(d, n, at, sizeof at));
    coning_err_set_where(err, coning_deck_file(d), coning_node_line(n),
                         coning_node_col(n));
  } else {
    coning_err_prefix(err, "%s: ", coning_deck_file(d));
    coning_err_set_where(err, coning_deck_file(d), 0, 0);
  }
}

/* derive() failed other than on a check of its own: an eigenproblem or a
 * root of the derived quantities could not be had from these inputs
 * (sigma0 = 1e308 made LAPACK fail, gamma = 1e300 lost the coning mode:
 * exit 3 and no key, issue 16). derive() computes from the deck alone, so
 * it is an input error; name the parameter farthest out of scale (most
 * decades from 1 in SI), if one is far out (beyond 1e30 or 1e-30). */
static int derive_failed(const coning_case *c, coning_err *err)
{
  const coning_model *m = c->model;
  const coning_param *worst = NULL;
  double wd = 30.0, wv = 0;
  for (size_t i = 0; i < m->nparams; i++) {
    const coning_param *q = &m->params[i];
    if (q->type != CONING_REAL) continue;
    const double v = *(const double *)((const char *)c->p + q->offset);
    const double dec = v != 0 && isfinite(v) ? fabs(log10(fabs(v))) : 0;
    if (dec > wd) worst = q, wd = dec, wv = v;
  }
  char was[CONING_ERR_MSG], key[160];
  snprintf(was, sizeof was, "%s", err->msg);
  if (worst) {
    snprintf(key, sizeof key, "%s.%s",
             worst->section == CONING_SEC_INITIAL ? "initial" : "parameters",
             worst->key);
    return coning_errk(err, CONING_EINPUT, key,
                       "the model cannot be set up from these inputs (%s); "
                       "%s = %g %s is far out of scale",
                       was, worst->key, wv,
                       strcmp(worst->unit, "1") ? worst->unit : "");
  }
  return coning_errk(err, CONING_EINPUT, "parameters",
                     "the model cannot be set up from these inputs (%s)", was);
}

/* The structured fields of an error about node n of d (key: its dotted
 * path), the message already written: for programs (the Python binding's
 * exception attributes). Returns err's code. */
static int located(coning_err *err, const coning_deck *d, const coning_node *n,
                   const char *key)
{
  if (err && n) {
    coning_err_set_where(err, coning_deck_file(d), coning_node_line(n),
                         coning_node_col(n));
    if (key) coning_err_set_key(err, key);
  }
  return err ? err->code : CONING_EINPUT;
}

int coning_case_setup(coning_case *c, const coning_deck *d,
                      const coning_units *u, coning_err *err)
{
  memset(c, 0, sizeof *c);
  c->deck = d;
  c->units = u;
  char at[600];
  const char *mname, *aname = "simulate";
  const coning_node *root = coning_deck_root(d);
  int rc;

  /* a data file (appendage modal data) given where a deck belongs: say
   * what it is rather than "model: missing" */
  const coning_node *fmt = coning_node_get(root, "format");
  if (fmt && !coning_node_get(root, "model")) {
    const char *f = coning_node_text(fmt);
    if (f && !strcmp(f, "coning-appendage-1")) {
      coning_errf(
          err, CONING_EINPUT,
          "%s: format: this is appendage modal data (coning-appendage-1), not "
          "a run deck: name the file in a deck (parameters.appendage of "
          "flexible_dualspin or flex_appendage; docs/appendage-format.md)",
          coning_node_where(d, fmt, at, sizeof at));
      return located(err, d, fmt, "format");
    }
    coning_errf(err, CONING_EINPUT,
                "%s: format: this is a data file (format %s), not a run "
                "deck (a deck names its model: see `coning models`)",
                coning_node_where(d, fmt, at, sizeof at), f ? f : "not a name");
    return located(err, d, fmt, "format");
  }
  if ((rc = scalar_key(d, "model", "a model name (see `coning models`)", &mname,
                       err)))
    return rc;
  c->model = coning_model_find(mname);
  if (!c->model) {
    const char *names[128];
    size_t k = 0;
    for (const coning_model *const *m = coning_models(); *m && k < 127; m++)
      names[k++] = (*m)->name;
    names[k] = NULL;
    const char *near = coning_nearest(mname, names);
    coning_errf(
        err, CONING_EINPUT, "%s: model: unknown model \"%s\"%s%s%s",
        coning_node_where(d, coning_node_get(root, "model"), at, sizeof at),
        mname, near ? " (did you mean \"" : " (see `coning models`)",
        near ? near : "", near ? "\"?)" : "");
    coning_err_set_expected(err, "a model name (see `coning models`)");
    return located(err, d, coning_node_get(root, "model"), "model");
  }
  if (coning_node_get(root, "analysis") &&
      (rc = scalar_key(d, "analysis", "an analysis name", &aname, err)))
    return rc;
  c->analysis = coning_analysis_find(aname);
  if (!c->analysis) {
    const char *names[128];
    size_t k = 0;
    for (const coning_analysis *const *a = coning_analyses(); *a && k < 127;
         a++)
      names[k++] = (*a)->name;
    names[k] = NULL;
    const char *near = coning_nearest(aname, names);
    coning_errf(
        err, CONING_EINPUT, "%s: analysis: unknown analysis \"%s\"%s%s%s",
        coning_node_where(d, coning_node_get(root, "analysis"), at, sizeof at),
        aname, near ? " (did you mean \"" : "", near ? near : "",
        near ? "\"?)" : "");
    coning_err_set_expected(err, "an analysis name (see `coning analyses`)");
    return located(err, d, coning_node_get(root, "analysis"), "analysis");
  }
  if (c->analysis->models && !in_list(c->analysis->models, c->model->name)) {
    coning_errf(
        err, CONING_EINPUT,
        "%s: analysis: \"%s\" applies to models %s, not \"%s\"",
        coning_node_where(d, coning_node_get(root, "analysis"), at, sizeof at),
        aname, c->analysis->models, c->model->name);
    return located(err, d, coning_node_get(root, "analysis"), "analysis");
  }

  /* unknown top-level sections */
  for (size_t i = 0; i < coning_node_size(root); i++) {
    const char *k = coning_node_key(root, i);
    int ok = 0;
    for (size_t j = 0; top_keys[j]; j++)
      ok |= !strcmp(k, top_keys[j]);
    ok |= in_list(c->analysis->sections, k);
    if (!ok) {
      /* the analysis's own sections (sweep:) are valid names too */
      const char *names[40];
      size_t nn = 0;
      for (; top_keys[nn]; nn++)
        names[nn] = top_keys[nn];
      char extra[256] = "";
      snprintf(extra, sizeof extra, "%s",
               c->analysis->sections ? c->analysis->sections : "");
      for (char *sv = NULL, *t = strtok_r(extra, "|", &sv); t && nn < 39;
           t = strtok_r(NULL, "|", &sv))
        names[nn++] = t;
      names[nn] = NULL;
      char list[400] = "";
      for (size_t j = 0; j < nn; j++)
        snprintf(list + strlen(list), sizeof list - strlen(list), "%s%s",
                 j == 0        ? ""
                 : j + 1 == nn ? " or "
                               : ", ",
                 names[j]);
      const char *near = coning_nearest(k, names);
      coning_errf(
          err, CONING_EINPUT, "%s: %s: unknown section (%s%s%sexpected %s)",
          coning_node_where(d, coning_node_keynode(root, i), at, sizeof at), k,
          near ? "did you mean \"" : "", near ? near : "", near ? "\"? " : "",
          list);
      coning_err_set_expected(err, "one of %s", list);
      return located(err, d, coning_node_keynode(root, i), k);
    }
  }

  c->p = calloc(1, c->model->params_size);
  c->s = calloc(1, c->analysis->settings_size ? c->analysis->settings_size : 1);
  c->store = coning_store_alloc();
  if (!c->p || !c->s || !c->store) {
    coning_case_release(c);
    return coning_errf(err, CONING_ENOMEM, "out of memory");
  }
  const coning_model *m = c->model;
  coning_params_defaults(m->params, m->nparams, c->p);
  coning_params_defaults(c->analysis->settings, c->analysis->nsettings, c->s);
  if ((rc = coning_deck_bind(d, coning_node_get(root, "parameters"),
                             "parameters", m->params, m->nparams,
                             CONING_SEC_PARAM, u, c->p, err)) ||
      (rc = coning_deck_bind(d, coning_node_get(root, "initial"), "initial",
                             m->params, m->nparams, CONING_SEC_INITIAL, u, c->p,
                             err)) ||
      (rc = coning_deck_bind(d, coning_node_get(root, "run"), "run",
                             c->analysis->settings, c->analysis->nsettings,
                             CONING_SEC_SETTINGS, u, c->s, err))) {
    coning_case_release(c);
    return rc;
  }
  const coning_derive_ctx ctx = {u, c->store};
  if (m->derive && (rc = m->derive(c->p, &ctx, err)) && rc != CONING_EINPUT &&
      rc != CONING_ENOMEM)
    rc = derive_failed(c, err); /* an input problem, whatever its code */
  if (rc) {
    /* derive() names the key it is about (coning_errk): put its place (or
     * its section's) in front, and into the error's fields */
    locate(d, err);
    coning_case_release(c);
    return rc;
  }
  /* sample counts and step sizes of the shared run settings (issue 16) */
  if ((rc = coning_case_check_run(c, err))) {
    coning_case_release(c);
    return rc;
  }
  if (c->analysis->check && (rc = c->analysis->check(c, err))) {
    if (err->key[0] && !err->file[0]) locate(d, err);
    coning_case_release(c);
    return rc;
  }
  return CONING_OK;
}

int coning_job_run(coning_job *job, coning_err *err)
{
  return job->c->analysis->run(job, err);
}

/* A parameter: NaN is an optional value not given (null); infinities are
 * kept (printed as "Infinity", docs/outputs.md). */
static cJSON *num(double v)
{
  return isnan(v) ? cJSON_CreateNull() : coning_json_number(v);
}

static void add_params(cJSON *obj, const coning_param *tab, size_t n,
                       int section, const void *base)
{
  const char *b = base;
  for (size_t i = 0; i < n; i++) {
    const coning_param *q = &tab[i];
    if (q->section != section) continue;
    switch (q->type) {
    case CONING_REAL:
      cJSON_AddItemToObject(obj, q->key, num(*(const double *)(b + q->offset)));
      break;
    case CONING_INT:
      cJSON_AddNumberToObject(obj, q->key, *(const int *)(b + q->offset));
      break;
    case CONING_BOOL:
      cJSON_AddBoolToObject(obj, q->key, *(const int *)(b + q->offset));
      break;
    case CONING_ENUM: {
      int k = *(const int *)(b + q->offset);
      const char *c = q->choices;
      for (int j = 0; j < k && c && strchr(c, '|'); j++)
        c = strchr(c, '|') + 1;
      char buf[64];
      size_t l = c ? strcspn(c, "|") : 0;
      if (l >= sizeof buf) l = sizeof buf - 1;
      memcpy(buf, c ? c : "", l);
      buf[l] = '\0';
      cJSON_AddStringToObject(obj, q->key, buf);
      break;
    }
    case CONING_STR:
      cJSON_AddStringToObject(obj, q->key, b + q->offset);
      break;
    case CONING_VEC: {
      size_t cnt = *(const size_t *)(b + q->count_offset);
      cJSON *a = cJSON_AddArrayToObject(obj, q->key);
      for (size_t j = 0; j < cnt; j++)
        cJSON_AddItemToArray(a, num(((const double *)(b + q->offset))[j]));
      break;
    }
    case CONING_RECORD:
    case CONING_RECORDS: {
      /* a list of objects (a RECORD: one object, or null if not given),
       * each with its kind under the tag and its fields in SI */
      const size_t cnt = *(const size_t *)(b + q->count_offset);
      cJSON *a = q->type == CONING_RECORDS ? cJSON_AddArrayToObject(obj, q->key)
                                           : NULL;
      if (q->type == CONING_RECORD && !cnt) cJSON_AddNullToObject(obj, q->key);
      for (size_t j = 0; j < cnt; j++) {
        const void *r = coning_record_at(q, base, j);
        const coning_record_kind *k = coning_record_kind_of(q, r);
        cJSON *o = cJSON_CreateObject();
        if (q->tag && k && k->name) cJSON_AddStringToObject(o, q->tag, k->name);
        if (k) add_params(o, k->fields, k->nfields, CONING_SEC_FIELD, r);
        if (a)
          cJSON_AddItemToArray(a, o);
        else
          cJSON_AddItemToObject(obj, q->key, o);
      }
      break;
    }
    }
  }
}

void coning_summary_case(coning_summary *s, const coning_case *c)
{
  cJSON *r = coning_summary_json(s);
  cJSON_AddStringToObject(r, "tool", "coning");
  cJSON_AddStringToObject(r, "version", coning_version());
  cJSON_AddStringToObject(r, "deck", coning_deck_file(c->deck));
  cJSON_AddStringToObject(r, "model", c->model->name);
  cJSON_AddStringToObject(r, "model_cite", c->model->cite);
  cJSON_AddStringToObject(r, "analysis", c->analysis->name);
  cJSON *p = cJSON_AddObjectToObject(r, "parameters_SI");
  add_params(p, c->model->params, c->model->nparams, CONING_SEC_PARAM, c->p);
  cJSON *ini = cJSON_AddObjectToObject(r, "initial_SI");
  add_params(ini, c->model->params, c->model->nparams, CONING_SEC_INITIAL,
             c->p);
  cJSON *st = cJSON_AddObjectToObject(r, "settings_SI");
  add_params(st, c->analysis->settings, c->analysis->nsettings,
             CONING_SEC_SETTINGS, c->s);
  cJSON *dv = cJSON_AddObjectToObject(r, "derived_SI");
  for (size_t i = 0; i < c->model->nderived; i++) {
    const coning_quantity *q = &c->model->derived[i];
    cJSON *o = cJSON_CreateObject();
    cJSON_AddItemToObject(
        o, "value",
        coning_json_number(*(const double *)((const char *)c->p + q->offset)));
    cJSON_AddStringToObject(o, "unit", q->unit);
    cJSON_AddItemToObject(dv, q->name, o);
  }
}
