// GrabCut adapter over OpenCV's imgproc (every entry catches everything).
// Depends on OpenCV 4 (core, imgproc) and segment.h.
#include "segment.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

/* GrabCut's start from colour: the scene's colours are the frame's margins (twice the
 * box's, k-means, every second pixel); inside the box, a pixel far from all of them
 * (past twice the scene's own spread) is probably object, the rest probably scene;
 * outside the box, scene. Returns how many are probably object. */
static int colour_start(const cv::Mat &small, const cv::Rect &box, int mx, int my, cv::Mat &mask)
{
    std::vector<cv::Vec3f> px;
    for (int y = 0; y < small.rows; y++)
        for (int x = (y & 1); x < small.cols; x += 2)
            if (x < 2 * mx || y < 2 * my || x >= small.cols - 2 * mx || y >= small.rows - 2 * my) {
                const cv::Vec3b &c = small.at<cv::Vec3b>(y, x);
                px.push_back(cv::Vec3f(c[0], c[1], c[2]));
            }
    const int K = 8;
    mask.create(small.size(), CV_8U);
    mask.setTo(cv::GC_BGD);
    if ((int)px.size() < 4 * K)
        return 0;
    cv::Mat samples((int)px.size(), 3, CV_32F, px.data()), labels, centres;
    cv::kmeans(samples, K, labels, cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 20, 0.5), 2,
               cv::KMEANS_PP_CENTERS, centres);
    std::vector<float> spread(px.size());
    for (size_t i = 0; i < px.size(); i++)
        spread[i] = (float)cv::norm(px[i], cv::Vec3f(centres.ptr<float>(labels.at<int>((int)i))));
    std::nth_element(spread.begin(), spread.begin() + (long)(spread.size() * 95 / 100), spread.end());
    float far = std::max(25.0f, 2.0f * spread[spread.size() * 95 / 100]);
    int probable = 0;
    for (int y = box.y; y < box.y + box.height; y++)
        for (int x = box.x; x < box.x + box.width; x++) {
            const cv::Vec3b &c = small.at<cv::Vec3b>(y, x);
            float best = 1e30f;
            for (int k = 0; k < K; k++) {
                const float *q = centres.ptr<float>(k);
                float d = (c[0] - q[0]) * (c[0] - q[0]) + (c[1] - q[1]) * (c[1] - q[1]) + (c[2] - q[2]) * (c[2] - q[2]);
                best = std::min(best, d);
            }
            int fg = std::sqrt(best) > far;
            mask.at<unsigned char>(y, x) = fg ? cv::GC_PR_FGD : cv::GC_PR_BGD;
            probable += fg;
        }
    return probable;
}

/* The object from GrabCut's labels: opened (a strip of the scene that came out with it,
 * a kerb or the edge of a road, is thinner than any part of a body), its largest piece.
 * Returns its compactness, perimeter^2 / area (a car's side view 20 to 40; a mask torn
 * along windows and wheels, or grown into a wall's panels, far more); 0 for none. */
static double object_of(const cv::Mat &labels, cv::Mat &fg)
{
    fg = (labels == cv::GC_FGD) | (labels == cv::GC_PR_FGD);
    int r = std::max(2, std::max(fg.cols, fg.rows) / 120);
    cv::morphologyEx(fg, fg, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * r + 1, 2 * r + 1)));
    std::vector<std::vector<cv::Point>> cs;
    cv::findContours(fg.clone(), cs, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    size_t big = cs.size();
    double best = 0;
    for (size_t i = 0; i < cs.size(); i++) {
        double a = cv::contourArea(cs[i]);
        if (a > best) {
            best = a;
            big = i;
        }
    }
    fg.setTo(0);
    if (big == cs.size() || best <= 0)
        return 0;
    cv::drawContours(fg, cs, (int)big, cv::Scalar(255), cv::FILLED);
    double p = cv::arcLength(cs[big], true);
    return p * p / best;
}

static mc_status grabcut(const mc_plane *ch, int nc, int work_px, int iterations, mc_plane *alpha)
{
    const int W = ch[0].w, H = ch[0].h;
    cv::Mat full(H, W, CV_8UC3);
    for (int y = 0; y < H; y++) {
        unsigned char *row = full.ptr<unsigned char>(y);
        for (int x = 0; x < W; x++)
            for (int k = 0; k < 3; k++) { /* BGR */
                const mc_plane &p = ch[nc == 3 ? 2 - k : 0];
                float v = p.data[(size_t)y * p.stride + x];
                row[3 * x + k] = (unsigned char)std::lround(255.0f * std::min(1.0f, std::max(0.0f, v)));
            }
    }
    double s = std::min(1.0, (double)work_px / std::max(W, H));
    cv::Mat small;
    if (s < 1)
        cv::resize(full, small, cv::Size(std::max(8, (int)std::lround(W * s)), std::max(8, (int)std::lround(H * s))), 0, 0,
                   cv::INTER_AREA);
    else
        small = full;
    int mx = std::max(2, small.cols / 50), my = std::max(2, small.rows / 50);
    cv::Rect box(mx, my, small.cols - 2 * mx, small.rows - 2 * my);
    /* Two starts. From colour (what differs from the margins' colours): right where the
     * scene fills most of the box, since the object's colour model starts from the
     * object; but where the scene's colours are the object's too (dark windows and tyres
     * of a light body against a dark wall), the object comes out torn. Then from the box
     * alone: the object's colour model starts from everything inside the box, which holds
     * them in where the object fills most of it (and takes in a wall's panels next to the
     * object where it does not). The colour start's object stands unless it is torn:
     * compactness past 45, where a car's side view is 20 to 40. Each step starts
     * OpenCV's generator afresh, so the same frame gives the same object. */
    cv::Mat lab, bgd, fgd, fg;
    cv::theRNG() = cv::RNG(0x6d63u);
    double c = 0;
    if (colour_start(small, box, mx, my, lab) >= 64) {
        cv::theRNG() = cv::RNG(0x6d64u);
        cv::grabCut(small, lab, box, bgd, fgd, iterations, cv::GC_INIT_WITH_MASK);
        c = object_of(lab, fg);
    }
    if (!(c > 0 && c <= 45)) {
        cv::Mat bgd2, fgd2;
        cv::theRNG() = cv::RNG(0x6d65u);
        cv::grabCut(small, lab, box, bgd2, fgd2, iterations, cv::GC_INIT_WITH_RECT);
        object_of(lab, fg);
    }
    /* nothing, or the whole box (a blank frame: no object apart from the scene) */
    int area = cv::countNonZero(fg);
    if (area == 0 || area > 0.9 * box.area())
        return MC_ERR_NUMERIC;
    cv::Mat f32, up;
    fg.convertTo(f32, CV_32F, 1.0 / 255);
    cv::resize(f32, up, cv::Size(W, H), 0, 0, cv::INTER_LINEAR);
    for (int y = 0; y < H; y++)
        std::copy(up.ptr<float>(y), up.ptr<float>(y) + W, alpha->data + (size_t)y * alpha->stride);
    return MC_OK;
}

extern "C" mc_status mc_segment_grabcut(const mc_plane *ch, int nc, int work_px, int iterations, mc_plane *alpha)
{
    if (!ch || (nc != 1 && nc != 3) || !alpha || !alpha->data || ch[0].w < 8 || ch[0].h < 8 ||
        alpha->w != ch[0].w || alpha->h != ch[0].h)
        return MC_ERR_INVALID_ARG;
    for (int c = 0; c < nc; c++)
        if (!ch[c].data || ch[c].w != ch[0].w || ch[c].h != ch[0].h)
            return MC_ERR_INVALID_ARG;
    if (work_px <= 0)
        work_px = 480;
    if (iterations <= 0)
        iterations = 3;
    cv::RNG saved = cv::theRNG();
    try {
        /* k-means (here and in GrabCut's colour models) draws from OpenCV's generator,
         * seeded in grabcut(): the caller's generator is put back */
        mc_status st = grabcut(ch, nc, work_px, iterations, alpha);
        cv::theRNG() = saved;
        return st;
    } catch (const std::bad_alloc &) {
        cv::theRNG() = saved;
        return MC_ERR_NOMEM;
    } catch (...) {
        cv::theRNG() = saved;
        return MC_ERR_NUMERIC;
    }
}
