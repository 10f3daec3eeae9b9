/* glTF 2.0 / GLB through tinygltf, behind a C header. Depends on mc/mesh.h and
 * mc/codec.h (mc_buf). */
#ifndef MC_APP_GLTF_H
#define MC_APP_GLTF_H

#include "mc/codec.h"
#include "mc/mesh.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct mc_gltf_write_options {
    int binary;              /* 1: GLB, 0: .gltf with the buffer embedded as a data URI */
    double unit_m;           /* metres per mesh unit; 0: take mesh->frame.unit_m, else 0.001 */
    int up_axis;             /* the mesh's up axis (0 x, 1 y, 2 z); -1: take mesh->frame.up_axis */
    const char *extras_json; /* a JSON object put in asset.extras (provenance); may be NULL */
} mc_gltf_write_options;

/** Writes the shells of mesh (tria3, quad4; corner nodes of tria6/quad8) as glTF:
 *  metres, +Y up, one primitive per part with POSITION and NORMAL (area-weighted per
 *  vertex within the part), part id and name in each primitive's extras, and the node
 *  sets (feature codes) in the mesh's extras as morphcam_node_sets: name -> [primitive,
 *  vertex, ...], each node by the first primitive that uses it.
 *  MC_ERR_INVALID_ARG for a mesh without shells, MC_ERR_FORMAT for bad extras JSON.
 *  The message buffer (may be NULL) receives a reason. */
mc_status mc_gltf_write(const mc_mesh *mesh, const mc_gltf_write_options *opt, mc_buf *out, char *message,
                        size_t message_cap);

/** Reads glTF (binary is detected) into mesh: one part per primitive (triangles),
 *  node transforms applied, metres, +Y up; morphcam_node_sets become node sets.
 *  base_dir resolves external buffers ("" for none). MC_ERR_FORMAT with a reason in message. */
mc_status mc_gltf_read(const unsigned char *data, size_t len, const char *base_dir, mc_mesh *out, char *message,
                       size_t message_cap);

#ifdef __cplusplus
}
#endif
#endif
