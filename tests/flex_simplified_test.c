/* tests/flex_simplified_test.c -- the simplified model of seed 002, Eqs.
 * (15)-(24) and Table 2: the cubic's roots by two methods, their Vieta
 * relations and bounds, the Table 2 reconstruction (mu r3^2 from V2 =
 * 1.637, why V3 = 0.1003 is no root), the p = 1 case, the approximations
 * (23)-(24), the model's first-order eigenvalues (LAPACK) against the
 * cubic, energy conservation in simulation, the analysis end to end with
 * the full hybrid model reduced to the simplified case, and bad input. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <cjson/cJSON.h>
#include "check.h"
#include "util.h"
#include "coning/coning.h"
#include "coning/appendage.h"
#include "flex_deck.h"
#include "coning/flex.h"
#include "coning/linalg.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* Table 1 and Table 2 data */
static const double G = 360, I = 1800, OM = 2 * M_PI, S0 = 12.57;

static double f22(double p, double j, double V)
{
  return V * V * V - p * j * V * V - j * V + p * j;
}

static void test_cubic(void)
{
  coning_err e = {0};
  const double ps[] = {0.001, 0.0273, 0.09997, 0.5, 1.0, 3.7, 41.0};
  const double js[] = {1.0001, 1.3, 2.986, 11.0, 250.0};
  double worst_m = 0, worst_r = 0, worst_v = 0;
  int bounds = 1;
  for (size_t a = 0; a < sizeof ps / sizeof *ps; a++)
    for (size_t b = 0; b < sizeof js / sizeof *js; b++) {
      double p = ps[a], j = js[b], V[3], W[3];
      CHECK_OK(coning_flex_cubic_roots(p, j, V, &e), &e);
      CHECK_OK(coning_flex_cubic_roots_viete(p, j, W, &e), &e);
      const double sc = 1 + p * j + sqrt(j);
      for (int k = 0; k < 3; k++) {
        worst_m = fmax(worst_m, fabs(V[k] - W[k]) / sc);
        worst_r = fmax(worst_r, fabs(f22(p, j, V[k])) / (sc * sc * sc));
      }
      /* Vieta: sum p j, pair sum -j, product -p j */
      worst_v = fmax(worst_v, fabs(V[0] + V[1] + V[2] - p * j) / sc);
      worst_v =
          fmax(worst_v,
               fabs(V[0] * V[1] + V[0] * V[2] + V[1] * V[2] + j) / (sc * sc));
      worst_v =
          fmax(worst_v, fabs(V[0] * V[1] * V[2] + p * j) / (sc * sc * sc));
      /* three sign changes of (22): V- < 0 < V3 < p < V+ */
      bounds &= V[0] < 0 && V[1] > 0 && V[1] < p && V[2] > p;
    }
  /* two independent methods (companion-matrix QR + Newton, Viete's
   * trigonometric formula) agree to rounding of the root scale */
  CHECK(worst_m < 1e-11, "GSL vs Viete %g", worst_m);
  CHECK(worst_r < 1e-14, "residual %g", worst_r);
  CHECK(worst_v < 1e-13, "Vieta %g", worst_v);
  CHECK(bounds, "root bounds V- < 0 < V3 < p < V+");
  double V[3];
  CHECK(coning_flex_cubic_roots(0.1, 0.9, V, &e) == CONING_EINPUT &&
            strstr(e.msg, "j = I/(I - mu r3^2) > 1"),
        "j <= 1 rejected: %s", e.msg);
  /* p = 0 (no spin): V = 0, +- sqrt(j), the fixed-base frequency raised by
   * the square root of the inertia ratio (the paper's Eq. 24 remark) */
  CHECK_OK(coning_flex_cubic_roots(0.0, 3.0, V, &e), &e);
  CHECK_REL(V[2], sqrt(3.0), 1e-14);
  CHECK_ABS(V[1], 0.0, 1e-15);
}

static void test_table2(void)
{
  coning_err e = {0};
  const double p = G * OM / (I * S0); /* Eq. (21) from Table 1 */
  CHECK_REL(p, 0.0999711266058804, 1e-13);
  /* Table 2 prints V2 = 1.637: as the backward root it fixes j */
  const double j = coning_flex_j_from_root(p, -1.637);
  CHECK_REL(j, 2.986091250495684, 1e-12);
  CHECK_REL(I * (1 - 1 / j), CONING_FLEX_MU_R3SQ_SLUGFT2, 1e-12);
  double V[3];
  CHECK_OK(coning_flex_cubic_roots(p, j, V, &e), &e);
  CHECK_REL(V[0], -1.637, 1e-12);            /* the printed V2 */
  CHECK_REL(V[2], 1.836209772347786, 1e-10); /* V1: blank in Table 2 */
  CHECK_REL(V[1], 0.0993131341122295, 1e-10);
  /* printed V3 = 0.1003 is above p: no j > 1 has it as a root */
  CHECK(V[1] < p && p < 0.1003, "coning root %g < p %g < 0.1003", V[1], p);
  CHECK(coning_flex_j_from_root(p, 0.1003) < 1, "0.1003 needs j < 1");
  /* printed ratio 1.13; the cubic gives 1.1217 (rounds to 1.12) */
  CHECK_REL(V[2] / -V[0], 1.121691980664, 1e-9);
  CHECK(fabs(V[2] / -V[0] - 1.13) > 0.005, "ratio differs from the print");
  {
    /* the printed ratio 1.13 (>= 1.125 at its two digits) needs j >= 3.06
     * (the ratio grows with j), where |V2| >= 1.656 > 1.637: V2 and the
     * ratio cannot both be roots of (22) at Table 1's p. Bisection on j. */
    double lo = 1.5, hi = 20, W[3];
    for (int it = 0; it < 80; it++) {
      const double mid = 0.5 * (lo + hi);
      CHECK_OK(coning_flex_cubic_roots(p, mid, W, &e), &e);
      if (W[2] / -W[0] < 1.125)
        lo = mid;
      else
        hi = mid;
    }
    CHECK_OK(coning_flex_cubic_roots(p, lo, W, &e), &e);
    CHECK_REL(lo, 3.0636, 1e-4); /* scipy brentq: 3.063610 */
    CHECK(-W[0] > 1.655, "|V2| at ratio 1.125: %g", -W[0]);
  }
  /* the p = 1 case with the same j: printed |V| = 3.6, 1.25, 0.66 */
  double W[3];
  CHECK_OK(coning_flex_cubic_roots(1.0, j, W, &e), &e);
  CHECK_ABS(W[2], 3.6, 0.05); /* 2 significant figures: +-0.05 */
  CHECK_ABS(W[1], 0.66, 0.005);
  CHECK_REL(-W[0], 1.260802802582, 1e-9); /* printed 1.25: off by 0.011 */
  /* Eq. (23) (reconstructed radicand p^2 (1-j)^2) and Eq. (24) */
  double a23[2], a24[2], as[2];
  coning_flex_approx23(p, j, a23);
  coning_flex_approx24(p, j, a24, as);
  /* (23) neglects only the remainder p^3 (1-j): relative error ~ p^3
   * (j-1)/(2 j^1.5); measured 2.0e-4 at the baseline */
  CHECK_REL(a23[1], V[2], 3e-4);
  CHECK_REL(a23[0], V[0], 3e-4);
  /* (24) drops p^2 terms under the root: measured 5.0e-3 */
  CHECK_REL(a24[1], V[2], 6e-3);
  CHECK_REL(a24[0], V[0], 6e-3);
  /* the printed sign of (24), -(p/2)(j-1), is worse than the corrected */
  const double printed24 = -0.5 * p * (j - 1) + sqrt(j);
  CHECK(fabs(printed24 - V[2]) > 10 * fabs(a24[1] - V[2]),
        "printed (24) %g vs corrected %g, exact %g", printed24, a24[1], V[2]);
  /* "In our case V ~ (3)^1/2" */
  CHECK_ABS(as[1], sqrt(3.0), 0.005);
  /* (23) drops only the remainder p^3 (1-j): its error falls as p^3,
   * error(p/10) ~ error(p)/1000; bound 1/500 */
  double b23[2], Vs[3];
  CHECK_OK(coning_flex_cubic_roots(p / 10, j, Vs, &e), &e);
  coning_flex_approx23(p / 10, j, b23);
  CHECK(fabs(b23[1] - Vs[2]) < fabs(a23[1] - V[2]) / 500, "Eq. 23 order");
}

/* The model's first-order system (its constant Jacobian) has eigenvalues
 * +-i V sigma0 and a double zero: LAPACK dgeev against the cubic. */
static void test_model(void)
{
  tcase t;
  int rc =
      tcase_open(&t, "model: flex_appendage_simplified\n"
                     "parameters:\n"
                     "  Omega: \"37.3 rad/s\"\n"
                     "  mu_r3sq: \"1234.5 slug ft^2\"\n"
                     "  r3: \"7.3 ft\"\n"
                     "initial:\n"
                     "  theta1: \"0.2 deg\"\n"
                     "  du2: \"0.03 m/s\"\n"
                     "analysis: simulate\n"
                     "run: {t_end: \"20 s\", dt_out: \"0.05 s\", rtol: 1e-12,"
                     " atol: 1e-15}\n");
  CHECK(rc == 0, "model deck: %s", t.err.msg);
  if (rc) {
    tcase_close(&t);
    return;
  }
  const coning_flex_simple_params *p = t.c.p;
  const coning_model *m = t.c.model;
  double J[64], dfdt[8], y0[8], wr[8], wi[8];
  m->init(p, y0, &t.err);
  m->jac(0, y0, J, dfdt, p, NULL); /* no workspace: none declared */
  /* the Jacobian against central differences of the RHS (linear: exact) */
  double worst = 0;
  for (int k = 0; k < 8; k++) {
    double yp[8], ym[8], fp[8], fm[8];
    memcpy(yp, y0, sizeof yp), memcpy(ym, y0, sizeof ym);
    yp[k] += 1e-3, ym[k] -= 1e-3;
    m->rhs(0, yp, fp, p, NULL), m->rhs(0, ym, fm, p, NULL);
    for (int i = 0; i < 8; i++)
      worst = fmax(worst, fabs((fp[i] - fm[i]) / 2e-3 - J[i * 8 + k]) /
                              (1 + fabs(J[i * 8 + k])));
  }
  CHECK(worst < 1e-9, "jac vs finite differences %g", worst);
  CHECK_OK(coning_eig(8, J, wr, wi, NULL, &t.err), &t.err);
  double im[8];
  for (int k = 0; k < 8; k++)
    im[k] = fabs(wi[k]) / p->sigma0;
  for (int a = 1; a < 8; a++) /* sort */
    for (int b = a; b > 0 && im[b] < im[b - 1]; b--) {
      double x = im[b];
      im[b] = im[b - 1], im[b - 1] = x;
    }
  double re = 0;
  for (int k = 0; k < 8; k++)
    re = fmax(re, fabs(wr[k]));
  /* undamped: real parts at rounding; |Im| = |V| pairs, two zeros */
  CHECK(re < 1e-9 * p->sigma0, "real parts %g", re);
  CHECK_ABS(im[0], 0, 1e-7);
  CHECK_ABS(im[1], 0, 1e-7);
  double Vs[3] = {fabs(p->V[1]), fabs(p->V[0]), fabs(p->V[2])};
  for (int a = 1; a < 3; a++)
    for (int b = a; b > 0 && Vs[b] < Vs[b - 1]; b--) {
      double x = Vs[b];
      Vs[b] = Vs[b - 1], Vs[b - 1] = x;
    }
  for (int k = 0; k < 3; k++) {
    CHECK_REL(im[2 + 2 * k], Vs[k], 1e-10);
    CHECK_REL(im[3 + 2 * k], Vs[k], 1e-10);
  }
  /* simulation: the energy is conserved (gyroscopic terms do no work) */
  coning_integ_opts o;
  coning_integ_opts_default(&o);
  o.method = "rk8pd", o.rtol = 1e-12, o.atol = 1e-15, o.t_end = 20,
  o.dt_out = 0;
  coning_integ *w = coning_integ_alloc(m, (void *)p, &o, &t.err);
  CHECK(w != NULL, "integ: %s", t.err.msg);
  if (w) {
    double y1[8];
    coning_integ_stats st;
    CHECK_OK(coning_integ_run(w, y0, NULL, NULL, y1, &st, &t.err), &t.err);
    double E1 = coning_flex_simple_energy(p, y1);
    /* rk8pd at rtol 1e-12 over ~20 coning periods: drift measured 1e-12;
     * 1e-9 still catches any wrong sign in Eqs. 15-18 (order-one drift) */
    CHECK_REL(E1, p->E0, 1e-9);
    coning_integ_free(w);
  }
  tcase_close(&t);
  /* bad input */
  tcase_open(&t, "model: flex_appendage_simplified\nparameters:\n"
                 "  mu_r3sq: \"1900 slug ft^2\"\nanalysis: simulate\n");
  CHECK(strstr(t.err.msg, "parameters.mu_r3sq: expected less than the system "
                          "inertia"),
        "mu_r3sq >= I: %s", t.err.msg);
  tcase_close(&t);
}

static double res(cJSON *r, const char *name)
{
  cJSON *it = cJSON_GetObjectItemCaseSensitive(r, name);
  cJSON *v = it ? cJSON_GetObjectItemCaseSensitive(it, "value") : NULL;
  return cJSON_IsNumber(v) ? v->valuedouble : NAN;
}

static void test_analysis(void)
{
  tcase t;
  char deck[2048];
  snprintf(deck, sizeof deck, "%s", "");
  FILE *f = fopen(
      CONING_SOURCE_DIR "/examples/flexible/simplified_baseline.yaml", "r");
  CHECK(f != NULL, "example deck");
  if (!f) return;
  size_t n = fread(deck, 1, sizeof deck - 1, f);
  deck[n] = 0;
  fclose(f);
  int rc = tcase_open(&t, deck);
  CHECK(rc == 0, "deck: %s", t.err.msg);
  if (rc) {
    tcase_close(&t);
    return;
  }
  char dir[] = "/tmp/coning_fs_XXXXXX";
  CHECK(mkdtemp(dir) != NULL, "mkdtemp");
  coning_summary *s = coning_summary_alloc();
  coning_outdir *o = coning_outdir_alloc(dir, &t.err);
  coning_job job = {.c = &t.c, .out = o, .summary = s};
  CHECK_OK(coning_job_run(&job, &t.err), &t.err);
  cJSON *r = coning_summary_results(s);
  CHECK_REL(res(r, "V2"), -1.637, 1e-6); /* slug via udunits: 2e-7 */
  CHECK_REL(res(r, "V1"), 1.836209772347786, 1e-6);
  CHECK(res(r, "deck_is_table2") == 1, "baseline deck is Table 2's case");
  /* the full hybrid-coordinate model (flexible_dualspin, Eqs. 6-9) with
   * the simplified model's assumptions: its eigenvalues reproduce the
   * cubic's roots (independent assembly and LAPACK dgeev vs Eq. 22) */
  CHECK_REL(res(r, "full_equiv_V1"), res(r, "V1"), 1e-9);
  CHECK_REL(res(r, "full_equiv_V2"), -res(r, "V2"), 1e-9);
  CHECK_REL(res(r, "full_equiv_V3"), res(r, "V3"), 1e-9);
  /* ... and at p = 1 (sigma0 lowered to g Omega/I), |V| descending */
  cJSON *pe = cJSON_GetObjectItemCaseSensitive(
      cJSON_GetObjectItemCaseSensitive(r, "full_equiv_p_case_abs_V"), "value");
  cJSON *pc = cJSON_GetObjectItemCaseSensitive(
      cJSON_GetObjectItemCaseSensitive(r, "p_case_abs_V"), "value");
  CHECK(cJSON_GetArraySize(pe) == 3 && cJSON_GetArraySize(pc) == 3,
        "p_case arrays");
  for (int k = 0; k < 3 && cJSON_GetArraySize(pe) == 3; k++)
    CHECK_REL(cJSON_GetArrayItem(pe, k)->valuedouble,
              cJSON_GetArrayItem(pc, k)->valuedouble, 1e-9);
  /* the full baseline with the representative appendage: its 3 modes
   * carry less transverse inertia than mu r3^2 (Bessel), so the bending
   * frequencies shift less than the particle model's, as in the paper
   * (Table 2: 1.501/1.333 vs 1.637) -- and it is stable */
  double b1 = res(r, "full_baseline_V1"), b2 = res(r, "full_baseline_V2");
  CHECK(b1 > 1 && b1 < res(r, "V1") && b2 > 1 && b2 < -res(r, "V2"),
        "full baseline %g %g", b1, b2);
  CHECK(res(r, "full_baseline_max_re") < 0, "baseline stable");
  /* second method for the full baseline: the cubic with the inertia the
   * three modes actually carry (sum_k H_k^2, Bessel) in place of mu r3^2.
   * The rest (damper, despin loop, torsion coupling) measured 0.9 %, 0.5 %,
   * 1.2 % when the test was added: bar 2 %. */
  CHECK_REL(res(r, "V1_modal"), b1, 0.02);
  CHECK_REL(-res(r, "V2_modal"), b2, 0.02);
  CHECK_REL(res(r, "V3_modal"), res(r, "full_baseline_V3"), 0.02);
  /* sign check in the analysis: rigid loop vs the full model (the
   * appendage torsion mode couples theta3: 4e-4 measured, bar 2e-3) */
  CHECK(res(r, "sign_rigid_max_re_consistent") < 0, "consistent stable");
  CHECK_REL(res(r, "sign_full_max_re_printed"),
            res(r, "sign_rigid_max_re_printed"), 2e-3);
  CHECK(res(r, "sign_full_max_re_consistent") < 0, "full consistent stable");
  CHECK_ABS(res(r, "lead_limit_ratio"), 0.15, 0.005);
  char path[512];
  const char *files[] = {"table2.csv", "roots_vs_p.csv", "roots_vs_spin.csv",
                         "roots.png", "roots.svg"};
  for (int k = 0; k < 5; k++) {
    snprintf(path, sizeof path, "%s/%s", dir, files[k]);
    CHECK(access(path, R_OK) == 0, "%s written", files[k]);
    unlink(path);
  }
  /* as the sweep engine runs it: no output directory, results only */
  {
    tcase u;
    CHECK(tcase_open(&u, deck) == 0, "deck again: %s", u.err.msg);
    coning_summary *s2 = coning_summary_alloc();
    coning_job j2 = {.c = &u.c, .out = NULL, .summary = s2};
    CHECK_OK(coning_job_run(&j2, &u.err), &u.err);
    CHECK_REL(res(coning_summary_results(s2), "V3"), res(r, "V3"), 1e-15);
    coning_summary_free(s2);
    tcase_close(&u);
  }
  rmdir(dir);
  coning_outdir_free(o);
  coning_summary_free(s);
  tcase_close(&t);
  /* the p = 1 deck: the Table 2 reconstruction still uses Table 2's p
   * (not the deck's), and says the deck is not Table 2's case */
  {
    tcase u;
    CHECK(tcase_open(&u, "model: flex_appendage_simplified\n"
                         "parameters: {Omega: \"62.85 rad/s\"}\n"
                         "analysis: flex_simplified\n"
                         "run: {compare_full: false}\n") == 0,
          "p = 1 deck: %s", u.err.msg);
    coning_summary *s2 = coning_summary_alloc();
    coning_job j2 = {.c = &u.c, .out = NULL, .summary = s2};
    CHECK_OK(coning_job_run(&j2, &u.err), &u.err);
    cJSON *r2 = coning_summary_results(s2);
    CHECK_REL(res(r2, "p"), 62.85 * 360 / (1800 * 12.57), 1e-12);
    CHECK(res(r2, "deck_is_table2") == 0, "not Table 2's case");
    CHECK_REL(res(r2, "mu_r3sq_from_V2_printed"), CONING_FLEX_MU_R3SQ_SLUGFT2,
              1e-12);
    CHECK_REL(res(r2, "V1"), 3.586533695, 1e-6); /* |V| = 3.6 printed */
    coning_summary_free(s2);
    tcase_close(&u);
  }
  /* a setting across two keys */
  tcase_open(&t, "model: flex_appendage_simplified\nanalysis: flex_simplified\n"
                 "run: {p_min: 2, p_max: 1}\n");
  CHECK(strstr(t.err.msg, "run.p_max: expected more than run.p_min"),
        "p range: %s", t.err.msg);
  tcase_close(&t);
}

/* Moving the attachment point Q by R = [0 0 d] while keeping the particle
 * where it is (r3 -> r3 - d) is the same physical system: the full model's
 * Eq. (6) coupling R~ P + H must not change, nor its eigenvalues. Checks
 * the appendage's P and H against flexible_dualspin's use of R. */
static void full_eig(double R3, double r3, double c, double out[3])
{
  coning_err e = {0};
  coning_flex_params fp;
  memset(&fp, 0, sizeof fp);
  coning_params_defaults(coning_model_flexible_dualspin.params,
                         coning_model_flexible_dualspin.nparams, &fp);
  fp.Mtot = 783.7, fp.I11 = fp.I22 = 2440.47, fp.I33 = 976.2, fp.Gr = 488.09;
  fp.Omega = 2 * M_PI, fp.m_d = 0, fp.control = CONING_FLEX_NOCTRL;
  fp.R[2] = R3, fp.R_n = 3;
  snprintf(fp.app_src[0], sizeof fp.app_src[0],
           "builtin:particle:%.17g:%.17g:12.57", c / (7.3 * 7.3), r3);
  coning_flex_mode modes[64];
  size_t nm = 0, nz = 0;
  double mr = 0;
  out[0] = out[1] = out[2] = NAN;
  coning_store *store = coning_store_alloc(); /* the builtin's data */
  const coning_derive_ctx ctx = {NULL, store};
  if (coning_flex_derive(&fp, &ctx, &e) == 0 && fp.nlin <= 64 &&
      tflex_modes(&fp, modes, &nm, &nz, &mr, &e) == 0) {
    size_t k = 0;
    for (size_t i = 0; i < nm && k < 3; i++)
      if (modes[i].freq > 1e-6) out[k++] = modes[i].freq;
  }
  CHECK(!e.code, "full model: %s", e.msg);
  coning_store_free(store);
}

static void test_attachment(void)
{
  const double c = 1623.19, d = 2.917;
  double a[3], b[3];
  full_eig(0.0, 7.3, c, a);
  full_eig(d, 7.3 - d, c, b);
  for (int k = 0; k < 3; k++)
    CHECK_REL(b[k], a[k], 1e-9);
}

/* Determinant of an m x m matrix (m <= 5) by Gaussian elimination with
 * partial pivoting (the test's own, independent of GSL and LAPACK). */
static double det(int m, double a[5][5])
{
  double d = 1;
  for (int c = 0; c < m; c++) {
    int piv = c;
    for (int r = c + 1; r < m; r++)
      if (fabs(a[r][c]) > fabs(a[piv][c])) piv = r;
    if (a[piv][c] == 0) return 0;
    if (piv != c) {
      for (int k = 0; k < m; k++) {
        double t = a[c][k];
        a[c][k] = a[piv][k];
        a[piv][k] = t;
      }
      d = -d;
    }
    d *= a[c][c];
    for (int r = c + 1; r < m; r++) {
      const double f = a[r][c] / a[c][c];
      for (int k = c; k < m; k++)
        a[r][k] -= f * a[c][k];
    }
  }
  return d;
}

/* Smallest leading Hurwitz minor (normalised by its sign pattern: > 0 for
 * every minor iff the polynomial is Hurwitz) of the rigid despin loop
 * J s^3 D(s) + K_c N(s), coefficients a[0..5] ascending. */
static double hurwitz_min(const double a[6])
{
  /* Hurwitz matrix H_ik = a_{n - 2k + i} with n = 5 (1-based i, k) */
  double h[5][5], best = INFINITY;
  for (int i = 0; i < 5; i++)
    for (int k = 0; k < 5; k++) {
      const int idx = 5 - (2 * (k + 1) - (i + 1));
      h[i][k] = idx >= 0 && idx <= 5 ? a[idx] : 0;
    }
  for (int m = 1; m <= 5; m++) {
    double t[5][5];
    memcpy(t, h, sizeof t);
    best = fmin(best, det(m, t));
  }
  return best;
}

static void loop_coeffs(double J, double Kc, double wz, int sgn, double a[6])
{
  const double wp = 2.5, dp = 0.35, dz = 1.06;
  a[0] = sgn * Kc, a[1] = sgn * 2 * Kc * dz / wz, a[2] = sgn * Kc / (wz * wz);
  a[3] = J, a[4] = 2 * J * dp / wp, a[5] = J / (wp * wp);
}

/* Sign of Eqs. (12)-(13) against Eq. (10) (002): the rigid theta3 loop
 * (I33 - g) theta3'' = -tau with Table 1's third-order network. */
static void test_despin_sign(void)
{
  coning_err e = {0};
  const double sf2 = CONING_SLUG_FT2, J = 400 * sf2, Kc = 1.5 * sf2;
  double re[5], im[5], a[6];
  /* Eq. (10): tau = K_T theta3 + C_T theta3' gives J s^2 + C_T s + K_T,
   * stable for positive gains: positive tau on the rotor is negative
   * feedback on B. The same sign for Eq. (12) is eps = theta3 - theta_c. */
  CHECK_OK(
      coning_flex_despin_roots(J, Kc, 2.5, 0.35, 0.14, 1.06, 1, re, im, &e),
      &e);
  CHECK(re[0] < 0, "consistent sign: largest real part %g", re[0]);
  loop_coeffs(J, Kc, 0.14, 1, a);
  CHECK(hurwitz_min(a) > 0, "Hurwitz minors positive (second method)");
  /* Eq. (13) as printed: one sign change in the coefficients, so by
   * Descartes exactly one positive real root, for every gain */
  CHECK_OK(
      coning_flex_despin_roots(J, Kc, 2.5, 0.35, 0.14, 1.06, -1, re, im, &e),
      &e);
  int npos = 0;
  for (int k = 0; k < 5; k++)
    npos += re[k] > 0;
  CHECK(npos == 1 && fabs(im[0]) < 1e-12,
        "printed: %d roots in the right "
        "half plane, first %g%+gi",
        npos, re[0], im[0]);
  loop_coeffs(J, Kc, 0.14, -1, a);
  double r = 0, x = re[0];
  for (int k = 5; k >= 0; k--)
    r = r * x + a[k];
  /* residual against the polynomial's scale at x (terms ~ K_c ~ 2) */
  CHECK_ABS(r, 0.0, 1e-12 * Kc / (0.14 * 0.14));
  /* the gain does not rescue it (Descartes holds for any K_c > 0) */
  for (double g = 1e-3; g < 1e3; g *= 10) {
    CHECK_OK(coning_flex_despin_roots(J, Kc * g, 2.5, 0.35, 0.14, 1.06, -1, re,
                                      im, &e),
             &e);
    CHECK(re[0] > 0, "printed sign, gain x %g: max Re %g", g, re[0]);
  }
  /* lead limit: the Hurwitz minors change sign there (second method);
   * 1e-6 relative either side is far outside the bisection's 1e-15 */
  double wl = NAN;
  CHECK_OK(coning_flex_despin_lead_limit(J, Kc, 2.5, 0.35, 1.06, 0.14, 10.0,
                                         &wl, &e),
           &e);
  loop_coeffs(J, Kc, wl * (1 - 1e-6), 1, a);
  const double h_lo = hurwitz_min(a);
  loop_coeffs(J, Kc, wl * (1 + 1e-6), 1, a);
  const double h_hi = hurwitz_min(a);
  CHECK(h_lo > 0 && h_hi < 0, "Hurwitz at the limit: %g, %g", h_lo, h_hi);
  /* paper: "about 0.15 of coning frequency"; printed to two digits */
  CHECK_ABS(wl / (G * OM / I), 0.15, 0.005);
  /* bad input and a bracket that does not bracket */
  CHECK(coning_flex_despin_roots(-J, Kc, 2.5, 0.35, 0.14, 1.06, 1, re, im,
                                 &e) == CONING_EINPUT,
        "negative J");
  CHECK(coning_flex_despin_lead_limit(J, Kc, 2.5, 0.35, 1.06, 0.3, 10.0, &wl,
                                      &e) == CONING_ENUMERIC &&
            strstr(e.msg, "do not bracket"),
        "bracket: %s", e.msg);
}

int main(void)
{
  coning_init();
  test_cubic();
  test_table2();
  test_model();
  test_analysis();
  test_attachment();
  test_despin_sign();
  return check_report("flex_simplified");
}
