#include "dv/store/project.h"

#include "dv/core/error.h"
#include "dv/store/database.h"
#include "schema.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <map>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

namespace dv {

using store::Database;
using store::Statement;
using store::Transaction;

namespace {

// An exclusive flock() on the project file itself. flock and SQLite's POSIX (fcntl)
// locks are independent on Linux, so this does not disturb SQLite; the descriptor stays
// open until after the database is closed, as SQLite requires of any descriptor on its file.
class WriterLock
{
public:
    explicit WriterLock(const std::filesystem::path &path)
    {
        mFd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
        if (mFd < 0)
            throw Error(path.string(), 0, std::string("cannot be opened: ") + std::strerror(errno));
        if (::flock(mFd, LOCK_EX | LOCK_NB) != 0) {
            const int err = errno;
            ::close(mFd);
            mFd = -1;
            if (err == EWOULDBLOCK)
                mBusy = true;
            else
                throw Error(path.string(), 0, std::string("cannot be locked for writing: ") + std::strerror(err));
        }
    }
    ~WriterLock()
    {
        if (mFd >= 0)
            ::close(mFd);
    }
    WriterLock(const WriterLock &) = delete;
    WriterLock &operator=(const WriterLock &) = delete;
    bool busy() const { return mBusy; }

private:
    int mFd = -1;
    bool mBusy = false;
};

std::string programName()
{
    char buf[256] = {};
    FILE *f = std::fopen("/proc/self/comm", "r");
    if (f) {
        if (std::fgets(buf, sizeof buf, f)) {
            std::size_t n = std::strlen(buf);
            if (n && buf[n - 1] == '\n')
                buf[n - 1] = 0;
        }
        std::fclose(f);
    }
    return buf[0] ? buf : "a DV Studio program";
}

std::string hostName()
{
    char buf[256] = {};
    if (::gethostname(buf, sizeof buf - 1) != 0)
        return {};
    return buf;
}

} // namespace

struct Project::Impl
{
    std::filesystem::path path;
    bool readOnly = false;
    std::unique_ptr<WriterLock> lock; // declared before db: destroyed after it
    std::unique_ptr<Database> db;
    int schemaVersion = 0;
    std::map<std::string, int, std::less<>> modules; // as in the `modules` table

    void loadModules()
    {
        modules.clear();
        Statement st(*db, "SELECT name, version FROM modules");
        while (st.step())
            modules[st.text(0)] = int(st.integer(1));
    }

    void requireWritable() const
    {
        if (readOnly)
            throw Error(path.string(), 0, "is open read-only; open it for writing to change it");
    }

    void configure()
    {
        db->exec("PRAGMA foreign_keys = ON");
        if (!readOnly) {
            // WAL: readers never block the writer; FULL: a commit survives power loss too.
            const auto mode = db->queryText("PRAGMA journal_mode = WAL");
            if (!mode || *mode != "wal")
                throw Error(path.string(), 0, "cannot switch the project to write-ahead logging");
            db->exec("PRAGMA synchronous = FULL");
        }
    }

    void recordWriter()
    {
        Transaction t(*db);
        Statement st(*db,
                     "INSERT INTO settings(key, value) VALUES ('writer', ?1) "
                     "ON CONFLICT(key) DO UPDATE SET value = excluded.value");
        st.bind(1, programName() + " (pid " + std::to_string(::getpid()) + " on " + hostName() + ")");
        st.run();
        t.commit();
    }

};

Project::Project(std::unique_ptr<Impl> impl)
    : d(std::move(impl))
{ }

Project::~Project() = default;

std::unique_ptr<Project> Project::create(const std::filesystem::path &path)
{
    std::error_code ec;
    const std::filesystem::path abs = std::filesystem::absolute(path, ec);
    if (std::filesystem::exists(abs, ec))
        throw Error(abs.string(), 0, "already exists; choose another name or remove it first");
    if (!abs.parent_path().empty() && !std::filesystem::is_directory(abs.parent_path(), ec))
        throw Error(abs.string(), 0, "cannot be created: the folder " + abs.parent_path().string() + " does not exist");
    {
        Database db(abs.string(), Database::Mode::Create);
        db.exec("PRAGMA journal_mode = WAL");
        Transaction t(db);
        store::migrate(db, 0);
        t.commit();
    }
    return open(abs, OpenMode::ReadWrite);
}

std::unique_ptr<Project> Project::open(const std::filesystem::path &path, OpenMode mode)
{
    std::error_code ec;
    const std::filesystem::path abs = std::filesystem::absolute(path, ec);
    if (!std::filesystem::exists(abs, ec))
        throw Error(abs.string(), 0, "no such project file");
    if (std::filesystem::is_directory(abs, ec))
        throw Error(abs.string(), 0, "is a folder, not a project file");

    auto impl = std::make_unique<Impl>();
    impl->path = abs;
    impl->readOnly = mode == OpenMode::ReadOnly;
    if (!impl->readOnly) {
        impl->lock = std::make_unique<WriterLock>(abs);
        if (impl->lock->busy()) {
            std::string who = "another process";
            try {
                Database peek(abs.string(), Database::Mode::ReadOnly);
                if (auto w = peek.queryText("SELECT value FROM settings WHERE key = 'writer'"))
                    who = *w;
            } catch (const Error &) {
                // The holder's identity is a courtesy; the refusal stands without it.
            }
            throw Error(abs.string(), 0,
                        "is already open for writing in " + who + "; close it there, or open it read-only");
        }
    }
    impl->db = std::make_unique<Database>(abs.string(),
                                          impl->readOnly ? Database::Mode::ReadOnly : Database::Mode::ReadWrite);
    Database &db = *impl->db;

    std::int64_t appId = 0;
    try {
        appId = db.queryInteger("PRAGMA application_id");
    } catch (const Error &) {
        throw Error(abs.string(), 0, "is not a DV Studio project (not an SQLite database)");
    }
    if (appId != store::kApplicationId)
        throw Error(abs.string(), 0, "is not a DV Studio project (an SQLite database of some other program)");
    const int version = int(db.queryInteger("PRAGMA user_version"));
    if (version > store::currentSchemaVersion())
        throw Error(abs.string(), 0,
                    "was written by a newer DV Studio (project format " + std::to_string(version)
                        + "; this version reads up to " + std::to_string(store::currentSchemaVersion())
                        + "); update DV Studio to open it");
    impl->configure();
    if (version < store::currentSchemaVersion()) {
        if (impl->readOnly)
            throw Error(abs.string(), 0,
                        "uses the older project format " + std::to_string(version)
                            + " and must be upgraded; open it for writing once to upgrade it");
        Transaction t(db);
        store::migrate(db, version);
        t.commit();
    }
    impl->schemaVersion = store::currentSchemaVersion();
    impl->loadModules();
    if (!impl->readOnly)
        impl->recordWriter();
    return std::unique_ptr<Project>(new Project(std::move(impl)));
}

const std::filesystem::path &Project::path() const
{
    return d->path;
}

std::filesystem::path Project::folder() const
{
    return d->path.parent_path();
}

bool Project::isReadOnly() const
{
    return d->readOnly;
}

int Project::schemaVersion() const
{
    return d->schemaVersion;
}

int Project::currentSchemaVersion()
{
    return store::currentSchemaVersion();
}

std::string Project::toStoredPath(const std::string &absolutePath) const
{
    if (absolutePath.empty())
        return {};
    std::error_code ec;
    const std::filesystem::path p = std::filesystem::absolute(absolutePath, ec).lexically_normal();
    const std::filesystem::path rel = p.lexically_relative(folder());
    if (rel.empty())
        return p.string();
    return rel.generic_string();
}

std::string Project::fromStoredPath(const std::string &storedPath) const
{
    if (storedPath.empty())
        return {};
    const std::filesystem::path p(storedPath);
    if (p.is_absolute())
        return p.string();
    return (folder() / p).lexically_normal().string();
}

store::Database &Project::database() const
{
    return *d->db;
}

void Project::requireWritable() const
{
    d->requireWritable();
}

bool Project::hasModule(std::string_view name) const
{
    return d->modules.find(name) != d->modules.end();
}

std::map<std::string, int> Project::modules() const
{
    return {d->modules.begin(), d->modules.end()};
}

void Project::ensureSchema(const store::ModuleSchema &schema)
{
    for (const store::ModuleSchema *dep : schema.dependsOn)
        ensureSchema(*dep);
    const std::string name(schema.name);
    const auto it = d->modules.find(name);
    const int have = it == d->modules.end() ? 0 : it->second;
    if (have == schema.version())
        return;
    if (have > schema.version())
        throw Error(d->path.string(), 0,
                    "was written by a newer DV Studio (its " + name + " format is " + std::to_string(have)
                        + "; this version reads up to " + std::to_string(schema.version())
                        + "); update DV Studio to open it");
    if (d->readOnly) {
        if (have == 0)
            return; // nothing of this module yet: its store reads as empty
        throw Error(d->path.string(), 0,
                    "uses the older " + name + " format " + std::to_string(have)
                        + " and must be upgraded; open it for writing once to upgrade it");
    }
    Transaction t(*d->db);
    for (int v = have; v < schema.version(); ++v)
        d->db->exec(schema.migrations[std::size_t(v)]);
    Statement st(*d->db, "INSERT INTO modules(name, version) VALUES (?1, ?2) "
                         "ON CONFLICT(name) DO UPDATE SET version = excluded.version");
    st.bind(1, name).bind(2, schema.version());
    st.run();
    t.commit();
    d->modules[name] = schema.version();
}

std::optional<std::string> Project::setting(std::string_view key) const
{
    Statement st(*d->db, "SELECT value FROM settings WHERE key = ?1");
    st.bind(1, key);
    if (!st.step())
        return std::nullopt;
    return st.text(0);
}

void Project::setSetting(std::string_view key, std::string_view value)
{
    d->requireWritable();
    Transaction t(*d->db);
    Statement st(*d->db,
                 "INSERT INTO settings(key, value) VALUES (?1, ?2) "
                 "ON CONFLICT(key) DO UPDATE SET value = excluded.value");
    st.bind(1, key).bind(2, value);
    st.run();
    t.commit();
}

std::string Project::integrityCheck() const
{
    Statement st(*d->db, "PRAGMA integrity_check");
    std::string out;
    while (st.step()) {
        if (!out.empty())
            out += '\n';
        out += st.text(0);
    }
    Statement fk(*d->db, "PRAGMA foreign_key_check");
    while (fk.step())
        out += "\nforeign key violation in table " + fk.text(0);
    return out;
}

} // namespace dv
