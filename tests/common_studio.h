/* A studio-photograph generator with exact ground truth, for the contour tests and
 * bench: a car body profile (sedan, hatchback, SUV, coupe) with its wheels, on a
 * backdrop with a vertical gradient and vignette, a soft shadow under the body, the
 * body shaded with a specular band, then blur, noise and JPEG. The truth is the
 * boundary of the union of the body polygon and the tyre discs, sampled every 0.1 px.
 * Header-only; depends on mc/contour.h and the app's image.h (JPEG). */
#ifndef MC_TEST_STUDIO_H
#define MC_TEST_STUDIO_H

#include <math.h>
#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#include <stdlib.h>
#include <string.h>

#include "image.h"
#include "mc/contour.h"

typedef struct studio {
    int w, h;
    int style;  /* 0 sedan, 1 hatchback, 2 SUV, 3 coupe, 4 leaf (plan view, no wheels) */
    int colour; /* 0 clay, 1 grey (differs from the backdrop in luminance only), 2 dark */
    unsigned seed;
    int shadow, specular, jpeg_quality; /* jpeg_quality 0: no JPEG */
    double noise, blur_px;
    int open_arches; /* cars: no wheels, the arches cut out of the body (a clay buck) */
    int scene;       /* not a studio: a wall of coloured panels behind, asphalt with a kerb below */
    int contact;     /* cars: a dark, sharp contact shadow on the floor from tyre to tyre */
} studio;

typedef struct studio_frame {
    double arch_r;       /* wheel-well radius, image px */
    float *rgb;      /* 3 planes of w x h */
    double *truth;   /* boundary samples, x y, image pixel coordinates */
    size_t truth_n;
    double *body;    /* the body polygon in image coordinates */
    size_t body_n;
    double wheel[2][3]; /* centre x, y, tyre radius, image px */
    double corner[12][2]; /* the profile's jittered corners before smoothing (cars), image px */
    int corner_n;
    double sill_y;       /* the sill line, image px (cars) */
    double arch[2][3];   /* open arches: centre x, y and radius of each cut-out, image px */
    double scale;        /* image px per mm (cars) */
} studio_frame;

static inline double studio_rand(unsigned *s)
{
    *s = *s * 1664525u + 1013904223u;
    return (*s >> 8) / 16777216.0;
}

static inline size_t studio_body(const studio *p, unsigned *seed, double *out, double wheel[2][3], double *ground,
                                 double *scale, double *x0, double (*corner)[2], int *corner_n, double *sill_y)
{
    *corner_n = 0;
    static const double top[4][10][2] = {
        {{60, 250}, {0, 480}, {80, 760}, {1550, 950}, {2250, 1420}, {3150, 1410}, {3950, 1060}, {4680, 1020}, {4640, 320}, {-1, -1}},
        {{50, 260}, {0, 500}, {90, 780}, {1350, 960}, {2000, 1480}, {3500, 1450}, {4150, 1050}, {4180, 350}, {-1, -1}},
        {{40, 350}, {0, 600}, {100, 950}, {1500, 1120}, {2100, 1780}, {4300, 1760}, {4780, 1300}, {4760, 400}, {-1, -1}},
        {{60, 230}, {0, 420}, {100, 680}, {1700, 860}, {2400, 1300}, {3100, 1280}, {4300, 900}, {4480, 880}, {4450, 300}, {-1, -1}}};
    static const double Ls[4] = {4700, 4200, 4800, 4500}, wx[4][2] = {{950, 3750}, {850, 3400}, {1000, 3900}, {980, 3600}};
    static const double rt[4] = {330, 320, 380, 320}, sill[4] = {240, 250, 380, 220};
    static const double well[4] = {560, 550, 610, 545}; /* sill overhang past the wheel's centre */
    if (p->style == 4) {
        /* a leaf blade: ovate with an acuminate tip, slightly asymmetric, tilted */
        double Lp = 0.62 * p->w, cx = 0.2 * p->w + 0.04 * p->w * studio_rand(seed), cy = 0.5 * p->h;
        double tilt = 0.15 * (studio_rand(seed) - 0.5), wmax = 0.22 * Lp * (0.9 + 0.2 * studio_rand(seed));
        size_t k = 0;
        for (int side = 0; side < 2; side++)
            for (int i = 0; i <= 200; i++) {
                double u = side ? 1 - i / 200.0 : i / 200.0;
                double hw = u <= 0 || u >= 1 ? 0 : wmax * pow(sin(M_PI * pow(u, 0.75)), 0.85) * (1 - 0.25 * u);
                double x = u * Lp, y = (side ? -1 : 1) * hw * (side ? 0.95 : 1.0);
                out[2 * k] = cx + x * cos(tilt) - y * sin(tilt);
                out[2 * k + 1] = cy + x * sin(tilt) + y * cos(tilt);
                k++;
            }
        for (int wi = 0; wi < 2; wi++)
            wheel[wi][0] = wheel[wi][1] = wheel[wi][2] = 0;
        *scale = 1;
        *x0 = cx;
        *ground = cy;
        return k;
    }
    int st = p->style & 3;
    double L = Ls[st];
    *scale = 0.78 * p->w / L;
    *x0 = 0.11 * p->w + 0.02 * p->w * studio_rand(seed);
    *ground = 0.80 * p->h;
    /* jittered top line, smoothed by Chaikin corner cutting (ends kept) */
    double a[160][2], b[160][2];
    int n = 0;
    for (int i = 0; top[st][i][0] >= 0; i++, n++) {
        a[n][0] = top[st][i][0] + (i > 0 && top[st][i + 1][0] >= 0 ? 60 * (studio_rand(seed) - 0.5) : 0);
        a[n][1] = top[st][i][1] * (1 + 0.04 * (studio_rand(seed) - 0.5));
        corner[n][0] = *x0 + *scale * a[n][0];
        corner[n][1] = *ground - *scale * a[n][1];
    }
    *corner_n = n;
    *sill_y = *ground - *scale * sill[st];
    for (int it = 0; it < 3; it++) {
        int m = 0;
        b[m][0] = a[0][0];
        b[m][1] = a[0][1];
        m++;
        for (int i = 0; i + 1 < n; i++) {
            b[m][0] = 0.75 * a[i][0] + 0.25 * a[i + 1][0];
            b[m][1] = 0.75 * a[i][1] + 0.25 * a[i + 1][1];
            m++;
            b[m][0] = 0.25 * a[i][0] + 0.75 * a[i + 1][0];
            b[m][1] = 0.25 * a[i][1] + 0.75 * a[i + 1][1];
            m++;
        }
        b[m][0] = a[n - 1][0];
        b[m][1] = a[n - 1][1];
        m++;
        if (m > 160)
            m = 160; /* never: 10 points give 74 after three rounds */
        memcpy(a, b, sizeof(double) * 2 * (size_t)m);
        n = m;
    }
    size_t k = 0;
    for (int i = 0; i < n; i++, k++) {
        out[2 * k] = *x0 + *scale * a[i][0];
        out[2 * k + 1] = *ground - *scale * a[i][1];
    }
    /* bottom, rear to front: a straight sill; the arches are dark wheel wells drawn over
     * it (inside the silhouette, as the wheel well of a real car is) */
    for (int wi = 1; wi >= 0; wi--) {
        double xc = wx[st][wi], zc = rt[st];
        wheel[wi][0] = *x0 + *scale * xc;
        wheel[wi][1] = *ground - *scale * zc;
        wheel[wi][2] = *scale * rt[st];
    }
    out[2 * k] = *x0 + *scale * (wx[st][1] + well[st]);
    out[2 * k + 1] = *ground - *scale * sill[st];
    k++;
    if (p->open_arches) {
        /* the arches cut out of the sill, rear then front: arcs over the wheel centres,
         * radius 1.09 tyre radii, from where each meets the sill */
        double ar = 1.09 * rt[st], dz = rt[st] - sill[st], dx = sqrt(ar * ar - dz * dz);
        double a0 = atan2(-dz, dx); /* the rear end, below the centre */
        for (int wi = 1; wi >= 0; wi--) {
            double xc = wx[st][wi], zc = rt[st];
            for (int q = 0; q <= 60; q++) {
                double a = a0 + (M_PI - 2 * a0) * q / 60; /* over the top, rear end to front end */
                out[2 * k] = *x0 + *scale * (xc + ar * cos(a));
                out[2 * k + 1] = *ground - *scale * (zc + ar * sin(a));
                k++;
            }
        }
        for (int wi = 0; wi < 2; wi++)
            wheel[wi][2] = 0; /* no tyres */
    }
    out[2 * k] = *x0 + *scale * (wx[st][0] - well[st] + 50);
    out[2 * k + 1] = *ground - *scale * sill[st];
    k++;
    return k;
}

static inline int studio_inside(const double *poly, size_t n, double x, double y)
{
    int in = 0;
    for (size_t i = 0, j = n - 1; i < n; j = i++) {
        double xi = poly[2 * i], yi = poly[2 * i + 1], xj = poly[2 * j], yj = poly[2 * j + 1];
        if ((yi > y) != (yj > y) && x < (xj - xi) * (y - yi) / (yj - yi) + xi)
            in = !in;
    }
    return in;
}

static inline void studio_free(studio_frame *f)
{
    free(f->rgb);
    free(f->truth);
    free(f->body);
    memset(f, 0, sizeof *f);
}

/* the empty backdrop's grey at (xx, yy): a vertical gradient and a vignette */
static inline double studio_backdrop(int W, int H, double xx, double yy)
{
    double u = xx / W - 0.5, v = yy / H - 0.5;
    return (0.90 - 0.12 * (yy / H)) * (1 - 0.35 * (u * u + v * v));
}

/* A scene instead of a studio backdrop: a wall of panels (each a little different,
 * dark seams between) down to a kerb line a little above the ground, asphalt with a
 * speckle below. The wall is of a colour the body stands out from (a segmentation's
 * premise): blue-grey behind clay, brick behind grey, concrete behind dark. Colour at
 * (xx, yy) into c. */
static inline unsigned studio_hash(unsigned a, unsigned b, unsigned c)
{
    unsigned h = a * 73856093u ^ b * 19349663u ^ c * 83492791u;
    h ^= h >> 13;
    h *= 0x5bd1e995u;
    return h ^ (h >> 15);
}

static inline void studio_scene(int W, int H, int colour, double ground, unsigned seed, double xx, double yy, float *c)
{
    static const float wall[3][3] = {{0.45f, 0.50f, 0.58f}, {0.55f, 0.30f, 0.25f}, {0.72f, 0.68f, 0.60f}};
    double kerb = ground - 0.04 * H;
    if (yy < kerb) {
        double pw = 0.09 * W, ph = 0.11 * H;
        int bx = (int)floor(xx / pw), by = (int)floor(yy / ph);
        double fx = xx / pw - bx, fy = yy / ph - by;
        unsigned hh = studio_hash((unsigned)bx + 1000u, (unsigned)by + 1000u, seed);
        double seam = (fx < 0.03 || fy < 0.04) ? 0.6 : 1.0;
        for (int k = 0; k < 3; k++)
            c[k] = (float)((wall[colour % 3][k] + 0.16 * (((hh >> (8 * k)) & 255) / 255.0 - 0.5)) * seam);
    } else if (yy < kerb + 0.012 * H) {
        c[0] = c[1] = c[2] = 0.82f; /* the kerb's lit edge */
    } else {
        unsigned hh = studio_hash((unsigned)floor(xx * 0.5), (unsigned)floor(yy * 0.5), seed + 7u);
        float g = 0.22f + 0.10f * (float)((hh & 255) / 255.0);
        c[0] = g;
        c[1] = g;
        c[2] = g * 1.05f;
    }
}

/* blur, Gaussian noise (Box-Muller) and JPEG, as a camera adds them */
static inline int studio_camera(const studio *p, mc_plane pl[3], unsigned seed)
{
    size_t N = (size_t)p->w * p->h;
    float *scratch = malloc(sizeof(float) * N);
    if (!scratch)
        return 0;
    for (int k = 0; k < 3; k++) {
        mc_plane_gaussian(&pl[k], p->blur_px, scratch);
        for (size_t i = 0; i < N; i++) {
            double u1 = studio_rand(&seed) + 1e-12, u2 = studio_rand(&seed);
            pl[k].data[i] += (float)(p->noise * sqrt(-2 * log(u1)) * cos(2 * M_PI * u2));
            if (pl[k].data[i] < 0) pl[k].data[i] = 0;
            if (pl[k].data[i] > 1) pl[k].data[i] = 1;
        }
    }
    free(scratch);
    if (p->jpeg_quality > 0)
        mc_planes_jpeg_roundtrip(pl, p->jpeg_quality);
    return 1;
}

/* The empty studio the frame of p was taken in (a background plate: no object, so no
 * shadow), with the camera's own noise. rgb: 3 planes of w x h. */
static inline int studio_plate(const studio *p, float *rgb)
{
    int W = p->w, H = p->h;
    size_t N = (size_t)W * H;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            float g = (float)studio_backdrop(W, H, x, y);
            rgb[(size_t)y * W + x] = rgb[N + (size_t)y * W + x] = g;
            rgb[2 * N + (size_t)y * W + x] = g * 1.01f;
        }
    mc_plane pl[3] = {{W, H, (size_t)W, rgb}, {W, H, (size_t)W, rgb + N}, {W, H, (size_t)W, rgb + 2 * N}};
    return studio_camera(p, pl, p->seed * 40503u + 99);
}

static inline int studio_render(const studio *p, studio_frame *f)
{
    memset(f, 0, sizeof *f);
    unsigned seed = p->seed * 2654435761u + 17;
    int W = p->w, H = p->h;
    f->body = malloc(sizeof(double) * 2 * 1024);
    double ground, scale, x0;
    f->body_n = studio_body(p, &seed, f->body, f->wheel, &ground, &scale, &x0, f->corner, &f->corner_n, &f->sill_y);
    f->scale = scale;
    f->arch_r = f->wheel[0][2] * 1.09; /* 0 for a leaf or an open-arch buck: no wheel wells */
    if (p->open_arches && p->style != 4)
        for (int wi = 0; wi < 2; wi++) {
            static const double rts[4] = {330, 320, 380, 320};
            f->arch[wi][0] = f->wheel[wi][0];
            f->arch[wi][1] = f->wheel[wi][1];
            f->arch[wi][2] = 1.09 * rts[p->style & 3] * scale;
        }
    f->rgb = malloc(sizeof(float) * 3 * (size_t)W * H);
    if (!f->body || !f->rgb)
        return 0;
    static const float colours[3][3] = {{0.80f, 0.46f, 0.22f}, {0.50f, 0.50f, 0.52f}, {0.10f, 0.10f, 0.12f}};
    static const float leaf_c[3] = {0.24f, 0.52f, 0.16f};
    float body_c[3];
    for (int k = 0; k < 3; k++)
        body_c[k] = (p->style == 4 ? leaf_c[k] : colours[p->colour % 3][k]) * (float)(0.92 + 0.16 * studio_rand(&seed));
    double bmin = 1e30, bmax = -1e30, xl = 1e30, xr = -1e30;
    for (size_t i = 0; i < f->body_n; i++) {
        bmin = fmin(bmin, f->body[2 * i + 1]);
        bmax = fmax(bmax, f->body[2 * i + 1]);
        xl = fmin(xl, f->body[2 * i]);
        xr = fmax(xr, f->body[2 * i]);
    }
    double band_y = bmin + (0.30 + 0.15 * studio_rand(&seed)) * (bmax - bmin);
    const int S = 4;
    float *R = f->rgb, *G = R + (size_t)W * H, *B = G + (size_t)W * H;
    double xs[256];
    for (int y = 0; y < H; y++) {
        for (int x = 0; x < W; x++) {
            R[(size_t)y * W + x] = G[(size_t)y * W + x] = B[(size_t)y * W + x] = 0;
        }
        for (int sy = 0; sy < S; sy++) {
            double yy = y - 0.5 + (sy + 0.5) / S;
            /* body polygon crossings on this subsample row */
            int nx = 0;
            for (size_t i = 0, j = f->body_n - 1; i < f->body_n && nx < 256; j = i++) {
                double yi = f->body[2 * i + 1], yj = f->body[2 * j + 1];
                if ((yi > yy) != (yj > yy))
                    xs[nx++] = f->body[2 * j] + (f->body[2 * i] - f->body[2 * j]) * (yy - yj) / (yi - yj);
            }
            for (int a = 1; a < nx; a++)
                for (int b = a; b > 0 && xs[b - 1] > xs[b]; b--) {
                    double t = xs[b];
                    xs[b] = xs[b - 1];
                    xs[b - 1] = t;
                }
            for (int x = 0; x < W; x++)
                for (int sx = 0; sx < S; sx++) {
                    double xx = x - 0.5 + (sx + 0.5) / S;
                    float c[3];
                    int mat = 0;
                    for (int wi = 0; wi < 2; wi++) {
                        double dx = xx - f->wheel[wi][0], dy = yy - f->wheel[wi][1], r = f->wheel[wi][2];
                        double d2 = dx * dx + dy * dy;
                        if (d2 < r * r)
                            mat = d2 < 0.36 * r * r ? 3 : 2;
                    }
                    if (!mat) {
                        int in = 0;
                        for (int q = 0; q < nx; q++)
                            if (xs[q] <= xx)
                                in = !in;
                        mat = in;
                        for (int wi = 0; wi < 2 && in; wi++) /* the dark wheel well */
                            if (hypot(xx - f->wheel[wi][0], yy - f->wheel[wi][1]) < f->arch_r)
                                mat = 4;
                    }
                    if (mat == 0) { /* backdrop: gradient, vignette, shadow */
                        double sh = 1;
                        if (p->shadow) {
                            double cx = 0.5 * (xl + xr), sx2 = 0.55 * (xr - xl), syy = 0.025 * W;
                            double e = ((xx - cx) / sx2) * ((xx - cx) / sx2) + ((yy - ground) / syy) * ((yy - ground) / syy);
                            sh = 1 - 0.55 * exp(-e);
                        }
                        float g = (float)(studio_backdrop(W, H, xx, yy) * sh);
                        c[0] = g;
                        c[1] = g;
                        c[2] = g * 1.01f;
                        if (p->scene) {
                            studio_scene(W, H, p->colour, ground, p->seed, xx, yy, c);
                            for (int k = 0; k < 3; k++)
                                c[k] = (float)(c[k] * sh);
                        }
                        if (p->contact && f->wheel[0][2] > 0 && yy > ground - 0.012 * H && yy < ground &&
                            xx > f->wheel[0][0] - 0.5 * f->wheel[0][2] && xx < f->wheel[1][0] + 0.5 * f->wheel[1][2])
                            for (int k = 0; k < 3; k++)
                                c[k] *= 0.15f;
                    } else if (mat == 1) {
                        double shade = 0.75 + 0.35 * (1 - (yy - bmin) / (bmax - bmin + 1));
                        double spec = p->specular ? 0.30 * exp(-((yy - band_y) / (0.012 * H)) * ((yy - band_y) / (0.012 * H))) : 0;
                        for (int k = 0; k < 3; k++)
                            c[k] = (float)(body_c[k] * shade + spec);
                    } else if (mat == 2) {
                        c[0] = c[1] = c[2] = 0.06f;
                    } else if (mat == 4) {
                        c[0] = c[1] = c[2] = 0.03f;
                    } else {
                        c[0] = c[1] = c[2] = 0.55f;
                    }
                    size_t o = (size_t)y * W + x;
                    R[o] += c[0] / (S * S);
                    G[o] += c[1] / (S * S);
                    B[o] += c[2] / (S * S);
                }
        }
    }
    mc_plane pl[3] = {{W, H, (size_t)W, R}, {W, H, (size_t)W, G}, {W, H, (size_t)W, B}};
    if (!studio_camera(p, pl, seed))
        return 0;
    /* the truth: body edges outside the tyres, tyre arcs outside the body */
    size_t cap = 200000;
    f->truth = malloc(sizeof(double) * 2 * cap);
    if (!f->truth)
        return 0;
    size_t t = 0;
    for (size_t i = 0; i < f->body_n; i++) {
        size_t j = (i + 1) % f->body_n;
        double ax = f->body[2 * i], ay = f->body[2 * i + 1], bx = f->body[2 * j], by = f->body[2 * j + 1];
        int steps = (int)(hypot(bx - ax, by - ay) / 0.1) + 1;
        for (int s = 0; s < steps && t < cap; s++) {
            double x = ax + (bx - ax) * s / steps, y = ay + (by - ay) * s / steps;
            int inw = 0;
            for (int wi = 0; wi < 2; wi++)
                inw |= hypot(x - f->wheel[wi][0], y - f->wheel[wi][1]) < f->wheel[wi][2];
            if (!inw) {
                f->truth[2 * t] = x;
                f->truth[2 * t + 1] = y;
                t++;
            }
        }
    }
    for (int wi = 0; wi < 2; wi++) {
        int steps = (int)(2 * M_PI * f->wheel[wi][2] / 0.1);
        for (int s = 0; s < steps && t < cap; s++) {
            double a = 2 * M_PI * s / steps;
            double x = f->wheel[wi][0] + f->wheel[wi][2] * cos(a), y = f->wheel[wi][1] + f->wheel[wi][2] * sin(a);
            if (!studio_inside(f->body, f->body_n, x, y)) {
                f->truth[2 * t] = x;
                f->truth[2 * t + 1] = y;
                t++;
            }
        }
    }
    f->truth_n = t;
    return 1;
}

/* The frame's three planes (R, G, B) as views, for the contour. */
static inline void studio_planes(const studio_frame *f, int w, int h, mc_plane ch[3])
{
    for (int k = 0; k < 3; k++)
        ch[k] = (mc_plane){w, h, (size_t)w, f->rgb + (size_t)k * w * h};
}

/* Inside the true silhouette: the body polygon or a tyre disc. */
static inline int studio_inside_truth(const studio_frame *f, double x, double y)
{
    for (int wi = 0; wi < 2; wi++)
        if (f->wheel[wi][2] > 0 && hypot(x - f->wheel[wi][0], y - f->wheel[wi][1]) < f->wheel[wi][2])
            return 1;
    return studio_inside(f->body, f->body_n, x, y);
}

/* The true place of each sedan code in a car frame (image px), in mc_sedan_codes order;
 * NAN for a code the body style does not show: the arch tops behind the tyres, and the
 * deck of a hatchback or SUV (no boot lid between roof and tail). Profile codes: the
 * half-turn point of each rounded corner of the smoothed profile, where its tangent
 * runs along the bisector of its legs (as the template's codes sit at its fillets'
 * midpoints); the ends, which the smoothing keeps, as they are; arch ends: where the
 * sill line meets a tyre. */
static inline void studio_codes(const studio *p, const studio_frame *f, double codes[15][2])
{
    for (int c = 0; c < 15; c++)
        codes[c][0] = codes[c][1] = NAN;
    if (p->style == 4)
        return;
    /* corner lists: sedan and coupe 9 (front_bottom .. rear_bottom), hatchback and SUV 8
     * (no deck) */
    int map9[9] = {0, 1, 2, 3, 4, 5, 6, 7, 8}, map8[8] = {0, 1, 2, 3, 4, 5, 7, 8};
    const int *map = f->corner_n == 9 ? map9 : map8;
    for (int k = 0; k < f->corner_n; k++) {
        const double *V = f->corner[k];
        if (k == 0 || k == f->corner_n - 1) {
            /* the ends: the smoothing keeps them, a sharp corner with the bottom line */
            codes[map[k]][0] = V[0];
            codes[map[k]][1] = V[1];
            continue;
        }
        /* a rounded corner's place: where the smoothed curve has turned half way, its
         * tangent along the bisector of the legs' directions. The smoothing's limit is
         * the uniform quadratic B-spline over the corners with each end doubled (corner
         * cutting that keeps the ends runs straight from an end to the middle of its
         * leg), so every corner's piece, next to an end too, runs from the midpoint of
         * one leg to the midpoint of the other */
        const double *A = f->corner[k - 1], *B = f->corner[k + 1];
        double m1[2] = {0.5 * (A[0] + V[0]), 0.5 * (A[1] + V[1])}, m2[2] = {0.5 * (B[0] + V[0]), 0.5 * (B[1] + V[1])};
        double e1[2] = {V[0] - m1[0], V[1] - m1[1]}, e2[2] = {m2[0] - V[0], m2[1] - V[1]};
        double l1 = hypot(e1[0], e1[1]), l2 = hypot(e2[0], e2[1]);
        double d[2] = {e1[0] / l1 + e2[0] / l2, e1[1] / l1 + e2[1] / l2};
        /* B'(t) = 2 (1 - t) e1 + 2 t e2 parallel to d */
        double ca = e1[0] * d[1] - e1[1] * d[0], cb = e2[0] * d[1] - e2[1] * d[0];
        double t = ca != cb ? ca / (ca - cb) : 0.5;
        t = t < 0 ? 0 : t > 1 ? 1 : t;
        double q[2] = {(1 - t) * (1 - t) * m1[0] + 2 * t * (1 - t) * V[0] + t * t * m2[0],
                       (1 - t) * (1 - t) * m1[1] + 2 * t * (1 - t) * V[1] + t * t * m2[1]};
        double best = 1e30;
        for (size_t s = 0; s < f->truth_n; s++) {
            double dd = hypot(f->truth[2 * s] - q[0], f->truth[2 * s + 1] - q[1]);
            if (dd < best) {
                best = dd;
                codes[map[k]][0] = f->truth[2 * s];
                codes[map[k]][1] = f->truth[2 * s + 1];
            }
        }
    }
    for (int wi = 0; wi < 2 && p->open_arches; wi++) {
        double dy = f->sill_y - f->arch[wi][1], r = f->arch[wi][2];
        double dx = sqrt(r * r - dy * dy);
        codes[9 + wi][0] = f->arch[wi][0]; /* front_arch / rear_arch: the tops */
        codes[9 + wi][1] = f->arch[wi][1] - r;
        codes[11 + 2 * wi][0] = f->arch[wi][0] - dx;
        codes[11 + 2 * wi][1] = f->sill_y;
        codes[12 + 2 * wi][0] = f->arch[wi][0] + dx;
        codes[12 + 2 * wi][1] = f->sill_y;
    }
    for (int wi = 0; wi < 2 && !p->open_arches; wi++) {
        double dy = f->sill_y - f->wheel[wi][1], r = f->wheel[wi][2];
        double dx = sqrt(r * r - dy * dy);
        codes[11 + 2 * wi][0] = f->wheel[wi][0] - dx; /* front_arch_front / rear_arch_front */
        codes[11 + 2 * wi][1] = f->sill_y;
        codes[12 + 2 * wi][0] = f->wheel[wi][0] + dx;
        codes[12 + 2 * wi][1] = f->sill_y;
    }
}

/* Symmetric distance between a closed contour and the truth samples: every contour
 * point to its nearest truth sample, and every truth sample (each 1 px) to the nearest
 * contour segment. Fills mean, p95 and max over both directions. */
typedef struct studio_score {
    double mean, p95, max;
} studio_score;

static inline int studio_cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static inline studio_score studio_compare(const studio_frame *f, const double *xy, size_t n)
{
    studio_score sc = {1e9, 1e9, 1e9};
    size_t m = f->truth_n / 10 + 1;
    double *d = malloc(sizeof(double) * (n + m));
    if (!d || n < 3)
        return sc;
    size_t k = 0;
    for (size_t i = 0; i < n; i++) {
        double best = 1e30;
        for (size_t t = 0; t < f->truth_n; t += 1) {
            double dx = f->truth[2 * t] - xy[2 * i], dy = f->truth[2 * t + 1] - xy[2 * i + 1];
            double q = dx * dx + dy * dy;
            if (q < best)
                best = q;
        }
        d[k++] = sqrt(best);
    }
    for (size_t t = 0; t < f->truth_n; t += 10) {
        double px = f->truth[2 * t], py = f->truth[2 * t + 1], best = 1e30;
        for (size_t i = 0; i < n; i++) {
            size_t j = (i + 1) % n;
            double ax = xy[2 * i], ay = xy[2 * i + 1], bx = xy[2 * j] - ax, by = xy[2 * j + 1] - ay;
            double l2 = bx * bx + by * by, u = l2 > 0 ? ((px - ax) * bx + (py - ay) * by) / l2 : 0;
            u = u < 0 ? 0 : u > 1 ? 1 : u;
            double dx = px - ax - u * bx, dy = py - ay - u * by, q = dx * dx + dy * dy;
            if (q < best)
                best = q;
        }
        d[k++] = sqrt(best);
    }
    double s = 0;
    for (size_t i = 0; i < k; i++)
        s += d[i];
    qsort(d, k, sizeof *d, studio_cmp);
    sc.mean = s / k;
    sc.p95 = d[(size_t)(0.95 * (k - 1))];
    sc.max = d[k - 1];
    free(d);
    return sc;
}
#endif
