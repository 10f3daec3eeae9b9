/* Contour assessment: the similarity that carries the image contour onto the template
 * contour (facing, scale by mode, translation, optional rotation) by trimmed ICP.
 * Depends on mc/morph.h and libm. */
#define _POSIX_C_SOURCE 199309L
#include "morph_internal.h"
#include "../common/polygon.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

double mc__now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

size_t mc__arc_segment(const double *cum, size_t n, double s, double *sw)
{
    double P = cum[n];
    s = fmod(s, P);
    if (s < 0)
        s += P;
    size_t lo = 0, hi = n;
    while (hi - lo > 1) {
        size_t mid = (lo + hi) / 2;
        if (cum[mid] <= s)
            lo = mid;
        else
            hi = mid;
    }
    *sw = s;
    return lo;
}

void mc_similarity_apply(const mc_similarity *s, const double xy[2], double uv[2])
{
    double x = xy[0], y = xy[1];
    uv[0] = s->a[0] * x + s->a[1] * y + s->t[0];
    uv[1] = s->a[2] * x + s->a[3] * y + s->t[1];
}

void mc_similarity_invert(const mc_similarity *s, const double uv[2], double xy[2])
{
    double det = s->a[0] * s->a[3] - s->a[1] * s->a[2];
    double u = uv[0] - s->t[0], v = uv[1] - s->t[1];
    xy[0] = (s->a[3] * u - s->a[1] * v) / det;
    xy[1] = (-s->a[2] * u + s->a[0] * v) / det;
}

static void similarity_set(mc_similarity *s, double scale, double theta, int mirrored, double tu, double tv)
{
    double c = cos(theta), sn = sin(theta), m = mirrored ? -1 : 1;
    /* scale R(theta) diag(m, -1) */
    s->a[0] = scale * c * m;
    s->a[1] = scale * sn;
    s->a[2] = scale * sn * m;
    s->a[3] = -scale * c;
    s->t[0] = tu;
    s->t[1] = tv;
    s->scale = scale;
    s->rotation_deg = theta * 180 / M_PI;
    s->mirrored = mirrored;
}

double mc__resample_closed(const double *xy, size_t n, size_t K, double *out)
{
    double P = 0;
    for (size_t i = 0; i < n; i++) {
        size_t j = (i + 1) % n;
        P += hypot(xy[2 * j] - xy[2 * i], xy[2 * j + 1] - xy[2 * i + 1]);
    }
    double step = P / (double)K, acc = 0;
    size_t seg = 0;
    double seg_len = hypot(xy[2] - xy[0], xy[3] - xy[1]);
    for (size_t k = 0; k < K; k++) {
        double s = k * step;
        while (acc + seg_len < s && seg + 1 < n) {
            acc += seg_len;
            seg++;
            size_t j = (seg + 1) % n;
            seg_len = hypot(xy[2 * j] - xy[2 * seg], xy[2 * j + 1] - xy[2 * seg + 1]);
        }
        size_t j = (seg + 1) % n;
        double t = seg_len > 0 ? (s - acc) / seg_len : 0;
        if (t > 1)
            t = 1;
        out[2 * k] = xy[2 * seg] + t * (xy[2 * j] - xy[2 * seg]);
        out[2 * k + 1] = xy[2 * seg + 1] + t * (xy[2 * j + 1] - xy[2 * seg + 1]);
    }
    return P;
}

int mc__aligned_ccw(const double *xy, size_t n, const mc_similarity *sim, double **uv_out, size_t **order_out)
{
    double *uv = malloc(2 * n * sizeof *uv);
    size_t *order = malloc(n * sizeof *order);
    if (!uv || !order) {
        free(uv);
        free(order);
        *uv_out = NULL;
        *order_out = NULL;
        return -1;
    }
    /* the orientation of the mapped contour: A's determinant flips the image's */
    double det = sim->a[0] * sim->a[3] - sim->a[1] * sim->a[2];
    int rev = (mc__polygon_area(xy, n) * det) < 0;
    for (size_t i = 0; i < n; i++) {
        order[i] = rev ? (n - i) % n : i; /* reversed, the first point kept */
        mc_similarity_apply(sim, xy + 2 * order[i], uv + 2 * i);
    }
    *uv_out = uv;
    *order_out = order;
    return 0;
}

double mc__polyline_distance(const double *poly, size_t n, const double p[2], size_t *seg, double *tpar)
{
    double best = INFINITY;
    for (size_t i = 0; i < n; i++) {
        size_t j = (i + 1) % n;
        double ax = poly[2 * i], ay = poly[2 * i + 1], dx = poly[2 * j] - ax, dy = poly[2 * j + 1] - ay;
        double l2 = dx * dx + dy * dy;
        double t = l2 > 0 ? ((p[0] - ax) * dx + (p[1] - ay) * dy) / l2 : 0;
        t = t < 0 ? 0 : t > 1 ? 1 : t;
        double ex = ax + t * dx - p[0], ey = ay + t * dy - p[1], d = ex * ex + ey * ey;
        if (d < best) {
            best = d;
            if (seg)
                *seg = i;
            if (tpar)
                *tpar = t;
        }
    }
    return sqrt(best);
}

/* angle of the principal axis of a point set (its direction modulo pi) */
static double principal_angle(const double *x, size_t n)
{
    double cx = 0, cy = 0, sxx = 0, sxy = 0, syy = 0;
    for (size_t i = 0; i < n; i++) {
        cx += x[2 * i];
        cy += x[2 * i + 1];
    }
    cx /= (double)n;
    cy /= (double)n;
    for (size_t i = 0; i < n; i++) {
        double a = x[2 * i] - cx, b = x[2 * i + 1] - cy;
        sxx += a * a;
        sxy += a * b;
        syy += b * b;
    }
    return 0.5 * atan2(2 * sxy, sxx - syy);
}

typedef struct icp_pair {
    double d2;
    size_t i, j;
} icp_pair;

static int by_d2(const void *a, const void *b)
{
    double x = ((const icp_pair *)a)->d2, y = ((const icp_pair *)b)->d2;
    return x < y ? -1 : x > y;
}

/* one facing: q are the image points with y up and x mirrored if asked (K points),
 * T the template (M points). Returns the trimmed RMS. */
static double icp(const double *q, size_t K, const double *T, size_t M, const mc_align_params *p, double tumin,
                  double tumax, double tvmin, int mirrored, double img_scale_hint, double theta0, mc_similarity *out,
                  icp_pair *pairs)
{
    double theta = theta0, s = img_scale_hint;
    double *x = malloc(2 * K * sizeof *x);
    if (!x)
        return INFINITY;
    /* start: the scale by mode, the boxes' u centres and v bottoms (or centres) together */
    double qumin = INFINITY, qumax = -INFINITY, qvmin = INFINITY, qvmax = -INFINITY;
    double c0 = cos(theta0), s0 = sin(theta0);
    for (size_t i = 0; i < K; i++) {
        double ru = c0 * q[2 * i] - s0 * q[2 * i + 1], rv = s0 * q[2 * i] + c0 * q[2 * i + 1];
        qumin = fmin(qumin, ru);
        qumax = fmax(qumax, ru);
        qvmin = fmin(qvmin, rv);
        qvmax = fmax(qvmax, rv);
    }
    if (p->scale_mode == MC_SCALE_LENGTH || p->scale_mode == MC_SCALE_WHEELBASE || p->scale_mode == MC_SCALE_FREE)
        s = (tumax - tumin) / (qumax - qumin);
    double tu = 0.5 * (tumin + tumax) - s * 0.5 * (qumin + qumax);
    double tv = tvmin - s * qvmin;
    if (!p->anchor_bottom) {
        double tvmax = -INFINITY;
        for (size_t j = 0; j < M; j++)
            tvmax = fmax(tvmax, T[2 * j + 1]);
        tv = 0.5 * (tvmin + tvmax) - s * 0.5 * (qvmin + qvmax);
    }
    int iters = p->iterations > 0 ? p->iterations : 20;
    double maxrot = (p->max_rotation_deg > 0 ? p->max_rotation_deg : 10) * M_PI / 180;
    double rms = INFINITY;
    for (int it = 0; it <= iters; it++) {
        double c = cos(theta), sn = sin(theta);
        for (size_t i = 0; i < K; i++) {
            x[2 * i] = s * (c * q[2 * i] - sn * q[2 * i + 1]) + tu;
            x[2 * i + 1] = s * (sn * q[2 * i] + c * q[2 * i + 1]) + tv;
        }
#pragma omp parallel for schedule(static) if (K * M > 20000)
        for (size_t i = 0; i < K; i++) {
            double bd = INFINITY;
            size_t bj = 0;
            for (size_t j = 0; j < M; j++) {
                double dx = T[2 * j] - x[2 * i], dy = T[2 * j + 1] - x[2 * i + 1], d = dx * dx + dy * dy;
                if (d < bd) {
                    bd = d;
                    bj = j;
                }
            }
            pairs[i].d2 = bd;
            pairs[i].i = i;
            pairs[i].j = bj;
        }
        qsort(pairs, K, sizeof *pairs, by_d2);
        size_t keep = K - K / 10;
        double acc = 0;
        for (size_t k = 0; k < keep; k++)
            acc += pairs[k].d2;
        rms = sqrt(acc / (double)keep);
        if (it == iters)
            break;
        /* the similarity update on the kept pairs: centroids, then rotation and scale */
        double qc[2] = {0, 0}, pc[2] = {0, 0};
        for (size_t k = 0; k < keep; k++) {
            const double *a = q + 2 * pairs[k].i, *b = T + 2 * pairs[k].j;
            qc[0] += a[0];
            qc[1] += a[1];
            pc[0] += b[0];
            pc[1] += b[1];
        }
        qc[0] /= (double)keep;
        qc[1] /= (double)keep;
        pc[0] /= (double)keep;
        pc[1] /= (double)keep;
        double h00 = 0, h01 = 0, h10 = 0, h11 = 0, qq = 0;
        for (size_t k = 0; k < keep; k++) {
            const double *a = q + 2 * pairs[k].i, *b = T + 2 * pairs[k].j;
            double ax = a[0] - qc[0], ay = a[1] - qc[1], bx = b[0] - pc[0], by = b[1] - pc[1];
            h00 += ax * bx;
            h01 += ax * by;
            h10 += ay * bx;
            h11 += ay * by;
            qq += ax * ax + ay * ay;
        }
        if (p->rotate) {
            theta = atan2(h01 - h10, h00 + h11);
            double dth = remainder(theta - theta0, 2 * M_PI);
            if (dth > maxrot)
                dth = maxrot;
            if (dth < -maxrot)
                dth = -maxrot;
            theta = theta0 + dth;
        }
        c = cos(theta);
        sn = sin(theta);
        if (p->scale_mode == MC_SCALE_FREE && qq > 0)
            s = (c * (h00 + h11) + sn * (h01 - h10)) / qq;
        else if (p->scale_mode != MC_SCALE_CALIB) {
            /* keep the length along u under the current rotation */
            double lo = INFINITY, hi = -INFINITY;
            for (size_t i = 0; i < K; i++) {
                double u = c * q[2 * i] - sn * q[2 * i + 1];
                lo = fmin(lo, u);
                hi = fmax(hi, u);
            }
            s = (tumax - tumin) / (hi - lo);
        }
        tu = pc[0] - s * (c * qc[0] - sn * qc[1]);
        tv = pc[1] - s * (sn * qc[0] + c * qc[1]);
        if (p->anchor_bottom) {
            double lo = INFINITY;
            for (size_t i = 0; i < K; i++)
                lo = fmin(lo, s * (sn * q[2 * i] + c * q[2 * i + 1]));
            tv = tvmin - lo;
        }
    }
    free(x);
    /* q was (m x, -y): uv = s R q + t */
    similarity_set(out, s, theta, mirrored, tu, tv);
    return rms;
}

/* Which end of a side view is its front: the top of its outline, over the first and
 * the last 30 % of its length, one mean height each (v up; `down`: the points' y runs
 * down, as an image's). Returns (last - first) / height: over 0 the first end is lower
 * (a car's hood: the front), under 0 the last. */
static double low_end(const double *pts, size_t n, int down)
{
    enum { B = 50 };
    double top[B], umin = INFINITY, umax = -INFINITY, vmin = INFINITY, vmax = -INFINITY;
    for (size_t i = 0; i < n; i++) {
        double v = down ? -pts[2 * i + 1] : pts[2 * i + 1];
        umin = fmin(umin, pts[2 * i]);
        umax = fmax(umax, pts[2 * i]);
        vmin = fmin(vmin, v);
        vmax = fmax(vmax, v);
    }
    if (!(umax > umin) || !(vmax > vmin))
        return 0;
    for (int b = 0; b < B; b++)
        top[b] = -INFINITY;
    for (size_t i = 0; i < n; i++) {
        int b = (int)((pts[2 * i] - umin) / (umax - umin) * B);
        b = b < 0 ? 0 : b > B - 1 ? B - 1 : b;
        double v = down ? -pts[2 * i + 1] : pts[2 * i + 1];
        top[b] = fmax(top[b], v);
    }
    double a = 0, z = 0;
    int na = 0, nz = 0;
    for (int b = 0; b < B; b++) {
        if (!isfinite(top[b]))
            continue;
        if (b < 15) {
            a += top[b];
            na++;
        } else if (b >= B - 15) {
            z += top[b];
            nz++;
        }
    }
    return na && nz ? (z / nz - a / na) / (vmax - vmin) : 0;
}

mc_status mc_align(const double *xy, size_t n, const mc_polygon *tmpl, const mc_align_params *params,
                   mc_similarity *out, double *rms_out)
{
    if (!xy || n < 8 || !tmpl || tmpl->count < 8 || !out)
        return MC_ERR_INVALID_ARG;
    mc_align_params p;
    memset(&p, 0, sizeof p);
    if (params)
        p = *params;
    if (p.scale_mode < MC_SCALE_LENGTH || p.scale_mode > MC_SCALE_FREE || p.facing < MC_FACING_AUTO ||
        p.facing > MC_FACING_MIRRORED)
        return MC_ERR_INVALID_ARG;
    if (p.scale_mode == MC_SCALE_CALIB && !(p.units_per_px > 0 && isfinite(p.units_per_px)))
        return MC_ERR_NUMERIC;
    for (size_t i = 0; i < 2 * n; i++)
        if (!isfinite(xy[i]))
            return MC_ERR_NUMERIC;
    const size_t K = 400, M = 800;
    double *q = malloc(2 * K * sizeof *q), *img = malloc(2 * K * sizeof *img), *T = malloc(2 * M * sizeof *T);
    icp_pair *pairs = malloc(K * sizeof *pairs);
    mc_status st = MC_OK;
    if (!q || !img || !T || !pairs) {
        st = MC_ERR_NOMEM;
        goto done;
    }
    double Pimg = mc__resample_closed(xy, n, K, img);
    mc__resample_closed(tmpl->uv, tmpl->count, M, T);
    double tumin = INFINITY, tumax = -INFINITY, tvmin = INFINITY;
    for (size_t j = 0; j < M; j++) {
        tumin = fmin(tumin, T[2 * j]);
        tumax = fmax(tumax, T[2 * j]);
        tvmin = fmin(tvmin, T[2 * j + 1]);
    }
    double xmin = INFINITY, xmax = -INFINITY;
    for (size_t i = 0; i < K; i++) {
        xmin = fmin(xmin, img[2 * i]);
        xmax = fmax(xmax, img[2 * i]);
    }
    if (!(Pimg > 0) || !(xmax > xmin) || !(tumax > tumin)) {
        st = MC_ERR_NUMERIC;
        goto done;
    }
    /* a free orientation (a leaf on the table): start from the angle between the two
     * contours' principal axes, both ways round; else from level */
    int free_turn = p.rotate && p.max_rotation_deg >= 90;
    /* facing, in a side view: where both outlines have one end clearly lower than the other
     * (a car's hood against its tail: 8 % of the height or more), the lower ends match;
     * else (a box, a pickup with its bed as low as its hood) the better fit decides */
    int only = -1;
    if (p.facing == MC_FACING_AUTO && !free_turn) {
        double ci = low_end(img, K, 1), ct = low_end(T, M, 0);
        if (fabs(ci) >= 0.08 && fabs(ct) >= 0.08)
            only = (ci > 0) != (ct > 0);
    }
    double best = INFINITY;
    for (int mir = 0; mir < 2; mir++) {
        if ((p.facing == MC_FACING_SAME && mir) || (p.facing == MC_FACING_MIRRORED && !mir) || (only >= 0 && mir != only))
            continue;
        for (size_t i = 0; i < K; i++) {
            q[2 * i] = mir ? -img[2 * i] : img[2 * i];
            q[2 * i + 1] = -img[2 * i + 1];
        }
        double th0 = 0;
        if (free_turn)
            th0 = principal_angle(T, M) - principal_angle(q, K);
        for (int flip = 0; flip < (free_turn ? 2 : 1); flip++) {
            mc_similarity s;
            mc_align_params pp = p;
            if (free_turn)
                pp.max_rotation_deg = 30; /* around each start */
            double r = icp(q, K, T, M, &pp, tumin, tumax, tvmin, mir, p.units_per_px, th0 + flip * M_PI, &s, pairs);
            if (r < best) {
                best = r;
                *out = s;
            }
        }
    }
    if (!isfinite(best))
        st = MC_ERR_NUMERIC;
    else if (rms_out)
        *rms_out = best;
done:
    free(q);
    free(img);
    free(T);
    free(pairs);
    return st;
}
