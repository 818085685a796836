/* sweep_plan.c: the cases a deck's `sweep:` section describes (grids,
 * lists, explicit case points, Monte Carlo draws), and each case as a full
 * deck. Syntax and numbering: include/coning/sweep.h, docs/sweep.md. */
#include <ctype.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include "coning/sweep.h"

enum { AX_GRID = 0, AX_LIST, AX_CASES };
enum { D_UNIFORM = 0, D_LOGUNIFORM, D_NORMAL };
enum { UNIT_MAX = 64 };

typedef struct {
  char *path;
  char unit[UNIT_MAX]; /* unit of the numeric column / of generated texts */
  int numeric;
  int random; /* index into the random draws + 1, or 0 */
} pathinfo;

typedef struct {
  int kind;
  size_t n;      /* points */
  size_t npaths; /* paths of this axis (AX_CASES: several) */
  size_t path0;  /* first path's index in plan->paths */
  char **text;   /* n * npaths */
  double *num;   /* n * npaths */
  size_t stride; /* product-index stride */
} axis;

struct coning_sweep_plan {
  char analysis[64];
  int threads;
  unsigned long seed;
  size_t samples;
  axis *ax;
  size_t nax;
  pathinfo *paths;
  size_t npaths;
  size_t nrandom;
  double *draws; /* samples * nrandom, in path units */
  size_t nproduct, ncases;
  char **results; /* NULL-terminated or NULL */
};

static char *dupstr(const char *s)
{
  size_t n = strlen(s) + 1;
  char *d = malloc(n);
  if (d) memcpy(d, s, n);
  return d;
}

void coning_sweep_plan_free(coning_sweep_plan *p)
{
  if (!p) return;
  for (size_t a = 0; a < p->nax; a++) {
    axis *x = &p->ax[a];
    if (x->text)
      for (size_t i = 0; i < x->n * x->npaths; i++)
        free(x->text[i]);
    free(x->text);
    free(x->num);
  }
  free(p->ax);
  for (size_t i = 0; i < p->npaths; i++)
    free(p->paths[i].path);
  free(p->paths);
  free(p->draws);
  if (p->results)
    for (size_t i = 0; p->results[i]; i++)
      free(p->results[i]);
  free(p->results);
  free(p);
}

/* ---- small helpers ------------------------------------------------------ */

static int where_err(const coning_deck *d, const coning_node *n,
                     coning_err *err, int code, const char *key,
                     const char *msg)
{
  char w[256];
  coning_node_where(d, n, w, sizeof w);
  return coning_errf(err, code, "%s: %s: %s", w, key, msg);
}

/* Split "0.3 deg" into 0.3 and "deg"; returns 1 if text starts with a
 * number and the rest is a unit (or nothing), else 0. */
static int split_number(const char *text, double *v, char *unit, size_t len)
{
  char *end;
  while (isspace((unsigned char)*text))
    text++;
  if (!*text) return 0;
  double x = strtod(text, &end);
  if (end == text) return 0;
  while (isspace((unsigned char)*end))
    end++;
  size_t m = strlen(end);
  while (m > 0 && isspace((unsigned char)end[m - 1]))
    m--;
  if (m >= len) return 0;
  /* a unit starts with a letter, '%' or a degree sign: "1e5x3" is no number */
  if (m > 0 && !(isalpha((unsigned char)end[0]) || end[0] == '%' ||
                 (unsigned char)end[0] >= 0x80))
    return 0;
  memcpy(unit, end, m);
  unit[m] = '\0';
  *v = x;
  return 1;
}

/* The parameter a path names (parameters.X, initial.X, run.X), or NULL for
 * a path into another section. Unknown keys of those sections are errors. */
static int path_param(const coning_deck *d, const coning_node *at,
                      const char *analysis, const char *path,
                      const coning_param **out, coning_err *err)
{
  *out = NULL;
  const coning_param *tab = NULL;
  size_t n = 0;
  int sec = -1;
  const char *key = NULL;
  if (strncmp(path, "parameters.", 11) == 0 ||
      strncmp(path, "initial.", 8) == 0) {
    const char *mname = coning_node_text(coning_deck_get(d, "model"));
    const coning_model *m = mname ? coning_model_find(mname) : NULL;
    if (!m) return CONING_OK; /* case setup reports the model */
    tab = m->params;
    n = m->nparams;
    sec = path[0] == 'p' ? CONING_SEC_PARAM : CONING_SEC_INITIAL;
    key = strchr(path, '.') + 1;
  } else if (strncmp(path, "run.", 4) == 0) {
    const coning_analysis *a = coning_analysis_find(analysis);
    if (!a) return CONING_OK;
    tab = a->settings;
    n = a->nsettings;
    sec = CONING_SEC_SETTINGS;
    key = path + 4;
  } else if (strcmp(path, "model") == 0 || strcmp(path, "analysis") == 0 ||
             strncmp(path, "sweep", 5) == 0) {
    return where_err(d, at, err, CONING_EINPUT, path,
                     "cannot be swept (sweep parameters, initial conditions, "
                     "run settings or analysis-specific sections)");
  } else {
    return CONING_OK;
  }
  const coning_param *q = coning_param_find(tab, n, sec, key);
  if (!q && strpbrk(key, ".[")) /* a field of a record: rotors[0].C */
    q = coning_deck_param_at(d, path, tab, n, sec);
  if (q) {
    *out = q;
    return CONING_OK;
  }
  const char **names = calloc(n + 1, sizeof *names);
  size_t k = 0;
  if (names)
    for (size_t i = 0; i < n; i++)
      if (tab[i].section == sec) names[k++] = tab[i].key;
  const char *near = names ? coning_nearest(key, names) : NULL;
  char msg[256];
  if (near)
    snprintf(msg, sizeof msg, "unknown key '%s' (did you mean '%s'?)", key,
             near);
  else
    snprintf(msg, sizeof msg, "unknown key '%s'", key);
  free(names);
  return where_err(d, at, err, CONING_EINPUT, path, msg);
}

/* Read a scalar "number [unit]" as a value in `unit` (the unit of the first
 * end point; "" = the parameter's SI unit). */
static int read_number(const coning_deck *d, const coning_node *n,
                       const char *key, const coning_units *u,
                       const coning_param *q, char *unit, size_t ulen,
                       int first, double *v, coning_err *err)
{
  const char *t = coning_node_text(n);
  char un[UNIT_MAX];
  double x;
  if (!t || !split_number(t, &x, un, sizeof un))
    return where_err(d, n, err, CONING_EINPUT, key,
                     "expected a number with an optional unit");
  if (first) {
    if (strlen(un) >= ulen)
      return where_err(d, n, err, CONING_EINPUT, key, "unit too long");
    strcpy(unit, un);
    *v = x;
  } else if (strcmp(un, unit) == 0) {
    *v = x;
  } else {
    /* convert to the first end point's unit; a bare number is SI */
    const char *si = q && q->unit ? q->unit : "1";
    const char *from = un[0] ? un : si, *to = unit[0] ? unit : si;
    coning_err e;
    coning_err_clear(&e);
    if (coning_units_convert(u, x, from, to, v, &e) != CONING_OK) {
      char msg[CONING_ERR_MSG];
      snprintf(msg, sizeof msg, "cannot convert '%s' to '%s': %.400s", from, to,
               e.msg);
      return where_err(d, n, err, CONING_EINPUT, key, msg);
    }
  }
  if (q && first && unit[0] && !coning_units_compatible(u, unit, q->unit)) {
    char msg[256];
    snprintf(msg, sizeof msg, "unit '%s' is not convertible to %s", unit,
             q->unit);
    return where_err(d, n, err, CONING_EINPUT, key, msg);
  }
  if (!isfinite(*v))
    return where_err(d, n, err, CONING_EINPUT, key, "expected a finite number");
  return CONING_OK;
}

static int add_path(coning_sweep_plan *p, const coning_deck *d,
                    const coning_node *at, const char *path, coning_err *err)
{
  for (size_t i = 0; i < p->npaths; i++)
    if (strcmp(p->paths[i].path, path) == 0)
      return where_err(d, at, err, CONING_EINPUT, path,
                       "swept twice (each path may appear in one axis only)");
  pathinfo *np = realloc(p->paths, (p->npaths + 1) * sizeof *np);
  if (!np) return coning_errf(err, CONING_ENOMEM, "sweep: out of memory");
  p->paths = np;
  memset(&np[p->npaths], 0, sizeof *np);
  if (!(np[p->npaths].path = dupstr(path)))
    return coning_errf(err, CONING_ENOMEM, "sweep: out of memory");
  p->npaths++;
  return CONING_OK;
}

static axis *add_axis(coning_sweep_plan *p, int kind, size_t n, size_t npaths,
                      coning_err *err)
{
  axis *na = realloc(p->ax, (p->nax + 1) * sizeof *na);
  if (!na) {
    coning_errf(err, CONING_ENOMEM, "sweep: out of memory");
    return NULL;
  }
  p->ax = na;
  axis *x = &na[p->nax++];
  memset(x, 0, sizeof *x);
  x->kind = kind;
  x->n = n;
  x->npaths = npaths;
  x->path0 = p->npaths;
  size_t cells = n * npaths > 0 ? n * npaths : 1;
  x->text = calloc(cells, sizeof *x->text);
  x->num = calloc(cells, sizeof *x->num);
  if (!x->text || !x->num) {
    coning_errf(err, CONING_ENOMEM, "sweep: out of memory");
    return NULL;
  }
  return x;
}

static char *format_value(double v, const char *unit)
{
  char buf[128];
  if (unit[0])
    snprintf(buf, sizeof buf, "%.17g %s", v, unit);
  else
    snprintf(buf, sizeof buf, "%.17g", v);
  return dupstr(buf);
}

static int is_numeric_param(const coning_param *q)
{
  return !q || q->type == CONING_REAL || q->type == CONING_INT;
}

/* Display unit of a numeric column: the unit given, else the SI one. */
static void column_unit(pathinfo *pi, const coning_param *q, const char *given)
{
  const char *un = given[0] ? given : (q && q->unit ? q->unit : "");
  if (strcmp(un, "1") == 0) un = "";
  snprintf(pi->unit, sizeof pi->unit, "%s", un);
}

/* ---- the sections ------------------------------------------------------ */

static int check_keys(const coning_deck *d, const coning_node *map,
                      const char *what, const char *const *names,
                      coning_err *err)
{
  for (size_t i = 0; i < coning_node_size(map); i++) {
    const char *k = coning_node_key(map, i);
    int ok = 0;
    for (size_t j = 0; names[j]; j++)
      if (strcmp(k, names[j]) == 0) ok = 1;
    if (!ok) {
      const char *near = coning_nearest(k, names);
      char msg[256];
      if (near)
        snprintf(msg, sizeof msg, "unknown key '%s' in %s (did you mean '%s'?)",
                 k, what, near);
      else
        snprintf(msg, sizeof msg, "unknown key '%s' in %s", k, what);
      return where_err(d, coning_node_keynode(map, i), err, CONING_EINPUT, k,
                       msg);
    }
  }
  return CONING_OK;
}

static int parse_grid(coning_sweep_plan *p, const coning_deck *d,
                      const coning_units *u, const char *path,
                      const coning_node *spec, coning_err *err)
{
  static const char *const keys[] = {"from", "to", "n", "scale", NULL};
  const coning_param *q;
  char key[300];
  snprintf(key, sizeof key, "sweep.grid.%s", path);
  if (coning_node_kind_of(spec) != CONING_NODE_MAP)
    return where_err(d, spec, err, CONING_EINPUT, key,
                     "expected a map { from, to, n, scale: linear|log }");
  int rc = check_keys(d, spec, "a grid", keys, err);
  if (rc) return rc;
  if ((rc = path_param(d, spec, p->analysis, path, &q, err))) return rc;
  if (!is_numeric_param(q))
    return where_err(d, spec, err, CONING_EINPUT, key,
                     "a grid needs a numeric parameter (use list: for "
                     "choices)");
  const coning_node *nf = coning_node_get(spec, "from"),
                    *nt = coning_node_get(spec, "to"),
                    *nn = coning_node_get(spec, "n"),
                    *ns = coning_node_get(spec, "scale");
  if (!nf || !nt || !nn)
    return where_err(d, spec, err, CONING_EINPUT, key,
                     "a grid needs from, to and n");
  char unit[UNIT_MAX] = "";
  double a, b;
  if ((rc = read_number(d, nf, "from", u, q, unit, sizeof unit, 1, &a, err)) ||
      (rc = read_number(d, nt, "to", u, q, unit, sizeof unit, 0, &b, err)))
    return rc;
  const char *tn = coning_node_text(nn);
  char *end = NULL;
  long n = tn ? strtol(tn, &end, 10) : 0;
  if (!tn || *end || n < 1 || n > 100000000L)
    return where_err(d, nn, err, CONING_EINPUT, "n",
                     "expected a whole number of points >= 1");
  int logs = 0;
  if (ns) {
    const char *ts = coning_node_text(ns);
    if (ts && strcmp(ts, "log") == 0)
      logs = 1;
    else if (!ts || strcmp(ts, "linear") != 0)
      return where_err(d, ns, err, CONING_EINPUT, "scale",
                       "expected linear or log");
  }
  if (logs && !(a > 0 && b > 0))
    return where_err(d, spec, err, CONING_EINPUT, key,
                     "a log grid needs from > 0 and to > 0");
  if ((rc = add_path(p, d, spec, path, err))) return rc;
  axis *x = add_axis(p, AX_GRID, (size_t)n, 1, err);
  if (!x) return err->code;
  x->path0 = p->npaths - 1;
  pathinfo *pi = &p->paths[x->path0];
  pi->numeric = 1;
  column_unit(pi, q, unit);
  for (long i = 0; i < n; i++) {
    double f = n > 1 ? (double)i / (double)(n - 1) : 0.0;
    /* a (b/a)^f keeps round values round (1..100: 10 exactly, not
     * exp(log 10) = 10.000000000000002) */
    double v = logs ? a * pow(b / a, f) : a + (b - a) * f;
    if (i == 0) v = a;
    if (i == n - 1 && n > 1) v = b; /* end points exactly as given */
    if (q && q->type == CONING_INT) v = nearbyint(v);
    x->num[i] = v;
    if (!(x->text[i] = format_value(v, unit)))
      return coning_errf(err, CONING_ENOMEM, "sweep: out of memory");
  }
  return CONING_OK;
}

/* Fill column i of axis x from scalar texts; numeric if all are numbers in
 * one unit. */
static int fill_texts(coning_sweep_plan *p, axis *x, size_t col,
                      const coning_param *q, const coning_deck *d,
                      const coning_node *const *nodes, const char *key,
                      coning_err *err)
{
  pathinfo *pi = &p->paths[x->path0 + col];
  int numeric = is_numeric_param(q);
  char unit0[UNIT_MAX] = "";
  for (size_t i = 0; i < x->n; i++) {
    const coning_node *n = nodes[i];
    const char *t = coning_node_text(n);
    if (!t)
      return where_err(d, n, err, CONING_EINPUT, key,
                       "expected a scalar value");
    size_t idx = i * x->npaths + col;
    if (!(x->text[idx] = dupstr(t)))
      return coning_errf(err, CONING_ENOMEM, "sweep: out of memory");
    char un[UNIT_MAX];
    double v;
    if (numeric && split_number(t, &v, un, sizeof un)) {
      if (i == 0) strcpy(unit0, un);
      if (strcmp(un, unit0) != 0) numeric = 0;
      x->num[idx] = v;
    } else {
      numeric = 0;
    }
  }
  pi->numeric = numeric;
  if (numeric)
    column_unit(pi, q, unit0);
  else
    for (size_t i = 0; i < x->n; i++)
      x->num[i * x->npaths + col] = NAN;
  return CONING_OK;
}

static int parse_list(coning_sweep_plan *p, const coning_deck *d,
                      const char *path, const coning_node *spec,
                      coning_err *err)
{
  const coning_param *q;
  char key[300];
  snprintf(key, sizeof key, "sweep.list.%s", path);
  if (coning_node_kind_of(spec) != CONING_NODE_SEQ ||
      coning_node_size(spec) == 0)
    return where_err(d, spec, err, CONING_EINPUT, key,
                     "expected a non-empty sequence of values");
  int rc = path_param(d, spec, p->analysis, path, &q, err);
  if (rc || (rc = add_path(p, d, spec, path, err))) return rc;
  size_t n = coning_node_size(spec);
  axis *x = add_axis(p, AX_LIST, n, 1, err);
  if (!x) return err->code;
  x->path0 = p->npaths - 1;
  const coning_node **nodes = calloc(n, sizeof *nodes);
  if (!nodes) return coning_errf(err, CONING_ENOMEM, "sweep: out of memory");
  for (size_t i = 0; i < n; i++)
    nodes[i] = coning_node_item(spec, i);
  rc = fill_texts(p, x, 0, q, d, nodes, key, err);
  free(nodes);
  return rc;
}

static int parse_cases(coning_sweep_plan *p, const coning_deck *d,
                       const coning_node *seq, coning_err *err)
{
  if (coning_node_kind_of(seq) != CONING_NODE_SEQ || coning_node_size(seq) == 0)
    return where_err(d, seq, err, CONING_EINPUT, "sweep.cases",
                     "expected a non-empty sequence of maps {path: value}");
  const coning_node *first = coning_node_item(seq, 0);
  size_t n = coning_node_size(seq);
  if (coning_node_kind_of(first) != CONING_NODE_MAP ||
      coning_node_size(first) == 0)
    return where_err(d, first, err, CONING_EINPUT, "sweep.cases",
                     "expected a map {path: value}");
  size_t np = coning_node_size(first);
  for (size_t i = 0; i < n; i++) {
    const coning_node *m = coning_node_item(seq, i);
    int same =
        coning_node_kind_of(m) == CONING_NODE_MAP && coning_node_size(m) == np;
    for (size_t j = 0; same && j < np; j++)
      same = coning_node_get(m, coning_node_key(first, j)) != NULL;
    if (!same)
      return where_err(d, m, err, CONING_EINPUT, "sweep.cases",
                       "every case must set the same paths as the first");
  }
  size_t base = p->npaths;
  for (size_t j = 0; j < np; j++) {
    int rc = add_path(p, d, coning_node_keynode(first, j),
                      coning_node_key(first, j), err);
    if (rc) return rc;
  }
  axis *x = add_axis(p, AX_CASES, n, np, err);
  if (!x) return err->code;
  x->path0 = base;
  const coning_node **nodes = calloc(n, sizeof *nodes);
  if (!nodes) return coning_errf(err, CONING_ENOMEM, "sweep: out of memory");
  int rc = CONING_OK;
  for (size_t j = 0; j < np && !rc; j++) {
    const char *path = coning_node_key(first, j);
    const coning_param *q;
    rc = path_param(d, coning_node_keynode(first, j), p->analysis, path, &q,
                    err);
    for (size_t i = 0; i < n && !rc; i++)
      nodes[i] = coning_node_get(coning_node_item(seq, i), path);
    if (!rc) rc = fill_texts(p, x, j, q, d, nodes, path, err);
  }
  free(nodes);
  return rc;
}

typedef struct {
  int dist;
  double a, b;   /* uniform/loguniform: min, max; normal: mean, sd */
  double lo, hi; /* normal truncation */
} distspec;

static int parse_random(coning_sweep_plan *p, const coning_deck *d,
                        const coning_units *u, const char *path,
                        const coning_node *spec, distspec *ds, coning_err *err)
{
  static const char *const keys[] = {"dist", "min", "max", "mean", "sd", NULL};
  const coning_param *q;
  char key[300];
  snprintf(key, sizeof key, "sweep.random.%s", path);
  if (coning_node_kind_of(spec) != CONING_NODE_MAP)
    return where_err(d, spec, err, CONING_EINPUT, key,
                     "expected a map { dist: uniform|loguniform|normal, ... }");
  int rc = check_keys(d, spec, "a distribution", keys, err);
  if (rc || (rc = path_param(d, spec, p->analysis, path, &q, err))) return rc;
  if (!is_numeric_param(q) || (q && q->type == CONING_INT))
    return where_err(d, spec, err, CONING_EINPUT, key,
                     "random draws need a real-valued parameter");
  const coning_node *nd = coning_node_get(spec, "dist");
  const char *dn = nd ? coning_node_text(nd) : "uniform";
  if (!dn) dn = "";
  ds->lo = -INFINITY;
  ds->hi = INFINITY;
  char unit[UNIT_MAX] = "";
  int first = 1;
  const coning_node *nmin = coning_node_get(spec, "min"),
                    *nmax = coning_node_get(spec, "max"),
                    *nmean = coning_node_get(spec, "mean"),
                    *nsd = coning_node_get(spec, "sd");
  if (strcmp(dn, "uniform") == 0 || strcmp(dn, "loguniform") == 0) {
    ds->dist = dn[0] == 'u' ? D_UNIFORM : D_LOGUNIFORM;
    if (!nmin || !nmax || nmean || nsd)
      return where_err(d, spec, err, CONING_EINPUT, key,
                       "a uniform distribution takes min and max");
    if ((rc = read_number(d, nmin, "min", u, q, unit, sizeof unit, 1, &ds->a,
                          err)) ||
        (rc = read_number(d, nmax, "max", u, q, unit, sizeof unit, 0, &ds->b,
                          err)))
      return rc;
    if (!(ds->b > ds->a))
      return where_err(d, spec, err, CONING_EINPUT, key, "expected max > min");
    if (ds->dist == D_LOGUNIFORM && !(ds->a > 0))
      return where_err(d, spec, err, CONING_EINPUT, key,
                       "a loguniform distribution needs min > 0");
  } else if (strcmp(dn, "normal") == 0) {
    ds->dist = D_NORMAL;
    if (!nmean || !nsd)
      return where_err(d, spec, err, CONING_EINPUT, key,
                       "a normal distribution takes mean and sd (and "
                       "optionally min, max to truncate)");
    if ((rc = read_number(d, nmean, "mean", u, q, unit, sizeof unit, first,
                          &ds->a, err)) ||
        (rc = read_number(d, nsd, "sd", u, q, unit, sizeof unit, 0, &ds->b,
                          err)))
      return rc;
    if (!(ds->b >= 0))
      return where_err(d, nsd, err, CONING_EINPUT, "sd", "expected sd >= 0");
    if (nmin && (rc = read_number(d, nmin, "min", u, q, unit, sizeof unit, 0,
                                  &ds->lo, err)))
      return rc;
    if (nmax && (rc = read_number(d, nmax, "max", u, q, unit, sizeof unit, 0,
                                  &ds->hi, err)))
      return rc;
    if (!(ds->hi > ds->lo) || ds->a < ds->lo || ds->a > ds->hi)
      return where_err(d, spec, err, CONING_EINPUT, key,
                       "expected min < mean < max");
  } else {
    return where_err(d, nd, err, CONING_EINPUT, "dist",
                     "expected uniform, loguniform or normal");
  }
  if ((rc = add_path(p, d, spec, path, err))) return rc;
  pathinfo *pi = &p->paths[p->npaths - 1];
  pi->numeric = 1;
  pi->random = (int)++p->nrandom;
  column_unit(pi, q, unit); /* generated texts carry this unit too */
  return CONING_OK;
}

static int read_count(const coning_deck *d, const coning_node *n,
                      const char *key, long lo, long hi, long *v,
                      coning_err *err)
{
  const char *t = coning_node_text(n);
  char *end = NULL;
  long x = t ? strtol(t, &end, 10) : 0;
  if (!t || end == t || *end || x < lo || x > hi) {
    char msg[128];
    snprintf(msg, sizeof msg, "expected a whole number in [%ld, %ld]", lo, hi);
    return where_err(d, n, err, CONING_EINPUT, key, msg);
  }
  *v = x;
  return CONING_OK;
}

int coning_sweep_plan_parse(coning_sweep_plan **out, const coning_deck *d,
                            const coning_units *u, coning_err *err)
{
  static const char *const keys[] = {"analysis", "run",     "grid",    "list",
                                     "cases",    "random",  "samples", "seed",
                                     "threads",  "results", NULL};
  *out = NULL;
  const coning_node *sw = coning_deck_get(d, "sweep");
  if (!sw || coning_node_kind_of(sw) != CONING_NODE_MAP)
    return coning_errf(err, CONING_EINPUT,
                       "%s: sweep: missing section (expected a map with grid:, "
                       "list:, cases: or random: entries)",
                       coning_deck_file(d));
  int rc = check_keys(d, sw, "sweep", keys, err);
  if (rc) return rc;
  coning_sweep_plan *p = calloc(1, sizeof *p);
  if (!p) return coning_errf(err, CONING_ENOMEM, "sweep: out of memory");
  snprintf(p->analysis, sizeof p->analysis, "simulate");
  p->samples = 1;
  distspec *ds = NULL;
  const coning_node *n;
  long v;

  if ((n = coning_node_get(sw, "analysis"))) {
    const char *t = coning_node_text(n);
    if (!t || !coning_analysis_find(t) || strcmp(t, "sweep") == 0) {
      rc = where_err(d, n, err, CONING_EINPUT, "sweep.analysis",
                     "expected a registered analysis other than sweep "
                     "(see `coning analyses`)");
      goto fail;
    }
    snprintf(p->analysis, sizeof p->analysis, "%s", t);
  }
  if ((n = coning_node_get(sw, "threads"))) {
    if ((rc = read_count(d, n, "sweep.threads", 0, 4096, &v, err))) goto fail;
    p->threads = (int)v;
  }
  if ((n = coning_node_get(sw, "seed"))) {
    if ((rc = read_count(d, n, "sweep.seed", 0, 4294967295L, &v, err)))
      goto fail;
    p->seed = (unsigned long)v;
  }
  long samples = -1;
  if ((n = coning_node_get(sw, "samples")) &&
      (rc = read_count(d, n, "sweep.samples", 1, 100000000L, &samples, err)))
    goto fail;

  /* axes in deck order */
  for (size_t i = 0; i < coning_node_size(sw); i++) {
    const char *k = coning_node_key(sw, i);
    const coning_node *sec = coning_node_value(sw, i);
    if (strcmp(k, "grid") == 0 || strcmp(k, "list") == 0 ||
        strcmp(k, "random") == 0) {
      if (coning_node_kind_of(sec) != CONING_NODE_MAP) {
        rc = where_err(d, sec, err, CONING_EINPUT, k,
                       "expected a map of deck paths");
        goto fail;
      }
      for (size_t j = 0; j < coning_node_size(sec); j++) {
        const char *path = coning_node_key(sec, j);
        const coning_node *spec = coning_node_value(sec, j);
        if (k[0] == 'g')
          rc = parse_grid(p, d, u, path, spec, err);
        else if (k[0] == 'l')
          rc = parse_list(p, d, path, spec, err);
        else {
          distspec *nds = realloc(ds, (p->nrandom + 1) * sizeof *nds);
          if (!nds) {
            rc = coning_errf(err, CONING_ENOMEM, "sweep: out of memory");
            goto fail;
          }
          ds = nds;
          rc = parse_random(p, d, u, path, spec, &ds[p->nrandom], err);
        }
        if (rc) goto fail;
      }
    } else if (strcmp(k, "cases") == 0) {
      if ((rc = parse_cases(p, d, sec, err))) goto fail;
    } else if (strcmp(k, "run") == 0) {
      if (coning_node_kind_of(sec) != CONING_NODE_MAP) {
        rc = where_err(d, sec, err, CONING_EINPUT, "sweep.run",
                       "expected a map: the settings of the per-case analysis");
        goto fail;
      }
    } else if (strcmp(k, "results") == 0) {
      if (coning_node_kind_of(sec) != CONING_NODE_SEQ) {
        rc = where_err(d, sec, err, CONING_EINPUT, "sweep.results",
                       "expected a sequence of result names");
        goto fail;
      }
      size_t m = coning_node_size(sec);
      p->results = calloc(m + 1, sizeof *p->results);
      if (!p->results) {
        rc = coning_errf(err, CONING_ENOMEM, "sweep: out of memory");
        goto fail;
      }
      for (size_t j = 0; j < m; j++) {
        const char *t = coning_node_text(coning_node_item(sec, j));
        if (!t) {
          rc = where_err(d, coning_node_item(sec, j), err, CONING_EINPUT,
                         "sweep.results", "expected a result name");
          goto fail;
        }
        if (!(p->results[j] = dupstr(t))) {
          rc = coning_errf(err, CONING_ENOMEM, "sweep: out of memory");
          goto fail;
        }
      }
    }
  }
  if (p->nrandom > 0 && samples < 0) {
    rc = where_err(d, sw, err, CONING_EINPUT, "sweep.samples",
                   "random: entries need samples: (the number of draws)");
    goto fail;
  }
  if (p->nrandom == 0 && samples > 0) {
    rc = where_err(d, coning_node_get(sw, "samples"), err, CONING_EINPUT,
                   "sweep.samples", "samples: needs random: entries");
    goto fail;
  }
  if (p->npaths == 0) {
    rc = where_err(d, sw, err, CONING_EINPUT, "sweep",
                   "nothing to sweep (expected grid:, list:, cases: or "
                   "random: entries)");
    goto fail;
  }
  if (samples > 0) p->samples = (size_t)samples;

  /* product strides, first axis slowest */
  p->nproduct = 1;
  for (size_t a = p->nax; a-- > 0;) {
    p->ax[a].stride = p->nproduct;
    if (p->ax[a].n > 0 && p->nproduct > ((size_t)1 << 40) / p->ax[a].n) {
      rc = where_err(d, sw, err, CONING_EINPUT, "sweep", "too many cases");
      goto fail;
    }
    p->nproduct *= p->ax[a].n;
  }
  if (p->nproduct > ((size_t)1 << 40) / p->samples) {
    rc = where_err(d, sw, err, CONING_EINPUT, "sweep", "too many cases");
    goto fail;
  }
  p->ncases = p->nproduct * p->samples;

  /* Monte Carlo draws: one mt19937 stream seeded with `seed`, drawn sample
   * by sample, path by path in deck order (truncated normals by rejection,
   * which keeps the stream sequential and so reproducible). */
  if (p->nrandom > 0) {
    p->draws = malloc(p->samples * p->nrandom * sizeof *p->draws);
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    if (!p->draws || !r) {
      gsl_rng_free(r);
      rc = coning_errf(err, CONING_ENOMEM, "sweep: out of memory");
      goto fail;
    }
    gsl_rng_set(r, p->seed);
    for (size_t s = 0; s < p->samples; s++)
      for (size_t j = 0; j < p->nrandom; j++) {
        const distspec *q = &ds[j];
        double x = NAN;
        if (q->dist == D_UNIFORM)
          x = q->a + (q->b - q->a) * gsl_rng_uniform(r);
        else if (q->dist == D_LOGUNIFORM)
          x = exp(log(q->a) + (log(q->b) - log(q->a)) * gsl_rng_uniform(r));
        else {
          int tries = 0;
          do {
            x = q->a + gsl_ran_gaussian_ziggurat(r, q->b);
          } while ((x < q->lo || x > q->hi) && ++tries < 10000);
          if (tries >= 10000) {
            gsl_rng_free(r);
            rc = where_err(d, sw, err, CONING_EINPUT, "sweep.random",
                           "truncation [min, max] leaves almost no "
                           "probability: widen it");
            goto fail;
          }
        }
        p->draws[s * p->nrandom + j] = x;
      }
    gsl_rng_free(r);
  }
  free(ds);
  *out = p;
  return CONING_OK;
fail:
  free(ds);
  coning_sweep_plan_free(p);
  return rc ? rc : CONING_EINPUT;
}

size_t coning_sweep_plan_ncases(const coning_sweep_plan *p)
{
  return p->ncases;
}
size_t coning_sweep_plan_naxes(const coning_sweep_plan *p)
{
  return p->nax;
}
size_t coning_sweep_plan_axis_size(const coning_sweep_plan *p, size_t a)
{
  return p->ax[a].n;
}
size_t coning_sweep_plan_axis_npaths(const coning_sweep_plan *p, size_t a,
                                     size_t *path0)
{
  if (path0) *path0 = p->ax[a].path0;
  return p->ax[a].npaths;
}
int coning_sweep_plan_axis_is_cases(const coning_sweep_plan *p, size_t a)
{
  return p->ax[a].kind == AX_CASES;
}
size_t coning_sweep_plan_samples(const coning_sweep_plan *p)
{
  return p->samples ? p->samples : 1;
}

size_t coning_sweep_plan_shape(const coning_sweep_plan *p, size_t *dims,
                               size_t max)
{
  size_t k = 0;
  for (size_t a = 0; a < p->nax; a++, k++)
    if (k < max) dims[k] = p->ax[a].n;
  if (p->samples > 1 || p->nrandom > 0) {
    if (k < max) dims[k] = p->samples;
    k++;
  }
  return k;
}
size_t coning_sweep_plan_npaths(const coning_sweep_plan *p)
{
  return p->npaths;
}
const char *coning_sweep_plan_path(const coning_sweep_plan *p, size_t i)
{
  return i < p->npaths ? p->paths[i].path : NULL;
}
const char *coning_sweep_plan_unit(const coning_sweep_plan *p, size_t i)
{
  return i < p->npaths && p->paths[i].numeric ? p->paths[i].unit : "";
}
int coning_sweep_plan_numeric(const coning_sweep_plan *p, size_t i)
{
  return i < p->npaths && p->paths[i].numeric;
}
const char *coning_sweep_plan_analysis(const coning_sweep_plan *p)
{
  return p->analysis;
}
int coning_sweep_plan_threads(const coning_sweep_plan *p)
{
  return p->threads;
}
const char *const *coning_sweep_plan_results(const coning_sweep_plan *p)
{
  return (const char *const *)p->results;
}

const char *coning_sweep_plan_value(const coning_sweep_plan *p, size_t k,
                                    size_t i, char *buf, size_t len,
                                    double *num)
{
  if (num) *num = NAN;
  if (len) buf[0] = '\0';
  if (k >= p->ncases || i >= p->npaths) return buf;
  const pathinfo *pi = &p->paths[i];
  if (pi->random) {
    double x = p->draws[(k % p->samples) * p->nrandom + (size_t)pi->random - 1];
    if (num) *num = x;
    if (pi->unit[0])
      snprintf(buf, len, "%.17g %s", x, pi->unit);
    else
      snprintf(buf, len, "%.17g", x);
    return buf;
  }
  size_t j = k / p->samples;
  for (size_t a = 0; a < p->nax; a++) {
    const axis *x = &p->ax[a];
    if (i < x->path0 || i >= x->path0 + x->npaths) continue;
    size_t idx = (j / x->stride) % x->n * x->npaths + (i - x->path0);
    snprintf(buf, len, "%s", x->text[idx]);
    if (num) *num = pi->numeric ? x->num[idx] : NAN;
    return buf;
  }
  return buf;
}

/* FNV-1a, 64 bit */
static uint64_t fnv(uint64_t h, const char *s)
{
  for (; *s; s++) {
    h ^= (unsigned char)*s;
    h *= 1099511628211ULL;
  }
  h ^= 0xff; /* separator, so ("ab","c") != ("a","bc") */
  h *= 1099511628211ULL;
  return h;
}

static uint64_t hash_node(uint64_t h, const coning_node *n, const char *path)
{
  switch (coning_node_kind_of(n)) {
  case CONING_NODE_SCALAR:
    return fnv(h, coning_node_text(n));
  case CONING_NODE_SEQ:
    h = fnv(h, "[");
    for (size_t i = 0; i < coning_node_size(n); i++)
      h = hash_node(h, coning_node_item(n, i), "");
    return fnv(h, "]");
  case CONING_NODE_MAP:
    h = fnv(h, "{");
    for (size_t i = 0; i < coning_node_size(n); i++) {
      const char *k = coning_node_key(n, i);
      /* the worker count does not change results: resumable with another */
      if (strcmp(path, "sweep") == 0 && strcmp(k, "threads") == 0) continue;
      h = fnv(h, k);
      h = hash_node(h, coning_node_value(n, i), path[0] ? "" : k);
    }
    return fnv(h, "}");
  }
  return h;
}

unsigned long long coning_sweep_plan_hash(const coning_sweep_plan *p,
                                          const coning_deck *d)
{
  uint64_t h = 14695981039346656037ULL;
  h = fnv(h, p->analysis);
  if (d) h = hash_node(h, coning_deck_root(d), "");
  h = fnv(h, "cases");
  char buf[256];
  for (size_t k = 0; k < p->ncases; k++)
    for (size_t i = 0; i < p->npaths; i++)
      h = fnv(h, coning_sweep_plan_value(p, k, i, buf, sizeof buf, NULL));
  return (unsigned long long)h;
}

/* ---- case decks ------------------------------------------------------- */

typedef struct {
  char *s;
  size_t n, cap;
  int bad;
} sbuf;

static void put(sbuf *b, const char *t, size_t m)
{
  if (b->bad) return;
  if (b->n + m + 1 > b->cap) {
    size_t cap = 2 * (b->n + m + 1) + 256;
    char *ns = realloc(b->s, cap);
    if (!ns) {
      b->bad = 1;
      return;
    }
    b->s = ns;
    b->cap = cap;
  }
  memcpy(b->s + b->n, t, m);
  b->n += m;
  b->s[b->n] = '\0';
}

static void puts_(sbuf *b, const char *t)
{
  put(b, t, strlen(t));
}

static void put_indent(sbuf *b, int depth)
{
  for (int i = 0; i < depth; i++)
    puts_(b, "  ");
}

/* A double-quoted YAML scalar (JSON escapes, which YAML accepts). */
static void put_quoted(sbuf *b, const char *t)
{
  puts_(b, "\"");
  for (; *t; t++) {
    unsigned char c = (unsigned char)*t;
    char e[8];
    if (c == '"' || c == '\\') {
      e[0] = '\\';
      e[1] = (char)c;
      put(b, e, 2);
    } else if (c < 0x20) {
      snprintf(e, sizeof e, "\\x%02x", c);
      puts_(b, e);
    } else {
      put(b, (const char *)&c, 1);
    }
  }
  puts_(b, "\"");
}

/* Emit n in flow style, one map entry or sequence item per line. */
static void emit(sbuf *b, const coning_node *n, int depth)
{
  size_t m = coning_node_size(n);
  switch (coning_node_kind_of(n)) {
  case CONING_NODE_SCALAR:
    put_quoted(b, coning_node_text(n));
    return;
  case CONING_NODE_SEQ:
    if (m == 0) {
      puts_(b, "[]");
      return;
    }
    puts_(b, "[\n");
    for (size_t i = 0; i < m; i++) {
      put_indent(b, depth + 1);
      emit(b, coning_node_item(n, i), depth + 1);
      puts_(b, i + 1 < m ? ",\n" : "\n");
    }
    put_indent(b, depth);
    puts_(b, "]");
    return;
  case CONING_NODE_MAP:
    if (m == 0) {
      puts_(b, "{}");
      return;
    }
    puts_(b, "{\n");
    for (size_t i = 0; i < m; i++) {
      put_indent(b, depth + 1);
      put_quoted(b, coning_node_key(n, i));
      puts_(b, ": ");
      emit(b, coning_node_value(n, i), depth + 1);
      puts_(b, i + 1 < m ? ",\n" : "\n");
    }
    put_indent(b, depth);
    puts_(b, "}");
    return;
  }
}

int coning_sweep_template(const coning_sweep_plan *p, const coning_deck *d,
                          const char *name, coning_deck **out, char **text,
                          coning_err *err)
{
  return coning_case_template(d, "sweep", p->analysis, name, out, text, err);
}

/* the sections of the design analyses (coning/design.h), which drive
 * cases like a sweep and are no part of any case */
static int design_section(const char *k)
{
  return !strcmp(k, "solve") || !strcmp(k, "sensitivity") ||
         !strcmp(k, "statistics");
}

int coning_case_template(const coning_deck *d, const char *section,
                         const char *analysis, const char *name,
                         coning_deck **out, char **text, coning_err *err)
{
  *out = NULL;
  if (text) *text = NULL;
  const coning_node *root = coning_deck_root(d);
  char runpath[80];
  snprintf(runpath, sizeof runpath, "%s.run", section);
  const coning_node *run = coning_deck_get(d, runpath);
  sbuf b = {NULL, 0, 0, 0};
  char hdr[600];
  snprintf(hdr, sizeof hdr,
           "# The deck every case of the %s in %s starts from (its "
           "%s.run: is\n# this run:); each case then sets its own paths. "
           "Error positions\n# in a failed case refer to this file.\n",
           section, coning_deck_file(d), section);
  puts_(&b, hdr);
  puts_(&b, "{\n");
  size_t m = coning_node_size(root);
  int first = 1;
  for (size_t i = 0; i < m; i++) {
    const char *k = coning_node_key(root, i);
    if (!strcmp(k, section) || !strcmp(k, "sweep") || design_section(k) ||
        !strcmp(k, "analysis") || !strcmp(k, "run"))
      continue;
    if (!first) puts_(&b, ",\n");
    first = 0;
    put_indent(&b, 1);
    put_quoted(&b, k);
    puts_(&b, ": ");
    emit(&b, coning_node_value(root, i), 1);
  }
  puts_(&b, first ? "  \"analysis\": " : ",\n  \"analysis\": ");
  put_quoted(&b, analysis);
  if (run) {
    puts_(&b, ",\n  \"run\": ");
    emit(&b, run, 1);
  }
  puts_(&b, "\n}\n");
  if (b.bad) {
    free(b.s);
    return coning_errf(err, CONING_ENOMEM, "sweep: out of memory");
  }
  int rc = coning_deck_parse(out, name, b.s, b.n, err);
  if (rc) {
    coning_err_prefix(err, "sweep: the case template (a bug): ");
    free(b.s);
    return rc;
  }
  /* file names in the cases stay relative to the sweep deck's directory */
  char dir[4096];
  if ((rc = coning_deck_set_base(*out, coning_deck_base(d, dir, sizeof dir),
                                 err))) {
    coning_deck_free(*out);
    *out = NULL;
    free(b.s);
    return rc;
  }
  if (text)
    *text = b.s;
  else
    free(b.s);
  return CONING_OK;
}

int coning_sweep_case_deck(const coning_sweep_plan *p, const coning_deck *tmpl,
                           size_t k, coning_deck **out, coning_err *err)
{
  *out = NULL;
  if (k >= p->ncases)
    return coning_errf(err, CONING_EINTERNAL, "sweep: case %zu of %zu", k,
                       p->ncases);
  coning_deck *c = NULL;
  int rc = coning_deck_clone(&c, tmpl, err);
  if (rc) return rc;
  char buf[512];
  for (size_t i = 0; i < p->npaths; i++) {
    coning_sweep_plan_value(p, k, i, buf, sizeof buf, NULL);
    if ((rc = coning_deck_set_path(c, p->paths[i].path, buf, err))) {
      coning_err_prefix(err, "sweep case %zu: %s: ", k, p->paths[i].path);
      coning_deck_free(c);
      return rc;
    }
  }
  *out = c;
  return CONING_OK;
}
