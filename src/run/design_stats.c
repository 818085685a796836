/* design_stats.c: the `statistics` analysis -- Monte Carlo statistics of
 * results over the sweep engine's draws. The deck's `sweep:` section is an
 * ordinary Monte Carlo sweep (random: distributions, samples: the most
 * cases, seed:; docs/sweep.md), its cases made and run by the sweep
 * engine (coning_sweep_case_deck, coning_sweep_run_deck, coning_sweep_map)
 * in batches; `statistics:` says what to estimate (coning/stats.h): mean,
 * sd and quantiles with confidence intervals, the probability of
 * exceeding a limit with a Wilson or Clopper-Pearson interval, and when to
 * stop (requested CI widths, checked after each batch). Case k draws the
 * same values as case k of the plain sweep, so a stopped run is the first
 * cases of the full one. Every case's drawn values are written beside its
 * results (DIR/cases.csv); the estimates to DIR/statistics.csv and the
 * summary; a histogram and an empirical CDF per result (stats_NAME.png).
 * With an output directory every finished case is a line of
 * DIR/statistics_journal.jsonl in the sweep journal's format (flushed and
 * fsync'ed, coning_sweep_journal_*): `--resume` reads it back, checks it
 * was written by this very deck (the plan hash) and runs only the missing
 * cases. Syntax: coning/design.h, docs/design.md. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cjson/cJSON.h>
#include <omp.h>

#include "coning/plot.h"
#include "coning/stats.h"
#include "design_impl.h"

#define MAXQ 16

typedef struct {
  char name[128];
  const coning_node *at;
  char unit[64];
  int known;
  int has_limit;
  char limit_text[128];
  const coning_node *limit_at;
  double limit; /* in the result's unit, once known */
  int limit_ok;
} sres;

typedef struct {
  size_t m; /* result */
  int stat; /* 0 mean, 1 sd, 2 exceed, 3 quantile */
  size_t q; /* quantile index */
  double width;
  const coning_node *at;
  char key[200];
} stoprule;

typedef struct {
  coning_ci mean, sd, q[MAXQ], p;
  size_t n, nexceed;
} sstat;

typedef struct {
  const coning_job *job;
  const coning_deck *deck;
  const coning_units *units;
  coning_sweep_plan *plan;
  coning_deck *tmpl;
  int threads;
  sres *r;
  size_t nr;
  double conf;
  double qp[MAXQ];
  size_t nq;
  int method;
  stoprule *stop;
  size_t nstop;
  size_t batch;
  /* per case */
  size_t n;
  double *y; /* n * nr */
  int *st;   /* status (-1: not run) */
  char (*emsg)[256];
  char (*unit)[64];    /* nr: unit reported by a case (first good one) */
  unsigned char *skip; /* n: journaled by an earlier run (--resume) */
  FILE *journal;
  size_t nresumed;
  /* MPI ranks (job->ranks; NULL, rank 0, size 1 alone): each runs the
   * cases k with k mod size == rank of every batch; rank 0 gathers the
   * batch, journals it, decides whether to stop and writes every file */
  const coning_ranks *ranks;
  int rank, size;
  unsigned char *mine; /* a batch's skip flags: another rank's or resumed */
} stats;

#define STATS_JOURNAL "statistics_journal.jsonl"

static const char *const keys[] = {"results", "confidence", "quantiles",
                                   "exceed",  "interval",   "stop",
                                   "batch",   NULL};

static int serr(const stats *S, coning_err *err, const coning_node *n,
                const char *key, const char *fmt, const char *a, const char *b)
{
  char at[600];
  if (!n) n = coning_deck_get(S->deck, "statistics");
  if (n) {
    coning_node_where(S->deck, n, at, sizeof at);
    coning_errf(err, CONING_EINPUT, "%s: %s: ", at, key);
    coning_err_set_where(err, coning_deck_file(S->deck), coning_node_line(n),
                         coning_node_col(n));
  } else {
    coning_errf(err, CONING_EINPUT, "%s: %s: ", coning_deck_file(S->deck), key);
  }
  size_t l = strlen(err->msg);
  snprintf(err->msg + l, sizeof err->msg - l, fmt, a ? a : "", b ? b : "");
  coning_err_set_key(err, key);
  return CONING_EINPUT;
}

static void stats_free(stats *S)
{
  coning_sweep_plan_free(S->plan);
  coning_deck_free(S->tmpl);
  free(S->r);
  free(S->stop);
  free(S->y);
  free(S->st);
  free(S->emsg);
  free(S->unit);
  free(S->skip);
  free(S->mine);
  if (S->journal) fclose(S->journal);
  memset(S, 0, sizeof *S);
}

static int find_result(const stats *S, const char *name)
{
  for (size_t m = 0; m < S->nr; m++)
    if (!strcmp(S->r[m].name, name)) return (int)m;
  return -1;
}

static int num(const stats *S, const coning_node *n, const char *key, double lo,
               double hi, double *v, coning_err *err)
{
  const char *t = coning_node_text(n);
  char *end = NULL;
  *v = t ? strtod(t, &end) : NAN;
  if (!t || end == t || *end || !(*v > lo && *v < hi)) {
    char r[100];
    snprintf(r, sizeof r, "(%g, %g)", lo, hi);
    return serr(S, err, n, key, "expected a number in %s%s", r, NULL);
  }
  return CONING_OK;
}

static int add_result(stats *S, const char *name, const coning_node *at,
                      coning_err *err)
{
  if (find_result(S, name) >= 0)
    return serr(S, err, at, "statistics.results", "%s given twice", name, NULL);
  sres *nr = realloc(S->r, (S->nr + 1) * sizeof *nr);
  if (!nr) return coning_errf(err, CONING_ENOMEM, "out of memory");
  S->r = nr;
  sres *r = &S->r[S->nr++];
  memset(r, 0, sizeof *r);
  snprintf(r->name, sizeof r->name, "%s", name);
  r->at = at;
  return CONING_OK;
}

static int parse(stats *S, const coning_case *c, const coning_job *job,
                 coning_err *err)
{
  memset(S, 0, sizeof *S);
  S->job = job, S->deck = c->deck, S->units = c->units;
  S->conf = 0.95, S->batch = 100, S->method = CONING_CI_WILSON;
  const coning_deck *d = c->deck;
  const coning_node *sec = coning_deck_get(d, "statistics"), *n;
  if (!sec || coning_node_kind_of(sec) != CONING_NODE_MAP)
    return coning_errf(err, CONING_EINPUT,
                       "%s: statistics: missing section (expected a map with "
                       "results:, quantiles:, exceed:, stop:; docs/design.md)",
                       coning_deck_file(d));
  for (const char *ax[] = {"grid", "list", "cases", NULL}, **a = ax; *a; a++) {
    char p[32];
    snprintf(p, sizeof p, "sweep.%s", *a);
    if ((n = coning_deck_get(d, p)))
      return serr(S, err, n, p,
                  "the statistics analysis takes a Monte Carlo sweep "
                  "(random: draws and samples:) only%s%s",
                  NULL, NULL);
  }
  int rc = coning_sweep_plan_parse(&S->plan, d, c->units, err);
  if (rc) return rc;
  if (!coning_deck_get(d, "sweep.random"))
    return serr(S, err, coning_deck_get(d, "sweep"), "sweep.random",
                "expected random: distributions to draw from%s%s", NULL, NULL);
  char name[600];
  snprintf(name, sizeof name, "%s (statistics case)", coning_deck_file(d));
  if ((rc = coning_sweep_template(S->plan, d, name, &S->tmpl, NULL, err)))
    return rc;
  S->threads = coning_sweep_plan_threads(S->plan);
  for (size_t i = 0; i < coning_node_size(sec); i++) {
    const char *k = coning_node_key(sec, i);
    int ok = 0;
    for (size_t j = 0; keys[j]; j++)
      ok |= !strcmp(k, keys[j]);
    if (!ok) {
      const char *near = coning_nearest(k, (const char **)keys);
      char key[300], hint[200] = "";
      snprintf(key, sizeof key, "statistics.%s", k);
      if (near) snprintf(hint, sizeof hint, " (did you mean \"%s\"?)", near);
      return serr(S, err, coning_node_keynode(sec, i), key, "unknown key%s%s",
                  hint, NULL);
    }
  }
  /* results: the section's list, else sweep.results */
  const coning_node *rs = coning_node_get(sec, "results");
  if (rs) {
    if (coning_node_kind_of(rs) != CONING_NODE_SEQ || !coning_node_size(rs))
      return serr(S, err, rs, "statistics.results",
                  "expected a list of result names%s%s", NULL, NULL);
    for (size_t i = 0; i < coning_node_size(rs); i++) {
      const coning_node *it = coning_node_item(rs, i);
      const char *t = coning_node_text(it);
      if (!t)
        return serr(S, err, it, "statistics.results",
                    "expected a result name%s%s", NULL, NULL);
      if ((rc = add_result(S, t, it, err))) return rc;
    }
  } else if (coning_sweep_plan_results(S->plan)) {
    const char *const *w = coning_sweep_plan_results(S->plan);
    for (size_t i = 0; w[i]; i++)
      if ((rc = add_result(S, w[i], coning_deck_get(d, "sweep.results"), err)))
        return rc;
  } else {
    return serr(S, err, sec, "statistics.results",
                "expected the results to analyse (a list of result names of "
                "the per-case analysis)%s%s",
                NULL, NULL);
  }
  if ((n = coning_node_get(sec, "confidence")) &&
      (rc = num(S, n, "statistics.confidence", 0.5, 1, &S->conf, err)))
    return rc;
  if ((n = coning_node_get(sec, "quantiles"))) {
    if (coning_node_kind_of(n) != CONING_NODE_SEQ || coning_node_size(n) > MAXQ)
      return serr(S, err, n, "statistics.quantiles",
                  "expected a list of at most 16 probabilities in (0, 1)%s%s",
                  NULL, NULL);
    for (size_t i = 0; i < coning_node_size(n); i++)
      if ((rc = num(S, coning_node_item(n, i), "statistics.quantiles", 0, 1,
                    &S->qp[S->nq++], err)))
        return rc;
  }
  if ((n = coning_node_get(sec, "interval"))) {
    const char *t = coning_node_text(n);
    if (t && !strcmp(t, "wilson"))
      S->method = CONING_CI_WILSON;
    else if (t && !strcmp(t, "clopper_pearson"))
      S->method = CONING_CI_CLOPPER_PEARSON;
    else
      return serr(S, err, n, "statistics.interval",
                  "expected wilson or clopper_pearson%s%s", NULL, NULL);
  }
  if ((n = coning_node_get(sec, "batch"))) {
    double b;
    if ((rc = num(S, n, "statistics.batch", 0, 1e9, &b, err))) return rc;
    if (b != floor(b))
      return serr(S, err, n, "statistics.batch",
                  "expected a whole number of cases%s%s", NULL, NULL);
    S->batch = (size_t)b;
  }
  if ((n = coning_node_get(sec, "exceed"))) {
    if (coning_node_kind_of(n) != CONING_NODE_MAP)
      return serr(S, err, n, "statistics.exceed",
                  "expected a map of result names to limits (a number in the "
                  "result's unit, or a string with units)%s%s",
                  NULL, NULL);
    for (size_t i = 0; i < coning_node_size(n); i++) {
      const char *k = coning_node_key(n, i);
      int m = find_result(S, k);
      if (m < 0)
        return serr(S, err, coning_node_keynode(n, i), "statistics.exceed",
                    "'%s' is not among statistics.results%s", k, NULL);
      const char *t = coning_node_text(coning_node_value(n, i));
      if (!t)
        return serr(S, err, coning_node_value(n, i), "statistics.exceed",
                    "expected a limit for %s%s", k, NULL);
      sres *r = &S->r[m];
      r->has_limit = 1;
      snprintf(r->limit_text, sizeof r->limit_text, "%s", t);
      r->limit_at = coning_node_value(n, i);
      char *end = NULL;
      r->limit = strtod(t, &end);
      r->limit_ok = end != t && !*end && isfinite(r->limit);
    }
  }
  if ((n = coning_node_get(sec, "stop"))) {
    if (coning_node_kind_of(n) != CONING_NODE_MAP || !coning_node_size(n))
      return serr(S, err, n, "statistics.stop",
                  "expected a map RESULT.STATISTIC: width (mean, sd, exceed, "
                  "q0.95, ...)%s%s",
                  NULL, NULL);
    S->stop = calloc(coning_node_size(n), sizeof *S->stop);
    if (!S->stop) return coning_errf(err, CONING_ENOMEM, "out of memory");
    for (size_t i = 0; i < coning_node_size(n); i++) {
      const char *k = coning_node_key(n, i);
      stoprule *w = &S->stop[S->nstop++];
      w->at = coning_node_keynode(n, i);
      snprintf(w->key, sizeof w->key, "statistics.stop.%s", k);
      const char *dot = strrchr(k, '.');
      /* q0.95: the dot of the probability is not the separator */
      const char *qd = strstr(k, ".q");
      if (qd && dot && dot > qd) dot = qd;
      char rn[128];
      snprintf(rn, sizeof rn, "%.*s", dot ? (int)(dot - k) : 0, k);
      int m = dot ? find_result(S, rn) : -1;
      if (m < 0)
        return serr(S, err, w->at, w->key,
                    "expected RESULT.STATISTIC with RESULT among "
                    "statistics.results%s%s",
                    NULL, NULL);
      w->m = (size_t)m;
      const char *st = dot + 1;
      if (!strcmp(st, "mean"))
        w->stat = 0;
      else if (!strcmp(st, "sd"))
        w->stat = 1;
      else if (!strcmp(st, "exceed")) {
        w->stat = 2;
        if (!S->r[m].has_limit)
          return serr(S, err, w->at, w->key,
                      "needs a limit for %s in statistics.exceed%s", rn, NULL);
      } else if (st[0] == 'q') {
        char *end = NULL;
        double p = strtod(st + 1, &end);
        w->stat = 3;
        w->q = MAXQ;
        for (size_t j = 0; end != st + 1 && !*end && j < S->nq; j++)
          if (S->qp[j] == p) w->q = j;
        if (w->q == MAXQ)
          return serr(S, err, w->at, w->key,
                      "quantile %s is not among statistics.quantiles%s", st + 1,
                      NULL);
      } else
        return serr(S, err, w->at, w->key,
                    "expected the statistic mean, sd, exceed or qP (P in "
                    "statistics.quantiles), got '%s'%s",
                    st, NULL);
      if ((rc = num(S, coning_node_value(n, i), w->key, 0, 1e300, &w->width,
                    err)))
        return rc;
    }
  }
  return CONING_OK;
}

static int check(const coning_case *c, coning_err *err)
{
  stats S;
  int rc = parse(&S, c, NULL, err);
  stats_free(&S);
  return rc;
}

/* ---- the cases ----------------------------------------------------------- */

static int run_case(void *vctx, size_t k, coning_err *err)
{
  stats *S = vctx;
  coning_deck *cd = NULL;
  coning_summary *s = NULL;
  double *y = S->y + k * S->nr;
  for (size_t m = 0; m < S->nr; m++)
    y[m] = NAN;
  int rc = coning_sweep_case_deck(S->plan, S->tmpl, k, &cd, err);
  if (!rc && !(s = coning_summary_alloc()))
    rc = coning_errf(err, CONING_ENOMEM, "out of memory");
  if (!rc) rc = coning_sweep_run_deck(cd, S->units, s, err);
  if (!rc) {
    cJSON *res = coning_summary_results(s);
    for (size_t m = 0; m < S->nr; m++) {
      const cJSON *it = cJSON_GetObjectItemCaseSensitive(res, S->r[m].name);
      const cJSON *v = cJSON_IsObject(it)
                           ? cJSON_GetObjectItemCaseSensitive(it, "value")
                           : NULL;
      if (v && cJSON_IsNumber(v)) {
        y[m] = v->valuedouble;
        if (!S->unit[m][0]) {
          const cJSON *u = cJSON_GetObjectItemCaseSensitive(it, "unit");
#pragma omp critical(stats_unit)
          if (!S->unit[m][0])
            snprintf(S->unit[m], 64, "%s",
                     cJSON_IsString(u) && u->valuestring[0] ? u->valuestring
                                                            : "1");
        }
      } else if (!(v && cJSON_IsNull(v))) {
        char names[2048];
        rc = coning_errf(err, CONING_EINPUT,
                         "result '%s' is %s (its numbers: %s)", S->r[m].name,
                         it ? "not a number" : "not reported by the case",
                         design_result_names(s, names, sizeof names));
        break;
      }
    }
  }
  S->st[k] = rc;
  if (rc) snprintf(S->emsg[k], sizeof S->emsg[k], "%.255s", err->msg);
  coning_summary_free(s);
  coning_deck_free(cd);
  return rc;
}

typedef struct {
  stats *S;
  size_t k0;
} batch_ctx;

static int run_batch_case(void *vctx, size_t j, coning_err *err)
{
  batch_ctx *b = vctx;
  return run_case(b->S, b->k0 + j, err);
}

/* Limits in the results' units, once a case has reported them. */
static int convert_limits(stats *S, coning_err *err)
{
  for (size_t m = 0; m < S->nr; m++) {
    sres *r = &S->r[m];
    if (!r->known && S->unit[m][0]) {
      snprintf(r->unit, sizeof r->unit, "%s", S->unit[m]);
      r->known = 1;
    }
    if (!r->has_limit || r->limit_ok || !r->known) continue;
    coning_err e;
    coning_err_clear(&e);
    if (coning_units_parse(S->units, r->limit_text, r->unit, &r->limit, &e)) {
      char key[300];
      snprintf(key, sizeof key, "statistics.exceed.%s", r->name);
      return serr(S, err, r->limit_at, key, "%s (the result is in %s)", e.msg,
                  r->unit);
    }
    r->limit_ok = 1;
  }
  return CONING_OK;
}

/* ---- the journal ----------------------------------------------------- */

/* Case k as a sweep journal record: its results by name, with units. */
static cJSON *make_record(stats *S, size_t k)
{
  cJSON *r = cJSON_CreateObject();
  if (!r) return NULL;
  cJSON_AddNumberToObject(r, "case", (double)k);
  cJSON_AddBoolToObject(r, "ok", S->st[k] == CONING_OK);
  if (S->st[k] != CONING_OK) {
    cJSON_AddStringToObject(r, "code", coning_err_name(S->st[k]));
    cJSON_AddStringToObject(r, "error", S->emsg[k][0] ? S->emsg[k] : "failed");
    return r;
  }
  cJSON *num = cJSON_AddArrayToObject(r, "r");
  cJSON_AddArrayToObject(r, "t");
  for (size_t m = 0; m < S->nr; m++) {
    char un[64];
#pragma omp critical(stats_unit)
    snprintf(un, sizeof un, "%s", S->unit[m]);
    const double v = S->y[k * S->nr + m];
    cJSON *row = cJSON_CreateArray();
    cJSON_AddItemToArray(row, cJSON_CreateString(S->r[m].name));
    cJSON_AddItemToArray(row, cJSON_CreateString(un));
    cJSON_AddItemToArray(row, isfinite(v) ? cJSON_CreateNumber(v)
                                          : cJSON_CreateNull());
    cJSON_AddItemToArray(num, row);
  }
  return r;
}

static int journal_line(FILE *f, const cJSON *rec, coning_err *err)
{
  char *t = rec ? coning_sweep_journal_text(rec) : NULL;
  if (!t) return coning_errf(err, CONING_ENOMEM, "out of memory");
  int bad = fputs(t, f) < 0 || fputc('\n', f) == EOF || fflush(f) != 0;
  cJSON_free(t);
  /* on disk before the next case is trusted to it (survives SIGKILL) */
  if (!bad && fsync(fileno(f)) != 0 && errno != EINVAL) bad = 1;
  if (bad)
    return coning_errf(err, CONING_EIO, "statistics: writing the journal: %s",
                       strerror(errno));
  return CONING_OK;
}

static int case_done(void *vctx, size_t j, int status,
                     const coning_err *case_err, coning_err *err)
{
  (void)status;
  (void)case_err;
  batch_ctx *b = vctx;
  stats *S = b->S;
  if (!S->journal) return CONING_OK;
  cJSON *r = make_record(S, b->k0 + j);
  int rc = journal_line(S->journal, r, err);
  cJSON_Delete(r);
  return rc;
}

/* A journaled (resumed) or gathered record back into the case's slots. */
static void take_record(stats *S, size_t k, const cJSON *rec, int resumed)
{
  if (resumed) {
    S->skip[k] = 1;
    S->nresumed++;
  }
  if (!cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(rec, "ok"))) {
    /* as run_case leaves a failed case: no values */
    for (size_t m = 0; m < S->nr; m++)
      S->y[k * S->nr + m] = NAN;
    const cJSON *c = cJSON_GetObjectItemCaseSensitive(rec, "code");
    const cJSON *e = cJSON_GetObjectItemCaseSensitive(rec, "error");
    S->st[k] = cJSON_IsString(c) &&
                       !strcmp(c->valuestring, coning_err_name(CONING_EINPUT))
                   ? CONING_EINPUT
                   : CONING_ENUMERIC;
    snprintf(S->emsg[k], sizeof S->emsg[k], "%.255s",
             cJSON_IsString(e) ? e->valuestring : "failed");
    return;
  }
  S->st[k] = CONING_OK;
  const cJSON *row;
  cJSON_ArrayForEach(row, cJSON_GetObjectItemCaseSensitive(rec, "r"))
  {
    const cJSON *nm = cJSON_GetArrayItem(row, 0),
                *un = cJSON_GetArrayItem(row, 1),
                *v = cJSON_GetArrayItem(row, 2);
    int m = cJSON_IsString(nm) ? find_result(S, nm->valuestring) : -1;
    if (m < 0) continue;
    S->y[k * S->nr + (size_t)m] = cJSON_IsNumber(v) ? v->valuedouble : NAN;
    if (!S->unit[m][0] && cJSON_IsString(un) && un->valuestring[0])
      snprintf(S->unit[m], 64, "%s", un->valuestring);
  }
}

/* Open DIR/statistics_journal.jsonl: fresh (a header line), or with
 * job->resume the killed run's, read back first (a torn last line cut).
 * Ranks other than 0 only read it back (--resume): rank 0 writes it. */
static int journal_open(stats *S, coning_err *err)
{
  coning_outdir *o = S->job->out;
  int rc = S->rank == 0 ? coning_outdir_ensure(o, err) : CONING_OK;
  if (rc) return rc;
  char path[4096], hs[32];
  const unsigned long long hash = coning_sweep_plan_hash(S->plan, S->deck);
  snprintf(hs, sizeof hs, "%016llx", hash);
  coning_outdir_file(o, STATS_JOURNAL, path, sizeof path);
  long good = 0;
  if (S->job->resume) {
    FILE *f = fopen(path, "rb");
    if (!f)
      return coning_errf(err, CONING_EINPUT,
                         "statistics: --resume: no %s in %s to resume",
                         STATS_JOURNAL, coning_outdir_path(o));
    size_t len = 0, cap = 1 << 16;
    char *buf = malloc(cap);
    while (buf) {
      len += fread(buf + len, 1, cap - len, f);
      if (len < cap) break;
      char *nb = realloc(buf, cap *= 2);
      if (!nb) free(buf);
      buf = nb;
    }
    fclose(f);
    cJSON **rec = calloc(S->n, sizeof *rec);
    size_t end = 0;
    rc = !buf || !rec ? coning_errf(err, CONING_ENOMEM, "out of memory")
                      : coning_sweep_journal_parse(buf, len, path, hs, S->n,
                                                   rec, &end, err);
    free(buf);
    for (size_t k = 0; rec && k < S->n; k++) {
      if (!rc && rec[k]) take_record(S, k, rec[k], 1);
      cJSON_Delete(rec[k]);
    }
    free(rec);
    if (rc) return rc;
    good = (long)end;
  }
  if (S->rank != 0) return CONING_OK;
  if ((rc = coning_outdir_direct(o, STATS_JOURNAL, S->job->resume, path,
                                 sizeof path, err)))
    return rc;
  if (S->job->resume && good > 0) {
    if (truncate(path, good) != 0)
      return coning_errf(err, CONING_EIO, "%s: cannot truncate: %s", path,
                         strerror(errno));
    S->journal = fopen(path, "ab");
  } else {
    S->journal = fopen(path, "wb");
    if (S->journal) {
      cJSON *h = coning_sweep_journal_header(hash, S->n);
      rc = journal_line(S->journal, h, err);
      cJSON_Delete(h);
      if (rc) return rc;
    }
  }
  if (!S->journal)
    return coning_errf(err, CONING_EIO, "%s: cannot open the journal: %s", path,
                       strerror(errno));
  return CONING_OK;
}

/* ---- MPI ranks ------------------------------------------------------- */

/* After a batch [k0, k1) (rc: this rank's coning_sweep_map return): the
 * other ranks' finished cases to rank 0 as journal records (exact
 * numbers, coning_sweep_journal_text), taken into its slots as if it had
 * run them and journaled there. Collective; the same code on every rank. */
static int share_batch(stats *S, size_t k0, size_t k1, int rc, coning_err *err)
{
  const coning_ranks *R = S->ranks;
  const int all = R->max(R->ctx, rc);
  size_t len = 0, cap = 0;
  char *buf = NULL;
  int grc = CONING_OK;
  for (size_t k = k0; S->rank != 0 && k < k1 && !grc; k++) {
    if (S->mine[k - k0] || S->st[k] < 0) continue;
    cJSON *r = make_record(S, k);
    char *t = r ? coning_sweep_journal_text(r) : NULL;
    cJSON_Delete(r);
    const size_t m = t ? strlen(t) : 0;
    if (t && len + m + 2 > cap) {
      char *nb = realloc(buf, cap = 2 * (len + m + 2));
      if (!nb) free(buf);
      buf = nb;
    }
    if (!t || !buf) {
      grc = CONING_ENOMEM;
    } else {
      memcpy(buf + len, t, m);
      buf[len + m] = '\n';
      len += m + 1;
    }
    cJSON_free(t);
  }
  /* every rank gathers, even one out of memory (it sends nothing) */
  char *text = NULL;
  size_t tlen = 0;
  int g =
      R->gather(R->ctx, grc || !buf ? "" : buf, grc ? 0 : len, &text, &tlen);
  free(buf);
  if (!grc) grc = g;
  coning_err e;
  coning_err_clear(&e);
  for (char *p = text, *q; !grc && p && *p; p = q ? q + 1 : NULL) {
    q = strchr(p, '\n');
    cJSON *o = cJSON_ParseWithLength(p, q ? (size_t)(q - p) : strlen(p));
    if (coning_sweep_record_problem(o, S->n)) {
      grc = CONING_EINTERNAL;
    } else {
      const size_t k =
          (size_t)cJSON_GetObjectItemCaseSensitive(o, "case")->valuedouble;
      take_record(S, k, o, 0);
      if (S->journal) grc = journal_line(S->journal, o, &e);
    }
    cJSON_Delete(o);
  }
  free(text);
  grc = R->max(R->ctx, grc);
  if (rc) return rc;
  if (all) return coning_errf(err, all, "statistics: another rank failed");
  if (grc)
    return grc == CONING_EIO && e.code
               ? (*err = e, grc)
               : coning_errf(err, grc,
                             "statistics: gathering the ranks' cases failed");
  return CONING_OK;
}

static int cmp_d(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* Statistics of result m over cases [0, n): finite values only. */
static void compute(const stats *S, size_t m, size_t n, double *buf, sstat *o)
{
  size_t k = 0, ex = 0;
  const sres *r = &S->r[m];
  for (size_t i = 0; i < n; i++) {
    double v = S->y[i * S->nr + m];
    if (S->st[i] != CONING_OK || !isfinite(v)) continue;
    buf[k++] = v;
    if (r->has_limit && r->limit_ok && v > r->limit) ex++;
  }
  memset(o, 0, sizeof *o);
  o->n = k, o->nexceed = ex;
  coning_stats_mean_sd(buf, k, S->conf, &o->mean, &o->sd);
  if (S->nq) qsort(buf, k, sizeof *buf, cmp_d);
  for (size_t q = 0; q < S->nq; q++)
    coning_stats_quantile(buf, k, S->qp[q], S->conf, &o->q[q]);
  if (r->has_limit)
    coning_stats_proportion(ex, k, S->conf, S->method, &o->p);
  else
    o->p.value = o->p.lo = o->p.hi = NAN;
}

static const coning_ci *stop_ci(const stoprule *w, const sstat *o)
{
  switch (w->stat) {
  case 0:
    return &o->mean;
  case 1:
    return &o->sd;
  case 2:
    return &o->p;
  default:
    return &o->q[w->q];
  }
}

/* ---- output ---------------------------------------------------------- */

static void cell(FILE *f, double v)
{
  char b[40];
  fputc(',', f);
  fputs(coning_format_exact(v, b, sizeof b), f);
}

static int write_cases(stats *S, size_t n, coning_err *err)
{
  coning_outfile *of = NULL;
  int rc = coning_outfile_open(S->job->out, "cases.csv", &of, err);
  if (rc) return rc;
  FILE *f = coning_outfile_stream(of);
  char lab[400], buf[512];
  const size_t np = coning_sweep_plan_npaths(S->plan);
  fputs("case", f);
  for (size_t i = 0; i < np; i++)
    fprintf(f, ",%s",
            coning_csv_label(coning_sweep_plan_path(S->plan, i),
                             coning_sweep_plan_unit(S->plan, i), lab,
                             sizeof lab));
  fputs(",status", f);
  for (size_t m = 0; m < S->nr; m++)
    fprintf(f, ",%s",
            coning_csv_label(S->r[m].name, S->r[m].unit, lab, sizeof lab));
  fputs(",error\n", f);
  for (size_t k = 0; k < n; k++) {
    fprintf(f, "%zu", k);
    for (size_t i = 0; i < np; i++) {
      double v;
      coning_sweep_plan_value(S->plan, k, i, buf, sizeof buf, &v);
      cell(f, v);
    }
    fputs(S->st[k] == CONING_OK ? ",ok"
          : S->st[k] < 0        ? ",missing"
                                : ",failed",
          f);
    for (size_t m = 0; m < S->nr; m++)
      cell(f, S->y[k * S->nr + m]);
    fputc(',', f);
    if (S->st[k] != CONING_OK) {
      fputc('"', f);
      for (const char *c = S->emsg[k]; *c; c++) {
        if (*c == '"') fputc('"', f);
        fputc(*c == '\n' ? ' ' : *c, f);
      }
      fputc('"', f);
    }
    fputc('\n', f);
  }
  if (ferror(f)) {
    coning_outfile_discard(of);
    return coning_errf(err, CONING_EIO, "writing cases.csv failed");
  }
  return coning_outfile_commit(of, err);
}

static int plot_result(stats *S, size_t m, const double *sorted, size_t n,
                       coning_err *err)
{
  if (n < 2) return CONING_OK;
  const sres *r = &S->r[m];
  /* histogram: Freedman-Diaconis bins (at least 5, at most 60), drawn as
   * a filled outline; ECDF as a step line */
  double iqr = sorted[(3 * n) / 4] - sorted[n / 4];
  double span = sorted[n - 1] - sorted[0];
  size_t nb = 10;
  if (iqr > 0 && span > 0)
    nb = (size_t)ceil(span / (2 * iqr / cbrt((double)n)));
  if (nb < 5) nb = 5;
  if (nb > 60) nb = 60;
  if (!(span > 0)) span = fabs(sorted[0]) > 0 ? 1e-6 * fabs(sorted[0]) : 1;
  double *hx = calloc(2 * nb + 3, sizeof *hx),
         *hy = calloc(2 * nb + 3, sizeof *hy);
  double *ex = calloc(2 * n, sizeof *ex), *ey = calloc(2 * n, sizeof *ey);
  double *dlo = calloc(2 * n, sizeof *dlo), *dhi = calloc(2 * n, sizeof *dhi);
  size_t *cnt = calloc(nb, sizeof *cnt);
  char band[64];
  if (!hx || !hy || !ex || !ey || !cnt || !dlo || !dhi) {
    free(hx);
    free(hy);
    free(ex);
    free(ey);
    free(dlo);
    free(dhi);
    free(cnt);
    return coning_errf(err, CONING_ENOMEM, "out of memory");
  }
  const double w = span / (double)nb, x0 = sorted[0];
  for (size_t i = 0; i < n; i++) {
    size_t b = (size_t)((sorted[i] - x0) / w);
    cnt[b < nb ? b : nb - 1]++;
  }
  size_t k = 0;
  hx[k] = x0, hy[k++] = 0;
  for (size_t b = 0; b < nb; b++) {
    double dens = (double)cnt[b] / ((double)n * w);
    hx[k] = x0 + b * w, hy[k++] = dens;
    hx[k] = x0 + (b + 1) * w, hy[k++] = dens;
  }
  hx[k] = x0 + nb * w, hy[k++] = 0;
  hx[k] = x0, hy[k++] = 0;
  for (size_t i = 0; i < n; i++) {
    ex[2 * i] = sorted[i], ey[2 * i] = (double)i / n;
    ex[2 * i + 1] = sorted[i], ey[2 * i + 1] = (double)(i + 1) / n;
  }
  coning_figure fig;
  memset(&fig, 0, sizeof fig);
  char title[400], xl[200], lim[200];
  snprintf(xl, sizeof xl, "%s (%s)", r->name, r->unit);
  char what[300];
  snprintf(what, sizeof what, "Monte Carlo %s, %zu cases", r->name, n);
  fig.title = coning_plot_title(S->job->c->model->name, what,
                                coning_deck_file(S->deck), title, sizeof title);
  coning_panel *p = &fig.panel[0];
  p->title = "histogram";
  p->xlabel = xl;
  p->ylabel = "density";
  p->series[p->nseries++] = (coning_series){hx, hy, k, NULL, CONING_PLOT_FILL};
  p->series[p->nseries++] =
      (coning_series){hx, hy, k, NULL, CONING_PLOT_COLOR(1)};
  double lx[2], ly[2] = {0, 1};
  coning_panel *q = &fig.panel[1];
  q->title = "empirical CDF";
  q->xlabel = xl;
  q->ylabel = "P(result <= x)";
  q->series[q->nseries++] = (coning_series){ex, ey, 2 * n, "ECDF", 0};
  /* the Dvoretzky-Kiefer-Wolfowitz band: the true CDF lies within +-eps of
   * the empirical one everywhere with probability >= the level (Massart's
   * constant), eps = sqrt(ln(2/(1 - level))/(2 n)) */
  const double eps = sqrt(log(2 / (1 - S->conf)) / (2.0 * (double)n));
  for (size_t i = 0; i < 2 * n; i++) {
    dlo[i] = fmax(0.0, ey[i] - eps);
    dhi[i] = fmin(1.0, ey[i] + eps);
  }
  snprintf(band, sizeof band, "%.0f %% DKW band", 100 * S->conf);
  q->series[q->nseries++] =
      (coning_series){ex, dlo, 2 * n, band, 2 | CONING_PLOT_COLOR(9)};
  q->series[q->nseries++] =
      (coning_series){ex, dhi, 2 * n, NULL, 2 | CONING_PLOT_COLOR(9)};
  if (r->has_limit && r->limit_ok) {
    lx[0] = lx[1] = r->limit;
    snprintf(lim, sizeof lim, "limit %s", r->limit_text);
    q->series[q->nseries++] = (coning_series){lx, ly, 2, lim, 2};
  }
  q->legend = CONING_LEGEND_BOTTOM_RIGHT;
  fig.npanels = 2;
  fig.height = 760;
  char base[200];
  snprintf(base, sizeof base, "stats_%s", r->name);
  int rc = coning_plot_write(&fig, S->job->out, base, err);
  free(hx);
  free(hy);
  free(ex);
  free(ey);
  free(dlo);
  free(dhi);
  free(cnt);
  return rc;
}

static int write_stats(stats *S, size_t n, const sstat *o, coning_err *err)
{
  coning_outfile *of = NULL;
  int rc = coning_outfile_open(S->job->out, "statistics.csv", &of, err);
  if (rc) return rc;
  FILE *f = coning_outfile_stream(of);
  fputs("result,unit,n,statistic,value,ci_lo,ci_hi,confidence,method\n", f);
  (void)n;
  for (size_t m = 0; m < S->nr; m++) {
    const sres *r = &S->r[m];
    const sstat *s = &o[m];
    fprintf(f, "%s,%s,%zu,mean", r->name, r->unit, s->n);
    cell(f, s->mean.value), cell(f, s->mean.lo), cell(f, s->mean.hi);
    cell(f, S->conf);
    fputs(",student t\n", f);
    fprintf(f, "%s,%s,%zu,sd", r->name, r->unit, s->n);
    cell(f, s->sd.value), cell(f, s->sd.lo), cell(f, s->sd.hi);
    cell(f, S->conf);
    fputs(",chi-square (normal result)\n", f);
    for (size_t q = 0; q < S->nq; q++) {
      char b[40];
      fprintf(f, "%s,%s,%zu,q%s", r->name, r->unit, s->n,
              coning_format_exact(S->qp[q], b, sizeof b));
      cell(f, s->q[q].value), cell(f, s->q[q].lo), cell(f, s->q[q].hi);
      cell(f, S->conf);
      fputs(",order statistics (binomial)\n", f);
    }
    if (r->has_limit) {
      fprintf(f, "%s,1,%zu,\"P(%s > %s)\"", r->name, s->n, r->name,
              r->limit_text);
      cell(f, s->p.value), cell(f, s->p.lo), cell(f, s->p.hi);
      cell(f, S->conf);
      fputs(S->method == CONING_CI_WILSON ? ",wilson\n" : ",clopper-pearson\n",
            f);
    }
  }
  if (ferror(f)) {
    coning_outfile_discard(of);
    return coning_errf(err, CONING_EIO, "writing statistics.csv failed");
  }
  return coning_outfile_commit(of, err);
}

static void put_ci(coning_summary *s, const char *res, const char *stat,
                   const coning_ci *c, const char *unit, const char *doc)
{
  char nm[400];
  snprintf(nm, sizeof nm, "%s.%s", res, stat);
  coning_summary_result(s, nm, c->value, unit, doc);
  snprintf(nm, sizeof nm, "%s.%s_lo", res, stat);
  coning_summary_result(s, nm, c->lo, unit, NULL);
  snprintf(nm, sizeof nm, "%s.%s_hi", res, stat);
  coning_summary_result(s, nm, c->hi, unit, NULL);
}

static int run(coning_job *job, coning_err *err)
{
  stats S;
  const double t0 = omp_get_wtime();
  int rc = parse(&S, job->c, job, err);
  sstat *o = NULL;
  double *buf = NULL;
  int collective = 0; /* every rank reaches the final agreement */
  if (rc) goto done;
  S.rank = 0, S.size = 1;
  if (job->ranks && job->ranks->size > 1) {
    S.ranks = job->ranks;
    S.rank = job->ranks->rank;
    S.size = job->ranks->size;
  } else {
    /* under mpirun without ranks (built without MPI) every process would
     * run every case into the same DIR: refused, as the sweep does */
    const char *ws = getenv("OMPI_COMM_WORLD_SIZE");
    if (!ws) ws = getenv("PMI_SIZE");
    if (job->out && ws && atoi(ws) > 1) {
      rc = coning_errf(err, CONING_EINPUT,
                       "statistics: started by mpirun with %d ranks, but "
                       "coning was built without MPI (-DCONING_WITH_MPI=OFF): "
                       "each rank would run every case into the same "
                       "directory; rebuild with -DCONING_WITH_MPI=ON or run "
                       "without mpirun",
                       atoi(ws));
      goto done;
    }
  }
  S.n = coning_sweep_plan_ncases(S.plan);
  S.y = calloc(S.n * S.nr, sizeof *S.y);
  S.st = malloc(S.n * sizeof *S.st);
  S.emsg = calloc(S.n, sizeof *S.emsg);
  S.unit = calloc(S.nr, sizeof *S.unit);
  o = calloc(S.nr, sizeof *o);
  buf = malloc(S.n * sizeof *buf);
  S.skip = calloc(S.n, 1);
  S.mine = calloc(S.n ? S.n : 1, 1);
  if (!S.y || !S.st || !S.emsg || !S.unit || !o || !buf || !S.skip || !S.mine)
    rc = coning_errf(err, CONING_ENOMEM, "out of memory");
  for (size_t k = 0; !rc && k < S.n; k++)
    S.st[k] = -1;
  if (!rc && job->resume && !job->out)
    rc = coning_errf(err, CONING_EINPUT,
                     "statistics: --resume needs the output directory of the "
                     "killed run (--out DIR)");
  /* rank 0 writes the journal; the others read it back for --resume */
  if (!rc && job->out && (S.rank == 0 || job->resume))
    rc = journal_open(&S, err);
  if (S.size > 1) { /* no rank runs a case before every rank could start */
    const int all = S.ranks->max(S.ranks->ctx, rc);
    if (all && !rc)
      rc = coning_errf(err, all, "statistics: another rank could not start");
    collective = 1;
  }
  if (rc) goto done;
  coning_sweep_opts so;
  memset(&so, 0, sizeof so);
  so.nthreads =
      coning_sweep_threads(job->nthreads > 0 ? job->nthreads : S.threads);
  so.cancel = job->cancel;
  so.label = "statistics";
  /* without a stopping rule the whole sample is one batch */
  const size_t batch = S.nstop ? S.batch : S.n;
  size_t done_n = 0;
  int reached = S.nstop == 0;
  double tstat = 0;
  while (done_n < S.n) {
    size_t m1 = done_n + batch < S.n ? done_n + batch : S.n;
    batch_ctx bc = {&S, done_n};
    /* journaled by the killed run, or another rank's case */
    for (size_t k = done_n; k < m1; k++)
      S.mine[k - done_n] = S.skip[k] || (int)(k % (size_t)S.size) != S.rank;
    so.skip = S.mine;
    so.done = case_done;
    rc = coning_sweep_map(m1 - done_n, run_batch_case, &bc, &so, NULL, err);
    if (S.size > 1) rc = share_batch(&S, done_n, m1, rc, err);
    done_n = m1;
    if (rc) break;
    if (S.rank != 0) { /* rank 0 decides for all */
      const int r0 = S.ranks->bcast(S.ranks->ctx, 0);
      const int stop = S.ranks->bcast(S.ranks->ctx, 0);
      if (r0) rc = coning_errf(err, r0, "statistics: stopped on rank 0");
      if (r0 || stop) break;
      continue;
    }
    /* a result missing or not numeric in every good case: the deck is
     * wrong (not the draws) */
    for (size_t k = 0; k < done_n && !rc; k++)
      if (S.st[k] == CONING_EINPUT && strstr(S.emsg[k], "result '")) {
        const char *q = strstr(S.emsg[k], "result '") + 8;
        char rn[128];
        snprintf(rn, sizeof rn, "%.*s", (int)strcspn(q, "'"), q);
        int m = find_result(&S, rn);
        rc = serr(&S, err, m >= 0 ? S.r[m].at : NULL, "statistics.results",
                  "%s%s", S.emsg[k], "");
      }
    if (!rc) rc = convert_limits(&S, err);
    if (!rc && S.nstop) {
      const double ts = omp_get_wtime();
      reached = 1;
      for (size_t w = 0; w < S.nstop; w++) {
        const stoprule *r = &S.stop[w];
        compute(&S, r->m, done_n, buf, &o[r->m]);
        const coning_ci *c = stop_ci(r, &o[r->m]);
        if (!(c->hi - c->lo <= r->width)) reached = 0;
      }
      tstat += omp_get_wtime() - ts;
    }
    if (S.size > 1) { /* the other ranks wait for rank 0's decision */
      S.ranks->bcast(S.ranks->ctx, rc);
      S.ranks->bcast(S.ranks->ctx, rc == CONING_OK && S.nstop && reached);
    }
    if (rc || (S.nstop && reached)) break;
  }
  if (S.rank != 0 || rc == CONING_EINPUT) goto done;
  size_t nok = 0;
  for (size_t k = 0; k < done_n; k++)
    nok += S.st[k] == CONING_OK;
  if (!rc && nok == 0) {
    rc = coning_errf(err, CONING_ENUMERIC,
                     "statistics: all %zu cases failed; case 0: %s", done_n,
                     S.emsg[0]);
    goto done;
  }
  const double ts = omp_get_wtime();
  for (size_t m = 0; m < S.nr; m++)
    compute(&S, m, done_n, buf, &o[m]);
  tstat += omp_get_wtime() - ts;
  coning_summary *s = job->summary;
  coning_summary_result(s, "ncases", (double)done_n, "1", "cases run");
  coning_summary_result(s, "nok", (double)nok, "1", "cases that succeeded");
  coning_summary_result(s, "nfailed", (double)(done_n - nok), "1",
                        "failed cases (left out of the statistics; their "
                        "errors are in cases.csv)");
  coning_summary_result(s, "samples_max", (double)S.n, "1", "sweep.samples");
  coning_summary_result(s, "nresumed", (double)S.nresumed, "1",
                        "cases read back from the journal (--resume)");
  coning_summary_result(s, "confidence", S.conf, "1", NULL);
  coning_summary_result(s, "width_reached", reached, "1",
                        "every statistics.stop width reached");
  coning_summary_result(s, "threads", so.nthreads, "1", NULL);
  if (S.size > 1)
    coning_summary_result(s, "ranks", S.size, "1",
                          "MPI ranks (each ran every size-th case)");
  coning_summary_result(s, "wall", omp_get_wtime() - t0, "s", NULL);
  coning_summary_result(s, "wall_statistics", tstat, "s",
                        "of which computing the statistics");
  coning_summary_result_text(s, "case_analysis",
                             coning_sweep_plan_analysis(S.plan));
  coning_summary_result_text(s, "interval",
                             S.method == CONING_CI_WILSON ? "wilson"
                                                          : "clopper_pearson");
  for (size_t m = 0; m < S.nr; m++) {
    const sres *r = &S.r[m];
    char nm[300];
    snprintf(nm, sizeof nm, "%s.n", r->name);
    coning_summary_result(s, nm, (double)o[m].n, "1", "finite values");
    put_ci(s, r->name, "mean", &o[m].mean, r->unit, "sample mean, Student CI");
    put_ci(s, r->name, "sd", &o[m].sd, r->unit,
           "sample sd, chi-square CI (exact for a normal result)");
    for (size_t q = 0; q < S.nq; q++) {
      char st[64], b[40];
      snprintf(st, sizeof st, "q%s", coning_format_exact(S.qp[q], b, sizeof b));
      put_ci(s, r->name, st, &o[m].q[q], r->unit,
             "quantile (type 7), order-statistics CI");
    }
    if (r->has_limit)
      put_ci(s, r->name, "P_exceed", &o[m].p, "1",
             S.method == CONING_CI_WILSON
                 ? "P(result > limit), Wilson CI"
                 : "P(result > limit), Clopper-Pearson CI");
    if (r->has_limit) {
      snprintf(nm, sizeof nm, "%s.limit", r->name);
      coning_summary_result(s, nm, r->limit, r->unit, r->limit_text);
    }
  }
  if (job->out) {
    coning_err werr;
    coning_err_clear(&werr);
    coning_err *we = rc ? &werr : err;
    int wrc = write_cases(&S, done_n, we);
    if (!wrc) wrc = write_stats(&S, done_n, o, we);
    for (size_t m = 0; !wrc && m < S.nr; m++) {
      size_t k = 0;
      for (size_t i = 0; i < done_n; i++) {
        double v = S.y[i * S.nr + m];
        if (S.st[i] == CONING_OK && isfinite(v)) buf[k++] = v;
      }
      qsort(buf, k, sizeof *buf, cmp_d);
      wrc = plot_result(&S, m, buf, k, we);
    }
    if (!rc) rc = wrc;
  }
  if (!rc && !reached) {
    /* the cases are kept; the requested precision was not had */
    char what[600] = "";
    size_t l = 0;
    for (size_t w = 0; w < S.nstop; w++) {
      const coning_ci *c = stop_ci(&S.stop[w], &o[S.stop[w].m]);
      int k = snprintf(what + l, sizeof what - l, "%s%s: width %g > %g",
                       l ? "; " : "", S.stop[w].key + 16, c->hi - c->lo,
                       S.stop[w].width);
      if (k > 0 && (size_t)k < sizeof what - l) l += (size_t)k;
    }
    rc = coning_errf(err, CONING_ENUMERIC,
                     "statistics: the requested confidence-interval widths "
                     "were not reached in sweep.samples = %zu cases (%s): "
                     "raise samples (the cases run are kept)",
                     S.n, what);
  }
done:
  if (collective) { /* every rank ends with rank 0's status */
    const int r0 = S.ranks->bcast(S.ranks->ctx, rc);
    if (S.rank != 0 && r0 && !rc)
      rc = coning_errf(err, r0,
                       "statistics: stopped on rank 0 (its error is "
                       "reported there)");
  }
  free(o);
  free(buf);
  stats_free(&S);
  return rc;
}

const coning_analysis coning_analysis_statistics = {
    .name = "statistics",
    .cite = "generic (issue 17)",
    .doc = "Monte Carlo statistics of a random: sweep: mean, sd, quantiles "
           "with CIs, P(exceed) with Wilson/Clopper-Pearson CI, stopping at "
           "a CI width; cases.csv, histograms, ECDFs",
    .settings = NULL,
    .nsettings = 0,
    .settings_size = 0,
    .models = NULL,
    .check = check,
    .run = run,
    .sections = "sweep|statistics",
};
