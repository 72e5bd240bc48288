/* outfile.c: write-to-temporary-then-rename output files */
/* SPDX-License-Identifier: MIT */
#include <errno.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "rs_util.h"

/* Temporary files still open, so a signal handler can remove them.  This is
 * the one piece of process-wide state: cleanup on SIGINT/SIGTERM needs it. */
#define MAX_OPEN 16
static char open_tmp[MAX_OPEN][4200];
static volatile sig_atomic_t open_used[MAX_OPEN];

static void track(const char *tmp)
{
    for (int i = 0; i < MAX_OPEN; i++)
        if (!open_used[i]) {
            snprintf(open_tmp[i], sizeof open_tmp[i], "%s", tmp);
            open_used[i] = 1;
            return;
        }
}

static void untrack(const char *tmp)
{
    for (int i = 0; i < MAX_OPEN; i++)
        if (open_used[i] && strcmp(open_tmp[i], tmp) == 0) open_used[i] = 0;
}

void rs_outfile_abort_all(void)
{
    for (int i = 0; i < MAX_OPEN; i++)
        if (open_used[i]) {
            unlink(open_tmp[i]); /* async-signal-safe */
            open_used[i] = 0;
        }
}

/* mkdir -p of the folder that will hold path. */
static void make_parent_dirs(const char *path)
{
    char dir[4096];
    snprintf(dir, sizeof dir, "%s", path);
    char *slash = strrchr(dir, '/');
    if (!slash || slash == dir) return;
    *slash = '\0';
    for (char *p = dir + 1; *p; p++)
        if (*p == '/') {
            *p = '\0';
            mkdir(dir, 0777);
            *p = '/';
        }
    mkdir(dir, 0777);
}

int rs_outfile_open(rs_outfile *o, const char *path, rs_diag *d)
{
    memset(o, 0, sizeof *o);
    if (strlen(path) >= sizeof o->path) {
        rs_diag_error(d, path, 0, NULL, "output path too long");
        return RS_ERR_IO;
    }
    strcpy(o->path, path);
    make_parent_dirs(path);
    snprintf(o->tmp, sizeof o->tmp, "%s.tmp.XXXXXX", path);
    int fd = mkstemp(o->tmp);
    if (fd < 0) {
        rs_diag_error(d, path, 0, NULL, "cannot create output file: %s", strerror(errno));
        o->tmp[0] = '\0';
        return RS_ERR_IO;
    }
    /* mkstemp makes the file 0600; outputs get the usual 0666 & ~umask */
    mode_t mask = umask(0);
    umask(mask);
    fchmod(fd, 0666 & ~mask);
    o->f = fdopen(fd, "w");
    if (!o->f) {
        close(fd);
        unlink(o->tmp);
        rs_diag_error(d, path, 0, NULL, "cannot open output file: %s", strerror(errno));
        o->tmp[0] = '\0';
        return RS_ERR_IO;
    }
    track(o->tmp);
    return RS_OK;
}

int rs_outfile_commit(rs_outfile *o, rs_diag *d)
{
    if (!o->tmp[0]) return RS_ERR_IO;
    int bad = 0;
    if (o->f) { /* NULL when another program wrote the temporary file */
        bad |= ferror(o->f);
        bad |= fflush(o->f) != 0;
        bad |= fsync(fileno(o->f)) != 0 && errno != EINVAL;
        bad |= fclose(o->f) != 0;
        o->f = NULL;
    }
    if (bad || rename(o->tmp, o->path) != 0) {
        rs_diag_error(d, o->path, 0, NULL, "cannot write output file: %s", strerror(errno));
        unlink(o->tmp);
        untrack(o->tmp);
        return RS_ERR_IO;
    }
    untrack(o->tmp);
    return RS_OK;
}

void rs_outfile_abort(rs_outfile *o)
{
    if (o->f) fclose(o->f);
    o->f = NULL;
    if (o->tmp[0]) {
        unlink(o->tmp);
        untrack(o->tmp);
    }
    o->tmp[0] = '\0';
}
