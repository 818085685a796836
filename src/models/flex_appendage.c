/* flex_appendage.c: flexible appendages in truncated modal coordinates for
 * the hybrid-coordinate equations of seed 002 (Gale & Likins), Eqs. (5)-(9):
 * the appendage object, its checks and modal integrals (P, H of
 * include/coning/appendage.h), the lumped-mass cantilever generator
 * (6n discrete coordinates q of Eq. 5 reduced to N modes, q = Phi eta,
 * Phi^T M Phi = E, by K q = w^2 M q, LAPACKE dsygv) and the representative
 * baseline appendage of Table 1. The file format is read in
 * flex_appendage_load.c and documented in docs/appendage-format.md. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "coning/appendage.h"
#include "coning/linalg.h"
#include "coning/limits.h"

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

/* ---- cantilever generator ------------------------------------------------ */

void coning_cantilever_defaults(coning_cantilever *c)
{
  memset(c, 0, sizeof *c);
  c->n = 10;
  c->nmodes = 3;
  c->axis = 3;
  c->length = c->mass = c->EI_y = c->EI_z = c->GJ = c->rho_a = NAN;
  c->EA = c->rho_t = NAN;
  c->tip_J_trans2 = NAN;
  c->tune_y = c->tune_z = c->tune_torsion = NAN;
  snprintf(c->name, sizeof c->name, "cantilever");
}

enum { CANT_MAX_BODIES = 400 }; /* dense 6n x 6n dsygv: n = 400 is ~4 s */

/* Local beam DOF l (0..5: ux uy uz tx ty tz, x along the beam) to its B index
 * within a sub-body's six. (x, y, z) = (b_a, b_a+1, b_a+2) cyclically, a
 * right-handed frame, so rotations map like translations. */
static int b_index(int axis, int l)
{
  int ax = axis - 1;
  return (l / 3) * 3 + (ax + l % 3) % 3;
}

/* Euler-Bernoulli 3-D beam element of length le in local DOFs (12 x 12,
 * node A then node B): axial EA, torsion GJ, bending in x-y (v = uy,
 * tz = dv/dx) with EI_z, in x-z (w = uz, ty = -dw/dx) with EI_y. */
static void beam_element(double le, double EA, double GJ, double EI_y,
                         double EI_z, double k[144])
{
  memset(k, 0, 144 * sizeof *k);
#define KK(i, j) k[(i)*12 + (j)]
  KK(0, 0) = KK(6, 6) = EA / le;
  KK(0, 6) = KK(6, 0) = -EA / le;
  KK(3, 3) = KK(9, 9) = GJ / le;
  KK(3, 9) = KK(9, 3) = -GJ / le;
  const double L2 = le * le;
  for (int plane = 0; plane < 2; plane++) {
    double EI = plane ? EI_y : EI_z, c = EI / (L2 * le);
    int v1 = plane ? 2 : 1, t1 = plane ? 4 : 5, v2 = v1 + 6, t2 = t1 + 6;
    double sg = plane ? -1.0 : 1.0; /* ty = -dw/dx flips the couplings */
    int id[4] = {v1, t1, v2, t2};
    double m[4][4] = {{12, 6 * le * sg, -12, 6 * le * sg},
                      {6 * le * sg, 4 * L2, -6 * le * sg, 2 * L2},
                      {-12, -6 * le * sg, 12, -6 * le * sg},
                      {6 * le * sg, 2 * L2, -6 * le * sg, 4 * L2}};
    for (int p = 0; p < 4; p++)
      for (int q = 0; q < 4; q++)
        KK(id[p], id[q]) += c * m[p][q];
  }
#undef KK
}

static int check_cantilever(const coning_cantilever *c, coning_err *err)
{
#define POS(f, what, unit)                                                     \
  if (!(c->f > 0) || !isfinite(c->f))                                          \
    return coning_errf(err, CONING_EINPUT,                                     \
                       "cantilever %s: %s: expected a positive %s in %s, got " \
                       "%g",                                                   \
                       c->name, #f, what, unit, c->f);
  if (c->n < 1 || c->n > CANT_MAX_BODIES)
    return coning_errf(err, CONING_EINPUT,
                       "cantilever %s: n: expected 1 to %d sub-bodies, got %zu",
                       c->name, CANT_MAX_BODIES, c->n);
  if (c->axis < 1 || c->axis > 3)
    return coning_errf(err, CONING_EINPUT,
                       "cantilever %s: axis: expected 1, 2 or 3, got %d",
                       c->name, c->axis);
  POS(length, "length", "m")
  POS(mass, "beam mass", "kg")
  POS(rho_a, "axial radius of gyration", "m")
  /* a rigidity may be omitted when its frequency is tuned */
  if (!isnan(c->EI_y)) POS(EI_y, "flexural rigidity", "N m^2")
  if (isnan(c->EI_y) && isnan(c->tune_z))
    return coning_errf(err, CONING_EINPUT,
                       "cantilever %s: EI_y: expected a flexural rigidity in "
                       "N m^2 (or tune_z)",
                       c->name);
  if (!isnan(c->EI_z)) POS(EI_z, "flexural rigidity", "N m^2")
  if (isnan(c->EI_z) && isnan(c->tune_y))
    return coning_errf(err, CONING_EINPUT,
                       "cantilever %s: EI_z: expected a flexural rigidity in "
                       "N m^2 (or tune_y)",
                       c->name);
  if (!isnan(c->GJ)) POS(GJ, "torsional rigidity", "N m^2")
  if (isnan(c->GJ) && isnan(c->tune_torsion))
    return coning_errf(err, CONING_EINPUT,
                       "cantilever %s: GJ: expected a torsional rigidity in "
                       "N m^2 (or tune_torsion)",
                       c->name);
  if (!isnan(c->EA)) POS(EA, "axial rigidity", "N")
  if (!isnan(c->rho_t) && !(c->rho_t >= 0))
    return coning_errf(err, CONING_EINPUT,
                       "cantilever %s: rho_t: expected a radius of gyration "
                       ">= 0 in m, got %g",
                       c->name, c->rho_t);
  if (!isfinite(c->ea_offset))
    return coning_errf(err, CONING_EINPUT,
                       "cantilever %s: ea_offset: expected a finite offset in "
                       "m, got %g",
                       c->name, c->ea_offset);
  if (!(c->tip_mass >= 0) || !(c->tip_J_axial >= 0) || !(c->tip_J_trans >= 0) ||
      !isfinite(c->tip_offset))
    return coning_errf(err, CONING_EINPUT,
                       "cantilever %s: tip: expected mass >= 0 kg, inertias "
                       ">= 0 kg m^2 and a finite offset in m",
                       c->name);
  if (!isnan(c->tip_J_trans2) &&
      !(c->tip_J_trans2 >= 0 && isfinite(c->tip_J_trans2)))
    return coning_errf(err, CONING_EINPUT,
                       "cantilever %s: tip_J_trans2: expected an inertia >= 0 "
                       "kg m^2 (or NAN: tip_J_trans), got %g",
                       c->name, c->tip_J_trans2);
  if (c->tip_mass == 0 &&
      (c->tip_J_axial > 0 || c->tip_J_trans > 0 || c->tip_J_trans2 > 0))
    return coning_errf(err, CONING_EINPUT,
                       "cantilever %s: tip: inertia given without a tip mass",
                       c->name);
  if (!(c->delta >= 0 && c->delta < 1))
    return coning_errf(err, CONING_EINPUT,
                       "cantilever %s: delta: expected a damping ratio in "
                       "[0, 1), got %g",
                       c->name, c->delta);
  const double *tn[3] = {&c->tune_y, &c->tune_z, &c->tune_torsion};
  for (int q = 0; q < 3; q++)
    if (!isnan(*tn[q]) && !(*tn[q] > 0 && isfinite(*tn[q])))
      return coning_errf(err, CONING_EINPUT,
                         "cantilever %s: tune_%s: expected a positive "
                         "frequency in rad/s, got %g",
                         c->name,
                         q == 0   ? "y"
                         : q == 1 ? "z"
                                  : "torsion",
                         *tn[q]);
  for (int d = 0; d < 3; d++)
    if (!isfinite(c->r0[d]))
      return coning_errf(err, CONING_EINPUT,
                         "cantilever %s: root: expected a finite position in m",
                         c->name);
#undef POS
  return CONING_OK;
}

/* Sub-body data (B basis) and, when K, M are non-NULL, the 6n x 6n
 * stiffness and mass matrices. EI_y, EI_z, GJ, EA already resolved. */
static void build(const coning_cantilever *c, double EI_y, double EI_z,
                  double GJ, double EA, double *K, double *M, double *mass,
                  double *J, double *r)
{
  const size_t n = c->n, dim = 6 * n;
  const double l = c->length / (double)n, ms = c->mass / (double)n;
  const double rho_t = isnan(c->rho_t) ? c->rho_a / sqrt(2.0) : c->rho_t;
  const int ax = c->axis - 1;
  /* local (x along the beam) positions, masses, inertias about own centre */
  double d_tip = 0; /* last node minus combined mass centre, along x */
  for (size_t i = 0; i < n; i++) {
    double x = ((double)i + 0.5) * l, mi = ms;
    double Jt = ms * (l * l / 12 + rho_t * rho_t),
           Ja = ms * c->rho_a * c->rho_a;
    double Jz = Jt; /* about local z (Jt: about local y) */
    if (i == n - 1 && c->tip_mass > 0) {
      /* rigid tip body fixed to the last segment: one sub-body, reference
       * point at the combined mass centre (parallel axes) */
      double xt = c->length + c->tip_offset, mt = c->tip_mass;
      double xc = (ms * x + mt * xt) / (ms + mt);
      const double par = ms * (x - xc) * (x - xc) + mt * (xt - xc) * (xt - xc);
      Jt += par + c->tip_J_trans;
      Jz += par + (isnan(c->tip_J_trans2) ? c->tip_J_trans : c->tip_J_trans2);
      Ja += c->tip_J_axial;
      mi = ms + mt;
      d_tip = x - xc;
      x = xc;
    }
    if (mass) {
      mass[i] = mi;
      double *Ji = J + 9 * i;
      memset(Ji, 0, 9 * sizeof *Ji);
      for (int d = 0; d < 3; d++)
        Ji[4 * d] = d == ax ? Ja : d == (ax + 1) % 3 ? Jt : Jz;
      for (int d = 0; d < 3; d++)
        r[3 * i + d] = c->r0[d] + (d == ax ? x : 0.0);
    }
    if (M) {
      for (int l6 = 0; l6 < 6; l6++) {
        size_t g = 6 * i + (size_t)b_index(c->axis, l6);
        M[g * dim + g] = l6 < 3 ? mi : l6 == 3 ? Ja : l6 == 4 ? Jt : Jz;
      }
    }
  }
  if (!K) return;
  memset(K, 0, dim * dim * sizeof *K);
  /* node transformation (local DOFs): beam node of the last sub-body at
   * offset d_tip from its reference point: v = uy + tz d, w = uz - ty d */
  double ke[144], T[144], kt[144];
  for (size_t e = 0; e < n; e++) {
    beam_element(e == 0 ? l / 2 : l, EA, GJ, EI_y, EI_z, ke);
    memset(T, 0, sizeof T);
    for (int p = 0; p < 12; p++)
      T[p * 12 + p] = 1;
    if (e == n - 1 && d_tip != 0) {
      T[7 * 12 + 11] = d_tip;  /* node B uy += tz d */
      T[8 * 12 + 10] = -d_tip; /* node B uz -= ty d */
    }
    if (c->ea_offset != 0) {
      /* both nodes sit dy = ea_offset off their sub-body's reference point:
       * u_node = u + beta x (0, dy, 0): ux -= tz dy, uz += tx dy */
      const double dy = c->ea_offset;
      for (int o = 0; o <= 6; o += 6) {
        T[(o + 0) * 12 + o + 5] = -dy;
        T[(o + 2) * 12 + o + 3] = dy;
      }
    }
    /* kt = T^T ke T */
    double tmp[144];
    for (int p = 0; p < 12; p++)
      for (int q = 0; q < 12; q++) {
        double s = 0;
        for (int t = 0; t < 12; t++)
          s += ke[p * 12 + t] * T[t * 12 + q];
        tmp[p * 12 + q] = s;
      }
    for (int p = 0; p < 12; p++)
      for (int q = 0; q < 12; q++) {
        double s = 0;
        for (int t = 0; t < 12; t++)
          s += T[t * 12 + p] * tmp[t * 12 + q];
        kt[p * 12 + q] = s;
      }
    /* element 0 runs from the clamp (node A fixed) to sub-body 0 */
    for (int p = 0; p < 12; p++) {
      if (e == 0 && p < 6) continue;
      size_t gp = (e - (p < 6)) * 6 + (size_t)b_index(c->axis, p % 6);
      for (int q = 0; q < 12; q++) {
        if (e == 0 && q < 6) continue;
        size_t gq = (e - (q < 6)) * 6 + (size_t)b_index(c->axis, q % 6);
        K[gp * dim + gq] += kt[p * 12 + q];
      }
    }
  }
}

static double default_EA(const coning_cantilever *c, double EI_y, double EI_z)
{
  /* stiff enough that the first axial mode lies ~45x above the first
   * bending mode (uniform beam: ratio (pi/2)/1.875^2 sqrt(EA L^2/EI)) */
  return isnan(c->EA) ? 1e4 * fmax(EI_y, EI_z) / (c->length * c->length)
                      : c->EA;
}

int coning_cantilever_assemble(const coning_cantilever *c, double *K, double *M,
                               coning_err *err)
{
  if (check_cantilever(c, err)) return err->code;
  double EI_y = isnan(c->EI_y) ? 1.0 : c->EI_y;
  double EI_z = isnan(c->EI_z) ? 1.0 : c->EI_z;
  double GJ = isnan(c->GJ) ? 1.0 : c->GJ;
  memset(M, 0, 36 * c->n * c->n * sizeof *M);
  build(c, EI_y, EI_z, GJ, default_EA(c, EI_y, EI_z), K, M, NULL, NULL, NULL);
  return CONING_OK;
}

/* Family of a mode (local DOFs): 0 deflection along y (uy, tz), 1 along z
 * (uz, ty), 2 torsion (tx), 3 axial (ux), by kinetic energy. */
static int family(const coning_cantilever *c, const double *Mdiag,
                  const double *v, size_t stride)
{
  double e[4] = {0};
  static const int fam[6] = {3, 0, 1, 2, 1, 0};
  for (size_t i = 0; i < c->n; i++)
    for (int l6 = 0; l6 < 6; l6++) {
      size_t g = 6 * i + (size_t)b_index(c->axis, l6);
      double x = v[g * stride];
      e[fam[l6]] += Mdiag[g] * x * x;
    }
  int best = 0;
  for (int f = 1; f < 4; f++)
    if (e[f] > e[best]) best = f;
  return best;
}

/* Rayleigh quotient phi^T K0 phi / phi^T M phi of column k of V (M
 * diagonal). dsygv's small eigenvalues carry an error ~ eps lambda_max
 * (~1e-8 relative here: the default axial stiffness puts lambda_max far
 * above the bending modes); the quotient's error is second order in the
 * eigenvector's, so it restores the frequencies to rounding. */
static double rq(const double *K0, const double *Mdiag, const double *V,
                 size_t k, size_t dim)
{
  double num = 0, den = 0;
  for (size_t g = 0; g < dim; g++) {
    const double vg = V[g * dim + k];
    if (vg == 0) continue;
    double s = 0;
    for (size_t h = 0; h < dim; h++)
      s += K0[g * dim + h] * V[h * dim + k];
    num += vg * s;
    den += Mdiag[g] * vg * vg;
  }
  return num / den;
}

typedef struct {
  double w2;
  size_t comp, col;
} epair;

static int epair_cmp(const void *a, const void *b)
{
  const epair *x = a, *y = b;
  if (x->w2 != y->w2) return x->w2 < y->w2 ? -1 : 1;
  if (x->comp != y->comp) return x->comp < y->comp ? -1 : 1;
  return x->col < y->col ? -1 : x->col > y->col;
}

static size_t uf_find(size_t *par, size_t i)
{
  while (par[i] != i)
    i = par[i] = par[par[i]];
  return i;
}

/* Solve K x = w^2 M x for the cantilever; on return V (in K: dim x dim,
 * columns M-normalised), w2 ascending (the first nref refined by rq()),
 * K0 the stiffness matrix and Mdiag the diagonal mass matrix.
 *
 * M is diagonal, so K and M are block-diagonal after the permutation that
 * groups the connected components of K's sparsity graph (for a straight
 * beam: axial, torsion and the two bending planes). Each block is solved
 * by dsygv on its own: the same eigenproblem, but each block's rounding is
 * set by its own spectrum (not the stiff axial modes'), the other
 * families' components are exactly zero instead of ~1e-9, and the cost
 * falls ~(6/2)^3-fold. A general coupled beam is one block. */
static int solve(const coning_cantilever *c, double EI_y, double EI_z,
                 double GJ, double *K, double *M, double *K0, double *Mdiag,
                 double *w2, size_t nref, coning_err *err)
{
  const size_t dim = 6 * c->n;
  memset(M, 0, dim * dim * sizeof *M);
  build(c, EI_y, EI_z, GJ, default_EA(c, EI_y, EI_z), K, M, NULL, NULL, NULL);
  memcpy(K0, K, dim * dim * sizeof *K0);
  for (size_t g = 0; g < dim; g++)
    Mdiag[g] = M[g * dim + g];
  size_t *par = malloc(dim * sizeof *par), *idx = malloc(dim * sizeof *idx);
  size_t *cid = malloc(dim * sizeof *cid), *csz = calloc(dim, sizeof *csz);
  size_t *coff = malloc(dim * sizeof *coff), *cdof = malloc(dim * sizeof *cdof);
  epair *ep = malloc(dim * sizeof *ep);
  double *wc = malloc(dim * sizeof *wc), *Kc = NULL, *Mc = NULL;
  double *store = M; /* M is no longer needed: block eigenvectors go here */
  int rc = CONING_OK;
  if (!par || !idx || !cid || !csz || !coff || !cdof || !ep || !wc) goto nomem;
  for (size_t g = 0; g < dim; g++)
    par[g] = g;
  for (size_t g = 0; g < dim; g++)
    for (size_t h = g + 1; h < dim; h++)
      if (K0[g * dim + h] != 0 || K0[h * dim + g] != 0) {
        size_t ra = uf_find(par, g), rb = uf_find(par, h);
        if (ra != rb) par[ra > rb ? ra : rb] = ra < rb ? ra : rb;
      }
  /* components numbered in order of their smallest DOF */
  size_t ncomp = 0, mmax = 0;
  for (size_t g = 0; g < dim; g++) {
    size_t r = uf_find(par, g);
    if (r == g) cid[g] = ncomp++;
    cid[g] = cid[r];
    csz[cid[g]]++;
  }
  for (size_t q = 0, o = 0, d = 0; q < ncomp; q++) {
    coff[q] = o; /* offset of block q's vectors in store */
    cdof[q] = d; /* offset of its DOF list in idx */
    o += csz[q] * csz[q];
    d += csz[q];
    if (csz[q] > mmax) mmax = csz[q];
  }
  {
    size_t *fill = par; /* reuse */
    memset(fill, 0, ncomp * sizeof *fill);
    for (size_t g = 0; g < dim; g++)
      idx[cdof[cid[g]] + fill[cid[g]]++] = g;
  }
  Kc = malloc(mmax * mmax * sizeof *Kc);
  Mc = malloc(mmax * mmax * sizeof *Mc);
  if (!Kc || !Mc) goto nomem;
  size_t ne = 0;
  for (size_t q = 0; q < ncomp; q++) {
    const size_t m = csz[q], *ix = idx + cdof[q];
    for (size_t a = 0; a < m; a++)
      for (size_t b = 0; b < m; b++) {
        Kc[a * m + b] = K0[ix[a] * dim + ix[b]];
        Mc[a * m + b] = a == b ? Mdiag[ix[a]] : 0.0;
      }
    if ((rc = coning_eig_sym_gen(m, Kc, Mc, wc, err))) {
      coning_err_prefix(err, "cantilever %s: ", c->name);
      goto done;
    }
    memcpy(store + coff[q], Kc, m * m * sizeof *Kc);
    for (size_t l = 0; l < m; l++)
      ep[ne++] = (epair){wc[l], q, l};
  }
  qsort(ep, dim, sizeof *ep, epair_cmp);
  memset(K, 0, dim * dim * sizeof *K);
  for (size_t k = 0; k < dim; k++) {
    const size_t q = ep[k].comp, m = csz[q], l = ep[k].col;
    const size_t *ix = idx + cdof[q];
    w2[k] = ep[k].w2;
    for (size_t a = 0; a < m; a++)
      K[ix[a] * dim + k] = store[coff[q] + a * m + l];
  }
  for (size_t k = 0; k < nref && k < dim; k++)
    w2[k] = rq(K0, Mdiag, K, k, dim);
  goto done;
nomem:
  rc = coning_errf(err, CONING_ENOMEM, "cantilever %s: out of memory", c->name);
done:
  free(par);
  free(idx);
  free(cid);
  free(csz);
  free(coff);
  free(cdof);
  free(ep);
  free(wc);
  free(Kc);
  free(Mc);
  return rc;
}

/* First mode of family f (its refined w2), or NAN. */
static double first_of(const coning_cantilever *c, const double *Mdiag,
                       const double *V, const double *K0, int f)
{
  const size_t dim = 6 * c->n;
  for (size_t k = 0; k < dim; k++)
    if (family(c, Mdiag, V + k, dim) == f) return rq(K0, Mdiag, V, k, dim);
  return NAN;
}

/* The two lowest modes of the z-bending and torsion families (w^2), or
 * CONING_ENUMERIC. */
static int coupled_pair(const coning_cantilever *c, double EI_y, double EI_z,
                        double GJ, double *K, double *M, double *K0, double *Md,
                        double *w2, size_t nref, double wp[2], coning_err *err)
{
  const size_t dim = 6 * c->n;
  int rc = solve(c, EI_y, EI_z, GJ, K, M, K0, Md, w2, nref, err);
  if (rc) return rc;
  size_t nk = 0;
  for (size_t k = 0; k < dim && nk < 2; k++) {
    const int f = family(c, Md, K + k, dim);
    if (f == 1 || f == 2) wp[nk++] = rq(K0, Md, K, k, dim);
  }
  if (nk < 2)
    return coning_errf(err, CONING_ENUMERIC,
                       "cantilever %s: tune: no coupled bending-torsion pair",
                       c->name);
  return CONING_OK;
}

/* Tune the coupled pair (ea_offset != 0) to tune_z and tune_torsion. Both
 * frequencies^2 scale with (EI_y, GJ) jointly, so their ratio depends on
 * u = ln(GJ/EI_y) alone: scan u over +-6 around the current value in steps
 * of 0.1, take the crossing of the target ratio on the branch continuous
 * with the uncoupled beam (the torsion-dominated root rising with GJ),
 * bisect, then scale both rigidities to put the pair in place. *change is
 * the largest relative change of a rigidity. The coupling sets a least
 * ratio of the pair (an avoided crossing): targets closer than that are
 * refused. */
static int pair_tune(const coning_cantilever *c, double *EI_y, double EI_z,
                     double *GJ, double *K, double *M, double *K0, double *Md,
                     double *w2, size_t nref, double *change, coning_err *err)
{
  const double tlo = fmin(c->tune_z, c->tune_torsion),
               thi = fmax(c->tune_z, c->tune_torsion), Rt = thi / tlo;
  const int tors_hi = c->tune_torsion >= c->tune_z;
  const double S = *EI_y, u0 = log(*GJ / *EI_y);
  double wp[2], Rmin = INFINITY, ua = NAN, ub = NAN, Rprev = NAN;
  int rc;
  for (int i = -60; i <= 60; i++) {
    const double u = u0 + 0.1 * i;
    if ((rc = coupled_pair(c, S, EI_z, S * exp(u), K, M, K0, Md, w2, nref, wp,
                           err)))
      return rc;
    const double R = sqrt(wp[1] / wp[0]);
    Rmin = fmin(Rmin, R);
    if (i > -60) {
      if (tors_hi && Rprev < Rt && R >= Rt) ua = u - 0.1, ub = u; /* last */
      if (!tors_hi && Rprev >= Rt && R < Rt && isnan(ua))
        ua = u - 0.1, ub = u; /* first */
    }
    Rprev = R;
  }
  if (isnan(ua))
    return coning_errf(err, CONING_EINPUT,
                       "cantilever %s: tune: with ea_offset %g m the coupled "
                       "bending-torsion pair cannot be %g apart (the "
                       "coupling keeps them >= %.4g apart)",
                       c->name, c->ea_offset, Rt, Rmin);
  for (int it = 0; it < 60; it++) {
    const double u = 0.5 * (ua + ub);
    if ((rc = coupled_pair(c, S, EI_z, S * exp(u), K, M, K0, Md, w2, nref, wp,
                           err)))
      return rc;
    const double R = sqrt(wp[1] / wp[0]);
    if ((R < Rt) == tors_hi)
      ua = u;
    else
      ub = u;
  }
  const double u = 0.5 * (ua + ub);
  if ((rc = coupled_pair(c, S, EI_z, S * exp(u), K, M, K0, Md, w2, nref, wp,
                         err)))
    return rc;
  const double lam = tlo * tlo / wp[0];
  const double ey = S * lam, gj = S * exp(u) * lam;
  *change = fmax(fabs(ey / *EI_y - 1.0), fabs(gj / *GJ - 1.0));
  *EI_y = ey;
  *GJ = gj;
  return CONING_OK;
}

int coning_appendage_cantilever(coning_appendage **out,
                                const coning_cantilever *c, coning_err *err)
{
  *out = NULL;
  if (check_cantilever(c, err)) return err->code;
  const size_t n = c->n, dim = 6 * n, N = c->nmodes;
  if (N < 1 || N > dim || N > CONING_APPENDAGE_MAX_MODES)
    return coning_errf(err, CONING_EINPUT,
                       "cantilever %s: modes: expected 1 to %zu modes for %zu "
                       "sub-bodies, got %zu",
                       c->name,
                       dim < CONING_APPENDAGE_MAX_MODES
                           ? dim
                           : (size_t)CONING_APPENDAGE_MAX_MODES,
                       n, N);
  double *K = malloc(dim * dim * sizeof *K), *M = malloc(dim * dim * sizeof *M);
  double *w2 = malloc(dim * sizeof *w2), *Md = malloc(dim * sizeof *Md);
  double *K0 = malloc(dim * dim * sizeof *K0);
  /* modes refined and searched for degenerate clusters: N plus a margin
   * for a cluster straddling the cut */
  const size_t nref = N + 24 < dim ? N + 24 : dim;
  coning_appendage *a = NULL;
  int rc = CONING_OK;
  if (!K || !M || !w2 || !Md || !K0) {
    rc = coning_errf(err, CONING_ENOMEM,
                     "cantilever %s: out of memory (%zu "
                     "sub-bodies)",
                     c->name, n);
    goto done;
  }
  double EI_y = isnan(c->EI_y) ? 1.0 : c->EI_y;
  double EI_z = isnan(c->EI_z) ? 1.0 : c->EI_z;
  double GJ = isnan(c->GJ) ? 1.0 : c->GJ;
  if ((rc = solve(c, EI_y, EI_z, GJ, K, M, K0, Md, w2, nref, err))) goto done;
  const int coupled =
      c->ea_offset != 0 && !isnan(c->tune_z) && !isnan(c->tune_torsion);
  for (int pass = 0;
       !isnan(c->tune_y) || !isnan(c->tune_z) || !isnan(c->tune_torsion);
       pass++) {
    /* The straight beam's families decouple: deflection along y depends on
     * EI_z alone, along z on EI_y, torsion on GJ, so each first frequency
     * scales exactly as the square root of its rigidity: one rescale. An
     * elastic-axis offset couples bending along z with torsion (and y, a
     * little, with the stiff axial family): that pair is tuned by
     * pair_tune() and the passes repeat until every frequency holds. */
    const struct {
      double tune;
      int f;
      double *rig;
    } tn[3] = {{c->tune_y, 0, &EI_z},
               {c->tune_z, 1, &EI_y},
               {c->tune_torsion, 2, &GJ}};
    double worst = 0;
    for (int q = 0; q < 3; q++) {
      if (isnan(tn[q].tune) || (coupled && q > 0)) continue;
      double w2f = first_of(c, Md, K, K0, tn[q].f);
      if (!(w2f > 0)) {
        rc = coning_errf(err, CONING_ENUMERIC,
                         "cantilever %s: tune: no %s mode found", c->name,
                         q == 2 ? "torsion" : "bending");
        goto done;
      }
      const double r = tn[q].tune * tn[q].tune / w2f;
      worst = fmax(worst, fabs(r - 1.0));
      *tn[q].rig *= r;
    }
    if (coupled) {
      double ch = 0;
      if ((rc = pair_tune(c, &EI_y, EI_z, &GJ, K, M, K0, Md, w2, nref, &ch,
                          err)))
        goto done;
      worst = fmax(worst, ch);
    }
    if ((rc = solve(c, EI_y, EI_z, GJ, K, M, K0, Md, w2, nref, err))) goto done;
    if (!coupled || worst < 1e-11) break;
    if (pass == 50) {
      rc = coning_errf(err, CONING_ENUMERIC,
                       "cantilever %s: tune: the coupled frequencies did not "
                       "converge (ea_offset %g m, still %g off)",
                       c->name, c->ea_offset, worst);
      goto done;
    }
  }
  for (size_t k = 0; k < N; k++)
    if (!(w2[k] > 0)) {
      rc = coning_errf(err, CONING_ENUMERIC,
                       "cantilever %s: mode %zu has w^2 = %g <= 0 (the "
                       "clamped beam must be positive definite)",
                       c->name, k + 1, w2[k]);
      goto done;
    }
  if (!(a = coning_appendage_alloc(n, N, err))) {
    rc = err->code;
    goto done;
  }
  snprintf(a->name, sizeof a->name, "%s", c->name);
  snprintf(a->source, sizeof a->source, "cantilever");
  build(c, EI_y, EI_z, GJ, 0, NULL, NULL, a->mass, a->inertia, a->r);
  /* Degenerate clusters (EI_y == EI_z, or a tuned coincidence): dsygv's
   * basis of the eigenspace is arbitrary. Rotate it (orthogonally, which
   * keeps Phi^T M Phi = E) so that the first vector carries all the
   * participation in B direction 1, the next in direction 2, ... (P then
   * H components, Gram-Schmidt), then truncate. The cluster tolerance
   * 1e-9 in (Rayleigh-refined) w^2 is far above the refined values' rounding
   * (~1e-13) and far below any physically distinct pair. */
  {
    size_t k0 = 0;
    while (k0 < N) {
      size_t k1 = k0 + 1;
      while (k1 < nref && w2[k1] - w2[k0] <= 1e-9 * w2[k0])
        k1++;
      size_t kc = k1 - k0;
      if (kc > 1 && kc <= 6 * 4) {
        double A[6][24], Q[24][24], sc[2] = {0, 0};
        for (size_t s = 0; s < kc; s++) {
          const double *v = K + k0 + s;
          double PH[6] = {0};
          for (size_t i = 0; i < n; i++) {
            const double *ri = a->r + 3 * i;
            double u[3], b[3];
            for (int d = 0; d < 3; d++)
              u[d] = v[(6 * i + d) * dim], b[d] = v[(6 * i + 3 + d) * dim];
            double mi = a->mass[i];
            for (int d = 0; d < 3; d++)
              PH[d] += mi * u[d];
            PH[3] += mi * (ri[1] * u[2] - ri[2] * u[1]);
            PH[4] += mi * (ri[2] * u[0] - ri[0] * u[2]);
            PH[5] += mi * (ri[0] * u[1] - ri[1] * u[0]);
            for (int d = 0; d < 3; d++)
              PH[3 + d] += a->inertia[9 * i + 4 * d] * b[d];
          }
          for (int d = 0; d < 6; d++) {
            A[d][s] = PH[d];
            sc[d / 3] = fmax(sc[d / 3], fabs(PH[d]));
          }
        }
        size_t nb = 0;
        for (int d = 0; d < 6 + (int)kc && nb < kc; d++) {
          double v[24];
          for (size_t s = 0; s < kc; s++)
            v[s] = d < 6 ? A[d][s] : (double)((size_t)(d - 6) == s);
          double v0 = 0;
          for (size_t s = 0; s < kc; s++)
            v0 += v[s] * v[s];
          v0 = sqrt(v0);
          for (size_t b = 0; b < nb; b++) {
            double dot = 0;
            for (size_t s = 0; s < kc; s++)
              dot += v[s] * Q[b][s];
            for (size_t s = 0; s < kc; s++)
              v[s] -= dot * Q[b][s];
          }
          double nv = 0;
          for (size_t s = 0; s < kc; s++)
            nv += v[s] * v[s];
          nv = sqrt(nv);
          double floor = d < 6 ? 1e-6 * sc[d / 3] : 0.0;
          if (nv > 1e-6 * v0 && nv > floor && nv > 0) {
            for (size_t s = 0; s < kc; s++)
              Q[nb][s] = v[s] / nv;
            nb++;
          }
        }
        /* columns k0..k1-1 of K <- combinations Q */
        double tmp[24];
        for (size_t g = 0; g < dim; g++) {
          for (size_t b = 0; b < kc; b++) {
            double s = 0;
            for (size_t t = 0; t < kc; t++)
              s += K[g * dim + k0 + t] * Q[b][t];
            tmp[b] = s;
          }
          for (size_t b = 0; b < kc; b++)
            K[g * dim + k0 + b] = tmp[b];
        }
      }
      k0 = k1;
    }
  }
  /* keep N modes; sign: the tip sub-body's largest translation positive
   * (its largest rotation for a pure torsion mode) */
  int count[4] = {0, 0, 0, 0};
  for (size_t k = 0; k < N; k++) {
    const double *v = K + k;
    size_t tip = n - 1;
    double big = 0, bigr = 0, sb = 1, sr = 1;
    for (int d = 0; d < 3; d++) {
      double u = v[(6 * tip + d) * dim], b = v[(6 * tip + 3 + d) * dim];
      if (fabs(u) > big) big = fabs(u), sb = u > 0 ? 1 : -1;
      if (fabs(b) > bigr) bigr = fabs(b), sr = b > 0 ? 1 : -1;
    }
    /* a translation below 1e-9 of the rotation (times length) is rounding */
    double sgn = big > 1e-9 * bigr * c->length ? sb : sr;
    for (size_t g = 0; g < dim; g++)
      a->phi[g * N + k] = sgn * v[g * dim];
    a->sigma[k] = sqrt(w2[k]);
    a->delta[k] = c->delta;
    int f = family(c, Md, a->phi + k, N);
    count[f]++;
    char base[32];
    if (f < 2)
      snprintf(base, sizeof base, "bend_%d", b_index(c->axis, 1 + f) % 3 + 1);
    else
      snprintf(base, sizeof base, "%s", f == 2 ? "torsion" : "axial");
    if (count[f] == 1)
      snprintf(label_at(a, k), CONING_APPENDAGE_LABEL, "%.16s", base);
    else
      snprintf(label_at(a, k), CONING_APPENDAGE_LABEL, "%.12s#%d", base,
               count[f] % 1000);
  }
  /* dsygv's vectors are M-orthonormal to ~1e-14; 1e-9 leaves room for
   * n = 400 while still catching any assembly error */
  if ((rc = coning_appendage_finish(a, 1e-9, err))) goto done;
done:
  free(K);
  free(K0);
  free(M);
  free(w2);
  free(Md);
  if (rc) {
    coning_appendage_free(a);
    return rc;
  }
  *out = a;
  return CONING_OK;
}

/* ---- representative baseline (002 Table 1) ------------------------------- */

#define SLUG 14.593902937206364 /* kg */
#define FT   0.3048             /* m */

void coning_cantilever_baseline(coning_cantilever *c)
{
  /* Table 1: appendage mass 26.9 slug, n = 26, 3 modes, sigma1 = sigma2 =
   * 2.0 Hz, sigma3 = 2.1 Hz, delta = 0.01. The paper gives no geometry or
   * mode shapes; ours (docs/flexible-simplified.md) is a mast along b3 from
   * Q (R = 0, as the simplified model assumes) carrying a tip reflector,
   * because the simplified model's single particle mu at r3 is nearest to a
   * tip-dominated appendage and Table 3's large torsional frequency shift
   * needs nearly all of the despun axial inertia in the torsion mode:
   *   mast 6.9 slug, section radius of gyration 0.5 ft;
   *   reflector 20 slug, 380 slug ft^2 axial, 190 slug ft^2 transverse
   *   (a 12-ft disc), leaving 760 - 360 - 381.7 = 18.3 slug ft^2 of the
   *   Table 1 I33 for the rigid platform;
   *   length L from the transverse inertia about Q (exact for any n):
   *   (m_b/3 + m_t) L^2 + m_b rho_t^2 + J_t = mu r3^2 = 1197.2 slug ft^2. */
  coning_cantilever_defaults(c);
  snprintf(c->name, sizeof c->name, "baseline");
  c->n = 26;
  c->nmodes = 3;
  c->axis = 3;
  c->mass = 6.9 * SLUG;
  c->rho_a = 0.5 * FT;
  c->rho_t = NAN; /* rho_a/sqrt 2 */
  c->tip_mass = 20.0 * SLUG;
  c->tip_J_axial = 380.0 * SLUG * FT * FT;
  c->tip_J_trans = 190.0 * SLUG * FT * FT;
  c->tip_offset = 0;
  const double rho_t2 = c->rho_a * c->rho_a / 2;
  const double target = CONING_FLEX_MU_R3SQ_SLUGFT2 * CONING_SLUG_FT2;
  c->length = sqrt((target - c->mass * rho_t2 - c->tip_J_trans) /
                   (c->mass / 3 + c->tip_mass));
  c->delta = 0.01;
  c->tune_y = c->tune_z = 2 * M_PI * 2.0;
  c->tune_torsion = 2 * M_PI * 2.1;
}

int coning_appendage_baseline(coning_appendage **out, coning_err *err)
{
  coning_cantilever c;
  coning_cantilever_baseline(&c);
  int rc = coning_appendage_cantilever(out, &c, err);
  if (rc == CONING_OK)
    snprintf((*out)->source, sizeof(*out)->source, "builtin:baseline");
  return rc;
}

/* ---- calibrated representative baseline (002 Tables 2-3) ----------------- */

/* Free parameters of builtin:calibrated, fitted (tests/flex_calibrated_test.c
 * repeats the fit with GSL multiroot from a distant start) so that the full
 * Table 1 vehicle's spinning appendage frequencies equal Table 3's 2.67,
 * 3.01 and 19.42 Hz (docs/flexible.md, "The calibrated appendage"). */
#define CAL_LENGTH 1.7646354 /* m, mast length */
#define CAL_JAX    394.20126 /* slug ft^2, reflector axial inertia */
#define CAL_S      0.7658964 /* share of it about b2 (the rest about b1) */

void coning_cantilever_calibrated_set(coning_cantilever *c, double length,
                                      double J_axial, double s)
{
  /* the baseline mast (6.9 slug, radius of gyration 0.5 ft, root at Q, 26
   * sub-bodies, tuned to 2.0/2.0/2.1 Hz, delta 0.01) and 20-slug tip
   * reflector, with three changes: the length, and the reflector is a
   * flat plate normal to b3 (perpendicular axes: J3 = J1 + J2) that is
   * not axisymmetric (J2 = s J3 about b2, J1 = (1 - s) J3 about b1) */
  coning_cantilever_baseline(c);
  snprintf(c->name, sizeof c->name, "calibrated");
  c->length = length;
  c->tip_J_axial = J_axial;
  c->tip_J_trans = (1.0 - s) * J_axial; /* local y = b1 */
  c->tip_J_trans2 = s * J_axial;        /* local z = b2 */
}

void coning_cantilever_calibrated(coning_cantilever *c)
{
  coning_cantilever_calibrated_set(c, CAL_LENGTH, CAL_JAX * SLUG * FT * FT,
                                   CAL_S);
}

int coning_appendage_calibrated(coning_appendage **out, coning_err *err)
{
  coning_cantilever c;
  coning_cantilever_calibrated(&c);
  int rc = coning_appendage_cantilever(out, &c, err);
  if (rc == CONING_OK)
    snprintf((*out)->source, sizeof(*out)->source, "builtin:calibrated");
  return rc;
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

/* ---- the model `flex_appendage`: fixed-base vibration ---------------------
 * 002 Eq. (7) with the platform held (theta = 0), F = 0 and lambda = 0:
 *   eta_k'' + 2 delta_k sigma_k eta_k' + sigma_k^2 eta_k = 0,
 * state [eta_1 .. eta_N, eta_1' .. eta_N']. With Phi^T M Phi = E the
 * appendage's energy is E = 1/2 sum_k (eta_k'^2 + sigma_k^2 eta_k^2). */

#define FP coning_appendage_fixed_params

static const coning_param fixed_params[] = {
    {"appendage", "1", CONING_STR, CONING_SEC_PARAM, offsetof(FP, src), NAN, 0,
     0, CONING_F_PATH, NULL, CONING_APPENDAGE_SRC, 0,
     "appendage data: a modal-data file (docs/appendage-format.md, relative "
     "to the deck's directory) or builtin:baseline (default) / "
     "builtin:calibrated / "
     "builtin:particle:MU:R3:SIGMA"},
    {"delta", "1", CONING_REAL, CONING_SEC_PARAM, offsetof(FP, delta_set), NAN,
     0, 1, CONING_F_DERIVED_OK, NULL, 0, 0,
     "override of every modal damping ratio delta_k (002 Eq. 7; default: "
     "the data's)"},
    {"eta", "1", CONING_VEC, CONING_SEC_INITIAL, offsetof(FP, eta0), 0,
     -INFINITY, INFINITY, 0, NULL, CONING_APPENDAGE_MAX_MODES,
     offsetof(FP, eta0_n),
     "initial modal coordinates eta_k, SI (sqrt(kg) m; Phi^T M Phi = E)"},
    {"deta", "1", CONING_VEC, CONING_SEC_INITIAL, offsetof(FP, deta0), 0,
     -INFINITY, INFINITY, 0, NULL, CONING_APPENDAGE_MAX_MODES,
     offsetof(FP, deta0_n), "initial modal rates eta_k', SI (sqrt(kg) m/s)"},
};

static const coning_quantity fixed_derived[] = {
    {"nmodes", "1", "", 1, offsetof(FP, nmodes_d), "retained modes N"},
    {"E0", "J", "", 1, offsetof(FP, E0), "initial energy"},
};

enum {
  FO_U1,
  FO_U2,
  FO_U3,
  FO_B1,
  FO_B2,
  FO_B3,
  FO_E,
  FO_ETA1,
  FO_ETA2,
  FO_ETA3,
  FO_N
};
static const coning_quantity fixed_outputs[FO_N] = {
    {"tip_u1", "m", "", 1, 0, "pointing sub-body translation u1"},
    {"tip_u2", "m", "", 1, 0, "pointing sub-body translation u2"},
    {"tip_u3", "m", "", 1, 0, "pointing sub-body translation u3"},
    {"tip_beta1", "rad", "deg", 180.0 / M_PI, 0,
     "pointing sub-body rotation beta1"},
    {"tip_beta2", "rad", "deg", 180.0 / M_PI, 0,
     "pointing sub-body rotation beta2"},
    {"tip_beta3", "rad", "deg", 180.0 / M_PI, 0,
     "pointing sub-body rotation beta3 (torsion)"},
    {"energy", "J", "", 1, 0, "appendage energy"},
    {"eta1", "1", "", 1, 0, "modal coordinate 1, sqrt(kg) m"},
    {"eta2", "1", "", 1, 0, "modal coordinate 2 (0 if N < 2)"},
    {"eta3", "1", "", 1, 0, "modal coordinate 3 (0 if N < 3)"},
};
static const int fixed_plot[] = {FO_U1, FO_U2, FO_B3, FO_E, -1};

static double fixed_energy(const FP *p, const double y[])
{
  const size_t N = p->app->nmodes;
  double e = 0;
  for (size_t k = 0; k < N; k++) {
    const double s = p->app->sigma[k];
    e += y[N + k] * y[N + k] + s * s * y[k] * y[k];
  }
  return 0.5 * e;
}

static void fixed_release(void *vp)
{
  FP *p = vp;
  coning_appendage_free(p->app);
  p->app = NULL;
}

static size_t fixed_dim(const void *vp)
{
  const FP *p = vp;
  return p->app ? 2 * p->app->nmodes : 0;
}

static int fixed_init(const void *vp, double y0[], coning_err *err)
{
  const FP *p = vp;
  const size_t N = p->app->nmodes;
  (void)err;
  for (size_t k = 0; k < N; k++) {
    y0[k] = k < p->eta0_n ? p->eta0[k] : 0.0;
    y0[N + k] = k < p->deta0_n ? p->deta0[k] : 0.0;
  }
  return CONING_OK;
}

static int fixed_derive(void *vp, coning_err *err)
{
  FP *p = vp;
  coning_appendage_free(p->app);
  p->app = NULL;
  const char *src = p->src[0] ? p->src : "builtin:baseline";
  int rc = coning_appendage_load(&p->app, src, NULL, NULL, err);
  if (rc) return coning_err_prefix(err, "parameters.appendage: ");
  const size_t N = p->app->nmodes;
  if (p->eta0_n > N || p->deta0_n > N)
    return coning_errf(err, CONING_EINPUT,
                       "initial.%s: expected at most N = %zu values (the "
                       "appendage's modes), got %zu",
                       p->eta0_n > N ? "eta" : "deta", N,
                       p->eta0_n > N ? p->eta0_n : p->deta0_n);
  if (!isnan(p->delta_set))
    for (size_t k = 0; k < N; k++)
      p->app->delta[k] = p->delta_set;
  p->nmodes_d = (double)N;
  double y[2 * CONING_APPENDAGE_MAX_MODES];
  fixed_init(p, y, err);
  p->E0 = fixed_energy(p, y);
  return CONING_OK;
}

static int fixed_rhs(double t, const double y[], double dydt[], void *vp)
{
  const FP *p = vp;
  const size_t N = p->app->nmodes;
  (void)t;
  for (size_t k = 0; k < N; k++) {
    const double s = p->app->sigma[k], d = p->app->delta[k];
    dydt[k] = y[N + k];
    dydt[N + k] = -2 * d * s * y[N + k] - s * s * y[k]; /* 002 Eq. (7) */
    if (!isfinite(dydt[N + k])) return GSL_EBADFUNC;
  }
  return GSL_SUCCESS;
}

static int fixed_jac(double t, const double y[], double *J, double dfdt[],
                     void *vp)
{
  const FP *p = vp;
  const size_t N = p->app->nmodes, n2 = 2 * N;
  (void)t, (void)y;
  memset(J, 0, n2 * n2 * sizeof *J);
  for (size_t k = 0; k < N; k++) {
    const double s = p->app->sigma[k], d = p->app->delta[k];
    J[k * n2 + N + k] = 1;
    J[(N + k) * n2 + k] = -s * s;
    J[(N + k) * n2 + N + k] = -2 * d * s;
  }
  for (size_t i = 0; i < n2; i++)
    dfdt[i] = 0;
  return GSL_SUCCESS;
}

static void fixed_output(double t, const double y[], const void *vp,
                         double out[])
{
  const FP *p = vp;
  const coning_appendage *a = p->app;
  const size_t N = a->nmodes;
  (void)t;
  for (int d = 0; d < 3; d++) {
    double u = 0, b = 0;
    for (size_t k = 0; k < N; k++) {
      u += a->point_u[d * N + k] * y[k];
      b += a->point_beta[d * N + k] * y[k];
    }
    out[FO_U1 + d] = u;
    out[FO_B1 + d] = b;
  }
  out[FO_E] = fixed_energy(p, y);
  for (size_t k = 0; k < 3; k++)
    out[FO_ETA1 + k] = k < N ? y[k] : 0.0;
}

static const char *fixed_state_name(const void *vp, size_t i)
{
  (void)vp, (void)i;
  return NULL; /* "y[i]": eta_(i+1), then the rates */
}

const coning_model coning_model_flex_appendage = {
    .name = "flex_appendage",
    .cite = "002 Eqs. (5), (7) (fixed base)",
    .doc = "one flexible appendage on a fixed base: modal data from a file "
           "or the cantilever generator (Gale & Likins)",
    .params = fixed_params,
    .nparams = sizeof fixed_params / sizeof fixed_params[0],
    .derived = fixed_derived,
    .nderived = sizeof fixed_derived / sizeof fixed_derived[0],
    .outputs = fixed_outputs,
    .noutputs = FO_N,
    .params_size = sizeof(FP),
    .dim = fixed_dim,
    .derive = fixed_derive,
    .release = fixed_release,
    .init = fixed_init,
    .rhs = fixed_rhs,
    .jac = fixed_jac,
    .output = fixed_output,
    .state_name = fixed_state_name,
    .cone_output = -1,
    .phase_output = -1,
    .plot_outputs = fixed_plot,
};
