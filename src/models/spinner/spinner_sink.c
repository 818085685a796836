/* spinner_sink.c -- the classical energy-sink estimate for one damper
 * (references.md R6-R11; linear_stability.md 5.1): the damper driven by the
 * rigid nutation of its carrier, its reaction on the vehicle ignored. In
 * the carrier's spin frame (s1, s2, e3 = the carrier's spin axis), with the
 * transverse rate w_t (cos lambda t, sin lambda t, 0) and the axial rate
 * nu, a carrier point rho (from the system mass centre) has the first-order
 * acceleration, complex amplitude with w_c = w_t (s1 - i s2),
 *   A(rho) = i lambda w_c x rho + nu e3 x (w_c x rho) + w_c x (nu e3 x rho)
 * (R6.1). A one-coordinate particle damper with path rho(q) then has the
 * generalised mass m_q = m |drho|^2, stiffness k + k_c with the centrifugal
 * k_c = -m nu^2 [|e3 x drho|^2 + (e3 x rho).(e3 x d2rho)], damping c_q and
 * forcing F = -m drho . A(rho):
 *   D = c_q lambda^2 |F|^2 / (2 [(k + k_c - m_q lambda^2)^2 + c_q^2 lambda^2])
 * (R6.2). Ring and viscous wheel, R7.1; slug, R9.1. */
#include <complex.h>
#include <math.h>
#include <string.h>
#include "spinner_impl.h"

typedef double complex cplx;

static void ccross(const cplx a[3], const double b[3], cplx c[3])
{
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

/* A(rho) per unit w_t, spin-frame components. */
static void accel_amp(const double rho[3], double lambda, double nu, cplx A[3])
{
  const cplx wc[3] = {1.0, -I, 0.0};
  const double e3[3] = {0, 0, 1};
  cplx wr[3], t1[3], t2[3];
  ccross(wc, rho, wr); /* w_c x rho */
  /* e3 x (w_c x rho) = -(w_c x rho) x e3 */
  ccross(wr, e3, t1);
  double e3r[3];
  sp_cross(e3, rho, e3r);
  ccross(wc, e3r, t2); /* w_c x (e3 x rho) */
  for (int c = 0; c < 3; c++)
    A[c] = I * lambda * wr[c] - nu * t1[c] + nu * t2[c];
}

double coning_spinner_sink(const coning_spinner_params *p, size_t k,
                           double lambda, double nu)
{
  const coning_spinner_damper *d = &p->damper[k];
  /* the carrier's spin frame S (columns s1, s2, e3) and nominal frame R */
  double e3[3], R[9], o[3] = {0, 0, 0};
  static const double E[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  if (d->carrier < 0) {
    memcpy(e3, p->e, sizeof e3);
    memcpy(R, E, sizeof R);
  } else {
    const coning_spinner_rotor *r = &p->rotor[d->carrier];
    double Rp[9];
    memcpy(e3, r->a, sizeof e3);
    sp_rot(r->a, r->angle0, Rp);
    sp_mm(Rp, r->R0, R);
    memcpy(o, r->at, sizeof o);
  }
  double s1[3], s2[3];
  {
    int m = 0; /* the platform axis least along e3 */
    for (int c = 1; c < 3; c++)
      if (fabs(e3[c]) < fabs(e3[m])) m = c;
    double t[3] = {0, 0, 0};
    t[m] = 1.0;
    const double dt = sp_dot(t, e3);
    for (int c = 0; c < 3; c++)
      s1[c] = t[c] - dt * e3[c];
    const double n = sqrt(sp_dot(s1, s1));
    for (int c = 0; c < 3; c++)
      s1[c] /= n;
    sp_cross(e3, s1, s2);
  }
  /* a carrier vector v (carrier frame) in spin-frame components */
#define TO_S(v, out)                                                           \
  do {                                                                         \
    double b_[3];                                                              \
    sp_mv(R, v, b_);                                                           \
    out[0] = sp_dot(b_, s1), out[1] = sp_dot(b_, s2), out[2] = sp_dot(b_, e3); \
  } while (0)
  double ps[3], ns[3];
  {
    double b[3];
    sp_mv(R, d->p, b);
    for (int c = 0; c < 3; c++)
      b[c] += o[c];
    ps[0] = sp_dot(b, s1), ps[1] = sp_dot(b, s2), ps[2] = sp_dot(b, e3);
  }
  TO_S(d->n, ns);
  const double ez[3] = {0, 0, 1};
  switch (d->kind) {
  case CONING_SPINNER_RING:
  case CONING_SPINNER_WHEEL: { /* R7.1 */
    const double b = d->beta, g = d->gamma, l2 = lambda * lambda;
    return 0.5 * g * b * b * l2 * (ns[0] * ns[0] + ns[1] * ns[1]) /
           (b * b * l2 + g * g);
  }
  case CONING_SPINNER_SLUG: { /* R9.1: the slug sees lambda + nu */
    const double J = d->beta, v = d->gamma;
    return v * J * J * lambda * lambda /
           (v * v + J * J * (lambda + nu) * (lambda + nu));
  }
  case CONING_SPINNER_SPRING: {
    cplx A[3];
    accel_amp(ps, lambda, nu, A);
    const cplx F = -d->m_eff * (ns[0] * A[0] + ns[1] * A[1] + ns[2] * A[2]);
    double en[3];
    sp_cross(ez, ns, en);
    const double K = d->k - d->m_eff * nu * nu * sp_dot(en, en);
    const cplx X = F / (K - d->m_eff * lambda * lambda + I * d->c * lambda);
    return 0.5 * d->c * lambda * lambda * creal(X * conj(X));
  }
  case CONING_SPINNER_PENDULUM:
  case CONING_SPINNER_BALL: {
    double e0[3], e1[3], rho[3];
    TO_S(d->e0, e0);
    TO_S(d->e1, e1);
    const double l = d->l_eff, m = d->m_eff;
    for (int c = 0; c < 3; c++)
      rho[c] = ps[c] + l * e0[c];
    cplx A[3];
    accel_amp(rho, lambda, nu, A);
    const cplx F = -m * l * (e1[0] * A[0] + e1[1] * A[1] + e1[2] * A[2]);
    double a[3], b[3], c3[3];
    sp_cross(ez, e1, a);
    sp_cross(ez, rho, b);
    sp_cross(ez, e0, c3);
    const double kc = -m * nu * nu * (l * l * sp_dot(a, a) - l * sp_dot(b, c3));
    const double mq = m * l * l * (1.0 + d->kappa);
    const cplx X =
        F / (d->k + kc - mq * lambda * lambda + I * d->c_eff * lambda);
    return 0.5 * d->c_eff * lambda * lambda * creal(X * conj(X));
  }
  }
#undef TO_S
  return 0.0;
}
