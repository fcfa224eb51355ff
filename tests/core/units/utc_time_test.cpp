#include "core/units/utc_time.h"

#include <gtest/gtest.h>
#include <regex>

namespace starbench {
namespace {

using namespace std::chrono;

// 2026-03-01T08:00:05.250Z: 20513 days after the epoch, then 8 h 0 min 5.25 s.
const system_clock::time_point kMorning =
    system_clock::time_point(days(20513) + hours(8) + seconds(5) + milliseconds(250));

TEST(UtcTime, timestampsAreIso8601UtcToTheSecondOrTheMillisecond)
{
    EXPECT_EQ(utcTimestamp(kMorning), "2026-03-01T08:00:05Z");  // truncated, never rounded up
    EXPECT_EQ(utcTimestamp(kMorning, UtcPrecision::Milliseconds), "2026-03-01T08:00:05.250Z");
    EXPECT_EQ(utcTimestamp(kMorning + microseconds(999), UtcPrecision::Milliseconds), "2026-03-01T08:00:05.250Z");
    EXPECT_EQ(utcTimestamp(system_clock::time_point{}, UtcPrecision::Milliseconds), "1970-01-01T00:00:00.000Z");
    EXPECT_EQ(utcTimestamp(system_clock::time_point(days(20513) - milliseconds(1)), UtcPrecision::Milliseconds),
              "2026-02-28T23:59:59.999Z");
}

TEST(UtcTime, aFileStampHasNoSeparatorAFileNameCannotHold)
{
    EXPECT_EQ(utcFileStamp(kMorning), "20260301-080005");
}

TEST(UtcTime, nowIsTheWallClockInTheSameShape)
{
    const std::string before = utcTimestamp(system_clock::now());
    const std::string now = utcNow();
    const std::string after = utcTimestamp(system_clock::now());
    EXPECT_TRUE(std::regex_match(now, std::regex(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ)"))) << now;
    EXPECT_LE(before, now);
    EXPECT_LE(now, after);
    EXPECT_EQ(utcNow(UtcPrecision::Milliseconds).size(), 24u);
    EXPECT_TRUE(std::regex_match(utcNow(UtcPrecision::Milliseconds),
                                 std::regex(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d\.\d{3}Z)")));
}

} // namespace
} // namespace starbench
