/* cli.h: the rotspring subcommands (each in its own file) and shared CLI helpers */
/* SPDX-License-Identifier: MIT */
#ifndef RS_CLI_H
#define RS_CLI_H

#include "rs_util.h"

/* Each command parses its own arguments (argv[0] is the command name) and
 * returns a status; main turns it into the exit code. */
int rs_cmd_verify(int argc, char **argv, rs_diag *d);
int rs_cmd_info(int argc, char **argv, rs_diag *d);

/* Report a usage problem in d and return RS_ERR_USAGE. */
int rs_cli_usage_error(rs_diag *d, const char *command, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
/* Parse a positive integer option value; RS_OK or a usage error. */
int rs_cli_parse_int(rs_diag *d, const char *command, const char *option, const char *text, int min,
                     int max, int *out);
/* Progress on stderr for long runs, only when stderr is a terminal. */
void rs_cli_progress(void *ctx, int done, int total);

#endif /* RS_CLI_H */
