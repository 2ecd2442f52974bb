#pragma once
// A DV Studio project: one SQLite file (.dvproj) in WAL mode that references media by
// path relative to itself.
//
// The Project owns the connection, the writer lock, transactions, the project's own
// settings and the registry of module schemas. It holds no module's tables: each module
// has a store that owns its tables, migrations and blob codecs (CorpusStore for
// utterances and tiers, ModelStore for models, LandmarkStore and TrackStore in the aam module,
// and later gestures, visemes, rigs and curves), built on the Project:
//
//     dv::CorpusStore corpus(*project);
//     for (const UtteranceSummary &u : corpus.utterances()) ...
//
// Every write is one transaction, so a crash at any moment loses at most the write in
// flight. Only one process may have a project open for writing: opening it read-write
// takes an exclusive advisory lock on the file for the lifetime of the Project, and a
// second writer is refused with a dv::Error that says who holds it. Readers never block.
//
// Errors come back as dv::Error naming the project file. The connection is serialised, so
// a Project may be read from several threads at once (the studio's views while a
// background job tracks); writes must come from one thread at a time, and a transaction
// belongs to the thread that began it (the studio refuses edits while a job writes).

#include "dv/store/moduleschema.h"

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace dv {

namespace store {
class Database;
}

enum class OpenMode { ReadOnly, ReadWrite };

class Project
{
public:
    // Creates a new project file. Refuses to overwrite an existing file.
    static std::unique_ptr<Project> create(const std::filesystem::path &path);
    // Opens an existing project. Older formats are migrated (read-write only) inside one
    // transaction; a file that fails to open or migrate is left untouched.
    static std::unique_ptr<Project> open(const std::filesystem::path &path, OpenMode mode = OpenMode::ReadWrite);

    ~Project();
    Project(const Project &) = delete;
    Project &operator=(const Project &) = delete;

    const std::filesystem::path &path() const;
    std::filesystem::path folder() const;
    bool isReadOnly() const;
    // The project file's own format (the connection, settings and module registry);
    // 3 since modules keep their own versions.
    int schemaVersion() const;
    static int currentSchemaVersion();

    // ---- for module stores
    store::Database &database() const;
    // Brings `schema` (and what it depends on) to its newest version, creating its tables
    // the first time, in one transaction. Cheap after the first call. Read-only projects
    // are never changed: an older version is refused ("open it for writing once"), and a
    // module the file does not have yet reads as empty (hasModule() is false). A version
    // newer than `schema` is refused: a newer DV Studio wrote it.
    void ensureSchema(const store::ModuleSchema &schema);
    // True when the file holds the module's tables (after ensureSchema, on a writable
    // project, always).
    bool hasModule(std::string_view name) const;
    // Every module the file holds, with its version.
    std::map<std::string, int> modules() const;
    // Throws the "open read-only" error when the project is read-only.
    void requireWritable() const;

    // ---- settings (key/value, for the project's own preferences)
    std::optional<std::string> setting(std::string_view key) const;
    void setSetting(std::string_view key, std::string_view value);

    // "ok", or what SQLite's integrity and foreign-key checks found.
    std::string integrityCheck() const;

    // Paths as stored: relative to the project folder (portable when the folder moves),
    // absolute otherwise. fromStoredPath() makes them absolute again.
    std::string toStoredPath(const std::string &absolutePath) const;
    std::string fromStoredPath(const std::string &storedPath) const;

private:
    struct Impl;
    explicit Project(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> d;
};

} // namespace dv
