/* spinner_table.c -- the spinner's parameter table: the vehicle (mass,
 * inertia), and the records of its rotors (with their motor laws),
 * dampers (six kinds), appendages, torques, the yo-yo and the burn. The
 * fields' meanings and sources: docs/spinner.md; equation numbers refer to
 * the derivation there. */
#include <math.h>
#include "spinner_impl.h"
#include "spinner_table.h"

#define P  coning_spinner_params
#define RO coning_spinner_rotor
#define MO coning_spinner_motor
#define DA coning_spinner_damper
#define AP coning_spinner_app
#define TQ coning_spinner_torque
#define YO coning_spinner_yoyo
#define BU coning_spinner_burn

/* ---- motor laws (docs/spinner.md 6) ---- */
static const coning_param motor_constant[] = {
    CONING_FIELD_REAL(MO, g0, "torque", "N m", 0, -INFINITY, INFINITY, 0,
                      "motor torque g on the rotor about its axis"),
};
static const coning_param motor_table[] = {
    CONING_FIELD_VEC(MO, tab_t, ntab_t, "t", "s", -INFINITY, INFINITY, 0,
                     "times t_k, ascending (held at the end values outside)"),
    CONING_FIELD_VEC(MO, tab_g, ntab_g, "torque", "N m", -INFINITY, INFINITY, 0,
                     "torques g_k, linear between the t_k"),
};
static const coning_param motor_speed[] = {
    CONING_FIELD_REAL(MO, cmd, "cmd", "rad/s", NAN, -INFINITY, INFINITY,
                      CONING_F_DERIVED_OK,
                      "commanded spin relative to the platform (default: "
                      "the rotor's initial spin)"),
    CONING_FIELD_REAL(MO, kp, "kp", "N m s/rad", 0, 0, INFINITY, 0,
                      "proportional gain on e = cmd - Omega"),
    CONING_FIELD_REAL(MO, ki, "ki", "N m/rad", 0, 0, INFINITY, 0,
                      "integral gain (state z' = e)"),
    CONING_FIELD_REAL(MO, k_lag, "k_lag", "N m s/rad", 0, 0, INFINITY, 0,
                      "gain of the lag branch k_lag e/(1 + tau_lag s) (seed "
                      "000 Eq. 9b: k_f k_a k_t)"),
    CONING_FIELD_REAL(MO, tau_lag, "tau_lag", "s", 0, 0, INFINITY, 0,
                      "lag time constant (000 Eq. 9b: tau_f; 0: no lag)"),
    CONING_FIELD_REAL(MO, g0, "torque", "N m", 0, -INFINITY, INFINITY, 0,
                      "feed-forward torque (000 Eq. 8a: c Omega_0 balances "
                      "the bearing friction)"),
};
static const coning_param motor_despin[] = {
    CONING_FIELD_ENUM(MO, control, "control", "third_order|proportional", 0,
                      "seed 002 despin law: Eqs. (11)-(13) or Eq. (10), "
                      "error eps = theta_p - theta_c"),
    CONING_FIELD_REAL(MO, K_T, "K_T", "N m/rad", 0, 0, INFINITY, 0,
                      "proportional gain K_T (002 Eq. 10)"),
    CONING_FIELD_REAL(MO, C_T, "C_T", "N m s/rad", 0, 0, INFINITY, 0,
                      "proportional damping C_T (002 Eq. 10)"),
    CONING_FIELD_REAL(MO, K_c, "K_c", "N m/rad", 0, 0, INFINITY, 0,
                      "shaping-network gain K_c (002 Eq. 11)"),
    CONING_FIELD_REAL(MO, omega_p, "omega_p", "rad/s", 1.0, 0, INFINITY,
                      CONING_F_GT_MIN, "lag frequency omega_p (002 Eq. 11)"),
    CONING_FIELD_REAL(MO, delta_p, "delta_p", "1", 0.35, 0, INFINITY, 0,
                      "lag damping ratio delta_p"),
    CONING_FIELD_REAL(MO, omega_z, "omega_z", "rad/s", 1.0, 0, INFINITY,
                      CONING_F_GT_MIN, "lead frequency omega_z"),
    CONING_FIELD_REAL(MO, delta_z, "delta_z", "1", 1.06, 0, INFINITY, 0,
                      "lead damping ratio delta_z"),
    CONING_FIELD_REAL(MO, theta_c, "theta_c", "rad", 0, -INFINITY, INFINITY, 0,
                      "commanded platform angle about the rotor axis"),
    CONING_FIELD_REAL(MO, g0, "torque", "N m", 0, -INFINITY, INFINITY, 0,
                      "feed-forward torque"),
};
static const coning_record_kind motor_kinds[] = {
    {"none", NULL, 0, "no motor: a free rotor with bearing friction"},
    {"constant", motor_constant, CONING_COUNT(motor_constant),
     "constant torque"},
    {"table", motor_table, CONING_COUNT(motor_table),
     "torque tabulated in time (breakpoints are integrator stops)"},
    {"speed", motor_speed, CONING_COUNT(motor_speed),
     "speed loop: PI plus a first-order lag branch (seed 000 Eq. 9b)"},
    {"despin", motor_despin, CONING_COUNT(motor_despin),
     "platform pointing loop (seed 002 Eqs. 10-13)"},
};

/* ---- rotors (5.2) ---- */
static const coning_param rotor_fields[] = {
    CONING_FIELD_STR(RO, name, "name", 0, NULL,
                     "name that dampers and appendages use in `on:` "
                     "(default rotor1, rotor2, ...)"),
    CONING_FIELD_VEC(RO, axis, naxis, "axis", "1", -INFINITY, INFINITY, 0,
                     "bearing axis a_i, platform axes (normalised)"),
    CONING_FIELD_VEC(RO, at, nat, "at", "m", -INFINITY, INFINITY, 0,
                     "rotor mass centre on the axis, from O (default 0)"),
    CONING_FIELD_VEC(RO, ref, nref, "ref", "1", -INFINITY, INFINITY, 0,
                     "rotor-frame x axis at angle 0 (projected normal to "
                     "the axis; default: the next platform axis after the "
                     "axis's largest component)"),
    CONING_FIELD_REAL(RO, C, "C", "kg m^2", NAN, 0, INFINITY, CONING_F_GT_MIN,
                      "axial inertia C_i"),
    CONING_FIELD_REAL(RO, A, "A", "kg m^2", NAN, 0, INFINITY,
                      CONING_F_DERIVED_OK,
                      "transverse inertia about the rotor mass centre "
                      "(default C/2, a thin disc; with an axisymmetric rotor "
                      "it enters only the platform remainder: J includes "
                      "it)"),
    CONING_FIELD_VEC(RO, J_xy, nJ_xy, "products", "kg m^2", -INFINITY, INFINITY,
                     0,
                     "rotor-frame products Jxy, Jxz, Jyz (tensor sign): a "
                     "dynamic unbalance (default 0)"),
    CONING_FIELD_REAL(RO, mass, "mass", "kg", 0, 0, INFINITY, 0,
                      "rotor mass (statically balanced: its centre on the "
                      "axis at `at`)"),
    CONING_FIELD_REAL(RO, friction, "friction", "N m s/rad", 0, 0, INFINITY, 0,
                      "bearing viscous friction c_i (torque -c_i Omega_i)"),
    CONING_FIELD_REAL(RO, spin0, "spin", "rad/s", 0, -INFINITY, INFINITY, 0,
                      "initial spin Omega_i relative to the platform"),
    CONING_FIELD_REAL(RO, angle0, "angle", "rad", 0, -INFINITY, INFINITY, 0,
                      "initial rotor angle phi_i"),
    CONING_FIELD_RECORD(RO, motor, has_motor, "motor", motor_kinds, "law", MO,
                        kind, "motor torque law (default: none)"),
};
static const coning_record_kind rotor_kinds[] = {
    {"rotor", rotor_fields, CONING_COUNT(rotor_fields),
     "rigid rotor on a fixed bearing axis (docs/spinner.md 5.2)"},
};

/* ---- dampers (5.3-5.6); kinds share fields of one struct ---- */
#define F_ON                                                                   \
  CONING_FIELD_STR(DA, on, "on", 0, NULL,                                      \
                   "carrier: platform (default) or the name of a rotor")
#define F_MASS(req, doc)                                                       \
  CONING_FIELD_REAL(DA, mass, "mass", "kg", req ? NAN : 0, 0, INFINITY,        \
                    req ? CONING_F_GT_MIN : 0, doc)
static const coning_param ring_fields[] = {
    F_ON,
    CONING_FIELD_VEC(DA, at, nat, "at", "m", -INFINITY, INFINITY, 0,
                     "ring centre, carrier frame (platform: from O; rotor: "
                     "from its mass centre, rotor frame)"),
    CONING_FIELD_VEC(DA, axis, naxis, "axis", "1", -INFINITY, INFINITY, 0,
                     "ring axis n, carrier frame"),
    CONING_FIELD_REAL(DA, beta, "beta", "kg m^2", NAN, 0, INFINITY,
                      CONING_F_GT_MIN,
                      "fluid axial inertia beta (seed 000 Eq. 11c)"),
    CONING_FIELD_REAL(DA, gamma, "gamma", "N m s/rad", NAN, 0, INFINITY, 0,
                      "viscous coefficient gamma (000 Eq. 11c)"),
    CONING_FIELD_REAL(DA, Aw, "A", "kg m^2", NAN, 0, INFINITY,
                      CONING_F_DERIVED_OK,
                      "fluid transverse inertia (default beta/2, a thin "
                      "ring; it enters only the platform remainder)"),
    F_MASS(0, "fluid mass (default 0)"),
    CONING_FIELD_REAL(DA, rate0, "rate", "rad/s", 0, -INFINITY, INFINITY, 0,
                      "initial fluid rate relative to the carrier"),
};
static const coning_param wheel_fields[] = {
    F_ON,
    CONING_FIELD_VEC(DA, at, nat, "at", "m", -INFINITY, INFINITY, 0,
                     "wheel mass centre, carrier frame"),
    CONING_FIELD_VEC(DA, axis, naxis, "axis", "1", -INFINITY, INFINITY, 0,
                     "wheel axis, carrier frame"),
    CONING_FIELD_REAL(DA, beta, "C", "kg m^2", NAN, 0, INFINITY,
                      CONING_F_GT_MIN, "wheel axial inertia"),
    CONING_FIELD_REAL(DA, Aw, "A", "kg m^2", 0, 0, INFINITY, 0,
                      "wheel transverse inertia"),
    CONING_FIELD_REAL(DA, gamma, "friction", "N m s/rad", NAN, 0, INFINITY, 0,
                      "bearing viscous friction: the only coupling"),
    F_MASS(0, "wheel mass (default 0)"),
    CONING_FIELD_REAL(DA, rate0, "rate", "rad/s", 0, -INFINITY, INFINITY, 0,
                      "initial wheel rate relative to the carrier"),
};
static const coning_param spring_fields[] = {
    F_ON,
    CONING_FIELD_VEC(DA, at, nat, "at", "m", -INFINITY, INFINITY, 0,
                     "anchor p (the mass at x = 0), carrier frame"),
    CONING_FIELD_VEC(DA, axis, naxis, "axis", "1", -INFINITY, INFINITY, 0,
                     "direction n of motion, carrier frame"),
    F_MASS(1, "moving mass m"),
    CONING_FIELD_REAL(DA, k, "k", "N/m", NAN, 0, INFINITY, 0, "spring k"),
    CONING_FIELD_REAL(DA, c, "c", "N s/m", NAN, 0, INFINITY, 0, "dashpot c"),
    CONING_FIELD_REAL(DA, q0, "x0", "m", 0, -INFINITY, INFINITY, 0,
                      "initial displacement x"),
    CONING_FIELD_REAL(DA, rate0, "v0", "m/s", 0, -INFINITY, INFINITY, 0,
                      "initial rate x'"),
};
static const coning_param pendulum_fields[] = {
    F_ON,
    CONING_FIELD_VEC(DA, at, nat, "hinge", "m", -INFINITY, INFINITY, 0,
                     "hinge point h, carrier frame"),
    CONING_FIELD_VEC(DA, axis, naxis, "axis", "1", -INFINITY, INFINITY, 0,
                     "hinge axis e_h, carrier frame"),
    CONING_FIELD_VEC(DA, ref, nref, "arm", "1", -INFINITY, INFINITY, 0,
                     "arm direction e0 at theta = 0 (projected normal to "
                     "the hinge axis)"),
    CONING_FIELD_REAL(DA, length, "length", "m", NAN, 0, INFINITY,
                      CONING_F_GT_MIN, "arm length l (hinge to bob)"),
    F_MASS(1, "bob mass m"),
    CONING_FIELD_REAL(DA, k, "k", "N m/rad", 0, 0, INFINITY, 0,
                      "hinge spring k_theta"),
    CONING_FIELD_REAL(DA, c, "c", "N m s/rad", NAN, 0, INFINITY, 0,
                      "hinge viscous damping c_theta"),
    CONING_FIELD_BOOL(DA, rod, "rod", 0,
                      "mass and length are a uniform rod's: modelled as "
                      "3/4 of the mass at 2/3 of the length"),
    CONING_FIELD_REAL(DA, q0, "theta0", "rad", 0, -INFINITY, INFINITY, 0,
                      "initial angle"),
    CONING_FIELD_REAL(DA, rate0, "rate", "rad/s", 0, -INFINITY, INFINITY, 0,
                      "initial angle rate"),
};
static const coning_param ball_fields[] = {
    F_ON,
    CONING_FIELD_VEC(DA, at, nat, "center", "m", -INFINITY, INFINITY, 0,
                     "tube centre-line centre, carrier frame"),
    CONING_FIELD_VEC(DA, axis, naxis, "axis", "1", -INFINITY, INFINITY, 0,
                     "normal n_t of the tube's plane, carrier frame"),
    CONING_FIELD_VEC(DA, ref, nref, "ref", "1", -INFINITY, INFINITY, 0,
                     "direction of theta = 0 in the plane (default as for "
                     "a rotor's ref)"),
    CONING_FIELD_REAL(DA, length, "radius", "m", NAN, 0, INFINITY,
                      CONING_F_GT_MIN, "centre-line radius R_t"),
    F_MASS(1, "ball mass m"),
    CONING_FIELD_REAL(DA, c, "c", "N s/m", NAN, 0, INFINITY, 0,
                      "fluid drag c_b: force per relative speed"),
    CONING_FIELD_REAL(DA, theta_max, "theta_max", "rad", INFINITY, 0, INFINITY,
                      CONING_F_GT_MIN,
                      "half-arc of a partial tube (default: a full ring)"),
    CONING_FIELD_REAL(DA, k_stop, "k_stop", "N m/rad", 0, 0, INFINITY, 0,
                      "end-stop stiffness beyond theta_max (a penalty)"),
    CONING_FIELD_BOOL(DA, rolling, "rolling", 0,
                      "rolling without slip: relative inertia (1 + 2/5) m "
                      "R_t^2"),
    CONING_FIELD_REAL(DA, q0, "theta0", "rad", 0, -INFINITY, INFINITY, 0,
                      "initial angle"),
    CONING_FIELD_REAL(DA, rate0, "rate", "rad/s", 0, -INFINITY, INFINITY, 0,
                      "initial angle rate"),
};
static const coning_param slug_fields[] = {
    F_ON,
    CONING_FIELD_VEC(DA, at, nat, "at", "m", -INFINITY, INFINITY, 0,
                     "cavity centre (the slug's mass centre), carrier frame"),
    F_MASS(0, "slug mass (default 0)"),
    CONING_FIELD_REAL(DA, beta, "J", "kg m^2", NAN, 0, INFINITY,
                      CONING_F_GT_MIN, "slug moment of inertia J_s"),
    CONING_FIELD_REAL(DA, gamma, "nu", "N m s/rad", NAN, 0, INFINITY, 0,
                      "viscous coupling nu_s (torque -nu_s (w_s - w_K))"),
    CONING_FIELD_VEC(DA, w0, nw0, "rate", "rad/s", -INFINITY, INFINITY, 0,
                     "initial slug rate relative to the carrier, 3 body "
                     "components (default 0)"),
};
static const coning_record_kind damper_kinds[] = {
    {"ring", ring_fields, CONING_COUNT(ring_fields),
     "viscous ring: fluid annulus as a rigid ring with viscous torque "
     "(seed 000 Eq. 11c)"},
    {"viscous_wheel", wheel_fields, CONING_COUNT(wheel_fields),
     "free wheel coupled only through bearing friction"},
    {"spring_mass", spring_fields, CONING_COUNT(spring_fields),
     "point mass on a spring and dashpot along an axis (seed 002 Eq. 9)"},
    {"pendulum", pendulum_fields, CONING_COUNT(pendulum_fields),
     "point mass on a hinged arm, torsional spring and damping"},
    {"ball_in_tube", ball_fields, CONING_COUNT(ball_fields),
     "ball in a circular tube with fluid drag (seed 003 precession damper)"},
    {"slug", slug_fields, CONING_COUNT(slug_fields),
     "spherical fuel slug: rigid sphere in a spherical cavity, viscous "
     "coupling"},
};

/* ---- appendages (5.7) ---- */
static const coning_param app_fields[] = {
    CONING_FIELD_STR(AP, file, "file", CONING_F_PATH, NULL,
                     "modal-data file, form 1 or 3 (docs/appendage-format.md)"
                     ", or builtin:baseline / builtin:calibrated"),
    CONING_FIELD_STR(AP, on, "on", 0, NULL,
                     "carrier: platform (default) or the name of a rotor"),
    CONING_FIELD_VEC(AP, at, nat, "at", "m", -INFINITY, INFINITY, 0,
                     "attachment point Q, carrier frame (default 0)"),
    CONING_FIELD_VEC(AP, frame, nframe, "frame", "1", -INFINITY, INFINITY, 0,
                     "rotation appendage frame -> carrier frame, 9 values "
                     "row-major (default identity)"),
    CONING_FIELD_REAL(AP, delta, "delta", "1", NAN, 0, 1, CONING_F_DERIVED_OK,
                      "override of every modal damping ratio"),
    CONING_FIELD_VEC(AP, eta0, neta0, "eta0", "kg^0.5 m", -INFINITY, INFINITY,
                     0, "initial modal coordinates (default 0)"),
    CONING_FIELD_VEC(AP, deta0, ndeta0, "deta0", "kg^0.5 m/s", -INFINITY,
                     INFINITY, 0, "initial modal rates (default 0)"),
};
static const coning_record_kind app_kinds[] = {
    {"appendage", app_fields, CONING_COUNT(app_fields),
     "flexible appendage: particle clusters of the modal data with "
     "foreshortening (docs/spinner.md 5.7)"},
};

/* ---- torques (7) ---- */
static const coning_param tq_constant[] = {
    CONING_FIELD_ENUM(TQ, frame, "frame", "body|inertial", 0,
                      "axes of the components"),
    CONING_FIELD_VEC(TQ, value, nvalue, "value", "N m", -INFINITY, INFINITY, 0,
                     "the couple, 3 components"),
};
static const coning_param tq_table[] = {
    CONING_FIELD_ENUM(TQ, frame, "frame", "body|inertial", 0,
                      "axes of the components"),
    CONING_FIELD_VEC(TQ, t, nt, "t", "s", -INFINITY, INFINITY, 0,
                     "times, ascending (breakpoints are integrator stops)"),
    CONING_FIELD_VEC(TQ, x, nx, "x", "N m", -INFINITY, INFINITY, 0,
                     "component 1 at the times"),
    CONING_FIELD_VEC(TQ, y, ny, "y", "N m", -INFINITY, INFINITY, 0,
                     "component 2"),
    CONING_FIELD_VEC(TQ, z, nz, "z", "N m", -INFINITY, INFINITY, 0,
                     "component 3"),
};
static const coning_param tq_gg[] = {
    CONING_FIELD_REAL(TQ, orbit_rate, "orbit_rate", "rad/s", NAN, 0, INFINITY,
                      CONING_F_GT_MIN, "circular orbit rate omega_o"),
    CONING_FIELD_VEC(TQ, normal, nnormal, "normal", "1", -INFINITY, INFINITY, 0,
                     "orbit normal, inertial axes (default [0, 0, 1])"),
    CONING_FIELD_VEC(TQ, radial, nradial, "radial", "1", -INFINITY, INFINITY, 0,
                     "local vertical (Earth to vehicle) at t = 0, inertial, "
                     "normal to `normal` (default [1, 0, 0])"),
};
static const coning_record_kind torque_kinds[] = {
    {"constant", tq_constant, CONING_COUNT(tq_constant),
     "constant couple on the platform, body or inertial axes"},
    {"table", tq_table, CONING_COUNT(tq_table),
     "couple tabulated in time, linear between points"},
    {"gravity_gradient", tq_gg, CONING_COUNT(tq_gg),
     "gravity gradient of a circular orbit on every element (Hughes; Wie "
     "ch. 6)"},
};

/* ---- events (8) ---- */
static const coning_param yoyo_fields[] = {
    CONING_FIELD_STR(YO, on, "on", 0, NULL,
                     "carrier: platform (default) or a rotor"),
    CONING_FIELD_REAL(YO, mass, "mass", "kg", NAN, 0, INFINITY, CONING_F_GT_MIN,
                      "total mass of the two yo-yo masses"),
    CONING_FIELD_REAL(YO, radius, "radius", "m", NAN, 0, INFINITY,
                      CONING_F_GT_MIN, "radius R the cords are wound on"),
    CONING_FIELD_REAL(YO, length, "length", "m", NAN, 0, INFINITY,
                      CONING_F_GT_MIN, "cord length l"),
    CONING_FIELD_REAL(YO, t_release, "t_release", "s", NAN, 0, INFINITY,
                      CONING_F_GT_MIN, "time the masses are let go"),
    CONING_FIELD_ENUM(YO, release, "release", "tangential|radial", 0,
                      "tangential: released at full length (Fedor); radial: "
                      "the cord hinges and swings to radial first"),
    CONING_FIELD_VEC(YO, at, nat, "center", "m", -INFINITY, INFINITY, 0,
                     "centre of the cylinder, carrier frame (default 0)"),
    CONING_FIELD_VEC(YO, axis, naxis, "axis", "1", -INFINITY, INFINITY, 0,
                     "cylinder axis (default: the cone axis)"),
    CONING_FIELD_VEC(YO, ref, nref, "ref", "1", -INFINITY, INFINITY, 0,
                     "in-plane direction of angle 0 (default as a rotor's "
                     "ref)"),
    CONING_FIELD_REAL(YO, anchor, "anchor", "rad", 0, -INFINITY, INFINITY, 0,
                      "angle of the cords' ends (the held masses) from ref"),
    CONING_FIELD_REAL(YO, max_wrap, "max_wrap", "rad", 2 * M_PI, 0, INFINITY,
                      CONING_F_GT_MIN,
                      "largest wound angle l/R a cord may have (one turn: "
                      "two cords wound on one cylinder would overlap)"),
};
static const coning_record_kind yoyo_kinds[] = {
    {"yoyo", yoyo_fields, CONING_COUNT(yoyo_fields),
     "yo-yo despin: two masses on cords unwinding from a cylinder "
     "(docs/spinner.md 5.8, events)"},
};
static const coning_param burn_fields[] = {
    CONING_FIELD_REAL(BU, t_start, "t_start", "s", NAN, 0, INFINITY, 0,
                      "start of the burn"),
    CONING_FIELD_REAL(BU, t_end, "t_end", "s", NAN, 0, INFINITY,
                      CONING_F_GT_MIN, "end of the burn"),
    CONING_FIELD_REAL(BU, mass_end, "mass_end", "kg", NAN, 0, INFINITY,
                      CONING_F_GT_MIN, "vehicle mass at t_end"),
    CONING_FIELD_VEC(BU, J_end, nJ_end, "J_end", "kg m^2", -INFINITY, INFINITY,
                     0,
                     "vehicle J11 J22 J33 J12 J13 J23 about O at t_end "
                     "(linear in time between)"),
    CONING_FIELD_VEC(BU, nozzle, nnozzle, "nozzle", "m", -INFINITY, INFINITY, 0,
                     "nozzle exit from O: transverse jet damping (seed 003 "
                     "Eq. 23; omitted if not given)"),
    CONING_FIELD_VEC(BU, axis, naxis, "axis", "1", -INFINITY, INFINITY, 0,
                     "thrust axis for the spin jet damping (default b3)"),
    CONING_FIELD_REAL(BU, exit_radius, "exit_radius", "m", 0, 0, INFINITY, 0,
                      "nozzle exit radius R_n (spin jet damping, 003 Eq. 24)"),
    CONING_FIELD_REAL(BU, swirl, "swirl", "1", 0.5, 0, 1, 0,
                      "swirl factor F (1/2 rigid-body, 2/3 uniform swirl)"),
};
static const coning_record_kind burn_kinds[] = {
    {"burn", burn_fields, CONING_COUNT(burn_fields),
     "linear change of the platform's mass and inertia, jet damping "
     "(docs/spinner.md 8.2)"},
};

const coning_param coning_spinner_param_table[] = {
    CONING_PARAM_REAL(CONING_SEC_PARAM, P, M, "mass", "kg", NAN, 0, INFINITY,
                      CONING_F_GT_MIN | CONING_F_DERIVED_OK,
                      "total vehicle mass M (needed when any element has "
                      "mass)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P, J_in[0], "J11", "kg m^2", NAN, 0,
                      INFINITY, CONING_F_GT_MIN,
                      "vehicle inertia J11 about O (the nominal mass "
                      "centre), every element frozen"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P, J_in[1], "J22", "kg m^2", NAN, 0,
                      INFINITY, CONING_F_GT_MIN, "vehicle inertia J22"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P, J_in[2], "J33", "kg m^2", NAN, 0,
                      INFINITY, CONING_F_GT_MIN, "vehicle inertia J33"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P, J_in[3], "J12", "kg m^2", 0,
                      -INFINITY, INFINITY, 0,
                      "product of inertia J12 (tensor sign)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P, J_in[4], "J13", "kg m^2", 0,
                      -INFINITY, INFINITY, 0, "product of inertia J13"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, P, J_in[5], "J23", "kg m^2", 0,
                      -INFINITY, INFINITY, 0, "product of inertia J23"),
    CONING_PARAM_RECORDS(CONING_SEC_PARAM, P, rotor, nrot, "rotors",
                         rotor_kinds, NULL, RO, kind,
                         "rotors on fixed bearing axes in the platform"),
    CONING_PARAM_RECORDS(CONING_SEC_PARAM, P, damper, ndamp, "dampers",
                         damper_kinds, "type", DA, kind,
                         "dampers, each on the platform or a named rotor"),
    CONING_PARAM_RECORDS(CONING_SEC_PARAM, P, app, napp, "appendages",
                         app_kinds, NULL, AP, kind,
                         "flexible appendages from modal-data files"),
    CONING_PARAM_RECORDS(CONING_SEC_PARAM, P, torque, ntorque, "torques",
                         torque_kinds, "type", TQ, kind,
                         "external and environment torques"),
    CONING_PARAM_RECORD(CONING_SEC_PARAM, P, yoyo, has_yoyo, "yoyo", yoyo_kinds,
                        NULL, YO, kind, "yo-yo despin (event)"),
    CONING_PARAM_RECORD(CONING_SEC_PARAM, P, burn, has_burn, "burn", burn_kinds,
                        NULL, BU, kind,
                        "burn: mass properties linear in time (event)"),
    CONING_PARAM_VEC(CONING_SEC_PARAM, P, e_in, ne, "cone_axis", "1", -INFINITY,
                     INFINITY, 0,
                     "body axis whose cone angle about H is output (default: "
                     "the first rotor's axis, else b3)"),
    CONING_PARAM_VEC(CONING_SEC_INITIAL, P, w0, nw0, "w", "rad/s", -INFINITY,
                     INFINITY, 0, "initial platform rates w1, w2, w3"),
    CONING_PARAM_VEC(CONING_SEC_INITIAL, P, q0, nq0, "q", "1", -INFINITY,
                     INFINITY, 0,
                     "initial attitude quaternion (scalar first; default "
                     "identity)"),
};
const size_t coning_spinner_nparams = CONING_COUNT(coning_spinner_param_table);
_Static_assert(CONING_COUNT(coning_spinner_param_table) ==
                   CONING_SPINNER_NPARAMS,
               "CONING_SPINNER_NPARAMS: one per row of the table");
