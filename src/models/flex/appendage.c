/* appendage.c: flexible appendages in truncated modal coordinates for the
 * hybrid-coordinate equations of seed 002 (Gale & Likins), Eqs. (5)-(9):
 * the appendage object, its checks and modal integrals (P, H of
 * include/coning/appendage.h) and the writer. The lumped-mass cantilever
 * generator and the Table 1 baselines are appendage_cantilever.c; the file
 * format is read in appendage_load.c and documented in
 * docs/appendage-format.md. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "coning/appendage.h"
#include "coning/limits.h"
#include "coning/linalg.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* ---- object -------------------------------------------------------------- */

coning_appendage *coning_appendage_alloc(size_t n, size_t nmodes,
                                         coning_err *err)
{
  if (nmodes < 1 || nmodes > CONING_APPENDAGE_MAX_MODES) {
    coning_errf(err, CONING_EINPUT,
                "appendage: expected 1 to %d modes, got %zu",
                CONING_APPENDAGE_MAX_MODES, nmodes);
    return NULL;
  }
  if (n > CONING_APPENDAGE_MAX_BODIES) {
    coning_errf(err, CONING_EINPUT,
                "appendage: expected at most %d sub-bodies, got %zu",
                CONING_APPENDAGE_MAX_BODIES, n);
    return NULL;
  }
  coning_appendage *a = calloc(1, sizeof *a);
  if (!a) goto nomem;
  a->n = n;
  a->nmodes = nmodes;
  a->point_body = n ? n - 1 : 0;
  if (n) {
    a->mass = calloc(n, sizeof *a->mass);
    a->inertia = calloc(9 * n, sizeof *a->inertia);
    a->r = calloc(3 * n, sizeof *a->r);
    a->phi = calloc(6 * n * nmodes, sizeof *a->phi);
    if (!a->mass || !a->inertia || !a->r || !a->phi) goto nomem;
  }
  a->sigma = calloc(nmodes, sizeof *a->sigma);
  a->delta = calloc(nmodes, sizeof *a->delta);
  a->labels = calloc(nmodes, CONING_APPENDAGE_LABEL);
  a->P = calloc(3 * nmodes, sizeof *a->P);
  a->H = calloc(3 * nmodes, sizeof *a->H);
  a->point_u = calloc(3 * nmodes, sizeof *a->point_u);
  a->point_beta = calloc(3 * nmodes, sizeof *a->point_beta);
  if (!a->sigma || !a->delta || !a->labels || !a->P || !a->H || !a->point_u ||
      !a->point_beta)
    goto nomem;
  return a;
nomem:
  coning_appendage_free(a);
  coning_errf(err, CONING_ENOMEM,
              "appendage: out of memory (%zu sub-bodies, "
              "%zu modes)",
              n, nmodes);
  return NULL;
}

void coning_appendage_free(coning_appendage *a)
{
  if (!a) return;
  free(a->mass);
  free(a->inertia);
  free(a->r);
  free(a->phi);
  free(a->sigma);
  free(a->delta);
  free(a->labels);
  free(a->P);
  free(a->H);
  free(a->point_u);
  free(a->point_beta);
  free(a);
}

coning_appendage *coning_appendage_clone(const coning_appendage *a,
                                         coning_err *err)
{
  coning_appendage *b = coning_appendage_alloc(a->n, a->nmodes, err);
  if (!b) return NULL;
  size_t n = a->n, N = a->nmodes;
  memcpy(b->name, a->name, sizeof b->name);
  memcpy(b->source, a->source, sizeof b->source);
  if (n) {
    memcpy(b->mass, a->mass, n * sizeof *b->mass);
    memcpy(b->inertia, a->inertia, 9 * n * sizeof *b->inertia);
    memcpy(b->r, a->r, 3 * n * sizeof *b->r);
    memcpy(b->phi, a->phi, 6 * n * N * sizeof *b->phi);
  }
  memcpy(b->sigma, a->sigma, N * sizeof *b->sigma);
  memcpy(b->delta, a->delta, N * sizeof *b->delta);
  memcpy(b->labels, a->labels, N * CONING_APPENDAGE_LABEL);
  memcpy(b->P, a->P, 3 * N * sizeof *b->P);
  memcpy(b->H, a->H, 3 * N * sizeof *b->H);
  memcpy(b->point_u, a->point_u, 3 * N * sizeof *b->point_u);
  memcpy(b->point_beta, a->point_beta, 3 * N * sizeof *b->point_beta);
  b->mass_total = a->mass_total;
  memcpy(b->first_moment, a->first_moment, sizeof b->first_moment);
  memcpy(b->inertia_Q, a->inertia_Q, sizeof b->inertia_Q);
  b->point_body = a->point_body;
  memcpy(b->point_r, a->point_r, sizeof b->point_r);
  b->ortho_err = a->ortho_err;
  return b;
}

const char *coning_appendage_label(const coning_appendage *a, size_t k)
{
  return k < a->nmodes ? a->labels + k * CONING_APPENDAGE_LABEL : "";
}

static char *label_at(coning_appendage *a, size_t k)
{
  return a->labels + k * CONING_APPENDAGE_LABEL;
}

/* Is the symmetric 3x3 J (row-major) positive semi-definite, to rounding?
 * All principal minors >= -eps scale^k (Sylvester for semi-definiteness). */
static int psd3(const double J[9])
{
  double s = fabs(J[0]) + fabs(J[4]) + fabs(J[8]);
  double e = 64 * DBL_EPSILON * s;
  if (J[0] < -e || J[4] < -e || J[8] < -e) return 0;
  double m01 = J[0] * J[4] - J[1] * J[3], m02 = J[0] * J[8] - J[2] * J[6],
         m12 = J[4] * J[8] - J[5] * J[7];
  if (m01 < -e * s || m02 < -e * s || m12 < -e * s) return 0;
  double det = J[0] * m12 - J[1] * (J[3] * J[8] - J[5] * J[6]) +
               J[2] * (J[3] * J[7] - J[4] * J[6]);
  return det >= -e * s * s;
}

/* Principal moments of the symmetric 3x3 J (closed form, trigonometric). */
static void eig3(const double J[9], double l[3])
{
  const double p1 = J[1] * J[1] + J[2] * J[2] + J[5] * J[5];
  const double q = (J[0] + J[4] + J[8]) / 3;
  if (p1 == 0) {
    l[0] = J[0], l[1] = J[4], l[2] = J[8];
    return;
  }
  const double p2 = (J[0] - q) * (J[0] - q) + (J[4] - q) * (J[4] - q) +
                    (J[8] - q) * (J[8] - q) + 2 * p1;
  const double pp = sqrt(p2 / 6);
  double B[9];
  for (int i = 0; i < 9; i++)
    B[i] = (J[i] - (i % 4 == 0 ? q : 0)) / pp;
  double r =
      (B[0] * (B[4] * B[8] - B[5] * B[7]) - B[1] * (B[3] * B[8] - B[5] * B[6]) +
       B[2] * (B[3] * B[7] - B[4] * B[6])) /
      2;
  r = fmax(-1.0, fmin(1.0, r));
  const double phi = acos(r) / 3;
  l[0] = q + 2 * pp * cos(phi);
  l[2] = q + 2 * pp * cos(phi + 2 * M_PI / 3);
  l[1] = 3 * q - l[0] - l[2];
}

/* A rigid body's principal moments obey the triangle inequality
 * (J1 + J2 >= J3: the second moments of mass are non-negative). */
static int triangle_ok(const double J[9])
{
  double l[3];
  eig3(J, l);
  const double s = fabs(l[0]) + fabs(l[1]) + fabs(l[2]);
  for (int k = 0; k < 3; k++)
    if (l[k] > l[(k + 1) % 3] + l[(k + 2) % 3] + 1e-12 * s) return 0;
  return 1;
}

/* Default label: the direction holding most of the mode's kinetic energy
 * (Phi^T M Phi = 1 splits into translation along and rotation about each B
 * axis). */
static void default_label(coning_appendage *a, size_t k)
{
  double e[6] = {0};
  size_t N = a->nmodes;
  for (size_t i = 0; i < a->n; i++) {
    const double *J = a->inertia + 9 * i;
    for (int d = 0; d < 3; d++) {
      double u = a->phi[(6 * i + d) * N + k];
      double b = a->phi[(6 * i + 3 + d) * N + k];
      e[d] += a->mass[i] * u * u;
      e[3 + d] += J[4 * d] * b * b;
    }
  }
  int best = 0;
  for (int d = 1; d < 6; d++)
    if (e[d] > e[best]) best = d;
  snprintf(label_at(a, k), CONING_APPENDAGE_LABEL, "%s_%d",
           best < 3 ? "trans" : "rot", best % 3 + 1);
}

int coning_appendage_finish(coning_appendage *a, double tol, coning_err *err)
{
  size_t n = a->n, N = a->nmodes;
  if (!(tol > 0)) tol = 1e-6;
  for (size_t k = 0; k < N; k++) {
    if (!(a->sigma[k] > 0) || !isfinite(a->sigma[k]))
      return coning_errf(err, CONING_EINPUT,
                         "appendage %s: mode %zu: expected a positive "
                         "frequency sigma in rad/s, got %g",
                         a->name, k + 1, a->sigma[k]);
    if (k > 0 && a->sigma[k] < a->sigma[k - 1] * (1 - 1e-9))
      return coning_errf(err, CONING_EINPUT,
                         "appendage %s: mode %zu: expected frequencies in "
                         "ascending order, got %g rad/s after %g rad/s",
                         a->name, k + 1, a->sigma[k], a->sigma[k - 1]);
    if (!(a->delta[k] >= 0 && a->delta[k] < 1))
      return coning_errf(err, CONING_EINPUT,
                         "appendage %s: mode %zu: expected a damping ratio "
                         "delta in [0, 1), got %g",
                         a->name, k + 1, a->delta[k]);
  }
  if (n == 0) {
    /* Modal-integrals-only data: the caller filled P, H, the rigid
     * properties and (optionally) the pointing rows. */
    if (!(a->mass_total > 0) || !isfinite(a->mass_total))
      return coning_errf(err, CONING_EINPUT,
                         "appendage %s: expected a positive total mass in kg,"
                         " got %g",
                         a->name, a->mass_total);
    for (int q = 0; q < 9; q++)
      if (!isfinite(a->inertia_Q[q]) ||
          fabs(a->inertia_Q[q] - a->inertia_Q[3 * (q % 3) + q / 3]) >
              1e-9 * (fabs(a->inertia_Q[0]) + fabs(a->inertia_Q[4]) +
                      fabs(a->inertia_Q[8])))
        return coning_errf(err, CONING_EINPUT,
                           "appendage %s: inertia about Q: expected a "
                           "symmetric matrix in kg m^2",
                           a->name);
    if (!psd3(a->inertia_Q))
      return coning_errf(err, CONING_EINPUT,
                         "appendage %s: inertia about Q is not positive "
                         "semi-definite",
                         a->name);
    /* checks form 1 gets from its sub-bodies (issue 16) */
    const double *JQ = a->inertia_Q;
    if (coning_triangle_violation(JQ[0], JQ[4], JQ[8]) >= 0)
      return coning_errf(err, CONING_EINPUT,
                         "appendage %s: inertia about Q violates the triangle "
                         "inequality (J11 %g, J22 %g, J33 %g kg m^2): not a "
                         "rigid body",
                         a->name, JQ[0], JQ[4], JQ[8]);
    for (size_t d = 0; d < 3; d++) {
      const double fm =
          coning_modal_share_excess(a->P + d * N, N, 1, a->mass_total);
      const double fh =
          coning_modal_share_excess(a->H + d * N, N, 1, JQ[4 * d]);
      if (fm > 0 || fh > 0)
        return coning_errf(err, CONING_EINPUT,
                           "appendage %s: modal %s fraction on axis %zu is "
                           "%.4g, more than 1 (sum over the modes of %s; "
                           "Bessel's inequality bounds it by 1): %s or %s is "
                           "wrong",
                           a->name, fm > 0 ? "mass" : "inertia", d + 1,
                           fm > 0 ? fm : fh,
                           fm > 0 ? "P_ak^2 / mass" : "H_ak^2 / J_Q,aa",
                           fm > 0 ? "integrals.P" : "integrals.H",
                           fm > 0 ? "integrals.mass" : "integrals.inertia_Q");
    }
    for (size_t q = 0; q < 3 * N; q++)
      if (!isfinite(a->P[q]) || !isfinite(a->H[q]))
        return coning_errf(err, CONING_EINPUT,
                           "appendage %s: modal integrals P, H must be "
                           "finite",
                           a->name);
    for (size_t k = 0; k < N; k++)
      if (!label_at(a, k)[0])
        snprintf(label_at(a, k), CONING_APPENDAGE_LABEL, "mode_%d",
                 (int)(k + 1));
    a->ortho_err = 0;
    return CONING_OK;
  }
  /* sub-bodies */
  double m = 0, c[3] = {0, 0, 0}, JQ[9] = {0};
  for (size_t i = 0; i < n; i++) {
    const double *J = a->inertia + 9 * i, *r = a->r + 3 * i;
    if (!(a->mass[i] > 0) || !isfinite(a->mass[i]))
      return coning_errf(err, CONING_EINPUT,
                         "appendage %s: sub-body %zu: expected a positive "
                         "mass in kg, got %g",
                         a->name, i + 1, a->mass[i]);
    double s = fabs(J[0]) + fabs(J[4]) + fabs(J[8]);
    for (int q = 0; q < 9; q++)
      if (!isfinite(J[q]) || fabs(J[q] - J[3 * (q % 3) + q / 3]) > 1e-9 * s)
        return coning_errf(err, CONING_EINPUT,
                           "appendage %s: sub-body %zu: expected a finite "
                           "symmetric inertia matrix in kg m^2",
                           a->name, i + 1);
    if (!psd3(J))
      return coning_errf(err, CONING_EINPUT,
                         "appendage %s: sub-body %zu: inertia is not positive"
                         " semi-definite (J11 %g, J22 %g, J33 %g kg m^2)",
                         a->name, i + 1, J[0], J[4], J[8]);
    if (!triangle_ok(J))
      return coning_errf(err, CONING_EINPUT,
                         "appendage %s: sub-body %zu: inertia violates the "
                         "triangle inequality of principal moments (J11 %g, "
                         "J22 %g, J33 %g kg m^2): not a rigid body",
                         a->name, i + 1, J[0], J[4], J[8]);
    for (int d = 0; d < 3; d++)
      if (!isfinite(r[d]))
        return coning_errf(err, CONING_EINPUT,
                           "appendage %s: sub-body %zu: position r must be "
                           "finite",
                           a->name, i + 1);
    double mi = a->mass[i], rr = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
    m += mi;
    for (int d = 0; d < 3; d++)
      c[d] += mi * r[d];
    for (int p = 0; p < 3; p++)
      for (int q = 0; q < 3; q++)
        JQ[3 * p + q] += J[3 * p + q] + mi * ((p == q) * rr - r[p] * r[q]);
  }
  for (size_t q = 0; q < 6 * n * N; q++)
    if (!isfinite(a->phi[q]))
      return coning_errf(err, CONING_EINPUT,
                         "appendage %s: sub-body %zu, mode %zu: mode shape "
                         "must be finite",
                         a->name, q / N / 6 + 1, q % N + 1);
  /* Phi^T M Phi = E (002 Nomenclature, Phi) */
  double worst = 0;
  size_t wk = 0, wl = 0;
  for (size_t k = 0; k < N; k++)
    for (size_t l = k; l < N; l++) {
      double g = 0;
      for (size_t i = 0; i < n; i++) {
        const double *J = a->inertia + 9 * i;
        const double *pk = a->phi + 6 * i * N + k, *pl = a->phi + 6 * i * N + l;
        for (int d = 0; d < 3; d++)
          g += a->mass[i] * pk[d * N] * pl[d * N];
        for (int p = 0; p < 3; p++)
          for (int q = 0; q < 3; q++)
            g += pk[(3 + p) * N] * J[3 * p + q] * pl[(3 + q) * N];
      }
      double e = fabs(g - (k == l));
      if (e > worst) worst = e, wk = k, wl = l;
    }
  a->ortho_err = worst;
  if (worst > tol)
    return coning_errf(err, CONING_EINPUT,
                       "appendage %s: mode shapes are not mass-orthonormal: "
                       "|Phi^T M Phi - E| = %.3g > %.3g at modes (%zu, %zu)",
                       a->name, worst, tol, wk + 1, wl + 1);
  a->mass_total = m;
  memcpy(a->first_moment, c, sizeof c);
  memcpy(a->inertia_Q, JQ, sizeof JQ);
  /* P = sum m_i Phi_u^i, H = sum m_i r~^i Phi_u^i + J_i Phi_beta^i */
  for (size_t k = 0; k < N; k++) {
    double P[3] = {0, 0, 0}, H[3] = {0, 0, 0};
    for (size_t i = 0; i < n; i++) {
      const double *J = a->inertia + 9 * i, *r = a->r + 3 * i;
      const double *ph = a->phi + 6 * i * N + k;
      double u[3] = {ph[0], ph[N], ph[2 * N]};
      double b[3] = {ph[3 * N], ph[4 * N], ph[5 * N]};
      double mi = a->mass[i];
      for (int d = 0; d < 3; d++)
        P[d] += mi * u[d];
      H[0] += mi * (r[1] * u[2] - r[2] * u[1]);
      H[1] += mi * (r[2] * u[0] - r[0] * u[2]);
      H[2] += mi * (r[0] * u[1] - r[1] * u[0]);
      for (int p = 0; p < 3; p++)
        for (int q = 0; q < 3; q++)
          H[p] += J[3 * p + q] * b[q];
    }
    for (int d = 0; d < 3; d++)
      a->P[d * N + k] = P[d], a->H[d * N + k] = H[d];
  }
  if (a->point_body >= n)
    return coning_errf(
        err, CONING_EINPUT,
        "appendage %s: pointing sub-body %zu out of range 1..%zu", a->name,
        a->point_body + 1, n);
  size_t pb = a->point_body;
  for (int d = 0; d < 3; d++) {
    a->point_r[d] = a->r[3 * pb + d];
    for (size_t k = 0; k < N; k++) {
      a->point_u[d * N + k] = a->phi[(6 * pb + d) * N + k];
      a->point_beta[d * N + k] = a->phi[(6 * pb + 3 + d) * N + k];
    }
  }
  for (size_t k = 0; k < N; k++)
    if (!label_at(a, k)[0]) default_label(a, k);
  return CONING_OK;
}

/* ---- writer -------------------------------------------------------------- */

int coning_appendage_write(const coning_appendage *a, FILE *f, coning_err *err)
{
  const size_t n = a->n, N = a->nmodes;
  fprintf(f, "# coning appendage modal data (docs/appendage-format.md), SI\n");
  fprintf(f, "# written from: %s\n", a->source[0] ? a->source : "(memory)");
  fprintf(f, "format: coning-appendage-1\n");
  fprintf(f, "name: \"%s\"\n", a->name);
  if (n) {
    fprintf(f, "point_body: %zu\n", a->point_body + 1);
    fprintf(f, "bodies:\n");
    for (size_t i = 0; i < n; i++) {
      const double *J = a->inertia + 9 * i, *r = a->r + 3 * i;
      fprintf(f,
              "  - {mass: %.17g, r: [%.17g, %.17g, %.17g],\n"
              "     inertia: [%.17g, %.17g, %.17g, %.17g, %.17g, %.17g]}\n",
              a->mass[i], r[0], r[1], r[2], J[0], J[4], J[8], J[1], J[5], J[2]);
    }
  } else {
    fprintf(f, "integrals:\n");
    fprintf(f, "  mass: %.17g\n", a->mass_total);
    fprintf(f, "  first_moment: [%.17g, %.17g, %.17g]\n", a->first_moment[0],
            a->first_moment[1], a->first_moment[2]);
    const double *J = a->inertia_Q;
    fprintf(f, "  inertia_Q: [%.17g, %.17g, %.17g, %.17g, %.17g, %.17g]\n",
            J[0], J[4], J[8], J[1], J[5], J[2]);
    const char *nm[4] = {"P", "H", "point_u", "point_beta"};
    const double *src[4] = {a->P, a->H, a->point_u, a->point_beta};
    fprintf(f, "  point_r: [%.17g, %.17g, %.17g]\n", a->point_r[0],
            a->point_r[1], a->point_r[2]);
    for (int s = 0; s < 4; s++) {
      fprintf(f, "  %s:\n", nm[s]);
      for (int d = 0; d < 3; d++) {
        fprintf(f, "    - [");
        for (size_t k = 0; k < N; k++)
          fprintf(f, "%.17g%s", src[s][d * N + k], k + 1 < N ? ", " : "");
        fprintf(f, "]\n");
      }
    }
  }
  fprintf(f, "modes:\n");
  for (size_t k = 0; k < N; k++) {
    fprintf(f, "  - sigma: %.17g  # %.6g Hz\n", a->sigma[k],
            a->sigma[k] / (2 * M_PI));
    fprintf(f, "    delta: %.17g\n", a->delta[k]);
    fprintf(f, "    label: %s\n", coning_appendage_label(a, k));
    if (n) {
      fprintf(f, "    shape:  # per sub-body [u1, u2, u3, beta1, beta2, "
                 "beta3]\n");
      for (size_t i = 0; i < n; i++) {
        const double *p = a->phi + 6 * i * N + k;
        fprintf(f, "      - [%.17g, %.17g, %.17g, %.17g, %.17g, %.17g]\n", p[0],
                p[N], p[2 * N], p[3 * N], p[4 * N], p[5 * N]);
      }
    }
  }
  if (ferror(f))
    return coning_errf(err, CONING_EIO, "appendage %s: write failed", a->name);
  return CONING_OK;
}
