/* morphcam status codes: the one result enum every module returns.
 * Depends on nothing. */
#ifndef MC_STATUS_H
#define MC_STATUS_H

#ifdef __cplusplus
extern "C" {
#endif

/** Result of every fallible morphcam function. 0 is success, MC_ADJUSTED means
 *  done but a request was changed (the caller can read what changed), negative
 *  values are errors. */
typedef enum mc_status {
    MC_OK = 0,
    MC_ADJUSTED = 1,
    MC_ERR_INVALID_ARG = -1, /* a contract violation by the caller */
    MC_ERR_IO = -2,          /* reading or writing a file failed */
    MC_ERR_FORMAT = -3,      /* input data is malformed */
    MC_ERR_DEVICE = -4,      /* a camera or other device failed */
    MC_ERR_NOMEM = -5,       /* an allocation failed */
    MC_ERR_UNSUPPORTED = -6, /* valid input that morphcam does not handle */
    MC_ERR_RANGE = -7,       /* a value is out of the accepted range */
    MC_ERR_NUMERIC = -8      /* NaN/Inf or a singular system */
} mc_status;

/** Static, human-readable name of a status ("ok", "format error", ...). Never NULL. */
const char *mc_status_str(mc_status s);

/** Diagnostics filled by parsers: the first error with its 1-based line (0 when the
 *  input has no lines, e.g. binary STL, where byte_offset is used), and a warning
 *  callback for things a CAE pre-processor would warn about. Zero-initialise; the
 *  warn callback is optional. */
typedef struct mc_diag {
    unsigned long line;        /* line of the error, 1-based; 0 = not line based */
    unsigned long byte_offset; /* byte offset of the error in the buffer */
    char message[256];         /* what went wrong, without file name */
    unsigned long warning_count;
    void (*warn)(void *user, unsigned long line, const char *message);
    void *user;
} mc_diag;

#ifdef __cplusplus
}
#endif
#endif
