/* src/models/aec/aec_impl.h -- what the two AE-C model files share (aec.c
 * defines it). Not installed. */
#ifndef CONING_AEC_IMPL_H
#define CONING_AEC_IMPL_H
#include "coning/aec.h"

/* Table sizes are constants so the model tables in the other files can be
 * static const; the definitions in aec.c are checked against them at
 * compile time (_Static_assert). */
enum { CONING_AEC_NPARAMS = 45, CONING_AEC_NDERIVED = 27 };
extern const coning_param coning_aec_param_table[CONING_AEC_NPARAMS];
extern const coning_quantity coning_aec_derived_table[CONING_AEC_NDERIVED];

/* Output columns, shared by both models. */
enum {
  O_CONE,
  O_CONE_ROTOR,
  O_PHI,
  O_U1,
  O_U2,
  O_PHI1,
  O_PHI2,
  O_M,
  O_W,
  O_H1,
  O_H2,
  O_ENERGY,
  O_SIG1,
  O_TM1,
  NOUT
};
extern const coning_quantity coning_aec_outputs_table[NOUT];
void coning_aec_outputs(double t, const double y[], const void *p, void *ws,
                        double out[]);
extern const int coning_aec_plot_outputs[];

int coning_aec_init(const void *p, double y[], coning_err *err);
/* int_0^top of the table spline (0 on success). */
int coning_aec_ws_integ(const coning_aec_ws *w, const double *x,
                        const double *y, double top, double *v);
const char *coning_aec_state_name(const void *p, size_t i);
/* The steady motion of both models for linear_stability (aec_steady.c). */
int coning_aec_steady(const void *p, void *ws, coning_steady *s,
                      coning_err *err);
void coning_aec_momentum(const coning_aec_params *p, const double y[],
                         double *H1, double *H2);
#include <math.h>
/* Interface torques on the platform, N m (000 Eqs. 10, 12): bearing
 * stiffness M(phi) along n_r, Coulomb -rho-bar M(phi) along n_f, viscous
 * c phi-dot; with the motor loop, the transverse components of T_M1 skewed
 * with the rotor (Eq. 8b as Eq. 12's addition: -T_M1 phi2, +T_M1 phi1). */
static inline void aec_interface(const coning_aec_params *p,
                                 const coning_aec_ws *w, const double y[],
                                 double *T1, double *T2, double *Mphi)
{
  const double f1 = y[CONING_AEC_PHI1], f2 = y[CONING_AEC_PHI2];
  const double phi = hypot(f1, f2);
  /* M(phi)/phi -> M'(0) as phi -> 0 keeps the undeflected state finite */
  const double k = phi > 0.0 ? coning_aec_moment(p, w, phi) / phi : p->dM0;
  *T1 = p->c * y[CONING_AEC_DPHI1] + k * (f1 + p->rho_bar * f2);
  *T2 = p->c * y[CONING_AEC_DPHI2] + k * (f2 - p->rho_bar * f1);
  if (p->motor) {
    *T1 -= y[CONING_AEC_TM1] * f2;
    *T2 += y[CONING_AEC_TM1] * f1;
  }
  *Mphi = k * phi;
}

/* Tachometer loop (000 Eqs. 9a, 9b): I-script sigma1' = T_M1 - n3.(T_c +
 * T_v1), with n3.T_c = rho-bar kappa M(phi) (Eq. 6) and n3.T_v1 = c sigma1
 * (Eq. 7b); tau_f T_M1' + T_M1 = -k_b k_t tau_f sigma1' - (k_b k_t + k_f
 * k_a k_t) sigma1. */
static inline void aec_motor(const coning_aec_params *p, const double y[],
                             double Mphi, double *dsig, double *dtm)
{
  if (!p->motor) {
    *dsig = *dtm = 0.0;
    return;
  }
  const double kap = isnan(p->kappa) ? 0.0 : p->kappa;
  const double s1 = y[CONING_AEC_SIG1], tm = y[CONING_AEC_TM1];
  *dsig = (tm - p->rho_bar * kap * Mphi - p->c * s1) / p->Iscript;
  *dtm = (-tm - p->k_b * p->k_t * p->tau_f * *dsig -
          (p->k_b * p->k_t + p->k_f * p->k_a * p->k_t) * s1) /
         p->tau_f;
}

#endif
