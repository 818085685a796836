/* tests/despin_averaged_test.c -- the averaged despin model (seed 001 Eq.
 * 32, src/models/despin/despin_averaged.c): its Hamiltonian structure (Eq. 38d,
 * and the second-order terms), the integrals (35) and K, the torque drift
 * of Eq. (35), the transformation (33) and its inverse, and how good the
 * averaging is against the normal form (26) integrated directly at small
 * eps and mu: Eq. (32) as printed misses terms of its own order; with the
 * second-order terms the agreement is at the expected O(delta^3) level. */
#include <math.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>
#include "check.h"
#include "util.h"
#include "coning/despin.h"
#include "coning/despin_avg.h"

static void unused_util(void)
{
  (void)tcol;
  (void)tperiod;
  (void)tcase_integrate;
}

typedef struct {
  double *t, *y; /* samples x 4 */
  size_t n, cap;
} rec;

static int grab(double t, const double y[], size_t dim, void *vr)
{
  rec *r = vr;
  (void)dim;
  if (r->n >= r->cap) return CONING_STOP;
  r->t[r->n] = t;
  memcpy(r->y + 4 * r->n, y, 4 * sizeof *y);
  r->n++;
  return 0;
}

static int run(const coning_model *m, void *p, const double *y0, double t_end,
               double dt, rec *r, double *yend, coning_err *err)
{
  coning_integ_opts o;
  coning_integ_opts_default(&o);
  o.t_end = t_end;
  o.dt_out = dt;
  o.rtol = 1e-12;
  o.atol = 1e-14;
  coning_integ *w = coning_integ_alloc(m, p, &o, err);
  if (!w) return err->code;
  coning_integ_stats st;
  int rc = coning_integ_run(w, y0, r ? grab : NULL, r, yend, &st, err);
  coning_integ_free(w);
  return rc == CONING_STOP ? 0 : rc;
}

enum { CAP = 4000 };
static double ta[CAP], ya[4 * CAP], tn[CAP], yn_[4 * CAP];

int main(void)
{
  coning_init();
  unused_util();
  coning_err err;
  const coning_model *m = &coning_model_despin_averaged;
  coning_despin_avg_params p[2];
  for (int o = 0; o < 2; o++)
    CHECK_OK(coning_despin_avg_ref4(&p[o], CONING_DESPIN_REF4_EPS, o, &err),
             &err);

  /* ---- Hamiltonian structure: rates = Hamilton's equations of K ------- */
  /* central differences, h = 1e-6: truncation ~h^2 K''' ~ 1e-11, rounding
   * ~1e-16/h = 1e-10 on K ~ 0.1; bar 1e-8 */
  for (int o = 0; o < 2; o++) {
    const double y[4] = {0.98731, 0.10418, 0.8372, 2.1};
    double r[4];
    coning_despin_avg_rates(&p[o], y, r);
    const double h = 1e-6;
#define KH(L, x, y1) coning_despin_avg_hamiltonian(&p[o], L, x, y1)
    const double KL =
        (KH(y[0] + h, y[1], y[2]) - KH(y[0] - h, y[1], y[2])) / (2 * h);
    const double Kx =
        (KH(y[0], y[1] + h, y[2]) - KH(y[0], y[1] - h, y[2])) / (2 * h);
    const double Ky =
        (KH(y[0], y[1], y[2] + h) - KH(y[0], y[1], y[2] - h)) / (2 * h);
#undef KH
    CHECK_ABS(r[0], -Ky, 1e-8); /* dL1/dtau = -dK/dphi = -dK/dy1 */
    CHECK_ABS(r[1], Ky, 1e-8);  /* dx2/dtau = -dK/dalpha = +dK/dy1 */
    CHECK_ABS(r[2], KL - Kx, 1e-8);
    CHECK_ABS(r[3], KL + Kx, 1e-8);
  }
  /* Eq. (32) as printed: (32a) x1' = k x2 sqrt(1-x1^2) sin y1 gives
   * dL1/dtau = -k x1 x2 sin y1 (Eq. 34); (32c) */
  {
    const double L = 0.98731, x = 0.10418, y1 = 0.8372, x1 = sqrt(1 - L * L);
    const double y[4] = {L, x, y1, 0.0};
    double r[4];
    coning_despin_avg_rates(&p[0], y, r);
    const double k = p[0].g_r;
    CHECK_REL(r[0], -k * x1 * x * sin(y1), 1e-14);
    CHECK_REL(r[1], k * x1 * x * sin(y1), 1e-14);
    const double Lphi = 0.5 * (p[0].A / p[0].C + p[0].A / p[0].B - 2) * L + x;
    const double Lal = -(p[0].A + p[0].B1) / p[0].B1 * x + L;
    CHECK_REL(r[2], -(Lphi - Lal) + k * ((x / x1) * L + x1) * cos(y1), 1e-13);
    CHECK_REL(r[3], -(Lphi + Lal) + k * ((x / x1) * L - x1) * cos(y1), 1e-13);
  }

  /* ---- Appendix algorithm, Eq. (A3): Eq. (32) is the average of the
   * normal form (26) over the fast angle y2 = phi + alpha at fixed
   * (a, p_alpha, y1). Second method: the despin_normal right-hand side
   * sampled on a uniform y2 grid of 16 points (the trapezoid rule is exact
   * for the harmonics 1 of (26), so the average has only rounding error;
   * bar 1e-12 on rates ~1e-1). Checked at the Ref. 4 eps and at eps =
   * 0.004, mu = -0.002 on both sides of y1. */
  for (int cs = 0; cs < 2; cs++) {
    coning_despin_params d;
    const coning_model *mn = &coning_model_despin_normal;
    coning_params_defaults(mn->params, mn->nparams, &d);
    d.A = p[0].A, d.B = p[0].B, d.C = p[0].C, d.B1 = p[0].B1, d.P = p[0].P;
    d.H = p[0].H;
    if (cs == 1) d.B = d.C / (1.0 + 0.002), d.P = 0.004 * d.B1;
    d.torque = CONING_DESPIN_T_NONE;
    CHECK_OK(coning_model_derive(mn, &d, &err), &err);
    coning_despin_avg_params q;
    coning_params_defaults(m->params, m->nparams, &q);
    q.A = d.A, q.B = d.B, q.C = d.C, q.B1 = d.B1, q.P = d.P, q.H = d.H;
    q.order = CONING_DESPIN_AVG_PAPER;
    CHECK_OK(coning_despin_avg_derive(&q, &err), &err);
    const double th = 9.3721 * M_PI / 180.0, x2 = 0.10473;
    const double y1s[3] = {0.7311, -2.385, 3.0};
    for (int j = 0; j < 3; j++) {
      enum { NY = 16 };
      double avg[4] = {0, 0, 0, 0};
      for (int i = 0; i < NY; i++) {
        const double y2 = 2.0 * M_PI * i / NY;
        const double yn[4] = {sin(th), 0.5 * (y1s[j] + y2), x2,
                              0.5 * (y2 - y1s[j])};
        double f[4];
        CHECK(mn->rhs(0.0, yn, f, &d, NULL) == GSL_SUCCESS, "normal rhs");
        for (int k = 0; k < 4; k++)
          avg[k] += f[k] / (NY * q.tau_rate);
      }
      const double yb[4] = {cos(th), x2, y1s[j], 0.0};
      double r[4];
      coning_despin_avg_rates(&q, yb, r);
      /* dL1/dtau = -(a/L1) da/dtau (Eq. 34) */
      CHECK_ABS(r[0], -tan(th) * avg[CONING_DESPIN_N_A], 1e-12);
      CHECK_ABS(r[1], avg[CONING_DESPIN_N_P], 1e-12);
      CHECK_ABS(r[2], avg[CONING_DESPIN_N_PHI] - avg[CONING_DESPIN_N_ALPHA],
                1e-12);
      CHECK_ABS(r[3], avg[CONING_DESPIN_N_PHI] + avg[CONING_DESPIN_N_ALPHA],
                1e-12);
    }
  }

  /* ---- the second-order terms F + G cos y1 by a second method ---------
   * Lie series: with K = K0 + K1, K1_osc = h_a cos 2phi + h_b cos(phi +
   * alpha), and the generator W of coning/despin_avg.h, {K0, W} = -K1_osc
   * and the new Hamiltonian's second-order part is (1/2)<{K1_osc, W}>, the
   * average over y2 at fixed y1. Here the bracket is taken by central
   * differences of K1 and W in (L1, phi, x2, alpha) (h = 1e-5: truncation
   * ~h^2 ~1e-10, rounding ~1e-16/h ~1e-11 on K1, W ~0.1) and averaged on
   * a 32-point y2 grid (harmonics <= 2: exact); it must equal
   * hamiltonian(order 2) - hamiltonian(order 1) = F + G cos y1 (~1e-3).
   * Bar 1e-9. */
  {
    const coning_despin_avg_params *q = &p[1];
    const double nu = q->nu_a, gn = q->g_n;
#define K1F(c, ph, x, al)                                                      \
  (nu * (1 - (c) * (c)) * cos(2 * (ph)) -                                      \
   gn * (x)*sqrt(1 - (c) * (c)) * cos((ph) + (al)))
#define WF(c, ph, x, al)                                                       \
  (-nu * (1 - (c) * (c)) * sin(2 * (ph)) /                                     \
       (2 * coning_despin_avg_Lphi(q, c, x)) +                                 \
   gn * (x)*sqrt(1 - (c) * (c)) * sin((ph) + (al)) /                           \
       (coning_despin_avg_Lphi(q, c, x) + coning_despin_avg_Lalpha(q, c, x)))
    const double pts[2][3] = {{0.9890, 0.1056, 0.0}, {0.98731, 0.10418, 2.1}};
    for (int j = 0; j < 2; j++) {
      const double c = pts[j][0], x = pts[j][1], y1 = pts[j][2], h = 1e-5;
      enum { NY = 32 };
      double avg = 0.0;
      for (int i = 0; i < NY; i++) {
        const double y2 = 2.0 * M_PI * i / NY;
        const double ph = 0.5 * (y1 + y2), al = 0.5 * (y2 - y1);
        double dK[4], dW[4]; /* d/dc, d/dphi, d/dx, d/dalpha */
        const double zc[4] = {c, ph, x, al};
        for (int k = 0; k < 4; k++) {
          double zp[4], zm[4];
          memcpy(zp, zc, sizeof zp);
          memcpy(zm, zc, sizeof zm);
          zp[k] += h, zm[k] -= h;
          dK[k] = (K1F(zp[0], zp[1], zp[2], zp[3]) -
                   K1F(zm[0], zm[1], zm[2], zm[3])) /
                  (2 * h);
          dW[k] = (WF(zp[0], zp[1], zp[2], zp[3]) -
                   WF(zm[0], zm[1], zm[2], zm[3])) /
                  (2 * h);
        }
        /* {f, g} = f_q g_p - f_p g_q, q = (phi, alpha), p = (L1, x2) */
        avg += 0.5 *
               (dK[1] * dW[0] + dK[3] * dW[2] - dK[0] * dW[1] - dK[2] * dW[3]) /
               NY;
      }
#undef K1F
#undef WF
      const double F_G = coning_despin_avg_hamiltonian(&p[1], c, x, y1) -
                         coning_despin_avg_hamiltonian(&p[0], c, x, y1);
      printf("second order at (%.5f, %.5f, %.2f): F + G cos y1 = %.9e, Lie "
             "bracket average %.9e\n",
             c, x, y1, F_G, avg);
      CHECK_ABS(F_G, avg, 1e-9);
      CHECK(fabs(F_G) > 1e-5, "second-order terms are not negligible: %g", F_G);
    }
  }

  /* ---- integrals C* (35) and K (38d) along a run, both orders -------- */
  for (int o = 0; o < 2; o++) {
    const double y0[4] = {0.9890, 0.1056, 0.0, 0.0};
    double y[4];
    CHECK_OK(run(m, &p[o], y0, 200.0, 0, NULL, y, &err), &err);
    /* rk8pd at rtol 1e-12 over ~10 long periods: drift ~1e-12 */
    CHECK_ABS(y[0] + y[1], y0[0] + y0[1], 1e-11);
    CHECK_ABS(coning_despin_avg_hamiltonian(&p[o], y[0], y[1], y[2]),
              coning_despin_avg_hamiltonian(&p[o], y0[0], y0[1], y0[2]), 1e-11);
  }
  /* Eq. (35) with T = -1.25 ft-lb (Fig. 9): C* + (T/H) t */
  {
    coning_despin_avg_params q = p[1];
    q.T_alpha = -1.25 * CONING_FT_LBF;
    q.t_on = 10.0;
    q.t_off = 60.0;
    const double y0[4] = {0.9890, 0.1056, 0.0, 0.0};
    double y[4];
    CHECK_OK(run(m, &q, y0, 80.0, 0, NULL, y, &err), &err);
    CHECK_ABS(y[0] + y[1], 1.0946 + q.T_alpha * 50.0 / q.H, 1e-11);
  }

  /* ---- transformation (33): inverse and round trip -------------------- */
  {
    const double yb[4] = {0.98731, 0.10418, 0.8372, 2.1};
    double yn[4], yb2[4];
    coning_despin_avg_to_normal(&p[1], yb, yn);
    CHECK_OK(coning_despin_avg_from_normal(&p[1], yn, yb2, &err), &err);
    for (int i = 0; i < 4; i++)
      CHECK_ABS(yb2[i], yb[i], 1e-12);
    /* the transformation is O(eps): theta moves by ~eps (2-mu) A/(2C) x2
     * cos(theta)/(Lphi + Lalpha) ~ 0.05 rad at eps = 0.38 */
    const double dth = asin(yn[CONING_DESPIN_N_A]) - acos(yb[0]);
    CHECK(fabs(dth) > 1e-3 && fabs(dth) < 0.2, "Eq. (33) shift %g rad", dth);
  }

  /* ---- averaging accuracy: eps = 0.004, mu = -0.002 ------------------- */
  /* The normal form (despin_normal, Eq. 26) from a near-resonant state,
   * against each averaged system started from the inverse transform and
   * mapped back through Eq. (33). Over 500 s (tau = 3000) a prototype
   * (numpy/scipy, same equations) gave max |cos(theta) error| 7.1e-4 for
   * Eq. (32) as printed -- as large as the whole motion, 7.3e-4 -- and
   * 1.25e-6 with the second-order terms. */
  {
    const double eps = 0.004, mu = -0.002, C = 275.0 * CONING_SLUG_FT2;
    coning_despin_avg_params q[2];
    coning_despin_params d;
    const coning_model *mn = &coning_model_despin_normal;
    coning_params_defaults(mn->params, mn->nparams, &d);
    d.A = 300.0 * CONING_SLUG_FT2;
    d.C = C;
    d.B = C / (1.0 - mu);
    d.B1 = 50.0 * CONING_SLUG_FT2;
    d.P = eps * d.B1;
    d.H = 1800.0 * CONING_SLUG_FT2;
    d.torque = CONING_DESPIN_T_NONE;
    CHECK_OK(coning_model_derive(mn, &d, &err), &err);
    for (int o = 0; o < 2; o++) {
      coning_params_defaults(m->params, m->nparams, &q[o]);
      q[o].A = d.A, q[o].B = d.B, q[o].C = d.C, q[o].B1 = d.B1, q[o].P = d.P;
      q[o].H = d.H;
      q[o].order = o;
      CHECK_OK(coning_despin_avg_derive(&q[o], &err), &err);
    }
    const double c0 = cos(9.0 * M_PI / 180.0);
    const double p0 = (1.0 - q[0].sig1) * c0 / (2.0 + q[0].beta); /* Eq. 27 */
    const double y0n[4] = {sqrt(1 - c0 * c0), 0.3, p0, 0.3};
    rec rn = {tn, yn_, 0, CAP};
    CHECK_OK(run(mn, &d, y0n, 500.0, 0.25, &rn, NULL, &err), &err);
    double range = 0.0, cmin = INFINITY, cmax = -INFINITY;
    for (size_t i = 0; i < rn.n; i++) {
      const double a = yn_[4 * i];
      cmin = fmin(cmin, sqrt(1 - a * a)), cmax = fmax(cmax, sqrt(1 - a * a));
    }
    range = cmax - cmin;
    double emax[2] = {0, 0};
    for (int o = 0; o < 2; o++) {
      double yb0[4];
      CHECK_OK(coning_despin_avg_from_normal(&q[o], y0n, yb0, &err), &err);
      rec ra = {ta, ya, 0, CAP};
      CHECK_OK(run(m, &q[o], yb0, 500.0, 0.25, &ra, NULL, &err), &err);
      CHECK(ra.n == rn.n, "same samples %zu %zu", ra.n, rn.n);
      for (size_t i = 0; i < ra.n && i < rn.n; i++) {
        double yy[4];
        coning_despin_avg_to_normal(&q[o], ya + 4 * i, yy);
        const double ca = sqrt(1 - gsl_pow_2(yy[CONING_DESPIN_N_A]));
        const double cn = sqrt(1 - gsl_pow_2(yn_[4 * i]));
        emax[o] = fmax(emax[o], fabs(ca - cn));
      }
    }
    printf("averaging at eps %g mu %g: range %.3e, error paper %.3e, second "
           "%.3e\n",
           eps, mu, range, emax[0], emax[1]);
    CHECK_ABS(range, 7.33e-4, 0.1e-4);
    /* Eq. (32) alone: an error of the size of the motion itself */
    CHECK(emax[0] > 0.5 * range, "Eq. (32) error %g vs range %g", emax[0],
          range);
    /* with the second-order terms: O(delta^3) ~ 1e-6 (prototype 1.25e-6) */
    CHECK(emax[1] < 5e-6 && emax[1] < 0.01 * range,
          "second-order averaging error %g vs range %g", emax[1], range);
  }

  /* ---- decks: init through Eq. (33), errors ----------------------------- */
  {
    static const char deck[] =
        "model: despin_averaged\n"
        "parameters:\n"
        "  A: \"300 slug ft^2\"\n  B: \"250 slug ft^2\"\n"
        "  C: \"275 slug ft^2\"\n  B1: \"50 slug ft^2\"\n"
        "  P: \"19.125 slug ft^2\"\n  H: \"1800 slug ft^2/s\"\n"
        "  order: second\n"
        "initial:\n  start: normal\n  L1: 0.9890\n  x2: 0.1056\n"
        "  y1: \"20 deg\"\n  y2: \"40 deg\"\n"
        "analysis: simulate\n"
        "run:\n  t_end: \"1 s\"\n";
    tcase t;
    CHECK(tcase_open(&t, deck) == 0, "deck: %s", t.err.msg);
    if (t.c.p) {
      double yb[4], yn[4];
      CHECK_OK(m->init(t.c.p, yb, &err), &err);
      coning_despin_avg_to_normal(t.c.p, yb, yn);
      CHECK_ABS(sqrt(1 - yn[0] * yn[0]), 0.9890, 1e-12);
      CHECK_ABS(yn[2], 0.1056, 1e-12);
      CHECK_ABS(remainder(yn[1] - yn[3] - 20 * M_PI / 180, 2 * M_PI), 0, 1e-12);
      const coning_despin_avg_params *pp = t.c.p;
      CHECK_REL(pp->eps, CONING_DESPIN_REF4_EPS, 1e-12);
      CHECK_REL(pp->mu, -0.1, 1e-12);
    }
    tcase_close(&t);
    char bad[sizeof deck + 64];
    snprintf(bad, sizeof bad, "%s", deck);
    char *l1 = strstr(bad, "L1: 0.9890");
    memcpy(l1, "L1: 1.0000", 10);
    CHECK(tcase_open(&t, bad) != 0 && strstr(t.err.msg, "initial.L1"),
          "L1 = 1 refused: %s", t.err.msg);
    tcase_close(&t);
    /* near_resonance is the T = 0 theory: a torque is refused */
    static const char tdeck[] =
        "model: despin_averaged\n"
        "parameters:\n"
        "  A: \"300 slug ft^2\"\n  B: \"250 slug ft^2\"\n"
        "  C: \"275 slug ft^2\"\n  B1: \"50 slug ft^2\"\n"
        "  P: \"19.125 slug ft^2\"\n  H: \"1800 slug ft^2/s\"\n"
        "  T_alpha: \"-1.25 ft lbf\"\n"
        "analysis: near_resonance\n"
        "run:\n  t_end: \"1 s\"\n";
    CHECK(tcase_open(&t, tdeck) != 0 &&
              strstr(t.err.msg, "parameters.T_alpha: near_resonance is the "
                                "T = 0 theory"),
          "torque refused by near_resonance: %s", t.err.msg);
    tcase_close(&t);
    /* and so is B = C (no resonant term) */
    snprintf(bad, sizeof bad, "%s", tdeck);
    memcpy(strstr(bad, "250 slug"), "275 slug", 8);
    char *tl = strstr(bad, "  T_alpha");
    memmove(tl, strchr(tl, '\n') + 1, strlen(strchr(tl, '\n') + 1) + 1);
    CHECK(tcase_open(&t, bad) != 0 &&
              strstr(t.err.msg, "parameters.P: near_resonance needs eps mu"),
          "B = C refused by near_resonance: %s", t.err.msg);
    tcase_close(&t);
  }
  return check_report("despin_averaged");
}
