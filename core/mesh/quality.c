/* Element quality metrics and per-part summaries (shells in 3-D, solids by faces and
 * signed volume). Depends on mc/quality.h and libm; large meshes are summarised on
 * OpenMP threads when built with it. */
#include "mc/quality.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#define RAD2DEG 57.29577951308232

static void sub(const double *a, const double *b, double *o)
{
    o[0] = a[0] - b[0];
    o[1] = a[1] - b[1];
    o[2] = a[2] - b[2];
}
static void cross(const double *a, const double *b, double *o)
{
    o[0] = a[1] * b[2] - a[2] * b[1];
    o[1] = a[2] * b[0] - a[0] * b[2];
    o[2] = a[0] * b[1] - a[1] * b[0];
}
static double dot(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
static double norm(const double *a) { return sqrt(dot(a, a)); }

static double angle_between(const double *a, const double *b)
{
    double na = norm(a), nb = norm(b);
    if (na == 0 || nb == 0)
        return 0;
    double c = dot(a, b) / (na * nb);
    c = c > 1 ? 1 : c < -1 ? -1 : c;
    return acos(c) * RAD2DEG;
}

/* Polygon (3 or 4 corners) metrics; p holds corner coordinates. */
static void polygon_quality(const double (*p)[3], int n, mc_elem_quality *q)
{
    double e[4][3], len[4];
    double lmin = INFINITY, lmax = 0;
    for (int i = 0; i < n; i++) {
        sub(p[(i + 1) % n], p[i], e[i]);
        len[i] = norm(e[i]);
        if (len[i] < lmin) lmin = len[i];
        if (len[i] > lmax) lmax = len[i];
    }
    /* mean normal (Newell) */
    double nrm[3] = {0, 0, 0};
    for (int i = 0; i < n; i++) {
        const double *a = p[i], *b = p[(i + 1) % n];
        nrm[0] += (a[1] - b[1]) * (a[2] + b[2]);
        nrm[1] += (a[2] - b[2]) * (a[0] + b[0]);
        nrm[2] += (a[0] - b[0]) * (a[1] + b[1]);
    }
    double area2 = norm(nrm);
    q->collapsed = lmin <= 0 || area2 <= 1e-14 * lmax * lmax;
    double amin = 360, amax = 0, jmin = INFINITY, jmax = -INFINITY;
    for (int i = 0; i < n; i++) {
        double a[3], b[3], c[3];
        memcpy(a, e[i], sizeof a);                       /* to the next corner */
        for (int k = 0; k < 3; k++) b[k] = -e[(i + n - 1) % n][k]; /* to the previous corner */
        double ang = angle_between(a, b);
        cross(a, b, c);
        double j = area2 > 0 ? dot(c, nrm) / area2 : 0; /* signed corner Jacobian */
        if (j <= 0)
            ang = 360 - ang; /* reflex corner */
        if (ang < amin) amin = ang;
        if (ang > amax) amax = ang;
        if (j < jmin) jmin = j;
        if (j > jmax) jmax = j;
    }
    q->min_angle_deg = amin;
    q->max_angle_deg = amax;
    q->inverted = jmin <= 0;
    q->jacobian = jmax > 0 ? jmin / jmax : 0;
    if (n == 3) {
        double hmin = INFINITY;
        for (int i = 0; i < 3; i++)
            if (len[i] > 0) {
                double h = area2 / len[i];
                if (h < hmin) hmin = h;
            }
        double d = lmin < hmin ? lmin : hmin;
        q->aspect = d > 0 ? lmax / d : INFINITY;
        q->skew_deg = 60 - amin;
        q->warp_deg = 0;
        q->jacobian = q->inverted ? 0 : 1;
        return;
    }
    q->aspect = lmin > 0 ? lmax / lmin : INFINITY;
    double m[4][3];
    for (int i = 0; i < 4; i++)
        for (int k = 0; k < 3; k++)
            m[i][k] = 0.5 * (p[i][k] + p[(i + 1) % 4][k]);
    double l1[3], l2[3];
    sub(m[2], m[0], l1);
    sub(m[3], m[1], l2);
    double a = angle_between(l1, l2);
    q->skew_deg = fabs(90 - a);
    /* warpage: normals of the two triangles of each diagonal split */
    double w = 0;
    for (int s = 0; s < 2; s++) {
        const double *a0 = p[s], *a1 = p[s + 1], *a2 = p[(s + 2) % 4], *a3 = p[(s + 3) % 4];
        double u[3], v[3], n1[3], n2[3];
        sub(a1, a0, u);
        sub(a2, a0, v);
        cross(u, v, n1);
        sub(a2, a0, u);
        sub(a3, a0, v);
        cross(u, v, n2);
        double ww = angle_between(n1, n2);
        if (ww > w) w = ww;
    }
    q->warp_deg = w;
}

static double tet_volume(const double *a, const double *b, const double *c, const double *d)
{
    double u[3], v[3], w[3], x[3];
    sub(b, a, u);
    sub(c, a, v);
    sub(d, a, w);
    cross(u, v, x);
    return dot(x, w) / 6.0;
}

mc_status mc_quality_elem(const mc_mesh *m, size_t e, mc_elem_quality *q)
{
    if (!m || !q || e >= m->elem_count)
        return MC_ERR_INVALID_ARG;
    memset(q, 0, sizeof *q);
    const int64_t *c = m->conn + m->elem_start[e];
    const double *x = m->xyz;
    int t = m->elem_type[e];
    double p[8][3];
    switch (t) {
    case MC_ELEM_TRIA3:
    case MC_ELEM_TRIA6:
    case MC_ELEM_QUAD4:
    case MC_ELEM_QUAD8: {
        int n = (t == MC_ELEM_TRIA3 || t == MC_ELEM_TRIA6) ? 3 : 4;
        for (int i = 0; i < n; i++)
            memcpy(p[i], x + 3 * c[i], sizeof p[i]);
        polygon_quality((const double(*)[3])p, n, q);
        return MC_OK;
    }
    case MC_ELEM_TETRA4:
    case MC_ELEM_TETRA10: {
        for (int i = 0; i < 4; i++)
            memcpy(p[i], x + 3 * c[i], sizeof p[i]);
        double v = tet_volume(p[0], p[1], p[2], p[3]);
        static const int f[4][3] = {{0, 1, 2}, {0, 1, 3}, {1, 2, 3}, {0, 2, 3}};
        double amin = 360, amax = 0, asp = 1;
        for (int i = 0; i < 4; i++) {
            double fp[3][3];
            for (int k = 0; k < 3; k++)
                memcpy(fp[k], p[f[i][k]], sizeof fp[k]);
            mc_elem_quality fq;
            polygon_quality((const double(*)[3])fp, 3, &fq);
            if (fq.min_angle_deg < amin) amin = fq.min_angle_deg;
            if (fq.max_angle_deg > amax) amax = fq.max_angle_deg;
            if (fq.aspect > asp) asp = fq.aspect;
            q->collapsed |= fq.collapsed;
        }
        q->min_angle_deg = amin;
        q->max_angle_deg = amax;
        q->aspect = asp;
        q->skew_deg = 60 - amin;
        q->inverted = v <= 0;
        q->jacobian = v > 0 ? 1 : 0;
        return MC_OK;
    }
    case MC_ELEM_HEXA8:
    case MC_ELEM_HEXA20:
    case MC_ELEM_PENTA6: {
        int nn = t == MC_ELEM_PENTA6 ? 6 : 8;
        for (int i = 0; i < nn; i++)
            memcpy(p[i], x + 3 * c[i], sizeof p[i]);
        double jmin = INFINITY, jmax = -INFINITY;
        if (nn == 8) {
            /* corner Jacobians: each corner with its three edge neighbours */
            static const int nb[8][3] = {{1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7},
                                         {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}};
            for (int i = 0; i < 8; i++) {
                double v = tet_volume(p[i], p[nb[i][0]], p[nb[i][1]], p[nb[i][2]]);
                if (v < jmin) jmin = v;
                if (v > jmax) jmax = v;
            }
        } else {
            double v1 = tet_volume(p[0], p[1], p[2], p[3]), v2 = tet_volume(p[1], p[2], p[0], p[4]);
            double v3 = tet_volume(p[2], p[0], p[1], p[5]);
            jmin = fmin(v1, fmin(v2, v3));
            jmax = fmax(v1, fmax(v2, v3));
        }
        double lmin = INFINITY, lmax = 0;
        for (int i = 0; i < nn; i++)
            for (int k = i + 1; k < nn; k++) {
                double d[3];
                sub(p[i], p[k], d);
                double l = norm(d);
                if (l < lmin) lmin = l;
                if (l > lmax) lmax = l;
            }
        q->aspect = lmin > 0 ? lmax / lmin / sqrt(3.0) : INFINITY; /* a cube's diagonal is sqrt(3) edges */
        q->jacobian = jmax > 0 ? jmin / jmax : 0;
        q->inverted = jmin <= 0;
        q->collapsed = lmin <= 0;
        q->min_angle_deg = 90;
        q->max_angle_deg = 90;
        return MC_OK;
    }
    default:
        q->aspect = 1;
        q->jacobian = 1;
        q->min_angle_deg = q->max_angle_deg = 0;
        return MC_OK;
    }
}

void mc_quality_limits_defaults(mc_quality_limits *l)
{
#define DEF(f, v) if (l->f == 0) l->f = v
    DEF(aspect_warn, 5); DEF(aspect_error, 10);
    DEF(min_angle_warn, 30); DEF(min_angle_error, 15);
    DEF(max_angle_warn, 140); DEF(max_angle_error, 165);
    DEF(skew_warn, 45); DEF(skew_error, 70);
    DEF(warp_warn, 10); DEF(warp_error, 30);
    DEF(jacobian_warn, 0.6); DEF(jacobian_error, 0.2);
#undef DEF
}

static void summary_init(mc_quality_summary *s, int64_t part)
{
    memset(s, 0, sizeof *s);
    s->part = part;
    s->min_angle_deg = 360;
    s->min_jacobian = 1;
}

static void summary_add(mc_quality_summary *s, const mc_elem_quality *q, int shell, const mc_quality_limits *L)
{
    s->count++;
    if (q->aspect > s->max_aspect) s->max_aspect = q->aspect;
    if (shell) {
        if (q->min_angle_deg < s->min_angle_deg) s->min_angle_deg = q->min_angle_deg;
        if (q->max_angle_deg > s->max_angle_deg) s->max_angle_deg = q->max_angle_deg;
        if (q->skew_deg > s->max_skew_deg) s->max_skew_deg = q->skew_deg;
        if (q->warp_deg > s->max_warp_deg) s->max_warp_deg = q->warp_deg;
    }
    if (q->jacobian < s->min_jacobian) s->min_jacobian = q->jacobian;
    s->inverted += q->inverted != 0;
    s->collapsed += q->collapsed != 0;
    int err = q->inverted || q->collapsed || q->aspect > L->aspect_error || q->jacobian < L->jacobian_error ||
              (shell && (q->min_angle_deg < L->min_angle_error || q->max_angle_deg > L->max_angle_error ||
                         q->skew_deg > L->skew_error || q->warp_deg > L->warp_error));
    int warn = q->aspect > L->aspect_warn || q->jacobian < L->jacobian_warn ||
               (shell && (q->min_angle_deg < L->min_angle_warn || q->max_angle_deg > L->max_angle_warn ||
                          q->skew_deg > L->skew_warn || q->warp_deg > L->warp_warn));
    if (err)
        s->error++;
    else if (warn)
        s->warn++;
}

mc_status mc_quality_summarize(const mc_mesh *m, const mc_quality_limits *limits, mc_quality_summary *out)
{
    if (!m || !out)
        return MC_ERR_INVALID_ARG;
    mc_quality_limits L;
    if (limits)
        L = *limits;
    else
        memset(&L, 0, sizeof L);
    mc_quality_limits_defaults(&L);
    const size_t S = m->part_count + 1;
    for (size_t p = 0; p < m->part_count; p++)
        summary_init(&out[p], m->parts[p].id);
    summary_init(&out[m->part_count], -1);
    int nt = 1;
#ifdef _OPENMP
    if (m->elem_count > 20000)
        nt = omp_get_max_threads();
#endif
    /* one set of summaries per thread, merged at the end (counts add, extremes meet) */
    mc_quality_summary *acc = out;
    if (nt > 1) {
        acc = malloc(sizeof *acc * S * (size_t)nt);
        if (!acc)
            nt = 1, acc = out;
        else
            for (int t = 0; t < nt; t++)
                memcpy(acc + (size_t)t * S, out, sizeof *acc * S);
    }
#pragma omp parallel num_threads(nt) if (nt > 1)
    {
        int t = 0;
#ifdef _OPENMP
        t = omp_get_thread_num();
#endif
        mc_quality_summary *o = acc + (size_t)t * S;
        long last_part = -1;
        int64_t last_id = 0;
#pragma omp for schedule(static)
        for (size_t e = 0; e < m->elem_count; e++) {
            int ty = m->elem_type[e];
            if (ty == MC_ELEM_BAR2)
                continue;
            mc_elem_quality q;
            mc_quality_elem(m, e, &q);
            int shell = ty <= MC_ELEM_QUAD8;
            if (last_part < 0 || m->elem_part[e] != last_id) {
                last_id = m->elem_part[e];
                last_part = mc_mesh_find_part(m, last_id);
            }
            if (last_part >= 0)
                summary_add(&o[last_part], &q, shell, &L);
            summary_add(&o[m->part_count], &q, shell, &L);
        }
    }
    if (acc != out) {
        for (int t = 0; t < nt; t++)
            for (size_t k = 0; k < S; k++) {
                const mc_quality_summary *a = &acc[(size_t)t * S + k];
                mc_quality_summary *b = &out[k];
                b->count += a->count;
                b->warn += a->warn;
                b->error += a->error;
                b->inverted += a->inverted;
                b->collapsed += a->collapsed;
                if (a->max_aspect > b->max_aspect) b->max_aspect = a->max_aspect;
                if (a->min_angle_deg < b->min_angle_deg) b->min_angle_deg = a->min_angle_deg;
                if (a->max_angle_deg > b->max_angle_deg) b->max_angle_deg = a->max_angle_deg;
                if (a->max_skew_deg > b->max_skew_deg) b->max_skew_deg = a->max_skew_deg;
                if (a->max_warp_deg > b->max_warp_deg) b->max_warp_deg = a->max_warp_deg;
                if (a->min_jacobian < b->min_jacobian) b->min_jacobian = a->min_jacobian;
            }
        free(acc);
    }
    return MC_OK;
}
