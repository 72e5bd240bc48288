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
    m->G = rs_triplet_alloc(m->n_dof, cap);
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

/* Seat loads and axial compressive forces from the reactions of one load
 * case.  r is what the supports apply to the spring; the spring applies -r to
 * the seats.  Moments are taken about each seat's centre (0, 0, z_seat). */
static void collect_end_loads(const rs_model *m, const double *r, double z_a, rs_model_point *pt)
{
    memset(&pt->adjusting, 0, sizeof pt->adjusting);
    memset(&pt->striking, 0, sizeof pt->striking);
    int dpn = m->dof_per_node;
    double seat_z[2] = {z_a, z_a + m->installed_length};
    for (int k = 0; k < m->n_fixed; k++) {
        int dof = m->fixed[k];
        int node = dof / dpn;
        int comp = dpn == 1 ? 2 : dof % dpn; /* 1D models carry u_z only */
        rs_end_load *e = m->fixed_end[k] == RS_END_ADJUSTING ? &pt->adjusting : &pt->striking;
        double load = -r[k];
        if (comp < 3) {
            e->force[comp] += load;
            /* arm from the seat centre to the node, in the installed state */
            double arm[3] = {m->node_xyz[3 * node], m->node_xyz[3 * node + 1], 0.0};
            arm[2] = (m->fixed_end[k] == RS_END_ADJUSTING ? m->node_xyz[3 * node + 2]
                                                           : m->node_xyz[3 * node + 2] - m->free_length +
                                                                 m->installed_length) +
                     z_a - seat_z[m->fixed_end[k]];
            double fv[3] = {0, 0, 0};
            fv[comp] = load;
            e->moment[0] += arm[1] * fv[2] - arm[2] * fv[1];
            e->moment[1] += arm[2] * fv[0] - arm[0] * fv[2];
            e->moment[2] += arm[0] * fv[1] - arm[1] * fv[0];
        } else {
            e->moment[comp - 3] += load;
        }
    }
    pt->c_adjusting = -pt->adjusting.force[2]; /* spring pushes the lower seat toward -z */
    pt->c_striking = pt->striking.force[2];
}

int rs_model_sweep(const rs_model *m, int n_speed, const double *omega, int n_offset,
                   const double *z_a, rs_model_point *out, rs_progress_fn progress, void *ctx,
                   rs_diag *d)
{
    rs_solver *s = rs_solver_alloc(m->K, m->G, m->fixed, m->n_fixed, d);
    if (!s) return RS_ERR_NOMEM;
    int status = rs_solver_analyze(s);
    size_t n = (size_t)m->n_dof, nrhs = (size_t)n_offset;
    double *x0 = malloc(n * nrhs * sizeof *x0);
    double *f = malloc(n * nrhs * sizeof *f);
    double *u = malloc(n * nrhs * sizeof *u);
    double *gx = malloc(n * sizeof *gx);
    double *ufix = malloc(((size_t)m->n_fixed + 1) * nrhs * sizeof *ufix);
    double *r = malloc(((size_t)m->n_fixed + 1) * nrhs * sizeof *r);
    if (!x0 || !f || !u || !gx || !ufix || !r) status = RS_ERR_NOMEM;
    for (size_t j = 0; status == RS_OK && j < nrhs; j++) {
        for (size_t i = 0; i < n; i++) x0[j * n + i] = m->pos[i] + z_a[j] * m->shift[i];
        for (int k = 0; k < m->n_fixed; k++) ufix[j * (size_t)m->n_fixed + (size_t)k] = m->fixed_u[k];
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
        for (size_t j = 0; j < nrhs; j++) {
            rs_triplet_mult(m->G, x0 + j * n, gx);
            for (size_t i = 0; i < n; i++) f[j * n + i] = w2 * gx[i];
        }
        status = rs_solver_solve(s, n_offset, f, ufix, u, r);
        for (size_t j = 0; status == RS_OK && j < nrhs; j++) {
            rs_model_point *pt = &row[j];
            pt->status = RS_OK;
            collect_end_loads(m, r + j * (size_t)m->n_fixed, z_a[j], pt);
            /* centrifugal load on the deformed spring: omega^2 G (x0 + u) */
            for (size_t i = 0; i < n; i++) x0[j * n + i] += u[j * n + i];
            rs_triplet_mult(m->G, x0 + j * n, gx);
            for (size_t i = 0; i < n; i++) {
                x0[j * n + i] -= u[j * n + i];
                int comp = m->dof_per_node == 1 ? 2 : (int)(i % (size_t)m->dof_per_node);
                if (comp < 3) pt->centrifugal[comp] += w2 * gx[i];
            }
        }
        if (progress) progress(ctx, is + 1, n_speed);
    }
    free(x0);
    free(f);
    free(u);
    free(gx);
    free(ufix);
    free(r);
    rs_solver_free(s);
    return status;
}
