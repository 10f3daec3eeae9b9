// Image loading over OpenCV's imread (every entry catches everything) and PFM
// reading/writing by hand (a three-line header and raw floats).
// Depends on OpenCV 4 (imgcodecs) and io.h.
#include "image.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>
#include <utility>

#include "io.h"

extern "C" void mc_image_free(mc_image *im)
{
    if (!im)
        return;
    std::free(im->data);
    std::memset(im, 0, sizeof *im);
}

extern "C" mc_plane mc_image_plane(const mc_image *im, int c)
{
    mc_plane p;
    p.w = im->w;
    p.h = im->h;
    p.stride = (size_t)im->w;
    p.data = im->data + (size_t)c * im->w * im->h;
    return p;
}

extern "C" mc_status mc_image_load(const char *path, mc_image *out, char *msg, size_t cap)
{
    std::memset(out, 0, sizeof *out);
    try {
        unsigned char *bytes;
        size_t len;
        mc_status st = mc_io_read_file(path, (size_t)1 << 30, &bytes, &len, msg, cap);
        if (st)
            return st;
        if (len == 0) {
            std::free(bytes);
            std::snprintf(msg, cap, "%s: the file is empty", path);
            return MC_ERR_FORMAT;
        }
        cv::Mat raw(1, (int)len, CV_8U, bytes);
        cv::Mat m = cv::imdecode(raw, cv::IMREAD_UNCHANGED);
        std::free(bytes);
        if (m.empty()) {
            std::snprintf(msg, cap, "%s: not an image OpenCV can decode (corrupt or unknown format)", path);
            return MC_ERR_FORMAT;
        }
        if (m.dims != 2 || m.cols < 8 || m.rows < 8) {
            std::snprintf(msg, cap, "%s: the image is %dx%d; at least 8x8 is needed", path, m.cols, m.rows);
            return MC_ERR_FORMAT;
        }
        int nc = m.channels();
        double scale = m.depth() == CV_16U ? 1.0 / 65535 : m.depth() == CV_8U ? 1.0 / 255 : 1.0;
        cv::Mat f;
        m.convertTo(f, CV_32F, scale);
        out->w = m.cols;
        out->h = m.rows;
        out->channels = nc;
        out->has_alpha = nc == 2 || nc == 4;
        out->data = (float *)std::malloc(sizeof(float) * (size_t)nc * m.cols * m.rows);
        if (!out->data)
            return MC_ERR_NOMEM;
        // OpenCV keeps BGR(A); morphcam's planes are RGB(A)
        for (int c = 0; c < nc; c++) {
            int src = (nc >= 3 && c < 3) ? 2 - c : c;
            float *dst = out->data + (size_t)c * m.cols * m.rows;
            for (int y = 0; y < m.rows; y++) {
                const float *row = f.ptr<float>(y);
                for (int x = 0; x < m.cols; x++) {
                    float v = row[(size_t)x * nc + src];
                    dst[(size_t)y * m.cols + x] = std::isfinite(v) ? v : 0.0f;
                }
            }
        }
        return MC_OK;
    } catch (const std::exception &e) {
        mc_image_free(out);
        std::snprintf(msg, cap, "%s: %s", path, e.what());
        return MC_ERR_FORMAT;
    } catch (...) {
        mc_image_free(out);
        std::snprintf(msg, cap, "%s: the image could not be read", path);
        return MC_ERR_FORMAT;
    }
}

extern "C" mc_status mc_pfm_write(const char *path, const mc_plane *p, int count, char *msg, size_t cap)
{
    if (!p || (count != 1 && count != 3))
        return MC_ERR_INVALID_ARG;
    try {
        int w = p[0].w, h = p[0].h;
        char hdr[64];
        int hl = std::snprintf(hdr, sizeof hdr, "%s\n%d %d\n-1.0\n", count == 3 ? "PF" : "Pf", w, h);
        std::string buf(hdr, (size_t)hl);
        buf.reserve((size_t)hl + sizeof(float) * (size_t)count * w * h);
        for (int y = h - 1; y >= 0; y--)
            for (int x = 0; x < w; x++)
                for (int c = 0; c < count; c++) {
                    float v = p[c].data[(size_t)y * p[c].stride + x];
                    buf.append(reinterpret_cast<const char *>(&v), sizeof v); // x86-64 is little-endian
                }
        return mc_io_write_atomic(path, buf.data(), buf.size(), msg, cap);
    } catch (...) {
        std::snprintf(msg, cap, "%s: out of memory", path);
        return MC_ERR_NOMEM;
    }
}

extern "C" mc_status mc_pfm_read(const char *path, mc_plane *out, char *msg, size_t cap)
{
    std::memset(out, 0, sizeof *out);
    unsigned char *b;
    size_t len;
    mc_status st = mc_io_read_file(path, (size_t)1 << 31, &b, &len, msg, cap);
    if (st)
        return st;
    int nc = 0, w = 0, h = 0, pos = 0;
    double scale = 0;
    if (len > 2 && b[0] == 'P' && (b[1] == 'F' || b[1] == 'f'))
        nc = b[1] == 'F' ? 3 : 1;
    if (!nc || std::sscanf((const char *)b + 2, " %d %d %lf%n", &w, &h, &scale, &pos) != 3 || w <= 0 || h <= 0 ||
        w > 100000 || h > 100000 || scale == 0) {
        std::free(b);
        std::snprintf(msg, cap, "%s:1: not a Portable Float Map header (PF or Pf, width height, scale)", path);
        return MC_ERR_FORMAT;
    }
    size_t off = 2 + (size_t)pos + 1; // one whitespace byte after the scale
    size_t need = sizeof(float) * (size_t)nc * w * h;
    if (off > len || len - off < need) {
        std::free(b);
        std::snprintf(msg, cap, "%s: %zu bytes of pixels, %zu needed (truncated?)", path, off > len ? 0 : len - off, need);
        return MC_ERR_FORMAT;
    }
    out->data = (float *)std::malloc(sizeof(float) * (size_t)w * h);
    if (!out->data) {
        std::free(b);
        return MC_ERR_NOMEM;
    }
    out->w = w;
    out->h = h;
    out->stride = (size_t)w;
    int big = scale > 0;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            unsigned char q[4];
            std::memcpy(q, b + off + sizeof(float) * (((size_t)(h - 1 - y) * w + x) * nc), 4);
            if (big) {
                std::swap(q[0], q[3]);
                std::swap(q[1], q[2]);
            }
            float v;
            std::memcpy(&v, q, 4);
            out->data[(size_t)y * w + x] = std::isfinite(v) ? v : 0.0f;
        }
    std::free(b);
    return MC_OK;
}

namespace {
cv::Mat to_bgr8(const mc_plane *rgb)
{
    cv::Mat m(rgb[0].h, rgb[0].w, CV_8UC3);
    for (int y = 0; y < m.rows; y++) {
        unsigned char *row = m.ptr<unsigned char>(y);
        for (int x = 0; x < m.cols; x++)
            for (int k = 0; k < 3; k++) {
                float v = rgb[2 - k].data[(size_t)y * rgb[2 - k].stride + x];
                row[3 * x + k] = (unsigned char)std::lround(255 * (v < 0 ? 0 : v > 1 ? 1 : v));
            }
    }
    return m;
}
} // namespace

extern "C" mc_status mc_planes_jpeg_roundtrip(mc_plane *rgb, int quality)
{
    if (!rgb || quality < 1 || quality > 100)
        return MC_ERR_INVALID_ARG;
    try {
        cv::Mat m = to_bgr8(rgb);
        std::vector<unsigned char> buf;
        std::vector<int> prm = {cv::IMWRITE_JPEG_QUALITY, quality};
        if (!cv::imencode(".jpg", m, buf, prm))
            return MC_ERR_IO;
        cv::Mat d = cv::imdecode(buf, cv::IMREAD_COLOR);
        if (d.empty())
            return MC_ERR_IO;
        for (int y = 0; y < d.rows; y++) {
            const unsigned char *row = d.ptr<unsigned char>(y);
            for (int x = 0; x < d.cols; x++)
                for (int k = 0; k < 3; k++)
                    rgb[2 - k].data[(size_t)y * rgb[2 - k].stride + x] = row[3 * x + k] / 255.0f;
        }
        return MC_OK;
    } catch (...) {
        return MC_ERR_IO;
    }
}

extern "C" mc_status mc_planes_write_png(const char *path, const mc_plane *rgb, char *msg, size_t cap)
{
    try {
        cv::Mat m = to_bgr8(rgb);
        std::vector<unsigned char> buf;
        if (!cv::imencode(".png", m, buf)) {
            std::snprintf(msg, cap, "%s: PNG encoding failed", path);
            return MC_ERR_IO;
        }
        return mc_io_write_atomic(path, buf.data(), buf.size(), msg, cap);
    } catch (...) {
        std::snprintf(msg, cap, "%s: PNG encoding failed", path);
        return MC_ERR_IO;
    }
}
