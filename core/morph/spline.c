/* CB1: a periodic cubic spline through the aligned image contour (chord-length
 * parameter), resampled between consecutive feature points with CB0's counts.
 * Depends on mc/morph.h and libm. */
#include "morph_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Solves the cyclic tridiagonal system a_i x_{i-1} + b_i x_i + c_i x_{i+1} = r_i
 * (indices mod n, n >= 3) by the Thomas algorithm and a Sherman-Morrison correction. */
static int cyclic_tridiag(size_t n, const double *a, const double *b, const double *c, const double *r, double *x,
                          double *work)
{
    double *bb = work, *u = work + n, *z = work + 2 * n, *cp = work + 3 * n;
    double gamma = -b[0];
    for (size_t i = 0; i < n; i++)
        bb[i] = b[i];
    bb[0] = b[0] - gamma;
    bb[n - 1] = b[n - 1] - a[0] * c[n - 1] / gamma;
    for (size_t i = 0; i < n; i++)
        u[i] = 0;
    u[0] = gamma;
    u[n - 1] = c[n - 1];
    /* two solves with the same matrix: rhs r -> x, rhs u -> z */
    for (int pass = 0; pass < 2; pass++) {
        const double *rhs = pass ? u : r;
        double *sol = pass ? z : x;
        double den = bb[0];
        if (den == 0)
            return -1;
        cp[0] = c[0] / den;
        sol[0] = rhs[0] / den;
        for (size_t i = 1; i < n; i++) {
            den = bb[i] - a[i] * cp[i - 1];
            if (den == 0)
                return -1;
            cp[i] = i + 1 < n ? c[i] / den : 0;
            sol[i] = (rhs[i] - a[i] * sol[i - 1]) / den;
        }
        for (size_t i = n - 1; i-- > 0;)
            sol[i] -= cp[i] * sol[i + 1];
    }
    double v0 = 1, vn = a[0] / gamma;
    double fact = (v0 * x[0] + vn * x[n - 1]) / (1 + v0 * z[0] + vn * z[n - 1]);
    for (size_t i = 0; i < n; i++)
        x[i] -= fact * z[i];
    return 0;
}

mc_status mc_spline_closed_eval(const double *pts, size_t n_in, const double *s, size_t count, double *out)
{
    if (!pts || n_in < 3 || (count && (!s || !out)))
        return MC_ERR_INVALID_ARG;
    /* drop repeated points: the chord parameter must increase */
    double *p = malloc(2 * n_in * sizeof *p);
    if (!p)
        return MC_ERR_NOMEM;
    size_t n = 0;
    double P0 = 0;
    for (size_t i = 0; i < n_in; i++) {
        size_t j = (i + 1) % n_in;
        P0 += hypot(pts[2 * j] - pts[2 * i], pts[2 * j + 1] - pts[2 * i + 1]);
    }
    for (size_t i = 0; i < n_in; i++) {
        if (n && hypot(pts[2 * i] - p[2 * (n - 1)], pts[2 * i + 1] - p[2 * (n - 1) + 1]) <= 1e-12 * P0)
            continue;
        p[2 * n] = pts[2 * i];
        p[2 * n + 1] = pts[2 * i + 1];
        n++;
    }
    while (n > 1 && hypot(p[0] - p[2 * (n - 1)], p[1] - p[2 * (n - 1) + 1]) <= 1e-12 * P0)
        n--;
    if (n < 3) {
        free(p);
        return MC_ERR_NUMERIC;
    }
    double *h = malloc(n * sizeof *h), *cum = malloc((n + 1) * sizeof *cum), *a = malloc(n * sizeof *a);
    double *b = malloc(n * sizeof *b), *c = malloc(n * sizeof *c), *r = malloc(n * sizeof *r);
    double *M = malloc(2 * n * sizeof *M), *work = malloc(4 * n * sizeof *work);
    mc_status st = MC_OK;
    if (!h || !cum || !a || !b || !c || !r || !M || !work) {
        st = MC_ERR_NOMEM;
        goto done;
    }
    cum[0] = 0;
    for (size_t i = 0; i < n; i++) {
        size_t j = (i + 1) % n;
        h[i] = hypot(p[2 * j] - p[2 * i], p[2 * j + 1] - p[2 * i + 1]);
        cum[i + 1] = cum[i] + h[i];
    }
    /* second derivatives: h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} =
     * 6 ((y_{i+1} - y_i) / h_i - (y_i - y_{i-1}) / h_{i-1}) */
    for (int d = 0; d < 2 && !st; d++) {
        for (size_t i = 0; i < n; i++) {
            size_t im = (i + n - 1) % n, ip = (i + 1) % n;
            a[i] = h[im];
            b[i] = 2 * (h[im] + h[i]);
            c[i] = h[i];
            r[i] = 6 * ((p[2 * ip + d] - p[2 * i + d]) / h[i] - (p[2 * i + d] - p[2 * im + d]) / h[im]);
        }
        if (cyclic_tridiag(n, a, b, c, r, M + d * n, work))
            st = MC_ERR_NUMERIC;
    }
    for (size_t k = 0; k < count && !st; k++) {
        double x;
        size_t lo = mc__arc_segment(cum, n, s[k], &x);
        size_t j = (lo + 1) % n;
        double hh = h[lo], A = (cum[lo + 1] - x) / hh, B = 1 - A;
        for (int d = 0; d < 2; d++) {
            double Mi = M[d * n + lo], Mj = M[d * n + j];
            out[2 * k + d] =
                A * p[2 * lo + d] + B * p[2 * j + d] + ((A * A * A - A) * Mi + (B * B * B - B) * Mj) * hh * hh / 6;
        }
    }
done:
    free(p);
    free(h);
    free(cum);
    free(a);
    free(b);
    free(c);
    free(r);
    free(M);
    free(work);
    return st;
}

mc_status mc_cb1_build(const mc_template_profile *prof, const double *xy, size_t n, const mc_similarity *sim,
                       const mc_feature_hit *hits, double *out_uv)
{
    if (!prof || !xy || n < 8 || !sim || !out_uv || (prof->feature_count && !hits) || !prof->cb0.segment_count)
        return MC_ERR_INVALID_ARG;
    double *uv = NULL;
    size_t *order = NULL;
    if (mc__aligned_ccw(xy, n, sim, &uv, &order))
        return MC_ERR_NOMEM;
    size_t F = prof->feature_count, S = prof->cb0.segment_count, total = prof->cb0.polygon.count;
    size_t *inv = malloc(n * sizeof *inv), *fi = malloc((F ? F : 1) * sizeof *fi);
    double *cum = malloc((n + 1) * sizeof *cum), *s = malloc(total * sizeof *s);
    mc_status st = MC_OK;
    if (!inv || !fi || !cum || !s) {
        st = MC_ERR_NOMEM;
        goto done;
    }
    for (size_t i = 0; i < n; i++)
        inv[order[i]] = i;
    cum[0] = 0;
    for (size_t i = 0; i < n; i++) {
        size_t j = (i + 1) % n;
        cum[i + 1] = cum[i] + hypot(uv[2 * j] - uv[2 * i], uv[2 * j + 1] - uv[2 * i + 1]);
    }
    double P = cum[n];
    if (F)
        for (size_t f = 0; f < F; f++)
            fi[f] = inv[hits[f].index < n ? hits[f].index : 0];
    else {
        /* no features: one segment from the point nearest the template contour's first */
        double bd = INFINITY;
        fi[0] = 0;
        for (size_t i = 0; i < n; i++) {
            double d = hypot(uv[2 * i] - prof->contour.uv[0], uv[2 * i + 1] - prof->contour.uv[1]);
            if (d < bd) {
                bd = d;
                fi[0] = i;
            }
        }
    }
    size_t np = 0;
    for (size_t k = 0; k < S; k++) {
        double s0 = cum[fi[k % (F ? F : 1)]];
        double s1 = F ? cum[fi[(k + 1) % F]] : s0 + P;
        if (s1 <= s0)
            s1 += P;
        size_t cnt = prof->cb0.poly_per_segment[k];
        for (size_t q = 0; q < cnt && np < total; q++)
            s[np++] = s0 + (s1 - s0) * (double)q / (double)cnt;
    }
    if (np != total) {
        st = MC_ERR_INVALID_ARG; /* a profile whose counts do not add up */
        goto done;
    }
    /* the spline's chord parameter equals cum (no repeated points in a traced contour);
     * a repeated point shifts it by nothing */
    st = mc_spline_closed_eval(uv, n, s, total, out_uv);
done:
    free(uv);
    free(order);
    free(inv);
    free(fi);
    free(cum);
    free(s);
    return st;
}
