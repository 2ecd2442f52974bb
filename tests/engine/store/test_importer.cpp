#include "dv/core/error.h"
#include "dv/store/corpusstore.h"
#include "dv/store/importer.h"
#include "dv/store/project.h"
#include "testutil.h"

#include <gtest/gtest.h>

using dv::Error;
using dv::Project;

namespace {

void copyData(const std::string &from, const std::filesystem::path &to)
{
    std::filesystem::copy_file(dvtest::dataPath(from), to);
}

std::string messageOf(const std::function<void()> &f)
{
    try {
        f();
    } catch (const Error &e) {
        return e.what();
    }
    return "(no error)";
}

bool contains(const std::vector<std::string> &lines, std::string_view fragment)
{
    for (const auto &l : lines) {
        if (l.find(fragment) != std::string::npos)
            return true;
    }
    return false;
}

} // namespace

TEST(Importer, GridClipsImportWithTheirOwnFrameRate)
{
    dvtest::TempDir dir;
    const auto media = dir / "grid";
    std::filesystem::create_directories(media);
    copyData("real/video/grid-id2_vcd_swwp2s.mpg", media / "swwp2s.mpg");
    copyData("real/video/grid-swwp2s.align", media / "swwp2s.align");
    copyData("real/video/grid-bbaf2n.mpg", media / "bbaf2n.mpg");

    const auto plan = dv::planFolderImport(media);
    ASSERT_EQ(plan.sources.size(), 2u);
    auto p = Project::create(dir / "grid.dvproj");
    const auto summary = dv::importSources(*p, plan.sources, {});
    EXPECT_EQ(summary.imported, 2) << summary.briefReport();
    EXPECT_EQ(summary.failed, 0);
    EXPECT_TRUE(contains(summary.messages, "bbaf2n: no label file")) << "a video without labels is reported";

    const auto id = dv::CorpusStore(*p).findUtterance("swwp2s");
    ASSERT_TRUE(id);
    const dv::Utterance u = dv::CorpusStore(*p).loadUtterance(*id);
    EXPECT_EQ(u.fps, dv::TimeBase(25, 1)) << "GRID is 25 fps, not 29.97";
    EXPECT_EQ(u.frameCount, 75);
    EXPECT_DOUBLE_EQ(u.duration, 3.0);
    EXPECT_EQ(u.width, 360);
    EXPECT_EQ(u.height, 288);
    EXPECT_TRUE(u.audioPath.empty()) << "the sound comes from the video's own track";
    ASSERT_EQ(u.tiers.tiers.size(), 1u);
    EXPECT_EQ(u.tiers.wordsTier(), 0);
    EXPECT_EQ(u.tiers.tiers[0].labels(),
              (std::vector<std::string>{"sil", "set", "white", "with", "p", "two", "soon", "sil"}));
    const auto info = dv::CorpusStore(*p).summary();
    EXPECT_EQ(info.totalFrames, 150);
    EXPECT_EQ(info.frameRates, (std::vector<std::string>{"25 fps"}));
}

TEST(Importer, MontrealAlignerOutputWithItsTranscript)
{
    dvtest::TempDir dir;
    copyData("real/labels/mfa-acoustic_corpus.TextGrid", dir / "acoustic_corpus.TextGrid");
    copyData("real/labels/mfa-acoustic_corpus.lab", dir / "acoustic_corpus.lab");
    const auto plan = dv::planFolderImport(dir.path());
    ASSERT_EQ(plan.sources.size(), 1u);
    EXPECT_EQ(plan.sources[0].labels.size(), 1u) << "the .lab is a transcript, not labels";
    EXPECT_FALSE(plan.sources[0].transcript.empty());

    auto p = Project::create(dir / "mfa.dvproj");
    const auto summary = dv::importSources(*p, plan.sources, {});
    ASSERT_EQ(summary.imported, 1) << summary.briefReport();
    const auto u = dv::CorpusStore(*p).loadUtterance(*dv::CorpusStore(*p).findUtterance("acoustic_corpus"));
    EXPECT_TRUE(u.transcript.starts_with("this is the acoustic corpus i'm talking pretty fast"));
    EXPECT_DOUBLE_EQ(u.duration, 26.72325);
    EXPECT_EQ(u.fps, dv::TimeBase::ntsc()) << "labels without video get the paper's 29.97 fps";
    const auto s = dv::CorpusStore(*p).utteranceSummary(u.id);
    ASSERT_TRUE(s);
    EXPECT_GT(s->phoneCount, 150);
    EXPECT_GT(s->wordCount, 50);
}

TEST(Importer, TimitPhnAndWrdMakeOneUtterance)
{
    dvtest::TempDir dir;
    dir.write("sa1.phn",
              "0 3050 h#\n3050 4559 sh\n4559 5723 ix\n5723 6642 hv\n6642 8772 eh\n8772 9190 dcl\n"
              "9190 10337 jh\n10337 11517 ih\n11517 12500 h#\n");
    dir.write("sa1.wrd", "3050 5723 she\n5723 10337 had\n10337 11517 your\n");
    const auto plan = dv::planFolderImport(dir.path());
    ASSERT_EQ(plan.sources.size(), 1u);
    auto p = Project::create(dir / "timit.dvproj");
    ASSERT_EQ(dv::importSources(*p, plan.sources, {}).imported, 1);
    const auto u = dv::CorpusStore(*p).loadUtterance(*dv::CorpusStore(*p).findUtterance("sa1"));
    ASSERT_EQ(u.tiers.tiers.size(), 2u);
    EXPECT_EQ(u.tiers.phonesTier(), 0);
    EXPECT_EQ(u.tiers.wordsTier(), 1);
    EXPECT_EQ(u.tiers.tiers[0].intervals[1].start, 3050 / 16000.0);
    EXPECT_EQ(u.tiers.tiers[1].intervals[1].label, "she");
}

TEST(Importer, MasterLabelFileEntriesFindTheirUtterances)
{
    dvtest::TempDir dir;
    dir.write("a.TextGrid",
              "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n0\n1\n<exists>\n1\n"
              "\"IntervalTier\"\n\"words\"\n0\n1\n1\n0\n1\n\"hello\"\n");
    dir.write("all.mlf", "#!MLF!#\n\"*/a.lab\"\n0 5000000 hh\n5000000 10000000 ow\n.\n\"*/zzz.lab\"\n0 100 x\n.\n");
    const auto plan = dv::planFolderImport(dir.path());
    ASSERT_EQ(plan.sources.size(), 1u);
    EXPECT_EQ(plan.sources[0].extraTiers.size(), 1u);
    EXPECT_TRUE(contains(plan.warnings, "zzz.lab")) << "an entry that matches nothing is reported";
    auto p = Project::create(dir / "m.dvproj");
    dv::importSources(*p, plan.sources, {});
    const auto u = dv::CorpusStore(*p).loadUtterance(*dv::CorpusStore(*p).findUtterance("a"));
    ASSERT_EQ(u.tiers.tiers.size(), 2u);
    EXPECT_EQ(u.tiers.tiers[1].labels(), (std::vector<std::string>{"hh", "ow"}));
}

TEST(Importer, ReimportSkipsOrReplaces)
{
    dvtest::TempDir dir;
    dir.write("x.phn", "0 1600 h#\n1600 3200 aa\n");
    auto p = Project::create(dir / "r.dvproj");
    const auto plan = dv::planFolderImport(dir.path());
    EXPECT_EQ(dv::importSources(*p, plan.sources, {}).imported, 1);
    EXPECT_EQ(dv::importSources(*p, plan.sources, {}).skipped, 1);
    dir.write("x.phn", "0 1600 h#\n1600 3200 iy\n");
    dv::ImportOptions replace;
    replace.replaceExisting = true;
    EXPECT_EQ(dv::importSources(*p, plan.sources, replace).replaced, 1);
    EXPECT_EQ(dv::CorpusStore(*p).loadUtterance(*dv::CorpusStore(*p).findUtterance("x")).tiers.tiers[0].intervals[1].label, "iy");
    EXPECT_EQ(dv::CorpusStore(*p).utterances().size(), 1u);
}

TEST(Importer, BadInputIsNamedAndDoesNotStopTheBatch)
{
    dvtest::TempDir dir;
    dir.write("good.phn", "0 1600 h#\n1600 3200 aa\n");
    dir.write("bad.phn", "0 1600 h#\n1600 32x0 aa\n");
    dir.write("broken.mp4", "this is not a video");
    auto p = Project::create(dir / "b.dvproj");
    const auto plan = dv::planFolderImport(dir.path());
    const auto summary = dv::importSources(*p, plan.sources, {});
    EXPECT_EQ(summary.imported, 1);
    EXPECT_EQ(summary.failed, 2);
    EXPECT_TRUE(contains(summary.messages, "bad.phn:2: end sample \"32x0\" is not a number"));
    EXPECT_TRUE(contains(summary.messages, "broken.mp4: cannot be read as a video"));

    const auto missing = dir / "nowhere" / "clip.mp4";
    EXPECT_NE(messageOf([&] { dv::sourceFromFiles({missing}); }).find(missing.string()), std::string::npos);
    EXPECT_NE(messageOf([&] { dv::sourceFromFiles({dir / "b.dvproj"}); }).find("neither a video"), std::string::npos);
    EXPECT_NE(messageOf([&] { dv::planFolderImport(dir / "nope"); }).find("no such folder"), std::string::npos);
}
