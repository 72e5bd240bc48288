/* reset.c: reset of a tripped bolt on run-down: static reset speeds and the run-down simulation */
/* SPDX-License-Identifier: MIT */
#include <math.h>
#include <string.h>

#include "trip_impl.h"

#define RPM(w) ((w) / RS_RPM)

/* What holds a body out at rest while the spindle slows down at delta
 * (docs/trip.md section 13).  Positive while it is held:
 *   RESET_INNER: the inner plunger alone (outer still),  Q2 + mu_2 |N2|
 *   RESET_PAIR:  the pair, q2 locked,                     Q1 + mu_1 |N1|
 * with the normal forces of the Euler load m delta rho (beta = -delta).  The
 * run-up balances of onset.c are the same with the friction terms' signs
 * reversed. */
typedef enum { RESET_INNER, RESET_PAIR } reset_kind;

typedef struct hold_ctx {
    const rs_trip_params *p;
    reset_kind kind;
    double q1, q2, decel;
} hold_ctx;

static int hold_fn(double omega, void *vctx, double *hold) {
    const hold_ctx *c = vctx;
    const rs_trip_params *p = c->p;
    trip_forces f;
    trip_frame fr = {omega, -c->decel, 0.0, 0.0};
    int st = trip_eval_forces(p, &fr, c->q1, c->q2, 0.0, 0.0, &f);
    if (st != RS_OK) return st;
    double fr1 = p->mu_1 * fabs(f.normal[TRIP_Q1]), fr2 = p->mu_2 * fabs(f.normal[TRIP_Q2]);
    *hold = c->kind == RESET_INNER ? f.q[TRIP_Q2] + fr2 : f.q[TRIP_Q1] + fr1;
    return RS_OK;
}

static int solve_hold(const rs_trip_params *p, reset_kind kind, double q1, double q2, double decel,
                      rs_trip_onset *o) {
    hold_ctx c = {p, kind, q1, q2, decel};
    return trip_first_root(hold_fn, &c, trip_critical_speed(p), o);
}

static void report(rs_diag *d, const char *what, const rs_trip_onset *o, const rs_trip_params *p) {
    if (o->status == RS_ERR_PHYSICS)
        rs_diag_error(d, NULL, 0, "trip",
                      "reset: %s: it is held even at standstill (friction beats the "
                      "springs) or never",
                      what);
    else if (o->status == RS_CRITICAL)
        rs_diag_error(d, NULL, 0, "trip", "reset: %s: no balance below %s", what, rs_trip_limit_name(p));
    else
        rs_diag_error(d, NULL, 0, "trip", "reset: %s: %s", what, rs_strerror(o->status));
}

int rs_trip_reset_statics(const rs_trip_params *p, double decel, rs_trip_reset_static *s, rs_diag *d) {
    memset(s, 0, sizeof *s);
    s->decel = decel;
    if (!(decel >= 0.0) || !isfinite(decel)) {
        rs_diag_error(d, NULL, 0, "spindle.deceleration", "must be zero or positive (got %g rad/s^2)", decel);
        return s->status = RS_ERR_INPUT;
    }
    double H = p->stroke, X = p->x_max;
    struct {
        rs_trip_onset *o;
        reset_kind kind;
        double q1, q2;
        const char *what;
    } bal[8] = {
        {&s->pair_stroke, RESET_PAIR, H, X, "pair held at full stroke (inner at the top)"},
        {&s->pair_seat, RESET_PAIR, 0.0, X, "pair held on its seat (inner at the top)"},
        {&s->inner_top, RESET_INNER, 0.0, X, "inner held at the top (outer seated)"},
        {&s->inner_seat, RESET_INNER, 0.0, 0.0, "inner held on its seat (outer seated)"},
        {&s->inner_top_out, RESET_INNER, H, X, "inner held at the top (outer at its stop)"},
        {&s->inner_seat_out, RESET_INNER, H, 0.0, "inner held on its seat (outer at its stop)"},
        {&s->pair_seated_stroke, RESET_PAIR, H, 0.0, "pair held at full stroke (inner seated)"},
        {&s->pair_seated_seat, RESET_PAIR, 0.0, 0.0, "pair held on its seat (inner seated)"},
    };
    s->status = RS_OK;
    for (int i = 0; i < 8; i++)
        if (solve_hold(p, bal[i].kind, bal[i].q1, bal[i].q2, decel, bal[i].o) != RS_OK) {
            report(d, bal[i].what, bal[i].o, p);
            s->status = bal[i].o->status;
        }
    if (s->status != RS_OK) return s->status;
    /* with affine net forces at fixed speed (the built-in laws) the end points
     * of a travel decide: a body is driven in over all of it below the lower */
    s->outer = fmin(s->pair_stroke.omega, s->pair_seat.omega);
    s->inner = fmin(s->inner_top.omega, s->inner_seat.omega);
    s->inner_first = s->inner_top_out.omega > s->pair_stroke.omega;
    s->release = fmax(s->pair_stroke.omega, s->inner_top_out.omega);
    if (!s->inner_first) { /* the pair comes back with the inner at the top, then the inner */
        s->qs_outer = s->outer;
        s->qs_inner = fmin(s->outer, s->inner);
    } else { /* the inner comes back with the outer at its stop, then the pair with it seated */
        s->qs_inner = fmin(s->inner_top_out.omega, s->inner_seat_out.omega);
        s->qs_outer = fmin(s->qs_inner, fmin(s->pair_seated_stroke.omega, s->pair_seated_seat.omega));
    }
    return RS_OK;
}

/* The first departures and last arrivals in the trajectory.  Event samples
 * hold the post-event state, a DOF at its stop exactly there: a departure is
 * the last sample at the stop before the first one off it (the mode-change
 * event), an arrival the first sample at the seat after one off it. */
static void read_rundown(const rs_trip_params *p, const rs_trip_traj *tr, size_t from, rs_trip_rundown *r) {
    for (size_t i = from + 1; i < tr->n; i++) {
        const rs_trip_sample *s = &tr->s[i], *prev = &tr->s[i - 1];
        if (!r->outer_left && s->q1 < p->stroke) {
            r->outer_left = 1;
            r->t_outer_leaves = prev->t;
            r->omega_outer_leaves = prev->omega;
        }
        if (!r->inner_left && s->q2 < p->x_max) {
            r->inner_left = 1;
            r->t_inner_leaves = prev->t;
            r->omega_inner_leaves = prev->omega;
        }
        if (s->q1 == 0.0 && prev->q1 > 0.0) {
            r->outer_reset = 1;
            r->t_outer_reset = s->t;
            r->omega_outer_reset = s->omega;
        }
        if (s->q2 == 0.0 && prev->q2 > 0.0) {
            r->inner_reset = 1;
            r->t_inner_reset = s->t;
            r->omega_inner_reset = s->omega;
        }
    }
}

int rs_trip_rundown_run(const rs_trip_params *p, double omega_start, double decel, rs_trip_rundown *r,
                        rs_trip_traj *traj, rs_diag *d) {
    memset(r, 0, sizeof *r);
    r->omega_start = omega_start;
    r->decel = decel;
    r->status = RS_ERR_INPUT;
    rs_trip_params q = *p;
    q.rundown = 1;
    q.omega_0 = omega_start;
    q.beta = -decel;
    q.omega_end = 0.0;
    if (decel > 0.0) q.t_end = 0.0; /* to standstill */
    rs_trip_traj own;
    rs_trip_traj_init(&own);
    rs_trip_traj *tr = traj ? traj : &own;
    size_t from = tr->n;
    rs_trip *t = rs_trip_alloc(&q, d);
    if (t) {
        r->status = rs_trip_run(t, &r->run, tr);
        read_rundown(&q, tr, from, r);
    }
    rs_trip_free(t);
    rs_trip_traj_free(&own);
    if (r->status == RS_OK && !(r->outer_reset && r->inner_reset)) {
        rs_diag_error(d, NULL, 0, "trip",
                      "run-down: the end of the reset at %.6g rpm has no arrival on a seat",
                      RPM(r->run.omega_trip));
        r->status = RS_ERR_NUMERIC;
    }
    return r->status;
}
