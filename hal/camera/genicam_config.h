#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace starbench::hal {

// How a GenICam camera's frames are started (docs/CAMERA.md).
enum class GenicamTrigger {
    FreeRun,   // TriggerMode Off: the camera streams at its frame rate; a capture takes the
               // first frame whose exposure began after the request
    Software,  // TriggerMode On, TriggerSource Software: each capture fires TriggerSoftware
    Hardware,  // TriggerMode On, TriggerSource <trigger_source>: each capture waits for the
               // next frame an external pulse starts
};

// "free-run", "software", "hardware"; std::nullopt for any other text.
std::optional<GenicamTrigger> genicamTriggerFromName(std::string_view name);
std::string_view genicamTriggerName(GenicamTrigger trigger);

// How the camera's gain feature scales its conversion gain (docs/CAMERA.md).
enum class GenicamGainScale {
    Db,      // Gain in dB: the signal per electron grows 10^(dG/20) times, so e-/ADU falls as much
    Linear,  // Gain as a factor (GainRaw on many cameras): e-/ADU falls as 1/G
};

// The camera's conversion gain, e-/ADU, at one setting of its gain feature (from its
// EMVA 1288 sheet or a photon-transfer measurement), and how it moves with the gain.
struct GenicamConversionGain {
    double e_per_adu = 0.0;  // K0, at the device gain at_gain
    double at_gain = 0.0;    // G0, in the camera's gain units
    GenicamGainScale scale = GenicamGainScale::Db;

    // K(G): db K0 * 10^(-(G - G0) / 20); linear K0 * G0 / G. NaN where it has no value
    // (a linear gain of 0 or less).
    double ePerAduAt(double device_gain) const;
    // The device gain G for which K(G) = e_per_adu; NaN for a value of 0 or less.
    double deviceGainFor(double e_per_adu) const;
};

// A region of the sensor in sensor pixels (OffsetX, OffsetY, Width, Height).
struct GenicamRegion {
    int x = 0;
    int y = 0;
    int width = 0;
    int height = 0;
};

// A GenICam camera (GigE Vision or USB3 Vision, through Aravis) used as the star sensor.
struct GenicamConfig {
    // The camera: its Aravis id ("Basler-21234567"), its serial number or its IP address.
    std::string device;
    double field_of_view_deg = 0.0;  // across the columns of the delivered frame; required
    std::optional<double> exposure_ms;  // ExposureTime (or ExposureTimeAbs); absent: the camera's
    std::optional<double> gain;         // Gain (or GainRaw), in the camera's own units; absent: the camera's
    // Required: without it the e-/ADU the noise model and the CRB take would be a guess.
    std::optional<GenicamConversionGain> conversion_gain;
    std::optional<std::string> pixel_format;  // Mono8, Mono12, Mono12p, Mono12Packed, Mono16; absent: the deepest offered
    std::optional<GenicamRegion> region;      // absent: the whole sensor (after binning)
    std::optional<int> binning_horizontal;    // BinningHorizontal
    std::optional<int> binning_vertical;      // BinningVertical
    std::optional<double> frame_rate_hz;      // AcquisitionFrameRate, free-run only
    GenicamTrigger trigger = GenicamTrigger::FreeRun;
    std::string trigger_source = "Line0";     // the input line of a hardware trigger
    int buffer_count = 8;          // the stream's buffer pool: frames held between captures
    int frame_timeout_ms = 2000;   // no complete frame for this long beyond the exposure: a fault
    std::optional<int> packet_size;    // GigE Vision GevSCPSPacketSize; absent: Aravis negotiates it
    std::optional<int> adc_bits;       // bits the sensor digitises when fewer than the format's
    double temperature_c = 20.0;       // reported when the camera has no DeviceTemperature

    // "genicam Aravis-Fake-GV01": names the camera in every message.
    std::string describe() const;
    // Throws json::JsonFieldError of the one shape for the first bad field, the camera as
    // its source: "genicam GV01: exposure_ms: expected a number in 0 .. 10000 ms (0
    // excluded), got -5".
    void validate() const;
};

// The pixel formats the backend reads, deepest first.
inline constexpr const char *kGenicamPixelFormats[] = {"Mono16", "Mono12", "Mono12p", "Mono12Packed", "Mono8"};
// "Mono16, Mono12, Mono12p, Mono12Packed, Mono8": for messages.
std::string knownGenicamPixelFormats();
// The bits of a known format's samples (16, 12 or 8); 0 for an unknown one.
int genicamPixelFormatBits(std::string_view format);

} // namespace starbench::hal
