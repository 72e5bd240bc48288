/* bare.c: CHOLMOD alone on the free block of K, for `rotspring bench` to compare rs_solver against */
/* SPDX-License-Identifier: MIT */
#include <stdlib.h>
#include <sys/resource.h>

#include <cholmod.h>

#include "rs_solve.h"


long rs_solve_minor_faults(void)
{
    struct rusage ru;
    return getrusage(RUSAGE_SELF, &ru) == 0 ? ru.ru_minflt : 0;
}

int rs_solve_bare_cholmod(const rs_triplet *K, const int *fixed, int n_fixed, int nrhs, rs_bare_times *times,
                          rs_diag *d)
{
    int n = K->n, status = RS_OK;
    int *free_of = malloc((size_t)n * sizeof *free_of);
    if (!free_of) return RS_ERR_NOMEM;
    for (int i = 0; i < n; i++) free_of[i] = 0;
    for (int k = 0; k < n_fixed; k++) free_of[fixed[k]] = -1;
    int nf = 0;
    for (int i = 0; i < n; i++)
        if (free_of[i] == 0) free_of[i] = nf++;
    cholmod_common c;
    cholmod_start(&c);
    c.print = 0;
    c.error_handler = NULL;
    c.final_ll = 1; /* as rs_solver */
    cholmod_triplet *t = cholmod_allocate_triplet((size_t)nf, (size_t)nf, K->nnz ? K->nnz : 1, 1, CHOLMOD_REAL, &c);
    cholmod_sparse *a = NULL;
    cholmod_factor *l = NULL;
    cholmod_dense *b = NULL, *x = NULL;
    if (t) {
        int *ti = t->i, *tj = t->j;
        double *tx = t->x;
        size_t m = 0;
        for (size_t k = 0; k < K->nnz; k++) {
            int i = free_of[K->row[k]], j = free_of[K->col[k]];
            if (i < 0 || j < 0) continue;
            ti[m] = i < j ? i : j;
            tj[m] = i < j ? j : i;
            tx[m++] = K->val[k];
        }
        t->nnz = m;
        a = cholmod_triplet_to_sparse(t, m, &c);
    }
    if (a) l = cholmod_analyze(a, &c);
    if (l) b = cholmod_ones((size_t)nf, (size_t)nrhs, CHOLMOD_REAL, &c);
    if (!b) {
        rs_diag_error(d, NULL, 0, "bench", "bare CHOLMOD: out of memory for %d dofs", n);
        status = RS_ERR_NOMEM;
    }
    if (status == RS_OK) {
        long f0 = rs_solve_minor_faults();
        double t0 = rs_wall_seconds();
        int ok = cholmod_factorize(a, l, &c) && c.status == CHOLMOD_OK;
        double tf = rs_wall_seconds();
        times->factor_faults = rs_solve_minor_faults() - f0;
        /* one solve untimed: the timed one then runs on memory already
         * touched, as rotspring bench times rs_solver_solve */
        x = ok ? cholmod_solve(CHOLMOD_A, l, b, &c) : NULL;
        cholmod_free_dense(&x, &c);
        double t1 = rs_wall_seconds();
        x = ok ? cholmod_solve(CHOLMOD_A, l, b, &c) : NULL;
        double t2 = rs_wall_seconds();
        ok = ok && cholmod_factorize(a, l, &c) && c.status == CHOLMOD_OK; /* again, on touched memory */
        times->refactor = rs_wall_seconds() - t2;
        times->factor = tf - t0;
        times->solve = t2 - t1;
        if (!ok) cholmod_free_dense(&x, &c);
        if (!x) {
            rs_diag_error(d, NULL, 0, "bench", "bare CHOLMOD: factorisation or solve failed (status %d)", c.status);
            status = RS_ERR_NUMERIC;
        }
    }
    cholmod_free_dense(&x, &c);
    cholmod_free_dense(&b, &c);
    cholmod_free_factor(&l, &c);
    cholmod_free_sparse(&a, &c);
    cholmod_free_triplet(&t, &c);
    cholmod_finish(&c);
    free(free_of);
    return status;
}
