/* appendage_load.c: the appendage modal-data file (YAML, read with the
 * project's deck reader so every message names file:line:col), format
 * "coning-appendage-1", documented in docs/appendage-format.md. Three forms:
 * explicit sub-bodies + mode-shape columns (Phi of seed 002, Eq. 5), modal
 * integrals only (P, H of include/coning/appendage.h), or a `cantilever:`
 * generator section. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "coning/appendage.h"
#include "coning/model.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

enum { U_MASS = 0, U_LENGTH, U_INERTIA, U_N };

typedef struct {
  const coning_deck *d;
  const coning_units *u;
  double scale[U_N]; /* SI per file unit of plain numbers */
  char uname[U_N][64];
} ctx;

static const char *const si_of[U_N] = {"kg", "m", "kg m^2"};

static const char *where(const ctx *c, const coning_node *n, char *buf,
                         size_t len)
{
  return coning_node_where(c->d, n, buf, len);
}

/* The node a coning_appendage_finish() message is about, from the item it
 * names ("mode 3", "sub-body 2", "inertia about Q", ...), so that checks
 * made after loading also say file:line:col (issue 16); the file's top if
 * none. */
static const coning_node *finish_node(const coning_node *root, const char *msg)
{
  const coning_node *bodies = coning_node_get(root, "bodies"),
                    *modes = coning_node_get(root, "modes"),
                    *in = coning_node_get(root, "integrals"), *n = NULL;
  const char *t;
  size_t i = 0, k = 0;
  if (strstr(msg, "pointing sub-body"))
    n = coning_node_get(root, "point_body");
  else if ((t = strstr(msg, "sub-body ")) &&
           sscanf(t, "sub-body %zu, mode %zu", &i, &k) == 2)
    n = coning_node_item(
        coning_node_get(coning_node_item(modes, k - 1), "shape"), i - 1);
  else if (t && sscanf(t, "sub-body %zu", &i) == 1)
    n = coning_node_item(bodies, i - 1);
  else if ((t = strstr(msg, ": mode ")) && sscanf(t, ": mode %zu", &k) == 1)
    n = coning_node_item(modes, k - 1);
  else if ((t = strstr(msg, "at modes (")) &&
           sscanf(t, "at modes (%zu", &k) == 1)
    n = coning_node_item(modes, k - 1);
  else if (strstr(msg, "inertia about Q"))
    n = coning_node_get(in, "inertia_Q");
  else if (strstr(msg, "modal mass fraction") || strstr(msg, "modal integrals"))
    n = coning_node_get(in, "P");
  else if (strstr(msg, "modal inertia fraction"))
    n = coning_node_get(in, "H");
  else if (strstr(msg, "total mass"))
    n = coning_node_get(in, "mass");
  return n ? n : root;
}

/* Plain number (strtod consumes it all)? */
static int plain(const char *s, double *v)
{
  char *end;
  if (!s || !*s) return 0;
  *v = strtod(s, &end);
  while (*end == ' ')
    end++;
  return *end == '\0';
}

/* A real of kind k (U_MASS...): plain numbers are in the file's `units:`
 * (SI by default), strings "value unit" are converted by udunits2. */
static int real_k(const ctx *c, const coning_node *n, const char *key, int k,
                  double *v, coning_err *err)
{
  char at[600];
  const char *s = coning_node_text(n);
  if (!s)
    return coning_errf(err, CONING_EINPUT,
                       "%s: %s: expected a number or a \"value unit\" string "
                       "in %s, got a %s",
                       where(c, n, at, sizeof at), key, si_of[k],
                       coning_node_kind_of(n) == CONING_NODE_MAP ? "mapping"
                                                                 : "sequence");
  if (plain(s, v)) {
    *v *= c->scale[k];
  } else if (coning_node_real(c->d, n, key, c->u, si_of[k], v, err)) {
    return err->code;
  }
  if (!isfinite(*v))
    return coning_errf(err, CONING_EINPUT, "%s: %s: expected a finite value",
                       where(c, n, at, sizeof at), key);
  return CONING_OK;
}

/* A plain number only (mode shapes, modal integrals: their units follow from
 * `units:`). */
static int real_plain(const ctx *c, const coning_node *n, const char *key,
                      double *v, coning_err *err)
{
  char at[600];
  const char *s = coning_node_text(n);
  if (!s || !plain(s, v) || !isfinite(*v))
    return coning_errf(err, CONING_EINPUT,
                       "%s: %s: expected a plain finite number (the units of "
                       "mode shapes and modal integrals follow from `units:`),"
                       " got %s",
                       where(c, n, at, sizeof at), key,
                       s ? s : "a mapping or sequence");
  return CONING_OK;
}

/* A frequency in rad/s. udunits2 takes Hz as 1/s, which would convert
 * "2.0 Hz" to 2.0 rad/s; a value in Hz (kHz, ...) is read as cycles per
 * second, times 2 pi. (cps and rpm already carry the 2 pi in udunits2.) */
static int freq(const ctx *c, const coning_node *n, const char *key, double *v,
                coning_err *err)
{
  char at[600];
  const char *s = coning_node_text(n);
  if (s && strstr(s, "Hz")) {
    if (coning_node_real(c->d, n, key, c->u, "Hz", v, err)) return err->code;
    *v *= 2 * M_PI;
  } else if (coning_node_real(c->d, n, key, c->u, "rad/s", v, err)) {
    return err->code;
  }
  if (!(*v > 0) || !isfinite(*v))
    return coning_errf(err, CONING_EINPUT,
                       "%s: %s: expected a positive frequency (rad/s or Hz),"
                       " got %g rad/s",
                       where(c, n, at, sizeof at), key, *v);
  return CONING_OK;
}

/* Sequence of exactly `len` plain/kind reals (kind < 0: plain). */
static int vec(const ctx *c, const coning_node *n, const char *key, int kind,
               size_t len, double *v, coning_err *err)
{
  char at[600], ki[300];
  if (coning_node_kind_of(n) != CONING_NODE_SEQ || coning_node_size(n) != len)
    return coning_errf(err, CONING_EINPUT,
                       "%s: %s: expected a list of %zu numbers%s%s",
                       where(c, n, at, sizeof at), key, len,
                       kind >= 0 ? " in " : "", kind >= 0 ? si_of[kind] : "");
  for (size_t i = 0; i < len; i++) {
    snprintf(ki, sizeof ki, "%s[%zu]", key, i);
    int rc = kind >= 0 ? real_k(c, coning_node_item(n, i), ki, kind, &v[i], err)
                       : real_plain(c, coning_node_item(n, i), ki, &v[i], err);
    if (rc) return rc;
  }
  return CONING_OK;
}

/* Inertia as 3 (principal J11 J22 J33), 6 (J11 J22 J33 J12 J23 J31, matrix
 * entries) or 9 (row-major) values. */
static int inertia(const ctx *c, const coning_node *n, const char *key,
                   double J[9], coning_err *err)
{
  char at[600], ki[300];
  size_t m = coning_node_size(n);
  if (coning_node_kind_of(n) != CONING_NODE_SEQ || (m != 3 && m != 6 && m != 9))
    return coning_errf(err, CONING_EINPUT,
                       "%s: %s: expected 3 (J11 J22 J33), 6 (J11 J22 J33 J12 "
                       "J23 J31) or 9 (row-major) values in kg m^2",
                       where(c, n, at, sizeof at), key);
  double v[9];
  for (size_t i = 0; i < m; i++) {
    snprintf(ki, sizeof ki, "%s[%zu]", key, i);
    if (real_k(c, coning_node_item(n, i), ki, U_INERTIA, &v[i], err))
      return err->code;
  }
  memset(J, 0, 9 * sizeof *J);
  if (m == 9) {
    memcpy(J, v, sizeof v);
  } else {
    J[0] = v[0], J[4] = v[1], J[8] = v[2];
    if (m == 6) {
      J[1] = J[3] = v[3]; /* J12 */
      J[5] = J[7] = v[4]; /* J23 */
      J[2] = J[6] = v[5]; /* J31 */
    }
  }
  return CONING_OK;
}

/* Reject keys not in `valid` (NULL-terminated), suggesting the nearest. */
static int keys_ok(const ctx *c, const coning_node *map, const char *path,
                   const char *const *valid, coning_err *err)
{
  char at[600];
  for (size_t i = 0; i < coning_node_size(map); i++) {
    const char *k = coning_node_key(map, i);
    int ok = 0;
    for (size_t j = 0; valid[j] && !ok; j++)
      ok = !strcmp(k, valid[j]);
    if (ok) continue;
    const char *near = coning_nearest(k, valid);
    where(c, coning_node_keynode(map, i), at, sizeof at);
    if (near)
      return coning_errf(err, CONING_EINPUT,
                         "%s: %s%s%s: unknown key (did you mean \"%s\"?)", at,
                         path, *path ? "." : "", k, near);
    char list[400] = "";
    for (size_t j = 0; valid[j]; j++) {
      strncat(list, valid[j], sizeof list - strlen(list) - 1);
      if (valid[j + 1]) strncat(list, ", ", sizeof list - strlen(list) - 1);
    }
    return coning_errf(err, CONING_EINPUT,
                       "%s: %s%s%s: unknown key (expected one of: %s)", at,
                       path, *path ? "." : "", k, list);
  }
  return CONING_OK;
}

static int need_map(const ctx *c, const coning_node *n, const char *key,
                    coning_err *err)
{
  char at[600];
  if (!n || coning_node_kind_of(n) != CONING_NODE_MAP)
    return coning_errf(err, CONING_EINPUT, "%s: %s: expected a mapping",
                       n ? where(c, n, at, sizeof at) : coning_deck_file(c->d),
                       key);
  return CONING_OK;
}

static int need_seq(const ctx *c, const coning_node *n, const char *key,
                    coning_err *err)
{
  char at[600];
  if (coning_node_kind_of(n) != CONING_NODE_SEQ || coning_node_size(n) == 0)
    return coning_errf(err, CONING_EINPUT, "%s: %s: expected a non-empty list",
                       where(c, n, at, sizeof at), key);
  return CONING_OK;
}

/* ---- cantilever section --------------------------------------------------*/

typedef struct {
  int n, modes, axis;
  double root[3];
  size_t nroot;
  double length, mass, EI_y, EI_z, GJ, EA, rho_a, rho_t;
  double tip_mass, tip_J_axial, tip_J_trans, tip_J_trans2, tip_offset, delta;
  double ea_offset;
  double tune_y, tune_z, tune_torsion;
  char name[64];
} cant_bind;

static const coning_param cant_params[] = {
    CONING_PARAM_INT(CONING_SEC_PARAM, cant_bind, n, "n", 10, 1, 400,
                     "number of sub-bodies n (002 Table 1: 26)"),
    CONING_PARAM_INT(CONING_SEC_PARAM, cant_bind, modes, "modes", 3, 1,
                     CONING_APPENDAGE_MAX_MODES, "modes kept N"),
    CONING_PARAM_INT(CONING_SEC_PARAM, cant_bind, axis, "axis", 3, 1, 3,
                     "beam axis in the platform basis (1, 2 or 3)"),
    CONING_PARAM_VEC(CONING_SEC_PARAM, cant_bind, root, nroot, "root", "m",
                     -INFINITY, INFINITY, 0,
                     "clamp position from Q [x1, x2, x3]"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, cant_bind, length, "length", "m", NAN,
                      0, INFINITY, CONING_F_GT_MIN, "beam length L"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, cant_bind, mass, "mass", "kg", NAN, 0,
                      INFINITY, CONING_F_GT_MIN,
                      "beam mass (without tip body)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, cant_bind, EI_y, "EI_y", "N m^2", NAN,
                      0, INFINITY, CONING_F_GT_MIN | CONING_F_DERIVED_OK,
                      "flexural rigidity about local y (deflection along z)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, cant_bind, EI_z, "EI_z", "N m^2", NAN,
                      0, INFINITY, CONING_F_GT_MIN | CONING_F_DERIVED_OK,
                      "flexural rigidity about local z (deflection along y)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, cant_bind, GJ, "GJ", "N m^2", NAN, 0,
                      INFINITY, CONING_F_GT_MIN | CONING_F_DERIVED_OK,
                      "torsional rigidity"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, cant_bind, EA, "EA", "N", NAN, 0,
                      INFINITY, CONING_F_GT_MIN | CONING_F_DERIVED_OK,
                      "axial rigidity (default 1e4 max(EI)/L^2)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, cant_bind, rho_a, "rho_a", "m", NAN, 0,
                      INFINITY, CONING_F_GT_MIN,
                      "section radius of gyration about the axis"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, cant_bind, rho_t, "rho_t", "m", NAN, 0, INFINITY,
        CONING_F_DERIVED_OK,
        "section radius of gyration, transverse (default rho_a/sqrt 2)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, cant_bind, tip_mass, "tip_mass", "kg",
                      0, 0, INFINITY, 0, "rigid tip body mass"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, cant_bind, tip_J_axial, "tip_J_axial",
                      "kg m^2", 0, 0, INFINITY, 0,
                      "tip body inertia about the beam axis"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, cant_bind, tip_J_trans, "tip_J_trans", "kg m^2", 0, 0,
        INFINITY, 0,
        "tip body inertia about a transverse axis through its centre"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, cant_bind, tip_J_trans2, "tip_J_trans2", "kg m^2",
        NAN, 0, INFINITY, CONING_F_DERIVED_OK,
        "tip body inertia about the second transverse axis (local z; default "
        "tip_J_trans)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, cant_bind, tip_offset, "tip_offset",
                      "m", 0, -INFINITY, INFINITY, 0,
                      "tip body centre beyond the beam end"),
    CONING_PARAM_REAL(
        CONING_SEC_PARAM, cant_bind, ea_offset, "ea_offset", "m", 0, -INFINITY,
        INFINITY, 0,
        "elastic axis offset from the mass axis along local y (bending along z "
        "couples with torsion)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, cant_bind, delta, "delta", "1", 0, 0,
                      0.999999, 0,
                      "modal damping ratio of every mode (002 Table 1: 0.01)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, cant_bind, tune_y, "tune_y", "rad/s",
                      NAN, 0, INFINITY, CONING_F_GT_MIN | CONING_F_DERIVED_OK,
                      "first frequency deflecting along y (rescales EI_z)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, cant_bind, tune_z, "tune_z", "rad/s",
                      NAN, 0, INFINITY, CONING_F_GT_MIN | CONING_F_DERIVED_OK,
                      "first frequency deflecting along z (rescales EI_y)"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, cant_bind, tune_torsion, "tune_torsion",
                      "rad/s", NAN, 0, INFINITY,
                      CONING_F_GT_MIN | CONING_F_DERIVED_OK,
                      "first torsion frequency (rescales GJ)"),
    CONING_PARAM_STR(CONING_SEC_PARAM, cant_bind, name, "name", 0, NULL,
                     "label"),
};
#undef CB

static int cantilever(coning_appendage **out, const ctx *c,
                      const coning_node *map, const char *name, coning_err *err)
{
  cant_bind b;
  memset(&b, 0, sizeof b);
  coning_params_defaults(cant_params, CONING_COUNT(cant_params), &b);
  snprintf(b.name, sizeof b.name, "%s", name);
  if (coning_deck_bind(c->d, map, "cantilever", cant_params,
                       CONING_COUNT(cant_params), CONING_SEC_PARAM, c->u, &b,
                       err))
    return err->code;
  /* frequencies given in Hz: re-read as cycles per second (see freq()) */
  static const char *const tk[3] = {"tune_y", "tune_z", "tune_torsion"};
  double *tv[3] = {&b.tune_y, &b.tune_z, &b.tune_torsion};
  for (int q = 0; q < 3; q++) {
    const coning_node *v = coning_node_get(map, tk[q]);
    char key[64];
    snprintf(key, sizeof key, "cantilever.%s", tk[q]);
    if (v && freq(c, v, key, tv[q], err)) return err->code;
  }
  if (b.nroot != 0 && b.nroot != 3) {
    char at[600];
    return coning_errf(err, CONING_EINPUT,
                       "%s: cantilever.root: expected 3 coordinates in m, "
                       "got %zu",
                       where(c, coning_node_get(map, "root"), at, sizeof at),
                       b.nroot);
  }
  coning_cantilever cc;
  coning_cantilever_defaults(&cc);
  cc.n = (size_t)b.n;
  cc.nmodes = (size_t)b.modes;
  cc.axis = b.axis;
  for (int d = 0; d < 3; d++)
    cc.r0[d] = b.nroot ? b.root[d] : 0.0;
  cc.length = b.length, cc.mass = b.mass, cc.EI_y = b.EI_y, cc.EI_z = b.EI_z;
  cc.GJ = b.GJ, cc.EA = b.EA, cc.rho_a = b.rho_a, cc.rho_t = b.rho_t;
  cc.tip_mass = b.tip_mass, cc.tip_J_axial = b.tip_J_axial;
  cc.tip_J_trans = b.tip_J_trans, cc.tip_offset = b.tip_offset;
  cc.tip_J_trans2 = b.tip_J_trans2;
  cc.ea_offset = b.ea_offset;
  cc.delta = b.delta, cc.tune_y = b.tune_y, cc.tune_z = b.tune_z;
  cc.tune_torsion = b.tune_torsion;
  snprintf(cc.name, sizeof cc.name, "%s", b.name);
  if (coning_appendage_cantilever(out, &cc, err)) {
    char at[600];
    return coning_err_prefix(err, "%s: ", where(c, map, at, sizeof at));
  }
  return CONING_OK;
}

/* The appendage's checks and integrals (coning_appendage_finish), errors
 * prefixed with the place in the file they are about; *out = a, or a
 * freed. */
static int finish(coning_appendage **out, coning_appendage *a, double tol,
                  const ctx *c, const coning_node *root, coning_err *err)
{
  if (coning_appendage_finish(a, tol, err)) {
    char at[600];
    coning_err_prefix(
        err, "%s: ", where(c, finish_node(root, err->msg), at, sizeof at));
    coning_appendage_free(a);
    return err->code;
  }
  *out = a;
  return CONING_OK;
}

/* ---- explicit and integrals forms ---------------------------------------- */

static int modes_list(const ctx *c, const coning_node *modes, size_t *N,
                      coning_err *err)
{
  if (!modes)
    return coning_errf(err, CONING_EINPUT,
                       "%s: modes: missing (expected a list of modes with "
                       "sigma, delta, label, shape)",
                       coning_deck_file(c->d));
  if (need_seq(c, modes, "modes", err)) return err->code;
  *N = coning_node_size(modes);
  if (*N > CONING_APPENDAGE_MAX_MODES) {
    char at[600];
    return coning_errf(err, CONING_EINPUT,
                       "%s: modes: expected at most %d "
                       "modes, got %zu",
                       where(c, modes, at, sizeof at),
                       CONING_APPENDAGE_MAX_MODES, *N);
  }
  return CONING_OK;
}

static int mode_common(const ctx *c, const coning_node *m, size_t k,
                       double delta_def, coning_appendage *a,
                       const char *const *valid, coning_err *err)
{
  char key[64], at[600];
  snprintf(key, sizeof key, "modes[%zu]", k);
  if (need_map(c, m, key, err) || keys_ok(c, m, key, valid, err))
    return err->code;
  const coning_node *s = coning_node_get(m, "sigma");
  if (!s)
    return coning_errf(err, CONING_EINPUT,
                       "%s: %s.sigma: missing (expected the fixed-base "
                       "frequency in rad/s or Hz)",
                       where(c, m, at, sizeof at), key);
  snprintf(key, sizeof key, "modes[%zu].sigma", k);
  if (freq(c, s, key, &a->sigma[k], err)) return err->code;
  const coning_node *dn = coning_node_get(m, "delta");
  a->delta[k] = delta_def;
  if (dn) {
    snprintf(key, sizeof key, "modes[%zu].delta", k);
    if (real_plain(c, dn, key, &a->delta[k], err)) return err->code;
    if (!(a->delta[k] >= 0 && a->delta[k] < 1))
      return coning_errf(err, CONING_EINPUT,
                         "%s: %s: expected a damping ratio in [0, 1), got %g",
                         where(c, dn, at, sizeof at), key, a->delta[k]);
  }
  const coning_node *ln = coning_node_get(m, "label");
  if (ln) {
    const char *t = coning_node_text(ln);
    if (!t || strlen(t) >= CONING_APPENDAGE_LABEL)
      return coning_errf(err, CONING_EINPUT,
                         "%s: modes[%zu].label: expected a string of at most "
                         "%d characters",
                         where(c, ln, at, sizeof at), k,
                         CONING_APPENDAGE_LABEL - 1);
    snprintf(a->labels + k * CONING_APPENDAGE_LABEL, CONING_APPENDAGE_LABEL,
             "%s", t);
  }
  return CONING_OK;
}

static int explicit_form(coning_appendage **out, const ctx *c,
                         const coning_node *root, const coning_node *bodies,
                         double delta_def, int normalise, double tol,
                         coning_err *err)
{
  char at[600], key[96];
  if (need_seq(c, bodies, "bodies", err)) return err->code;
  const size_t n = coning_node_size(bodies);
  size_t N;
  const coning_node *modes = coning_node_get(root, "modes");
  if (modes_list(c, modes, &N, err)) return err->code;
  coning_appendage *a = coning_appendage_alloc(n, N, err);
  if (!a) return err->code;
  static const char *const bkeys[] = {"mass", "r", "inertia", NULL};
  for (size_t i = 0; i < n; i++) {
    const coning_node *b = coning_node_item(bodies, i);
    snprintf(key, sizeof key, "bodies[%zu]", i);
    if (need_map(c, b, key, err) || keys_ok(c, b, key, bkeys, err)) goto fail;
    const coning_node *mn = coning_node_get(b, "mass"),
                      *rn = coning_node_get(b, "r"),
                      *jn = coning_node_get(b, "inertia");
    if (!mn || !rn) {
      coning_errf(err, CONING_EINPUT,
                  "%s: %s: expected mass (kg) and r (3 coordinates of Q^i "
                  "from Q, m)%s",
                  where(c, b, at, sizeof at), key,
                  !mn ? "; mass is missing" : "; r is missing");
      goto fail;
    }
    snprintf(key, sizeof key, "bodies[%zu].mass", i);
    if (real_k(c, mn, key, U_MASS, &a->mass[i], err)) goto fail;
    if (!(a->mass[i] > 0)) {
      coning_errf(err, CONING_EINPUT,
                  "%s: %s: expected a positive mass in "
                  "kg, got %g",
                  where(c, mn, at, sizeof at), key, a->mass[i]);
      goto fail;
    }
    snprintf(key, sizeof key, "bodies[%zu].r", i);
    if (vec(c, rn, key, U_LENGTH, 3, a->r + 3 * i, err)) goto fail;
    if (jn) {
      snprintf(key, sizeof key, "bodies[%zu].inertia", i);
      if (inertia(c, jn, key, a->inertia + 9 * i, err)) goto fail;
    }
  }
  static const char *const mkeys[] = {"sigma", "delta", "label", "shape", NULL};
  const double ms = sqrt(c->scale[U_MASS]), ls = c->scale[U_LENGTH];
  for (size_t k = 0; k < N; k++) {
    const coning_node *m = coning_node_item(modes, k);
    if (mode_common(c, m, k, delta_def, a, mkeys, err)) goto fail;
    const coning_node *sh = coning_node_get(m, "shape");
    if (!sh) {
      coning_errf(err, CONING_EINPUT,
                  "%s: modes[%zu].shape: missing (expected %zu rows "
                  "[u1, u2, u3, beta1, beta2, beta3], one per sub-body)",
                  where(c, m, at, sizeof at), k, n);
      goto fail;
    }
    size_t ns = coning_node_size(sh);
    int nested =
        coning_node_kind_of(sh) == CONING_NODE_SEQ && ns == n && ns > 0 &&
        coning_node_kind_of(coning_node_item(sh, 0)) == CONING_NODE_SEQ;
    if (coning_node_kind_of(sh) != CONING_NODE_SEQ ||
        (!nested && ns != 6 * n)) {
      coning_errf(err, CONING_EINPUT,
                  "%s: modes[%zu].shape: expected %zu rows of 6 values "
                  "[u1, u2, u3, beta1, beta2, beta3] (or %zu values), got %zu",
                  where(c, sh, at, sizeof at), k, n, 6 * n, ns);
      goto fail;
    }
    for (size_t i = 0; i < n; i++) {
      double row[6];
      if (nested) {
        snprintf(key, sizeof key, "modes[%zu].shape[%zu]", k, i);
        if (vec(c, coning_node_item(sh, i), key, -1, 6, row, err)) goto fail;
      } else {
        for (int q = 0; q < 6; q++) {
          snprintf(key, sizeof key, "modes[%zu].shape[%zu]", k, 6 * i + q);
          if (real_plain(c, coning_node_item(sh, 6 * i + (size_t)q), key,
                         &row[q], err))
            goto fail;
        }
      }
      /* file units -> SI for an eta normalised in file units (see
       * docs/appendage-format.md): u rows / sqrt(ms), beta rows /
       * (sqrt(ms) ls) */
      for (int q = 0; q < 6; q++)
        a->phi[(6 * i + (size_t)q) * N + k] = row[q] / (q < 3 ? ms : ms * ls);
    }
    if (normalise) {
      double g = 0;
      for (size_t i = 0; i < n; i++) {
        const double *J = a->inertia + 9 * i, *p = a->phi + 6 * i * N + k;
        for (int d = 0; d < 3; d++)
          g += a->mass[i] * p[d * N] * p[d * N];
        for (int p1 = 0; p1 < 3; p1++)
          for (int q = 0; q < 3; q++)
            g += p[(3 + p1) * N] * J[3 * p1 + q] * p[(3 + q) * N];
      }
      if (!(g > 0)) {
        coning_errf(err, CONING_EINPUT,
                    "%s: modes[%zu].shape: zero modal mass (an all-zero "
                    "shape, or motion only of massless coordinates)",
                    where(c, sh, at, sizeof at), k);
        goto fail;
      }
      double s = 1 / sqrt(g);
      for (size_t q = 0; q < 6 * n; q++)
        a->phi[q * N + k] *= s;
    }
  }
  const coning_node *pb = coning_node_get(root, "point_body");
  if (pb) {
    double v;
    const char *t = coning_node_text(pb);
    if (!t || !plain(t, &v) || v != floor(v) || v < 1 || v > (double)n) {
      coning_errf(err, CONING_EINPUT,
                  "%s: point_body: expected a sub-body number 1..%zu, got %s",
                  where(c, pb, at, sizeof at), n, t ? t : "a list or map");
      goto fail;
    }
    a->point_body = (size_t)v - 1;
  }
  return finish(out, a, tol, c, root, err);
fail:
  coning_appendage_free(a);
  return err->code;
}

/* 3 x N matrix as 3 rows of N plain numbers. */
static int rows3(const ctx *c, const coning_node *n, const char *key, size_t N,
                 double scale, double *dst, coning_err *err)
{
  char at[600], ki[96];
  if (coning_node_kind_of(n) != CONING_NODE_SEQ || coning_node_size(n) != 3)
    return coning_errf(err, CONING_EINPUT,
                       "%s: %s: expected 3 rows (B axes 1, 2, 3) of %zu "
                       "values (one per mode)",
                       where(c, n, at, sizeof at), key, N);
  for (size_t d = 0; d < 3; d++) {
    snprintf(ki, sizeof ki, "%s[%zu]", key, d);
    if (vec(c, coning_node_item(n, d), ki, -1, N, dst + d * N, err))
      return err->code;
    for (size_t k = 0; k < N; k++)
      dst[d * N + k] *= scale;
  }
  return CONING_OK;
}

static int integrals_form(coning_appendage **out, const ctx *c,
                          const coning_node *root, const coning_node *in,
                          double delta_def, coning_err *err)
{
  char at[600];
  if (need_map(c, in, "integrals", err)) return err->code;
  static const char *const ikeys[] = {
      "mass",    "first_moment", "inertia_Q",  "P", "H",
      "point_r", "point_u",      "point_beta", NULL};
  if (keys_ok(c, in, "integrals", ikeys, err)) return err->code;
  size_t N;
  const coning_node *modes = coning_node_get(root, "modes");
  if (modes_list(c, modes, &N, err)) return err->code;
  coning_appendage *a = coning_appendage_alloc(0, N, err);
  if (!a) return err->code;
  static const char *const req[] = {"mass", "inertia_Q", "P", "H"};
  for (int q = 0; q < 4; q++)
    if (!coning_node_get(in, req[q])) {
      coning_errf(err, CONING_EINPUT,
                  "%s: integrals.%s: missing (expected mass, first_moment, "
                  "inertia_Q, P and H)",
                  where(c, in, at, sizeof at), req[q]);
      goto fail;
    }
  if (real_k(c, coning_node_get(in, "mass"), "integrals.mass", U_MASS,
             &a->mass_total, err))
    goto fail;
  const coning_node *fm = coning_node_get(in, "first_moment");
  /* first moment in kg m: plain numbers scale as mass x length */
  if (fm) {
    if (vec(c, fm, "integrals.first_moment", -1, 3, a->first_moment, err))
      goto fail;
    for (int d = 0; d < 3; d++)
      a->first_moment[d] *= c->scale[U_MASS] * c->scale[U_LENGTH];
  }
  if (inertia(c, coning_node_get(in, "inertia_Q"), "integrals.inertia_Q",
              a->inertia_Q, err))
    goto fail;
  const double ms = sqrt(c->scale[U_MASS]), ls = c->scale[U_LENGTH];
  if (rows3(c, coning_node_get(in, "P"), "integrals.P", N, ms, a->P, err) ||
      rows3(c, coning_node_get(in, "H"), "integrals.H", N, ms * ls, a->H, err))
    goto fail;
  const coning_node *pr = coning_node_get(in, "point_r"),
                    *pu = coning_node_get(in, "point_u"),
                    *pbt = coning_node_get(in, "point_beta");
  if (pr && vec(c, pr, "integrals.point_r", U_LENGTH, 3, a->point_r, err))
    goto fail;
  if (pu && rows3(c, pu, "integrals.point_u", N, 1 / ms, a->point_u, err))
    goto fail;
  if (pbt && rows3(c, pbt, "integrals.point_beta", N, 1 / (ms * ls),
                   a->point_beta, err))
    goto fail;
  static const char *const mkeys[] = {"sigma", "delta", "label", NULL};
  for (size_t k = 0; k < N; k++)
    if (mode_common(c, coning_node_item(modes, k), k, delta_def, a, mkeys, err))
      goto fail;
  return finish(out, a, 0, c, root, err);
fail:
  coning_appendage_free(a);
  return err->code;
}

int coning_appendage_from_node(coning_appendage **out, const coning_deck *d,
                               const coning_node *map, const coning_units *u,
                               coning_err *err)
{
  char at[600];
  *out = NULL;
  /* the caller's units system (a udunits2 system is loaded once per
   * process, not per file) */
  if (!u)
    return coning_errf(err, CONING_EINTERNAL,
                       "%s: reading appendage data needs a units system",
                       coning_deck_file(d));
  ctx c = {d, u, {1, 1, 1}, {"kg", "m", "kg m^2"}};
  int rc = CONING_OK;
#define FAIL(...)                                                              \
  do {                                                                         \
    rc = coning_errf(err, CONING_EINPUT, __VA_ARGS__);                         \
    goto done;                                                                 \
  } while (0)
  if (!map || coning_node_kind_of(map) != CONING_NODE_MAP)
    FAIL("%s: expected a mapping (format, name, units, bodies, modes, "
         "integrals or cantilever)",
         map ? where(&c, map, at, sizeof at) : coning_deck_file(d));
  static const char *const top[] = {
      "format", "name",      "units",      "delta",     "point_body", "bodies",
      "modes",  "integrals", "cantilever", "normalise", "ortho_tol",  NULL};
  if ((rc = keys_ok(&c, map, "", top, err))) goto done;
  const coning_node *fmt = coning_node_get(map, "format");
  if (fmt) {
    const char *t = coning_node_text(fmt);
    if (!t || strcmp(t, "coning-appendage-1"))
      FAIL("%s: format: expected coning-appendage-1, got %s",
           where(&c, fmt, at, sizeof at), t ? t : "a list or map");
  }
  char name[64] = "appendage";
  const coning_node *nm = coning_node_get(map, "name");
  if (nm) {
    const char *t = coning_node_text(nm);
    if (!t || strlen(t) >= sizeof name)
      FAIL("%s: name: expected a string of at most %zu characters",
           where(&c, nm, at, sizeof at), sizeof name - 1);
    snprintf(name, sizeof name, "%s", t);
  }
  const coning_node *un = coning_node_get(map, "units");
  if (un) {
    static const char *const ukeys[] = {"mass", "length", "inertia", NULL};
    if ((rc = need_map(&c, un, "units", err)) ||
        (rc = keys_ok(&c, un, "units", ukeys, err)))
      goto done;
    for (int k = 0; k < U_N; k++) {
      const coning_node *v = coning_node_get(un, ukeys[k]);
      if (!v) continue;
      const char *t = coning_node_text(v);
      if (!t || coning_units_convert(u, 1.0, t, si_of[k], &c.scale[k], err)) {
        rc = coning_errf(err, CONING_EINPUT,
                         "%s: units.%s: expected a unit of %s (e.g. %s), got "
                         "%s",
                         where(&c, v, at, sizeof at), ukeys[k],
                         k == U_MASS     ? "mass"
                         : k == U_LENGTH ? "length"
                                         : "inertia",
                         k == U_MASS     ? "slug"
                         : k == U_LENGTH ? "ft"
                                         : "slug ft^2",
                         t ? t : "a list or map");
        goto done;
      }
      snprintf(c.uname[k], sizeof c.uname[k], "%s", t);
    }
  }
  double delta_def = 0;
  const coning_node *dn = coning_node_get(map, "delta");
  if (dn) {
    if ((rc = real_plain(&c, dn, "delta", &delta_def, err))) goto done;
    if (!(delta_def >= 0 && delta_def < 1))
      FAIL("%s: delta: expected a damping ratio in [0, 1), got %g",
           where(&c, dn, at, sizeof at), delta_def);
  }
  int normalise = 1;
  const coning_node *nn = coning_node_get(map, "normalise");
  if (nn) {
    const char *t = coning_node_text(nn);
    if (t && (!strcmp(t, "true") || !strcmp(t, "yes")))
      normalise = 1;
    else if (t && (!strcmp(t, "false") || !strcmp(t, "no")))
      normalise = 0;
    else
      FAIL("%s: normalise: expected true or false",
           where(&c, nn, at, sizeof at));
  }
  double tol = 1e-6;
  const coning_node *tn = coning_node_get(map, "ortho_tol");
  if (tn && ((rc = real_plain(&c, tn, "ortho_tol", &tol, err)) || !(tol > 0)))
    FAIL("%s: ortho_tol: expected a positive number",
         where(&c, tn, at, sizeof at));
  const coning_node *bd = coning_node_get(map, "bodies"),
                    *ig = coning_node_get(map, "integrals"),
                    *cn = coning_node_get(map, "cantilever");
  int forms = (bd != NULL) + (ig != NULL) + (cn != NULL);
  if (forms != 1)
    FAIL("%s: expected exactly one of bodies (with modes), integrals (with "
         "modes) or cantilever, got %d",
         where(&c, map, at, sizeof at), forms);
  if (cn) {
    if (coning_node_get(map, "modes"))
      FAIL("%s: modes: not allowed with cantilever (the generator computes "
           "them; set cantilever.modes)",
           where(&c, coning_node_get(map, "modes"), at, sizeof at));
    if ((rc = need_map(&c, cn, "cantilever", err))) goto done;
    rc = cantilever(out, &c, cn, name, err);
  } else if (bd) {
    rc = explicit_form(out, &c, map, bd, delta_def, normalise, tol, err);
  } else {
    rc = integrals_form(out, &c, map, ig, delta_def, err);
  }
  if (rc == CONING_OK) snprintf((*out)->name, sizeof(*out)->name, "%s", name);
#undef FAIL
done:
  return rc;
}

/* "builtin:particle:MU:R3:SIGMA[:DELTA]" (SI): the simplified model's
 * appendage (002 Eqs. 15-18): one particle mu at r = [0 0 r3] from Q, two
 * modes u1, u2 at sigma, phi = 1/sqrt(mu) (so Phi^T M Phi = E), the axial
 * mode truncated (assumption 3). */
static int particle(coning_appendage **out, const char *path, coning_err *err)
{
  double v[4] = {NAN, NAN, NAN, 0.0};
  const char *s = path + 17;
  int k = 0;
  for (; k < 4 && *s; k++) {
    char *end;
    v[k] = strtod(s, &end);
    if (end == s || (*end && *end != ':')) break;
    s = *end ? end + 1 : end;
  }
  if (*s || k < 3 || !(v[0] > 0) || !(v[1] >= 0) || !(v[2] > 0) ||
      !(v[3] >= 0 && v[3] < 1) || !isfinite(v[0]) || !isfinite(v[1]) ||
      !isfinite(v[2]))
    return coning_errf(err, CONING_EINPUT,
                       "%s: expected builtin:particle:MU:R3:SIGMA[:DELTA] with "
                       "mass MU > 0 kg, distance R3 >= 0 m, frequency SIGMA > "
                       "0 rad/s, damping ratio DELTA in [0, 1)",
                       path);
  coning_appendage *a = coning_appendage_alloc(1, 2, err);
  if (!a) return err->code;
  snprintf(a->name, sizeof a->name, "particle");
  snprintf(a->source, sizeof a->source, "%.255s", path);
  a->mass[0] = v[0];
  a->r[2] = v[1];
  a->phi[0 * 2 + 0] = 1 / sqrt(v[0]); /* u1 row, mode 1 */
  a->phi[1 * 2 + 1] = 1 / sqrt(v[0]); /* u2 row, mode 2 */
  for (int m = 0; m < 2; m++) {
    a->sigma[m] = v[2];
    a->delta[m] = v[3];
    snprintf(a->labels + m * CONING_APPENDAGE_LABEL, CONING_APPENDAGE_LABEL,
             "bend_%d", m + 1);
  }
  if (coning_appendage_finish(a, 0, err)) {
    coning_appendage_free(a);
    return err->code;
  }
  *out = a;
  return CONING_OK;
}

int coning_appendage_load(coning_appendage **out, const char *path,
                          const char *relative_to, const coning_units *u,
                          coning_err *err)
{
  *out = NULL;
  if (!strcmp(path, "builtin:baseline"))
    return coning_appendage_baseline(out, err);
  if (!strcmp(path, "builtin:calibrated"))
    return coning_appendage_calibrated(out, err);
  if (!strncmp(path, "builtin:particle:", 17)) return particle(out, path, err);
  char full[1024];
  if (path[0] != '/' && relative_to && strchr(relative_to, '/')) {
    const char *slash = strrchr(relative_to, '/');
    int dl = (int)(slash - relative_to);
    if (snprintf(full, sizeof full, "%.*s/%s", dl, relative_to, path) >=
        (int)sizeof full)
      return coning_errf(err, CONING_EINPUT, "appendage file name too long: %s",
                         path);
  } else {
    if (snprintf(full, sizeof full, "%s", path) >= (int)sizeof full)
      return coning_errf(err, CONING_EINPUT, "appendage file name too long: %s",
                         path);
  }
  coning_deck *d = NULL;
  if (coning_deck_load(&d, full, err)) return err->code;
  int rc = coning_appendage_from_node(out, d, coning_deck_root(d), u, err);
  if (rc == CONING_OK)
    snprintf((*out)->source, sizeof(*out)->source, "%.255s", full);
  coning_deck_free(d);
  return rc;
}
