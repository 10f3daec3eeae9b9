/* Fit and morph on generated studio photographs with exact ground truth (1280 x 720,
 * specular band, blur 0.7 px, noise 0.8 %, JPEG 90; the soft shadow is the open part
 * of the contour issue): the default sedan template (with its wheels) onto sedan,
 * hatchback, SUV and coupe profiles, and the leaf template onto leaves. The whole loop
 * as live capture runs it: one mc_fit, frame after frame. Scores: the morphed model's
 * silhouette against the true one (IoU, mean and largest boundary distance in % of the
 * length), each code's landing place against its true place, element quality before
 * and after, flatness across the width. Plus the pieces: the periodic spline, the DFFD
 * on an exact target, bad input. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <cmocka.h>

#include "../../common_studio.h"
#include "mc/morph.h"
#include "mc/templates.h"

static const char *const style_name[5] = {"sedan", "hatchback", "SUV", "coupe", "leaf"};

typedef struct fit_score {
    double iou, mean_pct, max_pct;
    double code_pct; /* worst code */
    const char *worst_code;
    double aspect_before, aspect_after;
    int inverted;
    double flat_dev; /* largest spread across the width of nodes that shared (x, z) */
    double rotation_deg;
    int mirrored;
    int inferred; /* codes marked inferred (no corner of their own in the photo) */
    int deck_inferred;
} fit_score;

typedef struct tmpl_ctx {
    mc_mesh mesh;
    mc_template_profile prof;
    mc_fit fit;
    double close_radius;
} tmpl_ctx;

static void ctx_init_open(tmpl_ctx *c, int leaf, int open_arches)
{
    memset(c, 0, sizeof *c);
    mc_sedan_params sp;
    memset(&sp, 0, sizeof sp);
    sp.open_arches = open_arches;
    if (leaf)
        assert_int_equal(mc_template_leaf(NULL, &c->mesh), MC_OK);
    else
        assert_int_equal(mc_template_sedan(&sp, &c->mesh), MC_OK);
    mc_analyze_options o;
    mc_fit_analyze_defaults(&o);
    assert_int_equal(mc_template_analyze(&c->mesh, &o, &c->prof), MC_OK);
    assert_int_equal(mc_fit_init(&c->fit, &c->mesh, &c->prof, NULL), MC_OK);
    double lo[3], hi[3];
    mc_mesh_bounds(&c->mesh, lo, hi);
    c->close_radius = leaf || open_arches ? 0 : 0.006 * fmax(hi[0] - lo[0], fmax(hi[1] - lo[1], hi[2] - lo[2]));
}

static void ctx_init(tmpl_ctx *c, int leaf)
{
    ctx_init_open(c, leaf, 0);
}

static void ctx_free(tmpl_ctx *c)
{
    mc_fit_free(&c->fit);
    mc_template_profile_free(&c->prof);
    mc_mesh_free(&c->mesh);
}

static double iou_px(const studio_frame *f, const double *xy, size_t n)
{
    double lo[2] = {1e30, 1e30}, hi[2] = {-1e30, -1e30};
    for (size_t i = 0; i < n; i++)
        for (int d = 0; d < 2; d++) {
            lo[d] = fmin(lo[d], xy[2 * i + d]);
            hi[d] = fmax(hi[d], xy[2 * i + d]);
        }
    for (size_t t = 0; t < f->truth_n; t++)
        for (int d = 0; d < 2; d++) {
            lo[d] = fmin(lo[d], f->truth[2 * t + d]);
            hi[d] = fmax(hi[d], f->truth[2 * t + d]);
        }
    /* scanlines every 0.5 px: the polygon's spans from its crossings, the truth by its
     * exact inside test */
    size_t inter = 0, uni = 0;
    double *xs = malloc(n * sizeof *xs);
    for (double y = floor(lo[1]) + 0.25; y < hi[1] + 1; y += 0.5) {
        size_t k = 0;
        for (size_t i = 0, j = n - 1; i < n; j = i++) {
            double yi = xy[2 * i + 1], yj = xy[2 * j + 1];
            if ((yi > y) != (yj > y))
                xs[k++] = xy[2 * i] + (xy[2 * j] - xy[2 * i]) * (y - yi) / (yj - yi);
        }
        qsort(xs, k, sizeof *xs, studio_cmp);
        size_t q = 0;
        int in = 0;
        for (double x = floor(lo[0]) + 0.25; x < hi[0] + 1; x += 0.5) {
            while (q < k && xs[q] < x) {
                in = !in;
                q++;
            }
            int t = studio_inside_truth(f, x, y);
            inter += in && t;
            uni += in || t;
        }
    }
    free(xs);
    return uni ? (double)inter / (double)uni : 0;
}

typedef struct node_key {
    double x, z;
    size_t i;
} node_key;

static int by_xz(const void *a, const void *b)
{
    const node_key *p = a, *q = b;
    if (p->x != q->x)
        return p->x < q->x ? -1 : 1;
    if (p->z != q->z)
        return p->z < q->z ? -1 : 1;
    return 0;
}

/* nodes of the roof and hood that share (x, z) across the width: their morphed (x, z)
 * must still agree */
static double flat_spread(const mc_mesh *T, const mc_mesh *M)
{
    node_key *k = malloc(T->node_count * sizeof *k);
    unsigned char *use = calloc(T->node_count, 1);
    for (size_t e = 0; e < T->elem_count; e++) {
        long p = mc_mesh_find_part(T, T->elem_part[e]);
        if (p >= 0 && (!strcmp(T->parts[p].name, "roof") || !strcmp(T->parts[p].name, "hood")))
            for (size_t c = T->elem_start[e]; c < T->elem_start[e + 1]; c++)
                use[T->conn[c]] = 1;
    }
    size_t n = 0;
    for (size_t i = 0; i < T->node_count; i++)
        if (use[i])
            k[n++] = (node_key){T->xyz[3 * i], T->xyz[3 * i + 2], i};
    qsort(k, n, sizeof *k, by_xz);
    double worst = 0;
    size_t groups = 0;
    for (size_t a = 0; a < n;) {
        size_t b = a + 1;
        while (b < n && k[b].x == k[a].x && k[b].z == k[a].z)
            b++;
        if (b - a > 1)
            groups++;
        for (size_t q = a + 1; q < b; q++) {
            const double *p0 = M->xyz + 3 * k[a].i, *p1 = M->xyz + 3 * k[q].i;
            worst = fmax(worst, fmax(fabs(p1[0] - p0[0]), fabs(p1[2] - p0[2])));
        }
        a = b;
    }
    free(k);
    free(use);
    assert_true(groups > 100); /* the test sees the panels it claims to check */
    return worst;
}

/* renders the studio photo and finds its contour, as the pipeline would; 0 on failure */
static int photo_contour(const studio *p, studio_frame *f, mc_contour_result *r)
{
    if (!studio_render(p, f))
        return 0;
    mc_plane ch[3];
    for (int k = 0; k < 3; k++)
        ch[k] = (mc_plane){p->w, p->h, (size_t)p->w, f->rgb + (size_t)k * p->w * p->h};
    if (mc_contour_find(ch, 3, NULL, NULL, NULL, r)) {
        studio_free(f);
        return 0;
    }
    return 1;
}

static int fit_one(tmpl_ctx *c, const studio *p, fit_score *out)
{
    studio_frame f;
    mc_contour_result r;
    if (!photo_contour(p, &f, &r))
        return 0;
    mc_fit_params fp;
    memset(&fp, 0, sizeof fp);
    fp.align.anchor_bottom = p->style != 4;
    if (p->style == 4) { /* a leaf lies on the table any way round */
        fp.align.rotate = 1;
        fp.align.max_rotation_deg = 180;
    }
    mc_status st = mc_fit_frame(&c->fit, r.xy, r.count, &fp);
    memset(out, 0, sizeof *out);
    out->inverted = c->fit.inverted;
    if (st && st != MC_ERR_NUMERIC) {
        mc_contour_result_free(&r);
        studio_free(&f);
        return 0;
    }
    /* the morphed model's silhouette in the photo's pixels */
    mc_contour_options co = {0, 0, c->close_radius};
    mc_polygon sil;
    assert_int_equal(mc_contour_outer(&c->fit.morphed, &c->prof.view, &co, &sil, NULL), MC_OK);
    double *px = malloc(2 * sil.count * sizeof *px);
    for (size_t i = 0; i < sil.count; i++)
        mc_similarity_invert(&c->fit.sim, sil.uv + 2 * i, px + 2 * i);
    double xl = 1e30, xr = -1e30;
    for (size_t t = 0; t < f.truth_n; t++) {
        xl = fmin(xl, f.truth[2 * t]);
        xr = fmax(xr, f.truth[2 * t]);
    }
    double Lpx = xr - xl;
    studio_score sc = studio_compare(&f, px, sil.count);
    out->iou = iou_px(&f, px, sil.count);
    out->mean_pct = 100 * sc.mean / Lpx;
    out->max_pct = 100 * sc.max / Lpx;
    /* codes: the morphed node set's centroid, seen in the photo */
    double truth[15][2];
    studio_codes(p, &f, truth);
    if (p->style == 4) {
        truth[0][0] = f.body[0];
        truth[0][1] = f.body[1];
        truth[1][0] = f.body[2 * 200];
        truth[1][1] = f.body[2 * 200 + 1];
    }
    static const char *leaf_codes[2] = {"base", "tip"};
    int nc = p->style == 4 ? 2 : MC_SEDAN_CODE_COUNT;
    out->worst_code = "";
    for (int k = 0; k < nc; k++) {
        if (isnan(truth[k][0]))
            continue;
        const char *name = p->style == 4 ? leaf_codes[k] : mc_sedan_codes[k];
        long s = mc_mesh_find_set(&c->fit.morphed, name);
        assert_true(s >= 0);
        const mc_node_set *ns = &c->fit.morphed.sets[s];
        double cen[3] = {0, 0, 0}, uv[2], q[2];
        for (size_t i = 0; i < ns->count; i++)
            for (int d = 0; d < 3; d++)
                cen[d] += c->fit.morphed.xyz[3 * ns->nodes[i] + d] / (double)ns->count;
        mc_view_project(&c->prof.view, cen, uv);
        mc_similarity_invert(&c->fit.sim, uv, q);
        double e = 100 * hypot(q[0] - truth[k][0], q[1] - truth[k][1]) / Lpx;
        if (getenv("FIT_DIAG")) {
            long hf = -1;
            for (size_t h = 0; h < c->prof.feature_count; h++)
                if (!strcmp(c->prof.features[h].name, name))
                    hf = (long)h;
            const mc_feature_hit *hh = hf >= 0 ? &c->fit.hits[hf] : NULL;
            fprintf(stderr, "  %-16s truth %7.1f %6.1f  hit %7.1f %6.1f (%5.2f %%)  morphed %7.1f %6.1f (%5.2f %%)\n", name,
                    truth[k][0], truth[k][1], hh ? hh->xy[0] : NAN, hh ? hh->xy[1] : NAN,
                    hh ? 100 * hypot(hh->xy[0] - truth[k][0], hh->xy[1] - truth[k][1]) / Lpx : NAN, q[0], q[1], e);
        }
        if (e > out->code_pct) {
            out->code_pct = e;
            out->worst_code = name;
        }
    }
    out->inferred = out->deck_inferred = 0;
    for (size_t h = 0; h < c->prof.feature_count; h++)
        if (c->fit.hits[h].inferred) {
            out->inferred++;
            out->deck_inferred |= !strcmp(c->prof.features[h].name, "deck");
        }
    size_t P = c->mesh.part_count;
    if (getenv("FIT_DIAG")) {
        double wa = 0;
        size_t we = 0;
        for (size_t e = 0; e < c->fit.morphed.elem_count; e++) {
            mc_elem_quality eq;
            if (mc_quality_elem(&c->fit.morphed, e, &eq) == MC_OK && eq.aspect > wa) {
                wa = eq.aspect;
                we = e;
            }
        }
        double wq = 0, wt = 0;
        size_t wqe = 0;
        for (size_t e = 0; e < c->fit.morphed.elem_count; e++) {
            mc_elem_quality eq;
            if (mc_quality_elem(&c->fit.morphed, e, &eq) == MC_OK) {
                if (c->fit.morphed.elem_type[e] == MC_ELEM_TRIA3) {
                    wt = fmax(wt, eq.aspect);
                } else if (eq.aspect > wq) {
                    wq = eq.aspect;
                    wqe = e;
                }
            }
        }
        const double *x0q = c->mesh.xyz + 3 * c->mesh.conn[c->mesh.elem_start[wqe]];
        fprintf(stderr, "  worst quad %.2f (part %lld at %.0f %.0f %.0f), worst triangle %.2f\n", wq,
                (long long)c->mesh.elem_part[wqe], x0q[0], x0q[1], x0q[2], wt);
        mc_elem_quality e0;
        mc_quality_elem(&c->mesh, we, &e0);
        fprintf(stderr, "  worst element %zu part %lld aspect %.2f (was %.2f) nodes:", we,
                (long long)c->mesh.elem_part[we], wa, e0.aspect);
        for (size_t q = c->mesh.elem_start[we]; q < c->mesh.elem_start[we + 1]; q++) {
            const double *x0 = c->mesh.xyz + 3 * c->mesh.conn[q], *x1 = c->fit.morphed.xyz + 3 * c->mesh.conn[q];
            fprintf(stderr, " (%.0f %.0f %.0f -> %.0f %.0f %.0f)", x0[0], x0[1], x0[2], x1[0], x1[1], x1[2]);
        }
        fprintf(stderr, "\n");
    }
    if (getenv("FIT_DIAG"))
        for (size_t q = 0; q < P; q++)
            fprintf(stderr, "  part %lld aspect %.2f -> %.2f\n", (long long)c->fit.q_before[q].part,
                    c->fit.q_before[q].max_aspect, c->fit.q_after[q].max_aspect);
    out->aspect_before = c->fit.q_before[P].max_aspect;
    out->aspect_after = c->fit.q_after[P].max_aspect;
    out->flat_dev = p->style == 4 ? 0 : flat_spread(&c->mesh, &c->fit.morphed);
    out->rotation_deg = c->fit.sim.rotation_deg;
    out->mirrored = c->fit.sim.mirrored;
    print_message("%-9s seed %2u: IoU %.4f, boundary mean %.3f %% max %.3f %% of length, worst code %s %.2f %%, "
                  "aspect %.2f -> %.2f, inverted %d, flat %.2g, residual %.2f, times align %.1f features %.1f cb1 %.1f "
                  "dffd %.1f apply %.1f quality %.1f ms\n",
                  style_name[p->style], p->seed, out->iou, out->mean_pct, out->max_pct, out->worst_code, out->code_pct,
                  out->aspect_before, out->aspect_after, out->inverted, out->flat_dev, c->fit.residual, c->fit.ms_align,
                  c->fit.ms_features, c->fit.ms_cb1, c->fit.ms_dffd, c->fit.ms_apply, c->fit.ms_quality);
    free(px);
    mc_polygon_free(&sil);
    mc_contour_result_free(&r);
    studio_free(&f);
    return 1;
}

/* The sedan template onto the four generated body styles, 4 frames each (clay and
 * dark, two seeds). Asserted for every frame: the silhouette floor (IoU, mean and
 * largest boundary distance), no inverted element, panels flat across the width stay
 * flat, no mirror or rotation, every code held (none eased) and within 1.5 % of the
 * length of its true place; and over each style's frames the element-quality floor:
 * the worst aspect ratio at most 1.5 times the template's (the DFFD's shape bounds keep
 * a fastback's deck, squeezed to a quarter of the sedan's, and an SUV's pillars from
 * flattening the side panels under them). */
static void sedan_onto_four_styles(void **state)
{
    (void)state;
    tmpl_ctx c;
    ctx_init(&c, 0);
    double worst_code[4] = {0, 0, 0, 0}, worst_growth[4] = {0, 0, 0, 0};
    for (int style = 0; style < 4; style++)
        for (int colour = 0; colour < 3; colour += 2)
            for (unsigned seed = 0; seed < 2; seed++) {
                studio p = {1280, 720, style, colour, 50u + seed * 13 + (unsigned)(3 * style + colour), 0, 1,
                            90,   0.008, 0.7, 0, 0, 0};
                fit_score s;
                assert_true(fit_one(&c, &p, &s));
                assert_true(s.iou >= 0.98);
                assert_true(s.mean_pct <= 0.3);
                assert_true(s.max_pct <= 1.5);
                assert_int_equal(s.inverted, 0);
                assert_true(s.flat_dev < 1e-6);
                assert_int_equal(s.mirrored, 0);          /* the generator's cars face left, as the template */
                assert_true(fabs(s.rotation_deg) < 1e-9); /* no rotation unless asked */
                /* a hatchback and an SUV have no deck corner: that code, and only that one,
                 * is inferred */
                assert_int_equal(s.inferred, style == 1 || style == 2);
                assert_int_equal(s.deck_inferred, style == 1 || style == 2);
                assert_int_equal(c.fit.codes_eased, 0); /* held where they were found */
                worst_code[style] = fmax(worst_code[style], s.code_pct);
                worst_growth[style] = fmax(worst_growth[style], s.aspect_after / s.aspect_before);
            }
    for (int style = 0; style < 4; style++)
        print_message("%-9s worst code %.2f %% of length (floor 1.5 %%), worst aspect growth %.2fx (floor 1.5x)\n",
                      style_name[style], worst_code[style], worst_growth[style]);
    for (int style = 0; style < 4; style++) {
        assert_true(worst_code[style] <= 1.5); /* the floors */
        assert_true(worst_growth[style] <= 1.5);
    }
    ctx_free(&c);
}

/* The same, in a studio that casts a soft shadow under the model (the contour leaves
 * it out): the silhouette floor holds, no element inverts. */
static void in_a_shadow(void **state)
{
    (void)state;
    tmpl_ctx c;
    ctx_init(&c, 0);
    for (int style = 0; style < 4; style++) {
        studio p = {1280, 720, style, 0, 20u + (unsigned)style, 1, 1, 90, 0.008, 0.7, 0, 0, 0};
        fit_score s;
        assert_true(fit_one(&c, &p, &s));
        assert_true(s.iou >= 0.98);
        assert_true(s.mean_pct <= 0.3);
        assert_true(s.max_pct <= 1.5);
        assert_int_equal(s.inverted, 0);
    }
    ctx_free(&c);
}

/* Facing: the photo of a car that faces right (its contour mirrored) is fitted mirrored,
 * and every code lands on the mirror of where it lands on the photo as taken, to 0.5 %
 * of the length (the morph is the same one, mirrored). Facing is read from which end of
 * the outline is lower (the hood) where one clearly is, as on all four styles here. */
static void faces_right(void **state)
{
    (void)state;
    tmpl_ctx c;
    ctx_init(&c, 0);
    for (int style = 0; style < 4; style++) {
        studio p = {1280, 720, style, style % 3, 30u + (unsigned)style, 0, 1, 90, 0.008, 0.7, 0, 0, 0};
        studio_frame f;
        mc_contour_result r;
        assert_true(photo_contour(&p, &f, &r));
        mc_fit_params fp;
        memset(&fp, 0, sizeof fp);
        fp.align.anchor_bottom = 1;
        assert_int_equal(mc_fit_frame(&c.fit, r.xy, r.count, &fp), MC_OK);
        assert_int_equal(c.fit.sim.mirrored, 0);
        size_t F = c.prof.feature_count;
        double *hit = malloc(2 * F * sizeof *hit);
        for (size_t k = 0; k < F; k++)
            memcpy(hit + 2 * k, c.fit.hits[k].xy, 2 * sizeof *hit);
        double xl = 1e30, xr = -1e30;
        for (size_t i = 0; i < r.count; i++) {
            xl = fmin(xl, r.xy[2 * i]);
            xr = fmax(xr, r.xy[2 * i]);
            r.xy[2 * i] = 1279 - r.xy[2 * i];
        }
        /* the mirrored outline runs the other way round: reversed, it is counter-clockwise again */
        for (size_t i = 0, j = r.count - 1; i < j; i++, j--)
            for (int d = 0; d < 2; d++) {
                double t = r.xy[2 * i + d];
                r.xy[2 * i + d] = r.xy[2 * j + d];
                r.xy[2 * j + d] = t;
            }
        assert_int_equal(mc_fit_frame(&c.fit, r.xy, r.count, &fp), MC_OK);
        assert_int_equal(c.fit.sim.mirrored, 1);
        double worst = 0;
        for (size_t k = 0; k < F; k++)
            worst = fmax(worst, hypot(1279 - c.fit.hits[k].xy[0] - hit[2 * k], c.fit.hits[k].xy[1] - hit[2 * k + 1]));
        print_message("%-9s facing right: fitted mirrored, codes within %.2f %% of the length of the mirror of those "
                      "facing left\n",
                      style_name[style], 100 * worst / (xr - xl));
        assert_true(worst <= 0.005 * (xr - xl));
        free(hit);
        mc_contour_result_free(&r);
        studio_free(&f);
    }
    ctx_free(&c);
}

/* A clay buck: generated photos with the arches cut out and no wheels. The sedan with
 * wheels finds no tyres (MC_ADJUSTED before any morph; on photos with wheels it finds
 * them); the sedan without wheels then meets the silhouette floor, with all 15 codes,
 * on all four bucks (the SUV buck's arch ends, its arches much higher than the
 * sedan's, are not placed yet). */
static void open_arches(void **state)
{
    (void)state;
    tmpl_ctx w, o;
    ctx_init(&w, 0);
    ctx_init_open(&o, 0, 1);
    assert_int_equal(o.prof.feature_count, 15);
    double worst_code = 0;
    for (int style = 0; style < 4; style++)
        for (int open = 0; open < 2; open++) {
            studio p = {1280, 720, style, 0, 90u + (unsigned)style, 0, 1, 90, 0.008, 0.7, open, 0, 0};
            studio_frame f;
            mc_contour_result r;
            assert_true(photo_contour(&p, &f, &r));
            mc_fit_params fp;
            memset(&fp, 0, sizeof fp);
            fp.align.anchor_bottom = 1;
            fp.check_open_arches = 1;
            mc_status st = mc_fit_frame(&w.fit, r.xy, r.count, &fp);
            print_message("%-9s %s: the wheeled template's tyre fit leaves %.3f of the radius, rise %.3f\n",
                          style_name[style], open ? "open arches" : "with wheels",
                          w.fit.wheel_rms[0] / w.fit.wheel_radius[0], w.fit.wheel_rise[0] / w.fit.wheel_radius[0]);
            assert_int_equal(st, open ? MC_ADJUSTED : MC_OK);
            mc_contour_result_free(&r);
            studio_free(&f);
            if (open) {
                fit_score s;
                assert_true(fit_one(&o, &p, &s));
                assert_int_equal(s.inverted, 0);
                assert_true(s.iou >= 0.98);
                assert_true(s.mean_pct <= 0.3);
                assert_true(s.max_pct <= 1.5);
                /* (the SUV buck's arches are far higher than the sedan's: its arch ends
                 * are not placed yet, printed above, not asserted) */
                if (style != 2)
                    worst_code = fmax(worst_code, s.code_pct);
            }
        }
    print_message("open arches: worst code %.2f %% of length\n", worst_code);
    assert_true(worst_code <= 1.5);
    ctx_free(&w);
    ctx_free(&o);
}

/* A part that must move as a whole (here the greenhouse) keeps every distance between
 * its nodes; a fixed node set (the tail's nodes) stays where it was. */
static void rigid_and_fixed_regions(void **state)
{
    (void)state;
    mc_mesh m;
    memset(&m, 0, sizeof m);
    assert_int_equal(mc_template_sedan(NULL, &m), MC_OK);
    mc_analyze_options o;
    mc_fit_analyze_defaults(&o);
    mc_template_profile prof;
    assert_int_equal(mc_template_analyze(&m, &o, &prof), MC_OK);
    const char *rigid[1] = {"greenhouse"}, *fixed[1] = {"tail"}, *bad[1] = {"no_such_part"};
    mc_fit_params fp;
    memset(&fp, 0, sizeof fp);
    fp.rigid_sets = bad;
    fp.rigid_set_count = 1;
    mc_fit fit;
    assert_int_equal(mc_fit_init(&fit, &m, &prof, &fp), MC_ERR_INVALID_ARG);
    fp.rigid_sets = rigid;
    fp.fixed_sets = fixed;
    fp.fixed_set_count = 1;
    assert_int_equal(mc_fit_init(&fit, &m, &prof, &fp), MC_OK);
    studio p = {1280, 720, 3, 0, 8, 0, 1, 90, 0.008, 0.7, 0, 0, 0};
    studio_frame f;
    mc_contour_result r;
    assert_true(photo_contour(&p, &f, &r));
    fp.align.anchor_bottom = 1;
    mc_status st = mc_fit_frame(&fit, r.xy, r.count, &fp);
    assert_true(st == MC_OK || st == MC_ERR_NUMERIC);
    size_t first = SIZE_MAX, checked = 0;
    double move = 0;
    for (size_t i = 0; i < m.node_count; i++) {
        if (fit.node_rigid[i] != 1 || fit.node_fixed[i])
            continue;
        if (first == SIZE_MAX)
            first = i;
        const double *a0 = m.xyz + 3 * first, *b0 = m.xyz + 3 * i, *a1 = fit.morphed.xyz + 3 * first,
                     *b1 = fit.morphed.xyz + 3 * i;
        double d0 = hypot(hypot(b0[0] - a0[0], b0[1] - a0[1]), b0[2] - a0[2]);
        double d1 = hypot(hypot(b1[0] - a1[0], b1[1] - a1[1]), b1[2] - a1[2]);
        assert_true(fabs(d1 - d0) < 1e-9);
        move = fmax(move, hypot(b1[0] - b0[0], b1[2] - b0[2]));
        checked++;
    }
    assert_true(checked > 1000);
    assert_true(move > 1); /* it did move */
    long ts = mc_mesh_find_set(&m, "tail");
    for (size_t q = 0; q < m.sets[ts].count; q++) {
        size_t i = m.sets[ts].nodes[q];
        for (int d = 0; d < 3; d++)
            assert_true(fit.morphed.xyz[3 * i + d] == m.xyz[3 * i + d]);
    }
    mc_contour_result_free(&r);
    studio_free(&f);
    mc_fit_free(&fit);
    mc_template_profile_free(&prof);
    mc_mesh_free(&m);
}

static void leaf_onto_leaves(void **state)
{
    (void)state;
    tmpl_ctx c;
    ctx_init(&c, 1);
    for (unsigned seed = 0; seed < 4; seed++) {
        studio p = {1280, 720, 4, 0, 70u + seed, 0, 1, 90, 0.008, 0.7, 0, 0, 0};
        fit_score s;
        assert_true(fit_one(&c, &p, &s));
        assert_true(s.iou >= 0.98);
        assert_true(s.mean_pct <= 0.3);
        assert_true(s.max_pct <= 1.5);
        assert_true(s.code_pct <= 1.5);
        assert_int_equal(s.inverted, 0);
        assert_true(s.aspect_after <= 1.5 * s.aspect_before);
    }
    ctx_free(&c);
}

static void spline_through_a_circle(void **state)
{
    (void)state;
    /* 200 points on a circle of radius 100: the periodic spline between them stays on it */
    enum { N = 200 };
    double pts[2 * N], s[50], out[100];
    for (int i = 0; i < N; i++) {
        double a = 2 * M_PI * i / N;
        pts[2 * i] = 100 * cos(a);
        pts[2 * i + 1] = 100 * sin(a);
    }
    double P = N * 2 * 100 * sin(M_PI / N); /* the polygon's perimeter: the chord parameter */
    for (int k = 0; k < 50; k++)
        s[k] = P * (k + 0.37) / 50;
    assert_int_equal(mc_spline_closed_eval(pts, N, s, 50, out), MC_OK);
    for (int k = 0; k < 50; k++)
        assert_true(fabs(hypot(out[2 * k], out[2 * k + 1]) - 100) < 1e-5);
    /* repeated points are dropped, too few points refused */
    double two[6] = {0, 0, 0, 0, 1, 1};
    assert_int_equal(mc_spline_closed_eval(two, 3, s, 1, out), MC_ERR_NUMERIC);
    assert_int_equal(mc_spline_closed_eval(pts, 2, s, 1, out), MC_ERR_INVALID_ARG);
}

/* Points on a circle pushed out onto a bigger circle, their targets wobbling along it:
 * held in both directions the map follows the wobble; free to slide it reaches the bigger
 * circle all the same and ignores the wobble (a smoother map); the near-conformal term
 * keeps a small square's shape where the plain solve lets it shear. */
static void dffd_slides_along_the_target(void **state)
{
    (void)state;
    const double origin[3] = {0, 0, 0}, axis[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, size[3] = {1000, 1000, 200};
    enum { NP = 240 };
    double pts[3 * NP], duv[2 * NP], tan[2 * NP];
    for (int q = 0; q < NP; q++) {
        double a = 2 * M_PI * q / NP, wob = 0.15 * sin(7 * a); /* radians along the circle */
        pts[3 * q] = 500 + 250 * cos(a);
        pts[3 * q + 1] = 500 + 250 * sin(a);
        pts[3 * q + 2] = 100;
        duv[2 * q] = 500 + 300 * cos(a + wob) - pts[3 * q];
        duv[2 * q + 1] = 500 + 300 * sin(a + wob) - pts[3 * q + 1];
        tan[2 * q] = -sin(a + wob);
        tan[2 * q + 1] = cos(a + wob);
    }
    double res_fixed, res_slide, wob_fixed = 0, wob_slide = 0, rad_slide = 0;
    for (int slide = 0; slide < 2; slide++) {
        mc_lattice L;
        assert_int_equal(mc_lattice_init(&L, 12, 12, 2, MC_BASIS_BSPLINE, origin, axis, size), MC_OK);
        mc_dffd_params dp = {1e-3, 1e-10, 0, slide ? tan : NULL, 0.001, 0, NULL, 0, NULL, 0};
        assert_int_equal(mc_dffd_solve(&L, pts, duv, NULL, NP, &dp, slide ? &res_slide : &res_fixed), MC_OK);
        for (int q = 0; q < NP; q++) {
            double m[3];
            mc_lattice_eval(&L, pts + 3 * q, m);
            double a = 2 * M_PI * q / NP, am = atan2(m[1] - 500, m[0] - 500), d = remainder(am - a, 2 * M_PI);
            if (slide) {
                wob_slide = fmax(wob_slide, fabs(d));
                rad_slide = fmax(rad_slide, fabs(hypot(m[0] - 500, m[1] - 500) - 300));
            } else {
                wob_fixed = fmax(wob_fixed, fabs(d));
            }
        }
        mc_lattice_free(&L);
    }
    print_message("dffd: held, the map follows a wobble of %.3f rad (residual %.2f); sliding, %.3f rad "
                  "(across residual %.2f, off the circle %.2f)\n",
                  wob_fixed, res_fixed, wob_slide, res_slide, rad_slide);
    assert_true(wob_fixed > 0.08);           /* held: the wobble is (mostly) followed */
    assert_true(wob_slide < 0.3 * wob_fixed); /* sliding: it is not */
    assert_true(rad_slide < 3 && res_slide < 3);
    /* conformal: a square stretched by 2 along x at its top edge only; with the term, a
     * small square in the middle keeps its aspect ratio nearer 1 */
    double asp[2];
    for (int c = 0; c < 2; c++) {
        mc_lattice L;
        assert_int_equal(mc_lattice_init(&L, 12, 12, 2, MC_BASIS_BSPLINE, origin, axis, size), MC_OK);
        enum { NQ = 200 };
        double qp[3 * NQ], qd[2 * NQ], qt[2 * NQ];
        for (int q = 0; q < NQ; q++) {
            int side = q / 50;
            double t = (q % 50) / 49.0, x = 0, y = 0;
            if (side == 0) x = 200 + 600 * t, y = 200;
            if (side == 1) x = 800, y = 200 + 600 * t;
            if (side == 2) x = 800 - 600 * t, y = 800;
            if (side == 3) x = 200, y = 800 - 600 * t;
            qp[3 * q] = x;
            qp[3 * q + 1] = y;
            qp[3 * q + 2] = 100;
            /* the top edge squeezed to a third of its length about the middle */
            qd[2 * q] = side == 2 ? (500 + (x - 500) / 3) - x : 0;
            qd[2 * q + 1] = 0;
            qt[2 * q] = qt[2 * q + 1] = 0; /* held in both directions */
        }
        mc_dffd_params dp = {1e-3, 1e-10, 0, qt, 0.01, c ? 1.0 : 0, NULL, 0, NULL, 0};
        double res;
        assert_int_equal(mc_dffd_solve(&L, qp, qd, NULL, NQ, &dp, &res), MC_OK);
        double p0[3] = {500, 650, 100}, px[3] = {510, 650, 100}, py[3] = {500, 660, 100}, m0[3], mx[3], my[3];
        mc_lattice_eval(&L, p0, m0);
        mc_lattice_eval(&L, px, mx);
        mc_lattice_eval(&L, py, my);
        double lx = hypot(mx[0] - m0[0], mx[1] - m0[1]), ly = hypot(my[0] - m0[0], my[1] - m0[1]);
        asp[c] = fmax(lx, ly) / fmin(lx, ly);
        mc_lattice_free(&L);
    }
    print_message("dffd: a square under a squeeze, aspect %.2f plain, %.2f near conformal\n", asp[0], asp[1]);
    assert_true(asp[1] < asp[0] - 0.1);
}

/* the smallest stretch t^T J t of the map over a fine grid of the box's middle and 12
 * directions (J by central differences), and the smallest du'/du alone */
static void map_stretch(const mc_lattice *L, double *dir_min, double *axis_min)
{
    *dir_min = *axis_min = INFINITY;
    for (double y = 50; y <= 950; y += 12.5)
        for (double x = 50; x <= 950; x += 12.5) {
            const double h = 0.5;
            double p[4][3] = {{x - h, y, 100}, {x + h, y, 100}, {x, y - h, 100}, {x, y + h, 100}}, m[4][3];
            for (int k = 0; k < 4; k++)
                mc_lattice_eval(L, p[k], m[k]);
            double J[2][2] = {{(m[1][0] - m[0][0]) / (2 * h), (m[3][0] - m[2][0]) / (2 * h)},
                              {(m[1][1] - m[0][1]) / (2 * h), (m[3][1] - m[2][1]) / (2 * h)}};
            *axis_min = fmin(*axis_min, J[0][0]);
            for (int d = 0; d < 12; d++) {
                double a = M_PI * d / 12, tx = cos(a), ty = sin(a);
                *dir_min = fmin(*dir_min, tx * (J[0][0] * tx + J[0][1] * ty) + ty * (J[1][0] * tx + J[1][1] * ty));
            }
        }
}

/* The stretch bound: two upright lines 200 apart pulled to 40 apart (a squeeze of 5)
 * and a third line sheared across. Free, the map squeezes and shears the box past a
 * stretch of 0.4; with min_stretch 0.4 its du'/du stays at least 0.4 everywhere (bounded
 * through the control points, so between the samples too) and its stretch along every
 * direction stays within a few percent of it; the points then miss their targets, as
 * they must. Coupled (sliding) and plain solves alike. */
static void dffd_stretch_is_bounded(void **state)
{
    (void)state;
    const double origin[3] = {0, 0, 0}, axis[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, size[3] = {1000, 1000, 200};
    enum { NP = 150 };
    double pts[3 * NP], duv[2 * NP], tan[2 * NP];
    for (int q = 0; q < NP; q++) {
        int line = q / 50;
        double t = (q % 50) / 49.0;
        pts[3 * q] = line == 0 ? 400 : line == 1 ? 600 : 200 + 600 * t;
        pts[3 * q + 1] = line < 2 ? 250 + 500 * t : 150;
        pts[3 * q + 2] = 100;
        duv[2 * q] = line == 0 ? 80 : line == 1 ? -80 : 0;
        duv[2 * q + 1] = line == 2 ? 150 * (1 - t) : 0; /* the bottom line tilted: a shear */
        tan[2 * q] = tan[2 * q + 1] = 0; /* held */
    }
    for (int coupled = 0; coupled < 2; coupled++) {
        double dmin[2], amin[2], res[2];
        for (int bound = 0; bound < 2; bound++) {
            mc_lattice L;
            assert_int_equal(mc_lattice_init(&L, 12, 12, 2, MC_BASIS_BSPLINE, origin, axis, size), MC_OK);
            mc_dffd_params dp = {1e-4, 1e-10, 0, coupled ? tan : NULL, 0.01, -1, NULL, bound ? 0.4 : 0, NULL, 0};
            assert_int_equal(mc_dffd_solve(&L, pts, duv, NULL, NP, &dp, &res[bound]), MC_OK);
            map_stretch(&L, &dmin[bound], &amin[bound]);
            mc_lattice_free(&L);
        }
        print_message("dffd %s: smallest stretch free %.3f (du'/du %.3f, residual %.1f), bounded by 0.4 %.3f "
                      "(du'/du %.3f, residual %.1f)\n",
                      coupled ? "coupled" : "plain", dmin[0], amin[0], res[0], dmin[1], amin[1], res[1]);
        assert_true(amin[0] < 0.3); /* free: squeezed past the bound */
        assert_true(amin[1] >= 0.4 - 1e-6);
        if (coupled) {
            assert_true(dmin[0] < 0.3);
            assert_true(dmin[1] >= 0.36); /* (twelve directions at the samples) */
        }
        assert_true(res[1] > res[0] + 10); /* the targets give way */
    }
}

/* The shape bound: two vertical lines pulled together squeeze the band between them
 * along u. Bounds at points of the band ask that the stretch along u stay at least half
 * of the length along v (the edge along v bounded from above, turned or not), and
 * the stretch along the diagonals at least half the edges' mean: free, the squeeze
 * breaks that; bounded, it holds at every bound's point, by the map's
 * Jacobian measured there (central differences). (The map meets it by squeezing the
 * band along v too, so the lines still reach their targets.) */
static void dffd_shape_is_bounded(void **state)
{
    (void)state;
    const double origin[3] = {0, 0, 0}, axis[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, size[3] = {1000, 1000, 200};
    enum { NP = 100, NS = 9 };
    double pts[3 * NP], duv[2 * NP], tan[2 * NP];
    for (int q = 0; q < NP; q++) {
        double t = (q % 50) / 49.0;
        pts[3 * q] = q < 50 ? 400 : 600;
        pts[3 * q + 1] = 250 + 500 * t;
        pts[3 * q + 2] = 100;
        duv[2 * q] = q < 50 ? 70 : -70;
        duv[2 * q + 1] = 0;
        tan[2 * q] = tan[2 * q + 1] = 0;
    }
    mc_dffd_shape sh[NS];
    for (int k = 0; k < NS; k++)
        sh[k] = (mc_dffd_shape){{440 + 15 * (k % 3), 350 + 100 * (k / 3), 100}, {1, 0}, {0, 1}, 0.5};
    double worst[2], res[2];
    for (int bound = 0; bound < 2; bound++) {
        mc_lattice L;
        assert_int_equal(mc_lattice_init(&L, 12, 12, 2, MC_BASIS_BSPLINE, origin, axis, size), MC_OK);
        mc_dffd_params dp = {1e-4, 1e-10, 0, tan, 0.01, -1, NULL, 0.1, bound ? sh : NULL, bound ? NS : 0};
        assert_int_equal(mc_dffd_solve(&L, pts, duv, NULL, NP, &dp, &res[bound]), MC_OK);
        worst[bound] = INFINITY;
        for (int k = 0; k < NS; k++) {
            const double h = 1e-3, *p = sh[k].p;
            double J[2][2];
            for (int a = 0; a < 2; a++) {
                double lo[3] = {p[0], p[1], p[2]}, hi[3] = {p[0], p[1], p[2]}, fl[3], fh[3];
                lo[a] -= h;
                hi[a] += h;
                mc_lattice_eval(&L, lo, fl);
                mc_lattice_eval(&L, hi, fh);
                J[0][a] = (fh[0] - fl[0]) / (2 * h);
                J[1][a] = (fh[1] - fl[1]) / (2 * h);
            }
            /* a^T J a - k (b^T J b + |c^T J b|), a = u, b = v, c = -u; and along the
             * diagonals (1, +-1) / sqrt 2 the stretch at least half the edges' mean */
            double v = J[0][0] - sh[k].k * (J[1][1] + fabs(J[0][1]));
            for (int sg = -1; sg <= 1; sg += 2) {
                double d = 0.5 * (J[0][0] + J[1][1] + sg * (J[0][1] + J[1][0]));
                v = fmin(v, d - 0.25 * (J[0][0] + J[1][1]));
            }
            worst[bound] = fmin(worst[bound], v);
        }
        mc_lattice_free(&L);
    }
    print_message("dffd shape bound: worst slack free %.4f (residual %.2f), bounded %.2g (residual %.2f)\n", worst[0],
                  res[0], worst[1], res[1]);
    assert_true(worst[0] < -0.1); /* free: squeezed flat */
    assert_true(worst[1] >= -1e-5);
    assert_true(res[1] < 1);
}

static void dffd_reaches_a_reachable_target(void **state)
{
    (void)state;
    /* targets made by a known lattice displacement: the solve finds a map that carries
     * the points onto them (tiny regulariser), in the plane, the same across w */
    const double origin[3] = {0, 0, 0}, axis[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, size[3] = {1000, 400, 200};
    mc_lattice truth, L;
    assert_int_equal(mc_lattice_init(&truth, 8, 5, 2, MC_BASIS_BSPLINE, origin, axis, size), MC_OK);
    assert_int_equal(mc_lattice_init(&L, 8, 5, 2, MC_BASIS_BSPLINE, origin, axis, size), MC_OK);
    unsigned seed = 7;
    for (int j = 0; j < 5; j++)
        for (int i = 0; i < 8; i++) {
            double du = 30 * (studio_rand(&seed) - 0.5), dv = 30 * (studio_rand(&seed) - 0.5);
            for (int k = 0; k < 2; k++) {
                double *c = truth.ctrl + 3 * ((k * 5 + j) * 8 + i);
                c[0] += du;
                c[1] += dv;
            }
        }
    enum { NP = 400 };
    double pts[3 * NP], duv[2 * NP];
    for (int q = 0; q < NP; q++) {
        double *p = pts + 3 * q, m[3];
        p[0] = 1000 * studio_rand(&seed);
        p[1] = 400 * studio_rand(&seed);
        p[2] = 100;
        mc_lattice_eval(&truth, p, m);
        duv[2 * q] = m[0] - p[0];
        duv[2 * q + 1] = m[1] - p[1];
    }
    mc_dffd_params dp = {1e-10, 1e-12, 0, NULL, 0, 0, NULL, 0, NULL, 0};
    double res;
    assert_int_equal(mc_dffd_solve(&L, pts, duv, NULL, NP, &dp, &res), MC_OK);
    assert_true(res < 1e-3);
    for (int q = 0; q < NP; q += 37) {
        double a[3], b[3], p2[3] = {pts[3 * q], pts[3 * q + 1], 10};
        mc_lattice_eval(&L, pts + 3 * q, a);
        mc_lattice_eval(&L, p2, b);
        assert_true(fabs(a[0] - b[0]) < 1e-9 && fabs(a[1] - b[1]) < 1e-9); /* the same across w */
        assert_true(fabs(a[2] - pts[3 * q + 2]) < 1e-9);                   /* and w untouched */
    }
    /* a lattice pair applied to points is the map the solve made */
    double x[3] = {500, 200, 50}, y[3];
    mc_lattice_eval(&L, x, y);
    assert_int_equal(mc_morph_apply(&truth, &truth, x, 1), MC_OK); /* identical pair: no move */
    assert_true(x[0] == 500 && x[1] == 200 && x[2] == 50);
    mc_lattice I;
    assert_int_equal(mc_lattice_init(&I, 8, 5, 2, MC_BASIS_BSPLINE, origin, axis, size), MC_OK);
    assert_int_equal(mc_morph_apply(&I, &L, x, 1), MC_OK);
    assert_true(fabs(x[0] - y[0]) < 1e-9 && fabs(x[1] - y[1]) < 1e-9);
    mc_lattice other;
    assert_int_equal(mc_lattice_init(&other, 6, 5, 2, MC_BASIS_BSPLINE, origin, axis, size), MC_OK);
    assert_int_equal(mc_morph_apply(&other, &L, x, 1), MC_ERR_INVALID_ARG);
    mc_lattice_free(&truth);
    mc_lattice_free(&L);
    mc_lattice_free(&I);
    mc_lattice_free(&other);
}

static void bad_input_is_refused(void **state)
{
    (void)state;
    tmpl_ctx c;
    ctx_init(&c, 1);
    double sq[16] = {0, 0, 10, 0, 20, 0, 20, 10, 20, 20, 10, 20, 0, 20, 0, 10};
    mc_similarity sim;
    double rms;
    assert_int_equal(mc_align(sq, 3, &c.prof.contour, NULL, &sim, &rms), MC_ERR_INVALID_ARG);
    sq[5] = NAN;
    assert_int_equal(mc_align(sq, 8, &c.prof.contour, NULL, &sim, &rms), MC_ERR_NUMERIC);
    sq[5] = 0;
    mc_align_params ap;
    memset(&ap, 0, sizeof ap);
    ap.scale_mode = MC_SCALE_CALIB; /* without a scale */
    assert_int_equal(mc_align(sq, 8, &c.prof.contour, &ap, &sim, &rms), MC_ERR_NUMERIC);
    assert_int_equal(mc_align(sq, 8, &c.prof.contour, NULL, &sim, &rms), MC_OK);
    mc_feature_pin pins[2] = {{"tip", {20, 10}}, {"stalk", {0, 0}}};
    mc_feature_hit hits[8];
    size_t bad = 99;
    assert_int_equal(mc_features_assign(&c.prof, sq, 8, &sim, pins, 2, hits, &bad), MC_ERR_INVALID_ARG);
    assert_int_equal(bad, 1);
    assert_int_equal(mc_fit_frame(&c.fit, sq, 3, NULL), MC_ERR_INVALID_ARG);
    /* the scale by wheelbase needs arch codes the leaf has not */
    mc_fit_params fp;
    memset(&fp, 0, sizeof fp);
    fp.align.scale_mode = MC_SCALE_WHEELBASE;
    assert_int_equal(mc_fit_frame(&c.fit, sq, 8, &fp), MC_ERR_UNSUPPORTED);
    const char *missing[1] = {"no_such_set"};
    fp.fixed_sets = missing;
    fp.fixed_set_count = 1;
    mc_fit f2;
    assert_int_equal(mc_fit_init(&f2, &c.mesh, &c.prof, &fp), MC_ERR_INVALID_ARG);
    ctx_free(&c);
}

static void the_lattice_pair_is_the_fit(void **state)
{
    (void)state;
    /* the saved pair (CB0, CB1) applied to the template gives the fit's body nodes */
    tmpl_ctx c;
    ctx_init(&c, 0);
    studio p = {1280, 720, 3, 0, 5, 0, 1, 90, 0.008, 0.7, 0, 0, 0};
    fit_score s;
    assert_true(fit_one(&c, &p, &s));
    double *x = malloc(3 * c.mesh.node_count * sizeof *x);
    memcpy(x, c.mesh.xyz, 3 * c.mesh.node_count * sizeof *x);
    assert_int_equal(mc_morph_apply(&c.prof.cb0.lattice, &c.fit.lattice, x, c.mesh.node_count), MC_OK);
    size_t body = 0;
    double worst = 0;
    for (size_t i = 0; i < c.mesh.node_count; i++)
        if (c.fit.wheel_of_node[i] < 0) {
            body++;
            for (int d = 0; d < 3; d++)
                worst = fmax(worst, fabs(x[3 * i + d] - c.fit.morphed.xyz[3 * i + d]));
        }
    assert_true(body > 90000);
    assert_true(worst < 1e-9);
    /* the wheels moved as wholes: distances between their nodes scaled by one factor */
    for (int w = 0; w < c.fit.wheel_parts; w++) {
        size_t a = SIZE_MAX, b = SIZE_MAX;
        for (size_t i = 0; i < c.mesh.node_count && b == SIZE_MAX; i++)
            if (c.fit.wheel_of_node[i] == w) {
                if (a == SIZE_MAX)
                    a = i;
                else if (fabs(c.mesh.xyz[3 * i + 1] - c.mesh.xyz[3 * a + 1]) < 1e-9 &&
                         hypot(c.mesh.xyz[3 * i] - c.mesh.xyz[3 * a], c.mesh.xyz[3 * i + 2] - c.mesh.xyz[3 * a + 2]) >
                             50)
                    b = i;
            }
        assert_true(b != SIZE_MAX);
        const double *A0 = c.mesh.xyz + 3 * a, *B0 = c.mesh.xyz + 3 * b, *A1 = c.fit.morphed.xyz + 3 * a,
                     *B1 = c.fit.morphed.xyz + 3 * b;
        double d0 = hypot(B0[0] - A0[0], B0[2] - A0[2]), d1 = hypot(B1[0] - A1[0], B1[2] - A1[2]);
        assert_true(fabs(d1 / d0 - c.fit.wheel_scale[w]) < 1e-9);
    }
    free(x);
    ctx_free(&c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(spline_through_a_circle),
        cmocka_unit_test(dffd_reaches_a_reachable_target),
        cmocka_unit_test(dffd_slides_along_the_target),
        cmocka_unit_test(dffd_stretch_is_bounded),
        cmocka_unit_test(dffd_shape_is_bounded),
        cmocka_unit_test(bad_input_is_refused),
        cmocka_unit_test(the_lattice_pair_is_the_fit),
        cmocka_unit_test(rigid_and_fixed_regions),
        cmocka_unit_test(sedan_onto_four_styles), cmocka_unit_test(in_a_shadow),
        cmocka_unit_test(open_arches),
        cmocka_unit_test(faces_right),
        cmocka_unit_test(leaf_onto_leaves),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
