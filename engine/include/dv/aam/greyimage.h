#pragma once
// A grey image in floating point, the fitter's input (one per pyramid level).

#include "dv/core/image.h"

#include <cstddef>
#include <vector>

namespace dv::aam {

struct GreyImage
{
    int width = 0;
    int height = 0;
    std::vector<float> pixels; // row-major, grey levels in [0, 255]

    float at(int x, int y) const { return pixels[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
    // Bilinear sample at (x, y), pixel centres at integer coordinates; outside the image
    // the border value continues.
    float sample(double x, double y) const;
};

// Grey levels of an RGB or grey image, in [0, 255].
GreyImage toGrey(const Image &image);

} // namespace dv::aam
