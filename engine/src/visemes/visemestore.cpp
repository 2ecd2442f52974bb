#include "dv/visemes/visemestore.h"

#include "dv/core/error.h"
#include "dv/store/database.h"
#include "dv/store/modelstore.h"
#include "dv/store/project.h"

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

} // namespace dv
