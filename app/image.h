/* Images for the application: loading through OpenCV (any format it reads, 8 or 16
 * bit, with or without alpha) into float planes, and Portable Float Maps.
 * Depends on mc/contour.h. */
#ifndef MC_APP_IMAGE_H
#define MC_APP_IMAGE_H

#include <stddef.h>

#include "mc/contour.h"

#ifdef __cplusplus
extern "C" {
#endif

/** A loaded image: `channels` planes of w x h floats in [0, 1], planar, in the order
 *  R, G, B (A) (or gray (A)); has_alpha when the last plane is alpha. Free with
 *  mc_image_free. */
typedef struct mc_image {
    int w, h, channels, has_alpha;
    float *data; /* channels * w * h */
} mc_image;

mc_status mc_image_load(const char *path, mc_image *out, char *msg, size_t cap);
void mc_image_free(mc_image *im);
/** Plane c of the image as an mc_plane view. */
mc_plane mc_image_plane(const mc_image *im, int c);

/** JPEG-encodes three planes (R, G, B in [0, 1]) at quality 1..100 and decodes them
 *  back in place: a frame as a camera or a photo file would deliver it. */
mc_status mc_planes_jpeg_roundtrip(mc_plane *rgb, int quality);

/** Writes three planes (R, G, B in [0, 1]) as an 8-bit PNG, atomically. */
mc_status mc_planes_write_png(const char *path, const mc_plane *rgb, char *msg, size_t cap);

/** Writes planes (1 or 3) as a Portable Float Map: "Pf" (gray) or "PF" (colour, the
 *  planes as R, G, B), little-endian, rows bottom to top as the format says. */
mc_status mc_pfm_write(const char *path, const mc_plane *planes, int count, char *msg, size_t cap);
/** Reads the first channel of a PFM (either kind, either endianness) into a new plane
 *  (free plane->data). */
mc_status mc_pfm_read(const char *path, mc_plane *out, char *msg, size_t cap);

#ifdef __cplusplus
}
#endif
#endif
