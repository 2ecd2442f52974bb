#include "dv/core/tier.h"

#include <gtest/gtest.h>

using dv::Interval;
using dv::Tier;
using dv::TierSet;

namespace {

Tier sample()
{
    Tier t = Tier::intervalTier("phones", 0.0, 1.0);
    t.intervals = {{0.0, 0.2, "pau"}, {0.2, 0.5, "hh"}, {0.5, 1.0, "ah"}};
    return t;
}

} // namespace

TEST(Tier, FindsIntervalsAndBoundaries)
{
    const Tier t = sample();
    EXPECT_EQ(t.intervalAt(0.0), 0);
    EXPECT_EQ(t.intervalAt(0.2), 1);
    EXPECT_EQ(t.intervalAt(0.99), 2);
    EXPECT_EQ(t.intervalAt(1.0), 2);
    EXPECT_EQ(t.intervalAt(1.5), -1);
    EXPECT_EQ(t.boundaryCount(), 2);
    EXPECT_EQ(t.boundaryNear(0.49, 0.02), 2);
    EXPECT_EQ(t.boundaryNear(0.35, 0.02), 0);
}

TEST(Tier, InsertMoveRemoveBoundary)
{
    Tier t = sample();
    const auto b = t.insertBoundary(0.7, "x");
    ASSERT_TRUE(b);
    EXPECT_EQ(*b, 3);
    EXPECT_EQ(t.intervals.size(), 4u);
    EXPECT_EQ(t.intervals[2], (Interval{0.5, 0.7, "ah"}));
    EXPECT_EQ(t.intervals[3], (Interval{0.7, 1.0, "x"}));
    EXPECT_FALSE(t.insertBoundary(0.7)) << "on an existing boundary";
    EXPECT_FALSE(t.insertBoundary(1.2)) << "outside the tier";

    EXPECT_TRUE(t.moveBoundary(2, 0.6));
    EXPECT_EQ(t.intervals[1].end, 0.6);
    EXPECT_EQ(t.intervals[2].start, 0.6);
    EXPECT_FALSE(t.moveBoundary(2, 0.75)) << "past the next boundary";
    EXPECT_FALSE(t.moveBoundary(2, 0.2)) << "onto the previous boundary";
    EXPECT_FALSE(t.moveBoundary(0, 0.1)) << "the tier's start is not movable";

    EXPECT_TRUE(t.removeBoundary(3));
    EXPECT_EQ(t.intervals.size(), 3u);
    EXPECT_EQ(t.intervals[2], (Interval{0.6, 1.0, "ah x"}));
    std::string why;
    EXPECT_TRUE(t.isValid(&why)) << why;
}

TEST(Tier, ValidationNamesTheProblem)
{
    Tier t = sample();
    t.intervals[1].start = 0.1; // overlaps interval 1
    std::string why;
    EXPECT_FALSE(t.isValid(&why));
    EXPECT_NE(why.find("interval 2"), std::string::npos) << why;
    EXPECT_NE(why.find("overlaps"), std::string::npos) << why;
}

TEST(Tier, FillGaps)
{
    const auto filled = dv::fillGaps({{0.1, 0.2, "a"}, {0.3, 0.4, "b"}}, 0.0, 0.5);
    ASSERT_EQ(filled.size(), 5u);
    EXPECT_EQ(filled[0], (Interval{0.0, 0.1, ""}));
    EXPECT_EQ(filled[2], (Interval{0.2, 0.3, ""}));
    EXPECT_EQ(filled[4], (Interval{0.4, 0.5, ""}));
}

TEST(TierSet, RecognisesAlignerTierNames)
{
    for (const char *name : {"words", "word", "Words", "speaker1 - words", "61 - words"})
        EXPECT_TRUE(dv::isWordsTierName(name)) << name;
    for (const char *name : {"phones", "phone", "PHONES", "michael - phones"})
        EXPECT_TRUE(dv::isPhonesTierName(name)) << name;
    EXPECT_FALSE(dv::isPhonesTierName("phonetic"));
    EXPECT_FALSE(dv::isWordsTierName("keywords"));
    TierSet set;
    set.tiers.push_back(Tier::intervalTier("notes", 0, 1));
    set.tiers.push_back(Tier::intervalTier("spk - phones", 0, 1));
    set.tiers.push_back(Tier::intervalTier("spk - words", 0, 1));
    EXPECT_EQ(set.phonesTier(), 1);
    EXPECT_EQ(set.wordsTier(), 2);
}
