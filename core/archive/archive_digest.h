#pragma once

#include "core/archive/archive_connection.h"

#include <string>

namespace starbench::archive {

// The SHA-256 over an archived session's raw rows, in the encoding of the file's digest
// (docs/SESSIONS.md, "The digest"): equal to the file's when the archive holds the same
// raw data. `session_id` is the archive's key of the session.
std::string archiveDigest(Connection &connection, const std::string &session_id, int schema_version);

// What `archive verify` found.
struct ArchiveVerification {
    std::string session_uuid;
    std::string stored_sha256;   // recorded at push, and the closure's
    std::string computed_sha256; // over the archive's rows now
    bool verified = false;
    std::string problem;
};
ArchiveVerification verifyArchived(Connection &connection, const std::string &session_uuid);

// Writes the archived session as a .starbench file at `out_path` (refused if it exists),
// which `starbench verify` accepts: the same rows, chain and closure as the file pushed.
// Written under a temporary name and renamed into place.
void pullSession(Connection &connection, const std::string &session_uuid, const std::string &out_path);

} // namespace starbench::archive
