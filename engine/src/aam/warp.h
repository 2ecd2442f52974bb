#pragma once
// Internal to the aam module.
// The piecewise-affine warp of an AAM: a triangulated reference shape defines a
// reference frame of pixels; any other shape with the same triangles maps each reference
// pixel to an image point by the affine map of the triangle it lies in. The
// pixel-to-triangle table and barycentric coordinates are computed once, so a warp is a
// few multiplications and one bilinear sample per pixel.
//
// Pixel centres are at integer coordinates (OpenCV's convention).

#include "dv/aam/greyimage.h"
#include "dv/aam/mesh.h"
#include "dv/core/geometry.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace dv::aam {

// A band of extra vertices outside a contour, so that the appearance model sees the edge
// itself and not only the skin inside it (issue 12: the jaw line on real video). Vertex
// N + i of an N-point shape is (1 + factor) x[from[i]] - factor * centroid(x[centre]): a
// linear function of the shape, so it moves with the shape under any similarity and its
// warp Jacobian follows from the points'. Triangles index the extra vertices as N + i.
struct RimSpec
{
    double factor = 0;
    std::vector<int> from;   // the contour's points, in order
    std::vector<int> centre; // the points the band is pushed away from
    bool empty() const { return from.empty() || factor == 0; }
};

// `shape` followed by its rim vertices (`out` is resized; `shape` itself when `rim` is empty).
void appendRim(const Shape2d &shape, const RimSpec &rim, Shape2d &out);
Shape2d withRim(const Shape2d &shape, const RimSpec &rim);

class PiecewiseAffineWarp
{
public:
    PiecewiseAffineWarp() = default;
    // `reference` in reference-frame pixels; the frame is width x height. Throws dv::Error
    // when the mesh covers more than `maxPixels` pixels (a stored model's budget: what
    // the textures that follow can hold), before storing more than that.
    // With a `rim`, `reference` and the shapes warped later are the N points without it, and
    // `triangles` may index the rim vertices as N + i.
    PiecewiseAffineWarp(const Shape2d &reference, const std::vector<Triangle> &triangles, int width, int height,
                        std::size_t maxPixels = SIZE_MAX, const RimSpec &rim = {});

    int width() const { return mWidth; }
    int height() const { return mHeight; }
    int pixelCount() const { return int(mPixels.size()); }
    const Shape2d &reference() const { return mReference; } // with the rim vertices
    const RimSpec &rim() const { return mRim; }
    const std::vector<Triangle> &triangles() const { return mTriangles; }

    // Reference pixel k: its position, triangle and barycentric coordinates.
    struct Pixel
    {
        int x, y;
        int triangle;
        float alpha, beta, gamma; // weights of the triangle's vertices 0, 1, 2
    };
    const std::vector<Pixel> &pixels() const { return mPixels; }
    // The index of the mesh pixel at (x, y), or -1 outside the mesh.
    int pixelAt(int x, int y) const { return mIndex[std::size_t(y) * std::size_t(mWidth) + std::size_t(x)]; }

    // For every reference pixel, the value of `image` at the point `shape` maps it to.
    // Triangle by triangle: each triangle's affine map is set up once from `shape`, then
    // applied to the coordinates of its pixels (stored contiguously, x and y apart).
    void warp(const GreyImage &image, const Shape2d &shape, float *out) const;
    // The same values through each pixel's barycentric weights (the warp before issue 12;
    // the fitter's legacy path, and the reference the faster one is tested against).
    void warpBarycentric(const GreyImage &image, const Shape2d &shape, float *out) const;

private:
    // `shape` with the rim vertices (a per-thread buffer), or `shape` itself without a rim.
    const Shape2d &extended(const Shape2d &shape) const;

    RimSpec mRim;
    Shape2d mReference;
    std::vector<Triangle> mTriangles;
    int mWidth = 0;
    int mHeight = 0;
    std::vector<Pixel> mPixels;
    std::vector<int> mIndex;
    // Pixels of triangle t are mPixels[mFirst[t], mFirst[t + 1]); their coordinates as floats.
    std::vector<int> mFirst;
    std::vector<float> mX, mY;
    // Per triangle, the barycentric weights of vertices 1 and 2 as affine functions of the
    // reference pixel: beta = b0 + b1 x + b2 y, gamma = g0 + g1 x + g2 y (zero: degenerate).
    struct Inverse
    {
        double b0, b1, b2, g0, g1, g2;
    };
    std::vector<Inverse> mInverse;
};

} // namespace dv::aam
