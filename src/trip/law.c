/* law.c: spring laws for the trip model and the plungers' generalised forces */
/* SPDX-License-Identifier: MIT */
#include <assert.h>
#include <math.h>
#include <stdio.h>

#include "rs_formula.h"
#include "trip_impl.h"

int rs_trip_closed_form_forces(const void *ctx, double z_in, double z_out, double omega,
                               double *c_in, double *c_out)
{
    const rs_spring *s = ctx;
    double len = z_out - z_in;
    if (s->wire_d > 0.0 && len < rs_spring_solid_length(s)) return RS_ERR_PHYSICS;
    /* theory 2: l = L_0 - L with L the current seat distance, z_a = z_in, z_h = z_out */
    return rs_rotating_end_forces(s->rate, s->mass, s->free_length - len, z_in, z_out, omega,
                                  c_in, c_out);
}

int rs_trip_static_forces(const void *ctx, double z_in, double z_out, double omega, double *c_in,
                          double *c_out)
{
    const rs_trip_linear_spring *s = ctx;
    (void)omega;
    double len = z_out - z_in;
    if (s->solid_length > 0.0 && len < s->solid_length) return RS_ERR_PHYSICS;
    double c = s->rate * (s->free_length - len);
    *c_in = c;
    *c_out = c;
    return c < 0.0 ? RS_LIFTOFF : RS_OK;
}

rs_spring_law rs_trip_law_closed_form(const rs_spring *s)
{
    rs_spring_law law = {rs_trip_closed_form_forces, s, 0.0, NULL};
    if (s->mass > 0.0 && s->rate > 0.0) law.omega_c = rs_spring_critical_speed(s);
    return law;
}

rs_spring_law rs_trip_law_static(const rs_trip_linear_spring *s)
{
    rs_spring_law law = {rs_trip_static_forces, s, 0.0, NULL};
    return law;
}

rs_trip_linear_spring rs_trip_linear_from_spring(const rs_spring *s)
{
    rs_trip_linear_spring l = {s->rate, s->free_length, 0.0};
    if (s->wire_d > 0.0) l.solid_length = rs_spring_solid_length(s);
    return l;
}

/* A seat cannot pull: a negative end force means that end lifts off and
 * carries nothing (docs/trip.md, "lift-off").  weight: the spring's weight
 * along the hole [N], shared equally by its two seats (uniform load on a
 * linear spring). */
static int law_eval(const rs_spring_law *law, double z_in, double z_out, double omega, double weight,
                    double *c_in, double *c_out, int *liftoff)
{
    int st = law->forces(law->ctx, z_in, z_out, omega, c_in, c_out);
    if (st != RS_OK && st != RS_LIFTOFF) return st;
    if (!(isfinite(*c_in) && isfinite(*c_out))) return RS_ERR_NUMERIC;
    *c_in -= 0.5 * weight;
    *c_out += 0.5 * weight;
    if (*c_in < 0.0 || *c_out < 0.0) {
        *liftoff = 1;
        if (*c_in < 0.0) *c_in = 0.0;
        if (*c_out < 0.0) *c_out = 0.0;
    }
    return RS_OK;
}

const char *rs_trip_limit_name(const rs_trip_params *p)
{
    const rs_spring_law *lower = &p->spring_2;
    if (p->spring_1.omega_c > 0.0 && (lower->omega_c == 0.0 || p->spring_1.omega_c < lower->omega_c))
        lower = &p->spring_1;
    return lower->limit ? lower->limit : "a spring's critical speed";
}

const char *rs_trip_status_text(const rs_trip_params *p, int status)
{
    static char text[128];
    if (status != RS_CRITICAL) return rs_strerror(status);
    snprintf(text, sizeof text, "at or past %s", rs_trip_limit_name(p));
    return text;
}

double trip_critical_speed(const rs_trip_params *p)
{
    double wc = 0.0;
    if (p->spring_2.omega_c > 0.0) wc = p->spring_2.omega_c;
    if (p->spring_1.omega_c > 0.0 && (wc == 0.0 || p->spring_1.omega_c < wc)) wc = p->spring_1.omega_c;
    return wc;
}

int trip_eval_forces(const rs_trip_params *p, const trip_frame *fr, double q1, double q2, double v1,
                     double v2, trip_forces *f)
{
    const rs_trip_environment *env = &p->env;
    double e = env->axis_offset, omega = fr->omega, beta = fr->beta, g = fr->g_along;
    double rho1 = p->d_1 + e + q1, rho2 = p->r_0 + e + q1 + q2;
    double w2 = omega * omega;
    double b1 = trip_buoyancy(p, TRIP_Q1), b2 = trip_buoyancy(p, TRIP_Q2);
    double s2_in, s2_out, s1_in, s1_out;
    int st;
    f->liftoff = 0;
    /* inner spring: inward end on the inner plunger, outward end on the cover */
    st = law_eval(&p->spring_2, p->z2_in + e + q1 + q2, p->z2_out + e + q1, omega,
                  env->spring_mass[TRIP_Q2] * g, &s2_in, &s2_out, &f->liftoff);
    if (st != RS_OK) return st;
    /* outer spring: inward end on the outer plunger, outward end on the shaft */
    st = law_eval(&p->spring_1, p->z1_in + e + q1, p->z1_out + e, omega, env->spring_mass[TRIP_Q1] * g,
                  &s1_in, &s1_out, &f->liftoff);
    if (st != RS_OK) return st;
    f->s2_in = s2_in;
    f->s2_out = s2_out;
    f->s1_in = s1_in;
    f->cent[TRIP_Q2] = p->m_h2 * b2 * w2 * rho2;
    f->cent[TRIP_Q1] = p->m_h1 * b1 * w2 * rho1 + f->cent[TRIP_Q2];
    double grav2 = p->m_h2 * b2 * g, grav1 = p->m_h1 * b1 * g + grav2;
    /* eq. T3: the inner spring is internal to the pair; only the difference of
     * its end forces (its own centrifugal load and weight) acts on q1; the
     * film drag acts on each relative velocity */
    f->q[TRIP_Q2] = f->cent[TRIP_Q2] + grav2 - s2_in - rs_trip_film_drag(p, TRIP_Q2) * v2;
    f->q[TRIP_Q1] = f->cent[TRIP_Q1] + grav1 + s2_out - s2_in - s1_in - rs_trip_film_drag(p, TRIP_Q1) * v1;
    /* eq. T4: tangential loads the walls carry, Euler + Coriolis (P17, P19)
     * less gravity's tangential component (docs/trip.md section 11) */
    f->normal[TRIP_Q2] = p->m_h2 * (b2 * (beta * rho2 - fr->g_tan) + 2.0 * omega * (v1 + v2));
    f->normal[TRIP_Q1] = p->m_h1 * (b1 * (beta * rho1 - fr->g_tan) + 2.0 * omega * v1) + f->normal[TRIP_Q2];
    return RS_OK;
}

void trip_accel(const rs_trip_params *p, const trip_forces *f, const int locked[2],
                const int dir[2], double a[2], double lambda[2])
{
    double m1 = p->m_h1, m2 = p->m_h2;
    double mu[2] = {p->mu_1, p->mu_2};
    double g[2]; /* applied + sliding friction */
    for (int j = 0; j < 2; j++) {
        double fric = locked[j] ? 0.0 : -(double)dir[j] * mu[j] * fabs(f->normal[j]);
        g[j] = f->q[j] + fric;
        lambda[j] = 0.0;
    }
    if (!locked[0] && !locked[1]) {
        /* M^-1 = [[1/m1, -1/m1], [-1/m1, 1/m1 + 1/m2]] */
        a[0] = (g[0] - g[1]) / m1;
        a[1] = g[1] / m2 - a[0];
    } else if (locked[0] && !locked[1]) {
        a[0] = 0.0;
        a[1] = g[1] / m2;
        lambda[0] = m2 * a[1] - g[0];
    } else if (!locked[0] && locked[1]) {
        a[1] = 0.0;
        a[0] = g[0] / (m1 + m2);
        lambda[1] = m2 * a[0] - g[1];
    } else {
        a[0] = a[1] = 0.0;
        lambda[0] = -g[0];
        lambda[1] = -g[1];
    }
}

void trip_onset_net(const rs_trip_params *p, trip_onset_kind kind, const trip_forces *f, double *net,
                    double *centrifugal)
{
    double fr2 = p->mu_2 * fabs(f->normal[TRIP_Q2]);
    double fr1 = p->mu_1 * fabs(f->normal[TRIP_Q1]);
    switch (kind) {
    case TRIP_ONSET_INNER: /* P27 left: m2 w^2 rho_2 - S_2 - f_2 */
        *net = f->q[TRIP_Q2] - fr2;
        *centrifugal = f->cent[TRIP_Q2];
        break;
    case TRIP_ONSET_PAIR: /* P27 right, P31: the pair with q2 locked */
        *net = f->q[TRIP_Q1] - fr1;
        *centrifugal = f->cent[TRIP_Q1];
        break;
    case TRIP_ONSET_OUTER: /* P30: outer alone, the inner sliding outward pushes
                              on it through its spring and drags it by friction */
        *net = f->q[TRIP_Q1] - f->q[TRIP_Q2] + fr2 - fr1;
        *centrifugal = f->cent[TRIP_Q1] - f->cent[TRIP_Q2];
        break;
    default:
        assert(0);
        *net = *centrifugal = NAN;
    }
}

int trip_onset_balance(const rs_trip_params *p, trip_onset_kind kind, double q1, double q2,
                       double omega, double g_along, double *net, double *centrifugal, int *liftoff)
{
    trip_forces f;
    trip_frame fr = {omega, p->beta, g_along, 0.0};
    int st = trip_eval_forces(p, &fr, q1, q2, 0.0, 0.0, &f);
    if (st != RS_OK) return st;
    if (liftoff) *liftoff = f.liftoff;
    trip_onset_net(p, kind, &f, net, centrifugal);
    return RS_OK;
}
