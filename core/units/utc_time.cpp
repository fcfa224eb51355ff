#include "core/units/utc_time.h"

#include <cstdio>
#include <ctime>

namespace starbench {
namespace {

// `time`'s whole seconds as `format` (strftime) gives them in UTC.
std::string formatUtc(std::chrono::system_clock::time_point time, const char *format)
{
    const std::time_t seconds =
        std::chrono::system_clock::to_time_t(std::chrono::floor<std::chrono::seconds>(time));
    std::tm parts{};
    gmtime_r(&seconds, &parts);
    char text[40];
    const std::size_t length = std::strftime(text, sizeof text, format, &parts);
    return std::string(text, length);
}

} // namespace

std::string utcTimestamp(std::chrono::system_clock::time_point time, UtcPrecision precision)
{
    if (precision == UtcPrecision::Seconds)
        return formatUtc(time, "%Y-%m-%dT%H:%M:%SZ");
    const auto whole = std::chrono::floor<std::chrono::seconds>(time);
    const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(time - whole).count();
    char fraction[8];
    std::snprintf(fraction, sizeof fraction, ".%03dZ", static_cast<int>(ms));
    return formatUtc(time, "%Y-%m-%dT%H:%M:%S") + fraction;
}

std::string utcNow(UtcPrecision precision)
{
    return utcTimestamp(std::chrono::system_clock::now(), precision);
}

std::string utcFileStamp(std::chrono::system_clock::time_point time)
{
    return formatUtc(time, "%Y%m%d-%H%M%S");
}

} // namespace starbench
