/* case.c: read and validate a verify case (one spring, speeds, offsets, FE settings) */
/* SPDX-License-Identifier: MIT */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "case_impl.h"
#include "rs_case.h"

static const char *const top_keys[] = {"spring", "rotation", "fe", NULL};
static const char *const rotation_keys[] = {"speeds", "adjusting_end_positions", NULL};
static const char *const range_keys[] = {"from", "to", "steps", NULL};
static const char *const fe_keys[] = {"model", "elements", "mass", "per_coil", "mesh", "nonlinear", NULL};

#define MAX_LIST 100000

/* A list/array of quantities, or (when allow_range) a group {from; to; steps}. */
static int read_values(rs_reader *r, const config_setting_t *parent, const char *parent_path,
                       const char *name, rs_dim dim, int allow_range, int required, double def,
                       double **out, int *n_out)
{
    char path[256], ep[300];
    rs_cfg_path(path, sizeof path, parent_path, name);
    const config_setting_t *s = parent ? config_setting_get_member(parent, name) : NULL;
    *out = NULL;
    *n_out = 0;
    if (!s) {
        if (required) {
            rs_diag_error(r->diag, r->path, rs_cfg_line(parent), path, "missing required setting");
            return RS_ERR_INPUT;
        }
        *out = malloc(sizeof **out);
        if (!*out) return RS_ERR_NOMEM;
        (*out)[0] = def;
        *n_out = 1;
        return RS_OK;
    }
    int type = config_setting_type(s);
    if (allow_range && type == CONFIG_TYPE_GROUP) {
        rs_cfg_check_keys(r, s, path, range_keys);
        double from, to;
        int steps, ok = 1;
        ok &= rs_cfg_quantity(r, s, path, "from", dim, 1, 0, &from, NULL) == RS_OK;
        ok &= rs_cfg_quantity(r, s, path, "to", dim, 1, 0, &to, NULL) == RS_OK;
        ok &= rs_cfg_int(r, s, path, "steps", 1, 0, &steps) == RS_OK;
        if (!ok) return RS_ERR_INPUT;
        if (steps < 1 || steps > MAX_LIST) {
            rs_cfg_path(ep, sizeof ep, path, "steps");
            rs_diag_error(r->diag, r->path, rs_cfg_line(config_setting_get_member(s, "steps")), ep,
                          "must be between 1 and %d (got %d)", MAX_LIST, steps);
            return RS_ERR_INPUT;
        }
        if (steps == 1 && to != from) {
            rs_cfg_path(ep, sizeof ep, path, "steps");
            rs_diag_error(r->diag, r->path, rs_cfg_line(config_setting_get_member(s, "steps")), ep,
                          "one step cannot span from %g to %g (use steps >= 2)", from, to);
            return RS_ERR_INPUT;
        }
        *out = malloc((size_t)steps * sizeof **out);
        if (!*out) return RS_ERR_NOMEM;
        for (int i = 0; i < steps; i++) (*out)[i] = steps == 1 ? from : from + (to - from) * i / (steps - 1);
        *n_out = steps;
        return RS_OK;
    }
    if (type != CONFIG_TYPE_ARRAY && type != CONFIG_TYPE_LIST) {
        rs_diag_error(r->diag, r->path, rs_cfg_line(s), path, "expected a list [\"...\", ...]%s",
                      allow_range ? " or a group { from = ...; to = ...; steps = N; }" : "");
        return RS_ERR_INPUT;
    }
    int n = config_setting_length(s);
    if (n < 1 || n > MAX_LIST) {
        rs_diag_error(r->diag, r->path, rs_cfg_line(s), path, "expected 1 to %d values (got %d)", MAX_LIST, n);
        return RS_ERR_INPUT;
    }
    *out = malloc((size_t)n * sizeof **out);
    if (!*out) return RS_ERR_NOMEM;
    int bad = 0;
    for (int i = 0; i < n; i++) {
        snprintf(ep, sizeof ep, "%s.[%d]", path, i);
        bad |= rs_cfg_quantity_elem(r, config_setting_get_elem(s, (unsigned)i), ep, dim, &(*out)[i]) != RS_OK;
    }
    *n_out = n;
    if (bad) {
        free(*out);
        *out = NULL;
        *n_out = 0;
        return RS_ERR_INPUT;
    }
    return RS_OK;
}

/* Resolve a mesh path: as given (relative to the working folder) if it
 * exists, else relative to the case file's folder. */
static void resolve_mesh(const char *case_path, const char *mesh, char *out, size_t len)
{
    if (mesh[0] == '/' || access(mesh, F_OK) == 0) {
        snprintf(out, len, "%s", mesh);
        return;
    }
    const char *slash = strrchr(case_path, '/');
    if (!slash) {
        snprintf(out, len, "%s", mesh);
        return;
    }
    snprintf(out, len, "%.*s/%s", (int)(slash - case_path), case_path, mesh);
}

static int read_fe(rs_reader *r, const config_setting_t *root, rs_fe_settings *fe)
{
    fe->model = RS_MODEL_BAR;
    fe->elements = 64;
    fe->mass = RS_MASS_CONSISTENT;
    fe->per_coil = 24;
    fe->mesh[0] = '\0';
    fe->nonlinear = 0;
    const config_setting_t *g = rs_cfg_group(r, root, "", "fe", 0);
    if (!g) return config_setting_get_member(root, "fe") ? RS_ERR_INPUT : RS_OK;
    rs_cfg_check_keys(r, g, "fe", fe_keys);
    const char *model, *mass, *mesh;
    int ok = 1;
    ok &= rs_cfg_string(r, g, "fe", "model", 0, "bar", &model) == RS_OK;
    ok &= rs_cfg_int(r, g, "fe", "elements", 0, 64, &fe->elements) == RS_OK;
    ok &= rs_cfg_string(r, g, "fe", "mass", 0, "consistent", &mass) == RS_OK;
    ok &= rs_cfg_int(r, g, "fe", "per_coil", 0, 24, &fe->per_coil) == RS_OK;
    ok &= rs_cfg_string(r, g, "fe", "mesh", 0, "", &mesh) == RS_OK;
    ok &= rs_cfg_bool(r, g, "fe", "nonlinear", 0, &fe->nonlinear) == RS_OK;
    if (!ok) return RS_ERR_INPUT;
    if (strcmp(model, "chain") == 0)
        fe->model = RS_MODEL_CHAIN;
    else if (strcmp(model, "bar") == 0)
        fe->model = RS_MODEL_BAR;
    else if (strcmp(model, "helix") == 0)
        fe->model = RS_MODEL_HELIX;
    else {
        rs_diag_error(r->diag, r->path, rs_cfg_line(config_setting_get_member(g, "model")), "fe.model",
                      "unknown model \"%s\" (expected \"chain\", \"bar\" or \"helix\")", model);
        ok = 0;
    }
    if (strcmp(mass, "consistent") == 0)
        fe->mass = RS_MASS_CONSISTENT;
    else if (strcmp(mass, "lumped") == 0)
        fe->mass = RS_MASS_LUMPED;
    else {
        rs_diag_error(r->diag, r->path, rs_cfg_line(config_setting_get_member(g, "mass")), "fe.mass",
                      "unknown mass matrix \"%s\" (expected \"consistent\" or \"lumped\")", mass);
        ok = 0;
    }
    if (fe->elements < 1 || fe->elements > 10000000) {
        rs_diag_error(r->diag, r->path, rs_cfg_line(config_setting_get_member(g, "elements")),
                      "fe.elements", "must be between 1 and 10000000 (got %d)", fe->elements);
        ok = 0;
    }
    if (fe->per_coil < 6 || fe->per_coil > 100000) {
        rs_diag_error(r->diag, r->path, rs_cfg_line(config_setting_get_member(g, "per_coil")),
                      "fe.per_coil", "must be between 6 and 100000 (got %d)", fe->per_coil);
        ok = 0;
    }
    if (mesh[0]) {
        resolve_mesh(r->path, mesh, fe->mesh, sizeof fe->mesh);
        if (access(fe->mesh, R_OK) != 0) {
            rs_diag_error(r->diag, r->path, rs_cfg_line(config_setting_get_member(g, "mesh")), "fe.mesh",
                          "cannot read mesh file \"%s\"", mesh);
            ok = 0;
        }
    }
    return ok ? RS_OK : RS_ERR_INPUT;
}

void rs_case_free(rs_case *c)
{
    free(c->speeds);
    free(c->offsets);
    c->speeds = c->offsets = NULL;
    c->n_speeds = c->n_offsets = 0;
}

int rs_case_load(const char *path, rs_case *c, rs_diag *d)
{
    memset(c, 0, sizeof *c);
    snprintf(c->path, sizeof c->path, "%s", path);
    rs_reader r = {path, d};
    config_t cfg;
    if (rs_cfg_open(&r, &cfg) != RS_OK) return RS_ERR_INPUT;
    int before = d->n_errors;
    const config_setting_t *root = config_root_setting(&cfg);
    rs_cfg_check_keys(&r, root, "", top_keys);

    const config_setting_t *spring = rs_cfg_group(&r, root, "", "spring", 1);
    if (spring) rs_cfg_spring(&r, spring, "spring", &c->spring);

    const config_setting_t *rot = rs_cfg_group(&r, root, "", "rotation", 1);
    if (rot) {
        rs_cfg_check_keys(&r, rot, "rotation", rotation_keys);
        if (read_values(&r, rot, "rotation", "speeds", RS_DIM_ANGULAR_SPEED, 1, 1, 0, &c->speeds,
                        &c->n_speeds) == RS_OK) {
            for (int i = 0; i < c->n_speeds; i++)
                if (c->speeds[i] < 0) {
                    rs_diag_error(d, path, rs_cfg_line(config_setting_get_member(rot, "speeds")),
                                  "rotation.speeds", "speeds must be zero or positive (got %g rad/s)",
                                  c->speeds[i]);
                    break;
                }
        }
        read_values(&r, rot, "rotation", "adjusting_end_positions", RS_DIM_LENGTH, 0, 0, 0.0, &c->offsets,
                    &c->n_offsets);
    }
    read_fe(&r, root, &c->fe);
    config_destroy(&cfg);
    if (d->n_errors > before) {
        rs_case_free(c);
        return RS_ERR_INPUT;
    }
    return RS_OK;
}
