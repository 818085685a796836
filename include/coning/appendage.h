/* coning/appendage.h -- flexible appendages in truncated modal coordinates
 * for the hybrid-coordinate equations of seed 002 (Gale & Likins), and the
 * simplified gyrostat-with-appendage model of its Eqs. (15)-(24).
 *
 * An appendage is n rigid sub-bodies attached at the point Q of the platform
 * B. Sub-body i has mass m_i, a 3x3 inertia J_i about its own mass centre
 * Q^i, and its undeformed position r^i (Q to Q^i), all in the B basis. Its
 * small deformation q = [u^1 beta^1 u^2 beta^2 ... u^n beta^n] (002 Eq. 5;
 * u^i translation, beta^i rotation of sub-body i) is truncated to N modes,
 * q = Phi eta, with Phi (6n x N) normalised so that Phi^T M Phi = E, where
 * M = diag(m_1 E, J_1, ..., m_n E, J_n) (002 Nomenclature). Each mode has a
 * fixed-base frequency sigma_k and damping ratio delta_k (Eq. 7).
 *
 * Units: SI throughout. With Phi^T M Phi = E the modal coordinate eta has
 * units sqrt(kg) m; a translation row of Phi is in 1/sqrt(kg), a rotation
 * row in 1/(sqrt(kg) m).
 *
 * The modal integrals Eqs. (6), (7), (9) need are computed once, by
 * coning_appendage_finish() (the loaders and generators call it):
 *   P = Sigma_EO^T M Phi            = sum_i m_i Phi_u^i             (3 x N)
 *   H = (Sigma_EO^T r~ + Sigma_OE^T) M Phi
 *     = sum_i (m_i r~^i Phi_u^i + J_i Phi_beta^i)                   (3 x N)
 * where Phi_u^i, Phi_beta^i are the 3 x N translation and rotation rows of
 * sub-body i. In Eq. (6) the coefficient of eta-dd is then R~ P + H (R = O
 * to Q); in Eq. (7) the coefficient of theta-dd is -(R~ P + H)^T (the two
 * are transposes: A of Eq. 2 is symmetric); the Eq. (6) force term is
 * -F~ P eta / Mtot, the Eq. (7) force term -P^T (F - m E^1 xi-dd)/Mtot and
 * the Eq. (9) coupling -m E^1T P eta-dd / Mtot. P and H are the modal
 * linear and angular momentum coefficients of the appendage about Q.
 *
 * Sources of appendage data:
 *  - a modal-data file (YAML, docs/appendage-format.md): either the
 *    sub-bodies and mode-shape columns, or the modal integrals directly
 *    (then n = 0 and phi == NULL), or a `cantilever:` generator section;
 *  - coning_appendage_cantilever(): a lumped-mass cantilever beam (bending
 *    in two planes, torsion, axial) reduced to N modes by the generalised
 *    symmetric eigenproblem K q = w^2 M q (LAPACKE dsygv);
 *  - coning_appendage_baseline(): the documented representative baseline
 *    appendage of 002 Table 1 (26 sub-bodies, 3 modes at 2.0/2.0/2.1 Hz).
 *    The paper publishes no mode shapes: ours is a uniform mast with a tip
 *    reflector whose transverse inertia about Q matches the simplified
 *    model's mu r3^2 (docs/flexible-simplified.md).
 *
 * Thread safety: loaded modal data are immutable and shared by any number of
 * threads; loading uses the (thread-safe) units system. */
#ifndef CONING_APPENDAGE_H
#define CONING_APPENDAGE_H

#include <stddef.h>
#include <stdio.h>
#include "coning/deck.h"
#include "coning/err.h"
#include "coning/model.h"
#include "coning/units.h"

#ifdef __cplusplus
extern "C" {
#endif

enum {
  CONING_APPENDAGE_LABEL = 24, /* bytes per mode label */
  CONING_APPENDAGE_MAX_BODIES = 10000,
  CONING_APPENDAGE_MAX_MODES = 64
};

/* An appendage. Allocated whole by coning_appendage_alloc(); the arrays
 * belong to it. Read-only after coning_appendage_finish() (share it between
 * threads freely). Row-major everywhere. */
typedef struct {
  char name[64]; /* from the file's `name:` or the generator */
  size_t n;      /* sub-bodies (0: modal-integrals-only data) */
  size_t nmodes; /* N, retained modes */
  /* ---- per sub-body (NULL when n == 0) ---- */
  double *mass;    /* m_i, kg                                  [n]     */
  double *inertia; /* J_i about Q^i, B basis, kg m^2           [n*9]   */
  double *r;       /* r^i, Q to Q^i, B basis, m                [n*3]   */
  double *phi;     /* Phi, row 6i+a: u_a^i, 6i+3+a: beta_a^i   [6n*N]  */
  /* ---- per mode ---- */
  double *sigma; /* fixed-base frequency sigma_k, rad/s (ascending) [N] */
  double *delta; /* modal damping ratio delta_k                      [N] */
  char *labels;  /* N labels of CONING_APPENDAGE_LABEL bytes
                    ("bend_1", "bend_2", "torsion", "axial", "rot_3" ...) */
  /* ---- modal integrals (coning_appendage_finish) ---- */
  double *P; /* 3 x N, sqrt(kg)    (linear momentum per eta-dot)   */
  double *H; /* 3 x N, sqrt(kg) m  (angular momentum about Q)      */
  /* ---- rigid properties of the undeformed appendage ---- */
  double mass_total;      /* sum m_i, kg */
  double first_moment[3]; /* sum m_i r^i, kg m (mass centre = this/mass) */
  double inertia_Q[9];    /* sum J_i + m_i (|r^i|^2 E - r^i r^iT), about Q */
  /* ---- pointing sub-body (antenna pointing error gamma, base loads) ---- */
  size_t point_body;  /* 0-based sub-body index (default n-1, the tip) */
  double point_r[3];  /* its r^i, m */
  double *point_u;    /* its 3 x N translation rows of Phi  [3*N] */
  double *point_beta; /* its 3 x N rotation rows of Phi     [3*N] */
  /* ---- bookkeeping ---- */
  double ortho_err; /* max |Phi^T M Phi - E| found by finish() (0 if n=0) */
  char source[256]; /* "file.yaml", "cantilever", "builtin:baseline" */
} coning_appendage;

/* Allocate an appendage of n sub-bodies (n may be 0) and N modes, arrays
 * zeroed, inertias zero, point_body = n-1. NULL with err on bad sizes or
 * no memory. */
coning_appendage *coning_appendage_alloc(size_t n, size_t nmodes,
                                         coning_err *err);
void coning_appendage_free(coning_appendage *a); /* accepts NULL */
/* Deep copy. */
coning_appendage *coning_appendage_clone(const coning_appendage *a,
                                         coning_err *err);

/* Label of mode k (0-based). */
const char *coning_appendage_label(const coning_appendage *a, size_t k);

/* Check the data (positive masses, symmetric positive semi-definite J_i,
 * sigma > 0 ascending, delta in [0, 1), Phi^T M Phi = E to tol (0: the
 * default 1e-6) -- failures name sub-body/mode) and compute P, H, the rigid
 * properties, the pointing rows and default labels. With n == 0 only P, H,
 * rigid properties and sigma/delta are checked (the caller filled them). */
int coning_appendage_finish(coning_appendage *a, double tol, coning_err *err);

/* Load a modal-data file (docs/appendage-format.md). A relative path is
 * resolved against the directory of relative_to (e.g. the deck file) when
 * that is non-NULL, else against the working directory. The name
 * "builtin:baseline" gives coning_appendage_baseline(), "builtin:calibrated"
 * coning_appendage_calibrated(), and
 * "builtin:particle:MU:R3:SIGMA[:DELTA]" (SI numbers) the simplified
 * model's appendage: one particle MU at [0 0 R3], modes u1, u2 at SIGMA,
 * Phi = 1/sqrt(MU). u is the units system for the file's `units:` (a file
 * or builtin name that needs none may pass NULL). Errors name
 * file:line:col and what was expected. */
int coning_appendage_load(coning_appendage **out, const char *path,
                          const char *relative_to, const coning_units *u,
                          coning_err *err);
/* The same, from a map node of an already loaded deck (an inline
 * `appendage:` section). */
int coning_appendage_from_node(coning_appendage **out, const coning_deck *d,
                               const coning_node *map, const coning_units *u,
                               coning_err *err);

/* Write a in the explicit modal-data format (SI numbers, %.17g), which
 * coning_appendage_load reads back exactly for masses, positions and
 * inertias and to a few ulps for the (renormalised) shapes. */
int coning_appendage_write(const coning_appendage *a, FILE *f, coning_err *err);

/* ---- lumped-mass cantilever generator ------------------------------------
 * A straight uniform beam of length L and mass m along B axis `axis`, its
 * root clamped at r0 (from Q), cut into n equal rigid segments; sub-body i
 * is segment i, its mass centre at r0 + (i + 1/2) L/n along the axis, mass
 * m/n, inertia about its centre m/n (l^2/12 + rho_t^2) transverse and
 * m/n rho_a^2 axial (l = L/n), so that the mass, mass centre and transverse
 * inertia of the beam are exact for every n. Neighbouring sub-body centres
 * are joined by Euler-Bernoulli 3-D beam elements (the first, of length
 * l/2, to the clamp). An optional rigid tip body is fixed to the last
 * sub-body at tip_offset beyond the beam end. Local beam frame x = axis,
 * (y, z) = the next two B axes in cyclic order (axis 3: y = b1, z = b2).
 * EI_z resists deflection along y, EI_y deflection along z (flexural
 * rigidities about the local axes). The 6n x 6n K and M are assembled,
 * K q = w^2 M q is solved by dsygv on each block of K's sparsity graph
 * (axial, torsion, the two bending planes), the N lowest modes kept and
 * their frequencies refined by Rayleigh quotients; degenerate pairs
 * (EI_y == EI_z) are rotated to align with B directions 1, 2, 3 in order,
 * and each mode's sign fixed so its largest tip translation (torsion: tip
 * rotation) is positive. Rounding grows with n (the segments' rotary
 * inertia ~ n^-3): frequencies to ~1e-12 at n = 26, ~1e-8 at n = 200,
 * ~1e-7 at n = 400 (the maximum; 10 s). */
typedef struct {
  size_t n;          /* sub-bodies, >= 1 (paper: 26) */
  size_t nmodes;     /* N modes kept, 1..min(6n, CONING_APPENDAGE_MAX_MODES) */
  int axis;          /* beam axis in B: 1, 2 or 3 */
  double r0[3];      /* root position from Q, m */
  double length;     /* L, m */
  double mass;       /* beam mass m (without tip body), kg */
  double EI_y, EI_z; /* flexural rigidities, N m^2 */
  double GJ;         /* torsional rigidity, N m^2 */
  double EA;         /* axial rigidity, N (NAN: 1e4 max(EI)/L^2) */
  double rho_a;      /* section radius of gyration about the axis, m (> 0) */
  double rho_t;      /* about the transverse axes, m (NAN: rho_a/sqrt 2) */
  double tip_mass;   /* rigid tip body mass, kg (0: none) */
  double tip_J_axial, tip_J_trans; /* its inertias about its centre, kg m^2
                                      (tip_J_trans: about local y) */
  double tip_J_trans2; /* about local z (NAN: tip_J_trans, an axisymmetric
                          tip body); a flat reflector in the local y-z
                          plane has tip_J_axial = tip_J_trans + tip_J_trans2 */
  double tip_offset;   /* its centre beyond the beam end, m */
  /* Elastic (shear-centre) axis offset from the mass axis along local y, m
   * (0: coincident). The sub-bodies stay on the mass axis r0 + x e_axis;
   * the beam elements join points ea_offset to the side, so bending along
   * local z couples with torsion (the classic bending-torsion coupling of
   * a section whose mass centre lies off its elastic axis) without any
   * product of inertia. The tune_* rescaling is then iterated. */
  double ea_offset;
  double delta; /* modal damping ratio of every mode */
  /* Optional tuning (NAN: off): rescale EI_z, EI_y, GJ so that the first
   * mode deflecting along y, along z and the first torsion mode have these
   * fixed-base frequencies, rad/s. */
  double tune_y, tune_z, tune_torsion;
  char name[64];
} coning_cantilever;

/* Defaults: n = 10, nmodes = 3, axis = 3, r0 = 0, EA = rho_t = NAN, no
 * tip (tip_J_trans2 = NAN), delta = 0, no tuning; length, mass, EI_y, EI_z,
 * GJ, rho_a = NAN (required). */
void coning_cantilever_defaults(coning_cantilever *c);
int coning_appendage_cantilever(coning_appendage **out,
                                const coning_cantilever *c, coning_err *err);
/* Assemble only (for tests and for users who want the discrete model):
 * K and M, each 6n x 6n row-major, caller-allocated (36 n^2 doubles). */
int coning_cantilever_assemble(const coning_cantilever *c, double *K, double *M,
                               coning_err *err);

/* The representative baseline appendage of 002 Table 1 (26 sub-bodies,
 * 26.9 slug, sigma = 2.0, 2.0, 2.1 Hz, delta = 0.01, transverse inertia
 * about Q = mu r3^2 of CONING_FLEX_MU_R3SQ), and its generator inputs. */
void coning_cantilever_baseline(coning_cantilever *c);
int coning_appendage_baseline(coning_appendage **out, coning_err *err);

/* `builtin:calibrated`: the baseline's mast and 20-slug reflector with the
 * mast length, the reflector's axial inertia J_axial and its split
 * s = J_2/J_axial (a flat plate normal to b3, J_1 = (1 - s) J_axial about
 * b1, J_2 = s J_axial about b2) fitted so that the Table 1 vehicle's
 * spinning appendage frequencies are Table 3's 2.67, 3.01, 19.42 Hz
 * (docs/flexible.md). _set() builds the generator input for any
 * (length m, J_axial kg m^2, s): the calibration's free parameters. */
void coning_cantilever_calibrated_set(coning_cantilever *c, double length,
                                      double J_axial, double s);
void coning_cantilever_calibrated(coning_cantilever *c);
int coning_appendage_calibrated(coning_appendage **out, coning_err *err);

/* ---- the model `flex_appendage`: one appendage on a fixed base ----------
 * Eq. (7) with theta = 0, F = 0, lambda = 0: eta_k'' + 2 delta_k sigma_k
 * eta_k' + sigma_k^2 eta_k = 0 for the N retained modes of the appendage
 * named by `appendage` (a modal-data file, resolved against the working
 * directory, or a builtin name). It exists so that appendage data -- read
 * from a file or generated for a cantilever -- can be inspected from the
 * CLI (analysis `appendage_modes`, src/analysis/flex/appendage_modes.c)
 * and its free vibration simulated (`simulate`). */
enum { CONING_APPENDAGE_SRC = 256 };
typedef struct {
  char src[CONING_APPENDAGE_SRC]; /* file name or builtin:... */
  double delta_set;               /* override of every delta_k (NAN: data) */
  double eta0[CONING_APPENDAGE_MAX_MODES], deta0[CONING_APPENDAGE_MAX_MODES];
  size_t eta0_n, deta0_n; /* initial eta (sqrt(kg) m) and rates */
  /* derived */
  const coning_appendage *app; /* loaded by derive(): the case's store */
  double delta[CONING_APPENDAGE_MAX_MODES]; /* delta_k in use (delta_set
                                               applied) */
  double nmodes_d;                          /* N, for the summary */
  double E0;                                /* initial energy, J */
} coning_appendage_fixed_params;

extern const coning_model coning_model_flex_appendage;

/* ---- simplified model, 002 Eqs. (15)-(24) --------------------------------
 * Massless platform, symmetric rotor (axial inertia g, spin Omega), one
 * particle mu on a massless cantilever at r = [0 0 r3] from the system
 * mass centre, transverse stiffness kappa, sigma0^2 = kappa/mu. With
 * theta = theta1 + i theta2, u = u1 + i u2 and s = i w, the characteristic
 * equation (20) becomes the real cubic (22) in V = w/sigma0:
 *   V^3 - p j V^2 - j V + p j = 0,
 *   p = g Omega/(I sigma0),  j = I/(I - mu r3^2)                (21)
 * Its three roots are real for j > 1 (proof in docs/flexible-simplified.md).
 * V > 0 is a whirl in the sense of the rotor spin. */

/* The model `flex_appendage_simplified` (src/models/
 * flex_appendage_simplified.c): Eqs. (15)-(18) with w = u/r3, which
 * depend on mu and r3 only through mu r3^2. */
typedef struct {
  double I;       /* transverse inertia of the whole system, kg m^2 */
  double g;       /* rotor axial inertia (script G), kg m^2 */
  double Omega;   /* rotor spin relative to the platform, rad/s */
  double sigma0;  /* fixed-base appendage frequency (kappa/mu)^1/2, rad/s */
  double mu_r3sq; /* mu r3^2, kg m^2 (default the Table 2 reconstruction) */
  double r3;      /* particle distance, m (only scales the u outputs) */
  double th0[2], dth0[2], w0[2],
      dw0[2]; /* initial theta, theta', u/r3, rates */
  /* derived */
  double p, j; /* Eq. (21) */
  double V[3]; /* roots of Eq. (22), ascending */
  double c;    /* mu r3^2 alias, kg m^2 */
  double E0;   /* initial energy (conserved), J */
} coning_flex_simple_params;

extern const coning_model coning_model_flex_appendage_simplified;
/* Conserved energy of Eqs. (15)-(18) at state y (8: theta1, theta2, w1, w2
 * and their rates), J. */
double coning_flex_simple_energy(const coning_flex_simple_params *p,
                                 const double y[8]);

/* mu r3^2 of the baseline as reconstructed from Table 2 (V2 = -1.637 with
 * p from Table 1 and sigma0 = 12.57 rad/s): 1197.2 slug ft^2, in kg m^2. */
#define CONING_FLEX_MU_R3SQ_SLUGFT2 1197.2052931399185
#define CONING_SLUG_FT2             1.3558179483314004 /* kg m^2 per slug ft^2 */

/* The three real roots of Eq. (22), ascending (GSL gsl_poly_complex_solve,
 * imaginary parts checked against the root scale and dropped, each root
 * polished by Newton's method). CONING_ENUMERIC if a root is not real. */
int coning_flex_cubic_roots(double p, double j, double V[3], coning_err *err);
/* The same roots by the trigonometric (Viete) formula, a second method. */
int coning_flex_cubic_roots_viete(double p, double j, double V[3],
                                  coning_err *err);
/* Eq. (23) as reconstructed (the quadratic left after dividing out the
 * coning root V = p): V = -(p/2)(1-j) +- (1/2) sqrt(p^2 (1-j)^2 -
 * 4 [p^2 (1-j) - j]); Vq[0] the minus, Vq[1] the plus sign. */
void coning_flex_approx23(double p, double j, double Vq[2]);
/* Eq. (24): V ~ (p/2)(j-1) +- sqrt(j) (sign of the first term corrected to
 * agree with Eq. 23), and the cruder V ~ +- sqrt(j). */
void coning_flex_approx24(double p, double j, double Vq[2], double Vs[2]);
/* j with V a root for this p: j = V^3/(p V^2 + V - p). */
double coning_flex_j_from_root(double p, double V);

/* ---- sign check of the despin law, 002 Eqs. (10), (12)-(13) --------------
 * Rigid single-axis loop: the third row of Eq. (6) with T = 0 and Eq. (8)
 * give (I33 - g) theta3'' = -tau (tau acts on the rotor, -tau on B). With
 * Eq. (12), tau s D(s) = K_c N(s) eps, D = s^2/w_p^2 + 2 d_p s/w_p + 1,
 * N = s^2/w_z^2 + 2 d_z s/w_z + 1, the closed loop is
 *   J s^3 D(s) + sgn K_c N(s) = 0,   J = I33 - g,
 * sgn = +1 for eps = theta3 - theta_c (the sign Eq. 10 implies), -1 for
 * Eq. (13) as printed (eps = theta_c - theta3). The five roots (re, im),
 * sorted by decreasing real part. */
int coning_flex_despin_roots(double J, double K_c, double w_p, double d_p,
                             double w_z, double d_z, int sgn, double re[5],
                             double im[5], coning_err *err);
/* The lead frequency w_z at which the rigid loop (sgn = +1) loses
 * stability (bisection on the largest real part over [w_lo, w_hi], which
 * must bracket the change), rad/s. */
int coning_flex_despin_lead_limit(double J, double K_c, double w_p, double d_p,
                                  double d_z, double w_lo, double w_hi,
                                  double *w_z, coning_err *err);

#ifdef __cplusplus
}
#endif
#endif
