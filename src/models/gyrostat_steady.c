/* src/models/gyrostat_steady.c -- the rigid gyrostat's analytic Jacobian and
 * its steady motion (for linear_stability), beside its equations in
 * gyrostat.c (Hughes, Spacecraft Attitude Dynamics, ch. 9; Wie, Space
 * Vehicle Dynamics and Control, ch. 6).
 *
 * Jacobian of gyrostat.c's right-hand side, state (w, h_1..h_n, q):
 *   w' = J'^-1 (T - sum g_i a_i - w x H),  H = J' w + sum h_i a_i
 *   d(w x H)/dw = [w]x J' - [H]x,   d(w x H)/dh_i = [w]x a_i
 *   h_i' = g_i (constant: no dependence on the state)
 *   q' = Q(w) q / 2 (scalar first): linear in q at fixed w, in w at fixed q.
 *
 * Steady motion: with no external torque and no motor torques, a spin w
 * with H parallel to w (w x H = 0) and the rotors at their relative rates
 * Omega_i. With h_rel = sum C_i Omega_i a_i, J' w + sum h_i a_i = J w +
 * h_rel, so w x H = 0 means (J - k 1) w = -h_rel for some k:
 *   w(k) = (k 1 - J)^-1 h_rel,
 * the one-parameter family of steady spins (Hughes ch. 9). The deck fixes
 * the member by its spin along the cone axis e, e.w = w0 = e.w(initial):
 * Newton on k from k0 = e.(J e w0 + h_rel)/w0, which is the root at once
 * when e is principal and h_rel is along it (the usual dual spinner). With
 * h_rel = 0 the steady spins are about principal axes: the one nearest e.
 *
 * Linearised in the body frame: the attitude q is cyclic (nothing depends
 * on it) and dropped. Zero roots: |H|^2 (gradient 2 (J'H, a_i.H)) and each
 * rotor momentum h_i (h_i' = 0): 1 + n of them. */
#include <float.h>
#include <math.h>
#include <string.h>
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include "coning/gyrostat.h"

#define P coning_gyro_params

static void cross(const double a[3], const double b[3], double c[3])
{
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

static void mat3_vec(const double m[9], const double v[3], double o[3])
{
  o[0] = m[0] * v[0] + m[1] * v[1] + m[2] * v[2];
  o[1] = m[3] * v[0] + m[4] * v[1] + m[5] * v[2];
  o[2] = m[6] * v[0] + m[7] * v[1] + m[8] * v[2];
}

int coning_gyro_jac(double t, const double y[], double *dfdy, double dfdt[],
                    const void *vp, void *ws)
{
  const P *p = vp;
  (void)t, (void)ws;
  const size_t nr = p->nrot, d = 7 + nr;
  const double *w = y, *q = y + 3 + nr;
  memset(dfdy, 0, d * d * sizeof *dfdy);
  for (size_t i = 0; i < d; i++)
    dfdt[i] = 0.0;
  double H[3];
  coning_gyro_momentum(p, y, H);
  /* B = [w]x J' - [H]x, column by column: B e_k = w x (J' e_k) - H x e_k */
  double B[9];
  for (int k = 0; k < 3; k++) {
    const double col[3] = {p->Jw[k], p->Jw[3 + k], p->Jw[6 + k]};
    const double ek[3] = {k == 0, k == 1, k == 2};
    double a[3], b[3];
    cross(w, col, a);
    cross(H, ek, b);
    for (int r = 0; r < 3; r++)
      B[3 * r + k] = a[r] - b[r];
  }
  /* dw'/dw = -J'^-1 B; dw'/dh_i = -J'^-1 (w x a_i) */
  for (int k = 0; k < 3; k++) {
    const double col[3] = {B[k], B[3 + k], B[6 + k]};
    double o[3];
    mat3_vec(p->Jwinv, col, o);
    for (int r = 0; r < 3; r++)
      dfdy[r * d + k] = -o[r];
  }
  for (size_t i = 0; i < nr; i++) {
    double c[3], o[3];
    cross(w, p->a + 3 * i, c);
    mat3_vec(p->Jwinv, c, o);
    for (int r = 0; r < 3; r++)
      dfdy[r * d + 3 + i] = -o[r];
  }
  /* q' = Q(w) q / 2 (gyrostat.c's rhs, row by row) */
  const size_t iq = 3 + nr;
  double *R0 = dfdy + iq * d, *R1 = R0 + d, *R2 = R1 + d, *R3 = R2 + d;
  R0[0] = -0.5 * q[1], R0[1] = -0.5 * q[2], R0[2] = -0.5 * q[3];
  R1[0] = 0.5 * q[0], R1[1] = -0.5 * q[3], R1[2] = 0.5 * q[2];
  R2[0] = 0.5 * q[3], R2[1] = 0.5 * q[0], R2[2] = -0.5 * q[1];
  R3[0] = -0.5 * q[2], R3[1] = 0.5 * q[1], R3[2] = 0.5 * q[0];
  R0[iq + 1] = -0.5 * w[0], R0[iq + 2] = -0.5 * w[1], R0[iq + 3] = -0.5 * w[2];
  R1[iq] = 0.5 * w[0], R1[iq + 2] = 0.5 * w[2], R1[iq + 3] = -0.5 * w[1];
  R2[iq] = 0.5 * w[1], R2[iq + 1] = -0.5 * w[2], R2[iq + 3] = 0.5 * w[0];
  R3[iq] = 0.5 * w[2], R3[iq + 1] = 0.5 * w[1], R3[iq + 2] = -0.5 * w[0];
  return GSL_SUCCESS;
}

/* w(k) = (k 1 - J)^-1 h into w; 0 if singular. */
static int family(const P *p, double k, const double h[3], double w[3])
{
  double m[9], b[3] = {h[0], h[1], h[2]};
  for (int i = 0; i < 9; i++)
    m[i] = -p->J[i];
  m[0] += k, m[4] += k, m[8] += k;
  gsl_matrix_view M = gsl_matrix_view_array(m, 3, 3);
  gsl_vector_view B = gsl_vector_view_array(b, 3);
  gsl_vector_view X = gsl_vector_view_array(w, 3);
  gsl_permutation perm;
  size_t pd[3];
  perm.size = 3, perm.data = pd;
  int sg;
  if (gsl_linalg_LU_decomp(&M.matrix, &perm, &sg)) return 0;
  if (fabs(gsl_linalg_LU_det(&M.matrix, sg)) == 0.0) return 0;
  return gsl_linalg_LU_solve(&M.matrix, &perm, &B.vector, &X.vector) == 0;
}

/* The steady spin w (see the file comment); CONING_EINPUT with a message
 * when there is none near the cone axis. */
static int steady_spin(const P *p, double w[3], coning_err *err)
{
  const double *e = p->en;
  const double w0 = e[0] * p->w0[0] + e[1] * p->w0[1] + e[2] * p->w0[2];
  double hr[3] = {0, 0, 0};
  for (size_t i = 0; i < p->nrot; i++)
    for (int k = 0; k < 3; k++)
      hr[k] += p->Cr[i] * p->Om0[i] * p->a[3 * i + k];
  const double hn = sqrt(hr[0] * hr[0] + hr[1] * hr[1] + hr[2] * hr[2]);
  if (w0 == 0.0) {
    /* w = 0 is steady whatever the rotors do (w x H = 0) */
    w[0] = w[1] = w[2] = 0.0;
    return CONING_OK;
  }
  const double scale = p->Jp[2];
  if (!(hn > 1e-14 * scale * fabs(w0))) {
    /* no relative rotor momentum: a principal axis, the one nearest e */
    double Jc[9], ev[3], evec[9];
    memcpy(Jc, p->J, sizeof Jc);
    gsl_matrix_view A = gsl_matrix_view_array(Jc, 3, 3);
    gsl_vector_view L = gsl_vector_view_array(ev, 3);
    gsl_matrix_view V = gsl_matrix_view_array(evec, 3, 3);
    gsl_eigen_symmv_workspace *ws = gsl_eigen_symmv_alloc(3);
    if (!ws) return coning_errf(err, CONING_ENOMEM, "out of memory");
    const int st = gsl_eigen_symmv(&A.matrix, &L.vector, &V.matrix, ws);
    gsl_eigen_symmv_free(ws);
    if (st) return coning_errf(err, CONING_ENUMERIC, "gyrostat: eigenvectors");
    int best = 0;
    double bd = -1;
    for (int k = 0; k < 3; k++) {
      const double d =
          fabs(e[0] * evec[k] + e[1] * evec[3 + k] + e[2] * evec[6 + k]);
      if (d > bd) bd = d, best = k;
    }
    const double v[3] = {evec[best], evec[3 + best], evec[6 + best]};
    const double ev_e = e[0] * v[0] + e[1] * v[1] + e[2] * v[2];
    for (int k = 0; k < 3; k++)
      w[k] = v[k] * w0 / ev_e;
    return CONING_OK;
  }
  double Je[3];
  mat3_vec(p->J, e, Je);
  {
    /* w = w0 e itself when J e w0 + h_rel lies along e (e principal, the
     * rotors' momentum along it): the usual dual spinner, and the one case
     * the family's k sits on a principal inertia (k 1 - J singular) */
    double Hc[3], x[3];
    for (int i = 0; i < 3; i++)
      Hc[i] = Je[i] * w0 + hr[i];
    cross(e, Hc, x);
    const double Hn = sqrt(Hc[0] * Hc[0] + Hc[1] * Hc[1] + Hc[2] * Hc[2]);
    if (sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]) <=
        16 * DBL_EPSILON * Hn) {
      for (int i = 0; i < 3; i++)
        w[i] = w0 * e[i];
      return CONING_OK;
    }
  }
  double k = (w0 * (e[0] * Je[0] + e[1] * Je[1] + e[2] * Je[2]) +
              (e[0] * hr[0] + e[1] * hr[1] + e[2] * hr[2])) /
             w0;
  for (int it = 0; it < 100; it++) {
    double x[3], x2[3];
    if (!family(p, k, hr, x) || !family(p, k, x, x2)) break;
    const double g = e[0] * x[0] + e[1] * x[1] + e[2] * x[2] - w0;
    /* d w/dk = -(k 1 - J)^-2 h */
    const double dg = -(e[0] * x2[0] + e[1] * x2[1] + e[2] * x2[2]);
    memcpy(w, x, sizeof x);
    if (fabs(g) <= 4 * DBL_EPSILON * fabs(w0)) return CONING_OK;
    if (!(dg != 0)) break;
    k -= g / dg;
  }
  return coning_errk(err, CONING_EINPUT, "parameters.cone_axis",
                     "no steady spin with rate %g rad/s along the cone axis "
                     "(the family w = (k - J)^-1 h_rel of steady spins did "
                     "not converge)",
                     w0);
}

static const char *const hname[] = {
    "|H|^2", "h1 (rotor 1 momentum)", "h2 (rotor 2 momentum)",
    "h3 (rotor 3 momentum)", "h4 (rotor 4 momentum)"};

int coning_gyro_steady(const void *vp, void *ws, coning_steady *s,
                       coning_err *err)
{
  const P *p = vp;
  (void)ws;
  if (p->T[0] != 0.0 || p->T[1] != 0.0 || p->T[2] != 0.0)
    return coning_errk(err, CONING_EINPUT, "parameters.torque",
                       "a constant external torque leaves no steady motion "
                       "(linear_stability needs torque 0)");
  for (size_t i = 0; i < p->nrot; i++)
    if (p->g[i] != 0.0)
      return coning_errk(err, CONING_EINPUT, "parameters.rotor_torque",
                         "rotor %zu has a motor torque %g N m: its momentum "
                         "grows, no steady motion (linear_stability needs "
                         "rotor_torque 0)",
                         i + 1, p->g[i]);
  double w[3];
  int rc = steady_spin(p, w, err);
  if (rc) return rc;
  const size_t nr = p->nrot;
  double *y = s->y;
  memcpy(y, w, sizeof w);
  for (size_t i = 0; i < nr; i++) {
    const double *a = p->a + 3 * i;
    y[3 + i] = p->Cr[i] * (a[0] * w[0] + a[1] * w[1] + a[2] * w[2] + p->Om0[i]);
  }
  memcpy(y + 3 + nr, p->qn, 4 * sizeof *y);
  double H[3];
  coning_gyro_momentum(p, y, H);
  const double Hn = sqrt(H[0] * H[0] + H[1] * H[1] + H[2] * H[2]);
  const double wn = sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
  /* natural sizes: the spin rate (or, for a body at rest carrying wheels,
   * the rate |H| would give it) and the rotor momenta */
  const double sw = wn > 0 ? wn : (Hn > 0 ? Hn / p->Jp[2] : 1.0);
  for (int k = 0; k < 3; k++)
    coning_steady_keep(s, (size_t)k,
                       fabs(p->en[k]) > 0.9 ? CONING_COORD_SPIN
                                            : CONING_COORD_NUTATION,
                       sw, -1);
  for (size_t i = 0; i < nr; i++)
    coning_steady_keep(s, 3 + i, CONING_COORD_ROTOR,
                       fmax(fabs(y[3 + i]), p->Cr[i] * sw), -1);
  /* conserved: |H|^2 and each rotor's momentum */
  double *c = coning_steady_cons(s, hname[0]), JH[3];
  mat3_vec(p->Jw, H, JH);
  for (int k = 0; k < 3; k++)
    c[k] = 2.0 * JH[k];
  for (size_t i = 0; i < nr; i++) {
    const double *a = p->a + 3 * i;
    c[3 + i] = 2.0 * (a[0] * H[0] + a[1] * H[1] + a[2] * H[2]);
  }
  for (size_t i = 0; i < nr && i < 4; i++)
    coning_steady_cons(s, hname[1 + i])[3 + i] = 1.0;
  /* expected nutation frequency about the spin axis: the root of
   * s^2 + (H - Ja w)(H - Jb w)/(Ja Jb) with Ja, Jb the transverse J'
   * inertias (exact when the spin axis is principal for J') */
  s->nutation = p->nut;
  snprintf(s->note, sizeof s->note,
           "body frame, attitude dropped (cyclic); steady spin w = (%.6g, "
           "%.6g, %.6g) rad/s, |H| = %.6g N m s",
           w[0], w[1], w[2], Hn);
  s->jac = NULL;
  return CONING_OK;
}
