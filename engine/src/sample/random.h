#pragma once
// A small deterministic random number generator for the sample corpus: the same seed
// gives the same numbers on every platform and standard library (std::normal_distribution
// does not promise that).

#include <cmath>
#include <cstdint>

namespace dv::sample {

class Random
{
public:
    explicit Random(std::uint64_t seed)
        : mState(seed + 0x9E3779B97F4A7C15ULL)
    {
    }

    // splitmix64
    std::uint64_t next()
    {
        std::uint64_t z = (mState += 0x9E3779B97F4A7C15ULL);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
        return z ^ (z >> 31);
    }

    // Uniform in [0, 1).
    double uniform() { return double(next() >> 11) * (1.0 / 9007199254740992.0); }
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

    // Standard normal, Box-Muller.
    double normal()
    {
        if (mHasSpare) {
            mHasSpare = false;
            return mSpare;
        }
        double u1 = uniform();
        while (u1 <= 1e-300)
            u1 = uniform();
        const double u2 = uniform();
        const double r = std::sqrt(-2.0 * std::log(u1));
        mSpare = r * std::sin(2.0 * M_PI * u2);
        mHasSpare = true;
        return r * std::cos(2.0 * M_PI * u2);
    }

    // A seed for a sub-stream, mixed from this seed and a key.
    static std::uint64_t mix(std::uint64_t seed, std::uint64_t key)
    {
        Random r(seed ^ (key * 0xD6E8FEB86659FD93ULL));
        return r.next();
    }

private:
    std::uint64_t mState;
    bool mHasSpare = false;
    double mSpare = 0;
};

} // namespace dv::sample
