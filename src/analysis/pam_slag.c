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
    {"fractions", "1", CONING_VEC, CONING_SEC_SETTINGS,
     offsetof(pam_settings, fractions), 0, -INFINITY, 0.999999, 0, NULL, NFRAC,
     offsetof(pam_settings, nfractions),
     "jet-damping shares 1 - k^2/ell^2 to compare (override the deck's ell; "
     "003 Fig. 4: 0.4, 0.8); empty: the deck's case"},
    {"theta_target", "rad", CONING_REAL, CONING_SEC_SETTINGS,
     offsetof(pam_settings, theta_target), 0.0, 0, M_PI / 2, 0, NULL, 0, 0,
     "burnout coning angle for the slag-mass root search (0: none)"},
    {"nmass", "1", CONING_INT, CONING_SEC_SETTINGS,
     offsetof(pam_settings, nmass), 41, 2, 100000, 0, NULL, 0, 0,
     "points of the burnout-angle vs slag-mass curve"},
    {"plots", "1", CONING_BOOL, CONING_SEC_SETTINGS,
     offsetof(pam_settings, plots), 1, 0, 1, 0, NULL, 0, 0,
     "write PNG and SVG plots"},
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
    return coning_errf(err, CONING_EINPUT,
                       "%s: analysis pam_slag needs model pam_slag or "
                       "jet_damping, got %s",
                       coning_deck_file(c->deck), c->model->name);
  if (c->model == &coning_model_jet_damping && s->theta_target > 0)
    return coning_errf(err, CONING_EINPUT,
                       "%s: run.theta_target: the slag-mass root search needs "
                       "model pam_slag (jet_damping has no slag)",
                       coning_deck_file(c->deck));
  if (!(s->run.dt_out > 0))
    return coning_errf(err, CONING_EINPUT,
                       "%s: run.dt_out: expected a positive sample interval "
                       "(s)",
                       coning_deck_file(c->deck));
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

static int run(coning_job *job, coning_err *err)
{
  const coning_case *c = job->c;
  const BP *p = c->p;
  const pam_settings *s = c->s;
  coning_summary *S = job->summary;
  coning_integ_opts o;
  coning_run_settings_opts(&s->run, &o);
  const size_t nc = s->nfractions ? s->nfractions : 1;
  size_t cap; /* checked: t_burn/dt_out overflowed size_t (issue 16) */
  if (coning_sample_count(c, "run.dt_out", "parameters.t_burn", p->t_burn,
                          s->run.dt_out, 3, &cap, err))
    return err->code;
  const size_t nm = (size_t)s->nmass;
  /* slag: the pam_slag model with a non-zero slag moment (Eq. 30); else
   * the jet-damping case of Eqs. (25)-(29) */
  const int slag =
      c->model == &coning_model_pam_slag && p->T * p->mdot_s * p->r_s != 0.0;
  const int rolljet = p->roll == CONING_SC_ROLL_JET;
  const char *eqn = slag ? "Eq. (31)" : "Eq. (29)";
  int rc = CONING_OK;
  /* per case: theta, Eq. 29/31, tan form, no-slag Eq. 29, p, Eq. 25 */
  double *buf = malloc((cap * (1 + 6 * nc) + (1 + 2 * nc) * nm) * sizeof *buf);
  if (!buf) return coning_errf(err, CONING_ENOMEM, "out of memory");
  double *t = buf, *th[NFRAC], *eq[NFRAC], *tn[NFRAC], *ns[NFRAC], *pr[NFRAC],
         *pc25[NFRAC];
  double *mass = buf + cap * (1 + 6 * nc), *tm[NFRAC], *tm31[NFRAC];
  BP q[NFRAC];
  double root_m[NFRAC], th_end[NFRAC], target[NFRAC];
  size_t n = 0;
  char nm_buf[96], lab[NFRAC][6][64] = {{{0}}}, tags[NFRAC][16];
  const double D = 180.0 / M_PI;
  for (size_t k = 0; k < nc; k++) {
    th[k] = buf + cap * (1 + 6 * k), eq[k] = th[k] + cap, tn[k] = eq[k] + cap;
    ns[k] = tn[k] + cap, pr[k] = ns[k] + cap, pc25[k] = pr[k] + cap;
    tm[k] = mass + nm * (1 + 2 * k), tm31[k] = tm[k] + nm;
    root_m[k] = NAN;
    q[k] = *p;
    if (s->nfractions) {
      q[k].jd_in = s->fractions[k], q[k].ell_in = NAN;
      if ((rc = coning_sc_burn_derive(&q[k], err))) goto out;
    }
    BP z = q[k];
    z.mdot_s = 0.0;
    hist h = {0, cap, t, th[k], pr[k]};
    if ((rc = integrate(c->model, &q[k], &o, &h, err))) goto out;
    n = h.n;
    for (size_t i = 0; i < n; i++) {
      eq[k][i] = coning_sc_burn_theta(&q[k], t[i], 0);
      tn[k][i] = coning_sc_burn_theta(&q[k], t[i], 1);
      ns[k][i] = coning_sc_burn_theta(&z, t[i], 0);
      pc25[k][i] = coning_sc_burn_roll(&q[k], t[i]);
    }
    th_end[k] = th[k][n - 1] * D;
    const int pc = (int)lround(100 * q[k].jd_fraction);
    char *tag = tags[k]; /* "40", or "m30" for a negative share (ell < k) */
    snprintf(tag, sizeof tags[k], "%s%d", pc < 0 ? "m" : "", abs(pc));
    snprintf(nm_buf, sizeof nm_buf, "theta_end_jd%s", tag);
    coning_summary_result(S, nm_buf, th_end[k], "deg",
                          "burnout coning angle, full integration");
    snprintf(nm_buf, sizeof nm_buf, "theta_end_%s_jd%s", slag ? "eq31" : "eq29",
             tag);
    coning_summary_result(S, nm_buf, q[k].theta_end_paper * D, "deg",
                          slag ? "burnout coning angle, Eq. (31) closed form"
                               : "burnout coning angle, Eq. (29)");
    snprintf(nm_buf, sizeof nm_buf, "theta_end_tan_jd%s", tag);
    coning_summary_result(S, nm_buf, q[k].theta_end_tan * D, "deg",
                          "burnout angle, nonlinear quasi-steady form");
    if (slag) {
      snprintf(nm_buf, sizeof nm_buf, "theta_end_noslag_jd%s", tag);
      coning_summary_result(S, nm_buf,
                            coning_sc_burn_theta(&z, z.t_burn, 1) * D, "deg",
                            "burnout angle without slag (Eq. 29)");
    }
    snprintf(nm_buf, sizeof nm_buf, "n_exp_jd%s", tag);
    coning_summary_result(S, nm_buf, q[k].n_exp, "1", "ell^2/k^2 - 1");
    snprintf(nm_buf, sizeof nm_buf, "p_end_jd%s", tag);
    coning_summary_result(S, nm_buf, pr[k][n - 1] * D, "deg/s",
                          "roll rate at burnout, full integration");
    snprintf(nm_buf, sizeof nm_buf, "p_end_eq25_jd%s", tag);
    coning_summary_result(S, nm_buf,
                          coning_sc_burn_roll(&q[k], q[k].t_burn) * D, "deg/s",
                          "roll rate at burnout, Eq. (25)");
    snprintf(lab[k][0], sizeof lab[k][0], "%d%% jet damping, integrated", pc);
    snprintf(lab[k][1], sizeof lab[k][1], "%d%%, %s", pc, eqn);
    snprintf(lab[k][2], sizeof lab[k][2], "%d%%, closed form (tan, roll jet)",
             pc);
    snprintf(lab[k][4], sizeof lab[k][4], "%d%%, closed form (tan theta)", pc);
    snprintf(lab[k][5], sizeof lab[k][5], "%d%%, %s", pc, eqn);
    if (s->theta_target > 0) {
      double md;
      int it;
      if ((rc = coning_sc_pam_slag_rate(&q[k], s->theta_target, o.rtol, &md,
                                        &it, err)))
        goto out;
      root_m[k] = md * q[k].t_burn, target[k] = s->theta_target * D;
      snprintf(nm_buf, sizeof nm_buf, "slag_mass_jd%s", tag);
      coning_summary_result(S, nm_buf, root_m[k], "kg",
                            "slag mass for theta_target at burnout (Brent on "
                            "full integrations)");
      snprintf(nm_buf, sizeof nm_buf, "slag_mass_eq31_jd%s", tag);
      coning_summary_result(
          S, nm_buf,
          coning_sc_pam_slag_rate_closed(&q[k], s->theta_target, 0) *
              q[k].t_burn,
          "kg", "slag mass for theta_target, Eq. (31)");
      snprintf(nm_buf, sizeof nm_buf, "slag_root_iterations_jd%s", tag);
      coning_summary_result(S, nm_buf, it, "1", NULL);
    }
    if (job->progress)
      job->progress(job->progress_ctx, (k + 1.0) / nc, "pam_slag");
  }
  if (!job->out) goto out;

  /* burnout angle vs slag mass (closed forms, affine in mdot), up to past
   * both the deck's slag and the roots */
  double mmax = 1.25 * p->m_slag;
  for (size_t k = 0; k < nc; k++)
    if (isfinite(root_m[k])) mmax = fmax(mmax, 1.25 * root_m[k]);
  if (!(mmax > 0)) mmax = 1.0;
  for (size_t i = 0; slag && i < nm; i++) {
    mass[i] = mmax * i / (nm - 1);
    for (size_t k = 0; k < nc; k++) {
      BP z = q[k];
      z.mdot_s = mass[i] / z.t_burn;
      tm[k][i] = coning_sc_burn_theta(&z, z.t_burn, 1) * D;
      tm31[k][i] = coning_sc_burn_theta(&z, z.t_burn, 0) * D;
    }
  }
  {
    const char *names[1 + 5 * NFRAC], *units[1 + 5 * NFRAC];
    char cn[5 * NFRAC][48];
    const size_t nw = rolljet ? 5 : 3;
    names[0] = "t", units[0] = "s";
    for (size_t k = 0; k < nc; k++) {
      snprintf(cn[nw * k], 48, "theta_jd%.12s", tags[k]);
      snprintf(cn[nw * k + 1], 48, "theta_%s_jd%.12s", slag ? "eq31" : "eq29",
               tags[k]);
      snprintf(cn[nw * k + 2], 48, "theta_tan_jd%.12s", tags[k]);
      if (rolljet) {
        snprintf(cn[nw * k + 3], 48, "p_jd%.12s", tags[k]);
        snprintf(cn[nw * k + 4], 48, "p_eq25_jd%.12s", tags[k]);
      }
      for (size_t j = 0; j < nw; j++)
        names[1 + nw * k + j] = cn[nw * k + j],
                           units[1 + nw * k + j] = j < 3 ? "deg" : "deg/s";
    }
    coning_csv *csv;
    if ((rc = coning_csv_open(job->out,
                              slag ? "pam_history.csv" : "burn_history.csv",
                              1 + nw * nc, names, units, &csv, err)))
      goto out;
    for (size_t i = 0; i < n && !rc; i++) {
      double row[1 + 5 * NFRAC];
      row[0] = t[i];
      for (size_t k = 0; k < nc; k++) {
        row[1 + nw * k] = th[k][i] * D, row[2 + nw * k] = eq[k][i] * D;
        row[3 + nw * k] = tn[k][i] * D;
        if (rolljet)
          row[4 + nw * k] = pr[k][i] * D, row[5 + nw * k] = pc25[k][i] * D;
      }
      rc = coning_csv_row(csv, row, err);
    }
    if (!rc)
      rc = coning_csv_commit(csv, err);
    else
      coning_csv_discard(csv);
    if (rc) goto out;
    if (slag) {
      names[0] = "slag_mass", units[0] = "kg";
      for (size_t k = 0; k < nc; k++) {
        snprintf(cn[2 * k], 48, "theta_end_tan_jd%.12s", tags[k]);
        snprintf(cn[2 * k + 1], 48, "theta_end_eq31_jd%.12s", tags[k]);
        names[1 + 2 * k] = cn[2 * k], names[2 + 2 * k] = cn[2 * k + 1];
        units[1 + 2 * k] = units[2 + 2 * k] = "deg";
      }
      if ((rc = coning_csv_open(job->out, "slag_mass.csv", 1 + 2 * nc, names,
                                units, &csv, err)))
        goto out;
      for (size_t i = 0; i < nm && !rc; i++) {
        double row[1 + 2 * NFRAC];
        row[0] = mass[i];
        for (size_t k = 0; k < nc; k++)
          row[1 + 2 * k] = tm[k][i], row[2 + 2 * k] = tm31[k][i];
        rc = coning_csv_row(csv, row, err);
      }
      if (!rc)
        rc = coning_csv_commit(csv, err);
      else
        coning_csv_discard(csv);
      if (rc) goto out;
    }
  }
  if (!s->plots) goto out;
  {
    for (size_t k = 0; k < nc; k++)
      for (size_t i = 0; i < n; i++) {
        th[k][i] *= D, eq[k][i] *= D, tn[k][i] *= D, ns[k][i] *= D;
        pr[k][i] *= D, pc25[k][i] *= D;
      }
    coning_figure f;
    memset(&f, 0, sizeof f);
    f.title = slag ? "003 Fig. 4: PAM coning divergence from slag build-up"
                   : "003 Eqs. (25)-(29): coning under jet damping";
    f.npanels = rolljet ? 2 : 1;
    f.height = rolljet ? 800 : 450;
    coning_panel *pn = &f.panel[0];
    char ttl[200];
    if (slag)
      snprintf(ttl, sizeof ttl,
               "coning angle: %.2f kg of slag at r = %.3g m over the %.0f s "
               "burn",
               p->m_slag, p->r_s, p->t_burn);
    else
      snprintf(ttl, sizeof ttl,
               "coning angle over the %.0f s burn, M %.0f -> %.0f kg "
               "(lines: full integration)",
               p->t_burn, p->M0, p->M_end);
    pn->title = ttl, pn->xlabel = "t (s)", pn->ylabel = "theta (deg)";
    pn->logy = !slag; /* theta falls by decades without slag */
    /* the tan closed form as ~25 points per curve (in the no-slag buffer,
     * not plotted), so the line under them stays visible */
    const size_t stride = n > 25 ? n / 25 : 1, nk = (n + stride - 1) / stride;
    for (size_t k = 0; k < nc; k++) {
      add(pn, (coning_series){t, th[k], n, lab[k][0], 0});
      if (rolljet || slag) {
        add(pn, (coning_series){t, eq[k], n, lab[k][1], 2});
      } else { /* Eq. (29) on the integration: points */
        for (size_t i = 0; i < n; i += stride)
          ns[k][i / stride] = t[i], ns[k][nk + i / stride] = eq[k][i];
        add(pn, (coning_series){ns[k], ns[k] + nk, nk, lab[k][1], 1});
      }
      if (rolljet) {
        for (size_t i = 0; i < n; i += stride)
          ns[k][i / stride] = t[i], ns[k][nk + i / stride] = tn[k][i];
        add(pn, (coning_series){ns[k], ns[k] + nk, nk, lab[k][2], 1});
      }
    }
    char ttl2[160];
    if (rolljet) {
      pn = &f.panel[1];
      snprintf(ttl2, sizeof ttl2,
               "roll rate: spin jet damping (Eq. 24, R = %.3g m, F = %.2g) vs "
               "falling I_x",
               p->R_e, p->F);
      pn->title = ttl2, pn->xlabel = "t (s)", pn->ylabel = "p (deg/s)";
      for (size_t k = 0; k < nc; k++) {
        add(pn, (coning_series){t, pr[k], n, lab[k][0], 0});
        add(pn, (coning_series){t, pc25[k], n, "Eq. (25) integrated", 2});
      }
    }
    coning_plot_fit_legends(&f);
    if ((rc = coning_plot_write(&f, job->out, slag ? "pam_fig4" : "burn_theta",
                                err)))
      goto out;
    if (!slag) goto out;
    memset(&f, 0, sizeof f);
    f.title = "003 Eq. (31): burnout coning angle vs slag mass";
    f.npanels = 1;
    f.height = 450;
    pn = &f.panel[0];
    pn->title = "burnout coning angle vs slag mass at burnout";
    pn->xlabel = "slag mass at burnout (kg)",
    pn->ylabel = "theta at burnout (deg)";
    for (size_t k = 0; k < nc; k++) {
      add(pn, (coning_series){mass, tm[k], nm, lab[k][4], 0});
      add(pn, (coning_series){mass, tm31[k], nm, lab[k][5], 2});
    }
    double msl[NFRAC];
    for (size_t k = 0; k < nc; k++)
      msl[k] = p->m_slag;
    add(pn,
        (coning_series){msl, th_end, nc, "deck's slag, full integration", 1});
    char rlab[80];
    snprintf(rlab, sizeof rlab, "slag for %.3g deg: root search (full int.)",
             s->theta_target * D);
    if (s->theta_target > 0)
      add(pn, (coning_series){root_m, target, nc, rlab, 1});
    coning_plot_fit_legends(&f);
    rc = coning_plot_write(&f, job->out, "slag_mass", err);
  }
out:
  free(buf);
  return rc;
}

const coning_analysis coning_analysis_pam_slag = {
    .name = "pam_slag",
    .cite = "003 Eqs. (30)-(31), Table 1, Fig. 4",
    .doc = "PAM coning divergence over the burn (full vs Eq. 31) and the slag "
           "mass for a target burnout angle (Brent)",
    .settings = settings,
    .nsettings = sizeof settings / sizeof settings[0],
    .settings_size = sizeof(pam_settings),
    .models = "pam_slag|jet_damping",
    .check = check,
    .run = run,
};
