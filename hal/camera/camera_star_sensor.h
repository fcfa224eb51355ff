#pragma once

#include "hal/api/clock.h"
#include "hal/api/star_sensor.h"
#include "hal/camera/camera_config.h"
#include "hal/camera/frame_conversion.h"

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>

namespace starbench::hal {

class CameraCapture;

// A bench camera as the star sensor, through OpenCV's VideoCapture (docs/CAMERA.md): a
// V4L2 device, a GStreamer pipeline, a video file or an image sequence. Frames are
// 16-bit mono; an 8-bit camera's are scaled by 257 and info().adc_bits says 8. A window
// is a full capture, cropped. Exposure and gain go to CAP_PROP_EXPOSURE and
// CAP_PROP_GAIN; a device that refuses them throws DeviceFault. Timestamps are on the
// bench clock: the time the frame arrived less half the exposure. A camera has no
// attitude output: the attitude calls throw DeviceFault. Frames carry no truth.
// Thread-safe: every method locks one mutex.
class CameraStarSensor final : public StarSensor {
public:
    // Opens the source and reads its first frame, which sets the detector size and the
    // bit depth. Throws std::invalid_argument naming a bad configuration field, and
    // DeviceFault naming the source when it cannot be opened, gives no frame, or refuses
    // a configured exposure or gain.
    CameraStarSensor(CameraConfig config, std::shared_ptr<Clock> clock);
    ~CameraStarSensor() override;

    SensorInfo info() const override;
    void setExposure(double exposure_ms) override;
    double exposureMs() const override;
    void setGain(double gain_e_per_adu) override;
    double gainEPerAdu() const override;
    Frame captureFull() override;
    Frame captureWindow(const PixelWindow &window) override;
    double temperatureC() const override;  // the configured temperature_c: VideoCapture cannot read one

    void setAttitudeRate(double rate_hz) override;  // DeviceFault: no attitude output
    double attitudeRateHz() const override;         // 0
    AttitudeSample nextAttitude() override;         // DeviceFault: no attitude output

    const CameraConfig &config() const { return config_; }

private:
    // The next frame and its mid-exposure time; the caller holds mutex_.
    MonoFrame16 nextFrame(double &timestamp_s);
    double exposureUnitsPerMs() const;

    const CameraConfig config_;
    const std::shared_ptr<Clock> clock_;
    mutable std::mutex mutex_;
    std::unique_ptr<CameraCapture> capture_;
    SensorInfo info_;
    int source_bits_ = 16;  // what the camera delivers: 8 or 16
    double exposure_ms_ = 0.0;
    double gain_e_per_adu_ = 1.0;
    std::uint64_t captures_ = 0;
    // The frame read at open: the first capture of a recording (a live camera's is dropped).
    std::optional<MonoFrame16> first_frame_;
    double first_frame_s_ = 0.0;
};

// Opens a camera as the star sensor (same exceptions as the constructor).
std::unique_ptr<CameraStarSensor> openCameraSensor(const CameraConfig &config, std::shared_ptr<Clock> clock);

} // namespace starbench::hal
