/* test_dyn.c: flexible springs in the rotating frame (src/dyn) against closed forms and invariants */
/* SPDX-License-Identifier: MIT */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "rs_dyn.h"
#include "rs_formula.h"
#include "rs_test.h"
#include "rs_util.h"

static int verbose(void) { return getenv("RS_TEST_VERBOSE") != NULL; }

/* The design case's inner spring (docs/trip.md 8) carrying its plunger:
 * the plunger (45 g, centre at 5 mm + q) sits on the spring's inward end
 * (6 mm + q); the outward end is on a fixed seat at 40 mm; L_0 40 mm. */
static rs_dyn_params plunger_on_spring(int elements, double omega, double zeta)
{
    rs_spring sp = rs_test_inner_spring();
    rs_dyn_params p = {0};
    p.n_q = 1;
    p.n_bodies = 1;
    p.body[0].mass = 0.045;
    p.body[0].at = (rs_dyn_place){5e-3, 1, {0}, {1}};
    p.n_springs = 1;
    p.spring[0].rate = sp.rate;
    p.spring[0].mass = sp.mass;
    p.spring[0].free_length = sp.free_length;
    p.spring[0].elements = elements;
    p.spring[0].damping_ratio = zeta;
    p.spring[0].in = (rs_dyn_place){6e-3, 1, {0}, {1}};
    p.spring[0].out = (rs_dyn_place){6e-3 + sp.installed_length, 0, {0}, {0}};
    p.omega_0 = omega;
    return p;
}

/* root of beta tan beta = r in (0, pi/2) by bisection */
static double beta_tan_beta_root(double r)
{
    double lo = 0.0, hi = 0.5 * RS_PI;
    for (int i = 0; i < 200; i++) {
        double mid = 0.5 * (lo + hi);
        if (mid * tan(mid) < r)
            lo = mid;
        else
            hi = mid;
    }
    return 0.5 * (lo + hi);
}

/* Fixed-free bar with an end mass M: omega = beta sqrt(k/m_s), beta tan beta
 * = m_s/M (e.g. Timoshenko, Vibration Problems in Engineering, longitudinal
 * vibration of a bar with a load at the end).  The consistent-mass FE
 * converges to it from above at second order. */
START_TEST(test_fundamental_end_mass)
{
    rs_diag *d = rs_diag_alloc();
    int ns[4] = {8, 16, 32, 64};
    double err[4];
    for (int i = 0; i < 4; i++) {
        rs_dyn_params p = plunger_on_spring(ns[i], 0.0, 0.0);
        double ms = p.spring[0].mass, k = p.spring[0].rate, M = p.body[0].mass;
        double exact = beta_tan_beta_root(ms / M) * sqrt(k / ms), w;
        rs_dyn *s = rs_dyn_alloc(&p, d);
        ck_assert_ptr_nonnull(s);
        ck_assert_int_eq(rs_dyn_fundamental(s, &w), RS_OK);
        err[i] = (w - exact) / exact;
        if (verbose()) printf("end mass: n %2d  omega %.10g  exact %.10g  rel err %.3e\n", ns[i], w, exact, err[i]);
        ck_assert(err[i] > 0.0); /* consistent mass: an upper bound (Rayleigh-Ritz) */
        rs_dyn_free(s);
    }
    for (int i = 1; i < 4; i++) {
        double order = log2(err[i - 1] / err[i]);
        ck_assert_msg(order > 1.95 && order < 2.05, "order %g between n = %d and %d", order, ns[i - 1], ns[i]);
    }
    ck_assert(err[3] < 1e-4);
    rs_diag_free(d);
}
END_TEST

/* With the plunger held, both ends are seats.  The fixed-fixed bar of n
 * consistent-mass elements has the exact discrete first mode
 *     w_h^2 = (k_e/m_e) 6 (1 - cos theta) / (2 + cos theta),  theta = pi/n,
 * k_e = n k, m_e = m_s/n (a sine mode shape is exact on the nodes), which
 * tends to the surge frequency pi sqrt(k/m_s) the damping is tuned to. */
START_TEST(test_surge_fixed_fixed)
{
    rs_diag *d = rs_diag_alloc();
    rs_dyn_params p = plunger_on_spring(64, 0.0, 0.0);
    rs_dyn *s = rs_dyn_alloc(&p, d);
    ck_assert_ptr_nonnull(s);
    rs_dyn_lock(s, 0, 1);
    double w, n = 64.0, th = RS_PI / n;
    double ke = n * p.spring[0].rate, me = p.spring[0].mass / n;
    ck_assert_int_eq(rs_dyn_fundamental(s, &w), RS_OK);
    ck_assert_rel(w, sqrt(ke / me * 6.0 * (1.0 - cos(th)) / (2.0 + cos(th))), 1e-10);
    ck_assert_rel(w, rs_dyn_surge_omega(&p.spring[0]), 1.1e-4); /* (pi/n)^2/24 */
    rs_dyn_free(s);
    rs_diag_free(d);
}
END_TEST

/* At constant speed with the plunger held, the nodes' rotating-frame
 * equilibrium gives seat forces that converge at second order to the
 * closed form of the continuous rotating spring (theory 2), spin
 * softening and the centrifugal load at the deformed positions included. */
START_TEST(test_static_seat_forces_closed_form)
{
    rs_diag *d = rs_diag_alloc();
    double omega = 3300.0 * RS_RPM, prev_err = 0.0;
    int ns[3] = {8, 16, 32};
    for (int i = 0; i < 3; i++) {
        rs_dyn_params p = plunger_on_spring(ns[i], omega, 0.0);
        rs_dyn *s = rs_dyn_alloc(&p, d);
        ck_assert_ptr_nonnull(s);
        rs_dyn_lock(s, 0, 1);
        double q0 = 0.0;
        ck_assert_int_eq(rs_dyn_start(s, 0.0, &q0, NULL), RS_OK);
        double c_in, c_out, e_in, e_out;
        rs_dyn_seat_forces(s, 0, &c_in, &c_out);
        double za = p.spring[0].in.z0, zh = p.spring[0].out.z0;
        ck_assert_int_eq(rs_rotating_end_forces(p.spring[0].rate, p.spring[0].mass,
                                                p.spring[0].free_length - (zh - za), za, zh, omega,
                                                &e_in, &e_out),
                         RS_OK);
        double err = fmax(fabs(c_in - e_in) / e_in, fabs(c_out - e_out) / e_out);
        if (verbose())
            printf("seat forces n %2d: %.9g %.9g closed form %.9g %.9g rel err %.3e\n", ns[i], c_in,
                   c_out, e_in, e_out, err);
        ck_assert(err < 2e-3);
        if (i > 0) ck_assert_msg(prev_err / err > 3.5, "convergence ratio %g", prev_err / err);
        prev_err = err;
        rs_dyn_free(s);
    }
    rs_diag_free(d);
}
END_TEST

/* Constant speed, no damping: the plunger oscillates on its spring about
 * its rotating equilibrium and the Jacobi integral is conserved over 1 s,
 * to within a small multiple of the tolerance; the drift shrinks with rtol. */
static double energy_drift(double rtol, double *swing)
{
    rs_diag *d = rs_diag_alloc();
    rs_dyn_params p = plunger_on_spring(24, 250.0, 0.0);
    p.rtol = rtol;
    rs_dyn *s = rs_dyn_alloc(&p, d);
    ck_assert_ptr_nonnull(s);
    double q0 = 0.0, x[64], v[64];
    ck_assert_int_eq(rs_dyn_start(s, 0.0, &q0, NULL), RS_OK);
    double h0 = rs_dyn_energy(s), drift = 0.0, kmax = 0.0;
    for (int k = 1; k <= 1000; k++) {
        ck_assert_int_eq(rs_dyn_advance(s, 1e-3 * k), RS_OK);
        rs_dyn_state(s, x, v);
        kmax = fmax(kmax, 0.5 * p.body[0].mass * v[0] * v[0]);
        drift = fmax(drift, fabs(rs_dyn_energy(s) - h0));
    }
    rs_dyn_stats st;
    rs_dyn_get_stats(s, &st);
    if (verbose())
        printf("energy rtol %.0e: drift %.3e J of kinetic %.3e J (%.2e); %ld steps, %ld newton, %ld setups\n",
               rtol, drift, kmax, drift / kmax, st.steps, st.newton_iters, st.lin_setups);
    *swing = kmax;
    rs_dyn_free(s);
    rs_diag_free(d);
    return drift;
}

START_TEST(test_energy_constant_speed)
{
    double k1, k2;
    double d1 = energy_drift(1e-7, &k1), d2 = energy_drift(1e-10, &k2);
    ck_assert(k1 > 1e-4); /* it does swing: a real motion, tens of mJ */
    ck_assert_msg(d2 < 1e-6 * k2, "drift %g of %g", d2, k2);
    ck_assert(d2 < d1);
}
END_TEST

/* Damping C = a K only removes energy: dH/dt = -v^T C v <= 0. */
START_TEST(test_damping_dissipates)
{
    rs_diag *d = rs_diag_alloc();
    rs_dyn_params p = plunger_on_spring(24, 250.0, 0.05);
    rs_dyn *s = rs_dyn_alloc(&p, d);
    ck_assert_ptr_nonnull(s);
    double q0 = 0.0;
    ck_assert_int_eq(rs_dyn_start(s, 0.0, &q0, NULL), RS_OK);
    double h = rs_dyn_energy(s), h_start = h;
    for (int k = 1; k <= 200; k++) {
        ck_assert_int_eq(rs_dyn_advance(s, 5e-4 * k), RS_OK);
        double hn = rs_dyn_energy(s);
        ck_assert(hn <= h + 1e-9 * fabs(h_start));
        h = hn;
    }
    ck_assert(h < h_start);
    rs_dyn_free(s);
    rs_diag_free(d);
}
END_TEST

/* Bad parameters name their field. */
/* A spring hanging at rest between fixed seats (omega = 0, the hole pointing
 * down: start_angle = pi, gravity along +z): the bar under its own weight
 * has the exact deflection u(z) = m_s g z (l - z) / (2 k l^2) over the
 * installed span l, and the consistent-load FE bar is nodally exact; the
 * seats carry the precompression -+ half the weight.  CVODE keeps it there. */
START_TEST(test_hanging_bar_own_weight)
{
    rs_spring sp = rs_test_inner_spring();
    double g = 9.80665, l = sp.installed_length, pre = sp.rate * (sp.free_length - l);
    rs_dyn_params p = {0};
    p.n_q = 1;
    p.n_springs = 1;
    p.spring[0] = (rs_dyn_spring){sp.rate, sp.mass, sp.free_length, 12, 1.0, 0.02,
                                  {0.0, 0, {0}, {0}}, {l, 0, {0}, {0}}};
    p.gravity = g;
    p.start_angle = RS_PI;
    rs_diag *d = rs_diag_alloc();
    rs_dyn *s = rs_dyn_alloc(&p, d);
    ck_assert_ptr_nonnull(s);
    rs_dyn_lock(s, 0, 1);
    double q0 = 0.0, x[16];
    ck_assert_int_eq(rs_dyn_size(s), 12);
    ck_assert_int_eq(rs_dyn_start(s, 0.0, &q0, NULL), RS_OK);
    ck_assert_int_eq(rs_dyn_advance(s, 0.05), RS_OK);
    rs_dyn_state(s, x, NULL);
    double umax = sp.mass * g / (8.0 * sp.rate), err = 0.0;
    for (int k = 1; k < 12; k++) {
        double z = l * k / 12.0, u = sp.mass * g * z * (l - z) / (2.0 * sp.rate * l * l);
        err = fmax(err, fabs(x[k] - z - u));
    }
    double c_in, c_out;
    rs_dyn_seat_forces(s, 0, &c_in, &c_out);
    if (verbose())
        printf("hanging bar: midspan sag %.6e m, max nodal error %.3e m; seats %.9g %.9g N against %.9g %.9g N\n",
               umax, err, c_in, c_out, pre - 0.5 * sp.mass * g, pre + 0.5 * sp.mass * g);
    ck_assert(umax > 1e-7);
    ck_assert_msg(err < 1e-6 * umax, "nodal error %g against sag %g", err, umax);
    ck_assert(fabs(c_in - (pre - 0.5 * sp.mass * g)) < 1e-9 * pre);
    ck_assert(fabs(c_out - (pre + 0.5 * sp.mass * g)) < 1e-9 * pre);
    rs_dyn_free(s);
    rs_diag_free(d);
}
END_TEST

START_TEST(test_bad_input)
{
    rs_diag *d = rs_diag_alloc();
    rs_dyn_params p = plunger_on_spring(1, 0.0, 0.0);
    p.spring[0].damping_ratio = -0.1;
    ck_assert_ptr_null(rs_dyn_alloc(&p, d));
    ck_assert_int_eq(d->n_errors, 2);
    rs_dyn_params q = plunger_on_spring(24, 0.0, 0.0);
    q.omega_0 = 1.01 * rs_dyn_surge_omega(&q.spring[0]);
    rs_dyn *s = rs_dyn_alloc(&q, d);
    ck_assert_ptr_nonnull(s);
    double q0 = 0.0;
    rs_dyn_lock(s, 0, 1);
    ck_assert_int_eq(rs_dyn_start(s, 0.0, &q0, NULL), RS_ERR_PHYSICS);
    rs_dyn_free(s);
    rs_diag_free(d);
}
END_TEST

static Suite *suite(void)
{
    Suite *s = suite_create("dyn");
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, 120);
    tcase_add_test(tc, test_fundamental_end_mass);
    tcase_add_test(tc, test_surge_fixed_fixed);
    tcase_add_test(tc, test_static_seat_forces_closed_form);
    tcase_add_test(tc, test_energy_constant_speed);
    tcase_add_test(tc, test_damping_dissipates);
    tcase_add_test(tc, test_hanging_bar_own_weight);
    tcase_add_test(tc, test_bad_input);
    suite_add_tcase(s, tc);
    return s;
}

int main(void) { return rs_test_main(suite()); }
