// [c, Δc, ΔΔc] by HTK's regression formula, window 2, against values computed by hand,
// including the first and last two frames where HTK replicates the edge frames.

#include "dv/gestures/features.h"

#include "dv/core/error.h"

#include <gtest/gtest.h>

using namespace dv::gestures;

namespace {

// c = 1, 2, 4, 7, 11 (and a second column 10 × that, to check the columns stay apart).
// Window 2: denominator 2 (1² + 2²) = 10; c beyond the ends is c₀ = 1 or c₄ = 11.
//  Δ₀ = (1·(c₁−c₋₁) + 2·(c₂−c₋₂)) / 10 = (1·(2−1) + 2·(4−1)) / 10 = 0.7
//  Δ₁ = (1·(4−1) + 2·(7−1)) / 10 = 1.5
//  Δ₂ = (1·(7−2) + 2·(11−1)) / 10 = 2.5
//  Δ₃ = (1·(11−4) + 2·(11−2)) / 10 = 2.5
//  Δ₄ = (1·(11−7) + 2·(11−4)) / 10 = 1.8
// ΔΔ from Δ = 0.7, 1.5, 2.5, 2.5, 1.8 the same way:
//  ΔΔ₀ = (0.8 + 2·1.8) / 10 = 0.44,  ΔΔ₁ = (1.8 + 2·1.8) / 10 = 0.54,
//  ΔΔ₂ = (1.0 + 2·1.1) / 10 = 0.32,  ΔΔ₃ = (−0.7 + 2·0.3) / 10 = −0.01,
//  ΔΔ₄ = (−0.7 + 2·(−0.7)) / 10 = −0.21
const double kC[] = {1, 2, 4, 7, 11};
const double kDelta[] = {0.7, 1.5, 2.5, 2.5, 1.8};
const double kAccel[] = {0.44, 0.54, 0.32, -0.01, -0.21};

FrameMatrix sequence()
{
    FrameMatrix c(5, 2);
    for (int t = 0; t < 5; ++t) {
        c.at(t, 0) = kC[t];
        c.at(t, 1) = 10 * kC[t];
    }
    return c;
}

} // namespace

TEST(GestureFeatures, DeltasMatchHtkRegressionAtTheEdges)
{
    const FrameMatrix d = regressionDeltas(sequence(), 2);
    ASSERT_EQ(d.frames, 5);
    ASSERT_EQ(d.dim, 2);
    for (int t = 0; t < 5; ++t) {
        EXPECT_NEAR(d.at(t, 0), kDelta[t], 1e-12) << "frame " << t;
        EXPECT_NEAR(d.at(t, 1), 10 * kDelta[t], 1e-11) << "frame " << t;
    }
}

TEST(GestureFeatures, FeaturesAreStaticDeltaAndAcceleration)
{
    const FrameMatrix f = deltaFeatures(sequence());
    ASSERT_EQ(f.dim, 6);
    for (int t = 0; t < 5; ++t) {
        EXPECT_EQ(f.at(t, 0), kC[t]);
        EXPECT_EQ(f.at(t, 1), 10 * kC[t]);
        EXPECT_NEAR(f.at(t, 2), kDelta[t], 1e-12);
        EXPECT_NEAR(f.at(t, 3), 10 * kDelta[t], 1e-11);
        EXPECT_NEAR(f.at(t, 4), kAccel[t], 1e-12) << "frame " << t;
        EXPECT_NEAR(f.at(t, 5), 10 * kAccel[t], 1e-11) << "frame " << t;
    }
}

TEST(GestureFeatures, WindowOneAndASingleFrame)
{
    // Θ = 1: (c_{t+1} − c_{t−1}) / 2, edges replicated: 0.5, 1.5, 2.5, 3.5, 2.
    const FrameMatrix d = regressionDeltas(sequence(), 1);
    const double expected[] = {0.5, 1.5, 2.5, 3.5, 2.0};
    for (int t = 0; t < 5; ++t)
        EXPECT_NEAR(d.at(t, 0), expected[t], 1e-12);
    const FrameMatrix one = regressionDeltas(sequence().slice(2, 3), 2);
    EXPECT_EQ(one.at(0, 0), 0.0);
    EXPECT_THROW(regressionDeltas(sequence(), 0), dv::Error);
}

TEST(GestureFeatures, GestureFeaturesAreSlicesOfTheUtterance)
{
    // Gesture [2, 5): its first frame's Δ is the utterance's Δ₂ = 2.5 (from frames 0..4),
    // not what the gesture alone would give with replicated edges ((7−4) + 2·(11−4)) / 10.
    const std::vector<Gesture> gestures{{0, 2, false}, {2, 5, false}};
    const std::vector<FrameMatrix> f = gestureFeatures(sequence(), gestures);
    ASSERT_EQ(f.size(), 2u);
    EXPECT_EQ(f[0].frames, 2);
    EXPECT_EQ(f[1].frames, 3);
    EXPECT_NEAR(f[1].at(0, 2), 2.5, 1e-12);
    EXPECT_NEAR(f[1].at(2, 4), kAccel[4], 1e-12);
    EXPECT_EQ(f[1], deltaFeatures(sequence()).slice(2, 5));
    EXPECT_THROW(gestureFeatures(sequence(), {{3, 6, false}}), dv::Error);
}
