/* coning/aec_sim.h -- AE-C coning rate versus cone angle by simulation
 * (seed 000 Fig. 7): the library the analyses cone_sweep and cr_map share
 * (src/analysis/aec/aec_sim.c).
 *
 * Thread safety: reentrant; the rate scans run their cases on their own
 * threads (nthreads) with one integrator per thread. */
#ifndef CONING_AEC_SIM_H
#define CONING_AEC_SIM_H

#include <stddef.h>
#include "coning/aec.h"
#include "coning/err.h"
#include "coning/integrate.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The Fig. 7 curve: integrate Eqs. (11a)-(11c) (model aec_bearing) from an
 * initial cone angle, discard `settle` whole nutation cycles (the interface
 * transient of the start), and fit ln(cycle-mean cone) over the next `fit`
 * cycles (coning/rate.h): the local growth (> 0) or decay (< 0) rate at the
 * cycle-mean cone angle of the window. theta_T and theta_E are the initial
 * cone angles where that rate changes sign (upward, downward), refined by a
 * bracketed root (Illinois regula falsi in ln theta). Cases run in
 * parallel on coning_sweep_map; docs/aec-cone-sweep.md. */
typedef struct {
  int settle_cycles;       /* whole cycles discarded first (default 3) */
  int fit_cycles;          /* cycles in the fit window (default 6) */
  coning_integ_opts integ; /* method, tolerances, dt_out (t0, t_end set) */
  double rtol_theta;       /* relative tolerance of theta_T, theta_E (1e-4) */
  int rotor_cone;          /* coning_aec_sim_fit targets: 0 platform cone
                              angles (default), 1 rotor cone angles */
} coning_aec_sim_opts;
void coning_aec_sim_opts_default(coning_aec_sim_opts *o);

/* One local rate measurement. */
typedef struct {
  double rate;           /* 1/s, > 0 grows */
  double cone_mid;       /* cycle-mean platform cone angle of the window, rad */
  double cone_mid_rotor; /* the same for the rotor axis (Eq. 16's theta), rad */
  double period;         /* mean nutation (coning) period, s */
} coning_aec_sim_point;

/* The local coning rate starting from cone angle theta0 (rad) with p's
 * other initial conditions. p is read only (a private copy carries
 * theta0). On failure pt is all NAN. */
int coning_aec_sim_rate(const coning_aec_params *p, double theta0,
                        const coning_aec_sim_opts *o, coning_aec_sim_point *pt,
                        coning_err *err);

/* Rates at n initial cone angles, in parallel (nthreads, 0: all); case
 * errors in status[i] (CONING_OK or a code; pt[i] NAN), never fatal. */
int coning_aec_sim_curve(const coning_aec_params *p, const double *theta0,
                         size_t n, const coning_aec_sim_opts *o, int nthreads,
                         coning_aec_sim_point *pt, int *status,
                         coning_err *err);

typedef struct {
  /* the sign changes as cycle-mean platform cone angles at the root (the
   * model's `cone` output), rad, NAN if absent */
  double theta_T; /* threshold: rate - to + with cone angle */
  double theta_E; /* equilibrium: rate + to - */
  double theta_T_rotor, theta_E_rotor; /* the same as rotor cone angles */
  double theta0_T, theta0_E; /* the initial cone angles of those runs */
  double rate_max;           /* largest rate on the scan, 1/s */
  double theta_max;          /* where, rad */
  unsigned long nsim;        /* rate evaluations (simulations) used */
  size_t nskipped;           /* scan points without a measurable coning cycle */
} coning_aec_sim_result;

/* Scan ngrid log-spaced initial cone angles in [theta_lo, theta_hi] (in
 * parallel), then refine the first upward and the last downward sign change.
 * theta0 and pt (ngrid each, may be NULL) receive the scan; points with
 * no measurable coning cycle are NAN (r->nskipped). */
int coning_aec_sim_thresholds(const coning_aec_params *p, double theta_lo,
                              double theta_hi, size_t ngrid,
                              const coning_aec_sim_opts *o, int nthreads,
                              coning_aec_sim_result *r, double *theta0,
                              coning_aec_sim_point *pt, coning_err *err);

/* The sign change of the rate nearest the initial cone angle theta_guess
 * (kind 0: theta_T, rate rising; 1: theta_E, rate falling), bracketed by
 * stepping out by factors of 1.3, then refined: *theta0 the initial angle,
 * *at the measurement there (theta0 NAN, CONING_OK: none within a factor
 * of 30). at may be NULL. */
int coning_aec_sim_root(const coning_aec_params *p, int kind,
                        double theta_guess, const coning_aec_sim_opts *o,
                        double *theta0, coning_aec_sim_point *at,
                        unsigned long *nsim, coning_err *err);

/* Copy of p with the interface dissipation c (N m s/rad) and rho-bar set
 * (rho_bar is |rho-bar|; it is given the sign of sigma0, Eq. 6), derived.
 * Like every model's parameters it owns no memory: nothing to release. */
int coning_aec_sim_with_cr(const coning_aec_params *p, double c, double rho_bar,
                           coning_aec_params *out, coning_err *err);

/* Root search (Newton on ln c, ln rho-bar with a parallel finite-difference
 * Jacobian) for the c and rho-bar whose simulated theta_T and theta_E are
 * the targets (rad), starting from (c0, rho_bar0), e.g. the theory's fit.
 * r receives the thresholds at the solution. */
int coning_aec_sim_fit(const coning_aec_params *p, double theta_T,
                       double theta_E, double c0, double rho_bar0,
                       const coning_aec_sim_opts *o, int nthreads, double *c,
                       double *rho_bar, coning_aec_sim_result *r,
                       coning_err *err);

#ifdef __cplusplus
}
#endif
#endif
