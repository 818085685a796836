/* coning/coning.h -- the whole public API.
 *
 * Thread safety: each header states its own; in short, no global mutable
 * state except what is named there (udunits2's parser lock, the plugin table
 * of core/plugin.h, PLplot's process-wide stream). */
#ifndef CONING_CONING_H
#define CONING_CONING_H
#include "coning/aero.h"
#include "coning/analysis.h"
#include "coning/atmosphere.h"
#include "coning/ballistics.h"
#include "coning/clock.h"
#include "coning/deck.h"
#include "coning/design.h"
#include "coning/err.h"
#include "coning/history.h"
#include "coning/integrate.h"
#include "coning/limits.h"
#include "coning/linalg.h"
#include "coning/model.h"
#include "coning/output.h"
#include "coning/plot.h"
#include "coning/rate.h"
#include "coning/report.h"
#include "coning/run.h"
#include "coning/solve.h"
#include "coning/stats.h"
#include "coning/sweep.h"
#include "coning/sweep_map.h"
#include "coning/table.h"
#include "coning/timeseries.h"
#include "coning/units.h"
#endif
