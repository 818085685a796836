/* tests/deck_test.c -- decks, units, --set, and the table of malformed decks
 * with the exact message each must produce (tests/decks/bad/EXPECTED). */
#include <stdio.h>
#include <string.h>
#include <unistd.h>
#include "check.h"
#include "util.h"
#include "coning/gyrostat.h"

static void test_units(void)
{
  coning_err err;
  coning_units *u = coning_units_alloc(&err);
  CHECK(u != NULL, "units: %s", err.msg);
  static const struct {
    const char *text, *si;
    double want, tol;
  } ok[] = {
      /* slug = 14.5939029 kg, ft = 0.3048 m (exact) */
      {"1800 slug ft^2", "kg m^2", 1800 * 14.59390293720636 * 0.3048 * 0.3048,
       1e-12},
      {"37.7 rad/s", "rad/s", 37.7, 1e-15},
      {"0.5 deg", "rad", 0.5 * M_PI / 180, 1e-15},
      {"12 min", "s", 720, 1e-15},
      {"5 lbf", "N", 5 * 4.4482216152605, 1e-12},
      {"0.32 N m s/rad", "N m s/rad", 0.32, 1e-15},
      {"2.5 deg/s", "rad/s", 2.5 * M_PI / 180, 1e-15},
      {"30 rpm", "rad/s", M_PI, 1e-12},
      /* torques: ft-lb and in-oz are forces times lengths, not masses */
      {"1.25 ft-lb", "N m", 1.25 * 1.3558179483314, 1e-12},
      {"1.25 ft-lbf", "N m", 1.25 * 1.3558179483314, 1e-12},
      {"1.25 lb ft", "N m", 1.25 * 1.3558179483314, 1e-12},
      {"8 in-oz", "N m", 8 * 0.0254 * 0.27801385095378125, 1e-12},
      {"8 oz in", "N m", 8 * 0.0254 * 0.27801385095378125, 1e-12},
      /* a mass moment in lb ft^2 stays a mass */
      {"3 lb ft^2", "kg m^2", 3 * 0.45359237 * 0.3048 * 0.3048, 1e-12},
      {"3 lbm ft^2", "kg m^2", 3 * 0.45359237 * 0.3048 * 0.3048, 1e-12},
      {"41 arcsec", "rad", 41 * M_PI / 648000, 1e-12},
      /* cycles per second for an angular rate; plain 1/s for a frequency */
      {"2 Hz", "rad/s", 4 * M_PI, 1e-15},
      {"2 Hz", "1/s", 2, 1e-15},
      {"0.5 kHz", "rad/s", 1000 * M_PI, 1e-15},
      {"2.385", "kg", 2.385, 0},
      {"  -0.2 deg ", "rad", -0.2 * M_PI / 180, 1e-15},
      {"1.0445e10 N m/rad^3", "N m/rad^3", 1.0445e10, 1e-15},
      {"0.021 slug ft^2", "kg m^2", 0.021 * 14.59390293720636 * 0.09290304,
       1e-12},
      {"50 slug*ft^2", "kg m^2", 50 * 14.59390293720636 * 0.09290304, 1e-12},
      /* typography: the same exact slug as "1.8 slug ft^2" (udunits2's
       * own read the 7th digit differently, issue 16); tol 0 below means
       * equal to the last bit */
      {"1.8 slug·ft²", "kg m^2", 1.8 * 14.593902937206364 * 0.09290304, 1e-15},
      {"2 kg⋅m²", "kg m^2", 2, 0},
      {"5 °/s", "rad/s", 5 * M_PI / 180, 1e-15},
      {"3 µrad", "rad", 3e-6, 1e-15},
      {"3 1/s", "rad/s", 3, 0}, /* SI: rad = 1 for a plain rate */
      {"3 s^-1", "rad/s", 3, 0},
      {"4 N m/deg", "N m/rad", 4 * 180 / M_PI, 1e-15},
      {"5 %", "1", 0.05, 1e-15}, /* a ratio for a dimensionless value */
      {"1e-300 s", "s", 1e-300, 1e-15},
  };
  for (size_t i = 0; i < sizeof ok / sizeof ok[0]; i++) {
    double v = NAN;
    int rc = coning_units_parse(u, ok[i].text, ok[i].si, &v, &err);
    CHECK(rc == 0, "\"%s\": %s", ok[i].text, err.msg);
    if (ok[i].tol == 0)
      CHECK(v == ok[i].want, "\"%s\" = %.17g", ok[i].text, v);
    else
      CHECK_REL(v, ok[i].want, ok[i].tol);
  }
  static const struct {
    const char *text, *si, *msg;
  } bad[] = {
      {"2 Hz", "s", "wrong dimension (expected s)"}, /* udunits: reciprocal */
      {"5 lb", "N", "wrong dimension (expected N)"},
      {"3 cm/s", "m", "wrong dimension"},
      {"1 blargs", "m", "unknown unit \"blargs\""},
      {"fast", "s", "expected a number"},
      {"", "s", "expected a number"},
      {"inf s", "s", "finite"},
      {"1e400 s", "s", "finite"},
      /* issue 16: factors, offsets, dates, hex, angles udunits2 cannot see */
      {"20 20 N m s/rad", "N m s/rad", "unexpected number \"20\""},
      {"20 2 N m s/rad", "N m s/rad", "unexpected number \"2\""},
      {"20 2.5 N m s/rad", "N m s/rad", "unexpected number"},
      {"20 N m s/rad @ 10", "N m s/rad", "unexpected '@'"},
      {"20 N m s/rad since 2000", "N m s/rad", "time stamp"},
      {"20 s after 2000", "s", "time stamp"},
      {"3 lg(re 1 mW)", "1", "unexpected '('"},
      {"0x1p4", "s", "hexadecimal"},
      {"nan", "s", "finite"},
      {"1e-310 s", "s", "magnitude at least 2.2e-308"},
      {"5 %", "rad", "a ratio is not an angle"},
      {"1 sr", "rad", "angle to the power 1, got 2"},
      {"1 deg^2", "rad", "angle to the power 1, got 2"},
      {"5 s rad", "s", "angle to the power 0, got 1"},
      {"5 N m s/rad^2", "N m s/rad", "angle to the power -1, got -2"},
      {"5 kg\xe2\x82\xac", "kg", "unexpected character"},
  };
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    double v;
    int rc = coning_units_parse(u, bad[i].text, bad[i].si, &v, &err);
    CHECK(rc == CONING_EINPUT && strstr(err.msg, bad[i].msg),
          "\"%s\" -> rc %d \"%s\"", bad[i].text, rc, err.msg);
  }
  coning_units_free(u);
}

static void test_nearest(void)
{
  const char *names[] = {"sigma0", "gamma", "beta", "rho_bar", NULL};
  CHECK(!strcmp(coning_nearest("sigma", names), "sigma0"), "sigma");
  CHECK(!strcmp(coning_nearest("rhobar", names), "rho_bar"), "rhobar");
  CHECK(coning_nearest("xyzzy", names) == NULL, "xyzzy");
  CHECK(coning_edit_distance("kitten", "sitting") == 3, "levenshtein");
}

/* --set overrides a value (with units), adds a missing one, and a value
 * given by --set is reported at "file:--set". */
static void test_set(void)
{
  static const char *base = "model: gyrostat\nparameters: {J11: 2.385, J22: "
                            "3.17, J33: 4.21}\ninitial: {w: [0.3, 0, 1.1]}\n";
  tcase t;
  memset(&t, 0, sizeof t);
  t.u = coning_units_alloc(&t.err);
  CHECK_OK(coning_deck_parse(&t.d, "set.yaml", base, strlen(base), &t.err),
           &t.err);
  CHECK_OK(coning_deck_set(t.d, "parameters.J33=4.5 kg m^2", &t.err), &t.err);
  CHECK_OK(coning_deck_set(t.d, "run.t_end=2 min", &t.err), &t.err);
  CHECK_OK(coning_case_setup(&t.c, t.d, t.u, &t.err), &t.err);
  const double *J = t.c.p;
  CHECK(J[8] == 4.5, "J33 = %g", J[8]);
  coning_case_release(&t.c);
  CHECK_OK(coning_deck_set(t.d, "parameters.J11=-3", &t.err), &t.err);
  CHECK(coning_case_setup(&t.c, t.d, t.u, &t.err) != 0,
        "negative J11 accepted");
  CHECK(strstr(t.err.msg, "set.yaml:--set: parameters.J11:"), "msg %s",
        t.err.msg);
  CHECK(coning_deck_set(t.d, "no_equals_sign", &t.err) == CONING_EINPUT, "set");
  coning_case_release(&t.c);
  /* a value in brackets is a list (issue 9: list-valued keys could not be
   * set); each item may carry its unit, and is reported at "--set" */
  CHECK_OK(coning_deck_set(t.d, "parameters.J11=2.385", &t.err), &t.err);
  CHECK_OK(coning_deck_set(t.d, "parameters.cone_axis=[1, 0, 0]", &t.err),
           &t.err);
  CHECK_OK(coning_deck_set(t.d, "initial.w=[0.3, \"2 rad/s\", 0]", &t.err),
           &t.err);
  CHECK(coning_case_setup(&t.c, t.d, t.u, &t.err) == 0, "list --set: %s",
        t.err.msg);
  if (t.c.p) {
    const coning_gyro_params *g = t.c.p;
    CHECK(g->ne == 3 && g->e[0] == 1 && g->e[1] == 0 && g->e[2] == 0,
          "cone_axis: %zu values", g->ne);
    CHECK(g->nw0 == 3 && g->w0[1] == 2.0, "w: %zu values, w2 %g", g->nw0,
          g->w0[1]);
  }
  coning_case_release(&t.c);
  CHECK_OK(coning_deck_set(t.d, "initial.w=[0.3, fast, 0]", &t.err), &t.err);
  CHECK(coning_case_setup(&t.c, t.d, t.u, &t.err) == CONING_EINPUT &&
            strstr(t.err.msg, "set.yaml:--set: initial.w[1]: expected a "
                              "number"),
        "bad list item: %s", t.err.msg);
  CHECK(coning_deck_set(t.d, "initial.w=[0.3, 0", &t.err) == CONING_EINPUT &&
            strstr(t.err.msg, "--set initial.w"),
        "malformed list: %s", t.err.msg);
  CHECK_OK(coning_deck_set(t.d, "initial.w=[0.3, 0, 1.1]", &t.err), &t.err);
  CHECK_OK(coning_deck_set(t.d, "parameters.J11=-3", &t.err), &t.err);
  /* a clone is independent of its source */
  coning_deck *c2;
  CHECK_OK(coning_deck_clone(&c2, t.d, &t.err), &t.err);
  CHECK_OK(coning_deck_set(c2, "parameters.J11=2.9", &t.err), &t.err);
  CHECK(!strcmp(coning_node_text(coning_deck_get(t.d, "parameters.J11")), "-3"),
        "clone shares nodes");
  coning_deck_free(c2);
  tcase_close(&t);
}

/* A file named in a deck is relative to the deck's directory; a name with
 * a scheme, an absolute path and a --set value are left as given. */
/* The event pre-pass (issue 16 items 2, 10): aliases, depth, documents and
 * tags checked before libyaml builds a document. */
static void test_yaml(void)
{
  coning_err err;
  coning_deck *d = NULL;
  static const struct {
    const char *text, *msg;
  } bad[] = {
      {"a: 1\n---\nb: 2\n", "y.yaml:2:1: a second YAML document"},
      {"a: !evil 20\n", "y.yaml:1:4: YAML tag !evil is not supported"},
      {"a: !!str 20\n", "YAML tag tag:yaml.org,2002:str is not supported"},
      {"a: !t {b: 1}\n", "YAML tag !t is not supported"},
      {"a: *nowhere\n", "y.yaml:1:4: undefined alias *nowhere"},
      {"a: &x [1, 2]\nb: [*x, *x, [*y]]\n", "undefined alias *y"},
  };
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    err.msg[0] = '\0';
    int rc =
        coning_deck_parse(&d, "y.yaml", bad[i].text, strlen(bad[i].text), &err);
    CHECK(rc == CONING_EINPUT && strstr(err.msg, bad[i].msg),
          "\"%s\": rc %d \"%s\"", bad[i].text, rc, err.msg);
    coning_deck_free(d);
  }
  /* nesting: 64 levels are a deck, 65 are not; through an alias too */
  char deep[400];
  for (int lv = 63; lv <= 64; lv++) {
    size_t o = (size_t)snprintf(deep, sizeof deep, "a: ");
    for (int k = 0; k < lv; k++)
      deep[o++] = '[';
    for (int k = 0; k < lv; k++)
      deep[o++] = ']';
    deep[o] = '\0';
    int rc = coning_deck_parse(&d, "y.yaml", deep, o, &err);
    /* the root mapping is level 1 */
    CHECK(lv == 63 ? rc == CONING_OK
                   : rc == CONING_EINPUT &&
                         strstr(err.msg, "nested too deeply (more than 64"),
          "%d levels: rc %d %s", lv + 1, rc, rc ? err.msg : "");
    coning_deck_free(d);
  }
  const char *via = "x: &x [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[1]]]]]]]]]]]]]]]]"
                    "]]]]]]]]]]]]]]]]\ny: [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[*x]"
                    "]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]\n";
  CHECK(coning_deck_parse(&d, "y.yaml", via, strlen(via), &err) ==
                CONING_EINPUT &&
            strstr(err.msg, "nested too deeply through alias *x"),
        "depth through an alias: %s", err.msg);
  coning_deck_free(d);
  /* aliases: a few are fine; their expansion is counted, not performed */
  const char *ok = "a: &v \"2.385 kg\"\nb: *v\nc: [*v, *v]\n";
  CHECK_OK(coning_deck_parse(&d, "y.yaml", ok, strlen(ok), &err), &err);
  CHECK(d && !strcmp(coning_node_text(coning_deck_get(d, "b")), "2.385 kg"),
        "alias value");
  coning_deck_free(d);
  char bomb[2048];
  size_t o = (size_t)snprintf(bomb, sizeof bomb, "a0: &a0 [x,x,x,x,x,x,x,x]\n");
  for (int lv = 1; lv < 7; lv++)
    o += (size_t)snprintf(bomb + o, sizeof bomb - o,
                          "a%d: &a%d [*a%d,*a%d,*a%d,*a%d,*a%d,*a%d,*a%d,*a%d]"
                          "\n",
                          lv, lv, lv - 1, lv - 1, lv - 1, lv - 1, lv - 1,
                          lv - 1, lv - 1, lv - 1);
  /* 8^6 x 9 values: 2.4 million, past 100 000 at level 6 */
  CHECK(coning_deck_parse(&d, "y.yaml", bomb, o, &err) == CONING_EINPUT &&
            strstr(err.msg, "aliases expand to more than 100000 values"),
        "bomb: %s", err.msg);
  coning_deck_free(d);
  /* --set paths: every part named */
  CHECK_OK(coning_deck_parse(&d, "y.yaml", "a: 1\n", 5, &err), &err);
  static const char *const badset[] = {".=5",    "..=5",   "run.=5",
                                       ".run=5", "a..b=5", "=5"};
  for (size_t i = 0; i < sizeof badset / sizeof badset[0]; i++)
    CHECK(coning_deck_set(d, badset[i], &err) == CONING_EINPUT,
          "--set %s accepted", badset[i]);
  /* a long value is quoted cut, with its length */
  char longset[2100];
  memset(longset, 'x', sizeof longset - 1);
  longset[sizeof longset - 1] = '\0';
  CHECK(coning_deck_set(d, longset, &err) == CONING_EINPUT &&
            strstr(err.msg, "... (2099 characters)") && strlen(err.msg) < 200,
        "long --set: %s", err.msg);
  coning_deck_free(d);
}

static void test_paths(void)
{
  typedef struct {
    char a[64], b[64], c[64], e[64], f[64];
  } S;
  static const coning_param tab[] = {
      CONING_PARAM_STR(CONING_SEC_PARAM, S, a, "a", CONING_F_PATH, NULL,
                       "file"),
      CONING_PARAM_STR(CONING_SEC_PARAM, S, b, "b", CONING_F_PATH, NULL,
                       "file"),
      CONING_PARAM_STR(CONING_SEC_PARAM, S, c, "c", CONING_F_PATH, NULL,
                       "file"),
      CONING_PARAM_STR(CONING_SEC_PARAM, S, e, "e", 0, NULL,
                       "a label, not a file"),
      /* a file name whose table lists words that are not files (issue 9:
       * "appendage: none" was read as the file decks/sub/none) */
      CONING_PARAM_STR(CONING_SEC_PARAM, S, f, "f", CONING_F_PATH, "none|off",
                       "file, or none"),
  };
  static const char *text = "parameters: {a: m.yaml, b: builtin:baseline, c: "
                            "/abs/m.yaml, e: x.yaml, f: none}\n";
  coning_err err = {0};
  coning_units *u = coning_units_alloc(&err);
  coning_deck *d = NULL;
  CHECK_OK(
      coning_deck_parse(&d, "decks/sub/case.yaml", text, strlen(text), &err),
      &err);
  S s;
  memset(&s, 0, sizeof s);
  const coning_node *m = coning_deck_get(d, "parameters");
  CHECK_OK(coning_deck_bind(d, m, "parameters", tab, 5, CONING_SEC_PARAM, u, &s,
                            &err),
           &err);
  CHECK(!strcmp(s.a, "decks/sub/m.yaml"), "a = %s", s.a);
  CHECK(!strcmp(s.b, "builtin:baseline"), "b = %s", s.b);
  CHECK(!strcmp(s.c, "/abs/m.yaml"), "c = %s", s.c);
  CHECK(!strcmp(s.e, "x.yaml"), "e = %s", s.e);
  CHECK(!strcmp(s.f, "none"), "f = %s (a word of the table, not a file)", s.f);
  CHECK_OK(coning_deck_set(d, "parameters.f=off.yaml", &err), &err);
  CHECK_OK(coning_deck_set(d, "parameters.a=here.yaml", &err), &err);
  m = coning_deck_get(d, "parameters");
  CHECK_OK(coning_deck_bind(d, m, "parameters", tab, 5, CONING_SEC_PARAM, u, &s,
                            &err),
           &err);
  CHECK(!strcmp(s.f, "off.yaml"), "f = %s (a file, not the word)", s.f);
  CHECK(!strcmp(s.a, "here.yaml"), "--set a = %s", s.a);
  coning_deck_free(d);
  /* a deck made from another's text (a sweep's case template, named
   * sweep_case.yaml) keeps the original's directory; its clones too */
  char dir[64];
  CHECK_OK(coning_deck_parse(&d, "sweep_case.yaml", text, strlen(text), &err),
           &err);
  CHECK(coning_deck_base(d, dir, sizeof dir) == NULL, "no directory");
  CHECK_OK(coning_deck_set_base(d, "decks/sub", &err), &err);
  coning_deck *c = NULL;
  CHECK_OK(coning_deck_clone(&c, d, &err), &err);
  memset(&s, 0, sizeof s);
  m = coning_deck_get(c, "parameters");
  CHECK_OK(coning_deck_bind(c, m, "parameters", tab, 5, CONING_SEC_PARAM, u, &s,
                            &err),
           &err);
  CHECK(!strcmp(s.a, "decks/sub/m.yaml"), "template a = %s", s.a);
  CHECK(!strcmp(s.c, "/abs/m.yaml") && !strcmp(s.f, "none"), "c, f");
  coning_deck_free(c);
  coning_deck_free(d);
  coning_units_free(u);
}

/* The malformed-deck table: each file and its exact message. */
static void test_bad_decks(void)
{
  CHECK(chdir(CONING_SOURCE_DIR) == 0, "chdir");
  FILE *f = fopen("tests/decks/bad/EXPECTED", "r");
  CHECK(f != NULL, "EXPECTED missing");
  if (!f) return;
  char line[2048];
  int n = 0;
  coning_units *u = coning_units_alloc(NULL);
  while (fgets(line, sizeof line, f)) {
    if (line[0] == '#') continue;
    line[strcspn(line, "\n")] = '\0';
    char *tab = strchr(line, '\t');
    if (!tab) continue;
    *tab = '\0';
    char path[2600];
    snprintf(path, sizeof path, "tests/decks/bad/%s", line);
    coning_err err;
    coning_err_clear(&err);
    coning_deck *d = NULL;
    coning_case c;
    int rc = coning_deck_load(&d, path, &err);
    if (!rc) rc = coning_case_setup(&c, d, u, &err);
    if (!rc) coning_case_release(&c);
    CHECK(rc == CONING_EINPUT, "%s: rc %d", line, rc);
    CHECK(!strcmp(err.msg, tab + 1), "%s:\n   got  %s\n   want %s", line,
          err.msg, tab + 1);
    coning_deck_free(d);
    n++;
  }
  fclose(f);
  coning_units_free(u);
  CHECK(n >= 20, "only %d bad decks", n);
}

/* The structured fields of an error (the Python binding's exception
 * attributes) say what the message says: where, which key, what was
 * expected -- set where the error is raised, for a value the binder
 * rejects and for a check across parameters in derive(). */
static void test_err_fields(void)
{
  CHECK(chdir(CONING_SOURCE_DIR) == 0, "chdir");
  static const struct {
    const char *file, *key, *expected;
    int line, col;
  } cases[] = {
      {"negative_inertia.yaml", "parameters.A", "a positive value in kg m^2",
       10, 6},
      {"not_a_number.yaml", "parameters.gamma",
       "a number with an optional unit of N m s/rad", 13, 10},
      {"unknown_unit.yaml", "parameters.b_rotor", "a unit of m", 6, 12},
      {"triangle.yaml", "parameters.I33", "", 9, 8},
      {"missing_param.yaml", "parameters.C",
       "rotor spin-axis inertia C (000 Table 1)", 3, 3},
  };
  coning_units *u = coning_units_alloc(NULL);
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    char path[256];
    snprintf(path, sizeof path, "tests/decks/bad/%s", cases[i].file);
    coning_err err;
    coning_err_clear(&err);
    coning_deck *d = NULL;
    coning_case c;
    int rc = coning_deck_load(&d, path, &err);
    if (!rc) rc = coning_case_setup(&c, d, u, &err);
    CHECK(rc == CONING_EINPUT, "%s: rc %d", cases[i].file, rc);
    CHECK(!strcmp(err.file, path), "%s: file \"%s\"", cases[i].file, err.file);
    CHECK(!strcmp(err.key, cases[i].key), "%s: key \"%s\", want \"%s\"",
          cases[i].file, err.key, cases[i].key);
    CHECK(!strcmp(err.expected, cases[i].expected),
          "%s: expected \"%s\", want \"%s\"", cases[i].file, err.expected,
          cases[i].expected);
    if (cases[i].line) /* the place the message starts with */
      CHECK(err.line == cases[i].line && err.col == cases[i].col,
            "%s: at %d:%d, want %d:%d", cases[i].file, err.line, err.col,
            cases[i].line, cases[i].col);
    char head[4 * CONING_ERR_FIELD];
    snprintf(head, sizeof head, "%s:%d:%d: %s: ", err.file, err.line, err.col,
             err.key);
    CHECK(!strncmp(err.msg, head, strlen(head)) || !cases[i].line,
          "%s: message \"%s\" does not start with its fields \"%s\"",
          cases[i].file, err.msg, head);
    coning_deck_free(d);
  }
  coning_units_free(u);
}

/* Records (CONING_RECORD, CONING_RECORDS): a list of tagged mappings, each
 * bound by its kind's fields with units, defaults and ranges; one nested
 * record; every error names the record's place and the field. */
typedef struct {
  int kind;
  double k, c, m;
  double at[3];
  size_t nat;
  char on[32];
} rec_t;
typedef struct {
  int kind;
  double g;
} sub_t;
typedef struct {
  int kind;
  double C;
  sub_t motor;
  size_t has_motor;
} rot_t;
typedef struct {
  rec_t d[3];
  size_t nd;
  rot_t r[2];
  size_t nr;
  double J;
} recs_t;

static const coning_param spring_f[] = {
    CONING_FIELD_REAL(rec_t, k, "k", "N/m", NAN, 0, INFINITY, CONING_F_GT_MIN,
                      "spring k"),
    CONING_FIELD_REAL(rec_t, c, "c", "N s/m", 0.25, 0, INFINITY, 0, "dashpot"),
    CONING_FIELD_REAL(rec_t, m, "mass", "kg", NAN, 0, INFINITY, CONING_F_GT_MIN,
                      "mass"),
    CONING_FIELD_VEC(rec_t, at, nat, "at", "m", -INFINITY, INFINITY, 0,
                     "anchor"),
    CONING_FIELD_STR(rec_t, on, "on", 0, NULL, "carrier"),
};
static const coning_param ring_f[] = {
    /* the same struct member under another key: kinds share fields */
    CONING_FIELD_REAL(rec_t, k, "beta", "kg m^2", NAN, 0, INFINITY,
                      CONING_F_GT_MIN, "ring inertia"),
    CONING_FIELD_STR(rec_t, on, "on", 0, NULL, "carrier"),
};
static const coning_record_kind rec_kinds[] = {
    {"spring_mass", spring_f, CONING_COUNT(spring_f), "a spring-mass"},
    {"ring", ring_f, CONING_COUNT(ring_f), "a ring"},
};
static const coning_param sub_f[] = {
    CONING_FIELD_REAL(sub_t, g, "torque", "N m", 0, -INFINITY, INFINITY, 0,
                      "torque"),
};
static const coning_record_kind sub_kinds[] = {
    {"constant", sub_f, CONING_COUNT(sub_f), "constant torque"},
    {"none", NULL, 0, "no motor"},
};
static const coning_param rot_f[] = {
    CONING_FIELD_REAL(rot_t, C, "C", "kg m^2", NAN, 0, INFINITY,
                      CONING_F_GT_MIN, "axial inertia"),
    CONING_FIELD_RECORD(rot_t, motor, has_motor, "motor", sub_kinds, "law",
                        sub_t, kind, "motor law"),
};
static const coning_record_kind rot_kinds[] = {
    {"rotor", rot_f, CONING_COUNT(rot_f), "a rotor"},
};
static const coning_param rec_tab[] = {
    CONING_PARAM_RECORDS(CONING_SEC_PARAM, recs_t, d, nd, "dampers", rec_kinds,
                         "type", rec_t, kind, "dampers"),
    CONING_PARAM_RECORDS(CONING_SEC_PARAM, recs_t, r, nr, "rotors", rot_kinds,
                         NULL, rot_t, kind, "rotors"),
    CONING_PARAM_REAL(CONING_SEC_PARAM, recs_t, J, "J", "kg m^2", 1, 0,
                      INFINITY, 0, "inertia"),
};

static int bind_text(const char *text, recs_t *r, const coning_units *u,
                     const char **sets, coning_err *err)
{
  coning_deck *d = NULL;
  int rc = coning_deck_parse(&d, "rec.yaml", text, strlen(text), err);
  for (size_t i = 0; !rc && sets && sets[i]; i++)
    rc = coning_deck_set(d, sets[i], err);
  memset(r, 0, sizeof *r);
  coning_params_defaults(rec_tab, CONING_COUNT(rec_tab), r);
  if (!rc)
    rc = coning_deck_bind(d, coning_deck_get(d, "parameters"), "parameters",
                          rec_tab, CONING_COUNT(rec_tab), CONING_SEC_PARAM, u,
                          r, err);
  if (!rc) { /* a sweep path through a record finds its field's row */
    const coning_param *q =
        coning_deck_param_at(d, "parameters.dampers[0].mass", rec_tab,
                             CONING_COUNT(rec_tab), CONING_SEC_PARAM);
    if (r->nd && r->d[0].kind == 0)
      CHECK(q && !strcmp(q->key, "mass") && !strcmp(q->unit, "kg"),
            "param_at: %s", q ? q->key : "NULL");
    const coning_param *q2 =
        coning_deck_param_at(d, "parameters.rotors[0].motor.torque", rec_tab,
                             CONING_COUNT(rec_tab), CONING_SEC_PARAM);
    if (r->nr && r->r[0].has_motor && r->r[0].motor.kind == 0)
      CHECK(q2 && !strcmp(q2->unit, "N m"), "param_at nested");
  }
  coning_deck_free(d);
  return rc;
}

static void test_records(void)
{
  coning_err err;
  coning_units *u = coning_units_alloc(&err);
  recs_t r;
  const char *ok =
      "parameters:\n"
      "  dampers:\n"
      "    - {type: spring_mass, k: \"2.385 lbf/ft\", mass: 0.75, at: [1, 0, "
      "\"20 cm\"], on: wheel}\n"
      "    - {type: ring, beta: \"3 slug ft^2\", on: platform}\n"
      "  rotors: [{C: 0.5, motor: {law: constant, torque: \"2 ft lbf\"}}]\n";
  CHECK_OK(bind_text(ok, &r, u, NULL, &err), &err);
  CHECK(r.nd == 2 && r.d[0].kind == 0 && r.d[1].kind == 1, "kinds %zu", r.nd);
  /* lbf/ft = 4.4482216152605 N / 0.3048 m exactly; the default c kept */
  CHECK_REL(r.d[0].k, 2.385 * 4.4482216152605 / 0.3048, 1e-14);
  CHECK(r.d[0].c == 0.25 && r.d[0].m == 0.75, "c %g m %g", r.d[0].c, r.d[0].m);
  CHECK(r.d[0].nat == 3 && r.d[0].at[2] == 0.2, "at %zu", r.d[0].nat);
  CHECK(!strcmp(r.d[0].on, "wheel") && !strcmp(r.d[1].on, "platform"), "on");
  CHECK_REL(r.d[1].k, 3 * 14.59390293720636 * 0.3048 * 0.3048, 1e-14);
  CHECK(r.nr == 1 && r.r[0].has_motor && r.r[0].motor.kind == 0, "motor");
  CHECK_REL(r.r[0].motor.g, 2 * 1.3558179483314004, 1e-14);
  CHECK(r.J == 1, "J default");
  /* --set reaches into a record, adds one at the end, takes a mapping */
  const char *sets[] = {"parameters.dampers[0].c=0.5 N s/m",
                        "parameters.dampers[2]={type: ring, beta: 7, on: x}",
                        NULL};
  CHECK_OK(bind_text(ok, &r, u, sets, &err), &err);
  CHECK(r.nd == 3 && r.d[0].c == 0.5 && r.d[2].kind == 1 && r.d[2].k == 7,
        "--set records: %zu", r.nd);
  const char *far[] = {"parameters.dampers[4].c=1", NULL};
  CHECK(bind_text(ok, &r, u, far, &err) == CONING_EINPUT &&
            strstr(err.msg, "index 4 beyond the list's 2 item(s)"),
        "--set far index: %s", err.msg);
  /* every error names the record and field where it is */
  static const struct {
    const char *text, *msg;
  } bad[] = {
      {"parameters:\n  dampers: [{type: spring_mass, k: 1, mas: 2}]\n",
       "rec.yaml:2:39: parameters.dampers[0].mas: unknown key (did you mean "
       "\"mass\"?)"},
      {"parameters:\n  dampers: [{type: sprng_mass, k: 1}]\n",
       "rec.yaml:2:20: parameters.dampers[0].type: expected one of "
       "spring_mass|ring, got sprng_mass (did you mean \"spring_mass\"?)"},
      {"parameters:\n  dampers: [{k: 1}]\n",
       "rec.yaml:2:13: parameters.dampers[0]: missing type (expected one of "
       "spring_mass|ring)"},
      {"parameters:\n  dampers: [{type: spring_mass, k: 1}]\n",
       "rec.yaml:2:13: parameters.dampers[0].mass: missing required field "
       "(expected mass in kg)"},
      {"parameters:\n  dampers:\n    - {type: ring, on: a, beta: \"2 kg\"}\n",
       "rec.yaml:3:33: parameters.dampers[0].beta: unit \"kg\" has the wrong "
       "dimension (expected kg m^2)"},
      {"parameters:\n  dampers: [{type: ring, beta: -1}]\n",
       "rec.yaml:2:32: parameters.dampers[0].beta: expected a positive value "
       "in kg m^2, got -1 kg m^2"},
      {"parameters:\n  dampers: {type: ring, beta: 1}\n",
       "rec.yaml:2:12: parameters.dampers: expected a list of mappings "
       "([{...}, "
       "{...}]), got a mapping"},
      {"parameters:\n  dampers: [ring]\n",
       "rec.yaml:2:13: parameters.dampers[0]: expected a mapping of field: "
       "value with type: one of spring_mass|ring, got a scalar"},
      {"parameters:\n  dampers: [{type: ring, beta: 1}, {type: ring, beta: 1},"
       " {type: ring, beta: 1}, {type: ring, beta: 1}]\n",
       "rec.yaml:2:12: parameters.dampers: expected at most 3 entries (the "
       "model's capacity), got 4"},
      {"parameters:\n  rotors: [{C: 1, motor: {law: constant, torq: 2}}]\n",
       "rec.yaml:2:42: parameters.rotors[0].motor.torq: unknown key (did you "
       "mean \"torque\"?)"},
      {"parameters:\n  rotors: [{C: 1, motor: {law: none, torque: 2}}]\n",
       "rec.yaml:2:38: parameters.rotors[0].motor.torque: unknown key "
       "(valid: law)"},
  };
  for (size_t i = 0; i < CONING_COUNT(bad); i++) {
    CHECK(bind_text(bad[i].text, &r, u, NULL, &err) == CONING_EINPUT &&
              !strcmp(err.msg, bad[i].msg),
          "bad record %zu:\n  got  %s\n  want %s", i, err.msg, bad[i].msg);
    CHECK(err.line > 0 && err.key[0], "bad record %zu: fields %d %s", i,
          err.line, err.key);
  }
  coning_units_free(u);
}

int main(void)
{
  coning_init();
  test_units();
  test_nearest();
  test_yaml();
  test_set();
  test_paths();
  test_records();
  test_bad_decks();
  test_err_fields();
  return check_report("deck_test");
}
