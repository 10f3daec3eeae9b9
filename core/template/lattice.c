/* The FFD lattice (Sederberg & Parry 1986, with Bernstein or clamped uniform cubic
 * B-spline bases) and the control box CB0 built around a template.
 * Depends on mc/template.h and libm. */
#include "mc/template.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void mc_lattice_free(mc_lattice *L)
{
    if (!L)
        return;
    free(L->ctrl);
    memset(L, 0, sizeof *L);
}

static int use_bspline(mc_basis b, int count) { return b == MC_BASIS_BSPLINE && count >= 4; }

/* clamped uniform cubic knots for `count` control points: 0,0,0,0, interior, 1,1,1,1 */
static double knot(int count, int i)
{
    int interior = count - 4;
    if (i <= 3)
        return 0;
    if (i >= count)
        return 1;
    return (double)(i - 3) / (double)(interior + 1);
}

void mc_lattice_basis(mc_basis basis, int count, double x, double *w)
{
    if (x < 0) x = 0;
    if (x > 1) x = 1;
    if (!use_bspline(basis, count)) {
        /* Bernstein polynomials of degree count-1, by de Casteljau's recurrence */
        int n = count - 1;
        for (int i = 0; i < count; i++)
            w[i] = 0;
        w[0] = 1;
        for (int j = 1; j <= n; j++) {
            double saved = 0;
            for (int i = 0; i < j; i++) {
                double t = w[i];
                w[i] = saved + (1 - x) * t;
                saved = x * t;
            }
            w[j] = saved;
        }
        return;
    }
    /* Cox-de Boor for degree 3 on the clamped knots */
    int span = 3;
    while (span < count - 1 && x >= knot(count, span + 1))
        span++;
    double N[4] = {1, 0, 0, 0}, left[4], right[4];
    for (int j = 1; j <= 3; j++) {
        left[j] = x - knot(count, span + 1 - j);
        right[j] = knot(count, span + j) - x;
        double saved = 0;
        for (int r = 0; r < j; r++) {
            double den = right[r + 1] + left[j - r];
            double t = den != 0 ? N[r] / den : 0;
            N[r] = saved + right[r + 1] * t;
            saved = left[j - r] * t;
        }
        N[j] = saved;
    }
    for (int i = 0; i < count; i++)
        w[i] = 0;
    for (int r = 0; r <= 3; r++)
        w[span - 3 + r] = N[r];
}

/* parameter of control point i with the identity map (linear precision): the Greville
 * abscissa for B-splines, i/(count-1) for Bernstein */
static double identity_param(mc_basis basis, int count, int i)
{
    if (!use_bspline(basis, count))
        return (double)i / (double)(count - 1);
    return (knot(count, i + 1) + knot(count, i + 2) + knot(count, i + 3)) / 3.0;
}

mc_status mc_lattice_init(mc_lattice *L, int l, int m, int n, mc_basis basis, const double origin[3],
                          const double axis[3][3], const double size[3])
{
    if (!L || l < 2 || m < 2 || n < 2 || l > 64 || m > 64 || n > 64 || !(size[0] > 0) || !(size[1] > 0) ||
        !(size[2] > 0))
        return MC_ERR_INVALID_ARG;
    memset(L, 0, sizeof *L);
    L->l = l;
    L->m = m;
    L->n = n;
    L->basis = basis;
    memcpy(L->origin, origin, sizeof L->origin);
    memcpy(L->axis, axis, sizeof L->axis);
    memcpy(L->size, size, sizeof L->size);
    L->ctrl = malloc(sizeof *L->ctrl * 3 * (size_t)l * m * n);
    if (!L->ctrl)
        return MC_ERR_NOMEM;
    for (int k = 0; k < n; k++)
        for (int j = 0; j < m; j++)
            for (int i = 0; i < l; i++) {
                double s = identity_param(basis, l, i), t = identity_param(basis, m, j), r = identity_param(basis, n, k);
                double *c = L->ctrl + 3 * (((size_t)k * m + j) * l + i);
                for (int d = 0; d < 3; d++)
                    c[d] = origin[d] + s * size[0] * axis[0][d] + t * size[1] * axis[1][d] + r * size[2] * axis[2][d];
            }
    return MC_OK;
}

void mc_lattice_local(const mc_lattice *L, const double p[3], double o[3])
{
    double d[3] = {p[0] - L->origin[0], p[1] - L->origin[1], p[2] - L->origin[2]};
    for (int a = 0; a < 3; a++)
        o[a] = (d[0] * L->axis[a][0] + d[1] * L->axis[a][1] + d[2] * L->axis[a][2]) / L->size[a];
}

void mc_lattice_eval(const mc_lattice *L, const double p[3], double out[3])
{
    double str[3], ws[64], wt[64], wr[64];
    mc_lattice_local(L, p, str);
    /* outside the box the map is the identity plus the boundary's displacement: points
     * there are clamped to the box for the basis and keep their offset */
    double clamp[3];
    for (int a = 0; a < 3; a++)
        clamp[a] = str[a] < 0 ? 0 : str[a] > 1 ? 1 : str[a];
    mc_lattice_basis(L->basis, L->l, clamp[0], ws);
    mc_lattice_basis(L->basis, L->m, clamp[1], wt);
    mc_lattice_basis(L->basis, L->n, clamp[2], wr);
    double acc[3] = {0, 0, 0};
    for (int k = 0; k < L->n; k++) {
        if (wr[k] == 0)
            continue;
        for (int j = 0; j < L->m; j++) {
            double wjk = wt[j] * wr[k];
            if (wjk == 0)
                continue;
            const double *c = L->ctrl + 3 * (((size_t)k * L->m + j) * L->l);
            for (int i = 0; i < L->l; i++) {
                double w = ws[i] * wjk;
                acc[0] += w * c[3 * i];
                acc[1] += w * c[3 * i + 1];
                acc[2] += w * c[3 * i + 2];
            }
        }
    }
    for (int d = 0; d < 3; d++) {
        double off = 0;
        for (int a = 0; a < 3; a++)
            off += (str[a] - clamp[a]) * L->size[a] * L->axis[a][d];
        out[d] = acc[d] + off;
    }
}

void mc_lattice_apply(const mc_lattice *L, double *xyz, size_t count, size_t stride)
{
#pragma omp parallel for schedule(static)
    for (long i = 0; i < (long)count; i++) {
        double *p = xyz + (size_t)i * stride, q[3];
        mc_lattice_eval(L, p, q);
        p[0] = q[0];
        p[1] = q[1];
        p[2] = q[2];
    }
}

void mc_cb0_free(mc_cb0 *c)
{
    if (!c)
        return;
    mc_lattice_free(&c->lattice);
    mc_polygon_free(&c->polygon);
    free(c->poly_per_segment);
    memset(c, 0, sizeof *c);
}

mc_status mc_cb0_build(const mc_mesh *m, const mc_view *view, const mc_polygon *contour,
                       const mc_feature *features, size_t nf, const mc_cb0_options *opt, mc_cb0 *out)
{
    if (!m || !view || !contour || contour->count < 3 || !out || m->node_count == 0)
        return MC_ERR_INVALID_ARG;
    memset(out, 0, sizeof *out);
    mc_cb0_options o;
    memset(&o, 0, sizeof o);
    if (opt)
        o = *opt;
    if (!o.l) o.l = 12;
    if (!o.m) o.m = 6;
    if (!o.n) o.n = 2;
    if (o.pad_frac <= 0) o.pad_frac = 0.05;
    if (!o.polygon_points) o.polygon_points = 240;
    /* box in the view frame: u, v from the contour and nodes, w from the nodes */
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    const double *ax[3] = {view->u, view->v, view->w};
    for (size_t i = 0; i < m->node_count; i++) {
        const double *p = m->xyz + 3 * i;
        double d[3] = {p[0] - view->origin[0], p[1] - view->origin[1], p[2] - view->origin[2]};
        for (int a = 0; a < 3; a++) {
            double s = d[0] * ax[a][0] + d[1] * ax[a][1] + d[2] * ax[a][2];
            if (s < lo[a]) lo[a] = s;
            if (s > hi[a]) hi[a] = s;
        }
    }
    double size[3], axis[3][3], origin[3];
    double inplane = fmax(hi[0] - lo[0], hi[1] - lo[1]);
    for (int a = 0; a < 3; a++) {
        double ext = hi[a] - lo[a];
        if (ext < 1e-6 * inplane)
            ext = 1e-3 * inplane; /* a flat template still gets a box of some depth */
        double pad = o.pad_frac * ext;
        lo[a] = 0.5 * (lo[a] + hi[a]) - 0.5 * ext - pad;
        size[a] = ext + 2 * pad;
        memcpy(axis[a], ax[a], sizeof axis[a]);
    }
    for (int d = 0; d < 3; d++)
        origin[d] = view->origin[d] + lo[0] * ax[0][d] + lo[1] * ax[1][d] + lo[2] * ax[2][d];
    mc_status st = mc_lattice_init(&out->lattice, o.l, o.m, o.n, o.basis, origin, (const double(*)[3])axis, size);
    if (st)
        return st;
    /* control polygon: the contour resampled by arc length, per feature segment */
    size_t N = contour->count;
    double *cum = malloc((N + 1) * sizeof *cum);
    if (!cum) {
        mc_cb0_free(out);
        return MC_ERR_NOMEM;
    }
    cum[0] = 0;
    for (size_t i = 0; i < N; i++) {
        size_t j = (i + 1) % N;
        cum[i + 1] = cum[i] + hypot(contour->uv[2 * j] - contour->uv[2 * i], contour->uv[2 * j + 1] - contour->uv[2 * i + 1]);
    }
    double P = cum[N];
    size_t segs = nf ? nf : 1;
    out->poly_per_segment = malloc(segs * sizeof *out->poly_per_segment);
    out->polygon.uv = malloc(2 * (o.polygon_points + 2 * segs) * sizeof(double));
    out->polygon.node = malloc((o.polygon_points + 2 * segs) * sizeof(int64_t));
    if (!out->poly_per_segment || !out->polygon.uv || !out->polygon.node) {
        free(cum);
        mc_cb0_free(out);
        return MC_ERR_NOMEM;
    }
    out->segment_count = segs;
    size_t np = 0;
    for (size_t k = 0; k < segs; k++) {
        double s0 = nf ? cum[features[k].index] : 0;
        double s1 = nf ? cum[features[(k + 1) % nf].index] : P;
        if (s1 <= s0)
            s1 += P;
        size_t cnt = (size_t)floor((double)o.polygon_points * (s1 - s0) / P + 0.5);
        if (cnt < 2)
            cnt = 2;
        if (np + cnt > o.polygon_points + 2 * segs)
            cnt = o.polygon_points + 2 * segs - np;
        out->poly_per_segment[k] = cnt;
        size_t seg = 0;
        for (size_t q = 0; q < cnt; q++) {
            double s = s0 + (s1 - s0) * (double)q / (double)cnt;
            double sm = fmod(s, P);
            while (seg < N - 1 && cum[seg + 1] < sm)
                seg++;
            if (cum[seg] > sm)
                seg = 0;
            while (seg < N - 1 && cum[seg + 1] < sm)
                seg++;
            size_t j = (seg + 1) % N;
            double L = cum[seg + 1] - cum[seg], t = L > 0 ? (sm - cum[seg]) / L : 0;
            out->polygon.uv[2 * np] = contour->uv[2 * seg] + t * (contour->uv[2 * j] - contour->uv[2 * seg]);
            out->polygon.uv[2 * np + 1] = contour->uv[2 * seg + 1] + t * (contour->uv[2 * j + 1] - contour->uv[2 * seg + 1]);
            out->polygon.node[np] = (q == 0 && nf) ? features[k].node : -1;
            np++;
        }
    }
    out->polygon.count = np;
    free(cum);
    return MC_OK;
}
