/* Nastran bulk data reader and writer: GRID, CTRIA3/6, CQUAD4/8, CTETRA, CPENTA, CHEXA,
 * CBAR/CBEAM/CROD, property cards as parts, SET1 as node sets; small, large and free
 * field, continuation lines, INCLUDE reported. Depends on text.h and deck_internal.h. */
#include "deck_internal.h"
#include "diag.h"
#include "text.h"

#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef struct nfield {
    const char *p;
    size_t n;
    mc_coord_field where;
} nfield;

typedef struct ncard {
    char name[16];
    char set_name[MC_NAME_MAX]; /* from a "$ morphcam nset" comment just before the card */
    int large;
    unsigned long line;
    nfield *f;
    size_t count, cap;
} ncard;

static int push_field(ncard *c, const char *p, size_t n, mc_coord_field w)
{
    if (c->count == c->cap) {
        size_t cap = c->cap ? 2 * c->cap : 32;
        nfield *q = realloc(c->f, cap * sizeof *q);
        if (!q)
            return 0;
        c->f = q;
        c->cap = cap;
    }
    n = mc_trim(&p, n);
    nfield *f = &c->f[c->count++];
    f->p = p;
    f->n = n;
    f->where = w;
    return 1;
}

/* Data part of a line (before a '$' comment). */
static size_t data_len(const mc_line *ln)
{
    const char *d = memchr(ln->p, '$', ln->n);
    return d ? (size_t)(d - ln->p) : ln->n;
}

/* First field of a line (the name or continuation marker), trimmed. */
static void first_field(const mc_line *ln, size_t n, int free_fmt, const char **p, size_t *len)
{
    size_t end;
    if (free_fmt) {
        const char *c = memchr(ln->p, ',', n);
        end = c ? (size_t)(c - ln->p) : n;
    } else {
        end = 0;
        while (end < n && end < 8 && ln->p[end] != '\t')
            end++;
    }
    const char *s = ln->p;
    *len = mc_trim(&s, end);
    *p = s;
}

/* Appends a line's data fields to the card. */
static int add_line_fields(ncard *c, const mc_line *ln, size_t n, int free_fmt, int large)
{
    if (free_fmt) {
        size_t a = 0;
        int k = 0;
        while (a <= n) {
            size_t b = a;
            while (b < n && ln->p[b] != ',')
                b++;
            if (k >= 1 && k <= (large ? 4 : 8)) {
                const char *s = ln->p + a;
                size_t m = mc_trim(&s, b - a);
                mc_coord_field w = {ln->offset + (size_t)(s - ln->p), (uint32_t)m, (uint16_t)(large ? 16 : 8), 0, 0};
                if (!push_field(c, s, m, w))
                    return 0;
            }
            k++;
            if (b >= n)
                break;
            a = b + 1;
        }
        /* a free line with fewer fields still stands for all of them */
        for (; k <= (large ? 4 : 8); k++) {
            mc_coord_field w = {ln->offset + n, 0, (uint16_t)(large ? 16 : 8), 0, 0};
            if (!push_field(c, "", 0, w))
                return 0;
        }
        return 1;
    }
    if (memchr(ln->p, '\t', n)) {
        /* tabs advance to the next 8-column stop (as Nastran reads them); the tokens
         * are recorded as free tokens, one column short so a new value never spills */
        size_t col = 0, i = 0;
        int fieldw = large ? 16 : 8;
        const char *tp[12];
        size_t tn[12];
        int nf = 0;
        while (i < n && nf < 10) {
            size_t fstart = col;
            int idx = (int)(fstart < 8 ? 0 : 1 + (fstart - 8) / (size_t)fieldw);
            size_t tok = i;
            while (i < n && ln->p[i] != '\t' && col < (idx == 0 ? 8 : 8 + (size_t)idx * (size_t)fieldw)) {
                i++;
                col++;
            }
            if (idx >= 1 && idx <= (large ? 4 : 8) && idx > nf) {
                while (nf < idx - 1) { /* empty fields skipped by a tab */
                    tp[nf] = ln->p + tok;
                    tn[nf] = 0;
                    nf++;
                }
                tp[nf] = ln->p + tok;
                tn[nf] = i - tok;
                nf++;
            }
            if (i < n && ln->p[i] == '\t') {
                i++;
                col = (col / 8 + 1) * 8;
            }
        }
        for (int k = 0; k < (large ? 4 : 8); k++) {
            const char *s = k < nf ? tp[k] : ln->p + n;
            size_t m = k < nf ? tn[k] : 0;
            m = mc_trim(&s, m);
            mc_coord_field w = {ln->offset + (size_t)(s - ln->p), (uint32_t)m, (uint16_t)(fieldw - 1), 0, 0};
            if (!push_field(c, s, m, w))
                return 0;
        }
        return 1;
    }
    int fw = large ? 16 : 8, nfld = large ? 4 : 8;
    for (int k = 0; k < nfld; k++) {
        size_t col = 8 + (size_t)k * (size_t)fw;
        mc_coord_field w;
        memset(&w, 0, sizeof w);
        w.width = (uint16_t)fw;
        w.fixed = 1;
        const char *s = ln->p + (col < n ? col : n);
        size_t m = 0;
        if (col < n) {
            size_t end = col + (size_t)fw < n ? col + (size_t)fw : n;
            m = end - col;
            w.offset = ln->offset + col;
            w.length = (uint32_t)m;
        } else {
            w.offset = ln->offset + n;
            w.pad = (uint16_t)(col - n);
        }
        if (!push_field(c, s, m, w))
            return 0;
    }
    return 1;
}

typedef struct nreader {
    mc_mesh *m;
    mc_deck_rec rec;
    mc_diag *diag;
    int warned_cp;
    char pending_set_name[MC_NAME_MAX];
    size_t *ids;
    size_t id_count, id_cap;
} nreader;

static int field_int(const nfield *f, int64_t *v)
{
    if (!f->n) {
        *v = 0;
        return 1;
    }
    return mc_parse_int(f->p, f->n, v);
}

static int field_real(const nfield *f, double *v)
{
    if (!f->n) {
        *v = 0;
        return 1;
    }
    return mc_parse_nastran_real(f->p, f->n, v);
}

static mc_status bad(nreader *r, const ncard *c, const char *what)
{
    return mc_diag_fail(r->diag, MC_ERR_FORMAT, c->line, "%s card: cannot read %s", c->name, what);
}

static const struct {
    const char *name;
    mc_elem_type type, alt;
    int nodes, alt_nodes;
} elem_cards[] = {
    {"CTRIA3", MC_ELEM_TRIA3, MC_ELEM_TRIA3, 3, 3},   {"CTRIAR", MC_ELEM_TRIA3, MC_ELEM_TRIA3, 3, 3},
    {"CQUAD4", MC_ELEM_QUAD4, MC_ELEM_QUAD4, 4, 4},   {"CQUADR", MC_ELEM_QUAD4, MC_ELEM_QUAD4, 4, 4},
    {"CTRIA6", MC_ELEM_TRIA6, MC_ELEM_TRIA6, 6, 6},   {"CQUAD8", MC_ELEM_QUAD8, MC_ELEM_QUAD8, 8, 8},
    {"CTETRA", MC_ELEM_TETRA4, MC_ELEM_TETRA10, 4, 10}, {"CPENTA", MC_ELEM_PENTA6, MC_ELEM_PENTA6, 6, 6},
    {"CHEXA", MC_ELEM_HEXA8, MC_ELEM_HEXA20, 8, 20},  {"CBAR", MC_ELEM_BAR2, MC_ELEM_BAR2, 2, 2},
    {"CBEAM", MC_ELEM_BAR2, MC_ELEM_BAR2, 2, 2},      {"CROD", MC_ELEM_BAR2, MC_ELEM_BAR2, 2, 2},
};

static int is_property(const char *n)
{
    static const char *const props[] = {"PSHELL", "PSOLID", "PCOMP", "PCOMPG", "PBAR", "PBARL", "PBEAM",
                                        "PBEAML", "PROD", "PSHEAR"};
    for (size_t i = 0; i < sizeof props / sizeof props[0]; i++)
        if (strcmp(n, props[i]) == 0)
            return 1;
    return 0;
}

static mc_status card_done(nreader *r, ncard *c)
{
    if (!c->name[0])
        return MC_OK;
    mc_status st = MC_OK;
    if (strcmp(c->name, "GRID") == 0) {
        if (c->count < 5)
            return bad(r, c, "the coordinates");
        int64_t id, cp;
        double x[3];
        if (!c->f[0].n || !field_int(&c->f[0], &id) || id <= 0)
            return bad(r, c, "the grid id");
        if (!field_int(&c->f[1], &cp))
            return bad(r, c, "CP");
        for (int k = 0; k < 3; k++)
            if (!field_real(&c->f[2 + k], &x[k]))
                return bad(r, c, "a coordinate");
        if (cp != 0 && !r->warned_cp) {
            r->warned_cp = 1;
            mc_diag_warn(r->diag, c->line, "GRID %lld is given in coordinate system %lld: coordinates are used as given",
                         (long long)id, (long long)cp);
        }
        st = mc_mesh_add_node(r->m, id, x[0], x[1], x[2], NULL);
        if (!st) {
            mc_coord_field w[3] = {c->f[2].where, c->f[3].where, c->f[4].where};
            st = mc_deck_rec_node(&r->rec, w, x);
        }
        return st;
    }
    for (size_t t = 0; t < sizeof elem_cards / sizeof elem_cards[0]; t++) {
        if (strcmp(c->name, elem_cards[t].name) != 0)
            continue;
        int64_t v[22] = {0};
        size_t need = 2 + (size_t)elem_cards[t].nodes;
        if (c->count < need)
            return bad(r, c, "the element nodes");
        size_t have = c->count < 22 ? c->count : 22;
        for (size_t k = 0; k < have; k++)
            if (!field_int(&c->f[k], &v[k])) {
                if (k >= need)
                    break; /* CBAR orientation and such */
                return bad(r, c, "an element field");
            }
        mc_elem_type type = elem_cards[t].type;
        int nn = elem_cards[t].nodes;
        if (elem_cards[t].alt_nodes != nn) {
            int full = 1;
            for (int k = 0; k < elem_cards[t].alt_nodes; k++)
                if (2 + (size_t)k >= have || v[2 + k] == 0)
                    full = 0;
            if (full) {
                type = elem_cards[t].alt;
                nn = elem_cards[t].alt_nodes;
            }
        }
        if (v[0] <= 0)
            return bad(r, c, "the element id");
        for (int k = 0; k < nn; k++)
            if (v[2 + k] <= 0)
                return bad(r, c, "a node id");
        int64_t pid = v[1] ? v[1] : v[0]; /* Nastran: PID defaults to EID */
        st = mc_mesh_add_part(r->m, pid, NULL);
        return st ? st : mc_mesh_add_elem(r->m, v[0], type, pid, v + 2);
    }
    if (is_property(c->name)) {
        int64_t pid;
        if (c->count < 1 || !field_int(&c->f[0], &pid) || pid <= 0)
            return bad(r, c, "the property id");
        char nm[MC_NAME_MAX];
        snprintf(nm, sizeof nm, "%s_%lld", c->name, (long long)pid);
        for (char *p = nm; *p; p++)
            *p = (char)tolower((unsigned char)*p);
        long k = mc_mesh_find_part(r->m, pid);
        if (k >= 0 && !r->m->parts[k].name[0])
            memcpy(r->m->parts[k].name, nm, sizeof nm);
        return mc_mesh_add_part(r->m, pid, nm);
    }
    if (strcmp(c->name, "SET1") == 0) {
        int64_t sid;
        if (c->count < 1 || !field_int(&c->f[0], &sid))
            return bad(r, c, "the set id");
        r->id_count = 0;
        for (size_t k = 1; k < c->count; k++) {
            if (!c->f[k].n)
                continue;
            if (c->f[k].n == 4 && mc_starts_with_ci(c->f[k].p, 4, "THRU")) {
                int64_t a = r->id_count ? (int64_t)r->ids[r->id_count - 1] : 0, b;
                if (k + 1 >= c->count || !field_int(&c->f[k + 1], &b) || b < a || b - a > 100000000)
                    return bad(r, c, "a THRU range");
                for (int64_t g = a + 1; g <= b; g++) {
                    if (r->id_count == r->id_cap) {
                        size_t cap = r->id_cap ? 2 * r->id_cap : 256;
                        size_t *q = realloc(r->ids, cap * sizeof *q);
                        if (!q)
                            return MC_ERR_NOMEM;
                        r->ids = q;
                        r->id_cap = cap;
                    }
                    r->ids[r->id_count++] = (size_t)g;
                }
                k++;
                continue;
            }
            int64_t g;
            if (!field_int(&c->f[k], &g) || g <= 0) {
                if (mc_starts_with_ci(c->f[k].p, c->f[k].n, "SKIN"))
                    continue;
                return bad(r, c, "a grid id");
            }
            if (r->id_count == r->id_cap) {
                size_t cap = r->id_cap ? 2 * r->id_cap : 256;
                size_t *q = realloc(r->ids, cap * sizeof *q);
                if (!q)
                    return MC_ERR_NOMEM;
                r->ids = q;
                r->id_cap = cap;
            }
            r->ids[r->id_count++] = (size_t)g;
        }
        char nm[MC_NAME_MAX];
        if (c->set_name[0])
            memcpy(nm, c->set_name, sizeof nm);
        else
            snprintf(nm, sizeof nm, "set1_%lld", (long long)sid);
        return mc_mesh_add_set(r->m, sid, nm, r->ids, r->id_count);
    }
    return MC_OK;
}

mc_status mc_nastran_read(const char *text, size_t len, mc_mesh *out, mc_deck *deck, mc_diag *diag)
{
    nreader r;
    memset(&r, 0, sizeof r);
    r.m = out;
    r.diag = diag;
    mc_deck_rec_init(&r.rec, deck, MC_FORMAT_NASTRAN, text, len);
    out->frame.unit_m = 0;
    out->frame.up_axis = 2;
    if (memchr(text, 0, len))
        return mc_diag_fail(diag, MC_ERR_FORMAT, 0, "binary data in a Nastran deck");
    /* bulk data starts after BEGIN BULK; a file without one is all bulk data */
    size_t pos = 0, start = 0;
    unsigned long no = 0, start_no = 0;
    mc_line ln;
    int has_cend = 0;
    while (mc_next_line(text, len, &pos, &no, &ln)) {
        const char *s = ln.p;
        size_t n = mc_trim(&s, ln.n);
        if (mc_starts_with_ci(s, n, "CEND"))
            has_cend = 1;
        if (mc_starts_with_ci(s, n, "BEGIN") && n > 5 && (s[5] == ' ' || s[5] == '\t')) {
            const char *t = s + 5;
            size_t m = mc_trim(&t, n - 5);
            if (mc_starts_with_ci(t, m, "BULK") || mc_starts_with_ci(t, m, "SUPER")) {
                start = pos;
                start_no = no;
                break;
            }
        }
    }
    if (start == 0 && has_cend)
        return mc_diag_fail(diag, MC_ERR_FORMAT, no, "case control (CEND) without BEGIN BULK");
    pos = start;
    no = start_no;
    ncard c;
    memset(&c, 0, sizeof c);
    mc_status st = MC_OK;
    int cards = 0;
    while (st == MC_OK && mc_next_line(text, len, &pos, &no, &ln)) {
        const char *s = ln.p;
        size_t tn = mc_trim(&s, ln.n);
        if (!tn)
            continue;
        if (*s == '$') {
            /* our own writer names SET1 cards in a comment just before them */
            const char *tag = "$ morphcam nset ";
            if (tn > strlen(tag) && strncmp(s, tag, strlen(tag)) == 0) {
                size_t k = tn - strlen(tag);
                if (k >= MC_NAME_MAX)
                    k = MC_NAME_MAX - 1;
                memcpy(r.pending_set_name, s + strlen(tag), k);
                r.pending_set_name[k] = 0;
            }
            continue;
        }
        size_t n = data_len(&ln);
        int free_fmt = memchr(ln.p, ',', n) != NULL;
        const char *fp;
        size_t fl;
        first_field(&ln, n, free_fmt, &fp, &fl);
        int is_cont = fl == 0 || fp[0] == '+' || fp[0] == '*';
        if (!is_cont) {
            st = card_done(&r, &c);
            if (st)
                break;
            c.count = 0;
            c.line = ln.no;
            memcpy(c.set_name, r.pending_set_name, sizeof c.set_name);
            r.pending_set_name[0] = 0;
            if (mc_starts_with_ci(fp, fl, "ENDDATA")) {
                c.name[0] = 0;
                break;
            }
            if (mc_starts_with_ci(fp, fl, "INCLUDE")) {
                mc_diag_warn(diag, ln.no, "INCLUDE is not followed: %.*s", (int)(n > 72 ? 72 : n), ln.p);
                c.name[0] = 0;
                continue;
            }
            size_t k = 0;
            c.large = 0;
            for (size_t i = 0; i < fl && k + 1 < sizeof c.name; i++) {
                if (fp[i] == '*') {
                    c.large = 1;
                    break;
                }
                c.name[k++] = (char)toupper((unsigned char)fp[i]);
            }
            c.name[k] = 0;
            for (size_t i = 0; i < k; i++)
                if (!isalnum((unsigned char)c.name[i])) {
                    st = mc_diag_fail(diag, MC_ERR_FORMAT, ln.no, "not a bulk data card: \"%.*s\"",
                                      (int)(n > 40 ? 40 : n), ln.p);
                    break;
                }
            if (st)
                break;
            cards++;
            if (!add_line_fields(&c, &ln, n, free_fmt, c.large))
                st = MC_ERR_NOMEM;
        } else {
            if (!c.name[0] && cards == 0) {
                st = mc_diag_fail(diag, MC_ERR_FORMAT, ln.no, "continuation line without a card");
                break;
            }
            int large = fl && fp[0] == '*';
            if (c.name[0] && !add_line_fields(&c, &ln, n, free_fmt, large))
                st = MC_ERR_NOMEM;
        }
    }
    if (st == MC_OK)
        st = card_done(&r, &c);
    free(c.f);
    free(r.ids);
    if (st == MC_OK && out->node_count == 0)
        st = mc_diag_fail(diag, MC_ERR_FORMAT, no, "no GRID cards in the deck");
    if (st == MC_OK)
        st = mc_mesh_resolve(out, 1, diag);
    return st;
}

/* --- writer: bulk data with large-field GRID* for full precision --- */

static int put_field_real(mc_buf *o, double v, int w)
{
    char t[40];
    int n = mc_format_real(v, w, 1, t);
    return n > 0 && mc_buf_printf(o, "%*s", w, t);
}

mc_status mc_nastran_write(const mc_mesh *m, mc_buf *o)
{
    int ok = mc_buf_puts(o, "$ written by morphcam\nBEGIN BULK\n");
    ok = ok && mc_buf_puts(o, "MAT1           1 210000.              .3  7.85-9\n");
    for (size_t p = 0; p < m->part_count && ok; p++) {
        char tmp[MC_NAME_MAX + 16];
        int solid = 0;
        for (size_t e = 0; e < m->elem_count; e++)
            if (m->elem_part[e] == m->parts[p].id) {
                int t = m->elem_type[e];
                solid = t == MC_ELEM_TETRA4 || t == MC_ELEM_TETRA10 || t == MC_ELEM_PENTA6 || t == MC_ELEM_HEXA8 ||
                        t == MC_ELEM_HEXA20;
                break;
            }
        ok = mc_buf_printf(o, "$ part %s\n", mc_part_label(m, m->parts[p].id, tmp, sizeof tmp)) &&
             (solid ? mc_buf_printf(o, "PSOLID  %8lld       1\n", (long long)m->parts[p].id)
                    : mc_buf_printf(o, "PSHELL  %8lld       1      1.       1               1\n",
                                    (long long)m->parts[p].id));
    }
    for (size_t i = 0; i < m->node_count && ok; i++) {
        ok = mc_buf_printf(o, "GRID*   %16lld%16s", (long long)m->node_id[i], "") &&
             put_field_real(o, m->xyz[3 * i], 16) && put_field_real(o, m->xyz[3 * i + 1], 16) &&
             mc_buf_puts(o, "\n*       ") && put_field_real(o, m->xyz[3 * i + 2], 16) && mc_buf_puts(o, "\n");
    }
    static const char *const names[MC_ELEM_TYPE_COUNT] = {"CTRIA3", "CQUAD4", "CTRIA6", "CQUAD8", "CTETRA",
                                                          "CTETRA", "CPENTA", "CHEXA", "CHEXA", "CROD"};
    for (size_t e = 0; e < m->elem_count && ok; e++) {
        int t = m->elem_type[e];
        int nn = mc_elem_type_node_count((mc_elem_type)t);
        const int64_t *c = m->conn + m->elem_start[e];
        long long f[24];
        int nf = 0;
        f[nf++] = (long long)m->elem_id[e];
        f[nf++] = (long long)m->elem_part[e];
        for (int k = 0; k < nn; k++)
            f[nf++] = (long long)m->node_id[c[k]];
        ok = mc_buf_printf(o, "%-8s", names[t]);
        for (int k = 0; k < nf && ok; k++) {
            if (k > 0 && k % 8 == 0)
                ok = mc_buf_puts(o, "\n        ");
            ok = ok && mc_buf_printf(o, "%8lld", f[k]);
        }
        ok = ok && mc_buf_puts(o, "\n");
    }
    for (size_t s = 0; s < m->set_count && ok; s++) {
        const mc_node_set *ns = &m->sets[s];
        if (!ns->count)
            continue;
        ok = mc_buf_printf(o, "$ morphcam nset %s\nSET1    %8lld", ns->name, (long long)(ns->id ? ns->id : (int64_t)s + 1));
        for (size_t k = 0; k < ns->count && ok; k++) {
            if (k > 0 && (k + 1) % 8 == 0)
                ok = mc_buf_puts(o, "\n        ");
            ok = ok && mc_buf_printf(o, "%8lld", (long long)m->node_id[ns->nodes[k]]);
        }
        ok = ok && mc_buf_puts(o, "\n");
    }
    ok = ok && mc_buf_puts(o, "ENDDATA\n");
    return ok ? MC_OK : MC_ERR_NOMEM;
}
