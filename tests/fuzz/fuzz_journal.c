/* tests/fuzz/fuzz_journal.c -- any bytes as a sweep journal read by
 * --resume (issue 16: a corrupt line dropped every later record, an "ok"
 * record without results became a row of NaN). Must never crash, leak or
 * read out of bounds; an error carries a message; every record accepted is
 * well formed, and writes back (exact numbers) to text that reads back to
 * the same text. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <cjson/cJSON.h>
#include "coning/coning.h"
#include "coning/sweep.h"

enum { NCASES = 64 };

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  static int init;
  if (!init) {
    coning_init();
    init = 1;
  }
  cJSON *rec[NCASES] = {NULL};
  coning_err err;
  err.msg[0] = '\0';
  size_t end = 0;
  int rc =
      coning_sweep_journal_parse((const char *)data, size, "fuzz.jsonl",
                                 "0123456789abcdef", NCASES, rec, &end, &err);
  if (rc && !err.msg[0]) abort();
  if (end > size) abort();
  for (size_t k = 0; k < NCASES; k++) {
    if (!rec[k]) continue;
    if (coning_sweep_record_problem(rec[k], NCASES)) abort();
    char *t = coning_sweep_journal_text(rec[k]);
    if (!t) abort();
    cJSON *back = cJSON_Parse(t);
    char *t2 = back ? coning_sweep_journal_text(back) : NULL;
    if (!t2 || strcmp(t, t2)) abort(); /* numbers did not come back */
    cJSON_free(t);
    cJSON_free(t2);
    cJSON_Delete(back);
    cJSON_Delete(rec[k]);
  }
  return 0;
}
