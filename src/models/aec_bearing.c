/* src/models/aec_bearing.c -- AE-C with its platform despun (u30 = 0):
 * seed 000 Eqs. (11a) with the ring-damper terms (11b) and the damper
 * equation (11c), interface torques (12) from the bearing model (5)-(7),
 * optionally the tachometer motor loop (9a)-(9b) with Eq. (10) modified.
 *
 * Solving (11a)-(11c) for the accelerations:
 *   E1  u1' + lambda1 (u2 + phi2') + r1 phi1'' = 0
 *   E3  u1' + s1 phi1''                        = tau1
 *     => phi1'' = -(lambda1 (u2 + phi2') + tau1)/(r1 - s1), u1' = tau1 - s1
 * phi1'' E2  u2' - lambda2 (u1 + phi1') + r2 phi2'' + beta-bar omega' = 0 E4
 * u2' + s2 phi2'' - gamma-tilde omega    = tau2 E5  omega' + u2' =
 * -(gamma/beta) omega                  (Eq. 11c)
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
 * A-bar) u30 (aec_common.c derive(); both reduce to C sigma0 here). The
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
#include <gsl/gsl_interp.h>
#include "coning/aec.h"
#include "aec_internal.h"

#define P coning_aec_params

static int rhs(double t, const double y[], double f[], void *vp)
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
    aec_interface(p, y, &T1, &T2, &Mphi);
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
  return aec_finite(f, CONING_AEC_NSTATE) ? GSL_SUCCESS : GSL_EBADFUNC;
}

const coning_quantity coning_aec_outputs_table[NOUT] = {
    {"cone", "rad", "deg", 180.0 / M_PI, 0,
     "half-cone angle of the platform spin axis x3 about H"},
    {"cone_rotor", "rad", "deg", 180.0 / M_PI, 0,
     "half-cone angle of the rotor axis x3' about H"},
    {"phi", "rad", "mrad", 1e3, 0, "interface deflection |phi|"},
    {"u1", "rad/s", "", 1.0, 0, "platform rate u1"},
    {"u2", "rad/s", "", 1.0, 0, "platform rate u2"},
    {"phi1", "rad", "mrad", 1e3, 0, "interface deflection phi1"},
    {"phi2", "rad", "mrad", 1e3, 0, "interface deflection phi2"},
    {"M", "N m", "", 1.0, 0, "bearing moment M(phi)"},
    {"w", "rad/s", "", 1.0, 0, "damper fluid rate omega"},
    {"H1", "N m s", "", 1.0, 0, "transverse angular momentum H1 (platform)"},
    {"H2", "N m s", "", 1.0, 0, "transverse angular momentum H2 (platform)"},
    {"energy", "J", "", 1.0, 0,
     "second-order energy (invariant when c = rho = 0, no damper, u30 = "
     "0)"},
    {"sigma1", "rad/s", "", 1.0, 0, "relative spin perturbation sigma1"},
    {"T_M1", "N m", "", 1.0, 0, "motor torque perturbation T_M1"},
};

/* V(phi) = int_0^phi M(s) ds: closed forms; the table's spline integrated
 * exactly (gsl_interp_eval_integ), plus the linear extension beyond it. */
static double potential(const P *p, double phi)
{
  const double f2 = phi * phi;
  switch (p->stiffness) {
  case CONING_AEC_CUBIC:
    return p->k3 * f2 * f2 / 4.0;
  case CONING_AEC_LINEAR:
    return p->k1 * f2 / 2.0;
  case CONING_AEC_QUINTIC:
    return f2 * (p->k1 / 2.0 + f2 * (p->k3 / 4.0 + f2 * p->k5 / 6.0));
  case CONING_AEC_PIECEWISE:
    if (phi <= p->phi_knee) return p->k1 * f2 / 2.0;
    return p->k1 * p->phi_knee * p->phi_knee / 2.0 +
           p->k1 * p->phi_knee * (phi - p->phi_knee) +
           p->k2 * (phi - p->phi_knee) * (phi - p->phi_knee) / 2.0;
  default: {
    const size_t n = p->ntab_phi;
    const double xe = p->tab_phi[n - 1], top = fmin(phi, xe);
    double v;
    if (gsl_interp_eval_integ_e(p->interp, p->tab_phi, p->tab_M, 0.0, top, NULL,
                                &v))
      return NAN;
    if (phi > xe) { /* trapezoid of the linear extension */
      v += 0.5 * (p->tab_M[n - 1] + coning_aec_moment(p, phi)) * (phi - xe);
    }
    return v;
  }
  }
}

void coning_aec_outputs(double t, const double y[], const void *vp,
                        double out[])
{
  const P *p = vp;
  (void)t;
  double H1, H2;
  coning_aec_momentum(p, y, &H1, &H2);
  const double H3 = fabs(p->Hz); /* = |C sigma0| when despun */
  const double f1 = p->rigid ? 0 : y[CONING_AEC_PHI1];
  const double f2 = p->rigid ? 0 : y[CONING_AEC_PHI2];
  const double dp1 = p->rigid ? 0 : y[CONING_AEC_DPHI1];
  const double dp2 = p->rigid ? 0 : y[CONING_AEC_DPHI2];
  const double phi = hypot(f1, f2);
  out[O_CONE] = atan2(hypot(H1, H2), H3);
  /* rotor axis n3' = (phi2, -phi1, 1) against H = (H1, H2, |H3|) */
  const double sg = p->Hz >= 0 ? 1.0 : -1.0;
  const double dot = sg * (f2 * H1 - f1 * H2) + H3;
  const double cr1 = -f1 * H3 - sg * H2, cr2 = H1 - sg * f2 * H3,
               cr3 = sg * (f2 * H2 + f1 * H1);
  out[O_CONE_ROTOR] = atan2(sqrt(cr1 * cr1 + cr2 * cr2 + cr3 * cr3), dot);
  out[O_PHI] = phi;
  out[O_U1] = y[CONING_AEC_U1];
  out[O_U2] = y[CONING_AEC_U2];
  out[O_PHI1] = f1;
  out[O_PHI2] = f2;
  out[O_M] = coning_aec_moment(p, phi);
  out[O_W] = y[CONING_AEC_W];
  out[O_H1] = H1;
  out[O_H2] = H2;
  const double Jr = p->A_bar - p->mu * p->b * p->b_r; /* A + mu b'^2 */
  const double u1 = y[CONING_AEC_U1], u2 = y[CONING_AEC_U2];
  out[O_ENERGY] =
      0.5 * (p->Ib11 * u1 * u1 + 2 * p->A_bar * u1 * dp1 + Jr * dp1 * dp1 +
             p->Ib22 * u2 * u2 + 2 * p->A_bar * u2 * dp2 + Jr * dp2 * dp2) +
      potential(p, phi);
  out[O_SIG1] = y[CONING_AEC_SIG1];
  out[O_TM1] = y[CONING_AEC_TM1];
}

static int derive(void *vp, coning_err *err)
{
  const P *p = vp;
  /* Eqs. (11a) are the despun case: a platform spin here would be ignored */
  if (p->u30 != 0.0)
    return coning_errf(err, CONING_EINPUT,
                       "parameters.u30: expected 0 rad/s for aec_bearing (the "
                       "platform-despun Eqs. 11a), got %g rad/s; use model "
                       "aec_spinning (Eqs. 4a-4b) for a spinning platform",
                       p->u30);
  return coning_aec_derive(vp, err);
}

const int coning_aec_plot_outputs[] = {O_CONE, O_PHI, O_M, O_W, -1};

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
    .dim = coning_aec_dim,
    .derive = derive,
    .release = coning_aec_release,
    .init = coning_aec_init,
    .rhs = rhs,
    .jac = NULL,
    .output = coning_aec_outputs,
    .state_name = coning_aec_state_name,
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
