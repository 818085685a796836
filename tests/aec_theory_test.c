/* aec_theory_test.c: the approximate theory of seed 000 Eqs. (13)-(21)
 * against (a) direct eigenvalues of the real linearised Eqs. (11a)+(12)
 * (LAPACK, an independent formulation: no complex reduction), (b) its own
 * internal identities (17a/17b at the threshold, Eq. 16), (c) the AE-C
 * targets theta_T = 0.05 deg, theta_E = 0.75 deg of the Discussion, and
 * (d) a scipy prototype (/tmp, not committed) for the fitted c, rho-bar. */
#include <complex.h>
#include <math.h>
#include <string.h>
#include <gsl/gsl_math.h>

#include "check.h"
#include "coning/aec.h"
#include "coning/aec_theory.h"
#include "coning/err.h"
#include "coning/linalg.h"

static const double DEG = M_PI / 180.0;

/* Real 6x6 first-order form of Eqs. (11a) + (12) (axisymmetric, no
 * damper) with the interface frozen at M-tilde (a linear spring k = M~ I~)
 * and motor tau_M1 (the Eq. 20 terms -tau phi2, +tau phi1 of Eq. 12).
 * x = [u1 u2 phi1 phi2 phi1' phi2']. */
static void real_system(const coning_aec_theory *th, double Mt, double tau,
                        double a[36])
{
  const double e = th->r - th->s, L = th->lambda, ct = th->c_til,
               rb = th->rho_bar, s = th->s;
  for (int j = 0; j < 6; j++) {
    double x[6] = {0}, f[6];
    x[j] = 1.0;
    double t1 = ct * x[4] + Mt * (x[2] + rb * x[3]) - tau * x[3];
    double t2 = ct * x[5] + Mt * (x[3] - rb * x[2]) + tau * x[2];
    double p1dd = (-L * (x[1] + x[5]) - t1) / e;
    double p2dd = (L * (x[0] + x[4]) - t2) / e;
    f[0] = t1 - s * p1dd;
    f[1] = t2 - s * p2dd;
    f[2] = x[4];
    f[3] = x[5];
    f[4] = p1dd;
    f[5] = p2dd;
    for (int i = 0; i < 6; i++)
      a[i * 6 + j] = f[i];
  }
}

/* Is (re, im) within tol (relative to |z|) of one of the n eigenvalues? */
static double nearest(double re, double im, const double *wr, const double *wi,
                      int n)
{
  double best = INFINITY;
  for (int k = 0; k < n; k++) {
    double d = hypot(re - wr[k], im - wi[k]);
    if (d < best) best = d;
  }
  return best;
}

static void check_exact_vs_lapack(coning_aec_theory *th, double Mt, double tau)
{
  coning_err err = {0};
  double re[3], im[3], a[36], wr[6], wi[6];
  CHECK_OK(coning_aec_theory_exact(th, Mt, tau, re, im, &err), &err);
  real_system(th, Mt, tau, a);
  CHECK_OK(coning_eig(6, a, wr, wi, NULL, &err), &err);
  for (int k = 0; k < 3; k++) {
    /* Every complex-form root p and its conjugate are eigenvalues of the
     * real system (u12 = u1 + j u2 maps p and conj p onto it). dgeev and
     * the Newton-polished sextic roots agree to ~1e-12 |p| for this well
     * separated spectrum (|p| from 1 to 90 rad/s); bar 1e-9. */
    double z = hypot(re[k], im[k]);
    CHECK(nearest(re[k], im[k], wr, wi, 6) <= 1e-9 * z,
          "root %d (%.12g, %.12g) not an eigenvalue (M~ %g, tau %g)", k, re[k],
          im[k], Mt, tau);
    CHECK(nearest(re[k], -im[k], wr, wi, 6) <= 1e-9 * z, "conj root %d missing",
          k);
  }
}

/* Eigenvalues of the lead's aec_bearing right-hand side (independent
 * code) linearised by central differences about y = 0. With a linear
 * interface M = k1 phi the rhs is linear, so the differences are exact to
 * rounding (~1e-9 relative with h = 1e-6). */
static int model_eigs(coning_aec_params *q, double *wr, double *wi)
{
  coning_err err = {0};
  enum { N = CONING_AEC_NSTATE };
  double a[N * N], y[N] = {0}, fp[N], fm[N];
  const double h = 1e-6;
  for (int j = 0; j < N; j++) {
    y[j] = h;
    coning_model_aec_bearing.rhs(0.0, y, fp, q, NULL);
    y[j] = -h;
    coning_model_aec_bearing.rhs(0.0, y, fm, q, NULL);
    y[j] = 0.0;
    for (int i = 0; i < N; i++)
      a[i * N + j] = (fp[i] - fm[i]) / (2 * h);
  }
  return coning_eig(N, a, wr, wi, NULL, &err);
}

int main(void)
{
  coning_init();
  coning_err err = {0};
  coning_aec_params p;
  CHECK_OK(coning_aec_table1(&p, &err), &err);
  coning_aec_theory th;
  CHECK_OK(coning_aec_theory_init(&th, &p, NULL, &err), &err);

  /* -- axisymmetric averages, from Table 1 by hand (000 nomenclature) -- */
  {
    const double m = 751.97, mr = 13.32, b = 0.442, br = 0.096;
    const double mu = m * mr / (m + mr), Ab = 1.80 + mu * br * (b + br);
    const double q = 1.80 + mu * (b + br) * (b + br), w = mu * b * (b + br);
    const double It = 0.5 * ((117.12 - q + w) + (118.88 - q + w));
    /* exact algebra on the same inputs: 1e-12 */
    CHECK_REL(th.It, It, 1e-12);
    CHECK_REL(th.lambda, 0.5 * (3.59 * 37.70 / 117.12 + 3.59 * 37.70 / 118.88),
              1e-12);
    CHECK_REL(th.r, 0.5 * (Ab / 117.12 + Ab / 118.88), 1e-12);
    CHECK_REL(
        th.s,
        0.5 * (mu * b * br / (117.12 - q + w) + mu * b * br / (118.88 - q + w)),
        1e-12);
  }
  /* -- rigid damper rate: own 3x3 of Eqs. (11a)-(11c) with phi = 0 -- */
  {
    const double bb = p.beta / p.Ib22, gb = p.gamma / p.beta;
    double a[9] = {
        0, -p.lambda1, 0, p.lambda2 / (1 - bb), 0, bb * gb / (1 - bb), 0, 0, 0};
    for (int j = 0; j < 3; j++)
      a[6 + j] = -a[3 + j];
    a[8] -= gb;
    double wr[3], wi[3];
    CHECK_OK(coning_eig(3, a, wr, wi, NULL, &err), &err);
    int k = 0;
    for (int i = 1; i < 3; i++)
      if (fabs(wi[i]) > fabs(wi[k])) k = i;
    CHECK_REL(th.delta_r, wr[k], 1e-9); /* two dgeev calls, same matrix */
    /* aec.h: 12.5 min with the I-bar reading (paper: "12 min") */
    CHECK_ABS(-1.0 / th.delta_r / 60.0, 12.5, 0.05);
  }

  /* -- Eq. (17b) roots: gsl_poly_complex_solve vs closed-form cubic -- */
  for (double Mt = 0.0137; Mt < 2000.0; Mt *= 3.7) {
    double m[3], mi;
    coning_aec_theory_state st;
    CHECK_OK(coning_aec_theory_q_roots(&th, Mt, m, &mi, &err), &err);
    double phi = sqrt(Mt * th.It / p.k3); /* cubic: M~ = k3 phi^2 / I~ */
    CHECK_OK(coning_aec_theory_state_phi(&th, phi, &st, &err), &err);
    CHECK_REL(st.Mt, Mt, 1e-13);
    for (int k = 0; k < 3; k++) /* two cubic solvers: 1e-9 of lambda */
      CHECK_ABS(st.m[k], m[k], 1e-9 * th.lambda);
    CHECK(mi < 1e-9 * th.lambda, "Eq. 17b roots must be real, imag %g", mi);
    CHECK(st.m[0] < 0 && st.m[1] > 0 && st.m[1] < th.lambda &&
              st.m[2] > th.lambda,
          "root order m2 < 0 < m1 < lambda < m3 broken at M~ %g", Mt);
    CHECK(st.Qp1 < 0.0 && st.Qp2 > 0.0, "Q'(j m1) < 0 < Q'(j m2) (paper)");
    /* Eq. (16) with m1 for lambda, recomputed */
    CHECK_REL(st.theta, st.M / (th.H * st.m[1]), 1e-14);
  }

  /* -- exact roots vs LAPACK on the real system, several c, rho, tau -- */
  {
    const double cs[] = {0.0, 20.5, 113.7}, rs[] = {0.0, 0.0379, 0.213};
    const double Mts[] = {0.385, 4.32, 61.7};
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++)
        for (int k = 0; k < 3; k++) {
          coning_aec_theory_set_cr(&th, cs[i], rs[j]);
          check_exact_vs_lapack(&th, Mts[k], 0.0);
          check_exact_vs_lapack(&th, Mts[k], 0.0731 * Mts[k]);
        }
  }

  /* -- the lead's model, axisymmetric, no damper, linear interface: its
   * eigenvalues are exactly the roots of Eq. (15) (+ conjugates) -- */
  {
    coning_aec_params q;
    CHECK_OK(coning_aec_table1(&q, &err), &err);
    q.I11 = q.I22 = 118.0;
    q.damper = 0;
    q.stiffness = CONING_AEC_LINEAR;
    q.k1 = 611.3;
    q.c = 27.9;
    q.rho_bar_in = 0.0613;
    CHECK_OK(coning_aec_derive(&q, &err), &err);
    coning_aec_theory tq;
    CHECK_OK(coning_aec_theory_init(&tq, &q, NULL, &err), &err);
    CHECK_ABS(tq.delta_r, 0.0, 1e-15);
    double wr[CONING_AEC_NSTATE], wi[CONING_AEC_NSTATE], re[3], im[3];
    CHECK(model_eigs(&q, wr, wi) == 0, "dgeev on the model Jacobian");
    CHECK_OK(coning_aec_theory_exact(&tq, q.k1 / tq.It, 0.0, re, im, &err),
             &err);
    for (int k = 0; k < 3; k++) {
      double z = hypot(re[k], im[k]);
      /* difference-quotient rounding ~1e-9 relative: bar 1e-7 */
      CHECK(nearest(re[k], im[k], wr, wi, CONING_AEC_NSTATE) <= 1e-7 * z,
            "Eq. 15 root %d (%.10g, %.10g) not a model eigenvalue", k, re[k],
            im[k]);
      CHECK(nearest(re[k], -im[k], wr, wi, CONING_AEC_NSTATE) <= 1e-7 * z,
            "conjugate of Eq. 15 root %d not a model eigenvalue", k);
    }
    /* mode shape: the cone angles of the m1 mode's real motion, from the
     * model's own outputs (platform axis "cone", rotor axis "cone_rotor",
     * deflection "phi"), against theta_pf, theta_rt of the state */
    {
      enum { N = CONING_AEC_NSTATE };
      double a[N * N], y[N] = {0}, fp[N], fm[N], vr[N * N], wr2[N], wi2[N];
      for (int j = 0; j < N; j++) {
        y[j] = 1e-6;
        coning_model_aec_bearing.rhs(0.0, y, fp, &q, NULL);
        y[j] = -1e-6;
        coning_model_aec_bearing.rhs(0.0, y, fm, &q, NULL);
        y[j] = 0.0;
        for (int i = 0; i < N; i++)
          a[i * N + j] = (fp[i] - fm[i]) / 2e-6;
      }
      CHECK_OK(coning_eig(N, a, wr2, wi2, vr, &err), &err);
      int km = -1; /* the eigenvalue nearest the m1 root, im > 0 */
      for (int k = 0; k < N; k++)
        if (wi2[k] > 0 && fabs(wi2[k] - im[1]) < 1e-6 * im[1]) km = k;
      CHECK(km >= 0 && km + 1 < N, "m1 mode among the model eigenvalues");
      if (km >= 0 && km + 1 < N) {
        int io_c = -1, io_r = -1, io_p = -1;
        for (size_t i = 0; i < coning_model_aec_bearing.noutputs; i++) {
          const char *nm = coning_model_aec_bearing.outputs[i].name;
          if (!strcmp(nm, "cone")) io_c = (int)i;
          if (!strcmp(nm, "cone_rotor")) io_r = (int)i;
          if (!strcmp(nm, "phi")) io_p = (int)i;
        }
        coning_aec_theory_state st;
        CHECK_OK(coning_aec_theory_state_phi(&tq, 1.0, &st, &err), &err);
        /* M~ of a linear interface is phi-independent: the state at phi = 1
         * carries the mode-shape ratios */
        /* the same ratios at the exact root p (Eq. 14 and H12 = I-bar u12 +
         * A-bar phi12' - j H3 phi12): the state's formula is their value
         * at p = j m1 */
        double complex pz = re[1] + I * im[1], jl = I * tq.lambda;
        double complex h = -pz * (tq.r * pz - jl) / (pz - jl) + tq.r * pz - jl;
        double pf = cabs(h) / tq.lambda, rt = cabs(h / tq.lambda + I);
        double complex pj = I * st.m[1];
        double complex hj = -pj * (tq.r * pj - jl) / (pj - jl) + tq.r * pj - jl;
        CHECK_REL(cabs(hj) / tq.lambda, st.theta_pf, 1e-12);
        CHECK_REL(cabs(hj / tq.lambda + I), st.theta_rt, 1e-12);
        double out[64];
        for (int ph = 0; ph < 3; ph++) { /* three phases of the cycle */
          double c0 = cos(2.1 * ph), s0 = sin(2.1 * ph);
          for (int i = 0; i < N; i++) /* Re(v e^{j w t}), LAPACK packing */
            y[i] = 1e-7 * (vr[i * N + km] * c0 - vr[i * N + km + 1] * s0);
          coning_model_aec_bearing.output(0.0, y, &q, NULL, out);
          /* small-angle motion: atan and first-order momentum agree with
           * the linear ratios to ~1e-12; bar 1e-8 */
          CHECK_REL(out[io_c] / out[io_p], pf, 1e-8);
          CHECK_REL(out[io_r] / out[io_p], rt, 1e-8);
        }
      }
    }
  }

  /* -- fit: theta_T = 0.05 deg, theta_E = 0.75 deg (000 Discussion) -- */
  coning_aec_theory_search s;
  coning_aec_theory_search_default(&s);
  double c_fit, rb_fit;
  CHECK_OK(coning_aec_theory_fit(&th, &s, 0.05 * DEG, 0.75 * DEG, &c_fit,
                                 &rb_fit, &err),
           &err);
  /* scipy brentq prototype on the same equations: c = 20.49593742,
   * rho-bar = 0.03794200058; both solvers converge to < 1e-10, bar 1e-7 */
  CHECK_REL(c_fit, 20.49593742, 1e-7);
  CHECK_REL(rb_fit, 0.03794200058, 1e-7);
  coning_aec_theory_set_cr(&th, c_fit, rb_fit);
  coning_aec_theory_result res;
  CHECK_OK(coning_aec_theory_solve(&th, &s, &res, &err), &err);
  CHECK_REL(res.theta_T, 0.05 * DEG, 1e-9); /* root tolerance 1e-10..1e-12 */
  CHECK_REL(res.theta_E, 0.75 * DEG, 1e-9);
  CHECK(!res.stable, "fit point must be unstable between theta_1, theta_E");
  CHECK(res.theta_1 > res.theta_T && res.theta_1 < res.theta_E,
        "growth onset theta_1 lies between theta_T and theta_E");

  /* -- internal consistency at the threshold (Eqs. 17a, 17b, 18) -- */
  {
    coning_aec_theory_state st;
    coning_aec_theory_rates rt;
    CHECK_OK(coning_aec_theory_state_phi(&th, res.phi_star, &st, &err), &err);
    coning_aec_theory_rates_at(&th, &st, &rt);
    /* 17a: c~ m1* = rho M~* (root tolerance 1e-14 in ln phi) */
    CHECK_ABS(rt.crit1, 0.0, 1e-10 * th.c_til * st.m[1]);
    /* 17b: Q(j m1*) = 0 by construction; Eq. (18) delta vanishes */
    const double m = st.m[1];
    CHECK_ABS(m * m * m + st.d2 * m * m + st.d1 * m + st.d0, 0.0,
              1e-10 * fabs(st.d0));
    CHECK_ABS(rt.delta, 0.0, 1e-10 * fabs(th.delta_r));
    /* p = j m1* solves the full Eq. (15) exactly when 17a and 17b hold */
    double re[3], im[3];
    CHECK_OK(coning_aec_theory_exact(&th, st.Mt, 0.0, re, im, &err), &err);
    CHECK_ABS(re[1], 0.0, 1e-9 * m);
    CHECK_REL(im[1], m, 1e-9);
    CHECK_REL(res.theta_T, st.M / (th.H * m), 1e-12); /* Eq. 16 with m1* */
  }

  /* -- Eq. (18) against the exact root along the curve. The error of the
   * first-order Taylor step is O(|p1| / m1) relative (|p1| < 3e-3 m1
   * here); bar: 5 |p1|/m1 relative, plus 1e-12 absolute. -- */
  for (double tdeg = 0.003; tdeg < 10.0; tdeg *= 2.3) {
    coning_aec_theory_state st;
    coning_aec_theory_rates rt;
    CHECK_OK(coning_aec_theory_state_theta(&th, 1, tdeg * DEG, &st, &err),
             &err);
    CHECK_REL(st.theta, tdeg * DEG, 1e-12);
    coning_aec_theory_rates_at(&th, &st, &rt);
    double re[3], im[3];
    CHECK_OK(coning_aec_theory_exact(&th, st.Mt, 0.0, re, im, &err), &err);
    double p1 = hypot(rt.delta, rt.freq - st.m[1]);
    double bar = 5.0 * p1 / st.m[1];
    CHECK_ABS(rt.delta, re[1], bar * fabs(re[1]) + 1e-12);
    CHECK_ABS(rt.freq, im[1], bar * im[1]);
    /* criterion (19): sign of delta is the sign of -crit1 */
    CHECK((rt.delta > 0) == (rt.crit1 < 0) || fabs(rt.crit1) < 1e-12,
          "criterion (19) disagrees with Eq. (18) at %g deg", tdeg);
    /* without motor the m2 branch is always stable: c~ m2 - rho M~ < 0 */
    CHECK(rt.crit2 < 0.0 && rt.delta2 < 0.0, "m2 branch stable");
  }

  /* -- frozen-stiffness eigenvalue of the full model (Table 1 inertias).
   * Damper off, against the exact root of Eq. (15): the 1.5 % inertia
   * asymmetry costs ~3e-7 1/s (measured); bar 2e-6 1/s = 0.1 % of the peak
   * rate. Damper on: the
   * coupled damper acts ~10 % weaker on the flexible mode than delta_r,
   * so the model grows faster than delta + delta_r in the growth range. */
  {
    coning_aec_params q = p;
    q.damper = 0;
    CHECK_OK(coning_aec_derive(&q, &err), &err);
    for (double tdeg = 0.0113; tdeg < 3.0; tdeg *= 2.7) {
      coning_aec_theory_state st;
      coning_aec_theory_rates rt;
      CHECK_OK(coning_aec_theory_state_theta(&th, 1, tdeg * DEG, &st, &err),
               &err);
      coning_aec_theory_rates_at(&th, &st, &rt);
      double d0, f0, d1, f1;
      CHECK_OK(coning_aec_theory_frozen(&q, c_fit, rb_fit, st.Mt, rt.freq, &d0,
                                        &f0, &err),
               &err);
      double re[3], im[3];
      CHECK_OK(coning_aec_theory_exact(&th, st.Mt, 0.0, re, im, &err), &err);
      CHECK_ABS(d0, re[1], 2e-6);   /* exact root: only the asymmetry left */
      CHECK_REL(f0, rt.freq, 1e-4); /* same mode picked */
      CHECK_OK(coning_aec_theory_frozen(&p, c_fit, rb_fit, st.Mt, rt.freq, &d1,
                                        &f1, &err),
               &err);
      if (tdeg > 0.05 && tdeg < 1.0)
        CHECK(d1 > rt.delta_s, "coupled damper weaker than delta_r at %g deg",
              tdeg);
    }
  }

  /* -- constant-theta_T lines through the origin (17a is homogeneous) -- */
  {
    double K;
    CHECK_OK(coning_aec_cr_theta_T_slope(&th, 0.02 * DEG, &K, &err), &err);
    for (double rb = 0.011; rb < 0.2; rb *= 2.9) {
      coning_aec_theory_set_cr(&th, K * rb, rb);
      coning_aec_theory_state st;
      CHECK_OK(coning_aec_theory_marginal(&th, 1, 1e-9, 1.0, &st, &err), &err);
      CHECK_REL(st.theta, 0.02 * DEG, 1e-9);
    }
  }

  /* -- sigma0 < 0: the conjugate problem, identical numbers -- */
  {
    coning_aec_params q = p;
    q.sigma0 = -p.sigma0;
    CHECK_OK(coning_aec_derive(&q, &err), &err);
    coning_aec_theory tq;
    CHECK_OK(coning_aec_theory_init(&tq, &q, NULL, &err), &err);
    coning_aec_theory_set_cr(&tq, c_fit, rb_fit);
    coning_aec_theory_result rq;
    CHECK_OK(coning_aec_theory_solve(&tq, &s, &rq, &err), &err);
    CHECK_REL(rq.theta_T, res.theta_T, 1e-12);
    CHECK_REL(rq.theta_E, res.theta_E, 1e-12);
  }

  /* -- linear interface: no cone-angle dependence, no threshold (the
   * paper's point about linear models, Refs. 2-3) -- */
  {
    coning_aec_params q = p;
    q.stiffness = CONING_AEC_LINEAR;
    q.k1 = 537.1;
    CHECK_OK(coning_aec_derive(&q, &err), &err);
    coning_aec_theory tl;
    CHECK_OK(coning_aec_theory_init(&tl, &q, NULL, &err), &err);
    coning_aec_theory_set_cr(&tl, 3.3, 0.021);
    coning_aec_theory_state a, b;
    coning_aec_theory_rates ra, rb;
    CHECK_OK(coning_aec_theory_state_theta(&tl, 1, 0.01 * DEG, &a, &err), &err);
    CHECK_OK(coning_aec_theory_state_theta(&tl, 1, 3.0 * DEG, &b, &err), &err);
    coning_aec_theory_rates_at(&tl, &a, &ra);
    coning_aec_theory_rates_at(&tl, &b, &rb);
    CHECK_REL(ra.delta, rb.delta, 1e-10);
    coning_err e2 = {0};
    coning_aec_theory_state st;
    int rc = coning_aec_theory_marginal(&tl, 1, 1e-9, 1.0, &st, &e2);
    CHECK(rc == CONING_ENUMERIC && strstr(e2.msg, "no marginally stable"),
          "linear interface has no threshold: rc %d '%s'", rc, e2.msg);
  }

  /* -- motor torque, Eqs. (20)-(21) -- */
  {
    /* representative AE-C-size bearing geometry (not in the paper):
     * D = 12.7 mm balls on d_m = 101.6 mm, alpha = 30 deg (kappa = 17.7) */
    coning_aec_params q = p;
    q.D = 0.0127;
    q.d_m = 0.1016;
    q.alpha = 30.0 * DEG;
    CHECK_OK(coning_aec_derive(&q, &err), &err);
    coning_aec_theory tm;
    CHECK_OK(coning_aec_theory_init(&tm, &q, NULL, &err), &err);
    coning_aec_theory_set_cr(&tm, c_fit, rb_fit);
    {
      coning_aec_theory_result r0;
      coning_err e2 = {0};
      coning_aec_theory tn = th;
      tn.motor = 1; /* Table 1 gives no bearing geometry: kappa = NAN */
      CHECK(coning_aec_theory_solve(&tn, &s, &r0, &e2) == CONING_EINPUT &&
                strstr(e2.msg, "parameters.D"),
            "motor without geometry: '%s'", e2.msg);
    }
    tm.motor = 1;
    CHECK(isfinite(tm.kappa) && tm.kappa > 1.0, "kappa from D, d_m, alpha");
    coning_aec_theory_result rm;
    CHECK_OK(coning_aec_theory_solve(&tm, &s, &rm, &err), &err);
    /* motor torque is stabilising: threshold moves up */
    CHECK(rm.theta_T > res.theta_T, "Eq. 21 raises theta_T");
    /* second marginal angle on the m2 branch needs kappa phi > 1 */
    CHECK(isfinite(rm.phi_T2) && rm.phi_T2 * tm.kappa > 1.0,
          "m2-branch marginal phi %g, 1/kappa %g", rm.phi_T2, 1 / tm.kappa);
    coning_aec_theory_state st;
    coning_aec_theory_rates rt;
    CHECK_OK(coning_aec_theory_state_phi(&tm, rm.phi_T2, &st, &err), &err);
    coning_aec_theory_rates_at(&tm, &st, &rt);
    CHECK_ABS(rt.crit2, 0.0, 1e-9 * fabs(rt.g));
    check_exact_vs_lapack(&tm, st.Mt, rt.tau_m);
    /* at the m2 marginal point p = j m2 solves Eq. (15) exactly:
     * F(j m2) = (m2 - lambda) crit2 / (r - s) = 0 with Q(j m2) = 0 */
    {
      double re[3], im[3];
      CHECK_OK(coning_aec_theory_exact(&tm, st.Mt, rt.tau_m, re, im, &err),
               &err);
      CHECK_ABS(re[0], 0.0, 1e-9 * fabs(st.m[0]));
      CHECK_REL(im[0], st.m[0], 1e-9);
    }
  }
  /* -- the m2 branch where it matters: a near-radial contact angle makes
   * kappa ~ 1000, so kappa phi > 1 at a few mrad and the second marginal
   * angle lies inside the model's range. Both criteria of Eqs. (19)/(21)
   * and the m2 analogue against the exact roots of Eq. (15) on either side
   * of the m2 marginal point and along the curve (geometry assumed). -- */
  {
    coning_aec_params q = p;
    q.D = 0.0127;
    q.d_m = 0.1016;
    q.alpha = 0.5 * DEG;
    CHECK_OK(coning_aec_derive(&q, &err), &err);
    coning_aec_theory tm;
    CHECK_OK(coning_aec_theory_init(&tm, &q, NULL, &err), &err);
    coning_aec_theory_set_cr(&tm, c_fit, rb_fit);
    tm.motor = 1;
    coning_aec_theory_state s2;
    CHECK_OK(coning_aec_theory_marginal(&tm, 2, 1e-5, 1.0, &s2, &err), &err);
    /* kappa phi > 1 is necessary (crit2 = c~ m2 + rho M~ (kappa phi - 1)) */
    CHECK(s2.phi * tm.kappa > 1.0 && s2.phi < 5e-3,
          "m2 marginal phi %g mrad, 1/kappa %g mrad", s2.phi * 1e3,
          1e3 / tm.kappa);
    for (double f = 0.55; f < 2.0; f *= 1.21) {
      coning_aec_theory_state st;
      coning_aec_theory_rates rt;
      CHECK_OK(coning_aec_theory_state_phi(&tm, s2.phi * f, &st, &err), &err);
      coning_aec_theory_rates_at(&tm, &st, &rt);
      double re[3], im[3];
      CHECK_OK(coning_aec_theory_exact(&tm, st.Mt, rt.tau_m, re, im, &err),
               &err);
      /* m2 branch: unstable exactly where c~ m2 + tau - rho M~ > 0 */
      CHECK((re[0] > 0.0) == (rt.crit2 > 0.0),
            "m2 criterion vs exact root at %g phi_T2 (re %g, crit2 %g)", f,
            re[0], rt.crit2);
      CHECK((rt.delta2 > 0.0) == (rt.crit2 > 0.0), "delta2 sign");
      /* first-order p2 against the exact m2-like root: the Taylor error is
       * O(|p2| / |m2|) relative; bar 5 |p2|/|m2| plus 1e-12 */
      double p2 = hypot(rt.delta2, rt.freq2 - st.m[0]);
      double bar = 5.0 * p2 / fabs(st.m[0]);
      CHECK_ABS(rt.delta2, re[0], bar * fabs(re[0]) + 1e-12);
      CHECK_ABS(rt.freq2, im[0], bar * fabs(im[0]));
      /* m1 branch with the motor: Eq. (21) criterion vs the exact root */
      CHECK((re[1] > 0.0) == (rt.crit1 < 0.0) || fabs(re[1]) < 1e-12,
            "Eq. 21 criterion vs exact root at %g phi_T2", f);
    }
  }

  /* -- damper sizing: the sized damper makes the fit point just stable -- */
  {
    coning_aec_damper_sizing ds;
    CHECK_OK(coning_aec_theory_damper(&p, res.delta_max, &ds, &err), &err);
    CHECK_REL(ds.tau_needed, 1.0 / res.delta_max, 1e-14);
    for (int side = 0; side < 2; side++) {
      coning_aec_params q = p;
      double f = side ? 1.01 : 0.99; /* 1 % either side of the root */
      q.beta = ds.beta * f;
      q.gamma = ds.gamma * f;
      CHECK_OK(coning_aec_derive(&q, &err), &err);
      coning_aec_theory tq;
      CHECK_OK(coning_aec_theory_init(&tq, &q, NULL, &err), &err);
      coning_aec_theory_set_cr(&tq, c_fit, rb_fit);
      coning_aec_theory_result rq;
      CHECK_OK(coning_aec_theory_solve(&tq, &s, &rq, &err), &err);
      CHECK(rq.stable == side, "damper x%.2f: stable %d", f, rq.stable);
    }
    CHECK(ds.tau_best < ds.tau_needed, "optimal gamma reaches the target");
    coning_aec_params q = p;
    q.gamma = ds.gamma_fixed_beta;
    CHECK_OK(coning_aec_derive(&q, &err), &err);
    double dr, fr;
    CHECK_OK(coning_aec_rigid_eig(&q, &dr, &fr, &err), &err);
    CHECK_REL(-1.0 / dr, ds.tau_needed, 1e-9);
  }

  /* -- error paths -- */
  {
    coning_err e2 = {0};
    coning_aec_theory_state st;
    CHECK(coning_aec_theory_state_phi(&th, -1e-4, &st, &e2) == CONING_EINPUT,
          "negative phi");
    CHECK(coning_aec_theory_state_theta(&th, 1, 0.0, &st, &e2) == CONING_EINPUT,
          "zero cone angle");
    coning_aec_params q = p;
    q.sigma0 = 0.0;
    q.lambda1 = q.lambda2 = 0.0;
    coning_aec_theory tq;
    CHECK(coning_aec_theory_init(&tq, &q, NULL, &e2) == CONING_EINPUT &&
              strstr(e2.msg, "sigma0"),
          "zero spin: '%s'", e2.msg);
    coning_aec_theory_search bad = s;
    bad.theta_max = bad.theta_min * 0.5;
    coning_aec_theory_result r2;
    CHECK(coning_aec_theory_solve(&th, &bad, &r2, &e2) == CONING_EINPUT &&
              strstr(e2.msg, "theta_min"),
          "bad scan range: '%s'", e2.msg);
  }
  return check_report("aec_theory");
}
