/* Direct-manipulation FFD (Hsu, Hughes & Kaufman 1992): the control point
 * displacements that move given points to their targets, least squares with a
 * thin-plate smoothness term and a minimum-norm ridge, solved by Cholesky (LAPACKE);
 * optionally under lower bounds on the map's stretch (a quadratic programme, solved by
 * the dual active set method of Goldfarb & Idnani on the same factor).
 * The displacements lie in the view plane and are the same for every layer along w.
 * Depends on mc/morph.h, LAPACKE and libm. */
#include "morph_internal.h"

#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>


/* adds w * g g^T for the stencil g (indices idx, coefficients co, cnt terms) */
static void add_stencil(double *A, int N, const int *idx, const double *co, int cnt, double w)
{
    for (int a = 0; a < cnt; a++)
        for (int b = 0; b < cnt; b++)
            A[(size_t)idx[a] * N + idx[b]] += w * co[a] * co[b];
}

/* the in-plane basis weights of a point (clamped into the box, as the evaluation does) */
static void plane_weights(const mc_lattice *L, const double *p, double *ws, double *wt)
{
    double str[3];
    mc_lattice_local(L, p, str);
    for (int a = 0; a < 2; a++)
        str[a] = str[a] < 0 ? 0 : str[a] > 1 ? 1 : str[a];
    mc_lattice_basis(L->basis, L->l, str[0], ws);
    mc_lattice_basis(L->basis, L->m, str[1], wt);
}

/* the metric of a point's error: I, or n n^T + slide t t^T for a unit tangent t */
static void point_metric(const double *t, double slide, double M[2][2])
{
    double tx = t ? t[0] : 0, ty = t ? t[1] : 0, k = 1 - slide;
    M[0][0] = 1 - k * tx * tx;
    M[0][1] = M[1][0] = -k * tx * ty;
    M[1][1] = 1 - k * ty * ty;
}

/* The stretch bounds, each sum_t co[t] x[idx[t]] >= h on the unknowns: first the
 * control differences (x[hi] - x[lo]) g >= -(1 - c), then STRETCH_DIRS directions at
 * each sample point, t^T (J0 + sum_q grad N_q d_q) t >= c, their terms made when asked
 * (a sample keeps its columns and their weights' gradients, not each direction's). */
#define STRETCH_DIRS 12
/* a shape bound's floor on the stretch along an element's diagonals, relative to the
 * mean of its two edges' (a simple shear by g gives 1 - g / 2 along one of them: 0.5
 * keeps g within 1, so a right corner closes to 45 degrees at most) */
#define SHEAR_FLOOR 0.5

typedef struct stretch_diff {
    int lo, hi;
    double g;
} stretch_diff;

typedef struct stretch_sample {
    int cnt, cq[16];
    double gx[16], gy[16], J0[2][2];
} stretch_sample;

/* sum_i f_i u_i^T J v_i >= 0 at a sample (three terms) */
typedef struct shape_bound {
    const stretch_sample *s; /* (shared by the four bounds of one shape) */
    double u[3][2], v[3][2], f[3];
} shape_bound;

typedef struct stretch_set {
    int ndiff, nsamp, nshape, voff;
    double c;
    stretch_diff *diff;
    stretch_sample *samp;
    shape_bound *shape; /* after the directions: the elements' shape (see stretch_bounds) */
    stretch_sample *shsamp; /* their samples, one per shape */
    double dir[STRETCH_DIRS][2];
} stretch_set;

static int set_count(const stretch_set *bs)
{
    return bs->ndiff + STRETCH_DIRS * bs->nsamp + bs->nshape;
}

/* u^T J v's terms for one sample, times f, added into co (2 cnt, cleared by the
 * caller), the unknowns into idx */
static void stretch_terms(const stretch_sample *sp, int voff, const double *u, const double *v, double f, int *idx,
                          double *co)
{
    for (int q = 0; q < sp->cnt; q++) {
        double g = v[0] * sp->gx[q] + v[1] * sp->gy[q];
        idx[q] = sp->cq[q];
        co[q] += f * u[0] * g;
        idx[sp->cnt + q] = voff + sp->cq[q];
        co[sp->cnt + q] += f * u[1] * g;
    }
}

/* u^T J v at a sample, J = J0 + the displacement's gradient (none for x NULL) */
static double stretch_at(const stretch_sample *sp, int voff, const double *u, const double *v, const double *x)
{
    double J[2][2] = {{sp->J0[0][0], sp->J0[0][1]}, {sp->J0[1][0], sp->J0[1][1]}};
    if (x)
        for (int q = 0; q < sp->cnt; q++) {
            double du = x[sp->cq[q]], dv = x[voff + sp->cq[q]];
            J[0][0] += sp->gx[q] * du;
            J[0][1] += sp->gy[q] * du;
            J[1][0] += sp->gx[q] * dv;
            J[1][1] += sp->gy[q] * dv;
        }
    return u[0] * (J[0][0] * v[0] + J[0][1] * v[1]) + u[1] * (J[1][0] * v[0] + J[1][1] * v[1]);
}

static double shape_value(const shape_bound *sb, int voff, const double *x)
{
    double v = 0;
    for (int t = 0; t < 3; t++)
        v += sb->f[t] * stretch_at(sb->s, voff, sb->u[t], sb->v[t], x);
    return v;
}

/* bound k's terms (at most 32) into idx, co; returns their count, its h to *h */
static int bound_terms(const stretch_set *bs, int k, int *idx, double *co, double *h)
{
    if (k < bs->ndiff) {
        const stretch_diff *df = bs->diff + k;
        idx[0] = df->lo;
        co[0] = -df->g;
        idx[1] = df->hi;
        co[1] = df->g;
        *h = -(1 - bs->c);
        return 2;
    }
    k -= bs->ndiff;
    if (k >= STRETCH_DIRS * bs->nsamp) {
        const shape_bound *sb = bs->shape + (k - STRETCH_DIRS * bs->nsamp);
        memset(co, 0, 2 * (size_t)sb->s->cnt * sizeof *co);
        for (int t = 0; t < 3; t++)
            stretch_terms(sb->s, bs->voff, sb->u[t], sb->v[t], sb->f[t], idx, co);
        *h = -shape_value(sb, bs->voff, NULL);
        return 2 * sb->s->cnt;
    }
    const stretch_sample *sp = bs->samp + k / STRETCH_DIRS;
    const double *t = bs->dir[k % STRETCH_DIRS];
    memset(co, 0, 2 * (size_t)sp->cnt * sizeof *co);
    stretch_terms(sp, bs->voff, t, t, 1, idx, co);
    *h = bs->c - stretch_at(sp, bs->voff, t, t, NULL);
    return 2 * sp->cnt;
}

static double bound_slack(const stretch_set *bs, int k, const double *x)
{
    if (k < bs->ndiff) {
        const stretch_diff *df = bs->diff + k;
        return (x[df->hi] - x[df->lo]) * df->g + (1 - bs->c);
    }
    k -= bs->ndiff;
    if (k >= STRETCH_DIRS * bs->nsamp)
        return shape_value(bs->shape + (k - STRETCH_DIRS * bs->nsamp), bs->voff, x);
    const double *t = bs->dir[k % STRETCH_DIRS];
    return stretch_at(bs->samp + k / STRETCH_DIRS, bs->voff, t, t, x) - bs->c;
}

/* y = L^-1 g for bound k's g, L the lower Cholesky factor (column-major, D x D): y is
 * zero above g's first term, so only the trailing block is solved (by LAPACK's
 * triangular solve, without LAPACKE's scan of the matrix for NaN) */
static void forward_bound(const double *Lf, int D, const stretch_set *bs, int k, double *y)
{
    int idx[32], first = D;
    double co[32], h;
    int cnt = bound_terms(bs, k, idx, co, &h);
    memset(y, 0, (size_t)D * sizeof *y);
    for (int t = 0; t < cnt; t++) {
        y[idx[t]] += co[t];
        first = idx[t] < first ? idx[t] : first;
    }
    if (first < D)
        LAPACKE_dtrtrs_work(LAPACK_COL_MAJOR, 'L', 'N', 'N', D - first, 1, Lf + (size_t)first * D + first, D, y + first,
                            D - first);
}

/* x <- L^-T x */
static void backward(const double *Lf, int D, double *x)
{
    LAPACKE_dtrtrs_work(LAPACK_COL_MAJOR, 'L', 'T', 'N', D, 1, Lf, D, x, D);
}

/* C C^T = S for the nw x nw leading block of S (leading dimension ld), C lower
 * (row-major, leading dimension ld), rows from `from` on (those before it are kept: a
 * row depends only on the rows above it). Returns 0, or -1 when S is not positive
 * definite. */
static int chol_lower(const double *S, double *C, int nw, int ld, int from)
{
    for (int i = from; i < nw; i++)
        for (int j = 0; j <= i; j++) {
            double sum = S[(size_t)i * ld + j];
            for (int k = 0; k < j; k++)
                sum -= C[(size_t)i * ld + k] * C[(size_t)j * ld + k];
            if (i == j) {
                if (!(sum > 0))
                    return -1;
                C[(size_t)i * ld + i] = sqrt(sum);
            } else {
                C[(size_t)i * ld + j] = sum / C[(size_t)j * ld + j];
            }
        }
    return 0;
}

/* The minimiser of 1/2 d^T A d - b^T d under the bounds, given A's Cholesky factor L and
 * the free minimiser d (replaced by the bounded one): the dual active set method of
 * Goldfarb & Idnani (1983), in range-space form. From the free minimiser, the most
 * violated bound joins; the step toward it keeps every active bound as an equality and
 * every multiplier non-negative, and a bound whose multiplier reaches zero on the way
 * leaves. With Y = L^-1 G_W^T for the active set W and S = Y^T Y = G_W A^-1 G_W^T (its
 * Cholesky factor C kept, grown by a row as a bound joins, refactored when one leaves),
 * a newcomer g with y = L^-1 g moves d by t L^-T (y - Y r) and the multipliers by
 * -t r, r = S^-1 Y^T y. Returns the number of active bounds, or -1 when out of memory.
 * It stops at cap active bounds or after a bounded number of steps, leaving the last
 * iterate (the bounds then hold but for those left). */
static int solve_bounded(const double *Lf, int D, double *d, const stretch_set *bs)
{
    const int nb = set_count(bs);
    const double tol = 1e-6; /* (the bounds are on stretches: dimensionless) */
    int any = 0;
    for (int k = 0; k < nb && !any; k++)
        any = bound_slack(bs, k, d) < -tol;
    if (!any)
        return 0;
    const int cap = nb < 256 ? nb : 256, max_steps = 2 * cap;
    double *Y = malloc((size_t)cap * D * sizeof *Y), *S = malloc((size_t)cap * cap * sizeof *S);
    double *C = malloc((size_t)cap * cap * sizeof *C), *u = malloc((size_t)cap * sizeof *u);
    double *w = malloc((size_t)cap * sizeof *w), *v = malloc((size_t)cap * sizeof *v);
    double *r = malloc((size_t)cap * sizeof *r);
    double *z = malloc((size_t)D * sizeof *z);
    int *act = malloc((size_t)cap * sizeof *act);
    unsigned char *in = calloc((size_t)nb, 1);
    int *cand = malloc((size_t)nb * sizeof *cand), nc = 0;
    int nw = 0, mem = Y && S && C && u && w && v && r && z && act && in && cand;
    /* the candidates: bounds within NEAR of holding as equalities. Only they are searched
     * for the most violated; when none of them is, all are, and those near then join the
     * candidates (a step moves the map only so far: most bounds never come near) */
    const double NEAR = 0.25;
    for (int k = 0; mem && k < nb; k++)
        if (bound_slack(bs, k, d) < NEAR)
            cand[nc++] = k;
    for (int steps = 0; mem && steps < max_steps;) {
        /* the most violated bound joins */
        int p = -1;
        double worst = -tol;
        for (int pass = 0; pass < 2 && p < 0; pass++) {
            if (pass == 1) { /* none among the candidates: all of them, the near ones kept */
                nc = 0;
                for (int k = 0; k < nb; k++)
                    if (bound_slack(bs, k, d) < NEAR)
                        cand[nc++] = k;
            }
            for (int a = 0; a < nc; a++) {
                int k = cand[a];
                if (in[k])
                    continue;
                double sl = bound_slack(bs, k, d);
                if (sl < worst) {
                    worst = sl;
                    p = k;
                }
            }
        }
        if (p < 0 || nw == cap)
            break;
        double *y = Y + (size_t)nw * D, up = 0; /* (the slot after the active ones) */
        forward_bound(Lf, D, bs, p, y);
        double yy = 0;
        for (int q = 0; q < D; q++)
            yy += y[q] * y[q];
        for (; steps < max_steps; steps++) {
            /* w = Y^T y, v = C^-1 w, r = C^-T v; z~ = y - Y r */
            for (int a = 0; a < nw; a++) {
                const double *ya = Y + (size_t)a * D;
                double sum = 0;
                for (int q = 0; q < D; q++)
                    sum += ya[q] * y[q];
                w[a] = sum;
            }
            double vv = 0;
            for (int a = 0; a < nw; a++) {
                double sum = w[a];
                for (int c = 0; c < a; c++)
                    sum -= C[(size_t)a * cap + c] * v[c];
                v[a] = sum / C[(size_t)a * cap + a];
                vv += v[a] * v[a];
            }
            double npz = yy - vv; /* g^T z: what the step gains on the newcomer */
            for (int a = nw - 1; a >= 0; a--) {
                double sum = v[a];
                for (int c = a + 1; c < nw; c++)
                    sum -= C[(size_t)c * cap + a] * r[c];
                r[a] = sum / C[(size_t)a * cap + a];
            }
            /* the dual step's limit: an active bound's multiplier reaching zero */
            double t1 = INFINITY;
            int drop = -1;
            for (int a = 0; a < nw; a++)
                if (r[a] > 0 && u[a] / r[a] < t1) {
                    t1 = u[a] / r[a];
                    drop = a;
                }
            /* the full step: the newcomer met (none when it depends on the active set) */
            double t2 = npz > 1e-12 * yy ? -bound_slack(bs, p, d) / npz : INFINITY;
            double t = fmin(t1, t2);
            if (!isfinite(t)) {
                steps = max_steps; /* (no way to meet it: leave the iterate as it is) */
                break;
            }
            if (isfinite(t2)) {
                memcpy(z, y, (size_t)D * sizeof *z);
                for (int a = 0; a < nw; a++) {
                    const double *ya = Y + (size_t)a * D;
                    for (int q = 0; q < D; q++)
                        z[q] -= r[a] * ya[q];
                }
                backward(Lf, D, z);
                for (int q = 0; q < D; q++)
                    d[q] += t * z[q];
            }
            for (int a = 0; a < nw; a++)
                u[a] -= t * r[a];
            up += t;
            if (t == t2) {
                /* the newcomer joins: S and C grow by a row (C's new row is v) */
                for (int a = 0; a < nw; a++) {
                    S[(size_t)nw * cap + a] = S[(size_t)a * cap + nw] = w[a];
                    C[(size_t)nw * cap + a] = v[a];
                }
                S[(size_t)nw * cap + nw] = yy;
                C[(size_t)nw * cap + nw] = sqrt(npz);
                u[nw] = up;
                act[nw++] = p;
                in[p] = 1;
                steps++;
                break;
            }
            /* the bound whose multiplier reached zero leaves; the last active one takes its
             * place and C is factored again */
            in[act[drop]] = 0;
            nw--;
            if (drop != nw) {
                act[drop] = act[nw];
                u[drop] = u[nw];
                memcpy(Y + (size_t)drop * D, Y + (size_t)nw * D, (size_t)D * sizeof *Y);
                for (int a = 0; a < nw; a++) {
                    S[(size_t)drop * cap + a] = S[(size_t)nw * cap + a];
                    S[(size_t)a * cap + drop] = S[(size_t)a * cap + nw];
                }
                S[(size_t)drop * cap + drop] = S[(size_t)nw * cap + nw];
            }
            /* the newcomer's y sat in slot nw + 1: it moves down to slot nw */
            memmove(Y + (size_t)nw * D, y, (size_t)D * sizeof *Y);
            y = Y + (size_t)nw * D;
            if (chol_lower(S, C, nw, cap, drop)) {
                steps = max_steps;
                break;
            }
        }
    }
    free(Y);
    free(S);
    free(C);
    free(u);
    free(w);
    free(v);
    free(r);
    free(z);
    free(act);
    free(in);
    free(cand);
    return mem ? nw : -1;
}

/* sample points of the stretch bound along axis a: three per span */
static int stretch_samples(const mc_lattice *L, int a)
{
    int count = a ? L->m : L->l;
    return 3 * (L->basis == MC_BASIS_BSPLINE && count >= 4 ? count - 3 : count - 1);
}

/* the basis weights of one axis and their derivatives (by central differences: the
 * cubic B-spline is C2, so across a knot too) at x in [0, 1] */
static void basis_and_slope(mc_basis basis, int count, double x, double *w, double *dw)
{
    const double h = 1e-6;
    double lo = x - h < 0 ? 0 : x - h, hi = x + h > 1 ? 1 : x + h, wl[64], wh[64];
    mc_lattice_basis(basis, count, x, w);
    mc_lattice_basis(basis, count, lo, wl);
    mc_lattice_basis(basis, count, hi, wh);
    for (int i = 0; i < count; i++)
        dw[i] = (wh[i] - wl[i]) / (hi - lo);
}

/* a sample: the columns that act at the point whose basis weights and slopes along the
 * two axes are ws, dws and wt, dwt (at most 4 x 4), the gradient of each's weight, and
 * the map's Jacobian there for the control columns pc */
static void sample_fill(const mc_lattice *L, const double *ws, const double *dws, const double *wt, const double *dwt,
                        const double (*pc)[2], stretch_sample *sp)
{
    const int l = L->l, m = L->m;
    int i0 = 0, i1 = l - 1;
    while (i0 < l - 1 && ws[i0] == 0 && dws[i0] == 0)
        i0++;
    while (i1 > i0 && ws[i1] == 0 && dws[i1] == 0)
        i1--;
    sp->cnt = 0;
    for (int j = 0; j < m; j++) {
        if (wt[j] == 0 && dwt[j] == 0)
            continue;
        for (int i = i0; i <= i1; i++) {
            double a = dws[i] * wt[j] / L->size[0], b = ws[i] * dwt[j] / L->size[1];
            if ((a == 0 && b == 0) || sp->cnt == 16)
                continue;
            sp->cq[sp->cnt] = j * l + i;
            sp->gx[sp->cnt] = a;
            sp->gy[sp->cnt++] = b;
        }
    }
    memset(sp->J0, 0, sizeof sp->J0);
    for (int k = 0; k < sp->cnt; k++)
        for (int a = 0; a < 2; a++) {
            sp->J0[a][0] += sp->gx[k] * pc[sp->cq[k]][a];
            sp->J0[a][1] += sp->gy[k] * pc[sp->cq[k]][a];
        }
}

/* The bounds on a lattice's stretch (see stretch_set). Along each row of control
 * columns the u difference of neighbours stays at least c times the current one, and
 * likewise v along each column: the map's du'/du and dv'/dv are blends of these
 * differences, so they are bounded everywhere. With both blocks coupled, also at
 * sample points (three per span and axis) the map's stretch t^T J t along STRETCH_DIRS
 * directions over half a turn, J its in-plane Jacobian there: the shear that squeezes a
 * sloped panel is bounded too (15 degrees apart: between two of them the stretch falls
 * short of c by at most 1.8 % of the difference of the two principal stretches). u
 * unknowns at [0, N), v at [voff, voff + N); axes: 1 the u differences, 2 the v ones, 3
 * both. Returns 0, or -1 when out of memory (free with set_free). */
static int stretch_bounds(const mc_lattice *L, double c, int coupled, int voff, int axes, const mc_dffd_shape *shapes,
                          size_t shape_count, stretch_set *bs)
{
    const int l = L->l, m = L->m, N = l * m;
    int ns = coupled ? stretch_samples(L, 0) : 0, nt = coupled ? stretch_samples(L, 1) : 0;
    memset(bs, 0, sizeof *bs);
    bs->c = c;
    bs->voff = voff;
    for (int k = 0; k < STRETCH_DIRS; k++) {
        double ang = k * 3.141592653589793 / STRETCH_DIRS;
        bs->dir[k][0] = cos(ang);
        bs->dir[k][1] = sin(ang);
    }
    double (*pc)[2] = malloc((size_t)N * sizeof *pc); /* the control columns in (u, v) */
    bs->diff = malloc((size_t)2 * N * sizeof *bs->diff);
    bs->samp = ns > 0 && nt > 0 ? malloc((size_t)ns * nt * sizeof *bs->samp) : NULL;
    if (!coupled)
        shape_count = 0;
    bs->shape = malloc((4 * shape_count + 1) * sizeof *bs->shape);
    bs->shsamp = malloc((shape_count + 1) * sizeof *bs->shsamp);
    double *wsx = malloc(((size_t)ns * 2 * l + 1) * sizeof *wsx), *wty = malloc(((size_t)nt * 2 * m + 1) * sizeof *wty);
    if (!pc || !bs->diff || (ns > 0 && nt > 0 && !bs->samp) || !bs->shape || !bs->shsamp || !wsx || !wty || L->l > 64 ||
        L->m > 64) {
        free(pc);
        free(wsx);
        free(wty);
        return -1;
    }
    for (int q = 0; q < N; q++)
        for (int a = 0; a < 2; a++) {
            const double *p = L->ctrl + 3 * (size_t)q;
            pc[q][a] = p[0] * L->axis[a][0] + p[1] * L->axis[a][1] + p[2] * L->axis[a][2];
        }
    for (int j = 0; j < m; j++)
        for (int i = 0; i < l; i++) {
            int q = j * l + i;
            if ((axes & 1) && i + 1 < l && pc[q + 1][0] > pc[q][0])
                bs->diff[bs->ndiff++] = (stretch_diff){q, q + 1, 1 / (pc[q + 1][0] - pc[q][0])};
            if ((axes & 2) && j + 1 < m && pc[q + l][1] > pc[q][1])
                bs->diff[bs->ndiff++] = (stretch_diff){voff + q, voff + q + l, 1 / (pc[q + l][1] - pc[q][1])};
        }
    /* the basis and its slope at the sample parameters, per axis */
    for (int si = 0; si < ns; si++)
        basis_and_slope(L->basis, l, (si + 0.5) / ns, wsx + (size_t)si * 2 * l, wsx + (size_t)si * 2 * l + l);
    for (int sj = 0; sj < nt; sj++)
        basis_and_slope(L->basis, m, (sj + 0.5) / nt, wty + (size_t)sj * 2 * m, wty + (size_t)sj * 2 * m + m);
    for (int sj = 0; sj < nt; sj++)
        for (int si = 0; si < ns; si++) {
            const double *ws = wsx + (size_t)si * 2 * l, *wt = wty + (size_t)sj * 2 * m;
            sample_fill(L, ws, ws + l, wt, wt + m, (const double(*)[2])pc, bs->samp + bs->nsamp++);
        }
    /* the shape bounds, each at its point */
    for (size_t q = 0; q < shape_count; q++) {
        const mc_dffd_shape *sh = shapes + q;
        double str[3], w1[256];
        mc_lattice_local(L, sh->p, str);
        if (!(sh->k >= 0 && sh->k < 1) || !(str[0] >= 0 && str[0] <= 1 && str[1] >= 0 && str[1] <= 1))
            continue;
        basis_and_slope(L->basis, l, str[0], w1, w1 + l);
        basis_and_slope(L->basis, m, str[1], w1 + 2 * l, w1 + 2 * l + m);
        stretch_sample *smp = bs->shsamp + q;
        sample_fill(L, w1, w1 + l, w1 + 2 * l, w1 + 2 * l + m, (const double(*)[2])pc, smp);
        /* the edge along a at least k times the edge along b, this bounded from above
         * by |b^T J b| + |c^T J b| (c = b turned a quarter: turned or not); and the
         * stretch along both diagonals at least SHEAR_FLOOR of the mean of the two
         * edges' (a shear that closes the corners) */
        const double *a = sh->a, *b = sh->b, c[2] = {-sh->b[1], sh->b[0]};
        for (int q2 = 0; q2 < 4; q2++) {
            shape_bound *sb = bs->shape + bs->nshape++;
            sb->s = smp;
            if (q2 < 2) {
                double sg = q2 ? -1 : 1;
                memcpy(sb->u[0], a, 2 * sizeof *a), memcpy(sb->v[0], a, 2 * sizeof *a), sb->f[0] = 1;
                memcpy(sb->u[1], b, 2 * sizeof *b), memcpy(sb->v[1], b, 2 * sizeof *b), sb->f[1] = -sh->k;
                memcpy(sb->u[2], c, 2 * sizeof *c), memcpy(sb->v[2], b, 2 * sizeof *b), sb->f[2] = -sh->k * sg;
            } else {
                double sg = q2 == 3 ? -1 : 1, t[2] = {a[0] + sg * b[0], a[1] + sg * b[1]}, tl = hypot(t[0], t[1]);
                if (!(tl > 1e-6)) {
                    bs->nshape--;
                    continue;
                }
                t[0] /= tl, t[1] /= tl;
                memcpy(sb->u[0], t, sizeof t), memcpy(sb->v[0], t, sizeof t), sb->f[0] = 1;
                memcpy(sb->u[1], a, 2 * sizeof *a), memcpy(sb->v[1], a, 2 * sizeof *a), sb->f[1] = -0.5 * SHEAR_FLOOR;
                memcpy(sb->u[2], b, 2 * sizeof *b), memcpy(sb->v[2], b, 2 * sizeof *b), sb->f[2] = -0.5 * SHEAR_FLOOR;
            }
        }
    }
    free(pc);
    free(wsx);
    free(wty);
    return 0;
}

static void set_free(stretch_set *bs)
{
    free(bs->diff);
    free(bs->samp);
    free(bs->shape);
    free(bs->shsamp);
}

mc_status mc_dffd_solve(mc_lattice *L, const double *pts, const double *target_duv, const unsigned char *fixed,
                        size_t count, const mc_dffd_params *params, double *residual)
{
    if (!L || !L->ctrl || (count && (!pts || !target_duv)))
        return MC_ERR_INVALID_ARG;
    double smooth = params && params->smooth > 0 ? params->smooth : 1e-3;
    double ridge = params && params->ridge > 0 ? params->ridge : 1e-8;
    double wfix = params && params->fixed_weight > 0 ? params->fixed_weight : 100;
    const double *tan = params ? params->tangent : NULL;
    double slide = params && params->slide > 0 ? fmin(params->slide, 1) : 0.01;
    const int l = L->l, m = L->m, N = l * m;
    /* unknowns: u of every control column, then v; with no sliding the two blocks are
     * the same matrix and only the first is built (two right-hand sides) */
    const int coupled = tan != NULL, D = coupled ? 2 * N : N, R = coupled ? 1 : 2;
    double *A = calloc((size_t)D * D, sizeof *A), *B = calloc((size_t)D * R, sizeof *B);
    double *ws = malloc(64 * sizeof *ws), *wt = malloc(64 * sizeof *wt);
    int *idx = malloc(4096 * sizeof *idx);
    double *co = malloc(4096 * sizeof *co);
    mc_status st = MC_OK;
    if (!A || !B || !ws || !wt || !idx || !co) {
        st = MC_ERR_NOMEM;
        goto done;
    }
    /* data term: sum_p w_p |sum_ij N_i(s) N_j(t) d_ij - r_p|^2_M */
    for (size_t p = 0; p < count; p++) {
        plane_weights(L, pts + 3 * p, ws, wt);
        int fx = fixed && fixed[p];
        double w = (fx ? wfix : 1) * (params && params->weight ? params->weight[p] : 1);
        int cnt = 0; /* l, m <= 64 */
        for (int j = 0; j < m; j++) {
            if (wt[j] == 0)
                continue;
            for (int i = 0; i < l; i++)
                if (ws[i] != 0) {
                    idx[cnt] = j * l + i;
                    co[cnt++] = ws[i] * wt[j];
                }
        }
        const double *r = target_duv + 2 * p;
        if (!coupled) {
            add_stencil(A, N, idx, co, cnt, w);
            for (int a = 0; a < cnt; a++) {
                B[2 * idx[a]] += w * co[a] * r[0];
                B[2 * idx[a] + 1] += w * co[a] * r[1];
            }
            continue;
        }
        double M[2][2];
        point_metric(fx ? NULL : tan + 2 * p, slide, M);
        for (int a = 0; a < cnt; a++) {
            for (int da = 0; da < 2; da++) {
                size_t ra = (size_t)da * N + idx[a];
                B[ra] += w * co[a] * (M[da][0] * r[0] + M[da][1] * r[1]);
                for (int b = 0; b < cnt; b++)
                    for (int db = 0; db < 2; db++)
                        A[ra * D + (size_t)db * N + idx[b]] += w * co[a] * co[b] * M[da][db];
            }
        }
    }
    /* scale of the data term: its mean diagonal (1 when no points) */
    double tr = 0;
    for (int i = 0; i < D; i++)
        tr += A[(size_t)i * D + i];
    tr = tr > 0 ? tr / D : 1;
    /* thin plate: second differences along i and j and the mixed difference; affine maps
     * cost nothing, so a change of size or a shear is not resisted */
    double ws2 = smooth * tr;
    for (int blk = 0; blk < (coupled ? 2 : 1); blk++) {
        double *Ab = A + (size_t)blk * N * D + (size_t)blk * N; /* the block's top left */
        for (int j = 0; j < m; j++)
            for (int i = 0; i < l; i++) {
                if (i > 0 && i + 1 < l) {
                    int id[3] = {j * l + i - 1, j * l + i, j * l + i + 1};
                    double c3[3] = {1, -2, 1};
                    add_stencil(Ab, D, id, c3, 3, ws2);
                }
                if (j > 0 && j + 1 < m) {
                    int id[3] = {(j - 1) * l + i, j * l + i, (j + 1) * l + i};
                    double c3[3] = {1, -2, 1};
                    add_stencil(Ab, D, id, c3, 3, ws2);
                }
                if (i + 1 < l && j + 1 < m) {
                    int id[4] = {j * l + i, j * l + i + 1, (j + 1) * l + i, (j + 1) * l + i + 1};
                    double c4[4] = {1, -1, -1, 1};
                    add_stencil(Ab, D, id, c4, 4, 2 * ws2);
                }
            }
    }
    /* near conformal: per lattice cell, (u_x - v_y)^2 + (u_y + v_x)^2 by the cell's
     * differences (u, v along the box's first two axes, in model units) */
    double conf = params && params->conformal > 0 ? params->conformal : 0;
    if (coupled && conf > 0) {
        double hx = L->size[0] / (l - 1), hy = L->size[1] / (m - 1), wc = conf * tr * hx * hy;
        for (int j = 0; j + 1 < m; j++)
            for (int i = 0; i + 1 < l; i++) {
                int c00 = j * l + i, c10 = c00 + 1, c01 = c00 + l, c11 = c01 + 1;
                /* d/dx and d/dy of a field on the cell's corners */
                double gx[4] = {-0.5 / hx, 0.5 / hx, -0.5 / hx, 0.5 / hx}, gy[4] = {-0.5 / hy, -0.5 / hy, 0.5 / hy, 0.5 / hy};
                int cc[4] = {c00, c10, c01, c11};
                int id[8];
                double r1[8], r2[8];
                for (int q = 0; q < 4; q++) {
                    id[q] = cc[q];         /* u */
                    id[4 + q] = N + cc[q]; /* v */
                    r1[q] = gx[q];         /* u_x - v_y */
                    r1[4 + q] = -gy[q];
                    r2[q] = gy[q];         /* u_y + v_x */
                    r2[4 + q] = gx[q];
                }
                add_stencil(A, D, id, r1, 8, wc);
                add_stencil(A, D, id, r2, 8, wc);
            }
    }
    for (int i = 0; i < D; i++)
        A[(size_t)i * D + i] += ridge * tr;
    /* A is symmetric and filled whole: read as column-major it is the same matrix, so
     * it goes to LAPACK as it is (LAPACKE's row-major path copies it twice, which cost
     * more than the factorisation). Two right-hand sides (u, v interleaved) are split
     * into columns for it and joined again after. */
    double *cols = R == 2 ? malloc(2 * (size_t)N * sizeof *cols) : NULL;
    if (R == 2 && !cols) {
        st = MC_ERR_NOMEM;
        goto done;
    }
    for (int i = 0; i < N && cols; i++) {
        cols[i] = B[2 * i];
        cols[N + i] = B[2 * i + 1];
    }
    lapack_int info = LAPACKE_dposv(LAPACK_COL_MAJOR, 'L', D, R, A, D, cols ? cols : B, D);
    /* the stretch bounds, on the factor dposv left in A */
    double cmin = params && params->min_stretch > 0 ? fmin(params->min_stretch, 1) : 0;
    if (info == 0 && cmin > 0) {
        stretch_set bs;
        int got = 0;
        if (coupled) {
            got = stretch_bounds(L, cmin, 1, N, 3, params->shapes, params->shapes ? params->shape_count : 0, &bs);
            if (!got)
                got = solve_bounded(A, D, B, &bs);
            set_free(&bs);
        } else {
            /* u and v apart, on the same factor: the u differences act on the first column */
            for (int ax = 0; ax < 2 && got >= 0; ax++) {
                got = stretch_bounds(L, cmin, 0, 0, ax + 1, NULL, 0, &bs);
                if (!got)
                    got = solve_bounded(A, D, cols + (size_t)ax * N, &bs);
                set_free(&bs);
            }
        }
        if (got < 0) {
            free(cols);
            st = MC_ERR_NOMEM;
            goto done;
        }
    }
    for (int i = 0; i < N && cols; i++) {
        B[2 * i] = cols[i];
        B[2 * i + 1] = cols[N + i];
    }
    free(cols);
    if (info != 0) {
        st = MC_ERR_NUMERIC;
        goto done;
    }
    for (int i = 0; i < D * R; i++)
        if (!isfinite(B[i])) {
            st = MC_ERR_NUMERIC;
            goto done;
        }
    /* the displacement (u, v) of control column c */
#define DU(c) (coupled ? B[(c)] : B[2 * (c)])
#define DV(c) (coupled ? B[N + (c)] : B[2 * (c) + 1])
    for (int k = 0; k < L->n; k++)
        for (int j = 0; j < m; j++)
            for (int i = 0; i < l; i++) {
                double *c = L->ctrl + 3 * (((size_t)k * m + j) * l + i);
                double d0 = DU(j * l + i), d1 = DV(j * l + i);
                for (int q = 0; q < 3; q++)
                    c[q] += d0 * L->axis[0][q] + d1 * L->axis[1][q];
            }
    if (residual) {
        double worst = 0;
        for (size_t p = 0; p < count; p++) {
            if (fixed && fixed[p])
                continue;
            plane_weights(L, pts + 3 * p, ws, wt);
            double du = 0, dv = 0;
            for (int j = 0; j < m; j++)
                for (int i = 0; i < l; i++) {
                    double w = ws[i] * wt[j];
                    du += w * DU(j * l + i);
                    dv += w * DV(j * l + i);
                }
            double ex = du - target_duv[2 * p], ey = dv - target_duv[2 * p + 1], e = hypot(ex, ey);
            if (tan && hypot(tan[2 * p], tan[2 * p + 1]) > 0.5)
                e = fabs(ex * tan[2 * p + 1] - ey * tan[2 * p]); /* across */
            if (e > worst)
                worst = e;
        }
        *residual = worst;
    }
#undef DU
#undef DV
done:
    free(A);
    free(B);
    free(ws);
    free(wt);
    free(idx);
    free(co);
    return st;
}
