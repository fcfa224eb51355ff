#pragma once

#include "core/archive/archive_connection.h"

#include <optional>
#include <string>
#include <vector>

// What a reviewer reads from the archive: the sessions, one session, a figure's trend.
namespace starbench::archive {

// Every field that is set must match (dates compare as the header's ISO 8601 text).
struct SessionFilter {
    std::optional<std::string> model, serial, procedure, operator_name, bench_role;
    std::optional<std::string> since_utc, until_utc; // created_utc >= since, < until
    std::optional<bool> passed;                      // by the latest analysis's checks
};

struct ArchivedSessionSummary {
    std::string session_uuid, created_utc, procedure, model, serial, firmware, operator_name, bench_role;
    std::optional<bool> passed; // none: no analysis with checks
};
// By creation time.
std::vector<ArchivedSessionSummary> listSessions(Connection &connection, const SessionFilter &filter = {});

// One figure of each session's latest analysis.
struct TrendPoint {
    std::string session_uuid, serial, created_utc;
    double value_arcsec = 0.0;
    std::optional<double> lower_arcsec, upper_arcsec; // its interval
    std::optional<double> limit_arcsec;               // the check's limit of the same quantity
    bool out_of_control = false;                      // outside mean +- 3 sigma
};
struct Trend {
    std::string quantity;
    std::vector<TrendPoint> points; // by creation time
    double mean_arcsec = 0.0;
    double sigma_arcsec = 0.0; // sample standard deviation (n - 1) of the points' values
    double upper_control_arcsec = 0.0, lower_control_arcsec = 0.0; // mean +- 3 sigma
};
Trend trend(Connection &connection, const std::string &quantity, const SessionFilter &filter = {});
// The control chart of given points (what trend() computes once the points are read).
void computeControlLimits(Trend &trend);

} // namespace starbench::archive
