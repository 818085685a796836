/* src/core/numfmt.h -- "%.Pg" for doubles without printf (private).
 *
 * The CSV writer's number formatting: the same characters as glibc's
 * printf("%.*g", prec, v) for 1 <= prec <= 15, at a tenth of the cost. The
 * digits come from one scaling in extended precision and an integer
 * conversion; a value whose scaled fraction lies too close to a rounding
 * tie to decide there is handed to snprintf, so the output is always
 * printf's (tests/numfmt_test.c compares millions of values). */
#ifndef CONING_NUMFMT_H
#define CONING_NUMFMT_H

#include <stddef.h>

/* Longest output: sign, 15 digits, point, "e-308", NUL. */
enum { CONING_FMT_G_MAX = 32 };

/* Write v as "%.<prec>g" into buf (at least CONING_FMT_G_MAX bytes);
 * returns the length. prec outside 1..15 goes to snprintf. */
size_t coning_fmt_g(char *buf, double v, int prec);

#endif
