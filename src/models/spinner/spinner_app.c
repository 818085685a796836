/* spinner_app.c -- an appendage's modal data (coning-appendage-1, forms 1
 * and 3) turned into the particle clusters of the nonlinear spinner
 * (docs/spinner.md 5.7). Each sub-body j (mass m_j, inertia J_j about its
 * reference point, position r_j from Q) becomes one particle if J_j = 0,
 * else six of mass m_j/6 at +-d_k e'_k on J_j's principal axes with
 * d_k = sqrt(3 S_k/m_j), S_k = (J_a + J_b - J_k)/2 the second moment along
 * e'_k: the cluster has the sub-body's mass, mass centre and inertia
 * exactly. Particle p at offset d_p moves by Psi_p eta,
 * Psi_p = Phi_u^j - d~_p Phi_beta^j (the sub-body's small rigid
 * displacement u + beta x d_p), so sum_p m_p Psi_p^T Psi_p = Phi^T M Phi =
 * E and the modal integrals P and H of seed 002 are reproduced.
 *
 * Foreshortening (the centrifugal stiffening on a spinning carrier): when
 * the reference points lie on a ray from Q, in order (a chain: the
 * cantilever generator's output, or a form-1 file so ordered), reference
 * point j is pulled in along the ray e_x by (eta^T D_j eta)/2 with
 *   D_j = sum_{i<j} l_i B_i^T B_i + (x_j - b_{j-1}) B_j^T B_j,
 * B_i = (E - e_x e_x^T) Phi_beta^i the bending slopes, l_i = b_i - b_{i-1}
 * the segment of sub-body i between the midpoints b_i = (x_i + x_{i+1})/2
 * (b_0: the first segment mirrored about x_1, not before Q): the midpoint
 * rule for half the integral of the squared slope from the root
 * (docs/spinner.md 5.7). Not a chain: D = 0 (no stiffening; refused on a
 * rotor by derive()). */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_eigen.h>
#include "coning/appendage.h"
#include "spinner_impl.h"

void coning_spinner_app_data_free(void *vd)
{
  coning_spinner_app_data *d = vd;
  if (!d) return;
  free(d->pm), free(d->pr), free(d->psi), free(d->pbody), free(d->D);
  free(d);
}

/* Principal moments and axes (columns of V) of the symmetric J. */
static int principal(const double J[9], double l[3], double V[9])
{
  double A[9];
  memcpy(A, J, sizeof A);
  gsl_matrix_view Av = gsl_matrix_view_array(A, 3, 3);
  gsl_matrix_view Vv = gsl_matrix_view_array(V, 3, 3);
  gsl_vector_view lv = gsl_vector_view_array(l, 3);
  gsl_eigen_symmv_workspace *w = gsl_eigen_symmv_alloc(3);
  if (!w) return -1;
  int st = gsl_eigen_symmv(&Av.matrix, &lv.vector, &Vv.matrix, w);
  gsl_eigen_symmv_free(w);
  return st;
}

coning_spinner_app_data *coning_spinner_app_build(const void *vapp,
                                                  size_t nmodes_max,
                                                  const char *key,
                                                  coning_err *err)
{
  const coning_appendage *a = vapp;
  if (a->n == 0 || !a->phi) {
    coning_errk(err, CONING_EINPUT, key,
                "%s holds modal integrals only (form 2 of "
                "docs/appendage-format.md): the nonlinear spinner needs the "
                "sub-bodies and mode shapes (form 1) or a cantilever "
                "generator (form 3), from which it builds the appendage's "
                "exact kinematics (the integrals P, H fix only its "
                "linearisation); form-2 data stay usable by the linear "
                "flexible models (flexible_dualspin)",
                a->source);
    return NULL;
  }
  const size_t n = a->n, N = a->nmodes;
  if (N > nmodes_max) {
    coning_errk(err, CONING_EINPUT, key,
                "%s has %zu modes; the spinner keeps at most %zu per "
                "appendage",
                a->source, N, nmodes_max);
    return NULL;
  }
  /* particles: one per sub-body without inertia, six otherwise */
  size_t np = 0;
  for (size_t j = 0; j < n; j++) {
    const double *J = a->inertia + 9 * j;
    double s = 0.0;
    for (int k = 0; k < 9; k++)
      s += fabs(J[k]);
    np += s > 0.0 ? 6 : 1;
  }
  coning_spinner_app_data *d = calloc(1, sizeof *d);
  if (d) {
    d->pm = calloc(np, sizeof *d->pm);
    d->pr = calloc(3 * np, sizeof *d->pr);
    d->psi = calloc(3 * N * np + 1, sizeof *d->psi);
    d->pbody = calloc(np, sizeof *d->pbody);
  }
  if (!d || !d->pm || !d->pr || !d->psi || !d->pbody) {
    coning_spinner_app_data_free(d);
    coning_errf(err, CONING_ENOMEM, "%s: out of memory", key);
    return NULL;
  }
  d->npart = np, d->nbody = n, d->nmodes = N;
  snprintf(d->source, sizeof d->source, "%s", a->source);
  for (size_t k = 0; k < N; k++) {
    d->sigma[k] = a->sigma[k];
    d->delta[k] = a->delta[k];
  }
  d->mass = a->mass_total;
  memcpy(d->first_moment, a->first_moment, sizeof d->first_moment);
  memcpy(d->inertia_Q, a->inertia_Q, sizeof d->inertia_Q);
  size_t p = 0;
  for (size_t j = 0; j < n; j++) {
    const double m = a->mass[j], *J = a->inertia + 9 * j, *r = a->r + 3 * j;
    const double *ph = a->phi + 6 * j * N; /* rows 6j..6j+5, N columns */
    double s = 0.0;
    for (int k = 0; k < 9; k++)
      s += fabs(J[k]);
    double off[6][3];
    size_t npj = 1;
    memset(off, 0, sizeof off);
    if (s > 0.0) {
      double l[3], V[9];
      if (principal(J, l, V)) {
        coning_spinner_app_data_free(d);
        coning_errk(err, CONING_ENUMERIC, key,
                    "%s: sub-body %zu: inertia eigenvalues failed", a->source,
                    j + 1);
        return NULL;
      }
      npj = 6;
      for (int k = 0; k < 3; k++) {
        /* S_k >= 0 is the triangle inequality the loader checked */
        const double Sk =
            fmax(0.0, 0.5 * (l[(k + 1) % 3] + l[(k + 2) % 3] - l[k]));
        const double dk = sqrt(3.0 * Sk / m);
        for (int c = 0; c < 3; c++) {
          off[2 * k][c] = dk * V[3 * c + k];
          off[2 * k + 1][c] = -dk * V[3 * c + k];
        }
      }
    }
    for (size_t q = 0; q < npj; q++, p++) {
      d->pm[p] = m / (double)npj;
      d->pbody[p] = j;
      for (int c = 0; c < 3; c++)
        d->pr[3 * p + c] = r[c] + off[q][c];
      /* Psi = Phi_u - d~ Phi_beta: row c = u_c - (d x beta)_c */
      const double *dp = off[q];
      for (size_t k = 0; k < N; k++) {
        const double u0 = ph[0 * N + k], u1 = ph[1 * N + k], u2 = ph[2 * N + k];
        const double b0 = ph[3 * N + k], b1 = ph[4 * N + k], b2 = ph[5 * N + k];
        d->psi[p * 3 * N + 0 * N + k] = u0 - (dp[1] * b2 - dp[2] * b1);
        d->psi[p * 3 * N + 1 * N + k] = u1 - (dp[2] * b0 - dp[0] * b2);
        d->psi[p * 3 * N + 2 * N + k] = u2 - (dp[0] * b1 - dp[1] * b0);
      }
    }
  }
  /* a chain: every reference point on one ray from Q, in increasing order */
  double ex[3] = {0, 0, 0}, x_prev = 0.0;
  int chain = 1;
  for (size_t j = 0; j < n && chain; j++) {
    const double *r = a->r + 3 * j,
                 x = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
    if (!(x > x_prev * (1 + 1e-12)) || x == 0.0) {
      chain = 0;
      break;
    }
    if (j == 0)
      for (int c = 0; c < 3; c++)
        ex[c] = r[c] / x;
    const double perp2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2] -
                         pow(r[0] * ex[0] + r[1] * ex[1] + r[2] * ex[2], 2);
    if (perp2 > 1e-18 * x * x) chain = 0; /* off the ray (to rounding) */
    x_prev = x;
  }
  d->chain = chain;
  memcpy(d->ex, ex, sizeof ex);
  if (!chain) return d;
  if (!(d->D = calloc(n * N * N + 1, sizeof *d->D))) {
    coning_spinner_app_data_free(d);
    coning_errf(err, CONING_ENOMEM, "%s: out of memory", key);
    return NULL;
  }
  /* B_j^T B_j with B_j = (E - ex ex^T) Phi_beta^j, accumulated along the
   * chain with the midpoint segments */
  double *BB = malloc(N * N * sizeof *BB), *acc = calloc(N * N, sizeof *acc);
  if (!BB || !acc) {
    free(BB), free(acc);
    coning_spinner_app_data_free(d);
    coning_errf(err, CONING_ENOMEM, "%s: out of memory", key);
    return NULL;
  }
  double b_prev = 0.0;
  for (size_t j = 0; j < n; j++) {
    const double *r = a->r + 3 * j;
    const double x = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
    if (j == 0 && n > 1) {
      const double *r2 = a->r + 3;
      const double x2 = sqrt(r2[0] * r2[0] + r2[1] * r2[1] + r2[2] * r2[2]);
      b_prev = fmax(0.0, x - 0.5 * (x2 - x));
    }
    const double *ph = a->phi + 6 * j * N;
    for (size_t k = 0; k < N; k++)
      for (size_t l = 0; l < N; l++) {
        const double bk[3] = {ph[3 * N + k], ph[4 * N + k], ph[5 * N + k]};
        const double bl[3] = {ph[3 * N + l], ph[4 * N + l], ph[5 * N + l]};
        const double ek = bk[0] * ex[0] + bk[1] * ex[1] + bk[2] * ex[2];
        const double el = bl[0] * ex[0] + bl[1] * ex[1] + bl[2] * ex[2];
        BB[k * N + l] = bk[0] * bl[0] + bk[1] * bl[1] + bk[2] * bl[2] - ek * el;
      }
    /* D_j = acc + (x_j - b_{j-1}) B_j^T B_j; then acc += l_j B_j^T B_j */
    double *Dj = d->D + j * N * N;
    for (size_t k = 0; k < N * N; k++)
      Dj[k] = acc[k] + (x - b_prev) * BB[k];
    double b_next;
    if (j + 1 < n) {
      const double *r2 = a->r + 3 * (j + 1);
      b_next = 0.5 * (x + sqrt(r2[0] * r2[0] + r2[1] * r2[1] + r2[2] * r2[2]));
    } else {
      b_next = x + (x - b_prev);
    }
    for (size_t k = 0; k < N * N; k++)
      acc[k] += (b_next - b_prev) * BB[k];
    b_prev = b_next;
  }
  free(BB), free(acc);
  return d;
}
