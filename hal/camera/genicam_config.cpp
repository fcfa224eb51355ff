#include "hal/camera/genicam_config.h"
#include "hal/camera/genicam_trigger_names.h"

#include "core/json/json_error.h"

#include <cmath>
#include <stdexcept>

namespace starbench::hal {

double GenicamConversionGain::ePerAduAt(double device_gain) const
{
    if (scale == GenicamGainScale::Db)
        return e_per_adu * std::pow(10.0, -(device_gain - at_gain) / 20.0);
    return device_gain > 0.0 ? e_per_adu * at_gain / device_gain : std::nan("");
}

double GenicamConversionGain::deviceGainFor(double wanted_e_per_adu) const
{
    if (!(wanted_e_per_adu > 0.0))
        return std::nan("");
    if (scale == GenicamGainScale::Db)
        return at_gain - 20.0 * std::log10(wanted_e_per_adu / e_per_adu);
    return e_per_adu * at_gain / wanted_e_per_adu;
}

std::optional<GenicamTrigger> genicamTriggerFromName(std::string_view name)
{
    return kGenicamTriggerNames.find(name);
}

std::string_view genicamTriggerName(GenicamTrigger trigger)
{
    return kGenicamTriggerNames.findName(trigger).value_or("?");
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
    const auto fail = [this](const std::string &field, const std::string &expected, const std::string &got) {
        throw json::JsonFieldError(describe(), field, expected, got);
    };
    if (device.empty())
        fail("device", "the camera's Aravis id, serial number or IP address (arv-tool-0.8 lists them)", "nothing");
    if (!std::isfinite(field_of_view_deg) || field_of_view_deg <= 0.0 || field_of_view_deg >= 180.0)
        fail("field_of_view_deg", "a number in 0 .. 180 deg (0 and 180 excluded)", json::formatNumber(field_of_view_deg));
    if (exposure_ms && (!std::isfinite(*exposure_ms) || *exposure_ms <= 0.0 || *exposure_ms > 10000.0))
        fail("exposure_ms", "a number in 0 .. 10000 ms (0 excluded)", json::formatNumber(*exposure_ms));
    if (gain && (!std::isfinite(*gain) || *gain < 0.0))
        fail("gain", "a number at least 0", json::formatNumber(*gain));
    if (pixel_format && genicamPixelFormatBits(*pixel_format) == 0)
        fail("pixel_format", "a pixel format that is read, one of " + knownGenicamPixelFormats(),
             "\"" + *pixel_format + "\"");
    if (region) {
        if (region->x < 0 || region->y < 0)
            fail("region", "x and y of 0 or more", std::to_string(region->x) + ", " + std::to_string(region->y));
        if (region->width < 1 || region->height < 1 || region->width > 65535 || region->height > 65535)
            fail("region", "a width and height in 1 .. 65535 px",
                 std::to_string(region->width) + " x " + std::to_string(region->height));
    }
    for (const auto &[field, value] : {std::pair{"binning_horizontal", binning_horizontal},
                                       std::pair{"binning_vertical", binning_vertical}})
        if (value && (*value < 1 || *value > 64))
            fail(field, "a whole number in 1 .. 64", std::to_string(*value));
    if (frame_rate_hz && (!std::isfinite(*frame_rate_hz) || *frame_rate_hz <= 0.0 || *frame_rate_hz > 100000.0))
        fail("frame_rate_hz", "a number in 0 .. 100000 Hz (0 excluded)", json::formatNumber(*frame_rate_hz));
    if (frame_rate_hz && trigger != GenicamTrigger::FreeRun)
        fail("frame_rate_hz", "no frame rate (it applies to a free-running camera only)",
             "a frame rate with trigger " + std::string(genicamTriggerName(trigger)));
    if (trigger == GenicamTrigger::Hardware && trigger_source.empty())
        fail("trigger_source", "the input line of the hardware trigger, e.g. \"Line0\"", "nothing");
    if (buffer_count < 2 || buffer_count > 256)
        fail("buffer_count", "a whole number in 2 .. 256", std::to_string(buffer_count));
    if (frame_timeout_ms < 10 || frame_timeout_ms > 600000)
        fail("frame_timeout_ms", "a whole number in 10 .. 600000 ms", std::to_string(frame_timeout_ms));
    if (packet_size && (*packet_size < 576 || *packet_size > 16384))
        fail("packet_size", "a whole number in 576 .. 16384 bytes", std::to_string(*packet_size));
    if (adc_bits && (*adc_bits < 8 || *adc_bits > 16))
        fail("adc_bits", "a whole number in 8 .. 16", std::to_string(*adc_bits));
    if (!std::isfinite(temperature_c) || temperature_c < -100.0 || temperature_c > 150.0)
        fail("temperature_c", "a number in -100 .. 150 degC", json::formatNumber(temperature_c));
    // Last: a bench missing only this hears first of the fields it got wrong.
    if (!conversion_gain)
        fail("conversion_gain", "the camera's e-/ADU at one gain, {\"e_per_adu\": K0, \"at_gain\": G0, \"gain_scale\": "
             "\"db\" or \"linear\"} (from its EMVA 1288 sheet or a photon-transfer measurement)", "nothing");
    if (!std::isfinite(conversion_gain->e_per_adu) || conversion_gain->e_per_adu <= 0.0)
        fail("conversion_gain.e_per_adu", "a number above 0 e-/ADU", json::formatNumber(conversion_gain->e_per_adu));
    if (!std::isfinite(conversion_gain->at_gain))
        fail("conversion_gain.at_gain", "a number (the device gain the e_per_adu was measured at)",
             json::formatNumber(conversion_gain->at_gain));
    if (conversion_gain->scale == GenicamGainScale::Linear && conversion_gain->at_gain <= 0.0)
        fail("conversion_gain.at_gain", "a gain above 0 (a linear gain scale divides by it)",
             json::formatNumber(conversion_gain->at_gain));
}

} // namespace starbench::hal
