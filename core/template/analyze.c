/* Step 1 of the method as one call: PCA frame, view, outer contour, feature points,
 * CB0. Depends on mc/template.h. */
#include "mc/template.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void mc_template_profile_free(mc_template_profile *p)
{
    if (!p)
        return;
    mc_polygon_free(&p->contour);
    free(p->features);
    mc_cb0_free(&p->cb0);
    memset(p, 0, sizeof *p);
}

mc_status mc_template_analyze(const mc_mesh *m, const mc_analyze_options *opt, mc_template_profile *out)
{
    if (!m || !out)
        return MC_ERR_INVALID_ARG;
    memset(out, 0, sizeof *out);
    mc_analyze_options o;
    memset(&o, 0, sizeof o);
    if (opt)
        o = *opt;
    else
        o.up_axis = -1;
    int up = o.up_axis >= 0 ? o.up_axis : (m->frame.up_axis >= 0 ? m->frame.up_axis : 2);
    mc_status st = mc_pca_frame_compute(m, &out->frame);
    mc_view_kind kind = o.view;
    if (!st && kind == MC_VIEW_AUTO)
        kind = out->frame.variance[2] < 0.01 * out->frame.variance[0] ? MC_VIEW_PLAN : MC_VIEW_SIDE;
    if (!st)
        st = mc_view_choose(&out->frame, kind, up, &out->view);
    if (!st && o.contour.close_radius <= 0) {
        int wheels = 0;
        for (size_t k = 0; k < m->part_count; k++)
            wheels |= strncmp(m->parts[k].name, "wheel_", 6) == 0;
        double lo[3], hi[3];
        if (wheels && mc_mesh_bounds(m, lo, hi) == MC_OK)
            o.contour.close_radius = 0.006 * fmax(hi[0] - lo[0], fmax(hi[1] - lo[1], hi[2] - lo[2]));
    }
    if (!st)
        st = mc_contour_outer(m, &out->view, &o.contour, &out->contour, &out->pieces);
    if (st) {
        mc_template_profile_free(out);
        return st;
    }
    /* the resolution actually used: the contour's mean spacing bounds it */
    out->resolution = o.contour.resolution;
    size_t n = 0;
    st = mc_features_find(m, &out->view, &out->contour, o.window_frac, o.min_turn_deg, NULL, 0, &n);
    if (!st && n) {
        out->features = malloc(n * sizeof *out->features);
        if (!out->features)
            st = MC_ERR_NOMEM;
        else
            st = mc_features_find(m, &out->view, &out->contour, o.window_frac, o.min_turn_deg, out->features, n,
                                  &out->feature_count);
    }
    if (!st)
        st = mc_cb0_build(m, &out->view, &out->contour, out->features, out->feature_count, &o.cb0, &out->cb0);
    if (st)
        mc_template_profile_free(out);
    return st;
}
