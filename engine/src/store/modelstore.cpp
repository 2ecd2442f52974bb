#include "dv/store/modelstore.h"

#include "dv/core/error.h"
#include "dv/store/database.h"
#include "dv/store/project.h"

namespace dv {

using store::Statement;
using store::Transaction;

const store::ModuleSchema &ModelStore::schema()
{
    static const store::ModuleSchema kSchema{"models",
                                             {
                                                 // 1: models (project format 2).
                                                 R"sql(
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
)sql",
                                             },
                                             {}};
    return kSchema;
}

ModelStore::ModelStore(Project &project)
    : mProject(&project)
{
    project.ensureSchema(schema());
}

std::int64_t ModelStore::addModel(const StoredModel &m, std::string_view data)
{
    mProject->requireWritable();
    store::Database &db = mProject->database();
    Transaction t(db);
    Statement st(db, "INSERT INTO models(name, kind, scheme, settings, summary, data) VALUES (?1, ?2, ?3, ?4, ?5, ?6)");
    st.bind(1, m.name).bind(2, m.kind).bind(3, m.scheme).bind(4, m.settings).bind(5, m.summary);
    st.bindBlob(6, data.data(), data.size());
    st.run();
    const std::int64_t id = db.lastInsertRowId();
    t.commit();
    return id;
}

std::vector<StoredModel> ModelStore::models(std::string_view kind) const
{
    std::vector<StoredModel> out;
    if (!mProject->hasModule(schema().name))
        return out;
    Statement st(mProject->database(), "SELECT id, name, kind, scheme, settings, summary, created FROM models "
                                       "WHERE ?1 = '' OR kind = ?1 ORDER BY id");
    st.bind(1, kind);
    while (st.step())
        out.push_back({st.integer(0), st.text(1), st.text(2), st.text(3), st.text(4), st.text(5), st.text(6)});
    return out;
}

std::optional<StoredModel> ModelStore::newestModel(std::string_view kind) const
{
    const auto all = models(kind);
    if (all.empty())
        return std::nullopt;
    return all.back();
}

std::string ModelStore::modelData(std::int64_t id) const
{
    if (mProject->hasModule(schema().name)) {
        Statement st(mProject->database(), "SELECT data FROM models WHERE id = ?1");
        st.bind(1, id);
        if (st.step())
            return st.blob(0);
    }
    throw Error(mProject->path().string(), 0, "has no model with id " + std::to_string(id));
}

void ModelStore::removeModel(std::int64_t id)
{
    mProject->requireWritable();
    store::Database &db = mProject->database();
    Transaction t(db);
    Statement st(db, "DELETE FROM models WHERE id = ?1");
    st.bind(1, id);
    st.run();
    t.commit();
}

int ModelStore::count(std::string_view kind) const
{
    if (!mProject->hasModule(schema().name))
        return 0;
    Statement st(mProject->database(), "SELECT COUNT(*) FROM models WHERE ?1 = '' OR kind = ?1");
    st.bind(1, kind);
    st.step();
    return int(st.integer(0));
}

} // namespace dv
