#pragma once
// The piecewise-affine warp of an AAM: a triangulated reference shape defines a
// reference frame of pixels; any other shape with the same triangles maps each reference
// pixel to an image point by the affine map of the triangle it lies in. The
// pixel-to-triangle table and barycentric coordinates are computed once, so a warp is a
// few multiplications and one bilinear sample per pixel.
//
// Pixel centres are at integer coordinates (OpenCV's convention).

#include "dv/core/geometry.h"
#include "dv/core/image.h"

#include <array>
#include <cstdint>
#include <vector>

namespace dv::aam {

using Triangle = std::array<int, 3>;

// A grey image in floating point, row-major, for fitting.
struct GreyImage
{
    int width = 0;
    int height = 0;
    std::vector<float> pixels;

    float at(int x, int y) const { return pixels[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
    // Bilinear sample at (x, y); outside the image the border value continues.
    float sample(double x, double y) const;
};

class PiecewiseAffineWarp
{
public:
    PiecewiseAffineWarp() = default;
    // `reference` in reference-frame pixels; the frame is width x height.
    PiecewiseAffineWarp(const Shape2d &reference, const std::vector<Triangle> &triangles, int width, int height);

    int width() const { return mWidth; }
    int height() const { return mHeight; }
    int pixelCount() const { return int(mPixels.size()); }
    const Shape2d &reference() const { return mReference; }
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
    void warp(const GreyImage &image, const Shape2d &shape, float *out) const;

private:
    Shape2d mReference;
    std::vector<Triangle> mTriangles;
    int mWidth = 0;
    int mHeight = 0;
    std::vector<Pixel> mPixels;
    std::vector<int> mIndex;
};

// Grey levels of an RGB or grey image, in [0, 255].
GreyImage toGrey(const Image &image);

} // namespace dv::aam
