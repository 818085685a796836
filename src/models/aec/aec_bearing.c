/* src/models/aec/aec_bearing.c -- AE-C with its platform despun (u30 = 0):
 * seed 000 Eqs. (11a) with the ring-damper terms (11b) and the damper
 * equation (11c), interface torques (12) from the bearing model (5)-(7),
 * optionally the tachometer motor loop (9a)-(9b) with Eq. (10) modified.
 *
 * Solving (11a)-(11c) for the accelerations:
 *   E1  u1' + lambda1 (u2 + phi2') + r1 phi1'' = 0
 *   E3  u1' + s1 phi1''                        = tau1
 *     => phi1'' = -(lambda1 (u2 + phi2') + tau1)/(r1 - s1),
 *        u1' = tau1 - s1 phi1''
 *   E2  u2' - lambda2 (u1 + phi1') + r2 phi2'' + beta-bar omega' = 0
 *   E4  u2' + s2 phi2'' - gamma-tilde omega    = tau2
 *   E5  omega' + u2' = -(gamma/beta) omega                  (Eq. 11c)
 *     => a 2x2 system in u2', phi2'' after eliminating omega'.
 * With `rigid`, phi == 0 and the platform equations E3, E4 drop out (they
 * would give the interface torque).
 *
 * Cone angle: the half-cone angle of the platform spin axis x3 about the
 * angular momentum H, theta = atan(|H_t| / |H3|), with the transverse
 * momentum to first order (integrals of Eqs. 11a)
 *   H1 = I-bar_11 u1 + A-bar phi1' + C sigma0 phi2
 *   H2 = I-bar_22 u2 + A-bar phi2' - C sigma0 phi1 + beta omega,
 * the rotor spin momentum C sigma0 n3' tilted with the rotor (n3' = phi2 n1
 * - phi1 n2 + n3, Eq. 1). The rotor axis's own cone angle is also output.
 * The outputs are shared with aec_spinning, where H3 is H_axial = I-bar_33
 * u30 + C sigma0 and C sigma0 in H1, H2 becomes Hphi = C sigma0 + (C -
 * A-bar) u30 (aec.c derive(); both reduce to C sigma0 here). The
 * energy output is this model's invariant; with u30 it is not one.
 *
 * Energy: with c = rho = 0 and no damper, (11a) is a conservative
 * gyroscopic system in (theta_i, phi_i) with theta_i' = u_i, mass matrix
 * [[I-bar, A-bar], [A-bar, A + mu b'^2]] per axis and potential
 * V = int_0^phi M(s) ds, so E = sum_i (I-bar_ii u_i^2 + 2 A-bar u_i phi_i'
 * + (A + mu b'^2) phi_i'^2)/2 + V(phi) is an invariant (output "energy"). */
#include <math.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "coning/aec.h"
#include "aec_impl.h"

#define P coning_aec_params

static int rhs(double t, const double y[], double f[], const void *vp, void *ws)
{
  const P *p = vp;
  (void)t;
  double T1, T2, Mphi;
  const double u1 = y[CONING_AEC_U1], u2 = y[CONING_AEC_U2];
  const double w = y[CONING_AEC_W];
  memset(f, 0, CONING_AEC_NSTATE * sizeof *f);
  if (p->rigid) {
    f[CONING_AEC_U1] = -p->lambda1 * u2;
    f[CONING_AEC_U2] =
        (p->lambda2 * u1 + p->beta_bar * p->g_damp * w) / (1.0 - p->beta_bar);
    f[CONING_AEC_W] = p->damper ? -p->g_damp * w - f[CONING_AEC_U2] : 0.0;
    Mphi = 0.0;
  } else {
    aec_interface(p, ws, y, &T1, &T2, &Mphi);
    const double tau1 = T1 / p->It11, tau2 = T2 / p->It22;
    const double dp1 = y[CONING_AEC_DPHI1], dp2 = y[CONING_AEC_DPHI2];
    const double a1 = -(p->lambda1 * (u2 + dp2) + tau1) / (p->r1 - p->s1);
    f[CONING_AEC_U1] = tau1 - p->s1 * a1;
    const double R2 = p->lambda2 * (u1 + dp1) + p->beta_bar * p->g_damp * w;
    const double R4 = tau2 + p->gamma_til * w;
    const double du2 = (R2 * p->s2 - p->r2 * R4) / p->det2;
    const double a2 = ((1.0 - p->beta_bar) * R4 - R2) / p->det2;
    f[CONING_AEC_U2] = du2;
    f[CONING_AEC_PHI1] = dp1;
    f[CONING_AEC_PHI2] = dp2;
    f[CONING_AEC_DPHI1] = a1;
    f[CONING_AEC_DPHI2] = a2;
    f[CONING_AEC_W] = p->damper ? -p->g_damp * w - du2 : 0.0;
  }
  aec_motor(p, y, Mphi, &f[CONING_AEC_SIG1], &f[CONING_AEC_TM1]);
  return coning_rhs_status(f, CONING_AEC_NSTATE);
}

static int derive(void *vp, const coning_derive_ctx *ctx, coning_err *err)
{
  const P *p = vp;
  (void)ctx; /* reads no files */
  /* Eqs. (11a) are the despun case: a platform spin here would be ignored */
  if (p->u30 != 0.0)
    return coning_errk(err, CONING_EINPUT, "parameters.u30",
                       "expected 0 rad/s for aec_bearing (the "
                       "platform-despun Eqs. 11a), got %g rad/s; use model "
                       "aec_spinning (Eqs. 4a-4b) for a spinning platform",
                       p->u30);
  return coning_aec_derive(vp, err);
}

const coning_model coning_model_aec_bearing = {
    .name = "aec_bearing",
    .cite = "000 Eqs. (5)-(12), (22); Table 1",
    .doc = "AE-C dual-spin spacecraft, platform despun, nonlinear bearing "
           "interface, ring damper, motor loop",
    .params = coning_aec_param_table,
    .nparams = CONING_AEC_NPARAMS,
    .nderived = CONING_AEC_NDERIVED,
    .derived = coning_aec_derived_table,
    .outputs = coning_aec_outputs_table,
    .noutputs = NOUT,
    .params_size = sizeof(P),
    .nstate = CONING_AEC_NSTATE,
    .derive = derive,
    .ws_alloc = coning_aec_ws_alloc,
    .ws_free = coning_aec_ws_free,
    .init = coning_aec_init,
    .rhs = rhs,
    .jac = NULL,
    .output = coning_aec_outputs,
    .state_name = coning_aec_state_name,
    .steady = coning_aec_steady,
    .cone_output = O_CONE,
    .phase_output = O_H1,
    .plot_outputs = coning_aec_plot_outputs,
    /* Eqs. (4), (11) are first order in the transverse rates and
     * deflections: beyond ~20-30 deg of cone they describe no spacecraft */
    .cone_valid_max = 30.0 * M_PI / 180.0,
    /* the stiff bearing interface limits the step by stability, where
     * rk8pd's 13 stages step 1.8x further than dop853's 12: 2.5x fewer rhs
     * evaluations over the Table 1 hour (samples every 0.5 s are few
     * against the steps, so its extra step per sample costs 2 %) */
    .integ_method = "rk8pd",
};
