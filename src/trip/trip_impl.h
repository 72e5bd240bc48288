/* trip_impl.h: private helpers of the trip module: plunger forces, root finding, quadrature */
/* SPDX-License-Identifier: MIT */
#ifndef RS_TRIP_IMPL_H
#define RS_TRIP_IMPL_H

#include "rs_trip.h"

/* Degrees of freedom: index 0 is q1 (outer), index 1 is q2 (inner). */
enum { TRIP_Q1 = 0, TRIP_Q2 = 1 };

/* Generalised forces of the two-plunger system at one state (docs/trip.md
 * eq. T3-T5).  Virtual work with delta rho_1 = delta q1, delta rho_2 =
 * delta q1 + delta q2:
 *   Q1 = m1 w^2 rho_1 + m2 w^2 rho_2 + S2_out - S2_in - S1_in
 *   Q2 = m2 w^2 rho_2 - S2_in
 * Tangential loads the walls carry (Euler + Coriolis, theory 4):
 *   N2 = m2 (beta rho_2 + 2 w rho_2'),  N1 = m1 (beta rho_1 + 2 w rho_1') + N2
 * (the inner plunger's tangential load reaches the bore through the outer). */
typedef struct trip_forces {
    double q[2];      /* generalised applied forces Q1, Q2 (no friction, no contact) [N] */
    double cent[2];   /* their centrifugal parts [N] */
    double normal[2]; /* signed tangential wall loads N1, N2 [N] */
    double s2_in, s2_out, s1_in; /* spring end forces used (clamped at 0) [N] */
    int liftoff;      /* 1 when a spring end force was negative and clamped */
} trip_forces;

/* The lower of the two springs' speed limits (omega_c of their laws) [rad/s];
 * 0 when neither has one. */
double trip_critical_speed(const rs_trip_params *p);

/* The rotating frame at one instant: speed, acceleration and gravity's
 * components per unit mass, along the hole (outward +, -g cos theta) and
 * tangential (in the direction of rotation +, +g sin theta). */
typedef struct trip_frame {
    double omega, beta;    /* [rad/s], [rad/s^2] */
    double g_along, g_tan; /* [m/s^2] */
} trip_frame;

/* The frame at time t of a run (gravity from rs_trip_shaft_angle). */
trip_frame trip_frame_at(const rs_trip_params *p, double t);

/* Positions [m], velocities [m/s].  Frame loads (centrifugal, Euler,
 * gravity) carry the buoyancy factor 1 - rho_f/rho of each body, the
 * Coriolis load does not; the film drag -c q' acts on each relative DOF;
 * every radius grows by env.axis_offset (docs/trip.md section 11).
 * Returns RS_OK (also after clamping a lift-off: see f->liftoff) or the
 * spring law's failure (RS_CRITICAL, RS_ERR_PHYSICS, ...). */
int trip_eval_forces(const rs_trip_params *p, const trip_frame *fr, double q1, double q2, double v1,
                     double v2, trip_forces *f);

/* 1 - rho_f / rho_j of plunger j (TRIP_Q1 outer, TRIP_Q2 inner). */
double trip_buoyancy(const rs_trip_params *p, int j);
/* Problems of p->env into d (setting names as in the case file). */
void trip_env_check(const rs_trip_params *p, rs_diag *d);

/* The beta -> 0 trip speed by a slow ramp from just below the inner onset
 * (limit.c), for a p whose statics s say the inner snaps before the pair
 * may go: r gets the ramp's result (its sequence names an impact-assisted
 * or reseated trip).  RS_OK or the run's status. */
#define RS_TRIP_RAMP_BETA 0.01 /* the slow ramp's acceleration [rad/s^2] */
int trip_slow_ramp(const rs_trip_params *p, const rs_trip_static *s, rs_trip_result *r, rs_diag *d);

/* Accelerations and constraint forces for a lock pattern (eq. T6):
 * M a = Q + fric + lambda, a_j = 0 and lambda_j free for locked j,
 * lambda_j = 0 and fric_j = -dir_j mu_j |N_j| for free j.
 * M = [[m1 + m2, m2], [m2, m2]]. */
void trip_accel(const rs_trip_params *p, const trip_forces *f, const int locked[2],
                const int dir[2], double a[2], double lambda[2]);

/* Scalar function of one variable that may fail: status RS_OK or not. */
typedef int (*trip_fn)(double x, void *ctx, double *fx);

/* Brent's method on [a, b] with fa = f(a), fb = f(b) of opposite signs;
 * stops when the bracket is below rtol |x| (+ a tiny absolute floor).
 * Returns RS_OK, the function's failure, or RS_ERR_NUMERIC (no
 * convergence in 200 iterations). */
int trip_brent(trip_fn f, void *ctx, double a, double b, double fa, double fb, double rtol,
               double *root, int *iterations);

/* First root in omega of a balance f(omega) that is negative at rest: scan
 * [0, wc) in 400 steps (geometrically from 0.01 to 1e7 rad/s when wc = 0) for
 * the first sign change, then Brent to RS_TRIP_ROOT_RTOL (onset.c).  Fills
 * o's status, omega, iterations and residual (the rest zero): RS_OK;
 * RS_ERR_PHYSICS when f(0) >= 0 or no root without wc; RS_CRITICAL when none
 * below wc; or f's failure. */
int trip_first_root(trip_fn f, void *ctx, double wc, rs_trip_onset *o);

/* Adaptive Gauss-Kronrod (G7/K15) on [a, b], bisecting the interval with
 * the largest |K15 - G7| until the total is below max(epsabs, epsrel |I|).
 * Returns RS_OK, the integrand's failure or RS_ERR_NUMERIC. */
int trip_integrate(trip_fn f, void *ctx, double a, double b, double epsabs, double epsrel,
                   double *result, double *abserr);

/* Onset balances at rest (velocities zero): net outward force minus Coulomb
 * friction on the moving body [N], positive when it moves.
 *   TRIP_ONSET_INNER: the inner plunger alone, q1, q2 given, outer locked;
 *   TRIP_ONSET_PAIR:  the pair (q2 locked), q1, q2 given;
 *   TRIP_ONSET_OUTER: the outer plunger alone while the inner slides
 *                     outward (P30). */
typedef enum { TRIP_ONSET_INNER, TRIP_ONSET_PAIR, TRIP_ONSET_OUTER } trip_onset_kind;
/* g_along: gravity along the hole [m/s^2] (0, or +-g for the band). */
int trip_onset_balance(const rs_trip_params *p, trip_onset_kind kind, double q1, double q2,
                       double omega, double g_along, double *net, double *centrifugal, int *liftoff);
/* The same balance from forces already evaluated at (q1, q2, omega): one
 * evaluation serves several kinds at the same state (the P30 check). */
void trip_onset_net(const rs_trip_params *p, trip_onset_kind kind, const trip_forces *f, double *net,
                    double *centrifugal);

#endif /* RS_TRIP_IMPL_H */
