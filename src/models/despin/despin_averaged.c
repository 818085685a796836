/* despin_averaged.c: the averaged near-resonant despin dynamics of seed 001
 * Sec. VI -- Eq. (32) (order "paper") and Eq. (32) completed by the
 * second-order averaging terms (order "second"), the transformation (33)
 * and the integrals (35), (38d). See coning/despin_avg.h for the
 * Hamiltonian form and docs/despin-averaging.md for the derivations.
 *
 * Readings adopted where the OCR of Sec. VI is damaged:
 *  - Eq. (32d) "(x1/x2) sqrt(1 - x1^2)" is read (x2/x1) sqrt(1 - x1^2), as
 *    in Eq. (32c): both follow from the cos(phi - alpha) terms of Eqs.
 *    (26b) and (26d), and only this reading makes Eq. (38d) a Hamiltonian
 *    of Eqs. (32).
 *  - Eq. (33d) "(y2 - y2)/2" is read (y2 - y1)/2; "sin y2" in (33c) is
 *    sin y2-bar.
 *  - Eq. (33): the first-order generator W of the header is used; it gives
 *    b1..b3 of the print with (2 - mu)/2 -> 1 and with the sign of the
 *    mu b1 terms fixed by the re-derived Eq. (26a).
 * Integrated in t (seconds): d/dt = (H/A) d/dtau; the motor torque enters
 * Eq. (32b) as A T/H^2 per tau, i.e. T/H per second. */
#include <math.h>
#include <float.h>
#include <stddef.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>
#include "coning/despin.h"
#include "coning/despin_avg.h"
#include "despin_impl.h"

enum { L1S = CONING_DESPIN_AVG_L1, X2S = CONING_DESPIN_AVG_X2 };
enum { Y1S = CONING_DESPIN_AVG_Y1, Y2S = CONING_DESPIN_AVG_Y2 };

/* ---- a first-order dual number in (L1, x2): value and both partials ---- */
typedef struct {
  double v, c, p;
} dual;

static dual dadd(dual a, dual b)
{
  return (dual){a.v + b.v, a.c + b.c, a.p + b.p};
}
static dual dscale(double k, dual a)
{
  return (dual){k * a.v, k * a.c, k * a.p};
}
static dual dmul(dual a, dual b)
{
  return (dual){a.v * b.v, a.c * b.v + a.v * b.c, a.p * b.v + a.v * b.p};
}
static dual ddiv(dual a, dual b)
{
  const double q = a.v / b.v;
  return (dual){q, (a.c - q * b.c) / b.v, (a.p - q * b.p) / b.v};
}
static dual dsqrt(dual a)
{
  const double r = sqrt(a.v);
  return (dual){r, 0.5 * a.c / r, 0.5 * a.p / r};
}

/* The second-order terms F (detuning) and G (resonant, multiplies cos y1)
 * of the averaged Hamiltonian, with their partials. With
 *   K1 = h_a cos 2phi + h_b cos(phi + alpha) (non-resonant part of Eq. 26),
 *   h_a = (mu A/4C)(1 - L1^2),  h_b = -eps (2 - mu)(A/2C) x2 sqrt(1-L1^2),
 * frequencies omega = (-Lambda_phi, -Lambda_alpha), the Lie-series average
 * (1/2)<{K1, W}> gives, for each harmonic m, -(1/4) m.d/dp [h_m^2/(m.omega)]
 * (F) and, from the pair 2phi and phi + alpha, whose difference phi - alpha
 * is resonant, G = -(1/4)[h_a (a.d)(h_b/b.w) + (h_b/b.w)(b.d) h_a + h_b
 * (b.d)(h_a/a.w) + (h_a/a.w)(a.d) h_b], a = (2,0), b = (1,1). In closed
 * form (s2 = 1 - L1^2, L = Lambda_phi, S = Lambda_phi + Lambda_alpha):
 *   F = (nu^2/4)[-4 L1 s2/L - s2^2 sig1/L^2]
 *     + (g_n^2/4)[-2 L1 x2^2/S + 2 x2 s2/S + x2^2 s2 (beta - sig)/S^2]
 *   G = (nu g_n/4) x2 sqrt(s2) [4 L1/S + 2 sig s2/S^2 + 2 L1/L
 *                               + sig s2/(2 L^2)]. */
static void second_order(const coning_despin_avg_params *p, double L1,
                         double x2, dual *F, dual *G)
{
  const dual c = {L1, 1.0, 0.0}, x = {x2, 0.0, 1.0};
  const dual s2 = {1.0 - L1 * L1, -2.0 * L1, 0.0};
  const dual s = dsqrt(s2);
  const dual L = dadd(dscale(p->sig1, c), x);
  const dual S = dadd(dscale(p->sig, c), dscale(-p->beta, x));
  const dual L2 = dmul(L, L), S2 = dmul(S, S);
  const dual x2sq = dmul(x, x);
  dual fa = dadd(dscale(-4.0, ddiv(dmul(c, s2), L)),
                 dscale(-p->sig1, ddiv(dmul(s2, s2), L2)));
  dual fb = dadd(dscale(-2.0, ddiv(dmul(c, x2sq), S)),
                 dscale(2.0, ddiv(dmul(x, s2), S)));
  fb = dadd(fb, dscale(p->beta - p->sig, ddiv(dmul(x2sq, s2), S2)));
  *F = dadd(dscale(0.25 * p->nu_a * p->nu_a, fa),
            dscale(0.25 * p->g_n * p->g_n, fb));
  dual br = dadd(dscale(4.0, ddiv(c, S)), dscale(2.0 * p->sig, ddiv(s2, S2)));
  br = dadd(br, dscale(2.0, ddiv(c, L)));
  br = dadd(br, dscale(0.5 * p->sig, ddiv(s2, L2)));
  *G = dscale(0.25 * p->nu_a * p->g_n, dmul(dmul(x, s), br));
}

double coning_despin_avg_Lphi(const coning_despin_avg_params *p, double L1,
                              double x2)
{
  return p->sig1 * L1 + x2; /* Eq. (26b) */
}

double coning_despin_avg_Lalpha(const coning_despin_avg_params *p, double L1,
                                double x2)
{
  return L1 - (1.0 + p->beta) * x2; /* Eq. (26d) */
}

double coning_despin_avg_coupling(const coning_despin_avg_params *p, double L1,
                                  double x2)
{
  double h = -p->g_r * x2 * sqrt(fmax(0.0, 1.0 - L1 * L1));
  if (p->order == CONING_DESPIN_AVG_SECOND) {
    dual F, G;
    second_order(p, L1, x2, &F, &G);
    h += G.v;
  }
  return h;
}

double coning_despin_avg_hamiltonian(const coning_despin_avg_params *p,
                                     double L1, double x2, double y1)
{
  /* Eq. (38d): script-K = (1/2){(1/2)[(C-A)/C + (B-A)/B] L1^2 - 2 L1 x2
   *   + (A/B1 + 1) x2^2 - 2 eps mu [A/(2C)] x2 sqrt(1 - L1^2) cos y1} */
  double K = 0.5 * ((1.0 - p->sig) * L1 * L1 - 2.0 * L1 * x2 +
                    (1.0 + p->beta) * x2 * x2) +
             coning_despin_avg_coupling(p, L1, x2) * cos(y1);
  if (p->order == CONING_DESPIN_AVG_SECOND) {
    dual F, G;
    second_order(p, L1, x2, &F, &G);
    K += F.v;
  }
  return K;
}

void coning_despin_avg_rates(const coning_despin_avg_params *p,
                             const double yb[4], double dtau[4])
{
  const double c = yb[L1S], x = yb[X2S], y1 = yb[Y1S];
  const double s = sqrt(fmax(0.0, 1.0 - c * c));
  /* h_r and its partials; the y1 equations divide by x1-bar = s, singular
   * at theta-bar = 0 as Eq. (32c) is */
  double h = -p->g_r * x * s, hc = p->g_r * x * c / s, hp = -p->g_r * s;
  double Kc = -coning_despin_avg_Lphi(p, c, x);   /* dK0/dL1 */
  double Kp = -coning_despin_avg_Lalpha(p, c, x); /* dK0/dx2 */
  if (p->order == CONING_DESPIN_AVG_SECOND) {
    dual F, G;
    second_order(p, c, x, &F, &G);
    h += G.v;
    hc += G.c;
    hp += G.p;
    Kc += F.c;
    Kp += F.p;
  }
  const double cy = cos(y1), sy = sin(y1);
  /* Hamilton's equations in (L1, phi), (x2, alpha), y1 = phi - alpha:
   * Eqs. (32a)-(32b) as dL1/dtau (Eq. 34, 41) and dx2/dtau, (32c)-(32d) */
  dtau[L1S] = h * sy;
  dtau[X2S] = -h * sy;
  dtau[Y1S] = (Kc + hc * cy) - (Kp + hp * cy);
  dtau[Y2S] = (Kc + hc * cy) + (Kp + hp * cy);
}

/* ---- transformation (33) ------------------------------------------------ */
/* gradient of the generator W at (c, phi, x, alpha): dW/dc, dW/dphi,
 * dW/dx, dW/dalpha (header comment for W) */
static void gen_grad(const coning_despin_avg_params *p, double c, double ph,
                     double x, double al, double g[4])
{
  const double s2 = 1.0 - c * c, s = sqrt(s2);
  const double L = coning_despin_avg_Lphi(p, c, x);
  const double S = L + coning_despin_avg_Lalpha(p, c, x);
  const double s2p = sin(2.0 * ph), c2p = cos(2.0 * ph);
  const double spa = sin(ph + al), cpa = cos(ph + al);
  /* W = -nu s2 sin(2 phi)/(2 L) + g_n x s sin(phi + alpha)/S */
  const double dA_dc = -2.0 * c / L - s2 * p->sig1 / (L * L); /* d(s2/L) */
  const double dA_dx = -s2 / (L * L);
  const double dB_dc = -x * c / (s * S) - x * s * p->sig / (S * S);
  const double dB_dx = s / S + x * s * p->beta / (S * S); /* d(x s/S) */
  g[0] = -0.5 * p->nu_a * s2p * dA_dc + p->g_n * spa * dB_dc;
  g[1] = -p->nu_a * s2 * c2p / L + p->g_n * x * s * cpa / S;
  g[2] = -0.5 * p->nu_a * s2p * dA_dx + p->g_n * spa * dB_dx;
  g[3] = p->g_n * x * s * cpa / S;
}

/* (c, phi, x, alpha) new -> old: old = new + {new, W}, {q, W} = dW/dp,
 * {p, W} = -dW/dq */
static void to_old(const coning_despin_avg_params *p, const double n[4],
                   double o[4])
{
  double g[4];
  gen_grad(p, n[0], n[1], n[2], n[3], g);
  o[0] = n[0] - g[1];
  o[1] = n[1] + g[0];
  o[2] = n[2] - g[3];
  o[3] = n[3] + g[2];
}

void coning_despin_avg_to_normal(const coning_despin_avg_params *p,
                                 const double yb[4], double yn[4])
{
  const double n[4] = {yb[L1S], 0.5 * (yb[Y1S] + yb[Y2S]), yb[X2S],
                       0.5 * (yb[Y2S] - yb[Y1S])};
  double o[4];
  to_old(p, n, o);
  yn[CONING_DESPIN_N_A] = sqrt(fmax(0.0, 1.0 - o[0] * o[0]));
  yn[CONING_DESPIN_N_PHI] = o[1];
  yn[CONING_DESPIN_N_P] = o[2];
  yn[CONING_DESPIN_N_ALPHA] = o[3];
}

int coning_despin_avg_from_normal(const coning_despin_avg_params *p,
                                  const double yn[4], double yb[4],
                                  coning_err *err)
{
  const double a = yn[CONING_DESPIN_N_A];
  /* the map is 2 pi periodic in phi and alpha: invert it on the reduced
   * angles (an absolute residual bar on angles of 1e3 rad, late in a run,
   * would sit below their rounding) and add the whole turns back */
  const double off_phi =
      yn[CONING_DESPIN_N_PHI] - remainder(yn[CONING_DESPIN_N_PHI], 2.0 * M_PI);
  const double off_al = yn[CONING_DESPIN_N_ALPHA] -
                        remainder(yn[CONING_DESPIN_N_ALPHA], 2.0 * M_PI);
  const double z[4] = {sqrt(fmax(0.0, 1.0 - a * a)),
                       yn[CONING_DESPIN_N_PHI] - off_phi, yn[CONING_DESPIN_N_P],
                       yn[CONING_DESPIN_N_ALPHA] - off_al};
  double n[4] = {z[0], z[1], z[2], z[3]}, o[4], r[4];
  /* Newton on to_old(n) = z with a central-difference Jacobian (the map is
   * the identity + O(eps, mu); plain fixed-point iteration diverges at the
   * eps = 0.38 of Ref. 4), step halved until the residual drops */
  const double hstep = 1e-6; /* ~ cbrt(DBL_EPSILON): FD error ~1e-12 */
  to_old(p, n, o);
  double res = 0.0;
  for (int i = 0; i < 4; i++)
    r[i] = o[i] - z[i], res = fmax(res, fabs(r[i]));
  for (int it = 0; it < 60 && isfinite(res); it++) {
    if (res <= 16.0 * DBL_EPSILON) {
      yb[L1S] = n[0];
      yb[X2S] = n[2];
      yb[Y1S] = (n[1] + off_phi) - (n[3] + off_al);
      yb[Y2S] = (n[1] + off_phi) + (n[3] + off_al);
      return CONING_OK;
    }
    double J[4][5];
    for (int j = 0; j < 4; j++) {
      double np_[4], nm[4], op[4], om[4];
      memcpy(np_, n, sizeof np_);
      memcpy(nm, n, sizeof nm);
      np_[j] += hstep, nm[j] -= hstep;
      to_old(p, np_, op);
      to_old(p, nm, om);
      for (int i = 0; i < 4; i++)
        J[i][j] = (op[i] - om[i]) / (2 * hstep);
    }
    for (int i = 0; i < 4; i++)
      J[i][4] = -r[i];
    for (int c = 0; c < 4; c++) { /* Gauss-Jordan, partial pivoting */
      int pv = c;
      for (int i = c + 1; i < 4; i++)
        if (fabs(J[i][c]) > fabs(J[pv][c])) pv = i;
      for (int j = 0; j < 5; j++) {
        const double t = J[c][j];
        J[c][j] = J[pv][j];
        J[pv][j] = t;
      }
      if (!(fabs(J[c][c]) > 0.0)) break;
      for (int i = 0; i < 4; i++)
        if (i != c) {
          const double f = J[i][c] / J[c][c];
          for (int j = c; j < 5; j++)
            J[i][j] -= f * J[c][j];
        }
    }
    double lam = 1.0, nn[4], rn[4], resn = INFINITY;
    for (int tries = 0; tries < 30; tries++, lam *= 0.5) {
      for (int i = 0; i < 4; i++)
        nn[i] = n[i] + lam * J[i][4] / J[i][i];
      if (!(nn[0] > -1.0 && nn[0] < 1.0)) continue;
      to_old(p, nn, o);
      resn = 0.0;
      for (int i = 0; i < 4; i++)
        rn[i] = o[i] - z[i], resn = fmax(resn, fabs(rn[i]));
      if (resn < res || resn <= 16.0 * DBL_EPSILON) break;
    }
    if (!(resn < res) && !(resn <= 16.0 * DBL_EPSILON)) break;
    memcpy(n, nn, sizeof n);
    memcpy(r, rn, sizeof r);
    res = resn;
  }
  return coning_errf(err, CONING_ENUMERIC,
                     "despin_averaged: the transformation (001 Eq. 33) "
                     "cannot be inverted at theta = %g deg, p_alpha = %g "
                     "(eps = %g, mu = %g too large, or theta too near 0)",
                     asin(fmin(1.0, a)) * 180.0 / M_PI, z[2], p->eps, p->mu);
}

/* ---- derive ------------------------------------------------------------- */
int coning_despin_avg_derive(coning_despin_avg_params *p, coning_err *err)
{
  /* the inertias every despin model checks (001 Eqs. 1, 9, 18) */
  if (coning_despin_check_inertias(p->A, p->B, p->C, p->B1, p->P, err))
    return err->code;
  if (!(p->t_off >= p->t_on))
    return coning_errk(err, CONING_EINPUT, "parameters.t_off",
                       "the torque window [t_on, t_off) = "
                       "[%g, %g) s is empty the wrong way round",
                       p->t_on, p->t_off);
  p->eps = p->P / p->B1;
  p->mu = (p->B - p->C) / p->B;
  p->sig = 0.5 * (p->A / p->B + p->A / p->C);
  p->sig1 = p->sig - 1.0;
  p->beta = p->A / p->B1;
  p->g_r = p->eps * p->mu * p->A / (2.0 * p->C);
  p->g_n = p->eps * (2.0 - p->mu) * p->A / (2.0 * p->C);
  p->nu_a = p->mu * p->A / (4.0 * p->C);
  p->tau_rate = p->H / p->A;
  if (!(p->L1_0 > -1.0 && p->L1_0 < 1.0))
    return coning_errk(err, CONING_EINPUT, "initial.L1",
                       "cos(theta-bar) = %g must lie strictly "
                       "inside (-1, 1): Eq. (32c) is singular at theta = 0",
                       p->L1_0);
  const double L = coning_despin_avg_Lphi(p, p->L1_0, p->x2_0);
  const double S = L + coning_despin_avg_Lalpha(p, p->L1_0, p->x2_0);
  if (!(fabs(L) > 0.0 && fabs(S) > 0.0))
    return coning_errk(err, CONING_EINPUT, "initial.x2",
                       "Lambda_phi = %g or Lambda_phi + "
                       "Lambda_alpha = %g vanishes: the averaging (001 Eq. 33) "
                       "divides by both",
                       L, S);
  return CONING_OK;
}

int coning_despin_avg_ref4(coning_despin_avg_params *p, double eps, int order,
                           coning_err *err)
{
  coning_params_defaults(coning_model_despin_averaged.params,
                         coning_model_despin_averaged.nparams, p);
  p->A = 300.0 * CONING_SLUG_FT2;
  p->B = 250.0 * CONING_SLUG_FT2;
  p->C = 275.0 * CONING_SLUG_FT2;
  p->B1 = 50.0 * CONING_SLUG_FT2;
  p->P = eps * p->B1;
  p->H = 1800.0 * CONING_SLUG_FT2;
  p->order = order;
  return coning_despin_avg_derive(p, err);
}

/* ---- the model ---------------------------------------------------------- */
typedef coning_despin_avg_params avgp;

static const coning_param params[] = {
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, avgp, A, "A", "kg m^2", NAN, 0, INFINITY,
        CONING_F_GT_MIN,
        "rotor inertia A = A1 about the bearing axis (001 Eq. 18)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, avgp, B, "B", "kg m^2", NAN, 0,
                      INFINITY, CONING_F_GT_MIN,
                      "B = A2 + B3 + D (001 Eq. 18)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, avgp, C, "C", "kg m^2", NAN, 0,
                      INFINITY, CONING_F_GT_MIN,
                      "C = A3 + B3 + D (001 Eq. 18)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, avgp, B1, "B1", "kg m^2", NAN, 0,
                      INFINITY, CONING_F_GT_MIN,
                      "platform inertia about the bearing axis (001 Eq. 4)"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, avgp, P, "P", "kg m^2", NAN, -INFINITY, INFINITY, 0,
        "platform product of inertia is -P (001 Eq. 4); Ref. 4: 19.125 "
        "slug ft^2 (eps = 0.3825, fitted to the printed roots)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, avgp, H, "H", "kg m^2/s", NAN, 0,
                      INFINITY, CONING_F_GT_MIN, "system angular momentum |H|"),
    CONING_PARAM_ENUM(
        CONING_SEC_PARAM, avgp, order, "order", "paper|second", 1,
        "averaged system: Eq. (32) as printed, or with the second-order terms"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, avgp, T_alpha, "T_alpha", "N m", 0.0, -INFINITY,
        INFINITY, 0,
        "constant averaged motor torque T-bar (001 Eq. 32b); < 0 despins"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, avgp, t_on, "t_on", "s", 0.0, -INFINITY,
                      INFINITY, 0, "torque switched on at t_on"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, avgp, t_off, "t_off", "s", INFINITY,
                      -INFINITY, INFINITY, 0, "torque switched off at t_off"),
    CONING_PARAM_ENUM(
        CONING_SEC_INITIAL, avgp, start, "start", "averaged|normal", 0,
        "initial values are averaged variables, or normal-form variables "
        "mapped through Eq. (33)"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, avgp, L1_0, "L1", "1", 0.9890, -1, 1,
                      0,
                      "L1 = cos(theta-bar) (001 Eq. 36a; Ref. 4 case 0.9890)"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, avgp, x2_0, "x2", "1", 0.1056,
                      -INFINITY, INFINITY, 0,
                      "x2-bar = P_alpha-bar/H (Ref. 4 case 0.1056)"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, avgp, y1_0, "y1", "rad", 0.0,
                      -INFINITY, INFINITY, 0, "y1-bar = phi-bar - alpha-bar"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, avgp, y2_0, "y2", "rad", 0.0,
                      -INFINITY, INFINITY, 0, "y2-bar = phi-bar + alpha-bar"),
};

static const coning_quantity derived[] = {
    CONING_DERIVED(avgp, eps, "eps", "1", "eps = P/B1"),
    CONING_DERIVED(avgp, mu, "mu", "1", "mu = (B - C)/B"),
    CONING_DERIVED(avgp, g_r, "k", "1",
                   "eps mu A/(2C), the resonant coupling of Eq. (32)"),
    CONING_DERIVED(avgp, g_n, "g_n", "1",
                   "eps (2 - mu) A/(2C), the phi + alpha coupling of Eq. (26)"),
    CONING_DERIVED(avgp, tau_rate, "tau_rate", "1/s", "H/A = dtau/dt"),
};

enum {
  O_THETA = 0,
  O_L1,
  O_X2,
  O_Y1,
  O_Y2,
  O_L2,
  O_L3,
  O_CSTAR,
  O_K,
  O_LPHI,
  O_LAL,
  O_YDOT,
  O_W1,
  O_THETA_OSC,
  O_TALPHA,
  NOUT
};

static const coning_quantity outputs[] = {
    CONING_OUTPUT_DISP("theta_bar", "rad", "deg", 180.0 / M_PI,
                       "averaged coning angle acos(L1)"),
    CONING_OUTPUT("L1", "1", "L1 = cos(theta-bar)"),
    CONING_OUTPUT("x2", "1", "x2-bar = P_alpha-bar/H"),
    CONING_OUTPUT_DISP("y1", "rad", "deg", 180.0 / M_PI,
                       "y1-bar, wrapped to (-pi, pi]"),
    CONING_OUTPUT_DISP("y2", "rad", "deg", 180.0 / M_PI, "y2-bar, wrapped"),
    CONING_OUTPUT("L2", "1", "L2 = x1-bar sin(y1-bar) (Eq. 36b)"),
    CONING_OUTPUT("L3", "1", "L3 = x1-bar cos(y1-bar) (Eq. 36c)"),
    CONING_OUTPUT("Cstar", "1", "L1 + x2-bar: C* + (T/H) t (Eq. 35)"),
    CONING_OUTPUT("K", "1", "averaged Hamiltonian (Eq. 38d)"),
    CONING_OUTPUT("Lambda_phi", "1", "Lambda_phi-bar"),
    CONING_OUTPUT("Lambda_alpha", "1", "Lambda_alpha-bar"),
    CONING_OUTPUT("y1dot", "1", "d y1-bar/d tau (Eq. 32c)"),
    CONING_OUTPUT("omega1", "rad/s", "omega1-bar = H (L1 - x2-bar)/A"),
    CONING_OUTPUT_DISP(
        "theta", "rad", "deg", 180.0 / M_PI,
        "coning angle of the normal-form state through Eq. (33)"),
    CONING_OUTPUT_DISP("T_alpha", "N m", "ft lbf", 1.0 / CONING_FT_LBF,
                       "motor torque"),
};
_Static_assert(CONING_COUNT(outputs) == NOUT,
               "outputs: one row per entry of NOUT");

static double torque(const avgp *p, double t)
{
  return (t >= p->t_on && t < p->t_off) ? p->T_alpha : 0.0;
}

static int derive(void *p, const coning_derive_ctx *ctx, coning_err *err)
{
  (void)ctx; /* reads no files */
  return coning_despin_avg_derive(p, err);
}

static int init(const void *vp, double y0[], coning_err *err)
{
  const avgp *p = vp;
  if (p->start == CONING_DESPIN_AVG_START_AVERAGED) {
    y0[L1S] = p->L1_0;
    y0[X2S] = p->x2_0;
    y0[Y1S] = p->y1_0;
    y0[Y2S] = p->y2_0;
    return CONING_OK;
  }
  const double yn[4] = {sqrt(1.0 - p->L1_0 * p->L1_0),
                        0.5 * (p->y1_0 + p->y2_0), p->x2_0,
                        0.5 * (p->y2_0 - p->y1_0)};
  return coning_despin_avg_from_normal(p, yn, y0, err);
}

static int rhs(double t, const double y[], double dydt[], const void *vp,
               void *ws)
{
  const avgp *p = vp;
  (void)ws;
  if (!(y[L1S] > -1.0 && y[L1S] < 1.0)) return GSL_EBADFUNC;
  double r[4];
  coning_despin_avg_rates(p, y, r);
  for (int i = 0; i < 4; i++)
    dydt[i] = p->tau_rate * r[i];
  dydt[X2S] += torque(p, t) / p->H; /* Eq. (32b): A T/H^2 per tau */
  return coning_rhs_status(dydt, 4);
}

static void output(double t, const double y[], const void *vp, void *ws,
                   double out[])
{
  const avgp *p = vp;
  (void)ws;
  const double c = y[L1S], x = y[X2S], s = sqrt(fmax(0.0, 1.0 - c * c));
  double r[4], yn[4];
  coning_despin_avg_rates(p, y, r);
  coning_despin_avg_to_normal(p, y, yn);
  out[O_THETA] = acos(c);
  out[O_L1] = c;
  out[O_X2] = x;
  out[O_Y1] = remainder(y[Y1S], 2.0 * M_PI);
  out[O_Y2] = remainder(y[Y2S], 2.0 * M_PI);
  out[O_L2] = s * sin(y[Y1S]);
  out[O_L3] = s * cos(y[Y1S]);
  out[O_CSTAR] = c + x;
  out[O_K] = coning_despin_avg_hamiltonian(p, c, x, y[Y1S]);
  out[O_LPHI] = coning_despin_avg_Lphi(p, c, x);
  out[O_LAL] = coning_despin_avg_Lalpha(p, c, x);
  out[O_YDOT] = r[Y1S];
  out[O_W1] = p->H * (c - x) / p->A;
  /* near Lambda_phi = 0 or Lambda_phi + Lambda_alpha = 0 (small divisors
   * of Eq. 33, crossed late in a despin) the first-order map leaves the
   * sphere (|cos theta| >= 1): no state there, NAN */
  out[O_THETA_OSC] = yn[CONING_DESPIN_N_A] > 0.0
                         ? asin(fmin(1.0, yn[CONING_DESPIN_N_A]))
                         : NAN;
  out[O_TALPHA] = torque(p, t);
}

static const char *state_name(const void *p, size_t i)
{
  static const char *const names[] = {"L1", "x2", "y1", "y2"};
  (void)p;
  return i < CONING_DESPIN_AVG_NSTATE ? names[i] : NULL;
}

static double next_event(const void *vp, const void *ws, double t)
{
  const avgp *p = vp;
  (void)ws;
  if (p->T_alpha == 0.0) return INFINITY;
  if (t < p->t_on) return p->t_on;
  if (t < p->t_off) return p->t_off;
  return INFINITY;
}

/* y1 itself circulates too fast to plot; its rate (the detuning, zero at
 * resonance) and omega1 are readable */
static const int plot_out[] = {O_THETA, O_X2,        O_YDOT, O_CSTAR,
                               O_W1,    O_THETA_OSC, -1};

const coning_model coning_model_despin_averaged = {
    .name = "despin_averaged",
    .cite = "001 Eqs. (32)-(33), (35), (38d); second-order terms derived",
    .doc = "despin spacecraft near resonance, averaged system in "
           "cos(theta-bar), p_alpha-bar, y1-bar, y2-bar",
    .params = params,
    .nparams = CONING_COUNT(params),
    .derived = derived,
    .nderived = CONING_COUNT(derived),
    .outputs = outputs,
    .noutputs = NOUT,
    .params_size = sizeof(avgp),
    .nstate = CONING_DESPIN_AVG_NSTATE,
    .derive = derive,
    .init = init,
    .rhs = rhs,
    .jac = NULL,
    .output = output,
    .state_name = state_name,
    .next_event = next_event,
    /* the torque reads t: nothing to change at an event, only the restart
     * (apply_event NULL) */
    .cone_output = O_THETA,
    .phase_output = O_L2,
    .plot_outputs = plot_out,
};
