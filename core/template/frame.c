/* PCA frame of a template (area-weighted second moments of its shell triangles) and
 * the choice of view axes. Depends on mc/template.h and libm. */
#include "mc/template.h"

#include <math.h>
#include <string.h>

/* Cyclic Jacobi rotations on a symmetric 3x3 matrix: eigenvalues in d, eigenvectors
 * as columns of V. Converges quadratically; 50 sweeps is far more than needed. */
static void jacobi3(double A[3][3], double d[3], double V[3][3])
{
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            V[i][j] = i == j;
    for (int sweep = 0; sweep < 50; sweep++) {
        double off = fabs(A[0][1]) + fabs(A[0][2]) + fabs(A[1][2]);
        double scale = fabs(A[0][0]) + fabs(A[1][1]) + fabs(A[2][2]);
        if (off <= 1e-300 || off <= 1e-18 * scale)
            break;
        for (int p = 0; p < 2; p++)
            for (int q = p + 1; q < 3; q++) {
                if (fabs(A[p][q]) <= 1e-300)
                    continue;
                double theta = (A[q][q] - A[p][p]) / (2 * A[p][q]);
                double t = (theta >= 0 ? 1 : -1) / (fabs(theta) + sqrt(theta * theta + 1));
                double c = 1 / sqrt(t * t + 1), s = t * c;
                for (int k = 0; k < 3; k++) { /* A = J^T A J */
                    double akp = A[k][p], akq = A[k][q];
                    A[k][p] = c * akp - s * akq;
                    A[k][q] = s * akp + c * akq;
                }
                for (int k = 0; k < 3; k++) {
                    double apk = A[p][k], aqk = A[q][k];
                    A[p][k] = c * apk - s * aqk;
                    A[q][k] = s * apk + c * aqk;
                }
                for (int k = 0; k < 3; k++) {
                    double vkp = V[k][p], vkq = V[k][q];
                    V[k][p] = c * vkp - s * vkq;
                    V[k][q] = s * vkp + c * vkq;
                }
            }
    }
    for (int i = 0; i < 3; i++)
        d[i] = A[i][i];
}

static void cross(const double *a, const double *b, double *o)
{
    o[0] = a[1] * b[2] - a[2] * b[1];
    o[1] = a[2] * b[0] - a[0] * b[2];
    o[2] = a[0] * b[1] - a[1] * b[0];
}

static double dot3(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

/* Accumulates one triangle: area, first and exact second moments
 * (integral of x x^T over a triangle = A/12 (sum v_i v_i^T + s s^T), s = sum v_i). */
static void add_triangle(const double *a, const double *b, const double *c, const double *ref, double *W, double S[3],
                         double M[3][3])
{
    double p[3][3];
    for (int k = 0; k < 3; k++) {
        p[0][k] = a[k] - ref[k];
        p[1][k] = b[k] - ref[k];
        p[2][k] = c[k] - ref[k];
    }
    double u[3] = {p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]};
    double v[3] = {p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]}, n[3];
    cross(u, v, n);
    double A = 0.5 * sqrt(dot3(n, n));
    if (!(A > 0))
        return;
    double s[3] = {p[0][0] + p[1][0] + p[2][0], p[0][1] + p[1][1] + p[2][1], p[0][2] + p[1][2] + p[2][2]};
    *W += A;
    for (int i = 0; i < 3; i++) {
        S[i] += A * s[i] / 3;
        for (int j = 0; j < 3; j++)
            M[i][j] += A / 12 * (p[0][i] * p[0][j] + p[1][i] * p[1][j] + p[2][i] * p[2][j] + s[i] * s[j]);
    }
}

mc_status mc_pca_frame_compute(const mc_mesh *m, mc_pca_frame *f)
{
    if (!m || !f || m->node_count == 0)
        return MC_ERR_INVALID_ARG;
    memset(f, 0, sizeof *f);
    for (size_t i = 0; i < 3 * m->node_count; i++)
        if (!isfinite(m->xyz[i]))
            return MC_ERR_NUMERIC;
    /* moments about a reference point (the first node) keep the sums well conditioned */
    const double *ref = m->xyz;
    double W = 0, S[3] = {0, 0, 0}, M[3][3] = {{0}};
    for (size_t e = 0; e < m->elem_count; e++) {
        int t = m->elem_type[e];
        const int64_t *c = m->conn + m->elem_start[e];
        const double *x = m->xyz;
        if (t == MC_ELEM_TRIA3 || t == MC_ELEM_TRIA6) {
            add_triangle(x + 3 * c[0], x + 3 * c[1], x + 3 * c[2], ref, &W, S, M);
        } else if (t == MC_ELEM_QUAD4 || t == MC_ELEM_QUAD8) {
            add_triangle(x + 3 * c[0], x + 3 * c[1], x + 3 * c[2], ref, &W, S, M);
            add_triangle(x + 3 * c[0], x + 3 * c[2], x + 3 * c[3], ref, &W, S, M);
        }
    }
    double mu[3], C[3][3];
    if (W > 0) {
        for (int i = 0; i < 3; i++)
            mu[i] = S[i] / W;
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                C[i][j] = M[i][j] / W - mu[i] * mu[j];
        f->total_area = W;
    } else {
        double n = (double)m->node_count;
        memset(mu, 0, sizeof mu);
        for (size_t i = 0; i < m->node_count; i++)
            for (int k = 0; k < 3; k++)
                mu[k] += (m->xyz[3 * i + k] - ref[k]) / n;
        memset(C, 0, sizeof C);
        for (size_t i = 0; i < m->node_count; i++) {
            double d[3];
            for (int k = 0; k < 3; k++)
                d[k] = m->xyz[3 * i + k] - ref[k] - mu[k];
            for (int a = 0; a < 3; a++)
                for (int b = 0; b < 3; b++)
                    C[a][b] += d[a] * d[b] / n;
        }
    }
    for (int k = 0; k < 3; k++)
        f->centre[k] = ref[k] + mu[k];
    memcpy(f->cov, C, sizeof f->cov);
    double d[3], V[3][3];
    jacobi3(C, d, V);
    /* sort by decreasing variance */
    int o[3] = {0, 1, 2};
    for (int a = 0; a < 2; a++)
        for (int b = a + 1; b < 3; b++)
            if (d[o[b]] > d[o[a]]) {
                int t = o[a];
                o[a] = o[b];
                o[b] = t;
            }
    double big = d[o[0]];
    if (!(big > 0) || d[o[1]] <= 1e-12 * big)
        return MC_ERR_NUMERIC; /* a point or a line: no plane to look at */
    for (int a = 0; a < 3; a++) {
        f->variance[a] = d[o[a]] > 0 ? d[o[a]] : 0;
        for (int k = 0; k < 3; k++)
            f->axis[a][k] = V[k][o[a]];
    }
    /* stable signs: the largest component of axes 0 and 1 positive; axis 2 = 0 x 1 */
    for (int a = 0; a < 2; a++) {
        int kmax = 0;
        for (int k = 1; k < 3; k++)
            if (fabs(f->axis[a][k]) > fabs(f->axis[a][kmax]) + 1e-12)
                kmax = k;
        if (f->axis[a][kmax] < 0)
            for (int k = 0; k < 3; k++)
                f->axis[a][k] = -f->axis[a][k];
    }
    cross(f->axis[0], f->axis[1], f->axis[2]);
    for (int a = 0; a < 3; a++) {
        f->obb_min[a] = INFINITY;
        f->obb_max[a] = -INFINITY;
    }
    for (size_t i = 0; i < m->node_count; i++) {
        double p[3] = {m->xyz[3 * i] - f->centre[0], m->xyz[3 * i + 1] - f->centre[1], m->xyz[3 * i + 2] - f->centre[2]};
        for (int a = 0; a < 3; a++) {
            double s = dot3(p, f->axis[a]);
            if (s < f->obb_min[a]) f->obb_min[a] = s;
            if (s > f->obb_max[a]) f->obb_max[a] = s;
        }
    }
    return MC_OK;
}

mc_status mc_view_choose(const mc_pca_frame *f, mc_view_kind kind, int up_axis, mc_view *out)
{
    if (!f || !out || up_axis < 0 || up_axis > 2 || (unsigned)kind > MC_VIEW_PLAN)
        return MC_ERR_INVALID_ARG;
    memset(out, 0, sizeof *out);
    out->kind = kind;
    memcpy(out->origin, f->centre, sizeof out->origin);
    if (kind == MC_VIEW_PLAN) {
        memcpy(out->u, f->axis[0], sizeof out->u);
        memcpy(out->v, f->axis[1], sizeof out->v);
        /* plan view from above when the smallest axis is near the up axis */
        cross(out->u, out->v, out->w);
        if (out->w[up_axis] < 0)
            for (int k = 0; k < 3; k++) {
                out->v[k] = -out->v[k];
                out->w[k] = -out->w[k];
            }
        return MC_OK;
    }
    /* up: the world axis; length: the principal direction across it */
    double up[3] = {0, 0, 0};
    up[up_axis] = 1;
    int a0 = (up_axis + 1) % 3, a1 = (up_axis + 2) % 3;
    double cxx = f->cov[a0][a0], cyy = f->cov[a1][a1], cxy = f->cov[a0][a1];
    double ang = 0.5 * atan2(2 * cxy, cxx - cyy); /* major axis of the 2x2 covariance */
    double len[3] = {0, 0, 0}, wid[3];
    len[a0] = cos(ang);
    len[a1] = sin(ang);
    if (fabs(len[a1]) > fabs(len[a0]) + 1e-12 ? len[a1] < 0 : len[a0] < 0) {
        len[a0] = -len[a0];
        len[a1] = -len[a1];
    }
    cross(up, len, wid); /* right-handed (length, width, up) */
    switch (kind) {
    case MC_VIEW_SIDE: /* u length, v up, w = u x v */
        memcpy(out->u, len, sizeof len);
        memcpy(out->v, up, sizeof up);
        break;
    case MC_VIEW_TOP:
        memcpy(out->u, len, sizeof len);
        memcpy(out->v, wid, sizeof wid);
        break;
    case MC_VIEW_FRONT:
        memcpy(out->u, wid, sizeof wid);
        memcpy(out->v, up, sizeof up);
        break;
    default: break;
    }
    cross(out->u, out->v, out->w);
    return MC_OK;
}

void mc_view_project(const mc_view *v, const double p[3], double uv[2])
{
    double d[3] = {p[0] - v->origin[0], p[1] - v->origin[1], p[2] - v->origin[2]};
    uv[0] = dot3(d, v->u);
    uv[1] = dot3(d, v->v);
}
