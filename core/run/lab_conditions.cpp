#include "core/run/lab_conditions.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>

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

std::string utcNowIso8601()
{
    const auto now = std::chrono::system_clock::now();
    const std::time_t seconds = std::chrono::system_clock::to_time_t(now);
    const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
    std::tm utc{};
    gmtime_r(&seconds, &utc);
    char text[40];
    std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S", &utc);
    char full[48];
    std::snprintf(full, sizeof full, "%s.%03dZ", text, static_cast<int>(ms));
    return full;
}

} // namespace starbench
