#include "core/session/session_digest.h"

#include "core/session/capture_columns.h"
#include "core/session/session_encoder.h"
#include "core/session/session_schema.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <stdexcept>
#include <vector>

namespace starbench::session_digest {
namespace {

using session_db::Statement;

// The captures' columns in a file of schema `version` (1..), kept for the tables below.
const char *captureColumns(int version)
{
    constexpr int kVersions = session_schema::kSchemaVersion;
    static const std::array<std::string, kVersions> lists = [] {
        std::array<std::string, kVersions> out;
        for (int v = 1; v <= kVersions; ++v)
            out[static_cast<std::size_t>(v - 1)] = session_schema::captureColumnList(v);
        return out;
    }();
    return lists[static_cast<std::size_t>(std::clamp(version, 1, kVersions) - 1)].c_str();
}

// The raw tables of one schema version; only the captures' and attitudes' columns differ
// between versions (version 3 adds their readback).
std::array<DigestTable, 7> tablesOfVersion(int version)
{
    return {{
        {"header",
         "id, operator_name, uut_model, uut_serial, uut_firmware, software_version, created_utc, procedure, "
         "bench_json, plan_json, run_options_json",
         "id", "plan_json"},
        {"equipment", "position, name, serial, calibration_due", "position"},
        {"steps",
         "step_index, status, attempts, reason, readback_rotation_deg, readback_tilt_deg, started_s, finished_s",
         "step_index"},
        {"captures", captureColumns(version), "step_index, capture_index"},
        {"attitudes", session_schema::attitudeColumns(version), "step_index, sample_index"},
        {"environment",
         "id, step_index, timestamp_s, temperature_c, relative_humidity_pct, pressure_hpa, sensor_temperature_c, "
         "in_range",
         "id"},
        {"events", "id, step_index, timestamp_s, utc, level, text", "id"},
    }};
}

const std::array<DigestTable, 7> kTablesV1 = tablesOfVersion(1);  // versions 1 and 2
const std::array<DigestTable, 7> kTablesV3 = tablesOfVersion(3);

} // namespace

int schemaVersionOf(const session_db::Database &db)
{
    return static_cast<int>(db.queryInteger("PRAGMA user_version"));
}

std::span<const DigestTable> digestTables(int version)
{
    if (version >= 3)
        return kTablesV3;
    return kTablesV1;
}

const DigestTable &digestTable(std::string_view name, int version)
{
    for (const DigestTable &table : digestTables(version)) {
        if (name == table.name)
            return table;
    }
    throw std::logic_error("no raw table '" + std::string(name) + "'");
}

std::uint64_t encodeWholeTable(session_encoding::Encoder &out, const session_db::Database &db, const DigestTable &table)
{
    const auto count =
        static_cast<std::uint64_t>(db.queryInteger(std::string("SELECT count(*) FROM ") + table.name));
    const std::string from = std::string(" FROM ") + table.name + " ORDER BY " + table.order_by;
    if (table.streamed == nullptr || db.textEncoding() != "UTF-8") {
        Statement rows = db.prepare(std::string("SELECT ") + table.columns + from);
        out.table(table.name, count, rows);
        return count;
    }
    // The streamed column is selected as its type only (SQLite then reads none of its
    // content) and read through the rowid, which comes last.
    std::vector<std::string> columns;
    for (std::string_view rest = table.columns; !rest.empty();) {
        const std::size_t comma = rest.find(", ");
        columns.emplace_back(rest.substr(0, comma));
        rest = comma == std::string_view::npos ? std::string_view() : rest.substr(comma + 2);
    }
    const auto streamed = static_cast<int>(
        std::find(columns.begin(), columns.end(), std::string(table.streamed)) - columns.begin());
    if (streamed == static_cast<int>(columns.size()))
        throw std::logic_error(std::string("raw table '") + table.name + "' has no column " + table.streamed);
    std::string select = "SELECT ";
    for (std::size_t i = 0; i < columns.size(); ++i)
        select += (i == static_cast<std::size_t>(streamed) ? "typeof(" + columns[i] + ")" : columns[i]) + ", ";
    Statement rows = db.prepare(select + "rowid" + from);
    Statement small;  // a streamed column that holds a number or NULL is read as it is
    const int rowid_column = static_cast<int>(columns.size());
    out.bytes(table.name);
    out.u64(count);
    while (rows.step()) {
        for (int column = 0; column < rowid_column; ++column) {
            if (column != streamed) {
                out.value(rows, column);
                continue;
            }
            const std::string_view type = rows.textView(column);
            const std::int64_t rowid = rows.integer(rowid_column);
            if (type == "text" || type == "blob") {
                session_db::ValueReader reader(db, table.name, table.streamed, rowid);
                out.value(type == "text" ? session_db::ValueType::Text : session_db::ValueType::Blob, reader);
                continue;
            }
            small = db.prepare(std::string("SELECT ") + table.streamed + " FROM " + table.name + " WHERE rowid = ?1");
            small.bindInteger(1, rowid);
            if (!small.step())
                throw SessionError("session '" + db.path() + "': row " + std::to_string(rowid) + " of " +
                                   table.name + " vanished while it was read");
            out.value(small, 0);
        }
    }
    return count;
}

std::string rawDataSha256(const session_db::Database &db)
{
    const session_db::ReadSnapshot snapshot(db);
    session_encoding::Encoder out;
    out.bytes(kEncoding.data(), kEncoding.size());
    for (const DigestTable &table : digestTables(schemaVersionOf(db)))
        encodeWholeTable(out, db, table);
    return out.finish();
}

} // namespace starbench::session_digest
