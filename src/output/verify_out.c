/* verify_out.c: the verify table and its CSV */
/* SPDX-License-Identifier: MIT */
#include <math.h>
#include <string.h>

#include "rs_output.h"

static void cell(FILE *f, double x, int ok, const char *fmt, int width)
{
    if (ok && isfinite(x))
        fprintf(f, fmt, width, x);
    else
        fprintf(f, "%*s", width, "-");
}

void rs_verify_print(FILE *f, const rs_case *c, const rs_verify_row *rows, int n, int elements)
{
    const rs_spring *s = &c->spring;
    if (n < 1) return;
    rs_model_kind kind = rows[0].model;
    fprintf(f, "\nSpring \"%s\", %s model", s->name, rs_model_kind_name(kind));
    if (kind != RS_MODEL_HELIX)
        fprintf(f, " (%d elements, %s mass)\n", elements,
                kind == RS_MODEL_CHAIN || c->fe.mass == RS_MASS_LUMPED ? "lumped" : "consistent");
    else
        fprintf(f, "\n");
    fprintf(f, "  k = %.6g N/mm, m_s = %.6g g, l = %.6g mm, L = %.6g mm, omega_c = %.6g rpm\n",
            s->rate * 1e-3, s->mass * 1e3, rs_spring_precompression(s) * 1e3, s->installed_length * 1e3,
            rs_spring_critical_speed(s) / RS_RPM);
    fprintf(f, "  %9s %8s %8s | %11s %11s | %11s %11s | %9s %9s  %s\n", "speed", "z_a", "z_h", "FE C_a",
            "FE C_h", "formula C_a", "formula C_h", "diff C_a", "diff C_h", "note");
    fprintf(f, "  %9s %8s %8s | %11s %11s | %11s %11s | %9s %9s\n", "rpm", "mm", "mm", "N", "N", "N", "N",
            "%", "%");
    for (int i = 0; i < n; i++) {
        const rs_verify_row *r = &rows[i];
        int fe = r->fe_status == RS_OK, cl = r->closed_status != RS_CRITICAL;
        fprintf(f, "  %9.1f %8.3f %8.3f | ", r->omega / RS_RPM, r->z_a * 1e3, r->z_h * 1e3);
        cell(f, r->fe_adjusting, fe, "%*.6f", 11);
        fputc(' ', f);
        cell(f, r->fe_striking, fe, "%*.6f", 11);
        fputs(" | ", f);
        cell(f, r->closed_adjusting, cl, "%*.6f", 11);
        fputc(' ', f);
        cell(f, r->closed_striking, cl, "%*.6f", 11);
        fputs(" | ", f);
        cell(f, 100 * rs_verify_rel_diff(r->fe_adjusting, r->closed_adjusting, fe, cl), 1, "%*.2e", 9);
        fputc(' ', f);
        cell(f, 100 * rs_verify_rel_diff(r->fe_striking, r->closed_striking, fe, cl), 1, "%*.2e", 9);
        fprintf(f, "  %s\n", r->note);
    }
}

static void csv_num(FILE *f, double x, int ok)
{
    char buf[40];
    fprintf(f, ",%s", ok ? rs_fmt_g17(buf, sizeof buf, x) : "");
}

int rs_verify_write_csv(const char *path, const rs_verify_row *rows, int n, rs_diag *d)
{
    rs_outfile o;
    int status = rs_outfile_open(&o, path, d);
    if (status != RS_OK) return status;
    fprintf(o.f, "model,speed_rpm,z_a_m,z_h_m,fe_adjusting_N,fe_striking_N,closed_adjusting_N,"
                 "closed_striking_N,rel_diff_adjusting,rel_diff_striking,centrifugal_N,note\n");
    for (int i = 0; i < n; i++) {
        const rs_verify_row *r = &rows[i];
        int fe = r->fe_status == RS_OK, cl = r->closed_status != RS_CRITICAL;
        char buf[40];
        fprintf(o.f, "%s", rs_model_kind_name(r->model));
        fprintf(o.f, ",%s", rs_fmt_g17(buf, sizeof buf, r->omega / RS_RPM));
        csv_num(o.f, r->z_a, 1);
        csv_num(o.f, r->z_h, 1);
        csv_num(o.f, r->fe_adjusting, fe);
        csv_num(o.f, r->fe_striking, fe);
        csv_num(o.f, r->closed_adjusting, cl);
        csv_num(o.f, r->closed_striking, cl);
        double da = rs_verify_rel_diff(r->fe_adjusting, r->closed_adjusting, fe, cl);
        double dh = rs_verify_rel_diff(r->fe_striking, r->closed_striking, fe, cl);
        csv_num(o.f, da, isfinite(da));
        csv_num(o.f, dh, isfinite(dh));
        csv_num(o.f, r->centrifugal, fe);
        /* the note is free text: quote it, doubling any quote */
        fputs(",\"", o.f);
        for (const char *p = r->note; *p; p++) {
            if (*p == '"') fputc('"', o.f);
            fputc(*p, o.f);
        }
        fputs("\"\n", o.f);
    }
    return rs_outfile_commit(&o, d);
}
