/* Helpers shared by the files of core/morph. Depends on mc/morph.h. */
#ifndef MC_MORPH_INTERNAL_H
#define MC_MORPH_INTERNAL_H

#include "mc/morph.h"

/* Resamples a closed polygon (n points) to K points evenly spaced by arc length, the
 * first point kept. Returns the perimeter. */
double mc__resample_closed(const double *xy, size_t n, size_t K, double *out);

/* The image contour aligned by sim into uv (n points), counter-clockwise: order[i] is
 * the image index of aligned point i. Returns 0, or -1 when out of memory (uv and order
 * are then NULL). The caller frees both. */
int mc__aligned_ccw(const double *xy, size_t n, const mc_similarity *sim, double **uv, size_t **order);

/* Distance from p to the closed polyline poly (n points); the nearest point's segment
 * index and parameter go to *seg and *t when not NULL. */
double mc__polyline_distance(const double *poly, size_t n, const double p[2], size_t *seg, double *t);

double mc__now_ms(void);

/* The segment of a closed polygon's cumulative arc lengths cum (n + 1 values, cum[0] =
 * 0, cum[n] = P) that holds arc position s, wrapped into [0, P): lo with cum[lo] <= s
 * < cum[lo + 1]; the wrapped s goes to *sw. */
size_t mc__arc_segment(const double *cum, size_t n, double s, double *sw);

#endif
