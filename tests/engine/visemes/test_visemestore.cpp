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
    EXPECT_EQ(VisemeStore::schema().version(), 1);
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
