/* Mesh codecs on memory buffers: OBJ, STL, Nastran bulk data, LS-DYNA keyword and
 * Abaqus input, plus the coordinate patcher that writes a morphed FE deck back with
 * every byte outside the node coordinate fields unchanged. Depends on mc/mesh.h. */
#ifndef MC_CODEC_H
#define MC_CODEC_H

#include <stddef.h>
#include <stdint.h>

#include "mc/mesh.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum mc_format {
    MC_FORMAT_UNKNOWN = 0,
    MC_FORMAT_OBJ,
    MC_FORMAT_STL,
    MC_FORMAT_NASTRAN,
    MC_FORMAT_LSDYNA,
    MC_FORMAT_ABAQUS,
    MC_FORMAT_GLTF,
    MC_FORMAT_GLB
} mc_format;

/** Format from a file name's extension (.obj .stl .bdf .nas .dat .blk .fem .k .key .dyn
 *  .inp .gltf .glb, case-insensitive); MC_FORMAT_UNKNOWN otherwise. Pure string work. */
mc_format mc_format_from_path(const char *path);
/** "obj", "stl", "nastran", "lsdyna", "abaqus", "gltf", "glb", "unknown". */
const char *mc_format_name(mc_format f);
/** Nonzero for the FE deck formats that mc_deck_patch can write back. */
int mc_format_is_deck(mc_format f);

/** A growable output buffer. Zero-initialise; release with mc_buf_free. */
typedef struct mc_buf {
    char *data;
    size_t len, cap;
} mc_buf;
void mc_buf_free(mc_buf *b);
/** Appends n bytes (keeps a NUL after them); returns 0 when out of memory. */
int mc_buf_put(mc_buf *b, const char *s, size_t n);

/** Where one coordinate of one node lies in a deck's text. */
typedef struct mc_coord_field {
    size_t offset;   /* byte offset of the field (fixed) or token (free) in the text */
    uint32_t length; /* bytes it occupies now */
    uint16_t width;  /* the most characters the field may hold */
    uint16_t pad;    /* blanks to insert before a new value: the line ended before the
                        field's first column (a blank field reads as 0) */
    uint8_t fixed;   /* 1: fixed column field, rewritten right-aligned in exactly `length`
                        bytes (up to `width` when the line ended inside it); 0: free token */
} mc_coord_field;

/** What mc_deck_patch needs to write a deck back: the source text (borrowed: the
 *  caller keeps it alive and unchanged), and for every node, in mesh order, the three
 *  coordinate fields and the values read from them. Free with mc_deck_free. */
typedef struct mc_deck {
    mc_format format;
    const char *text;
    size_t text_len;
    size_t node_count;
    mc_coord_field *fields; /* 3 * node_count */
    double *orig_xyz;       /* 3 * node_count */
} mc_deck;
void mc_deck_free(mc_deck *d);

/** Reads an FE deck (MC_FORMAT_NASTRAN, _LSDYNA or _ABAQUS) from text into out (zeroed
 *  by the caller) and, when out_deck is not NULL, records the coordinate fields.
 *  Errors: MC_ERR_FORMAT with diag->line and diag->message; MC_ERR_NOMEM. Warnings
 *  (unknown cards, INCLUDE not followed, local coordinate systems) go to diag->warn. */
mc_status mc_deck_read(mc_format fmt, const char *text, size_t len, mc_mesh *out, mc_deck *out_deck,
                       mc_diag *diag);

/** Writes mesh's current node coordinates into a copy of deck->text: only the
 *  coordinate fields change; a coordinate equal to the value read keeps its original
 *  bytes, so an unmorphed mesh gives the input back byte for byte. Each field keeps its
 *  format and width, at the most precision the width allows (Nastran may drop the E of
 *  an exponent, as it reads it). mesh must have deck->node_count nodes in the same order.
 *  MC_ERR_NUMERIC for a non-finite coordinate, MC_ERR_INVALID_ARG for a mismatch. */
mc_status mc_deck_patch(const mc_deck *deck, const mc_mesh *mesh, mc_buf *out);

/** Writes a new deck of the given format from a mesh (nodes, shells and solids, parts
 *  with a default section and material, node sets). Full precision coordinates. */
mc_status mc_deck_write(mc_format fmt, const mc_mesh *mesh, mc_buf *out);

/** Surface formats. Readers merge nothing and drop nothing: OBJ keeps its vertex
 *  order (polygons with more than four corners are fanned into triangles); STL
 *  vertices are merged when bit-identical. */
mc_status mc_obj_read(const char *text, size_t len, mc_mesh *out, mc_diag *diag);
mc_status mc_obj_write(const mc_mesh *mesh, mc_buf *out);
/** Binary or ASCII STL is detected from the content. */
mc_status mc_stl_read(const unsigned char *data, size_t len, mc_mesh *out, mc_diag *diag);
/** binary = 0 writes ASCII STL. Quads are split into two triangles. */
mc_status mc_stl_write(const mc_mesh *mesh, int binary, mc_buf *out);

/** Formats v in at most width characters at the highest precision that fits, using
 *  the shortest text that reads back exactly when one fits. nastran != 0 allows
 *  Nastran's exponent without E ("1.5-3") and always writes a decimal point.
 *  Writes a NUL-terminated string into out (at least width + 1 bytes, width <= 32) and
 *  returns its length, or 0 when no text fits (width too small) or v is not finite. */
int mc_format_real(double v, int width, int nastran, char *out);

/** Parses a Nastran real or integer field ("1.5-3", "7.+7", "2.D0", "-.5", "12").
 *  Leading and trailing blanks are ignored. Returns 1 on success. */
int mc_parse_nastran_real(const char *s, size_t n, double *out);

#ifdef __cplusplus
}
#endif
#endif
