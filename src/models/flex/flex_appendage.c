/* flex_appendage.c: the model `flex_appendage`, one appendage of seed 002
 * vibrating on a fixed base. The appendage itself (object, modal integrals,
 * generator, file format) is appendage*.c. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "coning/appendage.h"
#include "coning/linalg.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* ---- the model `flex_appendage`: fixed-base vibration ---------------------
 * 002 Eq. (7) with the platform held (theta = 0), F = 0 and lambda = 0:
 *   eta_k'' + 2 delta_k sigma_k eta_k' + sigma_k^2 eta_k = 0,
 * state [eta_1 .. eta_N, eta_1' .. eta_N']. With Phi^T M Phi = E the
 * appendage's energy is E = 1/2 sum_k (eta_k'^2 + sigma_k^2 eta_k^2). */

#define FP coning_appendage_fixed_params

static const coning_param fixed_params[] = {
    CONING_PARAM_STR(
        CONING_SEC_PARAM, FP, src, "appendage", CONING_F_PATH, NULL,
        "appendage data: a modal-data file (docs/appendage-format.md, relative "
        "to the deck's directory) or builtin:baseline (default) / "
        "builtin:calibrated / "
        "builtin:particle:MU:R3:SIGMA"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, FP, delta_set, "delta", "1", NAN, 0, 1,
        CONING_F_DERIVED_OK,
        "override of every modal damping ratio delta_k (002 Eq. 7; default: "
        "the data's)"),
    CONING_PARAM_VEC(
        CONING_SEC_INITIAL, FP, eta0, eta0_n, "eta", "1", -INFINITY, INFINITY,
        0, "initial modal coordinates eta_k, SI (sqrt(kg) m; Phi^T M Phi = E)"),
    CONING_PARAM_VEC(CONING_SEC_INITIAL, FP, deta0, deta0_n, "deta", "1",
                     -INFINITY, INFINITY, 0,
                     "initial modal rates eta_k', SI (sqrt(kg) m/s)"),
};

static const coning_quantity fixed_derived[] = {
    CONING_DERIVED(FP, nmodes_d, "nmodes", "1", "retained modes N"),
    CONING_DERIVED(FP, E0, "E0", "J", "initial energy"),
};

enum {
  FO_U1,
  FO_U2,
  FO_U3,
  FO_B1,
  FO_B2,
  FO_B3,
  FO_E,
  FO_ETA1,
  FO_ETA2,
  FO_ETA3,
  FO_N
};
static const coning_quantity fixed_outputs[] = {
    CONING_OUTPUT("tip_u1", "m", "pointing sub-body translation u1"),
    CONING_OUTPUT("tip_u2", "m", "pointing sub-body translation u2"),
    CONING_OUTPUT("tip_u3", "m", "pointing sub-body translation u3"),
    CONING_OUTPUT_DISP("tip_beta1", "rad", "deg", 180.0 / M_PI,
                       "pointing sub-body rotation beta1"),
    CONING_OUTPUT_DISP("tip_beta2", "rad", "deg", 180.0 / M_PI,
                       "pointing sub-body rotation beta2"),
    CONING_OUTPUT_DISP("tip_beta3", "rad", "deg", 180.0 / M_PI,
                       "pointing sub-body rotation beta3 (torsion)"),
    CONING_OUTPUT("energy", "J", "appendage energy"),
    CONING_OUTPUT("eta1", "1", "modal coordinate 1, sqrt(kg) m"),
    CONING_OUTPUT("eta2", "1", "modal coordinate 2 (0 if N < 2)"),
    CONING_OUTPUT("eta3", "1", "modal coordinate 3 (0 if N < 3)"),
};
_Static_assert(CONING_COUNT(fixed_outputs) == FO_N,
               "fixed_outputs: one row per entry of FO_N");
static const int fixed_plot[] = {FO_U1, FO_U2, FO_B3, FO_E, -1};

static double fixed_energy(const FP *p, const double y[])
{
  const size_t N = p->app->nmodes;
  double e = 0;
  for (size_t k = 0; k < N; k++) {
    const double s = p->app->sigma[k];
    e += y[N + k] * y[N + k] + s * s * y[k] * y[k];
  }
  return 0.5 * e;
}

static size_t fixed_dim(const void *vp)
{
  const FP *p = vp;
  return p->app ? 2 * p->app->nmodes : 0;
}

static int fixed_init(const void *vp, double y0[], coning_err *err)
{
  const FP *p = vp;
  const size_t N = p->app->nmodes;
  (void)err;
  for (size_t k = 0; k < N; k++) {
    y0[k] = k < p->eta0_n ? p->eta0[k] : 0.0;
    y0[N + k] = k < p->deta0_n ? p->deta0[k] : 0.0;
  }
  return CONING_OK;
}

static int fixed_derive(void *vp, const coning_derive_ctx *ctx, coning_err *err)
{
  FP *p = vp;
  const char *src = p->src[0] ? p->src : "builtin:baseline";
  if (ctx && ctx->store) { /* load; without a store keep what a copy has */
    coning_appendage *a = NULL;
    if (coning_appendage_load(&a, src, NULL, ctx->units, err)) {
      coning_err_prefix(err, "parameters.appendage: ");
      coning_err_set_key(err, "parameters.appendage");
      return err->code;
    }
    if (coning_store_add(ctx->store, a, (void (*)(void *))coning_appendage_free,
                         err))
      return err->code;
    p->app = a;
  } else if (!p->app) {
    return coning_errk(err, CONING_EINTERNAL, "parameters.appendage",
                       "loading appendage data needs a derive context with "
                       "a store");
  }
  const size_t N = p->app->nmodes;
  if (p->eta0_n > N || p->deta0_n > N)
    return coning_errf(err, CONING_EINPUT,
                       "initial.%s: expected at most N = %zu values (the "
                       "appendage's modes), got %zu",
                       p->eta0_n > N ? "eta" : "deta", N,
                       p->eta0_n > N ? p->eta0_n : p->deta0_n);
  for (size_t k = 0; k < N; k++)
    p->delta[k] = isnan(p->delta_set) ? p->app->delta[k] : p->delta_set;
  p->nmodes_d = (double)N;
  double y[2 * CONING_APPENDAGE_MAX_MODES];
  fixed_init(p, y, err);
  p->E0 = fixed_energy(p, y);
  return CONING_OK;
}

static int fixed_rhs(double t, const double y[], double dydt[], const void *vp,
                     void *ws)
{
  const FP *p = vp;
  const size_t N = p->app->nmodes;
  (void)t, (void)ws;
  for (size_t k = 0; k < N; k++) {
    const double s = p->app->sigma[k], d = p->delta[k];
    dydt[k] = y[N + k];
    dydt[N + k] = -2 * d * s * y[N + k] - s * s * y[k]; /* 002 Eq. (7) */
    if (!isfinite(dydt[N + k])) return GSL_EBADFUNC;
  }
  return GSL_SUCCESS;
}

static int fixed_jac(double t, const double y[], double *J, double dfdt[],
                     const void *vp, void *ws)
{
  const FP *p = vp;
  const size_t N = p->app->nmodes, n2 = 2 * N;
  (void)t, (void)y, (void)ws;
  memset(J, 0, n2 * n2 * sizeof *J);
  for (size_t k = 0; k < N; k++) {
    const double s = p->app->sigma[k], d = p->delta[k];
    J[k * n2 + N + k] = 1;
    J[(N + k) * n2 + k] = -s * s;
    J[(N + k) * n2 + N + k] = -2 * d * s;
  }
  for (size_t i = 0; i < n2; i++)
    dfdt[i] = 0;
  return GSL_SUCCESS;
}

static void fixed_output(double t, const double y[], const void *vp, void *ws,
                         double out[])
{
  const FP *p = vp;
  const coning_appendage *a = p->app;
  const size_t N = a->nmodes;
  (void)t, (void)ws;
  for (int d = 0; d < 3; d++) {
    double u = 0, b = 0;
    for (size_t k = 0; k < N; k++) {
      u += a->point_u[d * N + k] * y[k];
      b += a->point_beta[d * N + k] * y[k];
    }
    out[FO_U1 + d] = u;
    out[FO_B1 + d] = b;
  }
  out[FO_E] = fixed_energy(p, y);
  for (size_t k = 0; k < 3; k++)
    out[FO_ETA1 + k] = k < N ? y[k] : 0.0;
}

static const char *fixed_state_name(const void *vp, size_t i)
{
  (void)vp, (void)i;
  return NULL; /* "y[i]": eta_(i+1), then the rates */
}

const coning_model coning_model_flex_appendage = {
    .name = "flex_appendage",
    .cite = "002 Eqs. (5), (7) (fixed base)",
    .doc = "one flexible appendage on a fixed base: modal data from a file "
           "or the cantilever generator (Gale & Likins)",
    .params = fixed_params,
    .nparams = CONING_COUNT(fixed_params),
    .derived = fixed_derived,
    .nderived = CONING_COUNT(fixed_derived),
    .outputs = fixed_outputs,
    .noutputs = FO_N,
    .params_size = sizeof(FP),
    .dim = fixed_dim,
    .derive = fixed_derive,
    .init = fixed_init,
    .rhs = fixed_rhs,
    .jac = fixed_jac,
    .output = fixed_output,
    .state_name = fixed_state_name,
    .cone_output = -1,
    .phase_output = -1,
    .plot_outputs = fixed_plot,
};
