/* projectile_stability_test.c -- the analysis projectile_stability
 * (src/analysis/projectile/projectile_stability.c) run without files on decks: the
 * boundaries it finds by sweeping the exact roots agree with the criterion
 * 1/S_g = S_d(2 - S_d) solved in closed form (exact for E = 0: bar 1e-10,
 * Brent to 1e-14), the gyroscopic limit is S_g = 1, the LAPACK eigenvalues
 * are the roots, the integrated equation follows the closed form, and the
 * verdicts name the right failure: the slow arm of McCoy's .308, the
 * gyroscopic limit of a slow twist, S_d > 2 for seed 003's Magnus shell. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <cjson/cJSON.h>
#include <gsl/gsl_errno.h>
#include "check.h"
#include "coning/projectile.h"
#include "util.h"

#define EX CONING_SOURCE_DIR "/examples/projectile/"

static double result(coning_summary *S, const char *name)
{
  const cJSON *r = cJSON_GetObjectItem(coning_summary_results(S), name);
  const cJSON *v = r ? cJSON_GetObjectItem(r, "value") : NULL;
  return v && cJSON_IsNumber(v) ? v->valuedouble : NAN;
}

static const char *text(coning_summary *S, const char *name)
{
  const cJSON *r = cJSON_GetObjectItem(coning_summary_results(S), name);
  return r && cJSON_IsString(r) ? r->valuestring : "";
}

/* a deck file with --set overrides, its analysis run without files */
static coning_summary *run(const char *deck, const char *set)
{
  coning_err err;
  coning_units *u = coning_units_alloc(&err);
  coning_deck *d = NULL;
  coning_case c;
  coning_summary *S = coning_summary_alloc();
  int rc = coning_deck_load(&d, deck, &err);
  if (!rc && set) rc = coning_deck_set(d, set, &err);
  if (!rc) rc = coning_case_setup(&c, d, u, &err);
  if (!rc) {
    coning_job job;
    memset(&job, 0, sizeof job);
    job.c = &c, job.summary = S, job.nthreads = 1;
    rc = coning_job_run(&job, &err);
    coning_case_release(&c);
  }
  CHECK(rc == 0, "%s: %s", deck, err.msg);
  coning_deck_free(d);
  coning_units_free(u);
  return S;
}

static void test_m107(void)
{
  coning_summary *S = run(EX "m107_muzzle.yaml", NULL);
  /* the criterion is the exact boundary of the roots */
  CHECK(fabs(result(S, "p_boundary_rel_diff")) < 1e-10, "spin boundary %g",
        result(S, "p_boundary_rel_diff"));
  CHECK(fabs(result(S, "p_gyro_rel_diff")) < 1e-10, "gyro boundary %g",
        result(S, "p_gyro_rel_diff"));
  CHECK(fabs(result(S, "T_boundary_rel_diff_slow")) < 1e-10 &&
            fabs(result(S, "T_boundary_rel_diff_fast")) < 1e-10,
        "Magnus boundaries");
  /* the gyroscopic limit is S_g = 1: p_gyro^2 / p^2 = 1/S_g */
  CHECK_REL(pow(result(S, "p_gyro") / result(S, "p"), 2),
            1.0 / result(S, "S_g_eff"), 1e-12);
  /* the neutral spin is where S_g reaches S_g required */
  CHECK_REL(pow(result(S, "p") / result(S, "p_required"), 2),
            result(S, "S_g") / result(S, "S_g_required"), 1e-12);
  CHECK(result(S, "C_Mpa_neutral_slow") < 0.194 &&
            result(S, "C_Mpa_neutral_fast") > 0.194,
        "the deck's Magnus lies between the two neutral values");
  CHECK(result(S, "eig_vs_roots") < 1e-12, "LAPACK %g",
        result(S, "eig_vs_roots"));
  CHECK(result(S, "epicycle_error_rel") < 1e-8 &&
            result(S, "epicycle_error_rel") > 0,
        "integrated vs closed form %g (rtol 1e-10, bar 100 rtol)",
        result(S, "epicycle_error_rel"));
  CHECK(fabs(result(S, "lambda_sum_check")) < 1e-13, "lambda sum %g",
        result(S, "lambda_sum_check"));
  CHECK(result(S, "stable") == 1.0 && strstr(text(S, "verdict"), "stable:"),
        "verdict %s", text(S, "verdict"));
  coning_summary_free(S);

  /* 1 in 35.9: past the dynamic boundary (35.80 calibres per turn) but
   * short of the gyroscopic one (S_g = 1 at 36.02): dynamically unstable,
   * the slow arm (S_d < 1) */
  S = run(EX "m107_muzzle.yaml", "parameters.twist=35.9");
  CHECK(result(S, "stable") == 0.0 &&
            strstr(text(S, "verdict"), "dynamically unstable: the slow arm"),
        "twist 35.9: %s", text(S, "verdict"));
  CHECK(result(S, "S_g") > 1.0, "S_g %g", result(S, "S_g"));
  coning_summary_free(S);
  /* 1 in 40: S_g = 3.2447 (20/40)^2 < 1 */
  S = run(EX "m107_muzzle.yaml", "parameters.twist=40");
  CHECK(result(S, "S_g") < 1.0 &&
            strstr(text(S, "verdict"), "gyroscopically unstable"),
        "twist 40: %s", text(S, "verdict"));
  coning_summary_free(S);
}

static void test_others(void)
{
  coning_summary *S = run(EX "mccoy_308.yaml", NULL);
  CHECK(strstr(text(S, "verdict"), "the slow arm grows") != NULL,
        "McCoy 10.11: %s", text(S, "verdict"));
  CHECK(fabs(result(S, "p_boundary_rel_diff")) < 1e-10, "308 boundary %g",
        result(S, "p_boundary_rel_diff"));
  coning_summary_free(S);
  S = run(EX "seed_magnus_as_projectile.yaml", NULL);
  CHECK(result(S, "S_d") > 2.0 &&
            strstr(text(S, "verdict"), "the fast arm grows") &&
            strstr(text(S, "verdict"), "no spin stabilises it"),
        "seed Magnus: %s", text(S, "verdict"));
  CHECK(isinf(result(S, "S_g_required")) || isnan(result(S, "S_g_required")),
        "no S_g suffices");
  coning_summary_free(S);
  /* statically stable: S_g < 0, no gyroscopic limit */
  S = run(EX "seed_finned_as_projectile.yaml", NULL);
  CHECK(result(S, "S_g") < 0 && isnan(result(S, "p_gyro")) &&
            result(S, "stable") == 1.0,
        "finned: S_g %g, p_gyro %g", result(S, "S_g"), result(S, "p_gyro"));
  coning_summary_free(S);
}

int main(void)
{
  gsl_set_error_handler_off();
  test_m107();
  test_others();
  return check_report("projectile_stability_test");
}
