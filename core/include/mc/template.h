/* Template analysis (step 1 of the method): the PCA frame of a mesh, the chosen view,
 * the outer contour of the projected mesh, its feature points and the control box
 * CB0. Depends on mc/mesh.h. Pure computation on caller memory; no I/O. */
#ifndef MC_TEMPLATE_H
#define MC_TEMPLATE_H

#include <stddef.h>
#include <stdint.h>

#include "mc/mesh.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- PCA frame ---- */

/** Principal frame: centre, axes as rows (axis[0] largest variance), variances, and the
 *  oriented bounding box of the nodes in that frame. Signs are stable: each axis points
 *  along the world axis it is closest to (its largest component positive). */
typedef struct mc_pca_frame {
    double centre[3];    /* area-weighted centroid */
    double axis[3][3];   /* unit rows, right-handed, by decreasing variance */
    double variance[3];  /* area-weighted variance along each axis, model units^2 */
    double obb_min[3];   /* node extents along each axis, relative to centre */
    double obb_max[3];
    double total_area;   /* shell area used for the weights; 0 when nodes were used */
    double cov[3][3];    /* the weighted covariance, world axes */
} mc_pca_frame;

/** Computes the frame from the shell elements (each triangle weighted by its area with
 *  its exact second moment, so a dense region does not tilt it); a mesh without shells
 *  uses its nodes with equal weights. Errors: MC_ERR_INVALID_ARG (no nodes),
 *  MC_ERR_NUMERIC (non-finite coordinates, or all nodes on one line or point). */
mc_status mc_pca_frame_compute(const mc_mesh *m, mc_pca_frame *out);

/* ---- views ---- */

typedef enum mc_view_kind {
    MC_VIEW_SIDE = 0, /* along the width axis: neither the longest nor the up axis (cars) */
    MC_VIEW_TOP,      /* along up */
    MC_VIEW_FRONT,    /* along the length axis */
    MC_VIEW_PLAN,     /* along the smallest axis (a leaf) */
    MC_VIEW_AUTO      /* mc_template_analyze only: plan for a flat template (smallest
                         variance under 1 % of the largest), else side */
} mc_view_kind;

/** A view: the plane axes u (right) and v (up in the picture), the viewing axis w
 *  (u x v = w, pointing from the object to the viewer), and the origin (frame centre). */
typedef struct mc_view {
    mc_view_kind kind;
    double origin[3];
    double u[3], v[3], w[3];
} mc_view;

/** Chooses the view's axes from the frame. For side, top and front views up is the
 *  world axis up_axis (0 x, 1 y, 2 z: the file convention or --up), exactly: a car
 *  stands on the ground. Length is the principal axis of the covariance within the
 *  plane across up (largest component positive), width = up x length. Side: u length,
 *  v up; top: u length, v width; front: u width, v up. Plan: u and v the two largest
 *  principal axes, w towards +up. MC_ERR_INVALID_ARG for a bad kind or up axis. */
mc_status mc_view_choose(const mc_pca_frame *f, mc_view_kind kind, int up_axis, mc_view *out);

/** Projects a point into the view plane: (u, v) coordinates relative to the origin. */
void mc_view_project(const mc_view *v, const double p[3], double out_uv[2]);

/* ---- outer contour ---- */

/** Contour options; zero fields take the defaults in brackets. */
typedef struct mc_contour_options {
    double resolution;  /* [extent / 2000] raster cell and output spacing, model units */
    size_t max_cells;   /* [16 000 000] cap on the raster size; the cell grows to fit */
    double close_radius; /* [0] morphological closing of the projection with a disc of
                            this radius, model units: bridges the slot between a tyre
                            and its arch as a photograph's silhouette does */
} mc_contour_options;

/** A closed counter-clockwise polygon in (u, v); the first point is not repeated.
 *  node[i] is the index of the mesh node point i lies on, or -1 (a point between nodes).
 *  Free with mc_polygon_free. */
typedef struct mc_polygon {
    size_t count;
    double *uv;   /* 2 * count */
    int64_t *node;
} mc_polygon;
void mc_polygon_free(mc_polygon *p);

/** Outer contour of the union of all projected elements (triangles, quads, solid faces
 *  and every edge, so panels seen edge-on still count): rasterised at `resolution`,
 *  holes filled, the largest piece traced, its points moved onto the projected mesh
 *  nodes they lie on. out_pieces (may be NULL) receives the number of separate pieces.
 *  Errors: MC_ERR_INVALID_ARG (no nodes), MC_ERR_NUMERIC (the projection has no area
 *  or coordinates are not finite), MC_ERR_NOMEM. */
mc_status mc_contour_outer(const mc_mesh *m, const mc_view *view, const mc_contour_options *opt, mc_polygon *out,
                           size_t *out_pieces);

/* ---- feature points ---- */

typedef struct mc_feature {
    char name[MC_NAME_MAX];
    size_t index;   /* contour point */
    double uv[2];   /* its position */
    int64_t node;   /* mesh node, or -1 */
    int from_set;   /* 1: from a named node set; 0: detected */
    double strength; /* detected: turning angle in degrees over the window; sets: 0 */
} mc_feature;

/** Feature points of a contour. Node sets named as a known code (the car codes, the
 *  leaf's base and tip) or prefixed "code_" give named features, placed at the contour
 *  point nearest the set's projected centroid; a set farther than 3 % of the contour's
 *  extent from it lies inside the silhouette (an arch top behind its wheel) and is
 *  left out. When there are none, corners and
 *  curvature extrema are detected: the turning angle over a window of window_frac of
 *  the perimeter [0.02], local maxima above min_turn_deg [25], at least one window
 *  apart, named f1, f2, ... counter-clockwise from the leftmost point. Writes at most
 *  cap features, in contour order; *count gets how many there are. */
mc_status mc_features_find(const mc_mesh *m, const mc_view *view, const mc_polygon *contour, double window_frac,
                           double min_turn_deg, mc_feature *out, size_t cap, size_t *count);

/** Nonzero if name is one of the known feature codes. */
int mc_feature_is_code(const char *name);

/* ---- control box CB0 ---- */

typedef enum mc_basis { MC_BASIS_BERNSTEIN = 0, MC_BASIS_BSPLINE = 1 } mc_basis;

/** A tensor-product FFD lattice: l x m x n control points over the box origin +
 *  s*size[0]*axis[0] + t*size[1]*axis[1] + r*size[2]*axis[2], s, t, r in [0, 1].
 *  ctrl[((k * m) + j) * l + i] is control point (i, j, k), 3 doubles. Bernstein
 *  (Sederberg & Parry 1986) of degree l-1 etc., or a clamped uniform cubic B-spline
 *  (needs at least 4 points along an axis; fewer points fall back to Bernstein on that
 *  axis). Free with mc_lattice_free. */
typedef struct mc_lattice {
    int l, m, n;
    mc_basis basis;
    double origin[3];
    double axis[3][3];
    double size[3];
    double *ctrl;
} mc_lattice;
void mc_lattice_free(mc_lattice *L);

/** Allocates the lattice and sets its control points to the identity (the evaluated
 *  map is then x -> x). MC_ERR_INVALID_ARG for counts under 2 or a zero size. */
mc_status mc_lattice_init(mc_lattice *L, int l, int m, int n, mc_basis basis, const double origin[3],
                          const double axis[3][3], const double size[3]);

/** Lattice coordinates (s, t, r) of a point. */
void mc_lattice_local(const mc_lattice *L, const double p[3], double out_str[3]);

/** Basis weights of one axis at parameter x in [0, 1]: count values into w. */
void mc_lattice_basis(mc_basis basis, int count, double x, double *w);

/** Deformed position of p: the FFD map. Thread safe. */
void mc_lattice_eval(const mc_lattice *L, const double p[3], double out[3]);

/** Applies the FFD to count points (3 doubles each, stride in doubles), in place. */
void mc_lattice_apply(const mc_lattice *L, double *xyz, size_t count, size_t stride);

/** CB0 options; zero fields take the defaults. */
typedef struct mc_cb0_options {
    int l, m, n;        /* [12, 6, 2] control points along u (length), v (up), w (view) */
    mc_basis basis;     /* [Bernstein] */
    double pad_frac;    /* [0.05] padding of the box on each side, fraction of its size */
    size_t polygon_points; /* [240] points of the control polygon along the contour */
} mc_cb0_options;

/** CB0: the lattice aligned to the view (u, v, w axes), its in-plane extent the
 *  contour's bounding box and its depth the nodes' extent along w, padded so no node
 *  lies on its boundary; and the control polygon: the contour resampled by arc length
 *  with a point count per feature segment proportional to its length (at least 2),
 *  feature points included. poly_per_segment[k] is the count from feature k to k+1
 *  (cyclic), feature_count entries. */
typedef struct mc_cb0 {
    mc_lattice lattice;
    mc_polygon polygon; /* control polygon, (u, v) */
    size_t *poly_per_segment;
    size_t segment_count;
} mc_cb0;
void mc_cb0_free(mc_cb0 *c);

mc_status mc_cb0_build(const mc_mesh *m, const mc_view *view, const mc_polygon *contour,
                       const mc_feature *features, size_t feature_count, const mc_cb0_options *opt, mc_cb0 *out);

/* ---- the whole analysis ---- */

/** Everything step 1 makes of a template. Free with mc_template_profile_free. */
typedef struct mc_template_profile {
    mc_pca_frame frame;
    mc_view view;
    double resolution; /* of the contour */
    size_t pieces;     /* separate pieces in the projection (1 for one body) */
    mc_polygon contour;
    mc_feature *features;
    size_t feature_count;
    mc_cb0 cb0;
} mc_template_profile;
void mc_template_profile_free(mc_template_profile *p);

/** Options of mc_template_analyze; zero fields take the defaults of each step. */
typedef struct mc_analyze_options {
    mc_view_kind view;      /* MC_VIEW_SIDE (0) unless set; MC_VIEW_AUTO decides */
    int up_axis;            /* -1: the mesh's frame.up_axis, else z */
    mc_contour_options contour;
    double window_frac, min_turn_deg; /* feature detection */
    mc_cb0_options cb0;
} mc_analyze_options;

/** Frame, view, contour, features and CB0 of a mesh, in that order. A mesh with parts
 *  named wheel_* is closed with a disc of 0.6 % of its extent unless close_radius is
 *  set (the slot between a tyre and its arch is not in a photograph's silhouette).
 *  Errors of the steps are passed on; out is freed on error. */
mc_status mc_template_analyze(const mc_mesh *m, const mc_analyze_options *opt, mc_template_profile *out);

#ifdef __cplusplus
}
#endif
#endif
