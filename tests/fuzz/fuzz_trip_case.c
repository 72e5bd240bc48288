/* fuzz_trip_case.c: libFuzzer harness for the trip-case loader with validation */
/* SPDX-License-Identifier: MIT */
#include <assert.h>
#include <math.h>

#include "fuzz_common.h"
#include "rs_trip_case.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *path = rs_fuzz_file(data, size, ".cfg");
    if (!path) return 0;
    rs_diag *d = rs_diag_alloc();
    rs_trip_case tc;
    int status = rs_trip_case_load(path, NULL, 0, &tc, d);
    if (status == RS_OK) {
        assert(tc.params.m_h1 > 0 && tc.params.m_h2 > 0 && tc.params.x_max > 0 && tc.params.stroke > 0);
        assert(tc.n_accel >= 1 && isfinite(tc.params.beta));
        rs_trip_case_free(&tc);
    } else {
        assert(status == RS_ERR_INPUT && d->n_errors > 0);
    }
    rs_diag_free(d);
    return 0;
}
