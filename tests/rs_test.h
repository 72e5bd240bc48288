/* rs_test.h: shared helpers for the Check suites (relative tolerance, paths, CLI runs) */
/* SPDX-License-Identifier: MIT */
#ifndef RS_TEST_H
#define RS_TEST_H

#include <check.h>
#include <math.h>
#include <stddef.h>

/* |got - want| <= rtol |want| (GSL's gsl_test_rel idea); both must be finite. */
#define ck_assert_rel(got, want, rtol)                                                         \
    do {                                                                                       \
        double rs_g_ = (got), rs_w_ = (want), rs_t_ = (rtol);                                  \
        ck_assert_msg(isfinite(rs_g_) && isfinite(rs_w_) &&                                    \
                          fabs(rs_g_ - rs_w_) <= rs_t_ * fabs(rs_w_),                          \
                      "%s = %.17g, expected %s = %.17g within %.3g relative (off by %.3g)",    \
                      #got, rs_g_, #want, rs_w_, rs_t_, fabs(rs_g_ - rs_w_) / fabs(rs_w_));    \
    } while (0)

/* Path of a file in the source tree (RS_SOURCE_DIR set by CTest); static buffer. */
const char *rs_test_source_path(const char *relative);
/* A fresh temporary directory; static buffer. */
const char *rs_test_tmpdir(void);

/* Run the rotspring binary (RS_BINARY) with argv (NULL-terminated, without
 * argv[0]); capture stdout and stderr (malloc'd, caller frees; may be NULL
 * arguments to discard).  Returns the exit status, or -1 when it could not
 * run or died from a signal. */
int rs_test_run_cli(const char *const *args, char **out, char **err);

/* Run one suite and return the process exit code for main(). */
int rs_test_main(Suite *s);

/* 1 when the file exists. */
int rs_test_exists(const char *path);
/* Number of entries in a directory (excluding . and ..), -1 on error. */
int rs_test_dir_entries(const char *dir);

#endif /* RS_TEST_H */
