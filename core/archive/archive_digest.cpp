#include "core/archive/archive_digest.h"

#include "core/archive/archive_copy.h"
#include "core/archive/archive_tables.h"
#include "core/session/session_db.h"
#include "core/session/session_digest.h"
#include "core/session/session_encoder.h"
#include "core/session/session_schema.h"

#include <bit>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string_view>
#include <vector>

namespace starbench::archive {
namespace {

using namespace session_encoding;

std::string selectRows(const ArchiveTable &table, int version, const std::string &session_id)
{
    return "COPY (SELECT " + columnList(table, version) + " FROM " + table.name +
           " WHERE session_id = " + session_id + " ORDER BY " + table.order_by +
           ") TO STDOUT WITH (FORMAT binary)";
}

// Every row of one archived table, in the digest's order; the fields are valid during the visit.
void forEachRow(Connection &connection, const ArchiveTable &table, int version, const std::string &session_id,
                const copy_binary::Reader::Visit &visit)
{
    copy_binary::Reader reader(columnsOf(table, version).size(), "reading " + table.name, visit);
    connection.copyOut(selectRows(table, version, session_id), "reading " + table.name,
                       [&](std::string_view chunk) { reader.feed(chunk); });
    reader.finish();
}

std::string sessionIdOf(Connection &connection, const std::string &uuid, int &version, std::string &sha256)
{
    const QueryResult found =
        connection.exec("SELECT id, schema_version, sha256 FROM sessions WHERE session_uuid = $1",
                        "looking for the session", {uuid});
    if (found.rows() != 1)
        throw ArchiveError("archive: no session " + uuid + " in the archive (or none this role may read)");
    version = static_cast<int>(found.integer(0, 1));
    sha256 = found.text(0, 2);
    return found.text(0, 0);
}

} // namespace

std::string archiveDigest(Connection &connection, const std::string &session_id, int schema_version)
{
    Encoder out;
    out.bytes(session_digest::kEncoding.data(), session_digest::kEncoding.size());
    for (const session_digest::DigestTable &d : session_digest::digestTables(schema_version)) {
        const ArchiveTable &table = archiveTable(d.name);
        const std::vector<ArchiveColumn> columns = columnsOf(table, schema_version);
        const auto count = static_cast<std::uint64_t>(
            connection
                .exec("SELECT count(*) FROM " + table.name + " WHERE session_id = $1", "counting rows",
                      {session_id})
                .integer(0, 0));
        out.bytes(table.name);
        out.u64(count);
        forEachRow(connection, table, schema_version, session_id,
                   [&](std::span<const copy_binary::Field> fields) {
                       for (std::size_t c = 0; c < columns.size(); ++c) {
                           const copy_binary::Field &f = fields[c];
                           if (f.null) {
                               out.u8(kNull);
                               continue;
                           }
                           switch (columns[c].kind) {
                           case ColumnKind::Integer:
                               out.u8(kInteger);
                               out.u64(static_cast<std::uint64_t>(copy_binary::integerOf(f, table.name)));
                               break;
                           case ColumnKind::Real:
                               out.u8(kReal);
                               out.u64(std::bit_cast<std::uint64_t>(copy_binary::realOf(f, table.name)));
                               break;
                           case ColumnKind::Text:
                               out.u8(kText);
                               out.bytes(f.bytes);
                               break;
                           case ColumnKind::Blob:
                               out.u8(kBlob);
                               out.bytes(f.bytes);
                               break;
                           }
                       }
                   });
    }
    return out.finish();
}

ArchiveVerification verifyArchived(Connection &connection, const std::string &session_uuid)
{
    ArchiveVerification v;
    v.session_uuid = session_uuid;
    ArchiveTransaction snapshot(connection);
    connection.exec("SET TRANSACTION ISOLATION LEVEL REPEATABLE READ, READ ONLY", "taking a snapshot");
    int version = 0;
    const std::string id = sessionIdOf(connection, session_uuid, version, v.stored_sha256);
    const QueryResult closure =
        connection.exec("SELECT sha256 FROM closure WHERE session_id = $1", "reading the closure", {id});
    v.computed_sha256 = archiveDigest(connection, id, version);
    if (closure.rows() != 1)
        v.problem = "the archived session has no closure row";
    else if (closure.text(0, 0) != v.stored_sha256)
        v.problem = "the closure's digest " + closure.text(0, 0) + " is not the one recorded at push";
    else if (v.computed_sha256 != v.stored_sha256)
        v.problem =
            "the archive's rows digest to " + v.computed_sha256 + ", not the stored " + v.stored_sha256;
    v.verified = v.problem.empty();
    return v;
}

void pullSession(Connection &connection, const std::string &session_uuid, const std::string &out_path)
{
    namespace fs = std::filesystem;
    if (fs::exists(out_path))
        throw ArchiveError("archive: " + out_path + " exists; pull writes a new file only");
    ArchiveTransaction snapshot(connection);
    connection.exec("SET TRANSACTION ISOLATION LEVEL REPEATABLE READ, READ ONLY", "taking a snapshot");
    int version = 0;
    std::string sha256;
    const std::string id = sessionIdOf(connection, session_uuid, version, sha256);
    // A session is written back in the schema it was recorded in: its digest covers exactly
    // that layout's columns, so the file verifies as the bench's own did.
    if (version < 1 || version > session_schema::kSchemaVersion)
        throw ArchiveError("archive: session " + session_uuid + " was recorded in session schema version " +
                           std::to_string(version) + ", which this StarBench cannot write (versions 1 to " +
                           std::to_string(session_schema::kSchemaVersion) + "); verify it in the archive");
    const std::string temporary = out_path + ".pull-partial";
    fs::remove(temporary);
    {
        std::ofstream(temporary, std::ios::binary);
    } // an empty file: the database starts it
    try {
        {
            session_db::Database db(temporary, session_db::Database::Access::ReadWrite);
            session_db::Transaction write(db);
            session_schema::createSchema(db, version);
            // The closure last: once it has its row the guards refuse raw inserts.
            for (const char *name : {"header", "equipment", "steps", "captures", "attitudes", "environment",
                                     "events", "chain", "analyses", "closure"}) {
                if (std::string_view(name) == "chain" && version < 2)
                    continue; // version 1 had no commit chain
                const ArchiveTable &table = archiveTable(name);
                const std::vector<ArchiveColumn> columns = columnsOf(table, version);
                std::string marks;
                for (std::size_t c = 0; c < columns.size(); ++c)
                    marks += (c == 0 ? "?" : ", ?");
                session_db::Statement insert =
                    db.prepare("INSERT INTO " + table.name + " (" + columnList(table, version) +
                               ") VALUES (" + marks + ")");
                forEachRow(connection, table, version, id, [&](std::span<const copy_binary::Field> fields) {
                    insert.reset();
                    for (std::size_t c = 0; c < columns.size(); ++c) {
                        const int at = static_cast<int>(c) + 1;
                        const copy_binary::Field &f = fields[c];
                        if (f.null) {
                            insert.bindNull(at);
                            continue;
                        }
                        switch (columns[c].kind) {
                        case ColumnKind::Integer:
                            insert.bindInteger(at, copy_binary::integerOf(f, name));
                            break;
                        case ColumnKind::Real:
                            insert.bindReal(at, copy_binary::realOf(f, name));
                            break;
                        case ColumnKind::Text:
                            insert.bindText(at, f.bytes);
                            break;
                        case ColumnKind::Blob:
                            insert.bindBlob(at, f.bytes.data(), f.bytes.size());
                            break;
                        }
                    }
                    insert.run();
                });
            }
            write.commit();
        }
        fs::rename(temporary, out_path);
    } catch (...) {
        std::error_code ignored;
        fs::remove(temporary, ignored);
        fs::remove(temporary + "-wal", ignored);
        fs::remove(temporary + "-shm", ignored);
        throw;
    }
}

} // namespace starbench::archive
