/* corot.c: corotational 3D beam element (Battini & Pacoste 2002) and the rotation updates of its nodes */
/* SPDX-License-Identifier: MIT */
#include <math.h>
#include <string.h>

#include "rs_elem.h"
#include "rs_util.h"

/* Equations (N1)...(N12) are those of docs/nonlinear.md. 3 x 3 matrices are
 * row-major, a[3 * i + j]. */

/* ---- small 3-vector and rotation helpers --------------------------------- */
static inline double dot3(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

static inline void skew3(const double v[3], double s[9])
{
    s[0] = 0.0, s[1] = -v[2], s[2] = v[1];
    s[3] = v[2], s[4] = 0.0, s[5] = -v[0];
    s[6] = -v[1], s[7] = v[0], s[8] = 0.0;
}

static inline void mul3(const double *restrict a, const double *restrict b, double *restrict c)
{
    for (int i = 0; i < 3; i++) {
        const double a0 = a[3 * i], a1 = a[3 * i + 1], a2 = a[3 * i + 2];
        c[3 * i] = a0 * b[0] + a1 * b[3] + a2 * b[6];
        c[3 * i + 1] = a0 * b[1] + a1 * b[4] + a2 * b[7];
        c[3 * i + 2] = a0 * b[2] + a1 * b[5] + a2 * b[8];
    }
}

/* c = a b^T */
static inline void mul3_abt(const double *restrict a, const double *restrict b, double *restrict c)
{
    for (int i = 0; i < 3; i++) {
        const double a0 = a[3 * i], a1 = a[3 * i + 1], a2 = a[3 * i + 2];
        c[3 * i] = a0 * b[0] + a1 * b[1] + a2 * b[2];
        c[3 * i + 1] = a0 * b[3] + a1 * b[4] + a2 * b[5];
        c[3 * i + 2] = a0 * b[6] + a1 * b[7] + a2 * b[8];
    }
}

static inline void matvec3(const double *restrict a, const double *restrict v, double *restrict y)
{
    for (int i = 0; i < 3; i++) y[i] = a[3 * i] * v[0] + a[3 * i + 1] * v[1] + a[3 * i + 2] * v[2];
}

/* Rotation vector theta (|theta| < pi, N2) of the rotation R = I + dev given
 * by the axial vector v of its skew part, v = sin(a) n, and c = cos a =
 * 1 + trace(dev)/2: theta = (a / sin a) v.  Taken from the deviation, small
 * rotations keep their relative precision.  Below sin a = 0.05 (and a <
 * pi/2) a / sin a = asin(s)/s is summed as its series in s^2 (truncation
 * below 5e-18), which also spares the atan2; above, atan2 keeps the angle
 * exact. */
static inline void rot_log_axial(const double v[3], double c, double th[3])
{
    double s2 = dot3(v, v), f;
    if (s2 < 2.5e-3 && c > 0.0)
        f = 1.0 + s2 * (1.0 / 6.0 + s2 * (3.0 / 40.0 + s2 * (5.0 / 112.0 + s2 * (35.0 / 1152.0 + s2 * (63.0 / 2816.0)))));
    else {
        double s = sqrt(s2);
        f = atan2(s, c) / s;
    }
    for (int i = 0; i < 3; i++) th[i] = f * v[i];
}

/* the same from the deviation dev = R - I itself */
static void rot_log_dev(const double dev[9], double th[3])
{
    double v[3] = {0.5 * (dev[7] - dev[5]), 0.5 * (dev[2] - dev[6]), 0.5 * (dev[3] - dev[1])};
    rot_log_axial(v, 1.0 + 0.5 * (dev[0] + dev[4] + dev[8]), th);
}

/* exp(S(theta)) - I by Rodrigues' formula (N2), series below 1e-4 rad;
 * above, (1 - cos a)/a^2 as 2 sin^2(a/2)/a^2, which has no cancellation
 * (1 - cos a lost up to 1e-8 of its digits just above 1e-4 rad). */
static void rot_exp_dev(const double th[3], double r[9])
{
    double a2 = dot3(th, th), a = sqrt(a2), sa, ca;
    if (a < 1e-4) {
        sa = 1.0 - a2 / 6.0 + a2 * a2 / 120.0;  /* sin a / a */
        ca = 0.5 - a2 / 24.0 + a2 * a2 / 720.0; /* (1 - cos a) / a^2 */
    } else {
        double sh = sin(0.5 * a), ch = cos(0.5 * a);
        sa = 2.0 * sh * ch / a;
        ca = 2.0 * sh * sh / a2;
    }
    /* sa S + ca S^2, S^2 = theta theta^T - a^2 I written out */
    double x = th[0], y = th[1], z = th[2], xy = ca * x * y, xz = ca * x * z, yz = ca * y * z;
    r[0] = -ca * (y * y + z * z), r[1] = xy - sa * z, r[2] = xz + sa * y;
    r[3] = xy + sa * z, r[4] = -ca * (x * x + z * z), r[5] = yz - sa * x;
    r[6] = xz - sa * y, r[7] = yz + sa * x, r[8] = -ca * (x * x + y * y);
}

/* The coefficients of Ts^-1(theta) = c1 I + c2 theta theta^T - S(theta)/2
 * (N5), c1 = (a/2) cot(a/2), c2 = (1 - c1)/a^2, series below a = 0.05;
 * with nu not NULL also nu(a) of K_h (N9), which only the tangent needs. */
static inline void ts_coefficients(double a2, double *c1, double *c2, double *nu)
{
    if (a2 < 0.05 * 0.05) {
        *c2 = 1.0 / 12.0 + a2 * (1.0 / 720.0 + a2 * (1.0 / 30240.0 + a2 * (1.0 / 1209600.0)));
        *c1 = 1.0 - a2 * *c2;
        if (nu) *nu = 1.0 / 360.0 + a2 * (1.0 / 7560.0 + a2 * (1.0 / 201600.0 + a2 * (1.0 / 5987520.0)));
    } else {
        double a = sqrt(a2);
        *c1 = 0.5 * a / tan(0.5 * a);
        *c2 = (1.0 - *c1) / a2;
        if (nu) {
            double sh = sin(0.5 * a);
            *nu = (a * (a + sin(a)) - 8.0 * sh * sh) / (4.0 * a2 * a2 * sh * sh);
        }
    }
}

/* The matrix Ts^-1(theta) of those coefficients. */
static void ts_inverse(const double th[3], double c1, double c2, double t[9])
{
    double s[9];
    skew3(th, s);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) t[3 * i + j] = (i == j ? c1 : 0.0) + c2 * th[i] * th[j] - 0.5 * s[3 * i + j];
}

/* m_a = Ts^-T(theta) m = c1 m + c2 theta (theta.m) + theta x m / 2 (N5),
 * without forming the matrix. */
static inline void ts_inverse_transpose_apply(const double th[3], double c1, double c2, const double m[3],
                                              double ma[3])
{
    double tm = c2 * dot3(th, m);
    ma[0] = c1 * m[0] + tm * th[0] + 0.5 * (th[1] * m[2] - th[2] * m[1]);
    ma[1] = c1 * m[1] + tm * th[1] + 0.5 * (th[2] * m[0] - th[0] * m[2]);
    ma[2] = c1 * m[2] + tm * th[2] + 0.5 * (th[0] * m[1] - th[1] * m[0]);
}

/* ---- the corotational element ------------------------------------------- */
/* (N6) the local stiffness: the linear element (H8) on (u_bar, theta_bar_1,
 * theta_bar_2) at the reference length l0; with no local transverse
 * displacement only its axial and rotational rows remain.  It depends on the
 * reference only, so the assembly computes it once per element. */
void rs_corot_local_stiffness(const rs_section *sec, double l0, double kl[49])
{
    double kfull[144];
    rs_beam_stiffness_local(sec, l0, kfull);
    static const int map[7] = {0, 3, 4, 5, 9, 10, 11};
    for (int i = 0; i < 7; i++)
        for (int j = 0; j < 7; j++) kl[7 * i + j] = kfull[12 * map[i] + map[j]];
}

int rs_corot_element(const double klv[49], const double X1[3], const double X2[3], const double t0[9],
                     const double u1[3], const double u2[3], const double E1[9], const double E2[9], double f[12],
                     double k[144], int sym)
{
    double D[3], du[3], dx[3];
    for (int i = 0; i < 3; i++) {
        D[i] = X2[i] - X1[i];
        du[i] = u2[i] - u1[i];
        dx[i] = D[i] + du[i];
    }
    double l0 = sqrt(dot3(D, D)), l = sqrt(dot3(dx, dx));
    if (!(l0 > 0.0) || !(l > 0.0) || !isfinite(l)) return RS_ERR_NUMERIC;
    /* (N3) u_bar = l - l0 from the displacements, free of cancellation */
    double ubar = (2.0 * dot3(D, du) + dot3(du, du)) / (l + l0);
    /* nodal images of e2, q_i = e2 + E_i e2 (global), their mean q (N4, N7) */
    const double *e2 = t0 + 3;
    double q1[3], q2[3], q[3], dq_mean[3];
    matvec3(E1, e2, q1);
    matvec3(E2, e2, q2);
    for (int i = 0; i < 3; i++) {
        dq_mean[i] = 0.5 * (q1[i] + q2[i]); /* q - e2 */
        q1[i] += e2[i];
        q2[i] += e2[i];
        q[i] = e2[i] + dq_mean[i];
    }
    /* (N4) corotated frame Rr = [r1 r2 r3]: r1 along the chord, r3 = r1 x q
     * normalised, q the mean of the nodal images of the reference e2.  It
     * is built in the reference frame R0 = t0^T as Rr = R0 (I + F), with the
     * deviations F computed directly, so that small deformations keep their
     * relative precision (docs/nonlinear.md 4). */
    double da[3], db[3], dc[3], g2[3], g3[3];
    matvec3(t0, du, da); /* R0^T du */
    da[0] -= ubar;
    double inv_l = 1.0 / l;
    for (int i = 0; i < 3; i++) da[i] *= inv_l; /* R0^T r1 - e_x */
    matvec3(t0, dq_mean, db);                /* R0^T q - e_y = R0^T (q - e2) */
    /* (e_x + a) x (e_y + b) = e_z + c, expanded so that c has no cancellation */
    dc[0] = da[1] * db[2] - da[2] * (1.0 + db[1]);
    dc[1] = da[2] * db[0] - (1.0 + da[0]) * db[2];
    dc[2] = (da[0] + db[1] + da[0] * db[1]) - da[1] * db[0];
    double n3m1 = (2.0 * dc[2] + dot3(dc, dc)), n3;
    n3 = sqrt(1.0 + n3m1);
    if (!(n3 > 1e-8)) return RS_ERR_NUMERIC;
    n3m1 /= (n3 + 1.0); /* |e_z + c| - 1 */
    for (int i = 0; i < 3; i++) g3[i] = (dc[i] - (i == 2 ? n3m1 : 0.0)) / n3; /* R0^T r3 - e_z */
    /* r2 = r3 x r1: (e_z + g3) x (e_x + a) - e_y */
    g2[0] = g3[1] * da[2] - (1.0 + g3[2]) * da[1];
    g2[1] = (da[0] + g3[2] + g3[2] * da[0]) - g3[0] * da[2];
    g2[2] = g3[0] * da[1] - g3[1] * (1.0 + da[0]);
    double fdev[9]; /* F: columns a, g2, g3 */
    for (int i = 0; i < 3; i++) fdev[3 * i] = da[i], fdev[3 * i + 1] = g2[i], fdev[3 * i + 2] = g3[i];
    /* R0 F (columns R0 a, R0 g2, R0 g3) and Rr = R0 (I + F), R0 = t0^T */
    double rf[9], rr[9];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            rf[3 * i + j] = t0[i] * fdev[j] + t0[3 + i] * fdev[3 + j] + t0[6 + i] * fdev[6 + j];
            rr[3 * i + j] = t0[3 * j + i] + rf[3 * i + j];
        }
    double r1[3] = {rr[0], rr[3], rr[6]}, r2[3] = {rr[1], rr[4], rr[7]};
    /* local rotations (N5): R_bar_i = Rr^T R_i R0 = (I + F)^T (I + Ebar_i),
     * Ebar_i = R0^T E_i R0, deviation F^T + Ebar_i + F^T Ebar_i.  Its log
     * needs only the axial vector v and the trace of its skew and diagonal
     * parts, and for a rotation Q axial(Q A Q^T) = Q axial(A), so with the
     * deviation in global axes G = R0 F R0^T:
     *   v = axial(F^T) + R0^T (axial(E_i) + axial(G^T E_i)),
     *   trace = trace(F) + trace(E_i) + trace(G^T E_i),
     * each term a deviation, and Ebar_i is never formed. */
    double gdev[9], vf[3] = {0.5 * (fdev[5] - fdev[7]), 0.5 * (fdev[6] - fdev[2]), 0.5 * (fdev[1] - fdev[3])};
    mul3(rf, t0, gdev);
    double th[2][3];
    for (int node = 0; node < 2; node++) {
        const double *e = node == 0 ? E1 : E2;
        double gte[9], w[3], v[3];
        for (int i = 0; i < 3; i++) /* G^T E_i */
            for (int j = 0; j < 3; j++) gte[3 * i + j] = gdev[i] * e[j] + gdev[3 + i] * e[3 + j] + gdev[6 + i] * e[6 + j];
        w[0] = 0.5 * ((e[7] - e[5]) + (gte[7] - gte[5]));
        w[1] = 0.5 * ((e[2] - e[6]) + (gte[2] - gte[6]));
        w[2] = 0.5 * ((e[3] - e[1]) + (gte[3] - gte[1]));
        matvec3(t0, w, v);
        for (int i = 0; i < 3; i++) v[i] += vf[i];
        double tr = (fdev[0] + fdev[4] + fdev[8]) + (e[0] + e[4] + e[8]) + (gte[0] + gte[4] + gte[8]);
        rot_log_axial(v, 1.0 + 0.5 * tr, th[node]);
        if (!(dot3(th[node], th[node]) < 2.0)) return RS_ERR_NUMERIC; /* local rotation beyond 1.4 rad */
    }
    /* (N6) local forces f_l = K_l p_l */
    const double (*kl)[7] = (const double (*)[7])klv;
    double pl[7] = {ubar, th[0][0], th[0][1], th[0][2], th[1][0], th[1][1], th[1][2]}, fl[7];
    for (int i = 0; i < 7; i++)
        fl[i] = kl[i][0] * pl[0] + kl[i][1] * pl[1] + kl[i][2] * pl[2] + kl[i][3] * pl[3] + kl[i][4] * pl[4] +
                kl[i][5] * pl[5] + kl[i][6] * pl[6];
    /* (N5) moments conjugate to the local spins: m_a = Ts^-T m */
    double c1[2], c2[2], nu[2] = {0.0, 0.0}, ma[6];
    for (int node = 0; node < 2; node++) {
        ts_coefficients(dot3(th[node], th[node]), &c1[node], &c2[node], k ? &nu[node] : NULL);
        ts_inverse_transpose_apply(th[node], c1[node], c2[node], fl + 1 + 3 * node, ma + 3 * node);
    }
    /* (N7) the eta's of G^T: local components of q, q1, q2 over q_2 */
    double ql[2] = {dot3(r1, q), dot3(r2, q)};
    double inv_q2 = 1.0 / ql[1];
    double eta = ql[0] * inv_q2;
    double eta11 = dot3(r1, q1) * inv_q2, eta12 = dot3(r2, q1) * inv_q2;
    double eta21 = dot3(r1, q2) * inv_q2, eta22 = dot3(r2, q2) * inv_q2;
    /* (N8) f = N r + E P^T m_a, r = [-r1 0 r1 0], with P = [0 I 0 0; 0 0 0 I]
     * - [G^T; G^T] written out: n = P^T m_a has n_1 = (0, s_z/l, -(eta s_x +
     * s_y)/l) = -n_3, n_2 = m_a1 + (-eta12, eta11, 0) s_x/2 and n_4 = m_a2 +
     * (-eta22, eta21, 0) s_x/2, s = m_a1 + m_a2 */
    double sv[3] = {ma[0] + ma[3], ma[1] + ma[4], ma[2] + ma[5]};
    double n_loc[12] = {0.0,
                        sv[2] * inv_l,
                        -(eta * sv[0] + sv[1]) * inv_l,
                        ma[0] - 0.5 * eta12 * sv[0],
                        ma[1] + 0.5 * eta11 * sv[0],
                        ma[2],
                        0.0,
                        -sv[2] * inv_l,
                        (eta * sv[0] + sv[1]) * inv_l,
                        ma[3] - 0.5 * eta22 * sv[0],
                        ma[4] + 0.5 * eta21 * sv[0],
                        ma[5]};
    double N = fl[0];
    for (int i = 0; i < 3; i++) {
        f[i] = -N * r1[i] + rr[3 * i + 1] * n_loc[1] + rr[3 * i + 2] * n_loc[2];
        f[6 + i] = -f[i];
        f[3 + i] = rr[3 * i] * n_loc[3] + rr[3 * i + 1] * n_loc[4] + rr[3 * i + 2] * n_loc[5];
        f[9 + i] = rr[3 * i] * n_loc[9] + rr[3 * i + 1] * n_loc[10] + rr[3 * i + 2] * n_loc[11];
    }
    if (!k) return RS_OK;

    /* ---- (N9) tangent, consistent with the spin update R <- exp(S(dw)) R ----
     * Every term is E X E^T with E = diag(Rr, Rr, Rr, Rr), so the tangent
     * is formed in the corotated frame (kloc) and rotated once at the end:
     * B = [r; P E^T] = B_l E^T with B_l = [-e_x 0 e_x 0; P], D3 = (I - r1
     * r1^T)/l = Rr diag(0, 1, 1) Rr^T / l, and r = E r_l. */
    double tinv[2][9];
    for (int node = 0; node < 2; node++) ts_inverse(th[node], c1[node], c2[node], tinv[node]);
    /* K_a = B_a^T K_l B_a + K_h, B_a = diag(1, Ts^-1(th1), Ts^-1(th2)),
     * block by block: w = K_l B_a, then ka = B_a^T w */
    double ka[7][7], w[7][7];
    for (int i = 0; i < 7; i++) {
        w[i][0] = kl[i][0];
        for (int node = 0; node < 2; node++) {
            const double *tn = tinv[node], *kr = kl[i] + 1 + 3 * node;
            double *wr = w[i] + 1 + 3 * node;
            wr[0] = kr[0] * tn[0] + kr[1] * tn[3] + kr[2] * tn[6];
            wr[1] = kr[0] * tn[1] + kr[1] * tn[4] + kr[2] * tn[7];
            wr[2] = kr[0] * tn[2] + kr[1] * tn[5] + kr[2] * tn[8];
        }
    }
    memcpy(ka[0], w[0], sizeof ka[0]);
    for (int node = 0; node < 2; node++) {
        const double *tn = tinv[node], *w0 = w[1 + 3 * node], *w1 = w[2 + 3 * node], *w2 = w[3 + 3 * node];
        for (int i = 0; i < 3; i++) {
            double *kr = ka[1 + 3 * node + i];
            const double t0i = tn[i], t1i = tn[3 + i], t2i = tn[6 + i];
            for (int j = 0; j < 7; j++) kr[j] = t0i * w0[j] + t1i * w1[j] + t2i * w2[j];
        }
    }
    for (int node = 0; node < 2; node++) {
        /* K_h = [c2 (th m^T - 2 m th^T + (th.m) I) + nu S(th)^2 m th^T - S(m)/2] Ts^-1 */
        const double *t = th[node], *mm = fl + 1 + 3 * node;
        double st[9], st2[9], sm[9], h[9], hm[3], kh[9];
        skew3(t, st);
        mul3(st, st, st2);
        skew3(mm, sm);
        matvec3(st2, mm, hm);
        double tm = dot3(t, mm);
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                h[3 * i + j] = c2[node] * (t[i] * mm[j] - 2.0 * mm[i] * t[j] + (i == j ? tm : 0.0)) +
                               nu[node] * hm[i] * t[j] - 0.5 * sm[3 * i + j];
        mul3(h, tinv[node], kh);
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++) ka[1 + 3 * node + i][1 + 3 * node + j] += kh[3 * i + j];
    }
    /* Translating the element rigidly changes nothing, and its nodal forces
     * balance (f_3 = -f_1 in N8): in every term below the rows and the
     * columns of node 2's translations are minus those of node 1's (columns
     * 6..8 of G^T and B_l are minus columns 0..2, and so on).  The local
     * tangent is therefore formed on the 9 dofs (u_1, w_1, w_2) as km, the
     * local dofs red[c], and the rest filled in at the end. */
    static const int red[9] = {0, 1, 2, 3, 4, 5, 9, 10, 11};
    /* (N7) G^T on those columns (local components): its first row g0,
     * nonzero on the columns g0_cols only, then e_z^T/l and -e_y^T/l */
    const double g0[9] = {0.0, 0.0, eta * inv_l, eta12 / 2.0, -eta11 / 2.0, 0.0, eta22 / 2.0, -eta21 / 2.0, 0.0};
    static const int g0_cols[5] = {2, 3, 4, 6, 7};
    /* km = B_l^T K_a B_l with B_l = S - [0; G^T; G^T], S = [-e_x 0 e_x 0;
     * 0 I 0 0; 0 0 0 I] (P = [0 I 0 0; 0 0 0 I] - [G^T; G^T], N7): first
     * W = K_a B_l = K_a S - K_s G^T with K_s = (K_a's columns w_1 + w_2),
     * then km = S^T W - G (W's rows w_1 + w_2) */
    double wb[7][9], km[9][9], ws[3][9];
    for (int i = 0; i < 7; i++) {
        double ks[3] = {ka[i][1] + ka[i][4], ka[i][2] + ka[i][5], ka[i][3] + ka[i][6]}, *wr = wb[i];
        wr[0] = -ka[i][0], wr[1] = 0.0, wr[2] = 0.0;
        for (int c = 0; c < 6; c++) wr[3 + c] = ka[i][1 + c];
        const double ks0 = ks[0];
        for (int n = 0; n < 5; n++) wr[g0_cols[n]] -= ks0 * g0[g0_cols[n]];
        wr[2] -= ks[1] * inv_l;
        wr[1] += ks[2] * inv_l;
    }
    for (int c = 0; c < 3; c++)
        for (int j = 0; j < 9; j++) ws[c][j] = wb[1 + c][j] + wb[4 + c][j];
    for (int j = 0; j < 9; j++) km[0][j] = -wb[0][j], km[1][j] = ws[2][j] * inv_l, km[2][j] = -ws[1][j] * inv_l;
    memcpy(km[3], wb[1], 6 * sizeof km[3]); /* rows w_1, w_2: W's rows 1..6 */
    for (int n = 0; n < 5; n++) {
        int i = g0_cols[n];
        const double gi = g0[i];
        for (int j = 0; j < 9; j++) km[i][j] -= gi * ws[0][j];
    }
    /* + N D, D = [D3 0 -D3 0; 0; -D3 0 D3 0; 0], locally D3 = diag(0, 1, 1)/l */
    km[1][1] += N * inv_l;
    km[2][2] += N * inv_l;
    /* - Q G^T + G a r_l^T, Q = [S(n_1); S(n_2); S(n_3); S(n_4)], n_3 = -n_1 */
    double av[3] = {0.0, eta * inv_l * (ma[0] + ma[3]) + (ma[1] + ma[4]) * inv_l, (ma[2] + ma[5]) * inv_l};
    for (int b = 0; b < 3; b++) {
        double sq[9];
        skew3(n_loc + (b == 2 ? 9 : 3 * b), sq);
        for (int i = 0; i < 3; i++) {
            const double si = sq[3 * i];
            for (int n = 0; n < 5; n++) km[3 * b + i][g0_cols[n]] -= si * g0[g0_cols[n]];
            km[3 * b + i][2] -= sq[3 * i + 1] * inv_l;
            km[3 * b + i][1] += sq[3 * i + 2] * inv_l;
        }
    }
    for (int n = 0; n < 5; n++) km[g0_cols[n]][0] -= g0[g0_cols[n]] * av[0];
    km[2][0] -= av[1] * inv_l;
    km[1][0] += av[2] * inv_l;
    /* - s_x E (d row_0 of G^T) E^T: the variation of the eta's of (N7), which
     * multiply the sum of the torsional moments s_x = m_a1x + m_a2x.  With
     * the local spins dw_r = G^T dp (frame) and dw_i (nodes),
     * d(q_iL) = S(q_iL)(dw_r - dw_i) (docs/nonlinear.md N9) */
    double sx = ma[0] + ma[3];
    double r3[3] = {rr[2], rr[5], rr[8]};
    double q1l[3] = {eta11 * ql[1], eta12 * ql[1], dot3(r3, q1)}, q2l[3] = {eta21 * ql[1], eta22 * ql[1], dot3(r3, q2)};
    double dq1[3][9], dq2[3][9];
    for (int node = 0; node < 2; node++) {
        double sq[9];
        skew3(node == 0 ? q1l : q2l, sq);
        double (*dqi)[9] = node == 0 ? dq1 : dq2;
        for (int i = 0; i < 3; i++) {
            const double si = sq[3 * i];
            for (int j = 0; j < 9; j++) dqi[i][j] = si * g0[j];
            dqi[i][2] += sq[3 * i + 1] * inv_l;
            dqi[i][1] -= sq[3 * i + 2] * inv_l;
            for (int c = 0; c < 3; c++) dqi[i][3 * (1 + node) + c] -= sq[3 * i + c]; /* the node's own spin */
        }
    }
    for (int j = 0; j < 9; j++) { /* + s_x sum_k v_k (d eta_k)^T on the rows of the eta's */
        double dq0 = 0.5 * (dq1[0][j] + dq2[0][j]), dqy = 0.5 * (dq1[1][j] + dq2[1][j]);
        double deta = (dq0 - eta * dqy) * inv_q2;
        double d11 = (dq1[0][j] - eta11 * dqy) * inv_q2, d12 = (dq1[1][j] - eta12 * dqy) * inv_q2;
        double d21 = (dq2[0][j] - eta21 * dqy) * inv_q2, d22 = (dq2[1][j] - eta22 * dqy) * inv_q2;
        km[2][j] += -sx * deta * inv_l;
        km[3][j] += -sx * d12 / 2.0;
        km[4][j] += sx * d11 / 2.0;
        km[6][j] += -sx * d22 / 2.0;
        km[7][j] += sx * d21 / 2.0;
    }
    /* k = E kloc E^T, block by block: Rr blk Rr^T; the symmetric part is
     * E sym(kloc) E^T, its lower blocks the transposes of the upper ones */
    if (sym)
        for (int i = 0; i < 9; i++)
            for (int j = i + 1; j < 9; j++) km[i][j] = km[j][i] = 0.5 * (km[i][j] + km[j][i]);
    for (int ab = 0; ab < 3; ab++)
        for (int bb = sym ? ab : 0; bb < 3; bb++) {
            double blk[9], t[9], out[9];
            for (int i = 0; i < 3; i++)
                for (int j = 0; j < 3; j++) blk[3 * i + j] = km[3 * ab + i][3 * bb + j];
            mul3(rr, blk, t);
            mul3_abt(t, rr, out);
            int gi = red[3 * ab], gj = red[3 * bb]; /* first global dof of the blocks */
            for (int i = 0; i < 3; i++)
                for (int j = 0; j < 3; j++) {
                    k[12 * (gi + i) + gj + j] = out[3 * i + j];
                    if (sym) k[12 * (gj + j) + gi + i] = out[3 * i + j];
                }
        }
    /* node 2's translations: k(2, b) = -k(1, b), k(a, 2) = -k(a, 1), k(2, 2) = k(1, 1) (blocks) */
    for (int i = 0; i < 12; i++)
        if (i < 6 || i > 8)
            for (int j = 0; j < 3; j++) k[12 * i + 6 + j] = -k[12 * i + j];
    for (int i = 0; i < 3; i++) {
        double *row = k + 12 * (6 + i);
        const double *row1 = k + 12 * i;
        for (int j = 0; j < 6; j++) row[j] = -row1[j];
        for (int j = 0; j < 3; j++) row[6 + j] = row1[j], row[9 + j] = -row1[9 + j];
    }
    return RS_OK;
}

int rs_corot_beam(const rs_section *sec, const double X1[3], const double X2[3], const double t0[9],
                  const double u1[3], const double u2[3], const double E1[9], const double E2[9], double f[12],
                  double k[144])
{
    double D[3] = {X2[0] - X1[0], X2[1] - X1[1], X2[2] - X1[2]}, kl[49];
    double l0 = sqrt(dot3(D, D));
    if (!(l0 > 0.0)) return RS_ERR_NUMERIC;
    rs_corot_local_stiffness(sec, l0, kl);
    return rs_corot_element(kl, X1, X2, t0, u1, u2, E1, E2, f, k, 0);
}


void rs_rotation_spin_update(const double spin[3], double e[9])
{
    /* R <- exp(S(spin)) R (N2), kept as E = R - I: E <- X + X E + E with X = exp(S(spin)) - I */
    double x[9], xe[9];
    rot_exp_dev(spin, x);
    mul3(x, e, xe);
    for (int c = 0; c < 9; c++) e[c] += x[c] + xe[c];
}

void rs_rotation_vector(const double e[9], double th[3]) { rot_log_dev(e, th); }

