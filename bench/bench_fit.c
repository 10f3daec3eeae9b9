/* Figures for the whole run: the default sedan (100 k nodes) onto generated 1280 x 720
 * studio photographs of four body styles, through the same pipeline `morphcam run`
 * and the live loop use. Prints the one-off costs (template, analysis), then per frame
 * the contour and fit stages (the pipeline kept from frame to frame, as live capture
 * keeps it) and the writing of the six outputs. Figures, not a test: timings on a
 * shared machine are noisy.
 * usage: bench_fit [FRAMES_PER_STYLE] [OUT_DIR] */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "common_studio.h"
#include "pipeline.h"

int main(int argc, char **argv)
{
    int frames = argc > 1 ? atoi(argv[1]) : 3;
    const char *dir = argc > 2 ? argv[2] : "/tmp/morphcam_bench_fit";
    if (frames < 1)
        frames = 1;
    char msg[1200];
    mc_pipeline p;
    double t0 = mc_now_ms();
    if (mc_pipeline_open(&p, "sedan", NULL, msg, sizeof msg)) {
        fprintf(stderr, "bench_fit: %s\n", msg);
        return 1;
    }
    double t1 = mc_now_ms();
    printf("sedan template: %zu nodes, %zu elements; generated in %.0f ms, analysed and prepared in %.0f ms "
           "(once)\n",
           p.tmpl.mesh.node_count, p.tmpl.mesh.elem_count, p.ms_template, p.ms_analyze);
    (void)t0;
    (void)t1;
    static const char *const names[4] = {"sedan", "hatchback", "SUV", "coupe"};
    printf("%-10s %6s %9s %8s %8s %8s %8s %8s %8s %9s\n", "style", "frame", "contour", "align", "features", "dffd",
           "morph", "quality", "fit", "write");
    for (int st = 0; st < 4; st++)
        for (int k = 0; k < frames; k++) {
            studio sp = {1280, 720, st, 0, 300u + (unsigned)(st * 17 + k), 0, 1, 90, 0.008, 0.7, 0, 0, 0};
            studio_frame f;
            if (!studio_render(&sp, &f))
                return 1;
            mc_image im = {1280, 720, 3, 0, f.rgb};
            mc_status s = mc_pipeline_frame(&p, &im, names[st], msg, sizeof msg);
            if (s) {
                fprintf(stderr, "bench_fit: %s\n", msg);
                studio_free(&f);
                continue;
            }
            double w0 = mc_now_ms();
            s = mc_pipeline_write(&p, &im, names[st], dir, 0, msg, sizeof msg);
            double w1 = mc_now_ms();
            if (s)
                fprintf(stderr, "bench_fit: %s\n", msg);
            printf("%-10s %6d %7.1f ms %5.1f ms %5.1f ms %5.1f ms %5.1f ms %5.1f ms %5.1f ms %6.0f ms\n", names[st], k,
                   p.ms_contour, p.fit.ms_align, p.fit.ms_features, p.fit.ms_dffd, p.fit.ms_apply, p.fit.ms_quality,
                   p.ms_fit, w1 - w0);
            studio_free(&f);
        }
    printf("a whole offline run adds reading the photo and the template's one-off costs to a frame's contour, fit "
           "and write (see `morphcam demo`, which prints them)\n");
    mc_pipeline_close(&p);
    return 0;
}
