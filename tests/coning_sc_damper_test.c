/* coning_sc_damper_test.c: seed 003 Eq. (22), Fig. 2, model
 * precession_damper (coupled body + damper mass). (a) invariants: |H|
 * (torque-free system) and the energy balance T - T0 = W; (b) mu > 1: the
 * passive damper damps coning and the roll rate rises; mu < 1: it undamps
 * and the roll rate falls (the paper's statements after Eq. 22); (c) the
 * locked-damper rate d(theta^2)/dt from Eq. (22) + Eq. (11) against the
 * simulation; (d) the dragged regime (large c): exponential rate against
 * the small-oscillation energy-sink formula; (e) the driven unbalanced
 * rotor damps the prolate body; (f) errors. */
#include <math.h>
#include <string.h>
#include <gsl/gsl_fit.h>
#include <gsl/gsl_math.h>

#include "check.h"
#include "coning/coning_sc.h"
#include "coning/err.h"
#include "coning/integrate.h"

static const double DEG = M_PI / 180.0;
typedef coning_sc_damper_params DP;

/* representative spacecraft (the paper gives no numbers): I = 100 kg m^2,
 * p = 60 rpm, damper at R = 0.4 m, h = 0.5 m */
static void craft(DP *p, double mu, double m, double c, int drive)
{
  memset(p, 0, sizeof *p);
  p->It = 100.0, p->Ix = mu * 100.0, p->M_body = 0.0;
  p->m = m, p->R = 0.4, p->h = 0.5, p->c = c;
  p->drive = drive, p->omega_d = NAN;
  p->theta0 = 5.0 * DEG, p->p0 = 2.0 * M_PI, p->Phi0 = 0.0;
  p->alphadot0 = NAN;
}

enum { NS = 2048 };
typedef struct {
  const DP *p;
  size_t n;
  double t[NS], th[NS], pr[NS], T[NS], W[NS], H[NS], Phi[NS];
} hist;

static int keep(double t, const double y[], size_t dim, void *vh)
{
  hist *h = vh;
  (void)dim;
  double o[32]; /* every output of the model (checked in main) */
  coning_model_precession_damper.output(t, y, h->p, NULL, o);
  if (h->n < NS) {
    size_t i = h->n++;
    h->t[i] = t, h->th[i] = o[0], h->pr[i] = o[1], h->Phi[i] = o[2];
    h->T[i] = o[5], h->W[i] = o[6];
    h->H[i] = sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2]);
  }
  return 0;
}

static int run(DP *p, double t_end, double dt, hist *h, coning_err *err)
{
  const coning_model *m = &coning_model_precession_damper;
  coning_integ_opts o;
  coning_integ_opts_default(&o);
  o.rtol = 1e-10, o.atol = 1e-12, o.t_end = t_end, o.dt_out = dt;
  double y0[CONING_SC_NDAMPER];
  if (coning_model_derive(m, p, err) || m->init(p, y0, err)) return err->code;
  coning_integ *w = coning_integ_alloc(m, p, &o, err);
  if (!w) return err->code;
  coning_integ_stats st;
  h->p = p, h->n = 0;
  int rc = coning_integ_run(w, y0, keep, h, NULL, &st, err);
  coning_integ_free(w);
  return rc;
}

static double slope(const hist *h, size_t i0, size_t i1, int what)
{
  static double v[NS];
  double c0, c1, c00, c01, c11, ss;
  for (size_t i = i0; i < i1; i++)
    v[i] = what == 0 ? h->th[i] * h->th[i] : log(h->th[i]);
  gsl_fit_linear(h->t + i0, 1, v + i0, 1, i1 - i0, &c0, &c1, &c00, &c01, &c11,
                 &ss);
  return c1;
}

static void test_locked(void)
{
  static hist h;
  coning_err err;
  const double mus[2] = {1.4, 0.6};
  for (int k = 0; k < 2; k++) {
    DP p;
    /* m = 0.05 kg keeps the O(m) corrections (the damper's own inertia and
     * centrifugal energy) near 1 %; c = 0.002 keeps it locked: c |phidot|
     * = 0.005 N m < m psidot^2 h R theta */
    craft(&p, mus[k], 0.05, 0.002, CONING_SC_DAMPER_PASSIVE);
    /* start at the locked equilibrium sin(Phi) = c phidot/(m psidot^2 h R
     * theta) so no libration is excited */
    const double mu = mus[k], ps = mu * p.p0;
    p.Phi0 = asin(p.c * (1 - mu) * p.p0 /
                  (p.m * ps * ps * p.h * p.R * sin(p.theta0)));
    CHECK_OK(run(&p, 40.0, 0.1, &h, &err), &err);
    const size_t n = h.n - 1;
    double dH = 0, dE = 0;
    for (size_t i = 0; i < h.n; i++) {
      dH = fmax(dH, fabs(h.H[i] / h.H[0] - 1));
      dE = fmax(dE, fabs(h.T[i] - h.T[0] - h.W[i]) / h.T[0]);
    }
    /* invariants of the torque-free system at rtol 1e-10: measured 1e-12 */
    CHECK_ABS(dH, 0.0, 1e-9);
    CHECK_ABS(dE, 0.0, 1e-9);
    CHECK(h.W[n] < 0, "the passive damper dissipates");
    const double rate = slope(&h, 0, h.n, 0);
    /* Eq. (22) + (11) locked: measured ratio 0.992 (O(m) and O(theta^2)
     * corrections, -> 0.997 as m -> 0 in the scipy prototype): 2 % */
    CHECK_REL(rate, p.rate_locked, 0.02);
    if (mu > 1) {
      CHECK(h.th[n] < h.th[0], "mu > 1: damped");
      CHECK(h.pr[n] > h.pr[0], "mu > 1: the roll rate increases");
      CHECK(h.Phi[n] < 0, "mu > 1: negative Phi (Fig. 2)");
    } else {
      CHECK(h.th[n] > h.th[0], "mu < 1: undamped");
      CHECK(h.pr[n] < h.pr[0], "mu < 1: the roll rate decreases");
      CHECK(h.Phi[n] > 0, "mu < 1: positive Phi (Fig. 2)");
    }
    /* the size of the roll-rate change: the torque-free system keeps |H|,
     * and the body's axial momentum I_x p ~ |H| cos(theta), so p_n/p_0 ~
     * cos(theta_n)/cos(theta_0) (003: the drag's roll torque on the body).
     * The damper's own axial momentum m R^2 psidot is ~1e-4 of I_x p and
     * nearly constant; 3 % of the change (2e-4 and 5e-4 of p here)
     * covers it (measured 0.1 %) */
    const double dp_exp = cos(h.th[n]) / cos(h.th[0]) - 1.0;
    CHECK_REL(h.pr[n] / h.pr[0] - 1.0, dp_exp, 0.03);
    printf("mu = %.1f roll-rate change %.4g (|H| cos theta: %.4g)\n", mu,
           h.pr[n] / h.pr[0] - 1.0, dp_exp);
    printf("mu = %.1f locked: d(theta^2)/dt %.5g rad^2/s (Eq. 22 %.5g); "
           "theta %.3f -> %.3f deg, p %.6f -> %.6f rad/s, Phi %.2f deg\n",
           mu, rate, p.rate_locked, h.th[0] / DEG, h.th[n] / DEG, h.pr[0],
           h.pr[n], h.Phi[n] / DEG);
  }
}

static void test_dragged(void)
{
  /* c large: the mass rides with the body; the exponent of theta from the
   * small-oscillation energy sink (derive()). mu = 1.4, m = 0.05 kg,
   * c = 0.2 N m s/rad (j |phidot| = 0.02: c >> j phidot, so the relative
   * angle amplitude F/c ~ 0.1 rad at 5 deg) */
  static hist h;
  coning_err err;
  DP p;
  craft(&p, 1.4, 0.05, 0.2, CONING_SC_DAMPER_PASSIVE);
  p.alphadot0 = 0.0;
  CHECK_OK(run(&p, 400.0, 0.25, &h, &err), &err);
  const double lam = slope(&h, h.n / 4, h.n, 1);
  /* linearised sink, theta ~ 5..3 deg, plus the principal-axis tilt (0.03
   * deg, 1 % of theta) in the measured cone: measured ratio 1.01: 5 % */
  CHECK_REL(lam, p.lambda_dragged, 0.05);
  printf("dragged: lambda %.5g 1/s (formula %.5g); theta %.3f -> %.3f deg\n",
         lam, p.lambda_dragged, h.th[0] / DEG, h.th[h.n - 1] / DEG);
}

static void test_driven(void)
{
  static hist h;
  coning_err err;
  DP p;
  craft(&p, 0.6, 0.05, 0.002, CONING_SC_DAMPER_DRIVEN);
  CHECK_OK(run(&p, 40.0, 0.1, &h, &err), &err);
  const size_t n = h.n - 1;
  /* default omega_d = -2 (1 - mu) p: the locked drag is reversed */
  CHECK_REL(p.omega_d, -2 * 0.4 * p.p0, 1e-14);
  CHECK_REL(p.rate_locked, -2 * p.c * 0.4 / (0.6 * p.It), 1e-14);
  CHECK(h.th[n] < h.th[0], "driven rotor damps the prolate body");
  CHECK(h.Phi[n] < 0, "driven rotor: negative Phi with positive phidot");
  CHECK(h.W[n] > 0, "the motor does work on the system");
  double dE = 0;
  for (size_t i = 0; i < h.n; i++)
    dE = fmax(dE, fabs(h.T[i] - h.T[0] - h.W[i]) / h.T[0]);
  CHECK_ABS(dE, 0.0, 1e-9); /* energy balance with motor work */
  const double rate = slope(&h, 0, h.n, 0);
  CHECK_REL(rate, p.rate_locked, 0.05); /* libration not pre-settled */
  printf("driven, mu = 0.6: d(theta^2)/dt %.5g (Eq. 22 %.5g); theta %.3f -> "
         "%.3f deg, Phi %.2f deg\n",
         rate, p.rate_locked, h.th[0] / DEG, h.th[n] / DEG, h.Phi[n] / DEG);
}

/* Lock loss: below theta_unlock the centrifugal torque cannot hold the
 * damper against the drag (or drive) torque; it slips round the precessing
 * frame and the strong damping ends. */
static void test_unlock(void)
{
  static hist h;
  coning_err err;
  const int drives[2] = {CONING_SC_DAMPER_PASSIVE, CONING_SC_DAMPER_DRIVEN};
  const double mus[2] = {1.4, 0.6};
  for (int k = 0; k < 2; k++) {
    DP p;
    craft(&p, mus[k], 0.05, 0.002, drives[k]);
    CHECK_OK(run(&p, 1200.0, 0.5, &h, &err), &err);
    size_t i = 0;
    while (i < h.n && !(h.t[i] > 10.0 && fabs(h.Phi[i]) > M_PI / 2))
      i++;
    CHECK(i < h.n, "the damper must slip within 1200 s");
    if (i == h.n) continue;
    /* quasi-static estimate sin(theta_c) = c|phidot + omega_d|/(m psidot^2
     * h R). It assumes theta changes slowly against the damper's libration
     * frequency psidot (h theta/R)^(1/2); near theta_c the locked law
     * d(theta^2)/dt = const makes thetadot/theta grow, the damper lags and
     * holds on a little below theta_c. Measured: driven (slow approach)
     * 0.95 theta_c, bound 20 %; passive oblate (fast approach, thetadot/
     * theta ~ 0.2 x libration) 0.64 theta_c: only bracketed, by theta_c
     * above and the principal-axis tilt below. */
    if (k)
      CHECK_REL(h.th[i], p.theta_unlock, 0.2);
    else
      CHECK(h.th[i] < 1.05 * p.theta_unlock && h.th[i] > 2 * p.tilt,
            "passive slip at %g deg outside (%g, %g)", h.th[i] / DEG,
            2 * p.tilt / DEG, 1.05 * p.theta_unlock / DEG);
    printf("%s: slips at theta = %.3f deg, t = %.0f s (estimate %.3f deg)\n",
           k ? "driven" : "passive", h.th[i] / DEG, h.t[i],
           p.theta_unlock / DEG);
  }
}

static void test_rigid_limit(void)
{
  /* m -> 0: a rigid torque-free body, theta and p constant (Eqs. 13-14) */
  static hist h;
  coning_err err;
  DP p;
  craft(&p, 1.4, 1e-9, 0.0, CONING_SC_DAMPER_PASSIVE);
  CHECK_OK(run(&p, 10.0, 0.5, &h, &err), &err);
  CHECK_ABS(h.th[h.n - 1] - h.th[0], 0.0, 1e-9);
  CHECK_REL(h.pr[h.n - 1], p.p0, 1e-9);
}

static void test_errors(void)
{
  DP p;
  coning_err err;
  craft(&p, 2.5, 0.05, 0.002, CONING_SC_DAMPER_PASSIVE);
  CHECK(coning_model_derive(&coning_model_precession_damper, &p, &err) ==
            CONING_EINPUT,
        "I_x > 2 I");
  CHECK(strstr(err.msg, "parameters.I_x") != NULL, "%s", err.msg);
  craft(&p, 1.4, 0.05, 0.002, CONING_SC_DAMPER_PASSIVE);
  p.omega_d = 3.0;
  CHECK(coning_model_derive(&coning_model_precession_damper, &p, &err) ==
            CONING_EINPUT,
        "omega_d with passive");
  CHECK(strstr(err.msg, "drive: driven") != NULL, "%s", err.msg);
}

int main(void)
{
  CHECK(coning_model_precession_damper.noutputs <= 32, "keep(): outputs %zu",
        coning_model_precession_damper.noutputs);
  coning_init();
  test_locked();
  test_dragged();
  test_driven();
  test_unlock();
  test_rigid_limit();
  test_errors();
  return check_report("coning_sc_damper");
}
