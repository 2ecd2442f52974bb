#include <dv/visemes/features.h>

#include <dv/core/error.h>

#include <cmath>

namespace dv::visemes {

void checkFeatures(FeatureView features)
{
    if (!features.data || features.rows == 0 || features.cols == 0)
        throw Error("the super-features are empty");
    if (features.rows > 0x7fffffffu)
        throw Error("too many gestures (" + std::to_string(features.rows) + "); at most 2^31 - 1");
    const std::size_t n = features.rows * features.cols;
    for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(features.data[i]))
            throw Error("super-feature of gesture " + std::to_string(i / features.cols) + " has a non-finite value");
    }
}

} // namespace dv::visemes
