/* spinner_table.h -- the spinner's parameter table (spinner_table.c). */
#ifndef CONING_SPINNER_TABLE_H
#define CONING_SPINNER_TABLE_H
#include "coning/model.h"
/* rows of the top-level table (checked where it is defined) */
#define CONING_SPINNER_NPARAMS 16
extern const coning_param coning_spinner_param_table[];
extern const size_t coning_spinner_nparams;
#endif
