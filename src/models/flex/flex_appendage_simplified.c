/* flex_appendage_simplified.c: the simplified gyrostat of seed 002 (Gale &
 * Likins), Eqs. (15)-(18): a rigid axisymmetric rotor (axial inertia g,
 * spin Omega) on a massless platform, with one particle mu on a massless
 * cantilever at r = [0 0 r3] from the system mass centre (R = 0), equal
 * transverse stiffnesses kappa (sigma0^2 = kappa/mu), no damping, no
 * damper, T = tau = 0. With w = u/r3 and c = mu r3^2:
 *   I th1'' + g Omega th2' - c w2'' = 0                      (15)
 *   I th2'' - g Omega th1' + c w1'' = 0                      (16)
 *   th2'' + w1'' + sigma0^2 w1 = 0                           (17)
 *  -th1'' + w2'' + sigma0^2 w2 = 0                           (18)
 * (the OCR drops the dots on the gyroscopic terms g Omega th2', th1':
 * restored, since Eq. 20 follows only with them). Multiplying (17), (18)
 * by c makes the mass matrix symmetric, [[I, +-c], [+-c, c]], positive
 * definite iff I > c, and the energy
 *   E = 1/2 [I (th1'^2 + th2'^2) - 2 c th1' w2' + 2 c th2' w1'
 *            + c (w1'^2 + w2'^2) + c sigma0^2 (w1^2 + w2^2)]
 * is conserved (the gyroscopic terms do no work). Its characteristic
 * roots are s = i V sigma0 with V the roots of the cubic (22) (and s = 0),
 * computed in derive(). */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_poly.h>
#include "coning/appendage.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* ---- the cubic (22) ------------------------------------------------------ */

static double cubic(double p, double j, double V)
{
  return ((V - p * j) * V - j) * V + p * j;
}

static double dcubic(double p, double j, double V)
{
  return (3 * V - 2 * p * j) * V - j;
}

static void sort3(double V[3])
{
  for (int i = 1; i < 3; i++)
    for (int k = i; k > 0 && V[k] < V[k - 1]; k--) {
      double t = V[k];
      V[k] = V[k - 1];
      V[k - 1] = t;
    }
}

static int check_pj(double p, double j, coning_err *err)
{
  if (!isfinite(p) || !(j > 1) || !isfinite(j))
    return coning_errf(err, CONING_EINPUT,
                       "Eq. (22): expected a finite p and j = I/(I - mu "
                       "r3^2) > 1, got p = %g, j = %g",
                       p, j);
  return CONING_OK;
}

int coning_flex_cubic_roots(double p, double j, double V[3], coning_err *err)
{
  if (check_pj(p, j, err)) return err->code;
  double a[4] = {p * j, -j, -p * j, 1.0}, z[6];
  gsl_poly_complex_workspace *w = gsl_poly_complex_workspace_alloc(4);
  if (!w) return coning_errf(err, CONING_ENOMEM, "Eq. (22): out of memory");
  int st = gsl_poly_complex_solve(a, 4, w, z);
  gsl_poly_complex_workspace_free(w);
  if (st)
    return coning_errf(err, CONING_ENUMERIC,
                       "Eq. (22): gsl_poly_complex_solve failed at p = %g, "
                       "j = %g: %s",
                       p, j, gsl_strerror(st));
  double scale = 1 + fabs(p) * j + sqrt(j);
  for (int k = 0; k < 3; k++) {
    /* the roots are real for j > 1 (three sign changes); the companion-
     * matrix QR leaves imaginary parts at rounding level, 1e-8 of the root
     * scale is far above that and far below any genuine complex pair */
    if (fabs(z[2 * k + 1]) > 1e-8 * scale)
      return coning_errf(err, CONING_ENUMERIC,
                         "Eq. (22): root %g%+gi is not real (p = %g, j = %g)",
                         z[2 * k], z[2 * k + 1], p, j);
    double v = z[2 * k];
    for (int it = 0; it < 3; it++) { /* Newton polish */
      double d = dcubic(p, j, v);
      if (d == 0) break;
      v -= cubic(p, j, v) / d;
    }
    V[k] = v;
  }
  sort3(V);
  return CONING_OK;
}

int coning_flex_cubic_roots_viete(double p, double j, double V[3],
                                  coning_err *err)
{
  if (check_pj(p, j, err)) return err->code;
  /* V^3 + a V^2 + b V + c, a = -p j, b = -j, c = p j; V = t - a/3 */
  const double a = -p * j, b = -j, c = p * j;
  const double Q = (a * a - 3 * b) / 9,
               R = (2 * a * a * a - 9 * a * b + 27 * c) / 54;
  const double Q3 = Q * Q * Q;
  if (!(R * R <= Q3))
    return coning_errf(err, CONING_ENUMERIC,
                       "Eq. (22): not three real roots (R^2 = %g > Q^3 = %g)",
                       R * R, Q3);
  const double th = acos(fmax(-1.0, fmin(1.0, R / sqrt(Q3))));
  for (int k = 0; k < 3; k++)
    V[k] = -2 * sqrt(Q) * cos((th + 2 * M_PI * k) / 3) - a / 3;
  sort3(V);
  return CONING_OK;
}

void coning_flex_approx23(double p, double j, double Vq[2])
{
  const double b = p * (1 - j), c = p * p * (1 - j) - j; /* V^2 + b V + c */
  const double disc = b * b - 4 * c; /* > 0: c < 0 for j > 1 */
  const double s = sqrt(fmax(disc, 0.0));
  Vq[0] = -b / 2 - s / 2;
  Vq[1] = -b / 2 + s / 2;
}

void coning_flex_approx24(double p, double j, double Vq[2], double Vs[2])
{
  const double sj = sqrt(j);
  Vq[0] = 0.5 * p * (j - 1) - sj;
  Vq[1] = 0.5 * p * (j - 1) + sj;
  Vs[0] = -sj;
  Vs[1] = sj;
}

double coning_flex_j_from_root(double p, double V)
{
  return V * V * V / (p * V * V + V - p); /* Eq. (22) solved for j */
}

#define P        coning_flex_simple_params
#define SLUG_FT2 CONING_SLUG_FT2

enum { TH1 = 0, TH2, W1, W2, DTH1, DTH2, DW1, DW2, NSTATE };

static const coning_param params[] = {
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P, I, "I", "kg m^2", 1800.0 * SLUG_FT2, 0, INFINITY,
        CONING_F_GT_MIN,
        "transverse inertia I of the system (002 Table 1: 1800 slug ft^2)"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P, g, "g", "kg m^2", 360.0 * SLUG_FT2, 0, INFINITY,
        CONING_F_GT_MIN,
        "rotor axial inertia script-G (002 Table 1: 360 slug ft^2)"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P, Omega, "Omega", "rad/s", 2.0 * M_PI, -INFINITY,
        INFINITY, 0,
        "rotor spin Omega relative to the platform (002 Table 1: 2 pi rad/s)"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P, sigma0, "sigma0", "rad/s", 12.57, 0, INFINITY,
        CONING_F_GT_MIN,
        "fixed-base appendage frequency sigma0 (002 Table 2: 12.57 rad/s)"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P, mu_r3sq, "mu_r3sq", "kg m^2",
        CONING_FLEX_MU_R3SQ_SLUGFT2 *SLUG_FT2, 0, INFINITY, CONING_F_GT_MIN,
        "mu r3^2 of the particle (default 1197.2 slug ft^2, from Table 2's "
        "V2 = 1.637)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P, r3, "r3", "m", 1.0, 0, INFINITY,
                      CONING_F_GT_MIN,
                      "particle distance r3 (scales the u outputs only)"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, P, th0[0], "theta1", "rad", 0,
                      -INFINITY, INFINITY, 0, "initial theta1"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, P, th0[1], "theta2", "rad", 0,
                      -INFINITY, INFINITY, 0, "initial theta2"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, P, dth0[0], "dtheta1", "rad/s", 0,
                      -INFINITY, INFINITY, 0, "initial theta1 rate"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, P, dth0[1], "dtheta2", "rad/s", 0,
                      -INFINITY, INFINITY, 0, "initial theta2 rate"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, P, w0[0], "u1", "m", 0, -INFINITY,
                      INFINITY, 0, "initial particle deflection u1"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, P, w0[1], "u2", "m", 0, -INFINITY,
                      INFINITY, 0, "initial particle deflection u2"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, P, dw0[0], "du1", "m/s", 0, -INFINITY,
                      INFINITY, 0, "initial u1 rate"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, P, dw0[1], "du2", "m/s", 0, -INFINITY,
                      INFINITY, 0, "initial u2 rate"),
};

static const coning_quantity derived[] = {
    CONING_DERIVED(P, p, "p", "1", "momentum ratio g Omega/(I sigma0), Eq. 21"),
    CONING_DERIVED(P, j, "j", "1", "inertia ratio I/(I - mu r3^2), Eq. 21"),
    CONING_DERIVED(P, V[0], "V_minus", "1",
                   "negative root of Eq. 22 (backward appendage whirl)"),
    CONING_DERIVED(P, V[1], "V_coning", "1", "coning root of Eq. 22"),
    CONING_DERIVED(P, V[2], "V_plus", "1",
                   "largest root of Eq. 22 (forward appendage whirl)"),
    CONING_DERIVED(P, E0, "E0", "J", "initial energy"),
};

enum { O_TH1, O_TH2, O_CONE, O_U1, O_U2, O_E, O_DE, NOUT };
static const coning_quantity outputs[] = {
    CONING_OUTPUT_DISP("theta1", "rad", "deg", 180.0 / M_PI,
                       "platform attitude theta1"),
    CONING_OUTPUT_DISP("theta2", "rad", "deg", 180.0 / M_PI,
                       "platform attitude theta2"),
    CONING_OUTPUT_DISP("cone", "rad", "deg", 180.0 / M_PI,
                       "|theta1 + i theta2|"),
    CONING_OUTPUT("u1", "m", "particle deflection u1"),
    CONING_OUTPUT("u2", "m", "particle deflection u2"),
    CONING_OUTPUT("energy", "J", "energy (conserved)"),
    CONING_OUTPUT("energy_drift", "1",
                  "E/E0 - 1: integration error (0 if E0 = 0)"),
};
_Static_assert(CONING_COUNT(outputs) == NOUT,
               "outputs: one row per entry of NOUT");
/* the drift, not E itself: a plot of a conserved E shows only rounding in
 * its tick labels */
static const int plot_outputs[] = {O_TH1, O_TH2, O_U1, O_DE, -1};

double coning_flex_simple_energy(const P *p, const double y[8])
{
  const double c = p->mu_r3sq;
  return 0.5 * (p->I * (y[DTH1] * y[DTH1] + y[DTH2] * y[DTH2]) -
                2 * c * y[DTH1] * y[DW2] + 2 * c * y[DTH2] * y[DW1] +
                c * (y[DW1] * y[DW1] + y[DW2] * y[DW2]) +
                c * p->sigma0 * p->sigma0 * (y[W1] * y[W1] + y[W2] * y[W2]));
}

static int derive(void *vp, const coning_derive_ctx *ctx, coning_err *err)
{
  (void)ctx; /* reads no files */
  P *p = vp;
  if (!(p->mu_r3sq < p->I))
    return coning_errk(err, CONING_EINPUT, "parameters.mu_r3sq",
                       "expected less than the system "
                       "inertia I = %g kg m^2 (the rest, I - mu r3^2, is the "
                       "rotor's transverse inertia), got %g kg m^2",
                       p->I, p->mu_r3sq);
  if (p->Omega == 0)
    return coning_errk(err, CONING_EINPUT, "parameters.Omega",
                       "a zero spin makes p = 0; the model "
                       "is a gyrostat, expected a non-zero rotor rate");
  p->c = p->mu_r3sq;
  p->p = p->g * p->Omega / (p->I * p->sigma0); /* 002 Eq. (21) */
  p->j = p->I / (p->I - p->mu_r3sq);
  if (coning_flex_cubic_roots(p->p, p->j, p->V, err))
    return coning_err_prefix(err, "flex_appendage_simplified: ");
  double y[NSTATE] = {p->th0[0],         p->th0[1],        p->w0[0] / p->r3,
                      p->w0[1] / p->r3,  p->dth0[0],       p->dth0[1],
                      p->dw0[0] / p->r3, p->dw0[1] / p->r3};
  p->E0 = coning_flex_simple_energy(p, y);
  return CONING_OK;
}

static int init(const void *vp, double y0[], coning_err *err)
{
  const P *p = vp;
  (void)err;
  y0[TH1] = p->th0[0], y0[TH2] = p->th0[1];
  y0[W1] = p->w0[0] / p->r3, y0[W2] = p->w0[1] / p->r3;
  y0[DTH1] = p->dth0[0], y0[DTH2] = p->dth0[1];
  y0[DW1] = p->dw0[0] / p->r3, y0[DW2] = p->dw0[1] / p->r3;
  return CONING_OK;
}

/* Eqs. (15), (18) in (th1, w2) and (16), (17) in (th2, w1), each pair
 * solved for its accelerations (determinant I - c > 0). */
static int rhs(double t, const double y[], double dydt[], const void *vp,
               void *ws)
{
  (void)ws;
  const P *p = vp;
  const double c = p->c, s2 = p->sigma0 * p->sigma0, gO = p->g * p->Omega;
  const double den = p->I - c;
  (void)t;
  const double a1 = (-gO * y[DTH2] - c * s2 * y[W2]) / den;
  const double a2 = (gO * y[DTH1] + c * s2 * y[W1]) / den;
  dydt[TH1] = y[DTH1];
  dydt[TH2] = y[DTH2];
  dydt[W1] = y[DW1];
  dydt[W2] = y[DW2];
  dydt[DTH1] = a1;
  dydt[DTH2] = a2;
  dydt[DW1] = -s2 * y[W1] - a2; /* Eq. (17) */
  dydt[DW2] = -s2 * y[W2] + a1; /* Eq. (18) */
  return coning_rhs_status(dydt, NSTATE);
}

static int jac(double t, const double y[], double *J, double dfdt[],
               const void *vp, void *ws)
{
  (void)ws;
  const P *p = vp;
  const double c = p->c, s2 = p->sigma0 * p->sigma0, gO = p->g * p->Omega;
  const double den = p->I - c;
  (void)t, (void)y;
  memset(J, 0, NSTATE * NSTATE * sizeof *J);
  for (int i = 0; i < 4; i++)
    J[i * NSTATE + 4 + i] = 1, dfdt[i] = 0;
  for (int i = 4; i < 8; i++)
    dfdt[i] = 0;
  J[DTH1 * NSTATE + DTH2] = -gO / den;
  J[DTH1 * NSTATE + W2] = -c * s2 / den;
  J[DTH2 * NSTATE + DTH1] = gO / den;
  J[DTH2 * NSTATE + W1] = c * s2 / den;
  J[DW1 * NSTATE + W1] = -s2 - c * s2 / den;
  J[DW1 * NSTATE + DTH1] = -gO / den;
  J[DW2 * NSTATE + W2] = -s2 - c * s2 / den;
  J[DW2 * NSTATE + DTH2] = -gO / den;
  return GSL_SUCCESS;
}

static void output(double t, const double y[], const void *vp, void *ws,
                   double out[])
{
  (void)ws;
  const P *p = vp;
  (void)t;
  out[O_TH1] = y[TH1];
  out[O_TH2] = y[TH2];
  out[O_CONE] = hypot(y[TH1], y[TH2]);
  out[O_U1] = y[W1] * p->r3;
  out[O_U2] = y[W2] * p->r3;
  out[O_E] = coning_flex_simple_energy(p, y);
  out[O_DE] = p->E0 != 0 ? out[O_E] / p->E0 - 1 : 0.0;
}

static const char *state_name(const void *p, size_t i)
{
  static const char *const nm[NSTATE] = {"theta1",  "theta2",  "w1",  "w2",
                                         "dtheta1", "dtheta2", "dw1", "dw2"};
  (void)p;
  return i < NSTATE ? nm[i] : NULL;
}

/* Steady motion for linear_stability: the nominal spin, every state zero.
 * The attitude angles theta1, theta2 are cyclic (the equations hold only
 * their rates and w): two zero roots, the direction of H. The other six
 * are s = i V sigma0 and conjugates, V the roots of the cubic (22) (V
 * derived). No damping: all on the imaginary axis, a marginal verdict by
 * construction. Shares: the particle's weighted by its inertia mu r3^2
 * against I. */
static int steady(const void *vp, void *ws, coning_steady *s, coning_err *err)
{
  const P *p = vp;
  (void)ws, (void)err;
  const double wr = fabs(p->sigma0), wc = p->c / p->I;
  const int kind[NSTATE] = {CONING_COORD_NUTATION, CONING_COORD_NUTATION,
                            CONING_COORD_FLEX,     CONING_COORD_FLEX,
                            CONING_COORD_NUTATION, CONING_COORD_NUTATION,
                            CONING_COORD_FLEX,     CONING_COORD_FLEX};
  for (size_t i = 0; i < NSTATE; i++) {
    const size_t k =
        coning_steady_keep(s, i, kind[i], i < 4 ? 1.0 : wr, (int)(i % 4));
    if (kind[i] == CONING_COORD_FLEX) s->weight[k] = wc;
  }
  coning_steady_null(s, "momentum direction (theta1)")[TH1] = 1.0;
  coning_steady_null(s, "momentum direction (theta2)")[TH2] = 1.0;
  s->nutation = fabs(p->V[1]) * wr;
  snprintf(s->note, sizeof s->note,
           "inertial attitude angles (Eqs. 15-18), perturbations of the "
           "nominal spin");
  return CONING_OK;
}

const coning_model coning_model_flex_appendage_simplified = {
    .name = "flex_appendage_simplified",
    .cite = "002 Eqs. (15)-(22)",
    .doc = "gyrostat with a particle on a massless cantilever (Gale & Likins "
           "simplified model)",
    .params = params,
    .nparams = CONING_COUNT(params),
    .derived = derived,
    .nderived = CONING_COUNT(derived),
    .outputs = outputs,
    .noutputs = NOUT,
    .params_size = sizeof(P),
    .nstate = NSTATE,
    .derive = derive,
    .init = init,
    .rhs = rhs,
    .jac = jac,
    .output = output,
    .state_name = state_name,
    .steady = steady,
    .cone_output = O_CONE,
    .phase_output = O_TH1,
    .plot_outputs = plot_outputs,
};
