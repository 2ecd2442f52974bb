#pragma once
// Internal to the aam module: how shapes and parameter vectors are stored in the
// project, as little-endian float64 arrays (x86 and ARM both). Decoding checks the size,
// so a damaged blob is refused, never read past its end.

#include "dv/core/error.h"
#include "dv/core/geometry.h"

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

namespace dv::aam {

inline std::string shapeBlob(const Shape2d &s)
{
    std::string b(s.size() * 16, '\0');
    for (std::size_t i = 0; i < s.size(); ++i) {
        std::memcpy(b.data() + 16 * i, &s[i].x, 8);
        std::memcpy(b.data() + 16 * i + 8, &s[i].y, 8);
    }
    return b;
}

inline std::string doublesBlob(const std::vector<double> &v)
{
    std::string b(v.size() * 8, '\0');
    if (!v.empty())
        std::memcpy(b.data(), v.data(), b.size());
    return b;
}

// `what` names the blob in the error: "the landmarks of utterance 3, frame 12".
inline std::vector<double> doublesFromBlob(const std::string &b, const std::string &file, const std::string &what)
{
    if (b.size() % 8 != 0)
        throw Error(file, 0, what + " are damaged (" + std::to_string(b.size()) + " bytes, not whole numbers)");
    std::vector<double> v(b.size() / 8);
    if (!v.empty())
        std::memcpy(v.data(), b.data(), b.size());
    for (double x : v)
        if (!std::isfinite(x))
            throw Error(file, 0, what + " are damaged (a value is not a finite number)");
    return v;
}

// `expectedPoints` < 0: any count.
inline Shape2d shapeFromBlob(const std::string &b, int expectedPoints, const std::string &file, const std::string &what)
{
    const std::vector<double> v = doublesFromBlob(b, file, what);
    if (v.size() % 2 != 0 || (expectedPoints >= 0 && v.size() != std::size_t(expectedPoints) * 2))
        throw Error(file, 0,
                    what + " are damaged (" + std::to_string(v.size()) + " coordinates"
                        + (expectedPoints >= 0 ? ", expected " + std::to_string(expectedPoints * 2) : std::string())
                        + ")");
    Shape2d s(v.size() / 2);
    for (std::size_t i = 0; i < s.size(); ++i)
        s[i] = {v[2 * i], v[2 * i + 1]};
    return s;
}

} // namespace dv::aam
