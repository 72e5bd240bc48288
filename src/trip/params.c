/* params.c: trip parameters (defaults, validation), trajectory buffer and names */
/* SPDX-License-Identifier: MIT */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "trip_impl.h"

void rs_trip_params_init(rs_trip_params *p)
{
    memset(p, 0, sizeof *p); /* every run-control 0 means "default" */
}

#define MIN_TRAVEL 1e-6 /* smallest travel or stroke [m] */

#define NEED(cond, setting, ...)                                  \
    do {                                                          \
        if (!(cond)) rs_diag_error(d, NULL, 0, setting, __VA_ARGS__); \
    } while (0)

static int finite_all(const double *v, int n)
{
    for (int i = 0; i < n; i++)
        if (!isfinite(v[i])) return 0;
    return 1;
}

/* Evaluate a law at rest (omega = 0) and with its inward end moved by travel. */
static void check_spring(const rs_spring_law *law, double z_in, double z_out, double travel,
                         const char *setting, const char *what, rs_diag *d)
{
    double c_in, c_out;
    if (!law->forces) {
        rs_diag_error(d, NULL, 0, setting, "%s: no spring law given", what);
        return;
    }
    if (!(z_out > z_in)) return; /* reported with the positions */
    int st = law->forces(law->ctx, z_in, z_out, 0.0, &c_in, &c_out);
    if (st == RS_ERR_PHYSICS)
        rs_diag_error(d, NULL, 0, setting, "%s: installed length %.6g mm is below the solid length",
                      what, (z_out - z_in) * 1e3);
    else if (st != RS_OK && st != RS_LIFTOFF)
        rs_diag_error(d, NULL, 0, setting, "%s at rest: %s", what, rs_strerror(st));
    else if (!(c_in > 0.0))
        rs_diag_warning(d, NULL, 0, setting,
                        "%s has no precompression at rest (%.6g N): the plunger is loose", what,
                        c_in);
    st = law->forces(law->ctx, z_in + travel, z_out, 0.0, &c_in, &c_out);
    if (st == RS_ERR_PHYSICS)
        rs_diag_error(d, NULL, 0, setting,
                      "%s goes solid within the travel (length %.6g mm at full travel)", what,
                      (z_out - z_in - travel) * 1e3);
}

int rs_trip_check(const rs_trip_params *p, rs_diag *d)
{
    int before = d->n_errors;
    double all[] = {p->m_h2, p->r_0, p->x_max, p->mu_2, p->z2_in, p->z2_out, p->m_h1, p->d_1,
                    p->stroke, p->mu_1, p->z1_in, p->z1_out, p->omega_0, p->beta, p->omega_end,
                    p->t_end, p->dt_out, p->rtol, p->max_wall, p->creep_fraction};
    if (!finite_all(all, (int)(sizeof all / sizeof all[0]))) {
        rs_diag_error(d, NULL, 0, "trip", "a parameter is not a finite number");
        return RS_ERR_INPUT;
    }
    NEED(p->m_h2 > 0.0, "inner_plunger.mass", "must be positive (got %.6g kg)", p->m_h2);
    /* the simulation's absolute tolerances and the stage threshold scale with the travels:
     * below a micrometre they fall under the rounding of the positions (a real failure
     * reported as something else before) */
    NEED(p->x_max >= MIN_TRAVEL, "inner_plunger.travel", "must be at least %g mm (got %.6g mm)", MIN_TRAVEL * 1e3,
         p->x_max * 1e3);
    NEED(p->mu_2 >= 0.0, "inner_plunger.friction", "must not be negative (got %.6g)", p->mu_2);
    NEED(p->z2_out > p->z2_in, "inner_plunger.spring_inner_end",
         "must lie above the inward end (got %.6g mm <= %.6g mm)", p->z2_out * 1e3, p->z2_in * 1e3);
    NEED(p->m_h1 > 0.0, "outer_plunger.mass", "must be positive (got %.6g kg)", p->m_h1);
    NEED(p->stroke >= MIN_TRAVEL, "outer_plunger.stroke", "must be at least %g mm (got %.6g mm)", MIN_TRAVEL * 1e3,
         p->stroke * 1e3);
    NEED(p->mu_1 >= 0.0, "outer_plunger.friction", "must not be negative (got %.6g)", p->mu_1);
    NEED(p->z1_out > p->z1_in, "outer_plunger.spring_inner_end",
         "must lie above the inward end (got %.6g mm <= %.6g mm)", p->z1_out * 1e3, p->z1_in * 1e3);
    NEED(p->omega_0 >= 0.0, "spindle.start", "must not be negative (got %.6g rpm)",
         p->omega_0 / RS_RPM);
    if (p->rundown) { /* beta = -spindle.deceleration; omega_end 0 runs down to standstill */
        NEED(p->beta <= 0.0, "spindle.deceleration", "must not be negative (got %.6g rad/s^2)", -p->beta);
        NEED(p->omega_end < p->omega_0, "spindle.end_speed",
             "must lie below the speed a run-down starts from (got %.6g rpm)", p->omega_end / RS_RPM);
    } else {
        NEED(p->beta >= 0.0, "spindle.acceleration",
             "must not be negative (got %.6g rad/s^2): the trip model runs up, not down", p->beta);
        NEED(p->omega_end == 0.0 || p->omega_end > p->omega_0, "spindle.end_speed",
             "must exceed the start speed (got %.6g rpm)", p->omega_end / RS_RPM);
    }
    NEED(p->t_end >= 0.0, "simulation.end_time", "must not be negative (got %.6g s)", p->t_end);
    NEED(p->dt_out >= 0.0, "simulation.output_step", "must not be negative (got %.6g s)", p->dt_out);
    NEED(p->rtol == 0.0 || (p->rtol >= RS_TRIP_RTOL_MIN && p->rtol <= RS_TRIP_RTOL_MAX), "simulation.rtol",
         "must lie in [%g, %g] (got %.3g)", RS_TRIP_RTOL_MIN, RS_TRIP_RTOL_MAX, p->rtol);
    NEED(p->max_steps >= 0 && p->max_events >= 0 && p->max_wall >= 0.0, "simulation",
         "guards must not be negative");
    NEED(p->creep_fraction >= 0.0 && p->creep_fraction < 1.0, "simulation.creep_fraction",
         "must lie in [0, 1) (got %.6g)", p->creep_fraction);
    trip_env_check(p, d);
    check_spring(&p->spring_2, p->z2_in, p->z2_out, p->x_max, "inner_plunger.spring", "inner spring", d);
    check_spring(&p->spring_1, p->z1_in, p->z1_out, p->stroke, "outer_plunger.spring", "outer spring", d);
    return d->n_errors > before ? RS_ERR_INPUT : RS_OK;
}

void rs_trip_traj_init(rs_trip_traj *tr) { memset(tr, 0, sizeof *tr); }

void rs_trip_traj_free(rs_trip_traj *tr)
{
    if (!tr) return;
    free(tr->s);
    memset(tr, 0, sizeof *tr);
}

const char *rs_trip_stage_name(rs_trip_stage s)
{
    switch (s) {
    case RS_STAGE_REST: return "at rest";
    case RS_STAGE_ONSET: return "tiny motion near onset";
    case RS_STAGE_INNER: return "inner plunger travels, outer still";
    case RS_STAGE_BOTH: return "both fly out";
    default: return "unknown";
    }
}
