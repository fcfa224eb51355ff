#pragma once

#include "hal/camera/camera_config.h"
#include "hal/camera/frame_conversion.h"

#include <memory>
#include <string>

namespace starbench::hal {

// One OpenCV VideoCapture on a camera source: opened with the configured API preference,
// asked for 16-bit mono where the backend offers it (V4L2's Y16, raw and unconverted),
// each frame handed out as 16-bit mono (frame_conversion.h). No OpenCV type leaves it.
// Not thread-safe: CameraStarSensor serialises every call.
class CameraCapture {
public:
    // Throws DeviceFault naming the source when it cannot be opened.
    explicit CameraCapture(const CameraConfig &config);
    ~CameraCapture();
    CameraCapture(const CameraCapture &) = delete;
    CameraCapture &operator=(const CameraCapture &) = delete;

    // The next frame. Throws DeviceFault naming the source when the grab fails, a
    // sequence has ended or the frame cannot be converted.
    MonoFrame16 read();

    // The controls the sensor maps its settings onto; false when the device refuses.
    bool setExposureUnits(double value);
    bool setGain(double value);
    double exposureUnits() const;  // 0 when the device does not say
    double gain() const;           // 0 when the device does not say

    // A file or an image sequence (it has a frame count), not a live device.
    bool recorded() const;
    std::string backendName() const;  // as OpenCV names it: "V4L2", "GSTREAMER", "CV_IMAGES"...
    const std::string &describe() const { return description_; }

private:
    struct Device;
    std::string description_;
    std::unique_ptr<Device> device_;
};

} // namespace starbench::hal
