#include "dv/core/timebase.h"

#include <gtest/gtest.h>

#include <cmath>

using dv::TimeBase;

TEST(TimeBase, NtscFramesOverTwoHoursDoNotDrift)
{
    const TimeBase tb = TimeBase::ntsc();
    // Two hours at 30000/1001 fps.
    const std::int64_t frames = std::int64_t(std::ceil(2 * 3600 * 30000.0 / 1001.0));
    ASSERT_EQ(frames, 215785);
    for (std::int64_t n = 0; n <= frames; ++n) {
        const double t = tb.frameToSeconds(n);
        // Exact: n * 1001 / 30000, one correctly rounded division.
        const double exact = double(n * 1001) / 30000.0;
        ASSERT_EQ(t, exact) << "frame " << n;
        ASSERT_EQ(tb.secondsToFrame(t), n) << "frame " << n;
        ASSERT_EQ(tb.nearestFrame(t), n) << "frame " << n;
        // Half a frame into the frame is still the frame.
        ASSERT_EQ(tb.secondsToFrame(t + 0.5 * tb.frameDuration()), n) << "frame " << n;
    }
    // The last frame starts at 215785 * 1001 / 30000 = 7200.026... s.
    EXPECT_NEAR(tb.frameToSeconds(frames), 7200.02617, 1e-5);
    // Drift would show at the end first: the last frame lies exactly where it should.
    EXPECT_EQ(tb.secondsToFrame(7200.02617), frames);
    EXPECT_EQ(tb.secondsToFrame(7200.0261), frames - 1);
}

TEST(TimeBase, GridRateIsIntegral)
{
    const TimeBase tb(25, 1);
    EXPECT_EQ(tb.frameToSeconds(75), 3.0);
    EXPECT_EQ(tb.secondsToFrame(2.98), 74);
    EXPECT_EQ(tb.describe(), "25 fps");
    EXPECT_EQ(tb.toString(), "25");
}

TEST(TimeBase, FromFpsRecognisesStandardRates)
{
    EXPECT_EQ(TimeBase::fromFps(29.97), TimeBase(30000, 1001));
    EXPECT_EQ(TimeBase::fromFps(30000.0 / 1001.0), TimeBase(30000, 1001));
    EXPECT_EQ(TimeBase::fromFps(23.976), TimeBase(24000, 1001));
    EXPECT_EQ(TimeBase::fromFps(59.94), TimeBase(60000, 1001));
    EXPECT_EQ(TimeBase::fromFps(25.0), TimeBase(25, 1));
    const TimeBase odd = TimeBase::fromFps(12.5);
    EXPECT_EQ(odd.num(), 25);
    EXPECT_EQ(odd.den(), 2);
    EXPECT_FALSE(TimeBase::fromFps(0.0).isValid());
    EXPECT_FALSE(TimeBase::fromFps(-3).isValid());
    EXPECT_EQ(TimeBase::ntsc().describe(), "29.97 fps");
}

TEST(TimeBase, SnapToFrame)
{
    const TimeBase tb(25, 1);
    EXPECT_DOUBLE_EQ(tb.snapToFrame(0.519), 0.52);
    EXPECT_DOUBLE_EQ(tb.snapToFrame(0.499), 0.48);
}
