/* Gradient vector flow (Xu & Prince, "Snakes, shapes, and gradient vector flow", IEEE
 * TIP 1998): the published explicit iteration as the reference, and a multigrid
 * solver of the linear system that iteration converges to.
 * Depends on mc/contour.h and libm. */
#include "mc/contour.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* the mirrored index of Xu and Prince's BoundMirrorExpand: ghost -1 is pixel 1 */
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
} level;

#define MAX_LEVELS 16

static size_t plane_floats(int w, int h) { return ((size_t)w * (size_t)h + 15) & ~(size_t)15; }

size_t mc_gvf_scratch_size(int w, int h)
{
    size_t total = 0;
    int lw = w, lh = h;
    for (int l = 0; l < MAX_LEVELS; l++) {
        total += 7 * plane_floats(lw, lh);
        if (lw <= 4 || lh <= 4)
            break;
        lw = (lw + 1) / 2;
        lh = (lh + 1) / 2;
    }
    return total + 64;
}

/* red-black Gauss-Seidel on (b + 4 mu) x - mu sum(nbrs) = r, both components; the
 * border columns take the mirrored neighbours, the interior runs without lookups */
static inline void gs_point(float *u, float *v, const float *un, const float *us, const float *vn, const float *vs,
                            const float *b, const float *ru, const float *rv, int x, int xm, int xp, float mu)
{
    float inv = 1.0f / (b[x] + 4 * mu);
    u[x] = (ru[x] + mu * (u[xm] + u[xp] + un[x] + us[x])) * inv;
    v[x] = (rv[x] + mu * (v[xm] + v[xp] + vn[x] + vs[x])) * inv;
}

static void smooth(level *L, int sweeps)
{
    const int w = L->w, h = L->h;
    const float mu = (float)L->mu;
    for (int s = 0; s < sweeps; s++)
        for (int colour = 0; colour < 2; colour++) {
#pragma omp parallel for schedule(static) if ((size_t)w * h > 60000)
            for (int y = 0; y < h; y++) {
                const int ym = mir(y - 1, h), yp = mir(y + 1, h);
                float *u = L->u + (size_t)y * w, *v = L->v + (size_t)y * w;
                const float *un = L->u + (size_t)ym * w, *us = L->u + (size_t)yp * w;
                const float *vn = L->v + (size_t)ym * w, *vs = L->v + (size_t)yp * w;
                const float *b = L->b + (size_t)y * w, *ru = L->ru + (size_t)y * w, *rv = L->rv + (size_t)y * w;
                int x0 = (y + colour) & 1;
                if (x0 == 0) {
                    gs_point(u, v, un, us, vn, vs, b, ru, rv, 0, mir(-1, w), mir(1, w), mu);
                    x0 = 2;
                }
                int x = x0;
                for (; x < w - 1; x += 2)
                    gs_point(u, v, un, us, vn, vs, b, ru, rv, x, x - 1, x + 1, mu);
                if (x == w - 1)
                    gs_point(u, v, un, us, vn, vs, b, ru, rv, x, mir(x - 1, w), mir(x + 1, w), mu);
            }
        }
}

/* residuals into eu, ev; returns max |r| / diagonal */
static double residual(level *L)
{
    const int w = L->w, h = L->h;
    const float mu = (float)L->mu;
    double worst = 0;
#pragma omp parallel for schedule(static) reduction(max : worst) if ((size_t)w * h > 60000)
    for (int y = 0; y < h; y++) {
        const int ym = mir(y - 1, h), yp = mir(y + 1, h);
        for (int x = 0; x < w; x++) {
            const int xm = mir(x - 1, w), xp = mir(x + 1, w);
            size_t k = (size_t)y * w + x;
            float d = L->b[k] + 4 * mu;
            float su = L->u[(size_t)y * w + xm] + L->u[(size_t)y * w + xp] + L->u[(size_t)ym * w + x] + L->u[(size_t)yp * w + x];
            float sv = L->v[(size_t)y * w + xm] + L->v[(size_t)y * w + xp] + L->v[(size_t)ym * w + x] + L->v[(size_t)yp * w + x];
            float a = L->ru[k] - d * L->u[k] + mu * su, c = L->rv[k] - d * L->v[k] + mu * sv;
            L->eu[k] = a;
            L->ev[k] = c;
            double q = fmax(fabs(a), fabs(c)) / d;
            if (q > worst)
                worst = q;
        }
    }
    return worst;
}

/* average of the (up to) four fine cells under each coarse cell */
static void restrict_to(const float *fine, int fw, int fh, float *coarse, int cw, int ch)
{
#pragma omp parallel for schedule(static) if ((size_t)cw * ch > 60000)
    for (int Y = 0; Y < ch; Y++)
        for (int X = 0; X < cw; X++) {
            float s = 0;
            int n = 0;
            for (int dy = 0; dy < 2; dy++)
                for (int dx = 0; dx < 2; dx++) {
                    int x = 2 * X + dx, y = 2 * Y + dy;
                    if (x < fw && y < fh) {
                        s += fine[(size_t)y * fw + x];
                        n++;
                    }
                }
            coarse[(size_t)Y * cw + X] = s / n;
        }
}

/* bilinear interpolation of a cell-centred coarse plane, added to the fine one */
static void prolong_add(const float *coarse, int cw, int ch, float *fine, int fw, int fh)
{
#pragma omp parallel for schedule(static) if ((size_t)fw * fh > 60000)
    for (int y = 0; y < fh; y++) {
        double cy = 0.5 * y - 0.25;
        int y0 = (int)floor(cy);
        float ty = (float)(cy - y0);
        int ya = y0 < 0 ? 0 : y0 >= ch ? ch - 1 : y0, yb = y0 + 1 >= ch ? ch - 1 : (y0 + 1 < 0 ? 0 : y0 + 1);
        for (int x = 0; x < fw; x++) {
            double cx = 0.5 * x - 0.25;
            int x0 = (int)floor(cx);
            float tx = (float)(cx - x0);
            int xa = x0 < 0 ? 0 : x0 >= cw ? cw - 1 : x0, xb = x0 + 1 >= cw ? cw - 1 : (x0 + 1 < 0 ? 0 : x0 + 1);
            float a = coarse[(size_t)ya * cw + xa] + tx * (coarse[(size_t)ya * cw + xb] - coarse[(size_t)ya * cw + xa]);
            float b = coarse[(size_t)yb * cw + xa] + tx * (coarse[(size_t)yb * cw + xb] - coarse[(size_t)yb * cw + xa]);
            fine[(size_t)y * fw + x] += a + ty * (b - a);
        }
    }
}

static void vcycle(level *Ls, int l, int nl)
{
    level *L = &Ls[l];
    if (l == nl - 1) {
        smooth(L, 60);
        return;
    }
    smooth(L, 2);
    residual(L);
    level *C = &Ls[l + 1];
    restrict_to(L->eu, L->w, L->h, C->ru, C->w, C->h);
    restrict_to(L->ev, L->w, L->h, C->rv, C->w, C->h);
    memset(C->u, 0, sizeof(float) * (size_t)C->w * C->h);
    memset(C->v, 0, sizeof(float) * (size_t)C->w * C->h);
    vcycle(Ls, l + 1, nl);
    prolong_add(C->u, C->w, C->h, L->u, L->w, L->h);
    prolong_add(C->v, C->w, C->h, L->v, L->w, L->h);
    smooth(L, 2);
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
        if (lw <= 4 || lh <= 4) {
            nl++;
            break;
        }
        lw = (lw + 1) / 2;
        lh = (lh + 1) / 2;
        lmu /= 4; /* the unscaled stencil on a grid twice as coarse */
    }
    /* fine level: b = |grad f|^2, right-hand sides b f_x, b f_y; start from (f_x, f_y) */
    level *L0 = &Ls[0];
    const int w = f->w, h = f->h;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            const float *r = f->data + (size_t)y * f->stride;
            float gx = 0.5f * (r[mir(x + 1, w)] - r[mir(x - 1, w)]);
            float gy = 0.5f * (f->data[(size_t)mir(y + 1, h) * f->stride + x] - f->data[(size_t)mir(y - 1, h) * f->stride + x]);
            size_t k = (size_t)y * w + x;
            float b = gx * gx + gy * gy;
            L0->b[k] = b;
            L0->ru[k] = b * gx;
            L0->rv[k] = b * gy;
            L0->u[k] = gx;
            L0->v[k] = gy;
        }
    for (int l = 1; l < nl; l++)
        restrict_to(Ls[l - 1].b, Ls[l - 1].w, Ls[l - 1].h, Ls[l].b, Ls[l].w, Ls[l].h);
    int c = 0;
    double res = residual(L0);
    while (c < max_cycles && res > tol) {
        vcycle(Ls, 0, nl);
        res = residual(L0);
        c++;
    }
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
