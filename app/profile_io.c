/* profile.json / profile.png for `template inspect`, and feature pins read back.
 * Depends on profile_io.h, io.h, draw.h and cJSON. */
#include "profile_io.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "draw.h"
#include "io.h"

static const char *view_name(mc_view_kind k)
{
    static const char *const n[] = {"side", "top", "front", "plan"};
    return (unsigned)k <= MC_VIEW_PLAN ? n[k] : "side";
}

static cJSON *vec(const double *v, int n) { return cJSON_CreateDoubleArray(v, n); }

mc_status mc_profile_write_json(const mc_template_profile *p, const mc_mesh *m, const char *mesh_name,
                                const char *path, char *msg, size_t cap)
{
    cJSON *root = cJSON_CreateObject();
    if (!root)
        return MC_ERR_NOMEM;
    cJSON *mc = cJSON_AddObjectToObject(root, "morphcam");
    cJSON_AddStringToObject(mc, "what", "template profile");
    cJSON_AddStringToObject(mc, "mesh", mesh_name ? mesh_name : "");
    cJSON_AddNumberToObject(mc, "unit_m", m->frame.unit_m);
    cJSON *fr = cJSON_AddObjectToObject(root, "frame");
    cJSON_AddItemToObject(fr, "centre", vec(p->frame.centre, 3));
    cJSON *axes = cJSON_AddArrayToObject(fr, "axes");
    for (int a = 0; a < 3; a++)
        cJSON_AddItemToArray(axes, vec(p->frame.axis[a], 3));
    cJSON_AddItemToObject(fr, "variance", vec(p->frame.variance, 3));
    cJSON_AddItemToObject(fr, "obb_min", vec(p->frame.obb_min, 3));
    cJSON_AddItemToObject(fr, "obb_max", vec(p->frame.obb_max, 3));
    cJSON *vw = cJSON_AddObjectToObject(root, "view");
    cJSON_AddStringToObject(vw, "kind", view_name(p->view.kind));
    cJSON_AddItemToObject(vw, "origin", vec(p->view.origin, 3));
    cJSON_AddItemToObject(vw, "u", vec(p->view.u, 3));
    cJSON_AddItemToObject(vw, "v", vec(p->view.v, 3));
    cJSON_AddItemToObject(vw, "w", vec(p->view.w, 3));
    cJSON *ct = cJSON_AddObjectToObject(root, "contour");
    cJSON_AddNumberToObject(ct, "pieces", (double)p->pieces);
    cJSON *pts = cJSON_AddArrayToObject(ct, "points");
    cJSON *nodes = cJSON_AddArrayToObject(ct, "node_ids");
    for (size_t i = 0; i < p->contour.count; i++) {
        cJSON_AddItemToArray(pts, vec(p->contour.uv + 2 * i, 2));
        int64_t n = p->contour.node[i];
        cJSON_AddItemToArray(nodes, cJSON_CreateNumber(n >= 0 ? (double)m->node_id[n] : -1));
    }
    cJSON *fe = cJSON_AddArrayToObject(root, "features");
    for (size_t i = 0; i < p->feature_count; i++) {
        const mc_feature *f = &p->features[i];
        cJSON *o = cJSON_CreateObject();
        cJSON_AddStringToObject(o, "name", f->name);
        cJSON_AddNumberToObject(o, "index", (double)f->index);
        cJSON_AddItemToObject(o, "uv", vec(f->uv, 2));
        cJSON_AddNumberToObject(o, "node_id", f->node >= 0 ? (double)m->node_id[f->node] : -1);
        cJSON_AddStringToObject(o, "source", f->from_set ? "node set" : "detected");
        if (!f->from_set)
            cJSON_AddNumberToObject(o, "turn_deg", f->strength);
        cJSON_AddItemToArray(fe, o);
    }
    const mc_lattice *L = &p->cb0.lattice;
    cJSON *cb = cJSON_AddObjectToObject(root, "cb0");
    cJSON_AddStringToObject(cb, "basis", L->basis == MC_BASIS_BSPLINE ? "bspline" : "bernstein");
    int dims[3] = {L->l, L->m, L->n};
    cJSON_AddItemToObject(cb, "counts", cJSON_CreateIntArray(dims, 3));
    cJSON_AddItemToObject(cb, "origin", vec(L->origin, 3));
    cJSON *la = cJSON_AddArrayToObject(cb, "axes");
    for (int a = 0; a < 3; a++)
        cJSON_AddItemToArray(la, vec(L->axis[a], 3));
    cJSON_AddItemToObject(cb, "size", vec(L->size, 3));
    cJSON *cp = cJSON_AddArrayToObject(cb, "control_points");
    for (size_t i = 0; i < (size_t)L->l * L->m * L->n; i++)
        cJSON_AddItemToArray(cp, vec(L->ctrl + 3 * i, 3));
    cJSON *poly = cJSON_AddArrayToObject(cb, "polygon");
    for (size_t i = 0; i < p->cb0.polygon.count; i++)
        cJSON_AddItemToArray(poly, vec(p->cb0.polygon.uv + 2 * i, 2));
    cJSON *seg = cJSON_AddArrayToObject(cb, "points_per_segment");
    for (size_t i = 0; i < p->cb0.segment_count; i++)
        cJSON_AddItemToArray(seg, cJSON_CreateNumber((double)p->cb0.poly_per_segment[i]));
    char *text = cJSON_Print(root);
    cJSON_Delete(root);
    if (!text)
        return MC_ERR_NOMEM;
    mc_status st = mc_io_write_atomic(path, text, strlen(text), msg, cap);
    cJSON_free(text);
    return st;
}

mc_status mc_profile_apply_features(mc_template_profile *p, const char *path, char *msg, size_t cap)
{
    unsigned char *data;
    size_t len;
    mc_status st = mc_io_read_file(path, 64u << 20, &data, &len, msg, cap);
    if (st)
        return st;
    const char *end = NULL;
    cJSON *root = cJSON_ParseWithLengthOpts((const char *)data, len, &end, 0);
    if (!root) {
        /* the line of the error, counted up to where cJSON stopped */
        const char *e = cJSON_GetErrorPtr();
        unsigned long line = 1;
        for (const char *q = (const char *)data; e && q < e && q < (const char *)data + len; q++)
            line += *q == '\n';
        snprintf(msg, cap, "%s:%lu: not valid JSON", path, line);
        free(data);
        return MC_ERR_FORMAT;
    }
    free(data);
    cJSON *fe = cJSON_GetObjectItemCaseSensitive(root, "features");
    if (!cJSON_IsArray(fe)) {
        snprintf(msg, cap, "%s: no \"features\" array", path);
        cJSON_Delete(root);
        return MC_ERR_FORMAT;
    }
    int k = 0;
    cJSON *it;
    cJSON_ArrayForEach(it, fe)
    {
        cJSON *nm = cJSON_GetObjectItemCaseSensitive(it, "name"), *uv = cJSON_GetObjectItemCaseSensitive(it, "uv");
        if (!cJSON_IsString(nm) || !cJSON_IsArray(uv) || cJSON_GetArraySize(uv) != 2 ||
            !cJSON_IsNumber(cJSON_GetArrayItem(uv, 0)) || !cJSON_IsNumber(cJSON_GetArrayItem(uv, 1)) ||
            strlen(nm->valuestring) >= MC_NAME_MAX) {
            snprintf(msg, cap, "%s: features[%d] needs \"name\" and \"uv\": [u, v]", path, k);
            cJSON_Delete(root);
            return MC_ERR_FORMAT;
        }
        double u = cJSON_GetArrayItem(uv, 0)->valuedouble, v = cJSON_GetArrayItem(uv, 1)->valuedouble;
        if (!isfinite(u) || !isfinite(v)) {
            snprintf(msg, cap, "%s: features[%d] has a non-finite position", path, k);
            cJSON_Delete(root);
            return MC_ERR_FORMAT;
        }
        size_t bi = 0;
        double bd = INFINITY;
        for (size_t i = 0; i < p->contour.count; i++) {
            double d = hypot(p->contour.uv[2 * i] - u, p->contour.uv[2 * i + 1] - v);
            if (d < bd) {
                bd = d;
                bi = i;
            }
        }
        mc_feature *f = NULL;
        for (size_t i = 0; i < p->feature_count; i++)
            if (!strcmp(p->features[i].name, nm->valuestring))
                f = &p->features[i];
        if (!f) {
            mc_feature *q = realloc(p->features, (p->feature_count + 1) * sizeof *q);
            if (!q) {
                cJSON_Delete(root);
                return MC_ERR_NOMEM;
            }
            p->features = q;
            f = &p->features[p->feature_count++];
            memset(f, 0, sizeof *f);
            snprintf(f->name, sizeof f->name, "%s", nm->valuestring);
        }
        f->index = bi;
        f->uv[0] = p->contour.uv[2 * bi];
        f->uv[1] = p->contour.uv[2 * bi + 1];
        f->node = p->contour.node[bi];
        f->from_set = 0;
        f->strength = 0;
        k++;
    }
    cJSON_Delete(root);
    /* keep contour order */
    for (size_t a = 1; a < p->feature_count; a++)
        for (size_t b = a; b > 0 && p->features[b - 1].index > p->features[b].index; b--) {
            mc_feature t = p->features[b];
            p->features[b] = p->features[b - 1];
            p->features[b - 1] = t;
        }
    return MC_OK;
}

mc_status mc_profile_write_png(const mc_template_profile *p, const mc_mesh *m, int width, const char *path,
                               char *msg, size_t cap)
{
    const mc_lattice *L = &p->cb0.lattice;
    /* the picture frames the lattice's front face (which contains everything) */
    double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
    size_t nctrl = (size_t)L->l * L->m * L->n;
    double *cuv = malloc(2 * nctrl * sizeof *cuv);
    double *nuv = malloc(2 * m->node_count * sizeof *nuv);
    if (!cuv || !nuv) {
        free(cuv);
        free(nuv);
        return MC_ERR_NOMEM;
    }
    for (size_t i = 0; i < nctrl; i++) {
        mc_view_project(&p->view, L->ctrl + 3 * i, cuv + 2 * i);
        for (int k = 0; k < 2; k++) {
            lo[k] = fmin(lo[k], cuv[2 * i + k]);
            hi[k] = fmax(hi[k], cuv[2 * i + k]);
        }
    }
    for (size_t i = 0; i < m->node_count; i++)
        mc_view_project(&p->view, m->xyz + 3 * i, nuv + 2 * i);
    double margin = 60, s = (width - 2 * margin) / (hi[0] - lo[0]);
    int height = (int)((hi[1] - lo[1]) * s + 2 * margin + 40);
    mc_canvas *c = mc_canvas_create(width, height, (mc_rgb){250, 250, 248});
    if (!c) {
        free(cuv);
        free(nuv);
        return MC_ERR_NOMEM;
    }
#define X(u) (margin + ((u)-lo[0]) * s)
#define Y(v) (height - 40 - margin - ((v)-lo[1]) * s)
    /* the projected mesh, as filled faces, then its edges */
    for (int pass = 0; pass < 2; pass++)
        for (size_t e = 0; e < m->elem_count; e++) {
            int t = m->elem_type[e];
            if (t != MC_ELEM_TRIA3 && t != MC_ELEM_QUAD4)
                continue;
            const int64_t *cn = m->conn + m->elem_start[e];
            int nc = t == MC_ELEM_TRIA3 ? 3 : 4;
            double q[4][2];
            for (int k = 0; k < nc; k++) {
                q[k][0] = X(nuv[2 * cn[k]]);
                q[k][1] = Y(nuv[2 * cn[k] + 1]);
            }
            if (pass == 0) {
                mc_canvas_triangle(c, q[0], q[1], q[2], (mc_rgb){222, 222, 226});
                if (nc == 4)
                    mc_canvas_triangle(c, q[0], q[2], q[3], (mc_rgb){222, 222, 226});
            } else if (m->elem_count < 60000) {
                for (int k = 0; k < nc; k++)
                    mc_canvas_line(c, q[k][0], q[k][1], q[(k + 1) % nc][0], q[(k + 1) % nc][1], (mc_rgb){196, 196, 204}, 1);
            }
        }
    /* lattice: its front layer's grid */
    for (int j = 0; j < L->m; j++)
        for (int i = 0; i < L->l; i++) {
            size_t a = (size_t)j * L->l + i;
            if (i + 1 < L->l)
                mc_canvas_line(c, X(cuv[2 * a]), Y(cuv[2 * a + 1]), X(cuv[2 * (a + 1)]), Y(cuv[2 * (a + 1) + 1]),
                               (mc_rgb){60, 150, 80}, 1);
            if (j + 1 < L->m) {
                size_t b = a + (size_t)L->l;
                mc_canvas_line(c, X(cuv[2 * a]), Y(cuv[2 * a + 1]), X(cuv[2 * b]), Y(cuv[2 * b + 1]),
                               (mc_rgb){60, 150, 80}, 1);
            }
            mc_canvas_circle(c, X(cuv[2 * a]), Y(cuv[2 * a + 1]), 4, (mc_rgb){40, 130, 60}, 1);
        }
    /* contour and control polygon */
    double *pl = malloc(2 * p->contour.count * sizeof *pl);
    if (pl) {
        for (size_t i = 0; i < p->contour.count; i++) {
            pl[2 * i] = X(p->contour.uv[2 * i]);
            pl[2 * i + 1] = Y(p->contour.uv[2 * i + 1]);
        }
        mc_canvas_polyline(c, pl, p->contour.count, 1, (mc_rgb){30, 80, 200}, 2);
        free(pl);
    }
    for (size_t i = 0; i < p->cb0.polygon.count; i++)
        mc_canvas_circle(c, X(p->cb0.polygon.uv[2 * i]), Y(p->cb0.polygon.uv[2 * i + 1]), 2.2, (mc_rgb){240, 140, 20}, 1);
    /* features, labelled, alternating above and below to keep labels apart */
    for (size_t i = 0; i < p->feature_count; i++) {
        const mc_feature *f = &p->features[i];
        double x = X(f->uv[0]), y = Y(f->uv[1]);
        mc_canvas_circle(c, x, y, 6, (mc_rgb){210, 30, 30}, 1);
        double cx = X(0.5 * (lo[0] + hi[0])), cy = Y(0.5 * (lo[1] + hi[1]));
        double dx = x - cx, dy = y - cy, dl = hypot(dx, dy);
        double lx = x + (dl > 0 ? 26 * dx / dl : 0) - 4 * strlen(f->name), ly = y + (dl > 0 ? 26 * dy / dl : -20) + 5;
        mc_canvas_line(c, x, y, lx + 4 * strlen(f->name), ly - 5, (mc_rgb){210, 30, 30}, 1);
        mc_canvas_text(c, lx, ly, f->name, 0.5, (mc_rgb){150, 20, 20});
    }
    char legend[200];
    snprintf(legend, sizeof legend, "%s view: contour %zu points (blue), %zu features (red), CB0 %dx%dx%d %s (green), "
             "control polygon %zu points (orange)",
             p->view.kind == MC_VIEW_PLAN ? "plan" : p->view.kind == MC_VIEW_TOP ? "top" : p->view.kind == MC_VIEW_FRONT ? "front" : "side",
             p->contour.count, p->feature_count, L->l, L->m, L->n, L->basis == MC_BASIS_BSPLINE ? "B-spline" : "Bernstein",
             p->cb0.polygon.count);
    mc_canvas_text(c, 20, height - 18, legend, 0.5, (mc_rgb){40, 40, 40});
#undef X
#undef Y
    mc_status st = mc_canvas_save_png(c, path, msg, cap);
    mc_canvas_destroy(c);
    free(cuv);
    free(nuv);
    return st;
}
