/* coning/flex.h -- the full hybrid-coordinate model of a dual-spin vehicle
 * with flexible appendages on the despun platform (seed 002, Gale & Likins,
 * Eqs. 6-14), and the helpers its analyses (`stability`, `flex_response`)
 * share.
 *
 * Coordinates (002 Eq. 1, with q = Phi eta truncated):
 *   x = [phi, theta1, theta2, theta3, xi, eta_1 ... eta_N]
 * phi rotor angle relative to B, theta the 1-2-3 inertial attitude of the
 * platform B, xi the nutation-damper displacement along b1 (absent when the
 * damper mass is zero), eta the modal coordinates of every appendage in
 * order. The second-order system (002 Eq. 2)
 *   A x'' + (D + G) x' + K x = L + (control torque on the rotor row)
 * is assembled from the derived parameters into the model's workspace
 * (coning_flex_sys): A, D, K symmetric, G skew (rotor gyroscopic). The control
 * law (proportional Eq. 10, or the third-order shaping network Eqs. 11-13
 * realised as three extra states) closes the loop through the rotor row, which
 * makes the closed-loop stiffness and damping non-symmetric, as feedback must.
 *
 * First-order state of the model (simulation):
 *   y = [x (nq), x' (nq), z (nc = 0 or 3 controller states),
 *        held theta3 (and theta3' for the proportional law) when sampled,
 *        jet flag (1 while a jet pulse is on)]
 * The held values and the jet flag have zero derivative; the model's
 * next_event/apply_event hooks update them at sampling instants (Eq. 14)
 * and pulse edges, so the right-hand side is smooth between events. The
 * linear stability problem uses the first nlin = 2 nq + nc states with
 * continuous sensing (as the paper does: "continuous sampling is assumed
 * for linearization").
 *
 * Sign of the control law: Eq. (10) applies tau = K_T theta3 + C_T theta3'
 * to the rotor (so -tau to B), which is stabilising. Eqs. (12)-(13) as
 * printed (eps = theta_c - theta3, tau/eps = +K_c ...) give the opposite
 * sign and an unstable real root; the consistent reading eps = theta3 -
 * theta_c is the default (`eps_sign: consistent`), the printed one is
 * selectable (`eps_sign: printed`). docs/flexible.md has the evidence.
 *
 * Thread safety: the derived parameters and matrices are read-only after
 * derive(); the right-hand side's scratch is per workspace (one per thread). */
#ifndef CONING_FLEX_H
#define CONING_FLEX_H

#include <stddef.h>
#include "coning/appendage.h"
#include "coning/err.h"
#include "coning/model.h"

#ifdef __cplusplus
extern "C" {
#endif

enum {
  CONING_FLEX_MAX_APP = 8, /* appendages (the paper's program: four) */
  CONING_FLEX_PATH = 256,  /* bytes of an appendage source name */
  CONING_FLEX_NOUT_ETA = 6 /* modal coordinates written as outputs */
};

/* control laws (parameter `control`) */
enum { CONING_FLEX_THIRD = 0, CONING_FLEX_PROP = 1, CONING_FLEX_NOCTRL = 2 };

typedef struct {
  /* ---- vehicle (002 Table 1) ---- */
  double Mtot;          /* total vehicle mass (script M), kg */
  double I11, I22, I33; /* total inertia about the mass centre, kg m^2 */
  double I12, I13, I23; /* products of inertia (I_ij), kg m^2 */
  double theta_ps;      /* platform principal-axis tilt about b2, rad */
  /* ---- rotor ---- */
  double Gr;              /* rotor axial moment of inertia (script G) */
  double Omega;           /* nominal rotor rate relative to B, rad/s */
  double unbalance;       /* rotating product of inertia, kg m^2 */
  double unbalance_phase; /* its angle at t = 0, rad */
  /* ---- nutation damper (Eq. 9) ---- */
  double m_d;             /* damper mass m, kg (0: no damper) */
  double omega_d, zeta_d; /* (k/m)^1/2, rad/s; dashpot ratio d/(2 m w) */
  double b_d;             /* distance b from the mass centre, m */
  /* ---- appendages (Eq. 7) ---- */
  char app_src[CONING_FLEX_MAX_APP][CONING_FLEX_PATH]; /* "builtin:baseline",
                                a modal-data file, "none" or "" */
  double R[3];         /* O (mass centre) to Q, B basis, m */
  size_t R_n;          /* count of R given in the deck */
  double sigma_set[3]; /* overrides of sigma_1..3 of appendage 1 */
  double delta_set;    /* override of every delta_k (NAN: data) */
  int cm_coupling;     /* add -P^T P eta''/Mtot (not in Eq. 7) */
  int rigid_app;       /* appendages rigid: no modal coordinates (their
                          inertia is part of I); sigma/delta ignored */
  /* ---- control (Eqs. 10-14) ---- */
  int control;             /* CONING_FLEX_* */
  int eps_sign;            /* 0 consistent (eps = theta3 - theta_c),
                              1 printed (eps = theta_c - theta3) */
  double K_T, C_T;         /* proportional gains, N m/rad, N m s/rad */
  double K_c;              /* shaping-network gain, N m/rad */
  double omega_p, delta_p; /* lag (denominator) frequency, rad/s; ratio */
  double omega_z, delta_z; /* lead (numerator) frequency, rad/s; ratio */
  double theta_c;          /* commanded theta3, rad */
  int sampled;             /* sampled-data hold, Eq. (14) */
  double dt_sample;        /* sampling interval, s (NAN: rotor period) */
  /* ---- forcing ---- */
  double T_ext[3]; /* constant external torque, N m */
  double F_ext[3]; /* constant external force, N */
  size_t T_n, F_n;
  double jet_force; /* thrust of one jet, N */
  double jet_arm;   /* moment arm, m */
  int jet_axis;     /* 0: torque about b1, 1: about b2 */
  int jet_couple;   /* 1: a pair (pure couple); 0: one jet */
  double jet_width, jet_interval, jet_start; /* s */
  int jet_count;
  /* ---- initial conditions ---- */
  double th0[3], w0[3]; /* theta, theta' at t = 0 (rad, rad/s) */
  double xi0, phidot0;  /* damper offset (m), rotor-rate error (rad/s) */

  /* ==== derived by derive(); never read from a deck ==== */
  double k_d, d_d;  /* damper spring N/m and dashpot N s/m */
  double Itot[9];   /* total inertia incl. theta_ps, kg m^2 */
  double nu_rigid;  /* rigid coning frequency Gr Omega/I_t, rad/s */
  double Jz_despun; /* I33 - Gr, kg m^2 */
  double b_ctl[3];  /* tau = b . z (third-order law) */
  double nq_d, nstate_d, nmodes_d, dt_hold; /* for the summary */
  /* the appendages loaded from app_src: immutable data of the case's store
   * (shared by every copy of the parameters); napp_src of them, of which
   * napp take part (0 with rigid_appendages) */
  const coning_appendage *app[CONING_FLEX_MAX_APP];
  size_t napp_src, napp;
  size_t app_off[CONING_FLEX_MAX_APP]; /* index of each one's first eta */
  size_t nmodes;                       /* total N */
  size_t nq;                           /* second-order coordinates */
  size_t nc;                           /* controller states (0 or 3) */
  size_t nh;                           /* held samples (0, 1 or 2) */
  size_t nlin;                         /* 2 nq + nc */
  size_t nsim;                         /* nlin + nh + 1 (jet flag) */
  int i_xi;                            /* index of xi in x, -1 if no damper */
  size_t i_eta;                        /* index of eta_1 in x */
  size_t i_z, i_hold, i_jet;           /* state indices */
} coning_flex_params;

/* The system of Eq. (2) assembled for derived parameters: the model's
 * workspace (ws_alloc builds one, in O(nq^3); the analyses use it for
 * their eigen-problems). Read-only once built, but for the right-hand
 * side's scratch L and acc: one per thread. Row-major. */
typedef struct {
  size_t nq, N, nsim, nlin;
  double *A, *Ainv, *D, *G, *K; /* nq x nq (passive parts) */
  double *C;                    /* 3 x N: R~ P + H of each appendage (Eq. 6) */
  double *P;                    /* 3 x N: modal momentum coefficients */
  double *S;                    /* nsim x nsim: simulation system matrix */
  double *Slin;                 /* nlin x nlin: continuous linear system */
  double *aff;                  /* nsim: constant affine term (theta_c) */
  /* S by rows without its zeros (CSR: row i is S_val[S_row[i] ..
   * S_row[i+1]) at columns S_col[..]), for the right-hand side: S is
   * mostly zeros (the example decks: 68 of 400 entries) */
  size_t *S_row, *S_col;
  double *S_val;
  double *L;   /* nq scratch: generalised forces (rhs) */
  double *acc; /* nq scratch: accelerations (output) */
} coning_flex_sys;

extern const coning_model coning_model_flexible_dualspin;

/* The steady motion for linear_stability (the model's steady hook;
 * src/models/flex/flexible_dualspin_steady.c); ws is the model's
 * workspace (the assembled system). */
int coning_flex_steady(const void *p, void *ws, coning_steady *s,
                       coning_err *err);

/* Assemble the system of derived p (NULL with err on failure; the mass
 * matrix A was checked positive definite by derive()). */
coning_flex_sys *coning_flex_sys_alloc(const coning_flex_params *p,
                                       coning_err *err);
void coning_flex_sys_free(coning_flex_sys *s); /* accepts NULL */

/* derive(): load the appendages named by app_src (ctx: units, store),
 * check, derive. */
int coning_flex_derive(coning_flex_params *p, const coning_derive_ctx *ctx,
                       coning_err *err);
/* Derive again after changing parameters, keeping the loaded appendages
 * (for parameter studies on a copy q = *p: change fields, rederive). */
int coning_flex_rederive(coning_flex_params *p, coning_err *err);

/* Fixed-base frequency and damping ratio of mode k of appendage a, with
 * the sigma1..3 and delta overrides applied. */
double coning_flex_sigma(const coning_flex_params *p, size_t a, size_t k);
double coning_flex_delta(const coning_flex_params *p, size_t a, size_t k);

/* Name of second-order coordinate i ("phi", "theta1", "xi", "eta3"). */
const char *coning_flex_coord_name(const coning_flex_params *p, size_t i,
                                   char *buf, size_t len);

/* Generalised forces L(t, y) of Eq. (2) (external torque, jets, rotor
 * unbalance, force terms of Eqs. 6, 7, 9) into L[nq]. */
void coning_flex_forces(const coning_flex_params *p, const coning_flex_sys *s,
                        double t, const double y[], double L[]);
/* Accelerations x'' at (t, y) into acc[nq] (no allocation). */
void coning_flex_accel(const coning_flex_params *p, const coning_flex_sys *s,
                       double t, const double y[], double acc[]);
/* Control torque tau on the rotor at state y (N m). */
double coning_flex_tau(const coning_flex_params *p, const double y[]);
/* Antenna pointing error gamma = theta3 + beta3 of the pointing sub-body of
 * appendage 1 (rad). */
double coning_flex_gamma(const coning_flex_params *p, const double y[]);
/* Loads at the root Q of appendage a on the appendage (force N, moment
 * about Q N m), from the accelerations acc[nq] and state y. */
void coning_flex_base_loads(const coning_flex_params *p,
                            const coning_flex_sys *s, size_t a,
                            const double y[], const double acc[], double F[3],
                            double M[3]);

/* Periodic response of the continuous linear system to the rotor unbalance
 * of p (src/analysis/flex/flex_response.c): y(t) = Re(Y e^{i Omega t}) with
 * Y = yre + i yim (nlin values each), from (i Omega E - Slin) Y = B T^. */
int coning_flex_unbalance_response(const coning_flex_params *p,
                                   const coning_flex_sys *s, double *yre,
                                   double *yim, coning_err *err);

/* ---- eigen-analysis (src/analysis/flex/stability.c) ---- */
enum {
  CONING_FLEX_MODE_ZERO = 0, /* zero root (cyclic / momentum direction) */
  CONING_FLEX_MODE_NUTATION, /* theta1, theta2 (coning) */
  CONING_FLEX_MODE_DAMPER,   /* xi */
  CONING_FLEX_MODE_CONTROL,  /* theta3 / rotor / controller */
  CONING_FLEX_MODE_APPENDAGE /* an eta: label from the appendage data */
};

typedef struct {
  double re, im;  /* eigenvalue, 1/s (im >= 0: one of each pair) */
  double freq;    /* |im|, rad/s */
  double zeta;    /* -re/|lambda| */
  double tau;     /* time constant -1/re, s (INFINITY for re >= 0) */
  int kind;       /* CONING_FLEX_MODE_* */
  int coord;      /* dominant coordinate (index into x) */
  double share;   /* its share of the eigenvector's kinetic energy */
  char label[48]; /* "nutation", "damper", "bend_1 (app 1)", ... */
} coning_flex_mode;

/* Eigenvalues and labelled modes of the continuous linear system (one
 * entry per real root or conjugate pair, sorted by frequency then real
 * part). modes must hold nlin entries; *nmodes, *nzero receive counts;
 * *max_re the largest real part over non-zero modes. */
int coning_flex_modes(const coning_flex_params *p, const coning_flex_sys *s,
                      coning_flex_mode *modes, size_t *nmodes, size_t *nzero,
                      double *max_re, coning_err *err);

/* Stability with the sampled-data hold of Eq. (14): the monodromy matrix
 * over one sampling interval dt (state transition e^{S dt} of the held
 * system, then the hold reset theta_p = theta3(t_n)). Its eigenvalues mu
 * other than the zero-root directions (mu = 1 along phi, theta1, theta2)
 * must lie inside the unit circle; *max_re_eq = max ln|mu|/dt is the
 * equivalent continuous rate (1/s), *nunit the excluded mu = 1 roots. p
 * must have been derived with sampled = 1 and a control law. */
int coning_flex_sampled_stability(const coning_flex_params *p,
                                  const coning_flex_sys *s, double dt,
                                  double *max_re_eq, size_t *nunit,
                                  coning_err *err);

#ifdef __cplusplus
}
#endif
#endif
