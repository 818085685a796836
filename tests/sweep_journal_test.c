/* tests/sweep_journal_test.c -- the sweep journal (src/analysis/
 * sweep_journal.c, issue 16 item 6): numbers that cJSON's 15-digit printing
 * does not give back are journaled and read back bit for bit; every line is
 * checked (a record without results, a corrupt line in the middle, a
 * foreign header are errors naming the line; a torn last line is cut). */
#include <float.h>
#include <stdint.h>
#include <string.h>
#include <cjson/cJSON.h>
#include <gsl/gsl_rng.h>
#include "check.h"
#include "coning/coning.h"
#include "coning/sweep.h"

static const char *const HASH = "00c0ffee12345678";

/* A record as make_record() writes one: case k, one result of value v. */
static cJSON *record(size_t k, double v)
{
  cJSON *r = cJSON_CreateObject();
  cJSON_AddNumberToObject(r, "case", (double)k);
  cJSON_AddBoolToObject(r, "ok", 1);
  cJSON *num = cJSON_AddArrayToObject(r, "r");
  cJSON *row = cJSON_CreateArray();
  cJSON_AddItemToArray(row, cJSON_CreateString("rate"));
  cJSON_AddItemToArray(row, cJSON_CreateString("1/s"));
  cJSON_AddItemToArray(row, cJSON_CreateNumber(v));
  cJSON_AddItemToArray(num, row);
  cJSON_AddArrayToObject(r, "t");
  return r;
}

/* The journal of records rec[0..n) (header first), as one text. */
static char *journal(cJSON **rec, size_t n, size_t ncases)
{
  size_t cap = 256, len = 0;
  char *buf = malloc(cap);
  cJSON *h = coning_sweep_journal_header(0x00c0ffee12345678ull, ncases);
  for (size_t i = 0; i <= n; i++) {
    char *t = coning_sweep_journal_text(i == 0 ? h : rec[i - 1]);
    size_t m = strlen(t);
    while (len + m + 2 > cap)
      buf = realloc(buf, cap *= 2);
    memcpy(buf + len, t, m);
    buf[len + m] = '\n';
    len += m + 1;
    cJSON_free(t);
  }
  buf[len] = '\0';
  cJSON_Delete(h);
  return buf;
}

static double value_of(const cJSON *rec)
{
  const cJSON *r = cJSON_GetObjectItemCaseSensitive(rec, "r");
  return cJSON_GetArrayItem(cJSON_GetArrayItem(r, 0), 2)->valuedouble;
}

static int roundtrips15(double v)
{
  char b[64];
  snprintf(b, sizeof b, "%.15g", v);
  return strtod(b, NULL) == v;
}

static void free_recs(cJSON **rec, size_t n)
{
  for (size_t k = 0; k < n; k++) {
    cJSON_Delete(rec[k]);
    rec[k] = NULL;
  }
}

static void test_exact(void)
{
  /* the value, and others 15 digits do not give back */
  static const double vals[] = {0.0063212536760949992, 0.1 + 0.2,    1.0 / 3.0,
                                2.385 / 7.0,           -M_PI * 1e10, DBL_MAX,
                                1e-300 / 3.0};
  const size_t n = sizeof vals / sizeof vals[0];
  cJSON *rec[16], *back[16] = {NULL};
  size_t lossy_cjson = 0;
  for (size_t k = 0; k < n; k++) {
    /* the test's premise: these need 16 or 17 digits */
    CHECK(!roundtrips15(vals[k]), "%.17g round-trips at 15 digits", vals[k]);
    rec[k] = record(k, vals[k]);
    /* cJSON's own printing (the old journal) loses some of them */
    char *t = cJSON_PrintUnformatted(rec[k]);
    cJSON *o = cJSON_Parse(t);
    lossy_cjson += value_of(o) != vals[k];
    cJSON_Delete(o);
    cJSON_free(t);
  }
  printf("sweep_journal_test: cJSON_Print gives back %zu of %zu values "
         "inexactly\n",
         lossy_cjson, n);
  char *text = journal(rec, n, n);
  coning_err err;
  size_t end = 0;
  CHECK_OK(coning_sweep_journal_parse(text, strlen(text), "j.jsonl", HASH, n,
                                      back, &end, &err),
           &err);
  CHECK(end == strlen(text), "good_end %zu of %zu", end, strlen(text));
  for (size_t k = 0; k < n; k++) {
    CHECK(back[k] != NULL, "case %zu not read back", k);
    if (back[k])
      CHECK(value_of(back[k]) == vals[k], "case %zu: %.17g back as %.17g", k,
            vals[k], value_of(back[k]));
  }
  free(text);
  free_recs(rec, n);
  free_recs(back, n);

  /* 20000 doubles of random bits (finite): every one exact */
  gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(r, 20261218);
  size_t bad = 0, need17 = 0;
  for (int i = 0; i < 20000; i++) {
    uint64_t u = ((uint64_t)gsl_rng_get(r) << 32) ^ gsl_rng_get(r);
    double v;
    memcpy(&v, &u, sizeof v);
    if (!isfinite(v)) continue;
    char b[40];
    coning_format_exact(v, b, sizeof b);
    need17 += strlen(b) > 0 && !roundtrips15(v);
    bad += strtod(b, NULL) != v;
    cJSON *one = record(0, v), *got[1] = {NULL};
    char *t = journal(&one, 1, 1);
    if (coning_sweep_journal_parse(t, strlen(t), "r.jsonl", HASH, 1, got, &end,
                                   &err) ||
        !got[0] || value_of(got[0]) != v)
      bad++;
    free(t);
    cJSON_Delete(one);
    cJSON_Delete(got[0]);
  }
  gsl_rng_free(r);
  CHECK(bad == 0, "%zu random doubles not exact", bad);
  CHECK(need17 > 1000, "only %zu of the random doubles needed > 15 digits",
        need17);
  /* shortest: 0.1 stays 0.1 */
  char b[40];
  CHECK(!strcmp(coning_format_exact(0.1, b, sizeof b), "0.1"), "0.1 -> %s", b);
  CHECK(!strcmp(coning_format_exact(0.1 + 0.2, b, sizeof b),
                "0.30000000000000004"),
        "0.1 + 0.2 -> %s", b);
}

/* parse text; rc and message */
static int parse(const char *text, size_t ncases, cJSON **rec, size_t *end,
                 coning_err *err)
{
  coning_err_clear(err);
  return coning_sweep_journal_parse(text, strlen(text), "j.jsonl", HASH, ncases,
                                    rec, end, err);
}

static void test_lines(void)
{
  cJSON *rec[8] = {NULL};
  coning_err err;
  size_t end;
  cJSON *a = record(0, 2.385), *b = record(1, 4.77), *c = record(2, 9.54);
  cJSON *three[3] = {a, b, c};
  char *good = journal(three, 3, 5);
  /* whole */
  CHECK_OK(parse(good, 5, rec, &end, &err), &err);
  CHECK(rec[0] && rec[1] && rec[2] && !rec[3], "records read");
  free_recs(rec, 8);
  /* a torn last line (a kill mid-write) is cut, the rest kept */
  char torn[4096];
  snprintf(torn, sizeof torn, "%s{\"case\":3,\"ok\":tr", good);
  CHECK_OK(parse(torn, 5, rec, &end, &err), &err);
  CHECK(end == strlen(good) && rec[2] && !rec[3], "torn: end %zu of %zu", end,
        strlen(good));
  free_recs(rec, 8);
  /* "ok" with no results was a row of NaN */
  char *nl2 = strchr(strchr(good, '\n') + 1, '\n'); /* end of line 2 */
  char bad[4096];
  snprintf(bad, sizeof bad, "%.*s{\"case\":3,\"ok\":true}\n%s",
           (int)(nl2 + 1 - good), good, nl2 + 1);
  CHECK(parse(bad, 5, rec, &end, &err) == CONING_EINPUT &&
            strstr(err.msg, "j.jsonl:3: corrupt journal record (a finished "
                            "case without its results"),
        "ok without results: %s", err.msg);
  free_recs(rec, 8);
  /* a corrupt line in the middle: an error naming it (it used to end the
   * reading silently, dropping every later record) */
  snprintf(bad, sizeof bad, "%.*sgarbage\n%s", (int)(nl2 + 1 - good), good,
           nl2 + 1);
  CHECK(parse(bad, 5, rec, &end, &err) == CONING_EINPUT &&
            strstr(err.msg, "j.jsonl:3: corrupt journal record (not valid "
                            "JSON)"),
        "corrupt line: %s", err.msg);
  free_recs(rec, 8);
  /* a case number outside the sweep, a result that is not a number */
  snprintf(bad, sizeof bad,
           "%.*s{\"case\":7,\"ok\":false,\"code\":\"x\","
           "\"error\":\"y\"}\n",
           (int)(nl2 + 1 - good), good);
  CHECK(parse(bad, 5, rec, &end, &err) == CONING_EINPUT &&
            strstr(err.msg, "no \"case\" number of this sweep"),
        "case 7: %s", err.msg);
  free_recs(rec, 8);
  snprintf(bad, sizeof bad,
           "%.*s{\"case\":3,\"ok\":true,\"r\":[[\"a\",\"s\",\"1\"]],\"t\":[]}"
           "\n",
           (int)(nl2 + 1 - good), good);
  CHECK(parse(bad, 5, rec, &end, &err) == CONING_EINPUT &&
            strstr(err.msg, "not [name, unit, finite number or null]"),
        "string result: %s", err.msg);
  free_recs(rec, 8);
  /* found by fuzz_journal: a number beyond 1.8e308 reads as inf (and
   * printed back "inf", not JSON); a line with a valid value and then
   * garbage was taken for the value */
  snprintf(bad, sizeof bad,
           "%.*s{\"case\":3,\"ok\":true,\"r\":[[\"a\",\"s\",3e999]],"
           "\"t\":[]}\n",
           (int)(nl2 + 1 - good), good);
  CHECK(parse(bad, 5, rec, &end, &err) == CONING_EINPUT &&
            strstr(err.msg, "finite number"),
        "3e999: %s", err.msg);
  free_recs(rec, 8);
  snprintf(bad, sizeof bad,
           "%.*s{\"case\":3,\"ok\":false,\"code\":\"x\","
           "\"error\":\"y\"}trailing\n",
           (int)(nl2 + 1 - good), good);
  CHECK(parse(bad, 5, rec, &end, &err) == CONING_EINPUT &&
            strstr(err.msg, "j.jsonl:3: corrupt journal record (not valid "
                            "JSON)"),
        "trailing garbage: %s", err.msg);
  free_recs(rec, 8);
  /* another sweep's journal (hash), another case count, another version */
  CHECK(coning_sweep_journal_parse(good, strlen(good), "j.jsonl",
                                   "ffffffffffffffff", 5, rec, &end,
                                   &err) == CONING_EINPUT &&
            strstr(err.msg, "written by a different sweep"),
        "foreign: %s", err.msg);
  free_recs(rec, 8);
  CHECK(parse(good, 6, rec, &end, &err) == CONING_EINPUT, "ncases 6: %s",
        err.msg);
  free_recs(rec, 8);
  char *v = strstr(good, coning_version());
  if (v) {
    snprintf(bad, sizeof bad, "%.*s9.9.9%s", (int)(v - good), good,
             v + strlen(coning_version()));
    CHECK(parse(bad, 5, rec, &end, &err) == CONING_EINPUT &&
              strstr(err.msg, "written by coning 9.9.9"),
          "version: %s", err.msg);
    free_recs(rec, 8);
  }
  CHECK(parse("not json\n", 5, rec, &end, &err) == CONING_EINPUT &&
            strstr(err.msg, "j.jsonl:1: not a sweep journal"),
        "no header: %s", err.msg);
  /* the first record of a case wins */
  snprintf(bad, sizeof bad, "%s", good);
  cJSON *again = record(0, 1.0);
  char *t = coning_sweep_journal_text(again);
  snprintf(bad + strlen(bad), sizeof bad - strlen(bad), "%s\n", t);
  cJSON_free(t);
  cJSON_Delete(again);
  CHECK_OK(parse(bad, 5, rec, &end, &err), &err);
  CHECK(rec[0] && value_of(rec[0]) == 2.385, "first record wins");
  free_recs(rec, 8);
  /* empty: no journal yet */
  CHECK_OK(parse("", 5, rec, &end, &err), &err);
  CHECK(end == 0, "empty");
  free(good);
  cJSON_Delete(a);
  cJSON_Delete(b);
  cJSON_Delete(c);
}

int main(void)
{
  coning_init();
  test_exact();
  test_lines();
  return check_report("sweep_journal_test");
}
