/* src/cli/main.c -- the coning command: a thin layer over libconing.
 *
 *   coning run DECK --out DIR [--set path=value]... [--quiet]
 *                   [--threads N] [--resume] [--max-output SIZE]
 *   coning check DECK [--set path=value]...
 *   coning models [NAME | --brief | --json]   coning analyses [--json]
 *   coning version
 *
 * Exit status: 0 ok, 2 bad input (the output directory untouched), 3
 * numerical failure (what was computed is kept), 4 I/O or internal error,
 * 64 usage, 128 + N ended by signal N (130 SIGINT, 143 SIGTERM: what was
 * complete is kept, summary.json says "interrupted"). */
#include <ctype.h>
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include <cjson/cJSON.h>
#include "coning/coning.h"
#include "coning/clock.h"
#include "core/mpi_impl.h"
#include "core/plugin.h"

static void usage(FILE *f)
{
  fputs("usage: coning run DECK --out DIR [--set path.to.key=value]... "
        "[--quiet] [--threads N] [--resume] [--max-output SIZE]\n"
        "                   [--netcdf] [--progress plain|json|tty|none] "
        "[--shard I/N]\n"
        "         (--set 'path=[a, b]' sets a list)\n"
        "       coning merge DECK --out DIR SHARD_DIR... (the --out of every "
        "--shard run)\n"
        "       coning check DECK [--set path.to.key=value]...\n"
        "       coning models [NAME | --brief | --json]\n"
        "       coning analyses [--json]\n"
        "       coning version\n",
        f);
}

/* --progress: how progress is shown. TTY: one line redrawn on a terminal
 * (the default there); PLAIN and JSON: a line per second at most, and the
 * last (100 %), for logs, notebooks and job schedulers; NONE: nothing (the
 * default when stderr is not a terminal). */
enum { PROGRESS_NONE = 0, PROGRESS_TTY, PROGRESS_PLAIN, PROGRESS_JSON };

typedef struct {
  double t0, last;
  int tty;
  int mode;         /* PROGRESS_* */
  double last_frac; /* the last line printed, to print 100 % once */
} progress_state;

static void progress_line(progress_state *s, double t, double frac,
                          const char *what)
{
  const double el = t - s->t0;
  const double eta = frac > 0 ? el * (1 - frac) / frac : -1;
  if (s->mode == PROGRESS_PLAIN) {
    /* key=value, the free text last (it holds spaces) */
    if (eta >= 0)
      fprintf(stderr,
              "progress fraction=%.4f elapsed_s=%.3f eta_s=%.3f "
              "what=%s\n",
              frac, el, eta, what);
    else
      fprintf(stderr, "progress fraction=%.4f elapsed_s=%.3f eta_s=- what=%s\n",
              frac, el, what);
  } else {
    cJSON *o = cJSON_CreateObject();
    cJSON_AddStringToObject(o, "event", "progress");
    cJSON_AddStringToObject(o, "what", what);
    cJSON_AddNumberToObject(o, "fraction", frac);
    cJSON_AddNumberToObject(o, "elapsed_s", el);
    if (eta >= 0)
      cJSON_AddNumberToObject(o, "eta_s", eta);
    else
      cJSON_AddNullToObject(o, "eta_s");
    char *txt = cJSON_PrintUnformatted(o);
    if (txt) fprintf(stderr, "%s\n", txt);
    cJSON_free(txt);
    cJSON_Delete(o);
  }
  fflush(stderr);
}

static void progress(void *vp, double frac, const char *what)
{
  progress_state *s = vp;
  double t = coning_clock();
  if (s->mode == PROGRESS_PLAIN || s->mode == PROGRESS_JSON) {
    if (frac >= 1.0 ? s->last_frac >= 1.0 : t - s->last < 1.0) return;
    s->last = t, s->last_frac = frac;
    progress_line(s, t, frac, what);
    return;
  }
  if (t - s->last < 0.2 && frac < 1.0) return;
  s->last = t;
  const double el = t - s->t0;
  if (frac > 0)
    fprintf(stderr, "\r%s: %5.1f%%  elapsed %.1f s  ETA %.1f s   ", what,
            100 * frac, el, el * (1 - frac) / frac);
  else /* no rate yet to estimate from */
    fprintf(stderr, "\r%s: %5.1f%%  elapsed %.1f s  ETA -       ", what,
            100 * frac, el);
  fflush(stderr);
}

static const char *type_name(const coning_param *q)
{
  switch (q->type) {
  case CONING_REAL:
    return "real";
  case CONING_INT:
    return "int";
  case CONING_BOOL:
    return "bool";
  case CONING_ENUM:
    return q->choices;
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

/* The k-th name of an enum's "a|b|c", up to its '|'. */
static const char *choice(const coning_param *q, int k)
{
  const char *c = q->choices;
  for (int j = 0; j < k && strchr(c, '|'); j++)
    c = strchr(c, '|') + 1;
  return c;
}

static void print_rows(const coning_param *t, size_t n, int section,
                       int indent);

/* A record parameter's kinds, each with its fields, below its row. */
static void print_kinds(const coning_param *q, int indent)
{
  for (size_t k = 0; k < q->nkinds; k++) {
    const coning_record_kind *rk = &q->kinds[k];
    if (q->tag)
      printf("%*s%s: %s -- %s\n", indent + 4, "", q->tag, rk->name, rk->doc);
    else
      printf("%*s%s -- fields:\n", indent + 4, "", rk->doc);
    print_rows(rk->fields, rk->nfields, CONING_SEC_FIELD, indent + 6);
  }
}

static void print_rows(const coning_param *t, size_t n, int section, int indent)
{
  for (size_t i = 0; i < n; i++) {
    const coning_param *q = &t[i];
    if (q->section != section) continue;
    char def[64];
    if (q->type == CONING_REAL)
      snprintf(def, sizeof def,
               isnan(q->def)
                   ? (q->flags & CONING_F_DERIVED_OK ? "optional" : "required")
                   : "%g",
               q->def);
    else if (q->type == CONING_VEC || q->type == CONING_STR)
      snprintf(def, sizeof def, "-");
    else if (q->type == CONING_RECORDS)
      snprintf(def, sizeof def, "<= %zu", q->maxlen);
    else if (q->type == CONING_RECORD)
      snprintf(def, sizeof def, "optional");
    else if (q->type == CONING_ENUM) {
      const char *c = choice(q, (int)q->def);
      snprintf(def, sizeof def, "%.*s", (int)strcspn(c, "|"), c);
    } else if (q->type == CONING_BOOL)
      snprintf(def, sizeof def, "%s", q->def != 0 ? "true" : "false");
    else
      snprintf(def, sizeof def, "%g", q->def);
    const int w = 16 - (indent - 4) > 8 ? 16 - (indent - 4) : 8;
    printf("%*s%-*s %-12s %-10s %-10s %s\n", indent, "", w, q->key,
           strcmp(q->unit, "1") ? q->unit : "-",
           q->type == CONING_ENUM ? "choice" : type_name(q), def, q->doc);
    if (q->type == CONING_ENUM)
      printf("%*s%-*s one of %s\n", indent, "", w, "", q->choices);
    if (q->type == CONING_RECORD || q->type == CONING_RECORDS)
      print_kinds(q, indent);
  }
}

static void print_table(const coning_param *t, size_t n, int section,
                        const char *head)
{
  int any = 0;
  for (size_t i = 0; i < n && !any; i++)
    any = t[i].section == section;
  if (!any) return;
  printf("  %s:\n", head);
  print_rows(t, n, section, 4);
}

/* `coning models`: every model with its parameters (units, meanings);
 * `--brief`: one line each; NAME: that model, with derived quantities and
 * outputs too. */
/* `--json`: the catalogue as data (coning_models_json, the Python
 * package's coning.models()) */
static int print_json(char *text)
{
  if (!text) {
    fprintf(stderr, "coning: out of memory\n");
    return 4;
  }
  fputs(text, stdout);
  putchar('\n');
  coning_free(text);
  return 0;
}

static int cmd_models(const char *name)
{
  if (name && !strcmp(name, "--json")) return print_json(coning_models_json());
  const int brief = name && !strcmp(name, "--brief");
  if (brief) name = NULL;
  for (const coning_model *const *m = coning_models(); *m; m++) {
    if (name && strcmp(name, (*m)->name)) continue;
    printf("%s  (%s)\n  %s\n", (*m)->name, (*m)->cite, (*m)->doc);
    if (brief) continue;
    printf("    %-16s %-12s %-10s %-10s %s\n", "key", "SI unit", "type",
           "default", "meaning");
    print_table((*m)->params, (*m)->nparams, CONING_SEC_PARAM, "parameters");
    print_table((*m)->params, (*m)->nparams, CONING_SEC_INITIAL, "initial");
    if (!name) {
      putchar('\n');
      continue;
    }
    if ((*m)->nderived) printf("  derived:\n");
    for (size_t i = 0; i < (*m)->nderived; i++)
      printf("    %-16s %-12s %s\n", (*m)->derived[i].name,
             (*m)->derived[i].unit, (*m)->derived[i].doc);
    if ((*m)->noutputs) printf("  outputs:\n");
    for (size_t i = 0; i < (*m)->noutputs; i++) {
      const coning_quantity *q = &(*m)->outputs[i];
      printf("    %-16s %-12s %s\n", q->name, *q->disp ? q->disp : q->unit,
             q->doc);
    }
    return 0;
  }
  if (name) {
    fprintf(stderr, "coning: unknown model \"%s\" (see `coning models`)\n",
            name);
    return 2;
  }
  printf("`coning models NAME` adds a model's derived quantities and outputs;"
         " `coning models --brief` lists names only.\n");
  return 0;
}

static int cmd_analyses(const char *opt)
{
  if (opt) return print_json(coning_analyses_json());
  for (const coning_analysis *const *a = coning_analyses(); *a; a++) {
    printf("%s  (%s)\n  %s%s%s\n", (*a)->name, (*a)->cite ? (*a)->cite : "",
           (*a)->doc, (*a)->models ? "\n  models: " : "",
           (*a)->models ? (*a)->models : "");
    print_table((*a)->settings, (*a)->nsettings, CONING_SEC_SETTINGS, "run");
  }
  return 0;
}

static void print_value_rows(const coning_param *t, size_t n, int section,
                             const void *base, int indent);

static void print_value_rows(const coning_param *t, size_t n, int section,
                             const void *base, int indent)
{
  const char *b = base;
  for (size_t i = 0; i < n; i++) {
    const coning_param *q = &t[i];
    if (q->section != section) continue;
    const char *u = strcmp(q->unit, "1") ? q->unit : "";
    const int w = 18 - (indent - 2) > 8 ? 18 - (indent - 2) : 8;
    switch (q->type) {
    case CONING_REAL: {
      const double v = *(const double *)(b + q->offset);
      if (isnan(v)) /* an optional parameter left out */
        printf("%*s%-*s = (not given)\n", indent, "", w, q->key);
      else
        printf("%*s%-*s = %-.10g %s\n", indent, "", w, q->key, v, u);
      break;
    }
    case CONING_INT:
    case CONING_BOOL:
      printf("%*s%-*s = %d\n", indent, "", w, q->key,
             *(const int *)(b + q->offset));
      break;
    case CONING_ENUM: {
      const char *c = choice(q, *(const int *)(b + q->offset));
      printf("%*s%-*s = %.*s\n", indent, "", w, q->key, (int)strcspn(c, "|"),
             c);
      break;
    }
    case CONING_STR:
      printf("%*s%-*s = %s\n", indent, "", w, q->key, b + q->offset);
      break;
    case CONING_VEC: {
      size_t cnt = *(const size_t *)(b + q->count_offset);
      printf("%*s%-*s = [", indent, "", w, q->key);
      for (size_t j = 0; j < cnt; j++)
        printf("%s%.10g", j ? ", " : "", ((const double *)(b + q->offset))[j]);
      printf("] %s\n", u);
      break;
    }
    case CONING_RECORD:
    case CONING_RECORDS: {
      const size_t cnt = *(const size_t *)(b + q->count_offset);
      if (!cnt) printf("%*s%-*s = (none)\n", indent, "", w, q->key);
      for (size_t j = 0; j < cnt; j++) {
        const void *r = coning_record_at(q, base, j);
        const coning_record_kind *k = coning_record_kind_of(q, r);
        if (q->type == CONING_RECORDS)
          printf("%*s%s[%zu]%s%s:\n", indent, "", q->key, j, q->tag ? " " : "",
                 q->tag && k ? k->name : "");
        else
          printf("%*s%s%s%s:\n", indent, "", q->key, q->tag ? " " : "",
                 q->tag && k ? k->name : "");
        if (k)
          print_value_rows(k->fields, k->nfields, CONING_SEC_FIELD, r,
                           indent + 2);
      }
      break;
    }
    }
  }
}

static void print_values(const coning_param *t, size_t n, int section,
                         const void *base, const char *head)
{
  int any = 0;
  for (size_t i = 0; i < n && !any; i++)
    any = t[i].section == section;
  if (!any) return;
  printf("%s:\n", head);
  print_value_rows(t, n, section, base, 2);
}

static int load_case(const char *path, char **sets, int nsets, coning_units **u,
                     coning_deck **d, coning_case *c, coning_err *err)
{
  if (!(*u = coning_units_alloc(err))) return err->code;
  if (coning_deck_load(d, path, err)) return err->code;
  for (int i = 0; i < nsets; i++)
    if (coning_deck_set(*d, sets[i], err)) return err->code;
  return coning_case_setup(c, *d, *u, err);
}

/* ---- the command line ----------------------------------------------------
 * Every option is checked whole: "--threads 3x" was 3, "abc", "-1" and "0"
 * meant all cores and 99999999999 wrapped to 1215752191; "--set" with no
 * value said "unknown option". */

typedef struct {
  const char *cmd, *deck, *outdir;
  char **sets;
  int nsets, quiet, threads, resume, netcdf;
  int progress;       /* PROGRESS_*, or -1: not given */
  int shard, nshards; /* --shard I/N; nshards 0: not given */
  const char **merge; /* coning merge: the shards' directories */
  char *cmdline;      /* for report.html's provenance */
  size_t nmerge;
  unsigned long long max_output;
  int max_output_given;
} cli_args;

static int usage_error(const char *fmt, const char *a, const char *b)
{
  fputs("coning: ", stderr);
  fprintf(stderr, fmt, a, b);
  fputc('\n', stderr);
  usage(stderr);
  return 64;
}

/* The value of option `opt` at argv[*i] ("--opt VALUE" or "--opt=VALUE"),
 * or NULL if argv[*i] is not that option. *missing: it is, without value. */
static const char *opt_value(int argc, char **argv, int *i, const char *opt,
                             int *missing)
{
  const char *a = argv[*i];
  const size_t l = strlen(opt);
  *missing = 0;
  if (strncmp(a, opt, l)) return NULL;
  if (a[l] == '=') {
    if (!a[l + 1]) *missing = 1;
    return a + l + 1;
  }
  if (a[l]) return NULL; /* "--outdir" is not "--out" */
  if (*i + 1 >= argc || !strncmp(argv[*i + 1], "--", 2)) {
    *missing = 1;
    return a + l;
  }
  return argv[++*i];
}

static int parse_args(int argc, char **argv, cli_args *a)
{
  const int run = !strcmp(a->cmd, "run") || !strcmp(a->cmd, "merge");
  for (int i = 2; i < argc; i++) {
    const char *arg = argv[i], *v;
    int missing;
    if ((v = opt_value(argc, argv, &i, "--out", &missing))) {
      if (missing)
        return usage_error("%s needs a value (the output directory)", "--out",
                           "");
      if (a->outdir)
        return usage_error("--out given twice (\"%s\", \"%s\")", a->outdir, v);
      a->outdir = v;
    } else if ((v = opt_value(argc, argv, &i, "--set", &missing))) {
      if (missing)
        return usage_error("%s needs a value (path.to.key=value)", "--set", "");
      a->sets[a->nsets++] = (char *)v;
    } else if ((v = opt_value(argc, argv, &i, "--threads", &missing))) {
      char *end;
      errno = 0;
      long n = missing ? 0 : strtol(v, &end, 10);
      if (missing || !isdigit((unsigned char)v[0]) || *end || errno || n < 1 ||
          n > 4096)
        return usage_error("--threads: expected a whole number of threads "
                           "from 1 to 4096 (leave it out for all cores), "
                           "got \"%s\"%s",
                           missing ? "" : v, "");
      a->threads = (int)n;
    } else if ((v = opt_value(argc, argv, &i, "--max-output", &missing))) {
      if (missing || coning_parse_bytes(v, &a->max_output))
        return usage_error("--max-output: expected a size such as 2G, 500M "
                           "or 3e9 (bytes), or none, got \"%s\"%s",
                           missing ? "" : v, "");
      a->max_output_given = 1;
    } else if ((v = opt_value(argc, argv, &i, "--shard", &missing))) {
      char *e1 = NULL, *e2 = NULL;
      errno = 0;
      long si = missing ? -1 : strtol(v, &e1, 10);
      long sn = (!missing && *e1 == '/') ? strtol(e1 + 1, &e2, 10) : 0;
      if (missing || !isdigit((unsigned char)v[0]) || *e1 != '/' ||
          !isdigit((unsigned char)e1[1]) || *e2 || errno || sn < 1 ||
          sn > 1000000)
        return usage_error("--shard: expected I/N, shard I (0 to N-1) of N "
                           "(e.g. --shard 0/3), got \"%s\"%s",
                           missing ? "" : v, "");
      if (si >= sn)
        return usage_error("--shard %s: the shard index is out of range: "
                           "shards of a split into N are numbered 0 to N-1%s",
                           v, "");
      a->shard = (int)si, a->nshards = (int)sn;
    } else if ((v = opt_value(argc, argv, &i, "--progress", &missing))) {
      if (missing || (strcmp(v, "plain") && strcmp(v, "json") &&
                      strcmp(v, "tty") && strcmp(v, "none")))
        return usage_error("--progress: expected plain, json, tty or none, "
                           "got \"%s\"%s",
                           missing ? "" : v, "");
      a->progress = !strcmp(v, "plain")  ? PROGRESS_PLAIN
                    : !strcmp(v, "json") ? PROGRESS_JSON
                    : !strcmp(v, "tty")  ? PROGRESS_TTY
                                         : PROGRESS_NONE;
    } else if (!strcmp(arg, "--quiet") || !strcmp(arg, "-q")) {
      a->quiet = 1;
    } else if (!strcmp(arg, "--resume")) {
      a->resume = 1;
    } else if (!strcmp(arg, "--netcdf")) {
      a->netcdf = 1;
    } else if (arg[0] == '-' && arg[1]) {
      return usage_error("unknown option \"%s\"%s", arg, "");
    } else if (!a->deck) {
      a->deck = arg;
    } else if (!strcmp(a->cmd, "merge")) {
      a->merge[a->nmerge++] = arg;
    } else {
      return usage_error("more than one deck given (\"%s\", \"%s\")", a->deck,
                         arg);
    }
  }
  if (!a->deck) return usage_error("no deck given%s%s", "", "");
  if (!strcmp(a->cmd, "merge") && (!a->nmerge || a->nshards || a->resume))
    return usage_error("merge: expected coning merge DECK --out DIR "
                       "SHARD_DIR... (the --out of every `coning run DECK "
                       "--shard I/N`)%s%s",
                       a->nmerge ? ", without --shard or --resume" : "", "");
  if (run && !a->outdir)
    return usage_error("run needs --out DIR (the output directory)%s%s", "",
                       "");
  if (!run && (a->outdir || a->resume || a->threads || a->max_output_given ||
               a->netcdf || a->nshards || a->progress >= 0))
    return usage_error("check takes only a deck and --set (%s%s is for run)",
                       a->outdir          ? "--out"
                       : a->resume        ? "--resume"
                       : a->threads       ? "--threads"
                       : a->netcdf        ? "--netcdf"
                       : a->nshards       ? "--shard"
                       : a->progress >= 0 ? "--progress"
                                          : "--max-output",
                       "");
  return 0;
}

/* ---- signals -------------------------------------------------------------
 * The handler only writes the signal's number into a pipe (async-signal
 * safe); a watcher thread reads it, asks the job to stop (job->cancel:
 * sweeps stop between cases) and gives it a grace period. A job still
 * running then is ended from the watcher: the open temporaries removed,
 * the files already complete kept, a summary saying "interrupted" with
 * what was computed (the case, the progress reached), the manifest; then
 * _exit(128 + signal). A second signal skips the grace. */

enum { GRACE_MS = 2000 };

static int sig_pipe_w = -1; /* the CLI's one global: a handler has no
                               argument */

static void on_signal(int sig)
{
  const unsigned char b = (unsigned char)sig;
  const int saved = errno;
  ssize_t r = write(sig_pipe_w, &b, 1);
  (void)r;
  errno = saved;
}

typedef struct {
  pthread_mutex_t mu;
  double frac;
  char what[160];
} progress_seen;

typedef struct {
  int fd[2];
  pthread_t th;
  int started, caught; /* caught: bits of SIGINT, SIGTERM, SIGHUP */
  volatile int cancel;
  int signo;
  coning_outdir *out; /* NULL: nothing to finish (check, rank > 0) */
  const char *outdir;
  char *snapshot; /* summary JSON of the case, made before the run */
  double t0, t_sig;
  progress_seen *seen;
} watcher;

static const char *sig_name(int s)
{
  return s == SIGINT ? "SIGINT" : s == SIGTERM ? "SIGTERM" : "SIGHUP";
}

/* "interrupted by SIGINT after 3.2 s at 45.0% (simulate)" */
static void interrupted_text(watcher *w, char *buf, size_t len, double *frac)
{
  char what[160] = "";
  double f = -1;
  if (w->seen) {
    pthread_mutex_lock(&w->seen->mu);
    f = w->seen->frac;
    snprintf(what, sizeof what, "%s", w->seen->what);
    pthread_mutex_unlock(&w->seen->mu);
  }
  if (f >= 0)
    snprintf(buf, len, "interrupted by %s after %.1f s, at %.1f%% (%s)",
             sig_name(w->signo), w->t_sig - w->t0, 100 * f, what);
  else
    snprintf(buf, len, "interrupted by %s after %.1f s (no progress reported)",
             sig_name(w->signo), w->t_sig - w->t0);
  *frac = f;
}

static void force_end(watcher *w)
{
  char msg[300];
  double f;
  interrupted_text(w, msg, sizeof msg, &f);
  if (w->out && coning_outdir_begun(w->out)) {
    cJSON *js = w->snapshot ? cJSON_Parse(w->snapshot) : NULL;
    if (!js) js = cJSON_CreateObject();
    cJSON_AddNumberToObject(js, "wall_s", coning_clock() - w->t0);
    cJSON_AddStringToObject(js, "status", "interrupted");
    cJSON_AddStringToObject(js, "error", msg);
    cJSON *it = cJSON_AddObjectToObject(js, "interrupted");
    cJSON_AddStringToObject(it, "signal", sig_name(w->signo));
    if (f >= 0) cJSON_AddNumberToObject(it, "fraction_done", f);
    cJSON_AddStringToObject(it, "doc",
                            "the run was ended by a signal before its "
                            "analysis returned: the files in manifest.json "
                            "were complete; no result of the analysis is in "
                            "this summary");
    char *text = cJSON_Print(js);
    cJSON_Delete(js);
    coning_err e;
    coning_err_clear(&e);
    if (text) {
      size_t n = strlen(text);
      char *t2 = realloc(text, n + 2);
      if (t2) text = t2, text[n] = '\n', text[n + 1] = '\0';
    }
    int rc = coning_outdir_interrupt(w->out, "summary.json", text, &e);
    free(text);
    fprintf(stderr, "\nconing: %s; %s -> %s/ (summary.json, manifest.json)\n",
            msg, rc ? e.msg : "files complete before it kept", w->outdir);
  } else {
    fprintf(stderr, "\nconing: %s\n", msg);
  }
  fflush(stderr);
  _exit(128 + w->signo);
}

static int read_byte(int fd, unsigned char *b)
{
  for (;;) {
    ssize_t r = read(fd, b, 1);
    if (r == 1) return 0;
    if (r < 0 && errno == EINTR) continue;
    return -1;
  }
}

static void *watch(void *vp)
{
  watcher *w = vp;
  unsigned char b;
  if (read_byte(w->fd[0], &b) || b == 0) return NULL; /* the job ended */
  w->signo = b;
  w->t_sig = coning_clock();
  __atomic_store_n(&w->cancel, 1, __ATOMIC_RELAXED);
  if (!w->out) fprintf(stderr, "\nconing: %s: stopping\n", sig_name(b));
  struct pollfd p = {w->fd[0], POLLIN, 0};
  int r;
  while ((r = poll(&p, 1, GRACE_MS)) < 0 && errno == EINTR) {
  }
  if (r > 0 && read_byte(w->fd[0], &b) == 0 && b == 0)
    return NULL; /* the job stopped in time: main writes the summary */
  force_end(w);  /* the grace ran out, or a second signal */
  return NULL;
}

static int watch_start(watcher *w)
{
  if (pipe(w->fd)) return -1;
  fcntl(w->fd[1], F_SETFL, O_NONBLOCK); /* a handler never blocks */
  sig_pipe_w = w->fd[1];
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  /* a signal ignored when we started stays ignored: nohup's SIGHUP, and
   * SIGINT of a background job of a non-interactive shell */
  const int sigs[3] = {SIGINT, SIGTERM, SIGHUP};
  for (int i = 0; i < 3; i++) {
    struct sigaction old;
    if (sigaction(sigs[i], NULL, &old) == 0 && old.sa_handler == SIG_IGN)
      continue;
    sigaction(sigs[i], &sa, NULL);
    w->caught |= 1 << i;
  }
  if (pthread_create(&w->th, NULL, watch, w)) return -1;
  w->started = 1;
  return 0;
}

/* The job has returned: end the watcher (it may be ending the process). */
static void watch_stop(watcher *w)
{
  if (!w->started) return;
  const unsigned char b = 0;
  ssize_t r = write(w->fd[1], &b, 1);
  (void)r;
  pthread_join(w->th, NULL);
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = SIG_DFL;
  const int sigs[3] = {SIGINT, SIGTERM, SIGHUP};
  for (int i = 0; i < 3; i++)
    if (w->caught & (1 << i)) sigaction(sigs[i], &sa, NULL);
  sig_pipe_w = -1;
  close(w->fd[0]);
  close(w->fd[1]);
  w->started = 0;
}

/* ---- progress: shown on a terminal, always remembered (for the
 * "interrupted" summary) ----------------------------------------------------
 */

typedef struct {
  progress_state show;
  int print;
  progress_seen seen;
} progress_both;

static void progress_cb(void *vp, double frac, const char *what)
{
  progress_both *p = vp;
  pthread_mutex_lock(&p->seen.mu);
  p->seen.frac = frac;
  snprintf(p->seen.what, sizeof p->seen.what, "%s", what);
  pthread_mutex_unlock(&p->seen.mu);
  if (p->print) progress(&p->show, frac, what);
}

/* ---- coning run ------------------------------------------------------------
 */

static int cmd_run(cli_args *a, const coning_ranks *ranks, coning_case *c,
                   int *signo_out, coning_err *err)
{
  const int mpi = ranks != NULL, rank = ranks ? ranks->rank : 0,
            size = ranks ? ranks->size : 1;
  const char *an = c->analysis->name;
  /* the sweep and statistics analyses journal their cases and resume;
   * both split their cases across ranks */
  const int is_sweep = !strcmp(an, "sweep"),
            is_stats = !strcmp(an, "statistics");
  if ((a->nshards || a->nmerge) && !is_sweep)
    return coning_errf(err, CONING_EINPUT,
                       "%s splits a sweep's cases; analysis \"%s\" is one "
                       "run (only analysis: sweep has cases to split)",
                       a->nmerge ? "merge" : "--shard", an);
  if (a->resume && !is_sweep && !is_stats)
    return coning_errf(err, CONING_EINPUT,
                       "--resume continues a killed sweep; analysis \"%s\" "
                       "has nothing to resume (run it again without "
                       "--resume)",
                       an);
  if (mpi && size > 1 && !is_sweep && !is_stats)
    return coning_errf(err, CONING_EINPUT,
                       "analysis \"%s\" runs in one process: under mpirun "
                       "with %d ranks each would run it whole into %s (only "
                       "sweep and statistics split their cases across "
                       "ranks)",
                       an, size, a->outdir);
  const unsigned long long limit =
      a->max_output_given ? a->max_output : CONING_OUTPUT_LIMIT_DEFAULT;
  char how[200], b1[32], b2[32], at[600];
  const double est = coning_case_output_estimate(c, how, sizeof how);
  if (limit && est > (double)limit)
    return coning_errf(
        err, CONING_EINPUT,
        "%s: run.dt_out: the run would write about %s (%s), more than the "
        "output limit %s: raise it with --max-output (e.g. --max-output %s, "
        "or none), or write fewer samples",
        coning_deck_where_path(c->deck, "run.dt_out", at, sizeof at),
        coning_format_bytes(est, b1, sizeof b1), how,
        coning_format_bytes((double)limit, b2, sizeof b2),
        est < 1e12 ? "2T" : "none");

  coning_outdir *out = coning_outdir_alloc(a->outdir, err);
  coning_summary *sum = coning_summary_alloc();
  int rc = CONING_OK;
  if (!out || !sum) {
    rc = out ? coning_errf(err, CONING_ENOMEM, "out of memory") : err->code;
    goto done;
  }
  coning_outdir_set_limit(out, limit);
  coning_outdir_set_units(out, c->units);
  if (a->netcdf)
    coning_outdir_set_formats(out,
                              coning_outdir_formats(out) | CONING_OUT_NETCDF);
  if ((rc = coning_case_protect_inputs(out, c, err))) goto done;
  /* all input checked: only now is the directory touched */
  if (rank == 0) rc = coning_outdir_begin(out, err);
  if (mpi) { /* every rank stops if rank 0 could not take the directory */
    const int any = ranks->bcast(ranks->ctx, rc);
    if (any && !rc)
      rc = coning_errf(err, any, "%s: rank 0 could not take the directory",
                       a->outdir);
  }
  if (rc) goto done;
  coning_summary_case(sum, c);

  progress_both pb;
  memset(&pb, 0, sizeof pb);
  pthread_mutex_init(&pb.seen.mu, NULL);
  pb.seen.frac = -1;
  pb.show = (progress_state){coning_clock(), 0, isatty(2), 0, -1};
  pb.show.mode = a->progress >= 0 ? a->progress
                 : pb.show.tty    ? PROGRESS_TTY
                                  : PROGRESS_NONE;
  /* --quiet silences the terminal line, not progress asked for by name */
  pb.print = pb.show.mode != PROGRESS_NONE && rank == 0 &&
             !(a->quiet && pb.show.mode == PROGRESS_TTY && a->progress < 0);
  pb.show.tty = pb.show.mode == PROGRESS_TTY;
  watcher w;
  memset(&w, 0, sizeof w);
  w.out = rank == 0 ? out : NULL;
  w.outdir = a->outdir;
  w.snapshot = cJSON_PrintUnformatted(coning_summary_json(sum));
  w.t0 = coning_clock();
  w.seen = &pb.seen;
  if (watch_start(&w))
    fprintf(stderr, "coning: warning: no signal handling (%s)\n",
            strerror(errno));
  coning_job job = {.c = c,
                    .out = out,
                    .summary = sum,
                    .progress = rank == 0 ? progress_cb : NULL,
                    .progress_ctx = &pb,
                    .nthreads = a->threads,
                    .resume = a->resume,
                    .shard = a->shard,
                    .nshards = a->nshards,
                    .merge = a->merge,
                    .nmerge = a->nmerge,
                    .ranks = ranks,
                    .cancel = &w.cancel};
  const double t0 = coning_clock();
  rc = coning_job_run(&job, err);
  watch_stop(&w); /* from here on no signal ends the run under us */
  free(w.snapshot);
  if (pb.print && pb.show.mode == PROGRESS_TTY) fputs("\n", stderr);
  int signo = w.signo;
  if (signo && rc == CONING_EINTR) {
    char msg[300];
    double f;
    interrupted_text(&w, msg, sizeof msg, &f);
    char was[CONING_ERR_MSG];
    snprintf(was, sizeof was, "%s", err->msg);
    coning_errf(err, CONING_EINTR, "%s; %s", msg, was);
  }
  pthread_mutex_destroy(&pb.seen.mu);
  if (rank != 0) goto done;
  if (rc == CONING_EINPUT) {
    /* an input error found by the analysis itself: the directory as it
     * was, byte for byte (README) */
    coning_outdir_abandon(out);
    goto done;
  }
  cJSON *js = coning_summary_json(sum);
  cJSON_AddNumberToObject(js, "wall_s", coning_clock() - t0);
  cJSON_AddStringToObject(js, "status", rc ? coning_err_name(rc) : "ok");
  if (rc) cJSON_AddStringToObject(js, "error", err->msg);
  coning_err werr;
  coning_err_clear(&werr);
  int wrc =
      coning_report_write(out, c, js, a->cmdline, coning_clock() - t0, &werr);
  if (!wrc) wrc = coning_summary_write(sum, out, "summary.json", &werr);
  if (!wrc)
    wrc = coning_outdir_finish(out, rc ? coning_err_name(rc) : "ok", &werr);
  else
    coning_outdir_finish(out, rc ? coning_err_name(rc) : "io", NULL);
  if (wrc && !rc) {
    *err = werr;
    rc = werr.code;
  }
  if (!a->quiet)
    fprintf(stderr, "coning: %s %s -> %s/ (summary.json%s)\n", an,
            rc == CONING_EINTR ? "interrupted"
            : rc               ? "stopped"
                               : "done",
            a->outdir,
            rc == CONING_ENUMERIC ? "; results up to the failure kept"
            : rc == CONING_EINTR  ? "; cases finished are journaled: "
                                    "continue with --resume"
                                  : "");
  *signo_out = signo;
done:
  coning_summary_free(sum);
  coning_outdir_free(out); /* abandons a run begun and not finished */
  return rc;
}

int main(int argc, char **argv)
{
  coning_init();
  if (argc < 2) {
    usage(stderr);
    return 64;
  }
  const char *cmd = argv[1];
  const int info = !strcmp(cmd, "version") || !strcmp(cmd, "--version") ||
                   !strcmp(cmd, "help") || !strcmp(cmd, "--help") ||
                   !strcmp(cmd, "-h") || !strcmp(cmd, "analyses");
  /* models takes one NAME, --brief or --json; analyses --json; the others
   * nothing: anything more is refused, not ignored */
  const int models = !strcmp(cmd, "models"), an = !strcmp(cmd, "analyses");
  const int nmax = models || an ? 1 : info ? 0 : argc;
  if (argc - 2 > nmax ||
      (nmax == 1 && argc == 3 && argv[2][0] == '-' &&
       strcmp(argv[2], "--json") && (an || strcmp(argv[2], "--brief"))) ||
      (an && argc == 3 && strcmp(argv[2], "--json"))) {
    fprintf(stderr, "coning: %s: unexpected argument \"%s\"\n", cmd,
            argv[2 + (argc - 2 > nmax ? nmax : 0)]);
    usage(stderr);
    return 64;
  }
  if (!strcmp(cmd, "version") || !strcmp(cmd, "--version")) {
    printf("coning %s\n", coning_version());
    return 0;
  }
  if (!strcmp(cmd, "help") || !strcmp(cmd, "--help") || !strcmp(cmd, "-h")) {
    usage(stdout);
    return 0;
  }
  if (!strcmp(cmd, "models")) return cmd_models(argc > 2 ? argv[2] : NULL);
  if (!strcmp(cmd, "analyses")) return cmd_analyses(argc > 2 ? argv[2] : NULL);
  if (strcmp(cmd, "run") && strcmp(cmd, "check") && strcmp(cmd, "merge")) {
    fprintf(stderr, "coning: unknown command \"%s\"\n", cmd);
    usage(stderr);
    return 64;
  }
  cli_args a;
  memset(&a, 0, sizeof a);
  a.cmd = cmd;
  a.progress = -1;
  a.sets = calloc((size_t)argc, sizeof *a.sets);
  a.merge = calloc((size_t)argc, sizeof *a.merge);
  if (!a.sets || !a.merge) return 4;
  size_t cl = 1;
  for (int i = 0; i < argc; i++)
    cl += strlen(argv[i]) + 3;
  if (!(a.cmdline = calloc(cl, 1))) return 4;
  for (int i = 0; i < argc; i++) {
    /* quoted where a shell would split or expand it */
    const int q = !argv[i][0] || strpbrk(argv[i], " \t\"'$*?[]{}()<>|&;");
    strcat(a.cmdline, i ? " " : "");
    strcat(a.cmdline, q ? "'" : "");
    strcat(a.cmdline, argv[i]);
    strcat(a.cmdline, q ? "'" : "");
  }
  int urc = parse_args(argc, argv, &a);
  if (urc) {
    free(a.sets);
    free(a.merge);
    free(a.cmdline);
    return urc;
  }
  coning_err err;
  coning_err_clear(&err);
  /* MPI only under mpirun, from libconing_mpi: a plain run or check maps
   * no libmpi (start-up time, issue 15) */
  coning_ranks ranks_mpi, *ranks = NULL;
  coning_mpi_stop_fn mpi_stop = NULL;
  if (getenv("OMPI_COMM_WORLD_SIZE") || getenv("PMI_SIZE")) {
    void *start = NULL, *stop = NULL;
    if (!coning_plugin_symbol(CONING_MPI_LIBRARY, "coning_mpi_start", &start,
                              &err) &&
        !coning_plugin_symbol(CONING_MPI_LIBRARY, "coning_mpi_stop", &stop,
                              &err)) {
      if (((coning_mpi_start_fn)start)(&argc, &argv, &ranks_mpi) == 0) {
        ranks = &ranks_mpi;
        mpi_stop = (coning_mpi_stop_fn)stop;
      }
    }
    coning_err_clear(&err); /* without MPI: the sweep refuses (sweep.c) */
  }
  const int rank = ranks ? ranks->rank : 0;
  coning_units *u = NULL;
  coning_deck *d = NULL;
  coning_case c;
  memset(&c, 0, sizeof c);
  int signo = 0;
  int rc = load_case(a.deck, a.sets, a.nsets, &u, &d, &c, &err);
  if (rc) goto finish;

  if (!strcmp(cmd, "check")) {
    printf("deck %s: model %s, analysis %s\n", a.deck, c.model->name,
           c.analysis->name);
    print_values(c.model->params, c.model->nparams, CONING_SEC_PARAM, c.p,
                 "parameters (SI)");
    print_values(c.model->params, c.model->nparams, CONING_SEC_INITIAL, c.p,
                 "initial (SI)");
    print_values(c.analysis->settings, c.analysis->nsettings,
                 CONING_SEC_SETTINGS, c.s, "run (SI)");
    if (c.model->nderived) printf("derived (SI):\n");
    for (size_t i = 0; i < c.model->nderived; i++) {
      const coning_quantity *q = &c.model->derived[i];
      printf("  %-18s = %-.10g %s\n", q->name,
             *(const double *)((const char *)c.p + q->offset),
             strcmp(q->unit, "1") ? q->unit : "");
    }
    printf("ok\n");
    goto finish;
  }
  rc = cmd_run(&a, ranks, &c, &signo, &err);

finish:
  if (rc && (rank == 0 || rc != CONING_EINTR))
    fprintf(stderr, "coning: error: %s\n", err.msg);
  coning_case_release(&c);
  coning_deck_free(d);
  coning_units_free(u);
  free(a.sets);
  free(a.merge);
  free(a.cmdline);
  if (mpi_stop) mpi_stop();
  if (rc == CONING_EINTR && signo) return 128 + signo;
  return coning_err_exit_status(rc);
}
