/* test_robust.c: extreme but valid springs and speeds: never a NaN, a refusal where physics says so */
/* SPDX-License-Identifier: MIT */
#include <math.h>
#include <stdio.h>

#include "rs_geom.h"
#include "rs_model.h"
#include "rs_test.h"
#include "rs_verify.h"

/* A steel spring of n_a active coils, index C = D/d and free pitch p/d,
 * installed at 30 % of its travel to solid. */
static rs_spring make_spring(double n_a, double index, double pitch_over_d)
{
    double d = 1.6e-3;
    rs_spring s = {.wire_d = d, .mean_d = index * d, .n_active = n_a, .n_dead = 1, .youngs = 206e9,
                   .poisson = 0.3, .density = 7850};
    double solid = d * (n_a + 2);
    /* wire centreline from d/2 to L_0 - d/2: closed coils at pitch d, active ones at pitch_over_d d */
    s.free_length = d * (1 + 2 * s.n_dead) + n_a * pitch_over_d * d;
    s.installed_length = s.free_length - 0.3 * (s.free_length - solid);
    rs_spring_derive(&s);
    return s;
}

static void check_rows(const rs_verify_row *rows, int n, const char *what)
{
    for (int i = 0; i < n; i++) {
        const rs_verify_row *r = &rows[i];
        if (r->closed_status != RS_CRITICAL)
            ck_assert_msg(isfinite(r->closed_adjusting) && isfinite(r->closed_striking), "%s row %d: closed", what, i);
        if (r->fe_status == RS_OK)
            ck_assert_msg(isfinite(r->fe_adjusting) && isfinite(r->fe_striking) && isfinite(r->centrifugal),
                          "%s row %d: FE", what, i);
        else
            ck_assert_msg(r->note[0] != '\0', "%s row %d: refused without a note", what, i);
        /* no FE number at or past the closed form's critical speed */
        if (r->closed_status == RS_CRITICAL) ck_assert_int_eq(r->fe_status, RS_CRITICAL);
    }
}

START_TEST(extreme_springs_stay_finite)
{
    const double coils[] = {1, 3, 8, 30, 100};
    const double index[] = {3, 7.5, 20};
    const double pitch[] = {1.3, 4}; /* stubby (nearly closed) and open */
    int checked = 0;
    for (int a = 0; a < 5; a++)
        for (int b = 0; b < 3; b++)
            for (int c = 0; c < 2; c++) {
                rs_spring s = make_spring(coils[a], index[b], pitch[c]);
                double wc = rs_spring_critical_speed(&s);
                double speeds[6] = {0.0, 0.3 * wc, 0.9 * wc, 0.999 * wc, wc, 1.5 * wc};
                double z_a[3] = {-s.installed_length / 2, 0.0, 0.05};
                char what[128];
                snprintf(what, sizeof what, "n_a %g C %g p/d %g", coils[a], index[b], pitch[c]);
                rs_diag *d = rs_diag_alloc();
                rs_model *bar = rs_model_build_1d(&s, RS_MODEL_BAR, 64, RS_MASS_CONSISTENT, d);
                rs_verify_row rows[18];
                ck_assert_int_eq(rs_verify_run(&s, bar, 6, speeds, 3, z_a, rows, NULL, NULL, d), RS_OK);
                check_rows(rows, 18, what);
                /* at rest every model gives k l */
                ck_assert_rel(rows[0].fe_adjusting, s.rate * rs_spring_precompression(&s), 1e-9);
                rs_model_free(bar);
                if (coils[a] <= 30) { /* the helix: a few thousand dofs at most */
                    rs_mesh *mesh = rs_mesh_helix(&s, 12, d);
                    ck_assert_msg(mesh != NULL, "%s: no mesh", what);
                    rs_model *hx = rs_model_build_helix(&s, mesh, d);
                    ck_assert_msg(hx != NULL, "%s: no helix model", what);
                    ck_assert_int_eq(rs_verify_run(&s, hx, 6, speeds, 3, z_a, rows, NULL, NULL, d), RS_OK);
                    check_rows(rows, 18, what);
                    rs_model_free(hx);
                    rs_mesh_free(mesh);
                }
                rs_diag_free(d);
                checked++;
            }
    ck_assert_int_eq(checked, 30);
}
END_TEST

START_TEST(tiny_and_huge_magnitudes)
{
    /* the same spring scaled by 1e-3 and 1e3 in length gives forces scaled as E L^2
     * (k ~ E d: linear in length; l linear): C scales by s^2 at the same phi */
    rs_spring s = make_spring(8, 7.5, 2.5);
    double scales[2] = {1e-3, 1e3};
    double wc = rs_spring_critical_speed(&s);
    double ca, ch;
    double za = -0.3 * s.installed_length;
    ck_assert_int_eq(rs_spring_end_forces(&s, za, 0.5 * wc, &ca, &ch), RS_OK);
    for (int i = 0; i < 2; i++) {
        double f = scales[i];
        rs_spring t = s;
        t.wire_d *= f;
        t.mean_d *= f;
        t.free_length *= f;
        t.installed_length *= f;
        rs_spring_derive(&t);
        double tc = rs_spring_critical_speed(&t), ta, th;
        ck_assert_int_eq(rs_spring_end_forces(&t, za * f, 0.5 * tc, &ta, &th), RS_OK);
        ck_assert_rel(ta, ca * f * f, 1e-12);
        ck_assert_rel(th, ch * f * f, 1e-12);
        rs_diag *d = rs_diag_alloc();
        rs_model *m = rs_model_build_1d(&t, RS_MODEL_BAR, 32, RS_MASS_CONSISTENT, d);
        rs_verify_row row;
        double w = 0.5 * tc, zf = za * f;
        ck_assert_int_eq(rs_verify_run(&t, m, 1, &w, 1, &zf, &row, NULL, NULL, d), RS_OK);
        ck_assert_rel(row.fe_striking, th, 1e-3);
        rs_model_free(m);
        rs_diag_free(d);
    }
}
END_TEST

int main(void)
{
    Suite *s = suite_create("robust");
    TCase *tc = tcase_create("robust");
    tcase_set_timeout(tc, 300);
    tcase_add_test(tc, extreme_springs_stay_finite);
    tcase_add_test(tc, tiny_and_huge_magnitudes);
    suite_add_tcase(s, tc);
    return rs_test_main(s);
}
