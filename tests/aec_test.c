/* tests/aec_test.c -- the AE-C bearing-interface model (seed 000). */
#include <math.h>
#include <gsl/gsl_poly.h>
#include "check.h"
#include "util.h"
#include "coning/aec.h"
#include "coning/gyrostat.h"
#include "coning/linalg.h"
#include "coning/rate.h"
#include "models/aec/aec_impl.h"

static const char *table1 =
    "model: aec_bearing\n"
    "parameters:\n"
    "  m: 751.97 kg\n  m_rotor: 13.32 kg\n  b: 44.2 cm\n  b_rotor: 9.6 cm\n"
    "  I11: 117.12 kg m^2\n  I22: 118.88 kg m^2\n  I33: 136.63 kg m^2\n"
    "  A: 1.80 kg m^2\n  C: 3.59 kg m^2\n  beta: 1.75 kg m^2\n"
    "  gamma: 0.32 N m s/rad\n  sigma0: 37.70 rad/s\n";

static char deck[4096];
static const char *with(const char *extra)
{
  snprintf(deck, sizeof deck, "%s%s", table1, extra);
  return deck;
}

/* The parameter and derived tables are fixed-size arrays: every entry set. */
static void test_tables(void)
{
  for (size_t i = 0; i < CONING_AEC_NPARAMS; i++)
    CHECK(coning_aec_param_table[i].key && coning_aec_param_table[i].doc,
          "param entry %zu empty", i);
  for (size_t i = 0; i < CONING_AEC_NDERIVED; i++)
    CHECK(coning_aec_derived_table[i].name, "derived entry %zu empty", i);
}

/* Derived Table 1 quantities against hand values from the definitions in
 * aec.h; the rigid decay eigenvalue against the roots of the characteristic
 * cubic of the same 3x3 system (second method, GSL poly). */
static void test_derived(void)
{
  coning_aec_params p;
  coning_err err;
  CHECK_OK(coning_aec_table1(&p, &err), &err);
  const double mu = 751.97 * 13.32 / (751.97 + 13.32);
  CHECK_REL(p.mu, mu, 1e-14);
  CHECK_REL(p.A_bar, 1.80 + mu * 0.096 * 0.538, 1e-14);
  CHECK_REL(p.Ip11, 117.12 - 1.80 - mu * 0.538 * 0.538, 1e-14);
  CHECK_REL(p.It22, 118.88 - 1.80 - mu * 0.538 * 0.538 + mu * 0.442 * 0.538,
            1e-14);
  CHECK_REL(p.lambda1, 3.59 * 37.70 / 117.12, 1e-14);
  CHECK_REL(p.s2, mu * 0.442 * 0.096 / p.It22, 1e-14);
  /* det(s M - K) for M y' = K y, y = (u1, u2, omega):
   *   M = [1 0 0; 0 1 bb; 0 beta beta], K = [0 -l1 0; l2 0 0; 0 0 -g]
   * expands to beta (1 - bb) s^3 + g s^2 + beta l1 l2 s + g l1 l2 = 0. */
  const double bb = p.beta_bar, l1 = p.lambda1, l2 = p.lambda2, g = 0.32;
  double a[4] = {g * l1 * l2, 1.75 * l1 * l2, g, 1.75 * (1 - bb)}, z[6];
  gsl_poly_complex_workspace *w = gsl_poly_complex_workspace_alloc(4);
  gsl_poly_complex_solve(a, 4, w, z);
  gsl_poly_complex_workspace_free(w);
  double dr = NAN;
  for (int i = 0; i < 3; i++)
    if (z[2 * i + 1] > 0) dr = z[2 * i];
  CHECK_REL(p.delta_r, dr, 1e-9);
  /* The paper: "a 12 min coning decay time constant for the rigid
   * spacecraft". With Table 1 read as I-bar we get 12.51 min; the reading
   * as platform inertias gives 13.13 min (docs/aec.md). 5 % covers the
   * paper's rounding to whole minutes. */
  CHECK_REL(p.tau_r / 60.0, 12.0, 0.05);
  CHECK_REL(p.tau_r / 60.0, 12.507, 1e-3);
  CHECK_REL(p.lambda_rigid, 3.59 * 37.7 / sqrt(117.12 * 118.88), 1e-14);
}

/* Rigid spacecraft with damper: the decay rate from simulation (cycle-mean
 * cone angle, least squares over 60 min) agrees with the eigenvalue to 1 %
 * (the bar; measured agreement ~1e-4 when written). */
static void test_rigid_decay(void)
{
  tcase t;
  CHECK(tcase_open(&t, with("  rigid: true\ninitial: {cone: 0.5 deg}\n")) == 0,
        "deck: %s", t.err.msg);
  const coning_aec_params *p = t.c.p;
  coning_integ_opts o;
  coning_integ_opts_default(&o);
  o.t_end = 3600, o.dt_out = 0.05;
  tseries s;
  CHECK_OK(tcase_integrate(&t, &o, &s, NULL, NULL), &t.err);
  coning_rate *r = coning_rate_alloc();
  size_t cc = tcol(t.c.model, "cone"), ch = tcol(t.c.model, "H1");
  for (size_t i = 0; i < s.n; i++)
    coning_rate_add(r, s.v[i * s.w], s.v[i * s.w + cc], s.v[i * s.w + ch]);
  double rate;
  CHECK(coning_rate_fit(r, 0, coning_rate_ncycles(r), &rate, NULL) == 0,
        "rate fit");
  CHECK_REL(rate, p->delta_r, 0.01);
  CHECK_REL(rate, p->delta_r, 1e-3);
  double f;
  coning_err err;
  coning_aec_rigid_eig(p, NULL, &f, &err);
  CHECK_REL(2 * M_PI / coning_rate_period(r), f, 1e-4);
  coning_rate_free(r);
  free(s.v);
  tcase_close(&t);
}

/* c = rho = 0, no damper: a conservative gyroscopic system whose energy
 * (aec_bearing.c header) is invariant; 1e-9 relative over 10 min with
 * rtol 1e-11 (measured ~1e-11). Also for the fifth-order and table forms. */
static void test_energy(void)
{
  static const char *forms[] = {
      "  damper: false\ninitial: {cone: 0.4 deg, phi1: 2e-4}\n",
      "  damper: false\n  stiffness: quintic\n  k1: 300\n  k3: 5e9\n  k5: "
      "2e16\ninitial: {cone: 0.4 deg}\n",
      "  damper: false\n  stiffness: table\n  table_phi: [0, 0.2 mrad, 0.4 "
      "mrad, 0.6 mrad, 1 mrad]\n  table_M: [0, 0.1, 0.65, 2.3, 10.4]\n"
      "initial: {cone: 0.4 deg}\n",
  };
  for (size_t k = 0; k < 3; k++) {
    tcase t;
    CHECK(tcase_open(&t, with(forms[k])) == 0, "deck %zu: %s", k, t.err.msg);
    coning_integ_opts o;
    coning_integ_opts_default(&o);
    o.rtol = 1e-11, o.atol = 1e-15, o.t_end = 600, o.dt_out = 1.0;
    tseries s;
    CHECK_OK(tcase_integrate(&t, &o, &s, NULL, NULL), &t.err);
    size_t ce = tcol(t.c.model, "energy");
    double e0 = s.v[ce], de = 0;
    for (size_t i = 0; i < s.n; i++)
      de = fmax(de, fabs(s.v[i * s.w + ce] - e0));
    CHECK(de < 1e-9 * e0, "form %zu: energy drift %.3g of %.3g", k, de, e0);
    free(s.v);
    tcase_close(&t);
  }
}

/* Very stiff linear interface: the coning (nutation) frequency tends to the
 * rigid gyrostat's, C sigma0/sqrt(I-bar_11 I-bar_22); the gyrostat model
 * (Model 1) with the same system inertias, despun platform (w3 = 0), gives
 * the same frequency by simulation. Interface mode at ~2300 rad/s against
 * a 1.15 rad/s nutation: the stiffness correction is ~(1.15/2300)^2. */
static void test_stiff_limit(void)
{
  tcase t;
  CHECK(tcase_open(&t, with("  damper: false\n  stiffness: linear\n  k1: 1e7\n"
                            "initial: {cone: 0.01 deg}\n")) == 0,
        "deck: %s", t.err.msg);
  const coning_aec_params *p = t.c.p;
  coning_integ_opts o;
  coning_integ_opts_default(&o);
  o.rtol = 1e-11, o.atol = 1e-16, o.t_end = 120, o.dt_out = 0.005;
  tseries s;
  CHECK_OK(tcase_integrate(&t, &o, &s, NULL, NULL), &t.err);
  double f_aec = 2 * M_PI / tperiod(&s, tcol(t.c.model, "H1"), NULL);
  free(s.v);

  char g[1024];
  snprintf(g, sizeof g,
           "model: gyrostat\nparameters:\n  J11: %.17g\n  J22: %.17g\n  J33: "
           "%.17g\n  rotor_axes: [0, 0, 1]\n  rotor_C: [3.59]\n"
           "initial:\n  w: [%.17g, 0, 0]\n  rotor_spin: [37.7]\n",
           p->Ib11, p->Ib22, p->Ib33, 1e-6);
  tcase tg;
  CHECK(tcase_open(&tg, g) == 0, "gyrostat deck: %s", tg.err.msg);
  CHECK_OK(tcase_integrate(&tg, &o, &s, NULL, NULL), &tg.err);
  double f_gyro = 2 * M_PI / tperiod(&s, tcol(tg.c.model, "Hb1"), NULL);
  CHECK_REL(f_aec, f_gyro, 1e-4);
  CHECK_REL(f_aec, p->lambda_rigid, 1e-4);
  free(s.v);
  tcase_close(&tg);
  tcase_close(&t);
}

/* Eqs. (4a)-(4b) at u30 = 0 are Eqs. (11a) term by term: aec_spinning and
 * aec_bearing give the same motion to integration tolerance. */
static void test_spinning_reduces(void)
{
  const char *extra = "  c: 20\n  rho_bar: 0.04\ninitial: {cone: 0.3 deg, "
                      "phi2: 1e-4, w: 1e-3}\n";
  tcase a, b;
  CHECK(tcase_open(&a, with(extra)) == 0, "deck: %s", a.err.msg);
  char d2[4096];
  snprintf(d2, sizeof d2, "model: aec_spinning\n%s%s", strchr(table1, '\n') + 1,
           extra);
  CHECK(tcase_open(&b, d2) == 0, "deck: %s", b.err.msg);
  coning_integ_opts o;
  coning_integ_opts_default(&o);
  o.rtol = 1e-12, o.atol = 1e-16, o.t_end = 300, o.dt_out = 10;
  tseries sa, sb;
  CHECK_OK(tcase_integrate(&a, &o, &sa, NULL, NULL), &a.err);
  CHECK_OK(tcase_integrate(&b, &o, &sb, NULL, NULL), &b.err);
  CHECK(sa.n == sb.n, "sample counts %zu %zu", sa.n, sb.n);
  size_t cc = tcol(a.c.model, "cone");
  for (size_t i = 0; i < sa.n && i < sb.n; i += 5)
    CHECK_REL(sb.v[i * sb.w + cc], sa.v[i * sa.w + cc], 1e-8);
  free(sa.v);
  free(sb.v);
  tcase_close(&a);
  tcase_close(&b);
}

/* With a spinning platform (u30 = 0.5 rad/s) the cone angle refers to the
 * whole axial momentum Hz = I-bar33 u30 + C sigma0, and the deflection
 * enters H_t with Hphi = C sigma0 + (C - A-bar) u30. Two checks:
 * (i) Euler's equation in the frame spinning at u30, H-dot + u x H = 0 to
 * first order, H1-dot = u30 H2 - u2 Hz, H2-dot = -u30 H1 + u1 Hz, holds for
 * the model's own right-hand side at arbitrary states (interface and
 * damper torques are internal); it is linear in the state, so the bar is
 * rounding, 1e-12 of the terms; (ii) with a very stiff interface the model
 * is the rigid gyrostat (Model 1, exact nonlinear) spinning at u30: cone
 * angle histories agree to first order, (theta ~ 5e-3 rad)^2 and the
 * stiffness correction (lambda/sqrt(k1/A))^2 ~ 1e-7: bar 1e-4 (measured
 * 1.7e-5 when the test was added), and lambda_rigid = the gyrostat's
 * nutation frequency. Before the fix the cone output used C sigma0 alone:
 * 50 % off at this u30. */
static void test_spinning_platform(void)
{
  tcase t;
  coning_err err;
  char d[4096];
  snprintf(d, sizeof d,
           "model: aec_spinning\n%s  u30: 0.5 rad/s\n  c: 20\n  rho_bar: "
           "0.04\n",
           strchr(table1, '\n') + 1);
  CHECK(tcase_open(&t, d) == 0, "deck: %s", t.err.msg);
  const coning_aec_params *p = t.c.p;
  CHECK_REL(p->Hz, 136.63 * 0.5 + 3.59 * 37.7, 1e-14);
  const coning_model *m = t.c.model;
  double y[CONING_AEC_NSTATE], f[CONING_AEC_NSTATE];
  unsigned long seed = 2385;
  for (int k = 0; k < 20; k++) {
    for (int i = 0; i < CONING_AEC_NSTATE; i++) {
      seed = seed * 6364136223846793005UL + 1442695040888963407UL;
      y[i] = ((double)(seed >> 11) / 9007199254740992.0 - 0.5) * 1e-3;
    }
    CHECK(m->rhs(0, y, f, p, NULL) == 0, "rhs failed");
    double H1, H2;
    coning_aec_momentum(p, y, &H1, &H2);
    const double dH1 = p->Ib11 * f[CONING_AEC_U1] +
                       p->A_bar * f[CONING_AEC_DPHI1] +
                       p->Hphi * f[CONING_AEC_PHI2];
    const double dH2 = p->Ib22 * f[CONING_AEC_U2] +
                       p->A_bar * f[CONING_AEC_DPHI2] -
                       p->Hphi * f[CONING_AEC_PHI1] + p->beta * f[CONING_AEC_W];
    const double e1 = p->u30 * H2 - y[CONING_AEC_U2] * p->Hz;
    const double e2 = -p->u30 * H1 + y[CONING_AEC_U1] * p->Hz;
    const double sc = p->Hz * 1e-3;
    CHECK_ABS(dH1, e1, 1e-12 * sc);
    CHECK_ABS(dH2, e2, 1e-12 * sc);
  }
  tcase_close(&t);

  /* (iii) delta_r, the rigid damped coning eigenvalue with u30 (derived,
   * 3x3), against dgeev of the model's own finite-difference Jacobian with
   * a very stiff interface: the coning root, to the stiffness correction
   * and difference error, 1e-4 of lambda. */
  snprintf(d, sizeof d,
           "model: aec_spinning\n%s  u30: 0.5 rad/s\n  stiffness: linear\n"
           "  k1: 1e7\n",
           strchr(table1, '\n') + 1);
  CHECK(tcase_open(&t, d) == 0, "deck: %s", t.err.msg);
  p = t.c.p;
  {
    enum { N = 7 }; /* u1 u2 phi1 phi2 dphi1 dphi2 w */
    double J[N * N], y0[CONING_AEC_NSTATE] = {0}, fp[CONING_AEC_NSTATE],
                     fm[CONING_AEC_NSTATE], wr[N], wi[N];
    for (int j = 0; j < N; j++) {
      const double h = 1e-7;
      y0[j] = h;
      m->rhs(0, y0, fp, p, NULL);
      y0[j] = -h;
      m->rhs(0, y0, fm, p, NULL);
      y0[j] = 0;
      for (int i = 0; i < N; i++)
        J[i * N + j] = (fp[i] - fm[i]) / (2 * h);
    }
    CHECK_OK(coning_eig(N, J, wr, wi, NULL, &err), &err);
    double dr = NAN, fr = NAN, best = INFINITY, freq;
    CHECK_OK(coning_aec_rigid_eig(p, NULL, &freq, &err), &err);
    for (int i = 0; i < N; i++)
      if (wi[i] > 0 && fabs(wi[i] - freq) < best)
        best = fabs(wi[i] - freq), dr = wr[i], fr = wi[i];
    CHECK_ABS(dr, p->delta_r, 1e-4 * fabs(p->lambda_rigid) * 1e-2);
    CHECK_REL(fr, freq, 1e-4);
    CHECK(p->delta_r < 0, "spinning rigid + damper should decay: %g",
          p->delta_r);
  }
  tcase_close(&t);

  /* (ii) stiff interface vs the gyrostat */
  snprintf(d, sizeof d,
           "model: aec_spinning\n%s  u30: 0.5 rad/s\n  damper: false\n"
           "  stiffness: linear\n  k1: 1e7\ninitial: {cone: 0.3 deg}\n",
           strchr(table1, '\n') + 1);
  CHECK(tcase_open(&t, d) == 0, "deck: %s", t.err.msg);
  p = t.c.p;
  CHECK_OK(m->init(p, y, &err), &err);
  coning_integ_opts o;
  coning_integ_opts_default(&o);
  o.rtol = 1e-11, o.atol = 1e-16, o.t_end = 60, o.dt_out = 0.05;
  tseries sa, sg;
  CHECK_OK(tcase_integrate(&t, &o, &sa, NULL, NULL), &t.err);
  char g[1024];
  snprintf(g, sizeof g,
           "model: gyrostat\nparameters:\n  J11: %.17g\n  J22: %.17g\n  J33: "
           "%.17g\n  rotor_axes: [0, 0, 1]\n  rotor_C: [3.59]\n"
           "initial:\n  w: [%.17g, 0, 0.5]\n  rotor_spin: [37.7]\n",
           p->Ib11, p->Ib22, p->Ib33, y[CONING_AEC_U1]);
  tcase tg;
  CHECK(tcase_open(&tg, g) == 0, "gyrostat deck: %s", tg.err.msg);
  CHECK_OK(tcase_integrate(&tg, &o, &sg, NULL, NULL), &tg.err);
  CHECK(sa.n == sg.n, "sample counts %zu %zu", sa.n, sg.n);
  const size_t ca = tcol(t.c.model, "cone"), cg = tcol(tg.c.model, "cone");
  double worst = 0;
  for (size_t i = 0; i < sa.n && i < sg.n; i++)
    worst = fmax(worst, fabs(sa.v[i * sa.w + ca] / sg.v[i * sg.w + cg] - 1));
  CHECK(worst < 1e-4, "spinning cone vs gyrostat: worst rel. diff %.3g", worst);
  CHECK_REL(sa.v[ca], 0.3 * M_PI / 180, 1e-12);
  const coning_gyro_params *gp = tg.c.p;
  CHECK_REL(p->lambda_rigid, gp->nut, 1e-12);
  free(sa.v);
  free(sg.v);
  tcase_close(&tg);
  tcase_close(&t);
}

/* The observed AE-C behaviour with the flagship's interface dissipation
 * (c = 20 N m s/rad, rho-bar = 0.04): coning below the threshold decays
 * faster than the rigid spacecraft (interface dissipation stabilises),
 * above it grows (Coulomb friction destabilises). */
static void test_threshold_behaviour(void)
{
  const double cones[2] = {0.03, 0.3};
  double rates[2];
  for (int k = 0; k < 2; k++) {
    char extra[256];
    snprintf(extra, sizeof extra,
             "  c: 20\n  rho_bar: 0.04\ninitial: {cone: %g deg}\n", cones[k]);
    tcase t;
    CHECK(tcase_open(&t, with(extra)) == 0, "deck: %s", t.err.msg);
    coning_integ_opts o;
    coning_integ_opts_default(&o);
    o.t_end = 300, o.dt_out = 0.1;
    tseries s;
    CHECK_OK(tcase_integrate(&t, &o, &s, NULL, NULL), &t.err);
    coning_rate *r = coning_rate_alloc();
    size_t cc = tcol(t.c.model, "cone"), ch = tcol(t.c.model, "H1");
    for (size_t i = 0; i < s.n; i++)
      coning_rate_add(r, s.v[i * s.w], s.v[i * s.w + cc], s.v[i * s.w + ch]);
    coning_rate_fit(r, 2, 12, &rates[k], NULL);
    const coning_aec_params *p = t.c.p;
    if (k == 0)
      CHECK(rates[0] < 2 * p->delta_r, "below threshold: rate %g vs rigid %g",
            rates[0], p->delta_r);
    coning_rate_free(r);
    free(s.v);
    tcase_close(&t);
  }
  CHECK(rates[1] > 0, "above threshold coning should grow: rate %g", rates[1]);
}

/* Cross-parameter errors name the key. */
static void test_errors(void)
{
  static const struct {
    const char *extra, *want;
  } cases[] = {
      {"  rho: 0.07\n", "parameters.rho: Coulomb friction rho needs"},
      {"  rho_bar: 0.1\n  rho: 0.07\n  D: 1 cm\n  d_m: 10 cm\n",
       "parameters.rho_bar: give either"},
      {"  stiffness: piecewise\n  k1: 100\n", "parameters.k2:"},
      {"  stiffness: table\n  table_phi: [0, 1e-3]\n  table_M: [0, 1]\n",
       "parameters.table_M:"},
      {"  I33: 300 kg m^2\n", "triangle inequality"},
      /* rho-bar carries sgn(sigma0) (Eq. 6): the other sign is refused */
      {"  rho_bar: -0.04\n",
       "test.yaml:15:12: parameters.rho_bar: expected the sign of sigma0 "
       "(rho-bar = sgn(sigma0) D rho/d_m with rho >= 0, Eq. 6), got -0.04 "
       "with sigma0 = 37.7 rad/s"},
      /* aec_bearing is the despun case: a platform spin is not ignored */
      {"  u30: 0.5 rad/s\n",
       "test.yaml:15:8: parameters.u30: expected 0 rad/s for aec_bearing "
       "(the platform-despun Eqs. 11a), got 0.5 rad/s; use model "
       "aec_spinning (Eqs. 4a-4b) for a spinning platform"},
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    tcase t;
    char d[4096];
    /* replace I33 by appending a later duplicate is a YAML error, so the
     * triangle case swaps the value instead */
    if (strstr(cases[i].extra, "I33")) {
      snprintf(d, sizeof d, "%s", table1);
      char *q = strstr(d, "136.63");
      memcpy(q, "436.63", 6);
    } else {
      snprintf(d, sizeof d, "%s%s", table1, cases[i].extra);
    }
    CHECK(tcase_open(&t, d) != 0, "case %zu accepted", i);
    CHECK(strstr(t.err.msg, cases[i].want) != NULL, "case %zu: got \"%s\"", i,
          t.err.msg);
    CHECK(t.err.code == CONING_EINPUT, "case %zu code %d", i, t.err.code);
    tcase_close(&t);
  }
}

/* M(phi) slopes match central differences for every closed form. */
static void test_moment_forms(void)
{
  coning_aec_params p;
  coning_err err;
  CHECK_OK(coning_aec_table1(&p, &err), &err);
  p.k1 = 420, p.k2 = 3100, p.k3 = 1.0445e10, p.k5 = 3e16, p.phi_knee = 2.5e-4;
  for (int f = CONING_AEC_CUBIC; f <= CONING_AEC_QUINTIC; f++) {
    p.stiffness = f;
    for (double phi = 1e-5; phi < 1e-3; phi *= 1.7) {
      double h = 1e-9;
      if (f == CONING_AEC_PIECEWISE && fabs(phi - p.phi_knee) < 2 * h) continue;
      double fd = (coning_aec_moment(&p, NULL, phi + h) -
                   coning_aec_moment(&p, NULL, phi - h)) /
                  (2 * h);
      CHECK_REL(coning_aec_moment_slope(&p, NULL, phi), fd, 1e-6);
    }
  }
  /* Eq. (22) at 0.46 mrad: the nominal torque the softer/stiffer
   * interfaces are defined against (~1.017 N m) */
  p.stiffness = CONING_AEC_CUBIC;
  CHECK_REL(coning_aec_moment(&p, NULL, 0.46e-3), 1.0445e10 * pow(0.46e-3, 3),
            1e-14);
}

int main(void)
{
  coning_init();
  test_tables();
  test_derived();
  test_rigid_decay();
  test_energy();
  test_stiff_limit();
  test_spinning_reduces();
  test_spinning_platform();
  test_threshold_behaviour();
  test_errors();
  test_moment_forms();
  return check_report("aec_test");
}
