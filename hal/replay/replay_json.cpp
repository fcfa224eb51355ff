#include "hal/replay/replay_json.h"

#include "core/json/json_reader.h"

#include <stdexcept>

namespace starbench::hal::replay_detail {
namespace {

using json::JsonObjectReader;
using json::Range;

SensorInfo parseSensor(JsonObjectReader r)
{
    r.refuseUnknown({"width_px", "height_px", "field_of_view_deg", "adc_bits", "saturation_adu"});
    SensorInfo info;
    info.width_px = r.integer("width_px", Range::between(1, 1 << 16, "px"));
    info.height_px = r.integer("height_px", Range::between(1, 1 << 16, "px"));
    Range field_of_view = Range::between(0, 180, "deg");
    field_of_view.min_open = field_of_view.max_open = true;
    info.field_of_view_deg = r.number("field_of_view_deg", field_of_view);
    info.adc_bits = r.optionalInteger("adc_bits", Range::between(1, 16, "bits")).value_or(16);
    const int full_scale_adu = (1 << info.adc_bits) - 1;
    info.saturation_adu = static_cast<std::uint16_t>(
        r.optionalInteger("saturation_adu", Range::between(1, full_scale_adu, "ADU")).value_or(full_scale_adu));
    return info;
}

std::vector<SidecarFrame> parseFrames(JsonObjectReader &top)
{
    const json::JsonArrayReader array = top.array("frames");
    if (array.empty())
        array.failHere("a non-empty array", "an empty array");
    std::vector<SidecarFrame> frames;
    for (std::size_t i = 0; i < array.size(); ++i) {
        JsonObjectReader r = array.object(i);
        r.refuseUnknown({"file", "timestamp_s", "hdu"});
        SidecarFrame frame;
        frame.file = r.string("file", true);
        frame.timestamp_s = r.number("timestamp_s", Range::any("s"));
        frame.hdu = r.optionalInteger("hdu", Range::between(0, 1 << 20));
        if (!frames.empty() && frame.timestamp_s < frames.back().timestamp_s)
            r.fail("timestamp_s", "a time at least the previous frame's " + json::formatNumber(frames.back().timestamp_s)
                                      + " s", json::formatNumber(frame.timestamp_s) + " s");
        frames.push_back(std::move(frame));
    }
    return frames;
}

JsonObjectReader readDocument(const std::filesystem::path &sidecar)
{
    std::error_code ec;
    if (!std::filesystem::exists(sidecar, ec))
        throw json::JsonFieldError(sidecar.string(), "", "the replay sidecar", "no such file");
    return json::readJsonObjectFile(sidecar, "replay sidecar", sidecar.string());
}

} // namespace

Sidecar parseSidecar(const std::filesystem::path &sidecar)
{
    JsonObjectReader top = readDocument(sidecar);
    top.refuseUnknown({"schema", "version", "sensor", "exposure_ms", "gain_e_per_adu", "temperature_c", "frames",
                       "pattern", "frame_interval_s"});
    if (const std::string schema = top.string("schema", true); schema != "starbench.replay")
        top.fail("schema", "\"starbench.replay\"", "\"" + schema + "\"");
    top.integer("version", Range::between(1, 1));
    Sidecar result;
    result.sensor = parseSensor(top.object("sensor"));
    result.exposure_ms = top.number("exposure_ms", Range::above(0, "ms"));
    result.gain_e_per_adu = top.number("gain_e_per_adu", Range::above(0, "e/ADU"));
    result.temperature_c = top.number("temperature_c", Range::any("degC"));
    const bool has_frames = top.has("frames");
    const bool has_pattern = top.has("pattern");
    if (has_frames == has_pattern)
        top.fail("frames", "either \"frames\" or \"pattern\" (with \"frame_interval_s\")",
                 has_frames ? "both" : "neither");
    if (has_frames) {
        if (top.has("frame_interval_s"))
            top.fail("frame_interval_s", "no interval beside \"frames\" (they carry their own timestamp_s)",
                     "an interval");
        result.frames = parseFrames(top);
    } else {
        result.pattern = top.string("pattern", true);
        if (result.pattern.find('/') != std::string::npos)
            top.fail("pattern", "a pattern of file names in the directory (no '/')", "\"" + result.pattern + "\"");
        result.frame_interval_s = top.number("frame_interval_s", Range::above(0, "s"));
    }
    return result;
}

} // namespace starbench::hal::replay_detail
