// Canvas adapter over OpenCV's drawing and PNG encoder. Every entry catches
// everything. Depends on OpenCV 4 (core, imgproc, imgcodecs) and io.h.
#include "draw.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <vector>

#include "io.h"

struct mc_canvas {
    cv::Mat img;
};

namespace {
// sub-pixel drawing: OpenCV's shift argument takes fixed-point coordinates
const int SHIFT = 4;
cv::Point fp(double x, double y) { return cv::Point((int)std::lround(x * 16), (int)std::lround(y * 16)); }
cv::Scalar bgr(mc_rgb c) { return cv::Scalar(c.b, c.g, c.r); }
} // namespace

extern "C" mc_canvas *mc_canvas_create(int w, int h, mc_rgb bg)
{
    if (w <= 0 || h <= 0 || w > 30000 || h > 30000)
        return nullptr;
    try {
        mc_canvas *c = new mc_canvas;
        c->img = cv::Mat(h, w, CV_8UC3, bgr(bg));
        return c;
    } catch (...) {
        return nullptr;
    }
}

extern "C" mc_canvas *mc_canvas_from_planes(const float *const *planes, int count, int w, int h, size_t stride)
{
    if (!planes || (count != 1 && count != 3) || w <= 0 || h <= 0)
        return nullptr;
    try {
        mc_canvas *c = new mc_canvas;
        c->img = cv::Mat(h, w, CV_8UC3);
        for (int y = 0; y < h; y++) {
            unsigned char *row = c->img.ptr<unsigned char>(y);
            for (int x = 0; x < w; x++)
                for (int k = 0; k < 3; k++) {
                    float v = planes[count == 3 ? 2 - k : 0][(size_t)y * stride + x];
                    row[3 * x + k] = (unsigned char)std::lround(255 * (v < 0 ? 0 : v > 1 ? 1 : v));
                }
        }
        return c;
    } catch (...) {
        return nullptr;
    }
}

extern "C" void mc_canvas_destroy(mc_canvas *c) { delete c; }

extern "C" void mc_canvas_line(mc_canvas *c, double x0, double y0, double x1, double y1, mc_rgb col, int t)
{
    if (!c)
        return;
    try {
        cv::line(c->img, fp(x0, y0), fp(x1, y1), bgr(col), t, cv::LINE_AA, SHIFT);
    } catch (...) {
    }
}

extern "C" void mc_canvas_polyline(mc_canvas *c, const double *xy, size_t n, int closed, mc_rgb col, int t)
{
    if (!c || n < 2)
        return;
    try {
        std::vector<cv::Point> p(n);
        for (size_t i = 0; i < n; i++)
            p[i] = fp(xy[2 * i], xy[2 * i + 1]);
        const cv::Point *pts = p.data();
        int cnt = (int)n;
        cv::polylines(c->img, &pts, &cnt, 1, closed != 0, bgr(col), t, cv::LINE_AA, SHIFT);
    } catch (...) {
    }
}

extern "C" void mc_canvas_triangle(mc_canvas *c, const double *a, const double *b, const double *d, mc_rgb col)
{
    if (!c)
        return;
    try {
        cv::Point p[3] = {fp(a[0], a[1]), fp(b[0], b[1]), fp(d[0], d[1])};
        cv::fillConvexPoly(c->img, p, 3, bgr(col), cv::LINE_AA, SHIFT);
    } catch (...) {
    }
}

extern "C" void mc_canvas_circle(mc_canvas *c, double x, double y, double r, mc_rgb col, int filled)
{
    if (!c)
        return;
    try {
        cv::circle(c->img, fp(x, y), (int)std::lround(r * 16), bgr(col), filled ? cv::FILLED : 1, cv::LINE_AA, SHIFT);
    } catch (...) {
    }
}

extern "C" void mc_canvas_text(mc_canvas *c, double x, double y, const char *text, double scale, mc_rgb col)
{
    if (!c || !text)
        return;
    try {
        cv::Point p((int)x, (int)y);
        cv::putText(c->img, text, p, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(255, 255, 255), 4, cv::LINE_AA);
        cv::putText(c->img, text, p, cv::FONT_HERSHEY_SIMPLEX, scale, bgr(col), 1, cv::LINE_AA);
    } catch (...) {
    }
}

extern "C" mc_status mc_canvas_save_png(const mc_canvas *c, const char *path, char *msg, size_t cap)
{
    if (!c || !path)
        return MC_ERR_INVALID_ARG;
    try {
        std::vector<unsigned char> buf;
        if (!cv::imencode(".png", c->img, buf)) {
            std::snprintf(msg, cap, "%s: PNG encoding failed", path);
            return MC_ERR_IO;
        }
        return mc_io_write_atomic(path, buf.data(), buf.size(), msg, cap);
    } catch (const std::exception &e) {
        std::snprintf(msg, cap, "%s: %s", path, e.what());
        return MC_ERR_IO;
    } catch (...) {
        std::snprintf(msg, cap, "%s: PNG encoding failed", path);
        return MC_ERR_IO;
    }
}
