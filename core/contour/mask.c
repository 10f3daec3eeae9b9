/* Object masks: Otsu's threshold, the largest 8-connected piece with holes filled, and
 * its outer boundary traced along pixel edges. Depends on mc/contour.h. */
#include "mc/contour.h"
#include "../common/raster.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

float mc_otsu_threshold(const mc_plane *p)
{
    double hist[256] = {0};
    size_t n = 0;
    for (int y = 0; y < p->h; y++)
        for (int x = 0; x < p->w; x++) {
            float v = p->data[(size_t)y * p->stride + x];
            int b = v <= 0 ? 0 : v >= 1 ? 255 : (int)(v * 255.0f + 0.5f);
            hist[b]++;
            n++;
        }
    double sum = 0;
    for (int i = 0; i < 256; i++)
        sum += i * hist[i];
    double wb = 0, sb = 0, best = -1;
    int t = 127;
    for (int i = 0; i < 256; i++) {
        wb += hist[i];
        if (wb == 0)
            continue;
        double wf = (double)n - wb;
        if (wf == 0)
            break;
        sb += i * hist[i];
        double mb = sb / wb, mf = (sum - sb) / wf;
        double between = wb * wf * (mb - mf) * (mb - mf);
        if (between > best) {
            best = between;
            t = i;
        }
    }
    return (t + 0.5f) / 255.0f;
}

mc_status mc_mask_largest(unsigned char *mask, int w, int h, int *scratch, size_t *out_area, int *out_touches,
                          size_t *out_second)
{
    if (!mask || !scratch || w < 1 || h < 1)
        return MC_ERR_INVALID_ARG;
    size_t N = (size_t)w * h;
    int *label = scratch, *stack = scratch + N;
    for (size_t i = 0; i < N; i++)
        label[i] = mask[i] ? 0 : -1;
    int id = 0, best = 0;
    size_t best_size = 0, second_size = 0;
    for (size_t s = 0; s < N; s++) {
        if (label[s] != 0)
            continue;
        id++;
        size_t size = 0, sp = 0;
        stack[sp++] = (int)s;
        label[s] = id;
        while (sp) {
            int c = stack[--sp];
            size++;
            int x = c % w, y = c / w;
            for (int dy = -1; dy <= 1; dy++)
                for (int dx = -1; dx <= 1; dx++) {
                    int a = x + dx, b = y + dy;
                    if (a < 0 || b < 0 || a >= w || b >= h)
                        continue;
                    int q = b * w + a;
                    if (label[q] == 0) {
                        label[q] = id;
                        stack[sp++] = q;
                    }
                }
        }
        if (size > best_size) {
            second_size = best_size;
            best_size = size;
            best = id;
        } else if (size > second_size)
            second_size = size;
    }
    /* keep the piece, then fill what the outside cannot reach (4-connected) */
    for (size_t i = 0; i < N; i++)
        mask[i] = best && label[i] == best;
    for (size_t i = 0; i < N; i++)
        label[i] = 0;
    size_t sp = 0;
    int touches = 0;
    for (int x = 0; x < w; x++)
        for (int k = 0; k < 2; k++) {
            int q = (k ? h - 1 : 0) * w + x;
            touches |= mask[q];
            if (!mask[q] && !label[q]) {
                label[q] = 1;
                stack[sp++] = q;
            }
        }
    for (int y = 0; y < h; y++)
        for (int k = 0; k < 2; k++) {
            int q = y * w + (k ? w - 1 : 0);
            touches |= mask[q];
            if (!mask[q] && !label[q]) {
                label[q] = 1;
                stack[sp++] = q;
            }
        }
    while (sp) {
        int c = stack[--sp];
        int x = c % w, y = c / w;
        const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
        for (int k = 0; k < 4; k++) {
            int a = x + dx[k], b = y + dy[k];
            if (a < 0 || b < 0 || a >= w || b >= h)
                continue;
            int q = b * w + a;
            if (!mask[q] && !label[q]) {
                label[q] = 1;
                stack[sp++] = q;
            }
        }
    }
    size_t area = 0;
    for (size_t i = 0; i < N; i++) {
        mask[i] = !label[i];
        area += mask[i];
    }
    if (!best)
        for (size_t i = 0; i < N; i++)
            mask[i] = 0, area = 0;
    if (out_area)
        *out_area = area;
    if (out_touches)
        *out_touches = touches;
    if (out_second)
        *out_second = second_size;
    return MC_OK;
}

mc_status mc_mask_trace(const unsigned char *mask, int w, int h, double *xy, size_t cap, size_t *count)
{
    if (!mask || !count || w < 1 || h < 1)
        return MC_ERR_INVALID_ARG;
    size_t n = mc_raster_trace(mask, w, h, NULL, 0);
    *count = n;
    if (n == 0)
        return MC_ERR_NUMERIC;
    if (!xy)
        return MC_OK;
    if (n > cap)
        return MC_ERR_RANGE;
    int *c = malloc(2 * n * sizeof *c);
    if (!c)
        return MC_ERR_NOMEM;
    mc_raster_trace(mask, w, h, c, n);
    /* corner (i, j) of pixel (i, j) lies at (i - 0.5, j - 0.5) in pixel-centre coordinates */
    for (size_t k = 0; k < n; k++) {
        xy[2 * k] = c[2 * k] - 0.5;
        xy[2 * k + 1] = c[2 * k + 1] - 0.5;
    }
    free(c);
    return MC_OK;
}
