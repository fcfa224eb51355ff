#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

// The session tables the archive holds: each a table of the session file (docs/SESSIONS.md)
// with the same name and columns, and a session_id first. One list the push, the pull and
// the archive's digest all read.
namespace starbench::archive {

// The kind a column's values have, in the file (SQLite storage class) and in the archive.
enum class ColumnKind { Integer, Real, Text, Blob };

struct ArchiveColumn {
    std::string name;
    ColumnKind kind;
};

struct ArchiveTable {
    std::string name;                   // in the file and in the archive
    std::vector<ArchiveColumn> columns; // of schema version 3, in table order
    std::string order_by;               // the rows' order in the digest
    bool raw = true;                    // raw data (in the digest); the chain, closure, analyses are not
};

// header, equipment, steps, captures, attitudes, environment, events (the raw data, in the
// digest's order), then chain, analyses, closure.
std::span<const ArchiveTable> archiveTables();
const ArchiveTable &archiveTable(std::string_view name);

// The columns of `table` a file of schema `version` has, joined by ", " (the digest's list).
std::string columnList(const ArchiveTable &table, int version);
std::vector<ArchiveColumn> columnsOf(const ArchiveTable &table, int version);

} // namespace starbench::archive
