/* src/core/clock.c -- the monotonic wall clock. */
#include <time.h>
#include "coning/clock.h"

double coning_clock(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}
