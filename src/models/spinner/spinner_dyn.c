/* spinner_dyn.c -- the configurable spinner's equations of motion: Kane's
 * equations with the system mass centre fixed (docs/spinner.md, from the
 * theory note, /work/notes/spinner/equations.md),
 *
 *   M(x) u' = F(x, t) - R(x),                                        (2.1)
 *   M = sum_e [m_e V_e^T V_e + W_e^T I_e W_e] - P^T P / Mt,          (2.2)
 *   R = sum_e [m_e V_e^T a0_e + W_e^T (I_e al0_e + w_e x I_e w_e)]
 *       - P^T A0 / Mt,  P = sum m_e V_e,  A0 = sum m_e a0_e,         (2.3)
 *
 * assembled element by element: each rigid body or particle contributes
 * through its partial velocities V (3 x n, translation of its mass centre
 * with O held) and W (rotation), and the parts a0, al0 of its
 * accelerations without u'. An element touches only the w columns, its
 * carrier's Omega column and its own columns, so V and W are kept as short
 * lists of (column, 3-vector). The mass matrix is factored in every
 * evaluation by a Cholesky decomposition written here for the small dense
 * matrix (no BLAS, no allocation, no lock: GSL's gsl_linalg_cholesky on a
 * small view calls OpenBLAS, whose buffer lock showed in despin_exact's
 * profile, issue 15). Carrier kinematics: docs/spinner.md section 4, Eqs.
 * (4.1)-(4.4); elements: section 5; torques: section 7. */
#include <float.h>
#include <math.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "spinner_impl.h"

typedef coning_spinner_params P;

void coning_spinner_qmat(const double q[4], double C[9])
{
  const double n = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  const double w = q[0] / n, x = q[1] / n, y = q[2] / n, z = q[3] / n;
  C[0] = 1 - 2 * (y * y + z * z), C[1] = 2 * (x * y - w * z),
  C[2] = 2 * (x * z + w * y);
  C[3] = 2 * (x * y + w * z), C[4] = 1 - 2 * (x * x + z * z),
  C[5] = 2 * (y * z - w * x);
  C[6] = 2 * (x * z - w * y), C[7] = 2 * (y * z + w * x),
  C[8] = 1 - 2 * (x * x + y * y);
}

/* ---- tables (held at the end values outside) ------------------------------
 */
static double interp(const double *t, const double *v, size_t n, double x)
{
  if (n == 0) return 0.0;
  if (x <= t[0]) return v[0];
  if (x >= t[n - 1]) return v[n - 1];
  size_t lo = 0, hi = n - 1; /* t[lo] <= x < t[hi] */
  while (hi - lo > 1) {
    const size_t mid = (lo + hi) / 2;
    if (t[mid] <= x)
      lo = mid;
    else
      hi = mid;
  }
  const double s = (x - t[lo]) / (t[hi] - t[lo]);
  return v[lo] + s * (v[hi] - v[lo]);
}

/* ---- motor laws (docs/spinner.md section 6) ---------------------------------
 */
double coning_spinner_twist(const coning_spinner_params *p, const double a[3],
                            const double y[])
{
  /* the platform's rotation since t = 0 (conj(q0) (x) q), its twist about
   * the body axis a: 2 atan2(q_v.a, q_0) (swing-twist decomposition) */
  const double *q = y, *r = p->qn;
  const double w = r[0] * q[0] + r[1] * q[1] + r[2] * q[2] + r[3] * q[3];
  const double v[3] = {
      r[0] * q[1] - r[1] * q[0] - (r[2] * q[3] - r[3] * q[2]),
      r[0] * q[2] - r[2] * q[0] - (r[3] * q[1] - r[1] * q[3]),
      r[0] * q[3] - r[3] * q[0] - (r[1] * q[2] - r[2] * q[1]),
  };
  return 2.0 * atan2(sp_dot(v, a), w);
}

double coning_spinner_motor_torque(const coning_spinner_params *p, size_t i,
                                   double t, const double y[])
{
  const coning_spinner_rotor *r = &p->rotor[i];
  if (!r->has_motor) return 0.0;
  const coning_spinner_motor *m = &r->motor;
  const double Om = y[p->i_u + p->u_rot + i];
  const double *z = y + p->i_z + (r->iz >= 0 ? (size_t)r->iz : 0);
  switch (m->kind) {
  case CONING_SPINNER_MOTOR_CONSTANT:
    return m->g0;
  case CONING_SPINNER_MOTOR_TABLE:
    return interp(m->tab_t, m->tab_g, m->ntab_t, t);
  case CONING_SPINNER_MOTOR_SPEED: {
    /* g = g0 + kp e + ki z + w, e = cmd - Omega, z' = e,
     * tau w' = -w + k_lag e (seed 000 Eq. 9b realised without Omega',
     * docs/spinner.md, motor laws) */
    const double e = m->cmd_d - Om;
    return m->g0 + m->kp * e + m->ki * z[0] + (m->tau_lag > 0 ? z[1] : 0.0);
  }
  case CONING_SPINNER_MOTOR_DESPIN: {
    /* seed 002: eps = theta_p - theta_c (the consistent sign, docs/
     * flexible.md reading 1); proportional Eq. (10), third order Eqs.
     * (11)-(13) in the controllable form z1' = z2, z2' = z3,
     * z3' = -wp^2 z2 - 2 dp wp z3 + eps, tau = b0 z1 + b1 z2 + b2 z3 */
    if (m->control == 1) {
      const double th = coning_spinner_twist(p, r->a, y);
      return m->g0 + m->K_T * (th - m->theta_c) +
             m->C_T * sp_dot(y + p->i_u, r->a);
    }
    return m->g0 + m->b_ctl[0] * z[0] + m->b_ctl[1] * z[1] + m->b_ctl[2] * z[2];
  }
  }
  return 0.0;
}

/* ---- Cholesky of the small mass matrix ------------------------------------
 * L L^T = M (lower triangle of w->L), then L L^T ud = f. n^3/6 flops; a
 * pivot not above DBL_EPSILON times the diagonal's scale means a matrix
 * that is not positive definite (a configuration with no inertia in some
 * direction): GSL_EBADFUNC stops the run with the state reached. */
int coning_spinner_solve(coning_spinner_ws *w)
{
  const size_t n = w->nM;
  double *L = w->L, *x = w->ud;
  const double *M = w->M, *b = w->f;
  double scale = 0.0;
  for (size_t i = 0; i < n; i++)
    scale = fmax(scale, fabs(M[i * n + i]));
  for (size_t j = 0; j < n; j++) {
    double s = M[j * n + j];
    const double *Lj = L + j * n;
    for (size_t k = 0; k < j; k++)
      s -= Lj[k] * Lj[k];
    if (!(s > 64 * DBL_EPSILON * scale)) return GSL_EBADFUNC;
    const double d = sqrt(s);
    L[j * n + j] = d;
    for (size_t i = j + 1; i < n; i++) {
      const double *Li = L + i * n;
      double t = M[i * n + j];
      for (size_t k = 0; k < j; k++)
        t -= Li[k] * Lj[k];
      L[i * n + j] = t / d;
    }
  }
  for (size_t i = 0; i < n; i++) { /* L z = b */
    double s = b[i];
    const double *Li = L + i * n;
    for (size_t k = 0; k < i; k++)
      s -= Li[k] * x[k];
    x[i] = s / Li[i];
  }
  for (size_t i = n; i-- > 0;) { /* L^T x = z */
    double s = x[i];
    for (size_t k = i + 1; k < n; k++)
      s -= L[k * n + i] * x[k];
    x[i] = s / L[i * n + i];
  }
  return GSL_SUCCESS;
}

/* ---- assembly ---------------------------------------------------------------
 */
typedef struct {
  const P *p;
  double *M, *f, *P3; /* M lower triangle, F - R, P (3 x nM) */
  size_t nM;
  double A0[3], mr[3], Mt;
  const double *w; /* platform rate */
  int gg;
  double G[9], o[3], wo2; /* gravity gradient: wo^2 (3 o o^T - E), o */
  double S2, Vrot;        /* potential pieces */
} acc_t;

/* A particle (or a body's mass centre) of mass m at r (from O, b), with n
 * partial-velocity columns idx[k], V[k] and a0: Eqs. (2.2), (2.3). */
static void add_trans(acc_t *A, double m, const double r[3], int n,
                      const int *idx, double (*V)[3], const double a0[3])
{
  if (m == 0.0) return;
  const size_t nM = A->nM;
  double Gr[3] = {0, 0, 0};
  if (A->gg) sp_mv(A->G, r, Gr);
  for (int a = 0; a < n; a++) {
    const int ia = idx[a];
    double *row = A->M + (size_t)ia * nM;
    for (int b = 0; b < n; b++)
      if (idx[b] <= ia) row[idx[b]] += m * sp_dot(V[a], V[b]);
    A->f[ia] += m * (sp_dot(V[a], Gr) - sp_dot(V[a], a0));
    for (int c = 0; c < 3; c++)
      A->P3[c * nM + (size_t)ia] += m * V[a][c];
  }
  for (int c = 0; c < 3; c++) {
    A->A0[c] += m * a0[c];
    A->mr[c] += m * r[c];
  }
  A->Mt += m;
  if (A->gg) {
    const double ro = sp_dot(A->o, r);
    A->S2 += m * (3.0 * ro * ro - sp_dot(r, r));
  }
}

/* A rigid body's rotation: n columns of W, inertia I (b), al0, w_e. */
static void add_rot(acc_t *A, int n, const int *idx, double (*W)[3],
                    const double I[9], const double al0[3], const double we[3])
{
  const size_t nM = A->nM;
  double Iw[3], h[3], Ia[3], tg[3] = {0, 0, 0};
  sp_mv(I, we, Iw);
  sp_cross(we, Iw, h);
  sp_mv(I, al0, Ia);
  for (int c = 0; c < 3; c++)
    h[c] += Ia[c];
  if (A->gg) { /* 3 wo^2 o x (I o) */
    double Io[3];
    sp_mv(I, A->o, Io);
    sp_cross(A->o, Io, tg);
    for (int c = 0; c < 3; c++)
      tg[c] *= 3.0 * A->wo2;
    A->Vrot += 0.5 * A->wo2 * (3.0 * sp_dot(A->o, Io) - (I[0] + I[4] + I[8]));
  }
  for (int a = 0; a < n; a++) {
    const int ia = idx[a];
    double IW[3];
    sp_mv(I, W[a], IW);
    double *row = A->M + (size_t)ia * nM;
    for (int b = 0; b < n; b++)
      if (idx[b] <= ia) row[idx[b]] += sp_dot(W[b], IW);
    A->f[ia] += sp_dot(W[a], tg) - sp_dot(W[a], h);
  }
}

/* A carrier-fixed point at r = c_K + d: its w columns (-r~: column j is
 * e_j x r), the carrier's Omega column (a x d), a0 (Eqs. 4.1-4.2). */
static int carrier_point(const spinner_carrier *K, const double w[3],
                         const double d[3], double r[3], int *idx,
                         double (*V)[3], double a0[3])
{
  for (int c = 0; c < 3; c++)
    r[c] = K->c[c] + d[c];
  for (int j = 0; j < 3; j++) {
    const double e[3] = {j == 0, j == 1, j == 2};
    idx[j] = j;
    sp_cross(e, r, V[j]);
  }
  double t[3];
  if (K->col < 0) { /* platform: w x (w x r) */
    sp_cross(w, r, t);
    sp_cross(w, t, a0);
    return 3;
  }
  idx[3] = K->col;
  sp_cross(K->a, d, V[3]);
  /* w x (w x c) + Om (w x a) x d + wK x (wK x d) */
  double wa[3], u[3];
  sp_cross(w, K->c, t);
  sp_cross(w, t, a0);
  sp_cross(w, K->a, wa);
  sp_cross(wa, d, u);
  for (int c = 0; c < 3; c++)
    a0[c] += K->Om * u[c];
  sp_cross(K->wK, d, t);
  sp_cross(K->wK, t, u);
  for (int c = 0; c < 3; c++)
    a0[c] += u[c];
  return 4;
}

/* A moving point's own column: V = R_K drho (b), its Coriolis term
 * 2 wK x (V sdot) and the curvature term R_K d2rho sdot^2 into a0
 * (Eqs. 4.3-4.4, one coordinate). */
static void own_col(const spinner_carrier *K, const double drho[3],
                    const double d2rho[3], double sd, double V[3], double a0[3])
{
  double c2[3], t[3];
  sp_mv(K->R, drho, V);
  const double vs[3] = {V[0] * sd, V[1] * sd, V[2] * sd};
  sp_cross(K->wK, vs, t);
  sp_mv(K->R, d2rho, c2);
  for (int c = 0; c < 3; c++)
    a0[c] += 2.0 * t[c] + c2[c] * sd * sd;
}

/* Rigid-body rotation columns of a carrier: e_j in w columns, a in the
 * Omega column; plus one own column n (n may be NULL). */
static int carrier_W(const spinner_carrier *K, int *idx, double (*W)[3],
                     int own, const double n[3])
{
  int k = 0;
  for (int j = 0; j < 3; j++, k++) {
    idx[k] = j;
    W[k][0] = j == 0, W[k][1] = j == 1, W[k][2] = j == 2;
  }
  if (K->col >= 0) {
    idx[k] = K->col;
    memcpy(W[k], K->a, sizeof W[k]);
    k++;
  }
  if (n) {
    idx[k] = own;
    memcpy(W[k], n, sizeof W[k]);
    k++;
  }
  return k;
}

/* The burn's platform at t (docs/spinner.md 8.2): mass, inertia about its own
 * mass centre and their rates (zero outside [t_start, t_end]). */
static void platform_at(const P *p, double t, double *mB, double IB[9],
                        double *dm, double dI[9])
{
  *mB = p->mB, *dm = 0.0;
  memcpy(IB, p->IB, 9 * sizeof *IB);
  memset(dI, 0, 9 * sizeof *dI);
  if (!p->has_burn) return;
  const coning_spinner_burn *b = &p->burn;
  const double T = b->t_end - b->t_start;
  const double s = t <= b->t_start ? 0.0
                   : t >= b->t_end ? 1.0
                                   : (t - b->t_start) / T;
  *mB = p->mB + s * (b->mB_end - p->mB);
  for (int k = 0; k < 9; k++)
    IB[k] = p->IB[k] + s * (b->IB_end[k] - p->IB[k]);
  if (t > b->t_start && t < b->t_end) {
    *dm = (b->mB_end - p->mB) / T;
    for (int k = 0; k < 9; k++)
      dI[k] = (b->IB_end[k] - p->IB[k]) / T;
  }
}

static const double EYE[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};

int coning_spinner_assemble(const coning_spinner_params *p,
                            coning_spinner_ws *ws, double t, const double y[],
                            coning_spinner_inv *inv, double *slug_acc)
{
  const size_t nM = p->nM;
  const double *u = y + p->i_u, *w = u, *x = y + p->i_coord;
  const int phase =
      p->has_yoyo ? (int)y[p->i_phase] : CONING_SPINNER_YOYO_RELEASED;
  acc_t A;
  memset(&A, 0, sizeof A);
  A.p = p, A.M = ws->M, A.f = ws->f, A.P3 = ws->P, A.nM = nM, A.w = w;
  memset(ws->M, 0, nM * nM * sizeof *ws->M);
  memset(ws->f, 0, nM * sizeof *ws->f);
  memset(ws->P, 0, 3 * nM * sizeof *ws->P);
  double D = 0.0, Pm = 0.0, Px = 0.0, V = 0.0, Dapp = 0.0, Drot = 0.0;
  double Cq[9];
  coning_spinner_qmat(y, Cq);

  /* environment: gravity gradient of a circular orbit (docs/spinner.md 7),
   * o = C^T Rot(n, wo t) o(0), G = wo^2 (3 o o^T - E) */
  for (size_t k = 0; k < p->ntorque; k++) {
    const coning_spinner_torque *tq = &p->torque[k];
    if (tq->kind != CONING_SPINNER_TORQUE_GG) continue;
    double Rn[9], oN[3];
    sp_rot(tq->normal, tq->orbit_rate * t, Rn);
    sp_mv(Rn, tq->radial, oN);
    sp_mtv(Cq, oN, A.o);
    A.gg = 1;
    A.wo2 = tq->orbit_rate * tq->orbit_rate;
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++)
        A.G[3 * i + j] = A.wo2 * (3.0 * A.o[i] * A.o[j] - (i == j));
  }

  /* carriers: the platform and each rotor (section 4) */
  spinner_carrier car[1 + CONING_SPINNER_MAX_ROTORS];
  memcpy(car[0].R, EYE, sizeof EYE);
  memset(car[0].c, 0, sizeof car[0].c);
  memcpy(car[0].wK, w, 3 * sizeof *w);
  memset(car[0].alK, 0, sizeof car[0].alK);
  memset(car[0].a, 0, sizeof car[0].a);
  car[0].Om = 0.0, car[0].col = -1;
  for (size_t i = 0; i < p->nrot; i++) {
    const coning_spinner_rotor *r = &p->rotor[i];
    spinner_carrier *K = &car[1 + i];
    double Rp[9];
    sp_rot(r->a, x[i], Rp); /* phi_i: coordinate i */
    sp_mm(Rp, r->R0, K->R);
    memcpy(K->c, r->at, sizeof K->c);
    memcpy(K->a, r->a, sizeof K->a);
    K->Om = u[p->u_rot + i];
    K->col = (int)(p->u_rot + i);
    for (int c = 0; c < 3; c++)
      K->wK[c] = w[c] + K->Om * r->a[c];
    sp_cross(w, r->a, K->alK);
    for (int c = 0; c < 3; c++)
      K->alK[c] *= K->Om;
  }

  int idx[SPIN_MAXCOL], iw[SPIN_MAXCOL];
  double Vc[SPIN_MAXCOL][3], Wc[SPIN_MAXCOL][3], a0[3], r[3], d[3];

  /* platform (5.1), with the burn's variable mass and inertia (8.2) */
  double mB, IB[9], dmB, dIB[9];
  platform_at(p, t, &mB, IB, &dmB, dIB);
  {
    int n = carrier_point(&car[0], w, p->rB, r, idx, Vc, a0);
    add_trans(&A, mB, r, n, idx, Vc, a0);
    const double zero[3] = {0, 0, 0};
    n = carrier_W(&car[0], iw, Wc, -1, NULL);
    add_rot(&A, n, iw, Wc, IB, zero, w);
    if (p->has_burn) { /* d(I_B w)/dt: the I_B-dot w term */
      double dw[3];
      sp_mv(dIB, w, dw);
      for (int c = 0; c < 3; c++)
        A.f[c] -= dw[c];
    }
  }

  /* rotors (5.2) */
  for (size_t i = 0; i < p->nrot; i++) {
    const coning_spinner_rotor *ro = &p->rotor[i];
    const spinner_carrier *K = &car[1 + i];
    int n = carrier_point(&car[0], w, ro->at, r, idx, Vc, a0);
    add_trans(&A, ro->mass, r, n, idx, Vc, a0);
    double I[9], RJ[9], Rt[9];
    sp_mm(K->R, ro->J, RJ);
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++)
        Rt[3 * a + b] = K->R[3 * b + a];
    sp_mm(RJ, Rt, I);
    n = carrier_W(K, iw, Wc, -1, NULL);
    add_rot(&A, n, iw, Wc, I, K->alK, K->wK);
    const double g = coning_spinner_motor_torque(p, i, t, y);
    A.f[K->col] += g - ro->friction * K->Om;
    Drot += ro->friction * K->Om * K->Om;
    Pm += g * K->Om;
  }

  /* dampers (5.3-5.6) */
  size_t islug = 0;
  for (size_t k = 0; k < p->ndamp; k++) {
    const coning_spinner_damper *dm = &p->damper[k];
    const spinner_carrier *K = &car[1 + dm->carrier];
    double rho[3], Dk = 0.0;
    switch (dm->kind) {
    case CONING_SPINNER_RING:
    case CONING_SPINNER_WHEEL: {
      /* axisymmetric body on axis n at p, relative rate wf: W = W_K +
       * n_b in its column, al0 = alK + wf wK x n_b, I = Aw (E - n n^T) +
       * beta n n^T; force -gamma wf (5.3) */
      const double wf = u[dm->iu];
      double nb[3], I[9], al[3], we[3];
      sp_mv(K->R, dm->p, d);
      int n = carrier_point(K, w, d, r, idx, Vc, a0);
      add_trans(&A, dm->mass, r, n, idx, Vc, a0);
      sp_mv(K->R, dm->n, nb);
      for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
          I[3 * i + j] = dm->Aw_eff * ((i == j) - nb[i] * nb[j]) +
                         dm->beta * nb[i] * nb[j];
      sp_cross(K->wK, nb, al);
      for (int c = 0; c < 3; c++) {
        al[c] = K->alK[c] + wf * al[c];
        we[c] = K->wK[c] + wf * nb[c];
      }
      n = carrier_W(K, iw, Wc, dm->iu, nb);
      add_rot(&A, n, iw, Wc, I, al, we);
      A.f[dm->iu] -= dm->gamma * wf;
      Dk = dm->gamma * wf * wf;
      break;
    }
    case CONING_SPINNER_SPRING: {
      /* rho = p + x n (5.4): F_x = -k x - c x' */
      const double xs = x[dm->iq], xd = u[dm->iu];
      for (int c = 0; c < 3; c++)
        rho[c] = dm->p[c] + xs * dm->n[c];
      sp_mv(K->R, rho, d);
      int n = carrier_point(K, w, d, r, idx, Vc, a0);
      const double zero[3] = {0, 0, 0};
      idx[n] = dm->iu;
      own_col(K, dm->n, zero, xd, Vc[n], a0);
      add_trans(&A, dm->m_eff, r, n + 1, idx, Vc, a0);
      A.f[dm->iu] -= dm->k * xs + dm->c * xd;
      V += 0.5 * dm->k * xs * xs;
      Dk = dm->c * xd * xd;
      break;
    }
    case CONING_SPINNER_PENDULUM:
    case CONING_SPINNER_BALL: {
      /* rho = h + l (cos th e0 + sin th e1) (5.4); pendulum: -k th - c th';
       * ball: -c_b R^2 th' and one-sided end-stop springs beyond th_max */
      const double th = x[dm->iq], thd = u[dm->iu], l = dm->l_eff;
      const double ct = cos(th), st = sin(th);
      double er[3], et[3], d2[3];
      for (int c = 0; c < 3; c++) {
        er[c] = ct * dm->e0[c] + st * dm->e1[c];
        et[c] = l * (-st * dm->e0[c] + ct * dm->e1[c]);
        rho[c] = dm->p[c] + l * er[c];
        d2[c] = -l * er[c];
      }
      sp_mv(K->R, rho, d);
      int n = carrier_point(K, w, d, r, idx, Vc, a0);
      idx[n] = dm->iu;
      own_col(K, et, d2, thd, Vc[n], a0);
      add_trans(&A, dm->m_eff, r, n + 1, idx, Vc, a0);
      /* a rolling ball's relative spin: kappa m R^2 th'^2 / 2 (an added
       * relative inertia, docs/spinner.md 5.4, an approximation) */
      if (dm->kappa > 0)
        A.M[(size_t)dm->iu * nM + (size_t)dm->iu] +=
            dm->kappa * dm->m_eff * l * l;
      double gen = -dm->k * th - dm->c_eff * thd;
      V += 0.5 * dm->k * th * th;
      if (dm->kind == CONING_SPINNER_BALL && isfinite(dm->theta_max)) {
        const double ex = fabs(th) - dm->theta_max;
        if (ex > 0) {
          gen -= dm->k_stop * ex * (th > 0 ? 1.0 : -1.0);
          V += 0.5 * dm->k_stop * ex * ex;
        }
      }
      A.f[dm->iu] += gen;
      Dk = dm->c_eff * thd * thd;
      break;
    }
    case CONING_SPINNER_SLUG: {
      /* mass at the cavity centre (a carrier point); rotation explicit,
       * Eq. (5.6): J (w_s' + w x w_s) = -nu (w_s - wK), reaction on the
       * carrier's w (and Omega) rows */
      const double *ws_ = u + dm->iu;
      sp_mv(K->R, dm->p, d);
      int n = carrier_point(K, w, d, r, idx, Vc, a0);
      add_trans(&A, dm->mass, r, n, idx, Vc, a0);
      double rel[3], wxs[3];
      for (int c = 0; c < 3; c++)
        rel[c] = ws_[c] - K->wK[c];
      for (int c = 0; c < 3; c++)
        A.f[c] += dm->gamma * rel[c];
      if (K->col >= 0) A.f[K->col] += dm->gamma * sp_dot(K->a, rel);
      if (slug_acc) {
        sp_cross(w, ws_, wxs);
        for (int c = 0; c < 3; c++)
          slug_acc[3 * islug + c] = -wxs[c] - dm->gamma / dm->beta * rel[c];
      }
      Dk = dm->gamma * sp_dot(rel, rel);
      islug++;
      break;
    }
    }
    D += Dk;
    if (inv) inv->Dk[k] = Dk;
  }

  /* appendages (5.7): particle clusters with foreshortening */
  for (size_t a = 0; a < p->napp; a++) {
    const coning_spinner_app *ap = &p->app[a];
    const coning_spinner_app_data *ad = ap->data;
    const spinner_carrier *K = &car[1 + ap->carrier];
    const size_t N = ap->nmodes;
    const double *eta = x + ap->iq, *deta = u + ap->iu;
    double RKA[9], Qb[3], exb[3];
    sp_mm(K->R, ap->C_KA, RKA);
    sp_mv(K->R, ap->at, Qb);
    sp_mv(RKA, ad->ex, exb);
    double Deta[CONING_SPINNER_MAX_MODES], s = 0.0, qd = 0.0;
    size_t body = (size_t)-1;
    for (size_t pi = 0; pi < ad->npart; pi++) {
      const double *psi = ad->psi + pi * 3 * N;
      if (ad->chain && ad->pbody[pi] != body) { /* D_j eta, eta^T D eta, ... */
        body = ad->pbody[pi];
        const double *Dj = ad->D + body * N * N;
        s = qd = 0.0;
        for (size_t i = 0; i < N; i++) {
          double di = 0.0, dd = 0.0;
          for (size_t j = 0; j < N; j++) {
            di += Dj[i * N + j] * eta[j];
            dd += Dj[i * N + j] * deta[j];
          }
          Deta[i] = di;
          s += eta[i] * di;
          qd += deta[i] * dd;
        }
      }
      double rhoA[3];
      for (int c = 0; c < 3; c++) {
        double v = ad->pr[3 * pi + c];
        for (size_t k = 0; k < N; k++)
          v += psi[c * N + k] * eta[k];
        rhoA[c] = v - (ad->chain ? 0.5 * s * ad->ex[c] : 0.0);
      }
      sp_mv(RKA, rhoA, d);
      for (int c = 0; c < 3; c++)
        d[c] += Qb[c];
      int n = carrier_point(K, w, d, r, idx, Vc, a0);
      double vs[3] = {0, 0, 0};
      for (size_t k = 0; k < N; k++) {
        double col[3];
        for (int c = 0; c < 3; c++)
          col[c] = psi[c * N + k] - (ad->chain ? ad->ex[c] * Deta[k] : 0.0);
        idx[n + (int)k] = (int)(ap->iu + k);
        sp_mv(RKA, col, Vc[n + (int)k]);
        for (int c = 0; c < 3; c++)
          vs[c] += Vc[n + (int)k][c] * deta[k];
      }
      double t2[3];
      sp_cross(K->wK, vs, t2);
      for (int c = 0; c < 3; c++)
        a0[c] += 2.0 * t2[c] - (ad->chain ? qd * exb[c] : 0.0);
      add_trans(&A, ad->pm[pi], r, n + (int)N, idx, Vc, a0);
    }
    for (size_t k = 0; k < N; k++) {
      const double sg = ad->sigma[k],
                   dl = isfinite(ap->delta) ? ap->delta : ad->delta[k];
      A.f[ap->iu + k] -= sg * sg * eta[k] + 2.0 * dl * sg * deta[k];
      V += 0.5 * sg * sg * eta[k] * eta[k];
      Dapp += 2.0 * dl * sg * deta[k] * deta[k];
    }
  }

  /* yo-yo masses (5.8): held, unwinding (phi_y), hinged (psi), released */
  if (p->has_yoyo && phase != CONING_SPINNER_YOYO_RELEASED) {
    const coning_spinner_yoyo *yo = &p->yoyo;
    const spinner_carrier *K = &car[1 + yo->carrier];
    const double s = x[p->u_yo - 3], sd = u[p->u_yo], R = yo->radius;
    double al = yo->anchor, rr[3], d1[3] = {0, 0, 0}, d2[3] = {0, 0, 0};
    if (phase == CONING_SPINNER_YOYO_UNWINDING) al += s;
    if (phase == CONING_SPINNER_YOYO_HINGED) al += yo->phi_L;
    double er[3], et[3];
    for (int c = 0; c < 3; c++) {
      er[c] = cos(al) * yo->x[c] + sin(al) * yo->yv[c];
      et[c] = -sin(al) * yo->x[c] + cos(al) * yo->yv[c];
    }
    for (int c = 0; c < 3; c++) {
      if (phase == CONING_SPINNER_YOYO_HELD) {
        rr[c] = R * er[c];
      } else if (phase == CONING_SPINNER_YOYO_UNWINDING) {
        rr[c] = R * er[c] - R * s * et[c];
        d1[c] = R * s * er[c];
        d2[c] = R * (er[c] + s * et[c]);
      } else { /* hinged at the tangent point, psi from the tangent */
        const double L = yo->length, cp = cos(s), sp = sin(s);
        rr[c] = R * er[c] + L * (-cp * et[c] + sp * er[c]);
        d1[c] = L * (sp * et[c] + cp * er[c]);
        d2[c] = L * (cp * et[c] - sp * er[c]);
      }
    }
    for (int sg = -1; sg <= 1; sg += 2) { /* the symmetric pair */
      double rho2[3], dd1[3], dd2[3];
      for (int c = 0; c < 3; c++) {
        rho2[c] = yo->at[c] + sg * rr[c];
        dd1[c] = sg * d1[c];
        dd2[c] = sg * d2[c];
      }
      sp_mv(K->R, rho2, d);
      int n = carrier_point(K, w, d, r, idx, Vc, a0);
      if (phase != CONING_SPINNER_YOYO_HELD) {
        idx[n] = (int)p->u_yo;
        own_col(K, dd1, dd2, sd, Vc[n], a0);
        n++;
      }
      add_trans(&A, 0.5 * yo->mass, r, n, idx, Vc, a0);
    }
  }
  if (p->has_yoyo && (phase == CONING_SPINNER_YOYO_HELD ||
                      phase == CONING_SPINNER_YOYO_RELEASED)) {
    /* no yo-yo coordinate: an identity row keeps the solve's size */
    A.M[p->u_yo * nM + p->u_yo] = 1.0;
    A.f[p->u_yo] = 0.0;
  }

  /* external couples on the platform (section 7) */
  double tau[3] = {0, 0, 0};
  for (size_t k = 0; k < p->ntorque; k++) {
    const coning_spinner_torque *tq = &p->torque[k];
    double tv[3];
    if (tq->kind == CONING_SPINNER_TORQUE_CONSTANT) {
      memcpy(tv, tq->value, sizeof tv);
    } else if (tq->kind == CONING_SPINNER_TORQUE_TABLE) {
      tv[0] = interp(tq->t, tq->x, tq->nt, t);
      tv[1] = interp(tq->t, tq->y, tq->nt, t);
      tv[2] = interp(tq->t, tq->z, tq->nt, t);
    } else {
      continue;
    }
    if (tq->frame == 1) { /* inertial: body components C^T tau */
      double tb[3];
      sp_mtv(Cq, tv, tb);
      memcpy(tv, tb, sizeof tv);
    }
    for (int c = 0; c < 3; c++)
      tau[c] += tv[c];
  }
  for (int c = 0; c < 3; c++)
    A.f[c] += tau[c];
  Px = sp_dot(tau, w);

  /* the mass-centre term -P^T P/Mt, -P^T A0/Mt; gravity gradient's
   * -P^T G r_c (sum f_e = 0) */
  double rc[3] = {0, 0, 0};
  if (A.Mt > 0) {
    const double im = 1.0 / A.Mt;
    for (int c = 0; c < 3; c++)
      rc[c] = A.mr[c] * im;
    double Grc[3] = {0, 0, 0};
    if (A.gg) sp_mv(A.G, rc, Grc);
    for (size_t i = 0; i < nM; i++) {
      const double pi0 = ws->P[i], pi1 = ws->P[nM + i], pi2 = ws->P[2 * nM + i];
      double *row = ws->M + i * nM;
      for (size_t j = 0; j <= i; j++)
        row[j] -=
            (pi0 * ws->P[j] + pi1 * ws->P[nM + j] + pi2 * ws->P[2 * nM + j]) *
            im;
      A.f[i] += (pi0 * A.A0[0] + pi1 * A.A0[1] + pi2 * A.A0[2]) * im -
                (pi0 * Grc[0] + pi1 * Grc[1] + pi2 * Grc[2]);
    }
  }
  /* jet damping during the burn (seed 003 Eqs. 23-24, docs/spinner.md):
   * Mdot [|rn - rc|^2 E - (rn - rc)(rn - rc)^T] w + Mdot Rn^2 F (a.w) a */
  if (p->has_burn && dmB != 0.0) {
    const coning_spinner_burn *b = &p->burn;
    if (b->nnozzle) {
      const double rn[3] = {b->nozzle[0] - rc[0], b->nozzle[1] - rc[1],
                            b->nozzle[2] - rc[2]};
      const double r2 = sp_dot(rn, rn), rw = sp_dot(rn, w);
      for (int c = 0; c < 3; c++)
        A.f[c] += dmB * (r2 * w[c] - rn[c] * rw);
    }
    const double aw = sp_dot(b->a, w);
    for (int c = 0; c < 3; c++)
      A.f[c] += dmB * b->exit_radius * b->exit_radius * b->swirl * aw * b->a[c];
  }
  /* mirror the lower triangle */
  for (size_t i = 0; i < nM; i++)
    for (size_t j = 0; j < i; j++)
      ws->M[j * nM + i] = ws->M[i * nM + j];

  if (inv) {
    double T = 0.0, H[3] = {0, 0, 0};
    for (size_t i = 0; i < nM; i++) {
      double s = 0.0;
      for (size_t j = 0; j < nM; j++)
        s += ws->M[i * nM + j] * u[j];
      T += 0.5 * u[i] * s;
      if (i < 3) H[i] = s;
    }
    for (size_t k = 0; k < p->ndamp; k++) { /* the slugs' own rotation */
      const coning_spinner_damper *dm = &p->damper[k];
      if (dm->kind != CONING_SPINNER_SLUG) continue;
      const double *wsl = u + dm->iu;
      T += 0.5 * dm->beta * sp_dot(wsl, wsl);
      for (int c = 0; c < 3; c++)
        H[c] += dm->beta * wsl[c];
    }
    inv->T = T, inv->V = V;
    memcpy(inv->H, H, sizeof H);
    inv->Vgg = 0.0;
    if (A.gg) {
      const double ro = sp_dot(A.o, rc);
      inv->Vgg =
          -0.5 * A.wo2 * (A.S2 - A.Mt * (3.0 * ro * ro - sp_dot(rc, rc))) +
          A.Vrot;
    }
    inv->D = D + Dapp + Drot, inv->Dapp = Dapp, inv->Drot = Drot;
    inv->Pm = Pm, inv->Px = Px;
  } else {
    /* the work integrals' rates, for the rhs */
    ws->tmp[0] = D + Dapp + Drot, ws->tmp[1] = Pm, ws->tmp[2] = Px;
  }
  return GSL_SUCCESS;
}

int coning_spinner_system(const coning_spinner_params *p, coning_spinner_ws *w,
                          double t, const double y[], double *Mm, double *fr)
{
  int rc = coning_spinner_assemble(p, w, t, y, NULL, NULL);
  if (rc) return rc;
  if (Mm) memcpy(Mm, w->M, p->nM * p->nM * sizeof *Mm);
  if (fr) memcpy(fr, w->f, p->nM * sizeof *fr);
  return GSL_SUCCESS;
}

int coning_spinner_invariants(const coning_spinner_params *p,
                              coning_spinner_ws *w, double t, const double y[],
                              coning_spinner_inv *out)
{
  memset(out, 0, sizeof *out);
  return coning_spinner_assemble(p, w, t, y, out, NULL);
}
