/* Small helpers the command files share: exit codes, usage errors, argument parsing.
 * Header-only; depends on mc/status.h. */
#ifndef MC_APP_CLI_H
#define MC_APP_CLI_H

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>

#include "mc/status.h"

#define EXIT_RUNTIME 1
#define EXIT_USAGE 2

static inline int usage_error(const char *cmd, const char *fmt, const char *arg)
{
    fprintf(stderr, "morphcam %s: ", cmd);
    fprintf(stderr, fmt, arg ? arg : "");
    fprintf(stderr, "\n(see 'morphcam %s --help')\n", cmd);
    return EXIT_USAGE;
}

/* Exit code for a status: bad input is 2, the rest 1. */
static inline int exit_for(mc_status st)
{
    return (st == MC_ERR_FORMAT || st == MC_ERR_UNSUPPORTED || st == MC_ERR_RANGE || st == MC_ERR_INVALID_ARG ||
            st == MC_ERR_IO)
               ? EXIT_USAGE
               : EXIT_RUNTIME;
}

static inline int parse_size(const char *s, size_t *out)
{
    char *end;
    errno = 0;
    unsigned long long v = strtoull(s, &end, 10);
    if (errno || end == s || *end || v == 0)
        return 0;
    *out = (size_t)v;
    return 1;
}

static inline int parse_pos(const char *s, double *out)
{
    char *end;
    double v = strtod(s, &end);
    if (end == s || *end || !(v > 0) || v > 1e9)
        return 0;
    *out = v;
    return 1;
}

/* Commands defined outside main.c. */
int mc_cmd_run(int argc, char **argv);
int mc_cmd_deform(int argc, char **argv);
int mc_cmd_demo(int argc, char **argv);

#endif
