/* coning/rate.h -- coning growth/decay rate from a time history.
 *
 * The cone angle is averaged over whole nutation cycles, each cycle bounded
 * by upward zero crossings of a phase signal that turns at the nutation
 * frequency (a transverse angular-momentum component); the local
 * exponential rate is the least-squares slope of ln(mean cone) against time
 * over a window of cycles. Growth > 0, decay < 0; time constant = 1/|rate|.
 * Streaming: feed samples as they come; no allocation after alloc except
 * amortised growth of the cycle list.
 *
 * Thread safety: one estimator per thread; distinct ones are independent. */
#ifndef CONING_RATE_H
#define CONING_RATE_H

#include <stddef.h>
#include "coning/err.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct coning_rate coning_rate;

coning_rate *coning_rate_alloc(void);
void coning_rate_free(coning_rate *r);
void coning_rate_reset(coning_rate *r);
/* One sample: time, cone angle (> 0), phase signal. */
int coning_rate_add(coning_rate *r, double t, double cone, double phase);

/* Whole cycles seen so far, and cycle k's mid time, mean cone angle and
 * period. */
size_t coning_rate_ncycles(const coning_rate *r);
void coning_rate_cycle(const coning_rate *r, size_t k, double *t_mid,
                       double *cone_mean, double *period);
/* Least-squares rate (1/s) over cycles [k0, k1); returns 0 on success,
 * CONING_EINPUT if fewer than 2 cycles. */
int coning_rate_fit(const coning_rate *r, size_t k0, size_t k1, double *rate,
                    double *cone_mid);
/* Mean nutation period over all cycles (s), NAN if none. */
double coning_rate_period(const coning_rate *r);

#ifdef __cplusplus
}
#endif
#endif
