/* study_eval.c: one trip speed per tolerance sample, by the path of `sweep --set`, on every thread */
/* SPDX-License-Identifier: MIT */
#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

struct rs_cli_study {
    const rs_trip_source *src;
    const rs_trip_case *base; /* the tolerances */
    int method, threads, reparse;
    rs_trip_parsed **parsed;  /* per thread: the case parsed once (NULL with reparse) */
    rs_diag **diag;           /* per thread: the messages of its latest sample */
    long *failed;             /* per thread: its failing sample (-1: none) */
    long *warned;             /* per thread: samples that gave warnings */
};

rs_cli_study *rs_cli_study_new(const rs_trip_case *base, const rs_trip_source *src, int method, int threads,
                               int reparse, rs_diag *d)
{
    rs_cli_study *s = calloc(1, sizeof *s);
    if (!s) return NULL;
    s->src = src;
    s->base = base;
    s->method = method;
    s->threads = threads < 1 ? 1 : threads;
    s->reparse = reparse;
    s->parsed = calloc((size_t)s->threads, sizeof *s->parsed);
    s->diag = calloc((size_t)s->threads, sizeof *s->diag);
    s->failed = calloc((size_t)s->threads, sizeof *s->failed);
    s->warned = calloc((size_t)s->threads, sizeof *s->warned);
    int ok = s->parsed && s->diag && s->failed && s->warned;
    for (int t = 0; ok && t < s->threads; t++) {
        s->failed[t] = -1;
        s->diag[t] = rs_diag_alloc();
        ok = s->diag[t] != NULL;
        if (ok && !reparse) ok = (s->parsed[t] = rs_trip_parsed_new(src, d)) != NULL;
    }
    if (!ok) {
        rs_cli_study_free(s);
        return NULL;
    }
    return s;
}

void rs_cli_study_free(rs_cli_study *s)
{
    if (!s) return;
    for (int t = 0; t < s->threads; t++) {
        if (s->parsed) rs_trip_parsed_free(s->parsed[t]);
        if (s->diag) rs_diag_free(s->diag[t]);
    }
    free(s->parsed);
    free(s->diag);
    free(s->failed);
    free(s->warned);
    free(s);
}

long rs_cli_study_warned(const rs_cli_study *s)
{
    long n = 0;
    for (int t = 0; t < s->threads; t++) n += s->warned[t];
    return n;
}

/* A tolerance's value as --set takes it: SI with the SI unit (no bare-number warnings). */
static void value_text(char *buf, size_t len, const rs_tolerance *t, double x)
{
    const char *unit = rs_dim_si_unit(t->dim);
    snprintf(buf, len, "%.17g%s%s", x, unit[0] ? " " : "", unit);
}

/* The trip speed [rpm] of the case with the tolerances at x (NAN: no trip),
 * every value an override of the case as `sweep --set` applies it. */
static int eval_sample(void *vctx, int thread, long i, const double *x, double *y)
{
    rs_cli_study *c = vctx;
    rs_diag *d = c->diag[thread];
    rs_diag_set_locator(d, NULL, NULL);
    memset(d, 0, sizeof *d);
    int n = c->base->n_tolerances;
    char values[RS_TRIP_MAX_TOLERANCES][96];
    rs_case_override ov[RS_TRIP_MAX_TOLERANCES];
    for (int j = 0; j < n; j++) {
        value_text(values[j], sizeof values[j], &c->base->tolerances[j], x[j]);
        ov[j].key = c->base->tolerances[j].setting;
        ov[j].value = values[j];
    }
    *y = NAN;
    rs_trip_case tc;
    int status = c->reparse ? rs_trip_case_load_source(c->src, ov, n, &tc, d)
                            : rs_trip_case_load_parsed(c->parsed[thread], ov, n, &tc, d);
    if (status == RS_OK) {
        rs_cli_laws laws;
        memset(&laws, 0, sizeof laws);
        status = rs_cli_trip_laws(&tc, &laws, d);
        rs_trip_static st;
        rs_trip_estimate e;
        rs_trip_result r;
        /* the slow-ramp refinement of the beta -> 0 limit (docs/trip.md) changes
         * neither the paper's estimate nor the simulation, only the quasi-static
         * speed, which a study does not report: off, it is most of a paper sample's time */
        tc.params.quasi_static_ramp = -1;
        if (status == RS_OK) status = rs_cli_trip_point(&tc, c->method, &st, &e, &r, NULL, d);
        if (status == RS_OK) {
            if (c->method == RS_METHOD_PAPER && e.status == RS_OK) *y = e.omega_trip / RS_RPM;
            if (c->method == RS_METHOD_DYNAMIC && r.status == RS_OK) *y = r.omega_trip / RS_RPM;
        }
        rs_cli_laws_free(&laws);
        rs_trip_case_free(&tc);
    }
    if (status != RS_OK) {
        c->failed[thread] = i;
        return status;
    }
    if (d->n_warnings) c->warned[thread]++;
    return RS_OK;
}

int rs_cli_study_point(rs_cli_study *s, const double *x, double *y_rpm, rs_diag *d)
{
    int status = eval_sample(s, 0, -1, x, y_rpm);
    rs_diag_append(d, s->diag[0]);
    return status;
}

typedef struct progress_ctx {
    int show, ranks;
} progress_ctx;

static void show_progress(void *vctx, long done, long total, double seconds)
{
    const progress_ctx *p = vctx;
    if (!p->show || seconds < 1.0) return;
    double rate = seconds > 0 ? (double)done / seconds : 0;
    fprintf(stderr, "\rtolerance: %ld/%ld samples%s, %.0f samples/s, %.0f s left   ", done, total,
            p->ranks > 1 ? " (rank 0's share)" : "", rate, rate > 0 ? (double)(total - done) / rate : 0.0);
    if (done == total) fputc('\n', stderr);
    fflush(stderr);
}

int rs_cli_study_samples(rs_cli_study *s, const rs_study_plan *plan, long first, long last, int progress, int ranks,
                         double *y, long *failed, rs_diag *d)
{
    progress_ctx pc = {progress, ranks};
    int status = rs_study_run(plan, first, last, s->threads, eval_sample, s, show_progress, &pc, y + first, failed);
    /* this rank's failing sample's messages (the lowest one that failed) */
    if (status != RS_OK && *failed >= 0)
        for (int t = 0; t < s->threads; t++)
            if (s->failed[t] == *failed) rs_diag_append(d, s->diag[t]);
    return status;
}
