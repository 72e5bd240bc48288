/* numeric.c: Brent root bracketing and adaptive Gauss-Kronrod quadrature for the trip module */
/* SPDX-License-Identifier: MIT */
#include <float.h>
#include <math.h>

#include "trip_impl.h"

/* Brent (1973), "Algorithms for Minimization without Derivatives", ch. 4
 * (zeroin): inverse quadratic interpolation or secant, falling back to
 * bisection whenever the interpolated step is not safely inside the bracket. */
int trip_brent(trip_fn f, void *ctx, double a, double b, double fa, double fb, double rtol,
               double *root, int *iterations)
{
    double c = a, fc = fa, d = b - a, e = d;
    *iterations = 0;
    if (fa == 0.0) {
        *root = a;
        return RS_OK;
    }
    if (fb == 0.0) {
        *root = b;
        return RS_OK;
    }
    if ((fa > 0.0) == (fb > 0.0)) return RS_ERR_NUMERIC; /* not a bracket */
    for (int it = 1; it <= 200; it++) {
        *iterations = it;
        if ((fb > 0.0) == (fc > 0.0)) { /* keep the root between b and c */
            c = a;
            fc = fa;
            d = e = b - a;
        }
        if (fabs(fc) < fabs(fb)) { /* b is the best estimate */
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        double tol = 2.0 * DBL_EPSILON * fabs(b) + 0.5 * rtol * fabs(b) + 1e-300;
        double m = 0.5 * (c - b);
        if (fabs(m) <= tol || fb == 0.0) {
            *root = b;
            return RS_OK;
        }
        if (fabs(e) >= tol && fabs(fa) > fabs(fb)) {
            double s = fb / fa, pp, q;
            if (a == c) { /* secant */
                pp = 2.0 * m * s;
                q = 1.0 - s;
            } else { /* inverse quadratic */
                double qq = fa / fc, r = fb / fc;
                pp = s * (2.0 * m * qq * (qq - r) - (b - a) * (r - 1.0));
                q = (qq - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if (pp > 0.0)
                q = -q;
            else
                pp = -pp;
            if (2.0 * pp < fmin(3.0 * m * q - fabs(tol * q), fabs(e * q))) {
                e = d;
                d = pp / q;
            } else {
                d = m;
                e = m;
            }
        } else {
            d = m;
            e = m;
        }
        a = b;
        fa = fb;
        b += fabs(d) > tol ? d : (m > 0.0 ? tol : -tol);
        int st = f(b, ctx, &fb);
        if (st != RS_OK) return st;
    }
    *root = b;
    return RS_ERR_NUMERIC;
}

/* Gauss-Kronrod 7/15 nodes and weights (Kronrod 1965; as tabulated in QUADPACK qk15). */
static const double xgk[8] = {0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
                              0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
                              0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
                              0.207784955007898467600689403773245, 0.000000000000000000000000000000000};
static const double wgk[8] = {0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
                              0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
                              0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
                              0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
static const double wg[4] = {0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
                             0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

static int gk15(trip_fn f, void *ctx, double a, double b, double *res, double *err)
{
    double c = 0.5 * (a + b), h = 0.5 * (b - a), fc;
    int st = f(c, ctx, &fc);
    if (st != RS_OK) return st;
    double rk = fc * wgk[7], rg = fc * wg[3];
    for (int j = 0; j < 7; j++) {
        double f1, f2, dx = h * xgk[j];
        if ((st = f(c - dx, ctx, &f1)) != RS_OK) return st;
        if ((st = f(c + dx, ctx, &f2)) != RS_OK) return st;
        rk += wgk[j] * (f1 + f2);
        if (j % 2 == 1) rg += wg[j / 2] * (f1 + f2); /* Gauss nodes are the odd Kronrod ones */
    }
    *res = rk * h;
    *err = fabs((rk - rg) * h);
    return RS_OK;
}

#define QUAD_LIMIT 400

int trip_integrate(trip_fn f, void *ctx, double a, double b, double epsabs, double epsrel,
                   double *result, double *abserr)
{
    double lo[QUAD_LIMIT], hi[QUAD_LIMIT], val[QUAD_LIMIT], err[QUAD_LIMIT];
    int n = 1, st;
    lo[0] = a;
    hi[0] = b;
    if ((st = gk15(f, ctx, a, b, &val[0], &err[0])) != RS_OK) return st;
    for (;;) {
        double total = 0.0, etotal = 0.0;
        int worst = 0;
        for (int i = 0; i < n; i++) {
            total += val[i];
            etotal += err[i];
            if (err[i] > err[worst]) worst = i;
        }
        *result = total;
        *abserr = etotal;
        if (etotal <= fmax(epsabs, epsrel * fabs(total))) return RS_OK;
        if (n == QUAD_LIMIT) return RS_ERR_NUMERIC;
        double mid = 0.5 * (lo[worst] + hi[worst]);
        if (!(mid > lo[worst] && mid < hi[worst])) return RS_ERR_NUMERIC; /* at rounding */
        lo[n] = mid;
        hi[n] = hi[worst];
        hi[worst] = mid;
        if ((st = gk15(f, ctx, lo[worst], hi[worst], &val[worst], &err[worst])) != RS_OK) return st;
        if ((st = gk15(f, ctx, lo[n], hi[n], &val[n], &err[n])) != RS_OK) return st;
        n++;
    }
}
