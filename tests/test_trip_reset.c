/* test_trip_reset.c: reset on run-down: static reset balances by hand, the run-down's limit, energy */
/* SPDX-License-Identifier: MIT */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "rs_test.h"
#include "rs_trip.h"
#include "rs_util.h"

static int verbose(void) { return getenv("RS_TEST_VERBOSE") != NULL; }

static void reset_statics(const rs_trip_params *p, double decel, rs_trip_reset_static *s) {
    rs_diag *d = rs_diag_alloc();
    ck_assert_int_eq(rs_trip_check(p, d), RS_OK);
    int st = rs_trip_reset_statics(p, decel, s, d);
    if (st != RS_OK) rs_diag_print(d, stderr);
    ck_assert_int_eq(st, RS_OK);
    rs_diag_free(d);
}

static void statics(const rs_trip_params *p, rs_trip_static *s) {
    rs_diag *d = rs_diag_alloc();
    ck_assert_int_eq(rs_trip_statics(p, s, d), RS_OK);
    rs_diag_free(d);
}

static int rundown(const rs_trip_params *p, double from, double decel, rs_trip_rundown *r, rs_trip_traj *tr) {
    rs_diag *d = rs_diag_alloc();
    int st = rs_trip_rundown_run(p, from, decel, r, tr, d);
    if (st != RS_OK) rs_diag_print(d, stderr);
    rs_diag_free(d);
    return st;
}

/* Static law (c = k l, no rotation), friction 0.1, deceleration delta: each
 * reset balance is "spring force = centrifugal force + friction", the
 * friction mu delta sum m rho now holding the plunger out.  By hand, with
 * l_1 = 8 mm, l_2 = 6 mm the precompressions at rest (the inner spring acts
 * inside the pair, so it drops out of the pair's balance):
 *   pair at full stroke, inner at the top: R w^2 = k_1 (l_1 + H) - mu_1 delta R,
 *     R = m_1 (d_1 + H) + m_2 (r_0 + x_max + H)
 *   pair on its seat, inner at the top: the same with H = 0
 *   inner at the top (outer at q1): m_2 rho w^2 = k_2 (l_2 + x_max) - mu_2 delta m_2 rho,
 *     rho = r_0 + x_max + q1
 *   inner on its seat (outer at q1): m_2 rho w^2 = k_2 l_2 - mu_2 delta m_2 rho, rho = r_0 + q1
 *   pair with the inner seated at q1: R w^2 = k_1 (l_1 + q1) - mu_1 delta R,
 *     R = m_1 (d_1 + q1) + m_2 (r_0 + q1)
 * and the run-up onsets at beta = delta have +mu: w_up^2 - w_reset^2 = 2 mu delta. */
START_TEST(test_reset_static_balance_by_hand) {
    const double delta = 200.0; /* large, so that the friction term is far above the root tolerance */
    rs_test_design g;
    rs_test_design_init(&g, delta, 1);
    const rs_trip_params *p = &g.p;
    rs_trip_reset_static s;
    reset_statics(p, delta, &s);
    double k1 = g.s1.rate, k2 = g.s2.rate, l1 = 8e-3, l2 = 6e-3, H = p->stroke, X = p->x_max;
    double R1 = p->m_h1 * (p->d_1 + H) + p->m_h2 * (p->r_0 + X + H),
           R0 = p->m_h1 * p->d_1 + p->m_h2 * (p->r_0 + X);
    ck_assert_rel(s.pair_stroke.omega, sqrt((k1 * (l1 + H) - p->mu_1 * delta * R1) / R1), 1e-9);
    ck_assert_rel(s.pair_seat.omega, sqrt((k1 * l1 - p->mu_1 * delta * R0) / R0), 1e-9);
    double rt = p->r_0 + X, rto = p->r_0 + X + H;
    ck_assert_rel(s.inner_top.omega, sqrt((k2 * (l2 + X) - p->mu_2 * delta * p->m_h2 * rt) / (p->m_h2 * rt)),
                  1e-9);
    ck_assert_rel(s.inner_top_out.omega,
                  sqrt((k2 * (l2 + X) - p->mu_2 * delta * p->m_h2 * rto) / (p->m_h2 * rto)), 1e-9);
    ck_assert_rel(s.inner_seat.omega,
                  sqrt((k2 * l2 - p->mu_2 * delta * p->m_h2 * p->r_0) / (p->m_h2 * p->r_0)), 1e-9);
    /* with the outer at its stop (q1 = H moves both inner-spring ends) and the pair with the inner seated */
    double rso = p->r_0 + H, Rs1 = p->m_h1 * (p->d_1 + H) + p->m_h2 * (p->r_0 + H),
           Rs0 = p->m_h1 * p->d_1 + p->m_h2 * p->r_0;
    ck_assert_rel(s.inner_seat_out.omega, sqrt((k2 * l2 - p->mu_2 * delta * p->m_h2 * rso) / (p->m_h2 * rso)),
                  1e-9);
    ck_assert_rel(s.pair_seated_stroke.omega, sqrt((k1 * (l1 + H) - p->mu_1 * delta * Rs1) / Rs1), 1e-9);
    ck_assert_rel(s.pair_seated_seat.omega, sqrt((k1 * l1 - p->mu_1 * delta * Rs0) / Rs0), 1e-9);
    /* the reset and the run-up balance differ by the friction's sign only */
    rs_trip_static up;
    statics(p, &up);
    double w_up = up.pair_stroke.omega, w_dn = s.pair_stroke.omega;
    ck_assert_rel(w_up * w_up - w_dn * w_dn, 2.0 * p->mu_1 * delta, 1e-7);
    ck_assert_rel(up.inner.omega * up.inner.omega - s.inner_seat.omega * s.inner_seat.omega,
                  2.0 * p->mu_2 * delta, 1e-7);
    /* the reset speeds: min over the end points of the travel (affine balances) */
    ck_assert_rel(s.outer, fmin(s.pair_stroke.omega, s.pair_seat.omega), 1e-15);
    ck_assert_rel(s.inner, fmin(s.inner_top.omega, s.inner_seat.omega), 1e-15);
    ck_assert(s.outer < s.pair_seat.omega); /* the pair snaps back: its stroke end decides */
}
END_TEST

/* No friction (so no Euler term either): the reset balances are the run-up
 * onsets themselves (trip and reset of the outer plunger at the same
 * balances), and the hysteresis of the statics is the geometry's alone: the
 * pair starts out at q1 = 0 (pair_top) and comes back from q1 = H
 * (pair_stroke); for the static law by hand w_top^2 = k_1 l_1 / R0 against
 * w_stroke^2 = k_1 (l_1 + H) / R1.  The simulated run-down lets the pair go
 * exactly at that balance. */
START_TEST(test_reset_frictionless_same_balance) {
    for (int law = 0; law < 2; law++) {
        rs_test_design g;
        rs_test_design_init(&g, 20.0, law);
        g.p.mu_1 = g.p.mu_2 = 0.0;
        const rs_trip_params *p = &g.p;
        rs_trip_reset_static s;
        rs_trip_static up;
        reset_statics(p, 20.0, &s);
        statics(p, &up);
        ck_assert_rel(s.pair_stroke.omega, up.pair_stroke.omega, 1e-12);
        ck_assert_rel(s.pair_seat.omega, up.pair_top.omega, 1e-12);
        ck_assert_rel(s.inner_top.omega, up.inner_top.omega, 1e-12);
        ck_assert_rel(s.inner_seat.omega, up.inner.omega, 1e-12);
        ck_assert(up.pair_top.omega > s.pair_stroke.omega); /* the geometry's hysteresis */
        if (law == 1) {
            double k1 = g.s1.rate, H = p->stroke, X = p->x_max;
            double R1 = p->m_h1 * (p->d_1 + H) + p->m_h2 * (p->r_0 + X + H);
            double R0 = p->m_h1 * p->d_1 + p->m_h2 * (p->r_0 + X);
            ck_assert_rel(up.pair_top.omega, sqrt(k1 * 8e-3 / R0), 1e-9);
            ck_assert_rel(s.pair_stroke.omega, sqrt(k1 * 9e-3 / R1), 1e-9);
        }
        if (law == 0) { /* closed form: the pair leaves first, and the run-down lets it go at the balance */
            ck_assert_int_eq(s.inner_first, 0);
            rs_trip_rundown r;
            ck_assert_int_eq(rundown(p, 3310.0 * RS_RPM, 20.0, &r, NULL), RS_OK);
            ck_assert_rel(r.omega_outer_leaves, up.pair_stroke.omega, 1e-9);
        }
    }
}
END_TEST

/* delta -> 0: the simulated reset speeds tend to the quasi-static chain,
 * always from below (the plungers need time to come back).  Closed form: the
 * pair leaves its stop first at its balance and snaps back; the inner then
 * needs far more speed to stay at the top, so it follows at once.  Static
 * law: the inner leaves the top first (with the outer at its stop), and the
 * pair, with the inner seated, follows at once.  The lag falls by 6 to 8.5 per
 * decade of delta (first order with a logarithm: delta ln(1/delta), the
 * delayed start from an exact equilibrium, as on the run-up). */
START_TEST(test_reset_rundown_converges) {
    const double decels[] = {20.0, 2.0, 0.2, 0.02};
    for (int law = 0; law < 2; law++) {
        double lag_prev = 0.0;
        for (int i = 0; i < 4; i++) {
            rs_test_design g;
            rs_test_design_init(&g, 20.0, law);
            rs_trip_reset_static s;
            reset_statics(&g.p, decels[i], &s);
            ck_assert_int_eq(s.inner_first, law);
            rs_trip_rundown r;
            ck_assert_int_eq(rundown(&g.p, 3800.0 * RS_RPM, decels[i], &r, NULL), RS_OK);
            /* the first departure is the balance (the lock-margin event) */
            if (law == 0) ck_assert_rel(r.omega_outer_leaves, s.pair_stroke.omega, 1e-9);
            if (law == 1) ck_assert_rel(r.omega_inner_leaves, s.inner_top_out.omega, 1e-9);
            ck_assert_rel(s.release, law ? s.inner_top_out.omega : s.pair_stroke.omega, 1e-15);
            double lag = s.qs_outer - r.omega_outer_reset, lag_inner = s.qs_inner - r.omega_inner_reset;
            if (verbose())
                fprintf(stderr,
                        "%s, delta %g: quasi-static %.8f rpm, outer back at %.8f rpm (lag %.4g rpm), inner "
                        "%.8f rpm\n",
                        law ? "static law" : "closed form", decels[i], s.qs_outer / RS_RPM,
                        r.omega_outer_reset / RS_RPM, lag / RS_RPM, r.omega_inner_reset / RS_RPM);
            ck_assert(lag > 0.0 && lag_inner > 0.0);
            if (i > 0)
                ck_assert_msg(lag_prev / lag > 6.0 && lag_prev / lag < 9.0, "lag ratio %g", lag_prev / lag);
            if (i == 3) {
                ck_assert_rel(r.omega_outer_reset, s.qs_outer, 1e-5);
                ck_assert_rel(r.omega_inner_reset, s.qs_inner, 1e-5);
            }
            lag_prev = lag;
        }
    }
}
END_TEST

/* Jacobi integral T + V_spring - 1/2 w^2 sum m rho^2 (static law, constant speed). */
static double energy(const rs_test_design *g, const rs_trip_sample *x) {
    const rs_trip_params *p = &g->p;
    double v1 = x->q1dot, v2 = x->q1dot + x->q2dot;
    double kin = 0.5 * p->m_h1 * v1 * v1 + 0.5 * p->m_h2 * v2 * v2;
    double c2 = 6e-3 + x->q2, c1 = 8e-3 + x->q1;
    double spring = 0.5 * g->s2.rate * c2 * c2 + 0.5 * g->s1.rate * c1 * c1;
    double r1 = p->d_1 + x->q1, r2 = p->r_0 + x->q1 + x->q2;
    return kin + spring - 0.5 * x->omega * x->omega * (p->m_h1 * r1 * r1 + p->m_h2 * r2 * r2);
}

/* Frictionless run-down at constant speed (delta = 0), static springs,
 * below every release: both plungers fly back from their stops.  The Jacobi
 * integral is conserved between events (drift relative to the kinetic
 * energy: integration error, below 1e-6 at rtol 1e-10), and its jumps at the
 * impacts on the seats add up to the reported impact loss. */
START_TEST(test_reset_rundown_energy) {
    rs_test_design g;
    rs_test_design_init(&g, 0.0, 1);
    g.p.mu_1 = g.p.mu_2 = 0.0;
    g.p.t_end = 0.5;
    g.p.dt_out = 0.5;
    g.p.rtol = 1e-10;
    rs_trip_reset_static s;
    reset_statics(&g.p, 0.0, &s);
    double w = 0.95 * fmin(s.release, fmin(s.outer, s.inner));
    rs_trip_rundown r;
    rs_trip_traj tr;
    rs_trip_traj_init(&tr);
    ck_assert_int_eq(rundown(&g.p, w, 0.0, &r, &tr), RS_OK);
    ck_assert(r.outer_reset && r.inner_reset);
    ck_assert_int_ge(r.run.n_impacts, 2);
    ck_assert_int_gt((int)tr.n, 40);
    double worst = 0.0, loss = 0.0;
    size_t i = 0;
    while (i < tr.n) {
        size_t j = i + 1;
        while (j < tr.n && tr.s[j].event == 0)
            j++;
        double e0 = energy(&g, &tr.s[i]), kmax = 0.0, dmax = 0.0;
        for (size_t k = i; k < j; k++) {
            double v1 = tr.s[k].q1dot, v2 = tr.s[k].q1dot + tr.s[k].q2dot;
            kmax = fmax(kmax, 0.5 * g.p.m_h1 * v1 * v1 + 0.5 * g.p.m_h2 * v2 * v2);
            dmax = fmax(dmax, fabs(energy(&g, &tr.s[k]) - e0));
        }
        if (kmax > 0.0) worst = fmax(worst, dmax / kmax);
        if (j < tr.n) loss += energy(&g, &tr.s[j - 1]) - energy(&g, &tr.s[j]);
        i = j;
    }
    if (verbose())
        fprintf(
            stderr,
            "run-down energy: drift %.3g of the kinetic energy, loss %.6g J (reported %.6g J), %zu samples\n",
            worst, loss, r.run.impact_loss, tr.n);
    ck_assert(worst < 1e-6);
    ck_assert(r.run.impact_loss > 0.0);
    ck_assert_rel(loss, r.run.impact_loss, 1e-6);
    rs_trip_traj_free(&tr);
}
END_TEST

/* Bad input: a negative deceleration; a run-down whose parameters speed up;
 * friction that holds the bolt out at standstill is reported as such. */
START_TEST(test_reset_rejects) {
    rs_test_design g;
    rs_test_design_init(&g, 20.0, 0);
    rs_diag *d = rs_diag_alloc();
    rs_trip_reset_static s;
    ck_assert_int_eq(rs_trip_reset_statics(&g.p, -1.0, &s, d), RS_ERR_INPUT);
    ck_assert_int_ge(d->n_errors, 1);
    rs_trip_rundown r;
    ck_assert_int_eq(rs_trip_rundown_run(&g.p, 3300.0 * RS_RPM, -1.0, &r, NULL, d), RS_ERR_INPUT);
    rs_trip_params q = g.p;
    q.rundown = 1;
    q.beta = 5.0; /* a run-down must not speed up */
    int before = d->n_errors;
    ck_assert_int_eq(rs_trip_check(&q, d), RS_ERR_INPUT);
    ck_assert_int_gt(d->n_errors, before);
    /* enormous friction: held out even at rest (the static balance has no root) */
    g.p.mu_1 = g.p.mu_2 = 1e6;
    before = d->n_errors;
    ck_assert_int_ne(rs_trip_reset_statics(&g.p, 20.0, &s, d), RS_OK);
    ck_assert_int_gt(d->n_errors, before);
    rs_diag_free(d);
}
END_TEST

static Suite *reset_suite(void) {
    Suite *s = suite_create("trip_reset");
    TCase *tc = tcase_create("reset");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, test_reset_static_balance_by_hand);
    tcase_add_test(tc, test_reset_frictionless_same_balance);
    tcase_add_test(tc, test_reset_rundown_converges);
    tcase_add_test(tc, test_reset_rundown_energy);
    tcase_add_test(tc, test_reset_rejects);
    suite_add_tcase(s, tc);
    return s;
}

int main(void) { return rs_test_main(reset_suite()); }
