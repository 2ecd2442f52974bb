#pragma once
// Renders the sample corpus's frontal lower-face frames: shaded skin with nostrils,
// philtrum and nasolabial folds, the neck below the moving jaw line, lips with their own
// colour and shading, the dark mouth cavity, upper and lower teeth and the tongue where
// the lips part, soft lighting changes and sensor noise. Edges are anti-aliased by
// drawing at twice the size and averaging down.
//
// It is a synthetic face and says so nowhere in the pixels; the corpus files around it do.

#include "dv/core/image.h"
#include "dv/sample/mouthmodel.h"

#include <cstdint>
#include <memory>

namespace dv::sample {

class MouthRenderer
{
public:
    // `seed` chooses the skin tone and the skin's fine texture.
    MouthRenderer(const FrameLayout &layout, std::uint64_t seed);
    ~MouthRenderer();
    MouthRenderer(const MouthRenderer &) = delete;
    MouthRenderer &operator=(const MouthRenderer &) = delete;

    // One RGB frame. `lighting` scales the light (about 1); `noiseSeed` picks the sensor
    // noise, so the same arguments always give the same pixels.
    Image render(const MouthShape &shape, const HeadPose &pose, double lighting, std::uint64_t noiseSeed) const;

private:
    struct Impl;
    std::unique_ptr<Impl> d;
};

} // namespace dv::sample
