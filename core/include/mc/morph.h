/* Fit and morph (steps 3 and 4 of the method): the image contour aligned to the
 * template's, its feature points, CB1 by periodic cubic splines resampled with CB0's
 * counts, the direct-manipulation FFD (Hsu, Hughes & Kaufman 1992) that carries CB0's
 * polygon onto CB1, and the morph of every node with rigid wheels. Depends on
 * mc/template.h and mc/quality.h; dense solves by LAPACKE. Pure computation on caller
 * memory; no I/O. */
#ifndef MC_MORPH_H
#define MC_MORPH_H

#include <stddef.h>

#include "mc/quality.h"
#include "mc/template.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- contour assessment ---- */

typedef enum mc_scale_mode {
    MC_SCALE_LENGTH = 0, /* keep the template's overall length along u (the default) */
    MC_SCALE_WHEELBASE,  /* keep the distance between the arch codes (cars) */
    MC_SCALE_CALIB,      /* true size: units_per_px from a camera calibration */
    MC_SCALE_FREE        /* least-squares similarity: the scale that fits best */
} mc_scale_mode;

typedef enum mc_facing {
    MC_FACING_AUTO = 0, /* side view: the lower ends matched (a car's hood) where both outlines have
                           one clearly lower, else whichever of the two fits better */
    MC_FACING_SAME,     /* the photo's object faces as the template's view draws it */
    MC_FACING_MIRRORED  /* the other way */
} mc_facing;

/** Alignment options; zero fields take the defaults in brackets. */
typedef struct mc_align_params {
    mc_scale_mode scale_mode;
    mc_facing facing;
    double units_per_px;     /* MC_SCALE_CALIB: model units per image px at the object */
    int rotate;              /* [0] 1: estimate an in-plane rotation (a camera rolled off level) */
    double max_rotation_deg; /* [10]; 90 or more: any orientation (a leaf on the table), from the
                                principal axes' angle both ways round, +-30 deg around each */
    int anchor_bottom;       /* 1: the bottoms coincide (a car on the ground: side/front views); 0: the
                                translation that fits best */
    int iterations;          /* [20] ICP iterations */
} mc_align_params;

/** A similarity from image pixels (x right, y down) to the view plane (u, v):
 *  uv = A xy + t, A = scale R(rotation) diag(mirrored ? -1 : 1, -1). */
typedef struct mc_similarity {
    double a[4]; /* row-major 2 x 2 */
    double t[2];
    double scale; /* model units per px */
    double rotation_deg;
    int mirrored;
} mc_similarity;

void mc_similarity_apply(const mc_similarity *s, const double xy[2], double uv[2]);
void mc_similarity_invert(const mc_similarity *s, const double uv[2], double xy[2]);

/** Aligns a closed image contour (n points, px) to the template contour: facing, scale
 *  by mode, translation (and rotation if asked) by trimmed ICP. *rms gets the RMS
 *  distance of the aligned image points to the template contour, model units.
 *  MC_ERR_INVALID_ARG for fewer than 8 points or a bad mode; MC_ERR_NUMERIC for a
 *  degenerate contour or a calib mode without units_per_px. */
mc_status mc_align(const double *xy, size_t n, const mc_polygon *tmpl, const mc_align_params *params,
                   mc_similarity *out, double *rms);

/* ---- feature point assignment ---- */

/** Where a template feature lies on the image contour. */
typedef struct mc_feature_hit {
    size_t index;      /* image contour point */
    double xy[2];      /* its position, image px */
    double uv[2];      /* aligned, model units */
    double confidence; /* 0 .. 1: agreement of the turning-angle profiles with the template's there */
    int pinned;        /* 1: placed by the user */
    int inferred;      /* 1: the photo shows no corner for it (a hatchback's deck); placed by arc
                          length between its neighbours, and free to slide in the morph */
} mc_feature_hit;

/** A user's pin: feature `name` at pixel (x, y). */
typedef struct mc_feature_pin {
    char name[MC_NAME_MAX];
    double xy[2];
} mc_feature_pin;

/** Finds each of the template's features on the image contour, in contour order.
 *  Sharp features (a turn of 30 deg or more over +-1 % of the perimeter: bumper corners,
 *  arch ends, a leaf's tip) go to the photo's sharpest corner of the same sense near
 *  where the box-normalised template has them, and anchor the rest when the photo's
 *  corner is at least 0.7 as sharp. The features between two anchors come from the best
 *  polyline through that stretch (least squares, the template's proportions as a weak
 *  prior); one whose vertex turns the wrong way (a corner the photo lacks) is left out
 *  and placed by arc length. Rounded corners then move to their half-turn point between
 *  their legs. Pins (may be NULL) override by name; a pin naming no feature is
 *  MC_ERR_INVALID_ARG with its index in *bad_pin (may be NULL). out holds
 *  prof->feature_count hits. */
mc_status mc_features_assign(const mc_template_profile *prof, const double *xy, size_t n, const mc_similarity *sim,
                             const mc_feature_pin *pins, size_t pin_count, mc_feature_hit *out, size_t *bad_pin);

/* ---- CB1 ---- */

/** Periodic cubic spline through a closed polygon (n points, 2 doubles each) by chord
 *  length; evaluates it at count parameters s in [0, perimeter) into out. */
mc_status mc_spline_closed_eval(const double *pts, size_t n, const double *s, size_t count, double *out);

/** CB1: the aligned image contour between consecutive feature hits, interpolated by a
 *  periodic cubic spline and resampled evenly with CB0's count per segment. out gets
 *  prof->cb0.polygon.count points (u, v), the same topology as CB0's polygon. */
mc_status mc_cb1_build(const mc_template_profile *prof, const double *xy, size_t n, const mc_similarity *sim,
                       const mc_feature_hit *hits, double *out_uv);

/* ---- direct-manipulation FFD ---- */

/** A bound on the shape of the elements at a point p (3-D, world), J the map's in-plane
 *  Jacobian there, a and b unit directions along the lattice's first two axes (an
 *  element's two edge directions). An element with edges of lengths La along a and Lb
 *  along b gets k = Lb / (A La): a^T J a >= k (b^T J b + |c^T J b|), c = b turned a
 *  quarter, so its edge along a is not squeezed past 1 / A of its edge along b, turned
 *  or not (the aspect ratio stays within about A, both ways by two such bounds). With
 *  it, the stretch along both diagonals a +- b stays at least half the mean of the two
 *  edges' stretches, so the map does not shear the element's corners shut (a right
 *  corner closes to 45 degrees at most). Linear in the displacements: each is four
 *  bounds of the quadratic programme. */
typedef struct mc_dffd_shape {
    double p[3];
    double a[2], b[2];
    double k;
} mc_dffd_shape;

/** DFFD options; zero fields take the defaults. */
typedef struct mc_dffd_params {
    double smooth;       /* [1e-3; the fit's 2e-3] weight of the thin-plate regulariser on
                            the control displacements, relative to the constraints' */
    double ridge;        /* [1e-8] minimum-norm term */
    double fixed_weight; /* [100] weight of a fixed point's constraint relative to a target's */
    const double *tangent; /* NULL, or one (u, v) per point: a unit vector lets the point slide
                              along it (the target contour's direction there), its error along it
                              weighted by slide; a zero vector holds the point in both directions */
    double slide;          /* [0.01] with tangent: weight of the error along it, relative to across */
    double conformal;      /* [0; the fit's default 0.1, negative for none] with tangent: weight of a
                              term that keeps the map near conformal
                              (the Cauchy-Riemann residuals of the displacement, cell by cell), so an
                              element keeps its shape where the thin plate alone would let a squeeze
                              in one direction go unresisted */
    const double *weight;  /* NULL, or one weight per point (a fixed point's is then times
                              fixed_weight) */
    double min_stretch;    /* [0: none; the fit's default 0.15, negative for none] lower bound c on
                              the map's in-plane stretch: du'/du and dv'/dv at least c everywhere
                              in the box (bounded through the control points' differences), and
                              t^T J t >= c along twelve directions at three sample points per span
                              and axis (J the map's in-plane Jacobian), so no element is squeezed
                              past 1/c along any direction, sheared flat or folded. The solve is
                              then a quadratic programme (Goldfarb-Idnani dual active set on the
                              Cholesky factor); on CB0 (the identity) the zero displacement meets
                              every bound, so a solution always exists */
    const mc_dffd_shape *shapes; /* with min_stretch and tangent: bounds on the elements' shape,
                                    solved with the stretch bounds (k < 1 for each, so that the
                                    identity meets them) */
    size_t shape_count;
} mc_dffd_params;

/** Solves for in-plane control point displacements (the same for every layer along w,
 *  so the map does not depend on w: symmetric about the centre plane and flat across
 *  it) that move `count` points (3-D, world) to their targets (u, v offsets in the view
 *  plane, model units), in the least-squares, minimum-norm sense with a smoothness
 *  regulariser, by a Cholesky solve (LAPACKE_dposv). fixed (may be NULL) marks points
 *  whose target is to stay put, weighted by fixed_weight. With params->tangent, a point
 *  may slide along its target contour: the map then spreads a change of length along
 *  the contour as smoothly as it can, instead of following one parametrisation (u and v
 *  are then solved together). Adds the displacements to L->ctrl. *residual gets the
 *  largest remaining distance (across the contour, for a point that slides).
 *  MC_ERR_NUMERIC when the system is singular. */
mc_status mc_dffd_solve(mc_lattice *L, const double *pts, const double *target_duv, const unsigned char *fixed,
                        size_t count, const mc_dffd_params *params, double *residual);

/* ---- the whole fit: contour to morphed template ---- */

/** Fit options. */
typedef struct mc_fit_params {
    mc_align_params align;
    mc_dffd_params dffd;
    const mc_feature_pin *pins;
    size_t pin_count;
    const char *const *fixed_sets; /* node sets that must stay put */
    size_t fixed_set_count;
    const char *const *rigid_sets; /* node sets or parts that move as wholes (at most 16), by the map
                                      at their centroid, their shape kept */
    size_t rigid_set_count;
    mc_quality_limits limits;
    double shape_aspect;   /* [6] the DFFD bounds the squeeze of the side-facing elements so
                              that none's aspect ratio passes about this (mc_dffd_shape, one
                              bound per lattice half-span and edge direction, the most
                              demanding element's); negative: no such bound */
    double code_weight;    /* [2] weight of a held feature point in the DFFD, relative to the
                              contour points between the codes */
    int check_open_arches; /* nonzero: return MC_ADJUSTED before the DFFD when no wheel of the
                              template finds a tyre in the photo (the caller fits a template
                              without wheels instead) */
} mc_fit_params;

/** Per feature segment: deviation of the template contour from the aligned image contour
 *  before the morph, and after it (model units). */
typedef struct mc_segment_dev {
    double before_mean, before_max;
    double after_mean, after_max;
} mc_segment_dev;

/** The fit's state, kept from frame to frame (live capture). Build with mc_fit_init,
 *  free with mc_fit_free. */
typedef struct mc_fit {
    const mc_mesh *tmpl;             /* not owned */
    const mc_template_profile *prof; /* not owned */
    mc_mesh morphed;                 /* a copy of the template with morphed coordinates */
    mc_lattice lattice;              /* CB0 displaced to CB1 */
    double *cb1;                     /* 2 * polygon count */
    mc_feature_hit *hits;            /* feature_count */
    mc_segment_dev *dev;             /* segment_count */
    mc_similarity sim;
    double align_rms;
    double residual;            /* largest distance of the morphed CB0 polygon to CB1 */
    double smooth_used;         /* the DFFD smoothness of the result: raised tenfold (up to 1000x)
                                   while a morph folds elements */
    int codes_eased;            /* 0: the feature codes held where they were found; 1: they slid a
                                   little, 2: freely along the contour (a morph that held them
                                   folded or spoilt the mesh) */
    double length;              /* the template contour's extent along u */
    int wheel_parts;            /* count of wheel_* parts (at most 8), moved rigidly */
    signed char *wheel_of_node; /* wheel (index into wheel_part_id) of each node, -1 for the body */
    int64_t wheel_part_id[8];
    double wheel_centre[8][3], wheel_move[8][3];
    double wheel_scale[8];     /* in-plane scale of each wheel, fitted to the tyre's outline */
    double wheel_radius[8];    /* in the view plane, template */
    double wheel_rms[8];       /* what the wheel's fit leaves between its outline and CB1 */
    int wheel_points[8];       /* CB0 points on the wheel's lower outline */
    double wheel_rise[8];      /* the fit's shift of the wheel along v (up) */
    unsigned char *node_fixed; /* nodes of fixed sets */
    unsigned char *node_rigid; /* 1 + the rigid group of each node, 0 for none */
    int rigid_groups;
    double rigid_centre[16][3], rigid_move[16][3];
    mc_dffd_shape *shapes;                  /* the DFFD's element shape bounds */
    size_t shape_count;
    mc_quality_summary *q_before, *q_after; /* part_count + 1 each */
    int inverted;                           /* elements inverted or collapsed by the morph */
    int frames;                             /* frames fitted so far */
    double ms_align, ms_features, ms_cb1, ms_dffd, ms_apply, ms_quality;
} mc_fit;

/** The template analysis the fit wants, in o (zeroed first): view side (plan for a
 *  flat template), the mesh's up axis, CB0 a 20 x 8 x 2 cubic B-spline lattice with a
 *  480-point control polygon (finer and more local than the inspection default), the
 *  contour raster capped at 400 000 cells. */
void mc_fit_analyze_defaults(mc_analyze_options *o);

/** Prepares the fit of a template (mesh and its profile, which must outlive the fit):
 *  copies the mesh, finds wheel parts, fixed and rigid sets, computes the quality before.
 *  MC_ERR_INVALID_ARG for a profile without features or CB0, a fixed set that does not
 *  exist, a rigid name that is neither a node set nor a part, or more than 16 of them. */
mc_status mc_fit_init(mc_fit *fit, const mc_mesh *tmpl, const mc_template_profile *prof, const mc_fit_params *params);
void mc_fit_free(mc_fit *fit);

/** One frame: aligns the image contour, assigns the features, builds CB1, solves the
 *  DFFD, morphs every node (wheels rigidly) into fit->morphed and checks its quality; a
 *  morph that folds elements is solved again with ten times the smoothness, up to 1000x.
 *  Returns MC_OK, or MC_ERR_NUMERIC when the morph inverts or collapses an element (the
 *  result is kept for inspection, fit->inverted says how many), or MC_ADJUSTED when
 *  check_open_arches finds no tyres (nothing morphed); other errors as the steps give
 *  them. */
mc_status mc_fit_frame(mc_fit *fit, const double *xy, size_t n, const mc_fit_params *params);

/** Applies a lattice pair to any mesh in the same frame: every point p (3 doubles)
 *  moves to p + FFD1(p) - FFD0(p), the map the fit applied (FFD0 is the identity for
 *  an undisplaced CB0). Multi-threaded. MC_ERR_INVALID_ARG when the two lattices differ
 *  in counts, basis or box. */
mc_status mc_morph_apply(const mc_lattice *cb0, const mc_lattice *cb1, double *xyz, size_t count);

#ifdef __cplusplus
}
#endif
#endif
