/* coning/coning.h -- the whole public API. */
#ifndef CONING_CONING_H
#define CONING_CONING_H
#include "coning/analysis.h"
#include "coning/deck.h"
#include "coning/err.h"
#include "coning/integrate.h"
#include "coning/limits.h"
#include "coning/linalg.h"
#include "coning/model.h"
#include "coning/output.h"
#include "coning/plot.h"
#include "coning/rate.h"
#include "coning/units.h"
#endif
