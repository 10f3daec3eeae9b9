/* Writes a generated studio photograph (the tests' generator: backdrop gradient and
 * vignette, shaded body with a specular band, blur, noise, JPEG) as a PNG, for the
 * bundled demo photo and the pictures in docs/.
 * usage: studio_frame STYLE(0 sedan, 1 hatchback, 2 SUV, 3 coupe, 4 leaf; a trailing 'o':
 *        open arches, no wheels; 's': a soft shadow under it; 'p': the empty studio, a
 *        background plate for the same frame; 'w': a scene, a wall of panels over a kerb
 *        and asphalt, instead of the studio) COLOUR(0 clay, 1 grey, 2 dark) SEED OUT.png [W H] */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "common_studio.h"

int main(int argc, char **argv)
{
    if (argc < 5) {
        fprintf(stderr, "usage: studio_frame STYLE COLOUR SEED OUT.png [W H]\n");
        return 2;
    }
    int w = argc > 6 ? atoi(argv[5]) : 1280, h = argc > 6 ? atoi(argv[6]) : 720;
    studio p = {w, h, atoi(argv[1]), atoi(argv[2]), (unsigned)atoi(argv[3]), 0, 1, 90, 0.008, 0.7, 0, 0, 0};
    p.open_arches = strchr(argv[1], 'o') != NULL;
    p.shadow = strchr(argv[1], 's') != NULL;
    p.scene = strchr(argv[1], 'w') != NULL;
    studio_frame f;
    if (!studio_render(&p, &f))
        return 1;
    if (strchr(argv[1], 'p') && !studio_plate(&p, f.rgb)) /* the empty studio instead */
        return 1;
    mc_plane pl[3];
    for (int k = 0; k < 3; k++)
        pl[k] = (mc_plane){w, h, (size_t)w, f.rgb + (size_t)k * w * h};
    char msg[256];
    if (mc_planes_write_png(argv[4], pl, msg, sizeof msg)) {
        fprintf(stderr, "%s\n", msg);
        return 1;
    }
    studio_free(&f);
    printf("wrote %s\n", argv[4]);
    return 0;
}
