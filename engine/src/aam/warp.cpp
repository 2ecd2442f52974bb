#include "dv/aam/warp.h"

#include "dv/core/error.h"

#include <algorithm>
#include <cmath>

namespace dv::aam {

float GreyImage::sample(double x, double y) const
{
    x = std::clamp(x, 0.0, double(width - 1));
    y = std::clamp(y, 0.0, double(height - 1));
    const int x0 = std::min(int(x), width - 2 < 0 ? 0 : width - 2);
    const int y0 = std::min(int(y), height - 2 < 0 ? 0 : height - 2);
    const float fx = float(x - x0), fy = float(y - y0);
    const float *r0 = pixels.data() + std::size_t(y0) * std::size_t(width) + std::size_t(x0);
    if (width < 2 || height < 2)
        return *r0;
    const float *r1 = r0 + width;
    const float top = r0[0] + fx * (r0[1] - r0[0]);
    const float bottom = r1[0] + fx * (r1[1] - r1[0]);
    return top + fy * (bottom - top);
}

PiecewiseAffineWarp::PiecewiseAffineWarp(const Shape2d &reference, const std::vector<Triangle> &triangles, int width,
                                         int height)
    : mReference(reference)
    , mTriangles(triangles)
    , mWidth(width)
    , mHeight(height)
    , mIndex(std::size_t(width) * std::size_t(height), -1)
{
    if (width <= 0 || height <= 0)
        throw Error("the reference frame must have a positive size");
    for (int t = 0; t < int(triangles.size()); ++t) {
        const Point2d a = reference.at(std::size_t(triangles[std::size_t(t)][0]));
        const Point2d b = reference.at(std::size_t(triangles[std::size_t(t)][1]));
        const Point2d c = reference.at(std::size_t(triangles[std::size_t(t)][2]));
        const double det = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
        if (std::abs(det) < 1e-12)
            continue; // degenerate: covers no pixels
        const int x0 = std::max(0, int(std::floor(std::min({a.x, b.x, c.x}))));
        const int x1 = std::min(width - 1, int(std::ceil(std::max({a.x, b.x, c.x}))));
        const int y0 = std::max(0, int(std::floor(std::min({a.y, b.y, c.y}))));
        const int y1 = std::min(height - 1, int(std::ceil(std::max({a.y, b.y, c.y}))));
        for (int y = y0; y <= y1; ++y) {
            for (int x = x0; x <= x1; ++x) {
                // Barycentric coordinates of the pixel centre.
                const double beta = ((x - a.x) * (c.y - a.y) - (c.x - a.x) * (y - a.y)) / det;
                const double gamma = ((b.x - a.x) * (y - a.y) - (x - a.x) * (b.y - a.y)) / det;
                const double alpha = 1.0 - beta - gamma;
                constexpr double eps = -1e-9;
                if (alpha < eps || beta < eps || gamma < eps)
                    continue;
                int &slot = mIndex[std::size_t(y) * std::size_t(width) + std::size_t(x)];
                if (slot >= 0)
                    continue; // on a shared edge: the first triangle keeps it
                slot = int(mPixels.size());
                mPixels.push_back({x, y, t, float(alpha), float(beta), float(gamma)});
            }
        }
    }
}

void PiecewiseAffineWarp::warp(const GreyImage &image, const Shape2d &shape, float *out) const
{
    // The affine map of each triangle, from barycentric weights to image points.
    const std::size_t n = mPixels.size();
    for (std::size_t k = 0; k < n; ++k) {
        const Pixel &p = mPixels[k];
        const Triangle &t = mTriangles[std::size_t(p.triangle)];
        const Point2d &a = shape[std::size_t(t[0])], &b = shape[std::size_t(t[1])], &c = shape[std::size_t(t[2])];
        const double x = p.alpha * a.x + p.beta * b.x + p.gamma * c.x;
        const double y = p.alpha * a.y + p.beta * b.y + p.gamma * c.y;
        out[k] = image.sample(x, y);
    }
}

GreyImage toGrey(const Image &image)
{
    GreyImage g;
    g.width = image.width;
    g.height = image.height;
    g.pixels.resize(std::size_t(image.width) * std::size_t(image.height));
    for (int y = 0; y < image.height; ++y) {
        const std::uint8_t *row = image.row(y);
        float *dst = g.pixels.data() + std::size_t(y) * std::size_t(image.width);
        if (image.channels == 1) {
            for (int x = 0; x < image.width; ++x)
                dst[x] = row[x];
        } else {
            for (int x = 0; x < image.width; ++x) {
                const std::uint8_t *px = row + x * image.channels;
                dst[x] = 0.299f * px[0] + 0.587f * px[1] + 0.114f * px[2];
            }
        }
    }
    return g;
}

} // namespace dv::aam
