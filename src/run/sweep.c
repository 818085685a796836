/* sweep.c: the `sweep` analysis -- any deck parameter path(s) over grids,
 * lists, explicit case points and Monte Carlo draws (sweep_plan.c), each
 * case a full deck run through its own analysis with no files, its summary
 * results collected into one row of DIR/results.csv.
 *
 * Cases run OpenMP-parallel (sweep_map.c). Each finished case is appended
 * at once to DIR/sweep_journal.jsonl (one JSON line, flushed and fsync'ed),
 * so a killed sweep loses nothing: `--resume` (job->resume) reads the
 * journal back (a torn last line is cut off), checks it was written by this
 * very sweep (a hash of the deck and of every case's values) and computes
 * only the missing cases. results.csv is built from the records in case
 * order at the end, identical for any thread count, rank count or number of
 * interruptions. A failed case is a row with its error; the sweep goes on.
 *
 * Across processes (job->ranks: MPI ranks, whose operations the CLI's
 * libconing_mpi supplies; the library links no MPI) case k belongs to rank
 * k mod size; each rank journals to sweep_journal.<rank>.jsonl and rank 0
 * gathers the records and writes the one results.csv. */
#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cjson/cJSON.h>
#include <omp.h>

#include "coning/plot.h"
#include "coning/sweep.h"
#include "coning/timeseries.h"

/* ---- one case ------------------------------------------------------------ */

static int run_deck(const coning_deck *d, const coning_units *u,
                    coning_summary *s, coning_timeseries *series,
                    coning_err *err)
{
  coning_case c;
  memset(&c, 0, sizeof c);
  /* case setups may run in parallel: the units system locks udunits2's
   * global parser itself (units.c) */
  int rc = coning_case_setup(&c, d, u, err);
  if (rc != CONING_OK) return rc;
  coning_job job;
  memset(&job, 0, sizeof job);
  job.c = &c;
  job.out = NULL;
  job.summary = s;
  job.nthreads = 1; /* parallelism is over cases */
  job.series = series;
  rc = coning_job_run(&job, err);
  coning_case_release(&c);
  return rc;
}

int coning_sweep_run_deck(const coning_deck *d, const coning_units *u,
                          coning_summary *s, coning_err *err)
{
  return run_deck(d, u, s, NULL, err);
}

typedef struct {
  coning_job *job;
  const coning_deck *deck;
  coning_deck *tmpl; /* the deck every case starts from */
  coning_sweep_plan *plan;
  size_t n;
  cJSON **rec; /* case records, slot k written by the thread running k */
  unsigned char *skip;
  unsigned char *fresh; /* computed in this run (MPI gather) */
  FILE *journal;
  char journal_path[4096];
  int rank, size;
  int shard, nshards;        /* --shard I/N (nshards 0: none) */
  const coning_ranks *ranks; /* NULL when size is 1 */
} sweep_ctx;

/* Is name among want (NULL: keep everything)? */
static int wanted(const char *const *want, const char *name)
{
  if (!want) return 1;
  for (size_t i = 0; want[i]; i++)
    if (strcmp(want[i], name) == 0) return 1;
  return 0;
}

/* The summary's results as a record: numbers (with units) and texts; only
 * the deck's `results:` names when it lists them (a million-case sweep then
 * keeps a few numbers per case in memory, not the whole summary). */
static cJSON *make_record(size_t k, int rc, const coning_err *e,
                          coning_summary *s, const char *const *want)
{
  cJSON *r = cJSON_CreateObject();
  if (!r) return NULL;
  cJSON_AddNumberToObject(r, "case", (double)k);
  cJSON_AddBoolToObject(r, "ok", rc == CONING_OK);
  if (rc != CONING_OK) {
    cJSON_AddStringToObject(r, "code", coning_err_name(rc));
    cJSON_AddStringToObject(r, "error", e->msg[0] ? e->msg : "failed");
    return r;
  }
  cJSON *num = cJSON_AddArrayToObject(r, "r");
  cJSON *txt = cJSON_AddArrayToObject(r, "t");
  cJSON *res = s ? coning_summary_results(s) : NULL;
  cJSON *it;
  cJSON_ArrayForEach(it, res)
  {
    const cJSON *v = it, *un = NULL;
    if (cJSON_IsObject(it)) {
      v = cJSON_GetObjectItemCaseSensitive(it, "value");
      if (!v) v = cJSON_GetObjectItemCaseSensitive(it, "text");
      un = cJSON_GetObjectItemCaseSensitive(it, "unit");
    }
    if (!v || !it->string || !wanted(want, it->string)) continue;
    if (cJSON_IsNumber(v) || cJSON_IsNull(v)) {
      cJSON *row = cJSON_CreateArray();
      cJSON_AddItemToArray(row, cJSON_CreateString(it->string));
      cJSON_AddItemToArray(
          row, cJSON_CreateString(cJSON_IsString(un) ? un->valuestring : ""));
      cJSON_AddItemToArray(row, cJSON_IsNumber(v)
                                    ? cJSON_CreateNumber(v->valuedouble)
                                    : cJSON_CreateNull());
      cJSON_AddItemToArray(num, row);
    } else if (cJSON_IsString(v)) {
      cJSON *row = cJSON_CreateArray();
      cJSON_AddItemToArray(row, cJSON_CreateString(it->string));
      cJSON_AddItemToArray(row, cJSON_CreateString(v->valuestring));
      cJSON_AddItemToArray(txt, row);
    } /* arrays and objects: not a CSV cell */
  }
  return r;
}

static int run_case(void *vctx, size_t k, coning_err *err)
{
  sweep_ctx *x = vctx;
  coning_deck *cd = NULL;
  coning_summary *s = NULL;
  int rc = coning_sweep_case_deck(x->plan, x->tmpl, k, &cd, err);
  if (rc == CONING_OK) {
    if (!(s = coning_summary_alloc()))
      rc = coning_errf(err, CONING_ENOMEM, "sweep: out of memory");
    else
      rc = coning_sweep_run_deck(cd, x->job->c->units, s, err);
  }
  x->rec[k] = make_record(k, rc, err, s, coning_sweep_plan_results(x->plan));
  if (x->fresh) x->fresh[k] = 1;
  coning_summary_free(s);
  coning_deck_free(cd);
  if (!x->rec[k])
    return coning_errf(err, CONING_ENOMEM, "sweep: out of memory");
  return rc;
}

static int journal_line(FILE *f, const cJSON *rec, coning_err *err)
{
  char *t = coning_sweep_journal_text(rec); /* numbers read back exactly */
  if (!t) return coning_errf(err, CONING_ENOMEM, "sweep: out of memory");
  int bad = fputs(t, f) < 0 || fputc('\n', f) == EOF || fflush(f) != 0;
  cJSON_free(t);
  /* on disk before the next case is trusted to it: survives SIGKILL and a
   * crash of the machine */
  if (!bad && fsync(fileno(f)) != 0 && errno != EINVAL) bad = 1;
  if (bad)
    return coning_errf(err, CONING_EIO, "sweep: writing the journal: %s",
                       strerror(errno));
  return CONING_OK;
}

static int case_done(void *vctx, size_t k, int status,
                     const coning_err *case_err, coning_err *err)
{
  sweep_ctx *x = vctx;
  (void)status;
  (void)case_err;
  if (!x->journal || !x->rec[k]) return CONING_OK;
  return journal_line(x->journal, x->rec[k], err);
}

/* ---- the journal ----------------------------------------------------------
 */

/* Read one journal: records into x->rec (first one wins). *good_end gets the
 * byte offset after the last complete line, so that a torn line left by a
 * kill can be cut off before appending. */
static int journal_read(sweep_ctx *x, const char *path, const char *hash,
                        long *good_end, coning_err *err)
{
  FILE *f = fopen(path, "rb");
  *good_end = 0;
  if (!f) return CONING_OK;
  size_t len = 0, cap = 1 << 16;
  char *buf = malloc(cap);
  for (;;) {
    if (!buf) {
      fclose(f);
      return coning_errf(err, CONING_ENOMEM, "sweep: out of memory");
    }
    len += fread(buf + len, 1, cap - len, f);
    if (len < cap) break;
    char *nb = realloc(buf, cap *= 2);
    if (!nb) free(buf);
    buf = nb;
  }
  const int bad = ferror(f);
  fclose(f);
  size_t end = 0;
  int rc = bad ? coning_errf(err, CONING_EIO, "%s: read error", path)
               : coning_sweep_journal_parse(buf, len, path, hash, x->n, x->rec,
                                            &end, err);
  free(buf);
  *good_end = (long)end;
  return rc;
}

static int is_journal_name(const char *name)
{
  size_t n = strlen(name);
  return strncmp(name, "sweep_journal", 13) == 0 && n >= 19 &&
         strcmp(name + n - 6, ".jsonl") == 0;
}

/* The journal of rank r (of this shard, under --shard). */
static void journal_name(const sweep_ctx *x, int r, char *name, size_t len)
{
  if (x->nshards)
    snprintf(name, len, "sweep_journal.shard%dof%d.jsonl", x->shard,
             x->nshards);
  else if (x->size > 1)
    snprintf(name, len, "sweep_journal.%d.jsonl", r);
  else
    snprintf(name, len, "%s", CONING_SWEEP_JOURNAL);
}

static int journal_open(sweep_ctx *x, unsigned long long hash, coning_err *err)
{
  coning_outdir *o = x->job->out;
  int rc = coning_outdir_ensure(o, err);
  if (rc) return rc;
  char name[64];
  journal_name(x, x->rank, name, sizeof name);
  coning_outdir_file(o, name, x->journal_path, sizeof x->journal_path);
  char hs[32];
  snprintf(hs, sizeof hs, "%016llx", hash);
  long own_end = 0;

  if (x->job->resume) {
    /* every journal in the directory (other rank counts included); read
     * only: a refused resume changes nothing */
    DIR *dir = opendir(coning_outdir_path(o));
    struct dirent *de;
    while (dir && (de = readdir(dir))) {
      if (!is_journal_name(de->d_name)) continue;
      char p[4096];
      long end;
      coning_outdir_file(o, de->d_name, p, sizeof p);
      rc = journal_read(x, p, hs, &end, err);
      if (rc) break;
      if (strcmp(de->d_name, name) == 0) own_end = end;
    }
    if (dir) closedir(dir);
  }
  if (x->size > 1) { /* every rank has read (or failed) before any change */
    const int all = x->ranks->max(x->ranks->ctx, rc);
    if (all && !rc)
      rc = coning_errf(err, all, "sweep: another rank refused the journal");
  }
  if (rc) return rc;
  if (x->rank == 0) {
    /* the journals are the run's own files in place (coning_outdir_direct:
     * set aside, restored if the run is abandoned). Fresh: the stale ones
     * of any rank count go (a later --resume would read them); resumed:
     * all are kept */
    DIR *dir = opendir(coning_outdir_path(o));
    struct dirent *de;
    char p[4096];
    while (!rc && dir && (de = readdir(dir))) {
      if (!is_journal_name(de->d_name)) continue;
      char nm[256];
      snprintf(nm, sizeof nm, "%s", de->d_name);
      rc = x->job->resume ? coning_outdir_direct(o, nm, 1, p, sizeof p, err)
                          : coning_outdir_remove(o, nm, err);
    }
    if (dir) closedir(dir);
    for (int r = 0; !rc && r < x->size; r++) {
      char nm[64];
      journal_name(x, r, nm, sizeof nm);
      rc = coning_outdir_direct(o, nm, x->job->resume, p, sizeof p, err);
    }
  }
  if (x->size > 1) { /* all set aside before any rank writes */
    const int all = x->ranks->max(x->ranks->ctx, rc);
    if (all && !rc) rc = coning_errf(err, all, "sweep: rank 0 failed");
  }
  if (rc) return rc;
  if (x->job->resume && own_end > 0) {
    /* keep the good lines, cut a torn one, append */
    if (truncate(x->journal_path, own_end) != 0)
      return coning_errf(err, CONING_EIO, "%s: cannot truncate: %s",
                         x->journal_path, strerror(errno));
    x->journal = fopen(x->journal_path, "ab");
  } else {
    x->journal = fopen(x->journal_path, "wb");
    if (x->journal) {
      cJSON *h = coning_sweep_journal_header(hash, x->n);
      if (h && x->nshards) { /* `coning merge` checks the shards' set */
        cJSON_AddNumberToObject(h, "shard", x->shard);
        cJSON_AddNumberToObject(h, "nshards", x->nshards);
      }
      rc = h ? journal_line(x->journal, h, err)
             : coning_errf(err, CONING_ENOMEM, "sweep: out of memory");
      cJSON_Delete(h);
      if (rc) return rc;
    }
  }
  if (!x->journal)
    return coning_errf(err, CONING_EIO, "%s: cannot open the journal: %s",
                       x->journal_path, strerror(errno));
  return CONING_OK;
}

/* ---- coning merge: the shards' journals ---------------------------------
 * Every journal in every shard directory is read (read only), after its
 * header has been checked against this deck's sweep: a shard of another
 * deck, or of another split, is refused by name before anything is
 * written. Then every case must have its record. */

static char *slurp(const char *path, size_t *len)
{
  FILE *f = fopen(path, "rb");
  if (!f) return NULL;
  size_t cap = 1 << 16, n = 0;
  char *b = malloc(cap);
  while (b) {
    n += fread(b + n, 1, cap - n, f);
    if (n < cap) break;
    char *nb = realloc(b, cap *= 2);
    if (!nb) free(b);
    b = nb;
  }
  fclose(f);
  *len = n;
  return b;
}

static int merge_read(sweep_ctx *x, const char *hash, coning_err *err)
{
  const coning_job *job = x->job;
  int nshards = 0;
  unsigned char *seen = NULL; /* shard indices found */
  int rc = CONING_OK;
  for (size_t d = 0; !rc && d < job->nmerge; d++) {
    DIR *dir = opendir(job->merge[d]);
    if (!dir) {
      rc = coning_errf(err, CONING_EINPUT,
                       "merge: %s: cannot read the shard directory: %s",
                       job->merge[d], strerror(errno));
      break;
    }
    struct dirent *de;
    int found = 0;
    while (!rc && (de = readdir(dir))) {
      if (!is_journal_name(de->d_name)) continue;
      char p[4096];
      snprintf(p, sizeof p, "%s/%s", job->merge[d], de->d_name);
      size_t len = 0;
      char *text = slurp(p, &len);
      if (!text) {
        rc = coning_errf(err, CONING_EIO, "merge: %s: cannot read", p);
        break;
      }
      const char *nl = memchr(text, '\n', len);
      cJSON *h = nl ? cJSON_ParseWithLength(text, (size_t)(nl - text)) : NULL;
      const cJSON *hh = cJSON_GetObjectItemCaseSensitive(h, "hash");
      const cJSON *hs = cJSON_GetObjectItemCaseSensitive(h, "shard");
      const cJSON *hn = cJSON_GetObjectItemCaseSensitive(h, "nshards");
      if (!cJSON_IsString(hh))
        rc = coning_errf(err, CONING_EINPUT,
                         "merge: %s: not a sweep journal (no header line)", p);
      else if (strcmp(hh->valuestring, hash))
        rc = coning_errf(err, CONING_EINPUT,
                         "merge: %s was written by the sweep of another deck "
                         "(or other cases: hash %.40s, this deck's %s): "
                         "shards of different decks cannot be merged",
                         p, hh->valuestring, hash);
      else if (!cJSON_IsNumber(hs) || !cJSON_IsNumber(hn) ||
               hn->valuedouble < 1 || hs->valuedouble < 0 ||
               hs->valuedouble >= hn->valuedouble)
        rc = coning_errf(err, CONING_EINPUT,
                         "merge: %s is not the journal of a --shard run", p);
      else if (nshards && (int)hn->valuedouble != nshards)
        rc = coning_errf(err, CONING_EINPUT,
                         "merge: %s is a shard of a split into %d, the "
                         "others of a split into %d: merge shards of one "
                         "split",
                         p, (int)hn->valuedouble, nshards);
      if (!rc && !nshards) {
        nshards = (int)hn->valuedouble;
        if (!(seen = calloc((size_t)nshards, 1)))
          rc = coning_errf(err, CONING_ENOMEM, "merge: out of memory");
      }
      if (!rc) seen[(int)hs->valuedouble] = 1;
      cJSON_Delete(h);
      size_t end = 0;
      if (!rc)
        rc = coning_sweep_journal_parse(text, len, p, hash, x->n, x->rec, &end,
                                        err);
      free(text);
      found++;
    }
    closedir(dir);
    if (!rc && !found)
      rc = coning_errf(err, CONING_EINPUT,
                       "merge: %s holds no sweep journal (the --out of a "
                       "`coning run DECK --shard I/N`?)",
                       job->merge[d]);
  }
  for (size_t k = 0; !rc && k < x->n; k++) {
    if (x->rec[k]) continue;
    const int sh = nshards ? (int)(k % (size_t)nshards) : 0;
    if (seen && !seen[sh])
      rc = coning_errf(err, CONING_EINPUT,
                       "merge: case %zu has no record: shard %d of %d is not "
                       "among the directories given (give the output "
                       "directory of every shard 0..%d)",
                       k, sh, nshards, nshards - 1);
    else
      rc = coning_errf(err, CONING_EINPUT,
                       "merge: case %zu has no record: its shard %d of %d "
                       "did not finish it (finish that shard with --resume)",
                       k, sh, nshards);
  }
  free(seen);
  return rc;
}

/* ---- gathering the ranks' records ---------------------------------------
 */

static int gather_records(sweep_ctx *x, coning_err *err)
{
  /* each rank's freshly computed records, one JSON line each */
  size_t len = 0, cap = 0;
  char *buf = NULL;
  for (size_t k = 0; k < x->n; k++) {
    if (!x->fresh[k] || !x->rec[k]) continue;
    char *t = coning_sweep_journal_text(x->rec[k]); /* exact numbers */
    size_t m = t ? strlen(t) : 0;
    if (!t || len + m + 2 > cap) {
      cap = 2 * (len + m + 2);
      char *nb = t ? realloc(buf, cap) : NULL;
      if (!nb) {
        cJSON_free(t);
        free(buf);
        return coning_errf(err, CONING_ENOMEM, "sweep: out of memory");
      }
      buf = nb;
    }
    memcpy(buf + len, t, m);
    buf[len + m] = '\n';
    len += m + 1;
    cJSON_free(t);
  }
  if (len > 0x7fffffff) {
    free(buf);
    return coning_errf(err, CONING_EINTERNAL,
                       "sweep: rank %d has over 2 GB of results to gather",
                       x->rank);
  }
  char *all = NULL;
  size_t total = 0;
  int rc = x->ranks->gather(x->ranks->ctx, buf ? buf : "", len, &all, &total);
  free(buf);
  if (rc)
    return coning_errf(err, rc, "sweep: gathering the ranks' records failed");
  if (x->rank == 0 && all) {
    for (char *p = all, *e; p && *p; p = e ? e + 1 : NULL) {
      e = strchr(p, '\n');
      cJSON *o = cJSON_ParseWithLength(p, e ? (size_t)(e - p) : strlen(p));
      const cJSON *kc = o ? cJSON_GetObjectItemCaseSensitive(o, "case") : NULL;
      if (coning_sweep_record_problem(o, x->n)) {
        cJSON_Delete(o);
        rc = coning_errf(err, CONING_EINTERNAL,
                         "sweep: a gathered record is malformed");
        break;
      }
      size_t k = (size_t)kc->valuedouble;
      if (!x->rec[k])
        x->rec[k] = o;
      else
        cJSON_Delete(o);
    }
  }
  free(all);
  return x->ranks->bcast(x->ranks->ctx, rc);
}

/* ---- results.csv ------------------------------------------------------------
 */

typedef struct {
  char *name, *unit;
  int text;
} column;

static void csv_text(FILE *f, const char *s)
{
  if (strpbrk(s, ",\"\n\r") == NULL) {
    fputs(s, f);
    return;
  }
  fputc('"', f);
  for (; *s; s++) {
    if (*s == '"') fputc('"', f);
    fputc(*s == '\n' || *s == '\r' ? ' ' : *s, f);
  }
  fputc('"', f);
}

/* exact: results.csv of a resumed or MPI sweep is then byte-identical to
 * an uninterrupted run's only if every journaled bit came back */
static void csv_num(FILE *f, double v)
{
  char b[40];
  if (isfinite(v))
    fputs(coning_format_exact(v, b, sizeof b), f);
  else
    fputs("nan", f);
}

static int add_column(column **cols, size_t *n, const char *name,
                      const char *unit, int text)
{
  for (size_t i = 0; i < *n; i++)
    if (strcmp((*cols)[i].name, name) == 0) return CONING_OK;
  column *nc = realloc(*cols, (*n + 1) * sizeof *nc);
  if (!nc) return CONING_ENOMEM;
  *cols = nc;
  nc[*n].name = strdup(name);
  nc[*n].unit = strdup(unit ? unit : "");
  nc[*n].text = text;
  if (!nc[*n].name || !nc[*n].unit) return CONING_ENOMEM;
  (*n)++;
  return CONING_OK;
}

/* Result columns: the deck's `results:` list, else the union of names over
 * the records in case order (deterministic whatever ran where). */
static int collect_columns(const sweep_ctx *x, column **cols, size_t *ncols)
{
  const char *const *want = coning_sweep_plan_results(x->plan);
  for (size_t k = 0; k < x->n; k++) {
    const cJSON *r = x->rec[k];
    if (!r) continue;
    const cJSON *a = cJSON_GetObjectItemCaseSensitive(r, "r"),
                *t = cJSON_GetObjectItemCaseSensitive(r, "t"), *row;
    cJSON_ArrayForEach(row, a)
    {
      const char *nm = cJSON_GetArrayItem(row, 0)->valuestring;
      const char *un = cJSON_GetArrayItem(row, 1)->valuestring;
      if (add_column(cols, ncols, nm, un, 0)) return CONING_ENOMEM;
    }
    cJSON_ArrayForEach(row, t)
    {
      if (add_column(cols, ncols, cJSON_GetArrayItem(row, 0)->valuestring, "",
                     1))
        return CONING_ENOMEM;
    }
  }
  if (want) {
    /* keep only (and order by) the requested names */
    size_t m = 0;
    for (; want[m]; m++) {
    }
    column *sel = calloc(m ? m : 1, sizeof *sel);
    if (!sel) return CONING_ENOMEM;
    for (size_t j = 0; j < m; j++) {
      sel[j].name = strdup(want[j]);
      sel[j].unit = strdup("");
      for (size_t i = 0; i < *ncols; i++)
        if (strcmp((*cols)[i].name, want[j]) == 0) {
          free(sel[j].unit);
          sel[j].unit = strdup((*cols)[i].unit);
          sel[j].text = (*cols)[i].text;
        }
    }
    for (size_t i = 0; i < *ncols; i++) {
      free((*cols)[i].name);
      free((*cols)[i].unit);
    }
    free(*cols);
    *cols = sel;
    *ncols = m;
  }
  return CONING_OK;
}

static const cJSON *find_result(const cJSON *rec, const char *arr,
                                const char *name)
{
  const cJSON *row;
  cJSON_ArrayForEach(row, cJSON_GetObjectItemCaseSensitive(rec, arr))
  {
    const cJSON *nm = cJSON_GetArrayItem(row, 0);
    if (cJSON_IsString(nm) && strcmp(nm->valuestring, name) == 0) return row;
  }
  return NULL;
}

static double record_value(const cJSON *rec, const char *name)
{
  const cJSON *row = find_result(rec, "r", name);
  const cJSON *v = row ? cJSON_GetArrayItem(row, 2) : NULL;
  return cJSON_IsNumber(v) ? v->valuedouble : NAN;
}

static void write_table(FILE *f, const sweep_ctx *x, const column *cols,
                        size_t ncols)
{
  char lab[512], buf[512];
  fputs("case", f);
  size_t np = coning_sweep_plan_npaths(x->plan);
  for (size_t i = 0; i < np; i++) {
    fputc(',', f);
    csv_text(f, coning_csv_label(coning_sweep_plan_path(x->plan, i),
                                 coning_sweep_plan_unit(x->plan, i), lab,
                                 sizeof lab));
  }
  fputs(",status", f);
  for (size_t j = 0; j < ncols; j++) {
    fputc(',', f);
    csv_text(f, coning_csv_label(cols[j].name, cols[j].unit, lab, sizeof lab));
  }
  fputs(",error\n", f);
  for (size_t k = 0; k < x->n; k++) {
    const cJSON *r = x->rec[k];
    fprintf(f, "%zu", k);
    for (size_t i = 0; i < np; i++) {
      double v;
      coning_sweep_plan_value(x->plan, k, i, buf, sizeof buf, &v);
      fputc(',', f);
      if (coning_sweep_plan_numeric(x->plan, i))
        csv_num(f, v);
      else
        csv_text(f, buf);
    }
    const cJSON *ok = r ? cJSON_GetObjectItemCaseSensitive(r, "ok") : NULL;
    int good = cJSON_IsTrue(ok);
    fputs(!r ? ",missing" : good ? ",ok" : ",failed", f);
    for (size_t j = 0; j < ncols; j++) {
      fputc(',', f);
      if (!good) {
        fputs(cols[j].text ? "" : "nan", f);
      } else if (cols[j].text) {
        const cJSON *row = find_result(r, "t", cols[j].name);
        const cJSON *t = row ? cJSON_GetArrayItem(row, 1) : NULL;
        if (cJSON_IsString(t)) csv_text(f, t->valuestring);
      } else {
        csv_num(f, record_value(r, cols[j].name));
      }
    }
    fputc(',', f);
    if (r && !good) {
      const cJSON *c = cJSON_GetObjectItemCaseSensitive(r, "code");
      const cJSON *e = cJSON_GetObjectItemCaseSensitive(r, "error");
      snprintf(buf, sizeof buf, "%s: %s",
               cJSON_IsString(c) ? c->valuestring : "error",
               cJSON_IsString(e) ? e->valuestring : "");
      csv_text(f, buf);
    }
    fputc('\n', f);
  }
}

static int write_results(sweep_ctx *x, column *cols, size_t ncols,
                         coning_err *err)
{
  coning_outfile *of = NULL;
  int rc = coning_outfile_open(x->job->out, CONING_SWEEP_RESULTS, &of, err);
  if (rc) return rc;
  FILE *f = coning_outfile_stream(of);
  write_table(f, x, cols, ncols);
  if (ferror(f)) {
    coning_outfile_discard(of);
    return coning_errf(err, CONING_EIO, "sweep: writing %s failed",
                       CONING_SWEEP_RESULTS);
  }
  return coning_outfile_commit(of, err);
}

/* results.csv.columns.json and, with --netcdf, results.nc (issue 14). */
static int describe_results(sweep_ctx *x, column *cols, size_t ncols,
                            coning_err *err)
{
  coning_outdir *o = x->job->out;
  const size_t np = coning_sweep_plan_npaths(x->plan), n = np + ncols + 3;
  coning_column *c = calloc(n, sizeof *c);
  char(*lab)[512] = calloc(n, sizeof *lab),
  (*doc)[512] = calloc(n, sizeof *doc);
  const char **nm = calloc(ncols + 1, sizeof *nm),
             **un = calloc(ncols + 1, sizeof *un);
  int *tx = calloc(ncols + 1, sizeof *tx);
  int rc = CONING_OK;
  if (!c || !lab || !doc || !nm || !un || !tx) {
    rc = coning_errf(err, CONING_ENOMEM, "sweep: out of memory");
    goto out;
  }
  size_t m = 0;
  c[m++] = (coning_column){"case", "case", "1",
                           "case number k (docs/sweep.md: product point k / "
                           "samples, sample k % samples)",
                           0};
  for (size_t i = 0; i < np; i++, m++) {
    const char *p = coning_sweep_plan_path(x->plan, i);
    const char *u = coning_sweep_plan_unit(x->plan, i);
    const int num = coning_sweep_plan_numeric(x->plan, i);
    coning_csv_label(p, u, lab[m], sizeof lab[m]);
    snprintf(doc[m], sizeof doc[m], "swept deck value %s%s", p,
             num ? "" : " (the text set into the case deck)");
    c[m] = (coning_column){lab[m], p, u, doc[m], !num};
  }
  c[m++] = (coning_column){"status", "status", "",
                           "ok, or failed (the error is in column error)", 1};
  const char *an = coning_sweep_plan_analysis(x->plan);
  for (size_t j = 0; j < ncols; j++, m++) {
    coning_csv_label(cols[j].name, cols[j].unit, lab[m], sizeof lab[m]);
    snprintf(doc[m], sizeof doc[m],
             "result %s of the case's %s analysis (results.%s of its "
             "summary.json; `coning analyses`)",
             cols[j].name, an, cols[j].name);
    c[m] = (coning_column){lab[m], cols[j].name, cols[j].unit, doc[m],
                           cols[j].text};
    nm[j] = cols[j].name, un[j] = cols[j].unit, tx[j] = cols[j].text;
  }
  c[m++] = (coning_column){"error", "error", "",
                           "a failed case's error: code: message", 1};
  if (coning_outdir_formats(o) & CONING_OUT_COLUMNS)
    rc = coning_columns_write(o, CONING_SWEEP_RESULTS, c, m, x->n, err);
  if (!rc && (coning_outdir_formats(o) & CONING_OUT_NETCDF))
    rc =
        coning_sweep_nc_write(o, x->plan, x->n, x->rec, ncols, nm, un, tx, err);
out:
  free(c), free(lab), free(doc), free(nm), free(un), free(tx);
  return rc;
}

static void free_columns(column *cols, size_t ncols)
{
  for (size_t j = 0; j < ncols; j++) {
    free(cols[j].name);
    free(cols[j].unit);
  }
  free(cols);
}

/* ---- cases run by the caller (coning/sweep.h) ---------------------------- */

int coning_sweep_case_record(const coning_sweep_plan *p,
                             const coning_deck *tmpl, const coning_units *u,
                             size_t k, coning_timeseries *series, int *status,
                             char **record, coning_err *err)
{
  coning_deck *cd = NULL;
  coning_summary *s = NULL;
  coning_err ce;
  coning_err_clear(&ce);
  *record = NULL;
  int rc = coning_sweep_case_deck(p, tmpl, k, &cd, &ce);
  if (rc == CONING_OK) {
    if (!(s = coning_summary_alloc()))
      rc = coning_errf(&ce, CONING_ENOMEM, "sweep: out of memory");
    else
      rc = run_deck(cd, u, s, series, &ce);
  }
  if (status) *status = rc;
  cJSON *r = make_record(k, rc, &ce, s, coning_sweep_plan_results(p));
  coning_summary_free(s);
  coning_deck_free(cd);
  char *t = r ? coning_sweep_journal_text(r) : NULL;
  cJSON_Delete(r);
  if (t) *record = strdup(t);
  cJSON_free(t);
  if (!*record) return coning_errf(err, CONING_ENOMEM, "sweep: out of memory");
  return CONING_OK;
}

int coning_sweep_results_csv(const coning_sweep_plan *p,
                             const char *const *records, size_t n, char **csv,
                             coning_err *err)
{
  sweep_ctx x;
  memset(&x, 0, sizeof x);
  *csv = NULL;
  x.plan = (coning_sweep_plan *)p; /* read only here */
  x.n = n;
  if (n != coning_sweep_plan_ncases(p))
    return coning_errf(err, CONING_EINPUT,
                       "sweep: %zu records for a plan of %zu cases", n,
                       coning_sweep_plan_ncases(p));
  if (!(x.rec = calloc(n ? n : 1, sizeof *x.rec)))
    return coning_errf(err, CONING_ENOMEM, "sweep: out of memory");
  int rc = CONING_OK;
  for (size_t k = 0; k < n && !rc; k++) {
    if (!records[k]) continue;
    x.rec[k] = cJSON_Parse(records[k]);
    const char *why = coning_sweep_record_problem(x.rec[k], n);
    const cJSON *kc =
        x.rec[k] ? cJSON_GetObjectItemCaseSensitive(x.rec[k], "case") : NULL;
    if (!why && (size_t)kc->valuedouble != k) why = "not the case of its slot";
    if (why)
      rc = coning_errf(err, CONING_EINPUT, "sweep: record %zu: %s", k, why);
  }
  column *cols = NULL;
  size_t ncols = 0;
  char *text = NULL;
  size_t len = 0;
  if (!rc && collect_columns(&x, &cols, &ncols))
    rc = coning_errf(err, CONING_ENOMEM, "sweep: out of memory");
  if (!rc) {
    FILE *f = open_memstream(&text, &len);
    if (!f) {
      rc = coning_errf(err, CONING_ENOMEM, "sweep: out of memory");
    } else {
      write_table(f, &x, cols, ncols);
      if (fclose(f) != 0 || !text)
        rc = coning_errf(err, CONING_ENOMEM, "sweep: out of memory");
    }
  }
  free_columns(cols, ncols);
  for (size_t k = 0; k < n; k++)
    cJSON_Delete(x.rec[k]);
  free(x.rec);
  if (rc) {
    free(text);
    return rc;
  }
  *csv = text;
  return CONING_OK;
}

/* One numeric axis and no Monte Carlo: plot the first results against it. */
static int plot_results(sweep_ctx *x, column *cols, size_t ncols,
                        coning_err *err)
{
  if (coning_sweep_plan_npaths(x->plan) != 1 ||
      !coning_sweep_plan_numeric(x->plan, 0) || x->n < 2)
    return CONING_OK;
  double *xs = malloc(x->n * sizeof *xs);
  double *ys = malloc(x->n * CONING_PLOT_MAX_PANELS * sizeof *ys);
  char(*ylab)[160] = calloc(CONING_PLOT_MAX_PANELS, sizeof *ylab);
  if (!xs || !ys || !ylab) {
    free(xs);
    free(ys);
    free(ylab);
    return coning_errf(err, CONING_ENOMEM, "sweep: out of memory");
  }
  char buf[256], xlab[300];
  double lo = INFINITY, hi = -INFINITY;
  for (size_t k = 0; k < x->n; k++) {
    coning_sweep_plan_value(x->plan, k, 0, buf, sizeof buf, &xs[k]);
    if (xs[k] < lo) lo = xs[k];
    if (xs[k] > hi) hi = xs[k];
  }
  const char *xu = coning_sweep_plan_unit(x->plan, 0);
  snprintf(xlab, sizeof xlab, "%s%s%s%s", coning_sweep_plan_path(x->plan, 0),
           xu[0] ? " (" : "", xu, xu[0] ? ")" : "");
  coning_figure fig;
  memset(&fig, 0, sizeof fig);
  fig.title = "sweep results";
  for (size_t j = 0; j < ncols && fig.npanels < 4; j++) {
    if (cols[j].text) continue;
    double *y = ys + fig.npanels * x->n;
    size_t good = 0;
    for (size_t k = 0; k < x->n; k++) {
      y[k] = x->rec[k] ? record_value(x->rec[k], cols[j].name) : NAN;
      if (isfinite(y[k])) good++;
    }
    if (good < 2) continue;
    coning_panel *pn = &fig.panel[fig.npanels];
    /* the result's name as the panel title and only its unit on the y
     * axis: a long rotated label runs into PLplot's "(x10^n)" mark */
    snprintf(ylab[fig.npanels], sizeof ylab[0], "%s",
             cols[j].unit[0] ? cols[j].unit : "value");
    pn->title = cols[j].name;
    pn->xlabel = xlab;
    pn->ylabel = ylab[fig.npanels];
    /* log axis only over about two decades: PLplot labels log axes at
     * decades only, so a log grid over a factor 16 reads better linear */
    pn->logx = lo > 0 && hi / lo > 50;
    pn->series[0] = (coning_series){xs, y, x->n, NULL, 0};
    pn->series[1] = (coning_series){xs, y, x->n, NULL, 1};
    pn->nseries = 2;
    fig.npanels++;
  }
  /* 360 px a row (core default 300): room for each panel's title under the
   * x label of the panel above (4 panels are 2 x 2, fewer one column) */
  const size_t rows = fig.npanels > 3 ? 2 : fig.npanels;
  fig.height = (int)(360 * rows + 40);
  int rc = fig.npanels ? coning_plot_write(&fig, x->job->out, "sweep", err)
                       : CONING_OK;
  free(xs);
  free(ys);
  free(ylab);
  return rc;
}

/* ---- the analysis ----------------------------------------------------------
 */

static void progress_fwd(void *vctx, double frac, const char *what)
{
  coning_job *job = vctx;
  if (job->progress) job->progress(job->progress_ctx, frac, what);
}

static int check(const coning_case *c, coning_err *err)
{
  coning_sweep_plan *p = NULL;
  coning_deck *t = NULL;
  int rc = coning_sweep_plan_parse(&p, c->deck, c->units, err);
  if (!rc) rc = coning_sweep_template(p, c->deck, "sweep case", &t, NULL, err);
  coning_deck_free(t);
  coning_sweep_plan_free(p);
  return rc;
}

static int write_text(coning_outdir *o, const char *name, const char *text,
                      coning_err *err)
{
  coning_outfile *f = NULL;
  int rc = coning_outfile_open(o, name, &f, err);
  if (rc) return rc;
  if (fputs(text, coning_outfile_stream(f)) < 0) {
    coning_outfile_discard(f);
    return coning_errf(err, CONING_EIO, "sweep: writing %s failed", name);
  }
  return coning_outfile_commit(f, err);
}

static int run(coning_job *job, coning_err *err)
{
  sweep_ctx x;
  memset(&x, 0, sizeof x);
  x.job = job;
  x.deck = job->c->deck;
  x.size = 1;
  if (job->ranks && job->ranks->size > 1) {
    x.ranks = job->ranks;
    x.rank = job->ranks->rank;
    x.size = job->ranks->size;
  } else {
    /* started by mpirun (OpenMPI, or a PMI launcher) without ranks (coning
     * built without MPI, or a library caller): every rank would run the
     * whole sweep into the same DIR and interleave one journal. Refuse
     * before anything is written. */
    const char *ws = getenv("OMPI_COMM_WORLD_SIZE");
    if (!ws) ws = getenv("PMI_SIZE");
    if (job->out && ws && atoi(ws) > 1)
      return coning_errf(err, CONING_EINPUT,
                         "sweep: started by mpirun with %d ranks, but coning "
                         "was built without MPI (-DCONING_WITH_MPI=OFF): "
                         "each rank would run every case into the same "
                         "directory; rebuild with -DCONING_WITH_MPI=ON or run "
                         "without mpirun",
                         atoi(ws));
  }
  const double t0 = omp_get_wtime();
  int rc = coning_sweep_plan_parse(&x.plan, x.deck, job->c->units, err);
  if (rc) return rc;
  /* named relative to the output directory, so that results.csv does not
   * depend on where it was written (MPI and resumed runs compare equal) */
  char tname[4096], *ttext = NULL;
  if (job->out)
    snprintf(tname, sizeof tname, "sweep_case.yaml");
  else
    snprintf(tname, sizeof tname, "%s (sweep case)", coning_deck_file(x.deck));
  if ((rc = coning_sweep_template(x.plan, x.deck, tname, &x.tmpl, &ttext,
                                  err))) {
    coning_sweep_plan_free(x.plan);
    return rc;
  }
  if (job->out && x.rank == 0)
    rc = write_text(job->out, "sweep_case.yaml", ttext, err);
  free(ttext);
  if (rc) {
    coning_deck_free(x.tmpl);
    coning_sweep_plan_free(x.plan);
    return rc;
  }
  x.n = coning_sweep_plan_ncases(x.plan);
  x.rec = calloc(x.n, sizeof *x.rec);
  x.skip = calloc(x.n, 1);
  x.fresh = calloc(x.n, 1);
  column *cols = NULL;
  size_t ncols = 0;
  if (!x.rec || !x.skip || !x.fresh) {
    rc = coning_errf(err, CONING_ENOMEM, "sweep: out of memory");
    goto done;
  }
  if (job->resume && !job->out) {
    rc = coning_errf(err, CONING_EINPUT,
                     "sweep: --resume needs the output directory of the "
                     "killed sweep (--out DIR)");
    goto done;
  }
  unsigned long long hash = coning_sweep_plan_hash(x.plan, x.deck);
  x.shard = job->shard, x.nshards = job->nshards;
  if (x.nshards &&
      (x.nshards < 1 || x.shard < 0 || x.shard >= x.nshards || x.size > 1)) {
    rc = coning_errf(err, CONING_EINPUT,
                     x.size > 1 ? "sweep: --shard and MPI ranks split the "
                                  "cases twice: use one of them"
                                : "sweep: --shard %d/%d: expected a shard "
                                  "index from 0 to %d",
                     x.shard, x.nshards, x.nshards - 1);
    goto done;
  }
  if (job->nmerge && (x.nshards || job->resume || !job->out)) {
    rc = coning_errf(err, CONING_EINPUT,
                     "sweep: merge takes the shards' directories and an "
                     "output directory, without --shard or --resume");
    goto done;
  }
  if (job->nmerge) {
    char hs[32];
    snprintf(hs, sizeof hs, "%016llx", hash);
    if ((rc = merge_read(&x, hs, err))) goto done;
  }
  if (job->out && (rc = journal_open(&x, hash, err))) goto done;
  /* merged: DIR's journal holds every case, as a single run's would (a
   * later --resume of DIR finds the sweep complete) */
  for (size_t k = 0; job->nmerge && k < x.n && !rc; k++)
    rc = journal_line(x.journal, x.rec[k], err);
  if (rc) goto done;

  size_t nresumed = 0;
  for (size_t k = 0; k < x.n; k++) {
    if (x.rec[k]) nresumed++;
    /* another rank's case, or already journaled */
    x.skip[k] = x.rec[k] != NULL || (int)(k % (size_t)x.size) != x.rank ||
                (x.nshards && (int)(k % (size_t)x.nshards) != x.shard);
  }
  int nt = coning_sweep_threads(
      job->nthreads > 0 ? job->nthreads : coning_sweep_plan_threads(x.plan));
  coning_sweep_opts o;
  memset(&o, 0, sizeof o);
  o.nthreads = nt;
  o.skip = x.skip;
  o.done = case_done;
  o.progress = x.rank == 0 && job->progress ? progress_fwd : NULL;
  o.progress_ctx = job;
  o.label = "sweep";
  o.cancel = job->cancel;
  rc = coning_sweep_map(x.n, run_case, &x, &o, NULL, err);
  if (x.journal) {
    fclose(x.journal);
    x.journal = NULL;
  }
  if (x.size > 1) {
    const int all = x.ranks->max(x.ranks->ctx, rc);
    if (all && !rc)
      rc = coning_errf(err, CONING_EIO, "sweep: another rank failed");
    if (rc) goto done;
    if ((rc = gather_records(&x, err))) goto done;
  }
  if (rc == CONING_EINTR) { /* what finished is journaled: counts only */
    size_t nj = 0;
    for (size_t k = 0; k < x.n; k++)
      nj += x.rec[k] != NULL;
    coning_summary_result(job->summary, "ncases", (double)x.n, "1",
                          "cases in the sweep");
    coning_summary_result(job->summary, "njournaled", (double)nj, "1",
                          "cases finished and journaled (--resume computes "
                          "the others)");
    goto done;
  }
  if (rc) goto done;
  if (x.rank != 0) goto done; /* rank 0 writes the results */
  if (x.nshards) {
    /* a slice: its journal is its result (`coning merge` assembles them) */
    size_t mine = 0, nfail = 0;
    for (size_t k = (size_t)x.shard; k < x.n; k += (size_t)x.nshards) {
      mine++;
      if (x.rec[k] &&
          !cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(x.rec[k], "ok")))
        nfail++;
    }
    coning_summary *s = job->summary;
    coning_summary_result(s, "ncases", (double)x.n, "1", "cases in the sweep");
    coning_summary_result(s, "shard", x.shard, "1",
                          "this shard's index (--shard I/N: I)");
    coning_summary_result(s, "nshards", x.nshards, "1",
                          "shards the sweep is split into (N)");
    coning_summary_result(s, "nshard_cases", (double)mine, "1",
                          "cases of this shard (k mod N = I), journaled");
    coning_summary_result(s, "nfailed", (double)nfail, "1",
                          "cases of this shard that failed");
    coning_summary_result(s, "nresumed", (double)nresumed, "1",
                          "cases read back from the journal (--resume)");
    coning_summary_result(s, "threads", (double)nt, "1", "worker threads");
    goto done;
  }

  size_t nok = 0, nfail = 0, nmiss = 0;
  for (size_t k = 0; k < x.n; k++) {
    if (!x.rec[k])
      nmiss++;
    else if (cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(x.rec[k], "ok")))
      nok++;
    else
      nfail++;
  }
  if (collect_columns(&x, &cols, &ncols)) {
    rc = coning_errf(err, CONING_ENOMEM, "sweep: out of memory");
    goto done;
  }
  coning_summary *s = job->summary;
  coning_summary_result(s, "ncases", (double)x.n, "1", "cases in the sweep");
  coning_summary_result(s, "nok", (double)nok, "1", "cases that succeeded");
  coning_summary_result(s, "nfailed", (double)nfail, "1",
                        "cases that failed (their errors are in results.csv)");
  coning_summary_result(s, "nresumed", (double)nresumed, "1",
                        "cases read back from the journal (--resume)");
  coning_summary_result(s, "threads", (double)nt, "1", "worker threads");
  coning_summary_result(s, "ranks", (double)x.size, "1", "MPI ranks");
  coning_summary_result(s, "wall", omp_get_wtime() - t0, "s",
                        "wall time of the sweep");
  coning_summary_result_text(s, "case_analysis",
                             coning_sweep_plan_analysis(x.plan));
  if (nmiss)
    rc = coning_errf(err, CONING_EINTERNAL, "sweep: %zu cases have no record",
                     nmiss);
  /* not one case ran: a mistake common to all (a bad value outside the
   * swept paths), so fail with the first case's error */
  if (!rc && nok == 0 && x.n > 0) {
    const cJSON *c = cJSON_GetObjectItemCaseSensitive(x.rec[0], "code");
    const cJSON *e = cJSON_GetObjectItemCaseSensitive(x.rec[0], "error");
    int code = CONING_EINPUT;
    if (cJSON_IsString(c) &&
        strcmp(c->valuestring, coning_err_name(CONING_ENUMERIC)) == 0)
      code = CONING_ENUMERIC;
    rc = coning_errf(err, code, "sweep: all %zu cases failed; case 0: %s", x.n,
                     cJSON_IsString(e) ? e->valuestring : "?");
    if (job->out) write_results(&x, cols, ncols, NULL);
  }
  /* small sweeps: the table also in the summary (library callers, tests) */
  if (!rc && x.n <= 10000) {
    double *v = malloc(x.n * sizeof *v);
    char buf[512], lab[512];
    for (size_t i = 0; v && i < coning_sweep_plan_npaths(x.plan); i++) {
      if (!coning_sweep_plan_numeric(x.plan, i)) continue;
      for (size_t k = 0; k < x.n; k++)
        coning_sweep_plan_value(x.plan, k, i, buf, sizeof buf, &v[k]);
      coning_summary_result_array(s, coning_sweep_plan_path(x.plan, i), v, x.n,
                                  coning_sweep_plan_unit(x.plan, i));
    }
    for (size_t j = 0; v && j < ncols; j++) {
      if (cols[j].text) continue;
      for (size_t k = 0; k < x.n; k++)
        v[k] = record_value(x.rec[k], cols[j].name);
      snprintf(lab, sizeof lab, "case.%s", cols[j].name);
      coning_summary_result_array(s, lab, v, x.n, cols[j].unit);
    }
    free(v);
  }
  if (!rc && job->out) {
    rc = write_results(&x, cols, ncols, err);
    if (!rc) rc = describe_results(&x, cols, ncols, err);
    if (!rc) rc = plot_results(&x, cols, ncols, err);
  }
done:
  if (x.journal) fclose(x.journal);
  for (size_t j = 0; j < ncols; j++) {
    free(cols[j].name);
    free(cols[j].unit);
  }
  free(cols);
  if (x.rec)
    for (size_t k = 0; k < x.n; k++)
      cJSON_Delete(x.rec[k]);
  free(x.rec);
  free(x.skip);
  free(x.fresh);
  coning_sweep_plan_free(x.plan);
  coning_deck_free(x.tmpl);
  return rc;
}

const coning_analysis coning_analysis_sweep = {
    "sweep",
    "generic (issue 3)",
    "cases over deck paths (grid, list, cases, Monte Carlo) run in parallel "
    "into results.csv; --resume, MPI",
    NULL,
    0,
    0,
    NULL,
    check,
    run,
    "sweep",
};
