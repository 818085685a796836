/* aec_cr_map_test.c: the c-rho maps of seed 000 Figs. 8-10 by the theory.
 * The fast map cells against the full solve; the boundary and theta_E
 * curves against the definitions they solve; the exact scaling law of a
 * cubic interface (softer/stiffer maps are relabelled cone angles); the
 * map-point parameters handed to the sweep engine; both analyses end to
 * end through a deck (no files: job->out = NULL, as the sweep runs them). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cjson/cJSON.h>
#include <gsl/gsl_math.h>

#include "check.h"
#include "coning/aec.h"
#include "coning/aec_theory.h"
#include "coning/analysis.h"
#include "coning/run.h"
#include "coning/deck.h"
#include "coning/err.h"
#include "coning/output.h"
#include "coning/units.h"

static const double DEG = M_PI / 180.0;

static double result(coning_summary *s, const char *name)
{
  cJSON *r = cJSON_GetObjectItem(coning_summary_results(s), name);
  cJSON *v = r ? cJSON_GetObjectItem(r, "value") : NULL;
  return v && cJSON_IsNumber(v) ? v->valuedouble : NAN;
}

static int run_deck(const char *text, coning_summary **sm, coning_err *err);

static const char deck_head[] =
    "model: aec_bearing\n"
    "parameters:\n"
    "  m: \"751.97 kg\"\n  m_rotor: \"13.32 kg\"\n  b: \"44.2 cm\"\n"
    "  b_rotor: \"9.6 cm\"\n  I11: \"117.12 kg m^2\"\n"
    "  I22: \"118.88 kg m^2\"\n  I33: \"136.63 kg m^2\"\n"
    "  A: \"1.80 kg m^2\"\n  C: \"3.59 kg m^2\"\n  beta: \"1.75 kg m^2\"\n"
    "  gamma: \"0.32 N m s/rad\"\n  sigma0: \"37.70 rad/s\"\n"
    "  k3: \"1.0445e10 N m/rad^3\"\n  c: \"20.5 N m s/rad\"\n"
    "  rho_bar: 0.0379\n";

static int run_deck_out(const char *text, const char *dir, coning_summary **sm,
                        coning_err *err)
{
  coning_deck *d = NULL;
  coning_units *u = coning_units_alloc(err);
  coning_case c;
  memset(&c, 0, sizeof c);
  *sm = coning_summary_alloc();
  int rc = u ? coning_deck_parse(&d, "test.yaml", text, strlen(text), err)
             : err->code;
  if (!rc) rc = coning_case_setup(&c, d, u, err);
  if (!rc) {
    coning_job job;
    memset(&job, 0, sizeof job);
    job.c = &c;
    job.summary = *sm;
    if (dir && !(job.out = coning_outdir_alloc(dir, err))) rc = err->code;
    if (!rc) rc = coning_job_run(&job, err);
    coning_outdir_free(job.out);
    coning_case_release(&c);
  }
  coning_deck_free(d);
  coning_units_free(u);
  return rc;
}

static int run_deck(const char *text, coning_summary **sm, coning_err *err)
{
  return run_deck_out(text, NULL, sm, err);
}

/* number of comma-separated fields of line `line` (0 = header) of a file */
static int csv_fields(const char *path, int line, int *nlines)
{
  FILE *f = fopen(path, "r");
  char buf[8192];
  int n = -1, k = 0;
  *nlines = 0;
  if (!f) return -1;
  while (fgets(buf, sizeof buf, f)) {
    if (k == line) {
      n = 1;
      for (char *c = buf; *c; c++)
        n += *c == ',';
    }
    k++;
  }
  *nlines = k;
  fclose(f);
  return n;
}

int main(void)
{
  coning_init();
  coning_err err = {0};
  coning_aec_params p;
  CHECK_OK(coning_aec_table1(&p, &err), &err);
  coning_aec_theory th;
  CHECK_OK(coning_aec_theory_init(&th, &p, NULL, &err), &err);
  coning_aec_cr_map_settings ms;
  coning_aec_cr_map_settings_default(&ms);
  coning_aec_cr_ws *w = coning_aec_cr_ws_alloc(&th, &ms.search, &err);
  CHECK(w != NULL, "workspace: %s", err.msg);

  /* -- fast cells against the full solve -- */
  const double cs[] = {3.7, 20.5, 41.3, 87.1}, rs[] = {0.0113, 0.0379, 0.0713};
  for (int i = 0; i < 4; i++)
    for (int j = 0; j < 3; j++) {
      coning_aec_cr_cell cell;
      coning_aec_theory_result res;
      coning_aec_theory t = th;
      coning_aec_theory_set_cr(&t, cs[i], rs[j]);
      CHECK_OK(coning_aec_cr_cell_eval(w, cs[i], rs[j], &cell, &err), &err);
      CHECK_OK(coning_aec_theory_solve(&t, &ms.search, &res, &err), &err);
      /* both refine the same roots; the cell's tolerance is 1e-8 in ln phi
       * and theta ~ phi^2..3: bar 1e-7 */
      CHECK_REL(cell.theta_T, res.theta_T, 1e-7);
      CHECK(cell.stable == res.stable, "stable flag (%g, %g)", cs[i], rs[j]);
      if (isfinite(res.theta_E)) CHECK_REL(cell.theta_E, res.theta_E, 1e-7);
      if (isfinite(res.theta_1)) CHECK_REL(cell.theta_1, res.theta_1, 1e-7);
      CHECK(isfinite(cell.theta_E) == isfinite(res.theta_E), "theta_E found");
      /* peak by a parabola through 3 grid points vs golden section: the
       * grid step is 0.08 in ln phi, parabola error ~h^2 * (relative
       * curvature) ~ 1e-3 measured 2e-4; bar 2e-3 */
      CHECK_REL(cell.delta_max, res.delta_max, 2e-3);
    }

  /* -- stability boundary: max delta_s changes sign across c_b -- */
  {
    double rb = 0.0413, cb;
    CHECK_OK(coning_aec_cr_boundary_c(w, rb, 1e4, &cb, &err), &err);
    CHECK(cb > 0 && isfinite(cb), "boundary c at rho-bar %g: %g", rb, cb);
    for (int side = 0; side < 2; side++) {
      coning_aec_theory t = th;
      coning_aec_theory_result res;
      coning_aec_theory_set_cr(&t, cb * (side ? 1 + 1e-5 : 1 - 1e-5), rb);
      CHECK_OK(coning_aec_theory_solve(&t, &ms.search, &res, &err), &err);
      CHECK(res.stable == side, "boundary side %d: stable %d", side,
            res.stable);
    }
    /* below rho-bar_min every c >= 0 is stable */
    CHECK_OK(coning_aec_cr_boundary_c(w, 0.003, 1e4, &cb, &err), &err);
    CHECK(cb == 0.0, "small rho-bar stable for all c (got c_b = %g)", cb);
  }

  /* -- theta_E curve: the quadratic root reproduces theta_E -- */
  for (double rb = 0.033; rb < 0.056; rb += 0.0071) {
    double cE;
    CHECK_OK(coning_aec_cr_theta_E_c(w, rb, 0.75 * DEG, 1e4, &cE, &err), &err);
    CHECK(isfinite(cE), "theta_E curve at rho-bar %g", rb);
    coning_aec_theory t = th;
    coning_aec_theory_result res;
    coning_aec_theory_set_cr(&t, cE, rb);
    CHECK_OK(coning_aec_theory_solve(&t, &ms.search, &res, &err), &err);
    CHECK_REL(res.theta_E, 0.75 * DEG, 1e-8); /* closed form vs Brent */
  }
  {
    /* beyond its end on the boundary the curve does not exist */
    double cE;
    CHECK_OK(coning_aec_cr_theta_E_c(w, 0.09, 0.75 * DEG, 1e4, &cE, &err),
             &err);
    CHECK(isnan(cE), "no theta_E = 0.75 deg at rho-bar 0.09 (c %g)", cE);
  }

  /* -- grid layout: cells[i * nrho + j], c along i -- */
  {
    coning_aec_cr_map_settings m2 = ms;
    m2.nc = 5;
    m2.nrho = 4;
    m2.c_min = 1.0;
    m2.c_max = 60.0;
    m2.rho_min = 0.01;
    m2.rho_max = 0.08;
    coning_aec_cr_cell cells[20], one;
    CHECK_OK(coning_aec_cr_map_grid(w, &m2, 1.0, cells, &err), &err);
    CHECK_OK(
        coning_aec_cr_cell_eval(w, 60.0, 0.08 * 2 / 3 + 0.01 / 3, &one, &err),
        &err);
    CHECK_REL(cells[4 * 4 + 2].c, 60.0, 1e-15);
    CHECK_REL(cells[4 * 4 + 2].rho_bar, one.rho_bar, 1e-14);
    CHECK_REL(cells[4 * 4 + 2].theta_T, one.theta_T, 1e-14);
  }

  /* -- cubic interface scaling: M -> k M leaves delta(M~) alone and
   * scales theta(M~) by k^(-1/2) (phi = sqrt(M~ I~/(k k3)), M = M~ I~ phi):
   * theta_T, theta_E ~ k^(-1/2), the peak rate and the boundary are
   * unchanged. Exact algebra: bars are the root tolerances. -- */
  {
    coning_aec_theory t1 = th, tk = th;
    coning_aec_theory_set_cr(&t1, 20.5, 0.0379);
    coning_aec_theory_set_cr(&tk, 20.5, 0.0379);
    for (double k = 0.5; k <= 2.0; k *= 4.0) {
      tk.M_scale = k;
      coning_aec_theory_result r1, rk;
      CHECK_OK(coning_aec_theory_solve(&t1, &ms.search, &r1, &err), &err);
      CHECK_OK(coning_aec_theory_solve(&tk, &ms.search, &rk, &err), &err);
      CHECK_REL(rk.theta_T, r1.theta_T / sqrt(k), 1e-9);
      CHECK_REL(rk.theta_E, r1.theta_E / sqrt(k), 1e-9);
      CHECK_REL(rk.delta_max, r1.delta_max, 1e-9);
      coning_aec_cr_ws *wk = coning_aec_cr_ws_alloc(&tk, &ms.search, &err);
      double cb1, cbk;
      CHECK_OK(coning_aec_cr_boundary_c(w, 0.0413, 1e4, &cb1, &err), &err);
      CHECK_OK(coning_aec_cr_boundary_c(wk, 0.0413, 1e4, &cbk, &err), &err);
      CHECK_REL(cbk, cb1, 1e-7);
      coning_aec_cr_ws_free(wk);

      /* the map point handed to the sweep engine carries the same
       * interface: half/twice the nominal torque at 0.46 mrad */
      coning_aec_params q;
      CHECK_OK(coning_aec_cr_point_params(&p, 20.5, 0.0379, k, &q, &err), &err);
      CHECK_REL(coning_aec_moment(&q, NULL, 0.46e-3),
                k * coning_aec_moment(&p, NULL, 0.46e-3), 1e-14);
      CHECK_REL(q.rho_bar, 0.0379, 1e-15);
      CHECK_REL(q.c, 20.5, 1e-15);
      coning_aec_theory tq;
      coning_aec_theory_result rq;
      CHECK_OK(coning_aec_theory_init(&tq, &q, NULL, &err), &err);
      CHECK_OK(coning_aec_theory_solve(&tq, &ms.search, &rq, &err), &err);
      CHECK_REL(rq.theta_T, rk.theta_T, 1e-12);
    }
  }

  /* -- a tabulated interface (Fig. 6 style data sampled from Eq. 22):
   * the Steffen spline reproduces the cubic to ~1e-3 between 12 knots;
   * the threshold follows within 1 %. The spline lives in the model's
   * workspace: the damper sizing's parameter copies (plain values) leave
   * it untouched. -- */
  {
    coning_aec_params q;
    CHECK_OK(coning_aec_table1(&q, &err), &err);
    q.stiffness = CONING_AEC_TABLE;
    q.ntab_phi = q.ntab_M = 12;
    for (size_t k = 0; k < 12; k++) {
      q.tab_phi[k] = 1e-4 * k;
      q.tab_M[k] = p.k3 * pow(q.tab_phi[k], 3);
    }
    CHECK_OK(coning_aec_derive(&q, &err), &err);
    void *tw = NULL;
    CHECK_OK(coning_model_ws_alloc(&coning_model_aec_bearing, &q, &tw, &err),
             &err);
    coning_aec_theory tt, tc = th;
    CHECK_OK(coning_aec_theory_init(&tt, &q, tw, &err), &err);
    coning_aec_theory_set_cr(&tt, 20.5, 0.0379);
    coning_aec_theory_set_cr(&tc, 20.5, 0.0379);
    coning_aec_theory_state st1, st2;
    CHECK_OK(coning_aec_theory_marginal(&tt, 1, 1e-6, 1e-2, &st1, &err), &err);
    CHECK_OK(coning_aec_theory_marginal(&tc, 1, 1e-6, 1e-2, &st2, &err), &err);
    CHECK_REL(st1.theta, st2.theta, 1e-2);
    coning_aec_damper_sizing ds;
    CHECK_OK(coning_aec_theory_damper(&q, 1.9e-3, &ds, &err), &err);
    CHECK(isfinite(ds.beta_scale), "table damper sizing");
    CHECK_REL(coning_aec_moment(&q, tw, 2.5e-4), p.k3 * pow(2.5e-4, 3), 1e-2);
    /* without its workspace the table form has no M(phi) */
    CHECK(isnan(coning_aec_moment(&q, NULL, 2.5e-4)), "table without spline");
    coning_model_ws_free(&coning_model_aec_bearing, tw);
  }

  /* -- error paths -- */
  {
    coning_err e2 = {0};
    coning_aec_cr_map_settings m2 = ms;
    double fac;
    m2.rho_axis = 1;
    CHECK(coning_aec_cr_rho_factor(&p, &m2, &fac, &e2) == CONING_EINPUT &&
              strstr(e2.msg, "parameters.D"),
          "rho axis without geometry: '%s'", e2.msg);
    coning_aec_params q = p, q2;
    q.D = 0.0127;
    q.d_m = 0.1016;
    CHECK_OK(coning_aec_cr_rho_factor(&q, &m2, &fac, &e2), &e2);
    CHECK_REL(fac, 0.0127 / 0.1016, 1e-15); /* rho-bar = D rho/d_m, Eq. 6 */
    CHECK(coning_aec_cr_point_params(&p, 1, 0.01, -2, &q2, &e2) ==
              CONING_EINPUT,
          "negative stiffness scale");
    coning_aec_theory_search bad = ms.search;
    bad.ngrid = 3;
    CHECK(coning_aec_cr_ws_alloc(&th, &bad, &e2) == NULL &&
              e2.code == CONING_EINPUT,
          "too few scan points");
  }
  coning_aec_cr_ws_free(w);

  /* -- the analyses through a deck, no files (the sweep engine's way) -- */
  {
    char text[4096];
    coning_summary *sm;
    snprintf(text, sizeof text,
             "%sanalysis: interface_theory\nrun:\n  n: 41\n  frozen: "
             "false\n  plots: false\n",
             deck_head);
    CHECK_OK(run_deck(text, &sm, &err), &err);
    /* the fit reproduces the targets (root tolerance 1e-10) */
    CHECK_REL(result(sm, "fit_theta_T"), 0.05, 1e-9);
    CHECK_REL(result(sm, "fit_theta_E"), 0.75, 1e-9);
    CHECK_REL(result(sm, "fit_c"), 20.49593742, 1e-7);
    CHECK_REL(result(sm, "tau_r"), 12.5068, 1e-4); /* aec.h reading */
    CHECK_REL(result(sm, "fit_dm_over_D_for_rho_min"), 0.06 / 0.03794200058,
              1e-7);
    coning_summary_free(sm);

    /* with files: the curve tables, header + n rows of 22 columns */
    const char *dir = CONING_BINARY_DIR "/aec_cr_map_test_out";
    CHECK_OK(run_deck_out(text, dir, &sm, &err), &err);
    coning_summary_free(sm);
    int nl, nf = csv_fields(CONING_BINARY_DIR
                            "/aec_cr_map_test_out/theory_curves_fit.csv",
                            1, &nl);
    CHECK(nf == 22 && nl == 42, "theory_curves_fit.csv: %d fields, %d lines",
          nf, nl);

    snprintf(text, sizeof text,
             "%sanalysis: cr_map\nrun:\n  nc: 12\n  nrho: 9\n  ncurve: 7\n"
             "  stiffness_scales: [1, 0.5]\n",
             deck_head);
    CHECK_OK(run_deck(text, &sm, &err), &err);
    CHECK_REL(result(sm, "nominal_fit_c"), 20.49593742, 1e-7);
    /* the softer interface's intersection: theta_T lines are
     * c = K(theta_T sqrt(k)) rho, so it moves; printed for the docs */
    CHECK(result(sm, "softer_fit_c") < result(sm, "nominal_fit_c"),
          "softer interface needs less c for the same angles");
    CHECK(result(sm, "damper_tau_needed") > 7.5,
          "theory's suppressing time constant (paper's bound 7.5 min is "
          "for its simulation point)");
    coning_summary_free(sm);

    /* verification by simulation (sweep engine, Eqs. 11a-c integrated) at
     * the theory's 0.05/0.75 deg point. The paper: the approximation
     * "accurately predict[s] threshold cone angle, and [falls] short in the
     * prediction of equilibrium cone angle". Measured (rotor axis, the
     * reading of Eq. 16): theta_T theory/sim 0.982, theta_E 0.877, onset
     * with the damper 1.099. Bars: threshold within 3 %; equilibrium short
     * by 5-20 %; onset late by 3-20 %. A broken model or theory (sign of
     * rho, a lost damper, a wrong Eq. 16) moves these by far more. */
    snprintf(text, sizeof text,
             "%sanalysis: cr_map\nrun:\n  nc: 6\n  nrho: 5\n  ncurve: 5\n"
             "  stiffness_scales: [1]\n  verify: true\n"
             "  verify_c: [20.4959]\n  verify_rho: [0.037942]\n",
             deck_head);
    CHECK_OK(run_deck(text, &sm, &err), &err);
    CHECK(result(sm, "verify_points") == 1 && result(sm, "verify_failed") == 0,
          "one point verified, %g failed", result(sm, "verify_failed"));
    double rT = result(sm, "verify_theta_T_ratio_min");
    double rE = result(sm, "verify_theta_E_ratio_min");
    double r1 = result(sm, "verify_theta_1_ratio_min");
    CHECK(fabs(rT - 1.0) < 0.03, "theory/sim threshold %g", rT);
    CHECK(rE > 0.80 && rE < 0.95, "theory/sim equilibrium %g", rE);
    CHECK(r1 > 1.03 && r1 < 1.2, "theory/sim onset with damper %g", r1);
    coning_summary_free(sm);

    snprintf(text, sizeof text,
             "%sanalysis: cr_map\nrun:\n  rho_axis: rho\n  nc: 4\n", deck_head);
    coning_err e2 = {0};
    CHECK(run_deck(text, &sm, &e2) == CONING_EINPUT &&
              strstr(e2.msg, "parameters.D"),
          "cr_map rho axis without D: '%s'", e2.msg);
    coning_summary_free(sm);
  }
  return check_report("aec_cr_map");
}
