/* Test helpers: reading shared data (skipping when absent), masks for deck diffs. */
#ifndef MC_TEST_COMMON_H
#define MC_TEST_COMMON_H
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mc/codec.h"

/* Reads a whole file; NULL when missing. */
static inline char *test_slurp(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *b = malloc((size_t)n + 1);
    if (b && fread(b, 1, (size_t)n, f) != (size_t)n) {
        free(b);
        b = NULL;
    }
    fclose(f);
    if (b) {
        b[n] = 0;
        *len = (size_t)n;
    }
    return b;
}

/* The deck's text with every coordinate field cut out: two decks that differ only
 * in coordinates have equal masks. */
static inline char *test_mask(const mc_deck *d, size_t *out_len)
{
    char *o = malloc(d->text_len + 1);
    size_t k = 0, cur = 0;
    for (size_t i = 0; i < 3 * d->node_count; i++) {
        const mc_coord_field *f = &d->fields[i];
        memcpy(o + k, d->text + cur, f->offset - cur);
        k += f->offset - cur;
        o[k++] = '#';
        cur = f->offset + f->length;
    }
    memcpy(o + k, d->text + cur, d->text_len - cur);
    k += d->text_len - cur;
    *out_len = k;
    return o;
}
#endif
