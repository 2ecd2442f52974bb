#include "dv/core/error.h"
#include "dv/store/importer.h"
#include "dv/store/project.h"
#include "testutil.h"

#include <gtest/gtest.h>

#include <sqlite3.h>

#include <csignal>
#include <cstdio>
#include <fstream>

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
        id = p->addUtterance(u);
        p->setSetting("aam.size", "64");
    }
    auto p = Project::open(path, OpenMode::ReadOnly);
    EXPECT_TRUE(p->isReadOnly());
    const Utterance back = p->loadUtterance(id);
    EXPECT_EQ(back.name, "s1");
    EXPECT_EQ(back.fps, dv::TimeBase(25, 1));
    EXPECT_EQ(back.videoPath, (dir / "media" / "s1.mp4").string());
    EXPECT_EQ(back.transcript, "a word");
    EXPECT_EQ(back.tiers, makeUtterance("s1").tiers);
    EXPECT_EQ(p->setting("aam.size"), "64");
    const auto list = p->utterances();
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
    p->addUtterance(u);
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
    EXPECT_EQ(moved->utterances()[0].videoPath, (other / "video" / "s1.mpg").string());
}

TEST(Project, TierEditsAreStored)
{
    dvtest::TempDir dir;
    auto p = Project::create(dir / "p.dvproj");
    const auto id = p->addUtterance(makeUtterance("s1"));
    Utterance u = p->loadUtterance(id);
    Tier &phones = u.tiers.tiers[1];
    ASSERT_TRUE(phones.moveBoundary(3, 0.333));
    p->setTier(id, 1, phones);
    EXPECT_EQ(p->loadUtterance(id).tiers.tiers[1].boundaryTime(3), 0.333);
    EXPECT_EQ(p->loadUtterance(id).tiers.tiers[0], u.tiers.tiers[0]);
}

TEST(Project, RefusesDuplicatesBadFilesAndNewerFormats)
{
    dvtest::TempDir dir;
    auto p = Project::create(dir / "p.dvproj");
    p->addUtterance(makeUtterance("s1"));
    EXPECT_NE(messageOf([&] { p->addUtterance(makeUtterance("s1")); }).find("already holds an utterance named \"s1\""),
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
    EXPECT_EQ(reader->utterances().size(), 0u);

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
    const auto list = p->utterances();
    // Progress for utterance i is reported after i utterances committed.
    EXPECT_GE(list.size(), 119u);
    EXPECT_LT(list.size(), 400u);
    for (const auto &s : list) {
        const Utterance u = p->loadUtterance(s.id);
        ASSERT_EQ(u.tiers.tiers.size(), 1u) << s.name << ": an utterance without its tiers";
        EXPECT_EQ(u.tiers.tiers[0].intervals.size(), 4u) << s.name;
        EXPECT_EQ(s.phoneCount, 2) << s.name;
    }
    // And the import can simply be run again: what is there is skipped, the rest added.
    const auto plan = dv::planFolderImport(folder);
    const auto summary = dv::importSources(*p, plan.sources, {});
    EXPECT_EQ(summary.skipped, int(list.size()));
    EXPECT_EQ(summary.imported, 400 - int(list.size()));
    EXPECT_EQ(p->utterances().size(), 400u);
}

TEST(Project, MigratesAVersionOneProjectAndKeepsItsData)
{
    dvtest::TempDir dir;
    const auto path = dir / "old.dvproj";
    // A project as DV Studio 0.1 (format 1) wrote it.
    sqlite3 *db = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
    const char *v1 = R"sql(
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
INSERT INTO utterances(name, fps_num, fps_den, frame_count, duration) VALUES ('old', 25, 1, 50, 2.0);
INSERT INTO tiers(utterance_id, position, name, kind, xmin, xmax) VALUES (1, 0, 'phones', 0, 0, 2);
INSERT INTO intervals VALUES (1, 0, 0, 1, 'sil'), (1, 1, 1, 2, 'aa');
PRAGMA application_id = 1146508112;
PRAGMA user_version = 1;
)sql";
    ASSERT_EQ(sqlite3_exec(db, v1, nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(db);

    // Read-only: refused, with what to do, and the file untouched.
    EXPECT_NE(messageOf([&] { Project::open(path, OpenMode::ReadOnly); }).find("open it for writing once"), std::string::npos);
    auto p = Project::open(path);
    EXPECT_EQ(p->schemaVersion(), Project::currentSchemaVersion());
    const auto id = p->findUtterance("old");
    ASSERT_TRUE(id);
    EXPECT_EQ(p->loadUtterance(*id).tiers.tiers[0].labels(), (std::vector<std::string>{"sil", "aa"}));
    // The new tables work.
    p->setLandmarks(*id, {3, "lips-and-jaw-34", {{1, 2}, {3, 4}}, "manual"});
    EXPECT_EQ(p->landmarks(*id).size(), 1u);
    EXPECT_EQ(p->integrityCheck(), "ok");
}

TEST(Project, LandmarksModelsAndTracksRoundTrip)
{
    dvtest::TempDir dir;
    auto p = Project::create(dir / "p.dvproj");
    const auto id = p->addUtterance(makeUtterance("s1"));
    dv::Shape2d shape;
    for (int i = 0; i < 34; ++i)
        shape.push_back({10.25 + i, 20.125 - 0.5 * i});
    p->setLandmarks(id, {{5, "lips-and-jaw-34", shape, "manual"}, {9, "lips-and-jaw-34", shape, "ground truth"}});
    shape[3].x = 99.5;
    p->setLandmarks(id, {5, "lips-and-jaw-34", shape, "manual"}); // replaces frame 5
    auto all = p->landmarks(id);
    ASSERT_EQ(all.size(), 2u);
    EXPECT_EQ(all[0].frame, 5);
    EXPECT_EQ(all[0].points, shape) << "points are stored bit for bit";
    EXPECT_EQ(all[1].source, "ground truth");
    p->removeLandmarks(id, 9);
    EXPECT_EQ(p->landmarks(id).size(), 1u);
    EXPECT_EQ(p->utteranceSummary(id)->annotatedFrames, 1);

    dv::StoredModel m;
    m.name = "test";
    m.kind = "aam";
    m.scheme = "lips-and-jaw-34";
    const std::string blob("\x01\x02\x00\x03 binary", 10);
    const auto mid = p->addModel(m, blob);
    EXPECT_EQ(p->modelData(mid), blob);
    EXPECT_EQ(p->newestModel("aam")->id, mid);
    std::vector<dv::StoredTrackFrame> track;
    for (int k = 0; k < 20; ++k)
        track.push_back({k, shape, {0.5 * k, -1.0}, 0.1 * k, k == 7, k == 7, k == 5});
    p->setTrack(id, mid, track);
    const auto back = p->track(id, mid);
    ASSERT_EQ(back.size(), 20u);
    EXPECT_EQ(back[7].flagged, true);
    EXPECT_EQ(back[5].annotated, true);
    EXPECT_EQ(back[19].params, (std::vector<double>{9.5, -1.0}));
    const auto summary = p->utteranceSummary(id);
    EXPECT_EQ(summary->trackedFrames, 20);
    EXPECT_EQ(summary->flaggedFrames, 1);
    // Removing the model removes its tracks.
    p->removeModel(mid);
    EXPECT_TRUE(p->track(id, mid).empty());
}
