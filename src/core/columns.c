/* src/core/columns.c -- DIR/name.columns.json: what each column of a CSV
 * is (issue 14). Written when the CSV is committed, through the same
 * all-or-nothing temporaries, so a description never outlives its file:
 *
 *   {"file": "timeseries.csv", "format": "coning-columns 1", "rows": 1201,
 *    "unit_convention": "...",
 *    "columns": [{"label": "t_s", "name": "t", "unit": "s",
 *                 "meaning": "time", "si_unit": "s", "to_si": 1}, ...]}
 *
 * The run's one unit convention (docs/outputs.md): every number in every
 * file of a run is in the unit its description states -- a CSV column in
 * columns.json, a summary result in its own "unit" -- and si_unit/to_si
 * give the SI value (value * to_si, in si_unit). Display units (deg, min,
 * ft lbf) are kept where the papers print them, so a column compares with
 * the printed table as it is; the factor makes it SI without guessing from
 * the label, which cannot be split back reliably ("H1_N_m_s"). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cjson/cJSON.h>
#include "coning/output.h"
#include "coning/units.h"
#include "output_impl.h"

/* Non-SI unit words of the decks and the papers, and the SI unit each is
 * converted to (the factor comes from udunits2, not from here). */
static const char *const si_of[][2] = {
    {"min", "s"},     {"h", "s"},     {"hr", "s"},       {"day", "s"},
    {"ms", "s"},      {"deg", "rad"}, {"degree", "rad"}, {"rev", "rad"},
    {"rpm", "rad/s"}, {"ft", "m"},    {"in", "m"},       {"km", "m"},
    {"mm", "m"},      {"cm", "m"},    {"lbf", "N"},      {"lb", "kg"},
    {"slug", "kg"},   {"g", "kg"},    {"kN", "N"},       {"mrad", "rad"},
    {"percent", "1"}, {"cycle", "1"}, {"cycles", "1"},
};

/* unit with every non-SI word replaced by its SI unit, into buf */
static void si_unit(const char *unit, char *buf, size_t len)
{
  size_t o = 0;
  buf[0] = '\0';
  for (const char *u = unit; *u && o + 16 < len;) {
    const size_t b = strcspn(u, " */^()");
    if (b == 0 || u[0] == '^') {
      /* a separator, or an exponent: copied as it is */
      size_t e = b == 0 && u[0] != '^' ? 1 : 1 + strcspn(u + 1, " */()");
      if (o + e >= len) break;
      memcpy(buf + o, u, e);
      o += e, u += e;
      buf[o] = '\0';
      continue;
    }
    const char *rep = NULL;
    for (size_t i = 0; i < sizeof si_of / sizeof si_of[0]; i++)
      if (strlen(si_of[i][0]) == b && !strncmp(u, si_of[i][0], b))
        rep = si_of[i][1];
    const int paren = rep && strchr(rep, '/') && u[b] == '^';
    o += (size_t)snprintf(buf + o, len - o, "%s%.*s%s", paren ? "(" : "",
                          rep ? (int)strlen(rep) : (int)b, rep ? rep : u,
                          paren ? ")" : "");
    u += b;
  }
}

int coning__columns_write(coning_outdir *o, const char *csvname, size_t ncols,
                          size_t ntext, char *const label[], char *const name[],
                          char *const unit[], char *const doc[],
                          unsigned long long nrows, coning_err *err)
{
  const size_t n = ncols + ntext;
  coning_column *c = calloc(n ? n : 1, sizeof *c);
  if (!c) return coning_errf(err, CONING_ENOMEM, "out of memory");
  for (size_t i = 0; i < n; i++)
    c[i] = (coning_column){label[i], name[i], unit[i], doc[i], i >= ncols};
  int rc = coning_columns_write(o, csvname, c, n, nrows, err);
  free(c);
  return rc;
}

int coning_columns_write(coning_outdir *o, const char *csvname,
                         const coning_column *col, size_t n,
                         unsigned long long nrows, coning_err *err)
{
  cJSON *root = cJSON_CreateObject();
  if (!root) return coning_errf(err, CONING_ENOMEM, "out of memory");
  cJSON_AddStringToObject(root, "file", csvname);
  cJSON_AddStringToObject(root, "format", "coning-columns 1");
  cJSON_AddNumberToObject(root, "rows", (double)nrows);
  cJSON_AddStringToObject(
      root, "unit_convention",
      "each number is in its column's unit (udunits2 syntax; \"1\": "
      "dimensionless; \"\": text); value * to_si is the SI value in "
      "si_unit. Empty CSV cells are texts left out; nan, inf and -inf are "
      "NaN and infinities");
  cJSON *cols = cJSON_AddArrayToObject(root, "columns");
  for (size_t i = 0; cols && i < n; i++) {
    cJSON *c = cJSON_CreateObject();
    if (!c) break;
    const int text = col[i].text;
    const char *u = col[i].unit ? col[i].unit : "";
    if (!text && !*u) u = "1";
    cJSON_AddStringToObject(c, "label", col[i].label);
    cJSON_AddStringToObject(c, "name", col[i].name);
    cJSON_AddStringToObject(c, "type", text ? "text" : "number");
    cJSON_AddStringToObject(c, "unit", text ? "" : u);
    cJSON_AddStringToObject(c, "meaning", col[i].meaning ? col[i].meaning : "");
    if (!text) {
      char si[256];
      double f = NAN;
      si_unit(u, si, sizeof si);
      coning_err e;
      coning_err_clear(&e);
      if (o->units && coning_units_convert(o->units, 1.0, u, si, &f, &e) == 0) {
        cJSON_AddStringToObject(c, "si_unit", si);
        cJSON_AddNumberToObject(c, "to_si", f);
      }
    }
    cJSON_AddItemToArray(cols, c);
  }
  char *t = coning_json_print(root, 1);
  cJSON_Delete(root);
  if (!t) return coning_errf(err, CONING_ENOMEM, "out of memory");
  char fn[512];
  snprintf(fn, sizeof fn, "%s.columns.json", csvname);
  coning_outfile *f;
  int rc = coning_outfile_open(o, fn, &f, err);
  if (!rc) {
    fputs(t, coning_outfile_stream(f));
    fputc('\n', coning_outfile_stream(f));
    rc = coning_outfile_commit(f, err);
  }
  cJSON_free(t);
  return rc;
}
