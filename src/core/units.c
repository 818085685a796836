/* src/core/units.c -- "<number> <unit>" strings to SI through udunits2.
 *
 * Before udunits2 sees a unit, engineers' spellings it lacks or misreads are
 * rewritten token by token:
 *   deg, degs -> degree        (udunits2 knows "degree", not "deg")
 *   lbm       -> lb            (pound mass)
 *   slug, ozf -> their exact SI definitions (udunits2's database rounds
 *                them to 6 and 7 digits: 14.5939 kg, 0.2780139 N)
 *   lb, oz next to a bare length (ft, in) -> lbf, ozf: "ft-lb", "lb ft",
 *     "in-oz" are torques (udunits2 reads "ft-lb" as ft times pound MASS and
 *     "in oz" as a fluid-ounce volume); "lb ft^2" stays a mass moment.
 * udunits2 also calls s and Hz "convertible" (reciprocally); we accept a
 * conversion only if the quotient of the two units is dimensionless.
 *
 * udunits2 is not reentrant: its unit parser (ut_parse, a yacc grammar)
 * and its error-message handler are process-wide state. Every call into
 * it is made under one process-wide lock, udunits_lock -- the library's
 * only static mutable object, guarding the one dependency that has state
 * of its own -- so cases may be set up in any number of threads (sweeps,
 * the Python binding). */
#include <ctype.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <udunits2.h>
#include "coning/units.h"

struct coning_units {
  ut_system *sys;
};

static pthread_mutex_t udunits_lock = PTHREAD_MUTEX_INITIALIZER;

coning_units *coning_units_alloc(coning_err *err)
{
  coning_units *u = calloc(1, sizeof *u);
  if (!u) {
    coning_errf(err, CONING_ENOMEM, "units: out of memory");
    return NULL;
  }
  pthread_mutex_lock(&udunits_lock);
  /* udunits2 prints parse errors on stderr by default; we report our own. */
  ut_set_error_message_handler(ut_ignore);
  u->sys = ut_read_xml(NULL);
  pthread_mutex_unlock(&udunits_lock);
  if (!u->sys) {
    coning_errf(err, CONING_EIO,
                "units: cannot load the udunits2 database (set "
                "UDUNITS2_XML_PATH; is libudunits2-data installed?)");
    free(u);
    return NULL;
  }
  return u;
}

void coning_units_free(coning_units *u)
{
  if (!u) return;
  pthread_mutex_lock(&udunits_lock);
  ut_free_system(u->sys);
  pthread_mutex_unlock(&udunits_lock);
  free(u);
}

enum { TOK_MAX = 32, UNIT_MAX = 256 };

typedef struct {
  char text[UNIT_MAX];
  size_t len;
  char sep; /* separator that followed: ' ', '/', '\0' */
  int has_exp;
} utok;

static int is_length(const char *t)
{
  return !strcmp(t, "ft") || !strcmp(t, "in") || !strcmp(t, "foot") ||
         !strcmp(t, "inch");
}

/* Rewrite aliases; out must hold UNIT_MAX. Returns 0, or -1 if too long. */
static int rewrite(const char *in, char *out)
{
  utok tok[TOK_MAX];
  size_t nt = 0;
  const char *s = in;
  while (*s) {
    while (*s == ' ' || *s == '*' || *s == '.')
      s++;
    if (!*s) break;
    if (nt == TOK_MAX) return -1;
    utok *t = &tok[nt++];
    t->len = 0;
    t->has_exp = 0;
    /* a token: letters/digits/^/+/_ ; '-' between letters is a product */
    while (*s && *s != ' ' && *s != '*' && *s != '/' && *s != '.' &&
           !(*s == '-' && t->len > 0 &&
             isalpha((unsigned char)t->text[t->len - 1]) &&
             isalpha((unsigned char)s[1]))) {
      if (t->len + 1 >= UNIT_MAX) return -1;
      if (*s == '^' || isdigit((unsigned char)*s)) t->has_exp = t->len > 0;
      t->text[t->len++] = *s++;
    }
    t->text[t->len] = '\0';
    t->sep = ' ';
    if (*s == '/') {
      t->sep = '/';
      s++;
    } else if (*s == '-') {
      s++;
    }
    if (t->len == 0) nt--; /* stray '/' etc.: let udunits complain */
  }
  for (size_t i = 0; i < nt; i++) {
    char *t = tok[i].text;
    if (!strcmp(t, "deg") || !strcmp(t, "degs") || !strcmp(t, "degrees"))
      strcpy(t, "degree");
    else if (!strncmp(t, "deg^", 4))
      memmove(t + 6, t + 3, strlen(t + 3) + 1), memcpy(t, "degree", 6);
    else if (!strcmp(t, "lbm"))
      strcpy(t, "lb");
  }
  for (size_t i = 0; i < nt; i++) {
    char *t = tok[i].text;
    int lb = !strcmp(t, "lb"), oz = !strcmp(t, "oz");
    if (!lb && !oz) continue;
    int beside = (i > 0 && is_length(tok[i - 1].text)) ||
                 (i + 1 < nt && is_length(tok[i + 1].text));
    if (beside) strcpy(t, lb ? "lbf" : "ozf");
  }
  for (size_t i = 0; i < nt; i++) {
    char *t = tok[i].text;
    /* slug = lbf s^2/ft = 0.45359237 g_n / 0.3048 kg exactly; ozf = lbf/16 */
    const char *exact = !strcmp(t, "slug")  ? "(14.593902937206364 kg)"
                        : !strcmp(t, "ozf") ? "(0.27801385095378125 N)"
                                            : NULL;
    if (exact)
      strcpy(t, exact);
    else if (!strncmp(t, "slug^", 5) || !strncmp(t, "ozf^", 4)) {
      char rest[UNIT_MAX];
      const char *car = strchr(t, '^');
      snprintf(rest, sizeof rest, "%s%s",
               t[0] == 's' ? "(14.593902937206364 kg)"
                           : "(0.27801385095378125 N)",
               car);
      strcpy(t, rest);
    }
  }
  size_t o = 0;
  for (size_t i = 0; i < nt; i++) {
    size_t l = strlen(tok[i].text);
    if (o + l + 2 >= UNIT_MAX) return -1;
    memcpy(out + o, tok[i].text, l);
    o += l;
    if (i + 1 < nt) out[o++] = tok[i].sep;
  }
  out[o] = '\0';
  return 0;
}

static ut_unit *parse_unit(const coning_units *u, const char *text)
{
  char buf[UNIT_MAX];
  if (rewrite(text, buf) != 0) return NULL;
  if (buf[0] == '\0') strcpy(buf, "1");
  return ut_parse(u->sys, buf, UT_ASCII);
}

/* Linear conversion only: a/b must be dimensionless. */
static int same_dimension(const coning_units *u, const ut_unit *a,
                          const ut_unit *b)
{
  if (!ut_are_convertible(a, b)) return 0;
  ut_unit *q = ut_divide(a, b);
  ut_unit *one = ut_get_dimensionless_unit_one(u->sys);
  int ok = q && ut_are_convertible(q, one);
  ut_free(q);
  return ok;
}

/* "Hz" for an angular rate means cycles per second: 1 Hz = 2 pi rad/s.
 * udunits2 converts Hz to rad/s with factor 1 (rad is dimensionless), a
 * factor-2-pi trap; so when the target is in rad and the source names Hz
 * but no rad, the converted value is scaled by 2 pi. */
static double hz_cycle_factor(const char *from, const char *to)
{
  if (!strstr(to, "rad") || strstr(from, "rad") || !strstr(from, "Hz"))
    return 1.0;
  return 2.0 * M_PI;
}

int coning_units_convert(const coning_units *u, double value, const char *from,
                         const char *to, double *out, coning_err *err)
{
  const double cycles = hz_cycle_factor(from, to);
  pthread_mutex_lock(&udunits_lock);
  ut_unit *a = parse_unit(u, from), *b = parse_unit(u, to);
  int rc = CONING_OK;
  if (!a) {
    rc = coning_errf(err, CONING_EINPUT,
                     "unknown unit \"%s\" (udunits2 syntax, e.g. \"kg m^2\", "
                     "\"rad/s\", \"deg\", \"ft lbf\")",
                     from);
  } else if (!b) {
    rc = coning_errf(err, CONING_EINPUT,
                     "internal: unknown SI unit \"%s\" in a table", to);
  } else if (!same_dimension(u, a, b)) {
    rc = coning_errf(err, CONING_EINPUT,
                     "unit \"%s\" has the wrong dimension (expected %s)", from,
                     strcmp(to, "1") ? to : "a dimensionless quantity");
  } else {
    cv_converter *cv = ut_get_converter(a, b);
    if (!cv) {
      rc = coning_errf(err, CONING_EINPUT, "cannot convert \"%s\" to \"%s\"",
                       from, to);
    } else {
      *out = cycles * cv_convert_double(cv, value);
      cv_free(cv);
    }
  }
  ut_free(a);
  ut_free(b);
  pthread_mutex_unlock(&udunits_lock);
  if (rc) coning_err_set_expected(err, "a unit of %s", to);
  return rc;
}

int coning_units_compatible(const coning_units *u, const char *unit,
                            const char *si_unit)
{
  pthread_mutex_lock(&udunits_lock);
  ut_unit *a = parse_unit(u, unit), *b = parse_unit(u, si_unit);
  int ok = a && b && same_dimension(u, a, b);
  ut_free(a);
  ut_free(b);
  pthread_mutex_unlock(&udunits_lock);
  return ok;
}

int coning_units_parse(const coning_units *u, const char *text,
                       const char *si_unit, double *value, coning_err *err)
{
  while (isspace((unsigned char)*text))
    text++;
  char *end;
  double v = strtod(text, &end);
  if (end == text) {
    coning_errf(err, CONING_EINPUT,
                "expected a number with an optional unit of %s, got \"%s\"",
                si_unit, text);
    coning_err_set_expected(err, "a number with an optional unit of %s",
                            si_unit);
    return CONING_EINPUT;
  }
  if (!isfinite(v)) {
    coning_errf(err, CONING_EINPUT, "expected a finite number, got \"%s\"",
                text);
    coning_err_set_expected(err, "a finite number");
    return CONING_EINPUT;
  }
  while (isspace((unsigned char)*end))
    end++;
  char unit[UNIT_MAX];
  size_t n = strlen(end);
  while (n > 0 && isspace((unsigned char)end[n - 1]))
    n--;
  if (n >= sizeof unit)
    return coning_errf(err, CONING_EINPUT, "unit string too long");
  memcpy(unit, end, n);
  unit[n] = '\0';
  if (n == 0) { /* plain number: SI */
    *value = v;
    return CONING_OK;
  }
  return coning_units_convert(u, v, unit, si_unit, value, err);
}
