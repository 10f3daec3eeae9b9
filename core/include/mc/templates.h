/* Built-in templates: a parametric sedan body-in-white shell mesh and a leaf blade.
 * Depends on mc/mesh.h. */
#ifndef MC_TEMPLATES_H
#define MC_TEMPLATES_H

#include "mc/mesh.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Sedan parameters, millimetres. Zero fields take the defaults in brackets. The body
 *  lies with its nose at x = 0 and x running rearward, y across (left negative), z up
 *  from the ground, as in vehicle coordinates. */
typedef struct mc_sedan_params {
    double length_mm;         /* [4700] nose to tail */
    double width_mm;          /* [1800] */
    double height_mm;         /* [1420] ground to roof */
    double wheelbase_mm;      /* [2800] */
    double arch_radius_mm;    /* [345] wheel arch cut-out radius */
    double shoulder_radius_mm; /* [60] edge radius between the sides and the top */
    size_t target_nodes;      /* [100000] approximate node count, 3000 .. 20000000 */
    int open_arches;          /* nonzero: no wheels (a clay body buck); else four wheels */
} mc_sedan_params;

/** The side-profile feature codes the sedan carries as node sets (in this order). */
#define MC_SEDAN_CODE_COUNT 15
extern const char *const mc_sedan_codes[MC_SEDAN_CODE_COUNT];

/** Generates the sedan: a quad shell mesh in mm with parts front_bumper, hood,
 *  windshield, roof, backlight, deck_lid, rear_bumper, front_fender, front_door,
 *  rear_door, rear_quarter, greenhouse (the side glass and pillars), the wheel arches
 *  cut out of the sides, and one node set per feature code; unless open_arches, four
 *  wheels as parts wheel_fl, wheel_fr, wheel_rl, wheel_rr (a tyre tread band and an
 *  O-grid outer face, standing on the ground in the arches, inset from the sides),
 *  which a morph moves rigidly. out must be zeroed.
 *  MC_ERR_RANGE when parameters give an impossible body (e.g. arches above the hood). */
mc_status mc_template_sedan(const mc_sedan_params *params, mc_mesh *out);

/** The sedan's true side silhouette as the generator defines it: a closed polygon in
 *  (x, z), mm, sampled every step_mm along the curve (clockwise: up the nose, over
 *  the roof, down the tail, forward along the bottom with its arches). Writes at most
 *  cap points to xz (2 per point) and the count needed to *count; xz may be NULL to
 *  ask the size. Also gives each code's (x, z) when codes_xz is not NULL
 *  (2 * MC_SEDAN_CODE_COUNT values, in mc_sedan_codes order). */
mc_status mc_template_sedan_profile(const mc_sedan_params *params, double step_mm, double *xz, size_t cap,
                                    size_t *count, double *codes_xz);

/** Leaf parameters, millimetres; zero fields take the defaults. The blade lies in the
 *  x-y plane (plan view), base at the origin, tip at (length, 0), slightly cupped in z. */
typedef struct mc_leaf_params {
    double length_mm;    /* [120] base to tip */
    double width_mm;     /* [60] widest */
    size_t target_nodes; /* [20000] */
} mc_leaf_params;

/** Generates the leaf blade: a triangle shell mesh, part "blade", node sets "base" and
 *  "tip". out must be zeroed. */
mc_status mc_template_leaf(const mc_leaf_params *params, mc_mesh *out);

#ifdef __cplusplus
}
#endif
#endif
