#include "core/session/session_db.h"

#include "core/session/session_store.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <limits>
#include <sqlite3.h>

namespace starbench::session_db {
namespace {

FailureKind kindOf(int rc)
{
    switch (rc & 0xff) {
    case SQLITE_NOTADB:
        return FailureKind::NotADatabase;
    case SQLITE_CORRUPT:
        return FailureKind::Corrupt;
    case SQLITE_BUSY:
    case SQLITE_LOCKED:
        return FailureKind::Busy;
    default:
        return FailureKind::Other;
    }
}

[[noreturn]] void throwError(const std::string &path, std::string_view what, int rc, std::string detail)
{
    // The message first: the arguments of one call are evaluated in no fixed order, and a
    // detail moved into the last one before the first was built left it empty.
    std::string message = "session '" + path + "': " + std::string(what) + ": " + detail;
    throw DatabaseError(message, kindOf(rc), std::move(detail));
}

// The engine's words for a failure, and the operating system's when a system call failed
// beneath it (a full disk, a file that may not be written): never an empty text.
// `call_errno` is errno as the failing call left it (reset before the call): SQLite keeps
// the system error of a failed statement (sqlite3_system_errno) but not of a failed COMMIT.
std::string engineDetail(sqlite3 *db, int rc, int call_errno, const char *message = nullptr)
{
    std::string detail = message != nullptr ? message : "";
    if (detail.empty() && db != nullptr)
        detail = sqlite3_errmsg(db);
    if (detail.empty() || detail == "not an error")
        detail = sqlite3_errstr(rc);
    int os_error = db != nullptr ? sqlite3_system_errno(db) : 0;
    if (os_error == 0)
        os_error = call_errno;
    if (os_error != 0 && ((rc & 0xff) == SQLITE_IOERR || (rc & 0xff) == SQLITE_FULL ||
                          (rc & 0xff) == SQLITE_CANTOPEN || (rc & 0xff) == SQLITE_READONLY))
        detail += std::string(" (") + std::strerror(os_error) + ")";
    return detail;
}

int errorCode(sqlite3 *db, int rc)
{
    return db != nullptr ? sqlite3_extended_errcode(db) : rc;
}

std::string sqlPrefix(sqlite3_stmt *stmt)
{
    const char *sql = stmt != nullptr ? sqlite3_sql(stmt) : nullptr;
    std::string text = sql != nullptr ? sql : "";
    constexpr std::size_t kShown = 48;
    return text.size() > kShown ? text.substr(0, kShown) + "..." : text;
}

} // namespace

struct Statement::Impl {
    sqlite3_stmt *stmt = nullptr;
    const std::string *path = nullptr; // owned by the Database, which outlives its statements

    ~Impl() { sqlite3_finalize(stmt); }

    void check(int rc, std::string_view what) const
    {
        if (rc != SQLITE_OK)
            throwError(*path, std::string(what) + " of '" + sqlPrefix(stmt) + "'", rc,
                       engineDetail(sqlite3_db_handle(stmt), rc, 0));
    }
};

Statement::Statement() = default;
Statement::~Statement() = default;
Statement::Statement(Statement &&) noexcept = default;
Statement &Statement::operator=(Statement &&) noexcept = default;

void Statement::reset()
{
    // The error of a failed step was reported by step(); reset only rearms the statement.
    sqlite3_reset(impl_->stmt);
}

void Statement::bindNull(int index)
{
    impl_->check(sqlite3_bind_null(impl_->stmt, index), "binding");
}

void Statement::bindInteger(int index, std::int64_t value)
{
    impl_->check(sqlite3_bind_int64(impl_->stmt, index, value), "binding");
}

void Statement::bindReal(int index, double value)
{
    if (std::isnan(value))
        bindNull(index);
    else
        impl_->check(sqlite3_bind_double(impl_->stmt, index, value), "binding");
}

void Statement::bindText(int index, std::string_view text)
{
    impl_->check(
        sqlite3_bind_text64(impl_->stmt, index, text.data(), text.size(), SQLITE_TRANSIENT, SQLITE_UTF8),
        "binding");
}

void Statement::bindTextInPlace(int index, std::string_view text)
{
    impl_->check(sqlite3_bind_text64(impl_->stmt, index, text.empty() ? "" : text.data(), text.size(), SQLITE_STATIC,
                                     SQLITE_UTF8),
                 "binding");
}

void Statement::bindBlob(int index, const void *data, std::size_t size)
{
    impl_->check(sqlite3_bind_blob64(impl_->stmt, index, size == 0 ? "" : data, size, SQLITE_TRANSIENT),
                 "binding");
}

bool Statement::step()
{
    errno = 0;
    const int rc = sqlite3_step(impl_->stmt);
    const int call_errno = errno;
    if (rc == SQLITE_ROW)
        return true;
    if (rc == SQLITE_DONE)
        return false;
    sqlite3 *db = sqlite3_db_handle(impl_->stmt);
    std::string detail = engineDetail(db, errorCode(db, rc), call_errno);
    const std::string prefix = sqlPrefix(impl_->stmt);
    sqlite3_reset(impl_->stmt);
    throwError(*impl_->path, "running '" + prefix + "'", rc, std::move(detail));
}

void Statement::run()
{
    while (step()) {
    }
    reset();
}

int Statement::columnCount() const
{
    return sqlite3_column_count(impl_->stmt);
}

ValueType Statement::columnType(int column) const
{
    switch (sqlite3_column_type(impl_->stmt, column)) {
    case SQLITE_INTEGER:
        return ValueType::Integer;
    case SQLITE_FLOAT:
        return ValueType::Real;
    case SQLITE_TEXT:
        return ValueType::Text;
    case SQLITE_BLOB:
        return ValueType::Blob;
    default:
        return ValueType::Null;
    }
}

std::int64_t Statement::integer(int column) const
{
    return sqlite3_column_int64(impl_->stmt, column);
}

double Statement::real(int column) const
{
    if (sqlite3_column_type(impl_->stmt, column) == SQLITE_NULL)
        return std::numeric_limits<double>::quiet_NaN();
    return sqlite3_column_double(impl_->stmt, column);
}

std::string Statement::text(int column) const
{
    const auto *bytes = reinterpret_cast<const char *>(sqlite3_column_text(impl_->stmt, column));
    const int size = sqlite3_column_bytes(impl_->stmt, column);
    return bytes != nullptr ? std::string(bytes, static_cast<std::size_t>(size)) : std::string();
}

std::string_view Statement::textView(int column) const
{
    const auto *bytes = reinterpret_cast<const char *>(sqlite3_column_text(impl_->stmt, column));
    const int size = sqlite3_column_bytes(impl_->stmt, column);
    return bytes != nullptr ? std::string_view(bytes, static_cast<std::size_t>(size)) : std::string_view();
}

std::span<const std::byte> Statement::blob(int column) const
{
    const auto *bytes = static_cast<const std::byte *>(sqlite3_column_blob(impl_->stmt, column));
    const int size = sqlite3_column_bytes(impl_->stmt, column);
    if (bytes == nullptr)
        return {};
    return {bytes, static_cast<std::size_t>(size)};
}

Statement::Value Statement::value(int column) const
{
    sqlite3_value *v = sqlite3_column_value(impl_->stmt, column);
    Value out;
    switch (sqlite3_value_type(v)) {
    case SQLITE_INTEGER:
        out.type = ValueType::Integer;
        out.integer = sqlite3_value_int64(v);
        break;
    case SQLITE_FLOAT:
        out.type = ValueType::Real;
        out.real = sqlite3_value_double(v);
        break;
    case SQLITE_TEXT: {
        out.type = ValueType::Text;
        const auto *text = reinterpret_cast<const char *>(sqlite3_value_text(v));
        const int size = sqlite3_value_bytes(v);
        if (text != nullptr)
            out.bytes = std::string_view(text, static_cast<std::size_t>(size));
        break;
    }
    case SQLITE_BLOB: {
        out.type = ValueType::Blob;
        const auto *bytes = static_cast<const char *>(sqlite3_value_blob(v));
        const int size = sqlite3_value_bytes(v);
        if (bytes != nullptr)
            out.bytes = std::string_view(bytes, static_cast<std::size_t>(size));
        break;
    }
    default:
        break;
    }
    return out;
}

struct Database::Impl {
    sqlite3 *db = nullptr;
    std::string path;

    ~Impl() { sqlite3_close_v2(db); }
};

Database::Database(const std::string &path, Access access) : impl_(std::make_unique<Impl>())
{
    impl_->path = path;
    // No SQLITE_OPEN_CREATE: creating the file is the storage's decision (it refuses to
    // overwrite). No URI parsing: a path is a path.
    const int flags = (access == Access::ReadOnly ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE) |
                      SQLITE_OPEN_NOMUTEX | SQLITE_OPEN_EXRESCODE;
    errno = 0;
    const int rc = sqlite3_open_v2(path.c_str(), &impl_->db, flags, nullptr);
    const int call_errno = errno;
    if (rc != SQLITE_OK) {
        std::string detail = engineDetail(impl_->db, errorCode(impl_->db, rc), call_errno);
        throwError(path, "cannot open the file", rc, std::move(detail));
    }
    sqlite3_busy_timeout(impl_->db, kDefaultLockWait_ms);
}

Database::~Database() = default;
Database::Database(Database &&) noexcept = default;
Database &Database::operator=(Database &&) noexcept = default;

const std::string &Database::path() const
{
    return impl_->path;
}

void Database::exec(std::string_view sql, std::string_view what)
{
    char *message = nullptr;
    const std::string text(sql);
    errno = 0;
    const int rc = sqlite3_exec(impl_->db, text.c_str(), nullptr, nullptr, &message);
    const int call_errno = errno;
    if (rc != SQLITE_OK) {
        const int code = errorCode(impl_->db, rc);
        std::string detail = engineDetail(impl_->db, code, call_errno, message);
        sqlite3_free(message);
        throwError(impl_->path, what, code, std::move(detail));
    }
}

Statement Database::prepare(std::string_view sql) const
{
    Statement statement;
    statement.impl_ = std::make_unique<Statement::Impl>();
    statement.impl_->path = &impl_->path;
    const int rc = sqlite3_prepare_v3(impl_->db, sql.data(), static_cast<int>(sql.size()),
                                      SQLITE_PREPARE_PERSISTENT, &statement.impl_->stmt, nullptr);
    if (rc != SQLITE_OK)
        throwError(impl_->path, "preparing '" + std::string(sql.substr(0, 48)) + "'",
                   errorCode(impl_->db, rc), engineDetail(impl_->db, errorCode(impl_->db, rc), 0));
    return statement;
}

std::int64_t Database::queryInteger(std::string_view sql) const
{
    Statement statement = prepare(sql);
    return statement.step() ? statement.integer(0) : 0;
}

std::string Database::queryText(std::string_view sql) const
{
    Statement statement = prepare(sql);
    return statement.step() ? statement.text(0) : std::string();
}

struct ValueReader::Impl {
    sqlite3_blob *blob = nullptr;
    sqlite3 *db = nullptr;
    const std::string *path = nullptr;
    std::string what;

    ~Impl() { sqlite3_blob_close(blob); }

    [[noreturn]] void fail(int rc) const
    {
        const int code = errorCode(db, rc);
        throwError(*path, what, code, engineDetail(db, code, 0));
    }
};

ValueReader::ValueReader(const Database &db, const char *table, const char *column, std::int64_t rowid)
    : impl_(std::make_unique<Impl>())
{
    impl_->path = &db.impl_->path;
    impl_->db = db.impl_->db;
    impl_->what = std::string("reading ") + table + "." + column + " of row " + std::to_string(rowid);
    const int rc = sqlite3_blob_open(db.impl_->db, "main", table, column, rowid, 0, &impl_->blob);
    if (rc != SQLITE_OK)
        impl_->fail(rc);
}

ValueReader::~ValueReader() = default;

std::size_t ValueReader::size() const
{
    return static_cast<std::size_t>(sqlite3_blob_bytes(impl_->blob));
}

void ValueReader::read(std::size_t offset, std::span<char> out)
{
    if (out.empty())
        return;
    const int rc = sqlite3_blob_read(impl_->blob, out.data(), static_cast<int>(out.size()), static_cast<int>(offset));
    if (rc != SQLITE_OK)
        impl_->fail(rc);
}

std::string Database::readValue(const char *table, const char *column, std::int64_t rowid) const
{
    ValueReader reader(*this, table, column, rowid);
    std::string value(reader.size(), '\0');
    reader.read(0, value);
    return value;
}

std::string Database::textEncoding() const
{
    return queryText("PRAGMA encoding");
}

std::int64_t Database::lastInsertId() const
{
    return sqlite3_last_insert_rowid(impl_->db);
}

void Database::setLockWait_ms(int wait_ms)
{
    sqlite3_busy_timeout(impl_->db, wait_ms);
}

void Database::stopWhen(const std::atomic<bool> &cancelled)
{
    constexpr int kEngineSteps = 4096; // between two looks at the flag
    sqlite3_progress_handler(
        impl_->db, kEngineSteps,
        [](void *flag) -> int { return static_cast<const std::atomic<bool> *>(flag)->load() ? 1 : 0; },
        const_cast<std::atomic<bool> *>(&cancelled));
}

bool Database::inTransaction() const
{
    return sqlite3_get_autocommit(impl_->db) == 0;
}

Transaction::Transaction(Database &db) : db_(db)
{
    db_.exec("BEGIN IMMEDIATE", "starting a write transaction");
}

Transaction::~Transaction()
{
    if (open_ && db_.inTransaction()) {
        try {
            db_.exec("ROLLBACK", "rolling back");
        } catch (const SessionError &) {
            // Nothing was committed; the engine rolls the file back on the next open.
        }
    }
}

void Transaction::commit()
{
    db_.exec("COMMIT", "committing");
    open_ = false;
}

ReadSnapshot::ReadSnapshot(const Database &db) : db_(db)
{
    if (!db_.inTransaction()) {
        Statement begin = db_.prepare("BEGIN");
        begin.run();
        owns_ = true;
    }
}

ReadSnapshot::~ReadSnapshot()
{
    if (owns_ && db_.inTransaction()) {
        try {
            Statement end = db_.prepare("COMMIT");
            end.run();
        } catch (const SessionError &) {
            // A read transaction holds nothing to lose.
        }
    }
}

} // namespace starbench::session_db
