/* spinner_impl.h -- private to src/models/spinner/: the workspace, the
 * appendage particle data, the pieces the model files share. */
#ifndef CONING_SPINNER_IMPL_H
#define CONING_SPINNER_IMPL_H

#include <math.h>
#include "coning/spinner.h"

/* Appendage data for the nonlinear element (docs/spinner.md 5.7), built once
 * from a modal-data file and kept in the case's store (read-only). Each
 * sub-body j is a cluster of particles with its mass, mass centre and
 * inertia (one particle if J_j = 0, else six on its principal axes);
 * particle p moves as rho_p = r_p + Psi_p eta - (eta^T D_j eta)/2 e_x in
 * the appendage frame, Psi_p = Phi_u^j - d~_p Phi_beta^j. */
struct coning_spinner_app_data {
  size_t npart, nbody, nmodes;
  double *pm;    /* particle masses [npart] */
  double *pr;    /* undeformed positions from Q [npart*3] */
  double *psi;   /* Psi_p, row-major 3 x N each [npart*3*N] */
  size_t *pbody; /* sub-body of each particle [npart] */
  int chain;     /* sub-bodies on a ray from Q: foreshortening D_j */
  double ex[3];  /* the chain's unit direction (appendage frame) */
  double *D;     /* D_j, N x N each [nbody*N*N] (NULL unless chain) */
  double sigma[CONING_SPINNER_MAX_MODES], delta[CONING_SPINNER_MAX_MODES];
  double mass, first_moment[3], inertia_Q[9]; /* rigid, about Q */
  char source[CONING_SPINNER_PATH];
};

/* Build the particle data of an appendage (NULL with err: integrals-only
 * data, too many modes, no memory). key names the record in messages. */
coning_spinner_app_data *coning_spinner_app_build(const void *appendage,
                                                  size_t nmodes_max,
                                                  const char *key,
                                                  coning_err *err);
void coning_spinner_app_data_free(void *d);

/* The state of a carrier (platform or rotor) at one evaluation. */
typedef struct {
  double R[9];   /* carrier frame -> b */
  double c[3];   /* origin (rotor mass centre), b */
  double wK[3];  /* angular velocity, b */
  double alK[3]; /* alpha_K^0 (the part without u-dot) */
  double a[3];   /* rotor axis (zero for the platform) */
  double Om;     /* rotor rate relative to the platform */
  int col;       /* mass-matrix column of Omega_i, -1 for the platform */
} spinner_carrier;

enum { SPIN_MAXCOL = 3 + 1 + CONING_SPINNER_MAX_MODES };

struct coning_spinner_ws {
  size_t nM;
  double *M;  /* nM x nM: the mass matrix (lower triangle while built) */
  double *L;  /* its Cholesky factor */
  double *f;  /* F - R */
  double *P;  /* 3 x nM: sum m V */
  double *ud; /* the solved accelerations */
  double *tmp;
  double *y2; /* a state copy (events) */
  double *f2; /* its derivative */
  /* run-time state, changed by apply_event only */
  double t_yoyo; /* next yo-yo switch time (INFINITY: none) */
  int yoyo_iter; /* switch-time refinements so far */
};

/* Assemble the mass matrix and F - R at (t, y) into w (M full, f), with the
 * invariants' pieces if inv is non-NULL (then D, Pm, Px, V, Vgg, H, T).
 * slug_acc (3 per slug) gets the explicit slug accelerations if non-NULL. */
int coning_spinner_assemble(const coning_spinner_params *p,
                            coning_spinner_ws *w, double t, const double y[],
                            coning_spinner_inv *inv, double *slug_acc);
/* Cholesky of w->M into w->L and the solve for w->ud; 0 or GSL_EBADFUNC
 * (not positive definite). */
int coning_spinner_solve(coning_spinner_ws *w);

/* Motor torque of rotor i at (t, y). */
double coning_spinner_motor_torque(const coning_spinner_params *p, size_t i,
                                   double t, const double y[]);
/* The platform's angle about the body axis a since t = 0 (despin loop):
 * the twist of conj(q0) (x) q about a, rad. */
double coning_spinner_twist(const coning_spinner_params *p, const double a[3],
                            const double y[]);

/* Small linear algebra on the stack. */
static inline void sp_cross(const double a[3], const double b[3], double c[3])
{
  const double x = a[1] * b[2] - a[2] * b[1], y = a[2] * b[0] - a[0] * b[2],
               z = a[0] * b[1] - a[1] * b[0];
  c[0] = x, c[1] = y, c[2] = z;
}
static inline double sp_dot(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
static inline void sp_mv(const double m[9], const double v[3], double o[3])
{
  const double x = m[0] * v[0] + m[1] * v[1] + m[2] * v[2],
               y = m[3] * v[0] + m[4] * v[1] + m[5] * v[2],
               z = m[6] * v[0] + m[7] * v[1] + m[8] * v[2];
  o[0] = x, o[1] = y, o[2] = z;
}
static inline void sp_mtv(const double m[9], const double v[3], double o[3])
{
  const double x = m[0] * v[0] + m[3] * v[1] + m[6] * v[2],
               y = m[1] * v[0] + m[4] * v[1] + m[7] * v[2],
               z = m[2] * v[0] + m[5] * v[1] + m[8] * v[2];
  o[0] = x, o[1] = y, o[2] = z;
}
static inline void sp_mm(const double a[9], const double b[9], double c[9])
{
  double t[9];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      t[3 * i + j] =
          a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j];
  for (int k = 0; k < 9; k++)
    c[k] = t[k];
}
/* Rot(a, phi) = E + sin(phi) a~ + (1 - cos(phi)) a~^2 (a unit). */
static inline void sp_rot(const double a[3], double phi, double R[9])
{
  const double s = sin(phi), c1 = 1.0 - cos(phi);
  const double x = a[0], y = a[1], z = a[2];
  R[0] = 1 - c1 * (y * y + z * z), R[1] = -s * z + c1 * x * y,
  R[2] = s * y + c1 * x * z;
  R[3] = s * z + c1 * x * y, R[4] = 1 - c1 * (x * x + z * z),
  R[5] = -s * x + c1 * y * z;
  R[6] = -s * y + c1 * x * z, R[7] = s * x + c1 * y * z,
  R[8] = 1 - c1 * (x * x + y * y);
}
/* body -> inertial from a quaternion (normalised here). */
void coning_spinner_qmat(const double q[4], double C[9]);

#endif
