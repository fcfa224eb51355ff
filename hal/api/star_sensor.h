#pragma once

#include "hal/api/device_fault.h"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace starbench::hal {

// The detector's fixed description, as the unit under test reports it.
struct SensorInfo {
    int width_px = 0;
    int height_px = 0;
    double field_of_view_deg = 0.0;  // across the columns
    int adc_bits = 16;
    std::uint16_t saturation_adu = 65535;  // the value a saturated pixel reads (full well or ADC top)
    // The sensor sends pixels (captureFull/captureWindow work); false for a sensor heard
    // only through its attitude telemetry.
    bool sends_pixels = true;
    // The sensor reports the star centroids it found in each output (nextReportedStars()
    // works): a telemetry format with a star block.
    bool reports_centroids = false;
};

// The state of the link a star sensor is heard through (telemetry), for the device panel
// and the bench check. A sensor without a link of its own answers the default: has_link false.
struct SensorLinkStatus {
    bool has_link = false;
    bool connected = false;        // the link is open and has not failed
    std::string link;              // "serial /dev/pts/3 115200 8N1"
    double frame_rate_hz = 0.0;    // good frames per second over the link's life
    std::uint64_t frames_good = 0;
    std::uint64_t frames_bad = 0;  // the sum of the reasons below
    std::uint64_t bad_check = 0;
    std::uint64_t bad_length = 0;
    std::uint64_t bad_truncated = 0;
    std::uint64_t bad_layout = 0;
    std::uint64_t bad_value = 0;
    // Frames missing from the stream: gaps between consecutive samples' times of more than
    // a period at the sensor's rate, each counted as the whole periods it lost.
    std::uint64_t frames_dropped = 0;
    double latency_ms = 0.0;       // p99, last byte to sample (time tags: arrival to tag, when tagged)
    std::string fault;             // why the link failed; empty while connected

    // bad / (good + bad), dropped / (good + dropped); 0 before any frame.
    double badShare() const
    {
        const double all = static_cast<double>(frames_good + frames_bad);
        return all > 0 ? static_cast<double>(frames_bad) / all : 0.0;
    }
    double droppedShare() const
    {
        const double all = static_cast<double>(frames_good + frames_dropped);
        return all > 0 ? static_cast<double>(frames_dropped) / all : 0.0;
    }
};

// A region of the detector, in pixels; the first pixel's centre is (0, 0).
struct PixelWindow {
    int x = 0;
    int y = 0;
    int width = 0;
    int height = 0;
};

// What a simulated capture really saw; real sensors leave it empty.
struct FrameTruth {
    bool star_visible = false;   // the (first) star fell on the detector
    double star_x_px = 0.0;      // its noise-free spot centre
    double star_y_px = 0.0;
    double table_rotation_deg = 0.0;  // the table's actual angles at mid-exposure, jitter included
    double table_tilt_deg = 0.0;
};

// A captured frame or window of 16-bit pixels, row major.
struct Frame {
    PixelWindow region;                 // where on the detector these pixels are
    std::vector<std::uint16_t> pixels;  // region.width * region.height values
    double timestamp_s = 0.0;           // mid-exposure, on the bench clock
    std::uint64_t sequence = 0;         // counts captures since the device opened
    std::optional<FrameTruth> truth;    // present only on a simulated bench
};

// One star the sensor located itself and reports, in detector pixels (the first pixel's
// centre is (0, 0), as for a Frame).
struct ReportedStar {
    double x_px = 0.0;
    double y_px = 0.0;
};

// The stars the sensor reports for one output of its stream: the centroids it computed
// from its own exposure, in the order it sends them.
struct ReportedStars {
    double timestamp_s = 0.0;  // mid-exposure, on the bench clock
    std::uint64_t sequence = 0;  // counts the sensor's outputs since the device opened
    std::vector<ReportedStar> stars;
    std::optional<FrameTruth> truth;  // present only on a simulated bench
};

// One output of the sensor's attitude stream: the attitude that maps the star
// simulator's (reference) frame into the sensor frame, Hamilton, scalar first
// (core/geometry/attitude.h), from the stars the sensor identified in one exposure.
struct AttitudeSample {
    double timestamp_s = 0.0;  // mid-exposure, on the bench clock
    double q_w = 1.0;
    double q_x = 0.0;
    double q_y = 0.0;
    double q_z = 0.0;
    int star_count = 0;        // stars used
    bool valid = false;        // false when fewer than two stars could be used
    // The attitude the bench really had (simulated benches only), same convention.
    std::optional<std::array<double, 4>> true_q_wxyz;
};

// The star sensor under test. A capture that fails (a dropped frame, a lost link) throws
// DeviceFault. Threading: every method may be called from any thread; implementations
// serialise access internally.
class StarSensor {
public:
    virtual ~StarSensor() = default;

    virtual SensorInfo info() const = 0;
    virtual void setExposure(double exposure_ms) = 0;  // throws DeviceFault if out of range
    virtual double exposureMs() const = 0;
    virtual void setGain(double gain_e_per_adu) = 0;    // throws DeviceFault if out of range
    virtual double gainEPerAdu() const = 0;
    virtual Frame captureFull() = 0;
    // The window is clipped to the detector; throws DeviceFault when nothing is left.
    virtual Frame captureWindow(const PixelWindow &window) = 0;
    virtual double temperatureC() const = 0;

    // The attitude output stream (5 Hz unless set). nextAttitude() blocks until the next
    // output is due (on a simulated virtual clock: advances it) and returns it.
    virtual void setAttitudeRate(double rate_hz) = 0;  // throws DeviceFault if out of range
    virtual double attitudeRateHz() const = 0;
    virtual AttitudeSample nextAttitude() = 0;

    // The star centroids of the next output of the sensor's stream (the first exposure to
    // begin after the call), as the sensor itself reports them; blocks as nextAttitude().
    // Only where info().reports_centroids; the default (a sensor that sends pixels and
    // leaves centroiding to the bench) throws DeviceFault.
    virtual ReportedStars nextReportedStars()
    {
        throw DeviceFault("the star sensor reports no star centroids of its own");
    }

    // The link the sensor is heard through; the default: no link of its own.
    virtual SensorLinkStatus linkStatus() const { return {}; }
};

} // namespace starbench::hal
