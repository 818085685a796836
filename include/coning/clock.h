/* coning/clock.h -- the wall clock, for the wall times runs report.
 *
 * Thread safety: reentrant (a monotonic clock read). */
#ifndef CONING_CLOCK_H
#define CONING_CLOCK_H

#ifdef __cplusplus
extern "C" {
#endif

/* Seconds on a monotonic clock (CLOCK_MONOTONIC): differences are elapsed
 * wall time, unaffected by changes of the time of day. */
double coning_clock(void);

#ifdef __cplusplus
}
#endif
#endif
