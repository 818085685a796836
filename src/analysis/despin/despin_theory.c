/* despin_theory.c: near-resonant motion of the despin spacecraft for zero
 * motor torque, seed 001 Sec. VI: the integrals (35), (37)-(38), the
 * phase-plane curves (40), the quartic (42), its roots
 * (gsl_poly_complex_solve), the Jacobian-elliptic solutions (43)/(44)
 * (gsl_sf_elljac_e, gsl_sf_ellint_Kcomp, gsl_sf_ellint_F) and the
 * classification of Fig. 7. The analysis `near_resonance` is in
 * near_resonance.c.
 *
 * Readings adopted (docs/despin-averaging.md has the derivations):
 *  - Eq. (38a) prints d0 = C* [1/A + 1/B1] - 2K/A; solving Eq. (38d) for
 *    L3 with x2 = C* - L1 gives C*^2 [1/A + 1/B1] - 2K/A (the square is
 *    lost in the OCR; d1 and d2 of (38b)-(38c) come out as printed).
 *  - Eq. (37) as printed, L3 = N/[mu eps (C* - L1)/C], N = d0 + d1 L1 +
 *    d2 L1^2, is consistent with (38); the coefficients of Eq. (42) then
 *    hold with every d_j replaced by A d_j, i.e.
 *      P(L1) = (eps mu A/2C)^2 (C* - L1)^2 (1 - L1^2) - (A N/2)^2,
 *    which is (dL1/dtau)^2 from Eq. (41) and L2^2 = 1 - L1^2 - L3^2.
 *  - GSL conventions: gsl_sf_ellint_Kcomp(k) and gsl_sf_ellint_F(phi, k)
 *    take the modulus k; gsl_sf_elljac_e(u, m) takes the parameter
 *    m = k^2.
 *  - Ref. (43), lower interval z4 <= L1 <= z3 (Byrd & Friedman 256):
 *      sn^2 u = (z1 - z3)(L1 - z4)/[(z3 - z4)(z1 - L1)],
 *    upper interval z2 <= L1 <= z1 (B&F 257, u = 0 at z1, which stays
 *    regular on the separatrix z2 = z3):
 *      sn^2 u = (z2 - z4)(z1 - L1)/[(z1 - z2)(L1 - z4)],
 *    both with k^2 = (z1 - z2)(z3 - z4)/[(z1 - z3)(z2 - z4)] and
 *    lambda = sqrt|a4| sqrt[(z1 - z3)(z2 - z4)]/2, period 2K/lambda in tau
 *    (the paper's T = 2K/(lambda H/A) s). Eq. (44), real roots z1 > z2 and
 *    the pair b +- i c (B&F 259): with Q1^2 = (z1 - b)^2 + c^2,
 *    Q2^2 = (z2 - b)^2 + c^2, cn u = [(z1 - L1) Q2 - (L1 - z2) Q1] /
 *    [(z1 - L1) Q2 + (L1 - z2) Q1], k^2 = [(z1 - z2)^2 - (Q1 - Q2)^2] /
 *    (4 Q1 Q2), lambda = sqrt(|a4| Q1 Q2), period 4K/lambda. */
#include <complex.h>
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_poly.h>
#include <gsl/gsl_sf_ellint.h>
#include <gsl/gsl_sf_elljac.h>
#include "coning/despin_avg.h"

const char *coning_despin_nr_class_name(int cls)
{
  static const char *const names[] = {"imaginary",
                                      "single-mode circulation",
                                      "two-mode circulation",
                                      "libration",
                                      "separatrix",
                                      "equilibrium"};
  return cls >= 0 && cls <= CONING_NR_EQUILIBRIUM ? names[cls] : "unknown";
}

/* d_j of Eqs. (38a)-(38c) (per unit inertia, C*^2 in d0). */
static void dcoef(const coning_despin_avg_params *p, double Cs, double Kc,
                  double d[3])
{
  d[0] = Cs * Cs * (1.0 / p->A + 1.0 / p->B1) - 2.0 * Kc / p->A;
  d[1] = -Cs * (4.0 / p->A + 2.0 / p->B1);
  d[2] = 4.0 / p->A - (p->B + p->C) / (2.0 * p->B * p->C) + 1.0 / p->B1;
}

/* a_j of Eq. (42) with d_j -> A d_j (file comment). */
static void acoef(const coning_despin_avg_params *p, double Cs, double Kc,
                  double a[5])
{
  double d[3];
  dcoef(p, Cs, Kc, d);
  const double d0 = p->A * d[0], d1 = p->A * d[1], d2 = p->A * d[2];
  const double q = gsl_pow_2(p->mu * p->eps * p->A / p->C);
  a[4] = -(q + d2 * d2) / 4.0;
  a[3] = (q * Cs - d1 * d2) / 2.0;
  a[2] = (q * (1.0 - Cs * Cs) - 2.0 * d0 * d2 - d1 * d1) / 4.0;
  a[1] = -(q * Cs + d0 * d1) / 2.0;
  a[0] = (q * Cs * Cs - d0 * d0) / 4.0;
}

double coning_despin_nr_L3(const coning_despin_avg_params *p, double Cstar,
                           double Kc, double L1)
{
  double d[3];
  dcoef(p, Cstar, Kc, d);
  /* Eq. (37) */
  return (d[0] + d[1] * L1 + d[2] * L1 * L1) /
         (p->mu * p->eps * (Cstar - L1) / p->C);
}

double coning_despin_nr_cos_y1(const coning_despin_avg_params *p, double Cstar,
                               double Kc, double L1)
{
  return coning_despin_nr_L3(p, Cstar, Kc, L1) / sqrt(1.0 - L1 * L1);
}

/* P(L1) and dP/dL1 in the factored form (k (C* - L1))^2 (1 - L1^2) - (A N/2)^2:
 * near the roots the monomial sum cancels from ~1e2 down to ~1e-9, the
 * factored form keeps ~1e-18 (the roots fix the solution's phase) */
static double P_eval(const coning_despin_nr *nr, double L, double *dP)
{
  const double q4 = nr->q / 4.0, x = nr->Cstar - L, w = 1.0 - L * L;
  const double N = (nr->D[2] * L + nr->D[1]) * L + nr->D[0];
  const double dN = 2.0 * nr->D[2] * L + nr->D[1];
  if (dP) *dP = q4 * (-2.0 * x * w - 2.0 * L * x * x) - 0.5 * N * dN;
  return q4 * x * x * w - 0.25 * N * N;
}

double coning_despin_nr_P(const coning_despin_nr *nr, double L1)
{
  return P_eval(nr, L1, NULL);
}

static int cmp_desc(const void *x, const void *y)
{
  const double *a = x, *b = y;
  return (a[0] < b[0]) - (a[0] > b[0]);
}

/* Roots of Eq. (42), sorted by decreasing real part. */
static int quartic_roots(const double a[5], double zr[4], double zi[4],
                         coning_err *err)
{
  double z[8], pair[4][2];
  gsl_poly_complex_workspace *w = gsl_poly_complex_workspace_alloc(5);
  if (!w) return coning_errf(err, CONING_ENOMEM, "near_resonance: no memory");
  const int st = gsl_poly_complex_solve(a, 5, w, z);
  gsl_poly_complex_workspace_free(w);
  if (st)
    return coning_errf(err, CONING_ENUMERIC,
                       "near_resonance: the quartic of 001 Eq. (42) did not "
                       "solve (%s)",
                       gsl_strerror(st));
  for (int i = 0; i < 4; i++)
    pair[i][0] = z[2 * i], pair[i][1] = z[2 * i + 1];
  qsort(pair, 4, sizeof pair[0], cmp_desc);
  for (int i = 0; i < 4; i++)
    zr[i] = pair[i][0], zi[i] = pair[i][1];
  return CONING_OK;
}

/* sn^2 (form 43) or cn (form 44) of the solution at L1. */
static double elliptic_arg(const coning_despin_nr *nr, double L)
{
  const double *z = nr->z;
  if (nr->form == 44) {
    const double Q1 = hypot(z[0] - z[2], z[3]);
    const double Q2 = hypot(z[1] - z[2], z[3]);
    const double num = (z[0] - L) * Q2 - (L - z[1]) * Q1;
    const double den = (z[0] - L) * Q2 + (L - z[1]) * Q1;
    return fmax(-1.0, fmin(1.0, num / den));
  }
  double s2;
  if (nr->mode == 1) /* upper interval [z2, z1]; u = 0 at z1 */
    s2 = (z[1] - z[3]) * (z[0] - L) / ((z[0] - z[1]) * (L - z[3]));
  else /* lower interval [z4, z3] */
    s2 = (z[0] - z[2]) * (L - z[3]) / ((z[2] - z[3]) * (z[0] - L));
  return isfinite(s2) ? fmax(0.0, fmin(1.0, s2)) : 1.0;
}

double coning_despin_nr_L1(const coning_despin_nr *nr, double tau)
{
  if (nr->cls == CONING_NR_IMAGINARY) return NAN;
  if (nr->cls == CONING_NR_EQUILIBRIUM || !(nr->hi > nr->lo)) return nr->L1;
  const double u = nr->u0 + nr->lambda * tau, m = nr->k * nr->k;
  double sn, cn, dn;
  if (gsl_sf_elljac_e(u, m, &sn, &cn, &dn)) return NAN;
  const double *z = nr->z;
  if (nr->form == 44) {
    const double Q1 = hypot(z[0] - z[2], z[3]), Q2 = hypot(z[1] - z[2], z[3]);
    return (z[0] * Q2 + z[1] * Q1 - cn * (z[0] * Q2 - z[1] * Q1)) /
           ((Q1 + Q2) + cn * (Q1 - Q2));
  }
  const double s2 = sn * sn;
  if (nr->mode == 1)
    return (z[0] * (z[1] - z[3]) + z[3] * (z[0] - z[1]) * s2) /
           ((z[1] - z[3]) + (z[0] - z[1]) * s2);
  return (z[3] * (z[0] - z[2]) + z[0] * (z[2] - z[3]) * s2) /
         ((z[0] - z[2]) + (z[2] - z[3]) * s2);
}

/* A branch of P: A N(L)/2 - sg k (C* - L) sqrt(1 - L^2) (classify()). */
static double branch(const coning_despin_nr *nr, double kq, int sg, double L)
{
  const double N = (nr->D[2] * L + nr->D[1]) * L + nr->D[0];
  return 0.5 * N - sg * kq * (nr->Cstar - L) * sqrt(1.0 - L * L);
}

/* Complex Newton on P in factored form (a polynomial: no branch cut). */
static void complex_polish(const coning_despin_nr *nr, double *re, double *im)
{
  double complex z = *re + I * *im;
  const double q4 = nr->q / 4.0;
  for (int it = 0; it < 50; it++) {
    const double complex x = nr->Cstar - z, w = 1.0 - z * z;
    const double complex N = (nr->D[2] * z + nr->D[1]) * z + nr->D[0];
    const double complex dN = 2.0 * nr->D[2] * z + nr->D[1];
    const double complex P = q4 * x * x * w - 0.25 * N * N;
    const double complex dP =
        q4 * (-2.0 * x * w - 2.0 * z * x * x) - 0.5 * N * dN;
    if (!(cabs(dP) > 0.0)) break;
    const double complex dz = P / dP;
    z -= dz;
    if (cabs(dz) <= 4.0 * DBL_EPSILON * cabs(z)) break;
  }
  if (isfinite(creal(z)) && isfinite(cimag(z))) *re = creal(z), *im = cimag(z);
}

/* Classify and set up the solution through L1 (dir: sign of dL1/dtau). */
static int classify(const coning_despin_avg_params *p, coning_despin_nr *nr,
                    double L, double dir, int turning, double tol,
                    coning_err *err)
{
  /* Roots. P = -h(+1) h(-1), h(sg) = A N/2 - sg k (C* - L1) sqrt(1 - L1^2):
   * the surface (37) meets the circle L3 = +-sqrt(1 - L1^2). Each branch is
   * a convex parabola plus a small smooth term, so its real roots are found
   * from its minimum: two (bisection to full precision), one double
   * (tangency: the minimum is within (1/8) h'' tol^2 of zero, i.e. the two
   * roots would be closer than tol) or none (a complex pair, polished by
   * complex Newton from the gsl_poly_complex_solve roots of Eq. 42). The
   * monomial quartic alone loses the roots to cancellation: its values
   * near them are ~1e-9 from coefficients ~1e2, which splits a double root
   * by ~4e-6 at eps = 0.4 and by ~1e-4 at eps = 0.004. */
  int rc = quartic_roots(nr->a, nr->zr, nr->zi, err);
  if (rc) return rc;
  double re[4], cz[2] = {NAN, NAN};
  int nre = 0, ncx = 0;
  const double kq = 0.5 * sqrt(nr->q);
  const double thr = 0.125 * nr->D[2] * tol * tol;
  for (int sg = -1; sg <= 1; sg += 2) {
    /* grid uniform in theta-bar (L1 = cos theta: fine near L1 = 1, where
     * sqrt(1 - L1^2) bends the branch) */
    enum { NG = 4096 };
    double hp = NAN, hpp = NAN, hmin = INFINITY, Lmin = 0.0;
    int found = 0;
    for (int i = 1; i < NG && nre < 4; i++) {
      const double L = cos(M_PI * i / NG), h = branch(nr, kq, sg, L);
      if (h < hmin) hmin = h, Lmin = L;
      if (i > 1 && (h > 0) != (hp > 0)) { /* simple root in the cell */
        double lo = cos(M_PI * (i - 1) / NG), hi = L, flo = hp;
        for (int it = 0; it < 200 && fabs(hi - lo) > 2.0 * DBL_EPSILON; it++) {
          const double c = 0.5 * (lo + hi), fc = branch(nr, kq, sg, c);
          if ((fc > 0) == (flo > 0))
            lo = c, flo = fc;
          else
            hi = c;
        }
        re[nre++] = 0.5 * (lo + hi);
        found++;
      } else if (i > 2 && nre < 3 &&
                 ((hp > 0 && h > 0 && hpp > 0 && hp < h && hp < hpp) ||
                  (hp < 0 && h < 0 && hpp < 0 && hp > h && hp > hpp))) {
        /* a local extremum of the grid on one side of zero (a minimum
         * above it or a maximum below it): refine it (golden section on
         * se h); within thr of zero a tangency (double root), across zero
         * two roots inside the cells */
        const double se = hp > 0 ? 1.0 : -1.0;
        const double gr = 0.5 * (sqrt(5.0) - 1.0);
        double a = M_PI * (i - 2) / NG, b = M_PI * i / NG;
        double x1 = b - gr * (b - a), x2 = a + gr * (b - a);
        double f1 = se * branch(nr, kq, sg, cos(x1));
        double f2 = se * branch(nr, kq, sg, cos(x2));
        for (int it = 0; it < 200 && b - a > 4.0 * DBL_EPSILON; it++) {
          if (f1 < f2) {
            b = x2, x2 = x1, f2 = f1, x1 = b - gr * (b - a);
            f1 = se * branch(nr, kq, sg, cos(x1));
          } else {
            a = x1, x1 = x2, f1 = f2, x2 = a + gr * (b - a);
            f2 = se * branch(nr, kq, sg, cos(x2));
          }
        }
        const double tm = 0.5 * (a + b), hm = se * branch(nr, kq, sg, cos(tm));
        if (hm <= thr) {
          if (hm >= -thr) {
            re[nre++] = cos(tm);
            re[nre++] = cos(tm);
          } else {
            const double ends[2] = {M_PI * (i - 2) / NG, M_PI * i / NG};
            for (int e = 0; e < 2; e++) {
              double lo = e ? tm : ends[0], hi = e ? ends[1] : tm;
              double flo = branch(nr, kq, sg, cos(lo));
              for (int it = 0; it < 200 && hi - lo > 2.0 * DBL_EPSILON; it++) {
                const double c = 0.5 * (lo + hi);
                const double fc = branch(nr, kq, sg, cos(c));
                if ((fc > 0) == (flo > 0))
                  lo = c, flo = fc;
                else
                  hi = c;
              }
              re[nre++] = cos(0.5 * (lo + hi));
            }
          }
          found += 2;
        }
      }
      hpp = hp;
      hp = h;
    }
    (void)hmin;
    (void)found;
    (void)Lmin;
  }
  if (nre == 2) {
    /* the complex pair: deflate the quartic by the two real roots, then
     * Newton on P in factored form (complex) */
    const double *a4 = nr->a;
    /* P/(a4) = (L^2 - s L + p)(L^2 + bq L + cq), s = z1 + z2, p = z1 z2 */
    const double sr = re[0] + re[1], pr = re[0] * re[1];
    const double bq = a4[3] / a4[4] + sr, cq = a4[0] / (a4[4] * pr);
    double br = -0.5 * bq, bi = sqrt(fmax(0.0, cq - br * br));
    complex_polish(nr, &br, &bi);
    cz[0] = br, cz[1] = fabs(bi);
    ncx = 1;
  }
  for (int i = 1; i < nre; i++)
    for (int j = i; j > 0 && re[j] > re[j - 1]; j--) {
      const double t = re[j];
      re[j] = re[j - 1];
      re[j - 1] = t;
    }
  /* report the refined roots: real ones first, then the pair */
  for (int i = 0; i < 4; i++) {
    if (i < nre)
      nr->zr[i] = re[i], nr->zi[i] = 0.0;
    else if (ncx)
      nr->zr[i] = cz[0], nr->zi[i] = (i == nre) ? cz[1] : -cz[1];
  }
  nr->nreal = nre;
  nr->cls = CONING_NR_IMAGINARY;
  nr->mode = 0;
  nr->degenerate = 0;
  nr->lo = nr->hi = NAN;
  nr->k = nr->K = nr->lambda = nr->u0 = NAN;
  nr->T_tau = nr->T_s = NAN;
  nr->form = 0;
  for (int i = 0; i < 2; i++)
    nr->theta_min[i] = nr->theta_max[i] = nr->w_hf[i] = nr->w_hf_paper[i] = NAN;
  if (nre == 4) {
    memcpy(nr->z, re, sizeof re);
    nr->form = 43;
    const double *z = re;
    nr->theta_min[0] = acos(fmin(1.0, z[0]));
    nr->theta_max[0] = acos(fmin(1.0, z[1]));
    nr->theta_min[1] = acos(fmin(1.0, z[2]));
    nr->theta_max[1] = acos(fmin(1.0, z[3]));
    const int d12 = z[0] - z[1] <= tol, d23 = z[1] - z[2] <= tol;
    const int d34 = z[2] - z[3] <= tol;
    if (L >= z[1] - tol && L <= z[0] + tol)
      nr->mode = 1;
    else if (L >= z[3] - tol && L <= z[2] + tol)
      nr->mode = 2;
    else
      return CONING_OK; /* P < 0 at the point: imaginary */
    if (d23 && L >= z[2] - tol && L <= z[1] + tol) {
      /* on the saddle itself: the separatrix through the point */
      nr->mode = (dir >= 0) ? 1 : 2;
    }
    nr->lo = nr->mode == 1 ? z[1] : z[3];
    nr->hi = nr->mode == 1 ? z[0] : z[2];
    if ((nr->mode == 1 && d12) || (nr->mode == 2 && d34)) {
      nr->cls = CONING_NR_EQUILIBRIUM; /* the point is a tangency */
      nr->lo = nr->hi = L;
      nr->T_tau = nr->T_s = 0.0;
      nr->k = 0.0;
    } else {
      double k2 =
          (z[0] - z[1]) * (z[2] - z[3]) / ((z[0] - z[2]) * (z[1] - z[3]));
      if (d12 || d34) {
        k2 = 0.0; /* Fig. 7e: tangency outside the motion, trigonometric */
        nr->degenerate = 1;
      }
      if (d23) k2 = 1.0; /* Fig. 7d: hyperbolic, infinite period */
      nr->k = sqrt(k2);
      nr->lambda =
          0.5 * sqrt(fabs(nr->a[4])) * sqrt((z[0] - z[2]) * (z[1] - z[3]));
      if (k2 < 1.0) {
        gsl_sf_result K;
        if (gsl_sf_ellint_Kcomp_e(nr->k, GSL_PREC_DOUBLE, &K))
          return coning_errf(err, CONING_ENUMERIC,
                             "near_resonance: K(k = %g) failed", nr->k);
        nr->K = K.val;
        nr->T_tau = 2.0 * nr->K / nr->lambda;
      } else {
        nr->K = nr->T_tau = INFINITY;
      }
    }
  } else if (nre == 2) {
    nr->form = 44;
    const double b = cz[0], c = cz[1];
    nr->z[0] = re[0];
    nr->z[1] = re[1];
    nr->z[2] = b;
    nr->z[3] = c;
    nr->theta_min[0] = nr->theta_min[1] = acos(fmin(1.0, re[0]));
    nr->theta_max[0] = nr->theta_max[1] = acos(fmin(1.0, re[1]));
    if (!(L >= re[1] - tol && L <= re[0] + tol)) return CONING_OK;
    nr->lo = re[1];
    nr->hi = re[0];
    if (re[0] - re[1] <= tol) {
      nr->cls = CONING_NR_EQUILIBRIUM;
      nr->lo = nr->hi = L;
      nr->T_tau = nr->T_s = 0.0;
      nr->k = 0.0;
    } else {
      const double Q1 = hypot(re[0] - b, c), Q2 = hypot(re[1] - b, c);
      const double k2 =
          (gsl_pow_2(re[0] - re[1]) - gsl_pow_2(Q1 - Q2)) / (4.0 * Q1 * Q2);
      nr->k = sqrt(fmax(0.0, fmin(1.0, k2)));
      nr->lambda = sqrt(fabs(nr->a[4]) * Q1 * Q2);
      gsl_sf_result K;
      if (gsl_sf_ellint_Kcomp_e(nr->k, GSL_PREC_DOUBLE, &K))
        return coning_errf(err, CONING_ENUMERIC,
                           "near_resonance: K(k = %g) failed", nr->k);
      nr->K = K.val;
      nr->T_tau = 4.0 * nr->K / nr->lambda;
    }
  } else {
    return CONING_OK;
  }
  if (nr->cls != CONING_NR_EQUILIBRIUM) {
    /* circulation or libration: cos y1 = +-1 at the turning points (L2 =
     * 0); the same sign at both ends means y1 never reaches the other pole */
    const double c_lo = coning_despin_nr_L3(p, nr->Cstar, nr->Kc, nr->lo);
    const double c_hi = coning_despin_nr_L3(p, nr->Cstar, nr->Kc, nr->hi);
    if (nr->k == 1.0)
      nr->cls = CONING_NR_SEPARATRIX;
    else if ((c_lo > 0) == (c_hi > 0))
      nr->cls = CONING_NR_LIBRATION;
    else
      nr->cls = nre == 4 && !nr->degenerate ? CONING_NR_CIRC2 : CONING_NR_CIRC1;
    /* phase: u0 from the point, u increasing means L1 increasing from lo;
     * a start on a turning point (sin y1 = 0) takes the end exactly: there
     * a root error d would cost sqrt(d) in u */
    if (turning) {
      const int at_hi = fabs(L - nr->hi) < fabs(L - nr->lo);
      const double half = nr->form == 44 ? 2.0 * nr->K : nr->K;
      const int zero_at_hi = nr->form == 43 && nr->mode == 1;
      nr->u0 = (at_hi == zero_at_hi) ? 0.0 : (isfinite(half) ? half : 40.0);
      goto phase_done;
    }
    const double arg = elliptic_arg(nr, fmax(nr->lo, fmin(nr->hi, L)));
    const double ph = nr->form == 44 ? acos(arg) : asin(sqrt(arg));
    gsl_sf_result F;
    if (nr->k < 1.0 || ph < M_PI_2) {
      if (gsl_sf_ellint_F_e(ph, nr->k, GSL_PREC_DOUBLE, &F))
        return coning_errf(err, CONING_ENUMERIC,
                           "near_resonance: F(%g, %g) failed", ph, nr->k);
      /* u grows with L1 except on the upper interval of (43) */
      const int up = nr->form == 43 && nr->mode == 1 ? -1 : 1;
      nr->u0 = up * dir >= 0 ? F.val : -F.val;
    } else {
      nr->u0 = 0.0;
    }
  }
phase_done:
  nr->T_s = nr->T_tau / p->tau_rate;
  /* high-frequency mode (Sec. VI, last paragraph before "Effects of nonzero
   * T"): 2 H Lambda_phi/A, Lambda_phi = [A/C + A/B - 4] L1/2 + C*, at the
   * largest and smallest real root; and H (Lambda_phi + Lambda_alpha)/A at
   * the ends of the motion */
  const double zmax = nr->form == 43 ? nr->z[0] : nr->z[0];
  const double zmin = nr->form == 43 ? nr->z[3] : nr->z[1];
  const double kk = 0.5 * (p->A / p->C + p->A / p->B - 4.0);
  nr->w_hf_paper[0] = 2.0 * p->tau_rate * (kk * zmax + nr->Cstar);
  nr->w_hf_paper[1] = 2.0 * p->tau_rate * (kk * zmin + nr->Cstar);
  if (isfinite(nr->lo)) {
    const double e[2] = {nr->hi, nr->lo};
    for (int i = 0; i < 2; i++)
      nr->w_hf[i] =
          p->tau_rate * (coning_despin_avg_Lphi(p, e[i], nr->Cstar - e[i]) +
                         coning_despin_avg_Lalpha(p, e[i], nr->Cstar - e[i]));
  }
  return CONING_OK;
}

static int nr_setup(const coning_despin_avg_params *p0, double Cs, double Kc,
                    double L, double dir, int turning, double tol,
                    coning_despin_nr *nr, coning_err *err)
{
  coning_despin_avg_params p = *p0;
  p.order = CONING_DESPIN_AVG_PAPER;
  if (!(p.eps * p.mu != 0.0))
    return coning_errf(err, CONING_EINPUT,
                       "near_resonance: eps mu = 0: no resonant coupling "
                       "(001 Eq. 32 needs both P and B != C)");
  nr->Cstar = Cs;
  nr->Kc = Kc;
  double d[3];
  dcoef(&p, Cs, Kc, d);
  nr->d0 = d[0];
  nr->d1 = d[1];
  nr->d2 = d[2];
  acoef(&p, Cs, Kc, nr->a);
  nr->q = gsl_pow_2(p.mu * p.eps * p.A / p.C);
  for (int j = 0; j < 3; j++)
    nr->D[j] = p.A * d[j];
  /* default: rounding in P (coefficients ~1e2, values ~1e-9 near the
   * roots) splits a double root by sqrt(DBL_EPSILON sum|a_j| / |P''|),
   * about 4e-6 for the Ref. 4 data; 1e-5 sits above that and far below
   * the 3e-3 spacing of distinct roots */
  return classify(&p, nr, L, dir, turning, tol > 0 ? tol : 1e-5, err);
}

int coning_despin_nr_solve(const coning_despin_avg_params *p, double L1,
                           double x2, double y1, double root_tol,
                           coning_despin_nr *nr, coning_err *err)
{
  coning_despin_avg_params q = *p;
  q.order = CONING_DESPIN_AVG_PAPER;
  memset(nr, 0, sizeof *nr);
  nr->L1 = L1;
  nr->x2 = x2;
  nr->y1 = y1;
  if (!(L1 > -1.0 && L1 < 1.0))
    return coning_errf(err, CONING_EINPUT,
                       "near_resonance: L1 = %g must lie in (-1, 1)", L1);
  const double Kc = coning_despin_avg_hamiltonian(&q, L1, x2, y1);
  const double dir = coning_despin_avg_coupling(&q, L1, x2) * sin(y1);
  /* at a turning point (sin y1 = 0) L1 is at lo (y1 = 0 or pi) or hi; the
   * solution phase then comes from which end it is */
  return nr_setup(p, L1 + x2, Kc, L1, dir == 0.0 ? 1.0 : dir,
                  fabs(sin(y1)) <= 4.0 * DBL_EPSILON * (1.0 + fabs(y1)),
                  root_tol, nr, err);
}

int coning_despin_nr_from_integrals(const coning_despin_avg_params *p,
                                    double Cstar, double Kc, double L1_hint,
                                    double root_tol, coning_despin_nr *nr,
                                    coning_err *err)
{
  memset(nr, 0, sizeof *nr);
  nr->L1 = L1_hint;
  nr->x2 = Cstar - L1_hint;
  nr->y1 = NAN;
  return nr_setup(p, Cstar, Kc, L1_hint, 1.0, 0, root_tol, nr, err);
}

size_t coning_despin_nr_period(const double *t, const double *L1, size_t n,
                               double *T_s, double *L1_min, double *L1_max)
{
  double lo = INFINITY, hi = -INFINITY;
  for (size_t i = 0; i < n; i++)
    lo = fmin(lo, L1[i]), hi = fmax(hi, L1[i]);
  *L1_min = lo;
  *L1_max = hi;
  *T_s = NAN;
  if (!(hi > lo)) return 0;
  const double mid = 0.5 * (lo + hi), band = 0.25 * (hi - lo);
  int state = 0; /* -1 below mid - band/2, +1 above mid + band/2 */
  double tcross = NAN, first = NAN, last = NAN;
  size_t nc = 0;
  for (size_t i = 0; i < n; i++) {
    if (i > 0 && L1[i - 1] < mid && L1[i] >= mid)
      tcross = t[i - 1] +
               (mid - L1[i - 1]) / (L1[i] - L1[i - 1]) * (t[i] - t[i - 1]);
    if (L1[i] < mid - 0.5 * band)
      state = -1;
    else if (L1[i] > mid + 0.5 * band) {
      if (state == -1 && isfinite(tcross)) {
        if (nc == 0) first = tcross;
        last = tcross;
        nc++;
      }
      state = 1;
    }
  }
  if (nc < 2) return 0;
  *T_s = (last - first) / (double)(nc - 1);
  return nc - 1;
}

/* ---- recovering eps, C*, K from printed roots -------------------------- */
static void fit_resid(const coning_despin_avg_params *p0, const double v[3],
                      const double z[4], double r[8])
{
  coning_despin_avg_params p = *p0;
  double a[5], zr[4], zi[4];
  p.eps = v[0];
  acoef(&p, v[1], v[2], a);
  coning_err e;
  if (quartic_roots(a, zr, zi, &e)) {
    for (int i = 0; i < 8; i++)
      r[i] = 1.0;
    return;
  }
  for (int i = 0; i < 4; i++) {
    r[i] = zr[i] - z[i];
    r[4 + i] = zi[i]; /* complex roots are penalised like misplaced ones */
  }
}

int coning_despin_nr_fit_roots(const coning_despin_avg_params *p,
                               const double z[4], double eps_fixed, double *eps,
                               double *Cstar, double *Kc, double *rms,
                               coning_err *err)
{
  coning_despin_avg_params q = *p;
  q.order = CONING_DESPIN_AVG_PAPER;
  const int nv = eps_fixed > 0 ? 2 : 3, off = 3 - nv;
  /* start: C* from the vertex of N(L1), which lies at the mean root:
   * L_v = -d1/(2 d2) = C* (4/A + 2/B1)/(2 d2); K from N(L_v) = -d2 w^2
   * with w the mean half-spread of the two root pairs */
  double d[3];
  dcoef(&q, 1.0, 0.0, d);
  const double Lv = 0.25 * (z[0] + z[1] + z[2] + z[3]);
  const double Cs0 = Lv * 2.0 * d[2] / (-d[1]);
  const double w = 0.25 * ((z[0] - z[3]) + (z[1] - z[2])) * 0.5;
  dcoef(&q, Cs0, 0.0, d);
  const double Nv = d[0] + d[1] * Lv + d[2] * Lv * Lv; /* at K = 0 */
  double v[3] = {eps_fixed > 0 ? eps_fixed : p->eps, Cs0,
                 0.5 * q.A * (Nv + d[2] * w * w)};
  double r[8], lam = 1e-3;
  fit_resid(&q, v, z, r);
  double cost = 0;
  for (int i = 0; i < 8; i++)
    cost += r[i] * r[i];
  for (int it = 0; it < 200; it++) {
    double J[8][3] = {{0}}, rp[8], rm[8];
    for (int j = off; j < 3; j++) {
      double vp[3] = {v[0], v[1], v[2]}, vm[3] = {v[0], v[1], v[2]};
      const double h = 1e-7 * fmax(1e-3, fabs(v[j]));
      vp[j] += h;
      vm[j] -= h;
      fit_resid(&q, vp, z, rp);
      fit_resid(&q, vm, z, rm);
      for (int i = 0; i < 8; i++)
        J[i][j] = (rp[i] - rm[i]) / (2 * h);
    }
    /* Levenberg-Marquardt step on the active parameters */
    double M[3][3] = {{0}}, g[3] = {0};
    for (int a = off; a < 3; a++) {
      for (int b = off; b < 3; b++)
        for (int i = 0; i < 8; i++)
          M[a][b] += J[i][a] * J[i][b];
      for (int i = 0; i < 8; i++)
        g[a] -= J[i][a] * r[i];
    }
    int improved = 0;
    for (int tries = 0; tries < 20 && !improved; tries++) {
      double S[3][4];
      for (int a = 0; a < 3; a++) {
        for (int b = 0; b < 3; b++)
          S[a][b] = (a >= off && b >= off) ? M[a][b] : (a == b ? 1.0 : 0.0);
        S[a][a] += a >= off ? lam * (M[a][a] + DBL_EPSILON) : 0.0;
        S[a][3] = a >= off ? g[a] : 0.0;
      }
      for (int c = 0; c < 3; c++) /* Gauss-Jordan with partial pivoting */
      {
        int piv = c;
        for (int a = c + 1; a < 3; a++)
          if (fabs(S[a][c]) > fabs(S[piv][c])) piv = a;
        for (int b = 0; b < 4; b++) {
          const double t = S[c][b];
          S[c][b] = S[piv][b];
          S[piv][b] = t;
        }
        for (int a = 0; a < 3; a++)
          if (a != c) {
            const double f = S[a][c] / S[c][c];
            for (int b = c; b < 4; b++)
              S[a][b] -= f * S[c][b];
          }
      }
      double vn[3] = {v[0], v[1], v[2]}, rn[8], cn = 0;
      for (int a = off; a < 3; a++)
        vn[a] += S[a][3] / S[a][a];
      fit_resid(&q, vn, z, rn);
      for (int i = 0; i < 8; i++)
        cn += rn[i] * rn[i];
      if (isfinite(cn) && cn < cost) {
        const double drop = cost - cn;
        memcpy(v, vn, sizeof v);
        memcpy(r, rn, sizeof r);
        cost = cn;
        lam = fmax(lam / 10.0, 1e-12);
        improved = 1;
        if (drop < 1e-14 * (cost + 1e-30)) it = 1000;
      } else {
        lam *= 10.0;
      }
    }
    if (!improved) break;
  }
  double s = 0;
  for (int i = 0; i < 4; i++)
    s += r[i] * r[i] + r[4 + i] * r[4 + i];
  *eps = v[0];
  *Cstar = v[1];
  *Kc = v[2];
  *rms = sqrt(s / 4.0);
  if (!isfinite(*rms))
    return coning_errf(err, CONING_ENUMERIC,
                       "near_resonance: the root fit diverged");
  return CONING_OK;
}
