/* test_ccx.c: rotspring's nonlinear helix against CalculiX (ccx 2.x) on the deck `export ccx` writes */
/* SPDX-License-Identifier: MIT */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "rs_export.h"
#include "rs_formula.h"
#include "rs_geom.h"
#include "rs_model.h"
#include "rs_test.h"

static void print_diag(const rs_diag *d) {
    for (int i = 0; i < d->n; i++) fprintf(stderr, "  diag: %s\n", d->text[i]);
}

/* The shipped inner spring at 12 elements per coil (the same polygon in
 * both programs), one offset z_a = -10 mm, 0 rpm and 0.4 omega_c: export,
 * run ccx, read its seat forces, and compare with the nonlinear helix.
 * The whole force must agree within 1 % of max(|C|, k l) at rest and at
 * speed; measured (docs/helix.md 8) 0.02-0.08 % at rest and 0.00-0.04 % at
 * speed, the centrifugal parts C(omega) - C(0) to 0.01 %.  (Before the
 * coiled-wire torsion constant (H6c) the static parts differed by 1.4 %:
 * ccx's expanded bricks are wedges that feel the wire's curvature.) */
START_TEST(test_ccx_inner) {
    const rs_spring_ends forms[2] = {RS_ENDS_CLOSED_GROUND, RS_ENDS_CLOSED};
    rs_spring s = rs_test_inner_spring();
    s.ends = forms[_i];
    rs_spring_derive(&s);
    double omega[2] = {0.0, 0.4 * rs_spring_critical_speed(&s)}, z_a = -10e-3;
    rs_diag *d = rs_diag_alloc();
    rs_mesh *mesh = rs_mesh_helix(&s, 12, d);
    ck_assert_ptr_nonnull(mesh);
    const char *dir = rs_test_tmpdir();
    char job[128], cmd[4600];
    rs_export_ccx_job(&s, _i, job, sizeof job);
    ck_assert_int_eq(rs_export_ccx_deck(dir, job, mesh, &s, z_a, 2, omega, d), RS_OK);
    snprintf(cmd, sizeof cmd, "cd '%s' && OMP_NUM_THREADS=1 ccx -i %s > %s.log 2>&1", dir, job, job);
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    int rc = system(cmd);
    clock_gettime(CLOCK_MONOTONIC, &t1);
    printf("ends %s: ccx ran %.1f s (exit %d)\n", rs_spring_ends_name(s.ends),
           (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec), rc);
    ck_assert_int_eq(rc, 0);
    double ca[2], ch[2];
    int st = rs_export_ccx_read(dir, job, mesh, &s, z_a, 2, omega, ca, ch, d);
    if (st != RS_OK) print_diag(d);
    ck_assert_int_eq(st, RS_OK);
    rs_model *m = rs_model_build_helix(&s, mesh, d);
    ck_assert_ptr_nonnull(m);
    rs_model_point pt[2];
    ck_assert_int_eq(rs_model_sweep_nonlinear(m, &s, 2, omega, 1, &z_a, pt, d), RS_OK);
    double kl = s.rate * rs_spring_precompression(&s);
    for (int i = 0; i < 2; i++) {
        ck_assert_int_eq(pt[i].status, RS_OK);
        double scale = fmax(kl, fmax(fabs(pt[i].c_adjusting), fabs(pt[i].c_striking)));
        double ea = (pt[i].c_adjusting - ca[i]) / scale, eh = (pt[i].c_striking - ch[i]) / scale;
        /* the centrifugal part C(omega) - C(0) */
        double ga = (pt[i].c_adjusting - pt[0].c_adjusting - (ca[i] - ca[0])) / scale;
        double gh = (pt[i].c_striking - pt[0].c_striking - (ch[i] - ch[0])) / scale;
        printf("  %7.0f rpm: rotspring C_a %.5f C_h %.5f N, ccx %.5f %.5f N: %+.3f %+.3f %% of %.4f N;"
               " centrifugal part %+.3f %+.3f %%\n",
               omega[i] / RS_RPM, pt[i].c_adjusting, pt[i].c_striking, ca[i], ch[i], 100 * ea, 100 * eh, scale,
               100 * ga, 100 * gh);
        ck_assert_double_lt(fabs(ea), 0.01);
        ck_assert_double_lt(fabs(eh), 0.01);
        ck_assert_double_lt(fabs(ga), 0.01);
        ck_assert_double_lt(fabs(gh), 0.01);
    }
    rs_model_free(m);
    rs_mesh_free(mesh);
    rs_diag_free(d);
}
END_TEST

static Suite *ccx_suite(void) {
    Suite *s = suite_create("ccx");
    TCase *tc = tcase_create("cross_check");
    tcase_add_loop_test(tc, test_ccx_inner, 0, 2);
    tcase_set_timeout(tc, 600);
    suite_add_tcase(s, tc);
    return s;
}

int main(void) {
    setvbuf(stdout, NULL, _IOLBF, 0);
    if (system("command -v ccx > /dev/null 2>&1") != 0) {
        printf("SKIPPED test_ccx: CalculiX (ccx) is not on PATH; install Debian's calculix-ccx (.ci/setup does)\n");
        return 77; /* CTest: SKIP_RETURN_CODE, reported as not run */
    }
    return rs_test_main(ccx_suite());
}
