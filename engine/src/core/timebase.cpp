#include "dv/core/timebase.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace dv {

TimeBase TimeBase::fromFps(double fps)
{
    if (!(fps > 0.0) || !std::isfinite(fps))
        return {0, 1};
    static constexpr std::array<TimeBase, 4> kNtsc{TimeBase{24000, 1001}, TimeBase{30000, 1001}, TimeBase{60000, 1001},
                                                   TimeBase{120000, 1001}};
    for (const TimeBase &tb : kNtsc) {
        if (std::abs(tb.fps() - fps) < 1e-4)
            return tb;
    }
    if (std::abs(fps - std::round(fps)) < 1e-4)
        return {std::int64_t(std::llround(fps)), 1};

    // Continued-fraction expansion; stop at the last convergent with denominator <= 1001.
    std::int64_t h0 = 0, h1 = 1, k0 = 1, k1 = 0;
    double x = fps;
    for (int i = 0; i < 32; ++i) {
        const auto a = std::int64_t(std::floor(x));
        const std::int64_t h2 = a * h1 + h0;
        const std::int64_t k2 = a * k1 + k0;
        if (k2 > 1001)
            break;
        h0 = h1;
        h1 = h2;
        k0 = k1;
        k1 = k2;
        const double frac = x - double(a);
        if (frac < 1e-12 || std::abs(double(h1) / double(k1) - fps) < 1e-9)
            break;
        x = 1.0 / frac;
    }
    const std::int64_t g = std::gcd(h1, k1);
    return {h1 / g, k1 / g};
}

double TimeBase::frameToSeconds(std::int64_t frame) const noexcept
{
    // One rounding only: the integer product is exact, the division is correctly rounded.
    return double(frame * mDen) / double(mNum);
}

std::int64_t TimeBase::secondsToFrame(double seconds) const noexcept
{
    const double f = seconds * double(mNum) / double(mDen);
    return std::int64_t(std::floor(f + 1e-6));
}

std::int64_t TimeBase::nearestFrame(double seconds) const noexcept
{
    const double f = seconds * double(mNum) / double(mDen);
    return std::int64_t(std::llround(f));
}

std::string TimeBase::toString() const
{
    if (mDen == 1)
        return std::to_string(mNum);
    return std::to_string(mNum) + "/" + std::to_string(mDen);
}

std::string TimeBase::describe() const
{
    char buf[64];
    if (mDen == 1)
        std::snprintf(buf, sizeof buf, "%lld fps", static_cast<long long>(mNum));
    else
        std::snprintf(buf, sizeof buf, "%.5g fps", fps());
    return buf;
}

} // namespace dv
