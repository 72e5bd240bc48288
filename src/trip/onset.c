/* onset.c: static onset speeds of the plungers (P27, P30, P31), sequence and quasi-static trip speed */
/* SPDX-License-Identifier: MIT */
#include <math.h>
#include <string.h>

#include "trip_impl.h"

#define RPM(w) ((w) / RS_RPM)
#define SCAN_LINEAR 400      /* scan points below a critical speed */
#define SCAN_RATIO 1.02      /* geometric scan without one */
#define SCAN_LOW 1e-2        /* [rad/s] */
#define SCAN_HIGH 1e7        /* [rad/s]: far beyond any shaft */
#define FP_MAX_ITER 200
#define P30_SAMPLES 64

typedef struct onset_ctx {
    const rs_trip_params *p;
    trip_onset_kind kind;
    double q1, q2;
    double g_along;     /* gravity along the hole [m/s^2] */
    double centrifugal; /* C omega^2 at the last evaluation [N] */
    int liftoff;
} onset_ctx;

static int onset_fn(double omega, void *vctx, double *g)
{
    onset_ctx *c = vctx;
    return trip_onset_balance(c->p, c->kind, c->q1, c->q2, omega, c->g_along, g, &c->centrifugal,
                              &c->liftoff);
}

/* The paper's fixed-point iteration (section 5.1): the balance is
 * C w^2 = R(w) with C w^2 the centrifugal part; w_{n+1} = sqrt(R(w_n)/C)
 * from w_0 = 0 (the spring at rest), until |w_{n+1} - w_n| < RS_TRIP_FP_TOL. */
static void fixed_point(onset_ctx *c, rs_trip_onset *o)
{
    double g, w = 0.0;
    o->fp_status = RS_ERR_NUMERIC;
    o->omega_fp = 0.0;
    o->fp_iterations = 0;
    /* C from the centrifugal part at w = 1 rad/s (it is C w^2) */
    int st = onset_fn(1.0, c, &g);
    if (st != RS_OK) {
        o->fp_status = st;
        return;
    }
    double cc = c->centrifugal;
    if (!(cc > 0.0)) {
        o->fp_status = RS_ERR_PHYSICS;
        return;
    }
    for (int it = 1; it <= FP_MAX_ITER; it++) {
        st = onset_fn(w, c, &g);
        if (st != RS_OK) {
            o->fp_status = st;
            return;
        }
        double r = cc * w * w - g; /* resisting part R(w) */
        if (!(r > 0.0)) {
            o->fp_status = RS_ERR_PHYSICS;
            return;
        }
        double wn = sqrt(r / cc);
        o->fp_iterations = it;
        if (fabs(wn - w) < RS_TRIP_FP_TOL) {
            o->omega_fp = wn;
            o->fp_status = RS_OK;
            return;
        }
        w = wn;
    }
}

int trip_first_root(trip_fn f, void *ctx, double wc, rs_trip_onset *o)
{
    double g0, g;
    memset(o, 0, sizeof *o);
    int st = f(0.0, ctx, &g0);
    if (st != RS_OK) return o->status = st;
    if (g0 >= 0.0) return o->status = RS_ERR_PHYSICS; /* moves at rest */
    double wlo = 0.0, glo = g0, whi = 0.0, ghi = 0.0;
    int found = 0;
    for (int i = 1;; i++) {
        double w;
        if (wc > 0.0) {
            if (i > SCAN_LINEAR) break;
            w = wc * (i < SCAN_LINEAR ? (double)i / SCAN_LINEAR : 1.0 - 1e-9);
        } else {
            w = SCAN_LOW * pow(SCAN_RATIO, i - 1);
            if (w > SCAN_HIGH) break;
        }
        st = f(w, ctx, &g);
        if (st == RS_CRITICAL) break;
        if (st != RS_OK) return o->status = st;
        if (g >= 0.0) {
            whi = w;
            ghi = g;
            found = 1;
            break;
        }
        wlo = w;
        glo = g;
    }
    if (!found) return o->status = (wc > 0.0 ? RS_CRITICAL : RS_ERR_PHYSICS);
    st = trip_brent(f, ctx, wlo, whi, glo, ghi, RS_TRIP_ROOT_RTOL, &o->omega, &o->iterations);
    if (st != RS_OK) {
        o->omega = 0.0;
        return o->status = st;
    }
    st = f(o->omega, ctx, &o->residual);
    return o->status = st;
}

/* First root of the balance in omega (trip_first_root), and the paper's
 * fixed point beside it. */
static int solve_onset(const rs_trip_params *p, trip_onset_kind kind, double q1, double q2,
                       double g_along, rs_trip_onset *o)
{
    onset_ctx c = {p, kind, q1, q2, g_along, 0.0, 0};
    if (trip_first_root(onset_fn, &c, trip_critical_speed(p), o) != RS_OK) return o->status;
    o->liftoff = c.liftoff;
    fixed_point(&c, o);
    return o->status = RS_OK;
}

const char *rs_trip_sequence_name(rs_trip_sequence s)
{
    switch (s) {
    case RS_SEQ_INNER_FIRST: return "inner first, then both";
    case RS_SEQ_BOTH_AT_ONCE: return "both at once (outer lifts with the inner seated)";
    case RS_SEQ_OUTER_DURING_INNER: return "outer lifts during the inner travel";
    case RS_SEQ_IMPACT_ASSISTED: return "inner first, impact-assisted (its impact carries the pair past its barrier)";
    case RS_SEQ_OUTER_RESEATED: return "outer lifts, falls back onto its seat, trips later";
    default: return "none";
    }
}

const char *rs_trip_sequence_token(rs_trip_sequence s)
{
    switch (s) {
    case RS_SEQ_INNER_FIRST: return "inner_first_then_both";
    case RS_SEQ_BOTH_AT_ONCE: return "both_at_once";
    case RS_SEQ_OUTER_DURING_INNER: return "outer_lifts_during_inner_travel";
    case RS_SEQ_IMPACT_ASSISTED: return "inner_first_impact_assisted";
    case RS_SEQ_OUTER_RESEATED: return "outer_reseated";
    default: return "none";
    }
}

static const char *onset_why(int status)
{
    switch (status) {
    case RS_CRITICAL: return "no onset below the highest speed the spring laws answer";
    case RS_ERR_PHYSICS: return "the balance has no root (it moves at rest or never)";
    default: return rs_strerror(status);
    }
}

static void report(rs_diag *d, const char *what, const rs_trip_onset *o, const rs_trip_params *p)
{
    double wc = trip_critical_speed(p);
    if (o->status == RS_CRITICAL)
        rs_diag_error(d, NULL, 0, "trip", "%s: %s (%.6g rpm, %s)", what, onset_why(o->status), RPM(wc),
                      rs_trip_limit_name(p));
    else
        rs_diag_error(d, NULL, 0, "trip", "%s: %s", what, onset_why(o->status));
}

/* d(inward-end force of a spring)/d(displacement) by central differences. */
static int spring_rate(const rs_trip_params *p, int which, double q1, double q2, double omega,
                       double g_along, double *rate)
{
    trip_forces fp, fm;
    trip_frame fr = {omega, p->beta, g_along, 0.0};
    double h = 1e-6 * (which == TRIP_Q2 ? p->x_max : p->stroke);
    int st;
    if (which == TRIP_Q2) {
        if ((st = trip_eval_forces(p, &fr, q1, q2 + h, 0, 0, &fp)) != RS_OK) return st;
        if ((st = trip_eval_forces(p, &fr, q1, q2 - h, 0, 0, &fm)) != RS_OK) return st;
        *rate = (fp.s2_in - fm.s2_in) / (2.0 * h);
    } else { /* what resists the pair: S1_in - (S2_out - S2_in) */
        if ((st = trip_eval_forces(p, &fr, q1 + h, q2, 0, 0, &fp)) != RS_OK) return st;
        if ((st = trip_eval_forces(p, &fr, q1 - h, q2, 0, 0, &fm)) != RS_OK) return st;
        *rate = ((fp.s1_in - fp.s2_out + fp.s2_in) - (fm.s1_in - fm.s2_out + fm.s2_in)) / (2.0 * h);
    }
    return RS_OK;
}

/* P30: while the inner plunger travels (quasi-statically, at the speed that
 * keeps it at q2: omega_2 if it snaps, its equilibrium speed otherwise), is the
 * outer plunger alone pushed off its seat by the growing inner spring force? */
static int check_p30(const rs_trip_params *p, double g_along, rs_trip_static *s)
{
    s->p30_margin = -INFINITY;
    for (int i = 0; i <= P30_SAMPLES; i++) {
        double q2 = p->x_max * i / P30_SAMPLES, g, cent, w = s->inner.omega;
        trip_forces f;
        trip_frame fr = {w, p->beta, g_along, 0.0};
        int st = trip_eval_forces(p, &fr, 0.0, q2, 0.0, 0.0, &f);
        if (st != RS_OK) return st;
        trip_onset_net(p, TRIP_ONSET_INNER, &f, &g, &cent);
        if (g < 0.0) { /* it creeps: find the speed that brings it to q2 */
            rs_trip_onset o;
            if (solve_onset(p, TRIP_ONSET_INNER, 0.0, q2, g_along, &o) != RS_OK) return o.status;
            if (o.omega > w) { /* the outer's balance at that speed (else: the forces above) */
                fr.omega = w = o.omega;
                if ((st = trip_eval_forces(p, &fr, 0.0, q2, 0.0, 0.0, &f)) != RS_OK) return st;
            }
        }
        trip_onset_net(p, TRIP_ONSET_OUTER, &f, &g, &cent);
        if (g > s->p30_margin) {
            s->p30_margin = g;
            s->p30_q2 = q2;
            s->p30_omega = w;
        }
    }
    s->p30 = s->p30_margin > 0.0;
    return RS_OK;
}

/* The statics with gravity g_along along the hole (0 leaves it out). */
static int statics_at(const rs_trip_params *p, double g_along, rs_trip_static *s, rs_diag *d)
{
    int st;
    memset(s, 0, sizeof *s);
    s->sequence = RS_SEQ_NONE;
    solve_onset(p, TRIP_ONSET_INNER, 0.0, 0.0, g_along, &s->inner);
    solve_onset(p, TRIP_ONSET_PAIR, 0.0, 0.0, g_along, &s->pair_seated);
    solve_onset(p, TRIP_ONSET_PAIR, 0.0, p->x_max, g_along, &s->pair_top);
    solve_onset(p, TRIP_ONSET_INNER, 0.0, p->x_max, g_along, &s->inner_top);
    /* rest friction (P27): normal force = Euler force of everything the wall carries */
    {
        double e = p->env.axis_offset, b1 = trip_buoyancy(p, TRIP_Q1), b2 = trip_buoyancy(p, TRIP_Q2);
        s->f_2 = p->mu_2 * p->m_h2 * b2 * p->beta * (p->r_0 + e);
        s->f_1 = p->mu_1 * (p->m_h1 * b1 * (p->d_1 + e) + p->m_h2 * b2 * (p->r_0 + e)) * p->beta;
    }

    int inner_ok = s->inner.status == RS_OK, seated_ok = s->pair_seated.status == RS_OK;
    if (!inner_ok && !seated_ok) {
        report(d, "inner plunger onset (P27)", &s->inner, p);
        report(d, "pair onset with the inner plunger seated (P27)", &s->pair_seated, p);
        return s->status = (s->inner.status == RS_CRITICAL ? RS_CRITICAL : s->inner.status);
    }
    if (seated_ok && (!inner_ok || s->pair_seated.omega <= s->inner.omega)) {
        s->sequence = RS_SEQ_BOTH_AT_ONCE;
    } else {
        if ((st = check_p30(p, g_along, s)) != RS_OK) {
            rs_diag_error(d, NULL, 0, "trip", "P30 check during the inner travel: %s",
                          rs_strerror(st));
            return s->status = st;
        }
        s->sequence = s->p30 ? RS_SEQ_OUTER_DURING_INNER : RS_SEQ_INNER_FIRST;
    }
    if (inner_ok) {
        double w = s->inner.omega;
        if ((st = spring_rate(p, TRIP_Q2, 0.0, 0.0, w, g_along, &s->k2_eff)) != RS_OK)
            return s->status = st;
        s->inner_snaps = p->m_h2 * w * w > s->k2_eff;
    }
    double q2_pair = s->sequence == RS_SEQ_BOTH_AT_ONCE ? 0.0 : p->x_max;
    solve_onset(p, TRIP_ONSET_PAIR, p->stroke, q2_pair, g_along, &s->pair_stroke);

    /* quasi-static trip speed: the highest speed a stage of the chain needs.
     * The net forces are affine in q1, q2 at fixed omega for the built-in laws,
     * so each stage is decided at its end points. */
    if (s->sequence == RS_SEQ_BOTH_AT_ONCE) {
        if (s->pair_stroke.status != RS_OK) {
            report(d, "pair equilibrium at the stroke end", &s->pair_stroke, p);
            return s->status = s->pair_stroke.status;
        }
        s->omega_trip = fmax(s->pair_seated.omega, s->pair_stroke.omega);
        if ((st = spring_rate(p, TRIP_Q1, 0.0, 0.0, s->pair_seated.omega, g_along, &s->k1_eff)) !=
            RS_OK)
            return s->status = st;
        s->pair_snaps =
            (p->m_h1 + p->m_h2) * s->pair_seated.omega * s->pair_seated.omega > s->k1_eff;
    } else {
        const rs_trip_onset *need[3] = {&s->inner_top, &s->pair_top, &s->pair_stroke};
        const char *what[3] = {"inner plunger equilibrium at the top",
                               "pair onset with the inner plunger at the top (P31)",
                               "pair equilibrium at the stroke end"};
        for (int i = 0; i < 3; i++)
            if (need[i]->status != RS_OK) {
                report(d, what[i], need[i], p);
                return s->status = need[i]->status;
            }
        s->omega_trip = s->inner.omega;
        for (int i = 0; i < 3; i++) s->omega_trip = fmax(s->omega_trip, need[i]->omega);
        double wp = fmax(s->inner.omega, s->pair_top.omega);
        if ((st = spring_rate(p, TRIP_Q1, 0.0, p->x_max, wp, g_along, &s->k1_eff)) != RS_OK)
            return s->status = st;
        s->pair_snaps = (p->m_h1 + p->m_h2) * wp * wp > s->k1_eff;
    }
    if (!isfinite(s->p30_margin)) s->p30_margin = 0.0;
    const rs_trip_onset *all[5] = {&s->inner, &s->pair_seated, &s->pair_top, &s->inner_top,
                                   &s->pair_stroke};
    for (int i = 0; i < 5; i++)
        if (all[i]->status == RS_OK && all[i]->liftoff) {
            rs_diag_warning(d, NULL, 0, "trip",
                            "a spring seat lifts off at the onset %.6g rpm (its force is taken "
                            "as 0): the rotating spring pulls away from its seat",
                            RPM(all[i]->omega));
            break;
        }
    s->omega_chain = s->omega_trip;
    return s->status = RS_OK;
}

static void band_of(rs_trip_band *b, const rs_trip_onset *down, const rs_trip_onset *up)
{
    b->status = down->status == RS_OK && up->status == RS_OK ? RS_OK : RS_ERR_PHYSICS;
    b->down = down->status == RS_OK ? down->omega : 0.0;
    b->up = up->status == RS_OK ? up->omega : 0.0;
}

int rs_trip_statics(const rs_trip_params *p, rs_trip_static *s, rs_diag *d)
{
    int st = statics_at(p, 0.0, s, d);
    if (!(p->env.gravity > 0.0)) return st;
    /* the band: the same balances with the hole pointing down (gravity
     * outward along it) and up; their messages would repeat the ones above */
    rs_diag *quiet = rs_diag_alloc();
    if (!quiet) return st;
    rs_trip_static down, up;
    int st_down = statics_at(p, p->env.gravity, &down, quiet);
    int st_up = statics_at(p, -p->env.gravity, &up, quiet);
    rs_diag_free(quiet);
    s->gravity_band = 1;
    band_of(&s->inner_band, &down.inner, &up.inner);
    band_of(&s->pair_seated_band, &down.pair_seated, &up.pair_seated);
    band_of(&s->pair_top_band, &down.pair_top, &up.pair_top);
    s->trip_band.status = st_down == RS_OK && st_up == RS_OK ? RS_OK : RS_ERR_PHYSICS;
    s->trip_band.down = st_down == RS_OK ? down.omega_trip : 0.0;
    s->trip_band.up = st_up == RS_OK ? up.omega_trip : 0.0;
    return st;
}
