/* solver.c: CHOLMOD factorisation of K - omega^2 G on the free dofs, reactions at the fixed ones */
/* SPDX-License-Identifier: MIT */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <cholmod.h>

#include "rs_solve.h"

#include "solve_impl.h"

/* Triplets -> CHOLMOD symmetric (upper) sparse matrix, optionally only the
 * entries whose row and column are both free, renumbered. */
static cholmod_sparse *to_sparse(const rs_triplet *t, const int *free_of, int n, cholmod_common *c)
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
            if (i > j) { /* renumbering may flip the triangle */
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

/* Values of s scattered onto the (sorted, superset) pattern of a. */
static int scatter_values(const cholmod_sparse *s, const cholmod_sparse *a, double *out)
{
    const int *sp = s->p, *si = s->i, *ap = a->p, *ai = a->i;
    const double *sx = s->x;
    size_t nnz = (size_t)ap[a->ncol];
    memset(out, 0, nnz * sizeof *out);
    for (size_t j = 0; j < a->ncol; j++) {
        int q = ap[j];
        for (int p = sp[j]; p < sp[j + 1]; p++) {
            while (q < ap[j + 1] && ai[q] < si[p]) q++;
            if (q >= ap[j + 1] || ai[q] != si[p]) return RS_ERR_NUMERIC;
            out[q] += sx[p];
        }
    }
    return RS_OK;
}

rs_solver *rs_solver_alloc(const rs_triplet *K, const rs_triplet *G, const int *fixed, int n_fixed,
                           rs_diag *d)
{
    rs_solver *s = calloc(1, sizeof *s);
    if (!s) {
        rs_diag_error(d, NULL, 0, NULL, "out of memory allocating the solver");
        return NULL;
    }
    s->diag = d;
    s->n = K->n;
    s->n_fixed = n_fixed;
    s->failed_dof = -1;
    s->fixed = malloc(((size_t)n_fixed + 1) * sizeof *s->fixed);
    s->free_of = malloc((size_t)s->n * sizeof *s->free_of);
    s->global_of = malloc((size_t)s->n * sizeof *s->global_of);
    if (!s->fixed || !s->free_of || !s->global_of) goto nomem;
    for (int i = 0; i < s->n; i++) s->free_of[i] = 0;
    for (int k = 0; k < n_fixed; k++) {
        s->fixed[k] = fixed[k];
        s->free_of[fixed[k]] = -1;
    }
    for (int i = 0; i < s->n; i++)
        if (s->free_of[i] == 0) {
            s->global_of[s->n_free] = i;
            s->free_of[i] = s->n_free++;
        }
    if (s->n_free == 0) {
        rs_diag_error(d, NULL, 0, NULL, "every degree of freedom is constrained: nothing to solve");
        rs_solver_free(s);
        return NULL;
    }
    cholmod_start(&s->c);
    s->started = 1;
    s->c.print = 0;          /* statuses are translated, not printed */
    s->c.error_handler = NULL;
    s->c.final_ll = 1;       /* LL': loss of positive definiteness is detected */
    s->c.supernodal = CHOLMOD_AUTO;

    s->k_full = to_sparse(K, NULL, s->n, &s->c);
    s->g_full = to_sparse(G, NULL, s->n, &s->c);
    cholmod_sparse *kff = to_sparse(K, s->free_of, s->n_free, &s->c);
    cholmod_sparse *gff = to_sparse(G, s->free_of, s->n_free, &s->c);
    if (kff && gff) {
        double one[2] = {1, 0};
        s->a = cholmod_add(kff, gff, one, one, 1, 1, &s->c);
    }
    if (s->a) {
        size_t nnz = (size_t)((int *)s->a->p)[s->a->ncol];
        s->kx = malloc(nnz * sizeof *s->kx);
        s->gx = malloc(nnz * sizeof *s->gx);
        if (s->kx && s->gx &&
            (scatter_values(kff, s->a, s->kx) != RS_OK || scatter_values(gff, s->a, s->gx) != RS_OK)) {
            cholmod_free_sparse(&kff, &s->c);
            cholmod_free_sparse(&gff, &s->c);
            rs_diag_error(d, NULL, 0, NULL, "internal error: sparse pattern mismatch");
            rs_solver_free(s);
            return NULL;
        }
    }
    cholmod_free_sparse(&kff, &s->c);
    cholmod_free_sparse(&gff, &s->c);
    if (!s->k_full || !s->g_full || !s->a || !s->kx || !s->gx) goto nomem;
    return s;
nomem:
    rs_diag_error(d, NULL, 0, NULL, "out of memory assembling the sparse system (%d dofs)", K->n);
    rs_solver_free(s);
    return NULL;
}

int rs_solver_analyze(rs_solver *s)
{
    cholmod_free_factor(&s->l, &s->c);
    memcpy(s->a->x, s->kx, (size_t)((int *)s->a->p)[s->a->ncol] * sizeof(double));
    s->l = cholmod_analyze(s->a, &s->c);
    if (!s->l) {
        rs_diag_error(s->diag, NULL, 0, NULL, "CHOLMOD symbolic analysis failed (status %d)", s->c.status);
        return s->c.status == CHOLMOD_OUT_OF_MEMORY ? RS_ERR_NOMEM : RS_ERR_NUMERIC;
    }
    return RS_OK;
}

int rs_solver_factorize(rs_solver *s, double omega)
{
    if (!s->l && rs_solver_analyze(s) != RS_OK) return RS_ERR_NUMERIC;
    size_t nnz = (size_t)((int *)s->a->p)[s->a->ncol];
    double *ax = s->a->x, w2 = omega * omega;
    for (size_t p = 0; p < nnz; p++) ax[p] = s->kx[p] - w2 * s->gx[p];
    s->factorised = 0;
    s->failed_dof = -1;
    s->omega = omega;
    int ok = cholmod_factorize(s->a, s->l, &s->c);
    if (s->c.status == CHOLMOD_NOT_POSDEF || (ok && s->l->minor < s->l->n)) {
        size_t minor = s->l->minor < s->l->n ? s->l->minor : 0;
        const int *perm = s->l->Perm;
        int free_index = perm ? perm[minor] : (int)minor;
        s->failed_dof = s->global_of[free_index];
        return RS_CRITICAL;
    }
    if (!ok || s->c.status < CHOLMOD_OK) {
        rs_diag_error(s->diag, NULL, 0, NULL, "CHOLMOD factorisation failed (status %d)", s->c.status);
        return s->c.status == CHOLMOD_OUT_OF_MEMORY ? RS_ERR_NOMEM : RS_ERR_NUMERIC;
    }
    s->factorised = 1;
    return RS_OK;
}

/* y = (K - omega^2 G) x over all dofs, for nrhs columns. */
static int apply_full(rs_solver *s, int nrhs, const double *x, double *y)
{
    cholmod_dense *X = cholmod_allocate_dense((size_t)s->n, (size_t)nrhs, (size_t)s->n, CHOLMOD_REAL, &s->c);
    cholmod_dense *Y = cholmod_allocate_dense((size_t)s->n, (size_t)nrhs, (size_t)s->n, CHOLMOD_REAL, &s->c);
    if (!X || !Y) {
        cholmod_free_dense(&X, &s->c);
        cholmod_free_dense(&Y, &s->c);
        return RS_ERR_NOMEM;
    }
    memcpy(X->x, x, (size_t)s->n * (size_t)nrhs * sizeof(double));
    double one[2] = {1, 0}, zero[2] = {0, 0}, minus_w2[2] = {-s->omega * s->omega, 0};
    cholmod_sdmult(s->k_full, 0, one, zero, X, Y, &s->c);
    cholmod_sdmult(s->g_full, 0, minus_w2, one, X, Y, &s->c);
    memcpy(y, Y->x, (size_t)s->n * (size_t)nrhs * sizeof(double));
    cholmod_free_dense(&X, &s->c);
    cholmod_free_dense(&Y, &s->c);
    return RS_OK;
}

int rs_solver_solve(rs_solver *s, int nrhs, const double *f, const double *u_fixed, double *u, double *r)
{
    if (!s->factorised) return RS_ERR_NUMERIC;
    size_t n = (size_t)s->n, nf = (size_t)s->n_free;
    double *y = malloc(n * (size_t)nrhs * sizeof *y);
    cholmod_dense *B = cholmod_allocate_dense(nf, (size_t)nrhs, nf, CHOLMOD_REAL, &s->c);
    if (!y || !B) {
        free(y);
        cholmod_free_dense(&B, &s->c);
        return RS_ERR_NOMEM;
    }
    /* u = prescribed values on fixed dofs, zero elsewhere; b = f_f - A_fc u_c */
    memset(u, 0, n * (size_t)nrhs * sizeof *u);
    for (int col = 0; col < nrhs; col++)
        for (int k = 0; k < s->n_fixed; k++) u[col * n + (size_t)s->fixed[k]] = u_fixed[col * s->n_fixed + k];
    int status = apply_full(s, nrhs, u, y);
    double *bx = B->x;
    for (int col = 0; status == RS_OK && col < nrhs; col++)
        for (size_t i = 0; i < nf; i++) {
            size_t g = (size_t)s->global_of[i];
            bx[col * nf + i] = f[col * n + g] - y[col * n + g];
        }
    cholmod_dense *X = status == RS_OK ? cholmod_solve(CHOLMOD_A, s->l, B, &s->c) : NULL;
    if (!X && status == RS_OK) status = RS_ERR_NUMERIC;
    if (X) {
        const double *xx = X->x;
        for (int col = 0; col < nrhs; col++)
            for (size_t i = 0; i < nf; i++) {
                double v = xx[col * nf + i];
                if (!isfinite(v)) status = RS_ERR_NUMERIC;
                u[col * n + (size_t)s->global_of[i]] = v;
            }
    }
    if (status == RS_OK && r) {
        status = apply_full(s, nrhs, u, y);
        for (int col = 0; status == RS_OK && col < nrhs; col++)
            for (int k = 0; k < s->n_fixed; k++) {
                size_t g = (size_t)s->fixed[k];
                r[col * s->n_fixed + k] = y[col * n + g] - f[col * n + g];
            }
    }
    if (status == RS_ERR_NUMERIC)
        rs_diag_error(s->diag, NULL, 0, NULL, "sparse solve failed or gave a non-finite result");
    cholmod_free_dense(&X, &s->c);
    cholmod_free_dense(&B, &s->c);
    free(y);
    return status;
}

int rs_solver_failed_dof(const rs_solver *s) { return s->failed_dof; }

void rs_solver_stats(const rs_solver *s, int *n, int *n_free, size_t *nnz_a, size_t *nnz_l)
{
    if (n) *n = s->n;
    if (n_free) *n_free = s->n_free;
    if (nnz_a) *nnz_a = s->a ? (size_t)((int *)s->a->p)[s->a->ncol] : 0;
    if (nnz_l) *nnz_l = s->l ? (size_t)s->c.lnz : 0;
}

size_t rs_solver_peak_memory(const rs_solver *s) { return s->c.memory_usage; }

void rs_solver_free(rs_solver *s)
{
    if (!s) return;
    if (s->started) {
        cholmod_free_factor(&s->l, &s->c);
        cholmod_free_sparse(&s->a, &s->c);
        cholmod_free_sparse(&s->k_full, &s->c);
        cholmod_free_sparse(&s->g_full, &s->c);
        cholmod_finish(&s->c);
    }
    free(s->kx);
    free(s->gx);
    free(s->fixed);
    free(s->free_of);
    free(s->global_of);
    free(s);
}
