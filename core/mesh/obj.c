/* Wavefront OBJ reader and writer: v, f (v, v/vt, v//vn, v/vt/vn, negative indices),
 * g/o as parts; polygons over four corners are fanned into triangles.
 * Depends on text.h. */
#include "diag.h"
#include "mc/codec.h"
#include "text.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int is_blank(char c) { return c == ' ' || c == '\t'; }

mc_status mc_obj_read(const char *text, size_t len, mc_mesh *out, mc_diag *diag)
{
    if (!text || !out)
        return MC_ERR_INVALID_ARG;
    out->frame.unit_m = 0;
    out->frame.up_axis = 1; /* OBJ convention: +Y up */
    if (memchr(text, 0, len))
        return mc_diag_fail(diag, MC_ERR_FORMAT, 0, "binary data in an OBJ file");
    size_t pos = 0;
    unsigned long no = 0;
    mc_line ln;
    int64_t part = 1, next_part = 2, eid = 1;
    int part_used = 0;
    mc_status st = mc_mesh_add_part(out, 1, "default");
    int64_t *poly = NULL;
    size_t pcap = 0;
    while (st == MC_OK && mc_next_line(text, len, &pos, &no, &ln)) {
        const char *s = ln.p;
        size_t n = mc_trim(&s, ln.n);
        if (!n || *s == '#')
            continue;
        if (n > 2 && s[0] == 'v' && is_blank(s[1])) {
            double x[3];
            const char *p = s + 2, *e = s + n;
            for (int k = 0; k < 3; k++) {
                while (p < e && is_blank(*p))
                    p++;
                const char *q = p;
                while (q < e && !is_blank(*q))
                    q++;
                if (!mc_parse_double(p, (size_t)(q - p), &x[k])) {
                    st = mc_diag_fail(diag, MC_ERR_FORMAT, ln.no, "vertex needs three finite numbers");
                    break;
                }
                p = q;
            }
            if (!st)
                st = mc_mesh_add_node(out, (int64_t)out->node_count + 1, x[0], x[1], x[2], NULL);
        } else if (n > 2 && s[0] == 'f' && is_blank(s[1])) {
            size_t k = 0;
            const char *p = s + 2, *e = s + n;
            while (p < e) {
                while (p < e && is_blank(*p))
                    p++;
                if (p >= e)
                    break;
                const char *q = p;
                while (q < e && !is_blank(*q) && *q != '/')
                    q++;
                int64_t v;
                if (!mc_parse_int(p, (size_t)(q - p), &v) || v == 0) {
                    st = mc_diag_fail(diag, MC_ERR_FORMAT, ln.no, "bad face index");
                    break;
                }
                if (v < 0)
                    v = (int64_t)out->node_count + v + 1;
                if (v < 1 || (size_t)v > out->node_count) {
                    st = mc_diag_fail(diag, MC_ERR_FORMAT, ln.no, "face index %lld out of range (1..%zu)",
                                      (long long)v, out->node_count);
                    break;
                }
                if (k == pcap) {
                    size_t c = pcap ? 2 * pcap : 16;
                    int64_t *np = realloc(poly, c * sizeof *np);
                    if (!np) {
                        st = MC_ERR_NOMEM;
                        break;
                    }
                    poly = np;
                    pcap = c;
                }
                poly[k++] = v - 1;
                while (q < e && !is_blank(*q))
                    q++;
                p = q;
            }
            if (st)
                break;
            if (k < 3) {
                st = mc_diag_fail(diag, MC_ERR_FORMAT, ln.no, "face with fewer than 3 corners");
                break;
            }
            part_used = 1;
            if (k == 3 || k == 4) {
                st = mc_mesh_add_elem(out, eid++, k == 3 ? MC_ELEM_TRIA3 : MC_ELEM_QUAD4, part, poly);
            } else {
                for (size_t i = 1; i + 1 < k && !st; i++) {
                    int64_t tri[3] = {poly[0], poly[i], poly[i + 1]};
                    st = mc_mesh_add_elem(out, eid++, MC_ELEM_TRIA3, part, tri);
                }
            }
        } else if (n >= 1 && (s[0] == 'g' || s[0] == 'o') && (n == 1 || is_blank(s[1]))) {
            const char *nm = s + 1;
            size_t nl = mc_trim(&nm, n - 1);
            char name[MC_NAME_MAX];
            if (nl >= MC_NAME_MAX)
                nl = MC_NAME_MAX - 1;
            memcpy(name, nm, nl);
            name[nl] = 0;
            if (!nl)
                continue;
            long found = -1;
            for (size_t i = 0; i < out->part_count; i++)
                if (strcmp(out->parts[i].name, name) == 0)
                    found = (long)i;
            if (found >= 0) {
                part = out->parts[found].id;
            } else if (!part_used && part == 1) {
                memcpy(out->parts[0].name, name, sizeof name);
            } else {
                part = next_part++;
                st = mc_mesh_add_part(out, part, name);
            }
        }
        /* vt, vn, s, usemtl, mtllib: no bearing on the shape */
    }
    free(poly);
    if (st == MC_OK && out->node_count == 0)
        st = mc_diag_fail(diag, MC_ERR_FORMAT, no, "no vertices in the OBJ file");
    if (st == MC_OK) {
        /* drop parts without elements (a group line with no faces) */
        size_t w = 0;
        for (size_t i = 0; i < out->part_count; i++) {
            int used = 0;
            for (size_t e = 0; e < out->elem_count && !used; e++)
                used = out->elem_part[e] == out->parts[i].id;
            if (used || out->elem_count == 0)
                out->parts[w++] = out->parts[i];
        }
        out->part_count = w;
    }
    if (st != MC_OK)
        mc_mesh_free(out);
    return st;
}

mc_status mc_obj_write(const mc_mesh *m, mc_buf *o)
{
    int ok = mc_buf_puts(o, "# written by morphcam\n");
    for (size_t i = 0; i < m->node_count && ok; i++) {
        char a[40], b[40], c[40];
        ok = mc_format_real(m->xyz[3 * i], 24, 0, a) > 0 && mc_format_real(m->xyz[3 * i + 1], 24, 0, b) > 0 &&
             mc_format_real(m->xyz[3 * i + 2], 24, 0, c) > 0 && mc_buf_printf(o, "v %s %s %s\n", a, b, c);
    }
    if (!ok)
        return MC_ERR_NUMERIC;
    for (size_t p = 0; p < m->part_count && ok; p++) {
        char tmp[MC_NAME_MAX + 16];
        int any = 0;
        for (size_t e = 0; e < m->elem_count && ok; e++) {
            int t = m->elem_type[e];
            if (m->elem_part[e] != m->parts[p].id || (t != MC_ELEM_TRIA3 && t != MC_ELEM_QUAD4))
                continue;
            if (!any) {
                const char *lbl = m->parts[p].name[0] ? m->parts[p].name : (snprintf(tmp, sizeof tmp, "part_%lld", (long long)m->parts[p].id), tmp);
                ok = mc_buf_printf(o, "g %s\n", lbl);
                any = 1;
            }
            const int64_t *c = m->conn + m->elem_start[e];
            if (t == MC_ELEM_TRIA3)
                ok = ok && mc_buf_printf(o, "f %lld %lld %lld\n", (long long)c[0] + 1, (long long)c[1] + 1,
                                         (long long)c[2] + 1);
            else
                ok = ok && mc_buf_printf(o, "f %lld %lld %lld %lld\n", (long long)c[0] + 1, (long long)c[1] + 1,
                                         (long long)c[2] + 1, (long long)c[3] + 1);
        }
    }
    return ok ? MC_OK : MC_ERR_NOMEM;
}
