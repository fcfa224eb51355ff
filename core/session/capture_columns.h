#pragma once

#include "core/session/session_db.h"
#include "core/session/session_records.h"

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <variant>

// The captures table, column by column: the one list that the schema, the writer, the
// reader, the digest and the CSV export derive from. Adding a column is one entry here
// (with the schema version that adds it, after the columns already in the files).
namespace starbench::session_schema {

// A capture's value in the CSV export: an empty field, an integer or a real.
using CsvCell = std::variant<std::monostate, std::int64_t, std::uint64_t, double>;

// Where the CSV export puts a column: among the capture's own fields before its step's
// plan and outcome, after them, or not at all (the window image and what only encodes
// another column's presence).
enum class CsvPlace { None, BeforeStep, AfterStep };

// A column read back that cannot be what a writer stored (a window image of the wrong
// size): the reader names the file and the capture.
class CaptureColumnDamaged : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct CaptureColumn {
    const char *name;        // in the file
    const char *declaration; // SQL type and constraints (REAL allows NULL, which is NaN)
    int since_version;       // the schema version that added it
    // Binds the record's value as statement parameter `parameter` (1-based).
    void (*bind)(session_db::Statement &statement, int parameter, const CaptureRecord &record);
    // Reads result column `column` into the record; columns are read in table order, so a
    // column may rely on the ones before it (the truth on has_truth, the image on the window).
    void (*read)(const session_db::Statement &row, int column, CaptureRecord &record);
    const char *csv_name; // the export's header, nullptr when not exported
    CsvPlace csv_place;
    CsvCell (*csv)(const CaptureRecord &record);
};

// Every column of the current schema, in table order.
std::span<const CaptureColumn> captureTable();
// The columns a file of schema `version` has, in table order.
std::vector<const CaptureColumn *> captureColumnsOf(int version);
// Their names, ", "-separated.
std::string captureColumnList(int version);
// `name` when a file of schema `version` has that column, otherwise "NULL" (what a
// SELECT reads in its place: NaN).
std::string captureColumnOrNull(std::string_view name, int version);

// CREATE TABLE captures as schema version 1 made it, and the ALTER TABLE statements of the
// columns each later version added (`version`'s own only).
std::string captureTableSql();
std::string captureColumnsAddedSql(int version);

} // namespace starbench::session_schema
