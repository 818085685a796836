/* design_solve.c: the `solve` analysis -- the values of deck parameters
 * (any real parameter, initial condition or run setting, with bounds) for
 * which results of the per-case analysis reach targets, or for which one
 * result is least (or greatest) within the bounds. One unknown: GSL's
 * Brent in [min, max]; n: gsl_multiroot hybridsj; minimize/maximize:
 * gsl_multimin Nelder-Mead (coning/solve.h). Each model run is a deck case
 * (design.c); every one is a row of DIR/solve.csv, written also when the
 * search fails, so what was computed is kept (exit 3). Syntax:
 * coning/design.h, docs/design.md. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "coning/solve.h"
#include "design_impl.h"

enum { MODE_ROOT, MODE_MIN, MODE_MAX };

typedef struct {
  char text[128];        /* the target as the deck gives it */
  const coning_node *at; /* its value node */
  double value, tol;     /* in the result's unit (tol: relative if log) */
  int log, have_tol, converted;
} target;

typedef struct {
  design D;
  int mode;
  target *t; /* one per result (MODE_ROOT) */
  double xtol, step;
  int max_iter;
  double *start; /* nv */
  /* every run: x (nv), y (nr), residuals (nr), status, phase */
  size_t nlog, cap;
  double *lx, *ly, *lf;
  int *lst;
  const char **lphase;
  char (*lerr)[256];
  const char *phase;
  coning_err last_err; /* a failed case's error */
} solve;

static const char *const keys[] = {"analysis", "run",      "threads",  "vary",
                                   "target",   "minimize", "maximize", "xtol",
                                   "max_iter", "step",     NULL};

static void solve_free(solve *S)
{
  design_close(&S->D);
  free(S->t);
  free(S->start);
  free(S->lx);
  free(S->ly);
  free(S->lf);
  free(S->lst);
  free(S->lphase);
  free(S->lerr);
}

static int parse_var(solve *S, const char *path, const coning_node *keyn,
                     const coning_node *spec, coning_err *err)
{
  design *D = &S->D;
  static const char *const vk[] = {"min", "max", "start", "scale", NULL};
  int rc = design_add_var(D, path, keyn, err);
  if (rc) return rc;
  dvar *x = &D->v[D->nv - 1];
  char key[300];
  snprintf(key, sizeof key, "solve.vary.%s", path);
  if (coning_node_kind_of(spec) != CONING_NODE_MAP)
    return design_err(D, err, spec, CONING_EINPUT, key,
                      "expected a map { min: ..., max: ..., start: ..., "
                      "scale: linear|log }");
  for (size_t i = 0; i < coning_node_size(spec); i++) {
    const char *k = coning_node_key(spec, i);
    int ok = 0;
    for (size_t j = 0; vk[j]; j++)
      ok |= !strcmp(k, vk[j]);
    if (!ok)
      return design_err(D, err, coning_node_keynode(spec, i), CONING_EINPUT,
                        key,
                        "unknown key '%s' (expected min, max, start, "
                        "scale)",
                        k);
  }
  const coning_node *nmin = coning_node_get(spec, "min"),
                    *nmax = coning_node_get(spec, "max"),
                    *nst = coning_node_get(spec, "start"),
                    *nsc = coning_node_get(spec, "scale");
  if (!nmin || !nmax)
    return design_err(D, err, spec, CONING_EINPUT, key,
                      "expected the bounds min: and max: (in %s, or a string "
                      "with units)",
                      x->q->unit);
  char k2[320];
  snprintf(k2, sizeof k2, "%s.min", key);
  if ((rc = design_number(D, nmin, k2, x->q->unit, &x->lo, err))) return rc;
  snprintf(k2, sizeof k2, "%s.max", key);
  if ((rc = design_number(D, nmax, k2, x->q->unit, &x->hi, err))) return rc;
  if (!(x->hi > x->lo))
    return design_err(D, err, spec, CONING_EINPUT, key,
                      "expected max > min, got [%g, %g] %s", x->lo, x->hi,
                      x->q->unit);
  if (nsc) {
    const char *t = coning_node_text(nsc);
    if (t && !strcmp(t, "log"))
      x->log = 1;
    else if (!t || strcmp(t, "linear"))
      return design_err(D, err, nsc, CONING_EINPUT, key,
                        "scale: expected linear or log");
    if (x->log && !(x->lo > 0))
      return design_err(D, err, nmin, CONING_EINPUT, key,
                        "scale: log needs min > 0");
  }
  double st = x->x0;
  if (nst) {
    snprintf(k2, sizeof k2, "%s.start", key);
    if ((rc = design_number(D, nst, k2, x->q->unit, &st, err))) return rc;
    if (!(st >= x->lo && st <= x->hi))
      return design_err(D, err, nst, CONING_EINPUT, k2,
                        "expected a start within [min, max]");
  }
  if (!(st >= x->lo && st <= x->hi)) /* the deck's value is outside */
    st = x->log ? sqrt(x->lo * x->hi) : 0.5 * (x->lo + x->hi);
  double *ns = realloc(S->start, D->nv * sizeof *ns);
  if (!ns) return coning_errf(err, CONING_ENOMEM, "out of memory");
  S->start = ns;
  S->start[D->nv - 1] = st;
  return CONING_OK;
}

static int parse_target(solve *S, const char *name, const coning_node *spec,
                        coning_err *err)
{
  design *D = &S->D;
  int rc = design_add_result(D, name, spec, err);
  if (rc) return rc;
  target *nt = realloc(S->t, D->nr * sizeof *nt);
  if (!nt) return coning_errf(err, CONING_ENOMEM, "out of memory");
  S->t = nt;
  target *t = &S->t[D->nr - 1];
  memset(t, 0, sizeof *t);
  char key[300];
  snprintf(key, sizeof key, "solve.target.%s", name);
  const coning_node *val = spec;
  if (coning_node_kind_of(spec) == CONING_NODE_MAP) {
    static const char *const tk[] = {"value", "tol", "scale", NULL};
    for (size_t i = 0; i < coning_node_size(spec); i++) {
      const char *k = coning_node_key(spec, i);
      int ok = 0;
      for (size_t j = 0; tk[j]; j++)
        ok |= !strcmp(k, tk[j]);
      if (!ok)
        return design_err(D, err, coning_node_keynode(spec, i), CONING_EINPUT,
                          key, "unknown key '%s' (expected value, tol, scale)",
                          k);
    }
    val = coning_node_get(spec, "value");
    const coning_node *nsc = coning_node_get(spec, "scale"),
                      *ntol = coning_node_get(spec, "tol");
    if (nsc) {
      const char *s = coning_node_text(nsc);
      if (s && !strcmp(s, "log"))
        t->log = 1;
      else if (!s || strcmp(s, "linear"))
        return design_err(D, err, nsc, CONING_EINPUT, key,
                          "scale: expected linear or log");
    }
    if (ntol) {
      const char *s = coning_node_text(ntol);
      char *end = NULL;
      t->tol = s ? strtod(s, &end) : NAN;
      if (!s || end == s || *end || !(t->tol > 0) || !isfinite(t->tol))
        return design_err(D, err, ntol, CONING_EINPUT, key,
                          "tol: expected a positive number (in the result's "
                          "unit; relative with scale: log)");
      t->have_tol = 1;
    }
  }
  const char *s = val ? coning_node_text(val) : NULL;
  if (!s)
    return design_err(D, err, spec, CONING_EINPUT, key,
                      "expected the target value (a number in the result's "
                      "unit, or a string with units)");
  snprintf(t->text, sizeof t->text, "%s", s);
  t->at = val;
  char *end = NULL;
  double v = strtod(s, &end);
  if (end != s && !*end) {
    if (!isfinite(v))
      return design_err(D, err, val, CONING_EINPUT, key,
                        "expected a finite target");
    t->value = v, t->converted = 1;
  }
  if (t->log && t->converted && !(t->value > 0))
    return design_err(D, err, val, CONING_EINPUT, key,
                      "scale: log needs a positive target");
  return CONING_OK;
}

static int parse(solve *S, const coning_case *c, const coning_job *job,
                 coning_err *err)
{
  memset(S, 0, sizeof *S);
  S->xtol = 1e-6, S->step = 1e-4, S->max_iter = 50;
  design *D = &S->D;
  int rc = design_open(D, c, job, "solve", keys, err);
  if (rc) return rc;
  const coning_node *sec = coning_deck_get(D->deck, "solve"), *n;
  const coning_node *vary = coning_node_get(sec, "vary");
  if (!vary || coning_node_kind_of(vary) != CONING_NODE_MAP ||
      coning_node_size(vary) == 0)
    return design_err(D, err, vary, CONING_EINPUT, "solve.vary",
                      "expected a map of deck paths to their bounds, e.g. "
                      "parameters.c: { min: 1, max: 100 }");
  for (size_t i = 0; i < coning_node_size(vary); i++)
    if ((rc = parse_var(S, coning_node_key(vary, i),
                        coning_node_keynode(vary, i),
                        coning_node_value(vary, i), err)))
      return rc;
  const coning_node *tg = coning_node_get(sec, "target"),
                    *mn = coning_node_get(sec, "minimize"),
                    *mx = coning_node_get(sec, "maximize");
  if (!!tg + !!mn + !!mx != 1)
    return design_err(D, err, sec, CONING_EINPUT, "solve",
                      "expected exactly one of target:, minimize:, "
                      "maximize:");
  if (tg) {
    if (coning_node_kind_of(tg) != CONING_NODE_MAP)
      return design_err(D, err, tg, CONING_EINPUT, "solve.target",
                        "expected a map of result names to target values");
    for (size_t i = 0; i < coning_node_size(tg); i++)
      if ((rc = parse_target(S, coning_node_key(tg, i),
                             coning_node_value(tg, i), err)))
        return rc;
    if (D->nr != D->nv)
      return design_err(D, err, tg, CONING_EINPUT, "solve.target",
                        "%zu targets for %zu unknowns: a root search needs "
                        "as many targets as solve.vary has paths (or use "
                        "minimize:)",
                        D->nr, D->nv);
    S->mode = MODE_ROOT;
  } else {
    const coning_node *o = mn ? mn : mx;
    const char *t = coning_node_text(o);
    if (!t)
      return design_err(D, err, o, CONING_EINPUT,
                        mn ? "solve.minimize" : "solve.maximize",
                        "expected a result name");
    if ((rc = design_add_result(D, t, o, err))) return rc;
    S->mode = mn ? MODE_MIN : MODE_MAX;
  }
  if ((n = coning_node_get(sec, "xtol"))) {
    const char *t = coning_node_text(n);
    char *end = NULL;
    S->xtol = t ? strtod(t, &end) : NAN;
    if (!t || end == t || *end || !(S->xtol > 0 && S->xtol < 1))
      return design_err(D, err, n, CONING_EINPUT, "solve.xtol",
                        "expected a relative tolerance in (0, 1)");
  }
  if ((n = coning_node_get(sec, "step"))) {
    const char *t = coning_node_text(n);
    char *end = NULL;
    S->step = t ? strtod(t, &end) : NAN;
    if (!t || end == t || *end || !(S->step > 0 && S->step < 0.5))
      return design_err(D, err, n, CONING_EINPUT, "solve.step",
                        "expected a relative difference step in (0, 0.5)");
  }
  if ((n = coning_node_get(sec, "max_iter"))) {
    const char *t = coning_node_text(n);
    char *end = NULL;
    long v = t ? strtol(t, &end, 10) : 0;
    if (!t || end == t || *end || v < 1 || v > 100000)
      return design_err(D, err, n, CONING_EINPUT, "solve.max_iter",
                        "expected a whole number in [1, 100000]");
    S->max_iter = (int)v;
  }
  return CONING_OK;
}

static int check(const coning_case *c, coning_err *err)
{
  solve S;
  int rc = parse(&S, c, NULL, err);
  solve_free(&S);
  return rc;
}

/* ---- evaluation: u (search variables) -> x (SI) -> results -> residuals */

static double to_x(const dvar *v, double u)
{
  if (!v->log) return u;
  /* the bounds themselves exactly (exp(log(5)) is 4.999...) */
  if (u == log(v->lo)) return v->lo;
  if (u == log(v->hi)) return v->hi;
  return exp(u);
}

static double to_u(const dvar *v, double x)
{
  return v->log ? log(x) : x;
}

/* The targets' values in the results' units, once these are known. */
static int convert_targets(solve *S, coning_err *err)
{
  design *D = &S->D;
  for (size_t m = 0; S->mode == MODE_ROOT && m < D->nr; m++) {
    target *t = &S->t[m];
    if (t->converted || !D->r[m].known) continue;
    char key[300];
    snprintf(key, sizeof key, "solve.target.%s", D->r[m].name);
    const char *un = D->r[m].unit[0] ? D->r[m].unit : "1";
    coning_err e;
    coning_err_clear(&e);
    if (coning_units_parse(D->units, t->text, un, &t->value, &e))
      return design_err(D, err, t->at, CONING_EINPUT, key,
                        "result %s is in %s: %s", D->r[m].name, un, e.msg);
    if (t->log && !(t->value > 0))
      return design_err(D, err, t->at, CONING_EINPUT, key,
                        "scale: log needs a positive target");
    t->converted = 1;
  }
  return CONING_OK;
}

static int log_grow(solve *S, size_t add)
{
  const design *D = &S->D;
  if (S->nlog + add <= S->cap) return 0;
  size_t cap = 2 * (S->nlog + add) + 16;
  double *lx = realloc(S->lx, cap * D->nv * sizeof *lx);
  if (lx) S->lx = lx;
  double *ly = realloc(S->ly, cap * D->nr * sizeof *ly);
  if (ly) S->ly = ly;
  double *lf = realloc(S->lf, cap * D->nr * sizeof *lf);
  if (lf) S->lf = lf;
  int *ls = realloc(S->lst, cap * sizeof *ls);
  if (ls) S->lst = ls;
  const char **lp = realloc(S->lphase, cap * sizeof *lp);
  if (lp) S->lphase = lp;
  char(*le)[256] = realloc(S->lerr, cap * sizeof *le);
  if (le) S->lerr = le;
  if (!lx || !ly || !lf || !ls || !lp || !le) return 1;
  S->cap = cap;
  return 0;
}

/* Residuals f (nr per point) of npts points u (nv per point). */
static int residuals(void *vctx, size_t npts, const double *u, double *f,
                     coning_err *err)
{
  solve *S = vctx;
  design *D = &S->D;
  const size_t nv = D->nv, nr = D->nr;
  if (log_grow(S, npts))
    return coning_errf(err, CONING_ENOMEM, "out of memory");
  double *x = S->lx + S->nlog * nv, *y = S->ly + S->nlog * nr;
  int *st = S->lst + S->nlog;
  coning_err *ej = calloc(npts, sizeof *ej);
  if (!ej) return coning_errf(err, CONING_ENOMEM, "out of memory");
  for (size_t j = 0; j < npts; j++)
    for (size_t i = 0; i < nv; i++)
      x[j * nv + i] = to_x(&D->v[i], u[j * nv + i]);
  int rc = design_eval(D, npts, x, y, st, ej, err);
  if (!rc) rc = convert_targets(S, err);
  for (size_t j = 0; j < npts; j++) {
    size_t k = S->nlog + j;
    S->lphase[k] = S->phase;
    S->lerr[k][0] = '\0';
    if (st[j] != CONING_OK) {
      snprintf(S->lerr[k], sizeof S->lerr[k], "%.255s", ej[j].msg);
      if (!rc) {
        /* a case that fails ends the search: the target cannot be judged
         * there (the message says where) */
        *err = ej[j];
        coning_err_prefix(err, "solve: the case at run %zu failed: ", k + 1);
        rc = st[j];
      }
    }
    for (size_t m = 0; m < nr; m++) {
      double yv = y[j * nr + m], r = NAN;
      if (S->mode != MODE_ROOT)
        r = S->mode == MODE_MIN ? yv : -yv;
      else if (S->t[m].log)
        r = log(yv / S->t[m].value);
      else
        r = yv - S->t[m].value;
      S->lf[k * nr + m] = r;
      if (f) f[j * nr + m] = r;
      if (!rc && st[j] == CONING_OK && !isfinite(r))
        rc = coning_errf(err, CONING_ENUMERIC,
                         "solve: result %s is not finite (%g) at run %zu",
                         D->r[m].name, yv, k + 1);
    }
  }
  S->nlog += npts;
  free(ej);
  return rc;
}

typedef struct {
  solve *S;
  int rc;
  coning_err *err;
} one_ctx;

static double one(double u, void *vctx)
{
  one_ctx *o = vctx;
  double f = NAN;
  if (o->rc) return NAN;
  o->rc = residuals(o->S, 1, &u, &f, o->err);
  return o->rc ? NAN : f;
}

/* ---- output ------------------------------------------------------------- */

static void csv_cell(FILE *f, double v)
{
  char b[40];
  fputc(',', f);
  fputs(coning_format_exact(v, b, sizeof b), f);
}

static void csv_text(FILE *f, const char *s)
{
  fputs(",\"", f);
  for (; *s; s++) {
    if (*s == '"') fputc('"', f);
    fputc(*s == '\n' || *s == '\r' ? ' ' : *s, f);
  }
  fputc('"', f);
}

static int write_log(solve *S, coning_err *err)
{
  design *D = &S->D;
  if (!D->job->out) return CONING_OK;
  coning_outfile *of = NULL;
  int rc = coning_outfile_open(D->job->out, "solve.csv", &of, err);
  if (rc) return rc;
  FILE *f = coning_outfile_stream(of);
  char lab[400];
  fputs("run,phase", f);
  for (size_t i = 0; i < D->nv; i++)
    fprintf(f, ",%s",
            coning_csv_label(D->v[i].path, D->v[i].q->unit, lab, sizeof lab));
  for (size_t m = 0; m < D->nr; m++)
    fprintf(f, ",%s",
            coning_csv_label(D->r[m].name, D->r[m].unit, lab, sizeof lab));
  for (size_t m = 0; m < D->nr; m++)
    fprintf(f, ",%s_%s", S->mode == MODE_ROOT ? "residual" : "objective",
            D->r[m].name);
  fputs(",status,error\n", f);
  for (size_t k = 0; k < S->nlog; k++) {
    fprintf(f, "%zu,%s", k + 1, S->lphase[k] ? S->lphase[k] : "");
    for (size_t i = 0; i < D->nv; i++)
      csv_cell(f, S->lx[k * D->nv + i]);
    for (size_t m = 0; m < D->nr; m++)
      csv_cell(f, S->ly[k * D->nr + m]);
    for (size_t m = 0; m < D->nr; m++)
      csv_cell(f, S->lf[k * D->nr + m]);
    fprintf(f, ",%s", S->lst[k] == CONING_OK ? "ok" : "failed");
    if (S->lerr[k][0])
      csv_text(f, S->lerr[k]);
    else
      fputc(',', f);
    fputc('\n', f);
  }
  if (ferror(f)) {
    coning_outfile_discard(of);
    return coning_errf(err, CONING_EIO, "solve: writing solve.csv failed");
  }
  return coning_outfile_commit(of, err);
}

static void summarise(solve *S, const double *x, const double *f, int ok,
                      int iterations, const char *method)
{
  design *D = &S->D;
  coning_summary *s = D->job->summary;
  char nm[300];
  for (size_t i = 0; i < D->nv; i++)
    coning_summary_result(s, D->v[i].path, x[i], D->v[i].q->unit,
                          ok ? "the solution" : "the last iterate");
  /* the results at the point reported: the last run at x */
  size_t at = S->nlog;
  for (size_t k = S->nlog; k-- > 0;) {
    int same = 1;
    for (size_t i = 0; i < D->nv; i++)
      same &= S->lx[k * D->nv + i] == x[i];
    if (same) {
      at = k;
      break;
    }
  }
  for (size_t m = 0; m < D->nr; m++) {
    double y = at < S->nlog ? S->ly[at * D->nr + m] : NAN;
    snprintf(nm, sizeof nm, "result.%s", D->r[m].name);
    coning_summary_result(s, nm, y, D->r[m].unit, "the result there");
    if (S->mode == MODE_ROOT) {
      snprintf(nm, sizeof nm, "target.%s", D->r[m].name);
      coning_summary_result(s, nm, S->t[m].value, D->r[m].unit, NULL);
      snprintf(nm, sizeof nm, "residual.%s", D->r[m].name);
      coning_summary_result(
          s, nm, f ? f[m] : NAN, S->t[m].log ? "1" : D->r[m].unit,
          S->t[m].log ? "ln(result/target)" : "result - target");
    }
  }
  coning_summary_result(s, "iterations", iterations, "1", method);
  coning_summary_result(s, "model_runs", (double)S->nlog, "1",
                        "cases run (rows of solve.csv)");
  coning_summary_result(s, "converged", ok, "1", NULL);
  coning_summary_result_text(s, "method", method);
  coning_summary_result_text(s, "case_analysis", D->analysis);
}

static int run(coning_job *job, coning_err *err)
{
  solve S;
  int rc = parse(&S, job->c, job, err);
  if (rc) {
    solve_free(&S);
    return rc;
  }
  design *D = &S.D;
  const size_t nv = D->nv, nr = D->nr;
  double *u = calloc(nv, sizeof *u), *x = calloc(nv, sizeof *x),
         *f = calloc(nr, sizeof *f), *lo = calloc(nv, sizeof *lo),
         *hi = calloc(nv, sizeof *hi), *ftol = calloc(nr, sizeof *ftol),
         *hstep = calloc(nv, sizeof *hstep);
  int ok = 0, iterations = 0;
  const char *method = "";
  if (!u || !x || !f || !lo || !hi || !ftol || !hstep) {
    rc = coning_errf(err, CONING_ENOMEM, "out of memory");
    goto done;
  }
  for (size_t i = 0; i < nv; i++) {
    lo[i] = to_u(&D->v[i], D->v[i].lo);
    hi[i] = to_u(&D->v[i], D->v[i].hi);
    u[i] = to_u(&D->v[i], S.start[i]);
  }
  if (S.mode == MODE_ROOT && nv == 1) {
    method = "Brent (gsl_root_fsolver_brent) in the bounds";
    /* both ends at once (two threads) */
    double ends[2] = {lo[0], hi[0]}, fe[2];
    S.phase = "bracket";
    if ((rc = residuals(&S, 2, ends, fe, err))) goto done;
    one_ctx oc = {&S, 0, err};
    coning_root1_opts o;
    memset(&o, 0, sizeof o);
    o.lo = lo[0], o.hi = hi[0], o.flo = fe[0], o.fhi = fe[1];
    /* xtol relative on x: on ln x that is an absolute width */
    o.epsabs = D->v[0].log ? S.xtol : 0.0;
    o.epsrel = D->v[0].log ? 0.0 : S.xtol;
    o.ftol = S.t[0].have_tol ? S.t[0].tol : 0.0;
    o.max_iter = S.max_iter;
    coning_root1_result r;
    S.phase = "brent";
    rc = coning_solve_root1(one, &oc, &o, &r, err);
    if (oc.rc)
      rc = oc.rc; /* the case's own error says more */
    else if (rc == CONING_ENUMERIC)
      coning_err_prefix(err, "solve: ");
    iterations = r.iterations;
    u[0] = isfinite(r.root) ? r.root : 0.5 * (r.lo + r.hi);
    if (rc == CONING_EINPUT && !oc.rc) {
      char at[600];
      coning_node_where(D->deck, D->v[0].at, at, sizeof at);
      const char *ru = D->r[0].unit;
      const int nou = !ru[0] || !strcmp(ru, "1");
      coning_errf(err, CONING_EINPUT,
                  "%s: solve.vary.%s: %s does not reach its target %s "
                  "within [%.6g, %.6g] %s: it is %.6g%s%s at min and %.6g%s%s "
                  "at max, both on one side; widen the bounds or change the "
                  "target",
                  at, D->v[0].path, D->r[0].name, S.t[0].text, D->v[0].lo,
                  D->v[0].hi, D->v[0].q->unit, S.ly[0], nou ? "" : " ",
                  nou ? "" : ru, S.ly[1], nou ? "" : " ", nou ? "" : ru);
      coning_err_set_key(err, D->v[0].path);
    }
    /* the residual at the root: one more run unless it was the last */
    x[0] = to_x(&D->v[0], u[0]);
    if (!rc) {
      ok = 1;
      size_t k = S.nlog;
      while (k-- > 0 && S.lx[k] != x[0]) {
      }
      if (k < S.nlog)
        f[0] = S.lf[k];
      else {
        S.phase = "root";
        rc = residuals(&S, 1, u, f, err);
      }
    }
  } else if (S.mode == MODE_ROOT) {
    method = "hybridsj (gsl_multiroot_fdfsolver_hybridsj), forward-difference "
             "Jacobian";
    for (size_t m = 0; m < nr; m++)
      ftol[m] = S.t[m].have_tol ? S.t[m].tol : 0.0;
    coning_roots_opts o;
    memset(&o, 0, sizeof o);
    o.n = nv, o.lo = lo, o.hi = hi, o.ftol = ftol;
    o.xtol = S.xtol, o.h_rel = S.step, o.max_iter = S.max_iter;
    /* the step relative to each unknown: on ln x that is absolute */
    for (size_t i = 0; i < nv; i++)
      hstep[i] = D->v[i].log
                     ? S.step
                     : S.step * fmax(fabs(u[i]), fabs(hi[i] - lo[i]) * 1e-6);
    o.h_abs = hstep;
    coning_roots_result r;
    S.phase = "hybridsj";
    rc = coning_solve_roots(residuals, &S, &o, u, f, &r, err);
    iterations = r.iterations;
    ok = rc == CONING_OK;
    for (size_t i = 0; i < nv; i++)
      x[i] = to_x(&D->v[i], u[i]);
  } else {
    method = "Nelder-Mead (gsl_multimin_fminimizer_nmsimplex2) in the bounds";
    coning_min_opts o;
    memset(&o, 0, sizeof o);
    o.n = nv, o.lo = lo, o.hi = hi, o.max_iter = S.max_iter;
    o.size_tol = S.xtol;
    double fmin;
    S.phase = "simplex";
    rc = coning_solve_min(residuals, &S, &o, u, &fmin, &iterations, err);
    ok = rc == CONING_OK;
    for (size_t i = 0; i < nv; i++)
      x[i] = to_x(&D->v[i], u[i]);
    f[0] = fmin;
  }
  if (rc == CONING_EINPUT) goto done; /* refused: nothing is kept */
  summarise(&S, x, ok ? f : (S.mode == MODE_ROOT ? f : NULL), ok, iterations,
            method);
  {
    coning_err werr;
    coning_err_clear(&werr);
    int wrc = write_log(&S, rc ? &werr : err);
    if (!rc) rc = wrc;
  }
done:
  free(u);
  free(x);
  free(f);
  free(lo);
  free(hi);
  free(ftol);
  free(hstep);
  solve_free(&S);
  return rc;
}

const coning_analysis coning_analysis_solve = {
    .name = "solve",
    .cite = "generic (issue 17); GSL roots, multiroots, multimin",
    .doc = "deck parameters (with bounds) for which results reach targets, "
           "or a result is least/greatest; every run in solve.csv",
    .settings = NULL,
    .nsettings = 0,
    .settings_size = 0,
    .models = NULL,
    .check = check,
    .run = run,
    .sections = "solve",
};
