#include "hal/replay/replay_json.h"

#include "hal/files/bounded_read.h"
#include "hal/files/json_duplicate_keys.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>

#include <cmath>
#include <initializer_list>
#include <sstream>
#include <stdexcept>

namespace starbench::hal::replay_detail {
namespace {

// Reads the fields of one JSON object; every error names the sidecar and the full field
// path ("sensor.width_px", "frames[3].file").
class FieldReader {
public:
    FieldReader(const std::filesystem::path &sidecar, QJsonObject object, std::string prefix)
        : sidecar_(sidecar), object_(std::move(object)), prefix_(std::move(prefix)) {}

    [[noreturn]] void fail(const std::string &field, const std::string &why) const
    {
        throw std::invalid_argument(sidecar_.string() + ": field \"" + prefix_ + field + "\": " + why);
    }

    bool has(const char *field) const { return object_.contains(QLatin1String(field)); }

    QJsonValue value(const char *field) const
    {
        const QJsonValue v = object_.value(QLatin1String(field));
        if (v.isUndefined())
            fail(field, "is missing");
        return v;
    }

    double number(const char *field, double min_exclusive) const
    {
        const QJsonValue v = value(field);
        if (!v.isDouble())
            fail(field, "must be a number");
        const double x = v.toDouble();
        if (!std::isfinite(x) || x <= min_exclusive)
            fail(field, "must be above " + formatNumber(min_exclusive) + " (got " + formatNumber(x) + ")");
        return x;
    }

    double anyNumber(const char *field) const
    {
        const QJsonValue v = value(field);
        if (!v.isDouble() || !std::isfinite(v.toDouble()))
            fail(field, "must be a finite number");
        return v.toDouble();
    }

    int integer(const char *field, int min, int max) const
    {
        const QJsonValue v = value(field);
        const double x = v.toDouble();
        if (!v.isDouble() || x != std::floor(x))
            fail(field, "must be an integer");
        if (x < min || x > max)
            fail(field, "must be in [" + std::to_string(min) + ", " + std::to_string(max) + "] (got "
                            + formatNumber(x) + ")");
        return static_cast<int>(x);
    }

    std::string text(const char *field) const
    {
        const QJsonValue v = value(field);
        if (!v.isString() || v.toString().isEmpty())
            fail(field, "must be a non-empty string");
        return v.toString().toStdString();
    }

    QJsonObject object(const char *field) const
    {
        const QJsonValue v = value(field);
        if (!v.isObject())
            fail(field, "must be an object");
        return v.toObject();
    }

    // Unknown keys are refused, so a misspelt optional field does not pass silently.
    void rejectUnknown(std::initializer_list<const char *> known) const
    {
        for (const QString &key : object_.keys()) {
            bool is_known = false;
            for (const char *k : known)
                is_known = is_known || key == QLatin1String(k);
            if (!is_known)
                fail(key.toStdString(), "is not a known field");
        }
    }

    static std::string formatNumber(double x)
    {
        std::ostringstream text;
        text.precision(10);
        text << x;
        return text.str();
    }

private:
    const std::filesystem::path &sidecar_;
    QJsonObject object_;
    std::string prefix_;
};

SensorInfo parseSensor(const std::filesystem::path &sidecar, const QJsonObject &object)
{
    const FieldReader r(sidecar, object, "sensor.");
    r.rejectUnknown({"width_px", "height_px", "field_of_view_deg", "adc_bits", "saturation_adu"});
    SensorInfo info;
    info.width_px = r.integer("width_px", 1, 1 << 16);
    info.height_px = r.integer("height_px", 1, 1 << 16);
    info.field_of_view_deg = r.number("field_of_view_deg", 0.0);
    if (info.field_of_view_deg >= 180.0)
        r.fail("field_of_view_deg", "must be below 180 (got " + FieldReader::formatNumber(info.field_of_view_deg) + ")");
    info.adc_bits = r.has("adc_bits") ? r.integer("adc_bits", 1, 16) : 16;
    const int full_scale_adu = (1 << info.adc_bits) - 1;
    info.saturation_adu = static_cast<std::uint16_t>(
        r.has("saturation_adu") ? r.integer("saturation_adu", 1, full_scale_adu) : full_scale_adu);
    return info;
}

std::vector<SidecarFrame> parseFrames(const std::filesystem::path &sidecar, const FieldReader &top)
{
    const QJsonValue list = top.value("frames");
    if (!list.isArray() || list.toArray().isEmpty())
        top.fail("frames", "must be a non-empty array");
    std::vector<SidecarFrame> frames;
    const QJsonArray array = list.toArray();
    for (qsizetype i = 0; i < array.size(); ++i) {
        const std::string name = "frames[" + std::to_string(i) + "]";
        if (!array.at(i).isObject())
            top.fail(name, "must be an object");
        const FieldReader r(sidecar, array.at(i).toObject(), name + ".");
        r.rejectUnknown({"file", "timestamp_s", "hdu"});
        SidecarFrame frame;
        frame.file = r.text("file");
        frame.timestamp_s = r.anyNumber("timestamp_s");
        if (r.has("hdu"))
            frame.hdu = r.integer("hdu", 0, 1 << 20);
        if (!frames.empty() && frame.timestamp_s < frames.back().timestamp_s)
            r.fail("timestamp_s", "goes back in time (" + FieldReader::formatNumber(frame.timestamp_s) + " s after "
                                      + FieldReader::formatNumber(frames.back().timestamp_s) + " s)");
        frames.push_back(std::move(frame));
    }
    return frames;
}

QJsonObject readDocument(const std::filesystem::path &sidecar)
{
    std::error_code ec;
    if (!std::filesystem::exists(sidecar, ec))
        throw std::invalid_argument(sidecar.string() + ": the replay sidecar is missing");
    std::string text;
    try {
        text = files::readBoundedFile(sidecar, "replay sidecar");
    } catch (const files::FileReadError &e) {
        throw std::invalid_argument(e.what());
    }
    QJsonParseError error;
    const QJsonDocument document = QJsonDocument::fromJson(QByteArray::fromStdString(text), &error);
    if (error.error != QJsonParseError::NoError)
        throw std::invalid_argument(sidecar.string() + ": not valid JSON at offset " + std::to_string(error.offset)
                                    + ": " + error.errorString().toStdString());
    if (!document.isObject())
        throw std::invalid_argument(sidecar.string() + ": must hold a JSON object");
    files::rejectDuplicateJsonKeys(text, sidecar.string());
    return document.object();
}

} // namespace

Sidecar parseSidecar(const std::filesystem::path &sidecar)
{
    const FieldReader top(sidecar, readDocument(sidecar), "");
    top.rejectUnknown({"schema", "version", "sensor", "exposure_ms", "gain_e_per_adu", "temperature_c", "frames",
                       "pattern", "frame_interval_s"});
    if (top.text("schema") != "starbench.replay")
        top.fail("schema", "must be \"starbench.replay\"");
    top.integer("version", 1, 1);
    Sidecar result;
    result.sensor = parseSensor(sidecar, top.object("sensor"));
    result.exposure_ms = top.number("exposure_ms", 0.0);
    result.gain_e_per_adu = top.number("gain_e_per_adu", 0.0);
    result.temperature_c = top.anyNumber("temperature_c");
    const bool has_frames = top.has("frames");
    const bool has_pattern = top.has("pattern");
    if (has_frames == has_pattern)
        top.fail("frames", "give either \"frames\" or \"pattern\" (with \"frame_interval_s\"), not both or neither");
    if (has_frames) {
        if (top.has("frame_interval_s"))
            top.fail("frame_interval_s", "goes with \"pattern\" only; \"frames\" carry their own timestamp_s");
        result.frames = parseFrames(sidecar, top);
    } else {
        result.pattern = top.text("pattern");
        if (result.pattern.find('/') != std::string::npos)
            top.fail("pattern", "matches file names in the directory only (no '/')");
        result.frame_interval_s = top.number("frame_interval_s", 0.0);
    }
    return result;
}

} // namespace starbench::hal::replay_detail
