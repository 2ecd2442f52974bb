#pragma once
// A plain 8-bit image, the engine's currency for video frames (no OpenCV or Qt types in
// public headers, so that including a widely used header stays cheap).

#include <cstdint>
#include <vector>

namespace dv {

struct Image
{
    int width = 0;
    int height = 0;
    int channels = 3; // 3: RGB (not BGR), 1: grey
    std::vector<std::uint8_t> pixels; // row-major, rows packed (stride = width * channels)

    bool isNull() const noexcept { return width <= 0 || height <= 0; }
    std::uint8_t *row(int y) { return pixels.data() + std::size_t(y) * std::size_t(width * channels); }
    const std::uint8_t *row(int y) const { return pixels.data() + std::size_t(y) * std::size_t(width * channels); }
};

} // namespace dv
