/* cmd_verify.c: rotspring verify: FE seat forces against the closed form */
/* SPDX-License-Identifier: MIT */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "rs_case.h"
#include "rs_geom.h"
#include "rs_output.h"
#include "rs_verify.h"

typedef struct {
    const char *case_path;
    const char *model;   /* NULL: the case's fe.model */
    int elements;        /* 0: the case's fe.elements */
    const char *csv;
    const char *plot;
} verify_args;

static int parse_args(int argc, char **argv, verify_args *a, rs_diag *d)
{
    memset(a, 0, sizeof *a);
    for (int i = 1; i < argc; i++) {
        const char *arg = argv[i];
        const char *val = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(arg, "--model") || !strcmp(arg, "--elements") || !strcmp(arg, "--csv") ||
            !strcmp(arg, "--plot")) {
            if (!val) return rs_cli_usage_error(d, "verify", "%s needs a value", arg);
            i++;
            if (!strcmp(arg, "--model")) a->model = val;
            if (!strcmp(arg, "--csv")) a->csv = val;
            if (!strcmp(arg, "--plot")) a->plot = val;
            if (!strcmp(arg, "--elements") &&
                rs_cli_parse_int(d, "verify", "--elements", val, 1, 10000000, &a->elements) != RS_OK)
                return RS_ERR_USAGE;
        } else if (arg[0] == '-' && arg[1]) {
            return rs_cli_usage_error(d, "verify", "unknown option \"%s\"", arg);
        } else if (!a->case_path) {
            a->case_path = arg;
        } else {
            return rs_cli_usage_error(d, "verify", "more than one case file (\"%s\")", arg);
        }
    }
    if (!a->case_path) return rs_cli_usage_error(d, "verify", "missing CASE file");
    if (a->model && strcmp(a->model, "chain") && strcmp(a->model, "bar") && strcmp(a->model, "helix") &&
        strcmp(a->model, "all"))
        return rs_cli_usage_error(d, "verify", "--model expects chain, bar, helix or all (got \"%s\")", a->model);
    if (a->plot && !rs_plot_terminal(a->plot))
        return rs_cli_usage_error(d, "verify", "--plot expects a .png, .svg or .pdf file (got \"%s\")",
                                  a->plot);
    return RS_OK;
}

/* Which models to run: the case's, or --model's. */
static int select_models(const verify_args *a, const rs_case *c, rs_model_kind *kinds)
{
    if (!a->model) {
        kinds[0] = c->fe.model;
        return 1;
    }
    if (!strcmp(a->model, "all")) {
        kinds[0] = RS_MODEL_CHAIN;
        kinds[1] = RS_MODEL_BAR;
        kinds[2] = RS_MODEL_HELIX;
        return 3;
    }
    kinds[0] = !strcmp(a->model, "chain") ? RS_MODEL_CHAIN : !strcmp(a->model, "bar") ? RS_MODEL_BAR : RS_MODEL_HELIX;
    return 1;
}

/* The case's spring as a model of the given kind; the helix from fe.mesh or
 * generated at fe.per_coil elements per coil. */
static rs_model *build_model(const rs_case *c, rs_model_kind kind, int elements, int *status, rs_diag *d)
{
    *status = RS_ERR_INPUT;
    if (kind != RS_MODEL_HELIX) return rs_model_build_1d(&c->spring, kind, elements, c->fe.mass, d);
    rs_mesh *mesh = NULL;
    if (c->fe.mesh[0]) {
        *status = rs_mesh_read(c->fe.mesh, &mesh, d);
        if (*status != RS_OK) return NULL;
        *status = RS_ERR_INPUT;
    } else {
        mesh = rs_mesh_helix(&c->spring, c->fe.per_coil, d);
        if (!mesh) return NULL;
    }
    rs_model *m = rs_model_build_helix(&c->spring, mesh, d);
    if (m)
        printf("\nHelix mesh %s: %d nodes, %d beam elements, %d dofs, wire %.6g mm, mass %.6g g\n",
               c->fe.mesh[0] ? c->fe.mesh : "(generated)", mesh->n_node, mesh->n_elem, m->n_dof,
               rs_mesh_wire_length(mesh) * 1e3, m->mass * 1e3);
    rs_mesh_free(mesh);
    return m;
}

int rs_cmd_verify(int argc, char **argv, rs_diag *d)
{
    verify_args a;
    int status = parse_args(argc, argv, &a, d);
    if (status != RS_OK) return status;
    rs_case c;
    status = rs_case_load(a.case_path, &c, d);
    if (status != RS_OK) return status;
    rs_model_kind kinds[3];
    int n_models = select_models(&a, &c, kinds);
    int elements = a.elements ? a.elements : c.fe.elements;
    int per_model = c.n_speeds * c.n_offsets;
    rs_verify_row *rows = calloc((size_t)per_model * (size_t)n_models, sizeof *rows);
    if (!rows) {
        rs_case_free(&c);
        rs_diag_error(d, NULL, 0, NULL, "out of memory for %d result rows", per_model * n_models);
        return RS_ERR_NOMEM;
    }
    rs_case_echo(stdout, &c);
    for (int k = 0; k < n_models && status == RS_OK; k++) {
        rs_model *m = build_model(&c, kinds[k], elements, &status, d);
        if (!m) break;
        status = RS_OK;
        rs_verify_row *mine = rows + (size_t)k * (size_t)per_model;
        status = rs_verify_run(&c.spring, m, c.n_speeds, c.speeds, c.n_offsets, c.offsets, mine,
                               rs_cli_progress, "verify", d);
        if (status == RS_OK) rs_verify_print(stdout, &c, mine, per_model, elements);
        if (status == RS_OK && kinds[k] == RS_MODEL_HELIX) {
            double rate;
            status = rs_verify_fe_rate(&c.spring, m, &rate, d);
            if (status == RS_OK) rs_verify_print_helix(stdout, &c, mine, per_model, rate);
        }
        rs_model_free(m);
    }
    int refused = 0;
    for (int i = 0; status == RS_OK && i < per_model * n_models; i++) refused += rows[i].note[0] != '\0';
    if (refused)
        rs_diag_warning(d, c.path, 0, "rotation.speeds",
                        "%d of %d rows refused or flagged: see the note column (critical speed %.6g rpm)",
                        refused, per_model * n_models, rs_spring_critical_speed(&c.spring) / RS_RPM);
    if (status == RS_OK && a.csv) {
        status = rs_verify_write_csv(a.csv, rows, per_model * n_models, d);
        if (status == RS_OK) printf("\nCSV written to %s\n", a.csv);
    }
    if (status == RS_OK && a.plot) {
        status = rs_verify_plot(a.plot, &c, rows + (size_t)(n_models - 1) * (size_t)per_model, per_model, d);
        if (status == RS_OK) printf("Figure written to %s (gnuplot script and data beside it)\n", a.plot);
    }
    free(rows);
    rs_case_free(&c);
    return status;
}
