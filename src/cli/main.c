/* src/cli/main.c -- the coning command: a thin layer over libconing.
 *
 *   coning run DECK --out DIR [--set path=value]... [--quiet]
 *                   [--threads N] [--resume]
 *   coning check DECK [--set path=value]...
 *   coning models [NAME]      coning analyses      coning version
 *
 * Exit status: 0 ok, 2 bad input (nothing written), 3 numerical failure
 * (what was computed is kept), 4 I/O or internal error, 64 usage. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <cjson/cJSON.h>
#include "coning/coning.h"
#include "coning/clock.h"
#ifdef CONING_HAVE_MPI
#include <mpi.h>
#endif

static void usage(FILE *f)
{
  fputs("usage: coning run DECK --out DIR [--set path.to.key=value]... "
        "[--quiet] [--threads N] [--resume]\n"
        "         (--set 'path=[a, b]' sets a list)\n"
        "       coning check DECK [--set path.to.key=value]...\n"
        "       coning models [NAME | --brief]\n"
        "       coning analyses\n"
        "       coning version\n",
        f);
}

typedef struct {
  double t0, last;
  int tty;
} progress_state;

static void progress(void *vp, double frac, const char *what)
{
  progress_state *s = vp;
  double t = coning_clock();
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
static int cmd_models(const char *name)
{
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

static int cmd_analyses(void)
{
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
  /* models takes one NAME or --brief; the others nothing: anything more is
   * refused, not ignored */
  const int nmax = !strcmp(cmd, "models") ? 1 : info ? 0 : argc;
  if (argc - 2 > nmax || (nmax == 1 && argc == 3 && argv[2][0] == '-' &&
                          strcmp(argv[2], "--brief"))) {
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
  if (!strcmp(cmd, "analyses")) return cmd_analyses();
  if (strcmp(cmd, "run") && strcmp(cmd, "check")) {
    fprintf(stderr, "coning: unknown command \"%s\"\n", cmd);
    usage(stderr);
    return 64;
  }
  const char *deck = NULL, *outdir = NULL;
  char **sets = calloc((size_t)argc, sizeof *sets);
  int nsets = 0, quiet = 0, threads = 0, resume = 0;
  for (int i = 2; i < argc; i++) {
    const char *a = argv[i];
    if (!strcmp(a, "--out") && i + 1 < argc)
      outdir = argv[++i];
    else if (!strncmp(a, "--out=", 6))
      outdir = a + 6;
    else if (!strcmp(a, "--set") && i + 1 < argc)
      sets[nsets++] = argv[++i];
    else if (!strncmp(a, "--set=", 6))
      sets[nsets++] = (char *)a + 6;
    else if (!strcmp(a, "--quiet") || !strcmp(a, "-q"))
      quiet = 1;
    else if (!strcmp(a, "--resume"))
      resume = 1;
    else if (!strcmp(a, "--threads") && i + 1 < argc)
      threads = atoi(argv[++i]);
    else if (a[0] == '-') {
      fprintf(stderr, "coning: unknown option \"%s\"\n", a);
      usage(stderr);
      free(sets);
      return 64;
    } else if (!deck)
      deck = a;
    else {
      fprintf(stderr, "coning: more than one deck given (\"%s\")\n", a);
      free(sets);
      return 64;
    }
  }
  if (!deck || (!strcmp(cmd, "run") && !outdir)) {
    usage(stderr);
    free(sets);
    return 64;
  }
  int rank = 0, mpi = 0;
#ifdef CONING_HAVE_MPI
  if (getenv("OMPI_COMM_WORLD_SIZE") || getenv("PMI_SIZE")) {
    MPI_Init(&argc, &argv);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    mpi = 1;
  }
#endif
  coning_err err;
  coning_err_clear(&err);
  coning_units *u = NULL;
  coning_deck *d = NULL;
  coning_case c;
  memset(&c, 0, sizeof c);
  coning_outdir *out = NULL;
  coning_summary *sum = NULL;
  int rc = load_case(deck, sets, nsets, &u, &d, &c, &err);
  if (rc) goto finish;

  if (!strcmp(cmd, "check")) {
    printf("deck %s: model %s, analysis %s\n", deck, c.model->name,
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

  if (!(out = coning_outdir_alloc(outdir, &err)) ||
      !(sum = coning_summary_alloc())) {
    rc = out ? coning_errf(&err, CONING_ENOMEM, "out of memory") : err.code;
    goto finish;
  }
  coning_summary_case(sum, &c);
  progress_state ps = {coning_clock(), 0, isatty(2)};
  coning_job job = {.c = &c,
                    .out = out,
                    .summary = sum,
                    .progress = !quiet && ps.tty && rank == 0 ? progress : NULL,
                    .progress_ctx = &ps,
                    .nthreads = threads,
                    .resume = resume,
                    .mpi = mpi};
  double t0 = coning_clock();
  rc = coning_job_run(&job, &err);
  if (job.progress) fputs("\n", stderr);
  cJSON *js = coning_summary_json(sum);
  cJSON_AddNumberToObject(js, "wall_s", coning_clock() - t0);
  cJSON_AddStringToObject(js, "status", rc ? coning_err_name(rc) : "ok");
  if (rc) cJSON_AddStringToObject(js, "error", err.msg);
  if (rank == 0) {
    coning_err werr;
    if (coning_summary_write(sum, out, "summary.json", &werr) && !rc) {
      err = werr;
      rc = werr.code;
    }
    if (!quiet)
      fprintf(stderr, "coning: %s %s -> %s/ (summary.json%s)\n",
              c.analysis->name, rc ? "stopped" : "done", outdir,
              rc == CONING_ENUMERIC ? "; results up to the failure kept" : "");
  }
finish:
  if (rc) fprintf(stderr, "coning: error: %s\n", err.msg);
  coning_summary_free(sum);
  coning_outdir_free(out);
  coning_case_release(&c);
  coning_deck_free(d);
  coning_units_free(u);
  free(sets);
#ifdef CONING_HAVE_MPI
  if (mpi) MPI_Finalize();
#endif
  return coning_err_exit_status(rc);
}
