/* tests/spinner_util.h -- helpers of the spinner's tests: the linearisation
 * of the attitude-free dynamics about a relative equilibrium (central
 * differences of the right-hand side) and its eigenvalues, root matching,
 * and reading a series. */
#ifndef CONING_TEST_SPINNER_UTIL_H
#define CONING_TEST_SPINNER_UTIL_H
#include <complex.h>
#include <gsl/gsl_eigen.h>
#include "util.h"
#include "coning/spinner.h"

/* The reduced state: everything but the quaternion, the work integrals and
 * the yo-yo phase (the torque-free dynamics do not depend on the attitude:
 * linear_stability.md section 2). */
TUNUSED static size_t sp_reduced(const coning_spinner_params *p, size_t *idx)
{
  size_t n = 0;
  for (size_t i = p->i_coord; i < p->i_work; i++)
    idx[n++] = i;
  return n;
}

/* Eigenvalues (re, im) of the Jacobian of the reduced dynamics at y0, by
 * central differences: step 1e-6 max(1, |y_j|), truncation ~1e-12 of the
 * entries and rounding ~1e-10 of |f|, so the eigenvalues carry ~9 digits.
 * Returns the count, or 0 on failure. */
TUNUSED static size_t sp_eigs(const coning_model *m, const void *p,
                              const double *y0, double *re, double *im)
{
  const coning_spinner_params *sp = p;
  const size_t dim = coning_model_dim(m, p);
  size_t idx[256];
  const size_t n = sp_reduced(sp, idx);
  void *ws = NULL;
  coning_err err;
  if (coning_model_ws_alloc(m, p, &ws, &err)) return 0;
  double *y = malloc(dim * sizeof *y), *fp = malloc(dim * sizeof *fp),
         *fm = malloc(dim * sizeof *fm), *J = malloc(n * n * sizeof *J);
  memcpy(y, y0, dim * sizeof *y);
  for (size_t j = 0; j < n; j++) {
    const size_t k = idx[j];
    const double h = 1e-6 * fmax(1.0, fabs(y0[k]));
    y[k] = y0[k] + h;
    m->rhs(0.0, y, fp, p, ws);
    y[k] = y0[k] - h;
    m->rhs(0.0, y, fm, p, ws);
    y[k] = y0[k];
    for (size_t i = 0; i < n; i++)
      J[i * n + j] = (fp[idx[i]] - fm[idx[i]]) / (2 * h);
  }
  gsl_matrix_view Jv = gsl_matrix_view_array(J, n, n);
  gsl_vector_complex *ev = gsl_vector_complex_alloc(n);
  gsl_eigen_nonsymm_workspace *w = gsl_eigen_nonsymm_alloc(n);
  const int st = gsl_eigen_nonsymm(&Jv.matrix, ev, w);
  for (size_t i = 0; i < n; i++) {
    const gsl_complex z = gsl_vector_complex_get(ev, i);
    re[i] = GSL_REAL(z);
    im[i] = GSL_IMAG(z);
  }
  gsl_eigen_nonsymm_free(w);
  gsl_vector_complex_free(ev);
  free(y), free(fp), free(fm), free(J);
  coning_model_ws_free(m, ws);
  return st ? 0 : n;
}

/* The eigenvalue nearest the root r, relative distance |ev - r|/|r|. */
TUNUSED static double sp_nearest(const double *re, const double *im, size_t n,
                                 double complex r, double complex *got)
{
  double best = INFINITY;
  for (size_t i = 0; i < n; i++) {
    const double complex e = re[i] + I * im[i];
    const double d = cabs(e - r) / cabs(r);
    if (d < best) {
      best = d;
      if (got) *got = e;
    }
  }
  return best;
}

/* The largest real part among eigenvalues with |im| near w (the nutation
 * mode), or among all non-zero ones when w < 0. */
TUNUSED static double sp_mode_near(const double *re, const double *im, size_t n,
                                   double w, double *freq)
{
  double best = INFINITY, r = NAN;
  for (size_t i = 0; i < n; i++) {
    const double d = fabs(fabs(im[i]) - w);
    if (im[i] > 0 && d < best) best = d, r = re[i], *freq = im[i];
  }
  return r;
}

/* The initial state of a case. */
TUNUSED static double *sp_y0(const tcase *t)
{
  const size_t dim = coning_model_dim(t->c.model, t->c.p);
  double *y = calloc(dim, sizeof *y);
  coning_err err;
  t->c.model->init(t->c.p, y, &err);
  return y;
}

/* Column c of a series at row i. */
#define SP_AT(s, i, c) ((s).v[(size_t)(i) * (s).w + (c)])
#endif
