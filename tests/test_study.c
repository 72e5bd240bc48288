/* test_study.c: the study module: generator, normal quantile, statistics, Wilson interval, regression shares */
/* SPDX-License-Identifier: MIT */
#include <math.h>
#include <stdlib.h>

#include "rs_study.h"
#include "rs_test.h"

/* Phi(Phi^-1(p)) = p with Phi from libm's erfc, over the body and both tails;
 * and the textbook points z_0.975 = 1.959963984540054, z_0.99865 = 3.0000 (to 4 digits). */
START_TEST(normal_quantile_inverts_erfc)
{
    const double p[] = {1e-300, 1e-15, 1e-9, 1e-4, 0.00135, 0.02, 0.02425, 0.1, 0.3, 0.5, 0.7, 0.97575, 0.99865,
                        1 - 1e-6, 1 - 1e-12};
    for (size_t i = 0; i < sizeof p / sizeof p[0]; i++) {
        double x = rs_study_normal_quantile(p[i]);
        double back = p[i] < 0.5 ? 0.5 * erfc(-x / sqrt(2.0)) : 1 - 0.5 * erfc(x / sqrt(2.0));
        ck_assert_rel(back, p[i], p[i] < 0.5 ? 1e-12 : 1e-12 / p[i]);
    }
    ck_assert_rel(rs_study_normal_quantile(0.975), 1.959963984540054, 1e-14);
    ck_assert_rel(rs_study_normal_quantile(0.99865), 3.0, 1e-4);
    ck_assert(fabs(rs_study_normal_quantile(0.5)) < 1e-15);
    ck_assert(isnan(rs_study_normal_quantile(0.0)) && isnan(rs_study_normal_quantile(1.0)));
}
END_TEST

/* The uniforms: strictly inside (0, 1), mean 1/2 and variance 1/12 within 4
 * standard errors, a chi-square over 20 bins below its 0.1 % point (43.82 for
 * 19 degrees of freedom), lag-1 correlation within 4/sqrt(n); the same number
 * for the same (seed, sample, input), different ones when any of them changes. */
START_TEST(uniforms_are_uniform_and_counter_based)
{
    const long n = 200000;
    double sum = 0, sum2 = 0, lag = 0, prev = 0.5;
    long bins[20] = {0};
    for (long i = 0; i < n; i++) {
        double u = rs_study_uniform(7, (uint64_t)i, 3);
        ck_assert(u > 0 && u < 1);
        sum += u;
        sum2 += (u - 0.5) * (u - 0.5);
        lag += (u - 0.5) * (prev - 0.5);
        prev = u;
        bins[(int)(u * 20)]++;
    }
    ck_assert(fabs(sum / n - 0.5) < 4 * sqrt(1.0 / 12 / n));
    ck_assert(fabs(sum2 / n - 1.0 / 12) < 4 * sqrt(1.0 / 180 / n)); /* Var((u-1/2)^2) = 1/80 - 1/144 */
    ck_assert(fabs(lag / n / (1.0 / 12)) < 4 / sqrt((double)n));
    double chi2 = 0, e = n / 20.0;
    for (int b = 0; b < 20; b++) chi2 += (bins[b] - e) * (bins[b] - e) / e;
    ck_assert_msg(chi2 < 43.82, "chi2 = %g", chi2);
    ck_assert(rs_study_uniform(7, 12345, 3) == rs_study_uniform(7, 12345, 3));
    ck_assert(rs_study_uniform(7, 12345, 3) != rs_study_uniform(8, 12345, 3));
    ck_assert(rs_study_uniform(7, 12345, 3) != rs_study_uniform(7, 12346, 3));
    ck_assert(rs_study_uniform(7, 12345, 3) != rs_study_uniform(7, 12345, 4));
}
END_TEST

/* Inputs: normal with band +-3 sigma and uniform over the band: sample mean
 * and standard deviation within 4 standard errors of nominal and sigma; the
 * uniform never leaves its band, the normal does at the 0.27 % rate. */
START_TEST(inputs_have_their_distributions)
{
    const long n = 100000;
    rs_study_input in[2] = {{10.0, 0.3, RS_STUDY_NORMAL}, {-2.0, 0.5, RS_STUDY_UNIFORM}};
    rs_study_plan plan = {2, in, n, 42};
    double s[2] = {0}, s2[2] = {0}, x[2];
    long outside = 0;
    for (long i = 0; i < n; i++) {
        rs_study_sample(&plan, i, x);
        for (int j = 0; j < 2; j++) {
            s[j] += x[j] - in[j].nominal;
            s2[j] += (x[j] - in[j].nominal) * (x[j] - in[j].nominal);
        }
        ck_assert(fabs(x[1] - in[1].nominal) <= in[1].plus_minus);
        outside += fabs(x[0] - in[0].nominal) > in[0].plus_minus;
    }
    for (int j = 0; j < 2; j++) {
        double sigma = rs_study_input_sigma(&in[j]);
        ck_assert(fabs(s[j] / n) < 4 * sigma / sqrt((double)n));
        ck_assert_rel(sqrt(s2[j] / n), sigma, 4 * sqrt(2.0 / n));
    }
    ck_assert_rel(rs_study_input_sigma(&in[0]), 0.1, 1e-15);
    ck_assert_rel(rs_study_input_sigma(&in[1]), 0.5 / sqrt(3.0), 1e-15);
    double p_out = erfc(3 / sqrt(2.0)); /* 0.0026998 */
    ck_assert(fabs((double)outside / n - p_out) < 4 * sqrt(p_out / n));
}
END_TEST

/* Quantiles (Hyndman-Fan 7), mean, std, min/max and the outside count of a
 * hand-checked set; non-finite outputs count as outside and as "no output". */
START_TEST(statistics_of_a_known_set)
{
    double y[] = {4, 1, 3, NAN, 2};
    rs_study_stats s;
    ck_assert_int_eq(rs_study_statistics(y, 5, 1.5, 3.5, &s), RS_OK);
    ck_assert_int_eq(s.n, 5);
    ck_assert_int_eq(s.n_valid, 4);
    ck_assert_rel(s.mean, 2.5, 1e-15);
    ck_assert_rel(s.std, sqrt(5.0 / 3.0), 1e-15);
    ck_assert(s.min == 1 && s.max == 4);
    ck_assert_rel(s.p50, 2.5, 1e-15);
    ck_assert_rel(s.p00135, 1 + 3 * 0.00135, 1e-15);
    ck_assert_rel(s.p99865, 4 - 3 * 0.00135, 1e-15);
    ck_assert_int_eq(s.n_outside, 3); /* 1, 4 and the NAN */
    ck_assert_rel(s.outside_fraction, 0.6, 1e-15);
    double none[] = {NAN, NAN};
    ck_assert_int_eq(rs_study_statistics(none, 2, 0, 1, &s), RS_ERR_PHYSICS);
}
END_TEST

/* Wilson score interval against hand values (p + z^2/2n -+ z sqrt(p(1-p)/n + z^2/4n^2)) / (1 + z^2/n):
 * 50 of 100 -> 0.403832 .. 0.596168;
 * 0 of 10000 -> 0 .. z^2/(n+z^2) = 3.8400e-4. */
START_TEST(wilson_interval_hand_values)
{
    double lo, hi, z = 1.959963984540054;
    rs_study_wilson(50, 100, z, &lo, &hi);
    ck_assert_rel(lo, 0.403831530366, 1e-9);
    ck_assert_rel(hi, 0.596168469634, 1e-9);
    rs_study_wilson(0, 10000, z, &lo, &hi);
    ck_assert(lo == 0);
    ck_assert_rel(hi, z * z / (10000 + z * z), 1e-12);
}
END_TEST

/* An exactly linear output y = 1 + 3 x0 - 2 x1 + 0 x2: the fit's slopes to
 * rounding, R^2 = 1, each share b_j^2 var(x_j) / var(y) and their sum 1. */
START_TEST(regression_recovers_a_linear_model)
{
    const long n = 5000;
    rs_study_input in[3] = {{1.0, 0.3, RS_STUDY_NORMAL}, {5.0, 0.6, RS_STUDY_UNIFORM}, {0.0, 1.0, RS_STUDY_NORMAL}};
    rs_study_plan plan = {3, in, n, 9};
    double *x = malloc((size_t)n * 3 * sizeof *x), *y = malloc((size_t)n * sizeof *y);
    for (long i = 0; i < n; i++) {
        rs_study_sample(&plan, i, x + 3 * i);
        y[i] = 1 + 3 * x[3 * i] - 2 * x[3 * i + 1];
    }
    y[17] = NAN; /* a sample that did not trip is left out of the fit */
    double slope[3], share[3], r2;
    ck_assert_int_eq(rs_study_variance_shares(x, y, n, 3, slope, share, &r2), RS_OK);
    ck_assert_rel(slope[0], 3.0, 1e-10);
    ck_assert_rel(slope[1], -2.0, 1e-10);
    ck_assert(fabs(slope[2]) < 1e-10);
    ck_assert_rel(r2, 1.0, 1e-12);
    /* expected shares from the input sigmas: 9 (0.1)^2 : 4 (0.6/sqrt 3)^2, within sampling error */
    double v0 = 9 * 0.01, v1 = 4 * 0.36 / 3;
    ck_assert_rel(share[0], v0 / (v0 + v1), 0.05);
    ck_assert_rel(share[1], v1 / (v0 + v1), 0.05);
    ck_assert(fabs(share[0] + share[1] + share[2] - 1) < 0.03);
    /* an output that does not vary (a tolerance on a setting the trip speed ignores) has no
     * variance to share: it gave R^2 = 1 from rounding over rounding */
    for (long i = 0; i < n; i++) y[i] = 3302.957212345678;
    ck_assert_int_eq(rs_study_variance_shares(x, y, n, 3, slope, share, &r2), RS_ERR_PHYSICS);
    free(x);
    free(y);
}
END_TEST

/* rs_study_run gives each sample's output at its index whatever the thread
 * count (an output that is a function of the sample's inputs only), and the
 * lowest failing sample when several fail. */
static int eval_sum(void *ctx, int thread, long i, const double *x, double *y)
{
    (void)ctx;
    (void)thread;
    *y = x[0] + 10 * x[1];
    return i == 700 || i == 333 ? RS_ERR_NUMERIC : RS_OK;
}
static int eval_ok(void *ctx, int thread, long i, const double *x, double *y)
{
    (void)i;
    return eval_sum(ctx, thread, 0, x, y);
}

START_TEST(run_is_thread_count_independent)
{
    const long n = 3000;
    rs_study_input in[2] = {{1.0, 0.3, RS_STUDY_NORMAL}, {5.0, 0.6, RS_STUDY_UNIFORM}};
    rs_study_plan plan = {2, in, n, 5};
    double *y1 = malloc((size_t)n * sizeof *y1), *y2 = malloc((size_t)n * sizeof *y2);
    long failed;
    ck_assert_int_eq(rs_study_run(&plan, 0, n, 1, eval_ok, NULL, NULL, NULL, y1, &failed), RS_OK);
    ck_assert_int_eq(failed, -1);
    ck_assert_int_eq(rs_study_run(&plan, 1000, n, 2, eval_ok, NULL, NULL, NULL, y2 + 1000, &failed), RS_OK);
    ck_assert_int_eq(rs_study_run(&plan, 0, 1000, 2, eval_ok, NULL, NULL, NULL, y2, &failed), RS_OK);
    for (long i = 0; i < n; i++) ck_assert(y1[i] == y2[i]);
    ck_assert_int_eq(rs_study_run(&plan, 0, n, 1, eval_sum, NULL, NULL, NULL, y1, &failed), RS_ERR_NUMERIC);
    ck_assert_int_eq(failed, 333);
    long first, last, covered = 0;
    for (int r = 0; r < 3; r++) {
        rs_study_block(10, r, 3, &first, &last);
        ck_assert_int_eq(first, covered);
        covered = last;
    }
    ck_assert_int_eq(covered, 10);
    free(y1);
    free(y2);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("study");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, normal_quantile_inverts_erfc);
    tcase_add_test(tc, uniforms_are_uniform_and_counter_based);
    tcase_add_test(tc, inputs_have_their_distributions);
    tcase_add_test(tc, statistics_of_a_known_set);
    tcase_add_test(tc, wilson_interval_hand_values);
    tcase_add_test(tc, regression_recovers_a_linear_model);
    tcase_add_test(tc, run_is_thread_count_independent);
    suite_add_tcase(s, tc);
    return rs_test_main(s);
}
