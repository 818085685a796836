/* coning/report.h -- DIR/report.html, a self-contained page per run
 * (issue 14): title, deck, parameters (as given and SI), derived values,
 * results with units and meanings, warnings, every plot of the run as
 * inline SVG, a sweep's cases, the files' columns and provenance. */
#ifndef CONING_REPORT_H
#define CONING_REPORT_H

#include "coning/analysis.h"
#include "coning/output.h"

#ifdef __cplusplus
extern "C" {
#endif

struct cJSON;
/* Write report.html into o from the run's summary (results, status) and
 * the files it has committed (plots, CSVs and their columns.json). Call
 * after the analysis, before the run is finished. cmdline may be NULL. */
int coning_report_write(coning_outdir *o, const coning_case *c,
                        const struct cJSON *summary, const char *cmdline,
                        double wall_s, coning_err *err);

#ifdef __cplusplus
}
#endif
#endif
