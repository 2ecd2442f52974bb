// Kneedle (Satopää et al. 2011), offline form; see evaluation.h. §4.4 locates "the
// (approximate) knee of the curves [JMF99]" without saying how; Kneedle makes it repeatable.

#include <dv/visemes/evaluation.h>

#include <dv/core/error.h>

#include <algorithm>
#include <cmath>

namespace dv::visemes {

std::optional<std::size_t> findKnee(const std::vector<double> &x, const std::vector<double> &y,
                                    const KneeOptions &options)
{
    const std::size_t n = x.size();
    if (y.size() != n)
        throw Error("knee: " + std::to_string(x.size()) + " x values but " + std::to_string(y.size()) + " y values");
    if (n < 3)
        return std::nullopt;
    for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(x[i]) || !std::isfinite(y[i]))
            throw Error("knee: the curve has a non-finite value at point " + std::to_string(i));
        if (i > 0 && !(x[i] > x[i - 1]))
            throw Error("knee: x must increase");
    }
    const auto [lo, hi] = std::minmax_element(y.begin(), y.end());
    if (*hi - *lo <= 0)
        return std::nullopt;

    // Step 1: normalise to the unit square.
    std::vector<double> xn(n), yn(n);
    for (std::size_t i = 0; i < n; ++i) {
        xn[i] = (x[i] - x.front()) / (x.back() - x.front());
        yn[i] = (y[i] - *lo) / (*hi - *lo);
    }
    using Shape = KneeOptions::Shape;
    Shape shape = options.shape;
    if (shape == Shape::Auto) {
        const bool decreasing = yn.back() < yn.front();
        double below = 0; // mean signed height of the curve under its chord
        for (std::size_t i = 0; i < n; ++i)
            below += yn.front() + (yn.back() - yn.front()) * xn[i] - yn[i];
        const bool convex = below > 0;
        shape = decreasing ? (convex ? Shape::ConvexDecreasing : Shape::ConcaveDecreasing)
                           : (convex ? Shape::ConvexIncreasing : Shape::ConcaveIncreasing);
    }
    // Step 2: turn the curve into a concave increasing one; `flip` reverses x.
    const bool flip = shape == Shape::ConcaveDecreasing || shape == Shape::ConvexIncreasing;
    const bool invert = shape == Shape::ConvexDecreasing || shape == Shape::ConvexIncreasing;
    std::vector<double> xt(n), diff(n);
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t src = flip ? n - 1 - i : i;
        xt[i] = flip ? 1.0 - xn[src] : xn[src];
        const double yt = invert ? 1.0 - yn[src] : yn[src];
        diff[i] = yt - xt[i]; // Step 3: the difference curve
    }
    auto original = [&](std::size_t i) { return flip ? n - 1 - i : i; };

    // Steps 4-5: local maxima of the difference curve, each with threshold
    // T = diff_max - S * mean(x_{i+1} - x_i); the first whose curve drops below T before
    // the next local maximum is the knee.
    const double meanStep = 1.0 / static_cast<double>(n - 1);
    std::optional<std::size_t> candidate;
    double threshold = 0;
    for (std::size_t i = 1; i + 1 < n; ++i) {
        if (diff[i] > diff[i - 1] && diff[i] >= diff[i + 1]) {
            candidate = i;
            threshold = diff[i] - options.sensitivity * meanStep;
            continue;
        }
        if (candidate && diff[i] < threshold)
            return original(*candidate);
    }
    if (candidate && diff[n - 1] < threshold)
        return original(*candidate);
    const auto best = static_cast<std::size_t>(std::max_element(diff.begin(), diff.end()) - diff.begin());
    return original(best);
}

} // namespace dv::visemes
