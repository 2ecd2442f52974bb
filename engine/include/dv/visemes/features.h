#pragma once
// The input of viseme discovery: one super-feature per gesture (§4.3: the MAP-adapted HMM
// means minus the UBM means, 180-D in the paper) and what each gesture is. The gestures
// module produces these; this module only reads them, so it takes plain arrays.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace dv::visemes {

// A borrowed N x D matrix of doubles, row-major (row i is gesture i's super-feature). The
// caller owns the memory and keeps it alive while any function given the view runs.
struct FeatureView
{
    const double *data = nullptr;
    std::size_t rows = 0;
    std::size_t cols = 0;

    const double *row(std::size_t i) const { return data + i * cols; }
};

// What a gesture is: where it lies and which phones it spans (§4.5, figure 7).
struct GestureInfo
{
    std::string utterance;           // the utterance's id (any string; gestures of one
                                     // utterance share it)
    std::int64_t firstFrame = 0;     // first video frame of the gesture
    std::int64_t endFrame = 0;       // one past its last frame; duration = endFrame - firstFrame
    std::vector<std::string> phones; // the phones it overlaps, in time order
};

// Throws dv::Error unless `features` is a non-empty matrix of finite values.
void checkFeatures(FeatureView features);

} // namespace dv::visemes
