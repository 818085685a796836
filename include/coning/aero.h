/* coning/aero.h -- the aerodynamic coefficients of a spinning projectile,
 * constant or tabulated against Mach number, in one convention.
 *
 * Convention inside coning (McCoy, Modern Exterior Ballistics ch. 2; BRL
 * MR-1582 App. I): per radian, reference diameter d and area S = pi d^2/4,
 * angular rates normalised as p d/V and q d/V, moments about the CG, signs
 *   C_Ma  > 0  overturning (every spin-stabilised shell)
 *   C_Mpa > 0  Magnus moment turning the nose about the flight path in the
 *              direction of spin;  C_Npa > 0 Magnus force in that direction
 *   C_Mq + C_Mad < 0 damping;  C_lp < 0 spin damping;  C_D0, C_Dd2 >= 0
 * with C_D = C_D0 + C_Dd2 sin^2(alpha_t) and the lift slope C_La in wind
 * axes.
 *
 * Inputs may come in other conventions, converted on the way in:
 *   rate coefficients per q d/2V (NACA, seed 003, PRODAS-type decks):
 *     C(qd/V) = C(qd/2V)/2 for C_Mq, C_Mad, C_Mq_Mad, C_Mpa, C_Npa, C_lp
 *   body axes (axial C_X = C_X0 + C_X2 sin^2 a, normal slope C_Na):
 *     C_D0 = C_X0, C_La = C_Na - C_X0, C_Dd2 = C_X2 + C_Na - C_X0/2
 *   a moment reference x_ref other than the CG x_cg (stations aft of the
 *   nose, dx = (x_cg - x_ref)/d calibres):
 *     C_Ma += dx C_Na,  C_Mpa += dx C_Npa
 * Conversions are applied at the table's knots, before interpolation.
 * Derivations: docs/projectile.md section 2.
 *
 * Thread safety: reentrant -- every function reads only its arguments (the
 * const parameter structs may be shared by any number of threads) and writes
 * only the caller's outputs; no static state. */
#ifndef CONING_AERO_H
#define CONING_AERO_H

#include <stddef.h>
#include "coning/err.h"
#include "coning/table.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The coefficients (wind axes, per q d/V) and the body-axis inputs. */
enum {
  CONING_AERO_CD0 = 0, /* zero-yaw drag */
  CONING_AERO_CDD2,    /* yaw drag, per rad^2 */
  CONING_AERO_CLA,     /* lift slope */
  CONING_AERO_CMA,     /* overturning moment slope, > 0 overturning */
  CONING_AERO_CMQ_MAD, /* pitch damping sum C_Mq + C_Mad */
  CONING_AERO_CMQ,     /* C_Mq alone (0 unless given separately) */
  CONING_AERO_CMAD,    /* C_Mad alone (0 unless given separately) */
  CONING_AERO_CMPA,    /* Magnus moment */
  CONING_AERO_CNPA,    /* Magnus force */
  CONING_AERO_CLP,     /* spin damping */
  CONING_AERO_NCOEF,
  /* inputs only, converted to the wind-axis set */
  CONING_AERO_CX0 = CONING_AERO_NCOEF, /* zero-yaw axial force */
  CONING_AERO_CX2,                     /* axial force, yaw term */
  CONING_AERO_CNA,                     /* normal-force slope */
  CONING_AERO_NINPUT
};

/* Canonical name of input k ("C_D0"); NULL out of range. */
const char *coning_aero_name(int k);
/* Input index of a canonical name or a column-header alias (CD0, CLa, CMa,
 * CMq_CMad, CMpa, CNpa, Clp, CA, CA2, CNa, ...: docs/projectile.md), or -1. */
int coning_aero_index(const char *name);
/* 1 if input k is normalised by an angular rate (scaled by the rate
 * convention). */
int coning_aero_is_rate(int k);

enum { CONING_AERO_MAX_ROWS = 128 };

/* The set a model uses: plain data. n = 0: every coefficient constant
 * (c[k][0]); otherwise c[k][0..n-1] at mach[] for tabulated[k], c[k][0]
 * for the others. */
typedef struct {
  size_t n;
  double mach[CONING_AERO_MAX_ROWS];
  int tabulated[CONING_AERO_NCOEF];
  double c[CONING_AERO_NCOEF][CONING_AERO_MAX_ROWS];
  int given[CONING_AERO_NINPUT]; /* what the inputs held: 0, 1 const, 2 table */
  int split_damping;             /* C_Mq and C_Mad given separately */
  double knot_lo, knot_hi;       /* first and last Mach knot */
  double mach_lo, mach_hi;       /* Mach range answered, with the holds */
  int col[CONING_AERO_NCOEF];    /* column in the interpolant, -1: constant */
  size_t ntab;
} coning_aero;

/* One input: n = 0 absent, n = 1 a constant, else n values at the knots.
 * key is the deck key an error about it names ("parameters.C_D0", or
 * "parameters.aero" for a table column); where, if not NULL, the file it
 * came from, with line[] the source line of each knot. */
typedef struct {
  const double *v;
  size_t n;
  const char *key;
  const char *where; /* a table's file, or NULL (the deck) */
  const int *line;   /* per knot, or NULL */
} coning_aero_input;

typedef struct {
  double rate_factor; /* 1 (q d/V) or 0.5 (q d/2V): multiplies rate inputs */
  double dx_cal;      /* (x_cg - x_ref)/d, calibres (0: no transfer) */
  double hold_below;  /* Mach down to which the first row is held (NAN none) */
  double hold_above;  /* Mach up to which the last row is held (NAN none) */
  const char *key_hold_below, *key_hold_above; /* their deck keys */
} coning_aero_opts;

/* Build the set from the inputs on nmach knots (nmach 0 if every input is
 * a constant). Refuses: negative drag (C_D0, C_Dd2, C_X0, C_X2), non-finite
 * values, a quantity given in two forms (C_D0 and C_X0, C_La and C_Na, the
 * damping sum and its parts), a missing required coefficient (C_D0, C_La,
 * C_Ma, pitch damping, C_Mpa; C_Dd2, C_Npa, C_lp default to 0), a count
 * that is neither 1 nor nmach, Mach knots not strictly increasing, holds
 * inside the table. Errors name the input's key (coning_errk). */
int coning_aero_build(coning_aero *a, size_t nmach, const double *mach,
                      const char *mach_key,
                      const coning_aero_input in[CONING_AERO_NINPUT],
                      const coning_aero_opts *o, coning_err *err);

/* Interpolant over the tabulated coefficients (NULL without error when
 * there are none). kind: CONING_INTERP_*. */
coning_interp *coning_aero_interp_alloc(const coning_aero *a, int kind,
                                        coning_err *err);

/* Coefficients at a Mach number into c[CONING_AERO_NCOEF]. CONING_OK, or
 * CONING_EINPUT if mach lies outside [mach_lo, mach_hi] (c then NAN). Held
 * rows are the end values. Pure. */
int coning_aero_eval(const coning_aero *a, const coning_interp *w, double mach,
                     double c[CONING_AERO_NCOEF]);

#ifdef __cplusplus
}
#endif
#endif
