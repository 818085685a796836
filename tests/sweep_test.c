/* tests/sweep_test.c -- the sweep engine (src/analysis/sweep*.c): plan
 * expansion (grids, lists, case points, Monte Carlo), deck errors, the
 * case-parallel runner, thread-count invariance of results.csv, failed-case
 * recording and resumption from a torn journal. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cjson/cJSON.h>

#include "check.h"
#include "coning/coning.h"
#include "coning/sweep.h"

static coning_units *U;

/* The Table 1 spacecraft (seed 000), short simulate cases. */
#define AEC_HEAD                                                               \
  "model: aec_bearing\n"                                                       \
  "parameters:\n"                                                              \
  "  m: \"751.97 kg\"\n  m_rotor: \"13.32 kg\"\n  b: \"44.2 cm\"\n"            \
  "  b_rotor: \"9.6 cm\"\n  I11: \"117.12 kg m^2\"\n"                          \
  "  I22: \"118.88 kg m^2\"\n  I33: \"136.63 kg m^2\"\n"                       \
  "  A: \"1.80 kg m^2\"\n  C: \"3.59 kg m^2\"\n  beta: \"1.75 kg m^2\"\n"      \
  "  gamma: \"0.32 N m s/rad\"\n  sigma0: \"37.70 rad/s\"\n"                   \
  "  c: \"20.5 N m s/rad\"\n  rho_bar: 0.0379\n"                               \
  "initial:\n  cone: \"0.3 deg\"\n"                                            \
  "analysis: sweep\n"

static coning_deck *parse(const char *name, const char *text)
{
  coning_deck *d = NULL;
  coning_err e;
  coning_err_clear(&e);
  if (coning_deck_parse(&d, name, text, strlen(text), &e)) {
    fprintf(stderr, "parse %s: %s\n", name, e.msg);
    return NULL;
  }
  return d;
}

static coning_sweep_plan *plan_of(const char *text, coning_deck **dout)
{
  coning_deck *d = parse("plan", text);
  coning_sweep_plan *p = NULL;
  coning_err e;
  coning_err_clear(&e);
  if (d && coning_sweep_plan_parse(&p, d, U, &e)) {
    fprintf(stderr, "plan: %s\n", e.msg);
    p = NULL;
  }
  if (dout)
    *dout = d;
  else
    coning_deck_free(d);
  return p;
}

static double value(const coning_sweep_plan *p, size_t k, size_t i, char *buf,
                    size_t len)
{
  double v;
  coning_sweep_plan_value(p, k, i, buf, len, &v);
  return v;
}

static void test_grid_list(void)
{
  coning_sweep_plan *p;
  coning_deck *d = NULL;
  p = plan_of(AEC_HEAD "sweep:\n"
                       "  grid:\n"
                       "    parameters.c: {from: 1, to: 100, n: 3, scale: "
                       "log}\n"
                       "  list:\n"
                       "    initial.cone: [\"0.1 deg\", \"0.3 deg\"]\n"
                       "    parameters.stiffness: [cubic, quintic]\n"
                       "  cases:\n"
                       "    - {parameters.beta: 1.75, parameters.gamma: "
                       "0.32}\n"
                       "    - {parameters.beta: 3.5, parameters.gamma: "
                       "0.64}\n",
              &d);
  CHECK(p != NULL, "grid/list/cases plan");
  if (!p) return;
  /* 3 x 2 x 2 x 2 points, first axis slowest */
  CHECK(coning_sweep_plan_ncases(p) == 24, "ncases %zu",
        coning_sweep_plan_ncases(p));
  CHECK(coning_sweep_plan_npaths(p) == 5, "npaths %zu",
        coning_sweep_plan_npaths(p));
  char buf[256];
  /* a log grid 1, 10, 100: the middle point is exp(ln 10) to rounding */
  CHECK_REL(value(p, 0, 0, buf, sizeof buf), 1.0, 1e-15);
  CHECK_REL(value(p, 8, 0, buf, sizeof buf), 10.0, 1e-14);
  CHECK_REL(value(p, 16, 0, buf, sizeof buf), 100.0, 0);
  CHECK(strcmp(coning_sweep_plan_unit(p, 0), "N m s/rad") == 0,
        "bare numbers are in the parameter's SI unit: '%s'",
        coning_sweep_plan_unit(p, 0));
  /* strides 8, 4, 2, 1: case 5 = (c 0, cone 1, stiffness 0, cases 1) */
  coning_sweep_plan_value(p, 5, 1, buf, sizeof buf, NULL);
  CHECK(strcmp(buf, "0.3 deg") == 0, "list text '%s'", buf);
  CHECK_REL(value(p, 5, 1, buf, sizeof buf), 0.3, 0);
  CHECK(strcmp(coning_sweep_plan_unit(p, 1), "deg") == 0, "list unit");
  CHECK(!coning_sweep_plan_numeric(p, 2), "an enum list is a text column");
  coning_sweep_plan_value(p, 5, 2, buf, sizeof buf, NULL);
  CHECK(strcmp(buf, "cubic") == 0, "enum text '%s'", buf);
  coning_sweep_plan_value(p, 2, 2, buf, sizeof buf, NULL);
  CHECK(strcmp(buf, "quintic") == 0, "enum text '%s'", buf);
  CHECK_REL(value(p, 5, 3, buf, sizeof buf), 3.5, 0);
  CHECK_REL(value(p, 5, 4, buf, sizeof buf), 0.64, 0);
  CHECK_REL(value(p, 4, 4, buf, sizeof buf), 0.32, 0);
  CHECK_REL(value(p, 23, 1, buf, sizeof buf), 0.3, 0);

  /* the template has no sweep: section and the per-case analysis; case
   * decks carry the values */
  coning_deck *t = NULL, *c = NULL;
  coning_err e;
  coning_err_clear(&e);
  CHECK_OK(coning_sweep_template(p, d, "tmpl", &t, NULL, &e), &e);
  CHECK(t && !coning_deck_get(t, "sweep"), "template keeps sweep:");
  CHECK(t && strcmp(coning_node_text(coning_deck_get(t, "analysis")),
                    "simulate") == 0,
        "template analysis");
  if (t) CHECK_OK(coning_sweep_case_deck(p, t, 13, &c, &e), &e);
  if (c) {
    /* case 13 = c index 1, cone 1, stiffness 0, cases 1 */
    const char *ct = coning_node_text(coning_deck_get(c, "parameters.c"));
    CHECK(ct && fabs(strtod(ct, NULL) - 10.0) < 1e-13, "case deck c '%s'",
          ct ? ct : "(null)");
    CHECK(strcmp(coning_node_text(coning_deck_get(c, "initial.cone")),
                 "0.3 deg") == 0,
          "case deck cone");
    CHECK(strcmp(coning_node_text(coning_deck_get(c, "parameters.gamma")),
                 "0.64") == 0,
          "case deck gamma");
    /* and it resolves as a simulate case */
    coning_case cs;
    CHECK_OK(coning_case_setup(&cs, c, U, &e), &e);
    coning_case_release(&cs);
  }
  coning_deck_free(c);
  coning_deck_free(t);
  coning_sweep_plan_free(p);
  coning_deck_free(d);

  /* unit conversion between grid end points: 0.1 deg .. 0.0034906585 rad
   * = 0.2 deg, so the mid point is 0.15 deg */
  p = plan_of(AEC_HEAD "sweep:\n  grid:\n    initial.cone: {from: \"0.1 "
                       "deg\", to: \"0.00349065850398866 rad\", n: 3}\n",
              NULL);
  CHECK(p != NULL, "converted grid");
  if (p) {
    CHECK_REL(value(p, 1, 0, buf, sizeof buf), 0.15, 1e-12);
    coning_sweep_plan_value(p, 1, 0, buf, sizeof buf, NULL);
    CHECK(strstr(buf, " deg") != NULL, "grid text carries the unit: '%s'", buf);
  }
  coning_sweep_plan_free(p);
}

static void test_random(void)
{
  const char *deck =
      AEC_HEAD "sweep:\n"
               "  list:\n    initial.cone: [\"0.1 deg\", \"0.2 deg\"]\n"
               "  random:\n"
               "    parameters.rho_bar: {dist: uniform, min: 0.03, max: "
               "0.05}\n"
               "    parameters.c: {dist: normal, mean: \"20 N m s/rad\", sd: "
               "\"2 N m s/rad\", min: \"17 N m s/rad\"}\n"
               "    parameters.k3: {dist: loguniform, min: 1e9, max: 1e11}\n"
               "  samples: 2000\n  seed: 7\n";
  coning_sweep_plan *p = plan_of(deck, NULL), *q = plan_of(deck, NULL);
  CHECK(p && q, "random plans");
  if (!p || !q) return;
  const size_t S = 2000;
  CHECK(coning_sweep_plan_ncases(p) == 2 * S, "ncases");
  char buf[128];
  double su = 0, sn = 0, sn2 = 0, slog = 0, mn = INFINITY;
  int same = 1, crn = 1;
  for (size_t s = 0; s < S; s++) {
    double u = value(p, s, 1, buf, sizeof buf);
    double n = value(p, s, 2, buf, sizeof buf);
    double l = value(p, s, 3, buf, sizeof buf);
    CHECK(u >= 0.03 && u <= 0.05, "uniform draw %g out of range", u);
    CHECK(l >= 1e9 && l <= 1e11, "loguniform draw %g out of range", l);
    su += u, sn += n, sn2 += n * n, slog += log10(l);
    if (n < mn) mn = n;
    /* reproducible: another parse gives the same draws */
    if (value(q, s, 2, buf, sizeof buf) != n) same = 0;
    /* common random numbers: sample s at the second list point too */
    if (value(p, S + s, 2, buf, sizeof buf) != n) crn = 0;
  }
  CHECK(same, "draws differ between two parses of one deck");
  CHECK(crn, "sample s differs between product points");
  CHECK(mn >= 17.0, "truncated normal below its min: %g", mn);
  /* sample means within 4 standard errors: uniform sd (b-a)/sqrt(12);
   * loguniform in log10: uniform on [9, 11]; the normal truncated at
   * mean - 1.5 sd has mean mu + sd phi(1.5)/(1 - Phi(-1.5)) = 20.2775 */
  CHECK_ABS(su / S, 0.04, 4 * 0.02 / sqrt(12.0 * S));
  CHECK_ABS(slog / S, 10.0, 4 * 2.0 / sqrt(12.0 * S));
  CHECK_ABS(sn / S, 20.0 + 2.0 * 0.1295176 / (1 - 0.0668072),
            4 * 2.0 / sqrt(S));
  coning_sweep_plan_free(q);
  /* another seed, other draws */
  char *d2 = malloc(strlen(deck) + 8);
  strcpy(d2, deck);
  strstr(d2, "seed: 7")[6] = '8';
  q = plan_of(d2, NULL);
  free(d2);
  CHECK(q && value(q, 0, 2, buf, sizeof buf) != value(p, 0, 2, buf, sizeof buf),
        "seed 8 gave seed 7's draws");
  /* the hash ignores the thread count but sees the seed */
  coning_deck *da = parse("a", deck);
  char *d3 = malloc(strlen(deck) + 32);
  sprintf(d3, "%s  threads: 2\n", deck);
  coning_deck *db = parse("b", d3);
  free(d3);
  CHECK(coning_sweep_plan_hash(p, da) == coning_sweep_plan_hash(p, db),
        "threads: changed the hash");
  CHECK(q && coning_sweep_plan_hash(p, da) != coning_sweep_plan_hash(q, da),
        "another seed kept the hash");
  coning_deck_free(da);
  coning_deck_free(db);
  coning_sweep_plan_free(q);
  coning_sweep_plan_free(p);
}

/* Bad sweep sections: each message names the place and what was wanted. */
static void test_errors(void)
{
  static const struct {
    const char *sweep, *want;
  } bad[] = {
      {"  grid:\n    parameters.c: {fron: 1, to: 2, n: 3}\n",
       "plan:22:20: fron: unknown key 'fron' in a grid (did you mean "
       "'from'?)"},
      {"  grid:\n    parameters.gama: {from: 1, to: 2, n: 3}\n",
       "plan:22:22: parameters.gama: unknown key 'gama' (did you mean "
       "'gamma'?)"},
      {"  grid:\n    parameters.c: {from: 0, to: 2, n: 3, scale: log}\n",
       "a log grid needs from > 0 and to > 0"},
      {"  grid:\n    parameters.c: {from: 1, to: 2, n: 0}\n",
       "n: expected a whole number of points >= 1"},
      {"  grid:\n    parameters.c: {from: \"1 kg\", to: 2, n: 3}\n",
       "unit 'kg' is not convertible to N m s/rad"},
      {"  grid:\n    parameters.stiffness: {from: 1, to: 2, n: 3}\n",
       "a grid needs a numeric parameter"},
      {"  list:\n    parameters.c: [1, 2]\n  grid:\n    parameters.c: {from: "
       "1, to: 2, n: 2}\n",
       "parameters.c: swept twice"},
      {"  random:\n    parameters.c: {dist: uniform, min: 1, max: 2}\n",
       "random: entries need samples:"},
      {"  random:\n    parameters.c: {dist: gamma, min: 1, max: 2}\n  "
       "samples: 3\n",
       "dist: expected uniform, loguniform or normal"},
      {"  list:\n    model: [a]\n", "model: cannot be swept"},
      {"  analysis: sweep\n  list:\n    parameters.c: [1]\n",
       "expected a registered analysis other than sweep"},
      {"  lists:\n    parameters.c: [1]\n",
       "unknown key 'lists' in sweep (did you mean 'list'?)"},
      {"  seed: 3\n", "nothing to sweep"},
  };
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    char text[4096];
    snprintf(text, sizeof text, "%ssweep:\n%s", AEC_HEAD, bad[i].sweep);
    coning_deck *d = parse("plan", text);
    coning_sweep_plan *p = NULL;
    coning_err e;
    coning_err_clear(&e);
    int rc = d ? coning_sweep_plan_parse(&p, d, U, &e) : -1;
    CHECK(rc == CONING_EINPUT && strstr(e.msg, bad[i].want),
          "bad sweep %zu: rc %d, message '%s', want '%s'", i, rc, e.msg,
          bad[i].want);
    coning_sweep_plan_free(p);
    coning_deck_free(d);
  }
}

/* ---- the runner ---------------------------------------------------------- */
typedef struct {
  double *v;
  size_t ndone, order_ok;
  size_t abort_at;
} map_ctx;

static int square(void *vctx, size_t k, coning_err *err)
{
  map_ctx *x = vctx;
  if (k % 7 == 3) return coning_errf(err, CONING_ENUMERIC, "case %zu fails", k);
  x->v[k] = (double)k * (double)k;
  return CONING_OK;
}

static int on_done(void *vctx, size_t k, int status, const coning_err *ce,
                   coning_err *err)
{
  map_ctx *x = vctx;
  x->ndone++;
  if (status != CONING_OK &&
      !(status == CONING_ENUMERIC && strstr(ce->msg, "fails")))
    x->order_ok = 0;
  if (x->abort_at && k == x->abort_at)
    return coning_errf(err, CONING_EIO, "stop at %zu", k);
  return CONING_OK;
}

typedef struct {
  int calls;
  double last;
  int monotone, eta;
} prog;

static void on_progress(void *vctx, double frac, const char *what)
{
  prog *g = vctx;
  if (frac < g->last) g->monotone = 0;
  g->last = frac;
  g->calls++;
  if (strstr(what, "ETA") && strstr(what, "cases")) g->eta++;
}

static void test_map(void)
{
  enum { N = 200 };
  double v[N];
  int st[N];
  unsigned char skip[N];
  map_ctx x = {v, 0, 1, 0};
  for (size_t k = 0; k < N; k++)
    v[k] = -1, skip[k] = k % 10 == 0;
  prog g = {0, 0.0, 1, 0};
  coning_sweep_opts o = {2, skip, on_done, on_progress, &g, "t", NULL};
  coning_err e;
  coning_err_clear(&e);
  CHECK_OK(coning_sweep_map(N, square, &x, &o, st, &e), &e);
  size_t bad = 0;
  for (size_t k = 0; k < N; k++) {
    if (skip[k])
      bad += st[k] != -1 || v[k] != -1;
    else if (k % 7 == 3)
      bad += st[k] != CONING_ENUMERIC;
    else
      bad += st[k] != CONING_OK || v[k] != (double)(k * k);
  }
  CHECK(bad == 0, "%zu cases wrong", bad);
  CHECK(x.ndone == N - N / 10 && x.order_ok, "done called %zu times", x.ndone);
  /* progress once per case run, in order, ending at 1, with an ETA */
  CHECK(g.calls == N - N / 10 && g.monotone && g.last == 1.0 &&
            g.eta == g.calls,
        "progress: %d calls, last %g", g.calls, g.last);
  o.progress = NULL;
  /* a failing done callback stops the run with its error */
  x.ndone = 0;
  x.abort_at = 57;
  o.nthreads = 1;
  o.skip = NULL;
  int rc = coning_sweep_map(N, square, &x, &o, st, &e);
  CHECK(rc == CONING_EIO && strstr(e.msg, "stop at 57") && x.ndone == 58,
        "abort: rc %d '%s' after %zu", rc, e.msg, x.ndone);
}

/* ---- whole sweeps ---------------------------------------------------------
 */
static const char *run_deck =
    AEC_HEAD "sweep:\n"
             "  run:\n    t_end: \"40 s\"\n    dt_out: \"0.5 s\"\n"
             "    plots: false\n    rate_window: 2\n"
             "  list:\n    initial.cone: [\"0.1 deg\", \"2 rad\", \"1 deg\"]\n"
             "  grid:\n    parameters.c: {from: 5, to: 40, n: 3, scale: log}\n"
             "  results: [coning_rate_start, cone_final, nutation_period]\n";

static char *slurp(const char *path)
{
  FILE *f = fopen(path, "rb");
  if (!f) return NULL;
  fseek(f, 0, SEEK_END);
  long n = ftell(f);
  fseek(f, 0, SEEK_SET);
  char *s = malloc((size_t)n + 1);
  if (s && fread(s, 1, (size_t)n, f) != (size_t)n) n = 0;
  if (s) s[n] = '\0';
  fclose(f);
  return s;
}

static int run_sweep(const char *dir, int threads, int resume, double *nres,
                     double *nfail, coning_err *e)
{
  coning_deck *d = parse("run", run_deck);
  coning_case c;
  int rc = coning_case_setup(&c, d, U, e);
  if (rc) {
    coning_deck_free(d);
    return rc;
  }
  coning_outdir *o = coning_outdir_alloc(dir, e);
  coning_summary *s = coning_summary_alloc();
  coning_job job;
  memset(&job, 0, sizeof job);
  job.c = &c;
  job.out = o;
  job.summary = s;
  job.nthreads = threads;
  job.resume = resume;
  rc = coning_job_run(&job, e);
  cJSON *r = coning_summary_results(s);
  cJSON *a = cJSON_GetObjectItem(r, "nresumed"),
        *b = cJSON_GetObjectItem(r, "nfailed");
  *nres = a ? cJSON_GetObjectItem(a, "value")->valuedouble : NAN;
  *nfail = b ? cJSON_GetObjectItem(b, "value")->valuedouble : NAN;
  coning_summary_free(s);
  coning_outdir_free(o);
  coning_case_release(&c);
  coning_deck_free(d);
  return rc;
}

/* No output directory: the table lands in the summary (library callers). */
static void test_no_out(void)
{
  coning_deck *d = parse("run", run_deck);
  coning_case c;
  coning_err e;
  coning_err_clear(&e);
  CHECK_OK(coning_case_setup(&c, d, U, &e), &e);
  coning_summary *s = coning_summary_alloc();
  coning_job job;
  memset(&job, 0, sizeof job);
  job.c = &c;
  job.summary = s;
  job.nthreads = 2;
  CHECK_OK(coning_job_run(&job, &e), &e);
  cJSON *r = coning_summary_results(s);
  cJSON *a = cJSON_GetObjectItem(r, "case.cone_final");
  cJSON *vals = a && cJSON_IsObject(a) ? a->child : a;
  /* whatever the array's layout, it holds 9 cases */
  int n = 0;
  for (cJSON *it = vals; it; it = it->next)
    if (cJSON_IsArray(it)) n = cJSON_GetArraySize(it);
  if (a && cJSON_IsArray(a)) n = cJSON_GetArraySize(a);
  CHECK(n == 9, "case.cone_final has %d entries", n);
  coning_summary_free(s);
  coning_case_release(&c);
  coning_deck_free(d);
}

static void test_run(void)
{
  char d1[256], d2[256], path[512];
  snprintf(d1, sizeof d1, "%s/sweep_test_t1", CONING_BINARY_DIR);
  snprintf(d2, sizeof d2, "%s/sweep_test_t2", CONING_BINARY_DIR);
  coning_err e;
  coning_err_clear(&e);
  double nres, nfail;
  CHECK_OK(run_sweep(d1, 1, 0, &nres, &nfail, &e), &e);
  CHECK(nfail == 3, "the three '2 rad' cases must fail (out of range): %g",
        nfail);
  CHECK_OK(run_sweep(d2, 2, 0, &nres, &nfail, &e), &e);
  snprintf(path, sizeof path, "%s/results.csv", d1);
  char *a = slurp(path);
  snprintf(path, sizeof path, "%s/results.csv", d2);
  char *b = slurp(path);
  /* bit-identical: rows in case order, each case independent */
  CHECK(a && b && strcmp(a, b) == 0, "results.csv differs with 2 threads");
  /* and with more threads than cores (3 on the 2-core machine: a different
   * assignment of cases to threads and completion order) */
  char d3[256];
  snprintf(d3, sizeof d3, "%s/sweep_test_t3", CONING_BINARY_DIR);
  CHECK_OK(run_sweep(d3, 3, 0, &nres, &nfail, &e), &e);
  snprintf(path, sizeof path, "%s/results.csv", d3);
  char *b3 = slurp(path);
  CHECK(a && b3 && strcmp(a, b3) == 0, "results.csv differs with 3 threads");
  free(b3);
  /* failed rows carry the binder's message; the sweep went on */
  CHECK(a && strstr(a, "3,2 rad,5,failed,nan,nan,nan,\"input: "
                       "sweep_case.yaml:--set: initial.cone: expected a value "
                       "in [0, 1] rad, got 2 rad\"\n"),
        "failed case row:\n%s", a ? a : "(null)");
  /* "2 rad" among degrees: the cone column is the value texts */
  CHECK(a && strstr(a, "case,initial.cone,parameters.c_N_m_s_per_rad,"
                       "status,coning_rate_start_1_per_s,cone_final_deg,"
                       "nutation_period_s,error\n"),
        "header:\n%s", a ? a : "");
  /* a torn journal: keep the header and 4 records, then half a line; the
   * resumed sweep computes the other 5 and writes the same results.csv */
  snprintf(path, sizeof path, "%s/%s", d2, CONING_SWEEP_JOURNAL);
  char *j = slurp(path);
  char *p = j;
  for (int i = 0; p && i < 5; i++)
    p = strchr(p, '\n') + 1;
  if (p) {
    FILE *f = fopen(path, "wb");
    fwrite(j, 1, (size_t)(p - j), f);
    fputs("{\"case\":7,\"ok\":tr", f); /* torn by a kill */
    fclose(f);
  }
  free(j);
  snprintf(path, sizeof path, "%s/results.csv", d2);
  remove(path);
  CHECK_OK(run_sweep(d2, 2, 1, &nres, &nfail, &e), &e);
  CHECK(nres == 4, "resumed %g cases, want 4", nres);
  char *c = slurp(path);
  CHECK(a && c && strcmp(a, c) == 0, "resumed results.csv differs");
  /* the journal is whole again: a second resume recomputes nothing */
  CHECK_OK(run_sweep(d2, 2, 1, &nres, &nfail, &e), &e);
  CHECK(nres == 9, "second resume read %g records, want 9", nres);
  /* a journal of another sweep is refused */
  snprintf(path, sizeof path, "%s/%s", d2, CONING_SWEEP_JOURNAL);
  FILE *f = fopen(path, "wb");
  fputs("{\"coning_sweep\":\"0.1.0\",\"hash\":\"0123456789abcdef\","
        "\"ncases\":9}\n",
        f);
  fclose(f);
  int rc = run_sweep(d2, 2, 1, &nres, &nfail, &e);
  CHECK(rc == CONING_EINPUT && strstr(e.msg, "written by a different sweep"),
        "foreign journal: rc %d '%s'", rc, e.msg);
  free(a);
  free(b);
  free(c);
}

int main(void)
{
  coning_init();
  coning_err e;
  U = coning_units_alloc(&e);
  if (!U) {
    fprintf(stderr, "units: %s\n", e.msg);
    return 1;
  }
  test_grid_list();
  test_random();
  test_errors();
  test_map();
  test_run();
  test_no_out();
  coning_units_free(U);
  return check_report("sweep");
}
