/* critical.c: the FE model's rotational critical speed, by bisection on the factorisation */
/* SPDX-License-Identifier: MIT */
#include "rs_model.h"

int rs_model_critical_speed(const rs_model *m, double guess, double *omega_c, rs_diag *d)
{
    rs_solver *s = rs_solver_alloc(m->K, m->G, m->fixed, m->n_fixed, d);
    if (!s) return RS_ERR_NOMEM;
    int st = rs_solver_analyze(s);
    if (st == RS_OK) st = rs_solver_factorize(s, 0.0);
    if (st == RS_CRITICAL) {
        rs_diag_error(d, NULL, 0, rs_model_kind_name(m->kind),
                      "stiffness is not positive definite at rest (dof %d): is the spring restrained?",
                      rs_solver_failed_dof(s));
        st = RS_ERR_PHYSICS;
    }
    /* K - omega^2 G decreases with omega (G is positive semi-definite), so
     * "positive definite" holds on [0, omega_c) and bisection applies */
    double lo = 0.0, hi = guess > 0.0 ? 1.25 * guess : 1.0;
    for (int k = 0; st == RS_OK; k++) {
        int fs = rs_solver_factorize(s, hi);
        if (fs == RS_CRITICAL) break;
        if (fs != RS_OK) {
            st = fs;
        } else if (k >= 40) {
            rs_diag_error(d, NULL, 0, rs_model_kind_name(m->kind),
                          "no critical speed found below %g rad/s: is there any mass?", hi);
            st = RS_ERR_NUMERIC;
        } else {
            lo = hi;
            hi *= 2.0;
        }
    }
    while (st == RS_OK && hi - lo > 1e-9 * hi) {
        double mid = 0.5 * (lo + hi);
        int fs = rs_solver_factorize(s, mid);
        if (fs == RS_OK)
            lo = mid;
        else if (fs == RS_CRITICAL)
            hi = mid;
        else
            st = fs;
    }
    if (st == RS_OK) *omega_c = hi;
    rs_solver_free(s);
    return st;
}

