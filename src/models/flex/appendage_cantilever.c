/* appendage_cantilever.c: the lumped-mass cantilever generator of seed 002
 * (6n discrete coordinates q of Eq. 5 reduced to N modes, q = Phi eta,
 * Phi^T M Phi = E, by K q = w^2 M q, LAPACKE dsygv) and the representative
 * baseline appendages of Table 1 (builtin:baseline) and Tables 2-3
 * (builtin:calibrated). */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "coning/appendage.h"
#include "coning/linalg.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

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
      snprintf(a->labels + k * CONING_APPENDAGE_LABEL, CONING_APPENDAGE_LABEL,
               "%.16s", base);
    else
      snprintf(a->labels + k * CONING_APPENDAGE_LABEL, CONING_APPENDAGE_LABEL,
               "%.12s#%d", base, count[f] % 1000);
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
