/* test_tolerance_cli.c: rotspring tolerance against closed forms, across thread counts, and its bad inputs */
/* SPDX-License-Identifier: MIT */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rs_test.h"

#define RPM (2.0 * 3.14159265358979323846 / 60.0)


/* tolerance CASE --samples N [--seed S] --summary DIR/NAME.csv [--csv DIR/NAME_samples.csv] on threads threads. */
static int run_study(const char *cfg, const char *samples, const char *seed, const char *threads, const char *summary,
                     const char *csv, char **err)
{
    setenv("OMP_NUM_THREADS", threads, 1);
    const char *args[] = {"tolerance", cfg, "--samples", samples, "--seed", seed, "--summary", summary,
                          csv ? "--csv" : NULL, csv, NULL};
    int code = rs_test_run_cli(args, NULL, err);
    unsetenv("OMP_NUM_THREADS");
    return code;
}

/* The exact case (tests/data/tolerance_exact.cfg): static springs, no friction, beta = 0, so the
 * paper's trip speed is omega_2 = sqrt(c / m), c = k l / r_0.  Its one tolerance: the inner
 * plunger's mass uniform over m_0 +- a.  Independently of rotspring:
 *   E[omega]   = sqrt(c) (sqrt(m_0 + a) - sqrt(m_0 - a)) / a,
 *   E[omega^2] = c ln((m_0 + a) / (m_0 - a)) / (2 a),
 *   P(omega > hi) = (c/hi^2 - (m_0 - a)) / 2a,  P(omega < lo) = (m_0 + a - c/lo^2) / 2a,
 *   omega(m_0 -+ a) for the one-at-a-time effects.
 * The Monte Carlo mean and sigma must lie within 3 standard errors (99.7 %), the exact outside
 * fraction within the reported 95 % Wilson interval, the effects to the root tolerance. */
START_TEST(uniform_mass_against_closed_form)
{
    const char *dir = rs_test_tmpdir();
    char sum[512];
    snprintf(sum, sizeof sum, "%s/s.csv", dir);
    char *err = NULL;
    int code = run_study(rs_test_source_path("tests/data/tolerance_exact.cfg"), "10000", "3", "2", sum, NULL, &err);
    ck_assert_msg(code == 0, "exit %d: %s", code, err);
    free(err);
    const double k = 4700, l = 0.006, r0 = 0.00408, m0 = 0.045, a = 0.002, c = k * l / r0;
    double e1 = sqrt(c) * (sqrt(m0 + a) - sqrt(m0 - a)) / a / RPM;
    double e2 = c * log((m0 + a) / (m0 - a)) / (2 * a) / (RPM * RPM);
    double sigma = sqrt(e2 - e1 * e1);
    double n = rs_test_summary_value(sum, "samples", NULL, 0);
    ck_assert(n == 10000);
    double mean = rs_test_summary_value(sum, "mean_rpm", NULL, 0), std = rs_test_summary_value(sum, "std_rpm", NULL, 0);
    ck_assert_msg(fabs(mean - e1) < 3 * sigma / sqrt(n), "mean %.6f against exact %.6f (sigma %.4f)", mean, e1, sigma);
    /* standard error of s: sigma sqrt((kurtosis - 1) / n) / 2; a uniform mass gives a near-uniform
     * speed (kurtosis 1.8): bounded here with kurtosis 2 */
    ck_assert_msg(fabs(std - sigma) < 3 * sigma * sqrt(1.0 / n) / 2, "std %.6f against exact %.6f", std, sigma);
    ck_assert_rel(rs_test_summary_value(sum, "nominal_rpm", NULL, 0), sqrt(c / m0) / RPM, 1e-9);
    ck_assert_rel(rs_test_summary_value(sum, "minus_tol_rpm.inner_plunger.mass", NULL, 0),
                  (sqrt(c / (m0 - a)) - sqrt(c / m0)) / RPM, 1e-6);
    ck_assert_rel(rs_test_summary_value(sum, "plus_tol_rpm.inner_plunger.mass", NULL, 0),
                  (sqrt(c / (m0 + a)) - sqrt(c / m0)) / RPM, 1e-6);
    double lo = 3700 * RPM, hi = 3800 * RPM;
    double p_out = (c / (hi * hi) - (m0 - a)) / (2 * a) + (m0 + a - c / (lo * lo)) / (2 * a);
    double f_lo = rs_test_summary_value(sum, "outside_fraction_ci95_low", NULL, 0),
           f_hi = rs_test_summary_value(sum, "outside_fraction_ci95_high", NULL, 0);
    ck_assert_msg(f_lo <= p_out && p_out <= f_hi, "exact outside fraction %.5f not in %.5f .. %.5f", p_out, f_lo, f_hi);
    /* one tolerance: the regression explains nearly all (omega is nearly linear in m over +-4 %) */
    ck_assert(rs_test_summary_value(sum, "variance_share.inner_plunger.mass", NULL, 0) > 0.998);
    /* the median is omega(m_0); its standard error 1 / (2 f sqrt(n)), f ~ 1 / (sigma sqrt 12) for a
     * near-uniform density */
    ck_assert(fabs(rs_test_summary_value(sum, "p50_rpm", NULL, 0) - sqrt(c / m0) / RPM) <
              3 * sqrt(12.0) * sigma / (2 * sqrt(n)));
}
END_TEST

/* A normal free length (band +-0.3 mm = 3 sigma): omega = sqrt(k (L_0 - L_i) / (m r_0)).  Its
 * mean and sigma by Simpson's rule over +-10 sigma of the normal density (independent of
 * rotspring's generator and quantile); the Monte Carlo within 3 standard errors. */
START_TEST(normal_free_length_against_quadrature)
{
    const char *dir = rs_test_tmpdir();
    char cfg[512], sum[512], line[1024];
    snprintf(cfg, sizeof cfg, "%s/free.cfg", dir);
    snprintf(sum, sizeof sum, "%s/s.csv", dir);
    FILE *in = fopen(rs_test_source_path("tests/data/tolerance_exact.cfg"), "r"), *out = fopen(cfg, "w");
    while (fgets(line, sizeof line, in))
        fputs(strncmp(line, "tolerances", 10) ? line
                                              : "tolerances = ( { setting = \"springs.[0].free_length\"; "
                                                "plus_minus = \"0.3 mm\"; distribution = \"normal\"; } );\n",
              out);
    fclose(in);
    fclose(out);
    char *err = NULL;
    int code = run_study(cfg, "10000", "11", "2", sum, NULL, &err);
    ck_assert_msg(code == 0, "exit %d: %s", code, err);
    free(err);
    const double k = 4700, li = 0.034, r0 = 0.00408, m = 0.045, L0 = 0.040, s = 0.0001;
    double m1 = 0, m2 = 0;
    const int steps = 4000; /* Simpson over [-10, 10] in z */
    for (int i = 0; i <= steps; i++) {
        double z = -10 + 20.0 * i / steps, w = (i == 0 || i == steps) ? 1 : (i % 2 ? 4 : 2);
        double pdf = exp(-0.5 * z * z) / sqrt(2 * 3.14159265358979323846);
        double om = sqrt(k * (L0 + s * z - li) / (m * r0)) / RPM;
        m1 += w * pdf * om;
        m2 += w * pdf * om * om;
    }
    m1 *= 20.0 / steps / 3;
    m2 *= 20.0 / steps / 3;
    double sigma = sqrt(m2 - m1 * m1), n = 10000;
    double mean = rs_test_summary_value(sum, "mean_rpm", NULL, 0), std = rs_test_summary_value(sum, "std_rpm", NULL, 0);
    ck_assert_msg(fabs(mean - m1) < 3 * sigma / sqrt(n), "mean %.6f against %.6f (sigma %.4f)", mean, m1, sigma);
    ck_assert_msg(fabs(std - sigma) < 3 * sigma / sqrt(2 * n), "std %.6f against %.6f", std, sigma);
}
END_TEST

/* The shipped study: its nominal point is `trip --method paper` of cases/trip.cfg (the same
 * bolt) to rounding; 1 and 2 threads write the same samples byte for byte; another seed
 * other samples. */
START_TEST(shipped_study_nominal_and_thread_independence)
{
    const char *dir = rs_test_tmpdir();
    char s1[512], s2[512], s3[512], c1[512], c2[512], c3[512], trip[512];
    snprintf(s1, sizeof s1, "%s/s1.csv", dir);
    snprintf(s2, sizeof s2, "%s/s2.csv", dir);
    snprintf(s3, sizeof s3, "%s/s3.csv", dir);
    snprintf(c1, sizeof c1, "%s/c1.csv", dir);
    snprintf(c2, sizeof c2, "%s/c2.csv", dir);
    snprintf(c3, sizeof c3, "%s/c3.csv", dir);
    snprintf(trip, sizeof trip, "%s/trip.csv", dir);
    char cfg[4200];
    snprintf(cfg, sizeof cfg, "%s", rs_test_source_path("cases/trip_tolerance.cfg"));
    ck_assert_int_eq(run_study(cfg, "300", "5", "1", s1, c1, NULL), 0);
    ck_assert_int_eq(run_study(cfg, "300", "5", "2", s2, c2, NULL), 0);
    ck_assert_int_eq(run_study(cfg, "300", "6", "2", s3, c3, NULL), 0);
    char *a = rs_test_read_file(c1, NULL), *b = rs_test_read_file(c2, NULL), *c = rs_test_read_file(c3, NULL);
    ck_assert(a && b && c && strlen(a) > 300 * 20);
    ck_assert_msg(strcmp(a, b) == 0, "1 and 2 threads wrote different samples");
    ck_assert(strcmp(a, c) != 0);
    ck_assert(rs_test_summary_value(s1, "mean_rpm", NULL, 0) == rs_test_summary_value(s2, "mean_rpm", NULL, 0));
    ck_assert(rs_test_summary_value(s1, "p99865_rpm", NULL, 0) == rs_test_summary_value(s2, "p99865_rpm", NULL, 0));
    /* the sequences add up to the samples, the same for any thread count */
    static const char *const seqs[] = {"none", "inner_first_then_both", "both_at_once", "outer_lifts_during_inner_travel",
                                       "inner_first_impact_assisted", "outer_reseated"};
    double total = 0;
    for (int k = 0; k < 6; k++) {
        char key[96];
        snprintf(key, sizeof key, "sequence_samples.%s", seqs[k]);
        double v = rs_test_summary_value(s1, key, NULL, 0);
        ck_assert_msg(v >= 0 && v == rs_test_summary_value(s2, key, NULL, 0), "%s", key);
        total += v;
    }
    ck_assert(total == 300);
    const char *args[] = {"trip", rs_test_source_path("cases/trip.cfg"), "--method", "paper", "--summary", trip, NULL};
    ck_assert_int_eq(rs_test_run_cli(args, NULL, NULL), 0);
    ck_assert_rel(rs_test_summary_value(s1, "nominal_rpm", NULL, 0), rs_test_summary_value(trip, "paper_trip_rpm", NULL, 0),
                  1e-13);
    int cols, rows;
    char why[512], header[16][256];
    ck_assert_msg(rs_test_csv_check(c1, 0, header, 16, &cols, &rows, why, sizeof why) == 0, "%s", why);
    ck_assert_int_eq(rows, 300);
    ck_assert_int_eq(cols, 12); /* sample, 10 tolerances, trip_rpm */
    ck_assert_str_eq(header[1], "springs.[0].wire_diameter [mm]");
    free(a);
    free(b);
    free(c);
}
END_TEST

/* Bad tolerance entries are case errors (FILE:LINE: error: SETTING: what) for tolerance too,
 * exit 1, nothing written; and the usage errors. */
START_TEST(bad_tolerances_and_usage)
{
    rs_bad_case *bad;
    int n = rs_test_bad_cases("bad_trip_tol_", NULL, &bad);
    rs_test_expect_bad_cases("tolerance", bad, n);
    free(bad);
    ck_assert_int_ge(n, 9);
    char trip[4200], tol[4200]; /* rs_test_source_path's buffer is static */
    snprintf(trip, sizeof trip, "%s", rs_test_source_path("cases/trip.cfg"));
    snprintf(tol, sizeof tol, "%s", rs_test_source_path("cases/trip_tolerance.cfg"));
    char *err = NULL;
    const char *none[] = {"tolerance", trip, NULL};
    ck_assert_int_eq(rs_test_run_cli(none, NULL, &err), 1);
    ck_assert_ptr_nonnull(strstr(err, "tolerances: the case has no tolerances"));
    free(err);
    const char *few[] = {"tolerance", tol, "--samples", "5", NULL};
    ck_assert_int_eq(rs_test_run_cli(few, NULL, NULL), 2);
    const char *both[] = {"tolerance", tol, "--method", "both", NULL};
    ck_assert_int_eq(rs_test_run_cli(both, NULL, NULL), 2);
    const char *seed[] = {"tolerance", tol, "--seed", "-1", NULL};
    ck_assert_int_eq(rs_test_run_cli(seed, NULL, NULL), 2);
}
END_TEST

/* The k-th comma-separated field of line (0-based) as a number. */
static double field(const char *line, int k)
{
    for (int i = 0; i < k && line; i++) line = strchr(line, ',') ? strchr(line, ',') + 1 : NULL;
    return line ? strtod(line, NULL) : NAN;
}

/* spring_model = "curves:..." with spring tolerances: each sample is its closed form times the
 * nominal curves' FE / closed-form ratio.  With curve tables of the 64-element bar, which agrees
 * with the closed form to about 1e-6, every sample's trip speed must equal the closed-form
 * study's to 1e-5 relative (were the samples' springs lost on the way, they would all sit at
 * the nominal speed, 1 % off); and the nominal point equals `trip` of the curves case. */
START_TEST(curves_case_by_the_ratio)
{
    char dir[4200], cfg[4400], fe_csv[4400], cf_csv[4400], tab[4400], trip[4400], line[2048];
    snprintf(dir, sizeof dir, "%s", rs_test_tmpdir());
    char src_trip[4200], src_tol[4200];
    snprintf(src_trip, sizeof src_trip, "%s", rs_test_source_path("cases/trip.cfg"));
    snprintf(src_tol, sizeof src_tol, "%s", rs_test_source_path("cases/trip_tolerance.cfg"));
    const char *springs[] = {"inner", "outer"};
    for (int i = 0; i < 2; i++) {
        snprintf(tab, sizeof tab, "%s/%s_bar.csv", dir, springs[i]);
        const char *args[] = {"curve", src_trip, "--spring", springs[i], "--model", "bar", "-o", tab, NULL};
        ck_assert_int_eq(rs_test_run_cli(args, NULL, NULL), 0);
    }
    snprintf(cfg, sizeof cfg, "%s/bar.cfg", dir);
    FILE *in = fopen(src_tol, "r"), *out = fopen(cfg, "w");
    while (fgets(line, sizeof line, in))
        fputs(strncmp(line, "spring_model", 12) ? line : "spring_model = \"curves:inner_bar.csv,outer_bar.csv\";\n", out);
    fclose(in);
    fclose(out);
    snprintf(fe_csv, sizeof fe_csv, "%s/fe.csv", dir);
    snprintf(cf_csv, sizeof cf_csv, "%s/cf.csv", dir);
    snprintf(trip, sizeof trip, "%s/trip.csv", dir);
    char s1[4400], s2[4400];
    snprintf(s1, sizeof s1, "%s/s1.csv", dir);
    snprintf(s2, sizeof s2, "%s/s2.csv", dir);
    char *err = NULL, *report = NULL;
    setenv("OMP_NUM_THREADS", "2", 1);
    const char *a1[] = {"tolerance", cfg, "--samples", "100", "--csv", fe_csv, "--summary", s1, NULL};
    int code = rs_test_run_cli(a1, &report, &err);
    unsetenv("OMP_NUM_THREADS");
    ck_assert_msg(code == 0, "exit %d: %s", code, err);
    ck_assert_ptr_nonnull(strstr(report, "FE / closed-form ratio"));
    ck_assert_int_eq(run_study(src_tol, "100", "1", "2", s2, cf_csv, NULL), 0);
    FILE *fa = fopen(fe_csv, "r"), *fb = fopen(cf_csv, "r");
    char la[4096], lb[4096];
    int rows = 0;
    ck_assert(fgets(la, sizeof la, fa) && fgets(lb, sizeof lb, fb)); /* headers */
    double spread = 0;
    while (fgets(la, sizeof la, fa) && fgets(lb, sizeof lb, fb)) {
        double ya = field(la, 11), yb = field(lb, 11);
        ck_assert_rel(ya, yb, 1e-5);
        spread = fmax(spread, fabs(yb - rs_test_summary_value(s2, "nominal_rpm", NULL, 0)));
        rows++;
    }
    fclose(fa);
    fclose(fb);
    ck_assert_int_eq(rows, 100);
    ck_assert(spread > 30); /* the samples do scatter */
    const char *a2[] = {"trip", cfg, "--method", "paper", "--summary", trip, NULL};
    ck_assert_int_eq(rs_test_run_cli(a2, NULL, NULL), 0);
    ck_assert_rel(rs_test_summary_value(s1, "nominal_rpm", NULL, 0), rs_test_summary_value(trip, "paper_trip_rpm", NULL, 0),
                  1e-12);
    free(err);
    free(report);
}
END_TEST

/* --fe-per-sample against the ratio: a coarse linear helix table for the inner spring (12 per
 * coil, 3 x 6 x 3 points: fast) and a bar table for the outer one, the inner wire diameter
 * varied by +-0.005 mm.  Both give the same nominal point (to 1e-7); the one-at-a-time effects (19 rpm)
 * agree within 5 % (the ratio misses how the FE / closed-form ratio itself changes with the
 * wire, 3.7 % for this coarse helix); every sample within 5 % of its distance from the nominal
 * speed. */
START_TEST(fe_per_sample_agrees_with_the_ratio)
{
    char dir[4200], tab[4400], cfg[4400], a_csv[4400], b_csv[4400], sa[4400], sb[4400], line[2048];
    snprintf(dir, sizeof dir, "%s", rs_test_tmpdir());
    char src_trip[4200];
    snprintf(src_trip, sizeof src_trip, "%s", rs_test_source_path("cases/trip.cfg"));
    snprintf(tab, sizeof tab, "%s/ih.csv", dir);
    const char *c1[] = {"curve", src_trip, "--spring", "inner", "--model", "helix", "--elements", "12", "--lengths", "3",
                        "--speeds", "6", "--positions", "3", "--linear", "-o", tab, NULL};
    ck_assert_int_eq(rs_test_run_cli(c1, NULL, NULL), 0);
    snprintf(tab, sizeof tab, "%s/ob.csv", dir);
    const char *c2[] = {"curve", src_trip, "--spring", "outer", "--model", "bar", "-o", tab, NULL};
    ck_assert_int_eq(rs_test_run_cli(c2, NULL, NULL), 0);
    snprintf(cfg, sizeof cfg, "%s/small.cfg", dir);
    FILE *in = fopen(src_trip, "r"), *out = fopen(cfg, "w");
    while (fgets(line, sizeof line, in))
        fputs(strncmp(line, "spring_model", 12) ? line : "spring_model = \"curves:ih.csv,ob.csv\";\n", out);
    fputs("tolerances = ( { setting = \"springs.[0].wire_diameter\"; plus_minus = \"0.005 mm\"; } );\n", out);
    fclose(in);
    fclose(out);
    snprintf(a_csv, sizeof a_csv, "%s/a.csv", dir);
    snprintf(b_csv, sizeof b_csv, "%s/b.csv", dir);
    snprintf(sa, sizeof sa, "%s/sa.csv", dir);
    snprintf(sb, sizeof sb, "%s/sb.csv", dir);
    char *report = NULL;
    const char *r1[] = {"tolerance", cfg, "--samples", "20", "--fe-per-sample", "--csv", a_csv, "--summary", sa, NULL};
    ck_assert_int_eq(rs_test_run_cli(r1, &report, NULL), 0);
    ck_assert_ptr_nonnull(strstr(report, "regenerated for every sample"));
    free(report);
    const char *r2[] = {"tolerance", cfg, "--samples", "20", "--csv", b_csv, "--summary", sb, NULL};
    ck_assert_int_eq(rs_test_run_cli(r2, NULL, NULL), 0);
    double nominal = rs_test_summary_value(sa, "nominal_rpm", NULL, 0);
    /* the regenerated nominal table against the one `curve` wrote: the same FE model, up to the
     * linear sweep's checked reduced model (docs/benchmark.md, about 1e-8) */
    ck_assert_rel(nominal, rs_test_summary_value(sb, "nominal_rpm", NULL, 0), 1e-7);
    const char *keys[] = {"minus_tol_rpm.springs.[0].wire_diameter", "plus_tol_rpm.springs.[0].wire_diameter"};
    for (int k = 0; k < 2; k++) {
        double fe = rs_test_summary_value(sa, keys[k], NULL, 0), ratio = rs_test_summary_value(sb, keys[k], NULL, 0);
        ck_assert_msg(fabs(fe) > 5, "%s = %g: the wire should matter", keys[k], fe);
        ck_assert_rel(ratio, fe, 0.05);
    }
    FILE *fa = fopen(a_csv, "r"), *fb = fopen(b_csv, "r");
    char la[1024], lb[1024];
    ck_assert(fgets(la, sizeof la, fa) && fgets(lb, sizeof lb, fb));
    int rows = 0;
    while (fgets(la, sizeof la, fa) && fgets(lb, sizeof lb, fb)) {
        double ya = field(la, 2), yb = field(lb, 2);
        ck_assert_msg(fabs(ya - yb) <= 0.05 * fabs(ya - nominal) + 1e-6, "sample %d: %.6f (FE) against %.6f (ratio)",
                      rows, ya, yb);
        rows++;
    }
    fclose(fa);
    fclose(fb);
    ck_assert_int_eq(rows, 20);
}
END_TEST

/* --plot draws the histogram and tornado and keeps its .gp and .dat (gnuplot is a build requirement). */
START_TEST(plot_keeps_script_and_data)
{
    const char *dir = rs_test_tmpdir();
    char png[512], gp[512], dat[512];
    snprintf(png, sizeof png, "%s/study.png", dir);
    snprintf(gp, sizeof gp, "%s/study.gp", dir);
    snprintf(dat, sizeof dat, "%s/study.dat", dir);
    const char *args[] = {"tolerance", rs_test_source_path("cases/trip_tolerance.cfg"), "--samples", "100", "--plot",
                          png, NULL};
    char *err = NULL;
    int code = rs_test_run_cli(args, NULL, &err);
    ck_assert_msg(code == 0, "exit %d: %s", code, err);
    free(err);
    ck_assert(rs_test_exists(png) && rs_test_exists(gp) && rs_test_exists(dat));
}
END_TEST

/* cases/trip.cfg with one more line: its path in cfg, the added line's number returned. */
static int trip_case_plus(const char *cfg, const char *extra)
{
    FILE *in = fopen(rs_test_source_path("cases/trip.cfg"), "r"), *out = fopen(cfg, "w");
    ck_assert(in && out);
    char line[2048];
    int n = 0;
    while (fgets(line, sizeof line, in)) {
        fputs(line, out);
        n++;
    }
    fprintf(out, "%s\n", extra);
    fclose(in);
    fclose(out);
    return n + 1;
}

/* A point the study cannot evaluate is one error line at the tolerance that put it there: a
 * one-at-a-time point at the entry's line (gravity 0 +- 1 m/s^2 reaches -1 m/s^2), a sample
 * beyond +-3 sigma at the tolerances list (a normal free length 40 +- 5.9 mm gets below the
 * installed 34 mm in about 1 of 900 samples).  Both gave two lines without a line number. */
START_TEST(failing_points_are_one_line)
{
    const char *dir = rs_test_tmpdir();
    char cfg[512], sum[512], want[1024];
    snprintf(cfg, sizeof cfg, "%s/t.cfg", dir);
    snprintf(sum, sizeof sum, "%s/s.csv", dir);
    static const struct {
        const char *tolerances, *samples, *message;
    } runs[] = {
        {"tolerances = ( { setting = \"environment.gravity\"; plus_minus = \"1 m/s^2\"; } );", "10",
         "error: tolerances.[0].plus_minus: environment.gravity = -1 m/s^2 at its -tol: environment.gravity: must "
         "not be negative"},
        {"tolerances = ( { setting = \"springs.[0].free_length\"; plus_minus = \"5.9 mm\"; } );", "10000",
         "error: tolerances: the study stops at sample "},
    };
    for (size_t i = 0; i < sizeof runs / sizeof runs[0]; i++) {
        int line = trip_case_plus(cfg, runs[i].tolerances);
        snprintf(want, sizeof want, "%s:%d: %s", cfg, line, runs[i].message);
        char *err = NULL;
        int code = run_study(cfg, runs[i].samples, "1", "2", sum, NULL, &err);
        ck_assert_msg(code == 1, "run %zu: exit %d", i, code);
        const char *at = strstr(err, want);
        ck_assert_msg(at != NULL, "run %zu: no \"%s\" in\n%s", i, want, err);
        ck_assert_msg(strstr(err, "error:") == strstr(at, "error:") && !strstr(strstr(at, "error:") + 6, "error:"),
                      "run %zu: more than one error line:\n%s", i, err);
        ck_assert_msg(!rs_test_exists(sum), "run %zu wrote its summary", i);
        if (i == 1) ck_assert_ptr_nonnull(strstr(at, "installed_length: exceeds free_length"));
        free(err);
    }
}
END_TEST

/* No sample trips (the simulation gives up at spindle.end_speed below every trip): exit 5 with
 * one error at the tolerances list's line (it had no line number). */
START_TEST(no_sample_trips_is_a_physics_refusal)
{
    char cfg[512], sum[512];
    snprintf(cfg, sizeof cfg, "%s/notrip.cfg", rs_test_tmpdir());
    snprintf(sum, sizeof sum, "%s/s.csv", rs_test_tmpdir());
    FILE *in = fopen(rs_test_source_path("cases/trip_tolerance.cfg"), "r"), *out = fopen(cfg, "w");
    ck_assert(in && out);
    char line[2048];
    int n = 0, tolerances_line = 0;
    while (fgets(line, sizeof line, in)) {
        n++;
        if (!strncmp(line, "tolerances", 10)) tolerances_line = n;
        if (!strncmp(line, "spindle = {", 11))
            fputs("spindle = { start = \"3000 rpm\"; acceleration = \"20 rad/s^2\"; end_speed = \"3100 rpm\"; };\n", out);
        else
            fputs(line, out);
    }
    fclose(in);
    fclose(out);
    setenv("OMP_NUM_THREADS", "1", 1);
    const char *args[] = {"tolerance", cfg, "--samples", "10", "--method", "dynamic", "--summary", sum, NULL};
    char *err = NULL, want[1024];
    int code = rs_test_run_cli(args, NULL, &err);
    unsetenv("OMP_NUM_THREADS");
    snprintf(want, sizeof want, "%s:%d: error: tolerances: no sample trips", cfg, tolerances_line);
    ck_assert_msg(code == 5 && strstr(err, want), "exit %d, no \"%s\" in\n%s", code, want, err);
    ck_assert(!rs_test_exists(sum));
    free(err);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("tolerance_cli");
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, 300);
    tcase_add_test(tc, uniform_mass_against_closed_form);
    tcase_add_test(tc, normal_free_length_against_quadrature);
    tcase_add_test(tc, shipped_study_nominal_and_thread_independence);
    tcase_add_test(tc, bad_tolerances_and_usage);
    tcase_add_test(tc, failing_points_are_one_line);
    tcase_add_test(tc, no_sample_trips_is_a_physics_refusal);
    tcase_add_test(tc, plot_keeps_script_and_data);
    tcase_add_test(tc, curves_case_by_the_ratio);
    tcase_add_test(tc, fe_per_sample_agrees_with_the_ratio);
    suite_add_tcase(s, tc);
    return rs_test_main(s);
}
