#include "warp.h"

#include "dv/core/error.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace dv::aam {

float GreyImage::sample(double x, double y) const
{
    // NaN goes to the border too (std::clamp would pass it on, and int(NaN) is undefined).
    x = x > 0 ? std::min(x, double(width - 1)) : 0.0;
    y = y > 0 ? std::min(y, double(height - 1)) : 0.0;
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

void appendRim(const Shape2d &shape, const RimSpec &rim, Shape2d &out)
{
    out = shape;
    if (rim.empty())
        return;
    Point2d c{0, 0};
    for (int k : rim.centre) {
        c.x += shape.at(std::size_t(k)).x;
        c.y += shape.at(std::size_t(k)).y;
    }
    const double n = double(std::max<std::size_t>(1, rim.centre.size()));
    c.x /= n;
    c.y /= n;
    for (int k : rim.from) {
        const Point2d &p = shape.at(std::size_t(k));
        out.push_back({(1 + rim.factor) * p.x - rim.factor * c.x, (1 + rim.factor) * p.y - rim.factor * c.y});
    }
}

Shape2d withRim(const Shape2d &shape, const RimSpec &rim)
{
    Shape2d out;
    appendRim(shape, rim, out);
    return out;
}

const Shape2d &PiecewiseAffineWarp::extended(const Shape2d &shape) const
{
    if (mRim.empty())
        return shape;
    thread_local Shape2d buffer;
    appendRim(shape, mRim, buffer);
    return buffer;
}

PiecewiseAffineWarp::PiecewiseAffineWarp(const Shape2d &reference, const std::vector<Triangle> &triangles, int width,
                                         int height, std::size_t maxPixels, const RimSpec &rim)
    : mRim(rim)
    , mReference(withRim(reference, rim))
    , mTriangles(triangles)
    , mWidth(width)
    , mHeight(height)
    , mIndex(std::size_t(width) * std::size_t(height), -1)
{
    if (width <= 0 || height <= 0)
        throw Error("the reference frame must have a positive size");
    mFirst.reserve(triangles.size() + 1);
    mInverse.assign(triangles.size(), Inverse{0, 0, 0, 0, 0, 0});
    for (int t = 0; t < int(triangles.size()); ++t) {
        mFirst.push_back(int(mPixels.size()));
        const Point2d a = mReference.at(std::size_t(triangles[std::size_t(t)][0]));
        const Point2d b = mReference.at(std::size_t(triangles[std::size_t(t)][1]));
        const Point2d c = mReference.at(std::size_t(triangles[std::size_t(t)][2]));
        const double det = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
        if (std::abs(det) < 1e-12)
            continue; // degenerate: covers no pixels
        // beta = ((x - a.x)(c.y - a.y) - (c.x - a.x)(y - a.y)) / det, gamma likewise.
        mInverse[std::size_t(t)]
            = {(-a.x * (c.y - a.y) + (c.x - a.x) * a.y) / det, (c.y - a.y) / det,  -(c.x - a.x) / det,
               (-(b.x - a.x) * a.y + a.x * (b.y - a.y)) / det, -(b.y - a.y) / det, (b.x - a.x) / det};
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
                if (mPixels.size() == maxPixels)
                    throw Error("the mesh covers more than " + std::to_string(maxPixels) + " pixels");
                slot = int(mPixels.size());
                mPixels.push_back({x, y, t, float(alpha), float(beta), float(gamma)});
            }
        }
    }
    mFirst.push_back(int(mPixels.size()));
    mX.reserve(mPixels.size());
    mY.reserve(mPixels.size());
    for (const Pixel &p : mPixels) {
        mX.push_back(float(p.x));
        mY.push_back(float(p.y));
    }
}

void PiecewiseAffineWarp::warp(const GreyImage &image, const Shape2d &points, float *out) const
{
    const Shape2d &shape = extended(points);
    double minX = 1e300, minY = 1e300, maxX = -1e300, maxY = -1e300;
    for (const Point2d &p : shape) {
        minX = std::min(minX, p.x);
        minY = std::min(minY, p.y);
        maxX = std::max(maxX, p.x);
        maxY = std::max(maxY, p.y);
    }
    // Every point lies in its triangle, so inside the vertices' bounding box: when that box
    // is well inside the image, no point needs clamping to the border.
    const bool inside = image.width >= 2 && image.height >= 2 && minX >= 0 && minY >= 0
        && maxX < double(image.width - 1) - 1e-3 && maxY < double(image.height - 1) - 1e-3;
    const float *pixels = image.pixels.data();
    const std::size_t stride = std::size_t(image.width);
    for (std::size_t t = 0; t < mTriangles.size(); ++t) {
        const int first = mFirst[t], last = mFirst[t + 1];
        if (first == last)
            continue;
        // The image point of reference pixel (x, y): A + beta (B - A) + gamma (C - A), an
        // affine function of (x, y): X = x0 + x1 x + x2 y, Y likewise.
        const Triangle &tri = mTriangles[t];
        const Point2d &A = shape[std::size_t(tri[0])], &B = shape[std::size_t(tri[1])], &C = shape[std::size_t(tri[2])];
        const Inverse &v = mInverse[t];
        const double ux = B.x - A.x, uy = B.y - A.y, wx = C.x - A.x, wy = C.y - A.y;
        const float x0 = float(A.x + v.b0 * ux + v.g0 * wx), x1 = float(v.b1 * ux + v.g1 * wx),
                    x2 = float(v.b2 * ux + v.g2 * wx);
        const float y0 = float(A.y + v.b0 * uy + v.g0 * wy), y1 = float(v.b1 * uy + v.g1 * wy),
                    y2 = float(v.b2 * uy + v.g2 * wy);
        const float *px = mX.data(), *py = mY.data();
        if (!inside) {
            for (int k = first; k < last; ++k)
                out[k] = image.sample(x0 + x1 * px[k] + x2 * py[k], y0 + y1 * px[k] + y2 * py[k]);
            continue;
        }
        for (int k = first; k < last; ++k) {
            const float x = x0 + x1 * px[k] + x2 * py[k];
            const float y = y0 + y1 * px[k] + y2 * py[k];
            const int ix = int(x), iy = int(y);
            const float fx = x - float(ix), fy = y - float(iy);
            const float *r0 = pixels + std::size_t(iy) * stride + std::size_t(ix);
            const float *r1 = r0 + stride;
            const float top = r0[0] + fx * (r0[1] - r0[0]);
            const float bottom = r1[0] + fx * (r1[1] - r1[0]);
            out[k] = top + fy * (bottom - top);
        }
    }
}

void PiecewiseAffineWarp::warpBarycentric(const GreyImage &image, const Shape2d &points, float *out) const
{
    const Shape2d &shape = extended(points);
    const std::size_t n = mPixels.size();
    // Each triangle's vertices in image coordinates, in float: a pixel's point is their
    // weighted sum (the triangle's affine map in barycentric form).
    struct Corners
    {
        float ax, ay, bx, by, cx, cy;
    };
    std::vector<Corners> corners(mTriangles.size());
    double minX = 1e300, minY = 1e300, maxX = -1e300, maxY = -1e300;
    for (std::size_t t = 0; t < mTriangles.size(); ++t) {
        const Triangle &tri = mTriangles[t];
        const Point2d &a = shape[std::size_t(tri[0])], &b = shape[std::size_t(tri[1])], &c = shape[std::size_t(tri[2])];
        corners[t] = {float(a.x), float(a.y), float(b.x), float(b.y), float(c.x), float(c.y)};
        for (const Point2d *p : {&a, &b, &c}) {
            minX = std::min(minX, p->x);
            minY = std::min(minY, p->y);
            maxX = std::max(maxX, p->x);
            maxY = std::max(maxY, p->y);
        }
    }
    // Every point lies in its triangle, so inside the vertices' bounding box: when that box
    // is well inside the image, no point needs clamping to the border.
    const bool inside = image.width >= 2 && image.height >= 2 && minX >= 0 && minY >= 0
        && maxX < double(image.width - 1) - 1e-3 && maxY < double(image.height - 1) - 1e-3;
    if (!inside) {
        for (std::size_t k = 0; k < n; ++k) {
            const Pixel &p = mPixels[k];
            const Corners &c = corners[std::size_t(p.triangle)];
            out[k] = image.sample(p.alpha * c.ax + p.beta * c.bx + p.gamma * c.cx,
                                  p.alpha * c.ay + p.beta * c.by + p.gamma * c.cy);
        }
        return;
    }
    const float *pixels = image.pixels.data();
    const std::size_t stride = std::size_t(image.width);
    for (std::size_t k = 0; k < n; ++k) {
        const Pixel &p = mPixels[k];
        const Corners &c = corners[std::size_t(p.triangle)];
        const float x = p.alpha * c.ax + p.beta * c.bx + p.gamma * c.cx;
        const float y = p.alpha * c.ay + p.beta * c.by + p.gamma * c.cy;
        const int x0 = int(x), y0 = int(y);
        const float fx = x - float(x0), fy = y - float(y0);
        const float *r0 = pixels + std::size_t(y0) * stride + std::size_t(x0);
        const float *r1 = r0 + stride;
        const float top = r0[0] + fx * (r0[1] - r0[0]);
        const float bottom = r1[0] + fx * (r1[1] - r1[0]);
        out[k] = top + fy * (bottom - top);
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
