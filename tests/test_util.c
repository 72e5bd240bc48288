/* test_util.c: unit parsing, diagnostics, atomic output files */
/* SPDX-License-Identifier: MIT */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rs_test.h"
#include "rs_util.h"

static double parse_ok(const char *text, rs_dim dim)
{
    double v = -1;
    char why[256];
    int st = rs_unit_parse(text, dim, &v, why, sizeof why);
    ck_assert_msg(st == RS_OK, "\"%s\" refused: %s", text, why);
    return v;
}

START_TEST(units_convert)
{
    /* conversion factors from the SI brochure / NIST SP 811 */
    ck_assert_rel(parse_ok("1.6 mm", RS_DIM_LENGTH), 1.6e-3, 1e-15);
    ck_assert_rel(parse_ok("206 GPa", RS_DIM_PRESSURE), 206e9, 1e-15);
    ck_assert_rel(parse_ok("7850 kg/m^3", RS_DIM_DENSITY), 7850.0, 1e-15);
    ck_assert_rel(parse_ok("7.85 g/cm^3", RS_DIM_DENSITY), 7850.0, 1e-14);
    ck_assert_rel(parse_ok("3000 rpm", RS_DIM_ANGULAR_SPEED), 100.0 * RS_PI, 1e-15);
    ck_assert_rel(parse_ok("50 Hz", RS_DIM_ANGULAR_SPEED), 100.0 * RS_PI, 1e-15);
    ck_assert_rel(parse_ok("4.7 N/mm", RS_DIM_STIFFNESS), 4700.0, 1e-15);
    ck_assert_rel(parse_ok("5.95 g", RS_DIM_MASS), 5.95e-3, 1e-15);
    ck_assert_rel(parse_ok("20 rad/s^2", RS_DIM_ANGULAR_ACCEL), 20.0, 1e-15);
    ck_assert_rel(parse_ok("60 rpm/s", RS_DIM_ANGULAR_ACCEL), 2.0 * RS_PI, 1e-15);
    ck_assert_rel(parse_ok("1 in", RS_DIM_LENGTH), 0.0254, 1e-15);
    ck_assert_rel(parse_ok("1 lbf/in", RS_DIM_STIFFNESS), 4.4482216152605 / 0.0254, 1e-14);
    ck_assert_rel(parse_ok("2 \xc2\xb5m", RS_DIM_LENGTH), 2e-6, 1e-15);
    ck_assert_rel(parse_ok("  0.5  ", RS_DIM_LENGTH), 0.5, 0);  /* plain number = SI */
    ck_assert_rel(parse_ok("-17 mm", RS_DIM_LENGTH), -0.017, 1e-15);
    ck_assert_rel(parse_ok("1e-3 m", RS_DIM_LENGTH), 1e-3, 1e-15);
}
END_TEST

/* The speed table of docs/theory.md "Units": without an angle a rotational
 * speed counts revolutions (n in EN/DIN drawings), with one it is that angle
 * per time (issue 8, item 8). */
START_TEST(speed_units_count_revolutions)
{
    const double rpm6000 = 6000.0 * 2.0 * RS_PI / 60.0; /* 200 pi rad/s */
    const char *rev_per_min[] = {"6000 rpm", "6000 1/min", "6000 min^-1", "6000 rev/min", "100 1/s",
                                 "100 s^-1",  "100 Hz",     "100 rev/s",   "0.1 kHz",     "360000 1/h"};
    for (size_t i = 0; i < sizeof rev_per_min / sizeof rev_per_min[0]; i++)
        ck_assert_rel(parse_ok(rev_per_min[i], RS_DIM_ANGULAR_SPEED), rpm6000, 1e-14);
    ck_assert_rel(parse_ok("100 rad/s", RS_DIM_ANGULAR_SPEED), 100.0, 1e-15);
    ck_assert_rel(parse_ok("6000 rad/min", RS_DIM_ANGULAR_SPEED), 100.0, 1e-15);
    ck_assert_rel(parse_ok("360 deg/s", RS_DIM_ANGULAR_SPEED), 2.0 * RS_PI, 1e-15);
    ck_assert_rel(parse_ok("100", RS_DIM_ANGULAR_SPEED), 100.0, 0); /* bare = SI rad/s */
    /* accelerations follow the same rule */
    ck_assert_rel(parse_ok("1 1/s^2", RS_DIM_ANGULAR_ACCEL), 2.0 * RS_PI, 1e-15);
    ck_assert_rel(parse_ok("1 rev/s^2", RS_DIM_ANGULAR_ACCEL), 2.0 * RS_PI, 1e-15);
    ck_assert_rel(parse_ok("1 rad/s^2", RS_DIM_ANGULAR_ACCEL), 1.0, 1e-15);
    /* other quantities are not affected: 1/min is not a time */
    ck_assert_int_eq(rs_unit_parse("2 1/min", RS_DIM_TIME, &(double){0}, NULL, 0), RS_ERR_INPUT);
    ck_assert_int_eq(rs_unit_has_unit("40"), 0);
    ck_assert_int_eq(rs_unit_has_unit(" 40 "), 0);
    ck_assert_int_eq(rs_unit_has_unit("40 mm"), 1);
}
END_TEST

/* the trip environment's units (issue 9): temperature with the Celsius
 * offset (ITS-90: 0 degC = 273.15 K), angles, micrometres, viscosity */
START_TEST(units_environment)
{
    ck_assert_rel(parse_ok("80 degC", RS_DIM_TEMPERATURE), 353.15, 1e-15);
    ck_assert_rel(parse_ok("-40 degC", RS_DIM_TEMPERATURE), 233.15, 1e-15);
    ck_assert_rel(parse_ok("293.15 K", RS_DIM_TEMPERATURE), 293.15, 1e-15);
    /* in a compound degC is an interval of one kelvin, no offset */
    ck_assert_rel(parse_ok("-2.5e-4 1/degC", RS_DIM_PER_KELVIN), -2.5e-4, 1e-15);
    ck_assert_rel(parse_ok("1.2e-5 1/K", RS_DIM_PER_KELVIN), 1.2e-5, 1e-15);
    ck_assert_rel(parse_ok("-20 MPa/K", RS_DIM_PRESSURE_PER_KELVIN), -20e6, 1e-15);
    ck_assert_rel(parse_ok("90 deg", RS_DIM_ANGLE), 0.5 * RS_PI, 1e-15);
    ck_assert_rel(parse_ok("1.5 rad", RS_DIM_ANGLE), 1.5, 0);
    ck_assert_rel(parse_ok("25 um", RS_DIM_LENGTH), 25e-6, 1e-15);
    ck_assert_rel(parse_ok("9.80665 m/s^2", RS_DIM_ACCELERATION), 9.80665, 0);
    ck_assert_rel(parse_ok("30 mPa s", RS_DIM_VISCOSITY), 0.03, 1e-15);
    ck_assert_rel(parse_ok("0.03 Pa*s", RS_DIM_VISCOSITY), 0.03, 1e-15);
    double v = 0;
    char why[256];
    ck_assert_int_eq(rs_unit_parse("80 degC", RS_DIM_LENGTH, &v, why, sizeof why), RS_ERR_INPUT);
    ck_assert_msg(strstr(why, "is a temperature, expected a length"), "%s", why);
    ck_assert_int_eq(rs_unit_parse("1e-5 1/K", RS_DIM_TEMPERATURE, &v, why, sizeof why), RS_ERR_INPUT);
    ck_assert_int_eq(rs_unit_parse("5 mm", RS_DIM_TEMPERATURE, &v, why, sizeof why), RS_ERR_INPUT);
    ck_assert_int_eq(rs_unit_parse("5 K", RS_DIM_NONE, &v, why, sizeof why), RS_ERR_INPUT);
}
END_TEST

static void parse_bad(const char *text, rs_dim dim, const char *why_part)
{
    double v = 42;
    char why[256];
    int st = rs_unit_parse(text, dim, &v, why, sizeof why);
    ck_assert_msg(st == RS_ERR_INPUT, "\"%s\" accepted", text);
    ck_assert_msg(strstr(why, why_part), "\"%s\": reason \"%s\" lacks \"%s\"", text, why, why_part);
    ck_assert(v == 42); /* untouched on failure */
}

START_TEST(units_refuse)
{
    parse_bad("1.6 N", RS_DIM_LENGTH, "is a force, expected a length");
    parse_bad("12 mmm", RS_DIM_LENGTH, "unknown unit 'mmm'");
    parse_bad("nan mm", RS_DIM_LENGTH, "expected a number");
    parse_bad("inf mm", RS_DIM_LENGTH, "expected a number");
    parse_bad("0x10 mm", RS_DIM_LENGTH, "decimal");
    parse_bad("1e400 m", RS_DIM_LENGTH, "out of range");
    parse_bad("", RS_DIM_LENGTH, "expected a number");
    parse_bad("mm", RS_DIM_LENGTH, "expected a number");
    parse_bad("3 kg/", RS_DIM_DENSITY, "operator");
    parse_bad("3 /m", RS_DIM_DENSITY, "misplaced");
    parse_bad("3 m^x", RS_DIM_LENGTH, "bad power");
    parse_bad("1 kN*m/rad", RS_DIM_STIFFNESS, "expected a spring rate");
    parse_bad("8 coils", RS_DIM_NONE, "unknown unit");
}
END_TEST

START_TEST(diag_format)
{
    rs_diag *d = rs_diag_alloc();
    rs_diag_error(d, "a.cfg", 14, "spring.wire_diameter", "must be positive (got \"%s\")", "-1.2 mm");
    rs_diag_warning(d, "a.cfg", 0, NULL, "two\nlines");
    ck_assert_str_eq(d->text[0], "a.cfg:14: error: spring.wire_diameter: must be positive (got \"-1.2 mm\")");
    ck_assert_str_eq(d->text[1], "a.cfg: warning: two lines");
    ck_assert_int_eq(d->n_errors, 1);
    for (int i = 0; i < RS_DIAG_MAX + 5; i++) rs_diag_error(d, "x", 1, NULL, "e%d", i);
    ck_assert_int_eq(d->n, RS_DIAG_MAX);
    ck_assert(rs_diag_full(d));
    rs_diag_free(d);
    ck_assert_int_eq(rs_edit_distance("wire_diamter", "wire_diameter"), 1);
    ck_assert_int_eq(rs_edit_distance("", "abc"), 3);
    ck_assert_str_eq(rs_strerror(RS_CRITICAL), "at or past the rotational critical speed");
    ck_assert_int_eq(rs_status_exit_code(RS_ERR_INPUT), 1);
    ck_assert_int_eq(rs_status_exit_code(RS_ERR_USAGE), 2);
    ck_assert_int_eq(rs_status_exit_code(RS_ERR_IO), 4);
}
END_TEST

/* annotate adds context to the errors only; fold makes the errors from an index one line at a
 * better place, keeping the warnings and the first error's text */
START_TEST(diag_annotate_and_fold)
{
    rs_diag *d = rs_diag_alloc();
    rs_diag_error(d, "a.cfg", 3, "x", "before");
    int from = d->n;
    rs_diag_error(d, "--set", 0, "k", "bad");
    rs_diag_warning(d, "a.cfg", 4, "w", "careful");
    rs_diag_annotate(d, from, " (step %d)", 2);
    ck_assert_str_eq(d->text[0], "a.cfg:3: error: x: before");
    ck_assert_str_eq(d->text[1], "--set: error: k: bad (step 2)");
    ck_assert_str_eq(d->text[2], "a.cfg:4: warning: w: careful");
    rs_diag_error(d, "a.cfg", 0, "y", "second");
    rs_diag_fold(d, from, "a.cfg", 9, "tolerances", "sample %d", 7);
    ck_assert_int_eq(d->n, 3);
    ck_assert_int_eq(d->n_errors, 2);
    ck_assert_int_eq(d->n_warnings, 1);
    ck_assert_str_eq(d->text[1], "a.cfg:4: warning: w: careful");
    ck_assert_str_eq(d->text[2], "a.cfg:9: error: tolerances: sample 7: k: bad (step 2) (and 1 more)");
    rs_diag_fold(d, d->n, "a.cfg", 1, NULL, "nothing to fold");
    ck_assert_str_eq(d->text[3], "a.cfg:1: error: nothing to fold");
    rs_diag_free(d);
}
END_TEST

static char *read_all(const char *path)
{
    FILE *f = fopen(path, "r");
    if (!f) return NULL;
    static char buf[256];
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    buf[n] = '\0';
    fclose(f);
    return buf;
}

START_TEST(outfile_atomic)
{
    char path[512];
    const char *dir = rs_test_tmpdir();
    snprintf(path, sizeof path, "%s/sub/out.csv", dir);
    rs_diag *d = rs_diag_alloc();
    rs_outfile o;
    ck_assert_int_eq(rs_outfile_open(&o, path, d), RS_OK);
    fputs("first\n", o.f);
    ck_assert(!rs_test_exists(path)); /* nothing visible before commit */
    ck_assert_int_eq(rs_outfile_commit(&o, d), RS_OK);
    ck_assert_str_eq(read_all(path), "first\n");
    /* a failed second run leaves the first output intact and no temporary */
    ck_assert_int_eq(rs_outfile_open(&o, path, d), RS_OK);
    fputs("second, half-writ", o.f);
    rs_outfile_abort(&o);
    ck_assert_str_eq(read_all(path), "first\n");
    char sub[512];
    snprintf(sub, sizeof sub, "%s/sub", dir);
    ck_assert_int_eq(rs_test_dir_entries(sub), 1);
    /* an unwritable destination is an I/O error with a message */
    ck_assert_int_eq(rs_outfile_open(&o, "/proc/no/such/dir/x.csv", d), RS_ERR_IO);
    ck_assert_int_eq(d->n_errors, 1);
    rs_diag_free(d);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("util");
    TCase *tc = tcase_create("units");
    tcase_add_test(tc, units_convert);
    tcase_add_test(tc, diag_annotate_and_fold);
    tcase_add_test(tc, speed_units_count_revolutions);
    tcase_add_test(tc, units_refuse);
    tcase_add_test(tc, units_environment);
    suite_add_tcase(s, tc);
    tc = tcase_create("diag");
    tcase_add_test(tc, diag_format);
    suite_add_tcase(s, tc);
    tc = tcase_create("outfile");
    tcase_add_test(tc, outfile_atomic);
    suite_add_tcase(s, tc);
    return rs_test_main(s);
}
