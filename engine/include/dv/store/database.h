#pragma once
// A thin RAII layer over SQLite's C API, for the module stores (corpus, models,
// landmarks, tracks, and later gestures, visemes, rigs and curves) that keep their tables
// in the project file. Every failure becomes a dv::Error that names the project file.
// SQLite's own header stays inside the store module.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

struct sqlite3;
struct sqlite3_stmt;

namespace dv::store {

class Database;

class Statement
{
public:
    Statement(Database &db, std::string_view sql);
    ~Statement();
    Statement(const Statement &) = delete;
    Statement &operator=(const Statement &) = delete;

    Statement &bind(int index, std::int64_t value);
    Statement &bind(int index, int value) { return bind(index, std::int64_t(value)); }
    Statement &bind(int index, double value);
    Statement &bind(int index, std::string_view value);
    Statement &bind(int index, const char *value) { return bind(index, std::string_view(value)); }
    Statement &bind(int index, const std::string &value) { return bind(index, std::string_view(value)); }
    Statement &bindNull(int index);
    Statement &bindBlob(int index, const void *data, std::size_t size);

    // Runs to the next row: true when a row is available, false when done.
    bool step();
    // Runs a statement that returns no rows.
    void run();
    void reset();

    std::int64_t integer(int column) const;
    double real(int column) const;
    std::string text(int column) const;
    bool isNull(int column) const;
    std::string blob(int column) const;

private:
    Database &mDb;
    sqlite3_stmt *mStmt = nullptr;
};

class Database
{
public:
    enum class Mode { ReadOnly, ReadWrite, Create };

    Database(const std::string &path, Mode mode);
    ~Database();
    Database(const Database &) = delete;
    Database &operator=(const Database &) = delete;

    void exec(std::string_view sql);
    std::int64_t lastInsertRowId() const;
    // Rows changed by the last INSERT, UPDATE or DELETE.
    int changes() const;
    // True when a table (or view) of that name exists in the main schema.
    bool hasTable(std::string_view name);
    sqlite3 *handle() const { return mDb; }
    const std::string &path() const { return mPath; }

    // A single integer from a query like "PRAGMA user_version".
    std::int64_t queryInteger(std::string_view sql);
    std::optional<std::string> queryText(std::string_view sql);

    [[noreturn]] void fail(const std::string &what) const;

private:
    sqlite3 *mDb = nullptr;
    std::string mPath;
};

// BEGIN IMMEDIATE ... COMMIT; rolls back when destroyed without commit(). Inside another
// transaction it is a SAVEPOINT instead, so that stores can call each other: the inner
// part rolls back alone, and nothing is durable until the outermost commit.
class Transaction
{
public:
    explicit Transaction(Database &db);
    ~Transaction();
    Transaction(const Transaction &) = delete;
    Transaction &operator=(const Transaction &) = delete;
    void commit();

private:
    Database &mDb;
    bool mNested = false;
    bool mDone = false;
};

} // namespace dv::store
