/* tests/integrate_test.c -- the GSL odeiv2 loop: samples, methods, events,
 * failures. Test models are defined here, on the coning_model table. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "check.h"
#include "coning/coning.h"

/* y'' = -w^2 y: exact y = cos(w t), y' = -w sin(w t). */
typedef struct {
  double w, t_event, kick;
} osc_p;
/* the workspace: run-time state of the events (how many kicks were given) */
typedef struct {
  int fired, resets;
  double t0;
} osc_ws;

static size_t osc_dim(const void *p)
{
  (void)p;
  return 2;
}
static int osc_rhs(double t, const double y[], double f[], const void *vp,
                   void *ws)
{
  const osc_p *p = vp;
  (void)t, (void)ws;
  f[0] = y[1];
  f[1] = -p->w * p->w * y[0];
  return GSL_SUCCESS;
}
static int osc_jac(double t, const double y[], double *J, double dfdt[],
                   const void *vp, void *ws)
{
  const osc_p *p = vp;
  (void)t, (void)y, (void)ws;
  J[0] = 0, J[1] = 1, J[2] = -p->w * p->w, J[3] = 0;
  dfdt[0] = dfdt[1] = 0;
  return GSL_SUCCESS;
}
static int osc_init(const void *p, double y[], coning_err *e)
{
  (void)p, (void)e;
  y[0] = 1, y[1] = 0;
  return 0;
}
static void osc_out(double t, const double y[], const void *p, void *ws,
                    double o[])
{
  (void)t, (void)p, (void)ws;
  o[0] = y[0];
}
static void *osc_ws_alloc(const void *p, coning_err *e)
{
  (void)p, (void)e;
  return calloc(1, sizeof(osc_ws));
}
static void osc_ws_free(void *ws)
{
  free(ws);
}
static void osc_reset(const void *p, void *vw, double t0)
{
  osc_ws *w = vw;
  (void)p;
  w->fired = 0, w->resets++, w->t0 = t0;
}
/* one event: a velocity kick at t_event, counted in the workspace */
static double osc_next(const void *vp, const void *ws, double t)
{
  const osc_p *p = vp;
  (void)ws;
  return p->t_event > t ? p->t_event : INFINITY;
}
static int osc_apply(const void *vp, void *vw, double t, double y[],
                     coning_err *e)
{
  const osc_p *p = vp;
  osc_ws *w = vw;
  (void)t, (void)e;
  y[1] += p->kick;
  w->fired++;
  return 0;
}
static const coning_quantity osc_outs[] = {CONING_OUTPUT("y", "1", "y")};
static coning_model osc = {.name = "osc",
                           .outputs = osc_outs,
                           .noutputs = 1,
                           .params_size = sizeof(osc_p),
                           .dim = osc_dim,
                           .init = osc_init,
                           .rhs = osc_rhs,
                           .output = osc_out,
                           .cone_output = -1,
                           .phase_output = -1};

typedef struct {
  double w, worst, t_last;
  size_t n;
  int check_exact;
} acc;

static int cb(double t, const double y[], size_t dim, void *va)
{
  acc *a = va;
  (void)dim;
  if (a->check_exact) {
    a->worst = fmax(a->worst, fabs(y[0] - cos(a->w * t)));
    a->worst = fmax(a->worst, fabs(y[1] + a->w * sin(a->w * t)));
  }
  if (a->n && !(t > a->t_last)) a->worst = INFINITY; /* monotone times */
  a->t_last = t;
  a->n++;
  return 0;
}

/* Every method reaches the exact solution at every sample; samples inside
 * steps are as accurate as the steps (extra RK step or Hermite). Bars are
 * per method: the explicit 8th/5th/4th-order ones at rtol 1e-10 reach
 * ~1e-9 after 30 periods; the low-order and implicit ones get rtol 1e-8. */
static void test_methods(void)
{
  static const struct {
    const char *m;
    double rtol, bar;
  } ms[] = {{"dop853", 1e-10, 1e-8}, {"auto", 1e-10, 1e-8},
            {"rk8pd", 1e-10, 1e-8},  {"rkf45", 1e-10, 1e-7},
            {"rkck", 1e-10, 1e-7},   {"rk4", 1e-10, 1e-6},
            {"rk2", 1e-9, 1e-5},     {"msadams", 1e-10, 1e-6},
            {"rk4imp", 1e-10, 1e-7}, {"rk2imp", 1e-8, 1e-4},
            {"rk1imp", 1e-6, 1e-1},  {"bsimp", 1e-10, 1e-7},
            {"msbdf", 1e-9, 1e-4}};
  for (size_t k = 0; k < sizeof ms / sizeof ms[0]; k++) {
    for (int with_jac = 0; with_jac < 2; with_jac++) {
      osc_p p = {2.385, INFINITY, 0};
      osc.jac = with_jac ? osc_jac : NULL;
      coning_integ_opts o;
      coning_integ_opts_default(&o);
      o.method = ms[k].m, o.rtol = ms[k].rtol, o.atol = ms[k].rtol * 1e-2;
      o.t_end = 30 * 2 * M_PI / p.w, o.dt_out = 0.0137;
      coning_err err;
      coning_integ *w = coning_integ_alloc(&osc, &p, &o, &err);
      CHECK(w != NULL, "%s: %s", ms[k].m, err.msg);
      if (!w) continue;
      double y0[2] = {1, 0}, y1[2];
      acc a = {p.w, 0, 0, 0, 1};
      coning_integ_stats st;
      CHECK_OK(coning_integ_run(w, y0, cb, &a, y1, &st, &err), &err);
      CHECK(a.worst < ms[k].bar, "%s (jac %d): worst error %.3g > %.3g",
            ms[k].m, with_jac, a.worst, ms[k].bar);
      size_t want = (size_t)floor(o.t_end / o.dt_out + 1e-9) + 2; /* + t_end */
      CHECK(a.n == want || a.n == want - 1, "%s: %zu samples, want %zu",
            ms[k].m, a.n, want);
      CHECK(st.nfev > 0 && st.steps > 0, "%s: stats", ms[k].m);
      if (coning_integ_method_stiff(ms[k].m) && !with_jac)
        CHECK(st.njev > 0, "%s: no Jacobian evaluations", ms[k].m);
      /* reuse of the workspace gives the same answer */
      acc b = {p.w, 0, 0, 0, 1};
      double y2[2];
      CHECK_OK(coning_integ_run(w, y0, cb, &b, y2, NULL, &err), &err);
      CHECK(y2[0] == y1[0] && y2[1] == y1[1], "%s: rerun differs", ms[k].m);
      coning_integ_free(w);
    }
  }
  osc.jac = NULL;
}

/* Samples do not constrain the step: the step count with dt_out = 1e-3 is
 * the same as with no samples at all. With dop853 they cost at most the 3
 * evaluations of the continuous extension per step. */
static void test_samples_free(void)
{
  osc_p p = {2.385, INFINITY, 0};
  static const char *const meth[] = {"dop853", "rk8pd"};
  coning_integ_opts o;
  coning_integ_opts_default(&o);
  o.t_end = 20;
  coning_err err;
  for (int m = 0; m < 2; m++) {
    unsigned long steps[2], nfev[2];
    o.method = meth[m];
    for (int k = 0; k < 2; k++) {
      o.dt_out = k ? 1e-3 : o.t_end;
      coning_integ *w = coning_integ_alloc(&osc, &p, &o, &err);
      double y0[2] = {1, 0};
      acc a = {p.w, 0, 0, 0, 1};
      coning_integ_stats st;
      CHECK_OK(coning_integ_run(w, y0, cb, &a, NULL, &st, &err), &err);
      steps[k] = st.steps, nfev[k] = st.nfev;
      CHECK(a.worst < 1e-8, "%s: dense samples error %.3g", meth[m], a.worst);
      CHECK(!strcmp(st.method, meth[m]), "method used %s", st.method);
      coning_integ_free(w);
    }
    CHECK(steps[0] == steps[1], "%s: steps %lu vs %lu", meth[m], steps[0],
          steps[1]);
    if (m == 0)
      CHECK(nfev[1] <= nfev[0] + 3 * steps[1],
            "dop853: %lu evaluations with samples, %lu without (%lu steps)",
            nfev[1], nfev[0], steps[1]);
  }
  o.method = "auto";
  /* h_max does constrain it */
  o.hmax = 0.01, o.dt_out = 1;
  coning_integ *w = coning_integ_alloc(&osc, &p, &o, &err);
  double y0[2] = {1, 0};
  coning_integ_stats st;
  CHECK_OK(coning_integ_run(w, y0, NULL, NULL, NULL, &st, &err), &err);
  CHECK(st.steps >= 2000, "h_max ignored: %lu steps", st.steps);
  coning_integ_free(w);
}

/* An event is stepped to exactly and applied: a kick dv at t_e changes
 * the solution to cos(wt) + (dv/w) sin(w (t - t_e)) after t_e. */
static void test_events(void)
{
  osc_p p = {2.385, 3.3, 0.7};
  osc.next_event = osc_next, osc.apply_event = osc_apply;
  osc.ws_alloc = osc_ws_alloc, osc.ws_free = osc_ws_free;
  osc.reset = osc_reset;
  coning_integ_opts o;
  coning_integ_opts_default(&o);
  o.t_end = 10, o.dt_out = 0.5;
  coning_err err;
  coning_integ *w = coning_integ_alloc(&osc, &p, &o, &err);
  double y0[2] = {1, 0}, y1[2];
  coning_integ_stats st;
  CHECK_OK(coning_integ_run(w, y0, NULL, NULL, y1, &st, &err), &err);
  double want = cos(p.w * 10) + p.kick / p.w * sin(p.w * (10 - 3.3));
  CHECK_ABS(y1[0], want, 1e-8);
  const osc_ws *ws = coning_integ_ws(w);
  CHECK(ws && ws->fired == 1 && st.nevents == 1, "events %d",
        ws ? ws->fired : -1);
  /* the event state is the run's: a second run is reset at its t0 and
   * gives the same kick again (the parameters are not touched) */
  CHECK_OK(coning_integ_run(w, y0, NULL, NULL, y1, &st, &err), &err);
  CHECK_ABS(y1[0], want, 1e-8);
  CHECK(ws->fired == 1 && ws->resets == 2 && ws->t0 == o.t0,
        "rerun: fired %d resets %d", ws->fired, ws->resets);
  /* the same for a workspace outside an integrator */
  void *w2 = NULL;
  CHECK_OK(coning_model_ws_alloc(&osc, &p, &w2, &err), &err);
  CHECK(w2 && ((osc_ws *)w2)->resets == 1, "ws_alloc resets once");
  coning_model_ws_free(&osc, w2);
  /* new parameters: the workspace is rebuilt, the kick is the new one */
  osc_p p2 = p;
  p2.kick = -0.3;
  CHECK_OK(coning_integ_set_params(w, &p2, &err), &err);
  CHECK_OK(coning_integ_run(w, y0, NULL, NULL, y1, &st, &err), &err);
  CHECK_ABS(y1[0], cos(p.w * 10) + p2.kick / p.w * sin(p.w * (10 - 3.3)), 1e-8);
  coning_integ_free(w);
  osc.next_event = NULL, osc.apply_event = NULL;
  osc.ws_alloc = NULL, osc.ws_free = NULL, osc.reset = NULL;
}

/* y' = y^2, y(0) = 1 blows up at t = 1: the failure names the time (just
 * below 1) and the state, and keeps the last good state. */
static int blow_rhs(double t, const double y[], double f[], const void *p,
                    void *ws)
{
  (void)t, (void)p, (void)ws;
  f[0] = y[0] * y[0];
  return isfinite(f[0]) ? GSL_SUCCESS : GSL_EBADFUNC;
}
static size_t one(const void *p)
{
  (void)p;
  return 1;
}
static const char *blow_name(const void *p, size_t i)
{
  (void)p, (void)i;
  return "x";
}
static void test_failure(void)
{
  coning_model blow = {
      .name = "blow", .dim = one, .rhs = blow_rhs, .state_name = blow_name};
  coning_integ_opts o;
  coning_integ_opts_default(&o);
  o.t_end = 2;
  coning_err err;
  static const char *const meth[] = {"dop853", "rk8pd"};
  for (int m = 0; m < 2; m++) {
    o.method = meth[m];
    coning_integ *w = coning_integ_alloc(&blow, NULL, &o, &err);
    double y0[1] = {1}, y1[1];
    coning_integ_stats st;
    int rc = coning_integ_run(w, y0, NULL, NULL, y1, &st, &err);
    CHECK(rc == CONING_ENUMERIC, "%s: rc %d", meth[m], rc);
    CHECK(strstr(err.msg, "numerical failure at t = ") && strstr(err.msg, "x="),
          "%s: msg: %s", meth[m], err.msg);
    CHECK(st.t > 0.99 && st.t <= 1.0 + 1e-9 && y1[0] > 100, "%s: t %.17g y %g",
          meth[m], st.t, y1[0]);
    coning_integ_free(w);
  }
  o.method = "auto";
  /* bad options */
  o.t_end = -1;
  CHECK(coning_integ_alloc(&blow, NULL, &o, &err) == NULL &&
            err.code == CONING_EINPUT,
        "t_end < t0 accepted");
  o.t_end = 1, o.method = "euler";
  CHECK(coning_integ_alloc(&blow, NULL, &o, &err) == NULL &&
            strstr(err.msg, "unknown integration method"),
        "unknown method accepted");
  /* a largest step below the spacing of doubles at t_end never moved the
   * clock: the run spun at 0 % forever (issue 16); 1e-300 s is below it at
   * 300 s, and so is 1e-14 s (ulp(300) = 5.7e-14) */
  o.method = "rk8pd";
  o.t_end = 300;
  const double hmax[] = {1e-300, 1e-14};
  for (int k = 0; k < 2; k++) {
    o.hmax = hmax[k];
    CHECK(coning_integ_alloc(&blow, NULL, &o, &err) == NULL &&
              err.code == CONING_EINPUT && strstr(err.msg, "t + h_max == t"),
          "h_max %g accepted: %s", hmax[k], err.msg);
  }
  o.hmax = 1e-10; /* resolvable, but 3e12 steps */
  CHECK(coning_integ_alloc(&blow, NULL, &o, &err) == NULL &&
            strstr(err.msg, "too many steps"),
        "h_max 1e-10 over 300 s accepted: %s", err.msg);
  o.hmax = 1e-6; /* 3e8 steps: allowed */
  coning_integ *w = coning_integ_alloc(&blow, NULL, &o, &err);
  CHECK(w != NULL, "h_max 1e-6: %s", err.msg);
  coning_integ_free(w);
}

/* auto: the model's integ_method if it names one, else dop853. */
static void test_auto(void)
{
  osc_p p = {2.385, INFINITY, 0};
  coning_integ_opts o;
  coning_integ_opts_default(&o);
  CHECK(!strcmp(o.method, "auto"), "default method %s", o.method);
  CHECK(coning_integ_method_known("auto") &&
            coning_integ_method_known("dop853"),
        "auto/dop853 unknown");
  CHECK(strstr(coning_integ_methods(), "auto|dop853|rk8pd") != NULL,
        "methods: %s", coning_integ_methods());
  o.t_end = 1, o.dt_out = 0.1;
  coning_err err;
  static const char *const want[] = {"dop853", "rkck"};
  for (int k = 0; k < 2; k++) {
    osc.integ_method = k ? "rkck" : NULL;
    coning_integ *w = coning_integ_alloc(&osc, &p, &o, &err);
    double y0[2] = {1, 0};
    coning_integ_stats st;
    CHECK_OK(coning_integ_run(w, y0, NULL, NULL, NULL, &st, &err), &err);
    CHECK(!strcmp(st.method, want[k]), "auto resolved to %s, want %s",
          st.method, want[k]);
    coning_integ_free(w);
  }
  osc.integ_method = NULL;
  /* a model's bad choice is reported like a deck's */
  osc.integ_method = "rk45";
  CHECK(coning_integ_alloc(&osc, &p, &o, &err) == NULL &&
            strstr(err.msg, "unknown integration method \"rk45\""),
        "bad model method: %s", err.msg);
  osc.integ_method = NULL;
}

int main(void)
{
  coning_init();
  test_methods();
  test_auto();
  test_samples_free();
  test_events();
  test_failure();
  return check_report("integrate_test");
}
