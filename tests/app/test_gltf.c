/* glTF adapter: written models read back in metres, +Y up, one primitive per part;
 * bad bytes are errors, not crashes. The Khronos validator runs in cli.sh. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gltf.h"
#include "mc/templates.h"

static void sedan_round_trip(void **state)
{
    (void)state;
    mc_sedan_params p;
    memset(&p, 0, sizeof p);
    p.target_nodes = 5000;
    mc_mesh m;
    memset(&m, 0, sizeof m);
    assert_int_equal(mc_template_sedan(&p, &m), MC_OK);
    for (int binary = 0; binary < 2; binary++) {
        mc_gltf_write_options o;
        memset(&o, 0, sizeof o);
        o.binary = binary;
        o.up_axis = -1;
        o.extras_json = "{\"morphcam\":{\"template\":\"sedan\"}}";
        mc_buf b = {0};
        char msg[256] = "";
        assert_int_equal(mc_gltf_write(&m, &o, &b, msg, sizeof msg), MC_OK);
        if (binary)
            assert_memory_equal(b.data, "glTF", 4);
        else
            assert_non_null(strstr(b.data, "\"extras\""));
        mc_mesh r;
        memset(&r, 0, sizeof r);
        assert_int_equal(mc_gltf_read((const unsigned char *)b.data, b.len, "", &r, msg, sizeof msg), MC_OK);
        assert_int_equal(r.part_count, m.part_count);
        /* the feature codes come back as node sets, at the same places */
        assert_int_equal(r.set_count, m.set_count);
        for (size_t k = 0; k < m.set_count; k++) {
            long j = mc_mesh_find_set(&r, m.sets[k].name);
            assert_true(j >= 0);
            assert_int_equal(r.sets[j].count, m.sets[k].count);
            const double *a = m.xyz + 3 * m.sets[k].nodes[0], *b = r.xyz + 3 * r.sets[j].nodes[0];
            assert_true(fabs(b[0] - a[0] * 1e-3) < 1e-6 && fabs(b[1] - a[2] * 1e-3) < 1e-6);
        }
        double a0[3], a1[3], b0[3], b1[3];
        mc_mesh_bounds(&m, a0, a1);
        mc_mesh_bounds(&r, b0, b1);
        /* mm, Z up -> m, Y up: (x, y, z) -> (x, z, -y); float32 precision */
        assert_true(fabs(b0[0] - a0[0] * 1e-3) < 1e-6 && fabs(b1[0] - a1[0] * 1e-3) < 1e-6);
        assert_true(fabs(b1[1] - a1[2] * 1e-3) < 1e-6 && fabs(b0[2] + a1[1] * 1e-3) < 1e-6);
        mc_mesh_free(&r);
        mc_buf_free(&b);
    }
    mc_mesh_free(&m);
}

static void bad_bytes(void **state)
{
    (void)state;
    mc_mesh r;
    memset(&r, 0, sizeof r);
    char msg[256];
    const char *junk = "this is not glTF";
    assert_int_equal(mc_gltf_read((const unsigned char *)junk, strlen(junk), "", &r, msg, sizeof msg), MC_ERR_FORMAT);
    unsigned char glb[20] = {'g', 'l', 'T', 'F', 2, 0, 0, 0, 200, 0, 0, 0};
    assert_int_equal(mc_gltf_read(glb, sizeof glb, "", &r, msg, sizeof msg), MC_ERR_FORMAT);
    mc_mesh empty;
    memset(&empty, 0, sizeof empty);
    mc_buf b = {0};
    assert_int_equal(mc_gltf_write(&empty, NULL, &b, msg, sizeof msg), MC_ERR_INVALID_ARG);
    mc_gltf_write_options o;
    memset(&o, 0, sizeof o);
    o.extras_json = "{not json";
    mc_mesh m;
    memset(&m, 0, sizeof m);
    assert_int_equal(mc_template_leaf(NULL, &m), MC_OK);
    assert_int_equal(mc_gltf_write(&m, &o, &b, msg, sizeof msg), MC_ERR_FORMAT);
    mc_mesh_free(&m);
    mc_buf_free(&b);
}

static void truncated_glb(void **state)
{
    (void)state;
    mc_leaf_params lp;
    memset(&lp, 0, sizeof lp);
    lp.target_nodes = 300;
    mc_mesh m;
    memset(&m, 0, sizeof m);
    assert_int_equal(mc_template_leaf(&lp, &m), MC_OK);
    mc_gltf_write_options o;
    memset(&o, 0, sizeof o);
    o.binary = 1;
    o.up_axis = -1;
    mc_buf b = {0};
    char msg[256];
    assert_int_equal(mc_gltf_write(&m, &o, &b, msg, sizeof msg), MC_OK);
    /* every prefix is either an error or (the whole file) a mesh; never a crash */
    for (size_t n = 0; n <= b.len; n += (n < 200 ? 1 : 37)) {
        unsigned char *cut = malloc(n ? n : 1);
        memcpy(cut, b.data, n);
        mc_mesh r;
        memset(&r, 0, sizeof r);
        mc_status st = mc_gltf_read(cut, n, "", &r, msg, sizeof msg);
        assert_true(st == MC_ERR_FORMAT || (st == MC_OK && n == b.len));
        mc_mesh_free(&r);
        free(cut);
    }
    mc_mesh r;
    memset(&r, 0, sizeof r);
    assert_int_equal(mc_gltf_read((const unsigned char *)b.data, b.len, "", &r, msg, sizeof msg), MC_OK);
    assert_int_equal(r.elem_count, m.elem_count);
    mc_mesh_free(&r);
    mc_buf_free(&b);
    mc_mesh_free(&m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(sedan_round_trip), cmocka_unit_test(bad_bytes), cmocka_unit_test(truncated_glb)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
