/* ccx.c: CalculiX 2.x decks of the helix beam model, and seat forces from ccx's .dat (docs/helix.md 8) */
/* SPDX-License-Identifier: MIT */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rs_export.h"

/* numbers as %.12e: ccx reads at most 20 characters per field */

void rs_export_ccx_job(const rs_spring *s, int offset_index, char *job, size_t size)
{
    snprintf(job, size, "%s_za%d", s->name[0] ? s->name : "spring", offset_index);
}

/* ccx node numbers: mesh node i is i + 1; the mid-side node of element e is
 * n_node + e + 1.  Point seats (zero-length elements of an open end) get no
 * ccx element: their node is held through the seat node sets. */
static int is_point_seat(const rs_mesh *m, int e) { return m->elem[2 * e] == m->elem[2 * e + 1]; }

static void write_nset(FILE *f, const char *name, const rs_mesh *m, int end)
{
    fprintf(f, "*NSET, NSET=%s\n", name);
    int k = 0;
    for (int i = 0; i < m->n_node; i++)
        if (m->node_end[i] == end) fprintf(f, "%d,%s", i + 1, ++k % 12 ? "" : "\n");
    for (int e = 0; e < m->n_elem; e++) /* a seated element's mid-side node is seated too */
        if (m->elem_group[e] == end && !is_point_seat(m, e)) fprintf(f, "%d,%s", m->n_node + e + 1, ++k % 12 ? "" : "\n");
    if (k % 12) fputc('\n', f);
}

int rs_export_ccx_deck(const char *dir, const char *job, const rs_mesh *m, const rs_spring *s, double z_a,
                       int n_speed, const double *omega, rs_diag *d)
{
    for (int e = 0; e < m->n_elem; e++)
        if (is_point_seat(m, e)) {
            rs_diag_error(d, m->source[0] ? m->source : NULL, 0, s->name,
                          "ends \"open\" seats each wire tip on one node with its rotations held; ccx cannot "
                          "hold a beam node's rotations without corrupting its reaction forces "
                          "(docs/helix.md 8), so open ends are not exported");
            return RS_ERR_INPUT;
        }
    char path[4200];
    snprintf(path, sizeof path, "%s/%s.inp", dir, job);
    rs_outfile o;
    if (rs_outfile_open(&o, path, d) != RS_OK) return RS_ERR_IO;
    FILE *f = o.f;
    double l = rs_spring_precompression(s);
    double d_ccx = s->wire_d * pow(RS_CCX_J_RATIO, -0.25);
    double rho_ccx = s->density * s->wire_d * s->wire_d / (RS_CCX_A_RATIO * d_ccx * d_ccx); /* rho' A' = rho A */
    fprintf(f, "** rotspring export ccx: spring \"%s\", ends %s, z_a = %.12e m (docs/helix.md 8)\n"
               "** shaft axis = x through the origin; spring axis z; seats at z_a and z_a + L\n"
               "** step 1: precompression %.12e m; steps 2..%d: the speeds (rad/s)",
            s->name, rs_spring_ends_name(s->ends), z_a, l, n_speed + 1);
    for (int i = 0; i < n_speed; i++) fprintf(f, " %.12e", omega[i]);
    fprintf(f, "\n*HEADING\nrotspring %s z_a=%g mm\n*NODE, NSET=NALL\n", s->name, z_a * 1e3);
    for (int i = 0; i < m->n_node; i++) {
        const double *x = m->xyz + 3 * i;
        fprintf(f, "%d, %.12e, %.12e, %.12e\n", i + 1, x[0], x[1], x[2] + z_a);
    }
    for (int e = 0; e < m->n_elem; e++) { /* mid-side nodes at the chord midpoints */
        if (is_point_seat(m, e)) continue;
        const double *a = m->xyz + 3 * m->elem[2 * e], *b = m->xyz + 3 * m->elem[2 * e + 1];
        fprintf(f, "%d, %.12e, %.12e, %.12e\n", m->n_node + e + 1, 0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]),
                0.5 * (a[2] + b[2]) + z_a);
    }
    static const char *const elset[3] = {"WIRE", "SEATA", "SEATH"};
    for (int g = 0; g < 3; g++) {
        int any = 0;
        for (int e = 0; e < m->n_elem; e++)
            if (m->elem_group[e] == g && !is_point_seat(m, e)) {
                if (!any++) fprintf(f, "*ELEMENT, TYPE=B32, ELSET=%s\n", elset[g]);
                fprintf(f, "%d, %d, %d, %d\n", e + 1, m->elem[2 * e] + 1, m->n_node + e + 1, m->elem[2 * e + 1] + 1);
            }
        if (!any) fprintf(f, "*ELSET, ELSET=%s\n", elset[g]); /* open ends: no seated element */
    }
    fprintf(f, "*ELSET, ELSET=EALL\nWIRE, SEATA, SEATH\n");
    write_nset(f, "NSEATA", m, RS_MESH_ADJUSTING_END);
    write_nset(f, "NSEATH", m, RS_MESH_STRIKING_END);
    fprintf(f, "*MATERIAL, NAME=WIRE\n*ELASTIC\n%.12e, %.12e\n*DENSITY\n%.12e\n", s->youngs, s->poisson, rho_ccx);
    fprintf(f, "*MATERIAL, NAME=SEAT\n*ELASTIC\n%.12e, %.12e\n*DENSITY\n%.12e\n", RS_CCX_SEAT_STIFFENING * s->youngs,
            s->poisson, rho_ccx);
    /* SECTION=CIRC takes the diameters in the 1- and 2-directions (ccx 2.20:
     * radii there give a 16 times softer spring, measured); the section's 1-direction: the spring axis z, never along a wire element
     * of a helix (the section is round, so its orientation does not matter) */
    for (int g = 0; g < 3; g++) {
        int any = 0;
        for (int e = 0; e < m->n_elem && !any; e++) any = m->elem_group[e] == g && !is_point_seat(m, e);
        if (any)
            fprintf(f, "*BEAM SECTION, ELSET=%s, MATERIAL=%s, SECTION=CIRC\n%.12e, %.12e\n0., 0., 1.\n", elset[g],
                    g ? "SEAT" : "WIRE", d_ccx, d_ccx);
    }
    /* the seats as rotspring holds them (docs/helix.md 5): every seated node's
     * translations; no rotational SPC (ccx 2.20 turns it into MPCs that corrupt RF) */
    fprintf(f, "*BOUNDARY\nNSEATA, 1, 3, 0.\nNSEATH, 1, 2, 0.\n");
    fprintf(f, "*STEP, NLGEOM, INC=1000\n*STATIC\n0.25, 1.0, 1e-6, 0.25\n*BOUNDARY\nNSEATH, 3, 3, %.12e\n", -l);
    fprintf(f, "*NODE PRINT, NSET=NSEATA, FREQUENCY=1000\nRF\n*NODE PRINT, NSET=NSEATH, FREQUENCY=1000\nRF\n"
               "*NODE PRINT, NSET=NALL, FREQUENCY=1000\nU\n*END STEP\n");
    for (int i = 0; i < n_speed; i++) {
        fprintf(f, "*STEP, NLGEOM, INC=1000\n*STATIC\n0.5, 1.0, 1e-6, 0.5\n*DLOAD\nEALL, CENTRIF, %.12e, 0., 0., 0., 1., 0., 0.\n",
                omega[i] * omega[i]);
        fprintf(f, "*NODE PRINT, NSET=NSEATA, FREQUENCY=1000\nRF\n*NODE PRINT, NSET=NSEATH, FREQUENCY=1000\nRF\n"
                   "*NODE PRINT, NSET=NALL, FREQUENCY=1000\nU\n*END STEP\n");
    }
    return rs_outfile_commit(&o, d);
}

/* One block of a .dat: "<what> (...) for set NAME and time T", then rows
 * "node v1 v2 v3".  Reads the count-th block (0-based) of set name into
 * val (3 per ccx node, indexed by node number - 1; n_val nodes). */
typedef struct dat_file {
    char path[4300];
    char **line;
    int n_line;
} dat_file;

static void dat_free(dat_file *f)
{
    for (int i = 0; i < f->n_line; i++) free(f->line[i]);
    free(f->line);
}

static int dat_load(dat_file *f, const char *path, rs_diag *d)
{
    memset(f, 0, sizeof *f);
    snprintf(f->path, sizeof f->path, "%s", path);
    FILE *in = fopen(path, "r");
    if (!in) {
        rs_diag_error(d, path, 0, NULL, "cannot open the ccx results (was ccx run on the deck?)");
        return RS_ERR_IO;
    }
    char buf[512];
    int cap = 0;
    while (fgets(buf, sizeof buf, in)) {
        if (f->n_line == cap) {
            cap = cap ? 2 * cap : 1024;
            char **grown = realloc(f->line, (size_t)cap * sizeof *grown);
            if (!grown) break;
            f->line = grown;
        }
        if (!(f->line[f->n_line] = strdup(buf))) break;
        f->n_line++;
    }
    int bad = !feof(in);
    fclose(in);
    if (bad) {
        rs_diag_error(d, path, 0, NULL, "out of memory reading the ccx results");
        dat_free(f);
        return RS_ERR_NOMEM;
    }
    return RS_OK;
}

static int dat_block(const dat_file *f, const char *what, const char *set, int count, int n_val, double *val,
                     rs_diag *d)
{
    char head[160];
    snprintf(head, sizeof head, "for set %s and time", set);
    int seen = 0;
    for (int i = 0; i < f->n_line; i++) {
        if (!strstr(f->line[i], head) || !strstr(f->line[i], what) || seen++ != count) continue;
        int j = i + 1;
        while (j < f->n_line && strspn(f->line[j], " \t\r\n") == strlen(f->line[j])) j++;
        for (; j < f->n_line; j++) {
            if (strspn(f->line[j], " \t\r\n") == strlen(f->line[j])) break;
            long node;
            double v[3];
            if (sscanf(f->line[j], "%ld %lf %lf %lf", &node, v, v + 1, v + 2) != 4 || node < 1 || node > n_val) {
                rs_diag_error(d, f->path, j + 1, NULL, "expected \"node value value value\" of set %s, got \"%.60s\"",
                              set, f->line[j]);
                return RS_ERR_INPUT;
            }
            for (int c = 0; c < 3; c++) val[3 * (node - 1) + c] = v[c];
        }
        return RS_OK;
    }
    rs_diag_error(d, f->path, 0, NULL, "no %s block %d for set %s: did ccx finish every step (see its log)?", what,
                  count + 1, set);
    return RS_ERR_INPUT;
}

/* The CENTRIF load that lands on each ccx node of the elements touching a
 * seat: int N_i rho A omega^2 P x(xi) ds over the quadratic element, the mass
 * from the reference length, the position deformed (NLGEOM), 3-point Gauss. */
static void centrif_share(const rs_mesh *m, const double *x, double rho_a, double w2, double *share)
{
    static const double gx[3] = {-0.774596669241483377, 0.0, 0.774596669241483377};
    static const double gw[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
    for (int e = 0; e < m->n_elem; e++) {
        int a = m->elem[2 * e], b = m->elem[2 * e + 1];
        if (a == b || (m->node_end[a] == RS_MESH_WIRE && m->node_end[b] == RS_MESH_WIRE)) continue;
        int node[3] = {a, m->n_node + e, b};
        const double *p0 = m->xyz + 3 * a, *p1 = m->xyz + 3 * b;
        double len = sqrt((p1[0] - p0[0]) * (p1[0] - p0[0]) + (p1[1] - p0[1]) * (p1[1] - p0[1]) +
                          (p1[2] - p0[2]) * (p1[2] - p0[2]));
        for (int g = 0; g < 3; g++) {
            double s = gx[g], nf[3] = {0.5 * s * (s - 1.0), 1.0 - s * s, 0.5 * s * (s + 1.0)};
            double pos[3] = {0, 0, 0};
            for (int k = 0; k < 3; k++)
                for (int c = 0; c < 3; c++) pos[c] += nf[k] * x[3 * node[k] + c];
            double dm = rho_a * 0.5 * len * gw[g]; /* straight reference element: ds = L/2 dxi */
            for (int k = 0; k < 3; k++) {
                share[3 * node[k] + 1] += nf[k] * dm * w2 * pos[1];
                share[3 * node[k] + 2] += nf[k] * dm * w2 * pos[2];
            }
        }
    }
}

int rs_export_ccx_read(const char *dir, const char *job, const rs_mesh *m, const rs_spring *s, double z_a,
                       int n_speed, const double *omega, double *c_a, double *c_h, rs_diag *d)
{
    char path[4200];
    snprintf(path, sizeof path, "%s/%s.dat", dir, job);
    dat_file f;
    int status = dat_load(&f, path, d);
    if (status != RS_OK) return status;
    int n_ccx = m->n_node + m->n_elem;
    double *rf = calloc(3 * (size_t)n_ccx, sizeof *rf), *u = calloc(3 * (size_t)n_ccx, sizeof *u);
    double *x = calloc(3 * (size_t)n_ccx, sizeof *x), *share = calloc(3 * (size_t)n_ccx, sizeof *share);
    if (!rf || !u || !x || !share) status = RS_ERR_NOMEM;
    double rho_a = s->density * RS_PI * s->wire_d * s->wire_d / 4.0; /* the deck's rho' A' (its density is scaled) */
    for (int i = 0; i < n_speed && status == RS_OK; i++) {
        /* step 1 is the precompression; speed i is step i + 2 */
        memset(rf, 0, 3 * (size_t)n_ccx * sizeof *rf);
        status = dat_block(&f, "forces", "NSEATA", i + 1, n_ccx, rf, d);
        if (status == RS_OK) status = dat_block(&f, "forces", "NSEATH", i + 1, n_ccx, rf, d);
        if (status == RS_OK) status = dat_block(&f, "displacements", "NALL", i + 1, n_ccx, u, d);
        if (status != RS_OK) break;
        for (int k = 0; k < n_ccx; k++) /* deformed positions: reference (as in the deck) + U */
            for (int c = 0; c < 3; c++) {
                int e = k - m->n_node;
                double ref = e < 0 ? m->xyz[3 * k + c]
                                   : 0.5 * (m->xyz[3 * m->elem[2 * e] + c] + m->xyz[3 * m->elem[2 * e + 1] + c]);
                x[3 * k + c] = ref + (c == 2 ? z_a : 0.0) + u[3 * k + c];
            }
        memset(share, 0, 3 * (size_t)n_ccx * sizeof *share);
        centrif_share(m, x, rho_a, omega[i] * omega[i], share);
        /* force on the support = its share of the load - RF (docs/toolchain.md 9) */
        double fz[3] = {0, 0, 0};
        for (int k = 0; k < n_ccx; k++) {
            int end = k < m->n_node ? m->node_end[k] : m->elem_group[k - m->n_node];
            if (end == RS_MESH_WIRE) continue;
            fz[end] += share[3 * k + 2] - rf[3 * k + 2];
        }
        c_a[i] = -fz[RS_MESH_ADJUSTING_END];
        c_h[i] = fz[RS_MESH_STRIKING_END];
    }
    free(rf);
    free(u);
    free(x);
    free(share);
    dat_free(&f);
    return status;
}
