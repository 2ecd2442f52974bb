#include "dv/core/error.h"
#include "dv/io/labelfile.h"
#include "dv/io/segmentlabels.h"
#include "testutil.h"

#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <iterator>

using dv::Error;
using dv::Interval;
using dv::Tier;
using namespace dv::io;

namespace {

// Runs `read` and checks that it throws an error at `line` whose text contains `fragment`.
void expectError(const std::function<void()> &read, int line, std::string_view fragment)
{
    try {
        read();
        ADD_FAILURE() << "no error; expected \"" << fragment << "\"";
    } catch (const Error &e) {
        EXPECT_EQ(e.line(), line) << e.what();
        EXPECT_FALSE(e.file().empty()) << e.what();
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos)
            << "message \"" << e.what() << "\" does not contain \"" << fragment << "\"";
    }
}

std::string readFileBytesForTranscriptTest(const std::filesystem::path &path)
{
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

Tier phones()
{
    Tier t = Tier::intervalTier("phones", 0, 0.9);
    t.intervals = {{0, 0.1, "h#"}, {0.1, 0.25, "sh"}, {0.25, 0.4, "iy"}, {0.4, 0.6, ""}, {0.6, 0.9, "h#"}};
    return t;
}

} // namespace

// ---------------------------------------------------------------- TIMIT

TEST(Timit, RoundTripKeepsSampleExactBoundaries)
{
    const Tier t = phones();
    const std::string text = formatTimit(t);
    EXPECT_EQ(text, "0 1600 h#\n1600 4000 sh\n4000 6400 iy\n9600 14400 h#\n");
    const Tier back = parseTimit(text, "x.phn");
    EXPECT_EQ(back, t) << "the empty interval comes back as the gap it was written as";
    EXPECT_EQ(formatTimit(back), text);
    // A .wrd file at another sample rate.
    const Tier words = parseTimit("100 2000 she\n2000 4400 had\n", "x.wrd", 8000, "words");
    EXPECT_EQ(words.name, "words");
    EXPECT_EQ(words.intervals[1], (Interval{0.0125, 0.25, "she"}));
    EXPECT_EQ(formatTimit(words, 8000), "100 2000 she\n2000 4400 had\n");
}

TEST(Timit, RefusesMalformedInput)
{
    auto parse = [](std::string text) { return [text] { parseTimit(text, "bad.phn"); }; };
    expectError(parse("0 1600 h#\n1600 sh\n"), 2, "expected \"start end label\"");
    expectError(parse("0 1600 h#\n1600 40x0 sh\n"), 2, "\"40x0\" is not a number");
    expectError(parse("0 1600 h#\n1600 4000.5 sh\n"), 2, "not a whole number");
    expectError(parse("0 1600 h#\n1500 4000 sh\n"), 2, "overlap");
    expectError(parse("0 1600 h#\n4000 1600 sh\n"), 2, "before or where it starts");
    expectError(parse("0 1600 h#\n-5 4000 sh\n"), 2, "negative start time");
    expectError(parse("\n\n"), 0, "holds no segments");
}

// ---------------------------------------------------------------- HTK

TEST(Htk, LabRoundTripIn100NanosecondUnits)
{
    const Tier t = phones();
    const std::string text = formatHtkLab(t);
    EXPECT_EQ(text, "0 1000000 h#\n1000000 2500000 sh\n2500000 4000000 iy\n6000000 9000000 h#\n");
    EXPECT_EQ(parseHtkLab(text, "x.lab"), t);
}

TEST(Htk, ReadsScoresAuxLevelsAndAlternatives)
{
    const Tier t = parseHtkLab("0 100 a -12.5 WORD\n100 200 b\n///\n0 200 c\n", "x.lab");
    ASSERT_EQ(t.intervals.size(), 2u);
    EXPECT_EQ(t.intervals[0].label, "a");
    EXPECT_EQ(t.intervals[1].end, 200e-7);
}

TEST(Htk, RefusesMalformedInput)
{
    auto parse = [](std::string text) { return [text] { parseHtkLab(text, "bad.lab"); }; };
    expectError(parse("0 100 a\n100 b\n"), 2, "expected \"start end label\"");
    expectError(parse("0 100 a\n100 2O0 b\n"), 2, "\"2O0\" is not a number");
    expectError(parse("0 100 a\n100 200.5 b\n"), 2, "not a whole number");
    expectError(parse("0 100 a\n50 200 b\n"), 2, "overlap");
    expectError(parse("0 100 a\n300 200 b\n"), 2, "before or where it starts");
    expectError(parse("hello world\n"), 1, "transcript");
}

TEST(Htk, MlfRoundTripAndErrors)
{
    MlfEntry a{"\"*/sa1.lab\"", "sa1", phones()};
    Tier other = Tier::intervalTier("phones", 0, 0.5);
    other.intervals = {{0, 0.5, "pau"}};
    MlfEntry b{"\"/corpus/dr1/si2.rec\"", "si2", other};
    const std::string text = formatHtkMlf({a, b});
    const auto back = parseHtkMlf(text, "x.mlf");
    ASSERT_EQ(back.size(), 2u);
    EXPECT_EQ(back[0].name, "sa1");
    EXPECT_EQ(back[0].tier, a.tier);
    EXPECT_EQ(back[1].name, "si2");
    EXPECT_EQ(back[1].pattern, "\"/corpus/dr1/si2.rec\"");
    EXPECT_EQ(back[1].tier, other);
    EXPECT_EQ(formatHtkMlf(back), text);

    auto parse = [](std::string t) { return [t] { parseHtkMlf(t, "bad.mlf"); }; };
    expectError(parse("\"*/a.lab\"\n0 1 x\n.\n"), 1, "#!MLF!#");
    expectError(parse("#!MLF!#\n\"*/a.lab\"\n0 100 x\n"), 3, "no closing \".\" line");
    expectError(parse("#!MLF!#\n*/a.lab\n0 100 x\n.\n"), 2, "quoted file pattern");
    expectError(parse("#!MLF!#\n\"*/a.lab\"\n0 100 x\n\"*/b.lab\"\n0 100 y\n.\n"), 4, "not closed by a line");
    expectError(parse("#!MLF!#\n\"*/a.lab\" -> dir\n"), 2, "not supported");
    expectError(parse("#!MLF!#\n\"*/a.lab\"\n0 100 x\n50 200 y\n.\n"), 4, "overlap");
}

// ---------------------------------------------------------------- Festival

TEST(Festival, SegsRoundTrip)
{
    const std::string text = "separator ;\nnfields 1\n#\n0.19 100 pau\n0.27 100 dh\n0.335 100 ax\n0.5 100 pau\n";
    const Tier t = parseFestivalSegs(text, "x.segs");
    ASSERT_EQ(t.intervals.size(), 4u);
    EXPECT_EQ(t.intervals[0], (Interval{0, 0.19, "pau"}));
    EXPECT_EQ(t.intervals[2], (Interval{0.27, 0.335, "ax"}));
    EXPECT_EQ(formatFestivalSegs(t), text);
    EXPECT_EQ(parseFestivalSegs(formatFestivalSegs(t), "y.segs"), t);
}

TEST(Festival, RefusesMalformedInput)
{
    auto parse = [](std::string text) { return [text] { parseFestivalSegs(text, "bad.segs"); }; };
    expectError(parse("#\n0.19 100 pau\n0.1 100 dh\n"), 3, "before or where it starts");
    expectError(parse("#\n0.19 100 pau\nx.27 100 dh\n"), 3, "end time \"x.27\" is not a number");
    expectError(parse("#\n0.19 100 pau\n0.27 dh\n"), 3, "only two fields");
    expectError(parse("#\n0.19 100 pau\n0.27\n"), 3, "only the time");
    expectError(parse("#\n0.19 1oo pau\n"), 2, "colour field");
    expectError(parse("hello there\nfoo\n"), 1, "not a Festival segment file");
}

// ---------------------------------------------------------------- dispatch and real files

TEST(LabelFile, FormatsByExtensionAndId)
{
    EXPECT_EQ(labelFormatFromPath("a/b.TextGrid"), LabelFormat::TextGrid);
    EXPECT_EQ(labelFormatFromPath("b.textgrid"), LabelFormat::TextGrid);
    EXPECT_EQ(labelFormatFromPath("b.PHN"), LabelFormat::TimitPhn);
    EXPECT_EQ(labelFormatFromPath("b.mlf"), LabelFormat::HtkMlf);
    EXPECT_EQ(labelFormatFromPath("b.align"), LabelFormat::GridAlign);
    EXPECT_FALSE(labelFormatFromPath("b.wav"));
    EXPECT_EQ(labelFormatFromId("TextGrid"), LabelFormat::TextGrid);
    EXPECT_EQ(labelFormatFromId("lab"), LabelFormat::HtkLab);
    EXPECT_FALSE(labelFormatFromId("eaf")) << "ELAN comes from a plugin";
}

TEST(LabelFileReal, HtkMonophonesFromJsut)
{
    const auto set
        = readLabelFile(dvtest::dataPath("real/labels/nnmnkwii-jsut-BASIC5000_0001.lab"), LabelFormat::HtkLab);
    const Tier &t = set.tiers.at(0);
    EXPECT_EQ(t.name, "phones");
    EXPECT_EQ(t.intervals[0], (Interval{0, 0.3125, "silB"}));
    EXPECT_EQ(t.intervals[1].label, "m");
    // 7524999 units: an odd value that must survive exactly.
    EXPECT_EQ(t.intervals[6].end, 7524999 / 1e7);
    const std::string written = formatLabelFile(set, LabelFormat::HtkLab);
    EXPECT_NE(written.find("6525000 7524999 m\n"), std::string::npos);
}

TEST(LabelFileReal, HtkRightAlignedColumnsFromVctk)
{
    const auto set = readLabelFile(dvtest::dataPath("real/labels/nnmnkwii-vctk-p225_001.lab"), LabelFormat::HtkLab);
    const Tier &t = set.tiers.at(0);
    ASSERT_EQ(t.intervals.size(), 15u);
    EXPECT_EQ(t.intervals[2], (Interval{0.285, 0.36, "p"}));
    EXPECT_EQ(t.intervals[14].end, 2.04);
}

TEST(LabelFileReal, HtsFullContextLabelsFromArcticGiveTheCentralPhone)
{
    const auto path = dvtest::dataPath("real/labels/nnmnkwii-arctic_a0001-phone_align-fullcontext.lab");
    const auto set = readLabelFile(path, LabelFormat::HtkLab);
    const Tier &t = set.tiers.at(0);
    EXPECT_EQ(t.intervals[0], (Interval{0, 0.205, "sil"}));
    EXPECT_EQ(t.intervals[1].label, "ao");
    EXPECT_EQ(t.intervals[2].label, "th");
    EXPECT_EQ(t.intervals[3].label, "er");
    LabelReadOptions verbatim;
    verbatim.htsCentralPhone = false;
    const auto full = readLabelFile(path, LabelFormat::HtkLab, verbatim);
    EXPECT_TRUE(full.tiers[0].intervals[1].label.starts_with("sil^sil-ao+th=er@"));
}

TEST(LabelFileReal, GridAlignmentIn25000thsOfASecond)
{
    const auto set = readLabelFile(dvtest::dataPath("real/video/grid-swwp2s.align"), LabelFormat::GridAlign);
    const Tier &t = set.tiers.at(0);
    EXPECT_EQ(t.name, "words");
    ASSERT_EQ(t.intervals.size(), 8u);
    EXPECT_EQ(t.intervals[1], (Interval{0.49, 0.77, "set"}));
    EXPECT_EQ(t.intervals[6].label, "soon");
    EXPECT_EQ(t.intervals[7].end, 2.98);
    EXPECT_EQ(formatLabelFile(set, LabelFormat::GridAlign).substr(0, 24), "0 12250 sil\n12250 19250 ");
}

TEST(LabelFileReal, MfaTranscriptsAreTranscriptsNotTimedLabels)
{
    const auto lab = dvtest::dataPath("real/labels/mfa-acoustic_corpus.lab");
    EXPECT_TRUE(looksLikeTranscript(readFileBytesForTranscriptTest(lab)));
    const auto words = readTranscript(lab);
    ASSERT_GT(words.size(), 10u);
    EXPECT_EQ(words[0], "this");
    // The transcript is what MFA aligned: its words are the TextGrid's non-empty words.
    const auto grid
        = readLabelFile(dvtest::dataPath("real/labels/mfa-acoustic_corpus.TextGrid"), LabelFormat::TextGrid);
    const auto aligned = grid.tiers[std::size_t(grid.wordsTier())].labels();
    EXPECT_EQ(aligned.front(), words.front());
    EXPECT_EQ(aligned.back(), words.back());
    expectError([&] { readLabelFile(lab, LabelFormat::HtkLab); }, 1, "transcript");
}
