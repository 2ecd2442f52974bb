#pragma once
// The project file's own schema (settings and the module registry) and its migrations.
//
// The schema version lives in PRAGMA user_version; PRAGMA application_id marks the file as
// a DV Studio project. Migration i takes the schema from version i to i+1 and runs inside
// the caller's transaction, so a failed migration leaves the file as it was.

namespace dv::store {

class Database;

// 'DVSP' in ASCII.
inline constexpr int kApplicationId = 0x44565350;

int currentSchemaVersion();

// Brings a database at `fromVersion` (0 = empty) to currentSchemaVersion().
void migrate(Database &db, int fromVersion);

} // namespace dv::store
