/* coning_sc_burn_test.c: seed 003 Eqs. (23)-(31), models jet_damping and
 * pam_slag. (a) Eq. (29) against the full nonlinear integration with a
 * linear mass decrease (p held, as the paper assumes); (b) with the roll
 * jet damping of Eq. (25) acting: p against Eq. (25) integrated, theta
 * against the generalised closed form (exponent ell^2/k^2 - R^2 F/(mu
 * k^2)); (c) the Table 1 PAM with 40 % and 80 % of 1-D jet damping: the
 * Eq. (31) closed form against an independent scipy integration of Eq. (31)
 * (solve_ivp, rtol 1e-12, /tmp prototype), and the full integration against
 * the nonlinear closed form; (d) the slag rate for a target burnout angle
 * (Brent on full integrations) against the closed form and re-integration;
 * (e) error paths. */
#include <math.h>
#include <string.h>
#include <gsl/gsl_math.h>

#include "check.h"
#include "coning/coning_sc.h"
#include "coning/err.h"
#include "coning/integrate.h"

static const double DEG = M_PI / 180.0;
typedef coning_sc_burn_params BP;

/* Table 1 (SI column as printed) */
static void table1(BP *p, double jd_fraction)
{
  memset(p, 0, sizeof *p);
  p->M0 = 3266.0, p->Mdot = -23.6, p->t_burn = 85.0, p->k = 0.914;
  p->mu = 0.4, p->ell_in = NAN, p->jd_in = jd_fraction;
  p->roll = CONING_SC_ROLL_CONSTANT, p->R_e = 0.0, p->F = 0.5;
  p->T = 57827.0, p->mdot_s = 0.0267, p->r_s = 0.457;
  p->theta0 = 0.5 * DEG, p->p0 = 300.0 * DEG;
  p->dtheta0 = p->dpsi0 = NAN;
}

static int burnout(const coning_model *m, BP *p, double y1[], double *thmax,
                   coning_err *err)
{
  coning_integ_opts o;
  coning_integ_opts_default(&o);
  o.rtol = 1e-11, o.atol = 1e-13, o.t_end = p->t_burn, o.dt_out = 0;
  double y0[6];
  if (coning_model_derive(m, p, err) || m->init(p, y0, err)) return err->code;
  coning_integ *w = coning_integ_alloc(m, p, &o, err);
  if (!w) return err->code;
  coning_integ_stats st;
  int rc = coning_integ_run(w, y0, NULL, NULL, y1, &st, err);
  coning_integ_free(w);
  if (thmax) *thmax = y1[CONING_SC_THETA];
  return rc;
}

static void test_eq29(void)
{
  BP p;
  coning_err err;
  double y[6];
  /* (a) jet damping only, p held: theta = theta0 (M/M0)^(ell^2/k^2 - 1) */
  const double fr[] = {0.4, 0.8, -0.3};
  for (int i = 0; i < 3; i++) {
    table1(&p, fr[i]);
    CHECK_OK(burnout(&coning_model_jet_damping, &p, y, NULL, &err), &err);
    const double x = p.M_end / p.M0, want = p.theta0 * pow(x, p.n_exp);
    CHECK_REL(p.theta_end_paper, want, 1e-13); /* our closed form = Eq. 29 */
    /* the full equations: nutation ripple from the quasi-steady start and
     * the neglected thetadd, psidd terms, O(|Mdot|/(M mu p)) ~ 1e-2 of the
     * exponent; measured 6e-5 (40 %), 9e-4 (80 %): bound 3e-3 */
    CHECK_REL(y[CONING_SC_THETA], want, 3e-3);
    CHECK_REL(y[CONING_SC_P], p.p0, 1e-12); /* p held */
    printf("jet only, %2.0f%% of 1-D: theta_end %.6f deg (Eq. 29 %.6f)\n",
           100 * fr[i], y[CONING_SC_THETA] / DEG, want / DEG);
  }
  /* (b) roll jet damping, Eq. (25): F = 1/2 (rigid swirl), R = 0.386 m
   * (a STAR-48-size nozzle exit radius, representative) */
  table1(&p, 0.6);
  p.roll = CONING_SC_ROLL_JET, p.R_e = 0.386;
  CHECK_OK(burnout(&coning_model_jet_damping, &p, y, NULL, &err), &err);
  const double x = p.M_end / p.M0;
  const double a = p.R_e * p.R_e * p.F / (p.mu * p.k * p.k);
  /* Eq. (25): pdot = (Mdot/M)(R^2 F/(mu k^2) - 1) p integrates to a power */
  CHECK_REL(y[CONING_SC_P], p.p0 * pow(x, a - 1.0), 1e-9);
  CHECK(y[CONING_SC_P] > p.p0, "the spin rate increases (003 after Eq. 29)");
  /* tan theta = H_t/H_a ~ x^(ell^2/k^2 - a): Eq. (29) overestimates theta */
  const double want = atan(tan(p.theta0) * pow(x, p.l2k2 - a));
  CHECK_REL(y[CONING_SC_THETA], want, 3e-3); /* as above; measured 4e-5 */
  CHECK(y[CONING_SC_THETA] < p.theta_end_paper, "spin-up stiffens");
  printf("roll jet: p_end %.3f deg/s (Eq. 25 %.3f); theta_end %.6f deg, "
         "closed %.6f, Eq. 29 %.6f\n",
         y[CONING_SC_P] / DEG, p.p0 * pow(x, a - 1) / DEG,
         y[CONING_SC_THETA] / DEG, want / DEG, p.theta_end_paper / DEG);
}

static void test_pam(void)
{
  /* scipy solve_ivp (DOP853, rtol 1e-12) of Eq. (31) with the Table 1 SI
   * values: theta(85 s) = 22.343812529 deg (40 %), 11.192503362 deg (80 %);
   * theta(40 s) = 2.9228124805, 1.9566351592 deg */
  const double fr[2] = {0.4, 0.8};
  const double end_py[2] = {22.343812529092673, 11.192503362002963};
  const double t40_py[2] = {2.9228124804807414, 1.9566351592232614};
  for (int i = 0; i < 2; i++) {
    BP p;
    coning_err err;
    double y[6];
    table1(&p, fr[i]);
    CHECK_OK(burnout(&coning_model_pam_slag, &p, y, NULL, &err), &err);
    /* two methods for the same linear ODE: closed form vs scipy 1e-12 */
    CHECK_REL(p.theta_end_paper / DEG, end_py[i], 1e-9);
    CHECK_REL(coning_sc_burn_theta(&p, 40.0, 0) / DEG, t40_py[i], 1e-9);
    /* slag mass 0.0267 kg/s x 85 s = 2.27 kg ("5 lb (2.27 kg)") */
    CHECK_ABS(p.m_slag, 2.27, 0.005);
    /* the full equations against tan theta = (linear solution): the
     * quasi-steady form drops thetadd and psidd sin(theta), which grow with
     * theta late in the burn; measured 7e-4 (40 %), 1.1e-3 (80 %): 3e-3 */
    CHECK_REL(y[CONING_SC_THETA], p.theta_end_tan, 3e-3);
    printf("PAM %2.0f%%: theta(85 s) full %.4f deg, tan closed form %.4f, "
           "Eq. 31 %.4f\n",
           100 * fr[i], y[CONING_SC_THETA] / DEG, p.theta_end_tan / DEG,
           p.theta_end_paper / DEG);
    /* "the assumed slag buildup is only 0.1% of the burned propellant" */
    CHECK_ABS(p.m_slag / (-p.Mdot * p.t_burn), 0.001, 0.0002);
  }
}

/* slag with the roll jet acting: the forcing T mdot t r/(mu k^2 p(t) M^2)
 * then carries p(t) = p0 x^(a-1), and the closed form's exponent
 * beta = -(ell^2/k^2 + 1) is claimed independent of the roll model */
static void test_pam_roll_jet(void)
{
  BP p;
  coning_err err;
  double y[6];
  table1(&p, 0.6);
  p.roll = CONING_SC_ROLL_JET, p.R_e = 0.386;
  CHECK_OK(burnout(&coning_model_pam_slag, &p, y, NULL, &err), &err);
  /* 3e-3 as for the constant-p cases */
  CHECK_REL(y[CONING_SC_THETA], p.theta_end_tan, 3e-3);
  CHECK_REL(y[CONING_SC_P], coning_sc_burn_roll(&p, p.t_burn), 1e-9);
  printf("PAM 60%%, roll jet: theta(85 s) full %.4f deg, closed %.4f, Eq. 31 "
         "(p held) %.4f\n",
         y[CONING_SC_THETA] / DEG, p.theta_end_tan / DEG,
         p.theta_end_paper / DEG);
}

static void test_root(void)
{
  BP p;
  coning_err err;
  table1(&p, 0.8);
  CHECK_OK(coning_sc_burn_derive(&p, &err), &err);
  const double target = 10.0 * DEG;
  double mdot;
  int it;
  CHECK_OK(coning_sc_pam_slag_rate(&p, target, 1e-10, &mdot, &it, &err), &err);
  const double closed = coning_sc_pam_slag_rate_closed(&p, target, 1);
  const double closed31 = coning_sc_pam_slag_rate_closed(&p, target, 0);
  /* the full model vs its quasi-steady closed form: measured 1.3e-3, bound
   * 3e-3 as above */
  CHECK_REL(mdot, closed, 3e-3);
  /* re-integrate with the root: the target to the root tolerance */
  BP q = p;
  q.mdot_s = mdot;
  double y[6];
  CHECK_OK(burnout(&coning_model_pam_slag, &q, y, NULL, &err), &err);
  CHECK_ABS(y[CONING_SC_THETA] / DEG, 10.0, 1e-6);
  /* closed form of Eq. 31: theta(mdot) affine -> exact target */
  q.mdot_s = closed31;
  CHECK_OK(coning_sc_burn_derive(&q, &err), &err);
  CHECK_REL(q.theta_end_paper, target, 1e-12);
  printf("slag for 10 deg at burnout (80%%): %.5f kg/s = %.4f kg (Brent, %d "
         "iterations); closed %.5f; Eq. 31 %.5f kg/s\n",
         mdot, mdot * p.t_burn, it, closed, closed31);
  /* a target already passed without slag is refused */
  table1(&p, -2.0);
  p.mdot_s = 0.0;
  CHECK_OK(coning_sc_burn_derive(&p, &err), &err);
  CHECK(coning_sc_pam_slag_rate(&p, 0.6 * DEG, 1e-9, &mdot, &it, &err) ==
            CONING_EINPUT,
        "target reached without slag");
  CHECK(strstr(err.msg, "without slag") != NULL, "%s", err.msg);
}

static void test_errors(void)
{
  BP p;
  coning_err err;
  table1(&p, 0.4);
  p.ell_in = 1.2;
  CHECK(coning_sc_burn_derive(&p, &err) == CONING_EINPUT, "ell and fraction");
  CHECK(strstr(err.msg, "exactly one of ell") != NULL, "%s", err.msg);
  table1(&p, 0.4);
  p.t_burn = 200.0; /* 4720 kg burned from 3266 kg */
  CHECK(coning_sc_burn_derive(&p, &err) == CONING_EINPUT, "mass exhausted");
  CHECK(strstr(err.msg, "parameters.Mdot") != NULL, "%s", err.msg);
  table1(&p, 1.0);
  CHECK(coning_sc_burn_derive(&p, &err) == CONING_EINPUT, "fraction 1");
  CHECK(strstr(err.msg, "parameters.jd_fraction") != NULL, "%s", err.msg);
  /* ell given: fraction derived, 1 - k^2/ell^2 */
  table1(&p, NAN);
  p.ell_in = 2.0 * 0.914;
  CHECK_OK(coning_sc_burn_derive(&p, &err), &err);
  CHECK_REL(p.jd_fraction, 0.75, 1e-14);
  CHECK_REL(p.n_exp, 3.0, 1e-14);
}

int main(void)
{
  coning_init();
  test_eq29();
  test_pam();
  test_pam_roll_jet();
  test_root();
  test_errors();
  return check_report("coning_sc_burn");
}
