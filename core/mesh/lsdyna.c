/* LS-DYNA keyword reader and writer: *NODE, *ELEMENT_SHELL (with _THICKNESS, _BETA,
 * _MCID, _OFFSET, _DOF), *ELEMENT_SOLID, *PART, *SET_NODE_LIST(_TITLE, _GENERATE),
 * *PARAMETER, *INCLUDE; fixed (standard, %, long) and comma-separated fields, keywords
 * in any case, as LS-DYNA itself reads them. Depends on text.h and deck_internal.h. */
#include "deck_internal.h"
#include "diag.h"
#include "text.h"

#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef struct field {
    const char *p;
    size_t n;      /* trimmed length */
    size_t off;    /* byte offset of the field start (fixed) / token start (free) in text */
    size_t span;   /* bytes the field occupies in the line (fixed: up to the width) */
    size_t pad;    /* fixed field starting past the line end */
    int present;
} field;

#define MAX_FIELDS 16

typedef struct card {
    field f[MAX_FIELDS];
    int count;
    int free_format;
} card;

/* Splits a data line into fields: comma-separated when it holds a comma (LS-DYNA's
 * free format), otherwise fixed columns of the given widths. */
static void split(const mc_line *ln, const int *widths, int nw, card *c)
{
    memset(c, 0, sizeof *c);
    if (memchr(ln->p, ',', ln->n)) {
        c->free_format = 1;
        size_t a = 0;
        while (c->count < MAX_FIELDS) {
            size_t b = a;
            while (b < ln->n && ln->p[b] != ',')
                b++;
            field *f = &c->f[c->count++];
            const char *s = ln->p + a;
            size_t n = mc_trim(&s, b - a);
            f->p = s;
            f->n = n;
            f->off = ln->offset + (size_t)(s - ln->p);
            f->span = n;
            f->present = n > 0;
            if (b >= ln->n)
                break;
            a = b + 1;
        }
        return;
    }
    size_t col = 0;
    for (int i = 0; i < nw && i < MAX_FIELDS; i++) {
        field *f = &c->f[c->count++];
        size_t w = (size_t)widths[i];
        f->off = ln->offset + (col < ln->n ? col : ln->n);
        f->pad = col > ln->n ? col - ln->n : 0;
        if (col < ln->n) {
            size_t end = col + w < ln->n ? col + w : ln->n;
            f->span = end - col;
            const char *s = ln->p + col;
            f->n = mc_trim(&s, end - col);
            f->p = s;
            f->present = f->n > 0;
        }
        col += w;
    }
}

typedef struct param {
    char name[40];
    double value;
} param;

typedef struct reader {
    const char *text;
    size_t len;
    mc_mesh *m;
    mc_deck_rec rec;
    mc_diag *diag;
    param *params;
    size_t param_count, param_cap;
    int long_format; /* *KEYWORD LONG=Y */
} reader;

static int lookup_param(reader *r, const char *p, size_t n, double *out)
{
    /* "&name" or "-&name" */
    int neg = 0;
    if (n && *p == '-') {
        neg = 1;
        p++;
        n--;
    }
    if (!n || *p != '&')
        return 0;
    p++;
    n--;
    for (size_t i = 0; i < r->param_count; i++)
        if (strlen(r->params[i].name) == n) {
            size_t k = 0;
            while (k < n && tolower((unsigned char)p[k]) == tolower((unsigned char)r->params[i].name[k]))
                k++;
            if (k == n) {
                *out = neg ? -r->params[i].value : r->params[i].value;
                return 1;
            }
        }
    return 0;
}

static int get_real(reader *r, const field *f, double *out)
{
    if (!f->present) {
        *out = 0.0;
        return 1;
    }
    if (mc_parse_double(f->p, f->n, out))
        return 1;
    return lookup_param(r, f->p, f->n, out);
}

static int get_int(reader *r, const field *f, int64_t *out)
{
    if (!f->present) {
        *out = 0;
        return 1;
    }
    if (mc_parse_int(f->p, f->n, out))
        return 1;
    double v;
    if ((mc_parse_double(f->p, f->n, &v) || lookup_param(r, f->p, f->n, &v)) && v == floor(v) &&
        fabs(v) < 9e18) {
        *out = (int64_t)v;
        return 1;
    }
    return 0;
}

typedef enum kw {
    KW_NONE,
    KW_OTHER,
    KW_NODE,
    KW_SHELL,
    KW_SOLID,
    KW_PART,
    KW_SET_NODE,
    KW_PARAMETER,
    KW_INCLUDE,
    KW_END
} kw;

typedef struct block {
    kw kind;
    int width_int, width_real; /* field widths for this keyword */
    int long_fmt;
    int shell_extra;           /* extra cards per shell element */
    int solid_extra;
    int title;                 /* _TITLE: a title card first */
    int generate;              /* *SET_NODE_LIST_GENERATE */
    int part_extra;
    int card_no;               /* data cards seen in this block */
    int64_t pending_elem;      /* two-card solids: element id waiting for its nodes */
    int64_t pending_pid;
    int64_t set_id;
    char set_name[MC_NAME_MAX];
    size_t set_start;          /* index in the scratch id list */
    int skip;                  /* extra cards still to skip for the current element */
    char part_title[MC_NAME_MAX];
    int part_phase;            /* 0 heading, 1 pid card, >1 extras */
} block;

static int has_opt(const char *kwname, const char *opt)
{
    /* options are the words after the keyword joined by '_' */
    size_t k = strlen(opt);
    const char *p = kwname;
    while ((p = strchr(p, '_')) != NULL) {
        p++;
        size_t i = 0;
        while (i < k && toupper((unsigned char)p[i]) == opt[i])
            i++;
        if (i == k && (p[k] == 0 || p[k] == '_' || p[k] == ' '))
            return 1;
    }
    return 0;
}

static void begin_block(reader *r, const mc_line *ln, block *b)
{
    memset(b, 0, sizeof *b);
    char name[96];
    size_t n = 0;
    /* keyword name: up to the first blank; a trailing '+', '-' or '%' picks the format */
    size_t i = 1;
    while (i < ln->n && ln->p[i] != ' ' && ln->p[i] != '\t' && n + 1 < sizeof name)
        name[n++] = (char)toupper((unsigned char)ln->p[i++]);
    name[n] = 0;
    char fmtc = 0;
    if (n && (name[n - 1] == '+' || name[n - 1] == '-' || name[n - 1] == '%')) {
        fmtc = name[n - 1];
        name[--n] = 0;
    }
    for (size_t j = i; j < ln->n; j++)
        if (ln->p[j] == '+' || ln->p[j] == '-' || ln->p[j] == '%') {
            fmtc = ln->p[j];
            break;
        }
    b->long_fmt = fmtc == '+' || (r->long_format && fmtc != '-' && fmtc != '%');
    b->width_int = b->long_fmt ? 20 : (fmtc == '%' ? 10 : 8);
    b->width_real = b->long_fmt ? 20 : 16;
    if (strcmp(name, "NODE") == 0) {
        b->kind = KW_NODE;
    } else if (strncmp(name, "ELEMENT_SHELL", 13) == 0 && (name[13] == 0 || name[13] == '_')) {
        b->kind = KW_SHELL;
        if (has_opt(name, "COMPOSITE") || has_opt(name, "SHL4") || has_opt(name, "NURBS")) {
            b->kind = KW_OTHER;
            mc_diag_warn(r->diag, ln->no, "*%s is not read (its elements are kept in the deck)", name);
        }
        b->shell_extra = (has_opt(name, "THICKNESS") || has_opt(name, "BETA") || has_opt(name, "MCID")) +
                         has_opt(name, "OFFSET") + has_opt(name, "DOF");
    } else if (strncmp(name, "ELEMENT_SOLID", 13) == 0 && (name[13] == 0 || name[13] == '_')) {
        b->kind = KW_SOLID;
        if (has_opt(name, "TET4TOTET10") || has_opt(name, "H8TOH20") || has_opt(name, "T4TOT10")) {
            b->kind = KW_OTHER;
            mc_diag_warn(r->diag, ln->no, "*%s is not read (its elements are kept in the deck)", name);
        }
        b->solid_extra = 2 * has_opt(name, "ORTHO") + has_opt(name, "DOF");
    } else if (strncmp(name, "PART", 4) == 0 && (name[4] == 0 || name[4] == '_')) {
        b->kind = KW_PART;
        b->part_extra = 3 * has_opt(name, "INERTIA") + has_opt(name, "CONTACT") + has_opt(name, "ATTACHMENT");
        if (has_opt(name, "COMPOSITE") || has_opt(name, "MOVE") || has_opt(name, "DUPLICATE") ||
            has_opt(name, "MODES") || has_opt(name, "SENSOR") || has_opt(name, "AVERAGED") ||
            has_opt(name, "STACKED")) {
            b->kind = KW_OTHER;
        }
    } else if (strncmp(name, "SET_NODE", 8) == 0 && (name[8] == 0 || name[8] == '_')) {
        b->kind = KW_SET_NODE;
        b->title = has_opt(name, "TITLE");
        b->generate = has_opt(name, "GENERATE");
        if (has_opt(name, "ADD") || has_opt(name, "INTERSECT") || has_opt(name, "GENERAL") ||
            has_opt(name, "COLUMN"))
            b->kind = KW_OTHER;
    } else if (strcmp(name, "PARAMETER") == 0) {
        b->kind = KW_PARAMETER;
    } else if (strncmp(name, "INCLUDE", 7) == 0) {
        b->kind = KW_INCLUDE;
    } else if (strcmp(name, "KEYWORD") == 0) {
        b->kind = KW_OTHER;
        for (size_t j = i; j + 6 <= ln->n; j++)
            if (mc_starts_with_ci(ln->p + j, ln->n - j, "LONG=Y"))
                r->long_format = 1;
    } else if (strcmp(name, "END") == 0) {
        b->kind = KW_END;
    } else {
        b->kind = KW_OTHER;
    }
}

static mc_status fail_field(reader *r, const mc_line *ln, const char *what)
{
    return mc_diag_fail(r->diag, MC_ERR_FORMAT, ln->no, "cannot read %s in \"%.*s\"", what,
                        (int)(ln->n > 80 ? 80 : ln->n), ln->p);
}

static mc_status node_card(reader *r, const mc_line *ln, block *b)
{
    int w[6] = {b->width_int, b->width_real, b->width_real, b->width_real, b->width_int, b->width_int};
    card c;
    split(ln, w, 6, &c);
    int64_t id;
    double x[3];
    if (!c.f[0].present || !get_int(r, &c.f[0], &id))
        return fail_field(r, ln, "the node id");
    for (int k = 0; k < 3; k++)
        if (!get_real(r, &c.f[1 + k], &x[k]))
            return fail_field(r, ln, "a node coordinate");
    mc_status st = mc_mesh_add_node(r->m, id, x[0], x[1], x[2], NULL);
    if (st)
        return st;
    mc_coord_field cf[3];
    for (int k = 0; k < 3; k++) {
        const field *f = &c.f[1 + k];
        cf[k].width = (uint16_t)b->width_real;
        if (c.free_format) {
            cf[k].offset = f->off;
            cf[k].length = (uint32_t)f->span;
            cf[k].fixed = 0;
            cf[k].pad = 0;
            if (k >= c.count) { /* field missing after the last comma: append ",v" */
                cf[k].offset = ln->offset + ln->n;
                cf[k].length = 0;
            }
        } else {
            cf[k].offset = f->off;
            cf[k].length = (uint32_t)f->span;
            cf[k].fixed = 1;
            cf[k].pad = (uint16_t)f->pad;
        }
    }
    if (c.free_format && c.count < 4)
        return mc_diag_fail(r->diag, MC_ERR_FORMAT, ln->no, "node %lld: free-format card with fewer than 3 coordinates",
                            (long long)id);
    return mc_deck_rec_node(&r->rec, cf, x);
}

static mc_status shell_card(reader *r, const mc_line *ln, block *b)
{
    if (b->skip) {
        b->skip--;
        return MC_OK;
    }
    int w[10];
    for (int i = 0; i < 10; i++)
        w[i] = b->width_int;
    card c;
    split(ln, w, 10, &c);
    int64_t v[10] = {0};
    for (int i = 0; i < 10; i++)
        if (i < c.count && !get_int(r, &c.f[i], &v[i]))
            return fail_field(r, ln, "an element field");
    if (!c.f[0].present || !c.f[2].present || !c.f[3].present || !c.f[4].present)
        return mc_diag_fail(r->diag, MC_ERR_FORMAT, ln->no, "shell element card needs eid, pid and 3 or 4 nodes");
    b->skip = b->shell_extra;
    int64_t nodes[8];
    mc_elem_type t;
    int all8 = 1;
    for (int i = 2; i < 10; i++)
        if (v[i] == 0)
            all8 = 0;
    if (all8) {
        t = MC_ELEM_QUAD8;
        memcpy(nodes, v + 2, 8 * sizeof *nodes);
    } else if (v[5] == 0 || v[5] == v[4]) {
        t = MC_ELEM_TRIA3;
        memcpy(nodes, v + 2, 3 * sizeof *nodes);
    } else {
        t = MC_ELEM_QUAD4;
        memcpy(nodes, v + 2, 4 * sizeof *nodes);
    }
    mc_status st = mc_mesh_add_part(r->m, v[1], NULL);
    return st ? st : mc_mesh_add_elem(r->m, v[0], t, v[1], nodes);
}

static mc_status solid_nodes(reader *r, int64_t eid, int64_t pid, const int64_t *n8)
{
    mc_elem_type t;
    int64_t nodes[8];
    if (n8[3] == n8[4] && n8[4] == n8[5] && n8[5] == n8[6] && n8[6] == n8[7]) {
        t = MC_ELEM_TETRA4;
        memcpy(nodes, n8, 4 * sizeof *nodes);
    } else if (n8[4] == n8[5] && n8[6] == n8[7]) {
        t = MC_ELEM_PENTA6;
        /* LS-DYNA's wedge n1 n2 n3 n4 n5(=n6) n6 ... : triangles (1,2,5) and (4,3,8) */
        nodes[0] = n8[0];
        nodes[1] = n8[1];
        nodes[2] = n8[4];
        nodes[3] = n8[3];
        nodes[4] = n8[2];
        nodes[5] = n8[6];
    } else {
        t = MC_ELEM_HEXA8;
        memcpy(nodes, n8, 8 * sizeof *nodes);
    }
    mc_status st = mc_mesh_add_part(r->m, pid, NULL);
    return st ? st : mc_mesh_add_elem(r->m, eid, t, pid, nodes);
}

static mc_status solid_card(reader *r, const mc_line *ln, block *b)
{
    if (b->skip) {
        b->skip--;
        return MC_OK;
    }
    int w[10];
    for (int i = 0; i < 10; i++)
        w[i] = b->width_int;
    card c;
    split(ln, w, 10, &c);
    int64_t v[10] = {0};
    int present = 0;
    for (int i = 0; i < c.count && i < 10; i++) {
        if (!get_int(r, &c.f[i], &v[i]))
            return fail_field(r, ln, "an element field");
        present += c.f[i].present;
    }
    if (b->pending_elem) {
        /* second card of the two-card format: up to 10 nodes */
        int64_t eid = b->pending_elem;
        b->pending_elem = 0;
        b->skip = b->solid_extra;
        return solid_nodes(r, eid, b->pending_pid, v);
    }
    if (present <= 2 || b->long_fmt) {
        b->pending_elem = v[0];
        b->pending_pid = v[1];
        if (!v[0])
            return fail_field(r, ln, "the element id");
        return MC_OK;
    }
    b->skip = b->solid_extra;
    if (!v[0] || !v[2] || !v[3] || !v[4] || !v[5])
        return mc_diag_fail(r->diag, MC_ERR_FORMAT, ln->no, "solid element card needs eid, pid and at least 4 nodes");
    for (int i = 6; i < 10; i++)
        if (!v[i])
            v[i] = v[5];
    return solid_nodes(r, v[0], v[1], v + 2);
}

static mc_status part_card(reader *r, const mc_line *ln, block *b)
{
    if (b->part_phase == 0) {
        const char *s = ln->p;
        size_t n = mc_trim(&s, ln->n > 70 ? 70 : ln->n);
        if (n >= MC_NAME_MAX)
            n = MC_NAME_MAX - 1;
        memcpy(b->part_title, s, n);
        b->part_title[n] = 0;
        b->part_phase = 1;
        return MC_OK;
    }
    if (b->part_phase == 1) {
        int w[8];
        for (int i = 0; i < 8; i++)
            w[i] = b->long_fmt ? 20 : 10;
        card c;
        split(ln, w, 8, &c);
        int64_t pid;
        if (!c.f[0].present || !get_int(r, &c.f[0], &pid))
            return fail_field(r, ln, "the part id");
        mc_status st = mc_mesh_add_part(r->m, pid, NULL);
        if (st)
            return st;
        long k = mc_mesh_find_part(r->m, pid);
        if (k >= 0 && b->part_title[0])
            memcpy(r->m->parts[k].name, b->part_title, sizeof b->part_title);
        b->part_phase = b->part_extra ? 2 : 0;
        b->skip = b->part_extra;
        return MC_OK;
    }
    if (--b->skip <= 0)
        b->part_phase = 0;
    return MC_OK;
}

typedef struct idlist {
    size_t *v;
    size_t n, cap;
} idlist;

static int idlist_push(idlist *l, size_t x)
{
    if (l->n == l->cap) {
        size_t c = l->cap ? 2 * l->cap : 256;
        size_t *q = realloc(l->v, c * sizeof *q);
        if (!q)
            return 0;
        l->v = q;
        l->cap = c;
    }
    l->v[l->n++] = x;
    return 1;
}

static mc_status flush_set(reader *r, block *b, idlist *ids)
{
    if (b->kind != KW_SET_NODE || b->card_no == 0 || (b->title && b->card_no < 2))
        return MC_OK;
    char name[MC_NAME_MAX];
    if (b->set_name[0])
        memcpy(name, b->set_name, sizeof name);
    else
        snprintf(name, sizeof name, "set_node_%lld", (long long)b->set_id);
    mc_status st = mc_mesh_add_set(r->m, b->set_id, name, ids->v, ids->n);
    ids->n = 0;
    return st;
}

static mc_status set_card(reader *r, const mc_line *ln, block *b, idlist *ids)
{
    int card0 = b->title ? 1 : 0;
    if (b->title && b->card_no == 0) {
        const char *s = ln->p;
        size_t n = mc_trim(&s, ln->n);
        if (n >= MC_NAME_MAX)
            n = MC_NAME_MAX - 1;
        memcpy(b->set_name, s, n);
        b->set_name[n] = 0;
        return MC_OK;
    }
    int w[8];
    for (int i = 0; i < 8; i++)
        w[i] = b->long_fmt ? 20 : 10;
    card c;
    split(ln, w, 8, &c);
    if (b->card_no == card0) {
        if (!c.f[0].present || !get_int(r, &c.f[0], &b->set_id))
            return fail_field(r, ln, "the set id");
        return MC_OK;
    }
    int64_t v[8] = {0};
    for (int i = 0; i < c.count && i < 8; i++)
        if (!get_int(r, &c.f[i], &v[i]))
            return fail_field(r, ln, "a node id");
    if (b->generate) {
        for (int i = 0; i + 1 < 8; i += 2) {
            if (!v[i] && !v[i + 1])
                continue;
            if (v[i + 1] < v[i] || v[i + 1] - v[i] > 100000000)
                return mc_diag_fail(r->diag, MC_ERR_FORMAT, ln->no, "bad node range %lld..%lld", (long long)v[i],
                                    (long long)v[i + 1]);
            for (int64_t k = v[i]; k <= v[i + 1]; k++)
                if (!idlist_push(ids, (size_t)k))
                    return MC_ERR_NOMEM;
        }
        return MC_OK;
    }
    for (int i = 0; i < 8; i++)
        if (v[i] > 0 && !idlist_push(ids, (size_t)v[i]))
            return MC_ERR_NOMEM;
    return MC_OK;
}

static mc_status param_card(reader *r, const mc_line *ln)
{
    int w[8] = {10, 10, 10, 10, 10, 10, 10, 10};
    card c;
    split(ln, w, 8, &c);
    for (int i = 0; i + 1 < c.count; i += 2) {
        const field *nf = &c.f[i], *vf = &c.f[i + 1];
        if (!nf->present)
            continue;
        const char *s = nf->p;
        size_t n = nf->n;
        /* first letter is the type (R, I, C); the name follows, maybe after blanks */
        char type = (char)toupper((unsigned char)s[0]);
        s++;
        n--;
        n = mc_trim(&s, n);
        if (type == 'C')
            continue;
        double v;
        if (!n || n >= 40 || !mc_parse_double(vf->p, vf->n, &v))
            continue;
        if (r->param_count == r->param_cap) {
            size_t cap = r->param_cap ? 2 * r->param_cap : 16;
            param *q = realloc(r->params, cap * sizeof *q);
            if (!q)
                return MC_ERR_NOMEM;
            r->params = q;
            r->param_cap = cap;
        }
        param *p = &r->params[r->param_count++];
        memcpy(p->name, s, n);
        p->name[n] = 0;
        p->value = v;
    }
    return MC_OK;
}

mc_status mc_lsdyna_read(const char *text, size_t len, mc_mesh *out, mc_deck *deck, mc_diag *diag)
{
    reader r;
    memset(&r, 0, sizeof r);
    r.text = text;
    r.len = len;
    r.m = out;
    r.diag = diag;
    mc_deck_rec_init(&r.rec, deck, MC_FORMAT_LSDYNA, text, len);
    out->frame.unit_m = 0; /* LS-DYNA has no unit; the caller may know */
    out->frame.up_axis = 2;
    if (memchr(text, 0, len))
        return mc_diag_fail(diag, MC_ERR_FORMAT, 0, "binary data in a keyword file");
    size_t pos = 0;
    unsigned long no = 0;
    mc_line ln;
    block b;
    memset(&b, 0, sizeof b);
    idlist ids = {0};
    int saw_keyword = 0;
    mc_status st = MC_OK;
    while (st == MC_OK && mc_next_line(text, len, &pos, &no, &ln)) {
        if (ln.n == 0 || ln.p[0] == '$')
            continue;
        if (ln.p[0] == '*') {
            st = flush_set(&r, &b, &ids);
            if (st)
                break;
            if (b.kind == KW_SOLID && b.pending_elem) {
                st = mc_diag_fail(diag, MC_ERR_FORMAT, ln.no, "solid element %lld has no node card",
                                  (long long)b.pending_elem);
                break;
            }
            begin_block(&r, &ln, &b);
            saw_keyword = 1;
            if (b.kind == KW_END)
                break;
            continue;
        }
        if (!saw_keyword) {
            const char *s = ln.p;
            if (mc_trim(&s, ln.n) == 0)
                continue;
            st = mc_diag_fail(diag, MC_ERR_FORMAT, ln.no, "data before the first keyword");
            break;
        }
        switch (b.kind) {
        case KW_NODE: st = node_card(&r, &ln, &b); break;
        case KW_SHELL: st = shell_card(&r, &ln, &b); break;
        case KW_SOLID: st = solid_card(&r, &ln, &b); break;
        case KW_PART: st = part_card(&r, &ln, &b); break;
        case KW_SET_NODE: st = set_card(&r, &ln, &b, &ids); break;
        case KW_PARAMETER: st = param_card(&r, &ln); break;
        case KW_INCLUDE: {
            const char *s = ln.p;
            size_t n = mc_trim(&s, ln.n);
            mc_diag_warn(diag, ln.no, "*INCLUDE %.*s is not followed: its contents are not in this mesh", (int)n, s);
            break;
        }
        default: break;
        }
        b.card_no++;
        if (st == MC_ERR_FORMAT && diag && diag->line == 0)
            diag->line = ln.no;
    }
    if (st == MC_OK)
        st = flush_set(&r, &b, &ids);
    if (st == MC_OK && b.kind == KW_SOLID && b.pending_elem)
        st = mc_diag_fail(diag, MC_ERR_FORMAT, no, "solid element %lld has no node card (file truncated?)",
                          (long long)b.pending_elem);
    free(ids.v);
    free(r.params);
    if (st == MC_OK && !saw_keyword)
        st = mc_diag_fail(diag, MC_ERR_FORMAT, no ? 1 : 0, "no keyword found: not an LS-DYNA keyword file");
    if (st == MC_OK && out->node_count == 0)
        st = mc_diag_fail(diag, MC_ERR_FORMAT, no, "no *NODE data in the deck");
    if (st == MC_OK)
        st = mc_mesh_resolve(out, 1, diag);
    return st;
}

/* --- writer --- */

static mc_status put_real16(mc_buf *o, double v, int width)
{
    char t[40];
    int n = mc_format_real(v, width, 0, t);
    if (n <= 0)
        return MC_ERR_NUMERIC;
    return mc_buf_put_padded(o, t, (size_t)n, width) ? MC_OK : MC_ERR_NOMEM;
}

mc_status mc_lsdyna_write(const mc_mesh *m, mc_buf *o)
{
    int ok = mc_buf_puts(o, "*KEYWORD\n$ written by morphcam\n*TITLE\nmorphcam mesh\n");
    int64_t maxid = 0;
    for (size_t i = 0; i < m->node_count; i++)
        if (m->node_id[i] > maxid)
            maxid = m->node_id[i];
    for (size_t e = 0; e < m->elem_count; e++)
        if (m->elem_id[e] > maxid)
            maxid = m->elem_id[e];
    int longf = maxid > 99999999;
    if (longf)
        ok = ok && mc_buf_puts(o, "$ ids above 8 digits: long format cards\n");
    /* parts with a default shell section and an elastic steel (mm, t, s, MPa) */
    for (size_t p = 0; p < m->part_count && ok; p++) {
        char tmp[MC_NAME_MAX + 16];
        const mc_part *pt = &m->parts[p];
        long long id = (long long)pt->id;
        ok = mc_buf_printf(o, "*PART\n%s\n%10lld%10lld%10lld\n", mc_part_label(m, pt->id, tmp, sizeof tmp), id, id, id) &&
             mc_buf_printf(o, "*SECTION_SHELL\n%10lld%10d%10.3f%10.1f\n%10.3f%10.3f%10.3f%10.3f\n", id, 16, 0.833, 5.0,
                           1.0, 1.0, 1.0, 1.0) &&
             mc_buf_printf(o, "*MAT_ELASTIC\n%10lld%10.3e%10.3e%10.3f\n", id, 7.85e-9, 2.1e5, 0.3);
    }
    ok = ok && mc_buf_puts(o, longf ? "*NODE +\n" : "*NODE\n");
    int wi = longf ? 20 : 8, wr = longf ? 20 : 16;
    for (size_t i = 0; i < m->node_count && ok; i++) {
        ok = mc_buf_put_int(o, (long long)m->node_id[i], wi);
        for (int k = 0; k < 3 && ok; k++)
            ok = put_real16(o, m->xyz[3 * i + k], wr) == MC_OK;
        ok = ok && mc_buf_put_int(o, 0, wi) && mc_buf_put_int(o, 0, wi) && mc_buf_put(o, "\n", 1);
    }
    int shells = 0, solids = 0;
    for (size_t e = 0; e < m->elem_count; e++) {
        int t = m->elem_type[e];
        shells += t == MC_ELEM_TRIA3 || t == MC_ELEM_QUAD4 || t == MC_ELEM_QUAD8;
        solids += t == MC_ELEM_TETRA4 || t == MC_ELEM_PENTA6 || t == MC_ELEM_HEXA8;
    }
    if (shells && ok) {
        ok = mc_buf_puts(o, longf ? "*ELEMENT_SHELL +\n" : "*ELEMENT_SHELL\n");
        for (size_t e = 0; e < m->elem_count && ok; e++) {
            int t = m->elem_type[e];
            if (t != MC_ELEM_TRIA3 && t != MC_ELEM_QUAD4 && t != MC_ELEM_QUAD8)
                continue;
            const int64_t *c = m->conn + m->elem_start[e];
            int64_t n[8] = {0};
            int nn = mc_elem_type_node_count((mc_elem_type)t);
            for (int k = 0; k < nn; k++)
                n[k] = m->node_id[c[k]];
            if (t == MC_ELEM_TRIA3)
                n[3] = n[2];
            ok = mc_buf_put_int(o, (long long)m->elem_id[e], wi) && mc_buf_put_int(o, (long long)m->elem_part[e], wi);
            for (int k = 0; k < (t == MC_ELEM_QUAD8 ? 8 : 4) && ok; k++)
                ok = mc_buf_put_int(o, (long long)n[k], wi);
            ok = ok && mc_buf_puts(o, "\n");
        }
    }
    if (solids && ok) {
        ok = mc_buf_puts(o, longf ? "*ELEMENT_SOLID +\n" : "*ELEMENT_SOLID\n");
        for (size_t e = 0; e < m->elem_count && ok; e++) {
            int t = m->elem_type[e];
            if (t != MC_ELEM_TETRA4 && t != MC_ELEM_PENTA6 && t != MC_ELEM_HEXA8)
                continue;
            const int64_t *c = m->conn + m->elem_start[e];
            int64_t n[8];
            if (t == MC_ELEM_TETRA4) {
                for (int k = 0; k < 8; k++)
                    n[k] = m->node_id[c[k < 4 ? k : 3]];
            } else if (t == MC_ELEM_PENTA6) {
                /* inverse of the reader's wedge mapping */
                n[0] = m->node_id[c[0]];
                n[1] = m->node_id[c[1]];
                n[2] = m->node_id[c[4]];
                n[3] = m->node_id[c[3]];
                n[4] = n[5] = m->node_id[c[2]];
                n[6] = n[7] = m->node_id[c[5]];
            } else {
                for (int k = 0; k < 8; k++)
                    n[k] = m->node_id[c[k]];
            }
            ok = mc_buf_put_int(o, (long long)m->elem_id[e], wi) && mc_buf_put_int(o, (long long)m->elem_part[e], wi);
            if (longf)
                ok = ok && mc_buf_puts(o, "\n");
            for (int k = 0; k < 8 && ok; k++)
                ok = mc_buf_put_int(o, (long long)n[k], wi);
            ok = ok && mc_buf_puts(o, "\n");
        }
    }
    for (size_t s = 0; s < m->set_count && ok; s++) {
        const mc_node_set *ns = &m->sets[s];
        ok = mc_buf_printf(o, "*SET_NODE_LIST_TITLE\n%s\n%10lld%10.1f%10.1f%10.1f%10.1f\n", ns->name,
                           (long long)(ns->id ? ns->id : (int64_t)s + 1), 0.0, 0.0, 0.0, 0.0);
        for (size_t k = 0; k < ns->count && ok; k++)
            ok = mc_buf_put_int(o, (long long)m->node_id[ns->nodes[k]], 10) &&
                 (!(k % 8 == 7 || k + 1 == ns->count) || mc_buf_put(o, "\n", 1));
    }
    ok = ok && mc_buf_puts(o, "*END\n");
    return ok ? MC_OK : MC_ERR_NOMEM;
}
