/* Step 2 of the method as one call: working-resolution edge map and object mask, the
 * mask's outline as the snake's start, GVF, the snake, and the subpixel polish on the
 * full-resolution edge map. Depends on mc/contour.h and libm; timing through
 * clock_gettime is the only OS call (monotonic clock, no I/O). */
#define _POSIX_C_SOURCE 200809L
#include "mc/contour.h"
#include "../common/polygon.h"
#include "vec.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now_ms(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return 1e3 * (double)t.tv_sec + 1e-6 * (double)t.tv_nsec;
}

void mc_contour_result_free(mc_contour_result *r)
{
    if (!r)
        return;
    free(r->xy);
    free(r->debug_edge);
    memset(r, 0, sizeof *r);
}

/* The first and last rows of a 0/1 mask with a pixel set (both -1 for an empty one) */
static void mask_rows(const unsigned char *m, int w, int h, int *y0, int *y1)
{
    *y0 = *y1 = -1;
    for (int y = 0; y < h; y++)
        if (memchr(m + (size_t)y * w, 1, (size_t)w)) {
            if (*y0 < 0)
                *y0 = y;
            *y1 = y;
        }
}

/* A highlight band as bright as the backdrop, where it runs out through the outline,
 * cuts a slit into the mask: a thin run of backdrop along the band, which the snake
 * would follow in. Per column, a gap of up to `gap` rows with the object above and below
 * it is a slit's cross-section; where such cross-sections run on along a row for `len`
 * columns or more (a slit, not a notch), they are filled, and with them the shorter runs
 * of the same slit that touch them from above or below (its slanted edge: SUV 720 with a
 * contact shadow kept a wedge one row tall, 17 columns long, and the snake went 20 px
 * in along it). Only over the object's upper 60 %: lower down a thin light gap between
 * the sill and a contact shadow is the floor's (open_floor_gaps). tmp: w * h bytes.
 * Returns the pixels filled. */
static size_t close_slits(unsigned char *m, int w, int h, int gap, int len, unsigned char *tmp)
{
    int y0, y1;
    mask_rows(m, w, h, &y0, &y1);
    if (y0 < 0)
        return 0;
    int ylim = y0 + (int)(0.6 * (y1 - y0));
    memset(tmp, 0, (size_t)w * h);
    for (int x = 0; x < w; x++)
        for (int y = y0 + 1; y <= ylim; y++) {
            if (m[(size_t)y * w + x] || !m[(size_t)(y - 1) * w + x])
                continue;
            int e = y;
            while (e < h && e - y < gap + 1 && !m[(size_t)e * w + x])
                e++;
            if (e < h && e - y <= gap && m[(size_t)e * w + x])
                for (int k = y; k < e; k++)
                    tmp[(size_t)k * w + x] = 1;
            y = e - 1;
        }
    size_t out = 0;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w;) {
            if (!tmp[(size_t)y * w + x]) {
                x++;
                continue;
            }
            int e = x;
            while (e < w && tmp[(size_t)y * w + e])
                e++;
            if (e - x >= len)
                for (int k = x; k < e; k++) {
                    m[(size_t)y * w + k] = 1;
                    tmp[(size_t)y * w + k] = 2;
                    out++;
                }
            x = e;
        }
    /* a shorter run of the same slit (its slanted edge) goes with it: one that touches
     * a filled run above or below, as many passes as a slit has rows */
    for (int pass = 0; pass < gap; pass++) {
        size_t more = 0;
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w;) {
                if (tmp[(size_t)y * w + x] != 1) {
                    x++;
                    continue;
                }
                int e = x, touch = 0;
                for (; e < w && tmp[(size_t)y * w + e] == 1; e++)
                    touch |= (y > 0 && tmp[(size_t)(y - 1) * w + e] == 2) || (y + 1 < h && tmp[(size_t)(y + 1) * w + e] == 2);
                if (touch)
                    for (int k = x; k < e; k++) {
                        m[(size_t)y * w + k] = 1;
                        tmp[(size_t)y * w + k] = 2;
                        more++;
                    }
                x = e;
            }
        out += more;
        if (!more)
            break;
    }
    return out;
}

/* Binary dilation (grow = 1) or erosion of a 0/1 mask by a square of radius r, as two
 * separable running-count passes; tmp holds w * h bytes. */
static void morph_square(unsigned char *m, int w, int h, int r, int grow, unsigned char *tmp)
{
    const int par = (size_t)w * h >= 65536;
#pragma omp parallel if (par)
    {
#pragma omp for schedule(static)
        for (int y = 0; y < h; y++) { /* rows into tmp */
            const unsigned char *row = m + (size_t)y * w;
            int cnt = 0;
            for (int x = 0; x < r && x < w; x++)
                cnt += row[x];
            for (int x = 0; x < w; x++) {
                if (x + r < w)
                    cnt += row[x + r];
                if (x - r - 1 >= 0)
                    cnt -= row[x - r - 1];
                int lo = x - r < 0 ? 0 : x - r, hi = x + r >= w ? w - 1 : x + r;
                tmp[(size_t)y * w + x] = grow ? cnt > 0 : cnt == hi - lo + 1;
            }
        }
        /* columns back into m: strips of 64, each row by row with a count per column
         * (the same counts as a walk down each column, in the rows' order in memory) */
#pragma omp for schedule(static)
        for (int xs = 0; xs < w; xs += 64) {
            const int nx = w - xs < 64 ? w - xs : 64;
            int cnt[64] = {0};
            for (int y = 0; y < r && y < h; y++)
                for (int k = 0; k < nx; k++)
                    cnt[k] += tmp[(size_t)y * w + xs + k];
            for (int y = 0; y < h; y++) {
                const unsigned char *add = y + r < h ? tmp + (size_t)(y + r) * w + xs : NULL,
                                    *sub = y - r - 1 >= 0 ? tmp + (size_t)(y - r - 1) * w + xs : NULL;
                const int lo = y - r < 0 ? 0 : y - r, hi = y + r >= h ? h - 1 : y + r, full = hi - lo + 1;
                unsigned char *out = m + (size_t)y * w + xs;
                if (add)
                    for (int k = 0; k < nx; k++)
                        cnt[k] += add[k];
                if (sub)
                    for (int k = 0; k < nx; k++)
                        cnt[k] -= sub[k];
                for (int k = 0; k < nx; k++)
                    out[k] = grow ? cnt[k] > 0 : cnt[k] == full;
            }
        }
    }
}

/* the k-th smallest of n floats (reorders them): Hoare's selection, O(n) expected */
static float quickselect(float *a, size_t n, size_t k)
{
    size_t lo = 0, hi = n - 1;
    while (lo < hi) {
        float pivot = a[lo + (hi - lo) / 2];
        size_t i = lo, j = hi;
        while (i <= j) {
            while (a[i] < pivot)
                i++;
            while (a[j] > pivot)
                j--;
            if (i <= j) {
                float t = a[i];
                a[i] = a[j];
                a[j] = t;
                i++;
                if (j == 0)
                    break;
                j--;
            }
        }
        if (k <= j)
            hi = j;
        else if (k >= i)
            lo = i;
        else
            break;
    }
    return a[k];
}

/* a float's bits as an unsigned key that orders as the floats do (-0 just below +0) */
static inline uint32_t float_key(float f)
{
    uint32_t b;
    memcpy(&b, &f, sizeof b);
    return b ^ ((uint32_t) - (int32_t)(b >> 31) | 0x80000000u);
}

/* the k-th smallest of n floats (k < n; reorders them). Many (a border's 30 000 pixels):
 * a radix selection, three passes over the keys' digits (11, 11 and 10 bits), each
 * keeping only the bucket that holds the k-th at the front; a branchy partition
 * mispredicts on every other element there. The same value as quickselect's (a zero's
 * sign aside). */
static float select_kth(float *a, size_t n, size_t k)
{
    if (n < 2048)
        return quickselect(a, n, k);
    static const int shift[3] = {21, 10, 0}, bits[3] = {11, 11, 10};
    size_t m = n;
    for (int pass = 0; pass < 3 && m > 1; pass++) {
        size_t hist[2048] = {0};
        const int sh = shift[pass];
        const uint32_t dm = (1u << bits[pass]) - 1;
        for (size_t i = 0; i < m; i++)
            hist[(float_key(a[i]) >> sh) & dm]++;
        uint32_t d = 0;
        size_t below = 0;
        while (below + hist[d] <= k)
            below += hist[d++];
        k -= below;
        size_t kept = 0;
        for (size_t i = 0; i < m; i++)
            if (((float_key(a[i]) >> sh) & dm) == d) {
                float t = a[kept];
                a[kept++] = a[i];
                a[i] = t;
            }
        m = kept;
    }
    return a[k]; /* the bucket's keys, and so its floats, are all the same */
}

/* The soft shadow a model casts on the floor differs from the backdrop and so lands in
 * the mask. A shadow pixel is the backdrop's own colour darkened (brightness ratio a in
 * [0.2, 0.95], chromatic distortion under 5 % of the backdrop's, as Horprasert et al.
 * model shadows), and a soft shadow fades in: its gradient stays small. A grey body
 * has the backdrop's colour too, but a sharp outline. So the shadow is what a flood
 * from outside the mask reaches through such pixels without crossing a sharp edge
 * (max gradient over the channels under grad_max per working pixel); it leaves the
 * mask. wc: smoothed working channels; bm: the backdrop model. Returns the pixels
 * removed. stack: 2 * w * h ints. */
static size_t remove_shadow(unsigned char *mask, const mc_plane *wc, int nc, const mc_plane *bm, double grad_max,
                            unsigned char *cand, unsigned char *tmp, int *stack)
{
    const int w = wc[0].w, h = wc[0].h;
    const float g2max = (float)(grad_max * grad_max);
    /* pre: 1 shadow-like, 3 a shadow's colour on a sharp edge, 0 neither */
    unsigned char *pre = (unsigned char *)(stack + (size_t)w * h);
#pragma omp parallel for schedule(static)
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            size_t i = (size_t)y * w + x;
            cand[i] = 1; /* outside the mask counts as smooth for the erosion below */
            pre[i] = 0;
            if (!mask[i])
                continue;
            cand[i] = 0;
            if (x == 0 || y == 0 || x == w - 1 || y == h - 1)
                continue;
            float ib = 0, bb = 0, g2 = 0, bv[4];
            for (int c = 0; c < nc; c++) {
                const float *d = wc[c].data;
                float v = d[i], b = bm[c].data[i];
                bv[c] = b;
                ib += v * b;
                bb += b * b;
                float gx = 0.5f * (d[i + 1] - d[i - 1]), gy = 0.5f * (d[i + (size_t)w] - d[i - (size_t)w]);
                float gg = gx * gx + gy * gy;
                if (gg > g2)
                    g2 = gg;
            }
            if (bb <= 1e-6f)
                continue;
            float a = ib / bb, cd = 0;
            if (a < 0.2f || a > 0.95f)
                continue;
            for (int c = 0; c < nc; c++) {
                float e = wc[c].data[i] - a * bv[c];
                cd += e * e;
            }
            if (cd > 0.05f * 0.05f * bb)
                continue;
            pre[i] = g2 > g2max ? 3 : 1;
            cand[i] = pre[i] == 1;
        }
    /* a candidate keeps two pixels from any sharp edge: where a highlight band runs
     * into the outline, their gradients can cancel in a spot */
    morph_square(cand, w, h, 2, 0, tmp);
    for (size_t i = 0; i < (size_t)w * h; i++)
        cand[i] &= mask[i];
    /* flood from every candidate beside a pixel outside the mask (4-connected), one
     * piece at a time (a queue, so each piece's pixels stay listed): a piece is a
     * shadow only if it is smaller than a quarter of the object and lies in its lower
     * part (a shadow falls on the floor; a pale body panel that matches a darkened
     * backdrop is neither), or if it is small (under 2 % of the object: a plan view's
     * shadow peeking out beside a leaf). A long floor shadow, its centroid in the bottom
     * quarter, may be up to half the object */
    size_t area = 0, removed = 0, tail = 0;
    int ytop = h, ybot = -1;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++)
            if (mask[(size_t)y * w + x]) {
                area++;
                if (y < ytop) ytop = y;
                ybot = y;
            }
    for (int y = 1; y < h - 1; y++)
        for (int x = 1; x < w - 1; x++) {
            size_t s0 = (size_t)y * w + x;
            if (cand[s0] != 1 || (mask[s0 - 1] && mask[s0 + 1] && mask[s0 - (size_t)w] && mask[s0 + (size_t)w]))
                continue;
            size_t head = tail, start = tail;
            stack[tail++] = (int)s0;
            cand[s0] = 2;
            double ysum = 0;
            while (head < tail) {
                int i = stack[head++];
                ysum += i / w;
                const int nb[4] = {i - 1, i + 1, i - w, i + w};
                for (int k = 0; k < 4; k++)
                    if (cand[nb[k]] == 1) {
                        cand[nb[k]] = 2;
                        stack[tail++] = nb[k];
                    }
            }
            size_t pa = tail - start;
            double yc = (ysum / pa - ytop) / (ybot - ytop + 1);
            int shadow = pa * 50 < area || (pa * 4 < area && yc > 0.5) || (pa * 2 < area && yc > 0.75);
            for (size_t q = start; q < tail; q++) {
                if (shadow) {
                    mask[stack[q]] = 0;
                    removed++;
                } else
                    cand[stack[q]] = 3; /* visited, kept */
            }
        }
    /* the erosion gated the flood; what it held back beside the shadow goes too, and
     * so does the shadow's side of a sharp edge (it blends into a dark tyre) */
    for (int pass = 0; pass < 4; pass++) {
        size_t marked = 0;
        /* (a pixel reads its neighbours' cand, which only the loop after writes) */
#pragma omp parallel for schedule(static) reduction(+ : marked)
        for (int y = 1; y < h - 1; y++)
            for (int x = 1; x < w - 1; x++) {
                size_t i = (size_t)y * w + x;
                if (!mask[i] || !(pre[i] == 1 || (pre[i] == 3 && pass >= 2)))
                    continue;
                if (cand[i - 1] == 2 || cand[i + 1] == 2 || cand[i - (size_t)w] == 2 || cand[i + (size_t)w] == 2) {
                    pre[i] = 2;
                    marked++;
                }
            }
        if (!marked)
            continue;
#pragma omp parallel for schedule(static) reduction(+ : removed)
        for (size_t i = 0; i < (size_t)w * h; i++)
            if (pre[i] == 2 && mask[i]) {
                mask[i] = 0;
                cand[i] = 2;
                removed++;
            }
    }
    return removed;
}

typedef struct pocket_line {
    int dir, i;  /* the side (as fill_pockets) and the column or row there */
    int y0, y1;  /* the new edge and the end of the marks, working px into the object */
    int ymark;   /* where the marks begin */
    int chroma;  /* the new edge was found by its chroma (or next to such a line) */
} pocket_line;

/* index of (x along the side, y into the object) for fill_pockets' side dir */
static inline size_t pocket_idx(int dir, int W, int x, int y)
{
    return dir == 0 ? (size_t)y * W + x : dir == 1 ? (size_t)x * W + y : (size_t)x * W + (W - 1 - y);
}

/* the colour structure tensor (gxx, gyy, gxy) at (x, y) in fill_pockets' frame; with
 * chroma, of the chroma only: each channel's gradient less the channels' mean one, so
 * a change of brightness alone (a highlight band's edge, a shadow) has none */
static void pocket_tensor(const mc_plane *wc, int nc, int dir, int x, int y, float t[3], int chroma)
{
    const int W = wc[0].w;
    float gx[4], gy[4], mx = 0, my = 0;
    for (int c = 0; c < nc; c++) {
        const float *d = wc[c].data; /* stride W */
        gx[c] = 0.5f * (d[pocket_idx(dir, W, x + 1, y)] - d[pocket_idx(dir, W, x - 1, y)]);
        gy[c] = 0.5f * (d[pocket_idx(dir, W, x, y + 1)] - d[pocket_idx(dir, W, x, y - 1)]);
        mx += gx[c] / nc;
        my += gy[c] / nc;
    }
    if (!chroma)
        mx = my = 0;
    t[0] = t[1] = t[2] = 0;
    for (int c = 0; c < nc; c++) {
        t[0] += (gx[c] - mx) * (gx[c] - mx);
        t[1] += (gy[c] - my) * (gy[c] - my);
        t[2] += (gx[c] - mx) * (gy[c] - my);
    }
}

/* Sum over the channels of the squared gradient (gx, gy per channel); with chroma,
 * of each channel's less the channels' mean: the structure tensor's trace */
static float grad_trace(const float *gx, const float *gy, int nc, int chroma)
{
    float mx = 0, my = 0, a = 0;
    for (int c = 0; c < nc; c++) {
        mx += chroma ? gx[c] / nc : 0;
        my += chroma ? gy[c] / nc : 0;
    }
    for (int c = 0; c < nc; c++)
        a += (gx[c] - mx) * (gx[c] - mx) + (gy[c] - my) * (gy[c] - my);
    return a;
}

/* A sharp edge at (x, y) of fill_pockets' frame, not a soft shadow's: 2 px out from
 * it across the edge (the structure tensor t's direction, whatever the march's), the
 * gradient (of the chroma only, with chroma) is under half the peak's (its square
 * under a quarter of the peak's, a) */
static int sharp_peak(const mc_plane *wc, int nc, int dir, int x, int y, const float t[3], float a, int chroma)
{
    double th = 0.5 * atan2(2.0 * t[2], (double)t[0] - t[1]), cx = cos(th), cy = sin(th);
    if (cy > 0 || (cy == 0 && cx > 0)) { /* outward: towards the march's start */
        cx = -cx;
        cy = -cy;
    }
    float to[3];
    pocket_tensor(wc, nc, dir, x + (int)lround(2 * cx), y + (int)lround(2 * cy), to, chroma);
    return to[0] + to[1] <= 0.25f * a;
}

/* the least chroma (against the backdrop) that a sliver must show: 4/255 */
static const double SLIVER_CHROMA = 0.015;

/* A grey body's sliver under a band as bright as the backdrop still has the body's
 * tint: between the chroma edge at row y and the mask's top (column x, rows into the
 * object), the chroma of the residual against the backdrop model wb is half the body's
 * just inside the mask or more, points the same way (cosine 0.8 or more) and is
 * SLIVER_CHROMA or more. A dark body's blurred edge or a JPEG fringe outside a
 * clay body fails it. */
static int chroma_sliver(const mc_plane *wc, const mc_plane *wb, int nc, int dir, int x, int y, int ytop, int h)
{
    const int W = wc[0].w;
    double sv[4] = {0}, bv[4] = {0}, sm = 0, bm = 0;
    int ns = 0, nb = 0;
    for (int yy = y + 1; yy < ytop; yy++, ns++)
        for (int c = 0; c < nc; c++)
            sv[c] += wc[c].data[pocket_idx(dir, W, x, yy)] - wb[c].data[pocket_idx(dir, W, x, yy)];
    for (int yy = ytop + 1; yy <= ytop + 3 && yy < h; yy++, nb++)
        for (int c = 0; c < nc; c++)
            bv[c] += wc[c].data[pocket_idx(dir, W, x, yy)] - wb[c].data[pocket_idx(dir, W, x, yy)];
    if (!ns || !nb)
        return 0;
    for (int c = 0; c < nc; c++) {
        sv[c] /= ns;
        bv[c] /= nb;
        sm += sv[c] / nc;
        bm += bv[c] / nc;
    }
    double ss = 0, bb = 0, sb = 0;
    for (int c = 0; c < nc; c++) {
        ss += (sv[c] - sm) * (sv[c] - sm);
        bb += (bv[c] - bm) * (bv[c] - bm);
        sb += (sv[c] - sm) * (bv[c] - bm);
    }
    return ss >= 0.25 * bb && sb >= 0.8 * sqrt(ss * bb) && sqrt(ss) >= SLIVER_CHROMA;
}

/* Where the chroma marks a sliver: the first sharp peak of the chroma gradient (at
 * g_c or more, sharp_peak's test) marching in from row y0
 * of column x, 3 px or more outside the mask's top, with chroma_sliver's colour under
 * it. Returns its row, or -1. */
static int chroma_edge(const mc_plane *wc, const mc_plane *wb, int nc, int dir, int x, int y0, int ytop, int w, int h,
                       float g_c)
{
    float prev = 0;
    for (int y = y0; y < ytop - 1 && y < h - 2; y++) {
        float t[3], tn[3];
        pocket_tensor(wc, nc, dir, x, y, t, 1);
        pocket_tensor(wc, nc, dir, x, y + 1, tn, 1);
        float a = t[0] + t[1], b = tn[0] + tn[1];
        if (a >= g_c * g_c && a >= prev && a >= b) {
            if (y < 3 || y >= h - 3 || x < 3 || x >= w - 3 || ytop - y < 3)
                return -1;
            return sharp_peak(wc, nc, dir, x, y, t, a, 1) && chroma_sliver(wc, wb, nc, dir, x, y, ytop, h) ? y : -1;
        }
        prev = a;
    }
    return -1;
}

/* The chroma edges' columns (cc[x] set) as runs: gaps of up to 3 columns beside one,
 * between peaks that agree to 2 px, are joined (and count as chroma); in a run of
 * peaks shorter than 8 columns, or with fewer than 5 chroma columns, the chroma
 * columns are dropped: a few stray ones at a luminance run's end move the snake more
 * than they mend. */
static void chroma_runs(int *ypk, unsigned char *cc, const int *ytop, int w)
{
    for (int x = 1; x + 1 < w; x++)
        if (ypk[x] < 0 && ypk[x - 1] >= 0) {
            int e = x;
            while (e < w && ypk[e] < 0 && e - x < 3)
                e++;
            if (e < w && ypk[e] >= 0 && (cc[e] || cc[x - 1]) && abs(ypk[e] - ypk[x - 1]) <= 2)
                for (int k = x; k < e; k++) {
                    int yi = (int)lround(ypk[x - 1] + (double)(k - x + 1) / (e - x + 1) * (ypk[e] - ypk[x - 1]));
                    if (ytop[k] - yi >= 3) {
                        ypk[k] = yi;
                        cc[k] = 1;
                    }
                }
        }
    for (int x = 0; x < w;) {
        if (ypk[x] < 0) {
            x++;
            continue;
        }
        int e = x + 1, nch = cc[x];
        while (e < w && ypk[e] >= 0 && abs(ypk[e] - ypk[e - 1]) <= 2)
            nch += cc[e++];
        if (nch && (e - x < 8 || nch < 5))
            for (int k = x; k < e; k++)
                if (cc[k]) {
                    cc[k] = 0;
                    ypk[k] = -1;
                }
        x = e;
    }
}

/* A highlight band as bright as the backdrop, where it meets the outline, takes a
 * sliver of the body out of the mask: the mask's edge dips under the outline, down to
 * the band's lower edge. Seen from outside, the backdrop is smooth and the first sharp
 * edge is the outline, however faint. So each column (dir 0, from the top) or row
 * (dir 1 from the left, 2 from the right, over the object's upper half only: a
 * shadow lies on the floor) is marched in from a little outside the mask's convex
 * hull. Where the first peak of the colour gradient (smoothed working channels) at
 * g_min or more is sharp (2 px outward across the edge, along the structure tensor's
 * direction, the gradient is under half the peak's: no soft shadow's), lies 3 px
 * or more outside the mask, in a line under the hull, and 3 such lines or more agree
 * to 2 px, the mask is filled in from that edge. On either side, where the faint edge
 * runs into the band's, the fill goes on from 1 px inside where the gradient first
 * reaches g_min, 4 lines, and up to 16 while that is 3 px or more out. filled (w * h,
 * zeroed by the caller) marks what lies 3 px or more inside a new edge (1 in those side
 * lines), the band's edge included, so the snake and the polish do not go back to it;
 * each filled line is listed in lines (room for cap). The sides stop at row u_end.
 * From the top (dir 0), with g_c > 0 (three channels), a line whose march finds no
 * such peak may find the outline by its chroma instead (chroma_edge against the
 * backdrop model wb, then chroma_runs): a grey body's sliver under a band as bright
 * as the backdrop keeps the body's tint where its brightness is the backdrop's, and
 * the band's edge has none, so the faint outline does not run into it there.
 * ytop, ypk, ycr: max(w, h) ints each; hull: 2 * max(w, h) doubles; cc: max(w, h)
 * bytes. Returns the pixels added. */
static size_t fill_pockets(unsigned char *mask, const mc_plane *wc, const mc_plane *wb, int nc, float g_min,
                           float g_c, int dir, int u_end, int *ytop, int *ypk, int *ycr, double *hull,
                           unsigned char *cc, unsigned char *filled, pocket_line *lines, size_t cap, size_t *nlines)
{
    const int W = wc[0].w, H = wc[0].h;
    /* x runs along the side, y into the object: the top (dir 0), the left (1), the right (2) */
    const int w = dir ? H : W, h = dir ? W : H;
    if (!dir)
        u_end = w;
#define IDX(x, y) pocket_idx(dir, W, x, y)
    int nh = 0;
    for (int x = 0; x < w; x++) {
        ytop[x] = -1;
        if (x >= u_end)
            continue;
        for (int y = 0; y < h; y++)
            if (mask[IDX(x, y)]) {
                ytop[x] = y;
                break;
            }
        if (ytop[x] < 0)
            continue;
        /* the upper hull (smaller y is up), Andrew's monotone chain over x */
        double px = x, py = ytop[x];
        while (nh >= 2) {
            double ax = hull[2 * (nh - 2)], ay = hull[2 * (nh - 2) + 1], bx = hull[2 * (nh - 1)],
                   by = hull[2 * (nh - 1) + 1];
            if ((bx - ax) * (py - ay) - (by - ay) * (px - ax) <= 0)
                nh--;
            else
                break;
        }
        hull[2 * nh] = px;
        hull[2 * nh + 1] = py;
        nh++;
    }
    const float g2 = g_min * g_min;
    int k = 0;
    for (int x = 0; x < w; x++) {
        ypk[x] = ycr[x] = -1;
        cc[x] = 0;
        if (ytop[x] < 0 || x < 1 || x >= w - 1)
            continue;
        while (k + 1 < nh && hull[2 * (k + 1)] < x)
            k++;
        double yh = ytop[x];
        if (k + 1 < nh && hull[2 * k] <= x) {
            double t = (x - hull[2 * k]) / (hull[2 * (k + 1)] - hull[2 * k]);
            yh = hull[2 * k + 1] + t * (hull[2 * (k + 1) + 1] - hull[2 * k + 1]);
        }
        int in_pocket = ytop[x] - yh >= 1.5;
        if (yh > ytop[x])
            yh = ytop[x];
        /* from a little above the hull: the outline can bulge over a chord */
        float prev = 0;
        int y0 = (int)floor(yh) - 6 > 1 ? (int)floor(yh) - 6 : 1;
        for (int y = y0; y < ytop[x] - 1 && y < h - 2; y++) {
            float t[3], tn[3];
            pocket_tensor(wc, nc, dir, x, y, t, 0);
            pocket_tensor(wc, nc, dir, x, y + 1, tn, 0);
            float a = t[0] + t[1], b = tn[0] + tn[1];
            if (a >= g2 && ycr[x] < 0)
                ycr[x] = y;
            if (a >= g2 && a >= prev && a >= b) {
                if (in_pocket && y >= 3 && y < h - 3 && x >= 3 && x < w - 3 && sharp_peak(wc, nc, dir, x, y, t, a, 0))
                    ypk[x] = y;
                break;
            }
            prev = a;
        }
        if (ypk[x] < 0 && g_c > 0 && dir == 0 && (ypk[x] = chroma_edge(wc, wb, nc, dir, x, y0, ytop[x], w, h, g_c)) >= 0)
            cc[x] = 1;
    }
    if (g_c > 0 && dir == 0)
        chroma_runs(ypk, cc, ytop, w);
    /* a line between two peaks that agree, where the gradient reaches g_min near
     * them too, is one of theirs (the faint outline's peak there ran into the band's) */
    for (int x = 1; x + 1 < w; x++)
        if (ypk[x] < 0 && ypk[x - 1] >= 0 && ypk[x + 1] >= 0 && abs(ypk[x + 1] - ypk[x - 1]) <= 2 && ycr[x] >= 0) {
            int ym = (ypk[x - 1] + ypk[x + 1]) / 2;
            if (abs(ycr[x] - ym) <= 2 && ytop[x] - ym >= 3)
                ypk[x] = ym;
        }
    size_t added = 0;
    for (int x = 0; x < w;) {
        if (ypk[x] < 0 || ytop[x] - ypk[x] < 3) {
            x++;
            continue;
        }
        int e = x + 1, s = x;
        while (e < w && ypk[e] >= 0 && ytop[e] - ypk[e] >= 3 && abs(ypk[e] - ypk[e - 1]) <= 2)
            e++;
        if (e - x < 3) {
            x = e;
            continue;
        }
        const int s0 = s, e0 = e;
        int last = ypk[s0];
        while (s > 0 && s > s0 - 4 && ycr[s - 1] >= 0 && abs(ycr[s - 1] - last) <= 2)
            last = ycr[--s];
        while (s > 0 && s > s0 - 16 && ycr[s - 1] >= 0 && abs(ycr[s - 1] - last) <= 2 && ytop[s - 1] - ycr[s - 1] >= 3)
            last = ycr[--s];
        last = ypk[e0 - 1];
        while (e < w && e < e0 + 4 && ycr[e] >= 0 && abs(ycr[e] - last) <= 2)
            last = ycr[e++];
        while (e < w && e < e0 + 16 && ycr[e] >= 0 && abs(ycr[e] - last) <= 2 && ytop[e] - ycr[e] >= 3)
            last = ycr[e++];
        for (int i = s; i < e; i++) {
            int y1 = i >= s0 && i < e0 ? ypk[i] : ycr[i] + 1;
            for (int y = y1; y < ytop[i]; y++) {
                mask[IDX(i, y)] = 1;
                added++;
            }
            /* under the new top, down to the band's edge and past it, all is inside */
            int ym = y1 + (i >= s0 && i < e0 ? 3 : 1), ye = ytop[i] + 2 < h ? ytop[i] + 2 : h - 1;
            for (int y = ym; y <= ye; y++)
                filled[IDX(i, y)] = 1;
            int chr = cc[i] || (i > 0 && cc[i - 1]) || (i + 1 < w && cc[i + 1]);
            if (*nlines < cap)
                lines[(*nlines)++] = (pocket_line){dir, i, y1, ye, ym, chr};
        }
        x = e;
    }
    return added;
#undef IDX
}

/* The filled lines at full resolution: each input-pixel line that a working line
 * covers is marched into the object from 2 working px outside its new edge; from 3 px
 * past the first sharp peak of the gradient (Txx + Tyy at g_min or more, under half of
 * it 2 px before) to the end of the marks, the structure tensor T (over the box at
 * rx0, ry0) is cleared, so the polish finds the faint outline and not the band's edge
 * a few pixels in. A line without such a peak is cleared from its marks on. From the
 * top, a steep edge there (the gradient across x more than twice that along y) stays:
 * the band's edge runs along the car, and a column near a tail or a nose crosses the
 * outline itself at a slant. From a side, a flat edge (the gradient along y more than
 * twice that across x) stays: a row by a tail's corner runs along the deck's outline,
 * and one with no peak of its own would clear it (sedan 1293 with a contact shadow:
 * 4.95 px). A chroma line (from the top) looks for the peak on the
 * chroma gradient of the smoothed channels fc (at g_c or more) instead, and sets snap
 * (rw floats, box rows; NAN elsewhere) in its columns: where the chroma residual
 * against the backdrop just above the march first reaches half the sliver's (its
 * largest from 2 px outside the working edge to 4 px inside), if the sliver's is
 * SLIVER_CHROMA or more. */
static void clear_pocket_edges(mc_plane *T, int rx0, int ry0, double sx, double sy, int ww, const pocket_line *L,
                               size_t nl, float g_min, const mc_plane *fc, int nc, float g_c, float *snap)
{
    const int rw = T[0].w, rh = T[0].h, Wf = (int)lround(ww * sx);
    const float g2 = g_min * g_min;
    enum { NM = 256 };
    size_t at[NM];
    float v[NM], cv[NM];
    for (int X = 0; X < rw; X++)
        snap[X] = NAN;
    for (size_t k = 0; k < nl; k++) {
        const pocket_line *pl = &L[k];
        double sa = pl->dir ? sy : sx, sm = pl->dir ? sx : sy; /* across the lines, along the march */
        int a0 = (int)ceil(pl->i * sa - 0.5), a1 = (int)ceil((pl->i + 1) * sa - 0.5) - 1;
        /* march positions in input pixels, increasing into the object */
        int m0 = (int)floor((pl->y0 - 2 + 0.5) * sm - 0.5), m1 = (int)floor((pl->y1 + 0.5) * sm - 0.5),
            mk = (int)ceil((pl->ymark + 0.5) * sm - 0.5);
        for (int a = a0; a <= a1; a++) {
            int n = 0, first = m0;
            for (int m = m0; m <= m1 && n < NM; m++) {
                int X = pl->dir == 0 ? a : pl->dir == 1 ? m : Wf - 1 - m, Y = pl->dir == 0 ? m : a;
                X -= rx0;
                Y -= ry0;
                if (X < 0 || Y < 0 || X >= rw || Y >= rh) {
                    if (n)
                        break;
                    first = m + 1; /* not yet in the box: the march starts at its first pixel in it */
                    continue;
                }
                at[n] = (size_t)Y * rw + X;
                v[n] = T[0].data[at[n]] + T[1].data[at[n]];
                if (pl->chroma && X > 0 && Y > 0 && X + 1 < rw && Y + 1 < rh) {
                    float gx[4], gy[4];
                    for (int c = 0; c < nc; c++) {
                        const float *d = fc[c].data + at[n];
                        gx[c] = 0.5f * (d[1] - d[-1]);
                        gy[c] = 0.5f * (d[rw] - d[-rw]);
                    }
                    v[n] = grad_trace(gx, gy, nc, 1);
                }
                n++;
            }
            if (pl->chroma && pl->dir == 0 && n > 6) {
                /* the chroma residual against the first two (the backdrop above) */
                float ch[NM][4], ref[4] = {0}, S = 0;
                double yc = (pl->y0 + 0.5) * sm - 0.5;
                for (int t = 0; t < n; t++) {
                    float mu = 0;
                    for (int c = 0; c < nc; c++)
                        mu += fc[c].data[at[t]] / nc;
                    for (int c = 0; c < nc; c++)
                        ch[t][c] = fc[c].data[at[t]] - mu;
                }
                for (int c = 0; c < nc; c++)
                    ref[c] = 0.5f * (ch[0][c] + ch[1][c]);
                for (int t = 0; t < n; t++) {
                    float a2 = 0;
                    for (int c = 0; c < nc; c++)
                        a2 += (ch[t][c] - ref[c]) * (ch[t][c] - ref[c]);
                    cv[t] = sqrtf(a2);
                    if (first + t >= yc - 2 && first + t <= yc + 4)
                        S = fmaxf(S, cv[t]);
                }
                int X = a - rx0;
                if (S >= SLIVER_CHROMA && X >= 0 && X < rw)
                    for (int t = 2; t < n; t++)
                        if (cv[t] >= 0.5f * S) {
                            snap[X] = (float)(first + t - 1 + (0.5f * S - cv[t - 1]) / (cv[t] - cv[t - 1] + 1e-12f) - ry0);
                            break;
                        }
            }
            int from = mk - first; /* no peak: from the marks on */
            const float gp2 = pl->chroma ? g_c * g_c : g2;
            for (int t = 2; t + 1 < n; t++)
                if (v[t] >= gp2 && v[t] >= v[t - 1] && v[t] >= v[t + 1] && v[t - 2] <= 0.5f * v[t]) {
                    from = t + 3;
                    break;
                }
            for (int t = from < 0 ? 0 : from; t < n; t++) {
                if (pl->dir == 0 && T[0].data[at[t]] > 2 * T[1].data[at[t]])
                    continue; /* a steep edge (within 35 degrees of upright): a tail's outline, not the band's */
                if (pl->dir != 0 && T[1].data[at[t]] > 2 * T[0].data[at[t]])
                    continue; /* from the side, a flat one: a row along a deck runs along its outline */
                for (int c = 0; c < 3; c++)
                    T[c].data[at[t]] = 0;
            }
        }
    }
}

/* Where the floor's strip was (working pixels): its rows and columns, less the tyres'
 * circles in them. Its edges (the strip against the floor) are not the outline's. */
typedef struct floor_band {
    int on, y0, y1, x0, x1, nt, nk;
    double cx[4], cy[4], r[4];
    int kx0[4], kx1[4]; /* columns of tyres whose circle did not fit: kept whole */
} floor_band;

static int in_floor_band(const floor_band *fb, double x, double y)
{
    if (!fb->on || y < fb->y0 - 1.5 || y > fb->y1 + 1.5 || x < fb->x0 || x > fb->x1)
        return 0;
    for (int t = 0; t < fb->nk; t++)
        if (x >= fb->kx0[t] - 1 && x <= fb->kx1[t] + 1)
            return 0;
    for (int t = 0; t < fb->nt; t++) {
        double dx = x - fb->cx[t], dy = y - fb->cy[t];
        if (dx * dx + dy * dy <= (fb->r[t] + 0.5) * (fb->r[t] + 0.5))
            return 0;
    }
    return 1;
}

/* Under each tyre the floor's strip is wider than the tyre's bottom: in the strip's rows
 * (ys..ybot) a tyre is only its circle. Each run of the mask in the row above the strip
 * is followed up while it stays a run of its own (a tyre above the ground, below the
 * body); the circle through its edges (least squares on c^2 + y^2 = 2 y yc + k, c the
 * half width) then says which pixels of the strip's rows are the tyre's, and the rest
 * around it is cleared. The circle must reach down to within 1.5 px and a quarter of the
 * strip's thickness of the strip's bottom (a dark SUV's rear tyre, 1485 with a contact
 * shadow, ended 1.5 px short of a 9 px strip: kept whole, the contour ran along the
 * strip, 15.8 px). */
static void trim_tyre_feet(unsigned char *mask, int w, int h, int ys, int ybot, int strip, floor_band *fb)
{
    int ya = ys - 1;
    if (ya < 1 || ybot >= h)
        return;
    fb->on = 1;
    fb->y0 = ys;
    fb->y1 = ybot;
    fb->x0 = w;
    fb->x1 = -1;
    for (int y = ys; y <= ybot; y++)
        for (int x = 0; x < w; x++)
            if (mask[(size_t)y * w + x] || (y == ys && mask[(size_t)ya * w + x])) {
                fb->x0 = x < fb->x0 ? x : fb->x0;
                fb->x1 = x > fb->x1 ? x : fb->x1;
            }
    for (int x = 0; x < w;) {
        if (!mask[(size_t)ya * w + x]) {
            x++;
            continue;
        }
        int xa = x, xb = x;
        while (xb + 1 < w && mask[(size_t)ya * w + xb + 1])
            xb++;
        x = xb + 1;
        /* up the run: rows while one run overlaps the last and grows by little */
        double s00 = 0, s01 = 0, s11 = 0, b0 = 0, b1 = 0, cx = 0;
        int rows = 0, la = xa, lb = xb;
        for (int y = ya; y >= 0 && y > ya - 3 * strip - 3; y--) {
            int a = la, b = lb;
            if (!mask[(size_t)y * w + a] && !mask[(size_t)y * w + b])
                break;
            while (a > 0 && mask[(size_t)y * w + a - 1])
                a--;
            while (b < w - 1 && mask[(size_t)y * w + b + 1])
                b++;
            if ((b - a) > 2 * (lb - la) + 2 * strip + 4)
                break; /* the body */
            double c = 0.5 * (b - a + 1), yy = y;
            /* c^2 + y^2 = 2 y yc + k: unknowns yc, k */
            s00 += 4 * yy * yy;
            s01 += 2 * yy;
            s11 += 1;
            b0 += 2 * yy * (c * c + yy * yy);
            b1 += c * c + yy * yy;
            cx += 0.5 * (a + b);
            rows++;
            la = a;
            lb = b;
        }
        double det = s00 * s11 - s01 * s01;
        int fit = rows >= 4 && fabs(det) > 1e-9;
        double yc = fit ? (b0 * s11 - b1 * s01) / det : 0, k = fit ? (s00 * b1 - s01 * b0) / det : 0,
               R2 = k + yc * yc;
        cx /= rows > 0 ? rows : 1;
        double R = fit && R2 > 0 ? sqrt(R2) : 0;
        if (!(R > 0) || yc >= ybot || yc + R < ybot - 1.5 - 0.25 * strip) {
            /* no circle that reaches the floor, to a quarter of the strip (a tyre
             * flattened where it stands, or no tyre): its columns are kept as they are */
            if (fb->nk < 4) {
                fb->kx0[fb->nk] = xa;
                fb->kx1[fb->nk] = xb;
                fb->nk++;
            }
            continue;
        }
        if (fb->nt < 4) {
            fb->cx[fb->nt] = cx;
            fb->cy[fb->nt] = yc;
            fb->r[fb->nt] = R;
            fb->nt++;
        }
        int x0 = (int)floor(cx - R) - 2 * strip, x1 = (int)ceil(cx + R) + 2 * strip;
        for (int y = ys; y <= ybot; y++)
            for (int q = x0 < 0 ? 0 : x0; q <= x1 && q < w; q++) {
                double dx = q - cx, dy = y - yc;
                if (dx * dx + dy * dy > (R + 0.5) * (R + 0.5))
                    mask[(size_t)y * w + q] = 0;
            }
    }
}

/* the lowest row of hole `id` in column x (rows y0..y1), -1 where it has none */
static int hole_bottom(const int *lab, int w, int x, int y0, int y1, int id)
{
    for (int y = y1; y >= y0; y--)
        if (lab[(size_t)y * w + x] == id)
            return y;
    return -1;
}

/* A dark contact shadow on the floor between a car's tyres joins them along the ground
 * and encloses the light gap under the body: filling holes would close that gap into the
 * object. A filled hole (in `filled`, not in `raw`) that reaches down to the object's
 * lowest tenth, is at least a sixth of its length wide, and has under it (column by
 * column, in four of five columns) a strip of the mask no thicker than a tenth of
 * the object's height, is the floor's: the hole is opened again and the strip under it
 * cleared, in `filled` and in `raw`. Returns the pixels taken out; *strip_px gets the
 * strip's thickness (the thickest column's), *bottom the object's lowest row.
 * scratch: 2 w h ints. */
static size_t open_floor_gaps(unsigned char *filled, unsigned char *raw, int w, int h, int *scratch,
                              int *strip_px, int *bottom)
{
    *strip_px = 0;
    *bottom = -1;
    int y0 = h, y1 = -1, x0 = w, x1 = -1;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++)
            if (filled[(size_t)y * w + x]) {
                y0 = y < y0 ? y : y0;
                y1 = y > y1 ? y : y1;
                x0 = x < x0 ? x : x0;
                x1 = x > x1 ? x : x1;
            }
    if (y1 < 0)
        return 0;
    int oh = y1 - y0 + 1, ow = x1 - x0 + 1;
    size_t N = (size_t)w * h, out = 0;
    int *lab = scratch, *stack = scratch + N;
    for (size_t i = 0; i < N; i++)
        lab[i] = 0;
    int id = 0;
    for (size_t s0 = 0; s0 < N; s0++) {
        if (!filled[s0] || raw[s0] || lab[s0])
            continue;
        /* one hole: its extent */
        id++;
        size_t sp = 0;
        stack[sp++] = (int)s0;
        lab[s0] = id;
        int hx0 = w, hx1 = -1, hy1 = -1;
        while (sp) {
            int c = stack[--sp], x = c % w, y = c / w;
            hx0 = x < hx0 ? x : hx0;
            hx1 = x > hx1 ? x : hx1;
            hy1 = y > hy1 ? y : hy1;
            const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
            for (int k = 0; k < 4; k++) {
                int a = x + dx[k], b = y + dy[k];
                if (a < 0 || b < 0 || a >= w || b >= h)
                    continue;
                size_t q = (size_t)b * w + a;
                if (filled[q] && !raw[q] && !lab[q]) {
                    lab[q] = id;
                    stack[sp++] = (int)q;
                }
            }
        }
        if (hy1 < y1 - oh / 10 || (hx1 - hx0 + 1) * 6 < ow)
            continue;
        /* the strip under it, column by column: from the hole's lowest pixel to the mask's */
        int thin = 0, cols = 0;
        for (int x = hx0; x <= hx1; x++) {
            int hb = hole_bottom(lab, w, x, y0, y1, id);
            if (hb < 0)
                continue;
            int yb = hb;
            while (yb + 1 < h && filled[(size_t)(yb + 1) * w + x])
                yb++;
            cols++;
            thin += (yb - hb) * 10 <= oh;
            if ((yb - hb) * 10 <= oh && yb - hb > *strip_px)
                *strip_px = yb - hb;
        }
        if (!cols || thin * 5 < cols * 4)
            continue;
        *bottom = y1;
        for (int x = hx0; x <= hx1; x++) {
            int hb = hole_bottom(lab, w, x, y0, y1, id);
            if (hb < 0)
                continue;
            for (int y = hb; y < h && filled[(size_t)y * w + x]; y++) {
                filled[(size_t)y * w + x] = raw[(size_t)y * w + x] = 0;
                out++;
            }
        }
        for (size_t i = 0; i < N; i++)
            if (lab[i] == id && filled[i]) {
                filled[i] = 0;
                out++;
            }
    }
    return out;
}

/* Edges deep inside the object (a hub, a highlight band, a panel line) are not its
 * outline, but near a weak stretch of the outline (a dark tyre on its own shadow)
 * their field can pull the snake in. With a mask that follows the outline to a few
 * pixels, the edge map is kept to depth d0 inside it and faded out by depth d1
 * (sd: the signed distance to the mask's outline, working pixels). */
static void fade_interior_edges(mc_plane *f, const float *sd, double d0, double d1)
{
#pragma omp parallel for schedule(static)
    for (int y = 0; y < f->h; y++)
        for (int x = 0; x < f->w; x++) {
            double dd = sd[(size_t)y * f->w + x];
            if (dd > d0)
                f->data[(size_t)y * f->stride + x] *= dd >= d1 ? 0.0f : (float)((d1 - dd) / (d1 - d0));
        }
}

/* Signed chamfer (3-4) distance to the mask's outline in working pixels: positive
 * inside, negative outside, about half a pixel at the pixels on either side of it.
 * Computed over the mask's bounding box and a 12-pixel margin; farther out it is a
 * flat -1000. dist: w * h ints; out: w * h floats. */
static void signed_distance(const unsigned char *mask, int w, int h, int *dist, float *out)
{
    const int big = 1 << 28;
    int x0 = w, y0 = h, x1 = -1, y1 = -1;
    for (int y = 0; y < h; y++) { /* (each row's first and last pixel of the mask) */
        const unsigned char *r = mask + (size_t)y * w;
        int a = 0, b = w - 1;
        while (a < w && !r[a])
            a++;
        if (a == w)
            continue;
        while (!r[b])
            b--;
        if (a < x0)
            x0 = a;
        if (b > x1)
            x1 = b;
        if (y < y0)
            y0 = y;
        y1 = y;
    }
    for (size_t i = 0; i < (size_t)w * h; i++)
        out[i] = -1000.0f;
    if (x1 < 0)
        return;
    x0 = x0 - 12 > 0 ? x0 - 12 : 0;
    y0 = y0 - 12 > 0 ? y0 - 12 : 0;
    x1 = x1 + 12 < w - 1 ? x1 + 12 : w - 1;
    y1 = y1 + 12 < h - 1 ? y1 + 12 : h - 1;
    /* a pixel with a 4-neighbour of the other label is at 1.5 (in thirds: the outline
     * runs between them) */
    for (int y = y0; y <= y1; y++)
        for (int x = x0; x <= x1; x++) {
            size_t i = (size_t)y * w + x;
            unsigned char m = mask[i];
            dist[i] = (x > x0 && mask[i - 1] != m) || (x < x1 && mask[i + 1] != m) ||
                              (y > y0 && mask[i - (size_t)w] != m) || (y < y1 && mask[i + (size_t)w] != m)
                          ? 2 /* ~ half a pixel in thirds */
                          : big;
        }
    /* the two chamfer passes, each row in two steps: first what the row before (after)
     * gives, a plain loop, then the chain along the row (the minimum is the same in
     * any order) */
    for (int y = y0; y <= y1; y++) {
        const size_t o = (size_t)y * w;
        if (y > y0)
            for (int x = x0; x <= x1; x++) {
                size_t i = o + x, j = i - (size_t)w;
                int d = dist[i];
                if (mask[j] == mask[i] && dist[j] + 3 < d) d = dist[j] + 3;
                if (x > x0 && mask[j - 1] == mask[i] && dist[j - 1] + 4 < d) d = dist[j - 1] + 4;
                if (x < x1 && mask[j + 1] == mask[i] && dist[j + 1] + 4 < d) d = dist[j + 1] + 4;
                dist[i] = d;
            }
        for (int x = x0 + 1; x <= x1; x++) {
            size_t i = o + x;
            if (mask[i - 1] == mask[i] && dist[i - 1] + 3 < dist[i])
                dist[i] = dist[i - 1] + 3;
        }
    }
    for (int y = y1; y >= y0; y--) {
        const size_t o = (size_t)y * w;
        if (y < y1)
            for (int x = x1; x >= x0; x--) {
                size_t i = o + x, j = i + (size_t)w;
                int d = dist[i];
                if (mask[j] == mask[i] && dist[j] + 3 < d) d = dist[j] + 3;
                if (x < x1 && mask[j + 1] == mask[i] && dist[j + 1] + 4 < d) d = dist[j + 1] + 4;
                if (x > x0 && mask[j - 1] == mask[i] && dist[j - 1] + 4 < d) d = dist[j - 1] + 4;
                dist[i] = d;
            }
        for (int x = x1 - 1; x >= x0; x--) {
            size_t i = o + x;
            if (mask[i + 1] == mask[i] && dist[i + 1] + 3 < dist[i])
                dist[i] = dist[i + 1] + 3;
        }
        for (int x = x0; x <= x1; x++) {
            size_t i = o + x;
            out[i] = (mask[i] ? 1.0f : -1.0f) * (dist[i] >= big ? 1000.0f : dist[i] / 3.0f);
        }
    }
}

/* The polished contour onto the chroma edges that clear_pocket_edges found (snap:
 * one row per box column, NAN where none): gaps of up to 8 columns between two that
 * agree (to half the gap plus 1 px) are bridged by a line. A point in such a column
 * that lies from 1 px outside the edge to 12 px inside it is a candidate; a run of
 * candidates (consecutive points) is moved onto the edge if one of them lies more than
 * SNAP_DEEP inside it (the polish dropped to the band's edge under a sliver there).
 * A run that keeps within SNAP_DEEP stays as the polish found it: the polish is on
 * the outline, and on a slanted outline the chroma's half-crossing lies up to 4 px
 * out from it (its ramp is slow and lopsided: coupe 536 with a contact shadow). Then
 * a point out past the edge (by 1 to SNAP_SPIKE px) with moved points within
 * SNAP_SPIKE_PTS on both sides goes onto it too: the polish's spike between two dips
 * (sedan 532), not the outline. The moved points then go onto the luminance step near
 * them where one shows (luma_step_near: the frame ch, nc channels, the box at (ox, oy)),
 * through apply_moves' median (a lone point's step may be a thin band's lower edge:
 * coupe 616 1.32 -> 3.01 px without it): a JPEG keeps the chroma at half resolution in
 * blocks, so its edge can run flat along a block row 2-3 px out past a slanted outline
 * whose faint luminance step the polish was on (coupe 911 3.27 -> 1.52 px, with a
 * contact shadow 3.50 -> 1.78; sedan 922 3.05 -> 1.33). Points that land within
 * 0.3 px of the one before are dropped. Returns the new count (n, unchanged, if out of
 * memory). */
static double luma_step_near(const mc_plane *ch, int nc, double x, double y0, double ox, double oy);
static size_t apply_moves(double *xy, size_t n, double *off, unsigned char *moved);

static size_t snap_to_chroma(double *xy, size_t n, float *snap, int rw, const mc_plane *ch, int nc, double ox,
                             double oy)
{
    enum { SNAP_SPIKE_PTS = 4 };
    const double SNAP_DEEP = 2.5, SNAP_SPIKE = 8;
    for (int X = 1; X < rw; X++)
        if (snap[X] != snap[X] && snap[X - 1] == snap[X - 1]) {
            int e = X;
            while (e < rw && snap[e] != snap[e] && e - X < 8)
                e++;
            if (e < rw && snap[e] == snap[e] && fabsf(snap[e] - snap[X - 1]) <= 0.5f * (e - X + 1) + 1)
                for (int k = X; k < e; k++)
                    snap[k] = snap[X - 1] + (snap[e] - snap[X - 1]) * (float)(k - X + 1) / (float)(e - X + 1);
            X = e;
        }
    /* cand: 0 none, 1 a candidate, 2 one more than SNAP_DEEP inside, 3 moved, 4 moved as a spike */
    unsigned char *cand = malloc(n ? n : 1);
    if (!cand)
        return n;
    size_t start = 0; /* a point that is no candidate, where the walk over the runs begins */
    int found = 0;
    for (size_t i = 0; i < n; i++) {
        int X = (int)lround(xy[2 * i]);
        double y = xy[2 * i + 1];
        cand[i] = 0;
        if (X >= 0 && X < rw && snap[X] == snap[X] && y > snap[X] - 1 && y < snap[X] + 12)
            cand[i] = y > snap[X] + SNAP_DEEP ? 2 : 1;
        if (!cand[i] && !found) {
            start = i;
            found = 1;
        }
    }
    for (size_t k = 0; k < n;) {
        if (!cand[(start + k) % n]) {
            k++;
            continue;
        }
        size_t e = k;
        int deep = 0;
        for (; e < n && cand[(start + e) % n]; e++)
            deep |= cand[(start + e) % n] == 2;
        for (size_t q = k; q < e && deep; q++) {
            size_t j = (start + q) % n;
            xy[2 * j + 1] = snap[(int)lround(xy[2 * j])];
            cand[j] = 3;
        }
        k = e;
    }
    for (size_t i = 0; i < n; i++) {
        int X = (int)lround(xy[2 * i]);
        if (X < 0 || X >= rw || snap[X] != snap[X] || xy[2 * i + 1] > snap[X] - 1 || xy[2 * i + 1] < snap[X] - SNAP_SPIKE)
            continue;
        int before = 0, after = 0;
        for (size_t q = 1; q <= SNAP_SPIKE_PTS && q < n; q++) {
            before |= cand[(i + n - q) % n] == 3;
            after |= cand[(i + q) % n] == 3;
        }
        if (before && after) {
            xy[2 * i + 1] = snap[X];
            cand[i] = 4; /* moved, not counted as moved by the points after it */
        }
    }
    double *off = calloc(2 * (n ? n : 1), sizeof *off);
    if (off) /* (each moved point's step on its own: the points in parallel) */
#pragma omp parallel for schedule(dynamic, 32) if (n > 256)
        for (size_t i = 0; i < n; i++)
            if (cand[i] >= 3) {
                const double y = luma_step_near(ch, nc, xy[2 * i], xy[2 * i + 1], ox, oy);
                if (y == y)
                    off[2 * i + 1] = y - xy[2 * i + 1];
            }
    if (off)
        apply_moves(xy, n, off, NULL);
    free(off);
    free(cand);
    size_t o = 0;
    for (size_t i = 0; i < n; i++)
        if (!o || hypot(xy[2 * i] - xy[2 * (o - 1)], xy[2 * i + 1] - xy[2 * (o - 1) + 1]) >= 0.3) {
            xy[2 * o] = xy[2 * i];
            xy[2 * o + 1] = xy[2 * i + 1];
            o++;
        }
    return o;
}

/* The sense of the closed polygon xy (n points): 1 where its signed area is positive
 * (clockwise on the screen, y down), -1 otherwise */
static double orientation(const double *xy, size_t n)
{
    return mc__polygon_area(xy, n) > 0 ? 1 : -1;
}

/* The middle of the closed polygon xy's height (n points) */
static double y_middle(const double *xy, size_t n)
{
    double ytop = 1e30, ybot = -1e30;
    for (size_t i = 0; i < n; i++) {
        ytop = fmin(ytop, xy[2 * i + 1]);
        ybot = fmax(ybot, xy[2 * i + 1]);
    }
    return 0.5 * (ytop + ybot);
}

/* The unit tangent (tx, ty) at point i of the closed polygon xy (n points, sense
 * orient), over 6 points (a kink of one does not turn it), and the outward normal (nx,
 * ny): 1 if the point lies above ymid and its normal points up (a shadow lies beside or
 * under a body, never over it), else 0 */
static int top_normal(const double *xy, size_t n, size_t i, double orient, double ymid, double *tx, double *ty,
                      double *nx, double *ny)
{
    size_t a = (i + n - 3) % n, b = (i + 3) % n;
    double x = xy[2 * b] - xy[2 * a], y = xy[2 * b + 1] - xy[2 * a + 1], l = hypot(x, y);
    if (l <= 0)
        return 0;
    *tx = x / l;
    *ty = y / l;
    *nx = orient * *ty;
    *ny = -orient * *tx;
    return *ny <= -0.5 && xy[2 * i + 1] <= ymid;
}

/* The nc channels of the frame ch at (x, y), bilinear (clamped to the frame) */
static void colour_at(const mc_plane *ch, int nc, double x, double y, float *c)
{
    const int W = ch[0].w, H = ch[0].h;
    if (x < 0) x = 0;
    if (y < 0) y = 0;
    if (x > W - 1.001) x = W - 1.001;
    if (y > H - 1.001) y = H - 1.001;
    int x0 = (int)x, y0 = (int)y;
    float ax = (float)(x - x0), ay = (float)(y - y0);
    for (int k = 0; k < nc; k++) {
        const float *d = ch[k].data + (size_t)y0 * ch[k].stride + x0;
        size_t s = ch[k].stride;
        c[k] = (1 - ay) * ((1 - ax) * d[0] + ax * d[1]) + ay * ((1 - ax) * d[s] + ax * d[s + 1]);
    }
}

/* The luminance (the channels' mean) at (x, y) + s (nx, ny) of the frame ch, averaged
 * over 7 px along (tx, ty) */
static float luma_across(const mc_plane *ch, int nc, double x, double y, double nx, double ny, double tx, double ty,
                         double s)
{
    float acc = 0, c[4];
    for (int t = -3; t <= 3; t++) {
        colour_at(ch, nc, x + s * nx + t * tx, y + s * ny + t * ty, c);
        for (int q = 0; q < nc; q++)
            acc += c[q];
    }
    return acc / (7 * nc);
}

/* The row of the luminance step near a chroma edge at row y0 of column x (box
 * coordinates, the box at (ox, oy) of the frame ch): the luminance down the column
 * (7 px wide) against the backdrop's from 6 to 3.5 px above y0; its foot, the first of
 * three samples past 4 times the backdrop's noise (3/255 at least), 2 px above y0 to
 * 2.5 px below it; the step, a rise of 4/255 or more 2 px past the foot that holds at
 * half of it 5 px past the foot (a thin dark rim over a light band is no step: coupe
 * 1016 with a contact shadow, 1.59 -> 4.04 px without that test); and the row where the
 * luminance crosses half of it, from 1 px above y0 to 3 px below (the chroma bleeds out
 * past the outline, not in). NAN where no such step shows: a sliver that differs from
 * the backdrop in chroma alone keeps its chroma edge. */
static double luma_step_near(const mc_plane *ch, int nc, double x, double y0, double ox, double oy)
{
    enum { K0 = -12, K1 = 16, NK = K1 - K0 + 1, NB = 6 }; /* samples at step * k: -6 to 8 px; the backdrop's NB */
    const double step = 0.5, FOOT = 2.5, LO = -1.0, HI = 3.0;
    const float T_MIN = 3.0f / 255, RISE = 4.0f / 255;
    float pr[NK], lb = 0, noise = 0;
    for (int k = 0; k < NK; k++)
        pr[k] = luma_across(ch, nc, x + ox, y0 + oy, 0, 1, 1, 0, step * (k + K0));
    for (int k = 0; k < NB; k++)
        lb += pr[k] / NB;
    for (int k = 0; k < NB; k++)
        noise += (pr[k] - lb) * (pr[k] - lb);
    noise = sqrtf(noise / NB);
    const float T = fmaxf(4 * noise, T_MIN);
    int foot = -1;
    for (int k = -4 - K0; k + 2 < NK && step * (k + K0) <= FOOT; k++)
        if (fabsf(pr[k] - lb) > T && fabsf(pr[k + 1] - lb) > T && fabsf(pr[k + 2] - lb) > T) {
            foot = k;
            break;
        }
    if (foot < 0 || foot + 10 >= NK)
        return NAN;
    const float sg = pr[foot + 4] > lb ? 1.0f : -1.0f, rise = sg * (pr[foot + 4] - lb);
    if (rise < RISE || sg * (pr[foot + 10] - lb) < 0.5f * rise)
        return NAN;
    const float half = lb + 0.5f * (pr[foot + 4] - lb);
    for (int k = foot - 2 > 1 ? foot - 2 : 1; k <= foot + 4; k++)
        if (sg * (pr[k] - half) > 0 && sg * (pr[k - 1] - half) <= 0) {
            const double e = step * (k - 1 + K0 + (half - pr[k - 1]) / (pr[k] - pr[k - 1]));
            return e >= LO && e <= HI ? y0 + e : NAN;
        }
    return NAN;
}

/* Applies the moves off (a vector per point of the closed contour xy, n points; 0 for
 * none) to xy: per component the 9-point median (a point without a move counts as 0: a
 * lone move does not count), and, where longer, the 5-point mean of it (a run's ends
 * ramp out rather than step). off is overwritten; moved (n bytes, may be NULL) marks
 * the points moved. Returns their count (0 if out of memory, xy then unchanged). */
static size_t apply_moves(double *xy, size_t n, double *off, unsigned char *moved)
{
    double *med = malloc(2 * n * sizeof *med);
    if (!med)
        return 0;
    for (size_t i = 0; i < n; i++)
        for (int c = 0; c < 2; c++) {
            double w[9];
            for (int t = -4; t <= 4; t++)
                w[t + 4] = off[2 * ((i + n + (size_t)(t + (int)n)) % n) + c];
            for (int u = 1; u < 9; u++)
                for (int v = u; v > 0 && w[v - 1] > w[v]; v--) {
                    double tmp = w[v];
                    w[v] = w[v - 1];
                    w[v - 1] = tmp;
                }
            med[2 * i + c] = w[4];
        }
    size_t cnt = 0;
    for (size_t i = 0; i < n; i++) {
        double mx = 0, my = 0;
        for (int t = -2; t <= 2; t++) {
            size_t j = (i + n + (size_t)(t + (int)n)) % n;
            mx += med[2 * j] / 5;
            my += med[2 * j + 1] / 5;
        }
        if (hypot(mx, my) < hypot(med[2 * i], med[2 * i + 1])) {
            mx = med[2 * i];
            my = med[2 * i + 1];
        }
        off[2 * i] = mx;
        off[2 * i + 1] = my;
    }
    for (size_t i = 0; i < n; i++) {
        xy[2 * i] += off[2 * i];
        xy[2 * i + 1] += off[2 * i + 1];
        cnt += off[2 * i] != 0 || off[2 * i + 1] != 0;
        if (moved)
            moved[i] = off[2 * i] != 0 || off[2 * i + 1] != 0;
    }
    free(med);
    return cnt;
}

/* A grey body's top under a band as bright as the backdrop can leave a sliver of a few
 * pixels, the body a few levels off the backdrop, between the true outline and the
 * band's falloff: too thin or too faint for fill_pockets, and with no ridge of its own
 * in the smoothed edge map (the falloff's gradient rises through it), so the polish
 * stops on the falloff. On the unsmoothed frame ch (ox, oy: xy's origin in it), each
 * point on the upper half of the outline whose outward normal points up (a shadow lies
 * beside or under a body, never over it) gets a luminance profile along that normal,
 * -3 to 14 px in half-pixel steps, each sample averaged over 7 px along the contour,
 * signed so that it rises from the backdrop (the mean of 12 to 14 px out) inwards.
 * Where the profile still rises inwards past the point (a ramp: over the 1.5 px inside
 * it, more than 0.35 of its rise over the 3 px across it; a step's inner shoulder is
 * flat, so a sharp edge, or a blurred one up to about 2.5 px, is left alone), its
 * outermost departure past T (4x the noise beyond, 3/255 and 5 % of the rise, for 1 px
 * inwards) starts a search for the edge; with other, only a departure to the other side
 * of the backdrop's level does, and the profile is searched with that sign (a band a
 * few levels brighter than the backdrop over a darker body: its faint outer step; run
 * last, after the chroma's reach: coupe 1473's roof with a contact shadow, 6.25 -> 2.58
 * px; run with the first pass, a part of coupe 1362's corner moved and what was left
 * was too rough for corner_in_band, 1.19 -> 5.15 px; with the second, before the
 * chroma's reach, coupe 530's deck kept the step's points 3 px in where the chroma
 * takes them out, 2.59 -> 3.28). The search: the half-level crossing of the profile's
 * level 2 px inside the estimate, refined until it settles (a step's settles on the
 * step, a sliver's on the sliver's), and no more than 1 px inside the departure's foot
 * (a falloff from the outline with no step of its own walks the search down the ramp). An
 * edge 1.25 to 8 px out moves the point there, unless that lands on a protrusion the
 * minimum width cut off (cut: working resolution w x h, scales sx, sy; may be NULL).
 * The moves, as vectors (a point at a kink takes its neighbours' move, not theirs along
 * its own normal), go through a 9-point median per component (a point without a move
 * counts as 0) and, where longer, the 5-point mean of it (a run's ends ramp out rather
 * than step). Returns the points moved. */
static size_t reach_outer_step(double *xy, size_t n, const mc_plane *ch, int nc, double ox, double oy,
                               const unsigned char *cut, int w, int h, double sx, double sy, int other)
{
    if (n < 8)
        return 0;
    double *off = calloc(2 * n, sizeof *off); /* each point's move */
    if (!off)
        return 0;
    const double orient = orientation(xy, n), step = 0.5, ymid = y_middle(xy, n);
    enum { K0 = -6, K1 = 28, KB = 24, NK = K1 - K0 + 1 }; /* samples at step * k: -3 to 14 px; the backdrop from KB on */
#pragma omp parallel for schedule(dynamic, 32)
    for (size_t i = 0; i < n; i++) {
        double tx, ty, nx, ny;
        if (!top_normal(xy, n, i, orient, ymid, &tx, &ty, &nx, &ny))
            continue;
        /* the luminance (the channels' mean: JPEG keeps it at full resolution, its
         * chroma at half, bled a pixel or two past an edge); the ramp test's samples
         * first (3 and 1.5 px in, 1.5 px out, the backdrop's): most points fail it */
        float pr[NK], lb = 0, noise = 0;
        const double px = xy[2 * i] + ox, py = xy[2 * i + 1] + oy;
        for (int k = 0; k < NK; k++) {
            if (k == 1 || k == 4)
                k = k == 1 ? 3 : 9;
            else if (k == 10)
                k = KB - K0;
            pr[k] = luma_across(ch, nc, px, py, nx, ny, tx, ty, (k + K0) * step);
        }
        for (int k = KB - K0; k < NK; k++)
            lb += pr[k] / (K1 - KB + 1);
        float dl = fabsf(pr[0] - lb), sg = pr[0] > lb ? 1.0f : -1.0f;
        /* only on a ramp that still rises inwards */
        if (dl < 4.0f / 255 || !(sg * (pr[0] - pr[3]) > 0.35f * sg * (pr[3] - pr[9])))
            continue;
        for (int k = 1; k < KB - K0; k++)
            if (k != 3 && k != 9)
                pr[k] = luma_across(ch, nc, px, py, nx, ny, tx, ty, (k + K0) * step);
        for (int k = 0; k < NK; k++)
            pr[k] = sg * (pr[k] - lb);
        for (int k = KB - K0; k < NK; k++)
            noise += pr[k] * pr[k];
        noise = sqrtf(noise / (K1 - KB + 1));
        /* the outermost departure: from 11.5 px out inwards (short of the backdrop's
         * samples), the first sample past T with the next 1 px inwards past it too */
        float T = fmaxf(fmaxf(4 * noise, 3.0f / 255), 0.05f * dl);
        int kd = -1;
        for (int k = KB - K0 - 1; k >= 2; k--)
            if ((pr[k] > T && pr[k - 1] > T && pr[k - 2] > T) ||
                (other && pr[k] < -T && pr[k - 1] < -T && pr[k - 2] < -T)) {
                kd = k;
                break;
            }
        if (kd < 0 || (other && pr[kd] > 0))
            continue;
        if (pr[kd] < 0) /* the other side: its step, searched the same way */
            for (int k = 0; k < NK; k++)
                pr[k] = -pr[k];
        /* the edge: the step's half-level crossing, refined from the departure on */
        double e = step * (kd + K0), es = -1e30;
        for (int round = 0; round < 6; round++) {
            double fk = (e - 2.0) / step - K0;
            if (fk < 0)
                break;
            int k0 = (int)fk;
            float half = 0.5f * (float)(pr[k0] + (fk - k0) * (pr[k0 + 1] - pr[k0]));
            int q = -1;
            for (int k = NK - 2; k >= k0; k--)
                if (pr[k] >= half && pr[k + 1] < half) {
                    q = k;
                    break;
                }
            if (q < 0)
                break;
            double en = step * (q + K0 + (pr[q] - half) / (pr[q] - pr[q + 1] + 1e-12f));
            int settled = fabs(en - e) < 0.05;
            e = es = en;
            if (settled)
                break;
        }
        /* and no more than 1 px inside the departure's foot */
        double foot = step * (kd + K0 + (pr[kd] - T) / (pr[kd] - pr[kd + 1] + 1e-12f));
        e = fmax(es, foot - 1.0);
        if (cut) { /* not back out onto a protrusion that the minimum width cut off */
            int cx = (int)lround((xy[2 * i] + ox + e * nx + 0.5) / sx - 0.5),
                cy = (int)lround((xy[2 * i + 1] + oy + e * ny + 0.5) / sy - 0.5);
            if (cx >= 0 && cy >= 0 && cx < w && cy < h && cut[(size_t)cy * w + cx])
                continue;
        }
        if (e >= 1.25 && e <= 8) {
            off[2 * i] = e * nx;
            off[2 * i + 1] = e * ny;
        }
    }
    size_t cnt = apply_moves(xy, n, off, NULL);
    free(off);
    return cnt;
}

/* The edge of a sharp luminance step along a profile lu (sample k at step * (k + k0) px
 * along the outward normal, k0 < 0: sample 0 the innermost) that leaves the backdrop's
 * level lb at sample foot, going in: its sign the sample's 1 px past the foot, it rises
 * 20/255 or more by 6 px past the foot (by the innermost sample, if that is nearer), and
 * its steepest 1 px in the 3 px past the foot rises 0.24 of that or more (a band's
 * falloff into the body's shading is gradual). Returns the half-level crossing of its
 * first 2 px (in px along the normal), or 0 where there is none; foot must be 6 or more. */
static double sharp_step(const float *lu, int foot, float lb, double step, int k0)
{
    const float SHARP = 0.24f, RISE = 20.0f / 255;
    const float sg = lu[foot - 2] > lb ? 1.0f : -1.0f, rise = sg * (lu[foot >= 12 ? foot - 12 : 0] - lb);
    float steep = 0;
    for (int k = foot + 1; k >= foot - 4; k--)
        steep = fmaxf(steep, sg * (lu[k - 2] - lu[k]));
    if (rise < RISE || steep < SHARP * rise)
        return 0;
    const float half = lb + 0.5f * (lu[foot - 4] - lb);
    for (int k = foot + 1; k > foot - 4; k--)
        if (sg * (lu[k] - half) <= 0 && sg * (lu[k - 1] - half) > 0)
            return step * (k + k0 - (half - lu[k]) / (lu[k - 1] - lu[k]));
    return 0;
}

/* After the bridges: where a bridge's curve passes out over the backdrop from points
 * that lay on the outline's own sharp step, those points were the outline (coupe 1016's
 * tail under a long reach's chord from the roof: 3.7 px out over a visible edge). On the
 * frame ch (ox, oy: xy's origin in it), each point on the upper half of the outline
 * whose outward normal points up (as in reach_outer_step) and that lies 1.25 px or more
 * from the contour before the bridges (pre, npre points, the same sense: a bridge made
 * it) gets a luminance profile along that normal, 14 px in to 4 px out in half-pixel
 * steps, each sample averaged over 7 px along the contour; the backdrop's level and
 * noise are the samples' from 2 to 4 px out. Where the profile keeps to the backdrop's
 * level (within 4x its noise and 3/255) from the point to a foot 1 to 6 px in, past
 * which it leaves that level (the foot's sample and the two after it), and the step is
 * sharp (its steepest 1 px in the 3 px past the foot rises 0.24 or more of the rise to
 * 6 px past it, which is 20/255 or more: a band's falloff into the body's shading is
 * gradual; coupe 1016's visible tail 0.24-0.39, a hidden deck's falloff 0.11-0.19), the
 * half-level crossing of its first 2 px is the edge. The point moves there if a point
 * before the bridges lay within 1 px of it. The moves go through apply_moves. Returns
 * the points moved. */
/* Of the closed polygon pre (npre points), the point nearest (x, y) within w points of
 * point c either way (all of them if w >= npre / 2); *d2 its squared distance */
static size_t nearest_near(const double *pre, size_t npre, size_t c, long w, double x, double y, double *d2)
{
    const int all = w >= (long)(npre / 2);
    const long t0 = all ? 0 : -w, t1 = all ? (long)npre - 1 : w;
    if (all)
        c = 0;
    size_t nb = c;
    *d2 = INFINITY;
    for (long t = t0; t <= t1; t++) {
        size_t j = (size_t)(((long)c + t) % (long)npre + (long)npre) % npre;
        double dx = pre[2 * j] - x, dy = pre[2 * j + 1] - y;
        if (dx * dx + dy * dy < *d2) {
            *d2 = dx * dx + dy * dy;
            nb = j;
        }
    }
    return nb;
}

static size_t retreat_to_step(double *xy, size_t n, const double *pre, size_t npre, const mc_plane *ch, int nc,
                              double ox, double oy)
{
    if (n < 8 || npre < 8)
        return 0;
    double *off = calloc(2 * n, sizeof *off);
    if (!off)
        return 0;
    const double orient = orientation(xy, n), ymid = y_middle(xy, n), step = 0.5;
    /* samples at step * k: -14 to 4 px; the backdrop from KB on */
    enum { K0 = -28, K1 = 8, KB = 4, NK = K1 - K0 + 1, W = 48 };
    double db; /* squared distances */
    size_t pj = nearest_near(pre, npre, 0, (long)npre, xy[0], xy[1], &db); /* followed along the contour */
    for (size_t i = 0; i < n; i++) {
        const double x = xy[2 * i], y = xy[2 * i + 1];
        const size_t pn = (pj + 1) % npre;
        if (pre[2 * pn] == x && pre[2 * pn + 1] == y) { /* a point the bridges kept, as most are */
            pj = pn;
            continue;
        }
        if (pre[2 * pj] == x && pre[2 * pj + 1] == y)
            continue;
        pj = nearest_near(pre, npre, pj, W, x, y, &db);
        double tx, ty, nx, ny;
        if (db < 1.25 * 1.25 || !top_normal(xy, n, i, orient, ymid, &tx, &ty, &nx, &ny))
            continue;
        float pr[NK], lb = 0, noise = 0;
        for (int k = 0; k < NK; k++)
            pr[k] = luma_across(ch, nc, x + ox, y + oy, nx, ny, tx, ty, (k + K0) * step);
        for (int k = KB - K0; k < NK; k++)
            lb += pr[k] / (K1 - KB + 1);
        for (int k = KB - K0; k < NK; k++)
            noise += (pr[k] - lb) * (pr[k] - lb);
        noise = sqrtf(noise / (K1 - KB + 1));
        const float T = fmaxf(4 * noise, 3.0f / 255);
        int foot = -1; /* the first sample inwards past T, with the next two */
        for (int k = -K0; k >= 2; k--)
            if (fabsf(pr[k] - lb) > T && fabsf(pr[k - 1] - lb) > T && fabsf(pr[k - 2] - lb) > T) {
                foot = k;
                break;
            }
        if (foot < 0 || (foot + K0) * step > -1.0 || (foot + K0) * step < -6.0)
            continue;
        const double e = sharp_step(pr, foot, lb, step, K0);
        if (e == 0)
            continue;
        double de;
        nearest_near(pre, npre, pj, W, x + e * nx, y + e * ny, &de);
        if (de > 1.0)
            continue;
        off[2 * i] = e * nx;
        off[2 * i + 1] = e * ny;
    }
    size_t cnt = apply_moves(xy, n, off, NULL);
    free(off);
    return cnt;
}

/* The colour acc (nc channels) at (x, y) + s (nx, ny) of the frame ch, averaged over 7 px
 * along (tx, ty) */
static void colour_across(const mc_plane *ch, int nc, double x, double y, double nx, double ny, double tx, double ty,
                          double s, float *acc)
{
    float c[4];
    for (int q = 0; q < nc; q++)
        acc[q] = 0;
    for (int t = -3; t <= 3; t++) {
        colour_at(ch, nc, x + s * nx + t * tx, y + s * ny + t * ty, c);
        for (int q = 0; q < nc; q++)
            acc[q] += c[q] / 7;
    }
}

/* The chroma (each channel less the channels' mean) and the luminance (that mean) at
 * (x, y) + s (nx, ny) of the frame ch, averaged over 7 px along (tx, ty) */
static void chroma_across(const mc_plane *ch, int nc, double x, double y, double nx, double ny, double tx, double ty,
                          double s, float *cr, float *lu)
{
    float acc[4], m = 0;
    colour_across(ch, nc, x, y, nx, ny, tx, ty, s, acc);
    for (int q = 0; q < nc; q++)
        m += acc[q] / (float)nc;
    for (int q = 0; q < nc; q++)
        cr[q] = acc[q] - m;
    *lu = m;
}

/* The difference d (nc channels) of the object's chroma co from the backdrop's cb, and
 * its length */
static float chroma_apart(const float *co, const float *cb, int nc, float *d)
{
    float dd = 0;
    for (int q = 0; q < nc; q++) {
        d[q] = co[q] - cb[q];
        dd += d[q] * d[q];
    }
    return sqrtf(dd);
}

/* The chroma c projected on the difference d (of length dd) from the backdrop's cb: 1
 * the object's, 0 the backdrop's */
static float chroma_project(const float *c, const float *cb, const float *d, float dd, int nc)
{
    float v = 0;
    for (int q = 0; q < nc; q++)
        v += (c[q] - cb[q]) * d[q];
    return v / (dd * dd);
}

/* The samples band_inside, luma_band_inside and backdrop_half_way take on the frame ch
 * (nc planes) along the line inwards from the point x, y along the unit normal nx, ny
 * (pointing in), each averaged over 7 px across the line: the backdrop 4 to 6 px out,
 * half way down to depth px, and the body 3 px past depth, as its chroma less the
 * backdrop's */
typedef struct {
    float back[4], lk; /* the backdrop's chroma and luminance */
    float half[4], lh; /* half way's */
    float dv[4], dl;   /* the body's chroma less the backdrop's, and its size */
} band_probe;

static band_probe probe_band(const mc_plane *ch, int nc, double x, double y, double nx, double ny, double depth)
{
    const double BODY = 3.0;
    band_probe b = {{0, 0, 0, 0}, 0, {0, 0, 0, 0}, 0, {0, 0, 0, 0}, 0};
    float c[4], body[4], lu;
    for (int s = 4; s <= 6; s++) {
        chroma_across(ch, nc, x, y, nx, ny, -ny, nx, -s, c, &lu);
        for (int k = 0; k < nc; k++)
            b.back[k] += c[k] / 3;
        b.lk += lu / 3;
    }
    chroma_across(ch, nc, x, y, nx, ny, -ny, nx, 0.5 * depth, b.half, &b.lh);
    chroma_across(ch, nc, x, y, nx, ny, -ny, nx, depth + BODY, body, &lu);
    b.dl = chroma_apart(body, b.back, nc, b.dv);
    return b;
}

/* Whether a band of the body's chroma at the backdrop's brightness lies inwards of the
 * point x, y (on the frame ch, nc planes) along the unit normal nx, ny (pointing in)
 * down to depth px: each sample averaged over 7 px across the line, the body 3 px past
 * depth must differ in chroma from the backdrop 4 to 6 px out by 2.5/255 or more, and
 * half way down the frame must be of the body's chroma (0.5 or more of that difference)
 * at the backdrop's brightness (to 3/255). With bright, also a band up to 6/255 brighter
 * than the backdrop, where the point itself is of the body's chroma too (0.8 or more): a
 * point out over the chroma's bleed past the outline is not, unless the outline's dark
 * rim lies just inside it (the frame 1.5 px in 3/255 or more darker than the backdrop:
 * sedan 1451's corner with a contact shadow, its curve 0.34-0.39 of the chroma in
 * JPEG's bleed, the rim 5.5-6.9/255 darker; coupe 1092's curve has the backdrop's level
 * there); or one darker than the
 * backdrop, where the point is half of the body's chroma or more: half way lies on the
 * body's own shading, and the point (on the curve) on its rim, not out over the
 * backdrop (coupe 1344's tail, both cases: the band crosses the tail's side at the
 * backdrop's brightness and half way lies 10-12/255 darker; 7.69 and 7.88 -> 1.41 and
 * 1.61 px). */
static int band_inside(const mc_plane *ch, int nc, double x, double y, double nx, double ny, double depth, int bright)
{
    const float TINT = 2.5f / 255, PROJ = 0.5f, LUMA = 3.0f / 255, BRIGHT = 6.0f / 255, ON = 0.8f, DARK_ON = 0.5f,
                RIM = 3.0f / 255;
    const double RIM_IN = 1.5;
    const band_probe b = probe_band(ch, nc, x, y, nx, ny, depth);
    const float *back = b.back, *dv = b.dv, dl = b.dl, lk = b.lk, lb = b.lh;
    float c[4], lu;
    if (!(dl >= TINT && chroma_project(b.half, back, dv, dl, nc) >= PROJ))
        return 0;
    if (fabsf(lb - lk) <= LUMA)
        return 1;
    if (!bright || !(lb - lk <= BRIGHT))
        return 0;
    chroma_across(ch, nc, x, y, nx, ny, -ny, nx, 0, c, &lu); /* the point itself */
    if (chroma_project(c, back, dv, dl, nc) >= (lb - lk < -LUMA ? DARK_ON : ON))
        return 1;
    if (lb - lk < LUMA) /* (a darker band: no rim to tell) */
        return 0;
    chroma_across(ch, nc, x, y, nx, ny, -ny, nx, RIM_IN, c, &lu);
    return lu - lk <= -RIM;
}

/* Whether a band a little brighter than the backdrop lies inwards of the point x, y (on
 * the frame ch, nc planes) along the unit normal nx, ny (pointing in) down to depth px,
 * told by its luminance alone (a grey body's band can carry no tint the JPEG keeps):
 * each sample averaged over 7 px across the line, half way down the frame is 2.5/255 to
 * 8/255 brighter than the backdrop 4 to 6 px out, and 1.5 px in it has risen by 0.3 of
 * that or more: the point lies on the band's faint outer step, not out over the
 * backdrop (coupe 1092's corner, whose curve bowed 3 px out past a band 3.8/255
 * brighter, has the backdrop's level 1.5 px in). */
static int luma_band_inside(const mc_plane *ch, int nc, double x, double y, double nx, double ny, double depth)
{
    const float LO = 2.5f / 255, HI = 8.0f / 255, RISEN = 0.3f;
    const double NEAR = 1.5;
    const band_probe b = probe_band(ch, nc, x, y, nx, ny, depth);
    float c[4], l1;
    chroma_across(ch, nc, x, y, nx, ny, -ny, nx, NEAR, c, &l1);
    const float rise = b.lh - b.lk;
    return rise >= LO && rise <= HI && l1 - b.lk >= RISEN * rise;
}

/* Whether the frame ch (nc planes) inwards of the point x, y along the unit normal nx, ny
 * (pointing in) is of the backdrop's chroma half way down to depth px where the body is
 * tinted (probe_band's samples): the body's chroma differs from the backdrop's by 2.5/255
 * or more (as band_inside), and half way lies under 0.35 of that difference from it. */
static int backdrop_half_way(const mc_plane *ch, int nc, double x, double y, double nx, double ny, double depth)
{
    const float TINT = 2.5f / 255, PROJ = 0.35f;
    const band_probe b = probe_band(ch, nc, x, y, nx, ny, depth);
    return b.dl >= TINT && chroma_project(b.half, b.back, b.dv, b.dl, nc) < PROJ;
}

/* A grey body's top where a highlight band meets the outline at the backdrop's own
 * brightness has no luminance edge for a stretch: the contour, last of all, may still
 * lie on the band's lower edge, 2 to 8 px inside, under a band that only its chroma
 * tells from the backdrop (the body is a little warmer or cooler than the backdrop's
 * grey). On the frame ch (ox, oy: xy's origin in it), each point on the upper half of
 * the outline whose outward normal points up (as in reach_outer_step) gets a chroma and
 * luminance profile along that normal, -4 to 12 px in half-pixel steps, each sample
 * averaged over 7 px along the contour; the backdrop's are the means from 9 px out, the
 * object's the chroma 2 to 4 px in. Where the two chromas differ by 6/255 or more
 * (JPEG keeps chroma at half resolution and quantises it coarsely: a fainter difference
 * bleeds 3-4 px out past an edge, sedan 426's deck), or by 2.5/255 where the stretch
 * from the point to the crossing is a band 2/255 brighter than the backdrop on average
 * (coupe 530's deck; a bleed lies at the backdrop's own brightness), the profile is
 * projected on their
 * difference (1 the object, 0 the backdrop), and its outermost half crossing from the
 * backdrop's side in (two samples past it) is the edge. It moves the point if it lies
 * 1.25 to 8 px out, the backdrop's samples are steady (the projection's rms there under
 * 0.2), and every sample from the point to the crossing is of the object's chroma (0.35
 * or more) and of the backdrop's brightness (to 8/255: a band, not the body's own
 * shading). The moves go through apply_moves; moved (n bytes, zeroed by the caller;
 * may be NULL) marks the points moved. Returns their count. */
static size_t reach_chroma_band(double *xy, size_t n, const mc_plane *ch, int nc, double ox, double oy,
                                unsigned char *moved)
{
    const float CHROMA_MIN = 6.0f / 255, CHROMA_FAINT = 2.5f / 255, LUMA_TOL = 8.0f / 255, BRIGHTER = 2.0f / 255;
    if (n < 8 || nc < 3)
        return 0;
    double *off = calloc(2 * n, sizeof *off);
    if (!off)
        return 0;
    const double orient = orientation(xy, n), step = 0.5, ymid = y_middle(xy, n);
    enum { K0 = -8, K1 = 24, KB = 18, KO = 4, NK = K1 - K0 + 1 }; /* samples at step * k; KO: the object's last */
#pragma omp parallel for schedule(dynamic, 32)
    for (size_t i = 0; i < n; i++) {
        double tx, ty, nx, ny;
        if (!top_normal(xy, n, i, orient, ymid, &tx, &ty, &nx, &ny))
            continue;
        const double px = xy[2 * i] + ox, py = xy[2 * i + 1] + oy;
        float cr[NK][4], lu[NK], cb[4] = {0, 0, 0, 0}, co[4] = {0, 0, 0, 0}, d[4], lb = 0;
        /* the backdrop's samples first, then the point's own and the next two, which a
         * move wants at the backdrop's brightness (below: the crossing lies 1.25 px out
         * or more), then the object's: most points stop at the tests on them */
        for (int k = KB - K0; k < NK; k++) {
            chroma_across(ch, nc, px, py, nx, ny, tx, ty, (k + K0) * step, cr[k], &lu[k]);
            for (int q = 0; q < nc; q++)
                cb[q] += cr[k][q] / (K1 - KB + 1);
            lb += lu[k] / (K1 - KB + 1);
        }
        int near = 1;
        for (int k = -K0; k <= 2 - K0 && near; k++) {
            chroma_across(ch, nc, px, py, nx, ny, tx, ty, (k + K0) * step, cr[k], &lu[k]);
            near = fabsf(lu[k] - lb) < LUMA_TOL;
        }
        if (!near)
            continue;
        for (int k = 0; k <= KO; k++) {
            chroma_across(ch, nc, px, py, nx, ny, tx, ty, (k + K0) * step, cr[k], &lu[k]);
            for (int q = 0; q < nc; q++)
                co[q] += cr[k][q] / (KO + 1);
        }
        const float dd = chroma_apart(co, cb, nc, d);
        if (dd < CHROMA_FAINT)
            continue;
        float pr[NK], noise = 0;
        for (int k = KB - K0; k < NK; k++) {
            pr[k] = chroma_project(cr[k], cb, d, dd, nc);
            noise += pr[k] * pr[k];
        }
        if (sqrtf(noise / (K1 - KB + 1)) > 0.2f)
            continue;
        for (int k = 0; k < KB - K0; k++) {
            if (k > KO && (k < -K0 || k > 2 - K0))
                chroma_across(ch, nc, px, py, nx, ny, tx, ty, (k + K0) * step, cr[k], &lu[k]);
            pr[k] = chroma_project(cr[k], cb, d, dd, nc);
        }
        int q = -1;
        for (int k = KB - K0 - 1; k >= 1 && q < 0; k--)
            if (pr[k] >= 0.5f && pr[k - 1] >= 0.5f)
                q = k;
        if (q < 0)
            continue;
        double e = step * (q + K0 + (pr[q] - 0.5f) / (pr[q] - pr[q + 1] + 1e-12f));
        if (e < 1.25 || e > 8)
            continue;
        int ok = 1;
        for (int k = -K0; k <= q && ok; k++)
            ok = pr[k] >= 0.35f && fabsf(lu[k] - lb) < LUMA_TOL;
        if (ok && dd < CHROMA_MIN) { /* a faint chroma: only under a band brighter than the backdrop */
            float lm = 0;
            for (int k = -K0; k <= q; k++)
                lm += (lu[k] - lb) / (float)(q + K0 + 1);
            ok = lm >= BRIGHTER;
        }
        if (ok) {
            off[2 * i] = e * nx;
            off[2 * i + 1] = e * ny;
        }
    }
    size_t cnt = apply_moves(xy, n, off, moved);
    free(off);
    return cnt;
}

/* Retreats onto the chroma: a point on the upper half of the outline that lies out over
 * the backdrop goes in onto the object's chroma edge. A bridge's curve can bow out past
 * a band that meets the outline at the backdrop's brightness (sedan 939's deck: 3.43 px
 * out over a soft falloff, where the same bridge's start mends sedan 809's). There the
 * luminance says nothing, but a grey body's tint runs on through its highlight band (a
 * specular highlight adds white light, the body's own colour stays in it), and the
 * backdrop is the backdrop's grey. Profiles as in reach_chroma_band, from 8 px in to
 * 10 px out in half-pixel steps along the outward normal (on the frame ch; ox, oy: xy's
 * origin in it). The backdrop's chroma and luminance are the means from 5 px out, the
 * object's chroma the mean 6 to 8 px in. Where those two chromas differ by 3.5/255 or
 * more (sedan 1220's deck, 4.9/255, and sedan 1244's tail with a contact shadow, 4.1:
 * bows 3.0-3.3 px out; the move goes only in, from the backdrop's own chroma, so a
 * faint chroma's bleed past the outline can only stop it short), the profile is
 * projected on their difference (1 the object, 0 the backdrop), and the backdrop's
 * samples are steady (the projection's rms under 0.2), the point moves in to the first
 * half-crossing inward (two samples past it) if that lies 1.25 to 6 px in, every sample
 * from 0.5 px out to the crossing is of the backdrop's brightness (to 4/255: no step
 * the contour could be on), and the point's samples from 1 px in out are of the
 * backdrop's chroma (the projection under 0.3: JPEG smears the tint's edge over 2-3 px,
 * and on coupe 1167's tail the samples 1 px in read 0.26-0.27 of the way with the
 * crossing 2.5 px in). A chroma that bleeds out past the outline only stops the move
 * short of it. Where the profile leaves the backdrop's brightness before any crossing,
 * every sample from the point to there of the backdrop's chroma (under 0.35 of the
 * way), the point moves instead onto that luminance step if it is sharp, as in
 * retreat_to_step (20/255 or more within 6 px, its steepest 1 px 0.24 of that): to the
 * half-level crossing of its first 2 px, 1.25 to 6 px in. That is a visible edge under
 * a curve out over the backdrop, the tint's crossing lagging 1-1.5 px behind it in
 * JPEG's chroma (coupe 1364's tail: the outer polish and a short bridge's steep end
 * both 2.9-3.0 px out); a band at the backdrop's brightness is of the body's chroma
 * out to the outline, so the contour on it does not move. The moves go through
 * apply_moves. Returns their count. */
static size_t retreat_to_chroma(double *xy, size_t n, const mc_plane *ch, int nc, double ox, double oy)
{
    const float CHROMA_MIN = 3.5f / 255, LUMA_TOL = 4.0f / 255, STEP_CHROMA = 0.35f;
    if (n < 8 || nc < 3)
        return 0;
    double *off = calloc(2 * n, sizeof *off);
    if (!off)
        return 0;
    const double orient = orientation(xy, n), step = 0.5, ymid = y_middle(xy, n);
    /* samples at step * k; KB: the backdrop's first, KO: the object's last, KP: the
     * point's own (to 1 px in) */
    enum { K0 = -16, K1 = 20, KB = 10, KO = -12, KP = -2, NK = K1 - K0 + 1 };
#pragma omp parallel for schedule(dynamic, 32)
    for (size_t i = 0; i < n; i++) {
        double tx, ty, nx, ny;
        if (!top_normal(xy, n, i, orient, ymid, &tx, &ty, &nx, &ny))
            continue;
        const double px = xy[2 * i] + ox, py = xy[2 * i + 1] + oy;
        float cr[NK][4], lu[NK], pr[NK], cb[4] = {0, 0, 0, 0}, co[4] = {0, 0, 0, 0}, d[4], lb = 0, noise = 0;
#define RTC_SAMPLE(k) chroma_across(ch, nc, px, py, nx, ny, tx, ty, ((k) + K0) * step, cr[k], &lu[k])
        /* most points lie on an edge: the point's own samples (1 px in to 0.5 px out, all
         * of the backdrop's brightness for a move) differ there, so those go first, then
         * the backdrop's and the object's, and the samples between last */
        RTC_SAMPLE(KP - K0);
        RTC_SAMPLE(1 - K0);
        if (fabsf(lu[KP - K0] - lu[1 - K0]) >= 2 * LUMA_TOL)
            continue;
        for (int k = KB - K0; k < NK; k++) {
            RTC_SAMPLE(k);
            for (int q = 0; q < nc; q++)
                cb[q] += cr[k][q] / (K1 - KB + 1);
            lb += lu[k] / (K1 - KB + 1);
        }
        RTC_SAMPLE(KP - K0 + 1);
        RTC_SAMPLE(KP - K0 + 2);
        int ok = 1;
        for (int k = KP - K0; k <= 1 - K0 && ok; k++)
            ok = fabsf(lu[k] - lb) < LUMA_TOL;
        if (!ok)
            continue;
        for (int k = 0; k <= KO - K0; k++) {
            RTC_SAMPLE(k);
            for (int q = 0; q < nc; q++)
                co[q] += cr[k][q] / (KO - K0 + 1);
        }
        const float dd = chroma_apart(co, cb, nc, d);
        if (dd < CHROMA_MIN)
            continue;
        for (int k = KB - K0; k < NK; k++) {
            pr[k] = chroma_project(cr[k], cb, d, dd, nc);
            noise += pr[k] * pr[k];
        }
        if (sqrtf(noise / (K1 - KB + 1)) > 0.2f)
            continue;
        for (int k = KO - K0 + 1; k < KP - K0; k++)
            RTC_SAMPLE(k);
#undef RTC_SAMPLE
        for (int k = 0; k <= 1 - K0; k++)
            pr[k] = chroma_project(cr[k], cb, d, dd, nc);
        int q = -1, kl = -1, back = 1; /* kl: the first sample off the backdrop's brightness */
        for (int k = 1 - K0; k >= 1 && ok; k--) {
            if (pr[k] >= 0.5f && pr[k - 1] >= 0.5f) {
                q = k;
                break;
            }
            const int chroma = k < KP - K0 || pr[k] < 0.30f;
            ok = fabsf(lu[k] - lb) < LUMA_TOL && chroma;
            if (!ok && chroma)
                kl = k;
            back = back && pr[k] < STEP_CHROMA;
        }
        double e = 0;
        if (q >= 0 && ok && q <= -3 - K0) /* the crossing 1.25 px in at least (below) */
            e = step * (q + K0 + (pr[q] - 0.5f) / (pr[q] - pr[q + 1] + 1e-12f));
        else if (q < 0 && kl >= 6 && back) /* a sharp step, the backdrop's chroma out to it */
            e = sharp_step(lu, kl, lb, step, K0);
        if (e > -1.25 || e < -6)
            continue;
        off[2 * i] = e * nx;
        off[2 * i + 1] = e * ny;
    }
    size_t cnt = apply_moves(xy, n, off, NULL);
    free(off);
    return cnt;
}

/* The walk that drop_spikes and fill_tinted_notches share: over the closed contour xy
 * (n points; the run never wraps past the last point), from each point on its upper half
 * the longest run of 2 to run_max points that judge takes (given the first point after
 * the run, j, and m, the count kept so far: xy[m - 1] is the point before the run, and
 * the points before it are those kept, judge reading back to xy[m - 1 - back]) gives way
 * to the chord from the point before it to the point after, points about spacing apart.
 * Each point's run is judged first on the contour as it is, all points in parallel (m =
 * i + 1); the walk takes that verdict wherever what judge reads is still the contour as
 * it was (before the first chord, and once back + 1 points have been kept since the last),
 * and judges again elsewhere: the same walk as judging every point in turn. Returns the
 * new count. */
typedef int (*run_judge)(const double *xy, size_t i, size_t j, size_t m, void *ctx);

static size_t replace_runs(double *xy, size_t n, size_t run_max, size_t back, double spacing, run_judge judge,
                           void *ctx)
{
    const double ymid = y_middle(xy, n);
    unsigned char *pre = run_max < 256 ? malloc(n ? n : 1) : NULL; /* each point's run on the contour as it is */
    if (pre) {
#pragma omp parallel for schedule(dynamic, 32)
        for (size_t i = 0; i < n; i++) {
            pre[i] = 0;
            for (size_t L = run_max; L >= 2 && xy[2 * i + 1] < ymid; L--) {
                size_t j = i + L + 1;
                if (j < n && judge(xy, i, j, i + 1, ctx)) {
                    pre[i] = (unsigned char)L;
                    break;
                }
            }
        }
    }
    size_t m = 0, kept = 0; /* kept: points kept since the last chord */
    int chords = 0;
    for (size_t i = 0; i < n; i++) {
        xy[2 * m] = xy[2 * i];
        xy[2 * m + 1] = xy[2 * i + 1];
        m++;
        kept++;
        size_t run = 0;
        if (pre && (!chords || kept > back))
            run = pre[i];
        else
            for (size_t L = run_max; L >= 2 && xy[2 * i + 1] < ymid && !run; L--) {
                size_t j = i + L + 1;
                if (j < n && judge(xy, i, j, m, ctx))
                    run = L;
            }
        if (!run)
            continue;
        const size_t j = i + run + 1;
        const double x0 = xy[2 * (m - 1)], y0 = xy[2 * (m - 1) + 1]; /* i's copy: the chord may write over i */
        const double c = hypot(xy[2 * j] - x0, xy[2 * j + 1] - y0), ux = (xy[2 * j] - x0) / c,
                     uy = (xy[2 * j + 1] - y0) / c;
        int segs = (int)(c / spacing);
        for (int q = 1; q < segs && m < j; q++) {
            xy[2 * m] = x0 + ux * c * q / segs;
            xy[2 * m + 1] = y0 + uy * c * q / segs;
            m++;
        }
        chords = 1;
        kept = 0;
        i = j - 1; /* on from j */
    }
    free(pre);
    return m;
}

/* Fills tinted notches: a short run of points (2 to 8) on the upper half of the outline
 * whose apex lies 1.6 px or more inside the chord from the point before it to the point
 * after, and 0.3 times the chord or more (none of the run more than 0.5 px out past it;
 * the chord faces up). Such a notch where the frame halfway from the apex to the chord
 * still carries the body's tint is a band's lower edge that the contour dropped to for a
 * few points, not the outline (sedan 1066's deck: 3 points 3.1 px in between two stretches
 * on the outline). The tint: the chroma there (on the frame ch, ox, oy: xy's origin in it,
 * 7 px along the chord), projected on the difference between the body's chroma 2 to 3 px
 * in from the apex and the backdrop's 4 to 6 px out past the chord (6/255 or more apart),
 * is 0.5 or more. A notch into the backdrop, the outline's own, has the backdrop's chroma
 * there. The chord takes the run's place, points about spacing apart.
 * With corner, a second walk after the last spikes are gone: a notch where a band meets
 * the rounded corner from the deck into the tail, its chord facing diagonally (the
 * outward normal 37 to 70 degrees off straight up), may be a run of up to 16 points and
 * 0.15 times its chord deep, where the corner is convex: the points 5 before and 5
 * after the run lie inside the chord's line. Coupe 1399's tail corner: 15 points 3.9 px
 * inside the outline, 2.3 px inside their chord (15.3 px), the band's tint there 0.74 of
 * the body's (3.87 -> 1.59 px); coupe 1491's, further down the corner: 10 points 3 px
 * inside, 1.9 px inside their chord (12.2 px, facing 67 degrees off up: 3.02 -> 1.65 px;
 * up to 60 degrees it missed it). A notch there 4 px or more and 0.4 times its chord
 * deep is taken without the tint: a convex rounded corner does not fold in so sharply,
 * and a band at the backdrop's brightness on a body with no tint leaves only the fold
 * (coupe 1487's tail corner: 15 points, 4.5 px inside a 10.4 px chord, the body's chroma
 * the backdrop's: 5.87 -> 1.76 px). On the first walk those limits took gentle sags
 * along the decks, and chords from spikes that the next drop_spikes took away (sedan
 * 1052's corner 1.63 -> 2.25 px, coupe 1167's 1.28 -> 3.29); without the convex flanks a
 * chord cut the Rivian's concave step from its roof down to its deck, 5.9 px over the
 * backdrop, a JPEG fringe there passing for the tint. Returns the new count. */
typedef struct {
    const mc_plane *ch;
    int nc;
    double ox, oy, orient;
    int corner;
    size_t n;
} notch_ctx;

static int tinted_notch(const double *xy, size_t i, size_t j, size_t m, void *vctx)
{
    const double H_MIN = 1.6, OUT_TOL = 0.5, NY_UP = -0.5, NY_CORNER = -0.8, NY_SIDE = -0.34, DEEP = 4.0,
                 DEEP_RATIO = 0.4;
    const size_t FLANK = 5;
    const float CHROMA_MIN = 6.0f / 255, TINT = 0.5f;
    const notch_ctx *k_ = vctx;
    const mc_plane *ch = k_->ch;
    const int nc = k_->nc;
    const double x0 = xy[2 * (m - 1)], y0 = xy[2 * (m - 1) + 1];
    double ux = xy[2 * j] - x0, uy = xy[2 * j + 1] - y0, c = hypot(ux, uy);
    if (c < 0.5)
        return 0;
    ux /= c;
    uy /= c;
    const double nx = k_->orient * uy, ny = -k_->orient * ux; /* the chord's outward normal */
    if (ny > (k_->corner ? NY_SIDE : NY_UP) || (k_->corner && ny <= NY_CORNER))
        return 0;
    const double RATIO = k_->corner ? 0.15 : 0.3;
    double hmax = 0, hmin = 0; /* inward of the chord */
    size_t ap = i;
    for (size_t q = i + 1; q < j; q++) {
        double h = -((xy[2 * q] - x0) * nx + (xy[2 * q + 1] - y0) * ny);
        if (h > hmax) {
            hmax = h;
            ap = q;
        }
        if (h < hmin) /* (a plain compare: fmin is a call, in the innermost loop) */
            hmin = h;
    }
    if (hmax < H_MIN || hmax < RATIO * c || hmin < -OUT_TOL)
        return 0;
    if (k_->corner) { /* a convex corner: the points FLANK before and after lie inside the chord's line */
        if (m < FLANK + 1 || j + FLANK >= k_->n)
            return 0;
        const size_t a = m - 1 - FLANK, b = j + FLANK;
        if (-((xy[2 * a] - x0) * nx + (xy[2 * a + 1] - y0) * ny) <= 0 ||
            -((xy[2 * b] - x0) * nx + (xy[2 * b + 1] - y0) * ny) <= 0)
            return 0;
    }
    if (k_->corner && hmax >= DEEP && hmax >= DEEP_RATIO * c) /* a fold no rounded corner has: no tint needed */
        return 1;
    const double ax = xy[2 * ap] + k_->ox, ay = xy[2 * ap + 1] + k_->oy;
    float cm[4], co[4] = {0, 0, 0, 0}, cb[4] = {0, 0, 0, 0}, cs[4], l, dd = 0, v = 0;
    chroma_across(ch, nc, ax, ay, nx, ny, ux, uy, 0.5 * hmax, cm, &l);
    for (int s = 2; s <= 3; s++) {
        chroma_across(ch, nc, ax, ay, nx, ny, ux, uy, -s, cs, &l);
        for (int k = 0; k < nc; k++)
            co[k] += cs[k] / 2;
    }
    for (int s = 4; s <= 6; s++) {
        chroma_across(ch, nc, ax, ay, nx, ny, ux, uy, hmax + s, cs, &l);
        for (int k = 0; k < nc; k++)
            cb[k] += cs[k] / 3;
    }
    for (int k = 0; k < nc; k++) {
        const float d = co[k] - cb[k];
        dd += d * d;
        v += (cm[k] - cb[k]) * d;
    }
    return sqrtf(dd) >= CHROMA_MIN && v >= TINT * dd;
}

static size_t fill_tinted_notches(double *xy, size_t n, const mc_plane *ch, int nc, double ox, double oy,
                                  double spacing, int corner)
{
    if (n < 32 || nc < 3)
        return n;
    notch_ctx ctx = {ch, nc, ox, oy, orientation(xy, n), corner, n};
    return replace_runs(xy, n, corner ? 16 : 8, corner ? 5 /* tinted_notch's FLANK */ : 0, spacing, tinted_notch, &ctx);
}

/* Drops spikes: a short run of points (2 to run_max) that the polish or a chroma snap
 * took out over the backdrop and back (a JPEG block's chroma bleeding past a grey top:
 * sedan 426's nose, 505's tail). A run is one where, off the chord from the point before
 * it to the point after, its apex lies h_lo to h_hi px out, and 0.3 times the chord's
 * length, and none of it more than 0.5 px in (up to 6 px in where the outline runs on
 * along the chord at both ends, as below for a bulge, and with moved such a run may be
 * up to run_max + 12 points long: a jog, a spike that the polish took out over the
 * backdrop beside a notch in to a band's edge, sedan 1293's deck 4.65 -> 1.35 px; the
 * longest run from a point goes, so the run over both wins over the spike's chord to
 * the notch's foot); and where the apex lies out past both flanks' lines (each through
 * the run's end and the point 5 beyond it) by a quarter of its height or more: a spike
 * sticks out of the outline, a rounded corner that a band meets at the backdrop's
 * brightness lies inside its flanks' lines (coupe 705's tail: its corner went for a
 * chord, 3.3 px in). A lower bulge (its apex 0.12 to 0.3 times the
 * chord out) counts where the outline runs on along the chord at both ends (over the 5
 * points beyond each, within 15 degrees of it: a straight flank, never a rounded
 * corner) and none of its points is one that reach_chroma_band moved out (marked in
 * moved, n bytes; NULL: no bulge counts): the snake's balloon bowed out over a flank
 * where a band meets the outline at the backdrop's brightness (SUV 424's tail, 3.1 px),
 * not a band's chroma; nor where the chord would cut a corner through a band: the
 * outline turns past the run (the 10 points beyond either end more than 15 degrees off
 * the chord) and, from 3 of its points 2 px or more out, down to the chord lies a band
 * of the body's chroma at the backdrop's brightness (band_inside; coupe 1140's tail, a
 * mesa of the chroma's bleed and then the corner itself, its chord 3 px inside the
 * corner; a mesa on a straight roof over the same bleed still goes, coupe 1139). And
 * where 1 px in from its apex the frame ch (ox, oy: xy's origin in it) is the backdrop
 * 4 to 6 px beyond the apex: its brightness to 4/255, its chroma to 6/255 (each
 * averaged over 7 px along the chord), and none of those 7 px 10/255 or more off its
 * brightness. A real protrusion (an antenna's foot, a
 * mirror, the Bronco's windscreen pillar, 3 px wide) differs from the backdrop there.
 * The longest such run from a point goes; the chord takes its place, points about
 * spacing apart. Only over the upper half of the outline: below, beyond a tyre's foot
 * lies its shadow, no backdrop. Returns the new count. */
typedef struct {
    const mc_plane *ch;
    int nc;
    double ox, oy, orient, h_lo, h_hi;
    const unsigned char *moved;
    size_t n, plain_max;
} spike_ctx;

/* Whether the run i+1..j-1 may pass spike_run's first test on its extent across the
 * chord (dx, dy) from i to j (within h_lo to h_hi, ratio of the chord or more, no point
 * more than jog_in px inside), measured without the chord's length as a divisor: the cross
 * products against (dx, dy) are the extents times the chord's length, to rounding far
 * under the margins here (1e-6 of the bound, and 1e-9 px), so a run refused here is one
 * that spike_run refuses; the rest go on to its own test. Most runs stop here, without
 * hypot, a library call. */
static int spike_may_pass(const double *xy, size_t i, size_t j, double dx, double dy, double orient, double h_lo,
                          double h_hi, double ratio, double jog_in)
{
    const double c = sqrt(dx * dx + dy * dy), x0 = xy[2 * i], y0 = xy[2 * i + 1];
    const double lo = 1 - 1e-6, hi = 1 + 1e-6, eps = 1e-9;
    double gmax = 0, gmin = 0;
    for (size_t q = i + 1; q < j; q++) {
        const double g = orient * ((xy[2 * q] - x0) * dy - (xy[2 * q + 1] - y0) * dx);
        gmax = g > gmax ? g : gmax;
        gmin = g < gmin ? g : gmin;
    }
    return !(gmax < h_lo * c * lo - eps || gmax > h_hi * c * hi + eps || gmax < ratio * c * c * lo - eps ||
             gmin < -jog_in * c * hi - eps);
}

static int spike_run(const double *xy, size_t i, size_t j, size_t m, void *vctx)
{
    const size_t FLANK = 5;
    const int BAND_PTS = 3;
    const double SPIKE_RATIO = 0.3, BULGE_RATIO = 0.12, FLANK_COS = 0.966, WEDGE = 0.25, BAND_H = 2.0, JOG_IN = 6.0;
    const float LUMA_TOL = 4.0f / 255, CHROMA_TOL = 6.0f / 255, LONE_TOL = 10.0f / 255;
    const spike_ctx *k_ = vctx;
    const mc_plane *ch = k_->ch;
    const int nc = k_->nc;
    const double orient = k_->orient;
    const size_t n = k_->n;
    const unsigned char *moved = k_->moved;
    double ux = xy[2 * j] - xy[2 * i], uy = xy[2 * j + 1] - xy[2 * i + 1];
    if (!spike_may_pass(xy, i, j, ux, uy, orient, k_->h_lo, k_->h_hi, BULGE_RATIO, JOG_IN))
        return 0;
    double c = hypot(ux, uy);
    if (c < 0.5)
        return 0;
    ux /= c;
    uy /= c;
    const double nx = orient * uy, ny = -orient * ux, x0 = xy[2 * i], y0 = xy[2 * i + 1];
    /* the run's extent across the chord (the innermost loop of drop_spikes: two
     * running maxima and minima, plain compares, no index), then the apex, the first
     * point at the maximum, only for a run that passes */
    double hmax = 0, hmin = 0, hmax2 = 0, hmin2 = 0;
    {
        size_t q = i + 1;
        for (; q + 1 < j; q += 2) {
            double h = (xy[2 * q] - x0) * nx + (xy[2 * q + 1] - y0) * ny;
            double h2 = (xy[2 * q + 2] - x0) * nx + (xy[2 * q + 3] - y0) * ny;
            hmax = h > hmax ? h : hmax;
            hmin = h < hmin ? h : hmin;
            hmax2 = h2 > hmax2 ? h2 : hmax2;
            hmin2 = h2 < hmin2 ? h2 : hmin2;
        }
        if (q < j) {
            double h = (xy[2 * q] - x0) * nx + (xy[2 * q + 1] - y0) * ny;
            hmax = h > hmax ? h : hmax;
            hmin = h < hmin ? h : hmin;
        }
    }
    hmax = hmax2 > hmax ? hmax2 : hmax;
    hmin = hmin2 < hmin ? hmin2 : hmin;
    if (hmax < k_->h_lo || hmax > k_->h_hi || hmax < BULGE_RATIO * c || hmin < -JOG_IN)
        return 0;
    size_t ap = i; /* (hmax > 0 is one of the run's own h, computed alike) */
    if (hmax > 0)
        for (ap = i + 1; (xy[2 * ap] - x0) * nx + (xy[2 * ap + 1] - y0) * ny != hmax;)
            ap++;
    if (hmin >= -0.5 && j - i - 1 > k_->plain_max)
        return 0; /* past plain_max points only a jog */
    /* the flanks: the 5 points before the run (those already kept, i's copy last, or
     * the tail's at the start) and the 5 after it */
    const int flanks = j + FLANK < n;
    const double *pi = xy + 2 * (m - 1), *pj = xy + 2 * j, *pa = xy + 2 * ap;
    double bx = 0, by = 0, fx = 0, fy = 0, bl = 0, fl = 0;
    if (flanks) {
        const double *pb = m > FLANK ? xy + 2 * (m - 1 - FLANK) : xy + 2 * ((i + n - FLANK) % n);
        bx = pi[0] - pb[0];
        by = pi[1] - pb[1];
        fx = pj[2 * FLANK] - pj[0];
        fy = pj[2 * FLANK + 1] - pj[1];
        bl = hypot(bx, by);
        fl = hypot(fx, fy);
    }
    /* the outline runs on along the chord at both ends (the 5 points beyond each within 15 degrees of it) */
    const int along = flanks && bl > 0 && fl > 0 &&
                      !((bx * ux + by * uy) < FLANK_COS * bl || (fx * ux + fy * uy) < FLANK_COS * fl);
    if (hmin < -0.5 && !along)
        return 0;                  /* a notch beside the spike only where the outline runs on along the chord: a jog */
    if (hmax >= SPIKE_RATIO * c) { /* a spike: out past both flanks' lines */
        if (flanks && bl > 0 && fl > 0 &&
            fmin(orient * ((pa[0] - pi[0]) * by - (pa[1] - pi[1]) * bx) / bl,
                 orient * ((pa[0] - pj[0]) * fy - (pa[1] - pj[1]) * fx) / fl) < WEDGE * hmax)
            return 0;
    } else { /* a bulge: on a straight flank, not the band's chroma */
        int mv = !moved || !along;
        for (size_t q = i; q <= j && !mv; q++)
            mv = moved[q];
        if (mv)
            return 0;
        int cuts = 0, turns = 0; /* the chord cuts a corner through a band of the body's chroma */
        if (j + 2 * FLANK < n && m > 2 * FLANK) {
            const double *pb2 = xy + 2 * (m - 1 - 2 * FLANK), *pf2 = pj + 4 * FLANK;
            const double b2x = pi[0] - pb2[0], b2y = pi[1] - pb2[1], f2x = pf2[0] - pj[0], f2y = pf2[1] - pj[1];
            turns = (b2x * ux + b2y * uy) < FLANK_COS * hypot(b2x, b2y) ||
                    (f2x * ux + f2y * uy) < FLANK_COS * hypot(f2x, f2y);
        }
        for (size_t q = i + 1; q < j && turns && cuts < BAND_PTS; q++) {
            const double hq = (xy[2 * q] - xy[2 * i]) * nx + (xy[2 * q + 1] - xy[2 * i + 1]) * ny;
            cuts += hq >= BAND_H && band_inside(ch, nc, xy[2 * q] + k_->ox, xy[2 * q + 1] + k_->oy, -nx, -ny, hq, 0);
        }
        if (cuts >= BAND_PTS)
            return 0;
    }
    float cin[4] = {0, 0, 0, 0}, cout[4] = {0, 0, 0, 0}, cc[4], lone[7], li = 0, lb = 0, d2 = 0;
    const double ax = xy[2 * ap] + k_->ox, ay = xy[2 * ap + 1] + k_->oy;
    for (int t = -3; t <= 3; t++) {
        colour_at(ch, nc, ax - nx + t * ux, ay - ny + t * uy, cc);
        lone[t + 3] = 0;
        for (int k = 0; k < nc; k++) {
            cin[k] += cc[k] / 7;
            lone[t + 3] += cc[k] / (float)nc;
        }
        for (int s = 4; s <= 6; s++) {
            colour_at(ch, nc, ax + s * nx + t * ux, ay + s * ny + t * uy, cc);
            for (int k = 0; k < nc; k++)
                cout[k] += cc[k] / 21;
        }
    }
    for (int k = 0; k < nc; k++) {
        li += cin[k] / (float)nc;
        lb += cout[k] / (float)nc;
    }
    for (int k = 0; k < nc; k++) {
        float dk = (cin[k] - li) - (cout[k] - lb);
        d2 += dk * dk;
    }
    int thin = 0; /* a thin post under the apex, one sample or two */
    for (int t = 0; t < 7; t++)
        thin |= fabsf(lone[t] - lb) >= LONE_TOL;
    return fabsf(li - lb) < LUMA_TOL && sqrtf(d2) < CHROMA_TOL && !thin;
}

static size_t drop_spikes(double *xy, size_t n, const mc_plane *ch, int nc, double ox, double oy, double spacing,
                          const unsigned char *moved, size_t run_max, double h_lo, double h_hi)
{
    enum { JOG_EXTRA = 12 }; /* a jog's run may be this many points longer */
    if (n < 32)
        return n;
    spike_ctx ctx = {ch, nc, ox, oy, orientation(xy, n), h_lo, h_hi, moved, n, run_max};
    return replace_runs(xy, n, moved ? run_max + JOG_EXTRA : run_max, 2 * 5 /* spike_run's 2 FLANK */, spacing,
                        spike_run, &ctx);
}

/* Cuts small loops out of a closed polyline: where segment i crosses segment j a few
 * points on (a knot the snake or the polish tied, a pixel or two across), the points
 * between go and the crossing takes their place. Returns the new count. */
static size_t cut_loops(double *xy, size_t n, size_t span)
{
    if (n < 16)
        return n;
    size_t m = 0;
    for (size_t i = 0; i < n; i++) {
        double ax = xy[2 * i], ay = xy[2 * i + 1];
        size_t i1 = (i + 1) % n;
        double bx = xy[2 * i1], by = xy[2 * i1 + 1];
        size_t cut = 0;
        double cx = 0, cy = 0;
        double lx = fmin(ax, bx), hx = fmax(ax, bx), ly = fmin(ay, by), hy = fmax(ay, by);
        for (size_t k = 2; k <= span && i + k + 1 < n; k++) {
            size_t j = i + k, j1 = j + 1;
            double px = xy[2 * j], py = xy[2 * j + 1], qx = xy[2 * j1], qy = xy[2 * j1 + 1];
            if ((px < lx && qx < lx) || (px > hx && qx > hx) || (py < ly && qy < ly) || (py > hy && qy > hy))
                continue; /* apart: no crossing */
            double d = (bx - ax) * (qy - py) - (by - ay) * (qx - px);
            if (fabs(d) < 1e-12)
                continue;
            double t = ((px - ax) * (qy - py) - (py - ay) * (qx - px)) / d;
            double u = ((px - ax) * (by - ay) - (py - ay) * (bx - ax)) / d;
            if (t > 0 && t < 1 && u > 0 && u < 1) {
                cut = j;
                cx = ax + t * (bx - ax);
                cy = ay + t * (by - ay);
            }
        }
        xy[2 * m] = ax;
        xy[2 * m + 1] = ay;
        m++;
        if (cut) {
            xy[2 * m] = cx;
            xy[2 * m + 1] = cy;
            m++;
            i = cut; /* goes on from the far segment's end point */
        }
    }
    return m;
}

static double det3(double M[3][3])
{
    return M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) - M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
           M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]);
}

/* Under each tyre that stands in a contact shadow's strip, the tyre's outline and the
 * strip are alike (both dark): the contour there follows the strip's rows, cut to a
 * circle fitted at working resolution, and meets the tyre's flanks with a jog. The
 * tyre's own outline above the strip says where it goes: a circle is fitted (least
 * squares, Kasa) to the contour's points on the tyre's lower flanks (below its centre,
 * running across its radius, within 15 % of the working circle's radius of that circle,
 * up to where the contour leaves the tyre), and the stretch in the strip's rows gives
 * way to that circle's arc, where 10 points or more on either
 * flank gave it (or 30 on one), it agrees with the working one (centre and radius to a
 * quarter of its radius; 15 % from one flank) and fits its flanks to 0.7 px; the
 * flanks are taken again within 2 px of the first fit, and fitted once more.
 * fb is in working pixels, the contour in the box at rx0, ry0 (sx, sy input px per
 * working px). Returns the new count; *pxy (capacity *cap points) may be reallocated. */
static size_t tyre_feet_arcs(double **pxy, size_t n, size_t *cap, const floor_band *fb, int rx0, int ry0, double sx,
                             double sy, double spacing)
{
    if (!fb->on || n < 64)
        return n;
    for (int t = 0; t < fb->nt; t++) {
        double *xy = *pxy;
        const double cxf = (fb->cx[t] + 0.5) * sx - 0.5 - rx0, cyf = (fb->cy[t] + 0.5) * sy - 0.5 - ry0,
                     Rf = fb->r[t] * 0.5 * (sx + sy), yb = (fb->y0 + 0.5) * sy - 0.5 - ry0 - 2;
#define IN_BAND(k) (xy[2 * (k)] >= cxf - Rf - 4 && xy[2 * (k)] <= cxf + Rf + 4 && xy[2 * (k) + 1] >= yb)
        long low = -1;
        for (size_t k = 0; k < n; k++)
            if (IN_BAND(k) && (low < 0 || xy[2 * k + 1] > xy[2 * low + 1]))
                low = (long)k;
        if (low < 0)
            continue;
        /* the stretch in the strip's rows around the lowest point, gaps of 3 allowed */
        long i0 = low, i1 = low, N = (long)n;
        for (long gap = 0, k = low - 1; k > low - N / 4 && gap <= 3; k--) {
            long q = (k % N + N) % N;
            if (IN_BAND(q)) {
                i0 = k;
                gap = 0;
            } else
                gap++;
        }
        for (long gap = 0, k = low + 1; k < low + N / 4 && gap <= 3; k++) {
            long q = k % N;
            if (IN_BAND(q)) {
                i1 = k;
                gap = 0;
            } else
                gap++;
        }
#undef IN_BAND
        /* the flanks: up to 60 points on either side, below the tyre's centre and across
         * its radius, near the working circle; then once more near the first fit */
        double rcx = cxf, rcy = cyf, rR = Rf, tol = 0.15 * Rf + 2, cx = 0, cy = 0, R = 0;
        int nf[2] = {0, 0}, ok = 0;
        long c0[2] = {1, 1}, g0[2] = {1, 1}; /* each flank's first point (a jog where the strip was cut is passed over) */
        for (int pass = 0; pass < 2; pass++) {
            double S[3][3] = {{0}}, B[3] = {0}, fx, fy, fR;
            nf[0] = nf[1] = 0;
            for (int side = 0; side < 2; side++)
                for (long c = 1; c <= 60 + c0[side]; c++) {
                    long k = side ? i1 + c : i0 - c, q = (k % N + N) % N, qn = ((k + 2) % N + N) % N,
                         qp = ((k - 2) % N + N) % N;
                    double x = xy[2 * q], y = xy[2 * q + 1];
                    double tx = xy[2 * qn] - xy[2 * qp], ty = xy[2 * qn + 1] - xy[2 * qp + 1], tl = hypot(tx, ty),
                           rl = hypot(x - rcx, y - rcy);
                    if (y < rcy || y >= yb || fabs(rl - rR) > tol ||
                        (tl > 0 && rl > 0 && fabs(tx * (x - rcx) + ty * (y - rcy)) > 0.3 * tl * rl)) {
                        if (!nf[side] && c < 12 && y >= rcy)
                            continue;
                        break; /* above the centre, or off the tyre (the body, a bumper: not across the radius) */
                    }
                    if (!nf[side])
                        c0[side] = c;
                    double r[3] = {x, y, 1}, z = -(x * x + y * y);
                    for (int u = 0; u < 3; u++) {
                        for (int v = 0; v < 3; v++)
                            S[u][v] += r[u] * r[v];
                        B[u] += r[u] * z;
                    }
                    nf[side]++;
                }
            if ((nf[0] < 10 || nf[1] < 10) && nf[0] + nf[1] < 30)
                break;
            /* 3 x 3 by Cramer's rule */
            double det = det3(S);
            if (fabs(det) < 1e-12)
                break;
            double sol[3];
            for (int c = 0; c < 3; c++) {
                double M[3][3];
                for (int u = 0; u < 3; u++)
                    for (int v = 0; v < 3; v++)
                        M[u][v] = v == c ? B[u] : S[u][v];
                sol[c] = det3(M) / det;
            }
            fx = -0.5 * sol[0];
            fy = -0.5 * sol[1];
            double R2 = fx * fx + fy * fy - sol[2];
            if (!(R2 > 0))
                break;
            fR = sqrt(R2);
            /* one flank short (the body meets the tyre low there): the circle must agree more closely */
            const double agree = nf[0] < 10 || nf[1] < 10 ? 0.15 : 0.25;
            if (fabs(fR - Rf) > agree * Rf || hypot(fx - cxf, fy - cyf) > agree * Rf || fy + fR < yb)
                break;
            double rms = 0;
            for (int side = 0; side < 2; side++)
                for (long c = c0[side]; c < c0[side] + nf[side]; c++) {
                    long k = side ? i1 + c : i0 - c, q = (k % N + N) % N;
                    double e = hypot(xy[2 * q] - fx, xy[2 * q + 1] - fy) - fR;
                    rms += e * e;
                }
            if (sqrt(rms / (nf[0] + nf[1])) > 0.7)
                break;
            ok = 1; /* this pass's fit stands; a second that fails leaves the first */
            rcx = cx = fx;
            rcy = cy = fy;
            rR = R = fR;
            g0[0] = c0[0];
            g0[1] = c0[1];
            tol = 2;
        }
        if (!ok)
            continue;
        i0 -= g0[0] - 1;
        i1 += g0[1] - 1;
        /* the arc from the point before the stretch to the one after, through the bottom */
        long qa = ((i0 - 1) % N + N) % N, qb = (i1 + 1) % N;
        double a0 = atan2(xy[2 * qa + 1] - cy, xy[2 * qa] - cx), a1 = atan2(xy[2 * qb + 1] - cy, xy[2 * qb] - cx);
        double sweep = a1 - a0;
        const double pi = 3.14159265358979323846;
        while (sweep <= -pi)
            sweep += 2 * pi;
        while (sweep > pi)
            sweep -= 2 * pi;
        double mid = a0 + 0.5 * sweep; /* through the bottom (pi / 2, y down), or the other way round */
        if (cos(mid - pi / 2) < 0)
            sweep = sweep > 0 ? sweep - 2 * pi : sweep + 2 * pi;
        int ns = (int)(fabs(sweep) * R / spacing + 0.5);
        long drop = i1 - i0 + 1;
        size_t m = n - (size_t)drop + (size_t)(ns > 1 ? ns - 1 : 0);
        double *o = malloc(2 * (m + 8) * sizeof *o);
        if (!o || drop >= N / 2)
            return free(o), n;
        size_t w = 0;
        /* from qb on round to qa, then the arc */
        for (long c = 0; c < N - drop; c++) {
            long q = (qb + c) % N;
            o[2 * w] = xy[2 * q];
            o[2 * w + 1] = xy[2 * q + 1];
            w++;
        }
        for (int s = 1; s < ns; s++) {
            double a = a0 + sweep * s / ns;
            o[2 * w] = cx + R * cos(a);
            o[2 * w + 1] = cy + R * sin(a);
            w++;
        }
        free(*pxy);
        *pxy = o;
        *cap = m + 8;
        n = w;
    }
    return n;
}

/* The total-least-squares line through points a..b of P (a < b): its direction, from
 * a towards b, into (*dx, *dy); returns the largest distance of those points from it. */
static double flank_line(const double *P, long a, long b, double *dx, double *dy)
{
    double mx = 0, my = 0, sxx = 0, sxy = 0, syy = 0, r = 0;
    const long c = b - a + 1;
    for (long q = a; q <= b; q++) {
        mx += P[2 * q];
        my += P[2 * q + 1];
    }
    mx /= (double)c;
    my /= (double)c;
    for (long q = a; q <= b; q++) {
        double x = P[2 * q] - mx, y = P[2 * q + 1] - my;
        sxx += x * x;
        sxy += x * y;
        syy += y * y;
    }
    double th = 0.5 * atan2(2 * sxy, sxx - syy), ux = cos(th), uy = sin(th);
    if (ux * (P[2 * b] - P[2 * a]) + uy * (P[2 * b + 1] - P[2 * a + 1]) < 0) {
        ux = -ux;
        uy = -uy;
    }
    for (long q = a; q <= b; q++)
        r = fmax(r, fabs(ux * (P[2 * q + 1] - my) - uy * (P[2 * q] - mx)));
    *dx = ux;
    *dy = uy;
    return r;
}

/* a candidate for the deepest chord at a dip: its ends, how deep the dip lies inside
 * it, whether a far first try's, and its end tangents */
typedef struct {
    long i, j;
    double in;
    int far;
    double T[4];
} deep_chord;

/* The bridge's cubic Hermite from (ix, iy) to (jx, jy), end tangents bT (x, y at i, then
 * at j), at u in [0, 1]. */
static void hermite_at(double ix, double iy, double jx, double jy, const double *bT, double u, double *x, double *y)
{
    const double u2 = u * u, u3 = u2 * u;
    *x = (2 * u3 - 3 * u2 + 1) * ix + (u3 - 2 * u2 + u) * bT[0] + (-2 * u3 + 3 * u2) * jx + (u3 - u2) * bT[2];
    *y = (2 * u3 - 3 * u2 + 1) * iy + (u3 - 2 * u2 + u) * bT[1] + (-2 * u3 + 3 * u2) * jy + (u3 - u2) * bT[3];
}

enum { CURVE_M = 32 }; /* a bridge's curve in CURVE_M steps */

/* The bridge's curve from (ix, iy) to (jx, jy), a cubic Hermite whose end tangents are
 * the unit directions (bx, by) at i and (fx, fy) at j times the chord's length L: its
 * CURVE_M + 1 samples (hx, hy) and their tangents (tx, ty). */
static void bridge_curve(double ix, double iy, double jx, double jy, double L, double bx, double by, double fx,
                         double fy, double *hx, double *hy, double *tx, double *ty)
{
    for (int s = 0; s <= CURVE_M; s++) {
        double u = (double)s / CURVE_M, u2 = u * u, u3 = u2 * u;
        double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
        double d00 = 6 * u2 - 6 * u, d10 = 3 * u2 - 4 * u + 1, d01 = -6 * u2 + 6 * u, d11 = 3 * u2 - 2 * u;
        hx[s] = h00 * ix + h10 * L * bx + h01 * jx + h11 * L * fx;
        hy[s] = h00 * iy + h10 * L * by + h01 * jy + h11 * L * fy;
        tx[s] = d00 * ix + d10 * L * bx + d01 * jx + d11 * L * fx;
        ty[s] = d00 * iy + d10 * L * by + d01 * jy + d11 * L * fy;
    }
}

/* how a dip lies against its bridge's curve */
typedef struct {
    double depth;   /* the farthest of its points inside the curve */
    double outside; /* the farthest outside it */
    double steep;   /* the largest change of the signed depth over two points */
    long sq;        /* the later of those two points (-1: none) */
    long q;         /* the deepest point (-1: none inside) */
    int s;          /* the curve's sample nearest it */
    int cut;        /* stopped where a point lay farther outside than out_stop (the rest unset) */
} dip_depth;

/* How the dip's points i+1..j-1 of P lie against the curve sampled in hx, hy (tangents
 * tx, ty; CURVE_M + 1 samples); sg, the outline's orientation, tells inside from out.
 * At the first point farther outside than out_stop it stops, cut set: the callers take
 * no bridge whose dip lies that far out. Points marked in blip (may be NULL) that lie
 * outside the curve are passed over (bridge_notches' blips). */
MC_VEC static dip_depth dip_against_curve(const double *P, long i, long j, const double *hx, const double *hy,
                                          const double *tx, const double *ty, double sg, double out_stop,
                                          const unsigned char *blip)
{
    dip_depth r = {0, 0, 0, -1, -1, 0, 0};
    double d1 = 0, d2 = 0;
    for (long q = i + 1; q < j; q++) {
        /* squared distances to the samples (a plain loop), their least in four running
         * minima, and the nearest sample the first at it */
        const double qx = P[2 * q], qy = P[2 * q + 1];
        double sd[CURVE_M + 1], m[4] = {1e30, 1e30, 1e30, 1e30};
        for (int s = 0; s <= CURVE_M; s++) {
            double dx = qx - hx[s], dy = qy - hy[s];
            sd[s] = dx * dx + dy * dy;
        }
        int s = 0;
        for (; s + 4 <= CURVE_M + 1; s += 4)
            for (int k = 0; k < 4; k++)
                m[k] = sd[s + k] < m[k] ? sd[s + k] : m[k];
        for (; s <= CURVE_M; s++)
            m[0] = sd[s] < m[0] ? sd[s] : m[0];
        double dmin = m[0];
        for (int k = 1; k < 4; k++)
            dmin = m[k] < dmin ? m[k] : dmin;
        int sb = 0;
        if (dmin < 1e30)
            while (sd[sb] != dmin)
                sb++;
        dmin = sqrt(dmin);
        double side = sg * (tx[sb] * (qy - hy[sb]) - ty[sb] * (qx - hx[sb]));
        if (side <= 0 && blip && blip[q])
            continue;
        if (side > 0) {
            if (dmin > r.depth) {
                r.q = q;
                r.s = sb;
            }
            r.depth = dmin > r.depth ? dmin : r.depth; /* (plain compares: fmax is a call) */
        } else {
            r.outside = dmin > r.outside ? dmin : r.outside;
            if (r.outside > out_stop) {
                r.cut = 1;
                return r;
            }
        }
        double ds = side > 0 ? dmin : -dmin; /* the depth's change over 2 points */
        if (q >= i + 3 && fabs(ds - d2) > r.steep) {
            r.steep = fabs(ds - d2);
            r.sq = q;
        }
        d2 = d1;
        d1 = ds;
    }
    return r;
}

/* How far the points i+1..j-1 of P lie inside the chord from i to j, at most (sg: the
 * outline's orientation) */
static double inside_chord(const double *P, long i, long j, double sg)
{
    const double ix = P[2 * i], iy = P[2 * i + 1], jx = P[2 * j], jy = P[2 * j + 1], L = hypot(jx - ix, jy - iy);
    const double ux = (jx - ix) / L, uy = (jy - iy) / L;
    double in = -1e30;
    for (long q = i + 1; q < j; q++) {
        const double d = sg * (ux * (P[2 * q + 1] - iy) - uy * (P[2 * q] - ix));
        in = d > in ? d : in; /* (plain compares: fmax is a call) */
    }
    return in;
}

/* A dip round the object's top corner, under a band at the backdrop's brightness: the
 * contour drops off the roof to the band's lower edge, runs along it and meets the
 * outline again down the tail, past the corner, so the curve from the roof to the tail
 * bulges out past the chord as over a rounded convex corner, which bridge_notches' tries
 * take for the outline's own (coupe 707: the contour 4.1 px inside the corner). Here the
 * frame decides. A start i (ihi down to ilo) and an end j (from jlo, reach points on at
 * most, short of a dent mark 2) whose flanks, the lines fitted to the 9 points before i
 * and after j, are straight to 0.6 px and turn towards the object by 15 to 110 degrees;
 * the curve tangent to them (bridge_curve) lies 3 px or more outside the dip and nowhere
 * 0.5 px inside it, over a dip entered by a drop (1.6 px over two points) that lies 6 px
 * or more inside its chord; and the band lies between the dip's deepest point and the
 * curve. On the frame ch (nc planes; xy's origin in it ox, oy), along the line from the
 * curve to that point and on, each sample averaged over 7 px across it: the body 3 px
 * past the point must differ in chroma from the backdrop 4 to 6 px out past the curve by
 * 2.5/255 or more, and half way from the point to the curve the frame must be of the
 * body's chroma (0.5 or more of that difference) at the backdrop's brightness (to 3/255:
 * a band 3.8/255 brighter has an edge of its own, and the tries' bridge along it was
 * right where the corner's curve bowed 3 px out, coupe 1092 1.29 -> 2.91 px), or up to
 * 6/255 brighter where the curve itself lies on the body's chroma (band_inside's bright
 * test: coupe 1296's tail, a band 4.8/255 brighter, the curve on the body's darker rim,
 * 7.01 -> 1.76 px; on 1092 the curve lies out over the chroma's bleed, 0.5 of it). Over a
 * corner that is the outline's own the curve goes out over the backdrop and half way
 * lies on it (coupe 314's tail); a pocket of the backdrop under an overhang is of the
 * backdrop's chroma there (the CR-V's roof spoiler: 0.0 of it; a test for any chroma
 * 2/255 off the backdrop's took JPEG's colour fringes in the white for a band, and the
 * contour went 9 px out over the pocket). Or, where the body's chroma is no different
 * (a grey body on a grey backdrop, the JPEG's chroma within 1/255 of it), over a dip 4.5
 * px or more inside its chord, the band's faint luminance step at the curve
 * (luma_band_inside: coupe 1362's tail, both cases, a band 3.5/255 brighter than the
 * backdrop round the corner, 8.54 and 5.31 -> 1.19 and 1.49 px; a dip 4.5 px inside its
 * chord with the chroma's say took coupes 1222, 437, 824 and 705 with a contact shadow
 * past their corners, 1222 1.35 -> 3.21 px, 705 2.35 -> 4.02). Nor may the contour have
 * come up out of the band onto the outline well before j: half way from the deepest point
 * to j, where it lies 1.5 px or more inside the curve, the frame half way between them is
 * not of the backdrop's chroma under a tinted body (backdrop_half_way: coupe 1501's deck
 * runs straight on to the corner, and the contour on it, back on the outline 23 points
 * before the corner's end, lay 3.6 px under the curve, half way 0.28 of the body's
 * chroma; coupes 707 and 1358 and sedan 1387, the contour on the band's edge up to the
 * corner, 0.52-0.97). Of those, from the
 * latest start (the roof's last straight run before the drop; one further back bowed
 * out 1-2 px past the truth, coupe 707 1.59 against 1.32 px), the end whose chord the
 * dip lies deepest inside: where the outline comes out of the band. Returns whether
 * there is one: its ends (*bi, *bj), end tangents bT and depth inside its chord *bin. */
static int corner_in_band(const double *P, long n, const unsigned char *dent, long ilo, long ihi, long jlo, long reach,
                          double sg, const mc_plane *ch, int nc, double ox, double oy, long *bi, long *bj, double *bT,
                          double *bin)
{
    enum { FK = 8 };
    const double FLAT = 0.6, TURN = 0.25, DOT = -0.34, DEPTH = 3.0, OUT = 0.5, STEEP = 1.6, IN = 4.5, IN_TINT = 6.0,
                 UP_DEPTH = 1.5;
    int found = 0;
    if (!ch || nc < 3)
        return 0;
    for (long i = ihi; i >= ilo && i >= FK && !found; i--) { /* the latest start that has one */
        double bx, by;
        if (flank_line(P, i - FK, i, &bx, &by) >= FLAT)
            continue;
        for (long j = jlo; j - i <= reach && j + FK < n && dent[j] != 2; j++) {
            double fx, fy;
            if (flank_line(P, j, j + FK, &fx, &fy) >= FLAT || sg * (bx * fy - by * fx) < TURN ||
                bx * fx + by * fy < DOT)
                continue;
            const double ix = P[2 * i], iy = P[2 * i + 1], jx = P[2 * j], jy = P[2 * j + 1],
                         L = hypot(jx - ix, jy - iy);
            if (L <= 0)
                continue;
            const double in = inside_chord(P, i, j, sg); /* (before the curve, which costs more) */
            if (in < IN || (found && in <= *bin))
                continue;
            double hx[CURVE_M + 1], hy[CURVE_M + 1], tx[CURVE_M + 1], ty[CURVE_M + 1];
            bridge_curve(ix, iy, jx, jy, L, bx, by, fx, fy, hx, hy, tx, ty);
            const dip_depth d = dip_against_curve(P, i, j, hx, hy, tx, ty, sg, OUT, NULL);
            if (d.cut || d.depth < DEPTH || d.outside > OUT || d.steep < STEEP || d.q < 0)
                continue;
            /* inwards from the curve to the deepest point and on */
            const double cx = hx[d.s], cy = hy[d.s];
            const double nx = (P[2 * d.q] - cx) / d.depth, ny = (P[2 * d.q + 1] - cy) / d.depth;
            if (!(in >= IN_TINT && band_inside(ch, nc, ox + cx, oy + cy, nx, ny, d.depth, 1)) &&
                !luma_band_inside(ch, nc, ox + cx, oy + cy, nx, ny, d.depth))
                continue;
            /* and where the contour has come up again, half way from the deepest point to j,
             * the curve is not out over the backdrop */
            const long mq = (d.q + j) / 2;
            const dip_depth e = dip_against_curve(P, mq - 1, mq + 1, hx, hy, tx, ty, sg, INFINITY, NULL);
            if (e.q >= 0 && e.depth >= UP_DEPTH) {
                const double ux = P[2 * mq] - hx[e.s], uy = P[2 * mq + 1] - hy[e.s];
                if (backdrop_half_way(ch, nc, ox + hx[e.s], oy + hy[e.s], ux / e.depth, uy / e.depth, e.depth))
                    continue;
            }
            found = 1;
            *bi = i;
            *bj = j;
            *bin = in;
            bT[0] = L * bx;
            bT[1] = L * by;
            bT[2] = L * fx;
            bT[3] = L * fy;
        }
    }
    return found;
}

/* Whether a bridge's curve is an S whose outward lobe lies over the backdrop. Where both
 * end tangents turn the same way off the chord, the curve crosses it: one lobe inside,
 * one outside. Where the outline lies inside the chord, the outward lobe goes out over
 * the backdrop (sedan 1106 with a contact shadow: 2.6 px past the chord, the outline 1 px
 * inside it, 3.68 px in all); where the outline bulges out along the lobe, the lobe is
 * right (sedans 607 and 809 with a contact shadow: held to the chord, they went from 2.28
 * and 2.12 to 2.97 and 2.81 px). The band between may be at the backdrop's brightness in
 * both, so the frame decides: the lobe's middle (half way from the chord to its apex, 0.5
 * px out or more) against the backdrop 4 to 6 px beyond the apex, each averaged over 7 px
 * along the chord, under 1.5/255 apart in every channel (607's band is 3-4/255 brighter
 * there, 1106's backdrop is within 1/255). Such a bridge is then its chord, not only
 * where the lobe was: an S whose outward lobe the outline does not follow is no S, and
 * its inward lobe sagged under a straight fastback (coupe 1310: 3.59 px under it, held
 * to the chord only outwards; 2.43 as a chord). The frame ch (nc planes; NULL: never),
 * xy's origin in it ox, oy; sg the outline's orientation. */
static int lobe_over_backdrop(const mc_plane *ch, int nc, double ox, double oy, double ix, double iy, double jx,
                              double jy, const double *bT, double sg)
{
    const double L = hypot(jx - ix, jy - iy);
    if (!ch || L <= 0)
        return 0;
    const double cx = (jx - ix) / L, cy = (jy - iy) / L;
    if (!((cx * bT[1] - cy * bT[0]) * (cx * bT[3] - cy * bT[2]) > 0))
        return 0; /* no S */
    double best = 0, hx = 0, hy = 0;
    for (int s = 1; s < 64; s++) {
        double x, y;
        hermite_at(ix, iy, jx, jy, bT, s / 64.0, &x, &y);
        double o = -sg * (cx * (y - iy) - cy * (x - ix)); /* out past the chord */
        if (o > best) {
            best = o;
            hx = x;
            hy = y;
        }
    }
    if (best < 0.5)
        return 0;
    const double nx = sg * cy, ny = -sg * cx; /* outward */
    float cin[4], cout[4] = {0, 0, 0, 0}, cc[4];
    colour_across(ch, nc, ox + hx, oy + hy, nx, ny, cx, cy, -0.5 * best, cin);
    for (int q = 4; q <= 6; q++) {
        colour_across(ch, nc, ox + hx, oy + hy, nx, ny, cx, cy, q, cc);
        for (int k = 0; k < nc; k++)
            cout[k] += cc[k] / 3;
    }
    for (int k = 0; k < nc; k++)
        if (fabsf(cin[k] - cout[k]) >= 1.5f / 255)
            return 0;
    return 1;
}

/* Bridges notches: where the outline meets a highlight band at the backdrop's own
 * brightness there is no edge for a few pixels, and the contour dips in to the band's
 * edge and comes back out. Such a dip is short (at most 24 px of points; 40 on the
 * object's top, where the chord faces up within some 70 degrees over the upper half),
 * goes 1.5 px or more inside the curve that carries on from its flanks (a cubic
 * Hermite from the straight run before it to the one after, tangent to both: straight
 * to 0.6 px, 0.9 on the top), and lies nowhere more
 * than 0.5 px outside that curve; the flanks turn towards the object or not at all (a
 * concave corner, such as a windscreen's foot, is the outline's own). Nor is a rounded
 * convex corner a notch: a curve that bulges out past the chord between the dip's ends
 * by more than 1.5 px and 1.75 times as far as the dip lies inside it (coupe 314's
 * tail: the polish was on the outline, the curve 4 px out over the backdrop) bridges
 * only a dip entered by a drop (its depth changes by 2.5 px or more over two points:
 * coupe 408's notch at its tail). The dip's
 * points give way to the curve's, about spacing apart. Points marked in keep (may be
 * NULL) are never bridged. With strict_long, a dip longer than 24 px on the first try
 * may bulge only 1.0 times as far as it lies inside (the outermost-ridge reading's, see
 * mc_contour_find).
 * With decks (a studio frame's contour, not a cut-out's alpha), on the top the first
 * try may also reach 64 px (its marks still grouped over 40): a band across a sedan's
 * deck at the backdrop's brightness meets the outline where the deck rounds into the
 * tail, and the contour runs along the band's edge until it gets there. Such a far
 * bridge wants the dip entered by a drop (2.5 px over two points), 4 px or more inside
 * its chord, and a curve that bulges past the chord less than 0.85 times as far (a
 * deck's rough but gradual outline, a windscreen's gentle concavity and a curve from a
 * flat floor into a tail corner went 3-4 px out); it wins over a shorter one, whose end
 * lies on the band's edge still (sedan 530's deck: 6.9 px), and the long-reach tries
 * below still run after it.
 * A dip on the top that finds no bridge so gets three more tries, for a band lying along
 * a sloping deck: there the contour drops to the band's edge, runs along it and meets
 * the outline again 30-60 px on, and the flanks are rough where the edge is faint.
 * The top is then also where the run before the dip faces up (the drop itself does
 * not). First, with the same reach, a flank may instead be straight as a line fitted
 * to its 9 points is, to 1.2 px, the two lines within 11 degrees of each other (the
 * curve then takes their directions). Then the dip (its marks grouped over 64 px) may
 * reach 80 px (96 with decks) if the flanks keep within 11 degrees of each other: a
 * long dip is bridged along one deck, never round a corner. Failing that, the same reach may start up to 16
 * points before the dip (the drop to the band's edge can be long and rounded). Either
 * long reach bridges the dip its marks make: its deepest point or its drop (the largest
 * change of depth) lies among them, to F points past the last (from two marks at a rear
 * window's concave foot the late start reached a band's notch 85 points on, its chord
 * 3 px out over the concave outline between: sedan 1493, 3.19 -> 2.19 px). A dip
 * longer than 64 px must lie 6 px or more inside its chord, and its points may then lie
 * outside the curve by a tenth of its depth (a 10 px dip's rough end): a band along a
 * long deck at the backdrop's brightness leaves a deep dip (sedan 1029's deck, 73 px:
 * 9.4 -> 1.5 px; 607's with a contact shadow, 7.3 -> 3.6), while a reach past 64 px to
 * a shallower one went round a coupe's tail (308 and 633: 1.8 -> 2.7 and 3.4 px), and
 * the looser end on shorter reaches moved the photographs' bridges. These tries want
 * the dip 3 px deep and entered by a drop (its depth changes by 1.6 px or more over two
 * points: it falls to the band's edge), and its points 3 px or more inside the chord
 * between its ends, not only inside the curve (a coupe's concave rear window, 631 with
 * a contact shadow: a late start's curve from the flat roof went 3 px out over the
 * backdrop); a shallow dip, a wall's seam that meets a rounded nose, and a rough but
 * gradual run stay. With decks, of a far first try's bridges, the top's first-try
 * bridges over a dip 4.5 px or more inside its chord, and those of the long reach (also
 * from further back) entered by a 2.5 px drop, the one whose chord the dip lies deepest
 * inside wins, not the shortest: its end is the outline's own, where the chord from the
 * deck touches it (sedan 607's deck: the shortest ended 5.5 px inside, on the band's
 * edge; sedan 437's tail corner with a contact shadow, 4.1 px; without the drop, a
 * windscreen's concave foot took the most outward chord, 2.2 -> 3.4 px; from further
 * back, decks whose drop to the band begins before the dip's marks, sedans 809 4.5 ->
 * 2.3 px and 811 3.5 -> 2.3, while a start on a bump before a gentle concavity can go
 * out over the backdrop: sedan 939 1.7 -> 3.4 px over a soft falloff; over a sharp
 * step retreat_to_step takes it back, SUV 638 3.2 -> 2.0 and coupe 721 3.0 -> 1.4 px);
 * of those within 0.15 px of the deepest from its start, the shortest, if 4 points or
 * more shorter (past the touch the depth creeps up by noise along a straight deck into
 * the tail's corner). A bridge so chosen beats any other. A cut-out's alpha has no
 * band at the backdrop's brightness, and there the most outward chord went over a
 * roof's fin from the roof on both sides (the Defender's photograph).
 * With the frame, a dip on the top also gets corner_in_band's try, for a band over the
 * top's corner, reaching 48 px: the band can run 40 px and more from the drop to the
 * corner (coupe 1358 and sedan 1387: 43-44 px to the end past it), while a reach of 56
 * px and more went from a notch on the deck round a visible corner, 3-6 px out over
 * the backdrop (coupes 1066 and 1077); its bridge wins where the dip lies deeper inside
 * its chord than inside the chosen bridge's (coupe 707: 5.8 px inside the chord of the
 * fitted flanks' bridge, which ends on the band's edge short of the corner, 7.4 inside
 * the corner's).
 * A bridge whose curve is an S with its outward lobe over the backdrop of the frame ch
 * (nch planes, xy's origin in it ox, oy; NULL: no frame) is its chord (lobe_over_backdrop).
 * A dip that none of the tries bridges is tried again passing over its blips: a point 1
 * px or more outside the line through the points 2 before and 2 after it, those two on
 * the line through the points 4 before and 4 after to 0.5 px (a kink of the snake's on
 * a straight flank, not the outline's own). Coupe 1183 with a contact shadow: two
 * points 1.5-2 px out on a straight deck, just past the dip's first mark, cut every
 * chord over a dip 3.6 px under the deck (3.59 -> 1.60 px). Tried once only, after the
 * rest: passing over them in the first try, a shorter bridge took the place of a
 * longer one (sedan 1473 with a contact shadow 1.47 -> 2.26 px), and without the
 * flanks on one line a zigzag's corner counted, the curve then bowing out 2 px (sedan
 * 1115 1.46 -> 2.01). Over the blips the curve must lie within 0.5 px of its chord: on
 * a deck already out past the outline, one bowed out further (sedan 616 with a contact
 * shadow 1.43 -> 2.35 px).
 * *pxy (capacity *cap points) may be reallocated; returns the new count. */
static size_t bridge_notches(double **pxy, size_t n, size_t *cap, double spacing, const unsigned char *keep,
                             int strict_long, int decks, const mc_plane *ch, int nch, double ox, double oy)
{
    const int F = 6, S = (int)(24 / spacing + 0.5), ST = (int)(40 / spacing + 0.5),
              SL = (int)((decks ? 96 : 80) / spacing + 0.5), SG = (int)(64 / spacing + 0.5),
              SC = (int)(48 / spacing + 0.5);
    const int E = 5, EL = 16, M = CURVE_M, FK = 8;
    const double FIT_FLAT = 1.2, FIT_DOT = 0.98, BLIP_OUT = 1.0, BLIP_LINE = 0.5, BLIP_BULGE = 0.5;
    double *xy = *pxy;
    if (n < (size_t)(4 * (S + 2 * E + F)))
        return n;
    const double sg = orientation(xy, n), ymid = y_middle(xy, n);
    unsigned char *dent = malloc(n);
    double *rot = malloc(2 * n * sizeof *rot), *out = malloc(2 * (n + 64) * sizeof *out);
    /* the deepest chords' candidates at one dip: (3 E + EL) starts, SL + 1 ends each */
    const size_t ccap = (size_t)(3 * E + EL + 3) * (size_t)(SL + 2);
    deep_chord *cand = malloc(ccap * sizeof *cand);
    if (!dent || !rot || !out || !cand) {
        free(dent); free(rot); free(out); free(cand);
        return n;
    }
#define PX(k) xy[2 * (((k) % (long)n + (long)n) % (long)n)]
#define PY(k) xy[2 * (((k) % (long)n + (long)n) % (long)n) + 1]
    for (long k = 0; k < (long)n; k++) {
        double ax = PX(k - F), ay = PY(k - F), bx = PX(k + F) - ax, by = PY(k + F) - ay, l = hypot(bx, by);
        dent[k] = l > 0 && sg * (bx * (PY(k) - ay) - by * (PX(k) - ax)) / l > 0.7 ? 1 : 0;
        if (keep && keep[k])
            dent[k] = 2;
    }
    /* a start with no dent near it: the walk below need not wrap */
    long r = -1, R = S + 2 * E + F;
    for (long k = 0, run = 0; k < 2 * (long)n && r < 0; k++) {
        run = dent[k % (long)n] == 1 ? 0 : run + 1;
        if (run > 2 * R)
            r = (k - R) % (long)n;
    }
    if (r < 0) {
        free(dent); free(rot); free(out); free(cand);
        return n;
    }
    for (long k = 0; k < (long)n; k++) {
        rot[2 * k] = PX(k + r);
        rot[2 * k + 1] = PY(k + r);
    }
    for (long k = 0; k < (long)n; k++)
        out[k] = dent[(k + r) % (long)n]; /* out as scratch for the rotated marks */
    for (long k = 0; k < (long)n; k++)
        dent[k] = (unsigned char)out[k];
#undef PX
#undef PY
    const double *P = rot;
    unsigned char *blip = calloc(n, 1); /* the blips (see above) */
    if (!blip) {
        free(dent);
        free(rot);
        free(out);
        free(cand);
        return n;
    }
    for (long q = 4; q + 4 < (long)n; q++) {
        const double ax = P[2 * (q - 2)], ay = P[2 * (q - 2) + 1], lx = P[2 * (q + 2)] - ax,
                     ly = P[2 * (q + 2) + 1] - ay, ll = hypot(lx, ly);
        const double cx = P[2 * (q - 4)], cy = P[2 * (q - 4) + 1], mx = P[2 * (q + 4)] - cx,
                     my = P[2 * (q + 4) + 1] - cy, ml = hypot(mx, my);
        blip[q] = ll > 0 && ml > 0 && -sg * (lx * (P[2 * q + 1] - ay) - ly * (P[2 * q] - ax)) / ll >= BLIP_OUT &&
                  fabs(mx * (ay - cy) - my * (ax - cx)) / ml < BLIP_LINE &&
                  fabs(mx * (P[2 * (q + 2) + 1] - cy) - my * (P[2 * (q + 2)] - cx)) / ml < BLIP_LINE;
    }
    size_t m = 0, ocap = n + 64, mlast = 0, bridged = 0; /* out[mlast] is rot's point qlast; those after it follow one to one */
    long k = 0, qlast = 0;
    while (k < (long)n && m + 2 < ocap) {
        if (dent[k] != 1 || k < R || k > (long)n - R) {
            out[2 * m] = P[2 * k];
            out[2 * m + 1] = P[2 * k + 1];
            m++;
            k++;
            continue;
        }
        /* a dip on the object's top (its chord faces up, over the upper half) may be
         * longer and its flanks rougher: there the band runs along a deck or a roof and
         * meets the outline over a long stretch, and no arch or tyre is near */
        double cx = P[2 * (k + F)] - P[2 * (k - F)], cy = P[2 * (k + F) + 1] - P[2 * (k - F) + 1];
        double ex = P[2 * (k - E)] - P[2 * (k - E - F)], ey = P[2 * (k - E) + 1] - P[2 * (k - E - F) + 1];
        const int top0 = sg * cx >= 0.3 * hypot(cx, cy) && P[2 * k + 1] < ymid;
        const int top2 = top0 || (sg * ex >= 0.3 * hypot(ex, ey) && P[2 * k + 1] < ymid);
        long g0 = k, g1 = k, g1s = k;
        double best = 0;
        long bi = -1, bj = -1;
        int bin = 0, bfar = 0; /* bi, bj: chosen by their depth inside the chord; a far first try's */
        double bT[4] = {0, 0, 0, 0};
        size_t nc = 0;
        /* stage 0: as the dip is; 1: fitted flanks (the top); 2: the long reach (the top);
         * 3: the long reach from further back (the top) */
        for (int pass = 0; pass < 2 && bi < 0; pass++) { /* 1: over the blips, if any near */
            const unsigned char *skip = pass ? blip : NULL;
            if (pass) {
                int any = 0;
                for (long q = g0 - EL > qlast ? g0 - EL : qlast; q < g1s + SL && q < (long)n && !any; q++)
                    any = blip[q];
                if (!any)
                    break;
            }
            for (int stage = 0; stage < (top2 ? 4 : 1) && (bi < 0 || bfar); stage++) {
                if (bfar && stage != 2) /* after a far first try only the long reach's deepest chord can win */
                    continue;
                const int top = stage ? 1 : top0;
                const int Sg = stage >= 2 ? SL : top ? (stage || !decks ? ST : SG) : S;
                const double flat = top ? 0.9 : 0.6;
                const int Sd = stage >= 2 ? SG : top ? ST : S; /* the marks that make one dip: the long reach's 64 px */
                g1 = k;
                for (long q = k + 1; q < (long)n - R && q - g1 <= Sd / 2 && q - g0 <= Sd; q++)
                    if (dent[q] == 1)
                        g1 = q;
                if (!stage)
                    g1s = g1;
                for (long i = g0 - 1; i >= g0 - (stage == 3 ? EL : E) && i >= qlast; i--)
                    for (long j = g1 + 1; j - i <= Sg && j < (long)n - F; j++) {
                        double ix = P[2 * i], iy = P[2 * i + 1], jx = P[2 * j], jy = P[2 * j + 1];
                        double bx = ix - P[2 * (i - F)], by = iy - P[2 * (i - F) + 1], bl = hypot(bx, by);
                        double fx = P[2 * (j + F)] - jx, fy = P[2 * (j + F) + 1] - jy, fl = hypot(fx, fy);
                        double L = hypot(jx - ix, jy - iy);
                        if (bl <= 0 || fl <= 0 || L <= 0)
                            continue;
                        bx /= bl;
                        by /= bl;
                        fx /= fl;
                        fy /= fl;
                        int straight = 1;
                        for (long q = 1; q < F && straight; q++) {
                            double db = fabs(bx * (P[2 * (i - q) + 1] - iy) - by * (P[2 * (i - q)] - ix));
                            double df = fabs(fx * (P[2 * (j + q) + 1] - jy) - fy * (P[2 * (j + q)] - jx));
                            straight = db < flat && df < flat;
                        }
                        if (!straight && stage && j + FK < (long)n) {
                            double ux, uy, vx, vy;
                            double rb = flank_line(P, i - FK, i, &ux, &uy), rf = flank_line(P, j, j + FK, &vx, &vy);
                            if (rb < FIT_FLAT && rf < FIT_FLAT && ux * vx + uy * vy >= FIT_DOT) {
                                straight = 1;
                                bx = ux;
                                by = uy;
                                fx = vx;
                                fy = vy;
                            }
                        }
                        if (stage >= 2 && bx * fx + by * fy < FIT_DOT)
                            continue;
                        for (long q = i; q <= j && straight; q++)
                            straight = dent[q] != 2;
                        if (!straight || sg * (bx * fy - by * fx) < -0.1 || bx * fx + by * fy < -0.34)
                            continue;
                        /* how deep the dip lies inside its chord: past 64 px only a deep dip, a
                         * deck's dip sags inside its chord (the tries), a far first try's lies
                         * 4 px in (these before the curve, which costs more) */
                        const int far = decks && !stage && top && j - i > ST; /* the first try's reach past 40 px */
                        const double in = inside_chord(P, i, j, sg);
                        if ((j - i > SG && in < 6.0) || (stage && in < 3.0) || (far && in < 4.0))
                            continue;
                        double hx[CURVE_M + 1], hy[CURVE_M + 1], tx[CURVE_M + 1], ty[CURVE_M + 1];
                        bridge_curve(ix, iy, jx, jy, L, bx, by, fx, fy, hx, hy, tx, ty);
                        /* (out_max below is 0.5 up to SG points: a dip farther out goes) */
                        dip_depth dd =
                            dip_against_curve(P, i, j, hx, hy, tx, ty, sg, j - i > SG ? INFINITY : 0.5, skip);
                        if (dd.cut)
                            continue;
                        const double depth = dd.depth, outside = dd.outside, steep = dd.steep;
                        if (stage && steep < 1.6) /* no drop: a rough run, not a band's dip */
                            continue;
                        /* the long reach bridges this dip: its deepest point or its drop lies
                         * among the dip's marks (to F points past the last), not at another
                         * dip further on */
                        if (stage >= 2 && dd.q > g1 + F && dd.sq > g1 + F)
                            continue;
                        const double ux = (jx - ix) / L, uy = (jy - iy) / L;
                        double bulge = 0; /* how far the curve goes out past the chord */
                        for (int s = 0; s <= M; s++)
                            bulge = fmax(bulge, -sg * (ux * (hy[s] - iy) - uy * (hx[s] - ix)));
                        /* a corner rounder than the flanks' curve is no notch */
                        if (depth >= 1.5 && steep < 2.5 &&
                            bulge > fmax(1.5, (strict_long && !stage && j - i > S ? 1.0 : 1.75) * in))
                            continue;
                        if (far && (steep < 2.5 || bulge > fmax(1.5, 0.85 * in)))
                            continue;
                        if (skip && bulge > BLIP_BULGE) /* over a blip, near straight */
                            continue;
                        const double out_max = j - i > SG ? fmax(0.5, 0.1 * depth) : 0.5; /* its rough end */
                        /* the shortest bridge, or where the dip runs along a deck (a far first try,
                         * one on the top 4.5 px inside its chord, the long reach entered by a drop,
                         * from the dip or from further back)
                         * the one whose chord it lies deepest inside: its end is where the outline
                         * comes out of the band, not on the band's edge */
                        const int by_in =
                            decks && (far || (!stage && top && in >= 4.5) || (stage >= 2 && steep >= 2.5));
                        if (!(outside <= out_max && depth >= (stage ? 3.0 : 1.5)))
                            continue;
                        if (by_in) {
                            if (nc < ccap)
                                cand[nc++] = (deep_chord){i, j, in, far, {L * bx, L * by, L * fx, L * fy}};
                        } else if (!bin && (bi < 0 || j - i < bj - bi || (j - i == bj - bi && depth > best))) {
                            best = depth;
                            bi = i;
                            bj = j;
                            bT[0] = L * bx;
                            bT[1] = L * by;
                            bT[2] = L * fx;
                            bT[3] = L * fy;
                        }
                    }
                if (nc) {
                    /* the deepest chord (the first found on a tie); then, from its start, the
                     * shortest within 0.15 px of its depth if 4 points or more shorter: past
                     * where the chord touches the outline the depth creeps up by noise, and
                     * a straight deck's end slid into the tail's corner, its curve 3-4 px out
                     * (sedan 517 with a contact shadow 3.27 -> 2.46 px, coupe 721 with one
                     * 3.52 -> 1.38) */
                    const double tol = 0.15;
                    const long gap = 4;
                    size_t w = 0;
                    for (size_t c = 1; c < nc; c++)
                        if (cand[c].in > cand[w].in)
                            w = c;
                    bfar = cand[w].far; /* a far first try's: the long reach may go deeper */
                    size_t v = w;
                    for (size_t c = 0; c < nc; c++)
                        if (cand[c].i == cand[w].i && cand[c].in >= cand[w].in - tol && cand[c].j <= cand[w].j - gap &&
                            cand[c].j < cand[v].j)
                            v = c;
                    bin = 1; /* no shortest bridge wins from here on */
                    bi = cand[v].i;
                    bj = cand[v].j;
                    memcpy(bT, cand[v].T, sizeof bT);
                }
            }
            if (!pass && top2 && ch) { /* a dip round the top's corner under a band (see corner_in_band) */
                long ci = -1, cj = -1;
                double cT[4] = {0, 0, 0, 0}, cin = 0;
                const double in0 = bi >= 0 ? inside_chord(P, bi, bj, sg) : -1e30;
                if (corner_in_band(P, (long)n - R, dent, g0 - EL > qlast ? g0 - EL : qlast, g0 - 1, g1s + 1, SC, sg, ch,
                                   nch, ox, oy, &ci, &cj, cT, &cin) &&
                    cin > in0) {
                    bi = ci;
                    bj = cj;
                    memcpy(bT, cT, sizeof bT);
                }
            }
        }
        if (bi < 0) { /* no notch here: on past the group, as the first stage saw it */
            g1 = g1s;
            for (; k <= g1 && m + 2 < ocap; k++, m++) {
                out[2 * m] = P[2 * k];
                out[2 * m + 1] = P[2 * k + 1];
            }
            continue;
        }
        m = mlast + (size_t)(bi - qlast) + 1; /* back to bi, which stays */
        double ix = P[2 * bi], iy = P[2 * bi + 1], jx = P[2 * bj], jy = P[2 * bj + 1], len = 0, px = ix, py = iy;
        if (lobe_over_backdrop(ch, nch, ox, oy, ix, iy, jx, jy, bT, sg)) { /* the chord, tangent to itself */
            bT[0] = bT[2] = jx - ix;
            bT[1] = bT[3] = jy - iy;
        }
        for (int s = 1; s <= 4 * M; s++) {
            double x, y;
            hermite_at(ix, iy, jx, jy, bT, (double)s / (4 * M), &x, &y);
            len += hypot(x - px, y - py);
            px = x;
            py = y;
        }
        int ns = (int)(len / spacing + 0.5);
        for (int s = 1; s < ns && m + 2 < ocap; s++) { /* near enough uniform in length */
            hermite_at(ix, iy, jx, jy, bT, (double)s / ns, &out[2 * m], &out[2 * m + 1]);
            m++;
        }
        k = qlast = bj;
        mlast = m;
        bridged++;
    }
    free(dent);
    free(blip);
    free(rot);
    free(cand);
    if (!bridged || m + 2 >= ocap) { /* none, or out of room: the contour as it was */
        free(out);
        return n;
    }
    if (m + 8 > *cap) {
        free(*pxy);
        *pxy = out;
        *cap = ocap;
    } else {
        memcpy(*pxy, out, 2 * m * sizeof *out);
        free(out);
    }
    return m;
}

/* Drops excursions: a few points (11 at most) that the polish carried off the outline,
 * reached by a jump of more than 3 px from the point before them and left by another
 * back to within 3 px of it, or within as many px as points are dropped (the outline
 * runs on about a pixel a point meanwhile), go (a contour about a pixel apart has no
 * such jumps). Up to 19 points go where all of them lie inside the chord from the
 * point before to the point after: the polish followed a band's edge into the object
 * (a longer run out of it may be the object's own, a roof rail). The point before the
 * jump goes too where it lies 2 px or more inside the chord from the point before it to
 * the point after the excursion: the polish's first step off the outline (coupe 1247's
 * tail corner under a band, 3.2 px inside; 3.18 -> 1.79 px). Returns the new count. */
static size_t drop_excursions(double *xy, size_t n)
{
    const double SPIKE = 2.0;
    if (n < 32)
        return n;
    const double sg = orientation(xy, n);
    size_t m = 0;
    for (size_t i = 0; i < n; i++) {
        xy[2 * m] = xy[2 * i];
        xy[2 * m + 1] = xy[2 * i + 1];
        m++;
        if (i + 2 >= n || hypot(xy[2 * (i + 1)] - xy[2 * i], xy[2 * (i + 1) + 1] - xy[2 * i + 1]) <= 3)
            continue;
        for (size_t j = i + 2; j <= i + 20 && j < n; j++)
            if (hypot(xy[2 * j] - xy[2 * (j - 1)], xy[2 * j + 1] - xy[2 * (j - 1) + 1]) > 3 &&
                hypot(xy[2 * j] - xy[2 * i], xy[2 * j + 1] - xy[2 * i + 1]) <= fmax(3, (double)(j - i))) {
                int inside = 1; /* past 11 points, only a run into the object goes */
                double bx = xy[2 * j] - xy[2 * i], by = xy[2 * j + 1] - xy[2 * i + 1];
                for (size_t q = i + 1; q < j && j - i > 12 && inside; q++)
                    inside = sg * (bx * (xy[2 * q + 1] - xy[2 * i + 1]) - by * (xy[2 * q] - xy[2 * i])) > 0;
                if (!inside)
                    break;
                if (m >= 2) { /* the point before the jump, 2 px or more into the object off the chord on */
                    const double ax = xy[2 * (m - 2)], ay = xy[2 * (m - 2) + 1], cx = xy[2 * j] - ax,
                                 cy = xy[2 * j + 1] - ay, cl = hypot(cx, cy);
                    if (cl > 0 && sg * (cx * (xy[2 * (m - 1) + 1] - ay) - cy * (xy[2 * (m - 1)] - ax)) / cl >= SPIKE)
                        m--;
                }
                i = j - 1; /* on from j */
                break;
            }
    }
    return m;
}

/* Drops notches under a filled pocket: a run of points that left the outline smoothly
 * into the object and came back by a jump of more than 3 px (the polish followed a
 * highlight band's edge down from the faint outline above it and lost it at the band's
 * end). On such a jump, the start is looked for up to 20 points back: the one nearest
 * the jump from which the points between lie 3 px or more into the object off the
 * chord (at their deepest, and under 1.5 px out of it), the deepest at least half the
 * chord's length off it, the chord no longer than the points it spans (the outline runs
 * on about a pixel a point). The points between go when their deepest lies in a column
 * that fill_pockets filled from the top, between its new edge and the band's (lines pl,
 * working px; the points are in the full-resolution box at (ox, oy), sx and sy full
 * pixels a working one). Elsewhere a notch may be the object's own (a roof rail's gap, a
 * tyre's tread). Returns the new count. */
static size_t drop_notches(double *xy, size_t n, const pocket_line *pl, size_t npl, double ox, double oy, double sx,
                           double sy)
{
    if (n < 48 || !npl)
        return n;
    double area2 = 0; /* the winding: which side of a chord is into the object */
    for (size_t i = 0; i < n; i++) {
        size_t k = (i + 1) % n;
        area2 += xy[2 * i] * xy[2 * k + 1] - xy[2 * k] * xy[2 * i + 1];
    }
    size_t m = 0;
    for (size_t j = 0; j < n; j++) {
        /* xy[0..m) is the output so far, j the next input point */
        double jx = xy[2 * j], jy = xy[2 * j + 1];
        if (m >= 4 && hypot(jx - xy[2 * (m - 1)], jy - xy[2 * (m - 1) + 1]) > 3) {
            long cut = -1;
            for (long i = (long)m - 3; i >= 0 && i >= (long)m - 20 && cut < 0; i--) {
                double cx = jx - xy[2 * i], cy = jy - xy[2 * i + 1], cl = hypot(cx, cy);
                if (!(cl > 0) || cl > (double)((long)m - i))
                    continue;
                double depth = 0, out = 0;
                size_t qd = (size_t)i + 1;
                for (size_t q = (size_t)i + 1; q < m; q++) {
                    double c = (cx * (xy[2 * q + 1] - xy[2 * i + 1]) - cy * (xy[2 * q] - xy[2 * i])) / cl;
                    c = area2 > 0 ? c : -c; /* positive: into the object */
                    if (c > depth) {
                        depth = c;
                        qd = q;
                    }
                    out = fmax(out, -c);
                }
                if (!(depth >= 3 && depth >= 0.5 * cl && out < 1.5))
                    continue;
                double xw = (xy[2 * qd] + ox + 0.5) / sx - 0.5, yw = (xy[2 * qd + 1] + oy + 0.5) / sy - 0.5;
                for (size_t k = 0; k < npl && cut < 0; k++)
                    if (pl[k].dir == 0 && fabs(pl[k].i - xw) <= 1.5 && yw >= pl[k].y0 - 2 && yw <= pl[k].y1 + 2)
                        cut = i;
            }
            if (cut >= 0)
                m = (size_t)cut + 1;
        }
        xy[2 * m] = jx;
        xy[2 * m + 1] = jy;
        m++;
    }
    return m;
}

void mc_contour_workspace_free(mc_contour_workspace *ws)
{
    if (!ws)
        return;
    free(ws->mem);
    ws->mem = NULL;
    ws->cap = 0;
}

/* Fills the gaps: where the rules above dropped points (an excursion, the point before
 * its jump) the contour can jump 3-25 px from one point to the next. Each segment longer
 * than 2 spacing gets points along it, evenly, about spacing apart, so that the contour
 * is one point about every spacing of its length as mc_contour_find promises; no point
 * moves. *pxy (capacity *cap points) may be reallocated; returns the new count (n where
 * there is no room to be had). */
static size_t fill_gaps(double **pxy, size_t n, size_t *cap, double spacing)
{
    const double *xy = *pxy;
    size_t extra = 0;
    for (size_t i = 0; i < n; i++) {
        const size_t j = (i + 1) % n;
        const double len = hypot(xy[2 * j] - xy[2 * i], xy[2 * j + 1] - xy[2 * i + 1]);
        if (len > 2 * spacing)
            extra += (size_t)(len / spacing) - 1;
    }
    double *g = extra ? malloc(2 * (n + extra) * sizeof *g) : NULL;
    if (!g)
        return n;
    size_t m = 0;
    for (size_t i = 0; i < n; i++) {
        const size_t j = (i + 1) % n;
        const double x0 = xy[2 * i], y0 = xy[2 * i + 1], gx = xy[2 * j] - x0, gy = xy[2 * j + 1] - y0,
                     len = hypot(gx, gy);
        const size_t segs = len > 2 * spacing ? (size_t)(len / spacing) : 1;
        for (size_t q = 0; q < segs; q++) {
            g[2 * m] = x0 + gx * (double)q / (double)segs;
            g[2 * m + 1] = y0 + gy * (double)q / (double)segs;
            m++;
        }
    }
    free(*pxy);
    *pxy = g;
    *cap = n + extra;
    return m;
}

/* carves 64-byte aligned blocks out of a workspace */
static void *carve(unsigned char **p, size_t bytes)
{
    void *r = *p;
    *p += (bytes + 63) & ~(size_t)63;
    return r;
}

mc_status mc_contour_find(const mc_plane *ch, int nc, const mc_plane *alpha, const mc_plane *bg,
                          const mc_contour_params *prm, mc_contour_result *out)
{
    return mc_contour_find_ws(ch, nc, alpha, bg, prm, NULL, out);
}

mc_status mc_contour_find_ws(const mc_plane *ch, int nc, const mc_plane *alpha, const mc_plane *bg,
                             const mc_contour_params *prm, mc_contour_workspace *ws_in, mc_contour_result *out)
{
    if (!ch || nc < 1 || nc > 4 || !out)
        return MC_ERR_INVALID_ARG;
    memset(out, 0, sizeof *out);
    const int W = ch[0].w, H = ch[0].h;
    if (W < 8 || H < 8)
        return MC_ERR_INVALID_ARG;
    for (int c = 0; c < nc; c++)
        if (ch[c].w != W || ch[c].h != H || (bg && (bg[c].w != W || bg[c].h != H)))
            return MC_ERR_INVALID_ARG;
    mc_contour_params p;
    memset(&p, 0, sizeof p);
    if (prm)
        p = *prm;
    if (p.work_px <= 0) p.work_px = 640;
    if (p.sigma_px <= 0) p.sigma_px = 1.0;
    if (p.polish_sigma_px <= 0) p.polish_sigma_px = 1.0;
    if (p.mu <= 0) p.mu = 0.2;
    if (p.gvf_tol <= 0) p.gvf_tol = 5e-5;
    if (p.min_area_frac <= 0) p.min_area_frac = 0.005;
    if (p.spacing_px <= 0) p.spacing_px = 1.0;
    double t0 = now_ms();
    double scale = (double)p.work_px / (W > H ? W : H);
    if (scale > 1)
        scale = 1;
    int w = (int)floor(W * scale + 0.5), h = (int)floor(H * scale + 0.5);
    if (w < 8) w = 8;
    if (h < 8) h = 8;
    double sx = (double)W / w, sy = (double)H / h;
    size_t n = (size_t)w * h, N = (size_t)W * H;
    mc_status st = MC_OK;
    /* the large buffers come from one workspace block */
    mc_contour_workspace local = {NULL, 0}, *ws = ws_in ? ws_in : &local;
    size_t need = 64 * 13 + sizeof(float) * n * (size_t)(2 * nc + 5) + 3 * n + sizeof(int) * 2 * n +
                  sizeof(float) * mc_gvf_scratch_size(w, h) + sizeof(float) * 3 * N + sizeof(float) * N * (size_t)nc +
                  sizeof(float) * (size_t)nc * (2 * (size_t)h + (size_t)w) +
                  sizeof(pocket_line) * ((size_t)w + 2 * (size_t)h) + sizeof(float) * (size_t)W + (size_t)(w + h);
    double *poly = NULL, *res = NULL;
    int smoothed = 0;   /* the working channels carry their Gaussian already */
    int mask_close = 1; /* the mask follows the outline to a pixel or two (alpha, studio) */
    float g_pocket = 0; /* the colour gradient that counts as an edge in a top pocket */
    float g_chroma = 0; /* and its chroma gradient, for a grey body's sliver (0: none) */
    int pocket = 0;     /* mtmp marks the band's edge under a filled pocket */
    floor_band fband = {0}; /* where a contact shadow's strip was taken off the floor */
    size_t npl = 0, pcap = (size_t)w + 2 * (size_t)h; /* the lines that fill_pockets filled */
    if (ws->cap < need) {
        free(ws->mem);
        ws->mem = malloc(need);
        ws->cap = ws->mem ? need : 0;
        if (!ws->mem) {
            memset(out, 0, sizeof *out);
            return MC_ERR_NOMEM;
        }
    }
    unsigned char *wp = (unsigned char *)(((uintptr_t)ws->mem + 63) & ~(uintptr_t)63);
    float *buf = carve(&wp, sizeof(float) * n * (size_t)(2 * nc + 5));
    unsigned char *mask = carve(&wp, n);
    unsigned char *mcopy = carve(&wp, n), *mtmp = carve(&wp, n);
    int *iscratch = carve(&wp, sizeof(int) * 2 * n);
    float *gs = carve(&wp, sizeof(float) * mc_gvf_scratch_size(w, h));
    float *full = carve(&wp, sizeof(float) * 3 * N);
    float *accw = carve(&wp, sizeof(float) * N * (size_t)nc);
    float *rowtab = carve(&wp, sizeof(float) * (size_t)nc * (2 * (size_t)h + (size_t)w)); /* backdrop model */
    pocket_line *plines = carve(&wp, sizeof(pocket_line) * pcap);
    float *snapy = carve(&wp, sizeof(float) * (size_t)W);          /* clear_pocket_edges' chroma snap */
    unsigned char *pcc = carve(&wp, (size_t)(w > h ? w : h)); /* fill_pockets' chroma columns */
    mc_plane wc[4], wb[4], f = {w, h, (size_t)w, buf + 2 * nc * n}, D = {w, h, (size_t)w, buf + (2 * nc + 1) * n},
                            U = {w, h, (size_t)w, buf + (2 * nc + 2) * n}, V = {w, h, (size_t)w, buf + (2 * nc + 3) * n};
    float *scratch = buf + (2 * nc + 4) * n;
    for (int c = 0; c < nc; c++) {
        wc[c] = (mc_plane){w, h, (size_t)w, buf + (size_t)c * n};
        wb[c] = (mc_plane){w, h, (size_t)w, buf + (size_t)(nc + c) * n};
        mc_plane_resize(&ch[c], &wc[c]);
        if (bg)
            mc_plane_resize(&bg[c], &wb[c]);
    }
    /* object mask */
    if (alpha) {
        /* an alpha channel that is opaque all over (a photo saved as RGBA) is no cut-out */
        mc_plane_resize(alpha, &D);
        size_t opaque = 0;
        for (size_t i = 0; i < n; i++)
            opaque += mask[i] = D.data[i] > 0.5f;
        out->from_alpha = opaque < n - n / 200;
    }
    if (!out->from_alpha) {
        /* the backdrop without a plate. Studio backdrops change mostly from row to row
         * (wall, horizon, floor, a vertical gradient): each row's backdrop is the line
         * between the median colours of its left and right margins, plus an x profile
         * (vignetting) from the top and bottom bands' residuals, smoothed. */
        int mw = w / 25 > 2 ? w / 25 : 2, mh = h / 25 > 2 ? h / 25 : 2;
        float *row_l = rowtab, *row_r = rowtab + (size_t)h * nc, *colp = rowtab + 2 * (size_t)h * nc;
        if (!bg) {
            /* (each row's two medians in a scratch of its own: rows in parallel) */
#pragma omp parallel for schedule(static) collapse(2)
            for (int c = 0; c < nc; c++) {
                for (int y = 0; y < h; y++) {
                    const float *r = wc[c].data + (size_t)y * w;
                    float *sc = scratch + ((size_t)c * h + y) * (size_t)mw;
                    for (int k = 0; k < mw; k++)
                        sc[k] = r[k];
                    row_l[(size_t)c * h + y] = select_kth(sc, (size_t)mw, (size_t)mw / 2);
                    for (int k = 0; k < mw; k++)
                        sc[k] = r[w - 1 - k];
                    row_r[(size_t)c * h + y] = select_kth(sc, (size_t)mw, (size_t)mw / 2);
                }
            }
            /* a row whose margins disagree strongly has the object at one of them (a
             * bumper reaching the frame's edge): that one takes the other's colour; the
             * object's side is the one farther from the margins' overall median */
            float gmed[4];
            for (int c = 0; c < nc; c++) {
                size_t m = 0;
                for (int y = 0; y < h; y++) {
                    scratch[m++] = row_l[(size_t)c * h + y];
                    scratch[m++] = row_r[(size_t)c * h + y];
                }
                gmed[c] = select_kth(scratch, m, m / 2);
            }
            for (int y = 0; y < h; y++) {
                float diff = 0, dl = 0, dr = 0;
                for (int c = 0; c < nc; c++) {
                    float l = row_l[(size_t)c * h + y], r = row_r[(size_t)c * h + y];
                    diff = fmaxf(diff, fabsf(l - r));
                    dl += fabsf(l - gmed[c]);
                    dr += fabsf(r - gmed[c]);
                }
                if (diff > 0.15f)
                    for (int c = 0; c < nc; c++) {
                        if (dl > dr)
                            row_l[(size_t)c * h + y] = row_r[(size_t)c * h + y];
                        else
                            row_r[(size_t)c * h + y] = row_l[(size_t)c * h + y];
                    }
            }
            for (int c = 0; c < nc; c++) {
                /* residual x profile from the top and bottom bands (each column in a
                 * scratch of its own, in parallel), then a box filter */
#pragma omp parallel for schedule(static)
                for (int x = 0; x < w; x++) {
                    int m = 0;
                    double tx = (double)x / (w - 1);
                    float *sc = scratch + (size_t)x * 2 * (size_t)mh;
                    for (int band = 0; band < 2; band++)
                        for (int k = 0; k < mh; k++) {
                            int y = band ? h - 1 - k : k;
                            double base = (1 - tx) * row_l[(size_t)c * h + y] + tx * row_r[(size_t)c * h + y];
                            sc[m++] = (float)(wc[c].data[(size_t)y * w + x] - base);
                        }
                    colp[(size_t)c * w + x] = select_kth(sc, (size_t)m, (size_t)m / 2);
                }
                int rad = w / 40 > 1 ? w / 40 : 1;
                for (int x = 0; x < w; x++) {
                    double acc = 0;
                    int m = 0;
                    for (int d = -rad; d <= rad; d++)
                        if (x + d >= 0 && x + d < w) {
                            acc += colp[(size_t)c * w + x + d];
                            m++;
                        }
                    scratch[x] = (float)(acc / m);
                }
                memcpy(colp + (size_t)c * w, scratch, sizeof(float) * (size_t)w);
            }
        }
        float dmax = 0;
        /* without a plate, the model is written into the plate's planes (for the shadow) */
#pragma omp parallel for schedule(static) reduction(max : dmax)
        for (int y = 0; y < h; y++) {
            const size_t o = (size_t)y * w;
            for (int c = 0; c < nc && !bg; c++) { /* (row by row, channel by channel: plain loops that vectorise) */
                const double l = row_l[(size_t)c * h + y], r = row_r[(size_t)c * h + y];
                const float *cp = colp + (size_t)c * w;
                float *b = wb[c].data + o;
                for (int x = 0; x < w; x++) {
                    double tx = (double)x / (w - 1);
                    b[x] = (float)((1 - tx) * l + tx * r + cp[x]);
                }
            }
            for (int x = 0; x < w; x++) {
                float d2 = 0;
                for (int c = 0; c < nc; c++) {
                    float d = wc[c].data[o + x] - wb[c].data[o + x];
                    d2 += d * d;
                }
                D.data[o + x] = sqrtf(d2);
                dmax = D.data[o + x] > dmax ? D.data[o + x] : dmax;
            }
        }
        if (dmax < 0.03f) { /* nothing differs from the backdrop by 3 % */
            st = MC_ERR_NUMERIC;
            goto done;
        }
        int bw = mw;
        mc_plane_gaussian(&D, 1.0, scratch);
        /* the border's residual level: the median over the border pixels the fit kept,
         * doubled (about the 90th percentile of a half-normal) */
        size_t cnt = 0;
        for (int y = 0; y < h; y++) { /* (the median takes them in any order) */
            const float *r = D.data + (size_t)y * w;
            if (y < mh || y >= h - mh) {
                memcpy(scratch + cnt, r, sizeof(float) * (size_t)w);
                cnt += (size_t)w;
            } else { /* the margins: x < bw, and x >= w - bw */
                const int a = bw < w ? bw : w, b = w - bw > a ? w - bw : a;
                memcpy(scratch + cnt, r, sizeof(float) * (size_t)a);
                memcpy(scratch + cnt + a, r + b, sizeof(float) * (size_t)(w - b));
                cnt += (size_t)a + (size_t)(w - b);
            }
        }
        float noise = 0;
        if (cnt)
            noise = 2 * select_kth(scratch, cnt, cnt / 2);
#pragma omp parallel for schedule(static) /* (rows as the other passes split them) */
        for (int y = 0; y < h; y++)
            for (size_t i = (size_t)y * w; i < (size_t)(y + 1) * w; i++)
                scratch[i] = D.data[i] / dmax;
        mc_plane Dn = {w, h, (size_t)w, scratch};
        float t = mc_otsu_threshold(&Dn) * dmax;
        float thr = 0.5f * t; /* a light roof over a dark sill must not be split off */
        if (thr < 3 * noise + 0.02f)
            thr = 3 * noise + 0.02f;
#pragma omp parallel for schedule(static)
        for (int y = 0; y < h; y++)
            for (size_t i = (size_t)y * w; i < (size_t)(y + 1) * w; i++)
                mask[i] = D.data[i] > thr;
        for (int c = 0; c < nc; c++)
            mc_plane_gaussian(&wc[c], p.sigma_px, scratch);
        smoothed = 1;
        /* (the two levels side by side, each in its half of the scratch, when the
         * border's pixels fit in half a plane) */
        int levels = nc >= 3 ? 2 : 1;
        size_t half = 2 * ((size_t)mh * w + (size_t)bw * h) <= n / 2 ? n / 2 : 0;
#pragma omp parallel for schedule(static, 1) if (levels == 2 && half)
        for (int chroma = 0; chroma < levels; chroma++) {
            /* the backdrop's gradient level: the median over the border, smoothed; then
             * its chroma gradient's (each channel's less their mean), for a sliver's
             * chroma edge */
            float *sc = scratch + (size_t)chroma * half;
            size_t m = 0;
            for (int y = 1; y < h - 1; y++)
                for (int x = 1; x < w - 1; x++) {
                    if (!(x < bw || y < mh || x >= w - bw || y >= h - mh)) {
                        x = w - bw - 1; /* on to the row's right margin (the median takes them in any order) */
                        continue;
                    }
                    float gx[4], gy[4];
                    for (int c = 0; c < nc; c++) {
                        const float *d = wc[c].data;
                        gx[c] = 0.5f * (d[(size_t)y * w + x + 1] - d[(size_t)y * w + x - 1]);
                        gy[c] = 0.5f * (d[(size_t)(y + 1) * w + x] - d[(size_t)(y - 1) * w + x]);
                    }
                    sc[m++] = sqrtf(grad_trace(gx, gy, nc, chroma));
                }
            float gmed = m ? select_kth(sc, m, m / 2) : 0;
            if (chroma)
                g_chroma = 8 * gmed > 0.004f ? 8 * gmed : 0.004f;
            else
                g_pocket = 8 * gmed > 0.01f ? 8 * gmed : 0.01f;
        }
        /* a backdrop that the model fits to a few percent (a studio's, not a rock wall
         * or a street) gives a mask that follows the outline closely */
        mask_close = noise < 0.03f;
        out->backdrop_residual = noise;
        if (!p.keep_shadow && mask_close) {
            out->shadow_frac = (double)remove_shadow(mask, wc, nc, wb, 0.035, mtmp, mcopy, iscratch) / n;
        }
    }
    int opened = 0; /* D marks (1) where the opening cut, and 2 px around, for the edge map */
    if (p.min_width_px > 0) {
        /* an opening (erode, dilate) cuts off what is narrower than the width */
        int r = (int)floor(0.5 * p.min_width_px * scale + 0.5);
        if (r >= 1) {
            memcpy(mcopy, mask, n);
            morph_square(mask, w, h, r, 0, mtmp);
            morph_square(mask, w, h, r, 1, mtmp);
            for (size_t i = 0; i < n; i++)
                mcopy[i] = mcopy[i] && !mask[i];
            morph_square(mcopy, w, h, 2, 1, mtmp);
            for (size_t i = 0; i < n; i++)
                D.data[i] = mcopy[i];
            opened = 1;
        }
    }
    size_t area = 0;
    {
        /* a highlight as bright as the backdrop can cut the body in two: when a second
         * piece is a tenth of the largest or more, close the mask (dilate, erode) first */
        size_t second = 0;
        memcpy(mcopy, mask, n);
        if ((st = mc_mask_largest(mcopy, w, h, iscratch, &area, &out->touches_border, &second)) != MC_OK)
            goto done; /* (a speckled mask's runs and no memory) */
        int strip = 0, ybot = -1;
        if (!out->from_alpha && !p.keep_shadow && mask_close &&
            open_floor_gaps(mcopy, mask, w, h, iscratch, &strip, &ybot) && ybot >= 0) {
            /* the floor's strip out; where it ran on past the tyres (thin feet along the
             * ground) an opening over the strip's rows takes it, then what is left of the
             * object once more (the gap now open) */
            int r = strip / 2 + 1;
            trim_tyre_feet(mask, w, h, ybot - strip, ybot, strip, &fband);
            memcpy(mcopy, mask, n);
            morph_square(mcopy, w, h, r, 0, mtmp);
            morph_square(mcopy, w, h, r, 1, mtmp);
            for (int y = ybot - 2 * strip; y < h; y++)
                if (y >= 0)
                    memcpy(mask + (size_t)y * w, mcopy + (size_t)y * w, (size_t)w);
            memcpy(mcopy, mask, n);
            if ((st = mc_mask_largest(mcopy, w, h, iscratch, &area, &out->touches_border, &second)) != MC_OK)
                goto done;
        }
        if (second * 10 >= area && area > 0) {
            int r = (int)(0.015 * (w > h ? w : h) + 0.5);
            if (r < 2)
                r = 2;
            morph_square(mask, w, h, r, 1, mtmp);
            morph_square(mask, w, h, r, 0, mtmp);
            if ((st = mc_mask_largest(mask, w, h, iscratch, &area, &out->touches_border, NULL)) != MC_OK)
                goto done;
        } else
            memcpy(mask, mcopy, n);
    }
    if (!out->from_alpha && !p.keep_shadow && mask_close) {
        size_t L = (size_t)(w > h ? w : h);
        int *yt = iscratch, *ypk = iscratch + L, *ycr = iscratch + 2 * L;
        double *hb = (double *)(void *)(iscratch + 4 * L);
        memset(mtmp, 0, n);
        size_t add = 0;
        /* the sides only over the object's upper half: a shadow lies on the floor below */
        int r0, r1;
        mask_rows(mask, w, h, &r0, &r1);
        int u_end = r0 < 0 ? 0 : r0 + (r1 - r0) / 2;
        for (int dir = 0; dir < 3; dir++)
            add += fill_pockets(mask, wc, wb, nc, g_pocket, g_chroma, dir, u_end, yt, ypk, ycr, hb, pcc, mtmp, plines,
                                pcap, &npl);
        pocket = add > 0;
        area += add;
    }
    if (!out->from_alpha && mask_close) { /* (after the pockets: their lines are the band's) */
        out->slit_px = close_slits(mask, w, h, 6, 24, mcopy);
        area += out->slit_px;
    }
    out->area_frac = (double)area / n;
    if (out->area_frac < p.min_area_frac) {
        st = MC_ERR_NUMERIC;
        goto done;
    }
    /* the snake starts on the mask's outline */
    size_t np = 0;
    mc_mask_trace(mask, w, h, NULL, 0, &np);
    size_t cap = np + 4 * (size_t)(w + h) + 64;
    poly = malloc(2 * cap * sizeof *poly);
    if (!poly) {
        st = MC_ERR_NOMEM;
        goto done;
    }
    mc_mask_trace(mask, w, h, poly, cap, &np);
    /* edge map and GVF at working resolution; a cut-out's from its alpha (see the polish) */
    const int alpha_edge = out->from_alpha && !p.alpha_is_mask;
    int ne = nc;
    if (alpha_edge) {
        mc_plane_resize(alpha, &wc[0]);
        mc_plane_gaussian(&wc[0], p.sigma_px, scratch);
        ne = 1;
    } else if (!smoothed)
        for (int c = 0; c < nc; c++)
            mc_plane_gaussian(&wc[c], p.sigma_px, scratch);
    mc_edge_map(wc, ne, &f);
    if (pocket) /* the band's lower edge under a filled pocket is not the outline */
        for (size_t i = 0; i < n; i++)
            if (mtmp[i])
                f.data[i] = 0;
    if (opened) /* the protrusion's edges are not the outline's */
        for (size_t i = 0; i < n; i++)
            if (D.data[i] > 0.5f)
                f.data[i] = 0;
    if (opened) /* (and mcopy keeps where it was, for reach_outer_step) */
        for (size_t i = 0; i < n; i++)
            mcopy[i] = D.data[i] > 0.5f;
    if (fband.on) /* nor the floor strip's */
        for (int y = fband.y0 - 2; y <= fband.y1 + 2; y++)
            for (int x = fband.x0; x <= fband.x1 && y >= 0 && y < h; x++)
                if (in_floor_band(&fband, x, y))
                    f.data[(size_t)y * w + x] = 0;
    if (!p.keep_shadow && mask_close) {
        /* D now holds the signed distance to the mask's outline, for the fade and the
         * snake's confinement */
        signed_distance(mask, w, h, iscratch, D.data);
        fade_interior_edges(&f, D.data, 4, 8);
    }
    out->ms_prepare = now_ms() - t0;
    double t1 = now_ms();
    st = mc_gvf_fast(&f, p.mu, p.gvf_tol, 30, &U, &V, gs, &out->gvf);
    out->ms_gvf = now_ms() - t1;
    if (st)
        goto done;
    if (p.keep_debug) {
        /* one block: edge, u, v, mask (the edge map was normalised by the GVF in place) */
        out->debug_edge = malloc(sizeof(float) * 4 * n);
        if (out->debug_edge) {
            out->debug_w = w;
            out->debug_h = h;
            out->debug_u = out->debug_edge + n;
            out->debug_v = out->debug_edge + 2 * n;
            out->debug_mask = out->debug_edge + 3 * n;
            memcpy(out->debug_edge, f.data, sizeof(float) * n);
            memcpy(out->debug_u, U.data, sizeof(float) * n);
            memcpy(out->debug_v, V.data, sizeof(float) * n);
            for (size_t i = 0; i < n; i++)
                out->debug_mask[i] = mask[i];
        }
    }
    double t2 = now_ms();
    mc_snake_params sp = p.snake;
    if (sp.spacing_px <= 0)
        sp.spacing_px = 1.5;
    if (!p.keep_shadow && mask_close && !sp.confine) {
        /* the mask follows the outline to a pixel or two wherever the object differs from
         * its backdrop: the snake refines it within a few pixels, and is not drawn
         * along a highlight band where the band meets the outline */
        sp.confine = &D;
    }
    st = mc_snake_run(&U, &V, &sp, poly, cap, &np, &out->snake);
    out->ms_snake = now_ms() - t2;
    if (st)
        goto done;
    /* to input pixels, then the polish on the full-resolution edge map */
    double t3 = now_ms();
    for (size_t i = 0; i < np; i++) {
        poly[2 * i] = (poly[2 * i] + 0.5) * sx - 0.5;
        poly[2 * i + 1] = (poly[2 * i + 1] + 0.5) * sy - 0.5;
    }
    {
        /* luminance-weighted sum of the channels is not enough for a colour edge: the
         * full-resolution edge map uses every channel, smoothed lightly */
        /* the edge map over the contour's bounding box (plus the polish's reach and the
         * blur's radius), not the whole frame */
        double bx0 = 1e30, by0 = 1e30, bx1 = -1e30, by1 = -1e30;
        for (size_t i = 0; i < np; i++) {
            bx0 = fmin(bx0, poly[2 * i]);
            bx1 = fmax(bx1, poly[2 * i]);
            by0 = fmin(by0, poly[2 * i + 1]);
            by1 = fmax(by1, poly[2 * i + 1]);
        }
        int margin = (int)(3 * (sx > sy ? sx : sy)) + 12;
        int rx0 = (int)bx0 - margin, ry0 = (int)by0 - margin, rx1 = (int)bx1 + margin, ry1 = (int)by1 + margin;
        if (rx0 < 0) rx0 = 0;
        if (ry0 < 0) ry0 = 0;
        if (rx1 > W - 1) rx1 = W - 1;
        if (ry1 > H - 1) ry1 = H - 1;
        int rw = rx1 - rx0 + 1, rh = ry1 - ry0 + 1;
        size_t RN = (size_t)rw * rh;
        mc_plane E = {rw, rh, (size_t)rw, full};
        float *cs = full + RN;
        float *acc = accw;
        mc_plane fc[4];
        /* a cut-out's outline is its alpha's edge: the colour there can be as dark as
         * what the cut left outside (a black bumper on a black background) while an edge
         * of the body's own runs a few pixels in; smoothed twice as much, for an alpha's
         * edge can be a staircase of whole pixels that the polish would follow tooth by
         * tooth (the RAV4's nose) */
        const mc_plane *src = alpha_edge ? alpha : ch;
        const int nsrc = alpha_edge ? 1 : nc;
        for (int c = 0; c < nsrc; c++) {
            fc[c] = (mc_plane){rw, rh, (size_t)rw, acc + (size_t)c * RN};
            for (int y = 0; y < rh; y++)
                memcpy(fc[c].data + (size_t)y * rw, src[c].data + (size_t)(y + ry0) * src[c].stride + rx0,
                       sizeof(float) * (size_t)rw);
            mc_plane_gaussian(&fc[c], alpha_edge ? 2 * p.polish_sigma_px : p.polish_sigma_px, cs);
        }
        /* the structure tensor (cs is free once the channels are smoothed) */
        mc_plane T[3] = {E, {rw, rh, (size_t)rw, cs}, {rw, rh, (size_t)rw, cs + RN}};
        mc_edge_tensor(fc, nsrc, T);
        if (pocket) /* as at working resolution: no band edge under a filled pocket */
            clear_pocket_edges(T, rx0, ry0, sx, sy, w, plines, npl, g_pocket, fc, nc, g_chroma, snapy);
        if (fband.on) /* and at full resolution: the polish must not go back to the strip */
            for (int y = 0; y < rh; y++) {
                double wy = (y + ry0 + 0.5) / sy - 0.5;
                if (wy < fband.y0 - 2 || wy > fband.y1 + 2)
                    continue;
                for (int x = 0; x < rw; x++)
                    if (in_floor_band(&fband, (x + rx0 + 0.5) / sx - 0.5, wy))
                        for (int k = 0; k < 3; k++)
                            T[k].data[(size_t)y * rw + x] = 0;
            }
        for (size_t i = 0; i < np; i++) { /* into the box's coordinates and back after */
            poly[2 * i] -= rx0;
            poly[2 * i + 1] -= ry0;
        }
        size_t nr = 0;
        mc_polygon_resample(poly, np, p.spacing_px, NULL, 0, &nr);
        res = malloc(2 * (nr + 8) * sizeof *res);
        if (!res) {
            st = MC_ERR_NOMEM;
            goto done;
        }
        size_t rcap = nr + 8; /* res's room, in points: the steps below may reallocate it */
        mc_polygon_resample(poly, np, p.spacing_px, res, rcap, &nr);
        const int on_backdrop = !out->from_alpha && !p.keep_shadow && mask_close; /* a studio's, no alpha */
        /* Two readings of a studio frame's top, each polished and carried through the steps
         * below: the nearest ridge (alt 0), and the outermost ridge where the contour faces
         * up (alt 1, mc_contour_polish_outer). A grey model's highlight band can meet the
         * outline at the backdrop's brightness; the nearest ridge is then the band's edge,
         * a few px in, and the outermost the outline. The contour of the larger area wins:
         * on a plain backdrop nothing outside the object makes an edge, and the inner
         * reading is the one that stopped at a band. The outer reading's long first-try
         * bridges may bulge past their chords only as far as their dips lie inside them
         * (coupe 536 with a contact shadow: its curve went 5 px out round the tail). Where
         * the two polishes agree to half a pixel, the first stands alone. */
        double *res0 = NULL, *resA = NULL,
               *polA =
                   NULL; /* the snake's points (the outer reading's after the first pass); alt 0's result, its polish */
        size_t nr0 = nr, nrA = 0, capA = 0, depA = 0, chrA = 0, retA = 0;
        if (on_backdrop && (res0 = malloc(2 * nr * sizeof *res0)) != NULL)
            memcpy(res0, res, 2 * nr * sizeof *res0);
        /* passes of shrinking reach: points can walk into a corner the snake rounded; the
         * first pass of both readings from the same points at once (res0 then holds the
         * outer reading's) */
        const double reach0 = 2.0 * (sx > sy ? sx : sy) + 2.0;
        const int first = res0 && mc_contour_polish_pair(T, res, nr, reach0, res0) == MC_OK;
        for (int alt = 0; alt < (res0 ? 2 : 1); alt++) {
            if (alt) {
                double *r1 = malloc(2 * (nr0 + 8) * sizeof *r1);
                if (!r1)
                    break; /* alt 0's result stands */
                resA = res, nrA = nr, capA = rcap, depA = out->departed, chrA = out->chroma_moved,
                retA = out->chroma_retreated;
                res = r1, nr = nr0, rcap = nr0 + 8;
                memcpy(res, res0, 2 * nr0 * sizeof *res);
            }
            double reach = reach0;
            for (int pass = 0; pass < 3; pass++, reach = reach * 0.5 > 1.5 ? reach * 0.5 : 1.5)
                if (pass >= first)
                    (alt ? mc_contour_polish_outer : mc_contour_polish_tensor)(T, res, nr, reach);
            if (!alt && res0 && (polA = malloc(2 * nr * sizeof *polA)) != NULL)
                memcpy(polA, res, 2 * nr * sizeof *polA);
            if (alt) {
                double md = 0;
                for (size_t i = 0; polA && i < nr; i++)
                    md = fmax(md, hypot(res[2 * i] - polA[2 * i], res[2 * i + 1] - polA[2 * i + 1]));
                if (!polA || md < 0.5) { /* the same reading: alt 0's result stands */
                    free(res);
                    res = resA, nr = nrA, rcap = capA, resA = NULL;
                    break;
                }
            }
            if (on_backdrop)
                out->departed = reach_outer_step(res, nr, ch, nc, rx0, ry0, opened ? mcopy : NULL, w, h, sx, sy, 0);
            if (pocket)
                nr = snap_to_chroma(res, nr, snapy, rw, ch, nc, rx0, ry0);
            nr = cut_loops(res, nr, 40);
            nr = drop_excursions(res, nr);
            if (pocket)
                nr = drop_notches(res, nr, plines, npl, rx0, ry0, sx, sy);
            if (fband.on)
                nr = tyre_feet_arcs(&res, nr, &rcap, &fband, rx0, ry0, sx, sy, p.spacing_px);
            /* small spikes go before the bridges too: a bridge's end on one tilts its curve out
             * over the backdrop (sedan 817's hood with a contact shadow, on a bump 1.9 px out:
             * 3.4 px); only clear ones (1.6-3 px, 12 points at most): a bigger or fainter
             * "spike" there can be the outline itself between two dips of a band, that a
             * bridge needs as its end (coupes 426 and 514) */
            if (on_backdrop)
                nr = drop_spikes(res, nr, ch, nc, rx0, ry0, p.spacing_px, NULL, 12, 1.6, 3.0);
            {
                /* no notch is bridged at the floor's strip: a tyre's foot meets it there */
                unsigned char *keep = NULL;
                if (fband.on && (keep = malloc(nr)))
                    for (size_t i = 0; i < nr; i++) {
                        double wx = (res[2 * i] + rx0 + 0.5) / sx - 0.5, wy = (res[2 * i + 1] + ry0 + 0.5) / sy - 0.5;
                        keep[i] = wy >= fband.y0 - 4 && wy <= fband.y1 + 4 && wx >= fband.x0 - 4 && wx <= fband.x1 + 4;
                    }
                /* a bridge's curve may go out over the backdrop from points that lay on the
                 * outline's own sharp step (a long reach from a hidden deck over a visible
                 * tail): those go back onto the step */
                double *pre = on_backdrop ? malloc(2 * nr * sizeof *pre) : NULL; /* the contour before the bridges */
                const size_t npre = nr;
                if (pre)
                    memcpy(pre, res, 2 * nr * sizeof *pre);
                nr = bridge_notches(&res, nr, &rcap, p.spacing_px, keep, alt, on_backdrop, on_backdrop ? ch : NULL, nc,
                                    rx0, ry0);
                free(keep);
                if (pre)
                    retreat_to_step(res, nr, pre, npre, ch, nc, rx0, ry0);
                free(pre);
            }
            if (on_backdrop) {
                /* a bridge's curve can end up short of a faint step that the contour before it
                 * was too far in to see (sedan 820's deck: 3.05 -> 1.86 px) */
                out->departed += reach_outer_step(res, nr, ch, nc, rx0, ry0, opened ? mcopy : NULL, w, h, sx, sy, 0);
                unsigned char *moved = calloc(nr ? nr : 1, 1); /* NULL: drop_spikes takes no bulge */
                out->chroma_moved = reach_chroma_band(res, nr, ch, nc, rx0, ry0, moved);
                /* then a band brighter than the backdrop over a darker body (or darker over a
                 * brighter one): its faint outer step */
                out->departed += reach_outer_step(res, nr, ch, nc, rx0, ry0, opened ? mcopy : NULL, w, h, sx, sy, 1);
                /* and a bridge's curve bowed out over the backdrop goes back in onto a tint */
                out->chroma_retreated = retreat_to_chroma(res, nr, ch, nc, rx0, ry0);
                nr = fill_tinted_notches(res, nr, ch, nc, rx0, ry0, p.spacing_px, 0);
                nr = drop_spikes(res, nr, ch, nc, rx0, ry0, p.spacing_px, moved, 24, 1.5, INFINITY);
                /* a band's notch in the tail's rounded corner, now that no spike is near */
                nr = fill_tinted_notches(res, nr, ch, nc, rx0, ry0, p.spacing_px, 1);
                free(moved);
            }
        }
        free(res0);
        free(polA);
        if (resA) { /* both readings ran: the larger area wins, alt 0 on a tie */
            if (fabs(mc__polygon_area(res, nr)) > fabs(mc__polygon_area(resA, nrA))) {
                free(resA);
                out->outer_reading = 1;
            } else {
                free(res);
                res = resA, nr = nrA, rcap = capA, out->departed = depA, out->chroma_moved = chrA,
                out->chroma_retreated = retA;
            }
        }
        nr = fill_gaps(&res, nr, &rcap, p.spacing_px);
        for (size_t i = 0; i < nr; i++) {
            res[2 * i] += rx0;
            res[2 * i + 1] += ry0;
        }
        out->xy = res;
        out->count = nr;
        res = NULL;
    }
    out->ms_polish = now_ms() - t3;
done:
    mc_contour_workspace_free(&local);
    free(poly);
    free(res);
    if (st)
        mc_contour_result_free(out);
    return st;
}
