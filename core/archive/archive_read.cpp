#include "core/archive/archive_read.h"

#include <cmath>

namespace starbench::archive {
namespace {

using Params = std::vector<std::optional<std::string>>;

// The WHERE clause of a filter over sessions s and their header h, its values in `params`.
std::string whereOf(const SessionFilter &f, Params &params)
{
    std::string where = " WHERE true";
    const auto add = [&](const std::optional<std::string> &value, const char *condition) {
        if (!value)
            return;
        params.push_back(*value);
        std::string c = condition;
        c.replace(c.find('?'), 1, "$" + std::to_string(params.size()));
        where += " AND " + c;
    };
    add(f.model, "h.uut_model = ?");
    add(f.serial, "h.uut_serial = ?");
    add(f.procedure, "h.procedure = ?");
    add(f.operator_name, "h.operator_name = ?");
    add(f.bench_role, "s.bench_role = ?");
    add(f.since_utc, "h.created_utc >= ?");
    add(f.until_utc, "h.created_utc < ?");
    if (f.passed)
        where += *f.passed ? " AND v.passed" : " AND NOT v.passed";
    return where;
}

// Each session's latest analysis and whether its checks all passed.
constexpr const char *kLatest =
    " LEFT JOIN LATERAL (SELECT max(a.id) AS id FROM analyses a WHERE a.session_id = s.id) la ON true"
    " LEFT JOIN LATERAL (SELECT bool_and(c.pass) AS passed FROM checks c"
    "   WHERE c.session_id = s.id AND c.analysis_id = la.id) v ON true";

std::optional<double> optionalReal(const QueryResult &r, int row, int column)
{
    if (r.isNull(row, column))
        return std::nullopt;
    return r.real(row, column);
}

} // namespace

std::vector<ArchivedSessionSummary> listSessions(Connection &connection, const SessionFilter &filter)
{
    Params params;
    const std::string where = whereOf(filter, params);
    const QueryResult r = connection.exec(
        "SELECT s.session_uuid, h.created_utc, h.procedure, h.uut_model, h.uut_serial, h.uut_firmware, "
        "h.operator_name, s.bench_role, v.passed FROM sessions s JOIN header h ON h.session_id = s.id" +
            std::string(kLatest) + where + " ORDER BY h.created_utc, s.id",
        "listing sessions", params);
    std::vector<ArchivedSessionSummary> out;
    out.reserve(static_cast<std::size_t>(r.rows()));
    for (int i = 0; i < r.rows(); ++i) {
        ArchivedSessionSummary s{r.text(i, 0), r.text(i, 1), r.text(i, 2), r.text(i, 3), r.text(i, 4),
                                 r.text(i, 5), r.text(i, 6), r.text(i, 7), std::nullopt};
        if (!r.isNull(i, 8))
            s.passed = r.text(i, 8) == "t";
        out.push_back(std::move(s));
    }
    return out;
}

void computeControlLimits(Trend &t)
{
    const std::size_t n = t.points.size();
    t.mean_arcsec = t.sigma_arcsec = 0.0;
    if (n == 0)
        return;
    for (const TrendPoint &p : t.points)
        t.mean_arcsec += p.value_arcsec;
    t.mean_arcsec /= static_cast<double>(n);
    if (n > 1) {
        double sum = 0.0;
        for (const TrendPoint &p : t.points)
            sum += (p.value_arcsec - t.mean_arcsec) * (p.value_arcsec - t.mean_arcsec);
        t.sigma_arcsec = std::sqrt(sum / static_cast<double>(n - 1));
    }
    t.upper_control_arcsec = t.mean_arcsec + 3.0 * t.sigma_arcsec;
    t.lower_control_arcsec = t.mean_arcsec - 3.0 * t.sigma_arcsec;
    for (TrendPoint &p : t.points)
        p.out_of_control =
            n > 1 && (p.value_arcsec > t.upper_control_arcsec || p.value_arcsec < t.lower_control_arcsec);
}

Trend trend(Connection &connection, const std::string &quantity, const SessionFilter &filter)
{
    Params params{quantity};
    const std::string where = whereOf(filter, params);
    const QueryResult r = connection.exec(
        "SELECT s.session_uuid, h.uut_serial, h.created_utc, f.value_arcsec, f.lower_arcsec, f.upper_arcsec, "
        "c.limit_arcsec FROM sessions s JOIN header h ON h.session_id = s.id" +
            std::string(kLatest) +
            " JOIN figures f ON f.session_id = s.id AND f.analysis_id = la.id AND f.quantity = $1"
            " LEFT JOIN checks c ON c.session_id = s.id AND c.analysis_id = la.id AND c.quantity = $1" +
            where + " AND f.value_arcsec IS NOT NULL ORDER BY h.created_utc, s.id",
        "reading the trend of " + quantity, params);
    Trend t;
    t.quantity = quantity;
    for (int i = 0; i < r.rows(); ++i)
        t.points.push_back({r.text(i, 0), r.text(i, 1), r.text(i, 2), r.real(i, 3), optionalReal(r, i, 4),
                            optionalReal(r, i, 5), optionalReal(r, i, 6), false});
    computeControlLimits(t);
    return t;
}

} // namespace starbench::archive
