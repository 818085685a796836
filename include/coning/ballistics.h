/* coning/ballistics.h -- the linearised pitching and yawing motion of a
 * spinning projectile with drag (McCoy, Modern Exterior Ballistics ch. 10;
 * Murphy, BRL Report 1216), its stability factors, and spin from twist.
 *
 * Arc length s in calibres (ds = V dt/d), ( )' = d/ds, starred coefficients
 * X* = rho S d X/(2 m), k_a^-2 = m d^2/I_x, k_t^-2 = m d^2/I_y. The complex
 * yaw xi = (x-hat - v-hat).(right) + i (x-hat - v-hat).(down) in the
 * non-rolling trajectory frame (i turns in the sense of a right-hand spin).
 *
 *   xi'' + (H - iP) xi' - (M + iPT + E) xi = -PG + iG (C_D* + k_t^-2 C_Mq*)
 *
 *   P = (I_x/I_y) p d/V      M = k_t^-2 C_Ma*       G = g d cos(theta)/V^2
 *   H = C_La* - C_D* - k_t^-2 (C_Mq* + C_Mad*)      T = C_La* + k_a^-2 C_Mpa*
 *   E = C_La* (C_D* + k_t^-2 C_Mq*)   (second order; only with C_Mq alone)
 *
 * With C_Mq and C_Mad given as one sum (every ballistic table), E and the
 * i G(...) forcing are dropped: McCoy's form. Characteristic equation
 * sigma^2 + (H - iP) sigma - (M + iPT + E) = 0, sigma = lambda + i phi':
 * exact roots below; McCoy's first-order closed forms
 *   phi'_F,S = (P +- (P^2 - 4M)^1/2)/2
 *   lambda_F,S = -(H -+ P(2T - H)/(P^2 - 4M)^1/2)/2
 * S_g = P^2/(4M), S_d = 2T/H; stable iff H > 0 and 1/S_g < S_d (2 - S_d),
 * an exact boundary of the roots when E = 0 (with E: M -> M + E). The
 * closed forms err at second order in (H, T) in phi' and third order in
 * lambda (the roots map to -conj under (H, T) -> (-H, -T)); the leading
 * terms are coning_bal_mccoy_error(). Derivations: docs/projectile.md.
 *
 * Thread safety: reentrant -- every function reads only its arguments (the
 * const parameter structs may be shared by any number of threads) and writes
 * only the caller's outputs; no static state. */
#ifndef CONING_BALLISTICS_H
#define CONING_BALLISTICS_H

#include "coning/aero.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Rigid axisymmetric projectile. */
typedef struct {
  double m;        /* mass, kg */
  double d;        /* reference diameter, m */
  double S;        /* reference area, m^2 (pi d^2/4 unless stated) */
  double I_x, I_y; /* axial and transverse moments of inertia, kg m^2 */
} coning_bal_body;

/* A flight condition. */
typedef struct {
  double rho;   /* air density, kg/m^3 */
  double V;     /* speed (relative to the air), m/s */
  double p;     /* spin, rad/s (> 0 right-hand) */
  double g;     /* gravity, m/s^2 (0: no yaw of repose) */
  double theta; /* inclination of the velocity above the horizontal, rad */
} coning_bal_flight;

/* The groups of the linear theory, per calibre. */
typedef struct {
  double k;             /* rho S d/(2 m) */
  double kx2, ky2;      /* k_a^-2 = m d^2/I_x, k_t^-2 = m d^2/I_y */
  double CD_s, CLa_s;   /* C_D0*, C_La* */
  double CMq_s, CMad_s; /* C_Mq*, C_Mad* (split damping only; else 0) */
  double CMqad_s;       /* (C_Mq + C_Mad)* */
  double CMpa_s, Clp_s; /* C_Mpa*, C_lp* */
  double P, M, H, T, G, E;
  double F_re, F_im;  /* right-hand side of the equation (gravity forcing) */
  double pdV;         /* p d/V */
  double spin_decay;  /* p'/p = k_a^-2 C_lp*, per calibre */
  double speed_decay; /* V'/V = -C_D* (flat fire), per calibre */
} coning_bal_groups;

/* The groups for coefficients c[] (coning_aero_eval's order). E and the
 * C_Mq forcing are kept only when split_damping (C_Mq given alone). */
void coning_bal_groups_eval(const coning_bal_body *b,
                            const double c[CONING_AERO_NCOEF],
                            int split_damping, const coning_bal_flight *f,
                            coning_bal_groups *g);

/* Exact roots of the characteristic equation, fast arm (larger phi')
 * first: re = lambda, im = phi', per calibre. */
void coning_bal_roots(double P, double M, double H, double T, double E,
                      double re[2], double im[2]);
/* McCoy's closed forms (first order): phi'_F, phi'_S, lambda_F, lambda_S.
 * NAN where P^2 <= 4M (no real arm frequencies: S_g <= 1). */
void coning_bal_mccoy(double P, double M, double H, double T, double phi[2],
                      double lambda[2]);
/* Leading terms of exact - McCoy: d_phi = dphi'_F (= -dphi'_S),
 * d_lambda = dlambda_F (= -dlambda_S), with D = (P^2 - 4M)^1/2,
 * X = 2T - H:  d_phi = -H^2/(4D) + P^2 X^2/(4D^3),
 * d_lambda = P X H^2/(4D^3) - P^3 X^3/(4D^5). */
void coning_bal_mccoy_error(double P, double M, double H, double T,
                            double *d_phi, double *d_lambda);

double coning_bal_sg(double P, double M); /* P^2/(4M); inf for M = 0 */
double coning_bal_sd(double H, double T); /* 2T/H */
/* 1/S_g < S_d (2 - S_d) and H > 0. */
int coning_bal_stable(double Sg, double Sd, double H);
/* The S_g needed for dynamic stability: 1/(S_d (2 - S_d)), INFINITY
 * outside 0 < S_d < 2. */
double coning_bal_sg_required(double Sd);
/* Stability margin S_d (2 - S_d) - 1/S_g (> 0 with H > 0: stable). */
double coning_bal_margin(double Sg, double Sd);

/* Yaw of repose: the particular solution xi_R = -F/(M + iPT + E) of the
 * forced equation (right, down components, rad), and the classical
 * magnitude P G/M = 2 I_x p g cos(theta)/(rho S d V^3 C_Ma). */
void coning_bal_repose(const coning_bal_groups *g, double *right, double *down);
double coning_bal_repose_classical(const coning_bal_groups *g);

/* Epicycle constants: xi(s) = K_F e^{sigma_F s} + K_S e^{sigma_S s} + xi_R
 * through xi(0) = xi0, xi'(0) = dxi0 (complex as re/im pairs). */
typedef struct {
  double sF_re, sF_im, sS_re, sS_im; /* roots, per calibre */
  double KF_re, KF_im, KS_re, KS_im; /* rad */
  double R_re, R_im;                 /* xi_R, rad */
} coning_bal_epicycle;

int coning_bal_epicycle_init(const coning_bal_groups *g, double xi0_re,
                             double xi0_im, double dxi0_re, double dxi0_im,
                             coning_bal_epicycle *e, coning_err *err);
/* xi at arc length s (calibres). */
void coning_bal_epicycle_eval(const coning_bal_epicycle *e, double s,
                              double *re, double *im);

/* The equation as a first-order real system in s, state (Re xi, Im xi,
 * Re xi', Im xi'): y' = A y + f, A row-major 4 x 4 into a[16] (per
 * calibre); its eigenvalues are the two roots and their conjugates. */
void coning_bal_matrix(const coning_bal_groups *g, double a[16]);

/* ---- twist and spin ----------------------------------------------------- */
/* Muzzle spin from the rifling: one turn in n calibres of d_bore (n < 0:
 * left-hand) at muzzle speed V: p = 2 pi V/(n d_bore). */
double coning_twist_spin_cal(double V, double n_cal, double d_bore);
/* One turn in a length L (m; < 0 left-hand): p = 2 pi V/L. */
double coning_twist_spin_len(double V, double L);
/* Spin decay per second: p-dot/p = rho S d^2 V C_lp/(2 I_x). */
double coning_spin_decay_rate(const coning_bal_body *b, double rho, double V,
                              double C_lp);

#ifdef __cplusplus
}
#endif
#endif
