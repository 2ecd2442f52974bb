#include "dv/aam/landmarkstore.h"
#include "dv/aam/trackstore.h"
#include "dv/core/error.h"
#include "dv/store/corpusstore.h"
#include "dv/store/database.h"
#include "dv/store/importer.h"
#include "dv/store/modelstore.h"
#include "dv/store/project.h"
#include "testutil.h"

#include <gtest/gtest.h>

#include <sqlite3.h>

#include <csignal>
#include <cstdio>
#include <fstream>
#include <map>

#include <sys/wait.h>
#include <unistd.h>

using dv::Error;
using dv::OpenMode;
using dv::Project;
using dv::Tier;
using dv::Utterance;

namespace {

Utterance makeUtterance(const std::string &name, int phones = 20)
{
    Utterance u;
    u.name = name;
    u.fps = dv::TimeBase(25, 1);
    u.duration = 0.1 * phones;
    u.frameCount = u.fps.secondsToFrame(u.duration);
    Tier p = Tier::intervalTier("phones", 0, u.duration);
    p.intervals.clear();
    for (int i = 0; i < phones; ++i)
        p.intervals.push_back({0.1 * i, 0.1 * (i + 1), i == 0 ? "sil" : "ah"});
    p.intervals.back().end = u.duration;
    Tier w = Tier::intervalTier("words", 0, u.duration);
    w.intervals[0].label = "word";
    u.tiers.tiers = {w, p};
    u.tiers.updateRange();
    return u;
}

// The tables of project format 1 (DV Studio 0.1), as it wrote them: the migration tests
// build old files from this, never from today's schema code.
const std::string kVersionOneTables = R"sql(
PRAGMA journal_mode = WAL;
CREATE TABLE settings (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE utterances (id INTEGER PRIMARY KEY, name TEXT NOT NULL UNIQUE, video_path TEXT NOT NULL DEFAULT '',
  audio_path TEXT NOT NULL DEFAULT '', label_path TEXT NOT NULL DEFAULT '', fps_num INTEGER NOT NULL CHECK (fps_num > 0),
  fps_den INTEGER NOT NULL CHECK (fps_den > 0), frame_count INTEGER NOT NULL DEFAULT 0, duration REAL NOT NULL DEFAULT 0,
  width INTEGER NOT NULL DEFAULT 0, height INTEGER NOT NULL DEFAULT 0, transcript TEXT NOT NULL DEFAULT '',
  synthetic INTEGER NOT NULL DEFAULT 0, imported_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%SZ', 'now')));
CREATE TABLE tiers (id INTEGER PRIMARY KEY, utterance_id INTEGER NOT NULL REFERENCES utterances(id) ON DELETE CASCADE,
  position INTEGER NOT NULL, name TEXT NOT NULL, kind INTEGER NOT NULL CHECK (kind IN (0, 1)), xmin REAL NOT NULL,
  xmax REAL NOT NULL, UNIQUE (utterance_id, position));
CREATE TABLE intervals (tier_id INTEGER NOT NULL REFERENCES tiers(id) ON DELETE CASCADE, idx INTEGER NOT NULL,
  start REAL NOT NULL, "end" REAL NOT NULL, label TEXT NOT NULL, PRIMARY KEY (tier_id, idx)) WITHOUT ROWID;
CREATE TABLE points (tier_id INTEGER NOT NULL REFERENCES tiers(id) ON DELETE CASCADE, idx INTEGER NOT NULL,
  time REAL NOT NULL, mark TEXT NOT NULL, PRIMARY KEY (tier_id, idx)) WITHOUT ROWID;
CREATE INDEX tiers_by_utterance ON tiers(utterance_id);
)sql";

std::string messageOf(const std::function<void()> &f)
{
    try {
        f();
    } catch (const Error &e) {
        return e.what();
    }
    return "(no error)";
}

} // namespace

TEST(Project, CreateStoreAndReopen)
{
    dvtest::TempDir dir;
    const auto path = dir / "p.dvproj";
    std::int64_t id = 0;
    {
        auto p = Project::create(path);
        EXPECT_EQ(p->schemaVersion(), Project::currentSchemaVersion());
        Utterance u = makeUtterance("s1");
        u.videoPath = (dir / "media" / "s1.mp4").string();
        u.transcript = "a word";
        id = dv::CorpusStore(*p).addUtterance(u);
        p->setSetting("aam.size", "64");
    }
    auto p = Project::open(path, OpenMode::ReadOnly);
    EXPECT_TRUE(p->isReadOnly());
    const Utterance back = dv::CorpusStore(*p).loadUtterance(id);
    EXPECT_EQ(back.name, "s1");
    EXPECT_EQ(back.fps, dv::TimeBase(25, 1));
    EXPECT_EQ(back.videoPath, (dir / "media" / "s1.mp4").string());
    EXPECT_EQ(back.transcript, "a word");
    EXPECT_EQ(back.tiers, makeUtterance("s1").tiers);
    EXPECT_EQ(p->setting("aam.size"), "64");
    const auto list = dv::CorpusStore(*p).utterances();
    ASSERT_EQ(list.size(), 1u);
    EXPECT_EQ(list[0].phoneCount, 19) << "silence does not count";
    EXPECT_EQ(list[0].wordCount, 1);
    EXPECT_EQ(p->integrityCheck(), "ok");
    EXPECT_NE(messageOf([&] { p->setSetting("x", "y"); }).find("read-only"), std::string::npos);
}

TEST(Project, StoresMediaPathsRelativeToItself)
{
    dvtest::TempDir dir;
    auto p = Project::create(dir / "p.dvproj");
    Utterance u = makeUtterance("s1");
    u.videoPath = (dir / "video" / "s1.mpg").string();
    dv::CorpusStore(*p).addUtterance(u);
    p.reset();

    sqlite3 *db = nullptr;
    ASSERT_EQ(sqlite3_open((dir / "p.dvproj").c_str(), &db), SQLITE_OK);
    sqlite3_stmt *st = nullptr;
    sqlite3_prepare_v2(db, "SELECT video_path FROM utterances", -1, &st, nullptr);
    ASSERT_EQ(sqlite3_step(st), SQLITE_ROW);
    EXPECT_STREQ(reinterpret_cast<const char *>(sqlite3_column_text(st, 0)), "video/s1.mpg");
    sqlite3_finalize(st);
    sqlite3_close(db);

    // Move the whole folder: the media are still found.
    dvtest::TempDir other;
    std::filesystem::rename(dir / "p.dvproj", other / "p.dvproj");
    auto moved = Project::open(other / "p.dvproj", OpenMode::ReadOnly);
    EXPECT_EQ(dv::CorpusStore(*moved).utterances()[0].videoPath, (other / "video" / "s1.mpg").string());
}

TEST(Project, TierEditsAreStored)
{
    dvtest::TempDir dir;
    auto p = Project::create(dir / "p.dvproj");
    const auto id = dv::CorpusStore(*p).addUtterance(makeUtterance("s1"));
    Utterance u = dv::CorpusStore(*p).loadUtterance(id);
    Tier &phones = u.tiers.tiers[1];
    ASSERT_TRUE(phones.moveBoundary(3, 0.333));
    dv::CorpusStore(*p).setTier(id, 1, phones);
    EXPECT_EQ(dv::CorpusStore(*p).loadUtterance(id).tiers.tiers[1].boundaryTime(3), 0.333);
    EXPECT_EQ(dv::CorpusStore(*p).loadUtterance(id).tiers.tiers[0], u.tiers.tiers[0]);
}

TEST(Project, RefusesDuplicatesBadFilesAndNewerFormats)
{
    dvtest::TempDir dir;
    auto p = Project::create(dir / "p.dvproj");
    dv::CorpusStore(*p).addUtterance(makeUtterance("s1"));
    EXPECT_NE(messageOf([&] { dv::CorpusStore(*p).addUtterance(makeUtterance("s1")); }).find("already holds an utterance named \"s1\""),
              std::string::npos);
    EXPECT_NE(messageOf([&] { Project::create(dir / "p.dvproj"); }).find("already exists"), std::string::npos);
    EXPECT_NE(messageOf([&] { Project::open(dir / "missing.dvproj"); }).find("no such project file"),
              std::string::npos);
    p.reset();

    const auto text = dir.write("notes.dvproj", "just some text, not a database at all, long enough to matter......");
    const std::string before = [&] {
        std::ifstream in(text);
        return std::string(std::istreambuf_iterator<char>(in), {});
    }();
    EXPECT_NE(messageOf([&] { Project::open(text); }).find("not a DV Studio project"), std::string::npos);
    const std::string after = [&] {
        std::ifstream in(text);
        return std::string(std::istreambuf_iterator<char>(in), {});
    }();
    EXPECT_EQ(before, after) << "a file that fails to open is left untouched";

    // Another program's SQLite database.
    sqlite3 *db = nullptr;
    sqlite3_open((dir / "other.dvproj").c_str(), &db);
    sqlite3_exec(db, "CREATE TABLE t(x)", nullptr, nullptr, nullptr);
    sqlite3_close(db);
    EXPECT_NE(messageOf([&] { Project::open(dir / "other.dvproj"); }).find("some other program"), std::string::npos);

    // A project from a newer DV Studio.
    sqlite3_open((dir / "p.dvproj").c_str(), &db);
    sqlite3_exec(db, "PRAGMA user_version = 999", nullptr, nullptr, nullptr);
    sqlite3_close(db);
    EXPECT_NE(messageOf([&] { Project::open(dir / "p.dvproj"); }).find("newer DV Studio"), std::string::npos);
}

TEST(Project, SecondWriterIsRefused)
{
    dvtest::TempDir dir;
    const auto path = dir / "p.dvproj";
    Project::create(path).reset();

    // A real second process holds the project open for writing.
    int ready[2];
    int release[2];
    ASSERT_EQ(pipe(ready), 0);
    ASSERT_EQ(pipe(release), 0);
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        int code = 0;
        try {
            auto p = Project::open(path);
            char c = 'r';
            (void)!write(ready[1], &c, 1);
            (void)!read(release[0], &c, 1); // hold until the parent is done
        } catch (...) {
            code = 3;
        }
        _exit(code);
    }
    char c = 0;
    ASSERT_EQ(read(ready[0], &c, 1), 1);

    const std::string msg = messageOf([&] { Project::open(path); });
    EXPECT_NE(msg.find("already open for writing"), std::string::npos) << msg;
    EXPECT_NE(msg.find("pid " + std::to_string(child)), std::string::npos) << "names the holder: " << msg;
    EXPECT_NE(msg.find("read-only"), std::string::npos) << "says what to do: " << msg;
    // Reading is still allowed while the other process writes.
    auto reader = Project::open(path, OpenMode::ReadOnly);
    EXPECT_EQ(dv::CorpusStore(*reader).utterances().size(), 0u);

    (void)!write(release[1], &c, 1);
    int status = 0;
    waitpid(child, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    // Once it has gone, writing works again.
    EXPECT_NO_THROW(Project::open(path));
}

TEST(Project, SecondWriterInTheSameProcessIsRefusedToo)
{
    dvtest::TempDir dir;
    auto first = Project::create(dir / "p.dvproj");
    EXPECT_NE(messageOf([&] { Project::open(dir / "p.dvproj"); }).find("already open for writing"), std::string::npos);
}

TEST(Project, SigkillDuringBatchImportKeepsEveryCommittedUtterance)
{
    dvtest::TempDir dir;
    const auto path = dir / "p.dvproj";
    Project::create(path).reset();
    // Label files to import: 400 TextGrids, each its own utterance.
    const auto folder = dir / "labels";
    std::filesystem::create_directories(folder);
    for (int i = 0; i < 400; ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "utt%03d.TextGrid", i);
        std::ofstream out(folder / name);
        out << "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n\n0\n2\n<exists>\n1\n"
               "\"IntervalTier\"\n\"phones\"\n0\n2\n4\n0\n0.5\n\"sil\"\n0.5\n1\n\"m\"\n1\n1.5\n\"aa\"\n1."
               "5\n2\n\"sil\"\n";
    }

    int progress[2];
    ASSERT_EQ(pipe(progress), 0);
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        close(progress[0]);
        try {
            auto p = Project::open(path);
            const auto plan = dv::planFolderImport(folder);
            int reported = 0;
            dv::importSources(*p, plan.sources, {}, [&](double, std::string_view) {
                char c = '.';
                (void)!write(progress[1], &c, 1); // one byte before each utterance
                // A safety net so the kill always lands before the batch ends, however
                // fast this disk commits; normally the kill comes long before this.
                if (++reported == 380)
                    pause();
                return true;
            });
        } catch (...) {
            _exit(3);
        }
        _exit(0);
    }
    close(progress[1]);
    // Let it commit a good number, then kill it in the middle of the batch.
    char c;
    for (int i = 0; i < 120; ++i)
        ASSERT_EQ(read(progress[0], &c, 1), 1);
    kill(child, SIGKILL);
    int status = 0;
    waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the import finished before it could be killed";
    EXPECT_EQ(WTERMSIG(status), SIGKILL);
    close(progress[0]);

    auto p = Project::open(path);
    EXPECT_EQ(p->integrityCheck(), "ok");
    const auto list = dv::CorpusStore(*p).utterances();
    // Progress for utterance i is reported after i utterances committed.
    EXPECT_GE(list.size(), 119u);
    EXPECT_LT(list.size(), 400u);
    for (const auto &s : list) {
        const Utterance u = dv::CorpusStore(*p).loadUtterance(s.id);
        ASSERT_EQ(u.tiers.tiers.size(), 1u) << s.name << ": an utterance without its tiers";
        EXPECT_EQ(u.tiers.tiers[0].intervals.size(), 4u) << s.name;
        EXPECT_EQ(s.phoneCount, 2) << s.name;
    }
    // And the import can simply be run again: what is there is skipped, the rest added.
    const auto plan = dv::planFolderImport(folder);
    const auto summary = dv::importSources(*p, plan.sources, {});
    EXPECT_EQ(summary.skipped, int(list.size()));
    EXPECT_EQ(summary.imported, 400 - int(list.size()));
    EXPECT_EQ(dv::CorpusStore(*p).utterances().size(), 400u);
}

TEST(Project, MigratesAVersionOneProjectAndKeepsItsData)
{
    dvtest::TempDir dir;
    const auto path = dir / "old.dvproj";
    // A project as DV Studio 0.1 (format 1) wrote it.
    sqlite3 *db = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
    const std::string v1 = kVersionOneTables + R"sql(
INSERT INTO utterances(name, fps_num, fps_den, frame_count, duration) VALUES ('old', 25, 1, 50, 2.0);
INSERT INTO tiers(utterance_id, position, name, kind, xmin, xmax) VALUES (1, 0, 'phones', 0, 0, 2);
INSERT INTO intervals VALUES (1, 0, 0, 1, 'sil'), (1, 1, 1, 2, 'aa');
PRAGMA application_id = 1146508112;
PRAGMA user_version = 1;
)sql";
    ASSERT_EQ(sqlite3_exec(db, v1.c_str(), nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(db);

    // Read-only: refused, with what to do, and the file untouched.
    EXPECT_NE(messageOf([&] { Project::open(path, OpenMode::ReadOnly); }).find("open it for writing once"), std::string::npos);
    auto p = Project::open(path);
    EXPECT_EQ(p->schemaVersion(), Project::currentSchemaVersion());
    const auto id = dv::CorpusStore(*p).findUtterance("old");
    ASSERT_TRUE(id);
    EXPECT_EQ(dv::CorpusStore(*p).loadUtterance(*id).tiers.tiers[0].labels(), (std::vector<std::string>{"sil", "aa"}));
    // The new tables work.
    dv::LandmarkStore(*p).setLandmarks(*id, {3, "two-points", {{1, 2}, {3, 4}}, "manual"});
    EXPECT_EQ(dv::LandmarkStore(*p).landmarks(*id).size(), 1u);
    EXPECT_EQ(p->integrityCheck(), "ok");
    EXPECT_EQ(p->modules().at("corpus"), 1);
    EXPECT_EQ(p->modules().at("landmarks"), 1);
}

TEST(Project, LandmarksModelsAndTracksRoundTrip)
{
    dvtest::TempDir dir;
    auto p = Project::create(dir / "p.dvproj");
    const auto id = dv::CorpusStore(*p).addUtterance(makeUtterance("s1"));
    dv::Shape2d shape;
    for (int i = 0; i < 34; ++i)
        shape.push_back({10.25 + i, 20.125 - 0.5 * i});
    dv::LandmarkStore(*p).setLandmarks(id, {{5, "lips-and-jaw-34", shape, "manual"}, {9, "lips-and-jaw-34", shape, "ground truth"}});
    shape[3].x = 99.5;
    dv::LandmarkStore(*p).setLandmarks(id, {5, "lips-and-jaw-34", shape, "manual"}); // replaces frame 5
    auto all = dv::LandmarkStore(*p).landmarks(id);
    ASSERT_EQ(all.size(), 2u);
    EXPECT_EQ(all[0].frame, 5);
    EXPECT_EQ(all[0].points, shape) << "points are stored bit for bit";
    EXPECT_EQ(all[1].source, "ground truth");
    dv::LandmarkStore(*p).removeLandmarks(id, 9);
    EXPECT_EQ(dv::LandmarkStore(*p).landmarks(id).size(), 1u);
    EXPECT_EQ(dv::LandmarkStore(*p).countsByUtterance(), (std::map<std::int64_t, int>{{id, 1}}));

    dv::StoredModel m;
    m.name = "test";
    m.kind = "aam";
    m.scheme = "lips-and-jaw-34";
    const std::string blob("\x01\x02\x00\x03 binary", 10);
    const auto mid = dv::ModelStore(*p).addModel(m, blob);
    EXPECT_EQ(dv::ModelStore(*p).modelData(mid), blob);
    EXPECT_EQ(dv::ModelStore(*p).newestModel("aam")->id, mid);
    // Every kind when none is named (an empty name binds as '', not NULL).
    EXPECT_EQ(dv::ModelStore(*p).count(), 1);
    EXPECT_EQ(dv::ModelStore(*p).models().size(), 1u);
    EXPECT_EQ(dv::ModelStore(*p).count("hmm"), 0);
    std::vector<dv::StoredTrackFrame> track;
    for (int k = 0; k < 20; ++k)
        track.push_back({k, shape, {0.5 * k, -1.0}, 0.1 * k, k == 7, k == 7, k == 5});
    dv::TrackStore(*p).setTrack(id, mid, track);
    const auto back = dv::TrackStore(*p).track(id, mid);
    ASSERT_EQ(back.size(), 20u);
    EXPECT_EQ(back[7].flagged, true);
    EXPECT_EQ(back[5].annotated, true);
    EXPECT_EQ(back[19].params, (std::vector<double>{9.5, -1.0}));
    const auto counts = dv::TrackStore(*p).countsByUtterance(mid);
    ASSERT_EQ(counts.size(), 1u);
    EXPECT_EQ(counts.at(id).tracked, 20);
    EXPECT_EQ(counts.at(id).flagged, 1);
    // Removing the model removes its tracks.
    dv::ModelStore(*p).removeModel(mid);
    EXPECT_TRUE(dv::TrackStore(*p).track(id, mid).empty());
}

namespace {

// A project as DV Studio 0.2 (format 2, December 2026) wrote it: every table in one
// schema, with an annotated, modelled and tracked utterance.
void writeVersionTwoProject(const std::filesystem::path &path)
{
    sqlite3 *db = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
    const std::string v2 = kVersionOneTables + R"sql(
CREATE TABLE landmarks (
    utterance_id INTEGER NOT NULL REFERENCES utterances(id) ON DELETE CASCADE,
    frame        INTEGER NOT NULL,
    scheme       TEXT NOT NULL,
    points       BLOB NOT NULL,           -- little-endian float64 x, y pairs, image pixels
    source       TEXT NOT NULL,           -- manual, ground truth, fitted, imported
    modified     TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%SZ', 'now')),
    PRIMARY KEY (utterance_id, frame)
) WITHOUT ROWID;
CREATE TABLE models (
    id       INTEGER PRIMARY KEY,
    name     TEXT NOT NULL,
    kind     TEXT NOT NULL,               -- aam
    scheme   TEXT NOT NULL,
    settings TEXT NOT NULL,
    summary  TEXT NOT NULL,
    data     BLOB NOT NULL,
    created  TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%SZ', 'now'))
);
CREATE TABLE tracks (
    utterance_id INTEGER NOT NULL REFERENCES utterances(id) ON DELETE CASCADE,
    model_id     INTEGER NOT NULL REFERENCES models(id) ON DELETE CASCADE,
    frame        INTEGER NOT NULL,
    points       BLOB NOT NULL,           -- float64 x, y pairs
    params       BLOB NOT NULL,           -- float64 c
    residual     REAL NOT NULL,
    flags        INTEGER NOT NULL,        -- 1 flagged, 2 re-initialised, 4 annotated
    PRIMARY KEY (utterance_id, model_id, frame)
) WITHOUT ROWID;
INSERT INTO utterances(name, fps_num, fps_den, frame_count, duration) VALUES ('old', 30000, 1001, 60, 2.0);
INSERT INTO tiers(utterance_id, position, name, kind, xmin, xmax) VALUES (1, 0, 'phones', 0, 0, 2);
INSERT INTO intervals VALUES (1, 0, 0, 1, 'sil'), (1, 1, 1, 2, 'aa');
INSERT INTO landmarks(utterance_id, frame, scheme, points, source)
  VALUES (1, 7, 'two-points', X'000000000000F03F000000000000004000000000000008400000000000001040', 'manual');
INSERT INTO models(name, kind, scheme, settings, summary, data) VALUES ('m', 'aam', 'two-points', '', '', X'0102');
INSERT INTO tracks VALUES (1, 1, 0, X'000000000000F03F000000000000004000000000000008400000000000001040',
  X'000000000000E03F', 0.25, 1);
PRAGMA application_id = 1146508112;
PRAGMA user_version = 2;
)sql";
    char *err = nullptr;
    ASSERT_EQ(sqlite3_exec(db, v2.c_str(), nullptr, nullptr, &err), SQLITE_OK) << (err ? err : "");
    sqlite3_close(db);
}

} // namespace

TEST(Project, MigratesAVersionTwoProjectIntoModuleStores)
{
    dvtest::TempDir dir;
    const auto path = dir / "v2.dvproj";
    writeVersionTwoProject(path);
    EXPECT_NE(messageOf([&] { Project::open(path, OpenMode::ReadOnly); }).find("open it for writing once"), std::string::npos);
    {
        auto p = Project::open(path);
        EXPECT_EQ(p->schemaVersion(), 3);
        EXPECT_EQ(p->modules(), (std::map<std::string, int>{{"corpus", 1}, {"landmarks", 1}, {"models", 1}, {"tracks", 1}}));
    }
    // Every module's data reads back through its store, also read-only once migrated.
    auto p = Project::open(path, OpenMode::ReadOnly);
    const auto id = dv::CorpusStore(*p).findUtterance("old");
    ASSERT_TRUE(id);
    EXPECT_EQ(dv::CorpusStore(*p).loadUtterance(*id).fps, dv::TimeBase(30000, 1001));
    const auto marks = dv::LandmarkStore(*p).landmarks(*id);
    ASSERT_EQ(marks.size(), 1u);
    EXPECT_EQ(marks[0].frame, 7);
    EXPECT_EQ(marks[0].points, (dv::Shape2d{{1, 2}, {3, 4}}));
    const auto model = dv::ModelStore(*p).newestModel("aam");
    ASSERT_TRUE(model);
    EXPECT_EQ(dv::ModelStore(*p).modelData(model->id), std::string("\x01\x02", 2));
    const auto track = dv::TrackStore(*p).track(*id, model->id);
    ASSERT_EQ(track.size(), 1u);
    EXPECT_EQ(track[0].params, (std::vector<double>{0.5}));
    EXPECT_TRUE(track[0].flagged);
    EXPECT_EQ(p->integrityCheck(), "ok");
}

TEST(Project, ModulesMigrateOnTheirOwnAndRefuseNewerFormats)
{
    dvtest::TempDir dir;
    const auto path = dir / "p.dvproj";
    const dv::store::ModuleSchema v1{"gadgets", {"CREATE TABLE gadgets (id INTEGER PRIMARY KEY, name TEXT NOT NULL);"}, {}};
    const dv::store::ModuleSchema v2{"gadgets",
                                     {"CREATE TABLE gadgets (id INTEGER PRIMARY KEY, name TEXT NOT NULL);",
                                      "ALTER TABLE gadgets ADD COLUMN size REAL NOT NULL DEFAULT 1;"},
                                     {}};
    {
        auto p = Project::create(path);
        EXPECT_FALSE(p->hasModule("gadgets"));
        p->ensureSchema(v1);
        p->database().exec("INSERT INTO gadgets(name) VALUES ('a')");
    }
    {
        // Read-only: an older module is refused; a module the file lacks reads as absent.
        auto r = Project::open(path, OpenMode::ReadOnly);
        EXPECT_NE(messageOf([&] { r->ensureSchema(v2); }).find("older gadgets format 1"), std::string::npos);
        EXPECT_NO_THROW(dv::LandmarkStore{*r});
        EXPECT_TRUE(dv::LandmarkStore(*r).landmarks(1).empty());
        EXPECT_FALSE(r->hasModule("landmarks"));
    }
    {
        auto p = Project::open(path);
        p->ensureSchema(v2);
        EXPECT_EQ(p->modules().at("gadgets"), 2);
        EXPECT_EQ(p->database().queryInteger("SELECT size FROM gadgets WHERE name = 'a'"), 1);
    }
    auto p = Project::open(path);
    EXPECT_NE(messageOf([&] { p->ensureSchema(v1); }).find("newer DV Studio (its gadgets format is 2"),
              std::string::npos);
}

TEST(Project, TierEditsWriteOnlyTheRowsThatChanged)
{
    dvtest::TempDir dir;
    auto p = Project::create(dir / "p.dvproj");
    dv::CorpusStore corpus(*p);
    const auto id = corpus.addUtterance(makeUtterance("s1", 200));
    Tier phones = corpus.loadUtterance(id).tiers.tiers[1];
    sqlite3 *db = p->database().handle();
    auto rowsWritten = [&](const Tier &t) {
        const int before = sqlite3_total_changes(db);
        corpus.setTier(id, 1, t);
        return sqlite3_total_changes(db) - before;
    };
    // A dragged boundary changes two intervals; a rename one.
    phones.intervals[50].end = phones.intervals[51].start = 5.05;
    EXPECT_EQ(rowsWritten(phones), 2);
    phones.intervals[120].label = "iy";
    EXPECT_EQ(rowsWritten(phones), 1);
    EXPECT_EQ(rowsWritten(phones), 0);
    // A boundary added near the end renumbers only what follows it.
    phones.intervals.insert(phones.intervals.begin() + 190, {19.0, 19.05, "t"});
    phones.intervals[191].start = 19.05;
    const int written = rowsWritten(phones);
    EXPECT_GT(written, 0);
    EXPECT_LE(written, 2 * 11) << "deleted and written again from interval 190 of 201, not the whole tier";
    EXPECT_EQ(corpus.loadUtterance(id).tiers.tiers[1], phones);
    EXPECT_EQ(corpus.utteranceSummary(id)->phoneCount, 200);
}

TEST(Project, DamagedShapesAndTracksAreRefusedNotRead)
{
    dvtest::TempDir dir;
    auto p = Project::create(dir / "p.dvproj");
    const auto id = dv::CorpusStore(*p).addUtterance(makeUtterance("s1"));
    dv::LandmarkStore marks(*p);
    dv::TrackStore tracks(*p);
    dv::ModelStore models(*p);
    // 17 bytes: no whole number of coordinates.
    p->database().exec("INSERT INTO landmarks(utterance_id, frame, scheme, points, source) VALUES (1, 3, 'x', "
                       "X'0000000000000000000000000000000000', 'manual')");
    EXPECT_NE(messageOf([&] { marks.landmarks(id); }).find("the landmarks of utterance 1, frame 3 are damaged"),
              std::string::npos);
    // A 34-point scheme with two points.
    p->database().exec("UPDATE landmarks SET scheme = 'lips-and-jaw-34', points = "
                       "X'000000000000F03F000000000000004000000000000008400000000000001040'");
    EXPECT_NE(messageOf([&] { marks.landmarks(id, 3); }).find("4 coordinates, expected 68"), std::string::npos);
    // A track whose frames disagree on the size of c.
    const auto mid = models.addModel({0, "m", "aam", "x", "", "", ""}, "bytes");
    tracks.setTrack(id, mid, {{0, {{1, 2}}, {0.5, 1.5}, 0.1, false, false, false},
                              {1, {{1, 2}}, {0.5, 1.5}, 0.1, false, false, false}});
    p->database().exec("UPDATE tracks SET params = X'000000000000E03F' WHERE frame = 1");
    EXPECT_NE(messageOf([&] { tracks.track(id, mid); }).find("sizes differ"), std::string::npos);
}

// Values of the right type that no DV Studio writes (a hand-edited or damaged file): the
// utterance is refused with a message naming it and what is wrong, never handed on.
TEST(Project, WellTypedButImpossibleUtteranceValuesAreRefused)
{
    dvtest::TempDir dir;
    auto p = Project::create(dir / "p.dvproj");
    const auto id = dv::CorpusStore(*p).addUtterance(makeUtterance("s1"));
    const dv::CorpusStore corpus(*p);
    ASSERT_NO_THROW(corpus.loadUtterance(id));
    auto refusedFor = [&](const char *damage, const char *undo, const std::string &expected) {
        p->database().exec(damage);
        const std::string message = messageOf([&] { corpus.loadUtterance(id); });
        EXPECT_NE(message.find("utterance \"s1\" is damaged"), std::string::npos) << damage << ": " << message;
        EXPECT_NE(message.find(expected), std::string::npos) << damage << ": " << message;
        p->database().exec(undo);
        EXPECT_NO_THROW(corpus.loadUtterance(id)) << undo;
    };
    refusedFor("UPDATE utterances SET frame_count = -5", "UPDATE utterances SET frame_count = 0",
               "negative or non-finite");
    refusedFor("UPDATE utterances SET duration = 9e999", "UPDATE utterances SET duration = 1.0", "non-finite");
    // The schema's CHECK stops kind 7 being written; a file edited without it still loads here.
    refusedFor("PRAGMA ignore_check_constraints = ON; UPDATE tiers SET kind = 7 WHERE position = 1; "
               "PRAGMA ignore_check_constraints = OFF",
               "PRAGMA ignore_check_constraints = ON; UPDATE tiers SET kind = 0 WHERE position = 1; "
               "PRAGMA ignore_check_constraints = OFF",
               "unknown kind 7");
    refusedFor("UPDATE intervals SET \"end\" = 9e999 WHERE idx = 2 AND tier_id = (SELECT id FROM tiers WHERE position = 1)",
               "UPDATE intervals SET \"end\" = (SELECT start FROM intervals i WHERE i.tier_id = intervals.tier_id "
               "AND i.idx = 3) WHERE idx = 2 AND tier_id = (SELECT id FROM tiers WHERE position = 1)",
               "out of order or out of range");
    refusedFor("UPDATE tiers SET xmax = -1 WHERE position = 0", "UPDATE tiers SET xmax = (SELECT xmax FROM tiers "
                                                                 "WHERE position = 1) WHERE position = 0",
               "invalid time range");
}
