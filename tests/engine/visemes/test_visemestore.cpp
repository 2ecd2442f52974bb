// The visemes store: versions go in and come back, exactly one is current, the user can
// choose another, a version goes with the appearance model its gestures came from, and a
// damaged archive is refused by name.

#include "testutil.h"

#include "dv/core/error.h"
#include "dv/store/database.h"
#include "dv/store/modelstore.h"
#include "dv/store/project.h"
#include "dv/visemes/visemestore.h"

#include <gtest/gtest.h>

#include <functional>

using dv::Project;
using dv::StoredVisemeVersion;
using dv::VisemeStore;
using dv::visemes::GestureInfo;
using dv::visemes::VisemeAssignment;
using dv::visemes::VisemeModel;

namespace {

VisemeModel smallModel(int shift)
{
    std::vector<GestureInfo> g{
        {"s1", 0, 4, {"sil", "b"}}, {"s1", 4, 8, {"b", "aa"}}, {"s1", 8, 11, {"aa"}}, {"s2", 0, 5, {"sil", "b"}}};
    std::vector<std::int32_t> labels{0, 1, 1, 0};
    std::vector<std::int32_t> medoids{0, 1};
    if (shift) {
        labels = {1, 0, 0, 1};
        medoids = {1, 0};
    }
    return VisemeModel(g, labels, medoids);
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

} // namespace

TEST(VisemeStore, VersionsWithOneCurrent)
{
    dvtest::TempDir dir;
    auto p = Project::create(dir / "v.dvproj");
    const auto aam = dv::ModelStore(*p).addModel({0, "aam", "aam", "x", "", "", ""}, "bytes");
    VisemeStore store(*p);
    EXPECT_EQ(VisemeStore::schema().version(), 2);
    EXPECT_FALSE(store.current());
    const VisemeModel a = smallModel(0), b = smallModel(1);
    const auto v1 = store.addVersion({0, 3, aam, 2, "metis-kway", "k 2", a.briefReport(), false, ""}, a, false);
    // The first version is current even when not asked.
    ASSERT_TRUE(store.current());
    EXPECT_EQ(store.current()->id, v1);
    const auto v2 = store.addVersion({0, 4, aam, 2, "kmeans++", "k 2", b.briefReport(), false, ""}, b);
    EXPECT_EQ(store.current()->id, v2);
    EXPECT_EQ(store.current()->gestureRun, 4);
    EXPECT_EQ(store.current()->method, "kmeans++");
    const auto all = store.versions();
    ASSERT_EQ(all.size(), 2u);
    EXPECT_FALSE(all[0].current);
    EXPECT_TRUE(all[1].current);
    EXPECT_EQ(all[0].trackModel, aam);
    EXPECT_EQ(store.load(v1).labels(), a.labels());
    EXPECT_EQ(store.load(v2).labels(), b.labels());
    EXPECT_EQ(store.load(v2).serialise(), b.serialise());
    store.setCurrent(v1);
    EXPECT_EQ(store.current()->id, v1);
    EXPECT_NE(messageOf([&] { store.setCurrent(99); }).find("there is no viseme model version 99"), std::string::npos);
    EXPECT_EQ(store.current()->id, v1); // unchanged by the refused choice
    // A third version that is not made current leaves the choice alone.
    store.addVersion({0, 5, aam, 2, "metis-kway", "", "", false, ""}, a, false);
    EXPECT_EQ(store.current()->id, v1);

    // Damaged bytes are refused by name.
    p->database().exec("UPDATE viseme_models SET data = substr(data, 1, 20) WHERE id = 2");
    const std::string m = messageOf([&] { store.load(v2); });
    EXPECT_NE(m.find("viseme model version 2 cannot be used"), std::string::npos) << m;
    EXPECT_NE(m.find("v.dvproj"), std::string::npos) << m;

    dv::ModelStore(*p).removeModel(aam);
    EXPECT_TRUE(store.versions().empty());
}

TEST(VisemeStore, ReplaceModelInPlaceAndClearTheChoice)
{
    dvtest::TempDir dir;
    auto p = Project::create(dir / "v.dvproj");
    const auto aam = dv::ModelStore(*p).addModel({0, "aam", "aam", "x", "", "", ""}, "bytes");
    VisemeStore store(*p);
    const VisemeModel a = smallModel(0), b = smallModel(1);
    const auto v1 = store.addVersion({0, 3, aam, 2, "metis-kway", "k 2 by metis", a.briefReport(), false, ""}, a);
    const auto v2
        = store.addVersion({0, 3, aam, 2, "kmeans++", "k 2 by k-means", a.briefReport(), false, ""}, a, false);
    VisemeAssignment named = b.assignment();
    named.names = {"closed", ""};
    const VisemeModel c = b.withAssignment(named);
    store.replaceModel(v2, c);
    EXPECT_EQ(store.load(v2).serialise(), c.serialise());
    EXPECT_EQ(store.load(v2).name(0), "closed");
    EXPECT_EQ(store.load(v1).serialise(), a.serialise()); // the other version is untouched
    const auto all = store.versions();
    EXPECT_EQ(all[1].settings, "k 2 by k-means");
    EXPECT_EQ(all[1].summary, c.briefReport());
    EXPECT_EQ(store.current()->id, v1); // replacing does not choose
    EXPECT_NE(messageOf([&] { store.replaceModel(42, c); }).find("there is no viseme model version 42"),
              std::string::npos);

    store.clearCurrent();
    EXPECT_FALSE(store.current());
    store.setCurrent(v2);
    EXPECT_EQ(store.current()->id, v2);
}

TEST(VisemeStore, SweepsAreKeptWithTheirPointsAndKnee)
{
    dvtest::TempDir dir;
    const auto file = dir / "s.dvproj";
    std::int64_t aam = 0;
    {
        auto p = Project::create(file);
        aam = dv::ModelStore(*p).addModel({0, "aam", "aam", "x", "", "", ""}, "bytes");
        VisemeStore store(*p);
        EXPECT_TRUE(store.sweeps().empty());
        EXPECT_FALSE(store.latestSweep());
        dv::StoredSweep s;
        s.gestureRun = 1;
        s.trackModel = aam;
        s.method = "metis-kway";
        s.first = 4;
        s.last = 12;
        s.step = 4;
        s.kneeK = 8;
        s.dmKnee = 8;
        s.gestures = 90;
        s.dim = 36;
        s.settings = "k 4:12:4";
        for (int k : {4, 8, 12}) {
            dv::visemes::SweepPoint pt;
            pt.k = k;
            pt.dm = 10.0 / k;
            pt.dn = 1.0 / k;
            pt.dmScaled = (12.0 - k) / 8;
            pt.dnScaled = (12.0 - k) / 8 * 0.5;
            pt.edgeCut = 100 * k;
            pt.dnFullSearches = std::size_t(k);
            pt.seconds = 0.25;
            s.points.push_back(pt);
        }
        EXPECT_EQ(store.addSweep(s), 1);
        s.gestureRun = 2;
        s.kneeK = 4;
        s.dmKnee.reset();
        EXPECT_EQ(store.addSweep(s), 2);
        std::swap(s.points[0], s.points[1]);
        EXPECT_NE(messageOf([&] { store.addSweep(s); }).find("ascending k"), std::string::npos);
    }
    // Read back from the file, as when the project is opened again.
    auto p = Project::open(file, dv::OpenMode::ReadOnly);
    VisemeStore store(*p);
    const auto all = store.sweeps();
    ASSERT_EQ(all.size(), 2u);
    const dv::StoredSweep &s = all[0];
    EXPECT_EQ(s.gestureRun, 1);
    EXPECT_EQ(s.trackModel, aam);
    EXPECT_EQ(s.method, "metis-kway");
    EXPECT_EQ(s.first, 4);
    EXPECT_EQ(s.last, 12);
    EXPECT_EQ(s.step, 4);
    EXPECT_EQ(s.kneeK, 8);
    EXPECT_EQ(s.dmKnee, 8);
    EXPECT_FALSE(s.dnKnee);
    EXPECT_EQ(s.gestures, 90);
    EXPECT_EQ(s.dim, 36);
    EXPECT_EQ(s.settings, "k 4:12:4");
    ASSERT_EQ(s.points.size(), 3u);
    EXPECT_EQ(s.points[1].k, 8);
    EXPECT_DOUBLE_EQ(s.points[1].dm, 10.0 / 8);
    EXPECT_DOUBLE_EQ(s.points[1].dn, 1.0 / 8);
    EXPECT_DOUBLE_EQ(s.points[1].dmScaled, 0.5);
    EXPECT_DOUBLE_EQ(s.points[1].dnScaled, 0.25);
    EXPECT_EQ(s.points[1].edgeCut, 800);
    EXPECT_EQ(s.points[1].dnFullSearches, 8u);
    EXPECT_FALSE(all[1].dmKnee);
    EXPECT_EQ(store.latestSweep()->id, 2);
    EXPECT_EQ(store.latestSweep(1)->id, 1);
    EXPECT_EQ(store.latestSweep(2)->kneeK, 4);
    EXPECT_FALSE(store.latestSweep(3));
}

TEST(VisemeStore, ImpossibleSweepPointsAreRefusedByName)
{
    dvtest::TempDir dir;
    auto p = Project::create(dir / "d.dvproj");
    const auto aam = dv::ModelStore(*p).addModel({0, "aam", "aam", "x", "", "", ""}, "bytes");
    VisemeStore store(*p);
    dv::StoredSweep s;
    s.trackModel = aam;
    s.method = "kmeans++";
    s.points.resize(2);
    s.points[0].k = 2;
    s.points[1].k = 3;
    store.addSweep(s);
    p->database().exec("UPDATE viseme_sweep_points SET k = -1 WHERE k = 2");
    const std::string m = messageOf([&] { store.latestSweep(); });
    EXPECT_NE(m.find("sweep 1 cannot be used"), std::string::npos) << m;
    EXPECT_NE(m.find("d.dvproj"), std::string::npos) << m;
    // Deleted with the appearance model, like the versions.
    dv::ModelStore(*p).removeModel(aam);
    EXPECT_TRUE(store.sweeps().empty());
}

TEST(VisemeStore, AProjectOfTheFirstFormatIsUpgradedAndKeepsItsVersions)
{
    dvtest::TempDir dir;
    const auto file = dir / "old.dvproj";
    const VisemeModel a = smallModel(0);
    {
        // The module as the first release wrote it: migration 1 only.
        auto p = Project::create(file);
        const auto aam = dv::ModelStore(*p).addModel({0, "aam", "aam", "x", "", "", ""}, "bytes");
        const dv::store::ModuleSchema first{
            "visemes", {VisemeStore::schema().migrations[0]}, {&dv::ModelStore::schema()}};
        p->ensureSchema(first);
        const std::string data = a.serialise();
        dv::store::Statement st(p->database(),
                                "INSERT INTO viseme_models(gesture_run, track_model_id, visemes, method, "
                                "settings, summary, data, is_current) VALUES (1, ?1, 2, 'metis-kway', "
                                "'', '', ?2, 1)");
        st.bind(1, aam).bindBlob(2, data.data(), data.size());
        st.run();
    }
    {
        // Read-only, an older format is refused with what to do.
        auto p = Project::open(file, dv::OpenMode::ReadOnly);
        EXPECT_NE(messageOf([&] { VisemeStore s(*p); }).find("open it for writing once to upgrade it"),
                  std::string::npos);
    }
    auto p = Project::open(file);
    VisemeStore store(*p);
    ASSERT_TRUE(store.current());
    EXPECT_EQ(store.load(store.current()->id).labels(), a.labels());
    EXPECT_TRUE(store.sweeps().empty());
}
