/* The GVF snake: a closed active contour (Kass, Witkin & Terzopoulos 1988) driven by
 * the gradient vector flow (Xu & Prince 1998), semi-implicit in time with an O(N)
 * cyclic pentadiagonal solve; arc-length resampling; subpixel polish on the edge map.
 * Depends on mc/contour.h and libm. */
#include "mc/contour.h"
#include "../common/polygon.h"
#include "vec.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---- cyclic pentadiagonal solver: banded LU of the non-cyclic part plus the
 * Woodbury correction for the six wrap-around entries ---- */

typedef struct penta {
    size_t n, cap;
    double *band; /* n x 5, offsets -2..2, LU in place */
    double *Z;    /* n x 4: B^-1 U */
    double C[4][4], Kinv[4][4];
} penta;

/* The band's LU solved for four right-hand sides at once, interleaved (Z: n x 4): L
 * (unit lower, multipliers at offsets -1, -2), then U; the same operations on each
 * side, so that their chains of dependent divisions overlap */
MC_VEC static void band_solve4(const penta *P, double *Z)
{
    size_t n = P->n;
    const double *B = P->band;
    for (size_t i = 1; i < n; i++) {
        for (int c = 0; c < 4; c++)
            Z[4 * i + c] -= B[5 * i + 1] * Z[4 * (i - 1) + c];
        if (i >= 2)
            for (int c = 0; c < 4; c++)
                Z[4 * i + c] -= B[5 * i + 0] * Z[4 * (i - 2) + c];
    }
    for (size_t k = n; k-- > 0;) {
        double s[4];
        for (int c = 0; c < 4; c++)
            s[c] = Z[4 * k + c];
        if (k + 1 < n)
            for (int c = 0; c < 4; c++)
                s[c] -= B[5 * k + 3] * Z[4 * (k + 1) + c];
        if (k + 2 < n)
            for (int c = 0; c < 4; c++)
                s[c] -= B[5 * k + 4] * Z[4 * (k + 2) + c];
        for (int c = 0; c < 4; c++)
            Z[4 * k + c] = s[c] / B[5 * k + 2];
    }
}

static int invert4(double A[4][4], double R[4][4])
{
    double M[4][8];
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 8; j++)
            M[i][j] = j < 4 ? A[i][j] : (j - 4 == i);
    for (int c = 0; c < 4; c++) {
        int p = c;
        for (int r = c + 1; r < 4; r++)
            if (fabs(M[r][c]) > fabs(M[p][c]))
                p = r;
        if (fabs(M[p][c]) < 1e-300)
            return 0;
        for (int j = 0; j < 8; j++) {
            double t = M[c][j];
            M[c][j] = M[p][j];
            M[p][j] = t;
        }
        double d = M[c][c];
        for (int j = 0; j < 8; j++)
            M[c][j] /= d;
        for (int r = 0; r < 4; r++)
            if (r != c) {
                double f = M[r][c];
                for (int j = 0; j < 8; j++)
                    M[r][j] -= f * M[c][j];
            }
    }
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            R[i][j] = M[i][j + 4];
    return 1;
}

/* (I + tau A) with A's row [beta, -alpha - 4 beta, 2 alpha + 6 beta, ...] */
static int penta_factor(penta *P, size_t n, double d0, double d1, double d2)
{
    /* the buffers are kept between factorisations and grown when the contour grows */
    if (n > P->cap) {
        free(P->band);
        free(P->Z);
        P->band = malloc(5 * n * sizeof *P->band);
        P->Z = malloc(4 * n * sizeof *P->Z);
        P->cap = P->band && P->Z ? n : 0;
        if (!P->cap)
            return 0;
    }
    P->n = n;
    for (size_t i = 0; i < n; i++) {
        double *r = P->band + 5 * i;
        r[0] = i >= 2 ? d2 : 0;
        r[1] = i >= 1 ? d1 : 0;
        r[2] = d0;
        r[3] = i + 1 < n ? d1 : 0;
        r[4] = i + 2 < n ? d2 : 0;
    }
    double *B = P->band;
    for (size_t k = 0; k < n; k++) {
        double piv = B[5 * k + 2];
        if (fabs(piv) < 1e-12)
            return 0;
        for (size_t i = k + 1; i <= k + 2 && i < n; i++) {
            int o = (int)k - (int)i; /* -1 or -2 */
            double l = B[5 * i + 2 + o] / piv;
            B[5 * i + 2 + o] = l;
            for (size_t j = k + 1; j <= k + 2 && j < n; j++)
                B[5 * i + 2 + (int)j - (int)i] -= l * B[5 * k + 2 + (int)j - (int)k];
        }
    }
    /* wrap-around entries on rows/columns 0, 1, n-2, n-1 */
    memset(P->C, 0, sizeof P->C);
    P->C[0][2] = d2; /* (0, n-2) */
    P->C[0][3] = d1; /* (0, n-1) */
    P->C[1][3] = d2; /* (1, n-1) */
    P->C[2][0] = d2;
    P->C[3][0] = d1;
    P->C[3][1] = d2;
    const size_t idx[4] = {0, 1, n - 2, n - 1};
    memset(P->Z, 0, 4 * n * sizeof *P->Z);
    for (int c = 0; c < 4; c++)
        P->Z[4 * idx[c] + c] = 1;
    band_solve4(P, P->Z);
    double K[4][4];
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            double s = i == j;
            for (int k = 0; k < 4; k++)
                s += P->C[i][k] * P->Z[4 * idx[k] + j];
            K[i][j] = s;
        }
    return invert4(K, P->Kinv);
}

/* The cyclic system solved for two right-hand sides at once (the snake's x and y): the
 * band's LU, then the wrap-around's correction (Woodbury, with Z and Kinv), the same
 * operations on each side, in one loop, so that the two chains of dependent multiplies
 * and divisions overlap */
static void band_solve2(const penta *P, double *x, double *y)
{
    size_t n = P->n;
    const double *B = P->band;
    for (size_t i = 1; i < n; i++) {
        x[i] -= B[5 * i + 1] * x[i - 1];
        y[i] -= B[5 * i + 1] * y[i - 1];
        if (i >= 2) {
            x[i] -= B[5 * i + 0] * x[i - 2];
            y[i] -= B[5 * i + 0] * y[i - 2];
        }
    }
    for (size_t k = n; k-- > 0;) {
        double s = x[k], t = y[k];
        if (k + 1 < n) {
            s -= B[5 * k + 3] * x[k + 1];
            t -= B[5 * k + 3] * y[k + 1];
        }
        if (k + 2 < n) {
            s -= B[5 * k + 4] * x[k + 2];
            t -= B[5 * k + 4] * y[k + 2];
        }
        x[k] = s / B[5 * k + 2];
        y[k] = t / B[5 * k + 2];
    }
}

static void penta_solve2(const penta *P, double *x, double *y)
{
    size_t n = P->n;
    band_solve2(P, x, y);
    const size_t idx[4] = {0, 1, n - 2, n - 1};
    double wx[4], wy[4], qx[4], qy[4];
    for (int i = 0; i < 4; i++) {
        wx[i] = wy[i] = 0;
        for (int k = 0; k < 4; k++) {
            wx[i] += P->C[i][k] * x[idx[k]];
            wy[i] += P->C[i][k] * y[idx[k]];
        }
    }
    for (int i = 0; i < 4; i++) {
        qx[i] = qy[i] = 0;
        for (int k = 0; k < 4; k++) {
            qx[i] += P->Kinv[i][k] * wx[k];
            qy[i] += P->Kinv[i][k] * wy[k];
        }
    }
    for (size_t i = 0; i < n; i++) {
        const double *z = P->Z + 4 * i;
        x[i] -= z[0] * qx[0] + z[1] * qx[1] + z[2] * qx[2] + z[3] * qx[3];
        y[i] -= z[0] * qy[0] + z[1] * qy[1] + z[2] * qy[2] + z[3] * qy[3];
    }
}

static void penta_free(penta *P)
{
    free(P->band);
    free(P->Z);
    memset(P, 0, sizeof *P);
}

/* ---- helpers ---- */

/* bilinear weights and indices of (x, y) in p, clamped to its edges */
static void bilinear_at(const mc_plane *p, double x, double y, size_t i[4], float wt[4])
{
    if (x < 0) x = 0;
    if (y < 0) y = 0;
    if (x > p->w - 1) x = p->w - 1;
    if (y > p->h - 1) y = p->h - 1;
    int x0 = (int)x, y0 = (int)y;
    int x1 = x0 + 1 < p->w ? x0 + 1 : x0, y1 = y0 + 1 < p->h ? y0 + 1 : y0;
    float tx = (float)(x - x0), ty = (float)(y - y0);
    i[0] = (size_t)y0 * p->stride + x0;
    i[1] = (size_t)y0 * p->stride + x1;
    i[2] = (size_t)y1 * p->stride + x0;
    i[3] = (size_t)y1 * p->stride + x1;
    wt[0] = (1 - tx) * (1 - ty);
    wt[1] = tx * (1 - ty);
    wt[2] = (1 - tx) * ty;
    wt[3] = tx * ty;
}

/* planes of the same size and stride share bilinear weights and indices */
static int same_grid(const mc_plane *a, const mc_plane *b)
{
    return a->w == b->w && a->h == b->h && a->stride == b->stride;
}

/* the planes p[0..k) at (x, y), bilinear, clamped to the first's edges: one set of
 * weights for all (the planes on one grid, same_grid) */
static void sample_k(const mc_plane *const *p, int k, double x, double y, float *out)
{
    size_t i[4];
    float wt[4];
    bilinear_at(p[0], x, y, i, wt);
    for (int c = 0; c < k; c++) {
        const float *d = p[c]->data;
        out[c] = wt[0] * d[i[0]] + wt[1] * d[i[1]] + wt[2] * d[i[2]] + wt[3] * d[i[3]];
    }
}

/* the plane p at (x, y), bilinear, clamped to its edges */
static float sample(const mc_plane *p, double x, double y)
{
    float v;
    sample_k(&p, 1, x, y, &v);
    return v;
}

/* n^T T n at (x, y), bilinear: the three planes of t share one set of weights */
static float sample_across(const mc_plane *t, double x, double y, float wxx, float wyy, float wxy)
{
    size_t i[4];
    float wt[4];
    bilinear_at(&t[0], x, y, i, wt);
    const float wk[3] = {wxx, wyy, wxy};
    float r = 0;
    for (int k = 0; k < 3; k++) {
        const float *d = t[k].data;
        r += wk[k] * (wt[0] * d[i[0]] + wt[1] * d[i[1]] + wt[2] * d[i[2]] + wt[3] * d[i[3]]);
    }
    return r;
}

mc_status mc_polygon_resample(const double *xy, size_t n, double spacing, double *out, size_t cap, size_t *count)
{
    if (!xy || n < 3 || !(spacing > 0) || !count)
        return MC_ERR_INVALID_ARG;
    double P = 0;
    for (size_t i = 0; i < n; i++) {
        size_t j = (i + 1) % n;
        P += hypot(xy[2 * j] - xy[2 * i], xy[2 * j + 1] - xy[2 * i + 1]);
    }
    size_t m = (size_t)floor(P / spacing + 0.5);
    if (m < 8)
        m = 8;
    *count = m;
    if (!out)
        return MC_OK;
    if (m > cap)
        return MC_ERR_RANGE;
    double step = P / (double)m, acc = 0;
    size_t seg = 0;
    double seg_len = hypot(xy[2] - xy[0], xy[3] - xy[1]);
    for (size_t k = 0; k < m; k++) {
        double target = k * step;
        while (acc + seg_len < target && seg < n - 1) {
            acc += seg_len;
            seg++;
            size_t j = (seg + 1) % n;
            seg_len = hypot(xy[2 * j] - xy[2 * seg], xy[2 * j + 1] - xy[2 * seg + 1]);
        }
        size_t j = (seg + 1) % n;
        double t = seg_len > 0 ? (target - acc) / seg_len : 0;
        if (t > 1) t = 1;
        out[2 * k] = xy[2 * seg] + t * (xy[2 * j] - xy[2 * seg]);
        out[2 * k + 1] = xy[2 * seg + 1] + t * (xy[2 * j + 1] - xy[2 * seg + 1]);
    }
    return MC_OK;
}

/* The largest of a[x]^2 + b[x]^2 over w cells (eight running maxima: a plain loop) */
MC_VEC static float square_max(const float *a, const float *b, int w)
{
    float m[8] = {0, 0, 0, 0, 0, 0, 0, 0}, r = 0;
    int x = 0;
    for (; x + 8 <= w; x += 8)
        for (int k = 0; k < 8; k++) {
            const float q = a[x + k] * a[x + k] + b[x + k] * b[x + k];
            m[k] = q > m[k] ? q : m[k];
        }
    for (; x < w; x++) {
        const float q = a[x] * a[x] + b[x] * b[x];
        r = q > r ? q : r;
    }
    for (int k = 0; k < 8; k++)
        r = m[k] > r ? m[k] : r;
    return r;
}

/* The histogram bins of the magnitudes of (a, b), w of them, against the largest mmax */
MC_VEC static void magnitude_bins(const float *a, const float *b, int w, float mmax, int bins, int *bin)
{
    for (int x = 0; x < w; x++)
        bin[x] = (int)(sqrtf(a[x] * a[x] + b[x] * b[x]) / mmax * (bins - 1));
}

mc_status mc_snake_run(const mc_plane *u, const mc_plane *v, const mc_snake_params *prm, double *xy, size_t cap,
                       size_t *count, mc_snake_result *res)
{
    if (!u || !v || !xy || !count || *count < 8 || u->w != v->w || u->h != v->h)
        return MC_ERR_INVALID_ARG;
    mc_snake_params p;
    memset(&p, 0, sizeof p);
    if (prm)
        p = *prm;
    if (p.alpha <= 0) p.alpha = 0.03;
    if (p.beta == 0) p.beta = 0.01;
    if (p.beta < 0) p.beta = 0;
    if (p.step <= 0) p.step = 1.0;
    if (p.force <= 0) p.force = 0.8;
    if (p.spacing_px <= 0) p.spacing_px = 2.0;
    if (p.max_iterations <= 0) p.max_iterations = 300;
    const double confine_px = p.confine_px > 0 ? p.confine_px : 2;
    const mc_plane *const grid[3] = {u, v, p.confine}; /* the field (and the confinement) on one grid */
    const int shared = same_grid(u, v) && (!p.confine || same_grid(u, p.confine));
    if (p.confine && (p.confine->w != u->w || p.confine->h != u->h))
        return MC_ERR_INVALID_ARG;
    if (p.tol_px <= 0) p.tol_px = 0.02;
    size_t n = *count;
    double *X = malloc(cap * sizeof *X), *Y = malloc(cap * sizeof *Y), *tmp = malloc(2 * cap * sizeof *tmp),
           *prev = malloc(2 * cap * sizeof *prev);
    if (!X || !Y || !tmp || !prev) {
        free(X); free(Y); free(tmp); free(prev);
        return MC_ERR_NOMEM;
    }
    mc_status st = mc_polygon_resample(xy, n, p.spacing_px, tmp, cap, &n);
    if (st) {
        free(X); free(Y); free(tmp); free(prev);
        return st;
    }
    /* the force is the field scaled by a robust maximum of its magnitude (the 99th
     * percentile), clipped to unit length: strong at edges, fading away from them, so a
     * contour that starts near the boundary is held by it and not by distant edges */
    double fscale;
    {
        enum { BINS = 1024 };
        size_t hist[BINS] = {0}, tot = 0;
        /* the largest magnitude is the root of the largest square (sqrtf is monotone) */
        float qmax = 0;
#pragma omp parallel for schedule(static) reduction(max : qmax)
        for (int y = 0; y < u->h; y++) {
            const float q = square_max(u->data + (size_t)y * u->stride, v->data + (size_t)y * v->stride, u->w);
            qmax = q > qmax ? q : qmax;
        }
        const float mmax = sqrtf(qmax);
        /* (each thread's histogram of its rows, then their sum: the same counts; a row's
         * bins in a plain loop, in chunks, then counted into four histograms in turn, so
         * that a run of cells in one bin does not wait on each count) */
        if (mmax > 0)
#pragma omp parallel
        {
            enum { CHUNK = 256 };
            unsigned four[4][BINS];
            int bin[CHUNK];
            memset(four, 0, sizeof four);
#pragma omp for schedule(static) nowait
            for (int y = 0; y < u->h; y++)
                for (int x0 = 0; x0 < u->w; x0 += CHUNK) {
                    const int c = u->w - x0 < CHUNK ? u->w - x0 : CHUNK;
                    magnitude_bins(u->data + (size_t)y * u->stride + x0, v->data + (size_t)y * v->stride + x0, c, mmax,
                                   BINS, bin);
                    int x = 0;
                    for (; x + 4 <= c; x += 4) {
                        four[0][bin[x]]++;
                        four[1][bin[x + 1]]++;
                        four[2][bin[x + 2]]++;
                        four[3][bin[x + 3]]++;
                    }
                    for (; x < c; x++)
                        four[0][bin[x]]++;
                }
#pragma omp critical(mc_snake_hist)
            for (int k = 0; k < BINS; k++)
                hist[k] += (size_t)four[0][k] + four[1][k] + four[2][k] + four[3][k];
        }
        tot = mmax > 0 ? (size_t)u->w * (size_t)u->h : 0; /* every cell went into a bin */
        size_t acc = 0;
        int k = 0;
        for (; k < BINS && acc < 0.99 * tot; k++)
            acc += hist[k];
        double p99 = mmax * (double)k / (BINS - 1);
        fscale = p99 > 0 ? 1.0 / p99 : 0;
    }
    double tau = p.step;
    double d0 = 1 + tau * (2 * p.alpha + 6 * p.beta), d1 = -tau * (p.alpha + 4 * p.beta), d2 = tau * p.beta;
    penta P;
    memset(&P, 0, sizeof P);
    int it = 0, converged = 0;
    double mean = 0;
    while (it < p.max_iterations && !converged) {
        /* a block of 10 steps on a fixed sampling, then the net move and a resample */
        for (size_t i = 0; i < n; i++) {
            X[i] = tmp[2 * i];
            Y[i] = tmp[2 * i + 1];
        }
        memcpy(prev, tmp, 2 * n * sizeof *tmp);
        /* (the system depends on n alone: factored again only when the count changes) */
        if (P.n != n && !penta_factor(&P, n, d0, d1, d2)) {
            st = MC_ERR_NUMERIC;
            break;
        }
        double orient = mc__polygon_area(tmp, n) > 0 ? 1 : -1;
        for (int k = 0; k < 10 && it < p.max_iterations; k++, it++) {
            double taper = 1.0 - 0.85 * (double)it / p.max_iterations;
            /* without a balloon each point's step reads only its own position: the
             * points in parallel (the balloon reads its neighbours' new ones) */
#pragma omp parallel for schedule(static) if (p.balloon == 0 && n > 512)
            for (size_t i = 0; i < n; i++) {
                float at[3];
                if (shared)
                    sample_k(grid, p.confine ? 3 : 2, X[i], Y[i], at);
                else {
                    at[0] = sample(u, X[i], Y[i]);
                    at[1] = sample(v, X[i], Y[i]);
                    at[2] = p.confine ? sample(p.confine, X[i], Y[i]) : 0;
                }
                double fu = at[0] * fscale, fv = at[1] * fscale;
                double m = sqrt(fu * fu + fv * fv);
                if (m > 1) {
                    fu /= m;
                    fv /= m;
                }
                if (p.confine) {
                    double sd = at[2];
                    if (fabs(sd) > confine_px) {
                        double gx = sample(p.confine, X[i] + 1, Y[i]) - sample(p.confine, X[i] - 1, Y[i]);
                        double gy = sample(p.confine, X[i], Y[i] + 1) - sample(p.confine, X[i], Y[i] - 1);
                        double gl = hypot(gx, gy);
                        if (gl > 1e-9) {
                            double sg = sd > 0 ? -1 : 1;
                            fu = sg * gx / gl;
                            fv = sg * gy / gl;
                        }
                    }
                }
                double fx = p.force * taper * fu, fy = p.force * taper * fv;
                if (p.balloon != 0) {
                    size_t a = (i + n - 1) % n, b = (i + 1) % n;
                    double tx = X[b] - X[a], ty = Y[b] - Y[a], tl = hypot(tx, ty) + 1e-12;
                    fx += p.balloon * orient * ty / tl; /* outward for either orientation */
                    fy -= p.balloon * orient * tx / tl;
                }
                X[i] += tau * fx;
                Y[i] += tau * fy;
            }
            penta_solve2(&P, X, Y);
            for (size_t i = 0; i < n; i++) { /* stay inside the field */
                if (X[i] < 0) X[i] = 0;
                if (Y[i] < 0) Y[i] = 0;
                if (X[i] > u->w - 1) X[i] = u->w - 1;
                if (Y[i] > u->h - 1) Y[i] = u->h - 1;
            }
        }
        double sum = 0;
        for (size_t i = 0; i < n; i++)
            sum += hypot(X[i] - prev[2 * i], Y[i] - prev[2 * i + 1]);
        mean = sum / n / 10;
        if (mean < p.tol_px)
            converged = 1;
        for (size_t i = 0; i < n; i++) {
            prev[2 * i] = X[i];
            prev[2 * i + 1] = Y[i];
        }
        st = mc_polygon_resample(prev, n, p.spacing_px, tmp, cap, &n);
        if (st)
            break;
    }
    penta_free(&P);
    if (!st) {
        if (n > cap)
            st = MC_ERR_RANGE;
        else {
            memcpy(xy, tmp, 2 * n * sizeof *tmp);
            *count = n;
        }
    }
    if (res) {
        res->iterations = it;
        res->converged = converged;
        res->mean_move = mean;
    }
    free(X); free(Y); free(tmp); free(prev);
    return st;
}

/* The ridge a point's profile (2 ns + 1 samples, the point at ns; best its maximum, at
 * bk, and mean its mean) moves to: the nearest strong ridge, not the strongest (a
 * highlight band's edge a few pixels inside must not win over a weaker outline right
 * here); with up (the outer polish, the point facing up; osg the outward side) the
 * outermost ridge of 0.3 of the strongest first. Returns its sample offset from ns. */
static int ridge_pick(const float *prof, int ns, double best, double mean, int bk, int up, int osg)
{
    int found = 0;
    if (up) /* facing up: the outermost ridge of 0.3 of the strongest */
        for (int k = ns - 1; k >= 1 && !found; k--) {
            int q = osg * k + ns;
            if (q < 1 || q > 2 * ns - 1)
                continue;
            if (prof[q] >= prof[q - 1] && prof[q] >= prof[q + 1] && prof[q] >= 0.3 * best) {
                /* the top of its hill: inwards until the profile falls below half of the
                 * hill's highest so far (a bump on a peak's outer flank climbs to the peak) */
                int top = q;
                for (int r = q - osg; r >= 0 && r <= 2 * ns; r -= osg) {
                    if (prof[r] > prof[top])
                        top = r;
                    else if (prof[r] < 0.5 * prof[top])
                        break;
                }
                if (top < 1 || top > 2 * ns - 1)
                    continue;
                bk = top - ns;
                found = 1;
            }
        }
    for (int k = 0; k < ns && !found; k++)
        for (int sg = -1; sg <= 1 && !found; sg += 2) {
            int q = sg * k + ns;
            if (q < 1 || q > 2 * ns - 1)
                continue;
            if (prof[q] >= prof[q - 1] && prof[q] >= prof[q + 1] && prof[q] >= 0.5 * best && prof[q] > 1.5 * mean) {
                bk = q - ns;
                found = 1;
            }
        }
    return bk;
}

/* the parabola through the ridge's three samples: the point's offset (step px per
 * sample) into *off; 0 where the ridge is the profile's end */
static int ridge_offset(const float *prof, int ns, int bk, double step, double *off)
{
    if (bk == -ns || bk == ns)
        return 0;
    double l = prof[bk + ns - 1], c = prof[bk + ns], r = prof[bk + ns + 1];
    double den = l - 2 * c + r, t = den < 0 ? 0.5 * (l - r) / den : 0;
    if (t > 0.5)
        t = 0.5;
    if (t < -0.5)
        t = -0.5;
    *off = (bk + t) * step;
    return 1;
}

/* the offsets (off, ok per point) through a 7-point median (a noisy pixel, or two or
 * three points caught on a highlight band's edge, cannot pull the contour away), each
 * point of xy moved by it along its normal into out (n points, not xy); med: n doubles */
static void apply_offsets(const double *xy, size_t n, const double *off, const unsigned char *ok, double *med,
                          double *out)
{
#pragma omp parallel for schedule(static) if (n > 256)
    for (size_t i = 0; i < n; i++) {
        double w[9];
        int m = 0;
        for (int d = -3; d <= 3; d++) {
            size_t j = (i + n + (size_t)(d + (int)n)) % n;
            if (ok[j])
                w[m++] = off[j];
        }
        if (m < 3) { /* a point without a ridge of its own moves with its neighbours */
            med[i] = 0;
            continue;
        }
        for (int a = 1; a < m; a++)
            for (int b = a; b > 0 && w[b - 1] > w[b]; b--) {
                double t = w[b];
                w[b] = w[b - 1];
                w[b - 1] = t;
            }
        med[i] = w[m / 2];
    }
#pragma omp parallel for schedule(static) if (n > 256)
    for (size_t i = 0; i < n; i++) {
        size_t a = (i + n - 1) % n, b = (i + 1) % n;
        double tx = xy[2 * b] - xy[2 * a], ty = xy[2 * b + 1] - xy[2 * a + 1], tl = hypot(tx, ty);
        double nx = tl > 0 ? ty / tl : 0, ny = tl > 0 ? -tx / tl : 0;
        out[2 * i] = xy[2 * i] + med[i] * nx;
        out[2 * i + 1] = xy[2 * i + 1] + med[i] * ny;
    }
}

/* One polish pass of xy (in place): the inner polish (outer 0), the outer one (1), or,
 * with outer2 (n points, not xy), both from the same points, each point's profile
 * sampled once: the inner result into xy, the outer one into outer2. */
static mc_status polish(const mc_plane *e, const mc_plane *t, double *xy, size_t n, double reach, int outer,
                        double *outer2)
{
    if ((!e && !t) || !xy || n < 5 || !(reach > 0))
        return MC_ERR_INVALID_ARG;
    const int pair = outer2 != NULL, nr = pair ? 2 : 1;
    double *off = malloc(2 * n * sizeof *off), *med = malloc(n * sizeof *med), *nxy = malloc(2 * n * sizeof *nxy);
    unsigned char *ok = malloc(2 * n);
    if (!off || !med || !ok || !nxy) {
        free(off);
        free(med);
        free(ok);
        free(nxy);
        return MC_ERR_NOMEM;
    }
    const double step = 0.25;
    int ns = (int)(reach / step);
    if (ns > 128) /* the profile's room */
        ns = 128;
    const int osg = (outer || pair) && mc__polygon_area(xy, n) > 0 ? 1 : -1; /* which side of each point is out */
    /* each point's profile on its own (the points in parallel; they only read xy); with
     * a pair, the outer reading's offsets from n on */
#pragma omp parallel for schedule(static) if (n > 256)
    for (size_t i = 0; i < n; i++) {
        size_t a = (i + n - 1) % n, b = (i + 1) % n;
        double tx = xy[2 * b] - xy[2 * a], ty = xy[2 * b + 1] - xy[2 * a + 1], tl = hypot(tx, ty);
        off[i] = off[n + i] = 0;
        ok[i] = ok[n + i] = 0;
        if (tl <= 0)
            continue;
        double nx = ty / tl, ny = -tx / tl;
        double best = -1, mean = 0;
        int bk = 0;
        float prof[257];
        for (int k = -ns; k <= ns; k++) {
            double px = xy[2 * i] + k * step * nx, py = xy[2 * i + 1] + k * step * ny;
            float s = e ? sample(e, px, py) : sample_across(t, px, py, (float)(nx * nx), (float)(ny * ny), (float)(2 * nx * ny));
            prof[k + ns] = s;
            mean += s;
            if (s > best) {
                best = s;
                bk = k;
            }
        }
        mean /= 2 * ns + 1;
        if (!(best > 1.5 * mean) || best <= 0)
            continue;
        const int up = osg * ny < -0.5;
        for (int r = 0; r < nr; r++) {
            const int ro = pair ? r : outer; /* this reading's rule */
            int bi = ridge_pick(prof, ns, best, mean, bk, ro && up, osg);
            ok[(size_t)r * n + i] = (unsigned char)ridge_offset(prof, ns, bi, step, &off[(size_t)r * n + i]);
        }
    }
    if (pair)
        apply_offsets(xy, n, off + n, ok + n, med, outer2);
    apply_offsets(xy, n, off, ok, med, nxy);
    memcpy(xy, nxy, 2 * n * sizeof *nxy);
    free(nxy); free(off); free(med); free(ok);
    return MC_OK;
}

mc_status mc_contour_polish(const mc_plane *e, double *xy, size_t n, double reach)
{
    return e ? polish(e, NULL, xy, n, reach, 0, NULL) : MC_ERR_INVALID_ARG;
}

static int tensor_ok(const mc_plane t[3])
{
    return t && t[0].data && t[1].data && t[2].data && t[1].w == t[0].w && t[2].w == t[0].w && t[1].h == t[0].h &&
           t[2].h == t[0].h && t[1].stride == t[0].stride && t[2].stride == t[0].stride;
}

mc_status mc_contour_polish_tensor(const mc_plane t[3], double *xy, size_t n, double reach)
{
    return tensor_ok(t) ? polish(NULL, t, xy, n, reach, 0, NULL) : MC_ERR_INVALID_ARG;
}

mc_status mc_contour_polish_outer(const mc_plane t[3], double *xy, size_t n, double reach)
{
    return tensor_ok(t) ? polish(NULL, t, xy, n, reach, 1, NULL) : MC_ERR_INVALID_ARG;
}

mc_status mc_contour_polish_pair(const mc_plane t[3], double *xy, size_t n, double reach, double *outer)
{
    return tensor_ok(t) && outer && outer != xy ? polish(NULL, t, xy, n, reach, 0, outer) : MC_ERR_INVALID_ARG;
}
