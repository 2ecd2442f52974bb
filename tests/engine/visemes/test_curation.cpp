// Curating a viseme model (dv/visemes/curation.h): merge, split, move and rename return new
// models whose members, medians and statistics are what a model built afresh from the
// edited assignment has; indices stay where curation.h says; bad edits are refused and
// the model passed in never changes.

#include "visemetestdata.h"

#include <dv/core/error.h>
#include <dv/visemes/curation.h>

#include <gtest/gtest.h>

#include <limits>

using namespace dv::visemes;

namespace {

// Gestures with made-up phones, one utterance per 5 gestures, around `blobs` clusters.
std::vector<GestureInfo> gesturesFor(std::size_t rows)
{
    static const char *kPhones[] = {"p", "b", "m", "aa", "iy", "sh", "d"};
    std::vector<GestureInfo> g;
    for (std::size_t i = 0; i < rows; ++i) {
        const auto f = static_cast<std::int64_t>(4 * (i % 5));
        g.push_back({"u" + std::to_string(i / 5),
                     f,
                     f + 3 + static_cast<std::int64_t>(i % 3),
                     {kPhones[i % 7], kPhones[(i * 3 + 1) % 7]}});
    }
    return g;
}

// The member with the least sum of distances to the other members, ties to the lower.
std::int32_t bruteMedoid(const FeatureView &f, const std::vector<std::int32_t> &members)
{
    std::int32_t best = -1;
    double bestSum = std::numeric_limits<double>::infinity();
    for (std::int32_t a : members) {
        double sum = 0;
        for (std::int32_t b : members)
            sum += dvtest::directDistance(f, static_cast<std::size_t>(a), static_cast<std::size_t>(b));
        if (sum < bestSum - 1e-9) {
            bestSum = sum;
            best = a;
        }
    }
    return best;
}

// A model with the blobs' labels as visemes and exact medians.
VisemeModel modelOf(const dvtest::Blobs &b, int visemes)
{
    std::vector<std::int32_t> medoids(static_cast<std::size_t>(visemes));
    for (int v = 0; v < visemes; ++v) {
        std::vector<std::int32_t> members;
        for (std::size_t i = 0; i < b.rows; ++i)
            if (b.truth[i] == v)
                members.push_back(static_cast<std::int32_t>(i));
        medoids[static_cast<std::size_t>(v)] = bruteMedoid(b.view(), members);
    }
    return VisemeModel(gesturesFor(b.rows), b.truth, medoids);
}

// Everything a fresh model of the same assignment has: the statistics are not stale.
void expectSameAsFresh(const VisemeModel &m)
{
    std::vector<GestureInfo> g;
    for (std::size_t i = 0; i < m.gestureCount(); ++i)
        g.push_back(m.gesture(i));
    const VisemeAssignment a = m.assignment();
    const VisemeModel fresh(g, a.labels, a.medoids, a.names);
    EXPECT_EQ(fresh.serialise(), m.serialise());
    for (int v = 0; v < m.visemeCount(); ++v) {
        EXPECT_EQ(fresh.viseme(v).members, m.viseme(v).members);
        ASSERT_EQ(fresh.viseme(v).phoneStrings.size(), m.viseme(v).phoneStrings.size());
        for (std::size_t s = 0; s < m.viseme(v).phoneStrings.size(); ++s)
            EXPECT_EQ(fresh.viseme(v).phoneStrings[s].count, m.viseme(v).phoneStrings[s].count);
        EXPECT_DOUBLE_EQ(fresh.viseme(v).meanFrames, m.viseme(v).meanFrames);
        for (const std::string &p : m.phones())
            EXPECT_DOUBLE_EQ(fresh.phoneGivenViseme(p, v), m.phoneGivenViseme(p, v));
    }
    for (int a2 = 0; a2 < m.visemeCount(); ++a2)
        for (int b2 = 0; b2 < m.visemeCount(); ++b2)
            EXPECT_EQ(fresh.bigram(a2, b2), m.bigram(a2, b2));
}

std::string errorOf(const std::function<void()> &f)
{
    try {
        f();
    } catch (const dv::Error &e) {
        return e.what();
    }
    return {};
}

} // namespace

TEST(Curation, MergeKeepsTheLowerIndexAndLeavesTheOtherEmpty)
{
    const dvtest::Blobs b = dvtest::makeBlobs(4, 12, 6, 8.0, 3);
    const VisemeModel m = renameViseme(renameViseme(modelOf(b, 4), 1, "bilabial"), 3, "open");
    const std::string before = m.serialise();
    const VisemeModel merged = mergeVisemes(m, b.view(), 3, 1);
    EXPECT_EQ(m.serialise(), before); // the input is untouched

    ASSERT_EQ(merged.visemeCount(), 4);
    EXPECT_EQ(merged.nonEmptyVisemeCount(), 3);
    std::vector<std::int32_t> both;
    for (std::size_t i = 0; i < b.rows; ++i)
        if (b.truth[i] == 1 || b.truth[i] == 3)
            both.push_back(static_cast<std::int32_t>(i));
    EXPECT_EQ(merged.viseme(1).members, both);
    EXPECT_EQ(merged.viseme(1).medoid, bruteMedoid(b.view(), both));
    EXPECT_EQ(merged.name(1), "bilabial");
    EXPECT_TRUE(merged.viseme(3).members.empty());
    EXPECT_EQ(merged.viseme(3).medoid, -1);
    EXPECT_EQ(merged.name(3), "");
    // Visemes not merged keep their members and medians.
    for (int v : {0, 2}) {
        EXPECT_EQ(merged.viseme(v).members, m.viseme(v).members);
        EXPECT_EQ(merged.viseme(v).medoid, m.viseme(v).medoid);
    }
    expectSameAsFresh(merged);
    EXPECT_EQ(merged.viseme(1).members.size(), m.viseme(1).members.size() + m.viseme(3).members.size());
}

TEST(Curation, MergeRefusesItselfOutOfRangeAndWrongFeatures)
{
    const dvtest::Blobs b = dvtest::makeBlobs(3, 5, 4, 8.0, 4);
    const VisemeModel m = modelOf(b, 3);
    EXPECT_NE(errorOf([&] { mergeVisemes(m, b.view(), 1, 1); }).find("merged with itself"), std::string::npos);
    EXPECT_NE(errorOf([&] { mergeVisemes(m, b.view(), 0, 3); }).find("there is no viseme 3"), std::string::npos);
    const FeatureView shorter{b.values.data(), b.rows - 1, b.cols};
    EXPECT_NE(errorOf([&] { mergeVisemes(m, shorter, 0, 1); }).find("14 super-features for a model of 15"),
              std::string::npos);
}

TEST(Curation, SplitFindsTheTwoGroupsOfAViseme)
{
    // Viseme 0 holds two well separated blobs (truth 0 and 1); split must find them.
    const dvtest::Blobs b = dvtest::makeBlobs(3, 10, 5, 10.0, 5);
    std::vector<std::int32_t> labels(b.truth.size());
    for (std::size_t i = 0; i < labels.size(); ++i)
        labels[i] = b.truth[i] == 2 ? 1 : 0;
    std::vector<std::int32_t> v0, v1;
    for (std::size_t i = 0; i < labels.size(); ++i)
        (labels[i] == 0 ? v0 : v1).push_back(static_cast<std::int32_t>(i));
    const VisemeModel m(gesturesFor(b.rows), labels, {bruteMedoid(b.view(), v0), bruteMedoid(b.view(), v1)},
                        {"two kinds", ""});
    const VisemeModel s = splitViseme(m, b.view(), 0);

    ASSERT_EQ(s.visemeCount(), 3); // the new part is appended
    // The two parts partition the old members exactly as the blobs do.
    std::vector<std::int32_t> parts = s.viseme(0).members;
    parts.insert(parts.end(), s.viseme(2).members.begin(), s.viseme(2).members.end());
    std::sort(parts.begin(), parts.end());
    EXPECT_EQ(parts, v0);
    std::vector<std::int32_t> truth, found;
    for (std::int32_t i : v0) {
        truth.push_back(b.truth[static_cast<std::size_t>(i)]);
        found.push_back(s.labels()[static_cast<std::size_t>(i)]);
    }
    EXPECT_DOUBLE_EQ(dvtest::adjustedRandIndex(truth, found), 1.0);
    // The part with the old median keeps the index and the name.
    EXPECT_EQ(s.labels()[static_cast<std::size_t>(m.viseme(0).medoid)], 0);
    EXPECT_EQ(s.name(0), "two kinds");
    EXPECT_EQ(s.name(2), "");
    EXPECT_EQ(s.viseme(0).medoid, bruteMedoid(b.view(), s.viseme(0).members));
    EXPECT_EQ(s.viseme(2).medoid, bruteMedoid(b.view(), s.viseme(2).members));
    EXPECT_EQ(s.viseme(1).members, m.viseme(1).members); // untouched
    expectSameAsFresh(s);
}

TEST(Curation, SplitNeedsTwoDifferentGestures)
{
    const dvtest::Blobs b = dvtest::makeBlobs(2, 4, 3, 8.0, 6);
    std::vector<std::int32_t> labels = b.truth;
    // Viseme 2: one gesture.
    labels[0] = 2;
    std::vector<std::int32_t> medoids(3);
    for (int v = 0; v < 3; ++v) {
        std::vector<std::int32_t> members;
        for (std::size_t i = 0; i < labels.size(); ++i)
            if (labels[i] == v)
                members.push_back(static_cast<std::int32_t>(i));
        medoids[static_cast<std::size_t>(v)] = bruteMedoid(b.view(), members);
    }
    const VisemeModel m(gesturesFor(b.rows), labels, medoids);
    EXPECT_NE(errorOf([&] { splitViseme(m, b.view(), 2); }).find("a split needs at least two"), std::string::npos);
    // All of viseme 0's members at one point.
    std::vector<double> same = b.values;
    for (std::int32_t i : m.viseme(0).members)
        for (std::size_t d = 0; d < b.cols; ++d)
            same[static_cast<std::size_t>(i) * b.cols + d] = 1.5;
    EXPECT_NE(errorOf([&] {
                  splitViseme(m, {same.data(), b.rows, b.cols}, 0);
              }).find("same super-feature"),
              std::string::npos);
}

TEST(Curation, MoveRecomputesBothMediansAndMayEmptyAViseme)
{
    const dvtest::Blobs b = dvtest::makeBlobs(3, 6, 4, 8.0, 7);
    const VisemeModel m = modelOf(b, 3);
    const std::int32_t g = m.viseme(0).medoid; // moving the median forces a new one
    const VisemeModel moved = moveGesture(m, b.view(), static_cast<std::size_t>(g), 2);
    EXPECT_EQ(moved.labels()[static_cast<std::size_t>(g)], 2);
    EXPECT_EQ(moved.viseme(0).members.size(), m.viseme(0).members.size() - 1);
    EXPECT_EQ(moved.viseme(2).members.size(), m.viseme(2).members.size() + 1);
    EXPECT_NE(moved.viseme(0).medoid, g);
    EXPECT_EQ(moved.viseme(0).medoid, bruteMedoid(b.view(), moved.viseme(0).members));
    EXPECT_EQ(moved.viseme(2).medoid, bruteMedoid(b.view(), moved.viseme(2).members));
    EXPECT_EQ(moved.viseme(1).members, m.viseme(1).members);
    expectSameAsFresh(moved);
    EXPECT_NE(errorOf([&] { moveGesture(m, b.view(), 0, m.labels()[0]); }).find("already"), std::string::npos);
    EXPECT_NE(errorOf([&] { moveGesture(m, b.view(), b.rows, 0); }).find("there is no gesture"), std::string::npos);

    // Moving every member of viseme 1 away leaves it empty, in place.
    VisemeModel drained = m;
    for (std::int32_t i : m.viseme(1).members)
        drained = moveGesture(drained, b.view(), static_cast<std::size_t>(i), 0);
    ASSERT_EQ(drained.visemeCount(), 3);
    EXPECT_TRUE(drained.viseme(1).members.empty());
    EXPECT_EQ(drained.viseme(1).medoid, -1);
    EXPECT_EQ(drained.nonEmptyVisemeCount(), 2);
}

TEST(Curation, RenameTrimsAndRefusesControlCharacters)
{
    const dvtest::Blobs b = dvtest::makeBlobs(2, 3, 2, 8.0, 8);
    const VisemeModel m = modelOf(b, 2);
    const VisemeModel r = renameViseme(m, 1, "  lip rounding\t");
    EXPECT_EQ(r.name(1), "lip rounding");
    EXPECT_EQ(r.name(0), "");
    EXPECT_EQ(r.labels(), m.labels());
    EXPECT_EQ(renameViseme(r, 1, "").name(1), "");
    EXPECT_NE(errorOf([&] { renameViseme(m, 0, "two\nlines"); }).find("control character"), std::string::npos);
    EXPECT_NE(errorOf([&] { renameViseme(m, 2, "x"); }).find("there is no viseme 2"), std::string::npos);
    // Names go through the archive.
    const VisemeModel back = VisemeModel::deserialise(renameViseme(r, 0, "Ünïcode ✓").serialise());
    EXPECT_EQ(back.name(0), "Ünïcode ✓");
    EXPECT_EQ(back.name(1), "lip rounding");
}

TEST(Curation, AssignmentRoundTripIsExact)
{
    const dvtest::Blobs b = dvtest::makeBlobs(3, 7, 4, 8.0, 9);
    const VisemeModel m = splitViseme(renameViseme(modelOf(b, 3), 2, "x"), b.view(), 1);
    const VisemeModel again = m.withAssignment(m.assignment());
    EXPECT_EQ(again.serialise(), m.serialise());
    VisemeAssignment bad = m.assignment();
    bad.names.pop_back();
    EXPECT_NE(errorOf([&] { (void)m.withAssignment(bad); }).find("names for"), std::string::npos);
    bad = m.assignment();
    bad.medoids[0] = m.viseme(1).members[0];
    EXPECT_NE(errorOf([&] { (void)m.withAssignment(bad); }).find("not one of its members"), std::string::npos);
}

TEST(Curation, MedoidOfEqualsTheWholeClusteringsMedoid)
{
    const dvtest::Blobs b = dvtest::makeBlobs(4, 9, 5, 6.0, 10);
    Clustering c;
    c.clusters = 4;
    c.labels = b.truth;
    const std::vector<std::int32_t> all = clusterMedoids(b.view(), c);
    for (int v = 0; v < 4; ++v) {
        std::vector<std::int32_t> members;
        for (std::size_t i = 0; i < b.rows; ++i)
            if (b.truth[i] == v)
                members.push_back(static_cast<std::int32_t>(i));
        EXPECT_EQ(medoidOf(b.view(), members), all[static_cast<std::size_t>(v)]);
    }
    EXPECT_EQ(medoidOf(b.view(), {}), -1);
}

TEST(Curation, MovingAGestureInCanChangeTheTargetsMedian)
{
    // One dimension. Viseme 0: 0, 1, 2, 21; viseme 1: 10, 20 (median 10: the lower row of a
    // tie). Moving 21 into viseme 1 makes 20 its median (sums 21, 11, 12).
    const std::vector<double> x{0, 1, 2, 10, 20, 21};
    const FeatureView f{x.data(), 6, 1};
    const VisemeModel m(gesturesFor(6), {0, 0, 0, 1, 1, 0}, {1, 3});
    const VisemeModel moved = moveGesture(m, f, 5, 1);
    EXPECT_EQ(moved.viseme(1).members, (std::vector<std::int32_t>{3, 4, 5}));
    EXPECT_EQ(moved.viseme(1).medoid, 4);
    EXPECT_EQ(moved.viseme(0).medoid, 1);
    // And merging: viseme 0 and 1 together have the median 2 (0,1,2,10,20,21).
    EXPECT_EQ(mergeVisemes(m, f, 0, 1).viseme(0).medoid, 2);
}
