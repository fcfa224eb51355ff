#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace starbench::hal {

// The detector's fixed description, as the unit under test reports it.
struct SensorInfo {
    int width_px = 0;
    int height_px = 0;
    double field_of_view_deg = 0.0;  // across the columns
    int adc_bits = 16;
    std::uint16_t saturation_adu = 65535;  // the value a saturated pixel reads (full well or ADC top)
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
};

} // namespace starbench::hal
