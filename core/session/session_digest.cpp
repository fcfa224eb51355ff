#include "core/session/session_digest.h"

#include "core/session/session_encoder.h"

#include <array>
#include <cstdint>
#include <stdexcept>

namespace starbench::session_digest {
namespace {

using session_db::Statement;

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

} // namespace

std::span<const DigestTable> digestTables()
{
    return kTables;
}

const DigestTable &digestTable(std::string_view name)
{
    for (const DigestTable &table : kTables) {
        if (name == table.name)
            return table;
    }
    throw std::logic_error("no raw table '" + std::string(name) + "'");
}

std::string rawDataSha256(const session_db::Database &db)
{
    const session_db::ReadSnapshot snapshot(db);
    session_encoding::Encoder out;
    out.bytes(kEncoding.data(), kEncoding.size());
    for (const DigestTable &table : kTables) {
        const auto count =
            static_cast<std::uint64_t>(db.queryInteger(std::string("SELECT count(*) FROM ") + table.name));
        Statement rows = db.prepare(std::string("SELECT ") + table.columns + " FROM " + table.name +
                                    " ORDER BY " + table.order_by);
        out.table(table.name, count, rows);
    }
    return out.finish();
}

} // namespace starbench::session_digest
