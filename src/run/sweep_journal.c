/* src/run/sweep_journal.c -- the sweep journal (coning/sweep.h): its lines
 * (coning/sweep.h), as text: written with numbers that read back to the
 * same double, read back with every line checked.
 *
 * cJSON prints a number with 15 significant digits when those read back
 * within a relative DBL_EPSILON of it, which is not exactly:
 * 0.0063212536760949992 was journaled as 0.006321253676095, one unit in the
 * last place off, and a resumed or MPI sweep's results.csv differed from an
 * uninterrupted run's. Here every number is the shortest of 15, 16 or 17
 * significant digits that strtod() returns exactly (17 always do, IEEE 754
 * double: 2^53 < 10^17).
 *
 * A line is trusted only if it is whole: the header first (coning version,
 * the sweep's hash, the case count), then records of the form make_record()
 * writes. A last line without its newline was torn by a kill and is cut; a
 * corrupt line anywhere else is an error naming it (it used to end the
 * reading silently, dropping every later record, and an "ok" record without
 * results became a row of NaN). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cjson/cJSON.h>
#include "coning/sweep.h"

static int exact_numbers(cJSON *it)
{
  for (; it; it = it->next) {
    if (cJSON_IsNumber(it)) {
      char b[40];
      if (isfinite(it->valuedouble))
        coning_format_exact(it->valuedouble, b, sizeof b);
      else
        snprintf(b, sizeof b, "null"); /* JSON has no inf */
      char *s = strdup(b);
      if (!s) return -1;
      it->type = cJSON_Raw; /* printed verbatim; freed by cJSON_Delete */
      it->valuestring = s;
    } else if (it->child && exact_numbers(it->child)) {
      return -1;
    }
  }
  return 0;
}

char *coning_sweep_journal_text(const cJSON *rec)
{
  cJSON *d = cJSON_Duplicate(rec, 1);
  if (!d) return NULL;
  char *t = exact_numbers(d) ? NULL : cJSON_PrintUnformatted(d);
  cJSON_Delete(d);
  return t;
}

cJSON *coning_sweep_journal_header(unsigned long long hash, size_t ncases)
{
  char h[32];
  snprintf(h, sizeof h, "%016llx", hash);
  cJSON *o = cJSON_CreateObject();
  if (!o) return NULL;
  cJSON_AddStringToObject(o, "coning_sweep", coning_version());
  cJSON_AddStringToObject(o, "hash", h);
  cJSON_AddNumberToObject(o, "ncases", (double)ncases);
  return o;
}

static int is_str(const cJSON *a, int i)
{
  return cJSON_IsString(cJSON_GetArrayItem(a, i));
}

/* NULL if rec is a record make_record() could have written, else why not */
const char *coning_sweep_record_problem(const cJSON *rec, size_t ncases)
{
  if (!cJSON_IsObject(rec)) return "not a JSON object";
  const cJSON *k = cJSON_GetObjectItemCaseSensitive(rec, "case");
  const cJSON *ok = cJSON_GetObjectItemCaseSensitive(rec, "ok");
  if (!cJSON_IsNumber(k) || !(k->valuedouble >= 0) ||
      !(k->valuedouble < (double)ncases) ||
      k->valuedouble != floor(k->valuedouble))
    return "no \"case\" number of this sweep";
  if (!cJSON_IsBool(ok)) return "no \"ok\" true or false";
  const cJSON *it;
  if (cJSON_IsFalse(ok)) {
    if (!cJSON_IsString(cJSON_GetObjectItemCaseSensitive(rec, "code")) ||
        !cJSON_IsString(cJSON_GetObjectItemCaseSensitive(rec, "error")))
      return "a failed case without \"code\" and \"error\" texts";
    cJSON_ArrayForEach(it, rec)
    {
      if (strcmp(it->string, "case") && strcmp(it->string, "ok") &&
          strcmp(it->string, "code") && strcmp(it->string, "error"))
        return "an unknown key";
    }
    return NULL;
  }
  const cJSON *r = cJSON_GetObjectItemCaseSensitive(rec, "r");
  const cJSON *t = cJSON_GetObjectItemCaseSensitive(rec, "t");
  if (!cJSON_IsArray(r) || !cJSON_IsArray(t))
    return "a finished case without its results (\"r\" and \"t\" lists)";
  cJSON_ArrayForEach(it, r)
  {
    const cJSON *v = cJSON_GetArrayItem(it, 2);
    if (!cJSON_IsArray(it) || cJSON_GetArraySize(it) != 3 || !is_str(it, 0) ||
        !is_str(it, 1) ||
        !((cJSON_IsNumber(v) && isfinite(v->valuedouble)) || cJSON_IsNull(v)))
      return "a result that is not [name, unit, finite number or null]";
  }
  cJSON_ArrayForEach(it, t)
  {
    if (!cJSON_IsArray(it) || cJSON_GetArraySize(it) != 2 || !is_str(it, 0) ||
        !is_str(it, 1))
      return "a text result that is not [name, text]";
  }
  cJSON_ArrayForEach(it, rec)
  {
    if (strcmp(it->string, "case") && strcmp(it->string, "ok") &&
        strcmp(it->string, "r") && strcmp(it->string, "t"))
      return "an unknown key";
  }
  return NULL;
}

int coning_sweep_journal_parse(const char *text, size_t len, const char *path,
                               const char *hash, size_t ncases, cJSON **rec,
                               size_t *good_end, coning_err *err)
{
  *good_end = 0;
  size_t pos = 0;
  int line = 0;
  while (pos < len) {
    const char *s = text + pos;
    const char *nl = memchr(s, '\n', len - pos);
    if (!nl) break; /* torn by a kill: cut off before appending */
    const size_t n = (size_t)(nl - s);
    line++;
    /* the whole line one JSON value: cJSON stops after the first value and
     * would accept "{...}garbage" */
    const char *pe = NULL;
    cJSON *o = cJSON_ParseWithLengthOpts(s, n, &pe, 0);
    if (o) {
      for (; pe && pe < nl; pe++)
        if (*pe != ' ' && *pe != '\t' && *pe != '\r') break;
      if (pe != nl) {
        cJSON_Delete(o);
        o = NULL;
      }
    }
    if (line == 1) {
      const cJSON *v = cJSON_GetObjectItemCaseSensitive(o, "coning_sweep");
      const cJSON *h = cJSON_GetObjectItemCaseSensitive(o, "hash");
      const cJSON *nc = cJSON_GetObjectItemCaseSensitive(o, "ncases");
      int rc = CONING_OK;
      if (!cJSON_IsString(v) || !cJSON_IsString(h) || !cJSON_IsNumber(nc))
        rc = coning_errf(err, CONING_EINPUT,
                         "%s:1: not a sweep journal (no header line with "
                         "coning_sweep, hash, ncases): remove it or run "
                         "without --resume",
                         path);
      else if (strcmp(h->valuestring, hash) ||
               nc->valuedouble != (double)ncases)
        rc = coning_errf(err, CONING_EINPUT,
                         "%s: this journal was written by a different sweep "
                         "(deck or cases changed: hash %.40s, this deck %s); "
                         "remove it or run without --resume",
                         path, h->valuestring, hash);
      else if (strcmp(v->valuestring, coning_version()))
        rc = coning_errf(err, CONING_EINPUT,
                         "%s: this journal was written by coning %.40s, this "
                         "is %s: its results would not be this version's; "
                         "remove it or run without --resume",
                         path, v->valuestring, coning_version());
      cJSON_Delete(o);
      if (rc) return rc;
    } else {
      const char *why =
          o ? coning_sweep_record_problem(o, ncases) : "not valid JSON";
      if (why) {
        cJSON_Delete(o);
        return coning_errf(err, CONING_EINPUT,
                           "%s:%d: corrupt journal record (%s): remove that "
                           "line (its case is computed again) or run without "
                           "--resume",
                           path, line, why);
      }
      const size_t k =
          (size_t)cJSON_GetObjectItemCaseSensitive(o, "case")->valuedouble;
      if (!rec[k])
        rec[k] = o; /* the first record of a case wins */
      else
        cJSON_Delete(o);
    }
    pos += n + 1;
    *good_end = pos;
  }
  return CONING_OK;
}
