/* fuzz_common.h: libFuzzer harness helper: hand the input to a reader through a file */
/* SPDX-License-Identifier: MIT */
#ifndef RS_FUZZ_COMMON_H
#define RS_FUZZ_COMMON_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <unistd.h>

/* The readers take paths (libconfig, the MSH and CSV readers report FILE:LINE),
 * so each input is written to one per-process file in /dev/shm (or /tmp). */
static inline const char *rs_fuzz_file(const uint8_t *data, size_t size, const char *ext)
{
    static char path[128];
    if (!path[0]) {
        const char *dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
        snprintf(path, sizeof path, "%s/rs_fuzz_%d%s", dir, (int)getpid(), ext);
    }
    FILE *f = fopen(path, "wb");
    if (!f) return NULL;
    fwrite(data, 1, size, f);
    fclose(f);
    return path;
}

#endif /* RS_FUZZ_COMMON_H */
