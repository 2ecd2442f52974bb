#include "dv/core/phoneset.h"

#include <gtest/gtest.h>

#include <set>

using dv::PhoneClass;
using dv::PhoneSet;

TEST(PhoneSet, HasTheSixtyOneTimitLabelsFoldingToThirtyNine)
{
    const PhoneSet &ps = PhoneSet::timit();
    EXPECT_EQ(ps.phones().size(), 61u);
    std::set<std::string> labels;
    std::set<std::string> folded;
    for (const auto &p : ps.phones()) {
        labels.insert(std::string(p.label));
        if (!p.fold39.empty())
            folded.insert(std::string(p.fold39));
    }
    EXPECT_EQ(labels.size(), 61u);
    EXPECT_EQ(folded.size(), 39u);
}

TEST(PhoneSet, FoldsAsLeeAndHon)
{
    const PhoneSet &ps = PhoneSet::timit();
    EXPECT_EQ(ps.fold39("ao"), "aa");
    EXPECT_EQ(ps.fold39("ax-h"), "ah");
    EXPECT_EQ(ps.fold39("axr"), "er");
    EXPECT_EQ(ps.fold39("hv"), "hh");
    EXPECT_EQ(ps.fold39("ix"), "ih");
    EXPECT_EQ(ps.fold39("el"), "l");
    EXPECT_EQ(ps.fold39("em"), "m");
    EXPECT_EQ(ps.fold39("nx"), "n");
    EXPECT_EQ(ps.fold39("eng"), "ng");
    EXPECT_EQ(ps.fold39("zh"), "sh");
    EXPECT_EQ(ps.fold39("ux"), "uw");
    EXPECT_EQ(ps.fold39("pcl"), "sil");
    EXPECT_EQ(ps.fold39("h#"), "sil");
    EXPECT_EQ(ps.fold39("q"), "");
}

TEST(PhoneSet, ReadsArpabetStressAndSilenceSpellings)
{
    const PhoneSet &ps = PhoneSet::timit();
    auto ah0 = ps.parse("AH0");
    ASSERT_TRUE(ah0);
    EXPECT_EQ(ah0->info->label, "ah");
    EXPECT_EQ(ah0->stress, 0);
    auto iy1 = ps.parse("iy1");
    ASSERT_TRUE(iy1);
    EXPECT_EQ(iy1->stress, 1);
    auto b = ps.parse("B");
    ASSERT_TRUE(b);
    EXPECT_EQ(b->info->label, "b");
    EXPECT_EQ(b->stress, -1);
    EXPECT_FALSE(ps.parse("B1")) << "consonants carry no stress";
    for (const char *sil : {"", "sil", "SIL", "sp", "pau", "h#", "<sil>", "epi"})
        EXPECT_TRUE(ps.isSilence(sil)) << sil;
    EXPECT_FALSE(ps.parse("spn"));
    EXPECT_FALSE(ps.isSilence("m"));
    EXPECT_EQ(ps.parse("pcl")->info->phoneClass, PhoneClass::Closure);
    EXPECT_EQ(ps.parse("m")->info->place, dv::Place::Bilabial);
    EXPECT_EQ(ps.parse("f")->info->place, dv::Place::Labiodental);
}
