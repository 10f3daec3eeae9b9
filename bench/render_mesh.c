/* render_mesh: draws a mesh file as a shaded picture with its element edges, for the
 * documentation (a figure, not a timing). Software z-buffer, orthographic 3/4 view,
 * 2x supersampled; PNG through stb_image_write.
 * usage: render_mesh MESH OUT.png [--width W] [--yaw DEG] [--pitch DEG] [--edges 0|1]
 * Depends on the app's meshio and libstb. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <stb_image_write.h>

#include "meshio.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

typedef struct view {
    double r[9];
    double scale, ox, oy;
    int w, h;
} view;

static void project(const view *v, const double *p, double *o)
{
    o[0] = v->ox + v->scale * (v->r[0] * p[0] + v->r[1] * p[1] + v->r[2] * p[2]);
    o[1] = v->oy - v->scale * (v->r[3] * p[0] + v->r[4] * p[1] + v->r[5] * p[2]);
    o[2] = v->r[6] * p[0] + v->r[7] * p[1] + v->r[8] * p[2]; /* depth: larger is nearer */
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: render_mesh MESH OUT.png [--width W] [--yaw DEG] [--pitch DEG] [--edges 0|1]\n");
        return 2;
    }
    int width = 1600, edges = 1;
    double yaw = -35, pitch = 18;
    for (int i = 3; i + 1 < argc; i += 2) {
        if (!strcmp(argv[i], "--width")) width = atoi(argv[i + 1]);
        else if (!strcmp(argv[i], "--yaw")) yaw = atof(argv[i + 1]);
        else if (!strcmp(argv[i], "--pitch")) pitch = atof(argv[i + 1]);
        else if (!strcmp(argv[i], "--edges")) edges = atoi(argv[i + 1]);
    }
    char msg[600];
    mc_loaded l;
    if (mc_load_mesh(argv[1], &l, msg, sizeof msg)) {
        fprintf(stderr, "render_mesh: %s\n", msg);
        return 2;
    }
    mc_mesh *m = &l.mesh;
    /* Z up (decks) or Y up (OBJ, glTF): work in a Z-up frame */
    int up = m->frame.up_axis >= 0 ? m->frame.up_axis : 2;
    if (up == 1)
        for (size_t i = 0; i < m->node_count; i++) {
            double *x = m->xyz + 3 * i, y = x[1];
            x[1] = -x[2];
            x[2] = y;
        }
    double mn[3], mx[3], c[3];
    mc_mesh_bounds(m, mn, mx);
    for (int k = 0; k < 3; k++)
        c[k] = 0.5 * (mn[k] + mx[k]);
    double a = yaw * M_PI / 180, b = pitch * M_PI / 180;
    /* camera: rotate about z by yaw, then tilt by pitch; screen x, screen y, depth */
    double ca = cos(a), sa = sin(a), cb = cos(b), sb = sin(b);
    view v;
    double R[9] = {ca, -sa, 0, sa * sb, ca * sb, cb, -sa * cb, -ca * cb, sb};
    memcpy(v.r, R, sizeof R);
    int ss = 2, W = width * ss;
    double ext[4] = {1e300, -1e300, 1e300, -1e300};
    v.scale = 1;
    v.ox = v.oy = 0;
    for (size_t i = 0; i < m->node_count; i++) {
        double p[3], q[3] = {m->xyz[3 * i] - c[0], m->xyz[3 * i + 1] - c[1], m->xyz[3 * i + 2] - c[2]};
        project(&v, q, p);
        if (p[0] < ext[0]) ext[0] = p[0];
        if (p[0] > ext[1]) ext[1] = p[0];
        if (p[1] < ext[2]) ext[2] = p[1];
        if (p[1] > ext[3]) ext[3] = p[1];
    }
    v.scale = 0.92 * W / (ext[1] - ext[0]);
    int H = (int)((ext[3] - ext[2]) * v.scale) + 40 * ss;
    H += H % 2;
    v.w = W;
    v.h = H;
    v.ox = W / 2.0 - v.scale * 0.5 * (ext[0] + ext[1]);
    v.oy = H / 2.0 - v.scale * 0.5 * (ext[2] + ext[3]);
    float *zb = malloc(sizeof *zb * (size_t)W * H);
    unsigned char *img = malloc((size_t)W * H * 3);
    for (size_t i = 0; i < (size_t)W * H; i++) {
        zb[i] = -1e30f;
        img[3 * i] = 246;
        img[3 * i + 1] = 246;
        img[3 * i + 2] = 244;
    }
    double light[3] = {-0.35, -0.55, 0.76};
    double *P = malloc(sizeof *P * 3 * m->node_count);
    for (size_t i = 0; i < m->node_count; i++) {
        double q[3] = {m->xyz[3 * i] - c[0], m->xyz[3 * i + 1] - c[1], m->xyz[3 * i + 2] - c[2]};
        project(&v, q, P + 3 * i);
    }
    for (int pass = 0; pass < (edges ? 2 : 1); pass++)
        for (size_t e = 0; e < m->elem_count; e++) {
            int t = m->elem_type[e];
            if (t != MC_ELEM_TRIA3 && t != MC_ELEM_QUAD4)
                continue;
            const int64_t *cn = m->conn + m->elem_start[e];
            int nc = t == MC_ELEM_TRIA3 ? 3 : 4;
            if (pass == 1) { /* edges, drawn where the surface is the visible one */
                for (int k = 0; k < nc; k++) {
                    const double *p0 = P + 3 * cn[k], *p1 = P + 3 * cn[(k + 1) % nc];
                    int steps = (int)(fabs(p1[0] - p0[0]) + fabs(p1[1] - p0[1])) + 1;
                    for (int s = 0; s <= steps; s++) {
                        double u = (double)s / steps;
                        int x = (int)(p0[0] + u * (p1[0] - p0[0])), y = (int)(p0[1] + u * (p1[1] - p0[1]));
                        double z = p0[2] + u * (p1[2] - p0[2]);
                        if (x < 0 || y < 0 || x >= W || y >= H)
                            continue;
                        size_t o = (size_t)y * W + x;
                        if (z >= zb[o] - 0.004 * (mx[0] - mn[0]))
                            for (int q = 0; q < 3; q++)
                                img[3 * o + q] = (unsigned char)(img[3 * o + q] * 0.55);
                    }
                }
                continue;
            }
            /* normal in world space, shading two-sided */
            const double *a0 = m->xyz + 3 * cn[0], *a1 = m->xyz + 3 * cn[1], *a2 = m->xyz + 3 * cn[nc - 1];
            double u[3] = {a1[0] - a0[0], a1[1] - a0[1], a1[2] - a0[2]}, w[3] = {a2[0] - a0[0], a2[1] - a0[1], a2[2] - a0[2]};
            double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
            double nl = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
            if (nl == 0)
                continue;
            double view_dir[3] = {v.r[6], v.r[7], v.r[8]};
            double sgn = (n[0] * view_dir[0] + n[1] * view_dir[1] + n[2] * view_dir[2]) >= 0 ? 1 : -1;
            double d = sgn * (n[0] * light[0] + n[1] * light[1] + n[2] * light[2]) / nl;
            double shade = 0.28 + 0.72 * (d > 0 ? d : 0);
            unsigned char col[3] = {(unsigned char)(225 * shade + 20), (unsigned char)(200 * shade + 20),
                                    (unsigned char)(170 * shade + 22)};
            for (int tri = 0; tri < nc - 2; tri++) {
                const double *p0 = P + 3 * cn[0], *p1 = P + 3 * cn[tri + 1], *p2 = P + 3 * cn[tri + 2];
                int x0 = (int)floor(fmin(p0[0], fmin(p1[0], p2[0]))), x1 = (int)ceil(fmax(p0[0], fmax(p1[0], p2[0])));
                int y0 = (int)floor(fmin(p0[1], fmin(p1[1], p2[1]))), y1 = (int)ceil(fmax(p0[1], fmax(p1[1], p2[1])));
                double den = (p1[1] - p2[1]) * (p0[0] - p2[0]) + (p2[0] - p1[0]) * (p0[1] - p2[1]);
                if (fabs(den) < 1e-12)
                    continue;
                for (int y = y0 < 0 ? 0 : y0; y <= y1 && y < H; y++)
                    for (int x = x0 < 0 ? 0 : x0; x <= x1 && x < W; x++) {
                        double l0 = ((p1[1] - p2[1]) * (x - p2[0]) + (p2[0] - p1[0]) * (y - p2[1])) / den;
                        double l1 = ((p2[1] - p0[1]) * (x - p2[0]) + (p0[0] - p2[0]) * (y - p2[1])) / den;
                        double l2 = 1 - l0 - l1;
                        if (l0 < 0 || l1 < 0 || l2 < 0)
                            continue;
                        float z = (float)(l0 * p0[2] + l1 * p1[2] + l2 * p2[2]);
                        size_t o = (size_t)y * W + x;
                        if (z > zb[o]) {
                            zb[o] = z;
                            memcpy(img + 3 * o, col, 3);
                        }
                    }
            }
        }
    /* 2x2 box filter down to the output size */
    int w = W / ss, h = H / ss;
    unsigned char *out = malloc((size_t)w * h * 3);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++)
            for (int q = 0; q < 3; q++) {
                int s = 0;
                for (int dy = 0; dy < ss; dy++)
                    for (int dx = 0; dx < ss; dx++)
                        s += img[3 * ((size_t)(y * ss + dy) * W + (x * ss + dx)) + q];
                out[3 * ((size_t)y * w + x) + q] = (unsigned char)(s / (ss * ss));
            }
    int ok = stbi_write_png(argv[2], w, h, 3, out, w * 3);
    free(out);
    free(img);
    free(zb);
    free(P);
    mc_loaded_free(&l);
    if (!ok) {
        fprintf(stderr, "render_mesh: cannot write %s\n", argv[2]);
        return 1;
    }
    printf("wrote %s (%dx%d)\n", argv[2], w, h);
    return 0;
}
