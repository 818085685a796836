/* tests/despin_theory_test.c -- near-resonant motion for zero torque (seed
 * 001 Sec. VI, src/analysis/despin/despin_theory.c): integrals (35), (37)-(38),
 * the quartic (42) and its roots, the elliptic solutions (43)/(44) against
 * direct integration of Eq. (32), the Fig. 7 classification, and the
 * printed acceptance numbers -- those the equations reproduce are asserted
 * as printed; for the others the test asserts what the equations give and
 * the evidence for the cause of the difference (docs/despin-averaging.md). */
#include <math.h>
#include <string.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_sf_ellint.h>
#include "check.h"
#include "coning/coning.h"
#include "coning/despin.h"
#include "coning/despin_avg.h"

#define D2R (M_PI / 180.0)

/* integrate despin_averaged from y0 for t_end s, sampling L1 every dt */
static int run_avg(coning_despin_avg_params *p, const double y0[4],
                   double t_end, double dt, double *t, double *L1, size_t cap,
                   size_t *n, coning_err *err);

typedef struct {
  double *t, *L1;
  size_t n, cap;
} buf;

static int grab(double t, const double y[], size_t dim, void *vb)
{
  buf *b = vb;
  (void)dim;
  if (b->n >= b->cap) return CONING_STOP;
  b->t[b->n] = t;
  b->L1[b->n++] = y[CONING_DESPIN_AVG_L1];
  return 0;
}

static int run_avg(coning_despin_avg_params *p, const double y0[4],
                   double t_end, double dt, double *t, double *L1, size_t cap,
                   size_t *n, coning_err *err)
{
  coning_integ_opts o;
  coning_integ_opts_default(&o);
  o.t_end = t_end;
  o.dt_out = dt;
  o.rtol = 1e-12;
  o.atol = 1e-14;
  coning_integ *w =
      coning_integ_alloc(&coning_model_despin_averaged, p, &o, err);
  if (!w) return err->code;
  buf b = {t, L1, 0, cap};
  coning_integ_stats st;
  int rc = coning_integ_run(w, y0, grab, &b, NULL, &st, err);
  coning_integ_free(w);
  *n = b.n;
  return rc == CONING_STOP ? 0 : rc;
}

enum { CAP = 40000 };
static double tb[CAP], Lb[CAP];

/* elliptic L1(tau) against the integrated averaged system from the same
 * state; returns the largest difference and the measured period */
static double elliptic_vs_run(coning_despin_avg_params *p,
                              const coning_despin_nr *nr, const double y0[4],
                              double t_end, double *T_run, double *Lmin,
                              double *Lmax)
{
  coning_err err;
  size_t n = 0;
  if (run_avg(p, y0, t_end, 0.01, tb, Lb, CAP, &n, &err)) {
    fprintf(stderr, "run_avg: %s\n", err.msg);
    return INFINITY;
  }
  double e = 0.0;
  for (size_t i = 0; i < n; i++)
    e = fmax(e, fabs(coning_despin_nr_L1(nr, p->tau_rate * tb[i]) - Lb[i]));
  coning_despin_nr_period(tb, Lb, n, T_run, Lmin, Lmax);
  return e;
}

/* zero of dy1/dtau on the line y1 = const at fixed C*, by bisection */
static double fixed_point(const coning_despin_avg_params *p, double Cs,
                          double y1, double a, double b)
{
  double yb[4] = {a, Cs - a, y1, 0}, r[4];
  coning_despin_avg_rates(p, yb, r);
  const double fa = r[2];
  for (int it = 0; it < 200; it++) {
    const double c = 0.5 * (a + b);
    double yc[4] = {c, Cs - c, y1, 0};
    coning_despin_avg_rates(p, yc, r);
    if ((r[2] > 0) == (fa > 0))
      a = c;
    else
      b = c;
  }
  return 0.5 * (a + b);
}

int main(void)
{
  coning_init();
  coning_err err;
  coning_despin_avg_params p;
  /* eps = 0.4 here: the reference values below came from an independent
   * numpy implementation run at eps = 0.4 */
  CHECK_OK(coning_despin_avg_ref4(&p, 0.4, CONING_DESPIN_AVG_PAPER, &err),
           &err);

  /* ---- the Ref. 4 point L1 = 0.9890, x2 = 0.1056, y1 = 0 ---------------- */
  coning_despin_nr nr;
  CHECK_OK(coning_despin_nr_solve(&p, 0.9890, 0.1056, 0.0, 0, &nr, &err), &err);
  CHECK_REL(nr.Cstar, 1.0946, 1e-14); /* Eq. (35), exact arithmetic */
  const double K_ref = nr.Kc;
  /* Eq. (38c) times A: 4 - A(B+C)/(2BC) + A/B1 = 4 - 157500/137500 + 6 */
  CHECK_REL(nr.d2 * p.A, 10.0 - 157500.0 / 137500.0, 1e-12);
  CHECK(nr.nreal == 4, "four real roots, got %d", nr.nreal);
  /* second method for the quartic: every root is an intersection of the
   * surface (37) with the circle L1^2 + L3^2 = 1 (L2 = 0); 1e-9 covers the
   * root conditioning (roots 3e-3 apart, coefficients ~1e2) */
  for (int i = 0; i < 4; i++) {
    const double z = nr.zr[i], L3 = coning_despin_nr_L3(&p, nr.Cstar, nr.Kc, z);
    CHECK_ABS(z * z + L3 * L3, 1.0, 1e-12);
  }
  /* y1 = 0 puts the point on L2 = 0: it is itself a root (z3) */
  CHECK_ABS(nr.zr[2], 0.9890, 1e-8);
  /* the other roots, from an independent numpy implementation of the same
   * equations (np.roots); 1e-7 = the agreement of two root finders */
  CHECK_ABS(nr.zr[0], 0.99891025, 1e-7);
  CHECK_ABS(nr.zr[1], 0.99341715, 1e-7);
  CHECK_ABS(nr.zr[3], 0.97447364, 1e-7);
  CHECK(nr.cls == CONING_NR_CIRC2 && nr.mode == 2,
        "Ref. 4 point: two-mode circulation on the lower curve, got %s mode %d",
        coning_despin_nr_class_name(nr.cls), nr.mode);
  CHECK_ABS(nr.k, 0.6519512, 1e-6);
  CHECK_ABS(nr.K, 1.7952961, 1e-6);
  CHECK_ABS(nr.lambda, 0.0303308, 1e-7);
  /* the period of the elliptic solution against the integrated Eq. (32):
   * same system, so 1e-6 (crossing interpolation on a 0.01 s grid) */
  double Trun, Lmin, Lmax;
  const double y0[4] = {0.9890, 0.1056, 0.0, 0.0};
  double e = elliptic_vs_run(&p, &nr, y0, 100.0, &Trun, &Lmin, &Lmax);
  CHECK(e < 1e-8, "elliptic (43) vs integrated (32), lower mode: %g", e);
  CHECK_REL(Trun, nr.T_s, 1e-6);
  CHECK_REL(nr.T_s, 19.73018, 1e-5);
  CHECK_ABS(acos(Lmax), nr.theta_min[1], 1e-6);
  CHECK_ABS(acos(Lmin), nr.theta_max[1], 1e-6);
  CHECK_ABS(nr.theta_min[1] / D2R, 8.50614, 1e-4);
  CHECK_ABS(nr.theta_max[1] / D2R, 12.97359, 1e-4);

  /* the upper ("primarily nutation") mode of the same C*, K: start at z2
   * with y1 where cos(y1) = sign of L3 there; same period (Sec. VI) */
  {
    const double z2 = nr.zr[1];
    const double L3 = coning_despin_nr_L3(&p, nr.Cstar, nr.Kc, z2);
    const double yu[4] = {z2, nr.Cstar - z2, L3 > 0 ? 0.0 : M_PI, 0.0};
    coning_despin_nr nu;
    CHECK_OK(coning_despin_nr_solve(&p, yu[0], yu[1], yu[2], 0, &nu, &err),
             &err);
    CHECK(nu.mode == 1, "upper mode expected, got %d", nu.mode);
    e = elliptic_vs_run(&p, &nu, yu, 100.0, &Trun, &Lmin, &Lmax);
    CHECK(e < 1e-8, "elliptic (43) vs integrated (32), upper mode: %g", e);
    CHECK_REL(Trun, nu.T_s, 1e-6);
    CHECK_REL(nu.T_s, nr.T_s, 1e-9);
    CHECK_ABS(nu.theta_min[0] / D2R, 2.67511, 1e-4);
    CHECK_ABS(nu.theta_max[0] / D2R, 6.57784, 1e-4);
  }

  /* ---- the printed numbers --------------------------------------------- */
  {
    const double zp[4] = {0.9968, 0.9896, 0.9861, 0.9712};
    /* k from the printed roots: reproduced (printed 0.7381; roots rounded
     * to 5e-5 move k by < 4e-4) */
    const double k2 =
        (zp[0] - zp[1]) * (zp[2] - zp[3]) / ((zp[0] - zp[2]) * (zp[1] - zp[3]));
    CHECK_ABS(sqrt(k2), 0.7381, 1e-4);
    CHECK_ABS(gsl_sf_ellint_Kcomp(0.7381, GSL_PREC_DOUBLE), 1.894, 5e-4);
    /* theta-bar = acos(root): 4.58-8.27 and 9.56-13.78 deg reproduced */
    CHECK_ABS(acos(zp[0]) / D2R, 4.58, 0.006);
    CHECK_ABS(acos(zp[1]) / D2R, 8.27, 0.006);
    CHECK_ABS(acos(zp[2]) / D2R, 9.56, 0.006);
    CHECK_ABS(acos(zp[3]) / D2R, 13.78, 0.006);
    /* high-frequency mode 2 H Lambda_phi/A with the printed C* = 1.089 at
     * the largest and smallest printed roots: 2.85 and 3.11 reproduced */
    const double kk = 0.5 * (p.A / p.C + p.A / p.B - 4.0);
    CHECK_ABS(2.0 * p.tau_rate * (kk * zp[0] + 1.089), 2.85, 0.005);
    CHECK_ABS(2.0 * p.tau_rate * (kk * zp[3] + 1.089), 3.11, 0.005);
    /* the printed period follows from the printed K and lambda ... */
    CHECK_ABS(2.0 * 1.894 / (0.02204 * p.tau_rate), 28.64, 0.01);
    /* ... but lambda from the printed roots and a4 of Eq. (42) (a4 depends
     * on eps only) is sqrt(2) times the printed 0.02204: the print has
     * |a4| halved (docs). 0.5% = the rounding of the printed roots. */
    const double lam =
        0.5 * sqrt(fabs(nr.a[4])) * sqrt((zp[0] - zp[2]) * (zp[1] - zp[3]));
    CHECK_ABS(lam, 0.031061, 2e-6);
    CHECK_REL(lam / 0.02204, M_SQRT2, 5e-3);
    /* Eq. (45): 8 ft-lb with eps = 0.4 (exactly 20 eps ft-lb) */
    CHECK_REL(coning_despin_T_avoid(0.4, p.mu, 275.0, 550.0, 200.0), 8.0,
              1e-12);
    /* recovering eps from the printed roots: the best (eps, C*, K) */
    double ef, Cf, Kf, rms;
    CHECK_OK(coning_despin_nr_fit_roots(&p, zp, 0.0, &ef, &Cf, &Kf, &rms, &err),
             &err);
    CHECK(ef > 0.35 && ef < 0.43, "eps fitted to the printed roots: %g", ef);
    CHECK(rms < 1.5e-4, "root rms at the best eps: %g", rms);
    printf("fit: eps %.4f C* %.5f K %.6f rms %.2e\n", ef, Cf, Kf, rms);
    /* the fitted eps is the header's CONING_DESPIN_REF4_EPS; at it the
     * printed roots are matched within their rounding, and the printed k
     * and K(k) come out */
    CHECK_ABS(ef, CONING_DESPIN_REF4_EPS, 1e-3);
    {
      coning_despin_avg_params q;
      CHECK_OK(coning_despin_avg_ref4(&q, ef, CONING_DESPIN_AVG_PAPER, &err),
               &err);
      coning_despin_nr f;
      CHECK_OK(coning_despin_nr_from_integrals(&q, Cf, Kf, 0.98, 0, &f, &err),
               &err);
      for (int i = 0; i < 4; i++)
        CHECK_ABS(f.zr[i], zp[i], 5e-5);
      CHECK_ABS(f.k, 0.7381, 1e-3);
      CHECK_ABS(f.K, 1.894, 2e-3);
      /* and lambda, period (no sqrt(2) slip): 0.0310, 20.3 s */
      CHECK_ABS(f.lambda, 0.03105, 2e-4);
      CHECK_ABS(f.T_s, 20.33, 0.05);
      CHECK(f.cls == CONING_NR_CIRC2 && f.mode == 2,
            "printed-roots case, 0.98 on the lower curve: %s mode %d",
            coning_despin_nr_class_name(f.cls), f.mode);
    }
    CHECK_OK(coning_despin_nr_fit_roots(&p, zp, 0.4, &ef, &Cf, &Kf, &rms, &err),
             &err);
    CHECK(rms < 2.5e-4, "root rms at eps = 0.4: %g", rms);
    /* the printed roots need C* = 1.0913, neither the printed C* = 1.089
     * nor L1 + x2 = 1.0946 of the printed initial conditions */
    CHECK_ABS(Cf, 1.0913, 2e-4);
    printf("fit eps=0.4: C* %.5f K %.6f rms %.2e\n", Cf, Kf, rms);
  }

  /* ---- Fig. 7 classification ------------------------------------------ */
  {
    const double Cs = 1.0946;
    /* saddle on y1 = 0 (theta 7.6 deg): separatrix; centres on y1 = 0
     * (1.26 deg) and y1 = pi (9.27 deg): equilibria. Double roots split by
     * ~sqrt(DBL_EPSILON) relative: root_tol 1e-6 */
    const double Ls = fixed_point(&p, Cs, 0.0, cos(5 * D2R), cos(9 * D2R));
    const double Lc0 = fixed_point(&p, Cs, 0.0, cos(0.5 * D2R), cos(3 * D2R));
    const double Lcp = fixed_point(&p, Cs, M_PI, cos(8 * D2R), cos(11 * D2R));
    CHECK_ABS(acos(Ls) / D2R, 7.610, 2e-3);
    coning_despin_nr c;
    CHECK_OK(coning_despin_nr_solve(&p, Ls, Cs - Ls, 0.0, 0, &c, &err), &err);
    CHECK(c.cls == CONING_NR_SEPARATRIX, "saddle: %s",
          coning_despin_nr_class_name(c.cls));
    CHECK(isinf(c.T_s), "separatrix period infinite: %g", c.T_s);
    CHECK_OK(coning_despin_nr_solve(&p, Lc0, Cs - Lc0, 0.0, 0, &c, &err), &err);
    CHECK(c.cls == CONING_NR_EQUILIBRIUM, "centre y1 = 0: %s",
          coning_despin_nr_class_name(c.cls));
    CHECK_OK(coning_despin_nr_solve(&p, Lcp, Cs - Lcp, M_PI, 0, &c, &err),
             &err);
    CHECK(c.cls == CONING_NR_EQUILIBRIUM && c.nreal <= 2,
          "centre y1 = pi: %s, %d real roots",
          coning_despin_nr_class_name(c.cls), c.nreal);
    /* the separatrix solution (hyperbolic, GSL's m = 1 branch) against the
     * integration from just inside it: starts at z4 of the saddle level */
    CHECK_OK(coning_despin_nr_from_integrals(
                 &p, Cs, coning_despin_avg_hamiltonian(&p, Ls, Cs - Ls, 0.0),
                 0.975, 0, &c, &err),
             &err);
    CHECK(c.cls == CONING_NR_SEPARATRIX && c.mode == 2,
          "separatrix from the integrals: %s mode %d",
          coning_despin_nr_class_name(c.cls), c.mode);
    {
      const double z4 = c.z[3];
      const double L3 = coning_despin_nr_L3(&p, Cs, c.Kc, z4);
      const double ys[4] = {z4, Cs - z4, L3 > 0 ? 0.0 : M_PI, 0.0};
      coning_despin_nr cs;
      CHECK_OK(coning_despin_nr_solve(&p, ys[0], ys[1], ys[2], 0, &cs, &err),
               &err);
      /* over 30 s the orbit has not yet crept up to the saddle, where the
       * hyperbolic solution is exponentially sensitive; 1e-6 */
      e = elliptic_vs_run(&p, &cs, ys, 30.0, &Trun, &Lmin, &Lmax);
      CHECK(e < 1e-6, "hyperbolic solution vs integration: %g", e);
    }
    /* Fig. 7e: the level of the y1 = 0 centre (theta 1.26 deg) is tangent
     * to the sphere at the top (double root z1 = z2) and cuts it twice
     * lower down; motion on the lower curve has k = 0: sn u = sin u, the
     * trigonometric degenerate case (GSL's m = 0 branch), period pi/lambda */
    {
      const double Kc0 = coning_despin_avg_hamiltonian(&p, Lc0, Cs - Lc0, 0.0);
      coning_despin_nr top;
      CHECK_OK(coning_despin_nr_from_integrals(&p, Cs, Kc0, Lc0, 0, &top, &err),
               &err);
      CHECK(top.nreal == 4 && fabs(top.zr[0] - top.zr[1]) < 1e-5,
            "centre level: double root at the top, got %d real, z1 - z2 = %g",
            top.nreal, top.zr[0] - top.zr[1]);
      const double z3 = top.zr[2], z4 = top.zr[3];
      const double L3 = coning_despin_nr_L3(&p, Cs, Kc0, z4);
      const double yt[4] = {z4, Cs - z4, L3 > 0 ? 0.0 : M_PI, 0.0};
      coning_despin_nr tr;
      CHECK_OK(coning_despin_nr_solve(&p, yt[0], yt[1], yt[2], 0, &tr, &err),
               &err);
      CHECK(tr.degenerate == 1 && tr.k == 0.0 && tr.mode == 2 &&
                tr.cls == CONING_NR_CIRC1,
            "Fig. 7e: degenerate %d k %g mode %d %s", tr.degenerate, tr.k,
            tr.mode, coning_despin_nr_class_name(tr.cls));
      CHECK_REL(tr.K, M_PI_2, 1e-15); /* K(0) = pi/2 */
      CHECK_ABS(tr.hi, z3, 1e-12);
      /* the trigonometric solution against the integrated Eq. (32): a
       * split d ~ 1e-8 of the double root would give k^2 ~ d/(z1 - z3) ~
       * 1e-6, i.e. an L1 error ~ k^2 (z3 - z4) ~ 2e-8 (measured 1.8e-8);
       * bar 1e-6 */
      e = elliptic_vs_run(&p, &tr, yt, 100.0, &Trun, &Lmin, &Lmax);
      CHECK(e < 1e-6, "trigonometric solution (Fig. 7e) vs integration: %g", e);
      printf("Fig. 7e trigonometric case: theta-bar %.3f-%.3f deg, T %.3f s, "
             "max |L1 error| %.2e\n",
             acos(tr.hi) / D2R, acos(tr.lo) / D2R, tr.T_s, e);
      CHECK_REL(Trun, tr.T_s, 1e-5);
      CHECK_REL(tr.T_s, M_PI / (tr.lambda * p.tau_rate), 1e-12);
    }
    /* libration about the y1 = pi centre, two real roots: form (44) */
    const double yl[4] = {Lcp + 4e-4, Cs - Lcp - 4e-4, M_PI, 0.0};
    CHECK_OK(coning_despin_nr_solve(&p, yl[0], yl[1], yl[2], 0, &c, &err),
             &err);
    CHECK(c.cls == CONING_NR_LIBRATION && c.form == 44,
          "libration about the y1 = pi centre: %s, form %d",
          coning_despin_nr_class_name(c.cls), c.form);
    e = elliptic_vs_run(&p, &c, yl, 100.0, &Trun, &Lmin, &Lmax);
    CHECK(e < 1e-8, "cn solution (44) vs integration: %g", e);
    CHECK_REL(Trun, c.T_s, 1e-5);
    /* far below resonance (theta 14 deg): two real roots, y1 circulates */
    const double yc[4] = {0.97, Cs - 0.97, 0.0, 0.0};
    CHECK_OK(coning_despin_nr_solve(&p, yc[0], yc[1], yc[2], 0, &c, &err),
             &err);
    CHECK(c.cls == CONING_NR_CIRC1 && c.form == 44,
          "single-mode circulation: %s form %d",
          coning_despin_nr_class_name(c.cls), c.form);
    e = elliptic_vs_run(&p, &c, yc, 100.0, &Trun, &Lmin, &Lmax);
    CHECK(e < 1e-8, "cn solution (44), circulation vs integration: %g", e);
    CHECK_REL(Trun, c.T_s, 1e-5);
    /* a start off the turning points (y1 = 1 rad) tests the phase u0 */
    const double yo[4] = {0.9890, 0.1056, 1.0, 0.0};
    CHECK_OK(coning_despin_nr_solve(&p, yo[0], yo[1], yo[2], 0, &c, &err),
             &err);
    /* mid-orbit: u0 = F(asin(sn), k) carries the root error d linearly */
    e = elliptic_vs_run(&p, &c, yo, 60.0, &Trun, &Lmin, &Lmax);
    CHECK(e < 1e-7, "elliptic solution from y1 = 1 rad: %g", e);
  }

  /* ---- error paths ----------------------------------------------------- */
  {
    coning_despin_avg_params q = p;
    q.eps = 0.0;
    CHECK(coning_despin_nr_solve(&q, 0.989, 0.1, 0.0, 0, &nr, &err) ==
                  CONING_EINPUT &&
              strstr(err.msg, "eps mu = 0"),
          "eps = 0 refused: %s", err.msg);
    CHECK(coning_despin_nr_solve(&p, 1.5, 0.1, 0.0, 0, &nr, &err) ==
              CONING_EINPUT,
          "L1 > 1 refused");
    /* a point where P(L1) < 0 cannot be reached: K from one point, L1 hint
     * between the two curves (z3 < L1 < z2) */
    coning_despin_nr im;
    CHECK_OK(coning_despin_nr_from_integrals(&p, 1.0946, K_ref, 0.9912, 0, &im,
                                             &err),
             &err);
    CHECK(im.cls == CONING_NR_IMAGINARY && isnan(coning_despin_nr_L1(&im, 1.0)),
          "between the curves: %s", coning_despin_nr_class_name(im.cls));
  }
  return check_report("despin_theory");
}
