#include "dv/store/corpusstore.h"

#include "dv/core/error.h"
#include "dv/core/phoneset.h"
#include "dv/store/database.h"
#include "dv/store/project.h"

#include <cmath>
#include <cstdio>
#include <set>

namespace dv {

using store::Database;
using store::Statement;
using store::Transaction;

namespace {

void writeIntervals(Database &db, std::int64_t tierId, const std::vector<Interval> &intervals, std::size_t from)
{
    Statement iv(db, "INSERT INTO intervals(tier_id, idx, start, \"end\", label) VALUES (?1, ?2, ?3, ?4, ?5)");
    for (std::size_t i = from; i < intervals.size(); ++i) {
        const Interval &x = intervals[i];
        iv.bind(1, tierId).bind(2, std::int64_t(i)).bind(3, x.start).bind(4, x.end).bind(5, x.label);
        iv.run();
    }
}

void writePoints(Database &db, std::int64_t tierId, const std::vector<Point> &points, std::size_t from)
{
    Statement pt(db, "INSERT INTO points(tier_id, idx, time, mark) VALUES (?1, ?2, ?3, ?4)");
    for (std::size_t i = from; i < points.size(); ++i) {
        const Point &x = points[i];
        pt.bind(1, tierId).bind(2, std::int64_t(i)).bind(3, x.time).bind(4, x.mark);
        pt.run();
    }
}

void writeTier(Database &db, std::int64_t utteranceId, int position, const Tier &tier)
{
    Statement ins(db, "INSERT INTO tiers(utterance_id, position, name, kind, xmin, xmax) VALUES (?1, ?2, ?3, ?4, ?5, ?6)");
    ins.bind(1, utteranceId).bind(2, position).bind(3, tier.name).bind(4, tier.isInterval() ? 0 : 1);
    ins.bind(5, tier.xmin).bind(6, tier.xmax);
    ins.run();
    const std::int64_t tierId = db.lastInsertRowId();
    if (tier.isInterval())
        writeIntervals(db, tierId, tier.intervals, 0);
    else
        writePoints(db, tierId, tier.points, 0);
}

void writeTiers(Database &db, std::int64_t utteranceId, const TierSet &tiers)
{
    Statement del(db, "DELETE FROM tiers WHERE utterance_id = ?1");
    del.bind(1, utteranceId);
    del.run();
    for (std::size_t i = 0; i < tiers.tiers.size(); ++i)
        writeTier(db, utteranceId, int(i), tiers.tiers[i]);
}

bool sameInterval(const Interval &a, const Interval &b)
{
    return a.start == b.start && a.end == b.end && a.label == b.label;
}

bool samePoint(const Point &a, const Point &b)
{
    return a.time == b.time && a.mark == b.mark;
}

// Writes `now` over the stored rows `before` of one tier. Rows are keyed by index, so an
// edit that keeps the count (a dragged boundary, a renamed label) updates only the rows
// that differ; one that adds or removes a row renumbers every later row, so those are
// deleted and written again from the first difference on. Either way the commit costs one
// WAL sync under synchronous=FULL; what this saves is the rewriting of the unchanged rows.
template<typename Row, typename Same, typename Update, typename Insert>
void writeRows(Database &db, const char *table, std::int64_t tierId, const std::vector<Row> &before,
               const std::vector<Row> &now, Same same, Update update, Insert insert)
{
    std::size_t first = 0;
    while (first < before.size() && first < now.size() && same(before[first], now[first]))
        ++first;
    if (before.size() == now.size()) {
        for (std::size_t i = first; i < now.size(); ++i)
            if (!same(before[i], now[i]))
                update(i, now[i]);
        return;
    }
    Statement del(db, std::string("DELETE FROM ") + table + " WHERE tier_id = ?1 AND idx >= ?2");
    del.bind(1, tierId).bind(2, std::int64_t(first));
    del.run();
    insert(first);
}

constexpr const char *kSummaryColumns
    = "SELECT u.id, u.name, u.video_path, u.audio_path, u.fps_num, u.fps_den, u.frame_count, u.duration, "
      "u.synthetic, (SELECT COUNT(*) FROM tiers t WHERE t.utterance_id = u.id) FROM utterances u";

UtteranceSummary readSummary(const Statement &st, const Project &p)
{
    UtteranceSummary s;
    s.id = st.integer(0);
    s.name = st.text(1);
    s.videoPath = p.fromStoredPath(st.text(2));
    s.audioPath = p.fromStoredPath(st.text(3));
    s.fps = TimeBase(st.integer(4), st.integer(5));
    if (!s.fps.isValid())
        throw Error(p.path().string(), 0, "utterance \"" + s.name + "\" has no valid frame rate");
    s.frameCount = st.integer(6);
    s.duration = st.real(7);
    s.synthetic = st.integer(8) != 0;
    s.tierCount = int(st.integer(9));
    return s;
}

// Phone and word counts of the utterances in `out` (sorted by id), from the labels of
// `where` ("" for all utterances). Only the first words / phones tier counts, as in TierSet.
void countLabels(Database &db, std::vector<UtteranceSummary> &out, const char *where, std::int64_t id)
{
    Statement labels(db, std::string("SELECT t.utterance_id, t.name, i.label FROM tiers t JOIN intervals i "
                                     "ON i.tier_id = t.id WHERE t.kind = 0")
                             + where + " ORDER BY t.utterance_id, t.position");
    if (*where)
        labels.bind(1, id);
    std::size_t cursor = 0;
    const PhoneSet &ps = PhoneSet::timit();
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
}

} // namespace

const store::ModuleSchema &CorpusStore::schema()
{
    static const store::ModuleSchema kSchema{
        "corpus",
        {
            // 1: utterances and their tiers (project format 1).
            R"sql(
CREATE TABLE utterances (
    id          INTEGER PRIMARY KEY,
    name        TEXT NOT NULL UNIQUE,
    video_path  TEXT NOT NULL DEFAULT '',   -- relative to the project folder when possible
    audio_path  TEXT NOT NULL DEFAULT '',
    label_path  TEXT NOT NULL DEFAULT '',
    fps_num     INTEGER NOT NULL CHECK (fps_num > 0),
    fps_den     INTEGER NOT NULL CHECK (fps_den > 0),
    frame_count INTEGER NOT NULL DEFAULT 0,
    duration    REAL NOT NULL DEFAULT 0,
    width       INTEGER NOT NULL DEFAULT 0,
    height      INTEGER NOT NULL DEFAULT 0,
    transcript  TEXT NOT NULL DEFAULT '',
    synthetic   INTEGER NOT NULL DEFAULT 0,
    imported_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%SZ', 'now'))
);
CREATE TABLE tiers (
    id           INTEGER PRIMARY KEY,
    utterance_id INTEGER NOT NULL REFERENCES utterances(id) ON DELETE CASCADE,
    position     INTEGER NOT NULL,
    name         TEXT NOT NULL,
    kind         INTEGER NOT NULL CHECK (kind IN (0, 1)),  -- 0 intervals, 1 points
    xmin         REAL NOT NULL,
    xmax         REAL NOT NULL,
    UNIQUE (utterance_id, position)
);
CREATE TABLE intervals (
    tier_id INTEGER NOT NULL REFERENCES tiers(id) ON DELETE CASCADE,
    idx     INTEGER NOT NULL,
    start   REAL NOT NULL,
    "end"   REAL NOT NULL,
    label   TEXT NOT NULL,
    PRIMARY KEY (tier_id, idx)
) WITHOUT ROWID;
CREATE TABLE points (
    tier_id INTEGER NOT NULL REFERENCES tiers(id) ON DELETE CASCADE,
    idx     INTEGER NOT NULL,
    time    REAL NOT NULL,
    mark    TEXT NOT NULL,
    PRIMARY KEY (tier_id, idx)
) WITHOUT ROWID;
CREATE INDEX tiers_by_utterance ON tiers(utterance_id);
)sql",
        },
        {}};
    return kSchema;
}

CorpusStore::CorpusStore(Project &project)
    : mProject(&project)
{
    project.ensureSchema(schema());
}

std::vector<UtteranceSummary> CorpusStore::utterances() const
{
    std::vector<UtteranceSummary> out;
    if (!mProject->hasModule(schema().name))
        return out;
    Database &db = mProject->database();
    {
        Statement st(db, std::string(kSummaryColumns) + " ORDER BY u.id");
        while (st.step())
            out.push_back(readSummary(st, *mProject));
    }
    countLabels(db, out, "", 0);
    return out;
}

std::optional<UtteranceSummary> CorpusStore::utteranceSummary(std::int64_t id) const
{
    if (!mProject->hasModule(schema().name))
        return std::nullopt;
    Database &db = mProject->database();
    std::vector<UtteranceSummary> out;
    {
        Statement st(db, std::string(kSummaryColumns) + " WHERE u.id = ?1");
        st.bind(1, id);
        if (!st.step())
            return std::nullopt;
        out.push_back(readSummary(st, *mProject));
    }
    countLabels(db, out, " AND t.utterance_id = ?1", id);
    return out.front();
}

std::optional<std::int64_t> CorpusStore::findUtterance(std::string_view name) const
{
    if (!mProject->hasModule(schema().name))
        return std::nullopt;
    Statement st(mProject->database(), "SELECT id FROM utterances WHERE name = ?1");
    st.bind(1, name);
    if (!st.step())
        return std::nullopt;
    return st.integer(0);
}

namespace {

// A stored value that no DV Studio writes: the project is damaged (or edited by hand), and
// the utterance is refused rather than handed to views and steps that trust it.
[[noreturn]] void damaged(const std::string &file, const std::string &utterance, const std::string &what)
{
    throw Error(file, 0, "utterance \"" + utterance + "\" is damaged: " + what);
}

bool finiteTime(double t)
{
    return std::isfinite(t) && t >= 0;
}

// What every reader and editor relies on: finite times inside [xmin, xmax], intervals in
// order and not overlapping, points in order. Looser than Tier::isValid() on purpose: it
// does not ask for contiguity, which imported tiers meet only within a tolerance, and
// refusing those would lock people out of their own projects.
void checkTier(const std::string &file, const std::string &utterance, const Tier &t)
{
    const std::string name = "tier \"" + t.name + "\" ";
    if (!finiteTime(t.xmin) || !std::isfinite(t.xmax) || t.xmax < t.xmin)
        damaged(file, utterance, name + "has an invalid time range");
    double last = t.xmin;
    for (const Interval &iv : t.intervals) {
        if (!std::isfinite(iv.start) || !std::isfinite(iv.end) || iv.start < last - 1e-9 || iv.end < iv.start
            || iv.end > t.xmax + 1e-9)
            damaged(file, utterance, name + "has an interval out of order or out of range");
        last = iv.end;
    }
    last = t.xmin;
    for (const Point &pt : t.points) {
        if (!std::isfinite(pt.time) || pt.time < last - 1e-9 || pt.time > t.xmax + 1e-9)
            damaged(file, utterance, name + "has a point out of order or out of range");
        last = pt.time;
    }
}

} // namespace

Utterance CorpusStore::loadUtterance(std::int64_t id) const
{
    const std::string file = mProject->path().string();
    if (!mProject->hasModule(schema().name))
        throw Error(file, 0, "has no utterance with id " + std::to_string(id));
    Database &db = mProject->database();
    Utterance u;
    {
        Statement st(db, "SELECT id, name, video_path, audio_path, label_path, fps_num, fps_den, frame_count, "
                         "duration, width, height, transcript, synthetic FROM utterances WHERE id = ?1");
        st.bind(1, id);
        if (!st.step())
            throw Error(file, 0, "has no utterance with id " + std::to_string(id));
        u.id = st.integer(0);
        u.name = st.text(1);
        u.videoPath = mProject->fromStoredPath(st.text(2));
        u.audioPath = mProject->fromStoredPath(st.text(3));
        u.labelPath = mProject->fromStoredPath(st.text(4));
        u.fps = TimeBase(st.integer(5), st.integer(6));
        if (!u.fps.isValid())
            throw Error(file, 0, "utterance \"" + u.name + "\" has no valid frame rate");
        u.frameCount = st.integer(7);
        u.duration = st.real(8);
        u.width = int(st.integer(9));
        u.height = int(st.integer(10));
        u.transcript = st.text(11);
        u.synthetic = st.integer(12) != 0;
        if (u.frameCount < 0 || !finiteTime(u.duration) || u.width < 0 || u.height < 0)
            damaged(file, u.name, "negative or non-finite frame count, duration or frame size");
    }
    Statement tiers(db, "SELECT id, name, kind, xmin, xmax FROM tiers WHERE utterance_id = ?1 ORDER BY position");
    tiers.bind(1, id);
    Statement ivs(db, "SELECT start, \"end\", label FROM intervals WHERE tier_id = ?1 ORDER BY idx");
    Statement pts(db, "SELECT time, mark FROM points WHERE tier_id = ?1 ORDER BY idx");
    bool first = true;
    while (tiers.step()) {
        Tier t;
        const std::int64_t tierId = tiers.integer(0);
        t.name = tiers.text(1);
        const std::int64_t kind = tiers.integer(2);
        if (kind != 0 && kind != 1)
            damaged(file, u.name, "tier \"" + t.name + "\" has unknown kind " + std::to_string(kind));
        t.kind = kind == 0 ? TierKind::Interval : TierKind::Point;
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
        checkTier(file, u.name, t);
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

namespace {

void bindUtterance(Statement &st, const Utterance &u, const Project &p)
{
    st.bind(1, u.name);
    st.bind(2, u.videoPath.empty() ? std::string() : p.toStoredPath(u.videoPath));
    st.bind(3, u.audioPath.empty() ? std::string() : p.toStoredPath(u.audioPath));
    st.bind(4, u.labelPath.empty() ? std::string() : p.toStoredPath(u.labelPath));
    st.bind(5, u.fps.num()).bind(6, u.fps.den()).bind(7, u.frameCount).bind(8, u.duration);
    st.bind(9, u.width).bind(10, u.height).bind(11, u.transcript).bind(12, u.synthetic ? 1 : 0);
}

} // namespace

std::int64_t CorpusStore::addUtterance(const Utterance &u)
{
    mProject->requireWritable();
    const std::string file = mProject->path().string();
    if (u.name.empty())
        throw Error(file, 0, "an utterance needs a name");
    if (!u.fps.isValid())
        throw Error(file, 0, "utterance \"" + u.name + "\" has no valid frame rate");
    Database &db = mProject->database();
    Transaction t(db);
    if (findUtterance(u.name))
        throw Error(file, 0, "already holds an utterance named \"" + u.name + "\"");
    Statement st(db, "INSERT INTO utterances(name, video_path, audio_path, label_path, fps_num, fps_den, "
                     "frame_count, duration, width, height, transcript, synthetic) "
                     "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12)");
    bindUtterance(st, u, *mProject);
    st.run();
    const std::int64_t id = db.lastInsertRowId();
    writeTiers(db, id, u.tiers);
    t.commit();
    return id;
}

void CorpusStore::replaceUtterance(std::int64_t id, const Utterance &u)
{
    mProject->requireWritable();
    Database &db = mProject->database();
    Transaction t(db);
    Statement st(db, "UPDATE utterances SET name = ?1, video_path = ?2, audio_path = ?3, label_path = ?4, "
                     "fps_num = ?5, fps_den = ?6, frame_count = ?7, duration = ?8, width = ?9, height = ?10, "
                     "transcript = ?11, synthetic = ?12 WHERE id = ?13");
    bindUtterance(st, u, *mProject);
    st.bind(13, id);
    st.run();
    if (db.changes() == 0)
        throw Error(mProject->path().string(), 0, "has no utterance with id " + std::to_string(id));
    writeTiers(db, id, u.tiers);
    t.commit();
}

void CorpusStore::removeUtterance(std::int64_t id)
{
    mProject->requireWritable();
    Database &db = mProject->database();
    Transaction t(db);
    Statement st(db, "DELETE FROM utterances WHERE id = ?1");
    st.bind(1, id);
    st.run();
    t.commit();
}

void CorpusStore::setTier(std::int64_t id, int index, const Tier &tier)
{
    mProject->requireWritable();
    Database &db = mProject->database();
    Transaction t(db);
    const std::int64_t count = [&] {
        Statement st(db, "SELECT COUNT(*) FROM tiers WHERE utterance_id = ?1");
        st.bind(1, id);
        st.step();
        return st.integer(0);
    }();
    if (index < 0 || index > count)
        throw Error(mProject->path().string(), 0,
                    "utterance " + std::to_string(id) + " has no tier " + std::to_string(index));
    Statement old(db, "SELECT id, name, kind, xmin, xmax FROM tiers WHERE utterance_id = ?1 AND position = ?2");
    old.bind(1, id).bind(2, index);
    if (!old.step() || (old.integer(2) == 0) != tier.isInterval()) {
        // A new tier, or one whose kind changed: written whole.
        Statement del(db, "DELETE FROM tiers WHERE utterance_id = ?1 AND position = ?2");
        del.bind(1, id).bind(2, index);
        del.run();
        writeTier(db, id, index, tier);
        t.commit();
        return;
    }
    const std::int64_t tierId = old.integer(0);
    if (old.text(1) != tier.name || old.real(3) != tier.xmin || old.real(4) != tier.xmax) {
        Statement up(db, "UPDATE tiers SET name = ?2, xmin = ?3, xmax = ?4 WHERE id = ?1");
        up.bind(1, tierId).bind(2, tier.name).bind(3, tier.xmin).bind(4, tier.xmax);
        up.run();
    }
    if (tier.isInterval()) {
        std::vector<Interval> before;
        Statement ivs(db, "SELECT start, \"end\", label FROM intervals WHERE tier_id = ?1 ORDER BY idx");
        ivs.bind(1, tierId);
        while (ivs.step())
            before.push_back({ivs.real(0), ivs.real(1), ivs.text(2)});
        Statement up(db, "UPDATE intervals SET start = ?3, \"end\" = ?4, label = ?5 WHERE tier_id = ?1 AND idx = ?2");
        writeRows(
            db, "intervals", tierId, before, tier.intervals, sameInterval,
            [&](std::size_t i, const Interval &x) {
                up.bind(1, tierId).bind(2, std::int64_t(i)).bind(3, x.start).bind(4, x.end).bind(5, x.label);
                up.run();
            },
            [&](std::size_t from) { writeIntervals(db, tierId, tier.intervals, from); });
    } else {
        std::vector<Point> before;
        Statement pts(db, "SELECT time, mark FROM points WHERE tier_id = ?1 ORDER BY idx");
        pts.bind(1, tierId);
        while (pts.step())
            before.push_back({pts.real(0), pts.text(1)});
        Statement up(db, "UPDATE points SET time = ?3, mark = ?4 WHERE tier_id = ?1 AND idx = ?2");
        writeRows(
            db, "points", tierId, before, tier.points, samePoint,
            [&](std::size_t i, const Point &x) {
                up.bind(1, tierId).bind(2, std::int64_t(i)).bind(3, x.time).bind(4, x.mark);
                up.run();
            },
            [&](std::size_t from) { writePoints(db, tierId, tier.points, from); });
    }
    t.commit();
}

void CorpusStore::setTiers(std::int64_t id, const TierSet &tiers)
{
    mProject->requireWritable();
    Database &db = mProject->database();
    Transaction t(db);
    writeTiers(db, id, tiers);
    t.commit();
}

CorpusSummary CorpusStore::summary() const
{
    CorpusSummary s;
    s.path = mProject->path().string();
    s.schemaVersion = mProject->schemaVersion();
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
    }
    s.frameRates.assign(rates.begin(), rates.end());
    return s;
}

std::string CorpusSummary::briefReport() const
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
    if (synthetic > 0)
        r += "  " + std::to_string(synthetic)
            + " of the utterances are synthetic (made by the sample-corpus generator)\n";
    return r;
}

} // namespace dv
