/* Internal polygon helpers shared by the steps of core (image to contour, and the fit).
 * Depends on nothing. */
#ifndef MC_POLYGON_INTERNAL_H
#define MC_POLYGON_INTERNAL_H
#include <stddef.h>

/* The signed area of the closed polygon xy (n points, x y interleaved): positive
 * counter-clockwise in (x right, y up), so clockwise on the screen (y down). */
double mc__polygon_area(const double *xy, size_t n);
#endif
