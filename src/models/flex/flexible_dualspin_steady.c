/* src/models/flex/flexible_dualspin_steady.c -- the steady motion of the
 * seed 002 hybrid-coordinate model (flexible_dualspin.c) for
 * linear_stability.
 *
 * The model is linear (Eq. 2 with the control law): y' = S y + a + forcing,
 * a the commanded-attitude term of theta_c. The steady state solves S y =
 * -a on the coordinates kept (all but the jet flag): the minimum-norm
 * least-squares solution (GSL SVD), which puts theta3 at theta_c with the
 * rates and the other angles zero; zero when theta_c = 0. Forcing
 * (unbalance, jets, T_ext, F_ext) leaves the Jacobian as it is and is left
 * out (s->forced). With the sampled-data hold (Eq. 14) the steady motion is
 * periodic with the hold interval: Floquet, the held values kept as
 * coordinates, the reset at each sampling instant through the model's
 * event -- the monodromy `stability` builds as R e^{S dt}.
 *
 * Zero roots (as `stability`, docs/flexible.md): the rotor angle phi
 * (cyclic, a Jordan pair with its rate), theta1 and theta2 (the direction
 * of H: any fixed tilt of the whole is a steady motion), theta3 without
 * control. Natural sizes: 1/sqrt(A_ii) for each coordinate (its kinetic
 * energy then counts as |x/scale|^2), times the rigid coning frequency for
 * the rates; so the mode labels rank coordinates by energy, as
 * `stability`'s do.
 *
 * Energy sink of the nutation damper (references.md R11, seed 002
 * geometry: mass m at b along b3, moving along b1 on the despun platform,
 * nu = 0), per unit transverse-rate amplitude,
 *   D = c lambda^4 m^2 b^2 / (2 [(k - m lambda^2)^2 + c^2 lambda^2]),
 *   sigma = D H / (lambda I_t^2),  lambda = g Omega / I_t, H = g Omega,
 * I_t^2 = I11 I22 (appendages frozen). Mode splitting: Omega_c^2 = m b^2
 * lambda^2 / I_t, omega_d = (k/m)^1/2, zeta omega_d = c/(2m), detuning
 * |omega_d - |lambda||: Table 1's damper is tuned (r ~ 1), the case where
 * the estimate fails (R11: sigma 3.17e-2 against two split modes). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_linalg.h>
#include "coning/flex.h"

/* theta indices in x (coning/flex.h: x = [phi, theta1..3, xi, eta]) */
enum { X_PHI = 0, X_TH1, X_TH2, X_TH3 };

/* min-norm solution of S_kept y = -a_kept into y (n kept, row-major S of
 * side ns); 0 on success */
static int solve_steady(const double *S, const double *a, size_t ns, size_t n,
                        double *y)
{
  gsl_matrix *U = gsl_matrix_alloc(n, n), *V = gsl_matrix_alloc(n, n);
  gsl_vector *sv = gsl_vector_alloc(n), *b = gsl_vector_alloc(n);
  gsl_vector *x = gsl_vector_alloc(n);
  int rc = -1;
  if (!U || !V || !sv || !b || !x) goto out;
  for (size_t i = 0; i < n; i++) {
    gsl_vector_set(b, i, -a[i]);
    for (size_t j = 0; j < n; j++)
      gsl_matrix_set(U, i, j, S[i * ns + j]);
  }
  if (gsl_linalg_SV_decomp_jacobi(U, V, sv)) goto out;
  /* pseudo-inverse: singular values below 1e-12 of the largest are the
   * null directions (zero roots) and do not enter */
  const double smax = gsl_vector_get(sv, 0);
  for (size_t k = 0; k < n; k++)
    if (gsl_vector_get(sv, k) <= 1e-12 * smax) gsl_vector_set(sv, k, 0.0);
  if (gsl_linalg_SV_solve(U, V, sv, b, x)) goto out;
  for (size_t i = 0; i < n; i++)
    y[i] = gsl_vector_get(x, i);
  rc = 0;
out:
  gsl_matrix_free(U), gsl_matrix_free(V);
  gsl_vector_free(sv), gsl_vector_free(b), gsl_vector_free(x);
  return rc;
}

/* The energy split `stability` labels modes by (stability.c): for the
 * position part q of the eigenvector with root s,
 *   e_i = |s|^2 Re(conj(q_i) (A q)_i) + Re(conj(q_i) (K q)_i),
 * kinetic energy by momentum participation plus passive potential energy;
 * rates and controller states take no share of their own. */
static void energy(const void *vp, void *ws, const double *vr, const double *vi,
                   double sr, double si, double e[])
{
  const coning_flex_params *p = vp;
  const coning_flex_sys *sy = ws;
  const size_t nq = p->nq, n = p->nlin + (p->sampled ? p->nh : 0);
  const double l2 = sr * sr + si * si;
  for (size_t i = 0; i < n; i++)
    e[i] = 0.0;
  for (size_t i = 0; i < nq; i++) {
    double ar = 0, ai = 0, kr = 0, ki = 0;
    for (size_t j = 0; j < nq; j++) {
      ar += sy->A[i * nq + j] * vr[j], ai += sy->A[i * nq + j] * vi[j];
      kr += sy->K[i * nq + j] * vr[j], ki += sy->K[i * nq + j] * vi[j];
    }
    /* Re(conj(q_i) z) = q_r z_r + q_i z_i */
    e[i] = l2 * (vr[i] * ar + vi[i] * ai) + (vr[i] * kr + vi[i] * ki);
  }
}

/* Names of the kept coordinates: the model's where it has one, else the
 * modal coordinates and their rates (a const table: no formatting). */
#define E4(a) "eta" #a "1", "eta" #a "2", "eta" #a "3", "eta" #a "4"
#define D4(a)                                                                  \
  "eta" #a "1_dot", "eta" #a "2_dot", "eta" #a "3_dot", "eta" #a "4_dot"
static const char *const eta_pos[] = {"eta1", "eta2", "eta3", "eta4", "eta5",
                                      "eta6", "eta7", "eta8", "eta9", E4(1),
                                      E4(2),  E4(3),  E4(4),  E4(5)};
static const char *const eta_vel[] = {
    "eta1_dot", "eta2_dot", "eta3_dot", "eta4_dot", "eta5_dot",
    "eta6_dot", "eta7_dot", "eta8_dot", "eta9_dot", D4(1),
    D4(2),      D4(3),      D4(4),      D4(5)};
#undef E4
#undef D4

static const char *coord_name(const void *vp, size_t i)
{
  const coning_flex_params *p = vp;
  const char *nm = coning_model_flexible_dualspin.state_name(vp, i);
  if (nm) return nm;
  const size_t nq = p->nq, ne = sizeof eta_pos / sizeof *eta_pos;
  if (i >= p->i_eta && i < nq && i - p->i_eta < ne)
    return eta_pos[i - p->i_eta];
  if (i >= nq + p->i_eta && i < 2 * nq && i - nq - p->i_eta < ne)
    return eta_vel[i - nq - p->i_eta];
  return NULL;
}

int coning_flex_steady(const void *vp, void *ws, coning_steady *s,
                       coning_err *err)
{
  const coning_flex_params *p = vp;
  const coning_flex_sys *sy = ws;
  const size_t nq = p->nq, nk = p->nlin + (p->sampled ? p->nh : 0);
  if (!sy)
    return coning_errf(err, CONING_EINTERNAL,
                       "flexible_dualspin: steady motion without workspace");
  /* the steady state: zero unless theta_c is commanded */
  int anyaff = 0;
  for (size_t i = 0; i < nk; i++)
    anyaff |= sy->aff[i] != 0.0;
  if (anyaff && solve_steady(sy->S, sy->aff, p->nsim, nk, s->y))
    return coning_errf(err, CONING_ENUMERIC,
                       "flexible_dualspin: the steady state (theta_c) could "
                       "not be solved for");
  const double wref = p->nu_rigid > 0 ? p->nu_rigid : fabs(p->Omega);
  for (size_t i = 0; i < nk; i++) {
    int kind = CONING_COORD_OTHER, group = -1;
    double sc = 1.0;
    if (i < 2 * nq) {
      const size_t c = i % nq;
      const double a = sy->A[c * nq + c];
      sc = a > 0 ? 1.0 / sqrt(a) : 1.0;
      if (i >= nq) sc *= wref;
      group = (int)c;
      kind = c == X_PHI                 ? CONING_COORD_ROTOR
             : c == X_TH1 || c == X_TH2 ? CONING_COORD_NUTATION
             : c == X_TH3               ? CONING_COORD_CONTROL
             : (int)c == p->i_xi        ? CONING_COORD_DAMPER
                                        : CONING_COORD_FLEX;
    } else {
      /* controller states and held samples: the loop's own */
      const double a = sy->A[X_TH3 * nq + X_TH3];
      sc = a > 0 ? 1.0 / sqrt(a) : 1.0;
      kind = CONING_COORD_CONTROL;
    }
    coning_steady_keep(s, i, kind, sc, group);
  }
  coning_steady_null(s, "rotor angle phi (cyclic)")[X_PHI] = 1.0;
  coning_steady_null(s, "momentum direction (theta1)")[X_TH1] = 1.0;
  coning_steady_null(s, "momentum direction (theta2)")[X_TH2] = 1.0;
  if (p->control == CONING_FLEX_NOCTRL)
    coning_steady_null(s, "theta3 (no control)")[X_TH3] = 1.0;
  s->forced = p->unbalance > 0 || p->jet_force > 0 || p->T_ext[0] != 0 ||
              p->T_ext[1] != 0 || p->T_ext[2] != 0 || p->F_ext[0] != 0 ||
              p->F_ext[1] != 0 || p->F_ext[2] != 0;
  if (p->sampled && p->nh > 0) s->period = p->dt_hold;
  s->nutation = p->nu_rigid;
  s->energy = energy;
  s->name = coord_name;
  if (p->i_xi >= 0 && p->m_d > 0 && p->nu_rigid > 0) {
    const double It = sqrt(p->I11 * p->I22), l = p->nu_rigid;
    const double H = p->Gr * fabs(p->Omega), m = p->m_d, b = p->b_d;
    const double k = p->k_d, c = p->d_d, l2 = l * l;
    coning_sink *d = coning_steady_sink(s, "nutation damper");
    d->lambda = l;
    d->D = 0.5 * c * l2 * l2 * m * m * b * b /
           ((k - m * l2) * (k - m * l2) + c * c * l2);
    d->sigma = d->D * H / (l * It * It);
    const double wd = sqrt(k / m), zw = c / (2 * m), det = fabs(wd - l);
    d->r = (m * b * b * l2 / It) / (det * det + zw * zw);
  }
  snprintf(s->note, sizeof s->note,
           "inertial attitude angles (Eq. 1), rotor angle kept; %s%s",
           p->sampled && p->nh ? "sampled hold: Floquet over the hold "
                                 "interval"
                               : "continuous sensing",
           s->forced ? "; forcing (unbalance, jets, T, F) left out" : "");
  return CONING_OK;
}
