#include "hal/camera/camera_config.h"

#include "core/json/json_error.h"
#include "hal/api/device_fault.h"

#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace starbench::hal {
namespace {

constexpr std::array<std::pair<CameraApi, std::string_view>, 5> kApiNames{{
    {CameraApi::Any, "any"},
    {CameraApi::V4l2, "v4l2"},
    {CameraApi::Gstreamer, "gstreamer"},
    {CameraApi::Ffmpeg, "ffmpeg"},
    {CameraApi::Images, "images"},
}};

std::string number(double x)
{
    std::string text = std::to_string(x);
    text.erase(text.find_last_not_of('0') + 1);
    if (!text.empty() && text.back() == '.')
        text.pop_back();
    return text;
}

} // namespace

std::string_view cameraApiName(CameraApi api)
{
    for (const auto &[value, name] : kApiNames)
        if (value == api)
            return name;
    return "?";
}

std::optional<CameraApi> cameraApiFromName(std::string_view name)
{
    for (const auto &[value, known] : kApiNames)
        if (known == name)
            return value;
    return std::nullopt;
}

std::string knownCameraApis()
{
    std::string text;
    for (const auto &[value, name] : kApiNames)
        text += (text.empty() ? "" : ", ") + std::string(name);
    return text;
}

CameraApi parseCameraApi(std::string_view name, const std::string &source)
{
    if (const std::optional<CameraApi> api = cameraApiFromName(name))
        return *api;
    throw DeviceFault("camera " + source + ": unknown api \"" + std::string(name) + "\" (known: " + knownCameraApis()
                      + ")");
}

std::string CameraConfig::describe() const
{
    const std::string what = device_index ? "device " + std::to_string(*device_index) : source;
    return "camera " + what + " (" + std::string(cameraApiName(api)) + ")";
}

void CameraConfig::validate() const
{
    const auto fail = [this](const std::string &field, const std::string &expected, const std::string &got) {
        throw json::JsonFieldError(describe(), field, expected, got);
    };
    if (device_index && *device_index < 0)
        fail("source", "a device index of 0 or more", std::to_string(*device_index));
    if (!device_index && source.empty())
        fail("source", "a device index, a /dev/videoN path, a pipeline or a file", "nothing");
    if (!std::isfinite(field_of_view_deg) || field_of_view_deg <= 0.0 || field_of_view_deg >= 180.0)
        fail("field_of_view_deg", "a number in 0 .. 180 deg (0 and 180 excluded)", number(field_of_view_deg));
    if (exposure_ms && (!std::isfinite(*exposure_ms) || *exposure_ms <= 0.0 || *exposure_ms > 10000.0))
        fail("exposure_ms", "a number in 0 .. 10000 ms (0 excluded)", number(*exposure_ms));
    if (gain_e_per_adu && (!std::isfinite(*gain_e_per_adu) || *gain_e_per_adu <= 0.0))
        fail("gain_e_per_adu", "a number above 0 e/ADU", number(*gain_e_per_adu));
    for (const auto &[field, value] : {std::pair{"width_px", width_px}, std::pair{"height_px", height_px}})
        if (value && (*value < 1 || *value > 65535))
            fail(field, "a whole number in 1 .. 65535 px", std::to_string(*value));
    if (exposure_units_per_ms && (!std::isfinite(*exposure_units_per_ms) || *exposure_units_per_ms <= 0.0))
        fail("exposure_units_per_ms", "a number above 0", number(*exposure_units_per_ms));
    if (adc_bits && (*adc_bits < 8 || *adc_bits > 16))
        fail("adc_bits", "a whole number in 8 .. 16", std::to_string(*adc_bits));
    if (!std::isfinite(temperature_c) || temperature_c < -100.0 || temperature_c > 150.0)
        fail("temperature_c", "a number in -100 .. 150 degC", number(temperature_c));
}

} // namespace starbench::hal
