#include "hal/camera/camera_star_sensor.h"

#include "core/json/json_error.h"
#include "hal/api/device_fault.h"
#include "hal/camera/camera_capture.h"

#include <cmath>
#include <stdexcept>

namespace starbench::hal {
namespace {

// What the sensor assumes when neither the configuration nor the device gives a value.
constexpr double kUnknownExposureMs = 100.0;
constexpr double kUnknownGainEPerAdu = 1.0;
constexpr double kMaxExposureMs = 10000.0;


} // namespace

CameraStarSensor::CameraStarSensor(CameraConfig config, std::shared_ptr<Clock> clock)
    : config_(std::move(config)), clock_(std::move(clock))
{
    config_.validate();
    if (!clock_)
        throw std::invalid_argument(config_.describe() + ": a camera needs the bench clock to time its frames");
    capture_ = std::make_unique<CameraCapture>(config_);
    const bool recorded = capture_->recorded();

    // The exposure and gain: configured ones are requested (a recording cannot change
    // them, so for a recording they only state what it was taken with); else the device's.
    const double device_exposure_ms = capture_->exposureUnits() / exposureUnitsPerMs();
    exposure_ms_ = device_exposure_ms > 0.0 ? device_exposure_ms : kUnknownExposureMs;
    if (config_.exposure_ms) {
        if (!capture_->setExposureUnits(*config_.exposure_ms * exposureUnitsPerMs()) && !recorded)
            throw DeviceFault(config_.describe() + ": the device refuses CAP_PROP_EXPOSURE, so exposure_ms "
                              + json::formatNumber(*config_.exposure_ms) + " cannot be applied (leave it out to keep the "
                              "camera's own exposure)");
        exposure_ms_ = *config_.exposure_ms;
    }
    const double device_gain = capture_->gain();
    gain_e_per_adu_ = device_gain > 0.0 ? device_gain : kUnknownGainEPerAdu;
    if (config_.gain_e_per_adu) {
        if (!capture_->setGain(*config_.gain_e_per_adu) && !recorded)
            throw DeviceFault(config_.describe() + ": the device refuses CAP_PROP_GAIN, so gain_e_per_adu "
                              + json::formatNumber(*config_.gain_e_per_adu) + " cannot be applied (leave it out to keep "
                              "the camera's own gain)");
        gain_e_per_adu_ = *config_.gain_e_per_adu;
    }

    MonoFrame16 first = capture_->read();
    if ((config_.width_px && first.width != *config_.width_px) || (config_.height_px && first.height != *config_.height_px))
        throw DeviceFault(config_.describe() + ": asked for " + std::to_string(config_.width_px.value_or(first.width))
                          + " x " + std::to_string(config_.height_px.value_or(first.height)) + " px, the device delivers "
                          + std::to_string(first.width) + " x " + std::to_string(first.height) + " px");
    source_bits_ = first.source_bits;
    info_.width_px = first.width;
    info_.height_px = first.height;
    info_.field_of_view_deg = config_.field_of_view_deg;
    info_.adc_bits = first.source_bits == 16 ? config_.adc_bits.value_or(16) : 8;
    // 8-bit frames are scaled by 257, so their top reads 65535 too; a 16-bit device
    // with fewer bits is taken to put its top at 2^bits - 1.
    info_.saturation_adu = first.source_bits == 16
                               ? static_cast<std::uint16_t>(std::exp2(info_.adc_bits) - 1.0)
                               : std::uint16_t{65535};
    if (recorded) {
        first_frame_s_ = clock_->nowS() - 0.5 * exposure_ms_ / 1000.0;
        first_frame_ = std::move(first);
    }
}

CameraStarSensor::~CameraStarSensor() = default;

double CameraStarSensor::exposureUnitsPerMs() const
{
    return config_.exposure_units_per_ms.value_or(config_.api == CameraApi::V4l2 ? 10.0 : 1.0);
}

SensorInfo CameraStarSensor::info() const
{
    return info_;  // fixed at open
}

void CameraStarSensor::setExposure(double exposure_ms)
{
    if (!std::isfinite(exposure_ms) || exposure_ms <= 0.0 || exposure_ms > kMaxExposureMs)
        throw DeviceFault(config_.describe() + ": exposure must be in (0, " + json::formatNumber(kMaxExposureMs)
                          + "] ms, got " + json::formatNumber(exposure_ms) + " ms");
    const std::scoped_lock lock(mutex_);
    if (!capture_->setExposureUnits(exposure_ms * exposureUnitsPerMs()))
        throw DeviceFault(config_.describe() + ": the device refuses CAP_PROP_EXPOSURE (no exposure control); the "
                          "exposure stays " + json::formatNumber(exposure_ms_) + " ms (asked " + json::formatNumber(exposure_ms)
                          + " ms)");
    exposure_ms_ = exposure_ms;
}

double CameraStarSensor::exposureMs() const
{
    const std::scoped_lock lock(mutex_);
    return exposure_ms_;
}

void CameraStarSensor::setGain(double gain_e_per_adu)
{
    if (!std::isfinite(gain_e_per_adu) || gain_e_per_adu <= 0.0)
        throw DeviceFault(config_.describe() + ": gain must be positive, got " + json::formatNumber(gain_e_per_adu));
    const std::scoped_lock lock(mutex_);
    if (!capture_->setGain(gain_e_per_adu))
        throw DeviceFault(config_.describe() + ": the device refuses CAP_PROP_GAIN (no gain control); the gain stays "
                          + json::formatNumber(gain_e_per_adu_) + " (asked " + json::formatNumber(gain_e_per_adu) + ")");
    gain_e_per_adu_ = gain_e_per_adu;
}

double CameraStarSensor::gainEPerAdu() const
{
    const std::scoped_lock lock(mutex_);
    return gain_e_per_adu_;
}

MonoFrame16 CameraStarSensor::nextFrame(double &timestamp_s)
{
    if (first_frame_) {
        MonoFrame16 frame = std::move(*first_frame_);
        first_frame_.reset();
        timestamp_s = first_frame_s_;
        ++captures_;
        return frame;
    }
    MonoFrame16 frame = capture_->read();
    // The frame has been read out by now: its exposure's middle was half an exposure before.
    timestamp_s = clock_->nowS() - 0.5 * exposure_ms_ / 1000.0;
    if (frame.width != info_.width_px || frame.height != info_.height_px || frame.source_bits != source_bits_)
        throw DeviceFault(config_.describe() + ": a frame of " + std::to_string(frame.width) + " x "
                          + std::to_string(frame.height) + " px at " + std::to_string(frame.source_bits)
                          + " bits, the camera opened at " + std::to_string(info_.width_px) + " x "
                          + std::to_string(info_.height_px) + " px at " + std::to_string(source_bits_) + " bits");
    ++captures_;
    return frame;
}

Frame CameraStarSensor::captureFull()
{
    const std::scoped_lock lock(mutex_);
    Frame frame;
    MonoFrame16 image = nextFrame(frame.timestamp_s);
    frame.region = {0, 0, image.width, image.height};
    frame.pixels = std::move(image.pixels);
    frame.sequence = captures_;
    return frame;
}

Frame CameraStarSensor::captureWindow(const PixelWindow &window)
{
    const std::optional<PixelWindow> region = clipWindow(window, info_.width_px, info_.height_px);
    if (!region)
        throw DeviceFault(config_.describe() + ": window (" + std::to_string(window.x) + ", " + std::to_string(window.y)
                          + ", " + std::to_string(window.width) + " x " + std::to_string(window.height)
                          + ") lies outside the " + std::to_string(info_.width_px) + " x "
                          + std::to_string(info_.height_px) + " px detector");
    const std::scoped_lock lock(mutex_);
    Frame frame;
    const MonoFrame16 image = nextFrame(frame.timestamp_s);
    frame.region = *region;
    frame.pixels = cropPixels(image, *region);
    frame.sequence = captures_;
    return frame;
}

double CameraStarSensor::temperatureC() const { return config_.temperature_c; }

void CameraStarSensor::setAttitudeRate(double rate_hz)
{
    throw DeviceFault(config_.describe() + ": no attitude output on a camera source; the rate cannot be set (asked "
                      + json::formatNumber(rate_hz) + " Hz)");
}

double CameraStarSensor::attitudeRateHz() const { return 0.0; }

AttitudeSample CameraStarSensor::nextAttitude()
{
    throw DeviceFault(config_.describe() + ": no attitude output on a camera source");
}

std::unique_ptr<CameraStarSensor> openCameraSensor(const CameraConfig &config, std::shared_ptr<Clock> clock)
{
    return std::make_unique<CameraStarSensor>(config, std::move(clock));
}

} // namespace starbench::hal
