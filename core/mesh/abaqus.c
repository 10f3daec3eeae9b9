/* Abaqus input reader and writer: *NODE, *ELEMENT (TYPE=, ELSET= as the part), *NSET
 * (with GENERATE), *INCLUDE reported; comma-separated data lines with continuation.
 * Depends on text.h and deck_internal.h. */
#include "deck_internal.h"
#include "diag.h"
#include "text.h"

#include <ctype.h>
#include <stdlib.h>
#include <string.h>

/* Value of a keyword parameter ("TYPE=S4R") on a keyword line, copied upper-case. */
static int kw_param(const mc_line *ln, const char *key, char *out, size_t cap)
{
    size_t k = strlen(key);
    for (size_t i = 0; i + k < ln->n; i++) {
        if (ln->p[i] != ',')
            continue;
        size_t j = i + 1;
        while (j < ln->n && ln->p[j] == ' ')
            j++;
        if (!mc_starts_with_ci(ln->p + j, ln->n - j, key))
            continue;
        j += k;
        while (j < ln->n && ln->p[j] == ' ')
            j++;
        if (j >= ln->n || ln->p[j] != '=') {
            if (out && cap)
                out[0] = 0;
            if (j >= ln->n || ln->p[j] == ',')
                return 1; /* flag without a value, e.g. GENERATE */
            continue;
        }
        j++;
        while (j < ln->n && ln->p[j] == ' ')
            j++;
        size_t n = 0;
        while (j < ln->n && ln->p[j] != ',' && n + 1 < cap) {
            out[n++] = ln->p[j++];
        }
        while (n && out[n - 1] == ' ')
            n--;
        if (n >= 2 && out[0] == '"' && out[n - 1] == '"') {
            memmove(out, out + 1, n - 2);
            n -= 2;
        }
        out[n] = 0;
        return 1;
    }
    return 0;
}

static int elem_type_of(const char *t, mc_elem_type *out)
{
    static const struct {
        const char *prefix;
        mc_elem_type type;
    } table[] = {{"C3D10", MC_ELEM_TETRA10}, {"C3D20", MC_ELEM_HEXA20}, {"C3D4", MC_ELEM_TETRA4},
                 {"C3D6", MC_ELEM_PENTA6},   {"C3D8", MC_ELEM_HEXA8},    {"STRI65", MC_ELEM_TRIA6},
                 {"STRI3", MC_ELEM_TRIA3},   {"S3", MC_ELEM_TRIA3},      {"S4", MC_ELEM_QUAD4},
                 {"S8", MC_ELEM_QUAD8},      {"S6", MC_ELEM_TRIA6},      {"M3D3", MC_ELEM_TRIA3},
                 {"M3D4", MC_ELEM_QUAD4},    {"CPS3", MC_ELEM_TRIA3},    {"CPS4", MC_ELEM_QUAD4},
                 {"R3D3", MC_ELEM_TRIA3},    {"R3D4", MC_ELEM_QUAD4},    {"SC8", MC_ELEM_HEXA8},
                 {"SC6", MC_ELEM_PENTA6},    {"B31", MC_ELEM_BAR2},      {"T3D2", MC_ELEM_BAR2}};
    for (size_t i = 0; i < sizeof table / sizeof table[0]; i++)
        if (strncmp(t, table[i].prefix, strlen(table[i].prefix)) == 0) {
            *out = table[i].type;
            return 1;
        }
    return 0;
}

typedef enum akw { A_OTHER, A_NODE, A_ELEMENT, A_NSET } akw;

typedef struct token {
    const char *p;
    size_t n, off;
} token;

static int split_commas(const mc_line *ln, token *t, int cap)
{
    int k = 0;
    size_t a = 0;
    while (k < cap) {
        size_t b = a;
        while (b < ln->n && ln->p[b] != ',')
            b++;
        const char *s = ln->p + a;
        size_t n = mc_trim(&s, b - a);
        t[k].p = s;
        t[k].n = n;
        t[k].off = ln->offset + (size_t)(s - ln->p);
        k++;
        if (b >= ln->n)
            break;
        a = b + 1;
    }
    return k;
}

mc_status mc_abaqus_read(const char *text, size_t len, mc_mesh *out, mc_deck *deck, mc_diag *diag)
{
    mc_deck_rec rec;
    mc_deck_rec_init(&rec, deck, MC_FORMAT_ABAQUS, text, len);
    out->frame.unit_m = 0;
    out->frame.up_axis = 2;
    if (memchr(text, 0, len))
        return mc_diag_fail(diag, MC_ERR_FORMAT, 0, "binary data in an Abaqus input file");
    size_t pos = 0;
    unsigned long no = 0;
    mc_line ln;
    akw kind = A_OTHER;
    mc_elem_type etype = MC_ELEM_QUAD4;
    int64_t part = 0, next_part = 1;
    int generate = 0;
    char setname[MC_NAME_MAX];
    size_t *ids = NULL, nids = 0, cap = 0;
    int64_t pend[32];
    int npend = 0; /* element nodes carried over a continuation line */
    mc_status st = MC_OK;
    int saw_kw = 0;
#define PUSH_ID(x)                                                                                                     \
    do {                                                                                                               \
        if (nids == cap) {                                                                                             \
            size_t c2 = cap ? 2 * cap : 256;                                                                           \
            size_t *q = realloc(ids, c2 * sizeof *q);                                                                  \
            if (!q) {                                                                                                  \
                st = MC_ERR_NOMEM;                                                                                     \
                break;                                                                                                 \
            }                                                                                                          \
            ids = q;                                                                                                   \
            cap = c2;                                                                                                  \
        }                                                                                                              \
        ids[nids++] = (size_t)(x);                                                                                     \
    } while (0)
    while (st == MC_OK && mc_next_line(text, len, &pos, &no, &ln)) {
        if (ln.n >= 2 && ln.p[0] == '*' && ln.p[1] == '*')
            continue;
        const char *s = ln.p;
        if (!mc_trim(&s, ln.n))
            continue;
        if (ln.p[0] == '*') {
            if (kind == A_NSET) {
                st = mc_mesh_add_set(out, (int64_t)out->set_count + 1, setname, ids, nids);
                nids = 0;
                if (st)
                    break;
            }
            if (npend) {
                st = mc_diag_fail(diag, MC_ERR_FORMAT, ln.no, "element data ends with a continuation comma");
                break;
            }
            saw_kw = 1;
            kind = A_OTHER;
            if (mc_starts_with_ci(ln.p, ln.n, "*NODE") && (ln.n == 5 || ln.p[5] == ',' || ln.p[5] == ' ') &&
                !mc_starts_with_ci(ln.p, ln.n, "*NODE OUTPUT") && !mc_starts_with_ci(ln.p, ln.n, "*NODE PRINT")) {
                kind = A_NODE;
                char sys[16];
                if (kw_param(&ln, "SYSTEM", sys, sizeof sys) && toupper((unsigned char)sys[0]) != 'R')
                    mc_diag_warn(diag, ln.no, "*NODE SYSTEM=%s: coordinates are used as given", sys);
            } else if (mc_starts_with_ci(ln.p, ln.n, "*ELEMENT") &&
                       (ln.n == 8 || ln.p[8] == ',' || ln.p[8] == ' ') &&
                       !mc_starts_with_ci(ln.p, ln.n, "*ELEMENT OUTPUT")) {
                char t[32], es[MC_NAME_MAX];
                if (!kw_param(&ln, "TYPE", t, sizeof t)) {
                    st = mc_diag_fail(diag, MC_ERR_FORMAT, ln.no, "*ELEMENT without TYPE=");
                    break;
                }
                for (char *p = t; *p; p++)
                    *p = (char)toupper((unsigned char)*p);
                if (!elem_type_of(t, &etype)) {
                    mc_diag_warn(diag, ln.no, "element type %s is not read (kept in the deck)", t);
                    continue;
                }
                kind = A_ELEMENT;
                if (!kw_param(&ln, "ELSET", es, sizeof es))
                    snprintf(es, sizeof es, "%s", t);
                part = 0;
                for (size_t i = 0; i < out->part_count; i++)
                    if (strcmp(out->parts[i].name, es) == 0)
                        part = out->parts[i].id;
                if (!part) {
                    part = next_part++;
                    st = mc_mesh_add_part(out, part, es);
                }
            } else if (mc_starts_with_ci(ln.p, ln.n, "*NSET")) {
                if (!kw_param(&ln, "NSET", setname, sizeof setname)) {
                    st = mc_diag_fail(diag, MC_ERR_FORMAT, ln.no, "*NSET without NSET=");
                    break;
                }
                kind = A_NSET;
                generate = kw_param(&ln, "GENERATE", NULL, 0);
                if (kw_param(&ln, "ELSET", NULL, 0)) {
                    mc_diag_warn(diag, ln.no, "*NSET from an ELSET is not expanded");
                    kind = A_OTHER;
                }
            } else if (mc_starts_with_ci(ln.p, ln.n, "*INCLUDE")) {
                mc_diag_warn(diag, ln.no, "%.*s is not followed", (int)(ln.n > 120 ? 120 : ln.n), ln.p);
            } else if (mc_starts_with_ci(ln.p, ln.n, "*INSTANCE")) {
                mc_diag_warn(diag, ln.no, "*INSTANCE placements are not applied");
            }
            continue;
        }
        if (!saw_kw) {
            st = mc_diag_fail(diag, MC_ERR_FORMAT, ln.no, "data before the first keyword");
            break;
        }
        token t[40];
        int nt = split_commas(&ln, t, 40);
        if (kind == A_NODE) {
            int64_t id;
            double x[3] = {0, 0, 0};
            if (nt < 2 || !mc_parse_int(t[0].p, t[0].n, &id)) {
                st = mc_diag_fail(diag, MC_ERR_FORMAT, ln.no, "cannot read the node id");
                break;
            }
            mc_coord_field w[3];
            for (int k = 0; k < 3; k++) {
                memset(&w[k], 0, sizeof w[k]);
                w[k].width = 24;
                if (1 + k < nt && t[1 + k].n) {
                    if (!mc_parse_double(t[1 + k].p, t[1 + k].n, &x[k])) {
                        st = mc_diag_fail(diag, MC_ERR_FORMAT, ln.no, "node %lld: cannot read coordinate %d",
                                          (long long)id, k + 1);
                        break;
                    }
                    w[k].offset = t[1 + k].off;
                    w[k].length = (uint32_t)t[1 + k].n;
                } else if (1 + k < nt) {
                    w[k].offset = t[1 + k].off;
                } else {
                    st = mc_diag_fail(diag, MC_ERR_FORMAT, ln.no, "node %lld has fewer than three coordinates",
                                      (long long)id);
                    break;
                }
            }
            if (st)
                break;
            st = mc_mesh_add_node(out, id, x[0], x[1], x[2], NULL);
            if (!st)
                st = mc_deck_rec_node(&rec, w, x);
        } else if (kind == A_ELEMENT) {
            int trailing = ln.p[ln.n - 1] == ',' || (nt && t[nt - 1].n == 0);
            for (int k = 0; k < nt; k++) {
                if (!t[k].n)
                    continue;
                int64_t v;
                if (!mc_parse_int(t[k].p, t[k].n, &v) || npend >= 32) {
                    st = mc_diag_fail(diag, MC_ERR_FORMAT, ln.no, "cannot read an element field");
                    break;
                }
                pend[npend++] = v;
            }
            if (st)
                break;
            int need = 1 + mc_elem_type_node_count(etype);
            if (npend >= need || !trailing) {
                if (npend != need) {
                    st = mc_diag_fail(diag, MC_ERR_FORMAT, ln.no, "element %lld has %d nodes, %s needs %d",
                                      (long long)pend[0], npend - 1, mc_elem_type_name(etype), need - 1);
                    break;
                }
                st = mc_mesh_add_elem(out, pend[0], etype, part, pend + 1);
                npend = 0;
            }
        } else if (kind == A_NSET) {
            int64_t v[3] = {0, 0, 1};
            int k2 = 0;
            for (int k = 0; k < nt && st == MC_OK; k++) {
                if (!t[k].n)
                    continue;
                int64_t x;
                if (!mc_parse_int(t[k].p, t[k].n, &x)) {
                    mc_diag_warn(diag, ln.no, "set member %.*s is not a node id; skipped", (int)t[k].n, t[k].p);
                    continue;
                }
                if (generate) {
                    if (k2 < 3)
                        v[k2++] = x;
                } else {
                    PUSH_ID(x);
                }
            }
            if (generate && st == MC_OK) {
                if (v[2] <= 0 || v[1] < v[0] || (v[1] - v[0]) / v[2] > 100000000) {
                    st = mc_diag_fail(diag, MC_ERR_FORMAT, ln.no, "bad GENERATE range");
                    break;
                }
                for (int64_t x = v[0]; x <= v[1] && st == MC_OK; x += v[2])
                    PUSH_ID(x);
            }
        }
    }
    if (st == MC_OK && kind == A_NSET)
        st = mc_mesh_add_set(out, (int64_t)out->set_count + 1, setname, ids, nids);
    if (st == MC_OK && npend)
        st = mc_diag_fail(diag, MC_ERR_FORMAT, no, "element data ends with a continuation comma (truncated?)");
    free(ids);
#undef PUSH_ID
    if (st == MC_OK && out->node_count == 0)
        st = mc_diag_fail(diag, MC_ERR_FORMAT, no, "no *NODE data in the input file");
    if (st == MC_OK)
        st = mc_mesh_resolve(out, 1, diag);
    return st;
}

static const char *abaqus_type(int t)
{
    static const char *const n[MC_ELEM_TYPE_COUNT] = {"S3", "S4", "STRI65", "S8R", "C3D4",
                                                      "C3D10", "C3D6", "C3D8", "C3D20", "B31"};
    return (unsigned)t < MC_ELEM_TYPE_COUNT ? n[t] : "S4";
}

mc_status mc_abaqus_write(const mc_mesh *m, mc_buf *o)
{
    int ok = mc_buf_puts(o, "*HEADING\nwritten by morphcam\n*NODE\n");
    for (size_t i = 0; i < m->node_count && ok; i++) {
        char a[40], b[40], c[40];
        ok = mc_format_real(m->xyz[3 * i], 24, 0, a) > 0 && mc_format_real(m->xyz[3 * i + 1], 24, 0, b) > 0 &&
             mc_format_real(m->xyz[3 * i + 2], 24, 0, c) > 0 &&
             mc_buf_printf(o, "%lld, %s, %s, %s\n", (long long)m->node_id[i], a, b, c);
    }
    /* one *ELEMENT block per (part, type) */
    for (size_t p = 0; p < m->part_count && ok; p++) {
        for (int t = 0; t < MC_ELEM_TYPE_COUNT && ok; t++) {
            int any = 0;
            for (size_t e = 0; e < m->elem_count && ok; e++) {
                if (m->elem_part[e] != m->parts[p].id || m->elem_type[e] != t)
                    continue;
                if (!any) {
                    char tmp[MC_NAME_MAX + 16];
                    ok = mc_buf_printf(o, "*ELEMENT, TYPE=%s, ELSET=%s\n", abaqus_type(t),
                                       mc_part_label(m, m->parts[p].id, tmp, sizeof tmp));
                    any = 1;
                }
                const int64_t *c = m->conn + m->elem_start[e];
                int nn = mc_elem_type_node_count((mc_elem_type)t);
                ok = ok && mc_buf_printf(o, "%lld", (long long)m->elem_id[e]);
                for (int k = 0; k < nn && ok; k++)
                    ok = mc_buf_printf(o, ",%s%lld", (k > 0 && k % 15 == 0) ? "\n" : " ", (long long)m->node_id[c[k]]);
                ok = ok && mc_buf_puts(o, "\n");
            }
        }
        char tmp[MC_NAME_MAX + 16];
        const char *lbl = mc_part_label(m, m->parts[p].id, tmp, sizeof tmp);
        int solid = 0, any = 0;
        for (size_t e = 0; e < m->elem_count; e++)
            if (m->elem_part[e] == m->parts[p].id) {
                int t = m->elem_type[e];
                any = 1;
                solid = t == MC_ELEM_TETRA4 || t == MC_ELEM_TETRA10 || t == MC_ELEM_PENTA6 || t == MC_ELEM_HEXA8 ||
                        t == MC_ELEM_HEXA20;
                break;
            }
        if (any)
            ok = ok && (solid ? mc_buf_printf(o, "*SOLID SECTION, ELSET=%s, MATERIAL=STEEL\n", lbl)
                              : mc_buf_printf(o, "*SHELL SECTION, ELSET=%s, MATERIAL=STEEL\n1.0, 5\n", lbl));
    }
    for (size_t s = 0; s < m->set_count && ok; s++) {
        const mc_node_set *ns = &m->sets[s];
        ok = mc_buf_printf(o, "*NSET, NSET=%s\n", ns->name);
        for (size_t k = 0; k < ns->count && ok; k++)
            ok = mc_buf_printf(o, "%lld%s", (long long)m->node_id[ns->nodes[k]],
                               (k % 16 == 15 || k + 1 == ns->count) ? "\n" : ", ");
    }
    ok = ok && mc_buf_puts(o, "*MATERIAL, NAME=STEEL\n*ELASTIC\n210000., 0.3\n*DENSITY\n7.85e-09\n");
    return ok ? MC_OK : MC_ERR_NOMEM;
}
