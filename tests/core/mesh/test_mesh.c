/* Mesh model: growth, parts, sets, id resolution and its errors. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <string.h>

#include "mc/mesh.h"

static void build_grid(mc_mesh *m, int n)
{
    for (int j = 0; j <= n; j++)
        for (int i = 0; i <= n; i++)
            assert_int_equal(mc_mesh_add_node(m, 1000 + j * (n + 1) + i, i, j, 0, NULL), MC_OK);
    int64_t eid = 1;
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++) {
            int64_t q[4] = {1000 + j * (n + 1) + i, 1000 + j * (n + 1) + i + 1, 1000 + (j + 1) * (n + 1) + i + 1,
                            1000 + (j + 1) * (n + 1) + i};
            assert_int_equal(mc_mesh_add_elem(m, eid++, MC_ELEM_QUAD4, 7, q), MC_OK);
        }
}

static void resolves_ids_to_indices(void **state)
{
    (void)state;
    mc_mesh m;
    memset(&m, 0, sizeof m);
    build_grid(&m, 30);
    mc_diag d;
    memset(&d, 0, sizeof d);
    assert_int_equal(mc_mesh_resolve(&m, 0, &d), MC_OK);
    assert_int_equal(m.node_count, 31 * 31);
    assert_int_equal(m.elem_count, 900);
    /* element 1 uses nodes 1000, 1001, 1032, 1031 -> indices 0, 1, 32, 31 */
    assert_int_equal(m.conn[0], 0);
    assert_int_equal(m.conn[2], 32);
    double mn[3], mx[3];
    assert_int_equal(mc_mesh_bounds(&m, mn, mx), MC_OK);
    assert_true(mx[0] == 30 && mx[1] == 30 && mn[0] == 0);
    mc_mesh c;
    assert_int_equal(mc_mesh_copy(&c, &m), MC_OK);
    assert_memory_equal(c.conn, m.conn, m.conn_count * sizeof *m.conn);
    mc_mesh_free(&c);
    mc_mesh_free(&m);
    mc_mesh_free(NULL);
}

static void reports_bad_references(void **state)
{
    (void)state;
    mc_mesh m;
    memset(&m, 0, sizeof m);
    build_grid(&m, 2);
    int64_t q[4] = {1000, 1001, 99999, 1003};
    mc_mesh_add_elem(&m, 77, MC_ELEM_QUAD4, 1, q);
    mc_diag d;
    memset(&d, 0, sizeof d);
    assert_int_equal(mc_mesh_resolve(&m, 0, &d), MC_ERR_FORMAT);
    assert_non_null(strstr(d.message, "99999"));
    assert_non_null(strstr(d.message, "77"));
    mc_mesh_free(&m);

    memset(&m, 0, sizeof m);
    mc_mesh_add_node(&m, 5, 0, 0, 0, NULL);
    mc_mesh_add_node(&m, 5, 1, 0, 0, NULL);
    memset(&d, 0, sizeof d);
    assert_int_equal(mc_mesh_resolve(&m, 0, &d), MC_ERR_FORMAT);
    assert_non_null(strstr(d.message, "duplicate node id 5"));
    mc_mesh_free(&m);

    memset(&m, 0, sizeof m);
    mc_mesh_add_node(&m, 1, NAN, 0, 0, NULL);
    memset(&d, 0, sizeof d);
    assert_int_equal(mc_mesh_resolve(&m, 0, &d), MC_ERR_FORMAT);
    assert_non_null(strstr(d.message, "non-finite"));
    mc_mesh_free(&m);
}

static void parts_and_sets(void **state)
{
    (void)state;
    mc_mesh m;
    memset(&m, 0, sizeof m);
    assert_int_equal(mc_mesh_add_part(&m, 3, NULL), MC_OK);
    assert_int_equal(mc_mesh_add_part(&m, 3, "hood"), MC_OK);
    assert_int_equal(m.part_count, 1);
    assert_string_equal(m.parts[0].name, "hood");
    size_t nodes[3] = {4, 5, 6};
    assert_int_equal(mc_mesh_add_set(&m, 1, "nose", nodes, 3), MC_OK);
    assert_int_equal(mc_mesh_find_set(&m, "nose"), 0);
    assert_int_equal(mc_mesh_find_set(&m, "tail"), -1);
    assert_int_equal(mc_mesh_add_elem(&m, 1, MC_ELEM_TYPE_COUNT, 1, (const int64_t *)nodes), MC_ERR_INVALID_ARG);
    mc_mesh_free(&m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(resolves_ids_to_indices), cmocka_unit_test(reports_bad_references),
                                       cmocka_unit_test(parts_and_sets)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
