#pragma once

#include "core/session/session_db.h"

#include <string>
#include <string_view>

namespace starbench::session_digest {

// The name of the canonical encoding the digest is taken over (docs/SESSIONS.md,
// "The digest"); a closed session stores it beside its digest.
constexpr std::string_view kEncoding = "starbench-raw-v1";

// SHA-256 (lower-case hex) over the raw data: header, equipment, steps, captures,
// attitudes, environment and events, never the analyses. Reads one snapshot of the file.
std::string rawDataSha256(const session_db::Database &db);

} // namespace starbench::session_digest
