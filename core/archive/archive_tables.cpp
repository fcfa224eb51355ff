#include "core/archive/archive_tables.h"

#include "core/session/session_digest.h"

#include <stdexcept>

namespace starbench::archive {
namespace {

using K = ColumnKind;

const std::vector<ArchiveTable> kTables = {
    {"header",
     {{"id", K::Integer},
      {"operator_name", K::Text},
      {"uut_model", K::Text},
      {"uut_serial", K::Text},
      {"uut_firmware", K::Text},
      {"software_version", K::Text},
      {"created_utc", K::Text},
      {"procedure", K::Text},
      {"bench_json", K::Text},
      {"plan_json", K::Text},
      {"run_options_json", K::Text}},
     "id"},
    {"equipment",
     {{"position", K::Integer}, {"name", K::Text}, {"serial", K::Text}, {"calibration_due", K::Text}},
     "position"},
    {"steps",
     {{"step_index", K::Integer},
      {"status", K::Text},
      {"attempts", K::Integer},
      {"reason", K::Text},
      {"readback_rotation_deg", K::Real},
      {"readback_tilt_deg", K::Real},
      {"started_s", K::Real},
      {"finished_s", K::Real}},
     "step_index"},
    {"captures",
     {{"step_index", K::Integer},
      {"capture_index", K::Integer},
      {"timestamp_s", K::Real},
      {"frame_sequence", K::Integer},
      {"x_px", K::Real},
      {"y_px", K::Real},
      {"energy_adu", K::Real},
      {"peak_adu", K::Real},
      {"snr", K::Real},
      {"flags", K::Integer},
      {"has_truth", K::Integer},
      {"truth_star_x_px", K::Real},
      {"truth_star_y_px", K::Real},
      {"truth_table_rotation_deg", K::Real},
      {"truth_table_tilt_deg", K::Real},
      {"window_x", K::Integer},
      {"window_y", K::Integer},
      {"window_width", K::Integer},
      {"window_height", K::Integer},
      {"window_pixels", K::Blob},
      {"readback_rotation_deg", K::Real},
      {"readback_tilt_deg", K::Real}},
     "step_index, capture_index"},
    {"attitudes",
     {{"step_index", K::Integer},
      {"sample_index", K::Integer},
      {"timestamp_s", K::Real},
      {"q_w", K::Real},
      {"q_x", K::Real},
      {"q_y", K::Real},
      {"q_z", K::Real},
      {"star_count", K::Integer},
      {"valid", K::Integer},
      {"has_true_q", K::Integer},
      {"true_q_w", K::Real},
      {"true_q_x", K::Real},
      {"true_q_y", K::Real},
      {"true_q_z", K::Real},
      {"readback_rotation_deg", K::Real},
      {"readback_tilt_deg", K::Real}},
     "step_index, sample_index"},
    {"environment",
     {{"id", K::Integer},
      {"step_index", K::Integer},
      {"timestamp_s", K::Real},
      {"temperature_c", K::Real},
      {"relative_humidity_pct", K::Real},
      {"pressure_hpa", K::Real},
      {"sensor_temperature_c", K::Real},
      {"in_range", K::Integer}},
     "id"},
    {"events",
     {{"id", K::Integer},
      {"step_index", K::Integer},
      {"timestamp_s", K::Real},
      {"utc", K::Text},
      {"level", K::Text},
      {"text", K::Text}},
     "id"},
    {"chain",
     {{"seq", K::Integer},
      {"kind", K::Text},
      {"step_index", K::Integer},
      {"environment_last_id", K::Integer},
      {"events_last_id", K::Integer},
      {"sha256", K::Text}},
     "seq",
     false},
    {"analyses",
     {{"id", K::Integer},
      {"procedure", K::Text},
      {"options_json", K::Text},
      {"result_json", K::Text},
      {"software_version", K::Text},
      {"created_utc", K::Text}},
     "id",
     false},
    {"closure",
     {{"id", K::Integer}, {"sha256", K::Text}, {"digest_encoding", K::Text}, {"closed_utc", K::Text}},
     "id",
     false},
};

} // namespace

std::span<const ArchiveTable> archiveTables()
{
    return kTables;
}

const ArchiveTable &archiveTable(std::string_view name)
{
    for (const ArchiveTable &t : kTables)
        if (t.name == name)
            return t;
    throw std::logic_error("no archive table '" + std::string(name) + "'");
}

std::vector<ArchiveColumn> columnsOf(const ArchiveTable &table, int version)
{
    if (!table.raw)
        return table.columns;
    // The digest's own list of the file's columns in this version decides which are there.
    const std::string digest_columns = session_digest::digestTable(table.name, version).columns;
    std::vector<ArchiveColumn> out;
    for (std::string_view rest = digest_columns; !rest.empty();) {
        const std::size_t comma = rest.find(", ");
        const std::string_view name = rest.substr(0, comma);
        bool found = false;
        for (const ArchiveColumn &c : table.columns) {
            if (c.name == name) {
                out.push_back(c);
                found = true;
            }
        }
        if (!found)
            throw std::logic_error("archive table '" + table.name + "' lacks column " + std::string(name));
        rest = comma == std::string_view::npos ? std::string_view() : rest.substr(comma + 2);
    }
    return out;
}

std::string columnList(const ArchiveTable &table, int version)
{
    std::string out;
    for (const ArchiveColumn &c : columnsOf(table, version))
        out += (out.empty() ? "" : ", ") + c.name;
    return out;
}

} // namespace starbench::archive
