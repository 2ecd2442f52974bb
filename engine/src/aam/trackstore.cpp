#include "dv/aam/trackstore.h"

#include "dv/store/corpusstore.h"
#include "dv/store/database.h"
#include "dv/store/modelstore.h"
#include "dv/store/project.h"
#include "shapeblob.h"

namespace dv {

using store::Statement;
using store::Transaction;

const store::ModuleSchema &TrackStore::schema()
{
    static const store::ModuleSchema kSchema{"tracks",
                                             {
                                                 // 1: tracks (project format 2).
                                                 R"sql(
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
)sql",
                                             },
                                             {&CorpusStore::schema(), &ModelStore::schema()}};
    return kSchema;
}

TrackStore::TrackStore(Project &project)
    : mProject(&project)
{
    project.ensureSchema(schema());
}

void TrackStore::setTrack(std::int64_t utterance, std::int64_t model, const std::vector<StoredTrackFrame> &frames)
{
    mProject->requireWritable();
    store::Database &db = mProject->database();
    Transaction t(db);
    Statement del(db, "DELETE FROM tracks WHERE utterance_id = ?1 AND model_id = ?2");
    del.bind(1, utterance).bind(2, model);
    del.run();
    Statement st(db, "INSERT INTO tracks(utterance_id, model_id, frame, points, params, residual, flags) "
                     "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)");
    for (const StoredTrackFrame &f : frames) {
        const std::string pts = aam::shapeBlob(f.points), params = aam::doublesBlob(f.params);
        st.bind(1, utterance).bind(2, model).bind(3, f.frame).bindBlob(4, pts.data(), pts.size());
        st.bindBlob(5, params.data(), params.size()).bind(6, f.residual);
        st.bind(7, (f.flagged ? 1 : 0) | (f.reinitialised ? 2 : 0) | (f.annotated ? 4 : 0));
        st.run();
    }
    t.commit();
}

std::vector<StoredTrackFrame> TrackStore::track(std::int64_t utterance, std::int64_t model) const
{
    std::vector<StoredTrackFrame> out;
    if (!mProject->hasModule(schema().name))
        return out;
    Statement st(mProject->database(), "SELECT frame, points, params, residual, flags FROM tracks "
                                       "WHERE utterance_id = ?1 AND model_id = ?2 ORDER BY frame");
    st.bind(1, utterance).bind(2, model);
    const std::string file = mProject->path().string();
    while (st.step()) {
        const int flags = int(st.integer(4));
        const std::string what = "the track of utterance " + std::to_string(utterance) + ", frame "
            + std::to_string(st.integer(0));
        out.push_back({st.integer(0), aam::shapeFromBlob(st.blob(1), -1, file, what),
                       aam::doublesFromBlob(st.blob(2), file, what), st.real(3), (flags & 1) != 0, (flags & 2) != 0,
                       (flags & 4) != 0});
        // Every frame of a track has the same shape and parameter sizes.
        if (out.size() > 1
            && (out.back().points.size() != out.front().points.size()
                || out.back().params.size() != out.front().params.size()))
            throw Error(file, 0, what + " are damaged (sizes differ from the track's first frame)");
    }
    return out;
}

std::map<std::int64_t, TrackCounts> TrackStore::countsByUtterance(std::int64_t model) const
{
    std::map<std::int64_t, TrackCounts> out;
    if (!mProject->hasModule(schema().name))
        return out;
    Statement st(mProject->database(), "SELECT utterance_id, COUNT(*), SUM(flags & 1) FROM tracks "
                                       "WHERE model_id = ?1 GROUP BY utterance_id");
    st.bind(1, model);
    while (st.step())
        out[st.integer(0)] = {int(st.integer(1)), int(st.integer(2))};
    return out;
}

} // namespace dv
