#include "schema.h"

#include "sqlite.h"

#include <array>
#include <string>

namespace dv::store {

namespace {

// Each entry is one migration; never edit a released one, append a new one.
constexpr std::array<const char *, 2> kMigrations{
    // 0 -> 1: utterances, their tiers, project settings.
    R"sql(
CREATE TABLE settings (
    key   TEXT PRIMARY KEY,
    value TEXT NOT NULL
);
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
    // 1 -> 2: landmark annotations, appearance models, tracks (§4.1).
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
)sql",
};

} // namespace

int currentSchemaVersion()
{
    return int(kMigrations.size());
}

void migrate(Database &db, int fromVersion)
{
    for (int v = fromVersion; v < currentSchemaVersion(); ++v)
        db.exec(kMigrations[std::size_t(v)]);
    db.exec("PRAGMA application_id = " + std::to_string(kApplicationId));
    db.exec("PRAGMA user_version = " + std::to_string(currentSchemaVersion()));
}

} // namespace dv::store
