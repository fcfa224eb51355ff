#pragma once

#include "hal/api/clock.h"
#include "hal/api/star_sensor.h"
#include "hal/camera/genicam_config.h"
#include "hal/camera/genicam_device.h"
#include "hal/camera/genicam_pixels.h"

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace starbench::hal {

// A GenICam camera (GigE Vision, USB3 Vision) as the star sensor, through Aravis
// (docs/CAMERA.md). The settings go to the standard features: PixelFormat, Binning*,
// OffsetX/OffsetY/Width/Height, ExposureTime (or ExposureTimeAbs), Gain (or GainRaw),
// AcquisitionFrameRate and the Trigger* features; each write is checked against the
// device's limits and read back, and a refusal is a DeviceFault naming the feature.
// Pixels are in the camera's ADU (Mono8 0 .. 255, 12-bit formats 0 .. 4095); info()
// gives the format's bits and its top as the saturation level. A window is a full frame,
// cropped. Timestamps are the device's, carried onto the bench clock (DeviceClockMap):
// mid-exposure. Incomplete buffers are counted and skipped, never delivered. A camera
// has no attitude output: the attitude calls throw DeviceFault. Thread-safe: every
// method locks one mutex.
class GenicamStarSensor final : public StarSensor {
public:
    // Opens the camera, applies the configuration and starts its stream. Throws
    // std::invalid_argument naming a bad configuration field, and DeviceFault naming the
    // camera and the feature it refuses (unreachable when no camera answers).
    GenicamStarSensor(GenicamConfig config, std::shared_ptr<Clock> clock);
    ~GenicamStarSensor() override;

    SensorInfo info() const override;
    void setExposure(double exposure_ms) override;
    double exposureMs() const override;
    // e-/ADU: writes Gain (or GainRaw) for that conversion gain through conversion_gain,
    // inside the device's limits; the value read back sets gainEPerAdu() (docs/CAMERA.md).
    void setGain(double gain_e_per_adu) override;
    double gainEPerAdu() const override;  // conversion_gain at the device's gain
    double deviceGain() const;            // Gain (or GainRaw) as read back, in the camera's units
    Frame captureFull() override;
    Frame captureWindow(const PixelWindow &window) override;
    double temperatureC() const override;  // DeviceTemperature, else the configured temperature_c

    void setAttitudeRate(double rate_hz) override;  // DeviceFault: no attitude output
    double attitudeRateHz() const override;         // 0
    AttitudeSample nextAttitude() override;         // DeviceFault: no attitude output

    // has_link; frames_good: complete frames; frames_bad (bad_truncated): incomplete
    // buffers skipped; frames_dropped: underruns and frame ids that never came;
    // latency_ms: the latest frame's, arrival less its mapped exposure end.
    SensorLinkStatus linkStatus() const override;
    GenicamStreamCounters counters() const;
    // "genicam ID (GigEVision 127.0.0.1) Mono16 2048 x 2048: 120 frames, 0 incomplete
    // skipped (last: -), 0 underruns, 0 missing frames, packets 0 missing, 0 resend
    // requests, 0 resent": for the run's record.
    std::string describeLink() const;
    // Each setting applied at open (and since), with the device's reply and limits.
    std::vector<GenicamFeatureReply> replies() const;
    const GenicamDeviceInfo &device() const { return device_->info(); }
    const GenicamConfig &config() const { return config_; }
    std::string pixelFormat() const { return pixel_format_; }
    // The device's own stamp (ns) of the latest frame a capture returned; 0 when the device
    // does not stamp. Frame::timestamp_s is this stamp carried onto the bench clock.
    std::uint64_t lastDeviceTimestampNs() const;

private:
    void applyConfiguration();
    void applyTrigger();
    // The next complete frame for a capture requested now; the caller holds mutex_.
    GenicamImage nextFrame(double &timestamp_s);
    GenicamFeatureReply record(GenicamFeatureReply reply);  // the caller holds mutex_

    const GenicamConfig config_;
    const std::shared_ptr<Clock> clock_;
    mutable std::mutex mutex_;
    std::unique_ptr<GenicamDevice> device_;
    SensorInfo info_;
    std::string pixel_format_;
    std::optional<std::string> exposure_feature_;
    std::optional<std::string> gain_feature_;
    std::optional<std::string> temperature_feature_;
    double exposure_ms_ = 0.0;
    double gain_ = 0.0;         // e-/ADU
    double device_gain_ = 0.0;  // the gain feature's value
    std::uint64_t captures_ = 0;
    std::uint64_t last_sequence_ = 0;
    std::uint64_t last_device_timestamp_ns_ = 0;
    double stream_start_s_ = 0.0;
    double last_latency_s_ = 0.0;
    std::string fault_;
    DeviceClockMap clock_map_;
    std::vector<GenicamFeatureReply> replies_;
};

// Opens a GenICam camera as the star sensor (same exceptions as the constructor).
std::unique_ptr<GenicamStarSensor> openGenicamSensor(const GenicamConfig &config, std::shared_ptr<Clock> clock);

} // namespace starbench::hal
