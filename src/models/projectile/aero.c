/* src/models/projectile/aero.c -- a projectile's coefficient set: names and
 * aliases, the rate convention (q d/2V -> q d/V), body to wind axes, the
 * moment-reference transfer, Mach coverage with explicit holds, and
 * evaluation through the table interpolant. Conventions: coning/aero.h and
 * docs/projectile.md section 2. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "coning/aero.h"

static const char *const names[CONING_AERO_NINPUT] = {
    "C_D0",  "C_Dd2", "C_La", "C_Ma", "C_Mq_Mad", "C_Mq", "C_Mad",
    "C_Mpa", "C_Npa", "C_lp", "C_X0", "C_X2",     "C_Na"};

/* column headers met in published tables and other codes (case matters:
 * "Cmq" alone is left out on purpose, since sources use it both for C_Mq
 * and for the sum; map such a column with aero_columns) */
static const struct {
  const char *alias;
  int k;
} aliases[] = {
    {"CD0", CONING_AERO_CD0},          {"CD_0", CONING_AERO_CD0},
    {"CDd2", CONING_AERO_CDD2},        {"CDa2", CONING_AERO_CDD2},
    {"C_Da2", CONING_AERO_CDD2},       {"CLa", CONING_AERO_CLA},
    {"C_Lalpha", CONING_AERO_CLA},     {"CMa", CONING_AERO_CMA},
    {"C_Malpha", CONING_AERO_CMA},     {"CMq_CMad", CONING_AERO_CMQ_MAD},
    {"CMq+CMad", CONING_AERO_CMQ_MAD}, {"CMq", CONING_AERO_CMQ},
    {"CMad", CONING_AERO_CMAD},        {"CMpa", CONING_AERO_CMPA},
    {"CNpa", CONING_AERO_CNPA},        {"Clp", CONING_AERO_CLP},
    {"CLp", CONING_AERO_CLP},          {"CA", CONING_AERO_CX0},
    {"CX0", CONING_AERO_CX0},          {"CA2", CONING_AERO_CX2},
    {"CX2", CONING_AERO_CX2},          {"CNa", CONING_AERO_CNA}};

const char *coning_aero_name(int k)
{
  return k >= 0 && k < CONING_AERO_NINPUT ? names[k] : NULL;
}

int coning_aero_index(const char *name)
{
  for (int k = 0; k < CONING_AERO_NINPUT; k++)
    if (!strcmp(names[k], name)) return k;
  for (size_t i = 0; i < sizeof aliases / sizeof *aliases; i++)
    if (!strcmp(aliases[i].alias, name)) return aliases[i].k;
  return -1;
}

int coning_aero_is_rate(int k)
{
  return k == CONING_AERO_CMQ_MAD || k == CONING_AERO_CMQ ||
         k == CONING_AERO_CMAD || k == CONING_AERO_CMPA ||
         k == CONING_AERO_CNPA || k == CONING_AERO_CLP;
}

/* value of input k at knot i (a constant at every knot) */
static double at(const coning_aero_input *in, size_t i)
{
  return in->n == 1 ? in->v[0] : in->v[i];
}

/* where an input came from, for messages: its file or its key */
static const char *src(const coning_aero_input *in)
{
  return in->where ? in->where : in->key;
}

static int where_row(const coning_aero_input *in, size_t i, int k, double mach,
                     coning_err *err, const char *what, double v)
{
  int rc;
  if (in->where && in->line && in->n > 1) {
    rc = coning_errk(err, CONING_EINPUT, in->key,
                     "%s:%d: %s: %s, got %g (Mach %g)", in->where, in->line[i],
                     names[k], what, v, mach);
  } else if (in->n > 1) {
    char k2[300];
    snprintf(k2, sizeof k2, "%s[%zu]", in->key, i);
    rc = coning_errk(err, CONING_EINPUT, k2, "%s, got %g (Mach %g)", what, v,
                     mach);
  } else {
    rc = coning_errk(err, CONING_EINPUT, in->key, "%s, got %g", what, v);
  }
  coning_err_set_expected(err, "%s", what + strlen("expected "));
  return rc;
}

static int one_form(const coning_aero_input in[], int a, int b, coning_err *err)
{
  if (in[a].n && in[b].n)
    return coning_errk(err, CONING_EINPUT, in[b].key,
                       "%s and %s (%s) describe the same force: give one",
                       names[a], names[b], src(&in[a]));
  return CONING_OK;
}

int coning_aero_build(coning_aero *a, size_t nmach, const double *mach,
                      const char *mach_key,
                      const coning_aero_input in[CONING_AERO_NINPUT],
                      const coning_aero_opts *o, coning_err *err)
{
  memset(a, 0, sizeof *a);
  int rc;
  if (nmach > CONING_AERO_MAX_ROWS)
    return coning_errk(err, CONING_EINPUT, mach_key,
                       "%zu Mach knots, at most %d", nmach,
                       CONING_AERO_MAX_ROWS);
  for (size_t i = 0; i < nmach; i++) {
    char k2[300];
    snprintf(k2, sizeof k2, "%s[%zu]", mach_key, i);
    if (!isfinite(mach[i]) || !(mach[i] >= 0.0))
      return coning_errk(err, CONING_EINPUT, k2,
                         "expected a Mach number >= 0, got %g", mach[i]);
    if (i > 0 && !(mach[i] > mach[i - 1]))
      return coning_errk(err, CONING_EINPUT, k2,
                         "Mach %g after %g: the Mach column must be strictly "
                         "increasing",
                         mach[i], mach[i - 1]);
  }
  size_t ntabin = 0;
  for (int k = 0; k < CONING_AERO_NINPUT; k++) {
    const coning_aero_input *x = &in[k];
    if (x->n == 0) continue;
    if (x->n != 1 && x->n != nmach)
      return coning_errk(err, CONING_EINPUT, x->key,
                         "%zu values, expected 1 (a constant) or %zu (one "
                         "per Mach knot of %s)",
                         x->n, nmach, mach_key);
    a->given[k] = x->n == 1 ? 1 : 2;
    ntabin += x->n > 1;
    for (size_t i = 0; i < x->n; i++) {
      const double v = x->v[i], M = x->n > 1 ? mach[i] : NAN;
      if (!isfinite(v))
        return where_row(x, i, k, M, err, "expected a finite value", v);
      const int drag = k == CONING_AERO_CD0 || k == CONING_AERO_CDD2 ||
                       k == CONING_AERO_CX0 || k == CONING_AERO_CX2;
      if (drag && v < 0.0)
        return where_row(x, i, k, M, err,
                         "expected a drag or axial-force coefficient >= 0", v);
    }
  }
  if ((rc = one_form(in, CONING_AERO_CD0, CONING_AERO_CX0, err)) ||
      (rc = one_form(in, CONING_AERO_CLA, CONING_AERO_CNA, err)) ||
      (rc = one_form(in, CONING_AERO_CDD2, CONING_AERO_CX2, err)) ||
      (rc = one_form(in, CONING_AERO_CMQ_MAD, CONING_AERO_CMQ, err)) ||
      (rc = one_form(in, CONING_AERO_CMQ_MAD, CONING_AERO_CMAD, err)))
    return rc;
  const int body =
      in[CONING_AERO_CX0].n || in[CONING_AERO_CNA].n || in[CONING_AERO_CX2].n;
  if (body && (!in[CONING_AERO_CX0].n || !in[CONING_AERO_CNA].n))
    return coning_errk(err, CONING_EINPUT,
                       in[CONING_AERO_CX0].n   ? in[CONING_AERO_CX0].key
                       : in[CONING_AERO_CNA].n ? in[CONING_AERO_CNA].key
                                               : in[CONING_AERO_CX2].key,
                       "body-axis coefficients need both C_X0 (axial) and "
                       "C_Na (normal-force slope)");
  if (body && in[CONING_AERO_CDD2].n)
    return coning_errk(err, CONING_EINPUT, in[CONING_AERO_CDD2].key,
                       "C_Dd2 with body-axis C_X0, C_Na: give the yaw term as "
                       "C_X2");
  if (in[CONING_AERO_CMAD].n && !in[CONING_AERO_CMQ].n)
    return coning_errk(err, CONING_EINPUT, in[CONING_AERO_CMAD].key,
                       "C_Mad without C_Mq: give C_Mq too, or the sum "
                       "C_Mq_Mad");
  static const struct {
    int k, alt;
    const char *what;
  } need[] = {
      {CONING_AERO_CD0, CONING_AERO_CX0, "zero-yaw drag C_D0 (or C_X0)"},
      {CONING_AERO_CLA, CONING_AERO_CNA, "lift slope C_La (or C_Na)"},
      {CONING_AERO_CMA, -1, "overturning-moment slope C_Ma"},
      {CONING_AERO_CMQ_MAD, CONING_AERO_CMQ,
       "pitch damping C_Mq_Mad (or C_Mq and C_Mad)"},
      {CONING_AERO_CMPA, -1, "Magnus moment C_Mpa"}};
  for (size_t j = 0; j < sizeof need / sizeof *need; j++)
    if (!in[need[j].k].n && !(need[j].alt >= 0 && in[need[j].alt].n))
      return coning_errk(err, CONING_EINPUT, in[need[j].k].key,
                         "missing: expected the %s, as a constant or a "
                         "column of the table",
                         need[j].what);
  double hb = o->hold_below, ha = o->hold_above;
  if (nmach && ntabin) {
    if (!isnan(hb) && !(hb <= mach[0]))
      return coning_errk(err, CONING_EINPUT,
                         o->key_hold_below ? o->key_hold_below
                                           : "mach_hold_below",
                         "%g lies inside the table (first Mach %g): a hold "
                         "extends the table downwards",
                         hb, mach[0]);
    if (!isnan(ha) && !(ha >= mach[nmach - 1]))
      return coning_errk(err, CONING_EINPUT,
                         o->key_hold_above ? o->key_hold_above
                                           : "mach_hold_above",
                         "%g lies inside the table (last Mach %g): a hold "
                         "extends the table upwards",
                         ha, mach[nmach - 1]);
  }

  /* ---- convert at every knot (or once, all constant) ---- */
  const size_t nk = ntabin ? nmach : 1;
  a->n = ntabin ? nmach : 0;
  for (size_t i = 0; i < a->n; i++)
    a->mach[i] = mach[i];
  a->split_damping = in[CONING_AERO_CMQ].n > 0;
  for (size_t i = 0; i < nk; i++) {
    double v[CONING_AERO_NINPUT];
    for (int k = 0; k < CONING_AERO_NINPUT; k++)
      v[k] = in[k].n ? at(&in[k], i) : 0.0;
    for (int k = 0; k < CONING_AERO_NINPUT; k++)
      if (coning_aero_is_rate(k)) v[k] *= o->rate_factor;
    if (body) {
      v[CONING_AERO_CD0] = v[CONING_AERO_CX0];
      v[CONING_AERO_CLA] = v[CONING_AERO_CNA] - v[CONING_AERO_CX0];
      v[CONING_AERO_CDD2] =
          v[CONING_AERO_CX2] + v[CONING_AERO_CNA] - 0.5 * v[CONING_AERO_CX0];
    }
    if (a->split_damping)
      v[CONING_AERO_CMQ_MAD] = v[CONING_AERO_CMQ] + v[CONING_AERO_CMAD];
    if (o->dx_cal != 0.0) {
      /* C_N_alpha = C_L_alpha + C_D0 in wind-axis terms (first order) */
      const double CNa = v[CONING_AERO_CLA] + v[CONING_AERO_CD0];
      v[CONING_AERO_CMA] += o->dx_cal * CNa;
      v[CONING_AERO_CMPA] += o->dx_cal * v[CONING_AERO_CNPA];
    }
    for (int k = 0; k < CONING_AERO_NCOEF; k++)
      a->c[k][i] = v[k];
  }
  /* a coefficient varies with Mach when its converted values differ
   * between knots; the others are exact constants (no interpolation) */
  for (int k = 0; k < CONING_AERO_NCOEF; k++) {
    int tab = 0;
    for (size_t i = 1; i < a->n && !tab; i++)
      tab = a->c[k][i] != a->c[k][0];
    a->tabulated[k] = tab;
    a->col[k] = tab ? (int)a->ntab++ : -1;
  }
  if (a->n) {
    a->knot_lo = a->mach[0];
    a->knot_hi = a->mach[a->n - 1];
    a->mach_lo = isnan(hb) ? a->knot_lo : hb;
    a->mach_hi = isnan(ha) ? a->knot_hi : ha;
  } else {
    a->knot_lo = a->mach_lo = -INFINITY;
    a->knot_hi = a->mach_hi = INFINITY;
  }
  return CONING_OK;
}

coning_interp *coning_aero_interp_alloc(const coning_aero *a, int kind,
                                        coning_err *err)
{
  if (!a->ntab) return NULL;
  const double *y[CONING_AERO_NCOEF];
  for (int k = 0; k < CONING_AERO_NCOEF; k++)
    if (a->col[k] >= 0) y[a->col[k]] = a->c[k];
  return coning_interp_alloc(a->n, a->mach, a->ntab, y, kind, err);
}

int coning_aero_eval(const coning_aero *a, const coning_interp *w, double mach,
                     double c[CONING_AERO_NCOEF])
{
  if (!(mach >= a->mach_lo && mach <= a->mach_hi)) {
    for (int k = 0; k < CONING_AERO_NCOEF; k++)
      c[k] = NAN;
    return CONING_EINPUT;
  }
  double t[CONING_AERO_NCOEF];
  if (a->ntab) {
    /* a held row: the end value (the interpolant at its end knot) */
    const double x = fmin(fmax(mach, a->knot_lo), a->knot_hi);
    coning_interp_eval(w, x, t);
  }
  for (int k = 0; k < CONING_AERO_NCOEF; k++)
    c[k] = a->col[k] >= 0 ? t[a->col[k]] : a->c[k][0];
  return CONING_OK;
}
