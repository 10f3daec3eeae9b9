/* mc_status names and the diagnostics helpers shared by the codecs.
 * Depends on libc only. */
#include "mc/status.h"
#include "diag.h"

#include <stdarg.h>
#include <stdio.h>

const char *mc_status_str(mc_status s)
{
    switch (s) {
    case MC_OK: return "ok";
    case MC_ADJUSTED: return "adjusted";
    case MC_ERR_INVALID_ARG: return "invalid argument";
    case MC_ERR_IO: return "i/o error";
    case MC_ERR_FORMAT: return "format error";
    case MC_ERR_DEVICE: return "device error";
    case MC_ERR_NOMEM: return "out of memory";
    case MC_ERR_UNSUPPORTED: return "unsupported";
    case MC_ERR_RANGE: return "out of range";
    case MC_ERR_NUMERIC: return "numeric error";
    }
    return "unknown status";
}

mc_status mc_diag_fail(mc_diag *d, mc_status s, unsigned long line, const char *fmt, ...)
{
    if (d) {
        va_list ap;
        va_start(ap, fmt);
        d->line = line;
        vsnprintf(d->message, sizeof d->message, fmt, ap);
        va_end(ap);
    }
    return s;
}

void mc_diag_warn(mc_diag *d, unsigned long line, const char *fmt, ...)
{
    if (!d)
        return;
    d->warning_count++;
    if (d->warn) {
        char msg[256];
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(msg, sizeof msg, fmt, ap);
        va_end(ap);
        d->warn(d->user, line, msg);
    }
}
