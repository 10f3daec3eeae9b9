/* Object masks: Otsu's threshold, the largest 8-connected piece with holes filled, and
 * its outer boundary traced along pixel edges. Depends on mc/contour.h. */
#include "mc/contour.h"
#include "../common/raster.h"

#include <limits.h>
#include <math.h>
#include <stdint.h>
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

/* A row's runs of pixels, [x0, x1] inclusive, in order along it: row y's are rs[y] to
 * rs[y + 1] - 1; par links each to its piece (union-find, a piece's root its least
 * index, so its first run in scan order) */
typedef struct {
    int *rs, *x0, *x1, *par;
} runs;

static int run_root(int *par, int r)
{
    while (par[r] != r) {
        par[r] = par[par[r]];
        r = par[r];
    }
    return r;
}

static void run_join(int *par, int a, int b)
{
    a = run_root(par, a);
    b = run_root(par, b);
    if (a < b)
        par[b] = a;
    else if (b < a)
        par[a] = b;
}

/* joins each run to the runs of the row above it that touch it: sharing a column, or
 * with diag a corner too (8-connected) */
static void join_rows(const runs *R, int h, int diag)
{
    for (int y = 1; y < h; y++) {
        int i = R->rs[y - 1], j = R->rs[y];
        const int ie = R->rs[y], je = R->rs[y + 1];
        while (i < ie && j < je) {
            if (R->x1[i] + diag < R->x0[j])
                i++;
            else if (R->x1[j] + diag < R->x0[i])
                j++;
            else {
                run_join(R->par, i, j);
                if (R->x1[i] < R->x1[j])
                    i++;
                else
                    j++;
            }
        }
    }
}

/* The pieces as runs: a row at a time, the runs of the mask's set pixels (8-connected)
 * and then, for the holes, the runs between the largest piece's (4-connected): a gap
 * that is joined to a run at the image's border is outside, the rest is filled. The
 * same result as labelling pixel by pixel: pieces numbered in scan order of their first
 * pixel (a piece's first run), the first of the largest kept. */
mc_status mc_mask_largest(unsigned char *mask, int w, int h, int *scratch, size_t *out_area, int *out_touches,
                          size_t *out_second)
{
    if (!mask || !scratch || w < 1 || h < 1)
        return MC_ERR_INVALID_ARG;
    const size_t N = (size_t)w * h;
    size_t np = 0; /* the set pixels' runs */
    for (int y = 0; y < h; y++) {
        const unsigned char *row = mask + (size_t)y * w;
        for (int x = 0; x < w; x++)
            np += row[x] && (x == 0 || !row[x - 1]);
    }
    /* ints: the pieces' runs (rows, x0, x1, par), then the gaps' runs (rows, x0, x1,
     * par, and whether outside), at most np + h of them, whose room first holds each
     * root's size (two ints a run, 8-aligned); the scratch if that fits, as it does
     * unless the mask is speckled */
    const size_t ng = np + (size_t)h;
    const size_t need = ((size_t)h + 1) + 3 * np + ((size_t)h + 1) + 5 * ng + 2;
    if (np > (size_t)INT_MAX / 8 || ng > (size_t)INT_MAX / 8)
        return MC_ERR_RANGE;
    int *own = NULL, *sp = scratch;
    if (need > 2 * N) {
        if (!(own = malloc(need * sizeof *own)))
            return MC_ERR_NOMEM;
        sp = own;
    }
    runs P = {sp, sp + h + 1, sp + h + 1 + np, sp + h + 1 + 2 * np};
    int *tail = sp + h + 1 + 3 * np;
    int n = 0;
    for (int y = 0; y < h; y++) {
        const unsigned char *row = mask + (size_t)y * w;
        P.rs[y] = n;
        for (int x = 0; x < w; x++)
            if (row[x]) {
                P.x0[n] = x;
                while (x + 1 < w && row[x + 1])
                    x++;
                P.x1[n] = x;
                P.par[n] = n;
                n++;
            }
    }
    P.rs[h] = n;
    join_rows(&P, h, 1);
    /* the pieces' sizes at their roots, then the largest in scan order (a piece's root
     * is its first run, so the roots come in the order of their first pixels) */
    long long *size = (long long *)(void *)(((uintptr_t)tail + 7) & ~(uintptr_t)7);
    for (int r = 0; r < n; r++)
        size[r] = 0;
    for (int r = 0; r < n; r++)
        size[run_root(P.par, r)] += P.x1[r] - P.x0[r] + 1;
    int best = -1;
    size_t best_size = 0, second_size = 0;
    for (int r = 0; r < n; r++)
        if (P.par[r] == r) {
            const size_t sz = (size_t)size[r];
            if (sz > best_size) {
                second_size = best_size;
                best_size = sz;
                best = r;
            } else if (sz > second_size)
                second_size = sz;
        }
    /* the gaps between the piece's runs, joined 4-connected; outside where joined to one
     * at the border */
    int *gs = tail, *gx0 = gs + h + 1, *gx1 = gx0 + ng, *gpar = gx1 + ng, *gout = gpar + ng;
    runs G = {gs, gx0, gx1, gpar};
    int touches = 0, m = 0;
    for (int y = 0; y < h; y++) {
        G.rs[y] = m;
        int x = 0; /* the next column not yet in a gap or the piece */
        for (int r = P.rs[y]; r <= P.rs[y + 1]; r++) {
            const int on = r < P.rs[y + 1] && best >= 0 && run_root(P.par, r) == best;
            if (r < P.rs[y + 1] && !on)
                continue;
            const int end = on ? P.x0[r] : w; /* the gap runs to the piece's run, or the row's end */
            if (end > x) {
                gx0[m] = x;
                gx1[m] = end - 1;
                gpar[m] = m;
                gout[m] = y == 0 || y == h - 1 || x == 0 || end == w;
                m++;
            }
            if (on) {
                touches |= y == 0 || y == h - 1 || P.x0[r] == 0 || P.x1[r] == w - 1;
                x = P.x1[r] + 1;
            }
        }
    }
    G.rs[h] = m;
    join_rows(&G, h, 0);
    for (int g = 0; g < m; g++)
        if (gout[g])
            gout[run_root(gpar, g)] = 1;
    /* the piece and its holes: every pixel but the outside's gaps */
    size_t area = N;
    memset(mask, best >= 0 ? 1 : 0, N);
    if (best >= 0)
        for (int y = 0; y < h; y++)
            for (int g = G.rs[y]; g < G.rs[y + 1]; g++)
                if (gout[run_root(gpar, g)]) {
                    memset(mask + (size_t)y * w + gx0[g], 0, (size_t)(gx1[g] - gx0[g] + 1));
                    area -= (size_t)(gx1[g] - gx0[g] + 1);
                }
    if (best < 0)
        area = 0;
    free(own);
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
