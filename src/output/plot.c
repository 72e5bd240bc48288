/* plot.c: run gnuplot headless on a script, writing the figure atomically */
/* SPDX-License-Identifier: MIT */
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "rs_output.h"

#ifndef RS_GNUPLOT
#define RS_GNUPLOT ""
#endif

static const char *extension(const char *path)
{
    const char *dot = strrchr(path, '.');
    const char *slash = strrchr(path, '/');
    return (dot && (!slash || dot > slash)) ? dot + 1 : "";
}

const char *rs_plot_terminal(const char *path)
{
    const char *ext = extension(path);
    if (strcmp(ext, "png") == 0) return "pngcairo size 1100,900 enhanced font \"DejaVu Sans,12\"";
    if (strcmp(ext, "svg") == 0) return "svg size 1100,900 enhanced font \"DejaVu Sans,12\" background \"white\"";
    if (strcmp(ext, "pdf") == 0) return "pdfcairo size 11in,9in enhanced font \"DejaVu Sans,12\"";
    return NULL;
}

int rs_plot_run(const char *script, const char *figure, rs_diag *d)
{
    rs_outfile o;
    if (rs_outfile_open(&o, figure, d) != RS_OK) return RS_ERR_IO;
    fclose(o.f); /* gnuplot writes the temporary file itself */
    o.f = NULL;
    char setting[4400], err_path[] = "/tmp/rs_gnuplot_XXXXXX";
    /* scripts find their data through datadir, the script's own folder */
    const char *slash = strrchr(script, '/');
    snprintf(setting, sizeof setting, "outfile='%s'; datadir='%.*s'", o.tmp,
             slash ? (int)(slash - script) : 1, slash ? script : ".");
    int err_fd = mkstemp(err_path);
    pid_t pid = fork();
    if (pid == 0) {
        int null_fd = open("/dev/null", O_RDWR);
        if (null_fd >= 0) {
            dup2(null_fd, 0);
            dup2(null_fd, 1);
        }
        if (err_fd >= 0) dup2(err_fd, 2);
        const char *exe = RS_GNUPLOT[0] ? RS_GNUPLOT : "gnuplot";
        execlp(exe, exe, "-e", setting, script, (char *)NULL);
        if (strcmp(exe, "gnuplot") != 0) execlp("gnuplot", "gnuplot", "-e", setting, script, (char *)NULL);
        _exit(127);
    }
    int wstatus = 0;
    if (pid < 0 || waitpid(pid, &wstatus, 0) < 0) wstatus = -1;
    char first[300] = "";
    if (err_fd >= 0) {
        FILE *ef = fdopen(err_fd, "r");
        if (ef) {
            rewind(ef);
            while (fgets(first, sizeof first, ef))
                if (strstr(first, "rror") || strstr(first, "arning")) break;
            fclose(ef);
        } else {
            close(err_fd);
        }
        unlink(err_path);
    }
    first[strcspn(first, "\n")] = '\0';
    int ok = pid > 0 && WIFEXITED(wstatus) && WEXITSTATUS(wstatus) == 0;
    if (!ok) {
        if (WIFEXITED(wstatus) && WEXITSTATUS(wstatus) == 127)
            rs_diag_error(d, figure, 0, NULL, "cannot run gnuplot (install gnuplot-nox)");
        else
            rs_diag_error(d, script, 0, NULL, "gnuplot failed: %s", first[0] ? first : "no message");
        rs_outfile_abort(&o);
        return RS_ERR_IO;
    }
    return rs_outfile_commit(&o, d);
}
