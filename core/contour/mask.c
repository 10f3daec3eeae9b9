/* Object masks: Otsu's threshold, the largest 8-connected piece with holes filled, and
 * its outer boundary traced along pixel edges. Depends on mc/contour.h. */
#include "mc/contour.h"
#include "../common/raster.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

float mc_otsu_threshold(const mc_plane *p)
{
    /* counted in integer histograms, four per thread (pixel x into x % 4's: a backdrop
     * puts most pixels in a few bins, and one histogram would wait on its last
     * increment), then summed: the same counts */
    size_t total[256] = {0};
#pragma omp parallel
    {
        size_t part[4][256] = {{0}};
#pragma omp for schedule(static) nowait
        for (int y = 0; y < p->h; y++) {
            const float *row = p->data + (size_t)y * p->stride;
            for (int x = 0; x < p->w; x++) {
                float v = row[x];
                int b = !(v > 0) ? 0 : v >= 1 ? 255 : (int)(v * 255.0f + 0.5f); /* (NaN: 0) */
                part[x & 3][b]++;
            }
        }
#pragma omp critical(mc_otsu_hist)
        for (int i = 0; i < 256; i++)
            total[i] += part[0][i] + part[1][i] + part[2][i] + part[3][i];
    }
    double hist[256];
    for (int i = 0; i < 256; i++)
        hist[i] = (double)total[i];
    size_t n = p->w > 0 && p->h > 0 ? (size_t)p->w * (size_t)p->h : 0;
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

/* labels with id the run of pixels with label `from` in row through x; *l gets its
 * first column; returns its length */
static int label_run(int *row, int w, int x, int from, int id, int *l)
{
    int a = x, b = x;
    while (a > 0 && row[a - 1] == from)
        a--;
    while (b + 1 < w && row[b + 1] == from)
        b++;
    for (int t = a; t <= b; t++)
        row[t] = id;
    *l = a;
    return b - a + 1;
}

/* Span flood: labels with `id` the run of pixels with label `from` through (x, y) and
 * every run reached from it (rows above and below, over the run's columns, widened by
 * one each side when diag: 8-connected, else 4-connected); returns the pixels labelled.
 * The stack holds one int per run (a run's first pixel), at most w h / 2 of them. */
static size_t span_fill(int *label, int w, int h, int x, int y, int from, int id, int diag, int *stack)
{
    size_t sp = 0;
    int l;
    size_t count = (size_t)label_run(label + (size_t)y * w, w, x, from, id, &l);
    stack[sp++] = y * w + l;
    while (sp) {
        int c = stack[--sp];
        int cy = c / w, cx = c - cy * w, ce = cx;
        const int *crow = label + (size_t)cy * w;
        while (ce + 1 < w && crow[ce + 1] == id)
            ce++;
        int a = diag && cx > 0 ? cx - 1 : cx, b = diag && ce + 1 < w ? ce + 1 : ce;
        for (int dy = -1; dy <= 1; dy += 2) {
            int ny = cy + dy;
            if (ny < 0 || ny >= h)
                continue;
            int *nrow = label + (size_t)ny * w;
            for (int q = a; q <= b; q++) {
                if (nrow[q] != from)
                    continue;
                int len = label_run(nrow, w, q, from, id, &l);
                count += (size_t)len;
                stack[sp++] = ny * w + l;
                q = l + len - 1;
            }
        }
    }
    return count;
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
    /* the pieces, numbered in scan order of their first pixel */
    for (size_t s = 0; s < N; s++) {
        if (label[s] != 0)
            continue;
        id++;
        size_t size = span_fill(label, w, h, (int)(s % (size_t)w), (int)(s / (size_t)w), 0, id, 1, stack);
        if (size > best_size) {
            second_size = best_size;
            best_size = size;
            best = id;
        } else if (size > second_size)
            second_size = size;
    }
    /* keep the piece, then fill what the outside cannot reach (4-connected): the
     * outside is labelled 1 from every border pixel off the piece */
    int touches = 0;
    for (size_t i = 0; i < N; i++) {
        mask[i] = best && label[i] == best;
        label[i] = mask[i] ? -1 : 0;
    }
    for (int x = 0; x < w; x++)
        for (int k = 0; k < 2; k++) {
            int y = k ? h - 1 : 0;
            touches |= mask[(size_t)y * w + x];
            if (label[(size_t)y * w + x] == 0)
                span_fill(label, w, h, x, y, 0, 1, 0, stack);
        }
    for (int y = 0; y < h; y++)
        for (int k = 0; k < 2; k++) {
            int x = k ? w - 1 : 0;
            touches |= mask[(size_t)y * w + x];
            if (label[(size_t)y * w + x] == 0)
                span_fill(label, w, h, x, y, 0, 1, 0, stack);
        }
    for (size_t i = 0; i < N; i++)
        label[i] = label[i] == 1;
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
