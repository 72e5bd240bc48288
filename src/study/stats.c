/* stats.c: summary statistics, the Wilson interval and the regression variance shares of a study */
/* SPDX-License-Identifier: MIT */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "rs_study.h"

/* LAPACK (the one CHOLMOD links): least squares by QR */
void dgels_(const char *trans, const int *m, const int *n, const int *nrhs, double *a, const int *lda, double *b,
            const int *ldb, double *work, const int *lwork, int *info);

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

double rs_study_quantile(const double *sorted, long n, double q)
{
    if (n < 1) return NAN;
    double h = (double)(n - 1) * q;
    long k = (long)floor(h);
    if (k >= n - 1) return sorted[n - 1];
    if (k < 0) return sorted[0];
    return sorted[k] + (h - (double)k) * (sorted[k + 1] - sorted[k]);
}

void rs_study_wilson(long k, long n, double z, double *lo, double *hi)
{
    if (n <= 0) {
        *lo = 0;
        *hi = 1;
        return;
    }
    double p = (double)k / (double)n, z2 = z * z, nn = (double)n;
    double centre = (p + z2 / (2 * nn)) / (1 + z2 / nn);
    double half = z / (1 + z2 / nn) * sqrt(p * (1 - p) / nn + z2 / (4 * nn * nn));
    *lo = fmax(0.0, centre - half);
    *hi = fmin(1.0, centre + half);
    if (k == 0) *lo = 0;
    if (k == n) *hi = 1;
}

int rs_study_statistics(const double *y, long n, double lo, double hi, rs_study_stats *s)
{
    memset(s, 0, sizeof *s);
    s->n = n;
    double *v = malloc((size_t)(n > 0 ? n : 1) * sizeof *v);
    if (!v) return RS_ERR_NOMEM;
    int band = lo < hi;
    for (long i = 0; i < n; i++) {
        if (isfinite(y[i]))
            v[s->n_valid++] = y[i];
        else
            s->n_outside++;
        if (isfinite(y[i]) && band && (y[i] < lo || y[i] > hi)) s->n_outside++;
    }
    s->outside_fraction = n > 0 ? (double)s->n_outside / (double)n : 0;
    rs_study_wilson(s->n_outside, n, 1.959963984540054, &s->outside_lo, &s->outside_hi);
    long m = s->n_valid;
    if (m < 1) {
        free(v);
        return RS_ERR_PHYSICS;
    }
    /* two passes: the mean, then the squares about it */
    double sum = 0;
    for (long i = 0; i < m; i++) sum += v[i];
    s->mean = sum / (double)m;
    double ss = 0;
    for (long i = 0; i < m; i++) ss += (v[i] - s->mean) * (v[i] - s->mean);
    s->std = m > 1 ? sqrt(ss / (double)(m - 1)) : 0;
    s->mean_ci = 1.959963984540054 * s->std / sqrt((double)m);
    qsort(v, (size_t)m, sizeof *v, cmp_double);
    s->min = v[0];
    s->max = v[m - 1];
    s->p00135 = rs_study_quantile(v, m, 0.00135);
    s->p50 = rs_study_quantile(v, m, 0.5);
    s->p99865 = rs_study_quantile(v, m, 0.99865);
    free(v);
    return RS_OK;
}

int rs_study_variance_shares(const double *x, const double *y, long n, int n_inputs, double *slope, double *share,
                             double *r2)
{
    long m = 0;
    for (long i = 0; i < n; i++) m += isfinite(y[i]) != 0;
    if (m < n_inputs + 2 || m > 100000000L) return RS_ERR_PHYSICS;
    int rows = (int)m, cols = n_inputs + 1, one = 1, info = 0;
    double *a = malloc((size_t)rows * (size_t)cols * sizeof *a), *b = malloc((size_t)rows * sizeof *b);
    double *mean_x = calloc((size_t)cols, sizeof *mean_x), *var_x = calloc((size_t)cols, sizeof *var_x);
    int status = RS_OK;
    if (!a || !b || !mean_x || !var_x) status = RS_ERR_NOMEM;
    double mean_y = 0, var_y = 0;
    if (status == RS_OK) {
        /* centred columns (column-major for LAPACK), so the intercept column is exact */
        for (long i = 0; i < n; i++)
            if (isfinite(y[i])) {
                mean_y += y[i];
                for (int j = 0; j < n_inputs; j++) mean_x[j] += x[i * n_inputs + j];
            }
        mean_y /= (double)m;
        for (int j = 0; j < n_inputs; j++) mean_x[j] /= (double)m;
        long r = 0;
        for (long i = 0; i < n; i++) {
            if (!isfinite(y[i])) continue;
            a[r] = 1.0;
            for (int j = 0; j < n_inputs; j++) {
                double dx = x[i * n_inputs + j] - mean_x[j];
                a[(size_t)(j + 1) * (size_t)rows + (size_t)r] = dx;
                var_x[j] += dx * dx;
            }
            b[r] = y[i] - mean_y;
            var_y += b[r] * b[r];
            r++;
        }
        double wq;
        int lwork = -1;
        dgels_("N", &rows, &cols, &one, a, &rows, b, &rows, &wq, &lwork, &info);
        lwork = info == 0 ? (int)wq : 0;
        double *work = lwork > 0 ? malloc((size_t)lwork * sizeof *work) : NULL;
        if (!work) status = RS_ERR_NOMEM;
        if (status == RS_OK) dgels_("N", &rows, &cols, &one, a, &rows, b, &rows, work, &lwork, &info);
        free(work);
        if (status == RS_OK && info != 0) status = RS_ERR_NUMERIC;
    }
    /* a trip speed that does not vary (to rounding of its mean) has no variance to share */
    if (status == RS_OK && !(var_y > (double)m * (1e-12 * mean_y) * (1e-12 * mean_y))) status = RS_ERR_PHYSICS;
    if (status == RS_OK) {
        /* b[0..cols) are the coefficients; b[cols..rows) the residual's components */
        double ss_res = 0;
        for (long r = cols; r < rows; r++) ss_res += b[r] * b[r];
        *r2 = var_y > 0 ? 1 - ss_res / var_y : 0;
        for (int j = 0; j < n_inputs; j++) {
            if (slope) slope[j] = b[j + 1];
            share[j] = var_y > 0 ? b[j + 1] * b[j + 1] * var_x[j] / var_y : 0;
        }
    }
    free(a);
    free(b);
    free(mean_x);
    free(var_x);
    return status;
}
