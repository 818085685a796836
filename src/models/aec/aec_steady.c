/* src/models/aec/aec_steady.c -- the steady motion of both AE-C models
 * (seed 000) for linear_stability: the nominal spin, at which every state
 * of Eqs. (11a)-(11c) / (4a)-(4b) -- transverse rates, interface
 * deflections and rates, ring-damper fluid rate, motor-loop perturbations
 * -- is zero. The states the case does not use are left out (phi with
 * `rigid`, omega without the damper, sigma1 and T_M1 without the motor
 * loop): their derivatives are identically zero.
 *
 * Natural sizes, per milliradian of cone (theta_r = 1e-3): rates
 * lambda theta_r; the deflection that carries the rotor's precession torque
 * H3 lambda theta_r (M(phi) = that: 1e-6 rad for Table 1's linear
 * interface at 2e5 N m/rad, 2.5e-4 rad for the cubic Eq. 22, whose
 * difference step 1.5e-9 rad then leaves k3 h^2 = 2e-8 N m/rad beside
 * c = 20); the ring's fluid rate lambda theta_r, its share weighted by its
 * kinetic energy, beta / I-bar_22. With M'(0) = 0 the bearing has no stiffness at
 * zero deflection: linearised, phi1 and phi2 are cyclic (only c phi-dot
 * couples rotor and platform), each a zero root, and the rigid nutation
 * does not exist at zero amplitude -- the reason for the paper's
 * describing-function theory. Its frozen stiffness is the `linear` form
 * (interface_theory's frozen eigenvalue is this linearisation).
 *
 * Energy sink of the ring damper (references.md R7.1, Likins TR 32-860
 * IV.F, rigid-fluid limit), ring axis b2 in the platform:
 *   D = gamma beta^2 lambda^2 / (2 (beta^2 lambda^2 + gamma^2)),
 *   sigma = D H / (lambda I_t^2),  I_t^2 = I-bar_11 I-bar_22,
 * lambda the rigid platform-frame nutation frequency (lambda_rigid: H/I_t
 * when despun) and H = I-bar_33 u30 + C sigma0. Mode splitting
 * (linear_stability.md 5.4): the ring is driven by beta lambda per unit
 * transverse rate, Omega_c^2 = beta lambda^2/I_t, no spring (omega_d = 0,
 * detuning |lambda|), zeta omega_d = gamma/(2 beta). */
#include <math.h>
#include <stdio.h>
#include "coning/aec.h"
#include "aec_impl.h"

int coning_aec_steady(const void *vp, void *ws, coning_steady *s,
                      coning_err *err)
{
  const coning_aec_params *p = vp;
  (void)err;
  /* the steady state is the zero perturbation (s->y zeroed by the caller) */
  const double lam = isfinite(p->lambda_rigid) ? fabs(p->lambda_rigid) : 0.0;
  const double th = 1e-3, su = (lam > 0 ? lam : 1.0) * th;
  /* the deflection carrying the precession torque (file comment):
   * bisection on the monotone M(phi) over (0, 1 rad) */
  const double Mt = fabs(p->H3) * su;
  double lo = 0.0, hi = 1.0;
  if (!(coning_aec_moment(p, ws, hi) > Mt)) lo = hi = 1e-6;
  for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; it++) {
    const double mid = 0.5 * (lo + hi);
    if (coning_aec_moment(p, ws, mid) < Mt)
      lo = mid;
    else
      hi = mid;
  }
  const double sphi = hi > 0 ? hi : 1e-6;
  /* the fluid rate: size lambda theta_r, weighted by energy beta/I-bar */
  coning_steady_keep(s, CONING_AEC_U1, CONING_COORD_NUTATION, su, -1);
  coning_steady_keep(s, CONING_AEC_U2, CONING_COORD_NUTATION, su, -1);
  if (!p->rigid) {
    const size_t f1 =
        coning_steady_keep(s, CONING_AEC_PHI1, CONING_COORD_FLEX, sphi, 1);
    const size_t f2 =
        coning_steady_keep(s, CONING_AEC_PHI2, CONING_COORD_FLEX, sphi, 2);
    coning_steady_keep(s, CONING_AEC_DPHI1, CONING_COORD_FLEX, sphi * su / th,
                       1);
    coning_steady_keep(s, CONING_AEC_DPHI2, CONING_COORD_FLEX, sphi * su / th,
                       2);
    if (!(p->dM0 > 0)) {
      coning_steady_null(s, "phi1 (no bearing stiffness at 0)")[f1] = 1.0;
      coning_steady_null(s, "phi2 (no bearing stiffness at 0)")[f2] = 1.0;
    }
  }
  if (p->damper && p->beta > 0)
    s->weight[coning_steady_keep(s, CONING_AEC_W, CONING_COORD_DAMPER, su,
                                 -1)] = p->beta / p->Ib22;
  if (p->motor) {
    coning_steady_keep(s, CONING_AEC_SIG1, CONING_COORD_ROTOR, su, -1);
    coning_steady_keep(s, CONING_AEC_TM1, CONING_COORD_CONTROL,
                       p->Iscript * su * su / th, -1);
  }
  s->nutation = lam > 0 ? lam : NAN;
  if (p->damper && p->beta > 0 && lam > 0) {
    const double H = fabs(p->Hz), It2 = p->Ib11 * p->Ib22;
    const double l = p->lambda_rigid, b = p->beta, g = p->gamma;
    coning_sink *k = coning_steady_sink(s, "ring damper");
    k->lambda = l;
    k->D = 0.5 * g * b * b * l * l / (b * b * l * l + g * g);
    k->sigma = k->D * H / (l * It2);
    const double zw = g / (2 * b);
    k->r = (b * l * l / sqrt(It2)) / (l * l + zw * zw);
  }
  snprintf(s->note, sizeof s->note,
           "platform frame, perturbations of the nominal spin (u30 = %g "
           "rad/s, sigma0 = %g rad/s)%s",
           p->u30, p->sigma0, p->rigid ? "; rigid interface" : "");
  return CONING_OK;
}
