/* Step 2 of the method as one call: working-resolution edge map and object mask, the
 * mask's outline as the snake's start, GVF, the snake, and the subpixel polish on the
 * full-resolution edge map. Depends on mc/contour.h and libm; timing through
 * clock_gettime is the only OS call (monotonic clock, no I/O). */
#define _POSIX_C_SOURCE 200809L
#include "mc/contour.h"

#include <math.h>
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
    memset(r, 0, sizeof *r);
}

static int cmp_float(const void *a, const void *b)
{
    float x = *(const float *)a, y = *(const float *)b;
    return x < y ? -1 : x > y;
}

mc_status mc_contour_find(const mc_plane *ch, int nc, const mc_plane *alpha, const mc_plane *bg,
                          const mc_contour_params *prm, mc_contour_result *out)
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
    if (p.sigma_px <= 0) p.sigma_px = 1.5;
    if (p.polish_sigma_px <= 0) p.polish_sigma_px = 1.0;
    if (p.mu <= 0) p.mu = 0.2;
    if (p.gvf_tol <= 0) p.gvf_tol = 1e-5;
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
    float *buf = malloc(sizeof(float) * (n * (size_t)(2 * nc + 5)));
    unsigned char *mask = malloc(n);
    int *iscratch = malloc(2 * n * sizeof *iscratch);
    float *gs = malloc(sizeof(float) * mc_gvf_scratch_size(w, h));
    float *full = malloc(sizeof(float) * 2 * N);
    double *poly = NULL, *res = NULL;
    if (!buf || !mask || !iscratch || !gs || !full) {
        st = MC_ERR_NOMEM;
        goto done;
    }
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
        mc_plane_resize(alpha, &D);
        for (size_t i = 0; i < n; i++)
            mask[i] = D.data[i] > 0.5f;
        out->from_alpha = 1;
    } else {
        /* the backdrop without a plate: per channel a quadratic surface in (x, y) fitted
         * by least squares to the frame's border band, which takes a gradient and a
         * vignette; the border's residuals give the noise the threshold must clear */
        double coef[4][6];
        int bw = w / 25 > 2 ? w / 25 : 2;
        unsigned char *use = (unsigned char *)iscratch; /* border pixels kept by the robust fit */
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++)
                use[(size_t)y * w + x] = x < bw || y < bw || x >= w - bw || y >= h - bw;
        for (int round = 0; round < 3 && !bg; round++) {
            for (int c = 0; c < nc; c++) {
                double M[6][7] = {{0}};
                for (int y = 0; y < h; y++)
                    for (int x = 0; x < w; x++) {
                        if (!use[(size_t)y * w + x])
                            continue;
                        double X = (double)x / w - 0.5, Y = (double)y / h - 0.5;
                        double b[6] = {1, X, Y, X * X, X * Y, Y * Y};
                        double val = wc[c].data[(size_t)y * w + x];
                        for (int i = 0; i < 6; i++) {
                            for (int j = 0; j < 6; j++)
                                M[i][j] += b[i] * b[j];
                            M[i][6] += b[i] * val;
                        }
                    }
                for (int col = 0; col < 6; col++) { /* Gauss-Jordan, partial pivoting */
                    int piv = col;
                    for (int r = col + 1; r < 6; r++)
                        if (fabs(M[r][col]) > fabs(M[piv][col]))
                            piv = r;
                    for (int j = 0; j < 7; j++) {
                        double t = M[col][j];
                        M[col][j] = M[piv][j];
                        M[piv][j] = t;
                    }
                    double d = M[col][col];
                    if (fabs(d) < 1e-12)
                        d = 1e-12;
                    for (int j = 0; j < 7; j++)
                        M[col][j] /= d;
                    for (int r = 0; r < 6; r++)
                        if (r != col) {
                            double fct = M[r][col];
                            for (int j = 0; j < 7; j++)
                                M[r][j] -= fct * M[col][j];
                        }
                }
                for (int i = 0; i < 6; i++)
                    coef[c][i] = M[i][6];
            }
            /* drop border pixels far from the fit (an object reaching the border) */
            size_t cnt = 0;
            for (int y = 0; y < h; y++)
                for (int x = 0; x < w; x++) {
                    size_t i = (size_t)y * w + x;
                    if (!(x < bw || y < bw || x >= w - bw || y >= h - bw))
                        continue;
                    double X = (double)x / w - 0.5, Y = (double)y / h - 0.5, d2 = 0;
                    for (int c = 0; c < nc; c++) {
                        double m = coef[c][0] + coef[c][1] * X + coef[c][2] * Y + coef[c][3] * X * X +
                                   coef[c][4] * X * Y + coef[c][5] * Y * Y;
                        d2 += (wc[c].data[i] - m) * (wc[c].data[i] - m);
                    }
                    scratch[cnt++] = (float)sqrt(d2);
                    D.data[i] = (float)sqrt(d2);
                }
            qsort(scratch, cnt, sizeof *scratch, cmp_float);
            float med = scratch[cnt / 2], cut = 3 * med > 0.02f ? 3 * med : 0.02f;
            for (int y = 0; y < h; y++)
                for (int x = 0; x < w; x++)
                    if (x < bw || y < bw || x >= w - bw || y >= h - bw)
                        use[(size_t)y * w + x] = D.data[(size_t)y * w + x] <= cut;
        }
        float dmax = 0;
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                size_t i = (size_t)y * w + x;
                double X = (double)x / w - 0.5, Y = (double)y / h - 0.5;
                float d2 = 0;
                for (int c = 0; c < nc; c++) {
                    double m = bg ? wb[c].data[i]
                                  : coef[c][0] + coef[c][1] * X + coef[c][2] * Y + coef[c][3] * X * X +
                                        coef[c][4] * X * Y + coef[c][5] * Y * Y;
                    float d = wc[c].data[i] - (float)m;
                    d2 += d * d;
                }
                D.data[i] = sqrtf(d2);
                if (D.data[i] > dmax)
                    dmax = D.data[i];
            }
        if (dmax < 0.03f) { /* nothing differs from the backdrop by 3 % */
            st = MC_ERR_NUMERIC;
            goto done;
        }
        mc_plane_gaussian(&D, 1.0, scratch);
        /* the border's residual level: the median over the border pixels the fit kept,
         * doubled (about the 90th percentile of a half-normal) */
        size_t cnt = 0;
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++)
                if ((x < bw || y < bw || x >= w - bw || y >= h - bw) && (bg || use[(size_t)y * w + x]))
                    scratch[cnt++] = D.data[(size_t)y * w + x];
        float noise = 0;
        if (cnt) {
            qsort(scratch, cnt, sizeof *scratch, cmp_float);
            noise = 2 * scratch[cnt / 2];
        }
        for (size_t i = 0; i < n; i++)
            scratch[i] = D.data[i] / dmax;
        mc_plane Dn = {w, h, (size_t)w, scratch};
        float t = mc_otsu_threshold(&Dn) * dmax;
        float thr = 0.5f * t; /* a light roof over a dark sill must not be split off */
        if (thr < 3 * noise + 0.02f)
            thr = 3 * noise + 0.02f;
        for (size_t i = 0; i < n; i++)
            mask[i] = D.data[i] > thr;
    }
    size_t area = 0;
    mc_mask_largest(mask, w, h, iscratch, &area, &out->touches_border);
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
    /* edge map and GVF at working resolution */
    for (int c = 0; c < nc; c++)
        mc_plane_gaussian(&wc[c], p.sigma_px, scratch);
    mc_edge_map(wc, nc, &f);
    out->ms_prepare = now_ms() - t0;
    double t1 = now_ms();
    st = mc_gvf_fast(&f, p.mu, p.gvf_tol, 30, &U, &V, gs, &out->gvf);
    out->ms_gvf = now_ms() - t1;
    if (st)
        goto done;
    double t2 = now_ms();
    mc_snake_params sp = p.snake;
    if (sp.spacing_px <= 0)
        sp.spacing_px = 1.5;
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
        mc_plane E = {W, H, (size_t)W, full}, tmpc;
        float *cs = full + N;
        float *acc = malloc(sizeof(float) * N * (size_t)nc);
        if (!acc) {
            st = MC_ERR_NOMEM;
            goto done;
        }
        mc_plane fc[4];
        for (int c = 0; c < nc; c++) {
            fc[c] = (mc_plane){W, H, (size_t)W, acc + (size_t)c * N};
            for (int y = 0; y < H; y++)
                memcpy(fc[c].data + (size_t)y * W, ch[c].data + (size_t)y * ch[c].stride, sizeof(float) * (size_t)W);
            mc_plane_gaussian(&fc[c], p.polish_sigma_px, cs);
        }
        (void)tmpc;
        mc_edge_map(fc, nc, &E);
        free(acc);
        size_t nr = 0;
        mc_polygon_resample(poly, np, p.spacing_px, NULL, 0, &nr);
        res = malloc(2 * (nr + 8) * sizeof *res);
        if (!res) {
            st = MC_ERR_NOMEM;
            goto done;
        }
        mc_polygon_resample(poly, np, p.spacing_px, res, nr + 8, &nr);
        /* passes of shrinking reach: points can walk into a corner the snake rounded */
        double reach = 2.0 * (sx > sy ? sx : sy) + 2.0;
        for (int pass = 0; pass < 3; pass++, reach = reach * 0.5 > 1.5 ? reach * 0.5 : 1.5)
            mc_contour_polish(&E, res, nr, reach);
        out->xy = res;
        out->count = nr;
        res = NULL;
    }
    out->ms_polish = now_ms() - t3;
done:
    free(buf);
    free(mask);
    free(iscratch);
    free(gs);
    free(full);
    free(poly);
    free(res);
    if (st)
        mc_contour_result_free(out);
    return st;
}
