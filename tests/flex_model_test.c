/* tests/flex_model_test.c -- the hybrid-coordinate model flexible_dualspin
 * (seed 002 Eqs. 6-14): reduction to the simplified model's cubic (22),
 * the angular-momentum invariant of Eq. (6), the jet impulse through the
 * pulse-edge events, the Jacobian, and derive()'s error messages. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_poly.h>
#include <gsl/gsl_sort.h>
#include "check.h"
#include "flex_deck.h"
#include "coning/analysis.h"
#include "coning/appendage.h"
#include "coning/flex.h"
#include "coning/integrate.h"

static coning_units *U;

static int setup(coning_case *c, const char *extra, coning_err *err)
{
  return flex_case(c, U, "flex_model_test", err,
                   FLEX_T1_DAMPER "%sanalysis: stability\n", extra);
}

static void teardown(coning_case *c)
{
  flex_case_close(c);
}

/* Eq. (6) with T = 0 is d/dt of h = I th' + Gr phi' E3 + m b xi' E2 +
 * C eta' - Gr Omega E3~ th (the control torque and the damper are internal) */
static void momentum(const coning_flex_params *p, const coning_flex_sys *sy,
                     const double *y, double h[3])
{
  const size_t nq = p->nq;
  for (int a = 0; a < 3; a++) {
    double s = 0;
    for (size_t j = 0; j < nq; j++)
      s += sy->A[(1 + a) * nq + j] * y[nq + j];
    h[a] = s;
  }
  h[0] += p->Gr * p->Omega * y[2]; /* -G W E3~ th: +G W th2 */
  h[1] -= p->Gr * p->Omega * y[1]; /*             -G W th1 */
}

typedef struct {
  const coning_flex_params *p;
  const coning_flex_sys *sy; /* the run's workspace: its A */
  double h0[3], dev;
  int first;
} mom_ctx;

static int mom_cb(double t, const double y[], size_t dim, void *vc)
{
  (void)t, (void)dim;
  mom_ctx *m = vc;
  double h[3];
  momentum(m->p, m->sy, y, h);
  if (m->first) memcpy(m->h0, h, sizeof h), m->first = 0;
  for (int a = 0; a < 3; a++)
    m->dev = fmax(m->dev, fabs(h[a] - m->h0[a]));
  return 0;
}

static void test_cubic(void)
{
  /* Eqs. (15)-(18): particle mu on a massless cantilever at r = [0 0 r3],
   * R = 0, no damper, no control, no structural damping. Modal data as
   * integrals: Phi = E/sqrt(mu) for u1, u2 -> P = sqrt(mu) [e1 e2],
   * H = r~ P = sqrt(mu) r3 [e2, -e1]. */
  coning_err err;
  const double mu = 30.0, r3 = 5.0, s0 = 7.1, Iv = 2385.0, Gr = 400.0, W = 3.3;
  coning_appendage *a = coning_appendage_alloc(0, 2, &err);
  CHECK(a != NULL, "alloc: %s", err.msg);
  if (!a) return;
  const double sm = sqrt(mu);
  a->sigma[0] = a->sigma[1] = s0;
  a->P[0 * 2 + 0] = sm, a->P[1 * 2 + 1] = sm;
  a->H[1 * 2 + 0] = sm * r3, a->H[0 * 2 + 1] = -sm * r3;
  a->mass_total = mu;
  a->first_moment[2] = mu * r3;
  a->inertia_Q[0] = a->inertia_Q[4] = mu * r3 * r3;
  CHECK_OK(coning_appendage_finish(a, 0, &err), &err);
  const char *path = CONING_BINARY_DIR "/flex_model_test_particle.yaml";
  FILE *f = fopen(path, "w");
  CHECK(f != NULL, "cannot write %s", path);
  if (!f) return;
  CHECK_OK(coning_appendage_write(a, f, &err), &err);
  fclose(f);
  coning_appendage_free(a);
  char deck[2048];
  snprintf(deck, sizeof deck,
           "model: flexible_dualspin\nparameters:\n  Mtot: 100\n"
           "  I11: %.17g\n  I22: %.17g\n  I33: 1100\n  Gr: %.17g\n"
           "  Omega: %.17g\n  control: none\n  appendage: \"%s\"\n"
           "analysis: stability\n",
           Iv, Iv, Gr, W, path);
  coning_deck *d = NULL;
  coning_case c;
  memset(&c, 0, sizeof c);
  CHECK_OK(coning_deck_parse(&d, "cubic", deck, strlen(deck), &err), &err);
  int rc = coning_case_setup(&c, d, U, &err);
  CHECK(rc == 0, "setup: %s", err.msg);
  if (rc) {
    coning_deck_free(d);
    return;
  }
  const coning_flex_params *p = c.p;
  coning_flex_mode m[64];
  size_t nm, nz;
  double mr;
  CHECK_OK(tflex_modes(p, m, &nm, &nz, &mr, &err), &err);
  /* Eq. (22) V^3 - p j V^2 - j V + p j = 0 with p, j of Eq. (21) */
  const double pp = Gr * W / (Iv * s0), j = Iv / (Iv - mu * r3 * r3);
  double V[3];
  int nr = gsl_poly_solve_cubic(-pp * j, -j, pp * j, &V[0], &V[1], &V[2]);
  CHECK(nr == 3, "cubic has %d real roots", nr);
  double Va[3] = {fabs(V[0]), fabs(V[1]), fabs(V[2])}, Vm[3];
  gsl_sort(Va, 1, 3);
  size_t k = 0;
  for (size_t i = 0; i < nm && k < 3; i++)
    if (m[i].kind != CONING_FLEX_MODE_ZERO) Vm[k++] = m[i].freq / s0;
  CHECK(k == 3, "%zu non-zero roots, want 3 (nutation + 2 bending)", k);
  gsl_sort(Vm, 1, 3);
  /* dgeev on a 12-state system: eigenvalues to ~1e-13 of the scale; the
   * cubic's roots from gsl_poly to ~1e-15. */
  for (int i = 0; i < 3 && k == 3; i++)
    CHECK_REL(Vm[i], Va[i], 1e-9);
  /* undamped, uncontrolled: the non-zero roots are purely imaginary */
  CHECK(fabs(mr) < 1e-9, "max Re %g, want 0 (no dissipation)", mr);
  /* zero roots: phi (Jordan pair phi, phi'), theta1, theta2, theta3 and
   * theta3' (no control): 6 */
  CHECK(nz == 6, "zero roots %zu, want 6", nz);
  coning_case_release(&c);
  coning_deck_free(d);
}

static void test_momentum_and_jets(void)
{
  coning_err err;
  coning_case c;
  memset(&c, 0, sizeof c);
  int rc = setup(&c,
                 "  R1: \"0.1 m\"\n  jet_couple: true\n  jet_force: \"5 "
                 "lbf\"\n  jet_arm: \"4 ft\"\n  jet_axis: 2\n"
                 "  jet_width: \"0.111 s\"\n  jet_interval: \"1 s\"\n"
                 "  jet_count: 7\n  jet_start: \"0.25 s\"\n  sampled: true\n"
                 "initial:\n  omega1: \"0.002 rad/s\"\n  xi: 0.01\n",
                 &err);
  CHECK(rc == 0, "setup: %s", err.msg);
  if (rc) return;
  coning_flex_params *p = c.p;
  const coning_model *mdl = c.model;
  double *y0 = calloc(2 * p->nsim, sizeof *y0), *y1 = y0 + p->nsim;
  CHECK_OK(mdl->init(p, y0, &err), &err);
  coning_integ_opts o;
  coning_integ_opts_default(&o);
  o.t_end = 9.0;
  o.dt_out = 0.05;
  o.rtol = 1e-11;
  o.atol = 1e-14;
  coning_integ *w = coning_integ_alloc(mdl, p, &o, &err);
  CHECK(w != NULL, "integ: %s", err.msg);
  if (!w) goto out;
  coning_integ_stats st;
  mom_ctx mc = {p, NULL, {0, 0, 0}, 0, 1};
  CHECK_OK(coning_integ_run(w, y0, NULL, NULL, y1, &st, &err), &err);
  double h0[3], h1[3];
  momentum(p, coning_integ_ws(w), y0, h0);
  momentum(p, coning_integ_ws(w), y1, h1);
  /* 7 pulses of 5 lbf x 4 ft x 0.111 s about b2 (a pure couple: with a
   * net force the F terms of Eq. 6 add moments about the shifted mass
   * centre), applied exactly between the pulse-edge events (a missed edge
   * would be off by O(step)) */
  const double imp = 7 * 5 * 4.4482216152605 * 4 * 0.3048 * 0.111;
  CHECK_REL(h1[1] - h0[1], imp, 1e-8);
  CHECK_ABS(h1[0] - h0[0], 0.0, 1e-8 * imp);
  /* 7 pulses = 14 edges, plus 9 samples of the 1-s hold */
  CHECK(st.nevents == 23, "events %lu, want 23", st.nevents);
  coning_integ_free(w);
  /* torque-free: h conserved exactly by Eq. (6) although the damper
   * dissipates and the control law acts (internal torque on the rotor) */
  p->jet_count = 0;
  CHECK_OK(coning_flex_rederive(p, &err), &err);
  o.t_end = 40.0;
  w = coning_integ_alloc(mdl, p, &o, &err);
  CHECK(w != NULL, "integ: %s", err.msg);
  if (!w) goto out;
  mc.sy = coning_integ_ws(w);
  CHECK_OK(mdl->init(p, y0, &err), &err);
  CHECK_OK(coning_integ_run(w, y0, mom_cb, &mc, y1, &st, &err), &err);
  const double hs = 1800 * 1.3558179483314004 * 0.002;
  /* rtol 1e-11 over ~10^4 steps: drift measured 1e-12 of |h| */
  CHECK(mc.dev < 1e-9 * hs, "momentum drift %g of %g", mc.dev, hs);
  /* and the damper did dissipate: xi decayed from 0.01 m */
  CHECK(fabs(y1[p->i_xi]) < 0.01, "xi %g", y1[p->i_xi]);
  coning_integ_free(w);
out:
  free(y0);
  teardown(&c);
}

static void test_jacobian(void)
{
  coning_err err;
  coning_case c;
  memset(&c, 0, sizeof c);
  int rc = setup(&c,
                 "  F: [\"0.7 lbf\", \"-1.3 lbf\", \"2.385 lbf\"]\n"
                 "  unbalance: \"0.021 slug ft^2\"\n",
                 &err);
  CHECK(rc == 0, "setup: %s", err.msg);
  if (rc) return;
  coning_flex_params *p = c.p;
  const size_t n = p->nsim;
  double *y = calloc(n * (n + 5), sizeof *y);
  double *f0 = y + n, *f1 = f0 + n, *dfdt = f1 + n, *yp = dfdt + n, *J = yp + n;
  for (size_t i = 0; i + 1 < n; i++)
    y[i] = 1e-3 * sin(1.7 * (double)i + 0.3);
  const double t = 0.77;
  void *ws = NULL;
  CHECK_OK(coning_model_ws_alloc(c.model, p, &ws, &err), &err);
  c.model->jac(t, y, J, dfdt, p, ws);
  double worst = 0, scale = 0;
  for (size_t j = 0; j < n; j++) {
    const double h = 1e-6;
    memcpy(yp, y, n * sizeof *y);
    yp[j] += h;
    c.model->rhs(t, yp, f1, p, ws);
    yp[j] -= 2 * h;
    c.model->rhs(t, yp, f0, p, ws);
    for (size_t i = 0; i < n; i++) {
      const double fd = (f1[i] - f0[i]) / (2 * h);
      worst = fmax(worst, fabs(fd - J[i * n + j]));
      scale = fmax(scale, fabs(J[i * n + j]));
    }
  }
  /* the rhs is affine in y: central differences exact to round-off,
   * ~1e-16 |f|/h ~ 1e-10 of the largest entry */
  CHECK(worst < 1e-7 * scale, "jacobian error %g (scale %g)", worst, scale);
  c.model->rhs(t + 1e-6, y, f1, p, ws);
  c.model->rhs(t - 1e-6, y, f0, p, ws);
  double wt = 0, st = 0;
  for (size_t i = 0; i < n; i++) {
    wt = fmax(wt, fabs((f1[i] - f0[i]) / 2e-6 - dfdt[i]));
    st = fmax(st, fabs(dfdt[i]));
  }
  /* unbalance torque rate: sinusoid, central difference error h^2 W^2/6 */
  CHECK(st > 0 && wt < 1e-6 * st, "dfdt error %g (scale %g)", wt, st);
  /* the rhs (sparse products, issue 15) against Eq. (2) formed densely
   * here: x' = S x + aff + [0; Ainv L(t, x)], with a force (L has its xi
   * and eta entries) and the unbalance. Only the summation order differs:
   * round-off, ~n eps of the largest product (1e-13 allowed). */
  {
    const coning_flex_sys *sy = ws;
    const size_t nq = p->nq;
    double *L = calloc(nq, sizeof *L);
    coning_flex_forces(p, sy, t, y, L);
    c.model->rhs(t, y, f1, p, ws);
    double werr = 0, wsc = 0;
    for (size_t i = 0; i < n; i++) {
      double v = sy->aff[i], sc = fabs(v);
      for (size_t j = 0; j < n; j++)
        v += sy->S[i * n + j] * y[j], sc += fabs(sy->S[i * n + j] * y[j]);
      if (i >= nq && i < 2 * nq)
        for (size_t j = 0; j < nq; j++)
          v += sy->Ainv[(i - nq) * nq + j] * L[j],
              sc += fabs(sy->Ainv[(i - nq) * nq + j] * L[j]);
      werr = fmax(werr, fabs(f1[i] - v));
      wsc = fmax(wsc, sc);
    }
    CHECK(wsc > 0 && werr < 1e-13 * wsc, "rhs against dense Eq. (2): %g (%g)",
          werr, wsc);
    free(L);
  }
  coning_model_ws_free(c.model, ws);
  free(y);
  teardown(&c);
}

static void expect_error(const char *extra, const char *want)
{
  coning_err err;
  coning_case c;
  memset(&c, 0, sizeof c);
  coning_err_clear(&err);
  int rc = setup(&c, extra, &err);
  CHECK(rc == CONING_EINPUT, "\"%s\": rc %d, want EINPUT", want, rc);
  CHECK(strstr(err.msg, want) != NULL, "message \"%s\" lacks \"%s\"", err.msg,
        want);
  if (!rc) teardown(&c);
}

int main(void)
{
  coning_init();
  coning_err err;
  U = coning_units_alloc(&err);
  if (!U) {
    fprintf(stderr, "units: %s\n", err.msg);
    return 1;
  }
  test_cubic();
  test_momentum_and_jets();
  test_jacobian();
  {
    const char *t = "model: flexible_dualspin\nparameters:\n  Mtot: 100\n"
                    "  I11: 2000\n  I22: 2000\n  I33: 900\n  Gr: 950\n"
                    "  Omega: 6\n  control: none\nanalysis: stability\n";
    coning_deck *d = NULL;
    coning_case c;
    memset(&c, 0, sizeof c);
    coning_err e2;
    CHECK_OK(coning_deck_parse(&d, "gr", t, strlen(t), &e2), &e2);
    int rc = coning_case_setup(&c, d, U, &e2);
    CHECK(rc == CONING_EINPUT && strstr(e2.msg, "Gr: the rotor axial inertia"),
          "Gr > I33: rc %d \"%s\"", rc, e2.msg);
    coning_deck_free(d);
  }
  expect_error("  R1: \"2 m\"\n", "not positive definite");
  expect_error("  jet_force: \"5 lbf\"\n  jet_width: \"2 s\"\n", "jet_width");
  expect_error("  K_c: 0\n", "K_c");
  expect_error("  appendage: none\n  sigma1: \"3 rad/s\"\n", "sigma1");
  expect_error("  appendage: \"/nonexistent/app.yaml\"\n", "appendage");
  coning_units_free(U);
  return check_report("flex_model");
}
