/* STL reader (binary and ASCII, detected from the content) and writer; bit-identical
 * vertices are merged into one node. Depends on text.h and mc/mesh.h (id map). */
#include "diag.h"
#include "mc/codec.h"
#include "text.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Merges vertices by exact bit pattern through a hash of the three doubles. */
typedef struct vmerge {
    size_t cap;
    size_t *slot; /* node index + 1, 0 = empty */
} vmerge;

static size_t hash3(const double *x)
{
    uint64_t h = 1469598103934665603ULL;
    const unsigned char *b = (const unsigned char *)x;
    for (size_t i = 0; i < 3 * sizeof(double); i++) {
        h ^= b[i];
        h *= 1099511628211ULL;
    }
    return (size_t)h;
}

static mc_status merge_add(vmerge *vm, mc_mesh *m, const double x[3], int64_t *out)
{
    if (2 * (m->node_count + 1) > vm->cap) {
        size_t nc = vm->cap ? 2 * vm->cap : 4096;
        size_t *ns = calloc(nc, sizeof *ns);
        if (!ns)
            return MC_ERR_NOMEM;
        for (size_t i = 0; i < m->node_count; i++) {
            size_t h = hash3(m->xyz + 3 * i) & (nc - 1);
            while (ns[h])
                h = (h + 1) & (nc - 1);
            ns[h] = i + 1;
        }
        free(vm->slot);
        vm->slot = ns;
        vm->cap = nc;
    }
    size_t h = hash3(x) & (vm->cap - 1);
    while (vm->slot[h]) {
        size_t i = vm->slot[h] - 1;
        if (memcmp(m->xyz + 3 * i, x, 3 * sizeof *x) == 0) {
            *out = (int64_t)i;
            return MC_OK;
        }
        h = (h + 1) & (vm->cap - 1);
    }
    size_t idx;
    mc_status st = mc_mesh_add_node(m, (int64_t)m->node_count + 1, x[0], x[1], x[2], &idx);
    if (st)
        return st;
    vm->slot[h] = idx + 1;
    *out = (int64_t)idx;
    return MC_OK;
}

static float get_f32(const unsigned char *p)
{
    uint32_t u = (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
    float f;
    memcpy(&f, &u, 4);
    return f;
}

static int looks_binary(const unsigned char *d, size_t len)
{
    if (len < 84)
        return 0;
    uint32_t n = (uint32_t)d[80] | (uint32_t)d[81] << 8 | (uint32_t)d[82] << 16 | (uint32_t)d[83] << 24;
    if ((uint64_t)84 + (uint64_t)n * 50 == len)
        return 1;
    /* not the exact size: binary if it does not start with "solid" or holds NULs */
    if (len >= 5 && memcmp(d, "solid", 5) == 0 && !memchr(d, 0, len < 512 ? len : 512))
        return 0;
    return 1;
}

mc_status mc_stl_read(const unsigned char *d, size_t len, mc_mesh *out, mc_diag *diag)
{
    if (!d || !out)
        return MC_ERR_INVALID_ARG;
    out->frame.unit_m = 0;
    out->frame.up_axis = 2;
    vmerge vm = {0, NULL};
    mc_status st = mc_mesh_add_part(out, 1, "stl");
    if (looks_binary(d, len)) {
        if (len < 84) {
            st = mc_diag_fail(diag, MC_ERR_FORMAT, 0, "binary STL shorter than its 84-byte header");
            goto done;
        }
        uint32_t n = (uint32_t)d[80] | (uint32_t)d[81] << 8 | (uint32_t)d[82] << 16 | (uint32_t)d[83] << 24;
        if ((uint64_t)84 + (uint64_t)n * 50 != len) {
            if (diag)
                diag->byte_offset = 84;
            st = mc_diag_fail(diag, MC_ERR_FORMAT, 0, "binary STL says %u triangles (%llu bytes) but has %zu bytes",
                              n, (unsigned long long)(84 + (uint64_t)n * 50), len);
            goto done;
        }
        for (uint32_t t = 0; t < n && !st; t++) {
            const unsigned char *p = d + 84 + (size_t)t * 50 + 12;
            int64_t v[3];
            for (int k = 0; k < 3 && !st; k++) {
                double x[3] = {get_f32(p + 12 * k), get_f32(p + 12 * k + 4), get_f32(p + 12 * k + 8)};
                if (!isfinite(x[0]) || !isfinite(x[1]) || !isfinite(x[2])) {
                    if (diag)
                        diag->byte_offset = (unsigned long)(84 + (size_t)t * 50);
                    st = mc_diag_fail(diag, MC_ERR_FORMAT, 0, "triangle %u has a non-finite vertex", t + 1);
                    break;
                }
                st = merge_add(&vm, out, x, &v[k]);
            }
            if (!st)
                st = mc_mesh_add_elem(out, (int64_t)t + 1, MC_ELEM_TRIA3, 1, v);
        }
        goto done;
    }
    {
        const char *text = (const char *)d;
        size_t pos = 0;
        unsigned long no = 0;
        mc_line ln;
        int64_t v[3];
        int nv = 0, in_solid = 0, facets = 0;
        int64_t part = 1;
        while (!st && mc_next_line(text, len, &pos, &no, &ln)) {
            const char *s = ln.p;
            size_t n = mc_trim(&s, ln.n);
            if (!n)
                continue;
            if (mc_starts_with_ci(s, n, "solid")) {
                if (in_solid) {
                    st = mc_diag_fail(diag, MC_ERR_FORMAT, ln.no, "solid inside a solid");
                    break;
                }
                in_solid = 1;
                const char *nm = s + 5;
                size_t nl = mc_trim(&nm, n - 5);
                char name[MC_NAME_MAX];
                if (nl >= MC_NAME_MAX)
                    nl = MC_NAME_MAX - 1;
                memcpy(name, nm, nl);
                name[nl] = 0;
                if (facets)
                    part++;
                st = mc_mesh_add_part(out, part, nl ? name : "stl");
                if (!st && nl)
                    memcpy(out->parts[out->part_count - 1].name, name, sizeof name);
            } else if (mc_starts_with_ci(s, n, "vertex")) {
                double x[3];
                const char *p = s + 6, *e = s + n;
                for (int k = 0; k < 3 && !st; k++) {
                    while (p < e && (*p == ' ' || *p == '\t'))
                        p++;
                    const char *q = p;
                    while (q < e && *q != ' ' && *q != '\t')
                        q++;
                    if (!mc_parse_double(p, (size_t)(q - p), &x[k]))
                        st = mc_diag_fail(diag, MC_ERR_FORMAT, ln.no, "vertex needs three finite numbers");
                    p = q;
                }
                if (st)
                    break;
                if (nv >= 3) {
                    st = mc_diag_fail(diag, MC_ERR_FORMAT, ln.no, "more than three vertices in a facet");
                    break;
                }
                st = merge_add(&vm, out, x, &v[nv++]);
            } else if (mc_starts_with_ci(s, n, "endfacet")) {
                if (nv != 3) {
                    st = mc_diag_fail(diag, MC_ERR_FORMAT, ln.no, "facet with %d vertices", nv);
                    break;
                }
                st = mc_mesh_add_elem(out, (int64_t)out->elem_count + 1, MC_ELEM_TRIA3, part, v);
                facets++;
                nv = 0;
            } else if (mc_starts_with_ci(s, n, "endsolid")) {
                in_solid = 0;
            } else if (mc_starts_with_ci(s, n, "facet") || mc_starts_with_ci(s, n, "outer") ||
                       mc_starts_with_ci(s, n, "endloop")) {
                if (!in_solid) {
                    st = mc_diag_fail(diag, MC_ERR_FORMAT, ln.no, "facet outside a solid");
                    break;
                }
            } else {
                st = mc_diag_fail(diag, MC_ERR_FORMAT, ln.no, "unexpected \"%.*s\" in ASCII STL",
                                  (int)(n > 40 ? 40 : n), s);
            }
        }
        if (!st && (in_solid || nv))
            st = mc_diag_fail(diag, MC_ERR_FORMAT, no, "ASCII STL ends inside a solid (truncated?)");
    }
done:
    free(vm.slot);
    if (!st && out->elem_count == 0)
        st = mc_diag_fail(diag, MC_ERR_FORMAT, 0, "STL without triangles");
    if (st)
        mc_mesh_free(out);
    return st;
}

static void put_f32(mc_buf *o, float f)
{
    uint32_t u;
    memcpy(&u, &f, 4);
    unsigned char b[4] = {(unsigned char)u, (unsigned char)(u >> 8), (unsigned char)(u >> 16), (unsigned char)(u >> 24)};
    mc_buf_put(o, (const char *)b, 4);
}

static void tri_normal(const double *a, const double *b, const double *c, double n[3])
{
    double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    n[0] = u[1] * v[2] - u[2] * v[1];
    n[1] = u[2] * v[0] - u[0] * v[2];
    n[2] = u[0] * v[1] - u[1] * v[0];
    double l = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (l > 0)
        for (int k = 0; k < 3; k++)
            n[k] /= l;
}

mc_status mc_stl_write(const mc_mesh *m, int binary, mc_buf *o)
{
    size_t ntri = 0;
    for (size_t e = 0; e < m->elem_count; e++)
        ntri += m->elem_type[e] == MC_ELEM_TRIA3 ? 1 : m->elem_type[e] == MC_ELEM_QUAD4 ? 2 : 0;
    if (ntri > 0xffffffffu)
        return MC_ERR_RANGE;
    if (!mc_buf_reserve(o, binary ? 84 + ntri * 50 : ntri * 260))
        return MC_ERR_NOMEM;
    if (binary) {
        char hdr[80];
        memset(hdr, ' ', sizeof hdr);
        memcpy(hdr, "morphcam binary STL", 19);
        mc_buf_put(o, hdr, 80);
        unsigned char c[4] = {(unsigned char)ntri, (unsigned char)(ntri >> 8), (unsigned char)(ntri >> 16),
                              (unsigned char)(ntri >> 24)};
        mc_buf_put(o, (const char *)c, 4);
    } else {
        mc_buf_puts(o, "solid morphcam\n");
    }
    for (size_t e = 0; e < m->elem_count; e++) {
        int t = m->elem_type[e];
        if (t != MC_ELEM_TRIA3 && t != MC_ELEM_QUAD4)
            continue;
        const int64_t *c = m->conn + m->elem_start[e];
        int tris[2][3] = {{0, 1, 2}, {0, 2, 3}};
        for (int h = 0; h < (t == MC_ELEM_QUAD4 ? 2 : 1); h++) {
            const double *p[3];
            for (int k = 0; k < 3; k++)
                p[k] = m->xyz + 3 * c[tris[h][k]];
            double n[3];
            tri_normal(p[0], p[1], p[2], n);
            if (binary) {
                for (int k = 0; k < 3; k++)
                    put_f32(o, (float)n[k]);
                for (int v = 0; v < 3; v++)
                    for (int k = 0; k < 3; k++)
                        put_f32(o, (float)p[v][k]);
                mc_buf_put(o, "\0\0", 2);
            } else {
                mc_buf_printf(o, "facet normal %.7g %.7g %.7g\nouter loop\n", n[0], n[1], n[2]);
                for (int v = 0; v < 3; v++)
                    mc_buf_printf(o, "vertex %.9g %.9g %.9g\n", p[v][0], p[v][1], p[v][2]);
                mc_buf_puts(o, "endloop\nendfacet\n");
            }
        }
    }
    if (!binary)
        mc_buf_puts(o, "endsolid morphcam\n");
    return o->data ? MC_OK : MC_ERR_NOMEM;
}
