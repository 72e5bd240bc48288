/* clock.c: wall and CPU clocks for timings (progress lines, guards, bench) */
/* SPDX-License-Identifier: MIT */
#include <time.h>

#include "rs_util.h"

static double seconds_of(clockid_t id)
{
    struct timespec t;
    clock_gettime(id, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

double rs_wall_seconds(void) { return seconds_of(CLOCK_MONOTONIC); }

double rs_cpu_seconds(void) { return seconds_of(CLOCK_PROCESS_CPUTIME_ID); }
