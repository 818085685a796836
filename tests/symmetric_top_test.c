/* tests/symmetric_top_test.c -- the walk-through model of
 * docs/dev/adding-a-model.md against its closed forms: the torque-free
 * nutation frequency lambda = (C - A) w3 / A, the sampled damper's exact
 * per-sample factor g (src/models/symmetric_top.c header), the workspace
 * reset at the start of every run, and its input checks. */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include "check.h"
#include "util.h"

/* A = 100, C = 150 kg m^2, w3 = 2 rad/s: lambda = 1 rad/s */
static const char *deck(char *buf, size_t len, double C, double k, double T_s)
{
  snprintf(buf, len,
           "model: symmetric_top\n"
           "parameters: {A: 100, C: %g, w3: 2, k: %g, T_s: %g}\n"
           "initial: {cone: \"2 deg\"}\n"
           "analysis: simulate\n",
           C, k, T_s);
  return buf;
}

static void opts(coning_integ_opts *o, double t_end, double dt_out)
{
  coning_integ_opts_default(o);
  o->rtol = 1e-11, o->atol = 1e-14, o->t_end = t_end, o->dt_out = dt_out;
}

/* No damper: w1 oscillates at |lambda| = 1 rad/s with constant |w_t|.
 * Tolerance: the period from ~30 interpolated zero crossings sampled every
 * 0.01 s (linear interpolation error ~ (0.01 lambda)^2 / 8 of a sample per
 * crossing, mostly cancelling between first and last), 1e-6 relative; the
 * magnitude is conserved to the integrator's rtol 1e-11 (1e-9 allowed). */
static void test_free(void)
{
  tcase t;
  char b[256];
  CHECK_OK(tcase_open(&t, deck(b, sizeof b, 150, 0, 0)), &t.err);
  coning_integ_opts o;
  opts(&o, 200, 0.01);
  tseries s;
  CHECK_OK(tcase_integrate(&t, &o, &s, NULL, NULL), &t.err);
  size_t nc;
  const double T = tperiod(&s, tcol(t.c.model, "w1"), &nc);
  CHECK(nc > 20, "%zu crossings", nc);
  CHECK_REL(T, 2 * M_PI / 1.0, 1e-6); /* the period 2 pi / lambda */
  const size_t cw = tcol(t.c.model, "w_t");
  double lo = INFINITY, hi = -INFINITY;
  for (size_t i = 0; i < s.n; i++)
    lo = fmin(lo, s.v[i * s.w + cw]), hi = fmax(hi, s.v[i * s.w + cw]);
  CHECK(hi - lo < 1e-9 * hi, "|w_t| constant: %g .. %g", lo, hi);
  free(s.v);
  tcase_close(&t);
}

/* The damper: N sample intervals of h, the first undamped (nothing sampled
 * yet), then N - 1 multiplications by
 *   g = e^{i lambda h} - (k / (i lambda A)) (e^{i lambda h} - 1),
 * the exact solution of A z' = i lambda A z + T over an interval with T
 * held. The integrator stops at every sample (an event), so only its
 * tolerance separates the two: rtol 1e-11 over 400 intervals, 1e-8
 * allowed. Running the same integrator again from the same state gives the
 * same end state: reset() cleared the held torque at t0 (without it the
 * second run would start with the first run's last torque). */
static void test_damped(void)
{
  tcase t;
  char b[256];
  const double A = 100, lambda = 1, k = 5, h = 0.05;
  const int N = 400;
  CHECK_OK(tcase_open(&t, deck(b, sizeof b, 150, k, h)), &t.err);
  const coning_model *m = t.c.model;
  double y0[3], y1[3], y2[3];
  CHECK_OK(m->init(t.c.p, y0, &t.err), &t.err);
  coning_integ_opts o;
  opts(&o, N * h, 0);
  coning_integ *w = coning_integ_alloc(m, t.c.p, &o, &t.err);
  CHECK(w != NULL, "integ_alloc: %s", t.err.msg);
  if (w) {
    CHECK_OK(coning_integ_run(w, y0, NULL, NULL, y1, NULL, &t.err), &t.err);
    const double complex e = cexp(I * lambda * h);
    const double complex g = e - (k / (I * lambda * A)) * (e - 1);
    const double want = hypot(y0[0], y0[1]) * pow(cabs(g), N - 1);
    CHECK_REL(hypot(y1[0], y1[1]), want, 1e-8); /* after N samples */
    /* and the continuous limit exp(-k t / A), to first order in lambda h */
    CHECK_REL(hypot(y1[0], y1[1]),
              hypot(y0[0], y0[1]) * exp(-k * (N - 1) * h / A), 1e-2);
    CHECK_OK(coning_integ_run(w, y0, NULL, NULL, y2, NULL, &t.err), &t.err);
    CHECK(y2[0] == y1[0] && y2[1] == y1[1], "second run differs: reset");
  }
  coning_integ_free(w);
  tcase_close(&t);
}

static void test_checks(void)
{
  tcase t;
  char b[256];
  CHECK(tcase_open(&t, deck(b, sizeof b, 250, 0, 0)) != 0 &&
            t.err.code == CONING_EINPUT && !strcmp(t.err.key, "parameters.C") &&
            t.err.line == 2,
        "C > 2A refused at parameters.C: %s", t.err.msg);
  tcase_close(&t);
  CHECK(tcase_open(&t, deck(b, sizeof b, 150, 5, 0)) != 0 &&
            !strcmp(t.err.key, "parameters.T_s"),
        "k > 0 without T_s refused: %s", t.err.msg);
  tcase_close(&t);
}

int main(void)
{
  coning_init();
  test_free();
  test_damped();
  test_checks();
  return check_report("symmetric_top_test");
}
