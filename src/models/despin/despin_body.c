/* despin_body.c: the seed 001 spacecraft (Fig. 1; inertia Eq. 1, platform
 * inertia Eq. 4) written independently of the H/P_alpha formulation of
 * despin_exact.c, as a conventional two-body (gyrostat) Newton-Euler system
 * in the rotor body rates omega, the relative rate Omega and the angle alpha,
 * with the attitude carried as a direction-cosine matrix. It exists to
 * cross-check despin_exact (tests/despin_models_test.c).
 *
 * Rotor frame x1 x2 x3, b(alpha) = (B1, -P s(alpha), P c(alpha)) = platform
 * inertia times x1 (Eqs. 1, 3, 4). System angular momentum about C:
 *   H = I(alpha) omega + b(alpha) Omega.
 * Torque-free system, rotor-frame derivative:
 *   I omega' + b Omega' = -(dI/dalpha) Omega omega - (db/dalpha) Omega^2
 *                         - omega x H.
 * Platform, x1 row of its Euler equation in the platform frame, with
 * w = C omega + Omega e1 its angular velocity and h_B = B_p w:
 *   d(h_B1)/dt + (w x h_B)_1 = T_alpha, (w x h_B)_1 = P w1 w2 (B2 = B3),
 * and h_B1 = b.omega + B1 Omega, whose derivative at fixed omega, Omega adds
 * -P Omega w2, so
 *   b.omega' + B1 Omega' = T_alpha - P omega1 (c(alpha) omega2
 *                          + s(alpha) omega3).
 * The 4x4 mass matrix [I b; b^T B1] is the kinetic-energy matrix (Eq. 5),
 * symmetric positive definite; it is solved by a Cholesky factorisation
 * written out for the fixed size 4 (solve4_spd: GSL's goes through BLAS
 * dtrsv, whose OpenBLAS buffer and lock per call took half the right-hand
 * side's time; issue 15).
 * Attitude: R (inertial -> rotor) obeys R' = -[omega x] R. */
#include <math.h>
#include <stddef.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>
#include "coning/despin.h"
#include "despin_impl.h"

enum { W1 = CONING_DESPIN_B_W1, OM = CONING_DESPIN_B_OMEGA };
enum { AL = CONING_DESPIN_B_ALPHA, R0 = CONING_DESPIN_B_R };

/* x = a^-1 b for a symmetric positive definite 4x4 a (row-major; only
 * its lower triangle is read): a = L L^T, then L z = b, L^T x = z. The
 * loops have constant bounds, so the compiler unrolls them; nothing is
 * allocated. GSL_EDOM if a is not positive definite (a pivot <= 0 or not
 * finite). */
static int solve4_spd(const double a[16], const double b[4], double x[4])
{
  double l[4][4] = {{0}}, z[4];
  for (int j = 0; j < 4; j++) {
    double d = a[4 * j + j];
    for (int k = 0; k < j; k++)
      d -= l[j][k] * l[j][k];
    if (!(d > 0) || !isfinite(d)) return GSL_EDOM;
    l[j][j] = sqrt(d);
    for (int i = j + 1; i < 4; i++) {
      double v = a[4 * i + j];
      for (int k = 0; k < j; k++)
        v -= l[i][k] * l[j][k];
      l[i][j] = v / l[j][j];
    }
  }
  for (int i = 0; i < 4; i++) {
    double v = b[i];
    for (int k = 0; k < i; k++)
      v -= l[i][k] * z[k];
    z[i] = v / l[i][i];
  }
  for (int i = 3; i >= 0; i--) {
    double v = z[i];
    for (int k = i + 1; k < 4; k++)
      v -= l[k][i] * x[k];
    x[i] = v / l[i][i];
  }
  return GSL_SUCCESS;
}

/* H = I omega + b Omega and P_alpha = b.omega + B1 Omega (Eqs. 2, 6). */
static void momenta(const coning_despin_params *p, const double yb[],
                    double h[3], double *Pa)
{
  const double s = sin(yb[AL]), c = cos(yb[AL]);
  const double w1 = yb[W1], w2 = yb[W1 + 1], w3 = yb[W1 + 2], Om = yb[OM];
  h[0] = (p->A + p->B1) * w1 - p->P * s * w2 + p->P * c * w3 + p->B1 * Om;
  h[1] = -p->P * s * w1 + p->B * w2 - p->P * s * Om;
  h[2] = p->P * c * w1 + p->C * w3 + p->P * c * Om;
  *Pa = p->B1 * w1 - p->P * s * w2 + p->P * c * w3 + p->B1 * Om;
}

void coning_despin_from_body(const coning_despin_params *p, const double yb[],
                             double y[6])
{
  double h[3], Pa;
  momenta(p, yb, h, &Pa);
  y[CONING_DESPIN_H1] = h[0];
  y[CONING_DESPIN_H2] = h[1];
  y[CONING_DESPIN_H3] = h[2];
  y[CONING_DESPIN_ALPHA] = yb[AL];
  y[CONING_DESPIN_PALPHA] = Pa;
  /* R = R1(phi) R2(theta) R1(psi): row 0 = (c th, s th s psi, -s th c psi) */
  y[CONING_DESPIN_PSI] = atan2(yb[R0 + 1], -yb[R0 + 2]);
}

/* Passive elementary rotations. */
static void rot1(double x, double m[9])
{
  const double c = cos(x), s = sin(x);
  const double r[9] = {1, 0, 0, 0, c, s, 0, -s, c};
  for (int i = 0; i < 9; i++)
    m[i] = r[i];
}

static void rot2(double x, double m[9])
{
  const double c = cos(x), s = sin(x);
  const double r[9] = {c, 0, -s, 0, 1, 0, s, 0, c};
  for (int i = 0; i < 9; i++)
    m[i] = r[i];
}

static void mul3(const double a[9], const double b[9], double c[9])
{
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      double s = 0;
      for (int k = 0; k < 3; k++)
        s += a[3 * i + k] * b[3 * k + j];
      c[3 * i + j] = s;
    }
}

void coning_despin_to_body(const coning_despin_params *p, const double y[],
                           double yb[14])
{
  double w[3], a[9], b[9], t[9], r[9];
  coning_despin_omega(p, y, w);
  const double al = y[CONING_DESPIN_ALPHA];
  yb[W1] = w[0];
  yb[W1 + 1] = w[1];
  yb[W1 + 2] = w[2];
  yb[OM] = y[CONING_DESPIN_PALPHA] / p->B1 - w[0] -
           p->eps * (-w[1] * sin(al) + w[2] * cos(al)); /* Eq. (7) */
  yb[AL] = al;
  rot2(coning_despin_theta(y), a);
  rot1(y[CONING_DESPIN_PSI], b);
  mul3(a, b, t);
  rot1(coning_despin_phi(y), a);
  mul3(a, t, r);
  for (int i = 0; i < 9; i++)
    yb[R0 + i] = r[i];
}

static int init(const void *vp, double y0[], coning_err *err)
{
  double y[CONING_DESPIN_NSTATE];
  int rc = coning_despin_initial(vp, y, err);
  if (rc) return rc;
  coning_despin_to_body(vp, y, y0);
  return CONING_OK;
}

static int rhs(double t, const double yb[], double dydt[], const void *vp,
               void *ws)
{
  const coning_despin_params *p = vp;
  const double s = sin(yb[AL]), c = cos(yb[AL]);
  const double w1 = yb[W1], w2 = yb[W1 + 1], w3 = yb[W1 + 2], Om = yb[OM];
  const double P = p->P;
  double h[3], Pa;
  momenta(p, yb, h, &Pa);
  /* mass matrix [I b; b^T B1] (Eqs. 1, 5) */
  double m[16] = {p->A + p->B1, -P * s, P * c, p->B1, -P * s, p->B,
                  0.0,          -P * s, P * c, 0.0,   p->C,   P * c,
                  p->B1,        -P * s, P * c, p->B1};
  /* (dI/dalpha) omega + (db/dalpha) Omega, dI/dalpha = [0 -Pc -Ps; -Pc 0 0;
   * -Ps 0 0], db/dalpha = (0, -Pc, -Ps) */
  const double di0 = -P * c * w2 - P * s * w3;
  const double di1 = -P * c * w1 - P * c * Om;
  const double di2 = -P * s * w1 - P * s * Om;
  double f[4];
  f[0] = -Om * di0 - (w2 * h[2] - w3 * h[1]);
  f[1] = -Om * di1 - (w3 * h[0] - w1 * h[2]);
  f[2] = -Om * di2 - (w1 * h[1] - w2 * h[0]);
  f[3] = coning_despin_torque(p, ws, t) - P * w1 * (c * w2 + s * w3);
  double x[4];
  if (solve4_spd(m, f, x) != GSL_SUCCESS) return GSL_EBADFUNC;
  dydt[W1] = x[0];
  dydt[W1 + 1] = x[1];
  dydt[W1 + 2] = x[2];
  dydt[OM] = x[3];
  dydt[AL] = Om;
  /* R' = -[omega x] R, column by column */
  const double *R = yb + R0;
  double *dR = dydt + R0;
  for (int j = 0; j < 3; j++) {
    const double r0 = R[j], r1 = R[3 + j], r2 = R[6 + j];
    dR[j] = -(w2 * r2 - w3 * r1);
    dR[3 + j] = -(w3 * r0 - w1 * r2);
    dR[6 + j] = -(w1 * r1 - w2 * r0);
  }
  (void)Pa;
  return coning_rhs_status(dydt, CONING_DESPIN_B_NSTATE);
}

/* Body-model outputs: the exact-model columns computed from H, P_alpha
 * formed from the body rates, except theta and psi, taken from R so that
 * the attitude is independent of Eq. (25); plus the DCM orthogonality
 * defect. */
static const coning_quantity body_out[] = {
    CONING_OUTPUT_DISP("theta", "rad", "deg", 180.0 / M_PI,
                       "coning angle, acos(R11) of the integrated attitude"),
    CONING_OUTPUT("omega1", "rad/s", "rotor rate omega1"),
    CONING_OUTPUT("Omega", "rad/s", "platform relative rate"),
    CONING_OUTPUT_DISP("P_alpha", "kg m^2/s", "slug ft^2/s",
                       1.0 / CONING_SLUG_FT2,
                       "P_alpha = b.omega + B1 Omega (Eq. 6)"),
    CONING_OUTPUT_DISP("H1", "kg m^2/s", "slug ft^2/s", 1.0 / CONING_SLUG_FT2,
                       "H1"),
    CONING_OUTPUT_DISP("H2", "kg m^2/s", "slug ft^2/s", 1.0 / CONING_SLUG_FT2,
                       "H2"),
    CONING_OUTPUT_DISP("H3", "kg m^2/s", "slug ft^2/s", 1.0 / CONING_SLUG_FT2,
                       "H3"),
    CONING_OUTPUT_DISP("Hmag", "kg m^2/s", "slug ft^2/s", 1.0 / CONING_SLUG_FT2,
                       "|H|"),
    CONING_OUTPUT_DISP("energy", "J", "ft lbf", 1.0 / CONING_FT_LBF,
                       "kinetic energy from body rates (Eq. 5)"),
    CONING_OUTPUT_DISP("psi", "rad", "deg", 180.0 / M_PI, "psi from R"),
    CONING_OUTPUT_DISP("alpha", "rad", "deg", 180.0 / M_PI, "platform angle"),
    CONING_OUTPUT_DISP("T_alpha", "N m", "ft lbf", 1.0 / CONING_FT_LBF,
                       "motor torque"),
    CONING_OUTPUT("orth_err", "1", "max |R R^T - 1|, attitude drift"),
};

static void output(double t, const double yb[], const void *vp, void *ws,
                   double out[])
{
  const coning_despin_params *p = vp;
  double h[3], Pa;
  momenta(p, yb, h, &Pa);
  const double *R = yb + R0;
  const double w1 = yb[W1], w2 = yb[W1 + 1], w3 = yb[W1 + 2], Om = yb[OM];
  out[0] = acos(fmax(-1.0, fmin(1.0, R[0])));
  out[1] = w1;
  out[2] = Om;
  out[3] = Pa;
  out[4] = h[0];
  out[5] = h[1];
  out[6] = h[2];
  out[7] = sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
  /* Eq. (5): T = (omega^T I omega + 2 Omega b.omega + B1 Omega^2)/2 =
   * (omega.H + Omega P_alpha)/2 */
  out[8] = 0.5 * (w1 * h[0] + w2 * h[1] + w3 * h[2] + Om * Pa);
  out[9] = atan2(R[1], -R[2]);
  out[10] = yb[AL];
  out[11] = coning_despin_torque(p, ws, t);
  double e = 0;
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      double s = 0;
      for (int k = 0; k < 3; k++)
        s += R[3 * i + k] * R[3 * j + k];
      e = fmax(e, fabs(s - (i == j)));
    }
  out[12] = e;
}

static const char *state_name(const void *p, size_t i)
{
  static const char *const names[] = {
      "omega1", "omega2", "omega3", "Omega", "alpha", "R11", "R12",
      "R13",    "R21",    "R22",    "R23",   "R31",   "R32", "R33"};
  (void)p;
  return i < CONING_DESPIN_B_NSTATE ? names[i] : NULL;
}

static int apply_event(const void *p, void *ws, double t, double yb[],
                       coning_err *err)
{
  double y[CONING_DESPIN_NSTATE];
  (void)err;
  coning_despin_from_body(p, yb, y);
  coning_despin_switch(p, ws, t, y);
  return CONING_OK;
}

static const int plot_out[] = {0, 1, 2, 3, -1};

const coning_model coning_model_despin_body = {
    .name = "despin_body",
    .cite = "001 Eqs. (1), (4), (5); two-body Newton-Euler",
    .doc = "despin spacecraft in body rates (4x4 mass matrix) + DCM attitude, "
           "independent check of despin_exact",
    CONING_DESPIN_MODEL_COMMON,
    .outputs = body_out,
    .noutputs = CONING_COUNT(body_out),
    .nstate = CONING_DESPIN_B_NSTATE,
    .init = init,
    .rhs = rhs,
    .output = output,
    .state_name = state_name,
    .apply_event = apply_event,
    .cone_output = 0,
    .phase_output = 5,
    .plot_outputs = plot_out,
};
