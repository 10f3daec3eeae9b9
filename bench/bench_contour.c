/* bench_contour: prints, for generated studio frames at 640x480, 1280x720 and
 * 1920x1080, the GVF time to convergence (fast multigrid; and ns per pixel per sweep of
 * its smoother and of the reference iteration), the snake time and the whole contour
 * time, next to the machine's memory bandwidth (a STREAM-like triad) and what one
 * smoother sweep must move at that bandwidth; then two harder studio frames (grey, a
 * highlight band and a contact shadow) and four scene frames. Figures, not a test.
 * usage: bench_contour [--overlays DIR]  (DIR: writes overlay PNGs of 1280x720 frames)
 * Depends on core, the app's image and draw adapters, and tests/common_studio.h. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "common_studio.h"
#include "segment.h"
#include "draw.h"

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* the whole contour of ch, best of 5 calls sharing one workspace as the live loop does:
 * its seconds, and that call's result in *keep (0 on a failure) */
static double best_of_5(const mc_plane ch[3], mc_contour_result *keep)
{
    mc_contour_workspace ws = {NULL, 0};
    mc_contour_result r;
    double best = 1e30;
    memset(keep, 0, sizeof *keep);
    for (int rep = 0; rep < 5; rep++) {
        double t0 = now();
        if (mc_contour_find_ws(ch, 3, NULL, NULL, NULL, &ws, &r)) {
            best = 0;
            break;
        }
        double t = now() - t0;
        if (t < best) {
            best = t;
            mc_contour_result_free(keep);
            *keep = r;
        } else
            mc_contour_result_free(&r);
    }
    mc_contour_workspace_free(&ws);
    return best;
}

static double bandwidth_gbs(void)
{
    size_t n = 32u << 20; /* 3 x 128 MiB of floats: far past the caches */
    float *a = malloc(n * sizeof *a), *b = malloc(n * sizeof *b), *c = malloc(n * sizeof *c);
    if (!a || !b || !c)
        return 0;
    for (size_t i = 0; i < n; i++) {
        a[i] = 1;
        b[i] = 2;
        c[i] = 0;
    }
    double best = 1e30;
    for (int r = 0; r < 5; r++) {
        double t0 = now();
#pragma omp parallel for schedule(static)
        for (long i = 0; i < (long)n; i++)
            c[i] = a[i] + 1.5f * b[i];
        double t = now() - t0;
        if (t < best)
            best = t;
    }
    double gb = 3.0 * n * sizeof(float) / best / 1e9;
    volatile float sink = c[n / 2];
    (void)sink;
    free(a);
    free(b);
    free(c);
    return gb;
}

int main(int argc, char **argv)
{
    const char *overlays = argc > 2 && !strcmp(argv[1], "--overlays") ? argv[2] : NULL;
    double bw = bandwidth_gbs();
    /* a red-black smoother sweep reads u, v, b, r_u, r_v and writes u, v: 28 bytes a pixel */
    printf("memory bandwidth (triad): %.1f GB/s; one GVF smoother sweep at that rate: %.2f ns/pixel\n", bw,
           28.0 / bw);
    const int sizes[3][2] = {{640, 480}, {1280, 720}, {1920, 1080}};
    printf("whole contour: best of 5 calls sharing one workspace, as the live loop does\n");
    printf("%-10s %9s %8s %10s %12s %9s %9s %9s %9s  %s\n", "frame", "work", "cycles", "GVF ms", "ns/px/sweep",
           "ref ns/px", "snake ms", "prep ms", "total ms", "accuracy mean/p95/max px");
    for (int s = 0; s < 3; s++) {
        int W = sizes[s][0], H = sizes[s][1];
        studio p = {W, H, 0, 0, 5, 0, 0, 90, 0.008, 0.7, 0, 0, 0};
        studio_frame f;
        if (!studio_render(&p, &f))
            return 1;
        mc_plane ch[3];
        for (int k = 0; k < 3; k++)
            ch[k] = (mc_plane){W, H, (size_t)W, f.rgb + (size_t)k * W * H};
        mc_contour_result keep;
        double best = best_of_5(ch, &keep);
        if (!(best > 0))
            return 1;
        studio_score sc = studio_compare(&f, keep.xy, keep.count);
        /* smoother cost per sweep: time one V-cycle-free sweep set on the working size */
        int w = W > H ? 640 : 640 * W / H, h = W > H ? 640 * H / W : 640;
        size_t n = (size_t)w * h;
        float *buf = malloc(sizeof(float) * 4 * n);
        float *gs = malloc(sizeof(float) * mc_gvf_scratch_size(w, h));
        mc_plane fp = {w, h, (size_t)w, buf}, u = {w, h, (size_t)w, buf + n}, v = {w, h, (size_t)w, buf + 2 * n},
                 tmpf = {w, h, (size_t)w, buf + 3 * n};
        mc_plane_resize(&ch[0], &fp);
        memcpy(tmpf.data, fp.data, sizeof(float) * n);
        mc_gvf_stats gst;
        mc_gvf_fast(&fp, 0.2, 5e-5, 30, &u, &v, gs, &gst); /* once to fault the pages in */
        mc_plane_resize(&ch[0], &fp);
        double t0 = now();
        mc_gvf_fast(&fp, 0.2, 5e-5, 30, &u, &v, gs, &gst);
        double tg = now() - t0;
        (void)tg;
        /* one smoother sweep (u and v, the fine grid), timed on its own: 60 sweeps less
         * none, best of 3 */
        double ns_sweep = 1e30;
        for (int rep = 0; rep < 3; rep++) {
            double tj[2];
            for (int k = 0; k < 2; k++) {
                mc_plane_resize(&ch[0], &fp);
                double t1 = now();
                mc_gvf_jacobi(&fp, 0.2, k ? 60 : 0, &u, &v, gs);
                tj[k] = now() - t1;
            }
            double ns = (tj[1] - tj[0]) / 60 / n * 1e9;
            if (ns < ns_sweep)
                ns_sweep = ns;
        }
        int done = 0;
        t0 = now();
        mc_gvf_reference(&tmpf, 0.2, 50, 0, &u, &v, &done);
        double ref_ns = (now() - t0) / done / n * 1e9;
        printf("%4dx%-5d %4dx%-4d %8d %10.2f %12.2f %9.2f %9.2f %9.2f %9.2f  %.3f / %.3f / %.3f\n", W, H, w, h,
               keep.gvf.cycles, keep.ms_gvf, ns_sweep, ref_ns, keep.ms_snake, keep.ms_prepare, best * 1e3, sc.mean,
               sc.p95, sc.max);
        free(buf);
        free(gs);
        mc_contour_result_free(&keep);
        studio_free(&f);
    }
    /* harder studio frames than the one above (a clay sedan, no band, no shadow: its snake
     * converges in some 30 steps): grey bodies with a shadow, a highlight band and a
     * contact shadow, where the snake runs longer and bridge_notches tries its bridges */
    printf("\nharder studio frames, 1280x720 (grey, shadow, highlight band, contact shadow): best of 5\n");
    printf("%-22s %8s %9s %9s %9s %9s %11s  %s\n", "frame", "GVF ms", "snake ms", "steps", "prep ms", "total ms",
           "polish+ ms", "accuracy mean/p95/max px");
    for (int t = 0; t < 2; t++) {
        static const char *const names[2] = {"hatchback, seed 1344", "coupe, seed 1183"};
        studio p = {1280, 720, t ? 3 : 1, 1, t ? 1183u : 1344u, 1, 1, 90, 0.008, 0.7, 0, 0, 1};
        studio_frame f;
        if (!studio_render(&p, &f))
            return 1;
        mc_plane ch[3];
        studio_planes(&f, 1280, 720, ch);
        mc_contour_result keep;
        double best = best_of_5(ch, &keep);
        if (!(best > 0))
            return 1;
        studio_score sc = studio_compare(&f, keep.xy, keep.count);
        printf("%-22s %8.2f %9.2f %9d %9.2f %9.2f %11.2f  %.3f / %.3f / %.3f\n", names[t], keep.ms_gvf, keep.ms_snake,
               keep.snake.iterations, keep.ms_prepare, best * 1e3, keep.ms_polish, sc.mean, sc.p95, sc.max);
        mc_contour_result_free(&keep);
        studio_free(&f);
    }
    /* a scene instead of a studio (a wall of panels over a kerb and asphalt): the whole
     * contour with the segmentation that auto chooses there (GrabCut) */
    printf("\nscene frames, 1280x720 (auto: the backdrop model's attempt, then GrabCut, then the contour)\n");
    printf("%-9s %12s %12s %10s  %s\n", "style", "GrabCut ms", "whole ms", "residual", "mean / p95 / max px");
    for (int st = 0; st < 4; st++) {
        static const char *const names[4] = {"sedan", "hatchback", "SUV", "coupe"};
        studio p = {1280, 720, st, 2, 52u + (unsigned)st, 1, 1, 90, 0.008, 0.7, 0, 1, 0};
        studio_frame f;
        if (!studio_render(&p, &f))
            return 1;
        mc_plane ch[3];
        studio_planes(&f, 1280, 720, ch);
        mc_contour_result r;
        mc_segment_info si;
        double t0 = now();
        if (mc_segment_contour(ch, 3, NULL, NULL, NULL, MC_SEGMENT_AUTO, NULL, &r, &si))
            return 1;
        double whole = (now() - t0) * 1e3;
        studio_score sc = studio_compare(&f, r.xy, r.count);
        printf("%-9s %12.0f %12.0f %10.3f  %.3f / %.3f / %.2f%s\n", names[st], si.ms_segment, whole, si.backdrop_residual,
               sc.mean, sc.p95, sc.max, si.segmented ? "" : " (not segmented)");
        mc_contour_result_free(&r);
        studio_free(&f);
    }
    if (overlays) {
        static const char *const sn[4] = {"sedan", "hatchback", "suv", "coupe"}, *const cn[3] = {"clay", "grey", "dark"};
        for (int st = 0; st < 4; st++) {
            int colour = st % 3;
            studio p = {1280, 720, st, colour, 21u + (unsigned)st, 0, 0, 90, 0.008, 0.7, 0, 0, 0};
            studio_frame f;
            if (!studio_render(&p, &f))
                return 1;
            mc_plane ch[3];
            studio_planes(&f, 1280, 720, ch);
            mc_contour_result r;
            if (mc_contour_find(ch, 3, NULL, NULL, NULL, &r))
                return 1;
            studio_score sc = studio_compare(&f, r.xy, r.count);
            const float *pl[3] = {ch[0].data, ch[1].data, ch[2].data};
            mc_canvas *cv = mc_canvas_from_planes(pl, 3, 1280, 720, 1280);
            mc_canvas_polyline(cv, r.xy, r.count, 1, (mc_rgb){20, 220, 60}, 2);
            char label[160], path[600], msg[300];
            snprintf(label, sizeof label, "generated %s, %s: mean %.2f px, p95 %.2f px, max %.2f px from the truth", sn[st],
                     cn[colour], sc.mean, sc.p95, sc.max);
            mc_canvas_text(cv, 20, 700, label, 0.7, (mc_rgb){30, 30, 30});
            snprintf(path, sizeof path, "%s/contour_%s_%s.png", overlays, sn[st], cn[colour]);
            if (mc_canvas_save_png(cv, path, msg, sizeof msg))
                fprintf(stderr, "%s\n", msg);
            else
                printf("wrote %s\n", path);
            mc_canvas_destroy(cv);
            mc_contour_result_free(&r);
            studio_free(&f);
        }
    }
    return 0;
}
