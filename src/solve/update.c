/* update.c: new stiffness values on an analysed solver (Newton tangents), keeping the symbolic factor */
/* SPDX-License-Identifier: MIT */
#include <stdlib.h>
#include <string.h>

#include "solve_impl.h"

/* Triplets -> CHOLMOD symmetric (upper) sparse matrix, optionally only the
 * entries whose row and column are both free, renumbered (as to_sparse in
 * solver.c). */
static cholmod_sparse *triplets_to_sparse(const rs_triplet *t, const int *free_of, int n, cholmod_common *c)
{
    cholmod_triplet *tr = cholmod_allocate_triplet((size_t)n, (size_t)n, t->nnz > 0 ? t->nnz : 1, 1,
                                                   CHOLMOD_REAL, c);
    if (!tr) return NULL;
    int *ti = tr->i, *tj = tr->j;
    double *tx = tr->x;
    size_t m = 0;
    for (size_t k = 0; k < t->nnz; k++) {
        int i = t->row[k], j = t->col[k];
        if (free_of) {
            i = free_of[i];
            j = free_of[j];
            if (i < 0 || j < 0) continue;
            if (i > j) {
                int s = i;
                i = j;
                j = s;
            }
        }
        ti[m] = i;
        tj[m] = j;
        tx[m] = t->val[k];
        m++;
    }
    tr->nnz = m;
    cholmod_sparse *s = cholmod_triplet_to_sparse(tr, m, c);
    cholmod_free_triplet(&tr, c);
    return s;
}

/* Scatter the values of s onto the sorted pattern of a (which must contain
 * s's pattern).  -1 when s has an entry outside it. */
static int scatter(const cholmod_sparse *s, const cholmod_sparse *a, double *out)
{
    const int *sp = s->p, *si = s->i, *ap = a->p, *ai = a->i;
    const double *sx = s->x;
    memset(out, 0, (size_t)ap[a->ncol] * sizeof *out);
    for (size_t j = 0; j < a->ncol; j++) {
        int q = ap[j];
        for (int p = sp[j]; p < sp[j + 1]; p++) {
            while (q < ap[j + 1] && ai[q] < si[p]) q++;
            if (q >= ap[j + 1] || ai[q] != si[p]) return -1;
            out[q] += sx[p];
        }
    }
    return 0;
}

int rs_solver_set_stiffness(rs_solver *s, const rs_triplet *K)
{
    if (K->n != s->n) {
        rs_diag_error(s->diag, NULL, 0, NULL, "internal error: new stiffness has %d dofs, the solver %d", K->n,
                      s->n);
        return RS_ERR_NUMERIC;
    }
    cholmod_sparse *full = triplets_to_sparse(K, NULL, s->n, &s->c);
    cholmod_sparse *kff = triplets_to_sparse(K, s->free_of, s->n_free, &s->c);
    size_t nnz = (size_t)((int *)s->a->p)[s->a->ncol];
    double *kx = malloc((nnz ? nnz : 1) * sizeof *kx); /* s->kx stays valid on failure */
    int status = RS_OK;
    if (!full || !kff || !kx)
        status = RS_ERR_NOMEM;
    else if (scatter(kff, s->a, kx) != 0) {
        rs_diag_error(s->diag, NULL, 0, NULL,
                      "internal error: the new stiffness has entries outside the analysed pattern");
        status = RS_ERR_NUMERIC;
    }
    cholmod_free_sparse(&kff, &s->c);
    cholmod_sparse *kc = status == RS_OK ? rs_solve_fixed_rows(s, K) : NULL;
    if (status == RS_OK && !kc) status = RS_ERR_NOMEM;
    if (status == RS_OK) {
        memcpy(s->kx, kx, nnz * sizeof *kx);
        cholmod_free_sparse(&s->k_full, &s->c);
        s->k_full = full;
        cholmod_free_sparse(&s->k_c, &s->c);
        s->k_c = kc;
    } else {
        cholmod_free_sparse(&full, &s->c);
        if (status == RS_ERR_NOMEM) rs_diag_error(s->diag, NULL, 0, NULL, "out of memory updating the stiffness");
    }
    free(kx);
    s->factorised = 0; /* the old factor no longer matches the matrix */
    return status;
}
