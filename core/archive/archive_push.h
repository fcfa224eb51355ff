#pragma once

#include "core/archive/archive_connection.h"

#include <cstdint>
#include <functional>
#include <string>

namespace starbench::archive {

// What a push did.
enum class PushOutcome {
    Archived,         // the session was not in the archive; it is now, whole
    AlreadyArchived,  // the archive holds this session with this digest: nothing to do
    AnalysesAppended, // it held the session; the file's later analyses were added
};

struct PushResult {
    std::string session_uuid;
    std::string sha256;
    PushOutcome outcome = PushOutcome::Archived;
    int analyses_added = 0;
    std::uint64_t rows = 0; // rows copied
    // Where the time went, wall milliseconds: the file's checks (open, integrity, identity),
    // the copy into the archive, the digest of the archive's rows, the commit.
    double check_ms = 0.0, copy_ms = 0.0, digest_ms = 0.0, commit_ms = 0.0;
};

struct PushOptions {
    // Called after each block of COPY data is sent, with the rows sent so far (a progress
    // report; tests interrupt the server here).
    std::function<void(std::uint64_t rows_sent)> on_block;
};

// The session's identity in the archive: a name-based UUID (RFC 9562 version 8) from the
// SHA-256 over its header and equipment as the digest encodes them. The header (who, what
// unit, when created, the plan) is fixed when a session is created, so every copy of a
// file, and only such copies, share it.
std::string sessionUuid(const std::string &path);

// Uploads one closed, verified session file in one transaction, keyed by its UUID and
// digest. The archive's own rows are digested before the commit and must give the file's
// digest. A file whose digest differs from the archived session of the same UUID is
// refused (ArchiveError "REFUSED: ..."); a file not closed or not verified is refused too.
PushResult pushSession(Connection &connection, const std::string &path, const PushOptions &options = {});

} // namespace starbench::archive
