/* Accuracy over many seeds of the tests' generator (1280 x 720 studio frames with exact
 * ground truth): for each case, how many frames meet the floor (mean < 0.5 px,
 * p95 < 1 px, max < 3 px), the worst mean, p95 and max, and the frames that miss it.
 * The tests assert the floor on fixed seeds; this prints how far it holds beyond them.
 * usage: contour_seeds [FIRST_SEED [COUNT [grey|contact] [frames]]]   (default 300 30: seeds
 * 300-329 per style; grey: only the grey bodies' frames with shadow and band, and with a
 * contact shadow too, the open case; contact: only the clay and dark bodies' frames with a
 * contact shadow, the tyres standing in its strip; frames: also one line for every frame,
 * "frame STYLE COLOUR
 * SEED CONTACT MEAN P95 MAX", so two builds' runs can be compared frame by frame, e.g.
 * with join or paste)
 * cases: clay and dark bodies with a soft shadow and a specular band; grey bodies with
 * both (the band meets the outline at the backdrop's brightness); a contact shadow under
 * all three colours; clean frames (no shadow, no band).
 * For a frame that misses, it also prints how much the frame shows of the outline where
 * the contour misses it by 2.5 px or more: the step across the true outline (1 to 2.5 px
 * either side along its normal, 7 px along it), in brightness (the channels' mean) and in
 * chroma (the channels less their mean), each the median over those true points, in
 * 1/255. The camera's noise is 2/255 a pixel. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "common_studio.h"

typedef struct sweep_case {
    const char *name;
    int colours[3], ncol, shadow, specular, contact;
} sweep_case;

/* the frame's channel k at (x, y), bilinear, clamped */
static double at(const studio_frame *f, int w, int h, int k, double x, double y)
{
    x = x < 0 ? 0 : x > w - 1.001 ? w - 1.001 : x;
    y = y < 0 ? 0 : y > h - 1.001 ? h - 1.001 : y;
    int x0 = (int)x, y0 = (int)y;
    double ax = x - x0, ay = y - y0;
    const float *d = f->rgb + (size_t)k * w * h + (size_t)y0 * w + x0;
    return (1 - ay) * ((1 - ax) * d[0] + ax * d[1]) + ay * ((1 - ax) * d[w] + ax * d[w + 1]);
}

static int by_value(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The true points of f that the contour xy (n points) misses by 2.5 px or more, and the
 * medians of the frame's brightness and chroma steps across the outline there (1/255) */
static size_t missed_evidence(const studio_frame *f, int w, int h, const double *xy, size_t n, double *dl, double *dc)
{
    const double *T = f->truth;
    size_t m = f->truth_n, cnt = 0;
    double *L = malloc(2 * m * sizeof *L);
    if (!L)
        return 0;
    for (size_t i = 0; i < m; i++) {
        double best = 1e30;
        for (size_t q = 0; q < n; q++)
            best = fmin(best, hypot(xy[2 * q] - T[2 * i], xy[2 * q + 1] - T[2 * i + 1]));
        if (best < 2.5)
            continue;
        size_t a = i, b = i; /* a chord of 6 px or more across the point, for the tangent */
        while ((a > 0 || b + 1 < m) && hypot(T[2 * b] - T[2 * a], T[2 * b + 1] - T[2 * a + 1]) < 6) {
            a = a > 0 ? a - 1 : a;
            b = b + 1 < m ? b + 1 : b;
        }
        double tx = T[2 * b] - T[2 * a], ty = T[2 * b + 1] - T[2 * a + 1], tl = hypot(tx, ty);
        if (tl <= 0)
            continue;
        tx /= tl;
        ty /= tl;
        double side[2][3] = {{0, 0, 0}, {0, 0, 0}};
        for (int sd = 0; sd < 2; sd++)
            for (double s = 1.0; s <= 2.51; s += 0.5)
                for (int t = -3; t <= 3; t++)
                    for (int k = 0; k < 3; k++)
                        side[sd][k] += at(f, w, h, k, T[2 * i] + (sd ? s : -s) * -ty + t * tx,
                                          T[2 * i + 1] + (sd ? s : -s) * tx + t * ty) / 28;
        double l0 = (side[0][0] + side[0][1] + side[0][2]) / 3, l1 = (side[1][0] + side[1][1] + side[1][2]) / 3, c2 = 0;
        for (int k = 0; k < 3; k++)
            c2 += ((side[0][k] - l0) - (side[1][k] - l1)) * ((side[0][k] - l0) - (side[1][k] - l1));
        L[cnt] = 255 * fabs(l0 - l1);
        L[m + cnt] = 255 * sqrt(c2);
        cnt++;
    }
    if (cnt) {
        qsort(L, cnt, sizeof *L, by_value);
        qsort(L + m, cnt, sizeof *L, by_value);
        *dl = L[cnt / 2];
        *dc = L[m + cnt / 2];
    }
    free(L);
    return cnt;
}

int main(int argc, char **argv)
{
    unsigned first = argc > 1 ? (unsigned)atoi(argv[1]) : 300, count = argc > 2 ? (unsigned)atoi(argv[2]) : 30;
    int grey_only = 0, contact_only = 0, frames = 0;
    for (int a = 3; a < argc; a++) {
        if (strcmp(argv[a], "grey") == 0)
            grey_only = 1;
        else if (strcmp(argv[a], "contact") == 0)
            contact_only = 1;
        else if (strcmp(argv[a], "frames") == 0)
            frames = 1;
        else {
            fprintf(stderr, "contour_seeds: unknown argument '%s' (grey, contact, frames)\n", argv[a]);
            return 2;
        }
    }
    static const sweep_case all_cases[] = {
        {"clay and dark, shadow and band", {0, 2, 0}, 2, 1, 1, 0},
        {"grey, shadow and band", {1, 0, 0}, 1, 1, 1, 0},
        {"contact shadow, all colours", {0, 1, 2}, 3, 1, 1, 1},
        {"clean, all colours", {0, 1, 2}, 3, 0, 0, 0},
    };
    static const sweep_case grey_cases[] = {
        {"grey, shadow and band", {1, 0, 0}, 1, 1, 1, 0},
        {"grey, contact shadow too", {1, 0, 0}, 1, 1, 1, 1},
    };
    static const sweep_case contact_cases[] = {
        {"clay and dark, contact shadow", {0, 2, 0}, 2, 1, 1, 1},
    };
    const sweep_case *cases = grey_only ? grey_cases : contact_only ? contact_cases : all_cases;
    size_t ncases = grey_only ? 2 : contact_only ? 1 : 4;
    static const char *const style_name[4] = {"sedan", "hatchback", "SUV", "coupe"};
    printf("seeds %u-%u per style and colour, 1280 x 720\n", first, first + count - 1);
    for (size_t k = 0; k < ncases; k++) {
        const sweep_case *c = &cases[k];
        int met = 0, all = 0;
        double wm = 0, wp = 0, wx = 0;
        for (int style = 0; style < 4; style++)
            for (int ci = 0; ci < c->ncol; ci++)
                for (unsigned s = first; s < first + count; s++) {
                    studio p = {1280, 720, style, c->colours[ci], s, c->shadow, c->specular, 90, 0.008, 0.7, 0, 0,
                                c->contact};
                    studio_frame f;
                    if (!studio_render(&p, &f))
                        return 1;
                    mc_plane ch[3];
                    studio_planes(&f, 1280, 720, ch);
                    mc_contour_result r;
                    studio_score sc = {1e9, 1e9, 1e9};
                    size_t miss = 0;
                    double dl = 0, dc = 0;
                    int found = mc_contour_find(ch, 3, NULL, NULL, NULL, &r) == MC_OK;
                    if (found)
                        sc = studio_compare(&f, r.xy, r.count);
                    int ok = sc.mean < 0.5 && sc.p95 < 1.0 && sc.max < 3.0;
                    if (found && !ok)
                        miss = missed_evidence(&f, 1280, 720, r.xy, r.count, &dl, &dc);
                    if (found)
                        mc_contour_result_free(&r);
                    studio_free(&f);
                    met += ok;
                    all++;
                    wm = sc.mean > wm ? sc.mean : wm;
                    wp = sc.p95 > wp ? sc.p95 : wp;
                    wx = sc.max > wx ? sc.max : wx;
                    if (frames)
                        printf("frame %d %d %u %d %.3f %.3f %.2f\n", style, c->colours[ci], s, c->contact, sc.mean,
                               sc.p95, sc.max);
                    if (!ok)
                        printf("  %-30s %-9s colour %d seed %u: mean %.3f p95 %.3f max %.2f px\n", c->name,
                               style_name[style], c->colours[ci], s, sc.mean, sc.p95, sc.max);
                    if (miss)
                        printf("    where it misses (%zu true points 2.5 px or more off): the outline steps %.1f/255 "
                               "in brightness, %.1f/255 in chroma\n",
                               miss, dl, dc);
                }
        printf("%-30s %3d of %3d frames meet the floor; worst mean %.3f, p95 %.3f, max %.2f px\n", c->name, met, all,
               wm, wp, wx);
        fflush(stdout);
    }
    return 0;
}
