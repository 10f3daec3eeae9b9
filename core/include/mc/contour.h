/* Image to contour (step 2 of the method): preprocessing, the edge map, gradient
 * vector flow (Xu & Prince 1998) by their published iteration and by a multigrid
 * solver of the same equations. Depends on mc/status.h. Images are float planes,
 * row-major, `stride` floats between rows, owned by the caller. */
#ifndef MC_CONTOUR_H
#define MC_CONTOUR_H

#include <stddef.h>

#include "mc/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/** A float image plane (caller memory). */
typedef struct mc_plane {
    int w, h;
    size_t stride; /* floats between rows, >= w */
    float *data;
} mc_plane;

/** Bilinear resize of src into dst (dst->w, dst->h set by the caller), pixel centres
 *  aligned (OpenCV's INTER_LINEAR convention). MC_ERR_INVALID_ARG for empty planes. */
mc_status mc_plane_resize(const mc_plane *src, mc_plane *dst);

/** In-place separable Gaussian blur, kernel radius ceil(3 sigma), mirrored borders.
 *  scratch holds at least w * h floats. sigma_px <= 0 leaves the plane unchanged. */
mc_status mc_plane_gaussian(mc_plane *p, double sigma_px, float *scratch);

/** Edge map f of one or more channels (already smoothed): the largest eigenvalue of the
 *  colour structure tensor (Di Zenzo 1986) from central differences, which is
 *  |grad I|^2 for one channel, normalised to [0, 1] as Xu and Prince do. All planes
 *  are w x h; out may not alias the channels. Returns MC_ADJUSTED when the image is
 *  flat (f is then all zero). */
mc_status mc_edge_map(const mc_plane *channels, int channel_count, mc_plane *out);

/** The colour structure tensor: out[0] = sum over the channels of I_x^2, out[1] of
 *  I_y^2, out[2] of I_x I_y (central differences, mirrored border, not normalised).
 *  n^T T n is the edge strength across a direction n. */
mc_status mc_edge_tensor(const mc_plane *channels, int channel_count, mc_plane out[3]);

/** Normalises f in place to [0, 1] ((f - min) / (max - min)); MC_ADJUSTED if flat. */
mc_status mc_plane_normalize(mc_plane *f);

/* ---- gradient vector flow ---- */

/** Xu and Prince's published iteration, exactly: f normalised to [0, 1]; the border
 *  mirrored (expanded by one pixel, re-mirrored before every sweep, shrunk at the end);
 *  grad f by central differences; u0 = f_x, v0 = f_y; each sweep
 *  u <- u + mu L(u) - |grad f|^2 (u - f_x), likewise v, with L the 5-point Laplacian
 *  (MATLAB's 4 del2). Runs `iterations` sweeps, or stops earlier when tol > 0 and the
 *  largest change of a sweep is below tol; *done_iterations (may be NULL) gets the
 *  count. f is normalised in place. u and v are w x h planes. Stable for mu <= 0.25. */
mc_status mc_gvf_reference(mc_plane *f, double mu, int iterations, double tol, mc_plane *u, mc_plane *v,
                           int *done_iterations);

/** Statistics of the fast solver. */
typedef struct mc_gvf_stats {
    int cycles;           /* V-cycles run */
    double residual;      /* final max |residual| / diagonal, the change one Jacobi sweep would make */
    int levels;
} mc_gvf_stats;

/** Scratch floats mc_gvf_fast needs for a w x h image. */
size_t mc_gvf_scratch_size(int w, int h);

/** The same field by multigrid: the fixed point of the reference iteration solves
 *  (b + 4 mu) u - mu (sum of the 4 mirrored neighbours) = b f_x, b = |grad f|^2, and so
 *  for v; V-cycles with weighted Jacobi smoothing on the large levels (vectorised) and
 *  red-black Gauss-Seidel on the small ones, cell-centred averaging
 *  restriction, bilinear prolongation and mu / 4 per coarser level, until the residual
 *  (as defined in mc_gvf_stats) is under tol [1e-6] or max_cycles [30]. f is
 *  normalised in place, as by the reference. scratch: mc_gvf_scratch_size floats.
 *  OpenMP-parallel over rows. */
mc_status mc_gvf_fast(mc_plane *f, double mu, double tol, int max_cycles, mc_plane *u, mc_plane *v, float *scratch,
                      mc_gvf_stats *stats);

/** The fast solver's smoother on its own: `sweeps` weighted-Jacobi sweeps (omega 0.8)
 *  of the same system, from (f_x, f_y), on the fine grid only. It converges slowly; it
 *  is there to measure what one sweep costs (bench/bench_contour). f is normalised in
 *  place. scratch: mc_gvf_scratch_size floats. */
mc_status mc_gvf_jacobi(mc_plane *f, double mu, int sweeps, mc_plane *u, mc_plane *v, float *scratch);

/* ---- object mask and initial contour ---- */

/** Otsu's threshold of values in [0, 1] (256 bins); NAN-free input. */
float mc_otsu_threshold(const mc_plane *p);

/** Keeps the largest 8-connected piece of a 0/1 mask and fills its holes, in place.
 *  Returns the piece's pixel count (0: empty mask) through out_area. scratch: 2 * w * h
 *  ints (the mask's runs; a speckled mask whose runs do not fit there takes memory of
 *  its own: MC_ERR_NOMEM if there is none, the mask unchanged). Reports whether the
 *  piece touches the image border through out_touches, and the size of the second
 *  largest piece (before any filling) through out_second. Each out pointer may be
 *  NULL. */
mc_status mc_mask_largest(unsigned char *mask, int w, int h, int *scratch, size_t *out_area, int *out_touches,
                          size_t *out_second);

/** Outer boundary of a 0/1 mask (one piece, holes filled) as a closed polygon through
 *  pixel-edge midpoints... in pixel-centre coordinates (x right, y down), traced with
 *  the object on the right in image coordinates (clockwise on screen, counter-
 *  clockwise with y up). Writes at most cap points (2 doubles each); *count gets the
 *  number needed. */
mc_status mc_mask_trace(const unsigned char *mask, int w, int h, double *xy, size_t cap, size_t *count);

/* ---- the GVF snake ---- */

/** Snake parameters; zero fields take the defaults in brackets. */
typedef struct mc_snake_params {
    double alpha;        /* [0.03] elasticity */
    double beta;         /* [0.01] rigidity; negative for none */
    double step;         /* [1.0] time step tau of the semi-implicit update */
    double force;        /* [0.8] weight of the (unit) GVF force, px per step */
    double balloon;      /* [0] outward pressure, px per step (negative shrinks) */
    double spacing_px;   /* [2.0] arc-length spacing kept by resampling */
    int max_iterations;  /* [300] */
    double tol_px;       /* [0.02] converged when the mean move per step stays below this */
    const mc_plane *confine; /* optional: signed distance to a trusted outline (positive inside,
                                field pixels); farther than confine_px from it, the snake is
                                pushed back to it instead of following the GVF */
    double confine_px;   /* [2] */
} mc_snake_params;

typedef struct mc_snake_result {
    int iterations;
    int converged;     /* 0: stopped at max_iterations (a result, not an error) */
    double mean_move;  /* of the last step, px */
} mc_snake_result;

/** Runs the snake (Kass, Witkin & Terzopoulos 1988) with the GVF external force (Xu &
 *  Prince 1998) on the field (u, v): (I + tau A) x' = x + tau F(x), A the cyclic
 *  pentadiagonal elasticity/rigidity matrix, solved in O(N) (banded LU plus a rank-4
 *  correction for the wrap-around). The force is the field over the 99th percentile of
 *  its magnitude, clipped to unit length, times `force`, tapered over the iterations
 *  so the snake settles. The contour is
 *  resampled to `spacing_px` every few steps. xy holds *count points (closed, x y in
 *  pixel-centre coordinates of the field) and room for cap; the result replaces it. */
mc_status mc_snake_run(const mc_plane *u, const mc_plane *v, const mc_snake_params *params, double *xy, size_t cap,
                       size_t *count, mc_snake_result *result);

/** Resamples a closed polygon to points `spacing` apart along its arc length (the
 *  first point kept). Writes at most cap points to out; *count gets the number. */
mc_status mc_polygon_resample(const double *xy, size_t n, double spacing, double *out, size_t cap, size_t *count);

/** Subpixel polish: moves each point along its normal, within +-reach_px, to the
 *  parabola-fitted maximum of the edge strength e (e.g. |grad I|^2 of the full-
 *  resolution image), then smooths the offsets with a 7-point median so one noisy
 *  pixel cannot pull a point away. Points with no clear maximum stay. */
mc_status mc_contour_polish(const mc_plane *e, double *xy, size_t n, double reach_px);

/** The same polish on the edge strength across each point's normal n, n^T T n of the
 *  structure tensor t (mc_edge_tensor): an edge that runs across the outline (a
 *  highlight band's, where the band meets it) does not pull a point along itself. The
 *  three planes share their size and stride. */
mc_status mc_contour_polish_tensor(const mc_plane t[3], double *xy, size_t n, double reach_px);

/** mc_contour_polish_tensor, but where a point's outward normal faces up (within 60
 *  degrees; y down, the polygon either way round) the outermost ridge of at least 0.3 of
 *  the profile's strongest wins over the nearest, taken at the top of its hill (inwards
 *  while the profile stays above half of its highest so far): on a studio frame the
 *  outline above a highlight band is the outermost edge there, even where the band's
 *  edge a few pixels in is stronger and nearer. */
mc_status mc_contour_polish_outer(const mc_plane t[3], double *xy, size_t n, double reach_px);

/** One pass of both from the same points, each point's profile sampled once: xy gets
 *  mc_contour_polish_tensor's result, outer (n points of its own, not xy)
 *  mc_contour_polish_outer's, the same values as the two calls give. */
mc_status mc_contour_polish_pair(const mc_plane t[3], double *xy, size_t n, double reach_px, double *outer);

/* ---- the whole step: frame to contour ---- */

/** Options of mc_contour_find; zero fields take the defaults in brackets. */
typedef struct mc_contour_params {
    int work_px;           /* [640] longest side of the working image for the mask, GVF, snake */
    double sigma_px;       /* [1.0] Gaussian at working resolution */
    double polish_sigma_px; /* [1.0] Gaussian of the full-resolution edge map for the polish */
    double mu;             /* [0.2] GVF regularisation (noisier images: larger) */
    double gvf_tol;        /* [5e-5] */
    mc_snake_params snake;
    double min_area_frac;  /* [0.005] smaller objects count as "no object" */
    double spacing_px;     /* [1.0] output spacing, input pixels */
    double min_width_px;   /* [0] protrusions of the object narrower than this (input pixels),
                              such as an antenna or a mirror stalk, are opened off the mask and
                              so off the contour; 0 keeps what the working resolution resolves */
    int keep_shadow;       /* nonzero: a soft shadow cast on the backdrop stays in the object
                              mask (by default it is found and left out) */
    int keep_debug;        /* nonzero: the result keeps the working-resolution edge map, GVF
                              field and object mask (for --debug pictures) */
    int alpha_is_mask;     /* nonzero: the alpha is a rough object mask (a segmentation's), its
                              edge refined on the colours' edges; by default it is a cut-out's
                              alpha, whose own edge is the outline (the edge map and the polish
                              are taken on it) */
} mc_contour_params;

/** What mc_contour_find found. The contour is in input-image pixel coordinates (pixel
 *  centres at integers, x right, y down), closed, first point not repeated. */
typedef struct mc_contour_result {
    double *xy;
    size_t count;
    int touches_border; /* the object reaches the frame's edge: the contour follows it */
    int from_alpha;     /* the image's alpha channel gave the object */
    mc_snake_result snake;
    mc_gvf_stats gvf;
    double area_frac;   /* object area / frame area */
    double shadow_frac; /* soft shadow left out of the mask / working frame area */
    double backdrop_residual; /* the frame's border against the backdrop model (about its 90th
                                 percentile, colour distance in [0, 1]; no alpha, no plate):
                                 under 0.03 a plain studio backdrop, above it a scene (a wall,
                                 a street) that a segmentation should find the object in */
    size_t departed; /* points moved out to where the frame departs from the backdrop (a thin
                        sliver on a top that the edge map shows no ridge for) */
    size_t chroma_moved; /* points moved out onto a band's chroma edge (a grey top where a
                            highlight band meets the outline at the backdrop's brightness) */
    size_t chroma_retreated; /* points moved in from over the backdrop onto the object's chroma
                                edge (a bridge's curve bowed out past such a band) */
    size_t slit_px;  /* working pixels of thin slits along a band filled into the mask */
    int outer_reading; /* the contour of the outermost ridges on the top won (mc_contour_find: a
                          highlight band's edge lay inside the outline there) */
    double ms_prepare, ms_gvf, ms_snake, ms_polish; /* wall-clock per stage */
    int debug_w, debug_h;  /* with keep_debug: working-resolution planes, owned */
    float *debug_edge, *debug_u, *debug_v, *debug_mask;
} mc_contour_result;
void mc_contour_result_free(mc_contour_result *r);

/** From a frame (channel_count colour planes in [0, 1], w x h) to the object's closed
 *  subpixel contour. The object is where alpha (may be NULL) exceeds 0.5; else where
 *  the colour differs from the background plate (may be NULL: same channels, same
 *  size) or, without one, from the median colour of the frame's border, by more than
 *  Otsu's threshold; its largest piece with holes filled gives the snake's start.
 *  Errors: MC_ERR_INVALID_ARG; MC_ERR_NUMERIC with no object (a blank frame, or no
 *  piece larger than min_area_frac); MC_ERR_NOMEM. */
mc_status mc_contour_find(const mc_plane *channels, int channel_count, const mc_plane *alpha,
                          const mc_plane *background, const mc_contour_params *params, mc_contour_result *out);

/** Scratch memory kept from frame to frame (live capture: no large allocation per
 *  frame, and no fresh pages to fault in). Zero-initialise; it grows as needed; free
 *  with mc_contour_workspace_free. Not shared between threads. */
typedef struct mc_contour_workspace {
    void *mem;
    size_t cap;
} mc_contour_workspace;
void mc_contour_workspace_free(mc_contour_workspace *ws);

/** mc_contour_find with a workspace (NULL: allocated for this call only). */
mc_status mc_contour_find_ws(const mc_plane *channels, int channel_count, const mc_plane *alpha,
                             const mc_plane *background, const mc_contour_params *params, mc_contour_workspace *ws,
                             mc_contour_result *out);

#ifdef __cplusplus
}
#endif
#endif
