/* Writing a template's profile (profile.json, profile.png) and reading user-edited
 * feature points back. Depends on mc/template.h, cJSON and draw.h. */
#ifndef MC_APP_PROFILE_IO_H
#define MC_APP_PROFILE_IO_H

#include "mc/template.h"

#ifdef __cplusplus
extern "C" {
#endif

/** profile.json: frame, view, contour (with the node id of each point or -1),
 *  features, CB0 (lattice and control polygon). Written atomically. */
mc_status mc_profile_write_json(const mc_template_profile *p, const mc_mesh *m, const char *mesh_name,
                                const char *path, char *msg, size_t cap);

/** profile.png: the projected mesh, its contour, the labelled feature points, the
 *  lattice and the control polygon, width px wide. */
mc_status mc_profile_write_png(const mc_template_profile *p, const mc_mesh *m, int width, const char *path,
                               char *msg, size_t cap);

/** Reads feature points from a JSON file ({"features": [{"name": "nose", "uv": [u, v]},
 *  ...]}, as profile.json writes them) and moves or adds each named feature to the
 *  contour point nearest its uv. Errors name the file and what is wrong. */
mc_status mc_profile_apply_features(mc_template_profile *p, const char *path, char *msg, size_t cap);

#ifdef __cplusplus
}
#endif
#endif
