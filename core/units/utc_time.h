#pragma once

#include <chrono>
#include <string>

// The UTC wall times StarBench writes: one helper for sessions, results, reports, events
// and file names alike.
namespace starbench {

enum class UtcPrecision {
    Seconds,       // "2026-03-01T08:00:00Z": when a session was created or closed, an analysis made, a report generated
    Milliseconds,  // "2026-03-01T08:00:00.250Z": when an event was logged
};

// `time` as ISO 8601 UTC, to the second (truncated) or the millisecond.
std::string utcTimestamp(std::chrono::system_clock::time_point time, UtcPrecision precision = UtcPrecision::Seconds);
// The wall clock now, as utcTimestamp gives it.
std::string utcNow(UtcPrecision precision = UtcPrecision::Seconds);
// `time` for a file name, UTC to the second: "20260301-080000".
std::string utcFileStamp(std::chrono::system_clock::time_point time = std::chrono::system_clock::now());

} // namespace starbench
