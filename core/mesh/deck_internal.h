/* Internal interface between the deck dispatcher and the per-format readers/writers.
 * Depends on mc/codec.h. */
#ifndef MC_DECK_INTERNAL_H
#define MC_DECK_INTERNAL_H
#include <stdio.h>

#include "mc/codec.h"

typedef struct mc_deck_rec {
    mc_deck *deck; /* NULL: fields are not recorded */
    size_t cap;
} mc_deck_rec;

mc_status mc_deck_rec_init(mc_deck_rec *r, mc_deck *deck, mc_format fmt, const char *text, size_t len);
mc_status mc_deck_rec_node(mc_deck_rec *r, const mc_coord_field f[3], const double xyz[3]);

mc_status mc_lsdyna_read(const char *text, size_t len, mc_mesh *out, mc_deck *deck, mc_diag *diag);
mc_status mc_nastran_read(const char *text, size_t len, mc_mesh *out, mc_deck *deck, mc_diag *diag);
mc_status mc_abaqus_read(const char *text, size_t len, mc_mesh *out, mc_deck *deck, mc_diag *diag);
mc_status mc_lsdyna_write(const mc_mesh *m, mc_buf *out);
mc_status mc_nastran_write(const mc_mesh *m, mc_buf *out);
mc_status mc_abaqus_write(const mc_mesh *m, mc_buf *out);

/* Name of a part for writers: its name or "part_<id>" (written into tmp). */
const char *mc_part_label(const mc_mesh *m, int64_t pid, char *tmp, size_t n);
#endif
