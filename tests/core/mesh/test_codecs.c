/* Codecs on real decks and generated meshes: identity and morphed round trips with
 * byte identity outside the coordinate fields, fresh writers read back, and
 * malformed inputs reported with their line. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>

#include "../../common.h"
#include "mc/templates.h"

static void format_real_fits_fields(void **state)
{
    (void)state;
    char t[40];
    assert_int_equal(mc_format_real(1234.5678, 8, 1, t), 8);
    assert_string_equal(t, "1234.568");
    mc_format_real(1e-10, 8, 1, t);
    assert_string_equal(t, "1.-10");
    mc_format_real(-0.5, 8, 1, t);
    assert_string_equal(t, "-.5");
    mc_format_real(2.0, 8, 1, t);
    assert_string_equal(t, "2.");
    mc_format_real(0.0, 16, 0, t);
    assert_string_equal(t, "0.");
    assert_int_equal(mc_format_real(NAN, 16, 0, t), 0);
    /* every double fits 16 characters with at least 11 significant digits, and reads back */
    unsigned long long s = 88172645463325252ULL;
    for (int i = 0; i < 20000; i++) {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        double v = ((double)(s % 2000000001ULL) - 1e9) * pow(10.0, (double)((int)(s >> 40) % 12 - 9));
        int n = mc_format_real(v, 16, i & 1, t);
        assert_true(n > 0 && n <= 16);
        double back;
        assert_true(mc_parse_nastran_real(t, (size_t)n, &back));
        assert_true(fabs(back - v) <= 1e-10 * fabs(v) + 1e-300);
        n = mc_format_real(v, 24, 0, t);
        assert_true(mc_parse_nastran_real(t, (size_t)n, &back) && back == v); /* 24 chars: exact */
    }
}

static void nastran_reals(void **state)
{
    (void)state;
    double v;
    assert_true(mc_parse_nastran_real("7.+7", 4, &v) && v == 7e7);
    assert_true(mc_parse_nastran_real(" 1.5-3 ", 7, &v) && v == 1.5e-3);
    assert_true(mc_parse_nastran_real("-.5", 3, &v) && v == -0.5);
    assert_true(mc_parse_nastran_real("2.D1", 4, &v) && v == 20);
    assert_true(mc_parse_nastran_real("1.E+2", 5, &v) && v == 100);
    assert_false(mc_parse_nastran_real("abc", 3, &v));
    assert_false(mc_parse_nastran_real("nan", 3, &v));
}

typedef struct deck_case {
    const char *file;
    mc_format fmt;
    size_t nodes, elems;
    double rel_tol; /* the narrowest coordinate field's precision */
} deck_case;

/* Reads text, checks identity patch, morphs every node, patches, reads the result back
 * and compares masks (byte identity outside coordinates) and coordinates. */
static void round_trip(const char *name, mc_format fmt, const char *text, size_t len, size_t nodes, size_t elems,
                       double rel_tol)
{
    mc_mesh m;
    memset(&m, 0, sizeof m);
    mc_deck d;
    mc_diag dg;
    memset(&dg, 0, sizeof dg);
    mc_status st = mc_deck_read(fmt, text, len, &m, &d, &dg);
    if (st)
        print_error("%s: %s line %lu: %s\n", name, mc_status_str(st), dg.line, dg.message);
    assert_int_equal(st, MC_OK);
    if (nodes)
        assert_int_equal(m.node_count, nodes);
    if (elems)
        assert_int_equal(m.elem_count, elems);
    mc_buf same = {0};
    assert_int_equal(mc_deck_patch(&d, &m, &same), MC_OK);
    assert_int_equal(same.len, len);
    assert_memory_equal(same.data, text, len);
    mc_buf_free(&same);
    /* a morph that moves every coordinate */
    double *want = malloc(3 * m.node_count * sizeof *want);
    for (size_t i = 0; i < m.node_count; i++) {
        double *x = m.xyz + 3 * i;
        x[0] = 1.0123 * x[0] + 0.25 * x[2] + 3.125;
        x[1] = 0.97 * x[1] - 1.5;
        x[2] = x[2] + 0.05 * x[0] + 0.3;
        memcpy(want + 3 * i, x, 3 * sizeof *x);
    }
    mc_buf out = {0};
    assert_int_equal(mc_deck_patch(&d, &m, &out), MC_OK);
    mc_mesh m2;
    memset(&m2, 0, sizeof m2);
    mc_deck d2;
    memset(&dg, 0, sizeof dg);
    st = mc_deck_read(fmt, out.data, out.len, &m2, &d2, &dg);
    if (st)
        print_error("%s morphed: %s line %lu: %s\n", name, mc_status_str(st), dg.line, dg.message);
    assert_int_equal(st, MC_OK);
    assert_int_equal(m2.node_count, m.node_count);
    assert_int_equal(m2.elem_count, m.elem_count);
    double worst = 0;
    for (size_t i = 0; i < 3 * m.node_count; i++) {
        double scale = fabs(want[i]) > 1 ? fabs(want[i]) : 1;
        double e = fabs(m2.xyz[i] - want[i]) / scale;
        if (e > worst)
            worst = e;
    }
    if (worst > rel_tol)
        print_error("%s: worst relative coordinate error %g over %g\n", name, worst, rel_tol);
    assert_true(worst <= rel_tol);
    size_t la, lb;
    char *ma = test_mask(&d, &la), *mb = test_mask(&d2, &lb);
    assert_int_equal(la, lb);
    assert_memory_equal(ma, mb, la);
    free(ma);
    free(mb);
    free(want);
    mc_buf_free(&out);
    mc_deck_free(&d);
    mc_deck_free(&d2);
    mc_mesh_free(&m);
    mc_mesh_free(&m2);
}

static void real_decks_round_trip(void **state)
{
    (void)state;
    /* tolerances: Nastran small field holds 8 characters (about 6 significant digits
     * for these coordinates); LS-DYNA's 16 characters hold 11 or more. */
    const deck_case cases[] = {
        {"meshes/lsdyna_car6_crash_lsopt.k", MC_FORMAT_LSDYNA, 1573, 1534, 1e-10},
        {"meshes/nastran_plate_pyNastran.bdf", MC_FORMAT_NASTRAN, 36, 25, 2e-6},
        {"meshes/nastran_bwb_geom_pyNastran.blk", MC_FORMAT_NASTRAN, 10135, 9236 + 136 + 52, 2e-5},
    };
    int ran = 0;
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char path[1024];
        snprintf(path, sizeof path, "%s/%s", MC_SHARED_DATA, cases[i].file);
        size_t len = 0;
        char *text = test_slurp(path, &len);
        if (!text) {
            print_message("skipping %s: not found\n", path);
            continue;
        }
        round_trip(cases[i].file, cases[i].fmt, text, len, cases[i].nodes, cases[i].elems, cases[i].rel_tol);
        ran++;
        free(text);
    }
    if (!ran)
        skip();
}

static void car6_deck_contents(void **state)
{
    (void)state;
    char path[1024];
    snprintf(path, sizeof path, "%s/meshes/lsdyna_car6_crash_lsopt.k", MC_SHARED_DATA);
    size_t len = 0;
    char *text = test_slurp(path, &len);
    if (!text)
        skip();
    mc_mesh m;
    memset(&m, 0, sizeof m);
    mc_diag dg;
    memset(&dg, 0, sizeof dg);
    assert_int_equal(mc_deck_read(MC_FORMAT_LSDYNA, text, len, &m, NULL, &dg), MC_OK);
    assert_int_equal(m.part_count, 8);
    assert_int_equal(m.set_count, 6); /* *SET_NODE_LIST in both cases of the keyword */
    size_t quads = 0, trias = 0;
    for (size_t e = 0; e < m.elem_count; e++) {
        quads += m.elem_type[e] == MC_ELEM_QUAD4;
        trias += m.elem_type[e] == MC_ELEM_TRIA3;
    }
    assert_int_equal(quads + trias, 1534);
    assert_true(quads > 0);
    mc_mesh_free(&m);
    free(text);
}

static void generated_decks_round_trip(void **state)
{
    (void)state;
    mc_sedan_params p;
    memset(&p, 0, sizeof p);
    p.target_nodes = 5000;
    mc_mesh s;
    memset(&s, 0, sizeof s);
    assert_int_equal(mc_template_sedan(&p, &s), MC_OK);
    const mc_format fmts[3] = {MC_FORMAT_LSDYNA, MC_FORMAT_NASTRAN, MC_FORMAT_ABAQUS};
    for (int f = 0; f < 3; f++) {
        mc_buf b = {0};
        assert_int_equal(mc_deck_write(fmts[f], &s, &b), MC_OK);
        mc_mesh r;
        memset(&r, 0, sizeof r);
        mc_diag dg;
        memset(&dg, 0, sizeof dg);
        mc_status st = mc_deck_read(fmts[f], b.data, b.len, &r, NULL, &dg);
        if (st)
            print_error("%s: line %lu: %s\n", mc_format_name(fmts[f]), dg.line, dg.message);
        assert_int_equal(st, MC_OK);
        assert_int_equal(r.node_count, s.node_count);
        assert_int_equal(r.elem_count, s.elem_count);
        for (size_t i = 0; i < 3 * s.node_count; i++)
            assert_true(fabs(r.xyz[i] - s.xyz[i]) <= 1e-9 * (1 + fabs(s.xyz[i])));
        for (size_t k = 0; k < s.set_count; k++) {
            long j = mc_mesh_find_set(&r, s.sets[k].name);
            if (j < 0)
                print_error("%s: node set %s lost\n", mc_format_name(fmts[f]), s.sets[k].name);
            assert_true(j >= 0);
            assert_int_equal(r.sets[j].count, s.sets[k].count);
        }
        size_t cs[MC_ELEM_TYPE_COUNT] = {0}, cr[MC_ELEM_TYPE_COUNT] = {0};
        for (size_t e = 0; e < s.elem_count; e++) {
            cs[s.elem_type[e]]++;
            cr[r.elem_type[e]]++;
        }
        assert_memory_equal(cs, cr, sizeof cs); /* Abaqus groups by part and type */
        /* and the written deck round-trips through the patcher too */
        round_trip(mc_format_name(fmts[f]), fmts[f], b.data, b.len, s.node_count, s.elem_count, 1e-10);
        mc_mesh_free(&r);
        mc_buf_free(&b);
    }
    mc_mesh_free(&s);
}

static void surfaces_round_trip(void **state)
{
    (void)state;
    mc_leaf_params lp;
    memset(&lp, 0, sizeof lp);
    lp.target_nodes = 3000;
    mc_mesh s;
    memset(&s, 0, sizeof s);
    assert_int_equal(mc_template_leaf(&lp, &s), MC_OK);
    mc_buf b = {0};
    assert_int_equal(mc_obj_write(&s, &b), MC_OK);
    mc_mesh r;
    memset(&r, 0, sizeof r);
    mc_diag dg;
    memset(&dg, 0, sizeof dg);
    assert_int_equal(mc_obj_read(b.data, b.len, &r, &dg), MC_OK);
    assert_int_equal(r.node_count, s.node_count);
    assert_memory_equal(r.xyz, s.xyz, 3 * s.node_count * sizeof(double)); /* shortest exact text */
    mc_mesh_free(&r);
    for (int binary = 0; binary < 2; binary++) {
        mc_buf_free(&b);
        assert_int_equal(mc_stl_write(&s, binary, &b), MC_OK);
        memset(&r, 0, sizeof r);
        assert_int_equal(mc_stl_read((const unsigned char *)b.data, b.len, &r, &dg), MC_OK);
        assert_int_equal(r.elem_count, s.elem_count);
        assert_true(r.node_count <= s.node_count); /* merged by bit pattern of float32 */
        mc_mesh_free(&r);
    }
    mc_buf_free(&b);
    mc_mesh_free(&s);
}

typedef struct bad_case {
    mc_format fmt;
    const char *text;
    unsigned long line; /* expected error line; 0 = not checked */
    const char *needle; /* expected in the message */
} bad_case;

static mc_status read_any(mc_format f, const char *t, size_t n, mc_mesh *m, mc_diag *d)
{
    if (f == MC_FORMAT_OBJ)
        return mc_obj_read(t, n, m, d);
    if (f == MC_FORMAT_STL)
        return mc_stl_read((const unsigned char *)t, n, m, d);
    return mc_deck_read(f, t, n, m, NULL, d);
}

static void malformed_inputs(void **state)
{
    (void)state;
    const bad_case cases[] = {
        {MC_FORMAT_LSDYNA, "*KEYWORD\n*NODE\n1,0,0,nan\n", 3, "coordinate"},
        {MC_FORMAT_LSDYNA, "*KEYWORD\n*NODE\n1,0,0,0\n1,1,1,1\n", 0, "duplicate node id 1"},
        {MC_FORMAT_LSDYNA, "*NODE\n1,0,0,0\n*ELEMENT_SHELL\n1,1,1,2,3,4\n", 0, "missing node"},
        {MC_FORMAT_LSDYNA, "*NODE\n       1     abc\n", 2, "coordinate"},
        {MC_FORMAT_LSDYNA, "just text\n", 1, "before the first keyword"},
        {MC_FORMAT_LSDYNA, "*KEYWORD\n*PART\n", 0, "no *NODE"},
        {MC_FORMAT_LSDYNA, "*KEYWORD\n\x01\x02\x00\x03", 0, "binary"},
        {MC_FORMAT_NASTRAN, "BEGIN BULK\nGRID,1,,abc,0.,0.\n", 2, "coordinate"},
        {MC_FORMAT_NASTRAN, "CQUAD4  1       1       1       2       3       4\n", 0, "no GRID"},
        {MC_FORMAT_NASTRAN, "GRID    1               0.      0.      0.\nCTRIA3  1       1       1       2\n", 2,
         "node id"},
        {MC_FORMAT_NASTRAN, "SOL 101\nCEND\nTITLE = x\n", 0, "BEGIN BULK"},
        {MC_FORMAT_ABAQUS, "*NODE\n1, 0, 0\n", 2, "fewer than three"},
        {MC_FORMAT_ABAQUS, "*NODE\n1,0,0,0\n2,1,0,0\n3,1,1,0\n*ELEMENT, TYPE=S4R\n1, 1, 2, 3\n", 6, "needs 4"},
        {MC_FORMAT_ABAQUS, "*ELEMENT\n1,2\n", 1, "TYPE"},
        {MC_FORMAT_OBJ, "v 1 2\n", 1, "three"},
        {MC_FORMAT_OBJ, "v 0 0 0\nv 1 0 0\nf 1 2 5\n", 3, "out of range"},
        {MC_FORMAT_OBJ, "v 0 0 inf\n", 1, "finite"},
        {MC_FORMAT_STL, "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0\n", 5, "three"},
        {MC_FORMAT_STL, "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n", 0, "truncated"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        const bad_case *c = &cases[i];
        size_t n = strlen(c->text);
        if (strstr(c->needle, "binary"))
            n = 14; /* includes the NUL byte */
        mc_mesh m;
        memset(&m, 0, sizeof m);
        mc_diag d;
        memset(&d, 0, sizeof d);
        mc_status st = read_any(c->fmt, c->text, n, &m, &d);
        if (st != MC_ERR_FORMAT || (c->line && d.line != c->line) || !strstr(d.message, c->needle))
            print_error("case %zu: status %s line %lu message \"%s\"\n", i, mc_status_str(st), d.line, d.message);
        assert_int_equal(st, MC_ERR_FORMAT);
        if (c->line)
            assert_int_equal(d.line, c->line);
        assert_non_null(strstr(d.message, c->needle));
        assert_int_equal(m.node_count, 0); /* nothing half-built is left */
        mc_mesh_free(&m);
    }
    /* binary STL whose triangle count does not match its size */
    unsigned char stl[84 + 50] = {0};
    stl[80] = 2;
    mc_mesh m;
    memset(&m, 0, sizeof m);
    mc_diag d;
    memset(&d, 0, sizeof d);
    assert_int_equal(mc_stl_read(stl, sizeof stl, &m, &d), MC_ERR_FORMAT);
    assert_non_null(strstr(d.message, "2 triangles"));
}

static void warnings_for_unread_things(void **state)
{
    (void)state;
    const char *k = "*KEYWORD\n*INCLUDE\nother.k\n*NODE\n1,0,0,0\n*UNKNOWN_CARD\n1,2,3\n*END\n";
    mc_mesh m;
    memset(&m, 0, sizeof m);
    mc_diag d;
    memset(&d, 0, sizeof d);
    assert_int_equal(mc_deck_read(MC_FORMAT_LSDYNA, k, strlen(k), &m, NULL, &d), MC_OK);
    assert_int_equal(d.warning_count, 1); /* the INCLUDE; unknown cards are kept silently */
    mc_mesh_free(&m);
    const char *n = "BEGIN BULK\nINCLUDE 'wing.bdf'\nGRID*   1               3               1.0             2.0\n*       3.0\n"
                    "ENDDATA\n";
    memset(&m, 0, sizeof m);
    memset(&d, 0, sizeof d);
    assert_int_equal(mc_deck_read(MC_FORMAT_NASTRAN, n, strlen(n), &m, NULL, &d), MC_OK);
    assert_int_equal(d.warning_count, 2); /* the INCLUDE and CP = 3 */
    assert_true(m.xyz[0] == 1.0 && m.xyz[1] == 2.0 && m.xyz[2] == 3.0);
    mc_mesh_free(&m);
}

static void keyword_variants(void **state)
{
    (void)state;
    /* fixed-column LS-DYNA with _THICKNESS, lower-case keywords, a parameter, a solid;
     * free-field Nastran with continuation; Abaqus with continued element lines */
    const char *k = "*keyword\n*PARAMETER\nRzz              2.5\n*node\n"
                    "       1             0.0             0.0             0.0\n"
                    "       2             1.0             0.0            &zz\n"
                    "       3             1.0             1.0             0.0\n"
                    "       4             0.0             1.0             0.0\n"
                    "       5             0.0             0.0             1.0\n"
                    "*ELEMENT_SHELL_THICKNESS\n       1       1       1       2       3       4\n"
                    "     1.0     1.0     1.0     1.0\n"
                    "*ELEMENT_SOLID\n       2       2       1       2       3       5       5       5       5       5\n"
                    "*SET_NODE_LIST_TITLE\nnose\n         1\n         1         2\n*END\n";
    mc_mesh m;
    memset(&m, 0, sizeof m);
    mc_diag d;
    memset(&d, 0, sizeof d);
    mc_deck dk;
    mc_status st = mc_deck_read(MC_FORMAT_LSDYNA, k, strlen(k), &m, &dk, &d);
    if (st)
        print_error("line %lu: %s\n", d.line, d.message);
    assert_int_equal(st, MC_OK);
    assert_int_equal(m.node_count, 5);
    assert_true(m.xyz[5] == 2.5);
    assert_int_equal(m.elem_count, 2);
    assert_int_equal(m.elem_type[0], MC_ELEM_QUAD4);
    assert_int_equal(m.elem_type[1], MC_ELEM_TETRA4);
    assert_int_equal(mc_mesh_find_set(&m, "nose"), 0);
    {
        /* a solid part is written with a solid section */
        mc_buf ab = {0};
        assert_int_equal(mc_deck_write(MC_FORMAT_ABAQUS, &m, &ab), MC_OK);
        assert_non_null(strstr(ab.data, "*SOLID SECTION, ELSET=part_2"));
        assert_non_null(strstr(ab.data, "*SHELL SECTION, ELSET=part_1"));
        mc_buf_free(&ab);
    }
    m.xyz[0] = 1234.56789012345; /* one fixed field rewritten in its 16 columns, all used */
    mc_buf o = {0};
    assert_int_equal(mc_deck_patch(&dk, &m, &o), MC_OK);
    assert_non_null(strstr(o.data, "       11234.56789012345             0.0"));
    mc_buf_free(&o);
    mc_deck_free(&dk);
    mc_mesh_free(&m);

    const char *n = "$ comment\nBEGIN BULK\nGRID,1,,0.,0.,0.\nGRID,2,,1.,0.,0.\nGRID,3,,1.,1.,0.\n"
                    "GRID    4               0.      1.\n"
                    "CHEXA,9,1,1,2,3,4,1,2,+\n+,3,4\nCQUAD4,10,5,1,2,3,4\nSET1,7,1,THRU,3\nENDDATA\nGRID,99,,0,0,0\n";
    memset(&m, 0, sizeof m);
    memset(&d, 0, sizeof d);
    st = mc_deck_read(MC_FORMAT_NASTRAN, n, strlen(n), &m, &dk, &d);
    if (st)
        print_error("line %lu: %s\n", d.line, d.message);
    assert_int_equal(st, MC_OK);
    assert_int_equal(m.node_count, 4); /* nothing after ENDDATA */
    assert_int_equal(m.elem_count, 2);
    assert_int_equal(m.elem_type[0], MC_ELEM_HEXA8);
    assert_int_equal(m.sets[0].count, 3);
    m.xyz[3 * 3 + 2] = 0.125; /* node 4's z was blank: the field is appended at column 41 */
    assert_int_equal(mc_deck_patch(&dk, &m, &o), MC_OK);
    assert_non_null(strstr(o.data, "GRID    4               0.      1.      .125\n"));
    mc_buf_free(&o);
    mc_deck_free(&dk);
    mc_mesh_free(&m);

    const char *a = "** comment\n*HEADING\nx\n*NODE, NSET=ALL\n1, 0., 0., 0.\n2, 1., 0., 0.\n3, 1., 1., 0.\n"
                    "4, 0., 1., 0.\n*ELEMENT, TYPE=S4R, ELSET=panel\n1, 1, 2,\n 3, 4\n*NSET, NSET=edge, GENERATE\n"
                    "1, 3, 2\n";
    memset(&m, 0, sizeof m);
    memset(&d, 0, sizeof d);
    st = mc_deck_read(MC_FORMAT_ABAQUS, a, strlen(a), &m, NULL, &d);
    if (st)
        print_error("line %lu: %s\n", d.line, d.message);
    assert_int_equal(st, MC_OK);
    assert_int_equal(m.elem_count, 1);
    assert_string_equal(m.parts[0].name, "panel");
    long e = mc_mesh_find_set(&m, "edge");
    assert_true(e >= 0);
    assert_int_equal(m.sets[e].count, 2);
    mc_mesh_free(&m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(format_real_fits_fields), cmocka_unit_test(nastran_reals),
        cmocka_unit_test(real_decks_round_trip),   cmocka_unit_test(car6_deck_contents),
        cmocka_unit_test(generated_decks_round_trip), cmocka_unit_test(surfaces_round_trip),
        cmocka_unit_test(malformed_inputs),        cmocka_unit_test(warnings_for_unread_things),
        cmocka_unit_test(keyword_variants),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
