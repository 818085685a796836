/* flexible_dualspin.c: dual-spin vehicle with flexible appendages on the despun
 * platform in hybrid coordinates. Seed 002 (Gale & Likins 1970): Eqs. (6)
 * total-vehicle rotation, (7) appendage modal equations, (8) rotor, (9)
 * nutation damper, assembled as Eq. (2) A x'' + (D + G) x' + K x = L;
 * despin control Eq. (10) (proportional) or Eqs. (11)-(13) (third-order
 * shaping network, three extra states) with the sampled-data hold of
 * Eq. (14); forcing by rotor dynamic unbalance, jet pulses and an external
 * torque T / force F. Parameter values of the baseline: Table 1.
 *
 * Readings adopted (docs/flexible.md):
 *  - Eq. (15) prints theta2 where theta2-dot belongs (OCR lost the dot);
 *    Eq. (6)'s -g Omega E~3 theta' is coded.
 *  - Eqs. (12)-(13) with eps = theta_c - theta3 give positive feedback
 *    (tau is applied to the rotor, -tau to B, and Eq. (10) has tau =
 *    +K_T theta3); eps = theta3 - theta_c is the default, the printed sign
 *    a switch (eps_sign: printed).
 *  - Eq. (7) as printed has no appendage mass-centre shift term
 *    -P^T P eta''/Mtot (it keeps the damper's, -m E1 xi''/Mtot); the
 *    printed form is the default, the term a switch (cm_coupling).
 *  - theta_ps (platform principal-axis tilt, Table 3-4) enters as the
 *    product of inertia I13 -= (I11 - I33) sin(2 theta_ps)/2 (tilt about
 *    b2), which for 0.07 rad gives -72.6 slug ft^2, inside Table 1's
 *    I_ij range (-100, 0).
 *  - Rotor unbalance: a rotor product of inertia J rotating at Omega in B
 *    is, for B at rest, the torque J Omega^2 [sin psi, -cos psi, 0] on the
 *    vehicle (psi = Omega t + psi0). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_matrix.h>
#include "coning/flex.h"
#include "coning/limits.h"

typedef coning_flex_params P_t;

#define SLUGFT2 1.3558179483314004 /* kg m^2 */

/* ---- parameter table ------------------------------------------------------
 */

static const coning_param params[] = {
    CONING_PARAM_REAL(CONING_SEC_PARAM, P_t, Mtot, "Mtot", "kg", NAN, 0,
                      INFINITY, CONING_F_GT_MIN,
                      "total vehicle mass (002 Table 1: 53.7 slug)"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P_t, I11, "I11", "kg m^2", NAN, 0, INFINITY,
        CONING_F_GT_MIN,
        "total inertia I11 about the mass centre (Table 1: 1800 slug ft^2)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P_t, I22, "I22", "kg m^2", NAN, 0,
                      INFINITY, CONING_F_GT_MIN,
                      "total inertia I22 (Table 1: 1800 slug ft^2)"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P_t, I33, "I33", "kg m^2", NAN, 0, INFINITY,
        CONING_F_GT_MIN,
        "total inertia I33 about the bearing axis (Table 1: 760 slug ft^2)"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P_t, I12, "I12", "kg m^2", 0, -INFINITY, INFINITY, 0,
        "product of inertia I12 (inertia-tensor element; Table 1: 0)"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P_t, I13, "I13", "kg m^2", 0, -INFINITY, INFINITY, 0,
        "product of inertia I13 (Table 1: range -100..0 slug ft^2)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P_t, I23, "I23", "kg m^2", 0, -INFINITY,
                      INFINITY, 0, "product of inertia I23"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P_t, theta_ps, "theta_ps", "rad", 0, -0.5, 0.5, 0,
        "platform principal-axis tilt about b2 (Tables 3-4: 0.07 rad): adds "
        "-(I11-I33) sin(2 theta_ps)/2 to I13"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P_t, Gr, "Gr", "kg m^2", NAN, 0,
                      INFINITY, CONING_F_GT_MIN,
                      "rotor axial inertia, script G (Table 1: 360 slug ft^2)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P_t, Omega, "Omega", "rad/s", NAN,
                      -INFINITY, INFINITY, CONING_F_NONZERO,
                      "nominal rotor rate relative to B (Table 1: 2 pi rad/s)"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P_t, unbalance, "unbalance", "kg m^2", 0, 0, INFINITY,
        0,
        "rotor dynamic unbalance, rotating product of inertia (002: 0.021 "
        "slug ft^2 for 8 in-oz)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P_t, unbalance_phase, "unbalance_phase",
                      "rad", 0, -INFINITY, INFINITY, 0,
                      "angle of the unbalance at t = 0"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P_t, m_d, "m_d", "kg", 0, 0, INFINITY, 0,
        "nutation damper mass m (Table 1: 0.1 slug; 0 = no damper)"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P_t, omega_d, "omega_d", "rad/s", NAN, 0, INFINITY,
        CONING_F_GT_MIN | CONING_F_DERIVED_OK,
        "damper frequency (k/m)^1/2 (Table 1: 1.26 rad/s); required with m_d"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P_t, zeta_d, "zeta_d", "1", 0, 0,
                      INFINITY, 0,
                      "damper damping ratio d/(2 m omega_d) (Table 1: 0.1)"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P_t, b_d, "b_d", "m", 0, -INFINITY, INFINITY, 0,
        "damper distance b from the mass centre along b3 (Table 1: 13.5 ft)"),
    CONING_PARAM_STR(
        CONING_SEC_PARAM, P_t, app_src[0], "appendage", CONING_F_PATH, "none",
        "appendage 1: builtin:baseline, builtin:calibrated, a modal-data file "
        "(docs/appendage-format.md) or none (default builtin:baseline)"),
    CONING_PARAM_STR(CONING_SEC_PARAM, P_t, app_src[1], "appendage2",
                     CONING_F_PATH, "none", "appendage 2 (file), optional"),
    CONING_PARAM_STR(CONING_SEC_PARAM, P_t, app_src[2], "appendage3",
                     CONING_F_PATH, "none", "appendage 3 (file), optional"),
    CONING_PARAM_STR(CONING_SEC_PARAM, P_t, app_src[3], "appendage4",
                     CONING_F_PATH, "none", "appendage 4 (file), optional"),
    CONING_PARAM_STR(CONING_SEC_PARAM, P_t, app_src[4], "appendage5",
                     CONING_F_PATH, "none", "appendage 5 (file), optional"),
    CONING_PARAM_STR(CONING_SEC_PARAM, P_t, app_src[5], "appendage6",
                     CONING_F_PATH, "none", "appendage 6 (file), optional"),
    CONING_PARAM_STR(CONING_SEC_PARAM, P_t, app_src[6], "appendage7",
                     CONING_F_PATH, "none", "appendage 7 (file), optional"),
    CONING_PARAM_STR(CONING_SEC_PARAM, P_t, app_src[7], "appendage8",
                     CONING_F_PATH, "none", "appendage 8 (file), optional"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P_t, R[0], "R1", "m", 0, -INFINITY, INFINITY, 0,
        "O (mass centre) to the appendage root Q along b1 (default 0)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P_t, R[1], "R2", "m", 0, -INFINITY,
                      INFINITY, 0, "O to Q along b2"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P_t, R[2], "R3", "m", 0, -INFINITY,
                      INFINITY, 0, "O to Q along b3"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P_t, sigma_set[0], "sigma1", "rad/s", NAN, 0,
        INFINITY, CONING_F_GT_MIN | CONING_F_DERIVED_OK,
        "override fixed-base frequency of mode 1 of appendage 1 (Table 1: "
        "2.0 Hz, 0.2..2.5)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P_t, sigma_set[1], "sigma2", "rad/s",
                      NAN, 0, INFINITY, CONING_F_GT_MIN | CONING_F_DERIVED_OK,
                      "override sigma_2 (Table 1: 2.0 Hz, 0.2..2.5)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P_t, sigma_set[2], "sigma3", "rad/s",
                      NAN, 0, INFINITY, CONING_F_GT_MIN | CONING_F_DERIVED_OK,
                      "override sigma_3 (Table 1: 2.1 Hz, 0.2..4.0)"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P_t, delta_set, "delta", "1", NAN, 0, 1,
        CONING_F_DERIVED_OK,
        "override every modal damping ratio delta_k (Table 1: 0.01, 0..0.05)"),
    CONING_PARAM_BOOL(
        CONING_SEC_PARAM, P_t, cm_coupling, "cm_coupling", 0,
        "add the appendage mass-centre shift -P^T P eta''/Mtot (absent from "
        "Eq. 7 as printed)"),
    CONING_PARAM_BOOL(
        CONING_SEC_PARAM, P_t, rigid_app, "rigid_appendages", 0,
        "treat the appendages as rigid (the rigid-platform design model of "
        "002: no modal coordinates, their inertia stays in I; sigma1..3 and "
        "delta are then ignored)"),
    CONING_PARAM_ENUM(CONING_SEC_PARAM, P_t, control, "control",
                      "third_order|proportional|none", 0,
                      "despin control law: Eqs. (11)-(13), Eq. (10), or none"),
    CONING_PARAM_ENUM(
        CONING_SEC_PARAM, P_t, eps_sign, "eps_sign", "consistent|printed", 0,
        "error sign in Eq. (13): consistent with Eq. (10) (eps = theta3 - "
        "theta_c) or as printed (eps = theta_c - theta3, destabilising)"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P_t, K_T, "K_T", "N m/rad", 0, 0, INFINITY, 0,
        "proportional despin gain K_T (Eq. 10; not given in the paper)"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P_t, C_T, "C_T", "N m s/rad", 0, 0, INFINITY, 0,
        "proportional despin damping C_T (Eq. 10; not given in the paper)"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P_t, K_c, "K_c", "N m/rad", 0, 0, INFINITY, 0,
        "shaping-network gain K_c (Eq. 11; Table 1: 1.5 ft lbf/rad)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P_t, omega_p, "omega_p", "rad/s", 1.0,
                      0, INFINITY, CONING_F_GT_MIN,
                      "lag frequency omega_p (Table 1: 2.5 rad/s, 1.13..19.6)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P_t, delta_p, "delta_p", "1", 0.35, 0,
                      INFINITY, 0, "lag damping ratio delta_p (Table 1: 0.35)"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P_t, omega_z, "omega_z", "rad/s", 1.0, 0, INFINITY,
        CONING_F_GT_MIN,
        "lead frequency omega_z (Table 1: 0.14 rad/s, 0.14..1.39)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P_t, delta_z, "delta_z", "1", 1.06, 0,
                      INFINITY, 0,
                      "lead damping ratio delta_z (Table 1: 1.06)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P_t, theta_c, "theta_c", "rad", 0,
                      -INFINITY, INFINITY, 0,
                      "commanded platform angle theta_c (Eq. 13)"),
    CONING_PARAM_BOOL(
        CONING_SEC_PARAM, P_t, sampled, "sampled", 0,
        "sampled-data hold of the sensed theta3 (Eq. 14) in simulation"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, P_t, dt_sample, "dt_sample", "s", NAN, 0, INFINITY,
        CONING_F_GT_MIN | CONING_F_DERIVED_OK,
        "sampling interval (default: the rotor period 2 pi/|Omega|)"),
    CONING_PARAM_VEC(CONING_SEC_PARAM, P_t, T_ext, T_n, "T", "N m", -INFINITY,
                     INFINITY, 0,
                     "constant external torque T (Eq. 6), B basis"),
    CONING_PARAM_VEC(CONING_SEC_PARAM, P_t, F_ext, F_n, "F", "N", -INFINITY,
                     INFINITY, 0,
                     "constant external force F (Eqs. 6, 7, 9), B basis"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P_t, jet_force, "jet_force", "N", 0, 0,
                      INFINITY, 0, "attitude-jet thrust (002: 5 lbf)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P_t, jet_arm, "jet_arm", "m", 0, 0,
                      INFINITY, 0,
                      "jet moment arm from the mass centre (002: 4 ft)"),
    CONING_PARAM_ENUM(CONING_SEC_PARAM, P_t, jet_axis, "jet_axis", "1|2", 0,
                      "transverse axis of the jet torque"),
    CONING_PARAM_BOOL(
        CONING_SEC_PARAM, P_t, jet_couple, "jet_couple", 0,
        "jet torque as a pure couple (no net force); else the thrust acts "
        "along b3 as well"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P_t, jet_width, "jet_width", "s", 0, 0,
                      INFINITY, 0, "pulse width (002: 0.111 s)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P_t, jet_interval, "jet_interval", "s",
                      1.0, 0, INFINITY, CONING_F_GT_MIN,
                      "time between pulse starts (002: 1 s)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P_t, jet_start, "jet_start", "s", 0, 0,
                      INFINITY, 0, "first pulse start"),
    CONING_PARAM_INT(CONING_SEC_PARAM, P_t, jet_count, "jet_count", 0, 0, 1e7,
                     "number of pulses (002: 20)"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, P_t, th0[0], "theta1", "rad", 0,
                      -INFINITY, INFINITY, 0, "initial theta1"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, P_t, th0[1], "theta2", "rad", 0,
                      -INFINITY, INFINITY, 0, "initial theta2"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, P_t, th0[2], "theta3", "rad", 0,
                      -INFINITY, INFINITY, 0, "initial theta3"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, P_t, w0[0], "omega1", "rad/s", 0,
                      -INFINITY, INFINITY, 0, "initial theta1-dot"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, P_t, w0[1], "omega2", "rad/s", 0,
                      -INFINITY, INFINITY, 0, "initial theta2-dot"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, P_t, w0[2], "omega3", "rad/s", 0,
                      -INFINITY, INFINITY, 0, "initial theta3-dot"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, P_t, xi0, "xi", "m", 0, -INFINITY,
                      INFINITY, 0, "initial damper displacement"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, P_t, phidot0, "phi_dot", "rad/s", 0,
                      -INFINITY, INFINITY, 0,
                      "initial rotor-rate error phi-dot"),
};

static const coning_quantity derived[] = {
    CONING_DERIVED(P_t, nu_rigid, "nu_rigid", "rad/s",
                   "rigid coning frequency Gr Omega/sqrt(I11 I22)"),
    CONING_DERIVED(P_t, k_d, "k_d", "N/m", "damper spring k = m omega_d^2"),
    CONING_DERIVED(P_t, d_d, "d_d", "N s/m",
                   "damper dashpot d = 2 zeta m omega_d"),
    CONING_DERIVED_DISP(P_t, Itot[2], "I13_total", "kg m^2", "slug ft^2",
                        1.0 / SLUGFT2, "I13 including the theta_ps tilt"),
    CONING_DERIVED_DISP(P_t, Jz_despun, "Jz_despun", "kg m^2", "slug ft^2",
                        1.0 / SLUGFT2, "despun axial inertia I33 - Gr"),
    CONING_DERIVED(P_t, nq_d, "nq", "1", "second-order coordinates"),
    CONING_DERIVED(P_t, nstate_d, "nstate", "1", "simulation states"),
    CONING_DERIVED(P_t, nmodes_d, "nmodes", "1", "appendage modes N"),
    CONING_DERIVED(P_t, dt_hold, "dt_hold", "s", "sampling interval"),
};

#define ARCSEC (180.0 * 3600.0 / M_PI)
enum {
  O_TH1,
  O_TH2,
  O_TH3,
  O_GAMMA,
  O_CONE,
  O_XI,
  O_PHID,
  O_TAU,
  O_F1,
  O_F2,
  O_F3,
  O_M1,
  O_M2,
  O_M3,
  O_ETA,
  NOUT = O_ETA + CONING_FLEX_NOUT_ETA
};
static const coning_quantity outputs[] = {
    CONING_OUTPUT_DISP("theta1", "rad", "arcsec", ARCSEC,
                       "platform attitude theta1"),
    CONING_OUTPUT_DISP("theta2", "rad", "arcsec", ARCSEC,
                       "platform attitude theta2 (coning)"),
    CONING_OUTPUT_DISP("theta3", "rad", "arcsec", ARCSEC,
                       "platform pointing error theta3"),
    CONING_OUTPUT_DISP(
        "gamma", "rad", "arcsec", ARCSEC,
        "antenna pointing error theta3 + beta3 of the pointing sub-body"),
    CONING_OUTPUT_DISP("cone", "rad", "arcsec", ARCSEC,
                       "hypot(theta1, theta2)"),
    CONING_OUTPUT_DISP("xi", "m", "mm", 1e3, "damper displacement"),
    CONING_OUTPUT("phi_dot", "rad/s", "rotor-rate perturbation"),
    CONING_OUTPUT("tau", "N m", "despin control torque on the rotor"),
    CONING_OUTPUT("base_F1", "N", "appendage-1 root force along b1"),
    CONING_OUTPUT("base_F2", "N", "root force along b2"),
    CONING_OUTPUT("base_F3", "N", "root force along b3"),
    CONING_OUTPUT("base_M1", "N m", "root moment about b1 (about Q)"),
    CONING_OUTPUT("base_M2", "N m", "root moment about b2"),
    CONING_OUTPUT("base_M3", "N m", "root moment about b3"),
    CONING_OUTPUT("eta1", "kg^0.5 m", "modal coordinate 1"),
    CONING_OUTPUT("eta2", "kg^0.5 m", "modal coordinate 2"),
    CONING_OUTPUT("eta3", "kg^0.5 m", "modal coordinate 3"),
    CONING_OUTPUT("eta4", "kg^0.5 m", "modal coordinate 4"),
    CONING_OUTPUT("eta5", "kg^0.5 m", "modal coordinate 5"),
    CONING_OUTPUT("eta6", "kg^0.5 m", "modal coordinate 6"),
};
_Static_assert(CONING_COUNT(outputs) == NOUT,
               "outputs: one row per entry of NOUT");
static const int plot_outputs[] = {O_TH2, O_TH3, O_GAMMA, O_XI, -1};

/* ---- small helpers --------------------------------------------------------
 */
enum { X_PHI = 0, X_TH = 1 }; /* theta_a at X_TH + a */

static void cross(const double a[3], const double b[3], double c[3])
{
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

static int is_none(const char *s)
{
  return s[0] == '\0' || strcmp(s, "none") == 0;
}

/* Pulse k covering t (tie: round-off of k*interval), or -1. */
static int jet_on(const P_t *p, double t)
{
  if (!(p->jet_force > 0.0 && p->jet_width > 0.0 && p->jet_count > 0)) return 0;
  const double tie = 1e-12 * fmax(1.0, fabs(t));
  const double u = (t - p->jet_start + tie) / p->jet_interval;
  if (u < 0.0) return 0;
  const double k = floor(u);
  if (k >= p->jet_count) return 0;
  const double dt = t - (p->jet_start + k * p->jet_interval);
  return dt < p->jet_width - tie;
}

/* The passive rows of S: x'' = -Ainv K x - Ainv (D + G) x' into rows nq..2nq
 * of S (dim columns). Row i is accumulated over l outermost, so each entry
 * sums its terms in the order of l as a dot product would, while the inner
 * loop runs along contiguous rows of K, D, G; rk, rd: nq scratch. */
static void passive_rows(const P_t *p, const coning_flex_sys *sy, size_t dim,
                         double *S, double *rk, double *rd)
{
  const size_t nq = p->nq;
  for (size_t i = 0; i < nq; i++) {
    memset(rk, 0, nq * sizeof *rk);
    memset(rd, 0, nq * sizeof *rd);
    for (size_t l = 0; l < nq; l++) {
      const double ai = sy->Ainv[i * nq + l];
      const double *k = sy->K + l * nq, *d = sy->D + l * nq,
                   *g = sy->G + l * nq;
      for (size_t j = 0; j < nq; j++) {
        rk[j] += ai * k[j];
        rd[j] += ai * (d[j] + g[j]);
      }
    }
    for (size_t j = 0; j < nq; j++) {
      S[(nq + i) * dim + j] = -rk[j];
      S[(nq + i) * dim + nq + j] = -rd[j];
    }
  }
}

/* The passive part of a first-order matrix S (dim x dim, zeroed here):
 * x' = x' and the passive rows, computed, or copied from Sref (dref
 * columns) which holds them already. */
static void passive_S(const P_t *p, coning_flex_sys *sy, size_t dim, double *S,
                      const double *Sref, size_t dref)
{
  const size_t nq = p->nq, n2 = 2 * nq;
  memset(S, 0, dim * dim * sizeof *S);
  for (size_t i = 0; i < nq; i++)
    S[i * dim + nq + i] = 1.0;
  if (!Sref)
    passive_rows(p, sy, dim, S, sy->L, sy->acc);
  else
    for (size_t i = nq; i < n2; i++)
      memcpy(S + i * dim, Sref + i * dref, n2 * sizeof *S);
}

/* The control law with sensing `sampled` added to S (dim x dim, dim >=
 * nlin (+ nh when sampled)); aff (dim) gets the theta_c terms. */
static void control_S(const P_t *p, const coning_flex_sys *sy, int sampled,
                      size_t dim, double *S, double *aff)
{
  const size_t nq = p->nq, n2 = 2 * nq;
  if (aff) memset(aff, 0, dim * sizeof *aff);
  /* the control torque tau acts on the rotor row (Eq. 8): x'' += Ainv e_phi tau
   */
  const size_t th3 = X_TH + 2;
  const double sgn = p->eps_sign ? -1.0 : 1.0;
  if (p->control == CONING_FLEX_PROP) {
    /* Eq. (10): tau = K_T (theta_p - theta_c) + C_T theta_p' */
    const size_t cth = sampled ? p->i_hold : th3;
    const size_t cw = sampled ? p->i_hold + 1 : nq + th3;
    for (size_t i = 0; i < nq; i++) {
      const double ai = sy->Ainv[i * nq + X_PHI];
      S[(nq + i) * dim + cth] += ai * p->K_T;
      S[(nq + i) * dim + cw] += ai * p->C_T;
      if (aff) aff[nq + i] -= ai * p->K_T * p->theta_c;
    }
  } else if (p->control == CONING_FLEX_THIRD) {
    /* Eqs. (11)-(13) in controllable form: z1' = z2, z2' = z3,
     * z3' = -wp^2 z2 - 2 dp wp z3 + eps, tau = b0 z1 + b1 z2 + b2 z3 */
    const size_t z = n2;
    for (size_t i = 0; i < nq; i++)
      for (size_t c = 0; c < 3; c++)
        S[(nq + i) * dim + z + c] += sy->Ainv[i * nq + X_PHI] * p->b_ctl[c];
    S[z * dim + z + 1] = 1.0;
    S[(z + 1) * dim + z + 2] = 1.0;
    S[(z + 2) * dim + z + 1] = -p->omega_p * p->omega_p;
    S[(z + 2) * dim + z + 2] = -2.0 * p->delta_p * p->omega_p;
    S[(z + 2) * dim + (sampled ? p->i_hold : th3)] = sgn;
    if (aff) aff[z + 2] = -sgn * p->theta_c;
  }
}

/* Generalised forces: external torque, jets, unbalance, F terms. */
void coning_flex_forces(const coning_flex_params *p, const coning_flex_sys *sy,
                        double t, const double y[], double L[])
{
  const size_t nq = p->nq;
  memset(L, 0, nq * sizeof *L);
  double T[3] = {p->T_ext[0], p->T_ext[1], p->T_ext[2]};
  double F[3] = {p->F_ext[0], p->F_ext[1], p->F_ext[2]};
  if (p->jet_force > 0.0 && y[p->i_jet] > 0.5) {
    T[p->jet_axis] += p->jet_force * p->jet_arm;
    if (!p->jet_couple) F[2] += p->jet_force; /* axial thruster */
  }
  if (p->unbalance > 0.0) {
    const double psi = p->Omega * t + p->unbalance_phase;
    const double tu = p->unbalance * p->Omega * p->Omega;
    T[0] += tu * sin(psi);
    T[1] -= tu * cos(psi);
  }
  for (int a = 0; a < 3; a++)
    L[X_TH + a] = T[a];
  if (F[0] != 0.0 || F[1] != 0.0 || F[2] != 0.0) {
    const double *x = y;
    const double M = p->Mtot;
    /* Eq. (6): -m xi E1~ F/M + F~ P eta/M moved to the right-hand side */
    if (p->i_xi >= 0) {
      const double mx = p->m_d * x[p->i_xi] / M;
      L[X_TH + 1] += mx * F[2];        /* -(E1 x F)_2 = +F3 */
      L[X_TH + 2] += -mx * F[1];       /* -(E1 x F)_3 = -F2 */
      L[p->i_xi] -= p->m_d * F[0] / M; /* Eq. (9) */
    }
    double pe[3] = {0, 0, 0}, fpe[3];
    const size_t N = p->nmodes;
    for (size_t k = 0; k < N; k++)
      for (int a = 0; a < 3; a++)
        pe[a] += sy->P[a * N + k] * x[p->i_eta + k];
    cross(F, pe, fpe);
    for (int a = 0; a < 3; a++)
      L[X_TH + a] += fpe[a] / M;
    for (size_t k = 0; k < N; k++) /* Eq. (7): -P^T F/M */
      L[p->i_eta + k] -=
          (sy->P[k] * F[0] + sy->P[N + k] * F[1] + sy->P[2 * N + k] * F[2]) / M;
  }
}

void coning_flex_accel(const coning_flex_params *p, const coning_flex_sys *sy,
                       double t, const double y[], double acc[])
{
  const size_t nq = p->nq, dim = p->nsim;
  for (size_t i = 0; i < nq; i++) {
    const double *row = sy->S + (nq + i) * dim;
    double s = sy->aff[nq + i];
    for (size_t j = 0; j < dim; j++)
      s += row[j] * y[j];
    acc[i] = s;
  }
  /* L is sparse (theta rows, xi, eta): form it entry by entry, no scratch */
  const size_t N = p->nmodes;
  double T[3] = {p->T_ext[0], p->T_ext[1], p->T_ext[2]};
  double F[3] = {p->F_ext[0], p->F_ext[1], p->F_ext[2]};
  if (p->jet_force > 0.0 && y[p->i_jet] > 0.5) {
    T[p->jet_axis] += p->jet_force * p->jet_arm;
    if (!p->jet_couple) F[2] += p->jet_force;
  }
  if (p->unbalance > 0.0) {
    const double psi = p->Omega * t + p->unbalance_phase;
    const double tu = p->unbalance * p->Omega * p->Omega;
    T[0] += tu * sin(psi);
    T[1] -= tu * cos(psi);
  }
  const int hasF = F[0] != 0.0 || F[1] != 0.0 || F[2] != 0.0;
  if (hasF) {
    double pe[3] = {0, 0, 0}, fpe[3];
    for (size_t k = 0; k < N; k++)
      for (int a = 0; a < 3; a++)
        pe[a] += sy->P[a * N + k] * y[p->i_eta + k];
    cross(F, pe, fpe);
    for (int a = 0; a < 3; a++)
      T[a] += fpe[a] / p->Mtot;
    if (p->i_xi >= 0) {
      const double mx = p->m_d * y[p->i_xi] / p->Mtot;
      T[1] += mx * F[2];
      T[2] -= mx * F[1];
    }
  }
  for (size_t i = 0; i < nq; i++) {
    const double *ai = sy->Ainv + i * nq;
    double s = ai[X_TH] * T[0] + ai[X_TH + 1] * T[1] + ai[X_TH + 2] * T[2];
    if (hasF) {
      if (p->i_xi >= 0) s -= ai[p->i_xi] * p->m_d * F[0] / p->Mtot;
      for (size_t k = 0; k < N; k++)
        s -= ai[p->i_eta + k] *
             (sy->P[k] * F[0] + sy->P[N + k] * F[1] + sy->P[2 * N + k] * F[2]) /
             p->Mtot;
    }
    acc[i] += s;
  }
}

double coning_flex_tau(const coning_flex_params *p, const double y[])
{
  const size_t th3 = X_TH + 2;
  if (p->control == CONING_FLEX_PROP) {
    const double th = p->sampled ? y[p->i_hold] : y[th3];
    const double w = p->sampled ? y[p->i_hold + 1] : y[p->nq + th3];
    return p->K_T * (th - p->theta_c) + p->C_T * w;
  }
  if (p->control == CONING_FLEX_THIRD)
    return p->b_ctl[0] * y[p->i_z] + p->b_ctl[1] * y[p->i_z + 1] +
           p->b_ctl[2] * y[p->i_z + 2];
  return 0.0;
}

double coning_flex_gamma(const coning_flex_params *p, const double y[])
{
  double g = y[X_TH + 2];
  if (p->napp > 0) {
    const coning_appendage *a = p->app[0];
    for (size_t k = 0; k < a->nmodes; k++)
      g += a->point_beta[2 * a->nmodes + k] * y[p->i_eta + p->app_off[0] + k];
  }
  return g;
}

void coning_flex_base_loads(const coning_flex_params *p,
                            const coning_flex_sys *sy, size_t ai,
                            const double y[], const double acc[], double Fo[3],
                            double Mo[3])
{
  Fo[0] = Fo[1] = Fo[2] = Mo[0] = Mo[1] = Mo[2] = 0.0;
  if (ai >= p->napp) return;
  const coning_appendage *a = p->app[ai];
  const size_t N = p->nmodes, na = a->nmodes, off = p->i_eta + p->app_off[ai];
  const double *th2 = acc + X_TH;
  /* acceleration of Q: F/M - m xi'' E1/M + theta'' x R (the frame of
   * Eq. 7: no appendage mass-centre shift unless cm_coupling) */
  double F[3] = {p->F_ext[0], p->F_ext[1], p->F_ext[2]};
  if (p->jet_force > 0.0 && !p->jet_couple && y[p->i_jet] > 0.5)
    F[2] += p->jet_force;
  double aQ[3], tr[3];
  cross(th2, p->R, tr);
  for (int c = 0; c < 3; c++)
    aQ[c] = F[c] / p->Mtot + tr[c];
  if (p->i_xi >= 0) aQ[0] -= p->m_d * acc[p->i_xi] / p->Mtot;
  if (p->cm_coupling)
    for (size_t k = 0; k < N; k++)
      for (int c = 0; c < 3; c++)
        aQ[c] -= sy->P[c * N + k] * acc[p->i_eta + k] / p->Mtot;
  /* F_Q = m_a aQ + theta'' x S + P eta''; M_Q = S x aQ + J_Q theta'' + H eta''
   */
  double ts[3], sa[3];
  cross(th2, a->first_moment, ts);
  cross(a->first_moment, aQ, sa);
  for (int c = 0; c < 3; c++) {
    double f = a->mass_total * aQ[c] + ts[c], m = sa[c];
    for (int d = 0; d < 3; d++)
      m += a->inertia_Q[3 * c + d] * th2[d];
    for (size_t k = 0; k < na; k++) {
      f += a->P[c * na + k] * acc[off + k];
      m += a->H[c * na + k] * acc[off + k];
    }
    Fo[c] = f;
    Mo[c] = m;
  }
}

/* ---- model hooks ----------------------------------------------------------
 */
static size_t dim(const void *vp)
{
  return ((const P_t *)vp)->nsim;
}

/* Appendage a from app_src[a], into the case's store. */
static int load_app(P_t *p, size_t a, const coning_derive_ctx *ctx,
                    coning_err *err)
{
  char key[32];
  snprintf(key, sizeof key,
           a ? "parameters.appendage%zu" : "parameters.appendage", a + 1);
  /* units are needed for files only (builtin:... data have none) */
  if (!ctx || !ctx->store)
    return coning_errk(err, CONING_EINTERNAL, key,
                       "loading appendage data needs a derive context with "
                       "a store");
  coning_appendage *ap = NULL;
  if (coning_appendage_load(&ap, p->app_src[a], NULL, ctx->units, err)) {
    coning_err_prefix(err, "%s: ", key);
    coning_err_set_key(err, key);
    return err->code;
  }
  if (coning_store_add(ctx->store, ap, (void (*)(void *))coning_appendage_free,
                       err))
    return err->code;
  p->app[p->napp_src++] = ap;
  return CONING_OK;
}

double coning_flex_sigma(const coning_flex_params *p, size_t a, size_t k)
{
  return a == 0 && k < 3 && isfinite(p->sigma_set[k]) ? p->sigma_set[k]
                                                      : p->app[a]->sigma[k];
}

double coning_flex_delta(const coning_flex_params *p, size_t a, size_t k)
{
  return isfinite(p->delta_set) ? p->delta_set : p->app[a]->delta[k];
}

/* A of Eq. (2) (nq x nq, zeroed by the caller), C and P (3 x N). */
static void assemble_A(const P_t *p, double *A, double *Cm, double *Pm)
{
  const size_t N = p->nmodes, nq = p->nq;
  const double *I = p->Itot;
  /* C = R~ P + H (Eq. 6 coefficient of eta''), P (Eqs. 6, 7, 9) */
  for (size_t a = 0; a < p->napp; a++) {
    const coning_appendage *ap = p->app[a];
    const size_t na = ap->nmodes;
    for (size_t k = 0; k < na; k++) {
      const double pk[3] = {ap->P[k], ap->P[na + k], ap->P[2 * na + k]};
      double rp[3];
      cross(p->R, pk, rp);
      for (int c = 0; c < 3; c++) {
        Pm[c * N + p->app_off[a] + k] = pk[c];
        Cm[c * N + p->app_off[a] + k] = rp[c] + ap->H[c * na + k];
      }
    }
  }
#define AT(M, i, j) (M)[(size_t)(i)*nq + (size_t)(j)]
  /* Eq. (8) and the g phi'' E3 term of Eq. (6) */
  AT(A, X_PHI, X_PHI) = p->Gr;
  AT(A, X_PHI, X_TH + 2) = AT(A, X_TH + 2, X_PHI) = p->Gr;
  for (int a = 0; a < 3; a++)
    for (int b = 0; b < 3; b++)
      AT(A, X_TH + a, X_TH + b) = I[3 * a + b];
  if (p->i_xi >= 0) { /* Eq. (9) and m b xi'' E2 of Eq. (6) */
    const int ix = p->i_xi;
    AT(A, ix, ix) = p->m_d * (1.0 - p->m_d / p->Mtot);
    AT(A, ix, X_TH + 1) = AT(A, X_TH + 1, ix) = p->m_d * p->b_d;
    for (size_t k = 0; k < N; k++)
      AT(A, ix, p->i_eta + k) = AT(A, p->i_eta + k, ix) =
          -p->m_d * Pm[k] / p->Mtot;
  }
  for (size_t k = 0; k < N; k++)
    AT(A, p->i_eta + k, p->i_eta + k) = 1.0; /* Phi^T M Phi = E */
  for (size_t k = 0; k < N; k++)
    for (int c = 0; c < 3; c++)
      AT(A, X_TH + c, p->i_eta + k) = AT(A, p->i_eta + k, X_TH + c) =
          Cm[c * N + k];
  if (p->cm_coupling)
    for (size_t k = 0; k < N; k++)
      for (size_t l = 0; l < N; l++)
        AT(A, p->i_eta + k, p->i_eta + l) -=
            (Pm[k] * Pm[l] + Pm[N + k] * Pm[N + l] +
             Pm[2 * N + k] * Pm[2 * N + l]) /
            p->Mtot;
#undef AT
}

/* Cholesky of A in place (GSL status): A is the kinetic-energy matrix,
 * positive definite for any physical data (I minus the modal
 * participation C C^T > 0). */
static int cholesky(double *A, size_t nq)
{
  gsl_matrix_view av = gsl_matrix_view_array(A, nq, nq);
  return gsl_linalg_cholesky_decomp1(&av.matrix);
}

void coning_flex_sys_free(coning_flex_sys *s)
{
  if (!s) return;
  free(s->A), free(s->Ainv), free(s->D), free(s->G), free(s->K);
  free(s->C), free(s->P), free(s->S), free(s->Slin), free(s->aff);
  free(s->L), free(s->acc);
  free(s->S_row), free(s->S_col), free(s->S_val);
  free(s);
}

/* S without its zeros, by rows (the right-hand side's product). */
static int csr_S(coning_flex_sys *sy)
{
  const size_t n = sy->nsim;
  size_t nnz = 0;
  for (size_t k = 0; k < n * n; k++)
    nnz += sy->S[k] != 0.0;
  sy->S_row = malloc((n + 1) * sizeof *sy->S_row);
  sy->S_col = malloc((nnz ? nnz : 1) * sizeof *sy->S_col);
  sy->S_val = malloc((nnz ? nnz : 1) * sizeof *sy->S_val);
  if (!sy->S_row || !sy->S_col || !sy->S_val) return CONING_ENOMEM;
  size_t e = 0;
  for (size_t i = 0; i < n; i++) {
    sy->S_row[i] = e;
    for (size_t j = 0; j < n; j++)
      if (sy->S[i * n + j] != 0.0)
        sy->S_col[e] = j, sy->S_val[e] = sy->S[i * n + j], e++;
  }
  sy->S_row[n] = e;
  return CONING_OK;
}

coning_flex_sys *coning_flex_sys_alloc(const coning_flex_params *p,
                                       coning_err *err)
{
  const size_t N = p->nmodes, nq = p->nq;
  coning_flex_sys *sy = calloc(1, sizeof *sy);
  if (sy) {
    sy->nq = nq, sy->N = N, sy->nsim = p->nsim, sy->nlin = p->nlin;
    sy->A = calloc(nq * nq, sizeof(double));
    sy->Ainv = calloc(nq * nq, sizeof(double));
    sy->D = calloc(nq * nq, sizeof(double));
    sy->G = calloc(nq * nq, sizeof(double));
    sy->K = calloc(nq * nq, sizeof(double));
    sy->C = calloc(3 * N + 1, sizeof(double));
    sy->P = calloc(3 * N + 1, sizeof(double));
    sy->S = calloc(p->nsim * p->nsim, sizeof(double));
    sy->Slin = calloc(p->nlin * p->nlin, sizeof(double));
    sy->aff = calloc(p->nsim, sizeof(double));
    sy->L = calloc(nq, sizeof(double));
    sy->acc = calloc(nq, sizeof(double));
  }
  if (!sy || !sy->A || !sy->Ainv || !sy->D || !sy->G || !sy->K || !sy->C ||
      !sy->P || !sy->S || !sy->Slin || !sy->aff || !sy->L || !sy->acc) {
    coning_flex_sys_free(sy);
    coning_errf(err, CONING_ENOMEM, "flexible_dualspin: out of memory (nq %zu)",
                nq);
    return NULL;
  }
  assemble_A(p, sy->A, sy->C, sy->P);
  double *D = sy->D, *G = sy->G, *K = sy->K;
#define AT(M, i, j) (M)[(size_t)(i)*nq + (size_t)(j)]
  /* -g Omega E3~ theta' (Eq. 6): G[1][2] = g Omega, G[2][1] = -g Omega */
  AT(G, X_TH, X_TH + 1) = p->Gr * p->Omega;
  AT(G, X_TH + 1, X_TH) = -p->Gr * p->Omega;
  if (p->i_xi >= 0) { /* Eq. (9) */
    AT(D, p->i_xi, p->i_xi) = p->d_d;
    AT(K, p->i_xi, p->i_xi) = p->k_d;
  }
  for (size_t a = 0; a < p->napp; a++)
    for (size_t k = 0; k < p->app[a]->nmodes; k++) {
      const size_t e = p->i_eta + p->app_off[a] + k;
      const double sg = coning_flex_sigma(p, a, k);
      AT(D, e, e) = 2.0 * coning_flex_delta(p, a, k) * sg;
      AT(K, e, e) = sg * sg;
    }
#undef AT
  memcpy(sy->Ainv, sy->A, nq * nq * sizeof(double));
  gsl_matrix_view av = gsl_matrix_view_array(sy->Ainv, nq, nq);
  int gs = cholesky(sy->Ainv, nq);
  if (gs == GSL_SUCCESS) gs = gsl_linalg_cholesky_invert(&av.matrix);
  if (gs != GSL_SUCCESS) { /* derive() checked A: not reached for its p */
    coning_flex_sys_free(sy);
    coning_errf(err, CONING_ENUMERIC,
                "flexible_dualspin: the mass matrix A of Eq. (2) could not be "
                "inverted (%s)",
                gsl_strerror(gs));
    return NULL;
  }
  /* the passive rows once (O(nq^3)), then each matrix its sensing */
  passive_S(p, sy, p->nsim, sy->S, NULL, 0);
  passive_S(p, sy, p->nlin, sy->Slin, sy->S, p->nsim);
  control_S(p, sy, p->sampled, p->nsim, sy->S, sy->aff);
  control_S(p, sy, 0, p->nlin, sy->Slin, NULL);
  if (csr_S(sy)) {
    coning_flex_sys_free(sy);
    coning_errf(err, CONING_ENOMEM, "flexible_dualspin: out of memory");
    return NULL;
  }
  return sy;
}

/* reload: load the appendages from app_src (ctx); else keep p->app (a copy
 * of derived parameters) and only re-apply the overrides and checks. */
static int derive_core(P_t *p, const coning_derive_ctx *ctx, int reload,
                       coning_err *err)
{
  /* ---- cross-parameter checks ---- */
  if (p->app_src[0][0] == '\0')
    snprintf(p->app_src[0], sizeof p->app_src[0], "builtin:baseline");
  if (!(p->Gr < p->I33))
    return coning_errk(err, CONING_EINPUT, "parameters.Gr",
                       "the rotor axial inertia (%g kg m^2) "
                       "must be less than the total I33 (%g kg m^2)",
                       p->Gr, p->I33);
  if (p->m_d > 0.0) {
    if (!isfinite(p->omega_d))
      return coning_errk(err, CONING_EINPUT, "parameters.omega_d",
                         "required when m_d > 0 (damper "
                         "frequency (k/m)^1/2 in rad/s)");
    if (!(p->m_d < p->Mtot))
      return coning_errk(err, CONING_EINPUT, "parameters.m_d",
                         "damper mass %g kg must be less than "
                         "Mtot %g kg",
                         p->m_d, p->Mtot);
  }
  if (p->control == CONING_FLEX_THIRD && !(p->K_c > 0.0))
    return coning_errk(err, CONING_EINPUT, "parameters.K_c",
                       "the third-order law needs a positive "
                       "gain in N m/rad (Table 1: 1.5 ft lbf/rad), got %g",
                       p->K_c);
  if (p->control == CONING_FLEX_PROP && !(p->K_T > 0.0))
    return coning_errk(err, CONING_EINPUT, "parameters.K_T",
                       "the proportional law needs a positive "
                       "gain in N m/rad, got %g",
                       p->K_T);
  if (p->sampled && p->control == CONING_FLEX_NOCTRL)
    return coning_errk(err, CONING_EINPUT, "parameters.sampled",
                       "no control law to sample "
                       "(control: none)");
  if (p->jet_force > 0.0) {
    if (!(p->jet_width > 0.0 && p->jet_width < p->jet_interval))
      return coning_errk(err, CONING_EINPUT, "parameters.jet_width",
                         "expected 0 < width < "
                         "jet_interval (%g s), got %g s",
                         p->jet_interval, p->jet_width);
  }
  /* a rigid body's inertias (any frame): baseline I11 = 10000 gave
   * "stable" (issue 16) */
  const int tv = coning_triangle_violation(p->I11, p->I22, p->I33);
  if (tv >= 0)
    return coning_errk(err, CONING_EINPUT,
                       tv == 0   ? "parameters.I11"
                       : tv == 1 ? "parameters.I22"
                                 : "parameters.I33",
                       "inertias %g, %g, %g kg m^2 violate the triangle "
                       "inequality (each must not exceed the sum of the other "
                       "two)",
                       p->I11, p->I22, p->I33);
  /* ---- inertia with the principal-axis tilt ---- */
  const double I13 = p->I13 - 0.5 * (p->I11 - p->I33) * sin(2.0 * p->theta_ps);
  const double I[9] = {p->I11, p->I12, I13,    p->I12, p->I22,
                       p->I23, I13,    p->I23, p->I33};
  memcpy(p->Itot, I, sizeof I);
  p->Jz_despun = p->I33 - p->Gr;
  p->nu_rigid = p->Gr * fabs(p->Omega) / sqrt(p->I11 * p->I22);
  p->k_d = p->m_d > 0 ? p->m_d * p->omega_d * p->omega_d : 0.0;
  p->d_d = p->m_d > 0 ? 2.0 * p->zeta_d * p->m_d * p->omega_d : 0.0;
  p->dt_hold =
      isfinite(p->dt_sample) ? p->dt_sample : 2.0 * M_PI / fabs(p->Omega);
  const double wp2 = p->omega_p * p->omega_p;
  p->b_ctl[0] = p->K_c * wp2;
  p->b_ctl[1] = 2.0 * p->K_c * p->delta_z * wp2 / p->omega_z;
  p->b_ctl[2] = p->K_c * wp2 / (p->omega_z * p->omega_z);

  /* ---- appendages ---- */
  int rc;
  if (reload) {
    p->napp_src = 0;
    for (size_t a = 0; a < CONING_FLEX_MAX_APP; a++)
      p->app[a] = NULL;
    /* rigid_appendages: their inertia is part of I, no data are needed */
    for (size_t a = 0; !p->rigid_app && a < CONING_FLEX_MAX_APP; a++) {
      if (is_none(p->app_src[a])) continue;
      if ((rc = load_app(p, a, ctx, err))) return rc;
    }
  }
  if (!reload && !p->rigid_app) {
    size_t named = 0;
    for (size_t a = 0; a < CONING_FLEX_MAX_APP; a++)
      named += !is_none(p->app_src[a]);
    if (named != p->napp_src)
      return coning_errk(err, CONING_EINTERNAL, "parameters.appendage",
                         "%zu appendage(s) named, %zu loaded: derive with a "
                         "context holding a store to load them",
                         named, p->napp_src);
  }
  p->napp = p->rigid_app ? 0 : p->napp_src;
  p->nmodes = 0;
  for (size_t a = 0; a < p->napp; a++) {
    p->app_off[a] = p->nmodes;
    p->nmodes += p->app[a]->nmodes;
  }
  for (int k = 0; k < 3 && !p->rigid_app; k++) {
    if (!isfinite(p->sigma_set[k])) continue;
    if (p->napp == 0 || (size_t)k >= p->app[0]->nmodes) {
      char key[32];
      snprintf(key, sizeof key, "parameters.sigma%d", k + 1);
      return coning_errk(err, CONING_EINPUT, key, "appendage 1 has %zu mode(s)",
                         p->napp ? p->app[0]->nmodes : (size_t)0);
    }
  }

  /* ---- layout ---- */
  const size_t N = p->nmodes;
  p->i_xi = p->m_d > 0.0 ? 4 : -1;
  p->i_eta = p->m_d > 0.0 ? 5 : 4;
  p->nq = p->i_eta + N;
  p->nc = p->control == CONING_FLEX_THIRD ? 3 : 0;
  p->nh = !p->sampled ? 0 : p->control == CONING_FLEX_PROP ? 2 : 1;
  p->nlin = 2 * p->nq + p->nc;
  p->i_z = 2 * p->nq;
  p->i_hold = p->nlin;
  p->nsim = p->nlin + p->nh + 1;
  p->i_jet = p->nsim - 1;
  p->nq_d = (double)p->nq;
  p->nstate_d = (double)p->nsim;
  p->nmodes_d = (double)N;
  const size_t nq = p->nq;

  /* A must be positive definite: checked here, where the error can name
   * the inputs (the workspace assembles it again with the rest) */
  double *A = calloc(nq * nq, sizeof *A),
         *Cm = calloc(3 * p->nmodes + 1, sizeof *Cm),
         *Pm = calloc(3 * p->nmodes + 1, sizeof *Pm);
  if (!A || !Cm || !Pm) {
    free(A), free(Cm), free(Pm);
    return coning_errf(err, CONING_ENOMEM,
                       "flexible_dualspin: out of memory (nq %zu)", nq);
  }
  assemble_A(p, A, Cm, Pm);
  const int gs = cholesky(A, nq);
  free(A), free(Cm), free(Pm);
  if (gs != GSL_SUCCESS)
    return coning_errk(err, CONING_EINPUT, "parameters",
                       "the mass matrix A of Eq. (2) is not positive definite: "
                       "the appendage modal coupling (R~ P + H) exceeds the "
                       "vehicle inertia I (check I11, I22, I33, R and the "
                       "appendage data)");
  return CONING_OK;
}

int coning_flex_derive(coning_flex_params *p, const coning_derive_ctx *ctx,
                       coning_err *err)
{
  return derive_core(p, ctx, 1, err);
}

int coning_flex_rederive(coning_flex_params *p, coning_err *err)
{
  return derive_core(p, NULL, 0, err);
}

/* With a store, load the appendages; without one (a copy of derived
 * parameters re-derived by coning_model_derive), keep those loaded. */
static int derive(void *vp, const coning_derive_ctx *ctx, coning_err *err)
{
  return ctx && ctx->store ? coning_flex_derive(vp, ctx, err)
                           : coning_flex_rederive(vp, err);
}

static void *ws_alloc(const void *p, coning_err *err)
{
  return coning_flex_sys_alloc(p, err);
}

static void ws_free(void *ws)
{
  coning_flex_sys_free(ws);
}

static int init(const void *vp, double y0[], coning_err *err)
{
  const P_t *p = vp;
  (void)err;
  memset(y0, 0, p->nsim * sizeof *y0);
  for (int a = 0; a < 3; a++) {
    y0[X_TH + a] = p->th0[a];
    y0[p->nq + X_TH + a] = p->w0[a];
  }
  if (p->i_xi >= 0) y0[p->i_xi] = p->xi0;
  y0[p->nq + X_PHI] = p->phidot0;
  if (p->nh >= 1) y0[p->i_hold] = p->th0[2];
  if (p->nh == 2) y0[p->i_hold + 1] = p->w0[2];
  y0[p->i_jet] = jet_on(p, 0.0);
  return CONING_OK;
}

/* x' = S x + aff + B L(t, x) with B = [0; Ainv] (the forcing enters the
 * acceleration rows). Plain loops over the non-zero entries, not BLAS
 * dgemv (issue 15): S is mostly zeros (the velocity rows are an identity,
 * the acceleration rows couple few coordinates; 68 of 400 entries on the
 * unbalance deck), and L is sparse too (the theta rows; xi and the etas
 * only under a force), so only Ainv's rows for its non-zero entries are
 * read (Ainv is symmetric: gsl_linalg_cholesky_invert fills both
 * triangles). Measured on the unbalance deck simulated 60 s: OpenBLAS's
 * two dgemv calls were 70 % of the rhs's instructions. */
static int rhs(double t, const double y[], double dydt[], const void *vp,
               void *ws)
{
  const P_t *p = vp;
  coning_flex_sys *sy = ws;
  const size_t n = p->nsim, nq = p->nq;
  const size_t *rp = sy->S_row, *ci = sy->S_col;
  const double *v = sy->S_val;
  for (size_t i = 0; i < n; i++) {
    double s = sy->aff[i];
    for (size_t e = rp[i]; e < rp[i + 1]; e++)
      s += v[e] * y[ci[e]];
    dydt[i] = s;
  }
  coning_flex_forces(p, sy, t, y, sy->L); /* the workspace's scratch */
  double *acc = dydt + nq;
  for (size_t j = 0; j < nq; j++) {
    const double lj = sy->L[j];
    if (lj == 0.0) continue;
    const double *aj = sy->Ainv + j * nq;
    for (size_t i = 0; i < nq; i++)
      acc[i] += aj[i] * lj;
  }
  return coning_rhs_status(dydt, n);
}

static int jac(double t, const double y[], double *dfdy, double dfdt[],
               const void *vp, void *ws)
{
  const P_t *p = vp;
  const coning_flex_sys *sy = ws;
  const size_t n = p->nsim, nq = p->nq, N = p->nmodes;
  memcpy(dfdy, sy->S, n * n * sizeof *dfdy);
  memset(dfdt, 0, n * sizeof *dfdt);
  /* unbalance torque rate */
  double Td[3] = {0, 0, 0};
  if (p->unbalance > 0.0) {
    const double psi = p->Omega * t + p->unbalance_phase;
    const double tu = p->unbalance * p->Omega * p->Omega * p->Omega;
    Td[0] = tu * cos(psi);
    Td[1] = tu * sin(psi);
  }
  double F[3] = {p->F_ext[0], p->F_ext[1], p->F_ext[2]};
  if (p->jet_force > 0.0 && !p->jet_couple && y[p->i_jet] > 0.5)
    F[2] += p->jet_force;
  const int hasF = F[0] != 0.0 || F[1] != 0.0 || F[2] != 0.0;
  for (size_t i = 0; i < nq; i++) {
    const double *ai = sy->Ainv + i * nq;
    dfdt[nq + i] = ai[X_TH] * Td[0] + ai[X_TH + 1] * Td[1];
    if (!hasF) continue;
    /* d/dxi of L_theta = -m E1~F/M; d/deta_k of L_theta = F~ P_k/M */
    if (p->i_xi >= 0) {
      const double mM = p->m_d / p->Mtot;
      dfdy[(nq + i) * n + p->i_xi] +=
          ai[X_TH + 1] * mM * F[2] - ai[X_TH + 2] * mM * F[1];
    }
    for (size_t k = 0; k < N; k++) {
      const double pk[3] = {sy->P[k], sy->P[N + k], sy->P[2 * N + k]};
      double fp[3];
      cross(F, pk, fp);
      dfdy[(nq + i) * n + p->i_eta + k] +=
          (ai[X_TH] * fp[0] + ai[X_TH + 1] * fp[1] + ai[X_TH + 2] * fp[2]) /
          p->Mtot;
    }
  }
  return GSL_SUCCESS;
}

static void output(double t, const double y[], const void *vp, void *ws,
                   double out[])
{
  const P_t *p = vp;
  coning_flex_sys *sy = ws;
  out[O_TH1] = y[X_TH];
  out[O_TH2] = y[X_TH + 1];
  out[O_TH3] = y[X_TH + 2];
  out[O_GAMMA] = coning_flex_gamma(p, y);
  out[O_CONE] = hypot(y[X_TH], y[X_TH + 1]);
  out[O_XI] = p->i_xi >= 0 ? y[p->i_xi] : 0.0;
  out[O_PHID] = y[p->nq + X_PHI];
  out[O_TAU] = coning_flex_tau(p, y);
  double F[3] = {0, 0, 0}, M[3] = {0, 0, 0};
  if (p->napp > 0) {
    coning_flex_accel(p, sy, t, y, sy->acc);
    coning_flex_base_loads(p, sy, 0, y, sy->acc, F, M);
  }
  for (int c = 0; c < 3; c++) {
    out[O_F1 + c] = F[c];
    out[O_M1 + c] = M[c];
  }
  for (size_t k = 0; k < CONING_FLEX_NOUT_ETA; k++)
    out[O_ETA + k] = k < p->nmodes ? y[p->i_eta + k] : 0.0;
}

const char *coning_flex_coord_name(const coning_flex_params *p, size_t i,
                                   char *buf, size_t len)
{
  static const char *const base[] = {"phi", "theta1", "theta2", "theta3"};
  if (i < 4)
    snprintf(buf, len, "%s", base[i]);
  else if ((int)i == p->i_xi)
    snprintf(buf, len, "xi");
  else
    snprintf(buf, len, "eta%zu", i - p->i_eta + 1);
  return buf;
}

static const char *state_name(const void *vp, size_t i)
{
  const P_t *p = vp;
  /* fixed names for the first coordinates; others "y[i]" */
  static const char *const pos[] = {"phi", "theta1", "theta2", "theta3"};
  static const char *const vel[] = {"phi_dot", "theta1_dot", "theta2_dot",
                                    "theta3_dot"};
  if (i < 4) return pos[i];
  if ((int)i == p->i_xi) return "xi";
  if (i >= p->nq && i < p->nq + 4) return vel[i - p->nq];
  if (p->i_xi >= 0 && i == p->nq + (size_t)p->i_xi) return "xi_dot";
  if (p->nc && i == p->i_z) return "z1 (controller)";
  if (p->nc && i == p->i_z + 1) return "z2 (controller)";
  if (p->nc && i == p->i_z + 2) return "z3 (controller)";
  if (p->nh && i == p->i_hold) return "theta3_held";
  if (i == p->i_jet) return "jet_on";
  return NULL;
}

static double next_event(const void *vp, const void *ws, double t)
{
  const P_t *p = vp;
  (void)ws; /* sampling instants and pulse edges are fixed times */
  const double tie = 1e-12 * fmax(1.0, fabs(t));
  double te = INFINITY;
  if (p->sampled) {
    const double k = floor((t + tie) / p->dt_hold) + 1.0;
    te = k * p->dt_hold;
  }
  if (p->jet_force > 0.0 && p->jet_width > 0.0 && p->jet_count > 0) {
    double u = (t + tie - p->jet_start) / p->jet_interval;
    double k = u < 0 ? 0.0 : floor(u);
    for (int r = 0; r < 2; r++, k += 1.0) {
      if (k >= p->jet_count) break;
      const double on = p->jet_start + k * p->jet_interval;
      const double off = on + p->jet_width;
      if (on > t + tie) {
        te = fmin(te, on);
        break;
      }
      if (off > t + tie) {
        te = fmin(te, off);
        break;
      }
    }
  }
  return te;
}

static int apply_event(const void *vp, void *ws, double t, double y[],
                       coning_err *err)
{
  const P_t *p = vp;
  (void)ws, (void)err; /* the held values and the jet flag live in y */
  const double tie = 1e-9 * fmax(1.0, fabs(t));
  if (p->sampled) {
    const double k = floor(t / p->dt_hold + 0.5);
    if (fabs(t - k * p->dt_hold) <= tie) { /* Eq. (14): theta_p = theta3(t_n) */
      y[p->i_hold] = y[X_TH + 2];
      if (p->nh == 2) y[p->i_hold + 1] = y[p->nq + X_TH + 2];
    }
  }
  y[p->i_jet] = jet_on(p, t);
  return CONING_OK;
}

const coning_model coning_model_flexible_dualspin = {
    .name = "flexible_dualspin",
    .cite = "002 Eqs. (6)-(14), Table 1",
    .doc = "dual-spin vehicle, flexible appendages in hybrid coordinates, "
           "nutation damper, despin control (Gale & Likins)",
    .params = params,
    .nparams = CONING_COUNT(params),
    .derived = derived,
    .nderived = CONING_COUNT(derived),
    .outputs = outputs,
    .noutputs = NOUT,
    .params_size = sizeof(P_t),
    .dim = dim,
    .derive = derive,
    .ws_alloc = ws_alloc,
    .ws_free = ws_free,
    .init = init,
    .rhs = rhs,
    .jac = jac,
    .output = output,
    .state_name = state_name,
    .next_event = next_event,
    .apply_event = apply_event,
    .steady = coning_flex_steady,
    .cone_output = O_CONE,
    .phase_output = O_TH1,
    .plot_outputs = plot_outputs,
    /* linearised about the nominal spin (Eqs. 6-9) */
    .cone_valid_max = 30.0 * M_PI / 180.0,
};
