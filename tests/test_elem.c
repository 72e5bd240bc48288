/* test_elem.c: patch tests of the 12-dof Timoshenko beam (rigid modes, cantilever, mass) */
/* SPDX-License-Identifier: MIT */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "rs_elem.h"
#include "rs_test.h"
#include "rs_util.h"

/* Steel wire of the inner spring: d = 1.6 mm.  A short element (24 per
 * coil of D = 12 mm: L = 1.57 mm, Phi about 2.3: shear dominates) and a
 * slender one (L = 50 d, Phi about 1e-3). */
static rs_section steel(void) {
    rs_section s;
    rs_section_circle(1.6e-3, 206e9, 0.3, 7850.0, &s);
    return s;
}

static const double X1[3] = {3.0e-3, -1.0e-3, 2.0e-3};
static const double DIRS[3][3] = {{0.6, 0.0, 0.8}, {-0.3, 0.9, 0.2}, {0.0, 0.0, 1.0}};

static void element_end(const double dir[3], double length, double x2[3]) {
    double n = sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
    for (int i = 0; i < 3; i++)
        x2[i] = X1[i] + length * dir[i] / n;
}

static double max_abs(const double *a, int n) {
    double m = 0.0;
    for (int i = 0; i < n; i++)
        m = fmax(m, fabs(a[i]));
    return m;
}

static void matvec12(const double *k, const double *u, double *y) {
    for (int i = 0; i < 12; i++) {
        y[i] = 0.0;
        for (int j = 0; j < 12; j++)
            y[i] += k[12 * i + j] * u[j];
    }
}

static double quad12(const double *k, const double *u) {
    double y[12], s = 0.0;
    matvec12(k, u, y);
    for (int i = 0; i < 12; i++)
        s += u[i] * y[i];
    return s;
}

/* Cyclic Jacobi eigenvalues of a symmetric n x n matrix (n <= 12). */
static void jacobi_eigenvalues(const double *a_in, int n, double *lambda) {
    double a[144];
    memcpy(a, a_in, (size_t)(n * n) * sizeof *a);
    for (int sweep = 0; sweep < 100; sweep++) {
        double off = 0.0, diag = 0.0;
        for (int p = 0; p < n; p++)
            for (int q = 0; q < n; q++)
                if (p != q)
                    off += a[n * p + q] * a[n * p + q];
                else
                    diag += a[n * p + q] * a[n * p + q];
        if (off <= 1e-60 * diag) break;
        for (int p = 0; p < n - 1; p++)
            for (int q = p + 1; q < n; q++) {
                double apq = a[n * p + q];
                if (apq == 0.0) continue;
                double theta = (a[n * q + q] - a[n * p + p]) / (2.0 * apq);
                double t = (theta >= 0 ? 1.0 : -1.0) / (fabs(theta) + sqrt(theta * theta + 1.0));
                double c = 1.0 / sqrt(t * t + 1.0), s = t * c;
                for (int k = 0; k < n; k++) { /* columns p, q */
                    double akp = a[n * k + p], akq = a[n * k + q];
                    a[n * k + p] = c * akp - s * akq;
                    a[n * k + q] = s * akp + c * akq;
                }
                for (int k = 0; k < n; k++) { /* rows p, q */
                    double apk = a[n * p + k], aqk = a[n * q + k];
                    a[n * p + k] = c * apk - s * aqk;
                    a[n * q + k] = s * apk + c * aqk;
                }
            }
    }
    for (int i = 0; i < n; i++)
        lambda[i] = a[n * i + i];
    for (int i = 1; i < n; i++) /* sort ascending */
        for (int j = i; j > 0 && lambda[j] < lambda[j - 1]; j--) {
            double t = lambda[j];
            lambda[j] = lambda[j - 1];
            lambda[j - 1] = t;
        }
}

/* Solve the 6 x 6 system of node 2 (node 1 clamped) by Gaussian elimination. */
static void solve_node2(const double *k, const double f[6], double u[6]) {
    double a[6][7];
    for (int i = 0; i < 6; i++) {
        for (int j = 0; j < 6; j++)
            a[i][j] = k[12 * (6 + i) + 6 + j];
        a[i][6] = f[i];
    }
    for (int c = 0; c < 6; c++) {
        int p = c;
        for (int r = c + 1; r < 6; r++)
            if (fabs(a[r][c]) > fabs(a[p][c])) p = r;
        for (int j = 0; j < 7; j++) {
            double t = a[c][j];
            a[c][j] = a[p][j];
            a[p][j] = t;
        }
        for (int r = c + 1; r < 6; r++) {
            double f_rc = a[r][c] / a[c][c];
            for (int j = c; j < 7; j++)
                a[r][j] -= f_rc * a[c][j];
        }
    }
    for (int i = 5; i >= 0; i--) {
        double s = a[i][6];
        for (int j = i + 1; j < 6; j++)
            s -= a[i][j] * u[j];
        u[i] = s / a[i][i];
    }
}

/* ---- frame --------------------------------------------------------------- */
START_TEST(test_frame_orthonormal) {
    double refs[4][3] = {{0, 0, 1}, {1, 0, 0}, {0.6, 0.0, 0.8}, {1e-9, 0, 0}};
    for (int di = 0; di < 3; di++)
        for (int ri = 0; ri < 4; ri++) {
            double x2[3], t[9];
            element_end(DIRS[di], 2e-3, x2);
            double len = rs_beam_frame(X1, x2, refs[ri], t);
            ck_assert_rel(len, 2e-3, 1e-14);
            for (int i = 0; i < 3; i++)
                for (int j = 0; j < 3; j++) {
                    double dot = 0.0;
                    for (int k = 0; k < 3; k++)
                        dot += t[3 * i + k] * t[3 * j + k];
                    ck_assert_double_eq_tol(dot, i == j ? 1.0 : 0.0, 1e-14);
                }
            for (int k = 0; k < 3; k++)
                ck_assert_double_eq_tol(t[k], (x2[k] - X1[k]) / len, 1e-14);
            /* right-handed: det = e1 . (e2 x e3) = 1 */
            double det = t[0] * (t[4] * t[8] - t[5] * t[7]) - t[1] * (t[3] * t[8] - t[5] * t[6]) +
                         t[2] * (t[3] * t[7] - t[4] * t[6]);
            ck_assert_double_eq_tol(det, 1.0, 1e-14);
        }
    double t[9];
    ck_assert_double_eq(rs_beam_frame(X1, X1, NULL, t), 0.0);
    double x2[3];
    element_end(DIRS[0], 1e-3, x2);
    ck_assert_double_gt(rs_beam_frame(X1, x2, NULL, t), 0.0);
}
END_TEST

/* ---- stiffness ------------------------------------------------------------- */
static void rigid_modes(const double x1[3], const double x2[3], const double c[3], double u[6][12]) {
    /* 3 translations, then 3 small rotations theta = e_a about point c:
     * u = theta x (x - c), r = theta */
    memset(u, 0, 6 * 12 * sizeof(double));
    for (int a = 0; a < 3; a++) {
        u[a][a] = u[a][6 + a] = 1.0;
        double th[3] = {0, 0, 0};
        th[a] = 1.0;
        for (int n = 0; n < 2; n++) {
            const double *x = n ? x2 : x1;
            double r[3] = {x[0] - c[0], x[1] - c[1], x[2] - c[2]};
            double *v = u[3 + a] + 6 * n;
            v[0] = th[1] * r[2] - th[2] * r[1];
            v[1] = th[2] * r[0] - th[0] * r[2];
            v[2] = th[0] * r[1] - th[1] * r[0];
            v[3] = th[0];
            v[4] = th[1];
            v[5] = th[2];
        }
    }
}

START_TEST(test_stiffness_rigid_modes) {
    rs_section s = steel();
    const double lengths[2] = {1.57e-3, 80e-3};
    const double centre[2][3] = {{0, 0, 0}, {-0.2, 0.5, 0.1}};
    for (int li = 0; li < 2; li++)
        for (int di = 0; di < 3; di++) {
            double x2[3], k[144], ref[3] = {0.0, 1.0, 0.3};
            element_end(DIRS[di], lengths[li], x2);
            ck_assert_double_gt(rs_beam_stiffness(&s, X1, x2, ref, k), 0.0);
            double knorm = max_abs(k, 144);
            for (int ci = 0; ci < 2; ci++) {
                double u[6][12], y[12];
                rigid_modes(X1, x2, centre[ci], u);
                for (int mode = 0; mode < 6; mode++) {
                    matvec12(k, u[mode], y);
                    double scale = knorm * max_abs(u[mode], 12);
                    ck_assert_msg(max_abs(y, 12) <= 1e-13 * scale,
                                  "L = %g, dir %d, centre %d, mode %d: |K u| = %g, scale %g", lengths[li], di,
                                  ci, mode, max_abs(y, 12), scale);
                }
            }
        }
}
END_TEST

START_TEST(test_stiffness_symmetric_psd) {
    rs_section s = steel();
    const double lengths[2] = {1.57e-3, 80e-3};
    for (int li = 0; li < 2; li++)
        for (int di = 0; di < 3; di++) {
            double x2[3], k[144], lambda[12];
            element_end(DIRS[di], lengths[li], x2);
            rs_beam_stiffness(&s, X1, x2, NULL, k);
            for (int i = 0; i < 12; i++)
                for (int j = 0; j < 12; j++)
                    ck_assert_double_eq(k[12 * i + j], k[12 * j + i]);
            jacobi_eigenvalues(k, 12, lambda);
            double lmax = lambda[11];
            for (int i = 0; i < 6; i++)
                ck_assert_msg(fabs(lambda[i]) <= 1e-12 * lmax, "L = %g: eigenvalue %d = %g of %g",
                              lengths[li], i, lambda[i], lmax);
            for (int i = 6; i < 12; i++)
                ck_assert_msg(lambda[i] > 1e-9 * lmax, "L = %g: eigenvalue %d = %g of %g", lengths[li], i,
                              lambda[i], lmax);
        }
}
END_TEST

/* Clamp node 1, load node 2; any orientation.  Timoshenko cantilever:
 * v = P L^3/(3 E I) + P L/(kappa G A) is exact for one element (the shape
 * functions solve the static beam equations). */
START_TEST(test_stiffness_cantilever) {
    rs_section s = steel();
    const double lengths[3] = {1.57e-3, 10e-3, 80e-3};
    for (int li = 0; li < 3; li++)
        for (int di = 0; di < 3; di++) {
            double L = lengths[li], x2[3], k[144], t[9], ref[3] = {0.0, 1.0, 0.3};
            element_end(DIRS[di], L, x2);
            rs_beam_stiffness(&s, X1, x2, ref, k);
            rs_beam_frame(X1, x2, ref, t);
            const double p = 2.5;       /* force [N] */
            const double torque = 0.01; /* [N m] */
            double want_bend =
                p * L * L * L / (3.0 * s.youngs * s.inertia) + p * L / (s.kappa * s.shear * s.area);
            for (int dir = 0; dir < 3; dir++) { /* load along e1 (axial), e2, e3 */
                double f[6] = {0}, u[6];
                for (int c = 0; c < 3; c++)
                    f[c] = p * t[3 * dir + c];
                solve_node2(k, f, u);
                double along = 0.0;
                for (int c = 0; c < 3; c++)
                    along += u[c] * t[3 * dir + c];
                double want = dir == 0 ? p * L / (s.youngs * s.area) : want_bend;
                ck_assert_rel(along, want, 1e-10);
                /* the tip rotation of a shear-flexible cantilever: P L^2/(2 E I) */
                if (dir > 0) {
                    double rot = 0.0; /* about e3 for load along e2, about -e2 for e3 */
                    int axis = dir == 1 ? 2 : 1;
                    for (int c = 0; c < 3; c++)
                        rot += u[3 + c] * t[3 * axis + c];
                    if (dir == 2) rot = -rot;
                    ck_assert_rel(rot, p * L * L / (2.0 * s.youngs * s.inertia), 1e-10);
                }
            }
            /* torsion: twist = T L / (G J) */
            double f[6] = {0}, u[6];
            for (int c = 0; c < 3; c++)
                f[3 + c] = torque * t[c];
            solve_node2(k, f, u);
            double twist = 0.0;
            for (int c = 0; c < 3; c++)
                twist += u[3 + c] * t[c];
            ck_assert_rel(twist, torque * L / (s.shear * s.polar), 1e-10);
        }
}
END_TEST

START_TEST(test_stiffness_axial_torsion_entries) {
    rs_section s = steel();
    double L = 4e-3, k[144];
    rs_beam_stiffness_local(&s, L, k);
    ck_assert_rel(k[0], s.youngs * s.area / L, 1e-15);
    ck_assert_rel(-k[6], s.youngs * s.area / L, 1e-15);
    ck_assert_rel(k[12 * 3 + 3], s.shear * s.polar / L, 1e-15);
    ck_assert_rel(-k[12 * 3 + 9], s.shear * s.polar / L, 1e-15);
    /* circular section constants and Cowper's kappa for nu = 0.3 */
    ck_assert_rel(s.area, RS_PI * 1.6e-3 * 1.6e-3 / 4.0, 1e-15);
    ck_assert_rel(s.polar, 2.0 * s.inertia, 1e-15);
    ck_assert_rel(s.kappa, 7.8 / 8.8, 1e-15);
    ck_assert_rel(s.shear, 206e9 / 2.6, 1e-15);
    ck_assert_rel(rs_beam_phi(&s, L), 12.0 * s.youngs * s.inertia / (s.kappa * s.shear * s.area * L * L),
                  1e-15);
}
END_TEST

/* ---- mass ------------------------------------------------------------------ */
START_TEST(test_mass_rigid_body) {
    rs_section s = steel();
    const double lengths[2] = {1.57e-3, 80e-3};
    for (int li = 0; li < 2; li++)
        for (int di = 0; di < 3; di++) {
            double L = lengths[li], x2[3], m[144], ml[144], lambda[12];
            element_end(DIRS[di], L, x2);
            ck_assert_double_gt(rs_beam_mass(&s, X1, x2, NULL, m), 0.0);
            double mass = s.density * s.area * L;
            double u[6][12];
            rigid_modes(X1, x2, X1, u);
            for (int a = 0; a < 3; a++)
                ck_assert_rel(quad12(m, u[a]), mass, 1e-13);
            /* symmetric, positive definite */
            for (int i = 0; i < 12; i++)
                for (int j = 0; j < 12; j++)
                    ck_assert_double_eq(m[12 * i + j], m[12 * j + i]);
            jacobi_eigenvalues(m, 12, lambda);
            ck_assert_double_gt(lambda[0], 0.0);
            /* local: rotation about e3 through node 1 (v = x theta, r_z = theta):
             * 2 T / theta^2 = rho A L^3/3 + rho I L exactly (rigid motion is in
             * the span of the shape functions); about e1: rho J L */
            rs_beam_mass_local(&s, L, ml);
            double spin_z[12] = {0}, spin_y[12] = {0}, spin_x[12] = {0};
            spin_z[5] = spin_z[11] = 1.0;
            spin_z[7] = L;
            spin_y[4] = spin_y[10] = 1.0;
            spin_y[8] = -L; /* r_y = -dw/dx */
            spin_x[3] = spin_x[9] = 1.0;
            double want = s.density * (s.area * L * L * L / 3.0 + s.inertia * L);
            ck_assert_rel(quad12(ml, spin_z), want, 1e-13);
            ck_assert_rel(quad12(ml, spin_y), want, 1e-13);
            ck_assert_rel(quad12(ml, spin_x), s.density * s.polar * L, 1e-13);
        }
}
END_TEST

START_TEST(test_spin_softening) {
    rs_section s = steel();
    double L = 2e-3, g[144];
    rs_beam_spin_softening(&s, L, g);
    double mass = s.density * s.area * L;
    double u[6][12];
    double x2[3] = {X1[0], X1[1], X1[2] + L};
    rigid_modes(X1, x2, X1, u);
    ck_assert_double_eq(quad12(g, u[0]), 0.0); /* nothing along the shaft axis x */
    ck_assert_rel(quad12(g, u[1]), mass, 1e-15);
    ck_assert_rel(quad12(g, u[2]), mass, 1e-15);
    for (int j = 0; j < 12; j++)
        for (int i = 0; i < 12; i++) {
            int ci = i % 6, cj = j % 6;
            if (ci != cj || (ci != 1 && ci != 2)) ck_assert_double_eq(g[12 * i + j], 0.0);
        }
    ck_assert_rel(g[12 * 1 + 1], mass / 3.0, 1e-15);
    ck_assert_rel(g[12 * 1 + 7], mass / 6.0, 1e-15);
    /* the load of a linear position field equals the exact integral:
     * total y load = m * (y1 + y2)/2 */
    double x0[12] = {0};
    x0[1] = 0.004;
    x0[7] = 0.010;
    double y[12];
    matvec12(g, x0, y);
    ck_assert_rel(y[1] + y[7], mass * 0.007, 1e-15);
}
END_TEST

/* ---- nodal rotations kept as E = R - I (rs_rotation_spin_update, rs_rotation_vector; N2) ---- */

/* R - I of the rotation theta in closed form, free of cancellation:
 * sin a S(n) + 2 sin^2(a/2) (n n^T - I), a = |theta|, n = theta/a. */
static void rotation_dev_closed_form(const double th[3], double e[9]) {
    double a = sqrt(th[0] * th[0] + th[1] * th[1] + th[2] * th[2]), n[3], sh = sin(0.5 * a);
    for (int i = 0; i < 3; i++)
        n[i] = th[i] / a;
    double s[9] = {0.0, -n[2], n[1], n[2], 0.0, -n[0], -n[1], n[0], 0.0};
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            e[3 * i + j] = sin(a) * s[3 * i + j] + 2.0 * sh * sh * (n[i] * n[j] - (i == j ? 1.0 : 0.0));
}

/* Angles across both series boundaries (exp below 1e-4 rad, log below
 * sin a = 0.05) and beyond pi/2 (log by atan2 with cos a < 0). */
static const double ANGLES[] = {1e-12, 1e-7, 0.99e-4, 1.01e-4, 0.02, 0.04998, 0.05002, 0.3, 1.5, 2.0, 3.0};
static const double AXES[2][3] = {{0.48, -0.6, 0.64}, {-0.1, 0.2, 0.97467943448089633}};

START_TEST(test_rotation_exp_log) {
    for (size_t k = 0; k < sizeof ANGLES / sizeof ANGLES[0]; k++)
        for (int ax = 0; ax < 2; ax++) {
            double th[3], e[9] = {0}, ref[9], back[3];
            double n = sqrt(AXES[ax][0] * AXES[ax][0] + AXES[ax][1] * AXES[ax][1] + AXES[ax][2] * AXES[ax][2]);
            for (int i = 0; i < 3; i++)
                th[i] = ANGLES[k] * AXES[ax][i] / n;
            rotation_dev_closed_form(th, ref);
            rs_rotation_spin_update(th, e); /* from the reference: E = exp(S(theta)) - I */
            double de = 0.0;
            for (int c = 0; c < 9; c++)
                de = fmax(de, fabs(e[c] - ref[c]));
            ck_assert_msg(de <= 1e-15 * max_abs(ref, 9), "exp, a = %g: |dE| = %g of |E|", ANGLES[k],
                          de / max_abs(ref, 9));
            rs_rotation_vector(ref, back); /* relative precision down to 1e-12 rad */
            double dt = 0.0;
            for (int i = 0; i < 3; i++)
                dt = fmax(dt, fabs(back[i] - th[i]));
            ck_assert_msg(dt <= 1e-15 * ANGLES[k], "log, a = %g: |dtheta| = %g of a", ANGLES[k], dt / ANGLES[k]);
        }
}
END_TEST

/* A spin on a rotated node: E <- exp(S(w)) (I + E) - I, against the
 * product of the two closed forms. */
START_TEST(test_rotation_spin_composes) {
    const double th0[3] = {0.3, -0.5, 0.2}, w[3] = {-0.02, 0.01, 0.035};
    double e[9], e0[9], ew[9], ref[9];
    rotation_dev_closed_form(th0, e0);
    rotation_dev_closed_form(w, ew);
    memcpy(e, e0, sizeof e);
    rs_rotation_spin_update(w, e);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) { /* (I + Ew)(I + E0) - I */
            ref[3 * i + j] = ew[3 * i + j] + e0[3 * i + j];
            for (int c = 0; c < 3; c++)
                ref[3 * i + j] += ew[3 * i + c] * e0[3 * c + j];
        }
    for (int c = 0; c < 9; c++)
        ck_assert_msg(fabs(e[c] - ref[c]) <= 1e-15 * max_abs(ref, 9), "entry %d: %g", c, e[c] - ref[c]);
}
END_TEST

static Suite *elem_suite(void) {
    Suite *s = suite_create("elem");
    TCase *tc = tcase_create("frame");
    tcase_add_test(tc, test_frame_orthonormal);
    suite_add_tcase(s, tc);
    tc = tcase_create("stiffness");
    tcase_add_test(tc, test_stiffness_rigid_modes);
    tcase_add_test(tc, test_stiffness_symmetric_psd);
    tcase_add_test(tc, test_stiffness_cantilever);
    tcase_add_test(tc, test_stiffness_axial_torsion_entries);
    suite_add_tcase(s, tc);
    tc = tcase_create("mass");
    tcase_add_test(tc, test_mass_rigid_body);
    tcase_add_test(tc, test_spin_softening);
    suite_add_tcase(s, tc);
    tc = tcase_create("rotation");
    tcase_add_test(tc, test_rotation_exp_log);
    tcase_add_test(tc, test_rotation_spin_composes);
    suite_add_tcase(s, tc);
    return s;
}

int main(void) { return rs_test_main(elem_suite()); }
