/* Finding the object in a photo of a scene: where the backdrop is not a studio's plain
 * wall (a street, a rock wall, a corrugated shed), the backdrop model of mc_contour_find
 * cannot tell the object from the scene. There the object is segmented by GrabCut
 * (OpenCV: colour models of object and scene, refined by a graph cut), and its mask goes
 * to mc_contour_find as an alpha channel: the snake and the polish still put the contour
 * on the image's edges.
 * Depends on mc/contour.h. */
#ifndef MC_APP_SEGMENT_H
#define MC_APP_SEGMENT_H

#include <stddef.h>

#include "mc/contour.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum mc_segment_mode {
    MC_SEGMENT_AUTO = 0, /* the backdrop model; GrabCut where the frame's border does not fit it */
    MC_SEGMENT_BACKDROP, /* the backdrop model only (a studio) */
    MC_SEGMENT_GRABCUT   /* GrabCut always */
} mc_segment_mode;

/** Parses "auto", "backdrop" or "grabcut"; -1 for anything else. */
int mc_segment_mode_parse(const char *s);
const char *mc_segment_mode_name(mc_segment_mode m);

/** Above this backdrop residual (mc_contour_result) the frame is a scene, not a studio. */
#define MC_SEGMENT_SCENE_RESIDUAL 0.03

/** GrabCut on channels (1 or 3 planes in [0, 1], w x h), at work_px on the longer side
 *  (0: 480), `iterations` rounds (0: 3). The frame's margin (2 % on every side) is
 *  scene. It starts from colour (probably object: what is far from all the margins'
 *  colours), and where that object comes out torn (compactness perimeter^2 / area past
 *  45), from the box inside the margin alone. The object is opened (a strip of the scene
 *  thinner than a body goes) and kept to its largest piece, holes filled. Writes 1
 *  (object) or 0 into alpha, a caller-owned plane of the channels' size, smoothly
 *  resampled. Deterministic: OpenCV's generator is seeded for it and put back.
 *  MC_ERR_NUMERIC when nothing is found (or the whole box is); MC_ERR_INVALID_ARG;
 *  MC_ERR_NOMEM. */
mc_status mc_segment_grabcut(const mc_plane *channels, int channel_count, int work_px, int iterations,
                             mc_plane *alpha);

/** What mc_segment_contour did. */
typedef struct mc_segment_info {
    int segmented;          /* GrabCut gave the object */
    double backdrop_residual; /* of the backdrop model's attempt (0 when it was not made) */
    double ms_segment;      /* GrabCut's time */
} mc_segment_info;

/** mc_contour_find_ws, with the mode's choice of how the object is found: with an alpha
 *  channel (a cut-out) or a plate, as given; else by the backdrop model, and, in AUTO
 *  where its residual says the frame is a scene (or in GRABCUT always), by GrabCut. */
mc_status mc_segment_contour(const mc_plane *channels, int channel_count, const mc_plane *alpha,
                             const mc_plane *background, const mc_contour_params *params, mc_segment_mode mode,
                             mc_contour_workspace *ws, mc_contour_result *out, mc_segment_info *info);

#ifdef __cplusplus
}
#endif
#endif
