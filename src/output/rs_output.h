/* rs_output.h: tables, CSV files and gnuplot figures (data + script beside each figure) */
/* SPDX-License-Identifier: MIT */
#ifndef RS_OUTPUT_H
#define RS_OUTPUT_H

#include <stdio.h>

#include "rs_case.h"
#include "rs_verify.h"

/* Echo a case as understood, in SI (the run log). */
void rs_case_echo(FILE *f, const rs_case *c);
/* Rate, mass, solid length, stresses and critical speed of a spring. */
void rs_spring_print_info(FILE *f, const rs_spring *s);

/* Print the verify table of n rows (one model) to f. */
void rs_verify_print(FILE *f, const rs_case *c, const rs_verify_row *rows, int n, int elements);
/* Write rows as CSV (header: model,speed_rpm,z_a_m,z_h_m,fe_adjusting_N,
 * fe_striking_N,closed_adjusting_N,closed_striking_N,rel_diff_adjusting,
 * rel_diff_striking,centrifugal_N,note), %.17g numbers, atomically. */
int rs_verify_write_csv(const char *path, const rs_verify_row *rows, int n, rs_diag *d);
/* Figure-11-style comparison: force vs speed per offset (FE markers, closed
 * form lines) and a relative-difference panel.  path ends in .png, .svg or
 * .pdf; PATH.gp and PATH.dat are written beside it.  RS_OK, RS_ERR_USAGE
 * (bad extension), RS_ERR_IO (gnuplot missing or failed). */
int rs_verify_plot(const char *path, const rs_case *c, const rs_verify_row *rows, int n, rs_diag *d);

/* Terminal line for a figure file name ("pngcairo size 1000,800 ..."), NULL
 * for an unsupported extension. */
const char *rs_plot_terminal(const char *path);
/* Run gnuplot on script, writing the figure to a temporary file that is
 * renamed to figure on success.  The script gets the variables outfile (the
 * file to write) and datadir (the script's folder, where its data lies).
 * RS_OK or RS_ERR_IO. */
int rs_plot_run(const char *script, const char *figure, rs_diag *d);

#endif /* RS_OUTPUT_H */
