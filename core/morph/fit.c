/* The whole fit, frame after frame: align, assign, CB1, DFFD, morph of every node with
 * rigid wheels and fixed sets, quality after. The live loop and the offline run call
 * the same mc_fit_frame. Depends on mc/morph.h. */
#include "morph_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void mc_fit_free(mc_fit *fit)
{
    if (!fit)
        return;
    mc_mesh_free(&fit->morphed);
    mc_lattice_free(&fit->lattice);
    free(fit->cb1);
    free(fit->hits);
    free(fit->dev);
    free(fit->wheel_of_node);
    free(fit->node_fixed);
    free(fit->node_rigid);
    free(fit->q_before);
    free(fit->q_after);
    free(fit->shapes);
    memset(fit, 0, sizeof *fit);
}

void mc_fit_analyze_defaults(mc_analyze_options *o)
{
    memset(o, 0, sizeof *o);
    o->view = MC_VIEW_AUTO;
    o->up_axis = -1;
    o->cb0.l = 28;
    o->cb0.m = 10;
    o->cb0.n = 2;
    o->cb0.basis = MC_BASIS_BSPLINE;
    o->cb0.polygon_points = 480;
    o->contour.max_cells = 400000; /* about 1100 cells along a car: 0.09 % of its length each */
}

static mc_status lattice_copy(mc_lattice *dst, const mc_lattice *src)
{
    mc_status st =
        mc_lattice_init(dst, src->l, src->m, src->n, src->basis, src->origin, (const double(*)[3])src->axis, src->size);
    if (!st)
        memcpy(dst->ctrl, src->ctrl, sizeof(double) * 3 * (size_t)src->l * src->m * src->n);
    return st;
}

/* The element shape bounds (mc_dffd_shape) for the side-facing quads of the body (their
 * edges lie in the view plane, so the map's in-plane Jacobian gives their shape): per
 * cell of half a lattice span and per direction of the edge (eight bins over half a
 * turn), the most demanding element's bound that its edge along a is not squeezed past
 * 1 / A of its edge along b. */
static mc_status shape_bounds(mc_fit *fit, double A)
{
    const mc_mesh *T = fit->tmpl;
    const mc_lattice *L = &fit->prof->cb0.lattice;
    const int ci = 2 * (L->l - 1), cj = 2 * (L->m - 1), bins = 8;
    const size_t cells = (size_t)ci * cj * bins;
    mc_dffd_shape *best = calloc(cells, sizeof *best);
    if (!best)
        return MC_ERR_NOMEM;
    for (size_t e = 0; e < T->elem_count; e++) {
        if (T->elem_type[e] != MC_ELEM_QUAD4)
            continue;
        const int64_t *c = T->conn + T->elem_start[e];
        int skip = 0;
        for (int k = 0; k < 4; k++)
            skip |= fit->wheel_of_node[c[k]] >= 0 || fit->node_fixed[c[k]] || fit->node_rigid[c[k]];
        if (skip)
            continue;
        const double *x[4] = {T->xyz + 3 * c[0], T->xyz + 3 * c[1], T->xyz + 3 * c[2], T->xyz + 3 * c[3]};
        double t1[3], t2[3], d1[3], d2[3], n[3], g[3];
        for (int d = 0; d < 3; d++) {
            t1[d] = 0.5 * (x[1][d] - x[0][d] + x[2][d] - x[3][d]);
            t2[d] = 0.5 * (x[3][d] - x[0][d] + x[2][d] - x[1][d]);
            d1[d] = x[2][d] - x[0][d];
            d2[d] = x[3][d] - x[1][d];
            g[d] = 0.25 * (x[0][d] + x[1][d] + x[2][d] + x[3][d]);
        }
        n[0] = d1[1] * d2[2] - d1[2] * d2[1];
        n[1] = d1[2] * d2[0] - d1[0] * d2[2];
        n[2] = d1[0] * d2[1] - d1[1] * d2[0];
        double nl = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        double nw = nl > 0 ? fabs(n[0] * L->axis[2][0] + n[1] * L->axis[2][1] + n[2] * L->axis[2][2]) / nl : 0;
        if (nw < 0.9)
            continue; /* not facing the side: its shape depends on more than the in-plane map */
        double a1[2], a2[2];
        for (int a = 0; a < 2; a++) {
            a1[a] = t1[0] * L->axis[a][0] + t1[1] * L->axis[a][1] + t1[2] * L->axis[a][2];
            a2[a] = t2[0] * L->axis[a][0] + t2[1] * L->axis[a][1] + t2[2] * L->axis[a][2];
        }
        double l1 = hypot(a1[0], a1[1]), l2 = hypot(a2[0], a2[1]), str[3];
        if (!(l1 > 0 && l2 > 0))
            continue;
        mc_lattice_local(L, g, str);
        int i = (int)(str[0] * ci), j = (int)(str[1] * cj);
        if (i < 0 || j < 0 || i >= ci || j >= cj)
            continue;
        for (int s = 0; s < 2; s++) {
            const double *ta = s ? a2 : a1, *tb = s ? a1 : a2;
            double la = s ? l2 : l1, lb = s ? l1 : l2, k = fmin(lb / (A * la), 0.9);
            double ang = atan2(ta[1], ta[0]);
            if (ang < 0)
                ang += 3.141592653589793;
            int b = (int)(ang / 3.141592653589793 * bins) % bins;
            mc_dffd_shape *sh = best + ((size_t)j * ci + i) * bins + b;
            if (k > sh->k) {
                memcpy(sh->p, g, sizeof sh->p);
                sh->a[0] = ta[0] / la;
                sh->a[1] = ta[1] / la;
                sh->b[0] = tb[0] / lb;
                sh->b[1] = tb[1] / lb;
                sh->k = k;
            }
        }
    }
    size_t cnt = 0;
    for (size_t q = 0; q < cells; q++)
        if (best[q].k > 0.05)
            best[cnt++] = best[q];
    fit->shapes = best;
    fit->shape_count = cnt;
    return MC_OK;
}

mc_status mc_fit_init(mc_fit *fit, const mc_mesh *tmpl, const mc_template_profile *prof, const mc_fit_params *params)
{
    if (!fit || !tmpl || !prof || !prof->cb0.lattice.ctrl || !prof->cb0.polygon.count || !tmpl->node_count)
        return MC_ERR_INVALID_ARG;
    memset(fit, 0, sizeof *fit);
    fit->tmpl = tmpl;
    fit->prof = prof;
    mc_status st = mc_mesh_copy(&fit->morphed, tmpl);
    if (!st)
        st = lattice_copy(&fit->lattice, &prof->cb0.lattice);
    size_t F = prof->feature_count, S = prof->cb0.segment_count, NP = prof->cb0.polygon.count;
    if (!st) {
        fit->cb1 = malloc(2 * NP * sizeof *fit->cb1);
        fit->hits = calloc(F ? F : 1, sizeof *fit->hits);
        fit->dev = calloc(S ? S : 1, sizeof *fit->dev);
        fit->wheel_of_node = malloc(tmpl->node_count);
        fit->node_fixed = calloc(tmpl->node_count, 1);
        fit->node_rigid = calloc(tmpl->node_count, 1);
        fit->q_before = calloc(tmpl->part_count + 1, sizeof *fit->q_before);
        fit->q_after = calloc(tmpl->part_count + 1, sizeof *fit->q_after);
        if (!fit->cb1 || !fit->hits || !fit->dev || !fit->wheel_of_node || !fit->node_fixed || !fit->node_rigid ||
            !fit->q_before || !fit->q_after)
            st = MC_ERR_NOMEM;
    }
    if (st) {
        mc_fit_free(fit);
        return st;
    }
    /* wheels: parts named wheel_*, each moved rigidly with its centre */
    memset(fit->wheel_of_node, -1, tmpl->node_count);
    for (size_t p = 0; p < tmpl->part_count && fit->wheel_parts < 8; p++)
        if (strncmp(tmpl->parts[p].name, "wheel_", 6) == 0)
            fit->wheel_part_id[fit->wheel_parts++] = tmpl->parts[p].id;
    for (size_t e = 0; e < tmpl->elem_count; e++)
        for (int w = 0; w < fit->wheel_parts; w++)
            if (tmpl->elem_part[e] == fit->wheel_part_id[w])
                for (size_t c = tmpl->elem_start[e]; c < tmpl->elem_start[e + 1]; c++)
                    fit->wheel_of_node[tmpl->conn[c]] = (signed char)w;
    for (int w = 0; w < fit->wheel_parts; w++) {
        double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
        for (size_t i = 0; i < tmpl->node_count; i++)
            if (fit->wheel_of_node[i] == w)
                for (int d = 0; d < 3; d++) {
                    lo[d] = fmin(lo[d], tmpl->xyz[3 * i + d]);
                    hi[d] = fmax(hi[d], tmpl->xyz[3 * i + d]);
                }
        for (int d = 0; d < 3; d++)
            fit->wheel_centre[w][d] = 0.5 * (lo[d] + hi[d]);
        /* its radius in the view plane: the farthest node from the centre, projected */
        double c[2], r = 0;
        mc_view_project(&prof->view, fit->wheel_centre[w], c);
        for (size_t i = 0; i < tmpl->node_count; i++)
            if (fit->wheel_of_node[i] == w) {
                double q[2];
                mc_view_project(&prof->view, tmpl->xyz + 3 * i, q);
                r = fmax(r, hypot(q[0] - c[0], q[1] - c[1]));
            }
        fit->wheel_radius[w] = r;
    }
    if (params)
        for (size_t k = 0; k < params->fixed_set_count; k++) {
            long s = mc_mesh_find_set(tmpl, params->fixed_sets[k]);
            if (s < 0) {
                mc_fit_free(fit);
                return MC_ERR_INVALID_ARG;
            }
            for (size_t q = 0; q < tmpl->sets[s].count; q++)
                fit->node_fixed[tmpl->sets[s].nodes[q]] = 1;
        }
    /* rigid groups: a node set, else a part (all its elements' nodes) */
    if (params && params->rigid_set_count > 16) {
        mc_fit_free(fit);
        return MC_ERR_INVALID_ARG;
    }
    for (size_t k = 0; params && k < params->rigid_set_count; k++) {
        const char *name = params->rigid_sets[k];
        long s = mc_mesh_find_set(tmpl, name);
        size_t members = 0;
        if (s >= 0)
            for (size_t q = 0; q < tmpl->sets[s].count; q++, members++)
                fit->node_rigid[tmpl->sets[s].nodes[q]] = (unsigned char)(k + 1);
        else
            for (size_t pi = 0; pi < tmpl->part_count; pi++)
                if (!strcmp(tmpl->parts[pi].name, name))
                    for (size_t e = 0; e < tmpl->elem_count; e++)
                        if (tmpl->elem_part[e] == tmpl->parts[pi].id)
                            for (size_t c = tmpl->elem_start[e]; c < tmpl->elem_start[e + 1]; c++, members++)
                                fit->node_rigid[tmpl->conn[c]] = (unsigned char)(k + 1);
        if (!members) {
            mc_fit_free(fit);
            return MC_ERR_INVALID_ARG;
        }
        fit->rigid_groups = (int)k + 1;
    }
    for (int g = 0; g < fit->rigid_groups; g++) {
        double c[3] = {0, 0, 0};
        size_t cnt = 0;
        for (size_t i = 0; i < tmpl->node_count; i++)
            if (fit->node_rigid[i] == g + 1) {
                for (int d = 0; d < 3; d++)
                    c[d] += tmpl->xyz[3 * i + d];
                cnt++;
            }
        for (int d = 0; d < 3; d++)
            fit->rigid_centre[g][d] = cnt ? c[d] / (double)cnt : 0;
    }
    double lo = INFINITY, hi = -INFINITY;
    for (size_t i = 0; i < prof->contour.count; i++) {
        lo = fmin(lo, prof->contour.uv[2 * i]);
        hi = fmax(hi, prof->contour.uv[2 * i]);
    }
    fit->length = hi - lo;
    double A = params && params->shape_aspect != 0 ? params->shape_aspect : 6;
    st = A > 1 ? shape_bounds(fit, A) : MC_OK;
    if (!st)
        st = mc_quality_summarize(tmpl, params ? &params->limits : NULL, fit->q_before);
    if (st)
        mc_fit_free(fit);
    return st;
}

/* the (u, v) of the view plane as a 3-D point on the centre plane */
static void view_point(const mc_view *v, const double uv[2], double p[3])
{
    for (int d = 0; d < 3; d++)
        p[d] = v->origin[d] + uv[0] * v->u[d] + uv[1] * v->v[d];
}

/* mean and largest distance of polygon points [a, a + cnt) to the closed polyline */
static void seg_deviation(const double *pts, size_t a, size_t cnt, const double *poly, size_t n, double *mean,
                          double *mx)
{
    double s = 0, w = 0;
    for (size_t q = 0; q < cnt; q++) {
        double d = mc__polyline_distance(poly, n, pts + 2 * (a + q), NULL, NULL);
        s += d;
        w = fmax(w, d);
    }
    *mean = cnt ? s / (double)cnt : 0;
    *mx = w;
}

static int wheelbase_px(const mc_template_profile *prof, const mc_feature_hit *hits, double *px, double *units)
{
    static const char *names[4] = {"front_arch_front", "front_arch_rear", "rear_arch_front", "rear_arch_rear"};
    int at[4];
    for (int k = 0; k < 4; k++) {
        at[k] = -1;
        for (size_t f = 0; f < prof->feature_count; f++)
            if (strcmp(prof->features[f].name, names[k]) == 0)
                at[k] = (int)f;
        if (at[k] < 0)
            return -1;
    }
    double ix[2], iy[2], tu[2], tv[2];
    for (int a = 0; a < 2; a++) {
        ix[a] = 0.5 * (hits[at[2 * a]].xy[0] + hits[at[2 * a + 1]].xy[0]);
        iy[a] = 0.5 * (hits[at[2 * a]].xy[1] + hits[at[2 * a + 1]].xy[1]);
        tu[a] = 0.5 * (prof->features[at[2 * a]].uv[0] + prof->features[at[2 * a + 1]].uv[0]);
        tv[a] = 0.5 * (prof->features[at[2 * a]].uv[1] + prof->features[at[2 * a + 1]].uv[1]);
    }
    *px = hypot(ix[1] - ix[0], iy[1] - iy[0]);
    *units = hypot(tu[1] - tu[0], tv[1] - tv[0]);
    return *px > 0 && *units > 0 ? 0 : -1;
}

/* Each wheel's own similarity (a shift and a uniform scale in the view plane, its
 * shape kept) carrying its stretch of CB0's polygon, the tyre's lower outline, onto
 * CB1 in the least-squares sense; the RMS of what is left says whether the photo has a
 * tyre there at all. */
static void fit_wheels(mc_fit *fit, const double *P0, size_t NP)
{
    const mc_view *vw = &fit->prof->view;
    for (int w = 0; w < fit->wheel_parts; w++) {
        double cuv[2];
        mc_view_project(vw, fit->wheel_centre[w], cuv);
        double r = fit->wheel_radius[w];
        double Suu = 0, Su = 0, Sv = 0, Sq = 0, Sdu = 0, Sdv = 0;
        size_t cnt = 0;
        for (size_t q = 0; q < NP; q++) {
            double du = P0[2 * q] - cuv[0], dv = P0[2 * q + 1] - cuv[1];
            if (hypot(du, dv) > 1.03 * r || dv > 0)
                continue; /* the tyre's lower half only: above, the body hides it */
            double tu = fit->cb1[2 * q] - cuv[0], tv = fit->cb1[2 * q + 1] - cuv[1];
            /* model: t = d + s p  (d the shift, s the scale, p relative to the centre) */
            Suu += du * du + dv * dv;
            Su += du;
            Sv += dv;
            Sq += du * tu + dv * tv;
            Sdu += tu;
            Sdv += tv;
            cnt++;
        }
        double sc = 1, mu = 0, mv = 0, rms = 0;
        if (cnt >= 4) {
            double N = (double)cnt, den = Suu - (Su * Su + Sv * Sv) / N;
            if (den > 1e-12 * r * r) {
                sc = (Sq - (Su * Sdu + Sv * Sdv) / N) / den;
                if (sc < 0.7)
                    sc = 0.7;
                if (sc > 1.4)
                    sc = 1.4;
            }
            mu = (Sdu - sc * Su) / N;
            mv = (Sdv - sc * Sv) / N;
            for (size_t q = 0; q < NP; q++) {
                double du = P0[2 * q] - cuv[0], dv = P0[2 * q + 1] - cuv[1];
                if (hypot(du, dv) > 1.03 * r || dv > 0)
                    continue;
                double eu = mu + sc * du - (fit->cb1[2 * q] - cuv[0]),
                       ev = mv + sc * dv - (fit->cb1[2 * q + 1] - cuv[1]);
                rms += (eu * eu + ev * ev) / N;
            }
            rms = sqrt(rms);
            for (int d = 0; d < 3; d++)
                fit->wheel_move[w][d] = mu * vw->u[d] + mv * vw->v[d];
        }
        fit->wheel_scale[w] = sc;
        fit->wheel_points[w] = (int)cnt;
        fit->wheel_rms[w] = rms;
        fit->wheel_rise[w] = mv;
    }
}

/* CB1's direction at point q (closed polygon of NP points), scaled to len; zero where
 * its neighbours coincide */
static void cb1_tangent(const double *cb1, size_t NP, size_t q, double len, double t[2])
{
    size_t qa = (q + NP - 1) % NP, qb = (q + 1) % NP;
    double tx = cb1[2 * qb] - cb1[2 * qa], ty = cb1[2 * qb + 1] - cb1[2 * qa + 1], tl = hypot(tx, ty);
    t[0] = tl > 0 ? len * tx / tl : 0;
    t[1] = tl > 0 ? len * ty / tl : 0;
}

/* the fit's per-frame work buffers */
static void free_work(double *img, double *al, double *pts, double *duv, unsigned char *fx, double *pw)
{
    free(img);
    free(al);
    free(pts);
    free(duv);
    free(fx);
    free(pw);
}

mc_status mc_fit_frame(mc_fit *fit, const double *xy, size_t n, const mc_fit_params *params)
{
    if (!fit || !fit->tmpl || !xy || n < 8)
        return MC_ERR_INVALID_ARG;
    mc_fit_params p;
    memset(&p, 0, sizeof p);
    if (params)
        p = *params;
    const mc_template_profile *prof = fit->prof;
    const mc_mesh *T = fit->tmpl;
    size_t S = prof->cb0.segment_count, NP = prof->cb0.polygon.count;
    double t0 = mc__now_ms();
    mc_align_params ap = p.align;
    if (ap.scale_mode == MC_SCALE_WHEELBASE)
        ap.scale_mode = MC_SCALE_LENGTH; /* first by length, to find the arches */
    mc_status st = mc_align(xy, n, &prof->contour, &ap, &fit->sim, &fit->align_rms);
    if (st)
        return st;
    double t1 = mc__now_ms();
    size_t bad = 0;
    st = mc_features_assign(prof, xy, n, &fit->sim, p.pins, p.pin_count, fit->hits, &bad);
    if (!st && p.align.scale_mode == MC_SCALE_WHEELBASE) {
        double px, units;
        if (wheelbase_px(prof, fit->hits, &px, &units))
            return MC_ERR_UNSUPPORTED; /* the template has no arch codes */
        ap.scale_mode = MC_SCALE_CALIB;
        ap.units_per_px = units / px;
        ap.facing = fit->sim.mirrored ? MC_FACING_MIRRORED : MC_FACING_SAME;
        st = mc_align(xy, n, &prof->contour, &ap, &fit->sim, &fit->align_rms);
        if (!st)
            st = mc_features_assign(prof, xy, n, &fit->sim, p.pins, p.pin_count, fit->hits, &bad);
    }
    if (st)
        return st;
    double t2 = mc__now_ms();
    st = mc_cb1_build(prof, xy, n, &fit->sim, fit->hits, fit->cb1);
    if (st)
        return st;
    double t3 = mc__now_ms();
    /* the aligned image contour, resampled, for the deviations */
    const size_t K = 1500;
    double *img = malloc(2 * (K > n ? K : n) * sizeof *img), *al = malloc(2 * n * sizeof *al);
    size_t nfix = 0;
    for (size_t i = 0; i < T->node_count; i++)
        nfix += fit->node_fixed[i];
    size_t fix_step = nfix > 2000 ? nfix / 2000 + 1 : 1, nfix_used = nfix ? (nfix + fix_step - 1) / fix_step : 0;
    /* duv holds the targets, then the points' tangents */
    double *pts = malloc(3 * (NP + nfix_used) * sizeof *pts), *duv = malloc(4 * (NP + nfix_used) * sizeof *duv);
    unsigned char *fx = calloc(NP + nfix_used, 1);
    double *pw = malloc((NP + nfix_used) * sizeof *pw); /* the points' weights in the DFFD */
    if (!img || !al || !pts || !duv || !fx || !pw) {
        free_work(img, al, pts, duv, fx, pw);
        return MC_ERR_NOMEM;
    }
    for (size_t i = 0; i < n; i++)
        mc_similarity_apply(&fit->sim, xy + 2 * i, al + 2 * i);
    size_t KI = K < n ? K : n;
    mc__resample_closed(al, n, KI, img);
    const double *P0 = prof->cb0.polygon.uv;
    for (size_t k = 0, a = 0; k < S; a += prof->cb0.poly_per_segment[k], k++)
        seg_deviation(P0, a, prof->cb0.poly_per_segment[k], img, KI, &fit->dev[k].before_mean, &fit->dev[k].before_max);
    fit_wheels(fit, P0, NP);
    if (p.check_open_arches && fit->wheel_parts) {
        /* no tyre where the template has one: the photo shows open arches */
        int seen = 0, open = 1;
        for (int w = 0; w < fit->wheel_parts; w++)
            if (fit->wheel_points[w] >= 4) {
                seen = 1;
                /* the outline does not fit, and fits best lifted into the body: the photo's
                 * contour runs up an arch where the template has a tyre on the ground */
                open &=
                    fit->wheel_rms[w] > 0.2 * fit->wheel_radius[w] && fit->wheel_rise[w] > 0.3 * fit->wheel_radius[w];
            }
        if (seen && open) {
            free_work(img, al, pts, duv, fx, pw);
            fit->ms_align = t1 - t0;
            fit->ms_features = t2 - t1;
            fit->ms_cb1 = t3 - t2;
            return MC_ADJUSTED;
        }
    }
    /* DFFD: CB0's polygon onto CB1, fixed nodes stay, kept near conformal (elements keep
     * their shape where they can). A morph that folds elements (or nearly: an aspect
     * ratio twenty times the template's worst; or, with the codes held or eased, more
     * than 1 % of the elements past an error limit) is solved again: first with the feature
     * points free to slide a little along the contour, then as freely as the rest, then
     * with ten, a hundred and a thousand times the smoothness. The codes give way first,
     * then the contour: a smoother map that misses the contour by more is better than a
     * folded mesh. */
    double smooth0 = p.dffd.smooth > 0 ? p.dffd.smooth : 2e-3;
    /* CB1's points between the feature points slide along CB1: the codes land where
     * they were found, and a segment that is shorter or longer than the template's is
     * squeezed or stretched as smoothly as the lattice can, not point for point */
    double *tg = duv + 2 * (NP + nfix_used);
    memset(tg, 0, 2 * (NP + nfix_used) * sizeof *tg);
    for (size_t q = 0; q < NP; q++)
        cb1_tangent(fit->cb1, NP, q, 1, tg + 2 * q);
    for (size_t k = 0, a = 0; k < S; a += prof->cb0.poly_per_segment[k], k++)
        if (!fit->hits[k].inferred)
            tg[2 * a] = tg[2 * a + 1] = 0; /* a feature point holds in both directions */
    if (p.dffd.conformal == 0)
        p.dffd.conformal = 0.1;
    /* the codes weigh more than the points between them, which slide; the map's stretch
     * is bounded below, so no element is squeezed past 1 / min_stretch along any
     * direction and the lattice cannot fold (where the two conflict, a code gives way a
     * little before an element is crushed) */
    double cw = p.code_weight > 0 ? p.code_weight : 2;
    for (size_t q = 0; q < NP + nfix_used; q++)
        pw[q] = 1;
    for (size_t k = 0, a = 0; k < S; a += prof->cb0.poly_per_segment[k], k++)
        if (!fit->hits[k].inferred)
            pw[a] = cw;
    p.dffd.weight = pw;
    if (p.dffd.min_stretch == 0)
        p.dffd.min_stretch = 0.15;
    if (!p.dffd.shapes) {
        p.dffd.shapes = fit->shapes;
        p.dffd.shape_count = fit->shape_count;
    }
    if (!(p.dffd.slide >= 1))
        p.dffd.tangent = tg;
    fit->smooth_used = smooth0;
    double t4 = t3, t5 = t3, t6 = t3;
    for (int attempt = 0; attempt < 6; attempt++) {
        /* the first fallbacks let the feature points slide too, a little, then as much
         * as the rest: the codes give way before the contour does */
        p.dffd.smooth = smooth0 * pow(10, attempt > 2 ? attempt - 2 : 0);
        fit->smooth_used = p.dffd.smooth;
        fit->codes_eased = p.dffd.tangent ? (attempt < 2 ? (attempt > 0 ? attempt : 0) : 2) : 0;
        if ((attempt == 1 || attempt == 2) && p.dffd.tangent) {
            double sl = p.dffd.slide > 0 ? p.dffd.slide : 0.01, w = attempt == 1 ? 0.1 : sl;
            double len = sqrt((1 - w) / (1 - sl)); /* the metric along the tangent: 1 - (1 - sl) len^2 = w */
            for (size_t k = 0, a = 0; k < S; a += prof->cb0.poly_per_segment[k], k++)
                if (!fit->hits[k].inferred) /* (an inferred code slides freely from the start) */
                    cb1_tangent(fit->cb1, NP, a, len, tg + 2 * a);
        }
        memcpy(fit->lattice.ctrl, prof->cb0.lattice.ctrl,
               sizeof(double) * 3 * (size_t)fit->lattice.l * fit->lattice.m * fit->lattice.n);
        for (size_t q = 0; q < NP; q++) {
            view_point(&prof->view, P0 + 2 * q, pts + 3 * q);
            duv[2 * q] = fit->cb1[2 * q] - P0[2 * q];
            duv[2 * q + 1] = fit->cb1[2 * q + 1] - P0[2 * q + 1];
        }
        size_t np = NP, seen = 0;
        memset(fx, 0, NP + nfix_used);
        for (size_t i = 0; i < T->node_count; i++)
            if (fit->node_fixed[i] && seen++ % fix_step == 0 && np < NP + nfix_used) {
                memcpy(pts + 3 * np, T->xyz + 3 * i, 3 * sizeof(double));
                duv[2 * np] = duv[2 * np + 1] = 0;
                fx[np++] = 1;
            }
        st = mc_dffd_solve(&fit->lattice, pts, duv, fx, np, &p.dffd, &fit->residual);
        t4 = mc__now_ms();
        if (!st && p.dffd.shape_count && fit->residual > 0.015 * fit->length) {
            /* the map misses the contour: solved again without the shape bounds, it stands
             * when it misses by less (from here on, then) */
            size_t nc = 3 * (size_t)fit->lattice.l * fit->lattice.m * fit->lattice.n;
            double *keep = malloc(nc * sizeof *keep), res_with = fit->residual;
            if (!keep) {
                st = MC_ERR_NOMEM;
                break;
            }
            memcpy(keep, fit->lattice.ctrl, nc * sizeof *keep);
            memcpy(fit->lattice.ctrl, prof->cb0.lattice.ctrl, nc * sizeof *keep);
            size_t sc = p.dffd.shape_count;
            p.dffd.shape_count = 0;
            st = mc_dffd_solve(&fit->lattice, pts, duv, fx, np, &p.dffd, &fit->residual);
            if (!st && fit->residual + 0.001 * fit->length >= res_with) {
                memcpy(fit->lattice.ctrl, keep, nc * sizeof *keep); /* no better: the bounds stay */
                fit->residual = res_with;
                p.dffd.shape_count = sc;
            }
            free(keep);
            t4 = mc__now_ms();
        }
        if (!st) {
            /* every body node by the FFD; fixed nodes stay; wheels move with their centres */
            double *X = fit->morphed.xyz;
            const double *X0 = T->xyz;
            const mc_lattice *L = &fit->lattice;
            const signed char *wn = fit->wheel_of_node;
            const unsigned char *nf = fit->node_fixed, *nr = fit->node_rigid;
#pragma omp parallel for schedule(static) if (T->node_count > 20000)
            for (long i = 0; i < (long)T->node_count; i++) {
                if (wn[i] >= 0 || nf[i] || nr[i]) {
                    memcpy(X + 3 * i, X0 + 3 * i, 3 * sizeof(double));
                    continue;
                }
                mc_lattice_eval(L, X0 + 3 * i, X + 3 * i);
            }
            /* rigid groups: moved as wholes by the map at their centroid */
            for (int g = 0; g < fit->rigid_groups; g++) {
                double c1[3];
                mc_lattice_eval(L, fit->rigid_centre[g], c1);
                for (int d = 0; d < 3; d++)
                    fit->rigid_move[g][d] = c1[d] - fit->rigid_centre[g][d];
            }
            for (size_t i = 0; i < T->node_count && fit->rigid_groups; i++)
                if (nr[i] && !nf[i] && wn[i] < 0)
                    for (int d = 0; d < 3; d++)
                        X[3 * i + d] += fit->rigid_move[nr[i] - 1][d];
            /* wheels fitted before the DFFD; with too few points on its outline, a wheel
             * moves with the map at its centre */
            const mc_view *vw = &prof->view;
            for (int w = 0; w < fit->wheel_parts; w++)
                if (fit->wheel_points[w] < 4) {
                    double c1[3];
                    mc_lattice_eval(L, fit->wheel_centre[w], c1);
                    for (int d = 0; d < 3; d++)
                        fit->wheel_move[w][d] = c1[d] - fit->wheel_centre[w][d];
                }
            for (size_t i = 0; i < T->node_count; i++)
                if (wn[i] >= 0 && !nf[i]) {
                    int w = wn[i];
                    const double *c0 = fit->wheel_centre[w];
                    /* in the view plane scaled about the centre; across (w) as it was */
                    double r[3], ru = 0, rv = 0;
                    for (int d = 0; d < 3; d++)
                        r[d] = X0[3 * i + d] - c0[d];
                    for (int d = 0; d < 3; d++) {
                        ru += r[d] * vw->u[d];
                        rv += r[d] * vw->v[d];
                    }
                    double k = fit->wheel_scale[w] - 1;
                    for (int d = 0; d < 3; d++)
                        X[3 * i + d] = X0[3 * i + d] + fit->wheel_move[w][d] + k * (ru * vw->u[d] + rv * vw->v[d]);
                }
            /* deviation after: the morphed control polygon against the image contour */
            double *P1 = malloc(2 * NP * sizeof *P1);
            if (P1) {
                for (size_t q = 0; q < NP; q++) {
                    double m3[3];
                    mc_lattice_eval(L, pts + 3 * q, m3);
                    mc_view_project(&prof->view, m3, P1 + 2 * q);
                }
                for (size_t k = 0, a = 0; k < S; a += prof->cb0.poly_per_segment[k], k++)
                    seg_deviation(P1, a, prof->cb0.poly_per_segment[k], img, KI, &fit->dev[k].after_mean,
                                  &fit->dev[k].after_max);
                free(P1);
            } else {
                st = MC_ERR_NOMEM;
            }
        }
        t5 = mc__now_ms();
        if (!st)
            st = mc_quality_summarize(&fit->morphed, &p.limits, fit->q_after);
        t6 = mc__now_ms();
        if (st)
            break;
        const mc_quality_summary *qa = &fit->q_after[T->part_count], *qb = &fit->q_before[T->part_count];
        /* folded, or an element stretched twenty times past the template's worst (all
         * but folded): try again, the last attempt stands. While the codes are held or
         * eased, one that costs more than 1 % of the elements an error limit, or
         * stretches an element past 3.5 times the template's worst aspect, gives way
         * too: a mesh that CAE cannot use is worth less than a code a little off */
        int spoilt = (attempt < 2 && qa->error > qb->error + qa->count / 100) || qa->max_aspect > 3.5 * qb->max_aspect;
        if (qa->inverted + qa->collapsed <= qb->inverted + qb->collapsed && qa->max_aspect <= 20 * qb->max_aspect &&
            !spoilt)
            break;
    }
    free_work(img, al, pts, duv, fx, pw);
    fit->ms_align = t1 - t0;
    fit->ms_features = t2 - t1;
    fit->ms_cb1 = t3 - t2;
    fit->ms_dffd = t4 - t3; /* of the last attempt, with what came before it */
    fit->ms_apply = t5 - t4;
    fit->ms_quality = t6 - t5;
    if (st)
        return st;
    fit->frames++;
    const mc_quality_summary *qa = &fit->q_after[T->part_count], *qb = &fit->q_before[T->part_count];
    fit->inverted = (int)((qa->inverted + qa->collapsed) - (qb->inverted + qb->collapsed));
    if (fit->inverted < 0)
        fit->inverted = 0;
    return fit->inverted ? MC_ERR_NUMERIC : MC_OK;
}

mc_status mc_morph_apply(const mc_lattice *cb0, const mc_lattice *cb1, double *xyz, size_t count)
{
    if (!cb0 || !cb1 || !cb0->ctrl || !cb1->ctrl || (count && !xyz) || cb0->l != cb1->l || cb0->m != cb1->m ||
        cb0->n != cb1->n || cb0->basis != cb1->basis || memcmp(cb0->origin, cb1->origin, sizeof cb0->origin) ||
        memcmp(cb0->axis, cb1->axis, sizeof cb0->axis) || memcmp(cb0->size, cb1->size, sizeof cb0->size))
        return MC_ERR_INVALID_ARG;
#pragma omp parallel for schedule(static) if (count > 20000)
    for (long i = 0; i < (long)count; i++) {
        double *p = xyz + 3 * (size_t)i, a[3], b[3];
        mc_lattice_eval(cb0, p, a);
        mc_lattice_eval(cb1, p, b);
        for (int d = 0; d < 3; d++)
            p[d] += b[d] - a[d];
    }
    return MC_OK;
}
