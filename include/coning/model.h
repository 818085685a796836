/* coning/model.h -- how a physical model shows itself to the library.
 *
 * Each model file exports one const coning_model table (the pattern of
 * gsl_odeiv2_step_type and luaL_Reg). The deck reader, `coning models`,
 * `coning check`, --set, sweeps, the integrator and the writers are written
 * once, against it. docs/dev/adding-a-model.md walks through a small one.
 *
 * The contract: three kinds of data, kept apart.
 *
 *  - Parameters: one plain struct of SI values (params_size bytes), bound
 *    from the deck through the parameter table and then completed by
 *    derive(), which alone writes it (derived values, checks across
 *    parameters). It owns no memory, so `q = *p` is a safe clone: an
 *    analysis copies the parameters, changes a field and derives the copy
 *    again. Read-only everywhere else (every hook takes const void *p), so
 *    one struct serves any number of threads.
 *  - Immutable case data: what derive() loads from files or assembles at
 *    great cost (appendage modal data, the flexible model's matrices) is
 *    handed to the case's store (ctx->store) and referenced from the
 *    parameters by const pointers: shared read-only by every copy, freed
 *    with the case.
 *  - Workspace: what a run changes or scribbles on -- right-hand-side
 *    scratch, interpolants built from the parameters, the state of a
 *    sampled controller or filter that events update. ws_alloc() builds
 *    one from derived parameters; reset() puts its run-time state back to
 *    t0, and the integrator calls it at the start of every run; ws_free()
 *    frees it. One workspace per thread: the integrator owns one for its
 *    runs; analyses that evaluate rhs or outputs themselves use
 *    coning_model_ws_alloc(). A model needing none leaves the three hooks
 *    NULL (ws is then NULL in every hook).
 *
 * Hooks that evaluate the motion (rhs, jac, output, next_event,
 * apply_event) get both the parameters and the workspace; hooks that
 * depend on the parameters alone (dim, init, state_name) get the
 * parameters only.
 *
 * Thread safety: model tables are const; parameters are read-only after
 * derive(); workspaces are per thread (see above). */
#ifndef CONING_MODEL_H
#define CONING_MODEL_H

#include <math.h>
#include <stddef.h>
#include "coning/err.h"
#include "coning/output.h"
#include "coning/units.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
  CONING_REAL = 0, /* double, with a unit */
  CONING_INT,      /* int, dimensionless (stored as int) */
  CONING_BOOL,     /* int 0/1: true or false (YAML 1.2; not yes/no/on/1) */
  CONING_ENUM,     /* int index into choices "a|b|c" */
  CONING_VEC,      /* double[maxlen], count in a size_t at count_offset */
  CONING_STR,      /* char[maxlen] (file names, labels) */
  CONING_RECORD,   /* one mapping of named fields: a struct (see below) */
  CONING_RECORDS   /* a list of such mappings: struct[maxlen], count at
                      count_offset (rotors, dampers, ...) */
} coning_type;

/* Sections of a deck a parameter belongs to. */
enum {
  CONING_SEC_PARAM = 0, /* deck key `parameters:` */
  CONING_SEC_INITIAL,   /* deck key `initial:` */
  CONING_SEC_SETTINGS,  /* an analysis's settings, deck key `run:` */
  CONING_SEC_FIELD      /* a field of a record (CONING_RECORD, _RECORDS) */
};

/* Flags on a parameter. */
enum {
  CONING_F_GT_MIN = 1u << 0,     /* strictly greater than min (min excluded) */
  CONING_F_NONZERO = 1u << 1,    /* zero is non-physical (a spin rate) */
  CONING_F_DERIVED_OK = 1u << 2, /* optional, NAN default means "derive it" */
  CONING_F_PATH = 1u << 3 /* a CONING_STR file name: relative to the deck;
                             choices "none|..." lists words that are not
                             file names and are kept as written */
};

typedef struct coning_record_kind coning_record_kind;

typedef struct {
  const char *key;  /* deck key: "I11_bar" */
  const char *unit; /* SI unit for udunits: "kg m^2"; "1" if dimensionless */
  coning_type type;
  int section;         /* CONING_SEC_* */
  size_t offset;       /* offsetof(params struct, field) */
  double def;          /* SI default; NAN = required (unless DERIVED_OK) */
  double min, max;     /* SI, inclusive unless CONING_F_GT_MIN */
  unsigned flags;      /* CONING_F_* */
  const char *choices; /* ENUM: "cubic|piecewise|quintic|table";
                          STR with CONING_F_PATH: words that are not files */
  size_t maxlen;       /* VEC and STR capacity; RECORDS: records */
  size_t count_offset; /* VEC, RECORD(S): offsetof the size_t count (a
                          RECORD's is 0 or 1: given or not) */
  const char *doc;     /* one line, with the paper symbol and seed/eq */
  /* RECORD and RECORDS only: the kinds of record (a table of fields each),
   * the key that selects the kind when there are several ("type"), the
   * bytes per record, and the int field of the record that receives the
   * kind's index. */
  const coning_record_kind *kinds;
  size_t nkinds;
  const char *tag;
  size_t rec_size;
  size_t kind_offset;
} coning_param;

/* Records: a parameter holding one mapping (CONING_RECORD) or a list of
 * mappings (CONING_RECORDS) of named fields, each value with its unit and
 * range, e.g. under parameters:
 *   rotors:  [{name: wheel, axis: [0, 0, 1], C: "0.5 kg m^2"}]
 *   dampers: [{type: pendulum, on: platform, mass: "0.2 kg", ...}]
 * The record is a plain struct of the parameters struct (a fixed-capacity
 * array of them for a list); a kind is one table of fields
 * (CONING_FIELD_* rows, offsets into that struct). With several kinds the
 * record's `tag` key names its kind and selects the table; kinds may share
 * fields of the struct (the same offset under two keys). A field may itself
 * be a record or a list of records. Deck messages name the record's place
 * ("parameters.dampers[1].mass"), and so may derive() through
 * coning_errk: the case set-up finds that path in the deck. */
struct coning_record_kind {
  const char *name; /* the tag's value that selects it ("pendulum"); for a
                       record of one kind, its name in documentation */
  const coning_param *fields; /* CONING_FIELD_* rows */
  size_t nfields;
  const char *doc; /* one line: what this kind of record is, its source */
};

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

/* The case's store of immutable data (see the header comment): derive()
 * hands it what it loads; the store frees everything with itself. */
typedef struct coning_store coning_store;
coning_store *coning_store_alloc(void);
void coning_store_free(coning_store *s); /* accepts NULL */
/* Give obj to the store, to be freed with free_fn(obj) when the store is.
 * On failure obj is freed at once and CONING_ENOMEM returned. */
int coning_store_add(coning_store *s, void *obj, void (*free_fn)(void *),
                     coning_err *err);

/* What derive() may use besides the parameters. Both may be NULL for a
 * model that reads no files (derive() then fails cleanly if it needs
 * them). */
typedef struct {
  const coning_units *units; /* for data files the parameters name */
  coning_store *store;       /* takes what derive() loads (immutable) */
} coning_derive_ctx;

/* ---- steady motion (the linear_stability analysis) -------------------------
 * A model with a steady motion declares it through the `steady` hook: the
 * state on it, the coordinates to linearise in (the state components kept,
 * the cyclic ones -- attitude, rotor angles -- dropped; or a chart of the
 * model's own when its state is singular there), what each coordinate is
 * (to label modes), the directions of the zero roots (cyclic coordinates
 * kept, conserved quantities), and optionally a period (a periodic steady
 * motion: Floquet multipliers) and the classical energy-sink estimate of
 * each damper. docs/linear-stability.md. */
enum {
  CONING_STEADY_MAX_NULL = 12, /* zero-root directions of either kind */
  CONING_STEADY_MAX_SINK = 8   /* dampers with an energy-sink estimate */
};

/* What a coordinate of the linearisation is (the label of a mode whose
 * eigenvector it dominates). */
typedef enum {
  CONING_COORD_OTHER = 0,
  CONING_COORD_NUTATION, /* transverse rates or tilt of the spin axis */
  CONING_COORD_SPIN,     /* axial rate of the main body */
  CONING_COORD_ROTOR,    /* rotor rate, momentum or angle */
  CONING_COORD_DAMPER,   /* a nutation damper */
  CONING_COORD_FLEX,     /* an appendage's modal coordinate */
  CONING_COORD_CONTROL,  /* controller state, controlled pointing angle */
  CONING_COORD_ATTITUDE, /* attitude angle kept (orbit frame, momentum
                            direction) */
  CONING_COORD_PATH,     /* flight path (missiles) */
  CONING_COORD_NKIND
} coning_coord_kind;

/* The classical energy-sink estimate for one damper (linear_stability.md
 * 5.1, references.md R1, R4, R6): the damper driven by the rigid nutation
 * of unit transverse-rate amplitude, its reaction ignored. */
typedef struct {
  char name[32]; /* "ring damper" */
  double lambda; /* nutation frequency seen in the damper's carrier
                    (H/I_t - nu, signed), rad/s */
  double D;      /* cycle-averaged dissipation at unit transverse-rate
                    amplitude, W s^2/rad^2 */
  double sigma;  /* decay rate of the nutation it predicts, 1/s (> 0:
                    decays): D H / (lambda I_t^2) */
  double r;      /* mode-splitting parameter Omega_c^2/(Delta^2 +
                    (zeta omega_d)^2) (5.3): unreliable above 0.05; NAN if
                    not known */
} coning_sink;

/* Filled by the hook. The caller sets dim (the model's dim(p)) and the
 * arrays, each of capacity dim (null and cons: CONING_STEADY_MAX_NULL rows
 * of dim), zeroes the rest (weights 1), and calls m->steady(p, ws, s,
 * err). */
typedef struct coning_steady {
  size_t dim;      /* capacity (set by the caller) */
  double t0;       /* time of the steady state (0 when autonomous) */
  double *y;       /* [dim] the full state on the steady motion at t0 */
  size_t n;        /* coordinates of the linearisation */
  size_t *idx;     /* [dim] idx[0..n): the state components kept (f NULL) */
  double *x;       /* [dim] the steady point in the coordinates (f set;
                      else the caller copies y[idx]) */
  double *scale;   /* [dim] natural size of coordinate i (difference step,
                      eigenvector shares): |w0| for rates, 1 rad ... */
  double *weight;  /* [dim] energy weight of coordinate i (1 unless set):
                      its share of a mode is weight_i |v_i / scale_i|^2 */
  int *kind;       /* [dim] coning_coord_kind of coordinate i */
  int *group;      /* [dim] coordinates of one degree of freedom (a position
                      and its rate) share a group id; -1: its own */
  double period;   /* 0: an equilibrium of the coordinates (eigenvalues);
                      > 0: periodic, of this period (Floquet, needs f NULL) */
  double *advance; /* [dim] what coordinate i gains over one period (2 pi
                      for a rotor angle; 0 unless set) */
  size_t nnull;    /* right null directions: cyclic coordinates kept, the
                      tangent of a family of steady motions */
  double *null;    /* row k (n values) at null + k * dim */
  const char *null_name[CONING_STEADY_MAX_NULL];
  size_t ncons; /* conserved quantities: their gradients at the steady
                   motion are left null vectors of the Jacobian */
  double *cons; /* row k (n values) at cons + k * dim */
  const char *cons_name[CONING_STEADY_MAX_NULL];
  coning_sink sink[CONING_STEADY_MAX_SINK];
  size_t nsink;
  double nutation; /* expected nutation frequency in these coordinates
                      (rad/s; NAN: none): picks the mode the energy-sink
                      estimates are compared with */
  double asym;     /* transverse asymmetry (I1 - I2)/(I1 + I2) of the
                      vehicle, dampers frozen: the energy sink assumes a
                      circular nutation (5.4 item 4); 0 unless set */
  int forced;      /* 1: additive forcing (unbalance, jets, a constant
                      torque) is left out: the residual is not checked */
  char note[200];  /* the frame and what was removed, one line */
  /* A chart of the model's own (its state is singular on the steady
   * motion): the right-hand side in the n coordinates x, its analytic
   * Jacobian (row-major n x n, may be NULL) and coordinate names. NULL:
   * the model's rhs, jac and state_name on the kept components. */
  int (*f)(double t, const double x[], double dxdt[], const void *p, void *ws);
  int (*jac)(double t, const double x[], double *J, const void *p, void *ws);
  /* Names: of chart coordinate i (f set), else of state component i (a
   * fuller state_name for the linearisation); NULL: the model's
   * state_name. */
  const char *(*name)(const void *p, size_t i);
  /* Energy of each coordinate in a mode (optional): e[i], i < n, for the
   * root sr + i si with right eigenvector vr + i vi (the coordinates' own
   * units); the mode is named by the largest. NULL: the shares of
   * |v_i / scale_i|^2. */
  void (*energy)(const void *p, void *ws, const double *vr, const double *vi,
                 double sr, double si, double e[]);
} coning_steady;

/* Append state component i as a coordinate; returns its index. */
size_t coning_steady_keep(coning_steady *s, size_t i, int kind, double scale,
                          int group);
/* A zeroed row for a right null direction / conserved-quantity gradient
 * named `name` (static text), or NULL when all CONING_STEADY_MAX_NULL are
 * used. */
double *coning_steady_null(coning_steady *s, const char *name);
double *coning_steady_cons(coning_steady *s, const char *name);
/* A damper's estimate (NULL when all CONING_STEADY_MAX_SINK are used). */
coning_sink *coning_steady_sink(coning_steady *s, const char *name);

typedef struct coning_model coning_model;

struct coning_model {
  const char *name; /* "aec_bearing": the registered name, = the file stem */
  const char *cite; /* "000 Eqs. (11a)-(11c), (12)" */
  const char *doc;  /* one line for `coning models` */

  const coning_param *params; /* CONING_PARAM_* rows (parameters, initial) */
  size_t nparams;
  const coning_quantity *derived; /* CONING_DERIVED rows */
  size_t nderived;
  const coning_quantity *outputs; /* CONING_OUTPUT rows, in column order */
  size_t noutputs;
  size_t params_size;

  /* State dimension: nstate, or, where it depends on the (derived)
   * parameters, dim(p) (then nstate is 0). Read it with coning_model_dim. */
  size_t nstate;
  size_t (*dim)(const void *p);
  /* Checks across parameters and the derived values; the only hook that
   * writes p. Errors name the key: coning_errk(err, code, "parameters.k3",
   * ...). Loads files through ctx (units, store). */
  int (*derive)(void *p, const coning_derive_ctx *ctx, coning_err *err);
  /* Workspace for runs with these parameters, or all three NULL. ws_alloc
   * returns NULL with err set on failure; ws_free accepts NULL; reset
   * restores the run-time state at t0 (called by the integrator at the
   * start of every run; NULL: nothing to reset). */
  void *(*ws_alloc)(const void *p, coning_err *err);
  void (*ws_free)(void *ws);
  void (*reset)(const void *p, void *ws, double t0);
  /* Initial state from the initial-condition parameters. */
  int (*init)(const void *p, double y0[], coning_err *err);
  /* dy/dt. Allocates nothing, prints nothing; ws is scratch (it must not
   * change run-time state: only apply_event does). GSL_EBADFUNC on a
   * non-finite result stops the run; other non-zero values make the step
   * smaller. */
  int (*rhs)(double t, const double y[], double dydt[], const void *p,
             void *ws);
  /* Jacobian (row-major dfdy[i*dim+j]) or NULL: the integrator then forms
   * one by finite differences for the stiff methods. */
  int (*jac)(double t, const double y[], double *dfdy, double dfdt[],
             const void *p, void *ws);
  /* Output columns (SI) from a state, with the workspace of the run that
   * produced it (run-time state such as a held controller output). */
  void (*output)(double t, const double y[], const void *p, void *ws,
                 double out[]);
  /* Name of state component i, for failure reports (NULL: "y[i]"). */
  const char *(*state_name)(const void *p, size_t i);

  /* Discontinuities (sampled-data hold, jet pulses, burnout), or NULL.
   * next_event returns the first event time > t (INFINITY if none); the
   * integrator stops there, calls apply_event (which may change y and the
   * workspace's run-time state; NULL: a restart only) and restarts the
   * step. */
  double (*next_event)(const void *p, const void *ws, double t);
  int (*apply_event)(const void *p, void *ws, double t, double y[],
                     coning_err *err);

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

  /* A configurable model's columns (per-element outputs whose name, unit
   * and meaning depend on the parameters: a damper's coordinate is a
   * displacement, an angle or a rate), or NULL when the rows of `outputs`
   * hold for every case. outputs_for fills rows[0 .. noutputs) for the
   * derived parameters p (strings static or inside p); plots_for writes
   * at most n - 1 output indices and a -1 (NULL: plot_outputs). Writers
   * get both through coning_model_outputs and coning_model_plots. */
  void (*outputs_for)(const void *p, coning_quantity *rows);
  void (*plots_for)(const void *p, int *plots, size_t n);

  /* Integration method for decks that name none (method: auto), when the
   * library default (dop853) does not suit the equations, e.g. "rk8pd"
   * for a stiff interface whose steps are stability-limited. NULL: the
   * default. */
  const char *integ_method;

  /* The steady motion for linear_stability (see coning_steady), or NULL:
   * the model has none. CONING_EINPUT naming the key when these
   * parameters have none (a constant torque, a burn). */
  int (*steady)(const void *p, void *ws, coning_steady *s, coning_err *err);
};

/* The state dimension of m for derived parameters p (nstate or dim(p)). */
size_t coning_model_dim(const coning_model *m, const void *p);

/* The status a right-hand side returns for its n derivatives f: 0
 * (GSL_SUCCESS) when all are finite, else GSL_EBADFUNC, which stops the
 * run with the time and state reached. */
int coning_rhs_status(const double f[], size_t n);

/* The unit a quantity is shown in: disp if it has one, else the SI unit. */
const char *coning_quantity_unit(const coning_quantity *q);

/* A CSV of m's outputs (DIR/name): a column t (s), then outputs 0..n-1 in
 * their display units. Rows: coning_model_csv_row. */
int coning_model_csv_open(coning_outdir *o, const char *name,
                          const coning_model *m, size_t n, coning_csv **csv,
                          coning_err *err);
/* The meanings of such a CSV's columns (t, then outputs 0..n-1) from an
 * output table (m->outputs, or the rows of coning_model_outputs), for
 * name.columns.json. */
int coning_model_csv_describe(coning_csv *csv, const coning_quantity *outs,
                              size_t n, coning_err *err);
/* One row: t and out[0..n-1] (SI) scaled to the display units; row is the
 * caller's scratch of n + 1 values. */
int coning_model_csv_row(coning_csv *csv, const coning_model *m, size_t n,
                         double t, const double out[], double row[],
                         coning_err *err);

/* A workspace of m for derived parameters p, for evaluating rhs, jac or
 * output outside an integrator: *ws = NULL for a model with none. Reset to
 * t = 0 (coning_model_ws_reset for another t0). */
int coning_model_ws_alloc(const coning_model *m, const void *p, void **ws,
                          coning_err *err);
void coning_model_ws_free(const coning_model *m, void *ws);
void coning_model_ws_reset(const coning_model *m, const void *p, void *ws,
                           double t0);
/* m->derive(p, ctx) with ctx = {NULL, NULL}: for models that read no
 * files, and for re-deriving a copy whose file data are already loaded. */
int coning_model_derive(const coning_model *m, void *p, coning_err *err);

/* The output rows of m for the derived parameters p: m->outputs, or buf
 * (noutputs rows) filled by m->outputs_for. */
const coning_quantity *coning_model_outputs(const coning_model *m,
                                            const void *p,
                                            coning_quantity *buf);
/* The outputs to plot for p into buf (at most n - 1 and a -1): the
 * model's plots_for, else plot_outputs, else the first four. Returns the
 * count. */
size_t coning_model_plots(const coning_model *m, const void *p, int *buf,
                          size_t n);

/* The registry (src/models/registry.c holds the only list). */
const coning_model *const *coning_models(void); /* NULL-terminated */
const coning_model *coning_model_find(const char *name);

/* Parameter-table helpers. */
const coning_param *coning_param_find(const coning_param *tab, size_t n,
                                      int section, const char *key);
/* Set every parameter of the table to its default (NAN for required ones,
 * zero counts for vectors, first choice for enums). */
void coning_params_defaults(const coning_param *tab, size_t n, void *dst);
/* The kind of record named `name` among q's kinds (q a RECORD or RECORDS
 * parameter), or NULL. */
const coning_record_kind *coning_record_kind_find(const coning_param *q,
                                                  const char *name);
/* The kind of record r (the struct of one record of q). */
const coning_record_kind *coning_record_kind_of(const coning_param *q,
                                                const void *r);
/* Record i of q in the parameters struct base (NULL beyond the count). */
const void *coning_record_at(const coning_param *q, const void *base, size_t i);

/* ---- table rows -------------------------------------------------------------
 * The one vocabulary for every model's and analysis's tables: a macro per
 * row type, expanding to a designated initialiser, so that a row names
 * what each value is and cannot put one in the wrong field.
 *   sec    CONING_SEC_PARAM (deck `parameters:`), CONING_SEC_INITIAL
 *          (`initial:`) or CONING_SEC_SETTINGS (an analysis's `run:`)
 *   S, f   the struct and its field (a member path: R[0], run.t_end)
 *   key    the deck key; unit the SI unit of the value ("1": none)
 *   def    SI default (REAL: NAN = required unless CONING_F_DERIVED_OK;
 *          ENUM: the index of a choice); lo, hi the SI range
 *   flags  CONING_F_* or 0;  doc one line with the paper symbol and source
 * A vector's capacity and a string's are the field's own size; nf is the
 * size_t field that receives a vector's count. */
#define CONING_PARAM_REAL(sec, S, f, key_, unit_, def_, lo, hi, flags_, doc_)  \
  {                                                                            \
    .key = (key_), .unit = (unit_), .type = CONING_REAL, .section = (sec),     \
    .offset = offsetof(S, f), .def = (def_), .min = (lo), .max = (hi),         \
    .flags = (flags_), .doc = (doc_)                                           \
  }
#define CONING_PARAM_INT(sec, S, f, key_, def_, lo, hi, doc_)                  \
  {                                                                            \
    .key = (key_), .unit = "1", .type = CONING_INT, .section = (sec),          \
    .offset = offsetof(S, f), .def = (def_), .min = (lo), .max = (hi),         \
    .doc = (doc_)                                                              \
  }
#define CONING_PARAM_BOOL(sec, S, f, key_, def_, doc_)                         \
  {                                                                            \
    .key = (key_), .unit = "1", .type = CONING_BOOL, .section = (sec),         \
    .offset = offsetof(S, f), .def = (def_), .min = 0, .max = 1, .doc = (doc_) \
  }
#define CONING_PARAM_ENUM(sec, S, f, key_, choices_, def_, doc_)               \
  {                                                                            \
    .key = (key_), .unit = "1", .type = CONING_ENUM, .section = (sec),         \
    .offset = offsetof(S, f), .def = (def_), .choices = (choices_),            \
    .doc = (doc_)                                                              \
  }
#define CONING_PARAM_VEC(sec, S, f, nf, key_, unit_, lo, hi, flags_, doc_)     \
  {                                                                            \
    .key = (key_), .unit = (unit_), .type = CONING_VEC, .section = (sec),      \
    .offset = offsetof(S, f), .min = (lo), .max = (hi), .flags = (flags_),     \
    .maxlen = sizeof(((S *)0)->f) / sizeof(double),                            \
    .count_offset = offsetof(S, nf), .doc = (doc_)                             \
  }
/* words: for a file name (CONING_F_PATH), the words that are not files
 * ("none"), or NULL */
#define CONING_PARAM_STR(sec, S, f, key_, flags_, words, doc_)                 \
  {                                                                            \
    .key = (key_), .unit = "1", .type = CONING_STR, .section = (sec),          \
    .offset = offsetof(S, f), .def = NAN, .flags = (flags_),                   \
    .choices = (words), .maxlen = sizeof(((S *)0)->f), .doc = (doc_)           \
  }

/* Records (see coning_record_kind): a list of up to the field's capacity
 * (an array member f of S, count in the size_t member nf) or one record
 * (member f, presence in nf: 0 or 1), of the kinds in the array `kinds_`
 * (coning_record_kind[]); tag_ the key selecting the kind (NULL: one kind),
 * R the record struct and kindf its int member receiving the kind index. */
#define CONING_PARAM_RECORDS(sec, S, f, nf, key_, kinds_, tag_, R, kindf,      \
                             doc_)                                             \
  {                                                                            \
    .key = (key_), .unit = "1", .type = CONING_RECORDS, .section = (sec),      \
    .offset = offsetof(S, f),                                                  \
    .maxlen = sizeof(((S *)0)->f) / sizeof(((S *)0)->f[0]),                    \
    .count_offset = offsetof(S, nf), .doc = (doc_), .kinds = (kinds_),         \
    .nkinds = CONING_COUNT(kinds_), .tag = (tag_),                             \
    .rec_size = sizeof(((S *)0)->f[0]), .kind_offset = offsetof(R, kindf)      \
  }
#define CONING_PARAM_RECORD(sec, S, f, nf, key_, kinds_, tag_, R, kindf, doc_) \
  {                                                                            \
    .key = (key_), .unit = "1", .type = CONING_RECORD, .section = (sec),       \
    .offset = offsetof(S, f), .maxlen = 1, .count_offset = offsetof(S, nf),    \
    .doc = (doc_), .kinds = (kinds_), .nkinds = CONING_COUNT(kinds_),          \
    .tag = (tag_), .rec_size = sizeof(((S *)0)->f),                            \
    .kind_offset = offsetof(R, kindf)                                          \
  }
/* Fields of a record (R the record struct): the parameter rows in section
 * CONING_SEC_FIELD. */
#define CONING_FIELD_REAL(R, f, key_, unit_, def_, lo, hi, flags_, doc_)       \
  CONING_PARAM_REAL(CONING_SEC_FIELD, R, f, key_, unit_, def_, lo, hi, flags_, \
                    doc_)
#define CONING_FIELD_INT(R, f, key_, def_, lo, hi, doc_)                       \
  CONING_PARAM_INT(CONING_SEC_FIELD, R, f, key_, def_, lo, hi, doc_)
#define CONING_FIELD_BOOL(R, f, key_, def_, doc_)                              \
  CONING_PARAM_BOOL(CONING_SEC_FIELD, R, f, key_, def_, doc_)
#define CONING_FIELD_ENUM(R, f, key_, choices_, def_, doc_)                    \
  CONING_PARAM_ENUM(CONING_SEC_FIELD, R, f, key_, choices_, def_, doc_)
#define CONING_FIELD_VEC(R, f, nf, key_, unit_, lo, hi, flags_, doc_)          \
  CONING_PARAM_VEC(CONING_SEC_FIELD, R, f, nf, key_, unit_, lo, hi, flags_,    \
                   doc_)
#define CONING_FIELD_STR(R, f, key_, flags_, words, doc_)                      \
  CONING_PARAM_STR(CONING_SEC_FIELD, R, f, key_, flags_, words, doc_)
#define CONING_FIELD_RECORD(R, f, nf, key_, kinds_, tag_, R2, kindf, doc_)     \
  CONING_PARAM_RECORD(CONING_SEC_FIELD, R, f, nf, key_, kinds_, tag_, R2,      \
                      kindf, doc_)
#define CONING_FIELD_RECORDS(R, f, nf, key_, kinds_, tag_, R2, kindf, doc_)    \
  CONING_PARAM_RECORDS(CONING_SEC_FIELD, R, f, nf, key_, kinds_, tag_, R2,     \
                       kindf, doc_)

/* A derived quantity (a double field of the params struct, written by
 * derive()) and an output column; the _DISP forms give the display unit
 * and the factor from SI (180/pi for rad -> deg). */
#define CONING_DERIVED(S, f, name_, unit_, doc_)                               \
  {                                                                            \
    .name = (name_), .unit = (unit_), .disp = "", .scale = 1.0,                \
    .offset = offsetof(S, f), .doc = (doc_)                                    \
  }
#define CONING_DERIVED_DISP(S, f, name_, unit_, disp_, scale_, doc_)           \
  {                                                                            \
    .name = (name_), .unit = (unit_), .disp = (disp_), .scale = (scale_),      \
    .offset = offsetof(S, f), .doc = (doc_)                                    \
  }
#define CONING_OUTPUT(name_, unit_, doc_)                                      \
  {                                                                            \
    .name = (name_), .unit = (unit_), .disp = "", .scale = 1.0, .doc = (doc_)  \
  }
#define CONING_OUTPUT_DISP(name_, unit_, disp_, scale_, doc_)                  \
  {                                                                            \
    .name = (name_), .unit = (unit_), .disp = (disp_), .scale = (scale_),      \
    .doc = (doc_)                                                              \
  }

/* Entries of a table, for .nparams = CONING_COUNT(params). */
#define CONING_COUNT(a) (sizeof(a) / sizeof((a)[0]))

#ifdef __cplusplus
}
#endif
#endif
