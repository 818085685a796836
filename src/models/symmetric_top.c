/* symmetric_top.c: a torque-free axisymmetric rigid body (transverse
 * inertia A, axial C) with an optional sampled-data nutation damper: every
 * T_s the transverse body rates are sampled and the torque -k (w1, w2, 0)
 * is held until the next sample (a zero-order hold, the pattern of 002
 * Eq. 14). Euler's equations in body axes (Hughes ch. 9):
 *   A w1' = (A - C) w3 w2 + T1,  A w2' = (C - A) w3 w1 + T2,  C w3' = 0.
 * Without the damper the transverse rate w1 + i w2 turns at
 * lambda = (C - A) w3 / A and keeps its magnitude; with it, over one
 * sample interval h it is multiplied by
 *   g = e^{i lambda h} - (k / (i lambda A)) (e^{i lambda h} - 1)
 * (the first interval, before any sample, by e^{i lambda h}), which is
 * exp(-k h / A) to first order in lambda h. The walk-through model of
 * docs/dev/adding-a-model.md: a parameter table, a derived value, outputs,
 * and a workspace holding the controller's state. */
#include <math.h>
#include <stdlib.h>
#include "coning/model.h"

typedef struct {
  double A, C, w3; /* transverse and axial inertia (kg m^2), spin (rad/s) */
  double k, T_s;   /* damper gain (N m s/rad), sample interval (s) */
  double cone0;    /* initial angle between H and the symmetry axis (rad) */
  double lambda;   /* derived: body nutation frequency (C - A) w3 / A */
  double tau;      /* derived: damping time constant A / k (s) */
} top_params;

/* What a run changes: the held torque and the sample clock. */
typedef struct {
  double t0;   /* the run's start: samples at t0 + n T_s, n >= 1 */
  double T[2]; /* held transverse torque, N m */
} top_ws;

enum { O_CONE, O_WT, O_W1, O_W3, O_TT, NOUT };

static const coning_param params[] = {
    CONING_PARAM_REAL(CONING_SEC_PARAM, top_params, A, "A", "kg m^2", NAN, 0,
                      INFINITY, CONING_F_GT_MIN, "transverse inertia A"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, top_params, C, "C", "kg m^2", NAN, 0,
                      INFINITY, CONING_F_GT_MIN, "axial inertia C"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, top_params, w3, "w3", "rad/s", NAN,
                      -INFINITY, INFINITY, CONING_F_NONZERO,
                      "spin rate w3 about the symmetry axis"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, top_params, k, "k", "N m s/rad", 0, 0,
                      INFINITY, 0, "damper gain k (0: no damper)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, top_params, T_s, "T_s", "s", 0, 0,
                      INFINITY, 0, "damper sample interval T_s"),
    CONING_PARAM_REAL(CONING_SEC_INITIAL, top_params, cone0, "cone", "rad", 0,
                      0, 1.5, 0, "initial angle between H and the axis"),
};

static const coning_quantity derived[] = {
    CONING_DERIVED(top_params, lambda, "lambda", "rad/s",
                   "body nutation frequency (C - A) w3 / A"),
    CONING_DERIVED(top_params, tau, "tau", "s",
                   "damping time constant A / k (inf: no damper)"),
};

static const coning_quantity outputs[] = {
    CONING_OUTPUT_DISP("cone", "rad", "deg", 180.0 / M_PI,
                       "angle between H and the symmetry axis"),
    CONING_OUTPUT("w_t", "rad/s", "transverse rate |w1 + i w2|"),
    CONING_OUTPUT("w1", "rad/s", "body rate w1"),
    CONING_OUTPUT("w3", "rad/s", "body rate w3"),
    CONING_OUTPUT("T_t", "N m", "held damper torque |T1 + i T2|"),
};
_Static_assert(CONING_COUNT(outputs) == NOUT, "one row per output");

static int derive(void *vp, const coning_derive_ctx *ctx, coning_err *err)
{
  top_params *p = vp;
  (void)ctx; /* reads no files */
  if (p->C > 2 * p->A)
    return coning_errk(err, CONING_EINPUT, "parameters.C",
                       "%g kg m^2 exceeds 2 A = %g kg m^2: no rigid body has "
                       "these inertias",
                       p->C, 2 * p->A);
  if (p->k > 0 && !(p->T_s > 0))
    return coning_errk(err, CONING_EINPUT, "parameters.T_s",
                       "the damper (k > 0) needs a sample interval T_s > 0");
  p->lambda = (p->C - p->A) * p->w3 / p->A;
  p->tau = p->k > 0 ? p->A / p->k : INFINITY;
  return CONING_OK;
}

static void *ws_alloc(const void *p, coning_err *err)
{
  (void)p;
  top_ws *w = calloc(1, sizeof *w);
  if (!w) coning_errf(err, CONING_ENOMEM, "symmetric_top: out of memory");
  return w;
}

static void ws_free(void *ws)
{
  free(ws);
}

static void reset(const void *p, void *ws, double t0)
{
  top_ws *w = ws;
  (void)p;
  w->t0 = t0;
  w->T[0] = w->T[1] = 0.0; /* nothing sampled yet */
}

static int init(const void *vp, double y0[], coning_err *err)
{
  const top_params *p = vp;
  (void)err;
  /* H = (A w1, 0, C w3) at the angle cone0 from the axis */
  y0[0] = p->C * p->w3 * tan(p->cone0) / p->A;
  y0[1] = 0.0;
  y0[2] = p->w3;
  return CONING_OK;
}

static int rhs(double t, const double y[], double f[], const void *vp, void *ws)
{
  const top_params *p = vp;
  const top_ws *w = ws;
  (void)t;
  f[0] = ((p->A - p->C) * y[2] * y[1] + w->T[0]) / p->A;
  f[1] = ((p->C - p->A) * y[2] * y[0] + w->T[1]) / p->A;
  f[2] = 0.0;
  return coning_rhs_status(f, 3);
}

static void output(double t, const double y[], const void *vp, void *ws,
                   double out[])
{
  const top_params *p = vp;
  const top_ws *w = ws;
  (void)t;
  const double wt = hypot(y[0], y[1]);
  out[O_CONE] = atan2(p->A * wt, fabs(p->C * y[2]));
  out[O_WT] = wt;
  out[O_W1] = y[0];
  out[O_W3] = y[2];
  out[O_TT] = hypot(w->T[0], w->T[1]);
}

static const char *state_name(const void *p, size_t i)
{
  static const char *const names[] = {"w1", "w2", "w3"};
  (void)p;
  return i < 3 ? names[i] : NULL;
}

/* The next sample after t (INFINITY without the damper). */
static double next_event(const void *vp, const void *ws, double t)
{
  const top_params *p = vp;
  const top_ws *w = ws;
  if (!(p->k > 0)) return INFINITY;
  double ts = w->t0 + (floor((t - w->t0) / p->T_s) + 1.0) * p->T_s;
  if (ts <= t + 1e-9 * p->T_s) ts += p->T_s; /* t itself, rounded */
  return ts;
}

/* A sample: hold the torque for the transverse rates now. */
static int apply_event(const void *vp, void *ws, double t, double y[],
                       coning_err *err)
{
  const top_params *p = vp;
  top_ws *w = ws;
  (void)t, (void)err;
  w->T[0] = -p->k * y[0];
  w->T[1] = -p->k * y[1];
  return CONING_OK;
}

static const int plot_outputs[] = {O_CONE, O_WT, O_W1, O_TT, -1};

const coning_model coning_model_symmetric_top = {
    .name = "symmetric_top",
    .cite = "Euler's equations (Hughes ch. 9); zero-order hold as 002 Eq. (14)",
    .doc = "torque-free axisymmetric body with a sampled-data nutation damper",
    .params = params,
    .nparams = CONING_COUNT(params),
    .derived = derived,
    .nderived = CONING_COUNT(derived),
    .outputs = outputs,
    .noutputs = NOUT,
    .params_size = sizeof(top_params),
    .nstate = 3,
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
    .phase_output = O_W1,
    .plot_outputs = plot_outputs,
};
