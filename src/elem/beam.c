/* beam.c: 12-dof 3D Timoshenko beam: stiffness, consistent mass, frame, spin softening */
/* SPDX-License-Identifier: MIT */
#include <math.h>
#include <string.h>

#include "rs_elem.h"

#define PI 3.14159265358979323846

static double cowper_kappa(double poisson) { return 6.0 * (1.0 + poisson) / (7.0 + 6.0 * poisson); } /* (H6) */

void rs_section_circle(double wire_d, double youngs, double poisson, double density, rs_section *sec) {
    double d2 = wire_d * wire_d;
    sec->youngs = youngs;
    sec->shear = youngs / (2.0 * (1.0 + poisson));
    sec->density = density;
    sec->area = PI * d2 / 4.0;
    sec->inertia = PI * d2 * d2 / 64.0;
    sec->polar = PI * d2 * d2 / 32.0;
    sec->kappa = cowper_kappa(poisson);
    sec->torsion = sec->polar;
}

void rs_section_coiled_wire(double wire_d, double mean_d, double youngs, double poisson, double density,
                            rs_section *sec) {
    rs_section_circle(wire_d, youngs, poisson, density, sec);
    sec->torsion = sec->polar / (1.0 - rs_section_coiled_wire_term(wire_d, mean_d, poisson));
}

double rs_section_coiled_wire_term(double wire_d, double mean_d, double poisson) {
    /* (H6c): the 3D rate of a coiled wire is the formula's times 1 + 3/(16 C^2),
     * the Timoshenko rod's (torsion + direct shear) times 1 + 1/(2 kappa C^2) */
    double c = mean_d / wire_d;
    return (3.0 / 16.0 + 0.5 / cowper_kappa(poisson)) / (c * c);
}

double rs_beam_phi(const rs_section *sec, double length) {
    return 12.0 * sec->youngs * sec->inertia / (sec->kappa * sec->shear * sec->area * length * length);
}

static double norm3(const double v[3]) { return sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

static void cross3(const double a[3], const double b[3], double c[3]) {
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

double rs_beam_frame(const double x1[3], const double x2[3], const double ref[3], double t[9]) {
    double e1[3] = {x2[0] - x1[0], x2[1] - x1[1], x2[2] - x1[2]};
    double len = norm3(e1);
    if (!(len > 0.0) || !isfinite(len)) return 0.0;
    for (int i = 0; i < 3; i++)
        e1[i] /= len;
    double r[3] = {0, 0, 0}, c[3];
    int use_ref = 0;
    if (ref) {
        double nr = norm3(ref);
        cross3(e1, ref, c);
        use_ref = nr > 0.0 && isfinite(nr) && norm3(c) >= 1e-6 * nr;
        if (use_ref)
            for (int i = 0; i < 3; i++)
                r[i] = ref[i];
    }
    if (!use_ref) { /* the global axis least aligned with e1: |e1 x r| >= sqrt(2/3) */
        int k = 0;
        for (int i = 1; i < 3; i++)
            if (fabs(e1[i]) < fabs(e1[k])) k = i;
        r[k] = 1.0;
    }
    /* e2 = r - (r.e1) e1, normalised (Gram-Schmidt); e3 = e1 x e2 */
    double dot = r[0] * e1[0] + r[1] * e1[1] + r[2] * e1[2];
    double e2[3] = {r[0] - dot * e1[0], r[1] - dot * e1[1], r[2] - dot * e1[2]};
    double n2 = norm3(e2);
    for (int i = 0; i < 3; i++)
        e2[i] /= n2;
    double e3[3];
    cross3(e1, e2, e3);
    for (int i = 0; i < 3; i++) {
        t[i] = e1[i];
        t[3 + i] = e2[i];
        t[6 + i] = e3[i];
    }
    return len;
}

/* Put a symmetric 4 x 4 bending block a (dofs p[0..3]) into the 12 x 12 k. */
static void put4(double k[144], const int p[4], double a[4][4]) {
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            k[12 * p[i] + p[j]] += a[i <= j ? i : j][i <= j ? j : i];
}

/* Local dofs of the two bending planes: x-y uses (v1, r_z1, v2, r_z2),
 * x-z uses (w1, r_y1, w2, r_y2) with r_y = -dw/dx, so every coupling term
 * between a translation and a rotation changes sign (sgn = -1). */
static const int plane_xy[4] = {1, 5, 7, 11};
static const int plane_xz[4] = {2, 4, 8, 10};

void rs_beam_stiffness_local(const rs_section *sec, double length, double k[144]) {
    double L = length, phi = rs_beam_phi(sec, L);
    memset(k, 0, 144 * sizeof *k);
    double ea = sec->youngs * sec->area / L, gj = sec->shear * sec->torsion / L;
    k[12 * 0 + 0] = k[12 * 6 + 6] = ea; /* axial */
    k[12 * 0 + 6] = k[12 * 6 + 0] = -ea;
    k[12 * 3 + 3] = k[12 * 9 + 9] = gj; /* torsion */
    k[12 * 3 + 9] = k[12 * 9 + 3] = -gj;
    /* (H8): Timoshenko bending, Przemieniecki (1968) 5.6 */
    double c = sec->youngs * sec->inertia / ((1.0 + phi) * L * L * L);
    for (int plane = 0; plane < 2; plane++) {
        double s = plane == 0 ? 1.0 : -1.0;
        double a[4][4] = {{0}};
        a[0][0] = 12.0 * c;
        a[0][1] = s * 6.0 * L * c;
        a[0][2] = -12.0 * c;
        a[0][3] = s * 6.0 * L * c;
        a[1][1] = (4.0 + phi) * L * L * c;
        a[1][2] = -s * 6.0 * L * c;
        a[1][3] = (2.0 - phi) * L * L * c;
        a[2][2] = 12.0 * c;
        a[2][3] = -s * 6.0 * L * c;
        a[3][3] = (4.0 + phi) * L * L * c;
        put4(k, plane == 0 ? plane_xy : plane_xz, a);
    }
}

void rs_beam_mass_local(const rs_section *sec, double length, double m[144]) {
    double L = length, phi = rs_beam_phi(sec, L), p2 = phi * phi;
    memset(m, 0, 144 * sizeof *m);
    double rho = sec->density;
    double ma = rho * sec->area * L / 6.0, mj = rho * sec->polar * L / 6.0;
    m[12 * 0 + 0] = m[12 * 6 + 6] = 2.0 * ma; /* axial, linear shape functions */
    m[12 * 0 + 6] = m[12 * 6 + 0] = ma;
    m[12 * 3 + 3] = m[12 * 9 + 9] = 2.0 * mj; /* torsional inertia rho J */
    m[12 * 3 + 9] = m[12 * 9 + 3] = mj;
    /* (H9): translational (mt) and rotary (mr) inertia of the Timoshenko
     * shape functions, Friedman & Kosmatka (1993) / Przemieniecki (1968). */
    double mt = rho * sec->area * L / ((1.0 + phi) * (1.0 + phi));
    double mr = rho * sec->inertia / ((1.0 + phi) * (1.0 + phi) * L);
    double t11 = 13.0 / 35.0 + 7.0 / 10.0 * phi + p2 / 3.0;
    double t12 = (11.0 / 210.0 + 11.0 / 120.0 * phi + p2 / 24.0) * L;
    double t13 = 9.0 / 70.0 + 3.0 / 10.0 * phi + p2 / 6.0;
    double t14 = -(13.0 / 420.0 + 3.0 / 40.0 * phi + p2 / 24.0) * L;
    double t22 = (1.0 / 105.0 + phi / 60.0 + p2 / 120.0) * L * L;
    double t24 = -(1.0 / 140.0 + phi / 60.0 + p2 / 120.0) * L * L;
    double r11 = 6.0 / 5.0;
    double r12 = (1.0 / 10.0 - phi / 2.0) * L;
    double r22 = (2.0 / 15.0 + phi / 6.0 + p2 / 3.0) * L * L;
    double r24 = (-1.0 / 30.0 - phi / 6.0 + p2 / 6.0) * L * L;
    for (int plane = 0; plane < 2; plane++) {
        double s = plane == 0 ? 1.0 : -1.0;
        double a[4][4] = {{0}};
        a[0][0] = mt * t11 + mr * r11;
        a[0][1] = s * (mt * t12 + mr * r12);
        a[0][2] = mt * t13 - mr * r11;
        a[0][3] = s * (mt * t14 + mr * r12);
        a[1][1] = mt * t22 + mr * r22;
        a[1][2] = s * (-mt * t14 - mr * r12);
        a[1][3] = mt * t24 + mr * r24;
        a[2][2] = mt * t11 + mr * r11;
        a[2][3] = s * (-mt * t12 - mr * r12);
        a[3][3] = mt * t22 + mr * r22;
        put4(m, plane == 0 ? plane_xy : plane_xz, a);
    }
}

void rs_beam_to_global(const double t[9], const double local[144], double global[144]) {
    /* global = T^T local T, T = diag(t, t, t, t); done per 3 x 3 block:
     * G_ab = t^T L_ab t */
    for (int a = 0; a < 4; a++)
        for (int b = 0; b < 4; b++) {
            double w[3][3];
            for (int i = 0; i < 3; i++) /* w = L_ab t */
                for (int j = 0; j < 3; j++) {
                    double s = 0.0;
                    for (int k = 0; k < 3; k++)
                        s += local[12 * (3 * a + i) + 3 * b + k] * t[3 * k + j];
                    w[i][j] = s;
                }
            for (int i = 0; i < 3; i++)
                for (int j = 0; j < 3; j++) {
                    double s = 0.0;
                    for (int k = 0; k < 3; k++)
                        s += t[3 * k + i] * w[k][j];
                    global[12 * (3 * a + i) + 3 * b + j] = s;
                }
        }
    /* exact symmetry, whatever the rounding of the two products */
    for (int i = 0; i < 12; i++)
        for (int j = i + 1; j < 12; j++) {
            double s = 0.5 * (global[12 * i + j] + global[12 * j + i]);
            global[12 * i + j] = global[12 * j + i] = s;
        }
}

double rs_beam_stiffness(const rs_section *sec, const double x1[3], const double x2[3], const double ref[3],
                         double k[144]) {
    double t[9], local[144];
    double len = rs_beam_frame(x1, x2, ref, t);
    if (len == 0.0) return 0.0;
    rs_beam_stiffness_local(sec, len, local);
    rs_beam_to_global(t, local, k);
    return len;
}

double rs_beam_mass(const rs_section *sec, const double x1[3], const double x2[3], const double ref[3],
                    double m[144]) {
    double t[9], local[144];
    double len = rs_beam_frame(x1, x2, ref, t);
    if (len == 0.0) return 0.0;
    rs_beam_mass_local(sec, len, local);
    rs_beam_to_global(t, local, m);
    return len;
}

void rs_beam_spin_softening(const rs_section *sec, double length, double g[144]) {
    double c = sec->density * sec->area * length / 6.0; /* (H10) */
    memset(g, 0, 144 * sizeof *g);
    for (int comp = 1; comp <= 2; comp++) { /* u_y, u_z */
        int i = comp, j = 6 + comp;
        g[12 * i + i] = g[12 * j + j] = 2.0 * c;
        g[12 * i + j] = g[12 * j + i] = c;
    }
}
