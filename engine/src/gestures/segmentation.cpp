// §4.2: gesture boundaries at the zero-crossings of d/dt |dc/dt|. The choices (smoothing,
// minima only, minimum length, flagged frames) are explained in dv/gestures/segmentation.h.

#include "dv/gestures/segmentation.h"

#include "dv/core/error.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace dv::gestures {

bool SegmentOptions::isValid(std::string *error) const
{
    auto fail = [&](const std::string &why) {
        if (error)
            *error = why;
        return false;
    };
    if (!std::isfinite(smoothingSeconds) || smoothingSeconds < 0 || smoothingSeconds > 1)
        return fail("the speed smoothing must be between 0 and 1 second");
    if (minFrames < 1 || minFrames > 1000)
        return fail("the shortest gesture must be between 1 and 1000 frames");
    if (cutAt != CutAt::Minima && cutAt != CutAt::MinimaAndMaxima)
        return fail("unknown kind of boundary");
    return true;
}

std::string Segmentation::briefReport() const
{
    std::ostringstream s;
    const int frames = trajectory.frames;
    s << gestures.size() << " gestures over " << frames << " frames";
    if (!gestures.empty())
        s << " (mean " << std::fixed << std::setprecision(1) << double(frames) / double(gestures.size()) << " frames)";
    s << "; " << extrema << " speed extrema, " << merged << " merged into a neighbour to keep the minimum length";
    if (flaggedFrames > 0)
        s << "; " << flaggedFrames << " flagged frames interpolated, " << suppressed << " extrema beside them not cut";
    return s.str();
}

FrameMatrix interpolateFlagged(const FrameMatrix &c, const std::vector<bool> &flagged)
{
    FrameMatrix out = c;
    if (flagged.empty())
        return out;
    int prevGood = -1;
    for (int t = 0; t <= c.frames; ++t) {
        if (t < c.frames && flagged[std::size_t(t)])
            continue;
        // Frames (prevGood, t) are a flagged run (maybe empty); t is good or the end.
        const int a = prevGood + 1;
        if (a < t) {
            for (int f = a; f < t; ++f) {
                double *r = out.row(f);
                if (prevGood >= 0 && t < c.frames) {
                    const double w = double(f - prevGood) / double(t - prevGood);
                    for (int d = 0; d < c.dim; ++d)
                        r[d] = (1 - w) * c.at(prevGood, d) + w * c.at(t, d);
                } else if (prevGood >= 0) {
                    std::copy(c.row(prevGood), c.row(prevGood) + c.dim, r);
                } else if (t < c.frames) {
                    std::copy(c.row(t), c.row(t) + c.dim, r);
                }
                // No good frame at all: left as it is.
            }
        }
        prevGood = t;
    }
    return out;
}

namespace {

std::vector<double> speedOf(const FrameMatrix &c, double frameSeconds)
{
    std::vector<double> s(std::size_t(c.frames), 0.0);
    if (c.frames < 2)
        return s;
    for (int t = 0; t < c.frames; ++t) {
        const int lo = std::max(0, t - 1), hi = std::min(c.frames - 1, t + 1);
        const double dt = double(hi - lo) * frameSeconds;
        double sum = 0;
        for (int d = 0; d < c.dim; ++d) {
            const double v = (c.at(hi, d) - c.at(lo, d)) / dt;
            sum += v * v;
        }
        s[std::size_t(t)] = std::sqrt(sum);
    }
    // The ends repeat their neighbour's central difference: a one-sided difference
    // measures something else (on a curve it is longer than the two-frame chord), and the
    // change of formula alone would put a speed extremum one frame from each end.
    if (c.frames >= 3) {
        s.front() = s[1];
        s.back() = s[s.size() - 2];
    }
    return s;
}

std::vector<double> gaussianSmooth(const std::vector<double> &x, double sigmaFrames)
{
    if (sigmaFrames < 1e-3 || x.size() < 2)
        return x;
    const int radius = int(std::ceil(3 * sigmaFrames));
    std::vector<double> w(std::size_t(radius) + 1);
    for (int k = 0; k <= radius; ++k)
        w[std::size_t(k)] = std::exp(-0.5 * double(k * k) / (sigmaFrames * sigmaFrames));
    const int n = int(x.size());
    std::vector<double> y(x.size());
    for (int t = 0; t < n; ++t) {
        // Renormalised at the edges rather than padded, so the ends are not pulled to zero
        // or to a replicated value.
        double sum = 0, weight = 0;
        for (int k = -radius; k <= radius; ++k) {
            const int u = t + k;
            if (u < 0 || u >= n)
                continue;
            const double wk = w[std::size_t(std::abs(k))];
            sum += wk * x[std::size_t(u)];
            weight += wk;
        }
        y[std::size_t(t)] = sum / weight;
    }
    return y;
}

struct Extremum
{
    int frame;
    bool minimum;
};

// Zero-crossings of the discrete derivative s(t+1) − s(t). A flat run between a fall and a
// rise (or a rise and a fall) is one extremum at its middle frame.
std::vector<Extremum> extremaOf(const std::vector<double> &s)
{
    std::vector<Extremum> out;
    const int n = int(s.size());
    if (n < 3)
        return out;
    const double scale = *std::max_element(s.begin(), s.end());
    // Differences below this are rounding, not movement (a constant trajectory).
    const double zero = 1e-12 * std::max(scale, 1e-300);
    int prevSign = 0;
    int flatStart = -1;
    for (int t = 0; t + 1 < n; ++t) {
        const double d = s[std::size_t(t) + 1] - s[std::size_t(t)];
        const int sign = d > zero ? 1 : (d < -zero ? -1 : 0);
        if (sign == 0) {
            if (flatStart < 0)
                flatStart = t;
            continue;
        }
        if (prevSign != 0 && sign != prevSign) {
            const int first = flatStart >= 0 ? flatStart : t;
            out.push_back({(first + t) / 2, prevSign < 0});
        }
        prevSign = sign;
        flatStart = -1;
    }
    return out;
}

} // namespace

Segmentation segment(const FrameMatrix &c, const std::vector<bool> &flagged, TimeBase rate,
                     const SegmentOptions &options)
{
    std::string why;
    if (!options.isValid(&why))
        throw Error("gesture segmentation: " + why);
    if (!rate.isValid())
        throw Error("gesture segmentation: the frame rate " + rate.toString() + " is not positive");
    if (!flagged.empty() && int(flagged.size()) != c.frames)
        throw Error("gesture segmentation: " + std::to_string(flagged.size()) + " flags for " + std::to_string(c.frames)
                    + " frames");
    auto isFlagged = [&](int t) { return !flagged.empty() && t >= 0 && t < c.frames && flagged[std::size_t(t)]; };

    Segmentation seg;
    for (int t = 0; t < c.frames; ++t) {
        if (isFlagged(t)) {
            ++seg.flaggedFrames;
            continue;
        }
        for (int d = 0; d < c.dim; ++d)
            if (!std::isfinite(c.at(t, d)))
                throw Error("gesture segmentation: parameter " + std::to_string(d) + " of frame " + std::to_string(t)
                            + " is not a finite number");
    }
    seg.trajectory = interpolateFlagged(c, flagged);
    const int n = c.frames;
    seg.speed = gaussianSmooth(speedOf(seg.trajectory, rate.frameDuration()), options.smoothingSeconds * rate.fps());
    if (n < options.minFrames)
        return seg;

    // Candidate boundaries: frames 1 .. n-1 (a boundary at 0 would make an empty gesture).
    std::vector<int> cuts;
    for (const Extremum &e : extremaOf(seg.speed)) {
        if (!e.minimum && options.cutAt == CutAt::Minima)
            continue;
        if (e.frame < 1 || e.frame > n - 1)
            continue;
        ++seg.extrema;
        // The speed of frames next to a flagged one is computed from interpolated values:
        // no boundary there (see the header).
        if (isFlagged(e.frame - 1) || isFlagged(e.frame) || isFlagged(e.frame + 1)) {
            ++seg.suppressed;
            continue;
        }
        cuts.push_back(e.frame);
    }

    // Minimum length: the shortest short piece gives up its less pronounced boundary.
    auto pieceLength = [&](std::size_t i) {
        const int start = i == 0 ? 0 : cuts[i - 1];
        const int end = i == cuts.size() ? n : cuts[i];
        return end - start;
    };
    for (;;) {
        std::size_t shortest = cuts.size() + 1;
        int shortestLength = options.minFrames;
        for (std::size_t i = 0; i <= cuts.size(); ++i) {
            const int length = pieceLength(i);
            if (length < shortestLength) {
                shortestLength = length;
                shortest = i;
            }
        }
        if (shortest > cuts.size() || cuts.empty())
            break;
        std::size_t drop; // index into cuts
        if (shortest == 0)
            drop = 0;
        else if (shortest == cuts.size())
            drop = cuts.size() - 1;
        else
            drop = seg.speed[std::size_t(cuts[shortest])] > seg.speed[std::size_t(cuts[shortest - 1])] ? shortest
                                                                                                       : shortest - 1;
        cuts.erase(cuts.begin() + std::ptrdiff_t(drop));
        ++seg.merged;
    }

    int start = 0;
    cuts.push_back(n);
    for (const int end : cuts) {
        Gesture g{start, end, false};
        for (int t = start; t < end && !g.hasFlagged; ++t)
            g.hasFlagged = isFlagged(t);
        seg.gestures.push_back(g);
        start = end;
    }
    return seg;
}

std::vector<int> overlappedPhones(const Gesture &g, const Tier &phones, TimeBase rate)
{
    if (!phones.isInterval())
        throw Error("the phone tier \"" + phones.name + "\" is a point tier; gestures overlap intervals");
    const double t0 = rate.frameToSeconds(g.start), t1 = rate.frameToSeconds(g.end);
    std::vector<int> out;
    for (int i = 0; i < int(phones.intervals.size()); ++i) {
        const Interval &p = phones.intervals[std::size_t(i)];
        if (p.label.empty())
            continue;
        if (std::min(t1, p.end) - std::max(t0, p.start) > Tier::kEpsilon)
            out.push_back(i);
    }
    return out;
}

std::vector<std::vector<std::string>> overlappedPhoneLabels(const std::vector<Gesture> &gestures, const Tier &phones,
                                                            TimeBase rate)
{
    std::vector<std::vector<std::string>> out;
    out.reserve(gestures.size());
    for (const Gesture &g : gestures) {
        std::vector<std::string> labels;
        for (const int i : overlappedPhones(g, phones, rate))
            labels.push_back(phones.intervals[std::size_t(i)].label);
        out.push_back(std::move(labels));
    }
    return out;
}

} // namespace dv::gestures
