#include "core/session/capture_columns.h"

#include <array>
#include <bit>
#include <cmath>
#include <type_traits>
#include <utility>

namespace starbench::session_schema {
namespace {

using session_db::Statement;
using session_db::ValueType;

// Window pixels as the file keeps them: little-endian uint16, row-major.
void bindPixels(Statement &statement, int index, const std::vector<std::uint16_t> &pixels)
{
    if (pixels.empty()) {
        statement.bindNull(index);
        return;
    }
    if constexpr (std::endian::native == std::endian::little) {
        statement.bindBlob(index, pixels.data(), pixels.size() * sizeof(std::uint16_t));
    } else {
        std::vector<std::uint8_t> bytes(pixels.size() * 2);
        for (std::size_t i = 0; i < pixels.size(); ++i) {
            bytes[2 * i] = static_cast<std::uint8_t>(pixels[i] & 0xffu);
            bytes[2 * i + 1] = static_cast<std::uint8_t>(pixels[i] >> 8);
        }
        statement.bindBlob(index, bytes.data(), bytes.size());
    }
}

void readPixels(const Statement &row, int column, CaptureRecord &r)
{
    if (row.columnType(column) != ValueType::Blob)
        return;
    const auto bytes = row.blob(column);
    const auto expected =
        static_cast<std::size_t>(r.window_width) * static_cast<std::size_t>(r.window_height) * 2;
    if (bytes.size() != expected)
        throw CaptureColumnDamaged("capture " + std::to_string(r.capture_index) + " of step " +
                                   std::to_string(r.step_index) + " has " + std::to_string(bytes.size()) +
                                   " bytes of window pixels, its window " + std::to_string(expected));
    r.window_pixels.resize(bytes.size() / 2);
    for (std::size_t i = 0; i < r.window_pixels.size(); ++i) {
        const auto low = std::to_integer<std::uint16_t>(bytes[2 * i]);
        const auto high = std::to_integer<std::uint16_t>(bytes[2 * i + 1]);
        r.window_pixels[i] = static_cast<std::uint16_t>(low | (high << 8));
    }
}

constexpr const char *kInteger = "INTEGER NOT NULL";
constexpr const char *kReal = "REAL";

template <auto field> using FieldType = std::remove_cvref_t<decltype(std::declval<CaptureRecord &>().*field)>;

// An integer field, stored as SQLite's 64-bit integer (an unsigned 64-bit one in two's
// complement above 2^63).
template <auto field>
constexpr CaptureColumn integerColumn(const char *name, const char *declaration, const char *csv_name)
{
    return {name,
            declaration,
            1,
            [](Statement &s, int i, const CaptureRecord &r) {
                s.bindInteger(i, static_cast<std::int64_t>(r.*field));
            },
            [](const Statement &s, int i, CaptureRecord &r) {
                r.*field = static_cast<FieldType<field>>(s.integer(i));
            },
            csv_name,
            csv_name ? CsvPlace::BeforeStep : CsvPlace::None,
            [](const CaptureRecord &r) -> CsvCell {
                if constexpr (std::is_same_v<FieldType<field>, std::uint64_t>)
                    return r.*field;
                else
                    return static_cast<std::int64_t>(r.*field);
            }};
}

// A real field; NaN is stored as NULL.
template <double CaptureRecord::*field> constexpr CaptureColumn realColumn(const char *name)
{
    return {name,
            kReal,
            1,
            [](Statement &s, int i, const CaptureRecord &r) { s.bindReal(i, r.*field); },
            [](const Statement &s, int i, CaptureRecord &r) { r.*field = s.real(i); },
            name,
            CsvPlace::BeforeStep,
            [](const CaptureRecord &r) -> CsvCell { return r.*field; }};
}

// A field of the simulator's truth: NULL, and an empty CSV field, for a capture without
// one; read after has_truth, which says whether there is one.
template <double CaptureTruthRecord::*field>
constexpr CaptureColumn truthColumn(const char *name, const char *csv_name)
{
    return {name,
            kReal,
            1,
            [](Statement &s, int i, const CaptureRecord &r) {
                if (r.truth)
                    s.bindReal(i, (*r.truth).*field);
                else
                    s.bindNull(i);
            },
            [](const Statement &s, int i, CaptureRecord &r) {
                if (r.truth)
                    (*r.truth).*field = s.real(i);
            },
            csv_name,
            CsvPlace::BeforeStep,
            [](const CaptureRecord &r) -> CsvCell {
                if (!r.truth)
                    return std::monostate{};
                return (*r.truth).*field;
            }};
}

// The table's readback with the capture (schema version 3): NaN (NULL) where the table
// reported none, which the CSV leaves empty.
template <double CaptureRecord::*field>
constexpr CaptureColumn readbackColumn(const char *name, const char *csv_name)
{
    return {name,
            kReal,
            3,
            [](Statement &s, int i, const CaptureRecord &r) { s.bindReal(i, r.*field); },
            [](const Statement &s, int i, CaptureRecord &r) { r.*field = s.real(i); },
            csv_name,
            CsvPlace::AfterStep,
            [](const CaptureRecord &r) -> CsvCell {
                if (!std::isfinite(r.*field))
                    return std::monostate{};
                return r.*field;
            }};
}

// The columns in table order; units are in the names. A new column goes at the end, with
// the schema version that adds it.
constexpr std::array kColumns = {
    integerColumn<&CaptureRecord::step_index>("step_index", "INTEGER NOT NULL REFERENCES steps (step_index)",
                                              "step"),
    integerColumn<&CaptureRecord::capture_index>("capture_index", kInteger, "capture"),
    realColumn<&CaptureRecord::timestamp_s>("timestamp_s"),
    integerColumn<&CaptureRecord::frame_sequence>("frame_sequence", kInteger, "frame_sequence"),
    realColumn<&CaptureRecord::x_px>("x_px"),
    realColumn<&CaptureRecord::y_px>("y_px"),
    realColumn<&CaptureRecord::energy_adu>("energy_adu"),
    realColumn<&CaptureRecord::peak_adu>("peak_adu"),
    realColumn<&CaptureRecord::snr>("snr"),
    integerColumn<&CaptureRecord::flags>("flags", kInteger, "flags"),
    CaptureColumn{"has_truth", "INTEGER NOT NULL CHECK (has_truth IN (0, 1))", 1,
                  [](Statement &s, int i, const CaptureRecord &r) { s.bindInteger(i, r.truth ? 1 : 0); },
                  [](const Statement &s, int i, CaptureRecord &r) {
                      if (s.integer(i) != 0)
                          r.truth = CaptureTruthRecord{};
                  },
                  nullptr, CsvPlace::None, nullptr},
    truthColumn<&CaptureTruthRecord::star_x_px>("truth_star_x_px", "truth_x_px"),
    truthColumn<&CaptureTruthRecord::star_y_px>("truth_star_y_px", "truth_y_px"),
    truthColumn<&CaptureTruthRecord::table_rotation_deg>("truth_table_rotation_deg", "truth_rotation_deg"),
    truthColumn<&CaptureTruthRecord::table_tilt_deg>("truth_table_tilt_deg", "truth_tilt_deg"),
    integerColumn<&CaptureRecord::window_x>("window_x", kInteger, nullptr),
    integerColumn<&CaptureRecord::window_y>("window_y", kInteger, nullptr),
    integerColumn<&CaptureRecord::window_width>("window_width", kInteger, nullptr),
    integerColumn<&CaptureRecord::window_height>("window_height", kInteger, nullptr),
    CaptureColumn{"window_pixels", "BLOB", 1,
                  [](Statement &s, int i, const CaptureRecord &r) { bindPixels(s, i, r.window_pixels); },
                  readPixels, nullptr, CsvPlace::None, nullptr},
    readbackColumn<&CaptureRecord::readback_rotation_deg>("readback_rotation_deg",
                                                          "capture_readback_rotation_deg"),
    readbackColumn<&CaptureRecord::readback_tilt_deg>("readback_tilt_deg", "capture_readback_tilt_deg"),
};

} // namespace

std::span<const CaptureColumn> captureTable()
{
    return kColumns;
}

std::vector<const CaptureColumn *> captureColumnsOf(int version)
{
    std::vector<const CaptureColumn *> columns;
    for (const CaptureColumn &column : kColumns) {
        if (column.since_version <= version)
            columns.push_back(&column);
    }
    return columns;
}

std::string captureColumnList(int version)
{
    std::string list;
    for (const CaptureColumn *column : captureColumnsOf(version))
        list += (list.empty() ? "" : ", ") + std::string(column->name);
    return list;
}

std::string captureColumnOrNull(std::string_view name, int version)
{
    for (const CaptureColumn *column : captureColumnsOf(version)) {
        if (name == column->name)
            return column->name;
    }
    return "NULL";
}

std::string captureTableSql()
{
    std::string sql = "CREATE TABLE captures (\n";
    for (const CaptureColumn *column : captureColumnsOf(1))
        sql += "    " + std::string(column->name) + " " + column->declaration + ",\n";
    return sql + "    PRIMARY KEY (step_index, capture_index)\n);\n";
}

std::string captureColumnsAddedSql(int version)
{
    std::string sql;
    for (const CaptureColumn &column : kColumns) {
        if (column.since_version == version)
            sql += "ALTER TABLE captures ADD COLUMN " + std::string(column.name) + " " + column.declaration +
                   ";\n";
    }
    return sql;
}

} // namespace starbench::session_schema
