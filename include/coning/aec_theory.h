/* coning/aec_theory.h -- the approximate (averaged, axisymmetric) theory of
 * the AE-C rotor-platform interface instability, seed 000 Eqs. (13)-(21),
 * and the c-rho design maps of Figs. 8-10.
 *
 * Axisymmetric averages adopted (the theory is written for I11 = I22; AE-C's
 * Table 1 inertias differ by 1.5 %):
 *   lambda = |lambda1 + lambda2|/2,  r = (r1 + r2)/2,  s = (s1 + s2)/2,
 *   I-tilde_t = (I-tilde_11 + I-tilde_22)/2,  H = |C sigma0|.
 * sigma0 < 0 is handled by complex conjugation of Eq. (13): it is the
 * sigma0 > 0 problem with rho-bar replaced by sgn(sigma0) rho-bar (= D rho /
 * d_m) and the same |lambda|.
 *
 * Everything is parameterised by the interface deflection amplitude phi of
 * circular coning (for which the cycle average of M-tilde is exact):
 *   M-tilde(phi) = M(phi) / (I-tilde_t phi)                    (Eq. 13)
 *   Q(jm)/j = m^3 + d2 m^2 + d1 m + d0,  d2 = -lambda (1-s)/(r-s),
 *            d1 = -M-tilde/(r-s),  d0 = lambda M-tilde/(r-s)     (Eq. 15/17b)
 *   roots m2 < 0 < m1 < lambda < m3,
 *   cone angle theta = M(phi) / (H m1)     (Eq. 16, m1 in place of lambda)
 * so theta(phi) is explicit; theta -> phi is a 1-D root. The derivation is in
 * docs/aec-theory.md. Functions that root-find or solve polynomials
 * allocate transient GSL workspaces (none is meant for an ODE right-hand
 * side); all are thread-safe (state in arguments only, no statics).
 *
 * Thread safety: reentrant (see below). */
#ifndef CONING_AEC_THEORY_H
#define CONING_AEC_THEORY_H

#include <stddef.h>
#include "coning/aec.h"
#include "coning/analysis.h"
#include "coning/err.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Which frequency multiplies H theta in Eq. (16). */
enum {
  CONING_AEC_EQ16_M1 = 0,   /* Eq. (16) with the branch root m (m1* at the
                               threshold, as the paper says) */
  CONING_AEC_EQ16_LAMBDA,   /* Eq. (16) with lambda, as printed */
  CONING_AEC_EQ16_PLATFORM, /* mode shape: platform axis x3 about H (the
                               aec_bearing output "cone") */
  CONING_AEC_EQ16_ROTOR     /* mode shape: rotor axis x3' about H */
};

/* The theory's view of one spacecraft + interface. Plain values: copy it,
 * change c_til / rho_bar / M_scale (map points) without re-deriving. */
typedef struct {
  const coning_aec_params *p; /* borrowed, for M(phi) (coning_aec_moment) */
  const coning_aec_ws *w;     /* borrowed: the model workspace of p (its
                                 table spline; NULL for closed forms) */
  double lambda;              /* |lambda1 + lambda2|/2, rad/s */
  double r, s;                /* (r1 + r2)/2, (s1 + s2)/2 */
  double It;                  /* I-tilde_t, kg m^2 */
  double H;                   /* |C sigma0|, N m s */
  double c_til;               /* c / I-tilde_t, 1/s */
  double rho_bar;             /* sgn(sigma0) rho-bar (Eq. 6) */
  double kappa;               /* (d_m + D cos a)/(D sin a), Eq. 20 (NAN: n/a) */
  double M_scale;             /* M(phi) multiplier (softer 0.5, stiffer 2) */
  int motor;                  /* 1: perfect motor control torque, Eq. (20) */
  int eq16;                   /* CONING_AEC_EQ16_* */
  double delta_r;             /* rigid + ring damper coning rate, 1/s (< 0) */
  double freq_r;              /* its frequency, rad/s */
} coning_aec_theory;

/* Static quantities at one deflection amplitude (independent of c, rho). */
typedef struct {
  double phi; /* interface deflection amplitude, rad */
  double M;   /* M(phi) * M_scale, N m */
  double Mt;  /* M-tilde, 1/s^2 */
  double d2, d1, d0;
  double m[3];     /* roots of Eq. (17b), ascending: m2, m1, m3 (rad/s) */
  double Qp1, Qp2; /* Q'(j m1) < 0, Q'(j m2) > 0 */
  double theta;    /* cone angle of the m1 branch by Eq. (16), rad */
  double theta2;   /* cone angle of the m2 branch (|m2| in Eq. 16), rad */
  double theta_pf; /* m1 mode shape: platform-axis cone angle about H, rad */
  double theta_rt; /* m1 mode shape: rotor-axis cone angle about H, rad */
} coning_aec_theory_state;

/* Rates at one state for the theory's c, rho (Eqs. 18-21). */
typedef struct {
  double g;       /* rho-bar M-tilde - tau_M1 (tau_M1 = 0 without motor) */
  double tau_m;   /* tau_M1 of Eq. (20), 1/s^2 */
  double crit1;   /* c~ m1 + tau_M1 - rho-bar M~: > 0 stable (19)/(21) */
  double delta;   /* Re p1, Eq. (18), 1/s (> 0 grows) */
  double freq;    /* m1 + Im p1, flexible precession frequency, rad/s */
  double delta_s; /* delta + delta_r */
  double crit2;   /* c~ m2 + tau_M1 - rho-bar M~: < 0 stable (m2 branch) */
  double delta2;  /* Re p2, 1/s */
  double freq2;   /* m2 + Im p2, rad/s */
} coning_aec_theory_rates;

/* Fill th from derived AE-C parameters and their model workspace w (both
 * must outlive th; w may be NULL unless stiffness is table): averages,
 * c~, rho-bar, kappa, delta_r (coning_aec_rigid_eig, or 0 if the damper is
 * off). Checks lambda != 0, r > s, 0 < r < 1. */
int coning_aec_theory_init(coning_aec_theory *th, const coning_aec_params *p,
                           const coning_aec_ws *w, coning_err *err);
/* Set the interface dissipation of a map point: c in N m s/rad, rho-bar
 * (sign convention of sigma0 > 0). */
void coning_aec_theory_set_cr(coning_aec_theory *th, double c, double rho_bar);

/* d0, d1, d2 of Eq. (15) for M-tilde (d[0]=d0, d[1]=d1, d[2]=d2). */
void coning_aec_theory_d(const coning_aec_theory *th, double Mt, double d[3]);
/* Roots of Eq. (17b) with gsl_poly_complex_solve, real parts ascending,
 * and the largest |imag| (0 for M-tilde > 0: three real roots). */
int coning_aec_theory_q_roots(const coning_aec_theory *th, double Mt,
                              double m[3], double *max_imag, coning_err *err);

/* State at deflection amplitude phi > 0 (closed-form cubic). */
int coning_aec_theory_state_phi(const coning_aec_theory *th, double phi,
                                coning_aec_theory_state *st, coning_err *err);
/* State at cone angle theta > 0 of the m1 (branch 1) or m2 (branch 2)
 * mode: inverts Eq. (16) by a bracketed root in log phi. */
int coning_aec_theory_state_theta(const coning_aec_theory *th, int branch,
                                  double theta, coning_aec_theory_state *st,
                                  coning_err *err);
/* Eqs. (18)-(21) at a state; never fails. */
void coning_aec_theory_rates_at(const coning_aec_theory *th,
                                const coning_aec_theory_state *st,
                                coning_aec_theory_rates *rt);

/* Exact roots p of the linearised Eq. (13) system at fixed M-tilde (and
 * motor tau_M1): the complex cubic
 *   F(p) = Q(p) - (p - j lambda)(c~ p - j g)/(r - s) = 0,  g = rho M~ - tau,
 * from the real sextic F(p) conj(F(conj p)) (gsl_poly_complex_solve), each
 * root polished by Newton on F. Sorted by imaginary part: the m2-, m1- and
 * m3-like modes. */
int coning_aec_theory_exact(const coning_aec_theory *th, double Mt,
                            double tau_m, double re[3], double im[3],
                            coning_err *err);

/* Frozen-stiffness check of the additive delta_s = delta + delta_r: the
 * coning eigenvalue of the full linear aec_bearing system (both
 * inertias, ring damper, motor loop as in p) with the interface frozen at
 * M(phi)/phi = M-tilde I-tilde_t and the given c, rho-bar; the eigenvalue
 * whose frequency is nearest freq_guess (rad/s). Copies p (allocates). */
int coning_aec_theory_frozen(const coning_aec_params *p, double c,
                             double rho_bar, double Mt, double freq_guess,
                             double *delta, double *freq, coning_err *err);

/* Marginal stability, Eqs. (17a)/(17b) (or (21) with motor): the state
 * where crit (branch 1: crit1, branch 2: crit2) vanishes. Branch 1 gives the
 * threshold (m1*, M-tilde*, theta_T = st->theta); returns CONING_ENUMERIC
 * with a message if there is none in phi_lo..phi_hi (e.g. rho = 0). */
int coning_aec_theory_marginal(const coning_aec_theory *th, int branch,
                               double phi_lo, double phi_hi,
                               coning_aec_theory_state *st, coning_err *err);

/* Search ranges (cone angle, rad) and grid density for the theta scans. */
typedef struct {
  double theta_min, theta_max; /* default 1e-4 deg .. 20 deg */
  int ngrid;                   /* log-spaced scan points, default 240 */
  double rtol;                 /* relative tolerance on angles, def 1e-10 */
} coning_aec_theory_search;
void coning_aec_theory_search_default(coning_aec_theory_search *s);

/* Everything the analysis reports for one (c, rho). NAN where absent. */
typedef struct {
  double theta_T, m1_star, Mt_star, phi_star, M_star; /* Eq. 17 threshold */
  double theta_1;      /* lowest cone angle with delta_s = 0 (growth onset) */
  double theta_E;      /* equilibrium: downward zero of delta_s, Eq. 18+dr */
  double delta_max;    /* max over theta of delta (Eq. 18), 1/s */
  double theta_max;    /* where it occurs, rad */
  double tau_suppress; /* 1/delta_max: rigid time constant that suppresses
                          the interface instability, s (INF if never) */
  int stable;          /* delta_s < 0 at every cone angle in range */
  double theta_T2;     /* motor: second marginal angle (m2 branch) or NAN */
  double phi_T2;       /* its deflection, rad */
  /* the same states as mode-shape cone angles (theta_pf: platform axis,
   * the aec_bearing "cone" output; theta_rt: rotor axis), rad */
  double theta_T_pf, theta_T_rt, theta_E_pf, theta_E_rt;
} coning_aec_theory_result;

/* Thresholds, equilibrium and the rest for th's c, rho. */
int coning_aec_theory_solve(const coning_aec_theory *th,
                            const coning_aec_theory_search *s,
                            coning_aec_theory_result *res, coning_err *err);

/* One-shot for callers holding only the model parameters (sweeps, 3b's
 * cone_sweep comparisons): init + solve with default search. */
int coning_aec_theory_thresholds(const coning_aec_params *p,
                                 coning_aec_theory_result *res,
                                 coning_err *err);

/* Root search for (c, rho-bar) giving theta_T and theta_E by the theory:
 * theta_T fixes c/rho-bar = I-tilde M-tilde* / m1* (a line through the
 * origin), then a bracketed 1-D root along it for theta_E. */
int coning_aec_theory_fit(const coning_aec_theory *th,
                          const coning_aec_theory_search *s, double theta_T,
                          double theta_E, double *c, double *rho_bar,
                          coning_err *err);

/* Ring-damper sizing: the rigid coning rate delta_r needed to suppress the
 * instability (-delta_max of res) and damper values achieving it:
 * beta_scale multiplies beta and gamma together (same fluid time constant,
 * bigger damper); gamma_fixed_beta is the gamma at Table-1 beta that gives
 * it (NAN if unreachable at that beta); delta_r_best the most negative rate
 * reachable at that beta (optimally tuned gamma). */
typedef struct {
  double tau_needed;           /* s */
  double beta_scale;           /* dimensionless */
  double beta, gamma;          /* scaled damper, kg m^2, N m s/rad */
  double gamma_fixed_beta;     /* N m s/rad */
  double gamma_best, tau_best; /* optimum gamma at Table-1 beta and its tau */
} coning_aec_damper_sizing;
int coning_aec_theory_damper(const coning_aec_params *p, double delta_max,
                             coning_aec_damper_sizing *d, coning_err *err);

/* ---- c-rho maps (Figs. 8-10) ------------------------------------------- */
enum { CONING_AEC_MAP_MAX_THETA = 16, CONING_AEC_MAP_MAX_VERIFY = 32 };

typedef struct {
  double c_min, c_max;     /* N m s/rad */
  double rho_min, rho_max; /* on the rho axis (rho-bar or rho) */
  int nc, nrho;            /* map resolution */
  int log_axes;            /* 1: log-spaced c and rho */
  int rho_axis;            /* 0: rho-bar, 1: rho = rho-bar d_m/D */
  double theta_T[CONING_AEC_MAP_MAX_THETA]; /* constant-theta_T family, rad */
  size_t ntheta_T;
  double theta_E;    /* the theta_E curve, rad (0.75 deg) */
  double M_scale[3]; /* interfaces: nominal 1, softer .5, stiffer 2 */
  size_t ninterfaces;
  int ncurve; /* points per boundary / theta_E curve */
  /* points to verify by simulation (3b's sweep engine): (c, rho-axis) */
  double verify_c[CONING_AEC_MAP_MAX_VERIFY];
  double verify_rho[CONING_AEC_MAP_MAX_VERIFY];
  size_t nverify_c, nverify_rho; /* zipped pairs: min of the two counts */
  coning_aec_theory_search search;
} coning_aec_cr_map_settings;

/* One map cell. */
typedef struct {
  double c, rho_bar;
  double theta_T, theta_1, theta_E, delta_max, tau_suppress;
  int stable;
} coning_aec_cr_cell;

/* Precomputed c,rho-independent scan (the phi grid): allocate once per
 * interface, reuse for every cell. */
typedef struct coning_aec_cr_ws coning_aec_cr_ws;
coning_aec_cr_ws *coning_aec_cr_ws_alloc(const coning_aec_theory *th,
                                         const coning_aec_theory_search *s,
                                         coning_err *err);
void coning_aec_cr_ws_free(coning_aec_cr_ws *w);
/* One cell from the workspace (fast path of coning_aec_theory_solve). */
int coning_aec_cr_cell_eval(const coning_aec_cr_ws *w, double c, double rho_bar,
                            coning_aec_cr_cell *cell, coning_err *err);
/* The whole grid, cells[i * nrho + j] for c index i, rho index j. */
int coning_aec_cr_map_grid(const coning_aec_cr_ws *w,
                           const coning_aec_cr_map_settings *ms,
                           double rho_factor, coning_aec_cr_cell *cells,
                           coning_err *err);

/* rho-bar per unit of the rho axis: 1 (rho-bar axis) or D/d_m (rho axis;
 * EINPUT if D or d_m missing). */
int coning_aec_cr_rho_factor(const coning_aec_params *p,
                             const coning_aec_cr_map_settings *ms,
                             double *factor, coning_err *err);

/* Curves: the stability boundary c_b(rho-bar) (max delta_s = 0) and the
 * theta_E curve c_E(rho-bar), each at one rho-bar (NAN if none in range). */
int coning_aec_cr_boundary_c(const coning_aec_cr_ws *w, double rho_bar,
                             double c_max, double *c, coning_err *err);
int coning_aec_cr_theta_E_c(const coning_aec_cr_ws *w, double rho_bar,
                            double theta_E, double c_max, double *c,
                            coning_err *err);
/* Slope of the constant-theta_T line c = K rho-bar (K in N m s/rad). */
int coning_aec_cr_theta_T_slope(const coning_aec_theory *th, double theta_T,
                                double *K, coning_err *err);

/* Full model parameters for simulating one map point (3b): a copy of base
 * with c, rho-bar (rho_bar_in, sign of sigma0 applied; rho = 0) and the
 * stiffness scaled by M_scale (every coefficient of the M(phi) form),
 * derived (plain parameters: nothing to release). */
int coning_aec_cr_point_params(const coning_aec_params *base, double c,
                               double rho_bar, double M_scale,
                               coning_aec_params *out, coning_err *err);

/* Defaults for a map deck (the paper's Figs. 8-10 ranges). */
void coning_aec_cr_map_settings_default(coning_aec_cr_map_settings *ms);

extern const coning_analysis coning_analysis_interface_theory;
extern const coning_analysis coning_analysis_cr_map;

#ifdef __cplusplus
}
#endif
#endif
