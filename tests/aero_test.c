/* aero_test.c -- the coefficient set (src/models/projectile/aero.c): the M107
 * table as published (Khalil et al. 2009, body axes, rates per q d/2V)
 * converted on input equals the hand-converted table in coning's
 * convention (examples/projectile/m107_aero.csv, conversions in its
 * header), the moment-reference transfer against C_Na, explicit holds, and
 * every refusal. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "check.h"
#include "coning/aero.h"

static coning_table *Tk, *Tc;

static const coning_aero_input none = {NULL, 0, NULL, NULL, NULL};

/* the inputs of the published table: body axes, Magnus force sign as the
 * conversion in m107_aero.csv's header (C_Npa = -|CYpa|/2) */
static double negCY[CONING_TABLE_MAX_ROWS];
static void khalil_inputs(coning_aero_input in[CONING_AERO_NINPUT])
{
  for (int k = 0; k < CONING_AERO_NINPUT; k++)
    in[k] = none, in[k].key = coning_aero_name(k);
  const size_t n = Tk->nrows;
  struct {
    int k;
    const char *col;
  } map[] = {{CONING_AERO_CX0, "CA"},      {CONING_AERO_CX2, "CA2"},
             {CONING_AERO_CNA, "CNa"},     {CONING_AERO_CLP, "Clp"},
             {CONING_AERO_CMA, "CMa"},     {CONING_AERO_CMQ_MAD, "Cmq"},
             {CONING_AERO_CMPA, "Cnpa_0"}, {CONING_AERO_CNPA, "CYpa"}};
  for (size_t j = 0; j < sizeof map / sizeof *map; j++) {
    int c = coning_table_find(Tk, map[j].col);
    CHECK(c > 0, "column %s", map[j].col);
    in[map[j].k] =
        (coning_aero_input){Tk->v[c], n, "parameters.aero", Tk->file, Tk->line};
  }
  int c = coning_table_find(Tk, "CYpa");
  for (size_t i = 0; i < n; i++)
    negCY[i] = -Tk->v[c][i];
  in[CONING_AERO_CNPA].v = negCY;
}

static void converted_inputs(coning_aero_input in[CONING_AERO_NINPUT])
{
  for (int k = 0; k < CONING_AERO_NINPUT; k++)
    in[k] = none, in[k].key = coning_aero_name(k);
  for (size_t c = 1; c < Tc->ncols; c++) {
    int k = coning_aero_index(Tc->name[c]);
    CHECK(k >= 0, "alias %s", Tc->name[c]);
    if (k >= 0)
      in[k] = (coning_aero_input){Tc->v[c], Tc->nrows, "parameters.aero",
                                  Tc->file, Tc->line};
  }
}

static const coning_aero_opts qd2V = {0.5, 0.0, NAN, 2.05, NULL, NULL};
static const coning_aero_opts qdV = {1.0, 0.0, NAN, 2.05, NULL, NULL};
static const coning_aero_opts plain = {1.0, 0.0, NAN, NAN, NULL, NULL};

static void test_convert(void)
{
  coning_err err;
  coning_aero_input in[CONING_AERO_NINPUT];
  coning_aero a, b;
  khalil_inputs(in);
  CHECK_OK(coning_aero_build(&a, Tk->nrows, Tk->v[0], "mach", in, &qd2V, &err),
           &err);
  converted_inputs(in);
  CHECK_OK(coning_aero_build(&b, Tc->nrows, Tc->v[0], "mach", in, &qdV, &err),
           &err);
  /* at every knot: the published table converted here equals the file
   * converted by hand and printed to 4-5 digits (bar: half a unit of the
   * printed digit, 5e-5 absolute; halving is exact in binary, so the rate
   * columns must agree to the last bit) */
  CHECK(a.n == 13 && b.n == 13, "knots %zu %zu", a.n, b.n);
  for (size_t i = 0; i < a.n; i++) {
    for (int k = 0; k < CONING_AERO_NCOEF; k++) {
      const double x = a.c[k][a.tabulated[k] ? i : 0],
                   y = b.c[k][b.tabulated[k] ? i : 0];
      if (coning_aero_is_rate(k) && k != CONING_AERO_CMQ &&
          k != CONING_AERO_CMAD)
        CHECK(x == y, "%s at Mach %g: %.17g vs %.17g", coning_aero_name(k),
              a.mach[i], x, y);
      else
        CHECK_ABS(x, y, 5e-5);
    }
  }
  CHECK(!a.split_damping && a.given[CONING_AERO_CX0] == 2 &&
            a.given[CONING_AERO_CD0] == 0,
        "what was given");
  /* a hand check at Mach 2 (docs/projectile.md sec. 12): C_La = 2.747 - 0.294 */
  CHECK_ABS(a.c[CONING_AERO_CLA][12], 2.453, 1e-15);
  CHECK_ABS(a.c[CONING_AERO_CDD2][12], 3.460 + 2.747 - 0.147, 1e-15);
  CHECK(a.c[CONING_AERO_CMQ_MAD][12] == -7.65, "Cmq/2");
  /* between knots: the same interpolant of the same knot values */
  coning_interp *wa = coning_aero_interp_alloc(&a, CONING_INTERP_STEFFEN, &err);
  coning_interp *wb = coning_aero_interp_alloc(&b, CONING_INTERP_STEFFEN, &err);
  double ca[CONING_AERO_NCOEF], cb[CONING_AERO_NCOEF];
  for (double M = 0.01; M <= 2.05; M += 0.0137) {
    CHECK_OK(coning_aero_eval(&a, wa, M, ca), &err);
    CHECK_OK(coning_aero_eval(&b, wb, M, cb), &err);
    for (int k = 0; k < CONING_AERO_NCOEF; k++)
      CHECK_ABS(ca[k], cb[k], 1e-4);
  }
  /* the hold: Mach 2.0109 (684.3 m/s at sea level) takes the Mach-2 row;
   * above the hold and below the table, refused */
  CHECK_OK(coning_aero_eval(&a, wa, 2.0109, ca), &err);
  CHECK(ca[CONING_AERO_CD0] == 0.294 && ca[CONING_AERO_CMA] == 3.013,
        "held row");
  CHECK(coning_aero_eval(&a, wa, 2.0501, ca) == CONING_EINPUT &&
            isnan(ca[CONING_AERO_CD0]),
        "above the hold refused");
  CHECK(coning_aero_eval(&a, wa, 0.0099, ca) == CONING_EINPUT,
        "below the table refused");
  CHECK(a.mach_lo == 0.01 && a.mach_hi == 2.05 && a.knot_hi == 2.0,
        "range %g..%g", a.mach_lo, a.mach_hi);
  /* without the hold the muzzle Mach is outside */
  coning_aero_opts nohold = qd2V;
  nohold.hold_above = NAN;
  khalil_inputs(in);
  CHECK_OK(
      coning_aero_build(&a, Tk->nrows, Tk->v[0], "mach", in, &nohold, &err),
      &err);
  CHECK(coning_aero_eval(&a, wa, 2.0109, ca) == CONING_EINPUT,
        "no hold: Mach 2.0109 refused");
  coning_interp_free(wa);
  coning_interp_free(wb);

  /* moment reference 0.3 calibres ahead of the CG: C_Ma += 0.3 C_Na with
   * C_Na = C_La + C_D0 (= CNa of the source at each knot), C_Mpa += 0.3
   * C_Npa */
  coning_aero_opts sh = qd2V;
  sh.dx_cal = 0.3;
  khalil_inputs(in);
  CHECK_OK(coning_aero_build(&b, Tk->nrows, Tk->v[0], "mach", in, &sh, &err),
           &err);
  CHECK_OK(coning_aero_build(&a, Tk->nrows, Tk->v[0], "mach", in, &qd2V, &err),
           &err);
  const int cna = coning_table_find(Tk, "CNa");
  for (size_t i = 0; i < a.n; i++) {
    CHECK_ABS(b.c[CONING_AERO_CMA][i],
              a.c[CONING_AERO_CMA][i] + 0.3 * Tk->v[cna][i], 1e-14);
    CHECK_ABS(b.c[CONING_AERO_CMPA][i],
              a.c[CONING_AERO_CMPA][i] + 0.3 * a.c[CONING_AERO_CNPA][i], 1e-14);
  }
}

static void test_constants(void)
{
  coning_err err;
  coning_aero_input in[CONING_AERO_NINPUT];
  for (int k = 0; k < CONING_AERO_NINPUT; k++)
    in[k] = none, in[k].key = coning_aero_name(k);
  const double cd = 0.294, cla = 2.453, cma = 3.013, cmq = -9.0, cmad = -3.0,
               cmp = 1.0;
  in[CONING_AERO_CD0] =
      (coning_aero_input){&cd, 1, "parameters.C_D0", NULL, NULL};
  in[CONING_AERO_CLA] =
      (coning_aero_input){&cla, 1, "parameters.C_La", NULL, NULL};
  in[CONING_AERO_CMA] =
      (coning_aero_input){&cma, 1, "parameters.C_Ma", NULL, NULL};
  in[CONING_AERO_CMQ] =
      (coning_aero_input){&cmq, 1, "parameters.C_Mq", NULL, NULL};
  in[CONING_AERO_CMAD] =
      (coning_aero_input){&cmad, 1, "parameters.C_Mad", NULL, NULL};
  in[CONING_AERO_CMPA] =
      (coning_aero_input){&cmp, 1, "parameters.C_Mpa", NULL, NULL};
  coning_aero a;
  CHECK_OK(coning_aero_build(&a, 0, NULL, "mach", in, &qd2V, &err), &err);
  CHECK(a.n == 0 && a.ntab == 0 && a.split_damping, "all constant, split");
  double c[CONING_AERO_NCOEF];
  CHECK_OK(coning_aero_eval(&a, NULL, 7.5, c), &err);
  CHECK(c[CONING_AERO_CMQ] == -4.5 && c[CONING_AERO_CMAD] == -1.5 &&
            c[CONING_AERO_CMQ_MAD] == -6.0 && c[CONING_AERO_CMPA] == 0.5 &&
            c[CONING_AERO_CD0] == cd && c[CONING_AERO_CNPA] == 0.0 &&
            c[CONING_AERO_CLP] == 0.0 && c[CONING_AERO_CDD2] == 0.0,
        "constants, halved rates, optional zeros");
  for (int k = 0; k < CONING_AERO_NINPUT; k++)
    CHECK(coning_aero_index(coning_aero_name(k)) == k, "name %d", k);
  CHECK(coning_aero_index("CA2") == CONING_AERO_CX2 &&
            coning_aero_index("CMq_CMad") == CONING_AERO_CMQ_MAD &&
            coning_aero_index("Cmq") == -1 && coning_aero_name(99) == NULL,
        "aliases");
}

static void test_errors(void)
{
  coning_err err;
  coning_aero_input in[CONING_AERO_NINPUT];
  coning_aero a;
  /* a negative drag cell names the table's line */
  khalil_inputs(in);
  double ca[CONING_TABLE_MAX_ROWS];
  memcpy(ca, in[CONING_AERO_CX0].v, Tk->nrows * sizeof *ca);
  ca[4] = -0.221;
  in[CONING_AERO_CX0].v = ca;
  CHECK(coning_aero_build(&a, Tk->nrows, Tk->v[0], "mach", in, &qd2V, &err) ==
                CONING_EINPUT &&
            strstr(err.msg, "m107_aero_khalil2009.csv:") &&
            strstr(err.msg, ": C_X0: expected a drag or axial-force "
                            "coefficient >= 0, got -0.221 (Mach 0.95)"),
        "negative cell: %s", err.msg);
  char want[64];
  snprintf(want, sizeof want, ".csv:%d: C_X0", Tk->line[4]);
  CHECK(strstr(err.msg, want) != NULL, "line of the cell: %s", err.msg);
  /* a negative constant */
  for (int k = 0; k < CONING_AERO_NINPUT; k++)
    in[k] = none, in[k].key = coning_aero_name(k);
  const double neg = -0.1, one = 1.0;
  for (int k = 0; k < CONING_AERO_NCOEF; k++)
    in[k] = (coning_aero_input){&one, 1, coning_aero_name(k), NULL, NULL};
  in[CONING_AERO_CMQ] = in[CONING_AERO_CMAD] = none;
  in[CONING_AERO_CD0] =
      (coning_aero_input){&neg, 1, "parameters.C_D0", NULL, NULL};
  CHECK(coning_aero_build(&a, 0, NULL, "mach", in, &qdV, &err) ==
                CONING_EINPUT &&
            !strcmp(err.msg, "parameters.C_D0: expected a drag or "
                             "axial-force coefficient >= 0, got -0.1"),
        "negative constant: %s", err.msg);
  in[CONING_AERO_CD0] =
      (coning_aero_input){&one, 1, "parameters.C_D0", NULL, NULL};
  in[CONING_AERO_CX0] =
      (coning_aero_input){&one, 1, "parameters.C_X0", NULL, NULL};
  CHECK(coning_aero_build(&a, 0, NULL, "mach", in, &qdV, &err) ==
                CONING_EINPUT &&
            strstr(err.msg, "C_D0 and C_X0") && strstr(err.msg, "give one"),
        "two forms: %s", err.msg);
  in[CONING_AERO_CX0] = none;
  in[CONING_AERO_CMPA] = none;
  in[CONING_AERO_CMPA].key = "parameters.C_Mpa";
  CHECK(coning_aero_build(&a, 0, NULL, "mach", in, &qdV, &err) ==
                CONING_EINPUT &&
            strstr(err.msg, "parameters.C_Mpa: missing: expected the Magnus "
                            "moment C_Mpa"),
        "missing: %s", err.msg);
  in[CONING_AERO_CMPA] = (coning_aero_input){&one, 1, "C_Mpa", NULL, NULL};
  in[CONING_AERO_CMQ_MAD] = none;
  in[CONING_AERO_CMAD] =
      (coning_aero_input){&one, 1, "parameters.C_Mad", NULL, NULL};
  CHECK(coning_aero_build(&a, 0, NULL, "mach", in, &qdV, &err) ==
                CONING_EINPUT &&
            strstr(err.msg, "C_Mad without C_Mq"),
        "C_Mad alone: %s", err.msg);
  in[CONING_AERO_CMAD] = none;
  in[CONING_AERO_CMQ_MAD] =
      (coning_aero_input){&one, 1, "C_Mq_Mad", NULL, NULL};
  /* Mach knots and counts */
  const double mk[] = {0.8, 0.9, 0.9, 1.0}, v4[] = {1, 2, 3, 4},
               v3[] = {1, 2, 3};
  CHECK(coning_aero_build(&a, 4, mk, "parameters.mach", in, &qdV, &err) ==
                CONING_EINPUT &&
            strstr(err.msg, "parameters.mach[2]: Mach 0.9 after 0.9: the Mach "
                            "column must be strictly increasing"),
        "Mach not increasing: %s", err.msg);
  const double mk3[] = {0.8, 0.9, 1.0};
  in[CONING_AERO_CLA] =
      (coning_aero_input){v4, 4, "parameters.C_La", NULL, NULL};
  CHECK(coning_aero_build(&a, 3, mk3, "parameters.mach", in, &qdV, &err) ==
                CONING_EINPUT &&
            strstr(err.msg, "parameters.C_La: 4 values, expected 1 (a "
                            "constant) or 3"),
        "count: %s", err.msg);
  in[CONING_AERO_CLA] =
      (coning_aero_input){v3, 3, "parameters.C_La", NULL, NULL};
  CHECK_OK(coning_aero_build(&a, 3, mk3, "parameters.mach", in, &plain, &err),
           &err);
  CHECK(a.ntab == 1 && a.col[CONING_AERO_CLA] == 0 && a.mach_hi == 1.0,
        "one tabulated column");
  coning_aero_opts o = qdV;
  o.hold_above = 0.95;
  CHECK(coning_aero_build(&a, 3, mk3, "parameters.mach", in, &o, &err) ==
                CONING_EINPUT &&
            strstr(err.msg, "mach_hold_above: 0.95 lies inside the table"),
        "hold inside: %s", err.msg);
  const double inf = INFINITY;
  in[CONING_AERO_CLP] =
      (coning_aero_input){&inf, 1, "parameters.C_lp", NULL, NULL};
  CHECK(coning_aero_build(&a, 3, mk3, "parameters.mach", in, &qdV, &err) ==
                CONING_EINPUT &&
            strstr(err.msg, "C_lp: expected a finite value"),
        "non-finite: %s", err.msg);
}

int main(void)
{
  gsl_set_error_handler_off();
  coning_err err;
  Tk = malloc(sizeof *Tk);
  Tc = malloc(sizeof *Tc);
  CHECK_OK(coning_table_read(Tk,
                             CONING_SOURCE_DIR
                             "/examples/projectile/m107_aero_khalil2009.csv",
                             &err),
           &err);
  CHECK_OK(
      coning_table_read(
          Tc, CONING_SOURCE_DIR "/examples/projectile/m107_aero.csv", &err),
      &err);
  test_convert();
  test_constants();
  test_errors();
  free(Tk);
  free(Tc);
  return check_report("aero_test");
}
