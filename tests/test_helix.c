/* test_helix.c: 3D helix beam model: static rate, rigid modes, conservation, symmetry, limits */
/* SPDX-License-Identifier: MIT */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rs_elem.h"
#include "rs_formula.h"
#include "rs_geom.h"
#include "rs_model.h"
#include "rs_test.h"
#include "rs_util.h"

static void print_diag(const rs_diag *d) {
    for (int i = 0; i < d->n; i++)
        fprintf(stderr, "  diag: %s\n", d->text[i]);
}

static rs_model *build(const rs_spring *s, int per_coil, rs_mesh **mesh_out) {
    rs_diag *d = rs_diag_alloc();
    rs_mesh *mesh = rs_mesh_helix(s, per_coil, d);
    rs_model *m = mesh ? rs_model_build_helix(s, mesh, d) : NULL;
    if (!m) print_diag(d);
    ck_assert_ptr_nonnull(m);
    ck_assert_int_eq(d->n_errors, 0);
    rs_diag_free(d);
    if (mesh_out)
        *mesh_out = mesh;
    else
        rs_mesh_free(mesh);
    return m;
}

/* One sweep point; asserts the sweep itself succeeded. */
static rs_model_point solve_point(const rs_model *m, double omega, double z_a) {
    rs_model_point pt;
    rs_diag *d = rs_diag_alloc();
    int status = rs_model_sweep(m, 1, &omega, 1, &z_a, &pt, NULL, NULL, d);
    if (status != RS_OK) print_diag(d);
    ck_assert_int_eq(status, RS_OK);
    rs_diag_free(d);
    return pt;
}

static double static_rate(const rs_model *m) {
    rs_model_point pt = solve_point(m, 0.0, 0.0);
    ck_assert_int_eq(pt.status, RS_OK);
    /* at rest both seats carry k l */
    ck_assert_rel(pt.c_adjusting, pt.c_striking, 1e-9);
    return pt.c_striking / (m->free_length - m->installed_length);
}

static double norm3(const double v[3]) { return sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

/* ---- model layout -------------------------------------------------------- */
START_TEST(test_layout) {
    rs_spring s = rs_test_inner_spring();
    rs_mesh *mesh;
    rs_model *m = build(&s, 24, &mesh);
    ck_assert_int_eq(m->kind, RS_MODEL_HELIX);
    ck_assert_int_eq(m->dof_per_node, 6);
    ck_assert_int_eq(m->n_node, mesh->n_node);
    ck_assert_int_eq(m->n_dof, 6 * mesh->n_node);
    ck_assert_int_eq(m->n_fixed, 6 * 25 * 2); /* seated coils held in all 6 dofs */
    for (int i = 0; i < m->n_node; i++) {
        ck_assert_double_eq(m->pos[6 * i + 0], 0.0);
        ck_assert_double_eq(m->pos[6 * i + 1], mesh->xyz[3 * i + 1]);
        ck_assert_double_eq(m->pos[6 * i + 2], mesh->xyz[3 * i + 2]);
        for (int c = 0; c < 6; c++)
            ck_assert_double_eq(m->shift[6 * i + c], c == 2 ? 1.0 : 0.0);
    }
    double l = s.free_length - s.installed_length;
    for (int k = 0; k < m->n_fixed; k++) {
        int node = m->fixed[k] / 6, c = m->fixed[k] % 6;
        int end = mesh->node_end[node];
        ck_assert_int_eq(m->fixed_end[k], end == RS_MESH_ADJUSTING_END ? RS_END_ADJUSTING : RS_END_STRIKING);
        double want = end == RS_MESH_STRIKING_END && c == 2 ? -l : 0.0;
        ck_assert_double_eq(m->fixed_u[k], want);
    }
    /* mass rho A * wire length, within 1 % of the textbook m_s (pitch, chords) */
    ck_assert_rel(m->mass, s.density * RS_PI * s.wire_d * s.wire_d / 4.0 * rs_mesh_wire_length(mesh), 1e-14);
    ck_assert_rel(m->mass, s.mass, 0.01);
    rs_mesh_free(mesh);
    rs_model_free(m);
}
END_TEST

/* ---- static rate against G d^4 / (8 D^3 n_a) ------------------------------ */
START_TEST(test_static_rate_convergence) {
    /* small pitch angle: D = 12 mm, pitch 2.6 mm: alpha = 3.9 deg; index 10 */
    rs_spring s = rs_test_inner_spring();
    s.wire_d = 1.2e-3;
    s.free_length = 8 * 2.6e-3 + 3 * 1.2e-3;
    s.installed_length = s.free_length - 2e-3;
    rs_spring_derive(&s);
    double k_formula = rs_spring_rate_formula(&s);
    const int per_coil[] = {6, 12, 24, 48, 96};
    double k[5];
    printf("static rate, d = %.1f mm, D = %.0f mm, n_a = %.0f, pitch angle %.2f deg; formula %.6f N/mm\n",
           s.wire_d * 1e3, s.mean_d * 1e3, s.n_active, atan(2.6e-3 / (RS_PI * s.mean_d)) * 180.0 / RS_PI,
           k_formula * 1e-3);
    printf("  per_coil   k_FE [N/mm]   k_FE/k_formula - 1   change from previous\n");
    for (int i = 0; i < 5; i++) {
        rs_model *m = build(&s, per_coil[i], NULL);
        k[i] = static_rate(m);
        if (i == 0)
            printf("  %8d   %11.6f   %+18.5f %%\n", per_coil[i], k[i] * 1e-3,
                   100.0 * (k[i] / k_formula - 1.0));
        else
            printf("  %8d   %11.6f   %+18.5f %%   %+.2e\n", per_coil[i], k[i] * 1e-3,
                   100.0 * (k[i] / k_formula - 1.0), k[i] / k[i - 1] - 1.0);
        rs_model_free(m);
    }
    ck_assert_rel(k[4], k_formula, 0.02);
    /* monotone convergence: each refinement changes k by less than the one before */
    for (int i = 2; i < 5; i++)
        ck_assert_double_lt(fabs(k[i] - k[i - 1]), fabs(k[i - 1] - k[i - 2]));
    ck_assert_double_lt(fabs(k[4] / k[3] - 1.0), 5e-3);
}
END_TEST

/* Each end form gives the rate G d^4/(8 D^3 n_a) of its n_a active coils
 * (the seats hold the dead coils or the tips bonded, docs/helix.md 5) to the
 * known few tenths of a percent at 96 elements per coil, and a wire mass
 * rho A times the helix length sum over coils of sqrt((pi D)^2 + p^2). */
START_TEST(test_rate_per_end_form) {
    const rs_spring_ends forms[3] = {RS_ENDS_CLOSED_GROUND, RS_ENDS_CLOSED, RS_ENDS_OPEN};
    for (int i = 0; i < 3; i++) {
        rs_spring s = rs_test_inner_spring();
        s.ends = forms[i];
        s.n_dead = forms[i] == RS_ENDS_OPEN ? 0.0 : 1.0;
        rs_spring_derive(&s);
        rs_model *m = build(&s, 96, NULL);
        double k = static_rate(m), kf = rs_spring_rate_formula(&s);
        double rise = forms[i] == RS_ENDS_CLOSED ? s.wire_d : 0.0;
        double p = (s.free_length - s.wire_d - 2.0 * rise) / s.n_active;
        double area = RS_PI * s.wire_d * s.wire_d / 4.0;
        double helix_len = 2.0 * s.n_dead * hypot(RS_PI * s.mean_d, rise) + s.n_active * hypot(RS_PI * s.mean_d, p);
        printf("ends %-13s: k_FE = %.4f N/mm (%+.3f %% of the formula), mass %.4f g (helix %.4f g)\n",
               rs_spring_ends_name(forms[i]), k * 1e-3, 100.0 * (k / kf - 1.0), m->mass * 1e3,
               s.density * area * helix_len * 1e3);
        ck_assert_rel(k, kf, 0.01);
        /* the chord polygon is short by (pi/96)^2/6 = 1.8e-4 of the plan length */
        ck_assert_rel(m->mass, s.density * area * helix_len, 2e-4);
        rs_model_free(m);
    }
}
END_TEST

START_TEST(test_static_rate_project_springs) {
    rs_spring springs[2] = {rs_test_inner_spring(), rs_test_outer_spring()};
    for (int i = 0; i < 2; i++) {
        rs_model *m = build(&springs[i], 24, NULL);
        double k = static_rate(m), kf = rs_spring_rate_formula(&springs[i]);
        printf("%s spring: k_FE = %.4f N/mm, formula %.4f N/mm (%+.2f %%), m = %.3f g (formula %.3f g)\n",
               springs[i].name, k * 1e-3, kf * 1e-3, 100.0 * (k / kf - 1.0), m->mass * 1e3,
               springs[i].mass * 1e3);
        ck_assert_rel(k, kf, 0.03);
        rs_model_free(m);
    }
}
END_TEST

/* Exact rod theory of the clamped-clamped helix (docs/helix.md 8): the 6 x 6
 * compliance of the free wire end under an end wrench, by Castigliano over
 * the continuous helix (section forces N, V_n, V_b against EA, kappa G A;
 * moments T, M_n, M_b against G J_t, EI, EI), inverted: with both ends
 * clamped and one moved along z, the rate is K_zz.  Midpoint rule, n steps. */
static double rod_theory_rate(const rs_spring *s, const rs_section *sec, int n) {
    double R = 0.5 * s->mean_d, turns = 2.0 * RS_PI * s->n_active;
    double c = (s->free_length - s->wire_d) / s->n_active / (2.0 * RS_PI); /* closed_ground pitch / 2 pi */
    double ga = sec->kappa * sec->shear * sec->area;
    double flex[6] = {1.0 / (sec->youngs * sec->area), 1.0 / ga, 1.0 / ga, 1.0 / (sec->shear * sec->torsion),
                      1.0 / (sec->youngs * sec->inertia), 1.0 / (sec->youngs * sec->inertia)};
    double tip[3] = {R * cos(turns), R * sin(turns), c * turns}, ds = hypot(R, c) * turns / n;
    double C[6][12] = {{0}};
    for (int k = 0; k < n; k++) {
        double t = (k + 0.5) * turns / n, h = hypot(R, c);
        double e[3][3] = {{-R * sin(t) / h, R * cos(t) / h, c / h}, {-cos(t), -sin(t), 0.0}, {0, 0, 0}};
        e[2][0] = e[0][1] * e[1][2] - e[0][2] * e[1][1]; /* binormal = tangent x normal */
        e[2][1] = e[0][2] * e[1][0] - e[0][0] * e[1][2];
        e[2][2] = e[0][0] * e[1][1] - e[0][1] * e[1][0];
        double r[3] = {tip[0] - R * cos(t), tip[1] - R * sin(t), tip[2] - c * t};
        double B[6][6] = {{0}}; /* section resultants (local) per unit end wrench (global F, M) */
        for (int j = 0; j < 3; j++) {
            double f[3] = {j == 0, j == 1, j == 2};
            double rf[3] = {r[1] * f[2] - r[2] * f[1], r[2] * f[0] - r[0] * f[2], r[0] * f[1] - r[1] * f[0]};
            for (int a = 0; a < 3; a++) {
                B[a][j] = e[a][0] * f[0] + e[a][1] * f[1] + e[a][2] * f[2];
                B[3 + a][j] = e[a][0] * rf[0] + e[a][1] * rf[1] + e[a][2] * rf[2];
                B[3 + a][3 + j] = e[a][j];
            }
        }
        for (int i = 0; i < 6; i++)
            for (int j = 0; j < 6; j++)
                for (int a = 0; a < 6; a++) C[i][j] += B[a][i] * flex[a] * B[a][j] * ds;
    }
    for (int i = 0; i < 6; i++) C[i][6 + i] = 1.0;
    for (int col = 0; col < 6; col++) { /* Gauss-Jordan: C^-1 in columns 6..11 */
        int piv = col;
        for (int i = col + 1; i < 6; i++)
            if (fabs(C[i][col]) > fabs(C[piv][col])) piv = i;
        for (int j = 0; j < 12; j++) {
            double tmp = C[col][j];
            C[col][j] = C[piv][j];
            C[piv][j] = tmp;
        }
        double v = C[col][col];
        for (int j = 0; j < 12; j++) C[col][j] /= v;
        for (int i = 0; i < 6; i++)
            if (i != col) {
                double f = C[i][col];
                for (int j = 0; j < 12; j++) C[i][j] -= f * C[col][j];
            }
    }
    return C[2][8];
}

/* rotspring's helix converges to the exact rod theory, and with the coiled-
 * wire torsion constant (H6c) that rod theory gives a 3D solid helix's rate.
 * The solid: one active coil, d = 1.6 mm, pitch 0.4 D, both end faces
 * clamped, one moved along z; ccx 2.20 C3D20R, an O-grid section swept along
 * the helix, converged to 1e-4 (docs/ccx/solid_helix.geo, docs/helix.md 8):
 * 38.9927 N/mm at C = 7.5 and 4.86477 N/mm at C = 15. */
START_TEST(test_rod_theory_and_solid) {
    const double mean_d[2] = {12e-3, 24e-3}, k_solid[2] = {38.9927e3, 4.86477e3};
    for (int i = 0; i < 2; i++) {
        rs_spring s = rs_test_inner_spring();
        s.mean_d = mean_d[i];
        s.n_active = 1.0;
        s.free_length = 0.4 * s.mean_d + s.wire_d;
        s.installed_length = s.free_length - 0.1e-3;
        rs_spring_derive(&s);
        double k[2];
        for (int j = 0; j < 2; j++) {
            rs_model *m = build(&s, 96 << j, NULL);
            k[j] = static_rate(m);
            rs_model_free(m);
        }
        double k_fe = k[1] + (k[1] - k[0]) / 3.0; /* the polygon error is O(h^2) */
        rs_section coiled, straight;
        rs_section_coiled_wire(s.wire_d, s.mean_d, s.youngs, s.poisson, s.density, &coiled);
        rs_section_circle(s.wire_d, s.youngs, s.poisson, s.density, &straight);
        double k_rod = rod_theory_rate(&s, &coiled, 20000), k_straight = rod_theory_rate(&s, &straight, 20000);
        printf("C = %4.1f, 1 coil: FE (extrapolated) %.5f N/mm, rod theory %.5f (straight-wire J: %.5f), "
               "3D solid %.5f: FE - rod %+.4f %%, FE - solid %+.3f %%, straight-wire rod - solid %+.3f %%\n",
               s.mean_d / s.wire_d, k_fe * 1e-3, k_rod * 1e-3, k_straight * 1e-3, k_solid[i] * 1e-3,
               100 * (k_fe / k_rod - 1), 100 * (k_fe / k_solid[i] - 1), 100 * (k_straight / k_solid[i] - 1));
        ck_assert_rel(k_fe, k_rod, 2e-4);
        ck_assert_rel(k_fe, k_solid[i], 1.5e-3);
    }
}
END_TEST

/* The shipped mesh and a file gmsh wrote give working models.  gmsh_helix.msh
 * is the per_coil = 6 polygon with each side split into 3 collinear elements:
 * the Timoshenko element is exact under end loads, so the rate must agree
 * with the generated 6-per-coil mesh to round-off. */
START_TEST(test_mesh_files) {
    rs_spring s = rs_test_inner_spring();
    rs_diag *d = rs_diag_alloc();
    rs_mesh *mesh = NULL;
    ck_assert_int_eq(rs_mesh_read(rs_test_source_path("meshes/inner.msh"), &mesh, d), RS_OK);
    rs_model *m = rs_model_build_helix(&s, mesh, d);
    ck_assert_ptr_nonnull(m);
    ck_assert_rel(static_rate(m), 4.70e3, 0.02);
    ck_assert_int_eq(d->n_warnings, 0);
    rs_model_free(m);
    rs_mesh_free(mesh);

    rs_spring g = rs_test_inner_spring();
    g.ends = RS_ENDS_CLOSED; /* the gmsh file has dead coils of pitch d */
    g.n_active = 2;
    g.free_length = 2 * 4.4e-3 + 3 * 1.6e-3;
    g.installed_length = g.free_length - 1e-3;
    ck_assert_int_eq(rs_mesh_read(rs_test_source_path("tests/data/gmsh_helix.msh"), &mesh, d), RS_OK);
    m = rs_model_build_helix(&g, mesh, d);
    ck_assert_ptr_nonnull(m);
    rs_model *m6 = build(&g, 6, NULL);
    ck_assert_rel(static_rate(m), static_rate(m6), 1e-9);
    ck_assert_int_eq(d->n_errors, 0);
    ck_assert_int_eq(d->n_warnings, 0);
    rs_model_free(m);
    /* the same file under the default closed_ground: its seated coils rise
     * n_d d = 1.6 mm, a ground ring is flat; the mesh is used, with a warning per seat */
    g.ends = RS_ENDS_CLOSED_GROUND;
    m = rs_model_build_helix(&g, mesh, d);
    ck_assert_ptr_nonnull(m);
    ck_assert_int_eq(d->n_warnings, 2);
    ck_assert(strstr(d->text[d->n - 1], "ends = \"closed_ground\" expects a whole dead coil rising 0 mm") != NULL);
    rs_model_free(m);
    rs_model_free(m6);
    rs_mesh_free(mesh);
    rs_diag_free(d);
}
END_TEST

/* The seats could hold the translations only (docs/helix.md 5): K is still
 * positive definite on the free dofs (the translations of a whole, curved
 * coil hold its rotations), but the seated wire may then roll about its
 * centreline and part of each dead coil works: the spring is softer.  Built
 * here by dropping the rotation constraints of the default model. */
START_TEST(test_seat_rotations_free) {
    rs_spring s = rs_test_inner_spring();
    double kf = rs_spring_rate_formula(&s);
    printf("seats holding translations only, inner spring:\n  per_coil   k_held [N/mm]   k_free [N/mm]   "
           "k_free/k_formula - 1   extra active coils\n");
    const int per_coil[3] = {24, 48, 96};
    for (int i = 0; i < 3; i++) {
        rs_model *m = build(&s, per_coil[i], NULL);
        double k_held = static_rate(m);
        int k = 0;
        for (int j = 0; j < m->n_fixed; j++) {
            if (m->fixed[j] % 6 >= 3) continue;
            m->fixed[k] = m->fixed[j];
            m->fixed_u[k] = m->fixed_u[j];
            m->fixed_end[k] = m->fixed_end[j];
            k++;
        }
        ck_assert_int_eq(k, m->n_fixed / 2);
        m->n_fixed = k;
        double k_free = static_rate(m);
        printf("  %8d   %13.4f   %13.4f   %+18.2f %%   %.3f\n", per_coil[i], k_held * 1e-3, k_free * 1e-3,
               100.0 * (k_free / kf - 1.0), s.n_active * (k_held / k_free - 1.0));
        ck_assert_double_lt(k_free, k_held);
        ck_assert_double_gt(k_free, 0.9 * k_held);
        rs_model_free(m);
    }
}
END_TEST

/* ---- rigid modes of the free (unconstrained) assembled K -------------------- */
START_TEST(test_rigid_modes) {
    rs_spring s = rs_test_inner_spring();
    rs_model *m = build(&s, 24, NULL);
    int n = m->n_dof;
    double *u = calloc((size_t)n, sizeof *u), *y = calloc((size_t)n, sizeof *y);
    double knorm = 0.0;
    for (size_t k = 0; k < m->K->nnz; k++)
        knorm = fmax(knorm, fabs(m->K->val[k]));
    const double centre[3] = {0.003, -0.02, 0.05};
    for (int mode = 0; mode < 6; mode++) {
        double umax = 0.0;
        for (int i = 0; i < m->n_node; i++) {
            const double *x = m->node_xyz + 3 * i;
            double *v = u + 6 * i;
            memset(v, 0, 6 * sizeof *v);
            if (mode < 3)
                v[mode] = 1.0;
            else {
                double th[3] = {0, 0, 0}, r[3] = {x[0] - centre[0], x[1] - centre[1], x[2] - centre[2]};
                th[mode - 3] = 1.0;
                v[0] = th[1] * r[2] - th[2] * r[1];
                v[1] = th[2] * r[0] - th[0] * r[2];
                v[2] = th[0] * r[1] - th[1] * r[0];
                v[3] = th[0];
                v[4] = th[1];
                v[5] = th[2];
            }
            for (int c = 0; c < 6; c++)
                umax = fmax(umax, fabs(v[c]));
        }
        rs_triplet_mult(m->K, u, y);
        double ymax = 0.0;
        for (int i = 0; i < n; i++)
            ymax = fmax(ymax, fabs(y[i]));
        ck_assert_msg(ymax <= 1e-12 * knorm * umax, "mode %d: |K u| = %g, ||K|| ||u|| = %g", mode, ymax,
                      knorm * umax);
    }
    /* G sees only u_y, u_z: a rigid x translation has no centrifugal load */
    for (int i = 0; i < n; i++)
        u[i] = i % 6 == 0 ? 1.0 : 0.0;
    rs_triplet_mult(m->G, u, y);
    for (int i = 0; i < n; i++)
        ck_assert_double_eq(y[i], 0.0);
    /* and a rigid y translation carries the whole mass */
    for (int i = 0; i < n; i++)
        u[i] = i % 6 == 1 ? 1.0 : 0.0;
    rs_triplet_mult(m->G, u, y);
    double sum = 0.0;
    for (int i = 0; i < n; i++)
        sum += y[i];
    ck_assert_rel(sum, m->mass, 1e-13);
    free(u);
    free(y);
    rs_model_free(m);
}
END_TEST

/* ---- conservation: the seats carry the whole centrifugal load ------------- */
START_TEST(test_conservation) {
    rs_spring s = rs_test_inner_spring();
    rs_model *m = build(&s, 24, NULL);
    double omega_c = rs_spring_critical_speed(&s);
    const double speeds[3] = {0.0, 0.3 * omega_c, 0.7 * omega_c};
    const double offsets[4] = {0.0, -0.017, 0.012, -0.06};
    rs_model_point pts[12];
    rs_diag *d = rs_diag_alloc();
    ck_assert_int_eq(rs_model_sweep(m, 3, speeds, 4, offsets, pts, NULL, NULL, d), RS_OK);
    double worst = 0.0;
    for (int i = 0; i < 12; i++) {
        ck_assert_int_eq(pts[i].status, RS_OK);
        /* relative to the loads involved: the seat forces (about k l each)
         * and the centrifugal load (zero-ish when the axis is mid-spring) */
        double sum[3],
            scale = norm3(pts[i].adjusting.force) + norm3(pts[i].striking.force) + norm3(pts[i].centrifugal);
        for (int c = 0; c < 3; c++)
            sum[c] = pts[i].adjusting.force[c] + pts[i].striking.force[c];
        double res[3] = {sum[0] - pts[i].centrifugal[0], sum[1] - pts[i].centrifugal[1],
                         sum[2] - pts[i].centrifugal[2]};
        double rel = norm3(res) / scale;
        worst = fmax(worst, rel);
        ck_assert_msg(rel <= 1e-9, "omega %g z_a %g: seat sum (%g %g %g) vs centrifugal (%g %g %g)",
                      pts[i].omega, pts[i].z_a, sum[0], sum[1], sum[2], pts[i].centrifugal[0],
                      pts[i].centrifugal[1], pts[i].centrifugal[2]);
        if (pts[i].omega > 0.0 && pts[i].z_a == 0.0) ck_assert_double_gt(norm3(pts[i].centrifugal), 0.1);
        ck_assert_double_eq(pts[i].centrifugal[0], 0.0);
    }
    printf("conservation: worst |F_adj + F_str - F_centrifugal| / (|F_adj| + |F_str| + |F_cf|) = %.2e\n",
           worst);
    rs_diag_free(d);
    rs_model_free(m);
}
END_TEST

/* ---- symmetry --------------------------------------------------------------
 * The centrifugal field omega^2 (0, y, z) and both seats are invariant under
 * the reflections y -> -y and x -> -x, which turn a right-handed helix into
 * a left-handed one, and under their product, the half turn about the
 * spring axis (same hand).  So: mirroring y flips F_y, M_x, M_z; mirroring
 * x flips F_x, M_y, M_z; the half turn flips F_x, F_y, M_x, M_y.  The
 * section is round, so the element frames do not matter. */
static void transform_mesh(rs_mesh *mesh, double sx, double sy) {
    for (int i = 0; i < mesh->n_node; i++) {
        mesh->xyz[3 * i] *= sx;
        mesh->xyz[3 * i + 1] *= sy;
    }
}

START_TEST(test_symmetry) {
    rs_spring s = rs_test_inner_spring();
    double omega = 0.6 * rs_spring_critical_speed(&s), z_a = -0.013;
    rs_diag *d = rs_diag_alloc();
    rs_mesh *mesh = rs_mesh_helix(&s, 24, d);
    rs_model *m = rs_model_build_helix(&s, mesh, d);
    rs_model_point ref = solve_point(m, omega, z_a);
    rs_model_free(m);
    const double sign[3][2] = {{1, -1}, {-1, 1}, {-1, -1}}; /* (sx, sy) */
    const char *name[3] = {"mirror y", "mirror x", "half turn"};
    double scale = fmax(norm3(ref.adjusting.force), norm3(ref.striking.force));
    double mscale = fmax(norm3(ref.adjusting.moment), norm3(ref.striking.moment));
    /* the lateral forces are not trivially zero: there is something to test */
    ck_assert_double_gt(fabs(ref.adjusting.force[1]), 1e-4 * scale);
    ck_assert_double_gt(fabs(ref.adjusting.force[0]), 1e-6 * scale);
    for (int k = 0; k < 3; k++) {
        double sx = sign[k][0], sy = sign[k][1];
        transform_mesh(mesh, sx, sy);
        m = rs_model_build_helix(&s, mesh, d);
        rs_model_point pt = solve_point(m, omega, z_a);
        transform_mesh(mesh, sx, sy); /* back */
        const rs_end_load *a[2] = {&ref.adjusting, &ref.striking}, *b[2] = {&pt.adjusting, &pt.striking};
        /* forces are vectors: F_x -> sx F_x, F_y -> sy F_y; moments are
         * pseudo-vectors: M -> det * (sx, sy, 1) M with det = sx sy */
        double fs[3] = {sx, sy, 1.0}, ms[3] = {sy, sx, sx * sy};
        for (int e = 0; e < 2; e++)
            for (int c = 0; c < 3; c++) {
                ck_assert_msg(fabs(b[e]->force[c] - fs[c] * a[e]->force[c]) <= 1e-9 * scale,
                              "%s, end %d, F_%c: %.12g vs %.12g", name[k], e, 'x' + c, b[e]->force[c],
                              fs[c] * a[e]->force[c]);
                ck_assert_msg(fabs(b[e]->moment[c] - ms[c] * a[e]->moment[c]) <= 1e-9 * mscale,
                              "%s, end %d, M_%c: %.12g vs %.12g", name[k], e, 'x' + c, b[e]->moment[c],
                              ms[c] * a[e]->moment[c]);
            }
        ck_assert_rel(pt.c_adjusting, ref.c_adjusting, 1e-9);
        ck_assert_rel(pt.c_striking, ref.c_striking, 1e-9);
        rs_model_free(m);
    }
    printf("symmetry at %.0f rad/s, z_a = %.0f mm: adjusting seat F = (%.4g, %.4g, %.4g) N, "
           "striking F = (%.4g, %.4g, %.4g) N\n",
           omega, z_a * 1e3, ref.adjusting.force[0], ref.adjusting.force[1], ref.adjusting.force[2],
           ref.striking.force[0], ref.striking.force[1], ref.striking.force[2]);
    rs_mesh_free(mesh);
    rs_diag_free(d);
}
END_TEST

/* ---- slender limit: the 1D closed form ------------------------------------
 * A spring of many small coils behaves as the continuous bar of theory 2.
 * Two known differences are taken out first: the FE rate differs from the
 * textbook one by shear and pitch, so the closed form gets the FE rate; and
 * the seated dead coils are held, so the closed form gets the mass m_act of
 * the active coils spanning z_a + 1.5 d .. z_a + L - 1.5 d, plus each dead
 * coil's own centrifugal load m_dead omega^2 z_dead on its seat.  Compared:
 * the speed-dependent part C(omega) - k l at z_a = -L/2 (axis mid-spring)
 * and half the FE critical speed: slender springs go laterally unstable
 * (u_y) well below the axial critical speed, see test_critical_speed.
 * Sequence: L_0 about 40 mm, n_a coils of pitch p = 40 mm/n_a, d = p/2,
 * D = 6 d.  The raw comparison with rs_spring_end_forces (textbook k and
 * m_s) is printed too: it keeps the rate difference. */
static double critical_speed(const rs_model *m, double hi) {
    double lo = 0.0;
    for (int it = 0; it < 40; it++) {
        double mid = 0.5 * (lo + hi), z = 0.0;
        rs_model_point pt;
        rs_diag *d = rs_diag_alloc();
        ck_assert_int_eq(rs_model_sweep(m, 1, &mid, 1, &z, &pt, NULL, NULL, d), RS_OK);
        rs_diag_free(d);
        if (pt.status == RS_OK)
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

START_TEST(test_slender_limit) {
    const int n_a[4] = {6, 12, 24, 48};
    /* the active span's inset from each seat and the dead coil's centroid
     * height per end form (docs/helix.md 1): closed d (n_d + 1/2) and
     * d (1 + n_d)/2, closed_ground and open d/2 */
    const rs_spring_ends form = (rs_spring_ends)_i;
    const double inset = form == RS_ENDS_CLOSED ? 1.5 : 0.5, centroid = form == RS_ENDS_CLOSED ? 1.0 : 0.5;
    double prev = INFINITY, prev_raw = INFINITY;
    printf("slender limit, ends %s: z_a = -L/2, omega = omega_c(FE)/2; relative difference of C - k l\n",
           rs_spring_ends_name(form));
    printf("  n_a   D [mm]   L/D   omega_c FE/axial   adjusting     striking   | raw: adjusting  striking\n");
    for (int i = 0; i < 4; i++) {
        rs_spring s = rs_test_inner_spring();
        double pitch = 40e-3 / n_a[i];
        s.wire_d = 0.5 * pitch;
        s.mean_d = 6.0 * s.wire_d;
        s.n_active = n_a[i];
        s.ends = form;
        s.n_dead = form == RS_ENDS_OPEN ? 0.0 : 1.0;
        s.free_length = n_a[i] * pitch + 3.0 * s.wire_d;
        s.installed_length = 0.9 * s.free_length;
        rs_spring_derive(&s);
        rs_mesh *mesh;
        rs_model *m = build(&s, 24, &mesh);
        double k = static_rate(m);
        double m_act = 0.0;
        for (int e = 0; e < mesh->n_elem; e++) {
            if (mesh->elem_group[e] != RS_MESH_WIRE) continue;
            const double *a = mesh->xyz + 3 * mesh->elem[2 * e], *b = mesh->xyz + 3 * mesh->elem[2 * e + 1];
            double dx[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
            m_act += s.density * RS_PI * s.wire_d * s.wire_d / 4.0 * norm3(dx);
        }
        double m_dead = 0.5 * (m->mass - m_act);
        double omega_axial = RS_PI * sqrt(k / m_act);
        double omega_c = critical_speed(m, 1.2 * omega_axial);
        double omega = 0.5 * omega_c, w2 = omega * omega;
        double l = s.free_length - s.installed_length, L = s.installed_length, z_a = -0.5 * L;
        rs_model_point pt = solve_point(m, omega, z_a);
        ck_assert_int_eq(pt.status, RS_OK);
        double ca, ch;
        int fs = rs_rotating_end_forces(k, m_act, l, z_a + inset * s.wire_d, z_a + L - inset * s.wire_d, omega,
                                        &ca, &ch);
        ck_assert(fs == RS_OK || fs == RS_LIFTOFF); /* linear: a negative force is still the solution */
        /* dead coils (centroids from each seat as above): the adjusting one pulls
         * away from its seat, the striking one presses on its seat */
        double dca = ca - k * l - m_dead * w2 * (z_a + centroid * s.wire_d);
        double dch = ch - k * l + m_dead * w2 * (z_a + L - centroid * s.wire_d);
        double ra = (pt.c_adjusting - k * l) / dca - 1.0, rh = (pt.c_striking - k * l) / dch - 1.0;
        double raw_a, raw_h, kl = rs_spring_rate_formula(&s) * l;
        rs_spring_end_forces(&s, z_a, omega, &raw_a, &raw_h);
        printf("  %3d   %6.2f   %4.1f   %16.3f   %+9.4f %%   %+9.4f %% | %+9.3f %%   %+9.3f %%\n", n_a[i],
               s.mean_d * 1e3, L / s.mean_d, omega_c / omega_axial, 100.0 * ra, 100.0 * rh,
               100.0 * ((pt.c_adjusting - k * l) / (raw_a - kl) - 1.0),
               100.0 * ((pt.c_striking - k * l) / (raw_h - kl) - 1.0));
        fflush(stdout);
        double worst = fmax(fabs(ra), fabs(rh));
        double raw = fmax(fabs((pt.c_adjusting - k * l) / (raw_a - kl) - 1.0),
                          fabs((pt.c_striking - k * l) / (raw_h - kl) - 1.0));
        ck_assert_double_lt(worst, prev);
        ck_assert_double_lt(raw, prev_raw);
        prev = worst;
        prev_raw = raw;
        rs_mesh_free(mesh);
        rs_model_free(m);
    }
    ck_assert_double_lt(prev, 1e-3);
}
END_TEST

/* ---- critical speed ------------------------------------------------------- */
START_TEST(test_critical_speed) {
    rs_spring s = rs_test_inner_spring();
    rs_model *m = build(&s, 24, NULL);
    double omega_c = rs_spring_critical_speed(&s);
    const double speeds[3] = {0.5 * omega_c, 2.0 * omega_c, 3.0 * omega_c};
    const double z_a[2] = {0.0, -0.017};
    rs_model_point pts[6];
    rs_diag *d = rs_diag_alloc();
    ck_assert_int_eq(rs_model_sweep(m, 3, speeds, 2, z_a, pts, NULL, NULL, d), RS_OK);
    ck_assert_int_eq(pts[0].status, RS_OK);
    ck_assert_int_eq(pts[1].status, RS_OK);
    for (int i = 2; i < 6; i++) {
        ck_assert_int_eq(pts[i].status, RS_CRITICAL);
        ck_assert_int_ge(pts[i].failed_dof, 0);
    }
    /* bisect the speed at which K - omega^2 G stops being positive definite */
    double lo = 0.5 * omega_c, hi = 2.0 * omega_c;
    for (int it = 0; it < 30; it++) {
        double mid = 0.5 * (lo + hi), z = 0.0;
        rs_model_point pt;
        ck_assert_int_eq(rs_model_sweep(m, 1, &mid, 1, &z, &pt, NULL, NULL, d), RS_OK);
        if (pt.status == RS_OK)
            lo = mid;
        else
            hi = mid;
    }
    double k = static_rate(m);
    printf("critical speed: FE %.1f rad/s; pi sqrt(k/m_s) = %.1f rad/s (formula k, m_s); "
           "pi sqrt(k_FE/m_FE) = %.1f rad/s\n",
           lo, omega_c, RS_PI * sqrt(k / m->mass));
    ck_assert_double_gt(lo, 0.8 * omega_c);
    ck_assert_double_lt(lo, 1.5 * omega_c);
    rs_diag_free(d);
    rs_model_free(m);
}
END_TEST

/* ---- bad input ------------------------------------------------------------ */
START_TEST(test_unrestrained) {
    rs_spring s = rs_test_inner_spring();
    rs_diag *d = rs_diag_alloc();
    rs_mesh *mesh = rs_mesh_helix(&s, 12, d);
    for (int i = 0; i < mesh->n_node; i++)
        if (mesh->node_end[i] == RS_MESH_STRIKING_END) mesh->node_end[i] = RS_MESH_WIRE;
    ck_assert_ptr_null(rs_model_build_helix(&s, mesh, d));
    ck_assert_int_eq(d->n_errors, 1);
    ck_assert_ptr_nonnull(strstr(d->text[0], "unrestrained"));
    rs_mesh_free(mesh);
    rs_diag_free(d);
}
END_TEST

static Suite *helix_suite(void) {
    Suite *s = suite_create("helix");
    TCase *tc = tcase_create("model");
    tcase_add_test(tc, test_layout);
    tcase_add_test(tc, test_rigid_modes);
    tcase_add_test(tc, test_unrestrained);
    suite_add_tcase(s, tc);
    tc = tcase_create("static");
    tcase_add_test(tc, test_static_rate_convergence);
    tcase_add_test(tc, test_static_rate_project_springs);
    tcase_add_test(tc, test_rate_per_end_form);
    tcase_add_test(tc, test_rod_theory_and_solid);
    tcase_add_test(tc, test_mesh_files);
    tcase_add_test(tc, test_seat_rotations_free);
    tcase_set_timeout(tc, 120);
    suite_add_tcase(s, tc);
    tc = tcase_create("rotating");
    tcase_add_test(tc, test_conservation);
    tcase_add_test(tc, test_symmetry);
    tcase_add_loop_test(tc, test_slender_limit, 0, 3);
    tcase_add_test(tc, test_critical_speed);
    tcase_set_timeout(tc, 120);
    suite_add_tcase(s, tc);
    return s;
}

int main(void) {
    setvbuf(stdout, NULL, _IOLBF, 0); /* tables survive a failing (forked) test */
    return rs_test_main(helix_suite());
}
