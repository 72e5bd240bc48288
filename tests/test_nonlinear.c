/* test_nonlinear.c: corotational beam and Newton continuation: patch tests, elastica, linear limit, conservation */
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

static rs_spring steel_wire(double d) {
    rs_spring s = {0};
    snprintf(s.name, sizeof s.name, "wire");
    s.wire_d = d;
    s.mean_d = 12e-3;
    s.youngs = 206e9;
    s.poisson = 0.3;
    s.density = 7850;
    return s;
}

static void print_diag(const rs_diag *d) {
    for (int i = 0; i < d->n; i++) fprintf(stderr, "  diag: %s\n", d->text[i]);
}

static void rotation(const double th[3], double r[9]) {
    double a = sqrt(th[0] * th[0] + th[1] * th[1] + th[2] * th[2]);
    double e[3] = {0, 0, 0};
    if (a > 0)
        for (int i = 0; i < 3; i++) e[i] = th[i] / a;
    double c = cos(a), s = sin(a);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            double sk = 0.0;
            if (i == 0 && j == 1) sk = -e[2];
            if (i == 0 && j == 2) sk = e[1];
            if (i == 1 && j == 0) sk = e[2];
            if (i == 1 && j == 2) sk = -e[0];
            if (i == 2 && j == 0) sk = -e[1];
            if (i == 2 && j == 1) sk = e[0];
            r[3 * i + j] = (i == j ? c : 0.0) + s * sk + (1.0 - c) * e[i] * e[j];
        }
}

static void mul3(const double a[9], const double b[9], double c[9]) {
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            c[3 * i + j] = 0;
            for (int k = 0; k < 3; k++) c[3 * i + j] += a[3 * i + k] * b[3 * k + j];
        }
}

/* ---- element: rigid motion gives no force ---------------------------------- */
START_TEST(test_rigid_motion) {
    rs_section sec;
    rs_section_circle(1.6e-3, 206e9, 0.3, 7850, &sec);
    const double X1[3] = {0.001, -0.002, 0.003}, X2[3] = {0.0052, 0.0011, 0.0049}, ref[3] = {0.3, -1, 0.2};
    double t0[9];
    double len = rs_beam_frame(X1, X2, ref, t0);
    ck_assert_double_gt(len, 0);
    /* rigid rotations up to 3 rad about skew axes, plus a translation */
    const double axes[3][3] = {{0.2, 0.5, -0.1}, {-1.1, 0.7, 0.9}, {0.0, 0.0, 3.0}};
    double fmax_all = 0.0;
    for (int c = 0; c < 3; c++) {
        double q[9];
        rotation(axes[c], q);
        const double shift[3] = {0.01, -0.02, 0.005};
        double u1[3], u2[3], y1[3], y2[3];
        for (int i = 0; i < 3; i++) {
            y1[i] = y2[i] = shift[i];
            for (int j = 0; j < 3; j++) y1[i] += q[3 * i + j] * X1[j], y2[i] += q[3 * i + j] * X2[j];
            u1[i] = y1[i] - X1[i];
            u2[i] = y2[i] - X2[i];
        }
        double f[12], k[144], e[9];
        for (int i = 0; i < 9; i++) e[i] = q[i] - (i % 4 == 0 ? 1.0 : 0.0);
        ck_assert_int_eq(rs_corot_beam(&sec, X1, X2, t0, u1, u2, e, e, f, k), RS_OK);
        for (int i = 0; i < 12; i++) fmax_all = fmax(fmax_all, fabs(f[i]));
    }
    /* scale: EA times the round-off of a length, 1e-16 of a 5 mm chord */
    double scale = sec.youngs * sec.area * 1e-16 / len * 100;
    printf("rigid motion: max |f| = %.3g N (scale %.3g)\n", fmax_all, scale);
    ck_assert_double_le(fmax_all, scale);
}
END_TEST

/* ---- element: tangent against central differences ------------------------- */
/* rs_corot_beam with full rotation matrices (it takes R - I) */
static int corot_r(const rs_section *sec, const double X1[3], const double X2[3], const double t0[9],
                   const double u1[3], const double u2[3], const double R1[9], const double R2[9], double f[12],
                   double k[144]) {
    double e1[9], e2[9];
    for (int i = 0; i < 9; i++) {
        e1[i] = R1[i] - (i % 4 == 0 ? 1.0 : 0.0);
        e2[i] = R2[i] - (i % 4 == 0 ? 1.0 : 0.0);
    }
    return rs_corot_beam(sec, X1, X2, t0, u1, u2, e1, e2, f, k);
}

static void perturb(const double u1[3], const double u2[3], const double R1[9], const double R2[9], int dof, double h,
                    double pu1[3], double pu2[3], double pR1[9], double pR2[9]) {
    memcpy(pu1, u1, 3 * sizeof *u1);
    memcpy(pu2, u2, 3 * sizeof *u2);
    memcpy(pR1, R1, 9 * sizeof *R1);
    memcpy(pR2, R2, 9 * sizeof *R2);
    int node = dof / 6, c = dof % 6;
    if (c < 3) {
        (node ? pu2 : pu1)[c] += h;
    } else {
        double th[3] = {0, 0, 0}, q[9];
        th[c - 3] = h;
        rotation(th, q);
        mul3(q, node ? R2 : R1, node ? pR2 : pR1); /* spatial spin: R <- exp(S) R */
    }
}

static double tangent_error(const double th1[3], const double th2[3], double stretch) {
    rs_section sec;
    rs_section_circle(1.6e-3, 206e9, 0.3, 7850, &sec);
    const double X1[3] = {0.0, 0.0, 0.0}, X2[3] = {0.004, 0.0012, 0.0007}, ref[3] = {0.0, 1.0, 0.3};
    double t0[9];
    rs_beam_frame(X1, X2, ref, t0);
    double q[9], R1[9], R2[9], a[9];
    const double big[3] = {0.4, -0.9, 0.6};
    rotation(big, q); /* a large rigid rotation on top of the deformation */
    rotation(th1, a);
    mul3(q, a, R1);
    rotation(th2, a);
    mul3(q, a, R2);
    double u1[3] = {1e-4, -2e-4, 3e-4}, u2[3];
    for (int i = 0; i < 3; i++) {
        double y2 = 0.0;
        for (int j = 0; j < 3; j++) y2 += q[3 * i + j] * (X2[j] - X1[j]) * stretch;
        u2[i] = X1[i] + u1[i] + y2 + (i == 1 ? 3e-4 : 0.0) - X2[i];
    }
    double f[12], k[144];
    ck_assert_int_eq(corot_r(&sec, X1, X2, t0, u1, u2, R1, R2, f, k), RS_OK);
    double worst = 0.0;
    for (int j = 0; j < 12; j++) {
        double h = j % 6 < 3 ? 1e-8 : 1e-6;
        double fp[12], fm[12], pu1[3], pu2[3], pR1[9], pR2[9];
        perturb(u1, u2, R1, R2, j, h, pu1, pu2, pR1, pR2);
        corot_r(&sec, X1, X2, t0, pu1, pu2, pR1, pR2, fp, NULL);
        perturb(u1, u2, R1, R2, j, -h, pu1, pu2, pR1, pR2);
        corot_r(&sec, X1, X2, t0, pu1, pu2, pR1, pR2, fm, NULL);
        double cn = 0.0, en = 0.0;
        for (int i = 0; i < 12; i++) {
            double fd = (fp[i] - fm[i]) / (2 * h);
            double scale_i = i % 6 < 3 ? 1.0 : 1.0 / 0.004; /* moments over the element length */
            cn = fmax(cn, fabs(k[12 * i + j]) * scale_i);
            en = fmax(en, fabs(fd - k[12 * i + j]) * scale_i);
        }
        worst = fmax(worst, en / cn);
    }
    return worst;
}

START_TEST(test_tangent_fd) {
    const double small1[3] = {2e-3, -1e-3, 3e-3}, small2[3] = {-1e-3, 2e-3, 1e-3};
    const double large1[3] = {0.3, -0.2, 0.25}, large2[3] = {-0.15, 0.35, -0.3};
    double e_small = tangent_error(small1, small2, 1.001);
    double e_large = tangent_error(large1, large2, 0.98);
    printf("tangent vs central differences: small local rotations %.3g, large (0.4 rad) %.3g\n", e_small, e_large);
    /* central differences: truncation h^2 f''' and round-off eps |f| / h
     * give about 1e-10 of the column for these steps; a missing term of the
     * tangent shows as 1e-5 or more */
    ck_assert_double_le(e_small, 1e-8);
    ck_assert_double_le(e_large, 1e-8);
}
END_TEST

/* ---- a straight cantilever model along x ---------------------------------- */
static rs_model *cantilever(const rs_spring *s, double length, int n_elem) {
    rs_model *m = rs_model_alloc(RS_MODEL_HELIX, n_elem + 1, 6, 6, (size_t)n_elem * 78);
    ck_assert_ptr_nonnull(m);
    rs_section sec; /* the section the nonlinear solver uses for s's wire */
    rs_section_coiled_wire(s->wire_d, s->mean_d, s->youngs, s->poisson, s->density, &sec);
    for (int i = 0; i <= n_elem; i++) {
        m->node_xyz[3 * i] = length * i / n_elem;
        m->pos[6 * i + 1] = 0.0;
        m->pos[6 * i + 2] = 0.0;
        m->shift[6 * i + 2] = 1.0;
    }
    for (int e = 0; e < n_elem; e++) {
        double ref[3], ke[144], ge[144];
        rs_model_beam_reference(m, e, e + 1, ref);
        double len = rs_beam_stiffness(&sec, m->node_xyz + 3 * e, m->node_xyz + 3 * e + 3, ref, ke);
        int dof[12];
        for (int c = 0; c < 6; c++) dof[c] = 6 * e + c, dof[6 + c] = 6 * e + 6 + c;
        ck_assert_int_eq(rs_triplet_add_block(m->K, 12, dof, ke), RS_OK);
        rs_beam_spin_softening(&sec, len, ge);
        ck_assert_int_eq(rs_triplet_add_block(m->G, 12, dof, ge), RS_OK);
    }
    for (int c = 0; c < 6; c++) {
        m->fixed[c] = c;
        m->fixed_u[c] = 0.0;
        m->fixed_end[c] = RS_END_ADJUSTING;
    }
    m->mass = sec.density * sec.area * length;
    m->free_length = m->installed_length = length;
    return m;
}

/* Inextensible elastica of a cantilever with a dead tip load P perpendicular
 * to it: EI theta'' = -P cos(theta), theta(0) = 0, theta'(L) = 0, shooting
 * on theta'(0) with RK4 (4000 steps, error ~1e-13). */
static void elastica(double k2, double *x_tip, double *y_tip, double *th_tip) {
    /* unit length and EI: theta'' = -k2 cos(theta), k2 = P L^2 / EI */
    double lo = 0.0, hi = k2;
    const int n = 4000;
    double h = 1.0 / n;
    for (int iter = 0; iter < 200; iter++) {
        double c0 = 0.5 * (lo + hi), th = 0.0, w = c0, x = 0.0, y = 0.0;
        for (int i = 0; i < n; i++) {
            /* state (theta, theta', x, y); x' = cos theta, y' = sin theta */
            double k1t = w, k1w = -k2 * cos(th), k1x = cos(th), k1y = sin(th);
            double t2 = th + 0.5 * h * k1t, w2 = w + 0.5 * h * k1w;
            double k2t = w2, k2w = -k2 * cos(t2), k2x = cos(t2), k2y = sin(t2);
            double t3 = th + 0.5 * h * k2t, w3 = w + 0.5 * h * k2w;
            double k3t = w3, k3w = -k2 * cos(t3), k3x = cos(t3), k3y = sin(t3);
            double t4 = th + h * k3t, w4 = w + h * k3w;
            double k4t = w4, k4w = -k2 * cos(t4), k4x = cos(t4), k4y = sin(t4);
            th += h / 6 * (k1t + 2 * k2t + 2 * k3t + k4t);
            w += h / 6 * (k1w + 2 * k2w + 2 * k3w + k4w);
            x += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
            y += h / 6 * (k1y + 2 * k2y + 2 * k3y + k4y);
        }
        if (w > 0) /* curvature left at the tip: started too curved */
            hi = c0;
        else
            lo = c0;
        *x_tip = x;
        *y_tip = y;
        *th_tip = th;
    }
}

typedef struct {
    int n;
    double res[64];
} iter_log;

static void log_iter(void *ctx, int stage, double load, int iter, double rf, double rm) {
    iter_log *lg = ctx;
    if (getenv("RS_NL_TRACE")) printf("    stage %d load %.6g iter %d: %.3e %.3e\n", stage, load, iter, rf, rm);
    if (iter == 0) lg->n = 0;
    if (lg->n < 64) lg->res[lg->n++] = fmax(rf, rm);
}

static void solve_cantilever(int n_elem, double k2, double *x, double *y, double *th) {
    rs_spring s = steel_wire(1e-3);
    double length = 1.0; /* L/d = 1000: shear and stretch below 1e-6 */
    rs_model *m = cantilever(&s, length, n_elem);
    rs_section sec;
    rs_section_circle(s.wire_d, s.youngs, s.poisson, s.density, &sec);
    double P = k2 * sec.youngs * sec.inertia / (length * length);
    double *f = calloc((size_t)m->n_dof, sizeof *f), *u = calloc((size_t)m->n_dof, sizeof *u);
    f[6 * n_elem + 1] = P; /* +y at the tip */
    rs_diag *d = rs_diag_alloc();
    rs_nl_options opt;
    rs_nl_options_default(&opt);
    opt.load_steps = 8;
    iter_log lg = {0};
    opt.monitor = log_iter;
    opt.ctx = &lg;
    rs_model_point pt;
    int st = rs_model_solve_nonlinear(m, &s, &opt, 0.0, 0.0, f, u, &pt, d);
    if (st != RS_OK || pt.status != RS_OK) print_diag(d);
    ck_assert_int_eq(st, RS_OK);
    ck_assert_int_eq(pt.status, RS_OK);
    /* the clamp carries the load: reaction -P in y on the structure */
    ck_assert_rel(pt.adjusting.force[1], P, 1e-9);
    *x = (length + u[6 * n_elem]) / length;
    *y = u[6 * n_elem + 1] / length;
    *th = u[6 * n_elem + 5];
    rs_diag_free(d);
    free(f);
    free(u);
    rs_model_free(m);
}

START_TEST(test_elastica) {
    const double k2 = 3.0; /* P L^2 / EI: tip rotation about 1 rad */
    double xe, ye, the;
    elastica(k2, &xe, &ye, &the);
    printf("elastica P L^2/EI = %g: x/L = %.8f, y/L = %.8f, tip rotation %.8f rad\n", k2, xe, ye, the);
    const int ns[4] = {8, 16, 32, 64};
    double err[4];
    printf("  elements   x/L          y/L          rotation     |error| (max of the three)   ratio\n");
    for (int i = 0; i < 4; i++) {
        double x, y, th;
        solve_cantilever(ns[i], k2, &x, &y, &th);
        err[i] = fmax(fabs(x - xe), fmax(fabs(y - ye), fabs(th - the)));
        printf("  %8d   %.8f   %.8f   %.8f   %.3e", ns[i], x, y, th, err[i]);
        if (i > 0) printf("                  %.3f", err[i - 1] / err[i]);
        printf("\n");
    }
    /* second order: error ratio about 4 per halving; 64 elements within 1e-4 */
    ck_assert_double_lt(err[3], 1e-4);
    ck_assert_double_gt(err[2] / err[3], 3.5);
    ck_assert_double_lt(err[2] / err[3], 4.5);
}
END_TEST

/* Loss of positive definiteness: a cantilever under an axial dead load
 * stays straight (the Newton path has no imperfection), but past Euler's
 * P_E = pi^2 EI / (4 L^2) its tangent is indefinite: RS_CRITICAL; below it,
 * an equilibrium. */
static int euler_point(double load_factor) {
    rs_spring s = steel_wire(1e-3);
    rs_model *m = cantilever(&s, 1.0, 16);
    rs_section sec;
    rs_section_circle(s.wire_d, s.youngs, s.poisson, s.density, &sec);
    double pe = RS_PI * RS_PI * sec.youngs * sec.inertia / 4.0;
    double *f = calloc((size_t)m->n_dof, sizeof *f);
    f[6 * 16] = -load_factor * pe; /* compressive, along the beam */
    rs_diag *d = rs_diag_alloc();
    rs_model_point pt;
    ck_assert_int_eq(rs_model_solve_nonlinear(m, &s, NULL, 0.0, 0.0, f, NULL, &pt, d), RS_OK);
    rs_diag_free(d);
    free(f);
    rs_model_free(m);
    return pt.status;
}

START_TEST(test_euler_buckling) {
    ck_assert_int_eq(euler_point(0.95), RS_OK);
    ck_assert_int_eq(euler_point(1.05), RS_CRITICAL);
}
END_TEST

/* ---- the helix ------------------------------------------------------------- */
static rs_model *build(const rs_spring *s, int per_coil) {
    rs_diag *d = rs_diag_alloc();
    rs_mesh *mesh = rs_mesh_helix(s, per_coil, d);
    rs_model *m = mesh ? rs_model_build_helix(s, mesh, d) : NULL;
    if (!m) print_diag(d);
    ck_assert_ptr_nonnull(m);
    rs_mesh_free(mesh);
    rs_diag_free(d);
    return m;
}

static double rel_diff(double a, double b) { return fabs(a - b) / fmax(fabs(a), fabs(b)); }

/* Vanishing precompression and speed: the nonlinear terms are of relative
 * order u / D, so a precompression of 1e-9 L_0 must give the linear seat
 * forces to 1e-8 (measured ~1e-9), at rest and spinning. */
START_TEST(test_linear_limit) {
    rs_spring s = rs_test_inner_spring();
    rs_model *m = build(&s, 24);
    double l = 1e-9 * s.free_length;
    rs_model_set_precompression(m, l);
    double omega[2] = {0.0, 1e-1}; /* 1e-1 rad/s: centrifugal displacement ~1e-10 m */
    double z_a[2] = {-17e-3, 5e-3};
    rs_model_point lin[4], nl[4];
    rs_diag *d = rs_diag_alloc();
    ck_assert_int_eq(rs_model_sweep(m, 2, omega, 2, z_a, lin, NULL, NULL, d), RS_OK);
    iter_log lg = {0};
    rs_nl_options opt;
    rs_nl_options_default(&opt);
    opt.monitor = log_iter;
    opt.ctx = &lg;
    int st = rs_model_sweep_nonlinear_opt(m, &s, &opt, 2, omega, 2, z_a, nl, d);
    if (st != RS_OK) print_diag(d);
    ck_assert_int_eq(st, RS_OK);
    double worst = 0.0;
    for (int i = 0; i < 4; i++) {
        ck_assert_int_eq(nl[i].status, RS_OK);
        double ea = rel_diff(nl[i].c_adjusting, lin[i].c_adjusting), eh = rel_diff(nl[i].c_striking, lin[i].c_striking);
        double ec = fabs(nl[i].centrifugal[2] - lin[i].centrifugal[2]) / fmax(fabs(lin[i].centrifugal[2]), 1e-300);
        printf("linear limit omega %.1f rad/s z_a %+.0f mm: C_a %.3e vs %.3e (%.2e), C_h (%.2e), centrifugal (%.2e)\n",
               nl[i].omega, nl[i].z_a * 1e3, nl[i].c_adjusting, lin[i].c_adjusting, ea, eh,
               lin[i].omega > 0 ? ec : 0.0);
        worst = fmax(worst, fmax(ea, eh));
    }
    ck_assert_double_le(worst, 1e-8);
    rs_diag_free(d);
    rs_model_free(m);
}
END_TEST

/* Conservation: at the full precompression and 6000 rpm the seats carry the
 * centrifugal load of the deformed spring, sum(seat forces) = F_c, to 1e-9. */
START_TEST(test_conservation) {
    rs_spring s = rs_test_inner_spring();
    rs_model *m = build(&s, 24);
    double omega[2] = {3300 * RS_RPM, 6000 * RS_RPM}, z_a[3] = {-17e-3, 0.0, 10e-3};
    rs_model_point nl[6];
    rs_diag *d = rs_diag_alloc();
    int st = rs_model_sweep_nonlinear(m, &s, 2, omega, 3, z_a, nl, d);
    if (st != RS_OK) print_diag(d);
    ck_assert_int_eq(st, RS_OK);
    double worst = 0.0;
    for (int i = 0; i < 6; i++) {
        ck_assert_int_eq(nl[i].status, RS_OK);
        double scale = fabs(nl[i].c_adjusting) + fabs(nl[i].c_striking);
        for (int c = 0; c < 3; c++) {
            /* the spring's loads on the seats sum to its centrifugal load */
            double sum = nl[i].adjusting.force[c] + nl[i].striking.force[c] - nl[i].centrifugal[c];
            worst = fmax(worst, fabs(sum) / scale);
        }
    }
    printf("conservation: worst |sum of seat forces - centrifugal| / seat load = %.3g\n", worst);
    ck_assert_double_le(worst, 1e-9);
    rs_diag_free(d);
    rs_model_free(m);
}
END_TEST

/* Newton converges quadratically: the residuals of the last speed step. */
START_TEST(test_quadratic) {
    rs_spring s = rs_test_inner_spring();
    rs_model *m = build(&s, 24);
    iter_log lg = {0};
    rs_nl_options opt;
    rs_nl_options_default(&opt);
    opt.monitor = log_iter;
    opt.ctx = &lg;
    rs_model_point pt;
    rs_diag *d = rs_diag_alloc();
    ck_assert_int_eq(rs_model_solve_nonlinear(m, &s, &opt, 6000 * RS_RPM, 0.0, NULL, NULL, &pt, d), RS_OK);
    ck_assert_int_eq(pt.status, RS_OK);
    printf("Newton residuals of the step to 6000 rpm (relative to the load):");
    for (int i = 0; i < lg.n; i++) printf(" %.2e", lg.res[i]);
    printf("\n");
    ck_assert_int_ge(lg.n, 3);
    /* quadratic: each residual above the round-off floor (about 1e-11 of
     * the load here) is at most C r_prev^2 once r_prev < 1e-2, with C well
     * below 1e3; a linearly converging iteration (an inconsistent tangent)
     * would give r_next / r_prev about constant instead */
    int checked = 0;
    for (int i = 1; i < lg.n; i++) {
        if (lg.res[i] < 1e-10 || lg.res[i - 1] > 1e-2) continue;
        ck_assert_msg(lg.res[i] <= 1e3 * lg.res[i - 1] * lg.res[i - 1], "iteration %d: %.3g after %.3g", i,
                      lg.res[i], lg.res[i - 1]);
        checked++;
    }
    ck_assert_int_ge(checked, 1);
    rs_diag_free(d);
    rs_model_free(m);
}
END_TEST

/* Past the linear model's critical speed the nonlinear path goes on (the
 * stretched wire stiffens), but the turns near the striking seat run into
 * each other: no contact is modelled, so the point is refused. */
START_TEST(test_coil_contact_refused) {
    rs_spring s = rs_test_inner_spring();
    rs_model *m = build(&s, 24);
    double omega = 3500.0, z_a = 0.0; /* linear critical speed: 2921 rad/s */
    rs_model_point lin, nl;
    rs_diag *d = rs_diag_alloc();
    ck_assert_int_eq(rs_model_sweep(m, 1, &omega, 1, &z_a, &lin, NULL, NULL, d), RS_OK);
    ck_assert_int_eq(lin.status, RS_CRITICAL);
    ck_assert_int_eq(rs_model_solve_nonlinear(m, &s, NULL, omega, z_a, NULL, NULL, &nl, d), RS_OK);
    ck_assert_int_eq(nl.status, RS_ERR_PHYSICS);
    ck_assert_int_ge(d->n_warnings, 1);
    ck_assert_ptr_nonnull(strstr(d->text[d->n - 1], "pass through each other"));
    rs_diag_free(d);
    rs_model_free(m);
}
END_TEST

int main(void) {
    Suite *s = suite_create("nonlinear");
    TCase *tc = tcase_create("element");
    tcase_add_test(tc, test_rigid_motion);
    tcase_add_test(tc, test_tangent_fd);
    suite_add_tcase(s, tc);
    tc = tcase_create("cantilever");
    tcase_add_test(tc, test_elastica);
    tcase_add_test(tc, test_euler_buckling);
    suite_add_tcase(s, tc);
    tc = tcase_create("helix");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, test_linear_limit);
    tcase_add_test(tc, test_conservation);
    tcase_add_test(tc, test_quadratic);
    tcase_add_test(tc, test_coil_contact_refused);
    suite_add_tcase(s, tc);
    return rs_test_main(s);
}
