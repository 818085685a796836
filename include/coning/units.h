/* coning/units.h -- quantities with units, through udunits2.
 *
 * A deck value is a plain number (already SI) or a string "<number> <unit>"
 * such as "1800 slug ft^2", "37.7 rad/s", "0.5 deg", "5 lbf". The unit is
 * converted with udunits2 to the SI unit the parameter table names; a unit of
 * the wrong dimension is rejected with the expected unit in the message.
 * Engineers' spellings that udunits2 lacks or misreads are mapped first
 * (deg, deg/s, rpm, ft-lb and ft-lbf as torque, in-oz as torque, ...).
 *
 * Thread safety: one coning_units may be shared by every thread: parsing and
 * conversion go through udunits2 under one process-wide lock (udunits2's
 * parser is not reentrant); coning_units_free needs exclusive access. */
#ifndef CONING_UNITS_H
#define CONING_UNITS_H

#include "coning/err.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct coning_units coning_units;

/* Load the udunits2 database (UDUNITS2_XML_PATH, else the installed one). */
coning_units *coning_units_alloc(coning_err *err);
void coning_units_free(coning_units *u);

/* Parse text ("12 min", "3.5", "-0.2 deg") into the SI unit si_unit
 * ("s", "rad", "kg m^2", "1" for dimensionless). The message on failure
 * carries no location; callers prefix file:line:col and key. */
int coning_units_parse(const coning_units *u, const char *text,
                       const char *si_unit, double *value, coning_err *err);

/* Convert value from unit `from` to unit `to` (both udunits strings, aliases
 * allowed). */
int coning_units_convert(const coning_units *u, double value, const char *from,
                         const char *to, double *out, coning_err *err);

/* Is `unit` a known unit string, convertible to si_unit? 1 yes, 0 no. */
int coning_units_compatible(const coning_units *u, const char *unit,
                            const char *si_unit);

#ifdef __cplusplus
}
#endif
#endif
