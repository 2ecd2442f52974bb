#include "dv/visemes/visemestore.h"

#include "dv/core/error.h"
#include "dv/store/database.h"
#include "dv/store/modelstore.h"
#include "dv/store/project.h"

#include <algorithm>
#include <cmath>

namespace dv {

using store::Statement;
using store::Transaction;

const store::ModuleSchema &VisemeStore::schema()
{
    static const store::ModuleSchema kSchema{"visemes",
                                             {
                                                 // 1: viseme model versions.
                                                 R"sql(
CREATE TABLE viseme_models (
    id             INTEGER PRIMARY KEY,
    gesture_run    INTEGER NOT NULL,
    track_model_id INTEGER NOT NULL REFERENCES models(id) ON DELETE CASCADE,
    visemes        INTEGER NOT NULL,
    method         TEXT NOT NULL,
    settings       TEXT NOT NULL,
    summary        TEXT NOT NULL,
    data           BLOB NOT NULL,          -- VisemeModel::serialise()
    is_current     INTEGER NOT NULL DEFAULT 0,
    created        TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%SZ', 'now'))
);
CREATE UNIQUE INDEX viseme_models_one_current ON viseme_models(is_current) WHERE is_current = 1;
)sql",
                                                 // 2: sweeps over k, for the knee plot.
                                                 R"sql(
CREATE TABLE viseme_sweeps (
    id             INTEGER PRIMARY KEY,
    gesture_run    INTEGER NOT NULL,
    track_model_id INTEGER NOT NULL REFERENCES models(id) ON DELETE CASCADE,
    method         TEXT NOT NULL,
    first_k        INTEGER NOT NULL,
    last_k         INTEGER NOT NULL,
    step_k         INTEGER NOT NULL,
    knee_k         INTEGER NOT NULL,
    dm_knee        INTEGER,                -- NULL: Dm has no knee
    dn_knee        INTEGER,
    gestures       INTEGER NOT NULL,
    dim            INTEGER NOT NULL,
    settings       TEXT NOT NULL,
    created        TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%SZ', 'now'))
);
CREATE TABLE viseme_sweep_points (
    sweep_id         INTEGER NOT NULL REFERENCES viseme_sweeps(id) ON DELETE CASCADE,
    k                INTEGER NOT NULL,
    dm               REAL NOT NULL,
    dn               REAL NOT NULL,
    dm_scaled        REAL NOT NULL,
    dn_scaled        REAL NOT NULL,
    dn_full_searches INTEGER NOT NULL,
    edge_cut         INTEGER NOT NULL,
    seconds          REAL NOT NULL,
    PRIMARY KEY (sweep_id, k)
);
)sql",
                                             },
                                             {&ModelStore::schema()}};
    return kSchema;
}

VisemeStore::VisemeStore(Project &project)
    : mProject(&project)
{
    project.ensureSchema(schema());
}

std::int64_t VisemeStore::addVersion(const StoredVisemeVersion &v, const visemes::VisemeModel &model, bool makeCurrent)
{
    mProject->requireWritable();
    const std::string data = model.serialise();
    store::Database &db = mProject->database();
    Transaction t(db);
    const bool first = db.queryInteger("SELECT COUNT(*) FROM viseme_models WHERE is_current = 1") == 0;
    if (makeCurrent)
        db.exec("UPDATE viseme_models SET is_current = 0 WHERE is_current = 1");
    Statement st(db,
                 "INSERT INTO viseme_models(gesture_run, track_model_id, visemes, method, settings, summary, data, "
                 "is_current) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)");
    st.bind(1, v.gestureRun).bind(2, v.trackModel).bind(3, v.visemes).bind(4, v.method).bind(5, v.settings);
    st.bind(6, v.summary).bindBlob(7, data.data(), data.size()).bind(8, (makeCurrent || first) ? 1 : 0);
    st.run();
    const std::int64_t id = db.lastInsertRowId();
    t.commit();
    return id;
}

namespace {

constexpr const char *kColumns = "SELECT id, gesture_run, track_model_id, visemes, method, settings, summary, "
                                 "is_current, created FROM viseme_models ";

StoredVisemeVersion versionFrom(const Statement &st)
{
    return {st.integer(0), st.integer(1), st.integer(2),      int(st.integer(3)), st.text(4),
            st.text(5),    st.text(6),    st.integer(7) == 1, st.text(8)};
}

} // namespace

std::vector<StoredVisemeVersion> VisemeStore::versions() const
{
    std::vector<StoredVisemeVersion> out;
    if (!mProject->hasModule(schema().name))
        return out;
    Statement st(mProject->database(), std::string(kColumns) + "ORDER BY id");
    while (st.step())
        out.push_back(versionFrom(st));
    return out;
}

std::optional<StoredVisemeVersion> VisemeStore::current() const
{
    if (!mProject->hasModule(schema().name))
        return std::nullopt;
    Statement st(mProject->database(), std::string(kColumns) + "WHERE is_current = 1");
    if (!st.step())
        return std::nullopt;
    return versionFrom(st);
}

void VisemeStore::clearCurrent()
{
    mProject->requireWritable();
    mProject->database().exec("UPDATE viseme_models SET is_current = 0 WHERE is_current = 1");
}

void VisemeStore::setCurrent(std::int64_t id)
{
    mProject->requireWritable();
    store::Database &db = mProject->database();
    Transaction t(db);
    db.exec("UPDATE viseme_models SET is_current = 0 WHERE is_current = 1");
    Statement st(db, "UPDATE viseme_models SET is_current = 1 WHERE id = ?1");
    st.bind(1, id);
    st.run();
    if (db.changes() != 1)
        throw Error(mProject->path().string(), 0, "there is no viseme model version " + std::to_string(id));
    t.commit();
}

visemes::VisemeModel VisemeStore::load(std::int64_t id) const
{
    const std::string file = mProject->path().string();
    if (!mProject->hasModule(schema().name))
        throw Error(file, 0, "there is no viseme model version " + std::to_string(id));
    Statement st(mProject->database(), "SELECT data FROM viseme_models WHERE id = ?1");
    st.bind(1, id);
    if (!st.step())
        throw Error(file, 0, "there is no viseme model version " + std::to_string(id));
    try {
        return visemes::VisemeModel::deserialise(st.blob(0));
    } catch (const Error &e) {
        throw Error(file, 0, "viseme model version " + std::to_string(id) + " cannot be used: " + e.what());
    }
}

void VisemeStore::replaceModel(std::int64_t id, const visemes::VisemeModel &model)
{
    mProject->requireWritable();
    const std::string data = model.serialise();
    store::Database &db = mProject->database();
    Transaction t(db);
    Statement st(db, "UPDATE viseme_models SET data = ?2, summary = ?3 WHERE id = ?1");
    st.bind(1, id).bindBlob(2, data.data(), data.size()).bind(3, model.briefReport());
    st.run();
    if (db.changes() != 1)
        throw Error(mProject->path().string(), 0, "there is no viseme model version " + std::to_string(id));
    t.commit();
}

void VisemeStore::removeVersion(std::int64_t id)
{
    mProject->requireWritable();
    store::Database &db = mProject->database();
    Transaction t(db);
    Statement st(db, "DELETE FROM viseme_models WHERE id = ?1");
    st.bind(1, id);
    st.run();
    t.commit();
}

std::int64_t VisemeStore::addSweep(const StoredSweep &sweep)
{
    mProject->requireWritable();
    for (std::size_t i = 1; i < sweep.points.size(); ++i)
        if (sweep.points[i].k <= sweep.points[i - 1].k)
            throw Error(mProject->path().string(), 0, "a sweep's points must be in ascending k");
    store::Database &db = mProject->database();
    Transaction t(db);
    Statement st(db,
                 "INSERT INTO viseme_sweeps(gesture_run, track_model_id, method, first_k, last_k, step_k, knee_k, "
                 "dm_knee, dn_knee, gestures, dim, settings) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, "
                 "?12)");
    st.bind(1, sweep.gestureRun).bind(2, sweep.trackModel).bind(3, sweep.method).bind(4, sweep.first);
    st.bind(5, sweep.last).bind(6, sweep.step).bind(7, sweep.kneeK);
    if (sweep.dmKnee)
        st.bind(8, *sweep.dmKnee);
    else
        st.bindNull(8);
    if (sweep.dnKnee)
        st.bind(9, *sweep.dnKnee);
    else
        st.bindNull(9);
    st.bind(10, sweep.gestures).bind(11, sweep.dim).bind(12, sweep.settings);
    st.run();
    const std::int64_t id = db.lastInsertRowId();
    Statement pt(db,
                 "INSERT INTO viseme_sweep_points(sweep_id, k, dm, dn, dm_scaled, dn_scaled, dn_full_searches, "
                 "edge_cut, seconds) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9)");
    for (const visemes::SweepPoint &p : sweep.points) {
        pt.reset();
        pt.bind(1, id).bind(2, p.k).bind(3, p.dm).bind(4, p.dn).bind(5, p.dmScaled).bind(6, p.dnScaled);
        pt.bind(7, std::int64_t(p.dnFullSearches)).bind(8, p.edgeCut).bind(9, p.seconds);
        pt.run();
    }
    t.commit();
    return id;
}

namespace {

constexpr const char *kSweepColumns = "SELECT id, gesture_run, track_model_id, method, first_k, last_k, step_k, "
                                      "knee_k, dm_knee, dn_knee, gestures, dim, settings, created FROM viseme_sweeps ";

StoredSweep sweepFrom(const Statement &st)
{
    StoredSweep s;
    s.id = st.integer(0);
    s.gestureRun = st.integer(1);
    s.trackModel = st.integer(2);
    s.method = st.text(3);
    s.first = int(st.integer(4));
    s.last = int(st.integer(5));
    s.step = int(st.integer(6));
    s.kneeK = int(st.integer(7));
    if (!st.isNull(8))
        s.dmKnee = int(st.integer(8));
    if (!st.isNull(9))
        s.dnKnee = int(st.integer(9));
    s.gestures = st.integer(10);
    s.dim = st.integer(11);
    s.settings = st.text(12);
    s.created = st.text(13);
    return s;
}

// The sweep's points, checked: a hand-edited or damaged table must not reach a plot as
// NaN or as a curve that goes back in k.
void loadPoints(const Project &project, store::Database &db, StoredSweep &s)
{
    Statement st(db,
                 "SELECT k, dm, dn, dm_scaled, dn_scaled, dn_full_searches, edge_cut, seconds "
                 "FROM viseme_sweep_points WHERE sweep_id = ?1 ORDER BY k");
    st.bind(1, s.id);
    while (st.step()) {
        visemes::SweepPoint p;
        const std::int64_t k = st.integer(0);
        p.dm = st.real(1);
        p.dn = st.real(2);
        p.dmScaled = st.real(3);
        p.dnScaled = st.real(4);
        p.dnFullSearches = std::size_t(std::max<std::int64_t>(0, st.integer(5)));
        p.edgeCut = st.integer(6);
        p.seconds = st.real(7);
        const bool finite
            = std::isfinite(p.dm) && std::isfinite(p.dn) && std::isfinite(p.dmScaled) && std::isfinite(p.dnScaled);
        if (k < 1 || k > 0x7fffffff || !finite || st.isNull(1) || st.isNull(2) || st.isNull(3) || st.isNull(4))
            throw Error(project.path().string(), 0,
                        "sweep " + std::to_string(s.id) + " cannot be used: a stored point is impossible");
        p.k = int(k);
        s.points.push_back(p);
    }
}

} // namespace

std::vector<StoredSweep> VisemeStore::sweeps() const
{
    std::vector<StoredSweep> out;
    if (!mProject->hasModule(schema().name))
        return out;
    store::Database &db = mProject->database();
    {
        Statement st(db, std::string(kSweepColumns) + "ORDER BY id");
        while (st.step())
            out.push_back(sweepFrom(st));
    }
    for (StoredSweep &s : out)
        loadPoints(*mProject, db, s);
    return out;
}

std::optional<StoredSweep> VisemeStore::latestSweep(std::int64_t gestureRun) const
{
    if (!mProject->hasModule(schema().name))
        return std::nullopt;
    store::Database &db = mProject->database();
    std::optional<StoredSweep> s;
    {
        Statement st(db, std::string(kSweepColumns) + "WHERE ?1 = 0 OR gesture_run = ?1 ORDER BY id DESC LIMIT 1");
        st.bind(1, gestureRun);
        if (st.step())
            s = sweepFrom(st);
    }
    if (s)
        loadPoints(*mProject, db, *s);
    return s;
}

} // namespace dv
