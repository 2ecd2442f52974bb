#include "dv/store/project.h"

#include "dv/core/error.h"
#include "dv/core/phoneset.h"
#include "schema.h"
#include "sqlite.h"

#include <sqlite3.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <set>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

namespace dv {

using store::Database;
using store::Statement;
using store::Transaction;

namespace {

// An exclusive flock() on the project file itself. flock and SQLite's POSIX (fcntl)
// locks are independent on Linux, so this does not disturb SQLite; the descriptor stays
// open until after the database is closed, as SQLite requires of any descriptor on its file.
class WriterLock
{
public:
    explicit WriterLock(const std::filesystem::path &path)
    {
        mFd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
        if (mFd < 0)
            throw Error(path.string(), 0, std::string("cannot be opened: ") + std::strerror(errno));
        if (::flock(mFd, LOCK_EX | LOCK_NB) != 0) {
            const int err = errno;
            ::close(mFd);
            mFd = -1;
            if (err == EWOULDBLOCK)
                mBusy = true;
            else
                throw Error(path.string(), 0, std::string("cannot be locked for writing: ") + std::strerror(err));
        }
    }
    ~WriterLock()
    {
        if (mFd >= 0)
            ::close(mFd);
    }
    WriterLock(const WriterLock &) = delete;
    WriterLock &operator=(const WriterLock &) = delete;
    bool busy() const { return mBusy; }

private:
    int mFd = -1;
    bool mBusy = false;
};

std::string programName()
{
    char buf[256] = {};
    FILE *f = std::fopen("/proc/self/comm", "r");
    if (f) {
        if (std::fgets(buf, sizeof buf, f)) {
            std::size_t n = std::strlen(buf);
            if (n && buf[n - 1] == '\n')
                buf[n - 1] = 0;
        }
        std::fclose(f);
    }
    return buf[0] ? buf : "a DV Studio program";
}

std::string hostName()
{
    char buf[256] = {};
    if (::gethostname(buf, sizeof buf - 1) != 0)
        return {};
    return buf;
}

// Points and parameters are stored as little-endian float64 arrays (x86 and ARM both).
std::string pointsBlob(const Shape2d &s)
{
    std::string b(s.size() * 16, '\0');
    for (std::size_t i = 0; i < s.size(); ++i) {
        std::memcpy(b.data() + 16 * i, &s[i].x, 8);
        std::memcpy(b.data() + 16 * i + 8, &s[i].y, 8);
    }
    return b;
}

Shape2d pointsFromBlob(const std::string &b)
{
    Shape2d s(b.size() / 16);
    for (std::size_t i = 0; i < s.size(); ++i) {
        std::memcpy(&s[i].x, b.data() + 16 * i, 8);
        std::memcpy(&s[i].y, b.data() + 16 * i + 8, 8);
    }
    return s;
}

std::string doublesBlob(const std::vector<double> &v)
{
    std::string b(v.size() * 8, '\0');
    if (!v.empty())
        std::memcpy(b.data(), v.data(), b.size());
    return b;
}

std::vector<double> doublesFromBlob(const std::string &b)
{
    std::vector<double> v(b.size() / 8);
    if (!v.empty())
        std::memcpy(v.data(), b.data(), v.size() * 8);
    return v;
}

} // namespace

struct Project::Impl
{
    std::filesystem::path path;
    bool readOnly = false;
    std::unique_ptr<WriterLock> lock; // declared before db: destroyed after it
    std::unique_ptr<Database> db;
    int schemaVersion = 0;

    void requireWritable() const
    {
        if (readOnly)
            throw Error(path.string(), 0, "is open read-only; open it for writing to change it");
    }

    void configure()
    {
        db->exec("PRAGMA foreign_keys = ON");
        if (!readOnly) {
            // WAL: readers never block the writer; FULL: a commit survives power loss too.
            const auto mode = db->queryText("PRAGMA journal_mode = WAL");
            if (!mode || *mode != "wal")
                throw Error(path.string(), 0, "cannot switch the project to write-ahead logging");
            db->exec("PRAGMA synchronous = FULL");
        }
    }

    void recordWriter()
    {
        Transaction t(*db);
        Statement st(*db,
                     "INSERT INTO settings(key, value) VALUES ('writer', ?1) "
                     "ON CONFLICT(key) DO UPDATE SET value = excluded.value");
        st.bind(1, programName() + " (pid " + std::to_string(::getpid()) + " on " + hostName() + ")");
        st.run();
        t.commit();
    }

    void writeTier(std::int64_t utteranceId, int position, const Tier &tier)
    {
        Statement ins(*db,
                      "INSERT INTO tiers(utterance_id, position, name, kind, xmin, xmax) "
                      "VALUES (?1, ?2, ?3, ?4, ?5, ?6)");
        ins.bind(1, utteranceId).bind(2, position).bind(3, tier.name).bind(4, tier.isInterval() ? 0 : 1);
        ins.bind(5, tier.xmin).bind(6, tier.xmax);
        ins.run();
        const std::int64_t tierId = db->lastInsertRowId();
        if (tier.isInterval()) {
            Statement iv(*db, "INSERT INTO intervals(tier_id, idx, start, \"end\", label) VALUES (?1, ?2, ?3, ?4, ?5)");
            for (std::size_t i = 0; i < tier.intervals.size(); ++i) {
                const Interval &x = tier.intervals[i];
                iv.bind(1, tierId).bind(2, std::int64_t(i)).bind(3, x.start).bind(4, x.end).bind(5, x.label);
                iv.run();
            }
        } else {
            Statement pt(*db, "INSERT INTO points(tier_id, idx, time, mark) VALUES (?1, ?2, ?3, ?4)");
            for (std::size_t i = 0; i < tier.points.size(); ++i) {
                const Point &x = tier.points[i];
                pt.bind(1, tierId).bind(2, std::int64_t(i)).bind(3, x.time).bind(4, x.mark);
                pt.run();
            }
        }
    }

    void writeTiers(std::int64_t utteranceId, const TierSet &tiers)
    {
        Statement del(*db, "DELETE FROM tiers WHERE utterance_id = ?1");
        del.bind(1, utteranceId);
        del.run();
        for (std::size_t i = 0; i < tiers.tiers.size(); ++i)
            writeTier(utteranceId, int(i), tiers.tiers[i]);
    }

    void bindUtterance(Statement &st, const Utterance &u, const Project &p)
    {
        st.bind(1, u.name);
        st.bind(2, u.videoPath.empty() ? std::string() : p.toStoredPath(u.videoPath));
        st.bind(3, u.audioPath.empty() ? std::string() : p.toStoredPath(u.audioPath));
        st.bind(4, u.labelPath.empty() ? std::string() : p.toStoredPath(u.labelPath));
        st.bind(5, u.fps.num()).bind(6, u.fps.den()).bind(7, u.frameCount).bind(8, u.duration);
        st.bind(9, u.width).bind(10, u.height).bind(11, u.transcript).bind(12, u.synthetic ? 1 : 0);
    }
};

Project::Project(std::unique_ptr<Impl> impl)
    : d(std::move(impl))
{ }

Project::~Project() = default;

std::unique_ptr<Project> Project::create(const std::filesystem::path &path)
{
    std::error_code ec;
    const std::filesystem::path abs = std::filesystem::absolute(path, ec);
    if (std::filesystem::exists(abs, ec))
        throw Error(abs.string(), 0, "already exists; choose another name or remove it first");
    if (!abs.parent_path().empty() && !std::filesystem::is_directory(abs.parent_path(), ec))
        throw Error(abs.string(), 0, "cannot be created: the folder " + abs.parent_path().string() + " does not exist");
    {
        Database db(abs.string(), Database::Mode::Create);
        db.exec("PRAGMA journal_mode = WAL");
        Transaction t(db);
        store::migrate(db, 0);
        t.commit();
    }
    return open(abs, OpenMode::ReadWrite);
}

std::unique_ptr<Project> Project::open(const std::filesystem::path &path, OpenMode mode)
{
    std::error_code ec;
    const std::filesystem::path abs = std::filesystem::absolute(path, ec);
    if (!std::filesystem::exists(abs, ec))
        throw Error(abs.string(), 0, "no such project file");
    if (std::filesystem::is_directory(abs, ec))
        throw Error(abs.string(), 0, "is a folder, not a project file");

    auto impl = std::make_unique<Impl>();
    impl->path = abs;
    impl->readOnly = mode == OpenMode::ReadOnly;
    if (!impl->readOnly) {
        impl->lock = std::make_unique<WriterLock>(abs);
        if (impl->lock->busy()) {
            std::string who = "another process";
            try {
                Database peek(abs.string(), Database::Mode::ReadOnly);
                if (auto w = peek.queryText("SELECT value FROM settings WHERE key = 'writer'"))
                    who = *w;
            } catch (const Error &) {
                // The holder's identity is a courtesy; the refusal stands without it.
            }
            throw Error(abs.string(), 0,
                        "is already open for writing in " + who + "; close it there, or open it read-only");
        }
    }
    impl->db = std::make_unique<Database>(abs.string(),
                                          impl->readOnly ? Database::Mode::ReadOnly : Database::Mode::ReadWrite);
    Database &db = *impl->db;

    std::int64_t appId = 0;
    try {
        appId = db.queryInteger("PRAGMA application_id");
    } catch (const Error &) {
        throw Error(abs.string(), 0, "is not a DV Studio project (not an SQLite database)");
    }
    if (appId != store::kApplicationId)
        throw Error(abs.string(), 0, "is not a DV Studio project (an SQLite database of some other program)");
    const int version = int(db.queryInteger("PRAGMA user_version"));
    if (version > store::currentSchemaVersion())
        throw Error(abs.string(), 0,
                    "was written by a newer DV Studio (project format " + std::to_string(version)
                        + "; this version reads up to " + std::to_string(store::currentSchemaVersion())
                        + "); update DV Studio to open it");
    impl->configure();
    if (version < store::currentSchemaVersion()) {
        if (impl->readOnly)
            throw Error(abs.string(), 0,
                        "uses the older project format " + std::to_string(version)
                            + " and must be upgraded; open it for writing once to upgrade it");
        Transaction t(db);
        store::migrate(db, version);
        t.commit();
    }
    impl->schemaVersion = store::currentSchemaVersion();
    if (!impl->readOnly)
        impl->recordWriter();
    return std::unique_ptr<Project>(new Project(std::move(impl)));
}

const std::filesystem::path &Project::path() const
{
    return d->path;
}

std::filesystem::path Project::folder() const
{
    return d->path.parent_path();
}

bool Project::isReadOnly() const
{
    return d->readOnly;
}

int Project::schemaVersion() const
{
    return d->schemaVersion;
}

int Project::currentSchemaVersion()
{
    return store::currentSchemaVersion();
}

std::string Project::toStoredPath(const std::string &absolutePath) const
{
    if (absolutePath.empty())
        return {};
    std::error_code ec;
    const std::filesystem::path p = std::filesystem::absolute(absolutePath, ec).lexically_normal();
    const std::filesystem::path rel = p.lexically_relative(folder());
    if (rel.empty())
        return p.string();
    return rel.generic_string();
}

std::string Project::fromStoredPath(const std::string &storedPath) const
{
    if (storedPath.empty())
        return {};
    const std::filesystem::path p(storedPath);
    if (p.is_absolute())
        return p.string();
    return (folder() / p).lexically_normal().string();
}

namespace {

constexpr const char *kSummaryColumns
    = "SELECT u.id, u.name, u.video_path, u.audio_path, u.fps_num, u.fps_den, u.frame_count, u.duration, "
      "u.synthetic, (SELECT COUNT(*) FROM tiers t WHERE t.utterance_id = u.id) FROM utterances u";

} // namespace

std::vector<UtteranceSummary> Project::utterances() const
{
    // Phone and word counts need the tier names and labels; count them in one pass.
    std::vector<UtteranceSummary> out;
    {
        Statement st(*d->db, std::string(kSummaryColumns) + " ORDER BY u.id");
        while (st.step()) {
            UtteranceSummary s;
            s.id = st.integer(0);
            s.name = st.text(1);
            s.videoPath = fromStoredPath(st.text(2));
            s.audioPath = fromStoredPath(st.text(3));
            s.fps = TimeBase(st.integer(4), st.integer(5));
            s.frameCount = st.integer(6);
            s.duration = st.real(7);
            s.synthetic = st.integer(8) != 0;
            s.tierCount = int(st.integer(9));
            out.push_back(std::move(s));
        }
    }
    // Annotated frames, and frames tracked (and flagged) with the newest appearance model.
    {
        Statement st(*d->db, "SELECT utterance_id, COUNT(*) FROM landmarks GROUP BY utterance_id");
        while (st.step()) {
            for (UtteranceSummary &u : out)
                if (u.id == st.integer(0))
                    u.annotatedFrames = int(st.integer(1));
        }
        Statement tr(*d->db, "SELECT utterance_id, COUNT(*), SUM(flags & 1) FROM tracks WHERE model_id = "
                             "(SELECT MAX(id) FROM models WHERE kind = 'aam') GROUP BY utterance_id");
        while (tr.step()) {
            for (UtteranceSummary &u : out)
                if (u.id == tr.integer(0)) {
                    u.trackedFrames = int(tr.integer(1));
                    u.flaggedFrames = int(tr.integer(2));
                }
        }
    }
    Statement labels(*d->db,
                     "SELECT t.utterance_id, t.name, i.label FROM tiers t JOIN intervals i ON i.tier_id = t.id "
                     "WHERE t.kind = 0 ORDER BY t.utterance_id, t.position");
    std::size_t cursor = 0;
    const PhoneSet &ps = PhoneSet::timit();
    // Only the first words / phones tier of an utterance counts, as in TierSet.
    std::int64_t currentUtt = -1;
    std::string phonesName, wordsName;
    while (labels.step()) {
        const std::int64_t uid = labels.integer(0);
        const std::string tierName = labels.text(1);
        const std::string label = labels.text(2);
        if (uid != currentUtt) {
            currentUtt = uid;
            phonesName.clear();
            wordsName.clear();
        }
        while (cursor < out.size() && out[cursor].id < uid)
            ++cursor;
        if (cursor >= out.size() || out[cursor].id != uid)
            continue;
        if (isPhonesTierName(tierName) && (phonesName.empty() || phonesName == tierName)) {
            phonesName = tierName;
            if (!label.empty() && !ps.isSilence(label))
                ++out[cursor].phoneCount;
        } else if (isWordsTierName(tierName) && (wordsName.empty() || wordsName == tierName)) {
            wordsName = tierName;
            if (!label.empty() && !ps.isSilence(label))
                ++out[cursor].wordCount;
        }
    }
    return out;
}

std::optional<UtteranceSummary> Project::utteranceSummary(std::int64_t id) const
{
    for (UtteranceSummary &s : utterances()) {
        if (s.id == id)
            return std::move(s);
    }
    return std::nullopt;
}

std::optional<std::int64_t> Project::findUtterance(std::string_view name) const
{
    Statement st(*d->db, "SELECT id FROM utterances WHERE name = ?1");
    st.bind(1, name);
    if (!st.step())
        return std::nullopt;
    return st.integer(0);
}

Utterance Project::loadUtterance(std::int64_t id) const
{
    Utterance u;
    {
        Statement st(*d->db,
                     "SELECT id, name, video_path, audio_path, label_path, fps_num, fps_den, frame_count, "
                     "duration, width, height, transcript, synthetic FROM utterances WHERE id = ?1");
        st.bind(1, id);
        if (!st.step())
            throw Error(d->path.string(), 0, "has no utterance with id " + std::to_string(id));
        u.id = st.integer(0);
        u.name = st.text(1);
        u.videoPath = fromStoredPath(st.text(2));
        u.audioPath = fromStoredPath(st.text(3));
        u.labelPath = fromStoredPath(st.text(4));
        u.fps = TimeBase(st.integer(5), st.integer(6));
        u.frameCount = st.integer(7);
        u.duration = st.real(8);
        u.width = int(st.integer(9));
        u.height = int(st.integer(10));
        u.transcript = st.text(11);
        u.synthetic = st.integer(12) != 0;
    }
    Statement tiers(*d->db, "SELECT id, name, kind, xmin, xmax FROM tiers WHERE utterance_id = ?1 ORDER BY position");
    tiers.bind(1, id);
    Statement ivs(*d->db, "SELECT start, \"end\", label FROM intervals WHERE tier_id = ?1 ORDER BY idx");
    Statement pts(*d->db, "SELECT time, mark FROM points WHERE tier_id = ?1 ORDER BY idx");
    bool first = true;
    while (tiers.step()) {
        Tier t;
        const std::int64_t tierId = tiers.integer(0);
        t.name = tiers.text(1);
        t.kind = tiers.integer(2) == 0 ? TierKind::Interval : TierKind::Point;
        t.xmin = tiers.real(3);
        t.xmax = tiers.real(4);
        if (t.isInterval()) {
            ivs.bind(1, tierId);
            while (ivs.step())
                t.intervals.push_back({ivs.real(0), ivs.real(1), ivs.text(2)});
            ivs.reset();
        } else {
            pts.bind(1, tierId);
            while (pts.step())
                t.points.push_back({pts.real(0), pts.text(1)});
            pts.reset();
        }
        if (first) {
            u.tiers.xmin = t.xmin;
            u.tiers.xmax = t.xmax;
            first = false;
        }
        u.tiers.tiers.push_back(std::move(t));
    }
    u.tiers.updateRange();
    return u;
}

std::int64_t Project::addUtterance(const Utterance &u)
{
    d->requireWritable();
    if (u.name.empty())
        throw Error(d->path.string(), 0, "an utterance needs a name");
    if (!u.fps.isValid())
        throw Error(d->path.string(), 0, "utterance \"" + u.name + "\" has no valid frame rate");
    Transaction t(*d->db);
    if (findUtterance(u.name))
        throw Error(d->path.string(), 0, "already holds an utterance named \"" + u.name + "\"");
    Statement st(*d->db,
                 "INSERT INTO utterances(name, video_path, audio_path, label_path, fps_num, fps_den, "
                 "frame_count, duration, width, height, transcript, synthetic) "
                 "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12)");
    d->bindUtterance(st, u, *this);
    st.run();
    const std::int64_t id = d->db->lastInsertRowId();
    d->writeTiers(id, u.tiers);
    t.commit();
    return id;
}

void Project::replaceUtterance(std::int64_t id, const Utterance &u)
{
    d->requireWritable();
    Transaction t(*d->db);
    Statement st(*d->db,
                 "UPDATE utterances SET name = ?1, video_path = ?2, audio_path = ?3, label_path = ?4, "
                 "fps_num = ?5, fps_den = ?6, frame_count = ?7, duration = ?8, width = ?9, height = ?10, "
                 "transcript = ?11, synthetic = ?12 WHERE id = ?13");
    d->bindUtterance(st, u, *this);
    st.bind(13, id);
    st.run();
    if (sqlite3_changes(d->db->handle()) == 0)
        throw Error(d->path.string(), 0, "has no utterance with id " + std::to_string(id));
    d->writeTiers(id, u.tiers);
    t.commit();
}

void Project::removeUtterance(std::int64_t id)
{
    d->requireWritable();
    Transaction t(*d->db);
    Statement st(*d->db, "DELETE FROM utterances WHERE id = ?1");
    st.bind(1, id);
    st.run();
    t.commit();
}

void Project::setTier(std::int64_t id, int index, const Tier &tier)
{
    d->requireWritable();
    Transaction t(*d->db);
    const std::int64_t count = [&] {
        Statement st(*d->db, "SELECT COUNT(*) FROM tiers WHERE utterance_id = ?1");
        st.bind(1, id);
        st.step();
        return st.integer(0);
    }();
    if (index < 0 || index > count)
        throw Error(d->path.string(), 0, "utterance " + std::to_string(id) + " has no tier " + std::to_string(index));
    Statement del(*d->db, "DELETE FROM tiers WHERE utterance_id = ?1 AND position = ?2");
    del.bind(1, id).bind(2, index);
    del.run();
    d->writeTier(id, index, tier);
    t.commit();
}

void Project::setTiers(std::int64_t id, const TierSet &tiers)
{
    d->requireWritable();
    Transaction t(*d->db);
    d->writeTiers(id, tiers);
    t.commit();
}

void Project::setLandmarks(std::int64_t utterance, const LandmarkAnnotation &a)
{
    setLandmarks(utterance, std::vector<LandmarkAnnotation>{a});
}

void Project::setLandmarks(std::int64_t utterance, const std::vector<LandmarkAnnotation> &annotations)
{
    d->requireWritable();
    Transaction t(*d->db);
    Statement st(*d->db, "INSERT INTO landmarks(utterance_id, frame, scheme, points, source) VALUES (?1, ?2, ?3, ?4, ?5) "
                         "ON CONFLICT(utterance_id, frame) DO UPDATE SET scheme = excluded.scheme, points = excluded.points, "
                         "source = excluded.source, modified = strftime('%Y-%m-%dT%H:%M:%SZ', 'now')");
    for (const LandmarkAnnotation &a : annotations) {
        const std::string blob = pointsBlob(a.points);
        st.bind(1, utterance).bind(2, a.frame).bind(3, a.scheme).bindBlob(4, blob.data(), blob.size()).bind(5, a.source);
        st.run();
    }
    t.commit();
}

void Project::removeLandmarks(std::int64_t utterance, std::int64_t frame)
{
    d->requireWritable();
    Transaction t(*d->db);
    Statement st(*d->db, "DELETE FROM landmarks WHERE utterance_id = ?1 AND frame = ?2");
    st.bind(1, utterance).bind(2, frame);
    st.run();
    t.commit();
}

std::vector<LandmarkAnnotation> Project::landmarks(std::int64_t utterance) const
{
    std::vector<LandmarkAnnotation> out;
    Statement st(*d->db, "SELECT frame, scheme, points, source FROM landmarks WHERE utterance_id = ?1 ORDER BY frame");
    st.bind(1, utterance);
    while (st.step())
        out.push_back({st.integer(0), st.text(1), pointsFromBlob(st.blob(2)), st.text(3)});
    return out;
}

std::optional<LandmarkAnnotation> Project::landmarks(std::int64_t utterance, std::int64_t frame) const
{
    Statement st(*d->db, "SELECT frame, scheme, points, source FROM landmarks WHERE utterance_id = ?1 AND frame = ?2");
    st.bind(1, utterance).bind(2, frame);
    if (!st.step())
        return std::nullopt;
    return LandmarkAnnotation{st.integer(0), st.text(1), pointsFromBlob(st.blob(2)), st.text(3)};
}

int Project::landmarkCount() const
{
    return int(d->db->queryInteger("SELECT COUNT(*) FROM landmarks"));
}

std::int64_t Project::addModel(const StoredModel &m, std::string_view data)
{
    d->requireWritable();
    Transaction t(*d->db);
    Statement st(*d->db, "INSERT INTO models(name, kind, scheme, settings, summary, data) VALUES (?1, ?2, ?3, ?4, ?5, ?6)");
    st.bind(1, m.name).bind(2, m.kind).bind(3, m.scheme).bind(4, m.settings).bind(5, m.summary);
    st.bindBlob(6, data.data(), data.size());
    st.run();
    const std::int64_t id = d->db->lastInsertRowId();
    t.commit();
    return id;
}

std::vector<StoredModel> Project::models(std::string_view kind) const
{
    std::vector<StoredModel> out;
    Statement st(*d->db, "SELECT id, name, kind, scheme, settings, summary, created FROM models "
                         "WHERE ?1 = '' OR kind = ?1 ORDER BY id");
    st.bind(1, kind);
    while (st.step())
        out.push_back({st.integer(0), st.text(1), st.text(2), st.text(3), st.text(4), st.text(5), st.text(6)});
    return out;
}

std::optional<StoredModel> Project::newestModel(std::string_view kind) const
{
    const auto all = models(kind);
    if (all.empty())
        return std::nullopt;
    return all.back();
}

std::string Project::modelData(std::int64_t id) const
{
    Statement st(*d->db, "SELECT data FROM models WHERE id = ?1");
    st.bind(1, id);
    if (!st.step())
        throw Error(d->path.string(), 0, "has no model with id " + std::to_string(id));
    return st.blob(0);
}

void Project::removeModel(std::int64_t id)
{
    d->requireWritable();
    Transaction t(*d->db);
    Statement st(*d->db, "DELETE FROM models WHERE id = ?1");
    st.bind(1, id);
    st.run();
    t.commit();
}

void Project::setTrack(std::int64_t utterance, std::int64_t model, const std::vector<StoredTrackFrame> &frames)
{
    d->requireWritable();
    Transaction t(*d->db);
    Statement del(*d->db, "DELETE FROM tracks WHERE utterance_id = ?1 AND model_id = ?2");
    del.bind(1, utterance).bind(2, model);
    del.run();
    Statement st(*d->db, "INSERT INTO tracks(utterance_id, model_id, frame, points, params, residual, flags) "
                         "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)");
    for (const StoredTrackFrame &f : frames) {
        const std::string pts = pointsBlob(f.points), params = doublesBlob(f.params);
        st.bind(1, utterance).bind(2, model).bind(3, f.frame).bindBlob(4, pts.data(), pts.size());
        st.bindBlob(5, params.data(), params.size()).bind(6, f.residual);
        st.bind(7, (f.flagged ? 1 : 0) | (f.reinitialised ? 2 : 0) | (f.annotated ? 4 : 0));
        st.run();
    }
    t.commit();
}

std::vector<StoredTrackFrame> Project::track(std::int64_t utterance, std::int64_t model) const
{
    std::vector<StoredTrackFrame> out;
    Statement st(*d->db, "SELECT frame, points, params, residual, flags FROM tracks "
                         "WHERE utterance_id = ?1 AND model_id = ?2 ORDER BY frame");
    st.bind(1, utterance).bind(2, model);
    while (st.step()) {
        const int flags = int(st.integer(4));
        out.push_back({st.integer(0), pointsFromBlob(st.blob(1)), doublesFromBlob(st.blob(2)), st.real(3),
                       (flags & 1) != 0, (flags & 2) != 0, (flags & 4) != 0});
    }
    return out;
}

std::optional<std::string> Project::setting(std::string_view key) const
{
    Statement st(*d->db, "SELECT value FROM settings WHERE key = ?1");
    st.bind(1, key);
    if (!st.step())
        return std::nullopt;
    return st.text(0);
}

void Project::setSetting(std::string_view key, std::string_view value)
{
    d->requireWritable();
    Transaction t(*d->db);
    Statement st(*d->db,
                 "INSERT INTO settings(key, value) VALUES (?1, ?2) "
                 "ON CONFLICT(key) DO UPDATE SET value = excluded.value");
    st.bind(1, key).bind(2, value);
    st.run();
    t.commit();
}

ProjectSummary Project::summary() const
{
    ProjectSummary s;
    s.path = d->path.string();
    s.schemaVersion = d->schemaVersion;
    std::set<std::string> rates;
    for (const UtteranceSummary &u : utterances()) {
        ++s.utterances;
        if (!u.videoPath.empty()) {
            ++s.withVideo;
            rates.insert(u.fps.describe());
        }
        if (u.synthetic)
            ++s.synthetic;
        s.totalDuration += u.duration;
        s.totalFrames += u.frameCount;
        s.phones += u.phoneCount;
        s.words += u.wordCount;
        s.annotatedFrames += u.annotatedFrames;
        s.trackedFrames += u.trackedFrames;
        s.flaggedFrames += u.flaggedFrames;
    }
    s.models = int(d->db->queryInteger("SELECT COUNT(*) FROM models"));
    s.frameRates.assign(rates.begin(), rates.end());
    return s;
}

std::string ProjectSummary::briefReport() const
{
    char dur[64];
    std::snprintf(dur, sizeof dur, "%.1f s", totalDuration);
    std::string r = "Project " + path + " (format " + std::to_string(schemaVersion) + ")\n";
    r += "  " + std::to_string(utterances) + (utterances == 1 ? " utterance, " : " utterances, ") + dur + "\n";
    r += "  " + std::to_string(withVideo) + " with video, " + std::to_string(totalFrames) + " frames";
    if (!frameRates.empty()) {
        r += " at ";
        for (std::size_t i = 0; i < frameRates.size(); ++i)
            r += (i ? ", " : "") + frameRates[i];
    }
    r += "\n  " + std::to_string(words) + " words, " + std::to_string(phones) + " phones\n";
    if (annotatedFrames > 0 || models > 0)
        r += "  " + std::to_string(annotatedFrames) + " annotated frames, " + std::to_string(models) +
             (models == 1 ? " model, " : " models, ") + std::to_string(trackedFrames) + " frames tracked (" +
             std::to_string(flaggedFrames) + " flagged)\n";
    if (synthetic > 0)
        r += "  " + std::to_string(synthetic)
            + " of the utterances are synthetic (made by the sample-corpus generator)\n";
    return r;
}

std::string Project::integrityCheck() const
{
    Statement st(*d->db, "PRAGMA integrity_check");
    std::string out;
    while (st.step()) {
        if (!out.empty())
            out += '\n';
        out += st.text(0);
    }
    Statement fk(*d->db, "PRAGMA foreign_key_check");
    while (fk.step())
        out += "\nforeign key violation in table " + fk.text(0);
    return out;
}

} // namespace dv
