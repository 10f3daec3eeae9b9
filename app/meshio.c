/* Mesh files by name. Depends on meshio.h, io.h, gltf.h. */
#include "meshio.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gltf.h"
#include "io.h"

typedef struct warn_ctx {
    const char *path;
} warn_ctx;

static void print_warning(void *user, unsigned long line, const char *message)
{
    const warn_ctx *w = user;
    if (line)
        fprintf(stderr, "%s:%lu: warning: %s\n", w->path, line, message);
    else
        fprintf(stderr, "%s: warning: %s\n", w->path, message);
}

void mc_loaded_free(mc_loaded *l)
{
    if (!l)
        return;
    mc_mesh_free(&l->mesh);
    mc_deck_free(&l->deck);
    free(l->data);
    memset(l, 0, sizeof *l);
}

double mc_mesh_unit_or_default(const mc_mesh *m, mc_format f)
{
    if (m->frame.unit_m > 0)
        return m->frame.unit_m;
    return (f == MC_FORMAT_OBJ || f == MC_FORMAT_GLB || f == MC_FORMAT_GLTF) ? 1.0 : 0.001;
}

mc_status mc_load_mesh(const char *path, mc_loaded *out, char *msg, size_t cap)
{
    memset(out, 0, sizeof *out);
    mc_format f = mc_format_from_path(path);
    if (f == MC_FORMAT_UNKNOWN) {
        snprintf(msg, cap, "%s: unknown mesh format (use .k .key .bdf .nas .dat .inp .obj .stl .glb .gltf)", path);
        return MC_ERR_UNSUPPORTED;
    }
    mc_status st = mc_io_read_file(path, MC_IO_MAX_INPUT, &out->data, &out->len, msg, cap);
    if (st)
        return st;
    out->format = f;
    warn_ctx wc = {path};
    mc_diag d;
    memset(&d, 0, sizeof d);
    d.warn = print_warning;
    d.user = &wc;
    if (out->len == 0) {
        snprintf(msg, cap, "%s: the file is empty", path);
        mc_loaded_free(out);
        return MC_ERR_FORMAT;
    }
    switch (f) {
    case MC_FORMAT_NASTRAN:
    case MC_FORMAT_LSDYNA:
    case MC_FORMAT_ABAQUS:
        st = mc_deck_read(f, (const char *)out->data, out->len, &out->mesh, &out->deck, &d);
        out->has_deck = st == MC_OK;
        break;
    case MC_FORMAT_OBJ: st = mc_obj_read((const char *)out->data, out->len, &out->mesh, &d); break;
    case MC_FORMAT_STL: st = mc_stl_read(out->data, out->len, &out->mesh, &d); break;
    case MC_FORMAT_GLB:
    case MC_FORMAT_GLTF: {
        char dir[4096];
        snprintf(dir, sizeof dir, "%s", path);
        char *slash = strrchr(dir, '/');
        if (slash)
            slash[1] = 0;
        else
            snprintf(dir, sizeof dir, "./");
        char gm[256] = "";
        st = mc_gltf_read(out->data, out->len, dir, &out->mesh, gm, sizeof gm);
        if (st)
            snprintf(d.message, sizeof d.message, "%s", gm);
        break;
    }
    default: st = MC_ERR_UNSUPPORTED; break;
    }
    out->warnings = d.warning_count;
    if (st) {
        if (d.line)
            snprintf(msg, cap, "%s:%lu: %s", path, d.line, d.message[0] ? d.message : mc_status_str(st));
        else if (d.byte_offset)
            snprintf(msg, cap, "%s: byte %lu: %s", path, d.byte_offset, d.message[0] ? d.message : mc_status_str(st));
        else
            snprintf(msg, cap, "%s: %s", path, d.message[0] ? d.message : mc_status_str(st));
        mc_loaded_free(out);
        return st == MC_ERR_NOMEM ? st : MC_ERR_FORMAT;
    }
    return MC_OK;
}

mc_status mc_save_mesh(const char *path, const mc_mesh *mesh, const mc_loaded *source, const char *extras_json,
                       char *msg, size_t cap)
{
    mc_format f = mc_format_from_path(path);
    mc_buf b = {0};
    mc_status st;
    char gm[256] = "";
    switch (f) {
    case MC_FORMAT_NASTRAN:
    case MC_FORMAT_LSDYNA:
    case MC_FORMAT_ABAQUS:
        if (source && source->has_deck && source->format == f && source->deck.node_count == mesh->node_count)
            st = mc_deck_patch(&source->deck, mesh, &b);
        else
            st = mc_deck_write(f, mesh, &b);
        break;
    case MC_FORMAT_OBJ: st = mc_obj_write(mesh, &b); break;
    case MC_FORMAT_STL: st = mc_stl_write(mesh, 1, &b); break;
    case MC_FORMAT_GLB:
    case MC_FORMAT_GLTF: {
        mc_gltf_write_options o;
        memset(&o, 0, sizeof o);
        o.binary = f == MC_FORMAT_GLB;
        o.unit_m = mc_mesh_unit_or_default(mesh, source ? source->format : MC_FORMAT_LSDYNA);
        o.up_axis = mesh->frame.up_axis >= 0 ? mesh->frame.up_axis : 2;
        o.extras_json = extras_json;
        st = mc_gltf_write(mesh, &o, &b, gm, sizeof gm);
        break;
    }
    default:
        snprintf(msg, cap, "%s: unknown output format (use .k .bdf .inp .obj .stl .glb .gltf)", path);
        return MC_ERR_UNSUPPORTED;
    }
    if (st) {
        snprintf(msg, cap, "%s: cannot write: %s%s%s", path, mc_status_str(st), gm[0] ? ": " : "", gm);
        mc_buf_free(&b);
        return st;
    }
    st = mc_io_write_atomic(path, b.data, b.len, msg, cap);
    mc_buf_free(&b);
    return st;
}
