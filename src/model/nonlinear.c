/* nonlinear.c: corotational 3D beam (Battini & Pacoste 2002) and Newton load/speed continuation of a helix */
/* SPDX-License-Identifier: MIT */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <omp.h>

#include "rs_elem.h"
#include "rs_model.h"

/* Equations (N1)...(N12) are those of docs/nonlinear.md. 3 x 3 matrices are
 * row-major, a[3 * i + j]. */

/* ---- small 3-vector and rotation helpers --------------------------------- */
static double dot3(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

static void skew3(const double v[3], double s[9])
{
    s[0] = 0.0, s[1] = -v[2], s[2] = v[1];
    s[3] = v[2], s[4] = 0.0, s[5] = -v[0];
    s[6] = -v[1], s[7] = v[0], s[8] = 0.0;
}

static void mul3(const double a[9], const double b[9], double c[9])
{
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) c[3 * i + j] = a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j];
}

static void matvec3(const double a[9], const double v[3], double y[3])
{
    for (int i = 0; i < 3; i++) y[i] = a[3 * i] * v[0] + a[3 * i + 1] * v[1] + a[3 * i + 2] * v[2];
}

static void matTvec3(const double a[9], const double v[3], double y[3])
{
    for (int i = 0; i < 3; i++) y[i] = a[i] * v[0] + a[3 + i] * v[1] + a[6 + i] * v[2];
}

/* Rotation vector of R = I + dev, |theta| < pi (N2), from the deviation so
 * that small rotations keep their relative precision; atan2 keeps the angle
 * exact near 0. */
static void rot_log_dev(const double dev[9], double th[3])
{
    double v[3] = {0.5 * (dev[7] - dev[5]), 0.5 * (dev[2] - dev[6]), 0.5 * (dev[3] - dev[1])};
    double s = sqrt(dot3(v, v)), c = 1.0 + 0.5 * (dev[0] + dev[4] + dev[8]);
    double a = atan2(s, c), f;
    if (a < 1e-4)
        f = 1.0 + a * a / 6.0 + 7.0 * a * a * a * a / 360.0; /* a / sin a */
    else
        f = a / s;
    for (int i = 0; i < 3; i++) th[i] = f * v[i];
}

/* exp(S(theta)) - I by Rodrigues' formula (N2), series below 1e-4 rad. */
static void rot_exp_dev(const double th[3], double r[9])
{
    double a2 = dot3(th, th), a = sqrt(a2), sa, ca;
    if (a < 1e-4) {
        sa = 1.0 - a2 / 6.0 + a2 * a2 / 120.0;  /* sin a / a */
        ca = 0.5 - a2 / 24.0 + a2 * a2 / 720.0; /* (1 - cos a) / a^2 */
    } else {
        sa = sin(a) / a;
        ca = (1.0 - cos(a)) / a2;
    }
    double s[9], s2[9];
    skew3(th, s);
    mul3(s, s, s2);
    for (int i = 0; i < 9; i++) r[i] = sa * s[i] + ca * s2[i];
}

/* Ts^-1(theta) = c1 I + c2 theta theta^T - S(theta)/2 (N5), with
 * c1 = (a/2) cot(a/2), c2 = (1 - c1)/a^2; also nu(a) of K_h (N9). */
static void ts_inverse(const double th[3], double t[9], double *c2_out, double *nu_out)
{
    double a2 = dot3(th, th), a = sqrt(a2), c1, c2, nu;
    if (a < 0.05) {
        c2 = 1.0 / 12.0 + a2 / 720.0 + a2 * a2 / 30240.0 + a2 * a2 * a2 / 1209600.0;
        c1 = 1.0 - a2 * c2;
        nu = 1.0 / 360.0 + a2 / 7560.0 + a2 * a2 / 201600.0 + a2 * a2 * a2 / 5987520.0;
    } else {
        c1 = 0.5 * a / tan(0.5 * a);
        c2 = (1.0 - c1) / a2;
        double sh = sin(0.5 * a);
        nu = (a * (a + sin(a)) - 8.0 * sh * sh) / (4.0 * a2 * a2 * sh * sh);
    }
    double s[9];
    skew3(th, s);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) t[3 * i + j] = (i == j ? c1 : 0.0) + c2 * th[i] * th[j] - 0.5 * s[3 * i + j];
    if (c2_out) *c2_out = c2;
    if (nu_out) *nu_out = nu;
}

/* ---- the corotational element ------------------------------------------- */
/* (N6) the local stiffness: the linear element (H8) on (u_bar, theta_bar_1,
 * theta_bar_2) at the reference length l0; with no local transverse
 * displacement only its axial and rotational rows remain.  It depends on the
 * reference only, so the assembly computes it once per element. */
static void corot_local_stiffness(const rs_section *sec, double l0, double kl[49])
{
    double kfull[144];
    rs_beam_stiffness_local(sec, l0, kfull);
    static const int map[7] = {0, 3, 4, 5, 9, 10, 11};
    for (int i = 0; i < 7; i++)
        for (int j = 0; j < 7; j++) kl[7 * i + j] = kfull[12 * map[i] + map[j]];
}

/* The element of rs_corot_beam on its local stiffness klv
 * (corot_local_stiffness); with sym, k is only the symmetric part of the
 * tangent (what the assembly uses, docs/nonlinear.md 3). */
static int corot_beam(const double klv[49], const double X1[3], const double X2[3], const double t0[9],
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
    /* (N4) corotated frame Rr = [r1 r2 r3]: r1 along the chord, r3 = r1 x q
     * normalised, q the mean of the nodal images of the reference e2.  It
     * is built in the reference frame R0 = t0^T as Rr = R0 (I + F), with the
     * deviations F computed directly, so that small deformations keep their
     * relative precision (docs/nonlinear.md 4). */
    double da[3], db[3], dc[3], g2[3], g3[3], ebar[2][9];
    matvec3(t0, du, da); /* R0^T du */
    da[0] -= ubar;
    for (int i = 0; i < 3; i++) da[i] /= l; /* R0^T r1 - e_x */
    for (int node = 0; node < 2; node++) { /* R0^T E_i R0 */
        const double *e = node == 0 ? E1 : E2;
        double tmp[9];
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++) tmp[3 * i + j] = e[3 * i] * t0[3 * j] + e[3 * i + 1] * t0[3 * j + 1] + e[3 * i + 2] * t0[3 * j + 2];
        mul3(t0, tmp, ebar[node]);
    }
    for (int i = 0; i < 3; i++) db[i] = 0.5 * (ebar[0][3 * i + 1] + ebar[1][3 * i + 1]); /* R0^T q - e_y */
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
    double rr[9], r0[9]; /* Rr = R0 (I + F), R0 = t0^T */
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) r0[3 * i + j] = t0[3 * j + i];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            rr[3 * i + j] = r0[3 * i + j] + r0[3 * i] * fdev[j] + r0[3 * i + 1] * fdev[3 + j] + r0[3 * i + 2] * fdev[6 + j];
    double r1[3] = {rr[0], rr[3], rr[6]}, r2[3] = {rr[1], rr[4], rr[7]}, r3[3] = {rr[2], rr[5], rr[8]};
    /* nodal images of e2 (global), for the eta's of (N7) */
    const double *e2 = t0 + 3;
    double q1[3], q2[3], q[3];
    matvec3(E1, e2, q1);
    matvec3(E2, e2, q2);
    for (int i = 0; i < 3; i++) {
        q1[i] += e2[i];
        q2[i] += e2[i];
        q[i] = 0.5 * (q1[i] + q2[i]);
    }
    /* local rotations (N5): R_bar_i = Rr^T R_i R0 = (I + F)^T (I + Ebar_i),
     * deviation F^T + Ebar_i + F^T Ebar_i */
    double th[2][3];
    for (int node = 0; node < 2; node++) {
        double dev[9];
        const double *eb = ebar[node];
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                dev[3 * i + j] = fdev[3 * j + i] + eb[3 * i + j] +
                                 (fdev[i] * eb[j] + fdev[3 + i] * eb[3 + j] + fdev[6 + i] * eb[6 + j]);
        rot_log_dev(dev, th[node]);
        if (!(dot3(th[node], th[node]) < 2.0)) return RS_ERR_NUMERIC; /* local rotation beyond 1.4 rad */
    }
    /* (N6) local forces f_l = K_l p_l */
    const double (*kl)[7] = (const double (*)[7])klv;
    double pl[7] = {ubar, th[0][0], th[0][1], th[0][2], th[1][0], th[1][1], th[1][2]}, fl[7];
    for (int i = 0; i < 7; i++) {
        fl[i] = 0.0;
        for (int j = 0; j < 7; j++) fl[i] += kl[i][j] * pl[j];
    }
    /* (N5) moments conjugate to the local spins: m_a = Ts^-T m */
    double tinv[2][9], c2[2], nu[2], ma[6];
    for (int node = 0; node < 2; node++) {
        ts_inverse(th[node], tinv[node], &c2[node], &nu[node]);
        matTvec3(tinv[node], fl + 1 + 3 * node, ma + 3 * node);
    }
    /* (N7) G^T (3 x 12, local components) and P = [0 I 0 0; 0 0 0 I] - [G^T; G^T] */
    double ql[3] = {dot3(r1, q), dot3(r2, q), dot3(r3, q)};
    double eta = ql[0] / ql[1];
    double eta11 = dot3(r1, q1) / ql[1], eta12 = dot3(r2, q1) / ql[1];
    double eta21 = dot3(r1, q2) / ql[1], eta22 = dot3(r2, q2) / ql[1];
    double gt[3][12];
    memset(gt, 0, sizeof gt);
    gt[0][2] = eta / l, gt[0][3] = eta12 / 2.0, gt[0][4] = -eta11 / 2.0;
    gt[0][8] = -eta / l, gt[0][9] = eta22 / 2.0, gt[0][10] = -eta21 / 2.0;
    gt[1][2] = 1.0 / l, gt[1][8] = -1.0 / l;
    gt[2][1] = -1.0 / l, gt[2][7] = 1.0 / l;
    double p[6][12];
    for (int i = 0; i < 6; i++)
        for (int j = 0; j < 12; j++) p[i][j] = -gt[i % 3][j];
    for (int i = 0; i < 3; i++) p[i][3 + i] += 1.0, p[3 + i][9 + i] += 1.0;
    /* (N8) f = N r + E P^T m_a, r = [-r1 0 r1 0] */
    double n_loc[12], rv[12] = {-r1[0], -r1[1], -r1[2], 0, 0, 0, r1[0], r1[1], r1[2], 0, 0, 0};
    for (int j = 0; j < 12; j++) {
        n_loc[j] = 0.0;
        for (int i = 0; i < 6; i++) n_loc[j] += p[i][j] * ma[i];
    }
    double N = fl[0];
    for (int b = 0; b < 4; b++) {
        double g[3];
        matvec3(rr, n_loc + 3 * b, g);
        for (int i = 0; i < 3; i++) f[3 * b + i] = N * rv[3 * b + i] + g[i];
    }
    if (!k) return RS_OK;

    /* ---- (N9) tangent, consistent with the spin update R <- exp(S(dw)) R ----
     * Every term is E X E^T with E = diag(Rr, Rr, Rr, Rr), so the tangent
     * is formed in the corotated frame (kloc) and rotated once at the end:
     * B = [r; P E^T] = B_l E^T with B_l = [-e_x 0 e_x 0; P], D3 = (I - r1
     * r1^T)/l = Rr diag(0, 1, 1) Rr^T / l, and r = E r_l. */
    /* K_a = B_a^T K_l B_a + K_h, B_a = diag(1, Ts^-1(th1), Ts^-1(th2)),
     * block by block: w = K_l B_a, then ka = B_a^T w */
    double ka[7][7], w[7][7];
    for (int i = 0; i < 7; i++) {
        w[i][0] = kl[i][0];
        for (int node = 0; node < 2; node++)
            for (int j = 0; j < 3; j++) {
                const double *tn = tinv[node], *kr = kl[i] + 1 + 3 * node;
                w[i][1 + 3 * node + j] = kr[0] * tn[j] + kr[1] * tn[3 + j] + kr[2] * tn[6 + j];
            }
    }
    for (int j = 0; j < 7; j++) {
        ka[0][j] = w[0][j];
        for (int node = 0; node < 2; node++)
            for (int i = 0; i < 3; i++) {
                const double *tn = tinv[node];
                int r = 1 + 3 * node;
                ka[r + i][j] = tn[i] * w[r][j] + tn[3 + i] * w[r + 1][j] + tn[6 + i] * w[r + 2][j];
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
    /* kloc = B_l^T K_a B_l, over the nonzeros of B_l only (about 26 of 84) */
    double bl[7][12], kb[7][12], kloc[12][12];
    memset(bl, 0, sizeof bl);
    bl[0][0] = -1.0, bl[0][6] = 1.0;
    for (int i = 0; i < 6; i++)
        for (int j = 0; j < 12; j++) bl[1 + i][j] = p[i][j];
    memset(kb, 0, sizeof kb);
    memset(kloc, 0, sizeof kloc);
    for (int q2i = 0; q2i < 7; q2i++)
        for (int j = 0; j < 12; j++) {
            double b = bl[q2i][j];
            if (b == 0.0) continue;
            for (int i = 0; i < 7; i++) kb[i][j] += ka[i][q2i] * b;
        }
    for (int q2i = 0; q2i < 7; q2i++)
        for (int i = 0; i < 12; i++) {
            double b = bl[q2i][i];
            if (b == 0.0) continue;
            for (int j = 0; j < 12; j++) kloc[i][j] += b * kb[q2i][j];
        }
    /* + N D, D = [D3 0 -D3 0; 0; -D3 0 D3 0; 0], locally D3 = diag(0, 1, 1)/l */
    for (int c = 1; c < 3; c++) {
        kloc[c][c] += N / l;
        kloc[6 + c][6 + c] += N / l;
        kloc[c][6 + c] -= N / l;
        kloc[6 + c][c] -= N / l;
    }
    /* - E Q G^T E^T + E G a r^T, Q = [S(n_1); S(n_2); S(n_3); S(n_4)] */
    double av[3] = {0.0, eta / l * (ma[0] + ma[3]) + (ma[1] + ma[4]) / l, (ma[2] + ma[5]) / l};
    double qg[12][12], ga[12];
    for (int b = 0; b < 4; b++) {
        double sq[9];
        skew3(n_loc + 3 * b, sq);
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 12; j++) qg[3 * b + i][j] = sq[3 * i] * gt[0][j] + sq[3 * i + 1] * gt[1][j] + sq[3 * i + 2] * gt[2][j];
    }
    for (int j = 0; j < 12; j++) ga[j] = gt[0][j] * av[0] + gt[1][j] * av[1] + gt[2][j] * av[2];
    /* - s_x E (d row_0 of G^T) E^T: the variation of the eta's of (N7), which
     * multiply the sum of the torsional moments s_x = m_a1x + m_a2x.  With
     * the local spins dw_r = G^T dp (frame) and dw_i (nodes),
     * d(q_iL) = S(q_iL)(dw_r - dw_i) (docs/nonlinear.md N9) */
    double sx = ma[0] + ma[3];
    double q1l[3] = {eta11 * ql[1], eta12 * ql[1], dot3(r3, q1)}, q2l[3] = {eta21 * ql[1], eta22 * ql[1], dot3(r3, q2)};
    double dq1[3][12], dq2[3][12], dq[3][12];
    for (int node = 0; node < 2; node++) {
        double sq[9];
        skew3(node == 0 ? q1l : q2l, sq);
        double (*dqi)[12] = node == 0 ? dq1 : dq2;
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 12; j++) {
                double v = sq[3 * i] * gt[0][j] + sq[3 * i + 1] * gt[1][j] + sq[3 * i + 2] * gt[2][j];
                int c = j - (node == 0 ? 3 : 9);
                if (c >= 0 && c < 3) v -= sq[3 * i + c];
                dqi[i][j] = v;
            }
    }
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 12; j++) dq[i][j] = 0.5 * (dq1[i][j] + dq2[i][j]);
    double kel[12][12]; /* local: - s_x sum_k v_k (d eta_k)^T */
    memset(kel, 0, sizeof kel);
    for (int j = 0; j < 12; j++) {
        double deta = (dq[0][j] - eta * dq[1][j]) / ql[1];
        double d11 = (dq1[0][j] - eta11 * dq[1][j]) / ql[1], d12 = (dq1[1][j] - eta12 * dq[1][j]) / ql[1];
        double d21 = (dq2[0][j] - eta21 * dq[1][j]) / ql[1], d22 = (dq2[1][j] - eta22 * dq[1][j]) / ql[1];
        kel[2][j] = -sx * deta / l;
        kel[8][j] = sx * deta / l;
        kel[3][j] = -sx * d12 / 2.0;
        kel[4][j] = sx * d11 / 2.0;
        kel[9][j] = -sx * d22 / 2.0;
        kel[10][j] = sx * d21 / 2.0;
    }
    for (int i = 0; i < 12; i++)
        for (int j = 0; j < 12; j++) qg[i][j] -= kel[i][j]; /* qg enters with a minus sign below */
    /* - Q G^T (+ the eta terms, in qg) + G a r_l^T, r_l = [-e_x 0 e_x 0] */
    for (int i = 0; i < 12; i++) {
        for (int j = 0; j < 12; j++) kloc[i][j] -= qg[i][j];
        kloc[i][0] -= ga[i];
        kloc[i][6] += ga[i];
    }
    /* k = E kloc E^T, block by block: Rr blk Rr^T; the symmetric part is
     * E sym(kloc) E^T, its lower blocks the transposes of the upper ones */
    if (sym)
        for (int i = 0; i < 12; i++)
            for (int j = i + 1; j < 12; j++) kloc[i][j] = kloc[j][i] = 0.5 * (kloc[i][j] + kloc[j][i]);
    double rrt[9];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) rrt[3 * i + j] = rr[3 * j + i];
    for (int ab = 0; ab < 4; ab++)
        for (int bb = sym ? ab : 0; bb < 4; bb++) {
            double blk[9], tmp[9], out[9];
            for (int i = 0; i < 3; i++)
                for (int j = 0; j < 3; j++) blk[3 * i + j] = kloc[3 * ab + i][3 * bb + j];
            mul3(rr, blk, tmp);
            mul3(tmp, rrt, out);
            for (int i = 0; i < 3; i++)
                for (int j = 0; j < 3; j++) {
                    k[12 * (3 * ab + i) + 3 * bb + j] = out[3 * i + j];
                    if (sym) k[12 * (3 * bb + j) + 3 * ab + i] = out[3 * i + j];
                }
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
    corot_local_stiffness(sec, l0, kl);
    return corot_beam(kl, X1, X2, t0, u1, u2, E1, E2, f, k, 0);
}

/* ---- the assembled nonlinear problem ------------------------------------- */
void rs_nl_options_default(rs_nl_options *o)
{
    memset(o, 0, sizeof *o);
    o->max_iter = 25;
    o->load_steps = 4;
    o->max_cuts = 10;
    o->rtol = 1e-10;
    o->reaction_rtol = 1e-8;
    o->predictor = 1;
}

#define NL_COIL_CLASH -0.05 /* relative axial gap of two nodes one turn apart: a clash */

typedef struct nl_work {
    const rs_model *m;
    rs_diag *d;
    rs_nl_options opt;
    rs_section sec;
    int n_elem;
    int *elem;        /* n_elem x 2 node indices */
    double *t0;       /* n_elem x 9 reference frames (rows e1 e2 e3) */
    double *kl;       /* n_elem x 49 local stiffnesses (N6) */
    double *ut;       /* n_node x 3 translations [m] */
    double *rot;      /* n_node x 9 nodal rotation from the reference, minus I */
    double *fixcur;   /* n_fixed: value now imposed on each constrained dof [m, rad] */
    double *fint, *fext, *res, *du, *dfix, *xp, *rhs;
    double *rprev;    /* n_fixed: reactions of the previous iterate */
    double lref;      /* model size [m] */
    double wire_d;    /* [m] */
    int n_pair;       /* node pairs one turn apart along the wire, for the coil-contact check */
    int *pair;        /* n_pair x 2 */
    rs_triplet *kt;   /* tangent, full element blocks */
    int kt_laid;      /* kt's rows and columns are those of every tangent assembly */
    rs_solver *solver;
    int iterations;   /* total Newton iterations */
    double rho;       /* fast sweep: residual ratio of the last corrector iteration of the offset's last point */
    int last_it;      /* fast sweep: the iteration at which that point converged (0: none yet) */
    /* last residual evaluation */
    double res_force, res_moment, fref;
    /* saved state for step cuts */
    double *s_ut, *s_rot, *s_fix;
} nl_work;

static void nl_free(nl_work *w)
{
    if (!w) return;
    free(w->elem);
    free(w->pair);
    free(w->t0);
    free(w->kl);
    free(w->ut);
    free(w->rot);
    free(w->fixcur);
    free(w->fint);
    free(w->fext);
    free(w->res);
    free(w->du);
    free(w->dfix);
    free(w->xp);
    free(w->rhs);
    free(w->rprev);
    free(w->s_ut);
    free(w->s_rot);
    free(w->s_fix);
    rs_triplet_free(w->kt);
    rs_solver_free(w->solver);
    free(w);
}

static void nl_reset(nl_work *w)
{
    const rs_model *m = w->m;
    memset(w->ut, 0, (size_t)m->n_node * 3 * sizeof *w->ut);
    for (int i = 0; i < m->n_node; i++)
        for (int c = 0; c < 9; c++) w->rot[9 * i + c] = 0.0; /* R - I */
    memset(w->fixcur, 0, ((size_t)m->n_fixed + 1) * sizeof *w->fixcur);
}

static void nl_save(nl_work *w, int restore)
{
    size_t nn = (size_t)w->m->n_node, nf = (size_t)w->m->n_fixed + 1;
    if (restore) {
        memcpy(w->ut, w->s_ut, 3 * nn * sizeof(double));
        memcpy(w->rot, w->s_rot, 9 * nn * sizeof(double));
        memcpy(w->fixcur, w->s_fix, nf * sizeof(double));
    } else {
        memcpy(w->s_ut, w->ut, 3 * nn * sizeof(double));
        memcpy(w->s_rot, w->rot, 9 * nn * sizeof(double));
        memcpy(w->s_fix, w->fixcur, nf * sizeof(double));
    }
}

/* Internal forces (and the symmetrised tangent into w->kt) at the current state. */
static int nl_assemble(nl_work *w, int tangent)
{
    const rs_model *m = w->m;
    memset(w->fint, 0, (size_t)m->n_dof * sizeof *w->fint);
    if (tangent && !w->kt_laid) w->kt->nnz = 0;
    size_t pos = 0; /* once laid out, the triplets keep their places: only the values are written */
    for (int e = 0; e < w->n_elem; e++) {
        int a = w->elem[2 * e], b = w->elem[2 * e + 1];
        double fe[12], ke[144];
        int st = corot_beam(w->kl + 49 * e, m->node_xyz + 3 * a, m->node_xyz + 3 * b, w->t0 + 9 * e, w->ut + 3 * a,
                            w->ut + 3 * b, w->rot + 9 * a, w->rot + 9 * b, fe, tangent ? ke : NULL, 1);
        if (st != RS_OK) return st;
        int dof[12];
        for (int c = 0; c < 6; c++) dof[c] = 6 * a + c, dof[6 + c] = 6 * b + c;
        for (int i = 0; i < 12; i++) w->fint[dof[i]] += fe[i];
        if (!tangent) continue;
        /* the symmetric part (docs/nonlinear.md 3: the skew part vanishes
         * at equilibrium when no moments are applied); every entry is
         * added, zeros too, so the pattern never changes */
        for (int i = 0; i < 12; i++)
            for (int j = 0; j < 12; j++) {
                int gi = dof[i], gj = dof[j];
                if (gi > gj) continue;
                if (w->kt_laid)
                    w->kt->val[pos++] = ke[12 * i + j];
                else if (rs_triplet_add(w->kt, gi, gj, ke[12 * i + j]) != RS_OK)
                    return RS_ERR_NOMEM;
            }
    }
    if (tangent) w->kt_laid = 1;
    return RS_OK;
}

/* External load omega^2 G (x0 + u) + lambda f_dead (N10) and the residual
 * fint - fext; norms on the free dofs, reactions at the fixed ones. */
static void nl_residual(nl_work *w, double omega, double z_a, double lambda, const double *f_dead)
{
    const rs_model *m = w->m;
    size_t n = (size_t)m->n_dof;
    for (int i = 0; i < m->n_node; i++)
        for (int c = 0; c < 6; c++) {
            size_t k = 6 * (size_t)i + (size_t)c;
            w->xp[k] = m->pos[k] + z_a * m->shift[k] + (c < 3 ? w->ut[3 * i + c] : 0.0);
        }
    rs_triplet_mult(m->G, w->xp, w->fext);
    double w2 = omega * omega, fref = 0.0;
    for (size_t k = 0; k < n; k++) {
        w->fext[k] = w2 * w->fext[k] + (f_dead ? lambda * f_dead[k] : 0.0);
        w->res[k] = w->fint[k] - w->fext[k];
        if (k % 6 < 3) fref += fabs(w->fext[k]);
    }
    for (int k = 0; k < m->n_fixed; k++) {
        if (m->fixed[k] % 6 < 3) fref += fabs(w->res[m->fixed[k]]);
        w->xp[m->fixed[k]] = NAN; /* mark: not a free dof */
    }
    double rf = 0.0, rm = 0.0;
    for (size_t k = 0; k < n; k++) {
        if (isnan(w->xp[k])) continue;
        if (k % 6 < 3)
            rf += w->res[k] * w->res[k];
        else
            rm += w->res[k] * w->res[k];
    }
    w->res_force = sqrt(rf);
    w->res_moment = sqrt(rm);
    w->fref = fref > 1e-300 ? fref : 1e-300;
}

#define NL_UNSTABLE 100 /* converged, but the tangent is not positive definite */

/* Newton at fixed (omega, z_a, lambda): the constrained dofs go to lambda
 * times their prescribed values.  RS_OK; RS_CRITICAL (a tangent was not
 * positive definite), NL_UNSTABLE (converged to an equilibrium whose tangent
 * is not positive definite), RS_ERR_NUMERIC (no convergence), RS_ERR_NOMEM. */
static int nl_newton(nl_work *w, int stage, double omega, double z_a, double lambda, const double *f_dead,
                     int check_stable, int *iters)
{
    const rs_model *m = w->m;
    size_t n = (size_t)m->n_dof;
    int pending = 0;
    for (int k = 0; k < m->n_fixed; k++) {
        w->dfix[k] = lambda * m->fixed_u[k] - w->fixcur[k];
        if (w->dfix[k] != 0.0) pending = 1;
    }
    double first = -1.0, prev = HUGE_VAL;
    for (int it = 0;; it++) {
        int st = nl_assemble(w, 1);
        if (st != RS_OK) return st == RS_ERR_NOMEM ? st : RS_ERR_NUMERIC;
        nl_residual(w, omega, z_a, lambda, f_dead);
        double rf = w->res_force / w->fref, rm = w->res_moment / (w->fref * w->lref);
        double dr = 0.0;
        for (int k = 0; k < m->n_fixed; k++) {
            double r = w->res[m->fixed[k]];
            double scale = m->fixed[k] % 6 < 3 ? 1.0 : w->lref;
            dr = fmax(dr, fabs(r - w->rprev[k]) / scale);
            w->rprev[k] = r;
        }
        dr /= w->fref;
        if (w->opt.monitor) w->opt.monitor(w->opt.ctx, stage, stage == 1 ? lambda : omega, it, rf, rm);
        if (!isfinite(rf) || !isfinite(rm)) return RS_ERR_NUMERIC;
        double worst = fmax(rf, rm);
        /* converged: the residual below rtol, or stalled at the round-off
         * floor within 1e3 rtol (the axial force of a stiff wire is a small
         * difference of large displacements: docs/nonlinear.md 4); and the
         * reactions settled */
        int small = worst <= w->opt.rtol || (it >= 2 && worst <= 1e3 * w->opt.rtol && worst > 0.3 * prev);
        prev = worst;
        if (!pending && small && (it == 0 || dr <= w->opt.reaction_rtol)) {
            *iters = it;
            if (!check_stable) return RS_OK;
            st = rs_solver_set_stiffness(w->solver, w->kt);
            if (st != RS_OK) return st;
            st = rs_solver_factorize(w->solver, omega);
            return st == RS_CRITICAL ? NL_UNSTABLE : st;
        }
        if (it <= 1) first = fmax(first, worst); /* it = 0 may precede the prescribed increments */
        if (it >= w->opt.max_iter || (it >= 3 && worst > 1e3 * first)) return RS_ERR_NUMERIC;
        /* K_T - omega^2 G (N11) on the analysed pattern */
        st = rs_solver_set_stiffness(w->solver, w->kt);
        if (st == RS_OK) st = rs_solver_factorize(w->solver, omega);
        if (st != RS_OK) return st;
        for (size_t k = 0; k < n; k++) w->rhs[k] = -w->res[k];
        st = rs_solver_solve(w->solver, 1, w->rhs, w->dfix, w->du, NULL);
        if (st != RS_OK) return st;
        w->iterations++;
        for (int i = 0; i < m->n_node; i++) {
            for (int c = 0; c < 3; c++) w->ut[3 * i + c] += w->du[6 * i + c];
            /* spin update R <- exp(S(dw)) R (N2), kept as E = R - I:
             * E <- X + X E + E with X = exp(S(dw)) - I */
            double x[9], xe[9], *e = w->rot + 9 * i;
            rot_exp_dev(w->du + 6 * i + 3, x);
            mul3(x, e, xe);
            for (int c = 0; c < 9; c++) e[c] += x[c] + xe[c];
        }
        for (int k = 0; k < m->n_fixed; k++) {
            w->fixcur[k] += w->dfix[k];
            w->dfix[k] = 0.0;
        }
        pending = 0;
    }
}

static nl_work *nl_alloc(const rs_model *m, const rs_spring *s, const rs_nl_options *opt, rs_diag *d)
{
    nl_work *w = calloc(1, sizeof *w);
    if (!w) {
        rs_diag_error(d, NULL, 0, NULL, "out of memory for the nonlinear solver");
        return NULL;
    }
    w->m = m;
    w->d = d;
    if (opt)
        w->opt = *opt;
    else
        rs_nl_options_default(&w->opt);
    rs_section_coiled_wire(s->wire_d, s->mean_d, s->youngs, s->poisson, s->density, &w->sec);
    if (rs_model_helix_elements(m, s, &w->n_elem, &w->elem, d) != RS_OK) {
        nl_free(w);
        return NULL;
    }
    size_t n = (size_t)m->n_dof, nn = (size_t)m->n_node, nf = (size_t)m->n_fixed + 1;
    w->t0 = malloc((size_t)w->n_elem * 9 * sizeof *w->t0);
    w->kl = malloc((size_t)w->n_elem * 49 * sizeof *w->kl);
    w->ut = malloc(3 * nn * sizeof *w->ut);
    w->rot = malloc(9 * nn * sizeof *w->rot);
    w->s_ut = malloc(3 * nn * sizeof *w->s_ut);
    w->s_rot = malloc(9 * nn * sizeof *w->s_rot);
    w->fixcur = calloc(nf, sizeof *w->fixcur);
    w->s_fix = calloc(nf, sizeof *w->s_fix);
    w->dfix = calloc(nf, sizeof *w->dfix);
    w->rprev = calloc(nf, sizeof *w->rprev);
    w->fint = malloc(n * sizeof *w->fint);
    w->fext = malloc(n * sizeof *w->fext);
    w->res = malloc(n * sizeof *w->res);
    w->du = malloc(n * sizeof *w->du);
    w->xp = malloc(n * sizeof *w->xp);
    w->rhs = malloc(n * sizeof *w->rhs);
    w->kt = rs_triplet_alloc(m->n_dof, (size_t)w->n_elem * 78 + 16);
    if (!w->t0 || !w->kl || !w->ut || !w->rot || !w->s_ut || !w->s_rot || !w->fixcur || !w->s_fix || !w->dfix || !w->rprev ||
        !w->fint || !w->fext || !w->res || !w->du || !w->xp || !w->rhs || !w->kt) {
        rs_diag_error(d, NULL, 0, NULL, "out of memory for the nonlinear solver (%d dofs)", m->n_dof);
        nl_free(w);
        return NULL;
    }
    for (int e = 0; e < w->n_elem; e++) {
        int a = w->elem[2 * e], b = w->elem[2 * e + 1];
        double ref[3];
        rs_model_beam_reference(m, a, b, ref);
        rs_beam_frame(m->node_xyz + 3 * a, m->node_xyz + 3 * b, ref, w->t0 + 9 * e);
        const double *xa = m->node_xyz + 3 * a, *xb = m->node_xyz + 3 * b;
        double dx[3] = {xb[0] - xa[0], xb[1] - xa[1], xb[2] - xa[2]};
        corot_local_stiffness(&w->sec, sqrt(dot3(dx, dx)), w->kl + 49 * e);
    }
    double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    for (size_t i = 0; i < nn; i++)
        for (int c = 0; c < 3; c++) {
            lo[c] = fmin(lo[c], m->node_xyz[3 * i + c]);
            hi[c] = fmax(hi[c], m->node_xyz[3 * i + c]);
        }
    w->lref = sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                   (hi[2] - lo[2]) * (hi[2] - lo[2]));
    /* coil contact is not modelled: pairs of nodes one turn apart (the wire
     * is a chain i, i+1 about the z axis) whose axial gap is checked */
    w->wire_d = s->wire_d;
    int chain = w->n_elem == m->n_node - 1;
    for (int e = 0; chain && e < w->n_elem; e++) chain = w->elem[2 * e] == e && w->elem[2 * e + 1] == e + 1;
    if (chain) {
        double *ang = malloc(nn * sizeof *ang);
        char *seated = calloc(nn, 1);
        w->pair = malloc(2 * nn * sizeof *w->pair);
        if (!ang || !seated || !w->pair) {
            free(ang);
            free(seated);
            rs_diag_error(d, NULL, 0, NULL, "out of memory for the nonlinear solver");
            nl_free(w);
            return NULL;
        }
        ang[0] = 0.0;
        for (size_t i = 1; i < nn; i++) {
            const double *x0 = m->node_xyz + 3 * (i - 1), *x1 = m->node_xyz + 3 * i;
            ang[i] = ang[i - 1] + atan2(x0[0] * x1[1] - x0[1] * x1[0], x0[0] * x1[0] + x0[1] * x1[1]);
        }
        for (int k = 0; k < m->n_fixed; k++) seated[m->fixed[k] / 6] = 1;
        size_t j = 0;
        for (size_t i = 0; i < nn; i++) {
            if (j < i) j = i;
            while (j < nn && fabs(ang[j] - ang[i]) < 2.0 * RS_PI - 1e-9) j++;
            if (j >= nn) break;
            /* a closed_ground end ring lies under the first active turn with
             * its ground-away part overlapping (docs/helix.md 1): accepted in a
             * beam model, so pairs with a seated node are not checked there */
            if (s->ends == RS_ENDS_CLOSED_GROUND && (seated[i] || seated[j])) continue;
            w->pair[2 * w->n_pair] = (int)i;
            w->pair[2 * w->n_pair + 1] = (int)j;
            w->n_pair++;
        }
        free(ang);
        free(seated);
    }
    /* the tangent at the reference state is the linear K (N12); its full
     * element blocks fix the pattern of every later tangent */
    nl_reset(w);
    int st = nl_assemble(w, 1);
    if (st == RS_OK) {
        w->solver = rs_solver_alloc(w->kt, m->G, m->fixed, m->n_fixed, d);
        st = w->solver ? rs_solver_analyze(w->solver) : RS_ERR_NOMEM;
    }
    if (st == RS_OK) { /* one factorisation now, so that every later one is a refactorisation and a
                        * worker's results do not depend on what it solved before (threads) */
        int fs = rs_solver_factorize(w->solver, 0.0);
        if (fs != RS_OK && fs != RS_CRITICAL) st = fs;
    }
    if (st != RS_OK) {
        nl_free(w);
        return NULL;
    }
    return w;
}

/* March a load parameter from p0 to p1 (stage 1: lambda at omega = 0; stage
 * 2: omega at lambda = 1), cutting the step on failure.  Returns RS_OK,
 * RS_CRITICAL (a step could not be completed because the tangent lost
 * positive definiteness, or the equilibrium reached is unstable),
 * RS_ERR_NUMERIC (no convergence), RS_ERR_NOMEM. */
static int nl_march(nl_work *w, int stage, double p0, double p1, double z_a, const double *f_dead, int check_end)
{
    double p = p0, h = stage == 1 ? (p1 - p0) / (w->opt.load_steps > 0 ? w->opt.load_steps : 1) : p1 - p0;
    int cuts = 0, last = RS_OK;
    if (p1 == p0) { /* nothing to step: just converge (and check) here */
        int iters;
        last = nl_newton(w, stage, stage == 1 ? 0.0 : p1, z_a, stage == 1 ? p1 : 1.0, f_dead, check_end, &iters);
        return last == NL_UNSTABLE ? RS_CRITICAL : last;
    }
    while (p < p1) {
        double next = p + h >= p1 - 1e-12 * fabs(p1) ? p1 : p + h;
        int is_end = next == p1, iters = 0;
        nl_save(w, 0);
        double omega = stage == 1 ? 0.0 : next, lambda = stage == 1 ? next : 1.0;
        int st = nl_newton(w, stage, omega, z_a, lambda, f_dead, is_end && check_end, &iters);
        if (st == RS_OK) {
            p = next;
            if (iters <= 4) h *= 2.0;
            continue;
        }
        if (st == RS_ERR_NOMEM) return st;
        if (st == NL_UNSTABLE && is_end) return RS_CRITICAL; /* equilibrium exists but is unstable */
        last = st;
        nl_save(w, 1);
        if (++cuts > w->opt.max_cuts) return last == RS_ERR_NUMERIC ? RS_ERR_NUMERIC : RS_CRITICAL;
        h *= 0.5;
    }
    return RS_OK;
}

/* Smallest axial gap between turns less the wire diameter, relative to d:
 * below -0.05 the coils would pass through each other (no contact model). */
static double nl_coil_gap(const nl_work *w)
{
    const rs_model *m = w->m;
    double worst = HUGE_VAL;
    for (int k = 0; k < w->n_pair; k++) {
        int i = w->pair[2 * k], j = w->pair[2 * k + 1];
        double dz = m->node_xyz[3 * j + 2] + w->ut[3 * j + 2] - m->node_xyz[3 * i + 2] - w->ut[3 * i + 2];
        worst = fmin(worst, fabs(dz) / w->wire_d - 1.0);
    }
    return worst;
}


/* The point result from the last converged residual evaluation. */
static void nl_point(const nl_work *w, double omega, double z_a, rs_model_point *pt, double *r)
{
    const rs_model *m = w->m;
    for (int k = 0; k < m->n_fixed; k++) r[k] = w->res[m->fixed[k]];
    rs_model_seat_loads(m, r, z_a, pt);
    pt->status = RS_OK;
    pt->omega = omega;
    pt->z_a = z_a;
    pt->failed_dof = -1;
    for (int c = 0; c < 3; c++) pt->centrifugal[c] = 0.0;
    for (int k = 0; k < m->n_dof; k++)
        if (k % 6 < 3) pt->centrifugal[k % 6] += w->fext[k];
}

static void nl_displacement(const nl_work *w, double *u)
{
    for (int i = 0; i < w->m->n_node; i++) {
        for (int c = 0; c < 3; c++) u[6 * i + c] = w->ut[3 * i + c];
        rot_log_dev(w->rot + 9 * i, u + 6 * i + 3);
    }
}

static int mark_point(nl_work *w, int st, double omega, double z_a, rs_model_point *pt)
{
    memset(pt, 0, sizeof *pt);
    pt->omega = omega;
    pt->z_a = z_a;
    pt->failed_dof = -1;
    if (st == RS_ERR_PHYSICS) {
        pt->status = RS_ERR_PHYSICS;
        rs_diag_warning(w->d, NULL, 0, NULL,
                        "nonlinear solution at %.6g rad/s, z_a = %.6g mm: the coils would pass through each other "
                        "(gap %.0f %% of d below contact; coil contact is not modelled): no result",
                        omega, z_a * 1e3, -100.0 * nl_coil_gap(w));
        return RS_OK;
    }
    if (st == RS_CRITICAL) {
        pt->status = RS_CRITICAL;
        pt->failed_dof = rs_solver_failed_dof(w->solver);
        return RS_OK;
    }
    pt->status = RS_ERR_NUMERIC;
    rs_diag_warning(w->d, NULL, 0, NULL,
                    "nonlinear solution: Newton did not converge at %.6g rad/s, z_a = %.6g mm (step cut %d times)",
                    omega, z_a * 1e3, w->opt.max_cuts);
    return RS_OK;
}

int rs_model_solve_nonlinear(const rs_model *m, const rs_spring *s, const rs_nl_options *opt, double omega,
                             double z_a, const double *f_dead, double *u, rs_model_point *pt, rs_diag *d)
{
    nl_work *w = nl_alloc(m, s, opt, d);
    if (!w) return RS_ERR_INPUT;
    double *r = malloc(((size_t)m->n_fixed + 1) * sizeof *r);
    int st = r ? RS_OK : RS_ERR_NOMEM;
    if (st == RS_OK) st = nl_march(w, 1, 0.0, 1.0, z_a, f_dead, omega == 0.0);
    if (st == RS_OK && omega != 0.0) st = nl_march(w, 2, 0.0, omega, z_a, f_dead, 1);
    if (st == RS_OK && nl_coil_gap(w) < NL_COIL_CLASH) st = RS_ERR_PHYSICS;
    if (st == RS_OK) {
        nl_point(w, omega, z_a, pt, r);
        if (u) nl_displacement(w, u);
    } else if (st == RS_CRITICAL || st == RS_ERR_NUMERIC || st == RS_ERR_PHYSICS) {
        st = mark_point(w, st, omega, z_a, pt);
        if (u)
            for (int k = 0; k < m->n_dof; k++) u[k] = NAN;
    }
    if (opt && opt->stats) opt->stats->iterations = w->iterations;
    free(r);
    nl_free(w);
    return st;
}

int rs_model_sweep_nonlinear(const rs_model *m, const rs_spring *s, int n_speed, const double *omega, int n_offset,
                             const double *z_a, rs_model_point *out, rs_diag *d)
{
    return rs_model_sweep_nonlinear_opt(m, s, NULL, n_speed, omega, n_offset, z_a, out, d);
}

/* ---- the fast sweep: tangent predictor, modified Newton (docs/nonlinear.md 3) ---- */

/* Apply the increment w->du (translations, spatial spins) to the state. */
static void nl_update(nl_work *w)
{
    for (int i = 0; i < w->m->n_node; i++) {
        for (int c = 0; c < 3; c++) w->ut[3 * i + c] += w->du[6 * i + c];
        double x[9], xe[9], *e = w->rot + 9 * i;
        rot_exp_dev(w->du + 6 * i + 3, x);
        mul3(x, e, xe);
        for (int c = 0; c < 9; c++) e[c] += x[c] + xe[c];
    }
}

/* The tangent K_T - omega^2 G at the current state, factorised. */
static int nl_factor_here(nl_work *w, double omega)
{
    int st = nl_assemble(w, 1);
    if (st != RS_OK) return st == RS_ERR_NOMEM ? st : RS_ERR_NUMERIC;
    st = rs_solver_set_stiffness(w->solver, w->kt);
    return st == RS_OK ? rs_solver_factorize(w->solver, omega) : st;
}

/* From the equilibrium at omega0, whose tangent is factorised in the solver,
 * to omega1 at z_a (stage 2, no prescribed increments): the tangent
 * predictor (K_T - omega0^2 G) du/ds = G (x0 + u), s = omega^2 (N10-N11
 * differentiated along the path), then Newton iterations on the same
 * factorisation while the residual falls at least 3x per iteration, a new
 * tangent otherwise.  Same convergence test as nl_newton (rtol, reaction
 * change; the round-off stall accepted only after a full Newton step); at
 * convergence the tangent is factorised there (the stability check, and the
 * factorisation for the next step).  RS_OK, NL_UNSTABLE, RS_CRITICAL (a
 * tangent on the way was not definite), RS_ERR_NUMERIC (no convergence in
 * max_iter), RS_ERR_NOMEM: on failure the caller restores the state. */
static int nl_step_fast(nl_work *w, double omega0, double omega1, double z_a)
{
    const rs_model *m = w->m;
    size_t n = (size_t)m->n_dof;
    for (int k = 0; k < m->n_fixed; k++) w->dfix[k] = 0.0;
    for (int i = 0; i < m->n_node; i++)
        for (int c = 0; c < 6; c++) {
            size_t k = 6 * (size_t)i + (size_t)c;
            w->xp[k] = m->pos[k] + z_a * m->shift[k] + (c < 3 ? w->ut[3 * i + c] : 0.0);
        }
    rs_triplet_mult(m->G, w->xp, w->rhs);
    double ds = omega1 * omega1 - omega0 * omega0;
    for (size_t k = 0; k < n; k++) w->rhs[k] *= ds;
    int st = rs_solver_solve(w->solver, 1, w->rhs, w->dfix, w->du, NULL);
    if (st != RS_OK) return st;
    nl_update(w);
    double prev = HUGE_VAL, prev2 = HUGE_VAL, dr_prev = HUGE_VAL, first = -1.0;
    int fresh = 0; /* the factorisation belongs to the current iterate's tangent */
    for (int it = 0;; it++) {
        /* the tangent comes with the residual where this iterate is
         * expected to converge (the stability check needs it there; its
         * internal forces are the residual's): residual and reaction change
         * extrapolated to half their tolerances by the larger of the
         * last iteration's ratio and the last point's last ratio (the
         * modified iteration's contraction); at the first corrector
         * iteration, when the last point converged there with a ratio that
         * does the same.  A wrong guess is not lost: that tangent then makes
         * a full Newton step */
        int with_tangent = 0;
        if (it == 1)
            with_tangent = w->last_it == 1 && prev * w->rho <= 0.5 * w->opt.rtol;
        else if (it >= 2) {
            double ratio = fmax(prev / prev2, w->rho);
            with_tangent = ratio < 1.0 && prev * ratio <= 0.5 * w->opt.rtol && dr_prev * ratio <= 0.5 * w->opt.reaction_rtol;
        }
        st = nl_assemble(w, with_tangent);
        if (st != RS_OK) return st == RS_ERR_NOMEM ? st : RS_ERR_NUMERIC;
        nl_residual(w, omega1, z_a, 1.0, NULL);
        double rf = w->res_force / w->fref, rm = w->res_moment / (w->fref * w->lref), dr = 0.0;
        for (int k = 0; k < m->n_fixed; k++) {
            double r = w->res[m->fixed[k]], scale = m->fixed[k] % 6 < 3 ? 1.0 : w->lref;
            dr = fmax(dr, fabs(r - w->rprev[k]) / scale);
            w->rprev[k] = r;
        }
        dr /= w->fref;
        if (w->opt.monitor) w->opt.monitor(w->opt.ctx, 2, omega1, it, rf, rm);
        if (!isfinite(rf) || !isfinite(rm)) return RS_ERR_NUMERIC;
        double worst = fmax(rf, rm);
        int small = worst <= w->opt.rtol || (fresh && it >= 2 && worst <= 1e3 * w->opt.rtol && worst > 0.3 * prev);
        double rho_here = it >= 1 ? worst / prev : w->rho;
        if (small && it > 0 && dr <= w->opt.reaction_rtol) {
            w->last_it = it;
            w->rho = rho_here;
            st = with_tangent ? rs_solver_set_stiffness(w->solver, w->kt) : RS_OK;
            st = st != RS_OK ? st : with_tangent ? rs_solver_factorize(w->solver, omega1) : nl_factor_here(w, omega1);
            return st == RS_CRITICAL ? NL_UNSTABLE : st;
        }
        if (it <= 1) first = fmax(first, worst);
        if (it >= w->opt.max_iter || (it >= 3 && worst > 1e3 * first)) return RS_ERR_NUMERIC;
        fresh = 0;
        if (with_tangent) { /* the tangent is here: a full Newton step */
            st = rs_solver_set_stiffness(w->solver, w->kt);
            if (st == RS_OK) st = rs_solver_factorize(w->solver, omega1);
            if (st != RS_OK) return st;
            fresh = 1;
        } else if (it > 0 && !(worst <= 0.3 * prev)) { /* slow: a new tangent (full Newton) */
            st = nl_factor_here(w, omega1);
            if (st != RS_OK) return st;
            nl_residual(w, omega1, z_a, 1.0, NULL); /* nl_assemble(w, 1) recomputed fint: same values */
            fresh = 1;
        }
        prev2 = prev;
        prev = worst;
        dr_prev = dr;
        for (size_t k = 0; k < n; k++) w->rhs[k] = -w->res[k];
        st = rs_solver_solve(w->solver, 1, w->rhs, w->dfix, w->du, NULL);
        if (st != RS_OK) return st;
        w->iterations++;
        nl_update(w);
    }
}

/* The speeds of one offset, each continued from the last (the state holds
 * the precompressed spring at rest on entry).  Marks the points of out
 * (stride n_offset); a failed point fails the faster ones of the offset. */
static int nl_sweep_offset(nl_work *w, int pre, int n_speed, const int *order, const double *omega, double z_a,
                           rs_model_point *out, int stride, double *r)
{
    int dead = pre, have = 0;
    double w_prev = 0.0;
    w->rho = 1.0; /* no guess for the first point: the same work whichever worker does the offset */
    w->last_it = 0;
    if (pre == RS_OK && w->opt.predictor) {
        int fs = nl_factor_here(w, 0.0); /* the tangent at rest, for the first predictor */
        if (fs == RS_ERR_NOMEM) return fs;
        have = fs == RS_OK;
    }
    for (int q = 0; q < n_speed; q++) {
        int i = order[q];
        rs_model_point *pt = &out[(size_t)i * (size_t)stride];
        int ps = dead;
        if (ps == RS_OK) {
            if (omega[i] == w_prev) {
                ps = nl_march(w, 2, w_prev, w_prev, z_a, NULL, 1);
            } else if (have) {
                nl_save(w, 0);
                ps = nl_step_fast(w, w_prev, omega[i], z_a);
                if (ps == NL_UNSTABLE) ps = RS_CRITICAL;
                if (ps != RS_OK && ps != RS_ERR_NOMEM && ps != RS_CRITICAL) { /* the careful path */
                    nl_save(w, 1);
                    ps = nl_march(w, 2, w_prev, omega[i], z_a, NULL, 1);
                    have = 0;
                }
            } else {
                ps = nl_march(w, 2, w_prev, omega[i], z_a, NULL, 1);
            }
            /* nl_march ends with the stability check: the tangent there is factorised */
            if (ps == RS_OK && w->opt.predictor) have = 1;
            if (ps == RS_OK && nl_coil_gap(w) < NL_COIL_CLASH) ps = RS_ERR_PHYSICS;
            if (ps == RS_ERR_NOMEM) return ps;
        }
        if (ps == RS_OK) {
            nl_point(w, omega[i], z_a, pt, r);
            w_prev = omega[i];
        } else {
            mark_point(w, ps, omega[i], z_a, pt);
            dead = ps;
        }
    }
    return RS_OK;
}

int rs_model_sweep_nonlinear_opt(const rs_model *m, const rs_spring *s, const rs_nl_options *opt, int n_speed,
                                 const double *omega, int n_offset, const double *z_a, rs_model_point *out,
                                 rs_diag *d)
{
    for (int i = 0; i < n_speed; i++)
        if (!(omega[i] >= 0.0) || !isfinite(omega[i])) {
            rs_diag_error(d, NULL, 0, NULL, "nonlinear sweep: speeds must be finite and >= 0 (got %g rad/s)",
                          omega[i]);
            return RS_ERR_INPUT;
        }
    rs_nl_options o;
    if (opt)
        o = *opt;
    else
        rs_nl_options_default(&o);
    int n_threads = o.threads > 0 ? o.threads : omp_get_max_threads();
    if (n_threads > n_offset) n_threads = n_offset;
    if (n_threads < 1) n_threads = 1;
    nl_work **ws = calloc((size_t)n_threads, sizeof *ws);
    rs_diag **od = calloc((size_t)n_offset + 1, sizeof *od); /* per offset: messages in offset order */
    rs_diag **td = calloc((size_t)n_threads, sizeof *td);     /* per worker: messages of its making */
    int *order = malloc(((size_t)n_speed + 1) * sizeof *order);
    size_t nn = (size_t)m->n_node, nf = (size_t)m->n_fixed + 1;
    double *pre_ut = malloc(nn * 3 * sizeof *pre_ut), *pre_rot = malloc(nn * 9 * sizeof *pre_rot);
    double *pre_fix = malloc(nf * sizeof *pre_fix), *r = malloc(nf * (size_t)n_threads * sizeof *r);
    int st = ws && od && td && order && pre_ut && pre_rot && pre_fix && r ? RS_OK : RS_ERR_NOMEM;
    for (int j = 0; st == RS_OK && j < n_offset; j++)
        if (!(od[j] = rs_diag_alloc())) st = RS_ERR_NOMEM;
    for (int t = 0; st == RS_OK && t < n_threads; t++)
        if (!(td[t] = rs_diag_alloc())) st = RS_ERR_NOMEM;
    if (st != RS_OK) rs_diag_error(d, NULL, 0, NULL, "out of memory for the nonlinear sweep");
    /* speeds in increasing order (insertion sort of the indices: sweeps are
     * short), each continued from the previous one */
    for (int i = 0; st == RS_OK && i < n_speed; i++) {
        int q = i;
        for (; q > 0 && omega[order[q - 1]] > omega[i]; q--) order[q] = order[q - 1];
        order[q] = i;
    }
    /* one worker (state, tangent, solver) per thread, each made by its own
     * thread; the first then does stage 1, once: the precompression (no load
     * depends on z_a at rest), while the others are still being made */
    int pre = st;
    if (st == RS_OK) {
#pragma omp parallel for num_threads(n_threads) schedule(static, 1)
        for (int t = 0; t < n_threads; t++) {
            ws[t] = nl_alloc(m, s, &o, td[t]);
            if (t == 0 && ws[0]) pre = nl_march(ws[0], 1, 0.0, 1.0, 0.0, NULL, 1);
        }
        for (int t = 0; t < n_threads; t++) {
            rs_diag_append(d, td[t]);
            if (!ws[t]) st = pre = RS_ERR_INPUT;
        }
    }
    if (pre == RS_ERR_NOMEM) st = pre;
    if (st == RS_OK && pre == RS_OK) {
        memcpy(pre_ut, ws[0]->ut, nn * 3 * sizeof *pre_ut);
        memcpy(pre_rot, ws[0]->rot, nn * 9 * sizeof *pre_rot);
        memcpy(pre_fix, ws[0]->fixcur, nf * sizeof *pre_fix);
    } else if (st == RS_OK)
        rs_diag_warning(d, NULL, 0, NULL, "nonlinear solution: the precompression itself %s",
                        pre == RS_CRITICAL ? "makes the spring unstable (buckling)" : "did not converge");
    /* the offsets are independent from the precompressed state: threads
     * over them, each offset's work the same whichever thread does it */
    int failed = RS_OK;
    if (st == RS_OK) {
#pragma omp parallel for num_threads(n_threads) schedule(dynamic, 1)
        for (int j = 0; j < n_offset; j++) {
            nl_work *w = ws[omp_get_thread_num()];
            w->d = od[j];
            rs_solver_set_diag(w->solver, od[j]);
            if (pre == RS_OK) {
                memcpy(w->ut, pre_ut, nn * 3 * sizeof *pre_ut);
                memcpy(w->rot, pre_rot, nn * 9 * sizeof *pre_rot);
                memcpy(w->fixcur, pre_fix, nf * sizeof *pre_fix);
            }
            int sj = nl_sweep_offset(w, pre, n_speed, order, omega, z_a[j], out + j, n_offset,
                                     r + nf * (size_t)omp_get_thread_num());
            if (sj != RS_OK) {
#pragma omp critical(rs_nl_sweep_failed)
                failed = sj;
            }
        }
        st = failed;
    }
    int iterations = 0;
    for (int t = 0; t < n_threads; t++)
        if (ws && ws[t]) iterations += ws[t]->iterations;
    if (opt && opt->stats) opt->stats->iterations = iterations;
    for (int j = 0; od && j < n_offset; j++) {
        rs_diag_append(d, od[j]);
        rs_diag_free(od[j]);
    }
    for (int t = 0; ws && t < n_threads; t++) nl_free(ws[t]);
    for (int t = 0; td && t < n_threads; t++) rs_diag_free(td[t]);
    free(ws);
    free(od);
    free(td);
    free(order);
    free(r);
    free(pre_ut);
    free(pre_rot);
    free(pre_fix);
    return st;
}

int rs_model_nonlinear_tangents(const rs_model *m, const rs_spring *s, const rs_nl_options *opt, int n_speed,
                                const double *omega, double z_a, rs_nl_tangent_fn fn, void *ctx, rs_diag *d)
{
    for (int i = 0; i < n_speed; i++)
        if (!(omega[i] >= 0.0) || !isfinite(omega[i]) || (i > 0 && omega[i] < omega[i - 1])) {
            rs_diag_error(d, NULL, 0, NULL, "nonlinear tangents: speeds must be finite, >= 0 and ascending");
            return RS_ERR_INPUT;
        }
    nl_work *w = nl_alloc(m, s, opt, d);
    if (!w) return RS_ERR_INPUT;
    int dead = nl_march(w, 1, 0.0, 1.0, z_a, NULL, 1), st = RS_OK;
    if (dead == RS_ERR_NOMEM) st = dead;
    double w_prev = 0.0;
    for (int i = 0; st == RS_OK && i < n_speed; i++) {
        rs_model_point pt;
        int ps = dead;
        if (ps == RS_OK) {
            ps = nl_march(w, 2, w_prev, omega[i], z_a, NULL, 1);
            if (ps == RS_OK && nl_coil_gap(w) < NL_COIL_CLASH) ps = RS_ERR_PHYSICS;
            if (ps == RS_ERR_NOMEM) {
                st = ps;
                break;
            }
        }
        if (ps == RS_OK) {
            double *r = malloc(((size_t)m->n_fixed + 1) * sizeof *r);
            if (!r) {
                st = RS_ERR_NOMEM;
                break;
            }
            nl_point(w, omega[i], z_a, &pt, r);
            free(r);
            w_prev = omega[i];
            st = fn(ctx, i, &pt, w->kt);
        } else {
            mark_point(w, ps, omega[i], z_a, &pt);
            dead = ps;
            st = fn(ctx, i, &pt, NULL);
        }
    }
    nl_free(w);
    return st;
}
