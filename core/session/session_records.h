#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace starbench {

// Who and what a session is about.
struct CalibratedEquipment {
    std::string name;               // "turntable", "collimator", "13-star simulator", ...
    std::string serial;
    std::string calibration_due;    // ISO date, YYYY-MM-DD
};

struct SessionIdentity {
    std::string operator_name;
    std::string uut_model;          // unit under test
    std::string uut_serial;
    std::string uut_firmware;
    std::vector<CalibratedEquipment> equipment;
    std::string software_version;   // of StarBench
    std::string created_utc;        // ISO 8601
};

// Flags of one capture.
enum CaptureFlag : std::uint32_t {
    kCaptureLost = 1u << 0,       // no spot above the threshold in the window
    kCaptureSaturated = 1u << 1,  // a pixel of the spot at the saturation value
    kCaptureEdge = 1u << 2,       // the spot touches the window's edge
    // The centroid is the one the sensor reported (its telemetry's star block), not one
    // the bench measured from pixels: no energy, peak or SNR (0) and no window image.
    kCaptureReported = 1u << 3,
};

// The simulator's truth of a capture, where the bench is simulated.
struct CaptureTruthRecord {
    double star_x_px = 0.0;
    double star_y_px = 0.0;
    double table_rotation_deg = 0.0;
    double table_tilt_deg = 0.0;
};

// One windowed capture and its centroid.
struct CaptureRecord {
    int step_index = 0;
    int capture_index = 0;          // 0.. within the step
    double timestamp_s = 0.0;       // mid-exposure, bench clock
    std::uint64_t frame_sequence = 0;
    double x_px = 0.0;              // centroid, detector pixels (NaN when lost)
    double y_px = 0.0;
    double energy_adu = 0.0;        // signal above background
    double peak_adu = 0.0;
    double snr = 0.0;
    std::uint32_t flags = 0;        // CaptureFlag bits
    std::optional<CaptureTruthRecord> truth;
    // Optional window image: region and pixels (empty unless the run keeps images).
    int window_x = 0, window_y = 0, window_width = 0, window_height = 0;
    std::vector<std::uint16_t> window_pixels;
    // The turntable's readback taken with the capture (schema version 3); NaN where the
    // table reported no position, and in files of older versions.
    double readback_rotation_deg = std::numeric_limits<double>::quiet_NaN();
    double readback_tilt_deg = std::numeric_limits<double>::quiet_NaN();
};

// What an analysis reads of one capture: its centroid, energy, flags and the table's
// readback, without its window image or the simulator's truth.
struct CaptureCentroid {
    int step_index = 0;
    int capture_index = 0;
    double x_px = 0.0;              // NaN when lost
    double y_px = 0.0;
    double energy_adu = 0.0;
    std::uint32_t flags = 0;        // CaptureFlag bits
    double readback_rotation_deg = std::numeric_limits<double>::quiet_NaN();  // NaN: none reported
    double readback_tilt_deg = std::numeric_limits<double>::quiet_NaN();
    double timestamp_s = std::numeric_limits<double>::quiet_NaN();  // mid-exposure, bench clock
};

// One output of the sensor's attitude stream.
struct AttitudeRecord {
    int step_index = 0;
    int sample_index = 0;
    double timestamp_s = 0.0;
    std::array<double, 4> q_wxyz{1.0, 0.0, 0.0, 0.0};
    int star_count = 0;
    bool valid = false;
    std::optional<std::array<double, 4>> true_q_wxyz;
    // The turntable's readback at the sample's time (schema version 3); NaN where the
    // table reported none, and in files of older versions.
    double readback_rotation_deg = std::numeric_limits<double>::quiet_NaN();
    double readback_tilt_deg = std::numeric_limits<double>::quiet_NaN();
};

enum class StepStatus { Done, Skipped, Failed };

// "done", "skipped", "failed": the names a session file stores.
std::string stepStatusName(StepStatus status);
std::optional<StepStatus> stepStatusFromName(std::string_view name);

// How one step of the plan ended.
struct StepOutcome {
    int step_index = 0;
    StepStatus status = StepStatus::Done;
    int attempts = 1;
    std::string reason;                  // why it was retried, skipped or failed
    double readback_rotation_deg = 0.0;  // table position when settled
    double readback_tilt_deg = 0.0;
    double started_s = 0.0;              // bench clock
    double finished_s = 0.0;
};

struct EnvironmentRecord {
    double timestamp_s = 0.0;   // bench clock
    double temperature_c = 0.0;
    double relative_humidity_pct = 0.0;
    double pressure_hpa = 0.0;
    double sensor_temperature_c = 0.0;
    bool in_range = true;       // within the run's lab-condition limits
};

enum class EventLevel { Info, Warning, Error };

// "info", "warning", "error".
std::string eventLevelName(EventLevel level);
std::optional<EventLevel> eventLevelFromName(std::string_view name);

struct EventRecord {
    double timestamp_s = 0.0;   // bench clock
    std::string utc;            // ISO 8601 wall time
    EventLevel level = EventLevel::Info;
    std::string text;
};

// One analysis of the session's raw data: what produced it and what it found.
struct AnalysisRecord {
    int id = 0;                 // assigned by the store, 1..
    std::string procedure;      // "te-single", ..., "acceptance"
    std::string options_json;
    std::string result_json;
    std::string software_version;
    std::string created_utc;
};

// Everything of one step, committed together.
struct StepRecords {
    StepOutcome outcome;
    std::vector<CaptureRecord> captures;
    std::vector<AttitudeRecord> attitudes;
    std::vector<EnvironmentRecord> environment;
    std::vector<EventRecord> events;
};

} // namespace starbench
