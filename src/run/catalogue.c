/* src/run/catalogue.c -- the models and analyses as data (coning/run.h):
 * what `coning models` and `coning analyses` print for a person, as JSON
 * for a program (`coning models --json`, the Python package's
 * coning.models()). Built from the same const tables, so it cannot
 * disagree with what a deck accepts. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <cjson/cJSON.h>
#include "coning/run.h"

static const char *section_name(int s)
{
  return s == CONING_SEC_PARAM     ? "parameters"
         : s == CONING_SEC_INITIAL ? "initial"
         : s == CONING_SEC_FIELD   ? "field"
                                   : "run";
}

static const char *type_name(coning_type t)
{
  switch (t) {
  case CONING_REAL:
    return "real";
  case CONING_INT:
    return "int";
  case CONING_BOOL:
    return "bool";
  case CONING_ENUM:
    return "choice";
  case CONING_VEC:
    return "list";
  case CONING_STR:
    return "string";
  case CONING_RECORD:
    return "record";
  case CONING_RECORDS:
    return "records";
  }
  return "?";
}

/* a bound as a number, or null when it is no bound (+-1e300, NAN) */
static cJSON *bound(double v)
{
  return isfinite(v) && fabs(v) < 1e299 ? cJSON_CreateNumber(v)
                                        : cJSON_CreateNull();
}

static cJSON *choices(const char *c)
{
  cJSON *a = cJSON_CreateArray();
  while (c && *c) {
    const size_t n = strcspn(c, "|");
    char buf[128];
    snprintf(buf, sizeof buf, "%.*s", (int)n, c);
    cJSON_AddItemToArray(a, cJSON_CreateString(buf));
    c += n + (c[n] == '|');
  }
  return a;
}

static cJSON *param(const coning_param *q);

/* A record's kinds: each with its tag value (name), doc and field table. */
static cJSON *kinds(const coning_param *q)
{
  cJSON *a = cJSON_CreateArray();
  for (size_t k = 0; k < q->nkinds; k++) {
    const coning_record_kind *rk = &q->kinds[k];
    cJSON *o = cJSON_CreateObject();
    cJSON_AddStringToObject(o, "name", rk->name ? rk->name : "");
    cJSON_AddStringToObject(o, "doc", rk->doc ? rk->doc : "");
    cJSON *f = cJSON_AddArrayToObject(o, "fields");
    for (size_t i = 0; i < rk->nfields; i++)
      cJSON_AddItemToArray(f, param(&rk->fields[i]));
    cJSON_AddItemToArray(a, o);
  }
  return a;
}

static cJSON *param(const coning_param *q)
{
  cJSON *o = cJSON_CreateObject();
  cJSON_AddStringToObject(o, "key", q->key);
  cJSON_AddStringToObject(o, "section", section_name(q->section));
  cJSON_AddStringToObject(o, "type", type_name(q->type));
  cJSON_AddStringToObject(o, "unit", q->unit);
  const int req = q->type == CONING_REAL && isnan(q->def) &&
                  !(q->flags & CONING_F_DERIVED_OK);
  cJSON_AddBoolToObject(o, "required", req);
  cJSON *def = NULL;
  if (q->type == CONING_REAL)
    def = isnan(q->def) ? cJSON_CreateNull() : cJSON_CreateNumber(q->def);
  else if (q->type == CONING_INT)
    def = cJSON_CreateNumber(q->def);
  else if (q->type == CONING_BOOL)
    def = cJSON_CreateBool(q->def != 0);
  else if (q->type == CONING_ENUM) {
    cJSON *c = choices(q->choices);
    cJSON *d = cJSON_GetArrayItem(c, (int)q->def);
    def = d ? cJSON_CreateString(d->valuestring) : cJSON_CreateNull();
    cJSON_AddItemToObject(o, "choices", c);
  } else
    def = cJSON_CreateNull();
  cJSON_AddItemToObject(o, "default", def);
  if (q->type == CONING_REAL || q->type == CONING_INT ||
      q->type == CONING_VEC) {
    cJSON_AddItemToObject(o, "min", bound(q->min));
    cJSON_AddItemToObject(o, "max", bound(q->max));
    cJSON_AddBoolToObject(o, "min_excluded", (q->flags & CONING_F_GT_MIN) != 0);
    cJSON_AddBoolToObject(o, "nonzero", (q->flags & CONING_F_NONZERO) != 0);
  }
  if (q->type == CONING_VEC || q->type == CONING_STR ||
      q->type == CONING_RECORDS)
    cJSON_AddNumberToObject(o, "max_length", (double)q->maxlen);
  if (q->type == CONING_RECORD || q->type == CONING_RECORDS) {
    if (q->tag)
      cJSON_AddStringToObject(o, "tag", q->tag);
    else
      cJSON_AddNullToObject(o, "tag");
    cJSON_AddItemToObject(o, "kinds", kinds(q));
  }
  if (q->type == CONING_STR) {
    cJSON_AddBoolToObject(o, "file", (q->flags & CONING_F_PATH) != 0);
    if (q->choices) cJSON_AddItemToObject(o, "words", choices(q->choices));
  }
  cJSON_AddBoolToObject(o, "derived_if_missing",
                        (q->flags & CONING_F_DERIVED_OK) != 0);
  cJSON_AddStringToObject(o, "doc", q->doc ? q->doc : "");
  return o;
}

static cJSON *quantity(const coning_quantity *q)
{
  cJSON *o = cJSON_CreateObject();
  cJSON_AddStringToObject(o, "name", q->name);
  cJSON_AddStringToObject(o, "unit", q->unit);
  cJSON_AddStringToObject(o, "display_unit", coning_quantity_unit(q));
  cJSON_AddNumberToObject(o, "display_scale", q->scale);
  cJSON_AddStringToObject(o, "doc", q->doc ? q->doc : "");
  return o;
}

static char *print(cJSON *root)
{
  char *t = root ? cJSON_Print(root) : NULL;
  cJSON_Delete(root);
  char *out = t ? strdup(t) : NULL; /* freed with coning_free() */
  cJSON_free(t);
  return out;
}

char *coning_models_json(void)
{
  cJSON *a = cJSON_CreateArray();
  for (const coning_model *const *m = coning_models(); a && *m; m++) {
    cJSON *o = cJSON_CreateObject();
    cJSON_AddStringToObject(o, "name", (*m)->name);
    cJSON_AddStringToObject(o, "cite", (*m)->cite ? (*m)->cite : "");
    cJSON_AddStringToObject(o, "doc", (*m)->doc ? (*m)->doc : "");
    cJSON_AddBoolToObject(o, "simulates", (*m)->rhs != NULL);
    cJSON *pa = cJSON_AddArrayToObject(o, "parameters");
    for (size_t i = 0; i < (*m)->nparams; i++)
      cJSON_AddItemToArray(pa, param(&(*m)->params[i]));
    cJSON *dv = cJSON_AddArrayToObject(o, "derived");
    for (size_t i = 0; i < (*m)->nderived; i++)
      cJSON_AddItemToArray(dv, quantity(&(*m)->derived[i]));
    cJSON *ou = cJSON_AddArrayToObject(o, "outputs");
    for (size_t i = 0; i < (*m)->noutputs; i++)
      cJSON_AddItemToArray(ou, quantity(&(*m)->outputs[i]));
    cJSON_AddItemToArray(a, o);
  }
  return print(a);
}

char *coning_analyses_json(void)
{
  cJSON *a = cJSON_CreateArray();
  for (const coning_analysis *const *p = coning_analyses(); a && *p; p++) {
    cJSON *o = cJSON_CreateObject();
    cJSON_AddStringToObject(o, "name", (*p)->name);
    cJSON_AddStringToObject(o, "cite", (*p)->cite ? (*p)->cite : "");
    cJSON_AddStringToObject(o, "doc", (*p)->doc ? (*p)->doc : "");
    if ((*p)->models)
      cJSON_AddItemToObject(o, "models", choices((*p)->models));
    else
      cJSON_AddNullToObject(o, "models");
    if ((*p)->sections)
      cJSON_AddItemToObject(o, "sections", choices((*p)->sections));
    cJSON *st = cJSON_AddArrayToObject(o, "settings");
    for (size_t i = 0; i < (*p)->nsettings; i++)
      cJSON_AddItemToArray(st, param(&(*p)->settings[i]));
    cJSON_AddItemToArray(a, o);
  }
  return print(a);
}
