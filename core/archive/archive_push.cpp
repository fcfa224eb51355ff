#include "core/archive/archive_push.h"

#include "core/archive/archive_copy.h"
#include "core/archive/archive_digest.h"
#include "core/archive/archive_schema.h"
#include "core/archive/archive_tables.h"
#include "core/session/session_db.h"
#include "core/session/session_digest.h"
#include "core/session/session_encoder.h"
#include "core/session/session_store.h"

#include <chrono>
#include <set>

namespace starbench::archive {
namespace {

using session_db::Database;
using session_db::Statement;
using session_db::ValueType;

const char *kindName(ColumnKind kind)
{
    switch (kind) {
    case ColumnKind::Integer:
        return "an integer";
    case ColumnKind::Real:
        return "a real";
    case ColumnKind::Text:
        return "a text";
    case ColumnKind::Blob:
        return "a blob";
    }
    return "?";
}

bool matches(ValueType type, ColumnKind kind)
{
    switch (kind) {
    case ColumnKind::Integer:
        return type == ValueType::Integer;
    case ColumnKind::Real:
        return type == ValueType::Real;
    case ColumnKind::Text:
        return type == ValueType::Text;
    case ColumnKind::Blob:
        return type == ValueType::Blob;
    }
    return false;
}

// One row of `rows` as a binary COPY tuple, the session id first.
void appendRow(std::string &out, std::int64_t session_id, const Statement &rows,
               const std::vector<ArchiveColumn> &columns, const std::string &table)
{
    copy_binary::appendTupleStart(out, static_cast<int>(columns.size()) + 1);
    copy_binary::appendInteger(out, session_id);
    for (std::size_t c = 0; c < columns.size(); ++c) {
        const Statement::Value v = rows.value(static_cast<int>(c));
        if (v.type == ValueType::Null) {
            copy_binary::appendNull(out);
            continue;
        }
        // The archive keeps one kind a column, so the digest of its rows is the file's.
        if (!matches(v.type, columns[c].kind))
            throw ArchiveError("archive: " + table + "." + columns[c].name + " holds a value that is not " +
                               kindName(columns[c].kind) + "; the archive cannot keep it as the file has it");
        switch (columns[c].kind) {
        case ColumnKind::Integer:
            copy_binary::appendInteger(out, v.integer);
            break;
        case ColumnKind::Real:
            copy_binary::appendReal(out, v.real);
            break;
        case ColumnKind::Text:
        case ColumnKind::Blob:
            copy_binary::appendBytes(out, v.bytes.data(), v.bytes.size());
            break;
        }
    }
}

// COPY one table of the file into the archive, `where` selecting its rows (empty: all).
std::uint64_t copyTable(Connection &connection, const Database &db, const ArchiveTable &table, int version,
                        const std::string &session_id, const std::string &where, std::uint64_t &rows_sent,
                        const PushOptions &options)
{
    const std::vector<ArchiveColumn> columns = columnsOf(table, version);
    const std::string list = columnList(table, version);
    Statement rows =
        db.prepare("SELECT " + list + " FROM " + table.name + where + " ORDER BY " + table.order_by);
    std::uint64_t count = 0;
    // PostgreSQL refuses COPY into a table with row-level security, so the rows go to a
    // temporary table of this transaction first and then, by one INSERT that the policies
    // check, into the archive.
    const std::string staging = "staging_" + table.name;
    connection.exec("DROP TABLE IF EXISTS pg_temp." + staging, "clearing the staging table");
    connection.exec("CREATE TEMP TABLE " + staging + " (LIKE " + table.name +
                        " INCLUDING DEFAULTS) ON COMMIT DROP",
                    "creating the staging table");
    const std::int64_t id = std::stoll(session_id);
    connection.copyIn("COPY " + staging + " (session_id, " + list + ") FROM STDIN WITH (FORMAT binary)",
                      "copying " + table.name, [&](const Connection::CopySink &put) {
                          std::string block;
                          block.reserve(1 << 20);
                          copy_binary::appendHeader(block);
                          while (rows.step()) {
                              appendRow(block, id, rows, columns, table.name);
                              ++count;
                              if (block.size() >= (1u << 20)) {
                                  put(block);
                                  block.clear();
                                  if (options.on_block)
                                      options.on_block(rows_sent + count);
                              }
                          }
                          copy_binary::appendTrailer(block);
                          put(block);
                      });
    connection.exec("INSERT INTO " + table.name + " (session_id, " + list + ") SELECT session_id, " + list +
                        " FROM " + staging,
                    "adding the rows of " + table.name);
    rows_sent += count;
    if (options.on_block)
        options.on_block(rows_sent);
    return count;
}

std::string uuidFromDigest(const std::string &hex)
{
    std::string h = hex.substr(0, 32);
    h[12] = '8';                                                       // version 8: custom, name-based
    h[16] = "89ab"[std::stoi(std::string(1, h[16]), nullptr, 16) & 3]; // the RFC 9562 variant
    return h.substr(0, 8) + "-" + h.substr(8, 4) + "-" + h.substr(12, 4) + "-" + h.substr(16, 4) + "-" +
           h.substr(20);
}

std::string uuidOf(const Database &db)
{
    const int version = session_digest::schemaVersionOf(db);
    session_encoding::Encoder out;
    out.bytes(std::string_view("starbench-session-id-v1"));
    session_digest::encodeWholeTable(out, db, session_digest::digestTable("header", version));
    session_digest::encodeWholeTable(out, db, session_digest::digestTable("equipment", version));
    return uuidFromDigest(out.finish());
}

// The file must be a closed session whose every check holds.
void requireVerified(const std::string &path)
{
    const auto session = makeSqliteSessionStorage()->open(path, SessionOpenMode::ReadOnly);
    const SessionIntegrity integrity = session->integrity();
    if (!integrity.closed)
        throw ArchiveError("archive: " + path +
                           " is still open (the run did not finish); only a closed session "
                           "is archived");
    if (!integrity.verified)
        throw ArchiveError("archive: " + path +
                           " does not verify, so it is not archived: " + integrity.problem);
}

// Adds the file's analyses the archive lacks (by id: an analysis, once added, never changes).
int appendAnalyses(Connection &connection, const Database &db, const std::string &session_id, int version,
                   std::uint64_t &rows_sent, const PushOptions &options)
{
    const QueryResult held = connection.exec("SELECT id FROM analyses "
                                             "WHERE session_id = $1",
                                             "reading the archived analyses", {session_id});
    std::set<std::int64_t> ids;
    for (int r = 0; r < held.rows(); ++r)
        ids.insert(held.integer(r, 0));
    Statement mine = db.prepare("SELECT id FROM analyses ORDER BY id");
    std::string fresh;
    int added = 0;
    while (mine.step()) {
        const std::int64_t id = mine.integer(0);
        if (ids.count(id) == 0) {
            fresh += (fresh.empty() ? "" : ", ") + std::to_string(id);
            ++added;
        }
    }
    if (added > 0)
        copyTable(connection, db, archiveTable("analyses"), version, session_id,
                  " WHERE id IN (" + fresh + ")", rows_sent, options);
    return added;
}

} // namespace

std::string sessionUuid(const std::string &path)
{
    const Database db(path, Database::Access::ReadOnly);
    const session_db::ReadSnapshot snapshot(db);
    return uuidOf(db);
}

PushResult pushSession(Connection &connection, const std::string &path, const PushOptions &options)
{
    using Clock = std::chrono::steady_clock;
    auto lap = Clock::now();
    const auto since = [&lap] {
        const auto now = Clock::now();
        const double ms = std::chrono::duration<double, std::milli>(now - lap).count();
        lap = now;
        return ms;
    };
    requireVerified(path);
    const Database db(path, Database::Access::ReadOnly);
    const session_db::ReadSnapshot snapshot(db);
    const int version = session_digest::schemaVersionOf(db);
    PushResult result;
    result.session_uuid = uuidOf(db);
    result.sha256 = db.queryText("SELECT sha256 FROM closure");

    result.check_ms = since();
    requireCurrentSchema(connection);
    ArchiveTransaction transaction(connection);
    // Pushes of one session wait for one another; pushes of different sessions do not.
    connection.exec("SELECT pg_advisory_xact_lock(5395266, hashtext($1))",
                    "waiting for other pushes of the session", {result.session_uuid});
    const QueryResult existing = connection.exec("SELECT id, sha256 FROM sessions WHERE session_uuid = $1",
                                                 "looking for the session", {result.session_uuid});
    if (existing.rows() == 1) {
        if (existing.text(0, 1) != result.sha256)
            throw ArchiveError("archive: REFUSED: " + path + " is session " + result.session_uuid +
                               ", which the archive already holds with digest " + existing.text(0, 1) +
                               "; this file's digest is " + result.sha256 +
                               ": a different recording under the same identity. Nothing was written.");
        result.analyses_added =
            appendAnalyses(connection, db, existing.text(0, 0), version, result.rows, options);
        result.outcome =
            result.analyses_added > 0 ? PushOutcome::AnalysesAppended : PushOutcome::AlreadyArchived;
        transaction.commit();
        return result;
    }
    std::string session_id;
    try {
        session_id =
            connection
                .exec("INSERT INTO sessions (session_uuid, sha256, schema_version) VALUES ($1, $2, $3) "
                      "RETURNING id",
                      "adding the session", {result.session_uuid, result.sha256, std::to_string(version)})
                .text(0, 0);
    } catch (const ArchiveError &e) {
        if (e.sqlstate() == "23505") // unique_violation: another bench's session, which this role cannot see
            throw ArchiveError(
                "archive: REFUSED: " + path + " is session " + result.session_uuid +
                    ", which the archive already holds from another bench; nothing was written (" + e.what() +
                    ")",
                e.sqlstate());
        throw;
    }
    for (const ArchiveTable &table : archiveTables()) {
        if (table.name == "chain" && version < 2)
            continue;
        copyTable(connection, db, table, version, session_id, "", result.rows, options);
    }
    result.copy_ms = since();
    const std::string archived = archiveDigest(connection, session_id, version);
    result.digest_ms = since();
    if (archived != result.sha256)
        throw ArchiveError("archive: the archive's rows of " + path + " digest to " + archived +
                           ", not the file's " + result.sha256 + "; nothing was written");
    transaction.commit();
    result.commit_ms = since();
    result.outcome = PushOutcome::Archived;
    return result;
}

} // namespace starbench::archive
