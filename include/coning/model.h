/* coning/model.h -- how a physical model shows itself to the library.
 *
 * Each model file exports one const coning_model table (the pattern of
 * gsl_odeiv2_step_type and luaL_Reg). The deck reader, `coning models`,
 * `coning check`, --set, sweeps and writers are written once, against it.
 *
 * A model's parameters live in one plain struct of SI doubles (params_size
 * bytes). The parameter table maps deck keys to offsets in that struct; the
 * same struct holds the initial conditions (section CONING_SEC_INITIAL), the
 * values derive() computes, and any scratch derive() allocates for the
 * right-hand side (released by release()). One struct per case, so sweeps
 * may run cases in threads with no shared mutable state. */
#ifndef CONING_MODEL_H
#define CONING_MODEL_H

#include <stddef.h>
#include "coning/err.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
  CONING_REAL = 0, /* double, with a unit */
  CONING_INT,      /* int, dimensionless (stored as int) */
  CONING_BOOL,     /* int 0/1: true or false (YAML 1.2; not yes/no/on/1) */
  CONING_ENUM,     /* int index into choices "a|b|c" */
  CONING_VEC,      /* double[maxlen], count in a size_t at count_offset */
  CONING_STR       /* char[maxlen] (file names, labels) */
} coning_type;

/* Sections of a deck a parameter belongs to. */
enum {
  CONING_SEC_PARAM = 0, /* deck key `parameters:` */
  CONING_SEC_INITIAL,   /* deck key `initial:` */
  CONING_SEC_SETTINGS   /* an analysis's settings, deck key `run:` */
};

/* Flags on a parameter. */
enum {
  CONING_F_GT_MIN = 1u << 0,     /* strictly greater than min (min excluded) */
  CONING_F_NONZERO = 1u << 1,    /* zero is non-physical (a spin rate) */
  CONING_F_DERIVED_OK = 1u << 2, /* optional, NAN default means "derive it" */
  CONING_F_PATH = 1u << 3 /* a CONING_STR file name: relative to the deck */
};

typedef struct {
  const char *key;  /* deck key: "I11_bar" */
  const char *unit; /* SI unit for udunits: "kg m^2"; "1" if dimensionless */
  coning_type type;
  int section;         /* CONING_SEC_* */
  size_t offset;       /* offsetof(params struct, field) */
  double def;          /* SI default; NAN = required (unless DERIVED_OK) */
  double min, max;     /* SI, inclusive unless CONING_F_GT_MIN */
  unsigned flags;      /* CONING_F_* */
  const char *choices; /* ENUM: "cubic|piecewise|quintic|table" */
  size_t maxlen;       /* VEC and STR capacity */
  size_t count_offset; /* VEC: offsetof the size_t element count */
  const char *doc;     /* one line, with the paper symbol and seed/eq */
} coning_param;

/* A named scalar: a derived quantity (offset into params) or an output
 * column (offset unused). `disp` is the display unit written in CSV headers
 * and summaries; values are converted from `unit` (SI) with scale. */
typedef struct {
  const char *name; /* "cone" */
  const char *unit; /* SI unit of the computed value: "rad" */
  const char *disp; /* display unit: "deg" ("" = same as unit) */
  double scale;     /* display = SI * scale (180/pi for rad -> deg) */
  size_t offset;    /* derived: offsetof(params struct, field) */
  const char *doc;
} coning_quantity;

typedef struct coning_model coning_model;

struct coning_model {
  const char *name; /* "aec_bearing" */
  const char *cite; /* "000 Eqs. (11a)-(11c), (12)" */
  const char *doc;  /* one line for `coning models` */

  const coning_param *params;
  size_t nparams;
  const coning_quantity *derived;
  size_t nderived;
  const coning_quantity *outputs; /* output columns, in order */
  size_t noutputs;
  size_t params_size;

  /* State dimension for these parameters. */
  size_t (*dim)(const void *p);
  /* Cross-parameter checks and derived values; may allocate scratch. */
  int (*derive)(void *p, coning_err *err);
  /* Free whatever derive() allocated (may be NULL). Safe after a failed
   * derive() and on a zeroed struct. */
  void (*release)(void *p);
  /* Initial state from the initial-condition parameters. */
  int (*init)(const void *p, double y0[], coning_err *err);
  /* GSL odeiv2 signature; allocates nothing. GSL_EBADFUNC on non-finite. */
  int (*rhs)(double t, const double y[], double dydt[], void *p);
  /* Jacobian (row-major dfdy[i*dim+j]) or NULL: the integrator then forms
   * one by finite differences for the stiff methods. */
  int (*jac)(double t, const double y[], double *dfdy, double dfdt[], void *p);
  /* Output columns (SI) from a state. */
  void (*output)(double t, const double y[], const void *p, double out[]);
  /* Name of state component i, for failure reports (NULL: "y[i]"). */
  const char *(*state_name)(const void *p, size_t i);

  /* Discontinuities (sampled-data hold, jet pulses), or NULL. next_event
   * returns the first event time > t (INFINITY if none); the integrator
   * stops there, calls apply_event and restarts the step. */
  double (*next_event)(const void *p, double t);
  int (*apply_event)(void *p, double t, double y[], coning_err *err);

  /* Indices into outputs for the coning-rate estimator (-1: none): the cone
   * angle and a signal that oscillates at the nutation frequency (its
   * upward zero crossings mark whole cycles). */
  int cone_output;
  int phase_output;
  /* Outputs plotted by `simulate`, as indices, -1 terminated (NULL: the
   * first four). */
  const int *plot_outputs;
  /* Cone angle (rad) beyond which the model's equations do not hold (small-
   * angle linearisations); `simulate` stops there. 0: no limit. */
  double cone_valid_max;
  /* Integration method for decks that name none (method: auto), when the
   * library default (dop853) does not suit the equations, e.g. "rk8pd"
   * for a stiff interface whose steps are stability-limited. NULL: the
   * default. */
  const char *integ_method;
};

/* The registry (src/models/registry.c holds the only list). */
const coning_model *const *coning_models(void); /* NULL-terminated */
const coning_model *coning_model_find(const char *name);

/* Parameter-table helpers. */
const coning_param *coning_param_find(const coning_param *tab, size_t n,
                                      int section, const char *key);
/* Set every parameter of the table to its default (NAN for required ones,
 * zero counts for vectors, first choice for enums). */
void coning_params_defaults(const coning_param *tab, size_t n, void *dst);

/* Convenience for table entries. */
#define CONING_OFF(type, field) offsetof(type, field)

#ifdef __cplusplus
}
#endif
#endif
