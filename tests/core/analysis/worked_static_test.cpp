// The method's static-simulator row: a 30-minute attitude series at 5 Hz whose
// per-axis noise is the paper's (3 sigma X 0.14", Y 0.22", Z 0.85"), with a slow drift
// on top, gives back those figures within their chi-square intervals.
#include "core/analysis/static_temporal_error.h"

#include <gtest/gtest.h>
#include <random>

namespace starbench {
namespace {

TEST(WorkedNumbers, staticThirteenStarSeriesOfThirtyMinutesAtFiveHertz)
{
    constexpr int kSamples = 30 * 60 * 5;
    std::mt19937_64 rng(20);
    std::normal_distribution<double> x(0.0, 0.14 / 3.0), y(0.0, 0.22 / 3.0), z(0.0, 0.85 / 3.0);
    std::vector<double> t;
    std::vector<AttitudeError> errors;
    for (int i = 0; i < kSamples; ++i) {
        const double time_s = i / 5.0;
        t.push_back(time_s);
        const double drift_arcsec = 0.3 * time_s / 1800.0;  // thermal drift the detrend removes
        errors.push_back({Angle::arcseconds(x(rng) + drift_arcsec), Angle::arcseconds(y(rng) - drift_arcsec),
                          Angle::arcseconds(z(rng) + 2.0 * drift_arcsec)});
    }
    const StaticTemporalError te = staticTemporalErrorFromErrors(t, errors);
    EXPECT_EQ(te.sample_count, 9000);
    EXPECT_NEAR(te.sample_rate_hz, 5.0, 1e-9);
    const struct {
        const StaticAxisTemporalError &axis;
        double paper_arcsec;
    } rows[] = {{te.x, 0.14}, {te.y, 0.22}, {te.z, 0.85}};
    for (const auto &row : rows) {
        EXPECT_LE(row.axis.three_sigma.interval_arcsec.lower, row.paper_arcsec);
        EXPECT_GE(row.axis.three_sigma.interval_arcsec.upper, row.paper_arcsec);
        EXPECT_NEAR(row.axis.three_sigma.three_sigma.inArcseconds(), row.paper_arcsec, 0.03 * row.paper_arcsec);
    }
}

} // namespace
} // namespace starbench
