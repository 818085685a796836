/* spinner.c -- the configurable spinner (docs/spinner.md): derive() checks
 * the records and computes the platform remainder and the state layout;
 * the right-hand side solves (2.1) (spinner_dyn.c); events are the
 * tables' breakpoints, the burn's ends and the yo-yo's phases.
 *
 * The platform remainder (docs/spinner.md 5.1): the deck gives the vehicle's
 * mass M and inertia J about O (its nominal mass centre) with every element
 * frozen in its nominal state; the platform is what is left,
 *   m_B = M - sum m_e,  r_B = -sum m_e r_e / m_B,
 *   I_B = J - sum_e [I_e + m_e (|r_e|^2 E - r_e r_e^T)]
 *         - m_B (|r_B|^2 E - r_B r_B^T),
 * refused if not positive semi-definite or against the triangle inequality
 * (the elements would carry more inertia than the vehicle has). */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_errno.h>
#include "coning/appendage.h"
#include "coning/deck.h"
#include "spinner_impl.h"
#include "spinner_table.h"
#include "spinner_steady.h"

typedef coning_spinner_params P;

/* The small angle the unwinding starts from: its generalised mass
 * m R^2 phi^2 vanishes at 0 (docs/spinner.md 5.8); the start state is solved
 * from |H| and T, so nothing is lost by starting here. */
#define YOYO_PHI0 1e-4

/* ---- small helpers ----------------------------------------------------------
 */
static double norm3(const double v[3])
{
  return sqrt(sp_dot(v, v));
}

/* A 3-vector field: n == 0 gives def, else exactly 3 components. */
static int vec3(const char *key, const double *v, size_t n, const double def[3],
                double out[3], coning_err *err)
{
  if (n == 0) {
    memcpy(out, def, 3 * sizeof *out);
    return CONING_OK;
  }
  if (n != 3)
    return coning_errk(err, CONING_EINPUT, key,
                       "expected 3 components, got %zu", n);
  memcpy(out, v, 3 * sizeof *out);
  return CONING_OK;
}

static int unit3(const char *key, const double *v, size_t n,
                 const double def[3], double out[3], coning_err *err)
{
  int rc = vec3(key, v, n, def, out, err);
  if (rc) return rc;
  const double m = norm3(out);
  if (!(m > 0) || !isfinite(m))
    return coning_errk(err, CONING_EINPUT, key,
                       "expected a non-zero direction");
  for (int c = 0; c < 3; c++)
    out[c] /= m;
  return CONING_OK;
}

/* x normal to the unit a: ref projected (refused if along a), or by
 * default the next axis after a's largest component (b3 -> b1, b1 -> b2,
 * b2 -> b3) projected. */
static int normal_to(const char *key, const double a[3], const double *ref,
                     size_t nref, double x[3], coning_err *err)
{
  double r[3];
  if (nref) {
    int rc = vec3(key, ref, nref, a, r, err);
    if (rc) return rc;
  } else {
    int k = 0;
    for (int c = 1; c < 3; c++)
      if (fabs(a[c]) > fabs(a[k])) k = c;
    r[0] = r[1] = r[2] = 0.0;
    r[(k + 1) % 3] = 1.0;
  }
  const double d = sp_dot(r, a);
  for (int c = 0; c < 3; c++)
    x[c] = r[c] - d * a[c];
  const double m = norm3(x);
  if (!(m > 1e-9 * fmax(norm3(r), 1e-300)))
    return coning_errk(err, CONING_EINPUT, key,
                       "expected a direction not along the axis");
  for (int c = 0; c < 3; c++)
    x[c] /= m;
  return CONING_OK;
}

/* Sorted eigenvalues of a symmetric 3 x 3 (ascending). */
static int eig3(const double J[9], double l[3])
{
  double A[9];
  memcpy(A, J, sizeof A);
  gsl_matrix_view Av = gsl_matrix_view_array(A, 3, 3);
  gsl_vector_view lv = gsl_vector_view_array(l, 3);
  gsl_eigen_symm_workspace *w = gsl_eigen_symm_alloc(3);
  if (!w) return GSL_ENOMEM;
  int st = gsl_eigen_symm(&Av.matrix, &lv.vector, w);
  gsl_eigen_symm_free(w);
  for (int i = 0; i < 3; i++)
    for (int j = i + 1; j < 3; j++)
      if (l[j] < l[i]) {
        const double t = l[i];
        l[i] = l[j], l[j] = t;
      }
  return st;
}

/* An inertia tensor: positive semi-definite (definite if strict) and the
 * triangle inequality of its principal moments, to rounding of the trace. */
static int check_inertia(const char *key, const char *what, const double J[9],
                         int strict, coning_err *err)
{
  double l[3];
  if (eig3(J, l))
    return coning_errk(err, CONING_ENUMERIC, key, "inertia eigenvalues failed");
  const double tol = 1e-12 * (fabs(J[0]) + fabs(J[4]) + fabs(J[8]));
  if (strict ? !(l[0] > tol) : !(l[0] >= -tol))
    return coning_errk(err, CONING_EINPUT, key,
                       "%s is not positive %sdefinite: principal inertias "
                       "%.6g, %.6g, %.6g kg m^2",
                       what, strict ? "" : "semi-", l[0], l[1], l[2]);
  if (l[0] + l[1] < l[2] - tol)
    return coning_errk(err, CONING_EINPUT, key,
                       "%s: principal inertias %.6g, %.6g, %.6g kg m^2 violate "
                       "the triangle inequality (the largest must not exceed "
                       "the sum of the other two)",
                       what, l[0], l[1], l[2]);
  return CONING_OK;
}

/* J += m (|r|^2 E - r r^T) (a point mass about O). */
static void add_point(double J[9], double m, const double r[3])
{
  const double r2 = sp_dot(r, r);
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      J[3 * i + j] += m * ((i == j) * r2 - r[i] * r[j]);
}

/* R I R^T into out. */
static void rotate_I(const double R[9], const double I[9], double out[9])
{
  double RI[9], Rt[9];
  sp_mm(R, I, RI);
  for (int a = 0; a < 3; a++)
    for (int b = 0; b < 3; b++)
      Rt[3 * a + b] = R[3 * b + a];
  sp_mm(RI, Rt, out);
}

const char *coning_spinner_carrier_name(const coning_spinner_params *p, int c)
{
  return c < 0 ? "platform" : p->rotor[c].name;
}

/* A carrier's nominal frame (rotor at its initial angle) and origin. */
static void carrier_nominal(const P *p, int c, double R[9], double o[3])
{
  if (c < 0) {
    static const double E[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    memcpy(R, E, sizeof E);
    o[0] = o[1] = o[2] = 0.0;
    return;
  }
  const coning_spinner_rotor *r = &p->rotor[c];
  double Rp[9];
  sp_rot(r->a, r->angle0, Rp);
  sp_mm(Rp, r->R0, R);
  memcpy(o, r->at, 3 * sizeof *o);
}

/* Mass, first moment and inertia about O of everything but the platform,
 * every element in its nominal state (damper coordinates 0, rotors at
 * their initial angles, appendages undeformed, yo-yo masses held). */
static void others(const P *p, double *m_out, double S[3], double I[9])
{
  double m = 0.0;
  S[0] = S[1] = S[2] = 0.0;
  memset(I, 0, 9 * sizeof *I);
  for (size_t i = 0; i < p->nrot; i++) {
    const coning_spinner_rotor *r = &p->rotor[i];
    double R[9], o[3], Ir[9];
    carrier_nominal(p, (int)i, R, o);
    rotate_I(R, r->J, Ir);
    for (int k = 0; k < 9; k++)
      I[k] += Ir[k];
    add_point(I, r->mass, r->at);
    m += r->mass;
    for (int c = 0; c < 3; c++)
      S[c] += r->mass * r->at[c];
  }
  for (size_t k = 0; k < p->ndamp; k++) {
    const coning_spinner_damper *d = &p->damper[k];
    double R[9], o[3], rho[3], pos[3];
    carrier_nominal(p, d->carrier, R, o);
    double mk = d->mass;
    memcpy(rho, d->p, sizeof rho);
    if (d->kind == CONING_SPINNER_PENDULUM || d->kind == CONING_SPINNER_BALL) {
      mk = d->m_eff;
      for (int c = 0; c < 3; c++)
        rho[c] += d->l_eff * d->e0[c];
    }
    sp_mv(R, rho, pos);
    for (int c = 0; c < 3; c++)
      pos[c] += o[c];
    add_point(I, mk, pos);
    m += mk;
    for (int c = 0; c < 3; c++)
      S[c] += mk * pos[c];
    if (d->kind == CONING_SPINNER_RING || d->kind == CONING_SPINNER_WHEEL) {
      double nb[3];
      sp_mv(R, d->n, nb);
      for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
          I[3 * i + j] +=
              d->Aw_eff * ((i == j) - nb[i] * nb[j]) + d->beta * nb[i] * nb[j];
    }
    if (d->kind == CONING_SPINNER_SLUG)
      for (int i = 0; i < 3; i++)
        I[4 * i] += d->beta;
  }
  for (size_t a = 0; a < p->napp; a++) {
    const coning_spinner_app *ap = &p->app[a];
    const coning_spinner_app_data *ad = ap->data;
    if (!ad) continue;
    double R[9], o[3], RA[9], Q[3], Sb[3], IQ[9];
    carrier_nominal(p, ap->carrier, R, o);
    sp_mm(R, ap->C_KA, RA);
    sp_mv(R, ap->at, Q);
    for (int c = 0; c < 3; c++)
      Q[c] += o[c];
    sp_mv(RA, ad->first_moment, Sb);
    rotate_I(RA, ad->inertia_Q, IQ);
    /* about O: I_Q + m (|Q|^2 E - Q Q^T) + 2 (Q.S) E - (Q S^T + S Q^T) */
    const double qs = sp_dot(Q, Sb);
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++)
        I[3 * i + j] +=
            IQ[3 * i + j] + 2.0 * qs * (i == j) - (Q[i] * Sb[j] + Sb[i] * Q[j]);
    add_point(I, ad->mass, Q);
    m += ad->mass;
    for (int c = 0; c < 3; c++)
      S[c] += ad->mass * Q[c] + Sb[c];
  }
  if (p->has_yoyo) {
    const coning_spinner_yoyo *y = &p->yoyo;
    double R[9], o[3];
    carrier_nominal(p, y->carrier, R, o);
    for (int sg = -1; sg <= 1; sg += 2) {
      double rho[3], pos[3];
      for (int c = 0; c < 3; c++)
        rho[c] = y->at[c] +
                 sg * y->radius *
                     (cos(y->anchor) * y->x[c] + sin(y->anchor) * y->yv[c]);
      sp_mv(R, rho, pos);
      for (int c = 0; c < 3; c++)
        pos[c] += o[c];
      add_point(I, 0.5 * y->mass, pos);
      for (int c = 0; c < 3; c++)
        S[c] += 0.5 * y->mass * pos[c];
    }
    m += y->mass;
  }
  *m_out = m;
}

void coning_spinner_frozen_inertia(const coning_spinner_params *p, double J[9])
{
  double m, S[3], I[9];
  others(p, &m, S, I);
  for (int k = 0; k < 9; k++)
    J[k] = I[k] + p->IB[k];
  add_point(J, p->mB, p->rB);
  /* about the mass centre (O is it, by construction: S + m_B r_B = 0) */
  const double M = m + p->mB;
  if (M > 0) {
    double c[3];
    for (int k = 0; k < 3; k++)
      c[k] = (S[k] + p->mB * p->rB[k]) / M;
    add_point(J, -M, c);
  }
}

/* ---- derive -----------------------------------------------------------------
 */

/* The carrier named `on` ("" or "platform": -1), else an error naming key
 * with the nearest rotor name. */
static int find_carrier(const P *p, const char *on, const char *key, int *c,
                        coning_err *err)
{
  if (!on[0] || !strcmp(on, "platform")) {
    *c = -1;
    return CONING_OK;
  }
  const char *names[CONING_SPINNER_MAX_ROTORS + 2];
  size_t n = 0;
  for (size_t i = 0; i < p->nrot; i++) {
    if (!strcmp(p->rotor[i].name, on)) {
      *c = (int)i;
      return CONING_OK;
    }
    names[n++] = p->rotor[i].name;
  }
  names[n++] = "platform";
  names[n] = NULL;
  char list[256] = "";
  for (size_t i = 0; i < n; i++)
    snprintf(list + strlen(list), sizeof list - strlen(list), "%s%s",
             i ? ", " : "", names[i]);
  const char *near = coning_nearest(on, names);
  return coning_errk(err, CONING_EINPUT, key,
                     "no rotor named \"%s\" (expected one of %s%s%s%s)", on,
                     list, near ? "; did you mean \"" : "", near ? near : "",
                     near ? "\"?" : "");
}

static int ascending(const char *key, const double *t, size_t n,
                     coning_err *err)
{
  for (size_t i = 1; i < n; i++)
    if (!(t[i] > t[i - 1]))
      return coning_errk(err, CONING_EINPUT, key,
                         "expected strictly ascending times (t[%zu] = %g s, "
                         "t[%zu] = %g s)",
                         i - 1, t[i - 1], i, t[i]);
  return CONING_OK;
}

static int derive_rotors(P *p, size_t *nz, coning_err *err)
{
  char key[96];
  for (size_t i = 0; i < p->nrot; i++) {
    coning_spinner_rotor *r = &p->rotor[i];
    int rc;
    if (!r->name[0]) snprintf(r->name, sizeof r->name, "rotor%zu", i + 1);
    snprintf(key, sizeof key, "parameters.rotors[%zu].name", i);
    if (!strcmp(r->name, "platform"))
      return coning_errk(err, CONING_EINPUT, key,
                         "\"platform\" names the platform; give the rotor "
                         "another name");
    for (size_t j = 0; j < i; j++)
      if (!strcmp(p->rotor[j].name, r->name))
        return coning_errk(err, CONING_EINPUT, key,
                           "two rotors named \"%s\" (rotors[%zu] and [%zu])",
                           r->name, j, i);
    const double z3[3] = {0, 0, 1}, zero[3] = {0, 0, 0};
    snprintf(key, sizeof key, "parameters.rotors[%zu].axis", i);
    if (!r->naxis)
      return coning_errk(err, CONING_EINPUT, key,
                         "missing: the bearing axis (3 components)");
    if ((rc = unit3(key, r->axis, r->naxis, z3, r->a, err))) return rc;
    snprintf(key, sizeof key, "parameters.rotors[%zu].at", i);
    double at[3];
    if ((rc = vec3(key, r->at, r->nat, zero, at, err))) return rc;
    memcpy(r->at, at, sizeof at), r->nat = 3;
    snprintf(key, sizeof key, "parameters.rotors[%zu].ref", i);
    double x[3], yv[3];
    if ((rc = normal_to(key, r->a, r->ref, r->nref, x, err))) return rc;
    sp_cross(r->a, x, yv);
    for (int c = 0; c < 3; c++) /* columns x, y, a */
      r->R0[3 * c] = x[c], r->R0[3 * c + 1] = yv[c], r->R0[3 * c + 2] = r->a[c];
    snprintf(key, sizeof key, "parameters.rotors[%zu].products", i);
    if (r->nJ_xy && r->nJ_xy != 3)
      return coning_errk(err, CONING_EINPUT, key,
                         "expected Jxy, Jxz, Jyz (3 values), got %zu",
                         r->nJ_xy);
    const double pxy = r->nJ_xy ? r->J_xy[0] : 0,
                 pxz = r->nJ_xy ? r->J_xy[1] : 0,
                 pyz = r->nJ_xy ? r->J_xy[2] : 0;
    const double A = isnan(r->A) ? 0.5 * r->C : r->A; /* thin disc */
    const double J[9] = {A, pxy, pxz, pxy, A, pyz, pxz, pyz, r->C};
    memcpy(r->J, J, sizeof J);
    snprintf(key, sizeof key, "parameters.rotors[%zu].C", i);
    if ((rc = check_inertia(key, "the rotor inertia", r->J, 0, err))) return rc;
    r->iz = -1;
    if (!r->has_motor) continue;
    coning_spinner_motor *m = &r->motor;
    switch (m->kind) {
    case CONING_SPINNER_MOTOR_TABLE:
      snprintf(key, sizeof key, "parameters.rotors[%zu].motor.torque", i);
      if (m->ntab_t == 0 || m->ntab_t != m->ntab_g)
        return coning_errk(err, CONING_EINPUT, key,
                           "expected one torque per time (%zu times, %zu "
                           "torques; at least one)",
                           m->ntab_t, m->ntab_g);
      snprintf(key, sizeof key, "parameters.rotors[%zu].motor.t", i);
      if ((rc = ascending(key, m->tab_t, m->ntab_t, err))) return rc;
      break;
    case CONING_SPINNER_MOTOR_SPEED:
      m->cmd_d = isfinite(m->cmd) ? m->cmd : r->spin0;
      r->iz = (int)*nz, *nz += 2; /* integral, lag */
      break;
    case CONING_SPINNER_MOTOR_DESPIN:
      if (m->control == 0) {
        snprintf(key, sizeof key, "parameters.rotors[%zu].motor.K_c", i);
        if (!(m->K_c > 0))
          return coning_errk(err, CONING_EINPUT, key,
                             "the third-order law needs a positive gain in N "
                             "m/rad (seed 002 Table 1: 1.5 ft lbf/rad)");
        const double wp2 = m->omega_p * m->omega_p;
        m->b_ctl[0] = m->K_c * wp2;
        m->b_ctl[1] = 2.0 * m->K_c * m->delta_z * wp2 / m->omega_z;
        m->b_ctl[2] = m->K_c * wp2 / (m->omega_z * m->omega_z);
        r->iz = (int)*nz, *nz += 3;
      } else {
        snprintf(key, sizeof key, "parameters.rotors[%zu].motor.K_T", i);
        if (!(m->K_T > 0))
          return coning_errk(err, CONING_EINPUT, key,
                             "the proportional law needs a positive gain in "
                             "N m/rad");
      }
      break;
    default:
      break;
    }
  }
  return CONING_OK;
}

static int derive_dampers(P *p, size_t *nd1, size_t *nring, size_t *nslug,
                          coning_err *err)
{
  char key[96];
  const double zero[3] = {0, 0, 0}, z3[3] = {0, 0, 1};
  for (size_t k = 0; k < p->ndamp; k++) {
    coning_spinner_damper *d = &p->damper[k];
    int rc;
    snprintf(key, sizeof key, "parameters.dampers[%zu].on", k);
    if ((rc = find_carrier(p, d->on, key, &d->carrier, err))) return rc;
    const char *pk = d->kind == CONING_SPINNER_PENDULUM ? "hinge"
                     : d->kind == CONING_SPINNER_BALL   ? "center"
                                                        : "at";
    snprintf(key, sizeof key, "parameters.dampers[%zu].%s", k, pk);
    if ((rc = vec3(key, d->at, d->nat, zero, d->p, err))) return rc;
    d->m_eff = d->mass, d->l_eff = d->length, d->c_eff = d->c;
    d->kappa = 0.0, d->Aw_eff = d->Aw;
    d->iq = -1;
    if (d->kind != CONING_SPINNER_SLUG) {
      snprintf(key, sizeof key, "parameters.dampers[%zu].axis", k);
      if (!d->naxis)
        return coning_errk(
            err, CONING_EINPUT, key, "missing: the %s (3 components)",
            d->kind == CONING_SPINNER_PENDULUM ? "hinge axis"
            : d->kind == CONING_SPINNER_BALL   ? "normal of the tube's plane"
                                               : "axis");
      if ((rc = unit3(key, d->axis, d->naxis, z3, d->n, err))) return rc;
    }
    switch (d->kind) {
    case CONING_SPINNER_RING:
    case CONING_SPINNER_WHEEL:
      if (isnan(d->Aw)) d->Aw_eff = 0.5 * d->beta; /* thin ring */
      d->iu = (int)(*nring)++;
      break;
    case CONING_SPINNER_SPRING:
      d->iq = d->iu = (int)(*nd1)++;
      break;
    case CONING_SPINNER_PENDULUM:
    case CONING_SPINNER_BALL:
      snprintf(key, sizeof key, "parameters.dampers[%zu].%s", k,
               d->kind == CONING_SPINNER_PENDULUM ? "arm" : "ref");
      if (d->kind == CONING_SPINNER_PENDULUM && !d->nref)
        return coning_errk(err, CONING_EINPUT, key,
                           "missing: the arm direction at theta = 0 (3 "
                           "components, normal to the hinge axis)");
      if ((rc = normal_to(key, d->n, d->ref, d->nref, d->e0, err))) return rc;
      sp_cross(d->n, d->e0, d->e1);
      if (d->kind == CONING_SPINNER_PENDULUM && d->rod) {
        /* a uniform rod about its hinge: the point mass with its first
         * and second moments (docs/spinner.md 5.4) */
        d->m_eff = 0.75 * d->mass;
        d->l_eff = 2.0 * d->length / 3.0;
      }
      if (d->kind == CONING_SPINNER_BALL) {
        d->c_eff = d->c * d->length * d->length; /* c_b R_t^2 */
        d->kappa = d->rolling ? 0.4 : 0.0;       /* solid sphere 2/5 */
        snprintf(key, sizeof key, "parameters.dampers[%zu].k_stop", k);
        if (isfinite(d->theta_max) && !(d->k_stop > 0))
          return coning_errk(err, CONING_EINPUT, key,
                             "a partial tube (theta_max) needs a positive "
                             "end-stop stiffness in N m/rad");
      }
      d->iq = d->iu = (int)(*nd1)++;
      break;
    case CONING_SPINNER_SLUG:
      snprintf(key, sizeof key, "parameters.dampers[%zu].rate", k);
      if (d->nw0 && d->nw0 != 3)
        return coning_errk(err, CONING_EINPUT, key,
                           "expected 3 components, got %zu", d->nw0);
      d->iu = (int)(*nslug)++;
      break;
    }
  }
  return CONING_OK;
}

static int derive_apps(P *p, const coning_derive_ctx *ctx, size_t *nmodes,
                       coning_err *err)
{
  char key[96];
  const double zero[3] = {0, 0, 0};
  for (size_t a = 0; a < p->napp; a++) {
    coning_spinner_app *ap = &p->app[a];
    int rc;
    snprintf(key, sizeof key, "parameters.appendages[%zu].on", a);
    if ((rc = find_carrier(p, ap->on, key, &ap->carrier, err))) return rc;
    snprintf(key, sizeof key, "parameters.appendages[%zu].at", a);
    double at[3];
    if ((rc = vec3(key, ap->at, ap->nat, zero, at, err))) return rc;
    memcpy(ap->at, at, sizeof at), ap->nat = 3;
    snprintf(key, sizeof key, "parameters.appendages[%zu].frame", a);
    static const double E[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    if (ap->nframe == 0) {
      memcpy(ap->C_KA, E, sizeof E);
    } else if (ap->nframe != 9) {
      return coning_errk(err, CONING_EINPUT, key,
                         "expected 9 values (a rotation, row-major), got %zu",
                         ap->nframe);
    } else {
      memcpy(ap->C_KA, ap->frame, sizeof ap->C_KA);
      double RtR[9], Rt[9];
      for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
          Rt[3 * i + j] = ap->C_KA[3 * j + i];
      sp_mm(Rt, ap->C_KA, RtR);
      double dev = 0.0;
      for (int k = 0; k < 9; k++)
        dev = fmax(dev, fabs(RtR[k] - E[k]));
      const double *R = ap->C_KA;
      const double det = R[0] * (R[4] * R[8] - R[5] * R[7]) -
                         R[1] * (R[3] * R[8] - R[5] * R[6]) +
                         R[2] * (R[3] * R[7] - R[4] * R[6]);
      if (dev > 1e-9 || det < 0)
        return coning_errk(err, CONING_EINPUT, key,
                           "expected a proper rotation (orthonormal, det +1): "
                           "|R^T R - E| = %.3g, det %.6g",
                           dev, det);
    }
    snprintf(key, sizeof key, "parameters.appendages[%zu].file", a);
    if (ctx && ctx->store) { /* load; a copy re-derived keeps its data */
      if (!ap->file[0])
        return coning_errk(err, CONING_EINPUT, key,
                           "missing: a modal-data file (form 1 or 3) or "
                           "builtin:baseline");
      coning_appendage *app = NULL;
      if (coning_appendage_load(&app, ap->file, NULL, ctx->units, err)) {
        coning_err_prefix(err, "%s: ", key);
        coning_err_set_key(err, key);
        return err->code;
      }
      coning_spinner_app_data *ad =
          coning_spinner_app_build(app, CONING_SPINNER_MAX_MODES, key, err);
      coning_appendage_free(app);
      if (!ad) return err->code;
      if (coning_store_add(ctx->store, ad, coning_spinner_app_data_free, err))
        return err->code;
      ap->data = ad;
    } else if (!ap->data) {
      return coning_errk(err, CONING_EINTERNAL, key,
                         "appendage data are loaded by derive() with a "
                         "context holding a store");
    }
    const coning_spinner_app_data *ad = ap->data;
    if (ap->carrier >= 0 && !ad->chain)
      return coning_errk(
          err, CONING_EINPUT, key,
          "%s is not a chain (sub-bodies on one ray from Q, in order): its "
          "centrifugal stiffening cannot be formed, and on a spinning rotor "
          "the linear displacement field alone softens it falsely "
          "(docs/spinner.md 5.7); put it on the platform or give a chain",
          ad->source);
    ap->nmodes = ad->nmodes;
    snprintf(key, sizeof key, "parameters.appendages[%zu].eta0", a);
    if (ap->neta0 > ap->nmodes)
      return coning_errk(err, CONING_EINPUT, key, "%zu values for %zu modes",
                         ap->neta0, ap->nmodes);
    snprintf(key, sizeof key, "parameters.appendages[%zu].deta0", a);
    if (ap->ndeta0 > ap->nmodes)
      return coning_errk(err, CONING_EINPUT, key, "%zu values for %zu modes",
                         ap->ndeta0, ap->nmodes);
    ap->iq = ap->iu = (int)*nmodes;
    *nmodes += ap->nmodes;
  }
  return CONING_OK;
}

static int derive_torques(P *p, coning_err *err)
{
  char key[96];
  p->has_gg = 0;
  for (size_t k = 0; k < p->ntorque; k++) {
    coning_spinner_torque *t = &p->torque[k];
    int rc;
    if (t->kind == CONING_SPINNER_TORQUE_CONSTANT) {
      snprintf(key, sizeof key, "parameters.torques[%zu].value", k);
      if (t->nvalue != 3)
        return coning_errk(err, CONING_EINPUT, key,
                           "expected 3 components, got %zu", t->nvalue);
    } else if (t->kind == CONING_SPINNER_TORQUE_TABLE) {
      snprintf(key, sizeof key, "parameters.torques[%zu].t", k);
      if (t->nt == 0 || t->nx != t->nt || t->ny != t->nt || t->nz != t->nt)
        return coning_errk(err, CONING_EINPUT, key,
                           "expected x, y, z with one value per time (%zu "
                           "times; %zu, %zu, %zu values)",
                           t->nt, t->nx, t->ny, t->nz);
      if ((rc = ascending(key, t->t, t->nt, err))) return rc;
    } else {
      if (p->has_gg) {
        snprintf(key, sizeof key, "parameters.torques[%zu].type", k);
        return coning_errk(err, CONING_EINPUT, key,
                           "one gravity_gradient record at most");
      }
      p->has_gg = 1;
      const double nz[3] = {0, 0, 1}, rx[3] = {1, 0, 0};
      snprintf(key, sizeof key, "parameters.torques[%zu].normal", k);
      double n[3], r[3];
      if ((rc = unit3(key, t->normal, t->nnormal, nz, n, err))) return rc;
      snprintf(key, sizeof key, "parameters.torques[%zu].radial", k);
      if ((rc = unit3(key, t->radial, t->nradial, rx, r, err))) return rc;
      if (fabs(sp_dot(n, r)) > 1e-9)
        return coning_errk(err, CONING_EINPUT, key,
                           "expected a direction normal to the orbit normal "
                           "(cosine %.3g)",
                           sp_dot(n, r));
      memcpy(t->normal, n, sizeof n), t->nnormal = 3;
      memcpy(t->radial, r, sizeof r), t->nradial = 3;
    }
  }
  return CONING_OK;
}

static int derive_yoyo(P *p, coning_err *err)
{
  coning_spinner_yoyo *y = &p->yoyo;
  int rc;
  if ((rc = find_carrier(p, y->on, "parameters.yoyo.on", &y->carrier, err)))
    return rc;
  const double zero[3] = {0, 0, 0};
  double at[3];
  if ((rc = vec3("parameters.yoyo.center", y->at, y->nat, zero, at, err)))
    return rc;
  memcpy(y->at, at, sizeof at), y->nat = 3;
  if ((rc = unit3("parameters.yoyo.axis", y->axis, y->naxis, p->e, y->n, err)))
    return rc;
  if ((rc = normal_to("parameters.yoyo.ref", y->n, y->ref, y->nref, y->x, err)))
    return rc;
  sp_cross(y->n, y->x, y->yv);
  /* "cords longer than physical": a cord wound more than max_wrap (one
   * turn by default) cannot be wound on the cylinder beside the other */
  y->phi_L = y->length / y->radius;
  if (y->phi_L > y->max_wrap)
    return coning_errk(
        err, CONING_EINPUT, "parameters.yoyo.length",
        "a %.6g m cord on the %.6g m radius wraps %.6g rad (%.3g turns), "
        "more than max_wrap = %.6g rad: it cannot be wound on the body "
        "(each of the two cords one turn at most); shorten it, enlarge the "
        "radius or raise max_wrap",
        y->length, y->radius, y->phi_L, y->phi_L / (2 * M_PI), y->max_wrap);
  return CONING_OK;
}

/* The yo-yo closed forms (references.md R3) for the nominal vehicle spun at
 * its initial axial rate: the complete-despin cords and the final spins. */
static void yoyo_closed(P *p, const double Jf[9])
{
  coning_spinner_yoyo *y = &p->yoyo;
  double R[9], o[3], nb[3], Jn[3];
  carrier_nominal(p, y->carrier, R, o);
  sp_mv(R, y->n, nb);
  sp_mv(Jf, nb, Jn);
  const double Jax = sp_dot(nb, Jn); /* J = I + m R^2: masses held */
  const double m = y->mass, Rr = y->radius, l = y->length;
  const double I = Jax - m * Rr * Rr, c = Jax / (m * Rr * Rr);
  const double w0 = sp_dot(p->w0, nb), ph2 = (l / Rr) * (l / Rr);
  y->l_tangential = sqrt(Jax / m);
  y->l_radial = y->l_tangential - Rr;
  y->w_final_tangential = w0 * (c - ph2) / (c + ph2);
  const double rho = Rr + l;
  y->w_final_radial =
      w0 * (I * Jax - m * rho * sqrt(I * Jax * (rho * rho - Rr * Rr))) /
      (I * (I + m * rho * rho));
  p->l_tan_d = y->l_tangential, p->l_rad_d = y->l_radial;
  p->wf_tan_d = y->w_final_tangential, p->wf_rad_d = y->w_final_radial;
}

static int derive_burn(P *p, const double S_oth[3], double m_oth,
                       const double I_oth[9], coning_err *err)
{
  coning_spinner_burn *b = &p->burn;
  int rc;
  if (!(b->t_end > b->t_start))
    return coning_errk(err, CONING_EINPUT, "parameters.burn.t_end",
                       "expected t_end > t_start (%g s), got %g s", b->t_start,
                       b->t_end);
  if (b->nJ_end != 6)
    return coning_errk(err, CONING_EINPUT, "parameters.burn.J_end",
                       "expected J11 J22 J33 J12 J13 J23 (6 values), got %zu",
                       b->nJ_end);
  const double z3[3] = {0, 0, 1};
  if ((rc = unit3("parameters.burn.axis", b->axis, b->naxis, z3, b->a, err)))
    return rc;
  if (b->nnozzle && b->nnozzle != 3)
    return coning_errk(err, CONING_EINPUT, "parameters.burn.nozzle",
                       "expected 3 components, got %zu", b->nnozzle);
  b->mB_end = b->mass_end - m_oth;
  if (!(b->mB_end > 0))
    return coning_errk(err, CONING_EINPUT, "parameters.burn.mass_end",
                       "the vehicle's %.6g kg at the end leave the platform "
                       "no mass beside the %.6g kg of the other elements",
                       b->mass_end, m_oth);
  (void)S_oth; /* the platform's mass centre stays at r_B */
  const double *j = b->J_end;
  const double Je[9] = {j[0], j[3], j[4], j[3], j[1], j[5], j[4], j[5], j[2]};
  for (int k = 0; k < 9; k++)
    b->IB_end[k] = Je[k] - I_oth[k];
  add_point(b->IB_end, -b->mB_end, p->rB);
  return check_inertia("parameters.burn.J_end",
                       "the platform remainder at the end of the burn",
                       b->IB_end, 0, err);
}

static int init(const void *vp, double y0[], coning_err *err);

static int derive(void *vp, const coning_derive_ctx *ctx, coning_err *err)
{
  P *p = vp;
  int rc;
  const double *j = p->J_in;
  const double J[9] = {j[0], j[3], j[4], j[3], j[1], j[5], j[4], j[5], j[2]};
  memcpy(p->J, J, sizeof J);
  if ((rc = check_inertia("parameters.J11", "the vehicle inertia J", p->J, 1,
                          err)))
    return rc;
  size_t nz = 0, nd1 = 0, nring = 0, nslug = 0, nmodes = 0;
  if ((rc = derive_rotors(p, &nz, err))) return rc;
  /* the cone axis: given, else the first rotor's axis, else b3 */
  const double z3[3] = {0, 0, 1};
  if ((rc = unit3("parameters.cone_axis", p->e_in, p->ne,
                  p->nrot ? p->rotor[0].a : z3, p->e, err)))
    return rc;
  if ((rc = normal_to("parameters.cone_axis", p->e, NULL, 0, p->eperp, err)))
    return rc;
  if ((rc = derive_dampers(p, &nd1, &nring, &nslug, err))) return rc;
  if ((rc = derive_apps(p, ctx, &nmodes, err))) return rc;
  if ((rc = derive_torques(p, err))) return rc;
  if (p->has_yoyo && (rc = derive_yoyo(p, err))) return rc;

  /* state layout (see coning/spinner.h) */
  p->nmodes = nmodes, p->nslug = nslug, p->nz = nz;
  p->u_rot = 3;
  p->u_s = 3 + p->nrot;
  p->u_eta = p->u_s + nd1;
  p->u_yo = p->u_eta + nmodes;
  p->u_f = p->u_yo + (p->has_yoyo ? 1 : 0);
  p->nM = p->u_f + nring;
  p->u_slug = p->nM;
  p->nu = p->nM + 3 * nslug;
  p->ncoord = p->nrot + nd1 + nmodes + (p->has_yoyo ? 1 : 0);
  if (p->nM > CONING_SPINNER_MAX_NM)
    return coning_errk(err, CONING_EINPUT, "parameters",
                       "%zu generalised speeds in the mass matrix; the "
                       "spinner takes at most %d (fewer appendage modes)",
                       p->nM, CONING_SPINNER_MAX_NM);
  for (size_t k = 0; k < p->ndamp; k++) { /* local to global speed index */
    coning_spinner_damper *d = &p->damper[k];
    if (d->kind == CONING_SPINNER_RING || d->kind == CONING_SPINNER_WHEEL)
      d->iu += (int)p->u_f;
    else if (d->kind == CONING_SPINNER_SLUG)
      d->iu = (int)p->u_slug + 3 * d->iu;
    else
      d->iu += (int)p->u_s, d->iq = d->iu - 3;
  }
  for (size_t a = 0; a < p->napp; a++) {
    p->app[a].iu += (int)p->u_eta;
    p->app[a].iq = p->app[a].iu - 3;
  }
  p->i_coord = 4;
  p->i_u = p->i_coord + p->ncoord;
  p->i_z = p->i_u + p->nu;
  p->i_work = p->i_z + nz;
  p->i_phase = p->i_work + 3;
  p->dim = p->i_phase + (p->has_yoyo ? 1 : 0);
  p->nM_d = (double)p->nM, p->dim_d = (double)p->dim;

  /* the platform remainder (5.1) */
  double m_oth, S[3], I_oth[9];
  others(p, &m_oth, S, I_oth);
  if (m_oth > 0 && isnan(p->M))
    return coning_errk(err, CONING_EINPUT, "parameters.mass",
                       "missing: the vehicle mass in kg (rotors, dampers, "
                       "appendages or yo-yo masses have %.6g kg)",
                       m_oth);
  const double M = isnan(p->M) ? 0.0 : p->M;
  p->mB = M - m_oth;
  if (M > 0 && !(p->mB > 0))
    return coning_errk(err, CONING_EINPUT, "parameters.mass",
                       "the vehicle's %.6g kg leave the platform no mass "
                       "beside the %.6g kg of the other elements",
                       M, m_oth);
  for (int c = 0; c < 3; c++)
    p->rB[c] = p->mB > 0 ? -S[c] / p->mB : 0.0;
  for (int k = 0; k < 9; k++)
    p->IB[k] = p->J[k] - I_oth[k];
  add_point(p->IB, -p->mB, p->rB);
  if ((rc = check_inertia("parameters.J11",
                          "the platform remainder I_B = J - (rotors, "
                          "dampers, appendages, yo-yo) about its mass centre",
                          p->IB, 0, err)))
    return rc;
  double l[3];
  eig3(p->IB, l);
  p->IB_min = l[0];
  p->Mtot = M;
  if (p->has_burn && (rc = derive_burn(p, S, m_oth, I_oth, err))) return rc;

  /* initial conditions */
  if (p->nw0 != 3)
    return coning_errk(err, CONING_EINPUT, "initial.w",
                       "expected the 3 initial platform rates (rad/s)");
  if (p->nq0 == 0) {
    p->qn[0] = 1, p->qn[1] = p->qn[2] = p->qn[3] = 0;
  } else {
    if (p->nq0 != 4)
      return coning_errk(err, CONING_EINPUT, "initial.q",
                         "expected 4 components");
    const double n = sqrt(p->q0[0] * p->q0[0] + p->q0[1] * p->q0[1] +
                          p->q0[2] * p->q0[2] + p->q0[3] * p->q0[3]);
    if (!(n > 0))
      return coning_errk(err, CONING_EINPUT, "initial.q", "zero quaternion");
    for (int k = 0; k < 4; k++)
      p->qn[k] = p->q0[k] / n;
  }
  double Cq[9];
  coning_spinner_qmat(p->qn, Cq);
  sp_mv(Cq, p->nrot ? p->rotor[0].a : p->e, p->aN);
  if (p->has_yoyo) {
    double Jf[9];
    coning_spinner_frozen_inertia(p, Jf);
    yoyo_closed(p, Jf);
  }

  /* the initial state's mass matrix must factor; |H| and E */
  coning_spinner_ws *w = coning_spinner_ws_alloc(p, err);
  if (!w) return err->code;
  double *y = w->y2;
  init(p, y, err);
  coning_spinner_inv inv;
  rc = coning_spinner_invariants(p, w, 0.0, y, &inv);
  if (!rc) rc = coning_spinner_solve(w);
  coning_spinner_ws_free(w);
  if (rc)
    return coning_errk(err, CONING_EINPUT, "parameters",
                       "the mass matrix of the initial state is not positive "
                       "definite: an element without inertia in its own "
                       "coordinate (a zero mass or arm)");
  p->H0 = norm3(inv.H);
  p->E0 = inv.T + inv.V + inv.Vgg;
  return CONING_OK;
}

/* ---- workspace ----------------------------------------------------------------
 */
coning_spinner_ws *coning_spinner_ws_alloc(const coning_spinner_params *p,
                                           coning_err *err)
{
  coning_spinner_ws *w = calloc(1, sizeof *w);
  const size_t n = p->nM ? p->nM : 1;
  double *buf = calloc(2 * n * n + 6 * n + 8 + 2 * p->dim, sizeof *buf);
  if (!w || !buf) {
    free(w), free(buf);
    coning_errf(err, CONING_ENOMEM, "spinner: out of memory");
    return NULL;
  }
  w->nM = p->nM;
  w->M = buf, w->L = w->M + n * n, w->f = w->L + n * n, w->P = w->f + n;
  w->ud = w->P + 3 * n, w->tmp = w->ud + n, w->y2 = w->tmp + n + 8;
  w->f2 = w->y2 + p->dim;
  w->t_yoyo = INFINITY;
  return w;
}

void coning_spinner_ws_free(coning_spinner_ws *w)
{
  if (!w) return;
  free(w->M);
  free(w);
}

static void *ws_alloc(const void *p, coning_err *err)
{
  return coning_spinner_ws_alloc(p, err);
}
static void ws_free(void *w)
{
  coning_spinner_ws_free(w);
}
static void reset(const void *p, void *vw, double t0)
{
  coning_spinner_ws *w = vw;
  (void)p, (void)t0;
  w->t_yoyo = INFINITY;
  w->yoyo_iter = 0;
}

static size_t dim(const void *vp)
{
  return ((const P *)vp)->dim;
}

/* ---- initial state -----------------------------------------------------------
 */
static int init(const void *vp, double y[], coning_err *err)
{
  const P *p = vp;
  (void)err;
  memset(y, 0, p->dim * sizeof *y);
  memcpy(y, p->qn, 4 * sizeof *y);
  double *x = y + p->i_coord, *u = y + p->i_u;
  memcpy(u, p->w0, 3 * sizeof *u);
  for (size_t i = 0; i < p->nrot; i++) {
    x[i] = p->rotor[i].angle0;
    u[p->u_rot + i] = p->rotor[i].spin0;
  }
  for (size_t k = 0; k < p->ndamp; k++) {
    const coning_spinner_damper *d = &p->damper[k];
    if (d->iq >= 0) x[d->iq] = d->q0;
    if (d->kind != CONING_SPINNER_SLUG) {
      u[d->iu] = d->rate0;
      continue;
    }
    /* the slug spins with its carrier, plus the given relative rate */
    for (int c = 0; c < 3; c++) {
      double wk = p->w0[c];
      if (d->carrier >= 0)
        wk += p->rotor[d->carrier].spin0 * p->rotor[d->carrier].a[c];
      u[d->iu + c] = wk + (d->nw0 ? d->w0[c] : 0.0);
    }
  }
  for (size_t a = 0; a < p->napp; a++) {
    const coning_spinner_app *ap = &p->app[a];
    for (size_t k = 0; k < ap->neta0; k++)
      x[ap->iq + (int)k] = ap->eta0[k];
    for (size_t k = 0; k < ap->ndeta0; k++)
      u[ap->iu + (int)k] = ap->deta0[k];
  }
  if (p->has_yoyo) y[p->i_phase] = CONING_SPINNER_YOYO_HELD;
  return CONING_OK;
}

/* ---- right-hand side ----------------------------------------------------------
 */
static int rhs(double t, const double y[], double f[], const void *vp, void *vw)
{
  const P *p = vp;
  coning_spinner_ws *w = vw;
  const double *u = y + p->i_u;
  int rc = coning_spinner_assemble(p, w, t, y, NULL, f + p->i_u + p->u_slug);
  if (rc) return rc;
  if ((rc = coning_spinner_solve(w))) return rc;
  /* q' = q (x) (0, w) / 2 (not renormalised: |q| - 1 is an error gauge) */
  const double *q = y;
  f[0] = 0.5 * (-q[1] * u[0] - q[2] * u[1] - q[3] * u[2]);
  f[1] = 0.5 * (q[0] * u[0] + q[2] * u[2] - q[3] * u[1]);
  f[2] = 0.5 * (q[0] * u[1] + q[3] * u[0] - q[1] * u[2]);
  f[3] = 0.5 * (q[0] * u[2] + q[1] * u[1] - q[2] * u[0]);
  for (size_t k = 0; k < p->ncoord; k++) /* coordinate k <-> speed 3 + k */
    f[p->i_coord + k] = u[3 + k];
  memcpy(f + p->i_u, w->ud, p->nM * sizeof *f);
  /* controller states */
  for (size_t i = 0; i < p->nrot; i++) {
    const coning_spinner_rotor *r = &p->rotor[i];
    if (r->iz < 0) continue;
    const coning_spinner_motor *m = &r->motor;
    const double *z = y + p->i_z + r->iz;
    double *dz = f + p->i_z + r->iz;
    if (m->kind == CONING_SPINNER_MOTOR_SPEED) {
      const double e = m->cmd_d - u[p->u_rot + i];
      dz[0] = e;
      dz[1] = m->tau_lag > 0 ? (-z[1] + m->k_lag * e) / m->tau_lag : 0.0;
    } else { /* despin, third order */
      const double eps = coning_spinner_twist(p, r->a, y) - m->theta_c;
      dz[0] = z[1];
      dz[1] = z[2];
      dz[2] = -m->omega_p * m->omega_p * z[1] -
              2.0 * m->delta_p * m->omega_p * z[2] + eps;
    }
  }
  f[p->i_work] = w->tmp[0];
  f[p->i_work + 1] = w->tmp[1];
  f[p->i_work + 2] = w->tmp[2];
  if (p->has_yoyo) f[p->i_phase] = 0.0;
  for (size_t i = 0; i < p->dim; i++)
    if (!isfinite(f[i])) return GSL_EBADFUNC;
  return GSL_SUCCESS;
}

/* ---- events: tables, the burn, the yo-yo (docs/spinner.md 8) ------------------
 */
static double after(double te, double t, double tie, double best)
{
  return te > t + tie && te < best ? te : best;
}

static double next_event(const void *vp, const void *vw, double t)
{
  const P *p = vp;
  const coning_spinner_ws *w = vw;
  const double tie = 1e-12 * fmax(1.0, fabs(t));
  double te = INFINITY;
  for (size_t i = 0; i < p->nrot; i++) {
    const coning_spinner_motor *m = &p->rotor[i].motor;
    if (!p->rotor[i].has_motor || m->kind != CONING_SPINNER_MOTOR_TABLE)
      continue;
    for (size_t k = 0; k < m->ntab_t; k++)
      te = after(m->tab_t[k], t, tie, te);
  }
  for (size_t k = 0; k < p->ntorque; k++)
    if (p->torque[k].kind == CONING_SPINNER_TORQUE_TABLE)
      for (size_t j = 0; j < p->torque[k].nt; j++)
        te = after(p->torque[k].t[j], t, tie, te);
  if (p->has_burn) {
    te = after(p->burn.t_start, t, tie, te);
    te = after(p->burn.t_end, t, tie, te);
  }
  if (p->has_yoyo) {
    te = after(p->yoyo.t_release, t, tie, te);
    if (w) te = after(w->t_yoyo, t, 0.0, te);
  }
  return te;
}

/* Start unwinding at phi_y = YOYO_PHI0: the platform rates w and the
 * unwinding rate are solved so that H (body components, 3 equations) and
 * the kinetic energy are those of the held state; the other speeds stay.
 * In the planar case this is the exact solution's point (references.md R3:
 * phi' = w0, w3 from the closed form). */
static int yoyo_start(const P *p, coning_spinner_ws *w, double t, double y[])
{
  coning_spinner_inv inv;
  int rc = coning_spinner_invariants(p, w, t, y, &inv);
  if (rc) return rc;
  const double H[3] = {inv.H[0], inv.H[1], inv.H[2]}, T0 = inv.T;
  y[p->i_phase] = CONING_SPINNER_YOYO_UNWINDING;
  y[p->i_coord + p->u_yo - 3] = YOYO_PHI0;
  double *u = y + p->i_u;
  u[p->u_yo] = 0.0;
  u[0] = u[1] = u[2] = 0.0;
  if ((rc = coning_spinner_invariants(p, w, t, y, &inv))) return rc;
  /* with w = 0, phi' = 0: H = b0 (the other speeds' share); M_ww w +
   * c phi' = H - b0 */
  const size_t n = p->nM, iy = p->u_yo;
  const double *M = w->M;
  double A[9], c[3], b[3], Ai[9];
  for (int i = 0; i < 3; i++) {
    for (int j = 0; j < 3; j++)
      A[3 * i + j] = M[i * n + (size_t)j];
    c[i] = M[i * n + iy];
    b[i] = H[i] - inv.H[i];
  }
  const double det = A[0] * (A[4] * A[8] - A[5] * A[7]) -
                     A[1] * (A[3] * A[8] - A[5] * A[6]) +
                     A[2] * (A[3] * A[7] - A[4] * A[6]);
  Ai[0] = (A[4] * A[8] - A[5] * A[7]) / det;
  Ai[1] = (A[2] * A[7] - A[1] * A[8]) / det;
  Ai[2] = (A[1] * A[5] - A[2] * A[4]) / det;
  Ai[3] = (A[5] * A[6] - A[3] * A[8]) / det;
  Ai[4] = (A[0] * A[8] - A[2] * A[6]) / det;
  Ai[5] = (A[2] * A[3] - A[0] * A[5]) / det;
  Ai[6] = (A[3] * A[7] - A[4] * A[6]) / det;
  Ai[7] = (A[1] * A[6] - A[0] * A[7]) / det;
  Ai[8] = (A[0] * A[4] - A[1] * A[3]) / det;
  double w0[3], w1[3];
  sp_mv(Ai, b, w0); /* w(phi') = w0 - phi' w1 */
  sp_mv(Ai, c, w1);
  /* T(phi') is quadratic: sample it at phi' = 0, 1, -1 */
  double Ts[3];
  const double s[3] = {0.0, 1.0, -1.0};
  for (int k = 0; k < 3; k++) {
    for (int j = 0; j < 3; j++)
      u[j] = w0[j] - s[k] * w1[j];
    u[iy] = s[k];
    if ((rc = coning_spinner_invariants(p, w, t, y, &inv))) return rc;
    Ts[k] = inv.T;
  }
  const double a2 = 0.5 * (Ts[1] + Ts[2]) - Ts[0], a1 = 0.5 * (Ts[1] - Ts[2]),
               a0 = Ts[0] - T0;
  /* the root nearest the spin about the cylinder axis */
  double nb[3], Rk[9];
  if (p->yoyo.carrier < 0) {
    static const double E[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    memcpy(Rk, E, sizeof Rk);
  } else {
    double Rp[9];
    const coning_spinner_rotor *ro = &p->rotor[p->yoyo.carrier];
    sp_rot(ro->a, y[p->i_coord + (size_t)p->yoyo.carrier], Rp);
    sp_mm(Rp, ro->R0, Rk);
  }
  sp_mv(Rk, p->yoyo.n, nb);
  const double guess = sp_dot(w0, nb); /* w . n at phi' = 0, nearly w0 */
  const double disc = a1 * a1 - 4.0 * a2 * a0;
  double ph = -a1 / (2.0 * a2);
  if (disc > 0) {
    const double r1 = (-a1 + sqrt(disc)) / (2.0 * a2),
                 r2 = (-a1 - sqrt(disc)) / (2.0 * a2);
    ph = fabs(r1 - guess) < fabs(r2 - guess) ? r1 : r2;
  }
  for (int j = 0; j < 3; j++)
    u[j] = w0[j] - ph * w1[j];
  u[iy] = ph;
  return CONING_OK;
}

static int rhs(double t, const double y[], double f[], const void *vp,
               void *vw);

/* The time to aim at for the next phase switch (the yo-yo coordinate s
 * reaching `target`): the root of the local quadratic s + s' dt + s'' dt^2/2
 * (s'' from the right-hand side), half of it while far -- the rates change
 * through the phase, and a switch found late cannot be undone -- the whole
 * of it when near, where the neglected third-order term is below
 * rounding. INFINITY if s does not advance. */
static double yoyo_aim(const P *p, coning_spinner_ws *w, double t,
                       const double y[], double target)
{
  const size_t ic = p->i_coord + p->u_yo - 3, iu = p->i_u + p->u_yo;
  const double rem = target - y[ic], rate = y[iu];
  double acc = 0.0;
  if (rhs(t, y, w->f2, p, w) == GSL_SUCCESS) acc = w->f2[iu];
  /* the positive root of acc dt^2/2 + rate dt - rem = 0, in the form
   * without cancellation, 2 rem / (rate + sqrt(rate^2 + 2 acc rem)) */
  double dt = INFINITY;
  const double disc = rate * rate + 2.0 * acc * rem;
  if (disc >= 0 && rate + sqrt(disc) > 0)
    dt = 2.0 * rem / (rate + sqrt(disc));
  else if (rate > 0)
    dt = rem / rate;
  if (!isfinite(dt)) return INFINITY;
  return t + (rem > 1e-3 * target ? 0.5 : 1.0) * dt;
}

static int apply_event(const void *vp, void *vw, double t, double y[],
                       coning_err *err)
{
  const P *p = vp;
  coning_spinner_ws *w = vw;
  if (!p->has_yoyo) return CONING_OK; /* a restart only */
  const coning_spinner_yoyo *yo = &p->yoyo;
  const double tie = 1e-12 * fmax(1.0, fabs(t));
  double *s = y + p->i_coord + p->u_yo - 3, *sd = y + p->i_u + p->u_yo;
  int phase = (int)y[p->i_phase];
  if (phase == CONING_SPINNER_YOYO_HELD && fabs(t - yo->t_release) <= tie) {
    if (yoyo_start(p, w, t, y))
      return coning_errf(err, CONING_ENUMERIC,
                         "yo-yo release at t = %.9g s: the unwinding state "
                         "could not be formed",
                         t);
    w->yoyo_iter = 0;
    w->t_yoyo = yoyo_aim(p, w, t, y, yo->phi_L);
    return CONING_OK;
  }
  if ((phase != CONING_SPINNER_YOYO_UNWINDING &&
       phase != CONING_SPINNER_YOYO_HINGED) ||
      !(fabs(t - w->t_yoyo) <= tie))
    return CONING_OK;
  const double target =
      phase == CONING_SPINNER_YOYO_UNWINDING ? yo->phi_L : 0.5 * M_PI;
  const double rem = target - *s;
  /* the switch is located to rounding (a few refinements: the rate is
   * nearly constant), or after 60 tries whatever is left */
  if (rem > 1e-12 * fmax(1.0, target) && ++w->yoyo_iter < 80) {
    w->t_yoyo = yoyo_aim(p, w, t, y, target);
    if (w->t_yoyo - t > tie) return CONING_OK;
  }
  w->yoyo_iter = 0;
  w->t_yoyo = INFINITY;
  if (phase == CONING_SPINNER_YOYO_UNWINDING && yo->release == 1) {
    /* the cord hinges at its anchor: psi = 0, psi' = phi' (continuous) */
    y[p->i_phase] = CONING_SPINNER_YOYO_HINGED;
    *s = 0.0;
    w->t_yoyo = yoyo_aim(p, w, t, y, 0.5 * M_PI);
    return CONING_OK;
  }
  /* released: the masses leave; every remaining speed is continuous */
  y[p->i_phase] = CONING_SPINNER_YOYO_RELEASED;
  *s = 0.0, *sd = 0.0;
  return CONING_OK;
}

/* ---- outputs ----------------------------------------------------------------
 */
enum {
  O_W1,
  O_W2,
  O_W3,
  O_CONE,
  O_H,
  O_E,
  O_DE,
  O_DH,
  O_HB1,
  O_HB2,
  O_HB3,
  O_HN1,
  O_HN2,
  O_HN3,
  O_HPERP,
  O_Q0,
  O_Q1,
  O_Q2,
  O_Q3,
  O_QERR,
  O_TWIST,
  O_PDISS,
  O_PDMP,
  O_EDISS,
  O_WMOT,
  O_WEXT,
  O_BAL,
  O_JACOBI,
  O_MASS,
  O_YOPHI,
  O_YOPH,
  O_ROT,
  O_ROTG = O_ROT + CONING_SPINNER_OUT_ROTORS,
  O_DMP = O_ROTG + CONING_SPINNER_OUT_ROTORS,
  O_DMPP = O_DMP + CONING_SPINNER_OUT_DAMPERS,
  O_ETA = O_DMPP + CONING_SPINNER_OUT_DAMPERS,
  NOUT = O_ETA + CONING_SPINNER_OUT_ETA
};

#define ROT_ROWS(k)                                                            \
  CONING_OUTPUT("rotor" #k "_spin", "rad/s",                                   \
                "rotor " #k " spin Omega relative to the platform")
#define ROTG_ROWS(k)                                                           \
  CONING_OUTPUT("rotor" #k "_torque", "N m", "rotor " #k " motor torque")
#define DMP_ROWS(k)                                                            \
  CONING_OUTPUT("damper" #k, "1",                                              \
                "damper " #k " coordinate (named by its kind per case)")
#define DMPP_ROWS(k)                                                           \
  CONING_OUTPUT("damper" #k "_power", "W", "damper " #k " dissipation rate")
#define ETA_ROWS(k)                                                            \
  CONING_OUTPUT("eta" #k, "kg^0.5 m", "appendage modal coordinate " #k)

static const coning_quantity outputs[] = {
    CONING_OUTPUT("w1", "rad/s", "platform rate w1"),
    CONING_OUTPUT("w2", "rad/s", "platform rate w2"),
    CONING_OUTPUT("w3", "rad/s", "platform rate w3"),
    CONING_OUTPUT_DISP("cone", "rad", "deg", 180.0 / M_PI,
                       "half-cone angle of the cone axis about H"),
    CONING_OUTPUT("H", "N m s", "|H| about the system mass centre"),
    CONING_OUTPUT("E", "J", "energy T + V (kinetic in the mass-centre frame)"),
    CONING_OUTPUT("dE_rel", "1", "(E - E0)/|E0|"),
    CONING_OUTPUT("dH_rel", "1", "(|H| - |H0|)/|H0|"),
    CONING_OUTPUT("Hb1", "N m s", "H in platform axes, 1"),
    CONING_OUTPUT("Hb2", "N m s", "H in platform axes, 2"),
    CONING_OUTPUT("Hb3", "N m s", "H in platform axes, 3"),
    CONING_OUTPUT("HN1", "N m s", "H in inertial axes, 1"),
    CONING_OUTPUT("HN2", "N m s", "H in inertial axes, 2"),
    CONING_OUTPUT("HN3", "N m s", "H in inertial axes, 3"),
    CONING_OUTPUT("H_perp", "N m s",
                  "H along a platform axis normal to the cone axis "
                  "(nutation phase)"),
    CONING_OUTPUT("q0", "1", "quaternion, scalar"),
    CONING_OUTPUT("q1", "1", "quaternion 1"),
    CONING_OUTPUT("q2", "1", "quaternion 2"),
    CONING_OUTPUT("q3", "1", "quaternion 3"),
    CONING_OUTPUT("q_norm_err", "1",
                  "|q| - 1 (integration error gauge; q is not renormalised)"),
    CONING_OUTPUT_DISP("theta_p", "rad", "deg", 180.0 / M_PI,
                       "platform angle about the first rotor axis since t = "
                       "0 (the despin loop's sensed angle)"),
    CONING_OUTPUT("P_diss", "W",
                  "dissipation rate of every element (bearing friction "
                  "included)"),
    CONING_OUTPUT("P_dampers", "W",
                  "dissipation rate of the dampers and appendages"),
    CONING_OUTPUT("E_diss", "J", "energy dissipated since t = 0"),
    CONING_OUTPUT("W_motor", "J", "work of the motors since t = 0"),
    CONING_OUTPUT("W_ext", "J", "work of the external couples since t = 0"),
    CONING_OUTPUT("balance", "J",
                  "E - E0 + E_diss - W_motor - W_ext: zero by (10.1) "
                  "without gravity gradient, burn or yo-yo release"),
    CONING_OUTPUT("jacobi", "J",
                  "T + V + Vgg - w_o n.H_N: the gravity-gradient invariant "
                  "(10.2); E without gravity gradient"),
    CONING_OUTPUT("mass", "kg", "vehicle mass (burn, yo-yo release)"),
    CONING_OUTPUT("yoyo_angle", "rad",
                  "yo-yo unwound angle phi_y (hinged: the swing angle psi)"),
    CONING_OUTPUT("yoyo_phase", "1",
                  "0 held, 1 unwinding, 2 hinged, 3 released"),
    ROT_ROWS(1),
    ROT_ROWS(2),
    ROT_ROWS(3),
    ROT_ROWS(4),
    ROTG_ROWS(1),
    ROTG_ROWS(2),
    ROTG_ROWS(3),
    ROTG_ROWS(4),
    DMP_ROWS(1),
    DMP_ROWS(2),
    DMP_ROWS(3),
    DMP_ROWS(4),
    DMP_ROWS(5),
    DMP_ROWS(6),
    DMPP_ROWS(1),
    DMPP_ROWS(2),
    DMPP_ROWS(3),
    DMPP_ROWS(4),
    DMPP_ROWS(5),
    DMPP_ROWS(6),
    ETA_ROWS(1),
    ETA_ROWS(2),
    ETA_ROWS(3),
    ETA_ROWS(4),
};
_Static_assert(CONING_COUNT(outputs) == NOUT,
               "outputs: one row per entry of NOUT");

/* The damper columns by kind: the coordinate in its own unit. */
#define DCOL(k)                                                                \
  {                                                                            \
    "damper" #k "_rate", "damper" #k "_rate", "damper" #k "_x",                \
        "damper" #k "_theta", "damper" #k "_theta", "damper" #k "_rel_rate"    \
  }
static const char *const
    dmp_names[CONING_SPINNER_OUT_DAMPERS][CONING_SPINNER_NDAMPER_KINDS] = {
        DCOL(1), DCOL(2), DCOL(3), DCOL(4), DCOL(5), DCOL(6)};

static void outputs_for(const void *vp, coning_quantity *rows)
{
  const P *p = vp;
  static const char *const docs[CONING_SPINNER_NDAMPER_KINDS] = {
      "ring: fluid rate relative to its carrier",
      "viscous wheel: rate relative to its carrier",
      "spring-mass: displacement x along its axis",
      "pendulum: arm angle from its reference",
      "ball in tube: angle from its reference",
      "slug: |w_s - w_K|, rate relative to its carrier"};
  for (size_t k = 0; k < CONING_SPINNER_OUT_DAMPERS && k < p->ndamp; k++) {
    const int kind = p->damper[k].kind;
    coning_quantity *q = &rows[O_DMP + k];
    q->name = dmp_names[k][kind];
    q->doc = docs[kind];
    if (kind == CONING_SPINNER_SPRING)
      q->unit = "m", q->disp = "mm", q->scale = 1e3;
    else if (kind == CONING_SPINNER_PENDULUM || kind == CONING_SPINNER_BALL)
      q->unit = "rad", q->disp = "deg", q->scale = 180.0 / M_PI;
    else
      q->unit = "rad/s", q->disp = "", q->scale = 1.0;
  }
}

static void plots_for(const void *vp, int *pl, size_t n)
{
  /* the cone, the invariants as relative changes (a flat E or |H| at its
   * full value shows nothing), the first dampers' states and their
   * dissipation; a yo-yo's spin, angle, E and |H| (both change at the
   * release, where the masses leave) */
  const P *p = vp;
  int want[8];
  size_t nw = 0;
  want[nw++] = O_CONE;
  if (p->has_yoyo) {
    want[nw++] = O_W3;
    want[nw++] = O_YOPHI;
    want[nw++] = O_E;
    want[nw++] = O_H;
  } else {
    want[nw++] = O_DE;
    want[nw++] = O_DH;
  }
  for (size_t j = 0; j < p->ndamp && j < 2 && nw < 6; j++)
    want[nw++] = O_DMP + (int)j;
  if (nw < 6 && (p->ndamp || p->napp)) want[nw++] = O_PDMP;
  if (nw < 6 && p->napp) want[nw++] = O_ETA;
  /* a pointing loop: its sensed angle; a driven rotor: its spin; else
   * a transverse rate (a free rotor's spin hardly moves) */
  int despin = 0, driven = 0;
  for (size_t i = 0; i < p->nrot; i++) {
    const int k = p->rotor[i].has_motor ? p->rotor[i].motor.kind : 0;
    despin |= k == CONING_SPINNER_MOTOR_DESPIN;
    driven |=
        k != CONING_SPINNER_MOTOR_NONE && k != CONING_SPINNER_MOTOR_DESPIN;
  }
  if (nw < 6) want[nw++] = despin ? O_TWIST : driven ? O_ROT : O_W1;
  size_t k = 0;
  for (size_t j = 0; j < nw && k + 1 < n; j++)
    pl[k++] = want[j];
  pl[k] = -1;
}

static void output(double t, const double y[], const void *vp, void *vw,
                   double o[])
{
  const P *p = vp;
  coning_spinner_ws *w = vw;
  memset(o, 0, NOUT * sizeof *o);
  const double *u = y + p->i_u, *x = y + p->i_coord;
  coning_spinner_inv inv;
  coning_spinner_invariants(p, w, t, y, &inv);
  const double *H = inv.H;
  const double Hm = norm3(H);
  double ec[3], Cq[9], HN[3];
  sp_cross(p->e, H, ec);
  coning_spinner_qmat(y, Cq);
  sp_mv(Cq, H, HN);
  o[O_W1] = u[0], o[O_W2] = u[1], o[O_W3] = u[2];
  o[O_CONE] = atan2(norm3(ec), sp_dot(p->e, H));
  o[O_H] = Hm;
  const double E = inv.T + inv.V;
  o[O_E] = E;
  o[O_DE] = p->E0 != 0 ? (E + inv.Vgg - p->E0) / fabs(p->E0) : 0.0;
  o[O_DH] = p->H0 > 0 ? (Hm - p->H0) / p->H0 : 0.0;
  o[O_HB1] = H[0], o[O_HB2] = H[1], o[O_HB3] = H[2];
  o[O_HN1] = HN[0], o[O_HN2] = HN[1], o[O_HN3] = HN[2];
  o[O_HPERP] = sp_dot(H, p->eperp);
  for (int k = 0; k < 4; k++)
    o[O_Q0 + k] = y[k];
  o[O_QERR] = sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2] + y[3] * y[3]) - 1;
  o[O_TWIST] = coning_spinner_twist(p, p->nrot ? p->rotor[0].a : p->e, y);
  o[O_PDISS] = inv.D;
  o[O_PDMP] = inv.D - inv.Drot;
  const double *wk = y + p->i_work;
  o[O_EDISS] = wk[0], o[O_WMOT] = wk[1], o[O_WEXT] = wk[2];
  o[O_BAL] = E - (p->E0) + wk[0] - wk[1] - wk[2];
  double jac = E + inv.Vgg;
  for (size_t k = 0; k < p->ntorque; k++)
    if (p->torque[k].kind == CONING_SPINNER_TORQUE_GG)
      jac -= p->torque[k].orbit_rate * sp_dot(p->torque[k].normal, HN);
  o[O_JACOBI] = jac;
  double m = 0.0;
  {
    double mB = p->mB;
    if (p->has_burn) {
      const coning_spinner_burn *b = &p->burn;
      const double s = t <= b->t_start ? 0.0
                       : t >= b->t_end
                           ? 1.0
                           : (t - b->t_start) / (b->t_end - b->t_start);
      mB = p->mB + s * (b->mB_end - p->mB);
    }
    m = p->Mtot - p->mB + mB;
  }
  if (p->has_yoyo) {
    const int ph = (int)y[p->i_phase];
    if (ph == CONING_SPINNER_YOYO_RELEASED) m -= p->yoyo.mass;
    o[O_YOPHI] = x[p->u_yo - 3];
    o[O_YOPH] = ph;
  }
  o[O_MASS] = m;
  for (size_t i = 0; i < p->nrot && i < CONING_SPINNER_OUT_ROTORS; i++) {
    o[O_ROT + i] = u[p->u_rot + i];
    o[O_ROTG + i] = coning_spinner_motor_torque(p, i, t, y);
  }
  for (size_t k = 0; k < p->ndamp && k < CONING_SPINNER_OUT_DAMPERS; k++) {
    const coning_spinner_damper *d = &p->damper[k];
    if (d->iq >= 0) {
      o[O_DMP + k] = x[d->iq];
    } else if (d->kind == CONING_SPINNER_SLUG) {
      double rel[3];
      for (int c = 0; c < 3; c++) {
        rel[c] = u[d->iu + c] - u[c];
        if (d->carrier >= 0)
          rel[c] -=
              u[p->u_rot + (size_t)d->carrier] * p->rotor[d->carrier].a[c];
      }
      o[O_DMP + k] = norm3(rel);
    } else {
      o[O_DMP + k] = u[d->iu];
    }
    o[O_DMPP + k] = inv.Dk[k];
  }
  for (size_t k = 0; k < p->nmodes && k < CONING_SPINNER_OUT_ETA; k++)
    o[O_ETA + k] = x[p->u_eta - 3 + k];
}

static const char *state_name(const void *vp, size_t i)
{
  const P *p = vp;
  static const char *const q[] = {"q0", "q1", "q2", "q3"};
  static const char *const w[] = {"w1", "w2", "w3"};
  if (i < 4) return q[i];
  if (i >= p->i_u && i < p->i_u + 3) return w[i - p->i_u];
  if (p->has_yoyo && i == p->i_phase) return "yoyo_phase";
  return NULL;
}

static const coning_quantity derived[] = {
    CONING_DERIVED(P, mB, "platform_mass", "kg",
                   "platform remainder mass m_B (5.1)"),
    CONING_DERIVED(P, IB_min, "platform_I_min", "kg m^2",
                   "smallest principal inertia of the platform remainder"),
    CONING_DERIVED(P, H0, "H0", "N m s", "initial |H|"),
    CONING_DERIVED(P, E0, "E0", "J", "initial energy T + V (+ Vgg)"),
    CONING_DERIVED(P, nM_d, "speeds", "1",
                   "generalised speeds in the mass matrix (nM)"),
    CONING_DERIVED(P, dim_d, "states", "1", "state dimension"),
    CONING_DERIVED(P, l_tan_d, "yoyo_l_full_tangential", "m",
                   "cord length for complete despin, tangential release "
                   "(references.md R3: sqrt(J/m))"),
    CONING_DERIVED(P, l_rad_d, "yoyo_l_full_radial", "m",
                   "cord length for complete despin, radial release "
                   "(sqrt(J/m) - R)"),
    CONING_DERIVED(P, wf_tan_d, "yoyo_spin_final_tangential", "rad/s",
                   "planar closed-form final spin for the initial spin, "
                   "tangential release (R3.1)"),
    CONING_DERIVED(P, wf_rad_d, "yoyo_spin_final_radial", "rad/s",
                   "planar closed-form final spin, radial release (R3.2)"),
};

const coning_model coning_model_spinner = {
    .name = "spinner",
    .cite = "Kane's equations, system mass centre fixed (docs/spinner.md); "
            "dampers: seeds 000 Eq. (11c), 002 Eq. (9), 003; Hughes; Likins",
    .doc = "configurable spinner: platform, rotors, dampers on any body, "
           "appendages, torques, yo-yo, burn; exact nonlinear",
    .params = coning_spinner_param_table,
    .nparams = CONING_SPINNER_NPARAMS,
    .derived = derived,
    .nderived = CONING_COUNT(derived),
    .outputs = outputs,
    .noutputs = NOUT,
    .params_size = sizeof(P),
    .dim = dim,
    .derive = derive,
    .ws_alloc = ws_alloc,
    .ws_free = ws_free,
    .reset = reset,
    .init = init,
    .rhs = rhs,
    .output = output,
    .state_name = state_name,
    .next_event = next_event,
    .apply_event = apply_event,
    .cone_output = O_CONE,
    .phase_output = O_HPERP,
    .outputs_for = outputs_for,
    .plots_for = plots_for,
    .steady = coning_spinner_steady,
};
