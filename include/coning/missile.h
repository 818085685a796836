/* coning/missile.h -- linear coning theory of spinning, nominally axisymmetric
 * missiles and projectiles: precession frequencies, damping exponents,
 * epicyclic motion, Magnus instability (seed 003, Eqs. 32-48) and roll
 * resonance lock-in from mass and trim asymmetries (Eqs. 49-50).
 * Models: missile_linear (small-angle pitch/yaw and lateral CG motion at
 * constant roll rate), missile_roll (angle of attack and roll rate with CG
 * offset and trim), missile_6dof (the same aerodynamics on a rigid body with
 * quaternion attitude: the nonlinear check). Analyses: missile_stability,
 * roll_resonance. Derivations and readings: docs/coning-missile.md.
 *
 * Notation (seed 003 nomenclature). mu = I_x/I, p roll rate, p_r = mu p/2,
 * omega^2 = L_theta x_s / I (natural pitch frequency, Eq. 34; negative for a
 * statically unstable, spin-stabilised shell), Omega = (p_r^2 + omega^2)^1/2
 * (the nomenclature prints "(p^2 + omega^2)^1/2"; Eq. 35 gives p_r). The
 * starred aerodynamic rates (1/s) are
 *   C_La*  = C_La q S / (m u)            lift (flight-path) rate
 *   C_mq*  = -C_mq  q S d^2 / (2 I u)    pitch damping (> 0 damps)
 *   C_ma.* = -C_ma. q S d^2 / (2 I u)    alpha-dot damping (> 0 damps; the
 *            nomenclature prints no minus sign: read as a slip, since
 *            C_ma. < 0 must damp and nu of Eq. 42 is "normally positive")
 *   C_npa* =  C_npa q S d^2 / (2 I u)    Magnus moment (> 0 undamps the
 *            + mode for p > 0: the paper's sign, Eqs. 43 and 46)
 *   C_lp*  =  C_lp q S d^2 / (2 I_x u)   roll damping (< 0 damps; the
 *            nomenclature's C_Lp* lacks the 1/I_x its unit needs)
 * Eq. (42) is OCR-garbled ("C_ma.* + C_ma.* + C_La.*"); read as
 * nu = C_mq* + C_ma.* + C_La*, the only reading whose derivation (docs/
 * coning-missile.md) reproduces Eqs. (41) and (45). nu_m = mu C_La* + C_npa*
 * (43), sigma = nu p_r - nu_m p (46), lambda_+- = (nu +- sigma/Omega)/2 (45).
 *
 * Sign of the exponents: Eq. (44) reads Theta-dot + lambda Theta = 0, so
 * lambda > 0 damps; Eqs. (47)-(48) print exp(+lambda t). The derivation
 * gives exp(-lambda t): here lambda_+- are the damping exponents of (44)-(45)
 * and growth_+- = -lambda_+- the exponents of (47)-(48). The paper's
 * stability verdict ("the exponent must remain negative for both precession
 * modes") is growth_+ < 0 and growth_- < 0.
 *
 * The + mode precesses at psi-dot_+ = p_r + Omega (same sense as the roll),
 * the - mode at psi-dot_- = p_r - Omega (Eq. 36).
 *
 * Thread safety: reentrant -- every function reads only its arguments (the
 * const parameter structs may be shared by any number of threads) and writes
 * only the caller's outputs; no static state. */
#ifndef CONING_MISSILE_H
#define CONING_MISSILE_H

#include <math.h>
#include <stddef.h>
#include "coning/err.h"
#include "coning/model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* State of missile_linear: axis direction Phi, its rate, the flight-path
 * direction Gamma (all complex "beta + i alpha" pairs in the non-rolling
 * aeroballistic frame, rad and rad/s) and the lateral CG displacement Y (m)
 * from the initial flight line. Angle of attack xi = Phi - Gamma. */
enum {
  CONING_MSL_PHI_B = 0, /* Re Phi, rad */
  CONING_MSL_PHI_A,     /* Im Phi, rad */
  CONING_MSL_DPHI_B,    /* Re Phi-dot, rad/s */
  CONING_MSL_DPHI_A,    /* Im Phi-dot, rad/s */
  CONING_MSL_GAM_B,     /* Re Gamma, rad */
  CONING_MSL_GAM_A,     /* Im Gamma, rad */
  CONING_MSL_Y_B,       /* Re Y, m */
  CONING_MSL_Y_A,       /* Im Y, m */
  CONING_MSL_NSTATE
};

/* State of missile_roll: complex angle of attack xi = beta + i alpha, its
 * rate, roll angle and roll rate. */
enum {
  CONING_MSR_XI_B = 0, /* beta, rad */
  CONING_MSR_XI_A,     /* alpha, rad */
  CONING_MSR_DXI_B,    /* beta-dot, rad/s */
  CONING_MSR_DXI_A,    /* alpha-dot, rad/s */
  CONING_MSR_ROLL,     /* roll angle phi_r of the trim direction, rad */
  CONING_MSR_P,        /* roll rate p, rad/s */
  CONING_MSR_NSTATE
};

/* Initial-condition choices of missile_linear ("mode"). */
enum {
  CONING_MSL_GIVEN = 0, /* alpha0, beta0 and their rates as given */
  CONING_MSL_PLUS,      /* pure + mode through (beta0, alpha0) */
  CONING_MSL_MINUS      /* pure - mode */
};

typedef struct {
  /* ---- vehicle and flight condition (SI) ---- */
  double m;          /* missile mass, kg */
  double I, I_x;     /* pitch/yaw and roll moments of inertia, kg m^2 */
  double u;          /* forward speed, m/s */
  double p;          /* roll rate (missile_roll: initial roll rate), rad/s */
  double q_inf, rho; /* dynamic pressure Pa, or air density kg/m^3 */
  double S, d;       /* reference area m^2 (default pi d^2/4), diameter m */
  /* ---- static stability: exactly one of ---- */
  double x_s;      /* static margin (centre of pressure aft of CG), m */
  double C_malpha; /* pitching-moment slope, 1/rad (< 0 stable) */
  double M_alpha;  /* pitching-moment derivative, N m/rad (< 0 stable) */
  /* ---- each aerodynamic term as a coefficient (with q, S, d) or as a
   *      dimensional derivative, exactly one of each pair ---- */
  double C_Lalpha, L_alpha; /* lift slope 1/rad; N/rad */
  double C_mq, M_q;         /* pitch damping per q d/2u; N m s/rad */
  double C_madot, M_adot;   /* alpha-dot damping; N m s/rad */
  double C_npa, M_pa;       /* Magnus moment per alpha p d/2u; N m s/rad^2 */
  double C_lp, L_p;         /* roll damping per p d/2u; N m s/rad */
  /* ---- roll resonance (missile_roll) ---- */
  double y_cg;    /* CG offset from the aerodynamic axis, m (signed: > 0
                     is Fig. 8a's orientation, roll torque +L y cos phi) */
  double theta_T; /* zero-roll trim angle of attack Theta_T, rad */
  double p_ss;    /* undisturbed steady roll rate of the roll drive, rad/s */
  int roll_free;  /* 1: roll equation integrated; 0: p held constant */
  /* ---- initial conditions ---- */
  double alpha0, beta0, dalpha0, dbeta0; /* rad, rad/s */
  int mode;                              /* CONING_MSL_* (missile_linear) */
  double roll0;                          /* roll angle, rad (missile_roll) */
  /* ---- derived (coning_missile_derive) ---- */
  double q_eff, S_eff; /* dynamic pressure and area used, Pa, m^2 */
  double La, xs, k;    /* L_theta N/rad, x_s m, radius of gyration m */
  double mu, p_r;      /* I_x/I, mu p/2 rad/s */
  double CLa_s, Cmq_s, Cmad_s, Cnpa_s, Clp_s; /* starred rates, 1/s */
  double omega2, omega;      /* omega^2 (signed) 1/s^2; omega (NAN if < 0) */
  double Omega2, Omega;      /* p_r^2 + omega^2, its root (NAN if <= 0) */
  double Sg;                 /* gyroscopic stability factor p_r^2/-omega^2 */
  double psi_p, psi_m;       /* Eq. (36) precession rates, rad/s */
  double psi_p37, psi_m37;   /* Eq. (37) slender approximation +-omega */
  double nu, nu_m, sigma;    /* Eqs. (42), (43) 1/s, (46) 1/s^2 */
  double lambda_p, lambda_m; /* Eq. (45) damping exponents, 1/s */
  double ell;                /* Eq. (38) k^2/x_s, m */
  double wl_u;               /* omega ell / u of Eq. (39) */
  double Theta_theta_40;     /* Theta/theta from Eq. (40) */
  /* exact roots s_+-  of the linear system (no small-damping expansion),
   * their modal constants, lengths and angle ratios */
  double s_re[2], s_im[2]; /* [0] + mode, [1] - mode, 1/s and rad/s */
  double ell_x[2];         /* CG coning radius / coning angle, m */
  double Theta_theta_x[2]; /* Theta/theta of a pure mode */
  double xi0_b, xi0_a, dxi0_b, dxi0_a; /* resolved initial xi, xi-dot */
  double K_re[2], K_im[2];   /* Eq. (48) K_+, K_- (exact roots), rad */
  double Kp_re[2], Kp_im[2]; /* K_+- for the Eq. (36)/(45) exponents */
  double Gm_b, Gm_a;         /* mean flight direction, rad */
  double Ym0_b, Ym0_a;       /* mean flight line at t = 0, m */
  /* roll resonance (Eqs. 49-50) */
  double p_crit, zeta; /* omega/(1-mu)^1/2 rad/s; damping ratio */
  double zeta_paper;   /* (nu - mu C_La*)/(2 omega (1-mu)^1/2) */
  double Ky;           /* L_theta y / I_x, 1/s^2 */
  int stable;          /* growth_+ < 0 and growth_- < 0 */
} coning_missile_params;

/* Parameter-table entries both missile models share (vehicle, flight
 * condition, aerodynamics). Coefficients are per radian (and per q d/2u,
 * p d/2u); unit "1" accepts "0.05 1/deg". NAN defaults with DERIVED_OK:
 * coning_missile_derive() checks that each term is given exactly once. */
#define CONING_MISSILE_PARAMS                                                  \
  CONING_PARAM_REAL(CONING_SEC_PARAM, coning_missile_params, m, "m", "kg",     \
                    NAN, 0, INFINITY, CONING_F_GT_MIN,                         \
                    "missile mass m (003 Eq. 32)"),                            \
      CONING_PARAM_REAL(CONING_SEC_PARAM, coning_missile_params, I, "I",       \
                        "kg m^2", NAN, 0, INFINITY, CONING_F_GT_MIN,           \
                        "pitch/yaw moment of inertia I (003 nomenclature)"),   \
      CONING_PARAM_REAL(CONING_SEC_PARAM, coning_missile_params, I_x, "I_x",   \
                        "kg m^2", NAN, 0, INFINITY, CONING_F_GT_MIN,           \
                        "roll moment of inertia I_x; mu = I_x/I"),             \
      CONING_PARAM_REAL(CONING_SEC_PARAM, coning_missile_params, u, "u",       \
                        "m/s", NAN, 0, INFINITY, CONING_F_GT_MIN,              \
                        "forward speed u"),                                    \
      CONING_PARAM_REAL(CONING_SEC_PARAM, coning_missile_params, p, "p",       \
                        "rad/s", NAN, -INFINITY, INFINITY, 0,                  \
                        "roll rate p (missile_roll: initial roll rate)"),      \
      CONING_PARAM_REAL(                                                       \
          CONING_SEC_PARAM, coning_missile_params, q_inf, "q_inf", "Pa", NAN,  \
          -INFINITY, INFINITY, CONING_F_DERIVED_OK,                            \
          "dynamic pressure q_inf (coefficient inputs; or rho)"),              \
      CONING_PARAM_REAL(CONING_SEC_PARAM, coning_missile_params, rho, "rho",   \
                        "kg/m^3", NAN, -INFINITY, INFINITY,                    \
                        CONING_F_DERIVED_OK,                                   \
                        "air density: q_inf = rho u^2/2 (or give q_inf)"),     \
      CONING_PARAM_REAL(CONING_SEC_PARAM, coning_missile_params, S, "S",       \
                        "m^2", NAN, -INFINITY, INFINITY, CONING_F_DERIVED_OK,  \
                        "reference area S (default pi d^2/4)"),                \
      CONING_PARAM_REAL(CONING_SEC_PARAM, coning_missile_params, d, "d", "m",  \
                        NAN, -INFINITY, INFINITY, CONING_F_DERIVED_OK,         \
                        "reference diameter d (coefficient inputs)"),          \
      CONING_PARAM_REAL(                                                       \
          CONING_SEC_PARAM, coning_missile_params, x_s, "x_s", "m", NAN,       \
          -INFINITY, INFINITY, CONING_F_DERIVED_OK,                            \
          "static margin x_s, centre of pressure aft of CG (Eq. 34)"),         \
      CONING_PARAM_REAL(CONING_SEC_PARAM, coning_missile_params, C_malpha,     \
                        "C_malpha", "1", NAN, -INFINITY, INFINITY,             \
                        CONING_F_DERIVED_OK,                                   \
                        "pitching-moment slope C_m_alpha /rad (< 0 stable)"),  \
      CONING_PARAM_REAL(CONING_SEC_PARAM, coning_missile_params, M_alpha,      \
                        "M_alpha", "N m", NAN, -INFINITY, INFINITY,            \
                        CONING_F_DERIVED_OK,                                   \
                        "pitching-moment derivative M_alpha, N m/rad"),        \
      CONING_PARAM_REAL(CONING_SEC_PARAM, coning_missile_params, C_Lalpha,     \
                        "C_Lalpha", "1", NAN, -INFINITY, INFINITY,             \
                        CONING_F_DERIVED_OK, "lift slope C_L_alpha /rad"),     \
      CONING_PARAM_REAL(CONING_SEC_PARAM, coning_missile_params, L_alpha,      \
                        "L_alpha", "N", NAN, -INFINITY, INFINITY,              \
                        CONING_F_DERIVED_OK,                                   \
                        "lift derivative L_theta, N/rad (Eq. 32)"),            \
      CONING_PARAM_REAL(CONING_SEC_PARAM, coning_missile_params, C_mq, "C_mq", \
                        "1", NAN, -INFINITY, INFINITY, CONING_F_DERIVED_OK,    \
                        "pitch damping C_m_q (< 0 damps)"),                    \
      CONING_PARAM_REAL(CONING_SEC_PARAM, coning_missile_params, M_q, "M_q",   \
                        "N m s", NAN, -INFINITY, INFINITY,                     \
                        CONING_F_DERIVED_OK, "pitch damping M_q, N m s/rad"),  \
      CONING_PARAM_REAL(CONING_SEC_PARAM, coning_missile_params, C_madot,      \
                        "C_madot", "1", NAN, -INFINITY, INFINITY,              \
                        CONING_F_DERIVED_OK,                                   \
                        "alpha-dot damping C_m_alpha-dot (< 0 damps)"),        \
      CONING_PARAM_REAL(CONING_SEC_PARAM, coning_missile_params, M_adot,       \
                        "M_adot", "N m s", NAN, -INFINITY, INFINITY,           \
                        CONING_F_DERIVED_OK,                                   \
                        "alpha-dot damping M_alpha-dot, N m s/rad"),           \
      CONING_PARAM_REAL(CONING_SEC_PARAM, coning_missile_params, C_npa,        \
                        "C_npa", "1", NAN, -INFINITY, INFINITY,                \
                        CONING_F_DERIVED_OK,                                   \
                        "Magnus moment C_n_p_alpha (> 0 undamps the + mode)"), \
      CONING_PARAM_REAL(CONING_SEC_PARAM, coning_missile_params, M_pa, "M_pa", \
                        "N m s", NAN, -INFINITY, INFINITY,                     \
                        CONING_F_DERIVED_OK,                                   \
                        "Magnus moment per (p alpha), N m s/rad^2")

extern const coning_model coning_model_missile_linear;
extern const coning_model coning_model_missile_roll;
extern const coning_model coning_model_missile_6dof; /* nonlinear check */

/* Conversions and derived quantities (both models' derive()): every
 * aerodynamic term given once, as a coefficient or as a derivative. */
int coning_missile_derive(coning_missile_params *p, coning_err *err);

/* Eq. (45) damping exponents and the exact roots at roll rate pr (rad/s),
 * other inputs as derived in p. Any output may be NULL. Returns
 * CONING_EINPUT if Omega^2 <= 0 (gyroscopically unstable) with outputs NAN. */
int coning_missile_exponents(const coning_missile_params *p, double pr,
                             double cnpa_s, double *lambda_p, double *lambda_m,
                             double s_re[2], double s_im[2]);

/* Closed-form epicycle xi(t) = sum K exp(s t) (Eq. 48): exact = 1 uses the
 * exact roots, exact = 0 the paper's exponents -lambda_+- + i psi-dot_+-. */
void coning_missile_epicycle(const coning_missile_params *p, int exact,
                             double t, double *beta, double *alpha);

/* The 8 x 8 row-major system matrix of missile_linear (dy/dt = A y). */
void coning_missile_matrix(const coning_missile_params *p, double *a);

/* Roll resonance, Eqs. (49)-(50), at lambda = p/p_crit: amplification
 * Theta/Theta_T and the phase lag phi in [0, pi] of the response behind the
 * body-fixed trim (Eq. 50's principal value is phi - pi above resonance). */
void coning_missile_resonance(double lambda, double zeta, double *ampl,
                              double *phi);

/* Quasi-steady roll acceleration at roll rate pr: roll drive and damping
 * plus the asymmetry torque L y Theta cos(phi) / I_x, rad/s^2. */
double coning_missile_roll_accel(const coning_missile_params *p, double pr);

/* Where the quasi-steady roll equation p-dot = roll_accel(p) carries p from
 * p0: its first zero in the direction of motion (Brent), rad/s. */
int coning_missile_roll_final(const coning_missile_params *p, double p0,
                              double *p_final, coning_err *err);

/* Is a final roll rate lambda_f = p/p_crit a lock-in for the drive rate
 * p_ss? Yes if Theta is within Eq. (49)'s half-power band (Theta >=
 * Theta_T/(2 sqrt(2) zeta)), or if p is held on the drive's side of
 * resonance, closer to p_crit than half-way to p_ss (a capture on the
 * shoulder of the resonance curve); a stall on the far side is not. */
int coning_missile_locked(const coning_missile_params *p, double lambda_f);

/* Roll-damping inputs (C_lp with q_inf or rho and d, or L_p), the steady
 * roll rate p_ss and the CG-offset coupling Ky of Eq. (49), checked and
 * derived into p (missile_roll, missile_6dof). */
int coning_missile_roll_inputs(coning_missile_params *p, coning_err *err);

#ifdef __cplusplus
}
#endif
#endif
