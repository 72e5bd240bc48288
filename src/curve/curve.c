/* curve.c: spring-curve tables: storage, checks, FE critical speed and generation from a model */
/* SPDX-License-Identifier: MIT */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "rs_curve.h"

rs_curve *rs_curve_alloc(int n_length, int n_speed, int n_pos) {
    if (n_length < RS_CURVE_MIN_AXIS || n_speed < RS_CURVE_MIN_AXIS || n_pos < RS_CURVE_MIN_AXIS) return NULL;
    rs_curve *c = calloc(1, sizeof *c);
    if (!c) return NULL;
    c->n_length = n_length;
    c->n_speed = n_speed;
    c->n_pos = n_pos;
    size_t n = (size_t)n_length * (size_t)n_speed * (size_t)n_pos;
    c->length = calloc((size_t)n_length, sizeof(double));
    c->speed = calloc((size_t)n_speed, sizeof(double));
    c->z_in = calloc((size_t)n_pos, sizeof(double));
    c->c_in = calloc(n, sizeof(double));
    c->c_out = calloc(n, sizeof(double));
    if (!c->length || !c->speed || !c->z_in || !c->c_in || !c->c_out) {
        rs_curve_free(c);
        return NULL;
    }
    return c;
}

void rs_curve_free(rs_curve *c) {
    if (!c) return;
    free(c->length);
    free(c->speed);
    free(c->z_in);
    free(c->c_in);
    free(c->c_out);
    free(c);
}

/* One axis: at least RS_CURVE_MIN_AXIS finite, strictly increasing values
 * above (or, with strict = 0, at) lower. */
static int check_axis(const rs_curve *c, const char *setting, const double *x, int n, double lower,
                      int strict, const char *unit, rs_diag *d) {
    const char *file = c->source[0] ? c->source : "curve";
    if (n < RS_CURVE_MIN_AXIS) {
        rs_diag_error(d, file, 0, setting, "needs at least %d values (got %d)", RS_CURVE_MIN_AXIS, n);
        return RS_ERR_INPUT;
    }
    for (int i = 0; i < n; i++) {
        if (!isfinite(x[i])) {
            rs_diag_error(d, file, 0, setting, "value %d is not a finite number", i + 1);
            return RS_ERR_INPUT;
        }
        if (i == 0 && (strict ? !(x[0] > lower) : !(x[0] >= lower))) {
            rs_diag_error(d, file, 0, setting, "must be %s %g %s (got %.17g)", strict ? "above" : "at least",
                          lower, unit, x[0]);
            return RS_ERR_INPUT;
        }
        if (i > 0 && !(x[i] > x[i - 1])) {
            rs_diag_error(d, file, 0, setting, "must increase strictly (value %d: %.17g after %.17g %s)",
                          i + 1, x[i], x[i - 1], unit);
            return RS_ERR_INPUT;
        }
    }
    return RS_OK;
}

int rs_curve_check(const rs_curve *c, int values, rs_diag *d) {
    int st = check_axis(c, "lengths", c->length, c->n_length, 0.0, 1, "m", d);
    if (st == RS_OK) st = check_axis(c, "speeds", c->speed, c->n_speed, 0.0, 0, "rad/s", d);
    if (st == RS_OK) st = check_axis(c, "positions", c->z_in, c->n_pos, -INFINITY, 1, "m", d);
    if (st == RS_OK && c->omega_c > 0.0 && !(c->speed[c->n_speed - 1] < c->omega_c)) {
        rs_diag_error(d, c->source[0] ? c->source : "curve", 0, "speeds",
                      "the table reaches %.9g rad/s, at or past its critical speed %.9g rad/s",
                      c->speed[c->n_speed - 1], c->omega_c);
        st = RS_ERR_INPUT;
    }
    if (st != RS_OK || !values) return st;
    size_t n = (size_t)c->n_length * (size_t)c->n_speed * (size_t)c->n_pos;
    for (size_t p = 0; p < n; p++)
        if (!isfinite(c->c_in[p]) || !isfinite(c->c_out[p])) {
            rs_diag_error(d, c->source[0] ? c->source : "curve", 0, "forces", "point %zu is not finite",
                          p + 1);
            return RS_ERR_INPUT;
        }
    return RS_OK;
}

/* Progress over all lengths from the per-length sweeps. */
typedef struct progress_adapter {
    rs_progress_fn fn;
    void *ctx;
    int offset; /* speeds done before this sweep */
    int total;
} progress_adapter;

static void adapt_progress(void *vctx, int done, int total) {
    progress_adapter *a = vctx;
    (void)total;
    a->fn(a->ctx, a->offset + done, a->total);
}

int rs_curve_generate(rs_model *m, const rs_spring *nonlinear, rs_curve *c, rs_progress_fn progress, void *ctx,
                      rs_diag *d) {
    return rs_curve_generate_opt(m, nonlinear, NULL, c, progress, ctx, d);
}

int rs_curve_generate_opt(rs_model *m, const rs_spring *nonlinear, const rs_nl_options *nl, rs_curve *c,
                          rs_progress_fn progress, void *ctx, rs_diag *d) {
    int st = rs_curve_check(c, 0, d);
    if (st != RS_OK) return st;
    double l_saved = m->free_length - m->installed_length;
    if (c->free_length == 0.0) c->free_length = m->free_length;
    if (c->installed_length == 0.0) c->installed_length = m->installed_length;
    int ns = c->n_speed, np = c->n_pos;
    rs_model_point *pts = malloc((size_t)ns * (size_t)np * sizeof *pts);
    if (!pts) {
        rs_diag_error(d, NULL, 0, NULL, "out of memory for %d x %d sweep points", ns, np);
        return RS_ERR_NOMEM;
    }
    progress_adapter pa = {progress, ctx, 0, c->n_length * ns};
    /* the nonlinear lengths share one sweeper: its workers, and on the fast
     * path each length's precompression continued from the last one's */
    rs_nl_sweeper *sw = nonlinear ? rs_nl_sweeper_alloc(m, nonlinear, nl, np, d) : NULL;
    if (nonlinear && !sw) st = RS_ERR_INPUT;
    for (int i = 0; st == RS_OK && i < c->n_length; i++) {
        /* theory 3: the precompression is a prescribed displacement; the
         * factorisation depends on omega only, the positions are right-hand sides */
        rs_model_set_precompression(m, m->free_length - c->length[i]);
        pa.offset = i * ns;
        if (nonlinear) {
            st = rs_nl_sweeper_run(sw, ns, c->speed, np, c->z_in, pts, d);
            if (progress) progress(ctx, (i + 1) * ns, c->n_length * ns);
        } else {
            st = rs_model_sweep(m, ns, c->speed, np, c->z_in, pts, progress ? adapt_progress : NULL, &pa, d);
        }
        for (int j = 0; st == RS_OK && j < ns; j++)
            for (int k = 0; st == RS_OK && k < np; k++) {
                const rs_model_point *pt = &pts[(size_t)j * (size_t)np + (size_t)k];
                size_t p = rs_curve_index(c, i, j, k);
                if (pt->status == RS_CRITICAL) {
                    rs_diag_error(d, NULL, 0, "speeds",
                                  "%.6g rad/s (%.6g rpm) is at or past the critical speed of the %s model "
                                  "(dof %d not positive definite): stop the speed range below it",
                                  c->speed[j], c->speed[j] / RS_RPM, rs_model_kind_name(m->kind),
                                  pt->failed_dof);
                    st = RS_CRITICAL;
                } else if (pt->status != RS_OK) {
                    rs_diag_error(d, NULL, 0, "speeds",
                                  "no nonlinear equilibrium at L' = %.6g mm, %.6g rpm, z_in = %.6g mm (%s): "
                                  "narrow the table's range", c->length[i] * 1e3, c->speed[j] / RS_RPM,
                                  c->z_in[k] * 1e3,
                                  pt->status == RS_ERR_PHYSICS ? "turns overlap" : rs_strerror(pt->status));
                    st = pt->status == RS_ERR_PHYSICS ? RS_ERR_PHYSICS : RS_ERR_NUMERIC;
                } else if (!isfinite(pt->c_adjusting) || !isfinite(pt->c_striking)) {
                    rs_diag_error(d, NULL, 0, "forces",
                                  "non-finite seat force at L' = %.6g mm, %.6g rad/s, z_in = %.6g mm",
                                  c->length[i] * 1e3, c->speed[j], c->z_in[k] * 1e3);
                    st = RS_ERR_NUMERIC;
                } else {
                    c->c_in[p] = pt->c_adjusting; /* the adjusting seat is the inward one */
                    c->c_out[p] = pt->c_striking;
                }
            }
    }
    rs_nl_sweeper_free(sw);
    rs_model_set_precompression(m, l_saved);
    free(pts);
    return st;
}
