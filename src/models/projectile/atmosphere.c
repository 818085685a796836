/* src/models/projectile/atmosphere.c -- ISA (ISO 2533:1975 / ICAO / US 1976 below
 * 32 km geopotential) and tabulated atmospheres. Equations: coning/
 * atmosphere.h; check values: tests/atmosphere_test.c against the printed
 * standard tables. */
#include <math.h>
#include <string.h>
#include "coning/atmosphere.h"

/* base of each layer: geopotential H_b (m) and lapse rate L (K/m) */
static const double layer_H[] = {0.0, 11000.0, 20000.0};
static const double layer_L[] = {-0.0065, 0.0, 0.001};
enum { NLAYER = 3 };

double coning_isa_geopotential(double z)
{
  return CONING_ISA_R0 * z / (CONING_ISA_R0 + z);
}

/* temperature and pressure at H inside layer k, from its base (T_b, p_b) */
static void in_layer(int k, double Tb, double pb, double H, double *T,
                     double *p)
{
  const double L = layer_L[k], dH = H - layer_H[k];
  if (L == 0.0) {
    *T = Tb;
    *p = pb * exp(-CONING_ISA_G0 * dH / (CONING_ISA_R * Tb));
  } else {
    *T = Tb + L * dH;
    *p = pb * pow(*T / Tb, -CONING_ISA_G0 / (CONING_ISA_R * L));
  }
}

int coning_isa_geopot(double H, coning_air *air)
{
  if (!(H >= CONING_ISA_HMIN && H <= CONING_ISA_HMAX)) {
    air->T = air->p = air->rho = air->a = NAN;
    return CONING_EINPUT;
  }
  /* walk up from sea level: the base of each layer is the top of the one
   * below (the troposphere also serves -5 km .. 0) */
  double Tb = CONING_ISA_T0, pb = CONING_ISA_P0, T = Tb, p = pb;
  for (int k = 0; k < NLAYER; k++) {
    const int last = k == NLAYER - 1 || H < layer_H[k + 1];
    in_layer(k, Tb, pb, last ? H : layer_H[k + 1], &T, &p);
    if (last) break;
    Tb = T, pb = p;
  }
  air->T = T;
  air->p = p;
  air->rho = p / (CONING_ISA_R * T);
  air->a = sqrt(CONING_ISA_GAMMA * CONING_ISA_R * T);
  return CONING_OK;
}

int coning_isa(double z, coning_air *air)
{
  return coning_isa_geopot(coning_isa_geopotential(z), air);
}

void coning_atmos_isa(coning_atmos *at)
{
  memset(at, 0, sizeof *at);
  at->kind = CONING_ATMOS_ISA;
  /* geometric altitudes of the geopotential limits: z = r0 H/(r0 - H) */
  at->z_min =
      CONING_ISA_R0 * CONING_ISA_HMIN / (CONING_ISA_R0 - CONING_ISA_HMIN);
  at->z_max =
      CONING_ISA_R0 * CONING_ISA_HMAX / (CONING_ISA_R0 - CONING_ISA_HMAX);
  /* the round trip z -> H may land an ulp outside: step inside */
  while (coning_isa_geopotential(at->z_max) > CONING_ISA_HMAX)
    at->z_max = nextafter(at->z_max, 0.0);
  while (coning_isa_geopotential(at->z_min) < CONING_ISA_HMIN)
    at->z_min = nextafter(at->z_min, 0.0);
}

static int find_any(const coning_table *t, const char *const *names)
{
  for (; *names; names++) {
    int k = coning_table_find(t, *names);
    if (k >= 0) return k;
  }
  return -1;
}

int coning_atmos_from_table(coning_atmos *at, const coning_table *t,
                            coning_err *err)
{
  static const char *const zn[] = {"altitude", "z", "h", NULL};
  static const char *const rn[] = {"rho", "density", NULL};
  static const char *const an[] = {"a", "sound_speed", NULL};
  static const char *const tn[] = {"T", "temperature", NULL};
  memset(at, 0, sizeof *at);
  at->kind = CONING_ATMOS_TABLE;
  const int kz = find_any(t, zn), kr = find_any(t, rn), ka = find_any(t, an),
            kt = find_any(t, tn);
  if (kz != 0)
    return coning_errf(err, CONING_EINPUT,
                       "%s:%d:1: expected the first column to be the geometric "
                       "altitude in m (named altitude, z or h), got \"%s\"",
                       t->file, t->header_line, t->name[0]);
  if (kr < 0 || (ka < 0 && kt < 0) || (ka >= 0 && kt >= 0))
    return coning_errf(err, CONING_EINPUT,
                       "%s:%d:1: expected columns rho (kg/m^3) and either a "
                       "(m/s) or T (K)%s",
                       t->file, t->header_line,
                       ka >= 0 && kt >= 0 ? ", not both a and T" : "");
  for (size_t k = 0; k < t->ncols; k++)
    if ((int)k != kz && (int)k != kr && (int)k != ka && (int)k != kt)
      return coning_errf(err, CONING_EINPUT,
                         "%s:%d:%d: unknown column \"%s\" (expected altitude, "
                         "rho and a or T)",
                         t->file, t->header_line, t->name_col[k], t->name[k]);
  const int kv = ka >= 0 ? ka : kt;
  at->n = t->nrows;
  for (size_t i = 0; i < t->nrows; i++) {
    const double r = t->v[kr][i], v = t->v[kv][i];
    if (!(r > 0.0) || !(v > 0.0))
      return coning_errf(
          err, CONING_EINPUT, "%s:%d:1: %s: expected a positive value, got %g",
          t->file, t->line[i], r > 0.0 ? t->name[kv] : "rho", r > 0.0 ? v : r);
    at->z[i] = t->v[kz][i];
    at->rho[i] = r;
    at->a[i] = ka >= 0 ? v : sqrt(CONING_ISA_GAMMA * CONING_ISA_R * v);
  }
  at->z_min = at->z[0];
  at->z_max = at->z[at->n - 1];
  return CONING_OK;
}

coning_interp *coning_atmos_interp_alloc(const coning_atmos *at, int kind,
                                         coning_err *err)
{
  if (at->kind != CONING_ATMOS_TABLE) return NULL;
  const double *y[2] = {at->rho, at->a};
  return coning_interp_alloc(at->n, at->z, 2, y, kind, err);
}

int coning_atmos_eval(const coning_atmos *at, const coning_interp *w, double z,
                      coning_air *air)
{
  if (at->kind == CONING_ATMOS_ISA) return coning_isa(z, air);
  air->T = air->p = NAN;
  if (!(z >= at->z_min && z <= at->z_max) || !w) {
    air->rho = air->a = NAN;
    return CONING_EINPUT;
  }
  double v[2];
  coning_interp_eval(w, z, v);
  air->rho = v[0];
  air->a = v[1];
  return CONING_OK;
}
