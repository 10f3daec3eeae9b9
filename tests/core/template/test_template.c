/* Template analysis: PCA on analytic shapes, contours of shapes with known outlines,
 * feature codes on the sedan, lattice identity and partition of unity, bad input.
 * Tolerances: 1e-9 where the answer is exact up to rounding (symmetric meshes, Jacobi
 * converged to 1e-18 relative off-diagonal); one raster cell where a contour point
 * lies between mesh nodes. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mc/template.h"
#include "mc/templates.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* rotation matrix from yaw, pitch, roll */
static void rotation(double a, double b, double c, double R[3][3])
{
    double ca = cos(a), sa = sin(a), cb = cos(b), sb = sin(b), cc = cos(c), sc = sin(c);
    double Rz[3][3] = {{ca, -sa, 0}, {sa, ca, 0}, {0, 0, 1}}, Ry[3][3] = {{cb, 0, sb}, {0, 1, 0}, {-sb, 0, cb}},
           Rx[3][3] = {{1, 0, 0}, {0, cc, -sc}, {0, sc, cc}}, T[3][3];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            T[i][j] = 0;
            for (int k = 0; k < 3; k++)
                T[i][j] += Ry[i][k] * Rx[k][j];
        }
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            R[i][j] = 0;
            for (int k = 0; k < 3; k++)
                R[i][j] += Rz[i][k] * T[k][j];
        }
}

static void transform(mc_mesh *m, double R[3][3], const double t[3])
{
    for (size_t i = 0; i < m->node_count; i++) {
        double *x = m->xyz + 3 * i, y[3];
        for (int r = 0; r < 3; r++)
            y[r] = R[r][0] * x[0] + R[r][1] * x[1] + R[r][2] * x[2] + t[r];
        memcpy(x, y, sizeof y);
    }
}

/* a quad grid on the face of a box, n x n per face (k-th face dense when dense >= 0) */
static void box_surface(mc_mesh *m, double a, double b, double c, int n, int dense)
{
    double h[3] = {a / 2, b / 2, c / 2};
    int64_t eid = 1;
    for (int f = 0; f < 6; f++) {
        int ax = f / 2, sg = f % 2 ? 1 : -1, u = (ax + 1) % 3, v = (ax + 2) % 3;
        int nn = f == dense ? 4 * n : n;
        size_t base = m->node_count;
        for (int j = 0; j <= nn; j++)
            for (int i = 0; i <= nn; i++) {
                double p[3];
                p[ax] = sg * h[ax];
                p[u] = -h[u] + 2 * h[u] * i / nn;
                p[v] = -h[v] + 2 * h[v] * j / nn;
                mc_mesh_add_node(m, (int64_t)m->node_count + 1, p[0], p[1], p[2], NULL);
            }
        for (int j = 0; j < nn; j++)
            for (int i = 0; i < nn; i++) {
                int64_t q[4] = {(int64_t)(base + (size_t)j * (nn + 1) + i), (int64_t)(base + (size_t)j * (nn + 1) + i + 1),
                                (int64_t)(base + (size_t)(j + 1) * (nn + 1) + i + 1),
                                (int64_t)(base + (size_t)(j + 1) * (nn + 1) + i)};
                mc_mesh_add_elem(m, eid++, MC_ELEM_QUAD4, 1, q);
            }
    }
    mc_mesh_add_part(m, 1, "box");
}

static void check_axes(const mc_pca_frame *f, double R[3][3], const int order[3])
{
    for (int a = 0; a < 3; a++) {
        double d = 0;
        for (int k = 0; k < 3; k++)
            d += f->axis[a][k] * R[k][order[a]];
        if (fabs(fabs(d) - 1) > 1e-9)
            print_error("axis %d: |cos| = %.15f\n", a, fabs(d));
        assert_true(fabs(fabs(d) - 1) <= 1e-9);
    }
}

static void pca_box_and_area_weighting(void **state)
{
    (void)state;
    double R[3][3], t[3] = {100, -50, 7};
    rotation(0.7, -0.3, 0.45, R);
    for (int dense = -1; dense < 6; dense += 3) { /* uniform, and with one face 16 x denser */
        mc_mesh m;
        memset(&m, 0, sizeof m);
        box_surface(&m, 4, 2, 1, 6, dense);
        transform(&m, R, t);
        mc_pca_frame f;
        assert_int_equal(mc_pca_frame_compute(&m, &f), MC_OK);
        const int order[3] = {0, 1, 2};
        check_axes(&f, R, order);
        for (int k = 0; k < 3; k++)
            assert_true(fabs(f.centre[k] - t[k]) < 1e-9);
        assert_true(fabs(f.total_area - 2 * (4 * 2 + 4 * 1 + 2 * 1)) < 1e-9);
        assert_true(fabs(f.obb_max[0] - 2) < 1e-9 && fabs(f.obb_min[0] + 2) < 1e-9);
        mc_mesh_free(&m);
    }
}

static void pca_rotated_ellipsoid(void **state)
{
    (void)state;
    mc_mesh m;
    memset(&m, 0, sizeof m);
    const double ax[3] = {3, 1.2, 2};
    int nu = 64, nv = 32;
    /* a latitude-longitude mesh: symmetric under the three mirror planes */
    for (int j = 0; j <= nv; j++)
        for (int i = 0; i < nu; i++) {
            double th = M_PI * j / nv, ph = 2 * M_PI * i / nu;
            mc_mesh_add_node(&m, (int64_t)m.node_count + 1, ax[0] * sin(th) * cos(ph), ax[1] * sin(th) * sin(ph),
                             ax[2] * cos(th), NULL);
        }
    int64_t eid = 1;
    for (int j = 0; j < nv; j++)
        for (int i = 0; i < nu; i++) {
            int64_t a = j * nu + i, b = j * nu + (i + 1) % nu, c = (j + 1) * nu + (i + 1) % nu, d = (j + 1) * nu + i;
            int64_t q[4] = {a, b, c, d};
            mc_mesh_add_elem(&m, eid++, MC_ELEM_QUAD4, 1, q);
        }
    double R[3][3], t[3] = {0, 0, 0};
    rotation(-1.1, 0.4, 2.0, R);
    transform(&m, R, t);
    mc_pca_frame f;
    assert_int_equal(mc_pca_frame_compute(&m, &f), MC_OK);
    const int order[3] = {0, 2, 1}; /* 3 > 2 > 1.2 */
    check_axes(&f, R, order);
    assert_true(f.variance[0] > f.variance[1] && f.variance[1] > f.variance[2]);
    mc_mesh_free(&m);
}

static double poly_area(const mc_polygon *p)
{
    double a = 0;
    for (size_t i = 0; i < p->count; i++) {
        size_t j = (i + 1) % p->count;
        a += p->uv[2 * i] * p->uv[2 * j + 1] - p->uv[2 * j] * p->uv[2 * i + 1];
    }
    return 0.5 * a;
}

/* a flat plate in the x-z plane (y = y0) from a polygon fan, with an optional square hole */
static void plate_xz(mc_mesh *m, const double *xz, int n, double y0, int64_t part)
{
    size_t base = m->node_count;
    double cx = 0, cz = 0;
    for (int i = 0; i < n; i++) {
        cx += xz[2 * i] / n;
        cz += xz[2 * i + 1] / n;
        mc_mesh_add_node(m, (int64_t)m->node_count + 1, xz[2 * i], y0, xz[2 * i + 1], NULL);
    }
    mc_mesh_add_node(m, (int64_t)m->node_count + 1, cx, y0, cz, NULL);
    mc_mesh_add_part(m, part, NULL);
    for (int i = 0; i < n; i++) {
        int64_t t[3] = {(int64_t)(base + (size_t)i), (int64_t)(base + (size_t)(i + 1) % (size_t)n), (int64_t)(base + (size_t)n)};
        mc_mesh_add_elem(m, (int64_t)m->elem_count + 1, MC_ELEM_TRIA3, part, t);
    }
}

static mc_view side_view_of(const mc_mesh *m)
{
    mc_pca_frame f;
    assert_int_equal(mc_pca_frame_compute(m, &f), MC_OK);
    mc_view v;
    assert_int_equal(mc_view_choose(&f, MC_VIEW_SIDE, 2, &v), MC_OK);
    return v;
}

static void contour_of_a_rotated_prism(void **state)
{
    (void)state;
    /* hexagonal prism along y, rotated about y (in the side plane) by 20 deg */
    mc_mesh m;
    memset(&m, 0, sizeof m);
    double hex[12];
    for (int i = 0; i < 6; i++) {
        double a = M_PI / 3 * i + 20 * M_PI / 180;
        hex[2 * i] = 1000 * cos(a) * 1.6;
        hex[2 * i + 1] = 1000 * sin(a);
    }
    plate_xz(&m, hex, 6, -300, 1);
    plate_xz(&m, hex, 6, 300, 1);
    for (int i = 0; i < 6; i++) { /* side walls */
        int64_t q[4] = {i, (i + 1) % 6, 7 + (i + 1) % 6, 7 + i};
        mc_mesh_add_elem(&m, (int64_t)m.elem_count + 1, MC_ELEM_QUAD4, 1, q);
    }
    mc_view v = side_view_of(&m);
    mc_polygon c;
    size_t pieces;
    assert_int_equal(mc_contour_outer(&m, &v, NULL, &c, &pieces), MC_OK);
    assert_int_equal(pieces, 1);
    assert_true(poly_area(&c) > 0); /* counter-clockwise */
    /* area of the hexagon, exactly: every corner is a node */
    double A = 0;
    for (int i = 0; i < 6; i++) {
        int j = (i + 1) % 6;
        A += 0.5 * (hex[2 * i] * hex[2 * j + 1] - hex[2 * j] * hex[2 * i + 1]);
    }
    assert_true(fabs(poly_area(&c) - A) < 1e-9 * A);
    size_t corners = 0;
    for (size_t i = 0; i < c.count; i++)
        corners += c.node[i] >= 0;
    assert_true(corners >= 6);
    mc_polygon_free(&c);
    mc_mesh_free(&m);
}

static void contour_of_a_union_and_a_hole(void **state)
{
    (void)state;
    /* two overlapping rectangles (separate parts) make an L; a plate with a hole */
    mc_mesh m;
    memset(&m, 0, sizeof m);
    const double r1[8] = {0, 0, 2000, 0, 2000, 500, 0, 500}, r2[8] = {1500, 0, 2000, 0, 2000, 1500, 1500, 1500};
    plate_xz(&m, r1, 4, 0, 1);
    plate_xz(&m, r2, 4, 10, 2);
    mc_view v = side_view_of(&m);
    mc_contour_options o = {5.0, 0, 0};
    mc_polygon c;
    assert_int_equal(mc_contour_outer(&m, &v, &o, &c, NULL), MC_OK);
    double A = 2000 * 500 + 500 * 1000; /* the union: 1.5 m^2 */
    /* the L's inner corner is where two parts' edges cross, not a node: one cell of
     * error along the two edges that meet there */
    assert_true(fabs(poly_area(&c) - A) < 2 * 5.0 * 1500);
    mc_polygon_free(&c);
    mc_mesh_free(&m);

    /* a square frame: four trapezoids around a square hole; the outer contour ignores it */
    memset(&m, 0, sizeof m);
    const double outer[4][2] = {{0, 0}, {1000, 0}, {1000, 1000}, {0, 1000}}, inner[4][2] = {{300, 300}, {700, 300}, {700, 700}, {300, 700}};
    for (int i = 0; i < 4; i++)
        mc_mesh_add_node(&m, i + 1, outer[i][0], 0, outer[i][1], NULL);
    for (int i = 0; i < 4; i++)
        mc_mesh_add_node(&m, i + 5, inner[i][0], 0, inner[i][1], NULL);
    mc_mesh_add_part(&m, 1, "frame");
    for (int i = 0; i < 4; i++) {
        int64_t q[4] = {i, (i + 1) % 4, 4 + (i + 1) % 4, 4 + i};
        mc_mesh_add_elem(&m, i + 1, MC_ELEM_QUAD4, 1, q);
    }
    v = side_view_of(&m);
    assert_int_equal(mc_contour_outer(&m, &v, NULL, &c, NULL), MC_OK);
    assert_true(fabs(poly_area(&c) - 1e6) < 1e-6);
    /* and the corners are detected as features */
    mc_feature fe[16];
    size_t nf;
    assert_int_equal(mc_features_find(&m, &v, &c, 0, 0, fe, 16, &nf), MC_OK);
    assert_int_equal(nf, 4);
    for (size_t i = 0; i < nf; i++) {
        assert_false(fe[i].from_set);
        assert_true(fabs(fabs(fe[i].strength) - 90) < 5);
        assert_true(fe[i].node >= 0 && fe[i].node < 4);
    }
    mc_polygon_free(&c);
    mc_mesh_free(&m);
}

static void sedan_profile_and_codes(void **state)
{
    (void)state;
    mc_mesh m;
    memset(&m, 0, sizeof m);
    mc_sedan_params sp;
    memset(&sp, 0, sizeof sp);
    sp.open_arches = 1; /* the body's own profile: the generator's curve */
    assert_int_equal(mc_template_sedan(&sp, &m), MC_OK);
    mc_analyze_options o;
    memset(&o, 0, sizeof o);
    o.up_axis = -1;
    mc_template_profile p;
    assert_int_equal(mc_template_analyze(&m, &o, &p), MC_OK);
    assert_int_equal(p.pieces, 1);
    /* side view of a car in vehicle coordinates: u along x, v along z */
    assert_true(fabs(p.view.u[0] - 1) < 1e-9 && fabs(p.view.v[2] - 1) < 1e-9);
    size_t np;
    double codes[2 * MC_SEDAN_CODE_COUNT];
    assert_int_equal(mc_template_sedan_profile(NULL, 1.0, NULL, 0, &np, NULL), MC_OK);
    double *xz = malloc(2 * np * sizeof *xz);
    assert_int_equal(mc_template_sedan_profile(NULL, 1.0, xz, np, &np, codes), MC_OK);
    double L = 4700;
    /* Hausdorff distance both ways, against the generator's curve sampled every mm */
    double hmax = 0;
    for (int dir = 0; dir < 2; dir++) {
        size_t na = dir ? np : p.contour.count, nb = dir ? p.contour.count : np;
        for (size_t i = 0; i < na; i++) {
            double a[2];
            if (dir) {
                a[0] = xz[2 * i];
                a[1] = xz[2 * i + 1];
            } else {
                a[0] = p.contour.uv[2 * i] + p.view.origin[0];
                a[1] = p.contour.uv[2 * i + 1] + p.view.origin[2];
            }
            double best = INFINITY;
            for (size_t k = 0; k < nb; k++) {
                size_t k2 = (k + 1) % nb;
                double b0[2], b1[2];
                if (dir) {
                    b0[0] = p.contour.uv[2 * k] + p.view.origin[0];
                    b0[1] = p.contour.uv[2 * k + 1] + p.view.origin[2];
                    b1[0] = p.contour.uv[2 * k2] + p.view.origin[0];
                    b1[1] = p.contour.uv[2 * k2 + 1] + p.view.origin[2];
                } else {
                    b0[0] = xz[2 * k];
                    b0[1] = xz[2 * k + 1];
                    b1[0] = xz[2 * k2];
                    b1[1] = xz[2 * k2 + 1];
                }
                double dx = b1[0] - b0[0], dz = b1[1] - b0[1], l2 = dx * dx + dz * dz;
                double t = l2 > 0 ? ((a[0] - b0[0]) * dx + (a[1] - b0[1]) * dz) / l2 : 0;
                t = t < 0 ? 0 : t > 1 ? 1 : t;
                double d = hypot(a[0] - b0[0] - t * dx, a[1] - b0[1] - t * dz);
                if (d < best)
                    best = d;
            }
            if (best > hmax)
                hmax = best;
        }
    }
    print_message("sedan side contour: %zu points, Hausdorff %.3f mm (%.4f %% of length)\n", p.contour.count, hmax,
                  100 * hmax / L);
    assert_true(hmax <= 0.001 * L);
    /* every code, within 1 % of the length of its true place */
    assert_int_equal(p.feature_count, MC_SEDAN_CODE_COUNT);
    double worst = 0;
    for (int c = 0; c < MC_SEDAN_CODE_COUNT; c++) {
        const mc_feature *f = NULL;
        for (size_t i = 0; i < p.feature_count; i++)
            if (!strcmp(p.features[i].name, mc_sedan_codes[c]))
                f = &p.features[i];
        assert_non_null(f);
        double d = hypot(f->uv[0] + p.view.origin[0] - codes[2 * c], f->uv[1] + p.view.origin[2] - codes[2 * c + 1]);
        if (d > worst)
            worst = d;
        assert_true(d <= 0.01 * L);
    }
    print_message("feature codes: worst %.2f mm from the generator's points\n", worst);
    /* CB0 holds every node strictly inside */
    for (size_t i = 0; i < m.node_count; i++) {
        double s[3];
        mc_lattice_local(&p.cb0.lattice, m.xyz + 3 * i, s);
        for (int k = 0; k < 3; k++)
            assert_true(s[k] > 0 && s[k] < 1);
    }
    size_t total = 0;
    for (size_t k = 0; k < p.cb0.segment_count; k++)
        total += p.cb0.poly_per_segment[k];
    assert_int_equal(total, p.cb0.polygon.count);
    free(xz);
    mc_template_profile_free(&p);
    /* without its node sets the sedan's corners are detected */
    for (size_t s = 0; s < m.set_count; s++)
        snprintf(m.sets[s].name, sizeof m.sets[s].name, "set_%zu", s);
    assert_int_equal(mc_template_analyze(&m, &o, &p), MC_OK);
    assert_true(p.feature_count >= 8);
    assert_false(p.features[0].from_set);
    mc_template_profile_free(&p);
    mc_mesh_free(&m);
}

static void lattice_identity_and_partition(void **state)
{
    (void)state;
    double R[3][3];
    rotation(0.3, 0.2, -0.5, R);
    double axis[3][3];
    for (int a = 0; a < 3; a++)
        for (int k = 0; k < 3; k++)
            axis[a][k] = R[k][a];
    const double origin[3] = {-100, 40, 3}, size[3] = {4700, 1500, 1900};
    for (int b = 0; b < 2; b++) {
        mc_lattice L;
        assert_int_equal(mc_lattice_init(&L, 12, 6, 4, (mc_basis)b, origin, (const double(*)[3])axis, size), MC_OK);
        unsigned s = 12345;
        for (int t = 0; t < 2000; t++) {
            double u[3], p[3], q[3];
            for (int k = 0; k < 3; k++) {
                s = s * 1103515245u + 12345u;
                u[k] = (double)(s >> 8) / (double)(1u << 24) * 1.2 - 0.1; /* a little outside too */
            }
            for (int d = 0; d < 3; d++)
                p[d] = origin[d] + u[0] * size[0] * axis[0][d] + u[1] * size[1] * axis[1][d] + u[2] * size[2] * axis[2][d];
            mc_lattice_eval(&L, p, q);
            for (int d = 0; d < 3; d++)
                assert_true(fabs(q[d] - p[d]) <= 1e-9 * 4700);
            double w[12], sum = 0;
            mc_lattice_basis((mc_basis)b, 12, u[0] < 0 ? 0 : u[0] > 1 ? 1 : u[0], w);
            for (int i = 0; i < 12; i++) {
                assert_true(w[i] >= -1e-15);
                sum += w[i];
            }
            assert_true(fabs(sum - 1) < 1e-12);
        }
        /* moving one control point moves points near it, not far ones (B-spline) */
        if (b == MC_BASIS_BSPLINE) {
            L.ctrl[3 * ((2 * 6 + 3) * 12 + 0) + 0] += 50; /* i = 0, j = 3, k = 2 */
            double far[3], q[3];
            for (int d = 0; d < 3; d++)
                far[d] = origin[d] + 0.95 * size[0] * axis[0][d] + 0.5 * size[1] * axis[1][d] + 0.5 * size[2] * axis[2][d];
            mc_lattice_eval(&L, far, q);
            assert_true(fabs(q[0] - far[0]) < 1e-9);
        }
        mc_lattice_free(&L);
    }
    mc_lattice L;
    assert_int_equal(mc_lattice_init(&L, 1, 6, 2, MC_BASIS_BERNSTEIN, origin, (const double(*)[3])axis, size),
                     MC_ERR_INVALID_ARG);
}

static void bad_input(void **state)
{
    (void)state;
    mc_mesh m;
    memset(&m, 0, sizeof m);
    mc_pca_frame f;
    assert_int_equal(mc_pca_frame_compute(&m, &f), MC_ERR_INVALID_ARG); /* empty */
    for (int i = 0; i < 10; i++)
        mc_mesh_add_node(&m, i + 1, i, 2 * i, 3 * i, NULL); /* collinear */
    assert_int_equal(mc_pca_frame_compute(&m, &f), MC_ERR_NUMERIC);
    mc_mesh_free(&m);
    memset(&m, 0, sizeof m);
    const double sq[8] = {0, 0, 1, 0, 1, 1, 0, 1};
    plate_xz(&m, sq, 4, 0, 1);
    m.xyz[4] = NAN;
    assert_int_equal(mc_pca_frame_compute(&m, &f), MC_ERR_NUMERIC);
    mc_mesh_free(&m);
    /* coplanar: fine for the frame and the plan view; the side view of a plate lying in
     * the ground plane has no area */
    memset(&m, 0, sizeof m);
    for (int i = 0; i < 4; i++)
        mc_mesh_add_node(&m, i + 1, sq[2 * i] * 100, sq[2 * i + 1] * 50, 0, NULL);
    int64_t q[4] = {0, 1, 2, 3};
    mc_mesh_add_elem(&m, 1, MC_ELEM_QUAD4, 1, q);
    assert_int_equal(mc_pca_frame_compute(&m, &f), MC_OK);
    mc_view v;
    assert_int_equal(mc_view_choose(&f, MC_VIEW_SIDE, 2, &v), MC_OK);
    mc_polygon c;
    assert_int_equal(mc_contour_outer(&m, &v, NULL, &c, NULL), MC_ERR_NUMERIC);
    assert_int_equal(mc_view_choose(&f, MC_VIEW_PLAN, 2, &v), MC_OK);
    assert_int_equal(mc_contour_outer(&m, &v, NULL, &c, NULL), MC_OK);
    assert_true(fabs(fabs(poly_area(&c)) - 5000) < 1e-9);
    mc_polygon_free(&c);
    assert_int_equal(mc_view_choose(&f, MC_VIEW_SIDE, 3, &v), MC_ERR_INVALID_ARG);
    mc_mesh_free(&m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(pca_box_and_area_weighting), cmocka_unit_test(pca_rotated_ellipsoid),
        cmocka_unit_test(contour_of_a_rotated_prism), cmocka_unit_test(contour_of_a_union_and_a_hole),
        cmocka_unit_test(sedan_profile_and_codes),    cmocka_unit_test(lattice_identity_and_partition),
        cmocka_unit_test(bad_input),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
