/* Preprocessing and gradient vector flow: the reference iteration against sweeps
 * computed by hand, the multigrid solver against the converged reference (1e-4 in max
 * norm, the floor; they agree to about 1e-6 in float), edge maps, blur and
 * resize on images with known answers, the resize's fast paths against the general one,
 * the paired polish pass against the two polishes apart, and the largest piece of a mask
 * against a pixel flood. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mc/contour.h"

static mc_plane plane(int w, int h)
{
    mc_plane p = {w, h, (size_t)w, calloc((size_t)w * h, sizeof(float))};
    return p;
}

static void reference_by_hand(void **state)
{
    (void)state;
    /* f: a horizontal ramp 0, 0.5, 1 in each of 3 rows. Mirrored border (ghost -1 = pixel
     * 1): f_x = 0, 0.5, 0; f_y = 0; b = 0, 0.25, 0; u0 = f_x.
     * Sweep 1: L(u) at x = 0 is 0.5 + 0.5 - 0 = 1, at x = 1 it is 0 + 0 + 0.5 + 0.5 - 2 = -1,
     * at x = 2 it is 1 again; b (u - f_x) = 0; so u = mu, 0.5 - mu, mu = 0.2, 0.3, 0.2.
     * Sweep 2: L at x = 0 is 0.3 + 0.3 + 0.2 + 0.2 - 0.8 = 0.2 -> 0.2 + 0.04 = 0.24; at
     * x = 1 it is 0.2 + 0.2 + 0.3 + 0.3 - 1.2 = -0.2 -> 0.3 - 0.04 - 0.25 (0.3 - 0.5) = 0.31. */
    for (int scaled = 0; scaled < 2; scaled++) {
        mc_plane f = plane(3, 3), u = plane(3, 3), v = plane(3, 3);
        for (int y = 0; y < 3; y++)
            for (int x = 0; x < 3; x++)
                f.data[y * 3 + x] = scaled ? 7.0f + 3.0f * x : 0.5f * x; /* normalisation undoes the scale */
        int done;
        assert_int_equal(mc_gvf_reference(&f, 0.2, 1, 0, &u, &v, &done), MC_OK);
        assert_int_equal(done, 1);
        for (int y = 0; y < 3; y++) {
            assert_true(fabsf(u.data[y * 3 + 0] - 0.2f) < 1e-7f);
            assert_true(fabsf(u.data[y * 3 + 1] - 0.3f) < 1e-7f);
            assert_true(fabsf(u.data[y * 3 + 2] - 0.2f) < 1e-7f);
            for (int x = 0; x < 3; x++)
                assert_true(fabsf(v.data[y * 3 + x]) < 1e-12f);
        }
        for (int y = 0; y < 3; y++)
            for (int x = 0; x < 3; x++)
                f.data[y * 3 + x] = 0.5f * x;
        assert_int_equal(mc_gvf_reference(&f, 0.2, 2, 0, &u, &v, &done), MC_OK);
        for (int y = 0; y < 3; y++) {
            assert_true(fabsf(u.data[y * 3 + 0] - 0.24f) < 1e-7f);
            assert_true(fabsf(u.data[y * 3 + 1] - 0.31f) < 1e-7f);
            assert_true(fabsf(u.data[y * 3 + 2] - 0.24f) < 1e-7f);
        }
        free(f.data);
        free(u.data);
        free(v.data);
    }
}

/* a blurred ellipse with a notch: edges of several orientations and a concavity */
static void test_image(mc_plane *img, unsigned seed)
{
    int w = img->w, h = img->h;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            double dx = x - 0.47 * w, dy = y - 0.53 * h;
            int in = dx * dx / (0.3 * w * 0.3 * w) + dy * dy / (0.28 * h * 0.28 * h) < 1;
            if (x > 0.45 * w && x < 0.55 * w && y > 0.5 * h)
                in = 0;
            seed = seed * 1103515245u + 12345u;
            img->data[(size_t)y * w + x] = (in ? 0.8f : 0.2f) + 0.02f * (float)((seed >> 16) % 100) / 100.0f;
        }
}

static void fast_agrees_with_converged_reference(void **state)
{
    (void)state;
    /* 170 x 110 puts the finest level over the smoother switch (16k cells): Jacobi there,
     * Gauss-Seidel below; the smaller ones are Gauss-Seidel throughout */
    const int sizes[3][2] = {{64, 48}, {97, 61}, {170, 110}};
    for (int s = 0; s < 3; s++) {
        int w = sizes[s][0], h = sizes[s][1];
        mc_plane img = plane(w, h), f = plane(w, h), f2 = plane(w, h), u1 = plane(w, h), v1 = plane(w, h),
                 u2 = plane(w, h), v2 = plane(w, h);
        float *scratch = malloc(sizeof(float) * (size_t)w * h);
        test_image(&img, 7u + (unsigned)s);
        assert_int_equal(mc_plane_gaussian(&img, 1.5, scratch), MC_OK);
        assert_int_equal(mc_edge_map(&img, 1, &f), MC_OK);
        memcpy(f2.data, f.data, sizeof(float) * (size_t)w * h);
        int done;
        assert_int_equal(mc_gvf_reference(&f, 0.2, 2000000, 1e-11, &u1, &v1, &done), MC_OK);
        assert_true(done < 2000000); /* converged */
        float *gs = malloc(sizeof(float) * mc_gvf_scratch_size(w, h));
        mc_gvf_stats st;
        assert_int_equal(mc_gvf_fast(&f2, 0.2, 1e-7, 60, &u2, &v2, gs, &st), MC_OK);
        double md = 0;
        for (size_t i = 0; i < (size_t)w * h; i++)
            md = fmax(md, fmax(fabs(u1.data[i] - u2.data[i]), fabs(v1.data[i] - v2.data[i])));
        print_message("%dx%d: reference %d sweeps, fast %d V-cycles (residual %.1e): max difference %.2e\n", w, h,
                      done, st.cycles, st.residual, md);
        assert_true(md <= 1e-4);
        /* the field points at the edges: at the ellipse's far left, outside, u > 0 */
        assert_true(u2.data[(size_t)(h / 2) * w + 2] > 0);
        free(gs);
        free(scratch);
        free(img.data); free(f.data); free(f2.data); free(u1.data); free(v1.data); free(u2.data); free(v2.data);
    }
}

static void edge_map_blur_resize(void **state)
{
    (void)state;
    int w = 40, h = 30;
    mc_plane r = plane(w, h), g = plane(w, h), b = plane(w, h), f = plane(w, h);
    /* red | green halves of equal luminance-ish: the colour edge map sees the boundary */
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            r.data[y * w + x] = x < 20 ? 1.0f : 0.0f;
            g.data[y * w + x] = x < 20 ? 0.0f : 1.0f;
        }
    mc_plane ch[3] = {r, g, b};
    assert_int_equal(mc_edge_map(ch, 3, &f), MC_OK);
    assert_true(f.data[10 * w + 19] > 0.99f && f.data[10 * w + 20] > 0.99f && f.data[10 * w + 5] == 0.0f);
    /* a flat image: f is zero and the call says so */
    mc_plane flat = plane(w, h);
    assert_int_equal(mc_edge_map(&flat, 1, &f), MC_ADJUSTED);
    /* blur keeps a constant image and spreads an impulse with unit sum */
    float *scratch = malloc(sizeof(float) * (size_t)w * h);
    for (int i = 0; i < w * h; i++)
        flat.data[i] = 0.5f;
    assert_int_equal(mc_plane_gaussian(&flat, 2.0, scratch), MC_OK);
    for (int i = 0; i < w * h; i++)
        assert_true(fabsf(flat.data[i] - 0.5f) < 1e-6f);
    memset(flat.data, 0, sizeof(float) * (size_t)w * h);
    flat.data[15 * w + 20] = 1;
    mc_plane_gaussian(&flat, 2.0, scratch);
    double sum = 0;
    for (int i = 0; i < w * h; i++)
        sum += flat.data[i];
    assert_true(fabs(sum - 1) < 1e-5);
    /* resize: a ramp in pixel-centre coordinates stays that ramp */
    mc_plane ramp = plane(w, h), small = plane(20, 15);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++)
            ramp.data[y * w + x] = (float)x;
    assert_int_equal(mc_plane_resize(&ramp, &small), MC_OK);
    for (int x = 1; x < 19; x++)
        assert_true(fabsf(small.data[5 * 20 + x] - (2.0f * x + 0.5f)) < 1e-4f);
    assert_int_equal(mc_gvf_reference(&f, 0, 1, 0, &r, &g, NULL), MC_ERR_INVALID_ARG);
    free(scratch);
    free(r.data); free(g.data); free(b.data); free(f.data); free(flat.data); free(ramp.data); free(small.data);
}

/* the general bilinear resize, as documented: output pixel centres mapped to the
 * source's, (x + 0.5) s - 0.5, clamped, a pair of columns and rows and their weights */
static float resize_expected(const mc_plane *s, int dw, int dh, int x, int y)
{
    double sx = (double)s->w / dw, sy = (double)s->h / dh;
    double fx = (x + 0.5) * sx - 0.5, fy = (y + 0.5) * sy - 0.5;
    if (fx < 0)
        fx = 0;
    if (fy < 0)
        fy = 0;
    int x0 = (int)fx, y0 = (int)fy;
    if (x0 > s->w - 1)
        x0 = s->w - 1;
    if (y0 > s->h - 1)
        y0 = s->h - 1;
    int x1 = x0 + 1 < s->w ? x0 + 1 : s->w - 1, y1 = y0 + 1 < s->h ? y0 + 1 : s->h - 1;
    float tx = (float)(fx - x0), ty = (float)(fy - y0);
    const float *r0 = s->data + (size_t)y0 * s->stride, *r1 = s->data + (size_t)y1 * s->stride;
    float a = r0[x0] + tx * (r0[x1] - r0[x0]), b = r1[x0] + tx * (r1[x1] - r1[x0]);
    return a + ty * (b - a);
}

/* The resize's fast paths (to a half and a third of the width: 1280 and 1920 to 640
 * columns) give the general bilinear resize's values to the bit, on noise, with a
 * stride and with sizes that do not divide; and Otsu's threshold splits two modes and
 * takes a NaN without reading out of its histogram. */
static void resize_paths_and_otsu(void **state)
{
    (void)state;
    const int W = 96, H = 61, pad = 5;
    mc_plane s = {W, H, (size_t)(W + pad), malloc(sizeof(float) * (size_t)(W + pad) * H)};
    unsigned seed = 12345;
    for (size_t i = 0; i < (size_t)(W + pad) * H; i++) {
        seed = seed * 1103515245u + 12345u;
        s.data[i] = (float)((seed >> 8) & 0xffff) / 65535.0f;
    }
    const int sizes[][2] = {{48, 30}, {32, 20}, {48, 61}, {32, 61}, {40, 25}, {96, 61}};
    for (size_t t = 0; t < sizeof sizes / sizeof sizes[0]; t++) {
        int dw = sizes[t][0], dh = sizes[t][1];
        mc_plane d = plane(dw, dh);
        assert_int_equal(mc_plane_resize(&s, &d), MC_OK);
        for (int y = 0; y < dh; y++)
            for (int x = 0; x < dw; x++) {
                float e = resize_expected(&s, dw, dh, x, y), g = d.data[(size_t)y * dw + x];
                assert_memory_equal(&e, &g, sizeof e);
            }
        free(d.data);
    }
    free(s.data);
    /* two modes, 0.2 and 0.8, and a NaN: the threshold lies between them */
    mc_plane o = plane(64, 32);
    for (int i = 0; i < 64 * 32; i++)
        o.data[i] = i % 64 < 40 ? 0.2f : 0.8f;
    o.data[7] = NAN;
    float t = mc_otsu_threshold(&o);
    assert_true(t > 0.2f && t < 0.8f);
    free(o.data);
}

/* The paired polish pass gives what the inner and the outer polish give apart, to the
 * bit, on a disc with a bright band inside its upper rim, from points between the
 * band's edge and the rim (where the two readings part) */
static void polish_pair_matches(void **state)
{
    (void)state;
    const int w = 120, h = 100;
    mc_plane ch[3], t[3];
    for (int c = 0; c < 3; c++) {
        ch[c] = plane(w, h);
        t[c] = plane(w, h);
    }
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            double r = hypot(x - 60.0, y - 50.0);
            float v = r > 30 ? 0.8f : (y < 50 && r > 25) ? 0.55f : 0.2f;
            for (int c = 0; c < 3; c++)
                ch[c].data[y * w + x] = v + 0.02f * c;
        }
    float *scratch = malloc(sizeof(float) * (size_t)w * h);
    for (int c = 0; c < 3; c++)
        assert_int_equal(mc_plane_gaussian(&ch[c], 1.0, scratch), MC_OK);
    assert_int_equal(mc_edge_tensor(ch, 3, t), MC_OK);
    enum { N = 180 };
    double a[2 * N], b[2 * N], c[2 * N], o[2 * N];
    for (int i = 0; i < N; i++) {
        double th = 6.283185307179586 * i / N;
        a[2 * i] = 60 + 26.5 * cos(th);
        a[2 * i + 1] = 50 + 26.5 * sin(th);
    }
    memcpy(b, a, sizeof a);
    memcpy(c, a, sizeof a);
    assert_int_equal(mc_contour_polish_pair(t, a, N, 5.0, o), MC_OK);
    assert_int_equal(mc_contour_polish_tensor(t, b, N, 5.0), MC_OK);
    assert_int_equal(mc_contour_polish_outer(t, c, N, 5.0), MC_OK);
    assert_memory_equal(a, b, sizeof a);
    assert_memory_equal(o, c, sizeof o);
    double apart = 0;
    for (int i = 0; i < N; i++)
        apart = fmax(apart, hypot(o[2 * i] - a[2 * i], o[2 * i + 1] - a[2 * i + 1]));
    assert_true(apart > 1.0); /* the readings did part */
    assert_int_equal(mc_contour_polish_pair(t, a, N, 5.0, a), MC_ERR_INVALID_ARG);
    free(scratch);
    for (int k = 0; k < 3; k++) {
        free(ch[k].data);
        free(t[k].data);
    }
}

/* The largest piece by a plain pixel flood (a queue of pixels): 8-connected pieces in
 * scan order of their first pixel, the first of the largest kept, its holes (what a
 * 4-connected flood from the border over the rest does not reach) filled */
static void largest_by_flood(unsigned char *m, int w, int h, size_t *area, int *touches, size_t *second)
{
    const size_t N = (size_t)w * h;
    int *lab = calloc(N, sizeof *lab), *q = malloc(N * sizeof *q);
    assert_non_null(lab);
    assert_non_null(q);
    int id = 0, best = 0;
    size_t bs = 0, ss = 0;
    for (size_t s = 0; s < N; s++) {
        if (!m[s] || lab[s])
            continue;
        size_t head = 0, tail = 0, size = 0;
        lab[s] = ++id;
        q[tail++] = (int)s;
        while (head < tail) {
            int c = q[head++], cx = c % w, cy = c / w;
            size++;
            for (int dy = -1; dy <= 1; dy++)
                for (int dx = -1; dx <= 1; dx++) {
                    int x = cx + dx, y = cy + dy;
                    if (x < 0 || y < 0 || x >= w || y >= h || !m[(size_t)y * w + x] || lab[(size_t)y * w + x])
                        continue;
                    lab[(size_t)y * w + x] = id;
                    q[tail++] = y * w + x;
                }
        }
        if (size > bs) {
            ss = bs;
            bs = size;
            best = id;
        } else if (size > ss)
            ss = size;
    }
    unsigned char *out = calloc(N, 1); /* 1: reached from the border */
    assert_non_null(out);
    size_t head = 0, tail = 0;
    *touches = 0;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            size_t i = (size_t)y * w + x;
            int border = x == 0 || y == 0 || x == w - 1 || y == h - 1;
            if (border && best && lab[i] == best)
                *touches = 1;
            if (border && !(best && lab[i] == best) && !out[i]) {
                out[i] = 1;
                q[tail++] = (int)i;
            }
        }
    while (head < tail) {
        int c = q[head++], cx = c % w, cy = c / w;
        const int d[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
        for (int k = 0; k < 4; k++) {
            int x = cx + d[k][0], y = cy + d[k][1];
            size_t i = (size_t)y * w + x;
            if (x < 0 || y < 0 || x >= w || y >= h || out[i] || (best && lab[i] == best))
                continue;
            out[i] = 1;
            q[tail++] = (int)i;
        }
    }
    *area = 0;
    for (size_t i = 0; i < N; i++) {
        m[i] = best && !out[i];
        *area += m[i];
    }
    *second = ss;
    free(lab);
    free(q);
    free(out);
}

/* mc_mask_largest against the pixel flood on random masks: blobs with holes and
 * speckle, every size from a single pixel and a single row or column up, dense and
 * sparse (a speckled mask has more runs than the scratch holds) */
static void mask_largest_matches_flood(void **state)
{
    (void)state;
    unsigned s = 12345u;
    for (int t = 0; t < 400; t++) {
        s = s * 1103515245u + 12345u;
        int w = 1 + (int)(s >> 16) % (t < 100 ? 6 : 60), h;
        s = s * 1103515245u + 12345u;
        h = 1 + (int)(s >> 16) % (t < 100 ? 6 : 40);
        s = s * 1103515245u + 12345u;
        const unsigned dens = 20 + (s >> 16) % 60; /* percent */
        const size_t N = (size_t)w * h;
        unsigned char *a = malloc(N), *b = malloc(N);
        int *scratch = malloc(2 * N * sizeof *scratch);
        assert_non_null(a);
        assert_non_null(b);
        assert_non_null(scratch);
        const int blob = t % 3 == 0; /* a ring or a disc with speckle, else noise */
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                s = s * 1103515245u + 12345u;
                double r = hypot(x - w / 2.0, y - h / 2.0), R = 0.4 * (w < h ? w : h);
                int on = blob ? (r < R && r > 0.4 * R) || (s >> 16) % 100 < 5 : (s >> 16) % 100 < dens;
                a[(size_t)y * w + x] = b[(size_t)y * w + x] = (unsigned char)(on ? 1 + (s >> 8) % 3 : 0);
            }
        size_t area = 7, second = 7, rarea, rsecond;
        int touches = 7, rtouches;
        assert_int_equal(mc_mask_largest(a, w, h, scratch, &area, &touches, &second), MC_OK);
        largest_by_flood(b, w, h, &rarea, &rtouches, &rsecond);
        assert_memory_equal(a, b, N);
        assert_int_equal(area, rarea);
        assert_int_equal(touches, rtouches);
        assert_int_equal(second, rsecond);
        free(a);
        free(b);
        free(scratch);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(reference_by_hand),    cmocka_unit_test(fast_agrees_with_converged_reference),
        cmocka_unit_test(edge_map_blur_resize), cmocka_unit_test(resize_paths_and_otsu),
        cmocka_unit_test(polish_pair_matches),  cmocka_unit_test(mask_largest_matches_flood)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
