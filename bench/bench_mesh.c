/* bench_mesh: prints how long the sedan template and the codecs take at 5 k, 100 k and
 * 1 M nodes (generate, write and read each deck format, patch a morphed deck, GLB).
 * A figure for the README and the issue notes; never a test with a threshold.
 * Depends on core and the app's gltf adapter. */
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "gltf.h"
#include "mc/codec.h"
#include "mc/templates.h"

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

int main(void)
{
    const size_t sizes[3] = {5000, 100000, 1000000};
    printf("%-9s %-8s %9s %9s %9s %9s %10s\n", "nodes", "format", "write ms", "read ms", "patch ms", "MB", "MB/s read");
    for (int s = 0; s < 3; s++) {
        mc_sedan_params p;
        memset(&p, 0, sizeof p);
        p.target_nodes = sizes[s];
        mc_mesh m;
        memset(&m, 0, sizeof m);
        double t0 = now();
        if (mc_template_sedan(&p, &m)) {
            fprintf(stderr, "sedan failed\n");
            return 1;
        }
        double tg = now() - t0;
        printf("%-9zu %-8s %9.1f   (sedan generation, %zu elements)\n", m.node_count, "sedan", 1e3 * tg, m.elem_count);
        const mc_format f[3] = {MC_FORMAT_LSDYNA, MC_FORMAT_NASTRAN, MC_FORMAT_ABAQUS};
        for (int k = 0; k < 3; k++) {
            mc_buf b = {0};
            t0 = now();
            mc_deck_write(f[k], &m, &b);
            double tw = now() - t0;
            mc_mesh r;
            memset(&r, 0, sizeof r);
            mc_deck d;
            mc_diag dg;
            memset(&dg, 0, sizeof dg);
            t0 = now();
            mc_status st = mc_deck_read(f[k], b.data, b.len, &r, &d, &dg);
            double tr = now() - t0;
            if (st) {
                fprintf(stderr, "read failed: %s\n", dg.message);
                return 1;
            }
            for (size_t i = 0; i < 3 * r.node_count; i++)
                r.xyz[i] *= 1.001;
            mc_buf o = {0};
            t0 = now();
            mc_deck_patch(&d, &r, &o);
            double tp = now() - t0;
            printf("%-9zu %-8s %9.1f %9.1f %9.1f %9.1f %10.0f\n", m.node_count, mc_format_name(f[k]), 1e3 * tw,
                   1e3 * tr, 1e3 * tp, (double)b.len / 1e6, (double)b.len / 1e6 / tr);
            mc_buf_free(&o);
            mc_deck_free(&d);
            mc_mesh_free(&r);
            mc_buf_free(&b);
        }
        mc_buf g = {0};
        mc_gltf_write_options go;
        memset(&go, 0, sizeof go);
        go.binary = 1;
        go.up_axis = -1;
        t0 = now();
        mc_gltf_write(&m, &go, &g, NULL, 0);
        double tw = now() - t0;
        printf("%-9zu %-8s %9.1f %9s %9s %9.1f\n", m.node_count, "glb", 1e3 * tw, "-", "-", (double)g.len / 1e6);
        mc_buf_free(&g);
        mc_mesh_free(&m);
    }
    return 0;
}
