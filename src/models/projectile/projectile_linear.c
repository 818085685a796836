/* projectile_linear.c: McCoy's linearised pitching and yawing motion of a
 * spinning projectile with drag at one flight condition (Modern Exterior
 * Ballistics ch. 10; docs/projectile.md sec. 4-7):
 *
 *   xi'' + (H - iP) xi' - (M + iPT + E) xi = -PG + iG (C_D* + k_t^-2 C_Mq*)
 *
 * with the coefficients frozen at the deck's speed, spin, density and
 * Mach number. Integrated in time at that speed (t = s d/V, so the rates
 * per second are the per-calibre ones times V/d), state xi = right + i
 * down and its rate. Seed 003's missile_linear is the special case C_D =
 * g = 0 with the rate coefficients per q d/2u and C_Mq, C_Mad given apart
 * (E kept): the roots are the same (tests/projectile_linear_test.c). The
 * drag term -C_D* in H, which a frozen-speed time-domain model lacks, is
 * the arc-length form's (the yaw of a slowing shell grows per calibre as
 * its frequencies fall). */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "projectile_impl.h"

static int given(double v)
{
  return !isnan(v);
}

static size_t dim(const void *p)
{
  (void)p;
  return CONING_PL_NSTATE;
}

static int derive(void *vp, const coning_derive_ctx *ctx, coning_err *err)
{
  PRJ *p = vp;
  int rc;
  (void)ctx; /* the tables are CSV in SI: no units system, no store */
  if ((rc = coning_projectile_setup(p, p->V, err))) return rc;
  /* the air and the coefficients at the flight condition, through the
   * interpolants built here for the purpose */
  coning_projectile_ws *w = coning_projectile_ws_alloc(p, err);
  if (!w) return err->code;
  coning_air air = {NAN, NAN, NAN, NAN};
  char buf[700];
  if ((!given(p->rho_in) || !given(p->a_in)) &&
      coning_atmos_eval(&p->atm, w->atmos, p->altitude, &air)) {
    coning_projectile_ws_free(w);
    coning_projectile_range_msg(p, 2, p->altitude, NAN, buf, sizeof buf);
    return coning_errk(err, CONING_EINPUT, "parameters.altitude", "%s", buf);
  }
  p->rho = given(p->rho_in) ? p->rho_in : air.rho;
  p->a = given(p->a_in) ? p->a_in : air.a;
  p->mach = p->V / p->a;
  rc = coning_aero_eval(&p->aero, w->aero, p->mach, p->c);
  coning_projectile_ws_free(w);
  if (rc) {
    coning_projectile_range_msg(p, 1, p->mach, NAN, buf, sizeof buf);
    return coning_errk(err, CONING_EINPUT,
                       p->aero_file[0] && strcmp(p->aero_file, "none")
                           ? "parameters.aero"
                           : "parameters.mach",
                       "%s; V = %g m/s, a = %g m/s", buf, p->V, p->a);
  }
  const coning_bal_flight f = {p->rho, p->V, p->p0, p->g, p->theta};
  coning_bal_groups *g = &p->gr;
  coning_bal_groups_eval(&p->body, p->c, p->aero.split_damping, &f, g);
  if (g->M == 0.0)
    return coning_errk(err, CONING_EINPUT, "parameters.C_Ma",
                       "zero at Mach %g: the gyroscopic "
                       "stability factor is undefined",
                       p->mach);
  p->Sg = coning_bal_sg(g->P, g->M);
  p->Sd = coning_bal_sd(g->H, g->T);
  p->Sg_eff = coning_bal_sg(g->P, g->M + g->E);
  p->Sg_req = coning_bal_sg_required(p->Sd);
  p->margin = coning_bal_margin(p->Sg_eff, p->Sd);
  double re[2], im[2], phi[2], lam[2];
  coning_bal_roots(g->P, g->M, g->H, g->T, g->E, re, im);
  coning_bal_mccoy(g->P, g->M, g->H, g->T, phi, lam);
  coning_bal_mccoy_error(g->P, g->M, g->H, g->T, &p->d_phi, &p->d_lam);
  p->sF_re = re[0], p->sF_im = im[0], p->sS_re = re[1], p->sS_im = im[1];
  p->mF_phi = phi[0], p->mS_phi = phi[1], p->mF_lam = lam[0];
  p->mS_lam = lam[1];
  p->vd = p->V / p->d;
  p->lamF_s = re[0] * p->vd, p->lamS_s = re[1] * p->vd;
  p->omF_s = im[0] * p->vd, p->omS_s = im[1] * p->vd;
  coning_bal_repose(g, &p->rep_right, &p->rep_down);
  p->rep_classic = coning_bal_repose_classical(g);
  p->stable = re[0] < 0.0 && re[1] < 0.0;
  /* initial xi = right + i down from the axis yaw (beta right, alpha up);
   * xi-dot = axis rate (yaw_rate - i pitch_rate) less the turning of the
   * velocity, (V/d)(C_La* xi + iG) */
  p->xi0_re = p->beta0, p->xi0_im = -p->alpha0;
  p->dxi0_re = p->w_yaw / p->vd - g->CLa_s * p->xi0_re;
  p->dxi0_im = -p->w_pitch / p->vd - g->CLa_s * p->xi0_im - g->G;
  if (coning_bal_epicycle_init(g, p->xi0_re, p->xi0_im, p->dxi0_re, p->dxi0_im,
                               &p->epi, err)) {
    coning_err_set_key(err, "parameters");
    return coning_err_prefix(err, "parameters: ");
  }
  return CONING_OK;
}

static int init(const void *vp, double y0[], coning_err *err)
{
  const PRJ *p = vp;
  (void)err;
  y0[CONING_PL_XR] = p->xi0_re;
  y0[CONING_PL_XI] = p->xi0_im;
  y0[CONING_PL_DXR] = p->dxi0_re * p->vd;
  y0[CONING_PL_DXI] = p->dxi0_im * p->vd;
  return CONING_OK;
}

/* xi-dd = (V/d)^2 [(M + E + iPT) xi + F] - (V/d)(H - iP) xi-dot: the
 * arc-length equation at constant V (d/dt = (V/d) d/ds) */
static int rhs(double t, const double y[], double dydt[], const void *vp,
               void *ws)
{
  const PRJ *p = vp;
  const coning_bal_groups *g = &p->gr;
  (void)t, (void)ws; /* autonomous; no workspace */
  const double w = p->vd, w2 = w * w, K = g->M + g->E, PT = g->P * g->T;
  const double xr = y[CONING_PL_XR], xi = y[CONING_PL_XI];
  const double dr = y[CONING_PL_DXR], di = y[CONING_PL_DXI];
  dydt[CONING_PL_XR] = dr;
  dydt[CONING_PL_XI] = di;
  dydt[CONING_PL_DXR] =
      w2 * (K * xr - PT * xi + g->F_re) - w * (g->H * dr + g->P * di);
  dydt[CONING_PL_DXI] =
      w2 * (PT * xr + K * xi + g->F_im) - w * (g->H * di - g->P * dr);
  for (int i = 0; i < CONING_PL_NSTATE; i++)
    if (!isfinite(dydt[i])) return GSL_EBADFUNC;
  return GSL_SUCCESS;
}

static int jac(double t, const double y[], double *dfdy, double dfdt[],
               const void *vp, void *ws)
{
  const PRJ *p = vp;
  (void)t, (void)y, (void)ws;
  /* the per-calibre matrix, rows of xi'' scaled by (V/d)^2 and (V/d) */
  double a[16];
  coning_bal_matrix(&p->gr, a);
  const double w = p->vd;
  for (int i = 0; i < 4; i++)
    for (int j = 0; j < 4; j++) {
      const double sc = i < 2 ? 1.0 : (j < 2 ? w * w : w);
      dfdy[i * 4 + j] = a[i * 4 + j] * sc;
    }
  for (int i = 0; i < 4; i++)
    dfdt[i] = 0.0;
  return GSL_SUCCESS;
}

static void output(double t, const double y[], const void *vp, void *ws,
                   double out[])
{
  const PRJ *p = vp;
  (void)ws;
  const double xr = y[CONING_PL_XR], xi = y[CONING_PL_XI];
  double cr, ci;
  coning_bal_epicycle_eval(&p->epi, t * p->vd, &cr, &ci);
  out[0] = xr;
  out[1] = -xi;
  out[2] = hypot(xr, xi);
  out[3] = cr;
  out[4] = -ci;
  out[5] = hypot(xr - cr, xi - ci);
  out[6] = t * p->vd;
}

static const char *state_name(const void *p, size_t i)
{
  static const char *const names[] = {"xi_right", "xi_down", "xi_right_dot",
                                      "xi_down_dot"};
  (void)p;
  return i < CONING_PL_NSTATE ? names[i] : "?";
}

/* The steady motion for linear_stability: the yaw of repose (the constant
 * particular solution -(M + iPT + E) xi_R = F, derived rep_right/down) at
 * rest; all four states kept. Its roots are (V/d) times the exact arms of
 * projectile_stability (tests/linear_stability_test.c). */
static int steady(const void *vp, void *ws, coning_steady *s, coning_err *err)
{
  const PRJ *p = vp;
  (void)ws, (void)err;
  const double wref = fmax(fmax(fabs(p->omF_s), fabs(p->omS_s)), 1e-3);
  s->y[CONING_PL_XR] = p->rep_right;
  s->y[CONING_PL_XI] = p->rep_down;
  coning_steady_keep(s, CONING_PL_XR, CONING_COORD_NUTATION, 1.0, 0);
  coning_steady_keep(s, CONING_PL_XI, CONING_COORD_NUTATION, 1.0, 1);
  coning_steady_keep(s, CONING_PL_DXR, CONING_COORD_NUTATION, wref, 0);
  coning_steady_keep(s, CONING_PL_DXI, CONING_COORD_NUTATION, wref, 1);
  snprintf(s->note, sizeof s->note,
           "aeroballistic frame at V = %g m/s, p = %g rad/s: perturbations "
           "of the yaw of repose (%.3g, %.3g) rad",
           p->V, p->p0, p->rep_right, p->rep_down);
  return CONING_OK;
}

static const coning_param params[] = {
    CONING_PROJECTILE_PARAMS,
    CONING_PARAM_REAL(CONING_SEC_PARAM, PRJ, V, "V", "m/s", NAN, 0, INFINITY,
                      CONING_F_GT_MIN, "speed V (twist: the muzzle speed)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, PRJ, altitude, "altitude", "m", 0.0,
                      -INFINITY, INFINITY, 0,
                      "geometric altitude (air from the atmosphere)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, PRJ, rho_in, "rho", "kg/m^3", NAN, 0,
                      INFINITY, CONING_F_GT_MIN | CONING_F_DERIVED_OK,
                      "air density (default: the atmosphere's)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, PRJ, a_in, "a", "m/s", NAN, 0, INFINITY,
                      CONING_F_GT_MIN | CONING_F_DERIVED_OK,
                      "speed of sound (default: the atmosphere's)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, PRJ, theta, "theta", "rad", 0.0,
                      -M_PI / 2, M_PI / 2, 0,
                      "inclination of the velocity (gravity G = g d cos "
                      "theta/V^2)"),
    CONING_PROJECTILE_INITIAL,
};

#define D(f, name, unit, doc) CONING_DERIVED(PRJ, f, name, unit, doc)
#define DD(f, name, unit, disp, sc, doc)                                       \
  CONING_DERIVED_DISP(PRJ, f, name, unit, disp, sc, doc)
static const coning_quantity derived[] = {
    D(mach, "mach", "1", "Mach number V/a"),
    D(rho, "rho_used", "kg/m^3", "air density used"),
    D(a, "a_used", "m/s", "speed of sound used"),
    D(p0, "p_used", "rad/s", "spin (given, or from the twist at V)"),
    D(rate_factor, "rate_factor", "1",
      "factor applied to the rate coefficients (1: qd/V, 0.5: qd/2V)"),
    D(S_eff, "S_used", "m^2", "reference area used"),
    D(c[CONING_AERO_CD0], "C_D0_used", "1", "C_D0 at the Mach number"),
    D(c[CONING_AERO_CLA], "C_La_used", "1", "C_La at the Mach number"),
    D(c[CONING_AERO_CMA], "C_Ma_used", "1", "C_Ma (about the CG)"),
    D(c[CONING_AERO_CMQ_MAD], "C_Mq_Mad_used", "1", "C_Mq + C_Mad per qd/V"),
    D(c[CONING_AERO_CMPA], "C_Mpa_used", "1", "C_Mpa per pd/V"),
    D(c[CONING_AERO_CLP], "C_lp_used", "1", "C_lp per pd/V"),
    D(gr.P, "P", "1", "(I_x/I_y) p d/V, per calibre"),
    D(gr.M, "M", "1", "k_t^-2 C_Ma*, per calibre^2"),
    D(gr.H, "H", "1", "C_La* - C_D* - k_t^-2 (C_Mq* + C_Mad*)"),
    D(gr.T, "T", "1", "C_La* + k_a^-2 C_Mpa*"),
    D(gr.G, "G", "1", "g d cos(theta)/V^2"),
    D(gr.E, "E", "1", "C_La* (C_D* + k_t^-2 C_Mq*) (0 unless C_Mq alone)"),
    D(gr.CD_s, "CD_star", "1", "C_D0*, per calibre"),
    D(Sg, "S_g", "1", "gyroscopic stability factor P^2/(4M)"),
    D(Sd, "S_d", "1", "dynamic stability factor 2T/H"),
    D(Sg_req, "S_g_required", "1", "1/(S_d(2 - S_d)): S_g for stability"),
    D(margin, "margin", "1", "S_d(2 - S_d) - 1/S_g (> 0 with H > 0: stable)"),
    D(sF_re, "lambda_F", "1", "fast-arm damping, exact root, per calibre"),
    D(sS_re, "lambda_S", "1", "slow-arm damping, exact root, per calibre"),
    D(sF_im, "phi_F", "1", "fast-arm frequency phi', exact, rad/calibre"),
    D(sS_im, "phi_S", "1", "slow-arm frequency phi', exact, rad/calibre"),
    D(mF_lam, "lambda_F_mccoy", "1", "McCoy's closed form, per calibre"),
    D(mS_lam, "lambda_S_mccoy", "1", "McCoy's closed form, per calibre"),
    D(mF_phi, "phi_F_mccoy", "1", "McCoy's closed form, rad/calibre"),
    D(mS_phi, "phi_S_mccoy", "1", "McCoy's closed form, rad/calibre"),
    D(lamF_s, "lambda_F_per_s", "1/s", "fast-arm damping rate"),
    D(lamS_s, "lambda_S_per_s", "1/s", "slow-arm damping rate"),
    D(omF_s, "omega_F", "rad/s", "fast-arm frequency"),
    D(omS_s, "omega_S", "rad/s", "slow-arm frequency"),
    DD(rep_right, "repose_right", "rad", "deg", 180.0 / M_PI,
       "yaw of repose, right of the trajectory"),
    DD(rep_down, "repose_down", "rad", "deg", 180.0 / M_PI,
       "yaw of repose, below the trajectory (< 0: up)"),
    DD(rep_classic, "repose_classical", "rad", "deg", 180.0 / M_PI,
       "2 I_x p g cos(theta)/(rho S d V^3 C_Ma)"),
};
#undef D
#undef DD

static const coning_quantity outputs[] = {
    CONING_OUTPUT_DISP("yaw_right", "rad", "deg", 180.0 / M_PI,
                       "Re xi: axis right of the velocity"),
    CONING_OUTPUT_DISP("yaw_up", "rad", "deg", 180.0 / M_PI,
                       "-Im xi: axis above the velocity"),
    CONING_OUTPUT_DISP("yaw", "rad", "deg", 180.0 / M_PI, "total yaw |xi|"),
    CONING_OUTPUT_DISP("yaw_right_cf", "rad", "deg", 180.0 / M_PI,
                       "closed-form epicycle (exact roots), right"),
    CONING_OUTPUT_DISP("yaw_up_cf", "rad", "deg", 180.0 / M_PI,
                       "closed-form epicycle, up"),
    CONING_OUTPUT_DISP("epicycle_error", "rad", "deg", 180.0 / M_PI,
                       "|xi(integrated) - xi(closed form)|"),
    CONING_OUTPUT("s", "1", "arc length, calibres"),
};

static const int plot_outputs[] = {2, 0, 1, -1};

const coning_model coning_model_projectile_linear = {
    .name = "projectile_linear",
    .cite = "McCoy, Modern Exterior Ballistics ch. 10; 003 Eqs. (32)-(48) "
            "as the case C_D = g = 0",
    .doc = "spinning projectile, linear pitch/yaw with drag at one flight "
           "condition (S_g, S_d, arms, yaw of repose, epicycle)",
    .params = params,
    .nparams = CONING_COUNT(params),
    .derived = derived,
    .nderived = CONING_COUNT(derived),
    .outputs = outputs,
    .noutputs = CONING_COUNT(outputs),
    .params_size = sizeof(PRJ),
    .dim = dim,
    .derive = derive,
    .ws_alloc = NULL,
    .ws_free = NULL,
    .reset = NULL,
    .init = init,
    .rhs = rhs,
    .jac = jac,
    .output = output,
    .state_name = state_name,
    .next_event = NULL,
    .apply_event = NULL,
    .cone_output = 2,
    .phase_output = 0,
    .plot_outputs = plot_outputs,
    /* small yaw: sin(alpha_t) ~ alpha_t */
    .cone_valid_max = 30.0 * M_PI / 180.0,
    .steady = steady,
};
