/* newton_ls.c: CVODE's Newton systems solved on the reduced sparse matrix M + g C + g^2 K_T with KLU */
/* SPDX-License-Identifier: MIT */
#include <math.h>

#include <cvode/cvode.h>
#include <sunlinsol/sunlinsol_klu.h>

#include "dyn_impl.h"

/* With the state y = (x, v), y' = (v, M^-1 F(x, v)), CVODE's Newton matrix
 * I - gamma J is dense through M^-1 for the consistent mass.  Its solution
 * is not: eliminating x from
 *     x1 - gamma x2 = r1,   M x2 - gamma (K_t x1 + C_t x2) = M r2
 * (K_t = dF/dx = -K + omega^2 Mc, C_t = dF/dv = -C) leaves
 *     (M + gamma C + gamma^2 (K - omega^2 Mc)) x2 = M r2 + gamma K_t r1,
 *     x1 = r1 + gamma x2,
 * a sparse symmetric system of the size of x, the "effective stiffness" of
 * Newmark-type integrators (docs/trip.md 14.2).  Locked body coordinates
 * have zero rates: their rows of I - gamma J are the identity.  The solver
 * is "matrix embedded": CVODE calls solve without a matrix and this file
 * builds the reduced one from gamma and the current speed.  The
 * Jacobian is analytic and exact: F is linear in x and v at fixed t. */

static SUNLinearSolver_Type newton_type(SUNLinearSolver S)
{
    (void)S;
    return SUNLINEARSOLVER_MATRIX_EMBEDDED;
}

/* CVODE never calls setup for a matrix-embedded solver (and does not rescale
 * for a changed gamma), so the reduced matrix is refactored in solve
 * whenever gamma changed or the speed by more than 1e-4 since the last
 * factorisation (a slightly stale omega^2 term only slows Newton down). */
static int refactor_if_needed(rs_dyn *s)
{
    double gamma, t;
    if (CVodeGetCurrentGamma(s->cv, &gamma) != CV_SUCCESS || CVodeGetCurrentTime(s->cv, &t) != CV_SUCCESS)
        return SUNLS_MEM_FAIL;
    double w = dyn_omega(s, t);
    if (s->n_setups > 0 && gamma == s->gamma_setup && fabs(w - s->omega_setup) <= 1e-4 * fmax(w, 1.0))
        return SUNLS_SUCCESS;
    s->gamma_setup = gamma;
    s->omega_setup = w;
    dyn_fill(s, s->Smat, 1.0, -gamma * gamma * w * w, gamma * gamma, gamma);
    s->n_setups++;
    return SUNLinSolSetup(s->Sls, s->Smat);
}

static int newton_solve(SUNLinearSolver S, SUNMatrix A, N_Vector xv, N_Vector bv, sunrealtype tol)
{
    rs_dyn *s = S->content;
    (void)A, (void)tol;
    int st = refactor_if_needed(s);
    if (st != SUNLS_SUCCESS) return st;
    int n = s->n, nq = s->p.n_q;
    double g = s->gamma_setup, w2 = s->omega_setup * s->omega_setup;
    const double *b = N_VGetArrayPointer(bv), *r1 = b, *r2 = b + n;
    double *x = N_VGetArrayPointer(xv), *rhs = N_VGetArrayPointer(s->work);
    /* rhs = M r2 (free columns) + g K_t r1 + g C_t r2 (locked columns) */
    for (int i = 0; i < n; i++) rhs[i] = 0.0;
    const dyn_csc *a = &s->A;
    for (int j = 0; j < n; j++) {
        int lk = j < nq && s->locked[j];
        for (sunindextype q = a->colptr[j]; q < a->colptr[j + 1]; q++) {
            sunindextype i = a->rowind[q];
            double kt = -a->k[q] + w2 * a->mc[q];
            rhs[i] += g * kt * r1[j];
            rhs[i] += lk ? -g * a->c[q] * r2[j] : a->m[q] * r2[j];
        }
    }
    for (int j = 0; j < nq; j++)
        if (s->locked[j]) rhs[j] = r2[j];
    st = SUNLinSolSolve(s->Sls, s->Smat, s->work, s->work, 0.0);
    if (st != SUNLS_SUCCESS) return st;
    for (int j = 0; j < n; j++) {
        int lk = j < nq && s->locked[j];
        x[n + j] = rhs[j];
        x[j] = lk ? r1[j] : r1[j] + g * rhs[j];
    }
    return SUNLS_SUCCESS;
}

static int newton_free(SUNLinearSolver S)
{
    S->content = NULL;
    SUNLinSolFreeEmpty(S);
    return 0;
}

SUNLinearSolver dyn_newton_solver(rs_dyn *s)
{
    SUNLinearSolver S = SUNLinSolNewEmpty(s->sun);
    if (!S) return NULL;
    S->ops->gettype = newton_type;
    S->ops->solve = newton_solve;
    S->ops->free = newton_free;
    S->content = s;
    return S;
}
