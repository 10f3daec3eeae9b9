/* File I/O for the application: bounded whole-file reads and atomic writes (temporary
 * file in the target's folder, fsync, rename), so a failed run never leaves a
 * half-written output. Depends on mc/status.h. The only place that touches files. */
#ifndef MC_APP_IO_H
#define MC_APP_IO_H

#include <stddef.h>

#include "mc/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Largest input file morphcam reads (bytes): 2 GiB. */
#define MC_IO_MAX_INPUT ((size_t)2 << 30)

/** Reads a whole file into a new buffer (NUL-terminated, *len excludes the NUL).
 *  MC_ERR_IO (missing, unreadable, a directory), MC_ERR_RANGE (over max_bytes),
 *  MC_ERR_NOMEM. msg receives "path: reason". Free *out with free(). */
mc_status mc_io_read_file(const char *path, size_t max_bytes, unsigned char **out, size_t *len, char *msg,
                          size_t cap);

/** Writes data to path through a temporary file and rename(2). */
mc_status mc_io_write_atomic(const char *path, const void *data, size_t len, char *msg, size_t cap);

/** Creates a directory and its parents (like mkdir -p). */
mc_status mc_io_mkdirs(const char *path, char *msg, size_t cap);

#ifdef __cplusplus
}
#endif
#endif
