/* status.c: messages and exit codes for rotspring status codes */
/* SPDX-License-Identifier: MIT */
#include "rs_util.h"

const char *rs_strerror(int status)
{
    switch (status) {
#define RS_STATUS_TEXT(name, value, exit_code, text) \
    case name:                                       \
        return text;
        RS_STATUS_LIST(RS_STATUS_TEXT)
#undef RS_STATUS_TEXT
    }
    return "unknown status";
}

int rs_status_exit_code(int status)
{
    switch (status) {
#define RS_STATUS_EXIT(name, value, exit_code, text) \
    case name:                                       \
        return exit_code;
        RS_STATUS_LIST(RS_STATUS_EXIT)
#undef RS_STATUS_EXIT
    }
    return 3;
}
