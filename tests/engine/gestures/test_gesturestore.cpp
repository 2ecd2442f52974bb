// The gesture store: runs, gestures and super-features go in and come back exactly, go
// with their utterance or model, and a damaged row is refused with a dv::Error naming it.

#include "testutil.h"

#include "dv/core/error.h"
#include "dv/gestures/gesturestore.h"
#include "dv/store/corpusstore.h"
#include "dv/store/database.h"
#include "dv/store/modelstore.h"
#include "dv/store/project.h"

#include <gtest/gtest.h>

#include <functional>

using dv::GestureRef;
using dv::GestureStore;
using dv::Project;
using dv::gestures::Gesture;

namespace {

std::int64_t addUtterance(Project &p, const std::string &name)
{
    dv::Utterance u;
    u.name = name;
    u.fps = dv::TimeBase(25, 1);
    u.duration = 1.0;
    u.frameCount = 25;
    u.tiers.tiers = {dv::Tier::intervalTier("phones", 0, 1.0)};
    u.tiers.updateRange();
    return dv::CorpusStore(p).addUtterance(u);
}

std::string messageOf(const std::function<void()> &f)
{
    try {
        f();
    } catch (const dv::Error &e) {
        return e.what();
    }
    return "(no error)";
}

struct Fixture
{
    dvtest::TempDir dir;
    std::unique_ptr<Project> project = Project::create(dir / "g.dvproj");
    std::int64_t s1 = addUtterance(*project, "s1");
    std::int64_t s2 = addUtterance(*project, "s2");
    std::int64_t aam = dv::ModelStore(*project).addModel({0, "aam", "aam", "x", "", "", ""}, "bytes");
    std::int64_t ubm = dv::ModelStore(*project).addModel({0, "ubm", "hmm", "", "", "", ""}, "hmm bytes");
};

} // namespace

TEST(GestureStore, RoundTripOfRunsGesturesAndSuperFeatures)
{
    Fixture f;
    GestureStore store(*f.project);
    EXPECT_EQ(GestureStore::schema().version(), 1);
    EXPECT_TRUE(f.project->hasModule("gestures"));
    EXPECT_FALSE(store.newestRun());
    const auto run = store.addRun(f.aam, "minima, σ 1 frame");
    const std::vector<Gesture> a{{0, 4, false}, {4, 7, true}, {7, 12, false}};
    const std::vector<Gesture> b{{0, 3, false}, {3, 9, false}};
    store.setGestures(run, f.s1, a);
    store.setGestures(run, f.s2, b);
    EXPECT_EQ(store.gestures(run, f.s1), a);
    EXPECT_EQ(store.gestures(run, f.s2), b);
    EXPECT_EQ(store.gestureCount(run), 5);
    const auto all = store.allGestures(run);
    ASSERT_EQ(all.size(), 2u);
    EXPECT_EQ(all.at(f.s1), a);
    ASSERT_TRUE(store.newestRun());
    EXPECT_EQ(store.newestRun()->id, run);
    EXPECT_EQ(store.newestRun()->trackModel, f.aam);
    EXPECT_EQ(store.newestRun()->settings, "minima, σ 1 frame");
    EXPECT_FALSE(store.newestRun()->ubmModel);
    EXPECT_FALSE(store.superFeatures(run)); // none yet

    // Super-features, 2-D here, given out of order; read back in (utterance, index) order.
    const std::vector<GestureRef> refs{{f.s2, 1}, {f.s1, 0}, {f.s1, 1}, {f.s1, 2}, {f.s2, 0}};
    const std::vector<double> values{21, 21.5, 10, 10.5, 11, 11.5, 12, 12.5, 20, 20.5};
    store.setSuperFeatures(run, f.ubm, refs, values, 2);
    const auto sf = store.superFeatures(run);
    ASSERT_TRUE(sf);
    EXPECT_EQ(sf->ubmModel, f.ubm);
    EXPECT_EQ(sf->dim, 2);
    EXPECT_EQ(sf->gestures, (std::vector<GestureRef>{{f.s1, 0}, {f.s1, 1}, {f.s1, 2}, {f.s2, 0}, {f.s2, 1}}));
    EXPECT_EQ(sf->values, (std::vector<double>{10, 10.5, 11, 11.5, 12, 12.5, 20, 20.5, 21, 21.5}));
    // A reference to a gesture the run does not have is refused, and nothing changes.
    EXPECT_NE(messageOf([&] {
                  store.setSuperFeatures(run, f.ubm, {{f.s1, 7}}, {1, 2}, 2);
              }).find("discovery run 1 has no gesture 7 of utterance 1"),
              std::string::npos);
    EXPECT_EQ(store.superFeatures(run)->values, sf->values);

    // Reopened, everything is still there.
    f.project.reset();
    f.project = Project::open(f.dir / "g.dvproj");
    GestureStore again(*f.project);
    EXPECT_EQ(again.gestures(run, f.s1), a);
    EXPECT_EQ(again.superFeatures(run)->values, sf->values);

    // Gestures go with their utterance; super-features with their background model; the
    // run with the model whose tracks it segmented.
    dv::CorpusStore(*f.project).removeUtterance(f.s2);
    EXPECT_EQ(again.gestureCount(run), 3);
    dv::ModelStore(*f.project).removeModel(f.ubm);
    EXPECT_FALSE(again.superFeatures(run));
    dv::ModelStore(*f.project).removeModel(f.aam);
    EXPECT_FALSE(again.run(run));
    EXPECT_EQ(again.gestureCount(run), 0);
}

TEST(GestureStore, GesturesThatDoNotTileAreNotStored)
{
    Fixture f;
    GestureStore store(*f.project);
    const auto run = store.addRun(f.aam, "");
    EXPECT_NE(messageOf([&] {
                  store.setGestures(run, f.s1, {{0, 4, false}, {5, 7, false}});
              }).find("gesture 1 of utterance 1 does not continue the gestures before it"),
              std::string::npos);
    EXPECT_EQ(store.gestureCount(run), 0);
}

TEST(GestureStore, DamagedRowsAreRefusedByName)
{
    Fixture f;
    GestureStore store(*f.project);
    const auto run = store.addRun(f.aam, "");
    store.setGestures(run, f.s1, {{0, 4, false}, {4, 7, true}, {7, 12, false}});
    store.setSuperFeatures(run, f.ubm, {{f.s1, 0}, {f.s1, 1}, {f.s1, 2}}, {1, 2, 3, 4, 5, 6}, 2);
    dv::store::Database &db = f.project->database();
    const auto expectDamaged = [&](const char *sql, const std::string &expected) {
        db.exec("SAVEPOINT damage");
        db.exec(sql);
        const std::string m = messageOf([&] { store.allGestures(run); });
        EXPECT_NE(m.find(expected), std::string::npos) << sql << ": " << m;
        EXPECT_NE(m.find("g.dvproj"), std::string::npos) << m; // names the file
        db.exec("ROLLBACK TO damage");
        db.exec("RELEASE damage");
    };
    expectDamaged("UPDATE gestures SET end_frame = 4 WHERE idx = 1",
                  "gesture 1 of utterance 1 (discovery run 1) is damaged (frames 4..4");
    expectDamaged("UPDATE gestures SET start_frame = 5 WHERE idx = 1",
                  "gesture 1 of utterance 1 (discovery run 1) is damaged (frames 5..7, expected a non-empty span "
                  "from frame 4)");
    expectDamaged("UPDATE gestures SET has_flagged = 9 WHERE idx = 2",
                  "gesture 2 of utterance 1 (discovery run 1) is damaged (its flag is 9");
    expectDamaged("DELETE FROM gestures WHERE idx = 1",
                  "gesture 2 of utterance 1 (discovery run 1) is damaged "
                  "(gesture 1 is missing)");
    EXPECT_NO_THROW(store.allGestures(run));

    const auto expectDamagedFeature = [&](const char *sql, const std::string &expected) {
        db.exec("SAVEPOINT damage");
        db.exec(sql);
        const std::string m = messageOf([&] { store.superFeatures(run); });
        EXPECT_NE(m.find(expected), std::string::npos) << sql << ": " << m;
        db.exec("ROLLBACK TO damage");
        db.exec("RELEASE damage");
    };
    expectDamagedFeature("UPDATE gestures SET super_feature = X'00000000000000000000' WHERE idx = 1",
                         "the super-feature of gesture 1 of utterance 1 (discovery run 1) is damaged (10 bytes");
    expectDamagedFeature("UPDATE gestures SET super_feature = X'000000000000F07F000000000000F03F' WHERE idx = 2",
                         "the super-feature of gesture 2 of utterance 1 (discovery run 1) is damaged (a value is "
                         "not a finite number)");
    expectDamagedFeature("UPDATE gestures SET super_feature = NULL WHERE idx = 0",
                         "the super-feature of gesture 0 of utterance 1 (discovery run 1) is missing");
    EXPECT_NO_THROW(store.superFeatures(run));
}
