#include "schema.h"

#include "dv/store/database.h"

#include <string>

namespace dv::store {

// The project file's own format. Versions 1 and 2 (until December 2026) held every table
// in one schema (1: utterances, tiers, settings; 2: also landmarks, models, tracks).
// Version 3 keeps only the settings and the `modules` registry here; each module's store
// creates and migrates its own tables (Project::ensureSchema). Upgrading a version 1 or 2
// file keeps its tables as they are and records them as version 1 of their modules,
// which is exactly what those modules' first migrations create.
int currentSchemaVersion()
{
    return 3;
}

void migrate(Database &db, int fromVersion)
{
    if (fromVersion == 0)
        db.exec(R"sql(
CREATE TABLE settings (
    key   TEXT PRIMARY KEY,
    value TEXT NOT NULL
);
)sql");
    if (fromVersion < 3) {
        db.exec(R"sql(
CREATE TABLE modules (
    name    TEXT PRIMARY KEY,
    version INTEGER NOT NULL CHECK (version > 0)
);
)sql");
        // Tables of versions 1 and 2, by the module that owns them now.
        static constexpr std::pair<const char *, const char *> kLegacy[] = {
            {"corpus", "utterances"}, {"models", "models"}, {"landmarks", "landmarks"}, {"tracks", "tracks"}};
        for (const auto &[module, table] : kLegacy) {
            if (fromVersion > 0 && db.hasTable(table))
                db.exec(std::string("INSERT INTO modules(name, version) VALUES ('") + module + "', 1)");
        }
    }
    db.exec("PRAGMA application_id = " + std::to_string(kApplicationId));
    db.exec("PRAGMA user_version = " + std::to_string(currentSchemaVersion()));
}

} // namespace dv::store
