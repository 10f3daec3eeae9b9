/* Image preprocessing on float planes: bilinear resize, separable Gaussian blur, the
 * colour edge map (Di Zenzo's structure tensor) and normalisation. Depends on
 * mc/contour.h and libm. */
#include "mc/contour.h"
#include "vec.h"

#include <math.h>
#include <string.h>

#define PX(p, x, y) ((p)->data[(size_t)(y) * (p)->stride + (size_t)(x)])

/* one output row of a resize to a half or a third of the width: output column k
 * reads source columns step k + off and the next, with the weight tx (0.5 or 0), as the
 * table of the general case gives them; plain loops (and an AVX2 clone) */
MC_VEC static void resize_row_half(const float *restrict r0, const float *restrict r1, float *restrict o, int n,
                                   float tx, float ty)
{
    for (int k = 0; k < n; k++) {
        float a = r0[2 * k] + tx * (r0[2 * k + 1] - r0[2 * k]);
        float b = r1[2 * k] + tx * (r1[2 * k + 1] - r1[2 * k]);
        o[k] = a + ty * (b - a);
    }
}

MC_VEC static void resize_row_third(const float *restrict r0, const float *restrict r1, float *restrict o, int n,
                                    float tx, float ty)
{
    for (int k = 0; k < n; k++) {
        float a = r0[3 * k + 1] + tx * (r0[3 * k + 2] - r0[3 * k + 1]);
        float b = r1[3 * k + 1] + tx * (r1[3 * k + 2] - r1[3 * k + 1]);
        o[k] = a + ty * (b - a);
    }
}

mc_status mc_plane_resize(const mc_plane *s, mc_plane *d)
{
    if (!s || !d || s->w < 1 || s->h < 1 || d->w < 1 || d->h < 1 || !s->data || !d->data)
        return MC_ERR_INVALID_ARG;
    double sx = (double)s->w / d->w, sy = (double)s->h / d->h;
    /* to a half or a third of the width (1280 or 1920 to 640 columns), the columns'
     * pairs are regular: column k reads 2k and 2k + 1 at 0.5 (the half), 3k + 1 and
     * 3k + 2 at 0 (the third), as the table below would give */
    const int step = s->w == 2 * d->w ? 2 : s->w == 3 * d->w ? 3 : 0;
    if (step) {
        const double fx0 = 0.5 * sx - 0.5; /* column 0's source position: its weight is every column's */
        const float tx = (float)(fx0 - (int)fx0);
#pragma omp parallel for schedule(static)
        for (int y = 0; y < d->h; y++) {
            double fy = (y + 0.5) * sy - 0.5;
            if (fy < 0)
                fy = 0;
            int y0 = (int)fy;
            if (y0 > s->h - 1)
                y0 = s->h - 1;
            int y1 = y0 + 1 < s->h ? y0 + 1 : s->h - 1;
            float ty = (float)(fy - y0);
            const float *r0 = s->data + (size_t)y0 * s->stride, *r1 = s->data + (size_t)y1 * s->stride;
            float *o = d->data + (size_t)y * d->stride;
            if (step == 2)
                resize_row_half(r0, r1, o, d->w, tx, ty);
            else
                resize_row_third(r0, r1, o, d->w, tx, ty);
        }
        return MC_OK;
    }
    /* the columns' source pair and weight are the same on every row: a table, for a
     * block of columns at a time (on the stack, nothing allocated per frame) */
    enum { BLOCK = 1024 };
    for (int bx = 0; bx < d->w; bx += BLOCK) {
        int bn = d->w - bx < BLOCK ? d->w - bx : BLOCK;
        int xt[2 * BLOCK];
        float wt[BLOCK];
        for (int k = 0; k < bn; k++) {
            double fx = (bx + k + 0.5) * sx - 0.5;
            if (fx < 0) fx = 0;
            int x0 = (int)fx;
            if (x0 > s->w - 1) x0 = s->w - 1;
            xt[2 * k] = x0;
            xt[2 * k + 1] = x0 + 1 < s->w ? x0 + 1 : s->w - 1;
            wt[k] = (float)(fx - x0);
        }
#pragma omp parallel for schedule(static)
        for (int y = 0; y < d->h; y++) {
            double fy = (y + 0.5) * sy - 0.5;
            if (fy < 0) fy = 0;
            int y0 = (int)fy;
            if (y0 > s->h - 1) y0 = s->h - 1;
            int y1 = y0 + 1 < s->h ? y0 + 1 : s->h - 1;
            float ty = (float)(fy - y0);
            const float *r0 = s->data + (size_t)y0 * s->stride, *r1 = s->data + (size_t)y1 * s->stride;
            float *o = d->data + (size_t)y * d->stride + bx;
            for (int k = 0; k < bn; k++) {
                int x0 = xt[2 * k], x1 = xt[2 * k + 1];
                float tx = wt[k];
                float a = r0[x0] + tx * (r0[x1] - r0[x0]);
                float b = r1[x0] + tx * (r1[x1] - r1[x0]);
                o[k] = a + ty * (b - a);
            }
        }
    }
    return MC_OK;
}

static int mirror(int i, int n)
{
    while (i < 0 || i >= n) {
        if (i < 0)
            i = -i - 1;
        if (i >= n)
            i = 2 * n - i - 1;
    }
    return i;
}

/* o[x] = sum over the taps i of k[i + r] src[x + i], for x in [x0, x1), summed in
 * the taps' order: a plain loop over x per tap (an AVX2 clone where the processor has
 * it, the same sums) */
MC_VEC static void taps_row(const float *restrict src, float *restrict o, const float *restrict k, int r, int x0,
                            int x1)
{
    for (int x = x0; x < x1; x++)
        o[x] = 0;
    for (int i = -r; i <= r; i++) {
        const float kk = k[i + r], *s = src + i;
        for (int x = x0; x < x1; x++)
            o[x] += kk * s[x];
    }
}

/* the vertical pass's row y: o[x] = sum over the taps of k[i + r] row y + i of the
 * packed plane src (w x h), mirrored at the top and bottom */
MC_VEC static void taps_column(const float *restrict src, float *restrict o, const float *restrict k, int r, int y,
                               int w, int h)
{
    for (int x = 0; x < w; x++)
        o[x] = 0;
    for (int i = -r; i <= r; i++) {
        const float *s = src + (size_t)mirror(y + i, h) * w;
        const float kk = k[i + r];
        for (int x = 0; x < w; x++)
            o[x] += kk * s[x];
    }
}

mc_status mc_plane_gaussian(mc_plane *p, double sigma, float *scratch)
{
    if (!p || !p->data || p->w < 1 || p->h < 1)
        return MC_ERR_INVALID_ARG;
    if (!(sigma > 0))
        return MC_OK;
    if (!scratch)
        return MC_ERR_INVALID_ARG;
    int r = (int)ceil(3 * sigma);
    if (r > 200)
        r = 200;
    float k[401];
    double sum = 0;
    for (int i = -r; i <= r; i++)
        sum += k[i + r] = (float)exp(-0.5 * i * i / (sigma * sigma));
    for (int i = 0; i <= 2 * r; i++)
        k[i] = (float)(k[i] / sum);
    int w = p->w, h = p->h;
    /* horizontal into scratch (w x h, packed), vertical back */
#pragma omp parallel for schedule(static)
    for (int y = 0; y < h; y++) {
        const float *row = p->data + (size_t)y * p->stride;
        float *o = scratch + (size_t)y * w;
        /* the inner columns tap by tap (a plain loop over x that vectorises, in the
         * same order of sums), the border columns mirrored */
        int x0 = r < w ? r : w, x1 = w - r > x0 ? w - r : x0;
        taps_row(row, o, k, r, x0, x1);
        for (int x = 0; x < w; x++) {
            if (x == x0)
                x = x1;
            if (x >= w)
                break;
            float acc = 0;
            for (int i = -r; i <= r; i++)
                acc += k[i + r] * row[mirror(x + i, w)];
            o[x] = acc;
        }
    }
#pragma omp parallel for schedule(static)
    for (int y = 0; y < h; y++)
        taps_column(scratch, p->data + (size_t)y * p->stride, k, r, y, w, h);
    return MC_OK;
}

mc_status mc_plane_normalize(mc_plane *f)
{
    if (!f || !f->data || f->w < 1 || f->h < 1)
        return MC_ERR_INVALID_ARG;
    float lo = INFINITY, hi = -INFINITY;
    /* (rows on every thread, as the GVF's sweeps split them) */
#pragma omp parallel for schedule(static) reduction(min : lo) reduction(max : hi)
    for (int y = 0; y < f->h; y++)
        for (int x = 0; x < f->w; x++) {
            float v = PX(f, x, y);
            if (v < lo) lo = v;
            if (v > hi) hi = v;
        }
    if (!(hi > lo)) {
        for (int y = 0; y < f->h; y++)
            for (int x = 0; x < f->w; x++)
                PX(f, x, y) = 0;
        return MC_ADJUSTED;
    }
    float s = 1.0f / (hi - lo);
#pragma omp parallel for schedule(static)
    for (int y = 0; y < f->h; y++)
        for (int x = 0; x < f->w; x++)
            PX(f, x, y) = (PX(f, x, y) - lo) * s;
    return MC_OK;
}

/* three channels' tensor over a row's inner columns (c: the row, n and s: the rows
 * above and below), straight-line code that vectorises (an AVX2 clone where the
 * processor has it, the same operations) */
MC_VEC static void tensor_row3(const float *restrict c0, const float *restrict c1, const float *restrict c2,
                               const float *restrict n0, const float *restrict n1, const float *restrict n2,
                               const float *restrict s0, const float *restrict s1, const float *restrict s2,
                               float *restrict o0, float *restrict o1, float *restrict o2, int w, int eig)
{
    for (int x = 1; x < w - 1; x++) {
        float gx0 = 0.5f * (c0[x + 1] - c0[x - 1]), gy0 = 0.5f * (s0[x] - n0[x]);
        float gx1 = 0.5f * (c1[x + 1] - c1[x - 1]), gy1 = 0.5f * (s1[x] - n1[x]);
        float gx2 = 0.5f * (c2[x + 1] - c2[x - 1]), gy2 = 0.5f * (s2[x] - n2[x]);
        float gxx = gx0 * gx0 + gx1 * gx1 + gx2 * gx2, gyy = gy0 * gy0 + gy1 * gy1 + gy2 * gy2,
              gxy = gx0 * gy0 + gx1 * gy1 + gx2 * gy2;
        if (eig) {
            float tr = 0.5f * (gxx + gyy), df = 0.5f * (gxx - gyy);
            o0[x] = tr + sqrtf(df * df + gxy * gxy);
        } else {
            o0[x] = gxx;
            o1[x] = gyy;
            o2[x] = gxy;
        }
    }
}

/* The colour structure tensor of ch at every pixel (central differences, mirrored
 * border): into out[0..2] (gxx, gyy, gxy), or with eig its larger eigenvalue into
 * out[0]. Sizes checked by the callers. */
static void structure_tensor(const mc_plane *ch, int nc, mc_plane *out, int eig)
{
    int w = out[0].w, h = out[0].h;
#define PUT(X, GXX, GYY, GXY)                                                                                         \
    do {                                                                                                               \
        if (eig) {                                                                                                     \
            float tr = 0.5f * ((GXX) + (GYY)), df = 0.5f * ((GXX) - (GYY));                                            \
            o0[X] = tr + sqrtf(df * df + (GXY) * (GXY));                                                               \
        } else {                                                                                                       \
            o0[X] = (GXX);                                                                                             \
            o1[X] = (GYY);                                                                                             \
            o2[X] = (GXY);                                                                                             \
        }                                                                                                              \
    } while (0)
#pragma omp parallel for schedule(static)
    for (int y = 0; y < h; y++) {
        int ym = y > 0 ? y - 1 : (h > 1 ? 1 : 0), yp = y + 1 < h ? y + 1 : (h > 1 ? h - 2 : 0);
        float *o0 = out[0].data + (size_t)y * out[0].stride, *o1 = eig ? NULL : out[1].data + (size_t)y * out[1].stride,
              *o2 = eig ? NULL : out[2].data + (size_t)y * out[2].stride;
        int xs = 0;
        if (nc == 3 && w > 2) {
            /* three channels, the inner columns: straight-line code that vectorises */
            const float *c0 = ch[0].data + (size_t)y * ch[0].stride, *c1 = ch[1].data + (size_t)y * ch[1].stride,
                        *c2 = ch[2].data + (size_t)y * ch[2].stride;
            const float *n0 = ch[0].data + (size_t)ym * ch[0].stride, *n1 = ch[1].data + (size_t)ym * ch[1].stride,
                        *n2 = ch[2].data + (size_t)ym * ch[2].stride;
            const float *s0 = ch[0].data + (size_t)yp * ch[0].stride, *s1 = ch[1].data + (size_t)yp * ch[1].stride,
                        *s2 = ch[2].data + (size_t)yp * ch[2].stride;
            tensor_row3(c0, c1, c2, n0, n1, n2, s0, s1, s2, o0, o1, o2, w, eig);
            xs = 1;
        }
        for (int x = 0; x < w; x++) {
            if (xs && x == 1)
                x = w - 1;
            int xm = x > 0 ? x - 1 : (w > 1 ? 1 : 0), xp = x + 1 < w ? x + 1 : (w > 1 ? w - 2 : 0);
            float gxx = 0, gyy = 0, gxy = 0;
            for (int c = 0; c < nc; c++) {
                float gx = 0.5f * (PX(&ch[c], xp, y) - PX(&ch[c], xm, y));
                float gy = 0.5f * (PX(&ch[c], x, yp) - PX(&ch[c], x, ym));
                gxx += gx * gx;
                gyy += gy * gy;
                gxy += gx * gy;
            }
            PUT(x, gxx, gyy, gxy);
        }
    }
#undef PUT
}

mc_status mc_edge_map(const mc_plane *ch, int nc, mc_plane *out)
{
    if (!ch || nc < 1 || nc > 8 || !out || !out->data)
        return MC_ERR_INVALID_ARG;
    for (int c = 0; c < nc; c++)
        if (ch[c].w != out->w || ch[c].h != out->h || !ch[c].data)
            return MC_ERR_INVALID_ARG;
    structure_tensor(ch, nc, out, 1);
    return mc_plane_normalize(out);
}

mc_status mc_edge_tensor(const mc_plane *ch, int nc, mc_plane out[3])
{
    if (!ch || nc < 1 || nc > 8 || !out || !out[0].data || !out[1].data || !out[2].data)
        return MC_ERR_INVALID_ARG;
    for (int k = 1; k < 3; k++)
        if (out[k].w != out[0].w || out[k].h != out[0].h)
            return MC_ERR_INVALID_ARG;
    for (int c = 0; c < nc; c++)
        if (ch[c].w != out[0].w || ch[c].h != out[0].h || !ch[c].data)
            return MC_ERR_INVALID_ARG;
    structure_tensor(ch, nc, out, 0);
    return MC_OK;
}
