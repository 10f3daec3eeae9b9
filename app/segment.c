/* How the object is found in a frame: the backdrop model, or GrabCut on a scene.
 * Depends on segment.h and pipeline.h (the clock). */
#include "segment.h"

#include <stdlib.h>
#include <string.h>

#include "pipeline.h"

int mc_segment_mode_parse(const char *s)
{
    if (!s)
        return -1;
    if (!strcmp(s, "auto"))
        return MC_SEGMENT_AUTO;
    if (!strcmp(s, "backdrop"))
        return MC_SEGMENT_BACKDROP;
    if (!strcmp(s, "grabcut"))
        return MC_SEGMENT_GRABCUT;
    return -1;
}

const char *mc_segment_mode_name(mc_segment_mode m)
{
    return m == MC_SEGMENT_BACKDROP ? "backdrop" : m == MC_SEGMENT_GRABCUT ? "grabcut" : "auto";
}

mc_status mc_segment_contour(const mc_plane *ch, int nc, const mc_plane *alpha, const mc_plane *bg,
                             const mc_contour_params *prm, mc_segment_mode mode, mc_contour_workspace *ws,
                             mc_contour_result *out, mc_segment_info *info)
{
    mc_segment_info local;
    if (!info)
        info = &local;
    memset(info, 0, sizeof *info);
    if (!ch || !out || nc < 1)
        return MC_ERR_INVALID_ARG;
    mc_status st = MC_OK;
    if (alpha || bg || mode != MC_SEGMENT_GRABCUT) {
        st = mc_contour_find_ws(ch, nc, alpha, bg, prm, ws, out);
        /* a cut-out's alpha or a plate is taken as given; a blank frame stays "no object" */
        if (st || bg || out->from_alpha || mode == MC_SEGMENT_BACKDROP)
            return st;
        info->backdrop_residual = out->backdrop_residual;
        if (mode == MC_SEGMENT_AUTO && out->backdrop_residual < MC_SEGMENT_SCENE_RESIDUAL)
            return st; /* a studio's backdrop fits its model */
        mc_contour_result_free(out);
    }
    if (nc != 1 && nc != 3)
        return MC_ERR_UNSUPPORTED;
    mc_plane a = {ch[0].w, ch[0].h, (size_t)ch[0].w, malloc(sizeof(float) * (size_t)ch[0].w * (size_t)ch[0].h)};
    if (!a.data)
        return MC_ERR_NOMEM;
    double t0 = mc_now_ms();
    st = mc_segment_grabcut(ch, nc, 0, 0, &a);
    info->ms_segment = mc_now_ms() - t0;
    if (!st) { /* GrabCut's mask is rough: the colours' edges refine it */
        mc_contour_params pm;
        memset(&pm, 0, sizeof pm);
        if (prm)
            pm = *prm;
        pm.alpha_is_mask = 1;
        st = mc_contour_find_ws(ch, nc, &a, NULL, &pm, ws, out);
        info->segmented = !st;
    }
    free(a.data);
    return st;
}
