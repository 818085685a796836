/* flex_simplified.c: the simplified model of seed 002 (Gale & Likins),
 * Eqs. (20)-(24) and Table 2, and the analysis `flex_simplified`.
 *
 * Readings adopted for the damaged OCR (evidence in
 * docs/flexible-simplified.md):
 *  - Eq. (20) "s = \dot{w}" is s = i w, and Eq. (21) "V = v/sigma0" is
 *    V = w/sigma0; "q" in "p less than one-tenth of ... q" is j.
 *  - Eq. (23): the radicand printed p^2 (1 - j^2) is p^2 (1 - j)^2: (23)
 *    is the quadratic left when the coning root V = p is divided out of
 *    (22), V^2 + p (1-j) V + [p^2 (1-j) - j] = 0, remainder p^3 (1-j).
 *  - Eq. (24): "-(p/2)(j-1)" contradicts (23) (whose first term is
 *    -(p/2)(1-j) = +(p/2)(j-1)); the sign of (23) is kept.
 *  - Table 2's simple-model V2 = 1.637 is the magnitude of the negative
 *    (backward-whirl) root; with p from Table 1 it fixes j and mu r3^2.
 *    Its V3 = 0.1003 cannot be a root of (22) for any mu r3^2 > 0: the
 *    coning root lies strictly between 0 and p (f(0) = p j > 0, f(p) =
 *    p^3 (1 - j) < 0), and p = 0.09997 < 0.1003. It equals the complex
 *    column's value and is evidently copied from it. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_poly.h>
#include <gsl/gsl_sort.h>
#include "coning/analysis.h"
#include "coning/appendage.h"
#include "coning/flex.h"
#include "coning/output.h"
#include "coning/plot.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* ---- despin-law sign check, 002 Eqs. (10), (12)-(13) --------------------- */

int coning_flex_despin_roots(double J, double K_c, double w_p, double d_p,
                             double w_z, double d_z, int sgn, double re[5],
                             double im[5], coning_err *err)
{
  if (!(J > 0) || !(K_c > 0) || !(w_p > 0) || !(w_z > 0) || !(d_p >= 0) ||
      !(d_z >= 0) || (sgn != 1 && sgn != -1))
    return coning_errf(err, CONING_EINPUT,
                       "despin loop: expected J, K_c, w_p, w_z > 0, damping "
                       "ratios >= 0 and sgn = +-1, got J = %g, K_c = %g, "
                       "w_p = %g, w_z = %g, d_p = %g, d_z = %g, sgn = %d",
                       J, K_c, w_p, w_z, d_p, d_z, sgn);
  /* J s^3 (s^2/w_p^2 + 2 d_p s/w_p + 1) + sgn K_c (s^2/w_z^2 + 2 d_z s/w_z
   * + 1), ascending powers */
  const double a[6] = {
      sgn * K_c, sgn * 2 * K_c * d_z / w_z, sgn * K_c / (w_z * w_z),
      J,         2 * J * d_p / w_p,         J / (w_p * w_p)};
  double z[10];
  gsl_poly_complex_workspace *w = gsl_poly_complex_workspace_alloc(6);
  if (!w) return coning_errf(err, CONING_ENOMEM, "despin loop: out of memory");
  int st = gsl_poly_complex_solve(a, 6, w, z);
  gsl_poly_complex_workspace_free(w);
  if (st)
    return coning_errf(err, CONING_ENUMERIC,
                       "despin loop: gsl_poly_complex_solve failed: %s",
                       gsl_strerror(st));
  int idx[5] = {0, 1, 2, 3, 4};
  for (int i = 1; i < 5; i++) /* decreasing real part */
    for (int k = i; k > 0 && z[2 * idx[k]] > z[2 * idx[k - 1]]; k--) {
      int t = idx[k];
      idx[k] = idx[k - 1];
      idx[k - 1] = t;
    }
  for (int k = 0; k < 5; k++)
    re[k] = z[2 * idx[k]], im[k] = z[2 * idx[k] + 1];
  return CONING_OK;
}

int coning_flex_despin_lead_limit(double J, double K_c, double w_p, double d_p,
                                  double d_z, double w_lo, double w_hi,
                                  double *w_z, coning_err *err)
{
  double re[5], im[5];
  int rc;
  *w_z = NAN;
  if ((rc = coning_flex_despin_roots(J, K_c, w_p, d_p, w_lo, d_z, 1, re, im,
                                     err)))
    return rc;
  const double r_lo = re[0];
  if ((rc = coning_flex_despin_roots(J, K_c, w_p, d_p, w_hi, d_z, 1, re, im,
                                     err)))
    return rc;
  if (!(r_lo < 0 && re[0] > 0))
    return coning_errf(err, CONING_ENUMERIC,
                       "despin loop: lead frequencies %g and %g rad/s do not "
                       "bracket the stability limit (largest real parts %g, "
                       "%g 1/s)",
                       w_lo, w_hi, r_lo, re[0]);
  double lo = w_lo, hi = w_hi;
  /* 60 halvings: the bracket shrinks below DBL_EPSILON of w_hi */
  for (int it = 0; it < 60; it++) {
    const double mid = 0.5 * (lo + hi);
    if ((rc = coning_flex_despin_roots(J, K_c, w_p, d_p, mid, d_z, 1, re, im,
                                       err)))
      return rc;
    if (re[0] < 0)
      lo = mid;
    else
      hi = mid;
  }
  *w_z = 0.5 * (lo + hi);
  return CONING_OK;
}

/* ---- settings ------------------------------------------------------------ */

typedef struct {
  double V2_printed, V3_printed, ratio_printed; /* Table 2, simple column */
  double V1_full, V2_full, V3_full;             /* Table 2, complex column */
  double p_case;                                /* "For p = 1" */
  double p1_printed[3];                         /* |V| = 3.6, 1.25, 0.66 */
  size_t np1;
  double p1_full[3]; /* 2.0, 1.26, 0.76 */
  size_t np1f;
  double p_min, p_max;
  int np;
  double Omega_min, Omega_max;
  int nOmega;
  int compare_full;
} fs_settings;

static const coning_param settings[] = {
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, fs_settings, V2_printed,
                      "V2_printed", "1", 1.637, 0, INFINITY, CONING_F_GT_MIN,
                      "Table 2 simple-model |V2| (fits mu r3^2)"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, fs_settings, V3_printed,
                      "V3_printed", "1", 0.1003, 0, INFINITY, CONING_F_GT_MIN,
                      "Table 2 simple-model V3 (coning)"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, fs_settings, ratio_printed,
                      "ratio_printed", "1", 1.13, 0, INFINITY, CONING_F_GT_MIN,
                      "Table 2 V1/V2"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, fs_settings, V1_full, "V1_full", "1",
                      1.501, 0, INFINITY, CONING_F_GT_MIN,
                      "Table 2 complex-model V1"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, fs_settings, V2_full, "V2_full", "1",
                      1.333, 0, INFINITY, CONING_F_GT_MIN,
                      "Table 2 complex-model V2"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, fs_settings, V3_full, "V3_full", "1",
                      0.1003, 0, INFINITY, CONING_F_GT_MIN,
                      "Table 2 complex-model V3"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, fs_settings, p_case, "p_case", "1",
                      1.0, 0, INFINITY, CONING_F_GT_MIN,
                      "momentum ratio of the tuned case (002: p = 1)"),
    CONING_PARAM_VEC(CONING_SEC_SETTINGS, fs_settings, p1_printed, np1,
                     "p_case_printed", "1", 0, INFINITY, 0,
                     "printed |V| at p_case (default 3.6, 1.25, 0.66)"),
    CONING_PARAM_VEC(
        CONING_SEC_SETTINGS, fs_settings, p1_full, np1f, "p_case_full", "1", 0,
        INFINITY, 0,
        "printed complex-model |V| at p_case (default 2.0, 1.26, 0.76)"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, fs_settings, p_min, "p_min", "1",
                      0.01, 0, INFINITY, CONING_F_GT_MIN,
                      "roots-vs-p sweep: smallest p"),
    CONING_PARAM_REAL(CONING_SEC_SETTINGS, fs_settings, p_max, "p_max", "1",
                      10.0, 0, INFINITY, CONING_F_GT_MIN,
                      "roots-vs-p sweep: largest p"),
    CONING_PARAM_INT(CONING_SEC_SETTINGS, fs_settings, np, "np", 301, 2,
                     1000000, "roots-vs-p sweep: points (log spaced)"),
    CONING_PARAM_REAL(
        CONING_SEC_SETTINGS, fs_settings, Omega_min, "Omega_min", "rad/s", 3.4,
        0, INFINITY, CONING_F_GT_MIN,
        "roots-vs-spin sweep: lowest Omega (002 Table 1: 3.4 rad/s)"),
    CONING_PARAM_REAL(
        CONING_SEC_SETTINGS, fs_settings, Omega_max, "Omega_max", "rad/s",
        102.0, 0, INFINITY, CONING_F_GT_MIN,
        "roots-vs-spin sweep: highest Omega (002 Table 1: 102 rad/s)"),
    CONING_PARAM_INT(CONING_SEC_SETTINGS, fs_settings, nOmega, "nOmega", 200, 2,
                     1000000, "roots-vs-spin sweep: points"),
    CONING_PARAM_BOOL(
        CONING_SEC_SETTINGS, fs_settings, compare_full, "compare_full", 1,
        "also compute the full hybrid-coordinate model's eigenvalues "
        "(flexible_dualspin) as Table 2 does"),
};
#undef FS

static int check(const coning_case *c, coning_err *err)
{
  const fs_settings *s = c->s;
  if (!(s->p_max > s->p_min))
    return coning_errk(err, CONING_EINPUT, "run.p_max",
                       "expected more than run.p_min = %g, got %g", s->p_min,
                       s->p_max);
  if (!(s->Omega_max > s->Omega_min))
    return coning_errk(err, CONING_EINPUT, "run.Omega_max",
                       "expected more than run.Omega_min = %g "
                       "rad/s, got %g rad/s",
                       s->Omega_min, s->Omega_max);
  return CONING_OK;
}

/* ---- full-model comparison (5a's flexible_dualspin) ---------------------- */

typedef struct {
  int ok;
  char err[CONING_ERR_MSG];
  double V[3]; /* |freq|/sigma0 of: bend (largest), bend (other), nutation */
  double max_re;
  size_t nzero;
} full_result;

/* Frequencies of the full model's nutation and two lowest appendage modes,
 * normalised by sigma0. fp names builtin appendages only (no units needed);
 * their data live in a store of this call. */
static void full_modes(coning_flex_params *fp, double sigma0, full_result *r)
{
  coning_err e = {0};
  size_t nm = 0, nz = 0;
  double mr = 0;
  coning_flex_mode *modes = NULL;
  coning_flex_sys *sy = NULL;
  coning_store *store = coning_store_alloc();
  const coning_derive_ctx ctx = {NULL, store};
  r->ok = 0;
  if (!store) {
    coning_errf(&e, CONING_ENOMEM, "out of memory");
    goto fail;
  }
  if (coning_flex_derive(fp, &ctx, &e) || !(sy = coning_flex_sys_alloc(fp, &e)))
    goto fail;
  modes = calloc(fp->nlin ? fp->nlin : 1, sizeof *modes);
  if (!modes) {
    coning_errf(&e, CONING_ENOMEM, "out of memory");
    goto fail;
  }
  if (coning_flex_modes(fp, sy, modes, &nm, &nz, &mr, &e)) goto fail;
  double nut = NAN, b[2] = {NAN, NAN};
  size_t nb = 0;
  for (size_t k = 0; k < nm; k++) {
    if (modes[k].kind == CONING_FLEX_MODE_NUTATION && isnan(nut))
      nut = modes[k].freq;
    if (modes[k].kind == CONING_FLEX_MODE_APPENDAGE && nb < 2 &&
        strstr(modes[k].label, "bend"))
      b[nb++] = modes[k].freq;
  }
  if (isnan(nut) || nb < 2) {
    coning_errf(&e, CONING_ENUMERIC,
                "full model: found %s nutation mode and %zu bending modes",
                isnan(nut) ? "no" : "a", nb);
    goto fail;
  }
  r->V[0] = fmax(b[0], b[1]) / sigma0;
  r->V[1] = fmin(b[0], b[1]) / sigma0;
  r->V[2] = nut / sigma0;
  r->max_re = mr;
  r->nzero = nz;
  r->ok = 1;
fail:
  if (!r->ok) snprintf(r->err, sizeof r->err, "%s", e.msg);
  free(modes);
  coning_flex_sys_free(sy);
  coning_store_free(store);
}

/* The full model with the simplified model's assumptions (002 assumptions
 * 1-5): R = 0, no damper, no control, one particle appendage (the builtin
 * "particle" data: one sub-body, modes u1, u2 at sigma0, undamped). Its
 * eigenvalues must be i V sigma0 with V the roots of (22): a check of both
 * models by a second method. */
static void full_equivalent(const coning_flex_simple_params *sp, double sigma0,
                            full_result *r)
{
  coning_flex_params fp;
  memset(&fp, 0, sizeof fp);
  coning_params_defaults(coning_model_flexible_dualspin.params,
                         coning_model_flexible_dualspin.nparams, &fp);
  fp.Mtot = 53.7 * 14.593902937206364; /* enters only with F and cm terms */
  fp.I11 = fp.I22 = sp->I;
  fp.I33 = 2.0 * sp->g; /* theta3 decouples (tau = 0, assumption 1) */
  fp.Gr = sp->g;
  fp.Omega = sp->Omega;
  fp.m_d = 0;
  fp.control = CONING_FLEX_NOCTRL;
  fp.cm_coupling = 0;
  fp.R_n = 0;
  const double mu = sp->mu_r3sq / (sp->r3 * sp->r3);
  snprintf(fp.app_src[0], sizeof fp.app_src[0],
           "builtin:particle:%.17g:%.17g:%.17g:0", mu, sp->r3, sigma0);
  full_modes(&fp, sigma0, r);
}

/* The full model for the Table 1 baseline with the representative
 * baseline appendage (builtin:baseline); sigma_b (NAN: the data's 2.0 Hz)
 * overrides both bending frequencies, sigma0 normalises the result. */
static void full_baseline(double sigma_b, double sigma0, int eps_printed,
                          full_result *r)
{
  coning_flex_params fp;
  memset(&fp, 0, sizeof fp);
  coning_params_defaults(coning_model_flexible_dualspin.params,
                         coning_model_flexible_dualspin.nparams, &fp);
  const double slug = 14.593902937206364, sf2 = CONING_SLUG_FT2;
  /* 002 Table 1 baseline values (the model's parameters are required) */
  fp.Mtot = 53.7 * slug;
  fp.I11 = fp.I22 = 1800 * sf2;
  fp.I33 = 760 * sf2;
  fp.Gr = 360 * sf2;
  fp.Omega = 2 * M_PI;
  fp.sigma_set[0] = fp.sigma_set[1] = sigma_b;
  fp.m_d = 0.1 * slug;
  fp.omega_d = 1.26;
  fp.zeta_d = 0.1;
  fp.b_d = 13.5 * 0.3048;
  fp.control = CONING_FLEX_THIRD;
  fp.K_c = 1.5 * 1.3558179483314004; /* ft lbf/rad */
  fp.omega_p = 2.5;
  fp.delta_p = 0.35;
  fp.omega_z = 0.14;
  fp.delta_z = 1.06;
  fp.eps_sign = eps_printed; /* 1: Eq. (13) as printed */
  snprintf(fp.app_src[0], sizeof fp.app_src[0], "builtin:baseline");
  full_modes(&fp, sigma0, r);
}

/* The plot layer writes the legend top right, one line per series at 7 %
 * of the panel height: raise ymax (log axis: in decades) so the curves stay
 * below it. */
static void legend_room(coning_panel *a, size_t nlab)
{
  double lo = INFINITY, hi = -INFINITY;
  for (size_t k = 0; k < a->nseries; k++)
    for (size_t i = 0; i < a->series[k].n; i++) {
      const double v = a->series[k].y[i], x = a->series[k].x[i];
      if (!isfinite(v) || (a->logy && !(v > 0))) continue;
      if (a->xmax > a->xmin && (x < a->xmin || x > a->xmax)) continue;
      const double y = a->logy ? log10(v) : v;
      lo = fmin(lo, y), hi = fmax(hi, y);
    }
  if (!(hi > lo)) return;
  const double f = 0.07 * (double)(nlab + 1) + 0.03; /* legend share */
  const double y0 = lo - 0.04 * (hi - lo);
  const double y1 = (hi - f * y0) / (1 - f);
  a->ymin = a->logy ? pow(10, y0) : y0;
  a->ymax = a->logy ? pow(10, y1) : y1;
}

/* ---- run, phase by phase: each reads what the earlier ones left here ---- */
typedef struct {
  coning_job *job;
  coning_summary *sum; /* job->summary */
  const coning_flex_simple_params *sp;
  const fs_settings *s;
  double V[3];                 /* the roots of (22), ascending */
  double V1c[3];               /* the same at p = p_case */
  double pT2;                  /* Table 2's p */
  int is_t2;                   /* the deck is Table 2's case */
  full_result fe, fb, f1, fe1; /* full model: equivalent, baseline, and
                                  both at p = p_case */
} fs_run;

/* The roots of Eq. (22), two methods. */
static int roots(fs_run *rs, coning_err *err)
{
  int rc;
  double Vv[3];
  if ((rc = coning_flex_cubic_roots(rs->sp->p, rs->sp->j, rs->V, err)) ||
      (rc = coning_flex_cubic_roots_viete(rs->sp->p, rs->sp->j, Vv, err)))
    return rc;
  double dv = 0;
  for (int k = 0; k < 3; k++)
    dv = fmax(dv, fabs(rs->V[k] - Vv[k]));
  coning_summary_result(rs->sum, "p", rs->sp->p, "1",
                        "momentum ratio g Omega/(I sigma0), Eq. 21");
  coning_summary_result(rs->sum, "j", rs->sp->j, "1",
                        "inertia ratio I/(I - mu r3^2), Eq. 21");
  coning_summary_result(rs->sum, "mu_r3sq", rs->sp->mu_r3sq / CONING_SLUG_FT2,
                        "slug ft^2", "mu r3^2 used");
  coning_summary_result(
      rs->sum, "V1", rs->V[2], "1",
      "Eq. 22: forward appendage whirl (vibration in 1 direction)");
  coning_summary_result(rs->sum, "V2", rs->V[0], "1",
                        "Eq. 22: backward appendage whirl (printed as |V2|)");
  coning_summary_result(rs->sum, "V3", rs->V[1], "1", "Eq. 22: coning root");
  coning_summary_result(rs->sum, "ratio_V1_V2", rs->V[2] / -rs->V[0], "1",
                        "|V1/V2|");
  coning_summary_result(rs->sum, "roots_method_diff", dv, "1",
                        "max |GSL companion - Viete| over the three roots");
  coning_summary_result(rs->sum, "V1_rad_s", rs->V[2] * rs->sp->sigma0, "rad/s",
                        NULL);
  coning_summary_result(rs->sum, "V2_rad_s", rs->V[0] * rs->sp->sigma0, "rad/s",
                        NULL);
  coning_summary_result(rs->sum, "V3_rad_s", rs->V[1] * rs->sp->sigma0, "rad/s",
                        NULL);
  return rc;
}

/* Table 2 reconstruction. Table 2 is for the baseline: p from Table 1
 * (g = 360, I = 1800 slug ft^2, Omega = 2 pi rad/s) and Table 2's
 * sigma0 = 12.57 rad/s, whatever the deck's p (simplified_p1.yaml has
 * p = 1); the printed values are compared with the deck's roots only
 * when the deck is that case. */
static int table2(fs_run *rs, coning_err *err)
{
  int rc;
  rs->pT2 = 360.0 * 2 * M_PI / (1800.0 * 12.57);
  rs->is_t2 = fabs(rs->sp->p / rs->pT2 - 1) < 1e-3;
  coning_summary_result(rs->sum, "table2_p", rs->pT2, "1",
                        "p of Table 2 (Table 1 g, I, Omega; sigma0 = 12.57)");
  coning_summary_result(rs->sum, "deck_is_table2", rs->is_t2, "1",
                        "1 if the deck's p is Table 2's (printed columns of "
                        "table2.csv filled)");
  const double jf = coning_flex_j_from_root(rs->pT2, -rs->s->V2_printed);
  const double jv3 = coning_flex_j_from_root(rs->pT2, rs->s->V3_printed);
  coning_summary_result(rs->sum, "j_from_V2_printed", jf, "1",
                        "j for which -V2_printed is a root at Table 2's p");
  coning_summary_result(rs->sum, "mu_r3sq_from_V2_printed",
                        1800.0 * (1 - 1 / jf), "slug ft^2",
                        "mu r3^2 = I (1 - 1/j), I = 1800");
  coning_summary_result(rs->sum, "j_from_V3_printed", jv3, "1",
                        "j for which V3_printed is a root (< 1: impossible)");
  coning_summary_result(rs->sum, "mu_r3sq_from_V3_printed",
                        1800.0 * (1 - 1 / jv3), "slug ft^2",
                        "negative: V3_printed is no root for mu r3^2 > 0");
  coning_summary_result(rs->sum, "coning_root_bound", rs->pT2, "1",
                        "the coning root lies in (0, p) for every j > 1");
  {
    /* p free: the three printed relations (V2, V3 and Vieta's product =
     * -sum) give V1, j and p */
    const double v2 = -rs->s->V2_printed, v3 = rs->s->V3_printed;
    const double v1 = -(v2 + v3) / (1 + v2 * v3);
    const double jj = -(v1 * v2 + v1 * v3 + v2 * v3);
    const double pp = (v1 + v2 + v3) / jj;
    coning_summary_result(rs->sum, "free_p_V1", v1, "1",
                          "V1 if both printed V2, V3 were roots");
    coning_summary_result(rs->sum, "free_p_j", jj, "1", NULL);
    coning_summary_result(rs->sum, "free_p_p", pp, "1",
                          "p that would make V3_printed a root");
    coning_summary_result(rs->sum, "free_p_sigma0",
                          360.0 * 2 * M_PI / (1800.0 * pp), "rad/s",
                          "sigma0 that p would need (Table 1 g, I, Omega)");
    coning_summary_result(rs->sum, "free_p_ratio", v1 / -v2, "1", NULL);
  }
  /* the p = 1 case, same j */
  if ((rc = coning_flex_cubic_roots(rs->s->p_case, rs->sp->j, rs->V1c, err)))
    return rc;
  {
    double a[3] = {fabs(rs->V1c[2]), fabs(rs->V1c[0]), fabs(rs->V1c[1])};
    coning_summary_result_array(rs->sum, "p_case_abs_V", a, 3, "1");
    const double dpr[3] = {3.6, 1.25, 0.66};
    const double *pr = rs->s->np1 == 3 ? rs->s->p1_printed : dpr;
    coning_summary_result_array(rs->sum, "p_case_printed", pr, 3, "1");
    double jr[3];
    const double sg[3] = {1, -1, 1};
    for (int k = 0; k < 3; k++)
      jr[k] = coning_flex_j_from_root(rs->s->p_case, sg[k] * pr[k]);
    coning_summary_result_array(rs->sum, "p_case_j_from_printed", jr, 3, "1");
  }
  return rc;
}

/* The approximations (23)-(24). */
static void approximations(fs_run *rs)
{
  double a23[2], a24[2], as[2];
  coning_flex_approx23(rs->sp->p, rs->sp->j, a23);
  coning_flex_approx24(rs->sp->p, rs->sp->j, a24, as);
  coning_summary_result(rs->sum, "V1_eq23", a23[1], "1",
                        "Eq. 23 (reconstructed), +");
  coning_summary_result(rs->sum, "V2_eq23", a23[0], "1",
                        "Eq. 23 (reconstructed), -");
  coning_summary_result(rs->sum, "V1_eq24", a24[1], "1", "Eq. 24, +");
  coning_summary_result(rs->sum, "V2_eq24", a24[0], "1", "Eq. 24, -");
  coning_summary_result(rs->sum, "sqrt_j", as[1], "1", "Eq. 24: V ~ +-sqrt(j)");
  coning_summary_result(
      rs->sum, "eq23_rel_err",
      fmax(fabs(a23[1] / rs->V[2] - 1), fabs(a23[0] / rs->V[0] - 1)), "1",
      "max relative error of Eq. 23 at this p");
  coning_summary_result(
      rs->sum, "eq24_rel_err",
      fmax(fabs(a24[1] / rs->V[2] - 1), fabs(a24[0] / rs->V[0] - 1)), "1",
      "max relative error of Eq. 24 at this p");
}

/* The representative baseline appendage's 3 modes carry less than its
 * transverse inertia (Bessel: sum_k H_1k^2 <= inertia_Q11); the cubic
 * with that modal inertia in place of mu r3^2 predicts the full model's
 * shifts (a one-mode-per-direction reduction of Eqs. 6-7). */
static int modal(fs_run *rs, coning_err *err)
{
  int rc;
  {
    coning_appendage *ba = NULL;
    if ((rc = coning_appendage_baseline(&ba, err))) return rc;
    const size_t N = ba->nmodes;
    double h = 0;
    for (size_t k = 0; k < N; k++)
      h += 0.5 * (ba->H[k] * ba->H[k] + ba->H[N + k] * ba->H[N + k]);
    const double jm = rs->sp->I / (rs->sp->I - h);
    double Vm[3];
    rc = coning_flex_cubic_roots(rs->sp->p, jm, Vm, err);
    coning_appendage_free(ba);
    if (rc) return rc;
    coning_summary_result(rs->sum, "baseline_modal_inertia",
                          h / CONING_SLUG_FT2, "slug ft^2",
                          "representative appendage: sum_k (H1k^2 + H2k^2)/2 "
                          "over its modes");
    coning_summary_result(rs->sum, "j_modal", jm, "1", "I/(I - modal inertia)");
    coning_summary_result(rs->sum, "V1_modal", Vm[2], "1",
                          "Eq. 22 with j_modal");
    coning_summary_result(rs->sum, "V2_modal", Vm[0], "1",
                          "Eq. 22 with j_modal");
    coning_summary_result(rs->sum, "V3_modal", Vm[1], "1",
                          "Eq. 22 with j_modal");
  }
  return rc;
}

/* The full model (Table 2, complex column). */
static void full_model(fs_run *rs)
{
  full_equivalent(rs->sp, rs->sp->sigma0, &rs->fe);
  full_baseline(NAN, rs->sp->sigma0, 0, &rs->fb);
  /* The tuned case: "the fixed base frequencies ... equal to the rigid
   * g Omega/I", i.e. sigma1 = sigma2 lowered to p = p_case (for p = 1:
   * 1.2566 rad/s = 0.2 Hz, Table 1's lower limit), Omega kept. At p = 1
   * coning and bending mix, so the values are sorted by magnitude, as
   * printed. */
  const double sg1 = (360.0 * 2 * M_PI / 1800.0) / rs->s->p_case;
  full_baseline(sg1, sg1, 0, &rs->f1);
  full_equivalent(rs->sp,
                  rs->sp->g * rs->sp->Omega / (rs->sp->I * rs->s->p_case),
                  &rs->fe1);
  full_result *fr[2] = {&rs->f1, &rs->fe1};
  const char *fn[2] = {"full_baseline_p_case_abs_V", "full_equiv_p_case_abs_V"};
  for (int q = 0; q < 2; q++) {
    if (fr[q]->ok) {
      gsl_sort(fr[q]->V, 1, 3); /* ascending */
      const double d[3] = {fr[q]->V[2], fr[q]->V[1], fr[q]->V[0]};
      memcpy(fr[q]->V, d, sizeof d);
      coning_summary_result_array(rs->sum, fn[q], d, 3, "1");
    } else {
      coning_summary_result_text(rs->sum, fn[q], fr[q]->err);
    }
  }
  const double dpf[3] = {2.0, 1.26, 0.76};
  coning_summary_result_array(rs->sum, "p_case_full_printed",
                              rs->s->np1f == 3 ? rs->s->p1_full : dpf, 3, "1");
  if (rs->fe.ok) {
    coning_summary_result(rs->sum, "full_equiv_V1", rs->fe.V[0], "1",
                          "flexible_dualspin with the simplified model's "
                          "assumptions (must equal V1)");
    coning_summary_result(rs->sum, "full_equiv_V2", rs->fe.V[1], "1",
                          "(must equal |V2|)");
    coning_summary_result(rs->sum, "full_equiv_V3", rs->fe.V[2], "1",
                          "(must equal V3)");
  } else {
    coning_summary_result_text(rs->sum, "full_equiv_error", rs->fe.err);
  }
  if (rs->fb.ok) {
    coning_summary_result(rs->sum, "full_baseline_V1", rs->fb.V[0], "1",
                          "flexible_dualspin, Table 1 with the "
                          "representative appendage (paper: 1.501)");
    coning_summary_result(rs->sum, "full_baseline_V2", rs->fb.V[1], "1",
                          "(paper: 1.333)");
    coning_summary_result(rs->sum, "full_baseline_V3", rs->fb.V[2], "1",
                          "(paper: 0.1003)");
    coning_summary_result(rs->sum, "full_baseline_ratio",
                          rs->fb.V[0] / rs->fb.V[1], "1", "(paper: 1.13)");
    coning_summary_result(rs->sum, "full_baseline_max_re", rs->fb.max_re, "1/s",
                          "largest real part of the non-zero modes");
  } else {
    coning_summary_result_text(rs->sum, "full_baseline_error", rs->fb.err);
  }
}

/* Sign check of the despin law (002 Eqs. 10, 12-13) on the rigid theta3
 * loop with the Table 1 baseline: J = I33 - g = 760 - 360 slug ft^2,
 * K_c = 1.5 ft lbf/rad, w_p = 2.5 rad/s, d_p = 0.35, w_z = 0.14 rad/s,
 * d_z = 1.06. As printed the closed-loop polynomial has one sign change
 * (Descartes: exactly one positive real root, for every gain); with the
 * sign Eq. (10) implies it is Hurwitz up to the lead limit. */
static int despin_sign(fs_run *rs, coning_err *err)
{
  int rc;
  {
    const double Jd = (760.0 - 360.0) * CONING_SLUG_FT2,
                 Kc = 1.5 * CONING_SLUG_FT2, wp = 2.5, dp = 0.35, wz = 0.14,
                 dz = 1.06;
    double rc_re[5], rc_im[5], rp_re[5], rp_im[5], wlim;
    if ((rc = coning_flex_despin_roots(Jd, Kc, wp, dp, wz, dz, 1, rc_re, rc_im,
                                       err)) ||
        (rc = coning_flex_despin_roots(Jd, Kc, wp, dp, wz, dz, -1, rp_re, rp_im,
                                       err)) ||
        (rc = coning_flex_despin_lead_limit(Jd, Kc, wp, dp, dz, wz, 10.0, &wlim,
                                            err)))
      return rc;
    const double nu = 360.0 * 2 * M_PI / 1800.0; /* rigid coning g Omega/I */
    coning_summary_result(rs->sum, "sign_rigid_max_re_consistent", rc_re[0],
                          "1/s",
                          "rigid theta3 loop, eps = theta3 - theta_c (the "
                          "sign of Eq. 10): largest real part");
    coning_summary_result(rs->sum, "sign_rigid_max_re_printed", rp_re[0], "1/s",
                          "rigid theta3 loop, Eq. (13) as printed: a "
                          "positive real root");
    coning_summary_result(rs->sum, "sign_rigid_printed_im", rp_im[0], "1/s",
                          "its imaginary part (0: a real root)");
    coning_summary_result(rs->sum, "lead_limit_omega_z", wlim, "rad/s",
                          "rigid loop: lead frequency at which theta3 goes "
                          "unstable");
    coning_summary_result(rs->sum, "lead_limit_ratio", wlim / nu, "1",
                          "over the rigid coning frequency g Omega/I "
                          "(paper: about 0.15)");
    if (rs->s->compare_full) {
      full_result fpr = {0};
      full_baseline(NAN, rs->sp->sigma0, 1, &fpr);
      if (rs->fb.ok)
        coning_summary_result(rs->sum, "sign_full_max_re_consistent",
                              rs->fb.max_re, "1/s",
                              "flexible_dualspin baseline, "
                              "eps_sign: consistent");
      if (fpr.ok)
        coning_summary_result(rs->sum, "sign_full_max_re_printed", fpr.max_re,
                              "1/s",
                              "flexible_dualspin baseline, "
                              "eps_sign: printed");
      else
        coning_summary_result_text(rs->sum, "sign_full_printed_error", fpr.err);
    }
  }
  return rc;
}

/* ---- files -------------------------------------------------------------- */

/* table2.csv: paper simple, ours, full-equivalent, paper complex, full
 * baseline (ours). */
static int write_table2(fs_run *rs, coning_err *err)
{
  int rc;
  static const char *const nm[] = {"paper_simple", "ours_simple",
                                   "ours_full_equivalent", "paper_complex",
                                   "ours_full_baseline"};
  static const char *const un[] = {"1", "1", "1", "1", "1"};
  coning_csv *csv;
  if ((rc = coning_csv_open_text(rs->job->out, "table2.csv", 5, nm, un, "root",
                                 &csv, err)))
    return rc;
  double rows[4][5] = {
      {NAN, rs->V[2], rs->fe.ok ? rs->fe.V[0] : NAN, rs->s->V1_full,
       rs->fb.ok ? rs->fb.V[0] : NAN},
      {rs->s->V2_printed, -rs->V[0], rs->fe.ok ? rs->fe.V[1] : NAN,
       rs->s->V2_full, rs->fb.ok ? rs->fb.V[1] : NAN},
      {rs->s->V3_printed, rs->V[1], rs->fe.ok ? rs->fe.V[2] : NAN,
       rs->s->V3_full, rs->fb.ok ? rs->fb.V[2] : NAN},
      {rs->s->ratio_printed, rs->V[2] / -rs->V[0],
       rs->fe.ok ? rs->fe.V[0] / rs->fe.V[1] : NAN,
       rs->s->V1_full / rs->s->V2_full,
       rs->fb.ok ? rs->fb.V[0] / rs->fb.V[1] : NAN}};
  /* the paper's columns and the Table 1 full baseline belong beside the
   * deck's roots only when the deck is Table 2's case */
  for (int r = 0; r < 4 && !rs->is_t2; r++)
    rows[r][0] = rows[r][3] = rows[r][4] = NAN;
  static const char *const rn[4] = {"V1 (vibration 1)", "V2 (vibration 2)",
                                    "V3 (coning)", "ratio V1/V2"};
  for (int r = 0; r < 4 && !rc; r++)
    rc = coning_csv_row_text(csv, rows[r], rn[r], err);
  /* the p = p_case triple, |V| descending */
  const double dpr[3] = {3.6, 1.25, 0.66}, dpf[3] = {2.0, 1.26, 0.76};
  const double *pr = rs->s->np1 == 3 ? rs->s->p1_printed : dpr;
  const double *pf = rs->s->np1f == 3 ? rs->s->p1_full : dpf;
  const double ours[3] = {rs->V1c[2], -rs->V1c[0], rs->V1c[1]};
  static const char *const rp[3] = {"p_case |V| largest", "p_case |V| middle",
                                    "p_case |V| smallest"};
  for (int r = 0; r < 3 && !rc; r++) {
    const double row[5] = {pr[r], ours[r], rs->fe1.ok ? rs->fe1.V[r] : NAN,
                           pf[r], rs->f1.ok ? rs->f1.V[r] : NAN};
    rc = coning_csv_row_text(csv, row, rp[r], err);
  }
  rc = coning_csv_end(csv, rc, err);
  return rc;
}

/* The curves of roots_vs_p.csv, roots_vs_spin.csv and the plot: one
 * allocation, carved up. */
typedef struct {
  size_t np, nO;
  double *buf;
  double *px, *vm, *vc, *vp, *pl, *e23, *e24, *e24p, *e23p, *esq; /* vs p */
  double *Om, *fm, *fc, *fp, *fr, *fs;                            /* vs Omega */
} fs_curves;

/* Roots vs p (log spaced), same j; Eqs. (23)-(24) against them. */
static int roots_vs_p(fs_run *rs, const fs_curves *cv, coning_err *err)
{
  coning_csv *csv;
  int rc;
  static const char *const nm[] = {"p",
                                   "V_minus",
                                   "V_coning",
                                   "V_plus",
                                   "V23_minus",
                                   "V23_plus",
                                   "V24_minus",
                                   "V24_plus",
                                   "err_eq23",
                                   "err_eq24",
                                   "err_eq24_printed_sign",
                                   "err_eq23_printed_radicand"};
  static const char *const un[] = {"1", "1", "1", "1", "1", "1",
                                   "1", "1", "1", "1", "1", "1"};
  if ((rc = coning_csv_open(rs->job->out, "roots_vs_p.csv", 12, nm, un, &csv,
                            err)))
    return rc;
  for (size_t i = 0; i < cv->np; i++) {
    double x = rs->s->p_min * pow(rs->s->p_max / rs->s->p_min,
                                  (double)i / (double)(cv->np - 1));
    double r[3], q23[2], q24[2], qs[2];
    if ((rc = coning_flex_cubic_roots(x, rs->sp->j, r, err))) break;
    coning_flex_approx23(x, rs->sp->j, q23);
    coning_flex_approx24(x, rs->sp->j, q24, qs);
    /* the OCR's variants: Eq. (24) with its printed first term
     * -(p/2)(j-1), Eq. (23) with the printed radicand p^2 (1 - j^2) */
    const double b24 = -0.5 * x * (rs->sp->j - 1), sj = sqrt(rs->sp->j);
    const double d23 = x * x * (1 - rs->sp->j * rs->sp->j) -
                       4 * (x * x * (1 - rs->sp->j) - rs->sp->j);
    const double h23 = d23 >= 0 ? 0.5 * sqrt(d23) : NAN;
    const double b23 = -0.5 * x * (1 - rs->sp->j);
    cv->px[i] = x, cv->vm[i] = -r[0], cv->vc[i] = r[1], cv->vp[i] = r[2];
    cv->pl[i] = x;
    /* largest relative error over the two whirl roots */
    cv->e23[i] = fmax(fabs(q23[0] / r[0] - 1), fabs(q23[1] / r[2] - 1));
    cv->e24[i] = fmax(fabs(q24[0] / r[0] - 1), fabs(q24[1] / r[2] - 1));
    cv->e24p[i] =
        fmax(fabs((b24 - sj) / r[0] - 1), fabs((b24 + sj) / r[2] - 1));
    cv->e23p[i] =
        fmax(fabs((b23 - h23) / r[0] - 1), fabs((b23 + h23) / r[2] - 1));
    cv->esq[i] = fmax(fabs(-sj / r[0] - 1), fabs(sj / r[2] - 1));
    const double row[12] = {x,          r[0],       r[1],        r[2],
                            q23[0],     q23[1],     q24[0],      q24[1],
                            cv->e23[i], cv->e24[i], cv->e24p[i], cv->e23p[i]};
    /* plotted as log10 on a linear axis: a log axis over these ten
     * decades crowds its labels */
    cv->e23[i] = log10(cv->e23[i]), cv->e24[i] = log10(cv->e24[i]);
    cv->e24p[i] = log10(cv->e24p[i]), cv->e23p[i] = log10(cv->e23p[i]);
    cv->esq[i] = log10(cv->esq[i]);
    if ((rc = coning_csv_row(csv, row, err))) break;
  }
  return coning_csv_end(csv, rc, err);
}

/* Frequencies vs rotor spin. */
static int roots_vs_spin(fs_run *rs, const fs_curves *cv, coning_err *err)
{
  coning_csv *csv;
  int rc;
  static const char *const nm[] = {"Omega",       "p",      "f_minus",
                                   "f_coning",    "f_plus", "f_rigid_coning",
                                   "f_fixed_base"};
  static const char *const un[] = {"rad/s", "1", "Hz", "Hz", "Hz", "Hz", "Hz"};
  if ((rc = coning_csv_open(rs->job->out, "roots_vs_spin.csv", 7, nm, un, &csv,
                            err)))
    return rc;
  const double hz = rs->sp->sigma0 / (2 * M_PI);
  for (size_t i = 0; i < cv->nO; i++) {
    double O = rs->s->Omega_min + (rs->s->Omega_max - rs->s->Omega_min) *
                                      (double)i / (double)(cv->nO - 1);
    double x = rs->sp->g * O / (rs->sp->I * rs->sp->sigma0), r[3];
    if ((rc = coning_flex_cubic_roots(x, rs->sp->j, r, err))) break;
    cv->Om[i] = O, cv->fm[i] = -r[0] * hz, cv->fc[i] = r[1] * hz,
    cv->fp[i] = r[2] * hz;
    cv->fr[i] = x * hz, cv->fs[i] = hz;
    const double row[7] = {O,         x,         cv->fm[i], cv->fc[i],
                           cv->fp[i], cv->fr[i], cv->fs[i]};
    if ((rc = coning_csv_row(csv, row, err))) break;
  }
  return coning_csv_end(csv, rc, err);
}

static int plot_roots(fs_run *rs, const fs_curves *cv, coning_err *err)
{
  int rc;
  /* printed points: Table 2 (at the deck's p) and the p = 1 case */
  const double dpr[3] = {3.6, 1.25, 0.66};
  const double *pr = rs->s->np1 == 3 ? rs->s->p1_printed : dpr;
  double ppx[5] = {rs->pT2, rs->pT2, rs->s->p_case, rs->s->p_case,
                   rs->s->p_case};
  double ppy[5] = {rs->s->V2_printed, rs->s->V3_printed, pr[0], pr[1], pr[2]};
  coning_figure fig;
  memset(&fig, 0, sizeof fig);
  fig.title = "Gale & Likins simplified model, Eq. (22)";
  fig.npanels = 3;
  fig.height = 1150;
  coning_panel *a = &fig.panel[0];
  a->title = "Roots |V| of Eq. (22) vs momentum ratio p (j fixed)";
  a->xlabel = "p = g Omega/(I sigma0)";
  a->ylabel = "|V| = |w|/sigma0";
  a->logx = a->logy = 1;
  a->nseries = 5;
  a->series[0] = (coning_series){cv->px, cv->vp, cv->np, "V1 forward whirl", 0};
  a->series[1] =
      (coning_series){cv->px, cv->vm, cv->np, "|V2| backward whirl", 0};
  a->series[2] = (coning_series){cv->px, cv->vc, cv->np, "V3 coning", 0};
  a->series[3] =
      (coning_series){cv->px, cv->pl, cv->np, "V = p (rigid coning)", 2};
  a->series[4] = (coning_series){ppx, ppy, 5, "printed (Table 2, p = 1)", 1};
  legend_room(a, 5);
  coning_panel *c = &fig.panel[1];
  c->title = "Eqs. (23)-(24) vs the exact roots: max relative error of the "
             "two whirls";
  c->xlabel = "p = g Omega/(I sigma0)";
  c->ylabel = "log10 relative error";
  c->logx = 1;
  c->nseries = 5;
  c->series[0] = (coning_series){cv->px, cv->e23, cv->np,
                                 "Eq. (23), radicand repaired", 0};
  c->series[1] =
      (coning_series){cv->px, cv->e24, cv->np, "Eq. (24), sign repaired", 0};
  c->series[2] = (coning_series){cv->px, cv->esq, cv->np, "V = +-sqrt(j)", 2};
  c->series[3] =
      (coning_series){cv->px, cv->e24p, cv->np, "Eq. (24) as printed", 2};
  c->series[4] =
      (coning_series){cv->px, cv->e23p, cv->np, "Eq. (23) as printed", 2};
  /* the approximations are meant for p << j (002: "p <= 0.1 j"): show
   * p up to 1, where they fail */
  c->xmin = rs->s->p_min;
  c->xmax = fmin(rs->s->p_max, 1.0);
  if (!(c->xmax > c->xmin)) c->xmin = c->xmax = 0;
  legend_room(c, 5);
  coning_panel *b = &fig.panel[2];
  b->title = "Frequencies vs rotor spin";
  b->xlabel = "Omega, rad/s";
  b->ylabel = "frequency, Hz";
  b->logy = 1;
  b->nseries = 5;
  b->series[0] = (coning_series){cv->Om, cv->fp, cv->nO, "forward whirl", 0};
  b->series[1] = (coning_series){cv->Om, cv->fm, cv->nO, "backward whirl", 0};
  b->series[2] = (coning_series){cv->Om, cv->fc, cv->nO, "coning", 0};
  b->series[3] =
      (coning_series){cv->Om, cv->fr, cv->nO, "rigid coning g Omega/I", 2};
  b->series[4] =
      (coning_series){cv->Om, cv->fs, cv->nO, "fixed-base sigma0", 2};
  legend_room(b, 5);
  rc = coning_plot_write(&fig, rs->job->out, "roots", err);
  return rc;
}

static int write_curves(fs_run *rs, coning_err *err)
{
  const size_t np = (size_t)rs->s->np, nO = (size_t)rs->s->nOmega;
  fs_curves cv;
  memset(&cv, 0, sizeof cv);
  cv.np = np, cv.nO = nO;
  cv.buf = malloc((12 * np + 6 * nO) * sizeof *cv.buf);
  double *const buf = cv.buf;
  if (!buf)
    return coning_errf(err, CONING_ENOMEM, "flex_simplified: out of memory");
  cv.px = buf, cv.vm = cv.px + np, cv.vc = cv.vm + np, cv.vp = cv.vc + np;
  cv.pl = cv.vp + np, cv.e23 = cv.pl + np, cv.e24 = cv.e23 + np;
  cv.e24p = cv.e24 + np, cv.e23p = cv.e24p + np, cv.esq = cv.e23p + np;
  cv.Om = cv.esq + 2 * np, cv.fm = cv.Om + nO, cv.fc = cv.fm + nO;
  cv.fp = cv.fc + nO, cv.fr = cv.fp + nO, cv.fs = cv.fr + nO;
  int rc = roots_vs_p(rs, &cv, err);
  if (!rc) rc = roots_vs_spin(rs, &cv, err);
  if (!rc) rc = plot_roots(rs, &cv, err);
  free(buf);
  return rc;
}

static int run(coning_job *job, coning_err *err)
{
  fs_run rs;
  memset(&rs, 0, sizeof rs);
  rs.job = job;
  rs.sum = job->summary;
  rs.sp = job->c->p;
  rs.s = job->c->s;
  int rc = roots(&rs, err);
  if (!rc) rc = table2(&rs, err);
  if (!rc) approximations(&rs);
  if (!rc) rc = modal(&rs, err);
  if (!rc && rs.s->compare_full) full_model(&rs);
  if (!rc) rc = despin_sign(&rs, err);
  if (!rc && job->out) rc = write_table2(&rs, err);
  if (!rc && job->out) rc = write_curves(&rs, err);
  return rc;
}

const coning_analysis coning_analysis_flex_simplified = {
    .name = "flex_simplified",
    .cite = "002 Eqs. (15)-(24), Table 2",
    .doc = "roots of the simplified gyrostat-with-appendage cubic (22), "
           "Table 2 reconstruction, Eqs. (23)-(24), full-model comparison",
    .settings = settings,
    .nsettings = CONING_COUNT(settings),
    .settings_size = sizeof(fs_settings),
    .models = "flex_appendage_simplified",
    .check = check,
    .run = run,
};
