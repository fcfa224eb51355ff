#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace starbench::hal {

// Which OpenCV VideoCapture backend opens the source (docs/CAMERA.md).
enum class CameraApi {
    Any,        // let OpenCV pick
    V4l2,       // Video4Linux2: /dev/videoN or a device index
    Gstreamer,  // a GStreamer pipeline ending in appsink
    Ffmpeg,     // a video file or stream
    Images,     // an image sequence such as frames/frame_%03d.png
};

// "any", "v4l2", "gstreamer", "ffmpeg", "images".
std::string_view cameraApiName(CameraApi api);
// The API of that name; std::nullopt for any other text.
std::optional<CameraApi> cameraApiFromName(std::string_view name);
// "any, v4l2, gstreamer, ffmpeg, images": for messages.
std::string knownCameraApis();
// The API of that name; throws DeviceFault naming the camera `source` and the known
// names for any other text.
CameraApi parseCameraApi(std::string_view name, const std::string &source);

// A camera used as the star sensor: where its frames come from and what the bench knows
// about it that the camera cannot report.
struct CameraConfig {
    // The source: a device index (device_index set), or a /dev/videoN path, a GStreamer
    // pipeline, a video file or an image-sequence pattern (source).
    std::optional<int> device_index;
    std::string source;
    CameraApi api = CameraApi::Any;
    double field_of_view_deg = 0.0;  // across the columns; required, a camera cannot report it
    // Requested at open; when absent the device's own value is kept (docs/CAMERA.md).
    std::optional<double> exposure_ms;
    std::optional<double> gain_e_per_adu;
    // Requested frame size, for devices with several modes.
    std::optional<int> width_px;
    std::optional<int> height_px;
    // CAP_PROP_EXPOSURE units per millisecond; absent: 10 on V4L2 (100 us units), else 1.
    std::optional<double> exposure_units_per_ms;
    // Bits a 16-bit device really digitises (e.g. 12 for a 12-bit sensor in Y16); absent: 16.
    std::optional<int> adc_bits;
    double temperature_c = 20.0;  // reported as the sensor temperature: VideoCapture cannot read it

    // "camera /dev/video0 (v4l2)", "camera 0 (any)": names the source in every message.
    std::string describe() const;
    // Throws std::invalid_argument naming the first field that is missing or out of range.
    void validate() const;
};

} // namespace starbench::hal
