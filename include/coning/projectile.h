/* coning/projectile.h -- spinning projectiles to the standard of exterior
 * ballistics: the models projectile_linear (McCoy's linearised pitching and
 * yawing motion with drag at one flight condition, coning/ballistics.h) and
 * projectile_6dof (the rigid-body trajectory with drag, gravity, the
 * atmosphere and Mach tables, non-rolling: no revolution is resolved), and
 * the analyses projectile_stability and trajectory. Equations, conventions
 * and decks: docs/projectile.md.
 *
 * Both models share one parameter struct and these deck inputs:
 *   vehicle      m, d, S (default pi d^2/4), I_x, I_y, d_twist (bore
 *                calibre of the twist, default d), x_cg and x_ref
 *                (stations aft of the nose: the CG and the table's moment
 *                reference; given both and different, the moments move)
 *   spin         exactly one of p (rad/s), twist (calibres per turn, < 0
 *                left-hand) or twist_length (m per turn)
 *   aerodynamics aero: a CSV table against Mach (coning/table.h) or none;
 *                aero_columns "C_Mpa=Cnpa_0, C_Npa=-CYpa" maps a table's
 *                own column names; mach: [...] and each coefficient
 *                (C_D0, C_Dd2, C_La, C_Ma, C_Mq_Mad or C_Mq + C_Mad, C_Mpa,
 *                C_Npa, C_lp; body axes C_X0, C_X2, C_Na) as a constant or
 *                a list on the mach knots; rate_convention qd/V or qd/2V
 *                (required with any rate coefficient); interp steffen|
 *                akima|linear; mach_hold_below/above (explicit, bounded
 *                holds of the end rows)
 *   atmosphere   isa (ISO 2533, default) or a CSV table; g (9.80665)
 * Conventions (coning/aero.h): per rad, per q d/V, BRL signs (C_Ma > 0
 * overturning), moments about the CG.
 *
 * Thread safety: reentrant -- every function reads only its arguments (the
 * const parameter structs may be shared by any number of threads) and writes
 * only the caller's outputs; no static state. */
#ifndef CONING_PROJECTILE_H
#define CONING_PROJECTILE_H

#include <stddef.h>
#include "coning/aero.h"
#include "coning/atmosphere.h"
#include "coning/ballistics.h"
#include "coning/model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The right-hand side's mutable and allocated part (interpolants and the
 * record of a query outside the tables): one per run. */
typedef struct coning_projectile_ws coning_projectile_ws;
struct coning_projectile_ws {
  coning_interp *aero;  /* NULL: every coefficient constant */
  coning_interp *atmos; /* NULL: ISA */
  /* the last right-hand-side query outside a table (0: none; 1 Mach, 2
   * altitude): t, the value asked for */
  int oor;
  double oor_t, oor_value;
};

/* State of projectile_6dof (non-rolling vector form, McCoy ch. 9): inertial
 * axes x downrange, y left, z up (flat Earth), position, velocity, angular
 * momentum about the CG and the axis direction (unit, renormalised in the
 * right-hand side, never in the state), and the path length. */
enum {
  CONING_P6_X = 0, /* position, m */
  CONING_P6_Y,
  CONING_P6_Z,
  CONING_P6_VX, /* velocity, m/s */
  CONING_P6_VY,
  CONING_P6_VZ,
  CONING_P6_HX, /* angular momentum, kg m^2/s */
  CONING_P6_HY,
  CONING_P6_HZ,
  CONING_P6_EX, /* axis of symmetry, nose forward */
  CONING_P6_EY,
  CONING_P6_EZ,
  CONING_P6_S, /* path length, m */
  CONING_P6_NSTATE
};

/* State of projectile_linear: the complex yaw xi = right + i down and its
 * rate, in time at the frozen speed V (t = s d/V). */
enum {
  CONING_PL_XR = 0, /* Re xi, rad */
  CONING_PL_XI,     /* Im xi, rad */
  CONING_PL_DXR,    /* Re xi-dot, rad/s */
  CONING_PL_DXI,    /* Im xi-dot, rad/s */
  CONING_PL_NSTATE
};

/* projectile_6dof output columns (indices into its outputs). */
enum {
  CONING_P6_O_RANGE = 0,
  CONING_P6_O_DRIFT,
  CONING_P6_O_ALT,
  CONING_P6_O_SPEED,
  CONING_P6_O_MACH,
  CONING_P6_O_YAW,
  CONING_P6_O_YAW_RIGHT,
  CONING_P6_O_YAW_UP,
  CONING_P6_O_SPIN,
  CONING_P6_O_SG,
  CONING_P6_O_SD,
  CONING_P6_O_MARGIN,
  CONING_P6_O_LAMF,
  CONING_P6_O_LAMS,
  CONING_P6_O_OMF,
  CONING_P6_O_OMS,
  CONING_P6_O_REP_RIGHT,
  CONING_P6_O_REP_UP,
  CONING_P6_O_REP_CLASSIC,
  CONING_P6_O_THETA,
  CONING_P6_O_PATH,
  CONING_P6_O_DECEL,
  CONING_P6_NOUT
};

enum { CONING_PRJ_MAX_ROWS = CONING_AERO_MAX_ROWS };

typedef struct {
  /* ---- vehicle ---- */
  double m;           /* mass, kg */
  double d;           /* reference diameter, m */
  double S;           /* reference area, m^2 (NAN: pi d^2/4) */
  double I_x, I_y;    /* axial and transverse moments of inertia, kg m^2 */
  double d_twist;     /* calibre the twist is counted in, m (NAN: d) */
  double x_cg, x_ref; /* CG and table moment reference aft of nose, m */
  /* ---- spin: exactly one ---- */
  double p_in;         /* rad/s */
  double twist;        /* calibres per turn (< 0 left-hand) */
  double twist_length; /* m per turn (< 0 left-hand) */
  /* ---- aerodynamics ---- */
  char aero_file[1024];   /* CSV table, or "none" */
  char aero_columns[512]; /* "canonical=[-]header, ..." */
  char rate_convention[16];
  int interp; /* CONING_INTERP_* */
  double hold_below, hold_above;
  double mach_in[CONING_PRJ_MAX_ROWS];
  size_t nmach_in;
  double cin[CONING_AERO_NINPUT][CONING_PRJ_MAX_ROWS];
  size_t ncin[CONING_AERO_NINPUT];
  /* ---- atmosphere and gravity ---- */
  char atmosphere[1024]; /* "isa" or a CSV table */
  double g;              /* m/s^2 */
  /* ---- projectile_linear: the flight condition ---- */
  double V;        /* speed, m/s */
  double altitude; /* geometric altitude, m (for rho, a) */
  double rho_in;   /* density, kg/m^3 (NAN: the atmosphere's) */
  double a_in;     /* speed of sound, m/s (NAN: the atmosphere's) */
  double theta;    /* inclination of the velocity, rad */
  /* ---- projectile_6dof: the launch ---- */
  double V0;       /* muzzle velocity, m/s */
  double QE;       /* quadrant elevation, rad */
  double z0;       /* launch altitude, m */
  double z_ground; /* impact altitude, m (NAN: z0) */
  /* ---- initial conditions ---- */
  double alpha0, beta0;  /* yaw up and right (components of x-hat), rad */
  double w_pitch, w_yaw; /* transverse angular velocity, rad/s (nose up,
                            nose right) */
  /* ---- derived ---- */
  coning_aero aero;
  coning_atmos atm;
  coning_bal_body body;
  double rate_factor; /* 1 or 0.5 */
  double p0;          /* spin used at t = 0, rad/s */
  double S_eff, d_tw; /* area and twist calibre used */
  /* projectile_linear at its flight condition */
  double mach, rho, a;
  double c[CONING_AERO_NCOEF];
  coning_bal_groups gr;
  double Sg, Sd, Sg_req, margin, Sg_eff;
  double sF_re, sF_im, sS_re, sS_im;     /* exact roots, per calibre */
  double mF_phi, mS_phi, mF_lam, mS_lam; /* McCoy's closed forms */
  double d_phi, d_lam;                   /* predicted exact - McCoy */
  double lamF_s, lamS_s, omF_s, omS_s;   /* exact, per second */
  double rep_right, rep_down, rep_classic;
  double vd;                               /* V/d, calibres per second */
  double xi0_re, xi0_im, dxi0_re, dxi0_im; /* initial xi, xi' (per cal) */
  coning_bal_epicycle epi;
  int stable;
  /* projectile_6dof */
  double mach0, rho0, a0;
} coning_projectile_params;

/* The shared part of both models' derive(): vehicle, spin at speed V_spin,
 * the coefficient set (the table is read and copied into the parameters:
 * a few kB, so a copy of the parameters is a complete clone and needs no
 * store), the atmosphere. Errors name the deck key (err->key). */
int coning_projectile_setup(coning_projectile_params *p, double V_spin,
                            coning_err *err);

/* The model hooks for the workspace: interpolants of the parameters'
 * tables (read-only in use) and the record of a query outside them
 * (cleared by reset at t0). */
void *coning_projectile_ws_alloc(const void *p, coning_err *err);
void coning_projectile_ws_free(void *w);
void coning_projectile_ws_reset(const void *p, void *w, double t0);

/* Coefficients and air at a state: altitude z (m), speed v (m/s). Returns
 * CONING_OK, or CONING_EINPUT (1: Mach outside the table, 2: altitude
 * outside the atmosphere, in *which). Pure. */
int coning_projectile_aero_at(const coning_projectile_params *p,
                              const coning_projectile_ws *w, double z, double v,
                              coning_air *air, double *mach,
                              double c[CONING_AERO_NCOEF], int *which);

/* The message for a flight outside the tables: "the aerodynamic table
 * (FILE) covers Mach a..b (holds ...); the flight reaches Mach M at t = T
 * s" (or the atmosphere's altitudes). which: 1 Mach, 2 altitude. */
void coning_projectile_range_msg(const coning_projectile_params *p, int which,
                                 double value, double t, char *buf, size_t len);

/* Local linear theory along a 6-DOF state y: S_g, S_d, margin, the exact
 * arms per second, the yaw of repose. Used by the outputs. */
void coning_projectile_local(const coning_projectile_params *p,
                             const coning_projectile_ws *ws, const double y[],
                             double out[CONING_P6_NOUT]);

extern const coning_model coning_model_projectile_linear;
extern const coning_model coning_model_projectile_6dof;

#ifdef __cplusplus
}
#endif
#endif
