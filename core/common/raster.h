/* Internal raster helpers shared by the steps of core (template analysis and image to
 * contour): the outer boundary of a binary grid traced along cell edges.
 * Depends on nothing. */
#ifndef MC_RASTER_INTERNAL_H
#define MC_RASTER_INTERNAL_H
#include <stddef.h>

/* Traces the outer boundary of the piece containing the first set cell in row-major
 * order, along cell edges, with the piece on the left in (i right, j up) index space
 * (on the right when j runs down the screen); diagonal neighbours are connected.
 * Corner (i, j) is cell (i, j)'s corner nearest the origin. Writes at most cap corners
 * (2 ints each) and returns how many the boundary has; 0 for an empty grid. */
size_t mc_raster_trace(const unsigned char *cells, int w, int h, int *corners, size_t cap);
#endif
