#include "dv/aam/landmarkstore.h"

#include "dv/aam/landmarkscheme.h"
#include "dv/store/corpusstore.h"
#include "dv/store/database.h"
#include "dv/store/project.h"
#include "shapeblob.h"

namespace dv {

using store::Statement;
using store::Transaction;

namespace {

LandmarkAnnotation readAnnotation(const Statement &st, std::int64_t utterance, const Project &p)
{
    LandmarkAnnotation a;
    a.frame = st.integer(0);
    a.scheme = st.text(1);
    const int expected = a.scheme == LandmarkScheme::lipsAndJaw34().name() ? LandmarkScheme::lipsAndJaw34().pointCount() : -1;
    a.points = aam::shapeFromBlob(st.blob(2), expected, p.path().string(),
                                  "the landmarks of utterance " + std::to_string(utterance) + ", frame "
                                      + std::to_string(a.frame));
    a.source = st.text(3);
    return a;
}

} // namespace

const store::ModuleSchema &LandmarkStore::schema()
{
    static const store::ModuleSchema kSchema{"landmarks",
                                             {
                                                 // 1: annotations (project format 2).
                                                 R"sql(
CREATE TABLE landmarks (
    utterance_id INTEGER NOT NULL REFERENCES utterances(id) ON DELETE CASCADE,
    frame        INTEGER NOT NULL,
    scheme       TEXT NOT NULL,
    points       BLOB NOT NULL,           -- little-endian float64 x, y pairs, image pixels
    source       TEXT NOT NULL,           -- manual, ground truth, fitted, imported
    modified     TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%SZ', 'now')),
    PRIMARY KEY (utterance_id, frame)
) WITHOUT ROWID;
)sql",
                                             },
                                             {&CorpusStore::schema()}};
    return kSchema;
}

LandmarkStore::LandmarkStore(Project &project)
    : mProject(&project)
{
    project.ensureSchema(schema());
}

void LandmarkStore::setLandmarks(std::int64_t utterance, const LandmarkAnnotation &a)
{
    setLandmarks(utterance, std::vector<LandmarkAnnotation>{a});
}

void LandmarkStore::setLandmarks(std::int64_t utterance, const std::vector<LandmarkAnnotation> &annotations)
{
    mProject->requireWritable();
    store::Database &db = mProject->database();
    Transaction t(db);
    Statement st(db, "INSERT INTO landmarks(utterance_id, frame, scheme, points, source) VALUES (?1, ?2, ?3, ?4, ?5) "
                     "ON CONFLICT(utterance_id, frame) DO UPDATE SET scheme = excluded.scheme, points = excluded.points, "
                     "source = excluded.source, modified = strftime('%Y-%m-%dT%H:%M:%SZ', 'now')");
    for (const LandmarkAnnotation &a : annotations) {
        const std::string blob = aam::shapeBlob(a.points);
        st.bind(1, utterance).bind(2, a.frame).bind(3, a.scheme).bindBlob(4, blob.data(), blob.size()).bind(5, a.source);
        st.run();
    }
    t.commit();
}

void LandmarkStore::removeLandmarks(std::int64_t utterance, std::int64_t frame)
{
    mProject->requireWritable();
    store::Database &db = mProject->database();
    Transaction t(db);
    Statement st(db, "DELETE FROM landmarks WHERE utterance_id = ?1 AND frame = ?2");
    st.bind(1, utterance).bind(2, frame);
    st.run();
    t.commit();
}

std::vector<LandmarkAnnotation> LandmarkStore::landmarks(std::int64_t utterance) const
{
    std::vector<LandmarkAnnotation> out;
    if (!mProject->hasModule(schema().name))
        return out;
    Statement st(mProject->database(),
                 "SELECT frame, scheme, points, source FROM landmarks WHERE utterance_id = ?1 ORDER BY frame");
    st.bind(1, utterance);
    while (st.step())
        out.push_back(readAnnotation(st, utterance, *mProject));
    return out;
}

std::optional<LandmarkAnnotation> LandmarkStore::landmarks(std::int64_t utterance, std::int64_t frame) const
{
    if (!mProject->hasModule(schema().name))
        return std::nullopt;
    Statement st(mProject->database(),
                 "SELECT frame, scheme, points, source FROM landmarks WHERE utterance_id = ?1 AND frame = ?2");
    st.bind(1, utterance).bind(2, frame);
    if (!st.step())
        return std::nullopt;
    return readAnnotation(st, utterance, *mProject);
}

int LandmarkStore::count() const
{
    if (!mProject->hasModule(schema().name))
        return 0;
    return int(mProject->database().queryInteger("SELECT COUNT(*) FROM landmarks"));
}

std::map<std::int64_t, int> LandmarkStore::countsByUtterance() const
{
    std::map<std::int64_t, int> out;
    if (!mProject->hasModule(schema().name))
        return out;
    Statement st(mProject->database(), "SELECT utterance_id, COUNT(*) FROM landmarks GROUP BY utterance_id");
    while (st.step())
        out[st.integer(0)] = int(st.integer(1));
    return out;
}

} // namespace dv
