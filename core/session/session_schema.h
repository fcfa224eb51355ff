#pragma once

#include "core/session/session_db.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

// The layout of a session file (docs/SESSIONS.md describes it column by column).
namespace starbench::session_schema {

// PRAGMA application_id of every session file: "SBNC" in ASCII. A SQLite file without it
// is not a StarBench session.
constexpr std::uint32_t kApplicationId = 0x53424E43u;
// PRAGMA user_version, and meta.schema_version: the layout this build writes and reads.
// Version 1: the raw data, analyses and closure. Version 2: and the commit chain.
// Version 3: and the table's readback at every capture and attitude sample
// (captures.readback_rotation_deg, captures.readback_tilt_deg, the same in attitudes).
constexpr int kSchemaVersion = 3;
constexpr std::string_view kFormatName = "starbench-session";

// The raw-data tables, in the order the digest reads them.
const std::vector<std::string> &rawTables();

// The columns of the attitudes table in a file of schema `version`, in table order: the one
// list the writer, the reader and the digest use. The captures' are in capture_columns.h.
const char *attitudeColumns(int version);

// Creates every table, index and guard, and stamps the file; call inside a transaction on
// an empty database. `version`: the layout of that earlier schema version (1 ..
// kSchemaVersion), exactly as a StarBench of that version wrote it, for a session recorded
// in it (the archive's pull); throws std::invalid_argument for a version outside the range.
void createSchema(session_db::Database &db, int version = kSchemaVersion);

// Checks that an opened file is a session this build can read: a SQLite file, intact,
// with StarBench's application id, a schema version not newer than this build's and
// every table. Returns the schema version; throws SessionError naming the file and the
// problem. Writes nothing. `meanwhile`, when given, is called with the schema version once
// the file is known to be a session of a version this build reads, before SQLite's
// quick_check reads every page: what may run beside that check starts there.
int checkSession(const session_db::Database &db, const std::function<void(int version)> &meanwhile = {});

// The guards (triggers that keep raw data append-only and a closed session unchanged)
// that a file of schema `version` should have and no longer has.
std::vector<std::string> missingGuards(const session_db::Database &db, int version);
// How many guards a file of schema `version` has.
std::size_t guardCount(int version);

} // namespace starbench::session_schema
