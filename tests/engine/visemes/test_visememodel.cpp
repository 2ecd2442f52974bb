// The viseme model on a tiny hand-made corpus: phone strings, durations, bigrams,
// Pr(phone | viseme), purity, and its archive (round trip; damaged blobs refused).

#include <dv/core/archive.h>
#include <dv/core/error.h>
#include <dv/visemes/visememodel.h>

#include <gtest/gtest.h>

#include <zlib.h>

#include <cmath>
#include <cstring>

using namespace dv::visemes;

namespace {

// Two utterances. "a": gestures in time order 0 (v0), 1 (v1), 2 (v0), listed out of order
// to check that bigrams follow frames, not rows; "b": 3 (v1), 4 (v1), 5 (v2).
VisemeModel tinyModel()
{
    std::vector<GestureInfo> g = {
        {"a", 0, 4, {"sil", "p"}},     // 0 -> v0
        {"a", 10, 13, {"ae", "t"}},    // 2 -> v0  (row 1, later in time than row 2)
        {"a", 4, 10, {"p", "ae"}},     // 1 -> v1
        {"b", 0, 5, {"p", "ae"}},      // 3 -> v1
        {"b", 5, 7, {"ae"}},           // 4 -> v1
        {"b", 7, 15, {"t", "sil"}},    // 5 -> v2
    };
    return VisemeModel(g, {0, 0, 1, 1, 1, 2}, {0, 2, 5});
}

TEST(VisemeModel, PhoneStringsDurationsAndMembers)
{
    const VisemeModel m = tinyModel();
    ASSERT_EQ(m.visemeCount(), 3);
    const Viseme &v1 = m.viseme(1);
    EXPECT_EQ(v1.members, (std::vector<std::int32_t>{2, 3, 4}));
    EXPECT_EQ(v1.medoid, 2);
    ASSERT_EQ(v1.phoneStrings.size(), 2u);
    EXPECT_EQ(v1.phoneStrings[0].phones, (std::vector<std::string>{"p", "ae"}));
    EXPECT_EQ(v1.phoneStrings[0].count, 2);
    EXPECT_EQ(v1.phoneStrings[1].count, 1);
    // durations 6, 5, 2 frames
    EXPECT_DOUBLE_EQ(v1.meanFrames, 13.0 / 3);
    EXPECT_EQ(v1.minFrames, 2);
    EXPECT_EQ(v1.maxFrames, 6);
    EXPECT_EQ(v1.medianFrames, 5);
    EXPECT_NEAR(v1.sdFrames, std::sqrt((std::pow(6 - 13.0 / 3, 2) + std::pow(5 - 13.0 / 3, 2) + std::pow(2 - 13.0 / 3, 2)) / 3), 1e-12);
}

TEST(VisemeModel, BigramsFollowTimeWithinUtterances)
{
    const VisemeModel m = tinyModel();
    // a: v0 -> v1 -> v0; b: v1 -> v1 -> v2. Nothing across a -> b.
    EXPECT_EQ(m.bigram(0, 1), 1);
    EXPECT_EQ(m.bigram(1, 0), 1);
    EXPECT_EQ(m.bigram(1, 1), 1);
    EXPECT_EQ(m.bigram(1, 2), 1);
    EXPECT_EQ(m.bigram(0, 0), 0);
    EXPECT_EQ(m.bigram(2, 1), 0);
    EXPECT_EQ(m.bigramTotal(), 4);
}

TEST(VisemeModel, PhoneGivenViseme)
{
    const VisemeModel m = tinyModel();
    // v1's phone occurrences: p ae | p ae | ae  -> p 2/5, ae 3/5.
    EXPECT_DOUBLE_EQ(m.phoneGivenViseme("p", 1), 0.4);
    EXPECT_DOUBLE_EQ(m.phoneGivenViseme("ae", 1), 0.6);
    EXPECT_DOUBLE_EQ(m.phoneGivenViseme("t", 1), 0.0);
    EXPECT_DOUBLE_EQ(m.phoneGivenViseme("zz", 1), 0.0);
    // v0: sil p | ae t -> each 1/4.
    EXPECT_DOUBLE_EQ(m.phoneGivenViseme("sil", 0), 0.25);
    for (int v = 0; v < m.visemeCount(); ++v) {
        double total = 0;
        for (const std::string &p : m.phones())
            total += m.phoneGivenViseme(p, v);
        EXPECT_NEAR(total, 1.0, 1e-12) << v;
    }
}

TEST(VisemeModel, PhoneContextPurity)
{
    const VisemeModel m = tinyModel();
    std::vector<GestureInfo> g;
    for (std::size_t i = 0; i < m.gestureCount(); ++i)
        g.push_back(m.gesture(i));
    // Strings: {sil p}:1 (v0), {ae t}:1, {p ae}:2 (both v1), {ae}:1, {t sil}:1 -> all pure.
    EXPECT_DOUBLE_EQ(phoneContextPurity(g, m.labels()), 1.0);
    // Move gesture 3 ({p ae}) to v2: {p ae} now splits 1/1 -> purity 5/6.
    EXPECT_DOUBLE_EQ(phoneContextPurity(g, {0, 0, 1, 2, 1, 2}), 5.0 / 6);
}

TEST(VisemeModel, RefusesInconsistentInput)
{
    std::vector<GestureInfo> g = {{"a", 0, 4, {"p"}}, {"a", 4, 6, {"b"}}};
    EXPECT_THROW(VisemeModel(g, {0}, {0}), dv::Error);        // sizes
    EXPECT_THROW(VisemeModel(g, {0, 2}, {0, 1}), dv::Error);  // label out of range
    EXPECT_THROW(VisemeModel(g, {0, 1}, {1, 1}), dv::Error);  // medoid not a member
}

TEST(VisemeModelArchive, RoundTrip)
{
    const VisemeModel m = tinyModel();
    const VisemeModel r = VisemeModel::deserialise(m.serialise());
    ASSERT_EQ(r.gestureCount(), m.gestureCount());
    for (std::size_t i = 0; i < m.gestureCount(); ++i) {
        EXPECT_EQ(r.gesture(i).utterance, m.gesture(i).utterance);
        EXPECT_EQ(r.gesture(i).firstFrame, m.gesture(i).firstFrame);
        EXPECT_EQ(r.gesture(i).endFrame, m.gesture(i).endFrame);
        EXPECT_EQ(r.gesture(i).phones, m.gesture(i).phones);
    }
    EXPECT_EQ(r.labels(), m.labels());
    for (int v = 0; v < m.visemeCount(); ++v)
        EXPECT_EQ(r.viseme(v).medoid, m.viseme(v).medoid);
    EXPECT_EQ(r.bigram(1, 2), 1);
    EXPECT_DOUBLE_EQ(r.phoneGivenViseme("ae", 1), 0.6);
    EXPECT_EQ(r.serialise(), m.serialise());
}

std::string errorOf(std::string_view bytes)
{
    try {
        VisemeModel::deserialise(bytes);
    } catch (const dv::Error &e) {
        return e.what();
    }
    return {};
}

TEST(VisemeModelArchive, TruncatedAndBitFlippedBlobsAreRefused)
{
    const std::string bytes = tinyModel().serialise();
    for (std::size_t len : {std::size_t{0}, std::size_t{3}, bytes.size() / 2, bytes.size() - 1})
        EXPECT_NE(errorOf(bytes.substr(0, len)).find("viseme model"), std::string::npos) << "length " << len;
    for (std::size_t at = 0; at < bytes.size(); at += 7) {
        std::string flipped = bytes;
        flipped[at] = static_cast<char>(flipped[at] ^ 0x10);
        EXPECT_FALSE(errorOf(flipped).empty()) << "bit flipped at " << at;
    }
}

TEST(VisemeModelArchive, WellFormedButInconsistentBlobIsRefused)
{
    // A label out of range with a valid checksum, as a buggy writer would make it: only the
    // model's own checks stand in the way.
    std::string bytes = tinyModel().serialise();
    const std::string name = "labels";
    const std::uint16_t length = static_cast<std::uint16_t>(name.size());
    const std::string key = std::string(reinterpret_cast<const char *>(&length), 2) + name;
    const std::size_t at = bytes.find(key);
    ASSERT_NE(at, std::string::npos);
    const std::int64_t bad = 7;
    std::memcpy(&bytes[at + key.size() + 8], &bad, 8); // after the u64 count: the first label
    const auto crc = static_cast<std::uint32_t>(
        crc32(0, reinterpret_cast<const Bytef *>(bytes.data()), static_cast<uInt>(bytes.size() - 4)));
    std::memcpy(&bytes[bytes.size() - 4], &crc, 4);
    const std::string e = errorOf(bytes);
    EXPECT_NE(e.find("gesture 0 has viseme 7"), std::string::npos) << e;
}

// A version 1 archive, as DV Studio wrote it before viseme names: the same fields without
// the names. Written here field by field, as the old writer did.
std::string versionOneArchive()
{
    dv::ArchiveWriter w("visemes", 1);
    w.integer("gestures", 2);
    w.integer("visemes", 2);
    w.integer("phones", 2);
    w.string("phone", "b");
    w.string("phone", "p");
    w.integer("utterances", 1);
    w.string("utterance", "a");
    w.integers("utterance of gesture", {0, 0});
    w.integers("first frame", {0, 4});
    w.integers("end frame", {4, 9});
    w.integers("phone offsets", {0, 1, 3});
    w.integers("phone ids", {1, 0, 1});
    w.integers("labels", {1, 0});
    w.integers("medoids", {1, 0});
    return w.finish();
}

TEST(VisemeModelArchive, VersionOneIsStillReadWithoutNames)
{
    const VisemeModel m = VisemeModel::deserialise(versionOneArchive());
    ASSERT_EQ(m.visemeCount(), 2);
    EXPECT_EQ(m.name(0), "");
    EXPECT_EQ(m.name(1), "");
    EXPECT_EQ(m.labels(), (std::vector<std::int32_t>{1, 0}));
    EXPECT_EQ(m.gesture(0).phones, (std::vector<std::string>{"p"}));
    EXPECT_EQ(m.gesture(1).phones, (std::vector<std::string>{"b", "p"}));
    EXPECT_EQ(m.viseme(1).medoid, 0);
    // Written again it is a version 2 archive that reads back the same.
    const std::string again = m.serialise();
    EXPECT_NE(again, versionOneArchive());
    EXPECT_EQ(VisemeModel::deserialise(again).serialise(), again);
}

TEST(VisemeModelArchive, NamesRoundTripAndAreChecked)
{
    const VisemeModel base = tinyModel();
    VisemeAssignment a = base.assignment();
    a.names = {"closure", "", "release"};
    const VisemeModel named = base.withAssignment(a);
    const VisemeModel back = VisemeModel::deserialise(named.serialise());
    EXPECT_EQ(back.name(0), "closure");
    EXPECT_EQ(back.name(1), "");
    EXPECT_EQ(back.name(2), "release");
    EXPECT_EQ(back.assignment(), named.assignment());
    EXPECT_THROW(VisemeModel(std::vector<GestureInfo>{{"a", 0, 4, {"p"}}}, {0}, {0}, {"x", "y"}), dv::Error);
}

TEST(VisemeModelArchive, ForeignAndNewerArchivesAreRefused)
{
    dv::ArchiveWriter hmm("hmm", 1);
    hmm.integer("states", 3);
    std::string e = errorOf(hmm.finish());
    EXPECT_NE(e.find("holds a \"hmm\" model, not \"visemes\""), std::string::npos) << e;
    dv::ArchiveWriter newer("visemes", 3);
    newer.integer("gestures", 0);
    e = errorOf(newer.finish());
    EXPECT_NE(e.find("built by another version of DV Studio (layout 3, this one reads 1 to 2)"), std::string::npos)
        << e;
    EXPECT_NE(errorOf("not an archive at all").find("is not a DV Studio model archive"), std::string::npos);
}

} // namespace
