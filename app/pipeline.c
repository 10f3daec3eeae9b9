/* The capture -> contour -> fit -> export loop and its files (model.glb, the morphed
 * deck, contour.csv, overlay.png, cb1.json, report.json). Depends on pipeline.h, io.h,
 * draw.h, cJSON and core. */
#include "pipeline.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "draw.h"
#include "io.h"
#include "mc/templates.h"

double mc_now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

static const char *base_name(const char *path)
{
    const char *s = strrchr(path, '/');
    return s ? s + 1 : path;
}

void mc_pipeline_close(mc_pipeline *p)
{
    if (!p)
        return;
    mc_fit_free(&p->fit);
    mc_template_profile_free(&p->prof);
    mc_loaded_free(&p->tmpl);
    if (p->have_alt) {
        mc_fit_free(&p->alt_fit);
        mc_template_profile_free(&p->alt_prof);
        mc_loaded_free(&p->alt_tmpl);
    }
    mc_contour_workspace_free(&p->ws);
    if (p->have_contour)
        mc_contour_result_free(&p->contour);
    memset(p, 0, sizeof *p);
}

mc_status mc_pipeline_open(mc_pipeline *p, const char *spec, const mc_pipeline_options *opt, char *msg, size_t cap)
{
    memset(p, 0, sizeof *p);
    if (opt)
        p->opt = *opt;
    double t0 = mc_now_ms();
    mc_status st;
    if (!strcmp(spec, "sedan") || !strcmp(spec, "leaf")) {
        p->builtin = 1;
        snprintf(p->template_name, sizeof p->template_name, "%s", spec);
        p->tmpl.format = MC_FORMAT_LSDYNA;
        if (spec[0] == 's') {
            mc_sedan_params sp;
            memset(&sp, 0, sizeof sp);
            sp.target_nodes = p->opt.nodes;
            sp.open_arches = p->opt.open_arches;
            st = mc_template_sedan(&sp, &p->tmpl.mesh);
        } else {
            mc_leaf_params lp;
            memset(&lp, 0, sizeof lp);
            lp.target_nodes = p->opt.nodes;
            st = mc_template_leaf(&lp, &p->tmpl.mesh);
        }
        if (st)
            snprintf(msg, cap, "cannot build the %s template: %s", spec, mc_status_str(st));
    } else {
        snprintf(p->template_name, sizeof p->template_name, "%s", base_name(spec));
        st = mc_load_mesh(spec, &p->tmpl, msg, cap);
        if (!st && p->tmpl.mesh.frame.unit_m <= 0)
            p->tmpl.mesh.frame.unit_m = mc_mesh_unit_or_default(&p->tmpl.mesh, p->tmpl.format);
    }
    if (st) {
        mc_pipeline_close(p);
        return st;
    }
    double t1 = mc_now_ms();
    mc_analyze_options ao;
    mc_fit_analyze_defaults(&ao);
    st = mc_template_analyze(&p->tmpl.mesh, &ao, &p->prof);
    if (st) {
        snprintf(msg, cap,
                 "%s: the template cannot be analysed: %s (no area seen from the side, or non-finite "
                 "coordinates)",
                 spec, mc_status_str(st));
        mc_pipeline_close(p);
        return st;
    }
    if (p->prof.feature_count < 2) {
        snprintf(msg, cap,
                 "%s: the template has %zu feature point%s; the fit needs at least 2 (node sets named as "
                 "codes, or corners to detect)",
                 spec, p->prof.feature_count, p->prof.feature_count == 1 ? "" : "s");
        mc_pipeline_close(p);
        return MC_ERR_UNSUPPORTED;
    }
    for (size_t k = 0; k < p->opt.fit.pin_count; k++) {
        size_t f = 0;
        while (f < p->prof.feature_count && strcmp(p->prof.features[f].name, p->opt.fit.pins[k].name))
            f++;
        if (f == p->prof.feature_count) {
            int n = snprintf(msg, cap, "pin '%s' names no feature of %s; its features are:", p->opt.fit.pins[k].name,
                             p->template_name);
            for (size_t q = 0; q < p->prof.feature_count && n > 0 && (size_t)n < cap; q++)
                n += snprintf(msg + n, cap - (size_t)n, " %s", p->prof.features[q].name);
            mc_pipeline_close(p);
            return MC_ERR_INVALID_ARG;
        }
    }
    st = mc_fit_init(&p->fit, &p->tmpl.mesh, &p->prof, &p->opt.fit);
    if (st) {
        snprintf(msg, cap, "%s: %s", spec,
                 st == MC_ERR_INVALID_ARG
                     ? "a --fixed node set, or a --rigid node set or part, does not exist in the template"
                     : mc_status_str(st));
        mc_pipeline_close(p);
        return st;
    }
    double t2 = mc_now_ms();
    p->ms_template = t1 - t0;
    p->ms_analyze = t2 - t1;
    return MC_OK;
}

/* dst: src without the elements of its wheel_* parts, the nodes only they used and
 * those parts; node sets keep their other members */
static mc_status without_wheels(const mc_mesh *src, mc_mesh *dst)
{
    memset(dst, 0, sizeof *dst);
    dst->frame = src->frame;
    unsigned char *wheel_elem = calloc(src->elem_count ? src->elem_count : 1, 1);
    long *newi = malloc((src->node_count ? src->node_count : 1) * sizeof *newi);
    size_t *tmp = malloc((src->node_count ? src->node_count : 1) * sizeof *tmp);
    mc_status st = wheel_elem && newi && tmp ? MC_OK : MC_ERR_NOMEM;
    for (size_t i = 0; i < src->node_count && !st; i++)
        newi[i] = -1;
    for (size_t e = 0; e < src->elem_count && !st; e++) {
        long k = mc_mesh_find_part(src, src->elem_part[e]);
        wheel_elem[e] = k >= 0 && !strncmp(src->parts[k].name, "wheel_", 6);
        if (!wheel_elem[e])
            for (size_t c = src->elem_start[e]; c < src->elem_start[e + 1]; c++)
                newi[src->conn[c]] = 0;
    }
    for (size_t i = 0; i < src->node_count && !st; i++)
        if (newi[i] == 0 || src->elem_count == 0) {
            size_t at;
            st = mc_mesh_add_node(dst, src->node_id[i], src->xyz[3 * i], src->xyz[3 * i + 1], src->xyz[3 * i + 2], &at);
            newi[i] = (long)at;
        }
    for (size_t k = 0; k < src->part_count && !st; k++)
        if (strncmp(src->parts[k].name, "wheel_", 6))
            st = mc_mesh_add_part(dst, src->parts[k].id, src->parts[k].name);
    for (size_t e = 0; e < src->elem_count && !st; e++) {
        if (wheel_elem[e])
            continue;
        int64_t c[27];
        size_t nc = src->elem_start[e + 1] - src->elem_start[e];
        for (size_t q = 0; q < nc && q < 27; q++)
            c[q] = newi[src->conn[src->elem_start[e] + q]];
        st = mc_mesh_add_elem(dst, src->elem_id[e], (mc_elem_type)src->elem_type[e], src->elem_part[e], c);
    }
    for (size_t k = 0; k < src->set_count && !st; k++) {
        size_t n = 0;
        for (size_t q = 0; q < src->sets[k].count; q++)
            if (newi[src->sets[k].nodes[q]] >= 0)
                tmp[n++] = (size_t)newi[src->sets[k].nodes[q]];
        if (n)
            st = mc_mesh_add_set(dst, src->sets[k].id, src->sets[k].name, tmp, n);
    }
    free(wheel_elem);
    free(newi);
    free(tmp);
    if (st)
        mc_mesh_free(dst);
    return st;
}

/* builds the template without wheels, analysed and ready to fit */
static mc_status build_alt(mc_pipeline *p, char *msg, size_t cap)
{
    memset(&p->alt_tmpl, 0, sizeof p->alt_tmpl);
    mc_status st;
    if (p->builtin && !strcmp(p->template_name, "sedan")) {
        mc_sedan_params sp;
        memset(&sp, 0, sizeof sp);
        sp.target_nodes = p->opt.nodes;
        sp.open_arches = 1;
        st = mc_template_sedan(&sp, &p->alt_tmpl.mesh);
    } else {
        st = without_wheels(&p->tmpl.mesh, &p->alt_tmpl.mesh);
    }
    p->alt_tmpl.format = p->tmpl.format;
    mc_analyze_options ao;
    mc_fit_analyze_defaults(&ao);
    if (!st)
        st = mc_template_analyze(&p->alt_tmpl.mesh, &ao, &p->alt_prof);
    if (!st)
        st = mc_fit_init(&p->alt_fit, &p->alt_tmpl.mesh, &p->alt_prof, &p->opt.fit);
    if (st) {
        snprintf(msg, cap, "%s: the template without its wheels cannot be prepared: %s", p->template_name,
                 mc_status_str(st));
        mc_loaded_free(&p->alt_tmpl);
        return st;
    }
    p->have_alt = 1;
    return MC_OK;
}

/* the template without wheels takes the place of the one with (pointers re-aimed) */
static void swap_alt(mc_pipeline *p)
{
    mc_loaded tl = p->tmpl;
    p->tmpl = p->alt_tmpl;
    p->alt_tmpl = tl;
    mc_template_profile tp = p->prof;
    p->prof = p->alt_prof;
    p->alt_prof = tp;
    mc_fit tf = p->fit;
    p->fit = p->alt_fit;
    p->alt_fit = tf;
    p->fit.tmpl = &p->tmpl.mesh;
    p->fit.prof = &p->prof;
    p->alt_fit.tmpl = &p->alt_tmpl.mesh;
    p->alt_fit.prof = &p->alt_prof;
}

mc_status mc_pipeline_frame(mc_pipeline *p, const mc_image *im, const char *name, char *msg, size_t cap)
{
    double t0 = mc_now_ms();
    p->fit_missed = 0;
    int nc = im->channels - im->has_alpha;
    mc_plane ch[4], al;
    for (int c = 0; c < nc && c < 4; c++)
        ch[c] = mc_image_plane(im, c);
    if (im->has_alpha)
        al = mc_image_plane(im, im->channels - 1);
    if (p->have_contour) {
        mc_contour_result_free(&p->contour);
        p->have_contour = 0;
    }
    mc_status st = mc_segment_contour(ch, nc, im->has_alpha ? &al : NULL, NULL, &p->opt.contour, p->opt.segment, &p->ws,
                                      &p->contour, &p->segment);
    double t1 = mc_now_ms();
    p->ms_contour = t1 - t0;
    if (st) {
        if (st == MC_ERR_NUMERIC)
            snprintf(msg, cap, "%s: no object found (the frame is blank or nothing in it differs from the backdrop)",
                     name);
        else
            snprintf(msg, cap, "%s: contour: %s", name, mc_status_str(st));
        return st;
    }
    p->have_contour = 1;
    mc_fit_params fp = p->opt.fit;
    if (fp.align.anchor_bottom == 0 && p->prof.view.kind != MC_VIEW_PLAN)
        fp.align.anchor_bottom = 1; /* a car stands on the ground */
    if (p->prof.view.kind == MC_VIEW_PLAN && !fp.align.rotate) {
        fp.align.rotate = 1; /* a leaf lies on the table any way round */
        fp.align.max_rotation_deg = 180;
    }
    fp.check_open_arches = p->fit.wheel_parts > 0;
    st = mc_fit_frame(&p->fit, p->contour.xy, p->contour.count, &fp);
    if (st == MC_ADJUSTED) {
        /* no tyres where the template has wheels: the photo shows open arches */
        if (!p->have_alt && (st = build_alt(p, msg, cap)) != MC_OK)
            return st;
        swap_alt(p);
        p->open_arches = 1;
        fp.check_open_arches = 0;
        st = mc_fit_frame(&p->fit, p->contour.xy, p->contour.count, &fp);
    }
    p->ms_fit = mc_now_ms() - t1;
    double miss = p->fit.length > 0 ? 100 * p->fit.residual / p->fit.length : 0;
    /* (a missed contour is said first, folded or not: it is why the morph is no good) */
    p->fit_missed = (st == MC_OK || st == MC_ERR_NUMERIC) && p->fit.frames && miss > MC_PIPELINE_MISSED_PCT;
    if (p->fit_missed) {
        char folds[64] = "";
        if (st == MC_ERR_NUMERIC)
            snprintf(folds, sizeof folds, ", and it folds %d element%s", p->fit.inverted,
                     p->fit.inverted == 1 ? "" : "s");
        st = MC_ERR_NUMERIC;
        snprintf(msg, cap,
                 "%s: the morphed profile misses the contour by up to %.1f %% of the length (more than %.0f %%)%s: "
                 "the contour is not (only) the object's, or the template is not its kind; the result is not "
                 "exported (see overlay.png and report.json)",
                 name, miss, MC_PIPELINE_MISSED_PCT, folds);
    }
    p->fit_status = st;
    if (st == MC_ERR_NUMERIC && !p->fit_missed)
        snprintf(msg, cap,
                 "%s: the morph inverts or collapses %d element%s; the result is not exported as a good one "
                 "(see report.json)",
                 name, p->fit.inverted, p->fit.inverted == 1 ? "" : "s");
    else if (st == MC_ERR_UNSUPPORTED)
        snprintf(msg, cap, "%s: --scale wheelbase needs the template's arch codes", p->template_name);
    else if (st && !p->fit_missed)
        snprintf(msg, cap, "%s: fit: %s", name, mc_status_str(st));
    return st;
}

int mc_pipeline_rough(const mc_pipeline *p, char *msg, size_t cap)
{
    if (!p->have_contour || p->fit_status != MC_OK || !p->fit.frames || !cap)
        return 0;
    const mc_quality_summary *qa = &p->fit.q_after[p->tmpl.mesh.part_count],
                             *qb = &p->fit.q_before[p->tmpl.mesh.part_count];
    double miss = p->fit.length > 0 ? 100 * p->fit.residual / p->fit.length : 0;
    size_t extra = qa->error > qb->error ? qa->error - qb->error : 0;
    int far = miss > 3.0, spoilt = extra > qa->count / 100;
    if (!far && !spoilt)
        return 0;
    char a[128] = "", b[128] = "";
    if (far)
        snprintf(a, sizeof a, "the morphed profile misses the contour by up to %.1f %% of the length", miss);
    if (spoilt)
        snprintf(b, sizeof b, "%zu elements (%.1f %%) are past an error limit", extra, 100.0 * (double)extra / (double)qa->count);
    snprintf(msg, cap,
             "a rough morph: %s%s%s; look at overlay.png (is the contour the object's? are the codes where they "
             "belong?) and at report.json's quality per part",
             a, far && spoilt ? ", and " : "", b);
    return 1;
}

/* ---- files ---- */

static mc_status write_json(cJSON *root, const char *path, char *msg, size_t cap)
{
    char *text = cJSON_Print(root);
    if (!text)
        return MC_ERR_NOMEM;
    size_t n = strlen(text);
    text[n] = '\n';
    mc_status st = mc_io_write_atomic(path, text, n + 1, msg, cap);
    cJSON_free(text);
    return st;
}

static cJSON *vec(const double *v, int n)
{
    return cJSON_CreateDoubleArray(v, n);
}

static cJSON *quality_json(const mc_mesh *m, const mc_quality_summary *q)
{
    cJSON *arr = cJSON_CreateArray();
    for (size_t k = 0; k <= m->part_count; k++) {
        const mc_quality_summary *s = &q[k];
        cJSON *o = cJSON_CreateObject();
        cJSON_AddStringToObject(o, "part", k < m->part_count ? m->parts[k].name : "all");
        cJSON_AddNumberToObject(o, "elements", (double)s->count);
        cJSON_AddNumberToObject(o, "warn", (double)s->warn);
        cJSON_AddNumberToObject(o, "error", (double)s->error);
        cJSON_AddNumberToObject(o, "inverted", (double)s->inverted);
        cJSON_AddNumberToObject(o, "collapsed", (double)s->collapsed);
        cJSON_AddNumberToObject(o, "max_aspect", s->max_aspect);
        cJSON_AddNumberToObject(o, "min_angle_deg", s->min_angle_deg);
        cJSON_AddNumberToObject(o, "max_angle_deg", s->max_angle_deg);
        cJSON_AddNumberToObject(o, "max_skew_deg", s->max_skew_deg);
        cJSON_AddNumberToObject(o, "max_warp_deg", s->max_warp_deg);
        cJSON_AddNumberToObject(o, "min_jacobian", s->min_jacobian);
        cJSON_AddItemToArray(arr, o);
    }
    return arr;
}

static cJSON *lattice_ctrl(const mc_lattice *L)
{
    return cJSON_CreateDoubleArray(L->ctrl, 3 * L->l * L->m * L->n);
}

int mc_profile_faces_left(const mc_template_profile *prof)
{
    for (size_t f = 0; f < prof->feature_count; f++)
        if (!strcmp(prof->features[f].name, "nose") || !strcmp(prof->features[f].name, "base"))
            return prof->features[f].uv[0] < 0;
    return 1;
}

mc_status mc_pipeline_write(mc_pipeline *p, const mc_image *im, const char *image_name, const char *dir,
                            double ms_image, char *msg, size_t cap)
{
    double t0 = mc_now_ms();
    mc_status st = mc_io_mkdirs(dir, msg, cap);
    if (st)
        return st;
    const mc_mesh *M = &p->fit.morphed;
    const mc_template_profile *prof = &p->prof;
    double mm = (M->frame.unit_m > 0 ? M->frame.unit_m : 0.001) * 1000; /* mm per model unit */
    double L = p->fit.length;
    char path[4300], extras[1024];
    snprintf(extras, sizeof extras,
             "{\"morphcam\":{\"version\":\"0.1.0\",\"command\":\"run\",\"template\":\"%s\",\"image\":\"%s\"}}",
             p->template_name, base_name(image_name));
    for (char *c = extras; *c; c++)
        if (*c == '\\')
            *c = '/';
    /* model.glb, and the template's own format */
    int good = p->fit_status == MC_OK; /* a morph that inverts elements is reported, not exported */
    snprintf(path, sizeof path, "%s/model.glb", dir);
    if (good)
        st = mc_save_mesh(path, M, NULL, extras, msg, cap);
    char deck_name[64] = "model.k";
    if (!st && !p->builtin) {
        const char *ext = strrchr(p->template_name, '.');
        snprintf(deck_name, sizeof deck_name, "model%s", ext ? ext : ".k");
    }
    if (!st && good) {
        snprintf(path, sizeof path, "%s/%s", dir, deck_name);
        st = mc_save_mesh(path, M, p->builtin || p->open_arches ? NULL : &p->tmpl, NULL, msg, cap);
    }
    if (!good) {
        /* a model a previous run left in DIR is not this run's: it goes, so that the
         * folder never pairs this report with another photo's model */
        const char *stale[] = {"model.glb", deck_name, "cb1.json"};
        for (int k = 0; k < 3; k++) {
            snprintf(path, sizeof path, "%s/%s", dir, stale[k]);
            if (remove(path) == 0)
                p->stale_removed++;
        }
    }
    /* contour.csv */
    if (!st) {
        char *text = NULL;
        size_t tl = 0;
        FILE *mf = open_memstream(&text, &tl);
        if (!mf)
            return MC_ERR_NOMEM;
        fprintf(mf, "x,y\n");
        for (size_t i = 0; i < p->contour.count; i++)
            fprintf(mf, "%.3f,%.3f\n", p->contour.xy[2 * i], p->contour.xy[2 * i + 1]);
        fclose(mf);
        snprintf(path, sizeof path, "%s/contour.csv", dir);
        st = mc_io_write_atomic(path, text, tl, msg, cap);
        free(text);
    }
    /* overlay.png: the photo, its contour, the morphed profile drawn back, the features */
    if (!st) {
        int nc = im->channels - im->has_alpha;
        const float *pl[3];
        for (int c = 0; c < 3; c++)
            pl[c] = im->data + (size_t)(nc >= 3 ? c : 0) * im->w * im->h;
        mc_canvas *cv = mc_canvas_from_planes(pl, nc >= 3 ? 3 : 1, im->w, im->h, (size_t)im->w);
        if (!cv)
            return MC_ERR_NOMEM;
        int th = im->w > 1600 ? 3 : 2;
        mc_canvas_polyline(cv, p->contour.xy, p->contour.count, 1, (mc_rgb){20, 200, 60}, th);
        /* the morphed profile: the template's contour carried by the same map the nodes
         * took (the lattice; a wheel's points by its own move and scale) */
        double *px = malloc(2 * prof->contour.count * sizeof *px);
        if (px) {
            for (size_t i = 0; i < prof->contour.count; i++) {
                double q[3], m3[3], uv[2];
                const double *c = prof->contour.uv + 2 * i;
                int64_t nd = prof->contour.node[i];
                int w = nd >= 0 ? p->fit.wheel_of_node[nd] : -1;
                if (w >= 0) {
                    const double *x = M->xyz + 3 * nd;
                    mc_view_project(&prof->view, x, uv);
                } else {
                    for (int d = 0; d < 3; d++)
                        q[d] = prof->view.origin[d] + c[0] * prof->view.u[d] + c[1] * prof->view.v[d];
                    mc_lattice_eval(&p->fit.lattice, q, m3);
                    mc_view_project(&prof->view, m3, uv);
                }
                mc_similarity_invert(&p->fit.sim, uv, px + 2 * i);
            }
            mc_canvas_polyline(cv, px, prof->contour.count, 1, (mc_rgb){230, 40, 40}, th > 2 ? 2 : 1);
            free(px);
        }
        double fs = im->w > 1600 ? 0.7 : 0.45;
        for (size_t k = 0; k < prof->feature_count; k++) {
            const mc_feature_hit *h = &p->fit.hits[k];
            /* pinned magenta, inferred (no corner of its own in the photo) grey */
            mc_rgb col = h->pinned ? (mc_rgb){200, 0, 200} : h->inferred ? (mc_rgb){120, 120, 120} : (mc_rgb){30, 70, 230};
            mc_canvas_circle(cv, h->xy[0], h->xy[1], th + 3, col, 1);
            char label[128];
            if (h->inferred)
                snprintf(label, sizeof label, "%s (inferred)", prof->features[k].name);
            else
                snprintf(label, sizeof label, "%s %.2f", prof->features[k].name, h->confidence);
            mc_canvas_text(cv, h->xy[0] + 6, h->xy[1] - 6, label, fs, col);
        }
        char legend[400];
        snprintf(legend, sizeof legend,
                 "green: photo contour   red: morphed %s   blue: feature points (confidence), grey: inferred",
                 p->template_name);
        mc_canvas_text(cv, 12, im->h - 14, legend, fs, (mc_rgb){40, 40, 40});
        snprintf(path, sizeof path, "%s/overlay.png", dir);
        st = mc_canvas_save_png(cv, path, msg, cap);
        mc_canvas_destroy(cv);
    }
    /* cb1.json: the lattice pair, to morph other meshes in the same frame */
    if (!st && good) {
        cJSON *root = cJSON_CreateObject();
        cJSON *mc = cJSON_AddObjectToObject(root, "morphcam");
        cJSON_AddStringToObject(mc, "what", "lattice pair CB0 -> CB1");
        cJSON_AddStringToObject(mc, "template", p->template_name);
        cJSON_AddNumberToObject(root, "unit_m", M->frame.unit_m);
        const mc_lattice *L0 = &prof->cb0.lattice, *L1 = &p->fit.lattice;
        cJSON_AddStringToObject(root, "basis", L0->basis == MC_BASIS_BSPLINE ? "bspline" : "bernstein");
        int counts[3] = {L0->l, L0->m, L0->n};
        cJSON_AddItemToObject(root, "counts", cJSON_CreateIntArray(counts, 3));
        cJSON_AddItemToObject(root, "origin", vec(L0->origin, 3));
        cJSON *axes = cJSON_AddArrayToObject(root, "axes");
        for (int a = 0; a < 3; a++)
            cJSON_AddItemToArray(axes, vec(L0->axis[a], 3));
        cJSON_AddItemToObject(root, "size", vec(L0->size, 3));
        cJSON_AddItemToObject(root, "cb0", lattice_ctrl(L0));
        cJSON_AddItemToObject(root, "cb1", lattice_ctrl(L1));
        cJSON *poly = cJSON_AddArrayToObject(root, "polygon_cb0");
        cJSON *poly1 = cJSON_AddArrayToObject(root, "polygon_cb1");
        for (size_t q = 0; q < prof->cb0.polygon.count; q++) {
            cJSON_AddItemToArray(poly, vec(prof->cb0.polygon.uv + 2 * q, 2));
            cJSON_AddItemToArray(poly1, vec(p->fit.cb1 + 2 * q, 2));
        }
        snprintf(path, sizeof path, "%s/cb1.json", dir);
        st = write_json(root, path, msg, cap);
        cJSON_Delete(root);
    }
    /* report.json */
    if (!st) {
        cJSON *root = cJSON_CreateObject();
        cJSON *mc = cJSON_AddObjectToObject(root, "morphcam");
        cJSON_AddStringToObject(mc, "version", "0.1.0");
        cJSON_AddStringToObject(mc, "command", "run");
        cJSON_AddStringToObject(mc, "template", p->template_name);
        cJSON_AddStringToObject(mc, "image", image_name);
        cJSON_AddStringToObject(root, "status", p->fit_status == MC_OK ? "ok"
                                                : p->fit_missed         ? "contour missed"
                                                                        : "inverted elements");
        char rough[512];
        cJSON *warn = cJSON_AddArrayToObject(root, "warnings");
        if (mc_pipeline_rough(p, rough, sizeof rough))
            cJSON_AddItemToArray(warn, cJSON_CreateString(rough));
        if (p->contour.touches_border)
            cJSON_AddItemToArray(warn, cJSON_CreateString("the object touches the frame's edge; the contour follows the edge there"));
        cJSON *img = cJSON_AddObjectToObject(root, "image");
        cJSON_AddNumberToObject(img, "width", im->w);
        cJSON_AddNumberToObject(img, "height", im->h);
        cJSON_AddBoolToObject(img, "object_from_alpha", p->contour.from_alpha);
        cJSON_AddBoolToObject(img, "object_touches_border", p->contour.touches_border);
        cJSON_AddNumberToObject(img, "contour_points", (double)p->contour.count);
        cJSON_AddNumberToObject(img, "shadow_left_out_frac", p->contour.shadow_frac);
        cJSON_AddStringToObject(img, "segment_mode", mc_segment_mode_name(p->opt.segment));
        cJSON_AddStringToObject(img, "object_found_by",
                                p->segment.segmented ? "grabcut" : p->contour.from_alpha ? "alpha" : "backdrop");
        cJSON_AddNumberToObject(img, "backdrop_residual",
                                p->segment.segmented ? p->segment.backdrop_residual : p->contour.backdrop_residual);
        const mc_similarity *s = &p->fit.sim;
        cJSON *al = cJSON_AddObjectToObject(root, "alignment");
        int left = mc_profile_faces_left(prof) != s->mirrored;
        cJSON_AddStringToObject(al, "facing", left ? "left" : "right");
        cJSON_AddNumberToObject(al, "mm_per_px", s->scale * mm);
        cJSON_AddNumberToObject(al, "rotation_deg", s->rotation_deg);
        cJSON_AddBoolToObject(al, "mirrored", s->mirrored);
        cJSON_AddNumberToObject(al, "rms_mm", p->fit.align_rms * mm);
        cJSON_AddNumberToObject(al, "length_mm", L * mm);
        cJSON *fe = cJSON_AddArrayToObject(root, "features");
        for (size_t k = 0; k < prof->feature_count; k++) {
            const mc_feature_hit *h = &p->fit.hits[k];
            cJSON *o = cJSON_CreateObject();
            cJSON_AddStringToObject(o, "name", prof->features[k].name);
            cJSON_AddNumberToObject(o, "x_px", h->xy[0]);
            cJSON_AddNumberToObject(o, "y_px", h->xy[1]);
            cJSON_AddNumberToObject(o, "confidence", h->confidence);
            cJSON_AddBoolToObject(o, "pinned", h->pinned);
            cJSON_AddBoolToObject(o, "inferred", h->inferred); /* no corner of its own in the photo */
            cJSON_AddItemToArray(fe, o);
        }
        cJSON *dv = cJSON_AddArrayToObject(root, "deviation");
        for (size_t k = 0; k < prof->cb0.segment_count; k++) {
            const mc_segment_dev *d = &p->fit.dev[k];
            cJSON *o = cJSON_CreateObject();
            cJSON_AddStringToObject(o, "from", prof->features[k].name);
            cJSON_AddStringToObject(o, "to", prof->features[(k + 1) % prof->feature_count].name);
            cJSON_AddNumberToObject(o, "before_mean_mm", d->before_mean * mm);
            cJSON_AddNumberToObject(o, "before_max_mm", d->before_max * mm);
            cJSON_AddNumberToObject(o, "before_max_pct", 100 * d->before_max / L);
            cJSON_AddNumberToObject(o, "after_mean_mm", d->after_mean * mm);
            cJSON_AddNumberToObject(o, "after_max_mm", d->after_max * mm);
            cJSON_AddNumberToObject(o, "after_max_pct", 100 * d->after_max / L);
            cJSON_AddItemToArray(dv, o);
        }
        cJSON *fit = cJSON_AddObjectToObject(root, "fit");
        cJSON_AddNumberToObject(fit, "residual_mm", p->fit.residual * mm);
        cJSON_AddNumberToObject(fit, "residual_pct", 100 * p->fit.residual / L);
        cJSON_AddNumberToObject(fit, "dffd_smoothness", p->fit.smooth_used);
        static const char *const eased[3] = {"held", "eased", "free"};
        cJSON_AddStringToObject(fit, "codes", eased[p->fit.codes_eased < 0 || p->fit.codes_eased > 2 ? 0 : p->fit.codes_eased]);
        cJSON_AddStringToObject(root, "arches",
                                p->open_arches ? "open (no tyres in the photo): the template's wheels are left out"
                                               : "with wheels");
        cJSON *wh = cJSON_AddArrayToObject(root, "wheels");
        for (int w = 0; w < p->fit.wheel_parts; w++) {
            cJSON *o = cJSON_CreateObject();
            long k = mc_mesh_find_part(M, p->fit.wheel_part_id[w]);
            cJSON_AddStringToObject(o, "part", k >= 0 ? M->parts[k].name : "wheel");
            cJSON_AddNumberToObject(o, "scale", p->fit.wheel_scale[w]);
            double mv[3] = {p->fit.wheel_move[w][0] * mm, p->fit.wheel_move[w][1] * mm, p->fit.wheel_move[w][2] * mm};
            cJSON_AddItemToObject(o, "move_mm", vec(mv, 3));
            cJSON_AddItemToArray(wh, o);
        }
        cJSON *q = cJSON_AddObjectToObject(root, "quality");
        mc_quality_limits lim = p->opt.fit.limits;
        mc_quality_limits_defaults(&lim);
        cJSON *lj = cJSON_AddObjectToObject(q, "limits");
        cJSON_AddNumberToObject(lj, "aspect_warn", lim.aspect_warn);
        cJSON_AddNumberToObject(lj, "aspect_error", lim.aspect_error);
        cJSON_AddNumberToObject(lj, "min_angle_warn", lim.min_angle_warn);
        cJSON_AddNumberToObject(lj, "min_angle_error", lim.min_angle_error);
        cJSON_AddNumberToObject(lj, "jacobian_error", lim.jacobian_error);
        cJSON_AddNumberToObject(q, "inverted_by_morph", p->fit.inverted);
        cJSON_AddItemToObject(q, "before", quality_json(M, p->fit.q_before));
        cJSON_AddItemToObject(q, "after", quality_json(M, p->fit.q_after));
        cJSON *tm = cJSON_AddObjectToObject(root, "times_ms");
        cJSON_AddNumberToObject(tm, "read_image", ms_image);
        cJSON_AddNumberToObject(tm, "template", p->ms_template);
        cJSON_AddNumberToObject(tm, "analyse_template", p->ms_analyze);
        cJSON_AddNumberToObject(tm, "contour", p->ms_contour);
        cJSON_AddNumberToObject(tm, "segmentation", p->segment.ms_segment);
        cJSON *tf = cJSON_AddObjectToObject(tm, "fit");
        cJSON_AddNumberToObject(tf, "align", p->fit.ms_align);
        cJSON_AddNumberToObject(tf, "features", p->fit.ms_features);
        cJSON_AddNumberToObject(tf, "cb1", p->fit.ms_cb1);
        cJSON_AddNumberToObject(tf, "dffd", p->fit.ms_dffd);
        cJSON_AddNumberToObject(tf, "morph_nodes", p->fit.ms_apply);
        cJSON_AddNumberToObject(tf, "quality", p->fit.ms_quality);
        cJSON_AddNumberToObject(tm, "write_outputs", mc_now_ms() - t0);
        cJSON *outs = cJSON_AddArrayToObject(root, "outputs");
        const char *names[] = {"contour.csv", "overlay.png", "report.json", "model.glb", deck_name, "cb1.json"};
        for (int k = 0; k < (good ? 6 : 3); k++)
            cJSON_AddItemToArray(outs, cJSON_CreateString(names[k]));
        snprintf(path, sizeof path, "%s/report.json", dir);
        st = write_json(root, path, msg, cap);
        cJSON_Delete(root);
    }
    return st;
}

/* ---- reading ---- */

/* a JSON file of at most max bytes; *root is NULL when it does not parse */
static mc_status read_json(const char *path, size_t max, cJSON **root, char *msg, size_t cap)
{
    unsigned char *data;
    size_t len;
    mc_status st = mc_io_read_file(path, max, &data, &len, msg, cap);
    *root = st ? NULL : cJSON_ParseWithLength((const char *)data, len);
    if (!st)
        free(data);
    return st;
}

mc_status mc_pins_read(const char *path, mc_feature_pin **out, size_t *count, char *msg, size_t cap)
{
    *out = NULL;
    *count = 0;
    cJSON *root;
    mc_status st = read_json(path, 16u << 20, &root, msg, cap);
    if (st)
        return st;
    const cJSON *pins = root ? cJSON_GetObjectItemCaseSensitive(root, "pins") : NULL;
    if (!cJSON_IsObject(pins)) {
        snprintf(msg, cap, "%s: expected {\"pins\": {\"code\": [x, y], ...}}", path);
        cJSON_Delete(root);
        return MC_ERR_FORMAT;
    }
    size_t n = (size_t)cJSON_GetArraySize(pins);
    mc_feature_pin *p = calloc(n ? n : 1, sizeof *p);
    if (!p) {
        cJSON_Delete(root);
        return MC_ERR_NOMEM;
    }
    size_t k = 0;
    const cJSON *it;
    cJSON_ArrayForEach(it, pins)
    {
        const cJSON *x = cJSON_GetArrayItem(it, 0), *y = cJSON_GetArrayItem(it, 1);
        if (!cJSON_IsArray(it) || cJSON_GetArraySize(it) != 2 || !cJSON_IsNumber(x) || !cJSON_IsNumber(y) ||
            !isfinite(x->valuedouble) || !isfinite(y->valuedouble) || strlen(it->string) >= MC_NAME_MAX) {
            snprintf(msg, cap, "%s: pin \"%s\": expected [x, y] in image pixels", path, it->string);
            free(p);
            cJSON_Delete(root);
            return MC_ERR_FORMAT;
        }
        snprintf(p[k].name, sizeof p[k].name, "%s", it->string);
        p[k].xy[0] = x->valuedouble;
        p[k].xy[1] = y->valuedouble;
        k++;
    }
    cJSON_Delete(root);
    *out = p;
    *count = k;
    return MC_OK;
}

static int read_vec(const cJSON *o, const char *key, double *v, int n)
{
    const cJSON *a = cJSON_GetObjectItemCaseSensitive(o, key);
    if (!cJSON_IsArray(a) || cJSON_GetArraySize(a) != n)
        return 0;
    for (int i = 0; i < n; i++) {
        const cJSON *x = cJSON_GetArrayItem(a, i);
        if (!cJSON_IsNumber(x) || !isfinite(x->valuedouble))
            return 0;
        v[i] = x->valuedouble;
    }
    return 1;
}

mc_status mc_lattice_pair_read(const char *path, mc_lattice *cb0, mc_lattice *cb1, double *unit_m, char *msg,
                               size_t cap)
{
    memset(cb0, 0, sizeof *cb0);
    memset(cb1, 0, sizeof *cb1);
    cJSON *root;
    mc_status st = read_json(path, 64u << 20, &root, msg, cap);
    if (st)
        return st;
    const char *bad = NULL;
    double counts[3], origin[3], size[3], axes[3][3];
    const cJSON *basis = root ? cJSON_GetObjectItemCaseSensitive(root, "basis") : NULL;
    const cJSON *ax = root ? cJSON_GetObjectItemCaseSensitive(root, "axes") : NULL;
    if (!root)
        bad = "not JSON";
    else if (!read_vec(root, "counts", counts, 3))
        bad = "\"counts\" must be [l, m, n]";
    else if (!read_vec(root, "origin", origin, 3) || !read_vec(root, "size", size, 3))
        bad = "\"origin\" and \"size\" must be 3 numbers each";
    else if (!cJSON_IsArray(ax) || cJSON_GetArraySize(ax) != 3)
        bad = "\"axes\" must be 3 rows of 3";
    else if (!cJSON_IsString(basis) ||
             (strcmp(basis->valuestring, "bspline") && strcmp(basis->valuestring, "bernstein")))
        bad = "\"basis\" must be \"bspline\" or \"bernstein\"";
    for (int a = 0; a < 3 && !bad; a++) {
        const cJSON *row = cJSON_GetArrayItem(ax, a);
        if (!cJSON_IsArray(row) || cJSON_GetArraySize(row) != 3)
            bad = "\"axes\" must be 3 rows of 3";
        for (int d = 0; d < 3 && !bad; d++) {
            const cJSON *x = cJSON_GetArrayItem(row, d);
            if (!cJSON_IsNumber(x))
                bad = "\"axes\" must be numbers";
            else
                axes[a][d] = x->valuedouble;
        }
    }
    int l = 0, m = 0, n = 0;
    if (!bad) {
        l = (int)counts[0];
        m = (int)counts[1];
        n = (int)counts[2];
        if (l < 2 || m < 2 || n < 2 || l > 64 || m > 64 || n > 64 || l != counts[0] || m != counts[1] || n != counts[2])
            bad = "\"counts\" must be whole numbers from 2 to 64";
    }
    mc_basis b = !bad && !strcmp(basis->valuestring, "bspline") ? MC_BASIS_BSPLINE : MC_BASIS_BERNSTEIN;
    if (!bad && (mc_lattice_init(cb0, l, m, n, b, origin, (const double(*)[3])axes, size) ||
                 mc_lattice_init(cb1, l, m, n, b, origin, (const double(*)[3])axes, size)))
        bad = "the lattice box is degenerate";
    if (!bad && (!read_vec(root, "cb0", cb0->ctrl, 3 * l * m * n) || !read_vec(root, "cb1", cb1->ctrl, 3 * l * m * n)))
        bad = "\"cb0\" and \"cb1\" must hold 3 * l * m * n finite numbers each";
    const cJSON *u = root ? cJSON_GetObjectItemCaseSensitive(root, "unit_m") : NULL;
    *unit_m = cJSON_IsNumber(u) && u->valuedouble > 0 ? u->valuedouble : 0;
    cJSON_Delete(root);
    if (bad) {
        snprintf(msg, cap, "%s: %s", path, bad);
        mc_lattice_free(cb0);
        mc_lattice_free(cb1);
        return MC_ERR_FORMAT;
    }
    return MC_OK;
}
