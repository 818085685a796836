/* src/models/gyrostat.c -- the rigid gyrostat: a rigid body with an
 * arbitrary inertia matrix carrying up to CONING_GYRO_MAX_ROTORS
 * axisymmetric rotors on fixed axes, exact nonlinear equations. The
 * reference every other model is checked against.
 *
 * Body frame, J the inertia of the whole (rotors included, as if frozen),
 * a_i the unit rotor axes, C_i their axial inertias, h_i = C_i (a_i.w +
 * Omega_i) the rotors' absolute axial momenta, g_i the motor torques on
 * the rotors, T the external torque:
 *   H   = J' w + sum h_i a_i,     J' = J - sum C_i a_i a_i^T
 *   J' w' = T - sum g_i a_i - w x H      (Euler's equation for H' + w x H = T)
 *   h_i'  = g_i
 *   q'    = q (x) (0, w) / 2             (scalar-first, body to inertial)
 * Invariants with no torques: |H| and T = w.J'w/2 + sum h_i^2/(2 C_i).
 * Cone angle: angle between the chosen body axis e and H. */
#include <float.h>
#include <math.h>
#include <string.h>
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_sort_vector.h>
#include "coning/gyrostat.h"

#define P coning_gyro_params

static const coning_param params[] = {
    CONING_PARAM_REAL(CONING_SEC_PARAM, P, J[0], "J11", "kg m^2", NAN, 0,
                      INFINITY, CONING_F_GT_MIN,
                      "inertia J11 of the whole body, rotors included"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P, J[4], "J22", "kg m^2", NAN, 0,
                      INFINITY, CONING_F_GT_MIN, "inertia J22"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P, J[8], "J33", "kg m^2", NAN, 0,
                      INFINITY, CONING_F_GT_MIN, "inertia J33"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P, J[1], "J12", "kg m^2", 0, -INFINITY,
                      INFINITY, 0, "product of inertia J12 (tensor)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P, J[2], "J13", "kg m^2", 0, -INFINITY,
                      INFINITY, 0, "product of inertia J13 (tensor)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P, J[5], "J23", "kg m^2", 0, -INFINITY,
                      INFINITY, 0, "product of inertia J23 (tensor)"),
    CONING_PARAM_VEC(CONING_SEC_PARAM, P, axes, naxes, "rotor_axes", "1",
                     -INFINITY, INFINITY, 0,
                     "rotor axes, 3 components each (normalised)"),
    CONING_PARAM_VEC(CONING_SEC_PARAM, P, Cr, nC, "rotor_C", "kg m^2", 0,
                     INFINITY, CONING_F_GT_MIN, "rotor axial inertias C_i"),
    CONING_PARAM_VEC(CONING_SEC_PARAM, P, g, ng, "rotor_torque", "N m",
                     -INFINITY, INFINITY, 0,
                     "constant motor torques on the rotors (default 0)"),
    CONING_PARAM_VEC(CONING_SEC_PARAM, P, T, nT, "torque", "N m", -INFINITY,
                     INFINITY, 0,
                     "constant external torque, body axes (default 0)"),
    CONING_PARAM_VEC(
        CONING_SEC_PARAM, P, e, ne, "cone_axis", "1", -INFINITY, INFINITY, 0,
        "body axis whose cone angle about H is output (default z)"),
    CONING_PARAM_VEC(CONING_SEC_INITIAL, P, w0, nw0, "w", "rad/s", -INFINITY,
                     INFINITY, 0, "initial body rates w1, w2, w3"),
    CONING_PARAM_VEC(CONING_SEC_INITIAL, P, Om0, nOm0, "rotor_spin", "rad/s",
                     -INFINITY, INFINITY, 0,
                     "initial rotor spins relative to the body Omega_i"),
    CONING_PARAM_VEC(
        CONING_SEC_INITIAL, P, q0, nq0, "q", "1", -INFINITY, INFINITY, 0,
        "initial attitude quaternion (scalar first; default identity)"),
};

static const coning_quantity derived[] = {
    CONING_DERIVED(P, Jp[0], "J_principal_1", "kg m^2", "principal inertia"),
    CONING_DERIVED(P, Jp[1], "J_principal_2", "kg m^2", "principal inertia"),
    CONING_DERIVED(P, Jp[2], "J_principal_3", "kg m^2", "principal inertia"),
    CONING_DERIVED(P, H0, "H0", "N m s", "initial |H|"),
    CONING_DERIVED(P, T0, "T0", "J", "initial kinetic energy"),
    CONING_DERIVED(
        P, nut, "nutation_freq", "rad/s",
        "small-coning body-frame nutation frequency about e (if e is a "
        "principal axis and the spin about it is stable; else NaN)"),
    CONING_DERIVED(
        P, nut_growth, "nutation_growth", "1/s",
        "divergence rate of small coning about e: > 0 for an unstable spin "
        "(intermediate axis), 0 when stable, NaN if e is not principal"),
};

enum {
  O_W1,
  O_W2,
  O_W3,
  O_CONE,
  O_H,
  O_T,
  O_HB1,
  O_HB2,
  O_HB3,
  O_HPERP,
  O_SPIN1,
  O_Q0,
  O_Q1,
  O_Q2,
  O_Q3,
  NOUT
};
static const coning_quantity outputs[] = {
    CONING_OUTPUT("w1", "rad/s", "body rate w1"),
    CONING_OUTPUT("w2", "rad/s", "body rate w2"),
    CONING_OUTPUT("w3", "rad/s", "body rate w3"),
    CONING_OUTPUT_DISP("cone", "rad", "deg", 180.0 / M_PI,
                       "half-cone angle of e about H"),
    CONING_OUTPUT("H", "N m s", "|H|"),
    CONING_OUTPUT("T", "J", "kinetic energy"),
    CONING_OUTPUT("Hb1", "N m s", "H in body axes, 1"),
    CONING_OUTPUT("Hb2", "N m s", "H in body axes, 2"),
    CONING_OUTPUT("Hb3", "N m s", "H in body axes, 3"),
    CONING_OUTPUT(
        "H_perp", "N m s",
        "component of H along a body axis normal to e (nutation phase)"),
    CONING_OUTPUT("rotor_spin1", "rad/s", "rotor 1 spin relative to the body"),
    CONING_OUTPUT("q0", "1", "quaternion, scalar"),
    CONING_OUTPUT("q1", "1", "quaternion 1"),
    CONING_OUTPUT("q2", "1", "quaternion 2"),
    CONING_OUTPUT("q3", "1", "quaternion 3"),
};
_Static_assert(CONING_COUNT(outputs) == NOUT,
               "outputs: one row per entry of NOUT");

static size_t dim(const void *vp)
{
  const P *p = vp;
  return 3 + p->nrot + 4;
}

static void mat3_vec(const double m[9], const double v[3], double o[3])
{
  o[0] = m[0] * v[0] + m[1] * v[1] + m[2] * v[2];
  o[1] = m[3] * v[0] + m[4] * v[1] + m[5] * v[2];
  o[2] = m[6] * v[0] + m[7] * v[1] + m[8] * v[2];
}

void coning_gyro_momentum(const coning_gyro_params *p, const double y[],
                          double H[3])
{
  mat3_vec(p->Jw, y, H);
  for (size_t i = 0; i < p->nrot; i++)
    for (int k = 0; k < 3; k++)
      H[k] += y[3 + i] * p->a[3 * i + k];
}

double coning_gyro_energy(const coning_gyro_params *p, const double y[])
{
  double Jw[3];
  mat3_vec(p->Jw, y, Jw);
  double T = 0.5 * (y[0] * Jw[0] + y[1] * Jw[1] + y[2] * Jw[2]);
  for (size_t i = 0; i < p->nrot; i++)
    T += 0.5 * y[3 + i] * y[3 + i] / p->Cr[i];
  return T;
}

static int rhs(double t, const double y[], double f[], const void *vp, void *ws)
{
  const P *p = vp;
  (void)t, (void)ws;
  double H[3], b[3];
  coning_gyro_momentum(p, y, H);
  b[0] = p->T[0] - (y[1] * H[2] - y[2] * H[1]);
  b[1] = p->T[1] - (y[2] * H[0] - y[0] * H[2]);
  b[2] = p->T[2] - (y[0] * H[1] - y[1] * H[0]);
  for (size_t i = 0; i < p->nrot; i++) {
    for (int k = 0; k < 3; k++)
      b[k] -= p->g[i] * p->a[3 * i + k];
    f[3 + i] = p->g[i];
  }
  mat3_vec(p->Jwinv, b, f);
  const double *q = y + 3 + p->nrot, *w = y;
  double *dq = f + 3 + p->nrot;
  dq[0] = 0.5 * (-q[1] * w[0] - q[2] * w[1] - q[3] * w[2]);
  dq[1] = 0.5 * (q[0] * w[0] + q[2] * w[2] - q[3] * w[1]);
  dq[2] = 0.5 * (q[0] * w[1] + q[3] * w[0] - q[1] * w[2]);
  dq[3] = 0.5 * (q[0] * w[2] + q[1] * w[1] - q[2] * w[0]);
  return coning_rhs_status(f, 7 + p->nrot);
}

static int init(const void *vp, double y[], coning_err *err)
{
  const P *p = vp;
  (void)err;
  for (int k = 0; k < 3; k++)
    y[k] = p->w0[k];
  for (size_t i = 0; i < p->nrot; i++) {
    const double *a = p->a + 3 * i;
    y[3 + i] = p->Cr[i] * (a[0] * y[0] + a[1] * y[1] + a[2] * y[2] + p->Om0[i]);
  }
  double *q = y + 3 + p->nrot;
  for (int k = 0; k < 4; k++)
    q[k] = p->qn[k];
  return CONING_OK;
}

static void output(double t, const double y[], const void *vp, void *ws,
                   double o[])
{
  const P *p = vp;
  (void)t, (void)ws;
  double H[3];
  coning_gyro_momentum(p, y, H);
  const double Hm = sqrt(H[0] * H[0] + H[1] * H[1] + H[2] * H[2]);
  const double *e = p->en;
  const double he = H[0] * e[0] + H[1] * e[1] + H[2] * e[2];
  const double cx = e[1] * H[2] - e[2] * H[1], cy = e[2] * H[0] - e[0] * H[2],
               cz = e[0] * H[1] - e[1] * H[0];
  o[O_W1] = y[0], o[O_W2] = y[1], o[O_W3] = y[2];
  o[O_CONE] = atan2(sqrt(cx * cx + cy * cy + cz * cz), he);
  o[O_H] = Hm;
  o[O_T] = coning_gyro_energy(p, y);
  o[O_HB1] = H[0], o[O_HB2] = H[1], o[O_HB3] = H[2];
  o[O_HPERP] = H[0] * p->eperp[0] + H[1] * p->eperp[1] + H[2] * p->eperp[2];
  o[O_SPIN1] = p->nrot ? y[3] / p->Cr[0] -
                             (p->a[0] * y[0] + p->a[1] * y[1] + p->a[2] * y[2])
                       : 0.0;
  const double *q = y + 3 + p->nrot;
  o[O_Q0] = q[0], o[O_Q1] = q[1], o[O_Q2] = q[2], o[O_Q3] = q[3];
}

/* Small coning about e when e is a principal axis of J' (J' e = J e):
 * with Ja, Jb the principal J' inertias of the plane normal to e, w_e and
 * H_e the rate and momentum along e, small transverse motion obeys
 *   q'' = -(H_e - Ja w_e)(H_e - Jb w_e)/(Ja Jb) q       (Hughes, ch. 9),
 * an oscillation at nut = sqrt of that when the product is positive, and an
 * exponential divergence at nut_growth = sqrt(-product) when it is
 * negative (a rigid body spun about its intermediate axis). Not principal:
 * both NAN. */
static void nutation(P *p, const double y[], const double H[3])
{
  p->nut = p->nut_growth = NAN;
  const double *e = p->en, *Jw = p->Jw;
  double Je[3], u[3], v[3], Ju[3], Jv[3];
  mat3_vec(Jw, e, Je);
  const double J = e[0] * Je[0] + e[1] * Je[1] + e[2] * Je[2];
  const double scale = fabs(Jw[0]) + fabs(Jw[4]) + fabs(Jw[8]);
  double off = 0;
  for (int k = 0; k < 3; k++)
    off = fmax(off, fabs(Je[k] - J * e[k]));
  /* principal to rounding: a few ulps of the trace */
  if (!(off <= 64 * DBL_EPSILON * scale)) return;
  /* u, v: an orthonormal basis of the plane normal to e */
  for (int k = 0; k < 3; k++)
    u[k] = p->eperp[k];
  v[0] = e[1] * u[2] - e[2] * u[1];
  v[1] = e[2] * u[0] - e[0] * u[2];
  v[2] = e[0] * u[1] - e[1] * u[0];
  mat3_vec(Jw, u, Ju);
  mat3_vec(Jw, v, Jv);
  const double a = u[0] * Ju[0] + u[1] * Ju[1] + u[2] * Ju[2];
  const double b = u[0] * Jv[0] + u[1] * Jv[1] + u[2] * Jv[2];
  const double c = v[0] * Jv[0] + v[1] * Jv[1] + v[2] * Jv[2];
  /* eigenvalues of the 2 x 2 transverse block [a b; b c] */
  const double m = 0.5 * (a + c), r = hypot(0.5 * (a - c), b);
  const double Ja = b == 0 ? a : m + r, Jb = b == 0 ? c : m - r;
  const double we = e[0] * y[0] + e[1] * y[1] + e[2] * y[2];
  const double He = e[0] * H[0] + e[1] * H[1] + e[2] * H[2];
  const double k2 = (He - Ja * we) * (He - Jb * we) / (Ja * Jb);
  p->nut = k2 >= 0 ? sqrt(k2) : NAN;
  p->nut_growth = k2 >= 0 ? 0.0 : sqrt(-k2);
}

static int derive(void *vp, const coning_derive_ctx *ctx, coning_err *err)
{
  P *p = vp;
  (void)ctx; /* reads no files */
  /* symmetric J from the upper triangle */
  p->J[3] = p->J[1], p->J[6] = p->J[2], p->J[7] = p->J[5];
  double Jc[9];
  memcpy(Jc, p->J, sizeof Jc);
  gsl_matrix_view Jv = gsl_matrix_view_array(Jc, 3, 3);
  gsl_vector_view ev = gsl_vector_view_array(p->Jp, 3);
  gsl_eigen_symm_workspace *ws = gsl_eigen_symm_alloc(3);
  if (!ws) return coning_errf(err, CONING_ENOMEM, "out of memory");
  int st = gsl_eigen_symm(&Jv.matrix, &ev.vector, ws);
  gsl_eigen_symm_free(ws);
  if (st)
    return coning_errf(err, CONING_ENUMERIC, "inertia eigenvalues failed");
  gsl_sort_vector(&ev.vector);
  const double *l = p->Jp;
  if (!(l[0] > 0))
    return coning_errk(err, CONING_EINPUT, "parameters.J11",
                       "the inertia matrix must be positive "
                       "definite (smallest principal inertia %g kg m^2)",
                       l[0]);
  if (l[0] + l[1] < l[2] * (1 - 1e-12)) {
    /* name the key of the largest diagonal element (with products of
     * inertia the principal axes mix them: then J33 stands for all) */
    const char *key = "parameters.J33";
    if (p->J[1] == 0 && p->J[2] == 0 && p->J[5] == 0)
      key = p->J[0] >= p->J[4] && p->J[0] >= p->J[8] ? "parameters.J11"
            : p->J[4] >= p->J[8]                     ? "parameters.J22"
                                                     : "parameters.J33";
    return coning_errk(err, CONING_EINPUT, key,
                       "principal inertias %g, %g, %g kg m^2 violate the "
                       "triangle inequality (the largest must not exceed the "
                       "sum of the other two)",
                       l[0], l[1], l[2]);
  }
  if (p->naxes % 3 || p->naxes / 3 != p->nC)
    return coning_errk(err, CONING_EINPUT, "parameters.rotor_axes",
                       "expected 3 components for each "
                       "of the %zu rotor_C entries, got %zu values",
                       p->nC, p->naxes);
  p->nrot = p->nC;
  if ((p->ng && p->ng != p->nrot) || (p->nOm0 && p->nOm0 != p->nrot))
    return coning_errk(err, CONING_EINPUT,
                       p->ng && p->ng != p->nrot ? "parameters.rotor_torque"
                                                 : "initial.rotor_spin",
                       "expected one entry per rotor (%zu, as in "
                       "parameters.rotor_C), got %zu",
                       p->nrot, p->ng && p->ng != p->nrot ? p->ng : p->nOm0);
  for (size_t i = p->ng; i < CONING_GYRO_MAX_ROTORS; i++)
    p->g[i] = 0;
  for (size_t i = p->nOm0; i < CONING_GYRO_MAX_ROTORS; i++)
    p->Om0[i] = 0;
  memcpy(p->Jw, p->J, sizeof p->Jw);
  for (size_t i = 0; i < p->nrot; i++) {
    double *a = p->a + 3 * i;
    memcpy(a, p->axes + 3 * i, 3 * sizeof *a);
    double n = sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    if (!(n > 0))
      return coning_errk(err, CONING_EINPUT, "parameters.rotor_axes",
                         "rotor %zu axis is zero", i + 1);
    for (int k = 0; k < 3; k++)
      a[k] /= n;
    for (int r = 0; r < 3; r++)
      for (int c = 0; c < 3; c++)
        p->Jw[3 * r + c] -= p->Cr[i] * a[r] * a[c];
  }
  /* J' must stay positive definite: a rotor may not carry more axial
   * inertia than the whole body has about that axis */
  double Jwc[9], lw[3];
  memcpy(Jwc, p->Jw, sizeof Jwc);
  {
    gsl_matrix_view Wv = gsl_matrix_view_array(Jwc, 3, 3);
    gsl_vector_view lv = gsl_vector_view_array(lw, 3);
    gsl_eigen_symm_workspace *w2 = gsl_eigen_symm_alloc(3);
    if (!w2) return coning_errf(err, CONING_ENOMEM, "out of memory");
    st = gsl_eigen_symm(&Wv.matrix, &lv.vector, w2);
    gsl_eigen_symm_free(w2);
    if (st || !(fmin(lw[0], fmin(lw[1], lw[2])) > 1e-12 * l[2]))
      return coning_errk(err, CONING_EINPUT, "parameters.rotor_C",
                         "J - sum C_i a_i a_i^T is not "
                         "positive definite: a rotor's axial inertia exceeds "
                         "the body's about that axis");
  }
  memcpy(Jwc, p->Jw, sizeof Jwc);
  gsl_matrix_view A = gsl_matrix_view_array(Jwc, 3, 3);
  gsl_matrix_view Ai = gsl_matrix_view_array(p->Jwinv, 3, 3);
  gsl_permutation perm;
  size_t pd[3];
  perm.size = 3, perm.data = pd;
  int sg;
  if (gsl_linalg_LU_decomp(&A.matrix, &perm, &sg) ||
      fabs(gsl_linalg_LU_det(&A.matrix, sg)) <= 1e-14 * l[2] * l[2] * l[2] ||
      gsl_linalg_LU_invert(&A.matrix, &perm, &Ai.matrix))
    return coning_errk(err, CONING_EINPUT, "parameters.rotor_C",
                       "J - sum C_i a_i a_i^T is singular: "
                       "a rotor's axial inertia exceeds the body's about that "
                       "axis");
  /* cone axis e and a normal to it for the nutation phase */
  if (p->ne == 0)
    p->e[0] = 0, p->e[1] = 0, p->e[2] = 1;
  else if (p->ne != 3)
    return coning_errk(err, CONING_EINPUT, "parameters.cone_axis",
                       "expected 3 components");
  double n = sqrt(p->e[0] * p->e[0] + p->e[1] * p->e[1] + p->e[2] * p->e[2]);
  if (!(n > 0))
    return coning_errk(err, CONING_EINPUT, "parameters.cone_axis",
                       "zero vector");
  for (int k = 0; k < 3; k++)
    p->en[k] = p->e[k] / n;
  int m = fabs(p->en[0]) < 0.9 ? 0 : 1; /* least-parallel basis vector */
  double u[3] = {m == 0, m == 1, 0};
  double d = u[0] * p->en[0] + u[1] * p->en[1];
  for (int k = 0; k < 3; k++)
    p->eperp[k] = u[k] - d * p->en[k];
  n = sqrt(p->eperp[0] * p->eperp[0] + p->eperp[1] * p->eperp[1] +
           p->eperp[2] * p->eperp[2]);
  for (int k = 0; k < 3; k++)
    p->eperp[k] /= n;
  if (p->nT == 0)
    p->T[0] = p->T[1] = p->T[2] = 0;
  else if (p->nT != 3)
    return coning_errk(err, CONING_EINPUT, "parameters.torque",
                       "expected 3 components");
  if (p->nw0 != 3)
    return coning_errk(err, CONING_EINPUT, "initial.w",
                       "expected the 3 initial body rates (rad/s)");
  if (p->nq0 == 0)
    p->q0[0] = 1, p->q0[1] = p->q0[2] = p->q0[3] = 0;
  else if (p->nq0 != 4)
    return coning_errk(err, CONING_EINPUT, "initial.q",
                       "expected 4 components");
  n = sqrt(p->q0[0] * p->q0[0] + p->q0[1] * p->q0[1] + p->q0[2] * p->q0[2] +
           p->q0[3] * p->q0[3]);
  if (!(n > 0))
    return coning_errk(err, CONING_EINPUT, "initial.q", "zero quaternion");
  for (int k = 0; k < 4; k++)
    p->qn[k] = p->q0[k] / n;
  /* initial invariants and, when e is principal, the small-coning nutation
   * frequency lambda = sqrt((H3 - Ja w3)(H3 - Jb w3)/(Ja Jb)) with Ja, Jb the
   * transverse J' inertias and H3 the momentum along e */
  double y[3 + CONING_GYRO_MAX_ROTORS + 4], H[3];
  init(p, y, err);
  coning_gyro_momentum(p, y, H);
  p->H0 = sqrt(H[0] * H[0] + H[1] * H[1] + H[2] * H[2]);
  p->T0 = coning_gyro_energy(p, y);
  /* with no external torque H is conserved: H = 0 stays 0 (rotor torques
   * are internal) and the cone angle about H is undefined for ever */
  if (p->H0 == 0.0 && p->T[0] == 0.0 && p->T[1] == 0.0 && p->T[2] == 0.0)
    return coning_errk(err, CONING_EINPUT, "initial.w",
                       "expected a spinning body (non-zero angular "
                       "momentum from w or rotor_spin); with w = 0, no rotor "
                       "momentum and no external torque H = 0 and the cone "
                       "angle about H is undefined");
  nutation(p, y, H);
  return CONING_OK;
}

static const char *state_name(const void *vp, size_t i)
{
  const P *p = vp;
  static const char *const w[] = {"w1", "w2", "w3"};
  static const char *const h[] = {"h1", "h2", "h3", "h4"};
  static const char *const q[] = {"q0", "q1", "q2", "q3"};
  if (i < 3) return w[i];
  if (i < 3 + p->nrot) return h[i - 3];
  if (i < 7 + p->nrot) return q[i - 3 - p->nrot];
  return NULL;
}

static const int plot_outputs[] = {O_CONE, O_W1, O_W2, O_W3, -1};

const coning_model coning_model_gyrostat = {
    .name = "gyrostat",
    .cite = "Euler's equations for a rigid gyrostat (Hughes, Spacecraft "
            "Attitude Dynamics, ch. 9)",
    .doc = "rigid body with up to four axisymmetric rotors, exact nonlinear",
    .params = params,
    .nparams = CONING_COUNT(params),
    .derived = derived,
    .nderived = CONING_COUNT(derived),
    .outputs = outputs,
    .noutputs = NOUT,
    .params_size = sizeof(P),
    .dim = dim,
    .derive = derive,
    .init = init,
    .rhs = rhs,
    .jac = coning_gyro_jac,
    .output = output,
    .state_name = state_name,
    .steady = coning_gyro_steady,
    .cone_output = O_CONE,
    .phase_output = O_HPERP,
    .plot_outputs = plot_outputs,
};
