/* The mesh model: nodes with ids and double coordinates, typed elements with ids and
 * part ids, parts and named node sets. Plain data; depends on mc/status.h. */
#ifndef MC_MESH_H
#define MC_MESH_H

#include <stddef.h>
#include <stdint.h>

#include "mc/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Element types. Shells (tria3, quad4) are what the morph and the glTF export draw;
 *  the others are carried through readers and writers unchanged. */
typedef enum mc_elem_type {
    MC_ELEM_TRIA3 = 0,
    MC_ELEM_QUAD4,
    MC_ELEM_TRIA6,
    MC_ELEM_QUAD8,
    MC_ELEM_TETRA4,
    MC_ELEM_TETRA10,
    MC_ELEM_PENTA6,
    MC_ELEM_HEXA8,
    MC_ELEM_HEXA20,
    MC_ELEM_BAR2,
    MC_ELEM_TYPE_COUNT
} mc_elem_type;

/** Number of nodes of an element type; 0 for an invalid type. */
int mc_elem_type_node_count(mc_elem_type t);
/** Short lower-case name ("tria3", "quad4", ...). Never NULL. */
const char *mc_elem_type_name(mc_elem_type t);

#define MC_NAME_MAX 80

/** A part (LS-DYNA PART, Nastran property, Abaqus ELSET, OBJ group, glTF primitive). */
typedef struct mc_part {
    int64_t id;
    char name[MC_NAME_MAX];
} mc_part;

/** A named node set (feature codes, LS-DYNA *SET_NODE_LIST, Abaqus *NSET, Nastran SET1). */
typedef struct mc_node_set {
    int64_t id;
    char name[MC_NAME_MAX];
    size_t count;
    size_t *nodes; /* node indices (not ids) */
} mc_node_set;

/** Length unit and up axis as far as the file says or a convention implies. */
typedef struct mc_mesh_frame {
    double unit_m; /* metres per model unit: 0.001 for mm; 0 = unknown */
    int up_axis;   /* 0 x, 1 y, 2 z; -1 unknown */
} mc_mesh_frame;

/** A mesh. All arrays are owned by the mesh and released by mc_mesh_free.
 *  Element e has elem_type[e] and its node indices conn[elem_start[e] ..
 *  elem_start[e+1]-1]. Zero-initialise before the first use. */
typedef struct mc_mesh {
    size_t node_count, node_cap;
    int64_t *node_id;
    double *xyz; /* 3 * node_count, x y z interleaved */

    size_t elem_count, elem_cap;
    int64_t *elem_id;
    uint8_t *elem_type; /* mc_elem_type */
    int64_t *elem_part; /* part id */
    size_t *elem_start; /* elem_count + 1 offsets into conn */
    size_t conn_count, conn_cap;
    int64_t *conn; /* node indices after mc_mesh_resolve; node ids before */

    size_t part_count, part_cap;
    mc_part *parts;

    size_t set_count, set_cap;
    mc_node_set *sets;

    mc_mesh_frame frame;
} mc_mesh;

/** Releases everything the mesh owns and zeroes it. NULL is a no-op. */
void mc_mesh_free(mc_mesh *m);

/** Appends a node; returns its index through out_index (may be NULL). MC_ERR_NOMEM. */
mc_status mc_mesh_add_node(mc_mesh *m, int64_t id, double x, double y, double z, size_t *out_index);
/** Appends an element with node_count nodes given as ids (resolved later by
 *  mc_mesh_resolve) or as indices (when the caller builds by index and never resolves). */
mc_status mc_mesh_add_elem(mc_mesh *m, int64_t id, mc_elem_type type, int64_t part, const int64_t *nodes);
/** Adds a part if no part with that id exists yet; a later non-empty name replaces an empty one. */
mc_status mc_mesh_add_part(mc_mesh *m, int64_t id, const char *name);
/** Index of the part with that id, or -1. */
long mc_mesh_find_part(const mc_mesh *m, int64_t id);
/** Adds a node set; the node list (indices, or ids before mc_mesh_resolve) is copied. */
mc_status mc_mesh_add_set(mc_mesh *m, int64_t id, const char *name, const size_t *nodes, size_t count);
/** Index of the set with that name, or -1. */
long mc_mesh_find_set(const mc_mesh *m, const char *name);

/** Turns element connectivity (and, if asked, set members) from node ids into node
 *  indices; checks duplicate node ids, duplicate element ids, missing nodes and
 *  non-finite coordinates. Errors: MC_ERR_FORMAT with a message in diag naming the id
 *  (diag->line is left 0: the reader that knows lines reports them itself). */
mc_status mc_mesh_resolve(mc_mesh *m, int resolve_set_ids, mc_diag *diag);

/** Open-addressing hash from 64-bit ids to indices. build fails with MC_ERR_FORMAT and
 *  reports the id through out_duplicate when an id occurs twice. */
typedef struct mc_id_map {
    size_t count, cap;
    int64_t *keys;
    size_t *vals;
} mc_id_map;
mc_status mc_id_map_build(mc_id_map *map, const int64_t *ids, size_t count, int64_t *out_duplicate);
long mc_id_map_find(const mc_id_map *map, int64_t id);
void mc_id_map_free(mc_id_map *map);

/** Axis-aligned bounding box of the nodes; returns MC_ERR_INVALID_ARG for an empty mesh. */
mc_status mc_mesh_bounds(const mc_mesh *m, double out_min[3], double out_max[3]);

/** Deep copy of src into dst (dst zeroed or freed first). */
mc_status mc_mesh_copy(mc_mesh *dst, const mc_mesh *src);

#ifdef __cplusplus
}
#endif
#endif
