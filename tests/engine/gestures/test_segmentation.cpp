// §4.2 segmentation on trajectories whose speed minima are known: the articulators move
// from target to target along eased paths (speed zero at each target), as in figure 4.

#include "dv/gestures/segmentation.h"

#include "dv/core/error.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

using namespace dv::gestures;
using dv::TimeBase;

namespace {

// A 20-D trajectory through random targets reached at `targets` (frame numbers, first 0):
// between two targets c follows (1 − cos πu)/2, so the speed is zero at every target and
// peaks midway. Plus Gaussian noise of `noise` per parameter.
FrameMatrix easedTrajectory(const std::vector<int> &targets, std::mt19937 &rng, double noise = 0.0, int dim = 20)
{
    std::normal_distribution<double> n(0, 1);
    std::vector<std::vector<double>> poses;
    for (std::size_t k = 0; k < targets.size(); ++k) {
        std::vector<double> p(static_cast<std::size_t>(dim));
        for (double &v : p)
            v = n(rng);
        poses.push_back(p);
    }
    FrameMatrix c(targets.back() + 1, dim);
    for (std::size_t k = 0; k + 1 < targets.size(); ++k) {
        for (int t = targets[k]; t <= targets[k + 1]; ++t) {
            const double u = double(t - targets[k]) / double(targets[k + 1] - targets[k]);
            const double w = 0.5 * (1 - std::cos(std::numbers::pi * u));
            for (int d = 0; d < dim; ++d)
                c.at(t, d) = (1 - w) * poses[k][std::size_t(d)] + w * poses[k + 1][std::size_t(d)] + noise * n(rng);
        }
    }
    return c;
}

std::vector<int> boundaries(const Segmentation &s)
{
    std::vector<int> b;
    for (std::size_t i = 1; i < s.gestures.size(); ++i)
        b.push_back(s.gestures[i].start);
    return b;
}

void expectTiling(const Segmentation &s, int frames, int minFrames)
{
    ASSERT_FALSE(s.gestures.empty());
    EXPECT_EQ(s.gestures.front().start, 0);
    EXPECT_EQ(s.gestures.back().end, frames);
    for (std::size_t i = 0; i < s.gestures.size(); ++i) {
        EXPECT_GE(s.gestures[i].frames(), minFrames) << "gesture " << i;
        if (i > 0) {
            EXPECT_EQ(s.gestures[i].start, s.gestures[i - 1].end);
        }
    }
}

const TimeBase kNtsc = TimeBase::ntsc();

} // namespace

TEST(GestureSegmentation, BoundariesLandOnTheSpeedMinima)
{
    std::mt19937 rng(1);
    const std::vector<int> targets{0, 6, 11, 19, 24, 32, 37, 43, 52, 57, 64};
    for (const double noise : {0.0, 0.003}) {
        const FrameMatrix c = easedTrajectory(targets, rng, noise);
        const Segmentation s = segment(c, {}, kNtsc);
        expectTiling(s, c.frames, 3);
        const std::vector<int> b = boundaries(s);
        // The inner targets, each within a frame.
        ASSERT_EQ(b.size(), targets.size() - 2) << "noise " << noise << ": " << s.briefReport();
        for (std::size_t k = 0; k < b.size(); ++k)
            EXPECT_LE(std::abs(b[k] - targets[k + 1]), 1) << "boundary " << k << ", noise " << noise;
        EXPECT_EQ(s.speed.size(), std::size_t(c.frames));
    }
}

TEST(GestureSegmentation, SpeedIsInParameterUnitsPerSecond)
{
    // c moves by 1 per frame along one axis: 29.97 units per second.
    FrameMatrix c(10, 2);
    for (int t = 0; t < 10; ++t)
        c.at(t, 0) = t;
    const Segmentation s = segment(c, {}, kNtsc);
    for (const double v : s.speed)
        EXPECT_NEAR(v, 30000.0 / 1001.0, 1e-9);
    ASSERT_EQ(s.gestures.size(), 1u); // no extremum, one gesture
}

TEST(GestureSegmentation, CuttingAtMaximaTooAddsTheSpeedPeaks)
{
    std::mt19937 rng(2);
    const std::vector<int> targets{0, 10, 20, 30, 40};
    const FrameMatrix c = easedTrajectory(targets, rng);
    SegmentOptions o;
    o.cutAt = CutAt::MinimaAndMaxima;
    const Segmentation s = segment(c, {}, kNtsc, o);
    // Minima at 10, 20, 30 and maxima near 5, 15, 25, 35.
    const std::vector<int> b = boundaries(s);
    const std::vector<int> expected{5, 10, 15, 20, 25, 30, 35};
    ASSERT_EQ(b.size(), expected.size()) << s.briefReport();
    for (std::size_t k = 0; k < b.size(); ++k)
        EXPECT_LE(std::abs(b[k] - expected[k]), 1) << "boundary " << k;
    EXPECT_EQ(boundaries(segment(c, {}, kNtsc)).size(), 3u);
}

TEST(GestureSegmentation, MinimumLengthIsEnforced)
{
    // A straight path whose step per frame v_t is chosen so that the speed by central
    // differences, s_t = (v_{t-1} + v_t) / 2 per frame, has minima two frames apart:
    // v_6..9 = 1 3 4 2 gives s_7 = 2 < s_8 = 3.5 > s_9 = 3, and v_16..19 = 2 4 3 1 gives
    // s_17 = 3 < s_18 = 3.5 > s_19 = 2, amid steps of 5 (flat speed, no extremum).
    std::vector<double> v(6, 5.0);
    for (double x : {1, 3, 4, 2})
        v.push_back(x);
    v.insert(v.end(), 6, 5.0);
    for (double x : {2, 4, 3, 1})
        v.push_back(x);
    v.insert(v.end(), 6, 5.0);
    FrameMatrix c(int(v.size()) + 1, 20);
    for (int t = 1; t < c.frames; ++t)
        for (int d = 0; d < 20; ++d)
            c.at(t, d) = c.at(t - 1, d) + v[std::size_t(t) - 1] * (d % 2 ? 0.1 : -0.2);

    SegmentOptions o;
    o.smoothingSeconds = 0; // keep the close minima apart
    o.minFrames = 1;
    const Segmentation raw = segment(c, {}, kNtsc, o);
    ASSERT_EQ(boundaries(raw), (std::vector<int>{7, 9, 17, 19})) << "the fixture must make 2-frame pieces";

    o.minFrames = 3;
    const Segmentation s = segment(c, {}, kNtsc, o);
    expectTiling(s, c.frames, 3);
    EXPECT_EQ(s.merged, 2);
    EXPECT_EQ(s.extrema, 4);
    // Each 2-frame piece gave up the boundary where the speed is higher: 9 (s = 3 > 2 at
    // 7) and 17 (3 > 2 at 19).
    EXPECT_EQ(boundaries(s), (std::vector<int>{7, 19})) << s.briefReport();

    o.minFrames = 9;
    expectTiling(segment(c, {}, kNtsc, o), c.frames, 9);
}

TEST(GestureSegmentation, DefaultSmoothingKeepsGesturesAtLeastThreeFramesOnNoisyTracks)
{
    // Tracking noise on a slow, long movement: many tiny speed extrema.
    std::mt19937 rng(3);
    const FrameMatrix c = easedTrajectory({0, 40, 80, 120}, rng, 0.05);
    const Segmentation s = segment(c, {}, kNtsc);
    expectTiling(s, c.frames, 3);
}

TEST(GestureSegmentation, AFlaggedBurstInventsNoBoundary)
{
    std::mt19937 rng(4);
    const std::vector<int> targets{0, 24, 32, 40};
    const FrameMatrix clean = easedTrajectory(targets, rng, 0.002);
    const Segmentation reference = segment(clean, {}, kNtsc);
    ASSERT_EQ(boundaries(reference).size(), 2u) << reference.briefReport();

    // Failed fits inside the long first movement, where it speeds up and where it slows
    // down: c jumps about wildly on those frames.
    for (const auto &[first, last] : {std::pair{9, 14}, std::pair{16, 18}}) {
        FrameMatrix c = clean;
        std::vector<bool> flagged(static_cast<std::size_t>(c.frames), false);
        std::normal_distribution<double> n(0, 5);
        for (int t = first; t <= last; ++t) {
            flagged[std::size_t(t)] = true;
            for (int d = 0; d < c.dim; ++d)
                c.at(t, d) = n(rng);
        }
        c.at(first + 1, 3) = std::nan(""); // a failed fit may leave anything there
        const Segmentation s = segment(c, flagged, kNtsc);
        EXPECT_EQ(boundaries(s), boundaries(reference)) << "burst " << first << ".." << last << ": " << s.briefReport();
        EXPECT_EQ(s.flaggedFrames, last - first + 1);
        ASSERT_EQ(s.gestures.size(), 3u);
        EXPECT_TRUE(s.gestures[0].hasFlagged);
        EXPECT_FALSE(s.gestures[1].hasFlagged);
        EXPECT_FALSE(s.gestures[2].hasFlagged);
        // The flagged frames lie on the straight line between the good frames around them.
        const int a = first - 1, b = last + 1, t = first + 1;
        for (int d = 0; d < c.dim; ++d)
            EXPECT_NEAR(s.trajectory.at(t, d),
                        clean.at(a, d) + double(t - a) / (b - a) * (clean.at(b, d) - clean.at(a, d)), 1e-12);
    }
}

TEST(GestureSegmentation, InterpolatingAcrossACurveInventsNoBoundary)
{
    // At constant speed round a circle there is no extremum and one gesture. Interpolation
    // across flagged frames cuts the corner: the chord is shorter than the arc, so the
    // speed dips on the flagged frames. That dip is not a boundary.
    FrameMatrix c(60, 20);
    for (int t = 0; t < 60; ++t) {
        c.at(t, 0) = std::cos(2 * std::numbers::pi * t / 40.0);
        c.at(t, 1) = std::sin(2 * std::numbers::pi * t / 40.0);
    }
    ASSERT_EQ(segment(c, {}, kNtsc).gestures.size(), 1u);
    std::vector<bool> flagged(60, false);
    for (int t = 20; t < 28; ++t)
        flagged[std::size_t(t)] = true;
    const Segmentation s = segment(c, flagged, kNtsc);
    EXPECT_EQ(s.gestures.size(), 1u) << s.briefReport();
    EXPECT_GE(s.suppressed, 1);
    EXPECT_LT(s.speed[24], s.speed[10]) << "the fixture must make the interpolated speed dip";
}

TEST(GestureSegmentation, FlaggedFramesAtTheEndsAreHeld)
{
    FrameMatrix c(6, 1);
    for (int t = 0; t < 6; ++t)
        c.at(t, 0) = t * t;
    const FrameMatrix r = interpolateFlagged(c, {true, true, false, false, false, true});
    EXPECT_EQ(r.at(0, 0), 4);
    EXPECT_EQ(r.at(1, 0), 4);
    EXPECT_EQ(r.at(5, 0), 16);
    EXPECT_EQ(r.at(3, 0), 9);
}

TEST(GestureSegmentation, ShortAndStillAndBadInput)
{
    EXPECT_TRUE(segment(FrameMatrix(2, 20), {}, kNtsc).gestures.empty());
    const Segmentation still = segment(FrameMatrix(50, 20), {}, kNtsc);
    ASSERT_EQ(still.gestures.size(), 1u);
    EXPECT_EQ(still.gestures[0], (Gesture{0, 50, false}));
    EXPECT_THROW(segment(FrameMatrix(5, 2), std::vector<bool>(4, false), kNtsc), dv::Error);
    FrameMatrix nan(5, 2);
    nan.at(2, 1) = std::nan("");
    EXPECT_THROW(segment(nan, {}, kNtsc), dv::Error);
    SegmentOptions o;
    o.minFrames = 0;
    std::string why;
    EXPECT_FALSE(o.isValid(&why));
    EXPECT_FALSE(why.empty());
    EXPECT_THROW(segment(FrameMatrix(5, 2), {}, kNtsc, o), dv::Error);
}

TEST(GestureSegmentation, PhonesAGestureOverlaps)
{
    // 25 fps: gesture [2, 7) covers [0.08, 0.28) s.
    dv::Tier phones = dv::Tier::intervalTier("phones", 0, 0.4);
    phones.intervals = {{0, 0.1, "sil"}, {0.1, 0.12, ""}, {0.12, 0.2, "p"}, {0.2, 0.28, "a"}, {0.28, 0.4, "t"}};
    const TimeBase pal(25, 1);
    EXPECT_EQ(overlappedPhones({2, 7, false}, phones, pal), (std::vector<int>{0, 2, 3}));
    EXPECT_EQ(overlappedPhones({3, 5, false}, phones, pal), (std::vector<int>{2}));
    EXPECT_EQ(overlappedPhones({7, 10, false}, phones, pal), (std::vector<int>{4}));
    const auto labels = overlappedPhoneLabels({{0, 2, false}, {2, 7, false}}, phones, pal);
    EXPECT_EQ(labels, (std::vector<std::vector<std::string>>{{"sil"}, {"sil", "p", "a"}}));
    EXPECT_THROW(overlappedPhones({0, 2, false}, dv::Tier::pointTier("x", 0, 1), pal), dv::Error);
}
