// §4.3: [c, Δc, ΔΔc] with HTK's regression deltas (HTK Book §5.9).

#include "dv/gestures/features.h"

#include "dv/core/error.h"

#include <algorithm>

namespace dv::gestures {

FrameMatrix regressionDeltas(const FrameMatrix &c, int window)
{
    if (window < 1)
        throw Error("the delta window must be at least 1 frame, not " + std::to_string(window));
    FrameMatrix d(c.frames, c.dim);
    if (c.frames == 0)
        return d;
    double denominator = 0;
    for (int theta = 1; theta <= window; ++theta)
        denominator += double(theta * theta);
    denominator *= 2;
    const int last = c.frames - 1;
    for (int t = 0; t < c.frames; ++t) {
        double *out = d.row(t);
        for (int theta = 1; theta <= window; ++theta) {
            // HTK replicates the first and last frame beyond the ends.
            const double *ahead = c.row(std::min(t + theta, last));
            const double *behind = c.row(std::max(t - theta, 0));
            for (int k = 0; k < c.dim; ++k)
                out[k] += double(theta) * (ahead[k] - behind[k]);
        }
        for (int k = 0; k < c.dim; ++k)
            out[k] /= denominator;
    }
    return d;
}

FrameMatrix deltaFeatures(const FrameMatrix &c, int window)
{
    const FrameMatrix delta = regressionDeltas(c, window);
    const FrameMatrix accel = regressionDeltas(delta, window);
    FrameMatrix f(c.frames, 3 * c.dim);
    for (int t = 0; t < c.frames; ++t) {
        double *out = f.row(t);
        std::copy(c.row(t), c.row(t) + c.dim, out);
        std::copy(delta.row(t), delta.row(t) + c.dim, out + c.dim);
        std::copy(accel.row(t), accel.row(t) + c.dim, out + 2 * c.dim);
    }
    return f;
}

std::vector<FrameMatrix> gestureFeatures(const FrameMatrix &c, const std::vector<Gesture> &gestures, int window)
{
    const FrameMatrix f = deltaFeatures(c, window);
    std::vector<FrameMatrix> out;
    out.reserve(gestures.size());
    for (const Gesture &g : gestures) {
        if (g.start < 0 || g.end > c.frames || g.start > g.end)
            throw Error("gesture [" + std::to_string(g.start) + ", " + std::to_string(g.end)
                        + ") lies outside the utterance's " + std::to_string(c.frames) + " frames");
        out.push_back(f.slice(g.start, g.end));
    }
    return out;
}

} // namespace dv::gestures
