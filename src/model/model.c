/* model.c: storage of a discretised spring and the rotating speed x offset sweep */
/* SPDX-License-Identifier: MIT */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "rs_model.h"

const char *rs_model_kind_name(rs_model_kind kind)
{
    switch (kind) {
    case RS_MODEL_CHAIN: return "chain";
    case RS_MODEL_BAR: return "bar";
    case RS_MODEL_HELIX: return "helix";
    }
    return "?";
}

rs_model *rs_model_alloc(rs_model_kind kind, int n_node, int dof_per_node, int n_fixed, size_t cap)
{
    rs_model *m = calloc(1, sizeof *m);
    if (!m) return NULL;
    m->kind = kind;
    m->n_node = n_node;
    m->dof_per_node = dof_per_node;
    m->n_dof = n_node * dof_per_node;
    m->n_fixed = n_fixed;
    size_t n = (size_t)m->n_dof, nf = (size_t)n_fixed + 1;
    m->node_xyz = calloc((size_t)n_node * 3, sizeof(double));
    m->pos = calloc(n, sizeof(double));
    m->shift = calloc(n, sizeof(double));
    m->fixed = calloc(nf, sizeof(int));
    m->fixed_u = calloc(nf, sizeof(double));
    m->fixed_end = calloc(nf, sizeof(int));
    m->K = rs_triplet_alloc(m->n_dof, cap);
    m->G = rs_triplet_alloc(m->n_dof, cap / 12 + 16); /* G is much sparser than K; it grows if needed */
    if (!m->node_xyz || !m->pos || !m->shift || !m->fixed || !m->fixed_u || !m->fixed_end || !m->K ||
        !m->G) {
        rs_model_free(m);
        return NULL;
    }
    return m;
}

void rs_model_free(rs_model *m)
{
    if (!m) return;
    free(m->node_xyz);
    free(m->pos);
    free(m->shift);
    free(m->fixed);
    free(m->fixed_u);
    free(m->fixed_end);
    rs_triplet_free(m->K);
    rs_triplet_free(m->G);
    free(m);
}

void rs_model_set_precompression(rs_model *m, double l)
{
    for (int k = 0; k < m->n_fixed; k++) {
        int comp = m->dof_per_node == 1 ? 2 : m->fixed[k] % m->dof_per_node;
        if (m->fixed_end[k] == RS_END_STRIKING && comp == 2) m->fixed_u[k] = -l;
    }
    m->installed_length = m->free_length - l;
}

int rs_model_sweep(const rs_model *m, int n_speed, const double *omega, int n_offset,
                   const double *z_a, rs_model_point *out, rs_progress_fn progress, void *ctx,
                   rs_diag *d)
{
    rs_solver *s = rs_solver_alloc(m->K, m->G, m->fixed, m->n_fixed, d);
    if (!s) return RS_ERR_NOMEM;
    int status = rs_solver_analyze(s);
    size_t n = (size_t)m->n_dof, nrhs = (size_t)n_offset, nfix = (size_t)m->n_fixed;
    double *gx0 = malloc(n * nrhs * sizeof *gx0); /* G x0 per offset: the load without omega^2 */
    double *f = malloc(n * nrhs * sizeof *f);
    double *u = malloc(n * nrhs * sizeof *u);
    double *x0 = malloc(n * sizeof *x0);
    double *ge = malloc(3 * n * sizeof *ge);      /* G e_c: u . G e_c is the c-sum of G u */
    double *ufix = malloc((nfix + 1) * nrhs * sizeof *ufix);
    double *r = malloc((nfix + 1) * nrhs * sizeof *r);
    double (*cf0)[3] = calloc(nrhs, sizeof *cf0); /* per offset: c-sums of G x0 */
    if (!gx0 || !f || !u || !x0 || !ge || !ufix || !r || !cf0) status = RS_ERR_NOMEM;
    int dpn = m->dof_per_node;
    /* the loads are the same at every speed but for omega^2: form them once */
    for (size_t j = 0; status == RS_OK && j < nrhs; j++) {
        for (size_t i = 0; i < n; i++) x0[i] = m->pos[i] + z_a[j] * m->shift[i];
        rs_triplet_mult(m->G, x0, gx0 + j * n);
        for (size_t i = 0; i < n; i++) {
            int comp = dpn == 1 ? 2 : (int)(i % (size_t)dpn);
            if (comp < 3) cf0[j][comp] += gx0[j * n + i];
        }
        for (size_t k = 0; k < nfix; k++) ufix[j * nfix + k] = m->fixed_u[k];
    }
    for (int c = 0; status == RS_OK && c < 3; c++) {
        for (size_t i = 0; i < n; i++) x0[i] = (dpn == 1 ? c == 2 : (int)(i % (size_t)dpn) == c) ? 1.0 : 0.0;
        rs_triplet_mult(m->G, x0, ge + (size_t)c * n);
    }
    for (int is = 0; status == RS_OK && is < n_speed; is++) {
        double w = omega[is], w2 = w * w;
        rs_model_point *row = out + (size_t)is * nrhs;
        for (size_t j = 0; j < nrhs; j++) {
            memset(&row[j], 0, sizeof row[j]);
            row[j].omega = w;
            row[j].z_a = z_a[j];
            row[j].failed_dof = -1;
        }
        int fs = rs_solver_factorize(s, w);
        if (fs == RS_CRITICAL) {
            for (size_t j = 0; j < nrhs; j++) {
                row[j].status = RS_CRITICAL;
                row[j].failed_dof = rs_solver_failed_dof(s);
            }
            if (progress) progress(ctx, is + 1, n_speed);
            continue;
        }
        if (fs != RS_OK) {
            status = fs;
            break;
        }
        for (size_t k = 0; k < n * nrhs; k++) f[k] = w2 * gx0[k];
        status = rs_solver_solve(s, n_offset, f, ufix, u, r);
        for (size_t j = 0; status == RS_OK && j < nrhs; j++) {
            rs_model_point *pt = &row[j];
            pt->status = RS_OK;
            rs_model_seat_loads(m, r + j * nfix, z_a[j], pt);
            /* centrifugal load on the deformed spring, summed per axis: omega^2 e_c' G (x0 + u) */
            for (int c = 0; c < 3; c++) {
                double gu = 0.0;
                for (size_t i = 0; i < n; i++) gu += ge[(size_t)c * n + i] * u[j * n + i];
                pt->centrifugal[c] = w2 * (cf0[j][c] + gu);
            }
        }
        if (progress) progress(ctx, is + 1, n_speed);
    }
    free(gx0);
    free(f);
    free(u);
    free(x0);
    free(ge);
    free(ufix);
    free(r);
    free(cf0);
    rs_solver_free(s);
    return status;
}
