#pragma once

#include "core/session/session_db.h"
#include "core/session/session_encoder.h"

#include <cstdint>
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
    // A column whose values may be tens of megabytes (the header's plan): read from the file
    // in blocks as it is hashed, never whole. Null for none.
    const char *streamed = nullptr;
};
// header, equipment, steps, captures, attitudes, environment, events, with the columns a
// file of schema `version` has (version 3 adds the captures' readback).
std::span<const DigestTable> digestTables(int version);
const DigestTable &digestTable(std::string_view name, int version);
// The schema version of an open file (PRAGMA user_version).
int schemaVersionOf(const session_db::Database &db);

// `table` whole, as the encoding puts it: its name, its row count, then every row.
// Returns the row count.
std::uint64_t encodeWholeTable(session_encoding::Encoder &out, const session_db::Database &db, const DigestTable &table);

// SHA-256 (lower-case hex) over the raw data: header, equipment, steps, captures,
// attitudes, environment and events, never the analyses. Reads one snapshot of the file.
std::string rawDataSha256(const session_db::Database &db);

} // namespace starbench::session_digest
