#pragma once
// Synthetic super-features for the visemes tests: Gaussian blobs with known labels, and the
// adjusted Rand index (Hubert & Arabie 1985) to compare a clustering with them.

#include <dv/visemes/features.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <vector>

namespace dvtest {

struct Blobs
{
    std::size_t rows = 0, cols = 0;
    std::vector<double> values; // row-major
    std::vector<std::int32_t> truth;

    dv::visemes::FeatureView view() const { return {values.data(), rows, cols}; }
};

// `clusters` centres drawn N(0, spread^2) per dimension, `perCluster` rows around each
// with unit noise, shuffled.
inline Blobs makeBlobs(int clusters, int perCluster, std::size_t cols, double spread, std::uint64_t seed)
{
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> normal;
    std::vector<double> centres(clusters * cols);
    for (double &c : centres)
        c = spread * normal(rng);
    Blobs b;
    b.rows = static_cast<std::size_t>(clusters) * perCluster;
    b.cols = cols;
    std::vector<std::size_t> order(b.rows);
    for (std::size_t i = 0; i < b.rows; ++i)
        order[i] = i;
    std::shuffle(order.begin(), order.end(), rng);
    b.values.resize(b.rows * cols);
    b.truth.resize(b.rows);
    for (std::size_t i = 0; i < b.rows; ++i) {
        const int c = static_cast<int>(order[i] / perCluster);
        b.truth[i] = c;
        for (std::size_t d = 0; d < cols; ++d)
            b.values[i * cols + d] = centres[c * cols + d] + normal(rng);
    }
    return b;
}

inline std::vector<double> randomMatrix(std::size_t rows, std::size_t cols, std::uint64_t seed)
{
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> normal;
    std::vector<double> v(rows * cols);
    for (double &x : v)
        x = normal(rng);
    return v;
}

inline double adjustedRandIndex(const std::vector<std::int32_t> &a, const std::vector<std::int32_t> &b)
{
    std::map<std::pair<int, int>, double> both;
    std::map<int, double> ra, rb;
    for (std::size_t i = 0; i < a.size(); ++i) {
        ++both[{a[i], b[i]}];
        ++ra[a[i]];
        ++rb[b[i]];
    }
    auto c2 = [](double n) { return n * (n - 1) / 2; };
    double index = 0, sa = 0, sb = 0;
    for (const auto &[k, n] : both)
        index += c2(n);
    for (const auto &[k, n] : ra)
        sa += c2(n);
    for (const auto &[k, n] : rb)
        sb += c2(n);
    const double expected = sa * sb / c2(static_cast<double>(a.size()));
    const double maximum = (sa + sb) / 2;
    return (index - expected) / (maximum - expected);
}

inline double directDistance(const dv::visemes::FeatureView &f, std::size_t i, std::size_t j)
{
    double s = 0;
    for (std::size_t d = 0; d < f.cols; ++d)
        s += (f.row(i)[d] - f.row(j)[d]) * (f.row(i)[d] - f.row(j)[d]);
    return std::sqrt(s);
}

} // namespace dvtest
