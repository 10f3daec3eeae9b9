/* morphcam: the command line: template, convert, info, contour, gvf here; run, deform
 * and demo in run.c.
 * Exit codes: 0 ok, 1 runtime failure, 2 bad usage or bad input.
 * Depends on core (the mc headers) and the app's meshio, io, gltf modules. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "io.h"
#include "mc/codec.h"
#include "mc/quality.h"
#include "mc/templates.h"
#include "meshio.h"
#include "mc/template.h"
#include "profile_io.h"
#include "image.h"
#include "draw.h"
#include "mc/contour.h"
#include "segment.h"

#define MC_VERSION "0.1.0"
#include "cli.h"

static const char *main_help =
    "morphcam " MC_VERSION " - camera-to-mesh capture station\n"
    "\n"
    "usage: morphcam <command> [options]\n"
    "\n"
    "commands:\n"
    "  demo                      the main job: the built-in sedan fitted to the bundled photo\n"
    "  run --template T --image IMG -o DIR  photo to morphed template (GLB, deck, overlay, report)\n"
    "  deform MESH --lattice cb1.json -o OUT  apply a run's CB0 -> CB1 lattice pair to another mesh\n"
    "  template sedan|leaf -o F  generate a built-in template mesh (any mesh format)\n"
    "  template inspect MESH -o D  PCA frame, side contour, feature codes, control box CB0\n"
    "  convert IN OUT            convert between mesh formats (decks keep every line)\n"
    "  info MESH                 counts, bounding box, parts, node sets, element quality\n"
    "  contour IMAGE -o C.csv    the object's closed subpixel contour (GVF snake), --overlay PNG\n"
    "  gvf IMAGE -o FIELD.pfm    gradient vector flow field of an image (or --edge EDGE.pfm)\n"
    "\n"
    "mesh formats by extension: .k .key .dyn (LS-DYNA), .bdf .nas .dat .blk .fem (Nastran),\n"
    ".inp (Abaqus), .obj, .stl, .glb, .gltf\n"
    "exit codes: 0 ok, 1 runtime failure, 2 bad usage or bad input\n"
    "'morphcam <command> --help' describes a command.\n";

/* ---- info ---- */

static void print_info(FILE *f, const char *name, const mc_loaded *l, const mc_mesh *m, mc_format fmt)
{
    size_t counts[MC_ELEM_TYPE_COUNT] = {0};
    for (size_t e = 0; e < m->elem_count; e++)
        counts[m->elem_type[e]]++;
    fprintf(f, "mesh        %s (%s)\n", name, mc_format_name(fmt));
    fprintf(f, "nodes       %zu\n", m->node_count);
    fprintf(f, "elements    %zu", m->elem_count);
    for (int t = 0; t < MC_ELEM_TYPE_COUNT; t++)
        if (counts[t])
            fprintf(f, "  %s %zu", mc_elem_type_name((mc_elem_type)t), counts[t]);
    fprintf(f, "\n");
    double mn[3], mx[3];
    if (mc_mesh_bounds(m, mn, mx) == MC_OK) {
        double u = mc_mesh_unit_or_default(m, fmt);
        fprintf(f, "bounds      x %.6g .. %.6g  y %.6g .. %.6g  z %.6g .. %.6g\n", mn[0], mx[0], mn[1], mx[1], mn[2],
                mx[2]);
        fprintf(f, "size        %.6g x %.6g x %.6g m (unit %s%g m)\n", (mx[0] - mn[0]) * u, (mx[1] - mn[1]) * u,
                (mx[2] - mn[2]) * u, m->frame.unit_m > 0 ? "" : "assumed ", u);
    }
    if (l && l->warnings)
        fprintf(f, "warnings    %lu (printed on stderr)\n", l->warnings);
    mc_quality_summary *q = calloc(m->part_count + 1, sizeof *q);
    if (!q)
        return;
    mc_quality_summarize(m, NULL, q);
    fprintf(f, "parts       %zu\n", m->part_count);
    fprintf(f, "  %-8s %-22s %8s %6s %6s %7s %7s %7s %6s %6s %5s\n", "id", "name", "elements", "warn", "error",
            "aspect", "min ang", "max ang", "warp", "jac", "inv");
    for (size_t p = 0; p <= m->part_count; p++) {
        const mc_quality_summary *s = &q[p];
        char idb[24];
        const char *nm = p < m->part_count ? m->parts[p].name : "all";
        if (p < m->part_count)
            snprintf(idb, sizeof idb, "%lld", (long long)m->parts[p].id);
        else
            snprintf(idb, sizeof idb, "-");
        if (s->count == 0) {
            fprintf(f, "  %-8s %-22s %8zu\n", idb, nm, s->count);
            continue;
        }
        fprintf(f, "  %-8s %-22s %8zu %6zu %6zu %7.2f %7.1f %7.1f %6.1f %6.2f %5zu\n", idb, nm, s->count, s->warn,
                s->error, s->max_aspect, s->min_angle_deg, s->max_angle_deg, s->max_warp_deg, s->min_jacobian,
                s->inverted);
    }
    fprintf(f, "quality     limits: aspect 5/10, min angle 30/15, max angle 140/165, skew 45/70, warp 10/30,\n"
               "            jacobian 0.6/0.2 (warn/error)\n");
    free(q);
    fprintf(f, "node sets   %zu\n", m->set_count);
    for (size_t s = 0; s < m->set_count && s < 40; s++) {
        const mc_node_set *ns = &m->sets[s];
        double c[3] = {0, 0, 0};
        for (size_t k = 0; k < ns->count; k++)
            for (int d = 0; d < 3; d++)
                c[d] += m->xyz[3 * ns->nodes[k] + d] / (double)ns->count;
        fprintf(f, "  %-22s %6zu nodes", ns->name, ns->count);
        if (ns->count)
            fprintf(f, "  centroid %.6g %.6g %.6g", c[0], c[1], c[2]);
        fprintf(f, "\n");
    }
    if (m->set_count > 40)
        fprintf(f, "  ... %zu more\n", m->set_count - 40);
}

static int cmd_info(int argc, char **argv)
{
    if (argc >= 2 && (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h"))) {
        printf("usage: morphcam info MESH\n\nPrints node and element counts, the bounding box, parts with element\n"
               "quality (aspect ratio, corner angles, warpage, Jacobian, inverted elements) and node sets.\n");
        return 0;
    }
    if (argc != 2)
        return usage_error("info", "expects one mesh file%s", NULL);
    char msg[600];
    mc_loaded l;
    mc_status st = mc_load_mesh(argv[1], &l, msg, sizeof msg);
    if (st) {
        fprintf(stderr, "morphcam info: %s\n", msg);
        return exit_for(st);
    }
    print_info(stdout, argv[1], &l, &l.mesh, l.format);
    mc_loaded_free(&l);
    return 0;
}

/* ---- convert ---- */

static int cmd_convert(int argc, char **argv)
{
    if (argc >= 2 && (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h"))) {
        printf("usage: morphcam convert IN OUT [--unit mm|cm|m|in] [--up x|y|z]\n\n"
               "Converts a mesh between formats (by extension). A deck converted to its own format\n"
               "comes out byte for byte. --unit and --up say what IN is in when the file does not\n"
               "(defaults: decks and STL mm, Z up; OBJ and glTF m, Y up); glTF is written in metres, +Y up.\n");
        return 0;
    }
    const char *in = NULL, *out = NULL;
    double unit = 0;
    int up = -1;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--unit") && i + 1 < argc) {
            const char *u = argv[++i];
            unit = !strcmp(u, "mm") ? 0.001 : !strcmp(u, "cm") ? 0.01 : !strcmp(u, "m") ? 1 : !strcmp(u, "in") ? 0.0254 : -1;
            if (unit < 0)
                return usage_error("convert", "unknown unit '%s' (mm, cm, m, in)", u);
        } else if (!strcmp(argv[i], "--up") && i + 1 < argc) {
            const char *u = argv[++i];
            up = !strcmp(u, "x") ? 0 : !strcmp(u, "y") ? 1 : !strcmp(u, "z") ? 2 : -2;
            if (up < -1)
                return usage_error("convert", "unknown up axis '%s' (x, y, z)", u);
        } else if (argv[i][0] == '-' && argv[i][1]) {
            return usage_error("convert", "unknown option '%s'", argv[i]);
        } else if (!in) {
            in = argv[i];
        } else if (!out) {
            out = argv[i];
        } else {
            return usage_error("convert", "too many arguments ('%s')", argv[i]);
        }
    }
    if (!in || !out)
        return usage_error("convert", "expects IN and OUT%s", NULL);
    if (mc_format_from_path(out) == MC_FORMAT_UNKNOWN)
        return usage_error("convert", "unknown output format for '%s'", out);
    char msg[600];
    mc_loaded l;
    mc_status st = mc_load_mesh(in, &l, msg, sizeof msg);
    if (st) {
        fprintf(stderr, "morphcam convert: %s\n", msg);
        return exit_for(st);
    }
    if (unit > 0)
        l.mesh.frame.unit_m = unit;
    else if (l.mesh.frame.unit_m <= 0)
        l.mesh.frame.unit_m = mc_mesh_unit_or_default(&l.mesh, l.format);
    if (up >= 0)
        l.mesh.frame.up_axis = up;
    char extras[512];
    snprintf(extras, sizeof extras, "{\"morphcam\":{\"version\":\"%s\",\"command\":\"convert\",\"source\":\"%s\"}}",
             MC_VERSION, strrchr(in, '/') ? strrchr(in, '/') + 1 : in);
    for (char *p = extras; *p; p++)
        if (*p == '\\')
            *p = '/';
    st = mc_save_mesh(out, &l.mesh, &l, extras, msg, sizeof msg);
    mc_loaded_free(&l);
    if (st) {
        fprintf(stderr, "morphcam convert: %s\n", msg);
        return EXIT_RUNTIME;
    }
    printf("wrote %s\n", out);
    return 0;
}




/* ---- contour ---- */

static int cmd_contour(int argc, char **argv)
{
    if (argc >= 2 && (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h"))) {
        printf("usage: morphcam contour IMAGE -o CONTOUR.csv [--overlay OVERLAY.png] [--background PLATE]\n"
               "                        [--segment auto|backdrop|grabcut] [--mu 0.2] [--work PX]\n"
               "                        [--sigma PX] [--keep-shadow] [--min-width PX] [--debug DIR]\n\n"
               "Finds the object's closed subpixel contour: the object is the image's alpha channel when it\n"
               "has one, else what differs from the background plate (an empty-studio shot) or from the\n"
               "frame border's colour; its outline starts a GVF snake on a working image (--work, longest side,\n"
               "default 640 px), and the result is polished on the full-resolution edge map.\n"
               "--segment: a photo of a scene (a street, a wall) rather than a plain studio backdrop does not\n"
               "fit the backdrop model (its border's residual is over 0.03); there `auto` (the default)\n"
               "finds the object by GrabCut instead (OpenCV; from the frame less 2 %% on every side, which\n"
               "is taken as scene), and the snake and polish start from its mask. `backdrop` never does,\n"
               "`grabcut` always does. An alpha channel or a plate is used as given.\n"
               "A soft shadow cast on the backdrop (its colour darkened, fading in) is not the object; the\n"
               "snake then stays within 2 working pixels of the mask's outline. --keep-shadow keeps the\n"
               "shadow in the mask and lets the snake follow the GVF alone.\n"
               "--min-width PX cuts off protrusions narrower than PX input pixels (an antenna, a mirror\n"
               "stalk: not part of a body profile). The default 0 keeps them, down to what the working\n"
               "resolution resolves (about 2 working pixels).\n"
               "CONTOUR.csv: header x,y, one point per pixel of arc length, input pixel coordinates (pixel\n"
               "centres at integers, x right, y down), closed (the first point is not repeated).\n"
               "--debug DIR writes, at the working resolution, edge.png (the edge map), gvf.png (the field:\n"
               "hue the direction, brightness the magnitude), mask.png (the object mask) and gvf.pfm.\n"
               "Exit 2 for a frame with no object (blank, or nothing differing from the backdrop).\n");
        return 0;
    }
    const char *img = NULL, *out = NULL, *overlay = NULL, *plate = NULL, *debug = NULL;
    mc_segment_mode seg = MC_SEGMENT_AUTO;
    mc_segment_info si;
    mc_contour_params cp;
    memset(&cp, 0, sizeof cp);
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(a, "-o") && v) { out = v; i++; }
        else if (!strcmp(a, "--overlay") && v) { overlay = v; i++; }
        else if (!strcmp(a, "--background") && v) { plate = v; i++; }
        else if (!strcmp(a, "--debug") && v) { debug = v; cp.keep_debug = 1; i++; }
        else if (!strcmp(a, "--keep-shadow")) cp.keep_shadow = 1;
        else if (!strcmp(a, "--segment") && v) {
            int m = mc_segment_mode_parse(v);
            if (m < 0)
                return usage_error("contour", "--segment wants auto, backdrop or grabcut, not '%s'", v);
            seg = (mc_segment_mode)m;
            i++;
        } else if (!strcmp(a, "--min-width") && v) {
            if (!parse_pos(v, &cp.min_width_px))
                return usage_error("contour", "--min-width wants a width in pixels, not '%s'", v);
            i++;
        }
        else if (!strcmp(a, "--mu") && v) {
            if (!parse_pos(v, &cp.mu) || cp.mu > 0.25)
                return usage_error("contour", "--mu wants a value in (0, 0.25], not '%s'", v);
            i++;
        } else if (!strcmp(a, "--sigma") && v) {
            if (!parse_pos(v, &cp.sigma_px) || cp.sigma_px > 20)
                return usage_error("contour", "--sigma wants (0, 20] pixels, not '%s'", v);
            i++;
        } else if (!strcmp(a, "--work") && v) {
            size_t wpx;
            if (!parse_size(v, &wpx) || wpx < 64 || wpx > 8192)
                return usage_error("contour", "--work wants 64 to 8192 pixels, not '%s'", v);
            cp.work_px = (int)wpx;
            i++;
        } else if (a[0] != '-' && !img) {
            img = a;
        } else {
            return usage_error("contour", "unknown or incomplete option '%s'", a);
        }
    }
    if (!img || !out)
        return usage_error("contour", "needs IMAGE and -o CONTOUR.csv%s", NULL);
    char msg[600];
    mc_image im, bgim;
    memset(&bgim, 0, sizeof bgim);
    mc_status st = mc_image_load(img, &im, msg, sizeof msg);
    if (st) {
        fprintf(stderr, "morphcam contour: %s\n", msg);
        return exit_for(st);
    }
    if (plate) {
        st = mc_image_load(plate, &bgim, msg, sizeof msg);
        if (!st && (bgim.w != im.w || bgim.h != im.h || bgim.channels - bgim.has_alpha != im.channels - im.has_alpha)) {
            snprintf(msg, sizeof msg, "%s: the plate is %dx%d with %d colour channels, the image %dx%d with %d", plate,
                     bgim.w, bgim.h, bgim.channels - bgim.has_alpha, im.w, im.h, im.channels - im.has_alpha);
            st = MC_ERR_FORMAT;
        }
        if (st) {
            fprintf(stderr, "morphcam contour: %s\n", msg);
            mc_image_free(&im);
            mc_image_free(&bgim);
            return exit_for(st);
        }
    }
    int nc = im.channels - im.has_alpha;
    mc_plane ch[4], bg[4], al;
    for (int c = 0; c < nc; c++) {
        ch[c] = mc_image_plane(&im, c);
        if (plate)
            bg[c] = mc_image_plane(&bgim, c);
    }
    if (im.has_alpha)
        al = mc_image_plane(&im, im.channels - 1);
    mc_contour_result r;
    st = mc_segment_contour(ch, nc, im.has_alpha ? &al : NULL, plate ? bg : NULL, &cp, seg, NULL, &r, &si);
    if (st) {
        if (st == MC_ERR_NUMERIC)
            fprintf(stderr, "morphcam contour: %s: no object found (the frame is blank or nothing in it differs from "
                            "the backdrop)\n", img);
        else
            fprintf(stderr, "morphcam contour: %s: %s\n", img, mc_status_str(st));
        mc_image_free(&im);
        mc_image_free(&bgim);
        return st == MC_ERR_NUMERIC ? EXIT_USAGE : EXIT_RUNTIME;
    }
    if (r.touches_border)
        fprintf(stderr, "morphcam contour: %s: warning: the object touches the frame's edge; the contour follows the "
                        "edge there\n", img);
    char *text = NULL;
    size_t tl = 0;
    FILE *mf = open_memstream(&text, &tl);
    if (mf) {
        fprintf(mf, "x,y\n");
        for (size_t i = 0; i < r.count; i++)
            fprintf(mf, "%.3f,%.3f\n", r.xy[2 * i], r.xy[2 * i + 1]);
        fclose(mf);
        st = mc_io_write_atomic(out, text, tl, msg, sizeof msg);
        free(text);
    } else {
        st = MC_ERR_NOMEM;
    }
    if (!st && overlay) {
        const float *pl[3] = {ch[0].data, ch[nc >= 3 ? 1 : 0].data, ch[nc >= 3 ? 2 : 0].data};
        mc_canvas *cv = mc_canvas_from_planes(pl, nc >= 3 ? 3 : 1, im.w, im.h, (size_t)im.w);
        if (cv) {
            int th = im.w > 1600 ? 3 : 2;
            mc_canvas_polyline(cv, r.xy, r.count, 1, (mc_rgb){20, 230, 60}, th);
            st = mc_canvas_save_png(cv, overlay, msg, sizeof msg);
            mc_canvas_destroy(cv);
        }
    }
    if (!st && debug && r.debug_edge) {
        st = mc_io_mkdirs(debug, msg, sizeof msg);
        int dw = r.debug_w, dh = r.debug_h;
        size_t dn = (size_t)dw * dh;
        float *pic = malloc(sizeof(float) * 3 * dn);
        if (!st && pic) {
            char path[4200];
            const float *g1[1] = {r.debug_edge};
            mc_canvas *cv = mc_canvas_from_planes(g1, 1, dw, dh, (size_t)dw);
            snprintf(path, sizeof path, "%s/edge.png", debug);
            st = cv ? mc_canvas_save_png(cv, path, msg, sizeof msg) : MC_ERR_NOMEM;
            mc_canvas_destroy(cv);
            const float *g2[1] = {r.debug_mask};
            cv = mc_canvas_from_planes(g2, 1, dw, dh, (size_t)dw);
            snprintf(path, sizeof path, "%s/mask.png", debug);
            if (!st)
                st = cv ? mc_canvas_save_png(cv, path, msg, sizeof msg) : MC_ERR_NOMEM;
            mc_canvas_destroy(cv);
            /* field as colour: hue from the direction, value from the magnitude */
            float mmax = 1e-12f;
            for (size_t k = 0; k < dn; k++)
                mmax = fmaxf(mmax, hypotf(r.debug_u[k], r.debug_v[k]));
            for (size_t k = 0; k < dn; k++) {
                float hue = (atan2f(r.debug_v[k], r.debug_u[k]) + 3.14159265f) / (2 * 3.14159265f) * 6.0f;
                float val = sqrtf(hypotf(r.debug_u[k], r.debug_v[k]) / mmax);
                int hi = (int)hue % 6;
                float fr = hue - floorf(hue), q = val * (1 - fr), t = val * fr;
                float rgb[6][3] = {{val, t, 0}, {q, val, 0}, {0, val, t}, {0, q, val}, {t, 0, val}, {val, 0, q}};
                for (int c = 0; c < 3; c++)
                    pic[(size_t)c * dn + k] = rgb[hi][c];
            }
            const float *g3[3] = {pic, pic + dn, pic + 2 * dn};
            cv = mc_canvas_from_planes(g3, 3, dw, dh, (size_t)dw);
            snprintf(path, sizeof path, "%s/gvf.png", debug);
            if (!st)
                st = cv ? mc_canvas_save_png(cv, path, msg, sizeof msg) : MC_ERR_NOMEM;
            mc_canvas_destroy(cv);
            memset(pic + 2 * dn, 0, sizeof(float) * dn);
            mc_plane P[3] = {{dw, dh, (size_t)dw, r.debug_u}, {dw, dh, (size_t)dw, r.debug_v}, {dw, dh, (size_t)dw, pic + 2 * dn}};
            snprintf(path, sizeof path, "%s/gvf.pfm", debug);
            if (!st)
                st = mc_pfm_write(path, P, 3, msg, sizeof msg);
        }
        free(pic);
    }
    if (st) {
        fprintf(stderr, "morphcam contour: %s\n", msg);
        mc_contour_result_free(&r);
        mc_image_free(&im);
        mc_image_free(&bgim);
        return EXIT_RUNTIME;
    }
    double xmin = 1e30, xmax = -1e30, ymin = 1e30, ymax = -1e30;
    for (size_t i = 0; i < r.count; i++) {
        xmin = fmin(xmin, r.xy[2 * i]);
        xmax = fmax(xmax, r.xy[2 * i]);
        ymin = fmin(ymin, r.xy[2 * i + 1]);
        ymax = fmax(ymax, r.xy[2 * i + 1]);
    }
    printf("%s: %zu points, box %.1f x %.1f px (height/length %.4f), object %s (backdrop residual %.3f%s), shadow %.1f %% of the frame left "
           "out, snake %d steps%s, %zu points moved out to a faint top, %zu onto a band's chroma, %zu back in onto "
           "the body's tint, %zu px of slit filled; "
           "%.1f ms prepare, %.1f ms GVF "
           "(%d V-cycles), %.1f ms snake, %.1f ms polish\n",
           img, r.count, xmax - xmin, ymax - ymin, (ymax - ymin) / (xmax - xmin), si.segmented ? "by GrabCut" : r.from_alpha ? "from alpha" : "from colour",
           si.segmented ? si.backdrop_residual : r.backdrop_residual,
           !si.segmented ? "" : seg == MC_SEGMENT_GRABCUT ? ": --segment grabcut" : ": a scene, segmented by GrabCut",
           100 * r.shadow_frac, r.snake.iterations, r.snake.converged ? "" : " (not converged)", r.departed, r.chroma_moved, r.chroma_retreated, r.slit_px,
           r.ms_prepare, r.ms_gvf, r.gvf.cycles,
           r.ms_snake, r.ms_polish);
    printf("wrote %s%s%s\n", out, overlay ? " and " : "", overlay ? overlay : "");
    mc_contour_result_free(&r);
    mc_image_free(&im);
    mc_image_free(&bgim);
    return 0;
}

/* ---- gvf ---- */

static int cmd_gvf(int argc, char **argv)
{
    if (argc >= 2 && (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h"))) {
        printf("usage: morphcam gvf IMAGE|--edge EDGE.pfm -o FIELD.pfm [--mu 0.2] [--iterations N | --tol T]\n"
               "                    [--scheme reference|fast] [--sigma PX] [--edge-out EDGE.pfm]\n\n"
               "Computes the gradient vector flow field (Xu & Prince 1998) and writes it as a 3-channel\n"
               "Portable Float Map: u (x, right) in the first channel, v (y, down) in the second, 0 in the\n"
               "third (OpenCV reads it; it shows them as R, G, B). From IMAGE: the channels are smoothed by\n"
               "a Gaussian (--sigma, default 1 px) and the edge map is the colour structure tensor's largest\n"
               "eigenvalue (|grad I|^2 for gray), normalised to [0, 1]. --edge takes f as given (normalised).\n"
               "--scheme reference is Xu and Prince's published iteration (--iterations, default 80, or\n"
               "until a sweep changes less than --tol); fast (default) is a multigrid solver of the same\n"
               "equations, to --tol (default 1e-6) or 40 V-cycles.\n");
        return 0;
    }
    const char *img = NULL, *edge = NULL, *out = NULL, *edge_out = NULL;
    double mu = 0.2, tol = 0, sigma = 1.0;
    int iterations = 0, reference = 0;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(a, "-o") && v) { out = v; i++; }
        else if (!strcmp(a, "--edge") && v) { edge = v; i++; }
        else if (!strcmp(a, "--edge-out") && v) { edge_out = v; i++; }
        else if (!strcmp(a, "--mu") && v) {
            if (!parse_pos(v, &mu) || mu > 0.25)
                return usage_error("gvf", "--mu wants a value in (0, 0.25], not '%s'", v);
            i++;
        } else if (!strcmp(a, "--sigma") && v) {
            char *e;
            sigma = strtod(v, &e);
            if (*e || sigma < 0 || sigma > 50)
                return usage_error("gvf", "--sigma wants 0 to 50 pixels, not '%s'", v);
            i++;
        } else if (!strcmp(a, "--iterations") && v) {
            size_t n;
            if (!parse_size(v, &n) || n > 10000000)
                return usage_error("gvf", "--iterations wants a positive count, not '%s'", v);
            iterations = (int)n;
            i++;
        } else if (!strcmp(a, "--tol") && v) {
            if (!parse_pos(v, &tol))
                return usage_error("gvf", "--tol wants a positive number, not '%s'", v);
            i++;
        } else if (!strcmp(a, "--scheme") && v) {
            if (!strcmp(v, "reference")) reference = 1;
            else if (!strcmp(v, "fast")) reference = 0;
            else return usage_error("gvf", "unknown scheme '%s' (reference, fast)", v);
            i++;
        } else if (a[0] != '-' && !img) {
            img = a;
        } else {
            return usage_error("gvf", "unknown or incomplete option '%s'", a);
        }
    }
    if ((!img && !edge) || (img && edge) || !out)
        return usage_error("gvf", "needs IMAGE or --edge EDGE.pfm, and -o FIELD.pfm%s", NULL);
    char msg[600];
    mc_plane f;
    memset(&f, 0, sizeof f);
    mc_status st;
    if (edge) {
        st = mc_pfm_read(edge, &f, msg, sizeof msg);
        if (st) {
            fprintf(stderr, "morphcam gvf: %s\n", msg);
            return exit_for(st);
        }
    } else {
        mc_image im;
        st = mc_image_load(img, &im, msg, sizeof msg);
        if (st) {
            fprintf(stderr, "morphcam gvf: %s\n", msg);
            return exit_for(st);
        }
        int nc = im.has_alpha ? im.channels - 1 : im.channels;
        mc_plane ch[4];
        float *scratch = malloc(sizeof(float) * (size_t)im.w * im.h);
        f.w = im.w;
        f.h = im.h;
        f.stride = (size_t)im.w;
        f.data = malloc(sizeof(float) * (size_t)im.w * im.h);
        if (!scratch || !f.data) {
            free(scratch);
            free(f.data);
            mc_image_free(&im);
            return EXIT_RUNTIME;
        }
        for (int c = 0; c < nc; c++) {
            ch[c] = mc_image_plane(&im, c);
            mc_plane_gaussian(&ch[c], sigma, scratch);
        }
        if (mc_edge_map(ch, nc, &f) == MC_ADJUSTED)
            fprintf(stderr, "morphcam gvf: %s: warning: the image is flat; the field is zero\n", img);
        free(scratch);
        mc_image_free(&im);
    }
    if (edge_out && (st = mc_pfm_write(edge_out, &f, 1, msg, sizeof msg))) {
        fprintf(stderr, "morphcam gvf: %s\n", msg);
        free(f.data);
        return EXIT_RUNTIME;
    }
    size_t n = (size_t)f.w * f.h;
    float *uv = malloc(sizeof(float) * 3 * n);
    if (!uv) {
        free(f.data);
        return EXIT_RUNTIME;
    }
    mc_plane P[3] = {{f.w, f.h, (size_t)f.w, uv}, {f.w, f.h, (size_t)f.w, uv + n}, {f.w, f.h, (size_t)f.w, uv + 2 * n}};
    memset(uv + 2 * n, 0, sizeof(float) * n);
    clock_t t0 = clock();
    if (reference) {
        int done = 0;
        st = mc_gvf_reference(&f, mu, iterations ? iterations : (tol > 0 ? 10000000 : 80), tol, &P[0], &P[1], &done);
        if (!st)
            printf("reference: %d sweeps, %.2f s CPU\n", done, (double)(clock() - t0) / CLOCKS_PER_SEC);
    } else {
        float *scratch = malloc(sizeof(float) * mc_gvf_scratch_size(f.w, f.h));
        mc_gvf_stats gs;
        st = scratch ? mc_gvf_fast(&f, mu, tol, iterations ? iterations : 40, &P[0], &P[1], scratch, &gs) : MC_ERR_NOMEM;
        if (!st)
            printf("fast: %d V-cycles on %d levels, residual %.2e, %.3f s CPU\n", gs.cycles, gs.levels, gs.residual,
                   (double)(clock() - t0) / CLOCKS_PER_SEC);
        free(scratch);
    }
    if (!st)
        st = mc_pfm_write(out, P, 3, msg, sizeof msg);
    else
        snprintf(msg, sizeof msg, "%s", mc_status_str(st));
    free(uv);
    free(f.data);
    if (st) {
        fprintf(stderr, "morphcam gvf: %s\n", msg);
        return EXIT_RUNTIME;
    }
    printf("wrote %s (%dx%d, u v 0)\n", out, P[0].w, P[0].h);
    return 0;
}

/* ---- template inspect ---- */

static int cmd_inspect(int argc, char **argv)
{
    if (argc < 2 || !strcmp(argv[1], "--help") || !strcmp(argv[1], "-h")) {
        printf("usage: morphcam template inspect MESH -o DIR [--view side|top|front|plan] [--up x|y|z]\n"
               "                                 [--resolution MM] [--lattice L,M,N] [--basis bernstein|bspline]\n"
               "                                 [--features PINS.json] [--width PX]\n\n"
               "Analyses a template (step 1 of the method) and writes DIR/profile.json (PCA frame, view,\n"
               "outer contour with the node of each point, feature points, control box CB0 and its control\n"
               "polygon) and DIR/profile.png (the projected mesh, contour, labelled features and lattice).\n"
               "Feature points come from node sets named as feature codes, else are detected; PINS.json\n"
               "(the \"features\" of a profile.json, edited) moves or adds named points.\n"
               "Defaults: --view plan for a flat template (a leaf), else side; --up from the file (decks and STL z, OBJ and glTF y), CB0 12,6,2 Bernstein.\n");
        return argc < 2 ? EXIT_USAGE : 0;
    }
    const char *mesh = NULL, *dir = NULL, *pins = NULL;
    mc_analyze_options o;
    memset(&o, 0, sizeof o);
    o.up_axis = -1;
    o.view = MC_VIEW_AUTO;
    int width = 1800;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(a, "-o") && v) {
            dir = v;
            i++;
        } else if (!strcmp(a, "--view") && v) {
            if (!strcmp(v, "side")) o.view = MC_VIEW_SIDE;
            else if (!strcmp(v, "top")) o.view = MC_VIEW_TOP;
            else if (!strcmp(v, "front")) o.view = MC_VIEW_FRONT;
            else if (!strcmp(v, "plan")) o.view = MC_VIEW_PLAN;
            else return usage_error("template inspect", "unknown view '%s' (side, top, front, plan)", v);
            i++;
        } else if (!strcmp(a, "--up") && v) {
            o.up_axis = !strcmp(v, "x") ? 0 : !strcmp(v, "y") ? 1 : !strcmp(v, "z") ? 2 : -2;
            if (o.up_axis < -1)
                return usage_error("template inspect", "unknown up axis '%s' (x, y, z)", v);
            i++;
        } else if (!strcmp(a, "--resolution") && v) {
            if (!parse_pos(v, &o.contour.resolution))
                return usage_error("template inspect", "--resolution wants a positive length, not '%s'", v);
            i++;
        } else if (!strcmp(a, "--lattice") && v) {
            if (sscanf(v, "%d,%d,%d", &o.cb0.l, &o.cb0.m, &o.cb0.n) != 3 || o.cb0.l < 2 || o.cb0.m < 2 ||
                o.cb0.n < 2 || o.cb0.l > 64 || o.cb0.m > 64 || o.cb0.n > 64)
                return usage_error("template inspect", "--lattice wants L,M,N from 2 to 64, not '%s'", v);
            i++;
        } else if (!strcmp(a, "--basis") && v) {
            if (!strcmp(v, "bernstein")) o.cb0.basis = MC_BASIS_BERNSTEIN;
            else if (!strcmp(v, "bspline")) o.cb0.basis = MC_BASIS_BSPLINE;
            else return usage_error("template inspect", "unknown basis '%s' (bernstein, bspline)", v);
            i++;
        } else if (!strcmp(a, "--features") && v) {
            pins = v;
            i++;
        } else if (!strcmp(a, "--width") && v) {
            width = atoi(v);
            if (width < 200 || width > 20000)
                return usage_error("template inspect", "--width wants 200 to 20000 pixels, not '%s'", v);
            i++;
        } else if (a[0] != '-' && !mesh) {
            mesh = a;
        } else {
            return usage_error("template inspect", "unknown or incomplete option '%s'", a);
        }
    }
    if (!mesh || !dir)
        return usage_error("template inspect", "needs MESH and -o DIR%s", NULL);
    char msg[600];
    mc_loaded l;
    mc_status st = mc_load_mesh(mesh, &l, msg, sizeof msg);
    if (st) {
        fprintf(stderr, "morphcam template inspect: %s\n", msg);
        return exit_for(st);
    }
    mc_template_profile p;
    st = mc_template_analyze(&l.mesh, &o, &p);
    if (st) {
        fprintf(stderr, "morphcam template inspect: %s: %s\n", mesh,
                st == MC_ERR_NUMERIC ? "the mesh has no extent in two directions (a point or a line) or non-finite "
                                       "coordinates"
                                     : mc_status_str(st));
        mc_loaded_free(&l);
        return exit_for(st == MC_ERR_NUMERIC ? MC_ERR_FORMAT : st);
    }
    if (pins && (st = mc_profile_apply_features(&p, pins, msg, sizeof msg))) {
        fprintf(stderr, "morphcam template inspect: %s\n", msg);
        mc_template_profile_free(&p);
        mc_loaded_free(&l);
        return exit_for(st);
    }
    if (pins) { /* CB0's control polygon follows the edited features */
        mc_cb0_free(&p.cb0);
        st = mc_cb0_build(&l.mesh, &p.view, &p.contour, p.features, p.feature_count, &o.cb0, &p.cb0);
    }
    char pj[4200], pp[4200];
    snprintf(pj, sizeof pj, "%s/profile.json", dir);
    snprintf(pp, sizeof pp, "%s/profile.png", dir);
    if (!st)
        st = mc_io_mkdirs(dir, msg, sizeof msg);
    const char *base = strrchr(mesh, '/') ? strrchr(mesh, '/') + 1 : mesh;
    if (!st)
        st = mc_profile_write_json(&p, &l.mesh, base, pj, msg, sizeof msg);
    if (!st)
        st = mc_profile_write_png(&p, &l.mesh, width, pp, msg, sizeof msg);
    if (st) {
        fprintf(stderr, "morphcam template inspect: %s\n", msg);
        mc_template_profile_free(&p);
        mc_loaded_free(&l);
        return EXIT_RUNTIME;
    }
    printf("%s: %zu contour points, %zu piece%s, %zu feature points (%s), CB0 %dx%dx%d\n", mesh, p.contour.count,
           p.pieces, p.pieces == 1 ? "" : "s", p.feature_count,
           p.feature_count && p.features[0].from_set ? "from node sets" : "detected", p.cb0.lattice.l,
           p.cb0.lattice.m, p.cb0.lattice.n);
    for (size_t i = 0; i < p.feature_count; i++)
        printf("  %-18s u %10.2f  v %10.2f\n", p.features[i].name, p.features[i].uv[0], p.features[i].uv[1]);
    printf("wrote %s and %s\n", pj, pp);
    mc_template_profile_free(&p);
    mc_loaded_free(&l);
    return 0;
}

/* ---- template ---- */

static int cmd_template(int argc, char **argv)
{
    if (argc >= 2 && !strcmp(argv[1], "inspect"))
        return cmd_inspect(argc - 1, argv + 1);
    if (argc < 2 || !strcmp(argv[1], "--help") || !strcmp(argv[1], "-h")) {
        printf("usage: morphcam template sedan|leaf -o FILE [--nodes N] [--length MM] [--width MM]\n"
               "                         [--height MM] [--wheelbase MM] [--open-arches]\n\n"
               "Generates a built-in template in millimetres:\n"
               "  sedan  quad shell body (parts front_bumper, hood, windshield, roof, backlight, deck_lid,\n"
               "         rear_bumper, front_fender, front_door, rear_door, rear_quarter, greenhouse), wheel\n"
               "         arches cut out, feature codes as node sets, four wheels as rigid parts wheel_fl,\n"
               "         wheel_fr, wheel_rl, wheel_rr (--open-arches: none, a clay buck); --nodes 3000 ..\n"
               "         20000000 (default 100000)\n"
               "  leaf   triangle shell blade in the x-y plane, node sets base and tip (default 20000 nodes)\n"
               "FILE may be any mesh format (.k .bdf .inp .obj .stl .glb .gltf).\n"
               "'morphcam template inspect MESH -o DIR' analyses a template (see its --help).\n");
        return argc < 2 ? EXIT_USAGE : 0;
    }
    const char *kind = argv[1], *out = NULL;
    mc_sedan_params sp;
    memset(&sp, 0, sizeof sp);
    mc_leaf_params lp;
    memset(&lp, 0, sizeof lp);
    size_t nodes = 0;
    double length = 0, width = 0, height = 0, wheelbase = 0;
    for (int i = 2; i < argc; i++) {
        const char *a = argv[i];
        const char *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(a, "-o") && v) {
            out = v;
            i++;
        } else if (!strcmp(a, "--open-arches")) {
            sp.open_arches = 1;
        } else if (!strcmp(a, "--nodes") && v) {
            if (!parse_size(v, &nodes) || nodes < 3000 || nodes > 20000000)
                return usage_error("template", "--nodes wants a count from 3000 to 20000000, not '%s'", v);
            i++;
        } else if ((!strcmp(a, "--length") || !strcmp(a, "--width") || !strcmp(a, "--height") ||
                    !strcmp(a, "--wheelbase")) && v) {
            double x;
            if (!parse_pos(v, &x))
                return usage_error("template", "a positive length in mm is needed, not '%s'", v);
            if (!strcmp(a, "--length")) length = x;
            else if (!strcmp(a, "--width")) width = x;
            else if (!strcmp(a, "--height")) height = x;
            else wheelbase = x;
            i++;
        } else {
            return usage_error("template", "unknown or incomplete option '%s'", a);
        }
    }
    if (!out)
        return usage_error("template", "needs -o FILE%s", NULL);
    if (mc_format_from_path(out) == MC_FORMAT_UNKNOWN)
        return usage_error("template", "unknown output format for '%s'", out);
    mc_mesh m;
    memset(&m, 0, sizeof m);
    mc_status st;
    clock_t t0 = clock();
    if (!strcmp(kind, "sedan")) {
        sp.target_nodes = nodes;
        sp.length_mm = length;
        sp.width_mm = width;
        sp.height_mm = height;
        sp.wheelbase_mm = wheelbase;
        st = mc_template_sedan(&sp, &m);
    } else if (!strcmp(kind, "leaf")) {
        lp.target_nodes = nodes;
        lp.length_mm = length;
        lp.width_mm = width;
        st = mc_template_leaf(&lp, &m);
    } else {
        return usage_error("template", "unknown template '%s' (sedan, leaf)", kind);
    }
    if (st) {
        fprintf(stderr, "morphcam template: cannot build the %s: %s (check the dimensions)\n", kind, mc_status_str(st));
        return exit_for(st);
    }
    double tgen = (double)(clock() - t0) / CLOCKS_PER_SEC;
    char extras[512], msg[600];
    snprintf(extras, sizeof extras,
             "{\"morphcam\":{\"version\":\"%s\",\"command\":\"template\",\"template\":\"%s\",\"nodes\":%zu,"
             "\"units\":\"mm\"}}",
             MC_VERSION, kind, m.node_count);
    st = mc_save_mesh(out, &m, NULL, extras, msg, sizeof msg);
    if (st) {
        fprintf(stderr, "morphcam template: %s\n", msg);
        mc_mesh_free(&m);
        return EXIT_RUNTIME;
    }
    printf("wrote %s: %s, %zu nodes, %zu elements, %zu parts, %zu node sets (built in %.2f s)\n", out, kind,
           m.node_count, m.elem_count, m.part_count, m.set_count, tgen);
    mc_mesh_free(&m);
    return 0;
}

/* ---- demo ---- */

int main(int argc, char **argv)
{
    if (argc < 2) {
        fputs(main_help, stderr);
        return EXIT_USAGE;
    }
    const char *c = argv[1];
    if (!strcmp(c, "--help") || !strcmp(c, "-h") || !strcmp(c, "help")) {
        fputs(main_help, stdout);
        return 0;
    }
    if (!strcmp(c, "--version")) {
        printf("morphcam %s\n", MC_VERSION);
        return 0;
    }
    if (!strcmp(c, "info"))
        return cmd_info(argc - 1, argv + 1);
    if (!strcmp(c, "convert"))
        return cmd_convert(argc - 1, argv + 1);
    if (!strcmp(c, "template"))
        return cmd_template(argc - 1, argv + 1);
    if (!strcmp(c, "contour"))
        return cmd_contour(argc - 1, argv + 1);
    if (!strcmp(c, "gvf"))
        return cmd_gvf(argc - 1, argv + 1);
    if (!strcmp(c, "demo"))
        return mc_cmd_demo(argc - 1, argv + 1);
    if (!strcmp(c, "run"))
        return mc_cmd_run(argc - 1, argv + 1);
    if (!strcmp(c, "deform"))
        return mc_cmd_deform(argc - 1, argv + 1);
    fprintf(stderr, "morphcam: unknown command '%s'\n\n%s", c, main_help);
    return EXIT_USAGE;
}
