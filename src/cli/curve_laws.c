/* curve_laws.c: spring laws from FE curve tables (spring_model = "curves:FILE[,FILE]") */
/* SPDX-License-Identifier: MIT */
#include "cli.h"

int rs_cli_curve_laws(rs_trip_case *tc, rs_cli_laws *laws, rs_diag *d)
{
    (void)laws;
    rs_diag_error(d, tc->path, 0, "spring_model", "FE curves are not wired yet");
    return RS_ERR_INPUT;
}

void rs_cli_laws_free(rs_cli_laws *laws) { (void)laws; }
