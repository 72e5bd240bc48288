/* fuzz_msh.c: libFuzzer harness for the Gmsh MSH 4.1 reader */
/* SPDX-License-Identifier: MIT */
#include <assert.h>
#include <math.h>

#include "fuzz_common.h"
#include "rs_geom.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *path = rs_fuzz_file(data, size, ".msh");
    if (!path) return 0;
    rs_diag *d = rs_diag_alloc();
    rs_mesh *m = NULL;
    int status = rs_mesh_read(path, &m, d);
    if (status == RS_OK) {
        assert(m && m->n_node > 0 && m->n_elem > 0);
        for (int i = 0; i < 3 * m->n_node; i++) assert(isfinite(m->xyz[i]));
        for (int e = 0; e < 2 * m->n_elem; e++) assert(m->elem[e] >= 0 && m->elem[e] < m->n_node);
    } else {
        assert(!m && d->n_errors > 0);
    }
    rs_mesh_free(m);
    rs_diag_free(d);
    return 0;
}
