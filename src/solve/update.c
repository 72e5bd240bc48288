/* update.c: new stiffness values on an analysed solver (Newton tangents), keeping the symbolic factor */
/* SPDX-License-Identifier: MIT */
#include <stdlib.h>
#include <string.h>

#include "solve_impl.h"

int rs_solver_set_stiffness(rs_solver *s, const rs_triplet *K)
{
    if (K->n != s->n) {
        rs_diag_error(s->diag, NULL, 0, NULL, "internal error: new stiffness has %d dofs, the solver %d", K->n,
                      s->n);
        return RS_ERR_NUMERIC;
    }
    cholmod_sparse *kff = rs_solve_to_sparse(K, s->free_of, s->n_free, &s->c);
    size_t nnz = (size_t)((int *)s->a->p)[s->a->ncol];
    double *kx = malloc((nnz ? nnz : 1) * sizeof *kx); /* s->kx stays valid on failure */
    int status = RS_OK;
    if (!kff || !kx)
        status = RS_ERR_NOMEM;
    else if (rs_solve_scatter(kff, s->a, kx) != RS_OK) {
        rs_diag_error(s->diag, NULL, 0, NULL,
                      "internal error: the new stiffness has entries outside the analysed pattern");
        status = RS_ERR_NUMERIC;
    }
    cholmod_free_sparse(&kff, &s->c);
    cholmod_sparse *kc = status == RS_OK ? rs_solve_fixed_rows(s, K) : NULL;
    if (status == RS_OK && !kc) status = RS_ERR_NOMEM;
    if (status == RS_OK) {
        memcpy(s->kx, kx, nnz * sizeof *kx);
        cholmod_free_sparse(&s->k_c, &s->c);
        s->k_c = kc;
    } else {
        if (status == RS_ERR_NOMEM) rs_diag_error(s->diag, NULL, 0, NULL, "out of memory updating the stiffness");
    }
    free(kx);
    s->factorised = 0; /* the old factor no longer matches the matrix */
    return status;
}
