/* src/analysis/linstab/linstab.c -- linear stability about a steady motion,
 * for any model with a `steady` hook (coning/linstab.h; the theory is
 * /work/notes/spinner/linear_stability.md, docs/linear-stability.md).
 *
 * Reduced system. The hook keeps n components of the state (x_i =
 * y[idx_i]) and holds the others -- cyclic coordinates: attitude, rotor
 * angles -- at their steady values, or gives a chart of its own (s->f).
 * The Jacobian A = dg/dx of the reduced right-hand side g at the steady
 * point is the model's analytic one (its jac restricted to the kept
 * components, or the chart's) or central differences
 *   A_ij = (g_i(x + h_j e_j) - g_i(x - h_j e_j)) / (2 h_j),
 *   h_j = eps^(1/3) max(|x_j|, scale_j)
 * (truncation O(h^2), rounding O(eps/h): both ~eps^(2/3) relative at this
 * step), checked by repeating with h_j/2: |A(h/2) - A(h)|/3 estimates the
 * error of A(h/2), and Richardson's (4 A(h/2) - A(h))/3 is used. An
 * analytic Jacobian is checked against differences the same way.
 *
 * Zero roots. Each conserved quantity C(x) gives a left null vector:
 * d(grad C . g)/dx = 0 and g(x*) = 0 give grad C^T A = 0. Each cyclic
 * coordinate kept (a column of A that is zero, or a direction the hook
 * names) gives a right one. A root is a zero root when |s| <= zero_tol x
 * the spectral radius and its right eigenvector (scaled by the
 * coordinates' natural sizes) lies >= null_share in the span of the
 * declared right directions, or its left one in the span of the
 * gradients -- as `stability` does for seed 002 (a defective pair, a
 * cyclic angle and its rate, is resolved by dgeev only to ~sqrt(eps) of
 * the radius, hence the default 1e-6).
 *
 * Modes are labelled by the coordinate group (a position and its rate)
 * holding the largest share of the scaled eigenvector, |v_i / scale_i|^2,
 * and named by the kind the hook gives it.
 *
 * Periodic steady motion (s->period = T > 0): the monodromy matrix Phi(T)
 * of dPhi/dt = A(t) Phi, Phi(t0) = E, integrated along the steady solution
 * with the model's events (sampled-data holds); at an event y+ = G(y-),
 * Phi+ = dG/dy Phi- (central differences of apply_event, exact for the
 * linear resets of a hold). Multipliers mu = eig Phi(T), exponents
 * s = ln(mu)/T (imaginary part modulo 2 pi/T: the principal branch). */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "coning/integrate.h"
#include "coning/linalg.h"
#include "coning/linstab.h"

struct coning_linstab {
  const coning_model *m;
  coning_linstab_opts o;
  size_t cap; /* dim capacity of every array */
  /* the steady motion */
  coning_steady st;
  double *y, *x, *scale, *weight, *advance, *nullrows, *consrows;
  size_t *idx;
  int *kind, *group;
  /* scratch */
  double *yy, *fy, *fp, *fm, *xp;
  double *J, *J2, *A, *vl, *vr, *wr, *wi, *basisN, *basisC, *en;
  coning_linstab_mode *modes;
  coning_linstab_result r;
  const void *p; /* parameters of the evaluation in progress */
  void *ws;      /* the model's workspace for them */
  size_t nrhs;
};

void coning_linstab_opts_default(coning_linstab_opts *o)
{
  memset(o, 0, sizeof *o);
  o->jacobian = CONING_LINSTAB_JAC_AUTO;
  o->step = 0.0;
  o->check = 1;
  o->zero_tol = 1e-6;
  o->null_share = 0.99;
  o->verdict_tol = 1e-9;
  o->rtol = 1e-12;
  o->vectors = 1;
}

static void free_arrays(coning_linstab *w)
{
  free(w->y), free(w->x), free(w->scale), free(w->weight), free(w->advance);
  free(w->nullrows);
  free(w->consrows), free(w->idx), free(w->kind), free(w->group);
  free(w->yy), free(w->fy), free(w->fp), free(w->fm), free(w->xp);
  free(w->J), free(w->J2), free(w->A), free(w->vl), free(w->vr);
  free(w->wr), free(w->wi), free(w->basisN), free(w->basisC), free(w->en);
  free(w->modes);
  w->y = w->x = w->scale = w->weight = w->advance = NULL;
  w->nullrows = w->consrows = NULL;
  w->idx = NULL, w->kind = w->group = NULL;
  w->yy = w->fy = w->fp = w->fm = w->xp = NULL;
  w->J = w->J2 = w->A = w->vl = w->vr = w->wr = w->wi = NULL;
  w->basisN = w->basisC = w->en = NULL;
  w->modes = NULL;
  w->cap = 0;
}

static int grow(coning_linstab *w, size_t dim, coning_err *err)
{
  if (dim <= w->cap) return CONING_OK;
  free_arrays(w);
  const size_t d = dim, d2 = dim * dim, k = CONING_STEADY_MAX_NULL + dim;
  w->y = malloc(d * sizeof *w->y);
  w->x = malloc(d * sizeof *w->x);
  w->scale = malloc(d * sizeof *w->scale);
  w->weight = malloc(d * sizeof *w->weight);
  w->advance = malloc(d * sizeof *w->advance);
  w->nullrows = malloc(CONING_STEADY_MAX_NULL * d * sizeof *w->nullrows);
  w->consrows = malloc(CONING_STEADY_MAX_NULL * d * sizeof *w->consrows);
  w->idx = malloc(d * sizeof *w->idx);
  w->kind = malloc(d * sizeof *w->kind);
  w->group = malloc(d * sizeof *w->group);
  w->yy = malloc(d * sizeof *w->yy);
  w->fy = malloc(d * sizeof *w->fy);
  w->fp = malloc(d * sizeof *w->fp);
  w->fm = malloc(d * sizeof *w->fm);
  w->xp = malloc(d * sizeof *w->xp);
  w->J = malloc(d2 * sizeof *w->J);
  w->J2 = malloc(d2 * sizeof *w->J2);
  w->A = malloc(d2 * sizeof *w->A);
  w->vl = malloc(d2 * sizeof *w->vl);
  w->vr = malloc(d2 * sizeof *w->vr);
  w->wr = malloc(d * sizeof *w->wr);
  w->wi = malloc(d * sizeof *w->wi);
  w->basisN = malloc(k * d * sizeof *w->basisN);
  w->basisC = malloc(k * d * sizeof *w->basisC);
  w->en = malloc(3 * d * sizeof *w->en);
  w->modes = malloc(d * sizeof *w->modes);
  if (!w->y || !w->x || !w->scale || !w->weight || !w->advance ||
      !w->nullrows || !w->consrows || !w->idx || !w->kind || !w->group ||
      !w->yy || !w->fy || !w->fp || !w->fm || !w->xp || !w->J || !w->J2 ||
      !w->A || !w->vl || !w->vr || !w->wr || !w->wi || !w->basisN ||
      !w->basisC || !w->en || !w->modes) {
    free_arrays(w);
    return coning_errf(err, CONING_ENOMEM,
                       "linear stability: out of memory (dimension %zu)", dim);
  }
  w->cap = dim;
  return CONING_OK;
}

coning_linstab *coning_linstab_alloc(const coning_model *m,
                                     const coning_linstab_opts *o,
                                     coning_err *err)
{
  if (!m->steady) {
    coning_errf(err, CONING_EINPUT,
                "model %s declares no steady motion (linear_stability needs "
                "its `steady` hook)",
                m->name);
    return NULL;
  }
  coning_linstab *w = calloc(1, sizeof *w);
  if (!w) {
    coning_errf(err, CONING_ENOMEM, "linear stability: out of memory");
    return NULL;
  }
  w->m = m;
  if (o)
    w->o = *o;
  else
    coning_linstab_opts_default(&w->o);
  if (!(w->o.step > 0)) w->o.step = cbrt(DBL_EPSILON);
  return w;
}

void coning_linstab_free(coning_linstab *w)
{
  if (!w) return;
  free_arrays(w);
  free(w);
}

const char *coning_linstab_verdict_name(int v)
{
  return v == CONING_LINSTAB_STABLE     ? "stable"
         : v == CONING_LINSTAB_MARGINAL ? "marginal"
                                        : "unstable";
}

const char *coning_linstab_kind_name(int k)
{
  static const char *const names[CONING_COORD_NKIND] = {
      "other",    "nutation", "spin",     "rotor", "damper",
      "flexible", "control",  "attitude", "path"};
  return k >= 0 && k < CONING_COORD_NKIND ? names[k] : "other";
}

const char *coning_linstab_coord_name(const coning_linstab *w, size_t i,
                                      char *buf, size_t len)
{
  const coning_steady *s = &w->st;
  const char *nm = NULL;
  if (i < s->n) {
    if (s->name) nm = s->name(w->p, s->f ? i : s->idx[i]);
    if (!nm && !s->f && w->m->state_name)
      nm = w->m->state_name(w->p, s->idx[i]);
  }
  if (nm) return nm;
  if (s->f || i >= s->n)
    snprintf(buf, len, "x[%zu]", i);
  else
    snprintf(buf, len, "y[%zu]", s->idx[i]);
  return buf;
}

/* ---- the reduced right-hand side ------------------------------------------ */

/* g(x) at time t into gx[n]; y is the full state the kept components are
 * written into (the others: their steady values). */
static int g_eval(coning_linstab *w, double t, const double *x, double *gx)
{
  const coning_steady *s = &w->st;
  w->nrhs++;
  if (s->f) return s->f(t, x, gx, w->p, w->ws);
  memcpy(w->yy, w->y, s->dim * sizeof *w->yy);
  for (size_t i = 0; i < s->n; i++)
    w->yy[s->idx[i]] = x[i];
  const int rc = w->m->rhs(t, w->yy, w->fy, w->p, w->ws);
  for (size_t i = 0; i < s->n; i++)
    gx[i] = w->fy[s->idx[i]];
  return rc;
}

/* Central-difference Jacobian at (t, x) with relative step `rel` into J. */
static int jac_fd(coning_linstab *w, double t, const double *x, double rel,
                  double *J)
{
  const size_t n = w->st.n;
  memcpy(w->xp, x, n * sizeof *w->xp);
  for (size_t j = 0; j < n; j++) {
    const double h = rel * fmax(fabs(x[j]), w->st.scale[j]);
    w->xp[j] = x[j] + h;
    int rc = g_eval(w, t, w->xp, w->fp);
    w->xp[j] = x[j] - h;
    if (!rc) rc = g_eval(w, t, w->xp, w->fm);
    w->xp[j] = x[j];
    if (rc) return rc;
    /* the actual spacing, (x + h) - (x - h) in floating point */
    const double dh = (x[j] + h) - (x[j] - h);
    for (size_t i = 0; i < n; i++)
      J[i * n + j] = (w->fp[i] - w->fm[i]) / dh;
  }
  return GSL_SUCCESS;
}

/* The model's analytic Jacobian at (t, x), reduced, into J; 1 if there is
 * none. */
static int jac_analytic(coning_linstab *w, double t, const double *x, double *J,
                        int *rc)
{
  const coning_steady *s = &w->st;
  const size_t n = s->n, d = s->dim;
  *rc = 0;
  if (s->f) {
    if (!s->jac) return 1;
    *rc = s->jac(t, x, J, w->p, w->ws);
    return 0;
  }
  if (!w->m->jac) return 1;
  /* the full d x d matrix needs room beyond n x n: vl is d x d */
  double *full = w->vl, *dfdt = w->fp;
  memcpy(w->yy, w->y, d * sizeof *w->yy);
  for (size_t i = 0; i < n; i++)
    w->yy[s->idx[i]] = x[i];
  *rc = w->m->jac(t, w->yy, full, dfdt, w->p, w->ws);
  for (size_t i = 0; i < n; i++)
    for (size_t j = 0; j < n; j++)
      J[i * n + j] = full[s->idx[i] * d + s->idx[j]];
  return 0;
}

static double max_abs(const double *a, size_t n)
{
  double m = 0;
  for (size_t i = 0; i < n; i++)
    m = fmax(m, fabs(a[i]));
  return m;
}

/* The Jacobian at the steady point into w->J, with the error estimate. */
static int jacobian(coning_linstab *w, coning_err *err)
{
  const coning_steady *s = &w->st;
  const size_t n = s->n;
  coning_linstab_result *r = &w->r;
  r->jac_err = NAN;
  r->jac_worst = 0;
  int rc = 0, have = 0;
  if (w->o.jacobian != CONING_LINSTAB_JAC_NUMERICAL) {
    have = !jac_analytic(w, s->t0, w->x, w->J, &rc);
    if (!have && w->o.jacobian == CONING_LINSTAB_JAC_ANALYTIC)
      return coning_errf(err, CONING_EINPUT,
                         "run: jacobian: model %s has no analytic Jacobian "
                         "for its steady motion (use auto or numerical)",
                         w->m->name);
    if (rc)
      return coning_errf(err, CONING_ENUMERIC,
                         "linear stability: the analytic Jacobian failed at "
                         "the steady state (status %d)",
                         rc);
  }
  r->analytic = have;
  if (have && !w->o.check) return CONING_OK;
  /* differences: at the step, and at half of it for the check */
  double *Jh = have ? w->J2 : w->J, *Jh2 = w->A;
  if ((rc = jac_fd(w, s->t0, w->x, w->o.step, Jh)))
    return coning_errf(err, CONING_ENUMERIC,
                       "linear stability: the right-hand side failed (status "
                       "%d) near the steady state, within a difference step",
                       rc);
  if (!have && !w->o.check) return CONING_OK;
  if (!have && (rc = jac_fd(w, s->t0, w->x, 0.5 * w->o.step, Jh2)))
    return coning_errf(err, CONING_ENUMERIC,
                       "linear stability: the right-hand side failed (status "
                       "%d) near the steady state",
                       rc);
  const double big = fmax(max_abs(have ? w->J : Jh2, n * n), DBL_MIN);
  double worst = 0;
  for (size_t j = 0; j < n; j++) {
    double e = 0;
    for (size_t i = 0; i < n; i++) {
      const double a = have ? w->J[i * n + j] : Jh2[i * n + j];
      const double b = Jh[i * n + j];
      /* analytic: its distance from differences; differences: the
       * Richardson estimate of the error of A(h/2) */
      e = fmax(e, have ? fabs(a - b) : fabs(a - b) / 3.0);
      if (!have) w->J[i * n + j] = (4.0 * a - b) / 3.0;
    }
    if (e / big > worst) worst = e / big, r->jac_worst = j;
  }
  r->jac_err = worst;
  return CONING_OK;
}

/* ---- subspaces and shares -------------------------------------------------- */

/* Orthonormalise the nr rows (length n) at src into dst (modified
 * Gram-Schmidt; a row dependent on the earlier ones is dropped); returns
 * the rank. */
static size_t orthonormal(const double *src, size_t nr, size_t n, double *dst)
{
  size_t k = 0;
  for (size_t r = 0; r < nr; r++) {
    double *q = dst + k * n;
    memcpy(q, src + r * n, n * sizeof *q);
    double n0 = 0;
    for (size_t i = 0; i < n; i++)
      n0 += q[i] * q[i];
    n0 = sqrt(n0);
    if (!(n0 > 0)) continue;
    for (size_t b = 0; b < k; b++) {
      const double *e = dst + b * n;
      double d = 0;
      for (size_t i = 0; i < n; i++)
        d += e[i] * q[i];
      for (size_t i = 0; i < n; i++)
        q[i] -= d * e[i];
    }
    double nn = 0;
    for (size_t i = 0; i < n; i++)
      nn += q[i] * q[i];
    nn = sqrt(nn);
    if (!(nn > 1e-10 * n0)) continue; /* in the span already */
    for (size_t i = 0; i < n; i++)
      q[i] /= nn;
    k++;
  }
  return k;
}

/* Share of the complex vector (re, im) in the span of the k orthonormal
 * rows of Q. */
static double span_share(const double *Q, size_t k, size_t n, const double *re,
                         const double *im)
{
  double tot = 0, in = 0;
  for (size_t i = 0; i < n; i++)
    tot += re[i] * re[i] + im[i] * im[i];
  for (size_t b = 0; b < k; b++) {
    double dr = 0, di = 0;
    for (size_t i = 0; i < n; i++)
      dr += Q[b * n + i] * re[i], di += Q[b * n + i] * im[i];
    in += dr * dr + di * di;
  }
  return tot > 0 ? in / tot : 0.0;
}

static int cmp_mode(const void *a, const void *b)
{
  const coning_linstab_mode *x = a, *y = b;
  if (x->zero != y->zero) return x->zero ? -1 : 1;
  if (x->freq != y->freq) return x->freq < y->freq ? -1 : 1;
  return x->re < y->re ? -1 : x->re > y->re;
}

/* ---- roots and modes ------------------------------------------------------- */

/* Eigen-decomposition of the n x n matrix M (row-major, kept) into modes.
 * floquet: M is a monodromy over period T, roots are ln(mu)/T and a zero
 * root is mu = 1. */
static int roots(coning_linstab *w, const double *M, double T, coning_err *err)
{
  const coning_steady *s = &w->st;
  coning_linstab_result *r = &w->r;
  const size_t n = s->n;
  const int floquet = T > 0;
  memcpy(w->A, M, n * n * sizeof *w->A);
  const int vec = w->o.vectors;
  const int left = vec && s->ncons > 0;
  int rc = coning_eig_lr(n, w->A, w->wr, w->wi, left ? w->vl : NULL,
                         vec ? w->vr : NULL, err);
  if (rc) return rc;
  /* the declared directions in scaled coordinates z_i = x_i / scale_i:
   * right vectors scale as x / scale, left ones (gradients) as c scale;
   * plus every structurally zero column of the Jacobian (a cyclic
   * coordinate kept) */
  size_t nN = 0, kN = 0, kC = 0;
  double *tmpN = malloc((CONING_STEADY_MAX_NULL + n) * n * sizeof *tmpN);
  double *tmpC = malloc((CONING_STEADY_MAX_NULL + 1) * n * sizeof *tmpC);
  if (!tmpN || !tmpC) {
    free(tmpN), free(tmpC);
    return coning_errf(err, CONING_ENOMEM, "linear stability: out of memory");
  }
  for (size_t k = 0; k < s->nnull; k++, nN++)
    for (size_t i = 0; i < n; i++)
      tmpN[nN * n + i] = s->null[k * s->dim + i] / s->scale[i];
  if (!floquet) {
    for (size_t j = 0; j < n; j++) {
      int zero = 1;
      for (size_t i = 0; i < n && zero; i++)
        zero = w->J[i * n + j] == 0.0;
      if (!zero) continue;
      memset(tmpN + nN * n, 0, n * sizeof *tmpN);
      tmpN[nN * n + j] = 1.0;
      nN++;
    }
  }
  for (size_t k = 0; k < s->ncons; k++)
    for (size_t i = 0; i < n; i++)
      tmpC[k * n + i] = s->cons[k * s->dim + i] * s->scale[i];
  kN = orthonormal(tmpN, nN, n, w->basisN);
  kC = orthonormal(tmpC, s->ncons, n, w->basisC);
  free(tmpN), free(tmpC);

  /* spectral radius of the roots */
  double rad = 0;
  for (size_t j = 0; j < n; j++) {
    double re = w->wr[j], im = w->wi[j];
    if (floquet) {
      const double mod = hypot(re, im);
      /* a reset's multiplier (zero to rounding, below): its ln|mu| is the
       * rounding's, no rate of the motion */
      if (!(mod > 1e-12)) continue;
      re = log(mod) / T;
      im = atan2(im, w->wr[j]) / T;
    }
    rad = fmax(rad, hypot(re, im));
  }
  r->radius = rad;
  const double ztol = w->o.zero_tol * rad;
  double *zr = w->fp, *zi = w->fm, *lr = w->xp, *li = w->yy; /* n each */
  r->nmodes = r->nzero = 0;
  /* declared directions already given as a zero root's name: a cluster of
   * zero roots is named by distinct directions where it can be */
  int used_n[CONING_STEADY_MAX_NULL] = {0},
      used_c[CONING_STEADY_MAX_NULL] = {0};
  r->max_re = -INFINITY;
  for (size_t j = 0; j < n; j++) {
    if (w->wi[j] < 0.0) continue; /* the conjugate of j - 1 */
    const int pair = w->wi[j] > 0.0 && j + 1 < n;
    coning_linstab_mode *md = &w->modes[r->nmodes++];
    memset(md, 0, sizeof *md);
    md->pair = pair;
    md->mu_re = md->mu_im = NAN;
    double re = w->wr[j], im = w->wi[j];
    if (floquet) {
      md->mu_re = re, md->mu_im = im;
      const double mod = hypot(re, im);
      re = mod > 0 ? log(mod) / T : -INFINITY;
      im = atan2(w->wi[j], w->wr[j]) / T;
    }
    md->re = re, md->im = im;
    md->freq = fabs(im);
    const double m2 = hypot(re, im);
    md->zeta = m2 > 0 && isfinite(re) ? -re / m2 : 0.0;
    md->tau = re != 0 && isfinite(re) ? 1.0 / fabs(re) : INFINITY;
    md->coord = -1;
    if (!vec) {
      if (re > r->max_re) r->max_re = re;
      snprintf(md->label, sizeof md->label, "-");
      continue;
    }
    for (size_t i = 0; i < n; i++) {
      zr[i] = w->vr[i * n + j] / s->scale[i];
      zi[i] = pair ? w->vr[i * n + j + 1] / s->scale[i] : 0.0;
      if (left) {
        lr[i] = w->vl[i * n + j] * s->scale[i];
        li[i] = pair ? w->vl[i * n + j + 1] * s->scale[i] : 0.0;
      }
    }
    /* the dominant kind of the scaled right vector: each group (a
     * position and its rate) counts by the mean of its members' |z_i|^2
     * (kinetic and potential shares of an oscillator are equal on
     * average), the groups summed by kind; the coordinate named is the
     * largest member of that kind */
    double kshare[CONING_COORD_NKIND] = {0}, tot = 0;
    for (size_t i = 0; i < n; i++) {
      size_t cnt = 0;
      if (s->group[i] >= 0)
        for (size_t q = 0; q < n; q++)
          cnt += s->group[q] == s->group[i];
      const double a = s->weight[i] * (zr[i] * zr[i] + zi[i] * zi[i]) /
                       (double)(cnt ? cnt : 1);
      const int kd = s->kind[i] >= 0 && s->kind[i] < CONING_COORD_NKIND
                         ? s->kind[i]
                         : CONING_COORD_OTHER;
      kshare[kd] += a;
      tot += a;
    }
    int bk = 0;
    for (int q = 1; q < CONING_COORD_NKIND; q++)
      if (kshare[q] > kshare[bk]) bk = q;
    size_t bi = 0;
    double best = -1;
    for (size_t i = 0; i < n; i++) {
      const int kd = s->kind[i] >= 0 && s->kind[i] < CONING_COORD_NKIND
                         ? s->kind[i]
                         : CONING_COORD_OTHER;
      const double a = s->weight[i] * (zr[i] * zr[i] + zi[i] * zi[i]);
      if (kd == bk && a > best) best = a, bi = i;
    }
    best = kshare[bk];
    if (s->energy) {
      /* the model's energy split (unscaled vector): the largest names it */
      double *e = w->en, *ur = e + n, *ui = ur + n;
      for (size_t i = 0; i < n; i++) {
        ur[i] = w->vr[i * n + j];
        ui[i] = pair ? w->vr[i * n + j + 1] : 0.0;
      }
      s->energy(w->p, w->ws, ur, ui, re, im, e);
      double et = 0, em = -INFINITY;
      for (size_t i = 0; i < n; i++) {
        et += fabs(e[i]);
        if (e[i] > em) em = e[i], bi = i;
      }
      best = em;
      tot = et;
    }
    md->coord = (int)bi;
    md->share = tot > 0 ? best / tot : 0.0;
    md->kind = s->kind[bi];
    const double zshare =
        floquet ? hypot(md->mu_re - 1.0, md->mu_im) : hypot(re, im);
    const double ztest = floquet ? w->o.zero_tol : ztol;
    if (zshare <= ztest || rad == 0) {
      const double shN = kN ? span_share(w->basisN, kN, n, zr, zi) : 0.0;
      const double shC =
          kC && left ? span_share(w->basisC, kC, n, lr, li) : 0.0;
      if (shN >= w->o.null_share || shC >= w->o.null_share) {
        md->zero = 1;
        r->nzero += pair ? 2 : 1;
        const char *why = NULL;
        char cb[48];
        /* the declared direction it projects on most (normalised), those
         * already naming a zero root counted a thousandth: a cluster of
         * zero roots gets distinct names where it can */
        const int cons = shC >= w->o.null_share;
        const size_t nd = cons ? s->ncons : s->nnull;
        int *used = cons ? used_c : used_n;
        double bv = -1, braw = -1;
        int kb = -1;
        for (size_t k = 0; k < nd; k++) {
          double dr = 0, di = 0, nn = 0;
          for (size_t i = 0; i < n; i++) {
            const double c = cons ? s->cons[k * s->dim + i] * s->scale[i]
                                  : s->null[k * s->dim + i] / s->scale[i];
            dr += c * (cons ? lr[i] : zr[i]), di += c * (cons ? li[i] : zi[i]);
            nn += c * c;
          }
          const double v = nn > 0 ? (dr * dr + di * di) / nn : 0;
          braw = fmax(braw, v);
          if (v * (used[k] ? 1e-3 : 1.0) > bv)
            bv = v * (used[k] ? 1e-3 : 1.0), kb = (int)k;
        }
        if (kb >= 0) why = cons ? s->cons_name[kb] : s->null_name[kb];
        if (!cons) {
          /* a structurally zero column explains it better: cyclic */
          double cv = -1;
          size_t ci = 0;
          for (size_t i = 0; i < n; i++) {
            const double a = zr[i] * zr[i] + zi[i] * zi[i];
            if (a > cv) cv = a, ci = i;
          }
          if (kb < 0 || braw < 0.5 * cv) {
            char nb[32];
            snprintf(cb, sizeof cb, "cyclic %s",
                     coning_linstab_coord_name(w, ci, nb, sizeof nb));
            why = cb, kb = -1;
          }
        }
        if (kb >= 0) used[kb] = 1;
        snprintf(md->label, sizeof md->label, "zero: %s", why ? why : "?");
        continue;
      }
    }
    if (re > r->max_re) r->max_re = re;
    char nb[32];
    const char *cn = coning_linstab_coord_name(w, bi, nb, sizeof nb);
    if (md->kind == CONING_COORD_NUTATION || md->kind == CONING_COORD_SPIN)
      snprintf(md->label, sizeof md->label, "%s",
               coning_linstab_kind_name(md->kind));
    else
      snprintf(md->label, sizeof md->label, "%s (%s)",
               coning_linstab_kind_name(md->kind), cn);
    /* a multiplier zero to rounding: a reset that forgets (a held sample
     * overwritten at the hold), ln|mu| only the rounding's */
    if (floquet && hypot(md->mu_re, md->mu_im) <= 1e-12)
      snprintf(md->label, sizeof md->label, "reset (mu = 0, %s)", cn);
  }
  qsort(w->modes, r->nmodes, sizeof *w->modes, cmp_mode);
  const double vtol = w->o.verdict_tol * rad;
  r->verdict = r->max_re < -vtol   ? CONING_LINSTAB_STABLE
               : r->max_re <= vtol ? CONING_LINSTAB_MARGINAL
                                   : CONING_LINSTAB_UNSTABLE;
  if (r->max_re == -INFINITY) r->verdict = CONING_LINSTAB_MARGINAL;
  return CONING_OK;
}

/* The nutation root and the energy sink beside it. */
static void nutation_and_sink(coning_linstab *w)
{
  const coning_steady *s = &w->st;
  coning_linstab_result *r = &w->r;
  r->nutation = -1;
  double best = INFINITY;
  for (int pass = 0; pass < 2 && r->nutation < 0; pass++)
    for (size_t k = 0; k < r->nmodes; k++) {
      const coning_linstab_mode *md = &w->modes[k];
      if (md->zero) continue;
      if (pass == 0 && md->kind != CONING_COORD_NUTATION) continue;
      /* nearest the expected frequency, else the least stable */
      const double d =
          isfinite(s->nutation) ? fabs(md->freq - fabs(s->nutation)) : -md->re;
      if (d < best) best = d, r->nutation = (int)k;
    }
  /* not a nutation root when the model expected one at a frequency a
   * factor 2 away (the mode it describes does not exist here) */
  if (r->nutation >= 0 && isfinite(s->nutation) && fabs(s->nutation) > 0) {
    const double q = w->modes[r->nutation].freq / fabs(s->nutation);
    if (!(q > 0.5 && q < 2.0)) r->nutation = -1;
  }
  coning_linstab_sink *k = &r->sink;
  memset(k, 0, sizeof *k);
  k->sigma = k->eig_rate = k->ratio = k->r_max = NAN;
  if (!s->nsink || r->nutation < 0) return;
  k->have = 1;
  double sum = 0, abs_sum = 0, rmax = -INFINITY, lmin = INFINITY;
  for (size_t j = 0; j < s->nsink; j++) {
    sum += s->sink[j].sigma;
    abs_sum += fabs(s->sink[j].sigma);
    if (isfinite(s->sink[j].r)) rmax = fmax(rmax, s->sink[j].r);
    lmin = fmin(lmin, fabs(s->sink[j].lambda));
  }
  k->sigma = sum;
  k->eig_rate = -w->modes[r->nutation].re;
  k->ratio = k->eig_rate / sum;
  k->r_max = isfinite(rmax) ? rmax : NAN;
  k->unreliable = isfinite(rmax) && rmax > 0.05;
  k->cancelling = abs_sum > 0 && fabs(sum) < 0.1 * abs_sum;
  /* lambda_K ~ 0: the carrier turns at the inertial nutation rate; a
   * thousandth of the nutation frequency stands for "near" */
  k->carrier_resonant = lmin < 1e-3 * fmax(w->modes[r->nutation].freq, DBL_MIN);
  /* (5.2) assumes a circular nutation; an elliptical one changes the
   * rigid mode's energy split, to first order in the asymmetry */
  k->asymmetric = fabs(s->asym) > 0.05;
  k->sign_agrees = (sum > 0) == (k->eig_rate > 0);
}

/* ---- Floquet ---------------------------------------------------------------- */

/* The variational system of a periodic steady motion: y (dim) and Phi
 * (n x n), run by the integrator as a model of its own (a table built
 * per evaluation, not a global). */
typedef struct {
  coning_linstab *w;
  size_t dim, n;
  double *J, *xs, *ys, *gp, *gm;
} flo;

static size_t flo_dim(const void *vp)
{
  const flo *f = vp;
  return f->dim + f->n * f->n;
}

/* Reduced Jacobian at (t, y) into f->J. */
static int flo_jac(const flo *f, double t, const double *y)
{
  coning_linstab *w = f->w;
  const coning_steady *s = &w->st;
  for (size_t i = 0; i < f->n; i++)
    f->xs[i] = y[s->idx[i]];
  /* differences and the analytic Jacobian evaluate about y, not the
   * steady state at t0 */
  double *keep = w->y;
  w->y = (double *)y;
  int rc = 0;
  const int an = w->r.analytic && !jac_analytic(w, t, f->xs, f->J, &rc);
  if (!an) rc = jac_fd(w, t, f->xs, w->o.step, f->J);
  w->y = keep;
  return rc;
}

static int flo_rhs(double t, const double y[], double dydt[], const void *vp,
                   void *ws)
{
  const flo *f = vp;
  coning_linstab *w = f->w;
  (void)ws;
  const size_t n = f->n, d = f->dim;
  int rc = w->m->rhs(t, y, dydt, w->p, w->ws);
  w->nrhs++;
  if (rc) return rc;
  if ((rc = flo_jac(f, t, y))) return rc;
  const double *Phi = y + d;
  double *dPhi = dydt + d;
  for (size_t i = 0; i < n; i++)
    for (size_t j = 0; j < n; j++) {
      double a = 0;
      for (size_t k = 0; k < n; k++)
        a += f->J[i * n + k] * Phi[k * n + j];
      dPhi[i * n + j] = a;
    }
  return GSL_SUCCESS;
}

static double flo_next(const void *vp, const void *ws, double t)
{
  const flo *f = vp;
  (void)ws;
  return f->w->m->next_event ? f->w->m->next_event(f->w->p, f->w->ws, t)
                             : INFINITY;
}

/* y+ = G(y-), Phi+ = dG/dx Phi- (differences of the reset on the kept
 * coordinates). */
static int flo_event(const void *vp, void *ws, double t, double y[],
                     coning_err *err)
{
  const flo *f = vp;
  coning_linstab *w = f->w;
  const coning_steady *s = &w->st;
  const size_t n = f->n, d = f->dim;
  (void)ws;
  if (!w->m->apply_event) return CONING_OK;
  double *G = f->J; /* n x n */
  for (size_t j = 0; j < n; j++) {
    const size_t c = s->idx[j];
    const double h = w->o.step * fmax(fabs(y[c]), s->scale[j]);
    memcpy(f->ys, y, d * sizeof *f->ys);
    f->ys[c] = y[c] + h;
    int rc = w->m->apply_event(w->p, w->ws, t, f->ys, err);
    memcpy(f->gp, f->ys, d * sizeof *f->gp);
    memcpy(f->ys, y, d * sizeof *f->ys);
    f->ys[c] = y[c] - h;
    if (!rc) rc = w->m->apply_event(w->p, w->ws, t, f->ys, err);
    if (rc) return rc;
    const double dh = (y[c] + h) - (y[c] - h);
    for (size_t i = 0; i < n; i++)
      G[i * n + j] = (f->gp[s->idx[i]] - f->ys[s->idx[i]]) / dh;
  }
  int rc = w->m->apply_event(w->p, w->ws, t, y, err);
  if (rc) return rc;
  double *Phi = y + d, *tmp = f->gm; /* gm holds n x n (allocated so) */
  for (size_t i = 0; i < n; i++)
    for (size_t j = 0; j < n; j++) {
      double a = 0;
      for (size_t k = 0; k < n; k++)
        a += G[i * n + k] * Phi[k * n + j];
      tmp[i * n + j] = a;
    }
  memcpy(Phi, tmp, n * n * sizeof *Phi);
  return CONING_OK;
}

static int monodromy(coning_linstab *w, coning_err *err)
{
  const coning_steady *s = &w->st;
  const size_t n = s->n, d = s->dim, m = d + n * n;
  flo f = {w, d, n, NULL, NULL, NULL, NULL, NULL};
  double *buf =
      malloc((n * n + n + 2 * d + n * n + n * n + 2 * m) * sizeof *buf);
  if (!buf)
    return coning_errf(err, CONING_ENOMEM, "linear stability: out of memory");
  f.J = buf;
  f.xs = f.J + n * n;
  f.ys = f.xs + n;
  f.gp = f.ys + d;
  f.gm = f.gp + d; /* n x n (event product) */
  double *y0 = f.gm + n * n, *y1 = y0 + m;
  memcpy(y0, s->y, d * sizeof *y0);
  memset(y0 + d, 0, n * n * sizeof *y0);
  for (size_t i = 0; i < n; i++)
    y0[d + i * n + i] = 1.0;
  coning_model vm;
  memset(&vm, 0, sizeof vm);
  vm.name = "variational";
  vm.params_size = sizeof f;
  vm.dim = flo_dim;
  vm.rhs = flo_rhs;
  vm.next_event = flo_next;
  vm.apply_event = flo_event;
  coning_integ_opts o;
  coning_integ_opts_default(&o);
  o.rtol = w->o.rtol;
  o.atol = w->o.rtol * 1e-2;
  o.t0 = s->t0;
  o.t_end = s->t0 + s->period;
  o.dt_out = 0;
  int rc = CONING_OK;
  coning_integ *ig = coning_integ_alloc(&vm, &f, &o, err);
  if (!ig) {
    free(buf);
    return err->code ? err->code : CONING_ENOMEM;
  }
  coning_model_ws_reset(w->m, w->p, w->ws, s->t0);
  coning_integ_stats st;
  memset(&st, 0, sizeof st);
  rc = coning_integ_run(ig, y0, NULL, NULL, y1, &st, err);
  coning_integ_free(ig);
  if (rc) {
    coning_err_prefix(err, "linear stability: Floquet monodromy: ");
    free(buf);
    return rc;
  }
  memcpy(w->J, y1 + d, n * n * sizeof *w->J);
  /* closure of the steady orbit on the kept coordinates */
  double clo = 0;
  for (size_t i = 0; i < n; i++)
    clo = fmax(clo, fabs(y1[s->idx[i]] - s->y[s->idx[i]] - s->advance[i]) /
                        s->scale[i]);
  w->r.residual = clo;
  free(buf);
  return CONING_OK;
}

/* ---- the evaluation -------------------------------------------------------- */

int coning_linstab_eval(coning_linstab *w, const void *p,
                        const coning_linstab_result **res, coning_err *err)
{
  const coning_model *m = w->m;
  *res = NULL;
  const size_t dim = coning_model_dim(m, p);
  int rc = grow(w, dim, err);
  if (rc) return rc;
  coning_steady *s = &w->st;
  memset(s, 0, sizeof *s);
  s->dim = dim;
  s->y = w->y, s->x = w->x, s->idx = w->idx, s->scale = w->scale;
  s->weight = w->weight;
  s->advance = w->advance;
  for (size_t i = 0; i < dim; i++)
    w->weight[i] = 1.0, w->advance[i] = 0.0;
  s->kind = w->kind, s->group = w->group;
  s->null = w->nullrows, s->cons = w->consrows;
  s->nutation = NAN;
  memset(w->y, 0, dim * sizeof *w->y);
  memset(&w->r, 0, sizeof w->r);
  w->p = p;
  w->nrhs = 0;
  if ((rc = coning_model_ws_alloc(m, p, &w->ws, err))) return rc;
  if ((rc = m->steady(p, w->ws, s, err))) goto done;
  const size_t n = s->n;
  if (n == 0 || n > dim) {
    rc = coning_errf(err, CONING_EINTERNAL,
                     "linear stability: model %s kept %zu of %zu coordinates",
                     m->name, n, dim);
    goto done;
  }
  if (s->period > 0 && s->f) {
    rc = coning_errf(err, CONING_EINTERNAL,
                     "linear stability: a periodic steady motion needs the "
                     "model's own coordinates (model %s)",
                     m->name);
    goto done;
  }
  if (!s->f)
    for (size_t i = 0; i < n; i++)
      s->x[i] = s->y[s->idx[i]];
  for (size_t i = 0; i < n; i++)
    if (!(s->scale[i] > 0)) s->scale[i] = 1.0;
  coning_linstab_result *r = &w->r;
  r->n = n;
  r->steady = s;
  r->period = s->period;
  r->modes = w->modes;
  r->J = w->J;
  /* the steady residual g(x*) */
  if ((rc = g_eval(w, s->t0, s->x, w->fp))) {
    rc = coning_errf(err, CONING_ENUMERIC,
                     "linear stability: the right-hand side failed (status "
                     "%d) at the steady state",
                     rc);
    goto done;
  }
  double res0 = 0;
  size_t ires = 0;
  for (size_t i = 0; i < n; i++)
    if (fabs(w->fp[i]) / s->scale[i] > res0)
      res0 = fabs(w->fp[i]) / s->scale[i], ires = i;
  const double fres = w->fp[ires]; /* fp is the Jacobian's scratch next */
  if ((rc = jacobian(w, err))) goto done;
  if (s->period > 0) {
    /* the Jacobian at t0 was for the check; the monodromy replaces it */
    if ((rc = monodromy(w, err))) goto done;
    rc = roots(w, w->J, s->period, err);
  } else {
    rc = roots(w, w->J, 0.0, err);
    /* residual per unit of the spectral radius: a fraction of each
     * coordinate's natural size per characteristic time */
    r->residual = r->radius > 0 ? res0 / r->radius : res0;
  }
  if (rc) goto done;
  r->nzero_declared = s->nnull + s->ncons;
  /* an equilibrium the model's own equations do not keep: not steady */
  if (!s->forced && s->period == 0 && r->residual > 1e-6) {
    char nb[32];
    rc = coning_errf(err, CONING_EINPUT,
                     "linear stability: model %s: the declared steady state "
                     "is not one (d%s/dt = %g, %.3g of its scale %g per "
                     "characteristic time 1/%g s)",
                     m->name, coning_linstab_coord_name(w, ires, nb, sizeof nb),
                     fres, r->residual, s->scale[ires], r->radius);
    goto done;
  }
  nutation_and_sink(w);
  r->nrhs = w->nrhs;
  *res = r;
done:
  coning_model_ws_free(m, w->ws);
  w->ws = NULL;
  return rc;
}
