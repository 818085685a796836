/* coning/atmosphere.h -- air density and speed of sound against altitude:
 * the ISA standard atmosphere (ISO 2533:1975 = ICAO Doc 7488 = U.S.
 * Standard Atmosphere 1976, identical below 32 km) or a user table.
 *
 * ISA: constants g0 = 9.80665 m/s^2, R = 287.05287 J/(kg K), gamma = 1.4,
 * sea level 288.15 K and 101325 Pa; geometric altitude z is converted to
 * geopotential H = r0 z/(r0 + z), r0 = 6356766 m. Layers (base H, lapse):
 * 0 m -6.5 K/km, 11 km 0, 20 km +1 K/km, valid from -5 km to 32 km
 * geopotential. T = T_b + L (H - H_b); p = p_b (T/T_b)^(-g0/(R L)), or
 * p_b exp(-g0 (H - H_b)/(R T_b)) where L = 0; rho = p/(R T); a =
 * (gamma R T)^1/2. docs/projectile.md section 10.
 *
 * A table (coning/table.h CSV): first column the geometric altitude in m
 * (`altitude`, `z` or `h`), then `rho` (kg/m^3) and `a` (m/s) or `T` (K,
 * giving a = (gamma R T)^1/2); SI only; interpolated like the Mach tables;
 * outside its altitudes it is refused, not extrapolated.
 *
 * Thread safety: reentrant -- every function reads only its arguments (the
 * const parameter structs may be shared by any number of threads) and writes
 * only the caller's outputs; no static state. A tabulated atmosphere is
 * read-only once loaded. */
#ifndef CONING_ATMOSPHERE_H
#define CONING_ATMOSPHERE_H

#include <stddef.h>
#include "coning/err.h"
#include "coning/table.h"

#ifdef __cplusplus
extern "C" {
#endif

#define CONING_ISA_G0    9.80665   /* standard gravity, m/s^2 */
#define CONING_ISA_R     287.05287 /* specific gas constant of air, J/(kg K) */
#define CONING_ISA_GAMMA 1.4       /* ratio of specific heats */
#define CONING_ISA_T0    288.15    /* sea-level temperature, K */
#define CONING_ISA_P0    101325.0  /* sea-level pressure, Pa */
#define CONING_ISA_R0    6356766.0 /* Earth radius for geopotential, m */
#define CONING_ISA_HMIN  (-5000.0) /* validity, geopotential m */
#define CONING_ISA_HMAX  32000.0

typedef struct {
  double T;   /* temperature, K (NAN: a table without it) */
  double p;   /* pressure, Pa (NAN: a table without it) */
  double rho; /* density, kg/m^3 */
  double a;   /* speed of sound, m/s */
} coning_air;

/* Geopotential altitude of geometric altitude z (m). */
double coning_isa_geopotential(double z);
/* ISA at geometric altitude z (m). CONING_OK, or CONING_EINPUT outside
 * [CONING_ISA_HMIN, CONING_ISA_HMAX] geopotential (air then NAN). */
int coning_isa(double z, coning_air *air);
/* The same at geopotential altitude H (m). */
int coning_isa_geopot(double H, coning_air *air);

/* An atmosphere: ISA or a table (plain data, no owned memory). */
enum { CONING_ATMOS_ISA = 0, CONING_ATMOS_TABLE };
typedef struct {
  int kind;
  size_t n;                          /* table rows */
  double z[CONING_TABLE_MAX_ROWS];   /* geometric altitude, m */
  double rho[CONING_TABLE_MAX_ROWS]; /* kg/m^3 */
  double a[CONING_TABLE_MAX_ROWS];   /* m/s */
  double z_min, z_max;               /* range answered, geometric m */
} coning_atmos;

void coning_atmos_isa(coning_atmos *at);
/* From a table as read (coning_table_read): checks names and values
 * (rho, a, T > 0) with file:line:col. */
int coning_atmos_from_table(coning_atmos *at, const coning_table *t,
                            coning_err *err);
/* The interpolant a table atmosphere needs (NULL with no error for ISA):
 * columns rho, a. */
coning_interp *coning_atmos_interp_alloc(const coning_atmos *at, int kind,
                                         coning_err *err);
/* Air at geometric altitude z. w: the interpolant of a table atmosphere
 * (ignored for ISA). CONING_OK, or CONING_EINPUT outside the range (air
 * NAN). Pure. */
int coning_atmos_eval(const coning_atmos *at, const coning_interp *w, double z,
                      coning_air *air);

#ifdef __cplusplus
}
#endif
#endif
