/* The one capture -> contour -> fit -> export loop. `morphcam run` drives it with one
 * frame from a file; live capture will drive the same mc_pipeline_frame frame after
 * frame (the template's analysis, the fit's state and the contour's workspace are kept).
 * Depends on core (mc/morph.h, mc/contour.h), meshio.h and image.h. */
#ifndef MC_APP_PIPELINE_H
#define MC_APP_PIPELINE_H

#include "image.h"
#include "mc/contour.h"
#include "mc/morph.h"
#include "meshio.h"
#include "segment.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Options of a pipeline; zero fields take the defaults. */
typedef struct mc_pipeline_options {
    size_t nodes;    /* built-in templates: node target [the template's default] */
    int open_arches; /* built-in sedan: no wheels (a clay body buck) */
    mc_contour_params contour;
    mc_segment_mode segment; /* how the object is found (segment.h) [auto] */
    mc_fit_params fit; /* pins and fixed sets point into the caller's memory */
} mc_pipeline_options;

typedef struct mc_pipeline {
    char template_name[256]; /* "sedan", "leaf" or the file's name */
    int builtin;
    mc_loaded tmpl; /* the template (and its deck, to write it back patched) */
    mc_template_profile prof;
    mc_fit fit;
    mc_contour_workspace ws;
    mc_contour_result contour; /* the last frame's */
    mc_segment_info segment;   /* and how its object was found */
    int have_contour;
    mc_pipeline_options opt;
    double ms_template, ms_analyze, ms_contour, ms_fit; /* the last call of each */
    mc_status fit_status; /* of the last frame: MC_OK, or MC_ERR_NUMERIC for an inverted element
                             or a missed contour */
    int fit_missed;       /* the last frame's fit missed the contour by over MC_PIPELINE_MISSED_PCT */
    int stale_removed;    /* files of a previous run that mc_pipeline_write took out of DIR */
    /* the template without its wheels, for a photo with open arches (a clay buck): built
     * when first needed; after a frame that found no tyres it is swapped in as the
     * template (tmpl, prof, fit), and `open_arches` says so */
    mc_loaded alt_tmpl;
    mc_template_profile alt_prof;
    mc_fit alt_fit;
    int have_alt, open_arches;
} mc_pipeline;

/** A fit whose morphed profile misses the contour by more than this (% of the length)
 *  is not exported: the contour is then not (only) the object's, or the template is not
 *  the object's kind, and the morph says nothing about it. */
#define MC_PIPELINE_MISSED_PCT 8.0

/** A fit that stands (nothing folded) but is rough: its largest miss of the contour past
 *  3 % of the length, or more than 1 % of the elements past an error limit that were not
 *  before. Returns 1 and says so in msg (what and where to look), else 0. */
int mc_pipeline_rough(const mc_pipeline *p, char *msg, size_t cap);

/** Loads (a path) or generates ("sedan", "leaf") the template, analyses it for the fit
 *  and prepares the fit. Errors name the file and line (msg). */
mc_status mc_pipeline_open(mc_pipeline *p, const char *template_spec, const mc_pipeline_options *opt, char *msg,
                           size_t cap);

/** One frame: contour (alpha, else colour against the border), then the fit. A frame with
 *  no object is MC_ERR_NUMERIC with a message; a morph that inverts an element is
 *  MC_ERR_NUMERIC too, with p->fit_status set and the result kept (nothing should be
 *  exported as if it were good), and so is one that misses the contour by more than
 *  MC_PIPELINE_MISSED_PCT (p->fit_missed set). */
mc_status mc_pipeline_frame(mc_pipeline *p, const mc_image *im, const char *image_name, char *msg, size_t cap);

/** Writes DIR/model.glb, the morphed template in its own format (model.k for the
 *  built-ins, model.EXT for a deck or mesh file, patched: only coordinates change),
 *  contour.csv, overlay.png, cb1.json and report.json, each atomically. After a morph
 *  that inverted elements only contour.csv, overlay.png and report.json are written.
 *  ms_image: the time the caller spent reading the image (for the report). */
mc_status mc_pipeline_write(mc_pipeline *p, const mc_image *im, const char *image_name, const char *dir,
                            double ms_image, char *msg, size_t cap);

void mc_pipeline_close(mc_pipeline *p);

/** Reads pins {"pins": {"nose": [x, y], ...}} (image px). *out is malloc'ed. Errors name
 *  the file and the entry. */
mc_status mc_pins_read(const char *path, mc_feature_pin **out, size_t *count, char *msg, size_t cap);

/** cb1.json: the CB0 -> CB1 lattice pair (and the frame it lives in). */
mc_status mc_lattice_pair_read(const char *path, mc_lattice *cb0, mc_lattice *cb1, double *unit_m, char *msg,
                               size_t cap);

/** Nonzero when the template's view draws it facing left (its nose or base at negative u,
 *  or no such code). */
int mc_profile_faces_left(const mc_template_profile *prof);

double mc_now_ms(void);

#ifdef __cplusplus
}
#endif
#endif
