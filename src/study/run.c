/* run.c: a study's samples on OpenMP threads; every sample's inputs from its own counter */
/* SPDX-License-Identifier: MIT */
#include <math.h>
#include <omp.h>
#include <stdlib.h>

#include "rs_study.h"

int rs_study_run(const rs_study_plan *p, long first, long last, int n_threads, rs_study_eval_fn eval, void *ctx,
                 rs_study_progress_fn progress, void *progress_ctx, double *y, long *failed)
{
    long lowest = -1, done = 0;
    int status = RS_OK, stop = 0;
    double t0 = omp_get_wtime(), last_report = t0;
    if (n_threads < 1) n_threads = 1;
    /* dynamic chunks: a dynamic-method sample may take ten times another */
#pragma omp parallel num_threads(n_threads)
    {
        int thread = omp_get_thread_num();
        double *x = malloc((size_t)(p->n_inputs > 0 ? p->n_inputs : 1) * sizeof *x);
#pragma omp for schedule(dynamic, 4)
        for (long i = first; i < last; i++) {
            int halt;
#pragma omp atomic read
            halt = stop;
            if (halt) continue;
            int st = RS_ERR_NOMEM;
            double yi = NAN;
            if (x) {
                rs_study_sample(p, i, x);
                st = eval(ctx, thread, i, x, &yi);
            }
            y[i - first] = yi;
            if (st != RS_OK) {
#pragma omp critical(rs_study_fail)
                if (lowest < 0 || i < lowest) {
                    lowest = i;
                    status = st;
                }
#pragma omp atomic write
                stop = 1;
            }
            long d;
#pragma omp atomic capture
            d = ++done;
            if (thread == 0 && progress) {
                double now = omp_get_wtime();
                if (now - last_report > 0.5) {
                    last_report = now;
                    progress(progress_ctx, d, last - first, now - t0);
                }
            }
        }
        free(x);
    }
    if (progress) progress(progress_ctx, done, last - first, omp_get_wtime() - t0);
    *failed = lowest;
    return status;
}
