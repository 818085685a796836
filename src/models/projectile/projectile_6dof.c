/* projectile_6dof.c: the trajectory of a spinning projectile as a rigid
 * body with drag, gravity, the atmosphere and Mach tables, in McCoy's
 * vector form (Modern Exterior Ballistics ch. 9; docs/projectile.md
 * sec. 3, 11b). State: position X, velocity V, angular momentum h about the
 * CG and the axis direction e (x downrange, y left, z up, flat Earth):
 *
 *   X' = V,  m V' = F,  h' = M,  e' = (h x e)/I_y,  p = h.e/I_x
 *
 * from h = I_x p e + I_y e x e'. There is no roll angle: the spin enters
 * only through h.e, so the integrator follows the epicyclic arms (about
 * 150 and 14 rad/s for the M107 at the muzzle) and never the spin (1386
 * rad/s): the non-rolling formulation. With q = rho v^2/2, v-hat, the
 * total yaw cos(alpha_t) = v-hat.e and w_t = (h - (h.e) e)/I_y:
 *   drag       -q S (C_D0 + C_Dd2 sin^2 alpha_t) v-hat
 *   lift        q S C_La (e - (v-hat.e) v-hat)
 *   Magnus      q S (p d/v) C_Npa (v-hat x e)
 *   gravity    -m g z-hat
 *   overturning q S d C_Ma (v-hat x e)
 *   damping     q S d (d/v) (C_Mq + C_Mad) w_t   (the sum: McCoy's practice)
 *               or q S d (d/v) [C_Mq w_t + C_Mad e x xi-dot] with C_Mad
 *               given alone, xi-dot = e' - v-hat' (as missile_6dof.c)
 *   Magnus      q S d (p d/v) C_Mpa (v-hat - (v-hat.e) e)
 *   spin        q S d (p d/v) C_lp e
 * (BRL signs, coning/aero.h). Linearised with constant coefficients this
 * is the arc-length equation of projectile_linear, drag term included
 * (tests/projectile_6dof_test.c). A table queried outside its range makes
 * the right-hand side return GSL_EDOM (a recoverable status: the step is
 * retried smaller, so a trial stage poking past the table costs nothing)
 * and records the query in the workspace; a flight that really leaves the
 * table ends there and the analysis names the Mach (or altitude) reached. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "projectile_impl.h"

static int given(double v)
{
  return !isnan(v);
}

static double dot3(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void cross3(const double a[3], const double b[3], double c[3])
{
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

static size_t dim(const void *p)
{
  (void)p;
  return CONING_P6_NSTATE;
}

static int derive(void *vp, const coning_derive_ctx *ctx, coning_err *err)
{
  PRJ *p = vp;
  int rc;
  (void)ctx; /* the tables are CSV in SI: no units system, no store */
  if ((rc = coning_projectile_setup(p, p->V0, err))) return rc;
  if (!given(p->z_ground)) p->z_ground = p->z0;
  /* the muzzle must lie inside the tables: "Mach reached at t = 0" */
  coning_projectile_ws *w = coning_projectile_ws_alloc(p, err);
  if (!w) return err->code;
  coning_air air;
  double c[CONING_AERO_NCOEF];
  int which;
  rc =
      coning_projectile_aero_at(p, w, p->z0, p->V0, &air, &p->mach0, c, &which);
  coning_projectile_ws_free(w);
  if (rc) {
    char buf[700];
    coning_projectile_range_msg(p, which, which == 1 ? p->mach0 : p->z0, 0.0,
                                buf, sizeof buf);
    const int file = p->aero_file[0] && strcmp(p->aero_file, "none");
    return coning_errk(err, CONING_EINPUT,
                       which == 2 ? "parameters.altitude0"
                       : file     ? "parameters.aero"
                                  : "parameters.mach",
                       "%s", buf);
  }
  p->rho0 = air.rho;
  p->a0 = air.a;
  return CONING_OK;
}

static int init(const void *vp, double y0[], coning_err *err)
{
  const PRJ *p = vp;
  (void)err;
  memset(y0, 0, CONING_P6_NSTATE * sizeof *y0);
  const double cq = cos(p->QE), sq = sin(p->QE);
  const double vh[3] = {cq, 0.0, sq};
  /* trajectory frame at the muzzle: right (-y), up = right x v-hat */
  const double right[3] = {0.0, -1.0, 0.0}, up[3] = {-sq, 0.0, cq};
  y0[CONING_P6_Z] = p->z0;
  for (int i = 0; i < 3; i++)
    y0[CONING_P6_VX + i] = p->V0 * vh[i];
  /* the axis: components beta (right) and alpha (up) transverse to v */
  const double b = p->beta0, a = p->alpha0, c = sqrt(1.0 - a * a - b * b);
  double e[3];
  for (int i = 0; i < 3; i++)
    e[i] = c * vh[i] + b * right[i] + a * up[i];
  /* transverse angular velocity: pitch (nose up) about right, yaw (nose
   * right) about down = -up; made normal to the axis */
  double w[3];
  for (int i = 0; i < 3; i++)
    w[i] = p->w_pitch * right[i] - p->w_yaw * up[i];
  const double we = dot3(w, e);
  for (int i = 0; i < 3; i++) {
    w[i] -= we * e[i];
    y0[CONING_P6_EX + i] = e[i];
    y0[CONING_P6_HX + i] = p->I_x * p->p0 * e[i] + p->I_y * w[i];
  }
  return CONING_OK;
}

static int rhs(double t, const double y[], double dydt[], const void *vp,
               void *vws)
{
  const PRJ *p = vp;
  coning_projectile_ws *ws = vws;
  const double *V = &y[CONING_P6_VX], *h = &y[CONING_P6_HX];
  /* the axis renormalised here, not in the state (the RHS stays pure) */
  const double en = sqrt(dot3(&y[CONING_P6_EX], &y[CONING_P6_EX]));
  const double e[3] = {y[CONING_P6_EX] / en, y[CONING_P6_EY] / en,
                       y[CONING_P6_EZ] / en};
  const double v = sqrt(dot3(V, V));
  const double vh[3] = {V[0] / v, V[1] / v, V[2] / v};
  coning_air air;
  double mach, c[CONING_AERO_NCOEF];
  int which;
  if (coning_projectile_aero_at(p, ws, y[CONING_P6_Z], v, &air, &mach, c,
                                &which)) {
    /* recoverable: GSL retries a smaller step; if the flight truly leaves
     * the table the step underflows and the analysis reports this query */
    ws->oor = which;
    ws->oor_t = t;
    ws->oor_value = which == 1 ? mach : y[CONING_P6_Z];
    return GSL_EDOM;
  }
  const double d = p->d, m = p->m;
  const double qS = 0.5 * air.rho * v * v * p->S_eff, qSd = qS * d;
  const double spin = dot3(h, e) / p->I_x, pdv = spin * d / v;
  const double ca = dot3(vh, e);
  double vx[3];
  cross3(vh, e, vx);
  const double s2 = dot3(vx, vx);
  const double CD = c[CONING_AERO_CD0] + c[CONING_AERO_CDD2] * s2;
  double F[3], Mo[3], wt[3];
  for (int i = 0; i < 3; i++) {
    F[i] = -qS * CD * vh[i] + qS * c[CONING_AERO_CLA] * (e[i] - ca * vh[i]) +
           qS * pdv * c[CONING_AERO_CNPA] * vx[i];
    wt[i] = (h[i] - p->I_x * spin * e[i]) / p->I_y;
  }
  F[2] -= m * p->g;
  /* e' = w_t x e = (h x e)/I_y */
  double de[3];
  cross3(wt, e, de);
  const double CMq =
      p->aero.split_damping ? c[CONING_AERO_CMQ] : c[CONING_AERO_CMQ_MAD];
  for (int i = 0; i < 3; i++)
    Mo[i] = qSd * (c[CONING_AERO_CMA] * vx[i] + (d / v) * CMq * wt[i] +
                   pdv * c[CONING_AERO_CMPA] * (vh[i] - ca * e[i]) +
                   pdv * c[CONING_AERO_CLP] * e[i]);
  if (p->aero.split_damping && c[CONING_AERO_CMAD] != 0.0) {
    /* alpha-dot damping on the rate of the yaw vector: xi-dot = e' -
     * v-hat', v-hat' = (F/m - (v-hat.F/m) v-hat)/v */
    double xd[3], exd[3];
    const double fv = dot3(F, vh) / m;
    for (int i = 0; i < 3; i++)
      xd[i] = de[i] - (F[i] / m - fv * vh[i]) / v;
    cross3(e, xd, exd);
    for (int i = 0; i < 3; i++)
      Mo[i] += qSd * (d / v) * c[CONING_AERO_CMAD] * exd[i];
  }
  for (int i = 0; i < 3; i++) {
    dydt[CONING_P6_X + i] = V[i];
    dydt[CONING_P6_VX + i] = F[i] / m;
    dydt[CONING_P6_HX + i] = Mo[i];
    dydt[CONING_P6_EX + i] = de[i];
  }
  dydt[CONING_P6_S] = v;
  for (int i = 0; i < CONING_P6_NSTATE; i++)
    if (!isfinite(dydt[i])) return GSL_EBADFUNC;
  return GSL_SUCCESS;
}

static void output(double t, const double y[], const void *vp, void *ws,
                   double out[])
{
  (void)t;
  coning_projectile_local(vp, ws, y, out);
}

static const char *state_name(const void *p, size_t i)
{
  static const char *const names[] = {"x",   "y",   "z",   "V_x", "V_y",
                                      "V_z", "h_x", "h_y", "h_z", "e_x",
                                      "e_y", "e_z", "path"};
  (void)p;
  return i < CONING_P6_NSTATE ? names[i] : "?";
}

static const coning_param params[] = {
    CONING_PROJECTILE_PARAMS,
    CONING_PARAM_REAL(CONING_SEC_PARAM, PRJ, V0, "V0", "m/s", NAN, 0, INFINITY,
                      CONING_F_GT_MIN, "muzzle velocity"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, PRJ, QE, "QE", "rad", NAN, -M_PI / 2,
                      M_PI / 2, CONING_F_GT_MIN,
                      "quadrant elevation (launch angle above horizontal)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, PRJ, z0, "altitude0", "m", 0.0,
                      -INFINITY, INFINITY, 0, "launch altitude"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, PRJ, z_ground, "ground", "m", NAN,
                      -INFINITY, INFINITY, CONING_F_DERIVED_OK,
                      "altitude of the impact (default: the launch's)"),
    CONING_PROJECTILE_INITIAL,
};

static const coning_quantity derived[] = {
    CONING_DERIVED(PRJ, p0, "p0", "rad/s", "muzzle spin"),
    CONING_DERIVED(PRJ, mach0, "mach0", "1", "muzzle Mach number"),
    CONING_DERIVED(PRJ, rho0, "rho0", "kg/m^3", "air density at the muzzle"),
    CONING_DERIVED(PRJ, a0, "a0", "m/s", "speed of sound at the muzzle"),
    CONING_DERIVED(PRJ, rate_factor, "rate_factor", "1",
                   "factor applied to the rate coefficients (1: qd/V, 0.5: "
                   "qd/2V)"),
    CONING_DERIVED(PRJ, S_eff, "S_used", "m^2", "reference area used"),
};

#define DEG 180.0 / M_PI
static const coning_quantity outputs[] = {
    [CONING_P6_O_RANGE] = CONING_OUTPUT("range", "m", "x, downrange"),
    [CONING_P6_O_DRIFT] =
        CONING_OUTPUT("drift", "m", "-y, right of the line of fire"),
    [CONING_P6_O_ALT] = CONING_OUTPUT("altitude", "m", "z"),
    [CONING_P6_O_SPEED] = CONING_OUTPUT("speed", "m/s", "|V|"),
    [CONING_P6_O_MACH] = CONING_OUTPUT("mach", "1", "Mach number"),
    [CONING_P6_O_YAW] =
        CONING_OUTPUT_DISP("yaw", "rad", "deg", DEG, "total yaw alpha_t"),
    [CONING_P6_O_YAW_RIGHT] = CONING_OUTPUT_DISP("yaw_right", "rad", "deg", DEG,
                                                 "axis right of the velocity"),
    [CONING_P6_O_YAW_UP] = CONING_OUTPUT_DISP("yaw_up", "rad", "deg", DEG,
                                              "axis above the velocity"),
    [CONING_P6_O_SPIN] = CONING_OUTPUT("spin", "rad/s", "p = h.e/I_x"),
    [CONING_P6_O_SG] = CONING_OUTPUT("S_g", "1", "local S_g"),
    [CONING_P6_O_SD] = CONING_OUTPUT("S_d", "1", "local S_d"),
    [CONING_P6_O_MARGIN] = CONING_OUTPUT(
        "margin", "1", "S_d(2 - S_d) - 1/S_g (> 0 with H > 0: stable)"),
    [CONING_P6_O_LAMF] =
        CONING_OUTPUT("lambda_F", "1/s", "local fast-arm damping (exact root)"),
    [CONING_P6_O_LAMS] =
        CONING_OUTPUT("lambda_S", "1/s", "local slow-arm damping (exact root)"),
    [CONING_P6_O_OMF] =
        CONING_OUTPUT("omega_F", "rad/s", "local fast-arm frequency"),
    [CONING_P6_O_OMS] =
        CONING_OUTPUT("omega_S", "rad/s", "local slow-arm frequency"),
    [CONING_P6_O_REP_RIGHT] = CONING_OUTPUT_DISP(
        "repose_right", "rad", "deg", DEG, "linear yaw of repose, right"),
    [CONING_P6_O_REP_UP] = CONING_OUTPUT_DISP("repose_up", "rad", "deg", DEG,
                                              "linear yaw of repose, up"),
    [CONING_P6_O_REP_CLASSIC] =
        CONING_OUTPUT_DISP("repose_classical", "rad", "deg", DEG,
                           "2 I_x p g cos(theta)/(rho S d v^3 C_Ma)"),
    [CONING_P6_O_THETA] = CONING_OUTPUT_DISP("theta", "rad", "deg", DEG,
                                             "inclination of the velocity"),
    [CONING_P6_O_PATH] = CONING_OUTPUT("path", "m", "path length"),
    [CONING_P6_O_DECEL] =
        CONING_OUTPUT("decel", "m/s^2", "deceleration along the path"),
};
#undef DEG

static const int plot_outputs[] = {CONING_P6_O_YAW, CONING_P6_O_ALT,
                                   CONING_P6_O_SG, CONING_P6_O_SD, -1};

const coning_model coning_model_projectile_6dof = {
    .name = "projectile_6dof",
    .cite = "McCoy, Modern Exterior Ballistics ch. 9 (vector 6-DOF, "
            "non-rolling)",
    .doc = "spinning projectile trajectory: drag, gravity, atmosphere, Mach "
           "tables; S_g, S_d, total yaw and yaw of repose along the flight",
    .params = params,
    .nparams = CONING_COUNT(params),
    .derived = derived,
    .nderived = CONING_COUNT(derived),
    .outputs = outputs,
    .noutputs = CONING_COUNT(outputs),
    .params_size = sizeof(PRJ),
    .dim = dim,
    .derive = derive,
    .ws_alloc = coning_projectile_ws_alloc,
    .ws_free = coning_projectile_ws_free,
    .reset = coning_projectile_ws_reset,
    .init = init,
    .rhs = rhs,
    .jac = NULL,
    .output = output,
    .state_name = state_name,
    .next_event = NULL,
    .apply_event = NULL,
    .cone_output = CONING_P6_O_YAW,
    .phase_output = CONING_P6_O_YAW_RIGHT,
    .plot_outputs = plot_outputs,
    .cone_valid_max = 0.0,
};
