/* Commands run, deform and demo: the offline run of the capture loop on one image, a
 * saved CB0 -> CB1 lattice pair applied to another mesh, and the main job on the
 * embedded default. Depends on pipeline.h, cli.h, meshio.h, image.h. */
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "image.h"
#include "meshio.h"
#include "pipeline.h"

#ifndef MC_DATA_DIR
#define MC_DATA_DIR "data"
#endif
#define MC_DEMO_IMAGE "samples/studio_coupe.png"

static const char *run_help =
    "usage: morphcam run --template sedan|leaf|MESH --image IMG -o DIR [options]\n"
    "       (--input file:IMG is the same; cameras come with live capture)\n\n"
    "Fits the template to the object in the photo and writes DIR/model.glb (metres, +Y up; wheels\n"
    "as their own nodes wheel_*), the morphed template in its own format (model.k for the built-ins,\n"
    "model.EXT for a deck or mesh file, only node coordinates changed), contour.csv (image px),\n"
    "overlay.png (photo, contour, feature points, the morphed profile), cb1.json (the CB0 -> CB1\n"
    "lattice pair, for 'morphcam deform') and report.json (times per stage, feature points with\n"
    "confidence, deviation per segment in mm and %% of length, element quality before and after).\n"
    "A morph that inverts an element is a failure (exit 1): only the report, contour and overlay are\n"
    "written, and a model or cb1.json a previous run left in DIR is removed.\n\n"
    "options:\n"
    "  --scale length|wheelbase|calib|free   keep the template's length (default), its wheelbase (the\n"
    "                          arch codes), true size (--mm-per-px), or the best-fitting size\n"
    "  --mm-per-px X           the calibrated scale at the object, for --scale calib\n"
    "  --facing auto|left|right  which way the photo's object faces (default: the end of its outline\n"
    "                          that is clearly lower, a car's hood, is the front; else the better fit)\n"
    "  --rotate                also fit an in-plane rotation (a camera off level; always on for a\n"
    "                          plan view, where the object may lie any way round)\n"
    "  --features PINS.json    {\"pins\": {\"nose\": [x, y], ...}} pins codes to image pixels\n"
    "  --fixed SET             a node set that must stay put (repeatable)\n"
    "  --rigid NAME            a node set or part that moves as a whole, its shape kept (repeatable)\n"
    "  --open-arches           built-in sedan without wheels (a clay body buck)\n"
    "  --nodes N               node target of a built-in template\n"
    "  --mu M                  GVF regularisation of the contour (noisier images: larger)\n"
    "  --min-width PX          cut protrusions narrower than PX image pixels (an antenna) off the contour\n"
    "  --keep-shadow           keep a soft shadow on the backdrop in the object\n"
    "  --segment auto|backdrop|grabcut  how the object is found: the backdrop model of a studio, or\n"
    "                          GrabCut for a scene (a street, a wall); auto (default) takes GrabCut\n"
    "                          where the frame's border does not fit the backdrop model\n";

typedef struct run_args {
    const char *tmpl, *image, *dir, *pins;
    const char *fixed[16], *rigid[16];
    size_t fixed_count, rigid_count;
    mc_pipeline_options o;
    double mm_per_px;
    int facing_lr; /* 0 auto, 1 left, 2 right */
} run_args;

static int parse_run(int argc, char **argv, run_args *a, const char *cmd)
{
    for (int i = 1; i < argc; i++) {
        const char *k = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(k, "--template") && v) {
            a->tmpl = v;
            i++;
        } else if (!strcmp(k, "--image") && v) {
            a->image = v;
            i++;
        } else if (!strcmp(k, "--input") && v) {
            if (strncmp(v, "file:", 5) != 0)
                return usage_error(cmd, "--input '%s': only file:PATH for now (cameras come with live capture)", v);
            a->image = v + 5 + (strncmp(v, "file://", 7) == 0 ? 2 : 0);
            i++;
        } else if (!strcmp(k, "-o") && v) {
            a->dir = v;
            i++;
        } else if (!strcmp(k, "--features") && v) {
            a->pins = v;
            i++;
        } else if (!strcmp(k, "--fixed") && v) {
            if (a->fixed_count == 16)
                return usage_error(cmd, "at most 16 --fixed sets (at '%s')", v);
            a->fixed[a->fixed_count++] = v;
            i++;
        } else if (!strcmp(k, "--rigid") && v) {
            if (a->rigid_count == 16)
                return usage_error(cmd, "at most 16 --rigid names (at '%s')", v);
            a->rigid[a->rigid_count++] = v;
            i++;
        } else if (!strcmp(k, "--scale") && v) {
            mc_scale_mode m = !strcmp(v, "length")      ? MC_SCALE_LENGTH
                              : !strcmp(v, "wheelbase") ? MC_SCALE_WHEELBASE
                              : !strcmp(v, "calib")     ? MC_SCALE_CALIB
                              : !strcmp(v, "free")      ? MC_SCALE_FREE
                                                        : (mc_scale_mode)-1;
            if ((int)m < 0)
                return usage_error(cmd, "unknown --scale '%s' (length, wheelbase, calib, free)", v);
            a->o.fit.align.scale_mode = m;
            i++;
        } else if (!strcmp(k, "--mm-per-px") && v) {
            if (!parse_pos(v, &a->mm_per_px))
                return usage_error(cmd, "--mm-per-px wants a positive number, not '%s'", v);
            i++;
        } else if (!strcmp(k, "--facing") && v) {
            a->facing_lr = !strcmp(v, "auto") ? 0 : !strcmp(v, "left") ? 1 : !strcmp(v, "right") ? 2 : -1;
            if (a->facing_lr < 0)
                return usage_error(cmd, "unknown --facing '%s' (auto, left, right)", v);
            i++;
        } else if (!strcmp(k, "--rotate")) {
            a->o.fit.align.rotate = 1;
        } else if (!strcmp(k, "--open-arches")) {
            a->o.open_arches = 1;
        } else if (!strcmp(k, "--nodes") && v) {
            if (!parse_size(v, &a->o.nodes))
                return usage_error(cmd, "--nodes wants a positive count, not '%s'", v);
            i++;
        } else if (!strcmp(k, "--mu") && v) {
            if (!parse_pos(v, &a->o.contour.mu) || a->o.contour.mu > 0.25)
                return usage_error(cmd, "--mu wants a value in (0, 0.25], not '%s'", v);
            i++;
        } else if (!strcmp(k, "--min-width") && v) {
            if (!parse_pos(v, &a->o.contour.min_width_px))
                return usage_error(cmd, "--min-width wants a width in pixels, not '%s'", v);
            i++;
        } else if (!strcmp(k, "--keep-shadow")) {
            a->o.contour.keep_shadow = 1;
        } else if (!strcmp(k, "--segment") && v) {
            int m = mc_segment_mode_parse(v);
            if (m < 0)
                return usage_error(cmd, "--segment wants auto, backdrop or grabcut, not '%s'", v);
            a->o.segment = (mc_segment_mode)m;
            i++;
        } else {
            return usage_error(cmd, "unknown or incomplete option '%s'", k);
        }
    }
    if (a->o.fit.align.scale_mode == MC_SCALE_CALIB && !(a->mm_per_px > 0))
        return usage_error(cmd, "--scale calib needs --mm-per-px (the camera calibration gives it)%s", NULL);
    return 0;
}

/* the photo, read on a thread of its own while the template is built and analysed */
typedef struct image_job {
    const char *path;
    mc_image im;
    mc_status st;
    double ms;
    char msg[1200];
} image_job;

static void *image_job_run(void *arg)
{
    image_job *j = arg;
    double t = mc_now_ms();
    j->st = mc_image_load(j->path, &j->im, j->msg, sizeof j->msg);
    j->ms = mc_now_ms() - t;
    return NULL;
}

/* the whole job: template, image, frame, files; prints where the outputs are */
static int run_job(const char *cmd, run_args *a)
{
    char msg[1200];
    mc_feature_pin *pins = NULL;
    size_t pin_count = 0;
    mc_status st;
    if (a->pins && (st = mc_pins_read(a->pins, &pins, &pin_count, msg, sizeof msg))) {
        fprintf(stderr, "morphcam %s: %s\n", cmd, msg);
        return exit_for(st);
    }
    a->o.fit.pins = pins;
    a->o.fit.pin_count = pin_count;
    a->o.fit.fixed_sets = a->fixed;
    a->o.fit.fixed_set_count = a->fixed_count;
    a->o.fit.rigid_sets = a->rigid;
    a->o.fit.rigid_set_count = a->rigid_count;
    double t0 = mc_now_ms();
    image_job job = {a->image, {0}, MC_OK, 0, {0}}; /* joined before it goes */
    pthread_t reader;
    int threaded = pthread_create(&reader, NULL, image_job_run, &job) == 0;
    mc_pipeline p;
    st = mc_pipeline_open(&p, a->tmpl, &a->o, msg, sizeof msg);
    if (threaded)
        pthread_join(reader, NULL);
    else
        image_job_run(&job);
    if (st) {
        fprintf(stderr, "morphcam %s: %s\n", cmd, msg);
        mc_image_free(&job.im);
        free(pins);
        return exit_for(st);
    }
    /* the facing asked in the photo's terms, against the template's */
    if (a->facing_lr)
        p.opt.fit.align.facing =
            (a->facing_lr == 1) == mc_profile_faces_left(&p.prof) ? MC_FACING_SAME : MC_FACING_MIRRORED;
    if (a->o.fit.align.scale_mode == MC_SCALE_CALIB) {
        double unit_mm = (p.tmpl.mesh.frame.unit_m > 0 ? p.tmpl.mesh.frame.unit_m : 0.001) * 1000;
        p.opt.fit.align.units_per_px = a->mm_per_px / unit_mm;
    }
    mc_image im = job.im;
    st = job.st;
    double ms_image = job.ms;
    if (st) {
        fprintf(stderr, "morphcam %s: %s\n", cmd, job.msg);
        mc_pipeline_close(&p);
        free(pins);
        return exit_for(st);
    }
    st = mc_pipeline_frame(&p, &im, a->image, msg, sizeof msg);
    int code = 0;
    if (st && st != MC_ERR_NUMERIC) {
        fprintf(stderr, "morphcam %s: %s\n", cmd, msg);
        code = st == MC_ERR_INVALID_ARG ? EXIT_USAGE : exit_for(st);
    } else if (st && !p.have_contour) {
        fprintf(stderr, "morphcam %s: %s\n", cmd, msg); /* no object */
        code = EXIT_USAGE;
    } else {
        if (st) {
            fprintf(stderr, "morphcam %s: %s\n", cmd, msg); /* folded or missed: reported, not exported */
            code = EXIT_RUNTIME;
        }
        if (p.contour.touches_border)
            fprintf(stderr,
                    "morphcam %s: %s: warning: the object touches the frame's edge; the contour follows the "
                    "edge there\n",
                    cmd, a->image);
        mc_status ws = mc_pipeline_write(&p, &im, a->image, a->dir, ms_image, msg, sizeof msg);
        if (ws) {
            fprintf(stderr, "morphcam %s: %s\n", cmd, msg);
            code = EXIT_RUNTIME;
        } else {
            double total = mc_now_ms() - t0;
            const mc_quality_summary *qa = &p.fit.q_after[p.tmpl.mesh.part_count],
                                     *qb = &p.fit.q_before[p.tmpl.mesh.part_count];
            double mm = (p.tmpl.mesh.frame.unit_m > 0 ? p.tmpl.mesh.frame.unit_m : 0.001) * 1000;
            if (p.segment.segmented && p.opt.segment == MC_SEGMENT_GRABCUT)
                printf("%s: the object was found by GrabCut (--segment grabcut, %.0f ms)\n", a->image,
                       p.segment.ms_segment);
            else if (p.segment.segmented)
                printf("%s: a scene, not a plain backdrop (border residual %.3f): the object was found by GrabCut "
                       "(%.0f ms)\n",
                       a->image, p.segment.backdrop_residual, p.segment.ms_segment);
            printf("%s onto %s: %zu contour points, %zu feature points, scale %.3f mm/px, facing %s; fit residual "
                   "%.1f mm (%.2f %% of length)\n",
                   p.template_name, a->image, p.contour.count, p.prof.feature_count, p.fit.sim.scale * mm,
                   p.fit.sim.mirrored ? "mirrored" : "as the template", p.fit.residual * mm,
                   100 * p.fit.residual / p.fit.length);
            printf("quality: worst aspect %.2f -> %.2f, smallest angle %.1f -> %.1f deg, %zu -> %zu elements past an "
                   "error limit, %d inverted by the morph\n",
                   qb->max_aspect, qa->max_aspect, qb->min_angle_deg, qa->min_angle_deg, qb->error, qa->error,
                   p.fit.inverted);
            printf("times: template %.0f ms, analysis %.0f ms, image %.0f ms, contour %.0f ms, fit %.0f ms, whole run "
                   "%.0f ms; DFFD smoothness %g, codes %s\n",
                   p.ms_template, p.ms_analyze, ms_image, p.ms_contour, p.ms_fit, total, p.fit.smooth_used,
                   p.fit.codes_eased == 0   ? "held"
                   : p.fit.codes_eased == 1 ? "eased (slid a little: holding them spoilt the mesh)"
                                            : "free (slid along the contour: holding them spoilt the mesh)");
            char rough[512];
            if (!code && mc_pipeline_rough(&p, rough, sizeof rough))
                fprintf(stderr, "morphcam %s: %s: warning: %s\n", cmd, a->image, rough);
            if (code)
                printf("wrote %s/: contour.csv, overlay.png, report.json (no model: the morph %s%s)\n", a->dir,
                       p.fit_missed ? "misses the contour" : "folds elements",
                       p.stale_removed ? "; a previous run's model there was removed" : "");
            else
                printf("wrote %s/: model.glb, %s, cb1.json, contour.csv, overlay.png, report.json\n", a->dir,
                       p.builtin ? "model.k" : "model.* (the template's format)");
        }
    }
    mc_image_free(&im);
    mc_pipeline_close(&p);
    free(pins);
    return code;
}

int mc_cmd_run(int argc, char **argv)
{
    if (argc >= 2 && (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h"))) {
        fputs(run_help, stdout);
        return 0;
    }
    run_args a;
    memset(&a, 0, sizeof a);
    int r = parse_run(argc, argv, &a, "run");
    if (r)
        return r;
    if (!a.tmpl || !a.image || !a.dir)
        return usage_error("run", "needs --template T, --image IMG and -o DIR%s", NULL);
    return run_job("run", &a);
}

int mc_cmd_demo(int argc, char **argv)
{
    if (argc >= 2 && (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h"))) {
        printf("usage: morphcam demo [-o DIR] [run options]\n\n"
               "The main job on the embedded default: the built-in sedan (100 k nodes, with wheels) fitted to\n"
               "the bundled studio photograph %s/%s (a generated coupe), outputs in DIR\n"
               "(default out/demo). Any 'morphcam run' option may follow (--image another photo, ...).\n",
               MC_DATA_DIR, MC_DEMO_IMAGE);
        return 0;
    }
    run_args a;
    memset(&a, 0, sizeof a);
    int r = parse_run(argc, argv, &a, "demo");
    if (r)
        return r;
    if (!a.tmpl)
        a.tmpl = "sedan";
    if (!a.dir)
        a.dir = "out/demo";
    static char img[4200];
    if (!a.image) {
        snprintf(img, sizeof img, "%s/%s", MC_DATA_DIR, MC_DEMO_IMAGE);
        a.image = img;
    }
    return run_job("demo", &a);
}

int mc_cmd_deform(int argc, char **argv)
{
    if (argc < 2 || !strcmp(argv[1], "--help") || !strcmp(argv[1], "-h")) {
        printf("usage: morphcam deform MESH --lattice cb1.json -o OUT\n\n"
               "Applies the CB0 -> CB1 lattice pair a run saved to any other mesh in the template's frame\n"
               "(inner parts, a CFD surface): every node p moves to p + FFD1(p) - FFD0(p). The mesh's unit\n"
               "is converted to the lattice's when both are known. A deck written in its own format changes\n"
               "only in its node coordinates.\n");
        return argc < 2 ? EXIT_USAGE : 0;
    }
    const char *mesh = NULL, *lat = NULL, *out = NULL;
    for (int i = 1; i < argc; i++) {
        const char *k = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(k, "--lattice") && v) {
            lat = v;
            i++;
        } else if (!strcmp(k, "-o") && v) {
            out = v;
            i++;
        } else if (k[0] != '-' && !mesh)
            mesh = k;
        else
            return usage_error("deform", "unknown or incomplete option '%s'", k);
    }
    if (!mesh || !lat || !out)
        return usage_error("deform", "needs MESH, --lattice cb1.json and -o OUT%s", NULL);
    if (mc_format_from_path(out) == MC_FORMAT_UNKNOWN)
        return usage_error("deform", "unknown output format for '%s'", out);
    char msg[1200];
    mc_lattice L0, L1;
    double lat_unit;
    mc_status st = mc_lattice_pair_read(lat, &L0, &L1, &lat_unit, msg, sizeof msg);
    if (st) {
        fprintf(stderr, "morphcam deform: %s\n", msg);
        return exit_for(st);
    }
    mc_loaded l;
    st = mc_load_mesh(mesh, &l, msg, sizeof msg);
    if (st) {
        fprintf(stderr, "morphcam deform: %s\n", msg);
        mc_lattice_free(&L0);
        mc_lattice_free(&L1);
        return exit_for(st);
    }
    double unit = l.mesh.frame.unit_m > 0 ? l.mesh.frame.unit_m : mc_mesh_unit_or_default(&l.mesh, l.format);
    double k = lat_unit > 0 && unit > 0 ? unit / lat_unit : 1; /* mesh units -> lattice units */
    for (size_t i = 0; i < 3 * l.mesh.node_count; i++)
        l.mesh.xyz[i] *= k;
    double t0 = mc_now_ms();
    st = mc_morph_apply(&L0, &L1, l.mesh.xyz, l.mesh.node_count);
    double t1 = mc_now_ms();
    for (size_t i = 0; i < 3 * l.mesh.node_count; i++)
        l.mesh.xyz[i] /= k;
    if (!st)
        st = mc_save_mesh(out, &l.mesh, &l, NULL, msg, sizeof msg);
    else
        snprintf(msg, sizeof msg, "%s: the two lattices differ", lat);
    mc_lattice_free(&L0);
    mc_lattice_free(&L1);
    size_t nodes = l.mesh.node_count;
    mc_loaded_free(&l);
    if (st) {
        fprintf(stderr, "morphcam deform: %s\n", msg);
        return EXIT_RUNTIME;
    }
    printf("deformed %zu nodes of %s in %.1f ms; wrote %s\n", nodes, mesh, t1 - t0, out);
    return 0;
}
