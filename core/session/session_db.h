#pragma once

#include "core/session/session_store.h"

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <utility>

// A thin, engine-neutral face of the embedded SQL database a session file is. Only
// session_db.cpp sees the engine; every failure is a SessionError naming the file.
namespace starbench::session_db {

// What kind of failure the engine reported, for the callers that explain it further.
enum class FailureKind { NotADatabase, Corrupt, Busy, Other };

// A failure of the engine: the message names the file, what was being done and the
// engine's own words (`detail`).
class DatabaseError : public SessionError {
public:
    DatabaseError(const std::string &message, FailureKind kind, std::string detail)
        : SessionError(message), kind_(kind), detail_(std::move(detail))
    {
    }
    FailureKind kind() const { return kind_; }
    const std::string &detail() const { return detail_; }

private:
    FailureKind kind_;
    std::string detail_;
};

// The storage class of a value as the database holds it.
enum class ValueType { Null, Integer, Real, Text, Blob };

// One prepared statement. Parameters are 1-based, result columns 0-based. Each use
// starts with reset(); step() resets the statement itself when it fails.
class Statement {
public:
    Statement();
    ~Statement();
    Statement(Statement &&) noexcept;
    Statement &operator=(Statement &&) noexcept;

    void reset();
    void bindNull(int index);
    void bindInteger(int index, std::int64_t value);
    void bindReal(int index, double value); // NaN is stored as NULL
    void bindText(int index, std::string_view text);
    // Not copied: `text` must stay valid until the statement is run or reset (a value of
    // tens of megabytes, held once by the caller).
    void bindTextInPlace(int index, std::string_view text);
    void bindBlob(int index, const void *data, std::size_t size);

    bool step(); // true while a result row is available
    void run();  // step() to completion of a statement that returns no rows, then reset()

    int columnCount() const;
    ValueType columnType(int column) const;
    std::int64_t integer(int column) const;
    double real(int column) const; // NULL reads as NaN
    std::string text(int column) const;
    // The same text (UTF-8) in place: valid until the next step() or reset().
    std::string_view textView(int column) const;
    // Valid until the next step() or reset().
    std::span<const std::byte> blob(int column) const;
    // One value of the current row as the database holds it, read with one call for its
    // storage class and one for its content (a row encoder reads millions of them).
    struct Value {
        ValueType type = ValueType::Null;
        std::int64_t integer = 0;  // Integer
        double real = 0.0;         // Real
        std::string_view bytes;    // Text (UTF-8) and Blob, valid until the next step() or reset()
    };
    Value value(int column) const;

private:
    friend class Database;
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

constexpr int kDefaultLockWait_ms = 5000;

// One connection to a database file.
class Database {
public:
    enum class Access { ReadOnly, ReadWrite };

    // Opens an existing file (never creates one).
    Database(const std::string &path, Access access);
    ~Database();
    Database(Database &&) noexcept;
    Database &operator=(Database &&) noexcept;

    const std::string &path() const;
    // `what` says what the statement was for, in the error message.
    void exec(std::string_view sql, std::string_view what);
    Statement prepare(std::string_view sql) const;
    // The first column of the first row (0 or empty when there is no row).
    std::int64_t queryInteger(std::string_view sql) const;
    std::string queryText(std::string_view sql) const;
    // One text or blob value read straight into the string (SQLite's incremental I/O), so a
    // large value (a plan of tens of megabytes) is held once, not once by the engine and
    // once by the caller as a query would.
    std::string readValue(const char *table, const char *column, std::int64_t rowid) const;
    // The text encoding of the file: "UTF-8", "UTF-16le" or "UTF-16be".
    std::string textEncoding() const;
    std::int64_t lastInsertId() const;
    // How long to wait for another connection's lock before reporting the file busy.
    void setLockWait_ms(int wait_ms);
    // Once `cancelled` is set (from any thread), every statement of this connection stops
    // within a few thousand engine steps and fails ("interrupted"). `cancelled` must
    // outlive the connection.
    void stopWhen(const std::atomic<bool> &cancelled);
    bool inTransaction() const;

private:
    friend class ValueReader;
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// One text or blob value of a row, read in pieces (SQLite's incremental I/O): a value of
// tens of megabytes is never held whole, by the engine or by the caller. Text is read as
// the file stores it, which is UTF-8 when textEncoding() says so. Valid while the
// database and its current transaction last.
class ValueReader {
public:
    ValueReader(const Database &db, const char *table, const char *column, std::int64_t rowid);
    ~ValueReader();
    ValueReader(const ValueReader &) = delete;
    ValueReader &operator=(const ValueReader &) = delete;

    std::size_t size() const;
    // `out.size()` bytes from `offset`, which must lie within size().
    void read(std::size_t offset, std::span<char> out);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// A write transaction (taken at once, so that a second writer waits instead of failing
// half-way); rolled back unless commit() returned.
class Transaction {
public:
    explicit Transaction(Database &db);
    ~Transaction();
    Transaction(const Transaction &) = delete;
    Transaction &operator=(const Transaction &) = delete;
    void commit();

private:
    Database &db_;
    bool open_ = true;
};

// A read transaction: every query inside sees the same state of the file.
class ReadSnapshot {
public:
    explicit ReadSnapshot(const Database &db);
    ~ReadSnapshot();
    ReadSnapshot(const ReadSnapshot &) = delete;
    ReadSnapshot &operator=(const ReadSnapshot &) = delete;

private:
    const Database &db_;
    bool owns_ = false;
};

} // namespace starbench::session_db
