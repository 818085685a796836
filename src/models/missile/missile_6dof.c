/* missile_6dof.c: nonlinear rigid-body check of seed 003's missile theory
 * (Eqs. 32-50): the same aerodynamic terms as missile_linear and
 * missile_roll, written as forces and moments on an axisymmetric rigid body
 * (inertia diag(I_x, I, I)) with attitude quaternion, body rates and
 * inertial velocity, and no small-angle approximation in the kinematics or
 * the gyroscopic terms. Linearised about straight flight it is
 * missile_linear (plus the roll equation of missile_roll), so it checks
 * the transverse angular-momentum form I_x p Phi + i I Phi-dot, the
 * geometry of the angle of attack and the roll-torque arm of Fig. 8.
 *
 * With e = body axis, V-hat the velocity direction, xi = e - V-hat:
 *   F   = L_theta (e - (e.V-hat) V-hat)         lift, normal to V (|V| const)
 *   M   = r_cp x F,  r_cp = -x_s e - y z_b      static; CG offset y (Fig. 8a)
 *       - I C_mq* w_t                           pitch damping, w_t transverse
 *       - I C_ma.* e x xi-dot                   xi-dot = w x e - F/(m |V|)
 *       + I p C_npa* V-hat_t                    Magnus, -I p C_npa* xi_t
 *       + I omega^2 Theta_T z_b                 body-fixed trim along y_b
 *       + I_x C_lp* (p - p_ss) e                roll drive and damping
 * The trim direction is body y (e_T = y_b), the CG offset is y along
 * e x e_T = z_b: the orientation of missile_roll.c, roll torque
 * +L_theta y Theta cos(phi). */
#include <math.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>
#include "coning/missile.h"

enum {
  V_X = 0,
  V_Y,
  V_Z, /* inertial velocity, m/s (X: initial flight line) */
  W_X,
  W_Y,
  W_Z, /* body angular velocity, rad/s */
  Q_0,
  Q_1,
  Q_2,
  Q_3, /* attitude quaternion, body to inertial */
  NSTATE
};

/* v_i = R(q) v_b (q unit, scalar first) */
static void rot(const double q[4], const double vb[3], double vi[3])
{
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  vi[0] = (1 - 2 * (y * y + z * z)) * vb[0] + 2 * (x * y - w * z) * vb[1] +
          2 * (x * z + w * y) * vb[2];
  vi[1] = 2 * (x * y + w * z) * vb[0] + (1 - 2 * (x * x + z * z)) * vb[1] +
          2 * (y * z - w * x) * vb[2];
  vi[2] = 2 * (x * z - w * y) * vb[0] + 2 * (y * z + w * x) * vb[1] +
          (1 - 2 * (x * x + y * y)) * vb[2];
}

/* v_b = R(q)^T v_i */
static void rot_t(const double q[4], const double vi[3], double vb[3])
{
  const double qc[4] = {q[0], -q[1], -q[2], -q[3]};
  rot(qc, vi, vb);
}

static void cross(const double a[3], const double b[3], double c[3])
{
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

static void unit_q(const double y[], double q[4])
{
  const double n = sqrt(y[Q_0] * y[Q_0] + y[Q_1] * y[Q_1] + y[Q_2] * y[Q_2] +
                        y[Q_3] * y[Q_3]);
  for (int i = 0; i < 4; i++)
    q[i] = y[Q_0 + i] / n;
}

static int derive(void *vp, const coning_derive_ctx *ctx, coning_err *err)
{
  (void)ctx; /* reads no files */
  /* the missile_roll inputs and checks, except that a statically unstable
   * shell is allowed when there is no roll-resonance forcing */
  coning_missile_params *p = vp;
  int rc;
  p->mode = CONING_MSL_GIVEN;
  if ((rc = coning_missile_derive(p, err))) return rc;
  return coning_missile_roll_inputs(p, err);
}

static int init(const void *vp, double y0[], coning_err *err)
{
  const coning_missile_params *p = vp;
  (void)err;
  memset(y0, 0, NSTATE * sizeof *y0);
  /* flight line along X; axis direction Phi = xi (Gamma = 0), rate
   * Phi-dot = xi-dot + C_La* xi as missile_linear's init */
  const double PY = p->beta0, PZ = p->alpha0;
  const double dPY = p->dbeta0 + p->CLa_s * p->beta0;
  const double dPZ = p->dalpha0 + p->CLa_s * p->alpha0;
  y0[V_X] = p->u;
  /* minimal rotation from X to e = (1, PY, PZ)/n, no roll of y_b, z_b */
  const double n = sqrt(1.0 + PY * PY + PZ * PZ);
  const double e[3] = {1.0 / n, PY / n, PZ / n};
  const double ang = acos(fmin(1.0, e[0]));
  const double ax = hypot(e[1], e[2]);
  double q[4] = {1, 0, 0, 0};
  if (ax > 0.0) {
    /* axis X x e = (0, -e_z, e_y) / |.| */
    q[0] = cos(0.5 * ang);
    q[2] = -sin(0.5 * ang) * e[2] / ax;
    q[3] = sin(0.5 * ang) * e[1] / ax;
  }
  for (int i = 0; i < 4; i++)
    y0[Q_0 + i] = q[i];
  /* body rates: w = p e + e x e-dot (e-dot normal to e) */
  double ed[3] = {0.0, dPY, dPZ}, wi[3], wb[3];
  const double edn = ed[0] * e[0] + ed[1] * e[1] + ed[2] * e[2];
  for (int i = 0; i < 3; i++)
    ed[i] -= edn * e[i];
  cross(e, ed, wi);
  for (int i = 0; i < 3; i++)
    wi[i] += p->p * e[i];
  rot_t(q, wi, wb);
  y0[W_X] = wb[0], y0[W_Y] = wb[1], y0[W_Z] = wb[2];
  (void)p->roll0; /* the trim direction starts along Y (roll angle 0) */
  return CONING_OK;
}

static int rhs(double t, const double y[], double dydt[], const void *vp,
               void *ws)
{
  (void)ws;
  const coning_missile_params *p = vp;
  (void)t; /* autonomous */
  double q[4], vb[3];
  unit_q(y, q);
  rot_t(q, &y[V_X], vb);
  const double V = sqrt(vb[0] * vb[0] + vb[1] * vb[1] + vb[2] * vb[2]);
  const double vh[3] = {vb[0] / V, vb[1] / V, vb[2] / V};
  const double *w = &y[W_X];
  /* lift normal to V along the axis' normal component */
  double F[3] = {1.0 - vh[0] * vh[0], -vh[0] * vh[1], -vh[0] * vh[2]};
  for (int i = 0; i < 3; i++)
    F[i] *= p->La;
  double M[3], r[3] = {-p->xs, 0.0, -p->y_cg}, tmp[3];
  cross(r, F, M);
  /* pitch damping on the transverse body rate */
  M[1] -= p->I * p->Cmq_s * w[1];
  M[2] -= p->I * p->Cmq_s * w[2];
  /* alpha-dot damping: xi-dot = w x e - F/(m V), moment -I C e x xi-dot */
  const double e[3] = {1.0, 0.0, 0.0};
  double xd[3];
  cross(w, e, xd);
  for (int i = 0; i < 3; i++)
    xd[i] -= F[i] / (p->m * V);
  cross(e, xd, tmp);
  for (int i = 0; i < 3; i++)
    M[i] -= p->I * p->Cmad_s * tmp[i];
  /* Magnus: -I p C_npa* xi_t, xi_t = -V-hat_t */
  M[1] += p->I * w[0] * p->Cnpa_s * vh[1];
  M[2] += p->I * w[0] * p->Cnpa_s * vh[2];
  /* body-fixed trim moment along z_b (trim angle along y_b) */
  M[2] += p->I * p->omega2 * p->theta_T;
  /* roll */
  if (p->roll_free)
    M[0] += p->I_x * p->Clp_s * (w[0] - p->p_ss);
  else
    M[0] = 0.0;
  /* Euler, inertia diag(I_x, I, I): I w-dot = M - w x (I w) */
  dydt[W_X] = M[0] / p->I_x;
  dydt[W_Y] = (M[1] - (p->I_x - p->I) * w[2] * w[0]) / p->I;
  dydt[W_Z] = (M[2] - (p->I - p->I_x) * w[0] * w[1]) / p->I;
  /* translation: V-dot = R F / m */
  double Fi[3];
  rot(q, F, Fi);
  for (int i = 0; i < 3; i++)
    dydt[V_X + i] = Fi[i] / p->m;
  /* q-dot = q (x) (0, w) / 2, on the state (norm drift corrected in use) */
  const double *Q = &y[Q_0];
  dydt[Q_0] = 0.5 * (-Q[1] * w[0] - Q[2] * w[1] - Q[3] * w[2]);
  dydt[Q_1] = 0.5 * (Q[0] * w[0] + Q[2] * w[2] - Q[3] * w[1]);
  dydt[Q_2] = 0.5 * (Q[0] * w[1] + Q[3] * w[0] - Q[1] * w[2]);
  dydt[Q_3] = 0.5 * (Q[0] * w[2] + Q[1] * w[1] - Q[2] * w[0]);
  return coning_rhs_status(dydt, NSTATE);
}

static void output(double t, const double y[], const void *vp, void *ws,
                   double out[])
{
  (void)ws;
  const coning_missile_params *p = vp;
  (void)t;
  double q[4], e[3], yb[3], zb[3];
  const double ex[3] = {1, 0, 0}, ey[3] = {0, 1, 0}, ez[3] = {0, 0, 1};
  unit_q(y, q);
  rot(q, ex, e);
  rot(q, ey, yb);
  rot(q, ez, zb);
  const double V = sqrt(y[V_X] * y[V_X] + y[V_Y] * y[V_Y] + y[V_Z] * y[V_Z]);
  double xi[3];
  for (int i = 0; i < 3; i++)
    xi[i] = e[i] - y[V_X + i] / V;
  const double ca = (e[0] * y[V_X] + e[1] * y[V_Y] + e[2] * y[V_Z]) / V;
  /* xi in body axes, relative to the trim direction y_b */
  const double bb = xi[0] * yb[0] + xi[1] * yb[1] + xi[2] * yb[2];
  const double ba = xi[0] * zb[0] + xi[1] * zb[1] + xi[2] * zb[2];
  const double Th = acos(fmax(-1.0, fmin(1.0, ca)));
  out[0] = xi[2];  /* alpha: Z component (Im xi) */
  out[1] = xi[1];  /* beta: Y component (Re xi) */
  out[2] = Th;     /* total angle of attack */
  out[3] = y[W_X]; /* roll rate */
  out[4] = y[W_X] / p->p_crit;
  out[5] = p->theta_T > 0.0 ? Th / p->theta_T : NAN;
  out[6] = 0.0 - atan2(ba, bb); /* 0.0 - : no "-0" at xi = 0 */
  out[7] = V;
}

static const char *state_name(const void *p, size_t i)
{
  static const char *const names[] = {"V_X", "V_Y", "V_Z", "w_x", "w_y",
                                      "w_z", "q0",  "q1",  "q2",  "q3"};
  (void)p;
  return i < NSTATE ? names[i] : "?";
}

static const coning_param params[] = {
    CONING_MISSILE_PARAMS,
    CONING_PARAM_REAL(CONING_SEC_PARAM, coning_missile_params, C_lp, "C_lp",
                      "1", NAN, -INFINITY, INFINITY, CONING_F_DERIVED_OK,
                      "roll damping C_lp (< 0 damps)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, coning_missile_params, L_p, "L_p",
                      "N m s", NAN, -INFINITY, INFINITY, CONING_F_DERIVED_OK,
                      "roll damping L_p, N m s/rad"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, coning_missile_params, y_cg, "y", "m",
                      0.0, -INFINITY, INFINITY, 0,
                      "CG offset y from the aerodynamic axis, along z_b"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, coning_missile_params, theta_T,
                      "theta_T", "rad", 0.0, 0, M_PI / 4, 0,
                      "zero-roll trim angle Theta_T along y_b"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, coning_missile_params, p_ss, "p_ss",
                      "rad/s", NAN, -INFINITY, INFINITY, CONING_F_DERIVED_OK,
                      "steady roll rate of the roll drive without asymmetry"),
    CONING_PARAM_BOOL(CONING_SEC_PARAM, coning_missile_params, roll_free,
                      "roll_free", 0,
                      "integrate the roll equation (false: roll rate held)"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, coning_missile_params, alpha0,
                      "alpha", "rad", 0.0, -M_PI / 4, M_PI / 4, 0,
                      "initial angle of attack alpha (Z component of xi)"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, coning_missile_params, beta0, "beta",
                      "rad", 0.0, -M_PI / 4, M_PI / 4, 0,
                      "initial sideslip beta (Y component of xi)"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, coning_missile_params, dalpha0,
                      "alpha_rate", "rad/s", 0.0, -INFINITY, INFINITY, 0,
                      "initial alpha-dot"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, coning_missile_params, dbeta0,
                      "beta_rate", "rad/s", 0.0, -INFINITY, INFINITY, 0,
                      "initial beta-dot"),
};

static const coning_quantity outputs[] = {
    CONING_OUTPUT_DISP("alpha", "rad", "deg", 180.0 / M_PI,
                       "Z component of e - V-hat"),
    CONING_OUTPUT_DISP("beta", "rad", "deg", 180.0 / M_PI,
                       "Y component of e - V-hat"),
    CONING_OUTPUT_DISP("Theta", "rad", "deg", 180.0 / M_PI,
                       "total angle of attack"),
    CONING_OUTPUT("p", "rad/s", "roll rate"),
    CONING_OUTPUT("lambda", "1", "p / p_crit"),
    CONING_OUTPUT("Theta_ratio", "1", "Theta / Theta_T"),
    CONING_OUTPUT_DISP("phi", "rad", "deg", 180.0 / M_PI,
                       "lag of xi behind the body-fixed trim direction"),
    CONING_OUTPUT("speed", "m/s", "|V| (constant: lift is normal to V)"),
};

static const int plot_outputs[] = {2, 3, 0, 1, -1};

const coning_model coning_model_missile_6dof = {
    .name = "missile_6dof",
    .cite = "003 Eqs. (32)-(50), nonlinear rigid body",
    .doc = "spinning missile as a rigid body (quaternion), the aerodynamics "
           "of missile_linear/missile_roll: nonlinear check",
    .params = params,
    .nparams = CONING_COUNT(params),
    .derived = NULL,
    .nderived = 0,
    .outputs = outputs,
    .noutputs = CONING_COUNT(outputs),
    .params_size = sizeof(coning_missile_params),
    .nstate = NSTATE,
    .derive = derive,
    .init = init,
    .rhs = rhs,
    .jac = NULL,
    .output = output,
    .state_name = state_name,
    .next_event = NULL,
    .apply_event = NULL,
    .cone_output = 2,
    .phase_output = 1,
    .plot_outputs = plot_outputs,
};
