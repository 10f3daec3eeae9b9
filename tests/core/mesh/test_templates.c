/* Built-in templates: size, parts, feature codes where the generator put them, and
 * element quality. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mc/quality.h"
#include "mc/templates.h"

static void sedan_default(void **state)
{
    (void)state;
    mc_mesh m;
    memset(&m, 0, sizeof m);
    assert_int_equal(mc_template_sedan(NULL, &m), MC_OK);
    assert_true(m.node_count > 90000 && m.node_count < 110000);
    assert_int_equal(m.part_count, 16); /* 12 body parts and 4 wheels */
    for (int w = 0; w < 4; w++)
        assert_true(!strncmp(m.parts[12 + w].name, "wheel_", 6));
    size_t quads = 0;
    for (size_t e = 0; e < m.elem_count; e++)
        quads += m.elem_type[e] == MC_ELEM_QUAD4;
    assert_true(quads > 0.99 * m.elem_count); /* quad-dominant */
    /* every code is a node set; its centroid in side view is the generator's point
     * (profile codes exactly, arch tops within one element) */
    double codes[2 * MC_SEDAN_CODE_COUNT];
    size_t n;
    assert_int_equal(mc_template_sedan_profile(NULL, 5, NULL, 0, &n, codes), MC_OK);
    for (int c = 0; c < MC_SEDAN_CODE_COUNT; c++) {
        long s = mc_mesh_find_set(&m, mc_sedan_codes[c]);
        assert_true(s >= 0);
        const mc_node_set *ns = &m.sets[s];
        assert_true(ns->count > 0);
        double x = 0, z = 0;
        for (size_t k = 0; k < ns->count; k++) {
            x += m.xyz[3 * ns->nodes[k]] / (double)ns->count;
            z += m.xyz[3 * ns->nodes[k] + 2] / (double)ns->count;
        }
        double d = hypot(x - codes[2 * c], z - codes[2 * c + 1]);
        if (d > 25)
            print_error("%s at (%.1f, %.1f), generator says (%.1f, %.1f)\n", mc_sedan_codes[c], x, z, codes[2 * c],
                        codes[2 * c + 1]);
        assert_true(d <= (c < 9 ? 1e-6 : 25.0));
    }
    /* the codes run nose to tail */
    for (int c = 2; c < 7; c++)
        assert_true(codes[2 * c] < codes[2 * (c + 1)]);
    /* quality at default density: nothing inverted or collapsed, and the CAE floor of
     * the Foundation issue on every element: aspect <= 5, corner angles >= 30 deg */
    mc_quality_summary *q = calloc(m.part_count + 1, sizeof *q);
    assert_int_equal(mc_quality_summarize(&m, NULL, q), MC_OK);
    const mc_quality_summary *all = &q[m.part_count];
    assert_int_equal(all->inverted, 0);
    assert_int_equal(all->collapsed, 0);
    assert_int_equal(all->error, 0);
    for (size_t p = 0; p < m.part_count; p++)
        if (q[p].max_aspect > 5 || q[p].min_angle_deg < 30)
            print_error("%s: aspect %.2f min angle %.1f\n", m.parts[p].name, q[p].max_aspect, q[p].min_angle_deg);
    assert_true(all->max_aspect <= 5);
    assert_true(all->min_angle_deg >= 30);
    print_message("sedan: %zu nodes, %zu elements, %zu past a warning limit, %zu past an error limit, worst aspect "
                  "%.2f, smallest angle %.1f deg\n",
                  m.node_count, m.elem_count, q[m.part_count].warn, q[m.part_count].error, q[m.part_count].max_aspect,
                  q[m.part_count].min_angle_deg);
    free(q);
    mc_mesh_free(&m);
}

static void sedan_density_and_bad_parameters(void **state)
{
    (void)state;
    size_t targets[2] = {5000, 400000};
    for (int i = 0; i < 2; i++) {
        mc_sedan_params p;
        memset(&p, 0, sizeof p);
        p.target_nodes = targets[i];
        mc_mesh m;
        memset(&m, 0, sizeof m);
        assert_int_equal(mc_template_sedan(&p, &m), MC_OK);
        assert_true(m.node_count > 0.85 * targets[i] && m.node_count < 1.15 * targets[i]);
        mc_mesh_free(&m);
    }
    mc_sedan_params p;
    memset(&p, 0, sizeof p);
    p.arch_radius_mm = 900; /* arches through the hood */
    mc_mesh m;
    memset(&m, 0, sizeof m);
    assert_int_equal(mc_template_sedan(&p, &m), MC_ERR_RANGE);
    memset(&p, 0, sizeof p);
    p.target_nodes = 10;
    assert_int_equal(mc_template_sedan(&p, &m), MC_ERR_RANGE);
    assert_int_equal(m.node_count, 0);
}

static void profile_is_closed_and_clockwise(void **state)
{
    (void)state;
    size_t n;
    assert_int_equal(mc_template_sedan_profile(NULL, 10, NULL, 0, &n, NULL), MC_OK);
    double *xz = malloc(2 * n * sizeof *xz);
    assert_int_equal(mc_template_sedan_profile(NULL, 10, xz, n, &n, NULL), MC_OK);
    double area = 0, xmin = 1e9, xmax = -1e9, zmax = -1e9;
    for (size_t i = 0; i < n; i++) {
        size_t j = (i + 1) % n;
        area += xz[2 * i] * xz[2 * j + 1] - xz[2 * j] * xz[2 * i + 1];
        if (xz[2 * i] < xmin) xmin = xz[2 * i];
        if (xz[2 * i] > xmax) xmax = xz[2 * i];
        if (xz[2 * i + 1] > zmax) zmax = xz[2 * i + 1];
    }
    assert_true(area < 0); /* clockwise in (x right, z up) */
    assert_true(fabs((xmax - xmin) - 4700) < 60 && zmax < 1421 && zmax > 1350);
    free(xz);
}

static void leaf(void **state)
{
    (void)state;
    mc_mesh m;
    memset(&m, 0, sizeof m);
    assert_int_equal(mc_template_leaf(NULL, &m), MC_OK);
    assert_true(m.node_count > 15000 && m.node_count < 25000);
    assert_true(mc_mesh_find_set(&m, "base") >= 0 && mc_mesh_find_set(&m, "tip") >= 0);
    mc_quality_summary q[2];
    assert_int_equal(mc_quality_summarize(&m, NULL, q), MC_OK);
    assert_int_equal(q[1].inverted + q[1].collapsed, 0);
    double mn[3], mx[3];
    mc_mesh_bounds(&m, mn, mx);
    assert_true(fabs(mx[0] - 120) < 1e-9 && mx[1] - mn[1] > 50 && mx[1] - mn[1] < 80);
    mc_mesh_free(&m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(sedan_default), cmocka_unit_test(sedan_density_and_bad_parameters),
                                       cmocka_unit_test(profile_is_closed_and_clockwise), cmocka_unit_test(leaf)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
