/* bench/integ_bench.c -- one deck's integration, timed as a library user
 * runs it: the deck's model, parameters, tolerances and output grid, every
 * sample's state copied into memory (as scipy's solve_ivp returns sol.y),
 * no files. The coning side of bench/run_speed.sh.
 *
 *   integ_bench DECK [--set key=value]... [--method M] [--reps N]
 *               [--final] [--dense-check] [--dump FILE]
 *               [--only samples|nosamples] [--export FILE] [--csv DIR]
 *
 * Prints one line per mode (with samples, without samples) with steps,
 * rejected steps, rhs evaluations per step and per sample, and the wall
 * time min/median/max over the repetitions; --final prints the final
 * state (%.17g) for accuracy comparisons; --dense-check measures, for
 * method dop853, the interpolation error at every sample against one step
 * of the method from the same step start to the sample time, in units of
 * the local tolerance atol + rtol |y| (|y| the largest of the step's ends
 * and the sample); --dump writes the samples (t, y rows of float64);
 * --export the case for bench/speed_scipy.py; --csv DIR times runs that
 * write the outputs as simulate does into DIR/timeseries.csv, the writing
 * (rows, flush, commit) on its own. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <gsl/gsl_errno.h>
#include "coning/aec.h"
#include "coning/coning.h"
#include "coning/despin.h"
#include "coning/dop853.h"
#include "coning/flex.h"
#include "coning/gyrostat.h"
#include "coning/missile.h"
#include "coning/run.h"

static double now_s(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

typedef struct {
  double *buf; /* cap x (1 + dim) */
  size_t n, cap, dim;
} store;

static int keep(double t, const double y[], size_t dim, void *vs)
{
  store *s = vs;
  if (s->n == s->cap) return CONING_STOP; /* sized from the grid */
  double *r = s->buf + s->n * (1 + dim);
  r[0] = t;
  memcpy(r + 1, y, dim * sizeof *y);
  s->n++;
  return 0;
}

static int cmp(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* --csv: the model's outputs written as simulate writes them, the writing
 * timed on its own */
typedef struct {
  const coning_case *c;
  coning_csv *csv;
  double *out, *row, t_csv;
  coning_err *err;
  void *ws; /* the integrator's model workspace */
} csv_ctx;

static int csv_sample(double t, const double y[], size_t dim, void *vc)
{
  csv_ctx *x = vc;
  const coning_model *m = x->c->model;
  (void)dim;
  m->output(t, y, x->c->p, x->ws, x->out);
  x->row[0] = t;
  for (size_t i = 0; i < m->noutputs; i++)
    x->row[1 + i] = x->out[i] * m->outputs[i].scale;
  const double t0 = now_s();
  int rc = coning_csv_row(x->csv, x->row, x->err);
  x->t_csv += now_s() - t0;
  return rc ? -1 : 0;
}

static int csv_run(const coning_case *c, coning_integ *w, const double *y0,
                   const char *dir, int reps, const char *name)
{
  const coning_model *m = c->model;
  coning_err err;
  coning_outdir *o = coning_outdir_alloc(dir, &err);
  const size_t nc = 1 + m->noutputs;
  const char *names[128], *units[128];
  names[0] = "t", units[0] = "s";
  for (size_t i = 0; i + 1 < nc && i < 127; i++) {
    names[1 + i] = m->outputs[i].name;
    units[1 + i] = m->outputs[i].disp && *m->outputs[i].disp
                       ? m->outputs[i].disp
                       : m->outputs[i].unit;
  }
  double *buf = malloc(2 * nc * sizeof *buf),
         *tc = malloc(2 * reps * sizeof *tc);
  csv_ctx x = {c, NULL, buf, buf + nc, 0, &err, coning_integ_ws(w)};
  for (int r = 0; r < reps; r++) {
    if (coning_csv_open(o, "timeseries.csv", nc, names, units, &x.csv, &err))
      return 4;
    x.t_csv = 0;
    const double t0 = now_s();
    if (coning_integ_run(w, y0, csv_sample, &x, NULL, NULL, &err)) return 3;
    const double t1 = now_s();
    if (coning_csv_commit(x.csv, &err)) return 4;
    tc[r] = x.t_csv + now_s() - t1; /* rows + flush, fsync, rename */
    tc[reps + r] = now_s() - t0;    /* the whole run */
  }
  qsort(tc, (size_t)reps, sizeof *tc, cmp);
  qsort(tc + reps, (size_t)reps, sizeof *tc, cmp);
  printf("coning %-26s csv write min %.6f med %.6f max %.6f of run med "
         "%.6f (%.0f %%)\n",
         name, tc[0], tc[reps / 2], tc[reps - 1], tc[reps + reps / 2],
         100 * tc[reps / 2] / tc[reps + reps / 2]);
  free(buf);
  free(tc);
  coning_outdir_free(o);
  return 0;
}

static void jarr(FILE *f, const char *key, const double *v, size_t n)
{
  fprintf(f, "\"%s\": [", key);
  for (size_t i = 0; i < n; i++)
    fprintf(f, "%s%.17g", i ? ", " : "", v[i]);
  fprintf(f, "]");
}

/* The case for bench/speed_scipy.py: grid, tolerances, initial state and
 * the derived constants its equations use (the same equations as the
 * model file's rhs, written in Python). */
static int export_case(const char *file, const coning_case *c,
                       const coning_integ_opts *o, const double *y0)
{
  const coning_model *m = c->model;
  coning_err err;
  void *ws = NULL;
  if (coning_model_ws_alloc(m, c->p, &ws, &err)) {
    fprintf(stderr, "%s\n", err.msg);
    return 2;
  }
  FILE *f = fopen(file, "w");
  if (!f) return 4;
  fprintf(f,
          "{\"model\": \"%s\", \"deck\": \"%s\", \"t_end\": %.17g, "
          "\"dt_out\": %.17g, \"rtol\": %.17g, \"atol\": %.17g,\n",
          m->name, coning_deck_file(c->deck), o->t_end, o->dt_out, o->rtol,
          o->atol);
  jarr(f, "y0", y0, coning_model_dim(m, c->p));
  fprintf(f, ",\n\"p\": {");
  int ok = 1;
  if (!strcmp(m->name, "gyrostat")) {
    const coning_gyro_params *p = c->p;
    fprintf(f, "\"nrot\": %zu, ", p->nrot);
    jarr(f, "Jw", p->Jw, 9), fprintf(f, ", ");
    jarr(f, "Jwinv", p->Jwinv, 9), fprintf(f, ", ");
    jarr(f, "a", p->a, 3 * p->nrot), fprintf(f, ", ");
    jarr(f, "g", p->g, p->nrot), fprintf(f, ", ");
    jarr(f, "T", p->T, 3);
  } else if (!strcmp(m->name, "despin_exact")) {
    const coning_despin_params *p = c->p;
    ok = p->torque == CONING_DESPIN_T_NONE;
    fprintf(f,
            "\"A\": %.17g, \"B\": %.17g, \"C\": %.17g, \"B1\": %.17g, "
            "\"P\": %.17g, \"eps\": %.17g",
            p->A, p->B, p->C, p->B1, p->P, p->eps);
  } else if (!strcmp(m->name, "missile_6dof")) {
    const coning_missile_params *p = c->p;
    fprintf(f,
            "\"m\": %.17g, \"I\": %.17g, \"I_x\": %.17g, \"La\": %.17g, "
            "\"xs\": %.17g, \"y_cg\": %.17g, \"Cmq_s\": %.17g, "
            "\"Cmad_s\": %.17g, \"Cnpa_s\": %.17g, \"omega2\": %.17g, "
            "\"theta_T\": %.17g, \"Clp_s\": %.17g, \"p_ss\": %.17g, "
            "\"roll_free\": %d",
            p->m, p->I, p->I_x, p->La, p->xs, p->y_cg, p->Cmq_s, p->Cmad_s,
            p->Cnpa_s, p->omega2, p->theta_T, p->Clp_s, p->p_ss, p->roll_free);
  } else if (!strcmp(m->name, "flexible_dualspin")) {
    const coning_flex_params *p = c->p;
    const coning_flex_sys *sy = ws; /* the assembled system of Eq. (2) */
    /* unbalance forcing only (no jets, hold, external force or torque) */
    ok = p->jet_force == 0 && !p->sampled && p->F_ext[0] == 0 &&
         p->F_ext[1] == 0 && p->F_ext[2] == 0 && p->T_ext[0] == 0 &&
         p->T_ext[1] == 0 && p->T_ext[2] == 0;
    /* theta_1,2 are coordinates 1, 2 (flex_dualspin.c: X_TH = 1) */
    fprintf(f,
            "\"n\": %zu, \"nq\": %zu, \"th\": 1, \"Omega\": %.17g, "
            "\"unbalance\": %.17g, \"unbalance_phase\": %.17g, ",
            p->nsim, p->nq, p->Omega, p->unbalance, p->unbalance_phase);
    jarr(f, "S", sy->S, p->nsim * p->nsim), fprintf(f, ", ");
    jarr(f, "aff", sy->aff, p->nsim), fprintf(f, ", ");
    jarr(f, "Ainv", sy->Ainv, p->nq * p->nq);
  } else if (!strcmp(m->name, "aec_bearing")) {
    const coning_aec_params *p = c->p;
    ok = p->stiffness == CONING_AEC_CUBIC && p->damper && !p->motor;
    fprintf(f,
            "\"c\": %.17g, \"rho_bar\": %.17g, \"k3\": %.17g, "
            "\"cone0\": %.17g",
            p->c, p->rho_bar, p->k3, p->cone0);
  } else {
    ok = 0;
  }
  fprintf(f, "}}\n");
  fclose(f);
  coning_model_ws_free(m, ws);
  if (!ok)
    fprintf(stderr,
            "integ_bench: no scipy equations for %s with these "
            "settings\n",
            m->name);
  return ok ? 0 : 2;
}

/* The model's rhs in GSL's signature, for the stepper used directly. */
typedef struct {
  const coning_case *c;
  void *ws;
} rhs_ctx;

static int model_rhs(double t, const double y[], double f[], void *vc)
{
  const rhs_ctx *x = vc;
  return x->c->model->rhs(t, y, f, x->c->p, x->ws);
}

/* |a - b| in units of the step's own error weights, atol + rtol max(|y0|,
 * |y1|) over the step's ends (what the controller holds below 1), and the
 * sample's value */
static double wdiff(const double *a, const double *b, const double *y0,
                    const double *y1, size_t n, double rtol, double atol)
{
  double w = 0;
  for (size_t i = 0; i < n; i++) {
    const double sc = fmax(fabs(b[i]), fmax(fabs(y0[i]), fabs(y1[i])));
    w = fmax(w, fabs(a[i] - b[i]) / (atol + rtol * sc));
  }
  return w;
}

static int dense_check(const coning_case *c, const coning_integ_opts *o,
                       const double *y0)
{
  const size_t n = coning_model_dim(c->model, c->p);
  coning_err err;
  rhs_ctx x = {c, NULL};
  if (coning_model_ws_alloc(c->model, c->p, &x.ws, &err)) {
    fprintf(stderr, "%s\n", err.msg);
    return 2;
  }
  coning_model_ws_reset(c->model, c->p, x.ws, o->t0);
  coning_dop853_opts d;
  coning_dop853_opts_default(&d);
  d.rtol = o->rtol, d.atol = o->atol, d.hmax = o->hmax;
  /* as coning_integ runs it (integrate.c: DOP853_TOL_SCALE) */
  d.rtol = o->rtol / 16.0, d.atol = o->atol / 16.0;
  coning_dop853 *s = coning_dop853_alloc(n, &d, &err);
  d.rtol = d.atol = 1e3, d.hmax = 0; /* one unchecked step */
  coning_dop853 *q = coning_dop853_alloc(n, &d, &err);
  double *y = malloc(4 * n * sizeof *y), *ys = y + n, *yd = ys + n,
         *yq = yd + n;
  memcpy(y, y0, n * sizeof *y);
  double t = o->t0, h = o->h0, worst = 0, sum = 0;
  size_t k = 1, ns = 0, over = 0;
  int rc = 0;
  while (t < o->t_end && !rc) {
    const double t_start = t;
    memcpy(ys, y, n * sizeof *y);
    double target = o->t_end;
    if (c->model->next_event)
      target = fmin(target, c->model->next_event(c->p, x.ws, t));
    if ((rc = coning_dop853_apply(s, model_rhs, &x, &t, target, &h, y))) break;
    for (; o->t0 + k * o->dt_out <= t; k++) {
      const double ts = o->t0 + k * o->dt_out;
      coning_dop853_dense(s, model_rhs, &x, ts, yd);
      double tq = t_start, hq = ts - t_start;
      memcpy(yq, ys, n * sizeof *y);
      coning_dop853_reset(q);
      if (hq > 0) coning_dop853_apply(q, model_rhs, &x, &tq, ts, &hq, yq);
      const double w = wdiff(yd, yq, ys, y, n, o->rtol, o->atol);
      worst = fmax(worst, w), sum += w, ns++, over += w > 1.0;
    }
    if (c->model->next_event && t >= target && target < o->t_end) {
      if (c->model->apply_event &&
          c->model->apply_event(c->p, x.ws, t, y, &err))
        break;
      coning_dop853_reset(s);
    }
  }
  printf("dense-check %s: %zu samples: interpolation error worst %.3g x tol, "
         "mean %.3g x tol, %zu samples above tol (rc %d)\n",
         coning_deck_file(c->deck), ns, worst, ns ? sum / ns : 0.0, over, rc);
  free(y);
  coning_dop853_free(q);
  coning_dop853_free(s);
  coning_model_ws_free(c->model, x.ws);
  return rc;
}

int main(int argc, char **argv)
{
  coning_init();
  if (argc < 2) {
    fprintf(stderr, "usage: integ_bench DECK [--set k=v]... [--method M] "
                    "[--reps N] [--final] [--dense-check]\n");
    return 64;
  }
  const char *deck = argv[1], *method = NULL;
  int reps = 5, final = 0, dcheck = 0;
  const char *dump = NULL, *xport = NULL, *csvdir = NULL;
  int only = -1; /* --only samples|nosamples: one mode (for callgrind) */
  coning_err err;
  coning_deck *d = NULL;
  coning_units *u = coning_units_alloc(&err);
  if (!u || coning_deck_load(&d, deck, &err)) {
    fprintf(stderr, "%s\n", err.msg);
    return 2;
  }
  for (int i = 2; i < argc; i++) {
    if (!strcmp(argv[i], "--set") && i + 1 < argc) {
      if (coning_deck_set(d, argv[++i], &err)) {
        fprintf(stderr, "%s\n", err.msg);
        return 2;
      }
    } else if (!strcmp(argv[i], "--method") && i + 1 < argc) {
      method = argv[++i];
    } else if (!strcmp(argv[i], "--reps") && i + 1 < argc) {
      reps = atoi(argv[++i]);
    } else if (!strcmp(argv[i], "--final")) {
      final = 1;
    } else if (!strcmp(argv[i], "--only") && i + 1 < argc) {
      only = !strcmp(argv[++i], "nosamples");
    } else if (!strcmp(argv[i], "--csv") && i + 1 < argc) {
      csvdir = argv[++i];
    } else if (!strcmp(argv[i], "--export") && i + 1 < argc) {
      xport = argv[++i];
    } else if (!strcmp(argv[i], "--dump") && i + 1 < argc) {
      dump = argv[++i];
    } else if (!strcmp(argv[i], "--dense-check")) {
      dcheck = 1;
    } else {
      fprintf(stderr, "integ_bench: unknown argument %s\n", argv[i]);
      return 64;
    }
  }
  coning_case c;
  if (coning_case_setup(&c, d, u, &err)) {
    fprintf(stderr, "%s\n", err.msg);
    return 2;
  }
  const coning_model *m = c.model;
  /* the run settings as the analyses read them: the struct starts at the
   * method key (CONING_RUN_PARAMS) */
  const coning_param *qm =
      coning_param_find(c.analysis->settings, c.analysis->nsettings,
                        CONING_SEC_SETTINGS, "method");
  if (!qm) {
    fprintf(stderr, "%s: analysis has no run settings\n", deck);
    return 2;
  }
  coning_integ_opts o;
  coning_run_settings_opts(
      (const coning_run_settings *)((const char *)c.s + qm->offset), &o);
  if (method) o.method = method;
  const size_t dim = coning_model_dim(m, c.p);
  double *y0 = malloc(2 * dim * sizeof *y0), *y1 = y0 + dim;
  if (m->init(c.p, y0, &err)) {
    fprintf(stderr, "%s\n", err.msg);
    return 2;
  }
  if (dcheck) return dense_check(&c, &o, y0) ? 3 : 0;
  if (xport) return export_case(xport, &c, &o, y0);
  coning_integ *w = coning_integ_alloc(m, c.p, &o, &err);
  if (!w) {
    fprintf(stderr, "%s\n", err.msg);
    return 2;
  }
  store s = {NULL, 0, 0, dim};
  s.cap = o.dt_out > 0 ? (size_t)(o.t_end / o.dt_out) + 3 : 10000000;
  s.buf = malloc(s.cap * (1 + dim) * sizeof *s.buf);
  double *tw = malloc(2 * (size_t)reps * sizeof *tw);
  if (!s.buf || !tw) return 4;
  coning_integ_stats st[2];
  /* interleaved: with samples, without, so that both see the same load */
  for (int r = 0; r < reps; r++)
    for (int mode = 0; mode < 2; mode++) {
      if (only >= 0 && mode != only) {
        tw[mode * reps + r] = 1;
        continue;
      }
      s.n = 0;
      double t0 = now_s();
      int rc = coning_integ_run(w, y0, mode == 0 ? keep : NULL, &s, y1,
                                &st[mode], &err);
      tw[mode * reps + r] = now_s() - t0;
      if (rc) {
        fprintf(stderr, "%s\n", err.msg);
        return 3;
      }
    }
  if (only >= 0) st[!only] = st[only]; /* the mode not run: a copy */
  const char *b = strrchr(deck, '/');
  for (int mode = 0; mode < 2; mode++) {
    double *v = tw + mode * reps;
    qsort(v, (size_t)reps, sizeof *v, cmp);
    printf("coning %-26s %-7s %s dim %zu steps %lu rejected %lu nfev %lu "
           "samples %lu rhs/step %.2f rhs/sample %.2f wall min %.6f med %.6f "
           "max %.6f\n",
           b ? b + 1 : deck, st[mode].method, mode ? "nosamples" : "samples  ",
           dim, st[mode].steps, st[mode].rejected, st[mode].nfev,
           st[mode].nsamples, (double)st[mode].nfev / (double)st[mode].steps,
           st[mode].nsamples ? (double)st[mode].nfev / (double)st[mode].nsamples
                             : 0.0,
           v[0], v[reps / 2], v[reps - 1]);
  }
  printf("coning %-26s samples/nosamples (median) %.3f\n", b ? b + 1 : deck,
         tw[reps / 2] / tw[reps + reps / 2]);
  if (csvdir && csv_run(&c, w, y0, csvdir, reps, b ? b + 1 : deck)) return 4;
  if (dump) { /* the last run's samples: rows of t, y (float64) */
    s.n = 0;
    coning_integ_run(w, y0, keep, &s, y1, NULL, &err);
    FILE *f = fopen(dump, "wb");
    if (!f || fwrite(s.buf, sizeof *s.buf * (1 + dim), s.n, f) != s.n) return 4;
    fclose(f);
  }
  if (final) {
    printf("final");
    for (size_t i = 0; i < dim; i++)
      printf(" %.17g", y1[i]);
    printf("\n");
  }
  free(tw);
  free(s.buf);
  free(y0);
  coning_integ_free(w);
  coning_case_release(&c);
  coning_deck_free(d);
  coning_units_free(u);
  return 0;
}
