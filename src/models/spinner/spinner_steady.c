/* spinner_steady.c -- the configurable spinner's steady motion for
 * linear_stability (issue 11; theory: /work/notes/spinner/
 * linear_stability.md, docs/linear-stability.md).
 *
 * Torque-free: the platform spins at w0 = (initial w).e about the cone axis
 * e (which must be a principal axis of the vehicle in its steady state:
 * the residual check says so otherwise), every rotor at its steady
 * relative rate (the initial spin of a free frictionless rotor; g0/c for a
 * constant motor torque against friction; the command of a speed loop,
 * its integrator balancing the friction), 1-dof dampers and appendage
 * modes at rest in their centrifugal equilibrium (Newton on their
 * coordinates from the deck's initial values), rings at rest in their
 * carrier, slugs turning with theirs. The attitude quaternion and the work
 * integrals are dropped (cyclic); a rotor angle is dropped when the
 * equations do not depend on it (an axisymmetric rotor and whatever it
 * carries about its axis: tested on a perturbed state). When one rotor's
 * angle matters (a damper off its axis) the steady motion is periodic in
 * platform coordinates with the period 2 pi/|Omega|: its angle is kept and
 * the roots are Floquet exponents (linear_stability.md 7).
 *
 * Zero roots (linear_stability.md 4): the spin-rate family (|H|) and each
 * free frictionless rotor's rate, as the tangents of the families of
 * steady motions (the steady state solved again at a neighbouring rate);
 * the phase along the orbit when periodic. A speed loop without integral
 * gain leaves its integrator state cyclic (a zero column).
 *
 * Energy sink of each damper (references.md R4.1-R4.2, R6-R11): lambda_K
 * = h_a/I_t - nu_K seen in its carrier K (nu_K the carrier's axial
 * inertial rate), D from coning_spinner_sink, sigma = D H/(lambda I_t^2);
 * the mode-splitting parameter r of linear_stability.md (5.3) from the
 * damper's generalised mass, stiffness (centrifugal part included) and
 * damping.
 *
 * Gravity gradient: spinner_steady_gg.c (a chart in the orbiting frame).
 * Refused: burns, yo-yos, constant or tabulated torques, motor tables,
 * despin loops, unbalanced rotors (no steady spin). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_linalg.h>
#include "spinner_steady.h"

typedef coning_spinner_params P;

/* ---- the steady state -------------------------------------------------- */

/* Rotor i's steady relative rate and controller states (z: its 2 speed-loop
 * states, may be NULL). */
int coning_spinner_rotor_rate(const P *p, size_t i, double *Om, double z[2],
                              coning_err *err)
{
  const coning_spinner_rotor *r = &p->rotor[i];
  char key[64];
  snprintf(key, sizeof key, "parameters.rotors[%zu]", i);
  *Om = r->spin0;
  if (z) z[0] = z[1] = 0.0;
  const double c = r->friction;
  if (!r->has_motor || r->motor.kind == CONING_SPINNER_MOTOR_NONE) {
    if (c > 0 && r->spin0 != 0)
      return coning_errk(err, CONING_EINPUT, key,
                         "rotor %s: bearing friction and no motor: the "
                         "relative spin decays, so only spin 0 is steady",
                         r->name);
    return CONING_OK;
  }
  const coning_spinner_motor *m = &r->motor;
  switch (m->kind) {
  case CONING_SPINNER_MOTOR_CONSTANT:
    if (!(c > 0))
      return coning_errk(err, CONING_EINPUT, key,
                         "rotor %s: a constant motor torque with no bearing "
                         "friction spins the rotor up: no steady motion",
                         r->name);
    *Om = m->g0 / c;
    return CONING_OK;
  case CONING_SPINNER_MOTOR_SPEED:
    if (m->ki != 0) {
      /* e = 0: the integrator holds the friction torque */
      *Om = m->cmd_d;
      if (z) z[0] = (c * m->cmd_d - m->g0) / m->ki;
    } else {
      /* g0 + (kp + k_lag) e = c Omega, the lag branch at its steady k e */
      const double kl = m->tau_lag > 0 ? m->k_lag : 0.0, kk = m->kp + kl;
      if (!(c + kk > 0))
        return coning_errk(err, CONING_EINPUT, key,
                           "rotor %s: a speed loop without gains against no "
                           "friction: no steady rate",
                           r->name);
      *Om = (m->g0 + kk * m->cmd_d) / (c + kk);
      if (z && m->tau_lag > 0) z[1] = m->k_lag * (m->cmd_d - *Om);
    }
    return CONING_OK;
  default:
    return coning_errk(
        err, CONING_EINPUT, key,
        "rotor %s: a %s motor has no steady motion in "
        "linear_stability (a table is a transient; the despin "
        "loop's pointing angle is not modelled here)",
        r->name, m->kind == CONING_SPINNER_MOTOR_TABLE ? "table" : "despin");
  }
}

/* The speeds and controller states of the steady motion at platform spin
 * w0 and rotor rates Om[] (NULL: their steady values) into y, the
 * coordinates left as they are. */
static int set_speeds(const P *p, double w0, const double *Om, double *y,
                      coning_err *err)
{
  double *u = y + p->i_u;
  for (int c = 0; c < 3; c++)
    u[c] = w0 * p->e[c];
  for (size_t i = 0; i < p->nrot; i++) {
    const coning_spinner_rotor *r = &p->rotor[i];
    double Omi, z[2];
    int rc = coning_spinner_rotor_rate(p, i, &Omi, z, err);
    if (rc) return rc;
    u[p->u_rot + i] = Om ? Om[i] : Omi;
    if (r->iz >= 0 && r->motor.kind == CONING_SPINNER_MOTOR_SPEED) {
      y[p->i_z + (size_t)r->iz] = z[0];
      y[p->i_z + (size_t)r->iz + 1] = z[1];
    }
  }
  for (size_t k = 0; k < p->ndamp; k++) {
    const coning_spinner_damper *d = &p->damper[k];
    if (d->kind != CONING_SPINNER_SLUG) {
      u[d->iu] = 0.0;
      continue;
    }
    for (int c = 0; c < 3; c++) { /* the slug turns with its carrier */
      double wk = u[c];
      if (d->carrier >= 0)
        wk += u[p->u_rot + (size_t)d->carrier] * p->rotor[d->carrier].a[c];
      u[d->iu + c] = wk;
    }
  }
  for (size_t a = 0; a < p->napp; a++)
    for (size_t k = 0; k < p->app[a].nmodes; k++)
      u[p->app[a].iu + (int)k] = 0.0;
  return CONING_OK;
}

/* The damper and appendage coordinates' equilibrium: g(q) = the
 * accelerations of their own speeds (coordinate k <-> speed 3 + k,
 * spinner.h), its Jacobian A = dg/dq (forward differences) factored. */
typedef struct {
  size_t np, k0, ia; /* positions, first coordinate, first acceleration */
  gsl_matrix *A;
  gsl_permutation *perm;
  gsl_vector *b, *dx;
  double *fp; /* dim scratch */
  int have;   /* A holds the LU at the last state solved */
} eqm;

static int rhs_at(const P *p, coning_spinner_ws *w, const double *y, double *f,
                  coning_err *err)
{
  if (coning_model_spinner.rhs(0.0, y, f, p, w))
    return coning_errk(err, CONING_EINPUT, "parameters",
                       "the right-hand side failed near the steady state");
  return CONING_OK;
}

/* A = dg/dq at y (f = rhs(y) given), factored */
static int eqm_jac(const P *p, coning_spinner_ws *w, eqm *e, double *y,
                   const double *f, coning_err *err)
{
  double *x = y + p->i_coord;
  for (size_t j = 0; j < e->np; j++) {
    double *xj = &x[e->k0 + j];
    const double x0 = *xj, h = 1e-7 * fmax(fabs(x0), 1e-2);
    *xj = x0 + h;
    int rc = rhs_at(p, w, y, e->fp, err);
    *xj = x0;
    if (rc) return rc;
    for (size_t i = 0; i < e->np; i++)
      gsl_matrix_set(e->A, i, j, (e->fp[e->ia + i] - f[e->ia + i]) / h);
  }
  int sg;
  if (gsl_linalg_LU_decomp(e->A, e->perm, &sg) ||
      fabs(gsl_linalg_LU_det(e->A, sg)) == 0)
    return coning_errk(err, CONING_EINPUT, "parameters.dampers",
                       "no centrifugal equilibrium of the dampers and "
                       "appendages (a coordinate without stiffness)");
  e->have = 1;
  return CONING_OK;
}

/* The steady state for platform spin w0 and rotor rates Om[] into y (the
 * others from the deck): speeds, controller states, then Newton on the
 * damper and appendage coordinates (f: dim scratch, rhs(y) on return). */
static int build(const P *p, coning_spinner_ws *w, double w0, const double *Om,
                 double *y, double *f, eqm *e, coning_err *err)
{
  int rc = coning_model_spinner.init(p, y, err);
  if (!rc) rc = set_speeds(p, w0, Om, y, err);
  if (!rc) rc = rhs_at(p, w, y, f, err);
  if (rc) return rc;
  e->have = 0;
  if (e->np == 0) return CONING_OK;
  double f0 = 0;
  for (size_t j = 0; j < e->np; j++)
    f0 = fmax(f0, fabs(f[e->ia + j]));
  if (f0 == 0) return CONING_OK; /* symmetric: exact at the start */
  double *x = y + p->i_coord;
  for (int it = 0; it < 40; it++) {
    double fn = 0;
    for (size_t j = 0; j < e->np; j++) {
      gsl_vector_set(e->b, j, -f[e->ia + j]);
      fn = fmax(fn, fabs(f[e->ia + j]));
    }
    if (fn <= 1e-15 * f0) break;
    if ((rc = eqm_jac(p, w, e, y, f, err))) return rc;
    gsl_linalg_LU_solve(e->A, e->perm, e->b, e->dx);
    double step = 0, xs = 0;
    for (size_t j = 0; j < e->np; j++) {
      x[e->k0 + j] += gsl_vector_get(e->dx, j);
      step = fmax(step, fabs(gsl_vector_get(e->dx, j)));
      xs = fmax(xs, fabs(x[e->k0 + j]));
    }
    if ((rc = rhs_at(p, w, y, f, err))) return rc;
    if (step <= 1e-14 * fmax(xs, 1e-300)) break;
  }
  return CONING_OK;
}

/* The tangent of the steady family along one parameter (the platform spin,
 * or rotor r's rate: r < 0 the spin) at the steady y: the speeds' change
 * per unit, and the coordinates' -A^-1 dg/dparameter (differences at fixed
 * coordinates, 2 evaluations) into t (dim). */
static int tangent(const P *p, coning_spinner_ws *w, eqm *e, double w0,
                   const double *Om0, int r, const double *y, double *f,
                   double *y2, double *t, coning_err *err)
{
  double Om[CONING_SPINNER_MAX_ROTORS];
  for (size_t i = 0; i < p->nrot; i++)
    Om[i] = Om0[i];
  const double h = 1e-6 * fmax(fabs(r < 0 ? w0 : Om0[r]), 1e-3);
  memcpy(y2, y, p->dim * sizeof *y2);
  int rc;
  if (r < 0)
    rc = set_speeds(p, w0 + h, Om, y2, err);
  else
    Om[r] += h, rc = set_speeds(p, w0, Om, y2, err);
  if (!rc) rc = rhs_at(p, w, y2, e->fp, err);
  if (rc) return rc;
  for (size_t i = 0; i < p->dim; i++)
    t[i] = y2[i];
  for (size_t j = 0; j < e->np; j++)
    gsl_vector_set(e->b, j, e->fp[e->ia + j]);
  if (r < 0)
    rc = set_speeds(p, w0 - h, Om, y2, err);
  else
    Om[r] -= 2 * h, rc = set_speeds(p, w0, Om, y2, err);
  if (!rc) rc = rhs_at(p, w, y2, e->fp, err);
  if (rc) return rc;
  for (size_t i = 0; i < p->dim; i++)
    t[i] = (t[i] - y2[i]) / (2 * h);
  double dg = 0;
  for (size_t j = 0; j < e->np; j++) {
    const double v = (gsl_vector_get(e->b, j) - e->fp[e->ia + j]) / (2 * h);
    gsl_vector_set(e->b, j, -v);
    dg = fmax(dg, fabs(v));
  }
  if (e->np && dg > 0) {
    if (!e->have) {
      memcpy(y2, y, p->dim * sizeof *y2);
      if ((rc = eqm_jac(p, w, e, y2, f, err))) return rc;
    }
    gsl_linalg_LU_solve(e->A, e->perm, e->b, e->dx);
    for (size_t j = 0; j < e->np; j++)
      t[p->i_coord + e->k0 + j] = gsl_vector_get(e->dx, j);
  }
  return CONING_OK;
}

/* ---- names of the coordinates ------------------------------------------ */

static const char *name(const void *vp, size_t i)
{
  const P *p = vp;
  static const char *const w[] = {"w1", "w2", "w3"};
  static const char *const rot[] = {"Omega1", "Omega2", "Omega3", "Omega4"};
  static const char *const phi[] = {"phi1", "phi2", "phi3", "phi4"};
  static const char *const dq[] = {"d1", "d2", "d3", "d4",
                                   "d5", "d6", "d7", "d8"};
  static const char *const du[] = {"d1_rate", "d2_rate", "d3_rate", "d4_rate",
                                   "d5_rate", "d6_rate", "d7_rate", "d8_rate"};
  if (i >= p->i_u && i < p->i_u + 3) return w[i - p->i_u];
  if (i >= p->i_u + p->u_rot && i < p->i_u + p->u_rot + p->nrot)
    return rot[i - p->i_u - p->u_rot];
  if (i >= p->i_coord && i < p->i_coord + p->nrot) return phi[i - p->i_coord];
  static const char *const zi[] = {"z_int1", "z_int2", "z_int3", "z_int4"};
  static const char *const zl[] = {"z_lag1", "z_lag2", "z_lag3", "z_lag4"};
  for (size_t r = 0; r < p->nrot; r++)
    if (p->rotor[r].iz >= 0 && i >= p->i_z + (size_t)p->rotor[r].iz &&
        i < p->i_z + (size_t)p->rotor[r].iz + 2)
      return i == p->i_z + (size_t)p->rotor[r].iz ? zi[r] : zl[r];
  for (size_t k = 0; k < p->ndamp; k++) {
    const coning_spinner_damper *d = &p->damper[k];
    if (d->iq >= 0 && i == p->i_coord + (size_t)d->iq) return dq[k];
    if (d->kind != CONING_SPINNER_SLUG && i == p->i_u + (size_t)d->iu)
      return d->iq >= 0 ? du[k] : dq[k]; /* a ring's rate: its coordinate */
    if (d->kind == CONING_SPINNER_SLUG && i >= p->i_u + (size_t)d->iu &&
        i < p->i_u + (size_t)d->iu + 3)
      return dq[k];
  }
  return NULL;
}

/* ---- energy sink ------------------------------------------------------- */

/* (5.3) from the dissipation D at unit transverse rate, for a damper of
 * generalised mass mq, stiffness kq, damping cq driven at lam:
 * |F|^2 = 2 D [(kq - mq lam^2)^2 + cq^2 lam^2]/(cq lam^2),
 * Omega_c^2 = |F|^2/(mq I_t), omega_d = (kq/mq)^1/2, detuning
 * |omega_d - |lam||, zeta omega_d = cq/(2 mq). */
static double split_r(double D, double mq, double kq, double cq, double lam,
                      double It)
{
  if (!(mq > 0) || !(cq > 0) || lam == 0) return NAN;
  const double l2 = lam * lam, det = kq - mq * l2;
  const double F2 = 2 * D * (det * det + cq * cq * l2) / (cq * l2);
  const double wd = kq > 0 ? sqrt(kq / mq) : 0.0, zw = cq / (2 * mq);
  const double dl = wd - fabs(lam);
  return F2 / (mq * It) / (dl * dl + zw * zw);
}

static void carrier_frame(const P *p, int c, double R[9], double o[3],
                          double e3[3])
{
  static const double E[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  if (c < 0) {
    memcpy(R, E, sizeof E);
    o[0] = o[1] = o[2] = 0;
    memcpy(e3, p->e, 3 * sizeof *e3);
    return;
  }
  const coning_spinner_rotor *r = &p->rotor[c];
  double Rp[9];
  sp_rot(r->a, r->angle0, Rp);
  sp_mm(Rp, r->R0, R);
  memcpy(o, r->at, 3 * sizeof *o);
  memcpy(e3, r->a, 3 * sizeof *e3);
}

static double damper_r(const P *p, size_t k, double D, double lam, double nu,
                       double It)
{
  const coning_spinner_damper *d = &p->damper[k];
  double R[9], o[3], e3[3];
  carrier_frame(p, d->carrier, R, o, e3);
  switch (d->kind) {
  case CONING_SPINNER_RING:
  case CONING_SPINNER_WHEEL:
    return split_r(D, d->beta, 0.0, d->gamma, lam, It);
  case CONING_SPINNER_SLUG: /* the slug responds at the inertial rate */
    return split_r(D, d->beta, 0.0, d->gamma, lam + nu, It);
  case CONING_SPINNER_SPRING: {
    double n[3], en[3];
    sp_mv(R, d->n, n);
    sp_cross(e3, n, en);
    const double kq = d->k - d->m_eff * nu * nu * sp_dot(en, en);
    return split_r(D, d->m_eff, kq, d->c, lam, It);
  }
  case CONING_SPINNER_PENDULUM:
  case CONING_SPINNER_BALL: {
    double e0[3], e1[3], pb[3], rho[3], a[3], b[3], c3[3];
    sp_mv(R, d->e0, e0);
    sp_mv(R, d->e1, e1);
    sp_mv(R, d->p, pb);
    const double l = d->l_eff, m = d->m_eff;
    for (int c = 0; c < 3; c++)
      rho[c] = pb[c] + o[c] + l * e0[c];
    sp_cross(e3, e1, a);
    sp_cross(e3, rho, b);
    sp_cross(e3, e0, c3);
    const double kc = -m * nu * nu * (l * l * sp_dot(a, a) - l * sp_dot(b, c3));
    return split_r(D, m * l * l * (1.0 + d->kappa), d->k + kc, d->c_eff, lam,
                   It);
  }
  }
  return NAN;
}

static const char *const kind_name[] = {
    "ring", "viscous_wheel", "spring_mass", "pendulum", "ball_in_tube", "slug"};

/* the q-th slug's inertia */
static double slug_J(const P *p, size_t q)
{
  for (size_t k = 0; k < p->ndamp; k++)
    if (p->damper[k].kind == CONING_SPINNER_SLUG &&
        (size_t)p->damper[k].iu == p->u_slug + 3 * q)
      return p->damper[k].beta;
  return 0.0;
}

/* ---- the hook ---------------------------------------------------------- */

int coning_spinner_steady(const void *vp, void *vw, coning_steady *s,
                          coning_err *err)
{
  const P *p = vp;
  coning_spinner_ws *w = vw;
  int rc;
  if (p->has_burn)
    return coning_errk(err, CONING_EINPUT, "parameters.burn",
                       "a burn changes the vehicle: no steady motion");
  if (p->has_yoyo)
    return coning_errk(err, CONING_EINPUT, "parameters.yoyo",
                       "a yo-yo despin is a transient: no steady motion");
  int gg = 0;
  for (size_t k = 0; k < p->ntorque; k++) {
    if (p->torque[k].kind == CONING_SPINNER_TORQUE_GG) {
      gg = 1;
      continue;
    }
    char key[64];
    snprintf(key, sizeof key, "parameters.torques[%zu]", k);
    return coning_errk(err, CONING_EINPUT, key,
                       "a %s torque on the vehicle leaves no steady spin",
                       p->torque[k].kind == CONING_SPINNER_TORQUE_TABLE
                           ? "tabulated"
                           : "constant");
  }
  for (size_t i = 0; i < p->nrot; i++)
    if (p->rotor[i].J_xy[0] != 0 || p->rotor[i].J_xy[1] != 0 ||
        p->rotor[i].J_xy[2] != 0) {
      char key[64];
      snprintf(key, sizeof key, "parameters.rotors[%zu].J_xy", i);
      return coning_errk(err, CONING_EINPUT, key,
                         "rotor %s is unbalanced (products of inertia): it "
                         "drives the platform at its spin, no steady motion",
                         p->rotor[i].name);
    }
  if (gg) return coning_spinner_steady_gg(p, w, s, err);

  const size_t d = p->dim;
  eqm e = {p->ncoord - p->nrot,
           p->nrot,
           p->i_u + 3 + p->nrot,
           NULL,
           NULL,
           NULL,
           NULL,
           NULL,
           0};
  const size_t np1 = e.np ? e.np : 1;
  e.A = gsl_matrix_alloc(np1, np1);
  e.perm = gsl_permutation_alloc(np1);
  e.b = gsl_vector_alloc(np1), e.dx = gsl_vector_alloc(np1);
  double *f = malloc(5 * d * sizeof *f);
  double *y2 = f + d, *y3 = y2 + d, *f1 = y3 + d;
  e.fp = f1 + d;
  if (!f || !e.A || !e.perm || !e.b || !e.dx) {
    rc = coning_errf(err, CONING_ENOMEM, "spinner steady: no memory");
    goto out;
  }
  const double w0 = sp_dot(p->w0, p->e);
  if ((rc = build(p, w, w0, NULL, s->y, f1, &e, err))) goto out;
  const double *u = s->y + p->i_u;

  /* inertias, momentum, reference rate */
  double Jf[9];
  coning_spinner_frozen_inertia(p, Jf);
  coning_spinner_inv inv;
  if ((rc = coning_spinner_invariants(p, w, 0.0, s->y, &inv))) {
    rc = coning_errk(err, CONING_EINPUT, "parameters",
                     "the steady state's mass matrix does not factor");
    goto out;
  }
  const double H = sqrt(sp_dot(inv.H, inv.H)), ha = sp_dot(inv.H, p->e);
  double e2[3], I1, I2;
  sp_cross(p->e, p->eperp, e2);
  {
    double a[3], b[3];
    sp_mv(Jf, p->eperp, a);
    sp_mv(Jf, e2, b);
    const double j11 = sp_dot(p->eperp, a), j22 = sp_dot(e2, b);
    const double j12 = sp_dot(e2, a), m = 0.5 * (j11 + j22);
    const double q = sqrt(0.25 * (j11 - j22) * (j11 - j22) + j12 * j12);
    I1 = m + q, I2 = m - q;
  }
  const double It = sqrt(I1 * I2);
  s->asym = (I1 - I2) / (I1 + I2);
  const double wref = fmax(fmax(fabs(w0), fabs(ha) / It), 1e-9);

  /* which rotor angles matter: the equations on a perturbed state, the
   * rotor turned by 2 rad, the same to rounding? */
  int periodic = -1;
  memcpy(y2, s->y, d * sizeof *y2);
  for (size_t j = 0; j < p->nu; j++) /* a fixed, irregular perturbation */
    y2[p->i_u + j] += 1e-3 * wref * sin(1.3 + 2.1 * (double)j);
  if ((rc = coning_model_spinner.rhs(0.0, s->y, f, p, w)) ||
      (rc = coning_model_spinner.rhs(0.0, y2, y3, p, w))) {
    rc = coning_errk(err, CONING_EINPUT, "parameters",
                     "the right-hand side failed near the steady state");
    goto out;
  }
  double resp = 0;
  for (size_t j = 0; j < p->nu; j++)
    resp = fmax(resp, fabs(y3[p->i_u + j] - f[p->i_u + j]));
  for (size_t i = 0; i < p->nrot; i++) {
    memcpy(f, y3, d * sizeof *f);
    y2[p->i_coord + i] += 2.0;
    rc = coning_model_spinner.rhs(0.0, y2, y3, p, w);
    y2[p->i_coord + i] -= 2.0;
    if (rc) {
      rc = coning_errk(err, CONING_EINPUT, "parameters",
                       "the right-hand side failed near the steady state");
      goto out;
    }
    double dif = 0;
    for (size_t j = 0; j < p->nu; j++)
      dif = fmax(dif, fabs(y3[p->i_u + j] - f[p->i_u + j]));
    memcpy(y3, f, d * sizeof *f);
    if (dif > 1e-9 * resp && u[p->u_rot + i] != 0) {
      if (periodic >= 0) {
        char key[64];
        snprintf(key, sizeof key, "parameters.rotors[%zu]", i);
        rc = coning_errk(err, CONING_EINPUT, key,
                         "rotors %s and %s both carry something off their "
                         "axes: the steady motion is quasi-periodic (not "
                         "done)",
                         p->rotor[periodic].name, p->rotor[i].name);
        goto out;
      }
      periodic = (int)i;
    }
  }

  /* the mass matrix's diagonal: natural sizes by kinetic energy */
  if ((rc = coning_spinner_assemble(p, w, 0.0, s->y, NULL, NULL))) {
    rc = coning_errk(err, CONING_EINPUT, "parameters",
                     "the steady state's equations failed");
    goto out;
  }
  /* a speed j's scale and weight: a coordinate whose kinetic energy at
   * unit scaled amplitude is that of the vehicle turning at wref, capped
   * at 1 (m, rad, a modal unit) for light elements */
#define MJJ(j) ((j) < p->nM ? w->M[(j)*p->nM + (j)] : 0.0)
  double scl_pos[CONING_SPINNER_MAX_NM];
  for (size_t j = 3; j < p->nM && j < CONING_SPINNER_MAX_NM; j++)
    scl_pos[j] = MJJ(j) > 0 ? fmin(sqrt(It / MJJ(j)), 1.0) : 1.0;
  size_t g = 0;
  /* the platform rates */
  for (int c = 0; c < 3; c++) {
    const size_t k = coning_steady_keep(
        s, p->i_u + (size_t)c,
        fabs(p->e[c]) > 0.9 ? CONING_COORD_SPIN : CONING_COORD_NUTATION, wref,
        -1);
    s->weight[k] = MJJ((size_t)c) * wref * wref / It;
  }
  /* rotors: rate, and the angle when the motion is periodic */
  size_t k_phi = 0, k_om[CONING_SPINNER_MAX_ROTORS];
  for (size_t i = 0; i < p->nrot; i++) {
    const size_t j = p->u_rot + i;
    const double Om = u[j], sc = fmax(fabs(Om), wref);
    const int grp = (int)periodic == (int)i ? (int)g++ : -1;
    k_om[i] = coning_steady_keep(s, p->i_u + j, CONING_COORD_ROTOR, sc, grp);
    s->weight[k_om[i]] = MJJ(j) * sc * sc / It;
    if ((int)i == periodic) {
      k_phi =
          coning_steady_keep(s, p->i_coord + i, CONING_COORD_ROTOR, 1.0, grp);
      s->advance[k_phi] = Om > 0 ? 2 * M_PI : -2 * M_PI;
      s->period = 2 * M_PI / fabs(Om);
    }
  }
  /* 1-dof dampers and appendage modes: coordinate and rate */
  for (size_t k = p->nrot; k < p->ncoord; k++) {
    const size_t j = 3 + k;
    int kind = CONING_COORD_FLEX;
    for (size_t q = 0; q < p->ndamp; q++)
      if (p->damper[q].iq == (int)k) kind = CONING_COORD_DAMPER;
    const double sc = scl_pos[j];
    const double wt = MJJ(j) * sc * sc * wref * wref / It;
    size_t a = coning_steady_keep(s, p->i_coord + k, kind, sc, (int)g);
    s->weight[a] = wt;
    a = coning_steady_keep(s, p->i_u + j, kind, sc * wref, (int)g++);
    s->weight[a] = wt;
  }
  /* rings and viscous wheels (a rate), slugs (three) */
  for (size_t j = p->u_f; j < p->nM; j++) {
    const double sc = scl_pos[j] * wref;
    const size_t a =
        coning_steady_keep(s, p->i_u + j, CONING_COORD_DAMPER, sc, -1);
    s->weight[a] = MJJ(j) * sc * sc / It;
  }
  for (size_t q = 0; q < p->nslug; q++) {
    const int grp = (int)g++;
    for (int c = 0; c < 3; c++) {
      const size_t a = coning_steady_keep(s, p->i_u + p->u_slug + 3 * q + c,
                                          CONING_COORD_DAMPER, wref, grp);
      s->weight[a] = slug_J(p, q) * wref * wref / It;
    }
  }
  /* speed loops: the integrator when it feeds back (ki != 0; else its
   * state is an output that drifts with the steady error), the lag when
   * there is one */
  for (size_t i = 0; i < p->nrot; i++) {
    const coning_spinner_rotor *r = &p->rotor[i];
    if (r->iz < 0 || r->motor.kind != CONING_SPINNER_MOTOR_SPEED) continue;
    for (size_t q = 0; q < 2; q++) {
      if (q == 0 ? r->motor.ki == 0 : !(r->motor.tau_lag > 0)) continue;
      const size_t j = p->i_z + (size_t)r->iz + q;
      coning_steady_keep(s, j, CONING_COORD_CONTROL, fmax(fabs(s->y[j]), 1.0),
                         -1);
    }
  }
#undef MJJ
  const size_t n = s->n;

  /* zero roots: tangents of the families, the phase */
  {
    double Om[CONING_SPINNER_MAX_ROTORS];
    for (size_t i = 0; i < p->nrot; i++)
      Om[i] = u[p->u_rot + i];
    double *row = coning_steady_null(s, "|H| (the spin-rate family)");
    if ((rc = tangent(p, w, &e, w0, Om, -1, s->y, f1, y2, y3, err))) goto out;
    for (size_t i = 0; i < n; i++)
      row[i] = y3[s->idx[i]];
    static const char *const rn[] = {"rotor 1's momentum", "rotor 2's momentum",
                                     "rotor 3's momentum",
                                     "rotor 4's momentum"};
    for (size_t r = 0; r < p->nrot; r++) {
      const coning_spinner_rotor *ro = &p->rotor[r];
      if ((ro->has_motor && ro->motor.kind != CONING_SPINNER_MOTOR_NONE) ||
          ro->friction > 0)
        continue; /* the rate is set */
      row = coning_steady_null(s, rn[r]);
      if ((rc = tangent(p, w, &e, w0, Om, (int)r, s->y, f1, y2, y3, err)))
        goto out;
      for (size_t i = 0; i < n; i++)
        row[i] = y3[s->idx[i]];
    }
    if (periodic >= 0) {
      row = coning_steady_null(s, "phase along the orbit (rotor angle)");
      row[k_phi] = 1.0;
    }
  }

  /* energy sinks */
  for (size_t k = 0; k < p->ndamp; k++) {
    const coning_spinner_damper *dm = &p->damper[k];
    const double nu =
        w0 + (dm->carrier >= 0 ? u[p->u_rot + (size_t)dm->carrier] : 0.0);
    const double lam = ha / It - nu;
    char nm[32];
    snprintf(nm, sizeof nm, "d%zu_%s", k + 1, kind_name[dm->kind]);
    coning_sink *sk = coning_steady_sink(s, nm);
    if (!sk) break;
    sk->lambda = lam;
    sk->D = coning_spinner_sink(p, k, lam, nu);
    sk->sigma = lam != 0 ? sk->D * H / (lam * It * It) : NAN;
    sk->r = damper_r(p, k, sk->D, lam, nu, It);
  }
  /* the nutation in platform coordinates: (H - I1 w0)(H - I2 w0)/(I1 I2) */
  {
    const double q = (H - I1 * w0) * (H - I2 * w0) / (I1 * I2);
    s->nutation = q > 0 ? sqrt(q) : NAN;
  }
  s->name = name;
  snprintf(s->note, sizeof s->note,
           "platform frame, spin %.6g rad/s about the cone axis; attitude%s "
           "dropped%s",
           w0, periodic >= 0 ? "" : " and rotor angles",
           periodic >= 0 ? "; periodic: a rotor carries something off its "
                           "axis (Floquet over its turn)"
                         : "");
out:
  gsl_matrix_free(e.A);
  gsl_permutation_free(e.perm);
  gsl_vector_free(e.b), gsl_vector_free(e.dx);
  free(f);
  return rc;
}
