/* coning/aec.h -- the Atmosphere Explorer-C dual-spin spacecraft with a
 * nonlinear rotor-platform bearing interface (seed 000).
 *
 * Parameters are the physical inputs of Table 1 and of the interface model;
 * the Table 1 quantities of the nomenclature (mu, A-bar, I-bar, I-tilde,
 * lambda, r, s, beta-bar, gamma-tilde, ...) are derived, never typed in. The
 * nomenclature is garbled in the OCR; the definitions adopted (each checked
 * against Eqs. 4a/4b and 11a) are:
 *   mu        = m m'/(m + m')                      reduced mass
 *   A-bar     = A + mu b'(b + b')
 *   I-bar_ii  = I_ii + A + mu (b + b')^2, i = 1,2  system transverse inertia
 *   I-bar_33  = I_33 + C
 *   I-tilde_ii= I_ii + mu b (b + b'),    i = 1,2   platform about Q-frame
 *   lambda_i  = C sigma0 / I-bar_ii,  r_i = A-bar / I-bar_ii,
 *   s_i       = mu b b' / I-tilde_ii
 *   beta-bar  = beta / I-bar_22,  gamma-tilde = gamma / I-tilde_22
 *   script-I  = I_33 C / I-bar_33   (relative-spin inertia of Eq. 9a)
 *   rho-bar   = sgn(sigma0) D rho / d_m  (Eq. 6)
 * Table 1 lists 117.12, 118.88, 136.63 kg m^2 under merged OCR labels; we
 * read them as I-bar_11, I-bar_22, I-bar_33 (system inertias), which gives a
 * rigid-spacecraft coning decay time constant of 12.5 min against the
 * paper's "12 min" (reading them as platform I_ii gives 13.1 min). The
 * parameter inertia_reading selects the other reading.
 *
 * Thread safety: reentrant -- every function reads only its arguments (the
 * const parameter structs may be shared by any number of threads) and writes
 * only the caller's outputs; no static state. */
#ifndef CONING_AEC_H
#define CONING_AEC_H

#include <stddef.h>
#include "coning/err.h"
#include "coning/model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Bearing torque-deflection forms M(phi) (000 Eq. 22, Fig. 6 and the
 * Discussion: "piecewise linear and fifth-order representations"). */
enum {
  CONING_AEC_CUBIC = 0, /* M = k3 phi^3 (Eq. 22: k3 = 1.0445e10 N m) */
  CONING_AEC_LINEAR,    /* M = k1 phi (linear interface, for checks) */
  CONING_AEC_PIECEWISE, /* slope k1 up to phi_knee, then k2 */
  CONING_AEC_QUINTIC,   /* M = k1 phi + k3 phi^3 + k5 phi^5 */
  CONING_AEC_TABLE      /* tabulated (phi_i, M_i), monotone Steffen spline */
};

enum { CONING_AEC_TABLE_MAX = 64 };

/* State slots of aec_bearing (dimension CONING_AEC_NSTATE, always). */
enum {
  CONING_AEC_U1 = 0, /* platform transverse rate u1, rad/s */
  CONING_AEC_U2,     /* u2, rad/s */
  CONING_AEC_PHI1,   /* interface deflection phi1, rad */
  CONING_AEC_PHI2,   /* phi2, rad */
  CONING_AEC_DPHI1,  /* phi1-dot, rad/s */
  CONING_AEC_DPHI2,  /* phi2-dot, rad/s */
  CONING_AEC_W,      /* damper fluid rate omega, rad/s (Eq. 11c) */
  CONING_AEC_SIG1,   /* relative spin perturbation sigma1, rad/s (Eq. 9a) */
  CONING_AEC_TM1,    /* motor torque perturbation T_M1, N m (Eq. 9b) */
  CONING_AEC_NSTATE
};

typedef struct {
  /* ---- Table 1 inputs (SI) ---- */
  double m, m_r;        /* platform and rotor masses m, m', kg */
  double b, b_r;        /* |b| (O to Q), |b'| (Q to O'), m */
  double I11, I22, I33; /* Table 1 inertias, kg m^2 (see inertia_reading) */
  int inertia_reading;  /* 0: Table 1 values are I-bar (system); 1: platform */
  double A, C;          /* rotor transverse and spin inertias, kg m^2 */
  double beta, gamma;   /* ring damper inertia kg m^2, viscous N m s/rad */
  double sigma0;        /* nominal rotor spin relative to platform, rad/s */
  double u30;           /* nominal platform spin (aec_spinning only), rad/s */
  /* ---- interface (Eqs. 5-8, 12, 22) ---- */
  int stiffness;         /* CONING_AEC_* form of M(phi) */
  double k1, k2, k3, k5; /* N m/rad, N m/rad, N m/rad^3, N m/rad^5 */
  double phi_knee;       /* piecewise knee, rad */
  double tab_phi[CONING_AEC_TABLE_MAX], tab_M[CONING_AEC_TABLE_MAX];
  size_t ntab_phi, ntab_M;
  double c;          /* viscous interface coefficient, N m s/rad (Eq. 7b) */
  double rho;        /* Coulomb coefficient rho (Eq. 6) */
  double D, d_m;     /* ball and pitch diameters, m */
  double alpha;      /* bearing contact angle, rad */
  double rho_bar_in; /* rho-bar given directly (NAN: from rho, D, d_m) */
  int rigid;         /* 1: phi == 0 (rigid spacecraft with damper) */
  int damper;        /* 1: ring damper on (11b, 11c) */
  /* ---- motor loop (Eqs. 9a, 9b) ---- */
  int motor; /* 1: tachometer loop on, Eq. (10) modified */
  double k_b, k_t, k_f, k_a, tau_f; /* loop gains (Fig. 4), tau_f in s */
  /* ---- initial conditions ---- */
  double cone0;  /* initial half-cone angle of x3 about H, rad */
  double phase0; /* azimuth of the initial transverse momentum, rad */
  double phi1_0, phi2_0, dphi1_0, dphi2_0; /* initial deflections, rates */
  double w0;            /* initial damper fluid rate, rad/s */
  double sig1_0, tm1_0; /* initial motor-loop states */
  /* ---- derived (derive()) ---- */
  double mu, A_bar;
  double Ip11, Ip22, Ip33; /* platform inertias I_ii */
  double Ib11, Ib22, Ib33; /* I-bar */
  double It11, It22;       /* I-tilde */
  double lambda1, lambda2, r1, r2, s1, s2;
  double beta_bar, gamma_til;
  double Iscript; /* I33 C / I-bar33 */
  double rho_bar; /* Eq. 6 */
  double kappa;   /* (d_m + D cos alpha)/(D sin alpha), Eq. 6 */
  double H3;      /* C sigma0, nominal axial momentum, N m s */
  double Hz;      /* axial momentum I-bar33 u30 + C sigma0 (= H3 when despun) */
  double Hphi; /* phi coefficient in H_t: C sigma0 + (C - A-bar) u30, N m s */
  double lambda_rigid; /* rigid nutation frequency, rad/s */
  double delta_r;      /* rigid + damper decay rate (<0 decays), 1/s */
  double tau_r;        /* -1/delta_r, s */
  double dM0;          /* M'(0), N m/rad */
  /* internal: the 2x2 solve of Eqs. (11a)-(11c) for u2-dot, phi2-dot-dot */
  double det2, g_damp;
  double Minv_spin[25]; /* aec_spinning: inverse mass matrix */
} coning_aec_params;

extern const coning_model coning_model_aec_bearing;
extern const coning_model coning_model_aec_spinning;

/* The workspace of both models: the monotone (Steffen) spline of the table
 * form of M(phi), built from the parameters' table. It has no run-time
 * state and is read-only once built, so the theory's parallel maps share
 * one. For the closed forms it is empty, and NULL may stand for it. */
typedef struct coning_aec_ws coning_aec_ws;
void *coning_aec_ws_alloc(const void *p, coning_err *err); /* derived p */
void coning_aec_ws_free(void *w);

/* Bearing moment M(phi) >= 0 for phi >= 0, N m, and dM/dphi; w is the
 * workspace of p (may be NULL unless stiffness is table). */
double coning_aec_moment(const coning_aec_params *p, const coning_aec_ws *w,
                         double phi);
double coning_aec_moment_slope(const coning_aec_params *p,
                               const coning_aec_ws *w, double phi);

/* Fill p with the Table 1 spacecraft, the Eq. (22) interface and defaults
 * (c = rho = 0 unless set after), then derive. */
int coning_aec_table1(coning_aec_params *p, coning_err *err);

/* Derived quantities (the model's derive(); reads no files). */
int coning_aec_derive(coning_aec_params *p, coning_err *err);

/* Rigid spacecraft with ring damper (Eqs. 11a-11c with phi = 0): the coning
 * eigenvalue delta_r +- j freq from the 3x3 linear system (LAPACKE). */
int coning_aec_rigid_eig(const coning_aec_params *p, double *delta_r,
                         double *freq, coning_err *err);

#ifdef __cplusplus
}
#endif
#endif
