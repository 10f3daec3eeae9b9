/* Feature point assignment: each template code on the image contour. Sharp codes
 * (bumper corners, arch ends, a leaf's tip) anchor at the photo's corners near where
 * the box-normalised template has them. The codes between two anchors are the corners
 * of the control polygon of a quadratic B-spline fitted to that stretch (started from
 * the best polyline through it, with the template's proportions as a weak prior; a code
 * whose corner the photo lacks is left out and placed by arc length, the corners kept
 * going to the codes whose places in the template's stretch fit theirs), each at the
 * half-turn point of its rounded corner; a single code between two anchors goes to its
 * half-turn point on the contour itself. Contour order is kept, each hit gets a
 * confidence, user pins override. Depends on mc/morph.h and LAPACKE. */
#include "morph_internal.h"

#include <lapacke.h>
#include <math.h>
#include <stdint.h>
/* the tuning, measured on the generated studio cars (tests/core/morph/test_fit.c) */
enum { SHARP_DEG = 30 };               /* a template turn that makes a corner an anchor candidate */
static const double APEX_REACH = 0.01; /* of the perimeter, around the guess */
static const double STRONG_FRAC = 0.7; /* the photo's corner must be this sharp to anchor */
static const double PHI_W = 0.01;      /* weight of the template's proportions in the polyline fit */
static const double COLLAPSE = 0.15;   /* two codes closer than this of the template's spacing: one goes */
#include <stdlib.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* turning angle (degrees, positive left) at every point between the chords to the
 * points half a window back and ahead along the closed polygon */
static void turning(const double *uv, size_t n, const double *cum, double P, double half, double *turn)
{
    (void)P;
    for (size_t i = 0; i < n; i++) {
        /* points at arc distance `half` before and after i, by bisection on cum */
        double pt[2][2];
        for (int side = 0; side < 2; side++) {
            double s;
            size_t lo = mc__arc_segment(cum, n, cum[i] + (side ? half : -half), &s);
            size_t j = (lo + 1) % n;
            double seg = cum[lo + 1] - cum[lo], t = seg > 0 ? (s - cum[lo]) / seg : 0;
            pt[side][0] = uv[2 * lo] + t * (uv[2 * j] - uv[2 * lo]);
            pt[side][1] = uv[2 * lo + 1] + t * (uv[2 * j + 1] - uv[2 * lo + 1]);
        }
        double v1[2] = {uv[2 * i] - pt[0][0], uv[2 * i + 1] - pt[0][1]};
        double v2[2] = {pt[1][0] - uv[2 * i], pt[1][1] - uv[2 * i + 1]};
        turn[i] = atan2(v1[0] * v2[1] - v1[1] * v2[0], v1[0] * v2[0] + v1[1] * v2[1]) * 180 / M_PI;
    }
}

/* value of a per-point signal at arc position s (wrapped), linearly between points */
static double sample(const double *sig, const double *cum, size_t n, double P, double s)
{
    (void)P;
    size_t lo = mc__arc_segment(cum, n, s, &s);
    double seg = cum[lo + 1] - cum[lo], t = seg > 0 ? (s - cum[lo]) / seg : 0;
    return sig[lo] + t * (sig[(lo + 1) % n] - sig[lo]);
}

/* unit tangent at arc position s: the chord from s - d to s + d */
static void tangent(const double *uv, const double *cum, size_t n, double P, double s, double d, double *t);

/* the turn (degrees, positive left) of a polygon at pv between pa and pb */
static double corner_turn(const double *pa, const double *pv, const double *pb)
{
    double e1[2] = {pv[0] - pa[0], pv[1] - pa[1]}, e2[2] = {pb[0] - pv[0], pb[1] - pv[1]};
    return atan2(e1[0] * e2[1] - e1[1] * e2[0], e1[0] * e2[0] + e1[1] * e2[1]) * 180 / M_PI;
}

/* a polygon's turn tp against the sense of the template's turn tt (a turn of 3 deg or
 * less has no sense, nor one near 180 deg: a blunt end between two legs that meet) */
static int against(double tp, double tt)
{
    return (tp > 0) != (tt > 0) && fabs(tp) > 3 && fabs(tp) < 170;
}

/* index of the contour point nearest arc position s */
static size_t at_arc(const double *cum, size_t n, double P, double s)
{
    (void)P;
    size_t lo = mc__arc_segment(cum, n, s, &s);
    return (lo + 1 < n && cum[lo + 1] - s < s - cum[lo]) ? lo + 1 : lo;
}

static void tangent(const double *uv, const double *cum, size_t n, double P, double s, double d, double *t)
{
    size_t a = at_arc(cum, n, P, s - d), b = at_arc(cum, n, P, s + d);
    double x = uv[2 * b] - uv[2 * a], y = uv[2 * b + 1] - uv[2 * a + 1], l = hypot(x, y);
    t[0] = l > 0 ? x / l : 1;
    t[1] = l > 0 ? y / l : 0;
}

/* sum of squared distances of samples i..j to the line through samples i and j */
static double seg_err(const double *x, const double *y, const double *sx, const double *sy, const double *sxx,
                      const double *syy, const double *sxy, size_t i, size_t j)
{
    if (j <= i + 1)
        return 0;
    double ax = x[i] - x[0], ay = y[i] - y[0], dx = x[j] - x[i], dy = y[j] - y[i], l = hypot(dx, dy);
    if (l <= 0)
        return 0;
    double nx = -dy / l, ny = dx / l, m = (double)(j - i + 1);
    /* sum over q of ((p_q - a) . n)^2 with p relative to sample 0 */
    double Sx = sx[j + 1] - sx[i], Sy = sy[j + 1] - sy[i], Sxx = sxx[j + 1] - sxx[i], Syy = syy[j + 1] - syy[i],
           Sxy = sxy[j + 1] - sxy[i];
    double c = ax * nx + ay * ny;
    double e = nx * nx * Sxx + ny * ny * Syy + 2 * nx * ny * Sxy - 2 * c * (nx * Sx + ny * Sy) + m * c * c;
    return e > 0 ? e : 0;
}

/* The best polyline (least squares) through the stretch of the closed contour from
 * arc position s0 over len, with k inner vertices: their contour indices into vert, in
 * order. The stretch is sampled at up to 240 points; a piece's error is the sum of the
 * squared distances of its samples to the chord (by prefix sums, O(1) each), and the
 * pieces are chosen by dynamic programming. Returns 0, -1 when out of memory. */
static int polyline_fit(const double *uv, const double *cum, size_t n, double P, double s0, double len, size_t k,
                        const double *phi, size_t *vert)
{
    size_t N = 240;
    double *x = malloc(N * sizeof *x), *y = malloc(N * sizeof *y);
    double *S = malloc(6 * (N + 1) * sizeof *S), *E = malloc((k + 1) * N * sizeof *E);
    size_t *from = malloc((k + 1) * N * sizeof *from);
    if (!x || !y || !S || !E || !from) {
        free(x);
        free(y);
        free(S);
        free(E);
        free(from);
        return -1;
    }
    for (size_t i = 0; i < N; i++) {
        double s = s0 + len * (double)i / (double)(N - 1);
        size_t q = at_arc(cum, n, P, s);
        x[i] = uv[2 * q];
        y[i] = uv[2 * q + 1];
    }
    /* prefix sums of x, y, xx, yy, xy (relative to the first point, for precision) */
    double *sx = S, *sy = S + N + 1, *sxx = S + 2 * (N + 1), *syy = S + 3 * (N + 1), *sxy = S + 4 * (N + 1);
    sx[0] = sy[0] = sxx[0] = syy[0] = sxy[0] = 0;
    for (size_t i = 0; i < N; i++) {
        double a = x[i] - x[0], b = y[i] - y[0];
        sx[i + 1] = sx[i] + a;
        sy[i + 1] = sy[i] + b;
        sxx[i + 1] = sxx[i] + a * a;
        syy[i + 1] = syy[i] + b * b;
        sxy[i + 1] = sxy[i] + a * b;
    }
    /* errors in units of (1 % of the stretch)^2 per sample; each vertex also pays for
     * straying from where the template has it (phi: fraction of the stretch) */
    double unit = 1.0 / ((double)N * (0.01 * len) * (0.01 * len));
#define ERR(i, j) (unit * seg_err(x, y, sx, sy, sxx, syy, sxy, i, j))
#define PRIOR(v, i)                                                                                                    \
    (PHI_W * ((double)(i) / (double)(N - 1) - phi[(v)-1]) * ((double)(i) / (double)(N - 1) - phi[(v)-1]) /             \
     (0.05 * 0.05))
    for (size_t j = 0; j < N; j++) {
        E[j] = ERR(0, j);
        from[j] = 0;
    }
    for (size_t v = 1; v <= k; v++)
        for (size_t j = 0; j < N; j++) {
            double best = INFINITY;
            size_t bi = 0;
            for (size_t i = v; i < j; i++) {
                double e = E[(v - 1) * N + i] + ERR(i, j) + PRIOR(v, i);
                if (e < best) {
                    best = e;
                    bi = i;
                }
            }
            E[v * N + j] = best;
            from[v * N + j] = bi;
        }
#undef ERR
#undef PRIOR
    size_t j = N - 1;
    for (size_t v = k; v >= 1; v--) {
        size_t i = from[v * N + j];
        double s = s0 + len * (double)i / (double)(N - 1);
        vert[v - 1] = at_arc(cum, n, P, s);
        j = i;
    }
    free(x);
    free(y);
    free(S);
    free(E);
    free(from);
    return 0;
}

/* The profile model: the uniform quadratic B-spline over D[0] .. D[K + 1] (the control
 * polygon with each end doubled, as corner cutting that keeps the ends makes it: a
 * straight run from each end to the middle of its leg). Piece j (1..K) is the quadratic
 * Bezier from the midpoint of D[j - 1] and D[j], over D[j], to the midpoint of D[j] and
 * D[j + 1]. */
static void bspline_piece(const double (*D)[2], size_t j, double q0[2], double q2[2])
{
    for (int d = 0; d < 2; d++) {
        q0[d] = 0.5 * (D[j - 1][d] + D[j][d]);
        q2[d] = 0.5 * (D[j][d] + D[j + 1][d]);
    }
}

/* Newton steps from *t on the squared distance of x to piece j; returns the squared
 * distance at the refined *t (never worse than at the start). */
static double foot_newton(const double (*D)[2], const double x[2], size_t j, double *t)
{
    double q0[2], q2[2], u = *t;
    bspline_piece(D, j, q0, q2);
    const double *c = D[j];
    double a[2] = {q0[0] - 2 * c[0] + q2[0], q0[1] - 2 * c[1] + q2[1]};
    double cur = INFINITY;
    for (int it = 0; it < 6; it++) {
        double b0 = (1 - u) * (1 - u), b1 = 2 * u * (1 - u), b2 = u * u;
        double px = b0 * q0[0] + b1 * c[0] + b2 * q2[0] - x[0], py = b0 * q0[1] + b1 * c[1] + b2 * q2[1] - x[1];
        double d = px * px + py * py;
        if (d >= cur)
            break; /* no better: the last u stands */
        cur = d;
        *t = u;
        double dx = 2 * (1 - u) * (c[0] - q0[0]) + 2 * u * (q2[0] - c[0]);
        double dy = 2 * (1 - u) * (c[1] - q0[1]) + 2 * u * (q2[1] - c[1]);
        double g = px * dx + py * dy, h = dx * dx + dy * dy + 2 * (px * a[0] + py * a[1]);
        if (!(h > 0))
            break;
        u -= g / h;
        u = u < 0 ? 0 : u > 1 ? 1 : u;
    }
    return cur;
}

/* A designer's profile is a polygon of character lines with rounded corners: the
 * smooth curve of a quadratic B-spline over a few control vertices, each corner's
 * rounding running from the middle of one leg to the middle of the next. This fits that
 * control polygon to the stretch of the contour from arc position s0 over len, its two
 * ends held at the stretch's ends, with the k inner vertices V (aligned units; in: a
 * start such as the best polyline's vertices, out: the fit). Each round takes every
 * sample's nearest curve point and solves for the vertices that bring the curve's
 * tangent lines there onto the samples (squared-distance minimisation, damped as
 * Levenberg-Marquardt: a round that does not lower the error is undone and the next
 * step damped harder). Returns the RMS distance of the stretch's samples to the fitted
 * curve, or -1 when out of memory or degenerate. */
static double corner_polygon_fit(const double *uv, const double *cum, size_t n, double P, double s0, double len,
                                 size_t k, double (*V)[2])
{
    enum { NS = 160, NT = 24, ROUNDS = 60 };
    const double TANG = 0.001; /* weight of the error along the tangent: a little, for stability */
    const size_t K = k + 2;    /* pieces */
    double (*D)[2] = malloc((K + 2) * sizeof *D), (*X)[2] = malloc(NS * sizeof *X);
    size_t K2 = 2 * k;
    double *A = malloc(2 * K2 * K2 * sizeof *A), *bb = malloc(2 * K2 * sizeof *bb), (*Vb)[2] = malloc(k * sizeof *Vb);
    double ft[NS];
    size_t fp[NS];
    if (!D || !X || !A || !bb || !Vb) {
        free(D);
        free(X);
        free(A);
        free(bb);
        free(Vb);
        return -1;
    }
    double *Ab = A + K2 * K2, *bbb = bb + K2; /* the accepted round's system */
    for (size_t j = 0; j < NS; j++) {
        size_t q = at_arc(cum, n, P, s0 + len * (double)j / (NS - 1));
        X[j][0] = uv[2 * q];
        X[j][1] = uv[2 * q + 1];
    }
    /* D: the first end twice, the k vertices, the last end twice */
    memcpy(D[0], X[0], sizeof D[0]);
    memcpy(D[1], X[0], sizeof D[0]);
    memcpy(D[K], X[NS - 1], sizeof D[0]);
    memcpy(D[K + 1], X[NS - 1], sizeof D[0]);
    memcpy(D + 2, V, k * sizeof *D);
    double mu = 1e-3, rmsb = INFINITY;
    for (int round = 0; round <= ROUNDS; round++) {
        memset(A, 0, K2 * K2 * sizeof *A);
        memset(bb, 0, K2 * sizeof *bb);
        double e2 = 0;
        for (size_t j = 0; j < NS; j++) {
            /* the nearest curve point: the previous round's foot followed, and every
             * fourth round also searched afresh on a coarse grid of every piece; refined
             * by Newton (into the next piece at a piece's end) */
            double best = INFINITY, bt = 0;
            size_t bp = 1;
            for (size_t i = 1; i <= K && round % 4 == 0; i++) {
                double q0[2], q2[2];
                bspline_piece((const double (*)[2])D, i, q0, q2);
                for (int t = 0; t <= NT; t++) {
                    double u = (double)t / NT, b0 = (1 - u) * (1 - u), b1 = 2 * u * (1 - u), b2 = u * u;
                    double x = b0 * q0[0] + b1 * D[i][0] + b2 * q2[0], y = b0 * q0[1] + b1 * D[i][1] + b2 * q2[1];
                    double d = (x - X[j][0]) * (x - X[j][0]) + (y - X[j][1]) * (y - X[j][1]);
                    if (d < best) {
                        best = d;
                        bt = u;
                        bp = i;
                    }
                }
            }
            if (round % 4 != 0) {
                bp = fp[j];
                bt = ft[j];
            }
            best = foot_newton((const double (*)[2])D, X[j], bp, &bt);
            if (round % 4 == 0 && round > 0) {
                double pt = ft[j], pd = foot_newton((const double (*)[2])D, X[j], fp[j], &pt);
                if (pd < best) {
                    best = pd;
                    bp = fp[j];
                    bt = pt;
                }
            }
            if ((bt >= 1 && bp < K) || (bt <= 0 && bp > 1)) {
                size_t np = bt >= 1 ? bp + 1 : bp - 1;
                double nt = bt >= 1 ? 0 : 1, nd = foot_newton((const double (*)[2])D, X[j], np, &nt);
                if (nd < best) {
                    best = nd;
                    bp = np;
                    bt = nt;
                }
            }
            fp[j] = bp;
            ft[j] = bt;
            e2 += best;
            if (round == ROUNDS)
                continue;
            /* the sample's weights on D[bp - 1], D[bp], D[bp + 1], and the metric of
             * its error: across the tangent, with a little along it */
            double q0[2], q2[2];
            bspline_piece((const double (*)[2])D, bp, q0, q2);
            double u = bt, b0 = (1 - u) * (1 - u), b1 = 2 * u * (1 - u), b2 = u * u;
            double tx = 2 * (1 - u) * (D[bp][0] - q0[0]) + 2 * u * (q2[0] - D[bp][0]);
            double ty = 2 * (1 - u) * (D[bp][1] - q0[1]) + 2 * u * (q2[1] - D[bp][1]), tl = hypot(tx, ty);
            tx = tl > 0 ? tx / tl : 1;
            ty = tl > 0 ? ty / tl : 0;
            double w[3] = {0.5 * b0, b1 + 0.5 * b0 + 0.5 * b2, 0.5 * b2};
            double r[2] = {X[j][0], X[j][1]};
            for (int a = 0; a < 3; a++) {
                size_t da = bp - 1 + (size_t)a;
                if (da < 2 || da > k + 1) { /* an end: known */
                    r[0] -= w[a] * D[da][0];
                    r[1] -= w[a] * D[da][1];
                }
            }
            double M[2][2] = {{ty * ty + TANG * tx * tx, -tx * ty + TANG * tx * ty},
                              {-tx * ty + TANG * tx * ty, tx * tx + TANG * ty * ty}};
            for (int a = 0; a < 3; a++) {
                size_t da = bp - 1 + (size_t)a;
                if (da < 2 || da > k + 1)
                    continue;
                for (int ca = 0; ca < 2; ca++) {
                    size_t ra = 2 * (da - 2) + (size_t)ca;
                    bb[ra] += w[a] * (M[ca][0] * r[0] + M[ca][1] * r[1]);
                    for (int b = 0; b < 3; b++) {
                        size_t db = bp - 1 + (size_t)b;
                        if (db < 2 || db > k + 1)
                            continue;
                        for (int cb = 0; cb < 2; cb++)
                            A[ra * K2 + 2 * (db - 2) + (size_t)cb] += w[a] * w[b] * M[ca][cb];
                    }
                }
            }
        }
        double rms = sqrt(e2 / NS);
        if (rms <= rmsb) {
            double gain = rmsb - rms;
            rmsb = rms;
            memcpy(Vb, D + 2, k * sizeof *Vb);
            memcpy(Ab, A, K2 * K2 * sizeof *A);
            memcpy(bbb, bb, K2 * sizeof *bb);
            mu = fmax(mu / 3, 1e-9);
            if (round > 0 && gain < 1e-9 * len)
                break; /* converged */
        } else {
            memcpy(D + 2, Vb, k * sizeof *Vb);
            memcpy(A, Ab, K2 * K2 * sizeof *A);
            memcpy(bb, bbb, K2 * sizeof *bb);
            mu *= 10;
        }
        if (round == ROUNDS)
            break;
        double tr = 0;
        for (size_t i = 0; i < K2; i++)
            tr += A[i * K2 + i] / (double)K2;
        double damp = mu * tr + 1e-12;
        for (size_t i = 0; i < K2; i++) {
            A[i * K2 + i] += damp;
            bb[i] += damp * D[2 + i / 2][i % 2];
        }
        /* (A symmetric and whole: column-major is the same matrix, no copy) */
        if (LAPACKE_dposv(LAPACK_COL_MAJOR, 'L', (lapack_int)K2, 1, A, (lapack_int)K2, bb, (lapack_int)K2) != 0) {
            rmsb = -1;
            break;
        }
        for (size_t i = 0; i < k; i++) {
            D[2 + i][0] = bb[2 * i];
            D[2 + i][1] = bb[2 * i + 1];
        }
    }
    memcpy(V, Vb, k * sizeof *Vb);
    free(D);
    free(X);
    free(A);
    free(bb);
    free(Vb);
    return rmsb;
}

/* v of a closed polygon's area centroid */
static double centroid_v(const double *xy, size_t n)
{
    double a = 0, cy = 0;
    for (size_t i = 0, j = n - 1; i < n; j = i++) {
        double c = xy[2 * j] * xy[2 * i + 1] - xy[2 * i] * xy[2 * j + 1];
        a += c;
        cy += (xy[2 * j + 1] + xy[2 * i + 1]) * c;
    }
    return a != 0 ? cy / (3 * a) : 0;
}

static double cumulative(const double *uv, size_t n, double *cum)
{
    cum[0] = 0;
    for (size_t i = 0; i < n; i++) {
        size_t j = (i + 1) % n;
        cum[i + 1] = cum[i] + hypot(uv[2 * j] - uv[2 * i], uv[2 * j + 1] - uv[2 * i + 1]);
    }
    return cum[n];
}

static void box(const double *uv, size_t n, double lo[2], double hi[2])
{
    lo[0] = lo[1] = INFINITY;
    hi[0] = hi[1] = -INFINITY;
    for (size_t i = 0; i < n; i++)
        for (int d = 0; d < 2; d++) {
            lo[d] = fmin(lo[d], uv[2 * i + d]);
            hi[d] = fmax(hi[d], uv[2 * i + d]);
        }
}

mc_status mc_features_assign(const mc_template_profile *prof, const double *xy, size_t n, const mc_similarity *sim,
                             const mc_feature_pin *pins, size_t pin_count, mc_feature_hit *out, size_t *bad_pin)
{
    if (!prof || !xy || n < 8 || !sim || !out || (pin_count && !pins))
        return MC_ERR_INVALID_ARG;
    size_t F = prof->feature_count, M = prof->contour.count;
    if (F == 0)
        return MC_OK;
    for (size_t k = 0; k < pin_count; k++) {
        size_t f = 0;
        while (f < F && strcmp(prof->features[f].name, pins[k].name) != 0)
            f++;
        if (f == F || !isfinite(pins[k].xy[0]) || !isfinite(pins[k].xy[1])) {
            if (bad_pin)
                *bad_pin = k;
            return MC_ERR_INVALID_ARG;
        }
    }
    double *uv = NULL;
    size_t *order = NULL;
    if (mc__aligned_ccw(xy, n, sim, &uv, &order))
        return MC_ERR_NOMEM;
    const double *T = prof->contour.uv;
    double *cum = malloc((n + 1) * sizeof *cum), *tcum = malloc((M + 1) * sizeof *tcum);
    double *turn = malloc(n * sizeof *turn), *tturn = malloc(M * sizeof *tturn);
    size_t *idx = malloc(F * sizeof *idx);
    double *conf = malloc(F * sizeof *conf);
    int *pinned = calloc(F, sizeof *pinned);
    mc_status st = MC_OK;
    if (!cum || !tcum || !turn || !tturn || !idx || !conf || !pinned) {
        st = MC_ERR_NOMEM;
        goto done;
    }
    double P = cumulative(uv, n, cum), PT = cumulative(T, M, tcum);
    turning(uv, n, cum, P, 0.01 * P, turn);
    turning(T, M, tcum, PT, 0.01 * PT, tturn);
    double ilo[2], ihi[2], tlo[2], thi[2];
    box(uv, n, ilo, ihi);
    box(T, M, tlo, thi);
    double isz[2] = {ihi[0] - ilo[0], ihi[1] - ilo[1]}, tsz[2] = {thi[0] - tlo[0], thi[1] - tlo[1]};
    /* across, about the area centroid: a body's axis (a leaf's midrib) stays the axis
     * when the two are of different heights or one is lopsided */
    ilo[1] = centroid_v(uv, n) - 0.5 * isz[1];
    tlo[1] = centroid_v(T, M) - 0.5 * tsz[1];
    if (!(isz[0] > 0 && isz[1] > 0 && tsz[0] > 0 && tsz[1] > 0)) {
        st = MC_ERR_NUMERIC;
        goto done;
    }
    /* 1. the template's strong features (a turn of SHARP_DEG or more over +-1 % of the
     * perimeter: bumper corners, arch ends, a leaf's tip) by position, then at the
     * sharpest turn of the same sense within 2 % of the perimeter */
    int *strong = calloc(F, sizeof *strong), *by_arc = calloc(F, sizeof *by_arc), *fitted = calloc(F, sizeof *fitted);
    if (!strong || !by_arc || !fitted) {
        free(strong);
        free(by_arc);
        free(fitted);
        st = MC_ERR_NOMEM;
        goto done;
    }
    size_t nstrong = 0;
    for (size_t f = 0; f < F; f++) {
        const mc_feature *tf = &prof->features[f];
        double tt = tturn[tf->index < M ? tf->index : 0];
        double fn[2] = {(tf->uv[0] - tlo[0]) / tsz[0], (tf->uv[1] - tlo[1]) / tsz[1]};
        size_t bi = 0;
        double bd = INFINITY;
        for (size_t k = 0; k < n; k++) {
            double dx = (uv[2 * k] - ilo[0]) / isz[0] - fn[0], dy = (uv[2 * k + 1] - ilo[1]) / isz[1] - fn[1];
            if (dx * dx + dy * dy < bd) {
                bd = dx * dx + dy * dy;
                bi = k;
            }
        }
        idx[f] = bi;
        if (fabs(tt) < SHARP_DEG)
            continue;
        double top = -INFINITY;
        size_t bk = bi;
        for (size_t k = 0; k < n; k++) {
            double ds = fabs(cum[k] - cum[bi]);
            ds = fmin(ds, P - ds);
            double v = tt > 0 ? turn[k] : -turn[k];
            /* a tip or a bumper corner (60 deg or more) is unmistakable further away */
            if (ds <= (fabs(tt) >= 60 ? 0.04 : APEX_REACH) * P && v > top) {
                top = v;
                bk = k;
            }
        }
        if (top >= STRONG_FRAC * fabs(tt)) { /* as sharp in the photo: an anchor */
            idx[f] = bk;
            strong[f] = 1;
            nstrong++;
        }
    }
    /* a strong convex turn that the template rounds (a tail, a hood's front: most of
     * its turn lies outside +-0.2 % of the perimeter) is a corner of the control
     * polygon, not an end of it: it is fitted with the weak ones. (A concave notch, where
     * a wheel arch meets the sill, stays an end.) */
    {
        double *fine = malloc(M * sizeof *fine);
        if (!fine) {
            free(strong);
            free(by_arc);
            free(fitted);
            st = MC_ERR_NOMEM;
            goto done;
        }
        turning(T, M, tcum, PT, 0.002 * PT, fine);
        for (size_t f = 0; f < F && nstrong > 1; f++) {
            size_t ti = prof->features[f].index < M ? prof->features[f].index : 0;
            if (!strong[f] || tturn[ti] <= 0)
                continue;
            /* the sharpest fine turn of the same sense within +-0.5 % (an arch's end
             * sits next to its corner, not on it) */
            double peak = 0;
            for (size_t q = 0; q < M; q++) {
                double ds = fabs(tcum[q] - tcum[ti]);
                if (fmin(ds, PT - ds) <= 0.005 * PT)
                    peak = fmax(peak, tturn[ti] > 0 ? fine[q] : -fine[q]);
            }
            if (peak < 0.6 * fabs(tturn[ti])) {
                strong[f] = 0;
                nstrong--;
            }
        }
        free(fine);
    }
    /* 2. the weak features between two strong ones (a car's top line between its nose
     * and its tail, a leaf's blunt base): the image's stretch between them is
     * approximated by the best polyline with as many inner vertices as there are weak
     * features (least squares, by dynamic programming), the vertices in order */
    if (nstrong)
        for (size_t a = 0; a < F; a++) {
            if (!strong[a])
                continue;
            size_t b = (a + 1) % F, k = 0;
            while (!strong[b]) {
                b = (b + 1) % F;
                k++;
            }
            if (k == 0)
                continue;
            double s0 = cum[idx[a]], len = fmod(cum[idx[b]] - s0 + 2 * P, P);
            if (len <= 0)
                len = P;
            if (k > 30)
                continue; /* too many to fit: their positions stand */
            if (b == a) {
                /* one anchor (a leaf's tip): the way round is no polyline; each goes by
                 * arc length as the template has it */
                double t0 = tcum[prof->features[a].index];
                for (size_t q = 0; q < k; q++) {
                    double off = fmod(tcum[prof->features[(a + 1 + q) % F].index] - t0 + 2 * PT, PT);
                    idx[(a + 1 + q) % F] = at_arc(cum, n, P, s0 + off / PT * P);
                    by_arc[(a + 1 + q) % F] = 1;
                }
                continue;
            }
            /* a feature whose corner the photo lacks (a hatchback has no boot lid, so no
             * concave corner at the deck) takes a vertex of the wrong sense: it is left
             * out, the rest fitted again, and it goes by arc length between its
             * neighbours */
            /* a pass's result: the kept codes (act, na of them), their vertices (vert:
             * contour indices; V: the control polygon's, have_cp: it fits), the dropped
             * codes */
            struct {
                size_t act[32], na, vert[32];
                int dropped[32], ok, have_cp;
                double V[32][2];
            } ps = {.na = k}, first;
            double phi[32];
            double t0 = tcum[prof->features[a].index], tl = fmod(tcum[prof->features[b].index] - t0 + 2 * PT, PT);
            if (tl <= 0)
                tl = PT;
            /* A pass that ends without a control polygon that fits, two corners or more
             * kept and some dropped, has lost its way: it dropped corners on the word of
             * a polygon gone astray (on the Bronco, a boxy truck, a 6-vertex polygon
             * that zigzags back along the roof turned a real corner the wrong way, and
             * the roof's codes slid along it). It is run again, each fit after the first
             * also held to its vertices' order along the stretch, and the second pass
             * stands when it ends on a polygon that fits. */
            for (int strict = 0; strict < 2; strict++) {
                if (strict) { /* the first pass's result stands, should the second do no better */
                    first = ps;
                    memset(&ps, 0, sizeof ps);
                    ps.na = k;
                }
                for (int round = 0; round < (int)k && ps.na > 0; round++) {
                    ps.na = 0;
                    for (size_t q = 0; q < k; q++)
                        if (!ps.dropped[q]) {
                            ps.act[ps.na] = q;
                            phi[ps.na] = fmod(tcum[prof->features[(a + 1 + q) % F].index] - t0 + 2 * PT, PT) / tl;
                            ps.na++;
                        }
                    /* after a vertex was dropped from a good control polygon, the last
                     * polyline less that vertex stands (see below); else the best polyline */
                    if (!(round > 0 && ps.have_cp) && polyline_fit(uv, cum, n, P, s0, len, ps.na, phi, ps.vert))
                        break;
                    ps.ok = 1;
                    /* the control polygon, from two starts (the better fit kept): the
                     * polyline's vertices, and the contour points where the template's
                     * proportions put them */
                    double W[32][2];
                    for (size_t q = 0; q < ps.na; q++) {
                        size_t iq = at_arc(cum, n, P, s0 + phi[q] * len);
                        W[q][0] = uv[2 * iq];
                        W[q][1] = uv[2 * iq + 1];
                    }
                    /* after a vertex was dropped, the last fit less that vertex is the start */
                    if (!(round > 0 && ps.have_cp))
                        for (size_t q = 0; q < ps.na; q++) {
                            ps.V[q][0] = uv[2 * ps.vert[q]];
                            ps.V[q][1] = uv[2 * ps.vert[q] + 1];
                        }
                    /* (one corner between two ends, a wheel arch's top, is no polygon) */
                    double rv = ps.na >= 2 ? corner_polygon_fit(uv, cum, n, P, s0, len, ps.na, ps.V) : -1;
                    /* (the second start only when the first fits no better than a few px in a
                     * thousand of the stretch) */
                    double rw = ps.na >= 2 && !(rv >= 0 && rv < 1.5e-3 * len)
                                    ? corner_polygon_fit(uv, cum, n, P, s0, len, ps.na, W)
                                    : -1;
                    if (rw >= 0 && (rv < 0 || rw < rv)) {
                        rv = rw;
                        memcpy(ps.V, W, ps.na * sizeof ps.V[0]);
                    }
                    ps.have_cp = rv >= 0 && rv < 0.01 * len;
                    for (size_t q = 0, jprev = 0; q < ps.na && ps.have_cp; q++) {
                        /* a vertex far off the stretch (or, on the second pass, after a
                         * vertex was dropped, one nearer an earlier place on it than the
                         * vertex before): a fit gone astray */
                        double bd = INFINITY;
                        size_t bj = 0;
                        for (size_t j = 0; j <= 240; j++) {
                            size_t ij = at_arc(cum, n, P, s0 + len * (double)j / 240.0);
                            double dj = hypot(uv[2 * ij] - ps.V[q][0], uv[2 * ij + 1] - ps.V[q][1]);
                            if (dj < bd) {
                                bd = dj;
                                bj = j;
                            }
                        }
                        if (bd > 0.25 * len || (strict && round > 0 && bj < jprev))
                            ps.have_cp = 0;
                        jprev = bj;
                    }
                    /* each vertex's turn against the template's sense: the control
                     * polygon's, or the polyline's when the fit failed */
                    double worst = 0;
                    size_t wq = SIZE_MAX;
                    for (size_t q = 0; q < ps.na; q++) {
                        const double *pa, *pv, *pb;
                        if (ps.have_cp) {
                            pa = q ? ps.V[q - 1] : uv + 2 * idx[a];
                            pv = ps.V[q];
                            pb = q + 1 < ps.na ? ps.V[q + 1] : uv + 2 * idx[b];
                        } else {
                            pa = uv + 2 * (q ? ps.vert[q - 1] : idx[a]);
                            pv = uv + 2 * ps.vert[q];
                            pb = uv + 2 * (q + 1 < ps.na ? ps.vert[q + 1] : idx[b]);
                        }
                        double tp = corner_turn(pa, pv, pb);
                        double tt = tturn[prof->features[(a + 1 + ps.act[q]) % F].index];
                        if (against(tp, tt) && fabs(tp) > worst) {
                            worst = fabs(tp);
                            wq = ps.act[q];
                        }
                    }
                    /* two codes on one spot: a fit that slid a vertex onto its neighbour (the
                     * polygon then has a corner fewer than it claims, and the morph squeezes
                     * the template's panel between them to nothing: the Tesla's roof_front on
                     * its windscreen's base, 542 elements past an error limit). Two codes
                     * closer, for the stretch, than COLLAPSE of what the template has them:
                     * the one of the two that turns less in the template goes by arc length
                     * (an anchor stays) */
                    /* the pair r - 1, r; -1 and na: the anchors */
                    for (size_t r = 0; r <= ps.na && wq == SIZE_MAX; r++) {
                        const size_t l = r - 1;
                        if (l >= ps.na && r >= ps.na)
                            break; /* no code between the anchors */
                        const mc_feature *fl =
                            l < ps.na ? &prof->features[(a + 1 + ps.act[l]) % F] : &prof->features[a];
                        const mc_feature *fr =
                            r < ps.na ? &prof->features[(a + 1 + ps.act[r]) % F] : &prof->features[b];
                        const double *pl = l < ps.na ? (ps.have_cp ? ps.V[l] : uv + 2 * ps.vert[l]) : uv + 2 * idx[a];
                        const double *pr = r < ps.na ? (ps.have_cp ? ps.V[r] : uv + 2 * ps.vert[r]) : uv + 2 * idx[b];
                        if (hypot(pr[0] - pl[0], pr[1] - pl[1]) / len >=
                            COLLAPSE * hypot(fr->uv[0] - fl->uv[0], fr->uv[1] - fl->uv[1]) / tl)
                            continue;
                        if (l >= ps.na) /* the anchor stays */
                            wq = ps.act[r];
                        else if (r >= ps.na || fabs(tturn[fl->index]) <= fabs(tturn[fr->index]))
                            wq = ps.act[l];
                        else
                            wq = ps.act[r];
                    }
                    if (wq == SIZE_MAX)
                        break;
                    ps.dropped[wq] = 1;
                    if (ps.have_cp) { /* the fitted polygon and the polyline less the dropped vertex */
                        size_t o = 0;
                        for (size_t q = 0; q < ps.na; q++)
                            if (ps.act[q] != wq) {
                                memcpy(ps.V[o], ps.V[q], sizeof ps.V[0]);
                                ps.vert[o++] = ps.vert[q];
                            }
                    }
                }
                if (!strict && !(ps.ok && ps.na >= 2 && ps.na < k && !ps.have_cp))
                    break;
                if (strict && !(ps.ok && ps.have_cp))
                    ps = first;
            }
            if (!ps.ok)
                continue;
            for (size_t q = 0; q < ps.na; q++)
                idx[(a + 1 + ps.act[q]) % F] = ps.vert[q];
            /* the kept ones: at the half-turn points of the control polygon's rounded
             * corners */
            if (ps.na > 0 && ps.have_cp) {
                double D[36][2];
                memcpy(D[0], uv + 2 * idx[a], sizeof D[0]);
                memcpy(D[1], uv + 2 * idx[a], sizeof D[0]);
                memcpy(D + 2, ps.V, ps.na * sizeof ps.V[0]);
                memcpy(D[ps.na + 2], uv + 2 * idx[b], sizeof D[0]);
                memcpy(D[ps.na + 3], uv + 2 * idx[b], sizeof D[0]);
                size_t hit[32];
                double prev = -1;
                int good = 1;
                for (size_t q = 0; q < ps.na && good; q++) {
                    double q0[2], q2[2];
                    const double *c = D[q + 2];
                    bspline_piece((const double (*)[2])D, q + 2, q0, q2);
                    double e1[2] = {c[0] - q0[0], c[1] - q0[1]};
                    double e2[2] = {q2[0] - c[0], q2[1] - c[1]};
                    double l1 = hypot(e1[0], e1[1]), l2 = hypot(e2[0], e2[1]);
                    if (!(l1 > 0 && l2 > 0)) {
                        good = 0;
                        break;
                    }
                    double d[2] = {e1[0] / l1 + e2[0] / l2, e1[1] / l1 + e2[1] / l2};
                    /* B'(t) = 2 (1 - t) e1 + 2 t e2, parallel to the bisector d */
                    double ca = e1[0] * d[1] - e1[1] * d[0], cb = e2[0] * d[1] - e2[1] * d[0];
                    double t = ca != cb ? ca / (ca - cb) : 0.5;
                    t = t < 0 ? 0 : t > 1 ? 1 : t;
                    double pt[2];
                    for (int dd = 0; dd < 2; dd++)
                        pt[dd] = (1 - t) * (1 - t) * q0[dd] + 2 * t * (1 - t) * c[dd] + t * t * q2[dd];
                    /* the nearest contour point of the stretch */
                    double bd = INFINITY, bs = 0;
                    size_t bi = ps.vert[q];
                    for (int j = 0; j <= 960; j++) {
                        double sj = s0 + len * j / 960.0;
                        size_t ij = at_arc(cum, n, P, sj);
                        double dj = hypot(uv[2 * ij] - pt[0], uv[2 * ij + 1] - pt[1]);
                        if (dj < bd) {
                            bd = dj;
                            bi = ij;
                            bs = sj;
                        }
                    }
                    if (bd > 0.02 * len || bs <= prev)
                        good = 0;
                    prev = bs;
                    hit[q] = bi;
                }
                if (good)
                    for (size_t q = 0; q < ps.na; q++) {
                        idx[(a + 1 + ps.act[q]) % F] = hit[q];
                        fitted[(a + 1 + ps.act[q]) % F] = 1;
                    }
            }
            /* which codes the kept corners are: the dropping above takes out the code
             * whose vertex turned the wrong way, but the corners left may be its
             * neighbours' (a boxy truck's roof runs on to its tail: the corner at the
             * windshield's top is the roof's front, whichever of the two roof codes the
             * first polyline gave the wrong turn). Each kept corner, in order, goes to
             * the code whose place in the template's stretch is nearest its own place
             * in the photo's (as a fraction of the stretch), among the codes of its
             * turn's sense; a labelling no better than the one found by 2 % of the
             * stretch stands */
            if (ps.na > 0 && ps.na < k) {
                double sig[32], tp[32];
                for (size_t q = 0; q < ps.na; q++) {
                    size_t f = (a + 1 + ps.act[q]) % F;
                    sig[q] = fmod(cum[idx[f]] - s0 + 2 * P, P) / len;
                    const double *pa = q ? uv + 2 * idx[(a + 1 + ps.act[q - 1]) % F] : uv + 2 * idx[a];
                    const double *pb = q + 1 < ps.na ? uv + 2 * idx[(a + 1 + ps.act[q + 1]) % F] : uv + 2 * idx[b];
                    tp[q] = corner_turn(pa, uv + 2 * idx[f], pb);
                }
                double cost[33][33];
                unsigned char from[33][33];
                double phik[32];
                for (size_t j = 0; j < k; j++)
                    phik[j] = fmod(tcum[prof->features[(a + 1 + j) % F].index] - t0 + 2 * PT, PT) / tl;
                /* cost[q][j]: corners 0..q-1 on codes among 0..j-1, corner q-1 on code j-1 */
                for (size_t q = 0; q <= ps.na; q++)
                    for (size_t j = 0; j <= k; j++)
                        cost[q][j] = INFINITY;
                for (size_t j = 0; j <= k; j++)
                    cost[0][j] = 0;
                for (size_t q = 1; q <= ps.na; q++)
                    for (size_t j = q; j <= k; j++) {
                        double tt = tturn[prof->features[(a + j) % F].index];
                        if (against(tp[q - 1], tt))
                            continue;
                        double c = fabs(phik[j - 1] - sig[q - 1]);
                        for (size_t jp = q - 1; jp < j; jp++)
                            if (cost[q - 1][jp] + c < cost[q][j]) {
                                cost[q][j] = cost[q - 1][jp] + c;
                                from[q][j] = (unsigned char)jp;
                            }
                    }
                double now = 0;
                for (size_t q = 0; q < ps.na; q++)
                    now += fabs(phik[ps.act[q]] - sig[q]);
                size_t bj = 0;
                for (size_t j = ps.na; j <= k; j++)
                    if (!bj || cost[ps.na][j] < cost[ps.na][bj])
                        bj = j;
                if (bj && cost[ps.na][bj] < now - 0.02) {
                    size_t lab[32], hitf[32];
                    int fit_of[32];
                    for (size_t q = ps.na, j = bj; q > 0; j = from[q][j], q--)
                        lab[q - 1] = j - 1;
                    for (size_t q = 0; q < ps.na; q++) {
                        hitf[q] = idx[(a + 1 + ps.act[q]) % F];
                        fit_of[q] = fitted[(a + 1 + ps.act[q]) % F];
                        fitted[(a + 1 + ps.act[q]) % F] = 0;
                    }
                    for (size_t j = 0; j < k; j++)
                        ps.dropped[j] = 1;
                    for (size_t q = 0; q < ps.na; q++) {
                        ps.act[q] = lab[q];
                        ps.dropped[lab[q]] = 0;
                        idx[(a + 1 + lab[q]) % F] = hitf[q];
                        fitted[(a + 1 + lab[q]) % F] = fit_of[q];
                    }
                }
            }
            /* the dropped ones: by arc length between their kept neighbours */
            for (size_t q = 0; q < k; q++) {
                if (!ps.dropped[q])
                    continue;
                long pq = (long)q - 1, nq = (long)q + 1;
                while (pq >= 0 && ps.dropped[pq])
                    pq--;
                while (nq < (long)k && ps.dropped[nq])
                    nq++;
                size_t fa = pq >= 0 ? (a + 1 + (size_t)pq) % F : a, fb = nq < (long)k ? (a + 1 + (size_t)nq) % F : b;
                double ta = tcum[prof->features[fa].index], tb = tcum[prof->features[fb].index],
                       tf = tcum[prof->features[(a + 1 + q) % F].index];
                double spanT = fmod(tb - ta + 2 * PT, PT), offT = fmod(tf - ta + 2 * PT, PT);
                double ia = cum[idx[fa]], spanI = fmod(cum[idx[fb]] - ia + 2 * P, P);
                if (spanT > 0)
                    idx[(a + 1 + q) % F] = at_arc(cum, n, P, ia + offT / spanT * spanI);
                by_arc[(a + 1 + q) % F] = 2; /* 2: its corner is missing */
            }
        }
    free(strong);
    /* 3. a rounded corner's place: where the contour has turned half way between its
     * two legs (the directions half way to the neighbouring features), as the
     * template's fillet midpoints are; sharp corners keep their apex */
    for (int pass = 0; pass < 2 && F >= 2; pass++)
        for (size_t f = 0; f < F; f++) {
            double tt = tturn[prof->features[f].index < M ? prof->features[f].index : 0];
            if (fabs(tt) >= SHARP_DEG || by_arc[f] || fitted[f])
                continue;
            /* the neighbours that sit at corners of their own (not placed by arc length) */
            size_t fa = (f + F - 1) % F, fb = (f + 1) % F;
            while (by_arc[fa] && fa != f)
                fa = (fa + F - 1) % F;
            while (by_arc[fb] && fb != f)
                fb = (fb + 1) % F;
            double sf = cum[idx[f]], sa = cum[idx[fa]], sb = cum[idx[fb]];
            double da = fmod(sf - sa + 2 * P, P), db = fmod(sb - sf + 2 * P, P);
            if (da <= 0)
                da = P;
            if (db <= 0)
                db = P;
            double d1[2], d2[2];
            tangent(uv, cum, n, P, sf - 0.5 * da, 0.005 * P, d1);
            tangent(uv, cum, n, P, sf + 0.5 * db, 0.005 * P, d2);
            double legs = atan2(d1[0] * d2[1] - d1[1] * d2[0], d1[0] * d2[0] + d1[1] * d2[1]) * 180 / M_PI;
            if (fabs(legs) < 8)
                continue; /* no corner between the legs */
            if (fabs(legs) > 150)
                continue; /* legs nearly opposite (a blunt end): its place by arc length stands */
            /* the bisector: the first leg turned by half the turn */
            double h = 0.5 * legs * M_PI / 180;
            double bis[2] = {cos(h) * d1[0] - sin(h) * d1[1], sin(h) * d1[0] + cos(h) * d1[1]};
            double bestc = INFINITY, lo = sf - 0.5 * da, span = 0.5 * (da + db);
            size_t bk = idx[f];
            for (int q = 1; q < 200; q++) {
                double sq = lo + span * q / 200, tq[2];
                tangent(uv, cum, n, P, sq, 0.003 * P, tq);
                double ang = fabs(atan2(tq[0] * bis[1] - tq[1] * bis[0], tq[0] * bis[0] + tq[1] * bis[1]));
                double c = ang + 0.5 * fabs(sq - sf) / P; /* radians; a tie goes to the nearer */
                if (c < bestc) {
                    bestc = c;
                    bk = at_arc(cum, n, P, sq);
                }
            }
            idx[f] = bk;
        }
    free(fitted);
    for (size_t f = 0; f < F; f++) {
        const mc_feature *tf = &prof->features[f];
        /* the confidence: how well the turning-angle profiles over +-2 % of the
         * perimeter agree there */
        double sT = tcum[tf->index < M ? tf->index : 0], e = 0;
        enum { J = 21 };
        for (int j = 0; j < J; j++)
            e += fabs(sample(turn, cum, n, P, cum[idx[f]] + (-0.02 + 0.04 * j / (J - 1)) * P) -
                      sample(tturn, tcum, M, PT, sT + (-0.02 + 0.04 * j / (J - 1)) * PT)) /
                 J;
        conf[f] = exp(-e / 30); /* 1: the same shape; 0.37: 30 deg mean mismatch */
    }
    for (size_t k = 0; k < pin_count; k++) {
        size_t f = 0;
        while (strcmp(prof->features[f].name, pins[k].name) != 0)
            f++;
        double pu[2];
        mc_similarity_apply(sim, pins[k].xy, pu);
        size_t bi = 0;
        double bd = INFINITY;
        for (size_t i = 0; i < n; i++) {
            double d = hypot(uv[2 * i] - pu[0], uv[2 * i + 1] - pu[1]);
            if (d < bd) {
                bd = d;
                bi = i;
            }
        }
        idx[f] = bi;
        conf[f] = 1;
        pinned[f] = 1;
    }
    /* contour order: offsets from the first feature must increase; a feature out of
     * order goes just after its predecessor and loses its confidence */
    {
        size_t base = idx[0];
        size_t prev = 0;
        for (size_t f = 1; f < F; f++) {
            size_t off = (idx[f] + n - base) % n;
            if (off <= prev) {
                off = prev + 1 < n ? prev + 1 : prev;
                idx[f] = (base + off) % n;
                conf[f] = pinned[f] ? conf[f] : 0;
            }
            prev = off;
        }
    }
    for (size_t f = 0; f < F; f++) {
        mc_feature_hit *h = &out[f];
        memset(h, 0, sizeof *h);
        h->index = order[idx[f]];
        h->xy[0] = xy[2 * h->index];
        h->xy[1] = xy[2 * h->index + 1];
        h->uv[0] = uv[2 * idx[f]];
        h->uv[1] = uv[2 * idx[f] + 1];
        h->confidence = conf[f];
        h->pinned = pinned[f];
        h->inferred = by_arc[f] == 2 && !pinned[f];
    }
    free(by_arc);
done:
    free(uv);
    free(order);
    free(cum);
    free(tcum);
    free(turn);
    free(tturn);
    free(idx);
    free(conf);
    free(pinned);
    return st;
}
