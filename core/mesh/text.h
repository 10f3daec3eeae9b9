/* Internal text helpers shared by the codecs: line iteration, buffer appends, number
 * parsing. Depends on mc/codec.h. */
#ifndef MC_TEXT_INTERNAL_H
#define MC_TEXT_INTERNAL_H
#include <stddef.h>
#include <stdint.h>

#include "mc/codec.h"

typedef struct mc_line {
    const char *p;   /* start of the line */
    size_t n;        /* length without \r\n */
    size_t offset;   /* byte offset of p in the text */
    unsigned long no; /* 1-based line number */
} mc_line;

/* Iterates lines; returns 0 at the end. *pos is the read position, *no the count. */
int mc_next_line(const char *text, size_t len, size_t *pos, unsigned long *no, mc_line *out);

int mc_buf_reserve(mc_buf *b, size_t extra);
int mc_buf_put(mc_buf *b, const char *s, size_t n);
int mc_buf_puts(mc_buf *b, const char *s);
/* s (n bytes) right-justified in width, as printf's "%*s"; v as "%*lld" */
int mc_buf_put_padded(mc_buf *b, const char *s, size_t n, int width);
int mc_buf_put_int(mc_buf *b, long long v, int width);
int mc_buf_printf(mc_buf *b, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* Parses a whole token (blanks around allowed) as a finite double / an integer. */
int mc_parse_double(const char *s, size_t n, double *out);
int mc_parse_int(const char *s, size_t n, int64_t *out);
/* Case-insensitive prefix test on a counted string. */
int mc_starts_with_ci(const char *s, size_t n, const char *prefix);
/* Trims blanks; returns the new length and advances *s. */
size_t mc_trim(const char **s, size_t n);
#endif
