/* projectile_linear_test.c -- the model projectile_linear (src/models/
 * projectile_linear.c, projectile.c) through decks: the integrated
 * equation against the closed-form epicycle of the exact roots (references
 * R1: global error ~ rtol), its Jacobian against differences of its
 * right-hand side, seed 003's missile_linear as the case C_D = g = 0 (R10),
 * the published M107 table converted on input against the hand-converted
 * one (R16), the moment-reference transfer, and every input refused. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "check.h"
#include "coning/missile.h"
#include "coning/projectile.h"
#include "util.h"

#define EX CONING_SOURCE_DIR "/examples/projectile/"

static const char *m107 = "model: projectile_linear\n"
                          "parameters:\n"
                          "  m: 43.0\n  d: 0.155\n  I_x: 0.144\n  I_y: 1.216\n"
                          "  V: 684\n  twist: 20\n"
                          "  aero: " EX "m107_aero.csv\n"
                          "  rate_convention: qd/V\n  mach_hold_above: 2.05\n";

static int open_deck(tcase *t, const char *head, const char *extra)
{
  char text[8192];
  snprintf(text, sizeof text, "%s%s", head, extra);
  return tcase_open(t, text);
}

typedef struct {
  const coning_projectile_params *p;
  double emax, ymax;
} cmp;

static int sample(double t, const double y[], size_t dim, void *vc)
{
  cmp *c = vc;
  double out[7];
  (void)dim;
  coning_model_projectile_linear.output(t, y, c->p, NULL, out);
  c->emax = fmax(c->emax, out[5]);
  c->ymax = fmax(c->ymax, out[2]);
  return 0;
}

/* R1: 20 000 calibres (108 fast cycles) of the M107 at the muzzle, from
 * xi' = -2.7e-4 i per calibre (a pitch rate of 2.7e-4 V/d), with and
 * without gravity */
static void test_epicycle(void)
{
  for (int grav = 0; grav < 2; grav++) {
    tcase t;
    char extra[256];
    snprintf(extra, sizeof extra,
             "  g: %s\n  theta: 0.7\ninitial:\n  pitch_rate: %.17g\n",
             grav ? "9.80665" : "0", 2.7e-4 * 684.0 / 0.155);
    CHECK(open_deck(&t, m107, extra) == 0, "deck: %s", t.err.msg);
    const coning_projectile_params *p = t.c.p;
    CHECK_REL(p->dxi0_im, -2.7e-4 - p->gr.G, 1e-14);
    for (int k = 0; k < 3; k++) {
      const double rtol = pow(10.0, -8 - 2 * k);
      coning_integ_opts o;
      coning_integ_opts_default(&o);
      o.rtol = rtol, o.atol = rtol * 1e-4, o.dt_out = 2e-4;
      o.t_end = 20000.0 / p->vd;
      coning_integ *w =
          coning_integ_alloc(&coning_model_projectile_linear, p, &o, &t.err);
      double y0[CONING_PL_NSTATE];
      coning_model_projectile_linear.init(p, y0, &t.err);
      cmp c = {p, 0, 0};
      coning_integ_stats st;
      CHECK_OK(coning_integ_run(w, y0, sample, &c, NULL, &st, &t.err), &t.err);
      coning_integ_free(w);
      /* bar 100 rtol: the global error of an adaptive method grows with
       * the cycles (measured in python DOP853 ~3 rtol; rk8pd here the
       * same order) */
      CHECK(c.emax < 100 * rtol * c.ymax,
            "g %d rtol %.0e: max |xi - xi_closed| / max |xi| = %.3g", grav,
            rtol, c.emax / c.ymax);
      CHECK(c.emax > 0.01 * rtol * c.ymax, "error not identically zero");
    }
    tcase_close(&t);
  }
}

static void test_jacobian(void)
{
  tcase t;
  CHECK(open_deck(&t, m107, "  theta: 0.3\n") == 0, "deck: %s", t.err.msg);
  const coning_model *m = &coning_model_projectile_linear;
  const double y[4] = {0.0123, -0.0071, 1.37, 0.61};
  double J[16], dfdt[4], f0[4], f1[4], yp[4];
  m->jac(0.0, y, J, dfdt, t.c.p, NULL);
  m->rhs(0.0, y, f0, t.c.p, NULL);
  /* the right-hand side is linear: a difference with any step is exact to
   * rounding (bar 1e-8 of the entry scale) */
  for (int j = 0; j < 4; j++) {
    memcpy(yp, y, sizeof yp);
    const double h = 1e-3 * (fabs(y[j]) + 1e-3);
    yp[j] += h;
    m->rhs(0.0, yp, f1, t.c.p, NULL);
    for (int i = 0; i < 4; i++) {
      const double fd = (f1[i] - f0[i]) / h;
      CHECK(fabs(fd - J[i * 4 + j]) <= 1e-8 * (fabs(J[i * 4 + j]) + 1.0),
            "J[%d][%d] = %g, difference %g", i, j, J[i * 4 + j], fd);
    }
  }
  tcase_close(&t);
}

/* R10: the seed decks as projectile decks give missile_linear's roots */
static void test_seed(void)
{
  static const char *seed =
      "model: projectile_linear\n"
      "parameters:\n"
      "  m: 43\n  I_y: 1.73\n  I_x: 0.144\n  V: 560\n  p: 1135.03\n"
      "  rho: 1.225\n  d: 0.155\n  C_Ma: 3.9\n  C_La: 2.3\n  C_Mq: -9.0\n"
      "  C_Mad: -3.0\n  C_Mpa: 1.0\n  C_D0: 0\n  rate_convention: qd/2V\n"
      "  g: 0\n";
  tcase t;
  CHECK(tcase_open(&t, seed) == 0, "seed deck: %s", t.err.msg);
  const coning_projectile_params *p = t.c.p;
  coning_missile_params sp;
  const coning_model *ml = &coning_model_missile_linear;
  memset(&sp, 0, sizeof sp);
  coning_params_defaults(ml->params, ml->nparams, &sp);
  sp.m = 43, sp.I = 1.73, sp.I_x = 0.144, sp.u = 560, sp.p = 1135.03;
  sp.rho = 1.225, sp.d = 0.155, sp.C_malpha = 3.9, sp.C_Lalpha = 2.3;
  sp.C_mq = -9, sp.C_madot = -3, sp.C_npa = 1;
  coning_err err;
  CHECK_OK(coning_missile_derive(&sp, &err), &err);
  /* bar 1e-13: a handful of roundings (measured 4e-16) */
  CHECK_REL(p->lamF_s, sp.s_re[0], 1e-13);
  CHECK_REL(p->lamS_s, sp.s_re[1], 1e-13);
  CHECK_REL(p->omF_s, sp.s_im[0], 1e-13);
  CHECK_REL(p->omS_s, sp.s_im[1], 1e-13);
  CHECK_REL(p->mF_phi * p->vd, sp.psi_p, 1e-13);
  CHECK_REL(-p->mF_lam * p->vd, sp.lambda_p, 1e-13);
  CHECK_REL(p->Sg, sp.Sg, 1e-13);
  CHECK(p->aero.split_damping && p->gr.E != 0.0 && p->gr.CD_s == 0.0,
        "E kept, no drag");
  tcase_close(&t);
}

/* R16: the table as published, converted on input, equals the converted
 * file; and moving the moment reference moves C_Ma by dx C_Na */
static void test_conversion(void)
{
  tcase a, b;
  CHECK(open_deck(&a, m107, "") == 0, "converted: %s", a.err.msg);
  char khal[4096];
  snprintf(khal, sizeof khal,
           "model: projectile_linear\n"
           "parameters:\n"
           "  m: 43.0\n  d: 0.155\n  I_x: 0.144\n  I_y: 1.216\n"
           "  V: 684\n  twist: 20\n"
           "  aero: %sm107_aero_khalil2009.csv\n"
           "  aero_columns: \"C_Mq_Mad=Cmq, C_Mpa=Cnpa_0, C_Npa=-CYpa\"\n"
           "  rate_convention: qd/2V\n  mach_hold_above: 2.05\n",
           EX);
  CHECK(tcase_open(&b, khal) == 0, "published: %s", b.err.msg);
  const coning_projectile_params *p = a.c.p, *q = b.c.p;
  /* bar 1e-14: C_La = C_Na - C_X0 rounds differently from the printed
   * 2.453 at most by an ulp; halving is exact */
  CHECK_REL(q->gr.P, p->gr.P, 1e-14);
  CHECK_REL(q->gr.M, p->gr.M, 1e-14);
  CHECK_REL(q->gr.H, p->gr.H, 1e-14);
  CHECK_REL(q->gr.T, p->gr.T, 1e-14);
  CHECK_REL(q->lamF_s, p->lamF_s, 1e-13);
  CHECK_REL(q->Sd, p->Sd, 1e-13);
  CHECK(q->rate_factor == 0.5 && p->rate_factor == 1.0, "rate factors");
  tcase_close(&b);
  /* CG 0.459 m from the nose; the table referred to 0.412 m (0.3 cal
   * ahead): C_Ma grows by 0.3 C_Na, C_Na = C_La + C_D0 at the held row */
  CHECK(open_deck(&b, m107, "  x_cg: 0.459\n  x_ref: 0.4125\n") == 0,
        "transfer: %s", b.err.msg);
  q = b.c.p;
  const double dx = (0.459 - 0.4125) / 0.155;
  CHECK_REL(q->c[CONING_AERO_CMA], 3.013 + dx * (2.453 + 0.294), 1e-14);
  CHECK_REL(q->c[CONING_AERO_CMPA], 0.194 + dx * -0.3835, 1e-13);
  CHECK(q->Sg < p->Sg, "a CG further aft is more overturning");
  tcase_close(&b);
  tcase_close(&a);
}

static void test_errors(void)
{
  static const struct {
    const char *extra, *want;
  } bad[] = {
      {"  C_D0: 0.3\n", "parameters.C_D0: also column \"CD0\""},
      {"  p: 1386\n", "parameters.p: more than one input for the spin"},
      {"  C_Mpa: 0.2\n", "parameters.C_Mpa: also column \"CMpa\""},
      {"  aero_columns: \"C_Foo=CD0\"\n",
       "parameters.aero_columns: \"C_Foo\" is not a coefficient name"},
      {"  aero_columns: \"C_D0=CX\"\n", "has no column \"CX\""},
      {"  x_ref: 0.4\n", "parameters.x_ref: the table's moment reference "
                         "needs the vehicle's CG x_cg too"},
      {"  altitude: 40000\n",
       "parameters.altitude: the atmosphere (ISA, -5..32 km geopotential) "
       "covers altitudes"},
  };
  for (size_t i = 0; i < sizeof bad / sizeof *bad; i++) {
    tcase t;
    int rc = open_deck(&t, m107, bad[i].extra);
    CHECK(rc != 0 && t.err.code == CONING_EINPUT &&
              strstr(t.err.msg, bad[i].want),
          "bad %zu: \"%s\" (want \"%s\")", i, t.err.msg, bad[i].want);
    tcase_close(&t);
  }
  /* decks without the table: each refusal of derive() names its key */
  static const char *base =
      "model: projectile_linear\n"
      "parameters:\n"
      "  m: 43.0\n  d: 0.155\n  I_x: 0.144\n  I_y: 1.216\n  V: 684\n"
      "  C_La: 2.453\n  C_Ma: 3.013\n  C_Mq_Mad: -7.65\n";
  static const struct {
    const char *extra, *want, *key;
  } bad2[] = {
      {"  twist: 20\n  C_D0: 0.294\n  C_Mpa: 0.194\n",
       "parameters.rate_convention: missing: the rate coefficients",
       "parameters.rate_convention"},
      {"  twist: 0\n  C_D0: 0.294\n  C_Mpa: 0.194\n  rate_convention: qd/V\n",
       "parameters.twist: expected a non-zero number of calibres per turn",
       "parameters.twist"},
      {"  C_D0: 0.294\n  C_Mpa: 0.194\n  rate_convention: qd/V\n",
       "parameters.p: missing: the spin", "parameters.p"},
      {"  twist: 20\n  C_D0: -0.1\n  C_Mpa: 0.194\n  rate_convention: qd/V\n",
       "parameters.C_D0: expected a drag or axial-force coefficient >= 0, got "
       "-0.1",
       "parameters.C_D0"},
      {"  twist: 20\n  C_D0: 0.294\n  rate_convention: qd/V\n",
       "parameters.C_Mpa: missing: expected the Magnus moment",
       "parameters.C_Mpa"},
      {"  twist: 20\n  C_D0: 0.294\n  C_Mpa: 0.194\n  rate_convention: v\n",
       "parameters.rate_convention: expected qd/V (McCoy, BRL) or qd/2V",
       "parameters.rate_convention"},
      {"  twist: 20\n  C_D0: 0.294\n  C_Mpa: 0.194\n  rate_convention: qd/V\n"
       "  mach: [1.0, 0.9]\n",
       "parameters.mach[1]: Mach 0.9 after 1: the Mach column must be strictly "
       "increasing",
       "parameters.mach[1]"},
      {"  twist: 20\n  C_D0: [0.3, 0.31, 0.32]\n  C_Mpa: 0.194\n"
       "  rate_convention: qd/V\n  mach: [1.0, 1.5]\n",
       "parameters.C_D0: 3 values, expected 1 (a constant) or 2",
       "parameters.C_D0"},
      {"  twist: 20\n  C_D0: [0.3, 0.31]\n  C_Mpa: 0.194\n"
       "  rate_convention: qd/V\n  mach: [1.0, 1.5]\n",
       "parameters.mach: the aerodynamic table (parameters.mach) covers Mach "
       "1..1.5; the flight condition is at Mach 2.01",
       "parameters.mach"},
      {"  twist: 20\n  C_D0: 0.294\n  C_Mpa: 0.194\n  rate_convention: qd/V\n"
       "  mach_hold_above: 2.5\n",
       "parameters.mach_hold_above: a hold extends a Mach table",
       "parameters.mach_hold_above"},
  };
  for (size_t i = 0; i < sizeof bad2 / sizeof *bad2; i++) {
    tcase t;
    int rc = open_deck(&t, base, bad2[i].extra);
    CHECK(rc != 0 && t.err.code == CONING_EINPUT &&
              strstr(t.err.msg, bad2[i].want) &&
              (!bad2[i].key[0] || !strcmp(t.err.key, bad2[i].key)),
          "bad2 %zu: \"%s\" key \"%s\" (want \"%s\")", i, t.err.msg, t.err.key,
          bad2[i].want);
    CHECK(!bad2[i].key[0] || !strncmp(t.err.msg, "test.yaml:", 10),
          "bad2 %zu: the deck position first: %s", i, t.err.msg);
    tcase_close(&t);
  }
  /* I_x > 2 I_y: the triangle inequality of a rigid axisymmetric body */
  tcase t;
  static const char *tri = "model: projectile_linear\n"
                           "parameters:\n"
                           "  m: 43.0\n  d: 0.155\n  I_x: 2.5\n  I_y: 1.216\n"
                           "  V: 684\n  C_La: 2.453\n  C_Ma: 3.013\n"
                           "  C_Mq_Mad: -7.65\n  twist: 20\n  C_D0: 0.294\n"
                           "  C_Mpa: 0.194\n  rate_convention: qd/V\n";
  CHECK(tcase_open(&t, tri) != 0 &&
            strstr(t.err.msg, "parameters.I_x: 2.5 kg m^2 exceeds 2 I_y = "
                              "2.432 kg m^2"),
        "triangle: %s", t.err.msg);
  tcase_close(&t);
}

int main(void)
{
  gsl_set_error_handler_off();
  test_epicycle();
  test_jacobian();
  test_seed();
  test_conversion();
  test_errors();
  return check_report("projectile_linear_test");
}
