// GrabCut adapter over OpenCV's imgproc (every entry catches everything).
// Depends on OpenCV 4 (imgproc) and segment.h.
#include "segment.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

static mc_status grabcut(const mc_plane *ch, int nc, int work_px, int iterations, mc_plane *alpha);

extern "C" mc_status mc_segment_grabcut(const mc_plane *ch, int nc, int work_px, int iterations, mc_plane *alpha)
{
    if (!ch || (nc != 1 && nc != 3) || !alpha || !alpha->data || ch[0].w < 8 || ch[0].h < 8 ||
        alpha->w != ch[0].w || alpha->h != ch[0].h)
        return MC_ERR_INVALID_ARG;
    for (int c = 1; c < nc; c++)
        if (!ch[c].data || ch[c].w != ch[0].w || ch[c].h != ch[0].h)
            return MC_ERR_INVALID_ARG;
    if (work_px <= 0)
        work_px = 480;
    if (iterations <= 0)
        iterations = 3;
    cv::RNG saved = cv::theRNG();
    try {
        /* k-means (here and in GrabCut's colour models) draws from OpenCV's generator: a
         * fixed seed makes the same frame give the same object */
        cv::theRNG() = cv::RNG(0x6d63u);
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

static mc_status grabcut(const mc_plane *ch, int nc, int work_px, int iterations, mc_plane *alpha)
{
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
            cv::resize(full, small, cv::Size(std::max(8, (int)std::lround(W * s)), std::max(8, (int)std::lround(H * s))), 0,
                       0, cv::INTER_AREA);
        else
            small = full;
        int mx = std::max(2, small.cols / 50), my = std::max(2, small.rows / 50);
        cv::Rect box(mx, my, small.cols - 2 * mx, small.rows - 2 * my);
        /* the start: the scene's colours from the frame's margins (twice the box's, k-means),
         * and inside the box, what is far from all of them is probably the object, the rest
         * probably scene. Started from the box alone, GrabCut's object model begins with
         * the scene's colours too, and panels of a wall next to the object come with it. */
        std::vector<cv::Vec3f> border;
        for (int y = 0; y < small.rows; y++)
            for (int x = 0; x < small.cols; x++)
                if (x < 2 * mx || y < 2 * my || x >= small.cols - 2 * mx || y >= small.rows - 2 * my) {
                    const cv::Vec3b &c = small.at<cv::Vec3b>(y, x);
                    border.push_back(cv::Vec3f(c[0], c[1], c[2]));
                }
        const int K = 8;
        cv::Mat samples((int)border.size(), 3, CV_32F, border.data()), labels, centres;
        cv::kmeans(samples, K, labels, cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 20, 0.5), 2,
                   cv::KMEANS_PP_CENTERS, centres);
        std::vector<float> bd(border.size());
        for (size_t i = 0; i < border.size(); i++) {
            const float *q = centres.ptr<float>(labels.at<int>((int)i));
            bd[i] = std::sqrt((border[i][0] - q[0]) * (border[i][0] - q[0]) + (border[i][1] - q[1]) * (border[i][1] - q[1]) +
                              (border[i][2] - q[2]) * (border[i][2] - q[2]));
        }
        std::nth_element(bd.begin(), bd.begin() + (long)(bd.size() * 95 / 100), bd.end());
        float far = std::max(25.0f, 2.0f * bd[bd.size() * 95 / 100]); /* past the scene's own spread */
        cv::Mat mask(small.size(), CV_8U, cv::Scalar(cv::GC_BGD));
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
                int fgp = std::sqrt(best) > far;
                mask.at<unsigned char>(y, x) = fgp ? cv::GC_PR_FGD : cv::GC_PR_BGD;
                probable += fgp;
            }
        cv::Mat bgd, fgd;
        if (probable < 64) /* nothing stands out from the scene's colours: the box alone */
            cv::grabCut(small, mask, box, bgd, fgd, iterations, cv::GC_INIT_WITH_RECT);
        else
            cv::grabCut(small, mask, box, bgd, fgd, iterations, cv::GC_INIT_WITH_MASK);
        cv::Mat fg = (mask == cv::GC_FGD) | (mask == cv::GC_PR_FGD);
        /* a strip of the scene that came out with the object (a kerb, the edge of a road
         * running through the frame) is thinner than any part of a body: opened off */
        int r = std::max(2, std::max(small.cols, small.rows) / 120);
        cv::morphologyEx(fg, fg, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * r + 1, 2 * r + 1)));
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
}
