/* test_extreme.c: every command on extreme but accepted inputs prints and writes no NaN or Inf */
/* SPDX-License-Identifier: MIT */
#include <ctype.h>
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "rs_test.h"

/* The inputs at the edges of the plausible ranges (src/case/cfg.c) are
 * tests/data/extreme_*.cfg (verify cases) and extreme_trip_*.cfg (trip
 * cases).  Whatever a command decides about them (a result, a refusal, a
 * warning), no number it prints or writes may be NaN or Inf (issue 8,
 * item 12). */

/* First "nan" or "inf" word (any case, optional sign; "infinity" too) in text, or NULL. */
static const char *non_finite_word(const char *text)
{
    for (const char *p = text; *p; p++) {
        if (p > text && (isalnum((unsigned char)p[-1]) || p[-1] == '_')) continue;
        size_t n = 0;
        if (!strncasecmp(p, "nan", 3)) n = 3;
        else if (!strncasecmp(p, "infinity", 8)) n = 8;
        else if (!strncasecmp(p, "inf", 3)) n = 3;
        if (n && !(isalnum((unsigned char)p[n]) || p[n] == '_')) return p;
    }
    return NULL;
}


static void assert_finite_text(const char *what, const char *text)
{
    const char *hit = text ? non_finite_word(text) : NULL;
    ck_assert_msg(hit == NULL, "%s prints a non-finite number: \"%.60s\"", what, hit ? hit : "");
}

/* Run args; its stdout, stderr and every file in dir must be finite; the
 * exit code must be a documented one (no crash). */
static void run_and_scan(const char *const *args, const char *dir)
{
    char *out = NULL, *err = NULL, what[600];
    int code = rs_test_run_cli(args, &out, &err);
    snprintf(what, sizeof what, "rotspring %s %s", args[0], args[1]);
    ck_assert_msg(code == 0 || code == 1 || code == 3 || code == 5, "%s: exit %d\n%s", what, code, err);
    assert_finite_text(what, out);
    assert_finite_text(what, err);
    free(out);
    free(err);
    DIR *dp = opendir(dir);
    ck_assert_ptr_nonnull(dp);
    struct dirent *e;
    while ((e = readdir(dp))) {
        if (e->d_name[0] == '.') continue;
        char path[4400], label[5000];
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        snprintf(label, sizeof label, "%s: file %s", what, e->d_name);
        if (strstr(e->d_name, ".png")) continue; /* binary */
        char *text = rs_test_read_file(path, NULL);
        assert_finite_text(label, text);
        free(text);
        remove(path);
    }
    closedir(dp);
}

static int list_cases(const char *prefix, const char *skip, char names[][512], int max)
{
    DIR *dp = opendir(rs_test_source_path("tests/data"));
    ck_assert_ptr_nonnull(dp);
    int n = 0;
    struct dirent *e;
    while ((e = readdir(dp)) && n < max) {
        size_t len = strlen(e->d_name);
        if (strncmp(e->d_name, prefix, strlen(prefix)) || (skip && !strncmp(e->d_name, skip, strlen(skip))) ||
            len < 5 || strcmp(e->d_name + len - 4, ".cfg"))
            continue;
        snprintf(names[n++], 512, "tests/data/%s", e->d_name);
    }
    closedir(dp);
    return n;
}

START_TEST(verify_cases_stay_finite)
{
    char names[16][512];
    int n = list_cases("extreme_", "extreme_trip_", names, 16);
    ck_assert_int_ge(n, 5);
    for (int i = 0; i < n; i++) {
        char path[4096], csv[600], plot[600], msh[600];
        snprintf(path, sizeof path, "%s", rs_test_source_path(names[i]));
        const char *dir = rs_test_tmpdir();
        snprintf(csv, sizeof csv, "%s/v.csv", dir);
        snprintf(plot, sizeof plot, "%s/v.svg", dir);
        snprintf(msh, sizeof msh, "%s/m.msh", dir);
        const char *info[] = {"info", path, NULL};
        run_and_scan(info, dir);
        const char *verify[] = {"verify", path, "--model", "all", "--csv", csv, "--plot", plot, NULL};
        run_and_scan(verify, dir);
        const char *mesh[] = {"mesh", path, "-o", msh, NULL};
        run_and_scan(mesh, dir);
    }
}
END_TEST

START_TEST(trip_cases_stay_finite)
{
    char names[16][512];
    int n = list_cases("extreme_trip_", NULL, names, 16);
    ck_assert_int_ge(n, 3);
    for (int i = 0; i < n; i++) {
        char path[4096], csv[600], sum[600], plot[600], tab[600];
        snprintf(path, sizeof path, "%s", rs_test_source_path(names[i]));
        const char *dir = rs_test_tmpdir();
        snprintf(csv, sizeof csv, "%s/t.csv", dir);
        snprintf(sum, sizeof sum, "%s/s.csv", dir);
        snprintf(plot, sizeof plot, "%s/t.svg", dir);
        snprintf(tab, sizeof tab, "%s/c.csv", dir);
        const char *trip[] = {"trip", path, "--method", "both", "--csv", csv, "--summary", sum, "--plot", plot, NULL};
        run_and_scan(trip, dir);
        const char *sweep[] = {"sweep", path, "--set", "inner_plunger.friction=0:0.5:3", "--csv", csv, NULL};
        run_and_scan(sweep, dir);
        const char *adjust[] = {"adjust", path, "--csv", csv, NULL};
        run_and_scan(adjust, dir);
        const char *curve[] = {"curve", path, "--spring", "inner", "-o", tab, "--speeds", "3", "--lengths", "2",
                               "--positions", "2", "--elements", "8", NULL};
        run_and_scan(curve, dir);
    }
}
END_TEST

static Suite *extreme_suite(void)
{
    Suite *s = suite_create("extreme");
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, 300);
    tcase_add_test(tc, verify_cases_stay_finite);
    tcase_add_test(tc, trip_cases_stay_finite);
    suite_add_tcase(s, tc);
    return s;
}

int main(void) { return rs_test_main(extreme_suite()); }
