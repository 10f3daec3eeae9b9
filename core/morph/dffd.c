/* Direct-manipulation FFD (Hsu, Hughes & Kaufman 1992): the control point
 * displacements that move given points to their targets, least squares with a
 * thin-plate smoothness term and a minimum-norm ridge, solved by Cholesky (LAPACKE).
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
        double w = fx ? wfix : 1;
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
