/* Drawing for the pictures morphcam writes (profile.png, overlays): an opaque canvas
 * over OpenCV, behind a C header. Depends on mc/status.h. Not thread safe per canvas. */
#ifndef MC_APP_DRAW_H
#define MC_APP_DRAW_H

#include <stddef.h>

#include "mc/status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct mc_canvas mc_canvas;

typedef struct mc_rgb {
    unsigned char r, g, b;
} mc_rgb;

/** A w x h canvas filled with bg; NULL when out of memory or for a bad size. */
mc_canvas *mc_canvas_create(int w, int h, mc_rgb bg);
/** A canvas holding an image's colour (planes R, G, B in [0, 1], or one gray plane). */
mc_canvas *mc_canvas_from_planes(const float *const *planes, int count, int w, int h, size_t stride);
/** Destroying NULL is a no-op. */
void mc_canvas_destroy(mc_canvas *c);
void mc_canvas_line(mc_canvas *c, double x0, double y0, double x1, double y1, mc_rgb col, int thickness);
/** xy holds n points (2 doubles each). */
void mc_canvas_polyline(mc_canvas *c, const double *xy, size_t n, int closed, mc_rgb col, int thickness);
void mc_canvas_triangle(mc_canvas *c, const double *a, const double *b, const double *d, mc_rgb col);
void mc_canvas_circle(mc_canvas *c, double x, double y, double radius, mc_rgb col, int filled);
void mc_canvas_text(mc_canvas *c, double x, double y, const char *text, double scale, mc_rgb col);
/** Encodes the canvas as PNG and writes it atomically. */
mc_status mc_canvas_save_png(const mc_canvas *c, const char *path, char *msg, size_t cap);

#ifdef __cplusplus
}
#endif
#endif
