#include "hal/camera/genicam_config.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace starbench::hal {
namespace {

std::string number(double x)
{
    std::ostringstream s;
    s.precision(10);
    s << x;
    return s.str();
}

} // namespace

std::optional<GenicamTrigger> genicamTriggerFromName(std::string_view name)
{
    if (name == "free-run")
        return GenicamTrigger::FreeRun;
    if (name == "software")
        return GenicamTrigger::Software;
    if (name == "hardware")
        return GenicamTrigger::Hardware;
    return std::nullopt;
}

std::string_view genicamTriggerName(GenicamTrigger trigger)
{
    switch (trigger) {
    case GenicamTrigger::FreeRun: return "free-run";
    case GenicamTrigger::Software: return "software";
    case GenicamTrigger::Hardware: return "hardware";
    }
    return "?";
}

std::string knownGenicamPixelFormats()
{
    std::string text;
    for (const char *format : kGenicamPixelFormats)
        text += (text.empty() ? "" : ", ") + std::string(format);
    return text;
}

int genicamPixelFormatBits(std::string_view format)
{
    if (format == "Mono16")
        return 16;
    if (format == "Mono12" || format == "Mono12p" || format == "Mono12Packed")
        return 12;
    if (format == "Mono8")
        return 8;
    return 0;
}

std::string GenicamConfig::describe() const { return "genicam " + (device.empty() ? std::string("(no device)") : device); }

void GenicamConfig::validate() const
{
    const auto fail = [this](const std::string &field, const std::string &why) {
        throw std::invalid_argument(describe() + ": " + field + ": " + why);
    };
    if (device.empty())
        fail("device", "missing (the camera's Aravis id, serial number or IP address; arv-tool-0.8 lists them)");
    if (!std::isfinite(field_of_view_deg) || field_of_view_deg <= 0.0 || field_of_view_deg >= 180.0)
        fail("field_of_view_deg", "must be in (0, 180) degrees, got " + number(field_of_view_deg));
    if (exposure_ms && (!std::isfinite(*exposure_ms) || *exposure_ms <= 0.0 || *exposure_ms > 10000.0))
        fail("exposure_ms", "must be in (0, 10000] ms, got " + number(*exposure_ms));
    if (gain && (!std::isfinite(*gain) || *gain < 0.0))
        fail("gain", "must be 0 or more, got " + number(*gain));
    if (pixel_format && genicamPixelFormatBits(*pixel_format) == 0)
        fail("pixel_format", "\"" + *pixel_format + "\" is not read (known: " + knownGenicamPixelFormats() + ")");
    if (region) {
        if (region->x < 0 || region->y < 0)
            fail("region", "x and y must be 0 or more, got " + std::to_string(region->x) + ", " + std::to_string(region->y));
        if (region->width < 1 || region->height < 1 || region->width > 65535 || region->height > 65535)
            fail("region", "width and height must be in 1 .. 65535 px, got " + std::to_string(region->width) + " x "
                               + std::to_string(region->height));
    }
    for (const auto &[field, value] : {std::pair{"binning_horizontal", binning_horizontal},
                                       std::pair{"binning_vertical", binning_vertical}})
        if (value && (*value < 1 || *value > 64))
            fail(field, "must be in 1 .. 64, got " + std::to_string(*value));
    if (frame_rate_hz && (!std::isfinite(*frame_rate_hz) || *frame_rate_hz <= 0.0 || *frame_rate_hz > 100000.0))
        fail("frame_rate_hz", "must be in (0, 100000] Hz, got " + number(*frame_rate_hz));
    if (frame_rate_hz && trigger != GenicamTrigger::FreeRun)
        fail("frame_rate_hz", "applies to a free-running camera only (trigger is " + std::string(genicamTriggerName(trigger)) + ")");
    if (trigger == GenicamTrigger::Hardware && trigger_source.empty())
        fail("trigger_source", "a hardware trigger needs its input line, e.g. \"Line0\"");
    if (buffer_count < 2 || buffer_count > 256)
        fail("buffer_count", "must be in 2 .. 256, got " + std::to_string(buffer_count));
    if (frame_timeout_ms < 10 || frame_timeout_ms > 600000)
        fail("frame_timeout_ms", "must be in 10 .. 600000 ms, got " + std::to_string(frame_timeout_ms));
    if (packet_size && (*packet_size < 576 || *packet_size > 16384))
        fail("packet_size", "must be in 576 .. 16384 bytes, got " + std::to_string(*packet_size));
    if (adc_bits && (*adc_bits < 8 || *adc_bits > 16))
        fail("adc_bits", "must be in 8 .. 16, got " + std::to_string(*adc_bits));
    if (!std::isfinite(temperature_c) || temperature_c < -100.0 || temperature_c > 150.0)
        fail("temperature_c", "must be in -100 .. 150 degC, got " + number(temperature_c));
}

} // namespace starbench::hal
