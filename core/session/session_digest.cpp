#include "core/session/session_digest.h"

#include "core/session/sha256.h"

#include <array>
#include <bit>
#include <cstdint>
#include <cstring>

namespace starbench::session_digest {
namespace {

using session_db::Statement;
using session_db::ValueType;

// A table as the digest reads it: its columns in this order, its rows in key order.
struct DigestTable {
    const char *name;
    const char *columns;
    const char *order_by;
};

const std::array<DigestTable, 7> kTables = {{
    {"header",
     "id, operator_name, uut_model, uut_serial, uut_firmware, software_version, created_utc, procedure, "
     "bench_json, plan_json, run_options_json",
     "id"},
    {"equipment", "position, name, serial, calibration_due", "position"},
    {"steps",
     "step_index, status, attempts, reason, readback_rotation_deg, readback_tilt_deg, started_s, finished_s",
     "step_index"},
    {"captures",
     "step_index, capture_index, timestamp_s, frame_sequence, x_px, y_px, energy_adu, peak_adu, snr, flags, "
     "has_truth, truth_star_x_px, truth_star_y_px, truth_table_rotation_deg, truth_table_tilt_deg, "
     "window_x, window_y, window_width, window_height, window_pixels",
     "step_index, capture_index"},
    {"attitudes",
     "step_index, sample_index, timestamp_s, q_w, q_x, q_y, q_z, star_count, valid, has_true_q, "
     "true_q_w, true_q_x, true_q_y, true_q_z",
     "step_index, sample_index"},
    {"environment",
     "id, step_index, timestamp_s, temperature_c, relative_humidity_pct, pressure_hpa, sensor_temperature_c, "
     "in_range",
     "id"},
    {"events", "id, step_index, timestamp_s, utc, level, text", "id"},
}};

// Buffers the encoding so the hash sees large blocks, not one call per field.
class Encoder {
public:
    void u8(std::uint8_t value) { buffer_.push_back(static_cast<char>(value)); }
    void u64(std::uint64_t value)
    {
        for (int shift = 0; shift < 64; shift += 8)
            u8(static_cast<std::uint8_t>(value >> shift)); // little-endian on every host
        flushIfFull();
    }
    void bytes(const void *data, std::size_t size)
    {
        u64(size);
        buffer_.append(static_cast<const char *>(data), size);
        flushIfFull();
    }
    std::string finish()
    {
        flush();
        return hash_.hex();
    }

private:
    void flushIfFull()
    {
        if (buffer_.size() >= kBlock)
            flush();
    }
    void flush()
    {
        hash_.add(buffer_.data(), buffer_.size());
        buffer_.clear();
    }
    static constexpr std::size_t kBlock = 1 << 16;
    Sha256 hash_;
    std::string buffer_;
};

enum ValueTag : std::uint8_t { kNull = 0, kInteger = 1, kReal = 2, kText = 3, kBlob = 4 };

void encodeValue(Encoder &out, const Statement &row, int column)
{
    switch (row.columnType(column)) {
    case ValueType::Null:
        out.u8(kNull);
        break;
    case ValueType::Integer:
        out.u8(kInteger);
        out.u64(static_cast<std::uint64_t>(row.integer(column)));
        break;
    case ValueType::Real:
        out.u8(kReal);
        out.u64(std::bit_cast<std::uint64_t>(row.real(column)));
        break;
    case ValueType::Text: {
        out.u8(kText);
        const std::string text = row.text(column);
        out.bytes(text.data(), text.size());
        break;
    }
    case ValueType::Blob: {
        out.u8(kBlob);
        const auto blob = row.blob(column);
        out.bytes(blob.data(), blob.size());
        break;
    }
    }
}

} // namespace

std::string rawDataSha256(const session_db::Database &db)
{
    const session_db::ReadSnapshot snapshot(db);
    Encoder out;
    out.bytes(kEncoding.data(), kEncoding.size());
    for (const DigestTable &table : kTables) {
        out.bytes(table.name, std::strlen(table.name));
        out.u64(
            static_cast<std::uint64_t>(db.queryInteger(std::string("SELECT count(*) FROM ") + table.name)));
        Statement rows = db.prepare(std::string("SELECT ") + table.columns + " FROM " + table.name +
                                    " ORDER BY " + table.order_by);
        const int columns = rows.columnCount();
        while (rows.step()) {
            for (int column = 0; column < columns; ++column)
                encodeValue(out, rows, column);
        }
    }
    return out.finish();
}

} // namespace starbench::session_digest
