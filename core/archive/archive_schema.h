#pragma once

#include "core/archive/archive_connection.h"

#include <span>
#include <string>

// The archive's schema: migrations that only run forward, each in one transaction, each
// recorded in schema_migrations (docs/ARCHIVE.md lists them).
namespace starbench::archive {

struct Migration {
    int version;
    const char *name;
    const char *sql;
};

std::span<const Migration> migrations();
// The version this build writes and reads.
int latestSchemaVersion();

// The version the archive is at (0: none yet).
int archiveSchemaVersion(Connection &connection);

// Applies every migration the archive does not have yet, in order, up to `up_to_version`
// (0: the latest); returns how many ran. Refuses an archive newer than this build. Needs a
// role that may create tables and roles (the lab's owner of the archive); concurrent
// callers wait for one another.
int migrate(Connection &connection, int up_to_version = 0);

// Throws unless the archive is exactly at latestSchemaVersion(), saying what to do.
void requireCurrentSchema(Connection &connection);

} // namespace starbench::archive
