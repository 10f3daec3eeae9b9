/* Internal helpers for filling mc_diag from the codecs.
 * Depends on mc/status.h. */
#ifndef MC_DIAG_INTERNAL_H
#define MC_DIAG_INTERNAL_H
#include "mc/status.h"

#if defined(__GNUC__)
#define MC_PRINTF(a, b) __attribute__((format(printf, a, b)))
#else
#define MC_PRINTF(a, b)
#endif

/* Records the first error (line, message) and returns s. */
mc_status mc_diag_fail(mc_diag *d, mc_status s, unsigned long line, const char *fmt, ...) MC_PRINTF(4, 5);
/* Counts a warning and forwards it to d->warn when set. */
void mc_diag_warn(mc_diag *d, unsigned long line, const char *fmt, ...) MC_PRINTF(3, 4);
#endif
