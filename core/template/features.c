/* Feature points on a contour: named node sets (feature codes) or, without them,
 * corners and curvature extrema found by the turning angle over an arc-length window.
 * Depends on mc/template.h, mc/templates.h (the car codes) and libm. */
#include "mc/template.h"
#include "mc/templates.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

int mc_feature_is_code(const char *name)
{
    for (int i = 0; i < MC_SEDAN_CODE_COUNT; i++)
        if (strcmp(name, mc_sedan_codes[i]) == 0)
            return 1;
    return strcmp(name, "base") == 0 || strcmp(name, "tip") == 0 || strncmp(name, "code_", 5) == 0;
}

static int by_index(const void *a, const void *b)
{
    const mc_feature *x = a, *y = b;
    return x->index < y->index ? -1 : x->index > y->index;
}

mc_status mc_features_find(const mc_mesh *m, const mc_view *view, const mc_polygon *c, double window_frac,
                           double min_turn_deg, mc_feature *out, size_t cap, size_t *count)
{
    if (!m || !view || !c || c->count < 3 || !count)
        return MC_ERR_INVALID_ARG;
    size_t n = 0;
    double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
    for (size_t i = 0; i < c->count; i++)
        for (int d = 0; d < 2; d++) {
            lo[d] = fmin(lo[d], c->uv[2 * i + d]);
            hi[d] = fmax(hi[d], c->uv[2 * i + d]);
        }
    double hidden = 0.03 * fmax(hi[0] - lo[0], hi[1] - lo[1]);
    for (size_t s = 0; s < m->set_count; s++) {
        const mc_node_set *ns = &m->sets[s];
        if (!ns->count || !mc_feature_is_code(ns->name))
            continue;
        double cen[3] = {0, 0, 0};
        for (size_t k = 0; k < ns->count; k++)
            for (int d = 0; d < 3; d++)
                cen[d] += m->xyz[3 * ns->nodes[k] + d] / (double)ns->count;
        double p[2];
        mc_view_project(view, cen, p);
        size_t bi = 0;
        double bd = INFINITY;
        for (size_t i = 0; i < c->count; i++) {
            double d = hypot(c->uv[2 * i] - p[0], c->uv[2 * i + 1] - p[1]);
            if (d < bd) {
                bd = d;
                bi = i;
            }
        }
        if (bd > hidden)
            continue; /* inside the silhouette (an arch top behind its wheel): not on the contour */
        if (n < cap) {
            mc_feature *f = &out[n];
            memset(f, 0, sizeof *f);
            snprintf(f->name, sizeof f->name, "%s", ns->name);
            f->index = bi;
            f->uv[0] = c->uv[2 * bi];
            f->uv[1] = c->uv[2 * bi + 1];
            f->node = c->node ? c->node[bi] : -1;
            f->from_set = 1;
        }
        n++;
    }
    if (n > 0) {
        if (out && cap)
            qsort(out, n < cap ? n : cap, sizeof *out, by_index);
        *count = n;
        return MC_OK;
    }
    /* detection: turning angle between the chords to the points half a window back and
     * ahead, so the measure is the same at any sampling density */
    if (window_frac <= 0)
        window_frac = 0.02;
    if (min_turn_deg <= 0)
        min_turn_deg = 25;
    size_t N = c->count;
    double *cum = malloc((N + 1) * sizeof *cum), *turn = malloc(N * sizeof *turn);
    if (!cum || !turn) {
        free(cum);
        free(turn);
        return MC_ERR_NOMEM;
    }
    cum[0] = 0;
    for (size_t i = 0; i < N; i++) {
        size_t j = (i + 1) % N;
        cum[i + 1] = cum[i] + hypot(c->uv[2 * j] - c->uv[2 * i], c->uv[2 * j + 1] - c->uv[2 * i + 1]);
    }
    double P = cum[N], half = 0.5 * window_frac * P;
    for (size_t i = 0; i < N; i++) {
        size_t b = i, a = i;
        double db = 0, da = 0;
        while (db < half) {
            size_t pb = (b + N - 1) % N;
            db += hypot(c->uv[2 * b] - c->uv[2 * pb], c->uv[2 * b + 1] - c->uv[2 * pb + 1]);
            b = pb;
            if (b == i)
                break;
        }
        while (da < half) {
            size_t na = (a + 1) % N;
            da += hypot(c->uv[2 * na] - c->uv[2 * a], c->uv[2 * na + 1] - c->uv[2 * a + 1]);
            a = na;
            if (a == i)
                break;
        }
        double v1[2] = {c->uv[2 * i] - c->uv[2 * b], c->uv[2 * i + 1] - c->uv[2 * b + 1]};
        double v2[2] = {c->uv[2 * a] - c->uv[2 * i], c->uv[2 * a + 1] - c->uv[2 * i + 1]};
        turn[i] = atan2(v1[0] * v2[1] - v1[1] * v2[0], v1[0] * v2[0] + v1[1] * v2[1]) * 180 / M_PI;
    }
    /* local maxima of |turn|, at least a window apart (strongest first) */
    size_t *cand = malloc(N * sizeof *cand);
    size_t nc = 0;
    if (!cand) {
        free(cum);
        free(turn);
        return MC_ERR_NOMEM;
    }
    for (size_t i = 0; i < N; i++)
        if (fabs(turn[i]) >= min_turn_deg)
            cand[nc++] = i;
    for (size_t a = 0; a + 1 < nc; a++) /* sort by strength; candidates are few */
        for (size_t b = a + 1; b < nc; b++)
            if (fabs(turn[cand[b]]) > fabs(turn[cand[a]])) {
                size_t t = cand[a];
                cand[a] = cand[b];
                cand[b] = t;
            }
    mc_feature *tmp = malloc((nc ? nc : 1) * sizeof *tmp);
    size_t kept = 0;
    for (size_t a = 0; a < nc && tmp; a++) {
        size_t i = cand[a];
        int ok = 1;
        for (size_t k = 0; k < kept && ok; k++) {
            double d = fabs(cum[i] - cum[tmp[k].index]);
            if (d > P / 2)
                d = P - d;
            if (d < 2 * half)
                ok = 0;
        }
        if (!ok)
            continue;
        memset(&tmp[kept], 0, sizeof tmp[kept]);
        tmp[kept].index = i;
        tmp[kept].uv[0] = c->uv[2 * i];
        tmp[kept].uv[1] = c->uv[2 * i + 1];
        tmp[kept].node = c->node ? c->node[i] : -1;
        tmp[kept].strength = turn[i];
        kept++;
    }
    if (!tmp) {
        free(cum);
        free(turn);
        free(cand);
        return MC_ERR_NOMEM;
    }
    qsort(tmp, kept, sizeof *tmp, by_index);
    /* number counter-clockwise from the leftmost */
    size_t lm = 0;
    for (size_t k = 1; k < kept; k++)
        if (tmp[k].uv[0] < tmp[lm].uv[0])
            lm = k;
    for (size_t k = 0; k < kept; k++) {
        mc_feature f = tmp[(lm + k) % kept];
        snprintf(f.name, sizeof f.name, "f%zu", k + 1);
        if (k < cap)
            out[k] = f;
    }
    if (kept)
        qsort(out, kept < cap ? kept : cap, sizeof *out, by_index);
    *count = kept;
    free(tmp);
    free(cum);
    free(turn);
    free(cand);
    return MC_OK;
}
