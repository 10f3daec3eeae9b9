/* Element quality: aspect ratio, corner angles, skew, warpage, Jacobian ratio and
 * inverted/collapsed elements, per element and summarised per part against CAE-style
 * warning and error limits. Depends on mc/mesh.h. */
#ifndef MC_QUALITY_H
#define MC_QUALITY_H

#include "mc/mesh.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Quality of one element. Definitions (as pre-processors use them):
 *  aspect: longest edge over shortest edge (trias: over the shorter of shortest edge
 *  and shortest altitude); angles: interior corner angles in degrees (shells; solids:
 *  of their faces); skew: quads 90 deg minus the angle between the lines joining
 *  opposite edge midpoints, trias 60 deg minus the smallest angle; warp: quads the
 *  larger angle between the normals of the two triangles of either diagonal split;
 *  jacobian: smallest over largest corner Jacobian (1 for a parallelogram, <= 0 when
 *  a corner folds); inverted: a corner Jacobian (shells, measured against the mean
 *  normal) or the volume (solids) is not positive; collapsed: an edge or the area is
 *  zero. */
typedef struct mc_elem_quality {
    double aspect;
    double min_angle_deg, max_angle_deg;
    double skew_deg;
    double warp_deg;
    double jacobian;
    int inverted;
    int collapsed;
} mc_elem_quality;

/** Computes the quality of element e. MC_ERR_INVALID_ARG for a bad index. Thread safe. */
mc_status mc_quality_elem(const mc_mesh *m, size_t e, mc_elem_quality *out);

/** Warning and error limits; a zero field takes the default given in brackets. */
typedef struct mc_quality_limits {
    double aspect_warn, aspect_error;       /* [5, 10] */
    double min_angle_warn, min_angle_error; /* [30, 15] deg */
    double max_angle_warn, max_angle_error; /* [140, 165] deg */
    double skew_warn, skew_error;           /* [45, 70] deg */
    double warp_warn, warp_error;           /* [10, 30] deg */
    double jacobian_warn, jacobian_error;   /* [0.6, 0.2] */
} mc_quality_limits;

/** Quality summary of a set of elements (one part, or all). */
typedef struct mc_quality_summary {
    int64_t part;   /* part id; for the total, -1 */
    size_t count;   /* elements checked (shells and solids) */
    size_t warn;    /* elements past a warning limit but no error limit */
    size_t error;   /* elements past an error limit, or inverted, or collapsed */
    size_t inverted, collapsed;
    double max_aspect, min_angle_deg, max_angle_deg, max_skew_deg, max_warp_deg, min_jacobian;
} mc_quality_summary;

/** Summarises the mesh per part. out must hold m->part_count + 1 entries: one per part
 *  in m->parts order, then the total. limits may be NULL (defaults). */
mc_status mc_quality_summarize(const mc_mesh *m, const mc_quality_limits *limits, mc_quality_summary *out);

/** Applies the defaults of mc_quality_limits to the zero fields of *l. */
void mc_quality_limits_defaults(mc_quality_limits *l);

#ifdef __cplusplus
}
#endif
#endif
