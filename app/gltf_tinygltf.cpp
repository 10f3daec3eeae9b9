// glTF adapter: morphcam meshes to and from tinygltf models. C++ stays in this file;
// every entry catches everything. Depends on tinygltf 2.7 and nlohmann-json.
#include "gltf.h"

#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

void set_message(char *m, size_t cap, const std::string &s)
{
    if (!m || !cap)
        return;
    std::snprintf(m, cap, "%s", s.c_str());
}

tinygltf::Value to_value(const nlohmann::json &j)
{
    if (j.is_object()) {
        tinygltf::Value::Object o;
        for (auto it = j.begin(); it != j.end(); ++it)
            o[it.key()] = to_value(it.value());
        return tinygltf::Value(std::move(o));
    }
    if (j.is_array()) {
        tinygltf::Value::Array a;
        for (const auto &e : j)
            a.push_back(to_value(e));
        return tinygltf::Value(std::move(a));
    }
    if (j.is_boolean())
        return tinygltf::Value(j.get<bool>());
    if (j.is_number_integer())
        return tinygltf::Value(static_cast<int>(j.get<long long>()));
    if (j.is_number())
        return tinygltf::Value(j.get<double>());
    if (j.is_string())
        return tinygltf::Value(j.get<std::string>());
    return tinygltf::Value();
}

void align4(std::vector<unsigned char> &b)
{
    while (b.size() % 4)
        b.push_back(0);
}

template <typename T> size_t append(std::vector<unsigned char> &b, const std::vector<T> &v)
{
    align4(b);
    size_t off = b.size();
    const unsigned char *p = reinterpret_cast<const unsigned char *>(v.data());
    b.insert(b.end(), p, p + v.size() * sizeof(T));
    return off;
}

mc_status write_impl(const mc_mesh *m, const mc_gltf_write_options *opt, mc_buf *out, char *msg, size_t cap)
{
    double unit = opt && opt->unit_m > 0 ? opt->unit_m : (m->frame.unit_m > 0 ? m->frame.unit_m : 0.001);
    int up = opt && opt->up_axis >= 0 ? opt->up_axis : m->frame.up_axis;
    if (up < 0)
        up = 2;
    auto to_gltf = [&](const double *x, float *o) {
        double X = x[0] * unit, Y = x[1] * unit, Z = x[2] * unit;
        if (up == 2) { // z up: (x, y, z) -> (x, z, -y)
            o[0] = (float)X; o[1] = (float)Z; o[2] = (float)-Y;
        } else if (up == 0) { // x up: (x, y, z) -> (y, x, -z)
            o[0] = (float)Y; o[1] = (float)X; o[2] = (float)-Z;
        } else {
            o[0] = (float)X; o[1] = (float)Y; o[2] = (float)Z;
        }
    };
    tinygltf::Model model;
    model.asset.version = "2.0";
    model.asset.generator = "morphcam";
    if (opt && opt->extras_json && *opt->extras_json) {
        nlohmann::json j = nlohmann::json::parse(opt->extras_json, nullptr, false);
        if (j.is_discarded() || !j.is_object()) {
            set_message(msg, cap, "extras are not a JSON object");
            return MC_ERR_FORMAT;
        }
        model.asset.extras = to_value(j);
    }
    tinygltf::Material mat;
    mat.name = "clay";
    mat.pbrMetallicRoughness.baseColorFactor = {0.85, 0.85, 0.82, 1.0};
    mat.pbrMetallicRoughness.metallicFactor = 0.0;
    mat.pbrMetallicRoughness.roughnessFactor = 0.6;
    mat.doubleSided = true; // shells are seen from both sides
    model.materials.push_back(mat);
    tinygltf::Mesh gm;
    gm.name = "body";
    std::vector<unsigned char> bin;
    // one primitive per part, in part order; elements of unknown parts go last
    std::vector<int64_t> part_ids;
    for (size_t p = 0; p < m->part_count; p++)
        part_ids.push_back(m->parts[p].id);
    std::map<int64_t, size_t> part_index;
    for (size_t p = 0; p < part_ids.size(); p++)
        part_index[part_ids[p]] = p;
    std::vector<std::vector<size_t>> elems(part_ids.size());
    for (size_t e = 0; e < m->elem_count; e++) {
        int t = m->elem_type[e];
        if (t != MC_ELEM_TRIA3 && t != MC_ELEM_QUAD4 && t != MC_ELEM_TRIA6 && t != MC_ELEM_QUAD8)
            continue;
        auto it = part_index.find(m->elem_part[e]);
        size_t p;
        if (it == part_index.end()) {
            p = part_ids.size();
            part_ids.push_back(m->elem_part[e]);
            part_index[m->elem_part[e]] = p;
            elems.emplace_back();
        } else {
            p = it->second;
        }
        elems[p].push_back(e);
    }
    std::vector<int32_t> remap(m->node_count, -1);
    // where each node first appears (primitive, vertex): node sets are kept by it
    std::vector<int32_t> first_prim(m->node_count, -1), first_vert(m->node_count, -1);
    // parts named wheel_* become their own meshes and nodes (a pivot at the hub)
    std::vector<tinygltf::Mesh> wheel_meshes;
    std::vector<std::array<double, 3>> wheel_centres;
    for (size_t p = 0; p < part_ids.size(); p++) {
        if (elems[p].empty())
            continue;
        long pk = mc_mesh_find_part(m, part_ids[p]);
        bool wheel = pk >= 0 && std::strncmp(m->parts[pk].name, "wheel_", 6) == 0;
        std::vector<float> pos, nrm;
        std::vector<uint32_t> idx;
        std::vector<size_t> used;
        for (size_t e : elems[p]) {
            const int64_t *c = m->conn + m->elem_start[e];
            int t = m->elem_type[e];
            int nc = (t == MC_ELEM_TRIA3 || t == MC_ELEM_TRIA6) ? 3 : 4;
            uint32_t v[4];
            for (int k = 0; k < nc; k++) {
                size_t n = (size_t)c[k];
                if (remap[n] < 0) {
                    remap[n] = (int32_t)used.size();
                    if (first_prim[n] < 0 && !wheel) {
                        first_prim[n] = (int32_t)gm.primitives.size();
                        first_vert[n] = remap[n];
                    }
                    used.push_back(n);
                    float g[3];
                    to_gltf(m->xyz + 3 * n, g);
                    pos.insert(pos.end(), g, g + 3);
                }
                v[k] = (uint32_t)remap[n];
            }
            idx.push_back(v[0]); idx.push_back(v[1]); idx.push_back(v[2]);
            if (nc == 4) {
                idx.push_back(v[0]); idx.push_back(v[2]); idx.push_back(v[3]);
            }
        }
        for (size_t n : used)
            remap[n] = -1;
        std::array<double, 3> centre = {0, 0, 0};
        if (wheel) { // vertices relative to the bounding box's centre, the node's translation
            float lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
            for (size_t i = 0; i < pos.size(); i += 3)
                for (int k = 0; k < 3; k++) {
                    lo[k] = std::fmin(lo[k], pos[i + k]);
                    hi[k] = std::fmax(hi[k], pos[i + k]);
                }
            for (int k = 0; k < 3; k++)
                centre[k] = 0.5 * ((double)lo[k] + (double)hi[k]);
            for (size_t i = 0; i < pos.size(); i += 3)
                for (int k = 0; k < 3; k++)
                    pos[i + k] = (float)((double)pos[i + k] - centre[k]);
        }
        // area-weighted vertex normals within the part
        std::vector<double> acc(pos.size(), 0.0);
        for (size_t i = 0; i + 2 < idx.size(); i += 3) {
            const float *a = &pos[3 * idx[i]], *b = &pos[3 * idx[i + 1]], *c = &pos[3 * idx[i + 2]];
            double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
            double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
            for (int k = 0; k < 3; k++)
                for (int q = 0; q < 3; q++)
                    acc[3 * idx[i + k] + q] += n[q];
        }
        nrm.resize(pos.size());
        for (size_t i = 0; i < pos.size(); i += 3) {
            double l = std::sqrt(acc[i] * acc[i] + acc[i + 1] * acc[i + 1] + acc[i + 2] * acc[i + 2]);
            if (l > 0) {
                nrm[i] = (float)(acc[i] / l); nrm[i + 1] = (float)(acc[i + 1] / l); nrm[i + 2] = (float)(acc[i + 2] / l);
            } else { // a degenerate fan: any unit vector keeps the accessor valid
                nrm[i] = 0; nrm[i + 1] = 1; nrm[i + 2] = 0;
            }
        }
        float mn[3] = {INFINITY, INFINITY, INFINITY}, mx[3] = {-INFINITY, -INFINITY, -INFINITY};
        for (size_t i = 0; i < pos.size(); i += 3)
            for (int k = 0; k < 3; k++) {
                mn[k] = std::fmin(mn[k], pos[i + k]);
                mx[k] = std::fmax(mx[k], pos[i + k]);
            }
        size_t vcount = pos.size() / 3;
        auto add_view = [&](size_t off, size_t len, int target) {
            tinygltf::BufferView bv;
            bv.buffer = 0;
            bv.byteOffset = off;
            bv.byteLength = len;
            bv.target = target;
            model.bufferViews.push_back(bv);
            return (int)model.bufferViews.size() - 1;
        };
        size_t po = append(bin, pos);
        int pv = add_view(po, pos.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER);
        size_t no = append(bin, nrm);
        int nv = add_view(no, nrm.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER);
        size_t io = append(bin, idx);
        int iv = add_view(io, idx.size() * 4, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
        tinygltf::Accessor ap;
        ap.bufferView = pv;
        ap.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
        ap.count = vcount;
        ap.type = TINYGLTF_TYPE_VEC3;
        ap.minValues = {mn[0], mn[1], mn[2]};
        ap.maxValues = {mx[0], mx[1], mx[2]};
        model.accessors.push_back(ap);
        tinygltf::Accessor an = ap;
        an.bufferView = nv;
        an.minValues.clear();
        an.maxValues.clear();
        model.accessors.push_back(an);
        tinygltf::Accessor ai;
        ai.bufferView = iv;
        ai.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
        ai.count = idx.size();
        ai.type = TINYGLTF_TYPE_SCALAR;
        model.accessors.push_back(ai);
        tinygltf::Primitive prim;
        int base = (int)model.accessors.size() - 3;
        prim.attributes["POSITION"] = base;
        prim.attributes["NORMAL"] = base + 1;
        prim.indices = base + 2;
        prim.material = 0;
        prim.mode = TINYGLTF_MODE_TRIANGLES;
        tinygltf::Value::Object pe;
        pe["part_id"] = tinygltf::Value((int)part_ids[p]);
        long k = mc_mesh_find_part(m, part_ids[p]);
        std::string pname = (k >= 0 && m->parts[k].name[0]) ? m->parts[k].name : "part_" + std::to_string(part_ids[p]);
        pe["part_name"] = tinygltf::Value(pname);
        prim.extras = tinygltf::Value(std::move(pe));
        if (wheel) {
            tinygltf::Mesh wm;
            wm.name = pname;
            wm.primitives.push_back(prim);
            wheel_meshes.push_back(std::move(wm));
            wheel_centres.push_back(centre);
        } else {
            gm.primitives.push_back(prim);
        }
    }
    if (gm.primitives.empty() && wheel_meshes.empty()) {
        set_message(msg, cap, "the mesh has no shell elements to draw");
        return MC_ERR_INVALID_ARG;
    }
    if (m->set_count) {
        // node sets as [primitive, vertex, primitive, vertex, ...] in the mesh's extras
        tinygltf::Value::Object sets;
        for (size_t k = 0; k < m->set_count; k++) {
            const mc_node_set *ns = &m->sets[k];
            tinygltf::Value::Array pairs;
            for (size_t q = 0; q < ns->count; q++) {
                size_t n = ns->nodes[q];
                if (first_prim[n] < 0)
                    continue; // a node no shell uses
                pairs.push_back(tinygltf::Value(first_prim[n]));
                pairs.push_back(tinygltf::Value(first_vert[n]));
            }
            sets[ns->name] = tinygltf::Value(std::move(pairs));
        }
        tinygltf::Value::Object me;
        me["morphcam_node_sets"] = tinygltf::Value(std::move(sets));
        gm.extras = tinygltf::Value(std::move(me));
    }
    tinygltf::Buffer buf;
    align4(bin);
    buf.data = std::move(bin);
    model.buffers.push_back(std::move(buf));
    tinygltf::Scene scene;
    scene.name = "morphcam";
    if (!gm.primitives.empty()) {
        model.meshes.push_back(gm);
        tinygltf::Node node;
        node.name = "body";
        node.mesh = 0;
        model.nodes.push_back(node);
        scene.nodes.push_back(0);
    }
    for (size_t w = 0; w < wheel_meshes.size(); w++) {
        tinygltf::Node node;
        node.name = wheel_meshes[w].name;
        node.mesh = (int)model.meshes.size();
        node.translation = {wheel_centres[w][0], wheel_centres[w][1], wheel_centres[w][2]};
        model.meshes.push_back(std::move(wheel_meshes[w]));
        scene.nodes.push_back((int)model.nodes.size());
        model.nodes.push_back(node);
    }
    model.scenes.push_back(scene);
    model.defaultScene = 0;
    std::ostringstream os;
    tinygltf::TinyGLTF g;
    bool binary = opt ? opt->binary != 0 : true;
    if (!g.WriteGltfSceneToStream(&model, os, !binary, binary)) {
        set_message(msg, cap, "tinygltf could not write the model");
        return MC_ERR_IO;
    }
    std::string s = os.str();
    out->len = 0;
    if (!mc_buf_put(out, s.data(), s.size()))
        return MC_ERR_NOMEM;
    return MC_OK;
}

void mat_mul(const double *a, const double *b, double *o)
{
    double r[16];
    for (int c = 0; c < 4; c++)
        for (int rr = 0; rr < 4; rr++) {
            double s = 0;
            for (int k = 0; k < 4; k++)
                s += a[k * 4 + rr] * b[c * 4 + k];
            r[c * 4 + rr] = s;
        }
    std::memcpy(o, r, sizeof r);
}

void local_matrix(const tinygltf::Node &n, double *m)
{
    if (n.matrix.size() == 16) {
        for (int i = 0; i < 16; i++)
            m[i] = n.matrix[i];
        return;
    }
    double t[3] = {0, 0, 0}, s[3] = {1, 1, 1}, q[4] = {0, 0, 0, 1};
    for (size_t i = 0; i < n.translation.size() && i < 3; i++) t[i] = n.translation[i];
    for (size_t i = 0; i < n.scale.size() && i < 3; i++) s[i] = n.scale[i];
    for (size_t i = 0; i < n.rotation.size() && i < 4; i++) q[i] = n.rotation[i];
    double x = q[0], y = q[1], z = q[2], w = q[3];
    double R[9] = {1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w),
                   2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w),
                   2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y)};
    for (int c = 0; c < 3; c++)
        for (int r = 0; r < 3; r++)
            m[c * 4 + r] = R[c * 3 + r] * s[c];
    m[3] = m[7] = m[11] = 0;
    m[12] = t[0]; m[13] = t[1]; m[14] = t[2]; m[15] = 1;
}

struct reader {
    const tinygltf::Model &g;
    mc_mesh *m;
    int64_t next_part = 1, next_elem = 1;
    std::string err;
    std::vector<char> mesh_done; // node sets are read from a mesh's first instance only
};

bool read_accessor_vec3(const tinygltf::Model &g, int ai, std::vector<double> &out, std::string &err)
{
    if (ai < 0 || ai >= (int)g.accessors.size()) { err = "bad accessor index"; return false; }
    const auto &a = g.accessors[ai];
    if (a.type != TINYGLTF_TYPE_VEC3 || a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT || a.bufferView < 0 ||
        a.bufferView >= (int)g.bufferViews.size()) {
        err = "POSITION is not a float VEC3 accessor with a buffer view";
        return false;
    }
    const auto &bv = g.bufferViews[a.bufferView];
    if (bv.buffer < 0 || bv.buffer >= (int)g.buffers.size()) { err = "bad buffer index"; return false; }
    const auto &b = g.buffers[bv.buffer];
    size_t stride = bv.byteStride ? bv.byteStride : 12;
    size_t start = bv.byteOffset + a.byteOffset;
    if (a.count && (start + (a.count - 1) * stride + 12 > b.data.size() || start + (a.count - 1) * stride + 12 > bv.byteOffset + bv.byteLength)) {
        err = "POSITION accessor runs past its buffer";
        return false;
    }
    out.resize(a.count * 3);
    for (size_t i = 0; i < a.count; i++) {
        float f[3];
        std::memcpy(f, b.data.data() + start + i * stride, 12);
        for (int k = 0; k < 3; k++) {
            if (!std::isfinite(f[k])) { err = "non-finite vertex position"; return false; }
            out[3 * i + k] = f[k];
        }
    }
    return true;
}

bool read_indices(const tinygltf::Model &g, int ai, size_t vcount, std::vector<uint32_t> &out, std::string &err)
{
    if (ai < 0) {
        out.resize(vcount);
        for (size_t i = 0; i < vcount; i++) out[i] = (uint32_t)i;
        return true;
    }
    if (ai >= (int)g.accessors.size()) { err = "bad index accessor"; return false; }
    const auto &a = g.accessors[ai];
    if (a.bufferView < 0 || a.bufferView >= (int)g.bufferViews.size()) { err = "index accessor without buffer view"; return false; }
    const auto &bv = g.bufferViews[a.bufferView];
    if (bv.buffer < 0 || bv.buffer >= (int)g.buffers.size()) { err = "bad buffer index"; return false; }
    const auto &b = g.buffers[bv.buffer];
    size_t cs = a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ? 1 : a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 2 : a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT ? 4 : 0;
    if (!cs) { err = "indices are not unsigned integers"; return false; }
    size_t stride = bv.byteStride ? bv.byteStride : cs, start = bv.byteOffset + a.byteOffset;
    if (a.count && start + (a.count - 1) * stride + cs > b.data.size()) { err = "index accessor runs past its buffer"; return false; }
    out.resize(a.count);
    for (size_t i = 0; i < a.count; i++) {
        const unsigned char *p = b.data.data() + start + i * stride;
        uint32_t v = cs == 1 ? p[0] : cs == 2 ? (uint32_t)(p[0] | p[1] << 8) : (uint32_t)(p[0] | p[1] << 8 | p[2] << 16 | (uint32_t)p[3] << 24);
        if (v >= vcount) { err = "index out of range"; return false; }
        out[i] = v;
    }
    return true;
}

bool visit(reader &r, int ni, const double *parent, int depth)
{
    if (ni < 0 || ni >= (int)r.g.nodes.size() || depth > 64) { r.err = "bad node hierarchy"; return false; }
    const auto &n = r.g.nodes[ni];
    double lm[16], wm[16];
    local_matrix(n, lm);
    mat_mul(parent, lm, wm);
    if (n.mesh >= 0) {
        if (n.mesh >= (int)r.g.meshes.size()) { r.err = "bad mesh index"; return false; }
        const auto &gm = r.g.meshes[n.mesh];
        std::vector<long> prim_base(gm.primitives.size(), -1);
        for (size_t pi = 0; pi < gm.primitives.size(); pi++) {
            const auto &pr = gm.primitives[pi];
            if (pr.mode != TINYGLTF_MODE_TRIANGLES && pr.mode != -1)
                continue;
            auto it = pr.attributes.find("POSITION");
            if (it == pr.attributes.end())
                continue;
            std::vector<double> pos;
            std::vector<uint32_t> idx;
            if (!read_accessor_vec3(r.g, it->second, pos, r.err) || !read_indices(r.g, pr.indices, pos.size() / 3, idx, r.err))
                return false;
            size_t base = r.m->node_count;
            prim_base[pi] = (long)base;
            for (size_t v = 0; v < pos.size() / 3; v++) {
                const double *x = &pos[3 * v];
                double w[3];
                for (int k = 0; k < 3; k++)
                    w[k] = wm[k] * x[0] + wm[4 + k] * x[1] + wm[8 + k] * x[2] + wm[12 + k];
                if (mc_mesh_add_node(r.m, (int64_t)r.m->node_count + 1, w[0], w[1], w[2], nullptr))
                    return false;
            }
            int64_t part = r.next_part++;
            std::string nm = gm.name.empty() ? "mesh" + std::to_string(n.mesh) : gm.name;
            if (pr.extras.Has("part_name") && pr.extras.Get("part_name").IsString())
                nm = pr.extras.Get("part_name").Get<std::string>();
            else if (gm.primitives.size() > 1)
                nm += "_" + std::to_string(pi);
            mc_mesh_add_part(r.m, part, nm.c_str());
            for (size_t i = 0; i + 2 < idx.size(); i += 3) {
                int64_t t[3] = {(int64_t)(base + idx[i]), (int64_t)(base + idx[i + 1]), (int64_t)(base + idx[i + 2])};
                if (mc_mesh_add_elem(r.m, r.next_elem++, MC_ELEM_TRIA3, part, t))
                    return false;
            }
        }
        if (r.mesh_done.size() < r.g.meshes.size())
            r.mesh_done.resize(r.g.meshes.size(), 0);
        if (!r.mesh_done[n.mesh] && gm.extras.Has("morphcam_node_sets") && gm.extras.Get("morphcam_node_sets").IsObject()) {
            r.mesh_done[n.mesh] = 1;
            const tinygltf::Value &sets = gm.extras.Get("morphcam_node_sets");
            for (const auto &key : sets.Keys()) {
                const tinygltf::Value &pairs = sets.Get(key);
                if (!pairs.IsArray() || key.size() >= MC_NAME_MAX)
                    continue;
                std::vector<size_t> nodes;
                for (size_t q = 0; q + 1 < pairs.ArrayLen(); q += 2) {
                    const tinygltf::Value &a = pairs.Get((int)q), &b = pairs.Get((int)q + 1);
                    if (!a.IsInt() || !b.IsInt())
                        continue;
                    int p = a.Get<int>(), v = b.Get<int>();
                    if (p < 0 || p >= (int)prim_base.size() || prim_base[p] < 0 || v < 0)
                        continue;
                    size_t idx = (size_t)prim_base[p] + (size_t)v;
                    size_t end = p + 1 < (int)prim_base.size() && prim_base[p + 1] >= 0 ? (size_t)prim_base[p + 1]
                                                                                      : r.m->node_count;
                    if (idx < end)
                        nodes.push_back(idx);
                }
                mc_mesh_add_set(r.m, (int64_t)r.m->set_count + 1, key.c_str(), nodes.data(), nodes.size());
            }
        }
    }
    for (int c : n.children)
        if (!visit(r, c, wm, depth + 1))
            return false;
    return true;
}

} // namespace

extern "C" mc_status mc_gltf_write(const mc_mesh *mesh, const mc_gltf_write_options *opt, mc_buf *out, char *message,
                                   size_t message_cap)
{
    if (!mesh || !out)
        return MC_ERR_INVALID_ARG;
    try {
        return write_impl(mesh, opt, out, message, message_cap);
    } catch (const std::bad_alloc &) {
        return MC_ERR_NOMEM;
    } catch (const std::exception &e) {
        set_message(message, message_cap, e.what());
        return MC_ERR_IO;
    } catch (...) {
        set_message(message, message_cap, "unknown error in the glTF writer");
        return MC_ERR_IO;
    }
}

extern "C" mc_status mc_gltf_read(const unsigned char *data, size_t len, const char *base_dir, mc_mesh *out,
                                  char *message, size_t message_cap)
{
    if (!data || !out)
        return MC_ERR_INVALID_ARG;
    try {
        tinygltf::Model g;
        tinygltf::TinyGLTF loader;
        std::string err, warn;
        bool ok;
        if (len >= 4 && std::memcmp(data, "glTF", 4) == 0)
            ok = loader.LoadBinaryFromMemory(&g, &err, &warn, data, (unsigned int)len, base_dir ? base_dir : "");
        else
            ok = loader.LoadASCIIFromString(&g, &err, &warn, reinterpret_cast<const char *>(data), (unsigned int)len,
                                            base_dir ? base_dir : "");
        if (!ok) {
            set_message(message, message_cap, err.empty() ? "not a glTF file" : err);
            return MC_ERR_FORMAT;
        }
        reader r{g, out, 1, 1, std::string(), {}};
        double id[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
        std::vector<int> roots;
        if (!g.scenes.empty()) {
            int s = g.defaultScene >= 0 && g.defaultScene < (int)g.scenes.size() ? g.defaultScene : 0;
            roots = g.scenes[s].nodes;
        } else {
            for (size_t i = 0; i < g.nodes.size(); i++) roots.push_back((int)i);
        }
        for (int n : roots)
            if (!visit(r, n, id, 0)) {
                mc_mesh_free(out);
                set_message(message, message_cap, r.err.empty() ? "out of memory" : r.err);
                return r.err.empty() ? MC_ERR_NOMEM : MC_ERR_FORMAT;
            }
        if (out->node_count == 0) {
            set_message(message, message_cap, "no triangle primitives in the glTF scene");
            mc_mesh_free(out);
            return MC_ERR_FORMAT;
        }
        out->frame.unit_m = 1.0;
        out->frame.up_axis = 1;
        return MC_OK;
    } catch (const std::bad_alloc &) {
        mc_mesh_free(out);
        return MC_ERR_NOMEM;
    } catch (const std::exception &e) {
        mc_mesh_free(out);
        set_message(message, message_cap, e.what());
        return MC_ERR_FORMAT;
    } catch (...) {
        mc_mesh_free(out);
        set_message(message, message_cap, "unknown error in the glTF reader");
        return MC_ERR_FORMAT;
    }
}
