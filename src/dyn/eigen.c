/* eigen.c: lowest natural frequency of a small flexible system at rest (LAPACK dsygv) */
/* SPDX-License-Identifier: MIT */
#include <math.h>
#include <stdlib.h>

#include "dyn_impl.h"

void dsygv_(const int *itype, const char *jobz, const char *uplo, const int *n, double *a, const int *lda,
            double *b, const int *ldb, double *w, double *work, const int *lwork, int *info);

#define EIGEN_MAX 2000 /* dense: for tests and the surge frequency of a few hundred dofs */

int rs_dyn_fundamental(const rs_dyn *s, double *omega_1)
{
    int n = s->n, nq = s->p.n_q, map[EIGEN_MAX], m = 0;
    if (n > EIGEN_MAX) return RS_ERR_INPUT;
    for (int j = 0; j < n; j++) map[j] = j < nq && s->locked[j] ? -1 : m++;
    if (m == 0) return RS_ERR_INPUT;
    double *k = calloc((size_t)m * m, sizeof *k), *mm = calloc((size_t)m * m, sizeof *mm);
    double *w = malloc((size_t)m * sizeof *w);
    int lwork = 8 * m + 64, info = 0, one = 1;
    double *work = malloc((size_t)lwork * sizeof *work);
    int st = RS_ERR_NOMEM;
    if (k && mm && w && work) {
        const dyn_csc *a = &s->A;
        for (int j = 0; j < n; j++)
            for (sunindextype q = a->colptr[j]; q < a->colptr[j + 1]; q++) {
                int r = map[a->rowind[q]], c = map[j];
                if (r < 0 || c < 0) continue;
                k[(size_t)c * m + r] = a->k[q];
                mm[(size_t)c * m + r] = a->m[q];
            }
        dsygv_(&one, "N", "U", &m, k, &m, mm, &m, w, work, &lwork, &info);
        st = RS_ERR_NUMERIC;
        if (info == 0) {
            double scale = fabs(w[m - 1]);
            for (int i = 0; i < m; i++)
                if (w[i] > 1e-12 * scale) {
                    *omega_1 = sqrt(w[i]);
                    st = RS_OK;
                    break;
                }
        }
    }
    free(k);
    free(mm);
    free(w);
    free(work);
    return st;
}
