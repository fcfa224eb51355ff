#include "core/session/session_digest.h"
#include "core/session/session_schema.h"
#include "core/session/session_validation.h"
#include "core/session/sqlite_session.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace starbench {
namespace {

using session_db::Database;
using sqlite_session::Access;
using sqlite_session::SqliteSession;

// Durability: in WAL mode every commit is written to the log before it returns, so a
// killed process loses nothing committed; SqliteSession decides which commits also wait
// for the disk (synchronous FULL or NORMAL).
void configureRecorder(Database &db)
{
    db.exec("PRAGMA journal_mode = WAL", "switching to the write-ahead log");
    if (db.queryText("PRAGMA journal_mode") != "wal")
        throw SessionError("session '" + db.path() +
                           "': the file system does not support the write-ahead log");
    db.exec("PRAGMA synchronous = FULL", "setting durable commits");
    db.exec("PRAGMA foreign_keys = ON", "enforcing the links between records");
}

void removeSessionFiles(const std::string &path)
{
    std::error_code ignored;
    for (const char *suffix : {"", "-wal", "-shm", "-journal"})
        std::filesystem::remove(path + suffix, ignored);
}

class SqliteSessionStorage final : public SessionStorage {
public:
    std::unique_ptr<Session> create(const std::string &path, const SessionHeader &header) override
    {
        validateSessionHeader(header);
        std::error_code ec;
        if (std::filesystem::exists(std::filesystem::symlink_status(path, ec)))
            throw SessionError("cannot create session '" + path + "': a file already exists there");
        // "x": the file is created here or not at all, so a file that appeared meanwhile
        // is never overwritten.
        std::FILE *file = std::fopen(path.c_str(), "wbx");
        if (file == nullptr)
            throw SessionError("cannot create session '" + path + "': " + std::strerror(errno));
        std::fclose(file);
        try {
            Database db(path, Database::Access::ReadWrite);
            configureRecorder(db);
            {
                session_db::Transaction transaction(db);
                session_schema::createSchema(db);
                sqlite_session::writeHeader(db, header);
                transaction.commit();
            }
            SessionIntegrity integrity;
            integrity.computed_sha256 = session_digest::rawDataSha256(db);
            return std::make_unique<SqliteSession>(std::move(db), session_schema::kSchemaVersion,
                                                   Access::Record, header, std::move(integrity));
        } catch (...) {
            removeSessionFiles(path);
            throw;
        }
    }

    std::unique_ptr<Session> open(const std::string &path, SessionOpenMode mode) override
    {
        std::error_code ec;
        const auto status = std::filesystem::status(path, ec);
        if (!std::filesystem::exists(status))
            throw SessionError("cannot open session '" + path + "': the file does not exist");
        if (!std::filesystem::is_regular_file(status))
            throw SessionError("cannot open session '" + path + "': it is not a regular file");
        if (std::filesystem::file_size(path, ec) == 0 && !ec)
            throw SessionError("cannot open session '" + path +
                               "': the file is empty, not a StarBench session");

        const bool resume = mode == SessionOpenMode::Resume;
        Database db(path, resume ? Database::Access::ReadWrite : Database::Access::ReadOnly);
        const int version = session_schema::checkSession(db);
        if (resume && sqlite_session::isClosed(db))
            throw SessionError("cannot resume session '" + path + "': it is closed and read-only");
        if (resume)
            configureRecorder(db);
        SessionHeader header = sqlite_session::readHeader(db);
        SessionIntegrity integrity = sqlite_session::verifyIntegrity(db);
        const Access access = resume ? Access::Record : Access::Read;
        return std::make_unique<SqliteSession>(std::move(db), version, access, std::move(header),
                                               std::move(integrity));
    }
};

} // namespace

std::unique_ptr<SessionStorage> makeSqliteSessionStorage()
{
    return std::make_unique<SqliteSessionStorage>();
}

} // namespace starbench
