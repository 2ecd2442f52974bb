#include "dv/gestures/gesturestore.h"

#include "dv/core/error.h"
#include "dv/store/corpusstore.h"
#include "dv/store/database.h"
#include "dv/store/modelstore.h"
#include "dv/store/project.h"

#include <cmath>
#include <cstring>

namespace dv {

using store::Statement;
using store::Transaction;

const store::ModuleSchema &GestureStore::schema()
{
    static const store::ModuleSchema kSchema{"gestures",
                                             {
                                                 // 1: discovery runs and their gestures.
                                                 R"sql(
CREATE TABLE gesture_runs (
    id             INTEGER PRIMARY KEY,
    track_model_id INTEGER NOT NULL REFERENCES models(id) ON DELETE CASCADE,
    ubm_model_id   INTEGER REFERENCES models(id) ON DELETE SET NULL,  -- kind "hmm"
    settings       TEXT NOT NULL,
    created        TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%SZ', 'now'))
);
CREATE TABLE gestures (
    run_id        INTEGER NOT NULL REFERENCES gesture_runs(id) ON DELETE CASCADE,
    utterance_id  INTEGER NOT NULL REFERENCES utterances(id) ON DELETE CASCADE,
    idx           INTEGER NOT NULL,       -- 0-based, in time order
    start_frame   INTEGER NOT NULL,       -- first frame
    end_frame     INTEGER NOT NULL,       -- one past the last frame
    has_flagged   INTEGER NOT NULL,       -- 1: some frame was flagged and interpolated
    super_feature BLOB,                   -- float64 × dim, NULL until computed
    PRIMARY KEY (run_id, utterance_id, idx)
) WITHOUT ROWID;
CREATE INDEX gestures_by_utterance ON gestures(utterance_id);
)sql",
                                             },
                                             {&CorpusStore::schema(), &ModelStore::schema()}};
    return kSchema;
}

GestureStore::GestureStore(Project &project)
    : mProject(&project)
{
    project.ensureSchema(schema());
}

std::int64_t GestureStore::addRun(std::int64_t trackModel, std::string_view settings)
{
    mProject->requireWritable();
    store::Database &db = mProject->database();
    Transaction t(db);
    Statement st(db, "INSERT INTO gesture_runs(track_model_id, settings) VALUES (?1, ?2)");
    st.bind(1, trackModel).bind(2, settings);
    st.run();
    const std::int64_t id = db.lastInsertRowId();
    t.commit();
    return id;
}

namespace {

StoredGestureRun runFrom(const Statement &st)
{
    StoredGestureRun r;
    r.id = st.integer(0);
    r.trackModel = st.integer(1);
    if (!st.isNull(2))
        r.ubmModel = st.integer(2);
    r.settings = st.text(3);
    r.created = st.text(4);
    return r;
}

constexpr const char *kRunColumns = "SELECT id, track_model_id, ubm_model_id, settings, created FROM gesture_runs ";

} // namespace

std::vector<StoredGestureRun> GestureStore::runs() const
{
    std::vector<StoredGestureRun> out;
    if (!mProject->hasModule(schema().name))
        return out;
    Statement st(mProject->database(), std::string(kRunColumns) + "ORDER BY id");
    while (st.step())
        out.push_back(runFrom(st));
    return out;
}

std::optional<StoredGestureRun> GestureStore::run(std::int64_t id) const
{
    if (!mProject->hasModule(schema().name))
        return std::nullopt;
    Statement st(mProject->database(), std::string(kRunColumns) + "WHERE id = ?1");
    st.bind(1, id);
    if (!st.step())
        return std::nullopt;
    return runFrom(st);
}

std::optional<StoredGestureRun> GestureStore::newestRun() const
{
    if (!mProject->hasModule(schema().name))
        return std::nullopt;
    Statement st(mProject->database(), std::string(kRunColumns) + "ORDER BY id DESC LIMIT 1");
    if (!st.step())
        return std::nullopt;
    return runFrom(st);
}

void GestureStore::removeRun(std::int64_t id)
{
    mProject->requireWritable();
    store::Database &db = mProject->database();
    Transaction t(db);
    Statement st(db, "DELETE FROM gesture_runs WHERE id = ?1");
    st.bind(1, id);
    st.run();
    t.commit();
}

void GestureStore::setGestures(std::int64_t run, std::int64_t utterance, const std::vector<gestures::Gesture> &gs)
{
    mProject->requireWritable();
    int expectedStart = 0;
    for (std::size_t i = 0; i < gs.size(); ++i) {
        if (gs[i].start != expectedStart || gs[i].end <= gs[i].start)
            throw Error(mProject->path().string(), 0,
                        "gesture " + std::to_string(i) + " of utterance " + std::to_string(utterance)
                            + " does not continue the gestures before it (frames " + std::to_string(gs[i].start) + ".."
                            + std::to_string(gs[i].end) + ")");
        expectedStart = gs[i].end;
    }
    store::Database &db = mProject->database();
    Transaction t(db);
    Statement del(db, "DELETE FROM gestures WHERE run_id = ?1 AND utterance_id = ?2");
    del.bind(1, run).bind(2, utterance);
    del.run();
    Statement st(db,
                 "INSERT INTO gestures(run_id, utterance_id, idx, start_frame, end_frame, has_flagged) "
                 "VALUES (?1, ?2, ?3, ?4, ?5, ?6)");
    for (std::size_t i = 0; i < gs.size(); ++i) {
        st.bind(1, run).bind(2, utterance).bind(3, std::int64_t(i)).bind(4, gs[i].start).bind(5, gs[i].end);
        st.bind(6, gs[i].hasFlagged ? 1 : 0);
        st.run();
    }
    t.commit();
}

namespace {

// Reads rows (utterance_id, idx, start_frame, end_frame, has_flagged) ordered by utterance
// and idx, checking each continues the one before it.
std::map<std::int64_t, std::vector<gestures::Gesture>> readGestures(Statement &st, std::int64_t run,
                                                                    const std::string &file)
{
    std::map<std::int64_t, std::vector<gestures::Gesture>> out;
    while (st.step()) {
        const std::int64_t utterance = st.integer(0), idx = st.integer(1), start = st.integer(2), end = st.integer(3),
                           flagged = st.integer(4);
        std::vector<gestures::Gesture> &list = out[utterance];
        const std::string what = "gesture " + std::to_string(idx) + " of utterance " + std::to_string(utterance)
            + " (discovery run " + std::to_string(run) + ")";
        const std::int64_t expectedStart = list.empty() ? 0 : list.back().end;
        if (idx != std::int64_t(list.size()))
            throw Error(file, 0, what + " is damaged (gesture " + std::to_string(list.size()) + " is missing)");
        if (start != expectedStart || end <= start || end > std::int64_t(1) << 31)
            throw Error(file, 0,
                        what + " is damaged (frames " + std::to_string(start) + ".." + std::to_string(end)
                            + ", expected a non-empty span from frame " + std::to_string(expectedStart) + ")");
        if (flagged != 0 && flagged != 1)
            throw Error(file, 0, what + " is damaged (its flag is " + std::to_string(flagged) + ", not 0 or 1)");
        list.push_back({int(start), int(end), flagged == 1});
    }
    return out;
}

} // namespace

std::vector<gestures::Gesture> GestureStore::gestures(std::int64_t run, std::int64_t utterance) const
{
    if (!mProject->hasModule(schema().name))
        return {};
    Statement st(mProject->database(),
                 "SELECT utterance_id, idx, start_frame, end_frame, has_flagged FROM gestures "
                 "WHERE run_id = ?1 AND utterance_id = ?2 ORDER BY idx");
    st.bind(1, run).bind(2, utterance);
    auto all = readGestures(st, run, mProject->path().string());
    return all.empty() ? std::vector<gestures::Gesture>{} : std::move(all.begin()->second);
}

std::map<std::int64_t, std::vector<gestures::Gesture>> GestureStore::allGestures(std::int64_t run) const
{
    if (!mProject->hasModule(schema().name))
        return {};
    Statement st(mProject->database(),
                 "SELECT utterance_id, idx, start_frame, end_frame, has_flagged FROM gestures "
                 "WHERE run_id = ?1 ORDER BY utterance_id, idx");
    st.bind(1, run);
    return readGestures(st, run, mProject->path().string());
}

std::int64_t GestureStore::gestureCount(std::int64_t run) const
{
    if (!mProject->hasModule(schema().name))
        return 0;
    Statement st(mProject->database(), "SELECT COUNT(*) FROM gestures WHERE run_id = ?1");
    st.bind(1, run);
    st.step();
    return st.integer(0);
}

void GestureStore::setSuperFeatures(std::int64_t run, std::int64_t ubmModel, const std::vector<GestureRef> &refs,
                                    const std::vector<double> &values, int dim)
{
    mProject->requireWritable();
    const std::string file = mProject->path().string();
    if (dim < 1 || values.size() != refs.size() * std::size_t(dim))
        throw Error(file, 0,
                    "super-features of discovery run " + std::to_string(run) + ": " + std::to_string(values.size())
                        + " values for " + std::to_string(refs.size()) + " gestures of dimension "
                        + std::to_string(dim));
    store::Database &db = mProject->database();
    Transaction t(db);
    Statement clear(db, "UPDATE gestures SET super_feature = NULL WHERE run_id = ?1");
    clear.bind(1, run);
    clear.run();
    Statement up(db, "UPDATE gesture_runs SET ubm_model_id = ?2 WHERE id = ?1");
    up.bind(1, run).bind(2, ubmModel);
    up.run();
    if (db.changes() != 1)
        throw Error(file, 0, "there is no discovery run " + std::to_string(run));
    Statement st(db, "UPDATE gestures SET super_feature = ?4 WHERE run_id = ?1 AND utterance_id = ?2 AND idx = ?3");
    std::string blob(std::size_t(dim) * 8, '\0');
    for (std::size_t i = 0; i < refs.size(); ++i) {
        std::memcpy(blob.data(), values.data() + i * std::size_t(dim), blob.size());
        st.bind(1, run).bind(2, refs[i].utterance).bind(3, refs[i].index).bindBlob(4, blob.data(), blob.size());
        st.run();
        if (db.changes() != 1)
            throw Error(file, 0,
                        "discovery run " + std::to_string(run) + " has no gesture " + std::to_string(refs[i].index)
                            + " of utterance " + std::to_string(refs[i].utterance));
    }
    t.commit();
}

std::optional<StoredSuperFeatures> GestureStore::superFeatures(std::int64_t run) const
{
    const auto r = this->run(run);
    if (!r || !r->ubmModel)
        return std::nullopt;
    StoredSuperFeatures out;
    out.ubmModel = *r->ubmModel;
    const std::string file = mProject->path().string();
    Statement st(mProject->database(),
                 "SELECT utterance_id, idx, super_feature FROM gestures WHERE run_id = ?1 "
                 "ORDER BY utterance_id, idx");
    st.bind(1, run);
    while (st.step()) {
        const GestureRef ref{st.integer(0), int(st.integer(1))};
        const std::string what = "the super-feature of gesture " + std::to_string(ref.index) + " of utterance "
            + std::to_string(ref.utterance) + " (discovery run " + std::to_string(run) + ")";
        if (st.isNull(2))
            throw Error(file, 0, what + " is missing");
        const std::string b = st.blob(2);
        if (b.empty() || b.size() % 8 != 0 || (out.dim != 0 && b.size() != std::size_t(out.dim) * 8))
            throw Error(file, 0,
                        what + " is damaged (" + std::to_string(b.size()) + " bytes"
                            + (out.dim ? ", expected " + std::to_string(out.dim * 8) : std::string()) + ")");
        out.dim = int(b.size() / 8);
        const std::size_t at = out.values.size();
        out.values.resize(at + std::size_t(out.dim));
        std::memcpy(out.values.data() + at, b.data(), b.size());
        for (std::size_t i = at; i < out.values.size(); ++i)
            if (!std::isfinite(out.values[i]))
                throw Error(file, 0, what + " is damaged (a value is not a finite number)");
        out.gestures.push_back(ref);
    }
    return out;
}

} // namespace dv
