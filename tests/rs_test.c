/* rs_test.c: shared helpers for the Check suites */
/* SPDX-License-Identifier: MIT */
#include <dirent.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "rs_test.h"

const char *rs_test_source_path(const char *relative)
{
    static char buf[4096];
    const char *root = getenv("RS_SOURCE_DIR");
    snprintf(buf, sizeof buf, "%s/%s", root ? root : ".", relative);
    return buf;
}

const char *rs_test_tmpdir(void)
{
    static char buf[256];
    snprintf(buf, sizeof buf, "/tmp/rs_test_XXXXXX");
    if (!mkdtemp(buf)) return "/tmp";
    return buf;
}

static char *slurp_fd(int fd)
{
    size_t cap = 4096, n = 0;
    char *s = malloc(cap);
    if (!s) return NULL;
    for (;;) {
        if (n + 1024 > cap) {
            char *t = realloc(s, cap *= 2);
            if (!t) break;
            s = t;
        }
        ssize_t r = read(fd, s + n, cap - n - 1);
        if (r <= 0) break;
        n += (size_t)r;
    }
    s[n] = '\0';
    return s;
}

int rs_test_run_cli(const char *const *args, char **out, char **err)
{
    const char *bin = getenv("RS_BINARY");
    if (!bin) return -1;
    char out_path[] = "/tmp/rs_cli_out_XXXXXX", err_path[] = "/tmp/rs_cli_err_XXXXXX";
    int fo = mkstemp(out_path), fe = mkstemp(err_path);
    if (fo < 0 || fe < 0) return -1;
    pid_t pid = fork();
    if (pid == 0) {
        dup2(fo, 1);
        dup2(fe, 2);
        int n = 0;
        while (args[n]) n++;
        char **argv = calloc((size_t)n + 2, sizeof *argv);
        argv[0] = (char *)bin;
        for (int i = 0; i < n; i++) argv[i + 1] = (char *)args[i];
        execv(bin, argv);
        _exit(127);
    }
    int status = -1;
    waitpid(pid, &status, 0);
    lseek(fo, 0, SEEK_SET);
    lseek(fe, 0, SEEK_SET);
    if (out) *out = slurp_fd(fo);
    if (err) *err = slurp_fd(fe);
    close(fo);
    close(fe);
    unlink(out_path);
    unlink(err_path);
    if (!WIFEXITED(status)) return -1;
    return WEXITSTATUS(status);
}

int rs_test_main(Suite *s)
{
    SRunner *sr = srunner_create(s);
    srunner_run_all(sr, CK_ENV);
    int nf = srunner_ntests_failed(sr);
    srunner_free(sr);
    return nf ? EXIT_FAILURE : EXIT_SUCCESS;
}

int rs_test_exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

int rs_test_dir_entries(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d) return -1;
    int n = 0;
    struct dirent *e;
    while ((e = readdir(d)))
        if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..")) n++;
    closedir(d);
    return n;
}
