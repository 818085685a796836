/* coning/despin.h -- despin of a dual-spin spacecraft with a triaxial rotor
 * and a dynamically unbalanced platform (seed 001, the Scher-Farrenkopf
 * spacecraft of its Ref. 4).
 *
 * Bodies: rotor A (principal inertias A1, A2, A3 about x1 x2 x3), platform B
 * (B1 about the bearing axis x1 = y1, B2 = B3 transverse, product of inertia
 * -P in the x1 y3 plane), mass-offset term D. The motion depends on the
 * inertias only through (seed 001 Eqs. 1, 9, 18)
 *   A = A1,  B = A2 + B3 + D,  C = A3 + B3 + D,  B1,  P,
 * so these five are the model parameters (A2, A3 follow from B2 + D if the
 * optional B2, D are given; they are then checked for realisability).
 *
 * Variables (seed 001 Sec. III): H = rotor-frame components of the system
 * angular momentum (|H| constant), alpha = platform angle relative to the
 * rotor, P_alpha = its conjugate momentum (the x1 component of the
 * platform's angular momentum, Eq. 6). Euler angles psi, theta, phi of the
 * rotor frame, 1-2-1 from an inertial frame with X along H (Fig. 2):
 *   H1 = H cos(theta), H2 = H sin(theta) sin(phi), H3 = H sin(theta) cos(phi)
 * (Eq. 25). Normal form (Eq. 26): a = sin(theta), p_alpha = P_alpha/H,
 * tau = (H/A) t, epsilon = P/B1, mu = (B - C)/B.
 *
 * Models (all share coning_despin_params):
 *   despin_exact        Eqs. (7), (8)-(10), (13), (16), L inverted exactly,
 *                       plus psi; state CONING_DESPIN_H1..PSI.
 *   despin_body         independent two-body Newton-Euler formulation in
 *                       rotor body rates (4x4 mass matrix) + attitude
 *                       direction cosines; state CONING_DESPIN_B_*.
 *   despin_first_order  Eqs. (20)-(21) (+ psi); same slots as despin_exact.
 *   despin_normal       Eq. (26) integrated in t (d/dt = (H/A) d/dtau);
 *                       state CONING_DESPIN_N_*.
 * Despin motor torque T_alpha (rotor on platform, about x1): one of the
 * laws CONING_DESPIN_T_*; T_alpha < 0 despins (P_alpha decreases).
 *
 * Readings adopted where the OCR of seed 001 is damaged (see docs/despin.md):
 *   Eq. (19c) "H3 C" read H3/C; Eq. (28a) "- B1 Omega_r" read "+ B1 Omega_r"
 *   (H1 = A omega1 + P_alpha); Eq. (26a) first term: the sign of the
 *   mu a sqrt(1-a^2) sin(2 phi) term follows from Eqs. (20b)-(20c), see
 *   despin_normal.c.
 *
 * Thread safety: reentrant -- every function reads only its arguments (the
 * const parameter structs may be shared by any number of threads) and writes
 * only the caller's outputs; no static state. */
#ifndef CONING_DESPIN_H
#define CONING_DESPIN_H

#include <stddef.h>
#include "coning/err.h"
#include "coning/model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* State slots of despin_exact and despin_first_order (dim 6). */
enum {
  CONING_DESPIN_H1 = 0, /* H1, rotor-frame angular momentum, N m s */
  CONING_DESPIN_H2,     /* H2, N m s */
  CONING_DESPIN_H3,     /* H3, N m s */
  CONING_DESPIN_ALPHA,  /* alpha, platform angle relative to rotor, rad */
  CONING_DESPIN_PALPHA, /* P_alpha, conjugate momentum (Eq. 6), N m s */
  CONING_DESPIN_PSI,    /* psi, precession Euler angle about H, rad */
  CONING_DESPIN_NSTATE
};

/* State slots of despin_body (dim 14). */
enum {
  CONING_DESPIN_B_W1 = 0, /* rotor body rate omega1, rad/s */
  CONING_DESPIN_B_W2,     /* omega2, rad/s */
  CONING_DESPIN_B_W3,     /* omega3, rad/s */
  CONING_DESPIN_B_OMEGA,  /* Omega = alpha-dot, platform relative rate */
  CONING_DESPIN_B_ALPHA,  /* alpha, rad */
  CONING_DESPIN_B_R,      /* 9 slots: direction-cosine matrix R, row-major,
                             inertial -> rotor (v_r = R v_i), inertial X
                             along H; R = R1(phi) R2(theta) R1(psi) */
  CONING_DESPIN_B_NSTATE = CONING_DESPIN_B_R + 9
};

/* State slots of despin_normal (dim 4); integrated in t, seconds. */
enum {
  CONING_DESPIN_N_A = 0, /* a = sin(theta) */
  CONING_DESPIN_N_PHI,   /* phi, rad */
  CONING_DESPIN_N_P,     /* p_alpha = P_alpha / H */
  CONING_DESPIN_N_ALPHA, /* alpha, rad */
  CONING_DESPIN_N_NSTATE
};

/* Motor torque laws. */
enum {
  CONING_DESPIN_T_NONE = 0, /* T_alpha = 0 */
  CONING_DESPIN_T_CONSTANT, /* T_alpha on for t_on <= t < t_off */
  CONING_DESPIN_T_TABLE,    /* table (t_i, T_i): hold or linear */
  CONING_DESPIN_T_ESCAPE    /* Ref. 4 switching (001 Sec. VI): constant
                               T_alpha until sw_t0, then -T_alpha
                               (reversed) for sw_rev seconds, then
                               T_alpha only while the switching function
                               says so, sampled every sw_dt (hold) */
};

/* Switching functions of CONING_DESPIN_T_ESCAPE. */
enum {
  CONING_DESPIN_SW_YDOT = 0, /* on while d y1-bar/d tau > 0: Eq. (32c) at
                                the state, low-passed (time const sw_tau) */
  CONING_DESPIN_SW_YDOT_NEG, /* on while that is < 0 */
  CONING_DESPIN_SW_CONE,     /* on while theta, low-passed (sw_tau), is
                                below its slow mean (sw_tau_mean): the
                                "top of the parabolic surface" */
  CONING_DESPIN_SW_Y1RATE    /* on while d y1-bar/d tau > 0, measured: the
                                rate of y1 = phi - alpha of the state,
                                two-pole low-passed (sw_tau each); its
                                fast-period mean is d y1-bar/d tau since
                                y1 - y1-bar is periodic (Eq. 33) */
  ,
  CONING_DESPIN_SW_YDOT_AVG /* on while d y1-bar/d tau > 0: Eq. (32c) at
                               the averaged state, found by inverting the
                               transformation (33) (despin_avg.h),
                               low-passed (sw_tau) */
};

/* Initial-state choices. */
enum {
  CONING_DESPIN_START_SPUN_UP = 0, /* Omega = 0, H along the locked
                                      system's major principal axis */
  CONING_DESPIN_START_ANGLES       /* theta0, phi0, alpha0 and Omega0 or
                                      P_alpha0 as given */
};

enum { CONING_DESPIN_TABLE_MAX = 64 };

typedef struct {
  /* ---- inertias (SI; the deck may give slug ft^2) ---- */
  double A;  /* A = A1, rotor inertia about x1, kg m^2 (Eq. 18) */
  double B;  /* B = A2 + B3 + D, kg m^2 */
  double C;  /* C = A3 + B3 + D, kg m^2 */
  double B1; /* platform inertia about the bearing axis, kg m^2 */
  double P;  /* platform product of inertia is -P (x1 y3), kg m^2 */
  double B2; /* optional platform transverse inertia B2 = B3 (NAN: unknown) */
  double D;  /* mass-offset inertia r^2 mA mB/(mA+mB), kg m^2 (0) */
  double H;  /* |H|, system angular momentum, N m s */
  /* ---- motor torque law ---- */
  int torque;         /* CONING_DESPIN_T_* */
  double T_alpha;     /* torque level, N m (< 0 despins) */
  double t_on, t_off; /* CONSTANT: on in [t_on, t_off), s */
  double tab_t[CONING_DESPIN_TABLE_MAX], tab_T[CONING_DESPIN_TABLE_MAX];
  size_t ntab_t, ntab_T;
  int tab_linear;     /* 1: linear between table points; 0: hold */
  int sw_fn;          /* CONING_DESPIN_SW_* */
  double sw_dt;       /* switching sample interval, s */
  double sw_t0;       /* switching law active from this time, s */
  double sw_rev;      /* reversed-torque interval after sw_t0, s */
  double sw_tau;      /* low-pass time constant of the switching signal, s */
  double sw_tau_mean; /* slow-mean time constant (SW_CONE), s */
  int sw_stop;        /* 1: torque off for good once the low-passed P_alpha
                         reaches 0 (platform despun), sampled every sw_dt;
                         CONSTANT: from t_on; ESCAPE: from sw_t0 + sw_rev */
  /* ---- initial conditions ---- */
  int start;                         /* CONING_DESPIN_START_* */
  double theta0, phi0, psi0, alpha0; /* rad */
  double Omega0;   /* relative rate alpha-dot, rad/s (if P_alpha0 NAN) */
  double P_alpha0; /* N m s (NAN: from Omega0) */
  /* ---- derived (derive()) ---- */
  double eps;           /* P / B1 */
  double mu;            /* (B - C)/B */
  double gamma;         /* Eq. (30) */
  double A_free;        /* 4BC/(B+C): resonance-free despin if A > A_free */
  double omega1_spun;   /* H/(A+B1)-ish: omega1 of the spun-up state, rad/s */
  double omega1_despun; /* H/A, omega1 when P_alpha = 0, theta = 0, rad/s */
  double Omega_r;      /* resonance Omega on the theta = 0 despin path, rad/s */
  double omega1_r;     /* resonance omega1 on that path, rad/s */
  double T_avoid_unit; /* |eps mu H^2/(2C)|, N m: Eq. (45) torque is
                          T_avoid_unit * x1max * x2max (normalised) */
} coning_despin_params;

/* The run-time state of the switching law: the workspace of the despin
 * models, reset at t0 of every run and advanced at the switching samples
 * (coning_despin_switch, the models' apply_event). */
typedef struct {
  int on;              /* torque currently on (T_ESCAPE) */
  int started;         /* filters initialised */
  double f, m, t_last; /* filtered signal, slow mean, last sample */
  double g;            /* first filter stage (SW_Y1RATE) */
  double p1, p2;       /* two-stage low-passed P_alpha (sw_stop) */
  int done;            /* sw_stop latched: torque off */
} coning_despin_sw;

/* The state at the start of a run: torque on, filters empty. */
void coning_despin_sw_reset(coning_despin_sw *sw);
/* Advance the switching law at a sample time t from an exact state y. */
void coning_despin_switch(const coning_despin_params *p, coning_despin_sw *sw,
                          double t, const double y[]);

/* Output columns of the H-variable models (despin_exact,
 * despin_first_order), in order. */
enum {
  CONING_DESPIN_O_THETA = 0,
  CONING_DESPIN_O_OMEGA1,
  CONING_DESPIN_O_OMEGA,
  CONING_DESPIN_O_PALPHA,
  CONING_DESPIN_O_H1,
  CONING_DESPIN_O_H2,
  CONING_DESPIN_O_H3,
  CONING_DESPIN_O_HMAG,
  CONING_DESPIN_O_ENERGY,
  CONING_DESPIN_O_OMEGA2,
  CONING_DESPIN_O_OMEGA3,
  CONING_DESPIN_O_PHI,
  CONING_DESPIN_O_PSI,
  CONING_DESPIN_O_ALPHA,
  CONING_DESPIN_O_PA,
  CONING_DESPIN_O_Y1,
  CONING_DESPIN_O_YDOT,
  CONING_DESPIN_O_TALPHA,
  CONING_DESPIN_O_PLAT,
  CONING_DESPIN_NOUT
};

/* All CONING_DESPIN_NOUT outputs (exact formulas) from an exact state at t
 * with the switching law's state sw (NULL: as at the start of a run). */
void coning_despin_output_exact(const coning_despin_params *p,
                                const coning_despin_sw *sw, double t,
                                const double y[], double out[]);

extern const coning_model coning_model_despin_exact;
extern const coning_model coning_model_despin_body;
extern const coning_model coning_model_despin_first_order;
extern const coning_model coning_model_despin_normal;

/* ---- closed-form helpers (no allocation, no failure) ------------------ */

/* gamma of Eq. (30): omega1r = -gamma Omega_r on the resonance line. */
double coning_despin_gamma(double A, double B, double C, double B1);
/* 4BC/(B+C): gamma < 1 (no resonance during despin) iff A exceeds it. */
double coning_despin_A_free(double B, double C);
/* Normal-form frequencies (Eq. 26b, 26d), c = sqrt(1 - a^2) = cos(theta),
 * p = p_alpha:
 *   Lambda_phi   = (A/C + A/B - 2) c / 2 + p
 *   Lambda_alpha = -((A + B1)/B1) p + c */
double coning_despin_Lambda_phi(double A, double B, double C, double c,
                                double p);
double coning_despin_Lambda_alpha(double A, double B1, double c, double p);
/* p_alpha at exact resonance for cos(theta) = c (Eq. 27). */
double coning_despin_p_res(double A, double B, double C, double B1, double c);
/* Eq. (45): |T| > |eps mu H x1max P_alpha_max / (2C)|, with H x1max and
 * P_alpha_max in N m s. */
double coning_despin_T_avoid(double eps, double mu, double C, double Hx1max,
                             double Palpha_max);

/* Fig. 4: smallest mu > 0 of the region where A/B > 1, gamma < 1 and
 * A1 < A2 + A3 all hold, for r = 2 (B2 + D)/B (NAN if none). */
double coning_despin_fig4_mu_min(double r);

/* ---- exact-state helpers (despin_exact slots; p derived) --------------- */

/* omega = L^-1 (H - h_alpha) (Eqs. 8-10), L inverted exactly. */
void coning_despin_omega(const coning_despin_params *p, const double y[],
                         double w[3]);
/* Relative rate Omega = alpha-dot (Eq. 7), rad/s. */
double coning_despin_Omega(const coning_despin_params *p, const double y[]);
/* Kinetic energy of rotation (Eq. 17), J. */
double coning_despin_energy(const coning_despin_params *p, const double y[]);
/* Coning angle theta = acos(H1/|H|) and phi = atan2(H2, H3) (Eq. 25). */
double coning_despin_theta(const double y[]);
double coning_despin_phi(const double y[]);
/* Motor torque T_alpha at t for the law in p, N m; the switching laws
 * (ESCAPE, sw_stop) read their held state sw (NULL: as at the start of a
 * run). */
double coning_despin_torque(const coning_despin_params *p,
                            const coning_despin_sw *sw, double t);
/* Switching function of the ESCAPE law from an exact state: d y1-bar/d tau
 * of Eq. (32c) evaluated at the instantaneous a, p_alpha, y1 = phi - alpha
 * (dimensionless). */
double coning_despin_ydot(const coning_despin_params *p, const double y[]);
/* Averaged state (L1 = cos theta-bar, x2-bar, y1-bar, y2-bar; the
 * CONING_DESPIN_AVG_* slots of despin_avg.h) of an exact state, by
 * inverting the first-order transformation (33) (despin_avg.h). Non-zero
 * where the inversion fails (theta near 0, eps or mu too large). */
int coning_despin_to_averaged(const coning_despin_params *p, const double y[],
                              double yb[4]);
/* d y1-bar/d tau of Eq. (32c) at that averaged state (NAN where the
 * inversion fails). */
double coning_despin_ydot_avg(const coning_despin_params *p, const double y[]);
/* Instantaneous d y1/d tau = (A/H)(phi-dot - alpha-dot) of an exact state,
 * phi-dot from Eq. (25) and H-dot = H x omega (Eq. 13), alpha-dot Eq. (7)
 * (dimensionless; NAN at theta = 0). */
double coning_despin_y1rate(const coning_despin_params *p, const double y[]);

/* Exact initial state (6 slots) from p's initial conditions. */
int coning_despin_initial(const coning_despin_params *p, double y[],
                          coning_err *err);
/* Conversions between formulations (exact slots <-> others). */
void coning_despin_to_normal(const coning_despin_params *p, const double y[],
                             double yn[4]);
void coning_despin_from_normal(const coning_despin_params *p,
                               const double yn[4], double y[6]);
/* Body state (w1 w2 w3 Omega alpha R) from an exact state; R from psi,
 * theta, phi. */
void coning_despin_to_body(const coning_despin_params *p, const double y[],
                           double yb[14]);
/* H, P_alpha of a body state into exact slots (psi from R). */
void coning_despin_from_body(const coning_despin_params *p, const double yb[],
                             double y[6]);

/* Fill p with the Ref. 4 data (A 300, B 250, C 275, B1 50 slug ft^2,
 * H 1800 slug ft^2/s), P from eps (P = eps B1), no torque, spun-up start;
 * then derive. */
int coning_despin_ref4(coning_despin_params *p, double eps, coning_err *err);
/* Derived quantities and cross-parameter checks (every model's derive();
 * reads no files). */
int coning_despin_derive(coning_despin_params *p, coning_err *err);

/* Unit conversions used by the Ref. 4 data. */
#define CONING_SLUG_FT2 1.3558179483314004 /* kg m^2 per slug ft^2 */
#define CONING_FT_LBF   1.3558179483314004 /* N m per ft lbf */

#ifdef __cplusplus
}
#endif
#endif
