/* src/models/projectile/linear_theory.c -- McCoy's linearised pitching and yawing
 * motion with drag (Modern Exterior Ballistics ch. 10, Murphy BRL Report
 * 1216): the groups P, M, H, T, G, E, the exact roots of the
 * characteristic equation, McCoy's first-order closed forms and their
 * leading error, S_g, S_d and the criterion, the yaw of repose and the
 * epicycle. Equations: coning/ballistics.h, docs/projectile.md 4-7. */
#include <complex.h>
#include <float.h>
#include <math.h>
#include "coning/ballistics.h"

#define CI _Complex_I

void coning_bal_groups_eval(const coning_bal_body *b,
                            const double c[CONING_AERO_NCOEF],
                            int split_damping, const coning_bal_flight *f,
                            coning_bal_groups *g)
{
  const double k = f->rho * b->S * b->d / (2.0 * b->m);
  g->k = k;
  g->kx2 = b->m * b->d * b->d / b->I_x;
  g->ky2 = b->m * b->d * b->d / b->I_y;
  g->CD_s = k * c[CONING_AERO_CD0];
  g->CLa_s = k * c[CONING_AERO_CLA];
  g->CMqad_s = k * c[CONING_AERO_CMQ_MAD];
  g->CMq_s = split_damping ? k * c[CONING_AERO_CMQ] : 0.0;
  g->CMad_s = split_damping ? k * c[CONING_AERO_CMAD] : 0.0;
  g->CMpa_s = k * c[CONING_AERO_CMPA];
  g->Clp_s = k * c[CONING_AERO_CLP];
  g->pdV = f->p * b->d / f->V;
  g->P = (b->I_x / b->I_y) * g->pdV;
  g->M = g->ky2 * k * c[CONING_AERO_CMA];
  g->H = g->CLa_s - g->CD_s - g->ky2 * g->CMqad_s;
  g->T = g->CLa_s + g->kx2 * g->CMpa_s;
  g->G = f->g * b->d * cos(f->theta) / (f->V * f->V);
  /* E and the damping part of the gravity forcing need C_Mq alone: McCoy
   * drops both (second order) when only the sum is known */
  const double dq = split_damping ? g->CD_s + g->ky2 * g->CMq_s : 0.0;
  g->E = g->CLa_s * dq;
  g->F_re = -g->P * g->G;
  g->F_im = g->G * dq;
  g->spin_decay = g->kx2 * g->Clp_s;
  g->speed_decay = -g->CD_s;
}

void coning_bal_roots(double P, double M, double H, double T, double E,
                      double re[2], double im[2])
{
  /* sigma^2 + a sigma + b = 0 with a = H - iP, b = -(M + iPT + E) */
  const double complex a = H - CI * P, b = -(M + CI * P * T + E);
  const double complex r = csqrt(a * a - 4.0 * b);
  /* the root of larger modulus from the sum without cancellation, the
   * other from the product sigma_1 sigma_2 = b */
  const double complex q = -0.5 * (a + (creal(conj(a) * r) >= 0 ? r : -r));
  double complex s1 = q, s2 = q != 0.0 ? b / q : -a - q;
  if (cimag(s2) > cimag(s1)) {
    const double complex t = s1;
    s1 = s2, s2 = t;
  }
  re[0] = creal(s1), im[0] = cimag(s1);
  re[1] = creal(s2), im[1] = cimag(s2);
}

void coning_bal_mccoy(double P, double M, double H, double T, double phi[2],
                      double lambda[2])
{
  const double D2 = P * P - 4.0 * M;
  if (!(D2 > 0.0)) {
    phi[0] = phi[1] = lambda[0] = lambda[1] = NAN;
    return;
  }
  const double D = sqrt(D2), X = P * (2.0 * T - H) / D;
  phi[0] = 0.5 * (P + D);
  phi[1] = 0.5 * (P - D);
  lambda[0] = -0.5 * (H - X);
  lambda[1] = -0.5 * (H + X);
}

void coning_bal_mccoy_error(double P, double M, double H, double T,
                            double *d_phi, double *d_lambda)
{
  const double D2 = P * P - 4.0 * M;
  if (!(D2 > 0.0)) {
    *d_phi = *d_lambda = NAN;
    return;
  }
  const double D = sqrt(D2), X = 2.0 * T - H;
  *d_phi = -H * H / (4.0 * D) + P * P * X * X / (4.0 * D * D2);
  *d_lambda = P * X * H * H / (4.0 * D * D2) -
              P * P * P * X * X * X / (4.0 * D * D2 * D2);
}

void coning_bal_matrix(const coning_bal_groups *g, double a[16])
{
  /* xi'' = -(H - iP) xi' + (M + E + iPT) xi + F, split into parts */
  const double K = g->M + g->E, PT = g->P * g->T;
  static const double z[16] = {0};
  for (int i = 0; i < 16; i++)
    a[i] = z[i];
  a[0 * 4 + 2] = 1.0;
  a[1 * 4 + 3] = 1.0;
  a[2 * 4 + 0] = K, a[2 * 4 + 1] = -PT, a[2 * 4 + 2] = -g->H;
  a[2 * 4 + 3] = -g->P;
  a[3 * 4 + 0] = PT, a[3 * 4 + 1] = K, a[3 * 4 + 2] = g->P;
  a[3 * 4 + 3] = -g->H;
}

double coning_bal_sg(double P, double M)
{
  return M != 0.0 ? P * P / (4.0 * M) : INFINITY;
}

double coning_bal_sd(double H, double T)
{
  return 2.0 * T / H;
}

int coning_bal_stable(double Sg, double Sd, double H)
{
  return H > 0.0 && 1.0 / Sg < Sd * (2.0 - Sd);
}

double coning_bal_sg_required(double Sd)
{
  return Sd > 0.0 && Sd < 2.0 ? 1.0 / (Sd * (2.0 - Sd)) : INFINITY;
}

double coning_bal_margin(double Sg, double Sd)
{
  return Sd * (2.0 - Sd) - 1.0 / Sg;
}

void coning_bal_repose(const coning_bal_groups *g, double *right, double *down)
{
  /* constant particular solution: -(M + iPT + E) xi_R = F */
  const double complex xr =
      -(g->F_re + CI * g->F_im) / (g->M + CI * g->P * g->T + g->E);
  *right = creal(xr);
  *down = cimag(xr);
}

double coning_bal_repose_classical(const coning_bal_groups *g)
{
  return g->P * g->G / g->M;
}

int coning_bal_epicycle_init(const coning_bal_groups *g, double xi0_re,
                             double xi0_im, double dxi0_re, double dxi0_im,
                             coning_bal_epicycle *e, coning_err *err)
{
  double re[2], im[2];
  coning_bal_roots(g->P, g->M, g->H, g->T, g->E, re, im);
  const double complex sF = re[0] + CI * im[0], sS = re[1] + CI * im[1];
  if (!(cabs(sF - sS) > 1e3 * DBL_EPSILON * (cabs(sF) + cabs(sS))))
    return coning_errf(err, CONING_EINPUT,
                       "the two arms coincide (sigma = %g%+gi per calibre): no "
                       "epicyclic solution",
                       re[0], im[0]);
  double rr, rd;
  coning_bal_repose(g, &rr, &rd);
  const double complex xR = rr + CI * rd, x0 = xi0_re + CI * xi0_im,
                       d0 = dxi0_re + CI * dxi0_im;
  const double complex KF = (d0 - sS * (x0 - xR)) / (sF - sS);
  const double complex KS = x0 - xR - KF;
  e->sF_re = re[0], e->sF_im = im[0], e->sS_re = re[1], e->sS_im = im[1];
  e->KF_re = creal(KF), e->KF_im = cimag(KF);
  e->KS_re = creal(KS), e->KS_im = cimag(KS);
  e->R_re = rr, e->R_im = rd;
  return CONING_OK;
}

void coning_bal_epicycle_eval(const coning_bal_epicycle *e, double s,
                              double *re, double *im)
{
  const double complex x =
      (e->KF_re + CI * e->KF_im) * cexp((e->sF_re + CI * e->sF_im) * s) +
      (e->KS_re + CI * e->KS_im) * cexp((e->sS_re + CI * e->sS_im) * s) +
      e->R_re + CI * e->R_im;
  *re = creal(x);
  *im = cimag(x);
}
