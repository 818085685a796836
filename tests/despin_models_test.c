/* tests/despin_models_test.c -- the four despin models of seed 001:
 * despin_exact (Eqs. 1-17) against the independent body-rate formulation
 * despin_body, invariants |H| and energy (Eq. 17), the work-energy balance
 * under motor torque, the spun-up relative equilibrium, the first-order
 * model (Eqs. 20-21) and the normal form (Eq. 26): their mutual agreement
 * and their O(eps^2) error against the exact model. */
#include <math.h>
#include <string.h>
#include <gsl/gsl_math.h>
#include "check.h"
#include "util.h"

/* util.h helpers this test does not use */
static void unused_util(void)
{
  (void)tcol;
  (void)tperiod;
  (void)tcase_integrate;
}
#include "coning/despin.h"
#include "coning/despin_avg.h"
#include "models/despin/despin_impl.h"

/* Integrate model m from y (in place) to t_end with rk8pd. */
static int integ(const coning_model *m, coning_despin_params *p, double *y,
                 double t_end, double rtol, coning_err *err)
{
  coning_integ_opts o;
  coning_integ_opts_default(&o);
  o.t_end = t_end;
  o.rtol = rtol;
  o.atol = rtol * 1e-2;
  o.dt_out = 0;
  coning_integ *w = coning_integ_alloc(m, p, &o, err);
  if (!w) return err->code;
  coning_integ_stats st;
  int rc = coning_integ_run(w, y, NULL, NULL, y, &st, err);
  coning_integ_free(w);
  return rc;
}

/* A near-resonant state of the Ref. 4 spacecraft (001 Sec. VI): theta
 * 8.5 deg, p_alpha 0.1056, generic phases (high-entropy values). */
static void near_res(coning_despin_params *p, double eps, coning_err *err)
{
  coning_despin_ref4(p, eps, err);
  p->start = CONING_DESPIN_START_ANGLES;
  p->theta0 = 8.5 * M_PI / 180;
  p->phi0 = 0.3172;
  p->alpha0 = 0.2385;
  p->psi0 = 0.1234;
  p->P_alpha0 = 0.1056 * p->H;
  coning_despin_derive(p, err);
}

static double dist6(const double *a, const double *b)
{
  /* H and P_alpha in N m s, alpha in rad scaled by |H| */
  double s = 0, H = sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  for (int i = 0; i < 5; i++) {
    double d = a[i] - b[i];
    if (i == CONING_DESPIN_ALPHA) d *= H;
    s += d * d;
  }
  return sqrt(s) / H;
}

static void test_exact_vs_body(void)
{
  coning_despin_params p;
  coning_err err;
  near_res(&p, 0.4, &err);
  p.torque = CONING_DESPIN_T_CONSTANT; /* exercise Eq. (16)'s T_alpha too */
  p.T_alpha = -2.385 * CONING_FT_LBF;
  double y[6], yb[14], ye[6];
  CHECK_OK(coning_despin_initial(&p, y, &err), &err);
  coning_despin_to_body(&p, y, yb);
  /* round trip of the conversions */
  coning_despin_from_body(&p, yb, ye);
  for (int i = 0; i < 6; i++)
    CHECK_ABS(ye[i], y[i], 1e-9 * p.H);
  const double E0 = coning_despin_energy(&p, y);
  double ob[13];
  coning_model_despin_body.output(0, yb, &p, NULL, ob);
  /* Eq. (17) against Eq. (5) from body rates: two algebraic routes */
  CHECK_REL(ob[8], E0, 1e-13);
  CHECK_OK(integ(&coning_model_despin_exact, &p, y, 40.0, 1e-12, &err), &err);
  CHECK_OK(integ(&coning_model_despin_body, &p, yb, 40.0, 1e-12, &err), &err);
  coning_despin_from_body(&p, yb, ye);
  /* two independent formulations, rtol 1e-12 over ~30 nutation cycles:
   * measured 7.6e-13 when added; 1e-8 leaves margin for step noise */
  CHECK(dist6(y, ye) < 1e-8, "exact vs body: %.3g", dist6(y, ye));
  /* attitude: theta from H (Eq. 25) vs from the integrated DCM; psi from
   * its ODE vs from the DCM */
  coning_model_despin_body.output(40.0, yb, &p, NULL, ob);
  CHECK_ABS(coning_despin_theta(y), ob[0], 1e-8);
  CHECK_ABS(remainder(y[CONING_DESPIN_PSI] - ob[9], 2 * M_PI), 0.0, 1e-7);
  CHECK(ob[12] < 1e-9, "DCM orthogonality drift %.3g", ob[12]);
  /* relative rate: Eq. (7) helper vs the body state */
  CHECK_ABS(coning_despin_Omega(&p, y), yb[CONING_DESPIN_B_OMEGA], 1e-8);
}

static void test_invariants(void)
{
  coning_despin_params p;
  coning_err err;
  near_res(&p, 0.4, &err);
  double y[6], yb[14];
  coning_despin_initial(&p, y, &err);
  coning_despin_to_body(&p, y, yb);
  const double E0 = coning_despin_energy(&p, y);
  CHECK_OK(integ(&coning_model_despin_exact, &p, y, 200.0, 1e-12, &err), &err);
  CHECK_OK(integ(&coning_model_despin_body, &p, yb, 200.0, 1e-12, &err), &err);
  const double Hm = sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2]);
  /* torque-free: |H| and energy (Eq. 17) invariants; issue bar 1e-10
   * (measured 2e-16 for |H|, 2e-14 for energy over 200 s) */
  CHECK_REL(Hm, p.H, 1e-10);
  CHECK_REL(coning_despin_energy(&p, y), E0, 1e-10);
  double ob[13];
  coning_model_despin_body.output(200.0, yb, &p, NULL, ob);
  CHECK_REL(ob[7], p.H, 1e-10);
  CHECK_REL(ob[8], E0, 1e-10);
}

/* Work-energy: with motor torque, dE/dt = T_alpha Omega (the motor does
 * work on the relative rotation only). Integrated by the trapezoid rule on
 * a 0.002 s grid: error ~ (dt^2/12) |(T Omega)''| t, with Omega oscillating
 * at ~3 rad/s with amplitude ~1 rad/s, ~2e-4 J of dE ~ 150 J (measured
 * relative difference 5e-8). */
typedef struct {
  coning_despin_params *p;
  double W, t0, f0;
  int have;
} work_ctx;

static int work_cb(double t, const double y[], size_t dim, void *vc)
{
  work_ctx *w = vc;
  (void)dim;
  /* the constant law holds no switching state: NULL stands for it */
  const double f =
      coning_despin_torque(w->p, NULL, t) * coning_despin_Omega(w->p, y);
  if (w->have) w->W += 0.5 * (f + w->f0) * (t - w->t0);
  w->t0 = t, w->f0 = f, w->have = 1;
  return 0;
}

static void test_work(void)
{
  coning_despin_params p;
  coning_err err;
  near_res(&p, 0.4, &err);
  p.torque = CONING_DESPIN_T_CONSTANT;
  p.T_alpha = -3.1 * CONING_FT_LBF;
  p.t_on = 0.0;
  double y[6];
  coning_despin_initial(&p, y, &err);
  const double E0 = coning_despin_energy(&p, y);
  coning_integ_opts o;
  coning_integ_opts_default(&o);
  o.t_end = 20.0;
  o.dt_out = 0.002;
  o.rtol = 1e-12;
  work_ctx w = {&p, 0, 0, 0, 0};
  coning_integ *iw =
      coning_integ_alloc(&coning_model_despin_exact, &p, &o, &err);
  coning_integ_stats st;
  CHECK_OK(coning_integ_run(iw, y, work_cb, &w, y, &st, &err), &err);
  coning_integ_free(iw);
  const double dE = coning_despin_energy(&p, y) - E0;
  CHECK(fabs(dE) > 10.0, "torque did work: dE = %g J", dE);
  CHECK_REL(dE, w.W, 1e-5);
  CHECK_REL(sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2]), p.H, 1e-10);
}

static void test_spun_up(void)
{
  coning_despin_params p;
  coning_err err;
  coning_despin_ref4(&p, 0.4, &err);
  /* the locked state is a relative equilibrium only where the platform
   * feels no torque, omega2 c(alpha) + omega3 s(alpha) = 0 (Eq. 16): alpha0
   * a multiple of pi/2; the energy minimum (C > B) is alpha0 = 0 or pi */
  p.alpha0 = M_PI;
  double y[6], y0[6];
  CHECK_OK(coning_despin_initial(&p, y, &err), &err);
  memcpy(y0, y, sizeof y);
  /* Omega = 0 by construction (Eq. 7) */
  CHECK_ABS(coning_despin_Omega(&p, y), 0.0, 1e-12);
  /* locked rotation about the major principal axis: at alpha = 0 the
   * inertia of Eq. (1) couples x1 and x3 only, tan(2 theta) =
   * 2P/(A + B1 - C) */
  coning_despin_params q = p;
  q.alpha0 = 0;
  double yq[6];
  coning_despin_initial(&q, yq, &err);
  CHECK_ABS(coning_despin_theta(yq), 0.5 * atan(2 * q.P / (q.A + q.B1 - q.C)),
            1e-12);
  /* relative equilibrium: stays put (rk8pd, 1e-12) */
  CHECK_OK(integ(&coning_model_despin_exact, &p, y, 30.0, 1e-12, &err), &err);
  CHECK_ABS(coning_despin_theta(y), coning_despin_theta(y0), 1e-8);
  CHECK_ABS(y[CONING_DESPIN_ALPHA], y0[CONING_DESPIN_ALPHA], 1e-8);
  /* Omega0 round trip through the linear solve for P_alpha */
  p.start = CONING_DESPIN_START_ANGLES;
  p.theta0 = 0.1385, p.phi0 = 1.2, p.alpha0 = -0.4, p.Omega0 = -0.8123;
  coning_despin_initial(&p, y, &err);
  CHECK_ABS(coning_despin_Omega(&p, y), -0.8123, 1e-12);
}

/* One comparison at eps: first-order and normal-form models against the
 * exact one over 10 s from a near-resonant state; returns the error. */
static double err_at(double eps, double *nf_vs_fo, double *nf_vs_ex)
{
  coning_despin_params p;
  coning_err err;
  near_res(&p, eps, &err);
  double y[6], yf[6], yn[4], yfn[4];
  coning_despin_initial(&p, y, &err);
  memcpy(yf, y, sizeof y);
  coning_despin_to_normal(&p, y, yn);
  integ(&coning_model_despin_exact, &p, y, 10.0, 1e-12, &err);
  integ(&coning_model_despin_first_order, &p, yf, 10.0, 1e-12, &err);
  integ(&coning_model_despin_normal, &p, yn, 10.0, 1e-12, &err);
  coning_despin_to_normal(&p, yf, yfn);
  double d = 0;
  for (int i = 0; i < 4; i++)
    d = fmax(d, fabs(remainder(yn[i] - yfn[i],
                               i == 1 || i == 3 ? 2 * M_PI : INFINITY)));
  *nf_vs_fo = d;
  /* normal form against exact, in normal-form variables (angles wrapped;
   * p_alpha and a are O(0.1)) */
  double yen[4], de = 0;
  coning_despin_to_normal(&p, y, yen);
  for (int i = 0; i < 4; i++)
    de = fmax(de, fabs(remainder(yn[i] - yen[i],
                                 i == 1 || i == 3 ? 2 * M_PI : INFINITY)));
  *nf_vs_ex = de;
  return dist6(y, yf);
}

static void test_orders(void)
{
  double d1, d2, d3, n1, n2, n3;
  const double e1 = err_at(0.01, &d1, &n1);
  const double e2 = err_at(0.005, &d2, &n2);
  const double e3 = err_at(0.0025, &d3, &n3);
  /* the normal form is Eqs. (20)-(21) in other variables (no further
   * approximation): agreement to integration tolerance (measured ~1e-12;
   * 1e-8 bar). With the OCR's "+mu" sign in Eq. (26a) it is 0.13-0.30. */
  CHECK(d1 < 1e-8 && d2 < 1e-8 && d3 < 1e-8,
        "normal vs first order: %.3g "
        "%.3g %.3g",
        d1, d2, d3);
  /* O(eps^2): halving eps divides the error by ~4. Measured errors at
   * eps = 0.04 ... 0.00125: 7.8e-3, 2.4e-3, 6.7e-4, 1.7e-4, 4.5e-5,
   * 1.1e-5 (ratios 3.24, 3.63, 3.82, 3.91, 3.96 -> 4). At 0.01, 0.005,
   * 0.0025 the bounds 3.5-4.5 would fail for O(eps) (ratio 2) or
   * O(eps^3) (ratio 8). */
  CHECK(e2 > 0 && e1 / e2 > 3.5 && e1 / e2 < 4.5, "ratio %.3g", e1 / e2);
  CHECK(e3 > 0 && e2 / e3 > 3.5 && e2 / e3 < 4.5, "ratio %.3g", e2 / e3);
  /* the normal form against exact directly: same order */
  CHECK(n2 > 0 && n1 / n2 > 3.5 && n1 / n2 < 4.5, "nf ratio %.3g", n1 / n2);
  CHECK(n3 > 0 && n2 / n3 > 3.5 && n2 / n3 < 4.5, "nf ratio %.3g", n2 / n3);
}

static void test_torque_laws(void)
{
  coning_despin_params p;
  coning_err err;
  coning_despin_ref4(&p, 0.4, &err);
  p.torque = CONING_DESPIN_T_TABLE;
  const double tt[] = {1.0, 2.5, 4.0}, TT[] = {-2.0, -1.0, 0.5};
  memcpy(p.tab_t, tt, sizeof tt), memcpy(p.tab_T, TT, sizeof TT);
  p.ntab_t = p.ntab_T = 3;
  CHECK_OK(coning_despin_derive(&p, &err), &err);
  coning_despin_sw sw; /* the run-time state the models keep in their ws */
  coning_despin_sw_reset(&sw);
  CHECK_ABS(coning_despin_torque(&p, &sw, 0.5), 0.0, 0);
  CHECK_ABS(coning_despin_torque(&p, &sw, 2.0), -2.0, 0); /* hold */
  CHECK_ABS(coning_despin_torque(&p, &sw, 9.0), 0.5, 0);
  CHECK_ABS(coning_despin_next_event(&p, &sw, 1.0), 2.5, 0);
  p.tab_linear = 1;
  CHECK_ABS(coning_despin_torque(&p, &sw, 1.75), -1.5, 1e-15); /* linear */
  p.torque = CONING_DESPIN_T_CONSTANT;
  p.T_alpha = -1.7, p.t_on = 3, p.t_off = 5;
  CHECK_ABS(coning_despin_torque(&p, &sw, 2.9), 0.0, 0);
  CHECK_ABS(coning_despin_torque(&p, &sw, 3.0), -1.7, 0);
  CHECK_ABS(coning_despin_torque(&p, &sw, 5.0), 0.0, 0);
  CHECK_ABS(coning_despin_next_event(&p, &sw, 3.0), 5.0, 0);
  p.torque = CONING_DESPIN_T_ESCAPE;
  p.sw_t0 = 10, p.sw_rev = 4, p.sw_dt = 0.5, p.t_on = 0, p.t_off = INFINITY;
  CHECK_ABS(coning_despin_torque(&p, &sw, 9.0), -1.7, 0);
  CHECK_ABS(coning_despin_torque(&p, &sw, 12.0), 1.7, 0); /* reversed */
  CHECK_ABS(coning_despin_next_event(&p, &sw, 10.2), 10.5, 1e-12);
  sw.on = 0;
  CHECK_ABS(coning_despin_torque(&p, &sw, 15.0), 0.0, 0);
  /* despun latch: on while the filtered P_alpha is positive, off for good
   * once it reaches 0 (T_alpha < 0) */
  p.torque = CONING_DESPIN_T_CONSTANT, p.sw_stop = 1, p.t_on = 0;
  p.t_off = INFINITY;
  coning_despin_sw_reset(&sw);
  double ys[6] = {p.H, 0, 0, 0, 0.3 * p.H, 0};
  coning_despin_switch(&p, &sw, 0.0, ys);
  CHECK_ABS(coning_despin_torque(&p, &sw, 0.01), -1.7, 0);
  CHECK_ABS(coning_despin_next_event(&p, &sw, 0.0), 0.5, 1e-12); /* sw_dt */
  ys[CONING_DESPIN_PALPHA] = -0.01 * p.H;
  for (int k = 1; k <= 200; k++)
    coning_despin_switch(&p, &sw, 0.5 * k, ys);
  CHECK_ABS(coning_despin_torque(&p, &sw, 100.0), 0.0, 0);
  ys[CONING_DESPIN_PALPHA] = 0.3 * p.H; /* latched: stays off */
  for (int k = 201; k <= 400; k++)
    coning_despin_switch(&p, &sw, 0.5 * k, ys);
  CHECK_ABS(coning_despin_torque(&p, &sw, 200.0), 0.0, 0);
}

/* The y1rate switching signal (A/H)(phi-dot - alpha-dot) from Eqs. (7),
 * (13), (25) against a central difference of y1 = phi - alpha along an
 * integrated exact trajectory. */
static void test_y1rate(void)
{
  coning_despin_params p;
  coning_err err;
  CHECK_OK(coning_despin_ref4(&p, 0.4, &err), &err);
  p.start = CONING_DESPIN_START_ANGLES, p.theta0 = 0.1385, p.phi0 = 0.7;
  p.Omega0 = -1.2;
  CHECK_OK(coning_despin_derive(&p, &err), &err);
  double y0[6], ya[6], yb[6];
  CHECK_OK(coning_despin_initial(&p, y0, &err), &err);
  const double h = 1e-3;
  coning_integ_opts o;
  coning_integ_opts_default(&o);
  o.rtol = 1e-13, o.atol = 1e-13;
  o.t_end = h;
  coning_integ *w =
      coning_integ_alloc(&coning_model_despin_exact, &p, &o, &err);
  CHECK(w != NULL, "%s", err.msg);
  if (!w) return;
  CHECK_OK(coning_integ_run(w, y0, NULL, NULL, ya, NULL, &err), &err);
  coning_integ_free(w);
  o.t_end = 2 * h;
  w = coning_integ_alloc(&coning_model_despin_exact, &p, &o, &err);
  CHECK(w != NULL, "%s", err.msg);
  if (!w) return;
  CHECK_OK(coning_integ_run(w, y0, NULL, NULL, yb, NULL, &err), &err);
  coning_integ_free(w);
  /* central difference about t = h from y(0) and y(2h) */
  const double dy1 = remainder((coning_despin_phi(yb) - yb[3]) -
                                   (coning_despin_phi(y0) - y0[3]),
                               2 * M_PI);
  /* central difference: error ~ h^2 y1_ttt/6, with y1 rates of a few rad/s
   * about 1e-6 relative -- bar 1e-4 */
  CHECK_REL(coning_despin_y1rate(&p, ya), (p.A / p.H) * dy1 / (2 * h), 1e-4);
  /* the averaged state (Eq. 33 inverted) maps back onto the normal-form
   * state through Eq. (33) itself; the Newton solve stops at 16 ulp */
  double yb4[4], ynb[4], yn[4];
  CHECK(coning_despin_to_averaged(&p, ya, yb4) == CONING_OK, "%s",
        "to_averaged failed");
  coning_despin_avg_params q;
  CHECK_OK(coning_despin_avg_ref4(&q, 0.4, CONING_DESPIN_AVG_PAPER, &err),
           &err);
  coning_despin_avg_to_normal(&q, yb4, ynb);
  coning_despin_to_normal(&p, ya, yn);
  for (int i = 0; i < 4; i++)
    CHECK_ABS(remainder(ynb[i] - yn[i], 2 * M_PI), 0.0, 1e-10);
  CHECK(isfinite(coning_despin_ydot_avg(&p, ya)), "ydot_avg %g",
        coning_despin_ydot_avg(&p, ya));
  /* theta = 0: phi undefined */
  double yz[6] = {p.H, 0, 0, 0, 0.1 * p.H, 0};
  CHECK(isnan(coning_despin_y1rate(&p, yz)), "theta = 0 gives %g",
        coning_despin_y1rate(&p, yz));
}

static void test_errors(void)
{
  coning_despin_params p;
  coning_err err;
  coning_despin_ref4(&p, 0.4, &err);
  p.P = 60.0 * CONING_SLUG_FT2; /* P^2/B1 = 72 slug ft^2 < 250: fine */
  CHECK(coning_despin_derive(&p, &err) == CONING_OK, "%s", err.msg);
  p.P = 120.0 * CONING_SLUG_FT2; /* 288 > min(B, C) */
  CHECK(coning_despin_derive(&p, &err) == CONING_EINPUT &&
            strstr(err.msg, "parameters.P"),
        "%s", err.msg);
  coning_despin_ref4(&p, 0.4, &err);
  p.A = 600 * CONING_SLUG_FT2;
  CHECK(coning_despin_derive(&p, &err) == CONING_EINPUT &&
            strstr(err.msg, "triangle"),
        "%s", err.msg);
  /* B1 too large for the bodies to exist: A + B1 = 550 > B + C = 525
   * (rotor A1 < A2 + A3 <= B + C - B1), and B1 = 560 > 2 min(B, C) with a
   * small A (platform B1 <= 2 B3 < 2 B); B1 = 260 > B with A = 30 is
   * physical (B3 >= 130, A2 + D <= 120) and accepted */
  coning_despin_ref4(&p, 0.4, &err);
  p.B1 = 250 * CONING_SLUG_FT2;
  CHECK(coning_despin_derive(&p, &err) == CONING_EINPUT &&
            strstr(err.msg, "parameters.B1") && strstr(err.msg, "A + B1"),
        "%s", err.msg);
  p.A = 30 * CONING_SLUG_FT2, p.B1 = 560 * CONING_SLUG_FT2;
  CHECK(coning_despin_derive(&p, &err) == CONING_EINPUT &&
            strstr(err.msg, "parameters.B1"),
        "%s", err.msg);
  p.B1 = 260 * CONING_SLUG_FT2;
  CHECK(coning_despin_derive(&p, &err) == CONING_OK, "%s", err.msg);
  coning_despin_ref4(&p, 0.4, &err);
  p.B2 = 20 * CONING_SLUG_FT2; /* B1 = 50 > 2 B2 (P^2 = 400 < B1 B2) */
  CHECK(coning_despin_derive(&p, &err) == CONING_EINPUT &&
            strstr(err.msg, "2 B2"),
        "%s", err.msg);
  coning_despin_ref4(&p, 0.4, &err);
  p.B2 = 200 * CONING_SLUG_FT2; /* A2 = 50, A3 = 75 < A1 = 300 */
  CHECK(coning_despin_derive(&p, &err) == CONING_EINPUT &&
            strstr(err.msg, "A1"),
        "%s", err.msg);
  p.B2 = 5 * CONING_SLUG_FT2; /* P^2 = 400 > B1 B2 = 250 (slug ft^2)^2 */
  CHECK(coning_despin_derive(&p, &err) == CONING_EINPUT &&
            strstr(err.msg, "platform inertia"),
        "%s", err.msg);
  coning_despin_ref4(&p, 0.4, &err);
  p.torque = CONING_DESPIN_T_TABLE;
  p.ntab_t = 2, p.ntab_T = 1;
  CHECK(coning_despin_derive(&p, &err) == CONING_EINPUT &&
            strstr(err.msg, "table_T"),
        "%s", err.msg);
  coning_despin_ref4(&p, 0.4, &err);
  p.t_on = 5, p.t_off = 2;
  CHECK(coning_despin_derive(&p, &err) == CONING_EINPUT &&
            strstr(err.msg, "t_off"),
        "%s", err.msg);
  /* the normal form is singular at theta = 0 */
  coning_despin_ref4(&p, 0.4, &err);
  p.start = CONING_DESPIN_START_ANGLES;
  p.theta0 = 0;
  double yn[4];
  CHECK(coning_model_despin_normal.init(&p, yn, &err) == CONING_EINPUT &&
            strstr(err.msg, "theta0"),
        "%s", err.msg);
  /* through a deck: units and the binder */
  tcase t;
  int rc = tcase_open(&t, "model: despin_exact\n"
                          "parameters: {A: \"300 slug ft^2\", B: \"250 slug "
                          "ft^2\", C: \"275 slug ft^2\", B1: \"50 slug ft^2\","
                          " P: \"20 slug ft^2\", H: \"1800 slug ft^2/s\","
                          " torque: constant, T_alpha: \"-1.25 ft-lb\"}\n");
  CHECK(rc == 0, "deck: %s", t.err.msg);
  if (rc == 0) {
    const coning_despin_params *q = t.c.p;
    /* udunits2's slug differs from lbf s^2/ft (g = 9.80665) by 2e-7 */
    CHECK_REL(q->A, 300 * CONING_SLUG_FT2, 1e-6);
    CHECK_REL(q->T_alpha, -1.25 * CONING_FT_LBF, 1e-6);
    CHECK_REL(q->eps, 0.4, 1e-12); /* same unit both: exact ratio */
  }
  tcase_close(&t);
  rc = tcase_open(&t, "model: despin_exact\n"
                      "parameters: {A: 300, B: 250, C: 275, B1: 50, P: 20,"
                      " H: \"1800 kg m^2\"}\n");
  CHECK(rc != 0 && strstr(t.err.msg, "H"), "bad H unit: %s", t.err.msg);
  tcase_close(&t);
}

static void test_tables(void)
{
  /* every table entry filled (the arrays are sized by macros) */
  for (size_t i = 0; i < CONING_DESPIN_NPARAM; i++)
    CHECK(coning_despin_param_tab[i].key && coning_despin_param_tab[i].doc,
          "param %zu", i);
  for (size_t i = 0; i < CONING_DESPIN_NDERIVED; i++)
    CHECK(coning_despin_derived_tab[i].name != NULL, "derived %zu", i);
  for (size_t i = 0; i < CONING_DESPIN_NOUT; i++)
    CHECK(coning_despin_out_tab[i].name != NULL, "output %zu", i);
  CHECK(coning_model_find("despin_exact") == &coning_model_despin_exact, "reg");
  CHECK(coning_model_find("despin_normal") == &coning_model_despin_normal,
        "reg");
}

int main(void)
{
  coning_init();
  unused_util();
  test_tables();
  test_exact_vs_body();
  test_invariants();
  test_work();
  test_spun_up();
  test_orders();
  test_torque_laws();
  test_y1rate();
  test_errors();
  return check_report("despin_models");
}
