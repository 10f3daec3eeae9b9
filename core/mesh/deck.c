/* FE deck dispatch and the coordinate patcher: a morphed deck is the source text with
 * only its node coordinate fields rewritten. Depends on mc/codec.h and the readers. */
#include "deck_internal.h"
#include "diag.h"
#include "text.h"

#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static int ends_with_ci(const char *s, const char *suf)
{
    size_t n = strlen(s), k = strlen(suf);
    if (k > n)
        return 0;
    for (size_t i = 0; i < k; i++)
        if (tolower((unsigned char)s[n - k + i]) != tolower((unsigned char)suf[i]))
            return 0;
    return 1;
}

mc_format mc_format_from_path(const char *path)
{
    static const struct {
        const char *ext;
        mc_format f;
    } table[] = {{".obj", MC_FORMAT_OBJ},     {".stl", MC_FORMAT_STL},     {".bdf", MC_FORMAT_NASTRAN},
                 {".nas", MC_FORMAT_NASTRAN}, {".dat", MC_FORMAT_NASTRAN}, {".blk", MC_FORMAT_NASTRAN},
                 {".fem", MC_FORMAT_NASTRAN}, {".k", MC_FORMAT_LSDYNA},    {".key", MC_FORMAT_LSDYNA},
                 {".dyn", MC_FORMAT_LSDYNA},  {".inp", MC_FORMAT_ABAQUS},  {".gltf", MC_FORMAT_GLTF},
                 {".glb", MC_FORMAT_GLB}};
    if (!path)
        return MC_FORMAT_UNKNOWN;
    for (size_t i = 0; i < sizeof table / sizeof table[0]; i++)
        if (ends_with_ci(path, table[i].ext))
            return table[i].f;
    return MC_FORMAT_UNKNOWN;
}

const char *mc_format_name(mc_format f)
{
    switch (f) {
    case MC_FORMAT_OBJ: return "obj";
    case MC_FORMAT_STL: return "stl";
    case MC_FORMAT_NASTRAN: return "nastran";
    case MC_FORMAT_LSDYNA: return "lsdyna";
    case MC_FORMAT_ABAQUS: return "abaqus";
    case MC_FORMAT_GLTF: return "gltf";
    case MC_FORMAT_GLB: return "glb";
    case MC_FORMAT_UNKNOWN: break;
    }
    return "unknown";
}

int mc_format_is_deck(mc_format f)
{
    return f == MC_FORMAT_NASTRAN || f == MC_FORMAT_LSDYNA || f == MC_FORMAT_ABAQUS;
}

void mc_deck_free(mc_deck *d)
{
    if (!d)
        return;
    free(d->fields);
    free(d->orig_xyz);
    memset(d, 0, sizeof *d);
}

mc_status mc_deck_rec_init(mc_deck_rec *r, mc_deck *deck, mc_format fmt, const char *text, size_t len)
{
    memset(r, 0, sizeof *r);
    r->deck = deck;
    if (!deck)
        return MC_OK;
    memset(deck, 0, sizeof *deck);
    deck->format = fmt;
    deck->text = text;
    deck->text_len = len;
    return MC_OK;
}

mc_status mc_deck_rec_node(mc_deck_rec *r, const mc_coord_field f[3], const double xyz[3])
{
    mc_deck *d = r->deck;
    if (!d)
        return MC_OK;
    if (d->node_count + 1 > r->cap) {
        size_t c = r->cap ? 2 * r->cap : 1024;
        mc_coord_field *nf = realloc(d->fields, 3 * c * sizeof *nf);
        if (!nf)
            return MC_ERR_NOMEM;
        d->fields = nf;
        double *nx = realloc(d->orig_xyz, 3 * c * sizeof *nx);
        if (!nx)
            return MC_ERR_NOMEM;
        d->orig_xyz = nx;
        r->cap = c;
    }
    memcpy(d->fields + 3 * d->node_count, f, 3 * sizeof *f);
    memcpy(d->orig_xyz + 3 * d->node_count, xyz, 3 * sizeof *xyz);
    d->node_count++;
    return MC_OK;
}

mc_status mc_deck_read(mc_format fmt, const char *text, size_t len, mc_mesh *out, mc_deck *out_deck,
                       mc_diag *diag)
{
    if (!text || !out)
        return MC_ERR_INVALID_ARG;
    mc_status st;
    switch (fmt) {
    case MC_FORMAT_LSDYNA: st = mc_lsdyna_read(text, len, out, out_deck, diag); break;
    case MC_FORMAT_NASTRAN: st = mc_nastran_read(text, len, out, out_deck, diag); break;
    case MC_FORMAT_ABAQUS: st = mc_abaqus_read(text, len, out, out_deck, diag); break;
    default: return MC_ERR_INVALID_ARG;
    }
    if (st != MC_OK) {
        mc_mesh_free(out);
        mc_deck_free(out_deck);
    }
    return st;
}

static int cmp_field_ptr(const void *a, const void *b)
{
    const mc_coord_field *x = *(const mc_coord_field *const *)a, *y = *(const mc_coord_field *const *)b;
    return x->offset < y->offset ? -1 : x->offset > y->offset;
}

mc_status mc_deck_patch(const mc_deck *deck, const mc_mesh *mesh, mc_buf *out)
{
    if (!deck || !mesh || !out || mesh->node_count != deck->node_count)
        return MC_ERR_INVALID_ARG;
    size_t nf = 3 * deck->node_count;
    /* Readers record fields in file order; a deck whose nodes come in several blocks
     * is still in order. Sort pointers only if that ever fails. */
    const mc_coord_field **order = NULL;
    for (size_t i = 1; i < nf; i++)
        if (deck->fields[i].offset < deck->fields[i - 1].offset) {
            order = malloc(nf * sizeof *order);
            if (!order)
                return MC_ERR_NOMEM;
            for (size_t k = 0; k < nf; k++)
                order[k] = &deck->fields[k];
            qsort(order, nf, sizeof *order, cmp_field_ptr);
            break;
        }
    int nastran = deck->format == MC_FORMAT_NASTRAN;
    if (!mc_buf_reserve(out, deck->text_len + nf * 4)) {
        free(order);
        return MC_ERR_NOMEM;
    }
    size_t cursor = 0;
    mc_status st = MC_OK;
    for (size_t k = 0; k < nf; k++) {
        const mc_coord_field *f = order ? order[k] : &deck->fields[k];
        size_t idx = (size_t)(f - deck->fields);
        double v = mesh->xyz[idx], v0 = deck->orig_xyz[idx];
        if (f->offset < cursor || f->offset + f->length > deck->text_len) {
            st = MC_ERR_INVALID_ARG;
            break;
        }
        if (!mc_buf_put(out, deck->text + cursor, f->offset - cursor)) {
            st = MC_ERR_NOMEM;
            break;
        }
        cursor = f->offset + f->length;
        if (memcmp(&v, &v0, sizeof v) == 0) {
            if (!mc_buf_put(out, deck->text + f->offset, f->length)) {
                st = MC_ERR_NOMEM;
                break;
            }
            continue;
        }
        char t[40];
        int n = mc_format_real(v, f->width, nastran, t);
        if (n <= 0) {
            st = MC_ERR_NUMERIC;
            break;
        }
        size_t w = (size_t)n;
        for (unsigned i = 0; i < f->pad; i++)
            if (!mc_buf_put(out, " ", 1))
                st = MC_ERR_NOMEM;
        if (f->fixed) {
            /* keep the field's columns: exactly its width, or what the line held */
            size_t target = f->length >= f->width ? f->width : ((size_t)n > f->length ? (size_t)n : f->length);
            if (f->length > f->width)
                target = f->length;
            while (w < target) {
                if (!mc_buf_put(out, " ", 1)) {
                    st = MC_ERR_NOMEM;
                    break;
                }
                w++;
            }
        }
        if (st || !mc_buf_put(out, t, (size_t)n)) {
            st = st ? st : MC_ERR_NOMEM;
            break;
        }
    }
    free(order);
    if (st == MC_OK && !mc_buf_put(out, deck->text + cursor, deck->text_len - cursor))
        st = MC_ERR_NOMEM;
    return st;
}

mc_status mc_deck_write(mc_format fmt, const mc_mesh *mesh, mc_buf *out)
{
    if (!mesh || !out)
        return MC_ERR_INVALID_ARG;
    for (size_t i = 0; i < 3 * mesh->node_count; i++)
        if (!isfinite(mesh->xyz[i]))
            return MC_ERR_NUMERIC;
    switch (fmt) {
    case MC_FORMAT_LSDYNA: return mc_lsdyna_write(mesh, out);
    case MC_FORMAT_NASTRAN: return mc_nastran_write(mesh, out);
    case MC_FORMAT_ABAQUS: return mc_abaqus_write(mesh, out);
    default: return MC_ERR_INVALID_ARG;
    }
}

const char *mc_part_label(const mc_mesh *m, int64_t pid, char *tmp, size_t n)
{
    long k = mc_mesh_find_part(m, pid);
    if (k >= 0 && m->parts[k].name[0])
        return m->parts[k].name;
    snprintf(tmp, n, "part_%lld", (long long)pid);
    return tmp;
}
