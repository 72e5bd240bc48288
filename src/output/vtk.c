/* vtk.c: VTK XML UnstructuredGrid (.vtu, ASCII) of a solved helix: displacement, wire forces and shear stress */
/* SPDX-License-Identifier: MIT */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rs_elem.h"
#include "rs_model.h"
#include "rs_output.h"

/* Per-element resultants at the element midpoint, local frame (e1 along the
 * wire), docs/nonlinear.md 6 ("wire forces"). */
enum { C_AXIAL, C_TORQUE, C_M2, C_M3, C_MOMENT, C_SHEAR, C_TAU_T, C_TAU_V, C_TAU, C_SIGMA_B, C_GROUP, C_N };

static const char *const cell_name[C_N] = {
    "axial_force_N",          "torque_Nm",         "bending_moment_e2_Nm",  "bending_moment_e3_Nm",
    "bending_moment_Nm",      "shear_force_N",     "torsion_stress_Pa",     "direct_shear_stress_Pa",
    "shear_stress_Pa",        "bending_stress_Pa", "group"};

/* Wire resultants of element a-b: end forces f = k_e u_e - omega^2 G_e (x0 +
 * u)_e in the local frame (the element's own centrifugal load removed), and
 * midpoint values as the mean of the two ends' internal forces. */
static void element_resultants(const rs_model *m, const rs_section *sec, double wire_d, int a, int b,
                               const double *u, double omega, double z_a, double *out)
{
    const double *x1 = m->node_xyz + 3 * a, *x2 = m->node_xyz + 3 * b;
    double ref[3], t[9], kl[144], g[144], ue[12], ul[12], fl[12], load[12];
    rs_model_beam_reference(m, a, b, ref);
    double len = rs_beam_frame(x1, x2, ref, t);
    rs_beam_stiffness_local(sec, len, kl);
    rs_beam_spin_softening(sec, len, g);
    for (int c = 0; c < 6; c++) {
        ue[c] = u[6 * a + c];
        ue[6 + c] = u[6 * b + c];
    }
    /* element load in global dofs (H10): omega^2 G_e (x0 + u) on u_y, u_z */
    double xe[12];
    for (int c = 0; c < 6; c++) {
        xe[c] = m->pos[6 * a + c] + z_a * m->shift[6 * a + c] + (c < 3 ? ue[c] : 0.0);
        xe[6 + c] = m->pos[6 * b + c] + z_a * m->shift[6 * b + c] + (c < 3 ? ue[6 + c] : 0.0);
    }
    double lg[12];
    for (int i = 0; i < 12; i++) {
        lg[i] = 0.0;
        for (int j = 0; j < 12; j++) lg[i] += omega * omega * g[12 * i + j] * xe[j];
    }
    for (int blk = 0; blk < 4; blk++) /* to local: v_l = t v_g per 3-block */
        for (int i = 0; i < 3; i++) {
            ul[3 * blk + i] = t[3 * i] * ue[3 * blk] + t[3 * i + 1] * ue[3 * blk + 1] + t[3 * i + 2] * ue[3 * blk + 2];
            load[3 * blk + i] = t[3 * i] * lg[3 * blk] + t[3 * i + 1] * lg[3 * blk + 1] + t[3 * i + 2] * lg[3 * blk + 2];
        }
    for (int i = 0; i < 12; i++) {
        fl[i] = -load[i];
        for (int j = 0; j < 12; j++) fl[i] += kl[12 * i + j] * ul[j];
    }
    /* internal force on the face of positive normal e1: +f at end 2, -f at
     * end 1; the midpoint value is their mean (exact for N, V, T without a
     * distributed load, and for a linearly varying M) */
    double n = 0.5 * (fl[6] - fl[0]), v2 = 0.5 * (fl[7] - fl[1]), v3 = 0.5 * (fl[8] - fl[2]);
    double tq = 0.5 * (fl[9] - fl[3]), m2 = 0.5 * (fl[10] - fl[4]), m3 = 0.5 * (fl[11] - fl[5]);
    double d3 = wire_d * wire_d * wire_d, v = hypot(v2, v3), mb = hypot(m2, m3);
    out[C_AXIAL] = n;
    out[C_TORQUE] = tq;
    out[C_M2] = m2;
    out[C_M3] = m3;
    out[C_MOMENT] = mb;
    out[C_SHEAR] = v;
    out[C_TAU_T] = 16.0 * fabs(tq) / (RS_PI * d3);     /* torsion, outer fibre */
    out[C_TAU_V] = 4.0 * v / (3.0 * sec->area);        /* direct shear, max on the neutral axis */
    out[C_TAU] = out[C_TAU_T] + out[C_TAU_V];           /* both at the coil's inner side */
    out[C_SIGMA_B] = 32.0 * mb / (RS_PI * d3);
}

int rs_vtk_write_helix(const char *path, const rs_model *m, const double *u, double omega, double z_a,
                       const rs_spring *s, rs_diag *d)
{
    for (int i = 0; i < m->n_dof; i++)
        if (!isfinite(u[i])) {
            rs_diag_error(d, path, 0, NULL,
                          "no VTK output: the displacement is not finite (dof %d): no equilibrium at %.6g rad/s?", i,
                          omega);
            return RS_ERR_NUMERIC;
        }
    int n_elem = 0, *elem = NULL;
    int status = rs_model_helix_elements(m, s, &n_elem, &elem, d);
    if (status != RS_OK) return status;
    rs_section sec;
    rs_section_coiled_wire(s->wire_d, s->mean_d, s->youngs, s->poisson, s->density, &sec);
    double *cell = malloc((size_t)n_elem * C_N * sizeof *cell);
    int *node_group = calloc((size_t)m->n_node, sizeof *node_group);
    if (!cell || !node_group) {
        rs_diag_error(d, NULL, 0, NULL, "out of memory writing %s", path);
        status = RS_ERR_NOMEM;
        goto done;
    }
    for (int k = 0; k < m->n_fixed; k++) /* 1 adjusting, 2 striking, 0 free wire */
        node_group[m->fixed[k] / m->dof_per_node] = m->fixed_end[k] == RS_END_ADJUSTING ? 1 : 2;
    for (int e = 0; e < n_elem; e++) {
        int a = elem[2 * e], b = elem[2 * e + 1];
        double *c = cell + (size_t)e * C_N;
        element_resultants(m, &sec, s->wire_d, a, b, u, omega, z_a, c);
        c[C_GROUP] = node_group[a] && node_group[a] == node_group[b] ? node_group[a] : 0;
        for (int q = 0; q < C_N; q++)
            if (!isfinite(c[q])) {
                rs_diag_error(d, path, 0, NULL, "no VTK output: %s of element %d is not finite", cell_name[q], e + 1);
                status = RS_ERR_NUMERIC;
                goto done;
            }
    }
    rs_outfile o;
    status = rs_outfile_open(&o, path, d);
    if (status != RS_OK) goto done;
    FILE *f = o.f;
    fprintf(f, "<?xml version=\"1.0\"?>\n");
    fprintf(f, "<!-- rotspring helix: installed spring, omega = %.9g rad/s (%.6g rpm), z_a = %.9g m; "
               "points = free-spring mesh shifted by z_a, add displacement for the deformed shape -->\n",
            omega, omega / RS_RPM, z_a);
    fprintf(f, "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
               "header_type=\"UInt64\">\n<UnstructuredGrid>\n");
    fprintf(f, "<FieldData>\n");
    const char *fname[3] = {"omega_rad_s", "speed_rpm", "z_a_m"};
    double fval[3] = {omega, omega / RS_RPM, z_a};
    for (int q = 0; q < 3; q++)
        fprintf(f, "<DataArray type=\"Float64\" Name=\"%s\" NumberOfTuples=\"1\" format=\"ascii\">%.17g</DataArray>\n",
                fname[q], fval[q]);
    fprintf(f, "</FieldData>\n");
    fprintf(f, "<Piece NumberOfPoints=\"%d\" NumberOfCells=\"%d\">\n", m->n_node, n_elem);
    fprintf(f, "<PointData Vectors=\"displacement_m\">\n");
    for (int blk = 0; blk < 2; blk++) {
        fprintf(f, "<DataArray type=\"Float64\" Name=\"%s\" NumberOfComponents=\"3\" format=\"ascii\">\n",
                blk == 0 ? "displacement_m" : "rotation_rad");
        for (int i = 0; i < m->n_node; i++)
            fprintf(f, "%.10g %.10g %.10g\n", u[6 * i + 3 * blk], u[6 * i + 3 * blk + 1], u[6 * i + 3 * blk + 2]);
        fprintf(f, "</DataArray>\n");
    }
    fprintf(f, "<DataArray type=\"Int32\" Name=\"seat\" format=\"ascii\">\n");
    for (int i = 0; i < m->n_node; i++) fprintf(f, "%d\n", node_group[i]);
    fprintf(f, "</DataArray>\n</PointData>\n");
    fprintf(f, "<CellData Scalars=\"shear_stress_Pa\">\n");
    for (int q = 0; q < C_N; q++) {
        if (q == C_GROUP)
            fprintf(f, "<DataArray type=\"Int32\" Name=\"%s\" format=\"ascii\">\n", cell_name[q]);
        else
            fprintf(f, "<DataArray type=\"Float64\" Name=\"%s\" format=\"ascii\">\n", cell_name[q]);
        for (int e = 0; e < n_elem; e++) {
            double v = cell[(size_t)e * C_N + (size_t)q];
            if (q == C_GROUP)
                fprintf(f, "%d\n", (int)v);
            else
                fprintf(f, "%.10g\n", v);
        }
        fprintf(f, "</DataArray>\n");
    }
    fprintf(f, "</CellData>\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n");
    for (int i = 0; i < m->n_node; i++) {
        const double *x = m->node_xyz + 3 * i;
        fprintf(f, "%.17g %.17g %.17g\n", x[0], x[1], x[2] + z_a);
    }
    fprintf(f, "</DataArray>\n</Points>\n<Cells>\n");
    fprintf(f, "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n");
    for (int e = 0; e < n_elem; e++) fprintf(f, "%d %d\n", elem[2 * e], elem[2 * e + 1]);
    fprintf(f, "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n");
    for (int e = 0; e < n_elem; e++) fprintf(f, "%d\n", 2 * (e + 1));
    fprintf(f, "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n");
    for (int e = 0; e < n_elem; e++) fprintf(f, "3\n"); /* VTK_LINE */
    fprintf(f, "</DataArray>\n</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n");
    status = rs_outfile_commit(&o, d);
done:
    free(cell);
    free(node_group);
    free(elem);
    return status;
}
