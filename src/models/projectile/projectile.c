/* src/models/projectile/projectile.c -- what both projectile models share:
 * the vehicle and spin inputs, the coefficient set from a table and the
 * deck (coning/aero.h), the atmosphere, the workspace of interpolants, and
 * the local linear theory along a 6-DOF state (docs/projectile.md). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "coning/projectile.h"

static int given(double v)
{
  return !isnan(v);
}

static int is_none(const char *s, const char *word)
{
  return s[0] == '\0' || !strcmp(s, word);
}

/* "qd/V", "pd/V" -> 1; "qd/2V", "pd/2V", "qd/2u" -> 0.5; else 0 */
static double rate_factor(const char *s)
{
  static const char *const one[] = {"qd/V", "pd/V", "q d/V", "p d/V"};
  static const char *const half[] = {"qd/2V", "pd/2V", "qd/2u", "q d/2V",
                                     "p d/2V"};
  for (size_t i = 0; i < sizeof one / sizeof *one; i++)
    if (!strcmp(s, one[i])) return 1.0;
  for (size_t i = 0; i < sizeof half / sizeof *half; i++)
    if (!strcmp(s, half[i])) return 0.5;
  return 0.0;
}

/* the table's column for canonical input k under aero_columns, as
 * (column index, sign); -1 if not mapped */
typedef struct {
  int col[CONING_AERO_NINPUT];
  double sign[CONING_AERO_NINPUT];
  int explicit_map;
} colmap;

static int parse_map(const char *spec, const coning_table *t, colmap *m,
                     coning_err *err)
{
  for (int k = 0; k < CONING_AERO_NINPUT; k++)
    m->col[k] = -1, m->sign[k] = 1.0;
  m->explicit_map = spec[0] != '\0';
  for (const char *s = spec; *s;) {
    while (*s == ' ' || *s == ',')
      s++;
    if (!*s) break;
    const char *e = s + strcspn(s, ",");
    const char *eq = memchr(s, '=', (size_t)(e - s));
    char a[64], b[64];
    if (!eq || eq - s >= (long)sizeof a || e - eq - 1 >= (long)sizeof b)
      return coning_errk(err, CONING_EINPUT, "parameters.aero_columns",
                         "expected \"coefficient="
                         "column\" pairs separated by commas, got \"%.*s\"",
                         (int)(e - s), s);
    snprintf(a, sizeof a, "%.*s", (int)(eq - s), s);
    snprintf(b, sizeof b, "%.*s", (int)(e - eq - 1), eq + 1);
    for (char *q = a + strlen(a); q > a && q[-1] == ' ';)
      *--q = '\0';
    char *bb = b;
    while (*bb == ' ')
      bb++;
    for (char *q = bb + strlen(bb); q > bb && q[-1] == ' ';)
      *--q = '\0';
    double sg = 1.0;
    if (*bb == '-') sg = -1.0, bb++;
    const int k = coning_aero_index(a);
    if (k < 0 || strcmp(coning_aero_name(k), a))
      return coning_errk(err, CONING_EINPUT, "parameters.aero_columns",
                         "\"%s\" is not a coefficient "
                         "name (expected C_D0, C_Dd2, C_La, C_Ma, C_Mq_Mad, "
                         "C_Mq, C_Mad, C_Mpa, C_Npa, C_lp, C_X0, C_X2 or C_Na)",
                         a);
    const int c = coning_table_find(t, bb);
    if (c <= 0)
      return coning_errk(err, CONING_EINPUT, "parameters.aero_columns",
                         "%s=%s: %s has no column "
                         "\"%s\"",
                         a, bb, t->file, bb);
    if (m->col[k] >= 0)
      return coning_errk(err, CONING_EINPUT, "parameters.aero_columns",
                         "%s mapped twice", a);
    m->col[k] = c, m->sign[k] = sg;
    s = e;
  }
  /* the other columns by their names, if they are coefficient names or
   * aliases; with an explicit map, unknown names are left unread */
  for (size_t c = 1; c < t->ncols; c++) {
    int mapped = 0;
    for (int k = 0; k < CONING_AERO_NINPUT; k++)
      mapped |= m->col[k] == (int)c;
    if (mapped) continue;
    const int k = coning_aero_index(t->name[c]);
    if (k < 0) {
      if (m->explicit_map) continue;
      return coning_errk(err, CONING_EINPUT, "parameters.aero",
                         "%s:%d:%d: unknown column \"%s\" "
                         "(expected mach, then C_D0, C_Dd2, C_La, C_Ma, "
                         "C_Mq_Mad, C_Mq, C_Mad, C_Mpa, C_Npa, C_lp, C_X0, "
                         "C_X2, C_Na or an alias; or name it in "
                         "aero_columns)",
                         t->file, t->header_line, t->name_col[c], t->name[c]);
    }
    if (m->col[k] >= 0)
      return coning_errk(err, CONING_EINPUT, "parameters.aero",
                         "%s:%d:%d: column \"%s\" is %s "
                         "again (already column \"%s\")",
                         t->file, t->header_line, t->name_col[c], t->name[c],
                         coning_aero_name(k), t->name[m->col[k]]);
    m->col[k] = (int)c;
  }
  return CONING_OK;
}

void *coning_projectile_ws_alloc(const void *vp, coning_err *err)
{
  const coning_projectile_params *p = vp;
  coning_projectile_ws *w = calloc(1, sizeof *w);
  if (!w) {
    coning_errf(err, CONING_ENOMEM, "out of memory");
    return NULL;
  }
  coning_err e2;
  coning_err_clear(&e2);
  w->aero = coning_aero_interp_alloc(&p->aero, p->interp, &e2);
  if (!w->aero && p->aero.ntab) goto fail;
  w->atmos = coning_atmos_interp_alloc(&p->atm, p->interp, &e2);
  if (!w->atmos && p->atm.kind == CONING_ATMOS_TABLE) goto fail;
  return w;
fail:
  *err = e2;
  coning_projectile_ws_free(w);
  return NULL;
}

void coning_projectile_ws_free(void *vw)
{
  coning_projectile_ws *w = vw;
  if (!w) return;
  coning_interp_free(w->aero);
  coning_interp_free(w->atmos);
  free(w);
}

void coning_projectile_ws_reset(const void *p, void *vw, double t0)
{
  coning_projectile_ws *w = vw;
  (void)p, (void)t0;
  w->oor = 0;
  w->oor_t = w->oor_value = NAN;
}

static int setup_aero(coning_projectile_params *p, coning_err *err)
{
  coning_aero_input in[CONING_AERO_NINPUT];
  char where[CONING_AERO_NINPUT][48];
  int any_rate = 0;
  for (int k = 0; k < CONING_AERO_NINPUT; k++) {
    snprintf(where[k], sizeof where[k], "parameters.%s", coning_aero_name(k));
    in[k] = (coning_aero_input){p->cin[k], p->ncin[k], where[k], NULL, NULL};
    any_rate |= p->ncin[k] && coning_aero_is_rate(k);
  }
  coning_table *t = NULL;
  const double *mach = p->mach_in;
  size_t nmach = p->nmach_in;
  const char *mkey = "parameters.mach";
  int rc = CONING_OK;
  double negated[CONING_AERO_NINPUT][CONING_TABLE_MAX_ROWS];
  if (!is_none(p->aero_file, "none")) {
    if (!(t = malloc(sizeof *t)))
      return coning_errf(err, CONING_ENOMEM, "out of memory");
    if ((rc = coning_table_read(t, p->aero_file, err))) {
      coning_err_prefix(err, "parameters.aero: ");
      coning_err_set_key(err, "parameters.aero");
      goto out;
    }
    if (strcmp(t->name[0], "mach") && strcmp(t->name[0], "Mach") &&
        strcmp(t->name[0], "M")) {
      rc = coning_errk(err, CONING_EINPUT, "parameters.aero",
                       "%s:%d:1: expected the first column "
                       "to be the Mach number (named mach), got \"%s\"",
                       t->file, t->header_line, t->name[0]);
      goto out;
    }
    if (p->nmach_in) {
      rc = coning_errk(err, CONING_EINPUT, "parameters.mach",
                       "Mach knots in the deck and the "
                       "table %s: give the coefficients in one place",
                       t->file);
      goto out;
    }
    if (t->nrows > CONING_AERO_MAX_ROWS) {
      rc = coning_errk(err, CONING_EINPUT, "parameters.aero",
                       "%s: %zu rows, at most %d", t->file, t->nrows,
                       CONING_AERO_MAX_ROWS);
      goto out;
    }
    colmap m;
    if ((rc = parse_map(p->aero_columns, t, &m, err))) goto out;
    for (int k = 0; k < CONING_AERO_NINPUT; k++) {
      if (m.col[k] < 0) continue;
      if (p->ncin[k]) {
        rc = coning_errk(err, CONING_EINPUT, where[k],
                         "also column \"%s\" of %s: give it once",
                         t->name[m.col[k]], t->file);
        goto out;
      }
      const double *v = t->v[m.col[k]];
      if (m.sign[k] < 0) {
        for (size_t i = 0; i < t->nrows; i++)
          negated[k][i] = -v[i];
        v = negated[k];
      }
      in[k] =
          (coning_aero_input){v, t->nrows, "parameters.aero", t->file, t->line};
      any_rate |= coning_aero_is_rate(k);
    }
    mach = t->v[0];
    nmach = t->nrows;
    mkey = "parameters.aero";
  } else if (p->aero_columns[0]) {
    rc = coning_errk(err, CONING_EINPUT, "parameters.aero_columns",
                     "names columns of a table, but "
                     "parameters.aero is none");
    goto out;
  }
  p->rate_factor = rate_factor(p->rate_convention);
  if (p->rate_convention[0] && p->rate_factor == 0.0) {
    rc = coning_errk(err, CONING_EINPUT, "parameters.rate_convention",
                     "expected qd/V (McCoy, BRL) "
                     "or qd/2V (NACA, seed 003, PRODAS-type decks), got %s",
                     p->rate_convention);
    goto out;
  }
  if (any_rate && p->rate_factor == 0.0) {
    rc = coning_errk(err, CONING_EINPUT, "parameters.rate_convention",
                     "missing: the rate "
                     "coefficients (C_Mq_Mad, C_Mq, C_Mad, C_Mpa, C_Npa, "
                     "C_lp) need their normalisation: qd/V (McCoy, BRL) or "
                     "qd/2V (NACA, seed 003, PRODAS-type decks)");
    goto out;
  }
  if (p->rate_factor == 0.0) p->rate_factor = 1.0;
  coning_aero_opts o = {p->rate_factor,
                        0.0,
                        p->hold_below,
                        p->hold_above,
                        "parameters.mach_hold_below",
                        "parameters.mach_hold_above"};
  if (given(p->x_cg) && given(p->x_ref)) o.dx_cal = (p->x_cg - p->x_ref) / p->d;
  if ((rc = coning_aero_build(&p->aero, nmach, mach, mkey, in, &o, err)))
    goto out;
  if (!p->aero.n && (given(p->hold_below) || given(p->hold_above))) {
    rc = coning_errk(err, CONING_EINPUT,
                     given(p->hold_below) ? "parameters.mach_hold_below"
                                          : "parameters.mach_hold_above",
                     "a hold extends a Mach table, and every coefficient is "
                     "a constant");
    goto out;
  }
out:
  free(t);
  return rc;
}

static int setup_atmosphere(coning_projectile_params *p, coning_err *err)
{
  if (is_none(p->atmosphere, "isa")) {
    coning_atmos_isa(&p->atm);
    return CONING_OK;
  }
  coning_table *t = malloc(sizeof *t);
  if (!t) return coning_errf(err, CONING_ENOMEM, "out of memory");
  int rc = coning_table_read(t, p->atmosphere, err);
  if (!rc) rc = coning_atmos_from_table(&p->atm, t, err);
  if (rc) {
    coning_err_prefix(err, "parameters.atmosphere: ");
    coning_err_set_key(err, "parameters.atmosphere");
  }
  free(t);
  return rc;
}

int coning_projectile_setup(coning_projectile_params *p, double V_spin,
                            coning_err *err)
{
  int rc;
  if (p->I_x > 2.0 * p->I_y)
    return coning_errk(err, CONING_EINPUT, "parameters.I_x",
                       "%g kg m^2 exceeds 2 I_y = %g kg m^2 "
                       "(triangle inequality of a rigid axisymmetric body)",
                       p->I_x, 2.0 * p->I_y);
  p->S_eff = given(p->S) ? p->S : 0.25 * M_PI * p->d * p->d;
  p->d_tw = given(p->d_twist) ? p->d_twist : p->d;
  p->body = (coning_bal_body){p->m, p->d, p->S_eff, p->I_x, p->I_y};
  if (given(p->x_ref) && !given(p->x_cg))
    return coning_errk(err, CONING_EINPUT, "parameters.x_ref",
                       "the table's moment reference needs "
                       "the vehicle's CG x_cg too (both aft of the nose, m)");

  /* spin: exactly one of p, twist, twist_length */
  const int np = given(p->p_in) + given(p->twist) + given(p->twist_length);
  if (np != 1)
    return coning_errk(err, CONING_EINPUT,
                       np && !given(p->p_in) ? "parameters.twist"
                                             : "parameters.p",
                       "%s the spin: give one of p (rad/s), twist (calibres "
                       "per turn) or twist_length (m per turn)",
                       np ? "more than one input for" : "missing:");
  if (given(p->twist) && !(p->twist != 0.0 && isfinite(p->twist)))
    return coning_errk(err, CONING_EINPUT, "parameters.twist",
                       "expected a non-zero number of "
                       "calibres per turn (< 0 left-hand), got %g",
                       p->twist);
  if (given(p->twist_length) &&
      !(p->twist_length != 0.0 && isfinite(p->twist_length)))
    return coning_errk(err, CONING_EINPUT, "parameters.twist_length",
                       "expected a non-zero length "
                       "per turn (< 0 left-hand), got %g m",
                       p->twist_length);
  if (given(p->p_in) && !isfinite(p->p_in))
    return coning_errk(err, CONING_EINPUT, "parameters.p", "not finite");
  p->p0 = given(p->p_in)    ? p->p_in
          : given(p->twist) ? coning_twist_spin_cal(V_spin, p->twist, p->d_tw)
                            : coning_twist_spin_len(V_spin, p->twist_length);
  if ((rc = setup_aero(p, err))) return rc;
  return setup_atmosphere(p, err);
}

int coning_projectile_aero_at(const coning_projectile_params *p,
                              const coning_projectile_ws *w, double z, double v,
                              coning_air *air, double *mach,
                              double c[CONING_AERO_NCOEF], int *which)
{
  if (coning_atmos_eval(&p->atm, w->atmos, z, air)) {
    *which = 2;
    *mach = NAN;
    return CONING_EINPUT;
  }
  *mach = v / air->a;
  if (coning_aero_eval(&p->aero, w->aero, *mach, c)) {
    *which = 1;
    return CONING_EINPUT;
  }
  *which = 0;
  return CONING_OK;
}

void coning_projectile_range_msg(const coning_projectile_params *p, int which,
                                 double value, double t, char *buf, size_t len)
{
  const char *src =
      is_none(p->aero_file, "none") ? "parameters.mach" : p->aero_file;
  if (which == 1) {
    const coning_aero *a = &p->aero;
    char hold[160] = "";
    if (!isnan(p->hold_below) || !isnan(p->hold_above))
      snprintf(hold, sizeof hold, ", held to Mach %g..%g", a->mach_lo,
               a->mach_hi);
    char when[64] = "";
    if (!isnan(t)) snprintf(when, sizeof when, " at t = %.6g s", t);
    snprintf(buf, len,
             "the aerodynamic table (%s) covers Mach %g..%g%s; the flight %s "
             "Mach %.5g%s (extend the table, or hold its end rows explicitly "
             "with mach_hold_below/mach_hold_above)",
             src, a->knot_lo, a->knot_hi, hold,
             isnan(t) ? "condition is at" : "reaches", value, when);
  } else {
    char when[64] = "";
    if (!isnan(t)) snprintf(when, sizeof when, " at t = %.6g s", t);
    snprintf(buf, len,
             "the atmosphere (%s) covers altitudes %.6g..%.6g m; the flight "
             "%s %.6g m%s",
             is_none(p->atmosphere, "isa") ? "ISA, -5..32 km geopotential"
                                           : p->atmosphere,
             p->atm.z_min, p->atm.z_max,
             isnan(t) ? "condition is at" : "reaches", value, when);
  }
}

static double dot3(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void cross3(const double a[3], const double b[3], double c[3])
{
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

void coning_projectile_local(const coning_projectile_params *p,
                             const coning_projectile_ws *ws, const double y[],
                             double out[CONING_P6_NOUT])
{
  const double *V = &y[CONING_P6_VX], *h = &y[CONING_P6_HX];
  const double en = sqrt(dot3(&y[CONING_P6_EX], &y[CONING_P6_EX]));
  const double e[3] = {y[CONING_P6_EX] / en, y[CONING_P6_EY] / en,
                       y[CONING_P6_EZ] / en};
  const double v = sqrt(dot3(V, V));
  const double vh[3] = {V[0] / v, V[1] / v, V[2] / v};
  /* trajectory frame: right = v-hat x z-hat (horizontal), up = right x
   * v-hat; straight up or down, right is -y (the launch frame's) */
  double right[3];
  const double zh[3] = {0, 0, 1};
  cross3(vh, zh, right);
  double rn = sqrt(dot3(right, right));
  if (rn < 1e-12) right[0] = 0, right[1] = -1, right[2] = 0, rn = 1;
  for (int i = 0; i < 3; i++)
    right[i] /= rn;
  double up[3], vx[3];
  cross3(right, vh, up);
  cross3(vh, e, vx);
  const double ca = dot3(vh, e);
  out[CONING_P6_O_RANGE] = y[CONING_P6_X];
  out[CONING_P6_O_DRIFT] = -y[CONING_P6_Y];
  out[CONING_P6_O_ALT] = y[CONING_P6_Z];
  out[CONING_P6_O_SPEED] = v;
  out[CONING_P6_O_YAW] = atan2(sqrt(dot3(vx, vx)), ca);
  out[CONING_P6_O_YAW_RIGHT] = dot3(e, right);
  out[CONING_P6_O_YAW_UP] = dot3(e, up);
  const double spin = dot3(h, e) / p->I_x;
  out[CONING_P6_O_SPIN] = spin;
  const double theta = asin(fmax(-1.0, fmin(1.0, vh[2])));
  out[CONING_P6_O_THETA] = theta;
  out[CONING_P6_O_PATH] = y[CONING_P6_S];
  coning_air air;
  double mach, c[CONING_AERO_NCOEF];
  int which;
  static const int from_aero[] = {
      CONING_P6_O_MACH,   CONING_P6_O_SG,          CONING_P6_O_SD,
      CONING_P6_O_MARGIN, CONING_P6_O_LAMF,        CONING_P6_O_LAMS,
      CONING_P6_O_OMF,    CONING_P6_O_OMS,         CONING_P6_O_REP_RIGHT,
      CONING_P6_O_REP_UP, CONING_P6_O_REP_CLASSIC, CONING_P6_O_DECEL};
  for (size_t k = 0; k < sizeof from_aero / sizeof *from_aero; k++)
    out[from_aero[k]] = NAN;
  if (coning_projectile_aero_at(p, ws, y[CONING_P6_Z], v, &air, &mach, c,
                                &which)) {
    out[CONING_P6_O_MACH] = mach;
    return; /* outside the tables: the run stops there */
  }
  out[CONING_P6_O_MACH] = mach;
  const coning_bal_flight f = {air.rho, v, spin, p->g, theta};
  coning_bal_groups g;
  coning_bal_groups_eval(&p->body, c, p->aero.split_damping, &f, &g);
  const double Sg = coning_bal_sg(g.P, g.M), Sd = coning_bal_sd(g.H, g.T);
  out[CONING_P6_O_SG] = Sg;
  out[CONING_P6_O_SD] = Sd;
  out[CONING_P6_O_MARGIN] = coning_bal_margin(Sg, Sd);
  double re[2], im[2];
  coning_bal_roots(g.P, g.M, g.H, g.T, g.E, re, im);
  const double vd = v / p->d;
  out[CONING_P6_O_LAMF] = re[0] * vd;
  out[CONING_P6_O_LAMS] = re[1] * vd;
  out[CONING_P6_O_OMF] = im[0] * vd;
  out[CONING_P6_O_OMS] = im[1] * vd;
  double rr, rd;
  coning_bal_repose(&g, &rr, &rd);
  out[CONING_P6_O_REP_RIGHT] = rr;
  out[CONING_P6_O_REP_UP] = -rd;
  out[CONING_P6_O_REP_CLASSIC] = coning_bal_repose_classical(&g);
  /* deceleration along the path from the drag (and yaw drag) and gravity:
   * -(dV/dt . v-hat) */
  const double q = 0.5 * air.rho * v * v;
  const double s2 = dot3(vx, vx);
  const double CD = c[CONING_AERO_CD0] + c[CONING_AERO_CDD2] * s2;
  out[CONING_P6_O_DECEL] = q * p->S_eff * CD / p->m + p->g * vh[2];
}
