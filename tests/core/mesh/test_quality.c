/* Element quality on elements with known answers. Tolerances: 1e-9 on exact
 * constructions (pure trigonometry, no accumulation). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <string.h>

#include "mc/quality.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static mc_elem_quality quad_q(const double p[4][3])
{
    mc_mesh m;
    memset(&m, 0, sizeof m);
    for (int i = 0; i < 4; i++)
        mc_mesh_add_node(&m, i + 1, p[i][0], p[i][1], p[i][2], NULL);
    int64_t c[4] = {0, 1, 2, 3};
    mc_mesh_add_elem(&m, 1, MC_ELEM_QUAD4, 1, c);
    mc_elem_quality q;
    assert_int_equal(mc_quality_elem(&m, 0, &q), MC_OK);
    mc_mesh_free(&m);
    return q;
}

static void unit_square(void **state)
{
    (void)state;
    const double p[4][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    mc_elem_quality q = quad_q(p);
    assert_true(fabs(q.aspect - 1) < 1e-9);
    assert_true(fabs(q.min_angle_deg - 90) < 1e-9 && fabs(q.max_angle_deg - 90) < 1e-9);
    assert_true(q.skew_deg < 1e-9 && q.warp_deg < 1e-9 && fabs(q.jacobian - 1) < 1e-9);
    assert_false(q.inverted);
}

static void rhombus_and_rectangle(void **state)
{
    (void)state;
    double c = cos(M_PI / 3), s = sin(M_PI / 3);
    const double r[4][3] = {{0, 0, 0}, {1, 0, 0}, {1 + c, s, 0}, {c, s, 0}};
    mc_elem_quality q = quad_q(r);
    assert_true(fabs(q.min_angle_deg - 60) < 1e-9 && fabs(q.max_angle_deg - 120) < 1e-9);
    assert_true(fabs(q.skew_deg - 30) < 1e-9); /* midlines of a 60-deg rhombus meet at 60 deg */
    const double b[4][3] = {{0, 0, 0}, {4, 0, 0}, {4, 1, 0}, {0, 1, 0}};
    q = quad_q(b);
    assert_true(fabs(q.aspect - 4) < 1e-9);
}

static void bowtie_is_inverted_and_warp_is_seen(void **state)
{
    (void)state;
    const double bt[4][3] = {{0, 0, 0}, {1, 1, 0}, {1, 0, 0}, {0, 1, 0}};
    assert_true(quad_q(bt).inverted);
    const double w[4][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0.2}, {0, 1, 0}};
    mc_elem_quality q = quad_q(w);
    assert_true(q.warp_deg > 5 && q.warp_deg < 30);
    assert_false(q.inverted);
}

static void summary_counts_errors(void **state)
{
    (void)state;
    mc_mesh m;
    memset(&m, 0, sizeof m);
    const double p[6][3] = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 0.01, 0}};
    for (int i = 0; i < 6; i++)
        mc_mesh_add_node(&m, i + 1, p[i][0], p[i][1], p[i][2], NULL);
    mc_mesh_add_part(&m, 1, "good");
    mc_mesh_add_part(&m, 2, "sliver");
    int64_t a[4] = {0, 1, 4, 3}, t[3] = {1, 2, 5};
    mc_mesh_add_elem(&m, 1, MC_ELEM_QUAD4, 1, a);
    mc_mesh_add_elem(&m, 2, MC_ELEM_TRIA3, 2, t);
    mc_quality_summary s[3];
    assert_int_equal(mc_quality_summarize(&m, NULL, s), MC_OK);
    assert_int_equal(s[0].count, 1);
    assert_int_equal(s[0].error + s[0].warn, 0);
    assert_int_equal(s[1].error, 1); /* a 0.01-high triangle: aspect 100 */
    assert_int_equal(s[2].count, 2);
    mc_mesh_free(&m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(unit_square), cmocka_unit_test(rhombus_and_rectangle),
                                       cmocka_unit_test(bowtie_is_inverted_and_warp_is_seen),
                                       cmocka_unit_test(summary_counts_errors)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
