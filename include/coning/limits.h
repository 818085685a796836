/* coning/limits.h -- sizes checked before they are used (issue 16).
 *
 * A buffer sized as (size_t)(t_end / dt_out) overflows, divides by zero or
 * silently truncates a run when the quotient is beyond what a size_t or the
 * machine holds (t_end = 3e18 s exited 0 with a rate a hundred times too
 * small). These helpers do that arithmetic once, in double precision,
 * against a documented limit, and turn a request beyond it into an input
 * error naming the deck keys and their place. The checks that read a case
 * (coning_sample_count, coning_case_check_run,
 * coning_case_output_estimate) are in coning/analysis.h, above the core.
 *
 * Thread safety: reentrant (pure functions, no state). */
#ifndef CONING_LIMITS_H
#define CONING_LIMITS_H

#include <stddef.h>
#include "coning/err.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Most samples one series may hold: 1e8 (0.8 GB per double column, a
 * day of output for the fastest model); beyond it a run is a typo in
 * t_end or dt_out, not a request. */
#define CONING_SAMPLES_MAX 1e8

/* Every k-th of n samples so that at most cap are kept: ceil(n / cap), at
 * least 1 (never 0, never an overflowed size_t). ns is a sample count as a
 * double (it may be huge or not finite: then the result is SIZE_MAX/2). */
size_t coning_sample_stride(double ns, size_t cap);

/* ---- physical bounds ----------------------------------------------------
 * Principal moments (or the diagonal of an inertia matrix in any frame,
 * I11 + I22 - I33 = 2 int z^2 dm >= 0) of a rigid body obey the triangle
 * inequality. Returns -1 if a, b, c do (to 1e-12 of their sum, the
 * round-off of a frame rotation), else 0, 1 or 2: the one that exceeds the
 * sum of the other two. Not finite: 0. */
int coning_triangle_violation(double a, double b, double c);

/* Bessel's inequality for a truncated mode set with Phi^T M Phi = E: the
 * share sum_k x_k^2 / total of a rigid quantity the modes carry is at most
 * 1. Returns the share if it is above 1 + slack (slack: 1e-3, the rounding
 * of printed data to 4 digits), else 0. */
double coning_modal_share_excess(const double *x, size_t n, size_t stride,
                                 double total);

/* "1.5 GiB", "12 MiB", "800 bytes" */
const char *coning_format_bytes(double bytes, char *buf, size_t len);
/* "2G", "500M", "1.5e9", "none" (0: no limit) to bytes. -1 if malformed. */
int coning_parse_bytes(const char *s, unsigned long long *bytes);

#ifdef __cplusplus
}
#endif
#endif
