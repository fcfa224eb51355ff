#include "hal/camera/camera_capture.h"

#include "hal/api/device_fault.h"

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include <stdexcept>

namespace starbench::hal {
namespace {

int apiPreference(CameraApi api)
{
    switch (api) {
    case CameraApi::Any: return cv::CAP_ANY;
    case CameraApi::V4l2: return cv::CAP_V4L2;
    case CameraApi::Gstreamer: return cv::CAP_GSTREAMER;
    case CameraApi::Ffmpeg: return cv::CAP_FFMPEG;
    case CameraApi::Images: return cv::CAP_IMAGES;
    }
    return cv::CAP_ANY;
}

int fourccOf(const char code[5]) { return cv::VideoWriter::fourcc(code[0], code[1], code[2], code[3]); }

} // namespace

struct CameraCapture::Device {
    cv::VideoCapture capture;
    // V4L2 in raw mode: frames arrive as the driver's bytes, in this format.
    enum class RawFormat { None, Y16, Grey } raw = RawFormat::None;
    int width_px = 0;   // the negotiated size, for raw frames
    int height_px = 0;
};

CameraCapture::CameraCapture(const CameraConfig &config)
    : description_(config.describe()), device_(std::make_unique<Device>())
{
    cv::VideoCapture &cap = device_->capture;
    try {
        const bool opened = config.device_index ? cap.open(*config.device_index, apiPreference(config.api))
                                                : cap.open(config.source, apiPreference(config.api));
        if (!opened || !cap.isOpened())
            throw DeviceFault(description_ + ": cannot be opened (no such device or file, a backend that cannot read "
                              "it, or a device in use)");
        if (config.width_px)
            cap.set(cv::CAP_PROP_FRAME_WIDTH, *config.width_px);
        if (config.height_px)
            cap.set(cv::CAP_PROP_FRAME_HEIGHT, *config.height_px);
        if (cap.getBackendName() == "V4L2") {
            // Ask for 16-bit mono and take it unconverted; else 8-bit mono; else the
            // driver's colour, converted by OpenCV to BGR.
            const auto offers = [&cap](const char code[5]) {
                return cap.set(cv::CAP_PROP_FOURCC, fourccOf(code))
                       && static_cast<int>(cap.get(cv::CAP_PROP_FOURCC)) == fourccOf(code);
            };
            if (offers("Y16 "))
                device_->raw = Device::RawFormat::Y16;
            else if (offers("GREY"))
                device_->raw = Device::RawFormat::Grey;
            if (device_->raw != Device::RawFormat::None && !cap.set(cv::CAP_PROP_CONVERT_RGB, 0))
                device_->raw = Device::RawFormat::None;
            device_->width_px = static_cast<int>(cap.get(cv::CAP_PROP_FRAME_WIDTH));
            device_->height_px = static_cast<int>(cap.get(cv::CAP_PROP_FRAME_HEIGHT));
            cap.set(cv::CAP_PROP_AUTO_EXPOSURE, 1);  // V4L2_EXPOSURE_MANUAL, so CAP_PROP_EXPOSURE applies
        }
    } catch (const cv::Exception &e) {
        throw DeviceFault(description_ + ": cannot be opened: " + e.what());
    }
}

CameraCapture::~CameraCapture() = default;

MonoFrame16 CameraCapture::read()
{
    cv::Mat mat;
    try {
        if (!device_->capture.read(mat) || mat.empty())
            throw DeviceFault(description_ + (recorded() ? ": no frame left (the end of the recording)"
                                                         : ": the grab failed (no frame from the device)"));
    } catch (const cv::Exception &e) {
        throw DeviceFault(description_ + ": the grab failed: " + e.what());
    }
    RawCameraFrame raw;
    if (device_->raw != Device::RawFormat::None && mat.rows == 1) {
        // The driver's buffer as it is: width x height samples of 2 (Y16) or 1 (GREY) bytes.
        const int bytes = device_->raw == Device::RawFormat::Y16 ? 2 : 1;
        const auto expected = static_cast<std::size_t>(device_->width_px) * static_cast<std::size_t>(device_->height_px)
                              * static_cast<std::size_t>(bytes);
        if (mat.total() * mat.elemSize() < expected || expected == 0)
            throw DeviceFault(description_ + ": a raw frame of " + std::to_string(mat.total() * mat.elemSize())
                              + " bytes, expected " + std::to_string(expected) + " for "
                              + std::to_string(device_->width_px) + " x " + std::to_string(device_->height_px) + " px");
        raw = {mat.data, device_->width_px, device_->height_px,
               static_cast<std::size_t>(device_->width_px) * static_cast<std::size_t>(bytes), 1, bytes};
    } else {
        if (mat.depth() != CV_8U && mat.depth() != CV_16U)
            throw DeviceFault(description_ + ": frames of OpenCV depth " + std::to_string(mat.depth())
                              + " (8- or 16-bit unsigned can be used)");
        raw = {mat.data, mat.cols, mat.rows, mat.step[0], mat.channels(), static_cast<int>(mat.elemSize1())};
    }
    try {
        return toMono16(raw);
    } catch (const std::invalid_argument &e) {
        throw DeviceFault(description_ + ": " + e.what());
    }
}

bool CameraCapture::setExposureUnits(double value) { return device_->capture.set(cv::CAP_PROP_EXPOSURE, value); }
bool CameraCapture::setGain(double value) { return device_->capture.set(cv::CAP_PROP_GAIN, value); }
double CameraCapture::exposureUnits() const { return device_->capture.get(cv::CAP_PROP_EXPOSURE); }
double CameraCapture::gain() const { return device_->capture.get(cv::CAP_PROP_GAIN); }

bool CameraCapture::recorded() const { return device_->capture.get(cv::CAP_PROP_FRAME_COUNT) > 0.0; }

std::string CameraCapture::backendName() const
{
    try {
        return device_->capture.getBackendName();
    } catch (const cv::Exception &) {
        return "unknown";
    }
}

} // namespace starbench::hal
