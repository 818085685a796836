/* src/analysis/simulate.c -- integrate any model and write its histories.
 *
 * Streams DIR/timeseries.csv (one row per sample, columns t and the model's
 * outputs in display units), then plots of the main histories and, for
 * models that name a cone angle and a nutation phase signal, the coning
 * growth/decay rate over whole nutation cycles (DIR/coning_rate.csv and
 * plot). Results: final and extreme outputs, the fitted coning rate and
 * time constant at the start and end of the run, the nutation period. A
 * numerical failure keeps everything computed up to it. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cjson/cJSON.h>
#include "coning/analysis.h"
#include "coning/plot.h"
#include "coning/rate.h"
#include "coning/timeseries.h"

typedef struct {
  coning_run_settings run;
  int plots;          /* write PNG/SVG */
  int rate_window;    /* nutation cycles per local rate fit */
  double cone_limit;  /* rad; NAN: the model's cone_valid_max; 0: none */
  int progress_every; /* samples between progress reports */
} sim_settings;

static const coning_param settings[] = {
    CONING_RUN_PARAMS(sim_settings, run),
    CONING_PARAM_BOOL(CONING_SEC_SETTINGS, sim_settings, plots, "plots", 1,
                      "write PNG and SVG plots of the main histories"),
    CONING_PARAM_INT(CONING_SEC_SETTINGS, sim_settings, rate_window,
                     "rate_window", 6, 2, 100000,
                     "nutation cycles in each local coning-rate fit"),
    CONING_PARAM_INT(CONING_SEC_SETTINGS, sim_settings, progress_every,
                     "progress_every", 200, 1, 1e9,
                     "samples between progress reports"),
    CONING_PARAM_REAL(
        CONING_SEC_SETTINGS, sim_settings, cone_limit, "cone_limit", "rad", NAN,
        0, M_PI, CONING_F_DERIVED_OK,
        "stop when the cone angle exceeds this (default: the model's validity "
        "limit, e.g. 30 deg for small-angle equations; 0: never)"),
};

typedef struct {
  const coning_case *c;
  const sim_settings *s;
  coning_job *job;
  coning_csv *csv;
  coning_err *err;
  double *row; /* t + outputs, display units */
  double *out; /* outputs, SI */
  size_t nout;
  /* plotted outputs, decimated as they stream (memory independent of the
   * run's length; peaks kept) */
  coning_plot_decim *pd;
  size_t npl;
  int pl[8];
  double prow[8];
  coning_rate *rate;
  double *first, *last, *mx, *mn;
  size_t nsamp;
  int wrote_error;
  double cone_limit;           /* rad, 0: none */
  void *ws;                    /* the integrator's model workspace */
  const coning_quantity *outs; /* the output rows for this case */
} sim_ctx;

static int sample(double t, const double y[], size_t dim, void *vc)
{
  (void)dim;
  sim_ctx *x = vc;
  const coning_model *m = x->c->model;
  m->output(t, y, x->c->p, x->ws, x->out);
  x->row[0] = t;
  for (size_t i = 0; i < x->nout; i++) {
    double v = x->out[i];
    x->row[1 + i] = v * x->outs[i].scale;
    if (x->nsamp == 0) x->first[i] = v, x->mx[i] = v, x->mn[i] = v;
    if (v > x->mx[i]) x->mx[i] = v;
    if (v < x->mn[i]) x->mn[i] = v;
    x->last[i] = v;
  }
  x->nsamp++;
  if (x->job->series &&
      coning_timeseries_append_t(x->job->series, t, x->out, x->nout, x->err)) {
    x->wrote_error = 1;
    return -1;
  }
  if (x->csv && coning_csv_row(x->csv, x->row, x->err)) {
    x->wrote_error = 1;
    return -1;
  }
  if (x->cone_limit > 0 && m->cone_output >= 0 &&
      x->out[m->cone_output] > x->cone_limit) {
    /* a small-angle model past its range: what follows would be numbers
     * without meaning (the sample is kept, then the run stops) */
    coning_errf(x->err, CONING_ENUMERIC,
                "validity limit at t = %.9g s: cone angle %.6g deg exceeds "
                "%.6g deg, beyond which %s's equations (%s) do not hold "
                "(run.cone_limit: 0 to go on regardless)",
                t, x->out[m->cone_output] * 180.0 / M_PI,
                x->cone_limit * 180.0 / M_PI, m->name, m->cite);
    x->wrote_error = 1;
    return -1;
  }
  if (x->rate)
    coning_rate_add(x->rate, t, x->out[m->cone_output],
                    x->out[m->phase_output]);
  if (x->pd) {
    for (size_t j = 0; j < x->npl; j++)
      x->prow[j] = x->row[1 + x->pl[j]];
    coning_plot_decim_add(x->pd, t, x->prow);
  }
  if (x->job->progress && x->nsamp % (size_t)x->s->progress_every == 0)
    x->job->progress(x->job->progress_ctx, t / x->s->run.t_end, "simulate");
  return 0;
}

static void label_of(const coning_quantity *q, char *buf, size_t len)
{
  const char *u = coning_quantity_unit(q);
  if (!strcmp(u, "1"))
    snprintf(buf, len, "%s", q->name);
  else
    snprintf(buf, len, "%s (%s)", q->name, u);
}

/* the deck a case came from, for page titles (a sweep case has one) */
static const char *deck_file(const coning_case *c)
{
  return c->deck ? coning_deck_file(c->deck) : NULL;
}

static int write_plots(sim_ctx *x, coning_outdir *o, coning_err *err)
{
  const coning_model *m = x->c->model;
  coning_figure fig;
  memset(&fig, 0, sizeof fig);
  char ttl[200];
  fig.title =
      coning_plot_title(m->name, "histories", deck_file(x->c), ttl, sizeof ttl);
  const size_t cap = coning_plot_decim_cap(x->pd);
  double *cols = malloc(2 * cap * x->npl * sizeof *cols);
  if (!cols) return coning_errf(err, CONING_ENOMEM, "plot: out of memory");
  char labels[8][96];
  for (size_t j = 0; j < x->npl && j < CONING_PLOT_MAX_PANELS; j++) {
    coning_panel *p = &fig.panel[fig.npanels++];
    label_of(&x->outs[x->pl[j]], labels[j], sizeof labels[j]);
    p->xlabel = "t (s)";
    p->ylabel = labels[j];
    p->title = x->outs[x->pl[j]].doc;
    double *xs = cols + 2 * j * cap, *ys = xs + cap;
    const size_t n = coning_plot_decim_get(x->pd, j, xs, ys);
    p->series[0] = (coning_series){xs, ys, n, NULL, 0};
    p->nseries = 1;
  }
  int rc = coning_plot_write(&fig, o, "histories", err);
  free(cols);
  return rc;
}

static int cmp_double(const void *a, const void *b)
{
  const double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* The time-constant panel's y range: the central 80 % of the windows with a
 * margin of half their spread, at least 2 % of the median. A cone that
 * saturates (a flip ending at 90 deg) sends the last windows' time
 * constants to infinity, which would flatten the rest to a line at zero,
 * and a steady rate spans a few 1e-3 of its value, which PLplot labels
 * with repeated numbers; windows outside the range are clipped. tc is
 * sorted in place (a copy). */
static void tc_range(double *tc, size_t n, double *lo, double *hi)
{
  qsort(tc, n, sizeof *tc, cmp_double);
  const double a = tc[n / 10], b = tc[n - 1 - n / 10], med = tc[n / 2];
  const double pad = fmax(0.5 * (b - a), 0.02 * fabs(med));
  *lo = fmax(tc[0], a - pad) - 0.02 * fabs(med);
  *hi = fmin(tc[n - 1], b + pad) + 0.02 * fabs(med);
  if (!(*hi > *lo)) *lo = med - 1, *hi = med + 1;
}

static int rate_outputs(sim_ctx *x, coning_job *job, coning_err *err)
{
  const coning_model *m = x->c->model;
  size_t nc = coning_rate_ncycles(x->rate), win = (size_t)x->s->rate_window;
  const double scale = x->outs[m->cone_output].scale;
  double period = coning_rate_period(x->rate);
  coning_summary_result(job->summary, "nutation_period", period, "s",
                        "mean period of the nutation phase signal");
  if (nc < win) {
    coning_summary_result_text(job->summary, "coning_rate_note",
                               "fewer whole nutation cycles than rate_window: "
                               "no rate fitted");
    return CONING_OK;
  }
  double r0, r1, c0, c1;
  coning_rate_fit(x->rate, 0, win, &r0, &c0);
  coning_rate_fit(x->rate, nc - win, nc, &r1, &c1);
  coning_summary_result(job->summary, "coning_rate_start", r0, "1/s",
                        "ln(cone) slope over the first rate_window cycles "
                        "(> 0 grows)");
  coning_summary_result(job->summary, "coning_rate_end", r1, "1/s",
                        "ln(cone) slope over the last rate_window cycles");
  coning_summary_result(job->summary, "time_constant_start", 1.0 / fabs(r0),
                        "s", "1/|rate| at the start");
  coning_summary_result(job->summary, "time_constant_end", 1.0 / fabs(r1), "s",
                        "1/|rate| at the end");
  coning_summary_result(job->summary, "cone_cycle_mean_start", c0 * scale,
                        x->outs[m->cone_output].disp,
                        "cycle-mean cone angle over the first rate_window "
                        "cycles");
  coning_summary_result(job->summary, "cone_cycle_mean_end", c1 * scale,
                        x->outs[m->cone_output].disp,
                        "cycle-mean cone angle over the last rate_window "
                        "cycles");
  if (!job->out) return CONING_OK;

  /* the local rate history: centred windows */
  size_t nr = nc - win + 1;
  double *tt = malloc(5 * nr * sizeof *tt);
  if (!tt) return coning_errf(err, CONING_ENOMEM, "out of memory");
  double *cc = tt + nr, *rr = cc + nr, *tc = rr + nr, *ts = tc + nr;
  static const char *const names[] = {"t", "cone", "rate", "time_constant"};
  /* time constant in s, the unit of summary.json's time_constant_* (it was
   * min here: one unit per quantity across a run's files, issue 14); the
   * plot keeps minutes, the paper's */
  const char *units[] = {"s", x->outs[m->cone_output].disp, "1/s", "s"};
  static const char *const docs[] = {
      "middle of the fitting window (fit_cycles whole nutation cycles)",
      "cycle-mean cone angle over the window",
      "local coning rate: slope of ln(cone) over the window (+ growth)",
      "signed time constant 1/rate (+ growth, - decay)"};
  coning_csv *csv;
  int rc =
      coning_csv_open(job->out, "coning_rate.csv", 4, names, units, &csv, err);
  if (!rc) rc = coning_csv_describe(csv, docs, err);
  for (size_t k = 0; k < nr && !rc; k++) {
    double r, cm, t0, t1;
    coning_rate_fit(x->rate, k, k + win, &r, &cm);
    coning_rate_cycle(x->rate, k, &t0, NULL, NULL);
    coning_rate_cycle(x->rate, k + win - 1, &t1, NULL, NULL);
    tt[k] = 0.5 * (t0 + t1);
    cc[k] = cm * scale;
    rr[k] = r;
    tc[k] = (r > 0 ? 1.0 : -1.0) / fabs(r) / 60.0;
    double row[4] = {tt[k], cc[k], rr[k], (r > 0 ? 1.0 : -1.0) / fabs(r)};
    rc = coning_csv_row(csv, row, err);
  }
  rc = coning_csv_end(csv, rc, err);
  const sim_settings *s = x->s;
  if (!rc && s->plots) {
    coning_figure fig;
    memset(&fig, 0, sizeof fig);
    char ttl[200];
    fig.title = coning_plot_title(m->name, "coning rate", deck_file(x->c), ttl,
                                  sizeof ttl);
    fig.npanels = 2;
    fig.panel[0] = (coning_panel){.title = "cycle-mean cone angle",
                                  .xlabel = "t (s)",
                                  .ylabel = "cone (deg)",
                                  .logy = 1};
    fig.panel[0].series[0] = (coning_series){tt, cc, nr, NULL, 0};
    fig.panel[0].nseries = 1;
    fig.panel[1] =
        (coning_panel){.title = "coning time constant (+ growth, - decay)",
                       .xlabel = "cone (deg)",
                       .ylabel = "time constant (min)",
                       .logx = 1};
    memcpy(ts, tc, nr * sizeof *ts);
    tc_range(ts, nr, &fig.panel[1].ymin, &fig.panel[1].ymax);
    fig.panel[1].series[0] = (coning_series){cc, tc, nr, NULL, 1};
    fig.panel[1].nseries = 1;
    rc = coning_plot_write(&fig, job->out, "coning_rate", err);
  }
  free(tt);
  return rc;
}

static int sim_run(coning_job *job, coning_err *err)
{
  const coning_case *c = job->c;
  const coning_model *m = c->model;
  const sim_settings *s = c->s;
  coning_integ_opts o;
  coning_run_settings_opts(&s->run, &o);
  sim_ctx x;
  memset(&x, 0, sizeof x);
  x.c = c, x.s = s, x.job = job, x.err = err, x.nout = m->noutputs;
  x.cone_limit = isnan(s->cone_limit) ? m->cone_valid_max : s->cone_limit;
  size_t dim = coning_model_dim(m, c->p);
  int rc = CONING_OK;
  double *buf = calloc(6 * (m->noutputs + 1) + 2 * dim, sizeof *buf);
  coning_integ *w = NULL;
  if (!buf) return coning_errf(err, CONING_ENOMEM, "out of memory");
  x.row = buf, x.out = buf + m->noutputs + 1, x.first = x.out + m->noutputs + 1;
  x.last = x.first + m->noutputs + 1, x.mx = x.last + m->noutputs + 1;
  x.mn = x.mx + m->noutputs + 1;
  double *y0 = x.mn + m->noutputs + 1, *y1 = y0 + dim;
  coning_quantity *rows =
      m->outputs_for ? calloc(m->noutputs, sizeof *rows) : NULL;
  if (m->outputs_for && !rows) {
    rc = coning_errf(err, CONING_ENOMEM, "out of memory");
    goto out;
  }
  x.outs = coning_model_outputs(m, c->p, rows);
  if ((rc = m->init(c->p, y0, err))) goto out;
  if (!(w = coning_integ_alloc(m, c->p, &o, err))) {
    rc = err->code;
    goto out;
  }
  x.ws = coning_integ_ws(w);
  if (m->cone_output >= 0 && m->phase_output >= 0 &&
      !(x.rate = coning_rate_alloc())) {
    rc = coning_errf(err, CONING_ENOMEM, "out of memory");
    goto out;
  }
  if (job->out) {
    const char *names[128], *units[128];
    size_t nc = 1 + m->noutputs;
    if (nc > 128) nc = 128;
    names[0] = "t", units[0] = "s";
    for (size_t i = 0; i + 1 < nc; i++) {
      names[1 + i] = x.outs[i].name;
      units[1 + i] =
          x.outs[i].disp && *x.outs[i].disp ? x.outs[i].disp : x.outs[i].unit;
    }
    if ((rc = coning_csv_open(job->out, "timeseries.csv", nc, names, units,
                              &x.csv, err)) ||
        (rc = coning_model_csv_describe(x.csv, x.outs, nc - 1, err)))
      goto out;
    if (s->plots) {
      int pl[7];
      coning_model_plots(m, c->p, pl, 7);
      for (size_t j = 0; pl[j] >= 0 && j < 6; j++)
        if ((size_t)pl[j] < m->noutputs) x.pl[x.npl++] = pl[j];
      if (x.npl && !(x.pd = coning_plot_decim_alloc(
                         x.npl, CONING_PLOT_DECIM_BINS, o.t0, o.t_end))) {
        rc = coning_errf(err, CONING_ENOMEM, "out of memory");
        goto out;
      }
    }
  }
  if (job->series &&
      (rc = coning_timeseries_begin_model(job->series, m, c->p, err)))
    goto out;
  coning_integ_stats st;
  coning_err ierr;
  coning_err_clear(&ierr);
  int irc = coning_integ_run(w, y0, sample, &x, y1, &st, &ierr);
  if (x.wrote_error) irc = err->code, ierr = *err;

  /* whatever happened, keep what was computed */
  cJSON *js =
      cJSON_AddObjectToObject(coning_summary_json(job->summary), "integrator");
  cJSON_AddStringToObject(js, "method", st.method ? st.method : o.method);
  cJSON_AddNumberToObject(js, "rtol", o.rtol);
  cJSON_AddNumberToObject(js, "atol", o.atol);
  cJSON_AddNumberToObject(js, "steps", (double)st.steps);
  cJSON_AddNumberToObject(js, "rejected_steps", (double)st.rejected);
  cJSON_AddNumberToObject(js, "rhs_evaluations", (double)st.nfev);
  cJSON_AddNumberToObject(js, "jacobian_evaluations", (double)st.njev);
  cJSON_AddNumberToObject(js, "samples", (double)st.nsamples);
  cJSON_AddNumberToObject(js, "events", (double)st.nevents);
  cJSON_AddNumberToObject(js, "t_reached_s", st.t);
  cJSON_AddNumberToObject(js, "wall_s", st.wall_s);
  if (irc == CONING_ENUMERIC) {
    /* where it stopped, for a program (the Python binding's
     * NumericalError), besides the message for a person */
    cJSON *f =
        cJSON_AddObjectToObject(coning_summary_json(job->summary), "failure");
    cJSON_AddNumberToObject(f, "t_s", st.t);
    cJSON *sv = cJSON_AddArrayToObject(f, "state");
    cJSON *sn = cJSON_AddArrayToObject(f, "state_names");
    for (size_t i = 0; i < dim; i++) {
      const char *nm = m->state_name ? m->state_name(c->p, i) : NULL;
      char tmp[32];
      if (!nm) snprintf(tmp, sizeof tmp, "y[%zu]", i), nm = tmp;
      cJSON_AddItemToArray(sv, cJSON_CreateNumber(y1[i]));
      cJSON_AddItemToArray(sn, cJSON_CreateString(nm));
    }
    cJSON_AddStringToObject(f, "doc",
                            "time and state (SI) the integration reached "
                            "when it stopped; the results above are up to "
                            "there");
  }
  for (size_t i = 0; i < m->noutputs && x.nsamp; i++) {
    const coning_quantity *q = &x.outs[i];
    const char *u = coning_quantity_unit(q);
    char nm[128], doc[320];
    /* the meaning of each, from the output's own (summary.json, report) */
    snprintf(nm, sizeof nm, "%s_final", q->name);
    snprintf(doc, sizeof doc, "at the end of the run: %s", q->doc);
    coning_summary_result(job->summary, nm, x.last[i] * q->scale, u, doc);
    snprintf(nm, sizeof nm, "%s_max", q->name);
    snprintf(doc, sizeof doc, "largest over the run: %s", q->doc);
    coning_summary_result(job->summary, nm, x.mx[i] * q->scale, u, doc);
    snprintf(nm, sizeof nm, "%s_min", q->name);
    snprintf(doc, sizeof doc, "smallest over the run: %s", q->doc);
    coning_summary_result(job->summary, nm, x.mn[i] * q->scale, u, doc);
  }
  if (x.csv) {
    rc = coning_csv_commit(x.csv, err);
    x.csv = NULL;
  }
  if (!rc && x.rate) rc = rate_outputs(&x, job, err);
  if (!rc && x.pd && x.nsamp > 1) rc = write_plots(&x, job->out, err);
  if (irc) {
    *err = ierr;
    rc = irc;
  }
out:
  coning_csv_discard(x.csv);
  coning_integ_free(w);
  coning_rate_free(x.rate);
  coning_plot_decim_free(x.pd);
  free(rows);
  free(buf);
  return rc;
}

static int sim_check(const coning_case *c, coning_err *err)
{
  const coning_model *m = c->model;
  if (!m->rhs || !m->init || !m->output)
    return coning_errk(err, CONING_EINPUT, "analysis",
                       "model \"%s\" cannot be simulated (no equations of "
                       "motion); use one of its analyses",
                       m->name);
  return CONING_OK;
}

const coning_analysis coning_analysis_simulate = {
    .name = "simulate",
    .cite = "GSL odeiv2",
    .doc = "integrate the model; time series CSV, plots, coning rate",
    .settings = settings,
    .nsettings = CONING_COUNT(settings),
    .settings_size = sizeof(sim_settings),
    .models = NULL,
    .check = sim_check,
    .run = sim_run,
};
