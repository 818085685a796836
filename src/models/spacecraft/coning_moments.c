/* coning_moments.c: coning of an axisymmetric spinning body under pitch and
 * yaw moments fixed in the precessing frame. Seed 003 (Platus), the full
 * nonlinear Euler-angle equations (9)-(12) (reconstructed, coning_sc.h) with
 * M_xi = 0 and the moments of the paper's example, read as
 *   M_zeta/I = kappa sin(theta)          (yaw; 003 Eqs. 18-21 use kappa theta)
 *   M_eta/I  = sigma kappa sin(theta)    (pitch; sigma = 10 in the example)
 * The OCR lacks the defining Eqs. (15)-(16); the sign of the pitch moment is
 * the one for which Eqs. (17) and (19) and the printed example (fast mode
 * 0.98 pi rad/s, |lambda| up 4 %, 151 s) hold with Eq. (10) as fixed by the
 * paper's own Eqs. (34)-(35) (docs/coning-spacecraft.md). theta and psi
 * depend on mu and p only through mu p; p separately sets phidot (Eq. 14).
 * Initial rates default to a quasi-steady pure mode (fast or slow). */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>
#include "coning/coning_sc.h"

typedef coning_sc_moments_params P;

static const coning_param params[] = {
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P, mu, "mu", "1", NAN, 0, 2, CONING_F_GT_MIN,
        "inertia ratio mu = I_x/I (003 nomenclature; <= 2 for a rigid body)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P, p0, "p", "rad/s", NAN, -INFINITY,
                      INFINITY, CONING_F_NONZERO,
                      "roll rate p (constant, M_xi = 0; 003 Eq. 9)"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P, kappa, "kappa", "1/s^2", NAN, -INFINITY, INFINITY,
        0,
        "yaw-moment coefficient kappa: M_zeta/I = kappa sin(theta) (003 Eqs. "
        "18-21; example 0.02)"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P, sigma, "sigma", "1", 0.0, -INFINITY, INFINITY, 0,
        "pitch/yaw moment ratio sigma: M_eta/I = sigma kappa sin(theta) (003 "
        "Eq. 17; example 10; < 0 restoring)"),
    CONING_PARAM_ENUM(
        CONING_SEC_INITIAL, P, mode, "mode", "fast|slow|custom", 0,
        "initial rates of a quasi-steady pure mode (Eq. 17), or custom"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, P, theta0, "theta", "rad",
                      M_PI / 180.0, 0, M_PI / 2, CONING_F_GT_MIN,
                      "initial coning angle theta (Euler angle from X)"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, P, psi0, "psi", "rad", 0.0, -INFINITY,
                      INFINITY, 0, "initial precession angle psi"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, P, phi0, "phi", "rad", 0.0, -INFINITY,
                      INFINITY, 0, "initial spin angle phi"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, P, dtheta0, "thetadot", "rad/s", NAN,
                      -INFINITY, INFINITY, CONING_F_DERIVED_OK,
                      "initial thetadot (default: the mode's; custom: 0)"),
    CONING_PARAM_REAL(
        CONING_SEC_INITIAL, P, dpsi0, "psidot", "rad/s", NAN, -INFINITY,
        INFINITY, CONING_F_DERIVED_OK,
        "initial psidot (default: the mode's; custom: torque-free mu p/cos "
        "theta, Eq. 13)"),
};

static const coning_quantity derived[] = {
    CONING_DERIVED(P, mu_p, "mu_p", "rad/s", "mu p"),
    CONING_DERIVED(P, paper.psidot1, "psidot1_eq17", "rad/s",
                   "fast coning rate, Eq. (17)"),
    CONING_DERIVED(P, paper.psidot2, "psidot2_eq17", "rad/s",
                   "slow coning rate, Eq. (17)"),
    CONING_DERIVED(P, paper.lambda1, "lambda1_eq19", "1/s",
                   "fast-mode exponent, Eq. (19)"),
    CONING_DERIVED(P, paper.lambda2, "lambda2_eq19", "1/s",
                   "slow-mode exponent, Eq. (19)"),
    CONING_DERIVED(P, tau1, "tau1_eq19", "s", "1/|lambda1|, Eq. (20)"),
    CONING_DERIVED(P, exact.psidot1, "psidot1_exact", "rad/s",
                   "fast rate, exact small-angle root"),
    CONING_DERIVED(P, exact.psidot2, "psidot2_exact", "rad/s",
                   "slow rate, exact small-angle root"),
    CONING_DERIVED(P, exact.lambda1, "lambda1_exact", "1/s",
                   "fast exponent, exact small-angle root"),
    CONING_DERIVED(P, exact.lambda2, "lambda2_exact", "1/s",
                   "slow exponent, exact small-angle root"),
};

enum { O_THETA, O_PSIDOT, O_THETADOT, O_PHIDOT, O_PSI, O_P, O_AY, O_AZ, NOUT };

static const coning_quantity outputs[] = {
    CONING_OUTPUT_DISP("theta", "rad", "deg", 180.0 / M_PI,
                       "coning angle theta"),
    CONING_OUTPUT("psidot", "rad/s", "precession (coning) rate psidot"),
    CONING_OUTPUT_DISP("thetadot", "rad/s", "deg/s", 180.0 / M_PI,
                       "coning angle rate"),
    CONING_OUTPUT("phidot", "rad/s", "spin rate relative to the theta plane"),
    CONING_OUTPUT_DISP("psi", "rad", "deg", 180.0 / M_PI,
                       "precession angle psi"),
    CONING_OUTPUT("p", "rad/s", "roll rate p"),
    CONING_OUTPUT("axis_Y", "1",
                  "sin(theta) sin(psi): axis xi along inertial Y"),
    CONING_OUTPUT("axis_Z", "1",
                  "-sin(theta) cos(psi): axis xi along inertial Z"),
};

static const int plot_outputs[] = {O_THETA, O_PSIDOT, O_THETADOT, O_PHIDOT, -1};

static int derive(void *vp, const coning_derive_ctx *ctx, coning_err *err)
{
  (void)ctx; /* reads no files */
  P *p = vp;
  if (!(p->theta0 < M_PI / 2))
    return coning_errk(err, CONING_EINPUT, "initial.theta",
                       "expected an angle below 90 deg (the "
                       "Euler-angle equations need cos theta > 0), got %g rad",
                       p->theta0);
  p->mu_p = p->mu * p->p0;
  coning_sc_modes_paper(p->mu_p, p->kappa, p->sigma, &p->paper);
  coning_sc_modes_exact(p->mu_p, p->kappa, p->sigma, &p->exact);
  p->tau1 = 1.0 / fabs(p->paper.lambda1);
  if (p->mode != CONING_SC_MODE_CUSTOM) {
    double a, b;
    return coning_sc_mode_rates(p->mu_p, p->kappa, p->sigma, p->theta0, p->mode,
                                &a, &b, err);
  }
  return CONING_OK;
}

static int init(const void *vp, double y[], coning_err *err)
{
  const P *p = vp;
  double dpsi = p->mu_p / cos(p->theta0), dth = 0.0; /* Eq. (13) */
  if (p->mode != CONING_SC_MODE_CUSTOM &&
      coning_sc_mode_rates(p->mu_p, p->kappa, p->sigma, p->theta0, p->mode,
                           &dpsi, &dth, err))
    return err->code;
  y[CONING_SC_THETA] = p->theta0;
  y[CONING_SC_DTHETA] = isnan(p->dtheta0) ? dth : p->dtheta0;
  y[CONING_SC_PSI] = p->psi0;
  y[CONING_SC_DPSI] = isnan(p->dpsi0) ? dpsi : p->dpsi0;
  y[CONING_SC_PHI] = p->phi0;
  y[CONING_SC_P] = p->p0;
  return CONING_OK;
}

static int rhs(double t, const double y[], double dydt[], const void *vp,
               void *ws)
{
  (void)ws;
  const P *p = vp;
  const double s = sin(y[CONING_SC_THETA]);
  const double M[3] = {0.0, p->sigma * p->kappa * s, p->kappa * s};
  (void)t; /* autonomous */
  /* per unit I: I = 1, I_x = mu, constant inertia */
  return coning_sc_euler_deriv(y, p->mu, 1.0, 0.0, 0.0, M, dydt);
}

static void output(double t, const double y[], const void *vp, void *ws,
                   double out[])
{
  (void)ws;
  const P *p = vp;
  (void)t;
  (void)p;
  const double th = y[CONING_SC_THETA], psi = y[CONING_SC_PSI];
  out[O_THETA] = th;
  out[O_PSIDOT] = y[CONING_SC_DPSI];
  out[O_THETADOT] = y[CONING_SC_DTHETA];
  out[O_PHIDOT] = y[CONING_SC_P] - y[CONING_SC_DPSI] * cos(th);
  out[O_PSI] = psi;
  out[O_P] = y[CONING_SC_P];
  /* xi = (cos th, sin th sin psi, -sin th cos psi): 1-2-1 Euler sequence */
  out[O_AY] = sin(th) * sin(psi);
  out[O_AZ] = -sin(th) * cos(psi);
}

static const char *state_name(const void *p, size_t i)
{
  static const char *const n[] = {"theta",  "thetadot", "psi",
                                  "psidot", "phi",      "p"};
  (void)p;
  return i < CONING_SC_NEULER ? n[i] : NULL;
}

/* ---- steady motion (linear_stability) --------------------------------------
 * Spin about X (theta = 0) is steady -- the moments vanish there -- but the
 * Euler angles are singular on X. The chart: the body axis xi's inertial
 * components x = (xi_Y, xi_Z, xi_Y', xi_Z', p), xi_X = (1 - xi_Y^2 -
 * xi_Z^2)^1/2, in which Eqs. (8)-(12) read (vector form: omega = p xi + xi
 * x xi', h = I_x p xi + I xi x xi', h' = M; p' = M.xi/I_x = 0)
 *   xi'' = -|xi'|^2 xi + mu p xi x xi' - xi x M/I,
 *   M/I = kappa [sin(th) zeta + sigma sin(th) eta]
 *       = kappa [(X - (X.xi) xi) + sigma X x xi]
 * (X = cos th xi + sin th zeta and eta = zeta x xi give sin th zeta and
 * sin th eta as smooth vectors). Linearised at xi = X, z = xi_Y + i xi_Z
 * obeys z'' = i mu p z' + kappa (sigma + i) z: the exact small-angle
 * modes of derive() (coning_sc_modes_exact). tests/coning_sc_moments_test.c
 * checks the chart against rhs() at a non-singular state. Zero root: p
 * (conserved, M_xi = 0). */
static int chart_rhs(double t, const double x[], double f[], const void *vp,
                     void *ws)
{
  const P *p = vp;
  (void)t, (void)ws;
  const double yy = x[0], zz = x[1], s2 = yy * yy + zz * zz;
  if (!(s2 < 1.0)) return GSL_EBADFUNC;
  const double xx = sqrt(1.0 - s2);
  const double xi[3] = {xx, yy, zz};
  const double d[3] = {-(yy * x[2] + zz * x[3]) / xx, x[2], x[3]};
  const double d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  const double mp = p->mu * x[4], k = p->kappa, sg = p->sigma;
  /* xi x xi', xi x X = (0, xi_Z, -xi_Y), X - (X.xi) xi */
  const double c[3] = {xi[1] * d[2] - xi[2] * d[1], xi[2] * d[0] - xi[0] * d[2],
                       xi[0] * d[1] - xi[1] * d[0]};
  const double xX[3] = {0.0, xi[2], -xi[1]};
  const double pr[3] = {1.0 - xx * xx, -xx * yy, -xx * zz};
  for (int i = 1; i < 3; i++)
    f[i + 1] = -d2 * xi[i] + mp * c[i] - k * (xX[i] + sg * pr[i]);
  f[0] = x[2], f[1] = x[3], f[4] = 0.0;
  for (int i = 0; i < 5; i++)
    if (!isfinite(f[i])) return GSL_EBADFUNC;
  return GSL_SUCCESS;
}

static const char *chart_name(const void *vp, size_t i)
{
  static const char *const n[] = {"xi_Y", "xi_Z", "xi_Y_dot", "xi_Z_dot", "p"};
  (void)vp;
  return i < 5 ? n[i] : NULL;
}

static int steady(const void *vp, void *ws, coning_steady *s, coning_err *err)
{
  const P *p = vp;
  (void)ws, (void)err;
  /* the model's state on the steady spin, for the record: theta = 0 */
  s->y[CONING_SC_P] = p->p0;
  s->y[CONING_SC_DPSI] = p->mu_p;
  s->f = chart_rhs;
  s->name = chart_name;
  const double wref =
      fmax(fmax(fabs(p->exact.psidot1), fabs(p->exact.psidot2)), 1e-6);
  const int kinds[5] = {CONING_COORD_NUTATION, CONING_COORD_NUTATION,
                        CONING_COORD_NUTATION, CONING_COORD_NUTATION,
                        CONING_COORD_SPIN};
  const double sc[5] = {1.0, 1.0, wref, wref, fabs(p->p0)};
  const int grp[5] = {0, 1, 0, 1, -1};
  for (size_t i = 0; i < 5; i++) {
    s->idx[i] = i, s->kind[i] = kinds[i], s->scale[i] = sc[i];
    s->group[i] = grp[i], s->x[i] = 0.0;
  }
  s->n = 5;
  s->x[4] = p->p0;
  coning_steady_cons(s, "roll rate p (M_xi = 0)")[4] = 1.0;
  s->nutation = fabs(p->exact.psidot1);
  snprintf(s->note, sizeof s->note,
           "inertial axis components (xi_Y, xi_Z): the Euler angles are "
           "singular on the steady spin about X; phi, psi dropped");
  return CONING_OK;
}

const coning_model coning_model_coning_moments = {
    .name = "coning_moments",
    .cite = "003 Eqs. (9)-(21)",
    .doc = "axisymmetric spinner, pitch and yaw moments in the precessing "
           "frame (Euler angles)",
    .params = params,
    .nparams = CONING_COUNT(params),
    .derived = derived,
    .nderived = CONING_COUNT(derived),
    .outputs = outputs,
    .noutputs = NOUT,
    .params_size = sizeof(P),
    .nstate = CONING_SC_NEULER,
    .derive = derive,
    .init = init,
    .rhs = rhs,
    .jac = NULL,
    .output = output,
    .state_name = state_name,
    .next_event = NULL,
    .apply_event = NULL,
    .steady = steady,
    .cone_output = O_THETA,
    .phase_output = O_AY,
    .plot_outputs = plot_outputs,
};
