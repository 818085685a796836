/* pam_slag.c (analysis): the PAM coning divergence of seed 003 Fig. 4 and
 * the slag mass that produces a given burnout coning angle. For the deck's
 * case, or for each jet-damping share in run.fractions (003 after Eq. 31:
 * ell^2/k^2 - 1 "selected to give 40-80% of jet damping"), the pam_slag
 * model is integrated over the burn (full nonlinear Euler-angle equations)
 * and compared with the closed forms: the paper's Eq. (31) and the
 * nonlinear quasi-steady tan(theta) solution. With run.theta_target > 0 a
 * Brent root search on full integrations gives the slag build-up rate and
 * mass reaching that angle at burnout (and the closed-form values).
 * Files: pam_history.csv, pam_fig4 plot, slag_mass.csv and plot.
 * With the jet_damping model (no slag) the same runs compare the burn with
 * Eq. (29) and, for the roll jet, Eq. (25) and the generalised tan(theta)
 * form: burn_history.csv and the burn_theta plot. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_math.h>
#include "coning/analysis.h"
#include "coning/coning_sc.h"
#include "coning/plot.h"
#include "coning/limits.h"

enum { NFRAC = 3 };

typedef struct {
  coning_run_settings run;
  double fractions[NFRAC];
  size_t nfractions;
  double theta_target; /* rad; 0: no root search */
  int nmass;
  int plots;
} pam_settings;

static const coning_param settings[] = {
    CONING_RUN_PARAMS(pam_settings, run),
    CONING_PARAM_VEC(
        CONING_SEC_SETTINGS, pam_settings, fractions, nfractions, "fractions",
        "1", -INFINITY, 0.999999, 0,
        "jet-damping shares 1 - k^2/ell^2 to compare (override the deck's ell; "
        "003 Fig. 4: 0.4, 0.8); empty: the deck's case"),
    CONING_PARAM_REAL(
        CONING_SEC_SETTINGS, pam_settings, theta_target, "theta_target", "rad",
        0.0, 0, M_PI / 2, 0,
        "burnout coning angle for the slag-mass root search (0: none)"),
    CONING_PARAM_INT(CONING_SEC_SETTINGS, pam_settings, nmass, "nmass", 41, 2,
                     100000, "points of the burnout-angle vs slag-mass curve"),
    CONING_PARAM_BOOL(CONING_SEC_SETTINGS, pam_settings, plots, "plots", 1,
                      "write PNG and SVG plots"),
};

typedef coning_sc_burn_params BP;

typedef struct {
  size_t n, cap;
  double *t, *th, *p;
} hist;

static int keep(double t, const double y[], size_t dim, void *vh)
{
  hist *h = vh;
  (void)dim;
  if (h->n == h->cap) return CONING_STOP;
  h->t[h->n] = t, h->th[h->n] = y[CONING_SC_THETA];
  h->p[h->n] = y[CONING_SC_P];
  h->n++;
  return 0;
}

static int check(const coning_case *c, coning_err *err)
{
  const pam_settings *s = c->s;
  if (c->model != &coning_model_pam_slag &&
      c->model != &coning_model_jet_damping)
    return coning_errk(err, CONING_EINPUT, "model",
                       "analysis pam_slag needs model pam_slag or "
                       "jet_damping, got %s",
                       c->model->name);
  if (c->model == &coning_model_jet_damping && s->theta_target > 0)
    return coning_errk(err, CONING_EINPUT, "run.theta_target",
                       "the slag-mass root search needs model pam_slag "
                       "(jet_damping has no slag)");
  if (!(s->run.dt_out > 0))
    return coning_errk(err, CONING_EINPUT, "run.dt_out",
                       "expected a positive sample interval (s)");
  return CONING_OK;
}

static int integrate(const coning_model *m, const BP *q,
                     const coning_integ_opts *o0, hist *h, coning_err *err)
{
  coning_integ_opts o = *o0;
  o.t_end = q->t_burn; /* the burn; nothing changes in the coast */
  double y0[CONING_SC_NEULER];
  int rc = coning_sc_burn_init(q, y0, err);
  if (rc) return rc;
  BP w_p = *q;
  coning_integ *w = coning_integ_alloc(m, &w_p, &o, err);
  if (!w) return err->code;
  coning_integ_stats st;
  h->n = 0;
  rc = coning_integ_run(w, y0, keep, h, NULL, &st, err);
  coning_integ_free(w);
  return rc == CONING_STOP ? CONING_OK : rc;
}

static void add(coning_panel *q, coning_series se)
{
  if (q->nseries < CONING_PLOT_MAX_SERIES) q->series[q->nseries++] = se;
}

/* ---- run, phase by phase: each reads what the earlier ones left here ---- */
static const double D = 180.0 / M_PI; /* deg per rad */

typedef struct {
  coning_job *job;
  coning_summary *sum; /* job->summary */
  const BP *p;
  const pam_settings *s;
  coning_integ_opts o;
  size_t nc;  /* jet-damping shares (cases) */
  size_t cap; /* samples per curve */
  size_t nm;  /* points of the slag-mass curve */
  int slag;   /* the pam_slag model with a non-zero slag moment (Eq. 30);
                 else the jet-damping case of Eqs. (25)-(29) */
  int rolljet;
  const char *eqn; /* the closed form's equation */
  /* per case: theta, Eq. 29/31, tan form, no-slag Eq. 29, p, Eq. 25, all
   * in one allocation buf */
  double *buf, *t, *th[NFRAC], *eq[NFRAC], *tn[NFRAC], *ns[NFRAC], *pr[NFRAC],
      *pc25[NFRAC];
  double *mass, *tm[NFRAC], *tm31[NFRAC]; /* burnout angle vs slag mass */
  BP q[NFRAC];
  double root_m[NFRAC], th_end[NFRAC], target[NFRAC];
  size_t n; /* samples kept */
  char lab[NFRAC][6][64], tags[NFRAC][16];
} pam_run;

/* One jet-damping share k: the allocation of its curves, the full
 * integration, the closed forms along it, the results, and the slag root
 * (Eq. 31, theta_target). */
static int one_case(pam_run *ps, size_t k, coning_err *err)
{
  char nm_buf[96];
  coning_job *job = ps->job;
  const coning_case *c = ps->job->c;
  const BP *p = ps->job->c->p;
  const pam_settings *s = ps->job->c->s;
  coning_summary *S = ps->job->summary;
  const double D = 180.0 / M_PI;
  int rc = CONING_OK;
  ps->th[k] = ps->buf + ps->cap * (1 + 6 * k), ps->eq[k] = ps->th[k] + ps->cap,
  ps->tn[k] = ps->eq[k] + ps->cap;
  ps->ns[k] = ps->tn[k] + ps->cap, ps->pr[k] = ps->ns[k] + ps->cap,
  ps->pc25[k] = ps->pr[k] + ps->cap;
  ps->tm[k] = ps->mass + ps->nm * (1 + 2 * k), ps->tm31[k] = ps->tm[k] + ps->nm;
  ps->root_m[k] = NAN;
  ps->q[k] = *p;
  if (s->nfractions) {
    ps->q[k].jd_in = s->fractions[k], ps->q[k].ell_in = NAN;
    if ((rc = coning_sc_burn_derive(&ps->q[k], err))) return rc;
  }
  BP z = ps->q[k];
  z.mdot_s = 0.0;
  hist h = {0, ps->cap, ps->t, ps->th[k], ps->pr[k]};
  if ((rc = integrate(c->model, &ps->q[k], &ps->o, &h, err))) return rc;
  ps->n = h.n;
  for (size_t i = 0; i < ps->n; i++) {
    ps->eq[k][i] = coning_sc_burn_theta(&ps->q[k], ps->t[i], 0);
    ps->tn[k][i] = coning_sc_burn_theta(&ps->q[k], ps->t[i], 1);
    ps->ns[k][i] = coning_sc_burn_theta(&z, ps->t[i], 0);
    ps->pc25[k][i] = coning_sc_burn_roll(&ps->q[k], ps->t[i]);
  }
  ps->th_end[k] = ps->th[k][ps->n - 1] * D;
  const int pc = (int)lround(100 * ps->q[k].jd_fraction);
  char *tag = ps->tags[k]; /* "40", or "m30" for a negative share (ell < k) */
  snprintf(tag, sizeof ps->tags[k], "%s%d", pc < 0 ? "m" : "", abs(pc));
  snprintf(nm_buf, sizeof nm_buf, "theta_end_jd%s", tag);
  coning_summary_result(S, nm_buf, ps->th_end[k], "deg",
                        "burnout coning angle, full integration");
  snprintf(nm_buf, sizeof nm_buf, "theta_end_%s_jd%s",
           ps->slag ? "eq31" : "eq29", tag);
  coning_summary_result(S, nm_buf, ps->q[k].theta_end_paper * D, "deg",
                        ps->slag ? "burnout coning angle, Eq. (31) closed form"
                                 : "burnout coning angle, Eq. (29)");
  snprintf(nm_buf, sizeof nm_buf, "theta_end_tan_jd%s", tag);
  coning_summary_result(S, nm_buf, ps->q[k].theta_end_tan * D, "deg",
                        "burnout angle, nonlinear quasi-steady form");
  if (ps->slag) {
    snprintf(nm_buf, sizeof nm_buf, "theta_end_noslag_jd%s", tag);
    coning_summary_result(S, nm_buf, coning_sc_burn_theta(&z, z.t_burn, 1) * D,
                          "deg", "burnout angle without slag (Eq. 29)");
  }
  snprintf(nm_buf, sizeof nm_buf, "n_exp_jd%s", tag);
  coning_summary_result(S, nm_buf, ps->q[k].n_exp, "1", "ell^2/k^2 - 1");
  snprintf(nm_buf, sizeof nm_buf, "p_end_jd%s", tag);
  coning_summary_result(S, nm_buf, ps->pr[k][ps->n - 1] * D, "deg/s",
                        "roll rate at burnout, full integration");
  snprintf(nm_buf, sizeof nm_buf, "p_end_eq25_jd%s", tag);
  coning_summary_result(S, nm_buf,
                        coning_sc_burn_roll(&ps->q[k], ps->q[k].t_burn) * D,
                        "deg/s", "roll rate at burnout, Eq. (25)");
  snprintf(ps->lab[k][0], sizeof ps->lab[k][0], "%d%% jet damping, integrated",
           pc);
  snprintf(ps->lab[k][1], sizeof ps->lab[k][1], "%d%%, %s", pc, ps->eqn);
  snprintf(ps->lab[k][2], sizeof ps->lab[k][2],
           "%d%%, closed form (tan, roll jet)", pc);
  snprintf(ps->lab[k][4], sizeof ps->lab[k][4], "%d%%, closed form (tan theta)",
           pc);
  snprintf(ps->lab[k][5], sizeof ps->lab[k][5], "%d%%, %s", pc, ps->eqn);
  if (s->theta_target > 0) {
    double md;
    int it;
    if ((rc = coning_sc_pam_slag_rate(&ps->q[k], s->theta_target, ps->o.rtol,
                                      &md, &it, err)))
      return rc;
    ps->root_m[k] = md * ps->q[k].t_burn, ps->target[k] = s->theta_target * D;
    snprintf(nm_buf, sizeof nm_buf, "slag_mass_jd%s", tag);
    coning_summary_result(S, nm_buf, ps->root_m[k], "kg",
                          "slag mass for theta_target at burnout (Brent on "
                          "full integrations)");
    snprintf(nm_buf, sizeof nm_buf, "slag_mass_eq31_jd%s", tag);
    coning_summary_result(
        S, nm_buf,
        coning_sc_pam_slag_rate_closed(&ps->q[k], s->theta_target, 0) *
            ps->q[k].t_burn,
        "kg", "slag mass for theta_target, Eq. (31)");
    snprintf(nm_buf, sizeof nm_buf, "slag_root_iterations_jd%s", tag);
    coning_summary_result(S, nm_buf, it, "1", NULL);
  }
  if (job->progress)
    job->progress(job->progress_ctx, (k + 1.0) / ps->nc, "pam_slag");
  return rc;
}

/* The burnout angle against the slag mass (closed forms, affine in mdot). */
/* The burnout angle against the slag mass (closed forms, affine in mdot),
 * up to past both the deck's slag and the roots. */
static void mass_curve(pam_run *ps)
{
  double mmax = 1.25 * ps->p->m_slag;
  for (size_t k = 0; k < ps->nc; k++)
    if (isfinite(ps->root_m[k])) mmax = fmax(mmax, 1.25 * ps->root_m[k]);
  if (!(mmax > 0)) mmax = 1.0;
  for (size_t i = 0; ps->slag && i < ps->nm; i++) {
    ps->mass[i] = mmax * i / (ps->nm - 1);
    for (size_t k = 0; k < ps->nc; k++) {
      BP z = ps->q[k];
      z.mdot_s = ps->mass[i] / z.t_burn;
      ps->tm[k][i] = coning_sc_burn_theta(&z, z.t_burn, 1) * D;
      ps->tm31[k][i] = coning_sc_burn_theta(&z, z.t_burn, 0) * D;
    }
  }
}

/* burn_history.csv (pam_history.csv with slag): theta and the closed forms
 * (and p with the roll jet) against t for every share. */
static int write_history(pam_run *ps, coning_err *err)
{
  int rc = CONING_OK;
  const char *names[1 + 5 * NFRAC], *units[1 + 5 * NFRAC];
  char cn[5 * NFRAC][48];
  const size_t nw = ps->rolljet ? 5 : 3;
  names[0] = "t", units[0] = "s";
  for (size_t k = 0; k < ps->nc; k++) {
    snprintf(cn[nw * k], 48, "theta_jd%.12s", ps->tags[k]);
    snprintf(cn[nw * k + 1], 48, "theta_%s_jd%.12s", ps->slag ? "eq31" : "eq29",
             ps->tags[k]);
    snprintf(cn[nw * k + 2], 48, "theta_tan_jd%.12s", ps->tags[k]);
    if (ps->rolljet) {
      snprintf(cn[nw * k + 3], 48, "p_jd%.12s", ps->tags[k]);
      snprintf(cn[nw * k + 4], 48, "p_eq25_jd%.12s", ps->tags[k]);
    }
    for (size_t j = 0; j < nw; j++)
      names[1 + nw * k + j] = cn[nw * k + j],
                         units[1 + nw * k + j] = j < 3 ? "deg" : "deg/s";
  }
  coning_csv *csv;
  if ((rc = coning_csv_open(ps->job->out,
                            ps->slag ? "pam_history.csv" : "burn_history.csv",
                            1 + nw * ps->nc, names, units, &csv, err)))
    return rc;
  for (size_t i = 0; i < ps->n && !rc; i++) {
    double row[1 + 5 * NFRAC];
    row[0] = ps->t[i];
    for (size_t k = 0; k < ps->nc; k++) {
      row[1 + nw * k] = ps->th[k][i] * D, row[2 + nw * k] = ps->eq[k][i] * D;
      row[3 + nw * k] = ps->tn[k][i] * D;
      if (ps->rolljet)
        row[4 + nw * k] = ps->pr[k][i] * D,
                     row[5 + nw * k] = ps->pc25[k][i] * D;
    }
    rc = coning_csv_row(csv, row, err);
  }
  rc = coning_csv_end(csv, rc, err);
  return rc;
}

/* slag_mass.csv: the burnout angle against the slag mass. */
static int write_slag_mass(pam_run *ps, coning_err *err)
{
  int rc = CONING_OK;
  const char *names[1 + 2 * NFRAC], *units[1 + 2 * NFRAC];
  char cn[2 * NFRAC][48];
  coning_csv *csv;
  names[0] = "slag_mass", units[0] = "kg";
  for (size_t k = 0; k < ps->nc; k++) {
    snprintf(cn[2 * k], 48, "theta_end_tan_jd%.12s", ps->tags[k]);
    snprintf(cn[2 * k + 1], 48, "theta_end_eq31_jd%.12s", ps->tags[k]);
    names[1 + 2 * k] = cn[2 * k], names[2 + 2 * k] = cn[2 * k + 1];
    units[1 + 2 * k] = units[2 + 2 * k] = "deg";
  }
  if ((rc = coning_csv_open(ps->job->out, "slag_mass.csv", 1 + 2 * ps->nc,
                            names, units, &csv, err)))
    return rc;
  for (size_t i = 0; i < ps->nm && !rc; i++) {
    double row[1 + 2 * NFRAC];
    row[0] = ps->mass[i];
    for (size_t k = 0; k < ps->nc; k++)
      row[1 + 2 * k] = ps->tm[k][i], row[2 + 2 * k] = ps->tm31[k][i];
    rc = coning_csv_row(csv, row, err);
  }
  rc = coning_csv_end(csv, rc, err);
  return rc;
}

/* pam_fig4 (burn_theta without slag): coning angle and roll rate. */
static int plot_history(pam_run *ps, coning_err *err)
{
  for (size_t k = 0; k < ps->nc; k++)
    for (size_t i = 0; i < ps->n; i++) {
      ps->th[k][i] *= D, ps->eq[k][i] *= D, ps->tn[k][i] *= D,
          ps->ns[k][i] *= D;
      ps->pr[k][i] *= D, ps->pc25[k][i] *= D;
    }
  coning_figure f;
  memset(&f, 0, sizeof f);
  f.title = ps->slag ? "003 Fig. 4: PAM coning divergence from slag build-up"
                     : "003 Eqs. (25)-(29): coning under jet damping";
  f.npanels = ps->rolljet ? 2 : 1;
  f.height = ps->rolljet ? 800 : 450;
  coning_panel *pn = &f.panel[0];
  char ttl[200];
  if (ps->slag)
    snprintf(ttl, sizeof ttl,
             "coning angle: %.2f kg of slag at r = %.3g m over the %.0f s "
             "burn",
             ps->p->m_slag, ps->p->r_s, ps->p->t_burn);
  else
    snprintf(ttl, sizeof ttl,
             "coning angle over the %.0f s burn, M %.0f -> %.0f kg "
             "(lines: full integration)",
             ps->p->t_burn, ps->p->M0, ps->p->M_end);
  pn->title = ttl, pn->xlabel = "t (s)", pn->ylabel = "theta (deg)";
  pn->logy = !ps->slag; /* theta falls by decades without slag */
  /* the tan closed form as ~25 points per curve (in the no-slag buffer,
   * not plotted), so the line under them stays visible */
  const size_t stride = ps->n > 25 ? ps->n / 25 : 1,
               nk = (ps->n + stride - 1) / stride;
  for (size_t k = 0; k < ps->nc; k++) {
    add(pn, (coning_series){ps->t, ps->th[k], ps->n, ps->lab[k][0], 0});
    if (ps->rolljet || ps->slag) {
      add(pn, (coning_series){ps->t, ps->eq[k], ps->n, ps->lab[k][1], 2});
    } else { /* Eq. (29) on the integration: points */
      for (size_t i = 0; i < ps->n; i += stride)
        ps->ns[k][i / stride] = ps->t[i],
                      ps->ns[k][nk + i / stride] = ps->eq[k][i];
      add(pn, (coning_series){ps->ns[k], ps->ns[k] + nk, nk, ps->lab[k][1], 1});
    }
    if (ps->rolljet) {
      for (size_t i = 0; i < ps->n; i += stride)
        ps->ns[k][i / stride] = ps->t[i],
                      ps->ns[k][nk + i / stride] = ps->tn[k][i];
      add(pn, (coning_series){ps->ns[k], ps->ns[k] + nk, nk, ps->lab[k][2], 1});
    }
  }
  char ttl2[160];
  if (ps->rolljet) {
    pn = &f.panel[1];
    snprintf(ttl2, sizeof ttl2,
             "roll rate: spin jet damping (Eq. 24, R = %.3g m, F = %.2g) vs "
             "falling I_x",
             ps->p->R_e, ps->p->F);
    pn->title = ttl2, pn->xlabel = "t (s)", pn->ylabel = "p (deg/s)";
    for (size_t k = 0; k < ps->nc; k++) {
      add(pn, (coning_series){ps->t, ps->pr[k], ps->n, ps->lab[k][0], 0});
      add(pn,
          (coning_series){ps->t, ps->pc25[k], ps->n, "Eq. (25) integrated", 2});
    }
  }
  coning_plot_fit_legends(&f);
  return coning_plot_write(&f, ps->job->out,
                           ps->slag ? "pam_fig4" : "burn_theta", err);
}

/* slag_mass plot: Eq. (31) against the slag mass. */
static int plot_slag_mass(pam_run *ps, coning_err *err)
{
  coning_figure f;
  memset(&f, 0, sizeof f);
  f.title = "003 Eq. (31): burnout coning angle vs slag mass";
  f.npanels = 1;
  f.height = 450;
  coning_panel *pn = &f.panel[0];
  pn->title = "burnout coning angle vs slag mass at burnout";
  pn->xlabel = "slag mass at burnout (kg)",
  pn->ylabel = "theta at burnout (deg)";
  for (size_t k = 0; k < ps->nc; k++) {
    add(pn, (coning_series){ps->mass, ps->tm[k], ps->nm, ps->lab[k][4], 0});
    add(pn, (coning_series){ps->mass, ps->tm31[k], ps->nm, ps->lab[k][5], 2});
  }
  double msl[NFRAC];
  for (size_t k = 0; k < ps->nc; k++)
    msl[k] = ps->p->m_slag;
  add(pn, (coning_series){msl, ps->th_end, ps->nc,
                          "deck's slag, full integration", 1});
  char rlab[80];
  snprintf(rlab, sizeof rlab, "slag for %.3g deg: root search (full int.)",
           ps->s->theta_target * D);
  if (ps->s->theta_target > 0)
    add(pn, (coning_series){ps->root_m, ps->target, ps->nc, rlab, 1});
  coning_plot_fit_legends(&f);
  return coning_plot_write(&f, ps->job->out, "slag_mass", err);
}

static int run(coning_job *job, coning_err *err)
{
  const coning_case *c = job->c;
  const BP *p = c->p;
  const pam_settings *s = c->s;
  pam_run ps;
  memset(&ps, 0, sizeof ps);
  ps.job = job;
  ps.sum = job->summary;
  ps.p = p;
  ps.s = s;
  coning_run_settings_opts(&s->run, &ps.o);
  ps.nc = s->nfractions ? s->nfractions : 1;
  /* checked: t_burn/dt_out overflowed size_t (issue 16) */
  if (coning_sample_count(c, "run.dt_out", "parameters.t_burn", p->t_burn,
                          s->run.dt_out, 3, &ps.cap, err))
    return err->code;
  ps.nm = (size_t)s->nmass;
  ps.slag =
      c->model == &coning_model_pam_slag && p->T * p->mdot_s * p->r_s != 0.0;
  ps.rolljet = p->roll == CONING_SC_ROLL_JET;
  ps.eqn = ps.slag ? "Eq. (31)" : "Eq. (29)";
  const size_t nc = ps.nc, cap = ps.cap, nm = ps.nm;
  double *buf = ps.buf =
      malloc((cap * (1 + 6 * nc) + (1 + 2 * nc) * nm) * sizeof *buf);
  if (!buf) return coning_errf(err, CONING_ENOMEM, "out of memory");
  ps.t = buf;
  ps.mass = buf + cap * (1 + 6 * nc);
  int rc = CONING_OK;
  for (size_t k = 0; k < nc && !rc; k++)
    rc = one_case(&ps, k, err);
  if (!rc && job->out) {
    mass_curve(&ps);
    rc = write_history(&ps, err);
    if (!rc && ps.slag) rc = write_slag_mass(&ps, err);
    if (!rc && s->plots) rc = plot_history(&ps, err);
    if (!rc && s->plots && ps.slag) rc = plot_slag_mass(&ps, err);
  }
  free(buf);
  return rc;
}

const coning_analysis coning_analysis_pam_slag = {
    .name = "pam_slag",
    .cite = "003 Eqs. (30)-(31), Table 1, Fig. 4",
    .doc = "PAM coning divergence over the burn (full vs Eq. 31) and the slag "
           "mass for a target burnout angle (Brent)",
    .settings = settings,
    .nsettings = CONING_COUNT(settings),
    .settings_size = sizeof(pam_settings),
    .models = "pam_slag|jet_damping",
    .check = check,
    .run = run,
};
