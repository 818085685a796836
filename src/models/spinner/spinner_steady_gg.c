/* spinner_steady_gg.c -- the steady spin of an axisymmetric spinner in a
 * circular orbit under the gravity gradient, its axis on the orbit normal
 * (references.md R5; Thomson 1962), as a chart for linear_stability.
 *
 * In inertial axes the steady motion is not an equilibrium of the
 * spinner's state (the quaternion turns at the spin, the orbit at w_o, in
 * general incommensurate), but in the orbiting frame it is: the body axis
 * stays on the orbit normal n, the body turns about it at w3 - w_o, and
 * for a vehicle symmetric about its axis that angle is cyclic. The chart
 * (orbiting-frame basis a1 radial, a2 = n x a1, n, turning at w_o about n):
 *
 *   c1, c2   direction cosines of the body axis d on a1, a2 (the tilt),
 *   w1, w2   the inertial angular velocity on f_k = S(n -> d) a_k (the
 *            basis carried to d by the swing S, not spinning with the body),
 *   w3       w.d (the axial rate, inertial),
 *   then every rotor's relative rate and the speed loops' states.
 *
 * From x the spinner's state is built (C_b = S Ro Rot(n, psi) C_ref with
 * Ro the orbit's rotation, psi = (w3* - w_o) t the steady body angle and
 * C_ref = C(initial q), which must put the cone axis on n), the spinner's
 * right-hand side evaluated, and the chart rates formed exactly:
 *   c_k' = (w x d).a_k + d.(w_o n x a_k),
 *   w_k' = C_b w_b'.f_k + w.(S' a_k + S (w_o n x a_k)),  w3' = C_b w_b'.d,
 * S' the derivative of the swing along d' = w x d. Linearised at c = w_t
 * = 0 these are Thomson's equations (R5.1) with the rotors' momentum
 * added; w3 and each free rotor's rate are families (zero roots).
 *
 * Refused: dampers and appendages (their body-fixed positions turn in the
 * chart: periodic, not done), a vehicle not symmetric about its cone axis,
 * rotors off that axis. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "spinner_steady.h"

typedef coning_spinner_params P;

static const coning_spinner_torque *gg_torque(const P *p)
{
  for (size_t k = 0; k < p->ntorque; k++)
    if (p->torque[k].kind == CONING_SPINNER_TORQUE_GG) return &p->torque[k];
  return NULL;
}

/* [v]x applied: out = v x a (a 3 x 3 matrix times a, written out) */
static void swing(const double n[3], const double d[3], double S[9])
{
  double v[3];
  sp_cross(n, d, v);
  const double c = sp_dot(n, d), k = 1.0 / (1.0 + c);
  const double V[9] = {0, -v[2], v[1], v[2], 0, -v[0], -v[1], v[0], 0};
  double V2[9];
  sp_mm(V, V, V2);
  for (int i = 0; i < 9; i++)
    S[i] = (i % 4 == 0) + V[i] + k * V2[i];
}

/* dS along dd */
static void swing_d(const double n[3], const double d[3], const double dd[3],
                    double dS[9])
{
  double v[3], dv[3];
  sp_cross(n, d, v);
  sp_cross(n, dd, dv);
  const double c = sp_dot(n, d), dc = sp_dot(n, dd), k = 1.0 / (1.0 + c);
  const double V[9] = {0, -v[2], v[1], v[2], 0, -v[0], -v[1], v[0], 0};
  const double dV[9] = {0, -dv[2], dv[1], dv[2], 0, -dv[0], -dv[1], dv[0], 0};
  double V2[9], A[9], B[9];
  sp_mm(V, V, V2);
  sp_mm(dV, V, A);
  sp_mm(V, dV, B);
  for (int i = 0; i < 9; i++)
    dS[i] = dV[i] + k * (A[i] + B[i]) - k * k * dc * V2[i];
}

/* body -> inertial matrix to a unit quaternion (scalar first) */
static void mat_quat(const double C[9], double q[4])
{
  const double tr = C[0] + C[4] + C[8];
  if (tr > 0) {
    const double s = 2.0 * sqrt(1.0 + tr);
    q[0] = 0.25 * s, q[1] = (C[7] - C[5]) / s, q[2] = (C[2] - C[6]) / s;
    q[3] = (C[3] - C[1]) / s;
  } else if (C[0] > C[4] && C[0] > C[8]) {
    const double s = 2.0 * sqrt(1.0 + C[0] - C[4] - C[8]);
    q[0] = (C[7] - C[5]) / s, q[1] = 0.25 * s, q[2] = (C[1] + C[3]) / s;
    q[3] = (C[2] + C[6]) / s;
  } else if (C[4] > C[8]) {
    const double s = 2.0 * sqrt(1.0 + C[4] - C[0] - C[8]);
    q[0] = (C[2] - C[6]) / s, q[1] = (C[1] + C[3]) / s, q[2] = 0.25 * s;
    q[3] = (C[5] + C[7]) / s;
  } else {
    const double s = 2.0 * sqrt(1.0 + C[8] - C[0] - C[4]);
    q[0] = (C[3] - C[1]) / s, q[1] = (C[2] + C[6]) / s,
    q[2] = (C[5] + C[7]) / s, q[3] = 0.25 * s;
  }
}

enum { G_C1 = 0, G_C2, G_W1, G_W2, G_W3, G_REST };

/* the chart's frames at (t, x): orbit basis a1, a2, n; d; S; C_b; w_I */
typedef struct {
  double a1[3], a2[3], n[3], d[3], S[9], Cb[9], wI[3];
} gg_frames;

static void frames(const P *p, double t, const double x[], gg_frames *g)
{
  const coning_spinner_torque *tq = gg_torque(p);
  const double wo = tq->orbit_rate;
  double Ro[9], nr[3];
  memcpy(g->n, tq->normal, sizeof g->n);
  sp_rot(g->n, wo * t, Ro);
  sp_mv(Ro, tq->radial, g->a1);
  sp_cross(g->n, tq->radial, nr);
  sp_mv(Ro, nr, g->a2);
  const double c1 = x[G_C1], c2 = x[G_C2];
  const double c3 = sqrt(fmax(1.0 - c1 * c1 - c2 * c2, 0.0));
  for (int c = 0; c < 3; c++)
    g->d[c] = c1 * g->a1[c] + c2 * g->a2[c] + c3 * g->n[c];
  swing(g->n, g->d, g->S);
  double f1[3], f2[3];
  sp_mv(g->S, g->a1, f1);
  sp_mv(g->S, g->a2, f2);
  for (int c = 0; c < 3; c++)
    g->wI[c] = x[G_W1] * f1[c] + x[G_W2] * f2[c] + x[G_W3] * g->d[c];
  /* C_b = S Ro Rot(n, psi) C_ref */
  const double w3s = sp_dot(p->w0, p->e);
  double Rp[9], Cref[9], A[9], B[9];
  sp_rot(g->n, (w3s - wo) * t, Rp);
  coning_spinner_qmat(p->qn, Cref);
  sp_mm(Rp, Cref, A);
  sp_mm(Ro, A, B);
  sp_mm(g->S, B, g->Cb);
}

/* the spinner's state at (t, x) into y */
static void state(const P *p, double t, const double x[], const gg_frames *g,
                  double y[])
{
  memset(y, 0, p->dim * sizeof *y);
  mat_quat(g->Cb, y);
  double *u = y + p->i_u;
  sp_mtv(g->Cb, g->wI, u); /* body components */
  for (size_t i = 0; i < p->nrot; i++) {
    u[p->u_rot + i] = x[G_REST + i];
    y[p->i_coord + i] = p->rotor[i].angle0 + x[G_REST + i] * t;
  }
  for (size_t j = 0; j < p->nz; j++)
    y[p->i_z + j] = x[G_REST + p->nrot + j];
}

static int chart_f(double t, const double x[], double dx[], const void *vp,
                   void *vw)
{
  const P *p = vp;
  coning_spinner_ws *w = vw;
  const double wo = gg_torque(p)->orbit_rate;
  gg_frames g;
  frames(p, t, x, &g);
  double *y = w->y2, *f = w->f2;
  state(p, t, x, &g, y);
  int rc = coning_model_spinner.rhs(t, y, f, p, w);
  if (rc) return rc;
  double dd[3], wdot[3], da1[3], da2[3], on[3];
  sp_cross(g.wI, g.d, dd);
  sp_mv(g.Cb, f + p->i_u, wdot);
  for (int c = 0; c < 3; c++)
    on[c] = wo * g.n[c];
  sp_cross(on, g.a1, da1);
  sp_cross(on, g.a2, da2);
  dx[G_C1] = sp_dot(dd, g.a1) + sp_dot(g.d, da1);
  dx[G_C2] = sp_dot(dd, g.a2) + sp_dot(g.d, da2);
  double dS[9], f1[3], f2[3], df1[3], df2[3], t1[3], t2[3];
  swing_d(g.n, g.d, dd, dS);
  sp_mv(g.S, g.a1, f1);
  sp_mv(g.S, g.a2, f2);
  sp_mv(dS, g.a1, df1);
  sp_mv(dS, g.a2, df2);
  sp_mv(g.S, da1, t1);
  sp_mv(g.S, da2, t2);
  for (int c = 0; c < 3; c++)
    df1[c] += t1[c], df2[c] += t2[c];
  dx[G_W1] = sp_dot(wdot, f1) + sp_dot(g.wI, df1);
  dx[G_W2] = sp_dot(wdot, f2) + sp_dot(g.wI, df2);
  dx[G_W3] = sp_dot(wdot, g.d);
  for (size_t i = 0; i < p->nrot; i++)
    dx[G_REST + i] = f[p->i_u + p->u_rot + i];
  for (size_t j = 0; j < p->nz; j++)
    dx[G_REST + p->nrot + j] = f[p->i_z + j];
  for (size_t i = 0; i < G_REST + p->nrot + p->nz; i++)
    if (!isfinite(dx[i])) return 1;
  return 0;
}

static const char *chart_name(const void *vp, size_t i)
{
  static const char *const nm[] = {"tilt_radial", "tilt_along_track", "w_t1",
                                   "w_t2",        "w_axial",          "Omega1",
                                   "Omega2",      "Omega3",           "Omega4"};
  const P *p = vp;
  if (i < G_REST + p->nrot) return nm[i];
  return NULL;
}

int coning_spinner_steady_gg(const P *p, coning_spinner_ws *w, coning_steady *s,
                             coning_err *err)
{
  (void)w;
  if (p->ndamp || p->napp)
    return coning_errk(err, CONING_EINPUT,
                       p->ndamp ? "parameters.dampers"
                                : "parameters.appendages",
                       "gravity gradient: linear_stability's orbiting-frame "
                       "chart takes a rigid vehicle with rotors (a damper or "
                       "appendage turns with the body in that frame: a "
                       "periodic steady motion, not done)");
  const double *J = p->J, *e = p->e;
  double Je[3];
  sp_mv(J, e, Je);
  const double Ia = sp_dot(e, Je);
  double r[3];
  for (int c = 0; c < 3; c++)
    r[c] = Je[c] - Ia * e[c];
  double e1[3], e2[3], a[3], b[3];
  memcpy(e1, p->eperp, sizeof e1);
  sp_cross(e, e1, e2);
  sp_mv(J, e1, a);
  sp_mv(J, e2, b);
  const double j11 = sp_dot(e1, a), j22 = sp_dot(e2, b), j12 = sp_dot(e2, a);
  const double tol = 1e-12 * (J[0] + J[4] + J[8]);
  if (sqrt(sp_dot(r, r)) > tol || fabs(j11 - j22) > tol || fabs(j12) > tol)
    return coning_errk(err, CONING_EINPUT, "parameters.J11",
                       "gravity gradient: the vehicle must be symmetric about "
                       "its cone axis (transverse inertias %.6g, %.6g, product "
                       "%.3g kg m^2): an asymmetric spinner's steady motion is "
                       "periodic (not done)",
                       j11, j22, j12);
  for (size_t i = 0; i < p->nrot; i++)
    if (fabs(fabs(sp_dot(p->rotor[i].a, e)) - 1.0) > 1e-12 ||
        sqrt(sp_dot(p->rotor[i].at, p->rotor[i].at)) -
                fabs(sp_dot(p->rotor[i].at, e)) >
            1e-12) {
      char key[64];
      snprintf(key, sizeof key, "parameters.rotors[%zu].axis", i);
      return coning_errk(err, CONING_EINPUT, key,
                         "gravity gradient: rotor %s must turn about the cone "
                         "axis (through the mass centre's axis line)",
                         p->rotor[i].name);
    }
  const coning_spinner_torque *tq = gg_torque(p);
  double Cref[9], ne[3];
  coning_spinner_qmat(p->qn, Cref);
  sp_mv(Cref, e, ne);
  if (fabs(sp_dot(ne, tq->normal) - 1.0) > 1e-9)
    return coning_errk(err, CONING_EINPUT, "initial.q",
                       "gravity gradient: the steady spin has the cone axis "
                       "on the orbit normal; the initial attitude puts it at "
                       "%.4g deg from it",
                       acos(fmax(fmin(sp_dot(ne, tq->normal), 1.0), -1.0)) *
                           180.0 / M_PI);
  const size_t n = G_REST + p->nrot + p->nz;
  if (n > s->dim)
    return coning_errf(err, CONING_EINTERNAL, "spinner gg chart: %zu > %zu", n,
                       s->dim);
  const double w3 = sp_dot(p->w0, e), wo = tq->orbit_rate;
  const double wref = fmax(fabs(w3), fabs(wo));
  double *x = s->x;
  memset(x, 0, n * sizeof *x);
  x[G_W3] = w3;
  s->n = n;
  const int kinds[G_REST] = {CONING_COORD_ATTITUDE, CONING_COORD_ATTITUDE,
                             CONING_COORD_NUTATION, CONING_COORD_NUTATION,
                             CONING_COORD_SPIN};
  const double scales[G_REST] = {1.0, 1.0, wref, wref, wref};
  for (size_t i = 0; i < G_REST; i++) {
    s->kind[i] = kinds[i], s->scale[i] = scales[i], s->weight[i] = 1.0;
    s->group[i] = i < 2 ? (int)i : (i < 4 ? (int)i - 2 : -1);
  }
  double *row = coning_steady_null(s, "axial momentum (the spin family)");
  row[G_W3] = 1.0;
  static const char *const rn[] = {"rotor 1's momentum", "rotor 2's momentum",
                                   "rotor 3's momentum", "rotor 4's momentum"};
  for (size_t i = 0; i < p->nrot; i++) {
    const coning_spinner_rotor *ro = &p->rotor[i];
    double Om, z[2];
    int rc = coning_spinner_rotor_rate(p, i, &Om, z, err);
    if (rc) return rc;
    const size_t k = G_REST + i;
    x[k] = Om;
    s->kind[k] = CONING_COORD_ROTOR, s->scale[k] = fmax(fabs(Om), wref);
    s->weight[k] = 1.0, s->group[k] = -1;
    if (ro->iz >= 0 && ro->motor.kind == CONING_SPINNER_MOTOR_SPEED) {
      x[G_REST + p->nrot + (size_t)ro->iz] = z[0];
      x[G_REST + p->nrot + (size_t)ro->iz + 1] = z[1];
    }
    if ((!ro->has_motor || ro->motor.kind == CONING_SPINNER_MOTOR_NONE) &&
        !(ro->friction > 0)) {
      row = coning_steady_null(s, rn[i]);
      row[k] = 1.0;
    }
  }
  for (size_t j = 0; j < p->nz; j++) {
    const size_t k = G_REST + p->nrot + j;
    s->kind[k] = CONING_COORD_CONTROL, s->scale[k] = fmax(fabs(x[k]), 1.0);
    s->weight[k] = 1.0, s->group[k] = -1;
  }
  /* the full state at t0 for the record (y) */
  gg_frames g;
  frames(p, 0.0, x, &g);
  state(p, 0.0, x, &g, s->y);
  s->t0 = 0.0;
  s->f = chart_f;
  s->jac = NULL;
  s->name = chart_name;
  s->nutation = NAN;
  snprintf(s->note, sizeof s->note,
           "orbiting frame, w_o = %.4g rad/s: axis tilt and non-spinning "
           "rates; s = %.4g, sigma = %.4g; body angle dropped",
           wo, w3 / wo, Ia / j11);
  return CONING_OK;
}
