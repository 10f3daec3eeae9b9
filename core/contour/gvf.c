/* Gradient vector flow (Xu & Prince, "Snakes, shapes, and gradient vector flow", IEEE
 * TIP 1998): the published explicit iteration as the reference, and a multigrid
 * solver of the linear system that iteration converges to.
 * Depends on mc/contour.h and libm. */
#include "mc/contour.h"
#include "vec.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* a level of this many cells or more runs its sweeps on every thread: at 8k cells a
 * sweep is some 10 us of work, still well over the team's start (level 1 of a 640x360
 * frame, 57 600 cells, ran on one thread with a threshold of 60 000: 1 ms more) */
#define MC_GVF_PAR_CELLS 8192

/* the mirrored index of Xu and Prince's BoundMirrorExpand: ghost -1 is pixel 1 */
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC optimize("O3")
#endif
static inline int mir(int i, int n)
{
    if (n == 1)
        return 0;
    return i < 0 ? 1 : i >= n ? n - 2 : i;
}

mc_status mc_gvf_reference(mc_plane *f, double mu, int iterations, double tol, mc_plane *u, mc_plane *v,
                           int *done)
{
    if (!f || !u || !v || !f->data || f->w < 2 || f->h < 2 || u->w != f->w || u->h != f->h || v->w != f->w ||
        v->h != f->h || !(mu > 0) || iterations < 0)
        return MC_ERR_INVALID_ARG;
    int w = f->w, h = f->h;
    size_t n = (size_t)w * h;
    mc_plane_normalize(f);
    double *fx = malloc(n * sizeof *fx), *fy = malloc(n * sizeof *fy), *b = malloc(n * sizeof *b);
    double *U = malloc(n * sizeof *U), *V = malloc(n * sizeof *V), *U2 = malloc(n * sizeof *U2),
           *V2 = malloc(n * sizeof *V2);
    if (!fx || !fy || !b || !U || !V || !U2 || !V2) {
        free(fx); free(fy); free(b); free(U); free(V); free(U2); free(V2);
        return MC_ERR_NOMEM;
    }
#define F(x, y) ((double)f->data[(size_t)(y) * f->stride + (size_t)(x)])
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            size_t k = (size_t)y * w + x;
            fx[k] = 0.5 * (F(mir(x + 1, w), y) - F(mir(x - 1, w), y));
            fy[k] = 0.5 * (F(x, mir(y + 1, h)) - F(x, mir(y - 1, h)));
            b[k] = fx[k] * fx[k] + fy[k] * fy[k];
            U[k] = fx[k];
            V[k] = fy[k];
        }
#undef F
    int it = 0;
    for (; it < iterations; it++) {
        double change = 0;
#pragma omp parallel for schedule(static) reduction(max : change)
        for (int y = 0; y < h; y++) {
            const int ym = mir(y - 1, h), yp = mir(y + 1, h);
            for (int x = 0; x < w; x++) {
                const int xm = mir(x - 1, w), xp = mir(x + 1, w);
                size_t k = (size_t)y * w + x;
                double lu = U[(size_t)y * w + xp] + U[(size_t)y * w + xm] + U[(size_t)yp * w + x] + U[(size_t)ym * w + x] - 4 * U[k];
                double lv = V[(size_t)y * w + xp] + V[(size_t)y * w + xm] + V[(size_t)yp * w + x] + V[(size_t)ym * w + x] - 4 * V[k];
                double nu = U[k] + mu * lu - b[k] * (U[k] - fx[k]);
                double nv = V[k] + mu * lv - b[k] * (V[k] - fy[k]);
                double d = fmax(fabs(nu - U[k]), fabs(nv - V[k]));
                if (d > change)
                    change = d;
                U2[k] = nu;
                V2[k] = nv;
            }
        }
        double *t = U; U = U2; U2 = t;
        t = V; V = V2; V2 = t;
        if (tol > 0 && change < tol) {
            it++;
            break;
        }
    }
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            u->data[(size_t)y * u->stride + x] = (float)U[(size_t)y * w + x];
            v->data[(size_t)y * v->stride + x] = (float)V[(size_t)y * w + x];
        }
    if (done)
        *done = it;
    free(fx); free(fy); free(b); free(U); free(V); free(U2); free(V2);
    return MC_OK;
}

/* ---- multigrid ---- */

typedef struct level {
    int w, h;
    double mu;
    float *u, *v, *ru, *rv, *b, *eu, *ev; /* solution, right-hand sides, coefficient, residuals */
    float *id;                            /* 1 / (b + 4 mu) */
    int *xa, *xb;                         /* prolongation from the next coarser level: */
    float *tx;                            /* columns and weights, computed once */
} level;

#define MAX_LEVELS 16

static size_t plane_floats(int w, int h) { return ((size_t)w * (size_t)h + 15) & ~(size_t)15; }

size_t mc_gvf_scratch_size(int w, int h)
{
    size_t total = 0;
    int lw = w, lh = h;
    for (int l = 0; l < MAX_LEVELS; l++) {
        total += 8 * plane_floats(lw, lh) + 3 * (((size_t)lw + 15) & ~(size_t)15);
        if (lw <= 4 || lh <= 4)
            break;
        lw = (lw + 1) / 2;
        lh = (lh + 1) / 2;
    }
    return total + 64;
}

/* red-black Gauss-Seidel on (b + 4 mu) x - mu sum(nbrs) = r, both components, with the
 * reciprocal diagonal precomputed; the border columns take the mirrored neighbours, the
 * interior runs without lookups */
static inline void gs_point(float *u, float *v, const float *un, const float *us, const float *vn, const float *vs,
                            const float *id, const float *ru, const float *rv, int x, int xm, int xp, float mu)
{
    u[x] = (ru[x] + mu * (u[xm] + u[xp] + un[x] + us[x])) * id[x];
    v[x] = (rv[x] + mu * (v[xm] + v[xp] + vn[x] + vs[x])) * id[x];
}

/* weighted Jacobi (omega 0.8) into the residual planes, swapped back: contiguous rows
 * the compiler vectorises, for the large levels */
#define OMEGA 0.8f
MC_VEC static void jacobi_row(const float *restrict u, const float *restrict un, const float *restrict us,
                       const float *restrict r, const float *restrict id, float *restrict o, int w, float mu)
{
    o[0] = (1 - OMEGA) * u[0] + OMEGA * (r[0] + mu * (2 * u[1] + un[0] + us[0])) * id[0];
    for (int x = 1; x < w - 1; x++)
        o[x] = (1 - OMEGA) * u[x] + OMEGA * (r[x] + mu * (u[x - 1] + u[x + 1] + un[x] + us[x])) * id[x];
    o[w - 1] = (1 - OMEGA) * u[w - 1] + OMEGA * (r[w - 1] + mu * (2 * u[w - 2] + un[w - 1] + us[w - 1])) * id[w - 1];
}

static inline void jacobi_rows(const level *L, int y)
{
    const int w = L->w, h = L->h, ym = mir(y - 1, h), yp = mir(y + 1, h);
    const float mu = (float)L->mu;
    size_t o = (size_t)y * w;
    jacobi_row(L->u + o, L->u + (size_t)ym * w, L->u + (size_t)yp * w, L->ru + o, L->id + o, L->eu + o, w, mu);
    jacobi_row(L->v + o, L->v + (size_t)ym * w, L->v + (size_t)yp * w, L->rv + o, L->id + o, L->ev + o, w, mu);
}

/* (each loop over a level's rows has a plain serial twin: a parallel region costs a
 * microsecond or more even when its if clause keeps it on one thread, and the coarse
 * levels' sweeps are that short; the coarsest one's 60 sweeps took 0.15 ms a cycle) */
static void smooth_jacobi(level *L, int sweeps)
{
    const int w = L->w, h = L->h;
    for (int s = 0; s < sweeps; s++) {
        if ((size_t)w * h > MC_GVF_PAR_CELLS) {
#pragma omp parallel for schedule(static)
            for (int y = 0; y < h; y++)
                jacobi_rows(L, y);
        } else
            for (int y = 0; y < h; y++)
                jacobi_rows(L, y);
        float *t = L->u;
        L->u = L->eu;
        L->eu = t;
        t = L->v;
        L->v = L->ev;
        L->ev = t;
    }
}

/* Jacobi (3 sweeps for 2 of Gauss-Seidel) on levels of over 16k cells, red-black Gauss-
 * Seidel below, where it is cheap and a much better near-solver for the coarse grids */
static void smooth_gs(level *L, int sweeps);
static void smooth(level *L, int sweeps)
{
    if ((size_t)L->w * L->h > 16384 && L->w >= 4)
        smooth_jacobi(L, sweeps + sweeps / 2);
    else
        smooth_gs(L, sweeps);
}

static inline void gs_row(const level *L, int colour, int y)
{
    const int w = L->w, h = L->h, ym = mir(y - 1, h), yp = mir(y + 1, h);
    const float mu = (float)L->mu;
    float *u = L->u + (size_t)y * w, *v = L->v + (size_t)y * w;
    const float *un = L->u + (size_t)ym * w, *us = L->u + (size_t)yp * w;
    const float *vn = L->v + (size_t)ym * w, *vs = L->v + (size_t)yp * w;
    const float *id = L->id + (size_t)y * w, *ru = L->ru + (size_t)y * w, *rv = L->rv + (size_t)y * w;
    int x = (y + colour) & 1;
    if (x == 0) {
        gs_point(u, v, un, us, vn, vs, id, ru, rv, 0, mir(-1, w), mir(1, w), mu);
        x = 2;
    }
    for (; x < w - 1; x += 2)
        gs_point(u, v, un, us, vn, vs, id, ru, rv, x, x - 1, x + 1, mu);
    if (x == w - 1)
        gs_point(u, v, un, us, vn, vs, id, ru, rv, x, mir(x - 1, w), mir(x + 1, w), mu);
}

static void smooth_gs(level *L, int sweeps)
{
    const int w = L->w, h = L->h;
    for (int s = 0; s < sweeps; s++)
        for (int colour = 0; colour < 2; colour++) {
            if ((size_t)w * h > MC_GVF_PAR_CELLS) {
#pragma omp parallel for schedule(static)
                for (int y = 0; y < h; y++)
                    gs_row(L, colour, y);
            } else
                for (int y = 0; y < h; y++)
                    gs_row(L, colour, y);
        }
}

/* one row's interior residual, r - (b + 4 mu) u + mu (sum of the 4 neighbours), with
 * restrict pointers so that it vectorises */
MC_VEC static void residual_row(const float *restrict u, const float *restrict un, const float *restrict us,
                         const float *restrict b, const float *restrict r, float *restrict e, int w, float mu)
{
    for (int x = 1; x < w - 1; x++)
        e[x] = r[x] - (b[x] + 4 * mu) * u[x] + mu * (u[x - 1] + u[x + 1] + un[x] + us[x]);
}

/* residuals into eu, ev; with want_max, returns max |r| / diagonal (the change one
 * Jacobi sweep would make), else 0 */
static inline float residual_rows(const level *L, int y, int want_max)
{
    const int w = L->w, h = L->h;
    const float mu = (float)L->mu;
    const int ym = mir(y - 1, h), yp = mir(y + 1, h);
    const size_t o = (size_t)y * w;
    const float *u = L->u + o, *un = L->u + (size_t)ym * w, *us = L->u + (size_t)yp * w;
    const float *v = L->v + o, *vn = L->v + (size_t)ym * w, *vs = L->v + (size_t)yp * w;
    const float *b = L->b + o, *ru = L->ru + o, *rv = L->rv + o, *id = L->id + o;
    float *eu = L->eu + o, *ev = L->ev + o;
    float rowmax = 0;
    /* the two border columns with their mirrored neighbours, then the interior as
     * one straight loop the compiler vectorises */
    for (int e = 0; e < 2; e++) {
        int x = e ? w - 1 : 0, xm = x > 0 ? x - 1 : mir(-1, w), xp = x + 1 < w ? x + 1 : mir(w, w);
        float d = b[x] + 4 * mu;
        float a = ru[x] - d * u[x] + mu * (u[xm] + u[xp] + un[x] + us[x]);
        float c = rv[x] - d * v[x] + mu * (v[xm] + v[xp] + vn[x] + vs[x]);
        eu[x] = a;
        ev[x] = c;
        float q = fmaxf(fabsf(a), fabsf(c)) * id[x];
        rowmax = q > rowmax ? q : rowmax;
    }
    residual_row(u, un, us, b, ru, eu, w, mu);
    residual_row(v, vn, vs, b, rv, ev, w, mu);
    if (want_max) {
        /* the largest |r| / diagonal of the row: non-negative floats order as their
         * bit patterns do, and an integer max vectorises where a float one would not */
        int32_t best = 0;
        for (int x = 1; x < w - 1; x++) {
            float qa = fabsf(eu[x]) * id[x], qc = fabsf(ev[x]) * id[x];
            int32_t ia, ic;
            memcpy(&ia, &qa, sizeof ia);
            memcpy(&ic, &qc, sizeof ic);
            int32_t m = ia > ic ? ia : ic;
            best = m > best ? m : best;
        }
        float fb;
        memcpy(&fb, &best, sizeof fb);
        rowmax = fb > rowmax ? fb : rowmax;
    }
    return rowmax;
}

static double residual(level *L, int want_max)
{
    double worst = 0;
    if ((size_t)L->w * L->h > MC_GVF_PAR_CELLS) {
#pragma omp parallel for schedule(static) reduction(max : worst)
        for (int y = 0; y < L->h; y++) {
            float rowmax = residual_rows(L, y, want_max);
            if (want_max && rowmax > worst)
                worst = rowmax;
        }
    } else
        for (int y = 0; y < L->h; y++) {
            float rowmax = residual_rows(L, y, want_max);
            if (want_max && rowmax > worst)
                worst = rowmax;
        }
    return worst;
}

/* average of the (up to) four fine cells under each coarse cell */
static inline void restrict_row(const float *fine, int fw, int fh, float *coarse, int cw, int Y)
{
    const float *r0 = fine + (size_t)(2 * Y) * fw;
    float *out = coarse + (size_t)Y * cw;
    int full = fw / 2; /* coarse cells with two fine columns */
    if (2 * Y + 1 < fh) {
        const float *r1 = r0 + fw;
        for (int X = 0; X < full; X++)
            out[X] = (r0[2 * X] + r0[2 * X + 1] + r1[2 * X] + r1[2 * X + 1]) / 4;
        if (full < cw)
            out[full] = (r0[2 * full] + r1[2 * full]) / 2;
    } else {
        for (int X = 0; X < full; X++)
            out[X] = (r0[2 * X] + r0[2 * X + 1]) / 2;
        if (full < cw)
            out[full] = r0[2 * full];
    }
}

static void restrict_to(const float *fine, int fw, int fh, float *coarse, int cw, int ch)
{
    if ((size_t)cw * ch > MC_GVF_PAR_CELLS) {
#pragma omp parallel for schedule(static)
        for (int Y = 0; Y < ch; Y++)
            restrict_row(fine, fw, fh, coarse, cw, Y);
    } else
        for (int Y = 0; Y < ch; Y++)
            restrict_row(fine, fw, fh, coarse, cw, Y);
}

/* bilinear interpolation of a cell-centred coarse plane, added to the fine one: fine
 * cell 2X takes 1/4 of coarse X-1 and 3/4 of X, cell 2X+1 3/4 of X and 1/4 of X+1 (the
 * border clamped); index and weight tables per column keep the inner loop plain */
static void prolong_tables(level *L, int cw)
{
    for (int x = 0; x < L->w; x++) {
        int X = x >> 1, lo = (x & 1) ? X : X - 1;
        L->xa[x] = lo < 0 ? 0 : lo >= cw ? cw - 1 : lo;
        L->xb[x] = lo + 1 >= cw ? cw - 1 : lo + 1 < 0 ? 0 : lo + 1;
        L->tx[x] = (x & 1) ? 0.25f : 0.75f;
    }
}

static inline void prolong_row(const level *L, const float *coarse, int cw, int ch, float *fine, int fw, int y)
{
    const int *xa = L->xa, *xb = L->xb;
    const float *tx = L->tx;
    int Y = y >> 1, lo = (y & 1) ? Y : Y - 1;
    float ty = (y & 1) ? 0.25f : 0.75f;
    int ya = lo < 0 ? 0 : lo >= ch ? ch - 1 : lo, yb = lo + 1 >= ch ? ch - 1 : lo + 1 < 0 ? 0 : lo + 1;
    const float *ra = coarse + (size_t)ya * cw, *rb = coarse + (size_t)yb * cw;
    float *out = fine + (size_t)y * fw;
    /* the inner columns in pairs (2X takes X-1 and X, 2X+1 takes X and X+1: the
     * tables' values there), as a plain loop; the border columns by the tables */
    int inner_end = cw >= 3 ? 2 * (cw - 1) : 0;
    for (int X = 1; X < cw - 1; X++) {
        float a0 = ra[X - 1] + 0.75f * (ra[X] - ra[X - 1]), b0 = rb[X - 1] + 0.75f * (rb[X] - rb[X - 1]);
        float a1 = ra[X] + 0.25f * (ra[X + 1] - ra[X]), b1 = rb[X] + 0.25f * (rb[X + 1] - rb[X]);
        out[2 * X] += a0 + ty * (b0 - a0);
        out[2 * X + 1] += a1 + ty * (b1 - a1);
    }
    for (int x = 0; x < fw; x++) {
        if (x == 2 && inner_end)
            x = inner_end;
        float a = ra[xa[x]] + tx[x] * (ra[xb[x]] - ra[xa[x]]);
        float b = rb[xa[x]] + tx[x] * (rb[xb[x]] - rb[xa[x]]);
        out[x] += a + ty * (b - a);
    }
}

static void prolong_add(const level *L, const float *coarse, int cw, int ch, float *fine, int fw, int fh)
{
    if ((size_t)fw * fh > MC_GVF_PAR_CELLS) {
#pragma omp parallel for schedule(static)
        for (int y = 0; y < fh; y++)
            prolong_row(L, coarse, cw, ch, fine, fw, y);
    } else
        for (int y = 0; y < fh; y++)
            prolong_row(L, coarse, cw, ch, fine, fw, y);
}

static void vcycle(level *Ls, int l, int nl)
{
    level *L = &Ls[l];
    if (l == nl - 1) {
        smooth(L, 60);
        return;
    }
    smooth(L, 2);
    residual(L, 0);
    level *C = &Ls[l + 1];
    restrict_to(L->eu, L->w, L->h, C->ru, C->w, C->h);
    restrict_to(L->ev, L->w, L->h, C->rv, C->w, C->h);
    memset(C->u, 0, sizeof(float) * (size_t)C->w * C->h);
    memset(C->v, 0, sizeof(float) * (size_t)C->w * C->h);
    vcycle(Ls, l + 1, nl);
    prolong_add(L, C->u, C->w, C->h, L->u, L->w, L->h);
    prolong_add(L, C->v, C->w, C->h, L->v, L->w, L->h);
    smooth(L, 2);
}

/* fine level: b = |grad f|^2, right-hand sides b f_x, b f_y; start from (f_x, f_y) */
static inline void setup_point(level *L0, const float *r, const float *rn, const float *rs, int x, int xm, int xp,
                               size_t k)
{
    float gx = 0.5f * (r[xp] - r[xm]), gy = 0.5f * (rs[x] - rn[x]);
    float b = gx * gx + gy * gy;
    L0->b[k] = b;
    L0->ru[k] = b * gx;
    L0->rv[k] = b * gy;
    L0->u[k] = gx;
    L0->v[k] = gy;
}

/* (the border columns with the mirror, the interior as a plain loop) */
MC_VEC static void setup_row(const mc_plane *f, level *L0, int y)
{
    const int w = f->w, h = f->h;
    const float *r = f->data + (size_t)y * f->stride, *rn = f->data + (size_t)mir(y - 1, h) * f->stride,
                *rs = f->data + (size_t)mir(y + 1, h) * f->stride;
    const size_t o = (size_t)y * w;
    setup_point(L0, r, rn, rs, 0, mir(-1, w), mir(1, w), o);
    for (int x = 1; x < w - 1; x++)
        setup_point(L0, r, rn, rs, x, x - 1, x + 1, o + (size_t)x);
    if (w > 1)
        setup_point(L0, r, rn, rs, w - 1, mir(w - 2, w), mir(w, w), o + (size_t)w - 1);
}

static void fine_setup(const mc_plane *f, level *L0)
{
    if ((size_t)f->w * f->h > MC_GVF_PAR_CELLS) {
#pragma omp parallel for schedule(static)
        for (int y = 0; y < f->h; y++)
            setup_row(f, L0, y);
    } else
        for (int y = 0; y < f->h; y++)
            setup_row(f, L0, y);
}

mc_status mc_gvf_jacobi(mc_plane *f, double mu, int sweeps, mc_plane *u, mc_plane *v, float *scratch)
{
    if (!f || !u || !v || !scratch || !f->data || f->w < 2 || f->h < 2 || u->w != f->w || u->h != f->h ||
        v->w != f->w || v->h != f->h || !(mu > 0) || sweeps < 0)
        return MC_ERR_INVALID_ARG;
    mc_plane_normalize(f);
    const int w = f->w, h = f->h;
    size_t pf = plane_floats(w, h);
    level L = {w, h, mu, scratch, scratch + pf, scratch + 2 * pf, scratch + 3 * pf, scratch + 4 * pf,
               scratch + 5 * pf, scratch + 6 * pf, scratch + 7 * pf, NULL, NULL, NULL};
    fine_setup(f, &L);
    for (size_t k = 0; k < (size_t)w * h; k++)
        L.id[k] = 1.0f / (L.b[k] + 4 * (float)mu);
    smooth_jacobi(&L, sweeps);
    for (int y = 0; y < h; y++) {
        memcpy(u->data + (size_t)y * u->stride, L.u + (size_t)y * w, sizeof(float) * (size_t)w);
        memcpy(v->data + (size_t)y * v->stride, L.v + (size_t)y * w, sizeof(float) * (size_t)w);
    }
    return MC_OK;
}

mc_status mc_gvf_fast(mc_plane *f, double mu, double tol, int max_cycles, mc_plane *u, mc_plane *v, float *scratch,
                      mc_gvf_stats *stats)
{
    if (!f || !u || !v || !scratch || !f->data || f->w < 2 || f->h < 2 || u->w != f->w || u->h != f->h ||
        v->w != f->w || v->h != f->h || !(mu > 0))
        return MC_ERR_INVALID_ARG;
    if (!(tol > 0))
        tol = 1e-6;
    if (max_cycles <= 0)
        max_cycles = 30;
    mc_plane_normalize(f);
    level Ls[MAX_LEVELS];
    int nl = 0, lw = f->w, lh = f->h;
    float *sp = scratch;
    double lmu = mu;
    for (; nl < MAX_LEVELS; nl++) {
        level *L = &Ls[nl];
        L->w = lw;
        L->h = lh;
        L->mu = lmu;
        size_t pf = plane_floats(lw, lh);
        L->u = sp; sp += pf;
        L->v = sp; sp += pf;
        L->ru = sp; sp += pf;
        L->rv = sp; sp += pf;
        L->b = sp; sp += pf;
        L->eu = sp; sp += pf;
        L->ev = sp; sp += pf;
        L->id = sp; sp += pf;
        size_t tf = ((size_t)lw + 15) & ~(size_t)15; /* ints and floats are both 4 bytes */
        L->xa = (int *)sp; sp += tf;
        L->xb = (int *)sp; sp += tf;
        L->tx = sp; sp += tf;
        if (lw <= 4 || lh <= 4) {
            nl++;
            break;
        }
        lw = (lw + 1) / 2;
        lh = (lh + 1) / 2;
        lmu /= 4; /* the unscaled stencil on a grid twice as coarse */
    }
    level *L0 = &Ls[0];
    const int w = f->w, h = f->h;
    fine_setup(f, L0);
    for (int l = 1; l < nl; l++)
        restrict_to(Ls[l - 1].b, Ls[l - 1].w, Ls[l - 1].h, Ls[l].b, Ls[l].w, Ls[l].h);
    for (int l = 0; l < nl; l++) {
        /* (the fine level's rows on the threads that sweep them: each keeps its half of
         * the planes in its own cache) */
        const int lh = Ls[l].h, lw = Ls[l].w;
        const float d4 = 4 * (float)Ls[l].mu;
#pragma omp parallel for schedule(static) if ((size_t)lw * lh > MC_GVF_PAR_CELLS)
        for (int y = 0; y < lh; y++)
            for (size_t k = (size_t)y * lw; k < (size_t)(y + 1) * lw; k++)
                Ls[l].id[k] = 1.0f / (Ls[l].b[k] + d4);
        if (l + 1 < nl)
            prolong_tables(&Ls[l], Ls[l + 1].w);
    }
    int c = 0;
    double res = residual(L0, 1);
    while (c < max_cycles && res > tol) {
        vcycle(Ls, 0, nl);
        res = residual(L0, 1);
        c++;
    }
#pragma omp parallel for schedule(static) if ((size_t)w * h > MC_GVF_PAR_CELLS)
    for (int y = 0; y < h; y++) {
        memcpy(u->data + (size_t)y * u->stride, L0->u + (size_t)y * w, sizeof(float) * (size_t)w);
        memcpy(v->data + (size_t)y * v->stride, L0->v + (size_t)y * w, sizeof(float) * (size_t)w);
    }
    if (stats) {
        stats->cycles = c;
        stats->residual = res;
        stats->levels = nl;
    }
    return MC_OK;
}
