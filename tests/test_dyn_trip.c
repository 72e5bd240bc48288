/* test_dyn_trip.c: the trip with flexible springs (src/dyn/trip_flex.c) against the quasi-static simulation */
/* SPDX-License-Identifier: MIT */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "rs_dyn.h"
#include "rs_test.h"
#include "rs_trip.h"

static int verbose(void) { return getenv("RS_TEST_VERBOSE") != NULL; }

/* quasi-static and flexible trip speeds of the design at beta [rad/s] */
typedef struct pair {
    double quasi, flex;
    rs_dyn_trip_result r;
} pair;

static pair run_pair(rs_test_design *g, int elements, double zeta)
{
    pair out;
    rs_diag *d = rs_diag_alloc();
    rs_trip *t = rs_trip_alloc(&g->p, d);
    ck_assert_ptr_nonnull(t);
    rs_trip_result qr;
    ck_assert_int_eq(rs_trip_run(t, &qr, NULL), RS_OK);
    out.quasi = qr.omega_trip;
    rs_dyn_flexible fx = {elements, zeta};
    int st = rs_dyn_trip_run(rs_trip_get_params(t), &g->s1, &g->s2, &fx, &out.r, d);
    if (st != RS_OK) rs_diag_print(d, stderr);
    ck_assert_int_eq(st, RS_OK);
    out.flex = out.r.omega_trip;
    rs_trip_free(t);
    rs_diag_free(d);
    return out;
}

START_TEST(test_design_trip)
{
    rs_test_design g;
    rs_test_design_init(&g, 20.0, 0);
    clock_t c0 = clock();
    pair a = run_pair(&g, 24, 0.005);
    double cpu = (double)(clock() - c0) / CLOCKS_PER_SEC;
    if (verbose())
        printf("beta 20: quasi-static %.4f rpm, flexible %.4f rpm (%+.4f); surge %.1f / %.1f Hz; min seat "
               "forces outer %.3f %.3f inner %.3f %.3f N; %ld steps %ld newton %ld setups; impacts %ld; %.2f s\n",
               a.quasi / RS_RPM, a.flex / RS_RPM, (a.flex - a.quasi) / RS_RPM, a.r.surge_hz[0], a.r.surge_hz[1],
               a.r.min_seat[0][0], a.r.min_seat[0][1], a.r.min_seat[1][0], a.r.min_seat[1][1], a.r.stats.steps,
               a.r.stats.newton_iters, a.r.stats.lin_setups, a.r.n_impacts, cpu);
    ck_assert(fabs(a.flex - a.quasi) < 2.0 * RS_RPM);
    rs_dyn_trip_result_free(&a.r);
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("dyn_trip");
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, test_design_trip);
    suite_add_tcase(s, tc);
    return s;
}

int main(void) { return rs_test_main(suite()); }
