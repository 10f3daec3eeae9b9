/* Truncation and corruption loop, run under AddressSanitizer: every codec is fed
 * prefixes and byte-flipped copies of real and generated files, each in an exact-size
 * allocation so a read past the end is caught. Any status is fine; a crash is not. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "../../common.h"
#include "mc/templates.h"

static void feed(mc_format f, const char *data, size_t n)
{
    char *b = malloc(n ? n : 1);
    memcpy(b, data, n);
    mc_mesh m;
    memset(&m, 0, sizeof m);
    mc_diag d;
    memset(&d, 0, sizeof d);
    mc_deck dk;
    mc_status st;
    if (f == MC_FORMAT_OBJ)
        st = mc_obj_read(b, n, &m, &d);
    else if (f == MC_FORMAT_STL)
        st = mc_stl_read((const unsigned char *)b, n, &m, &d);
    else {
        st = mc_deck_read(f, b, n, &m, &dk, &d);
        if (st == MC_OK) {
            mc_buf o = {0};
            assert_int_equal(mc_deck_patch(&dk, &m, &o), MC_OK);
            assert_int_equal(o.len, n);
            mc_buf_free(&o);
            mc_deck_free(&dk);
        }
    }
    assert_true(st == MC_OK || st == MC_ERR_FORMAT);
    mc_mesh_free(&m);
    free(b);
}

static void loop(mc_format f, const char *data, size_t n)
{
    size_t step = n < 4000 ? 1 : n / 1500;
    for (size_t k = 0; k <= n; k += step)
        feed(f, data, k);
    feed(f, data, n);
    /* byte flips */
    char *c = malloc(n);
    uint64_t s = 0x9e3779b97f4a7c15ULL;
    for (int t = 0; t < 300 && n; t++) {
        memcpy(c, data, n);
        for (int j = 0; j < 4; j++) {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            c[s % n] = (char)(s >> 32);
        }
        feed(f, c, n);
    }
    free(c);
}

static void generated_files(void **state)
{
    (void)state;
    mc_sedan_params p;
    memset(&p, 0, sizeof p);
    p.target_nodes = 5000;
    mc_mesh m;
    memset(&m, 0, sizeof m);
    assert_int_equal(mc_template_sedan(&p, &m), MC_OK);
    const mc_format decks[3] = {MC_FORMAT_LSDYNA, MC_FORMAT_NASTRAN, MC_FORMAT_ABAQUS};
    for (int i = 0; i < 3; i++) {
        mc_buf b = {0};
        assert_int_equal(mc_deck_write(decks[i], &m, &b), MC_OK);
        loop(decks[i], b.data, b.len);
        mc_buf_free(&b);
    }
    mc_buf b = {0};
    assert_int_equal(mc_obj_write(&m, &b), MC_OK);
    loop(MC_FORMAT_OBJ, b.data, b.len);
    for (int bin = 0; bin < 2; bin++) {
        mc_buf_free(&b);
        assert_int_equal(mc_stl_write(&m, bin, &b), MC_OK);
        loop(MC_FORMAT_STL, b.data, b.len);
    }
    mc_buf_free(&b);
    mc_mesh_free(&m);
}

static void real_files(void **state)
{
    (void)state;
    const struct {
        const char *file;
        mc_format f;
    } files[] = {{"meshes/lsdyna_car6_crash_lsopt.k", MC_FORMAT_LSDYNA},
                 {"meshes/nastran_plate_pyNastran.bdf", MC_FORMAT_NASTRAN},
                 {"meshes/nastran_bwb_geom_pyNastran.blk", MC_FORMAT_NASTRAN},
                 {"meshes/openscad_tutorial_car.stl", MC_FORMAT_STL},
                 {"meshes/lowpoly_sedan_dala00/car.obj", MC_FORMAT_OBJ}};
    int ran = 0;
    for (size_t i = 0; i < sizeof files / sizeof files[0]; i++) {
        char path[1024];
        snprintf(path, sizeof path, "%s/%s", MC_SHARED_DATA, files[i].file);
        size_t n = 0;
        char *t = test_slurp(path, &n);
        if (!t)
            continue;
        loop(files[i].f, t, n);
        free(t);
        ran++;
    }
    if (!ran)
        skip();
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(generated_files), cmocka_unit_test(real_files)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
