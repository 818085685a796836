/* coning/spinner.h -- the configurable spinner: one rigid platform with a
 * full inertia tensor, rotors on fixed axes (bearing friction, motor laws),
 * dampers of six kinds on the platform or on a named rotor, flexible
 * appendages from modal-data files, external and environment torques, a
 * yo-yo despin and a burn as events. Exact nonlinear equations of motion by
 * Kane's method with the system mass centre fixed (docs/spinner.md; the
 * derivation, the element catalogue and the sources).
 *
 * The deck describes the vehicle with records under parameters: (see
 * `coning models spinner` for every field):
 *   rotors:     [{name, axis, at, C, A, mass, friction, spin, motor: {...}}]
 *   dampers:    [{type: ring|viscous_wheel|spring_mass|pendulum|
 *                        ball_in_tube|slug, on: platform|<rotor>, ...}]
 *   appendages: [{file, on, at, frame, delta, eta0, deta0}]
 *   torques:    [{type: constant|table|gravity_gradient, frame, ...}]
 *   yoyo:       {mass, radius, length, t_release, release, ...}
 *   burn:       {t_start, t_end, mass_end, J_end, nozzle, ...}
 *
 * Generalised speeds u (docs/spinner.md section 3, in this order):
 *   [ w (3) | Omega_i (rotors) | s (1-dof dampers: spring_mass x,
 *     pendulum and ball theta) | eta (appendage modes) | yo-yo (1) |
 *     f (ring and viscous-wheel relative rates) | slug w_s (3 each) ]
 * The first nM (all but the slugs') enter the mass matrix; the slugs'
 * rows are explicit (docs/spinner.md 5.6). Coordinates (one per speed in
 * blocks 2-5, in the same order): rotor angles phi_i, damper coordinates,
 * modal coordinates eta, the yo-yo angle. The state y is
 *   [ q (4, scalar first, body to inertial) | coordinates (ncoord) |
 *     u (nu) | controller states (nz) | work integrals (3: dissipated
 *     energy, motor work, external-torque work) | yo-yo phase (1 if any) ]
 * with the offsets in the derived parameters (i_coord, i_u, ...).
 *
 * Thread safety: reentrant -- derived parameters are read-only and may be
 * shared; the right-hand side's scratch is per workspace (one per
 * thread). */
#ifndef CONING_SPINNER_H
#define CONING_SPINNER_H

#include <stddef.h>
#include "coning/err.h"
#include "coning/model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Capacities (the parameters own no memory: fixed arrays). */
enum {
  CONING_SPINNER_MAX_ROTORS = 4,
  CONING_SPINNER_MAX_DAMPERS = 8,
  CONING_SPINNER_MAX_APPS = 4,
  CONING_SPINNER_MAX_TORQUES = 4,
  CONING_SPINNER_MAX_TABLE = 64, /* points of a motor or torque table */
  CONING_SPINNER_MAX_MODES = 24, /* modes of one appendage kept */
  CONING_SPINNER_MAX_NM = 64,    /* speeds in the mass matrix (nM) */
  CONING_SPINNER_NAME = 32,
  CONING_SPINNER_PATH = 256,
  CONING_SPINNER_OUT_DAMPERS = 6, /* dampers with output columns */
  CONING_SPINNER_OUT_ROTORS = 4,
  CONING_SPINNER_OUT_ETA = 4
};

/* Damper kinds (the `type:` of a damper record, in this order). */
enum {
  CONING_SPINNER_RING = 0, /* viscous ring: fluid annulus (seed 000) */
  CONING_SPINNER_WHEEL,    /* viscous wheel: free rotor, bearing friction */
  CONING_SPINNER_SPRING,   /* spring-mass along an axis (seed 002) */
  CONING_SPINNER_PENDULUM, /* point mass on a hinged arm */
  CONING_SPINNER_BALL,     /* ball in a circular tube (seed 003) */
  CONING_SPINNER_SLUG,     /* rigid sphere in a spherical cavity */
  CONING_SPINNER_NDAMPER_KINDS
};

/* Motor laws (`law:` of a rotor's motor record). */
enum {
  CONING_SPINNER_MOTOR_NONE = 0,
  CONING_SPINNER_MOTOR_CONSTANT,
  CONING_SPINNER_MOTOR_TABLE,
  CONING_SPINNER_MOTOR_SPEED,
  CONING_SPINNER_MOTOR_DESPIN
};

/* Torque kinds. */
enum {
  CONING_SPINNER_TORQUE_CONSTANT = 0,
  CONING_SPINNER_TORQUE_TABLE,
  CONING_SPINNER_TORQUE_GG
};

/* Yo-yo phases (the last state slot; docs/spinner.md, events). */
enum {
  CONING_SPINNER_YOYO_HELD = 0,
  CONING_SPINNER_YOYO_UNWINDING,
  CONING_SPINNER_YOYO_HINGED,
  CONING_SPINNER_YOYO_RELEASED
};

/* A rotor's motor law. */
typedef struct {
  int kind;  /* CONING_SPINNER_MOTOR_* */
  double g0; /* constant torque, or the feed-forward of speed/despin, N m */
  double tab_t[CONING_SPINNER_MAX_TABLE], tab_g[CONING_SPINNER_MAX_TABLE];
  size_t ntab_t, ntab_g; /* table: times (s, ascending), torques (N m) */
  double cmd;            /* speed: commanded Omega, rad/s (NAN: initial) */
  double kp, ki;         /* speed: N m s/rad, N m/rad */
  double k_lag, tau_lag; /* speed: lag branch k/(1 + tau s), N m s/rad, s */
  int control;           /* despin: 0 third_order, 1 proportional */
  double K_T, C_T;       /* despin proportional (002 Eq. 10) */
  double K_c, omega_p, delta_p, omega_z, delta_z; /* 002 Eqs. (11)-(13) */
  double theta_c;                                 /* commanded angle, rad */
  /* derived */
  double b_ctl[3]; /* third-order output coefficients */
  double cmd_d;    /* the command in use */
} coning_spinner_motor;

typedef struct {
  int kind; /* one kind */
  char name[CONING_SPINNER_NAME];
  double axis[3], at[3], ref[3];
  size_t naxis, nat, nref;
  double C, A;     /* axial and transverse inertia, kg m^2 */
  double J_xy[3];  /* rotor-frame products Jxy, Jxz, Jyz (unbalance) */
  size_t nJ_xy;    /* (tensor sign, about the rotor's mass centre) */
  double mass;     /* kg (its mass centre on the axis at `at`) */
  double friction; /* bearing viscous coefficient c_i, N m s/rad */
  double spin0;    /* initial Omega relative to the platform, rad/s */
  double angle0;   /* initial rotor angle phi, rad */
  coning_spinner_motor motor;
  size_t has_motor;
  /* derived */
  double a[3];  /* unit axis, b components */
  double R0[9]; /* rotor frame -> b at phi = 0 (column 3 = a) */
  double J[9];  /* inertia in the rotor frame */
  int iz;       /* first controller state (offset in the z block), -1 */
} coning_spinner_rotor;

typedef struct {
  int kind; /* CONING_SPINNER_RING ... */
  char on[CONING_SPINNER_NAME];
  double at[3], axis[3], ref[3];
  size_t nat, naxis, nref;
  double mass;     /* kg */
  double length;   /* pendulum arm l, ball-tube radius R_t, m */
  double beta, Aw; /* ring/wheel axial, transverse inertia; slug J_s */
  double gamma;    /* ring/wheel viscous coefficient, N m s/rad; slug nu */
  double k, c;     /* spring N/m or N m/rad; dashpot N s/m or N m s/rad;
                      ball: c_b the fluid drag N s/m */
  int rod;         /* pendulum: mass, length are a uniform rod's */
  int rolling;     /* ball: rolling without slip (kappa = 2/5) */
  double theta_max, k_stop; /* ball: end stops (INFINITY: full ring) */
  double q0, rate0;         /* initial coordinate, relative rate */
  double w0[3];             /* slug: initial rate relative to the carrier */
  size_t nw0;
  /* derived */
  int carrier;               /* -1 platform, else the rotor index */
  double p[3];               /* carrier-frame point: anchor, hinge, centre */
  double n[3], e0[3], e1[3]; /* unit axis; reference; n x e0 */
  double m_eff, l_eff;       /* point mass, arm (rod equivalence) */
  double c_eff;              /* generalised damping (ball: c_b R^2) */
  double Aw_eff;             /* ring transverse inertia in use */
  double kappa;              /* ball rolling inertia factor */
  int iq, iu;                /* coordinate index (-1), speed index */
} coning_spinner_damper;

typedef struct coning_spinner_app_data coning_spinner_app_data;

typedef struct {
  int kind;
  char file[CONING_SPINNER_PATH];
  char on[CONING_SPINNER_NAME];
  double at[3], frame[9];
  size_t nat, nframe;
  double delta; /* override of every modal damping ratio (NAN: data) */
  double eta0[CONING_SPINNER_MAX_MODES], deta0[CONING_SPINNER_MAX_MODES];
  size_t neta0, ndeta0;
  /* derived */
  const coning_spinner_app_data *data; /* the case's store */
  int carrier;
  double C_KA[9]; /* appendage frame -> carrier frame */
  size_t nmodes;
  int iq, iu;
} coning_spinner_app;

typedef struct {
  int kind;  /* CONING_SPINNER_TORQUE_* */
  int frame; /* 0 body, 1 inertial */
  double value[3];
  size_t nvalue;
  double t[CONING_SPINNER_MAX_TABLE], x[CONING_SPINNER_MAX_TABLE],
      y[CONING_SPINNER_MAX_TABLE], z[CONING_SPINNER_MAX_TABLE];
  size_t nt, nx, ny, nz;
  double orbit_rate; /* gravity gradient: circular orbit rate, rad/s */
  double normal[3], radial[3]; /* orbit normal, radial at t = 0 (inertial) */
  size_t nnormal, nradial;
} coning_spinner_torque;

typedef struct {
  int kind;
  char on[CONING_SPINNER_NAME];
  double mass, radius, length; /* total of the two masses; R; cord l */
  double t_release;
  int release; /* 0 tangential (Fedor), 1 radial (hinged cord) */
  double at[3], axis[3], ref[3];
  size_t nat, naxis, nref;
  double anchor;   /* angle of the cord anchors from ref, rad */
  double max_wrap; /* largest wound angle l/R accepted, rad */
  /* derived */
  int carrier;
  double n[3], x[3], yv[3];      /* axis, in-plane basis (carrier frame) */
  double phi_L;                  /* l/R */
  double l_tangential, l_radial; /* complete-despin cords (R3), m */
  double w_final_tangential, w_final_radial; /* planar closed forms */
} coning_spinner_yoyo;

typedef struct {
  int kind;
  double t_start, t_end; /* s */
  double mass_end;       /* vehicle mass at t_end, kg */
  double J_end[6];       /* vehicle J11 J22 J33 J12 J13 J23 at t_end */
  size_t nJ_end;
  double nozzle[3]; /* nozzle exit from O, m (jet damping, 003 Eq. 23) */
  size_t nnozzle;
  double axis[3]; /* thrust (spin) axis for the swirl term */
  size_t naxis;
  double exit_radius, swirl; /* R_n, F (003 Eq. 24) */
  /* derived */
  double mB_end, IB_end[9]; /* platform at t_end */
  double a[3];
} coning_spinner_burn;

typedef struct {
  /* ---- inputs ---- */
  double M;       /* total vehicle mass, kg (NAN: only if nothing has mass) */
  double J_in[6]; /* vehicle inertia about O, everything frozen: J11 J22 J33
                     J12 J13 J23 (tensor sign), kg m^2 */
  coning_spinner_rotor rotor[CONING_SPINNER_MAX_ROTORS];
  size_t nrot;
  coning_spinner_damper damper[CONING_SPINNER_MAX_DAMPERS];
  size_t ndamp;
  coning_spinner_app app[CONING_SPINNER_MAX_APPS];
  size_t napp;
  coning_spinner_torque torque[CONING_SPINNER_MAX_TORQUES];
  size_t ntorque;
  coning_spinner_yoyo yoyo;
  size_t has_yoyo;
  coning_spinner_burn burn;
  size_t has_burn;
  double e_in[3]; /* cone axis (default: the first rotor's axis, else b3) */
  size_t ne;
  double w0[3], q0[4]; /* initial body rates (rad/s), attitude */
  size_t nw0, nq0;
  /* ---- derived ---- */
  double J[9];           /* vehicle inertia, full */
  double mB, rB[3];      /* platform remainder: mass, mass centre from O */
  double IB[9];          /* about its own mass centre */
  double IB_min;         /* smallest principal platform inertia */
  double Mtot;           /* M (or 1 when nothing has mass) */
  double e[3], eperp[3]; /* unit cone axis and a normal to it */
  double qn[4];          /* unit initial quaternion */
  double aN[3];          /* inertial direction of the first rotor axis */
  size_t nM, nu, ncoord, nz, nslug, nmodes;
  size_t i_coord, i_u, i_z, i_work, i_phase, dim;
  size_t u_rot, u_s, u_eta, u_yo, u_f, u_slug; /* block starts in u */
  int has_gg;
  double H0, E0;      /* initial |H| (N m s) and energy (J) */
  double nM_d, dim_d; /* for the summary */
  double l_tan_d, l_rad_d, wf_tan_d, wf_rad_d; /* yo-yo closed forms */
} coning_spinner_params;

extern const coning_model coning_model_spinner;

/* The workspace of a run (the model's ws): the mass matrix and scratch. */
typedef struct coning_spinner_ws coning_spinner_ws;
coning_spinner_ws *coning_spinner_ws_alloc(const coning_spinner_params *p,
                                           coning_err *err);
void coning_spinner_ws_free(coning_spinner_ws *w);

/* The equations at (t, y): the mass matrix Mm (nM x nM, row-major, full)
 * and the right-hand side fr = F - R of (2.1) (nM), so that
 * Mm u'(0..nM-1) = fr; either may be NULL. Also the explicit slug
 * accelerations are not part of it. Uses w's scratch. */
int coning_spinner_system(const coning_spinner_params *p, coning_spinner_ws *w,
                          double t, const double y[], double *Mm, double *fr);

/* Invariants and power at (t, y): kinetic T and potential V energy (J,
 * V without gravity gradient), the gravity-gradient potential Vgg (0 if
 * none), H in body axes (about the system mass centre), the dissipation
 * rate D (W, >= 0), the motor power Pm and external-couple power Px (W). */
typedef struct {
  double T, V, Vgg, H[3], D, Pm, Px;
  double Dk[CONING_SPINNER_MAX_DAMPERS]; /* per damper, W */
  double Dapp, Drot;                     /* appendages, bearing friction */
} coning_spinner_inv;
int coning_spinner_invariants(const coning_spinner_params *p,
                              coning_spinner_ws *w, double t, const double y[],
                              coning_spinner_inv *out);

/* The vehicle inertia about the system mass centre with every damper
 * frozen at its nominal state (slugs locked to their carriers, rings
 * locked), body axes, at t = 0: the inertia the closed forms use. */
void coning_spinner_frozen_inertia(const coning_spinner_params *p, double J[9]);

/* Energy-sink estimate (references.md R6-R11, linear_stability.md 5.1):
 * the cycle-mean dissipation of damper k, driven by the rigid nutation of
 * its carrier, per squared transverse-rate amplitude: D/w_t^2 (W s^2), for
 * a carrier spinning at nu about the cone axis e (axial inertial rate) and
 * seeing the nutation at lambda (signed, rad/s). Positions are taken from
 * the system mass centre with the damper nominal. The generic forcing
 * formula (R6.1-R6.2) for spring_mass, pendulum, ball_in_tube; (R7.1) for
 * ring and viscous_wheel; (R9.1) for the slug. */
double coning_spinner_sink(const coning_spinner_params *p, size_t k,
                           double lambda, double nu);

/* Name of rotor/damper carrier index c ("platform" for -1). */
const char *coning_spinner_carrier_name(const coning_spinner_params *p, int c);

#ifdef __cplusplus
}
#endif
#endif
