#include "core/session/session_chain.h"
#include "core/session/session_schema.h"
#include "core/session/session_validation.h"
#include "core/session/sqlite_session.h"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <future>
#include <memory>
#include <random>
#include <system_error>
#include <unistd.h>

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

// What a session keeps of the header it was created with: all but the plan, which is in
// the file (Session::planJson) and would only be copied to be dropped.
SessionHeader withoutPlan(const SessionHeader &header)
{
    SessionHeader kept;
    kept.identity = header.identity;
    kept.procedure = header.procedure;
    kept.bench_json = header.bench_json;
    kept.run_options_json = header.run_options_json;
    return kept;
}

void removeSessionFiles(const std::string &path)
{
    std::error_code ignored;
    for (const char *suffix : {"", "-wal", "-shm", "-journal", "-head"})
        std::filesystem::remove(path + suffix, ignored);
}

std::string osError(int error)
{
    return std::strerror(error);
}

void syncPath(const std::string &path, int flags, const std::string &session_path)
{
    const int fd = ::open(path.c_str(), flags | O_CLOEXEC);
    if (fd < 0 || ::fsync(fd) != 0) {
        const int error = errno;
        if (fd >= 0)
            ::close(fd);
        throw SessionError("cannot create session '" + session_path + "': syncing '" + path +
                           "' to the disk: " + osError(error));
    }
    ::close(fd);
}

std::string folderOf(const std::string &path)
{
    const std::filesystem::path parent = std::filesystem::path(path).parent_path();
    return parent.empty() ? std::string(".") : parent.string();
}

// A new, unique name beside `path` (same folder, so the final rename stays on one file
// system), created empty here and by nobody else.
std::string createTemporaryFile(const std::string &path)
{
    const std::filesystem::path target(path);
    std::random_device random;
    for (int attempt = 0; attempt < 16; ++attempt) {
        char suffix[32];
        std::snprintf(suffix, sizeof suffix, ".creating-%08x", random());
        const std::string temp =
            (target.parent_path() / ("." + target.filename().string() + suffix)).string();
        const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0) {
            ::close(fd);
            return temp;
        }
        if (errno != EEXIST)
            throw SessionError("cannot create session '" + path + "': " + osError(errno));
    }
    throw SessionError("cannot create session '" + path + "': no free temporary name in its folder");
}

// Writes the whole new session (schema, header, the chain's first link) under `temp` in
// rollback-journal mode and syncs it: a complete session or, if interrupted, a temporary
// file that no session name points to.
void writeNewSession(const std::string &temp, const SessionHeader &header)
{
    Database db(temp, Database::Access::ReadWrite);
    db.exec("PRAGMA synchronous = FULL", "setting durable commits");
    session_db::Transaction transaction(db);
    session_schema::createSchema(db);
    sqlite_session::writeHeader(db, header);
    session_chain::LinkHasher hasher(db);
    session_chain::appendLink(db, hasher, nullptr, session_chain::LinkKind::Header, std::nullopt);
    transaction.commit();
}

// Gives the complete file its name, never replacing a file that appeared meanwhile.
void publish(const std::string &temp, const std::string &path)
{
    int error = 0;
    if (::renameat2(AT_FDCWD, temp.c_str(), AT_FDCWD, path.c_str(), RENAME_NOREPLACE) != 0) {
        error = errno;
        // File systems without RENAME_NOREPLACE: a hard link also refuses an existing name.
        if (error == EINVAL || error == ENOSYS || error == ENOTSUP) {
            error = ::link(temp.c_str(), path.c_str()) == 0 ? 0 : errno;
            if (error == 0)
                ::unlink(temp.c_str());
        }
    }
    if (error == EEXIST)
        throw SessionError("cannot create session '" + path + "': a file already exists there");
    if (error != 0)
        throw SessionError("cannot create session '" + path + "': naming the new file: " + osError(error));
}

// A write killed in rollback-journal mode (an analysis added to a closed session) leaves a
// hot journal that SQLite rolls back at the next read of a connection allowed to write;
// a read-only connection cannot and fails ("attempt to write a readonly database").
void rollBackInterruptedWrite(const std::string &path)
{
    std::error_code ec;
    if (!std::filesystem::exists(path + "-journal", ec))
        return;
    try {
        Database writer(path, Database::Access::ReadWrite);
        writer.queryInteger("SELECT count(*) FROM sqlite_schema");
    } catch (const session_db::DatabaseError &e) {
        if (e.kind() == session_db::FailureKind::NotADatabase || e.kind() == session_db::FailureKind::Corrupt)
            return; // not a session at all: the checks of open() say so
        throw SessionError(
            "cannot open session '" + path + "': an interrupted write left '" + path +
            "-journal', which must be rolled back into the file first, and it cannot be (" + e.detail() +
            "); copy the file and its -journal together to a writable folder and open the copy");
    }
}

class SqliteSessionStorage final : public SessionStorage {
public:
    std::unique_ptr<Session> create(const std::string &path, const SessionHeader &header) override
    {
        validateSessionHeader(header);
        std::error_code ec;
        if (std::filesystem::exists(std::filesystem::symlink_status(path, ec)))
            throw SessionError("cannot create session '" + path + "': a file already exists there");
        // The log, journal or commit record of an earlier session of that name would be
        // taken for the new one's.
        for (const char *suffix : {"-wal", "-journal", "-head"}) {
            if (std::filesystem::exists(std::filesystem::symlink_status(path + suffix, ec)))
                throw SessionError(
                    "cannot create session '" + path + "': '" + path + suffix +
                    "' of an earlier session is still there; remove it or choose another name");
        }
        const std::string temp = createTemporaryFile(path);
        try {
            writeNewSession(temp, header);
            syncPath(temp, O_RDONLY, path);
            publish(temp, path);
        } catch (...) {
            removeSessionFiles(temp);
            throw;
        }
        syncPath(folderOf(path), O_RDONLY | O_DIRECTORY, path);
        try {
            Database db(path, Database::Access::ReadWrite);
            SessionIntegrity integrity = sqlite_session::verifyIntegrity(db, session_schema::kSchemaVersion);
            configureRecorder(db);
            return std::make_unique<SqliteSession>(std::move(db), session_schema::kSchemaVersion,
                                                   Access::Record, withoutPlan(header), std::move(integrity));
        } catch (...) {
            removeSessionFiles(path);
            throw;
        }
    }

    // Invalid when no thread could be started: the caller then checks in its own. Setting
    // `cancelled` stops the check within a few thousand engine steps (it then fails).
    static std::future<SessionIntegrity> checkInTheBackground(const std::string &path, int version,
                                                              std::shared_ptr<std::atomic<bool>> cancelled)
    {
        try {
            return std::async(std::launch::async, [path, version, cancelled] {
                Database own(path, Database::Access::ReadOnly);
                own.stopWhen(*cancelled);
                return sqlite_session::verifyIntegrity(own, version, sqlite_session::DigestCheck::ChainVouches);
            });
        } catch (const std::system_error &) {
            return {};
        }
    }

    // A background check started for an open() that then refuses the file: stopped, so
    // that the refusal does not wait for a read of all the data.
    struct StopUnlessKept {
        std::atomic<bool> &cancelled;
        bool kept = false;
        ~StopUnlessKept()
        {
            if (!kept)
                cancelled = true;
        }
    };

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
        if (!resume)
            rollBackInterruptedWrite(path);
        Database db(path, resume ? Database::Access::ReadWrite : Database::Access::ReadOnly);
        // ReadOnly: the check reads all the raw data once, on a connection of its own. It
        // starts as soon as the file is known to be a session, beside SQLite's quick_check
        // of every page, and goes on while the caller reads (an analysis of the same data);
        // integrity() waits for it. A file the open then refuses stops it (declared before
        // the guard, the future is destroyed after it, and waits for the stopped check).
        const auto cancelled = std::make_shared<std::atomic<bool>>(false);
        std::future<SessionIntegrity> check;
        StopUnlessKept stop_check{*cancelled};
        const int version = session_schema::checkSession(db, [&](int v) {
            if (mode == SessionOpenMode::ReadOnly)
                check = checkInTheBackground(path, v, cancelled);
        });
        if (resume && sqlite_session::isClosed(db))
            throw SessionError("cannot resume session '" + path + "': it is closed and read-only");
        SessionHeader header = sqlite_session::readHeader(db);
        if (check.valid()) {
            stop_check.kept = true;
            return std::make_unique<SqliteSession>(std::move(db), version, std::move(header), std::move(check));
        }
        SessionIntegrity integrity = sqlite_session::verifyIntegrity(
            db, version,
            mode == SessionOpenMode::Verify ? sqlite_session::DigestCheck::Recompute
                                            : sqlite_session::DigestCheck::ChainVouches);
        // A session changed outside StarBench, or one that lost commits, is never continued:
        // a new closure would seal what is there as if it had been recorded so.
        if (resume && !integrity.problem.empty())
            throw SessionError("cannot resume session '" + path + "': " + integrity.problem +
                               "; it is not continued (starbench verify shows what was checked)");
        if (resume)
            configureRecorder(db);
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
