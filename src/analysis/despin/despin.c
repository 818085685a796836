/* src/analysis/despin/despin.c -- despin simulations of the seed 001
 * spacecraft: resonance passage or trap, the avoidance torque of Eq. (45),
 * the Ref. 4 escape strategy as Sec. VI interprets it, and the Fig. 9
 * sequence (osculating "parabolic" surfaces under constant T_alpha).
 *
 * Every run integrates a despin model (despin_exact, despin_body or
 * despin_first_order) with the model's torque law and reduces the history
 * to windows of run.t_win seconds (about one long period): window means of
 * theta, Omega, omega1, P_alpha, of D = Lambda_alpha - Lambda_phi (Eqs. 26b,
 * 26d; D < 0 before resonance, > 0 after), of the osculating integrals
 * C* = L1 + x2 (Eq. 35) and K (Eq. 38d), and the torque impulse J.
 *
 * Trap test ("mean coning angle growing while Omega stalls", 001 Sec. I):
 * window k is stalled when the torque impulse between window centres J_k is
 * non-zero, the despin efficiency eta_k = (mean P_alpha_k - mean
 * P_alpha_k-1)/J_k is below run.eta_trap (free despin has eta = 1:
 * P_alpha-dot = T_alpha + periodic terms, Eq. 16) and the mean coning angle
 * grew by more than run.dtheta_trap. run.n_trap consecutive stalled windows
 * make a trap. Resonance is reached at the first window with mean D >= 0.
 *
 * Modes:
 *   run     one despin with the deck's torque law: despin_windows.csv,
 *           timeseries.csv, plots despin_histories (theta, omega1, Omega,
 *           T_alpha vs t) and omega_plane (omega1 vs -Omega with the
 *           resonance line of Eq. 29 and the despun line);
 *   avoid   Eq. (45) torque from run.Hx1max and run.Palpha_max, then
 *           constant-torque despins at run.f_pass and run.f_trap times it
 *           from run.nphase initial platform angles alpha0 + 2 pi k/n,
 *           the torque cut when its impulse equals the initial P_alpha;
 *           counts of trapped runs (avoid.csv, plot avoid);
 *   escape  the deck's escape law (torque: escape) against the same despin
 *           with the torque simply left on (constant law, same
 *           switch_stop); with run.escape_nphase > 1 also a scan of the
 *           platform phase counting trapped and escaped phases
 *           (escape_windows.csv, constant_windows.csv, escape_phases.csv,
 *           plot escape);
 *   fig9    constant torque; osculating surfaces of Eq. (37) at the
 *           window centres nearest run.fig9_t, with the unit circle of
 *           Eq. (39) and the (L1, L3) points of that window, all in the
 *           averaged variables (Eq. 33 inverted at every sample;
 *           fig9_windows.csv, plot fig9). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cjson/cJSON.h>
#include <gsl/gsl_math.h>
#include "coning/analysis.h"
#include "coning/despin.h"
#include "coning/history.h"
#include "coning/despin_avg.h"
#include "coning/plot.h"
#include "coning/timeseries.h"

enum { MODE_RUN = 0, MODE_AVOID, MODE_ESCAPE, MODE_FIG9 };
enum { FIG9_MAX = 6, PHASE_MAX = 64, SERIES_CAP = 20000 };
/* timeseries.csv (and the in-memory series): t, theta, omega1, Omega,
 * P_alpha, T_alpha, energy, plat_rate, D, ydot */
enum { NTS = 10 };

typedef struct {
  coning_run_settings run;
  int mode;
  double t_win;       /* window length, s */
  double eta_trap;    /* stalled if despin efficiency below this */
  double dtheta_trap; /* and mean theta grew by more than this, rad */
  int n_trap;         /* consecutive stalled windows = trap */
  double Hx1max;      /* Eq. (45): H x1max, N m s */
  double Pmax;        /* Eq. (45): P_alpha max, N m s */
  double f_pass, f_trap;
  int nphase;
  int esc_nphase;       /* escape: platform angles of the phase scan */
  double dtheta_escape; /* escaped: mean theta at despin this much lower */
  double fig9_t[FIG9_MAX];
  size_t nfig9;
  int plots;
} ds_settings;

static const coning_param settings[] = {
    CONING_RUN_PARAMS(ds_settings, run),
    CONING_PARAM_ENUM(
        CONING_SEC_SETTINGS, ds_settings, mode, "mode", "run|avoid|escape|fig9",
        0,
        "run: one despin; avoid: Eq. (45) demonstration; escape: switching "
        "law vs torque left on; fig9: osculating surfaces"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, ds_settings, t_win, "t_win", "s",
                      25.0, 0, INFINITY, CONING_F_GT_MIN,
                      "averaging window, about one long period (001: 22-29 s)"),
    CONING_PARAM_REAL(
        CONING_SEC_SETTINGS, ds_settings, eta_trap, "eta_trap", "1", 0.5, 0, 1,
        0,
        "window stalled if mean P_alpha falls by less than this fraction of "
        "the torque impulse"),
    CONING_PARAM_REAL(
        CONING_SEC_SETTINGS, ds_settings, dtheta_trap, "dtheta_trap", "rad",
        0.25 * M_PI / 180.0, 0, 1, 0,
        "and the window-mean coning angle grew by more than this"),
    CONING_PARAM_INT(CONING_SEC_SETTINGS, ds_settings, n_trap, "n_trap", 2, 1,
                     1000, "consecutive stalled windows that make a trap"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, ds_settings, Hx1max, "Hx1max",
                      "kg m^2/s", 550.0 * CONING_SLUG_FT2, 0, INFINITY, 0,
                      "Eq. (45): H x1-bar max (001: 550 ft-lb-s)"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, ds_settings, Pmax, "Palpha_max",
                      "kg m^2/s", 200.0 * CONING_SLUG_FT2, 0, INFINITY, 0,
                      "Eq. (45): P_alpha-bar max (001: 200 ft-lb-s)"),
    CONING_PARAM_REAL(
        CONING_SEC_SETTINGS, ds_settings, f_pass, "f_pass", "1", 1.25, 0, 100,
        CONING_F_GT_MIN,
        "avoid: torque factor above the Eq. (45) value (should pass)"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, ds_settings, f_trap, "f_trap", "1",
                      0.15, 0, 100, CONING_F_GT_MIN,
                      "avoid: torque factor well below it (may trap)"),
    CONING_PARAM_INT(CONING_SEC_SETTINGS, ds_settings, nphase, "nphase", 8, 1,
                     PHASE_MAX,
                     "avoid: initial platform angles alpha0 + 2 pi k/nphase"),
    CONING_PARAM_INT(
        CONING_SEC_SETTINGS, ds_settings, esc_nphase, "escape_nphase", 1, 1,
        PHASE_MAX,
        "escape: also scan alpha0 + 2 pi k/escape_nphase (1: no scan)"),
    CONING_PARAM_REAL(
        CONING_SEC_SETTINGS, ds_settings, dtheta_escape, "dtheta_escape", "rad",
        5.0 * M_PI / 180.0, 0, 1, 0,
        "escape: a trapped phase counts as escaped when the switched run is "
        "despun at a window-mean theta this much below the torque-on run's"),
    CONING_PARAM_VEC(CONING_SEC_SETTINGS, ds_settings, fig9_t, nfig9, "fig9_t",
                     "s", 0, INFINITY, 0, "fig9: snapshot times"),
    CONING_PARAM_BOOL(CONING_SEC_SETTINGS, ds_settings, plots, "plots", 1,
                      "write PNG and SVG plots"),
};

/* ---- one run --------------------------------------------------------------
 */
typedef struct {
  double t, th, Om, w1, Pa, D, Cs, K, J, E;
} ds_window;

typedef struct {
  ds_window *w;
  size_t nw, cap;
  coning_history *h; /* series for plots: t, theta, omega1, Omega, T, L1,
                        L3 */
  /* classification */
  int trapped, reached, locked;
  double t_trap, th_trap, t_res, th_mean_max, th_mean_final, Pa_final;
  double Om_final, w1_final, D_final, E0, E1, t_end;
  double t_despun, th_despun; /* first window with mean P_alpha <= 0 */
  double Pa0, J_tot;          /* initial P_alpha, whole-run torque impulse */
} ds_result;

typedef struct {
  const coning_model *m;
  const coning_despin_params *p;
  const coning_despin_sw *sw; /* the run's switching state (torque output) */
  const ds_settings *s;
  ds_result *r;
  coning_csv *csv;
  coning_timeseries *series; /* the job's in-memory series, or NULL */
  coning_err *err;
  double out[CONING_DESPIN_NOUT];
  /* window accumulator */
  double w0, sth, sOm, sw1, sPa, sD, sC, sK, sE, J, n;
  double t_prev, T_prev;
  int have_prev, failed;
} ds_ctx;

static void result_free(ds_result *r)
{
  free(r->w);
  coning_history_free(r->h);
  memset(r, 0, sizeof *r);
}

static int push_window(ds_ctx *x, double t_end)
{
  ds_result *r = x->r;
  if (x->n < 1) return 0;
  if (r->nw == r->cap) {
    size_t nc = r->cap ? 2 * r->cap : 64;
    ds_window *nw = realloc(r->w, nc * sizeof *nw);
    if (!nw) return -1;
    r->w = nw, r->cap = nc;
  }
  ds_window *w = &r->w[r->nw++];
  w->t = 0.5 * (x->w0 + t_end);
  w->th = x->sth / x->n;
  w->Om = x->sOm / x->n;
  w->w1 = x->sw1 / x->n;
  w->Pa = x->sPa / x->n;
  w->D = x->sD / x->n;
  w->Cs = x->sC / x->n;
  w->K = x->sK / x->n;
  w->E = x->sE / x->n;
  w->J = x->J;
  x->sth = x->sOm = x->sw1 = x->sPa = x->sD = x->sC = x->sK = x->sE = 0;
  x->J = 0, x->n = 0, x->w0 = t_end;
  return 0;
}

/* K of Eq. (38d) and C* of Eq. (35) at L1 = cos(theta), x2 = p_alpha,
 * y1 = phi - alpha (osculating, T_alpha = 0). */
static void integrals(const coning_despin_params *p, double L1, double x2,
                      double y1, double *Cs, double *K)
{
  const double A = p->A, B = p->B, C = p->C;
  *Cs = L1 + x2;
  *K = 0.5 * (0.5 * ((C - A) / C + (B - A) / B) * L1 * L1 - 2.0 * L1 * x2 +
              (A / p->B1 + 1.0) * x2 * x2 -
              2.0 * p->mu * p->eps * (A / (2.0 * C)) * x2 *
                  sqrt(fmax(0.0, 1.0 - L1 * L1)) * cos(y1));
}

static int sample(double t, const double y[], size_t dim, void *vc)
{
  ds_ctx *x = vc;
  const coning_despin_params *p = x->p;
  double ye[CONING_DESPIN_NSTATE];
  (void)dim;
  if (x->m == &coning_model_despin_body)
    coning_despin_from_body(p, y, ye);
  else
    memcpy(ye, y, sizeof ye);
  double *o = x->out;
  coning_despin_output_exact(p, x->sw, t, ye, o);
  const double th = o[CONING_DESPIN_O_THETA], c = cos(th);
  const double pa = o[CONING_DESPIN_O_PA], T = o[CONING_DESPIN_O_TALPHA];
  const double D = coning_despin_Lambda_alpha(p->A, p->B1, c, pa) -
                   coning_despin_Lambda_phi(p->A, p->B, p->C, c, pa);
  double Cs, K, L1v = c, L3v = sin(th) * cos(o[CONING_DESPIN_O_Y1]);
  double yb[4];
  /* the results come from the same variables whether or not a history is
   * kept for the plots (a run without files, a sweep case, the Python
   * package: the same C* slope as `coning run`) */
  if (x->s->mode == MODE_FIG9 &&
      coning_despin_to_averaged(p, ye, yb) == CONING_OK) {
    /* Fig. 9 is drawn in the averaged variables: (33) inverted */
    const double L1b = yb[CONING_DESPIN_AVG_L1];
    L1v = L1b;
    L3v = sqrt(fmax(0.0, 1.0 - L1b * L1b)) * cos(yb[CONING_DESPIN_AVG_Y1]);
    integrals(p, L1b, yb[CONING_DESPIN_AVG_X2], yb[CONING_DESPIN_AVG_Y1], &Cs,
              &K);
  } else if (x->s->mode == MODE_FIG9) {
    L1v = L3v = NAN; /* not invertible here (theta near 0): no point */
    integrals(p, c, pa, o[CONING_DESPIN_O_Y1], &Cs, &K);
  } else {
    integrals(p, c, pa, o[CONING_DESPIN_O_Y1], &Cs, &K);
  }
  ds_result *r = x->r;
  if (!x->have_prev) {
    x->w0 = t;
    r->E0 = o[CONING_DESPIN_O_ENERGY];
    r->Pa0 = o[CONING_DESPIN_O_PALPHA];
  } else {
    x->J += 0.5 * (T + x->T_prev) * (t - x->t_prev);
    r->J_tot += 0.5 * (T + x->T_prev) * (t - x->t_prev);
    if (t - x->w0 >= x->s->t_win * (1.0 - 1e-9) && push_window(x, t)) {
      x->failed = coning_errf(x->err, CONING_ENOMEM, "out of memory");
      return -1;
    }
  }
  x->sth += th, x->sOm += o[CONING_DESPIN_O_OMEGA];
  x->sw1 += o[CONING_DESPIN_O_OMEGA1], x->sPa += o[CONING_DESPIN_O_PALPHA];
  x->sD += D, x->sC += Cs, x->sK += K, x->sE += o[CONING_DESPIN_O_ENERGY];
  x->n += 1;
  x->t_prev = t, x->T_prev = T, x->have_prev = 1;
  r->E1 = o[CONING_DESPIN_O_ENERGY];
  r->Pa_final = o[CONING_DESPIN_O_PALPHA];
  r->t_end = t;
  if (r->h) {
    const double v[7] = {
        t,   th, o[CONING_DESPIN_O_OMEGA1], o[CONING_DESPIN_O_OMEGA], T,
        L1v, L3v};
    coning_history_add(r->h, v);
  }
  if (x->series) {
    /* the timeseries.csv columns in SI (mode_run's si_units; the CSV row
     * below is these times its scale) */
    const double si[NTS] = {t,
                            th,
                            o[CONING_DESPIN_O_OMEGA1],
                            o[CONING_DESPIN_O_OMEGA],
                            o[CONING_DESPIN_O_PALPHA],
                            T,
                            o[CONING_DESPIN_O_ENERGY],
                            o[CONING_DESPIN_O_PLAT],
                            D,
                            o[CONING_DESPIN_O_YDOT]};
    if (coning_timeseries_append(x->series, si, x->err)) {
      x->failed = x->err->code;
      return -1;
    }
  }
  if (x->csv) {
    double row[NTS] = {t,
                       th * 180.0 / M_PI,
                       o[CONING_DESPIN_O_OMEGA1],
                       o[CONING_DESPIN_O_OMEGA],
                       o[CONING_DESPIN_O_PALPHA] / CONING_SLUG_FT2,
                       T / CONING_FT_LBF,
                       o[CONING_DESPIN_O_ENERGY] / CONING_FT_LBF,
                       o[CONING_DESPIN_O_PLAT],
                       D,
                       o[CONING_DESPIN_O_YDOT]};
    if (coning_csv_row(x->csv, row, x->err)) {
      x->failed = x->err->code;
      return -1;
    }
  }
  return 0;
}

/* locked: resonance never reached, torque applied, and the platform still
 * turns with the rotor (|mean Omega| below a tenth of the resonance Omega):
 * the minimum-energy trap of Ref. 4 (001 Sec. I). */
static void classify(const ds_settings *s, double Om_r, ds_result *r)
{
  r->trapped = 0, r->reached = 0, r->locked = 0;
  r->t_trap = r->th_trap = r->t_res = r->t_despun = r->th_despun = NAN;
  r->th_mean_max = 0;
  int run = 0;
  for (size_t k = 0; k < r->nw; k++) {
    const ds_window *w = &r->w[k];
    if (w->th > r->th_mean_max) r->th_mean_max = w->th;
    if (!r->reached && w->D >= 0) r->reached = 1, r->t_res = w->t;
    if (isnan(r->t_despun) && w->Pa <= 0)
      r->t_despun = w->t, r->th_despun = w->th;
    if (k == 0) continue;
    const double J = 0.5 * (w->J + r->w[k - 1].J);
    const double eta = J != 0 ? (w->Pa - r->w[k - 1].Pa) / J : 1.0;
    const int stalled =
        J != 0 && eta < s->eta_trap && w->th - r->w[k - 1].th > s->dtheta_trap;
    run = stalled ? run + 1 : 0;
    if (!r->trapped && run >= s->n_trap) {
      r->trapped = 1;
      const ds_window *w0 = &r->w[k + 1 - (size_t)s->n_trap];
      r->t_trap = w0->t;
      r->th_trap = r->w[k - (size_t)s->n_trap].th;
    }
  }
  if (r->nw) {
    const ds_window *w = &r->w[r->nw - 1];
    r->th_mean_final = w->th;
    r->Om_final = w->Om;
    r->w1_final = w->w1;
    r->D_final = w->D;
    double J = 0;
    for (size_t k = 0; k < r->nw; k++)
      J += r->w[k].J;
    r->locked = !r->reached && J != 0 && fabs(w->Om) < 0.1 * fabs(Om_r);
  }
}

/* Whole-run despin efficiency: P_alpha-dot = T_alpha + periodic terms
 * (Eq. 16), so a free despin has 1; a trap far less. */
static double eff(const ds_result *r)
{
  return r->J_tot != 0 ? (r->Pa_final - r->Pa0) / r->J_tot : NAN;
}

static const char *outcome(const ds_result *r)
{
  if (r->trapped) return "trapped";
  if (r->reached) return "passed";
  if (r->locked) return "minimum_energy_trap";
  return "not_reached";
}

/* Integrate p (a copy the caller owns) with the case's model and
 * settings; fills r. keep: keep a series for plots. csv and series (begun
 * with the timeseries.csv columns) may be NULL. */
static int one_run(const coning_case *c, const coning_despin_params *p,
                   coning_csv *csv, coning_timeseries *series, int keep,
                   ds_result *r, coning_err *err)
{
  const ds_settings *s = c->s;
  const coning_model *m = c->model;
  coning_integ_opts o;
  coning_run_settings_opts(&s->run, &o);
  if (!(o.dt_out > 0)) o.dt_out = 0.05;
  memset(r, 0, sizeof *r);
  if (keep) {
    const double ns = o.t_end / o.dt_out + 2;
    if (!(r->h = coning_history_alloc(7, SERIES_CAP + 2, ns)))
      return coning_errf(err, CONING_ENOMEM, "out of memory");
  }
  double y0[CONING_DESPIN_B_NSTATE];
  int rc = m->init(p, y0, err);
  if (rc) return rc;
  coning_integ *w = coning_integ_alloc(m, p, &o, err);
  if (!w) return err->code ? err->code : CONING_ENOMEM;
  ds_ctx x;
  memset(&x, 0, sizeof x);
  x.m = m, x.p = p, x.s = s, x.r = r, x.csv = csv, x.err = err;
  x.series = series;
  x.sw = coning_integ_ws(w); /* reset to its start by the run */
  coning_integ_stats st;
  rc = coning_integ_run(w, y0, sample, &x, NULL, &st, err);
  coning_integ_free(w);
  if (x.failed) return x.failed;
  if (x.n >= 0.5 * s->t_win / o.dt_out) push_window(&x, r->t_end);
  classify(s, p->Omega_r, r);
  return rc;
}

/* ---- plots ----------------------------------------------------------------
 */
/* samples in the series */
static size_t nser(const ds_result *r)
{
  return r->h ? coning_history_n(r->h) : 0;
}

/* value j of series sample i */
static double ser(const ds_result *r, size_t i, int j)
{
  return coning_history_row(r->h, i)[j];
}

static double *column(const ds_result *r, int j, double scale)
{
  const size_t n = nser(r);
  double *v = malloc((n ? n : 1) * sizeof *v);
  if (v)
    for (size_t i = 0; i < n; i++)
      v[i] = ser(r, i, j) * scale;
  return v;
}

static int plot_run(coning_job *job, const coning_despin_params *p,
                    const ds_result *r, coning_err *err)
{
  double *t = column(r, 0, 1), *th = column(r, 1, 180.0 / M_PI);
  double *w1 = column(r, 2, 1), *Om = column(r, 3, 1);
  double *T = column(r, 4, 1.0 / CONING_FT_LBF), *mO = column(r, 3, -1);
  const size_t nw = r->nw ? r->nw : 1;
  double *wt = malloc(4 * nw * sizeof *wt), *wth = wt ? wt + nw : NULL;
  double *wmO = wt ? wt + 2 * nw : NULL, *ww1 = wt ? wt + 3 * nw : NULL;
  double line[8];
  int rc = CONING_OK;
  if (!t || !th || !w1 || !Om || !T || !mO || !wt) {
    rc = coning_errf(err, CONING_ENOMEM, "out of memory");
    goto out;
  }
  double thmax = 0;
  for (size_t k = 0; k < r->nw; k++)
    wt[k] = r->w[k].t, wth[k] = r->w[k].th * 180.0 / M_PI, wmO[k] = -r->w[k].Om,
    ww1[k] = r->w[k].w1;
  for (size_t i = 0; i < nser(r); i++)
    thmax = fmax(thmax, th[i]);
  coning_figure f;
  memset(&f, 0, sizeof f);
  f.title = "despin (001): coning angle, rates, motor torque";
  f.npanels = 4;
  f.panel[0] = (coning_panel){.title = "coning angle theta",
                              .xlabel = "t (s)",
                              .ylabel = "theta (deg)"};
  f.panel[0].series[0] = (coning_series){t, th, nser(r), "theta", 0};
  f.panel[0].series[1] = (coning_series){wt, wth, r->nw, "window mean", 1};
  f.panel[0].nseries = 2;
  f.panel[0].ymin = 0, f.panel[0].ymax = 1.4 * thmax; /* legend room */
  f.panel[1] = (coning_panel){
      .title = "rotor rate omega1", .xlabel = "t (s)", .ylabel = "rad/s"};
  f.panel[1].series[0] = (coning_series){t, w1, nser(r), NULL, 0};
  f.panel[1].nseries = 1;
  f.panel[2] = (coning_panel){.title = "platform relative rate Omega",
                              .xlabel = "t (s)",
                              .ylabel = "rad/s"};
  f.panel[2].series[0] = (coning_series){t, Om, nser(r), NULL, 0};
  f.panel[2].nseries = 1;
  f.panel[3] = (coning_panel){
      .title = "motor torque T_alpha", .xlabel = "t (s)", .ylabel = "ft lbf"};
  f.panel[3].series[0] = (coning_series){t, T, nser(r), NULL, 0};
  f.panel[3].nseries = 1;
  if ((rc = coning_plot_write(&f, job->out, "despin_histories", err))) goto out;
  /* omega1 vs -Omega with the resonance line (Eq. 29, Fig. 3) */
  double xmax = 0, xmin = 0;
  for (size_t i = 0; i < nser(r); i++)
    xmax = fmax(xmax, mO[i]), xmin = fmin(xmin, mO[i]);
  xmax = fmax(1.1 * xmax, 1.2 * fabs(p->Omega_r));
  /* a platform driven past despin (Omega > 0) must stay on the plot */
  xmin *= 1.1;
  double ymax = 0;
  for (size_t i = 0; i < nser(r); i++)
    ymax = fmax(ymax, w1[i]);
  /* the lines end at 1.08 x the largest omega1: the legend sits above */
  const double ye = 1.08 * ymax;
  line[0] = 0, line[1] = fmin(xmax, ye / p->gamma), line[2] = 0;
  line[3] = p->gamma * line[1];
  line[4] = 0, line[5] = fmin(xmax, ye), line[6] = 0, line[7] = line[5];
  memset(&f, 0, sizeof f);
  f.npanels = 1;
  f.height = 600;
  f.panel[0] = (coning_panel){.title = "omega1 vs -Omega: resonance line "
                                       "omega1 = -gamma Omega (001 Eq. 29)",
                              .xlabel = "-Omega (rad/s)",
                              .ylabel = "omega1 (rad/s)"};
  f.panel[0].series[0] = (coning_series){mO, w1, nser(r), "trajectory", 1};
  f.panel[0].series[1] =
      (coning_series){line, line + 2, 2, "resonance line", 0};
  f.panel[0].series[2] = (coning_series){line + 4, line + 6, 2, "despun", 2};
  f.panel[0].series[3] =
      (coning_series){wmO, ww1, r->nw, "window means (t_win)", 0};
  f.panel[0].nseries = 4;
  f.panel[0].xmin = xmin, f.panel[0].xmax = xmax;
  f.panel[0].ymin = 0, f.panel[0].ymax = 1.6 * ymax; /* legend room */
  rc = coning_plot_write(&f, job->out, "omega_plane", err);
out:
  free(t), free(th), free(w1), free(Om), free(T), free(mO), free(wt);
  return rc;
}

static int write_windows(coning_job *job, const char *name, const ds_result *r,
                         coning_err *err)
{
  static const char *const names[] = {
      "t",      "theta_mean", "Omega_mean", "omega1_mean", "P_alpha_mean",
      "D_mean", "C_star",     "K",          "impulse",     "energy"};
  static const char *const units[] = {"s",           "deg",   "rad/s", "rad/s",
                                      "slug ft^2/s", "1",     "1",     "1",
                                      "ft lbf s",    "ft lbf"};
  static const char *const docs[] = {
      "centre of the averaging window (run.t_win)",
      "window mean of the nutation angle theta",
      "window mean of the rotor rate Omega relative to the platform",
      "window mean of the platform spin omega1",
      "window mean of the rotor's relative angular momentum P_alpha",
      "window mean of D = Lambda_alpha - Lambda_phi (resonance: D = 0)",
      "window mean of C* = L1 + p_alpha (Eq. 35)",
      "window mean of K (Eq. 38d)",
      "motor torque impulse over the window",
      "window mean of the kinetic energy"};
  coning_csv *csv;
  int rc = coning_csv_open(job->out, name, 10, names, units, &csv, err);
  if (!rc) rc = coning_csv_describe(csv, docs, err);
  for (size_t k = 0; k < r->nw && !rc; k++) {
    const ds_window *w = &r->w[k];
    double row[10] = {w->t,
                      w->th * 180 / M_PI,
                      w->Om,
                      w->w1,
                      w->Pa / CONING_SLUG_FT2,
                      w->D,
                      w->Cs,
                      w->K,
                      w->J / CONING_FT_LBF,
                      w->E / CONING_FT_LBF};
    rc = coning_csv_row(csv, row, err);
  }
  return coning_csv_end(csv, rc, err);
}

static void report(coning_summary *S, const char *pre, const ds_result *r,
                   double H)
{
  char nm[96];
#define RES(key, v, u, d)                                                      \
  do {                                                                         \
    snprintf(nm, sizeof nm, "%s%s", pre, key);                                 \
    coning_summary_result(S, nm, v, u, d);                                     \
  } while (0)
  snprintf(nm, sizeof nm, "%soutcome", pre);
  coning_summary_result_text(S, nm, outcome(r));
  RES("t_resonance", r->t_res, "s", "first window with mean D >= 0");
  RES("t_trap", r->t_trap, "s", "start of the trap (NAN: none)");
  RES("theta_at_trap", r->th_trap * 180 / M_PI, "deg", NULL);
  RES("theta_mean_max", r->th_mean_max * 180 / M_PI, "deg",
      "largest window-mean coning angle");
  RES("theta_mean_final", r->th_mean_final * 180 / M_PI, "deg", NULL);
  RES("t_despun", r->t_despun, "s",
      "first window with mean P_alpha <= 0 (platform despun)");
  RES("theta_mean_despun", r->th_despun * 180 / M_PI, "deg",
      "window-mean coning angle when despun");
  RES("Omega_mean_final", r->Om_final, "rad/s", NULL);
  RES("omega1_mean_final", r->w1_final, "rad/s", NULL);
  RES("D_mean_final", r->D_final, "1", "Lambda_alpha - Lambda_phi");
  RES("P_alpha_final", r->Pa_final / CONING_SLUG_FT2, "slug ft^2/s", NULL);
  RES("energy_gain", (r->E1 - r->E0) / CONING_FT_LBF, "ft lbf", NULL);
  RES("despin_efficiency", eff(r), "1",
      "(P_alpha end - P_alpha start)/torque impulse; 1 = free despin");
  /* Eq. (35): sqrt(1 - x1^2) + x2 = (T/H) t + C*: least-squares slope of
   * the window means of C* = cos(theta) + p_alpha against t, and the mean
   * torque over the run divided by H */
  double st = 0, sc = 0, stt = 0, stc = 0, J = 0, n = (double)r->nw;
  for (size_t k = 0; k < r->nw; k++) {
    const ds_window *w = &r->w[k];
    st += w->t, sc += w->Cs, stt += w->t * w->t, stc += w->t * w->Cs;
    J += w->J;
  }
  const double den = n * stt - st * st;
  RES("C_star_rate", n > 2 && den > 0 ? (n * stc - st * sc) / den : NAN, "1/s",
      "slope of window-mean C* = cos(theta) + p_alpha (Eq. 35)");
  RES("C_star_rate_eq35", r->t_end > 0 ? J / r->t_end / H : NAN, "1/s",
      "mean T_alpha / H, the slope Eq. (35) predicts");
#undef RES
}

/* ---- modes ----------------------------------------------------------------
 */
static int mode_run(coning_job *job, coning_err *err)
{
  const coning_case *c = job->c;
  const ds_settings *s = c->s;
  coning_despin_params p = *(const coning_despin_params *)c->p;
  coning_csv *csv = NULL;
  ds_result r;
  int rc;
  static const char *const names[NTS] = {
      "t",       "theta",  "omega1",    "Omega", "P_alpha",
      "T_alpha", "energy", "plat_rate", "D",     "ydot"};
  static const char *const units[NTS] = {
      "s",      "deg",    "rad/s", "rad/s", "slug ft^2/s",
      "ft lbf", "ft lbf", "rad/s", "1",     "1"};
  /* the model's own meanings where the column is one of its outputs */
  const coning_quantity *q = c->model->outputs;
  const int has = c->model->noutputs == CONING_DESPIN_NOUT;
  const char *docs[NTS] = {
      "time since the start of the run",
      has ? q[CONING_DESPIN_O_THETA].doc : "nutation angle theta",
      has ? q[CONING_DESPIN_O_OMEGA1].doc : "platform spin omega1",
      has ? q[CONING_DESPIN_O_OMEGA].doc : "rotor rate Omega",
      has ? q[CONING_DESPIN_O_PALPHA].doc : "rotor momentum P_alpha",
      "motor torque T_alpha on the rotor",
      has ? q[CONING_DESPIN_O_ENERGY].doc : "kinetic energy",
      has ? q[CONING_DESPIN_O_PLAT].doc : NULL,
      "D = Lambda_alpha - Lambda_phi (resonance at D = 0)",
      has ? q[CONING_DESPIN_O_YDOT].doc : NULL};
  /* the same columns in memory: SI values, the CSV's units as display */
  static const char *const si_units[NTS] = {
      "s", "rad", "rad/s", "rad/s", "kg m^2/s", "N m", "J", "rad/s", "1", "1"};
  const double scale[NTS] = {1,
                             180.0 / M_PI,
                             1,
                             1,
                             1.0 / CONING_SLUG_FT2,
                             1.0 / CONING_FT_LBF,
                             1.0 / CONING_FT_LBF,
                             1,
                             1,
                             1};
  if (job->series) {
    rc = coning_timeseries_begin(job->series, NTS, names, si_units, docs, err);
    for (size_t j = 0; j < NTS && !rc; j++)
      rc = coning_timeseries_set_display(job->series, j, units[j], scale[j],
                                         err);
    if (rc) return rc;
  }
  if (job->out) {
    if ((rc = coning_csv_open(job->out, "timeseries.csv", NTS, names, units,
                              &csv, err)))
      return rc;
    if ((rc = coning_csv_describe(csv, docs, err)))
      return coning_csv_end(csv, rc, err);
  }
  rc = one_run(c, &p, csv, job->series, job->out && s->plots, &r, err);
  report(job->summary, "", &r, p.H);
  if (csv) rc = coning_csv_end(csv, rc, err);
  if (!rc && job->out) rc = write_windows(job, "despin_windows.csv", &r, err);
  if (!rc && job->out && s->plots) rc = plot_run(job, &p, &r, err);
  result_free(&r);
  return rc;
}

static int mode_avoid(coning_job *job, coning_err *err)
{
  const coning_case *c = job->c;
  const ds_settings *s = c->s;
  const coning_despin_params *p0 = c->p;
  coning_summary *S = job->summary;
  const double T45 =
      coning_despin_T_avoid(p0->eps, p0->mu, p0->C, s->Hx1max, s->Pmax);
  const double sgn = p0->T_alpha > 0 ? 1.0 : -1.0; /* default: despin */
  coning_summary_result(S, "T_avoid", T45 / CONING_FT_LBF, "ft lbf",
                        "Eq. (45): |eps mu H x1max P_alpha max/(2C)|");
  const double fac[2] = {s->f_pass, s->f_trap};
  const char *tag[2] = {"pass_torque", "low_torque"};
  const int np = s->nphase;
  int ntrap[2] = {0, 0}, ndesp[2] = {0, 0}, rc = CONING_OK;
  double *th = calloc((size_t)(2 * np) * 2 * 512, sizeof *th);
  size_t nwk[2][PHASE_MAX];
  coning_csv *csv = NULL;
  if (!th) return coning_errf(err, CONING_ENOMEM, "out of memory");
  if (job->out) {
    static const char *const names[] = {
        "factor",           "T_alpha",       "alpha0",
        "trapped",          "t_trap",        "theta_mean_max",
        "theta_mean_final", "P_alpha_final", "efficiency"};
    static const char *const units[] = {
        "1", "ft lbf", "deg", "1", "s", "deg", "deg", "slug ft^2/s", "1"};
    enum { NCOL = CONING_COUNT(names) };
    _Static_assert(CONING_COUNT(units) == NCOL, "avoid.csv");
    if ((rc = coning_csv_open(job->out, "avoid.csv", NCOL, names, units, &csv,
                              err)))
      goto out;
  }
  for (int f = 0; f < 2 && !rc; f++)
    for (int k = 0; k < np && !rc; k++) {
      coning_despin_params p = *p0;
      p.torque = CONING_DESPIN_T_CONSTANT;
      p.T_alpha = sgn * fac[f] * T45;
      p.alpha0 = p0->alpha0 + 2.0 * M_PI * k / np;
      /* torque off once its impulse equals the initial P_alpha: the
       * platform is then despun unless the resonance took the momentum
       * (left on, it would spin the platform the other way) */
      double y0[CONING_DESPIN_NSTATE];
      if ((rc = coning_despin_initial(&p, y0, err))) break;
      p.t_on = 0;
      p.t_off = fabs(y0[CONING_DESPIN_PALPHA] / p.T_alpha);
      ds_result r;
      rc = one_run(c, &p, NULL, NULL, 0, &r, err);
      if (rc) {
        coning_err_prefix(err, "avoid run %s, alpha0 = %g rad: ", tag[f],
                          p.alpha0);
        result_free(&r);
        break;
      }
      ntrap[f] += r.trapped;
      /* despun: the torque impulse went into P_alpha (efficiency > 0.8)
       * and P_alpha ended within 20 % of its start value of zero -- a test
       * independent of the window trap detector */
      ndesp[f] += eff(&r) > 0.8 && fabs(r.Pa_final) < 0.2 * fabs(r.Pa0);
      nwk[f][k] = r.nw < 512 ? r.nw : 512;
      double *v = th + ((size_t)(f * np + k)) * 2 * 512;
      for (size_t i = 0; i < nwk[f][k]; i++)
        v[i] = r.w[i].t, v[512 + i] = r.w[i].th * 180 / M_PI;
      if (csv) {
        double row[9] = {fac[f],
                         p.T_alpha / CONING_FT_LBF,
                         p.alpha0 * 180 / M_PI,
                         (double)r.trapped,
                         r.t_trap,
                         r.th_mean_max * 180 / M_PI,
                         r.th_mean_final * 180 / M_PI,
                         r.Pa_final / CONING_SLUG_FT2,
                         eff(&r)};
        rc = coning_csv_row(csv, row, err);
      }
      result_free(&r);
    }
  if (rc) goto out;
  coning_summary_result(S, "T_pass", s->f_pass * T45 / CONING_FT_LBF, "ft lbf",
                        "f_pass x Eq. (45) torque");
  coning_summary_result(S, "T_low", s->f_trap * T45 / CONING_FT_LBF, "ft lbf",
                        "f_trap x Eq. (45) torque");
  coning_summary_result(S, "n_runs", np, "1", "runs per torque");
  coning_summary_result(S, "n_trapped_pass_torque", ntrap[0], "1", NULL);
  coning_summary_result(S, "n_trapped_low_torque", ntrap[1], "1", NULL);
  coning_summary_result(S, "n_despun_pass_torque", ndesp[0], "1",
                        "efficiency > 0.8 and |P_alpha| < 0.2 P_alpha0");
  coning_summary_result(S, "n_despun_low_torque", ndesp[1], "1", NULL);
  if (csv) {
    rc = coning_csv_commit(csv, err);
    csv = NULL;
  }
  if (!rc && job->out && s->plots) {
    coning_figure fg;
    memset(&fg, 0, sizeof fg);
    fg.npanels = 2;
    fg.title = "window-mean coning angle: torque above / below Eq. (45)";
    char ttl[2][96];
    for (int f = 0; f < 2; f++) {
      snprintf(ttl[f], sizeof ttl[f], "T = %.3g ft lbf: %d of %d trapped",
               s->f_pass * (f == 0) * T45 / CONING_FT_LBF +
                   s->f_trap * (f == 1) * T45 / CONING_FT_LBF,
               ntrap[f], np);
      fg.panel[f] = (coning_panel){
          .title = ttl[f], .xlabel = "t (s)", .ylabel = "mean theta (deg)"};
      for (int k = 0; k < np && k < CONING_PLOT_MAX_SERIES; k++) {
        double *v = th + ((size_t)(f * np + k)) * 2 * 512;
        fg.panel[f].series[k] = (coning_series){v, v + 512, nwk[f][k], NULL, 0};
        fg.panel[f].nseries++;
      }
    }
    rc = coning_plot_write(&fg, job->out, "avoid", err);
  }
out:
  coning_csv_discard(csv);
  free(th);
  return rc;
}

/* Escape phase scan: for alpha0 + 2 pi k/n, the torque left on and the
 * escape law. A phase is trapped when the torque-on run is (trap test
 * above); it escaped when the switched run is despun (window-mean P_alpha
 * <= 0) at a window-mean coning angle at least run.dtheta_escape below the
 * torque-on run's (which is despun, if at all, only after the trap has
 * pumped up the coning). escape_phases.csv and counts in the summary. */
static int escape_scan(coning_job *job, coning_err *err)
{
  const coning_case *c = job->c;
  const ds_settings *s = c->s;
  const coning_despin_params *p0 = c->p;
  const int np = s->esc_nphase;
  int ntrap = 0, nesc = 0, ndesp = 0, rc = CONING_OK;
  coning_csv *csv = NULL;
  if (job->out) {
    static const char *const names[] = {
        "alpha0",       "trapped_on",      "theta_despun_on", "t_despun_on",
        "theta_max_sw", "theta_despun_sw", "t_despun_sw",     "escaped"};
    static const char *const units[] = {"deg", "1",   "deg", "s",
                                        "deg", "deg", "s",   "1"};
    enum { NCOL = CONING_COUNT(names) };
    _Static_assert(CONING_COUNT(units) == NCOL, "escape.csv");
    if ((rc = coning_csv_open(job->out, "escape_phases.csv", NCOL, names, units,
                              &csv, err)))
      return rc;
  }
  for (int k = 0; k < np && !rc; k++) {
    coning_despin_params pe = *p0, pc = *p0;
    pe.alpha0 = pc.alpha0 = p0->alpha0 + 2.0 * M_PI * k / np;
    pc.torque = CONING_DESPIN_T_CONSTANT;
    ds_result re, rcst;
    memset(&re, 0, sizeof re);
    rc = one_run(c, &pc, NULL, NULL, 0, &rcst, err);
    if (!rc) rc = one_run(c, &pe, NULL, NULL, 0, &re, err);
    if (rc) {
      coning_err_prefix(err, "escape scan, alpha0 = %g rad: ", pe.alpha0);
    } else {
      const int tr = rcst.trapped;
      const double on = isnan(rcst.th_despun) ? INFINITY : rcst.th_despun;
      const int esc =
          tr && !isnan(re.th_despun) && re.th_despun < on - s->dtheta_escape;
      ntrap += tr, nesc += esc, ndesp += !isnan(re.t_despun);
      if (csv) {
        double row[8] = {pe.alpha0 * 180 / M_PI,
                         (double)tr,
                         rcst.th_despun * 180 / M_PI,
                         rcst.t_despun,
                         re.th_mean_max * 180 / M_PI,
                         re.th_despun * 180 / M_PI,
                         re.t_despun,
                         (double)esc};
        rc = coning_csv_row(csv, row, err);
      }
    }
    result_free(&re);
    result_free(&rcst);
  }
  if (!rc) {
    coning_summary *S = job->summary;
    coning_summary_result(S, "scan_n_phases", np, "1", NULL);
    coning_summary_result(S, "scan_n_trapped_on", ntrap, "1",
                          "phases trapped with the torque left on");
    coning_summary_result(S, "scan_n_escaped", nesc, "1",
                          "of those, despun by the escape law at a mean "
                          "theta dtheta_escape lower");
    coning_summary_result(S, "scan_n_despun_sw", ndesp, "1",
                          "phases the escape law despun");
  }
  if (csv) {
    rc = coning_csv_end(csv, rc, err);
  }
  return rc;
}

static int mode_escape(coning_job *job, coning_err *err)
{
  const coning_case *c = job->c;
  const ds_settings *s = c->s;
  coning_despin_params pe = *(const coning_despin_params *)c->p;
  coning_despin_params pc = pe;
  ds_result re, rcst;
  memset(&re, 0, sizeof re);
  memset(&rcst, 0, sizeof rcst);
  /* reference: the same despin with the torque left on */
  pc.torque = CONING_DESPIN_T_CONSTANT;
  const int keep = job->out && s->plots;
  int rc = one_run(c, &pc, NULL, NULL, keep, &rcst, err);
  if (!rc) rc = one_run(c, &pe, NULL, NULL, keep, &re, err);
  report(job->summary, "constant_", &rcst, pc.H);
  report(job->summary, "escape_", &re, pe.H);
  if (!rc && s->esc_nphase > 1) rc = escape_scan(job, err);
  if (!rc && job->out) rc = write_windows(job, "escape_windows.csv", &re, err);
  if (!rc && job->out)
    rc = write_windows(job, "constant_windows.csv", &rcst, err);
  if (!rc && keep) {
    double *t1 = column(&rcst, 0, 1), *a1 = column(&rcst, 1, 180 / M_PI);
    double *t2 = column(&re, 0, 1), *a2 = column(&re, 1, 180 / M_PI);
    double *T2 = column(&re, 4, 1 / CONING_FT_LBF);
    double *w = malloc(4 * (re.nw + rcst.nw + 1) * sizeof *w);
    if (t1 && a1 && t2 && a2 && T2 && w) {
      double *wt1 = w, *wa1 = w + rcst.nw, *wt2 = wa1 + rcst.nw;
      double *wa2 = wt2 + re.nw, *wp1 = wa2 + re.nw, *wp2 = wp1 + rcst.nw;
      for (size_t k = 0; k < rcst.nw; k++)
        wt1[k] = rcst.w[k].t, wa1[k] = rcst.w[k].th * 180 / M_PI,
        wp1[k] = rcst.w[k].Pa / CONING_SLUG_FT2;
      for (size_t k = 0; k < re.nw; k++)
        wt2[k] = re.w[k].t, wa2[k] = re.w[k].th * 180 / M_PI,
        wp2[k] = re.w[k].Pa / CONING_SLUG_FT2;
      coning_figure fg;
      memset(&fg, 0, sizeof fg);
      fg.title = "resonance trap: torque left on vs Ref. 4 switching";
      fg.npanels = 3;
      fg.panel[0] = (coning_panel){
          .title = "coning angle", .xlabel = "t (s)", .ylabel = "theta (deg)"};
      fg.panel[0].series[0] =
          (coning_series){t1, a1, nser(&rcst), "torque on", 0};
      fg.panel[0].series[1] = (coning_series){t2, a2, nser(&re), "switched", 0};
      fg.panel[0].series[2] = (coning_series){wt1, wa1, rcst.nw, "mean, on", 1};
      fg.panel[0].series[3] = (coning_series){wt2, wa2, re.nw, "mean, sw", 1};
      fg.panel[0].nseries = 4;
      /* headroom above the data for the four legend entries */
      double amax = 0;
      for (size_t i = 0; i < nser(&rcst); i++)
        amax = fmax(amax, a1[i]);
      for (size_t i = 0; i < nser(&re); i++)
        amax = fmax(amax, a2[i]);
      fg.panel[0].ymin = 0, fg.panel[0].ymax = 1.7 * amax;
      fg.panel[1] = (coning_panel){.title = "window-mean P_alpha",
                                   .xlabel = "t (s)",
                                   .ylabel = "slug ft^2/s"};
      fg.panel[1].series[0] = (coning_series){wt1, wp1, rcst.nw, "on", 0};
      fg.panel[1].series[1] = (coning_series){wt2, wp2, re.nw, "switched", 0};
      fg.panel[1].nseries = 2;
      fg.panel[2] = (coning_panel){.title = "switched motor torque",
                                   .xlabel = "t (s)",
                                   .ylabel = "ft lbf"};
      fg.panel[2].series[0] = (coning_series){t2, T2, nser(&re), NULL, 0};
      fg.panel[2].nseries = 1;
      rc = coning_plot_write(&fg, job->out, "escape", err);
    } else {
      rc = coning_errf(err, CONING_ENOMEM, "out of memory");
    }
    free(t1), free(a1), free(t2), free(a2), free(T2), free(w);
  }
  result_free(&re);
  result_free(&rcst);
  return rc;
}

static int mode_fig9(coning_job *job, coning_err *err)
{
  const coning_case *c = job->c;
  const ds_settings *s = c->s;
  coning_despin_params p = *(const coning_despin_params *)c->p;
  ds_result r;
  int rc = one_run(c, &p, NULL, NULL, job->out != NULL, &r, err);
  report(job->summary, "", &r, p.H);
  if (rc || !job->out) goto out;
  if ((rc = write_windows(job, "fig9_windows.csv", &r, err))) goto out;
  /* Eq. (37): L3 = (d0 + d1 L1 + d2 L1^2)/[mu eps (C* - L1)/C], with
   * d0 = C*^2 (1/A + 1/B1) - 2K/A (Eq. 38a read with C* squared: expanding
   * Eq. (38d) with x2 = C* - L1 gives C*^2; the OCR shows C*), d1, d2 of
   * Eqs. (38b)-(38c). */
  enum { NL = 400 };
  size_t nsnap = 0;
  char ttl[FIG9_MAX][96];
  /* per snapshot: L1 grid, Eq. (37) L3, motion L1, motion L3; then the
   * upper half circle of Eq. (39) on the grid */
  double *buf = malloc((4 * FIG9_MAX + 1) * NL * sizeof *buf);
  if (!buf) {
    rc = coning_errf(err, CONING_ENOMEM, "out of memory");
    goto out;
  }
  double *circ = buf + 4 * FIG9_MAX * NL;
  coning_figure fg;
  memset(&fg, 0, sizeof fg);
  fg.title = "osculating surfaces (Eq. 37) and unit sphere (Eq. 39), "
             "L1-L3 projection (001 Fig. 9)";
  const double A = p.A, B = p.B, C = p.C, B1 = p.B1;
  for (size_t j = 0; j < s->nfig9 && j < FIG9_MAX; j++) {
    size_t kb = 0;
    for (size_t k = 0; k < r.nw; k++)
      if (fabs(r.w[k].t - s->fig9_t[j]) < fabs(r.w[kb].t - s->fig9_t[j]))
        kb = k;
    if (!r.nw) break;
    const ds_window *w = &r.w[kb];
    const double Cs = w->Cs, K = w->K;
    const double d0 = Cs * Cs * (1 / A + 1 / B1) - 2 * K / A;
    const double d1 = -Cs * (4 / A + 2 / B1);
    const double d2 = 4 / A - (B + C) / (2 * B * C) + 1 / B1;
    const double L1lo = 0.9;
    double *gx = buf + (4 * j) * NL, *gy = gx + NL, *mx = gy + NL;
    double *my = mx + NL;
    size_t n = 0;
    for (int i = 0; i < NL; i++) {
      const double L1 = L1lo + (1.0 - L1lo) * i / (NL - 1);
      gx[i] = L1;
      gy[i] = (d0 + d1 * L1 + d2 * L1 * L1) / (p.mu * p.eps * (Cs - L1) / C);
      circ[i] = sqrt(fmax(0.0, 1 - L1 * L1));
    }
    /* the window's (L1, L3) points, thinned to NL */
    size_t inwin = 0;
    for (size_t i = 0; i < nser(&r); i++)
      inwin += fabs(ser(&r, i, 0) - w->t) <= 0.5 * s->t_win;
    const size_t th = inwin / NL + 1;
    for (size_t i = 0, q = 0; i < nser(&r) && n < NL; i++)
      if (fabs(ser(&r, i, 0) - w->t) <= 0.5 * s->t_win && q++ % th == 0 &&
          isfinite(ser(&r, i, 5)))
        mx[n] = ser(&r, i, 5), my[n] = ser(&r, i, 6), n++;
    snprintf(ttl[j], sizeof ttl[j], "t = %.0f s: C* = %.4f, K = %.5f", w->t, Cs,
             K);
    coning_panel *q = &fg.panel[nsnap++];
    *q = (coning_panel){.title = ttl[j], .xlabel = "L1", .ylabel = "L3"};
    q->series[0] = (coning_series){gx, gy, NL, "Eq. (37)", 0};
    q->series[1] = (coning_series){gx, circ, NL, "sphere", 2};
    q->series[2] = (coning_series){mx, my, n, "motion", 1};
    q->nseries = 3;
    q->xmin = L1lo, q->xmax = 1.0, q->ymin = -0.45, q->ymax = 0.45;
  }
  fg.npanels = nsnap;
  if (nsnap && s->plots) rc = coning_plot_write(&fg, job->out, "fig9", err);
  free(buf);
out:
  result_free(&r);
  return rc;
}

static int ds_check(const coning_case *c, coning_err *err)
{
  const ds_settings *s = c->s;
  const coning_despin_params *p = c->p;
  if (c->model != &coning_model_despin_exact &&
      c->model != &coning_model_despin_body &&
      c->model != &coning_model_despin_first_order)
    return coning_errk(err, CONING_EINPUT, "model",
                       "analysis despin needs model despin_exact, "
                       "despin_body or despin_first_order, got \"%s\"",
                       c->model->name);
  if (!(s->t_win < s->run.t_end))
    return coning_errk(err, CONING_EINPUT, "run.t_win",
                       "%g s must be shorter than run.t_end = %g s", s->t_win,
                       s->run.t_end);
  if (s->run.dt_out > 0 && !(s->run.dt_out * 10 <= s->t_win))
    return coning_errk(err, CONING_EINPUT, "run.dt_out",
                       "%g s gives fewer than 10 samples per window (run.t_win "
                       "= %g s)",
                       s->run.dt_out, s->t_win);
  if (s->mode == MODE_ESCAPE && p->torque != CONING_DESPIN_T_ESCAPE)
    return coning_errk(err, CONING_EINPUT, "run.mode",
                       "escape needs parameters.torque: escape (the switching "
                       "law to compare)");
  if (s->mode == MODE_FIG9 && s->nfig9 == 0)
    return coning_errk(err, CONING_EINPUT, "run.fig9_t",
                       "mode fig9 needs snapshot times");
  if (s->mode == MODE_AVOID && !(p->eps * p->mu != 0))
    return coning_errk(err, CONING_EINPUT, "parameters.P",
                       "Eq. (45) torque is zero (eps mu = 0): no resonance to "
                       "avoid");
  return CONING_OK;
}

static int ds_run(coning_job *job, coning_err *err)
{
  const ds_settings *s = job->c->s;
  const coning_despin_params *p = job->c->p;
  coning_summary *S = job->summary;
  coning_summary_result(S, "gamma", p->gamma, "1", "Eq. (30)");
  coning_summary_result(S, "Omega_r_theta0", p->Omega_r, "rad/s", NULL);
  coning_summary_result(S, "T_avoid_unit", p->T_avoid_unit / CONING_FT_LBF,
                        "ft lbf", "|eps mu| H^2/(2C)");
  switch (s->mode) {
  case MODE_AVOID:
    return mode_avoid(job, err);
  case MODE_ESCAPE:
    return mode_escape(job, err);
  case MODE_FIG9:
    return mode_fig9(job, err);
  default:
    return mode_run(job, err);
  }
}

const coning_analysis coning_analysis_despin = {
    .name = "despin",
    .cite = "001 Secs. IV-VI, Eq. (45), Fig. 9",
    .doc = "despin simulation: resonance passage or trap, Eq. (45) torque, "
           "Ref. 4 escape switching, Fig. 9 surfaces",
    .settings = settings,
    .nsettings = CONING_COUNT(settings),
    .settings_size = sizeof(ds_settings),
    .models = "despin_exact|despin_body|despin_first_order",
    .check = ds_check,
    .run = ds_run,
};
