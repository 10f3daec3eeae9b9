/* Bounded reads and atomic writes. Depends on POSIX. */
#define _POSIX_C_SOURCE 200809L
#include "io.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

mc_status mc_io_read_file(const char *path, size_t max_bytes, unsigned char **out, size_t *len, char *msg, size_t cap)
{
    *out = NULL;
    *len = 0;
    int fd = open(path, O_RDONLY);
    if (fd < 0) {
        snprintf(msg, cap, "%s: %s", path, strerror(errno));
        return MC_ERR_IO;
    }
    struct stat st;
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        snprintf(msg, cap, "%s: not a regular file", path);
        close(fd);
        return MC_ERR_IO;
    }
    if ((unsigned long long)st.st_size > (unsigned long long)max_bytes) {
        snprintf(msg, cap, "%s: %lld bytes is over the %zu-byte limit for an input", path, (long long)st.st_size,
                 max_bytes);
        close(fd);
        return MC_ERR_RANGE;
    }
    size_t n = (size_t)st.st_size;
    unsigned char *b = malloc(n + 1);
    if (!b) {
        close(fd);
        snprintf(msg, cap, "%s: out of memory", path);
        return MC_ERR_NOMEM;
    }
    size_t got = 0;
    while (got < n) {
        ssize_t r = read(fd, b + got, n - got);
        if (r < 0 && errno == EINTR)
            continue;
        if (r <= 0) {
            snprintf(msg, cap, "%s: read failed: %s", path, r < 0 ? strerror(errno) : "file shrank");
            free(b);
            close(fd);
            return MC_ERR_IO;
        }
        got += (size_t)r;
    }
    close(fd);
    b[n] = 0;
    *out = b;
    *len = n;
    return MC_OK;
}

mc_status mc_io_write_atomic(const char *path, const void *data, size_t len, char *msg, size_t cap)
{
    size_t pl = strlen(path);
    char *tmp = malloc(pl + 16);
    if (!tmp)
        return MC_ERR_NOMEM;
    snprintf(tmp, pl + 16, "%s.tmpXXXXXX", path);
    int fd = mkstemp(tmp);
    if (fd < 0) {
        snprintf(msg, cap, "%s: cannot create a temporary file: %s", path, strerror(errno));
        free(tmp);
        return MC_ERR_IO;
    }
    const unsigned char *p = data;
    size_t done = 0;
    while (done < len) {
        ssize_t w = write(fd, p + done, len - done);
        if (w < 0 && errno == EINTR)
            continue;
        if (w <= 0) {
            snprintf(msg, cap, "%s: write failed: %s", path, strerror(errno));
            close(fd);
            unlink(tmp);
            free(tmp);
            return MC_ERR_IO;
        }
        done += (size_t)w;
    }
    fchmod(fd, 0644);
    if (fsync(fd) != 0 || close(fd) != 0) {
        snprintf(msg, cap, "%s: cannot flush: %s", path, strerror(errno));
        unlink(tmp);
        free(tmp);
        return MC_ERR_IO;
    }
    if (rename(tmp, path) != 0) {
        snprintf(msg, cap, "%s: cannot rename the temporary file: %s", path, strerror(errno));
        unlink(tmp);
        free(tmp);
        return MC_ERR_IO;
    }
    free(tmp);
    return MC_OK;
}

mc_status mc_io_mkdirs(const char *path, char *msg, size_t cap)
{
    char buf[4096];
    size_t n = strlen(path);
    if (n == 0 || n >= sizeof buf) {
        snprintf(msg, cap, "%s: bad directory name", path);
        return MC_ERR_INVALID_ARG;
    }
    memcpy(buf, path, n + 1);
    for (size_t i = 1; i <= n; i++) {
        if (buf[i] == '/' || buf[i] == 0) {
            char c = buf[i];
            buf[i] = 0;
            if (mkdir(buf, 0755) != 0 && errno != EEXIST) {
                snprintf(msg, cap, "%s: cannot create: %s", buf, strerror(errno));
                return MC_ERR_IO;
            }
            buf[i] = c;
        }
    }
    return MC_OK;
}
