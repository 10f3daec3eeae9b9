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
 *  for v; V(2,2) cycles with red-black Gauss-Seidel smoothing, cell-centred averaging
 *  restriction, bilinear prolongation and mu / 4 per coarser level, until the residual
 *  (as defined in mc_gvf_stats) is under tol [1e-6] or max_cycles [30]. f is
 *  normalised in place, as by the reference. scratch: mc_gvf_scratch_size floats.
 *  OpenMP-parallel over rows. */
mc_status mc_gvf_fast(mc_plane *f, double mu, double tol, int max_cycles, mc_plane *u, mc_plane *v, float *scratch,
                      mc_gvf_stats *stats);

#ifdef __cplusplus
}
#endif
#endif
