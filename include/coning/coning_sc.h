/* coning/coning_sc.h -- coning of spin-stabilised spacecraft and upper
 * stages in the precessing Euler-angle frame (seed 003, Platus, "Missile and
 * Spacecraft Coning Instabilities"): body moments (Eqs. 9-21), precession
 * damper (Eq. 22), variable mass and jet damping (Eqs. 23-29), PAM slag
 * (Eqs. 30-31, Table 1).
 *
 * The OCR lacks Eqs. (1)-(16). Our reconstruction (derived in
 * docs/coning-spacecraft.md): axisymmetric body, roll inertia I_x,
 * transverse I, mu = I_x/I; inertial X along the initial angular momentum;
 * psi precession about X, theta coning (nutation) about the node axis eta,
 * phi spin about the symmetry axis xi; zeta = xi x eta lies in the theta
 * plane, X = cos(theta) xi + sin(theta) zeta. Frame rate (psidot cos th,
 * thetadot, psidot sin th); body rate p = phidot + psidot cos th      (12)
 * h = I_x p xi + I thetadot eta + I psidot sin th zeta                  (8)
 * d(I_x p)/dt                                             = M_xi       (9)
 * d(I thetadot)/dt + psidot sin th (I_x p - I psidot cos th) = M_eta   (10)
 * d(I psidot sin th)/dt + (I psidot cos th - I_x p) thetadot = M_zeta  (11)
 * Torque-free: theta const, psidot = mu p / cos th (13), phidot = (1-mu) p
 * (14). Variable inertia enters through the time derivatives (003 Eqs.
 * 25-27 "include variable moments of inertia in ... Eq. (8)").
 *
 * Thread safety: reentrant -- every function reads only its arguments (the
 * const parameter structs may be shared by any number of threads) and writes
 * only the caller's outputs; no static state. */
#ifndef CONING_CONING_SC_H
#define CONING_CONING_SC_H

#include <stddef.h>
#include "coning/err.h"
#include "coning/model.h"
#include "coning/plot.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- Euler-angle state shared by coning_moments, jet_damping, pam_slag -- */
enum {
  CONING_SC_THETA = 0, /* coning angle theta, rad */
  CONING_SC_DTHETA,    /* thetadot, rad/s */
  CONING_SC_PSI,       /* precession angle psi, rad */
  CONING_SC_DPSI,      /* psidot, rad/s */
  CONING_SC_PHI,       /* spin angle phi relative to the theta plane, rad */
  CONING_SC_P,         /* roll rate p, rad/s */
  CONING_SC_NEULER
};

/* Eqs. (9)-(12) with inertias I_x, It = I (kg m^2, or any common scale) and
 * their rates dIx, dI, moments M = (M_xi, M_eta, M_zeta) in the same
 * scale. Returns GSL_SUCCESS, or GSL_EBADFUNC when sin(theta) is below
 * CONING_SC_SIN_MIN (the Euler angles are singular on the X axis) or a
 * result is not finite. Allocates nothing. */
#define CONING_SC_SIN_MIN 1e-12
int coning_sc_euler_deriv(const double y[], double Ix, double It, double dIx,
                          double dI, const double M[3], double dydt[]);

/* ---- coning under body moments (003 Eqs. 15-21) ------------------------ */
/* Moments per unit transverse inertia in the precessing frame (reading of
 * the lost Eqs. 15-16, see docs): yaw M_zeta/I = kappa sin th, pitch
 * M_eta/I = sigma kappa sin th, so that Eqs. (17)-(19) and the example
 * (0.98 pi rad/s, 151 s) follow; sigma < 0 is a restoring pitch moment. */
typedef struct {
  double psidot1, psidot2; /* fast and slow coning rates, rad/s */
  double lambda1, lambda2; /* their growth exponents, 1/s (> 0 grows) */
} coning_sc_modes;

/* The paper's first-order formulas, Eqs. (17) and (19). mu_p != 0. */
void coning_sc_modes_paper(double mu_p, double kappa, double sigma,
                           coning_sc_modes *m);
/* Exact small-angle modes: the roots s = lambda + i psidot of
 * s^2 - i mu_p s - kappa (sigma + i) = 0 (Eqs. 10-11 linearised in the
 * complex angle theta e^{i psi}); fast mode = larger psidot. */
void coning_sc_modes_exact(double mu_p, double kappa, double sigma,
                           coning_sc_modes *m);

enum { CONING_SC_MODE_FAST = 0, CONING_SC_MODE_SLOW, CONING_SC_MODE_CUSTOM };

typedef struct {
  double mu;    /* I_x / I (003 nomenclature) */
  double p0;    /* roll rate p, rad/s (constant: M_xi = 0) */
  double kappa; /* yaw-moment coefficient M_zeta/(I sin th), 1/s^2 */
  double sigma; /* pitch-to-yaw moment ratio (003 Eq. 17 example: 10) */
  int mode;     /* CONING_SC_MODE_*: initial rates of a pure mode */
  double theta0, psi0, phi0; /* initial Euler angles, rad */
  double dtheta0, dpsi0;     /* initial rates (NAN: from mode) */
  /* derived */
  double mu_p; /* mu p, rad/s */
  coning_sc_modes paper, exact;
  double tau1; /* 1/|lambda1| of Eq. (19), s */
} coning_sc_moments_params;

extern const coning_model coning_model_coning_moments;

/* Rates of a quasi-steady nonlinear mode at angle theta: pitch balance of
 * Eq. (10) with thetadd = 0, and Eq. (11) with psidot following that
 * balance as theta changes. CONING_EINPUT if sigma kappa cos th >
 * (mu p)^2/4 (no such mode). */
int coning_sc_mode_rates(double mu_p, double kappa, double sigma, double theta,
                         int mode, double *dpsi, double *dtheta,
                         coning_err *err);

/* ---- variable mass, jet damping and PAM slag (003 Eqs. 23-31) ---------- */
enum { CONING_SC_ROLL_JET = 0, CONING_SC_ROLL_CONSTANT };

typedef struct {
  double M0;     /* initial mass M_0, kg (Table 1: 3266) */
  double Mdot;   /* mass rate Mdot, kg/s, < 0 (Table 1: -23.6) */
  double t_burn; /* burn time, s (003: 85) */
  double k;      /* yaw radius of gyration k, m, constant (Eq. 28) */
  double mu;     /* I_x / I, constant (Table 1: 0.4) */
  double ell_in; /* jet-damping arm ell as given, m (NAN: from jd_in) */
  double jd_in;  /* (ell^2/k^2 - 1)/(ell^2/k^2) as given: net share of 1-D
                    jet damping (003 after Eq. 29; NAN: from ell_in) */
  int roll;      /* CONING_SC_ROLL_*: Eq. (25) or p held constant */
  double R_e;    /* radius of the ejected-gas disk R (Eq. 24), m */
  double F;      /* spin jet-damping factor F (Eq. 24): 1/2 or 2/3 */
  double T;      /* thrust T, N (Eq. 30) */
  double mdot_s; /* slag build-up rate mdot, kg/s (Eq. 30) */
  double r_s;    /* slag radial position r, m (Eq. 30) */
  double theta0, psi0, phi0, p0; /* initial state (rad, rad/s) */
  double dtheta0, dpsi0;         /* NAN: quasi-steady values */
  /* derived */
  double ell, jd_fraction; /* both, from whichever was given */
  double l2k2;             /* ell^2 / k^2 */
  double n_exp;            /* ell^2/k^2 - 1, the exponent of Eq. (29) */
  double a_roll;           /* R^2 F/(mu k^2) (roll jet) or 1 (constant p) */
  double p_exp;  /* p = p0 (M/M0)^p_exp, p_exp = a_roll - 1 (Eq. 25) */
  double M_end;  /* mass at burnout, kg */
  double m_slag; /* slag mass at burnout, kg */
  double theta_end_paper, theta_end_tan; /* closed forms at burnout, rad */
} coning_sc_burn_params;

/* Parameter-table entries common to jet_damping and pam_slag (P: the
 * coning_sc_burn_params type). */
#define CONING_SC_BURN_PARAMS(P)                                               \
  CONING_PARAM_REAL(CONING_SEC_PARAM, P, M0, "M0", "kg", NAN, 0, INFINITY,     \
                    CONING_F_GT_MIN,                                           \
                    "initial vehicle mass M_0 (003 Table 1: 3266 kg)"),        \
      CONING_PARAM_REAL(CONING_SEC_PARAM, P, Mdot, "Mdot", "kg/s", NAN,        \
                        -INFINITY, 0, 0,                                       \
                        "mass rate Mdot <= 0, constant during the burn "       \
                        "(Table 1: -23.6 kg/s)"),                              \
      CONING_PARAM_REAL(CONING_SEC_PARAM, P, t_burn, "t_burn", "s", NAN, 0,    \
                        INFINITY, CONING_F_GT_MIN,                             \
                        "burn time (003 Fig. 4: 85 s); coast after it"),       \
      CONING_PARAM_REAL(                                                       \
          CONING_SEC_PARAM, P, k, "k", "m", NAN, 0, INFINITY, CONING_F_GT_MIN, \
          "yaw radius of gyration k, constant (Eq. 28; Table 1: 0.914 m)"),    \
      CONING_PARAM_REAL(CONING_SEC_PARAM, P, mu, "mu", "1", NAN, 0, 2,         \
                        CONING_F_GT_MIN,                                       \
                        "inertia ratio I_x/I (Table 1: 0.4)"),                 \
      CONING_PARAM_REAL(CONING_SEC_PARAM, P, ell_in, "ell", "m", NAN, 0,       \
                        INFINITY, CONING_F_DERIVED_OK,                         \
                        "jet-damping arm ell, centre of mass to nozzle exit "  \
                        "(Eq. 23); or give "                                   \
                        "jd_fraction"),                                        \
      CONING_PARAM_REAL(CONING_SEC_PARAM, P, jd_in, "jd_fraction", "1", NAN,   \
                        -INFINITY, 1, CONING_F_DERIVED_OK,                     \
                        "net share of 1-D jet damping, 1 - k^2/ell^2 < 1 "     \
                        "(003 after Eq. 29: "                                  \
                        "0.4-0.8); or give ell"),                              \
      CONING_PARAM_ENUM(                                                       \
          CONING_SEC_PARAM, P, roll, "roll", "jet|constant", 0,                \
          "roll model: Eq. (25) with R, F, or p held constant (Eqs. 26-31)"),  \
      CONING_PARAM_REAL(                                                       \
          CONING_SEC_PARAM, P, R_e, "R", "m", 0.0, 0, INFINITY, 0,             \
          "radius R of the ejected-gas disk, e.g. the nozzle exit (Eq. 24)"),  \
      CONING_PARAM_REAL(                                                       \
          CONING_SEC_PARAM, P, F, "F", "1", 0.5, 0, 1, 0,                      \
          "spin jet-damping factor F (Eq. 24: 1/2 rigid, 2/3 uniform)"),       \
      CONING_PARAM_REAL(CONING_SEC_INITIAL, P, theta0, "theta", "rad", NAN, 0, \
                        1.5707963267948966, CONING_F_GT_MIN,                   \
                        "initial coning angle theta_0 (Table 1: 0.5 deg)"),    \
      CONING_PARAM_REAL(CONING_SEC_INITIAL, P, p0, "p", "rad/s", NAN,          \
                        -INFINITY, INFINITY, CONING_F_NONZERO,                 \
                        "initial roll rate p (Table 1: 300 deg/s)"),           \
      CONING_PARAM_REAL(CONING_SEC_INITIAL, P, psi0, "psi", "rad", 0.0,        \
                        -INFINITY, INFINITY, 0, "initial precession angle"),   \
      CONING_PARAM_REAL(CONING_SEC_INITIAL, P, phi0, "phi", "rad", 0.0,        \
                        -INFINITY, INFINITY, 0, "initial spin angle"),         \
      CONING_PARAM_REAL(CONING_SEC_INITIAL, P, dtheta0, "thetadot", "rad/s",   \
                        NAN, -INFINITY, INFINITY, CONING_F_DERIVED_OK,         \
                        "initial thetadot (default: quasi-steady)"),           \
      CONING_PARAM_REAL(CONING_SEC_INITIAL, P, dpsi0, "psidot", "rad/s", NAN,  \
                        -INFINITY, INFINITY, CONING_F_DERIVED_OK,              \
                        "initial psidot (default: mu p/cos theta, Eq. 13)")

/* Output columns of both burn models. */
enum {
  CONING_SC_BO_THETA = 0, /* integrated theta */
  CONING_SC_BO_EQ29,      /* Eq. (29) / (31) closed form */
  CONING_SC_BO_TAN,       /* nonlinear quasi-steady closed form */
  CONING_SC_BO_P,
  CONING_SC_BO_PCLOSED,
  CONING_SC_BO_PSIDOT,
  CONING_SC_BO_MASS,
  CONING_SC_BO_AY,
  CONING_SC_BO_N
};

/* Model functions shared by jet_damping and pam_slag (burn.c). */
int coning_sc_burn_init(const void *p, double y[], coning_err *err);
int coning_sc_burn_rhs(double t, const double y[], double dydt[], const void *p,
                       void *ws);
void coning_sc_burn_output(double t, const double y[], const void *p, void *ws,
                           double out[]);
double coning_sc_burn_next_event(const void *p, const void *ws, double t);
const char *coning_sc_euler_state_name(const void *p, size_t i);
extern const coning_quantity coning_sc_burn_outputs[CONING_SC_BO_N];
extern const int coning_sc_burn_plots[];
/* The descriptor members jet_damping and pam_slag share: state, outputs and
 * hooks (burnout is an event without a jump: a restart). */
#define CONING_SC_BURN_MODEL_COMMON                                            \
  .params_size = sizeof(coning_sc_burn_params),                                \
  .outputs = coning_sc_burn_outputs, .noutputs = CONING_SC_BO_N,               \
  .nstate = CONING_SC_NEULER, .init = coning_sc_burn_init,                     \
  .rhs = coning_sc_burn_rhs, .output = coning_sc_burn_output,                  \
  .state_name = coning_sc_euler_state_name,                                    \
  .next_event = coning_sc_burn_next_event, .cone_output = CONING_SC_BO_THETA,  \
  .phase_output = CONING_SC_BO_AY, .plot_outputs = coning_sc_burn_plots

extern const coning_model coning_model_jet_damping;
extern const coning_model coning_model_pam_slag;

/* Shared by both models (the slag terms vanish when T mdot_s r_s = 0). */
int coning_sc_burn_derive(coning_sc_burn_params *p, coning_err *err);

/* Closed forms at time t (clamped to [0, t_burn]). form 0: the paper's
 * small-angle Eq. (31) (Eq. 29 without slag) with its constant p; form 1:
 * the nonlinear quasi-steady solution tan(theta) = H_t/H_a with the roll
 * model of p (tan theta follows the same linear equation, derived in docs).
 * Returns theta, rad. */
double coning_sc_burn_theta(const coning_sc_burn_params *p, double t, int form);
/* Roll rate of the roll model at t (Eq. 25 integrated), rad/s. */
double coning_sc_burn_roll(const coning_sc_burn_params *p, double t);

/* Slag build-up rate mdot_s that makes the integrated pam_slag model reach
 * theta_target at burnout (Brent root search on full integrations; p is
 * copied, not changed). rtol: integrator tolerance. */
int coning_sc_pam_slag_rate(const coning_sc_burn_params *p, double theta_target,
                            double rtol, double *mdot_s, int *iterations,
                            coning_err *err);
/* The same from the closed form (form as in coning_sc_burn_theta: theta
 * at burnout is affine in mdot_s). */
double coning_sc_pam_slag_rate_closed(const coning_sc_burn_params *p,
                                      double theta_target, int form);

/* ---- precession damper (003 Eq. 22, Fig. 2) ---------------------------- */
enum { CONING_SC_DAMPER_PASSIVE = 0, CONING_SC_DAMPER_DRIVEN };

/* State: body components of the system angular momentum about the system
 * centre of mass, damper angle alpha relative to the body, its conjugate
 * momentum, and the work done on the system by the damper torque. */
enum {
  CONING_SC_HX = 0,
  CONING_SC_HY,
  CONING_SC_HZ,
  CONING_SC_ALPHA,
  CONING_SC_PALPHA,
  CONING_SC_WORK,
  CONING_SC_NDAMPER
};

typedef struct {
  double Ix, It;  /* body roll and transverse inertias I_x, I, kg m^2 */
  double M_body;  /* body mass for the reduced mass, kg (0: m << M) */
  double m;       /* damper mass m, kg */
  double R;       /* damper radius R, m */
  double h;       /* axial distance of the damper plane from the body
                     centre of mass, m (Fig. 2) */
  double c;       /* viscous coefficient, N m s/rad (torque on the mass
                     -c (alphadot - omega_d)) */
  int drive;      /* CONING_SC_DAMPER_*: passive or driven rotor */
  double omega_d; /* driven: commanded rotor rate relative to the body,
                     rad/s (NAN: -2 (1 - mu) p0, twice the spin rate
                     of the theta plane, reversed) */
  double theta0, p0, Phi0; /* initial coning angle, roll rate, damper angle
                              from -zeta toward eta (Fig. 2), rad, rad/s */
  double alphadot0;        /* initial damper rate relative to the body, rad/s
                              (NAN: at rest in the precessing frame, -(1-mu) p0) */
  /* derived */
  double mu;             /* Ix / I */
  double m_r;            /* reduced mass m M/(m + M) */
  double rate_locked;    /* d(theta^2)/dt, damper locked in the precessing
                            frame (Eqs. 22 + 11), rad^2/s */
  double lambda_dragged; /* exponent of theta, damper dragged with the
                            body (small-oscillation energy sink), 1/s */
  double tilt;           /* principal-axis tilt m_r h R / |Ix - I|, rad */
  double theta_unlock;   /* coning angle below which the centrifugal torque
                            m_r psidot^2 h R sin(theta) can no longer hold
                            the damper against c |phidot + omega_d|: it
                            slips and the strong (locked) damping ends, rad */
} coning_sc_damper_params;

extern const coning_model coning_model_precession_damper;

/* Generalised velocities (omega_x, omega_y, omega_z, alphadot) of a damper
 * state (solves the 4x4 inertia system). */
void coning_sc_damper_velocity(const coning_sc_damper_params *p,
                               const double y[], double v[4]);
/* Kinetic energy of a state, J. */
double coning_sc_damper_energy(const coning_sc_damper_params *p,
                               const double y[]);

#ifdef __cplusplus
}
#endif
#endif
