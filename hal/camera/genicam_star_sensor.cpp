#include "hal/camera/genicam_star_sensor.h"

#include "core/json/json_error.h"
#include "hal/api/device_fault.h"
#include "hal/camera/frame_conversion.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace starbench::hal {
namespace {

constexpr double kMaxExposureMs = 10000.0;
// A capture waits in slices this long, so a lost control channel ends it early.
constexpr std::chrono::milliseconds kWaitSlice{100};
// Incomplete buffers in a row that end a capture before its timeout.
constexpr std::uint64_t kMaxSkippedInARow = 50;


} // namespace

GenicamStarSensor::GenicamStarSensor(GenicamConfig config, std::shared_ptr<Clock> clock)
    : config_(std::move(config)), clock_(std::move(clock))
{
    config_.validate();
    if (!clock_)
        throw std::invalid_argument(config_.describe() + ": a camera needs the bench clock to time its frames");
    device_ = std::make_unique<GenicamDevice>(config_.device);
    const std::scoped_lock lock(mutex_);
    applyConfiguration();
    device_->startStream(config_.buffer_count);
    stream_start_s_ = clock_->nowS();
}

GenicamStarSensor::~GenicamStarSensor() = default;

GenicamFeatureReply GenicamStarSensor::record(GenicamFeatureReply reply)
{
    std::erase_if(replies_, [&](const GenicamFeatureReply &r) { return r.feature == reply.feature; });
    replies_.push_back(reply);
    return reply;
}

void GenicamStarSensor::applyConfiguration()
{
    GenicamDevice &d = *device_;
    // The pixel format first: it sets the payload, and on some devices the size limits.
    if (config_.pixel_format) {
        d.setEnum("PixelFormat", *config_.pixel_format);
    } else {
        const std::vector<std::string> offered = d.enumEntries("PixelFormat");
        const auto *chosen = std::find_if(std::begin(kGenicamPixelFormats), std::end(kGenicamPixelFormats), [&](const char *f) {
            return std::find(offered.begin(), offered.end(), f) != offered.end();
        });
        if (chosen == std::end(kGenicamPixelFormats)) {
            std::string list;
            for (const std::string &f : offered)
                list += (list.empty() ? "" : ", ") + f;
            throw DeviceFault(d.describe() + ": PixelFormat offers no mono format this backend reads (offered: " + list
                              + "; read: " + knownGenicamPixelFormats() + ")");
        }
        d.setEnum("PixelFormat", *chosen);
    }
    pixel_format_ = d.enumValue("PixelFormat");
    if (genicamPixelFormatBits(pixel_format_) == 0)
        throw DeviceFault(d.describe() + ": PixelFormat reads back " + pixel_format_ + ", which this backend does not read");

    if (config_.binning_horizontal)
        record(d.setNumber("BinningHorizontal", *config_.binning_horizontal));
    if (config_.binning_vertical)
        record(d.setNumber("BinningVertical", *config_.binning_vertical));
    // Offsets to 0 first, so the size may use the whole sensor; then the size; then the offsets.
    for (const char *offset : {"OffsetX", "OffsetY"})
        if (d.hasFeature(offset))
            d.setNumber(offset, 0.0);
    const GenicamRegion region = config_.region.value_or(GenicamRegion{
        0, 0, static_cast<int>(d.numberLimits("Width").second), static_cast<int>(d.numberLimits("Height").second)});
    record(d.setNumber("Width", region.width));
    record(d.setNumber("Height", region.height));
    if (region.x != 0)
        record(d.setNumber("OffsetX", region.x));
    if (region.y != 0)
        record(d.setNumber("OffsetY", region.y));
    info_.width_px = static_cast<int>(d.integerValue("Width"));
    info_.height_px = static_cast<int>(d.integerValue("Height"));
    if (info_.width_px != region.width || info_.height_px != region.height)
        throw DeviceFault(d.describe() + ": asked for a " + std::to_string(region.width) + " x " + std::to_string(region.height)
                          + " px region, Width x Height reads back " + std::to_string(info_.width_px) + " x "
                          + std::to_string(info_.height_px));

    const int format_bits = genicamPixelFormatBits(pixel_format_);
    info_.adc_bits = std::min(config_.adc_bits.value_or(format_bits), format_bits);
    info_.saturation_adu = static_cast<std::uint16_t>(std::exp2(info_.adc_bits) - 1.0);
    info_.field_of_view_deg = config_.field_of_view_deg;

    if (config_.packet_size)
        record(d.setNumber("GevSCPSPacketSize", *config_.packet_size));
    applyTrigger();

    exposure_feature_ = d.firstFeature({"ExposureTime", "ExposureTimeAbs"});
    if (config_.exposure_ms && !exposure_feature_)
        throw DeviceFault(d.describe() + ": the device has neither ExposureTime nor ExposureTimeAbs, so exposure_ms "
                          + json::formatNumber(*config_.exposure_ms) + " cannot be applied");
    if (exposure_feature_)
        exposure_ms_ = config_.exposure_ms ? record(d.setNumber(*exposure_feature_, *config_.exposure_ms * 1000.0)).applied / 1000.0
                                           : d.floatValue(*exposure_feature_) / 1000.0;
    gain_feature_ = d.firstFeature({"Gain", "GainRaw"});
    if (config_.gain && !gain_feature_)
        throw DeviceFault(d.describe() + ": the device has neither Gain nor GainRaw, so gain " + json::formatNumber(*config_.gain)
                          + " cannot be applied");
    const GenicamConversionGain &conversion = *config_.conversion_gain;  // validate() required it
    if (gain_feature_) {
        device_gain_ = config_.gain ? record(d.setNumber(*gain_feature_, *config_.gain)).applied : d.floatValue(*gain_feature_);
        gain_ = conversion.ePerAduAt(device_gain_);
        if (!std::isfinite(gain_) || gain_ <= 0.0)
            throw DeviceFault(d.describe() + ": at " + *gain_feature_ + " " + json::formatNumber(device_gain_)
                              + " conversion_gain gives no e-/ADU (a linear gain scale needs a gain above 0)");
    } else {
        gain_ = conversion.e_per_adu;  // one fixed gain: the conversion measured at it
    }
    temperature_feature_ = d.firstFeature({"DeviceTemperature"});
}

void GenicamStarSensor::applyTrigger()
{
    GenicamDevice &d = *device_;
    const bool has_trigger = d.hasFeature("TriggerMode");
    if (config_.trigger == GenicamTrigger::FreeRun) {
        if (has_trigger) {
            if (d.hasFeature("TriggerSelector"))
                d.setEnum("TriggerSelector", "FrameStart");
            d.setEnum("TriggerMode", "Off");
        }
        if (config_.frame_rate_hz)
            record(d.setNumber("AcquisitionFrameRate", *config_.frame_rate_hz));
        return;
    }
    const std::string source = config_.trigger == GenicamTrigger::Software ? std::string("Software") : config_.trigger_source;
    if (!has_trigger)
        throw DeviceFault(d.describe() + ": the device has no TriggerMode feature, so trigger \""
                          + std::string(genicamTriggerName(config_.trigger)) + "\" cannot be used (use \"free-run\")");
    if (d.hasFeature("TriggerSelector"))
        d.setEnum("TriggerSelector", "FrameStart");
    d.setEnum("TriggerSource", source);
    d.setEnum("TriggerMode", "On");
    if (config_.trigger == GenicamTrigger::Software && !d.hasFeature("TriggerSoftware"))
        throw DeviceFault(d.describe() + ": the device has no TriggerSoftware command, so trigger \"software\" cannot be used");
}

SensorInfo GenicamStarSensor::info() const { return info_; }

void GenicamStarSensor::setExposure(double exposure_ms)
{
    if (!std::isfinite(exposure_ms) || exposure_ms <= 0.0 || exposure_ms > kMaxExposureMs)
        throw DeviceFault(config_.describe() + ": exposure must be in (0, " + json::formatNumber(kMaxExposureMs) + "] ms, got "
                          + json::formatNumber(exposure_ms) + " ms");
    const std::scoped_lock lock(mutex_);
    if (!exposure_feature_)
        throw DeviceFault(device_->describe() + ": the device has neither ExposureTime nor ExposureTimeAbs; the exposure "
                          "stays " + json::formatNumber(exposure_ms_) + " ms (asked " + json::formatNumber(exposure_ms) + " ms)");
    exposure_ms_ = record(device_->setNumber(*exposure_feature_, exposure_ms * 1000.0)).applied / 1000.0;
}

double GenicamStarSensor::exposureMs() const
{
    const std::scoped_lock lock(mutex_);
    return exposure_ms_;
}

void GenicamStarSensor::setGain(double gain_e_per_adu)
{
    if (!std::isfinite(gain_e_per_adu) || gain_e_per_adu <= 0.0)
        throw DeviceFault(config_.describe() + ": gain must be above 0 e-/ADU, got " + json::formatNumber(gain_e_per_adu));
    const std::scoped_lock lock(mutex_);
    const std::string now = json::formatNumber(gain_) + " e-/ADU (asked " + json::formatNumber(gain_e_per_adu) + " e-/ADU)";
    if (!gain_feature_)
        throw DeviceFault(device_->describe() + ": the device has neither Gain nor GainRaw; the gain stays " + now);
    const GenicamConversionGain &conversion = *config_.conversion_gain;
    const double device_gain = conversion.deviceGainFor(gain_e_per_adu);
    const auto [min, max] = device_->numberLimits(*gain_feature_);
    if (!(device_gain >= min && device_gain <= max))
        throw DeviceFault(device_->describe() + ": " + json::formatNumber(gain_e_per_adu) + " e-/ADU needs " + *gain_feature_
                          + " " + json::formatNumber(device_gain) + ", outside the device's limits " + json::formatNumber(min)
                          + " .. " + json::formatNumber(max) + "; the gain stays " + now);
    const double applied = device_->setNumber(*gain_feature_, device_gain).applied;
    const double applied_e_per_adu = conversion.ePerAduAt(applied);
    if (!std::isfinite(applied_e_per_adu) || applied_e_per_adu <= 0.0) {  // rounded to a gain the scale has no value at
        device_->setNumber(*gain_feature_, device_gain_);
        throw DeviceFault(device_->describe() + ": " + *gain_feature_ + " " + json::formatNumber(device_gain)
                          + " reads back " + json::formatNumber(applied) + ", where conversion_gain gives no e-/ADU; the gain stays "
                          + now);
    }
    record({*gain_feature_, device_gain, applied, min, max});
    device_gain_ = applied;
    gain_ = applied_e_per_adu;
}

double GenicamStarSensor::gainEPerAdu() const
{
    const std::scoped_lock lock(mutex_);
    return gain_;
}

std::uint64_t GenicamStarSensor::lastDeviceTimestampNs() const
{
    const std::scoped_lock lock(mutex_);
    return last_device_timestamp_ns_;
}

double GenicamStarSensor::deviceGain() const
{
    const std::scoped_lock lock(mutex_);
    return device_gain_;
}

GenicamImage GenicamStarSensor::nextFrame(double &timestamp_s)
{
    const double request_s = clock_->nowS();
    const double exposure_s = exposure_ms_ / 1000.0;
    std::uint64_t after = config_.trigger == GenicamTrigger::FreeRun ? last_sequence_ : device_->lastSequence();
    if (config_.trigger == GenicamTrigger::Software)
        device_->execute("TriggerSoftware");
    const auto budget = std::chrono::milliseconds(config_.frame_timeout_ms) +
                        std::chrono::microseconds(static_cast<std::int64_t>(exposure_ms_ * 1000.0));
    const auto deadline = std::chrono::steady_clock::now() + budget;
    const std::uint64_t skipped_before = device_->counters().skipped;
    while (true) {
        const auto now = std::chrono::steady_clock::now();
        const GenicamStreamCounters counts = device_->counters();
        if (now >= deadline || device_->lost() || counts.skipped - skipped_before >= kMaxSkippedInARow) {
            const std::uint64_t skipped = counts.skipped - skipped_before;
            if (!device_->probe()) {
                fault_ = "no frame in " + std::to_string(config_.frame_timeout_ms) + " ms and the device does not answer";
                throw DeviceFault(device_->describe() + ": " + fault_, DeviceFaultKind::Unreachable);
            }
            throw DeviceFault(device_->describe() + ": no complete frame in "
                              + std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(budget).count())
                              + " ms (" + std::to_string(skipped) + " incomplete skipped"
                              + (skipped ? ", the last: " + counts.last_skip_status : std::string())
                              + (config_.trigger == GenicamTrigger::Hardware ? "; is the trigger line " + config_.trigger_source
                                                                                   + " pulsed?" : std::string())
                              + ")");
        }
        const auto slice = std::min<std::chrono::microseconds>(
            kWaitSlice, std::chrono::duration_cast<std::chrono::microseconds>(deadline - now));
        std::optional<GenicamImage> image = device_->nextImage(after, slice);
        if (!image)
            continue;
        after = image->sequence;
        last_sequence_ = image->sequence;
        if (!image->complete)  // could not be read (a size or format it does not match)
            throw DeviceFault(device_->describe() + ": frame " + std::to_string(image->frame_id) + ": " + image->status);
        const double arrival_s = clock_->nowS() - image->received_ago_s;
        const double start_s = clock_map_.exposureStartS(image->device_timestamp_ns, arrival_s, exposure_s);
        last_latency_s_ = clock_map_.lastLatencyS();
        // Free-running or pulsed from outside, a frame whose exposure began before the
        // request shows the bench as it was. A software trigger is fired after it.
        if (config_.trigger != GenicamTrigger::Software && start_s < request_s)
            continue;
        if (image->width != info_.width_px || image->height != info_.height_px)
            throw DeviceFault(device_->describe() + ": a frame of " + std::to_string(image->width) + " x "
                              + std::to_string(image->height) + " px, the camera was set to " + std::to_string(info_.width_px)
                              + " x " + std::to_string(info_.height_px) + " px");
        timestamp_s = std::min(start_s + 0.5 * exposure_s, arrival_s);
        last_device_timestamp_ns_ = image->device_timestamp_ns;
        ++captures_;
        return std::move(*image);
    }
}

Frame GenicamStarSensor::captureFull()
{
    const std::scoped_lock lock(mutex_);
    Frame frame;
    GenicamImage image = nextFrame(frame.timestamp_s);
    frame.region = {0, 0, image.width, image.height};
    frame.pixels = std::move(image.pixels);
    frame.sequence = captures_;
    return frame;
}

Frame GenicamStarSensor::captureWindow(const PixelWindow &window)
{
    const std::optional<PixelWindow> region = clipWindow(window, info_.width_px, info_.height_px);
    if (!region)
        throw DeviceFault(config_.describe() + ": window (" + std::to_string(window.x) + ", " + std::to_string(window.y) + ", "
                          + std::to_string(window.width) + " x " + std::to_string(window.height) + ") lies outside the "
                          + std::to_string(info_.width_px) + " x " + std::to_string(info_.height_px) + " px frame");
    const std::scoped_lock lock(mutex_);
    Frame frame;
    GenicamImage image = nextFrame(frame.timestamp_s);
    MonoFrame16 full{image.width, image.height, std::move(image.pixels), genicamPixelFormatBits(image.pixel_format)};
    frame.region = *region;
    frame.pixels = cropPixels(full, *region);
    frame.sequence = captures_;
    return frame;
}

double GenicamStarSensor::temperatureC() const
{
    const std::scoped_lock lock(mutex_);
    return temperature_feature_ ? device_->floatValue(*temperature_feature_) : config_.temperature_c;
}

void GenicamStarSensor::setAttitudeRate(double rate_hz)
{
    throw DeviceFault(config_.describe() + ": no attitude output on a camera; the rate cannot be set (asked "
                      + json::formatNumber(rate_hz) + " Hz)");
}

double GenicamStarSensor::attitudeRateHz() const { return 0.0; }

AttitudeSample GenicamStarSensor::nextAttitude()
{
    throw DeviceFault(config_.describe() + ": no attitude output on a camera");
}

GenicamStreamCounters GenicamStarSensor::counters() const
{
    const std::scoped_lock lock(mutex_);
    return device_->counters();
}

SensorLinkStatus GenicamStarSensor::linkStatus() const
{
    const std::scoped_lock lock(mutex_);
    const GenicamStreamCounters c = device_->counters();
    SensorLinkStatus s;
    s.has_link = true;
    s.connected = !device_->lost() && fault_.empty();
    s.link = device_->describe() + " " + pixel_format_ + " " + std::to_string(info_.width_px) + " x "
             + std::to_string(info_.height_px) + " (packets: " + std::to_string(c.missing_packets) + " missing, "
             + (c.resend_enabled ? std::to_string(c.resend_requests) + " resends asked, " + std::to_string(c.resent_packets)
                                       + " resent)"
                                 : std::string("no resend: the device does not offer it)"));
    const double elapsed_s = clock_->nowS() - stream_start_s_;
    s.frame_rate_hz = elapsed_s > 0 ? static_cast<double>(c.completed) / elapsed_s : 0.0;
    s.frames_good = c.completed;
    s.bad_truncated = c.skipped;
    s.frames_bad = c.skipped;
    s.frames_dropped = c.underruns + c.missing_frames;
    s.latency_ms = last_latency_s_ * 1000.0;
    s.fault = device_->lost() && fault_.empty() ? "the control channel was lost" : fault_;
    return s;
}

std::string GenicamStarSensor::describeLink() const
{
    const GenicamStreamCounters c = counters();
    const std::scoped_lock lock(mutex_);
    return device_->describe() + " " + pixel_format_ + " " + std::to_string(info_.width_px) + " x "
           + std::to_string(info_.height_px) + ": " + std::to_string(c.completed) + " frames, " + std::to_string(c.skipped)
           + " incomplete skipped (last: " + (c.last_skip_status.empty() ? std::string("-") : c.last_skip_status) + "), "
           + std::to_string(c.underruns) + " underruns, " + std::to_string(c.missing_frames) + " missing frames, packets "
           + std::to_string(c.missing_packets) + " missing, " + std::to_string(c.resend_requests) + " resend requests, "
           + std::to_string(c.resent_packets) + " resent" + (c.resend_enabled ? "" : " (the device offers no resend)");
}

std::vector<GenicamFeatureReply> GenicamStarSensor::replies() const
{
    const std::scoped_lock lock(mutex_);
    return replies_;
}

std::unique_ptr<GenicamStarSensor> openGenicamSensor(const GenicamConfig &config, std::shared_ptr<Clock> clock)
{
    return std::make_unique<GenicamStarSensor>(config, std::move(clock));
}

} // namespace starbench::hal
