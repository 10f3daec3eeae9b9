/* Outer contour of a projected mesh: the union of all projected faces and edges is
 * rasterised, its holes filled, the largest 8-connected piece traced along cell edges
 * with the object on the left (counter-clockwise), and the traced points moved onto
 * the projected mesh nodes they lie on; runs between two such nodes that stay within
 * two cells of their chord (a traced corner lies at most a cell diagonal from a
 * straight boundary edge) are replaced by that edge. Depends on mc/template.h and libm. */
#include "mc/template.h"
#include "../common/raster.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void mc_polygon_free(mc_polygon *p)
{
    if (!p)
        return;
    free(p->uv);
    free(p->node);
    memset(p, 0, sizeof *p);
}

typedef struct grid {
    int W, H;
    double u0, v0, h;
    unsigned char *cell; /* 0 empty, 1 covered, 2 background (after flood fill) */
} grid;

static void mark(grid *g, double u, double v)
{
    int i = (int)floor((u - g->u0) / g->h), j = (int)floor((v - g->v0) / g->h);
    if (i >= 0 && j >= 0 && i < g->W && j < g->H)
        g->cell[(size_t)j * g->W + i] = 1;
}

static void raster_segment(grid *g, const double *a, const double *b)
{
    double len = hypot(b[0] - a[0], b[1] - a[1]);
    int n = (int)ceil(2 * len / g->h) + 1;
    for (int k = 0; k <= n; k++) {
        double t = (double)k / n;
        mark(g, a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]));
    }
}

/* cells whose centres lie inside the triangle, plus its edges */
static void raster_triangle(grid *g, const double *a, const double *b, const double *c)
{
    raster_segment(g, a, b);
    raster_segment(g, b, c);
    raster_segment(g, c, a);
    double den = (b[1] - c[1]) * (a[0] - c[0]) + (c[0] - b[0]) * (a[1] - c[1]);
    if (fabs(den) < 1e-300)
        return;
    double umin = fmin(a[0], fmin(b[0], c[0])), umax = fmax(a[0], fmax(b[0], c[0]));
    double vmin = fmin(a[1], fmin(b[1], c[1])), vmax = fmax(a[1], fmax(b[1], c[1]));
    int i0 = (int)floor((umin - g->u0) / g->h), i1 = (int)floor((umax - g->u0) / g->h);
    int j0 = (int)floor((vmin - g->v0) / g->h), j1 = (int)floor((vmax - g->v0) / g->h);
    if (i0 < 0) i0 = 0;
    if (j0 < 0) j0 = 0;
    if (i1 >= g->W) i1 = g->W - 1;
    if (j1 >= g->H) j1 = g->H - 1;
    for (int j = j0; j <= j1; j++) {
        double y = g->v0 + (j + 0.5) * g->h;
        for (int i = i0; i <= i1; i++) {
            double x = g->u0 + (i + 0.5) * g->h;
            double l0 = ((b[1] - c[1]) * (x - c[0]) + (c[0] - b[0]) * (y - c[1])) / den;
            double l1 = ((c[1] - a[1]) * (x - c[0]) + (a[0] - c[0]) * (y - c[1])) / den;
            if (l0 >= 0 && l1 >= 0 && l0 + l1 <= 1)
                g->cell[(size_t)j * g->W + i] = 1;
        }
    }
}

/* faces of each element type as corner lists (triangles and quads) */
static void raster_element(grid *g, const double *uv, const int64_t *c, int type)
{
#define P(k) (uv + 2 * c[k])
    switch (type) {
    case MC_ELEM_TRIA3:
    case MC_ELEM_TRIA6: raster_triangle(g, P(0), P(1), P(2)); break;
    case MC_ELEM_QUAD4:
    case MC_ELEM_QUAD8:
        raster_triangle(g, P(0), P(1), P(2));
        raster_triangle(g, P(0), P(2), P(3));
        break;
    case MC_ELEM_TETRA4:
    case MC_ELEM_TETRA10:
        raster_triangle(g, P(0), P(1), P(2));
        raster_triangle(g, P(0), P(1), P(3));
        raster_triangle(g, P(1), P(2), P(3));
        raster_triangle(g, P(0), P(2), P(3));
        break;
    case MC_ELEM_PENTA6: {
        static const int q[3][4] = {{0, 1, 4, 3}, {1, 2, 5, 4}, {2, 0, 3, 5}};
        raster_triangle(g, P(0), P(1), P(2));
        raster_triangle(g, P(3), P(4), P(5));
        for (int f = 0; f < 3; f++) {
            raster_triangle(g, P(q[f][0]), P(q[f][1]), P(q[f][2]));
            raster_triangle(g, P(q[f][0]), P(q[f][2]), P(q[f][3]));
        }
        break;
    }
    case MC_ELEM_HEXA8:
    case MC_ELEM_HEXA20: {
        static const int q[6][4] = {{0, 1, 2, 3}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
        for (int f = 0; f < 6; f++) {
            raster_triangle(g, P(q[f][0]), P(q[f][1]), P(q[f][2]));
            raster_triangle(g, P(q[f][0]), P(q[f][2]), P(q[f][3]));
        }
        break;
    }
    case MC_ELEM_BAR2: raster_segment(g, P(0), P(1)); break;
    default: break;
    }
#undef P
}

/* grows a (value, node) list */
typedef struct plist {
    double *uv;
    int64_t *node;
    size_t n, cap;
} plist;

static int push(plist *l, double u, double v, int64_t node)
{
    if (l->n == l->cap) {
        size_t c = l->cap ? 2 * l->cap : 1024;
        double *a = realloc(l->uv, 2 * c * sizeof *a);
        if (!a)
            return 0;
        l->uv = a;
        int64_t *b = realloc(l->node, c * sizeof *b);
        if (!b)
            return 0;
        l->node = b;
        l->cap = c;
    }
    l->uv[2 * l->n] = u;
    l->uv[2 * l->n + 1] = v;
    l->node[l->n++] = node;
    return 1;
}

/* Chamfer (5-7-11) distance, in fifths of a cell, from every cell to the nearest cell
 * whose value is `target`; two raster passes. */
static void chamfer(const unsigned char *cell, int W, int H, unsigned char target, int *d)
{
    const int BIG = 1 << 28;
    static const int off[8][3] = {{-1, 0, 5}, {0, -1, 5}, {-1, -1, 7}, {1, -1, 7},
                                  {-2, -1, 11}, {-1, -2, 11}, {1, -2, 11}, {2, -1, 11}};
    for (size_t c = 0; c < (size_t)W * H; c++)
        d[c] = cell[c] == target ? 0 : BIG;
    for (int j = 0; j < H; j++)
        for (int i = 0; i < W; i++) {
            int *p = d + (size_t)j * W + i;
            for (int k = 0; k < 8; k++) {
                int a = i + off[k][0], b = j + off[k][1];
                if (a >= 0 && a < W && b >= 0) {
                    int v = d[(size_t)b * W + a] + off[k][2];
                    if (v < *p)
                        *p = v;
                }
            }
        }
    for (int j = H - 1; j >= 0; j--)
        for (int i = W - 1; i >= 0; i--) {
            int *p = d + (size_t)j * W + i;
            for (int k = 0; k < 8; k++) {
                int a = i - off[k][0], b = j - off[k][1];
                if (a >= 0 && a < W && b < H) {
                    int v = d[(size_t)b * W + a] + off[k][2];
                    if (v < *p)
                        *p = v;
                }
            }
        }
}

static double seg_dist(const double *p, const double *a, const double *b)
{
    double dx = b[0] - a[0], dy = b[1] - a[1], L2 = dx * dx + dy * dy;
    double t = L2 > 0 ? ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / L2 : 0;
    t = t < 0 ? 0 : t > 1 ? 1 : t;
    return hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy);
}

mc_status mc_contour_outer(const mc_mesh *m, const mc_view *view, const mc_contour_options *opt, mc_polygon *out,
                           size_t *out_pieces)
{
    if (!m || !view || !out || m->node_count == 0)
        return MC_ERR_INVALID_ARG;
    memset(out, 0, sizeof *out);
    mc_status st = MC_OK;
    double *uv = malloc(2 * m->node_count * sizeof *uv);
    if (!uv)
        return MC_ERR_NOMEM;
    double umin = INFINITY, umax = -INFINITY, vmin = INFINITY, vmax = -INFINITY;
    for (size_t i = 0; i < m->node_count; i++) {
        mc_view_project(view, m->xyz + 3 * i, uv + 2 * i);
        if (!isfinite(uv[2 * i]) || !isfinite(uv[2 * i + 1])) {
            free(uv);
            return MC_ERR_NUMERIC;
        }
        umin = fmin(umin, uv[2 * i]);
        umax = fmax(umax, uv[2 * i]);
        vmin = fmin(vmin, uv[2 * i + 1]);
        vmax = fmax(vmax, uv[2 * i + 1]);
    }
    double ext = fmax(umax - umin, vmax - vmin);
    if (!(ext > 0) || !(fmin(umax - umin, vmax - vmin) > 1e-9 * ext)) {
        free(uv);
        return MC_ERR_NUMERIC;
    }
    double h = opt && opt->resolution > 0 ? opt->resolution : ext / 2000;
    size_t max_cells = opt && opt->max_cells ? opt->max_cells : 16000000;
    for (;;) {
        double cells = ((umax - umin) / h + 6) * ((vmax - vmin) / h + 6);
        if (cells <= (double)max_cells)
            break;
        h *= 1.25;
    }
    int rc = opt && opt->close_radius > 0 ? (int)ceil(opt->close_radius / h) : 0;
    if (rc > 2000)
        rc = 2000;
    grid g;
    g.h = h;
    g.u0 = umin - (3 + rc) * h;
    g.v0 = vmin - (3 + rc) * h;
    g.W = (int)ceil((umax - umin) / h) + 6 + 2 * rc;
    g.H = (int)ceil((vmax - vmin) / h) + 6 + 2 * rc;
    size_t NC = (size_t)g.W * (size_t)g.H;
    g.cell = calloc(NC, 1);
    int *label = NULL;
    size_t *stack = NULL, *bin_start = NULL, *bin_node = NULL;
    plist loop = {0}, res = {0};
    if (!g.cell) {
        st = MC_ERR_NOMEM;
        goto done;
    }
    for (size_t e = 0; e < m->elem_count; e++)
        raster_element(&g, uv, m->conn + m->elem_start[e], m->elem_type[e]);
    if (m->elem_count == 0)
        for (size_t i = 0; i < m->node_count; i++)
            mark(&g, uv[2 * i], uv[2 * i + 1]);
    if (rc > 0) {
        /* closing: dilate, then erode, by the disc */
        label = malloc(NC * sizeof *label);
        if (!label) {
            st = MC_ERR_NOMEM;
            goto done;
        }
        chamfer(g.cell, g.W, g.H, 1, label);
        for (size_t c = 0; c < NC; c++)
            g.cell[c] = label[c] <= 5 * rc;
        chamfer(g.cell, g.W, g.H, 0, label);
        for (size_t c = 0; c < NC; c++)
            g.cell[c] = label[c] > 5 * rc;
        free(label);
        label = NULL;
    }
    /* flood the background from the border (4-connected): what stays is the object with
     * its holes filled */
    stack = malloc(NC * sizeof *stack);
    label = malloc(NC * sizeof *label);
    if (!stack || !label) {
        st = MC_ERR_NOMEM;
        goto done;
    }
    size_t sp = 0;
    stack[sp++] = 0;
    g.cell[0] = 2;
    while (sp) {
        size_t c = stack[--sp];
        int i = (int)(c % (size_t)g.W), j = (int)(c / (size_t)g.W);
        const int di[4] = {1, -1, 0, 0}, dj[4] = {0, 0, 1, -1};
        for (int k = 0; k < 4; k++) {
            int a = i + di[k], b = j + dj[k];
            if (a < 0 || b < 0 || a >= g.W || b >= g.H)
                continue;
            size_t q = (size_t)b * g.W + a;
            if (g.cell[q] == 0) {
                g.cell[q] = 2;
                stack[sp++] = q;
            }
        }
    }
    /* 8-connected pieces of the object; keep the largest */
    for (size_t c = 0; c < NC; c++)
        label[c] = g.cell[c] == 2 ? -1 : 0;
    int pieces = 0, best = 0;
    size_t best_size = 0;
    for (size_t c0 = 0; c0 < NC; c0++) {
        if (label[c0] != 0)
            continue;
        int id = ++pieces;
        size_t size = 0;
        sp = 0;
        stack[sp++] = c0;
        label[c0] = id;
        while (sp) {
            size_t c = stack[--sp];
            size++;
            int i = (int)(c % (size_t)g.W), j = (int)(c / (size_t)g.W);
            for (int dj = -1; dj <= 1; dj++)
                for (int di = -1; di <= 1; di++) {
                    int a = i + di, b = j + dj;
                    if (a < 0 || b < 0 || a >= g.W || b >= g.H)
                        continue;
                    size_t q = (size_t)b * g.W + a;
                    if (label[q] == 0) {
                        label[q] = id;
                        stack[sp++] = q;
                    }
                }
        }
        if (size > best_size) {
            best_size = size;
            best = id;
        }
    }
    if (out_pieces)
        *out_pieces = (size_t)pieces;
    if (!best) {
        st = MC_ERR_NUMERIC;
        goto done;
    }
    /* trace the cell-edge boundary with the object on the left: from the lowest, then
     * leftmost cell's corner, heading right */
    {
        unsigned char *cells = (unsigned char *)stack; /* the flood fill's stack is free now */
        for (size_t c = 0; c < NC; c++)
            cells[c] = label[c] == best;
        size_t nc = mc_raster_trace(cells, g.W, g.H, NULL, 0);
        int *corners = malloc(2 * nc * sizeof *corners);
        if (!corners) {
            st = MC_ERR_NOMEM;
            goto done;
        }
        mc_raster_trace(cells, g.W, g.H, corners, nc);
        for (size_t k = 0; k < nc; k++)
            if (!push(&loop, g.u0 + corners[2 * k] * h, g.v0 + corners[2 * k + 1] * h, -1)) {
                free(corners);
                st = MC_ERR_NOMEM;
                goto done;
            }
        free(corners);
    }
    /* nodes binned by cell, to find the node each traced corner lies on */
    bin_start = calloc(NC + 1, sizeof *bin_start);
    bin_node = malloc(m->node_count * sizeof *bin_node);
    if (!bin_start || !bin_node) {
        st = MC_ERR_NOMEM;
        goto done;
    }
    for (size_t i = 0; i < m->node_count; i++) {
        int a = (int)floor((uv[2 * i] - g.u0) / h), b = (int)floor((uv[2 * i + 1] - g.v0) / h);
        bin_start[(size_t)b * g.W + a + 1]++;
    }
    for (size_t c = 0; c < NC; c++)
        bin_start[c + 1] += bin_start[c];
    {
        size_t *fill = calloc(NC, sizeof *fill);
        if (!fill) {
            st = MC_ERR_NOMEM;
            goto done;
        }
        for (size_t i = 0; i < m->node_count; i++) {
            int a = (int)floor((uv[2 * i] - g.u0) / h), b = (int)floor((uv[2 * i + 1] - g.v0) / h);
            size_t c = (size_t)b * g.W + a;
            bin_node[bin_start[c] + fill[c]++] = i;
        }
        free(fill);
    }
    double R = 1.5 * h;
    for (size_t k = 0; k < loop.n; k++) {
        const double *p = loop.uv + 2 * k;
        int a = (int)floor((p[0] - g.u0) / h), b = (int)floor((p[1] - g.v0) / h);
        double bd = R;
        int64_t bn = -1;
        for (int dj = -2; dj <= 1; dj++)
            for (int di = -2; di <= 1; di++) {
                int x = a + di, y = b + dj;
                if (x < 0 || y < 0 || x >= g.W || y >= g.H)
                    continue;
                size_t c = (size_t)y * g.W + x;
                for (size_t q = bin_start[c]; q < bin_start[c + 1]; q++) {
                    size_t nn = bin_node[q];
                    double d = hypot(uv[2 * nn] - p[0], uv[2 * nn + 1] - p[1]);
                    if (d < bd) {
                        bd = d;
                        bn = (int64_t)nn;
                    }
                }
            }
        loop.node[k] = bn;
    }
    /* rebuild: snapped nodes in order; a run of unsnapped corners between two nodes that
     * stays within a cell of their chord is that straight edge; otherwise it is kept */
    size_t first = loop.n;
    for (size_t k = 0; k < loop.n; k++)
        if (loop.node[k] >= 0) {
            first = k;
            break;
        }
    if (first == loop.n) {
        for (size_t k = 0; k < loop.n; k++)
            if (!push(&res, loop.uv[2 * k], loop.uv[2 * k + 1], -1)) {
                st = MC_ERR_NOMEM;
                goto done;
            }
    } else {
        size_t k = first;
        size_t visited = 0;
        while (visited < loop.n) {
            int64_t a = loop.node[k];
            /* next snapped corner with a different node */
            size_t j = k, steps = 0;
            do {
                j = (j + 1) % loop.n;
                steps++;
            } while (steps < loop.n && (loop.node[j] < 0 || loop.node[j] == a));
            if (res.n == 0 || res.node[res.n - 1] != a)
                if (!push(&res, uv[2 * a], uv[2 * a + 1], a)) {
                    st = MC_ERR_NOMEM;
                    goto done;
                }
            int64_t bnode = loop.node[j];
            int straight = 1;
            for (size_t q = (k + 1) % loop.n; q != j; q = (q + 1) % loop.n)
                if (loop.node[q] < 0 && seg_dist(loop.uv + 2 * q, uv + 2 * a, uv + 2 * bnode) > 2.0 * h) {
                    straight = 0;
                    break;
                }
            if (!straight)
                for (size_t q = (k + 1) % loop.n; q != j; q = (q + 1) % loop.n)
                    if (loop.node[q] < 0 && !push(&res, loop.uv[2 * q], loop.uv[2 * q + 1], -1)) {
                        st = MC_ERR_NOMEM;
                        goto done;
                    }
            visited += steps;
            k = j;
        }
        /* drop back-and-forth (a b a -> a) and a repeated first point */
        size_t w = 0;
        for (size_t q = 0; q < res.n; q++) {
            if (w >= 2 && res.node[q] >= 0 && res.node[q] == res.node[w - 2]) {
                w--;
                continue;
            }
            res.uv[2 * w] = res.uv[2 * q];
            res.uv[2 * w + 1] = res.uv[2 * q + 1];
            res.node[w++] = res.node[q];
        }
        res.n = w;
        while (res.n > 1 && res.node[res.n - 1] >= 0 && res.node[res.n - 1] == res.node[0])
            res.n--;
    }
    if (res.n < 3) {
        st = MC_ERR_NUMERIC;
        goto done;
    }
    /* points at most `h` apart: long edges get points along them */
    {
        plist fin = {0};
        for (size_t q = 0; q < res.n && !st; q++) {
            const double *a = res.uv + 2 * q, *b = res.uv + 2 * ((q + 1) % res.n);
            if (!push(&fin, a[0], a[1], res.node[q]))
                st = MC_ERR_NOMEM;
            double L = hypot(b[0] - a[0], b[1] - a[1]);
            int extra = (int)floor(L / h);
            for (int s = 1; s <= extra && !st; s++) {
                double t = (double)s / (extra + 1);
                if (!push(&fin, a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), -1))
                    st = MC_ERR_NOMEM;
            }
        }
        free(res.uv);
        free(res.node);
        res = fin;
    }
    if (st)
        goto done;
    /* counter-clockwise */
    double area = 0;
    for (size_t q = 0; q < res.n; q++) {
        size_t r = (q + 1) % res.n;
        area += res.uv[2 * q] * res.uv[2 * r + 1] - res.uv[2 * r] * res.uv[2 * q + 1];
    }
    if (area < 0)
        for (size_t a = 0, b = res.n - 1; a < b; a++, b--) {
            double t0 = res.uv[2 * a], t1 = res.uv[2 * a + 1];
            res.uv[2 * a] = res.uv[2 * b];
            res.uv[2 * a + 1] = res.uv[2 * b + 1];
            res.uv[2 * b] = t0;
            res.uv[2 * b + 1] = t1;
            int64_t tn = res.node[a];
            res.node[a] = res.node[b];
            res.node[b] = tn;
        }
    out->count = res.n;
    out->uv = res.uv;
    out->node = res.node;
    res.uv = NULL;
    res.node = NULL;
done:
    free(uv);
    free(g.cell);
    free(label);
    free(stack);
    free(bin_start);
    free(bin_node);
    free(loop.uv);
    free(loop.node);
    free(res.uv);
    free(res.node);
    return st;
}
