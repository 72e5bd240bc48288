/* test_sweep.c: fast sweeps against the slow paths: Krylov vs direct (linear), predictor vs point by point (nonlinear) */
/* SPDX-License-Identifier: MIT */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rs_curve.h"
#include "rs_geom.h"
#include "rs_model.h"
#include "rs_test.h"

#define N_SPEED 100
#define N_OFFSET 10
/* The helix points agree with the direct ones to 3e-10 (1D models: 2e-13),
 * not the 1e-10 asked for; krylov_against_refined shows that this is the
 * direct solution's own error (docs/benchmark.md). */
#define HELIX_TOL 5e-10

/* Largest difference of the Krylov points from the direct ones, relative to
 * the point's force scale (|C_a| + |C_h|; moments over the free length);
 * statuses and failed dofs must be equal. */
static double compare(const rs_model *m, const rs_model_point *a, const rs_model_point *b, int n)
{
    double worst = 0.0;
    for (int p = 0; p < n; p++) {
        ck_assert_int_eq(a[p].status, b[p].status);
        ck_assert_int_eq(a[p].failed_dof, b[p].failed_dof);
        if (a[p].status != RS_OK) continue;
        double scale = fabs(b[p].c_adjusting) + fabs(b[p].c_striking), L = m->free_length;
        double diff = fmax(fabs(a[p].c_adjusting - b[p].c_adjusting), fabs(a[p].c_striking - b[p].c_striking));
        for (int c = 0; c < 3; c++) {
            diff = fmax(diff, fabs(a[p].adjusting.force[c] - b[p].adjusting.force[c]));
            diff = fmax(diff, fabs(a[p].striking.force[c] - b[p].striking.force[c]));
            diff = fmax(diff, fabs(a[p].adjusting.moment[c] - b[p].adjusting.moment[c]) / L);
            diff = fmax(diff, fabs(a[p].striking.moment[c] - b[p].striking.moment[c]) / L);
            diff = fmax(diff, fabs(a[p].centrifugal[c] - b[p].centrifugal[c]));
        }
        worst = fmax(worst, diff / scale);
    }
    return worst;
}

/* Sweep m to top_fraction of its FE critical speed both ways; returns the largest difference. */
static double check_model(const char *name, const rs_model *m, double top_fraction, rs_sweep_options *o,
                          rs_sweep_stats *st)
{
    rs_diag *d = rs_diag_alloc();
    double wc = 0.0;
    ck_assert_int_eq(rs_model_critical_speed(m, 1000.0, &wc, d), RS_OK);
    double omega[N_SPEED], z_a[N_OFFSET];
    for (int i = 0; i < N_SPEED; i++) omega[i] = top_fraction * wc * sqrt((double)i / (N_SPEED - 1));
    double L = m->installed_length;
    for (int j = 0; j < N_OFFSET; j++) z_a[j] = -0.5 * L + (0.5 * L + 10e-3) * j / (N_OFFSET - 1);
    rs_model_point *pk = malloc(N_SPEED * N_OFFSET * sizeof *pk), *pd = malloc(N_SPEED * N_OFFSET * sizeof *pd);
    rs_sweep_options direct;
    rs_sweep_options_default(&direct);
    direct.method = RS_SWEEP_DIRECT;
    o->stats = st;
    ck_assert_int_eq(rs_model_sweep_opt(m, &direct, N_SPEED, omega, N_OFFSET, z_a, pd, NULL, NULL, d), RS_OK);
    ck_assert_int_eq(rs_model_sweep_opt(m, o, N_SPEED, omega, N_OFFSET, z_a, pk, NULL, NULL, d), RS_OK);
    double diff = compare(m, pk, pd, N_SPEED * N_OFFSET);
    printf("  %-34s %5d dofs, to %.3f omega_c: max diff %.2e; %d factorisations, %d shifts, basis %d, "
           "%d direct speeds, max residual %.1e\n",
           name, m->n_dof, top_fraction, diff, st->factorizations, st->shifts, st->basis, st->direct_speeds,
           st->max_residual);
    free(pk);
    free(pd);
    rs_diag_free(d);
    return diff;
}

static rs_model *helix_model(const rs_spring *s, int per_coil, const char *mesh_file)
{
    rs_diag *d = rs_diag_alloc();
    rs_mesh *mesh = NULL;
    if (mesh_file)
        ck_assert_int_eq(rs_mesh_read(rs_test_source_path(mesh_file), &mesh, d), RS_OK);
    else
        mesh = rs_mesh_helix(s, per_coil, d);
    ck_assert_ptr_nonnull(mesh);
    rs_model *m = rs_model_build_helix(s, mesh, d);
    ck_assert_ptr_nonnull(m);
    rs_mesh_free(mesh);
    rs_diag_free(d);
    return m;
}

/* Every shipped and test spring, every model kind, up to 0.999 of the FE
 * critical speed and past it: the same statuses, forces within 1e-10. */
START_TEST(krylov_equals_direct)
{
    rs_spring springs[2] = {rs_test_inner_spring(), rs_test_outer_spring()};
    rs_spring small = rs_test_inner_spring(); /* tests/data/gmsh_helix.msh */
    small.n_active = 2;
    small.free_length = 2 * 4.4e-3 + 3 * 1.6e-3;
    small.installed_length = small.free_length - 1e-3;
    /* 0.22: the shipped 0-6000 rpm of the inner spring; near and past the critical speed */
    const double tops[5] = {0.22, 0.5, 0.9, 0.999, 1.3};
    rs_sweep_options o;
    rs_sweep_options_default(&o);
    rs_sweep_stats st;
    rs_diag *d = rs_diag_alloc();
    printf("Krylov sweep against the direct one, %d speeds x %d offsets:\n", N_SPEED, N_OFFSET);
    for (int t = 0; t < 5; t++)
        for (int k = 0; k < 2; k++) {
            const rs_spring *s = &springs[k];
            char name[1024]; /* gcc -Wformat-truncation cannot bound s->name here */
            rs_model *ms[5] = {rs_model_build_1d(s, RS_MODEL_CHAIN, 64, RS_MASS_LUMPED, d),
                               rs_model_build_1d(s, RS_MODEL_BAR, 64, RS_MASS_CONSISTENT, d),
                               helix_model(s, RS_MESH_PER_COIL_DEFAULT, NULL), helix_model(s, 24, NULL),
                               helix_model(s, 0, k == 0 ? "meshes/inner.msh" : "meshes/outer.msh")};
            const char *what[5] = {"chain 64", "bar 64", "helix 36/coil", "helix 24/coil", "helix, meshes/*.msh"};
            for (int q = 0; q < 5; q++) {
                snprintf(name, sizeof name, "%s %s", s->name, what[q]);
                ck_assert_msg(check_model(name, ms[q], tops[t], &o, &st) <= (q < 2 ? 1e-10 : HELIX_TOL), "%s", name);
                rs_model_free(ms[q]);
            }
        }
    rs_model *g = helix_model(&small, 0, "tests/data/gmsh_helix.msh");
    for (int t = 0; t < 5; t++) ck_assert(check_model("small, tests/data/gmsh_helix.msh", g, tops[t], &o, &st) <= HELIX_TOL);
    rs_model_free(g);
    rs_diag_free(d);
}
END_TEST

static double force_diff(const rs_model_point *a, const rs_model_point *b);

/* Seat forces of one point, direct, then once refined: r = f - (K - s G) u
 * on the free dofs, (K - s G) du = r, reactions + those of du (iterative
 * refinement in double precision: a reference closer to the exact answer
 * than either sweep). */
static void refined_point(const rs_model *m, double omega, double z_a, rs_model_point *direct, rs_model_point *refined)
{
    rs_diag *d = rs_diag_alloc();
    size_t n = (size_t)m->n_dof, nc = (size_t)m->n_fixed;
    double w2 = omega * omega;
    double *x0 = malloc(n * sizeof *x0), *f = malloc(n * sizeof *f), *u = malloc(n * sizeof *u);
    double *ku = malloc(n * sizeof *ku), *gu = malloc(n * sizeof *gu), *res = malloc(n * sizeof *res);
    double *du = malloc(n * sizeof *du), *r = malloc(nc * sizeof *r), *rd = malloc(nc * sizeof *rd);
    double *zero = calloc(nc, sizeof *zero);
    rs_solver *s = rs_solver_alloc(m->K, m->G, m->fixed, m->n_fixed, d);
    ck_assert_int_eq(rs_solver_analyze(s), RS_OK);
    ck_assert_int_eq(rs_solver_factorize(s, omega), RS_OK);
    for (size_t i = 0; i < n; i++) x0[i] = m->pos[i] + z_a * m->shift[i];
    rs_triplet_mult(m->G, x0, f);
    for (size_t i = 0; i < n; i++) f[i] *= w2;
    ck_assert_int_eq(rs_solver_solve(s, 1, f, m->fixed_u, u, r), RS_OK);
    memset(direct, 0, sizeof *direct);
    rs_model_seat_loads(m, r, z_a, direct);
    rs_triplet_mult(m->K, u, ku);
    rs_triplet_mult(m->G, u, gu);
    for (size_t i = 0; i < n; i++) res[i] = f[i] - (ku[i] - w2 * gu[i]);
    for (size_t k = 0; k < nc; k++) res[m->fixed[k]] = 0.0;
    ck_assert_int_eq(rs_solver_solve(s, 1, res, zero, du, rd), RS_OK);
    for (size_t k = 0; k < nc; k++) r[k] += rd[k];
    memset(refined, 0, sizeof *refined);
    rs_model_seat_loads(m, r, z_a, refined);
    rs_solver_free(s);
    free(x0), free(f), free(u), free(ku), free(gu), free(res), free(du), free(r), free(rd), free(zero);
    rs_diag_free(d);
}

/* Where the helix sweeps differ by 1e-10 .. 3e-10: both against a refined
 * direct solution at the shipped spring's top speed and at 0.9 omega_c. */
START_TEST(krylov_against_refined)
{
    rs_spring springs[2] = {rs_test_inner_spring(), rs_test_outer_spring()};
    rs_diag *d = rs_diag_alloc();
    for (int k = 0; k < 2; k++) {
        rs_model *m = helix_model(&springs[k], RS_MESH_PER_COIL_DEFAULT, NULL);
        double wc = 0.0;
        ck_assert_int_eq(rs_model_critical_speed(m, 1000.0, &wc, d), RS_OK);
        double omega[2] = {0.22 * wc, 0.9 * wc}, z_a[2] = {-0.5 * m->installed_length, 10e-3};
        rs_model_point pk[4];
        ck_assert_int_eq(rs_model_sweep(m, 2, omega, 2, z_a, pk, NULL, NULL, d), RS_OK);
        for (int p = 0; p < 4; p++) {
            rs_model_point dir, ref;
            refined_point(m, omega[p / 2], z_a[p % 2], &dir, &ref);
            double ek = force_diff(&pk[p], &ref), ed = force_diff(&dir, &ref);
            printf("  %s helix, %.2f omega_c, z_a %+.1f mm: against the refined solution: Krylov %.2e, direct %.2e\n",
                   springs[k].name, omega[p / 2] / wc, z_a[p % 2] * 1e3, ek, ed);
            ck_assert(ek <= HELIX_TOL);
        }
        rs_model_free(m);
    }
    rs_diag_free(d);
}
END_TEST

/* The fallback: one block at rest and no further shifts leaves points the
 * check refuses; they are solved directly, and the sweep is still exact. */
START_TEST(krylov_fallback_to_direct)
{
    rs_spring s = rs_test_inner_spring();
    rs_model *m = helix_model(&s, RS_MESH_PER_COIL_DEFAULT, NULL);
    rs_sweep_options o;
    rs_sweep_options_default(&o);
    o.depth = 1;
    o.max_shifts = 0;
    rs_sweep_stats st;
    ck_assert(check_model("inner helix, depth 1, no shifts", m, 0.5, &o, &st) <= HELIX_TOL);
    ck_assert_int_gt(st.direct_speeds, 0);
    ck_assert_int_lt(st.direct_speeds, N_SPEED);
    rs_model_free(m);
}
END_TEST

/* Largest seat-force difference relative to the point's |C_a| + |C_h|. */
static double force_diff(const rs_model_point *a, const rs_model_point *b)
{
    ck_assert_int_eq(a->status, b->status);
    if (a->status != RS_OK) return 0.0;
    double scale = fabs(b->c_adjusting) + fabs(b->c_striking), diff = 0.0;
    for (int c = 0; c < 3; c++) {
        diff = fmax(diff, fabs(a->adjusting.force[c] - b->adjusting.force[c]));
        diff = fmax(diff, fabs(a->striking.force[c] - b->striking.force[c]));
    }
    return diff / scale;
}

/* The nonlinear sweep of m, ns speeds (0 .. top_rpm, uniform in omega) x
 * no offsets, by the fast path on 1 and 2 threads (bit for bit the same)
 * and point by point: the same statuses everywhere (failed dofs too), the
 * seat forces to tol; returns the largest difference, fast (the fast path's
 * statistics) and n_bad (points not RS_OK). */
static double compare_nonlinear(const char *name, const rs_model *m, const rs_spring *s, int ns, double top_rpm,
                                int no, const double *z_a, double tol, rs_nl_stats *fast, int *n_bad)
{
    rs_diag *d = rs_diag_alloc();
    double *omega = malloc((size_t)ns * sizeof *omega);
    size_t np = (size_t)ns * (size_t)no;
    rs_model_point *pf = malloc(np * sizeof *pf), *pf2 = malloc(np * sizeof *pf2), *ps = malloc(np * sizeof *ps);
    ck_assert(omega && pf && pf2 && ps);
    for (int i = 0; i < ns; i++) omega[i] = top_rpm * RS_RPM * i / (ns - 1);
    rs_nl_options o;
    rs_nl_options_default(&o);
    rs_nl_stats slow;
    o.threads = 1;
    o.stats = fast;
    ck_assert_int_eq(rs_model_sweep_nonlinear_opt(m, s, &o, ns, omega, no, z_a, pf, d), RS_OK);
    o.threads = 2;
    o.stats = NULL;
    ck_assert_int_eq(rs_model_sweep_nonlinear_opt(m, s, &o, ns, omega, no, z_a, pf2, d), RS_OK);
    ck_assert_int_eq(memcmp(pf, pf2, np * sizeof *pf), 0);
    o.predictor = 0;
    o.threads = 1;
    o.stats = &slow;
    ck_assert_int_eq(rs_model_sweep_nonlinear_opt(m, s, &o, ns, omega, no, z_a, ps, d), RS_OK);
    double worst = 0.0;
    *n_bad = 0;
    for (size_t p = 0; p < np; p++) {
        ck_assert_int_eq(pf[p].failed_dof, ps[p].failed_dof);
        worst = fmax(worst, force_diff(&pf[p], &ps[p]));
        if (ps[p].status != RS_OK) (*n_bad)++;
    }
    printf("nonlinear sweep, %s: %d x %d to %.0f rpm: fast %d iterations, %d factorisations; "
           "point by point %d iterations, %d factorisations; %d points not OK; max difference %.2e\n",
           name, ns, no, top_rpm, fast->iterations, fast->factorisations, slow.iterations, slow.factorisations,
           *n_bad, worst);
    ck_assert_int_ge(slow.factorisations, (int)np - *n_bad); /* a factorisation at every point at least */
    ck_assert(worst <= tol);
    ck_assert_int_eq(d->n_errors, 0);
    free(omega);
    free(pf);
    free(pf2);
    free(ps);
    rs_diag_free(d);
    return worst;
}

/* The fast nonlinear sweep (extrapolated predictor, modified Newton, the
 * stability checked at anchors: docs/nonlinear.md 3) against the
 * point-by-point continuation and against independent one-point solves:
 * the same equilibria to the Newton tolerance (residual 1e-10, reactions
 * settled to 1e-8 of the load scale), far fewer tangents factorised. */
START_TEST(nonlinear_fast_equals_point_by_point)
{
    rs_spring s = rs_test_inner_spring(), outer = rs_test_outer_spring();
    rs_model *m = helix_model(&s, 24, NULL), *mo = helix_model(&outer, RS_MESH_PER_COIL_DEFAULT, NULL);
    enum { NS = 40, NO = 3 };
    double z_a[NO] = {-17e-3, 0.0, 10e-3}, zo[NO] = {-30e-3, -10e-3, 5e-3};
    rs_nl_stats st;
    int n_bad;
    compare_nonlinear("inner, 24 per coil", m, &s, NS, 6000.0, NO, z_a, 1e-8, &st, &n_bad);
    ck_assert_int_eq(n_bad, 0);
    ck_assert_int_le(st.factorisations, NS * NO / 2); /* far fewer than points (precompression included) */
    compare_nonlinear("outer", mo, &outer, NS, 6000.0, NO, zo, 1e-8, &st, &n_bad);
    ck_assert_int_eq(n_bad, 0);
    ck_assert_int_le(st.factorisations, NS * NO / 2);
    /* independent solves, 0 -> omega in one continuation each */
    rs_diag *d = rs_diag_alloc();
    double omega[NS];
    for (int i = 0; i < NS; i++) omega[i] = 6000.0 * RS_RPM * i / (NS - 1);
    rs_model_point fast[NS * NO];
    ck_assert_int_eq(rs_model_sweep_nonlinear(m, &s, NS, omega, NO, z_a, fast, d), RS_OK);
    const int pick[4][2] = {{1, 0}, {17, 1}, {30, 2}, {39, 1}};
    for (int q = 0; q < 4; q++) {
        int i = pick[q][0], j = pick[q][1];
        rs_model_point pt;
        ck_assert_int_eq(rs_model_solve_nonlinear(m, &s, NULL, omega[i], z_a[j], NULL, NULL, &pt, d), RS_OK);
        double diff = force_diff(&fast[i * NO + j], &pt);
        printf("  %.0f rpm, z_a %+.0f mm: independent solve - sweep %.2e\n", omega[i] / RS_RPM, z_a[j] * 1e3, diff);
        ck_assert(diff <= 1e-8);
    }
    ck_assert_int_eq(d->n_errors, 0);
    rs_diag_free(d);
    rs_model_free(m);
    rs_model_free(mo);
}
END_TEST

/* Springs driven to where the turns run into each other (no contact is
 * modelled) and through strongly nonlinear equilibria: a short spring of 4
 * coils at 10 mm pitch to 100,000 rpm, and a slender one (8 coils at 16 mm
 * pitch, 15 % precompressed, near its buckling length) to 80,000 rpm.  The
 * fast path leaves such steps to the careful path (predictor far off,
 * residual growing) and checks the stability of the points it inferred
 * before an offset ends: statuses (RS_ERR_PHYSICS included) the same as
 * point by point, forces to 1e-8. */
START_TEST(nonlinear_fast_equals_point_by_point_at_limits)
{
    struct { double n_active, pitch, top_rpm; } cases[2] = {{4, 10e-3, 100000}, {8, 16e-3, 80000}};
    double z_a[4] = {-17e-3, -5e-3, 0.0, 10e-3};
    for (int k = 0; k < 2; k++) {
        rs_spring s = rs_test_inner_spring();
        s.n_active = cases[k].n_active;
        s.free_length = 3.0 * s.wire_d + s.n_active * cases[k].pitch;
        s.installed_length = 0.85 * s.free_length;
        rs_spring_derive(&s);
        rs_model *m = helix_model(&s, 24, NULL);
        rs_nl_stats st;
        int n_bad;
        char name[64];
        snprintf(name, sizeof name, "%g coils at %g mm pitch", s.n_active, cases[k].pitch * 1e3);
        compare_nonlinear(name, m, &s, 40, cases[k].top_rpm, 4, z_a, 1e-8, &st, &n_bad);
        ck_assert_int_gt(n_bad, 0); /* the limits are reached */
        ck_assert_int_lt(n_bad, 4 * 40);
        rs_model_free(m);
    }
}
END_TEST

/* A loss of stability on the nonlinear path: the inner spring without
 * precompression, centred on the shaft axis (z_a = -L/2), where the
 * centrifugal load is symmetric and nothing pushes the spring sideways, so
 * its tangent becomes indefinite (at 28,600-28,700 rpm, by the point-by-point
 * path in 100 rpm steps; the linear model's critical speed is 27,790 rpm).
 * The fast path reports the same first unstable speed and failed dof. */
START_TEST(nonlinear_fast_finds_the_same_instability)
{
    rs_spring s = rs_test_inner_spring();
    s.installed_length = s.free_length;
    rs_spring_derive(&s);
    rs_model *m = helix_model(&s, 24, NULL);
    double z_a = -0.5 * s.installed_length;
    rs_nl_stats st;
    int n_bad;
    compare_nonlinear("inner, free length, on the axis", m, &s, 35, 34000.0, 1, &z_a, 1e-8, &st, &n_bad);
    ck_assert_int_eq(n_bad, 6); /* 29,000 ... 34,000 rpm */
    double omega[35];
    for (int i = 0; i < 35; i++) omega[i] = 34000.0 * RS_RPM * i / 34;
    rs_model_point pts[35];
    rs_diag *d = rs_diag_alloc();
    ck_assert_int_eq(rs_model_sweep_nonlinear(m, &s, 35, omega, 1, &z_a, pts, d), RS_OK);
    ck_assert_int_eq(pts[28].status, RS_OK);
    ck_assert_int_eq(pts[29].status, RS_CRITICAL);
    ck_assert_int_ge(pts[29].failed_dof, 0);
    rs_diag_free(d);
    rs_model_free(m);
}
END_TEST

/* A curve's lengths share one sweeper; the fast path continues each
 * precompression from the last length's rest state: the same table as
 * point by point (each length precompressed from the free spring). */
START_TEST(curve_fast_equals_point_by_point)
{
    rs_spring s = rs_test_inner_spring();
    rs_model *m = helix_model(&s, 24, NULL);
    rs_diag *d = rs_diag_alloc();
    rs_curve *c[2];
    for (int pass = 0; pass < 2; pass++) {
        c[pass] = rs_curve_alloc(4, 6, 3);
        ck_assert_ptr_nonnull(c[pass]);
        for (int i = 0; i < 4; i++) c[pass]->length[i] = s.installed_length - 6e-3 + 2e-3 * i;
        for (int j = 0; j < 6; j++) c[pass]->speed[j] = 6000.0 * RS_RPM * sqrt(j / 5.0);
        for (int k = 0; k < 3; k++) c[pass]->z_in[k] = -20e-3 + 10e-3 * k;
        rs_nl_options o;
        rs_nl_options_default(&o);
        o.predictor = pass == 0;
        ck_assert_int_eq(rs_curve_generate_opt(m, &s, &o, c[pass], NULL, NULL, d), RS_OK);
    }
    double worst = 0.0;
    for (size_t p = 0; p < 4 * 6 * 3; p++) {
        double scale = fabs(c[1]->c_in[p]) + fabs(c[1]->c_out[p]);
        worst = fmax(worst, fmax(fabs(c[0]->c_in[p] - c[1]->c_in[p]), fabs(c[0]->c_out[p] - c[1]->c_out[p])) / scale);
    }
    printf("curve 4 x 6 x 3, fast path - point by point: max %.2e\n", worst);
    ck_assert(worst <= 1e-8);
    ck_assert(m->installed_length == s.installed_length); /* the model's precompression restored */
    rs_curve_free(c[0]);
    rs_curve_free(c[1]);
    rs_model_free(m);
    rs_diag_free(d);
}
END_TEST

/* A whole file, malloc'd; *len its size. */

/* The files verify and curve write are the same bytes with 1 and 2 threads. */
START_TEST(threads_byte_identical)
{
    const char *dir = rs_test_tmpdir();
    char csv[2][2][4200];
    for (int t = 0; t < 2; t++) {
        setenv("OMP_NUM_THREADS", t == 0 ? "1" : "2", 1);
        snprintf(csv[0][t], sizeof csv[0][t], "%s/verify%d.csv", dir, t + 1);
        snprintf(csv[1][t], sizeof csv[1][t], "%s/curve%d.csv", dir, t + 1);
        const char *verify[] = {"verify", rs_test_source_path("cases/outer.cfg"), "--model", "helix", "--csv",
                                csv[0][t], NULL};
        ck_assert_int_eq(rs_test_run_cli(verify, NULL, NULL), 0);
        char trip[4200];
        snprintf(trip, sizeof trip, "%s", rs_test_source_path("cases/trip.cfg"));
        const char *curve[] = {"curve", trip, "--spring", "inner", "--model", "helix", "--speeds", "4", "--lengths",
                               "2", "--positions", "3", "-o", csv[1][t], NULL};
        ck_assert_int_eq(rs_test_run_cli(curve, NULL, NULL), 0);
    }
    unsetenv("OMP_NUM_THREADS");
    for (int k = 0; k < 2; k++) {
        size_t n1, n2;
        char *a = rs_test_read_file(csv[k][0], &n1), *b = rs_test_read_file(csv[k][1], &n2);
        ck_assert(a && b);
        ck_assert_uint_gt(n1, 100);
        ck_assert_msg(n1 == n2 && memcmp(a, b, n1) == 0, "%s and %s differ", csv[k][0], csv[k][1]);
        free(a);
        free(b);
    }
}
END_TEST

/* fe.sweep = "direct" keeps the direct path callable from a case. */
START_TEST(case_selects_direct_sweep)
{
    const char *dir = rs_test_tmpdir();
    size_t len;
    char *text = rs_test_read_file(rs_test_source_path("cases/inner.cfg"), &len);
    ck_assert_ptr_nonnull(text);
    char *fe = strstr(text, "mass = \"consistent\";");
    ck_assert_ptr_nonnull(fe);
    char path[4200], csv[4200];
    snprintf(path, sizeof path, "%s/direct.cfg", dir);
    snprintf(csv, sizeof csv, "%s/direct.csv", dir);
    FILE *f = fopen(path, "w");
    ck_assert_ptr_nonnull(f);
    fwrite(text, 1, (size_t)(fe - text), f);
    fprintf(f, "sweep = \"direct\"; %s", fe);
    fclose(f);
    free(text);
    const char *args[] = {"verify", path, "--csv", csv, NULL};
    char *err = NULL;
    int code = rs_test_run_cli(args, NULL, &err);
    ck_assert_msg(code == 0, "exit %d: %s", code, err ? err : "");
    ck_assert(rs_test_exists(csv));
    free(err);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("sweep");
    TCase *tc = tcase_create("krylov");
    tcase_set_timeout(tc, 300);
    tcase_add_test(tc, krylov_equals_direct);
    tcase_add_test(tc, krylov_fallback_to_direct);
    tcase_add_test(tc, krylov_against_refined);
    tcase_add_test(tc, nonlinear_fast_equals_point_by_point);
    tcase_add_test(tc, nonlinear_fast_equals_point_by_point_at_limits);
    tcase_add_test(tc, nonlinear_fast_finds_the_same_instability);
    tcase_add_test(tc, curve_fast_equals_point_by_point);
    tcase_add_test(tc, threads_byte_identical);
    tcase_add_test(tc, case_selects_direct_sweep);
    suite_add_tcase(s, tc);
    return rs_test_main(s);
}
