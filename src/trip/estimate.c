/* estimate.c: the paper's energy-based trip-speed estimate (P34-P41) by nested adaptive quadrature */
/* SPDX-License-Identifier: MIT */
#include <math.h>
#include <string.h>

#include "trip_impl.h"

#define W_RTOL 1e-12 /* inner integral W(x) */
#define V_RTOL 1e-10 /* outer integral of v(x) */
#define CHEB_N 16     /* Chebyshev interpolant of F(x) over the travel */
#define F_ROUNDING 1e-13 /* relative rounding of the net force's terms, with a margin of about 500 ulp */
#define CHEB_TAIL 1e-14 /* its last coefficients below this times |F(0)| + |F(X)|: F is that smooth */

/* One travel: a body of mass m moving x in [0, X] under the net force F(x)
 * at the fixed speed omega (docs/trip.md section 6). */
typedef struct travel {
    const rs_trip_params *p;
    int inner;       /* 1: inner plunger over x_max (F_2); 0: the pair over H (F_1) */
    double q2_pair;  /* inner position while the pair moves [m] */
    double omega;    /* [rad/s] */
    double friction; /* rest friction subtracted (P34, P40) [N] */
    double mass;     /* [kg] */
    double f_scale;  /* |F| scale for the W < 0 test [N] */
    double f_floor;  /* F's rounding level: F is a difference of centrifugal and spring forces [N] */
    double w_min;    /* most negative W met [J] */
    double x_neg;    /* where [m] */
    double len;      /* the travel X [m] */
    int smooth;      /* 1: W(x) from the Chebyshev antiderivative below */
    double anti[CHEB_N + 2]; /* Chebyshev coefficients of W(t) / (X/2), t = 2x/X - 1 */
} travel;

/* F_2(x) = m_h2 w^2 (r_0 + x) - f_2 - S_2(x)             (P34)
 * F_1(x) = Q_1(q1 = x, q2 = q2_pair) - f_1 at omega       (P40, see docs/trip.md) */
static int net_force(double x, void *ctx, double *f)
{
    travel *tr = ctx;
    trip_forces fo;
    trip_frame fr = {tr->omega, 0.0, 0.0, 0.0}; /* the paper's estimate leaves gravity out */
    int st = tr->inner ? trip_eval_forces(tr->p, &fr, 0.0, x, 0.0, 0.0, &fo)
                       : trip_eval_forces(tr->p, &fr, x, tr->q2_pair, 0.0, 0.0, &fo);
    if (st != RS_OK) return st;
    *f = fo.q[tr->inner ? TRIP_Q2 : TRIP_Q1] - tr->friction;
    return RS_OK;
}

/* sum_{k=0}^{n} c_k T_k(t) by Clenshaw's recurrence */
static double chebyshev_sum(const double *c, int n, double t)
{
    double b1 = 0.0, b2 = 0.0;
    for (int k = n; k >= 1; k--) {
        double b0 = 2.0 * t * b1 - b2 + c[k];
        b2 = b1;
        b1 = b0;
    }
    return t * b1 - b2 + c[0];
}

/* The work W(x) = int_0^x F for every x at once (Trefethen, "Approximation Theory and
 * Approximation Practice", ch. 3 and 19): F interpolated at the CHEB_N + 1 Chebyshev points
 * of [0, X], its series integrated term by term.  The closed-form and static laws give an F
 * affine in x (docs/trip.md 6), which the interpolant holds to rounding; a table law or a seat
 * lifting off on the way leaves a tail, and then W comes from the adaptive quadrature as
 * before (tr->smooth = 0).  This replaces about 15 force evaluations per W by none. */
static int chebyshev_work(travel *tr)
{
    double f[CHEB_N + 1], a[CHEB_N + 3] = {0}, cosine[2 * CHEB_N], fmax_abs = 0.0;
    int st;
    tr->smooth = 0;
    for (int m = 0; m < 2 * CHEB_N; m++) cosine[m] = cos(RS_PI * m / CHEB_N);
    for (int j = 0; j <= CHEB_N; j++) {
        if ((st = net_force(0.5 * tr->len * (1.0 + cosine[j]), tr, &f[j])) != RS_OK) return st;
        fmax_abs = fmax(fmax_abs, fabs(f[j]));
    }
    for (int k = 0; k <= CHEB_N; k++) {
        double sum = 0.0;
        for (int j = 0; j <= CHEB_N; j++) {
            double w = (j == 0 || j == CHEB_N) ? 0.5 : 1.0;
            sum += w * f[j] * cosine[(j * k) % (2 * CHEB_N)];
        }
        a[k] = 2.0 * sum / CHEB_N * ((k == 0 || k == CHEB_N) ? 0.5 : 1.0);
    }
    if (fabs(a[CHEB_N - 1]) + fabs(a[CHEB_N]) > CHEB_TAIL * fmax(tr->f_scale, fmax_abs) + tr->f_floor) return RS_OK;
    /* int T_0 = T_1, int T_k = T_{k+1}/(2(k+1)) - T_{k-1}/(2(k-1)); the constant makes W(0) = 0 */
    double at_start = 0.0;
    for (int k = 1; k <= CHEB_N + 1; k++) {
        tr->anti[k] = ((k == 1 ? 2.0 : 1.0) * a[k - 1] - a[k + 1]) / (2.0 * k);
        at_start += (k % 2 ? -1.0 : 1.0) * tr->anti[k];
    }
    tr->anti[0] = -at_start;
    tr->smooth = 1;
    return RS_OK;
}

/* integrand of int_0^X v(x) dx after x = s^2 (dx = 2 s ds), which removes the
 * sqrt(x) behaviour of v at x = 0 when F(0) > 0 (P35) */
static int speed_integrand(double s, void *ctx, double *g)
{
    travel *tr = ctx;
    double x = s * s, w, err;
    if (x == 0.0) {
        *g = 0.0;
        return RS_OK;
    }
    if (tr->smooth) {
        w = 0.5 * tr->len * chebyshev_sum(tr->anti, CHEB_N + 1, 2.0 * x / tr->len - 1.0);
    } else {
        int st = trip_integrate(net_force, tr, 0.0, x, fmax(1e-14 * tr->f_scale, tr->f_floor) * x, W_RTOL, &w, &err);
        if (st != RS_OK) return st;
    }
    if (w < tr->w_min) {
        tr->w_min = w;
        tr->x_neg = x;
    }
    /* W may dip below 0 by the root's rounding right at an exact onset */
    double v = w > 0.0 ? sqrt(2.0 * w / tr->mass) : 0.0;
    *g = 2.0 * s * v;
    return RS_OK;
}

/* t = X^2 / int_0^X v dx (P38, P39); vbar = int v dx / X (P37). */
static int travel_time(travel *tr, double len, double *t, double *vbar, rs_diag *d,
                       const char *what)
{
    double f0, f1, integral, err;
    int st;
    if ((st = net_force(0.0, tr, &f0)) != RS_OK || (st = net_force(len, tr, &f1)) != RS_OK) {
        rs_diag_error(d, NULL, 0, "trip", "paper estimate, %s: %s", what, rs_strerror(st));
        return st;
    }
    tr->f_scale = fabs(f0) + fabs(f1);
    /* Near an onset F is a small difference of forces of the size of the centrifugal load: no
     * tolerance on W or on F's series may ask for less than their rounding (a plunger that only
     * just snaps has |F| << that load over its whole travel, and the quadrature then never met
     * 1e-14 |F|: "quadrature failed") */
    trip_forces fo0, fo1;
    trip_frame fr = {tr->omega, 0.0, 0.0, 0.0};
    int k = tr->inner ? TRIP_Q2 : TRIP_Q1;
    double q2_start = tr->inner ? 0.0 : tr->q2_pair, q1_end = tr->inner ? 0.0 : len,
           q2_end = tr->inner ? len : tr->q2_pair; /* as net_force places x */
    if ((st = trip_eval_forces(tr->p, &fr, 0.0, q2_start, 0.0, 0.0, &fo0)) != RS_OK ||
        (st = trip_eval_forces(tr->p, &fr, q1_end, q2_end, 0.0, 0.0, &fo1)) != RS_OK) {
        rs_diag_error(d, NULL, 0, "trip", "paper estimate, %s: %s", what, rs_strerror(st));
        return st;
    }
    tr->f_floor = F_ROUNDING * (fabs(fo0.cent[k]) + fabs(fo1.cent[k]));
    tr->w_min = 0.0;
    tr->x_neg = 0.0;
    tr->len = len;
    if ((st = chebyshev_work(tr)) != RS_OK) {
        rs_diag_error(d, NULL, 0, "trip", "paper estimate, %s: %s", what, rs_strerror(st));
        return st;
    }
    st = trip_integrate(speed_integrand, tr, 0.0, sqrt(len), 0.0, V_RTOL, &integral, &err);
    if (st != RS_OK) {
        rs_diag_error(d, NULL, 0, "trip", "paper estimate, %s: quadrature failed (%s)", what,
                      rs_strerror(st));
        return st;
    }
    if (tr->w_min < -1e-9 * tr->f_scale * len || !(integral > 0.0)) {
        rs_diag_error(d, NULL, 0, "trip",
                      "paper estimate, %s: the work W(x) of the net force is negative at "
                      "x = %.6g mm (the plunger would stop there: it does not snap at %.6g rpm), "
                      "so (P35) has no real speed; use the simulation",
                      what, tr->x_neg * 1e3, tr->omega / RS_RPM);
        return RS_ERR_PHYSICS;
    }
    *vbar = integral / len;
    *t = len * len / integral;
    return RS_OK;
}

int rs_trip_paper_estimate(const rs_trip_params *p, const rs_trip_static *s, rs_trip_estimate *e,
                           rs_diag *d)
{
    int st;
    memset(e, 0, sizeof *e);
    if (s->status != RS_OK) return e->status = s->status;
    travel tr = {0};
    tr.p = p;
    double omega_start1;
    if (s->sequence == RS_SEQ_BOTH_AT_ONCE) {
        /* no inner travel: the pair starts with the inner plunger seated */
        e->omega_1 = omega_start1 = s->pair_seated.omega;
        tr.q2_pair = 0.0;
    } else {
        if (s->sequence == RS_SEQ_OUTER_DURING_INNER)
            rs_diag_warning(d, NULL, 0, "trip",
                            "paper estimate: the outer plunger lifts during the inner travel "
                            "(P30), which the estimate ignores");
        e->omega_2 = s->inner.omega;
        tr.inner = 1;
        tr.omega = e->omega_2;
        tr.friction = s->f_2;
        tr.mass = p->m_h2;
        if ((st = travel_time(&tr, p->x_max, &e->t_2, &e->vbar_2, d, "inner travel")) != RS_OK)
            return e->status = st;
        /* the pair starts when the inner is at the top and the pair can move */
        e->omega_1 = fmax(s->inner.omega, s->pair_top.omega);
        omega_start1 = fmax(s->inner.omega + e->t_2 * p->beta, s->pair_top.omega);
        tr.q2_pair = p->x_max;
    }
    tr.inner = 0;
    tr.omega = e->omega_1;
    {
        double off = p->env.axis_offset, b1 = trip_buoyancy(p, TRIP_Q1), b2 = trip_buoyancy(p, TRIP_Q2);
        tr.friction = p->mu_1 * (p->m_h1 * b1 * (p->d_1 + off) + p->m_h2 * b2 * (p->r_0 + off + tr.q2_pair)) *
                      p->beta;
    }
    tr.mass = p->m_h1 + p->m_h2;
    if ((st = travel_time(&tr, p->stroke, &e->t_1, &e->vbar_1, d, "pair travel")) != RS_OK)
        return e->status = st;
    e->omega_trip = omega_start1 + e->t_1 * p->beta; /* (P41) */
    if (!isfinite(e->omega_trip)) return e->status = RS_ERR_NUMERIC;
    return e->status = RS_OK;
}
