#pragma once

#include "core/session/session_db.h"

#include <span>
#include <string>
#include <string_view>

namespace starbench::session_digest {

// The name of the canonical encoding the digest is taken over (docs/SESSIONS.md,
// "The digest"); a closed session stores it beside its digest.
constexpr std::string_view kEncoding = "starbench-raw-v1";

// A raw-data table as the digest and the commit chain read it: its columns in this
// order, its rows in key order.
struct DigestTable {
    const char *name;
    const char *columns;
    const char *order_by;
};
// header, equipment, steps, captures, attitudes, environment, events.
std::span<const DigestTable> digestTables();
const DigestTable &digestTable(std::string_view name);

// SHA-256 (lower-case hex) over the raw data: header, equipment, steps, captures,
// attitudes, environment and events, never the analyses. Reads one snapshot of the file.
std::string rawDataSha256(const session_db::Database &db);

} // namespace starbench::session_digest
