/* src/models/projectile/projectile_impl.h -- the deck rows both projectile models
 * share (vehicle, spin, aerodynamics, atmosphere) and the initial
 * conditions. Private to src/models/projectile/. */
#ifndef CONING_PROJECTILE_IMPL_H
#define CONING_PROJECTILE_IMPL_H

#include "coning/projectile.h"
#include "coning/table.h"

#define PRJ coning_projectile_params

/* one coefficient: a constant or a list on the mach knots */
#define PRJ_COEF(k, key, doc)                                                  \
  CONING_PARAM_VEC(CONING_SEC_PARAM, PRJ, cin[k], ncin[k], key, "1",           \
                   -INFINITY, INFINITY, 0, doc)

#define CONING_PROJECTILE_PARAMS                                               \
  CONING_PARAM_REAL(CONING_SEC_PARAM, PRJ, m, "m", "kg", NAN, 0, INFINITY,     \
                    CONING_F_GT_MIN, "mass m"),                                \
      CONING_PARAM_REAL(CONING_SEC_PARAM, PRJ, d, "d", "m", NAN, 0, INFINITY,  \
                        CONING_F_GT_MIN, "reference diameter d"),              \
      CONING_PARAM_REAL(CONING_SEC_PARAM, PRJ, S, "S", "m^2", NAN, 0,          \
                        INFINITY, CONING_F_GT_MIN | CONING_F_DERIVED_OK,       \
                        "reference area S (default pi d^2/4)"),                \
      CONING_PARAM_REAL(CONING_SEC_PARAM, PRJ, I_x, "I_x", "kg m^2", NAN, 0,   \
                        INFINITY, CONING_F_GT_MIN,                             \
                        "axial moment of inertia I_x"),                        \
      CONING_PARAM_REAL(CONING_SEC_PARAM, PRJ, I_y, "I_y", "kg m^2", NAN, 0,   \
                        INFINITY, CONING_F_GT_MIN,                             \
                        "transverse moment of inertia I_y (about the CG)"),    \
      CONING_PARAM_REAL(CONING_SEC_PARAM, PRJ, d_twist, "d_twist", "m", NAN,   \
                        0, INFINITY, CONING_F_GT_MIN | CONING_F_DERIVED_OK,    \
                        "calibre the twist is counted in (default d)"),        \
      CONING_PARAM_REAL(CONING_SEC_PARAM, PRJ, x_cg, "x_cg", "m", NAN,         \
                        -INFINITY, INFINITY, CONING_F_DERIVED_OK,              \
                        "CG station aft of the nose"),                         \
      CONING_PARAM_REAL(                                                       \
          CONING_SEC_PARAM, PRJ, x_ref, "x_ref", "m", NAN, -INFINITY,          \
          INFINITY, CONING_F_DERIVED_OK,                                       \
          "moment reference of the coefficients, aft of the nose (with "       \
          "x_cg: the moments are moved to the CG)"),                           \
      CONING_PARAM_REAL(CONING_SEC_PARAM, PRJ, p_in, "p", "rad/s", NAN,        \
                        -INFINITY, INFINITY, CONING_F_DERIVED_OK,              \
                        "spin (> 0 right-hand); or twist, twist_length"),      \
      CONING_PARAM_REAL(CONING_SEC_PARAM, PRJ, twist, "twist", "1", NAN,       \
                        -INFINITY, INFINITY, CONING_F_DERIVED_OK,              \
                        "rifling twist, calibres per turn (< 0 left-hand)"),   \
      CONING_PARAM_REAL(CONING_SEC_PARAM, PRJ, twist_length, "twist_length",   \
                        "m", NAN, -INFINITY, INFINITY, CONING_F_DERIVED_OK,    \
                        "rifling twist, length per turn (< 0 left-hand)"),     \
      CONING_PARAM_STR(CONING_SEC_PARAM, PRJ, aero_file, "aero",               \
                       CONING_F_PATH, "none",                                  \
                       "aerodynamic table against Mach (CSV, relative to the " \
                       "deck), or none"),                                      \
      CONING_PARAM_STR(                                                        \
          CONING_SEC_PARAM, PRJ, aero_columns, "aero_columns", 0, NULL,        \
          "the table's own column names: \"C_Mpa=Cnpa_0, C_Npa=-CYpa\""),      \
      CONING_PARAM_STR(CONING_SEC_PARAM, PRJ, rate_convention,                 \
                       "rate_convention", 0, NULL,                             \
                       "normalisation of the rate coefficients: qd/V (McCoy, " \
                       "BRL) or qd/2V (NACA, seed 003)"),                      \
      CONING_PARAM_ENUM(CONING_SEC_PARAM, PRJ, interp, "interp",               \
                        CONING_INTERP_CHOICES, CONING_INTERP_STEFFEN,          \
                        "interpolation of the tables in Mach and altitude"),   \
      CONING_PARAM_REAL(CONING_SEC_PARAM, PRJ, hold_below, "mach_hold_below",  \
                        "1", NAN, 0, INFINITY, CONING_F_DERIVED_OK,            \
                        "hold the first row down to this Mach (default: "      \
                        "refuse below the table)"),                            \
      CONING_PARAM_REAL(CONING_SEC_PARAM, PRJ, hold_above, "mach_hold_above",  \
                        "1", NAN, 0, INFINITY, CONING_F_DERIVED_OK,            \
                        "hold the last row up to this Mach (default: refuse "  \
                        "above the table)"),                                   \
      CONING_PARAM_VEC(CONING_SEC_PARAM, PRJ, mach_in, nmach_in, "mach", "1",  \
                       0, INFINITY, 0,                                         \
                       "Mach knots of coefficient lists in the deck"),         \
      PRJ_COEF(CONING_AERO_CD0, "C_D0", "zero-yaw drag C_D0 (>= 0)"),          \
      PRJ_COEF(CONING_AERO_CDD2, "C_Dd2",                                      \
               "yaw drag C_D_delta2 per rad^2 (default 0)"),                   \
      PRJ_COEF(CONING_AERO_CLA, "C_La", "lift slope C_L_alpha /rad"),          \
      PRJ_COEF(CONING_AERO_CMA, "C_Ma",                                        \
               "pitching-moment slope C_M_alpha /rad (> 0 overturning)"),      \
      PRJ_COEF(CONING_AERO_CMQ_MAD, "C_Mq_Mad",                                \
               "pitch damping sum C_Mq + C_M_alpha-dot (< 0 damps)"),          \
      PRJ_COEF(CONING_AERO_CMQ, "C_Mq",                                        \
               "pitch damping C_Mq alone (with C_Mad: E kept)"),               \
      PRJ_COEF(CONING_AERO_CMAD, "C_Mad", "alpha-dot damping C_M_alpha-dot"),  \
      PRJ_COEF(CONING_AERO_CMPA, "C_Mpa",                                      \
               "Magnus moment C_M_p_alpha (> 0 turns the nose in the spin "    \
               "direction)"),                                                  \
      PRJ_COEF(CONING_AERO_CNPA, "C_Npa", "Magnus force C_N_p_alpha"),         \
      PRJ_COEF(CONING_AERO_CLP, "C_lp", "spin damping C_lp (< 0)"),            \
      PRJ_COEF(CONING_AERO_CX0, "C_X0", "body axes: zero-yaw axial force"),    \
      PRJ_COEF(CONING_AERO_CX2, "C_X2", "body axes: axial force, yaw term"),   \
      PRJ_COEF(CONING_AERO_CNA, "C_Na", "body axes: normal-force slope"),      \
      CONING_PARAM_STR(CONING_SEC_PARAM, PRJ, atmosphere, "atmosphere",        \
                       CONING_F_PATH, "isa",                                   \
                       "isa (ISO 2533) or a table of altitude, rho, a or T "   \
                       "(CSV)"),                                               \
      CONING_PARAM_REAL(CONING_SEC_PARAM, PRJ, g, "g", "m/s^2", 9.80665, 0,    \
                        100, 0, "gravity (flat Earth; 0: none)")

#define CONING_PROJECTILE_INITIAL                                              \
  CONING_PARAM_REAL(CONING_SEC_INITIAL, PRJ, alpha0, "alpha", "rad", 0.0,      \
                    -M_PI / 6, M_PI / 6, 0,                                    \
                    "initial yaw, nose up (component of the axis)"),           \
      CONING_PARAM_REAL(CONING_SEC_INITIAL, PRJ, beta0, "beta", "rad", 0.0,    \
                        -M_PI / 6, M_PI / 6, 0,                                \
                        "initial yaw, nose right (component of the axis)"),    \
      CONING_PARAM_REAL(CONING_SEC_INITIAL, PRJ, w_pitch, "pitch_rate",        \
                        "rad/s", 0.0, -INFINITY, INFINITY, 0,                  \
                        "transverse angular velocity, nose up"),               \
      CONING_PARAM_REAL(CONING_SEC_INITIAL, PRJ, w_yaw, "yaw_rate", "rad/s",   \
                        0.0, -INFINITY, INFINITY, 0,                           \
                        "transverse angular velocity, nose right")

#endif
