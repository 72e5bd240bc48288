/* rs_elem.h: 12-dof 3D Timoshenko beam of circular wire section: stiffness, mass, spin softening */
/* SPDX-License-Identifier: MIT */
#ifndef RS_ELEM_H
#define RS_ELEM_H

/* Element dofs, local or global, in this order (docs/helix.md 3):
 *   node 1: u_x u_y u_z r_x r_y r_z   (0..5)
 *   node 2: u_x u_y u_z r_x r_y r_z   (6..11)
 * Every 12 x 12 matrix is row-major, k[12 * i + j]. */
#define RS_BEAM_NDOF 12

/* Section and material of a beam. */
typedef struct rs_section {
    double youngs;  /* E [Pa] */
    double shear;   /* G = E / (2 (1 + nu)) [Pa] */
    double density; /* rho [kg/m^3] */
    double area;    /* A [m^2] */
    double inertia; /* I = I_y = I_z, second moment of area [m^4] */
    double polar;   /* J, polar moment (mass, stresses) [m^4] */
    double torsion; /* torsion constant of the stiffness, GJ/L [m^4]: J for a straight
                     * wire, larger for a coiled one (rs_section_coiled_wire) */
    double kappa;   /* Timoshenko shear coefficient [-] */
} rs_section;

/* Solid circular wire of diameter wire_d [m]:  A = pi d^2/4, I = pi d^4/64,
 * J = pi d^4/32, kappa = 6 (1 + nu) / (7 + 6 nu) (Cowper 1966, eq. H6 of
 * docs/helix.md), G = E / (2 (1 + nu)). */
void rs_section_circle(double wire_d, double youngs, double poisson, double density, rs_section *sec);

/* The same wire coiled at mean diameter mean_d [m] (index C = mean_d / wire_d):
 * the torsion constant becomes J / (1 - (3/16 + 1/(2 kappa)) / C^2) (eq. H6c of
 * docs/helix.md).  A straight Timoshenko rod misses that the strongly curved
 * wire's inner fibres are shorter; this correction gives a 3D solid helix's
 * rate (C3D20R, measured: docs/helix.md 8) to 0.14 % at C = 5 ... 15 under an
 * axial load; it is only part of the 3D effect for other loads (docs/helix.md 3). */
void rs_section_coiled_wire(double wire_d, double mean_d, double youngs, double poisson, double density,
                            rs_section *sec);
/* The (H6c) term (3/16 + 1/(2 kappa)) / C^2 of that correction; being first order in 1/C^2 it
 * applies only while the term is below RS_COILED_WIRE_TERM_MAX (J_t at most doubled: the
 * helix builder refuses tighter coils; steel reaches it only at C < 1.23). */
#define RS_COILED_WIRE_TERM_MAX 0.5
double rs_section_coiled_wire_term(double wire_d, double mean_d, double poisson);

/* Shear-deformation parameter Phi = 12 E I / (kappa G A L^2) [-] (eq. H7). */
double rs_beam_phi(const rs_section *sec, double length);

/* Local frame of the element from node 1 at x1 to node 2 at x2 [m]:
 * rows of t (3 x 3, row-major) are e1 = (x2 - x1)/L, e2, e3 = e1 x e2, with
 * e2 the part of ref perpendicular to e1, normalised.  ref may be NULL, or
 * nearly parallel to e1 (|e1 x ref| < 1e-6 |ref|): then the global axis least
 * aligned with e1 is used instead.  Returns L [m], or 0 (t untouched) when
 * the nodes coincide or are not finite.  For a helix the builder passes the
 * inward radial direction at the element's midpoint, the principal normal
 * of the helix (docs/helix.md 3). */
double rs_beam_frame(const double x1[3], const double x2[3], const double ref[3], double t[9]);

/* Local stiffness (eq. H8): axial EA/L, torsion GJ/L, bending in the x-y
 * and x-z planes with the shear parameter Phi of rs_beam_phi. */
void rs_beam_stiffness_local(const rs_section *sec, double length, double k[144]);

/* Local consistent mass (eq. H9): translational and rotary inertia from the
 * Timoshenko shape functions (Friedman & Kosmatka 1993; Przemieniecki's
 * form with Phi), axial rho A L/6 [2 1; 1 2], torsion rho J L/6 [2 1; 1 2]. */
void rs_beam_mass_local(const rs_section *sec, double length, double m[144]);

/* global = T^T local T with T = diag(t, t, t, t) (12 x 12).  local and global
 * must not overlap. */
void rs_beam_to_global(const double t[9], const double local[144], double global[144]);

/* Global stiffness and mass of the element x1 -> x2 (frame as
 * rs_beam_frame).  Return the length L [m], or 0 (output untouched) for a
 * degenerate element. */
double rs_beam_stiffness(const rs_section *sec, const double x1[3], const double x2[3], const double ref[3],
                         double k[144]);
double rs_beam_mass(const rs_section *sec, const double x1[3], const double x2[3], const double ref[3],
                    double m[144]);

/* Spin-softening matrix of the element in GLOBAL dofs, rotation about the
 * global x axis (eq. H10): the translational mass projected perpendicular
 * to x, with linear shape functions,
 *     G_e = rho A L / 6 [2 1; 1 2]   on (u_y1, u_y2) and on (u_z1, u_z2),
 * zero elsewhere (u_x and all rotations).  omega^2 G_e x0 is then the exact
 * centrifugal load of the straight element whose position is interpolated
 * linearly, and -omega^2 G_e its spin softening (docs/helix.md 4). */
void rs_beam_spin_softening(const rs_section *sec, double length, double g[144]);

/* ---- corotational beam (src/elem/corot.c, docs/nonlinear.md) ---- */

/* Corotational 3D beam (after Battini & Pacoste 2002; docs/nonlinear.md
 * N3-N9): the linear Timoshenko element (H8) in a frame that follows the
 * chord and the mean nodal twist.  Reference: nodes X1, X2 [m], frame t0
 * (rows e1 e2 e3, from rs_beam_frame).  Current state: translations u1, u2
 * [m] and the nodal rotations from the reference as E_i = R_i - I
 * (row-major; the deviation keeps small rotations exact; R is updated
 * R <- exp(S(dw)) R by spatial spins dw).  Writes the global internal force
 * f (12: forces [N], moments [N m]) and, when k is not NULL, the tangent
 * df/d(u, w) (12 x 12 row-major, not symmetric away from equilibrium).
 * RS_OK, or RS_ERR_NUMERIC for a degenerate element or a local rotation
 * beyond about 1.4 rad (then the mesh is too coarse for the deformation). */
int rs_corot_beam(const rs_section *sec, const double X1[3], const double X2[3], const double t0[9],
                  const double u1[3], const double u2[3], const double E1[9], const double E2[9], double f[12],
                  double k[144]);

/* The parts of rs_corot_beam for an assembly: (N6) the local stiffness of
 * an element of reference length l0 [m] (7 x 7: axial and rotational rows
 * only), which depends on the reference alone; and the element on it, with
 * sym != 0 giving only the symmetric part of the tangent (what the assembly
 * uses, docs/nonlinear.md 3). */
void rs_corot_local_stiffness(const rs_section *sec, double l0, double kl[49]);
int rs_corot_element(const double kl[49], const double X1[3], const double X2[3], const double t0[9],
                     const double u1[3], const double u2[3], const double E1[9], const double E2[9], double f[12],
                     double k[144], int sym);

/* A node's rotation kept as E = R - I (row-major): the spatial spin update
 * R <- exp(S(spin)) R (N2), and the rotation vector of R (|theta| < pi). */
void rs_rotation_spin_update(const double spin[3], double e[9]);
void rs_rotation_vector(const double e[9], double th[3]);

#endif /* RS_ELEM_H */
