/* coning/gyrostat.h -- the rigid gyrostat (reference model). State:
 * w[3] body rates, h[nrot] rotor axial momenta, q[4] attitude quaternion
 * (scalar first, body to inertial). See src/models/gyrostat.c.
 *
 * Thread safety: reentrant -- every function reads only its arguments (the
 * const parameter structs may be shared by any number of threads) and writes
 * only the caller's outputs; no static state. */
#ifndef CONING_GYROSTAT_H
#define CONING_GYROSTAT_H
#include <stddef.h>
#include "coning/model.h"

#ifdef __cplusplus
extern "C" {
#endif

enum { CONING_GYRO_MAX_ROTORS = 4 };

typedef struct {
  double J[9]; /* inertia of the whole, rotors included, kg m^2 */
  double axes[3 * CONING_GYRO_MAX_ROTORS];
  size_t naxes;
  double Cr[CONING_GYRO_MAX_ROTORS]; /* rotor axial inertias, kg m^2 */
  size_t nC;
  double g[CONING_GYRO_MAX_ROTORS]; /* motor torques on rotors, N m */
  size_t ng;
  double T[3]; /* external torque, body axes, N m */
  size_t nT;
  double e[3]; /* cone axis (deck) */
  size_t ne;
  double w0[3]; /* initial body rates, rad/s */
  size_t nw0;
  double Om0[CONING_GYRO_MAX_ROTORS]; /* initial relative spins, rad/s */
  size_t nOm0;
  double q0[4];
  size_t nq0;
  /* derived */
  size_t nrot;
  double a[3 * CONING_GYRO_MAX_ROTORS]; /* unit axes */
  double Jw[9], Jwinv[9];               /* J' = J - sum C a a^T, inverse */
  double Jp[3];                         /* principal inertias, ascending */
  double en[3], eperp[3], qn[4];
  double H0, T0;
  double nut;        /* nutation frequency about e, rad/s (NAN: none) */
  double nut_growth; /* divergence rate of an unstable spin about e, 1/s */
} coning_gyro_params;

extern const coning_model coning_model_gyrostat;

/* H in body axes, kinetic energy, for a state y. */
void coning_gyro_momentum(const coning_gyro_params *p, const double y[],
                          double H[3]);
double coning_gyro_energy(const coning_gyro_params *p, const double y[]);

/* Analytic Jacobian of the right-hand side (the model's jac) and the steady
 * spin with its reduction for linear_stability (the model's steady);
 * src/models/gyrostat_steady.c. */
int coning_gyro_jac(double t, const double y[], double *dfdy, double dfdt[],
                    const void *p, void *ws);
int coning_gyro_steady(const void *p, void *ws, coning_steady *s,
                       coning_err *err);

#ifdef __cplusplus
}
#endif
#endif
