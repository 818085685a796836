/* projectile_6dof_test.c -- the trajectory model projectile_6dof and the
 * trajectory analysis (src/models/projectile/projectile_6dof.c, src/analysis/
 * trajectory.c) against independent expectations:
 *   vacuum: with no aerodynamics the parabola, and the angular momentum
 *     and axis unchanged (closed form; also tests the impact search);
 *   R6: linearised with constant coefficients it is the arc-length linear
 *     theory with drag (the closed-form epicycle of the exact roots), the
 *     residual second order in the yaw; without the -C_D* term the linear
 *     theory is 20x further off (the negative control);
 *   R7: the cycle-averaged yaw along the ASAT-13 trajectory is the linear
 *     yaw of repose; a left-hand twist mirrors the flight;
 *   R8: the published ASAT-13 results (Khalil et al. 2009);
 *   a flight leaving the Mach table stops with an input error naming the
 *   Mach and the time reached. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <cjson/cJSON.h>
#include <gsl/gsl_errno.h>
#include "check.h"
#include "coning/projectile.h"
#include "util.h"

#define EX CONING_SOURCE_DIR "/examples/projectile/"

static const char *vehicle = "model: projectile_6dof\n"
                             "parameters:\n"
                             "  m: 43.0\n  d: 0.155\n  I_x: 0.144\n"
                             "  I_y: 1.216\n";

static int open_deck(tcase *t, const char *body)
{
  char text[8192];
  snprintf(text, sizeof text, "%s%s", vehicle, body);
  return tcase_open(t, text);
}

static double result(coning_summary *S, const char *name)
{
  const cJSON *r = cJSON_GetObjectItem(coning_summary_results(S), name);
  const cJSON *v = r ? cJSON_GetObjectItem(r, "value") : NULL;
  return v && cJSON_IsNumber(v) ? v->valuedouble : NAN;
}

/* run the case's analysis without files; S must be freed */
static int run_job(tcase *t, coning_summary **S)
{
  *S = coning_summary_alloc();
  coning_job job;
  memset(&job, 0, sizeof job);
  job.c = &t->c, job.summary = *S, job.nthreads = 1;
  return coning_job_run(&job, &t->err);
}

static void test_vacuum(void)
{
  /* every coefficient zero: the parabola X = V0 t, Z = V0 t - g t^2/2;
   * impact at T = 2 V0 sin(QE)/g, range V0^2 sin(2 QE)/g. Bar 1e-10: the
   * end is found by Newton to 1e-12 s on a run at rtol 1e-12 */
  tcase t;
  CHECK(open_deck(&t,
                  "  V0: 684.3\n  p: 1102.57\n  QE: 0.7679448708775\n"
                  "  C_D0: 0\n  C_La: 0\n  C_Ma: 0\n  C_Mq_Mad: 0\n"
                  "  C_Mpa: 0\n  rate_convention: qd/V\n"
                  "initial:\n  pitch_rate: 0.7\n  yaw_rate: -0.3\n"
                  "analysis: trajectory\n"
                  "run:\n  rtol: 1e-12\n  atol: 1e-12\n  dt_out: 0.37\n") == 0,
        "deck: %s", t.err.msg);
  coning_summary *S;
  CHECK_OK(run_job(&t, &S), &t.err);
  const double V0 = 684.3, qe = 0.7679448708775, g = 9.80665;
  CHECK_REL(result(S, "time_of_flight"), 2 * V0 * sin(qe) / g, 1e-10);
  CHECK_REL(result(S, "range"), V0 * V0 * sin(2 * qe) / g, 1e-10);
  CHECK_REL(result(S, "summit_altitude"), V0 * V0 * sin(qe) * sin(qe) / (2 * g),
            1e-6); /* sampled */
  CHECK_ABS(result(S, "drift"), 0.0, 1e-9);
  /* torque free: the spin is kept (bar: rtol-level drift) */
  CHECK_REL(result(S, "impact_spin"), 1102.57, 1e-10);
  coning_summary_free(S);
  tcase_close(&t);
}

/* ---- R6: against the linear theory with drag ---- */
typedef struct {
  const coning_projectile_params *p;
  void *ws;
  coning_bal_epicycle e, e0;
  double err, err0, ymax;
} r6_ctx;

static int r6_sample(double t, const double y[], size_t dim, void *vc)
{
  r6_ctx *c = vc;
  double out[CONING_P6_NOUT];
  (void)t, (void)dim;
  coning_model_projectile_6dof.output(t, y, c->p, c->ws, out);
  /* xi = right + i down = yaw_right - i yaw_up, at s = path/d */
  const double xr = out[CONING_P6_O_YAW_RIGHT], xi = -out[CONING_P6_O_YAW_UP];
  const double s = y[CONING_P6_S] / c->p->d;
  double lr, li;
  coning_bal_epicycle_eval(&c->e, s, &lr, &li);
  c->err = fmax(c->err, hypot(xr - lr, xi - li));
  coning_bal_epicycle_eval(&c->e0, s, &lr, &li);
  c->err0 = fmax(c->err0, hypot(xr - lr, xi - li));
  c->ymax = fmax(c->ymax, hypot(xr, xi));
  return 0;
}

static double r6_case(double wq, double *err0)
{
  /* the M107's Mach-2 coefficients held constant, C_Mq alone (so that the
   * linear theory keeps E, as the 6-DOF applies the damping to w_t), no
   * yaw drag, no Magnus force, no gravity, horizontal fire at sea level,
   * and C_lp = -C_D0 I_x/(m d^2): then p d/V stays constant while V
   * decays, and the arc-length equation has constant coefficients */
  const double m = 43.0, d = 0.155, Ix = 0.144;
  char body[2048];
  snprintf(body, sizeof body,
           "  V0: 684\n  twist: 20\n  QE: 0\n  g: 0\n"
           "  C_D0: 0.294\n  C_La: 2.453\n  C_Ma: 3.013\n  C_Mq: -7.65\n"
           "  C_Mpa: 0.194\n  C_lp: %.17g\n  rate_convention: qd/V\n"
           "initial:\n  pitch_rate: %.17g\n",
           -0.294 * Ix / (m * d * d), wq);
  tcase t;
  CHECK(open_deck(&t, body) == 0, "deck: %s", t.err.msg);
  const coning_projectile_params *p = t.c.p;
  /* the linear groups at the muzzle and the epicycle from xi = 0,
   * xi' = -i (d/V) w_pitch */
  double c[CONING_AERO_NCOEF];
  CHECK_OK(coning_aero_eval(&p->aero, NULL, 2.0, c), &t.err);
  const coning_bal_flight f = {p->rho0, 684.0, p->p0, 0.0, 0.0};
  coning_bal_groups g;
  coning_bal_groups_eval(&p->body, c, 1, &f, &g);
  r6_ctx x;
  memset(&x, 0, sizeof x);
  x.p = p;
  coning_bal_epicycle_init(&g, 0, 0, 0, -d / 684.0 * wq, &x.e, &t.err);
  coning_bal_groups g0 = g;
  g0.H += g0.CD_s; /* the seed's frozen-speed form: no -C_D* */
  coning_bal_epicycle_init(&g0, 0, 0, 0, -d / 684.0 * wq, &x.e0, &t.err);
  coning_integ_opts o;
  coning_integ_opts_default(&o);
  o.rtol = 1e-11, o.atol = 1e-12, o.t_end = 2.0, o.dt_out = 5e-4;
  coning_integ *w =
      coning_integ_alloc(&coning_model_projectile_6dof, p, &o, &t.err);
  x.ws = coning_integ_ws(w);
  double y0[CONING_P6_NSTATE], y1[CONING_P6_NSTATE];
  coning_model_projectile_6dof.init(p, y0, &t.err);
  CHECK_OK(coning_integ_run(w, y0, r6_sample, &x, y1, NULL, &t.err), &t.err);
  /* p d/V constant to rtol: the construction holds */
  const double e1n = sqrt(y1[9] * y1[9] + y1[10] * y1[10] + y1[11] * y1[11]);
  const double v1 = sqrt(y1[3] * y1[3] + y1[4] * y1[4] + y1[5] * y1[5]);
  const double p1 =
      (y1[6] * y1[9] + y1[7] * y1[10] + y1[8] * y1[11]) / e1n / Ix;
  CHECK_REL(p1 * d / v1, p->p0 * d / 684.0, 1e-9);
  coning_integ_free(w);
  tcase_close(&t);
  *err0 = x.err0 / x.ymax;
  return x.err / x.ymax;
}

static void test_linear(void)
{
  double n1, n2;
  const double e1 = r6_case(1.0, &n1), e2 = r6_case(0.5, &n2);
  /* docs/projectile.md sec. 10 (a python check made for the issue): 6.6e-4 at 1 rad/s (yaw 0.82 deg), 1.6e-4
   * at 0.5: bar 2e-3 and the ratio 4 +- 0.6 (the residual is the O(yaw^2)
   * nonlinearity of the 6-DOF, so it quarters when the yaw halves) */
  CHECK(e1 < 2e-3 && e1 > 1e-5, "6-DOF vs linear at 1 rad/s: %.3g", e1);
  CHECK(fabs(e1 / e2 - 4.0) < 0.6, "second order in the yaw: ratio %.3f",
        e1 / e2);
  /* without the drag term in H the linear theory is 1.4e-2 off */
  CHECK(n1 > 1e-2 && n1 > 10 * e1, "no-drag control: %.3g", n1);
}

/* ---- R7, R8: the ASAT-13 flight ---- */
static const char *asat = "  V0: 684.3\n  p: %s\n  QE: 44 deg\n"
                          "  aero: " EX "m107_aero.csv\n"
                          "  rate_convention: qd/V\n  mach_hold_above: 2.05\n"
                          "analysis: trajectory\n";

typedef struct {
  const coning_projectile_params *p;
  void *ws;
  size_t n, cap;
  double *v; /* t, yaw_right, repose_right, drift */
} r7_ctx;

static int r7_sample(double t, const double y[], size_t dim, void *vc)
{
  r7_ctx *c = vc;
  double out[CONING_P6_NOUT];
  (void)dim;
  if (y[CONING_P6_Z] < 0 && t > 1) return CONING_STOP;
  coning_model_projectile_6dof.output(t, y, c->p, c->ws, out);
  if (c->n == c->cap) {
    c->cap = c->cap ? 2 * c->cap : 4096;
    c->v = realloc(c->v, 4 * c->cap * sizeof *c->v);
  }
  double *r = c->v + 4 * c->n++;
  r[0] = t, r[1] = out[CONING_P6_O_YAW_RIGHT];
  r[2] = out[CONING_P6_O_REP_RIGHT], r[3] = out[CONING_P6_O_DRIFT];
  return 0;
}

static void test_repose(void)
{
  char body[2048];
  r7_ctx x[2];
  for (int k = 0; k < 2; k++) {
    snprintf(body, sizeof body, asat, k ? "-1102.57" : "1102.57");
    tcase t;
    CHECK(open_deck(&t, body) == 0, "deck: %s", t.err.msg);
    memset(&x[k], 0, sizeof x[k]);
    x[k].p = t.c.p;
    coning_integ_opts o;
    coning_integ_opts_default(&o);
    o.rtol = 1e-9, o.atol = 1e-10, o.t_end = 70.0, o.dt_out = 2e-3;
    coning_integ *w =
        coning_integ_alloc(&coning_model_projectile_6dof, t.c.p, &o, &t.err);
    x[k].ws = coning_integ_ws(w);
    double y0[CONING_P6_NSTATE];
    coning_model_projectile_6dof.init(t.c.p, y0, &t.err);
    CHECK_OK(coning_integ_run(w, y0, r7_sample, &x[k], NULL, NULL, &t.err),
             &t.err);
    coning_integ_free(w);
    tcase_close(&t);
  }
  /* the 6-DOF yaw right of the trajectory, averaged over +-0.5 s (the
   * epicycle's arms have periods of 0.05 and 0.3 s here), against the
   * linear yaw of repose P G/(M + iPT): bar 2 % where it exceeds 0.05
   * deg (docs/projectile.md sec. 11: measured <= 1.8 %; the rest is the G' and
   * damping forcing of the equation and the averaging window) */
  const double ts[] = {2, 10, 20, 32, 40, 50, 60};
  for (size_t j = 0; j < sizeof ts / sizeof *ts; j++) {
    double sy = 0, sr = 0;
    size_t n = 0;
    for (size_t i = 0; i < x[0].n; i++) {
      const double *r = x[0].v + 4 * i;
      if (fabs(r[0] - ts[j]) <= 0.5) sy += r[1], sr += r[2], n++;
    }
    sy /= n, sr /= n;
    CHECK(sr * 180 / M_PI > 0.05, "repose %.4f deg at %g s", sr * 180 / M_PI,
          ts[j]);
    CHECK(fabs(sy / sr - 1) < 0.02, "t = %g s: 6-DOF %.5f deg, repose %.5f",
          ts[j], sy * 180 / M_PI, sr * 180 / M_PI);
  }
  /* a left-hand twist: the mirror image, the drift to the left (bar: the
   * two runs differ only in the sign of the spin; rounding and step
   * choices alike, 1e-9) */
  const size_t n = x[0].n < x[1].n ? x[0].n : x[1].n;
  CHECK(n > 30000, "samples %zu", n);
  double dmax = 0, worst = 0;
  for (size_t i = 0; i < n; i += 97) {
    const double a = x[0].v[4 * i + 3], b = x[1].v[4 * i + 3];
    dmax = fmax(dmax, fabs(a));
    worst = fmax(worst, fabs(a + b));
  }
  CHECK(worst <= 1e-9 * dmax, "mirror drift: %.3g of %.3g m", worst, dmax);
  CHECK(x[0].v[4 * (n - 1) + 3] > 400.0, "drift right for right-hand spin");
  free(x[0].v);
  free(x[1].v);
}

static void test_asat(void)
{
  char body[2048];
  snprintf(body, sizeof body, asat, "1102.57");
  tcase t;
  CHECK(open_deck(&t, body) == 0, "deck: %s", t.err.msg);
  coning_summary *S;
  CHECK_OK(run_job(&t, &S), &t.err);
  /* published (ASAT-13 sec. 4.3): TOF 66.67 s, initial axial deceleration
   * 4.45 g; bars 1 % (the atmosphere, Earth rotation and yaw-dependent
   * Magnus are not stated: docs/projectile.md sec. 11) */
  CHECK_REL(result(S, "time_of_flight"), 66.67, 0.01);
  CHECK_REL(result(S, "decel_muzzle"), 4.45, 0.01);
  /* "nearly 31 s" and a maximum yaw of about 1.3 deg near 32 s read off
   * the paper's figure */
  const double ts = result(S, "summit_time"), ym = result(S, "yaw_max"),
               tm = result(S, "yaw_max_time");
  CHECK(ts > 30.0 && ts < 31.5, "summit at %g s", ts);
  CHECK(ym > 1.2 && ym < 1.4 && tm > 31 && tm < 33.5, "max yaw %g deg at %g s",
        ym, tm);
  /* a python 6-DOF made for the issue (scipy DOP853, the same equations):
   * TOF 66.437 s, range 17 777.3 m, drift 484.7 m, impact 329.1 m/s,
   * spin 809.0 rad/s. Bars 1e-4 relative (5e-4 for the drift): python
   * interpolates with scipy's PCHIP, coning with GSL's Steffen -- both
   * monotone cubic Hermite, with different knot slopes, which moves the
   * range by 0.7 m, the drift by 0.1 m (measured) */
  CHECK_REL(result(S, "time_of_flight"), 66.437, 1e-4);
  CHECK_REL(result(S, "range"), 17777.3, 1e-4);
  CHECK_REL(result(S, "drift"), 484.67, 5e-4);
  CHECK_REL(result(S, "impact_speed"), 329.1, 1e-3);
  CHECK_REL(result(S, "impact_spin"), 809.0, 1e-4);
  CHECK(result(S, "stable_throughout") == 1.0, "stable");
  coning_summary_free(S);
  tcase_close(&t);
}

/* the end at a given range, and a tabulated atmosphere (the ISA sampled
 * every 250 m) against the ISA itself */
static void test_range_and_atmosphere(void)
{
  char body[4096];
  snprintf(body, sizeof body, asat, "1102.57");
  strcat(body, "run:\n  range_max: 10000\n");
  tcase t;
  CHECK(open_deck(&t, body) == 0, "deck: %s", t.err.msg);
  coning_summary *S;
  CHECK_OK(run_job(&t, &S), &t.err);
  /* Newton on x(t) to 1e-12 s: the range to 1e-9 */
  CHECK_REL(result(S, "range"), 10000.0, 1e-9);
  CHECK(result(S, "t_reached") < 40 && result(S, "drift") > 0, "at 10 km");
  coning_summary_free(S);
  tcase_close(&t);

  char path[] = "/tmp/coning_atm_XXXXXX";
  int fd = mkstemp(path);
  FILE *f = fdopen(fd, "w");
  fputs("# ISA every 250 m\naltitude,rho,T\n", f);
  for (int i = 0; i <= 40; i++) {
    coning_air a;
    coning_isa(250.0 * i - 1000.0, &a);
    fprintf(f, "%.1f,%.17g,%.17g\n", 250.0 * i - 1000.0, a.rho, a.T);
  }
  fclose(f);
  double r[2];
  for (int k = 0; k < 2; k++) {
    /* the atmosphere line rides on the spin's: "p: 1102.57\n  atmosphere:" */
    char p_atm[256];
    snprintf(p_atm, sizeof p_atm, "1102.57%s%s", k ? "\n  atmosphere: " : "",
             k ? path : "");
    snprintf(body, sizeof body, asat, p_atm);
    CHECK(open_deck(&t, body) == 0, "deck %d: %s", k, t.err.msg);
    const coning_projectile_params *pp = t.c.p;
    CHECK(pp->atm.kind == (k ? CONING_ATMOS_TABLE : CONING_ATMOS_ISA),
          "atmosphere %d", k);
    CHECK_OK(run_job(&t, &S), &t.err);
    r[k] = result(S, "range");
    coning_summary_free(S);
    tcase_close(&t);
  }
  /* the table's interpolation error in rho is ~1e-6 relative (the
   * troposphere: atmosphere_test), which moves the range by less than
   * that: bar 1e-5 */
  CHECK_REL(r[1], r[0], 1e-5);
  CHECK(r[1] != r[0], "the table was used");
  unlink(path);
}

static void test_table_exit(void)
{
  /* a table from Mach 0.85 up: the M107 slows to Mach 0.79 near the
   * summit, so the flight leaves it (the refusal names the Mach and the
   * time; the trajectory up to there is kept) */
  char path[] = "/tmp/coning_prj_XXXXXX";
  int fd = mkstemp(path);
  CHECK(fd >= 0, "mkstemp");
  FILE *f = fdopen(fd, "w");
  fputs("mach,CD0,CLa,CMa,CMq_CMad,CMpa\n"
        "0.85,0.15,1.65,3.8,-3.0,-0.1\n"
        "1.2,0.37,1.96,3.42,-7.9,0.176\n"
        "2.1,0.29,2.45,3.0,-7.65,0.194\n",
        f);
  fclose(f);
  char body[2048];
  snprintf(body, sizeof body,
           "  V0: 684.3\n  p: 1102.57\n  QE: 44 deg\n  aero: %s\n"
           "  rate_convention: qd/V\nanalysis: trajectory\n",
           path);
  tcase t;
  CHECK(open_deck(&t, body) == 0, "deck: %s", t.err.msg);
  coning_summary *S;
  int rc = run_job(&t, &S);
  CHECK(rc == CONING_ENUMERIC && strstr(t.err.msg, "parameters.aero") &&
            strstr(t.err.msg, "covers Mach 0.85..2.1; the flight reaches "
                              "Mach 0.85 at t = 2") &&
            strstr(t.err.msg, "trajectory kept to t = "),
        "table exit: rc %d: %s", rc, t.err.msg);
  const double tr = result(S, "t_reached");
  CHECK(tr > 15 && tr < 30, "left the table at %g s", tr);
  coning_summary_free(S);
  tcase_close(&t);
  /* above the table at the muzzle: refused before anything runs */
  snprintf(body, sizeof body,
           "  V0: 684.3\n  p: 1102.57\n  QE: 44 deg\n  aero: %s\n"
           "  rate_convention: qd/V\n",
           EX "m107_aero.csv");
  CHECK(open_deck(&t, body) != 0 &&
            strstr(t.err.msg, "parameters.aero: the aerodynamic table") &&
            strstr(t.err.msg, "covers Mach 0.01..2; the flight reaches Mach "
                              "2.0109 at t = 0 s"),
        "muzzle outside: %s", t.err.msg);
  tcase_close(&t);
  unlink(path);
}

int main(void)
{
  gsl_set_error_handler_off();
  test_vacuum();
  test_linear();
  test_repose();
  test_asat();
  test_range_and_atmosphere();
  test_table_exit();
  return check_report("projectile_6dof_test");
}
