/* rotating.c: closed-form end forces of a continuous spring spinning about an offset axis */
/* SPDX-License-Identifier: MIT */
#include <math.h>

#include "rs_formula.h"
#include "rs_util.h"

/* Taylor series in phi^2 (docs/theory.md eq. 2.6):
 *   1 - x cot x = sum 2^(2n) |B_2n| x^(2n) / (2n)!
 *   x / sin x - 1 = sum (2^(2n) - 2) |B_2n| x^(2n) / (2n)!
 * five terms: the first neglected one is below 1e-15 relative at phi = 0.1. */
void rs_rotating_coefficients_series(double phi, double *a, double *b)
{
    static const double ca[5] = {1.0 / 3.0, 1.0 / 45.0, 2.0 / 945.0, 1.0 / 4725.0, 2.0 / 93555.0};
    static const double cb[5] = {1.0 / 6.0, 7.0 / 360.0, 31.0 / 15120.0, 127.0 / 604800.0,
                                 73.0 / 3421440.0};
    double p2 = phi * phi;
    double sa = 0.0, sb = 0.0;
    for (int n = 4; n >= 0; n--) { /* Horner in phi^2 */
        sa = sa * p2 + ca[n];
        sb = sb * p2 + cb[n];
    }
    *a = sa * p2;
    *b = sb * p2;
}

void rs_rotating_coefficients_direct(double phi, double *a, double *b)
{
    /* cot = cos/sin: one sincos instead of tan and sin (the compiler pairs them), within an ulp of tan */
    double s = sin(phi), c = cos(phi);
    *a = 1.0 - phi * c / s;
    *b = phi / s - 1.0;
}

void rs_rotating_coefficients(double phi, double *a, double *b)
{
    if (phi < RS_SERIES_PHI)
        rs_rotating_coefficients_series(phi, a, b);
    else
        rs_rotating_coefficients_direct(phi, a, b);
}

/* The coefficients depend on (k, m_s, omega) only, and the trip solvers ask for the same two
 * springs at one speed many times over (a travel integral holds omega fixed for hundreds of
 * positions).  Each thread remembers the last speed of the last two springs: a hit returns the
 * very numbers a fresh computation gives, so results do not change by a bit. */
typedef struct coefficient_memo {
    double k, m_s, omega, phi, a, b;
} coefficient_memo;

static _Thread_local coefficient_memo memo[2] = {{.omega = NAN}, {.omega = NAN}}; /* NaN: never a hit */
static _Thread_local int memo_next;

static void coefficients_at(double k, double m_s, double omega, double *phi, double *a, double *b)
{
    for (int i = 0; i < 2; i++)
        if (memo[i].omega == omega && memo[i].k == k && memo[i].m_s == m_s) {
            *phi = memo[i].phi;
            *a = memo[i].a;
            *b = memo[i].b;
            return;
        }
    *phi = omega * sqrt(m_s / k);
    if (!(isfinite(*phi) && *phi < RS_PI)) return; /* the caller reports it; nothing to keep */
    rs_rotating_coefficients(*phi, a, b);
    memo[memo_next] = (coefficient_memo){k, m_s, omega, *phi, *a, *b};
    memo_next ^= 1;
}

/* docs/theory.md eq. 2.4-2.5:
 *   C_a = k l - k (A z_a + B z_h),   C_h = k l + k (B z_a + A z_h). */
int rs_rotating_end_forces(double k, double m_s, double l, double z_a, double z_h, double omega,
                           double *c_adjusting, double *c_striking)
{
    double phi, a = 0.0, b = 0.0;
    coefficients_at(k, m_s, fabs(omega), &phi, &a, &b);
    /* a non-finite input is not a critical speed: say what it is */
    if (!isfinite(l) || !isfinite(z_a) || !isfinite(z_h) || !isfinite(phi)) return RS_ERR_NUMERIC;
    if (!(phi < RS_PI)) return RS_CRITICAL;
    double ca = k * l - k * (a * z_a + b * z_h);
    double ch = k * l + k * (b * z_a + a * z_h);
    if (!isfinite(ca) || !isfinite(ch)) /* phi within rounding of pi, or positions too large */
        return phi > RS_PI * (1.0 - 1e-9) ? RS_CRITICAL : RS_ERR_NUMERIC;
    *c_adjusting = ca;
    *c_striking = ch;
    return (ca < 0.0 || ch < 0.0) ? RS_LIFTOFF : RS_OK;
}

int rs_spring_end_forces(const rs_spring *s, double z_a, double omega, double *c_adjusting,
                         double *c_striking)
{
    return rs_rotating_end_forces(s->rate, s->mass, rs_spring_precompression(s), z_a,
                                  z_a + s->installed_length, omega, c_adjusting, c_striking);
}

/* docs/theory.md 2.8, per end form (docs/helix.md 1):
 *   closed         dead coils of pitch d: the active coils start d (n_dead + 1/2)
 *                  from the seat, the dead coils' centroid is d (1 + n_dead)/2 from it;
 *   closed_ground  dead coils flat rings at d/2: active coils and centroid at d/2;
 *   open           no dead coil: active coils from d/2 to d/2. */
int rs_spring_end_forces_seated(const rs_spring *s, double z_a, double omega, double *c_adjusting,
                                double *c_striking)
{
    double n_all = rs_spring_total_coils(s);
    double m_active = s->mass * s->n_active / n_all;
    double m_dead = s->mass * s->n_dead / n_all; /* per end */
    double z_h = z_a + s->installed_length;
    int closed = s->ends == RS_ENDS_CLOSED;
    /* seat to the first active coil's centreline, and to the dead coils' centroid */
    double dead_height = closed ? s->wire_d * (s->n_dead + 0.5) : 0.5 * s->wire_d;
    double arm = closed ? 0.5 * s->wire_d * (1.0 + s->n_dead) : 0.5 * s->wire_d;
    double ca, ch;
    int status = rs_rotating_end_forces(s->rate, m_active, rs_spring_precompression(s), z_a + dead_height,
                                        z_h - dead_height, omega, &ca, &ch);
    if (status == RS_CRITICAL) return status;
    double w2 = omega * omega;
    ca -= m_dead * w2 * (z_a + arm);
    ch += m_dead * w2 * (z_h - arm);
    *c_adjusting = ca;
    *c_striking = ch;
    return (ca < 0.0 || ch < 0.0) ? RS_LIFTOFF : RS_OK;
}
