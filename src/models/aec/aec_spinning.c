/* src/models/aec/aec_spinning.c -- AE-C with a spinning platform: seed 000
 * Eqs. (4a) (spacecraft, first two) and (4b) (platform, first two) with the
 * nominal platform spin u30 a parameter, the interface torques of Eq. (10)
 * / (12), and the ring-damper terms of (11b)-(11c). The paper gives the
 * damper only for the despun case; with u30 the fluid's relative momentum
 * beta omega n2 is carried round by the platform spin, which adds the
 * gyroscopic term u30 n3 x beta omega n2 = -u30 beta omega n1: in the
 * system equation (4a)-1 (Euler's equation for the whole H, H2 containing
 * beta omega) and, as the ring's reaction on the platform, +u30 beta omega
 * on the right of (4b)-1 (reconstructed, not in the paper; the fluid's
 * rigid-body share is lumped in the inertias as in Eqs. 11). At u30 = 0
 * this model reduces term by term to Eqs. (11a): tests check that both
 * models then give the same motion, and at u30 != 0 that the system rows
 * satisfy H-dot + u x H = 0 and the stiff limit is the gyrostat.
 *
 * Unknowns x = (u1', u2', phi1'', phi2'', omega'); the mass matrix
 *   [ I-bar_11  0        A-bar   0       0    ]   (4a)-1
 *   [ 0         I-bar_22 0       A-bar   beta ]   (4a)-2 (+ damper, 11b)
 *   [ I-til_11  0        mu bb'  0       0    ]   (4b)-1
 *   [ 0         I-til_22 0       mu bb'  0    ]   (4b)-2
 *   [ 0         beta     0       0       beta ]   (11c)
 * is constant and inverted once in derive(). */
#include <math.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include "coning/aec.h"
#include "aec_impl.h"

#define P coning_aec_params

static int derive(void *vp, const coning_derive_ctx *ctx, coning_err *err)
{
  P *p = vp;
  (void)ctx; /* reads no files */
  if (coning_aec_derive(p, err)) return err->code;
  if (p->rigid)
    return coning_errk(err, CONING_EINPUT, "parameters.rigid",
                       "aec_spinning has no rigid form; use "
                       "aec_bearing with rigid: true (u30 = 0)");
  const double mbb = p->mu * p->b * p->b_r;
  const double beta = p->damper ? p->beta : 0.0;
  double m[25] = {p->Ib11, 0,       p->A_bar, 0,        0,    /**/
                  0,       p->Ib22, 0,        p->A_bar, beta, /**/
                  p->It11, 0,       mbb,      0,        0,    /**/
                  0,       p->It22, 0,        mbb,      0,    /**/
                  0,       beta,    0,        0,        p->damper ? beta : 1.0};
  gsl_matrix_view M = gsl_matrix_view_array(m, 5, 5);
  gsl_matrix_view Mi = gsl_matrix_view_array(p->Minv_spin, 5, 5);
  gsl_permutation perm;
  size_t pd[5];
  perm.size = 5;
  perm.data = pd;
  int s;
  if (gsl_linalg_LU_decomp(&M.matrix, &perm, &s) ||
      gsl_linalg_LU_invert(&M.matrix, &perm, &Mi.matrix))
    return coning_errk(err, CONING_EINPUT, "parameters.A",
                       "the mass matrix of Eqs. (4a)-(4b) is "
                       "singular for these inertias");
  return CONING_OK;
}

static int rhs(double t, const double y[], double f[], const void *vp, void *ws)
{
  const P *p = vp;
  (void)t;
  double T1, T2, Mphi;
  aec_interface(p, ws, y, &T1, &T2, &Mphi);
  const double u1 = y[CONING_AEC_U1], u2 = y[CONING_AEC_U2];
  const double f1 = y[CONING_AEC_PHI1], f2 = y[CONING_AEC_PHI2];
  const double d1 = y[CONING_AEC_DPHI1], d2 = y[CONING_AEC_DPHI2];
  const double w = p->damper ? y[CONING_AEC_W] : 0.0;
  const double u30 = p->u30, Cs = p->H3, C = p->C, Ab = p->A_bar;
  const double mbb = p->mu * p->b * p->b_r;
  const double g1 = C * (u30 + p->sigma0) - 2.0 * Ab * u30; /* phi-dot coeff */
  const double g0 = ((C - Ab) * u30 + Cs) * u30;            /* phi coeff */
  const double gam = p->damper ? p->gamma : 0.0;
  double b[5];
  const double gw = u30 * (p->damper ? p->beta : 0.0) * w; /* see header */
  b[0] = -((p->Ib33 - p->Ib22) * u2 * u30 + Cs * u2 + g1 * d2 + g0 * f1) + gw;
  b[1] = (p->Ib33 - p->Ib11) * u1 * u30 + Cs * u1 + g1 * d1 - g0 * f2;
  b[2] = T1 - (p->Ip33 - p->It22) * u2 * u30 + mbb * u30 * u30 * f1 +
         2.0 * mbb * u30 * d2 + gw;
  b[3] = T2 + gam * w + (p->Ip33 - p->It11) * u1 * u30 - mbb * u30 * u30 * f2 -
         2.0 * mbb * u30 * d1;
  b[4] = -gam * w;
  double x[5];
  for (int i = 0; i < 5; i++) {
    const double *row = p->Minv_spin + 5 * i;
    x[i] = row[0] * b[0] + row[1] * b[1] + row[2] * b[2] + row[3] * b[3] +
           row[4] * b[4];
  }
  memset(f, 0, CONING_AEC_NSTATE * sizeof *f);
  f[CONING_AEC_U1] = x[0];
  f[CONING_AEC_U2] = x[1];
  f[CONING_AEC_PHI1] = d1;
  f[CONING_AEC_PHI2] = d2;
  f[CONING_AEC_DPHI1] = x[2];
  f[CONING_AEC_DPHI2] = x[3];
  f[CONING_AEC_W] = p->damper ? x[4] : 0.0;
  aec_motor(p, y, Mphi, &f[CONING_AEC_SIG1], &f[CONING_AEC_TM1]);
  return coning_rhs_status(f, CONING_AEC_NSTATE);
}

const coning_model coning_model_aec_spinning = {
    .name = "aec_spinning",
    .cite = "000 Eqs. (4a)-(4b), (10), (12)",
    .doc = "AE-C with a spinning platform (u30), nonlinear bearing interface",
    .params = coning_aec_param_table,
    .nparams = CONING_AEC_NPARAMS,
    .derived = coning_aec_derived_table,
    .nderived = CONING_AEC_NDERIVED,
    .outputs = coning_aec_outputs_table,
    .noutputs = NOUT,
    .params_size = sizeof(P),
    .nstate = CONING_AEC_NSTATE,
    .derive = derive,
    .ws_alloc = coning_aec_ws_alloc,
    .ws_free = coning_aec_ws_free,
    .init = coning_aec_init,
    .rhs = rhs,
    .output = coning_aec_outputs,
    .state_name = coning_aec_state_name,
    .steady = coning_aec_steady,
    .cone_output = O_CONE,
    .phase_output = O_H1,
    .plot_outputs = coning_aec_plot_outputs,
    /* first order in the transverse rates (Eqs. 4a/4b) */
    .cone_valid_max = 30.0 * M_PI / 180.0,
    .integ_method = "rk8pd", /* the stiff interface: see aec_bearing.c */
};
