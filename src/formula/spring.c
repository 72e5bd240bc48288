/* spring.c: textbook helical spring rate, mass, solid length and Wahl stress */
/* SPDX-License-Identifier: MIT */
#include <math.h>

#include "rs_formula.h"
#include "rs_util.h"

double rs_spring_shear_modulus(const rs_spring *s) { return s->youngs / (2.0 * (1.0 + s->poisson)); }

double rs_spring_rate_formula(const rs_spring *s)
{
    double d = s->wire_d, D = s->mean_d;
    return rs_spring_shear_modulus(s) * d * d * d * d / (8.0 * D * D * D * s->n_active);
}

double rs_spring_mass_formula(const rs_spring *s)
{
    double d = s->wire_d;
    return s->density * (RS_PI * d * d / 4.0) * (RS_PI * s->mean_d) * (s->n_active + 2.0 * s->n_dead);
}

void rs_spring_derive(rs_spring *s)
{
    if (!s->rate_given) s->rate = rs_spring_rate_formula(s);
    if (!s->mass_given) s->mass = rs_spring_mass_formula(s);
}

double rs_spring_solid_length(const rs_spring *s) { return s->wire_d * (s->n_active + 2.0 * s->n_dead); }

double rs_spring_precompression(const rs_spring *s) { return s->free_length - s->installed_length; }

double rs_spring_index(const rs_spring *s) { return s->mean_d / s->wire_d; }

double rs_spring_wahl(const rs_spring *s)
{
    double c = rs_spring_index(s);
    return (4.0 * c - 1.0) / (4.0 * c - 4.0) + 0.615 / c;
}

double rs_spring_shear_stress(const rs_spring *s, double force)
{
    double d = s->wire_d;
    return rs_spring_wahl(s) * 8.0 * force * s->mean_d / (RS_PI * d * d * d);
}

double rs_spring_critical_speed(const rs_spring *s) { return RS_PI * sqrt(s->rate / s->mass); }
