/* Accuracy over many seeds of the tests' generator (1280 x 720 studio frames with exact
 * ground truth): for each case, how many frames meet the floor (mean < 0.5 px,
 * p95 < 1 px, max < 3 px), the worst mean, p95 and max, and the frames that miss it.
 * The tests assert the floor on fixed seeds; this prints how far it holds beyond them.
 * usage: contour_seeds [FIRST_SEED [COUNT [grey]]]   (default 300 30: seeds 300-329 per style;
 * grey: only the grey bodies' frames with shadow and band, and with a contact shadow too,
 * the open case)
 * cases: clay and dark bodies with a soft shadow and a specular band; grey bodies with
 * both (the band meets the outline at the backdrop's brightness); a contact shadow under
 * all three colours; clean frames (no shadow, no band). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "common_studio.h"

typedef struct sweep_case {
    const char *name;
    int colours[3], ncol, shadow, specular, contact;
} sweep_case;

int main(int argc, char **argv)
{
    unsigned first = argc > 1 ? (unsigned)atoi(argv[1]) : 300, count = argc > 2 ? (unsigned)atoi(argv[2]) : 30;
    int grey_only = argc > 3 && strcmp(argv[3], "grey") == 0;
    static const sweep_case all_cases[] = {
        {"clay and dark, shadow and band", {0, 2, 0}, 2, 1, 1, 0},
        {"grey, shadow and band", {1, 0, 0}, 1, 1, 1, 0},
        {"contact shadow, all colours", {0, 1, 2}, 3, 1, 1, 1},
        {"clean, all colours", {0, 1, 2}, 3, 0, 0, 0},
    }, grey_cases[] = {
        {"grey, shadow and band", {1, 0, 0}, 1, 1, 1, 0},
        {"grey, contact shadow too", {1, 0, 0}, 1, 1, 1, 1},
    };
    const sweep_case *cases = grey_only ? grey_cases : all_cases;
    size_t ncases = grey_only ? 2 : 4;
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
                    if (mc_contour_find(ch, 3, NULL, NULL, NULL, &r) == MC_OK) {
                        sc = studio_compare(&f, r.xy, r.count);
                        mc_contour_result_free(&r);
                    }
                    studio_free(&f);
                    int ok = sc.mean < 0.5 && sc.p95 < 1.0 && sc.max < 3.0;
                    met += ok;
                    all++;
                    wm = sc.mean > wm ? sc.mean : wm;
                    wp = sc.p95 > wp ? sc.p95 : wp;
                    wx = sc.max > wx ? sc.max : wx;
                    if (!ok)
                        printf("  %-30s %-9s colour %d seed %u: mean %.3f p95 %.3f max %.2f px\n", c->name,
                               style_name[style], c->colours[ci], s, sc.mean, sc.p95, sc.max);
                }
        printf("%-30s %3d of %3d frames meet the floor; worst mean %.3f, p95 %.3f, max %.2f px\n", c->name, met, all,
               wm, wp, wx);
        fflush(stdout);
    }
    return 0;
}
