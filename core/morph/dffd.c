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

mc_status mc_dffd_solve(mc_lattice *L, const double *pts, const double *target_duv, const unsigned char *fixed,
                        size_t count, const mc_dffd_params *params, double *residual)
{
    if (!L || !L->ctrl || (count && (!pts || !target_duv)))
        return MC_ERR_INVALID_ARG;
    double smooth = params && params->smooth > 0 ? params->smooth : 1e-3;
    double ridge = params && params->ridge > 0 ? params->ridge : 1e-8;
    double wfix = params && params->fixed_weight > 0 ? params->fixed_weight : 100;
    const int l = L->l, m = L->m, N = l * m;
    double *A = calloc((size_t)N * N, sizeof *A), *B = calloc(2 * (size_t)N, sizeof *B);
    double *ws = malloc(64 * sizeof *ws), *wt = malloc(64 * sizeof *wt);
    mc_status st = MC_OK;
    if (!A || !B || !ws || !wt) {
        st = MC_ERR_NOMEM;
        goto done;
    }
    /* data term: sum_p w_p |sum_ij N_i(s) N_j(t) d_ij - r_p|^2, the same matrix for u and v */
    for (size_t p = 0; p < count; p++) {
        plane_weights(L, pts + 3 * p, ws, wt);
        double w = fixed && fixed[p] ? wfix : 1;
        int idx[4096]; /* l, m <= 64 */
        double co[4096];
        int cnt = 0;
        for (int j = 0; j < m; j++) {
            if (wt[j] == 0)
                continue;
            for (int i = 0; i < l; i++)
                if (ws[i] != 0) {
                    idx[cnt] = j * l + i;
                    co[cnt++] = ws[i] * wt[j];
                }
        }
        add_stencil(A, N, idx, co, cnt, w);
        for (int a = 0; a < cnt; a++) {
            B[2 * idx[a]] += w * co[a] * target_duv[2 * p];
            B[2 * idx[a] + 1] += w * co[a] * target_duv[2 * p + 1];
        }
    }
    /* scale of the data term: its mean diagonal (1 when no points) */
    double tr = 0;
    for (int i = 0; i < N; i++)
        tr += A[(size_t)i * N + i];
    tr = tr > 0 ? tr / N : 1;
    /* thin plate: second differences along i and j and the mixed difference; affine maps
     * cost nothing, so a change of size or a shear is not resisted */
    double ws2 = smooth * tr;
    for (int j = 0; j < m; j++)
        for (int i = 0; i < l; i++) {
            if (i > 0 && i + 1 < l) {
                int idx[3] = {j * l + i - 1, j * l + i, j * l + i + 1};
                double co[3] = {1, -2, 1};
                add_stencil(A, N, idx, co, 3, ws2);
            }
            if (j > 0 && j + 1 < m) {
                int idx[3] = {(j - 1) * l + i, j * l + i, (j + 1) * l + i};
                double co[3] = {1, -2, 1};
                add_stencil(A, N, idx, co, 3, ws2);
            }
            if (i + 1 < l && j + 1 < m) {
                int idx[4] = {j * l + i, j * l + i + 1, (j + 1) * l + i, (j + 1) * l + i + 1};
                double co[4] = {1, -1, -1, 1};
                add_stencil(A, N, idx, co, 4, 2 * ws2);
            }
        }
    for (int i = 0; i < N; i++)
        A[(size_t)i * N + i] += ridge * tr;
    lapack_int info = LAPACKE_dposv(LAPACK_ROW_MAJOR, 'U', N, 2, A, N, B, 2);
    if (info != 0) {
        st = MC_ERR_NUMERIC;
        goto done;
    }
    for (int i = 0; i < 2 * N; i++)
        if (!isfinite(B[i])) {
            st = MC_ERR_NUMERIC;
            goto done;
        }
    for (int k = 0; k < L->n; k++)
        for (int j = 0; j < m; j++)
            for (int i = 0; i < l; i++) {
                double *c = L->ctrl + 3 * (((size_t)k * m + j) * l + i);
                const double *d = B + 2 * (j * l + i);
                for (int q = 0; q < 3; q++)
                    c[q] += d[0] * L->axis[0][q] + d[1] * L->axis[1][q];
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
                    du += w * B[2 * (j * l + i)];
                    dv += w * B[2 * (j * l + i) + 1];
                }
            double e = hypot(du - target_duv[2 * p], dv - target_duv[2 * p + 1]);
            if (e > worst)
                worst = e;
        }
        *residual = worst;
    }
done:
    free(A);
    free(B);
    free(ws);
    free(wt);
    return st;
}
