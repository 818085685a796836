/* missile_linear_test.c -- seed 003 Eqs. (32)-(48): input conversion and
 * errors, exact exponents against LAPACK eigenvalues, the paper's
 * first-order exponents (45) against the exact roots (with the order of the
 * error), the closed-form epicycle (48) against direct integration, the
 * precession-centre distance (38) and total angle of attack (40) against a
 * pure-mode simulation, and the Magnus-unstable shell. */
#include <math.h>
#include <gsl/gsl_math.h>
#include <string.h>
#include "check.h"
#include <cjson/cJSON.h>
#include "coning/analysis.h"
#include "coning/run.h"
#include "coning/integrate.h"
#include "coning/linalg.h"
#include "coning/missile.h"

/* The representative finned rocket of examples/coning/missile_finned.yaml
 * (docs/coning-missile.md: not from the paper, which gives no vehicle). */
static void finned(coning_missile_params *p)
{
  const coning_model *m = &coning_model_missile_linear;
  memset(p, 0, sizeof *p);
  coning_params_defaults(m->params, m->nparams, p);
  p->m = 100.0, p->I = 60.0, p->I_x = 0.9, p->u = 600.0;
  p->p = 2.0 * M_PI * 3.0;
  p->rho = 0.5, p->d = 0.25;
  p->x_s = 0.375, p->C_Lalpha = 10.0;
  p->C_mq = -500.0, p->C_madot = -100.0, p->C_npa = 20.0;
  p->alpha0 = 0.02, p->beta0 = -0.013, p->dalpha0 = 0.31, p->dbeta0 = 0.17;
}

/* The representative 155-mm-class spin-stabilised shell of
 * examples/coning/missile_magnus.yaml (statically unstable). */
static void shell(coning_missile_params *p)
{
  const coning_model *m = &coning_model_missile_linear;
  memset(p, 0, sizeof *p);
  coning_params_defaults(m->params, m->nparams, p);
  p->m = 43.0, p->I = 1.73, p->I_x = 0.144, p->u = 560.0;
  p->p = 2.0 * M_PI * 560.0 / (20.0 * 0.155); /* 1 turn in 20 calibres */
  p->rho = 1.225, p->d = 0.155;
  p->C_malpha = 3.9, p->C_Lalpha = 2.3;
  p->C_mq = -9.0, p->C_madot = -3.0, p->C_npa = 1.0;
  p->alpha0 = 0.01;
}

typedef struct {
  const coning_missile_params *p;
  double maxerr, maxerr_paper, scale;
  double last[7];
} cmp_ctx;

static int sample(double t, const double y[], size_t dim, void *vc)
{
  cmp_ctx *c = vc;
  (void)dim;
  coning_model_missile_linear.output(t, y, c->p, NULL, c->last);
  double b, a;
  coning_missile_epicycle(c->p, 1, t, &b, &a);
  double e = hypot(c->last[0] - a, c->last[1] - b);
  if (e > c->maxerr) c->maxerr = e;
  coning_missile_epicycle(c->p, 0, t, &b, &a);
  e = hypot(c->last[0] - a, c->last[1] - b);
  if (e > c->maxerr_paper) c->maxerr_paper = e;
  return 0;
}

static int integrate(coning_missile_params *p, double t_end, cmp_ctx *c)
{
  const coning_model *m = &coning_model_missile_linear;
  coning_err err;
  coning_integ_opts o;
  coning_integ_opts_default(&o);
  o.rtol = 1e-12, o.atol = 1e-14, o.t_end = t_end, o.dt_out = 0.01;
  coning_integ *w = coning_integ_alloc(m, p, &o, &err);
  CHECK(w != NULL, "integ_alloc: %s", err.msg);
  if (!w) return -1;
  double y0[CONING_MSL_NSTATE], y1[CONING_MSL_NSTATE];
  m->init(p, y0, &err);
  memset(c, 0, sizeof *c);
  c->p = p;
  coning_integ_stats st;
  int rc = coning_integ_run(w, y0, sample, c, y1, &st, &err);
  CHECK_OK(rc, &err);
  coning_integ_free(w);
  return rc;
}

static void test_inputs(void)
{
  coning_err err;
  coning_missile_params a, b;
  finned(&a);
  CHECK_OK(coning_missile_derive(&a, &err), &err);
  /* the same vehicle by dimensional derivatives: starred values must agree
   * to rounding (they are one product apart) */
  finned(&b);
  const double q = 0.5 * 0.5 * 600.0 * 600.0, S = 0.25 * M_PI * 0.0625;
  const double qSd2u = q * S * 0.0625 / (2.0 * 600.0);
  b.rho = b.d = NAN;
  b.C_Lalpha = b.C_mq = b.C_madot = b.C_npa = NAN;
  b.L_alpha = 10.0 * q * S, b.M_q = -500.0 * qSd2u;
  b.M_adot = -100.0 * qSd2u, b.M_pa = 20.0 * qSd2u;
  CHECK_OK(coning_missile_derive(&b, &err), &err);
  CHECK_REL(b.nu, a.nu, 1e-14);
  CHECK_REL(b.nu_m, a.nu_m, 1e-14);
  CHECK_REL(b.omega, a.omega, 1e-14);
  CHECK_REL(b.lambda_p, a.lambda_p, 1e-13);
  /* hand values: q S = 4417.86 N, omega^2 = 10 q S x_s / I */
  CHECK_REL(a.omega2, 10.0 * q * S * 0.375 / 60.0, 1e-14);
  CHECK_REL(a.CLa_s, 10.0 * q * S / (100.0 * 600.0), 1e-14);
  CHECK_REL(a.Cmq_s, 500.0 * q * S * 0.0625 / (2.0 * 60.0 * 600.0), 1e-14);
  CHECK_REL(a.ell, 60.0 / (100.0 * 0.375), 1e-14); /* Eq. (38) = 1.6 m */
  /* C_malpha instead of x_s: x_s = -C_malpha d / C_Lalpha */
  b = a;
  finned(&b);
  b.x_s = NAN, b.C_malpha = -0.375 * 10.0 / 0.25;
  CHECK_OK(coning_missile_derive(&b, &err), &err);
  CHECK_REL(b.xs, 0.375, 1e-14);

  /* error paths: both, neither, q_inf and rho, coefficient without d */
  finned(&b);
  b.L_alpha = 1000.0;
  CHECK(coning_missile_derive(&b, &err) == CONING_EINPUT &&
            strstr(err.msg, "C_Lalpha") && strstr(err.msg, "not both"),
        "both lift inputs: %s", err.msg);
  finned(&b);
  b.C_npa = NAN;
  CHECK(coning_missile_derive(&b, &err) == CONING_EINPUT &&
            strstr(err.msg, "Magnus moment: missing"),
        "no Magnus input: %s", err.msg);
  finned(&b);
  b.q_inf = 9e4;
  CHECK(coning_missile_derive(&b, &err) == CONING_EINPUT &&
            strstr(err.msg, "q_inf") && strstr(err.msg, "rho"),
        "q_inf and rho: %s", err.msg);
  finned(&b);
  b.d = NAN;
  CHECK(coning_missile_derive(&b, &err) == CONING_EINPUT &&
            strstr(err.msg, "C_Lalpha is a coefficient"),
        "no d: %s", err.msg);
  /* a rigid axisymmetric body: I_x <= 2 I (the thin disc, mu = 2, passes) */
  finned(&b);
  b.I_x = 2.0 * b.I * (1.0 + 1e-9);
  CHECK(coning_missile_derive(&b, &err) == CONING_EINPUT &&
            strstr(err.msg, "I_x") && strstr(err.msg, "exceeds 2 I"),
        "I_x > 2 I: %s", err.msg);
  finned(&b);
  b.I_x = 2.0 * b.I;
  CHECK_OK(coning_missile_derive(&b, &err), &err);
  finned(&b);
  b.M_alpha = -5000.0;
  CHECK(coning_missile_derive(&b, &err) == CONING_EINPUT &&
            strstr(err.msg, "exactly one of x_s"),
        "x_s and M_alpha: %s", err.msg);
}

static void test_eigen(const coning_missile_params *p)
{
  /* LAPACK eigenvalues of the 8 x 8 system: s_+, s_- and conjugates, and
   * four zeros (Gamma's direction and the CG line are neutral). The roots
   * are closed-form quadratic roots: agreement to 1e-10 of |s| is dgeev
   * accuracy on an O(|s|) matrix. */
  double a[64], wr[8], wi[8];
  coning_err err;
  coning_missile_matrix(p, a);
  CHECK_OK(coning_eig(8, a, wr, wi, NULL, &err), &err);
  int nzero = 0, hit[2] = {0, 0};
  for (int i = 0; i < 8; i++) {
    double mag = hypot(wr[i], wi[i]);
    if (mag < 1e-9) {
      nzero++;
      continue;
    }
    for (int j = 0; j < 2; j++)
      if (fabs(fabs(wi[i]) - fabs(p->s_im[j])) < 1e-10 * mag &&
          fabs(wr[i] - p->s_re[j]) < 1e-10 * mag)
        hit[j]++;
  }
  CHECK(nzero == 4, "zero eigenvalues: %d, want 4", nzero);
  CHECK(hit[0] == 2 && hit[1] == 2, "eig matches s+ %d, s- %d (want 2, 2)",
        hit[0], hit[1]);
}

static void test_matrix_rhs(void)
{
  /* the system is linear: rhs(y) must equal A y for any y (the matrix
   * feeds LAPACK and the Jacobian, the rhs the integrator) */
  coning_missile_params p;
  coning_err err;
  shell(&p);
  CHECK_OK(coning_missile_derive(&p, &err), &err);
  double a[64], y[8], f[8];
  for (int i = 0; i < 8; i++)
    y[i] = 0.013 * (i + 1) * (i % 2 ? -1.0 : 1.0);
  coning_missile_matrix(&p, a);
  coning_model_missile_linear.rhs(0.0, y, f, &p, NULL);
  for (int i = 0; i < 8; i++) {
    double ay = 0.0, mag = 0.0;
    for (int j = 0; j < 8; j++)
      ay += a[i * 8 + j] * y[j], mag += fabs(a[i * 8 + j] * y[j]);
    CHECK_ABS(f[i], ay, 1e-14 * (mag + 1.0));
  }
}

static void test_first_order(void)
{
  /* Eq. (45) is the first-order term of the exact real part; the real-part
   * error is third order in the damping (the second-order term is a pure
   * frequency shift), so halving every damping rate must divide it by 8. */
  coning_err err;
  double e[2];
  for (int k = 0; k < 2; k++) {
    coning_missile_params p;
    finned(&p);
    double f = k ? 0.5 : 1.0;
    p.C_Lalpha *= f, p.C_mq *= f, p.C_madot *= f, p.C_npa *= f;
    p.x_s /= f; /* keep omega fixed */
    CHECK_OK(coning_missile_derive(&p, &err), &err);
    e[k] = fabs(p.lambda_p + p.s_re[0]);
    CHECK_REL(fabs(p.lambda_m + p.s_re[1]), e[k], 1e-6); /* +- symmetric */
    if (!k) {
      /* at the deck values the first-order exponent is good to 2e-5 nu
       * (measured 2.0e-5 with numpy as well) */
      CHECK(e[0] < 1e-4 * p.nu, "Eq. 45 error %g vs nu %g", e[0], p.nu);
      /* second-order frequency shift: psi(36) - Im s = (nu^2/4 -
       * C_mq* C_La*)/(2 Omega) + O(sigma^2/Omega^3), 0.15 % here */
      double shift = (0.25 * p.nu * p.nu - p.Cmq_s * p.CLa_s) / (2.0 * p.Omega);
      CHECK_REL(p.psi_p - p.s_im[0], shift, 1e-2);
      CHECK_REL(p.s_im[1] - p.psi_m, shift, 1e-2); /* |psi-dot| shrinks */
      test_eigen(&p);
    }
  }
  CHECK(e[0] / e[1] > 7.5 && e[0] / e[1] < 8.5,
        "Eq. 45 error ratio %g for half damping, want ~8 (third order)",
        e[0] / e[1]);
}

static void test_epicycle(void)
{
  coning_missile_params p;
  coning_err err;
  cmp_ctx c;
  finned(&p);
  CHECK_OK(coning_missile_derive(&p, &err), &err);
  CHECK(p.stable, "finned rocket should be dynamically stable");
  const double T = 3.0; /* 8 precession cycles, Theta decays by e^-4.4 */
  integrate(&p, T, &c);
  const double xi0 = hypot(p.alpha0, p.beta0);
  /* exact closed form vs rk8pd at rtol 1e-12: ~1e-11 relative observed */
  CHECK(c.maxerr < 1e-9 * xi0, "epicycle vs integration: %g", c.maxerr);
  /* the paper's Eq. (48) with (36), (45): bounded by sum |K - K'| +
   * |K| |s - s'| t e^{max Re(s, s') t} over the two modes (mean value
   * theorem along the segment s' -> s) */
  double bound = 0.0;
  const double sp_re[2] = {-p.lambda_p, -p.lambda_m},
               sp_im[2] = {p.psi_p, p.psi_m};
  for (int j = 0; j < 2; j++) {
    double ds = hypot(p.s_re[j] - sp_re[j], p.s_im[j] - sp_im[j]);
    double K = hypot(p.K_re[j], p.K_im[j]);
    double dK = hypot(p.K_re[j] - p.Kp_re[j], p.K_im[j] - p.Kp_im[j]);
    double g = fmax(p.s_re[j], sp_re[j]);
    double b = 0.0;
    for (double t = 0.0; t <= T; t += 0.01)
      b = fmax(b, dK * exp(sp_re[j] * t) + K * ds * t * exp(g * t));
    bound += b;
  }
  CHECK(c.maxerr_paper <= bound, "Eq. 48 error %g above bound %g",
        c.maxerr_paper, bound);
  CHECK(c.maxerr_paper > 1e-3 * xi0,
        "Eq. 48 (first-order) should differ visibly: %g", c.maxerr_paper);
}

static void test_pure_mode(void)
{
  /* A pure + mode: Phi - Gamma_mean = xi (1 + C_La* / s) and the CG circles
   * the mean line at u C_La* |xi| / |s|^2, so theta/Theta and r/theta are
   * fixed: these check the outputs (mean path, CG line) through the
   * integration, to its 1e-12 tolerance (1e-8 allows the subtraction of
   * the mean line u Gamma_m t). */
  for (int mode = CONING_MSL_PLUS; mode <= CONING_MSL_MINUS; mode++) {
    coning_missile_params p;
    coning_err err;
    cmp_ctx c;
    finned(&p);
    p.mode = mode;
    CHECK_OK(coning_missile_derive(&p, &err), &err);
    integrate(&p, 2.0, &c);
    const int j = mode - CONING_MSL_PLUS;
    CHECK_REL(c.last[2] / c.last[3], p.Theta_theta_x[j], 1e-8);
    CHECK_REL(c.last[4] / c.last[3], p.ell_x[j], 1e-8);
    /* Eq. (38): l = L_theta/(m psi-dot^2) -> k^2/x_s when psi-dot = omega;
     * with the Eq. (36) rate the exact length agrees to O(C_La* / psi) =
     * 4.4 %, and k^2/x_s itself to (omega/psi)^2 -- 2 % here */
    double l36 = p.ell * p.omega2 / (p.s_im[j] * p.s_im[j]);
    CHECK_REL(p.ell_x[j], l36, 0.05);
    CHECK_REL(p.ell_x[j], p.ell, 0.05);
    /* Theta/theta of a mode decaying at nu_r = -Re s: (Theta/theta)^2 =
     * (nu_r^2 + psi^2)/((C - nu_r)^2 + psi^2), so Theta/theta - 1 ~
     * (2 nu_r - C) C/(2 psi^2); dropped terms are O(C^2/psi^2) = 0.2 %
     * relative, 1 % allowed */
    const double C = p.CLa_s, nr = -p.s_re[j], ps = p.s_im[j];
    CHECK_REL(p.Theta_theta_x[j] - 1.0, (2.0 * nr - C) * C / (2.0 * ps * ps),
              1e-2);
  }
}

static void test_steady_coning(void)
{
  /* Steady coning as in Fig. 5 (no damping: nu = 0, p = 0, so Re s = 0
   * exactly). The linear system gives theta^2 = Theta^2 + (v/u)^2 with
   * v/u = C_La* Theta/psi: the CG circles in the plane of the lift, i.e. of
   * xi, so the lateral-velocity angle is normal to xi, not to theta. Eq.
   * (40) prints Theta = theta (1 + (omega l/u)^2/2): the same magnitude
   * ((omega l/u) = C_La* / omega, psi = omega here) with theta and Theta
   * exchanged. Checked through the integration to 1e-8. */
  coning_missile_params p;
  coning_err err;
  cmp_ctx c;
  finned(&p);
  p.p = 0.0, p.C_npa = 0.0, p.mode = CONING_MSL_PLUS;
  const double q = 0.5 * 0.5 * 600.0 * 600.0, S = 0.25 * M_PI * 0.0625;
  const double kd = q * S * 0.0625 / (2.0 * 60.0 * 600.0);
  const double CLs = 10.0 * q * S / (100.0 * 600.0);
  p.C_mq = (CLs + 100.0 * kd) / kd; /* C_mq* = -(C_La* + C_ma.*) */
  CHECK_OK(coning_missile_derive(&p, &err), &err);
  CHECK_ABS(p.nu, 0.0, 1e-14);
  CHECK_ABS(p.s_re[0], 0.0, 1e-12);
  integrate(&p, 2.0, &c);
  const double th = c.last[3], Th = c.last[2];
  const double vu = p.CLa_s * Th / p.s_im[0];
  CHECK_REL(th * th, Th * Th + vu * vu, 1e-8);
  CHECK_REL(th / Th - 1.0, p.Theta_theta_40 - 1.0, 2e-2); /* exchanged */
}

static void test_magnus(void)
{
  coning_missile_params p;
  coning_err err;
  shell(&p);
  CHECK_OK(coning_missile_derive(&p, &err), &err);
  /* statically unstable, gyroscopically stable: S_g = 1.76 */
  CHECK(p.omega2 < 0.0 && p.Sg > 1.0, "shell: omega2 %g Sg %g", p.omega2, p.Sg);
  /* Magnus instability: |sigma/Omega| exceeds nu, the + (fast) mode
   * exponent of Eq. (45) is negative (grows), the exact root agrees to the
   * third-order error (< 1e-3 here: nu/Omega = 0.011) */
  CHECK(fabs(p.sigma / p.Omega) > p.nu, "sigma/Omega %g nu %g",
        p.sigma / p.Omega, p.nu);
  CHECK(p.lambda_p < 0.0 && p.lambda_m > 0.0, "lambda %g %g", p.lambda_p,
        p.lambda_m);
  CHECK(!p.stable, "shell with C_npa = 1 must be dynamically unstable");
  CHECK_ABS(-p.s_re[0], p.lambda_p, 1e-3);
  CHECK_ABS(-p.s_re[1], p.lambda_m, 1e-3);
  test_eigen(&p);
  /* without Magnus the shell is stable */
  shell(&p);
  p.C_npa = 0.0;
  CHECK_OK(coning_missile_derive(&p, &err), &err);
  CHECK(p.stable && p.lambda_p > 0.0, "shell, no Magnus: %g", p.lambda_p);
  /* below the gyroscopic limit (S_g < 1) Omega is imaginary: Eq. (45)
   * undefined, reported as NAN */
  shell(&p);
  p.p *= 0.5;
  CHECK_OK(coning_missile_derive(&p, &err), &err);
  CHECK(p.Sg < 1.0 && isnan(p.Omega) && isnan(p.lambda_p) && !p.stable,
        "gyroscopically unstable: Sg %g Omega %g", p.Sg, p.Omega);
}

static double result(coning_summary *s, const char *name)
{
  cJSON *r = cJSON_GetObjectItem(coning_summary_results(s), name);
  cJSON *v = r ? cJSON_GetObjectItem(r, "value") : NULL;
  return v && cJSON_IsNumber(v) ? v->valuedouble : NAN;
}

/* Run missile_stability on deck text with no output directory. */
static coning_summary *analyse(const char *text)
{
  coning_err err;
  coning_units *u = coning_units_alloc(&err);
  coning_deck *d = NULL;
  coning_summary *s = NULL;
  CHECK(u != NULL, "units: %s", err.msg);
  CHECK_OK(coning_deck_parse(&d, "mem.yaml", text, strlen(text), &err), &err);
  coning_case c;
  if (d && !coning_case_setup(&c, d, u, &err)) {
    s = coning_summary_alloc();
    coning_job job;
    memset(&job, 0, sizeof job);
    job.c = &c, job.summary = s;
    CHECK_OK(coning_job_run(&job, &err), &err);
    coning_case_release(&c);
  } else {
    CHECK(0, "case setup: %s", err.msg);
  }
  coning_deck_free(d);
  coning_units_free(u);
  return s;
}

static void test_analysis(void)
{
  static const char shell_deck[] =
      "model: missile_linear\nparameters:\n  m: 43\n  I: 1.73\n"
      "  I_x: 0.144\n  u: 560\n  p: 1135.0270232324413\n  rho: 1.225\n"
      "  d: 0.155\n  C_malpha: 3.9\n  C_Lalpha: 2.3\n  C_mq: -9\n"
      "  C_madot: -3\n  C_npa: 1.0\ninitial:\n  alpha: \"0.5 deg\"\n"
      "analysis: missile_stability\nrun:\n  t_end: 2\n  dt_out: 0.001\n";
  coning_summary *s = analyse(shell_deck);
  if (!s) return;
  CHECK(result(s, "dynamically_stable") == 0.0, "shell verdict");
  /* the integrated epicycle matches the exact closed form (1e-9 deg) */
  CHECK(result(s, "epicycle_error_exact") < 1e-7, "shell epicycle %g deg",
        result(s, "epicycle_error_exact"));
  /* LAPACK's largest growth rate is the + mode root */
  coning_missile_params p;
  coning_err err;
  shell(&p);
  CHECK_OK(coning_missile_derive(&p, &err), &err);
  CHECK_REL(result(s, "eig_growth_max"), p.s_re[0], 1e-9);
  /* the neutral Magnus coefficient makes Eq. (45)'s lambda_+ vanish */
  double cn = result(s, "C_npa_neutral_plus");
  CHECK(cn > 0.0 && cn < 1.0, "neutral C_npa %g", cn);
  p.C_npa = cn;
  CHECK_OK(coning_missile_derive(&p, &err), &err);
  CHECK_ABS(p.lambda_p, 0.0, 1e-12);
  coning_summary_free(s);

  /* the finned rocket: the roll rate where Eq. (45) turns unstable */
  static const char fin_deck[] =
      "model: missile_linear\nparameters:\n  m: 100\n  I: 60\n  I_x: 0.9\n"
      "  u: 600\n  p: 18.8496\n  rho: 0.5\n  d: 0.25\n  x_s: 0.375\n"
      "  C_Lalpha: 10\n  C_mq: -500\n  C_madot: -100\n  C_npa: 20\n"
      "initial:\n  alpha: 0.02\nanalysis: missile_stability\n"
      "run:\n  simulate: false\n";
  s = analyse(fin_deck);
  if (!s) return;
  CHECK(result(s, "dynamically_stable") == 1.0, "finned verdict");
  double pu = result(s, "p_unstable_eq45");
  finned(&p);
  p.p = pu;
  CHECK_OK(coning_missile_derive(&p, &err), &err);
  CHECK_ABS(fmin(p.lambda_p, p.lambda_m), 0.0, 1e-10);
  /* the exact threshold differs by the third-order error (0.3 %) */
  CHECK_REL(result(s, "p_unstable_exact"), pu, 1e-2);
  coning_summary_free(s);
}

int main(void)
{
  coning_init();
  test_inputs();
  test_matrix_rhs();
  test_first_order();
  test_epicycle();
  test_pure_mode();
  test_steady_coning();
  test_magnus();
  test_analysis();
  return check_report("missile_linear");
}
