/* test_ccx_cli.c: export ccx / compare ccx as a user runs them: inputs never overwritten, usage
 * refusals before any work, trip cases with --spring (none of it needs ccx itself) */
/* SPDX-License-Identifier: MIT */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rs_test.h"

static void write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    ck_assert_ptr_nonnull(f);
    fputs(text, f);
    fclose(f);
}

/* 1 when the file's bytes are exactly text. */
static int holds(const char *path, const char *text)
{
    FILE *f = fopen(path, "r");
    if (!f) return 0;
    static char buf[1 << 16];
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    buf[n] = '\0';
    fclose(f);
    return strcmp(buf, text) == 0;
}

static const char *const small_case = "spring = { name = \"inner\"; wire_diameter = \"1.6 mm\"; mean_diameter = \"12 mm\";\n"
                                      "  active_coils = 8.0; free_length = \"40 mm\"; installed_length = \"34 mm\";\n"
                                      "  material = { youngs_modulus = \"206 GPa\"; poisson_ratio = 0.3; "
                                      "density = \"7850 kg/m^3\"; }; };\n"
                                      "rotation = { speeds = [\"0 rpm\", \"3300 rpm\"]; };\n";

/* Each refusal: exit 2, one error line naming the option, the case and the ccx results untouched. */
START_TEST(compare_never_overwrites_inputs)
{
    const char *dir = rs_test_tmpdir();
    char cfg[600], res[600], dat[600], png[600];
    snprintf(cfg, sizeof cfg, "%s/c.cfg", dir);
    snprintf(res, sizeof res, "%s/res", dir);
    snprintf(dat, sizeof dat, "%s/res/inner_za0.dat", dir);
    snprintf(png, sizeof png, "%s/x.png", dir);
    write_text(cfg, small_case);
    const char *mk[] = {"export", "ccx", cfg, "-o", res, NULL};
    ck_assert_int_eq(rs_test_run_cli(mk, NULL, NULL), 0);
    write_text(dat, "ccx results stand-in\n");
    const char *onto_case[] = {"compare", "ccx", cfg, res, "--csv", cfg, NULL};
    const char *onto_dat[] = {"compare", "ccx", cfg, res, "--csv", dat, NULL};
    char figure_dat[600];
    snprintf(figure_dat, sizeof figure_dat, "%s/res/inner_za0.png", dir); /* its .dat is ccx's */
    const char *figure_onto_dat[] = {"compare", "ccx", cfg, res, "--plot", figure_dat, NULL};
    const char *bad_plot[] = {"compare", "ccx", cfg, res, "--plot", "x.txt", NULL};
    const char *const *runs[] = {onto_case, onto_dat, figure_onto_dat, bad_plot};
    const char *says[] = {"--csv: is the case file", "--csv: is the ccx results", "--plot (its data file): is the ccx results",
                          "--plot expects a .png, .svg or .pdf file"};
    for (int i = 0; i < 4; i++) {
        char *err = NULL;
        ck_assert_int_eq(rs_test_run_cli(runs[i], NULL, &err), 2);
        ck_assert_msg(strstr(err, says[i]) != NULL, "run %d: %s", i, err);
        ck_assert_msg(strchr(err, '\n') == err + strlen(err) - 1, "run %d: more than one line: %s", i, err);
        free(err);
        ck_assert(holds(cfg, small_case));
        ck_assert(holds(dat, "ccx results stand-in\n"));
    }
    ck_assert(!rs_test_exists(png));
}
END_TEST

/* A trip case: without --spring one line naming the springs and no folder made;
 * with --spring NAME the deck of that spring, its missing folders made. */
START_TEST(export_trip_case_spring)
{
    const char *dir = rs_test_tmpdir();
    char out[600], deck[700];
    snprintf(out, sizeof out, "%s/a/b", dir);
    snprintf(deck, sizeof deck, "%s/outer_za0.inp", out);
    const char *bare[] = {"export", "ccx", rs_test_source_path("cases/trip.cfg"), "-o", out, NULL};
    char *err = NULL;
    ck_assert_int_eq(rs_test_run_cli(bare, NULL, &err), 2);
    ck_assert_msg(strstr(err, "is a trip case: give --spring NAME (springs: \"inner\", \"outer\")") != NULL, "%s", err);
    ck_assert_msg(strchr(err, '\n') == err + strlen(err) - 1, "more than one line: %s", err);
    free(err);
    ck_assert_int_eq(rs_test_dir_entries(dir), 0);
    const char *named[] = {"export", "ccx", rs_test_source_path("cases/trip.cfg"), "--spring", "outer", "-o", out, NULL};
    char *text = NULL;
    ck_assert_int_eq(rs_test_run_cli(named, &text, NULL), 0);
    ck_assert_msg(strstr(text, "spring \"outer\"") != NULL, "%s", text);
    free(text);
    ck_assert(rs_test_exists(deck));
    const char *compare_bare[] = {"compare", "ccx", rs_test_source_path("cases/trip.cfg"), out, NULL};
    ck_assert_int_eq(rs_test_run_cli(compare_bare, NULL, NULL), 2);
}
END_TEST

/* Usage refusals of export: '-' is no folder, --per-coil has fe.per_coil's cap, a deck may not
 * replace the case. */
START_TEST(export_usage)
{
    const char *dir = rs_test_tmpdir();
    char cfg[600];
    snprintf(cfg, sizeof cfg, "%s/inner_za0.inp", dir); /* the name of its own first deck */
    write_text(cfg, small_case);
    char sub[600];
    snprintf(sub, sizeof sub, "%s/d", dir);
    const char *dash[] = {"export", "ccx", cfg, "-o", "-", NULL};
    const char *cap[] = {"export", "ccx", cfg, "-o", sub, "--per-coil", "3001", NULL};
    const char *onto[] = {"export", "ccx", cfg, "-o", dir, NULL};
    const char *const *runs[] = {dash, cap, onto};
    const char *says[] = {"'-' (standard output) cannot hold them", "--per-coil expects a whole number from 6 to 3000",
                          "-o (a deck): is the case file"};
    for (int i = 0; i < 3; i++) {
        char *err = NULL;
        ck_assert_int_eq(rs_test_run_cli(runs[i], NULL, &err), 2);
        ck_assert_msg(strstr(err, says[i]) != NULL, "run %d: %s", i, err);
        free(err);
    }
    ck_assert(holds(cfg, small_case));
    ck_assert_int_eq(rs_test_dir_entries(dir), 1);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("ccx_cli");
    TCase *tc = tcase_create("cli");
    tcase_add_test(tc, compare_never_overwrites_inputs);
    tcase_add_test(tc, export_trip_case_spring);
    tcase_add_test(tc, export_usage);
    suite_add_tcase(s, tc);
    return rs_test_main(s);
}
