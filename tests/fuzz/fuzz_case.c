/* fuzz_case.c: libFuzzer harness for the verify-case loader with validation */
/* SPDX-License-Identifier: MIT */
#include <assert.h>
#include <math.h>

#include "fuzz_common.h"
#include "rs_case.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *path = rs_fuzz_file(data, size, ".cfg");
    if (!path) return 0;
    rs_diag *d = rs_diag_alloc();
    rs_case c;
    int status = rs_case_load(path, &c, d);
    if (status == RS_OK) {
        /* an accepted case is physically consistent and finite */
        assert(c.spring.rate > 0 && isfinite(c.spring.rate) && c.spring.mass > 0 && isfinite(c.spring.mass));
        assert(c.spring.mean_d > c.spring.wire_d && c.spring.installed_length <= c.spring.free_length);
        assert(c.n_speeds >= 1 && c.n_offsets >= 1);
        for (int i = 0; i < c.n_speeds; i++) assert(isfinite(c.speeds[i]) && c.speeds[i] >= 0);
        rs_case_free(&c);
    } else {
        assert(status == RS_ERR_INPUT && d->n_errors > 0);
    }
    rs_diag_free(d);
    return 0;
}
