/* design_sens.c: the `sensitivity` analysis -- derivatives of results of
 * the per-case analysis with respect to deck parameters at the deck's
 * point, by central differences with the step checked against half of it
 * (coning_deriv_central: D(h), D(h/2), Richardson), elasticities
 * (d ln result / d ln parameter), a table ranked by |elasticity|
 * (DIR/sensitivity.csv) and a tornado plot per result (DIR/tornado.png).
 * All 1 + 4 n cases run as one parallel batch (design.c). Syntax:
 * coning/design.h, docs/design.md. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "coning/plot.h"
#include "coning/solve.h"
#include "design_impl.h"

typedef struct {
  design D;
  double step, check;
} sens;

static const char *const keys[] = {"analysis", "run",  "threads", "parameters",
                                   "results",  "step", "check",   NULL};

static int read_pos(design *D, const coning_node *n, const char *key, double lo,
                    double hi, double *v, coning_err *err)
{
  const char *t = coning_node_text(n);
  char *end = NULL;
  *v = t ? strtod(t, &end) : NAN;
  if (!t || end == t || *end || !(*v > lo && *v < hi))
    return design_err(D, err, n, CONING_EINPUT, key,
                      "expected a number in (%g, %g)", lo, hi);
  return CONING_OK;
}

static int parse(sens *S, const coning_case *c, const coning_job *job,
                 coning_err *err)
{
  memset(S, 0, sizeof *S);
  S->step = 1e-3, S->check = 1e-3;
  design *D = &S->D;
  int rc = design_open(D, c, job, "sensitivity", keys, err);
  if (rc) return rc;
  const coning_node *sec = coning_deck_get(D->deck, "sensitivity"), *n;
  const coning_node *ps = coning_node_get(sec, "parameters"),
                    *rs = coning_node_get(sec, "results");
  if (!ps || coning_node_kind_of(ps) != CONING_NODE_SEQ ||
      coning_node_size(ps) == 0)
    return design_err(D, err, ps, CONING_EINPUT, "sensitivity.parameters",
                      "expected a list of deck paths ([parameters.kappa, "
                      "initial.theta, run.T])");
  if (!rs || coning_node_kind_of(rs) != CONING_NODE_SEQ ||
      coning_node_size(rs) == 0)
    return design_err(D, err, rs, CONING_EINPUT, "sensitivity.results",
                      "expected a list of result names of the per-case "
                      "analysis");
  for (size_t i = 0; i < coning_node_size(ps); i++) {
    const coning_node *it = coning_node_item(ps, i);
    const char *t = coning_node_text(it);
    if (!t)
      return design_err(D, err, it, CONING_EINPUT, "sensitivity.parameters",
                        "expected a deck path");
    if ((rc = design_add_var(D, t, it, err))) return rc;
    if (!isfinite(D->v[D->nv - 1].x0))
      return design_err(D, err, it, CONING_EINPUT, t,
                        "has no finite value in the deck to differentiate at");
  }
  for (size_t i = 0; i < coning_node_size(rs); i++) {
    const coning_node *it = coning_node_item(rs, i);
    const char *t = coning_node_text(it);
    if (!t)
      return design_err(D, err, it, CONING_EINPUT, "sensitivity.results",
                        "expected a result name");
    if ((rc = design_add_result(D, t, it, err))) return rc;
  }
  if ((n = coning_node_get(sec, "step")) &&
      (rc = read_pos(D, n, "sensitivity.step", 0, 0.5, &S->step, err)))
    return rc;
  if ((n = coning_node_get(sec, "check")) &&
      (rc = read_pos(D, n, "sensitivity.check", 0, 1, &S->check, err)))
    return rc;
  return CONING_OK;
}

static int check(const coning_case *c, coning_err *err)
{
  sens S;
  int rc = parse(&S, c, NULL, err);
  design_close(&S.D);
  return rc;
}

typedef struct {
  size_t m, i; /* result, parameter */
  coning_deriv d;
  double x0, y0, h, e;
  int ok;
} row;

static int by_elasticity(const void *a, const void *b)
{
  const row *p = a, *q = b;
  if (p->m != q->m) return p->m < q->m ? -1 : 1;
  double ea = isfinite(p->e) ? fabs(p->e) : -1,
         eb = isfinite(q->e) ? fabs(q->e) : -1;
  return ea > eb ? -1 : ea < eb ? 1 : (p->i > q->i) - (p->i < q->i);
}

static int tornado(sens *S, const row *rows, coning_err *err)
{
  design *D = &S->D;
  const size_t nv = D->nv;
  coning_figure fig;
  memset(&fig, 0, sizeof fig);
  char title[300];
  fig.title = coning_plot_title(D->job->c->model->name,
                                "sensitivities (elasticities, ranked)",
                                coning_deck_file(D->deck), title, sizeof title);
  /* a bar per parameter, largest on top: a filled box from 0 to the
   * elasticity, its label the parameter (the legend lists them in rank
   * order); the plot module draws polygons, not categorical axes */
  /* at most 7 bars (the 8th series outlines them all: one path through
   * every box, its return legs along the zero line) */
  const size_t nb =
      nv < CONING_PLOT_MAX_SERIES - 1 ? nv : CONING_PLOT_MAX_SERIES - 1;
  double *bx = calloc(D->nr * nb * 9, sizeof *bx);
  double *by = calloc(D->nr * nb * 9, sizeof *by);
  char(*lab)[160] = calloc(D->nr * nb, sizeof *lab);
  if (!bx || !by || !lab) {
    free(bx);
    free(by);
    free(lab);
    return coning_errf(err, CONING_ENOMEM, "out of memory");
  }
  for (size_t m = 0; m < D->nr && fig.npanels < CONING_PLOT_MAX_PANELS; m++) {
    coning_panel *p = &fig.panel[fig.npanels++];
    p->title = D->r[m].name;
    p->xlabel = "elasticity d ln(result) / d ln(parameter)";
    p->ylabel = "rank (1 on top)";
    double emax = 0;
    double *ox = bx + (m * nb) * 9 + nb * 5, *oy = by + (m * nb) * 9 + nb * 5;
    size_t no = 0;
    for (size_t r = 0; r < nb; r++) {
      const row *w = &rows[m * nv + r];
      double e = isfinite(w->e) ? w->e : 0.0;
      emax = fmax(emax, fabs(e));
      double y = (double)(nb - r); /* rank 1 on top */
      double *x5 = bx + (m * nb) * 9 + r * 5, *y5 = by + (m * nb) * 9 + r * 5;
      double xs[5] = {0, e, e, 0, 0},
             ys[5] = {y - 0.35, y - 0.35, y + 0.35, y + 0.35, y - 0.35};
      memcpy(x5, xs, sizeof xs);
      memcpy(y5, ys, sizeof ys);
      for (int q = 0; q < 4; q++)
        ox[no] = xs[q], oy[no++] = ys[q];
      snprintf(lab[m * nb + r], sizeof lab[0], "%zu %.120s (%.3g)", r + 1,
               D->v[w->i].path, w->e);
      /* green raises the result, orange lowers it */
      p->series[p->nseries++] =
          (coning_series){x5, y5, 5, lab[m * nb + r],
                          e >= 0 ? CONING_PLOT_FILL : CONING_PLOT_FILL_WARN};
    }
    p->series[p->nseries++] =
        (coning_series){ox, oy, no, NULL, CONING_PLOT_COLOR(1)};
    if (emax == 0) emax = 1;
    p->xmin = -1.6 * emax, p->xmax = 1.6 * emax;
    p->ymin = 0.3, p->ymax = (double)nb + 0.7 + 0.6 * (double)nb;
  }
  fig.height = (int)(340 * fig.npanels + 40);
  int rc = coning_plot_write(&fig, D->job->out, "tornado", err);
  free(bx);
  free(by);
  free(lab);
  return rc;
}

static int run(coning_job *job, coning_err *err)
{
  sens S;
  int rc = parse(&S, job->c, job, err);
  design *D = &S.D;
  const size_t nv = D->nv, nr = D->nr, np = 1 + 4 * nv;
  double *x = NULL, *y = NULL, *h = NULL;
  int *st = NULL;
  coning_err *ej = NULL;
  row *rows = NULL;
  if (rc) goto done;
  x = calloc(np * nv, sizeof *x);
  y = calloc(np * nr, sizeof *y);
  h = calloc(nv, sizeof *h);
  st = calloc(np, sizeof *st);
  ej = calloc(np, sizeof *ej);
  rows = calloc(nv * nr, sizeof *rows);
  if (!x || !y || !h || !st || !ej || !rows) {
    rc = coning_errf(err, CONING_ENOMEM, "out of memory");
    goto done;
  }
  /* point 0 the deck's; then per parameter +h, -h, +h/2, -h/2. The step
   * is relative (|x0| step), exactly representable offsets not needed:
   * the differences divide by the steps actually taken */
  for (size_t k = 0; k < np; k++)
    for (size_t i = 0; i < nv; i++)
      x[k * nv + i] = D->v[i].x0;
  for (size_t i = 0; i < nv; i++) {
    const double x0 = D->v[i].x0;
    h[i] = S.step * (x0 != 0 ? fabs(x0) : 1.0);
    const double off[4] = {h[i], -h[i], 0.5 * h[i], -0.5 * h[i]};
    for (int q = 0; q < 4; q++)
      x[(1 + 4 * i + q) * nv + i] = x0 + off[q];
  }
  if ((rc = design_eval(D, np, x, y, st, ej, err))) goto done;
  for (size_t k = 0; k < np; k++)
    if (st[k] != CONING_OK) {
      *err = ej[k];
      coning_err_prefix(err, "sensitivity: the case %s failed: ",
                        k == 0 ? "at the deck's point" : "at a step");
      rc = st[k];
      goto done;
    }
  for (size_t m = 0; m < nr; m++)
    for (size_t i = 0; i < nv; i++) {
      row *w = &rows[m * nv + i];
      const double *yy = y + m;
      w->m = m, w->i = i, w->x0 = D->v[i].x0, w->y0 = yy[0];
      /* the steps actually taken (x0 + h rounded) */
      const double hp = x[(1 + 4 * i) * nv + i] - w->x0,
                   hm = w->x0 - x[(2 + 4 * i) * nv + i];
      w->h = 0.5 * (hp + hm);
      coning_deriv_central(w->h, yy[(1 + 4 * i) * nr], yy[(2 + 4 * i) * nr],
                           yy[(3 + 4 * i) * nr], yy[(4 + 4 * i) * nr], &w->d);
      w->e = w->y0 != 0 ? w->d.d * w->x0 / w->y0 : NAN;
      w->ok = w->d.err_est <= S.check * fabs(w->d.d) ||
              (w->d.d == 0 && w->d.err_est == 0);
    }
  qsort(rows, nv * nr, sizeof *rows, by_elasticity);
  coning_summary *s = job->summary;
  char nm[600], unit[200];
  size_t nbad = 0;
  for (size_t k = 0; k < nv * nr; k++) {
    const row *w = &rows[k];
    const dres *r = &D->r[w->m];
    const dvar *v = &D->v[w->i];
    snprintf(unit, sizeof unit, "(%s)/(%s)", r->unit[0] ? r->unit : "1",
             v->q->unit);
    snprintf(nm, sizeof nm, "d.%s.%s", r->name, v->path);
    coning_summary_result(s, nm, w->d.d, unit,
                          "derivative (central differences, Richardson)");
    snprintf(nm, sizeof nm, "elasticity.%s.%s", r->name, v->path);
    coning_summary_result(s, nm, w->e, "1", "d ln result / d ln parameter");
    snprintf(nm, sizeof nm, "err_est.%s.%s", r->name, v->path);
    coning_summary_result(s, nm, w->d.err_est, unit,
                          "|D(h) - D(h/2)|: the step check");
    nbad += !w->ok;
  }
  for (size_t m = 0; m < nr; m++) {
    snprintf(nm, sizeof nm, "value.%s", D->r[m].name);
    coning_summary_result(s, nm, y[m], D->r[m].unit, "at the deck's point");
  }
  coning_summary_result(s, "model_runs", (double)np, "1",
                        "1 + 4 per parameter");
  coning_summary_result(s, "unchecked", (double)nbad, "1",
                        "derivatives whose two steps disagree by more than "
                        "sensitivity.check (relative): a noisy result or a "
                        "step too large or too small");
  coning_summary_result_text(s, "case_analysis", D->analysis);
  if (job->out) {
    coning_outfile *of = NULL;
    if ((rc = coning_outfile_open(job->out, "sensitivity.csv", &of, err)))
      goto done;
    FILE *f = coning_outfile_stream(of);
    fputs("result,rank,parameter,result_unit,parameter_unit,x0,y0,step,"
          "derivative,derivative_h,derivative_h2,err_est,elasticity,checked\n",
          f);
    char b[12][40];
    size_t rank = 0, last = (size_t)-1;
    for (size_t k = 0; k < nv * nr; k++) {
      const row *w = &rows[k];
      if (w->m != last) rank = 0, last = w->m;
      rank++;
      fprintf(f, "%s,%zu,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s\n",
              D->r[w->m].name, rank, D->v[w->i].path, D->r[w->m].unit,
              D->v[w->i].q->unit, coning_format_exact(w->x0, b[0], 40),
              coning_format_exact(w->y0, b[1], 40),
              coning_format_exact(w->h, b[2], 40),
              coning_format_exact(w->d.d, b[3], 40),
              coning_format_exact(w->d.d_h, b[4], 40),
              coning_format_exact(w->d.d_h2, b[5], 40),
              coning_format_exact(w->d.err_est, b[6], 40),
              coning_format_exact(w->e, b[7], 40), w->ok ? "yes" : "no");
    }
    if (ferror(f)) {
      coning_outfile_discard(of);
      rc = coning_errf(err, CONING_EIO, "writing sensitivity.csv failed");
      goto done;
    }
    if ((rc = coning_outfile_commit(of, err))) goto done;
    rc = tornado(&S, rows, err);
  }
done:
  free(x);
  free(y);
  free(h);
  free(st);
  free(ej);
  free(rows);
  design_close(D);
  return rc;
}

const coning_analysis coning_analysis_sensitivity = {
    .name = "sensitivity",
    .cite = "generic (issue 17); central differences, Richardson",
    .doc = "derivatives and elasticities of results with respect to deck "
           "parameters, step-checked; ranked table, tornado plot",
    .settings = NULL,
    .nsettings = 0,
    .settings_size = 0,
    .models = NULL,
    .check = check,
    .run = run,
    .sections = "sensitivity",
};
