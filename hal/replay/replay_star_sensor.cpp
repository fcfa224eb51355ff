#include "hal/replay/replay_star_sensor.h"

#include "core/json/json_error.h"
#include "core/imageio/image_file_error.h"
#include "core/imageio/image_reader.h"
#include "hal/api/device_fault.h"

#include <algorithm>
#include <cmath>

namespace starbench::hal {
namespace {

// One pass lasts its span plus one mean frame interval, so the first frame of the next
// pass follows the last one as the frames follow each other; a single frame repeats
// after its exposure.
double loopPeriod(const ReplayManifest &manifest)
{
    const auto &frames = manifest.frames;
    const double exposure_s = manifest.exposure_ms / 1000.0;
    if (frames.size() < 2)
        return exposure_s;
    const double span_s = frames.back().timestamp_s - frames.front().timestamp_s;
    const double period_s = span_s * static_cast<double>(frames.size()) / static_cast<double>(frames.size() - 1);
    return period_s > 0.0 ? period_s : exposure_s;
}

bool sameRecordedValue(double asked, double recorded)
{
    return std::abs(asked - recorded) <= 1e-9 * std::max(1.0, std::abs(recorded));
}


} // namespace

ReplayStarSensor::ReplayStarSensor(ReplayManifest manifest, ReplayOptions options)
    : manifest_(std::move(manifest)), options_(options), loop_period_s_(loopPeriod(manifest_))
{
}

SensorInfo ReplayStarSensor::info() const
{
    return manifest_.sensor;  // immutable after construction
}

void ReplayStarSensor::setExposure(double exposure_ms)
{
    if (!sameRecordedValue(exposure_ms, manifest_.exposure_ms))
        throw DeviceFault("replay: the frames were recorded at an exposure of " + json::formatNumber(manifest_.exposure_ms)
                          + " ms; a replay cannot change the exposure (asked " + json::formatNumber(exposure_ms) + " ms)");
}

double ReplayStarSensor::exposureMs() const { return manifest_.exposure_ms; }

void ReplayStarSensor::setGain(double gain_e_per_adu)
{
    if (!sameRecordedValue(gain_e_per_adu, manifest_.gain_e_per_adu))
        throw DeviceFault("replay: the frames were recorded at a gain of " + json::formatNumber(manifest_.gain_e_per_adu)
                          + " e-/ADU; a replay cannot change the gain (asked " + json::formatNumber(gain_e_per_adu)
                          + " e-/ADU)");
}

double ReplayStarSensor::gainEPerAdu() const { return manifest_.gain_e_per_adu; }

double ReplayStarSensor::temperatureC() const { return manifest_.temperature_c; }

const Image16 &ReplayStarSensor::nextImage(double &timestamp_s)
{
    const std::size_t count = manifest_.frames.size();
    if (played_ >= count && !options_.loop)
        throw DeviceFault("replay: all " + std::to_string(count) + " frames have been played");
    const std::size_t pass = played_ / count;
    const ReplayFrameEntry &entry = manifest_.frames[played_ % count];
    if (entry.file != cached_file_) {
        try {
            cached_frames_ = readImageFrames(entry.file);
        } catch (const ImageFileError &e) {
            // The file was checked at open; it changed on disk since.
            cached_file_.clear();
            throw DeviceFault(std::string("replay: ") + e.what());
        }
        cached_file_ = entry.file;
    }
    const auto index = static_cast<std::size_t>(entry.frame_in_file);
    const Image16 *image = index < cached_frames_.size() ? &cached_frames_[index] : nullptr;
    if (image == nullptr || image->width != manifest_.sensor.width_px || image->height != manifest_.sensor.height_px)
        throw DeviceFault("replay: " + entry.file.string() + " (frame " + std::to_string(index)
                          + ") no longer matches what was checked when the replay opened");
    timestamp_s = entry.timestamp_s + static_cast<double>(pass) * loop_period_s_;
    ++played_;
    return *image;
}

Frame ReplayStarSensor::captureFull()
{
    const std::scoped_lock lock(mutex_);
    Frame frame;
    const Image16 &image = nextImage(frame.timestamp_s);
    frame.region = {0, 0, image.width, image.height};
    frame.pixels = image.pixels;
    frame.sequence = played_;
    return frame;
}

Frame ReplayStarSensor::captureWindow(const PixelWindow &window)
{
    const std::scoped_lock lock(mutex_);
    const int x0 = std::max(window.x, 0);
    const int y0 = std::max(window.y, 0);
    // 64-bit ends, so a huge width cannot overflow.
    const auto x1 = std::min<long long>(static_cast<long long>(window.x) + window.width, manifest_.sensor.width_px);
    const auto y1 = std::min<long long>(static_cast<long long>(window.y) + window.height, manifest_.sensor.height_px);
    if (x1 <= x0 || y1 <= y0)
        throw DeviceFault("replay: window (" + std::to_string(window.x) + ", " + std::to_string(window.y) + ", "
                          + std::to_string(window.width) + " x " + std::to_string(window.height)
                          + ") lies outside the " + std::to_string(manifest_.sensor.width_px) + " x "
                          + std::to_string(manifest_.sensor.height_px) + " px detector");
    Frame frame;
    const Image16 &image = nextImage(frame.timestamp_s);
    frame.region = {x0, y0, static_cast<int>(x1) - x0, static_cast<int>(y1) - y0};
    frame.pixels.reserve(std::size_t(frame.region.width) * std::size_t(frame.region.height));
    for (int row = y0; row < y1; ++row) {
        const auto begin = image.pixels.begin() + static_cast<std::ptrdiff_t>(row) * image.width + x0;
        frame.pixels.insert(frame.pixels.end(), begin, begin + frame.region.width);
    }
    frame.sequence = played_;
    return frame;
}

void ReplayStarSensor::setAttitudeRate(double rate_hz)
{
    throw DeviceFault("replay: recorded frames carry no attitude stream; the rate cannot be set (asked "
                      + json::formatNumber(rate_hz) + " Hz)");
}

double ReplayStarSensor::attitudeRateHz() const { return 0.0; }

AttitudeSample ReplayStarSensor::nextAttitude()
{
    throw DeviceFault("replay: recorded frames carry no attitude stream; nextAttitude is not available");
}

std::size_t ReplayStarSensor::frameCount() const { return manifest_.frames.size(); }

std::size_t ReplayStarSensor::framesPlayed() const
{
    const std::scoped_lock lock(mutex_);
    return played_;
}

std::unique_ptr<ReplayStarSensor> openReplaySensor(const std::string &directory, const ReplayOptions &options)
{
    return std::make_unique<ReplayStarSensor>(loadReplayManifest(directory), options);
}

} // namespace starbench::hal
