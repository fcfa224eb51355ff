#include "core/run/lab_conditions.h"

#include <cmath>
#include <cstdio>

namespace starbench {
namespace {

std::string formatted(double value)
{
    return fixedText(value, 1);
}

void appendCheck(std::string &out, const char *quantity, double value, double min, double max, const char *unit)
{
    const char *side = value < min ? "below the minimum" : value > max ? "above the maximum" : nullptr;
    if (!side)
        return;
    if (!out.empty())
        out += "; ";
    out += std::string(quantity) + " " + formatted(value) + " " + unit + " " + side + " "
           + formatted(value < min ? min : max) + " " + unit;
}

} // namespace

std::string fixedText(double value, int decimals)
{
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", decimals, value);
    return text;
}

EnvironmentRecord environmentRecordOf(const hal::EnvironmentReading &reading, double sensor_temperature_c,
                                      const LabLimits &limits)
{
    EnvironmentRecord record;
    record.timestamp_s = reading.timestamp_s;
    record.temperature_c = reading.temperature_c;
    record.relative_humidity_pct = reading.relative_humidity_pct;
    record.pressure_hpa = reading.pressure_hpa;
    record.sensor_temperature_c = sensor_temperature_c;
    record.in_range = outOfRangeText(record, limits).empty();
    return record;
}

std::string outOfRangeText(const EnvironmentRecord &record, const LabLimits &limits)
{
    std::string text;
    // A NaN reading is out of range: it fails both comparisons, so test it explicitly.
    if (std::isnan(record.temperature_c))
        text = "lab temperature unreadable (NaN)";
    appendCheck(text, "lab temperature", record.temperature_c, limits.temperature_min_c, limits.temperature_max_c,
                "°C");
    if (std::isnan(record.relative_humidity_pct))
        text += std::string(text.empty() ? "" : "; ") + "relative humidity unreadable (NaN)";
    appendCheck(text, "relative humidity", record.relative_humidity_pct, limits.humidity_min_pct,
                limits.humidity_max_pct, "%");
    return text;
}

} // namespace starbench
