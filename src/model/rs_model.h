/* rs_model.h: a discretised spring (1D chain/bar or 3D helix beam) and its rotating sweep */
/* SPDX-License-Identifier: MIT */
#ifndef RS_MODEL_H
#define RS_MODEL_H

#include "rs_formula.h"
#include "rs_solve.h"
#include "rs_util.h"

typedef enum { RS_MODEL_CHAIN, RS_MODEL_BAR, RS_MODEL_HELIX } rs_model_kind;
typedef enum { RS_MASS_CONSISTENT, RS_MASS_LUMPED } rs_mass_kind;
typedef enum { RS_END_ADJUSTING = 0, RS_END_STRIKING = 1 } rs_end;

/* Name of a model kind ("chain", "bar", "helix"). */
const char *rs_model_kind_name(rs_model_kind kind);

/* A discretised spring, ready for (K - omega^2 G) u = omega^2 G x0.
 * Frame (docs/theory.md 1): shaft axis x, spring axis along the radial z,
 * adjusting seat at z = z_a, striking seat at z_a + L.  The reference state
 * is the FREE spring with its adjusting end at z = 0; the precompression is
 * a prescribed displacement -l along z of the striking end.  The offset z_a
 * enters only the load: x0(z_a) = pos + z_a * shift. */
typedef struct rs_model {
    rs_model_kind kind;
    int n_node;        /* nodes */
    int dof_per_node;  /* 1 (u_z) for chain/bar, 6 (u_x u_y u_z r_x r_y r_z) for helix */
    int n_dof;         /* n_node * dof_per_node */
    double *node_xyz;  /* n_node x 3 reference positions, adjusting end at z = 0 [m] */
    rs_triplet *K;     /* stiffness [N/m, N, N m] */
    rs_triplet *G;     /* spin-softening matrix: mass projected perpendicular to x [kg] */
    double *pos;       /* n_dof: P x0 component of each translational dof, z_a = 0 [m] */
    double *shift;     /* n_dof: d(pos)/d(z_a): 1 on u_z dofs, else 0 [-] */
    int n_fixed;       /* constrained dofs */
    int *fixed;        /* n_fixed: global dof numbers */
    double *fixed_u;   /* n_fixed: prescribed displacement [m or rad] */
    int *fixed_end;    /* n_fixed: rs_end each constraint belongs to */
    double mass;       /* total mass of the discretisation [kg] */
    double free_length;      /* L_0 [m] */
    double installed_length; /* L [m] */
} rs_model;

/* Seat load: what the spring exerts ON one seat [N], moments about the
 * seat's centre on the spring axis [N m]. */
typedef struct rs_end_load {
    double force[3];
    double moment[3];
} rs_end_load;

/* One (speed, offset) result. */
typedef struct rs_model_point {
    double omega;          /* spin speed [rad/s] */
    double z_a;            /* adjusting seat position [m] */
    int status;            /* RS_OK, RS_CRITICAL (no equilibrium: rest unset) */
    int failed_dof;        /* with RS_CRITICAL: dof where positive definiteness was lost */
    double c_adjusting;    /* compressive force on the adjusting seat [N] */
    double c_striking;     /* compressive force on the striking seat [N] */
    rs_end_load adjusting; /* full load on the adjusting seat */
    rs_end_load striking;  /* full load on the striking seat */
    double centrifugal[3]; /* total centrifugal load omega^2 G (x0 + u), summed per axis [N] */
} rs_model_point;

/* Progress report: done of total speeds finished. */
typedef void (*rs_progress_fn)(void *ctx, int done, int total);

/* 1D model of n elements along z (theory 3): chain = lumped masses,
 * bar = two-node bars with the given mass matrix.  Returns a new model (free
 * with rs_model_free) or NULL with a message in d. */
rs_model *rs_model_build_1d(const rs_spring *s, rs_model_kind kind, int elements, rs_mass_kind mass,
                            rs_diag *d);

/* 3D helix beam model of the spring along a wire-centreline mesh (theory 3,
 * docs/theory.md "helix"): 12-dof Timoshenko beams, dead coils seated.
 * Borrows s and mesh.  Returns a new model or NULL with a message in d. */
struct rs_mesh;
rs_model *rs_model_build_helix(const rs_spring *s, const struct rs_mesh *mesh, rs_diag *d);

/* Sweep speeds x offsets: one symbolic analysis, one numeric factorisation
 * per speed, the offsets as right-hand sides.  out has n_speed * n_offset
 * entries, out[i * n_offset + j] for speed i and offset j.  A speed at which
 * K - omega^2 G is not positive definite gives RS_CRITICAL points and the
 * sweep goes on.  progress may be NULL.  Returns RS_OK or a failure. */
int rs_model_sweep(const rs_model *m, int n_speed, const double *omega, int n_offset,
                   const double *z_a, rs_model_point *out, rs_progress_fn progress, void *ctx,
                   rs_diag *d);

/* Change the precompression to l [m] (installed length L_0 - l): the
 * prescribed axial displacement of the striking end's constraints becomes -l.
 * The stiffness and mass are unchanged (linear theory: the reference is the
 * free spring). */
void rs_model_set_precompression(rs_model *m, double l);

/* An empty model with arrays for n_node nodes of dof_per_node dofs and
 * n_fixed constraints (triplets with room for cap entries).  For builders. */
rs_model *rs_model_alloc(rs_model_kind kind, int n_node, int dof_per_node, int n_fixed, size_t cap);
void rs_model_free(rs_model *m); /* accepts NULL */

#endif /* RS_MODEL_H */
