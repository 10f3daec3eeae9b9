/* Loading and saving meshes by file name: format from the extension, diagnostics
 * with file and line, FE decks written back by patching their coordinates.
 * Depends on mc/codec.h, io.h and gltf.h. */
#ifndef MC_APP_MESHIO_H
#define MC_APP_MESHIO_H

#include "mc/codec.h"
#include "mc/mesh.h"

#ifdef __cplusplus
extern "C" {
#endif

/** A mesh read from a file, with what is needed to write it back unchanged. */
typedef struct mc_loaded {
    mc_mesh mesh;
    mc_deck deck; /* valid when has_deck */
    int has_deck;
    mc_format format;
    unsigned char *data; /* the file's bytes (the deck's text points into them) */
    size_t len;
    unsigned long warnings;
} mc_loaded;

/** Reads path. Errors: MC_ERR_IO / MC_ERR_RANGE (file), MC_ERR_FORMAT ("path:line:
 *  reason" in msg), MC_ERR_UNSUPPORTED (unknown extension). Warnings are printed to
 *  stderr as "path:line: warning: ...". Free with mc_loaded_free. */
mc_status mc_load_mesh(const char *path, mc_loaded *out, char *msg, size_t cap);
void mc_loaded_free(mc_loaded *l);

/** Writes mesh to path (format from the extension, atomically). When source is a
 *  deck of the same format with the same nodes, only coordinate fields change.
 *  extras_json goes into a glTF's asset.extras. */
mc_status mc_save_mesh(const char *path, const mc_mesh *mesh, const mc_loaded *source, const char *extras_json,
                       char *msg, size_t cap);

/** Metres per unit for a mesh: its own, else the format's convention (decks and STL
 *  mm, OBJ and glTF m). */
double mc_mesh_unit_or_default(const mc_mesh *m, mc_format source_format);

#ifdef __cplusplus
}
#endif
#endif
