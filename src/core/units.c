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
#include <errno.h>
#include <float.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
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

/* ---- what a deck may write ------------------------------------------------
 *
 * udunits2 reads far more than units: "20 N m s/rad" is a unit with a
 * factor 20 (so "20 20 N m s/rad" was 400), "@ 10" shifts its origin
 * ("20 ... @ 10" was 30), "since 2000" makes it a timestamp (2020), and
 * rad and sr are dimensionless, so an angle accepted "%", "sr" or "deg^2"
 * and a time "5 s rad". A deck's unit is therefore checked before
 * udunits2 sees it: names with integer powers, '*', '.', ' ' or '-' for
 * products, '/' or "per" for a quotient; no numbers (but the 1 of "1/s"),
 * no offsets, dates or logarithms; and the power of angle must be the
 * parameter's, where the unit names an angle at all (a plain "1/s" for
 * rad/s is SI's convention that rad = 1). */

/* Engineers' typography to ASCII: "slug·ft²" is "slug ft^2" (udunits2
 * would otherwise read it with its own 6-digit slug); µ is the micro
 * prefix u; ° is degree. Returns -1 if out overflows or a byte is not
 * one of these. */
static int ascii_unit(const char *in, char *out, size_t len, char *bad)
{
  size_t o = 0;
  int in_sup = 0; /* inside a run of superscripts: one '^' for the run */
  for (const unsigned char *s = (const unsigned char *)in; *s;) {
    const char *rep = NULL;
    size_t adv = 1;
    int sup = 0;
    if (*s < 0x80) {
      if (o + 1 >= len) return -1;
      out[o++] = (char)*s++;
      in_sup = 0;
      continue;
    }
    if (s[0] == 0xC2 && (s[1] == 0xB7)) /* · middle dot */
      rep = " ", adv = 2;
    else if (s[0] == 0xC3 && s[1] == 0x97) /* × */
      rep = " ", adv = 2;
    else if (s[0] == 0xE2 && s[1] == 0x8B && s[2] == 0x85) /* ⋅ dot op */
      rep = " ", adv = 3;
    else if (s[0] == 0xC2 && s[1] == 0xB2) /* ² */
      rep = "2", adv = 2, sup = 1;
    else if (s[0] == 0xC2 && s[1] == 0xB3) /* ³ */
      rep = "3", adv = 2, sup = 1;
    else if (s[0] == 0xC2 && s[1] == 0xB9) /* ¹ */
      rep = "1", adv = 2, sup = 1;
    else if (s[0] == 0xE2 && s[1] == 0x81 &&
             (s[2] == 0xB0 || (s[2] >= 0xB4 && s[2] <= 0xB9))) { /* ⁰⁴-⁹ */
      static const char *const dig[] = {"0", "",  "",  "",  "4",
                                        "5", "6", "7", "8", "9"};
      rep = dig[s[2] - 0xB0], adv = 3, sup = 1;
    } else if (s[0] == 0xE2 && s[1] == 0x81 && s[2] == 0xBB) /* ⁻ */
      rep = "-", adv = 3, sup = 1;
    else if ((s[0] == 0xC2 && s[1] == 0xB5) || (s[0] == 0xCE && s[1] == 0xBC))
      rep = "u", adv = 2;                  /* µ micro sign, μ mu */
    else if (s[0] == 0xC2 && s[1] == 0xB0) /* ° */
      rep = "degree", adv = 2;
    if (!rep) {
      if (bad) *bad = (char)*s;
      return -1;
    }
    if (sup && !in_sup) {
      if (o + 1 >= len) return -1;
      out[o++] = '^';
    }
    in_sup = sup;
    for (; *rep; rep++) {
      if (o + 1 >= len) return -1;
      out[o++] = *rep;
    }
    s += adv;
  }
  out[o] = '\0';
  return 0;
}

/* SI prefixes that make sense in front of rad (mrad, urad). */
static int angle_name(const char *t, size_t n)
{
  static const char *const one[] = {"rad",
                                    "radian",
                                    "radians",
                                    "degree",
                                    "degrees",
                                    "deg",
                                    "degs",
                                    "arcdeg",
                                    "arcminute",
                                    "arcminutes",
                                    "arcmin",
                                    "arcsecond",
                                    "arcseconds",
                                    "arcsec",
                                    "angular_degree",
                                    "angular_minute",
                                    "angular_second",
                                    "revolution",
                                    "revolutions",
                                    "rev",
                                    "revs",
                                    "cycle",
                                    "cycles",
                                    "turn",
                                    "turns",
                                    "circle",
                                    "circles",
                                    "grade",
                                    "rpm",
                                    "rps",
                                    NULL};
  for (size_t i = 0; one[i]; i++)
    if (strlen(one[i]) == n && !strncmp(t, one[i], n)) return 1;
  if (n == 2 && !strncmp(t, "sr", 2)) return 2; /* steradian: rad^2 */
  if (n == 9 && !strncmp(t, "steradian", 9)) return 2;
  if (n == 4 && strchr("munp", t[0]) && !strncmp(t + 1, "rad", 3)) return 1;
  return 0;
}

typedef struct {
  int angle;    /* power of angle */
  int explicit; /* names an angle unit at all */
  int hz;       /* power of Hz (cycles per second for an angular rate) */
  int ratio;    /* %, percent, ppm: a fraction, not an angle */
} unit_shape;

/* Power of angle in a unit string, token by token: a name with an integer
 * power ("rad^2", "s-1", "m2"), '/' or "per" dividing the next token only
 * (udunits2's grammar is left-associative: "N m s/rad" = (N m s)/rad).
 * Tokens that are numbers or keywords are reported in *bad. */
static int unit_scan(const char *u, unit_shape *sh, char *bad, size_t blen)
{
  memset(sh, 0, sizeof *sh);
  int div = 0;
  for (const char *s = u; *s;) {
    if (*s == ' ' || *s == '*' || *s == '.' ||
        (*s == '-' && s > u && isalpha((unsigned char)s[-1]))) {
      s++;
      continue;
    }
    if (*s == '/') {
      div = 1, s++;
      continue;
    }
    const char *t = s;
    size_t n = 0;
    while (isalpha((unsigned char)t[n]) || t[n] == '_' || t[n] == '%')
      n++;
    const char *e = t + n;
    if (n == 0) { /* a number where a unit name belongs */
      size_t l = strcspn(t, " */");
      /* the 1 of "1/s" is a unit (one), followed by its quotient */
      if (l == 1 && t[0] == '1' && t[1] == '/') {
        s = t + 1;
        continue;
      }
      snprintf(bad, blen, "%.*s", (int)(l < 40 ? l : 40), t);
      return -1;
    }
    if ((n == 5 && !strncmp(t, "since", 5)) ||
        (n == 5 && !strncmp(t, "after", 5)) ||
        (n == 4 && !strncmp(t, "from", 4)) ||
        (n == 3 && !strncmp(t, "ref", 3))) {
      snprintf(bad, blen, "%.*s", (int)n, t);
      return -2;
    }
    if (n == 3 && !strncmp(t, "per", 3)) {
      div = 1, s = e;
      continue;
    }
    long pw = 1;
    if (*e == '^' || *e == '-' || *e == '+' || isdigit((unsigned char)*e)) {
      const char *x = *e == '^' ? e + 1 : e;
      char *end;
      pw = strtol(x, &end, 10);
      if (end == x) { /* "m^" or "ft-lb" kinds: leave it to udunits2 */
        pw = 1;
        end = (char *)e + (*e == '^');
      }
      e = end;
    }
    if (div) pw = -pw;
    div = 0;
    const int a = angle_name(t, n);
    if (a) {
      sh->angle += a * (int)pw;
      sh->explicit = 1;
    } else if ((n == 2 && !strncmp(t, "Hz", 2)) ||
               (n == 3 && strchr("kMG", t[0]) && !strncmp(t + 1, "Hz", 2))) {
      sh->hz += (int)pw;
    } else if ((n == 1 && t[0] == '%') ||
               (n == 7 && !strncmp(t, "percent", 7)) ||
               (n == 3 && !strncmp(t, "ppm", 3)) ||
               (n == 3 && !strncmp(t, "ppb", 3))) {
      sh->ratio = 1;
    }
    s = e;
  }
  return 0;
}

/* A deck's unit: plain characters, no numbers or keywords. */
static int check_user_unit(const char *unit, coning_err *err)
{
  char ex[96], bad[48];
  coning_err_excerpt(unit, ex, sizeof ex);
  for (const char *c = unit; *c; c++)
    if (!isalnum((unsigned char)*c) && !strchr(" ^-+/*._%", *c))
      return coning_errf(
          err, CONING_EINPUT,
          "unit \"%s\": unexpected '%c' (a unit is names with integer "
          "powers, e.g. \"N m s/rad\", \"kg m^2\", \"deg/s\"; offsets (@), "
          "dates and logarithms are not units here)",
          ex, *c);
  unit_shape a;
  int r = unit_scan(unit, &a, bad, sizeof bad);
  if (r == -1)
    return coning_errf(err, CONING_EINPUT,
                       "unit \"%s\": unexpected number \"%s\" in the unit (one "
                       "value, then its unit: \"20 N m s/rad\")",
                       ex, bad);
  if (r == -2)
    return coning_errf(err, CONING_EINPUT,
                       "unit \"%s\": \"%s\" makes a time stamp, not a unit "
                       "(give a duration, e.g. \"20 s\")",
                       ex, bad);
  return CONING_OK;
}

/* After a conversion udunits2 accepted: the angle it cannot see. */
static int check_user_angle(const char *unit, const char *si_unit,
                            coning_err *err)
{
  char ex[96], bad[48];
  coning_err_excerpt(unit, ex, sizeof ex);
  unit_shape a, b;
  unit_scan(unit, &a, bad, sizeof bad);
  unit_scan(si_unit, &b, bad, sizeof bad);
  int angle = a.angle;
  /* Hz for an angular rate is cycles per second (hz_cycle_factor) */
  if (b.angle != 0 && a.hz != 0 && !a.explicit) angle += a.hz;
  const int explicit = a.explicit || (b.angle != 0 && a.hz != 0);
  if ((explicit && angle != b.angle) || (a.ratio && b.angle != 0))
    return coning_errf(err, CONING_EINPUT,
                       "unit \"%s\" has the wrong dimension (expected %s: "
                       "angle to the power %d, got %d%s)",
                       ex,
                       strcmp(si_unit, "1") ? si_unit
                                            : "a dimensionless "
                                              "quantity",
                       b.angle, a.ratio ? 0 : angle,
                       a.ratio ? ", a ratio is not an angle" : "");
  return CONING_OK;
}

/* A decimal number at the start of s: [+-]digits[.digits][e[+-]digits].
 * Not strtod's whole syntax: "0x1p4" (16), "inf", "nan" are not deck
 * numbers. Returns its length, 0 if none. */
static size_t decimal_len(const char *s)
{
  size_t i = 0, d = 0;
  if (s[i] == '+' || s[i] == '-') i++;
  while (isdigit((unsigned char)s[i]))
    i++, d++;
  if (s[i] == '.') {
    i++;
    while (isdigit((unsigned char)s[i]))
      i++, d++;
  }
  if (d == 0) return 0;
  if (s[i] == 'e' || s[i] == 'E') {
    size_t j = i + 1;
    if (s[j] == '+' || s[j] == '-') j++;
    if (isdigit((unsigned char)s[j])) {
      while (isdigit((unsigned char)s[j]))
        j++;
      i = j;
    }
  }
  return i;
}

int coning_units_parse(const coning_units *u, const char *text,
                       const char *si_unit, double *value, coning_err *err)
{
  char ex[96];
  while (isspace((unsigned char)*text))
    text++;
  const size_t nl = decimal_len(text);
  const char *a = text + (*text == '+' || *text == '-');
  if (nl == 0 && (!strncasecmp(a, "inf", 3) || !strncasecmp(a, "nan", 3))) {
    coning_errf(err, CONING_EINPUT, "expected a finite number, got \"%s\"",
                coning_err_excerpt(text, ex, sizeof ex));
    coning_err_set_expected(err, "a finite number");
    return CONING_EINPUT;
  }
  if (nl == 0 || nl > 400) {
    coning_errf(err, CONING_EINPUT,
                "expected a number with an optional unit of %s, got \"%s\"",
                si_unit, coning_err_excerpt(text, ex, sizeof ex));
    coning_err_set_expected(err, "a number with an optional unit of %s",
                            si_unit);
    return CONING_EINPUT;
  }
  if (text[0] == '0' && (text[1] == 'x' || text[1] == 'X'))
    return coning_errf(err, CONING_EINPUT,
                       "expected a decimal number, got \"%s\" (hexadecimal "
                       "is not a deck number)",
                       coning_err_excerpt(text, ex, sizeof ex));
  char num[408];
  memcpy(num, text, nl);
  num[nl] = '\0';
  errno = 0;
  const double v = strtod(num, NULL);
  const char *end = text + nl;
  if (!isfinite(v))
    return coning_errf(err, CONING_EINPUT,
                       "expected a finite number, got \"%s\" (beyond "
                       "1.8e308)",
                       coning_err_excerpt(text, ex, sizeof ex));
  /* below DBL_MIN a double keeps fewer digits than were written, and
   * 1e-400 would read as 0 */
  if (errno == ERANGE && v != 0 ? fabs(v) < DBL_MIN : errno == ERANGE)
    return coning_errf(err, CONING_EINPUT,
                       "expected a number of magnitude at least 2.2e-308 (or "
                       "0), got \"%s\"",
                       coning_err_excerpt(text, ex, sizeof ex));
  while (isspace((unsigned char)*end))
    end++;
  char unit[4 * UNIT_MAX], raw[UNIT_MAX];
  size_t n = strlen(end);
  while (n > 0 && isspace((unsigned char)end[n - 1]))
    n--;
  if (n >= sizeof raw)
    return coning_errf(err, CONING_EINPUT, "unit string too long (\"%s\")",
                       coning_err_excerpt(end, ex, sizeof ex));
  memcpy(raw, end, n);
  raw[n] = '\0';
  if (n == 0) { /* plain number: SI */
    *value = v;
    return CONING_OK;
  }
  char badc = '?';
  if (ascii_unit(raw, unit, sizeof unit, &badc))
    return coning_errf(err, CONING_EINPUT,
                       "unit \"%s\": unexpected character (byte 0x%02x; "
                       "write units in ASCII, e.g. \"slug ft^2\")",
                       coning_err_excerpt(raw, ex, sizeof ex),
                       (unsigned char)badc);
  int rc = check_user_unit(unit, err);
  double x;
  if (!rc) rc = coning_units_convert(u, v, unit, si_unit, &x, err);
  if (!rc) rc = check_user_angle(unit, si_unit, err);
  if (!rc) *value = x;
  return rc;
}
