/* Mesh model: growth of node/element/part/set arrays, id resolution, bounds.
 * Depends on mc/mesh.h and libc. */
#include "mc/mesh.h"
#include "diag.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const int type_nodes[MC_ELEM_TYPE_COUNT] = {3, 4, 6, 8, 4, 10, 6, 8, 20, 2};
static const char *const type_names[MC_ELEM_TYPE_COUNT] = {
    "tria3", "quad4", "tria6", "quad8", "tetra4", "tetra10", "penta6", "hexa8", "hexa20", "bar2"};

int mc_elem_type_node_count(mc_elem_type t)
{
    return (unsigned)t < MC_ELEM_TYPE_COUNT ? type_nodes[t] : 0;
}

const char *mc_elem_type_name(mc_elem_type t)
{
    return (unsigned)t < MC_ELEM_TYPE_COUNT ? type_names[t] : "invalid";
}

/* Grows *p (of elem bytes each) to hold at least need items; doubling keeps appends O(1). */
static int grow(void **p, size_t *cap, size_t need, size_t elem)
{
    if (need <= *cap)
        return 1;
    size_t n = *cap ? *cap : 64;
    while (n < need)
        n *= 2;
    if (n > (size_t)-1 / elem)
        return 0;
    void *q = realloc(*p, n * elem);
    if (!q)
        return 0;
    *p = q;
    *cap = n;
    return 1;
}

void mc_mesh_free(mc_mesh *m)
{
    if (!m)
        return;
    free(m->node_id);
    free(m->xyz);
    free(m->elem_id);
    free(m->elem_type);
    free(m->elem_part);
    free(m->elem_start);
    free(m->conn);
    free(m->parts);
    for (size_t i = 0; i < m->set_count; i++)
        free(m->sets[i].nodes);
    free(m->sets);
    memset(m, 0, sizeof *m);
}

mc_status mc_mesh_add_node(mc_mesh *m, int64_t id, double x, double y, double z, size_t *out_index)
{
    size_t cap = m->node_cap;
    if (m->node_count + 1 > cap) {
        size_t c1 = cap, c2 = cap;
        if (!grow((void **)&m->node_id, &c1, m->node_count + 1, sizeof *m->node_id))
            return MC_ERR_NOMEM;
        if (!grow((void **)&m->xyz, &c2, m->node_count + 1, 3 * sizeof *m->xyz))
            return MC_ERR_NOMEM;
        m->node_cap = c1 < c2 ? c1 : c2;
    }
    size_t i = m->node_count++;
    m->node_id[i] = id;
    m->xyz[3 * i] = x;
    m->xyz[3 * i + 1] = y;
    m->xyz[3 * i + 2] = z;
    if (out_index)
        *out_index = i;
    return MC_OK;
}

mc_status mc_mesh_add_elem(mc_mesh *m, int64_t id, mc_elem_type type, int64_t part, const int64_t *nodes)
{
    int nn = mc_elem_type_node_count(type);
    if (nn == 0 || !nodes)
        return MC_ERR_INVALID_ARG;
    if (m->elem_count + 1 > m->elem_cap) {
        size_t c1 = m->elem_cap, c2 = c1, c3 = c1, c4 = c1;
        if (!grow((void **)&m->elem_id, &c1, m->elem_count + 1, sizeof *m->elem_id) ||
            !grow((void **)&m->elem_type, &c2, m->elem_count + 1, sizeof *m->elem_type) ||
            !grow((void **)&m->elem_part, &c3, m->elem_count + 1, sizeof *m->elem_part) ||
            !grow((void **)&m->elem_start, &c4, m->elem_count + 2, sizeof *m->elem_start))
            return MC_ERR_NOMEM;
        size_t c = c1;
        if (c2 < c) c = c2;
        if (c3 < c) c = c3;
        if (c4 - 1 < c) c = c4 - 1;
        m->elem_cap = c;
    }
    if (!grow((void **)&m->conn, &m->conn_cap, m->conn_count + (size_t)nn, sizeof *m->conn))
        return MC_ERR_NOMEM;
    size_t e = m->elem_count++;
    m->elem_id[e] = id;
    m->elem_type[e] = (uint8_t)type;
    m->elem_part[e] = part;
    m->elem_start[e] = m->conn_count;
    memcpy(m->conn + m->conn_count, nodes, (size_t)nn * sizeof *nodes);
    m->conn_count += (size_t)nn;
    m->elem_start[e + 1] = m->conn_count;
    return MC_OK;
}

static void copy_name(char *dst, const char *src)
{
    size_t n = src ? strlen(src) : 0;
    if (n >= MC_NAME_MAX)
        n = MC_NAME_MAX - 1;
    if (n)
        memcpy(dst, src, n);
    dst[n] = 0;
}

long mc_mesh_find_part(const mc_mesh *m, int64_t id)
{
    for (size_t i = 0; i < m->part_count; i++)
        if (m->parts[i].id == id)
            return (long)i;
    return -1;
}

mc_status mc_mesh_add_part(mc_mesh *m, int64_t id, const char *name)
{
    long k = mc_mesh_find_part(m, id);
    if (k >= 0) {
        if (name && *name && !m->parts[k].name[0])
            copy_name(m->parts[k].name, name);
        return MC_OK;
    }
    if (!grow((void **)&m->parts, &m->part_cap, m->part_count + 1, sizeof *m->parts))
        return MC_ERR_NOMEM;
    mc_part *p = &m->parts[m->part_count++];
    p->id = id;
    copy_name(p->name, name);
    return MC_OK;
}

long mc_mesh_find_set(const mc_mesh *m, const char *name)
{
    for (size_t i = 0; i < m->set_count; i++)
        if (strcmp(m->sets[i].name, name) == 0)
            return (long)i;
    return -1;
}

mc_status mc_mesh_add_set(mc_mesh *m, int64_t id, const char *name, const size_t *nodes, size_t count)
{
    if (!grow((void **)&m->sets, &m->set_cap, m->set_count + 1, sizeof *m->sets))
        return MC_ERR_NOMEM;
    mc_node_set s;
    memset(&s, 0, sizeof s);
    s.id = id;
    copy_name(s.name, name);
    s.count = count;
    if (count) {
        s.nodes = malloc(count * sizeof *s.nodes);
        if (!s.nodes)
            return MC_ERR_NOMEM;
        memcpy(s.nodes, nodes, count * sizeof *nodes);
    }
    m->sets[m->set_count++] = s;
    return MC_OK;
}

/* --- id map: open addressing with a 64-bit mix, load factor <= 0.5 --- */

static size_t mix(int64_t k)
{
    uint64_t x = (uint64_t)k;
    x ^= x >> 33;
    x *= 0xff51afd7ed558ccdULL;
    x ^= x >> 33;
    x *= 0xc4ceb9fe1a85ec53ULL;
    x ^= x >> 33;
    return (size_t)x;
}

#define EMPTY_SLOT ((size_t)-1)

mc_status mc_id_map_build(mc_id_map *map, const int64_t *ids, size_t count, int64_t *out_duplicate)
{
    memset(map, 0, sizeof *map);
    size_t cap = 16;
    while (cap < 2 * count)
        cap *= 2;
    map->keys = malloc(cap * sizeof *map->keys);
    map->vals = malloc(cap * sizeof *map->vals);
    if (!map->keys || !map->vals) {
        mc_id_map_free(map);
        return MC_ERR_NOMEM;
    }
    map->cap = cap;
    for (size_t i = 0; i < cap; i++)
        map->vals[i] = EMPTY_SLOT;
    for (size_t i = 0; i < count; i++) {
        size_t h = mix(ids[i]) & (cap - 1);
        while (map->vals[h] != EMPTY_SLOT) {
            if (map->keys[h] == ids[i]) {
                if (out_duplicate)
                    *out_duplicate = ids[i];
                mc_id_map_free(map);
                return MC_ERR_FORMAT;
            }
            h = (h + 1) & (cap - 1);
        }
        map->keys[h] = ids[i];
        map->vals[h] = i;
    }
    map->count = count;
    return MC_OK;
}

long mc_id_map_find(const mc_id_map *map, int64_t id)
{
    if (!map->cap)
        return -1;
    size_t h = mix(id) & (map->cap - 1);
    while (map->vals[h] != EMPTY_SLOT) {
        if (map->keys[h] == id)
            return (long)map->vals[h];
        h = (h + 1) & (map->cap - 1);
    }
    return -1;
}

void mc_id_map_free(mc_id_map *map)
{
    if (!map)
        return;
    free(map->keys);
    free(map->vals);
    memset(map, 0, sizeof *map);
}

mc_status mc_mesh_resolve(mc_mesh *m, int resolve_set_ids, mc_diag *diag)
{
    for (size_t i = 0; i < 3 * m->node_count; i++)
        if (!isfinite(m->xyz[i]))
            return mc_diag_fail(diag, MC_ERR_FORMAT, 0, "node %lld has a non-finite coordinate",
                                (long long)m->node_id[i / 3]);
    mc_id_map map;
    int64_t dup = 0;
    mc_status st = mc_id_map_build(&map, m->node_id, m->node_count, &dup);
    if (st == MC_ERR_FORMAT)
        return mc_diag_fail(diag, st, 0, "duplicate node id %lld", (long long)dup);
    if (st)
        return st;
    for (size_t e = 0; e < m->elem_count; e++) {
        for (size_t k = m->elem_start[e]; k < m->elem_start[e + 1]; k++) {
            long ix = mc_id_map_find(&map, m->conn[k]);
            if (ix < 0) {
                int64_t missing = m->conn[k];
                mc_id_map_free(&map);
                return mc_diag_fail(diag, MC_ERR_FORMAT, 0, "element %lld references missing node %lld",
                                    (long long)m->elem_id[e], (long long)missing);
            }
            m->conn[k] = ix;
        }
    }
    if (resolve_set_ids) {
        for (size_t s = 0; s < m->set_count; s++) {
            mc_node_set *ns = &m->sets[s];
            size_t w = 0;
            for (size_t k = 0; k < ns->count; k++) {
                long ix = mc_id_map_find(&map, (int64_t)ns->nodes[k]);
                if (ix < 0) {
                    mc_diag_warn(diag, 0, "node set %s references missing node %lld; dropped", ns->name,
                                 (long long)ns->nodes[k]);
                    continue;
                }
                ns->nodes[w++] = (size_t)ix;
            }
            ns->count = w;
        }
    }
    mc_id_map_free(&map);
    /* duplicate element ids: a warning, as LS-PrePost and Patran do, unless they collide
     * within one element type family, which solvers reject: we only warn. */
    mc_id_map emap;
    st = mc_id_map_build(&emap, m->elem_id, m->elem_count, &dup);
    if (st == MC_ERR_FORMAT)
        return mc_diag_fail(diag, st, 0, "duplicate element id %lld", (long long)dup);
    mc_id_map_free(&emap);
    return st;
}

mc_status mc_mesh_bounds(const mc_mesh *m, double out_min[3], double out_max[3])
{
    if (!m || !m->node_count)
        return MC_ERR_INVALID_ARG;
    for (int k = 0; k < 3; k++)
        out_min[k] = out_max[k] = m->xyz[k];
    for (size_t i = 1; i < m->node_count; i++)
        for (int k = 0; k < 3; k++) {
            double v = m->xyz[3 * i + k];
            if (v < out_min[k]) out_min[k] = v;
            if (v > out_max[k]) out_max[k] = v;
        }
    return MC_OK;
}

static void *dup_mem(const void *p, size_t n)
{
    if (!n || !p)
        return NULL;
    void *q = malloc(n);
    if (q)
        memcpy(q, p, n);
    return q;
}

mc_status mc_mesh_copy(mc_mesh *dst, const mc_mesh *src)
{
    memset(dst, 0, sizeof *dst);
    dst->frame = src->frame;
    dst->node_count = dst->node_cap = src->node_count;
    dst->node_id = dup_mem(src->node_id, src->node_count * sizeof *src->node_id);
    dst->xyz = dup_mem(src->xyz, 3 * src->node_count * sizeof *src->xyz);
    dst->elem_count = dst->elem_cap = src->elem_count;
    dst->elem_id = dup_mem(src->elem_id, src->elem_count * sizeof *src->elem_id);
    dst->elem_type = dup_mem(src->elem_type, src->elem_count);
    dst->elem_part = dup_mem(src->elem_part, src->elem_count * sizeof *src->elem_part);
    dst->elem_start = dup_mem(src->elem_start, (src->elem_count + 1) * sizeof *src->elem_start);
    dst->conn_count = dst->conn_cap = src->conn_count;
    dst->conn = dup_mem(src->conn, src->conn_count * sizeof *src->conn);
    dst->part_count = dst->part_cap = src->part_count;
    dst->parts = dup_mem(src->parts, src->part_count * sizeof *src->parts);
    dst->set_count = dst->set_cap = src->set_count;
    dst->sets = dup_mem(src->sets, src->set_count * sizeof *src->sets);
    int ok = (!src->node_count || (dst->node_id && dst->xyz)) &&
             (!src->elem_count || (dst->elem_id && dst->elem_type && dst->elem_part && dst->conn)) &&
             (!src->part_count || dst->parts) && (!src->set_count || dst->sets);
    for (size_t i = 0; i < dst->set_count && dst->sets; i++) {
        dst->sets[i].nodes = dup_mem(src->sets[i].nodes, src->sets[i].count * sizeof(size_t));
        if (src->sets[i].count && !dst->sets[i].nodes)
            ok = 0;
    }
    if (!ok) {
        mc_mesh_free(dst);
        return MC_ERR_NOMEM;
    }
    return MC_OK;
}
