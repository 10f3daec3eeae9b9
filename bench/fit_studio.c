/* Fits a template to generated studio frames and draws what happened: the photo, the
 * image contour (green), the morphed model's silhouette (red), CB1 (orange) and the
 * feature points (blue); prints the scores' inputs. For looking, and for docs/.
 * usage: fit_studio STYLE(0..4) COLOUR(0..2) SEED OUT.png [shadow] */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "common_studio.h"
#include "draw.h"
#include "mc/morph.h"
#include "mc/templates.h"

int main(int argc, char **argv)
{
    if (argc < 5) {
        fprintf(stderr, "usage: fit_studio STYLE COLOUR SEED OUT.png [shadow]\n");
        return 2;
    }
    int style = atoi(argv[1]), colour = atoi(argv[2]);
    unsigned seed = (unsigned)atoi(argv[3]);
    studio p = {1280, 720, style, colour, seed, argc > 5, 1, 90, 0.008, 0.7, 0, 0, 0};
    p.open_arches = strchr(argv[1], 'o') != NULL;
    studio_frame f;
    if (!studio_render(&p, &f))
        return 1;
    mc_mesh m;
    memset(&m, 0, sizeof m);
    if (style == 4 ? mc_template_leaf(NULL, &m) : mc_template_sedan(NULL, &m))
        return 1;
    mc_analyze_options o;
    mc_fit_analyze_defaults(&o);
    mc_template_profile prof;
    if (mc_template_analyze(&m, &o, &prof))
        return 1;
    mc_fit fit;
    if (mc_fit_init(&fit, &m, &prof, NULL))
        return 1;
    mc_plane ch[3];
    for (int k = 0; k < 3; k++)
        ch[k] = (mc_plane){p.w, p.h, (size_t)p.w, f.rgb + (size_t)k * p.w * p.h};
    mc_contour_result r;
    if (mc_contour_find(ch, 3, NULL, NULL, NULL, &r))
        return 1;
    mc_fit_params fp;
    memset(&fp, 0, sizeof fp);
    fp.align.anchor_bottom = style != 4;
    if (style == 4) {
        fp.align.rotate = 1;
        fp.align.max_rotation_deg = 180;
    }
    mc_status st = mc_fit_frame(&fit, r.xy, r.count, &fp);
    printf("fit: %s, scale %.4f mm/px, rotation %.3f deg, mirrored %d, rms %.2f, residual %.2f, inverted %d\n",
           mc_status_str(st), fit.sim.scale, fit.sim.rotation_deg, fit.sim.mirrored, fit.align_rms, fit.residual,
           fit.inverted);
    for (int w = 0; w < fit.wheel_parts; w++)
        printf("  wheel %d: %d outline points, rms %.3f of its radius, scale %.3f\n", w, fit.wheel_points[w],
               fit.wheel_rms[w] / fit.wheel_radius[w], fit.wheel_scale[w]);
    for (size_t k = 0; k < prof.cb0.segment_count; k++)
        printf("  segment %-18s before mean %7.2f max %7.2f  after mean %6.2f max %6.2f  hit conf %.2f\n",
               prof.features[k].name, fit.dev[k].before_mean, fit.dev[k].before_max, fit.dev[k].after_mean,
               fit.dev[k].after_max, fit.hits[k].confidence);
    const mc_quality_summary *qa = fit.q_after, *qb = fit.q_before;
    for (size_t k = 0; k <= m.part_count; k++)
        if (qa[k].max_aspect > 1.2 * qb[k].max_aspect || qa[k].inverted)
            printf("  part %-14s aspect %.2f -> %.2f, min angle %.1f -> %.1f, inverted %zu\n",
                   k < m.part_count ? m.parts[k].name : "all", qb[k].max_aspect, qa[k].max_aspect, qb[k].min_angle_deg,
                   qa[k].min_angle_deg, qa[k].inverted);
    double truth[15][2];
    studio_codes(&p, &f, truth);
    for (size_t k = 0; k < prof.feature_count && style != 4; k++)
        for (int c = 0; c < MC_SEDAN_CODE_COUNT; c++)
            if (!strcmp(mc_sedan_codes[c], prof.features[k].name))
                printf("  code %-18s hit (%7.1f, %6.1f) truth (%7.1f, %6.1f) off %.1f px\n", prof.features[k].name,
                       fit.hits[k].xy[0], fit.hits[k].xy[1], truth[c][0], truth[c][1],
                       hypot(fit.hits[k].xy[0] - truth[c][0], fit.hits[k].xy[1] - truth[c][1]));
    if (style == 4)
        for (size_t k = 0; k < prof.feature_count; k++) {
            const double *t = !strcmp(prof.features[k].name, "tip") ? f.body + 400 : f.body;
            printf("  code %-18s hit (%7.1f, %6.1f) truth (%7.1f, %6.1f)\n", prof.features[k].name, fit.hits[k].xy[0],
                   fit.hits[k].xy[1], t[0], t[1]);
        }
    const float *pl[3] = {ch[0].data, ch[1].data, ch[2].data};
    mc_canvas *cv = mc_canvas_from_planes(pl, 3, p.w, p.h, (size_t)p.w);
    mc_canvas_polyline(cv, r.xy, r.count, 1, (mc_rgb){20, 230, 60}, 1);
    double lo[3], hi[3];
    mc_mesh_bounds(&m, lo, hi);
    mc_contour_options co = {0, 0, style == 4 ? 0 : 0.006 * fmax(hi[0] - lo[0], fmax(hi[1] - lo[1], hi[2] - lo[2]))};
    mc_polygon sil;
    if (!mc_contour_outer(&fit.morphed, &prof.view, &co, &sil, NULL)) {
        double *px = malloc(2 * sil.count * sizeof *px);
        for (size_t i = 0; i < sil.count; i++)
            mc_similarity_invert(&fit.sim, sil.uv + 2 * i, px + 2 * i);
        mc_canvas_polyline(cv, px, sil.count, 1, (mc_rgb){230, 30, 30}, 1);
        free(px);
        mc_polygon_free(&sil);
    }
    for (size_t q = 0; q < prof.cb0.polygon.count; q++) {
        double xy[2];
        mc_similarity_invert(&fit.sim, fit.cb1 + 2 * q, xy);
        mc_canvas_circle(cv, xy[0], xy[1], 1.5, (mc_rgb){255, 150, 0}, 1);
    }
    for (size_t k = 0; k < prof.feature_count; k++) {
        mc_canvas_circle(cv, fit.hits[k].xy[0], fit.hits[k].xy[1], 4, (mc_rgb){30, 60, 230}, 1);
        mc_canvas_text(cv, fit.hits[k].xy[0] + 5, fit.hits[k].xy[1] - 5, prof.features[k].name, 0.4,
                       (mc_rgb){30, 60, 230});
    }
    char msg[256];
    if (mc_canvas_save_png(cv, argv[4], msg, sizeof msg))
        fprintf(stderr, "%s\n", msg);
    mc_canvas_destroy(cv);
    mc_contour_result_free(&r);
    mc_fit_free(&fit);
    mc_template_profile_free(&prof);
    mc_mesh_free(&m);
    studio_free(&f);
    return 0;
}
